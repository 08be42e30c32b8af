//! Four two-bone solves side by side, one per SIMD lane (f32 SoA in glam's `Vec4`, as the
//! packed sampling path of `anim::sample` keeps its lanes): the crowd's path, where lane i is
//! one limb of character i. The math is [`super::two_bone`]'s — the law of cosines about the
//! hinge axis, the end onto the start→target line, the mid joint into the pole's half-plane —
//! written branch-free over lanes (each branch of the scalar solve is a lane mask here).
//!
//! Differences from [`super::two_bone::TwoBoneJob`]: positions and frames come as lanes rather
//! than matrices, and the hinge axis is given in world space (the crowd finds it from the
//! clip's bend in world space, so going through the mid joint's frame and back is a waste).
//! The outputs are the world rotations (for refreshing the moved globals as a rigid motion
//! about each pivot) as well as the local corrections.

use glam::{BVec4A, Mat3A, Mat4, Quat, Vec3, Vec3A, Vec4};

pub(crate) use super::two_bone::sqrt4;
use super::two_bone::{TwoBoneJob, soften_reach};

/// Four 3-vectors, one per lane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct V3x4 {
    pub x: Vec4,
    pub y: Vec4,
    pub z: Vec4,
}

/// Four quaternions, one per lane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Q4 {
    pub x: Vec4,
    pub y: Vec4,
    pub z: Vec4,
    pub w: Vec4,
}

impl V3x4 {
    pub const ZERO: Self = Self { x: Vec4::ZERO, y: Vec4::ZERO, z: Vec4::ZERO };

    /// The same vector in every lane.
    #[inline(always)]
    pub fn splat(v: Vec3) -> Self {
        Self { x: Vec4::splat(v.x), y: Vec4::splat(v.y), z: Vec4::splat(v.z) }
    }

    /// Lane i is `v[i]`.
    #[inline(always)]
    pub fn from_lanes(v: [Vec3; 4]) -> Self {
        Self {
            x: Vec4::new(v[0].x, v[1].x, v[2].x, v[3].x),
            y: Vec4::new(v[0].y, v[1].y, v[2].y, v[3].y),
            z: Vec4::new(v[0].z, v[1].z, v[2].z, v[3].z),
        }
    }

    /// Lane `i`.
    #[inline(always)]
    pub fn lane(&self, i: usize) -> Vec3 {
        Vec3::new(self.x[i], self.y[i], self.z[i])
    }

    #[inline(always)]
    pub fn dot(self, o: Self) -> Vec4 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    #[inline(always)]
    pub fn cross(self, o: Self) -> Self {
        Self { x: self.y * o.z - self.z * o.y, y: self.z * o.x - self.x * o.z, z: self.x * o.y - self.y * o.x }
    }

    #[inline(always)]
    pub fn length_squared(self) -> Vec4 {
        self.dot(self)
    }

    #[inline(always)]
    pub fn scale(self, s: Vec4) -> Self {
        Self { x: self.x * s, y: self.y * s, z: self.z * s }
    }

    /// Lane by lane: `a` where `mask`, else `b`.
    #[inline(always)]
    pub fn select(mask: BVec4A, a: Self, b: Self) -> Self {
        Self { x: Vec4::select(mask, a.x, b.x), y: Vec4::select(mask, a.y, b.y), z: Vec4::select(mask, a.z, b.z) }
    }

    /// All four lanes at once (one 4×4 transpose).
    #[inline(always)]
    pub fn to_lanes(self) -> [Vec3; 4] {
        let t = Mat4::from_cols(self.x, self.y, self.z, Vec4::ZERO).transpose();
        [t.x_axis, t.y_axis, t.z_axis, t.w_axis].map(Vec4::truncate)
    }

    /// [`V3x4::to_lanes`] as `Vec3A`s (w = 0): each lane stays a whole register, with no
    /// 12-byte stores for a 16-byte load to wait on.
    #[inline(always)]
    pub fn to_lanes_a(self) -> [Vec3A; 4] {
        let t = Mat4::from_cols(self.x, self.y, self.z, Vec4::ZERO).transpose();
        [t.x_axis, t.y_axis, t.z_axis, t.w_axis].map(Vec3A::from_vec4)
    }
}

