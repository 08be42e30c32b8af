//! What the timeline controls: which clip plays, where, how fast, and the rotation blend.
//! Plain data; the timeline panel edits it and [`crate::model::Model::pose_at`] reads it.

use crate::anim::sample::RotationBlend;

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
    /// Teaching switch for LINEAR rotation tracks; export and tests always use slerp.
    pub blend: RotationBlend,
}

impl Default for Playback {
    fn default() -> Self {
        Self { clip: None, time: 0.0, playing: true, looping: true, speed: 1.0, blend: RotationBlend::Slerp }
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
    fn step_moves_one_frame_and_pauses() {
        let mut p = Playback { clip: Some(0), looping: false, ..Default::default() };
        p.step(1, 2.0);
        assert!((p.time - FRAME_STEP).abs() < 1e-7 && !p.playing);
        p.step(-5, 2.0);
        assert_eq!(p.time, 0.0);
    }
}
