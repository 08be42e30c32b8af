//! Iterative solvers on one joint chain: CCD (cyclic coordinate descent, Wang & Chen 1991) and
//! FABRIK (forward and backward reaching, Aristidou & Lasenby 2011), with per-joint
//! [`JointLimit`]s, a tolerance and an iteration cap.
//!
//! A chain is a fixed base frame (the global matrix of the first joint's parent) and one local
//! TRS per joint, each joint the child of the one before; the effector is a point in the last
//! joint's frame. Internally the chain is points `P_0..P_n` (joint origins, then the effector)
//! with `P_(i+1) = P_i + W_i·v_i`, `W_i` the joint's world rotation and `v_i` the next point in
//! its frame, scaled; all in f64, so that a 20-joint chain reaches 1e-6 of its length.
//! Scale is treated as uniform per joint (the mean of its three factors) for the children.

use glam::{DQuat, DVec3, Mat4, Quat, Vec3, Vec3A};

use super::limits::JointLimit;
use super::{IkError, arc_f64, check_finite};
use crate::scene::Transform;

/// Which chain solver.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ChainSolver {
    Ccd,
    Fabrik,
    /// FABRIK started from [`arc_seed`]'s pose instead of the input's: a planar chain with
    /// the same turn at every joint whose tip is on the target (exact when the target is in
    /// reach of such a curl, so FABRIK then has nothing or little left to do).
    FabrikArc,
}

/// Inputs of one chain solve.
#[derive(Clone, Copy, Debug)]
pub struct ChainJob<'a> {
    /// Global matrix of the first joint's parent.
    pub base: Mat4,
    /// Local transform of each joint, root first; the solve changes only rotations.
    pub locals: &'a [Transform],
    /// Empty, or one per joint.
    pub limits: &'a [Option<JointLimit>],
    /// The effector in the last joint's frame (zero: the last joint's origin).
    pub effector: Vec3,
    pub target: Vec3,
    /// Stop once the effector is this close to the target (world units).
    pub tolerance: f32,
    pub max_iterations: u32,
}

/// What a chain solve did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChainOutput {
    pub iterations: u32,
    /// Distance from the effector to the target at the end (world units).
    pub error: f64,
    pub reached: bool,
}

/// Working memory for chain solves (kept by the caller so a solve allocates nothing).
#[derive(Clone, Debug, Default)]
pub struct ChainScratch {
    q: Vec<DQuat>,
    w: Vec<DQuat>,
    v: Vec<DVec3>,
    len: Vec<f64>,
    p: Vec<DVec3>,
}

/// The chain in solver form, borrowed from a job and its scratch.
struct State<'s> {
    base_rot: DQuat,
    q: &'s mut [DQuat],
    w: &'s mut [DQuat],
    v: &'s [DVec3],
    len: &'s [f64],
    p: &'s mut [DVec3],
}

impl State<'_> {
    /// Forward kinematics: world rotations and points from the local rotations.
    fn fk(&mut self) {
        let mut parent = self.base_rot;
        for i in 0..self.q.len() {
            self.w[i] = parent * self.q[i];
            self.p[i + 1] = self.p[i] + self.w[i] * self.v[i];
            parent = self.w[i];
        }
    }

    fn effector(&self) -> DVec3 {
        self.p[self.q.len()]
    }
}