impl std::ops::Add for V3x4 {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self { x: self.x + o.x, y: self.y + o.y, z: self.z + o.z }
    }
}

impl std::ops::Sub for V3x4 {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self { x: self.x - o.x, y: self.y - o.y, z: self.z - o.z }
    }
}

impl std::ops::Neg for V3x4 {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self { x: -self.x, y: -self.y, z: -self.z }
    }
}

impl Q4 {
    pub const IDENTITY: Self = Self { x: Vec4::ZERO, y: Vec4::ZERO, z: Vec4::ZERO, w: Vec4::ONE };

    /// From a vector part and a scalar part.
    #[inline(always)]
    pub fn new(v: V3x4, w: Vec4) -> Self {
        Self { x: v.x, y: v.y, z: v.z, w }
    }

    #[inline(always)]
    pub fn vector(&self) -> V3x4 {
        V3x4 { x: self.x, y: self.y, z: self.z }
    }

    /// Lane `i`.
    #[inline(always)]
    pub fn lane(&self, i: usize) -> Quat {
        Quat::from_xyzw(self.x[i], self.y[i], self.z[i], self.w[i])
    }

    /// All four lanes at once (one 4×4 transpose).
    #[inline(always)]
    pub fn to_lanes(self) -> [Quat; 4] {
        let t = Mat4::from_cols(self.x, self.y, self.z, self.w).transpose();
        [t.x_axis, t.y_axis, t.z_axis, t.w_axis].map(Quat::from_vec4)
    }

    /// Lane i is `q[i]`.
    #[inline(always)]
    pub fn from_lanes(q: [Quat; 4]) -> Self {
        Self {
            x: Vec4::new(q[0].x, q[1].x, q[2].x, q[3].x),
            y: Vec4::new(q[0].y, q[1].y, q[2].y, q[3].y),
            z: Vec4::new(q[0].z, q[1].z, q[2].z, q[3].z),
            w: Vec4::new(q[0].w, q[1].w, q[2].w, q[3].w),
        }
    }

    #[inline(always)]
    pub fn length_squared(&self) -> Vec4 {
        self.x * self.x + self.y * self.y + self.z * self.z + self.w * self.w
    }

    /// Each lane divided by its length (lanes of zero length become NaN: callers mask them).
    #[inline(always)]
    pub fn normalize(self) -> Self {
        let inv = sqrt4(self.length_squared()).recip();
        Self { x: self.x * inv, y: self.y * inv, z: self.z * inv, w: self.w * inv }
    }

    /// The Hamilton product `self * o` lane by lane.
    #[inline(always)]
    pub fn mul_quat(self, o: Self) -> Self {
        let (a, b) = (self.vector(), o.vector());
        let v = b.scale(self.w) + a.scale(o.w) + a.cross(b);
        Self::new(v, self.w * o.w - a.dot(b))
    }

    /// `v` turned by the rotation this quaternion stands for, of any non-zero length
    /// (`q v q⁻¹`, which needs no normalization: the 2/|q|² factor does it).
    #[inline(always)]
    pub fn rotate(self, v: V3x4) -> V3x4 {
        let q = self.vector();
        let k = Vec4::splat(2.0) / self.length_squared();
        let t = q.cross(v).scale(k);
        v + t.scale(self.w) + q.cross(t)
    }

    /// Each lane's rotation matrix (unit quaternions) as four `Mat3A`s: the columns made in
    /// lanes (glam's `Mat3A::from_quat` formula, four at a time) and then transposed out,
    /// rather than four scalar conversions.
    #[inline(always)]
    pub fn to_mat3_lanes(self) -> [Mat3A; 4] {
        let (x2, y2, z2) = (self.x + self.x, self.y + self.y, self.z + self.z);
        let (xx, xy, xz) = (self.x * x2, self.x * y2, self.x * z2);
        let (yy, yz, zz) = (self.y * y2, self.y * z2, self.z * z2);
        let (wx, wy, wz) = (self.w * x2, self.w * y2, self.w * z2);
        let one = Vec4::ONE;
        let cx = V3x4 { x: one - (yy + zz), y: xy + wz, z: xz - wy }.to_lanes_a();
        let cy = V3x4 { x: xy - wz, y: one - (xx + zz), z: yz + wx }.to_lanes_a();
        let cz = V3x4 { x: xz + wy, y: yz - wx, z: one - (xx + yy) }.to_lanes_a();
        std::array::from_fn(|i| Mat3A::from_cols(cx[i], cy[i], cz[i]))
    }

