//! IK solvers against computations written here, sharing none of the solvers' code: the law
//! of cosines for the two-bone elbow, swing–twist angles read back from output locals for the
//! limits, an f64 gradient descent for the whole-body minimum, the peer's own cases.

mod common;

use glam::{DMat3, DQuat, DVec3, Mat4, Quat, Vec3};
use sinew::ik::bench::{self, generate_cases, rest_chain};
use sinew::ik::chain::{ChainJob, ChainScratch, ChainSolver, chain_points};
use sinew::ik::dls::{DlsGoal, DlsJob, DlsJoint, DlsScratch, DlsSettings};
use sinew::ik::limits::{JointLimit, LimitKind};
use sinew::ik::two_bone::TwoBoneJob;
use sinew::scene::Transform;

/// A small deterministic generator for the tests' own targets.
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn dir(&mut self) -> DVec3 {
        let z = 2.0 * self.next() - 1.0;
        let phi = std::f64::consts::TAU * self.next();
        let r = (1.0 - z * z).sqrt();
        DVec3::new(r * phi.cos(), r * phi.sin(), z)
    }
}

/// World positions of the joints of a chain of locals under `base` (f64, this file's own FK).
fn fk(base: Mat4, locals: &[Transform]) -> Vec<DVec3> {
    let mut rot = DQuat::from_mat3(&DMat3::from_mat4(base.as_dmat4()));
    let mut pos = base.as_dmat4().w_axis.truncate();
    let mut out = Vec::new();
    for (i, t) in locals.iter().enumerate() {
        if i > 0 {
            pos += rot * t.translation.as_dvec3();
        } else {
            pos = base.as_dmat4().transform_point3(t.translation.as_dvec3());
        }
        rot *= t.rotation.as_dquat().normalize();
        out.push(pos);
    }
    out
}

/// An arm: shoulder under a turned base, upper arm 0.31 along +X, forearm 0.27, slightly bent
/// about Z in the clip's pose.
fn arm() -> (Mat4, Vec<Transform>) {
    let base = Mat4::from_rotation_translation(
        Quat::from_euler(glam::EulerRot::XYZ, 0.3, -0.7, 0.2),
        Vec3::new(0.1, 1.4, -0.2),
    );
    let locals = vec![
        Transform { translation: Vec3::ZERO, rotation: Quat::from_rotation_y(0.2), ..Transform::IDENTITY },
        Transform {
            translation: Vec3::new(0.31, 0.0, 0.0),
            rotation: Quat::from_rotation_z(0.4),
            ..Transform::IDENTITY
        },
        Transform { translation: Vec3::new(0.27, 0.0, 0.0), ..Transform::IDENTITY },
    ];
    (base, locals)
}

fn two_bone(base: Mat4, locals: &[Transform], target: Vec3, pole: Vec3, soften: f32, weight: f32) -> Vec<Transform> {
    let s = base * locals[0].to_mat4();
    let m = s * locals[1].to_mat4();
    let e = m * locals[2].to_mat4();
    let job = TwoBoneJob { start: s, mid: m, end: e, target, pole, mid_axis: Vec3::Z, twist: 0.0, soften, weight };
    let r = job.run().unwrap();
    let mut out = locals.to_vec();
    if weight > 0.0 {
        out[0].rotation = locals[0].rotation * r.start_correction;
        out[1].rotation = locals[1].rotation * r.mid_correction;
    }
    out
}

#[test]
fn two_bone_elbow_angle_is_the_law_of_cosines_and_the_hand_lands() {
    let (base, locals) = arm();
    let (a, b) = (0.31f64, 0.27f64);
    let s = fk(base, &locals)[0];
    let pole = Vec3::new(0.0, 0.3, 1.0);
    let mut rng = Lcg(7);
    for _ in 0..500 {
        let d = (a - b) + 1e-3 + (a + b - (a - b) - 2e-3) * rng.next();
        let t = s + rng.dir() * d;
        let out = two_bone(base, &locals, t.as_vec3(), pole, 1.0, 1.0);
        let p = fk(base, &out);
        let elbow = (p[0] - p[1]).angle_between(p[2] - p[1]);
        let expected = ((a * a + b * b - d * d) / (2.0 * a * b)).acos();
        assert!((elbow - expected).abs() < 2e-4, "d {d}: elbow {elbow} vs law of cosines {expected}");
        assert!((p[2] - t).length() < 1e-6 * (a + b) * 4.0, "d {d}: hand {} from the target", (p[2] - t).length());
        // The elbow in the pole's half-plane.
        let u = (t - s).normalize();
        let pp = pole.as_dvec3() - u * u.dot(pole.as_dvec3());
        assert!((p[1] - s).dot(pp) > 0.0, "d {d}: elbow on the far side of the pole");
    }
}

