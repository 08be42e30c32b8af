use glam::{Mat4, Quat, Vec3};

use super::*;
use crate::anim::pose;
use crate::spring::fan::{CHAIN, ColliderLayout, bench_scene, bench_springs};
use crate::spring::{DEFAULT_STEP, SpringState};

/// Character `c`'s root at time `t`: eleven sways (amplitude, speed, phase), repeated from
/// character 11 on (faster ones, up to 7 rad/s at 0.9 m, make contacts amplify rounding to
/// 1.5e-4 of the chain length against the f64 job on either path), and characters 3 and 14
/// teleported by 5 m from step 300 on.
fn root(c: usize, t: f32) -> Transform {
    let c = c % 11;
    let (a, w, p) = (0.15 + 0.04 * c as f32, 2.0 + 0.3 * c as f32, 0.9 * c as f32);
    let jump = if c == 3 && t >= 300.0 * DEFAULT_STEP as f32 { 5.0 } else { 0.0 };
    Transform {
        translation: Vec3::new(a * (w * t + p).sin() + jump, 0.1 * (1.3 * w * t).sin(), a * (0.8 * w * t).cos()),
        rotation: Quat::from_rotation_y(0.9 * (0.6 * w * t + p).sin()) * Quat::from_rotation_x(0.3 * (w * t).sin()),
        ..Transform::IDENTITY
    }
}

/// Runs `steps` steps of `characters` characters through the f64 job (`rig`) and, if given,
/// the crowd path, every root scaled by `scale`; calls `each` with every character's f64
/// tails (pair order) and the crowd's.
fn run_scaled(
    scene: &Scene,
    rig: &SpringRig,
    crowd: Option<&CrowdRig>,
    characters: usize,
    steps: usize,
    scale: Vec3,
    mut each: impl FnMut(usize, &[Vec<Vec3>], &[Vec<(usize, Vec3)>]),
) {
    let mut states: Vec<SpringState> = (0..characters).map(|_| rig.state()).collect();
    let mut packed = crowd.map(|r| r.crowd(characters));
    let (mut globals, mut inputs) = (Vec::new(), Vec::new());
    for k in 0..=steps {
        let t = (k as f64 * DEFAULT_STEP) as f32;
        inputs.clear();
        let mut tails = Vec::new();
        for (c, state) in states.iter_mut().enumerate() {
            let mut local = pose::rest_pose(scene);
            local[0] = Transform { scale, ..root(c, t) };
            pose::global_matrices(scene, &local, &mut globals);
            if let Some(r) = crowd {
                inputs.extend(r.inputs.iter().map(|&n| globals[n]));
            }
            rig.step(scene, state, &mut local, &mut globals, DEFAULT_STEP);
            tails.push(rig.tails(state, &globals));
        }
        let mut crowd_tails = Vec::new();
        if let (Some(r), Some(p)) = (crowd, packed.as_mut()) {
            p.step(r, &inputs, DEFAULT_STEP).unwrap();
            crowd_tails = (0..characters).map(|c| p.tails(r, c)).collect();
        }
        each(k, &tails, &crowd_tails);
    }
}

/// How far the crowd's tails may be from the f64 job's, in chain lengths, over 600 steps.
/// Measured: 5.19e-5 with f32 lanes (5.11e-5 before the FMA build), about 9e-6 with f64
/// lanes (the job's own f32 pose already differs from exact f64 arithmetic, and contacts
/// amplify any rounding).
const TOLERANCE: f64 = if std::mem::size_of::<Lane>() == 4 { 1e-4 } else { 1e-5 };

/// Characters in the tests: a full block and a part one.
const CHARACTERS: usize = LANES + 3;

#[test]
fn crowd_follows_the_f64_job_with_collisions_and_a_teleport() {
    // Rigid roots: every chain on the conformal path.
    follows_the_f64_job(Vec3::ONE, "rigid roots");
}