    /// Lane by lane: `a` where `mask`, else `b`.
    #[inline(always)]
    pub fn select(mask: BVec4A, a: Self, b: Self) -> Self {
        Self {
            x: Vec4::select(mask, a.x, b.x),
            y: Vec4::select(mask, a.y, b.y),
            z: Vec4::select(mask, a.z, b.z),
            w: Vec4::select(mask, a.w, b.w),
        }
    }
}

/// Four two-bone solves (see the module's notes for what differs from [`TwoBoneJob`]).
#[derive(Clone, Copy, Debug)]
pub struct TwoBoneJob4 {
    /// World positions of the start, mid and end joints.
    pub start: V3x4,
    pub mid: V3x4,
    pub end: V3x4,
    /// The rotation-and-scale columns of the start and mid joints' global matrices (for the
    /// corrections in the joints' own frames).
    pub start_axes: [V3x4; 3],
    pub mid_axes: [V3x4; 3],
    pub target: V3x4,
    pub pole: V3x4,
    /// The mid joint's hinge axis in world space (need not be unit).
    pub axis: V3x4,
    pub twist: Vec4,
    pub soften: Vec4,
    pub weight: Vec4,
}

/// The results of four solves.
#[derive(Clone, Copy, Debug)]
pub struct TwoBoneOutput4 {
    /// The turns in world space: the start joint's about the start, the mid joint's about
    /// the mid (applied first).
    pub start_world: Q4,
    pub mid_world: Q4,
    /// The same turns in the joints' own frames (`local.rotation * correction`).
    pub start_correction: Q4,
    pub mid_correction: Q4,
    pub reached: BVec4A,
}

/// The columns of a matrix's upper 3×3 as lanes.
fn axes_of(m: [&Mat4; 4]) -> [V3x4; 3] {
    let (axes, _) = matrix_lanes(m);
    axes
}

/// Four matrices as lanes: the columns of their upper 3×3 and their translations. Each
/// column of the four is one 4×4 transpose (shuffles) rather than sixteen scalar loads.
#[inline(always)]
pub fn matrix_lanes(m: [&Mat4; 4]) -> ([V3x4; 3], V3x4) {
    let col = |c: usize| {
        let t = Mat4::from_cols(m[0].col(c), m[1].col(c), m[2].col(c), m[3].col(c)).transpose();
        V3x4 { x: t.x_axis, y: t.y_axis, z: t.z_axis }
    };
    ([col(0), col(1), col(2)], col(3))
}

/// Lane i is the translation of `m[i]`.
#[inline(always)]
pub fn translation_lanes(m: [&Mat4; 4]) -> V3x4 {
    let t = Mat4::from_cols(m[0].w_axis, m[1].w_axis, m[2].w_axis, m[3].w_axis).transpose();
    V3x4 { x: t.x_axis, y: t.y_axis, z: t.z_axis }
}

/// `v` (lanes) in the frames of `axes`: the dots with the columns over the columns' lengths.
#[inline(always)]
pub fn to_frames(axes: &[V3x4; 3], v: V3x4) -> V3x4 {
    let d = |a: V3x4| a.dot(v) / sqrt4(a.length_squared().max(Vec4::splat(1e-30)));
    V3x4 { x: d(axes[0]), y: d(axes[1]), z: d(axes[2]) }
}

