//! Keyframe sampling exactly as glTF 2.0 Appendix C defines it.
//!
//! Two paths give the same poses:
//! - [`sample_clip`] reads a [`Clip`] as imported and writes node-indexed [`Transform`]s: the
//!   reference, used by the viewer and the tests.
//! - [`PackedClip::sample`] reads a clip repacked for one [`SkinPlan`] (key-major,
//!   four tracks per SIMD lane group, slerp angles precomputed) and writes a
//!   [`SoaTransform`] slot pose: the path for many instances per frame.
//!
//! Both keep one cursor per timeline in a caller-owned context, so forward playback finds
//! its keys in amortized O(1) and a seek falls back to binary search.

use glam::{BVec4A, Mat3, Quat, Vec3, Vec4};

use super::euler::{self, EulerOrder};
use super::pose::{SkinPlan, SoaTransform};
use super::{Clip, Interpolation, Keys, Property, Track};
use crate::scene::Transform;

/// How LINEAR rotation tracks blend between keys (a teaching switch; other interpolations and
/// properties ignore it). Every mode takes the shortest arc, so `q` and `-q` keys agree (matrix
/// and Euler lerp cannot tell them apart anyway).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub enum RotationBlend {
    /// Spherical linear interpolation: unit length, constant angular speed. What glTF asks.
    #[default]
    Slerp,
    /// Component lerp, then normalized: unit length, but the speed varies across the interval.
    Nlerp,
    /// Component lerp, not normalized: the quaternion shrinks between distant keys, which
    /// shows up as the mesh shrinking.
    Lerp,
    /// Shoemake's spherical spline (squad) through the keys: unit length and smooth across
    /// keys (no corner in angular velocity), but not the glTF curve. The packed crowd path
    /// samples it as slerp.
    Squad,
    /// The lecture's "flawed solution": the two keys' rotation matrices lerped entry by entry,
    /// `M = (1 − s)·R(a) + s·R(b)`, and *not* re-orthonormalized. With `R(a)ᵀR(b)` a turn by θ
    /// about u, `M = R(a)·((1 − s)I + s·R_u(θ))`: unchanged along u, shrunk by
    /// ρ = |(1 − s) + s·e^{iθ}| across it (det M = ρ², 0.5 halfway through 90°), so the mesh
    /// shrinks and, under a parent, shears. A quaternion cannot hold that, so
    /// [`sample_clip`] writes the matrix's rotation part (its polar factor, R(a)·R_u(φ) with
    /// φ = atan2(s sin θ, 1 − s + s cos θ)) into `rotation` and [`sample_clip_linear`] the
    /// matrix itself; the packed crowd path, whose slots hold quaternions, uses the rotation
    /// part.
    Matrix,
    /// Both keys decomposed into Euler angles in this order ([`crate::anim::euler`]: intrinsic,
    /// `XYZ` = Rx·Ry·Rz), each angle lerped the short way round, recomposed: a rotation, but
    /// neither the shortest path nor constant speed, and wild near gimbal lock.
    Euler(EulerOrder),
}

impl RotationBlend {
    /// Every blend, in the order the panel and `--rotation-blend` list them.
    pub const ALL: [RotationBlend; 11] = [
        RotationBlend::Slerp,
        RotationBlend::Nlerp,
        RotationBlend::Lerp,
        RotationBlend::Squad,
        RotationBlend::Matrix,
        RotationBlend::Euler(EulerOrder::Xyz),
        RotationBlend::Euler(EulerOrder::Xzy),
        RotationBlend::Euler(EulerOrder::Yxz),
        RotationBlend::Euler(EulerOrder::Yzx),
        RotationBlend::Euler(EulerOrder::Zxy),
        RotationBlend::Euler(EulerOrder::Zyx),
    ];

    /// The command line's name: slerp, nlerp, lerp, squad, matrix, euler-xyz, ...
    pub fn name(self) -> String {
        match self {
            RotationBlend::Slerp => "slerp".into(),
            RotationBlend::Nlerp => "nlerp".into(),
            RotationBlend::Lerp => "lerp".into(),
            RotationBlend::Squad => "squad".into(),
            RotationBlend::Matrix => "matrix".into(),
            RotationBlend::Euler(o) => format!("euler-{}", o.name()),
        }
    }

    /// Whether local matrices under this blend can be more than rotation and scale (only
    /// [`RotationBlend::Matrix`]; see [`sample_clip_linear`]).
    pub fn is_general_linear(self) -> bool {
        self == RotationBlend::Matrix
    }
}

impl std::str::FromStr for RotationBlend {
    type Err = String;

    /// Parses [`RotationBlend::name`] (any case).
    fn from_str(s: &str) -> Result<Self, String> {
        Self::ALL.into_iter().find(|b| b.name().eq_ignore_ascii_case(s.trim())).ok_or_else(|| {
            format!("unknown rotation blend {s:?}: expected one of {}", Self::ALL.map(|b| b.name()).join(", "))
        })
    }
}

/// Below this angle (radians, between the two quaternions on the 4-sphere) slerp uses the
/// normalized lerp: `sin ω → 0` there, and the two differ by ~ω³/20, far below f32 precision.
const SLERP_MIN_ANGLE: f32 = 1e-3;

/// Playback time → clip time. Looping wraps with `rem_euclid` so negative (reverse) times
/// wrap too; otherwise the time is clamped to `[0, duration]`. A clip of zero (or invalid)
/// duration, or a non-finite time, gives 0.
pub fn clip_time(t: f32, duration: f32, looping: bool) -> f32 {
    if duration.is_nan() || duration <= 0.0 || !t.is_finite() {
        return 0.0;
    }
    if looping {
        let r = t.rem_euclid(duration);
        // Rounding can give exactly `duration` for tiny negative `t`.
        if r < duration { r } else { 0.0 }
    } else {
        t.clamp(0.0, duration)
    }
}

/// Shortest-arc spherical interpolation from `a` (s = 0) to `b` (s = 1), both unit.
pub fn slerp(a: Quat, b: Quat, s: f32) -> Quat {
    let (a, b) = (Vec4::from(a), shortest(a, b));
    // 2·atan2(|a−b|, |a+b|) is the angle between a and b, accurate even where acos(a·b) is not.
    let omega = 2.0 * (a - b).length().atan2((a + b).length());
    if omega < SLERP_MIN_ANGLE {
        return Quat::from_vec4(lerp4(a, b, s).normalize());
    }
    let inv_sin = 1.0 / omega.sin();
    let w0 = ((1.0 - s) * omega).sin() * inv_sin;
    let w1 = (s * omega).sin() * inv_sin;
    Quat::from_vec4(a * w0 + b * w1)
}

/// Shortest-arc normalized lerp from `a` to `b`.
pub fn nlerp(a: Quat, b: Quat, s: f32) -> Quat {
    Quat::from_vec4(lerp4(a.into(), shortest(a, b), s).normalize())
}

/// Shortest-arc component lerp from `a` to `b`, *not* normalized (see [`RotationBlend::Lerp`]).
pub fn lerp_raw(a: Quat, b: Quat, s: f32) -> Quat {
    Quat::from_vec4(lerp4(a.into(), shortest(a, b), s))
}

/// Entry-by-entry lerp of the rotation matrices of `a` and `b`, not re-orthonormalized (see
/// [`RotationBlend::Matrix`]). Sign-blind: `R(q) = R(−q)`.
pub fn matrix_lerp(a: Quat, b: Quat, s: f32) -> Mat3 {
    Mat3::from_quat(a) * (1.0 - s) + Mat3::from_quat(b) * s
}

/// The rotation part (polar factor) of [`matrix_lerp`]: `R(a)·R_u(φ)` where `R(a)ᵀR(b)` turns
/// by θ about u and φ = atan2(s·sin θ, 1 − s + s·cos θ). Where the matrix is singular (θ = π
/// at s = ½) φ is 0: `a`.
pub fn matrix_lerp_rotation(a: Quat, b: Quat, s: f32) -> Quat {
    let d = a.conjugate() * b;
    let d = if d.w < 0.0 { -d } else { d };
    let v = Vec3::new(d.x, d.y, d.z);
    let len = v.length();
    if len < 1e-12 {
        return a;
    }
    let theta = 2.0 * len.atan2(d.w);
    let phi = (s * theta.sin()).atan2(1.0 - s + s * theta.cos());
    a * Quat::from_axis_angle(v / len, phi)
}

/// Euler-angle lerp ([`euler::lerp`], in f64) from `a` to `b`.
pub fn euler_lerp(order: EulerOrder, a: Quat, b: Quat, s: f32) -> Quat {
    euler::lerp(order, a.as_dquat(), b.as_dquat(), s as f64).as_quat()
}

/// `b` or `-b`, whichever is on `a`'s side of the 4-sphere.
fn shortest(a: Quat, b: Quat) -> Vec4 {
    let b = Vec4::from(b);
    if Vec4::from(a).dot(b) < 0.0 { -b } else { b }
}

fn lerp4(a: Vec4, b: Vec4, s: f32) -> Vec4 {
    a * (1.0 - s) + b * s
}

fn lerp3(a: Vec3, b: Vec3, s: f32) -> Vec3 {
    a * (1.0 - s) + b * s
}

/// Cubic Hermite basis for `s` in `[0, 1]`, tangent terms already scaled by the key interval
/// `td`: `p = h[0]·v_k + h[1]·b_k + h[2]·v_k+1 + h[3]·a_k+1`.
fn hermite(s: f32, td: f32) -> [f32; 4] {
    let (s2, s3) = (s * s, s * s * s);
    [2.0 * s3 - 3.0 * s2 + 1.0, (s3 - 2.0 * s2 + s) * td, -2.0 * s3 + 3.0 * s2, (s3 - s2) * td]
}