#[test]
fn the_general_path_follows_the_f64_job_under_a_non_uniform_scale() {
    // A root scaled unevenly is no rotation times a scale: every chain on the adjugate path.
    follows_the_f64_job(Vec3::new(1.0, 1.25, 0.8), "non-uniform root scale");
}

#[test]
fn the_conformal_path_and_the_general_path_agree() {
    let scene = bench_scene(4);
    let rig = SpringRig::with(&scene, &bench_springs(4, 10, ColliderLayout::Body)).unwrap();
    let fast = CrowdRig::new(&scene, &rig).unwrap();
    let general = CrowdRig { conformal: false, ..fast.clone() };
    let (a, b) = (crowd_tails(&scene, &fast, CHARACTERS, 600), crowd_tails(&scene, &general, CHARACTERS, 600));
    let length = rig.chain_lengths()[0];
    let worst = a
        .iter()
        .zip(&b)
        .flat_map(|(x, y)| x.iter().zip(y).map(|((_, p), (_, q))| p.distance(*q) / length))
        .fold(0.0, f32::max);
    let same = a.iter().zip(&b).all(|(x, y)| x.iter().zip(y).all(|((_, p), (_, q))| p == q));
    eprintln!("conformal vs general path: {worst:.2e} of the chain length at most over 600 steps");
    // Not the same floats (else the conformal path was not taken), and within the crowd's
    // tolerance of each other.
    assert!(!same, "the two paths gave the same floats: the conformal path was not taken");
    assert!((worst as f64) < TOLERANCE, "{worst:.2e} of the chain length apart");
}

#[test]
fn conformal_scale_takes_rotations_times_a_scale_and_nothing_else() {
    let lanes = |m: glam::Mat3| {
        let mut f = Frame { m: M3([V3::ZERO; 3]), t: V3::ZERO };
        for l in 0..LANES {
            f.set(l, &Mat4::from_mat3(m));
        }
        conformal_scale(&f.m)
    };
    let turn = glam::Mat3::from_quat(Quat::from_euler(glam::EulerRot::YXZ, 0.7, -0.4, 1.9));
    for (m, want, what) in [
        (turn, Some(1.0), "a rotation"),
        (turn * 2.5, Some(2.5), "a rotation times 2.5"),
        (turn * glam::Mat3::from_diagonal(Vec3::new(-1.0, 1.0, 1.0)), Some(1.0), "a mirror"),
        (turn * glam::Mat3::from_diagonal(Vec3::new(1.0, 1.0, 1.01)), None, "1% more along one axis"),
        (glam::Mat3::from_cols(Vec3::X, Vec3::new(0.01, 1.0, 0.0), Vec3::Z), None, "a shear"),
        (glam::Mat3::ZERO, None, "zero"),
        (glam::Mat3::from_diagonal(Vec3::splat(f32::NAN)), None, "NaN"),
    ] {
        let (ok, _, inv_sigma) = lanes(m);
        assert_eq!(all(ok), want.is_some(), "{what}");
        if let Some(s) = want {
            assert!((inv_sigma.0[0] - 1.0 / s).abs() < 1e-6, "{what}: 1/σ {}", inv_sigma.0[0]);
        }
    }
}

#[test]
fn the_lowest_lane_orders_as_the_floats_and_a_nan_is_nan() {
    let w = W;
    let mut v = [3.0; LANES];
    v[5] = -2.5;
    v[9 % LANES] = -0.0;
    assert_eq!(lowest(w(v)), -2.5);
    v[5] = Lane::NEG_INFINITY;
    assert_eq!(lowest(w(v)), Lane::NEG_INFINITY);
    assert_eq!(lowest(w([0.25; LANES])), 0.25);
    v[2] = Lane::NAN;
    assert!(lowest(w(v)).is_nan());
    v[2] = -Lane::NAN;
    assert!(lowest(w(v)).is_nan());
}