/// The turn about unit `n` taking the part of `u` perpendicular to `n` onto that of `v`, lane
/// by lane (as `two_bone::turn_about`); identity where either part is not longer than `eps`.
/// Unnormalized: length² is 2(1 + cos θ), or 1 for a half turn.
#[inline(always)]
fn turn_about4(n: V3x4, u: V3x4, v: V3x4, eps: Vec4) -> Q4 {
    let pu = u - n.scale(n.dot(u));
    let pv = v - n.scale(n.dot(v));
    let (lu2, lv2) = (pu.length_squared(), pv.length_squared());
    let ok = lu2.cmpgt(eps * eps) & lv2.cmpgt(eps * eps);
    let inv = sqrt4(lu2 * lv2).recip();
    let c = pu.dot(pv) * inv;
    let s = n.dot(pu.cross(pv)) * inv;
    // 1 + cos θ cancels near a half turn; sin²θ / (1 − cos θ) is the same number without it.
    let w = Vec4::select(c.cmplt(Vec4::ZERO), s * s / (Vec4::ONE - c), Vec4::ONE + c);
    let half = w.cmple(Vec4::splat(1e-12));
    let q = Q4::select(half, Q4::new(n, Vec4::ZERO), Q4::new(n.scale(s), w));
    Q4::select(ok, q, Q4::IDENTITY)
}

/// nlerp from the identity by `w`, lane by lane (sign-aligned), normalized.
#[inline(always)]
fn weighted4(q: Q4, w: Vec4) -> Q4 {
    let q = q.normalize();
    if w.cmpge(Vec4::ONE).all() {
        return q;
    }
    let flip = Vec4::select(q.w.cmplt(Vec4::ZERO), Vec4::NEG_ONE, Vec4::ONE) * w;
    let one_w = Vec4::ONE - w;
    let l = Q4 { x: q.x * flip, y: q.y * flip, z: q.z * flip, w: q.w * flip + one_w }.normalize();
    Q4::select(w.cmpge(Vec4::ONE), q, l)
}

impl TwoBoneJob4 {
    /// Four scalar jobs packed (validated or not: the solve checks nothing). The hinge axis
    /// goes to world space through each mid matrix, as the scalar solve takes it.
    pub fn from_jobs(jobs: &[TwoBoneJob; 4]) -> Self {
        let pos = |f: fn(&TwoBoneJob) -> Vec3| V3x4::from_lanes(std::array::from_fn(|i| f(&jobs[i])));
        let lanes = |f: fn(&TwoBoneJob) -> f32| Vec4::from_array(std::array::from_fn(|i| f(&jobs[i])));
        Self {
            start: pos(|j| j.start.w_axis.truncate()),
            mid: pos(|j| j.mid.w_axis.truncate()),
            end: pos(|j| j.end.w_axis.truncate()),
            start_axes: axes_of(std::array::from_fn(|i| &jobs[i].start)),
            mid_axes: axes_of(std::array::from_fn(|i| &jobs[i].mid)),
            target: pos(|j| j.target),
            pole: pos(|j| j.pole),
            axis: pos(|j| j.mid.transform_vector3(j.mid_axis)),
            twist: lanes(|j| j.twist),
            soften: lanes(|j| j.soften),
            weight: lanes(|j| j.weight),
        }
    }