/// Where a time falls on a timeline.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Span {
    /// Key at or before the time.
    k0: usize,
    /// The next key, or `k0` when the value is held (before the first / after the last key).
    k1: usize,
    /// Position in `[k0, k1)`, 0..1.
    s: f32,
    /// `t[k1] - t[k0]`.
    td: f32,
}

impl Span {
    fn hold(k: usize) -> Self {
        Span { k0: k, k1: k, s: 0.0, td: 0.0 }
    }
}

/// How many intervals a cursor steps forward before giving up and bisecting.
const CURSOR_STEPS: usize = 4;

/// Finds the keys around `t`, starting from the interval in `cursor` and updating it.
/// The result depends only on `times` and `t`, never on the cursor.
#[inline]
fn locate(times: &[f32], t: f32, cursor: &mut u32) -> Span {
    let n = times.len();
    let (Some(&first), Some(&last)) = (times.first(), times.last()) else {
        return Span::hold(0);
    };
    if n < 2 || t.is_nan() || t <= first {
        *cursor = 0;
        return Span::hold(0);
    }
    if t >= last {
        *cursor = (n - 2) as u32;
        return Span::hold(n - 1);
    }
    // Now first < t < last: exactly one k in 0..n-1 has times[k] <= t < times[k + 1].
    let mut k = (*cursor as usize).min(n - 2);
    if times[k] <= t {
        let mut steps = 0;
        while t >= times[k + 1] {
            k += 1;
            steps += 1;
            if steps == CURSOR_STEPS {
                k = k + times[k..].partition_point(|&x| x <= t) - 1;
                break;
            }
        }
    } else {
        k = times.partition_point(|&x| x <= t) - 1;
    }
    *cursor = k as u32;
    let (t0, t1) = (times[k], times[k + 1]);
    let td = t1 - t0;
    Span { k0: k, k1: k + 1, s: ((t - t0) / td).clamp(0.0, 1.0), td }
}

/// Caller-owned playback state for [`sample_clip`]: one key cursor per track.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SampleContext {
    cursors: Vec<u32>,
}

impl SampleContext {
    /// A context for `clip`, positioned at its start.
    pub fn new(clip: &Clip) -> Self {
        Self { cursors: vec![0; clip.tracks.len()] }
    }

    /// Forgets the cursors (sampling stays correct either way; this only costs a search).
    pub fn reset(&mut self) {
        self.cursors.fill(0);
    }

    fn fit(&mut self, tracks: usize) {
        if self.cursors.len() != tracks {
            self.cursors.resize(tracks, 0);
        }
    }
}

fn sample_vec3(keys: &[Vec3], interp: Interpolation, sp: Span) -> Vec3 {
    match interp {
        Interpolation::CubicSpline if sp.k0 == sp.k1 => keys[3 * sp.k0 + 1],
        Interpolation::CubicSpline => {
            let h = hermite(sp.s, sp.td);
            keys[3 * sp.k0 + 1] * h[0]
                + keys[3 * sp.k0 + 2] * h[1]
                + keys[3 * sp.k1 + 1] * h[2]
                + keys[3 * sp.k1] * h[3]
        }
        _ if sp.k0 == sp.k1 => keys[sp.k0],
        Interpolation::Step => keys[sp.k0],
        Interpolation::Linear => lerp3(keys[sp.k0], keys[sp.k1], sp.s),
    }
}

fn sample_quat(keys: &[Quat], interp: Interpolation, sp: Span, blend: RotationBlend) -> Quat {
    match interp {
        Interpolation::CubicSpline if sp.k0 == sp.k1 => keys[3 * sp.k0 + 1],
        Interpolation::CubicSpline => {
            let h = hermite(sp.s, sp.td);
            let k = |i: usize| Vec4::from(keys[i]);
            let p = k(3 * sp.k0 + 1) * h[0] + k(3 * sp.k0 + 2) * h[1] + k(3 * sp.k1 + 1) * h[2] + k(3 * sp.k1) * h[3];
            // Tangents can cancel the values out; then the key value is the best guess.
            Quat::from_vec4(p.try_normalize().unwrap_or(k(3 * sp.k0 + 1)))
        }
        _ if sp.k0 == sp.k1 => keys[sp.k0],
        Interpolation::Step => keys[sp.k0],
        Interpolation::Linear => {
            let (a, b) = (keys[sp.k0], keys[sp.k1]);
            match blend {
                RotationBlend::Slerp => slerp(a, b, sp.s),
                RotationBlend::Nlerp => nlerp(a, b, sp.s),
                RotationBlend::Lerp => lerp_raw(a, b, sp.s),
                RotationBlend::Squad => squad(keys, sp.k0, sp.k1, sp.s),
                RotationBlend::Matrix => matrix_lerp_rotation(a, b, sp.s),
                RotationBlend::Euler(order) => euler_lerp(order, a, b, sp.s),
            }
        }
    }
}

/// log of a unit quaternion: the rotation vector's half, (θ/2)·axis.
fn quat_log(q: Quat) -> Vec3 {
    let v = Vec3::new(q.x, q.y, q.z);
    let len = v.length();
    if len < 1e-9 { Vec3::ZERO } else { v * (len.atan2(q.w) / len) }
}

/// exp of a pure quaternion (0, v): (cos |v|, sin |v| · v/|v|).
fn quat_exp(v: Vec3) -> Quat {
    let a = v.length();
    if a < 1e-9 {
        return Quat::IDENTITY;
    }
    let (s, c) = a.sin_cos();
    let u = v * (s / a);
    Quat::from_xyzw(u.x, u.y, u.z, c)
}

/// Shoemake's squad between keys `k0` and `k1 = k0 + 1` at `s`:
/// slerp(slerp(qᵢ, qᵢ₊₁, s), slerp(aᵢ, aᵢ₊₁, s), 2s(1 − s)) with the inner control points
/// aᵢ = qᵢ·exp(−(log(qᵢ⁻¹qᵢ₊₁) + log(qᵢ⁻¹qᵢ₋₁))/4); the ends repeat their key. Neighbours are
/// first put in the same hemisphere as the key before them.
pub(crate) fn squad(keys: &[Quat], k0: usize, k1: usize, s: f32) -> Quat {
    let last = keys.len() - 1;
    let align = |q: Quat, to: Quat| if q.dot(to) < 0.0 { -q } else { q };
    let q1 = keys[k0];
    let q0 = align(keys[k0.saturating_sub(1)], q1);
    let q2 = align(keys[k1], q1);
    let q3 = align(keys[(k1 + 1).min(last)], q2);
    let control = |prev: Quat, q: Quat, next: Quat| {
        let inv = q.conjugate();
        (q * quat_exp(-(quat_log(inv * next) + quat_log(inv * prev)) * 0.25)).normalize()
    };
    let (a1, a2) = (control(q0, q1, q2), control(q1, q2, q3));
    let outer = slerp(q1, q2, s);
    let inner = slerp(a1, align(a2, a1), s);
    slerp(outer, align(inner, outer), 2.0 * s * (1.0 - s))
}

/// Samples every translation, rotation and scale track of `clip` at `time` (seconds, clip
/// time: see [`clip_time`]) into `local`, indexed by node. Only animated properties of
/// tracked nodes are written, so start `local` from the rest pose. Morph weight tracks are
/// skipped here; see [`sample_weights`]. Does not allocate (after the first call with a
/// context made for another clip). With [`RotationBlend::Matrix`] the rotations are the
/// matrices' rotation parts; [`sample_clip_linear`] also gives the matrices.
pub fn sample_clip(clip: &Clip, time: f32, ctx: &mut SampleContext, blend: RotationBlend, local: &mut [Transform]) {
    sample_tracks(clip, time, ctx, blend, local, None);
}

/// [`sample_clip`], and for [`RotationBlend::Matrix`] the general 3×3 linear parts: for every
/// rotation track, `linear[node]` (indexed by node, like `local`) becomes `Some(M)`, the
/// [`matrix_lerp`] of its two keys, where the track is LINEAR and `time` falls between two of
/// its keys, and `None` otherwise (held, stepped, cubic, or another blend), so
/// `T · M · S` replaces `T · R · S` for that node (see
/// [`crate::anim::pose::global_matrices_linear`]). Nodes without a rotation track are left
/// alone: start `linear` as all `None`.
pub fn sample_clip_linear(
    clip: &Clip,
    time: f32,
    ctx: &mut SampleContext,
    blend: RotationBlend,
    local: &mut [Transform],
    linear: &mut [Option<Mat3>],
) {
    sample_tracks(clip, time, ctx, blend, local, Some(linear));
}

fn sample_tracks(
    clip: &Clip,
    time: f32,
    ctx: &mut SampleContext,
    blend: RotationBlend,
    local: &mut [Transform],
    mut linear: Option<&mut [Option<Mat3>]>,
) {
    ctx.fit(clip.tracks.len());
    for (track, cursor) in clip.tracks.iter().zip(ctx.cursors.iter_mut()) {
        let Some(out) = local.get_mut(track.node) else { continue };
        match (&track.keys, track.property) {
            (Keys::Vec3(keys), Property::Translation) => {
                out.translation = sample_vec3(keys, track.interpolation, locate(&track.times, time, cursor));
            }
            (Keys::Vec3(keys), Property::Scale) => {
                out.scale = sample_vec3(keys, track.interpolation, locate(&track.times, time, cursor));
            }
            (Keys::Quat(keys), Property::Rotation) => {
                let sp = locate(&track.times, time, cursor);
                out.rotation = sample_quat(keys, track.interpolation, sp, blend);
                if let Some(slot) = linear.as_deref_mut().and_then(|l| l.get_mut(track.node)) {
                    let between = track.interpolation == Interpolation::Linear && sp.k0 != sp.k1;
                    *slot = (between && blend == RotationBlend::Matrix)
                        .then(|| matrix_lerp(keys[sp.k0], keys[sp.k1], sp.s));
                }
            }
            _ => {}
        }
    }
}