impl ChainJob<'_> {
    /// Checks the inputs: at least one joint, finite transforms, target and base, matching
    /// limits, a tolerance ≥ 0.
    pub fn validate(&self) -> Result<(), IkError> {
        if self.locals.is_empty() {
            return Err(IkError::NotAChain("the chain has no joints".into()));
        }
        if !self.limits.is_empty() && self.limits.len() != self.locals.len() {
            return Err(IkError::Mismatch(format!(
                "{} limits for {} joints (give none or one per joint)",
                self.limits.len(),
                self.locals.len()
            )));
        }
        if !self.base.is_finite() {
            return Err(IkError::NotFinite { what: "chain base matrix".into(), value: format!("{}", self.base) });
        }
        for (i, t) in self.locals.iter().enumerate() {
            if !(t.translation.is_finite() && t.rotation.is_finite() && t.scale.is_finite()) {
                return Err(IkError::NotFinite {
                    what: format!("joint {i}'s local transform"),
                    value: format!("{t:?}"),
                });
            }
        }
        for (i, l) in self.limits.iter().enumerate() {
            if let Some(l) = l {
                l.validate(i)?;
            }
        }
        check_finite("chain target", self.target)?;
        check_finite("chain effector", self.effector)?;
        if !(self.tolerance >= 0.0 && self.tolerance.is_finite()) {
            return Err(IkError::OutOfRange { what: "chain tolerance".into(), value: self.tolerance, range: "≥ 0" });
        }
        Ok(())
    }

    /// The chain in f64 form in `scratch`: base rotation, local rotations, scaled offsets and
    /// the root point (the other points and world rotations are left to `fk`).
    fn load<'s>(&self, s: &'s mut ChainScratch) -> State<'s> {
        let n = self.locals.len();
        let (base_scale, base_rot, _) = self.base.to_scale_rotation_translation();
        let mut k = ((base_scale.x + base_scale.y + base_scale.z) / 3.0) as f64;
        s.q.clear();
        s.v.clear();
        s.len.clear();
        for i in 0..n {
            let t = &self.locals[i];
            s.q.push(t.rotation.as_dquat().normalize());
            let next = if i + 1 < n { self.locals[i + 1].translation } else { self.effector };
            let v = k * (t.scale * next).as_dvec3();
            s.len.push(v.length());
            s.v.push(v);
            k *= ((t.scale.x + t.scale.y + t.scale.z) / 3.0) as f64;
        }
        s.w.resize(n, DQuat::IDENTITY);
        s.p.resize(n + 1, DVec3::ZERO);
        s.p[0] = self.base.as_dmat4().transform_point3(self.locals[0].translation.as_dvec3());
        State { base_rot: base_rot.as_dquat().normalize(), q: &mut s.q, w: &mut s.w, v: &s.v, len: &s.len, p: &mut s.p }
    }

    /// Validates, solves with `solver`, and writes the joints' locals to `out` (same length
    /// as `locals`; only rotations change).
    pub fn run(
        &self,
        solver: ChainSolver,
        scratch: &mut ChainScratch,
        out: &mut [Transform],
    ) -> Result<ChainOutput, IkError> {
        self.validate()?;
        if out.len() != self.locals.len() {
            return Err(IkError::Mismatch(format!("{} output locals for {} joints", out.len(), self.locals.len())));
        }
        let target = self.target.as_dvec3();
        let tol = self.tolerance as f64;
        let mut st = self.load(scratch);
        let constrained = self.limits.iter().any(Option::is_some);
        // The seed places every point and the orientation pass sets every rotation from the
        // root on, so only the other paths need the input pose's forward kinematics.
        if solver == ChainSolver::FabrikArc && arc_seed(&mut st, target) {
            if !constrained {
                // The seed is exact, so rotations fitted in f32 (what the output holds
                // anyway) usually end within the tolerance; else the f64 path goes on.
                let error = orient_f32(&st, self.locals, out, target);
                if error <= tol {
                    return Ok(ChainOutput { iterations: 0, error, reached: true });
                }
            }
            orient_to_points(&mut st, constrained.then_some(self.limits));
        } else {
            st.fk();
        }
        let mut iterations = 0;
        let mut error = (st.effector() - target).length();
        while error > tol && iterations < self.max_iterations {
            match solver {
                ChainSolver::Ccd => self.ccd_sweep(&mut st, target),
                ChainSolver::Fabrik | ChainSolver::FabrikArc => {
                    fabrik_iteration(&mut st, target, constrained.then_some(self.limits))
                }
            }
            iterations += 1;
            error = (st.effector() - target).length();
        }
        if solver != ChainSolver::Ccd && !constrained && iterations > 0 {
            // The positional passes left the rotations behind; fit them to the points.
            orient_to_points(&mut st, None);
            error = (st.effector() - target).length();
        }
        // Every path leaves the rotations normalized (load, the CCD sweep, the orientation).
        for ((o, t), q) in out.iter_mut().zip(self.locals).zip(st.q.iter()) {
            *o = Transform { rotation: q.as_quat(), ..*t };
        }
        Ok(ChainOutput { iterations, error, reached: error <= tol })
    }

    /// One CCD sweep, tip to root: each joint turns the effector toward the target. Going from
    /// the tip, a joint's ancestors have not moved yet, so only the effector needs updating
    /// inside the sweep; forward kinematics refreshes the rest at its end.
    fn ccd_sweep(&self, st: &mut State, target: DVec3) {
        let mut e = st.effector();
        for i in (0..st.q.len()).rev() {
            let parent = if i == 0 { st.base_rot } else { st.w[i - 1] };
            let pivot = st.p[i];
            let turn = arc_f64(e - pivot, target - pivot);
            let mut q = parent.conjugate() * turn * st.w[i];
            if let Some(Some(limit)) = self.limits.get(i) {
                q = limit.project(q);
            }
            let w = parent * q;
            let applied = w * st.w[i].conjugate();
            e = pivot + applied * (e - pivot);
            st.q[i] = q.normalize();
            st.w[i] = w;
        }
        st.fk();
    }
}