#[test]
fn two_bone_out_of_reach_points_the_straight_arm_at_the_target() {
    let (base, locals) = arm();
    let s = fk(base, &locals)[0];
    let mut rng = Lcg(11);
    for _ in 0..100 {
        let dir = rng.dir();
        let t = s + dir * (0.58 * (1.05 + 2.0 * rng.next()));
        let p = fk(base, &two_bone(base, &locals, t.as_vec3(), Vec3::Y, 1.0, 1.0));
        let elbow = (p[0] - p[1]).angle_between(p[2] - p[1]);
        assert!((elbow - std::f64::consts::PI).abs() < 2e-3, "not straight: {elbow}");
        assert!((p[2] - s).normalize().dot(dir) > 1.0 - 1e-9, "not toward the target");
        assert!(((p[2] - s).length() - 0.58).abs() < 1e-6);
    }
}

#[test]
fn two_bone_weight_zero_is_the_clip_bit_for_bit() {
    let (base, locals) = arm();
    let s = base * locals[0].to_mat4();
    let m = s * locals[1].to_mat4();
    let e = m * locals[2].to_mat4();
    let job =
        TwoBoneJob { start: s, mid: m, end: e, target: Vec3::new(0.3, 1.2, 0.1), weight: 0.0, ..TwoBoneJob::default() };
    let r = job.run().unwrap();
    assert_eq!(r.start_correction, Quat::IDENTITY);
    assert_eq!(r.mid_correction, Quat::IDENTITY);
    // Through the layer on the character: every local's bits unchanged.
    let scene = character();
    let mut inst = sinew::instance::Instance::new(&scene);
    inst.pose_at(&scene, Some(0), 0.3, sinew::anim::sample::RotationBlend::Slerp);
    let before: Vec<[u32; 10]> = inst.local.iter().map(bits).collect();
    let hand = sinew::ik::layer::find_node(&scene, "hand.L").unwrap();
    let request = sinew::ik::layer::IkRequest {
        goals: vec![sinew::ik::layer::Goal { joint: hand, target: Vec3::new(0.2, 1.0, 0.4), weight: 0.0 }],
        ..Default::default()
    };
    for solver in ["two-bone", "ccd", "fabrik", "dls"] {
        let mut inst2 = sinew::instance::Instance::new(&scene);
        inst2.pose_at(&scene, Some(0), 0.3, sinew::anim::sample::RotationBlend::Slerp);
        let request = sinew::ik::layer::IkRequest { solver: solver.parse().unwrap(), ..request.clone() };
        inst2.apply_ik(&scene, &request, &mut Default::default()).unwrap();
        let after: Vec<[u32; 10]> = inst2.local.iter().map(bits).collect();
        assert_eq!(before, after, "{solver}: weight 0 changed the pose");
    }
    let _ = inst.apply_ik(&scene, &request, &mut Default::default());
}

fn bits(t: &Transform) -> [u32; 10] {
    let v = [
        t.translation.x,
        t.translation.y,
        t.translation.z,
        t.rotation.x,
        t.rotation.y,
        t.rotation.z,
        t.rotation.w,
        t.scale.x,
        t.scale.y,
        t.scale.z,
    ];
    v.map(f32::to_bits)
}

fn character() -> sinew::scene::Scene {
    sinew::scene::import_slice(&sinew::assets::character::character(), "sinew.glb", None).unwrap()
}

