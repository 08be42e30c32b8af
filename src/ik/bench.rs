//! `sinew bench ik`: the peer's cases (three chains along +X, 1 000 seeded reachable targets
//! each, every solve from the rest pose; `../shared/peers/run.sh ik --dump-cases FILE`), per
//! chain and solver: ns per solve (median), error median/p90/max as a fraction of the chain's
//! length, the share within 1e-4; and a crowd: characters × four two-bone goals and a look-at
//! per frame, on 1 and 2 threads.

use std::time::Instant;

use glam::{Mat3A, Mat4, Vec3, Vec3A, Vec4};
use rayon::prelude::*;

use super::aim::AimJob;
use super::chain::{ChainJob, ChainScratch, ChainSolver, chain_points};
use super::dls::{DlsGoal, DlsJob, DlsJoint, DlsScratch, DlsSettings};
use super::layer::{Limb, find_head, find_limb, two_bone_job};
#[cfg(target_arch = "x86_64")]
use super::packed::A8;
use super::packed::{
    AimJob4, AimJobN, F8, LaneMask, Lanes, Octet, Q, Q4, TwoBoneJob4, TwoBoneJobN, TwoBoneOutputN, V3, V3x4,
    matrix_lanes, to_frames, translation_lanes,
};
use super::two_bone::TwoBoneJob;
use crate::anim::sample::RotationBlend;
use crate::scene::{Scene, Transform};

/// One chain of the peer's cases: bone lengths and targets (f64, as the peer wrote them).
#[derive(Clone, Debug, PartialEq, serde::Deserialize)]
pub struct Case {
    pub name: String,
    pub lengths: Vec<f64>,
    pub targets: Vec<[f64; 3]>,
}

#[derive(serde::Deserialize)]
struct CasesFile {
    cases: Vec<Case>,
}

/// Reads a `--dump-cases` file.
pub fn read_cases(path: &std::path::Path) -> Result<Vec<Case>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let file: CasesFile =
        serde_json::from_str(&text).map_err(|e| format!("{}: not a cases file: {e}", path.display()))?;
    for c in &file.cases {
        if c.lengths.is_empty() || c.lengths.iter().any(|l| !(l.is_finite() && *l > 0.0)) {
            return Err(format!("{}: chain {:?} needs positive finite lengths", path.display(), c.name));
        }
        if let Some(t) = c.targets.iter().find(|t| t.iter().any(|x| !x.is_finite())) {
            return Err(format!("{}: chain {:?} has a non-finite target {t:?}", path.display(), c.name));
        }
    }
    Ok(file.cases)
}

/// The peer's generator (threejs/ik_bench.mjs): xorshift32 (13, 17, 5) seeded 0x9e3779b9 and
/// restarted for every chain; per target z = 2u−1, φ = 2πu, d = (0.15 + 0.8u)·length, all in
/// f64 as JavaScript computes them.
pub fn generate_cases(targets: usize) -> Vec<Case> {
    generate_cases_seeded(targets, 0x9e37_79b9)
}

/// [`generate_cases`] with another xorshift32 seed (not zero): a second set of targets on the
/// same chains, for figures that must not hold on the peer's targets only.
pub fn generate_cases_seeded(targets: usize, seed: u32) -> Vec<Case> {
    let chains: [(&str, Vec<f64>); 3] =
        [("arm2", vec![0.30, 0.30]), ("spine5", vec![0.12; 5]), ("tentacle20", vec![0.04; 20])];
    chains
        .into_iter()
        .map(|(name, lengths)| {
            let total = lengths.iter().fold(0.0, |a, b| a + b);
            let mut x: u32 = seed.max(1);
            let mut rnd = || {
                x ^= x << 13;
                x ^= x >> 17;
                x ^= x << 5;
                x as f64 / 4_294_967_296.0
            };
            let targets = (0..targets)
                .map(|_| {
                    let z = 2.0 * rnd() - 1.0;
                    let phi = 2.0 * std::f64::consts::PI * rnd();
                    let r = (1.0 - z * z).sqrt();
                    let d = (0.15 + 0.8 * rnd()) * total;
                    [d * r * phi.cos(), d * r * phi.sin(), d * z]
                })
                .collect();
            Case { name: name.to_string(), lengths, targets }
        })
        .collect()
}

/// One chain × solver row of the report.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ChainRow {
    pub chain: String,
    pub solver: String,
    pub ns_per_solve_median: f64,
    pub err_median: f64,
    pub err_p90: f64,
    pub err_max: f64,
    pub within_1e4: f64,
}

/// The crowd figure.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CrowdRow {
    pub characters: usize,
    pub ms_1_thread: f64,
    pub ms_2_threads: f64,
    /// The same frame one character at a time ([`CrowdPlan::solve`]), 1 thread, same run.
    pub scalar_ms_1_thread: f64,
}

/// The whole report; [`IkBenchReport::to_json`] is what `--json` prints.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct IkBenchReport {
    pub chains: Vec<ChainRow>,
    pub crowd: CrowdRow,
}

