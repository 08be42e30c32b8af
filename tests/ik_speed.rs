//! The fast IK paths against slower ones that share none of their code: the packed (4-lane)
//! two-bone and aim solves against the scalar jobs, the packed crowd against one character at
//! a time, and every reach checked through a forward kinematics in f64 written here.

use glam::{DMat4, DQuat, DVec3, Mat4, Quat, Vec3, Vec4};
use sinew::ik::aim::AimJob;
use sinew::ik::chain::{ChainJob, ChainScratch, ChainSolver};
use sinew::ik::packed::{AimJob4, Q4, TwoBoneJob4, V3x4};
use sinew::ik::two_bone::TwoBoneJob;
use sinew::scene::Transform;

/// xorshift64*, uniform in [0, 1).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        ((self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 40) as f32) / (1u64 << 24) as f32
    }

    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.next()
    }

    /// A uniformly distributed unit vector.
    fn dir(&mut self) -> Vec3 {
        let z = self.range(-1.0, 1.0);
        let phi = self.range(0.0, std::f32::consts::TAU);
        let r = (1.0 - z * z).sqrt();
        Vec3::new(r * phi.cos(), r * phi.sin(), z)
    }

    fn rotation(&mut self) -> Quat {
        Quat::from_axis_angle(self.dir(), self.range(0.0, std::f32::consts::TAU))
    }
}

/// The world matrices of `locals` under `base`, in f64 (T·R·S, parent first).
fn fk(base: Mat4, locals: &[Transform]) -> Vec<DMat4> {
    let mut g = base.as_dmat4();
    locals
        .iter()
        .map(|t| {
            let r =
                DQuat::from_xyzw(t.rotation.x as f64, t.rotation.y as f64, t.rotation.z as f64, t.rotation.w as f64);
            g *= DMat4::from_scale_rotation_translation(t.scale.as_dvec3(), r.normalize(), t.translation.as_dvec3());
            g
        })
        .collect()
}

/// The largest component difference of two rotations (sign-aligned).
fn quat_diff(a: Quat, b: Quat) -> f32 {
    let b = if a.dot(b) < 0.0 { -b } else { b };
    (Vec4::from(a) - Vec4::from(b)).abs().max_element()
}

/// A random three-joint limb: a base, then start, mid and end locals with bones of unequal
/// lengths, random rotations and a uniform scale on the base.
/// Near the origin (as the peer's arm2 case is): f32 coordinates of a limb far from the origin
/// carry rounding of their own magnitude, which no solver can take below 1e-6 of a short limb.
fn random_limb(rng: &mut Rng) -> (Mat4, [Transform; 3]) {
    let base = Mat4::from_scale_rotation_translation(
        Vec3::splat(rng.range(0.5, 2.0)),
        rng.rotation(),
        rng.dir() * rng.range(0.0, 0.3),
    );
    let bone = |rng: &mut Rng, len: f32| Transform {
        translation: rng.dir() * len,
        rotation: rng.rotation(),
        scale: Vec3::ONE,
    };
    let start = Transform { translation: rng.dir() * 0.2, rotation: rng.rotation(), scale: Vec3::ONE };
    let (a, b) = (rng.range(0.2, 1.0), rng.range(0.2, 1.0));
    (base, [start, bone(rng, a), bone(rng, b)])
}

fn job_of(base: Mat4, limb: &[Transform; 3], rng: &mut Rng, reach: f32) -> TwoBoneJob {
    let g: Vec<Mat4> = fk(base, limb).iter().map(|m| m.as_mat4()).collect();
    let chain = (g[1].w_axis - g[0].w_axis).length() + (g[2].w_axis - g[1].w_axis).length();
    let target = g[0].w_axis.truncate() + rng.dir() * chain * reach;
    let pick = |rng: &mut Rng, p: f32, a: f32, b: f32| {
        let r = rng.range(a, b);
        if rng.next() < p { a } else { r }
    };
    TwoBoneJob {
        start: g[0],
        mid: g[1],
        end: g[2],
        target,
        pole: rng.dir(),
        // Across the bend as the layer takes it, tilted so the bones are not perpendicular.
        mid_axis: {
            let (s, m, e) = (g[0].w_axis.truncate(), g[1].w_axis.truncate(), g[2].w_axis.truncate());
            let across = (e - m).cross(s - m).normalize();
            g[1].inverse().transform_vector3(across + 0.3 * rng.dir()).normalize()
        },
        twist: pick(rng, 0.7, 0.0, 3.0),
        soften: pick(rng, 0.7, 1.0, 0.8),
        weight: pick(rng, 0.7, 1.0, 0.0),
    }
}