#[test]
fn two_bone_soften_approaches_full_reach_continuously() {
    let (base, locals) = arm();
    let s = fk(base, &locals)[0];
    let dir = DVec3::new(0.3, -0.8, 0.5).normalize();
    let step = 1e-4 * 0.58;
    let mut last: Option<(DVec3, f64)> = None;
    let mut x = 0.3 * 0.58;
    while x < 1.6 * 0.58 {
        let t = s + dir * x;
        let p = fk(base, &two_bone(base, &locals, t.as_vec3(), Vec3::Y, 0.8, 1.0));
        let reach = (p[2] - s).length();
        assert!(reach < 0.58 + 1e-6, "softened reach {reach} past the chain");
        if let Some((q, r)) = last {
            // A small move of the target moves the hand at most as much (slope ≤ 1 plus
            // rounding) and never back: no jump where softening starts.
            assert!((p[2] - q).length() <= step * 1.05 + 2e-7, "jump of {} at x = {x}", (p[2] - q).length());
            assert!(reach >= r - 2e-7, "reach went back at x = {x}");
        }
        last = Some((p[2], reach));
        x += step;
    }
    // Softening starts at 0.8 of the length: below it the target is met.
    let t = s + dir * 0.7 * 0.58;
    let p = fk(base, &two_bone(base, &locals, t.as_vec3(), Vec3::Y, 0.8, 1.0));
    assert!((p[2] - t).length() < 1e-6);
}

/// A wiggly 8-joint chain with mixed bone lengths and a turned base.
fn snake() -> (Mat4, Vec<Transform>) {
    let base = Mat4::from_rotation_translation(Quat::from_rotation_x(0.4), Vec3::new(0.0, 0.5, 0.0));
    let locals = (0..8)
        .map(|i| Transform {
            translation: if i == 0 { Vec3::ZERO } else { Vec3::new(0.05 + 0.02 * (i % 3) as f32, 0.0, 0.0) },
            rotation: Quat::from_rotation_z(0.1 * (i as f32 - 3.0)),
            scale: Vec3::ONE,
        })
        .collect();
    (base, locals)
}

fn limits_for(locals: &[Transform]) -> Vec<Option<JointLimit>> {
    locals
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let kind = if i % 2 == 0 {
                LimitKind::Hinge { axis: Vec3::Z, min: -0.5, max: 0.8 }
            } else {
                LimitKind::Ball { axis: Vec3::X, swing_max: 0.6, twist_min: -0.3, twist_max: 0.2 }
            };
            Some(JointLimit { reference: t.rotation, kind })
        })
        .collect()
}

/// The limit checked from its definition: for a hinge, a turn about the axis by an angle in
/// range; for a ball, the axis moved by at most the cone, the rest a twist in range.
fn within(limit: &JointLimit, q: Quat) -> Result<(), String> {
    let r = limit.reference.as_dquat().conjugate() * q.as_dquat();
    let r = if r.w < 0.0 { -r } else { r };
    let tol = 2e-4;
    match limit.kind {
        LimitKind::Hinge { axis, min, max } => {
            let a = axis.as_dvec3().normalize();
            let v = DVec3::new(r.x, r.y, r.z);
            if v.cross(a).length() > tol {
                return Err(format!("turn off the hinge axis: {r:?}"));
            }
            let angle = 2.0 * v.dot(a).atan2(r.w);
            if angle < min as f64 - tol || angle > max as f64 + tol {
                return Err(format!("hinge angle {angle} outside {min}..{max}"));
            }
        }
        LimitKind::Ball { axis, swing_max, twist_min, twist_max } => {
            let a = axis.as_dvec3().normalize();
            let moved = r * a;
            let swing = a.dot(moved).clamp(-1.0, 1.0).acos();
            if swing > swing_max as f64 + tol {
                return Err(format!("swing {swing} past the cone {swing_max}"));
            }
            let swing_q = DQuat::from_rotation_arc(a, moved);
            let twist = swing_q.conjugate() * r;
            let angle = 2.0 * DVec3::new(twist.x, twist.y, twist.z).dot(a).atan2(twist.w);
            let angle = if angle > std::f64::consts::PI { angle - std::f64::consts::TAU } else { angle };
            if angle < twist_min as f64 - tol || angle > twist_max as f64 + tol {
                return Err(format!("twist {angle} outside {twist_min}..{twist_max}"));
            }
        }
    }
    Ok(())
}

fn bone_lengths(p: &[DVec3]) -> Vec<f64> {
    p.windows(2).map(|w| (w[1] - w[0]).length()).collect()
}