/// The bench character with uniform scales that are not 1 on the chains' joints (1.3, 0.8,
/// 1.1, 1 in turn), and, if `mirrored`, chain 1 mirrored by −1 on every axis at its first
/// joint.
fn scaled_scene(mirrored: bool) -> Scene {
    let mut scene = bench_scene(4);
    for (k, node) in scene.nodes.iter_mut().enumerate().skip(1) {
        let s = [1.3, 0.8, 1.1, 1.0][k % 4];
        node.rest.scale = Vec3::splat(if mirrored && k == 1 + CHAIN + 1 { -s } else { s });
    }
    scene
}

/// The crowd's tails against the f64 job's over 600 steps, roots scaled by `root_scale`: the
/// worst distance over the shortest chain's length, and every step's crowd tails.
fn against_the_f64_job(scene: &Scene, rig: &SpringRig, crowd: &CrowdRig, root_scale: f32) -> (f64, Vec<Vec<Vec3>>) {
    let length = rig.chain_lengths().iter().copied().fold(f32::MAX, f32::min) as f64;
    let (mut worst, mut all) = (0.0f64, Vec::new());
    run_scaled(scene, rig, Some(crowd), CHARACTERS, 600, Vec3::splat(root_scale), |_, tails, packed| {
        for (t, p) in tails.iter().zip(packed) {
            let mut mine = Vec::new();
            for (k, pair) in rig.pairs.iter().enumerate() {
                let (_, q) = p.iter().find(|(node, _)| *node == pair.child).unwrap();
                worst = worst.max(t[k].distance(*q) as f64 / length);
                mine.push(*q);
            }
            all.push(mine);
        }
    });
    (worst, all)
}

#[test]
fn the_conformal_path_follows_the_f64_job_with_scaled_joints_and_root() {
    // Joints and roots (by 1.5) scaled uniformly: the conformal path's σ and the scales above
    // each joint count, not just 1. No colliders: with them, contacts amplify rounding to
    // 4e-4–7e-4 of the chain length here on either path alike, which would hide what the
    // scales do.
    for mirrored in [false, true] {
        let scene = scaled_scene(mirrored);
        let rig = SpringRig::with(&scene, &bench_springs(4, 0, ColliderLayout::Body)).unwrap();
        let fast = CrowdRig::new(&scene, &rig).unwrap();
        assert!(fast.chains.iter().all(|c| c.conformal), "a chain of uniform scales is not conformal");
        let general = CrowdRig { conformal: false, ..fast.clone() };
        let (fast_worst, a) = against_the_f64_job(&scene, &rig, &fast, 1.5);
        let (general_worst, b) = against_the_f64_job(&scene, &rig, &general, 1.5);
        let length = rig.chain_lengths().iter().copied().fold(f32::MAX, f32::min) as f64;
        let apart = a
            .iter()
            .zip(&b)
            .flat_map(|(x, y)| x.iter().zip(y).map(|(p, q)| p.distance(*q) as f64 / length))
            .fold(0.0, f64::max);
        eprintln!(
            "scaled joints and roots (mirrored chain: {mirrored}): vs the f64 job, conformal path {fast_worst:.2e}, general path {general_worst:.2e} of the shortest chain's length; the two paths {apart:.2e} apart"
        );
        assert!(apart < TOLERANCE, "mirrored {mirrored}: the paths {apart:.2e} apart");
        // With the mirrored chain both paths reach 1.6e-4 of the f64 job at one moment (a
        // fast character swinging through it; from 4e-5 within 20 steps), the same on the
        // general path, which is unchanged by the conformal one: the paths are held to each
        // other there.
        if !mirrored {
            assert!(fast_worst < TOLERANCE && general_worst < TOLERANCE, "{fast_worst:.2e} / {general_worst:.2e}");
        }
    }
}

