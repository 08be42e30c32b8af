//! What the timeline controls: which clip plays, where, how fast, and the rotation blend.
//! Plain data; the timeline panel edits it and [`crate::model::Model::pose_at`] reads it.

use crate::anim::blend::{Crossfade, Layer};
use crate::anim::sample::{RotationBlend, clip_time};

/// Seconds per "frame" for the step buttons (and the benchmark's tick).
pub const FRAME_STEP: f32 = 1.0 / 60.0;
pub const MIN_SPEED: f32 = -2.0;
pub const MAX_SPEED: f32 = 4.0;

#[derive(Clone, Debug, PartialEq)]
pub struct Playback {
    /// Index into `Scene::clips`; None shows the rest pose.
    pub clip: Option<usize>,
    /// Clip time in seconds, within `[0, duration]`.
    pub time: f32,
    pub playing: bool,
    pub looping: bool,
    /// Playback rate; negative plays in reverse.
    pub speed: f32,
    /// Teaching switch for LINEAR rotation tracks (slerp, nlerp, lerp, squad, matrix and Euler
    /// lerp; see [`RotationBlend`]). `sinew render`/`export` take it as `--rotation-blend`.
    pub blend: RotationBlend,
    /// A fade from the previous clip into `clip`, while it lasts.
    pub crossfade: Option<Crossfade>,
    /// Extra clip layers blended over the current clip: (clip, weight 0…1). The current clip
    /// keeps 1 − their sum (never below 0; above 1 the layers are scaled down).
    pub layers: Vec<(usize, f32)>,
    /// Time warping: every layer plays at the same phase of its own length as the current clip
    /// (a walk and a run stay in step), instead of the same seconds.
    pub sync_layers: bool,
    /// How long a crossfade started from the timeline takes (seconds).
    pub fade_seconds: f32,
}

impl Default for Playback {
    fn default() -> Self {
        Self {
            clip: None,
            time: 0.0,
            playing: true,
            looping: true,
            speed: 1.0,
            blend: RotationBlend::Slerp,
            crossfade: None,
            layers: Vec::new(),
            sync_layers: true,
            fade_seconds: 0.5,
        }
    }
}

impl Playback {
    /// Playback of the first clip (if any), from its start.
    pub fn for_clip_count(clips: usize) -> Self {
        Self { clip: (clips > 0).then_some(0), ..Self::default() }
    }

    /// Advances by `dt` wall seconds. Looping wraps both ways; otherwise playback stops at
    /// the end it runs into.
    pub fn advance(&mut self, dt: f32, duration: f32) {
        if !self.playing || self.clip.is_none() {
            return;
        }
        self.move_by(dt * self.speed, duration, true);
    }

    /// Moves `frames` frames (negative: back), pausing playback as editors do.
    pub fn step(&mut self, frames: i32, duration: f32) {
        self.playing = false;
        self.move_by(frames as f32 * FRAME_STEP, duration, false);
    }

    fn move_by(&mut self, delta: f32, duration: f32, stop_at_ends: bool) {
        if duration.is_nan() || duration <= 0.0 {
            self.time = 0.0;
            return;
        }
        let t = self.time + delta;
        if self.looping {
            self.time = t.rem_euclid(duration);
            if self.time >= duration {
                self.time = 0.0;
            }
        } else {
            self.time = t.clamp(0.0, duration);
            if stop_at_ends && (t >= duration || t <= 0.0) && delta != 0.0 {
                self.playing = false;
            }
        }
    }

    /// Starts a crossfade from the current clip (at its current time) to `to`, from `to`'s
    /// start, over `duration` seconds of playback.
    pub fn crossfade_to(&mut self, to: usize, duration: f32) {
        if let Some(from) = self.clip {
            self.crossfade = Some(Crossfade { from, from_time: self.time, duration: duration.max(0.0), elapsed: 0.0 });
        }
        self.clip = Some(to);
        self.time = 0.0;
    }

    /// Advances a running crossfade by `dt` wall seconds (while playing); its outgoing clip,
    /// `from_duration` long, keeps playing. The fade ends when its weight reaches 1.
    pub fn advance_crossfade(&mut self, dt: f32, from_duration: f32) {
        let Some(f) = &mut self.crossfade else { return };
        if !self.playing {
            return;
        }
        f.elapsed += dt * self.speed.abs();
        f.from_time = clip_time(f.from_time + dt * self.speed, from_duration, self.looping);
        if f.done() {
            self.crossfade = None;
        }
    }