/// Samples the morph weight track of `node` at `time` into `out` (as many weights as both
/// have). Returns false, leaving `out` alone, when `clip` has no weight track for `node`.
pub fn sample_weights(clip: &Clip, time: f32, ctx: &mut SampleContext, node: usize, out: &mut [f32]) -> bool {
    ctx.fit(clip.tracks.len());
    let found = clip
        .tracks
        .iter()
        .zip(ctx.cursors.iter_mut())
        .rev()
        .find(|(t, _)| t.node == node && t.property == Property::Weights && matches!(t.keys, Keys::Scalars { .. }));
    let Some((track, cursor)) = found else { return false };
    let Keys::Scalars { width, values } = &track.keys else { return false };
    let w = *width;
    let sp = locate(&track.times, time, cursor);
    let entry = |i: usize| &values[i * w..(i + 1) * w];
    let cubic = track.interpolation == Interpolation::CubicSpline;
    for (c, o) in out.iter_mut().take(w).enumerate() {
        *o = match track.interpolation {
            _ if sp.k0 == sp.k1 => entry(if cubic { 3 * sp.k0 + 1 } else { sp.k0 })[c],
            Interpolation::Step => entry(sp.k0)[c],
            Interpolation::Linear => entry(sp.k0)[c] * (1.0 - sp.s) + entry(sp.k1)[c] * sp.s,
            Interpolation::CubicSpline => {
                let h = hermite(sp.s, sp.td);
                entry(3 * sp.k0 + 1)[c] * h[0]
                    + entry(3 * sp.k0 + 2)[c] * h[1]
                    + entry(3 * sp.k1 + 1)[c] * h[2]
                    + entry(3 * sp.k1)[c] * h[3]
            }
        };
    }
    true
}

// ---- packed clips: the fast path -------------------------------------------------------

/// Four rotation keys (one per lane) plus, for LINEAR, the slerp data of the interval that
/// starts at this key: `omega` (angle on the 4-sphere) and `ratio` = ω / sin ω.
#[derive(Clone, Copy, Debug)]
struct RotKey {
    q: [Vec4; 4],
    omega: Vec4,
    ratio: Vec4,
}

/// Four translation or scale keys, one per lane.
type Vec3Key = [Vec4; 3];

/// Which SoA block of the pose a packed block writes, and which of its lanes.
#[derive(Clone, Copy, Debug)]
struct Target {
    block: u32,
    /// Lanes to write (the others belong to another timeline); `None` writes all four.
    mask: Option<BVec4A>,
}

/// Tracks that share one key time array and interpolation.
#[derive(Clone, Debug)]
struct Timeline {
    times: Vec<f32>,
    interpolation: Interpolation,
    /// Rotation blocks, key-major: entry `e` of block `b` is at `e * rot_targets.len() + b`
    /// (entries are keys, or in/value/out triplets for cubic splines).
    rot: Vec<RotKey>,
    rot_targets: Vec<Target>,
    /// Translation and scale blocks, laid out like `rot`.
    vec: Vec<Vec3Key>,
    vec_targets: Vec<(Target, Property)>,
}

/// A clip repacked for fast sampling of one [`SkinPlan`]'s slots.
///
/// Tracks with the same key times share a timeline (one key search per instance); their keys
/// are stored key-major in blocks of four slots, so an interval's data is contiguous and
/// lands in SoA lanes without shuffles. LINEAR rotation keys are sign-aligned to their
/// predecessor and carry their interval's slerp angle, so slerp needs neither a dot product
/// nor acos/sin at run time. Morph weights and tracks of nodes the plan does not need are
/// dropped. Results equal [`sample_clip`] (rotations up to sign, i.e. the same rotation).
#[derive(Clone, Debug)]
pub struct PackedClip {
    /// The clip's name.
    pub name: String,
    /// The clip's duration in seconds.
    pub duration: f32,
    blocks: usize,
    timelines: Vec<Timeline>,
}

/// Caller-owned playback state for [`PackedClip::sample`]: one key cursor per timeline
/// (which stands for all the tracks sharing those key times).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PackedContext {
    cursors: Vec<u32>,
}

impl PackedContext {
    /// Forgets the cursors.
    pub fn reset(&mut self) {
        self.cursors.fill(0);
    }
}

/// Angle between unit quaternions `a` and `b` on the 4-sphere and ω / sin ω, in f64.
fn slerp_angle(a: Quat, b: Quat) -> (f32, f32) {
    let (a, b) = (a.as_dquat(), b.as_dquat());
    let (a, b) = (glam::DVec4::from(a), glam::DVec4::from(b));
    let omega = 2.0 * (a - b).length().atan2((a + b).length());
    let ratio = if omega < 1e-6 { 1.0 } else { omega / omega.sin() };
    (omega as f32, ratio as f32)
}

impl PackedClip {
    /// Repacks `clip` for `plan`.
    pub fn new(clip: &Clip, plan: &SkinPlan) -> Self {
        const PROPS: [Property; 3] = [Property::Translation, Property::Rotation, Property::Scale];
        let rest = plan.rest_pose();
        let blocks = rest.len();
        // Group tracks by (times, interpolation) into timelines, and remember which track
        // drives each (slot, property): the last one, as in `sample_clip`.
        let mut groups: Vec<(&[f32], Interpolation)> = Vec::new();
        let mut owner: Vec<[Option<(usize, &Track)>; 3]> = vec![[None; 3]; blocks * 4];
        for track in &clip.tracks {
            let prop = match (track.property, &track.keys) {
                (Property::Translation, Keys::Vec3(_)) => 0,
                (Property::Rotation, Keys::Quat(_)) => 1,
                (Property::Scale, Keys::Vec3(_)) => 2,
                _ => continue,
            };
            let Some(slot) = plan.slot_of_node(track.node) else { continue };
            let key = (&track.times[..], track.interpolation);
            let g = groups.iter().position(|g| *g == key).unwrap_or_else(|| {
                groups.push(key);
                groups.len() - 1
            });
            owner[slot][prop] = Some((g, track));
        }
        let timelines = groups
            .iter()
            .enumerate()
            .map(|(g, &(times, interpolation))| {
                let mut tl = Timeline {
                    times: times.to_vec(),
                    interpolation,
                    rot: Vec::new(),
                    rot_targets: Vec::new(),
                    vec: Vec::new(),
                    vec_targets: Vec::new(),
                };
                let entries = times.len() * if interpolation == Interpolation::CubicSpline { 3 } else { 1 };
                for (pi, &prop) in PROPS.iter().enumerate() {
                    for (b, lanes) in owner.chunks_exact(4).enumerate() {
                        let mine: [Option<&Track>; 4] =
                            std::array::from_fn(|l| lanes[l][pi].filter(|(og, _)| *og == g).map(|(_, t)| t));
                        if mine.iter().all(Option::is_none) {
                            continue;
                        }
                        // Lanes that another timeline drives must be left alone.
                        let keep: [bool; 4] = std::array::from_fn(|l| lanes[l][pi].is_none_or(|(og, _)| og == g));
                        let mask = keep.contains(&false).then(|| BVec4A::from_array(keep));
                        let target = Target { block: b as u32, mask };
                        if prop == Property::Rotation {
                            tl.rot_targets.push(target);
                            tl.rot.extend(pack_rotations(&mine, &rest[b], interpolation, entries));
                        } else {
                            tl.vec_targets.push((target, prop));
                            tl.vec.extend(pack_vec3(&mine, &rest[b], prop, interpolation, entries));
                        }
                    }
                }
                // Key-major: entry e of every block side by side.
                tl.rot = transpose_blocks(&tl.rot, tl.rot_targets.len(), entries);
                tl.vec = transpose_blocks(&tl.vec, tl.vec_targets.len(), entries);
                tl
            })
            .collect();
        Self { name: clip.name.clone(), duration: clip.duration, blocks, timelines }
    }

    /// A context positioned at the clip start.
    pub fn context(&self) -> PackedContext {
        PackedContext { cursors: vec![0; self.timelines.len()] }
    }

    /// Number of SoA blocks of the pose this clip writes.
    pub fn block_count(&self) -> usize {
        self.blocks
    }

    /// Samples at `time` (clip time, see [`clip_time`]) into `pose`, which must start as (a
    /// copy of) [`SkinPlan::rest_pose`]; properties the clip does not animate are left alone,
    /// so the same buffer can be reused across instances and frames of this clip.
    pub fn sample(&self, time: f32, ctx: &mut PackedContext, blend: RotationBlend, pose: &mut [SoaTransform]) {
        assert!(pose.len() >= self.blocks);
        if ctx.cursors.len() != self.timelines.len() {
            ctx.cursors.resize(self.timelines.len(), 0);
        }
        for (tl, cursor) in self.timelines.iter().zip(ctx.cursors.iter_mut()) {
            let sp = locate(&tl.times, time, cursor);
            tl.sample(sp, blend, pose);
        }
    }
}