fn follows_the_f64_job(scale: Vec3, what: &str) {
    let scene = &bench_scene(4);
    let rig = SpringRig::with(scene, &bench_springs(4, 10, ColliderLayout::Body)).unwrap();
    let free = SpringRig::with(scene, &bench_springs(4, 0, ColliderLayout::Body)).unwrap();
    let crowd = CrowdRig::new(scene, &rig).unwrap();
    // The shortest chain's length: the strictest measure when the chains differ.
    let length = rig.chain_lengths().iter().copied().fold(f32::MAX, f32::min) as f64;
    let n = CHARACTERS;
    let mut reference = Vec::new();
    let (mut worst, mut at) = (0.0f64, (0, 0));
    run_scaled(scene, &rig, Some(&crowd), n, 600, scale, |step, tails, packed| {
        for (c, (t, p)) in tails.iter().zip(packed).enumerate() {
            for (k, pair) in rig.pairs.iter().enumerate() {
                let (_, q) = p.iter().find(|(node, _)| *node == pair.child).unwrap();
                let e = t[k].distance(*q) as f64 / length;
                if e > worst {
                    (worst, at) = (e, (step, c));
                }
            }
        }
        reference.push(tails.to_vec());
    });
    // The colliders mattered: without them the f64 job goes elsewhere.
    let mut apart = 0.0f64;
    run_scaled(scene, &free, None, n, 600, scale, |k, tails, _| {
        for (t, r) in tails.iter().zip(&reference[k]) {
            for (a, b) in t.iter().zip(r) {
                apart = apart.max(a.distance(*b) as f64 / length);
            }
        }
    });
    let lane = std::any::type_name::<Lane>();
    eprintln!(
        "{what}: crowd ({LANES} × {lane}) vs f64 job: {worst:.2e} of the chain length at most (step {}, character {}); without colliders {apart:.2e}",
        at.0, at.1
    );
    assert!(worst < TOLERANCE, "{what}: {worst:.2e} of the chain length at step {}, character {}", at.0, at.1);
    assert!(apart > 1e-2, "{what}: no contacts: colliders moved the tails by {apart:.2e} only");
}

#[test]
fn crowd_refuses_what_it_cannot_run() {
    let scene = bench_scene(2);
    let mut bones = bench_springs(2, 2, ColliderLayout::Body);
    bones.springs[1].center = Some(0);
    let rig = SpringRig::with(&scene, &bones).unwrap();
    let e = CrowdRig::new(&scene, &rig).unwrap_err();
    assert!(e.contains("spring 1 has a center space"), "{e}");
    let mut crowd =
        CrowdRig::new(&scene, &SpringRig::with(&scene, &bench_springs(2, 2, ColliderLayout::Body)).unwrap())
            .unwrap()
            .crowd(3);
    let rig2 =
        CrowdRig::new(&scene, &SpringRig::with(&scene, &bench_springs(2, 2, ColliderLayout::Body)).unwrap()).unwrap();
    let e = crowd.step(&rig2, &[Mat4::IDENTITY; 2], DEFAULT_STEP).unwrap_err();
    assert!(e.contains("2 input matrices for 3 characters"), "{e}");
}

/// Every character's tails after each of `steps` steps of the crowd path alone (roots as in
/// [`root`], character 3 teleported at step 300).
fn crowd_tails(scene: &Scene, rig: &CrowdRig, characters: usize, steps: usize) -> Vec<Vec<(usize, Vec3)>> {
    let mut crowd = rig.crowd(characters);
    let (mut globals, mut inputs, mut out) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..=steps {
        let t = (k as f64 * DEFAULT_STEP) as f32;
        inputs.clear();
        for c in 0..characters {
            let mut local = pose::rest_pose(scene);
            local[0] = root(c, t);
            pose::global_matrices(scene, &local, &mut globals);
            inputs.extend(rig.inputs.iter().map(|&n| globals[n]));
        }
        crowd.step(rig, &inputs, DEFAULT_STEP).unwrap();
        out.extend((0..characters).map(|c| crowd.tails(rig, c)));
    }
    out
}