    /// The weighted clip layers of the current frame (`durations`: every clip's length): the
    /// current clip, the outgoing clip of a crossfade, and the extra layers.
    pub fn frame_layers(&self, durations: &[f32]) -> Vec<Layer> {
        let Some(clip) = self.clip else { return Vec::new() };
        let extra: f32 = self.layers.iter().map(|&(_, w)| w.max(0.0)).sum();
        let main = (1.0 - extra).max(0.0);
        let fade = self.crossfade.map_or(1.0, |f| f.weight());
        let mut out = vec![Layer { clip, time: self.time, weight: main * fade }];
        if let Some(f) = self.crossfade {
            out.push(Layer { clip: f.from, time: f.from_time, weight: main * (1.0 - fade) });
        }
        let duration = durations.get(clip).copied().unwrap_or(0.0);
        for &(c, w) in &self.layers {
            let d = durations.get(c).copied().unwrap_or(0.0);
            let time = if self.sync_layers && duration > 0.0 {
                self.time / duration * d
            } else {
                clip_time(self.time, d, self.looping)
            };
            out.push(Layer { clip: c, time, weight: w.max(0.0) });
        }
        out
    }

    /// Play/pause; playing a clamped clip from its end starts it over.
    pub fn toggle(&mut self, duration: f32) {
        self.playing = !self.playing;
        if self.playing && !self.looping {
            if self.speed >= 0.0 && self.time >= duration {
                self.time = 0.0;
            } else if self.speed < 0.0 && self.time <= 0.0 {
                self.time = duration;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn looping_wraps_forward_and_in_reverse() {
        let mut p = Playback { clip: Some(0), ..Default::default() };
        p.advance(2.5, 2.0);
        assert!((p.time - 0.5).abs() < 1e-6);
        p.speed = -1.0;
        p.advance(1.0, 2.0);
        assert!((p.time - 1.5).abs() < 1e-6, "{}", p.time);
        assert!(p.playing);
    }

    #[test]
    fn clamping_stops_at_the_end_and_restarts_on_play() {
        let mut p = Playback { clip: Some(0), looping: false, ..Default::default() };
        p.advance(3.0, 2.0);
        assert_eq!((p.time, p.playing), (2.0, false));
        p.toggle(2.0);
        assert_eq!((p.time, p.playing), (0.0, true));
        p.speed = -2.0;
        p.time = 0.5;
        p.advance(1.0, 2.0);
        assert_eq!((p.time, p.playing), (0.0, false));
    }

    #[test]
    fn a_crossfade_weighs_in_the_new_clip_and_ends() {
        let mut p = Playback { clip: Some(0), time: 0.4, ..Default::default() };
        p.crossfade_to(1, 0.5);
        let layers = p.frame_layers(&[1.0, 2.0]);
        assert_eq!((layers[0].clip, layers[0].weight), (1, 0.0));
        assert_eq!((layers[1].clip, layers[1].time, layers[1].weight), (0, 0.4, 1.0));
        p.advance(0.25, 2.0);
        p.advance_crossfade(0.25, 1.0);
        let layers = p.frame_layers(&[1.0, 2.0]);
        assert!((layers[0].weight - 0.5).abs() < 1e-6 && (layers[1].time - 0.65).abs() < 1e-6, "{layers:?}");
        p.advance_crossfade(0.3, 1.0);
        assert!(p.crossfade.is_none());
        assert_eq!(p.frame_layers(&[1.0, 2.0]).len(), 1);
    }

    #[test]
    fn synced_layers_play_at_the_same_phase() {
        let p = Playback { clip: Some(0), time: 0.5, layers: vec![(1, 0.25)], ..Default::default() };
        let layers = p.frame_layers(&[1.0, 3.0]);
        assert_eq!((layers[0].weight, layers[1].weight, layers[1].time), (0.75, 0.25, 1.5));
        let unsynced = Playback { sync_layers: false, ..p }.frame_layers(&[1.0, 3.0]);
        assert_eq!(unsynced[1].time, 0.5);
    }

    #[test]
    fn step_moves_one_frame_and_pauses() {
        let mut p = Playback { clip: Some(0), looping: false, ..Default::default() };
        p.step(1, 2.0);
        assert!((p.time - FRAME_STEP).abs() < 1e-7 && !p.playing);
        p.step(-5, 2.0);
        assert_eq!(p.time, 0.0);
    }
}
