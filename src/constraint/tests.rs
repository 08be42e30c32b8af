use glam::{DQuat, DVec3, DVec4, Mat4, Quat, Vec3};

use super::*;
use crate::anim::pose;
use crate::scene::Node;

/// root 0 → { src 1 (turned at rest), dst 2 (turned at rest) → child 3 }, and 4 → 5 under
/// the root for chained constraints.
fn scene() -> Scene {
    let rest = |t: Vec3, r: Quat| Transform { translation: t, rotation: r, scale: Vec3::ONE };
    let q = |axis: Vec3, a: f32| Quat::from_axis_angle(axis.normalize(), a);
    let transforms = [
        rest(Vec3::ZERO, q(Vec3::Y, 0.3)),
        rest(Vec3::new(0.0, 1.0, 0.0), q(Vec3::new(1.0, 2.0, 0.5), 0.7)),
        rest(Vec3::new(0.5, 0.2, 0.1), q(Vec3::new(-0.3, 0.4, 1.0), 0.9)),
        rest(Vec3::new(0.0, 0.4, 0.0), Quat::IDENTITY),
        rest(Vec3::new(-0.5, 0.0, 0.0), Quat::IDENTITY),
        rest(Vec3::new(0.0, 0.3, 0.0), Quat::IDENTITY),
    ];
    let parents = [None, Some(0), Some(0), Some(2), Some(0), Some(4)];
    let mut nodes: Vec<Node> = (0..6)
        .map(|i| Node {
            name: format!("n{i}"),
            parent: parents[i],
            children: Vec::new(),
            rest: transforms[i],
            rest_matrix: None,
            mesh: None,
            skin: None,
        })
        .collect();
    for i in 1..6 {
        let p = nodes[i].parent.unwrap();
        nodes[p].children.push(i);
    }
    Scene { nodes, roots: vec![0], order: (0..6).collect(), ..Default::default() }
}

fn c(node: usize, source: usize, weight: f32, kind: ConstraintKind) -> NodeConstraint {
    NodeConstraint { node, source, weight, kind }
}

/// The pose with the source turned by `turn` from its rest, constraints applied.
fn run(s: &Scene, cs: &[NodeConstraint], turn: Quat) -> (Vec<Transform>, Vec<Mat4>) {
    let mut local = pose::rest_pose(s);
    local[1].rotation = s.nodes[1].rest.rotation * turn;
    local[0].translation = Vec3::new(0.1, -0.2, 0.3);
    let mut globals = Vec::new();
    pose::global_matrices(s, &local, &mut globals);
    ConstraintRig::with(s, cs).unwrap().apply(s, &mut local, &mut globals);
    (local, globals)
}

/// How far apart two rotations are: the quaternions' distance, sign-blind (about half the
/// angle between them; an acos of their dot would lose f32 rounding to its square root).
fn angle(a: DQuat, b: DQuat) -> f64 {
    let (a, b) = (DVec4::from(a), DVec4::from(b));
    a.distance(b).min(a.distance(-b))
}

#[test]
fn rotation_transfers_the_sources_local_turn_from_rest_by_weight() {
    let s = scene();
    let (axis, theta) = (DVec3::new(0.2, -1.0, 0.4).normalize(), 1.1f64);
    let turn = DQuat::from_axis_angle(axis, theta);
    for w in [0.0f64, 0.25, 1.0] {
        let (local, _) = run(&s, &[c(2, 1, w as f32, ConstraintKind::Rotation)], turn.as_quat());
        // Local to local: the destination turns from its rest about the same local axis by w·θ.
        let want = s.nodes[2].rest.rotation.as_dquat() * DQuat::from_axis_angle(axis, w * theta);
        assert!(angle(local[2].rotation.as_dquat(), want) < 1e-5, "w {w}");
    }
}

