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
        if solver == ChainSolver::FabrikArc && arc_seed(&mut st, target, tol) {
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
/// segment lengths, segment i turned by i·φ, φ found so the chord is the target's distance;
/// the plane holds the root→target line and the first bone (or any perpendicular). False
/// (points untouched) when no such curl reaches the target.
///
/// The unknown is c = cos φ rather than φ: with T_k and U_k the Chebyshev polynomials,
/// cos kφ = T_k(c) and sin kφ = sin φ·U_(k−1)(c), so the chord S(φ) = Σ l_k e^(i·kφ) has
/// |S|² = X² + (1 − c²)·Y², X = Σ l_k T_k(c), Y = Σ l_k U_(k−1)(c): a polynomial in c of
/// degree (segments − 1), rising from its value at c = cos(2π/segments) to the chain's
/// length² at c = 1. Bracketed Newton on it needs no trigonometry (one square root at the end
/// for sin φ), and for two segments it is linear, so the first step (the expansion at full
/// reach) is the law of cosines and exact.
fn arc_seed(st: &mut State, target: DVec3, tol: f64) -> bool {
    let n = st.q.len();
    let root = st.p[0];
    let to = target - root;
    let d2 = to.length_squared();
    let d = d2.sqrt();
    let (mut segs, mut total, mut m1, mut m2) = (0usize, 0.0f64, 0.0f64, 0.0f64);
    for &l in st.len.iter().filter(|&&l| l > 0.0) {
        let k = segs as f64;
        (segs, total, m1, m2) = (segs + 1, total + l, m1 + l * k, m2 + l * k * k);
    }
    if segs < 2 || d > total || d < 1e-12 * total {
        return false;
    }
    let chord = |c: f64| curl_chord(st.len, c, d2);
    let (mut lo, mut hi) = (
        match segs {
            2 => -1.0,
            3 => -0.5,
            4 => 0.0,
            _ => (std::f64::consts::TAU / segs as f64).cos(),
        },
        1.0f64,
    );
    // Whether the curl reaches at all (|S|² ≤ d² at the bracket's low end) is asked only when
    // the iteration would leave the bracket: a root found inside answers it.
    let mut lo_checked = false;
    let mut reaches_lo = |lo: f64| {
        let ok = lo_checked || chord(lo).0 <= 0.0;
        lo_checked = true;
        ok
    };
    // |S|² = L² − 2(1 − c)·(L·Σ l_k k² − (Σ l_k k)²) + O((1 − c)²): exact for two segments,
    // and for any chain near full reach.
    let curv = total * m2 - m1 * m1;
    let mut c = if curv > 0.0 { 1.0 - (total * total - d2) / (2.0 * curv) } else { 0.5 * (lo + hi) };
    if !(c > lo && c < hi) {
        if !reaches_lo(lo) {
            return false;
        }
        c = 0.5 * (lo + hi);
    }
    let mut at = chord(c);
    // The chord within 1e-13 of the chain, or a thousandth of the solve's tolerance: the
    // f32 rotations that carry the seed out end ~1e-7 of the chain away anyway.
    let close = (1e-13 * total).max(1e-3 * tol);
    for _ in 0..60 {
        let (g, dg, ddg, ..) = at;
        // |c − d| ≤ close, as |c² − d²| = |c − d|·(c + d).
        if g.abs() <= close * ((g + d2).max(0.0).sqrt() + d) {
            break;
        }
        if g > 0.0 {
            hi = c
        } else {
            lo = c
        }
        // Halley's step (third order; the polynomial bends too much for Newton's to be quick
        // on deep curls), bisection where it would leave the bracket.
        let den = 2.0 * dg * dg - g * ddg;
        let next = if den != 0.0 { c - 2.0 * g * dg / den } else { c - g / dg };
        c = if dg > 0.0 && next > lo && next < hi {
            next
        } else {
            if !reaches_lo(lo) {
                return false;
            }
            0.5 * (lo + hi)
        };
        at = chord(c);
    }
    if at.0.abs() > close * ((at.0 + d2).max(0.0).sqrt() + d) && !reaches_lo(lo) {
        return false;
    }
    let (.., x, y) = at;
    let (step_c, step_s) = (c, (1.0 - c * c).max(0.0).sqrt());
    let (sx, sy) = (x, step_s * y);
    let u = to * d.recip();
    // Any length: only the direction of its cross product with u is used.
    let first = st.base_rot * st.q[0] * st.v[0];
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

/// The uniform curl's |S|² − d² at c = cos φ, its first and second slopes in c, and X, Y
/// (see [`arc_seed`]); T_k and U_(k−1) and their slopes by the recurrence
/// P_(k+1) = 2c·P_k − P_(k−1), over the segments of non-zero length.
fn curl_chord(len: &[f64], c: f64, d2: f64) -> (f64, f64, f64, f64, f64) {
    let c2 = c + c;
    let (mut t0, mut t1, mut dt0, mut dt1, mut et0, mut et1) = (1.0f64, c, 0.0f64, 1.0f64, 0.0f64, 0.0f64);
    let (mut u0, mut u1, mut du0, mut du1, mut eu0, mut eu1) = (0.0f64, 1.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let (mut x, mut y, mut dx, mut dy, mut ex, mut ey) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for &l in len.iter().filter(|&&l| l > 0.0) {
        (x, dx, ex) = (x + l * t0, dx + l * dt0, ex + l * et0);
        (y, dy, ey) = (y + l * u0, dy + l * du0, ey + l * eu0);
        (t0, t1, dt0, dt1, et0, et1) =
            (t1, c2 * t1 - t0, dt1, 2.0 * t1 + c2 * dt1 - dt0, et1, 4.0 * dt1 + c2 * et1 - et0);
        (u0, u1, du0, du1, eu0, eu1) =
            (u1, c2 * u1 - u0, du1, 2.0 * u1 + c2 * du1 - du0, eu1, 4.0 * du1 + c2 * eu1 - eu0);
    }
    let s2 = 1.0 - c * c;
    let g = x * x + s2 * y * y - d2;
    let g1 = 2.0 * (x * dx - c * y * y + s2 * y * dy);
    let g2 = 2.0 * (dx * dx + x * ex - y * y - 4.0 * c * y * dy + s2 * (dy * dy + y * ey));
    (g, g1, g2, x, y)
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
///
/// Only the world rotations carry from joint to joint, so the loop keeps that chain short:
/// they are left unnormalized (a rotation by `q` is `q v q*` over |q|², and the turn onto the
/// next segment only needs the bone's direction), so no square root or division sits on it;
/// each output rotation is normalized on its own, off the chain.
fn orient_f32(st: &State, locals: &[Transform], out: &mut [Transform], target: DVec3) -> f64 {
    let mut parent = st.base_rot.as_quat();
    let mut tip = st.p[0];
    for i in 0..st.q.len() {
        let mut n = parent.length_squared();
        if !(1e-12..=1e12).contains(&n) {
            // Far from unit after many joints' turns: back to unit before f32 runs out.
            parent = parent.normalize();
            n = 1.0;
        }
        let q = st.q[i].as_quat();
        let v = Vec3A::from(st.v[i].as_vec3());
        let mut w = parent * q;
        if st.len[i] > 0.0 {
            // The bone in world space times n, and the segment: both of length len[i].
            let from = rotate_unnormalized(parent, q * v);
            let to = Vec3A::from((st.p[i + 1] - st.p[i]).as_vec3());
            w = arc_scaled_f32(from, to, n * (st.len[i] * st.len[i]) as f32) * w;
        }
        out[i] = Transform { rotation: (parent.conjugate() * w).normalize(), ..locals[i] };
        tip += (rotate_unnormalized(w, v) / w.length_squared()).as_dvec3();
        parent = w;
    }
    (tip - target).length()
}

/// `q v q*` for any quaternion: `v` turned by the rotation `q` stands for, times |q|².
#[inline(always)]
fn rotate_unnormalized(q: Quat, v: Vec3A) -> Vec3A {
    let u = Vec3A::new(q.x, q.y, q.z);
    v * (q.w * q.w - u.dot(u)) + u * (2.0 * u.dot(v)) + u.cross(v) * (2.0 * q.w)
}

/// The shortest turn from `from` onto `to` whose lengths multiply to `ll` > 0, as a
/// quaternion of length² 2(1 + cos θ) (not normalized: see [`orient_f32`]); opposite
/// directions: a unit half turn about a perpendicular.
#[inline(always)]
fn arc_scaled_f32(from: Vec3A, to: Vec3A, ll: f32) -> Quat {
    let d = from.dot(to);
    let c = from.cross(to);
    if !(ll > 1e-30 && ll < f32::INFINITY) || d < (-1.0 + 1e-6) * ll {
        return arc_f32(from, to);
    }
    let k = ll.recip();
    // |a||b| + a·b cancels when the two are nearly opposite (see arc_f64).
    let w = if d < 0.0 { c.length_squared() / (ll - d) } else { ll + d };
    Quat::from_xyzw(c.x * k, c.y * k, c.z * k, w * k)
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
