use glam::{DVec3, Mat4, Quat, Vec3};

use super::*;
use crate::scene::vrm::{Collider, ColliderGroup, ColliderShape, Spring, SpringBones, SpringJoint};
use crate::scene::{Node, Scene, Transform};

/// A root (node 0), a base under it at `base`, and a chain of `n` bones of `bone` each along
/// `dir` from the base (nodes 2..).
fn chain_scene(n: usize, base: Vec3, dir: Vec3, bone: f32) -> Scene {
    let node = |name: String, parent: Option<usize>, t: Vec3| Node {
        name,
        parent,
        children: Vec::new(),
        rest: Transform { translation: t, ..Transform::IDENTITY },
        rest_matrix: None,
        mesh: None,
        skin: None,
    };
    let mut nodes = vec![node("root".into(), None, Vec3::ZERO), node("base".into(), Some(0), base)];
    for k in 0..n {
        let parent = k + 1;
        nodes.push(node(format!("j{k}"), Some(parent), if k == 0 { Vec3::ZERO } else { dir * bone }));
    }
    // The last joint is only a tail: one bone beyond the previous.
    nodes.push(node("tip".into(), Some(n + 1), dir * bone));
    for i in 1..nodes.len() {
        let p = nodes[i].parent.unwrap();
        nodes[p].children.push(i);
    }
    let count = nodes.len();
    Scene { name: "chain".into(), nodes, roots: vec![0], order: (0..count).collect(), ..Default::default() }
}

fn spring(nodes: std::ops::Range<usize>, joint: SpringJoint) -> Spring {
    Spring {
        name: "s".into(),
        joints: nodes.map(|node| SpringJoint { node, ..joint.clone() }).collect(),
        collider_groups: Vec::new(),
        center: None,
    }
}

fn bones(springs: Vec<Spring>) -> SpringBones {
    SpringBones { springs, ..Default::default() }
}

/// Runs `steps` steps with the root at `root(t)`; calls `each` after every step.
fn run(
    scene: &Scene,
    rig: &SpringRig,
    steps: usize,
    dt: f64,
    root: impl Fn(f32) -> Transform,
    mut each: impl FnMut(&[Mat4], &SpringState),
) -> (Vec<Mat4>, SpringState) {
    let mut state = rig.state();
    let mut globals = Vec::new();
    for k in 0..=steps {
        let mut local = pose::rest_pose(scene);
        local[0] = root((k as f64 * dt) as f32);
        pose::global_matrices(scene, &local, &mut globals);
        if k == 0 {
            rig.reset(scene, &mut state, &mut local, &mut globals);
        } else {
            rig.step(scene, &mut state, &mut local, &mut globals, dt);
            each(&globals, &state);
        }
    }
    (globals, state)
}

fn pos(g: &[Mat4], n: usize) -> Vec3 {
    g[n].w_axis.truncate()
}

fn sway(t: f32) -> Transform {
    Transform {
        translation: Vec3::new(0.4 * (3.0 * t).sin(), 0.1 * (5.0 * t).sin(), 0.3 * (2.0 * t).cos()),
        rotation: Quat::from_rotation_y(0.8 * (1.7 * t).sin()),
        ..Transform::IDENTITY
    }
}

#[test]
fn one_step_of_a_pendulum_matches_the_formula_worked_out_here() {
    // One horizontal bone, no stiffness, no drag, gravity 9.81 down.
    let scene = chain_scene(1, Vec3::new(0.0, 1.0, 0.0), Vec3::X, 0.5);
    let j = SpringJoint { stiffness: 0.0, drag_force: 0.0, gravity_power: 9.81, ..SpringJoint::new(0) };
    let rig = SpringRig::with(&scene, &bones(vec![spring(2..4, j)])).unwrap();
    let dt = 0.1f64;
    let (g, _) = run(&scene, &rig, 1, dt, |_| Transform::IDENTITY, |_, _| {});
    // Tail at (0.5, 1, 0) at rest, pulled down by g·dt, then put back at 0.5 from the head.
    let head = DVec3::new(0.0, 1.0, 0.0);
    let pulled = DVec3::new(0.5, 1.0, 0.0) + DVec3::new(0.0, -9.81 * dt, 0.0);
    let want = head + (pulled - head).normalize() * 0.5;
    let got = pos(&g, 3).as_dvec3();
    assert!(got.distance(want) < 1e-6, "{got} vs {want}");
    // The head turned about −Z by the angle to that point.
    let angle = (want - head).y.atan2((want - head).x);
    let q = g[2].to_scale_rotation_translation().1;
    assert!((q.to_axis_angle().1 - angle.abs() as f32).abs() < 1e-5, "{q:?} {angle}");
}