    /// The four solves (inputs as [`TwoBoneJob::validate`] accepts them, lane by lane).
    /// Inlined into its callers so that a caller compiled for a wider instruction set (the
    /// crowd's AVX2 path) gets this in that set too.
    #[inline(always)]
    pub fn solve(&self) -> TwoBoneOutput4 {
        let (s, m, e, t) = (self.start, self.mid, self.end, self.target);
        let (sm, me, st) = (m - s, e - m, t - s);
        let (a2, b2, x2) = (sm.length_squared(), me.length_squared(), st.length_squared());
        let (a, b, x) = (sqrt4(a2), sqrt4(b2), sqrt4(x2));
        let chain = a + b;
        let live = a.cmpgt(Vec4::ZERO) & b.cmpgt(Vec4::ZERO) & self.weight.cmpgt(Vec4::ZERO);
        let mut reach = x;
        if self.soften.cmplt(Vec4::ONE).any() {
            reach = Vec4::from_array(std::array::from_fn(|i| soften_reach(x[i], chain[i], self.soften[i])));
        }
        let c = reach.max((a - b).abs()).min(chain);

        // Mid joint: |s − e'| = c by a turn about the hinge axis n (see two_bone.rs).
        let n = self.axis.scale(sqrt4(self.axis.length_squared()).recip());
        let (an, bn) = (-n.dot(sm), n.dot(me));
        let (pa, pb) = (-sm - n.scale(an), me - n.scale(bn));
        let (la2, lb2) = (pa.length_squared(), pb.length_squared());
        let bend = la2.cmpgt(Vec4::splat(1e-24)) & lb2.cmpgt(Vec4::splat(1e-24));
        let (la, lb) = (sqrt4(la2), sqrt4(lb2));
        let k = (((a2 + b2 - c * c) * Vec4::splat(0.5) - an * bn) / (la * lb)).clamp(Vec4::NEG_ONE, Vec4::ONE);
        let ua = pa.scale(la.recip());
        let want = ua.scale(k) - n.cross(ua).scale(sqrt4((Vec4::ONE - k * k).max(Vec4::ZERO)));
        let mid_world = Q4::select(live & bend, turn_about4(n, pb, want, Vec4::ZERO), Q4::IDENTITY);
        let e1 = m + mid_world.rotate(me);

        // Start joint: the end onto the target line, then the mid into the pole's half-plane.
        let se = e1 - s;
        let lse2 = se.length_squared();
        let on_line = x.cmpgt(Vec4::splat(1e-12) * chain);
        let u_t = st.scale(x.recip());
        let d = V3x4::select(lse2.cmpgt(Vec4::ZERO), se.scale(sqrt4(lse2).recip()), V3x4::ZERO);
        let u = V3x4::select(on_line, u_t, d);
        let r1 = Q4::select(lse2.cmpgt(Vec4::ZERO), arc4(d, u, n), Q4::IDENTITY);
        let m1 = r1.rotate(sm);
        let mut start_world = turn_about4(u, m1, self.pole, Vec4::splat(1e-5) * a).mul_quat(r1);
        if self.twist.cmpne(Vec4::ZERO).any() {
            let sc: [(f32, f32); 4] = std::array::from_fn(|i| (0.5 * self.twist[i]).sin_cos());
            let tw = Q4::new(u.scale(Vec4::from_array(sc.map(|p| p.0))), Vec4::from_array(sc.map(|p| p.1)));
            start_world = tw.mul_quat(start_world.normalize());
        }
        // A target on the start joint with the end folded onto it has no direction to keep.
        let l2 = start_world.length_squared();
        let live_start = live & l2.cmpgt(Vec4::ZERO) & l2.cmplt(Vec4::INFINITY);
        let start_world = Q4::select(live_start, start_world.normalize(), Q4::IDENTITY);
        let mid_world = Q4::select(live, mid_world.normalize(), Q4::IDENTITY);
        let local = |axes: &[V3x4; 3], q: Q4| Q4::new(to_frames(axes, q.vector()), q.w);
        let full = self.weight.cmpge(Vec4::ONE);
        TwoBoneOutput4 {
            start_correction: weighted4(local(&self.start_axes, start_world), self.weight),
            mid_correction: weighted4(local(&self.mid_axes, mid_world), self.weight),
            start_world,
            mid_world,
            reached: live & full & (c - x).abs().cmple(Vec4::splat(1e-5) * chain),
        }
    }
}

/// The shortest turn from unit `d` to unit `u`, lane by lane (as `two_bone::arc_unit`;
/// antiparallel lanes: a half turn about `fallback` made perpendicular to `d`). Unnormalized.
#[inline(always)]
fn arc4(d: V3x4, u: V3x4, fallback: V3x4) -> Q4 {
    let dd = d.dot(u);
    let w = Vec4::select(dd.cmplt(Vec4::ZERO), (d + u).length_squared() * Vec4::splat(0.5), Vec4::ONE + dd);
    let q = Q4::new(d.cross(u), w);
    let opposite = dd.cmplt(Vec4::splat(-1.0 + 1e-6));
    if !opposite.any() {
        return q;
    }
    let half = std::array::from_fn(|i| {
        let (d, f) = (Vec3A::from(d.lane(i)), Vec3A::from(fallback.lane(i)));
        let axis = (f - d * d.dot(f)).try_normalize().unwrap_or_else(|| d.any_orthonormal_vector());
        Quat::from_xyzw(axis.x, axis.y, axis.z, 0.0)
    });
    Q4::select(opposite, Q4::from_lanes(half), q)
}