#[test]
fn packed_two_bone_matches_the_scalar_solve_lane_by_lane() {
    let mut rng = Rng(0x5eed_1234_abcd_0001);
    let (mut worst, mut compared) = (0.0f32, 0);
    for _ in 0..500 {
        let jobs: [TwoBoneJob; 4] = std::array::from_fn(|_| {
            let (base, limb) = random_limb(&mut rng);
            let reach = rng.range(0.05, 1.3);
            job_of(base, &limb, &mut rng, reach)
        });
        let out = TwoBoneJob4::from_jobs(&jobs).solve();
        for (i, job) in jobs.iter().enumerate() {
            let r = job.run().expect("valid job");
            let x = (job.target - job.start.w_axis.truncate()).length();
            let chain = (job.mid.w_axis - job.start.w_axis).length() + (job.end.w_axis - job.mid.w_axis).length();
            // Near full reach (and full fold) the bend is ill-conditioned (d acos(k)/dk = 1/sin): f32 noise in
            // either path moves the rotations by 1e-4 while both reach. Not compared there.
            let fold =
                ((job.mid.w_axis - job.start.w_axis).length() - (job.end.w_axis - job.mid.w_axis).length()).abs();
            if (0.97 * chain..1.03 * chain).contains(&x) || x < fold + 0.03 * chain {
                continue;
            }
            let d = quat_diff(r.start_correction, out.start_correction.lane(i))
                .max(quat_diff(r.mid_correction, out.mid_correction.lane(i)));
            let u = (job.target - job.start.w_axis.truncate()).normalize();
            let pole_perp = (job.pole - u * u.dot(job.pole)).length();
            let (_, rs, _) = job.start.to_scale_rotation_translation();
            let w = rs * r.start_correction * rs.inverse();
            let m1 = w * (job.mid.w_axis - job.start.w_axis).truncate();
            let mid_perp = (m1 - u * u.dot(m1)).length() / chain;
            // A mid joint (nearly) on the start→target line has no half-plane to keep: the
            // twist about that line is f32 noise over its distance from it.
            if mid_perp < 0.01 {
                continue;
            }
            compared += 1;
            worst = worst.max(d);
            assert!(d < 5e-5, "lane {i}: {d:.2e}, pole ⊥ {pole_perp:.2e}, mid ⊥ {mid_perp:.2e}, x/chain {}", x / chain);
            if job.soften >= 1.0 {
                assert_eq!(r.reached, out.reached.test(i), "lane {i}: reached ({job:?})");
            }
        }
    }
    println!("packed vs scalar two-bone: largest quaternion component difference {worst:.2e} ({compared} of 2000)");
    assert!(compared > 1500);
}

/// Applies corrections to the limb's locals and returns |end − target| / chain in f64.
fn reach_error(base: Mat4, limb: &[Transform; 3], target: Vec3, start_c: Quat, mid_c: Quat) -> f64 {
    let mut l = *limb;
    l[0].rotation *= start_c;
    l[1].rotation *= mid_c;
    let g = fk(base, &l);
    let p: Vec<DVec3> = fk(base, limb).iter().map(|m| m.w_axis.truncate()).collect();
    let chain = (p[1] - p[0]).length() + (p[2] - p[1]).length();
    (g[2].w_axis.truncate() - target.as_dvec3()).length() / chain
}

