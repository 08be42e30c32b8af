//! The animator's spacing and timing chart of one node in one clip, as plain data.
//!
//! *Timing* is when the frames fall (every `1/fps` seconds); *spacing* is how far the node
//! moves from one frame to the next. For the chart the clip is sampled at frames
//! `t_k = k / fps` for `k = 0, 1, …` while `t_k ≤ duration` (30 fps unless the caller asks
//! for another rate: glTF stores no frame rate). At each frame the node's world transform
//! is [`global_matrices`] of the sampled pose (the node's parents composed, parents first),
//! so a joint moved by its parents moves here too.
//!
//! - **Speed** `|v|` and **angular speed** `|ω|` are finite differences between consecutive
//!   frames, placed at the midpoint time: `|p(t_k+1) − p(t_k)| / Δt`, and the angle of
//!   `r(t_k+1) · r(t_k)⁻¹` (the world rotations) over `Δt`, in radians per second.
//! - **The ruler**: for each pair of consecutive keys of the node's own tracks (the union of
//!   its translation, rotation and scale key times), where each in-between frame falls
//!   between them as the fraction 0…1 of the distance the node's world position travels
//!   from the first key to the second (a polyline through the frames and 16 extra samples
//!   per interval, so a curved path is measured along the curve). When the position does not
//!   move (a joint that only rotates) the fraction is of the angle its world rotation turns.
//!   Even spacing is `k/n`; an ease bunches the fractions at the ends.
//! - **Ease**: the mean speed over the first and over the last quarter of each key interval,
//!   as a ratio to the interval's mean speed; below [`SLOW_RATIO`] that end is slow
//!   ("slow out" of the first key and "slow in" to the second, in the animator's words; CSS
//!   would say ease-in and ease-out), above `1 / SLOW_RATIO` it is fast.
//! - **Tangents**: for CUBICSPLINE tracks, the stored in- and out-tangents at every key (per
//!   second, as glTF stores them) and their rates: `|tangent|` for translation and scale,
//!   `2·|q̇|` radians per second for rotation (the angular speed of a unit quaternion path).

use glam::{Mat4, Quat, Vec3};

use super::pose::global_matrices;
use super::sample::{RotationBlend, SampleContext, sample_clip};
use super::{Clip, Interpolation, Keys, Property};
use crate::scene::{Scene, Transform};

/// The frame rate when the caller names none.
pub const DEFAULT_FPS: f32 = 30.0;

/// Below this ratio of a quarter's mean speed to the interval's, that end of the interval is
/// slow (an ease); above its inverse it is fast.
pub const SLOW_RATIO: f32 = 0.8;

/// Extra samples per key interval for measuring the distance travelled along the path.
const RULER_SAMPLES: usize = 16;

/// Positions that move less than this (in world units) over a key interval count as still:
/// the ruler then measures the angle turned.
const STILL_DISTANCE: f32 = 1e-6;

/// The most frames one chart samples (a clip of an hour at 30 fps).
const MAX_FRAMES: usize = 108_000;

/// The chart of one node in one clip.
#[derive(Clone, Debug, PartialEq)]
pub struct Spacing {
    pub node: usize,
    pub fps: f32,
    /// Frame times `k / fps`, seconds.
    pub frames: Vec<f32>,
    /// World position of the node at each frame.
    pub positions: Vec<Vec3>,
    /// World rotation of the node at each frame (unit).
    pub rotations: Vec<Quat>,
    /// (midpoint time, world units per second) between consecutive frames.
    pub speed: Vec<(f32, f32)>,
    /// (midpoint time, radians per second) between consecutive frames.
    pub angular_speed: Vec<(f32, f32)>,
    /// Key times of the node's own translation, rotation and scale tracks, sorted, distinct.
    pub keys: Vec<f32>,
    /// One entry per pair of consecutive keys.
    pub intervals: Vec<KeyInterval>,
    /// CUBICSPLINE tracks of the node only.
    pub tangents: Vec<TrackTangents>,
}

/// What the ruler of one key interval measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Measure {
    /// World units along the position's path.
    Distance,
    /// Radians turned by the world rotation (the position stood still).
    Angle,
    /// Neither moved: a hold. The in-betweens have no fractions.
    Still,
}

/// How one end of a key interval is paced.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Pace {
    Slow,
    Even,
    Fast,
}