/// `v` (lanes) through the inverse of `axes` as a rotation with a scale per axis (the columns
/// orthogonal, as a TRS global without shear has them): each column's dot over its length².
#[inline(always)]
fn to_frames_inv(axes: &[V3x4; 3], v: V3x4) -> V3x4 {
    let d = |a: V3x4| a.dot(v) / a.length_squared().max(Vec4::splat(1e-30));
    V3x4 { x: d(axes[0]), y: d(axes[1]), z: d(axes[2]) }
}

/// `v` over its length, lanes of zero length left zero (and a mask of the others).
#[inline(always)]
fn try_normalize4(v: V3x4) -> (V3x4, BVec4A) {
    let l2 = v.length_squared();
    let ok = l2.cmpgt(Vec4::ZERO) & l2.cmplt(Vec4::INFINITY);
    (V3x4::select(ok, v.scale(sqrt4(l2).recip()), V3x4::ZERO), ok)
}

/// Four aim solves side by side (as [`super::aim::AimJob`], lane by lane). The joint comes
/// as its origin and its global matrix's columns, which must be orthogonal (a rotation and a
/// scale per axis, no shear): the target and the pole go into its frame through them.
#[derive(Clone, Copy, Debug)]
pub struct AimJob4 {
    pub position: V3x4,
    pub axes: [V3x4; 3],
    pub target: V3x4,
    /// In the joint's frame, as the scalar job has them.
    pub forward: V3x4,
    pub up: V3x4,
    pub offset: V3x4,
    /// World direction the up axis leans toward.
    pub pole: V3x4,
    pub twist: Vec4,
    pub weight: Vec4,
}

impl AimJob4 {
    /// The four corrections (the joints' local rotations times these) and which lanes
    /// reached their targets at full weight.
    /// Inlined for the same reason as [`TwoBoneJob4::solve`].
    #[inline(always)]
    pub fn solve(&self) -> (Q4, BVec4A) {
        let t = to_frames_inv(&self.axes, self.target - self.position);
        let (f, _) = try_normalize4(self.forward);
        let of = self.offset.dot(f);
        let disc = of * of - self.offset.length_squared() + t.length_squared();
        let reached = disc.cmpge(Vec4::ZERO);
        let o = V3x4::select(reached, self.offset, V3x4::ZERO);
        let lambda = Vec4::select(reached, sqrt4(disc.max(Vec4::ZERO)) - of, sqrt4(t.length_squared()));
        let (from, from_ok) = try_normalize4(o + f.scale(lambda));
        let (a, t_ok) = try_normalize4(t);
        let r1 = Q4::select(from_ok & t_ok, arc4(from, a, V3x4::ZERO), Q4::IDENTITY);
        let pole = to_frames_inv(&self.axes, self.pole);
        // About the aim direction exactly, so the aim stays on the target.
        let lean = turn_about4(a, r1.rotate(self.up), pole, Vec4::splat(1e-6));
        let mut c = Q4::select(t_ok, lean.mul_quat(r1), r1);
        if self.twist.cmpne(Vec4::ZERO).any() {
            let sc: [(f32, f32); 4] = std::array::from_fn(|i| (0.5 * self.twist[i]).sin_cos());
            let tw = Q4::new(a.scale(Vec4::from_array(sc.map(|p| p.0))), Vec4::from_array(sc.map(|p| p.1)));
            c = Q4::select(t_ok, tw.mul_quat(c.normalize()), c);
        }
        let live = self.weight.cmpgt(Vec4::ZERO);
        let c = Q4::select(live, weighted4(c, self.weight), Q4::IDENTITY);
        (c, reached & self.weight.cmpge(Vec4::ONE))
    }
}