#[test]
fn packed_and_scalar_two_bone_reach_every_reachable_target_within_1e6_of_the_chain() {
    let mut rng = Rng(0x5eed_0000_2222_0002);
    let (mut worst_s, mut worst_p) = (0.0f64, 0.0f64);
    for _ in 0..1000 {
        let limbs: [(Mat4, [Transform; 3]); 4] = std::array::from_fn(|_| random_limb(&mut rng));
        let jobs: [TwoBoneJob; 4] = std::array::from_fn(|i| {
            let reach = rng.range(0.15, 0.95);
            let mut j = job_of(limbs[i].0, &limbs[i].1, &mut rng, reach);
            (j.twist, j.soften, j.weight) = (0.0, 1.0, 1.0);
            // The hinge across both bones (as the layer takes it from the clip's bend), so
            // every distance between |a − b| and a + b is in reach.
            let (s, m, e) = (j.start.w_axis.truncate(), j.mid.w_axis.truncate(), j.end.w_axis.truncate());
            j.mid_axis = j.mid.inverse().transform_vector3((e - m).cross(s - m)).normalize();
            j
        });
        let out = TwoBoneJob4::from_jobs(&jobs).solve();
        for (i, (job, (base, limb))) in jobs.iter().zip(&limbs).enumerate() {
            // Reachable: between |a − b| and a + b, away from both ends.
            let p: Vec<Vec3> = [job.start, job.mid, job.end].iter().map(|m| m.w_axis.truncate()).collect();
            let (a, b) = ((p[1] - p[0]).length(), (p[2] - p[1]).length());
            let x = (job.target - p[0]).length();
            if x < (a - b).abs() + 1e-3 * (a + b) {
                continue;
            }
            let r = job.solve();
            let es = reach_error(*base, limb, job.target, r.start_correction, r.mid_correction);
            let ep = reach_error(*base, limb, job.target, out.start_correction.lane(i), out.mid_correction.lane(i));
            (worst_s, worst_p) = (worst_s.max(es), worst_p.max(ep));
            assert!(r.reached && out.reached.test(i), "lane {i} not reached ({job:?})");
        }
    }
    println!("worst reach error / chain: scalar {worst_s:.2e}, packed {worst_p:.2e}");
    assert!(worst_s <= 1e-6 && worst_p <= 1e-6, "scalar {worst_s:.2e}, packed {worst_p:.2e}");
}

#[test]
fn packed_aim_matches_the_scalar_aim_lane_by_lane() {
    let mut rng = Rng(0x5eed_aaaa_0000_0003);
    for _ in 0..500 {
        let jobs: [AimJob; 4] = std::array::from_fn(|_| AimJob {
            joint: Mat4::from_scale_rotation_translation(
                Vec3::splat(rng.range(0.5, 2.0)),
                rng.rotation(),
                rng.dir() * rng.range(0.0, 2.0),
            ),
            target: rng.dir() * rng.range(0.1, 4.0),
            forward: rng.dir(),
            up: rng.dir(),
            pole: rng.dir(),
            offset: if rng.next() < 0.5 { Vec3::ZERO } else { rng.dir() * rng.range(0.0, 0.3) },
            twist: if rng.next() < 0.7 { 0.0 } else { rng.range(-3.0, 3.0) },
            weight: if rng.next() < 0.7 { 1.0 } else { rng.next() },
        });
        let lanes = |f: fn(&AimJob) -> Vec3| V3x4::from_lanes(std::array::from_fn(|i| f(&jobs[i])));
        let col = |c: usize| V3x4::from_lanes(std::array::from_fn(|i| jobs[i].joint.col(c).truncate()));
        let packed = AimJob4 {
            position: lanes(|j| j.joint.w_axis.truncate()),
            axes: [col(0), col(1), col(2)],
            target: lanes(|j| j.target),
            forward: lanes(|j| j.forward),
            up: lanes(|j| j.up),
            offset: lanes(|j| j.offset),
            pole: lanes(|j| j.pole),
            twist: Vec4::from_array(jobs.each_ref().map(|j| j.twist)),
            weight: Vec4::from_array(jobs.each_ref().map(|j| j.weight)),
        };
        let (c, reached) = packed.solve();
        for (i, job) in jobs.iter().enumerate() {
            let r = job.run().expect("valid aim");
            assert!(quat_diff(r.correction, c.lane(i)) < 1e-4, "lane {i}: {r:?} vs {:?} ({job:?})", c.lane(i));
            assert_eq!(r.reached, reached.test(i), "lane {i}");
        }
    }
}