/// The ruler and ease of the interval between two consecutive keys.
#[derive(Clone, Debug, PartialEq)]
pub struct KeyInterval {
    pub start: f32,
    pub end: f32,
    pub measure: Measure,
    /// Total distance (world units) or angle (radians) over the interval.
    pub travelled: f32,
    /// (frame time, fraction 0…1 of `travelled` reached at that frame) for every frame
    /// strictly between the two keys; empty for [`Measure::Still`].
    pub inbetweens: Vec<(f32, f32)>,
    /// Mean speed over the first quarter of the interval / over the whole interval.
    pub start_ratio: f32,
    /// Mean speed over the last quarter / over the whole interval.
    pub end_ratio: f32,
    /// Leaving the first key ("slow out" when slow).
    pub start_pace: Pace,
    /// Arriving at the second key ("slow in" when slow).
    pub end_pace: Pace,
}

/// The in- and out-tangents of one CUBICSPLINE track, per key.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackTangents {
    pub property: Property,
    pub times: Vec<f32>,
    /// Components per key: x y z (w for rotations), per second, as the file stores them.
    pub inputs: Vec<Vec<f32>>,
    pub outputs: Vec<Vec<f32>>,
    /// `|in-tangent|` as a rate (units/s, or rad/s = 2·|q̇| for rotations), per key.
    pub in_rates: Vec<f32>,
    pub out_rates: Vec<f32>,
}

/// Why a chart cannot be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SpacingError {
    #[error("no node {0} (the scene has {1} nodes)")]
    NoNode(usize, usize),
    #[error("clip {clip:?} has no translation, rotation or scale track for node {node:?}")]
    NoTracks { clip: String, node: String },
    #[error("frame rate {0} is not a positive number up to 1000")]
    BadFps(f32),
    #[error("clip {clip:?} of {duration} s at {fps} fps is more than {MAX_FRAMES} frames")]
    TooManyFrames { clip: String, duration: f32, fps: f32 },
}

/// Samples `node`'s world transform in `clip` (rotations blended with `blend`, as the viewer
/// plays them) and computes the chart; see the module doc for every definition.
pub fn spacing_chart(
    scene: &Scene,
    clip: &Clip,
    node: usize,
    fps: f32,
    blend: RotationBlend,
) -> Result<Spacing, SpacingError> {
    let n = scene.nodes.get(node).ok_or(SpacingError::NoNode(node, scene.nodes.len()))?;
    if !(fps.is_finite() && fps > 0.0 && fps <= 1000.0) {
        return Err(SpacingError::BadFps(fps));
    }
    let own = |p: Property| p != Property::Weights;
    let tracks: Vec<_> = clip.tracks.iter().filter(|t| t.node == node && own(t.property)).collect();
    if tracks.is_empty() {
        return Err(SpacingError::NoTracks { clip: clip.name.clone(), node: n.name.clone() });
    }
    let duration = if clip.duration.is_finite() { clip.duration.max(0.0) } else { 0.0 };
    let count = (duration as f64 * fps as f64 + 1e-4).floor();
    if count >= MAX_FRAMES as f64 {
        return Err(SpacingError::TooManyFrames { clip: clip.name.clone(), duration, fps });
    }
    let frames: Vec<f32> = (0..=count as usize).map(|k| (k as f64 / fps as f64) as f32).collect();
    let mut eval = Evaluator::new(scene, clip, node, blend);
    let (positions, rotations): (Vec<Vec3>, Vec<Quat>) = frames.iter().map(|&t| eval.at(t)).unzip();
    let mut speed = Vec::with_capacity(frames.len().saturating_sub(1));
    let mut angular_speed = Vec::with_capacity(speed.capacity());
    for k in 1..frames.len() {
        let (t0, t1) = (frames[k - 1], frames[k]);
        let dt = t1 - t0;
        let mid = 0.5 * (t0 + t1);
        speed.push((mid, (positions[k] - positions[k - 1]).length() / dt));
        angular_speed.push((mid, angle_between(rotations[k - 1], rotations[k]) / dt));
    }
    let mut keys: Vec<f32> = tracks.iter().flat_map(|t| t.times.iter().copied()).collect();
    keys.sort_by(f32::total_cmp);
    keys.dedup();
    let intervals = keys.windows(2).map(|w| interval(&mut eval, &frames, w[0], w[1])).collect();
    let tangents = tracks.iter().filter_map(|t| cubic_tangents(t)).collect();
    Ok(Spacing { node, fps, frames, positions, rotations, speed, angular_speed, keys, intervals, tangents })
}

/// The angle in radians of the rotation taking `a` to `b` (both unit), 0…π.
pub fn angle_between(a: Quat, b: Quat) -> f32 {
    let d = b * a.conjugate();
    2.0 * d.xyz().length().atan2(d.w.abs())
}