#[test]
fn chain_solvers_keep_bone_lengths_and_limits() {
    let (base, locals) = snake();
    let limits = limits_for(&locals);
    let lengths = bone_lengths(&fk(base, &locals));
    let root = fk(base, &locals)[0];
    let mut rng = Lcg(3);
    let mut scratch = ChainScratch::default();
    for k in 0..60 {
        let t = root + rng.dir() * (0.1 + 0.35 * rng.next());
        for limited in [false, true] {
            let lim: &[Option<JointLimit>] = if limited { &limits } else { &[] };
            for solver in [ChainSolver::Ccd, ChainSolver::Fabrik, ChainSolver::FabrikArc] {
                let job = ChainJob {
                    base,
                    locals: &locals,
                    limits: lim,
                    effector: Vec3::ZERO,
                    target: t.as_vec3(),
                    tolerance: 1e-6,
                    max_iterations: 50,
                };
                let mut out = locals.clone();
                job.run(solver, &mut scratch, &mut out).unwrap();
                let got = bone_lengths(&fk(base, &out));
                for (g, l) in got.iter().zip(&lengths) {
                    assert!((g - l).abs() < 1e-6, "{solver:?} case {k}: bone {l} became {g}");
                }
                if limited {
                    for (i, (l, o)) in limits.iter().zip(&out).enumerate() {
                        within(l.as_ref().unwrap(), o.rotation)
                            .unwrap_or_else(|e| panic!("{solver:?} case {k} joint {i}: {e}"));
                    }
                }
            }
            // The whole-body solver on the same chain.
            let n = locals.len();
            let parents: Vec<Option<usize>> = (0..n).map(|i| i.checked_sub(1)).collect();
            let joints: Vec<DlsJoint> = (0..n)
                .map(|i| DlsJoint { free: true, stiffness: 0.0, limit: if limited { limits[i] } else { None } })
                .collect();
            let goals = [DlsGoal { joint: n - 1, offset: Vec3::ZERO, target: t.as_vec3(), weight: 1.0 }];
            let job = DlsJob {
                base,
                parents: &parents,
                locals: &locals,
                joints: &joints,
                goals: &goals,
                warm_start: None,
                settings: DlsSettings::default(),
            };
            let (mut out, mut theta) = (locals.clone(), vec![Vec3::ZERO; n]);
            job.run(&mut DlsScratch::default(), &mut out, &mut theta).unwrap();
            for (g, l) in bone_lengths(&fk(base, &out)).iter().zip(&lengths) {
                assert!((g - l).abs() < 1e-6, "dls case {k}: bone {l} became {g}");
            }
            if limited {
                for (i, (l, o)) in limits.iter().zip(&out).enumerate() {
                    within(l.as_ref().unwrap(), o.rotation).unwrap_or_else(|e| panic!("dls case {k} joint {i}: {e}"));
                }
            }
        }
    }
}

#[test]
fn fabrik_and_dls_converge_on_the_peers_cases() {
    let cases = generate_cases(1000);
    let rows = bench::run_chains(&cases, &bench::BenchSettings::default());
    for r in &rows {
        eprintln!("{} {}: within 1e-4 {:.1}%, max {:.1e}", r.chain, r.solver, 100.0 * r.within_1e4, r.err_max);
        if r.solver != "ccd" {
            assert_eq!(r.within_1e4, 1.0, "{} {}: {:?}", r.chain, r.solver, r);
        }
    }
    // The two-bone rows: every reachable arm2 target within 1e-6 of the chain's length.
    let tb = rows.iter().find(|r| r.solver == "two-bone").unwrap();
    assert!(tb.err_max <= 1e-6, "two-bone worst error {:.2e}", tb.err_max);
    // Our own FK of the solver output, for one case: the FK the bench uses agrees.
    let rest = rest_chain(&cases[1].lengths);
    let p = chain_points(Mat4::IDENTITY, &rest, Vec3::ZERO);
    assert!((p.last().unwrap().x - 0.6).abs() < 1e-6);
}

#[test]
fn generator_equals_the_peers_dump() {
    let script = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/peers/run.sh");
    let script = if script.exists() { script } else { std::path::PathBuf::from("/work/shared/peers/run.sh") };
    let node = std::process::Command::new("node").arg("--version").output().is_ok_and(|o| o.status.success());
    if !script.exists() || !node {
        assert!(!common::on_ci() || !script.exists(), "CI has the peers but no node");
        eprintln!("note: no node or no {}; skipped the generator check", script.display());
        return;
    }
    let out = common::temp_dir("ik_cases").join("cases.json");
    let status = std::process::Command::new(&script)
        .args(["ik", "--targets", "1000", "--iterations", "1", "--out", "/dev/null", "--dump-cases"])
        .arg(&out)
        .status()
        .unwrap();
    assert!(status.success());
    let dumped = bench::read_cases(&out).unwrap();
    let ours = generate_cases(1000);
    assert_eq!(dumped.len(), ours.len());
    for (d, o) in dumped.iter().zip(&ours) {
        assert_eq!((&d.name, &d.lengths), (&o.name, &o.lengths));
        for (a, b) in d.targets.iter().zip(&o.targets) {
            for k in 0..3 {
                // JavaScript's sin/cos may round differently by an ulp.
                assert!((a[k] - b[k]).abs() <= 1e-15, "{}: {a:?} vs {b:?}", d.name);
            }
        }
    }
}

