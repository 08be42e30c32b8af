//! Seeing motion as an animator does: a joint's path over time with its spacing (motion
//! trails, [`trail`]) and the character at neighbouring frames (onion-skin ghosts,
//! [`ghosts`]). Plain data in and out; whatever poses the character (clip, blend layers,
//! crossfades) is given as a function of time, so both follow it.

pub mod ghosts;
pub mod trail;

use crate::instance::Instance;

/// Poses an instance at a clip time: how trails and ghosts ask for the character at times
/// other than the current one.
pub trait PoseAt {
    fn pose_at(&mut self, time: f32, instance: &mut Instance);
}

impl<F: FnMut(f32, &mut Instance)> PoseAt for F {
    fn pose_at(&mut self, time: f32, instance: &mut Instance) {
        self(time, instance)
    }
}

/// The frames' times, `1 / fps` apart, in `[start, end]` (both ends included when they fall
/// on a frame; `end` itself always, so a clip's last pose is on the path).
pub fn frame_times(start: f32, end: f32, fps: f32, out: &mut Vec<f32>) {
    out.clear();
    if !(start.is_finite() && end.is_finite() && fps > 0.0) || end < start {
        return;
    }
    let first = (start * fps - 1e-4).ceil() as i64;
    let last = (end * fps + 1e-4).floor() as i64;
    // A bounded count: a one-hour window at 240 fps is under a million frames.
    let count = (last - first + 1).clamp(0, 1 << 20);
    out.extend((0..count).map(|k| (first + k) as f32 / fps));
    if out.last().is_none_or(|&t| (t - end).abs() > 1e-4) {
        out.push(end);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_times_are_a_frame_apart_and_end_on_the_end() {
        let mut t = Vec::new();
        frame_times(0.0, 1.0, 30.0, &mut t);
        assert_eq!(t.len(), 31);
        assert!((t[1] - 1.0 / 30.0).abs() < 1e-6 && (t[30] - 1.0).abs() < 1e-6);
        frame_times(0.5, 0.61, 10.0, &mut t);
        assert_eq!(t, vec![0.5, 0.6, 0.61]);
        frame_times(1.0, 0.0, 30.0, &mut t);
        assert!(t.is_empty());
        frame_times(0.0, f32::NAN, 30.0, &mut t);
        assert!(t.is_empty());
    }
}