impl IkBenchReport {
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("report serializes")
    }

    /// A table for people.
    pub fn table(&self) -> String {
        let mut s = String::from("chain       solver     ns/solve   err median   p90        max        within 1e-4\n");
        for r in &self.chains {
            s += &format!(
                "{:<11} {:<9} {:>9.0}   {:<10.2e}   {:<9.2e}  {:<9.2e}  {:>6.1}%\n",
                r.chain,
                r.solver,
                r.ns_per_solve_median,
                r.err_median,
                r.err_p90,
                r.err_max,
                100.0 * r.within_1e4
            );
        }
        s += &format!(
            "crowd: {} characters × 4 two-bone + look-at, packed 8 wide: {:.3} ms on 1 thread, {:.3} ms on 2 \
             (one at a time: {:.3} ms on 1)\n",
            self.crowd.characters, self.crowd.ms_1_thread, self.crowd.ms_2_threads, self.crowd.scalar_ms_1_thread
        );
        s
    }
}

/// The settings the chain solvers run with in the benchmark (and by default).
#[derive(Clone, Copy, Debug)]
pub struct BenchSettings {
    /// Tolerance as a share of the chain's length.
    pub tolerance: f64,
    pub max_iterations: u32,
    /// Characters in the crowd.
    pub characters: usize,
    /// Crowd frames timed.
    pub frames: usize,
}

impl Default for BenchSettings {
    fn default() -> Self {
        Self { tolerance: 1e-5, max_iterations: 256, characters: 1000, frames: 200 }
    }
}

/// The rest pose of a case's chain: joint 0 at the origin, joint i at (l_(i−1), 0, 0) in its
/// parent, identity rotations; the effector is the last joint.
pub fn rest_chain(lengths: &[f64]) -> Vec<Transform> {
    std::iter::once(0.0)
        .chain(lengths.iter().copied())
        .map(|l| Transform { translation: Vec3::new(l as f32, 0.0, 0.0), ..Transform::IDENTITY })
        .collect()
}

/// One solver on one case: returns (ns per solve for each target, error for each target).
type Solve<'a> = dyn FnMut(Vec3, &mut [Transform]) + 'a;

fn measure(case: &Case, solve: &mut Solve) -> (Vec<f64>, Vec<f64>) {
    let rest = rest_chain(&case.lengths);
    let total: f64 = case.lengths.iter().sum();
    let mut out = rest.clone();
    let targets: Vec<Vec3> = case.targets.iter().map(|t| Vec3::new(t[0] as f32, t[1] as f32, t[2] as f32)).collect();
    // Warm-up pass, which also sizes the batches: each timing covers at least ~4 µs.
    let mut reps = Vec::with_capacity(targets.len());
    for &t in &targets {
        let start = Instant::now();
        solve(t, &mut out);
        let ns = start.elapsed().as_nanos() as f64;
        reps.push(((4000.0 / ns.max(1.0)).ceil() as usize).clamp(1, 64));
    }
    let mut ns = Vec::with_capacity(targets.len());
    let mut err = Vec::with_capacity(targets.len());
    for (&t, &r) in targets.iter().zip(&reps) {
        let start = Instant::now();
        for _ in 0..r {
            solve(std::hint::black_box(t), &mut out);
        }
        ns.push(start.elapsed().as_nanos() as f64 / r as f64);
        let p = chain_points(Mat4::IDENTITY, &out, Vec3::ZERO);
        let target = glam::DVec3::new(t.x as f64, t.y as f64, t.z as f64);
        err.push((*p.last().unwrap() - target).length() / total);
    }
    (ns, err)
}

fn quantile(v: &[f64], p: f64) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    s[((p * s.len() as f64) as usize).min(s.len() - 1)]
}

fn row(case: &Case, solver: &str, (ns, err): (Vec<f64>, Vec<f64>)) -> ChainRow {
    ChainRow {
        chain: case.name.clone(),
        solver: solver.to_string(),
        ns_per_solve_median: quantile(&ns, 0.5),
        err_median: quantile(&err, 0.5),
        err_p90: quantile(&err, 0.9),
        err_max: quantile(&err, 1.0),
        within_1e4: err.iter().filter(|&&e| e <= 1e-4).count() as f64 / err.len().max(1) as f64,
    }
}

/// The analytic solve on a two-link case, pole +Y and mid axis +Z (ozz's sample settings).
fn two_bone_solve(rest: &[Transform]) -> impl FnMut(Vec3, &mut [Transform]) + '_ {
    let start = rest[0].to_mat4();
    let mid = start * rest[1].to_mat4();
    let end = mid * rest[2].to_mat4();
    move |target, out| {
        let job = TwoBoneJob { start, mid, end, target, pole: Vec3::Y, mid_axis: Vec3::Z, ..TwoBoneJob::default() };
        let r = job.solve();
        out.copy_from_slice(rest);
        out[0].rotation = rest[0].rotation * r.start_correction;
        out[1].rotation = rest[1].rotation * r.mid_correction;
    }
}

