//! The whole-body solve, "the real IK problem" as the notes state it: find the pose p that
//! minimizes a deviation from the clip's pose, g(p) = Σ_j stiffness_j·|θ_j|², subject to the
//! goals C(p) = 0, several at once (two hands, two feet, a look target), inside the joint
//! limits, warm-started from the previous frame.
//!
//! Each free joint's rotation is `q_j = q_j^clip · exp(θ_j)` (θ_j a rotation vector in the
//! joint's frame, so |θ_j| is the angle between the pose and the clip at that joint). The
//! goals enter as penalties, and the solver minimizes
//!
//! ```text
//! F(θ) = Σ_j s_j·|θ_j|² + Σ_g w_g·|C_g(θ)|²,   C_g = effector_g(θ) − target_g
//! ```
//!
//! by damped least squares with Levenberg–Marquardt damping μ (Wampler 1986; Buss 2004): each
//! step solves `(JᵀWJ + S + μI)Δ = −(JᵀW C + Sθ)` with the exact Jacobian (the right Jacobian
//! of SO(3) maps dθ to the joint's angular velocity), through the small goal-sized system
//! `W⁻¹ + J D⁻¹ Jᵀ` (Woodbury), accepts it when F falls (μ shrinks) or retries with more
//! damping. A limit projects the joint back into its set after each step. Large goal weights
//! against small stiffnesses meet the goals (C → 0) and keep the rest of the pose near the clip.

use glam::{DMat3, DQuat, DVec3, Mat4, Vec3};

use super::limits::JointLimit;
use super::{IkError, check_finite};
use crate::scene::Transform;

/// One joint of a whole-body solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DlsJoint {
    /// Whether the solve may turn this joint.
    pub free: bool,
    /// s_j ≥ 0: how strongly the joint keeps the clip's rotation.
    pub stiffness: f32,
    pub limit: Option<JointLimit>,
}

impl DlsJoint {
    /// A joint the solve leaves as the clip has it.
    pub const FIXED: Self = Self { free: false, stiffness: 0.0, limit: None };
    /// A free joint with stiffness `s` and no limit.
    pub fn free(s: f32) -> Self {
        Self { free: true, stiffness: s, limit: None }
    }
}

/// One goal: a point fixed in a joint's frame that should be at `target`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DlsGoal {
    /// The joint (index into the job's joints).
    pub joint: usize,
    /// The point in the joint's frame (zero: its origin; a look-at puts it along the
    /// forward axis, as far as the target).
    pub offset: Vec3,
    pub target: Vec3,
    /// w_g > 0 in F.
    pub weight: f32,
}

/// Stopping and damping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DlsSettings {
    pub max_iterations: u32,
    /// Stop once every goal is this close (world units); 0: run until F stops falling.
    pub tolerance: f32,
    /// The first μ (it adapts from there).
    pub damping: f32,
}

impl Default for DlsSettings {
    fn default() -> Self {
        Self { max_iterations: 64, tolerance: 1e-5, damping: 1e-3 }
    }
}

/// Inputs of one whole-body solve over a tree of joints (the part of a skeleton the goals
/// need, parents first).
#[derive(Clone, Copy, Debug)]
pub struct DlsJob<'a> {
    /// Global matrix of the parent of every root joint.
    pub base: Mat4,
    /// Each joint's parent (an earlier index) or None for a root.
    pub parents: &'a [Option<usize>],
    /// The clip's pose of the joints (q^clip); translations and scales are kept.
    pub locals: &'a [Transform],
    pub joints: &'a [DlsJoint],
    pub goals: &'a [DlsGoal],
    /// θ per joint from the previous frame's solve (None: start at the clip's pose).
    pub warm_start: Option<&'a [Vec3]>,
    pub settings: DlsSettings,
}

/// What a whole-body solve did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DlsOutput {
    pub iterations: u32,
    /// The largest goal distance at the end (world units).
    pub max_error: f64,
    /// F at the end.
    pub objective: f64,
}

/// Working memory (two forward-kinematics states and the linear algebra).
#[derive(Clone, Debug, Default)]
pub struct DlsScratch {
    cur: Fk,
    cand: Fk,
    theta: Vec<DVec3>,
    theta_c: Vec<DVec3>,
    off: Vec<DVec3>,
    kw: Vec<f64>,
    goal_off: Vec<DVec3>,
    jac: Vec<f64>,
    grad: Vec<f64>,
    step: Vec<f64>,
    m: Vec<f64>,
}