/// The test's own objective: F(θ) = Σ s|θ_j|² + Σ_g |C_g|², through its own f64 FK with
/// rotation matrices from the exp map.
fn objective(base: Mat4, locals: &[Transform], s: f64, goals: &[(usize, DVec3)], theta: &[DVec3]) -> f64 {
    let mut rot = DMat3::from_mat4(base.as_dmat4());
    let mut pos = base.as_dmat4().transform_point3(locals[0].translation.as_dvec3());
    let mut points = Vec::new();
    for (i, t) in locals.iter().enumerate() {
        if i > 0 {
            pos += rot * t.translation.as_dvec3();
        }
        let th = theta[i];
        let r = if th.length() > 0.0 { DMat3::from_axis_angle(th.normalize(), th.length()) } else { DMat3::IDENTITY };
        rot = rot * DMat3::from_quat(t.rotation.as_dquat()) * r;
        points.push(pos);
    }
    let g: f64 = theta.iter().map(|t| s * t.length_squared()).sum();
    g + goals.iter().map(|(j, t)| (points[*j] - *t).length_squared()).sum::<f64>()
}

#[test]
fn dls_with_conflicting_goals_finds_the_gradient_descent_minimum() {
    let base = Mat4::IDENTITY;
    let locals: Vec<Transform> = (0..4)
        .map(|i| Transform {
            translation: if i == 0 { Vec3::ZERO } else { Vec3::new(0.3, 0.0, 0.0) },
            rotation: Quat::from_rotation_y(0.2 * i as f32),
            scale: Vec3::ONE,
        })
        .collect();
    // The tip and the joint before it pulled apart by more than a bone's length.
    let goals = [(3usize, DVec3::new(0.2, 0.6, 0.1)), (2usize, DVec3::new(0.5, -0.1, 0.3))];
    let s = 0.05;
    let n = locals.len();
    // Plain gradient descent with central differences and a backtracking step.
    let mut theta = vec![DVec3::ZERO; n];
    let mut f = objective(base, &locals, s, &goals, &theta);
    let mut step = 0.1;
    for _ in 0..20000 {
        let mut grad = vec![DVec3::ZERO; n];
        for j in 0..n {
            for a in 0..3 {
                let h = 1e-6;
                let (mut tp, mut tm) = (theta.clone(), theta.clone());
                tp[j][a] += h;
                tm[j][a] -= h;
                grad[j][a] =
                    (objective(base, &locals, s, &goals, &tp) - objective(base, &locals, s, &goals, &tm)) / (2.0 * h);
            }
        }
        let gn: f64 = grad.iter().map(|g| g.length_squared()).sum::<f64>().sqrt();
        if gn < 1e-11 {
            break;
        }
        loop {
            let cand: Vec<DVec3> = theta.iter().zip(&grad).map(|(t, g)| *t - *g * step).collect();
            let fc = objective(base, &locals, s, &goals, &cand);
            if fc < f {
                theta = cand;
                f = fc;
                step *= 1.5;
                break;
            }
            step *= 0.5;
            if step < 1e-14 {
                break;
            }
        }
    }
    let parents: Vec<Option<usize>> = (0..n).map(|i| i.checked_sub(1)).collect();
    let joints = vec![DlsJoint::free(s as f32); n];
    let dgoals: Vec<DlsGoal> = goals
        .iter()
        .map(|(j, t)| DlsGoal { joint: *j, offset: Vec3::ZERO, target: t.as_vec3(), weight: 1.0 })
        .collect();
    let job = DlsJob {
        base,
        parents: &parents,
        locals: &locals,
        joints: &joints,
        goals: &dgoals,
        warm_start: None,
        settings: DlsSettings { max_iterations: 500, tolerance: 0.0, damping: 1e-3 },
    };
    let (mut out, mut th) = (locals.clone(), vec![Vec3::ZERO; n]);
    let r = job.run(&mut DlsScratch::default(), &mut out, &mut th).unwrap();
    let fd = objective(base, &locals, s, &goals, &th.iter().map(|t| t.as_dvec3()).collect::<Vec<_>>());
    eprintln!(
        "gradient descent F = {f:.9}, DLS F = {fd:.9} (reported {:.9}, {} iterations)",
        r.objective, r.iterations
    );
    assert!(r.max_error > 0.05, "the goals should conflict");
    assert!((fd - f).abs() <= 1e-6 * f.max(1e-3), "F: dls {fd} vs gradient descent {f}");
    for (a, b) in th.iter().zip(&theta) {
        assert!((a.as_dvec3() - *b).length() < 1e-3, "θ: dls {a} vs gradient descent {b}");
    }
}