/// Every chain × solver on `cases`.
pub fn run_chains(cases: &[Case], settings: &BenchSettings) -> Vec<ChainRow> {
    let mut rows = Vec::new();
    for case in cases {
        let rest = rest_chain(&case.lengths);
        let total: f64 = case.lengths.iter().sum();
        let tol = (settings.tolerance * total) as f32;
        if case.lengths.len() == 2 {
            rows.push(row(case, "two-bone", measure(case, &mut two_bone_solve(&rest))));
        }
        for (name, solver) in
            [("ccd", ChainSolver::Ccd), ("fabrik", ChainSolver::Fabrik), ("fabrik-arc", ChainSolver::FabrikArc)]
        {
            let mut scratch = ChainScratch::default();
            let mut solve = |target, out: &mut [Transform]| {
                let job = ChainJob {
                    base: Mat4::IDENTITY,
                    locals: &rest,
                    limits: &[],
                    effector: Vec3::ZERO,
                    target,
                    tolerance: tol,
                    max_iterations: settings.max_iterations,
                };
                job.run(solver, &mut scratch, out).expect("bench chain is valid");
            };
            rows.push(row(case, name, measure(case, &mut solve)));
        }
        let parents: Vec<Option<usize>> = (0..rest.len()).map(|i| i.checked_sub(1)).collect();
        let joints = vec![DlsJoint::free(0.0); rest.len()];
        let mut scratch = DlsScratch::default();
        let mut theta = vec![Vec3::ZERO; rest.len()];
        let mut solve = |target, out: &mut [Transform]| {
            let goals = [DlsGoal { joint: rest.len() - 1, offset: Vec3::ZERO, target, weight: 1.0 }];
            let job = DlsJob {
                base: Mat4::IDENTITY,
                parents: &parents,
                locals: &rest,
                joints: &joints,
                goals: &goals,
                warm_start: None,
                settings: DlsSettings { max_iterations: settings.max_iterations, tolerance: tol, damping: 1e-3 },
            };
            job.run(&mut scratch, out, &mut theta).expect("bench chain is valid");
        };
        rows.push(row(case, "dls", measure(case, &mut solve)));
    }
    rows
}

/// One character of the crowd: its clip pose (locals and globals) and its goals.
#[derive(Clone, Debug)]
pub struct Character {
    /// The pose the IK works on (the clip's, restored by [`Character::reset`]).
    pub locals: Vec<Transform>,
    pub globals: Vec<Mat4>,
    pub clip_locals: Vec<Transform>,
    pub clip_globals: Vec<Mat4>,
    /// Where the limbs' ends should go, in [`CrowdPlan::limbs`]' order.
    pub targets: [Vec3; 4],
    /// The look-at target.
    pub look: Vec3,
}

impl Character {
    /// Back to the clip's pose.
    pub fn reset(&mut self) {
        self.locals.copy_from_slice(&self.clip_locals);
        self.globals.copy_from_slice(&self.clip_globals);
    }
}

/// The crowd's plan: the four limbs, the head, and for each limb the nodes below its start
/// (parents first) whose globals a correction moves.
pub struct CrowdPlan {
    limbs: [Limb; 4],
    below: [Vec<usize>; 4],
    /// For each node of `below`, whether it is the mid joint or below it (moved by both
    /// turns) rather than only below the start.
    under_mid: [Vec<bool>; 4],
    head: usize,
}

impl CrowdPlan {
    /// Plans hands and feet (`hand.L`, `hand.R`, `foot.L`, `foot.R`) and `head` of the
    /// project's character.
    pub fn new(scene: &Scene) -> Result<Self, super::IkError> {
        let find = |n: &str| super::layer::find_node(scene, n);
        let ends = [find("hand.L")?, find("hand.R")?, find("foot.L")?, find("foot.R")?];
        let limbs = [
            find_limb(scene, ends[0])?,
            find_limb(scene, ends[1])?,
            find_limb(scene, ends[2])?,
            find_limb(scene, ends[3])?,
        ];
        let below = limbs.map(|l| {
            scene.order.iter().copied().filter(|&n| n != l.start && is_below(scene, n, l.start)).collect::<Vec<_>>()
        });
        let under_mid = std::array::from_fn(|k| {
            below[k].iter().map(|&n| n == limbs[k].mid || is_below(scene, n, limbs[k].mid)).collect()
        });
        let head = find_head(scene).ok_or_else(|| super::IkError::NotAChain("no head".into()))?;
        Ok(Self { limbs, below, under_mid, head })
    }

    /// The limbs (hands, then feet).
    pub fn limbs(&self) -> &[Limb; 4] {
        &self.limbs
    }

    /// The IK of one character: the four limbs and the head's aim on the clip's pose, each
    /// correction applied to the locals and the moved globals refreshed from their parents.
    pub fn solve(
        &self,
        scene: &Scene,
        locals: &mut [Transform],
        globals: &mut [Mat4],
        targets: &[Vec3; 4],
        look: Vec3,
    ) {
        for ((limb, below), &target) in self.limbs.iter().zip(&self.below).zip(targets) {
            let r = two_bone_job(*limb, globals, target, 1.0).solve();
            locals[limb.start].rotation *= r.start_correction;
            locals[limb.mid].rotation *= r.mid_correction;
            let parent = scene.nodes[limb.start].parent.map_or(Mat4::IDENTITY, |p| globals[p]);
            globals[limb.start] = parent * locals[limb.start].to_mat4();
            for &n in below {
                globals[n] = globals[scene.nodes[n].parent.expect("below the start")] * locals[n].to_mat4();
            }
        }
        self.aim_head(locals, globals, look);
    }