/// One FABRIK iteration: the backward pass from the target, then the forward pass from the
/// root (with limits: through the joints' rotations, see [`orient_to_points`]).
fn fabrik_iteration(st: &mut State, target: DVec3, limits: Option<&[Option<JointLimit>]>) {
    let n = st.q.len();
    let root = st.p[0];
    st.p[n] = target;
    for i in (0..n).rev() {
        let d = st.p[i] - st.p[i + 1];
        let dir = d.try_normalize().unwrap_or_else(|| -(st.w[i] * st.v[i]).normalize_or_zero());
        st.p[i] = st.p[i + 1] + dir * st.len[i];
    }
    st.p[0] = root;
    match limits {
        Some(_) => orient_to_points(st, limits),
        None => {
            for i in 0..n {
                let d = st.p[i + 1] - st.p[i];
                let dir = d.try_normalize().unwrap_or_else(|| (st.w[i] * st.v[i]).normalize_or_zero());
                st.p[i + 1] = st.p[i] + dir * st.len[i];
            }
        }
    }
}

/// The uniform curl through the target: points `P_i` of a planar polyline with the chain's
/// segment lengths, segment i turned by i·φ, φ found (bracketed Newton on the squared chord
/// |Σ l_i e^(i·iφ)|², which falls from the chain's length² at φ = 0, started from its
/// small-angle expansion) so the chord is the target's distance; the plane holds the
/// root→target line and the first bone (or any perpendicular). False (points untouched) when
/// no such curl reaches the target. No trigonometry but one `sin_cos` per Newton step: the
/// directions come from the chord's components and rotation recurrences.
fn arc_seed(st: &mut State, target: DVec3) -> bool {
    let n = st.q.len();
    let root = st.p[0];
    let to = target - root;
    let d = to.length();
    let (mut segs, mut total, mut m1, mut m2) = (0usize, 0.0f64, 0.0f64, 0.0f64);
    for &l in st.len.iter().filter(|&&l| l > 0.0) {
        let k = segs as f64;
        (segs, total, m1, m2) = (segs + 1, total + l, m1 + l * k, m2 + l * k * k);
    }
    if segs == 0 || d > total || d < 1e-12 * total {
        return false;
    }
    // S(φ) = Σ l_i (cos iφ, sin iφ) over the non-zero segments, |S|² − d² and its slope.
    let chord = |phi: f64| {
        let (step_s, step_c) = phi.sin_cos();
        let (mut c, mut s) = (1.0f64, 0.0f64);
        let (mut sx, mut sy, mut dx, mut dy, mut k) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for &l in st.len.iter().filter(|&&l| l > 0.0) {
            sx += l * c;
            sy += l * s;
            dx -= l * k * s;
            dy += l * k * c;
            (c, s) = (c * step_c - s * step_s, s * step_c + c * step_s);
            k += 1.0;
        }
        let len2 = sx * sx + sy * sy;
        (len2 - d * d, 2.0 * (sx * dx + sy * dy), sx, sy, step_c, step_s)
    };
    let (mut lo, mut hi) = (0.0, std::f64::consts::TAU / segs as f64);
    if chord(hi).0 > 0.0 {
        return false;
    }
    // |S|² = L² − φ²·(L·Σ l_i i² − (Σ l_i i)²) + O(φ⁴): exact for a target near full reach.
    let curv = total * m2 - m1 * m1;
    let mut phi = if curv > 0.0 { ((total * total - d * d) / curv).sqrt() } else { 0.5 * hi };
    if !(phi > lo && phi < hi) {
        phi = 0.5 * (lo + hi);
    }
    let mut at = chord(phi);
    for _ in 0..60 {
        let (g, dg, ..) = at;
        // |c − d| ≤ 1e-13 of the chain, as |c² − d²| = |c − d|·(c + d).
        if g.abs() <= 1e-13 * total * ((g + d * d).max(0.0).sqrt() + d) {
            break;
        }
        if g > 0.0 {
            lo = phi
        } else {
            hi = phi
        }
        let next = phi - g / dg;
        phi = if dg < 0.0 && next > lo && next < hi { next } else { 0.5 * (lo + hi) };
        at = chord(phi);
    }
    let (_, _, sx, sy, step_c, step_s) = at;
    let u = to / d;
    let first = (st.base_rot * st.q[0] * st.v[0]).normalize_or_zero();
    let normal = u.cross(first).try_normalize().unwrap_or_else(|| u.any_orthonormal_vector());
    // Segment i points along cos θ_i·u + sin θ_i·(normal × u), θ_i = i·φ − α, α the chord's
    // angle: (cos α, sin α) = S/|S|, then one turn by (cos φ, sin φ) per segment.
    let side = normal.cross(u);
    let inv = (sx * sx + sy * sy).sqrt().recip();
    let (mut c, mut s) = (sx * inv, -sy * inv);
    for i in 0..n {
        st.p[i + 1] = st.p[i] + (u * c + side * s) * st.len[i];
        if st.len[i] > 0.0 {
            (c, s) = (c * step_c - s * step_s, s * step_c + c * step_s);
        }
    }
    true
}

