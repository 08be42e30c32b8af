//! The analytic two-bone solve (shoulder–elbow–wrist, hip–knee–ankle), after ozz-animation's
//! IKTwoBoneJob.
//!
//! Given the globals of the start, mid and end joints, the mid joint turns about its hinge axis
//! until the start–end distance is the (softened, clamped) target distance — the law of
//! cosines, written for bones that need not be perpendicular to the axis — then the start
//! joint turns the end onto the start→target line, and twists about that line so the mid joint
//! lies in the half-plane of the pole vector (plus an optional twist angle). Both results are
//! corrections in the joints' own frames: `local.rotation * correction`.
//!
//! The mid joint always bends by a *positive* rotation about `mid_axis`: that axis fixes which
//! way the knee or elbow folds.

use glam::{Mat4, Quat, Vec3, Vec3A, Vec4};

use super::{IkError, check_direction, check_finite, check_unit};

/// Inputs of one two-bone solve. Positions and the pole are in the globals' (model or world)
/// space; `mid_axis` is in the mid joint's own frame.
#[derive(Clone, Copy, Debug)]
pub struct TwoBoneJob {
    /// Global matrix of the start joint (shoulder, hip).
    pub start: Mat4,
    /// Global matrix of the mid joint (elbow, knee), a descendant of start.
    pub mid: Mat4,
    /// Global matrix of the end joint (wrist, ankle), a descendant of mid.
    pub end: Mat4,
    /// Where the end joint should be.
    pub target: Vec3,
    /// The mid joint lies in the half-plane from the start→target line toward this direction.
    pub pole: Vec3,
    /// The mid joint's hinge axis in its own frame.
    pub mid_axis: Vec3,
    /// Extra turn about the start→target line, radians.
    pub twist: f32,
    /// Softening starts at this share of the chain's length (1: none). Past it the reach
    /// approaches full extension as `da + ds·(1 − e^(−(x−da)/ds))`, continuous and with a
    /// continuous slope, so the knee never snaps straight.
    pub soften: f32,
    /// 0: the input pose unchanged, 1: the full correction (nlerp in between).
    pub weight: f32,
}

/// The result: corrections for the start and mid joints' local rotations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoBoneOutput {
    pub start_correction: Quat,
    pub mid_correction: Quat,
    /// Whether the end reaches the target (within 1e-5 of the chain's length) at weight 1.
    pub reached: bool,
}

impl TwoBoneOutput {
    pub const IDENTITY: Self =
        Self { start_correction: Quat::IDENTITY, mid_correction: Quat::IDENTITY, reached: false };
}

impl Default for TwoBoneJob {
    fn default() -> Self {
        Self {
            start: Mat4::IDENTITY,
            mid: Mat4::IDENTITY,
            end: Mat4::IDENTITY,
            target: Vec3::ZERO,
            pole: Vec3::Y,
            mid_axis: Vec3::Z,
            twist: 0.0,
            soften: 1.0,
            weight: 1.0,
        }
    }
}

/// `v` in a matrix's rotation frame: `R⁻¹ v` with R the matrix's normalized columns.
#[inline]
pub fn to_frame(m: &Mat4, v: Vec3A) -> Vec3A {
    // The three dots and the three column lengths side by side (one square root and one
    // division for all three).
    let t = glam::Mat3A::from_cols(Vec3A::from_vec4(m.x_axis), Vec3A::from_vec4(m.y_axis), Vec3A::from_vec4(m.z_axis))
        .transpose();
    let len2 = t.x_axis * t.x_axis + t.y_axis * t.y_axis + t.z_axis * t.z_axis;
    let dots = t.x_axis * v.x + t.y_axis * v.y + t.z_axis * v.z;
    dots / len2.max(Vec3A::splat(1e-30)).sqrt()
}

/// A matrix's rotation frame for [`to_local`]: its transposed 3×3 and the inverses of its
/// column lengths.
type Frame = (glam::Mat3A, Vec3A);

#[inline(always)]
fn frame(m: &Mat4) -> Frame {
    let t = glam::Mat3A::from_cols(Vec3A::from_vec4(m.x_axis), Vec3A::from_vec4(m.y_axis), Vec3A::from_vec4(m.z_axis))
        .transpose();
    let len2 = t.x_axis * t.x_axis + t.y_axis * t.y_axis + t.z_axis * t.z_axis;
    (t, len2.max(Vec3A::splat(1e-30)).sqrt().recip())
}

/// A world-space rotation turned into the same rotation in a joint's own frame (as
/// [`to_frame`] on its vector part).
#[inline(always)]
fn to_local((t, inv): Frame, q: Quat) -> Quat {
    let v = (t.x_axis * q.x + t.y_axis * q.y + t.z_axis * q.z) * inv;
    Quat::from_xyzw(v.x, v.y, v.z, q.w)
}