    /// The head's look-at (the model's +Z and +Y as the pose has them), on one character.
    fn aim_head(&self, locals: &mut [Transform], globals: &mut [Mat4], look: Vec3) {
        let g = globals[self.head];
        let aim = AimJob {
            joint: g,
            target: look,
            forward: super::two_bone::to_frame(&g, glam::Vec3A::Z).into(),
            up: super::two_bone::to_frame(&g, glam::Vec3A::Y).into(),
            ..AimJob::default()
        };
        let c = aim.solve().correction;
        locals[self.head].rotation *= c;
        globals[self.head] = g * Mat4::from_quat(c);
    }

    /// [`CrowdPlan::solve`] for four characters at once: each limb solved four lanes wide
    /// ([`TwoBoneJob4`], lane i = character i), its moved globals refreshed by the solve's
    /// world turns (a rigid motion about the start, and about the mid below it) rather than
    /// rebuilt from the locals, then each head's look-at. Inlined into [`solve_crowd`]'s
    /// paths (see there).
    #[inline(always)]
    pub fn solve4(
        &self,
        locals: [&mut [Transform]; 4],
        globals: [&mut [Mat4]; 4],
        targets: [&[Vec3; 4]; 4],
        looks: [Vec3; 4],
    ) {
        self.solve4_with(locals, globals, targets, looks, &Sse);
    }

    /// [`CrowdPlan::solve4`] with the moved globals refreshed by `mover` ([`rigid`], or
    /// [`rigid_avx`] in the AVX2 path).
    #[inline(always)]
    fn solve4_with(
        &self,
        mut locals: [&mut [Transform]; 4],
        mut globals: [&mut [Mat4]; 4],
        targets: [&[Vec3; 4]; 4],
        looks: [Vec3; 4],
        mover: &impl Mover,
    ) {
        for k in 0..4 {
            let job =
                with_limb_bend(limb_inputs4(self.limbs[k], globals.each_ref().map(|g| &**g), targets.map(|t| t[k])));
            let motion = limb_motion(&job, &job.solve());
            self.apply_limb4(
                k,
                &motion,
                locals.each_mut().map(|l| &mut **l),
                globals.each_mut().map(|g| &mut **g),
                mover,
            );
        }
        let c = with_head_axes(head_inputs4(self.head, globals.each_ref().map(|g| &**g), looks)).solve().0;
        apply_head4(self.head, c, locals, globals);
    }

    /// [`CrowdPlan::solve4_with`] for eight characters: each limb's two quads solved in one
    /// instruction stream ([`F8`]), so that one quad's square roots and divisions run while
    /// the other's wait; the inputs gathered and the results written back a quad at a time,
    /// with the same operations as there (so the same bits).
    #[inline(always)]
    fn solve8_with<L: Octet>(
        &self,
        mut locals: [&mut [Transform]; 8],
        mut globals: [&mut [Mat4]; 8],
        targets: [&[Vec3; 4]; 8],
        looks: [Vec3; 8],
        mover: &impl Mover,
    ) {
        for k in 0..4 {
            let limb = self.limbs[k];
            let (ga, gb) = split8(globals.each_ref().map(|g| &**g));
            let (ta, tb) = split8(targets.map(|t| t[k]));
            let job = with_limb_bend(TwoBoneJobN::<L>::pair(&limb_inputs4(limb, ga, ta), &limb_inputs4(limb, gb, tb)));
            let [ma, mb] = limb_motion(&job, &job.solve()).halves();
            let (la, lb) = split8(locals.each_mut().map(|l| &mut **l));
            let (ga, gb) = split8(globals.each_mut().map(|g| &mut **g));
            self.apply_limb4(k, &ma, la, ga, mover);
            self.apply_limb4(k, &mb, lb, gb, mover);
        }
        let (ga, gb) = split8(globals.each_ref().map(|g| &**g));
        let (la, lb) = split8(looks);
        let aim = AimJobN::<L>::pair(&head_inputs4(self.head, ga, la), &head_inputs4(self.head, gb, lb));
        let [ca, cb] = with_head_axes(aim).solve().0.halves();
        let ((la, lb), (ga, gb)) = (split8(locals), split8(globals));
        apply_head4(self.head, ca, la, ga);
        apply_head4(self.head, cb, lb, gb);
    }

    /// Limb `k`'s corrections and rigid motions on four characters: the locals' rotations
    /// times the corrections, and the start's and the moved nodes' globals moved.
    #[inline(always)]
    fn apply_limb4(
        &self,
        k: usize,
        motion: &LimbMotion<Vec4>,
        locals: [&mut [Transform]; 4],
        globals: [&mut [Mat4]; 4],
        mover: &impl Mover,
    ) {
        let limb = self.limbs[k];
        let (t_s, t_sm) = (motion.t_s.to_lanes_a(), motion.t_sm.to_lanes_a());
        let (r_s, r_sm) = (motion.r_s.to_mat3_lanes(), motion.r_sm.to_mat3_lanes());
        let (c_s, c_m) = (motion.c_s.to_lanes(), motion.c_m.to_lanes());
        for (i, (l, g)) in locals.into_iter().zip(globals).enumerate() {
            l[limb.start].rotation *= c_s[i];
            l[limb.mid].rotation *= c_m[i];
            let (about_s, about_sm) = (mover.prepare((r_s[i], t_s[i])), mover.prepare((r_sm[i], t_sm[i])));
            mover.apply(&about_s, &mut g[limb.start]);
            for (&n, &under) in self.below[k].iter().zip(&self.under_mid[k]) {
                mover.apply(if under { &about_sm } else { &about_s }, &mut g[n]);
            }
        }
    }
}