#[test]
fn stiff_and_weightless_chains_keep_their_rest_shape_while_the_root_moves() {
    let scene = chain_scene(5, Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, -0.3, 1.0).normalize(), 0.1);
    let j = SpringJoint { stiffness: 1e4, gravity_power: 0.0, drag_force: 0.4, ..SpringJoint::new(0) };
    let rig = SpringRig::with(&scene, &bones(vec![spring(2..8, j)])).unwrap();
    let len = rig.chain_lengths()[0];
    let mut rest = Vec::new();
    pose::global_matrices(&scene, &pose::rest_pose(&scene), &mut rest);
    let mut worst = 0.0f32;
    run(&scene, &rig, 600, DEFAULT_STEP, sway, |g, _| {
        // In the base's frame every joint is where it is at rest.
        let to_base = g[1].inverse();
        let rest_base = rest[1].inverse();
        for n in 2..8 {
            let a = to_base.transform_point3(pos(g, n));
            let b = rest_base.transform_point3(pos(&rest, n));
            worst = worst.max(a.distance(b) / len);
        }
    });
    assert!(worst < 1e-3, "a joint left its rest place by {worst:.2e} of the chain length");
    // And a soft chain on the same path does move (the check can fail).
    let soft = SpringJoint { stiffness: 0.5, ..SpringJoint::new(0) };
    let soft = SpringRig::with(&scene, &bones(vec![spring(2..8, soft)])).unwrap();
    let (g, _) = run(&scene, &soft, 300, DEFAULT_STEP, sway, |_, _| {});
    let moved = g[1].inverse().transform_point3(pos(&g, 7)).distance(rest[1].inverse().transform_point3(pos(&rest, 7)));
    assert!(moved / len > 0.05, "the soft chain moved only {moved}");
}

/// A ground sphere and a body capsule on the root, in one group.
fn with_colliders(springs: Vec<Spring>) -> SpringBones {
    let colliders = vec![
        Collider { node: 0, shape: ColliderShape::Sphere { offset: Vec3::new(0.0, 0.55, 0.25), radius: 0.2 } },
        Collider {
            node: 0,
            shape: ColliderShape::Capsule {
                offset: Vec3::new(0.0, 0.2, -0.1),
                tail: Vec3::new(0.0, 0.8, -0.1),
                radius: 0.12,
            },
        },
    ];
    let groups = vec![ColliderGroup { name: "body".into(), colliders: vec![0, 1] }];
    let springs = springs.into_iter().map(|s| Spring { collider_groups: vec![0], ..s }).collect();
    SpringBones { colliders, collider_groups: groups, springs }
}

#[test]
fn no_explosion_or_nan_over_ten_thousand_steps_at_any_setting_in_range() {
    let scene = chain_scene(6, Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, -0.2, 1.0).normalize(), 0.08);
    for stiffness in [0.0, 0.5, 4.0, 1e3] {
        for drag in [0.0, 0.4, 1.0] {
            for gravity in [0.0, 1.0, 20.0] {
                for hit in [0.0, 0.05] {
                    let j = SpringJoint {
                        stiffness,
                        drag_force: drag,
                        gravity_power: gravity,
                        hit_radius: hit,
                        gravity_dir: Vec3::new(0.3, -1.0, 0.2),
                        ..SpringJoint::new(0)
                    };
                    let rig = SpringRig::with(&scene, &with_colliders(vec![spring(2..9, j)])).unwrap();
                    let (g, _) = run(&scene, &rig, 10_000, DEFAULT_STEP, sway, |g, _| {
                        // Lengths kept: every bone as long as at rest.
                        for n in 3..9 {
                            let l = pos(g, n).distance(pos(g, n - 1));
                            assert!((l - 0.08).abs() < 1e-4, "bone {n}: {l} at {stiffness} {drag} {gravity} {hit}");
                        }
                    });
                    assert!(g.iter().all(|m| m.is_finite()), "{stiffness} {drag} {gravity} {hit}");
                }
            }
        }
    }
}