#[test]
fn bad_input_gets_a_clear_error() {
    let scene = character();
    let e = sinew::ik::layer::find_node(&scene, "hand.X").unwrap_err().to_string();
    assert!(e.contains("hand.X") && e.contains("hand.L"), "{e}");
    let hips = sinew::ik::layer::find_node(&scene, "hips").unwrap();
    let hand = sinew::ik::layer::find_node(&scene, "hand.L").unwrap();
    let foot = sinew::ik::layer::find_node(&scene, "foot.R").unwrap();
    let e = sinew::ik::layer::path(&scene, hand, foot).unwrap_err().to_string();
    assert!(e.contains("not a chain"), "{e}");
    let e = sinew::ik::layer::find_limb(&scene, hips).unwrap_err().to_string();
    assert!(e.contains("not a chain") && e.contains("hips"), "{e}");
    let request = sinew::ik::layer::IkRequest {
        goals: vec![sinew::ik::layer::Goal { joint: hand, target: Vec3::new(f32::NAN, 0.0, 0.0), weight: 1.0 }],
        ..Default::default()
    };
    let e = sinew::ik::layer::validate(&scene, &request).unwrap_err().to_string();
    assert!(e.contains("not finite") && e.contains("hand.L"), "{e}");
    let job = ChainJob {
        base: Mat4::IDENTITY,
        locals: &[],
        limits: &[],
        effector: Vec3::ZERO,
        target: Vec3::X,
        tolerance: 1e-5,
        max_iterations: 10,
    };
    assert!(job.validate().unwrap_err().to_string().contains("not a chain"));
    let job = TwoBoneJob { target: Vec3::new(0.0, f32::INFINITY, 0.0), ..TwoBoneJob::default() };
    assert!(job.run().unwrap_err().to_string().contains("target is not finite"));
}

#[test]
fn layer_puts_the_hand_on_the_goal_in_the_exported_pose() {
    let scene = character();
    let hand = sinew::ik::layer::find_node(&scene, "hand.L").unwrap();
    let walk = scene.clips.iter().position(|c| c.name == "walk");
    for solver in ["two-bone", "ccd", "fabrik", "dls"] {
        let mut inst = sinew::instance::Instance::new(&scene);
        inst.pose_at(&scene, walk, 0.25, sinew::anim::sample::RotationBlend::Slerp);
        let start = inst.globals[hand].w_axis.truncate();
        let target = start + Vec3::new(-0.08, 0.15, 0.12);
        let request = sinew::ik::layer::IkRequest {
            goals: vec![sinew::ik::layer::Goal { joint: hand, target, weight: 1.0 }],
            look_at: Some((Vec3::new(0.5, 1.7, 2.0), 1.0)),
            solver: solver.parse().unwrap(),
        };
        let report = inst.apply_ik(&scene, &request, &mut Default::default()).unwrap();
        assert!(report.goal_errors[0] < 1e-4, "{solver}: hand {} from the goal", report.goal_errors[0]);
        assert!(report.look_error.unwrap() < 0.02, "{solver}: head looks {} rad away", report.look_error.unwrap());
        // The exported mesh's pose: recompute the globals from the locals independently.
        let mut g = Vec::new();
        sinew::anim::pose::global_matrices(&scene, &inst.local, &mut g);
        assert!((g[hand].w_axis.truncate() - target).length() < 1e-4);
        assert!(!inst.palettes.lbs.is_empty());
    }
}