/// A limb's solve as what the write-back needs, in lanes: the local corrections, and the two
/// rigid motions x ↦ R·x + t (about the start; below the mid, about the mid and then the start).
#[derive(Clone, Copy, Debug)]
struct LimbMotion<L> {
    c_s: Q<L>,
    c_m: Q<L>,
    r_s: Q<L>,
    t_s: V3<L>,
    r_sm: Q<L>,
    t_sm: V3<L>,
}

/// x ↦ ws(x − s) + s, and below the mid ws(wm(x − m) + m − s) + s, in lanes.
#[inline(always)]
fn limb_motion<L: Lanes>(job: &TwoBoneJobN<L>, out: &TwoBoneOutputN<L>) -> LimbMotion<L> {
    let (ws, wm, s, m) = (out.start_world, out.mid_world, job.start, job.mid);
    LimbMotion {
        c_s: out.start_correction,
        c_m: out.mid_correction,
        r_s: ws,
        t_s: s - ws.rotate(s),
        r_sm: ws.mul_quat(wm),
        t_sm: ws.rotate(m - wm.rotate(m) - s) + s,
    }
}

impl<L: Octet> LimbMotion<L> {
    /// Lanes 0–3 and 4–7.
    #[inline(always)]
    fn halves(&self) -> [LimbMotion<Vec4>; 2] {
        let (c_s, c_m, r_s, r_sm) = (self.c_s.halves(), self.c_m.halves(), self.r_s.halves(), self.r_sm.halves());
        let (t_s, t_sm) = (self.t_s.halves(), self.t_sm.halves());
        std::array::from_fn(|h| LimbMotion {
            c_s: c_s[h],
            c_m: c_m[h],
            r_s: r_s[h],
            t_s: t_s[h],
            r_sm: r_sm[h],
            t_sm: t_sm[h],
        })
    }
}

/// An array of eight as its two halves.
#[inline(always)]
fn split8<T>(v: [T; 8]) -> ([T; 4], [T; 4]) {
    let [a, b, c, d, e, f, g, h] = v;
    ([a, b, c, d], [e, f, g, h])
}

/// Four heads' look-at jobs toward `looks`, the axes not yet in the heads' frames (see
/// [`with_head_axes`]).
#[inline(always)]
fn head_inputs4(head: usize, globals: [&[Mat4]; 4], looks: [Vec3; 4]) -> AimJob4 {
    let (axes, position) = matrix_lanes(globals.map(|g| &g[head]));
    AimJob4 {
        position,
        axes,
        target: V3x4::from_lanes(looks),
        forward: V3x4::ZERO,
        up: V3x4::ZERO,
        offset: V3x4::ZERO,
        pole: V3x4::splat(Vec3::Y),
        twist: Vec4::ZERO,
        weight: Vec4::ONE,
    }
}

/// The look-at's forward and up: the model's +Z and +Y in each head's frame, as the pose has
/// it (after pairing, so eight lanes do it at once).
#[inline(always)]
fn with_head_axes<L: Lanes>(mut aim: AimJobN<L>) -> AimJobN<L> {
    aim.forward = to_frames(&aim.axes, V3::splat(Vec3::Z));
    aim.up = to_frames(&aim.axes, V3::splat(Vec3::Y));
    aim
}

/// Four heads turned by the corrections `c`: the locals' rotations, and the globals' axes.
#[inline(always)]
fn apply_head4(h: usize, c: Q4, locals: [&mut [Transform]; 4], globals: [&mut [Mat4]; 4]) {
    let turns = c.to_mat3_lanes();
    for (((l, g), c), r) in locals.into_iter().zip(globals).zip(c.to_lanes()).zip(turns) {
        l[h].rotation *= c;
        // g · R(c): the axes through the turn's columns, the origin kept (an affine g).
        let m = g[h];
        let axes = |v: Vec3A| {
            Vec4::from((
                Vec3A::from_vec4(m.x_axis) * v.x + Vec3A::from_vec4(m.y_axis) * v.y + Vec3A::from_vec4(m.z_axis) * v.z,
                0.0,
            ))
        };
        g[h] = Mat4::from_cols(axes(r.x_axis), axes(r.y_axis), axes(r.z_axis), m.w_axis);
    }
}

/// `(r, t) · m` for the rigid motion x ↦ r·x + t and an affine `m` (bottom row 0 0 0 1, as
/// every product of TRS matrices has): its axes turned, its translation moved; the product
/// `Mat4` would give, without the terms that are zero for an affine `m`.
#[inline(always)]
fn rigid((r, t): (Mat3A, Vec3A), m: &Mat4) -> Mat4 {
    let turn = |c: Vec4| Vec4::from((r * Vec3A::from_vec4(c), c.w));
    let mut w = turn(m.w_axis);
    w += Vec4::from((t, 0.0));
    Mat4::from_cols(turn(m.x_axis), turn(m.y_axis), turn(m.z_axis), w)
}

