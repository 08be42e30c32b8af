//! Onion-skin ghosts: the character at frames before and after the current one (or at each
//! key), fading with their distance in time — the spacing of the in-betweens, seen on the
//! whole body.

use crate::anim::Clip;
use crate::scene::Scene;

/// Which ghosts to draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GhostSpec {
    /// Ghosts on each side of the current frame (0: none).
    pub count: usize,
    /// Frames between ghosts.
    pub step_frames: u32,
    pub fps: f32,
    /// One ghost at every key of the clip instead of `count` around the current time.
    pub at_keys: bool,
}

impl Default for GhostSpec {
    fn default() -> Self {
        Self { count: 0, step_frames: 2, fps: 30.0, at_keys: false }
    }
}

/// Before the current frame: cool; after it: warm.
const BEFORE: [f32; 3] = [0.35, 0.6, 1.0];
const AFTER: [f32; 3] = [1.0, 0.55, 0.3];
/// The nearest ghost's opacity; the farthest fades towards a fifth of it.
const NEAREST_ALPHA: f32 = 0.45;

/// One ghost: its clip time and its tint (linear RGB, alpha the opacity).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ghost {
    pub time: f32,
    pub tint: [f32; 4],
}

/// The ghosts around `time` in a clip of `duration` (times outside it are clamped away when
/// `looping` is off, wrapped when on), the farthest first so nearer ghosts blend over them.
pub fn ghosts(spec: &GhostSpec, scene: &Scene, clip: Option<&Clip>, time: f32, looping: bool) -> Vec<Ghost> {
    let duration = clip.map_or(0.0, |c| c.duration);
    if spec.at_keys {
        return key_ghosts(scene, clip, time, duration);
    }
    let n = spec.count;
    let step = spec.step_frames.max(1) as f32 / spec.fps.max(1e-3);
    let mut out = Vec::with_capacity(2 * n);
    for k in (1..=n).rev() {
        let fade = fade(k, n);
        for (sign, color) in [(-1.0, BEFORE), (1.0, AFTER)] {
            let t = time + sign * k as f32 * step;
            let t = if looping && duration > 0.0 { t.rem_euclid(duration) } else { t };
            if (0.0..=duration).contains(&t) {
                out.push(Ghost { time: t, tint: [color[0], color[1], color[2], NEAREST_ALPHA * fade] });
            }
        }
    }
    out
}

/// The opacity share of the `k`-th ghost of `n`: 1 for the nearest, falling linearly to 0.2.
pub fn fade(k: usize, n: usize) -> f32 {
    if n <= 1 { 1.0 } else { 1.0 - 0.8 * (k - 1) as f32 / (n - 1) as f32 }
}

/// A ghost at every key time of the clip (any track), tinted by whether it is before or
/// after `time`, fading with distance in time over the clip.
fn key_ghosts(_scene: &Scene, clip: Option<&Clip>, time: f32, duration: f32) -> Vec<Ghost> {
    let Some(clip) = clip else { return Vec::new() };
    let mut keys: Vec<f32> = clip.tracks.iter().flat_map(|t| t.times.iter().copied()).collect();
    keys.sort_by(f32::total_cmp);
    keys.dedup_by(|a, b| (*a - *b).abs() < 1e-4);
    let span = duration.max(1e-3);
    let mut out: Vec<Ghost> = keys
        .into_iter()
        .filter(|&t| (t - time).abs() > 1e-4)
        .map(|t| {
            let color = if t < time { BEFORE } else { AFTER };
            let fade = 1.0 - 0.8 * ((t - time).abs() / span).min(1.0);
            Ghost { time: t, tint: [color[0], color[1], color[2], NEAREST_ALPHA * fade] }
        })
        .collect();
    // Farthest first.
    out.sort_by(|a, b| (b.time - time).abs().total_cmp(&(a.time - time).abs()));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn clip(duration: f32) -> Clip {
        Clip { name: "c".into(), duration, tracks: Vec::new() }
    }

    #[test]
    fn ghosts_sit_step_frames_apart_on_both_sides_farthest_first_and_fade() {
        let scene = Scene::default();
        let spec = GhostSpec { count: 3, step_frames: 2, fps: 30.0, at_keys: false };
        let g = ghosts(&spec, &scene, Some(&clip(2.0)), 1.0, false);
        assert_eq!(g.len(), 6);
        let step = 2.0 / 30.0;
        // Farthest pair first: 1 ∓ 3 steps, then 2, then 1.
        for (i, k) in [3.0f32, 3.0, 2.0, 2.0, 1.0, 1.0].iter().enumerate() {
            let expect = if i % 2 == 0 { 1.0 - k * step } else { 1.0 + k * step };
            assert!((g[i].time - expect).abs() < 1e-6, "ghost {i}: {} vs {expect}", g[i].time);
        }
        assert!(g[0].tint[3] < g[4].tint[3], "the farthest ghost must be the faintest");
        assert!((g[4].tint[3] - NEAREST_ALPHA).abs() < 1e-6);
        // Near the start without looping the earlier ghosts fall off the clip; with looping
        // they wrap to its end.
        assert_eq!(ghosts(&spec, &scene, Some(&clip(2.0)), 0.05, false).len(), 3);
        let wrapped = ghosts(&spec, &scene, Some(&clip(2.0)), 0.05, true);
        assert_eq!(wrapped.len(), 6);
        assert!(wrapped.iter().any(|g| g.time > 1.7));
    }
}