#[test]
fn packed_crowd_matches_one_character_at_a_time_and_reaches_its_goals() {
    use sinew::ik::bench::{crowd, solve_crowd};
    let (scene, plan, chars) = crowd(37).expect("the project's character");
    let mut packed = chars.clone();
    let mut scalar = chars.clone();
    solve_crowd(&scene, &plan, &mut packed, true);
    solve_crowd(&scene, &plan, &mut scalar, false);
    let (mut d_rot, mut d_head, mut d_fk, mut worst_reach, mut compared) = (0.0f32, 0.0f32, 0.0f64, 0.0f64, 0);
    let world = |locals: &[Transform]| {
        let mut g = vec![DMat4::IDENTITY; scene.nodes.len()];
        for &n in &scene.order {
            let parent = scene.nodes[n].parent.map_or(DMat4::IDENTITY, |q| g[q]);
            g[n] = parent * fk(Mat4::IDENTITY, &locals[n..n + 1])[0];
        }
        g
    };
    let head = sinew::ik::layer::find_head(&scene).expect("a head");
    for ((p, s), c) in packed.iter().zip(&scalar).zip(&chars) {
        // The refreshed globals are those of the new locals (f64 through the hierarchy here).
        let (gp, gs) = (world(&p.locals), world(&s.locals));
        for (a, b) in p.globals.iter().zip(&gp) {
            d_fk = d_fk.max((a.as_dmat4() - *b).to_cols_array().iter().fold(0.0, |m: f64, x| m.max(x.abs())));
        }
        d_head = d_head.max(quat_diff(p.locals[head].rotation, s.locals[head].rotation));
        for (limb, target) in plan.limbs().iter().zip(p.targets) {
            let chain = |g: &[DMat4]| {
                (g[limb.mid].w_axis - g[limb.start].w_axis).length()
                    + (g[limb.end].w_axis - g[limb.mid].w_axis).length()
            };
            let l = chain(&gp);
            let x = (target.as_dvec3() - gp[limb.start].w_axis.truncate()).length();
            if x < 0.999 * l {
                for g in [&gp, &gs] {
                    worst_reach = worst_reach.max((g[limb.end].w_axis.truncate() - target.as_dvec3()).length() / l);
                }
            }
            // Near full reach, or from a nearly straight clip pose (where the bend's plane is
            // f32 noise), the knee angle is ill-conditioned (d acos(k)/dk = 1/sin): both
            // paths reach, but their rotations may differ by 1e-4. Compared elsewhere.
            let g = &c.clip_globals;
            let (s0, m0, e0) = (g[limb.start].w_axis, g[limb.mid].w_axis, g[limb.end].w_axis);
            let line = (e0 - s0).truncate().normalize();
            let off = (m0 - s0).truncate() - line * line.dot((m0 - s0).truncate());
            if x < 0.98 * l && off.length() > 0.01 * l as f32 {
                compared += 1;
                for n in [limb.start, limb.mid] {
                    d_rot = d_rot.max(quat_diff(p.locals[n].rotation, s.locals[n].rotation));
                }
            }
        }
    }
    println!(
        "packed vs scalar crowd: limb rotations {d_rot:.2e} ({compared} of {} limbs well-conditioned), head \
         {d_head:.2e}; globals vs f64 FK of the locals {d_fk:.2e}; reach error / chain {worst_reach:.2e}",
        4 * chars.len()
    );
    assert!(compared >= chars.len(), "only {compared} limbs compared");
    assert!(d_rot < 1e-5, "limb rotations differ by {d_rot:.2e}");
    assert!(d_head < 1e-5, "head rotations differ by {d_head:.2e}");
    assert!(d_fk < 1e-5, "globals and locals disagree by {d_fk:.2e}");
    assert!(worst_reach <= 1e-6, "a limb ends {worst_reach:.2e} of its chain from its goal");
}