/// Per-lane keys of one rotation block (`entries` entries each); lanes without a track
/// repeat the rest value so the block can write all of them.
fn pack_rotations(
    mine: &[Option<&Track>; 4],
    rest: &SoaTransform,
    interp: Interpolation,
    entries: usize,
) -> Vec<RotKey> {
    let mut out = vec![RotKey { q: [Vec4::ZERO; 4], omega: Vec4::ZERO, ratio: Vec4::ONE }; entries];
    for (lane, track) in mine.iter().enumerate() {
        let keys: Vec<Quat> = match track {
            Some(Track { keys: Keys::Quat(k), .. }) => k.clone(),
            _ => {
                let r = rest.lane(lane).rotation;
                // Constant keys; cubic tangents are zero.
                (0..entries)
                    .map(|e| {
                        if interp == Interpolation::CubicSpline && e % 3 != 1 {
                            Quat::from_xyzw(0.0, 0.0, 0.0, 0.0)
                        } else {
                            r
                        }
                    })
                    .collect()
            }
        };
        let mut prev: Option<Quat> = None;
        for (e, mut q) in keys.into_iter().enumerate() {
            if interp == Interpolation::Linear {
                // Align each key with the previous one so every interval is the shortest arc
                // with a non-negative dot product (the same rotation as the file's key).
                if let Some(p) = prev {
                    if p.dot(q) < 0.0 {
                        q = -q;
                    }
                    let (omega, ratio) = slerp_angle(p, q);
                    out[e - 1].omega[lane] = omega;
                    out[e - 1].ratio[lane] = ratio;
                }
                prev = Some(q);
            }
            let v = Vec4::from(q);
            for c in 0..4 {
                out[e].q[c][lane] = v[c];
            }
        }
    }
    out
}

/// Per-lane keys of one translation or scale block, like [`pack_rotations`].
fn pack_vec3(
    mine: &[Option<&Track>; 4],
    rest: &SoaTransform,
    prop: Property,
    interp: Interpolation,
    entries: usize,
) -> Vec<Vec3Key> {
    let mut out = vec![[Vec4::ZERO; 3]; entries];
    for (lane, track) in mine.iter().enumerate() {
        let r = rest.lane(lane);
        let constant = if prop == Property::Translation { r.translation } else { r.scale };
        for (e, key) in out.iter_mut().enumerate() {
            let v = match track {
                Some(Track { keys: Keys::Vec3(k), .. }) => k[e],
                _ if interp == Interpolation::CubicSpline && e % 3 != 1 => Vec3::ZERO,
                _ => constant,
            };
            for c in 0..3 {
                key[c][lane] = v[c];
            }
        }
    }
    out
}

/// Block-major (all entries of block 0, then block 1, ...) → entry-major.
fn transpose_blocks<T: Copy>(v: &[T], blocks: usize, entries: usize) -> Vec<T> {
    let mut out = Vec::with_capacity(v.len());
    for e in 0..entries {
        for b in 0..blocks {
            out.push(v[b * entries + e]);
        }
    }
    out
}

/// Lanes of `x`, `y`, `z`, `w` normalized as quaternions. A lane of zero (or non-finite)
/// length, e.g. cubic tangents that cancel the values, takes `fallback`'s lane instead, as
/// the reference path's `try_normalize` falls back to the key value.
#[inline(always)]
fn normalize4(q: [Vec4; 4], fallback: [Vec4; 4]) -> [Vec4; 4] {
    let [x, y, z, w] = q;
    let inv = sqrt4(x * x + y * y + z * z + w * w).recip();
    // glam's try_normalize test: 1/len finite and positive (false for NaN too).
    let ok = inv.cmpgt(Vec4::ZERO) & inv.cmplt(Vec4::INFINITY);
    std::array::from_fn(|c| Vec4::select(ok, q[c] * inv, fallback[c]))
}

#[inline(always)]
fn sqrt4(v: Vec4) -> Vec4 {
    #[cfg(target_arch = "x86_64")]
    {
        // SAFETY: SSE is part of the x86_64 baseline, so the instruction always exists.
        Vec4::from(unsafe { std::arch::x86_64::_mm_sqrt_ps(v.into()) })
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        v.sqrt()
    }
}

/// `sin(u) / u` for `u` in `[0, π/2]` (Taylor to u¹⁰, error below 4e-8).
#[inline(always)]
fn sinc4(u: Vec4) -> Vec4 {
    let v = u * u;
    let p = Vec4::splat(-1.0 / 39_916_800.0);
    let p = p * v + Vec4::splat(1.0 / 362_880.0);
    let p = p * v + Vec4::splat(-1.0 / 5_040.0);
    let p = p * v + Vec4::splat(1.0 / 120.0);
    let p = p * v + Vec4::splat(-1.0 / 6.0);
    p * v + Vec4::ONE
}

#[inline(always)]
fn write_rot(out: &mut SoaTransform, target: &Target, q: [Vec4; 4]) {
    match target.mask {
        None => out.rotation = q,
        Some(m) => {
            for (o, q) in out.rotation.iter_mut().zip(q) {
                *o = Vec4::select(m, q, *o);
            }
        }
    }
}

#[inline(always)]
fn write_vec(out: &mut SoaTransform, target: &Target, prop: Property, v: [Vec4; 3]) {
    let dst = if prop == Property::Translation { &mut out.translation } else { &mut out.scale };
    match target.mask {
        None => *dst = v,
        Some(m) => {
            for (o, v) in dst.iter_mut().zip(v) {
                *o = Vec4::select(m, v, *o);
            }
        }
    }
}

/// Matrix or Euler lerp of the four lanes of `a` and `b`, one lane at a time: for matrix lerp
/// the rotation part ([`matrix_lerp_rotation`]), since a slot holds a quaternion, not a 3×3.
fn rotations_lane_by_lane(a: &RotKey, b: &RotKey, s: f32, blend: RotationBlend) -> [Vec4; 4] {
    let mut out = [Vec4::ZERO; 4];
    for lane in 0..4 {
        let qa = Quat::from_xyzw(a.q[0][lane], a.q[1][lane], a.q[2][lane], a.q[3][lane]);
        let qb = Quat::from_xyzw(b.q[0][lane], b.q[1][lane], b.q[2][lane], b.q[3][lane]);
        let q = match blend {
            RotationBlend::Euler(order) => euler_lerp(order, qa, qb, s),
            _ => matrix_lerp_rotation(qa, qb, s),
        };
        for (c, v) in out.iter_mut().zip(q.to_array()) {
            c[lane] = v;
        }
    }
    out
}

impl Timeline {
    /// Entry rows `e` of the rotation and translation/scale blocks.
    #[inline(always)]
    fn rows(&self, e: usize) -> (&[RotKey], &[Vec3Key]) {
        let (nr, nv) = (self.rot_targets.len(), self.vec_targets.len());
        (&self.rot[e * nr..(e + 1) * nr], &self.vec[e * nv..(e + 1) * nv])
    }