#[test]
fn values_out_of_range_are_refused_naming_the_joint() {
    let scene = chain_scene(3, Vec3::Y, Vec3::X, 0.1);
    let cases: [(SpringJoint, &str); 5] = [
        (SpringJoint { stiffness: -1.0, ..SpringJoint::new(0) }, "stiffness -1 is negative"),
        (SpringJoint { drag_force: 1.5, ..SpringJoint::new(0) }, "dragForce 1.5 is outside 0…1"),
        (SpringJoint { drag_force: -0.1, ..SpringJoint::new(0) }, "dragForce -0.1 is outside 0…1"),
        (SpringJoint { gravity_power: -2.0, ..SpringJoint::new(0) }, "gravityPower -2 is negative"),
        (SpringJoint { hit_radius: f32::NAN, ..SpringJoint::new(0) }, "not a finite number"),
    ];
    for (bad, want) in cases {
        let mut s = spring(2..6, SpringJoint::new(0));
        s.joints[1] = SpringJoint { node: 3, ..bad };
        let e = SpringRig::with(&scene, &bones(vec![s])).unwrap_err().to_string();
        assert!(e.starts_with("/extensions/VRMC_springBone/springs/0/joints/1: "), "{e}");
        assert!(e.contains(want), "{e}");
    }
    // Not a chain: joint 1 is not below joint 0.
    let mut s = spring(2..6, SpringJoint::new(0));
    s.joints.swap(1, 2);
    let e = SpringRig::with(&scene, &bones(vec![s])).unwrap_err().to_string();
    assert!(e.contains("/joints/2: node 3 is not a descendant of joint 1's"), "{e}");
    // The same node in two springs.
    let e = SpringRig::with(&scene, &bones(vec![spring(2..4, SpringJoint::new(0)), spring(3..6, SpringJoint::new(0))]))
        .unwrap_err()
        .to_string();
    assert!(e.contains("springs/1/joints/0: node 3 is already a joint of spring 0"), "{e}");
}

#[test]
fn tails_stay_out_of_the_colliders() {
    // A chain hanging from above the sphere, dragged through both colliders by the sway.
    let scene = chain_scene(5, Vec3::new(0.0, 1.0, 0.25), Vec3::new(0.0, -1.0, 0.05).normalize(), 0.08);
    let j = SpringJoint { stiffness: 0.3, gravity_power: 2.0, hit_radius: 0.02, ..SpringJoint::new(0) };
    let b = with_colliders(vec![spring(2..8, j)]);
    let rig = SpringRig::with(&scene, &b).unwrap();
    let len = rig.chain_lengths()[0];
    let (mut worst, mut touched) = (0.0f32, 0);
    let distance = |g: &[Mat4], p: Vec3| -> f32 {
        b.colliders
            .iter()
            .map(|c| {
                let m = g[c.node];
                match c.shape {
                    ColliderShape::Sphere { offset, radius } => p.distance(m.transform_point3(offset)) - radius,
                    ColliderShape::Capsule { offset, tail, radius } => {
                        let (a, t) = (m.transform_point3(offset), m.transform_point3(tail));
                        let s = ((p - a).dot(t - a) / (t - a).length_squared()).clamp(0.0, 1.0);
                        p.distance(a + (t - a) * s) - radius
                    }
                }
            })
            .fold(f32::MAX, f32::min)
    };
    run(&scene, &rig, 2400, DEFAULT_STEP, sway, |g, _| {
        for n in 3..8 {
            let d = distance(g, pos(g, n)) - 0.02;
            if d < 1e-3 {
                touched += 1;
            }
            worst = worst.max(-d);
        }
    });
    assert!(touched > 50, "the chain touched the colliders only {touched} times: the test tests nothing");
    // The last push is followed by the length constraint, which may move a tail back in by
    // a little (the spec's order); a tail never sinks beyond that.
    assert!(worst < 0.05 * len, "a tail sank {worst} ({:.3} of the chain length) into a collider", worst / len);
}

#[test]
fn center_space_lets_the_chain_ride_its_center_rigidly() {
    let scene = chain_scene(4, Vec3::new(0.0, 1.0, 0.0), Vec3::Z, 0.1);
    let j = SpringJoint { stiffness: 0.5, gravity_power: 0.0, ..SpringJoint::new(0) };
    let slide = |t: f32| Transform { translation: Vec3::new(2.0 * t * t, 0.0, t), ..Transform::IDENTITY };
    let mut rest = Vec::new();
    pose::global_matrices(&scene, &pose::rest_pose(&scene), &mut rest);
    let tip_offset = |g: &[Mat4]| pos(g, 6) - pos(g, 0) - (pos(&rest, 6) - pos(&rest, 0));
    let world = SpringRig::with(&scene, &bones(vec![spring(2..7, j.clone())])).unwrap();
    let (g, _) = run(&scene, &world, 120, DEFAULT_STEP, slide, |_, _| {});
    assert!(tip_offset(&g).length() > 0.01, "in world space the chain trails the slide");
    let centered = SpringRig::with(&scene, &bones(vec![Spring { center: Some(0), ..spring(2..7, j) }])).unwrap();
    let (g, _) = run(&scene, &centered, 120, DEFAULT_STEP, slide, |_, _| {});
    assert!(tip_offset(&g).length() < 1e-5, "in the root's space it rides along: {}", tip_offset(&g));
}