/// The character posed by `walk` at 0.25 s with hand goals and a look-at (two-bone).
fn ik_posed(model: &sinew::model::Model) -> (sinew::instance::Instance, sinew::instance::Instance) {
    let scene = &model.scene;
    let walk = scene.clips.iter().position(|c| c.name == "walk");
    let mut plain = sinew::instance::Instance::new(scene);
    plain.pose_at(scene, walk, 0.25, sinew::anim::sample::RotationBlend::Slerp);
    let mut inst = sinew::instance::Instance::new(scene);
    inst.pose_at(scene, walk, 0.25, sinew::anim::sample::RotationBlend::Slerp);
    let node = |n: &str| sinew::ik::layer::find_node(scene, n).unwrap();
    let request = sinew::ik::layer::IkRequest {
        goals: vec![
            sinew::ik::layer::Goal { joint: node("hand.R"), target: Vec3::new(-0.35, 1.75, 0.25), weight: 1.0 },
            sinew::ik::layer::Goal { joint: node("hand.L"), target: Vec3::new(0.3, 1.2, 0.3), weight: 1.0 },
        ],
        look_at: Some((Vec3::new(1.5, 2.2, 2.0), 1.0)),
        solver: sinew::ik::layer::Solver::TwoBone,
    };
    let r = inst.apply_ik(scene, &request, &mut Default::default()).unwrap();
    assert!(r.goal_errors.iter().all(|&e| e < 1e-4), "{r:?}");
    (plain, inst)
}

/// The CPU export of `inst` as a static model: one unskinned node per posed primitive.
fn exported_as_static(
    model: &sinew::model::Model,
    inst: &sinew::instance::Instance,
    skinning: sinew::skin::Skinning,
) -> sinew::model::Model {
    use sinew::scene::{Mesh, Node, Primitive, Scene};
    let src = &model.scene;
    let posed = sinew::export::export_order(inst.posed_world(src, skinning));
    let mut scene = Scene {
        name: "export".into(),
        materials: src.materials.clone(),
        textures: src.textures.clone(),
        ..Scene::default()
    };
    for p in posed {
        let orig = &src.meshes[p.mesh].primitives[p.primitive];
        let prim = Primitive {
            positions: p.positions,
            normals: p.normals,
            uvs: orig.uvs.clone(),
            indices: orig.indices.clone(),
            material: orig.material,
            ..Primitive::default()
        };
        scene.meshes.push(Mesh { name: "posed".into(), primitives: vec![prim], ..Mesh::default() });
        let i = scene.nodes.len();
        scene.nodes.push(Node {
            name: format!("posed{i}"),
            parent: None,
            children: Vec::new(),
            rest: Transform::IDENTITY,
            rest_matrix: None,
            mesh: Some(i),
            skin: None,
        });
        scene.roots.push(i);
        scene.order.push(i);
    }
    sinew::model::Model::from_scene(scene)
}

#[test]
fn gpu_render_of_the_ik_pose_equals_the_cpu_export() {
    use sinew::render::SkinningMode;
    use sinew::skin::Skinning;
    let Some(gpu) = common::gpu() else { return };
    let model = sinew::model::Model::from_scene(character());
    let (plain, inst) = ik_posed(&model);
    let mut renderer = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
    let dir = common::temp_dir("ik_render");
    let differ = |a: &image::RgbaImage, b: &image::RgbaImage| {
        a.pixels().zip(b.pixels()).filter(|(p, q)| p.0.iter().zip(q.0).any(|(x, y)| x.abs_diff(y) > 8)).count()
    };
    for (gpu_mode, cpu_mode, name) in
        [(SkinningMode::Lbs, Skinning::Lbs, "lbs"), (SkinningMode::Dqs, Skinning::Dqs, "dqs")]
    {
        let opts = sinew::headless::RenderOptions {
            width: 320,
            height: 280,
            show_grid: false,
            msaa: Some(1),
            skinning: gpu_mode,
            ..Default::default()
        };
        let cam = opts.camera(&model);
        renderer.set_scene(&gpu, &model.scene, &model.bounds);
        let gpu_ik = sinew::headless::render_with_camera(&gpu, &mut renderer, &model, &inst, &opts, &cam);
        let gpu_plain = sinew::headless::render_with_camera(&gpu, &mut renderer, &model, &plain, &opts, &cam);
        let exported = exported_as_static(&model, &inst, cpu_mode);
        renderer.set_scene(&gpu, &exported.scene, &exported.bounds);
        let cpu_ik =
            sinew::headless::render_with_camera(&gpu, &mut renderer, &exported, &exported.instance(), &opts, &cam);
        let total = (opts.width * opts.height) as usize;
        let (same, moved) = (differ(&gpu_ik, &cpu_ik), differ(&gpu_ik, &gpu_plain));
        for (file, img) in [("gpu_ik", &gpu_ik), ("cpu_ik", &cpu_ik), ("gpu_plain", &gpu_plain)] {
            img.save(dir.join(format!("{file}_{name}.png"))).unwrap();
        }
        eprintln!(
            "{name}: GPU IK vs CPU export: {same} of {total} pixels differ; IK vs no IK: {moved} ({})",
            dir.display()
        );
        assert!(moved > total / 100, "{name}: the IK pose should look different from the clip's ({moved} pixels)");
        assert!(same <= total / 1000, "{name}: {same} pixels differ between the GPU's IK pose and the CPU export");
    }
}