#[derive(Clone, Debug, Default)]
struct Fk {
    w: Vec<DQuat>,
    p: Vec<DVec3>,
    e: Vec<DVec3>,
    f: f64,
    max_err: f64,
}

/// The right Jacobian of SO(3) at θ: exp(θ + dθ) ≈ exp(θ)·exp(Jr(θ)·dθ).
fn right_jacobian(t: DVec3) -> DMat3 {
    let a2 = t.length_squared();
    let k = DMat3::from_cols(DVec3::new(0.0, t.z, -t.y), DVec3::new(-t.z, 0.0, t.x), DVec3::new(t.y, -t.x, 0.0));
    let (c1, c2) = if a2 < 1e-8 {
        (0.5 - a2 / 24.0, 1.0 / 6.0 - a2 / 120.0)
    } else {
        let a = a2.sqrt();
        ((1.0 - a.cos()) / a2, (a - a.sin()) / (a2 * a))
    };
    DMat3::IDENTITY - k * c1 + k * k * c2
}

/// Solves the symmetric positive definite `m` (n×n, row-major) x = b in place (Cholesky).
fn cholesky_solve(m: &mut [f64], b: &mut [f64], n: usize) -> bool {
    for j in 0..n {
        let mut d = m[j * n + j];
        for k in 0..j {
            d -= m[j * n + k] * m[j * n + k];
        }
        if d <= 0.0 || !d.is_finite() {
            return false;
        }
        let d = d.sqrt();
        m[j * n + j] = d;
        for i in j + 1..n {
            let mut s = m[i * n + j];
            for k in 0..j {
                s -= m[i * n + k] * m[j * n + k];
            }
            m[i * n + j] = s / d;
        }
    }
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= m[i * n + k] * b[k];
        }
        b[i] = s / m[i * n + i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= m[k * n + i] * b[k];
        }
        b[i] = s / m[i * n + i];
    }
    true
}