#[test]
fn roll_transfers_only_the_twist_about_the_axis() {
    let s = scene();
    let (src_rest, dst_rest) = (s.nodes[1].rest.rotation.as_dquat(), s.nodes[2].rest.rotation.as_dquat());
    for (axis, v) in [(DVec3::X, Vec3::X), (DVec3::Y, Vec3::Y), (DVec3::Z, Vec3::Z)] {
        // The source turns (in its parent's frame) by a twist of 0.8 rad about the
        // destination's rest axis and then a swing of 0.5 rad about a perpendicular one.
        let axis_p = dst_rest * axis;
        let perp = axis_p.any_orthonormal_vector();
        let in_parent = DQuat::from_axis_angle(perp, 0.5) * DQuat::from_axis_angle(axis_p, 0.8);
        let turn = src_rest.inverse() * in_parent * src_rest;
        for w in [0.5f64, 1.0] {
            let (local, _) = run(&s, &[c(2, 1, w as f32, ConstraintKind::Roll { axis: v })], turn.as_quat());
            // Swing-twist in f64: the twist is q's vector part projected on the axis.
            let delta = dst_rest.inverse() * in_parent * dst_rest;
            let along = axis * DVec3::new(delta.x, delta.y, delta.z).dot(axis);
            let twist = DQuat::from_xyzw(along.x, along.y, along.z, delta.w).normalize();
            let want = dst_rest * DQuat::IDENTITY.slerp(twist, w);
            assert!(angle(local[2].rotation.as_dquat(), want) < 1e-5, "axis {axis} w {w}");
            let got = dst_rest.inverse() * local[2].rotation.as_dquat();
            let (a, t) = got.to_axis_angle();
            assert!((t - 0.8 * w).abs() < 1e-5 && a.abs().abs_diff_eq(axis, 1e-4), "axis {axis} w {w}: {a} {t}");
        }
    }
    // A pure swing of the source rolls nothing.
    let axis_p = dst_rest * DVec3::Y;
    let turn = src_rest.inverse() * DQuat::from_axis_angle(axis_p.any_orthonormal_vector(), 0.7) * src_rest;
    let (local, _) = run(&s, &[c(2, 1, 1.0, ConstraintKind::Roll { axis: Vec3::Y })], turn.as_quat());
    assert!(angle(local[2].rotation.as_dquat(), dst_rest) < 1e-5);
}

#[test]
fn aim_points_the_axis_at_the_source_by_the_smallest_turn() {
    let s = scene();
    let turn = Quat::from_axis_angle(Vec3::X, 0.4);
    for axis in [Vec3::X, Vec3::NEG_X, Vec3::Y, Vec3::NEG_Y, Vec3::Z, Vec3::NEG_Z] {
        let mut rest_globals = Vec::new();
        let mut l = pose::rest_pose(&s);
        l[1].rotation = s.nodes[1].rest.rotation * turn;
        l[0].translation = Vec3::new(0.1, -0.2, 0.3);
        pose::global_matrices(&s, &l, &mut rest_globals);
        let from = rest_globals[2].transform_vector3(axis).as_dvec3().normalize();
        let to = (rest_globals[1].w_axis - rest_globals[2].w_axis).truncate().as_dvec3().normalize();
        let full = from.angle_between(to);
        for w in [0.5f64, 1.0] {
            let (_, g) = run(&s, &[c(2, 1, w as f32, ConstraintKind::Aim { axis })], turn);
            let now = g[2].transform_vector3(axis).as_dvec3().normalize();
            // Turned by w of the angle, in the plane of the two directions (the smallest turn).
            assert!((from.angle_between(now) - w * full).abs() < 1e-5, "{axis} w {w}");
            assert!((now.angle_between(to) - (1.0 - w) * full).abs() < 1e-5, "{axis} w {w}");
            // The child follows its parent's turn.
            assert!(g[3].abs_diff_eq(g[2] * s.nodes[3].rest.to_mat4(), 1e-6));
        }
    }
}

#[test]
fn a_constraint_runs_after_the_one_it_reads_and_circles_are_refused() {
    let s = scene();
    let turn = Quat::from_axis_angle(Vec3::new(0.3, 1.0, -0.2).normalize(), 0.9);
    // 4 copies 2's rotation, which copies 1's: listed backwards, they still chain.
    let chained = [c(4, 2, 1.0, ConstraintKind::Rotation), c(2, 1, 1.0, ConstraintKind::Rotation)];
    assert_eq!(ConstraintRig::with(&s, &chained).unwrap().order(), vec![2, 4]);
    let (local, _) = run(&s, &chained, turn);
    let delta2 = s.nodes[2].rest.rotation.inverse() * local[2].rotation;
    let want = s.nodes[4].rest.rotation * delta2;
    assert!(angle(local[4].rotation.as_dquat(), want.as_dquat()) < 1e-5);
    assert!(angle(delta2.as_dquat(), turn.as_dquat()) < 1e-5);
    // An aim reading node 5, whose parent 4 is constrained, runs after it.
    let aim = [c(2, 5, 1.0, ConstraintKind::Aim { axis: Vec3::Y }), c(4, 1, 1.0, ConstraintKind::Rotation)];
    assert_eq!(ConstraintRig::with(&s, &aim).unwrap().order(), vec![4, 2]);
    let circle = [c(2, 4, 1.0, ConstraintKind::Rotation), c(4, 2, 1.0, ConstraintKind::Rotation)];
    let e = ConstraintRig::with(&s, &circle).unwrap_err().to_string();
    assert!(e.contains("/extensions/VRMC_node_constraint: a circular dependency"), "{e}");
    let two = [c(2, 1, 1.0, ConstraintKind::Rotation), c(2, 4, 1.0, ConstraintKind::Rotation)];
    assert!(ConstraintRig::with(&s, &two).unwrap_err().to_string().starts_with("/nodes/2/"));
}