/// A chain of `n` bones of random unequal lengths along random directions, random rotations.
fn random_chain(rng: &mut Rng, n: usize) -> Vec<Transform> {
    (0..n)
        .map(|i| Transform {
            translation: if i == 0 { Vec3::ZERO } else { rng.dir() * rng.range(0.05, 1.0) },
            rotation: rng.rotation(),
            scale: Vec3::ONE,
        })
        .collect()
}

#[test]
fn fabrik_arc_reaches_random_targets_on_random_unequal_chains() {
    let mut rng = Rng(0x5eed_cccc_0000_0004);
    let mut scratch = ChainScratch::default();
    let mut worst = 0.0f64;
    for k in 0..400 {
        let n = [2, 3, 5, 8, 20][k % 5] + 1;
        let locals = random_chain(&mut rng, n);
        let effector = rng.dir() * rng.range(0.05, 1.0);
        let base = Mat4::from_rotation_translation(rng.rotation(), rng.dir());
        // Segments: the joint offsets after the first, then the effector.
        let lens: Vec<f32> = locals[1..].iter().map(|t| t.translation.length()).chain([effector.length()]).collect();
        let total: f32 = lens.iter().sum();
        let longest = lens.iter().copied().fold(0.0, f32::max);
        // Reachable: within the total length and outside the hole the longest bone leaves.
        let inner = (2.0 * longest - total).max(0.0);
        let root = base.transform_point3(locals[0].translation);
        let target = root + rng.dir() * rng.range(inner + 0.02 * total, 0.98 * total);
        let mut out = locals.clone();
        let job = ChainJob {
            base,
            locals: &locals,
            limits: &[],
            effector,
            target,
            tolerance: 1e-5 * total,
            max_iterations: 256,
        };
        job.run(ChainSolver::FabrikArc, &mut scratch, &mut out).expect("valid chain");
        let g = fk(base, &out);
        let tip = g.last().unwrap().transform_point3(effector.as_dvec3());
        let err = (tip - target.as_dvec3()).length() / total as f64;
        worst = worst.max(err);
        assert!(err <= 1e-4, "chain {k} of {n} joints: error {err:.2e} of its length");
        // Bone lengths kept.
        let p: Vec<DVec3> = g.iter().map(|m| m.w_axis.truncate()).collect();
        for (i, w) in p.windows(2).enumerate() {
            let want = locals[i + 1].translation.length() as f64;
            assert!(((w[1] - w[0]).length() - want).abs() <= 1e-6 * total as f64, "chain {k}, bone {i}");
        }
    }
    println!("fabrik-arc on random unequal chains: worst error {worst:.2e} of the chain's length");
}

#[test]
fn packed_two_bone_on_the_peers_arm2_cases_is_within_1e6() {
    use sinew::ik::bench::{generate_cases, rest_chain};
    let case = generate_cases(1000).into_iter().find(|c| c.name == "arm2").expect("arm2");
    let rest = rest_chain(&case.lengths);
    let g: Vec<Mat4> = fk(Mat4::IDENTITY, &rest).iter().map(|m| m.as_mat4()).collect();
    let total: f64 = case.lengths.iter().sum();
    let mut worst = 0.0f64;
    for quad in case.targets.chunks(4) {
        let jobs: [TwoBoneJob; 4] = std::array::from_fn(|i| {
            let t = quad[i % quad.len()];
            TwoBoneJob {
                start: g[0],
                mid: g[1],
                end: g[2],
                target: Vec3::new(t[0] as f32, t[1] as f32, t[2] as f32),
                pole: Vec3::Y,
                mid_axis: Vec3::Z,
                ..TwoBoneJob::default()
            }
        });
        let out = TwoBoneJob4::from_jobs(&jobs).solve();
        for (i, job) in jobs.iter().enumerate() {
            let mut l = rest.clone();
            l[0].rotation *= out.start_correction.lane(i);
            l[1].rotation *= out.mid_correction.lane(i);
            let tip = fk(Mat4::IDENTITY, &l)[2].w_axis.truncate();
            worst = worst.max((tip - job.target.as_dvec3()).length() / total);
        }
    }
    println!("packed two-bone on arm2: worst error {worst:.2e} of the chain");
    assert!(worst <= 1e-6, "{worst:.2e}");
}