    #[inline]
    fn sample(&self, sp: Span, blend: RotationBlend, pose: &mut [SoaTransform]) {
        let cubic = self.interpolation == Interpolation::CubicSpline;
        if sp.k0 == sp.k1 || self.interpolation == Interpolation::Step {
            // Held or stepped: the key value as is.
            let (rot, vec) = self.rows(if cubic { 3 * sp.k0 + 1 } else { sp.k0 });
            for (k, t) in rot.iter().zip(&self.rot_targets) {
                write_rot(&mut pose[t.block as usize], t, k.q);
            }
            for (k, (t, p)) in vec.iter().zip(&self.vec_targets) {
                write_vec(&mut pose[t.block as usize], t, *p, *k);
            }
            return;
        }
        if cubic {
            let h = hermite(sp.s, sp.td).map(Vec4::splat);
            let (r0, v0) = self.rows(3 * sp.k0 + 1);
            let (rb, vb) = self.rows(3 * sp.k0 + 2);
            let (r1, v1) = self.rows(3 * sp.k1 + 1);
            let (ra, va) = self.rows(3 * sp.k1);
            for (i, t) in self.rot_targets.iter().enumerate() {
                let q = std::array::from_fn(|c| {
                    r0[i].q[c] * h[0] + rb[i].q[c] * h[1] + r1[i].q[c] * h[2] + ra[i].q[c] * h[3]
                });
                write_rot(&mut pose[t.block as usize], t, normalize4(q, r0[i].q));
            }
            for (i, (t, p)) in self.vec_targets.iter().enumerate() {
                let v = std::array::from_fn(|c| v0[i][c] * h[0] + vb[i][c] * h[1] + v1[i][c] * h[2] + va[i][c] * h[3]);
                write_vec(&mut pose[t.block as usize], t, *p, v);
            }
            return;
        }
        // LINEAR.
        let (r0, v0) = self.rows(sp.k0);
        let (r1, v1) = self.rows(sp.k1);
        let s = Vec4::splat(sp.s);
        let one_s = Vec4::splat(1.0 - sp.s);
        if matches!(blend, RotationBlend::Matrix | RotationBlend::Euler(_)) {
            // Teaching modes, lane by lane with the reference's scalar code.
            for ((a, b), t) in r0.iter().zip(r1).zip(&self.rot_targets) {
                write_rot(&mut pose[t.block as usize], t, rotations_lane_by_lane(a, b, sp.s, blend));
            }
        } else {
            for ((a, b), t) in r0.iter().zip(r1).zip(&self.rot_targets) {
                let (w0, w1) = match blend {
                    RotationBlend::Nlerp | RotationBlend::Lerp => (one_s, s),
                    // sin(sω)/sin ω = s · sinc(sω) · ω/sin ω, which tends to s as ω → 0. The
                    // crowd path has no neighbour keys at hand, so squad (a teaching mode) is
                    // slerp here. (Matrix and Euler took the branch above.)
                    _ => (one_s * a.ratio * sinc4(one_s * a.omega), s * a.ratio * sinc4(s * a.omega)),
                };
                let q = std::array::from_fn(|c| a.q[c] * w0 + b.q[c] * w1);
                let q = if blend == RotationBlend::Nlerp { normalize4(q, a.q) } else { q };
                write_rot(&mut pose[t.block as usize], t, q);
            }
        }
        for ((a, b), (t, p)) in v0.iter().zip(v1).zip(&self.vec_targets) {
            let v = std::array::from_fn(|c| a[c] * one_s + b[c] * s);
            write_vec(&mut pose[t.block as usize], t, *p, v);
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn squad_passes_through_the_keys_smoothly_and_is_slerp_for_steady_turns() {
        let keys: Vec<Quat> = [0.0f32, 0.7, 1.0, 2.2, 2.5]
            .iter()
            .zip([Vec3::Y, Vec3::X, Vec3::Z, Vec3::Y, Vec3::X])
            .map(|(&a, axis)| Quat::from_axis_angle((axis + Vec3::splat(0.3)).normalize(), a))
            .collect();
        for k in 0..keys.len() - 1 {
            assert!(squad(&keys, k, k + 1, 0.0).dot(keys[k]).abs() > 1.0 - 1e-6, "starts at key {k}");
            assert!(squad(&keys, k, k + 1, 1.0).dot(keys[k + 1]).abs() > 1.0 - 1e-6, "ends at key {}", k + 1);
            for s in [0.25f32, 0.5, 0.75] {
                assert!((squad(&keys, k, k + 1, s).length() - 1.0).abs() < 1e-5);
            }
        }
        // Angular velocity just before and after an inner key: squad's nearly agree (C¹), slerp's
        // jump (a corner), for keys that change axis.
        let rate = |f: &dyn Fn(usize, f32) -> Quat, k: usize| {
            let h = 1e-3;
            let before = (f(k - 1, 1.0 - h).conjugate() * f(k - 1, 1.0)).to_scaled_axis() / h;
            let after = (f(k, 0.0).conjugate() * f(k, h)).to_scaled_axis() / h;
            (before - after).length() / before.length().max(after.length())
        };
        let sq = |k: usize, s: f32| squad(&keys, k, k + 1, s);
        let sl = |k: usize, s: f32| slerp(keys[k], keys[k + 1], s);
        for k in 1..keys.len() - 1 {
            let (a, b) = (rate(&sq, k), rate(&sl, k));
            assert!(a < 0.3 * b, "key {k}: squad's velocity jumps by {a:.3}, slerp's by {b:.3}");
        }
        // Equal turns about one axis: squad is slerp.
        let steady: Vec<Quat> = (0..5).map(|k| Quat::from_rotation_y(0.4 * k as f32)).collect();
        for s in [0.2f32, 0.5, 0.9] {
            assert!(squad(&steady, 1, 2, s).dot(slerp(steady[1], steady[2], s)).abs() > 1.0 - 1e-6);
        }
    }

    use std::f32::consts::PI;

    use glam::{DQuat, DVec4, Mat4, Vec3};

    use super::*;
    use crate::anim::pose;
    use crate::scene::{Node, Scene, Skin};

    /// Small deterministic generator (xorshift64*), so failures reproduce.
    struct Rng(u64);

    impl Rng {
        fn next(&mut self) -> f32 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 40) as f32 / (1u64 << 24) as f32
        }
        fn range(&mut self, a: f32, b: f32) -> f32 {
            a + (b - a) * self.next()
        }
        fn vec3(&mut self) -> Vec3 {
            Vec3::new(self.range(-2.0, 2.0), self.range(-2.0, 2.0), self.range(-2.0, 2.0))
        }
        fn quat(&mut self) -> Quat {
            loop {
                let v = Vec4::new(
                    self.range(-1.0, 1.0),
                    self.range(-1.0, 1.0),
                    self.range(-1.0, 1.0),
                    self.range(-1.0, 1.0),
                );
                if v.length() > 0.2 && v.length() < 1.0 {
                    return Quat::from_vec4(v.normalize());
                }
            }
        }
    }

    /// Rotation angle between two rotations, in f64 (sign-independent).
    fn angle_between(a: Quat, b: Quat) -> f64 {
        let (a, b) = (DVec4::from(a.as_dquat()), DVec4::from(b.as_dquat()));
        let b = if a.dot(b) < 0.0 { -b } else { b };
        4.0 * (a - b).length().atan2((a + b).length())
    }

    /// The same rotation (q or -q) within `eps` per component.
    fn same_rotation(a: Quat, b: Quat, eps: f32) -> bool {
        let (a, b) = (Vec4::from(a), Vec4::from(b));
        (a - b).abs().max_element() <= eps || (a + b).abs().max_element() <= eps
    }

    fn track(node: usize, property: Property, interpolation: Interpolation, times: &[f32], keys: Keys) -> Track {
        Track { node, property, interpolation, times: times.to_vec(), keys }
    }

    fn clip_of(tracks: Vec<Track>) -> Clip {
        let duration = tracks.iter().filter_map(|t| t.times.last().copied()).fold(0.0, f32::max);
        Clip { name: "test".into(), duration, tracks }
    }

    fn sample_one(clip: &Clip, t: f32, blend: RotationBlend, nodes: usize) -> Vec<Transform> {
        let mut local = vec![Transform::IDENTITY; nodes];
        sample_clip(clip, t, &mut SampleContext::new(clip), blend, &mut local);
        local
    }

    /// A sample model; on CI a missing one fails the test (see [`crate::anim::shared_sample`]).
    fn model(name: &str, skipped: &str) -> Option<Scene> {
        let path = crate::anim::shared_sample(name, skipped)?;
        Some(crate::scene::import_file(&path).unwrap())
    }

    #[test]
    fn slerp_has_unit_length_everywhere() {
        let mut rng = Rng(1);
        for _ in 0..500 {
            let (a, b) = (rng.quat(), rng.quat());
            for i in 0..=100 {
                let q = slerp(a, b, i as f32 / 100.0);
                assert!((q.length() - 1.0).abs() < 1e-6, "|slerp({a}, {b}, {i}%)| = {}", q.length());
            }
        }
    }