#[test]
fn reset_puts_the_chain_at_rest_on_the_current_pose_and_teleports_reset() {
    let scene = chain_scene(3, Vec3::new(0.0, 1.0, 0.0), Vec3::X, 0.1);
    let j = SpringJoint { stiffness: 0.2, gravity_power: 3.0, ..SpringJoint::new(0) };
    let rig = SpringRig::with(&scene, &bones(vec![spring(2..6, j)])).unwrap();
    let (mut g, mut state) = run(&scene, &rig, 200, DEFAULT_STEP, sway, |_, _| {});
    assert_eq!(state.resets, 1);
    let mut local = pose::rest_pose(&scene);
    local[0] = sway(1.0);
    pose::global_matrices(&scene, &local, &mut g);
    let want: Vec<Vec3> = (2..6).map(|n| pos(&g, n)).collect();
    rig.reset(&scene, &mut state, &mut local, &mut g);
    let got: Vec<Vec3> = (2..6).map(|n| pos(&g, n)).collect();
    assert!(got.iter().zip(&want).all(|(a, b)| a.distance(*b) < 1e-6), "{got:?} vs {want:?}");
    assert!(rig.tails(&state, &g).iter().zip(&want[1..]).all(|(a, b)| a.distance(*b) < 1e-6));
    // A step right after a reset starts from rest: no velocity, so only gravity moves it.
    // A root 10 m away in one step is a teleport: reset, not a fling.
    local = pose::rest_pose(&scene);
    local[0] = Transform { translation: Vec3::new(10.0, 0.0, 0.0), ..sway(1.0) };
    pose::global_matrices(&scene, &local, &mut g);
    rig.step(&scene, &mut state, &mut local, &mut g, DEFAULT_STEP);
    assert_eq!(state.resets, 3);
    let rest_x: Vec<f32> = (2..6).map(|n| g[1].inverse().transform_point3(pos(&g, n)).x).collect();
    assert!(rest_x.iter().zip([0.0, 0.1, 0.2, 0.3]).all(|(a, b)| (a - b).abs() < 1e-5), "{rest_x:?}");
}

#[test]
fn the_order_runs_ancestor_springs_first() {
    // Spring 0 hangs under spring 1's second joint: spring 1's pairs up to it run first.
    let scene = chain_scene(6, Vec3::Y, Vec3::X, 0.1);
    let b = bones(vec![spring(5..9, SpringJoint::new(0)), spring(2..5, SpringJoint::new(0))]);
    let rig = SpringRig::with(&scene, &b).unwrap();
    assert_eq!(&rig.joint_nodes()[..5], &[2, 3, 5, 6, 7]);
}

#[test]
fn frame_rate_does_not_change_the_motion() {
    let scene = chain_scene(5, Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, -0.5, 1.0).normalize(), 0.1);
    let j = SpringJoint { stiffness: 0.8, gravity_power: 1.0, hit_radius: 0.02, ..SpringJoint::new(0) };
    let rig = SpringRig::with(&scene, &with_colliders(vec![spring(2..8, j)])).unwrap();
    let len = rig.chain_lengths()[0];
    let at_two_seconds = |fps: f64| -> Vec<Vec3> {
        let mut clock = SpringClock::new(DEFAULT_STEP);
        let mut state = rig.state();
        let mut globals = Vec::new();
        let frames = (2.0 * fps).round() as usize;
        for f in 0..=frames {
            let plan = clock.plan(Some(0), f as f64 / fps);
            let pose_at = |t: f64, g: &mut Vec<Mat4>| {
                let mut local = pose::rest_pose(&scene);
                local[0] = sway(t as f32);
                pose::global_matrices(&scene, &local, g);
                local
            };
            if let Some(t) = plan.reset_at {
                let mut local = pose_at(t, &mut globals);
                rig.reset(&scene, &mut state, &mut local, &mut globals);
            }
            for &t in &plan.steps {
                let mut local = pose_at(t, &mut globals);
                rig.step(&scene, &mut state, &mut local, &mut globals, plan.step);
            }
        }
        (2..8).map(|n| pos(&globals, n)).collect()
    };
    let base = at_two_seconds(60.0);
    for fps in [30.0, 144.0] {
        let other = at_two_seconds(fps);
        let worst = base.iter().zip(&other).map(|(a, b)| a.distance(*b)).fold(0.0, f32::max) / len;
        assert!(worst < 1e-4, "{fps} FPS is {worst:.2e} of the chain length off 60 FPS");
    }
    // Stepping once per frame instead (the frame time as the step) does differ.
    let naive = |fps: f32| {
        let mut state = rig.state();
        let mut g = Vec::new();
        for f in 0..=(2.0 * fps) as usize {
            let mut local = pose::rest_pose(&scene);
            local[0] = sway(f as f32 / fps);
            pose::global_matrices(&scene, &local, &mut g);
            rig.step(&scene, &mut state, &mut local, &mut g, 1.0 / fps as f64);
        }
        pos(&g, 7)
    };
    assert!(naive(30.0).distance(naive(144.0)) / len > 1e-3, "the frame-rate test would not notice");
}