/// nlerp from the identity to `q` by `w` (sign-aligned).
#[inline]
fn weighted(q: Quat, w: f32) -> Quat {
    if w >= 1.0 {
        return q;
    }
    let q = if q.w < 0.0 { -q } else { q };
    Quat::IDENTITY.lerp(q, w).normalize()
}

impl TwoBoneJob {
    /// Checks the inputs: finite matrices and target, a non-zero pole and mid axis, weight and
    /// soften in 0…1.
    pub fn validate(&self) -> Result<(), IkError> {
        for (what, m) in
            [("start joint matrix", &self.start), ("mid joint matrix", &self.mid), ("end joint matrix", &self.end)]
        {
            if !m.is_finite() {
                return Err(IkError::NotFinite { what: what.into(), value: format!("{m}") });
            }
        }
        check_finite("two-bone target", self.target)?;
        check_direction("pole vector", self.pole)?;
        check_direction("mid axis", self.mid_axis)?;
        check_unit("two-bone weight", self.weight)?;
        check_unit("soften ratio", self.soften)?;
        if !self.twist.is_finite() {
            return Err(IkError::NotFinite { what: "twist angle".into(), value: self.twist.to_string() });
        }
        Ok(())
    }

    /// Validates, then solves.
    pub fn run(&self) -> Result<TwoBoneOutput, IkError> {
        self.validate()?;
        Ok(self.solve())
    }

    /// The solve itself on inputs [`Self::validate`] accepted (the hot path; no checks).
    ///
    /// Written for latency: independent lengths share one SIMD square root, and the turns stay
    /// unnormalized (a quaternion of any length rotates by `q v q⁻¹`, see [`rotate`]) until
    /// the end, so only a few square roots and divisions lie one after the other.
    pub fn solve(&self) -> TwoBoneOutput {
        if self.weight <= 0.0 {
            return TwoBoneOutput::IDENTITY;
        }
        let s = Vec3A::from_vec4(self.start.w_axis);
        let m = Vec3A::from_vec4(self.mid.w_axis);
        let e = Vec3A::from_vec4(self.end.w_axis);
        let t = Vec3A::from(self.target);
        let (sm, me, st) = (m - s, e - m, t - s);
        let axis = Vec3A::from_vec4(self.mid * self.mid_axis.extend(0.0));
        // The joints' frames only depend on the inputs: ready before the turns need them.
        let (start_frame, mid_frame) = (frame(&self.start), frame(&self.mid));
        let (a2, b2) = (sm.length_squared(), me.length_squared());
        let l = sqrt4(Vec4::new(a2, b2, st.length_squared(), axis.length_squared()));
        let (a, b, x) = (l.x, l.y, l.z);
        if a <= 0.0 || b <= 0.0 {
            return TwoBoneOutput::IDENTITY;
        }
        let chain = a + b;
        let c = soften_reach(x, chain, self.soften).clamp((a - b).abs(), chain);

        // Mid joint: turn `me` about the hinge axis n so |s − e'| = c. With the parts of both
        // bones along n (an, bn) fixed, |s − e'|² = a² + b² − 2(an·bn + |A⊥||B⊥| cos ψ).
        let n = axis / l.w;
        let (ma, mb) = (-sm, me);
        let (an, bn) = (n.dot(ma), n.dot(mb));
        let (pa, pb) = (ma - n * an, mb - n * bn);
        let (la2, lb2) = (pa.length_squared(), pb.length_squared());
        let mut mid_world = (Vec3A::ZERO, 1.0);
        if la2 > 1e-24 && lb2 > 1e-24 {
            let inv = sqrt4(Vec4::new(la2, lb2, la2 * lb2, 1.0)).recip();
            let k = (((a2 + b2 - c * c) * 0.5 - an * bn) * inv.z).clamp(-1.0, 1.0);
            let (ua, ub) = (pa * inv.x, pb * inv.y);
            // The bend side: B⊥ at −acos(k) from A⊥ about n (a positive turn from straight).
            let want = ua * k - n.cross(ua) * (1.0 - k * k).max(0.0).sqrt();
            mid_world = half_turn_about(n, ub.dot(want), n.dot(ub.cross(want)));
        }
        let e1 = m + rotate(mid_world, me);

        // Start joint: the end onto the target line, then the mid into the pole's half-plane.
        let se = e1 - s;
        let lse2 = se.length_squared();
        let (u, r1) = if x > 1e-12 * chain {
            let u = st / x;
            let r1 = if lse2 > 0.0 { arc_to_unit(se, lse2.sqrt(), u, n) } else { (Vec3A::ZERO, 1.0) };
            (u, r1)
        } else {
            // No direction to the target: keep the end's (no turn).
            (se.try_normalize().unwrap_or(Vec3A::ZERO), (Vec3A::ZERO, 1.0))
        };
        // The twist turns about u exactly, so the end stays on the target line; a mid joint
        // (nearly) on that line has no half-plane to keep.
        let m1 = rotate(r1, sm);
        let twist = turn_about_unnormalized(u, m1, Vec3A::from(self.pole), 1e-5 * a);
        // |q p| = |q||p|: the product's length from the factors', off the critical path.
        let len2 = |(v, w): Turn| v.length_squared() + w * w;
        let inv = (len2(twist) * len2(r1)).sqrt().recip();
        let mut start_world = quat(twist).mul_quat(quat(r1)) * inv;
        if self.twist != 0.0 {
            start_world = Quat::from_axis_angle(u.into(), self.twist) * start_world;
        }
        TwoBoneOutput {
            start_correction: weighted(to_local(start_frame, start_world), self.weight),
            mid_correction: weighted(to_local(mid_frame, quat(mid_world).normalize()), self.weight),
            reached: self.weight >= 1.0 && (c - x).abs() <= 1e-5 * chain,
        }
    }
}