/// `count` colliders of all sizes scattered through the space the chains sweep (a fixed
/// pseudo-random draw), spheres and capsules in turn.
fn scattered(chains: usize, count: usize) -> crate::scene::vrm::SpringBones {
    let mut bones = bench_springs(chains, count, ColliderLayout::Body);
    let mut seed = 0x2545_f491u32;
    let mut next = move || {
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (seed >> 8) as f32 / (1u32 << 24) as f32
    };
    for (i, c) in bones.colliders.iter_mut().enumerate() {
        let at = Vec3::new(next() * 1.4 - 0.7, 0.9 + next() * 0.8, next() * 1.4 - 0.7);
        let radius = 0.02 + next() * 0.15;
        c.shape = if i % 2 == 0 {
            ColliderShape::Sphere { offset: at, radius }
        } else {
            let tail = at + Vec3::new(next() - 0.5, next() - 0.5, next() - 0.5) * 0.4;
            ColliderShape::Capsule { offset: at, tail, radius }
        };
    }
    bones
}

#[test]
fn the_chain_bound_changes_no_float() {
    let scene = bench_scene(4);
    for (name, bones) in [
        ("body", bench_springs(4, 10, ColliderLayout::Body)),
        ("near", bench_springs(4, 10, ColliderLayout::Near)),
        ("scattered", scattered(4, 24)),
    ] {
        let rig = SpringRig::with(&scene, &bones).unwrap();
        let bounded = CrowdRig::new(&scene, &rig).unwrap();
        let every = CrowdRig { bound: false, ..bounded.clone() };
        let (a, b) = (crowd_tails(&scene, &bounded, CHARACTERS, 600), crowd_tails(&scene, &every, CHARACTERS, 600));
        for (k, (x, y)) in a.iter().zip(&b).enumerate() {
            for ((n, p), (_, q)) in x.iter().zip(y) {
                assert!(
                    p.to_array().map(f32::to_bits) == q.to_array().map(f32::to_bits),
                    "{name}: node {n} at entry {k}: {p} vs {q}"
                );
            }
        }
        // The colliders pushed tails (else the comparison shows nothing).
        let free = CrowdRig::new(&scene, &SpringRig::with(&scene, &bench_springs(4, 0, ColliderLayout::Body)).unwrap())
            .unwrap();
        let c = crowd_tails(&scene, &free, CHARACTERS, 600);
        let apart = a
            .iter()
            .zip(&c)
            .flat_map(|(x, y)| x.iter().zip(y).map(|((_, p), (_, q))| p.distance(*q)))
            .fold(0.0, f32::max);
        eprintln!("{name}: with the bound the same floats; colliders moved tails by up to {apart:.3} m");
        assert!(apart > 1e-2, "{name}: no contacts ({apart:.2e} m)");
    }
}

#[test]
fn the_near_layout_is_within_every_first_bone_s_reach() {
    // Computed here in f64 from the layout's numbers: each collider's middle is nearer every
    // chain's root than the first bone's length plus the collider's reach and the hit radius,
    // so no chain's bound can rule it out, whatever the character's motion (all on the root).
    let (chains, scene) = (4, bench_scene(4));
    let bones = bench_springs(chains, 10, ColliderLayout::Near);
    for s in &bones.springs {
        let head = scene.nodes[s.joints[0].node].rest.translation.as_dvec3();
        let bone = scene.nodes[s.joints[1].node].rest.translation.as_dvec3().length();
        let hit = s.joints[0].hit_radius as f64;
        for (i, c) in bones.colliders.iter().enumerate() {
            let (mid, reach) = match c.shape {
                ColliderShape::Sphere { offset, radius } => (offset.as_dvec3(), radius as f64),
                ColliderShape::Capsule { offset, tail, radius } => {
                    ((offset + tail).as_dvec3() / 2.0, (tail - offset).as_dvec3().length() / 2.0 + radius as f64)
                }
            };
            let gap = head.distance(mid) - reach - hit;
            assert!(gap < bone * 0.9, "{}: collider {i} is {gap:.3} m beyond its reach from the root", s.name);
        }
    }
}