    #[test]
    fn slerp_has_constant_angular_speed() {
        let a = Quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0).normalize(), 0.3);
        let b = Quat::from_axis_angle(Vec3::new(-2.0, 0.5, 1.0).normalize(), 2.5);
        let total = angle_between(a, b);
        let max_dev = |f: fn(Quat, Quat, f32) -> Quat| {
            (0..=1000)
                .map(|i| {
                    let s = i as f32 / 1000.0;
                    (angle_between(a, f(a, b, s)) - s as f64 * total).abs()
                })
                .fold(0.0, f64::max)
        };
        assert!(max_dev(slerp) < 1e-5, "slerp deviates {} rad", max_dev(slerp));
        // The check has teeth: nlerp speeds up in the middle.
        assert!(max_dev(nlerp) > 1e-2, "nlerp deviates only {} rad", max_dev(nlerp));
    }

    #[test]
    fn q_and_minus_q_keys_give_the_same_motion() {
        let mut rng = Rng(2);
        let keys: Vec<Quat> = (0..5).map(|_| rng.quat()).collect();
        let flipped: Vec<Quat> = keys.iter().enumerate().map(|(i, &q)| if i % 2 == 1 { -q } else { q }).collect();
        let times = [0.0, 0.4, 1.0, 1.5, 2.2];
        for interp in [Interpolation::Linear, Interpolation::Step] {
            let a = clip_of(vec![track(0, Property::Rotation, interp, &times, Keys::Quat(keys.clone()))]);
            let b = clip_of(vec![track(0, Property::Rotation, interp, &times, Keys::Quat(flipped.clone()))]);
            for blend in RotationBlend::ALL {
                for i in 0..=230 {
                    let t = i as f32 / 100.0;
                    let (qa, qb) = (sample_one(&a, t, blend, 1)[0].rotation, sample_one(&b, t, blend, 1)[0].rotation);
                    assert!(same_rotation(qa, qb, 1e-6), "{interp:?} {blend:?} t={t}: {qa} vs {qb}");
                }
            }
        }
    }

    /// Slerp in f64, the textbook formula.
    fn slerp_f64(a: Quat, b: Quat, s: f64) -> DQuat {
        let (a, b) = (DVec4::from(a.as_dquat()), DVec4::from(b.as_dquat()));
        let b = if a.dot(b) < 0.0 { -b } else { b };
        let w = 2.0 * (a - b).length().atan2((a + b).length());
        if w == 0.0 {
            return DQuat::from_vec4(a);
        }
        DQuat::from_vec4((a * ((1.0 - s) * w).sin() + b * (s * w).sin()) / w.sin())
    }

    #[test]
    fn slerp_small_angles_are_continuous() {
        let a = Quat::from_axis_angle(Vec3::new(0.3, -1.0, 0.2).normalize(), 1.1);
        let axis = Vec3::new(1.0, 0.4, -0.7).normalize();
        // Sweep the angle on the 4-sphere through the fallback threshold (ω = rotation / 2).
        for i in 0..=400 {
            let omega = SLERP_MIN_ANGLE * (0.5 + i as f32 / 200.0);
            let b = (a * Quat::from_axis_angle(axis, 2.0 * omega)).normalize();
            for s in [0.0, 0.1, 0.37, 0.5, 0.83, 1.0] {
                let q = slerp(a, b, s).as_dquat();
                let exact = slerp_f64(a, b, s as f64);
                let err = (DVec4::from(q) - DVec4::from(exact)).abs().max_element();
                assert!(err < 3e-7, "ω={omega} s={s}: error {err}");
            }
        }
        // Identical keys.
        assert!(same_rotation(slerp(a, a, 0.4), a, 1e-7));
    }

    #[test]
    fn cubic_spline_matches_hermite_by_hand() {
        // Two keys at t = 1 and t = 3 (td = 2); entries are (in-tangent, value, out-tangent).
        let (a0, v0, b0) = (Vec3::new(9.0, 9.0, 9.0), Vec3::new(0.0, 1.0, 2.0), Vec3::new(1.0, -1.0, 0.5));
        let (a1, v1, b1) = (Vec3::new(-2.0, 0.0, 3.0), Vec3::new(4.0, -1.0, 0.0), Vec3::new(7.0, 7.0, 7.0));
        let keys = Keys::Vec3(vec![a0, v0, b0, a1, v1, b1]);
        let clip = clip_of(vec![track(0, Property::Translation, Interpolation::CubicSpline, &[1.0, 3.0], keys)]);
        for t in [1.0f32, 1.25, 1.5, 2.0, 2.6, 2.99, 3.0] {
            let s = (t - 1.0) / 2.0;
            let td = 2.0;
            let by_hand = v0 * (2.0 * s * s * s - 3.0 * s * s + 1.0)
                + b0 * ((s * s * s - 2.0 * s * s + s) * td)
                + v1 * (-2.0 * s * s * s + 3.0 * s * s)
                + a1 * ((s * s * s - s * s) * td);
            let got = sample_one(&clip, t, RotationBlend::Slerp, 1)[0].translation;
            assert!((got - by_hand).abs().max_element() < 1e-6, "t={t}: {got} vs {by_hand}");
        }
        // Outside the keys: the end values, never the tangents.
        assert_eq!(sample_one(&clip, 0.0, RotationBlend::Slerp, 1)[0].translation, v0);
        assert_eq!(sample_one(&clip, 5.0, RotationBlend::Slerp, 1)[0].translation, v1);

        // Rotations: the same polynomial, then normalized.
        let (q0, q1) = (Quat::from_rotation_y(0.2), Quat::from_rotation_x(1.0));
        let (tb, ta) = (Quat::from_xyzw(0.1, 0.3, 0.0, 0.0), Quat::from_xyzw(-0.2, 0.0, 0.4, 0.1));
        let z = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0);
        let keys = Keys::Quat(vec![z, q0, tb, ta, q1, z]);
        let clip = clip_of(vec![track(0, Property::Rotation, Interpolation::CubicSpline, &[1.0, 3.0], keys)]);
        let s: f32 = 0.3;
        let p = Vec4::from(q0) * (2.0 * s * s * s - 3.0 * s * s + 1.0)
            + Vec4::from(tb) * ((s * s * s - 2.0 * s * s + s) * 2.0)
            + Vec4::from(q1) * (-2.0 * s * s * s + 3.0 * s * s)
            + Vec4::from(ta) * ((s * s * s - s * s) * 2.0);
        let got = sample_one(&clip, 1.6, RotationBlend::Slerp, 1)[0].rotation;
        assert!((Vec4::from(got) - p.normalize()).abs().max_element() < 1e-6);
        assert!((got.length() - 1.0).abs() < 1e-6);
    }

    #[test]
    fn step_holds_exactly_until_the_next_key() {
        let vals = vec![Vec3::X, Vec3::Y, Vec3::Z];
        let clip = clip_of(vec![track(0, Property::Scale, Interpolation::Step, &[0.5, 1.0, 2.0], Keys::Vec3(vals))]);
        let at = |t: f32| sample_one(&clip, t, RotationBlend::Slerp, 1)[0].scale;
        assert_eq!(at(0.0), Vec3::X);
        assert_eq!(at(0.5), Vec3::X);
        assert_eq!(at(0.99999), Vec3::X);
        assert_eq!(at(1.0), Vec3::Y);
        assert_eq!(at(1.99999), Vec3::Y);
        assert_eq!(at(2.0), Vec3::Z);
        assert_eq!(at(100.0), Vec3::Z);
    }

    #[test]
    fn clip_time_clamps_loops_and_reverses() {
        assert_eq!(clip_time(0.5, 2.0, false), 0.5);
        assert_eq!(clip_time(-1.0, 2.0, false), 0.0);
        assert_eq!(clip_time(7.0, 2.0, false), 2.0);
        assert_eq!(clip_time(2.5, 2.0, true), 0.5);
        assert_eq!(clip_time(-0.5, 2.0, true), 1.5);
        assert_eq!(clip_time(-4.0, 2.0, true), 0.0);
        assert_eq!(clip_time(3.0, 0.0, true), 0.0);
        assert_eq!(clip_time(f32::NAN, 2.0, true), 0.0);
        let r = clip_time(-1e-9, 2.0, true);
        assert!((0.0..2.0).contains(&r), "{r}");

        // Reverse playback across the loop point samples what a fresh context samples.
        let mut rng = Rng(3);
        let times = [0.0, 0.3, 0.7, 1.2, 2.0];
        let keys: Vec<Quat> = (0..5).map(|_| rng.quat()).collect();
        let clip = clip_of(vec![track(0, Property::Rotation, Interpolation::Linear, &times, Keys::Quat(keys.clone()))]);
        let mut ctx = SampleContext::new(&clip);
        let mut local = vec![Transform::IDENTITY];
        let mut t = 0.1;
        for _ in 0..300 {
            t = clip_time(t - 1.0 / 60.0, clip.duration, true);
            sample_clip(&clip, t, &mut ctx, RotationBlend::Slerp, &mut local);
            assert_eq!(local[0], sample_one(&clip, t, RotationBlend::Slerp, 1)[0], "t={t}");
        }
        // Clamped ends hold the end keys.
        assert_eq!(sample_one(&clip, clip_time(-3.0, 2.0, false), RotationBlend::Slerp, 1)[0].rotation, keys[0]);
        assert_eq!(sample_one(&clip, clip_time(9.0, 2.0, false), RotationBlend::Slerp, 1)[0].rotation, keys[4]);
    }

    /// A clip with many tracks of different lengths and interpolations on `nodes` nodes.
    fn random_clip(rng: &mut Rng, nodes: usize, tracks: usize) -> Clip {
        let mut out = Vec::new();
        for i in 0..tracks {
            let n = 1 + (rng.next() * 40.0) as usize;
            let mut t = rng.range(0.0, 0.5);
            let times: Vec<f32> = (0..n)
                .map(|_| {
                    t += rng.range(0.01, 0.3);
                    t
                })
                .collect();
            let interp = [Interpolation::Linear, Interpolation::Step, Interpolation::CubicSpline][i % 3];
            let entries = n * if interp == Interpolation::CubicSpline { 3 } else { 1 };
            let (property, keys) = match (i / 3) % 3 {
                0 => (Property::Rotation, Keys::Quat((0..entries).map(|_| rng.quat()).collect())),
                1 => (Property::Translation, Keys::Vec3((0..entries).map(|_| rng.vec3()).collect())),
                _ => (Property::Scale, Keys::Vec3((0..entries).map(|_| rng.vec3()).collect())),
            };
            out.push(track(i % nodes, property, interp, &times, keys));
        }
        clip_of(out)
    }

    #[test]
    fn seek_then_forward_matches_sampling_from_scratch() {
        let mut rng = Rng(4);
        let clip = random_clip(&mut rng, 20, 60);
        let mut ctx = SampleContext::new(&clip);
        let mut local = vec![Transform::IDENTITY; 20];
        let mut t = 0.0;
        for i in 0..3000 {
            t = match i % 100 {
                0 => rng.range(-1.0, clip.duration + 1.0), // seek anywhere
                50 => t - rng.range(0.0, 2.0),             // seek back
                _ if i % 7 == 0 => t + 0.5,                // jump ahead a few keys
                _ => t + 1.0 / 60.0,
            };
            for blend in [RotationBlend::Slerp, RotationBlend::Lerp] {
                sample_clip(&clip, t, &mut ctx, blend, &mut local);
                assert_eq!(local, sample_one(&clip, t, blend, 20), "step {i} t={t}");
            }
        }
    }

    #[test]
    fn lerp_shrinks_a_half_turn_but_slerp_stays_unit() {
        let a = Quat::IDENTITY;
        let b = Quat::from_axis_angle(Vec3::Y, 179.0f32.to_radians());
        let clip = |blend| {
            let c =
                clip_of(vec![track(0, Property::Rotation, Interpolation::Linear, &[0.0, 1.0], Keys::Quat(vec![a, b]))]);
            sample_one(&c, 0.5, blend, 1)[0].rotation
        };
        let (lerp, nl, sl) = (clip(RotationBlend::Lerp), clip(RotationBlend::Nlerp), clip(RotationBlend::Slerp));
        assert!(lerp.length() < 0.75, "|lerp| = {}", lerp.length());
        assert!((sl.length() - 1.0).abs() < 1e-6 && (nl.length() - 1.0).abs() < 1e-6);
        // All three point the same way at the midpoint (half of 179° about +Y).
        let half = Quat::from_axis_angle(Vec3::Y, 89.5f32.to_radians());
        assert!(same_rotation(sl, half, 1e-6) && same_rotation(nl, half, 1e-6));
    }

    #[test]
    fn hierarchy_gives_the_global_transform_by_hand() {
        let mut scene = Scene::default();
        let node = |parent, children, rest| Node {
            name: String::new(),
            parent,
            children,
            rest,
            rest_matrix: None,
            mesh: None,
            skin: None,
        };
        let parent_rest = Transform { translation: Vec3::new(1.0, 2.0, 3.0), ..Transform::IDENTITY };
        scene.nodes = vec![node(None, vec![1], parent_rest), node(Some(0), vec![], Transform::IDENTITY)];
        scene.roots = vec![0];
        scene.order = vec![0, 1];
        let rot = Keys::Quat(vec![Quat::IDENTITY, Quat::from_rotation_z(PI / 2.0)]);
        let tra = Keys::Vec3(vec![Vec3::new(2.0, 0.0, 0.0), Vec3::new(4.0, 0.0, 0.0)]);
        let clip = clip_of(vec![
            track(0, Property::Rotation, Interpolation::Linear, &[0.0, 1.0], rot),
            track(1, Property::Translation, Interpolation::Linear, &[0.0, 1.0], tra),
        ]);
        let mut local = pose::rest_pose(&scene);
        sample_clip(&clip, 0.5, &mut SampleContext::new(&clip), RotationBlend::Slerp, &mut local);
        let mut globals = Vec::new();
        pose::global_matrices(&scene, &local, &mut globals);
        // At t = 0.5 the parent has turned 45° about z and the child sits 3 along the parent's x.
        let c = (PI / 4.0).cos();
        let expected_pos = Vec3::new(1.0 + 3.0 * c, 2.0 + 3.0 * c, 3.0);
        let got = globals[1];
        assert!((got.w_axis.truncate() - expected_pos).abs().max_element() < 1e-6, "{got}");
        assert!((got.x_axis.truncate() - Vec3::new(c, c, 0.0)).abs().max_element() < 1e-6);
        assert!((got.y_axis.truncate() - Vec3::new(-c, c, 0.0)).abs().max_element() < 1e-6);
    }

    /// LBS-skinned positions of every skinned primitive of `scene` for node locals `local`.
    fn skinned_positions(scene: &Scene, local: &[Transform]) -> Vec<(Vec3, Vec3)> {
        let (mut globals, mut palette, mut out) = (Vec::new(), Vec::new(), Vec::new());
        pose::global_matrices(scene, local, &mut globals);
        for n in scene.mesh_nodes() {
            let node = &scene.nodes[n];
            pose::joint_palette(scene, node.skin.unwrap(), n, &globals, &mut palette);
            for prim in &scene.meshes[node.mesh.unwrap()].primitives {
                let (mut p, mut nr) = (Vec::new(), Vec::new());
                crate::skin::lbs(prim, &palette, &mut p, &mut nr);
                out.extend(p.into_iter().zip(prim.positions.iter().copied()));
            }
        }
        out
    }

    #[test]
    fn simple_skin_at_time_zero_is_its_bind_pose() {
        let Some(mut scene) = model("SimpleSkin.gltf", "the bind-pose test") else { return };
        let clip = scene.clips[0].clone();
        // This file's node transforms are not its bind pose: both inverse bind matrices are
        // T(-0.5, -1, 0) while the joints rest at (0, 1, 0). So first check that the rest
        // pose at t = 0 is the bind pose moved by exactly that offset...
        let mut local = pose::rest_pose(&scene);
        sample_clip(&clip, 0.0, &mut SampleContext::new(&clip), RotationBlend::Slerp, &mut local);
        let offset = Vec3::new(-0.5, 0.0, 0.0);
        let rest = skinned_positions(&scene, &local);
        assert!(!rest.is_empty());
        for (skinned, raw) in &rest {
            assert!((*skinned - (*raw + offset)).abs().max_element() < 1e-5, "{skinned} vs {raw} + {offset}");
        }
        // ...then put the joints where the inverse bind matrices say (local = parent bind⁻¹ ·
        // own bind), sample t = 0 on top, and the skin must give the raw positions.
        let skin = scene.skins[0].clone();
        for (j, &node) in skin.joints.iter().enumerate() {
            let parent_bind = match scene.nodes[node].parent.and_then(|p| skin.joints.iter().position(|&q| q == p)) {
                Some(pj) => skin.inverse_bind[pj],
                None => Mat4::IDENTITY, // the parent is the mesh node, at the origin
            };
            let (scale, rotation, translation) =
                (parent_bind * skin.inverse_bind[j].inverse()).to_scale_rotation_translation();
            scene.nodes[node].rest = Transform { translation, rotation, scale };
        }
        let mut local = pose::rest_pose(&scene);
        sample_clip(&clip, 0.0, &mut SampleContext::new(&clip), RotationBlend::Slerp, &mut local);
        for (skinned, raw) in skinned_positions(&scene, &local) {
            assert!((skinned - raw).abs().max_element() < 1e-5, "{skinned} vs {raw}");
        }
        // And later frames do move the skin.
        sample_clip(&clip, 1.0, &mut SampleContext::new(&clip), RotationBlend::Slerp, &mut local);
        assert!(skinned_positions(&scene, &local).iter().any(|(s, r)| (*s - *r).length() > 0.1));
    }

    #[test]
    fn morph_weights_interpolate() {
        let values = vec![0.0, 1.0, 1.0, 0.0, 0.5, 0.5];
        let clip = clip_of(vec![track(
            3,
            Property::Weights,
            Interpolation::Linear,
            &[0.0, 1.0, 2.0],
            Keys::Scalars { width: 2, values },
        )]);
        let mut ctx = SampleContext::new(&clip);
        let mut w = [9.0; 2];
        assert!(!sample_weights(&clip, 0.5, &mut ctx, 2, &mut w));
        assert_eq!(w, [9.0; 2]);
        assert!(sample_weights(&clip, 0.25, &mut ctx, 3, &mut w));
        assert_eq!(w, [0.25, 0.75]);
        assert!(sample_weights(&clip, 1.5, &mut ctx, 3, &mut w));
        assert_eq!(w, [0.75, 0.25]);
        assert!(sample_weights(&clip, 5.0, &mut ctx, 3, &mut w));
        assert_eq!(w, [0.5, 0.5]);
    }

    // ---- packed clips ------------------------------------------------------------------

    /// Max abs palette difference, and the model's length scale (palette translations are
    /// differences of values that size, so f32 rounding is relative to it).
    fn palette_error(a: &[Mat4], b: &[Mat4]) -> f32 {
        a.iter()
            .zip(b)
            .map(|(x, y)| (*x - *y).to_cols_array().iter().fold(0.0f32, |m, v| m.max(v.abs())))
            .fold(0.0, f32::max)
    }

    fn length_scale(scene: &Scene, skin: usize) -> f32 {
        scene.skins[skin].inverse_bind.iter().map(|m| m.w_axis.truncate().length()).fold(1.0, f32::max)
    }

    /// Compares the packed path with the reference at `times` for every blend mode: slot
    /// locals (rotation up to sign) and palettes.
    fn check_packed(scene: &Scene, skin: usize, mesh: usize, clip: &Clip, times: &[f32]) {
        let plan = pose::SkinPlan::new(scene, skin, mesh);
        let packed = PackedClip::new(clip, &plan);
        let tol = 1e-5 * length_scale(scene, skin);
        let mut ctx = packed.context();
        let mut soa = plan.rest_pose().to_vec();
        let mut scratch = plan.scratch();
        let mut fast = vec![Mat4::IDENTITY; plan.joint_count()];
        let (mut globals, mut reference) = (Vec::new(), Vec::new());
        // Matrix lerp's slots hold its rotation part, which is what `sample_clip` writes too.
        let blends = [
            RotationBlend::Slerp,
            RotationBlend::Nlerp,
            RotationBlend::Lerp,
            RotationBlend::Matrix,
            RotationBlend::Euler(EulerOrder::Xyz),
            RotationBlend::Euler(EulerOrder::Zxy),
        ];
        for blend in blends {
            for &t in times {
                let mut local = pose::rest_pose(scene);
                sample_clip(clip, t, &mut SampleContext::new(clip), blend, &mut local);
                packed.sample(t, &mut ctx, blend, &mut soa);
                for (slot, &node) in plan.slot_nodes().iter().enumerate() {
                    let (f, r) = (soa[slot / 4].lane(slot % 4), local[node]);
                    assert!(
                        same_rotation(f.rotation, r.rotation, 1e-6),
                        "{blend:?} t={t} node {node}: {} vs {}",
                        f.rotation,
                        r.rotation
                    );
                    assert!(
                        (f.translation - r.translation).abs().max_element()
                            <= 1e-6 * r.translation.abs().max_element().max(1.0)
                    );
                    assert!((f.scale - r.scale).abs().max_element() <= 1e-6 * r.scale.abs().max_element().max(1.0));
                }
                pose::global_matrices(scene, &local, &mut globals);
                pose::joint_palette(scene, skin, mesh, &globals, &mut reference);
                plan.palette(&soa, &mut scratch, &mut fast);
                let err = palette_error(&fast, &reference);
                assert!(err <= tol, "{} {blend:?} t={t}: palette error {err} > {tol}", clip.name);
            }
        }
    }

    /// A small skinned scene exercising what the sample models do not: several timelines
    /// animating lanes of one block, step/cubic/single-key tracks, a matrix node, a mesh node
    /// under an animated root, duplicate tracks and morph weights.
    fn synthetic_scene(rng: &mut Rng) -> (Scene, Clip) {
        let mut scene = Scene::default();
        let parents = [None, Some(0), Some(1), Some(2), Some(1), Some(4), Some(0), Some(6), Some(3), Some(0), Some(5)];
        for (i, &parent) in parents.iter().enumerate() {
            let rest =
                Transform { translation: rng.vec3(), rotation: rng.quat(), scale: Vec3::splat(rng.range(0.5, 1.5)) };
            scene.nodes.push(Node {
                name: format!("n{i}"),
                parent,
                children: Vec::new(),
                rest,
                rest_matrix: None,
                mesh: None,
                skin: None,
            });
        }
        for (i, parent) in parents.iter().enumerate() {
            if let Some(p) = *parent {
                scene.nodes[p].children.push(i);
            }
        }
        // Node 10 is a matrix node with shear.
        scene.nodes[10].rest_matrix = Some(Mat4::from_cols_array(&[
            1.0, 0.2, 0.0, 0.0, 0.0, 1.0, 0.3, 0.0, 0.1, 0.0, 1.0, 0.0, 0.5, -0.5, 0.2, 1.0,
        ]));
        scene.nodes[9].mesh = Some(0);
        scene.nodes[9].skin = Some(0);
        scene.roots = vec![0];
        scene.order = vec![0, 1, 2, 3, 8, 4, 5, 10, 6, 7, 9];
        let joints = vec![1, 2, 3, 4, 5, 6, 7, 8, 10];
        let mut globals = Vec::new();
        pose::global_matrices(&scene, &pose::rest_pose(&scene), &mut globals);
        let inverse_bind = joints.iter().map(|&j| globals[j].inverse()).collect();
        scene.skins.push(Skin { name: "s".into(), joints, inverse_bind });

        let lin = [0.0, 0.5, 1.3, 2.0];
        let step = [0.2, 0.9, 1.7];
        let cub = [0.0, 1.0, 2.5];
        let quats = |rng: &mut Rng, n: usize| Keys::Quat((0..n).map(|_| rng.quat()).collect());
        let vecs = |rng: &mut Rng, n: usize| Keys::Vec3((0..n).map(|_| rng.vec3()).collect());
        let tracks = vec![
            track(0, Property::Rotation, Interpolation::Linear, &lin, quats(rng, 4)),
            track(0, Property::Translation, Interpolation::Linear, &lin, vecs(rng, 4)),
            track(1, Property::Rotation, Interpolation::Step, &step, quats(rng, 3)),
            track(2, Property::Rotation, Interpolation::Linear, &lin, quats(rng, 4)),
            track(2, Property::Translation, Interpolation::CubicSpline, &cub, vecs(rng, 9)),
            track(3, Property::Rotation, Interpolation::CubicSpline, &cub, quats(rng, 9)),
            track(4, Property::Scale, Interpolation::Linear, &lin, vecs(rng, 4)),
            track(5, Property::Rotation, Interpolation::Linear, &[0.7], quats(rng, 1)),
            track(6, Property::Rotation, Interpolation::Linear, &lin, quats(rng, 4)),
            track(6, Property::Rotation, Interpolation::Step, &step, quats(rng, 3)),
            track(7, Property::Translation, Interpolation::Step, &step, vecs(rng, 3)),
            track(10, Property::Rotation, Interpolation::Linear, &lin, quats(rng, 4)),
            track(9, Property::Weights, Interpolation::Linear, &lin, Keys::Scalars { width: 1, values: vec![0.0; 4] }),
            track(8, Property::Scale, Interpolation::CubicSpline, &cub, vecs(rng, 9)),
        ];
        (scene, clip_of(tracks))
    }

    #[test]
    fn packed_clip_matches_reference_on_synthetic_scene() {
        let mut rng = Rng(5);
        for _ in 0..5 {
            let (scene, clip) = synthetic_scene(&mut rng);
            let times: Vec<f32> =
                (0..200).map(|i| if i % 10 == 0 { rng.range(-0.5, 3.0) } else { (i as f32) * 0.013 }).collect();
            check_packed(&scene, 0, 9, &clip, &times);
        }
    }

    fn check_packed_all_clips(scene: &Scene) {
        let mut rng = Rng(6);
        for (mesh, skin) in scene.mesh_nodes().filter_map(|n| scene.nodes[n].skin.map(|s| (n, s))) {
            for clip in &scene.clips {
                let mut times: Vec<f32> = (0..120).map(|i| i as f32 / 60.0).collect();
                times.extend((0..60).map(|_| rng.range(-0.2, clip.duration + 0.2)));
                check_packed(scene, skin, mesh, clip, &times);
            }
        }
    }

    #[test]
    fn packed_clip_matches_reference_on_sample_models() {
        let mut checked = 0;
        for name in ["Fox.glb", "CesiumMan.glb", "RiggedSimple.glb", "SimpleSkin.gltf"] {
            // Each missing model is reported; the others are still checked.
            let Some(scene) = model(name, "its packed-vs-reference check") else { continue };
            check_packed_all_clips(&scene);
            checked += 1;
        }
        eprintln!("packed vs reference: {checked} of 4 sample models checked");
    }

    #[test]
    fn packed_clip_matches_reference_on_project_assets() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets");
        let Ok(entries) = std::fs::read_dir(&dir) else { return };
        for e in entries.flatten() {
            if e.path().extension().is_some_and(|x| x == "glb") {
                let scene = crate::scene::import_file(&e.path()).unwrap();
                check_packed_all_clips(&scene);
            }
        }
    }

    #[test]
    fn packed_cubic_rotation_whose_tangents_cancel_falls_back_to_the_key_value() {
        // Keys at t = 0 and 1 (td = 1), both values q, out-tangent −4q, in-tangent 4q. At
        // s = ½ the Hermite basis is (½, ⅛, ½, −⅛), so p = ½q − ½q + ½q − ½q = 0 exactly (every
        // product is a power-of-two scaling): nothing to normalize. The reference returns the
        // key value q; the packed path must too, not NaN.
        let q = Quat::from_xyzw(0.0, 0.6, 0.0, 0.8);
        let z = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0);
        let keys = Keys::Quat(vec![z, q, -q * 4.0, q * 4.0, q, z]);
        let mut rng = Rng(8);
        let (scene, _) = synthetic_scene(&mut rng);
        let clip = clip_of(vec![track(3, Property::Rotation, Interpolation::CubicSpline, &[0.0, 1.0], keys)]);
        assert_eq!(sample_one(&clip, 0.5, RotationBlend::Slerp, 11)[3].rotation, q, "reference path");
        let plan = pose::SkinPlan::new(&scene, 0, 9);
        let packed = PackedClip::new(&clip, &plan);
        let mut soa = plan.rest_pose().to_vec();
        packed.sample(0.5, &mut packed.context(), RotationBlend::Slerp, &mut soa);
        let slot = plan.slot_of_node(3).unwrap();
        let got = soa[slot / 4].lane(slot % 4).rotation;
        assert!(got.is_finite() && same_rotation(got, q, 1e-7), "packed path: {got} instead of {q}");
        // And the whole pose (palettes too) agrees around that time.
        check_packed(&scene, 0, 9, &clip, &[0.25, 0.5, 0.75]);
    }

    #[test]
    fn packed_slerp_has_unit_length() {
        let mut rng = Rng(7);
        let (scene, clip) = synthetic_scene(&mut rng);
        let plan = pose::SkinPlan::new(&scene, 0, 9);
        let packed = PackedClip::new(&clip, &plan);
        let mut ctx = packed.context();
        let mut soa = plan.rest_pose().to_vec();
        for i in 0..1000 {
            packed.sample(i as f32 * 0.0025, &mut ctx, RotationBlend::Slerp, &mut soa);
            for slot in 0..plan.slot_count() {
                let q = soa[slot / 4].lane(slot % 4).rotation;
                assert!((q.length() - 1.0).abs() < 1e-6, "slot {slot}: |q| = {}", q.length());
            }
        }
    }

    #[test]
    fn sinc_polynomial_is_accurate() {
        for i in 0..=1000 {
            let u = i as f64 / 1000.0 * std::f64::consts::FRAC_PI_2;
            let exact = if u == 0.0 { 1.0 } else { u.sin() / u };
            let got = sinc4(Vec4::splat(u as f32)).x as f64;
            assert!((got - exact).abs() < 2e-7, "u={u}: {got} vs {exact}");
        }
    }

    #[test]
    fn rotation_blends_parse_by_name_and_say_what_they_expect() {
        for b in RotationBlend::ALL {
            assert_eq!(b.name().parse::<RotationBlend>(), Ok(b));
        }
        assert_eq!("EULER-ZYX".parse::<RotationBlend>(), Ok(RotationBlend::Euler(EulerOrder::Zyx)));
        let e = "euler".parse::<RotationBlend>().unwrap_err();
        assert!(e.contains("\"euler\"") && e.contains("matrix") && e.contains("euler-yzx"), "{e}");
    }

    #[test]
    fn only_matrix_lerp_between_keys_writes_a_general_linear_part() {
        let (a, b) = (Quat::IDENTITY, Quat::from_rotation_z(2.0));
        let rot =
            |interp, times: &[f32], keys: Vec<Quat>| track(1, Property::Rotation, interp, times, Keys::Quat(keys));
        let clip = clip_of(vec![
            rot(Interpolation::Linear, &[0.0, 1.0], vec![a, b]),
            track(0, Property::Rotation, Interpolation::Step, &[0.0, 1.0], Keys::Quat(vec![a, b])),
        ]);
        for blend in RotationBlend::ALL {
            let (mut local, mut linear) = (vec![Transform::IDENTITY; 3], vec![None; 3]);
            sample_clip_linear(&clip, 0.25, &mut SampleContext::new(&clip), blend, &mut local, &mut linear);
            assert_eq!(linear[1].is_some(), blend == RotationBlend::Matrix, "{blend:?}");
            assert!(linear[0].is_none() && linear[2].is_none(), "{blend:?}: stepped and untracked nodes");
            // The plain sampler gives the same rotations.
            let plain = sample_one(&clip, 0.25, blend, 3);
            assert_eq!(plain, local, "{blend:?}");
        }
        // The matrix shrinks across the axis by |(1 − s) + s·e^{iθ}|, not along it.
        let (mut local, mut linear) = (vec![Transform::IDENTITY; 3], vec![None; 3]);
        sample_clip_linear(&clip, 0.5, &mut SampleContext::new(&clip), RotationBlend::Matrix, &mut local, &mut linear);
        let m = linear[1].unwrap();
        let rho = (0.5 + 0.5 * 2.0f32.cos()).hypot(0.5 * 2.0f32.sin());
        assert!((m.x_axis.length() - rho).abs() < 1e-6 && (m.z_axis - Vec3::Z).length() < 1e-6, "{m}");
        // And its rotation part turns by atan2(s sin θ, 1 − s + s cos θ) = 1 (half of 2 rad).
        assert!((local[1].rotation.angle_between(Quat::from_rotation_z(1.0))).abs() < 1e-6);
    }
}