/// How the crowd refreshes the moved globals: a rigid motion made ready once per lane and limb
/// ([`Mover::prepare`]), then applied to each moved matrix in place.
trait Mover {
    type Ready: Copy;
    fn prepare(&self, about: (Mat3A, Vec3A)) -> Self::Ready;
    fn apply(&self, ready: &Self::Ready, m: &mut Mat4);
}

/// [`rigid`], in the baseline instruction set.
struct Sse;

impl Mover for Sse {
    type Ready = (Mat3A, Vec3A);
    #[inline(always)]
    fn prepare(&self, about: (Mat3A, Vec3A)) -> Self::Ready {
        about
    }
    #[inline(always)]
    fn apply(&self, ready: &Self::Ready, m: &mut Mat4) {
        *m = rigid(*ready, m);
    }
}

/// [`rigid_avx`]: made only in [`solve_crowd_avx2`], on a CPU with AVX2.
#[cfg(target_arch = "x86_64")]
struct Avx;

#[cfg(target_arch = "x86_64")]
impl Mover for Avx {
    type Ready = [std::arch::x86_64::__m256; 4];
    #[inline(always)]
    fn prepare(&self, about: (Mat3A, Vec3A)) -> Self::Ready {
        // SAFETY: an `Avx` exists only where the CPU has AVX2.
        unsafe { rigid_avx_ready(about) }
    }
    #[inline(always)]
    fn apply(&self, ready: &Self::Ready, m: &mut Mat4) {
        // SAFETY: as `prepare`.
        unsafe { rigid_avx(ready, m) }
    }
}

/// [`rigid_avx`]'s operands: each column of `r` in both halves of a register, and `t` in the
/// upper half (where the translation column sits).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
fn rigid_avx_ready((r, t): (Mat3A, Vec3A)) -> [std::arch::x86_64::__m256; 4] {
    use std::arch::x86_64::*;
    let both = |v: Vec3A| {
        let x = __m128::from(v);
        _mm256_set_m128(x, x)
    };
    [both(r.x_axis), both(r.y_axis), both(r.z_axis), _mm256_set_m128(__m128::from(t), _mm_setzero_ps())]
}

/// [`rigid`] in place with 256-bit AVX: two columns per register, the same products and sums
/// in the same order (so the same bits), half the instructions.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
fn rigid_avx(&[rx, ry, rz, t_hi]: &[std::arch::x86_64::__m256; 4], m: &mut Mat4) {
    use std::arch::x86_64::*;
    let p: *mut f32 = (m as *mut Mat4).cast();
    // SAFETY: a Mat4 is 16 contiguous f32s; unaligned loads and stores.
    let (lo, hi) = unsafe { (_mm256_loadu_ps(p), _mm256_loadu_ps(p.add(8))) };
    let turn = |c: __m256| {
        let xs = _mm256_mul_ps(rx, _mm256_permute_ps::<0x00>(c));
        let ys = _mm256_mul_ps(ry, _mm256_permute_ps::<0x55>(c));
        _mm256_add_ps(_mm256_add_ps(xs, ys), _mm256_mul_ps(rz, _mm256_permute_ps::<0xAA>(c)))
    };
    // Each column's w kept; the translation (the upper half of `hi`) moved by t.
    let lo_out = _mm256_blend_ps::<0b1000_1000>(turn(lo), lo);
    let th = turn(hi);
    let moved = _mm256_add_ps(th, t_hi);
    let hi_out = _mm256_blend_ps::<0b1000_1000>(_mm256_blend_ps::<0b0111_0000>(th, moved), hi);
    // SAFETY: as the loads.
    unsafe {
        _mm256_storeu_ps(p, lo_out);
        _mm256_storeu_ps(p.add(8), hi_out);
    }
}

/// Four lanes of [`two_bone_job`]'s inputs for `limb`, the hinge axis and pole not yet found
/// (see [`with_limb_bend`]).
#[inline(always)]
fn limb_inputs4(limb: Limb, globals: [&[Mat4]; 4], targets: [Vec3; 4]) -> TwoBoneJob4 {
    let (start_axes, s) = matrix_lanes(globals.map(|g| &g[limb.start]));
    let (mid_axes, m) = matrix_lanes(globals.map(|g| &g[limb.mid]));
    let (e, t) = (translation_lanes(globals.map(|g| &g[limb.end])), V3x4::from_lanes(targets));
    TwoBoneJob4 {
        start: s,
        mid: m,
        end: e,
        start_axes,
        mid_axes,
        target: t,
        pole: V3x4::ZERO,
        axis: V3x4::ZERO,
        twist: Vec4::ZERO,
        soften: Vec4::ONE,
        weight: Vec4::ONE,
    }
}