/// A second target set for the peer's three chains (its rest poses, bones along +X), from a
/// generator of this test's own rather than the peer's: directions uniform on the sphere,
/// distances from deep curls (2% of the length) to near full reach (99.9%). Every distance in
/// 0…L is reachable for chains of equal bones, so every target is by construction. The
/// chain solver the bench calls best (`fabrik-arc`, at the bench's tolerance of 1e-5 of the
/// length) must put every tip within 1e-4 of the length, through the test's own f64 FK.
#[test]
fn fabrik_arc_reaches_a_second_target_set_on_the_peers_chains() {
    let mut rng = Rng(0x5eed_dddd_0000_0005);
    let mut scratch = ChainScratch::default();
    for (name, bones) in [("arm2", vec![0.30f32; 2]), ("spine5", vec![0.12; 5]), ("tentacle20", vec![0.04; 20])] {
        let total: f32 = bones.iter().sum();
        let rest: Vec<Transform> = std::iter::once(0.0)
            .chain(bones.iter().copied())
            .map(|l| Transform { translation: Vec3::new(l, 0.0, 0.0), ..Transform::IDENTITY })
            .collect();
        let (mut worst, mut within) = (0.0f64, 0);
        let targets = 1000;
        for _ in 0..targets {
            let target = rng.dir() * total * rng.range(0.02, 0.999);
            let mut out = rest.clone();
            let job = ChainJob {
                base: Mat4::IDENTITY,
                locals: &rest,
                limits: &[],
                effector: Vec3::ZERO,
                target,
                tolerance: 1e-5 * total,
                max_iterations: 256,
            };
            job.run(ChainSolver::FabrikArc, &mut scratch, &mut out).expect("valid chain");
            let g = fk(Mat4::IDENTITY, &out);
            let err = (g.last().unwrap().w_axis.truncate() - target.as_dvec3()).length() / total as f64;
            worst = worst.max(err);
            within += usize::from(err <= 1e-4);
            for (i, w) in g.windows(2).enumerate() {
                let bone = (w[1].w_axis - w[0].w_axis).truncate().length();
                assert!((bone - bones[i] as f64).abs() <= 1e-6 * total as f64, "{name}: bone {i} is {bone}");
            }
        }
        println!("{name}: fabrik-arc on a second target set: {within} of {targets} within 1e-4, worst {worst:.2e}");
        assert_eq!(within, targets, "{name}: worst {worst:.2e} of the chain's length");
    }
}

/// `solve_crowd`'s packed path (eight characters per instruction stream; on a CPU with AVX2,
/// the code compiled for it with eight lanes in one 256-bit register and the moved globals
/// updated two columns per register), the same path built for the baseline instruction set
/// (eight lanes as two 128-bit halves), and `CrowdPlan::solve4` called here a quad at a
/// time (the last character one by one, as the crowd does it): the same operations in the
/// same order, so the same bits. 37 characters: four octets, a quad and one alone.
#[test]
fn crowd_paths_for_each_instruction_set_agree_bit_for_bit() {
    use sinew::ik::bench::{crowd, solve_crowd, solve_crowd_baseline};
    let (scene, plan, chars) = crowd(37).expect("the project's character");
    let mut dispatched = chars.clone();
    solve_crowd(&scene, &plan, &mut dispatched, true);
    let mut baseline = chars.clone();
    solve_crowd_baseline(&scene, &plan, &mut baseline);
    let mut here = chars.clone();
    let mut quads = here.chunks_exact_mut(4);
    for quad in &mut quads {
        let [a, b, c, d] = quad else { unreachable!() };
        plan.solve4(
            [&mut a.locals, &mut b.locals, &mut c.locals, &mut d.locals],
            [&mut a.globals, &mut b.globals, &mut c.globals, &mut d.globals],
            [&a.targets, &b.targets, &c.targets, &d.targets],
            [a.look, b.look, c.look, d.look],
        );
    }
    for c in quads.into_remainder() {
        plan.solve(&scene, &mut c.locals, &mut c.globals, &c.targets, c.look);
    }
    let bits_q = |q: &Quat| q.to_array().map(f32::to_bits);
    let bits_m = |m: &Mat4| m.to_cols_array().map(f32::to_bits);
    for (k, ((x, b), y)) in dispatched.iter().zip(&baseline).zip(&here).enumerate() {
        for (n, ((p, pb), q)) in x.locals.iter().zip(&b.locals).zip(&y.locals).enumerate() {
            assert_eq!(bits_q(&p.rotation), bits_q(&q.rotation), "char {k} node {n}: dispatched vs a quad at a time");
            assert_eq!(bits_q(&pb.rotation), bits_q(&q.rotation), "char {k} node {n}: baseline vs a quad at a time");
        }
        for (n, ((p, pb), q)) in x.globals.iter().zip(&b.globals).zip(&y.globals).enumerate() {
            assert_eq!(bits_m(p), bits_m(q), "char {k} node {n}: dispatched vs a quad at a time");
            assert_eq!(bits_m(pb), bits_m(q), "char {k} node {n}: baseline vs a quad at a time");
        }
        assert_ne!(x.locals, chars[k].locals, "char {k}: the IK changed nothing");
    }
}

