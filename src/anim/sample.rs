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

use glam::{BVec4A, Quat, Vec3, Vec4};

use super::pose::{SkinPlan, SoaTransform};
use super::{Clip, Interpolation, Keys, Property, Track};
use crate::scene::Transform;

/// How LINEAR rotation tracks blend between keys (a teaching switch; other interpolations and
/// properties ignore it). Every mode takes the shortest arc, so `q` and `-q` keys agree.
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
}

/// Below this angle (radians, between the two quaternions on the 4-sphere) slerp uses the
/// normalized lerp: `sin ω → 0` there, and the two differ by ~ω³/20, far below f32 precision.
const SLERP_MIN_ANGLE: f32 = 1e-3;

/// Playback time → clip time. Looping wraps with `rem_euclid` so negative (reverse) times
/// wrap too; otherwise the time is clamped to `[0, duration]`. A clip of zero (or invalid)
/// duration, or a non-finite time, gives 0.
pub fn clip_time(t: f32, duration: f32, looping: bool) -> f32 {
    if !(duration > 0.0) || !t.is_finite() {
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
    [
        2.0 * s3 - 3.0 * s2 + 1.0,
        (s3 - 2.0 * s2 + s) * td,
        -2.0 * s3 + 3.0 * s2,
        (s3 - s2) * td,
    ]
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
    // `!(t > first)` also catches NaN.
    if n < 2 || !(t > first) {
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
            keys[3 * sp.k0 + 1] * h[0] + keys[3 * sp.k0 + 2] * h[1] + keys[3 * sp.k1 + 1] * h[2] + keys[3 * sp.k1] * h[3]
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
            }
        }
    }
}

/// Samples every translation, rotation and scale track of `clip` at `time` (seconds, clip
/// time: see [`clip_time`]) into `local`, indexed by node. Only animated properties of
/// tracked nodes are written, so start `local` from the rest pose. Morph weight tracks are
/// skipped here; see [`sample_weights`]. Does not allocate (after the first call with a
/// context made for another clip).
pub fn sample_clip(clip: &Clip, time: f32, ctx: &mut SampleContext, blend: RotationBlend, local: &mut [Transform]) {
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
                out.rotation = sample_quat(keys, track.interpolation, locate(&track.times, time, cursor), blend);
            }
            _ => {}
        }
    }
}

/// Samples the morph weight track of `node` at `time` into `out` (as many weights as both
/// have). Returns false, leaving `out` alone, when `clip` has no weight track for `node`.
pub fn sample_weights(clip: &Clip, time: f32, ctx: &mut SampleContext, node: usize, out: &mut [f32]) -> bool {
    ctx.fit(clip.tracks.len());
    let found = clip.tracks.iter().zip(ctx.cursors.iter_mut()).rev().find(|(t, _)| {
        t.node == node && t.property == Property::Weights && matches!(t.keys, Keys::Scalars { .. })
    });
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
    /// Lanes another timeline animates; `None` writes all four lanes.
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
        let blocks = plan.rest_pose().len();
        // Group tracks by (times, interpolation); remember the last track per (slot,
        // property), which is the one `sample_clip` leaves in place.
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
            let g = match groups.iter().position(|g| *g == key) {
                Some(g) => g,
                None => {
                    groups.push(key);
                    groups.len() - 1
                }
            };
            owner[slot][prop] = Some((g, track));
        }
        let rest = plan.rest_pose();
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
                for prop in 0..3 {
                    let mut columns = Vec::new();
                    for b in 0..blocks {
                        let lanes: [Option<(usize, &Track)>; 4] = std::array::from_fn(|l| owner[b * 4 + l][prop]);
                        if !lanes.iter().any(|o| o.is_some_and(|(og, _)| og == g)) {
                            continue;
                        }
                        let foreign: [bool; 4] = std::array::from_fn(|l| lanes[l].is_some_and(|(og, _)| og != g));
                        let mask = foreign.contains(&true).then(|| BVec4A::from_array(foreign.map(|f| !f)));
                        let target = Target { block: b as u32, mask };
                        let mine = lanes.map(|o| o.filter(|(og, _)| *og == g).map(|(_, t)| t));
                        columns.push((target, mine, &rest[b]));
                    }
                    for (target, mine, rest) in columns {
                        if prop == 1 {
                            tl.rot_targets.push(target);
                            tl.rot.extend(pack_rotations(&mine, rest, interpolation, entries));
                        } else {
                            let p = if prop == 0 { Property::Translation } else { Property::Scale };
                            tl.vec_targets.push((target, p));
                            tl.vec.extend(pack_vec3(&mine, rest, p, interpolation, entries));
                        }
                    }
                }
                // Make the layout key-major: entry e of all blocks together.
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
fn pack_rotations(mine: &[Option<&Track>; 4], rest: &SoaTransform, interp: Interpolation, entries: usize) -> Vec<RotKey> {
    let mut out = vec![RotKey { q: [Vec4::ZERO; 4], omega: Vec4::ZERO, ratio: Vec4::ONE }; entries];
    for (lane, track) in mine.iter().enumerate() {
        let keys: Vec<Quat> = match track {
            Some(Track { keys: Keys::Quat(k), .. }) => k.clone(),
            _ => {
                let r = rest.lane(lane).rotation;
                // Constant keys; cubic tangents are zero.
                (0..entries)
                    .map(|e| if interp == Interpolation::CubicSpline && e % 3 != 1 { Quat::from_xyzw(0.0, 0.0, 0.0, 0.0) } else { r })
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
fn pack_vec3(mine: &[Option<&Track>; 4], rest: &SoaTransform, prop: Property, interp: Interpolation, entries: usize) -> Vec<Vec3Key> {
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

/// Lanes of `x`, `y`, `z`, `w` normalized as quaternions.
#[inline(always)]
fn normalize4(q: [Vec4; 4]) -> [Vec4; 4] {
    let [x, y, z, w] = q;
    let inv = sqrt4(x * x + y * y + z * z + w * w).recip();
    [x * inv, y * inv, z * inv, w * inv]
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
                let q = std::array::from_fn(|c| r0[i].q[c] * h[0] + rb[i].q[c] * h[1] + r1[i].q[c] * h[2] + ra[i].q[c] * h[3]);
                write_rot(&mut pose[t.block as usize], t, normalize4(q));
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
        for ((a, b), t) in r0.iter().zip(r1).zip(&self.rot_targets) {
            let (w0, w1) = match blend {
                // sin(sω)/sin ω = s · sinc(sω) · ω/sin ω, which tends to s as ω → 0.
                RotationBlend::Slerp => (one_s * a.ratio * sinc4(one_s * a.omega), s * a.ratio * sinc4(s * a.omega)),
                RotationBlend::Nlerp | RotationBlend::Lerp => (one_s, s),
            };
            let q = std::array::from_fn(|c| a.q[c] * w0 + b.q[c] * w1);
            let q = if blend == RotationBlend::Nlerp { normalize4(q) } else { q };
            write_rot(&mut pose[t.block as usize], t, q);
        }
        for ((a, b), (t, p)) in v0.iter().zip(v1).zip(&self.vec_targets) {
            let v = std::array::from_fn(|c| a[c] * one_s + b[c] * s);
            write_vec(&mut pose[t.block as usize], t, *p, v);
        }
    }
}