/// The hinge axis and pole from each clip pose's own bend, as [`two_bone_job`] finds them (a
/// straight limb: the mid joint's X axis, the pole across it and the target); after pairing,
/// so eight lanes do it at once.
#[inline(always)]
fn with_limb_bend<L: Lanes>(mut job: TwoBoneJobN<L>) -> TwoBoneJobN<L> {
    let (s, m, e) = (job.start, job.mid, job.end);
    let axis = (e - m).cross(s - m);
    let (line, ll2) = (e - s, (e - s).length_squared());
    let line = V3::select(ll2.cmpgt(L::ZERO), line.scale(ll2.sqrt().recip()), V3::ZERO);
    let off = (m - s) - line.scale(line.dot(m - s));
    let l2 = off.length_squared();
    (job.axis, job.pole) = (axis, V3::select(l2.cmpgt(L::ZERO), off.scale(l2.sqrt().recip()), V3::splat(Vec3::Y)));
    let straight = axis.length_squared().cmple(L::splat(1e-30));
    if straight.any() {
        straighten(&mut job, straight);
    }
    job
}

/// [`with_limb_bend`]'s straight lanes, one at a time (rare: a clip pose with a limb exactly
/// straight).
#[inline(never)]
fn straighten<L: Lanes>(job: &mut TwoBoneJobN<L>, straight: L::Mask) {
    let mut axis: Vec<Vec3> = (0..L::N).map(|i| job.axis.lane(i)).collect();
    let mut pole: Vec<Vec3> = (0..L::N).map(|i| job.pole.lane(i)).collect();
    for i in (0..L::N).filter(|&i| straight.test(i)) {
        axis[i] = job.mid_axes[0].lane(i).normalize_or_zero();
        pole[i] = axis[i].cross(job.target.lane(i) - job.start.lane(i)).try_normalize().unwrap_or(Vec3::Y);
    }
    let lanes = |v: &[Vec3]| V3 { x: L::from_fn(|i| v[i].x), y: L::from_fn(|i| v[i].y), z: L::from_fn(|i| v[i].z) };
    (job.axis, job.pole) = (lanes(&axis), lanes(&pole));
}

fn is_below(scene: &Scene, mut n: usize, top: usize) -> bool {
    while let Some(p) = scene.nodes[n].parent {
        if p == top {
            return true;
        }
        n = p;
    }
    false
}

/// The crowd's IK on `chars`: eight at a time with [`CrowdPlan::solve8_with`] when `packed`
/// (a remaining four with [`CrowdPlan::solve4`], the rest one by one), else each with
/// [`CrowdPlan::solve`]. On a CPU with AVX2 the packed path runs as the same code compiled for
/// it (three-operand encodings, so the lanes need no register copies), the moved globals
/// through [`rigid_avx`]: the same operations in the same order, so the same results.
pub fn solve_crowd(scene: &Scene, plan: &CrowdPlan, chars: &mut [Character], packed: bool) {
    #[cfg(target_arch = "x86_64")]
    if packed && std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, checked on the line above.
        unsafe { solve_crowd_avx2(scene, plan, chars) };
        return;
    }
    solve_crowd_with::<F8>(scene, plan, chars, packed, &Sse);
}

/// [`solve_crowd`]'s packed path as compiled for the baseline instruction set, whatever the
/// CPU has (what a CPU without AVX2 runs; for comparing the two).
pub fn solve_crowd_baseline(scene: &Scene, plan: &CrowdPlan, chars: &mut [Character]) {
    solve_crowd_with::<F8>(scene, plan, chars, true, &Sse);
}

/// [`solve_crowd_with`], packed, compiled for AVX2.
///
/// # Safety
/// The CPU must have AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn solve_crowd_avx2(scene: &Scene, plan: &CrowdPlan, chars: &mut [Character]) {
    // Everything inlined here gets this function's target features (and `Avx` its AVX code).
    solve_crowd_with::<A8>(scene, plan, chars, true, &Avx);
}

/// [`solve_crowd`] in whatever instruction set its caller is compiled for, eight lanes as `L`.
#[inline(always)]
fn solve_crowd_with<L: Octet>(
    scene: &Scene,
    plan: &CrowdPlan,
    chars: &mut [Character],
    packed: bool,
    mover: &impl Mover,
) {
    let mut rest = &mut chars[..];
    if packed {
        let whole = rest.len() / 8 * 8;
        for at in (0..whole).step_by(8) {
            let o: &mut [Character; 8] = (&mut rest[at..at + 8]).try_into().expect("eight characters");
            let looks = o.each_ref().map(|c| c.look);
            let [a, b, c, d, e, f, g, h] = o.each_mut().map(|c| (&mut c.locals[..], &mut c.globals[..], &c.targets));
            plan.solve8_with::<L>(
                [a.0, b.0, c.0, d.0, e.0, f.0, g.0, h.0],
                [a.1, b.1, c.1, d.1, e.1, f.1, g.1, h.1],
                [a.2, b.2, c.2, d.2, e.2, f.2, g.2, h.2],
                looks,
                mover,
            );
        }
        rest = &mut rest[whole..];
        let mut quads = rest.chunks_exact_mut(4);
        for quad in &mut quads {
            let [a, b, c, d] = quad else { unreachable!("chunks of four") };
            plan.solve4_with(
                [&mut a.locals, &mut b.locals, &mut c.locals, &mut d.locals],
                [&mut a.globals, &mut b.globals, &mut c.globals, &mut d.globals],
                [&a.targets, &b.targets, &c.targets, &d.targets],
                [a.look, b.look, c.look, d.look],
                mover,
            );
        }
        rest = quads.into_remainder();
    }
    for c in rest {
        plan.solve(scene, &mut c.locals, &mut c.globals, &c.targets, c.look);
    }
}