/// The crowd's rotation matrices made in lanes against each quaternion's matrix in f64.
#[test]
fn packed_rotation_matrices_match_each_quaternion_in_f64() {
    let mut rng = Rng(0x5eed_9a7c_0f0e_0003);
    let mut worst = 0.0f64;
    for _ in 0..500 {
        let q: [Quat; 4] = std::array::from_fn(|_| rng.rotation());
        for (m, q) in Q4::from_lanes(q).to_mat3_lanes().iter().zip(q) {
            let d = glam::DMat3::from_quat(q.as_dquat().normalize());
            for c in 0..3 {
                worst = worst.max((m.col(c).as_dvec3() - d.col(c)).abs().max_element());
            }
        }
    }
    println!("packed rotation matrices vs f64: {worst:.2e}");
    assert!(worst < 1e-6, "a lane's matrix is {worst:.2e} off");
}

/// `to_frames` (a vector into joints' frames, the columns' lengths divided out) on lanes of
/// unscaled joints (where it skips the square roots and divisions when all lanes are unit),
/// scaled ones, and both mixed in one register, against the same projection in f64.
#[test]
fn packed_to_frames_matches_f64_on_unit_scaled_and_mixed_lanes() {
    use sinew::ik::packed::to_frames;
    let mut rng = Rng(0x5eed_70f2_0000_0006);
    let mut worst = 0.0f64;
    for k in 0..600 {
        let scales: [f32; 4] = std::array::from_fn(|i| match k % 3 {
            0 => 1.0,
            1 => rng.range(0.5, 2.0),
            _ => {
                if i % 2 == 0 {
                    1.0
                } else {
                    rng.range(0.5, 2.0)
                }
            }
        });
        let m: [Mat4; 4] = std::array::from_fn(|i| {
            Mat4::from_scale_rotation_translation(Vec3::splat(scales[i]), rng.rotation(), rng.dir())
        });
        let v: [Vec3; 4] = std::array::from_fn(|_| rng.dir() * rng.range(0.1, 3.0));
        let col = |c: usize| V3x4::from_lanes(std::array::from_fn(|i| m[i].col(c).truncate()));
        let got = to_frames(&[col(0), col(1), col(2)], V3x4::from_lanes(v));
        for i in 0..4 {
            let (g, vd) = (m[i].as_dmat4(), v[i].as_dvec3());
            let want = DVec3::new(
                g.x_axis.truncate().dot(vd) / g.x_axis.truncate().length(),
                g.y_axis.truncate().dot(vd) / g.y_axis.truncate().length(),
                g.z_axis.truncate().dot(vd) / g.z_axis.truncate().length(),
            );
            let err = (got.lane(i).as_dvec3() - want).length() / vd.length();
            worst = worst.max(err);
            assert!(err < 1e-6, "case {k} lane {i} (scale {}): {err:.2e}", scales[i]);
        }
    }
    println!("to_frames vs f64: worst {worst:.2e} of |v|");
}