/// Samples the clip and composes globals for one node, reusing its buffers.
struct Evaluator<'a> {
    scene: &'a Scene,
    clip: &'a Clip,
    node: usize,
    blend: RotationBlend,
    ctx: SampleContext,
    rest: Vec<Transform>,
    local: Vec<Transform>,
    globals: Vec<Mat4>,
}

impl<'a> Evaluator<'a> {
    fn new(scene: &'a Scene, clip: &'a Clip, node: usize, blend: RotationBlend) -> Self {
        let rest = super::pose::rest_pose(scene);
        let local = rest.clone();
        Self { scene, clip, node, blend, ctx: SampleContext::new(clip), rest, local, globals: Vec::new() }
    }

    /// World position and rotation of the node at clip time `t`.
    fn at(&mut self, t: f32) -> (Vec3, Quat) {
        self.local.copy_from_slice(&self.rest);
        sample_clip(self.clip, t, &mut self.ctx, self.blend, &mut self.local);
        global_matrices(self.scene, &self.local, &mut self.globals);
        let (_, r, p) = self.globals[self.node].to_scale_rotation_translation();
        let r = if r.is_finite() && r.length_squared() > 0.0 { r.normalize() } else { Quat::IDENTITY };
        (p, r)
    }
}

/// The ruler and ease of the keys `a < b`; `frames` are all the chart's frame times.
fn interval(eval: &mut Evaluator, frames: &[f32], a: f32, b: f32) -> KeyInterval {
    // Sample times: the ruler samples (index j ↔ a + (b − a)·j/16) and the frames inside.
    let ruler = |j: usize| a + (b - a) * j as f32 / RULER_SAMPLES as f32;
    let mut times: Vec<(f32, Option<usize>)> = (0..=RULER_SAMPLES).map(|j| (ruler(j), None)).collect();
    times.extend(frames.iter().enumerate().filter(|&(_, &t)| t > a && t < b).map(|(k, &t)| (t, Some(k))));
    times.sort_by(|x, y| x.0.total_cmp(&y.0));
    let poses: Vec<(Vec3, Quat)> = times.iter().map(|&(t, _)| eval.at(t)).collect();
    let mut distance = vec![0.0f32; times.len()];
    let mut angle = vec![0.0f32; times.len()];
    for i in 1..times.len() {
        distance[i] = distance[i - 1] + (poses[i].0 - poses[i - 1].0).length();
        angle[i] = angle[i - 1] + angle_between(poses[i - 1].1, poses[i].1);
    }
    let (measure, cum) = if distance[times.len() - 1] > STILL_DISTANCE {
        (Measure::Distance, distance)
    } else if angle[times.len() - 1] > 1e-6 {
        (Measure::Angle, angle)
    } else {
        (Measure::Still, distance)
    };
    let total = cum[cum.len() - 1];
    let frac = |i: usize| if total > 0.0 { (cum[i] / total).clamp(0.0, 1.0) } else { 0.0 };
    let inbetweens = if measure == Measure::Still {
        Vec::new()
    } else {
        times.iter().enumerate().filter(|(_, (_, k))| k.is_some()).map(|(i, &(t, _))| (t, frac(i))).collect()
    };
    // The ruler samples at j = 4 and j = 12 mark the quarters.
    let at_ruler = |j: usize| {
        let i = times.iter().position(|&(t, k)| k.is_none() && t == ruler(j)).unwrap_or(0);
        frac(i)
    };
    let (start_ratio, end_ratio) =
        if measure == Measure::Still { (1.0, 1.0) } else { (at_ruler(4) / 0.25, (1.0 - at_ruler(12)) / 0.25) };
    KeyInterval {
        start: a,
        end: b,
        measure,
        travelled: total,
        inbetweens,
        start_ratio,
        end_ratio,
        start_pace: pace(start_ratio),
        end_pace: pace(end_ratio),
    }
}

fn pace(ratio: f32) -> Pace {
    if ratio < SLOW_RATIO {
        Pace::Slow
    } else if ratio > 1.0 / SLOW_RATIO {
        Pace::Fast
    } else {
        Pace::Even
    }
}