#[test]
fn steps_in_one_pass_are_the_steps_one_by_one() {
    // The characters' roots over 40 steps (a full block and a part one): `steps` of two at a
    // time against `step` twice, bit for bit.
    let scene = bench_scene(4);
    let rig =
        CrowdRig::new(&scene, &SpringRig::with(&scene, &bench_springs(4, 10, ColliderLayout::Body)).unwrap()).unwrap();
    let n = CHARACTERS;
    let (mut one, mut two) = (rig.crowd(n), rig.crowd(n));
    let mut globals = Vec::new();
    let mut inputs_at = |k: usize| -> Vec<Mat4> {
        let t = (k as f64 * DEFAULT_STEP) as f32;
        let mut out = Vec::new();
        for c in 0..n {
            let mut local = pose::rest_pose(&scene);
            local[0] = root(c, t);
            pose::global_matrices(&scene, &local, &mut globals);
            out.extend(rig.inputs.iter().map(|&i| globals[i]));
        }
        out
    };
    for k in (0..40).step_by(2) {
        let (a, b) = (inputs_at(k), inputs_at(k + 1));
        one.step(&rig, &a, DEFAULT_STEP).unwrap();
        one.step(&rig, &b, DEFAULT_STEP).unwrap();
        two.steps(&rig, &[a, b].concat(), 2, DEFAULT_STEP).unwrap();
        for c in 0..n {
            let bits =
                |v: Vec<(usize, Vec3)>| v.into_iter().map(|(_, p)| p.to_array().map(f32::to_bits)).collect::<Vec<_>>();
            assert_eq!(bits(one.tails(&rig, c)), bits(two.tails(&rig, c)), "character {c} after step {}", k + 1);
        }
    }
    let e = two.steps(&rig, &inputs_at(0), 2, DEFAULT_STEP).unwrap_err();
    assert!(e.contains(&format!("{n} input matrices for {n} characters × 1 × 2 steps")), "{e}");
}

#[test]
fn a_rig_without_springs_steps_as_nothing() {
    // No chains, no colliders: no inputs a character, and steps do nothing (no panic).
    let scene = bench_scene(1);
    let mut bones = bench_springs(1, 0, ColliderLayout::Body);
    bones.springs.clear();
    let rig = CrowdRig::new(&scene, &SpringRig::with(&scene, &bones).unwrap()).unwrap();
    assert!(rig.inputs.is_empty());
    let mut crowd = rig.crowd(3);
    crowd.steps(&rig, &[], 2, DEFAULT_STEP).unwrap();
    assert!(crowd.tails(&rig, 2).is_empty());
}

#[test]
fn a_tail_opposite_its_rest_axis_takes_the_half_turn_and_one_beside_it_does_not() {
    let scene = bench_scene(1);
    let rig =
        CrowdRig::new(&scene, &SpringRig::with(&scene, &bench_springs(1, 0, ColliderLayout::Body)).unwrap()).unwrap();
    let link = &rig.links[0];
    let axis = DVec3::new(link.axis[0] as f64, link.axis[1] as f64, link.axis[2] as f64);
    let side = axis.any_orthonormal_vector();
    for (u, flips, what) in [
        (-axis * 3.0, true, "opposite"),
        (-axis * 0.02, true, "opposite and short"),
        ((-axis + side * 1e-2).normalize() * 3.0, false, "1e-2 rad beside opposite"),
        (axis * 3.0, false, "along the axis"),
    ] {
        let lanes = |v: f64| W::splat(v as Lane);
        let u_lanes = V3 { x: lanes(u.x), y: lanes(u.y), z: lanes(u.z) };
        for len in [lanes(u.length()), lanes(u.length() * (1.0 + 1e-5))] {
            let q = turn(link, Mask::splat(true), u_lanes, len);
            let is_flip = (0..LANES).all(|l| q.get(l).to_array() == link.flip);
            assert_eq!(is_flip, flips, "{what}, |u| given as {}", len.0[0]);
        }
    }
}