impl DlsJob<'_> {
    /// Checks the inputs: matching lengths, parents before children, finite numbers, goals on
    /// existing joints with positive weights, non-negative stiffness.
    pub fn validate(&self) -> Result<(), IkError> {
        let n = self.locals.len();
        if self.parents.len() != n || self.joints.len() != n {
            return Err(IkError::Mismatch(format!(
                "{} locals, {} parents and {} joints (all must match)",
                n,
                self.parents.len(),
                self.joints.len()
            )));
        }
        for (i, p) in self.parents.iter().enumerate() {
            if p.is_some_and(|p| p >= i) {
                return Err(IkError::NotAChain(format!("joint {i}'s parent {} does not come before it", p.unwrap())));
            }
        }
        if !self.base.is_finite() {
            return Err(IkError::NotFinite { what: "DLS base matrix".into(), value: format!("{}", self.base) });
        }
        for (i, (t, j)) in self.locals.iter().zip(self.joints).enumerate() {
            if !(t.translation.is_finite() && t.rotation.is_finite() && t.scale.is_finite()) {
                return Err(IkError::NotFinite {
                    what: format!("joint {i}'s local transform"),
                    value: format!("{t:?}"),
                });
            }
            if !(j.stiffness >= 0.0 && j.stiffness.is_finite()) {
                return Err(IkError::OutOfRange {
                    what: format!("joint {i}'s stiffness"),
                    value: j.stiffness,
                    range: "≥ 0",
                });
            }
            if let Some(l) = &j.limit {
                l.validate(i)?;
            }
        }
        for (g, goal) in self.goals.iter().enumerate() {
            if goal.joint >= n {
                return Err(IkError::Mismatch(format!("goal {g} names joint {} of {n}", goal.joint)));
            }
            check_finite(&format!("goal {g}'s target"), goal.target)?;
            check_finite(&format!("goal {g}'s offset"), goal.offset)?;
            if !(goal.weight > 0.0 && goal.weight.is_finite()) {
                return Err(IkError::OutOfRange {
                    what: format!("goal {g}'s weight"),
                    value: goal.weight,
                    range: "> 0",
                });
            }
        }
        if let Some(w) = self.warm_start {
            if w.len() != n {
                return Err(IkError::Mismatch(format!("warm start has {} rotations for {n} joints", w.len())));
            }
            if let Some(i) = w.iter().position(|v| !v.is_finite()) {
                return Err(IkError::NotFinite {
                    what: format!("warm start of joint {i}"),
                    value: format!("{}", w[i]),
                });
            }
        }
        Ok(())
    }

    /// Forward kinematics at θ into `fk`, with the goal residuals and F.
    fn fk(&self, s: &DlsScratch, theta: &[DVec3], fk: &mut Fk, base_rot: DQuat, base: &glam::DMat4) {
        let n = self.locals.len();
        fk.w.resize(n, DQuat::IDENTITY);
        fk.p.resize(n, DVec3::ZERO);
        let mut f = 0.0;
        for (i, th) in theta.iter().enumerate().take(n) {
            let mut q = self.locals[i].rotation.as_dquat().normalize();
            if self.joints[i].free {
                q *= DQuat::from_scaled_axis(*th);
                f += self.joints[i].stiffness as f64 * th.length_squared();
            }
            match self.parents[i] {
                Some(p) => {
                    fk.w[i] = fk.w[p] * q;
                    fk.p[i] = fk.p[p] + fk.w[p] * s.off[i];
                }
                None => {
                    fk.w[i] = base_rot * q;
                    fk.p[i] = base.transform_point3(self.locals[i].translation.as_dvec3());
                }
            }
        }
        fk.e.clear();
        fk.max_err = 0.0;
        for (g, goal) in self.goals.iter().enumerate() {
            let e = fk.p[goal.joint] + fk.w[goal.joint] * s.goal_off[g];
            let r = e - goal.target.as_dvec3();
            f += goal.weight as f64 * r.length_squared();
            fk.max_err = fk.max_err.max(r.length());
            fk.e.push(e);
        }
        fk.f = f;
    }

    /// Validates, solves, writes the joints' locals to `out` and their θ to `theta_out` (the
    /// next frame's warm start); both as long as `locals`.
    pub fn run(&self, s: &mut DlsScratch, out: &mut [Transform], theta_out: &mut [Vec3]) -> Result<DlsOutput, IkError> {
        self.validate()?;
        let n = self.locals.len();
        if out.len() != n || theta_out.len() != n {
            return Err(IkError::Mismatch(format!(
                "outputs hold {} and {} joints, not {n}",
                out.len(),
                theta_out.len()
            )));
        }
        self.prepare(s);
        let (_, br, _) = self.base.to_scale_rotation_translation();
        let (base_rot, base) = (br.as_dquat().normalize(), self.base.as_dmat4());
        let mut cur = std::mem::take(&mut s.cur);
        let mut cand = std::mem::take(&mut s.cand);
        self.fk(s, &s.theta, &mut cur, base_rot, &base);
        let mut mu = self.settings.damping.max(1e-12) as f64;
        let tol = self.settings.tolerance as f64;
        let mut iterations = 0;
        while iterations < self.settings.max_iterations && cur.max_err > tol {
            iterations += 1;
            if !self.step(s, &cur, mu) {
                mu *= 10.0;
                continue;
            }
            let theta_c = std::mem::take(&mut s.theta_c);
            self.fk(s, &theta_c, &mut cand, base_rot, &base);
            if cand.f < cur.f {
                let gain = cur.f - cand.f;
                std::mem::swap(&mut cur, &mut cand);
                s.theta.copy_from_slice(&theta_c);
                s.theta_c = theta_c;
                mu = (mu * 0.2).max(1e-12);
                if gain <= 1e-12 * cur.f {
                    break;
                }
            } else {
                s.theta_c = theta_c;
                mu *= 10.0;
                if mu > 1e12 {
                    break;
                }
            }
        }
        for i in 0..n {
            let mut q = self.locals[i].rotation.as_dquat().normalize();
            if self.joints[i].free {
                q *= DQuat::from_scaled_axis(s.theta[i]);
            }
            out[i] = Transform { rotation: q.normalize().as_quat(), ..self.locals[i] };
            theta_out[i] = s.theta[i].as_vec3();
        }
        let output = DlsOutput { iterations, max_error: cur.max_err, objective: cur.f };
        s.cur = cur;
        s.cand = cand;
        Ok(output)
    }

    /// Fixed offsets (each joint's origin in its parent's rotation frame, scaled), goal points
    /// in their joints' frames, and the starting θ.
    fn prepare(&self, s: &mut DlsScratch) {
        let n = self.locals.len();
        let (bs, _, _) = self.base.to_scale_rotation_translation();
        let mean = |v: Vec3| ((v.x + v.y + v.z) / 3.0) as f64;
        s.off.clear();
        s.kw.clear();
        for i in 0..n {
            let (off, kw) = match self.parents[i] {
                Some(p) => (
                    s.kw[p] * (self.locals[p].scale * self.locals[i].translation).as_dvec3(),
                    s.kw[p] * mean(self.locals[p].scale),
                ),
                None => (DVec3::ZERO, mean(bs)),
            };
            s.off.push(off);
            s.kw.push(kw);
        }
        s.goal_off.clear();
        for g in self.goals {
            s.goal_off.push(s.kw[g.joint] * (self.locals[g.joint].scale * g.offset).as_dvec3());
        }
        s.theta.clear();
        match self.warm_start {
            Some(w) => s.theta.extend(w.iter().map(|v| v.as_dvec3())),
            None => s.theta.resize(n, DVec3::ZERO),
        }
        for (t, j) in s.theta.iter_mut().zip(self.joints) {
            if !j.free {
                *t = DVec3::ZERO;
            }
        }
        s.theta_c.resize(n, DVec3::ZERO);
    }

    /// One damped least-squares step from `cur` into `s.theta_c` (limits applied); false when
    /// the system could not be solved.
    fn step(&self, s: &mut DlsScratch, cur: &Fk, mu: f64) -> bool {
        let n = self.locals.len();
        let (dof, m) = (3 * n, 3 * self.goals.len());
        s.jac.clear();
        s.jac.resize(m * dof, 0.0);
        for (g, goal) in self.goals.iter().enumerate() {
            let e = cur.e[g];
            let mut j = Some(goal.joint);
            while let Some(i) = j {
                if self.joints[i].free {
                    let axes = DMat3::from_quat(cur.w[i]) * right_jacobian(s.theta[i]);
                    let r = e - cur.p[i];
                    for a in 0..3 {
                        let c = axes.col(a).cross(r);
                        for k in 0..3 {
                            s.jac[(3 * g + k) * dof + 3 * i + a] = c[k];
                        }
                    }
                }
                j = self.parents[i];
            }
        }
        // D = S + μ, grad = JᵀW C + Sθ, y = −D⁻¹ grad.
        let d = |i: usize| self.joints[i / 3].stiffness as f64 + mu;
        s.grad.clear();
        s.grad.resize(dof, 0.0);
        for i in 0..n {
            if self.joints[i].free {
                for a in 0..3 {
                    s.grad[3 * i + a] = self.joints[i].stiffness as f64 * s.theta[i][a];
                }
            }
        }
        for (g, goal) in self.goals.iter().enumerate() {
            let r = cur.e[g] - goal.target.as_dvec3();
            for k in 0..3 {
                let wr = goal.weight as f64 * r[k];
                let row = &s.jac[(3 * g + k) * dof..(3 * g + k + 1) * dof];
                s.grad.iter_mut().zip(row).for_each(|(gr, j)| *gr += j * wr);
            }
        }
        s.step.clear();
        s.step.extend((0..dof).map(|i| -s.grad[i] / d(i)));
        // M = W⁻¹ + J D⁻¹ Jᵀ, z = J y; x = M⁻¹ z; Δ = y − D⁻¹ Jᵀ x.
        s.m.clear();
        s.m.resize(m * m + m, 0.0);
        let (mm, z) = s.m.split_at_mut(m * m);
        for r in 0..m {
            let row_r = &s.jac[r * dof..(r + 1) * dof];
            z[r] = row_r.iter().zip(&s.step).map(|(j, y)| j * y).sum();
            for c in 0..=r {
                let row_c = &s.jac[c * dof..(c + 1) * dof];
                let v: f64 = (0..dof).map(|i| row_r[i] * row_c[i] / d(i)).sum();
                mm[r * m + c] = v;
                mm[c * m + r] = v;
            }
            mm[r * m + r] += 1.0 / self.goals[r / 3].weight as f64;
        }
        if m > 0 && !cholesky_solve(mm, z, m) {
            return false;
        }
        for (r, zr) in z.iter().enumerate() {
            let row = &s.jac[r * dof..(r + 1) * dof];
            for (i, (st, j)) in s.step.iter_mut().zip(row).enumerate() {
                *st -= j * zr / d(i);
            }
        }
        for i in 0..n {
            let mut t = s.theta[i];
            if self.joints[i].free {
                t += DVec3::new(s.step[3 * i], s.step[3 * i + 1], s.step[3 * i + 2]);
                if let Some(limit) = &self.joints[i].limit {
                    let clip = self.locals[i].rotation.as_dquat().normalize();
                    let q = limit.project(clip * DQuat::from_scaled_axis(t));
                    let mut r = clip.conjugate() * q;
                    if r.w < 0.0 {
                        r = -r;
                    }
                    t = r.to_scaled_axis();
                }
            }
            s.theta_c[i] = t;
        }
        s.step.iter().all(|v| v.is_finite())
    }
}