/// The tangents of a CUBICSPLINE translation, rotation or scale track; `None` otherwise.
fn cubic_tangents(track: &super::Track) -> Option<TrackTangents> {
    if track.interpolation != Interpolation::CubicSpline {
        return None;
    }
    let n = track.times.len();
    let (inputs, outputs): (Vec<Vec<f32>>, Vec<Vec<f32>>) = match &track.keys {
        Keys::Vec3(k) => (0..n).map(|i| (k[3 * i].to_array().to_vec(), k[3 * i + 2].to_array().to_vec())).unzip(),
        Keys::Quat(k) => (0..n).map(|i| (k[3 * i].to_array().to_vec(), k[3 * i + 2].to_array().to_vec())).unzip(),
        Keys::Scalars { .. } => return None,
    };
    let factor = if track.property == Property::Rotation { 2.0 } else { 1.0 };
    let rate = |v: &Vec<f32>| factor * v.iter().map(|x| x * x).sum::<f32>().sqrt();
    let in_rates = inputs.iter().map(rate).collect();
    let out_rates = outputs.iter().map(rate).collect();
    Some(TrackTangents { property: track.property, times: track.times.clone(), inputs, outputs, in_rates, out_rates })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::anim::Track;
    use crate::scene::Node;

    /// A parent at (1, 2, 0), turned 90° about Z and scaled by 2, with one child (node 1)
    /// that `tracks` animate.
    fn scene_with(tracks: Vec<Track>, duration: f32) -> (Scene, Clip) {
        let node = |name: &str, parent, rest| Node {
            name: name.into(),
            parent,
            children: Vec::new(),
            rest,
            rest_matrix: None,
            mesh: None,
            skin: None,
        };
        let parent = Transform {
            translation: Vec3::new(1.0, 2.0, 0.0),
            rotation: Quat::from_rotation_z(std::f32::consts::FRAC_PI_2),
            scale: Vec3::splat(2.0),
        };
        let mut nodes = vec![node("parent", None, parent), node("child", Some(0), Transform::IDENTITY)];
        nodes[0].children.push(1);
        let scene = Scene { name: "t".into(), nodes, roots: vec![0], order: vec![0, 1], ..Default::default() };
        (scene, Clip { name: "c".into(), duration, tracks })
    }

    fn translation(interpolation: Interpolation, keys: Vec<Vec3>) -> Track {
        Track { node: 1, property: Property::Translation, interpolation, times: vec![0.0, 1.0], keys: Keys::Vec3(keys) }
    }

    /// The child's world position for local x = `x` (f64): parent · (x, 0, 0) with the
    /// parent's 90° about Z taking +X to +Y, scale 2, then its translation.
    fn world_x(x: f64) -> [f64; 3] {
        [1.0, 2.0 + 2.0 * x, 0.0]
    }

    #[test]
    fn linear_translation_has_even_spacing_and_constant_speed() {
        let (scene, clip) = scene_with(vec![translation(Interpolation::Linear, vec![Vec3::ZERO, Vec3::X * 3.0])], 1.0);
        let s = spacing_chart(&scene, &clip, 1, 30.0, RotationBlend::Slerp).unwrap();
        assert_eq!(s.frames.len(), 31);
        for (k, (&t, p)) in s.frames.iter().zip(&s.positions).enumerate() {
            let want = world_x(3.0 * k as f64 / 30.0);
            let got = [p.x as f64, p.y as f64, p.z as f64];
            assert!((0..3).all(|i| (got[i] - want[i]).abs() < 1e-5), "frame {k} at {t}: {got:?} vs {want:?}");
        }
        // World speed: 3 units/s locally, scaled by 2 in the parent.
        for &(t, v) in &s.speed {
            assert!((v as f64 - 6.0).abs() < 1e-3, "speed {v} at {t}");
        }
        assert_eq!(s.keys, vec![0.0, 1.0]);
        let iv = &s.intervals[0];
        assert_eq!((iv.measure, iv.inbetweens.len()), (Measure::Distance, 29));
        assert!((iv.travelled as f64 - 6.0).abs() < 1e-4);
        for (k, &(_, f)) in iv.inbetweens.iter().enumerate() {
            let want = (k + 1) as f64 / 30.0;
            assert!((f as f64 - want).abs() < 1e-5, "in-between {k}: {f} vs {want}");
        }
        assert_eq!((iv.start_pace, iv.end_pace), (Pace::Even, Pace::Even));
        assert!(s.tangents.is_empty());
    }

    #[test]
    fn cubic_ease_bunches_spacing_at_both_keys() {
        // CUBICSPLINE (in, value, out) with zero tangents: p(s) = a + (b − a)·h(s).
        let keys = vec![Vec3::ZERO, Vec3::ZERO, Vec3::ZERO, Vec3::ZERO, Vec3::X * 3.0, Vec3::ZERO];
        let (scene, clip) = scene_with(vec![translation(Interpolation::CubicSpline, keys)], 1.0);
        let s = spacing_chart(&scene, &clip, 1, 30.0, RotationBlend::Slerp).unwrap();
        let h = |s: f64| 3.0 * s * s - 2.0 * s * s * s;
        let iv = &s.intervals[0];
        assert_eq!(iv.inbetweens.len(), 29);
        for (k, &(_, f)) in iv.inbetweens.iter().enumerate() {
            let want = h((k + 1) as f64 / 30.0);
            assert!((f as f64 - want).abs() < 1e-5, "in-between {k}: {f} vs h = {want}");
        }
        for (k, p) in s.positions.iter().enumerate() {
            let want = world_x(3.0 * h(k as f64 / 30.0));
            assert!((p.y as f64 - want[1]).abs() < 1e-5, "frame {k}: {p} vs {want:?}");
        }
        // First-quarter mean speed / mean = h(1/4)/(1/4) = 0.625: slow at both ends.
        assert!((iv.start_ratio as f64 - h(0.25) / 0.25).abs() < 1e-4, "{}", iv.start_ratio);
        assert!((iv.end_ratio as f64 - (1.0 - h(0.75)) / 0.25).abs() < 1e-4, "{}", iv.end_ratio);
        assert_eq!((iv.start_pace, iv.end_pace), (Pace::Slow, Pace::Slow));
        // The speed peaks mid-interval at 1.5× the mean (h'(½) = 1.5), world mean 6 units/s.
        let peak = s.speed.iter().map(|&(_, v)| v).fold(0.0f32, f32::max) as f64;
        assert!((peak - 9.0).abs() < 0.02, "peak speed {peak}");
        assert_eq!(s.tangents.len(), 1);
        assert_eq!(s.tangents[0].in_rates, vec![0.0, 0.0]);
    }

    #[test]
    fn constant_rate_slerp_has_constant_angular_speed() {
        // Keys every second, 90° apart about Y: π/2 rad/s throughout, also across the key.
        let qs = (0..3).map(|k| Quat::from_rotation_y(std::f32::consts::FRAC_PI_2 * k as f32)).collect();
        let track = Track {
            node: 1,
            property: Property::Rotation,
            interpolation: Interpolation::Linear,
            times: vec![0.0, 1.0, 2.0],
            keys: Keys::Quat(qs),
        };
        let (scene, clip) = scene_with(vec![track], 2.0);
        let s = spacing_chart(&scene, &clip, 1, 24.0, RotationBlend::Slerp).unwrap();
        assert_eq!(s.frames.len(), 49);
        let want = std::f64::consts::FRAC_PI_2;
        for &(t, w) in &s.angular_speed {
            assert!((w as f64 - want).abs() < 2e-3 * want, "angular speed {w} at {t}");
        }
        // The position does not move: the ruler measures the angle, evenly.
        for iv in &s.intervals {
            assert_eq!(iv.measure, Measure::Angle);
            assert!((iv.travelled as f64 - want).abs() < 1e-4, "{}", iv.travelled);
            for (k, &(_, f)) in iv.inbetweens.iter().enumerate() {
                assert!((f as f64 - (k + 1) as f64 / 24.0).abs() < 1e-4, "{k}: {f}");
            }
        }
        // nlerp over the same keys is not constant: faster in the middle of each interval.
        let n = spacing_chart(&scene, &clip, 1, 24.0, RotationBlend::Nlerp).unwrap();
        let (lo, hi) = n.angular_speed.iter().fold((f32::MAX, 0.0f32), |(a, b), &(_, w)| (a.min(w), b.max(w)));
        assert!(hi / lo > 1.1, "nlerp {lo} … {hi}");
    }

    #[test]
    fn bad_requests_are_errors_that_name_the_problem() {
        let (scene, clip) = scene_with(vec![translation(Interpolation::Linear, vec![Vec3::ZERO, Vec3::X])], 1.0);
        let e = spacing_chart(&scene, &clip, 0, 30.0, RotationBlend::Slerp).unwrap_err();
        assert_eq!(e.to_string(), "clip \"c\" has no translation, rotation or scale track for node \"parent\"");
        for fps in [0.0, -1.0, f32::NAN, 5000.0] {
            assert!(matches!(spacing_chart(&scene, &clip, 1, fps, RotationBlend::Slerp), Err(SpacingError::BadFps(_))));
        }
        assert_eq!(spacing_chart(&scene, &clip, 7, 30.0, RotationBlend::Slerp), Err(SpacingError::NoNode(7, 2)));
        let long = Clip { duration: 1e7, ..clip };
        assert!(matches!(
            spacing_chart(&scene, &long, 1, 30.0, RotationBlend::Slerp),
            Err(SpacingError::TooManyFrames { .. })
        ));
    }
}
