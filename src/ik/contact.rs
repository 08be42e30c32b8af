//! When a foot is on the ground: contact phases found from the foot's world-space speed over
//! a clip sampled at a fixed step from its start.
//!
//! A foot's speed is the slower of its ankle and its toe (a heel strike keeps the ankle still,
//! a push-off the toe), by central differences. A contact begins where that speed falls below
//! `speed_on` while the ankle is low (within `height_max` of its lowest point over the clip),
//! and lasts until the speed rises above `speed_off` or the ankle rises past 1.5 × `height_max`
//! (the gap between the two thresholds is the hysteresis: noise around one threshold does not
//! flicker the contact). Phases shorter than `min_phase` are dropped. Speeds and heights are in
//! leg lengths (per second), so the same settings fit a character of any size.
//!
//! A file may instead carry the contacts itself ([`from_track`]): a per-clip track that is 1
//! while the foot is planted.

use glam::Vec3;

/// Detection thresholds (speeds in leg lengths per second, heights in leg lengths, times in
/// seconds).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactSettings {
    /// The sampling step of the analysis, seconds.
    pub step: f32,
    pub speed_on: f32,
    pub speed_off: f32,
    pub height_max: f32,
    pub min_phase: f32,
    /// How long the lock blends in before a contact and out after it, seconds (shortened
    /// where two contacts are closer than twice this, or near the clip's ends).
    pub blend: f32,
}

impl Default for ContactSettings {
    fn default() -> Self {
        Self { step: 1.0 / 120.0, speed_on: 0.5, speed_off: 1.0, height_max: 0.1, min_phase: 0.05, blend: 0.12 }
    }
}

impl ContactSettings {
    /// Checks that every setting is finite and positive, and `speed_off ≥ speed_on`.
    pub fn validate(&self) -> Result<(), String> {
        let all = [
            ("step", self.step),
            ("speed_on", self.speed_on),
            ("speed_off", self.speed_off),
            ("height_max", self.height_max),
            ("min_phase", self.min_phase),
            ("blend", self.blend),
        ];
        if let Some((name, v)) = all.iter().find(|(_, v)| !(v.is_finite() && *v > 0.0)) {
            return Err(format!("contact setting {name} = {v} must be a positive number"));
        }
        if self.speed_off < self.speed_on {
            return Err(format!("contact speed_off {} is below speed_on {}", self.speed_off, self.speed_on));
        }
        Ok(())
    }
}

/// One contact: the foot is planted from `start` to `end` (clip seconds, both sample times).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Phase {
    pub start: f32,
    pub end: f32,
}

/// The speed of a sampled path at every sample (central differences; one-sided at the ends).
pub fn speeds(times: &[f32], path: &[Vec3]) -> Vec<f32> {
    let n = path.len().min(times.len());
    (0..n)
        .map(|i| {
            let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
            let dt = times[b] - times[a];
            if dt > 0.0 { (path[b] - path[a]).length() / dt } else { 0.0 }
        })
        .collect()
}

/// The contact phases of one foot from its ankle and toe paths sampled at `times` (world
/// space), for a leg of length `leg` (world units).
pub fn detect(times: &[f32], ankle: &[Vec3], toe: &[Vec3], leg: f32, s: &ContactSettings) -> Vec<Phase> {
    let n = times.len().min(ankle.len()).min(toe.len());
    if n < 2 || leg <= 0.0 {
        return Vec::new();
    }
    let (va, vt) = (speeds(times, ankle), speeds(times, toe));
    let lowest = ankle[..n].iter().map(|p| p.y).fold(f32::INFINITY, f32::min);
    let mut phases = Vec::new();
    let mut open: Option<usize> = None;
    for i in 0..n {
        let speed = va[i].min(vt[i]) / leg;
        let height = (ankle[i].y - lowest) / leg;
        match open {
            None if speed < s.speed_on && height < s.height_max => open = Some(i),
            Some(first) if speed > s.speed_off || height > 1.5 * s.height_max => {
                phases.push(Phase { start: times[first], end: times[i - 1] });
                open = None;
            }
            _ => {}
        }
    }
    if let Some(first) = open {
        phases.push(Phase { start: times[first], end: times[n - 1] });
    }
    phases.retain(|p| p.end - p.start >= s.min_phase);
    phases
}

/// The contact phases of a per-clip contact track sampled at `times`: planted while the value
/// is at least 0.5 (a flag the file animates), phases shorter than `min_phase` dropped.
pub fn from_track(times: &[f32], values: &[f32], min_phase: f32) -> Vec<Phase> {
    let n = times.len().min(values.len());
    let mut phases = Vec::new();
    let mut open: Option<usize> = None;
    for i in 0..n {
        match (open, values[i] >= 0.5) {
            (None, true) => open = Some(i),
            (Some(first), false) => {
                phases.push(Phase { start: times[first], end: times[i - 1] });
                open = None;
            }
            _ => {}
        }
    }
    if let Some(first) = open {
        phases.push(Phase { start: times[first], end: times[n - 1] });
    }
    phases.retain(|p| p.end - p.start >= min_phase);
    phases
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_foot_that_stops_low_is_in_contact_and_noise_does_not_flicker() {
        // 1 m leg; the foot moves at 2 m/s, nearly stops from 0.4 s to 0.6 s (in blocks of
        // 0.2 and 0.7 m/s: across the on-threshold, under the off one), then moves again.
        let times: Vec<f32> = (0..=100).map(|i| i as f32 / 100.0).collect();
        let mut x = 0.0f32;
        let mut path = Vec::new();
        for (i, &t) in times.iter().enumerate() {
            let v = if (0.4..=0.6).contains(&t) { 0.2 + 0.5 * ((i / 3) % 2) as f32 } else { 2.0 };
            path.push(Vec3::new(x, 0.0, 0.0));
            x += v * 0.01;
        }
        let s = ContactSettings::default();
        let phases = detect(&times, &path, &path, 1.0, &s);
        assert_eq!(phases.len(), 1, "{phases:?}");
        assert!((phases[0].start - 0.4).abs() < 0.03 && (phases[0].end - 0.6).abs() < 0.03, "{phases:?}");
        // Raised high, the same stop is no contact.
        let high: Vec<Vec3> = path.iter().zip(&times).map(|(p, &t)| *p + Vec3::Y * t.min(0.45)).collect();
        assert!(detect(&times, &high, &high, 1.0, &s).is_empty());
    }
}