/// Milliseconds per frame (median) of the crowd's IK on `threads` threads ([`solve_crowd`];
/// the clip pose is restored before each frame, outside the timing).
pub fn crowd_ms(
    scene: &Scene,
    plan: &CrowdPlan,
    chars: &mut [Character],
    frames: usize,
    threads: usize,
    packed: bool,
) -> f64 {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("thread pool");
    // Shards of whole octets, so only the last one has a quad or scalar remainder.
    let chunk = chars.len().div_ceil(threads).div_ceil(8).max(1) * 8;
    let mut times = Vec::with_capacity(frames);
    for _ in 0..frames + 5 {
        chars.iter_mut().for_each(Character::reset);
        let start = Instant::now();
        if threads == 1 {
            // On this thread: one thread needs no hand-off to a pool's worker and back.
            solve_crowd(scene, plan, chars, packed);
        } else {
            pool.install(|| chars.par_chunks_mut(chunk).for_each(|cs| solve_crowd(scene, plan, cs, packed)));
        }
        times.push(start.elapsed().as_secs_f64() * 1e3);
    }
    quantile(&times[5..], 0.5)
}

/// The crowd: the project's character, each instance at its own time of `walk` with its own
/// goals (hands and feet moved a few centimetres from where the clip puts them, a look
/// target ahead), IK only (sampling happens before the timing).
pub fn run_crowd(settings: &BenchSettings) -> Result<CrowdRow, String> {
    let (scene, plan, mut chars) = crowd(settings.characters)?;
    let one = crowd_ms(&scene, &plan, &mut chars, settings.frames, 1, true);
    let two = crowd_ms(&scene, &plan, &mut chars, settings.frames, 2, true);
    let scalar = crowd_ms(&scene, &plan, &mut chars, settings.frames, 1, false);
    Ok(CrowdRow { characters: settings.characters, ms_1_thread: one, ms_2_threads: two, scalar_ms_1_thread: scalar })
}

/// The benchmark's crowd: the project's character, its plan, and `characters` characters in
/// their clip poses with their goals.
pub fn crowd(characters: usize) -> Result<(Scene, CrowdPlan, Vec<Character>), String> {
    let bytes = crate::assets::character::character();
    let scene = crate::scene::import_slice(&bytes, "sinew.glb", None).map_err(|e| e.to_string())?;
    let plan = CrowdPlan::new(&scene).map_err(|e| e.to_string())?;
    let clip = scene.clips.iter().position(|c| c.name == "walk");
    // Sampled here rather than through an `Instance`: the solvers sit below the character.
    let mut inst = ClipPose::new(&scene);
    let chars: Vec<Character> = (0..characters)
        .map(|i| {
            let t = (i as f32 * 0.618_034).fract();
            inst.pose_at(&scene, clip, t);
            let k = i as f32 * 0.37;
            let off = Vec3::new(0.05 * k.sin(), 0.04 * (1.3 * k).cos(), 0.05 * (0.7 * k).sin());
            let at = |l: &Limb| inst.globals[l.end].w_axis.truncate() + off;
            Character {
                locals: inst.local.clone(),
                globals: inst.globals.clone(),
                clip_locals: inst.local.clone(),
                clip_globals: inst.globals.clone(),
                targets: plan.limbs.each_ref().map(at),
                look: Vec3::new(0.8 * k.cos(), 1.6 + 0.3 * k.sin(), 2.0),
            }
        })
        .collect();
    Ok((scene, plan, chars))
}

/// The whole benchmark on `cases` (None: [`generate_cases`] with 1 000 targets).
pub fn run(cases: Option<Vec<Case>>, settings: &BenchSettings) -> Result<IkBenchReport, String> {
    let cases = cases.unwrap_or_else(|| generate_cases(1000));
    Ok(IkBenchReport { chains: run_chains(&cases, settings), crowd: run_crowd(settings)? })
}

/// A scene's pose at a clip time (rest transforms, the clip sampled with slerp, globals).
struct ClipPose {
    rest: Vec<Transform>,
    contexts: Vec<crate::anim::sample::SampleContext>,
    local: Vec<Transform>,
    globals: Vec<Mat4>,
}

impl ClipPose {
    fn new(scene: &Scene) -> Self {
        let rest = crate::anim::pose::rest_pose(scene);
        let contexts = scene.clips.iter().map(crate::anim::sample::SampleContext::new).collect();
        Self { local: rest.clone(), rest, contexts, globals: Vec::new() }
    }

    fn pose_at(&mut self, scene: &Scene, clip: Option<usize>, t: f32) {
        self.local.clone_from(&self.rest);
        if let Some(c) = clip {
            let blend = RotationBlend::Slerp;
            crate::anim::sample::sample_clip(&scene.clips[c], t, &mut self.contexts[c], blend, &mut self.local);
        }
        crate::anim::pose::global_matrices(scene, &self.local, &mut self.globals);
    }
}