/// Root to tip, turns each joint (by the shortest arc, in world space) so its bone points at
/// the next point, projects it into its limit, and places the next point where the bone now
/// ends: the rotations and the points agree afterwards.
fn orient_to_points(st: &mut State, limits: Option<&[Option<JointLimit>]>) {
    let mut parent = st.base_rot;
    for i in 0..st.q.len() {
        let mut w = parent * st.q[i];
        let mut q = st.q[i];
        if st.len[i] > 0.0 {
            // The world rotation turned, then the local one read from it (parent⁻¹·w).
            w = (arc_f64(w * st.v[i], st.p[i + 1] - st.p[i]) * w).normalize();
            q = (parent.conjugate() * w).normalize();
        }
        if let Some(Some(limit)) = limits.and_then(|l| l.get(i)) {
            q = limit.project(q).normalize();
            w = parent * q;
        }
        st.q[i] = q;
        st.w[i] = w;
        st.p[i + 1] = st.p[i] + w * st.v[i];
        parent = w;
    }
}

/// [`orient_to_points`] without limits in f32 (SSE), written straight to `out` (the inputs'
/// locals with new rotations); returns the effector's distance to `target`, the effector
/// placed in f64 by the f32 rotations' bones. `st.q`, `st.w` and the points beyond the root
/// are left as they were.
fn orient_f32(st: &State, locals: &[Transform], out: &mut [Transform], target: DVec3) -> f64 {
    let mut parent = st.base_rot.as_quat();
    let mut tip = st.p[0];
    for i in 0..st.q.len() {
        let mut w = parent * st.q[i].as_quat();
        let v = Vec3A::from(st.v[i].as_vec3());
        if st.len[i] > 0.0 {
            // Unit times unit: no normalization on the joint-to-joint path (the drift is a few
            // ulps per joint; each output rotation is normalized on its own).
            w = arc_f32(w * v, Vec3A::from((st.p[i + 1] - st.p[i]).as_vec3())) * w;
        }
        out[i] = Transform { rotation: (parent.conjugate() * w).normalize(), ..locals[i] };
        tip += (w * v).as_dvec3();
        parent = w;
    }
    (tip - target).length()
}

/// [`arc_f64`] in f32 (any lengths; opposite: π about a perpendicular; zero: identity).
#[inline]
fn arc_f32(from: Vec3A, to: Vec3A) -> Quat {
    let (lf2, lt2) = (from.length_squared(), to.length_squared());
    if !(lf2 > 1e-30 && lt2 > 1e-30) {
        return Quat::IDENTITY;
    }
    let ll = (lf2 * lt2).sqrt();
    let d = from.dot(to);
    let c = from.cross(to);
    if d < (-1.0 + 1e-6) * ll {
        let a = from.normalize().any_orthonormal_vector();
        return Quat::from_xyzw(a.x, a.y, a.z, 0.0);
    }
    let w = if d < 0.0 { c.length_squared() / (ll - d) } else { ll + d };
    Quat::from_xyzw(c.x, c.y, c.z, w).normalize()
}

/// Forward kinematics of a chain's locals in f64: the world position of every joint origin
/// and of the effector (the last entry). For checks and benchmarks.
pub fn chain_points(base: Mat4, locals: &[Transform], effector: Vec3) -> Vec<DVec3> {
    let mut g = base.as_dmat4();
    let mut out = Vec::with_capacity(locals.len() + 1);
    for t in locals {
        g *= glam::DMat4::from_scale_rotation_translation(
            t.scale.as_dvec3(),
            t.rotation.as_dquat().normalize(),
            t.translation.as_dvec3(),
        );
        out.push(g.w_axis.truncate());
    }
    out.push(g.transform_point3(effector.as_dvec3()));
    out
}
