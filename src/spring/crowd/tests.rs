use glam::{Mat4, Quat, Vec3};

use super::*;
use crate::anim::pose;
use crate::spring::fan::{bench_scene, bench_springs};
use crate::spring::{DEFAULT_STEP, SpringState};

/// Character `c`'s root at time `t`: each its own sway (amplitude, speed, phase), and
/// character 3 teleported by 5 m from step 300 on.
fn root(c: usize, t: f32) -> Transform {
    let (a, w, p) = (0.15 + 0.04 * c as f32, 2.0 + 0.3 * c as f32, 0.9 * c as f32);
    let jump = if c == 3 && t >= 300.0 * DEFAULT_STEP as f32 { 5.0 } else { 0.0 };
    Transform {
        translation: Vec3::new(a * (w * t + p).sin() + jump, 0.1 * (1.3 * w * t).sin(), a * (0.8 * w * t).cos()),
        rotation: Quat::from_rotation_y(0.9 * (0.6 * w * t + p).sin()) * Quat::from_rotation_x(0.3 * (w * t).sin()),
        ..Transform::IDENTITY
    }
}

/// Runs `steps` steps of `characters` characters through the f64 job (`rig`) and, if given,
/// the crowd path; calls `each` with every character's f64 tails (pair order) and the crowd's.
fn run(
    scene: &Scene,
    rig: &SpringRig,
    crowd: Option<&CrowdRig>,
    characters: usize,
    steps: usize,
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
            local[0] = root(c, t);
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

#[test]
fn crowd_follows_the_f64_job_with_collisions_and_a_teleport() {
    let scene = bench_scene(4);
    let rig = SpringRig::with(&scene, &bench_springs(4, 10)).unwrap();
    let free = SpringRig::with(&scene, &bench_springs(4, 0)).unwrap();
    let crowd = CrowdRig::new(&scene, &rig).unwrap();
    let length = rig.chain_lengths()[0] as f64;
    // 11 characters: a full block and a part one.
    let n = 11;
    let mut reference = Vec::new();
    let (mut worst, mut at) = (0.0f64, (0, 0));
    run(&scene, &rig, Some(&crowd), n, 600, |step, tails, packed| {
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
    run(&scene, &free, None, n, 600, |k, tails, _| {
        for (t, r) in tails.iter().zip(&reference[k]) {
            for (a, b) in t.iter().zip(r) {
                apart = apart.max(a.distance(*b) as f64 / length);
            }
        }
    });
    let lane = std::any::type_name::<Lane>();
    eprintln!(
        "crowd ({LANES} × {lane}) vs f64 job: {worst:.2e} of the chain length at most (step {}, character {}); without colliders {apart:.2e}",
        at.0, at.1
    );
    assert!(worst < TOLERANCE, "{worst:.2e} of the chain length at step {}, character {}", at.0, at.1);
    assert!(apart > 1e-2, "no contacts: colliders moved the tails by {apart:.2e} only");
}

#[test]
fn crowd_refuses_what_it_cannot_run() {
    let scene = bench_scene(2);
    let mut bones = bench_springs(2, 2);
    bones.springs[1].center = Some(0);
    let rig = SpringRig::with(&scene, &bones).unwrap();
    let e = CrowdRig::new(&scene, &rig).unwrap_err();
    assert!(e.contains("spring 1 has a center space"), "{e}");
    let mut crowd = CrowdRig::new(&scene, &SpringRig::with(&scene, &bench_springs(2, 2)).unwrap()).unwrap().crowd(3);
    let rig2 = CrowdRig::new(&scene, &SpringRig::with(&scene, &bench_springs(2, 2)).unwrap()).unwrap();
    let e = crowd.step(&rig2, &[Mat4::IDENTITY; 2], DEFAULT_STEP).unwrap_err();
    assert!(e.contains("2 input matrices for 3 characters"), "{e}");
}