/// Lane-wise square root (SSE's `sqrtps`).
#[inline(always)]
pub(crate) fn sqrt4(v: Vec4) -> Vec4 {
    #[cfg(target_arch = "x86_64")]
    {
        // SAFETY: SSE is part of the x86_64 baseline, so the instruction always exists.
        Vec4::from(unsafe { std::arch::x86_64::_mm_sqrt_ps(v.into()) })
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        Vec4::from_array(v.to_array().map(f32::sqrt))
    }
}

/// A turn as (vector part, scalar part), of any non-zero length.
type Turn = (Vec3A, f32);

#[inline(always)]
fn quat((v, w): Turn) -> Quat {
    Quat::from_xyzw(v.x, v.y, v.z, w)
}

/// `v` turned by `q` of any non-zero length: `q v q⁻¹`, the 2/|q|² doing the normalization.
#[inline(always)]
fn rotate((q, w): Turn, v: Vec3A) -> Vec3A {
    let k = 2.0 / (q.length_squared() + w * w);
    let t = q.cross(v) * k;
    v + t * w + q.cross(t)
}

/// The turn about unit `n` whose angle has cosine `c` and sine `s`, unnormalized:
/// (1 + cos θ, sin θ) is a multiple of (cos θ/2, sin θ/2); near a half turn, where 1 + cos θ
/// cancels, sin²θ/(1 − cos θ) is the same number without the cancellation.
#[inline(always)]
fn half_turn_about(n: Vec3A, c: f32, s: f32) -> Turn {
    let w = if c < 0.0 { s * s / (1.0 - c) } else { 1.0 + c };
    if w <= 1e-12 { (n, 0.0) } else { (n * s, w) }
}

/// The shortest turn from `a` (of length `la` > 0) to unit `u`, unnormalized:
/// (a × u, |a| + a·u) is |a| times (â × u, 1 + â·u). Antiparallel: π about `fallback` made
/// perpendicular to `a`.
#[inline(always)]
fn arc_to_unit(a: Vec3A, la: f32, u: Vec3A, fallback: Vec3A) -> Turn {
    let d = a.dot(u);
    if d < (-1.0 + 1e-6) * la {
        let a = a / la;
        let axis = (fallback - a * a.dot(fallback)).try_normalize().unwrap_or_else(|| a.any_orthonormal_vector());
        return (axis, 0.0);
    }
    let c = a.cross(u);
    // |a| + a·u cancels when the two are nearly opposite; |a × u|² / (|a| − a·u) is the same
    // number without the cancellation.
    let w = if d < 0.0 { c.length_squared() / (la - d) } else { la + d };
    (c, w)
}

/// The turn about unit `n` taking the part of `u` perpendicular to `n` onto that of `v`, with
/// the axis exactly `n` (so points on `n` stay put) and without trigonometry; unnormalized,
/// one square root for both parts' lengths. Identity when either part is not longer than `eps`.
#[inline(always)]
fn turn_about_unnormalized(n: Vec3A, u: Vec3A, v: Vec3A, eps: f32) -> Turn {
    let (pu, pv) = (u - n * n.dot(u), v - n * n.dot(v));
    let (lu2, lv2) = (pu.length_squared(), pv.length_squared());
    if lu2 <= eps * eps || lv2 <= eps * eps {
        return (Vec3A::ZERO, 1.0);
    }
    let r = (lu2 * lv2).sqrt().recip();
    half_turn_about(n, pu.dot(pv) * r, n.dot(pu.cross(pv)) * r)
}

/// The reach the solve aims for at target distance `x` on a chain of length `chain`: `x` up
/// to `soften·chain`, then `da + ds·(1 − e^(−(x − da)/ds))` (da = soften·chain,
/// ds = chain − da), which approaches the full length smoothly.
pub fn soften_reach(x: f32, chain: f32, soften: f32) -> f32 {
    let da = chain * soften;
    let ds = chain - da;
    if x > da && ds > 0.0 { da + ds * (1.0 - (-(x - da) / ds).exp()) } else { x }
}