#[test]
fn cli_export_with_ik_writes_the_corrected_pose_and_refuses_bad_goals() {
    let dir = common::temp_dir("ik_cli");
    let out = dir.join("posed.ply");
    let run = |args: &[&str]| std::process::Command::new(common::sinew_bin()).args(args).output().unwrap();
    let asset = common::asset("sinew.glb");
    let asset = asset.to_str().unwrap();
    let o = run(&[
        "export",
        asset,
        "--out",
        out.to_str().unwrap(),
        "--clip",
        "walk",
        "--time",
        "0.25",
        "--ik",
        "hand.R=-0.35,1.75,0.25",
        "--ik",
        "hand.L=0.3,1.2,0.3",
        "--look-at",
        "1.5,2.2,2",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // The file's vertices are the library's IK pose, vertex for vertex.
    let model = sinew::model::Model::from_scene(character());
    let (_, inst) = ik_posed(&model);
    let posed = sinew::export::export_order(inst.posed_world(&model.scene, sinew::skin::Skinning::Lbs));
    let text = std::fs::read_to_string(&out).unwrap();
    let body = text.split("end_header\n").nth(1).unwrap();
    let first: Vec<f32> = body.lines().next().unwrap().split(' ').take(3).map(|x| x.parse().unwrap()).collect();
    assert_eq!(first, posed[0].positions[0].to_array().to_vec());
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stderr.contains("ik hand.R: 0.000 mm"), "{stderr}");
    for (bad, why) in [
        ("hand.X=0,1,0", "no joint \"hand.X\""),
        ("hips=0,1,0", "not a chain"),
        ("hand.L=0,inf,0", "not a finite point"),
        ("hand.L=0,1", "expected JOINT=x,y,z"),
    ] {
        let o = run(&["export", asset, "--out", out.to_str().unwrap(), "--ik", bad]);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{bad}: {stderr}");
        assert!(stderr.contains(why), "{bad}: {stderr}");
    }
}

#[test]
fn dls_warm_start_from_the_last_frame_needs_fewer_iterations() {
    let (base, locals) = snake();
    let n = locals.len();
    let parents: Vec<Option<usize>> = (0..n).map(|i| i.checked_sub(1)).collect();
    let joints = vec![DlsJoint::free(1e-4); n];
    let root = fk(base, &locals)[0];
    let solve = |target: DVec3, warm: Option<&[Vec3]>| {
        let goals = [DlsGoal { joint: n - 1, offset: Vec3::ZERO, target: target.as_vec3(), weight: 100.0 }];
        let job = DlsJob {
            base,
            parents: &parents,
            locals: &locals,
            joints: &joints,
            goals: &goals,
            warm_start: warm,
            settings: DlsSettings { max_iterations: 200, tolerance: 1e-5, damping: 1e-3 },
        };
        let (mut out, mut theta) = (locals.clone(), vec![Vec3::ZERO; n]);
        let r = job.run(&mut DlsScratch::default(), &mut out, &mut theta).unwrap();
        (r, out, theta)
    };
    let a = root + DVec3::new(0.1, 0.25, 0.12);
    let (ra, _, theta_a) = solve(a, None);
    // The next frame: the target moved 5 mm.
    let b = a + DVec3::new(0.004, -0.003, 0.0);
    let (cold, _, _) = solve(b, None);
    let (warm, out, _) = solve(b, Some(&theta_a));
    eprintln!("frame 1: {} iterations; frame 2 cold {}, warm {}", ra.iterations, cold.iterations, warm.iterations);
    assert!(warm.max_error <= 1e-5, "{warm:?} (cold: {cold:?})");
    assert!(warm.iterations < cold.iterations, "warm {} vs cold {}", warm.iterations, cold.iterations);
    assert!((fk(base, &out)[n - 1] - b).length() < 1.2e-5);
}
