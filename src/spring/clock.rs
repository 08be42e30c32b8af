//! The fixed internal step: when to reset the springs and which step times to run, so the
//! motion does not depend on the frame rate.
//!
//! Steps fall at `start + k·step` for k = 1, 2, … after the last reset at `start`; a frame at
//! time `t` runs every step up to `t` and carries the remainder (`t` − the last step) to the
//! next frame. Changing the clip, moving the time backwards, or a changed step resets. Each
//! step is posed at its own time by the caller, so a frame of 1/30 s and two of 1/60 s run
//! the same steps on the same poses.

/// What a frame must do, in order: reset at `reset_at` (posed at that time), then one step
/// of `step` seconds posed at each time of `steps`.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    pub reset_at: Option<f64>,
    pub steps: Vec<f64>,
    pub step: f64,
}

/// The step clock of one character's springs.
#[derive(Clone, Debug, PartialEq)]
pub struct SpringClock {
    /// Seconds per internal step (> 0; f64 so that 1/120 is 1/120 to the last step count).
    pub step: f64,
    /// The clip and the time of the last reset, and the step it ran at.
    last: Option<(Option<usize>, f64, f64)>,
    done: u64,
    at: f64,
}

/// The most steps one frame runs (10 s at 1/120 s) before it resets instead: a long jump
/// forward is not worth simulating in the viewer (headless runs start from 0 anyway).
pub const MAX_STEPS_PER_FRAME: u64 = 1200;

/// How close (in steps) a frame's time must come to a step for the step to be due.
const SNAP: f64 = 1e-3;

impl SpringClock {
    pub fn new(step: f64) -> Self {
        Self { step, last: None, done: 0, at: 0.0 }
    }

    /// Starts again: the next frame resets.
    pub fn restart(&mut self) {
        self.last = None;
    }

    /// The plan for a frame of `clip` at `time` (seconds; the clip's time or any monotonic
    /// clock). `time` is kept as f64 so long sessions keep their step times exact.
    pub fn plan(&mut self, clip: Option<usize>, time: f64) -> Plan {
        let step = self.step;
        let reset = match self.last {
            None => true,
            Some((c, _, s)) => c != clip || time < self.at || s != self.step,
        };
        if reset || step.is_nan() || step <= 0.0 {
            self.last = Some((clip, time, self.step));
            (self.done, self.at) = (0, time);
            return Plan { reset_at: Some(time), steps: Vec::new(), step: self.step };
        }
        let (_, start, _) = self.last.expect("set above");
        // The steps due by `time`, counted from the reset so no rounding accumulates; a step
        // within a thousandth of a step of `time` is due (a frame time summed in f32 lands
        // a little before or after the step it means).
        let due = ((time - start) / step + SNAP).floor().max(0.0) as u64;
        if due.saturating_sub(self.done) > MAX_STEPS_PER_FRAME {
            self.last = Some((clip, time, self.step));
            (self.done, self.at) = (0, time);
            return Plan { reset_at: Some(time), steps: Vec::new(), step: self.step };
        }
        let steps = (self.done + 1..=due).map(|k| start + k as f64 * step).collect();
        self.done = due.max(self.done);
        self.at = time;
        Plan { reset_at: None, steps, step: self.step }
    }

    /// The plan of a headless run: reset at 0, then every step up to `time`.
    pub fn from_zero(step: f64, time: f64) -> Plan {
        let mut c = Self::new(step);
        let mut p = c.plan(None, 0.0);
        p.steps = c.plan(None, time.max(0.0)).steps;
        p
    }

    /// Seconds since the last step that the next frame carries.
    pub fn carried(&self) -> f64 {
        match self.last {
            Some((_, start, _)) => self.at - (start + self.done as f64 * self.step),
            None => 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_fall_on_the_same_times_at_any_frame_rate() {
        let step = 1.0 / 120.0;
        let all = |fps: f64| {
            let mut c = SpringClock::new(step);
            let mut times = Vec::new();
            let frames = (2.0 * fps).round() as u64;
            for f in 0..=frames {
                let p = c.plan(Some(0), f as f64 / fps);
                assert_eq!(p.reset_at.is_some(), f == 0);
                times.extend(p.steps);
            }
            times
        };
        let want: Vec<f64> = (1..=240).map(|k| k as f64 * step).collect();
        for fps in [30.0, 60.0, 144.0] {
            let got = all(fps);
            assert_eq!(got.len(), want.len(), "{fps} FPS");
            assert!(got.iter().zip(&want).all(|(a, b)| (a - b).abs() < 1e-12), "{fps} FPS");
        }
    }

    #[test]
    fn the_remainder_is_carried_and_resets_come_when_they_should() {
        let mut c = SpringClock::new(0.01);
        assert!(c.plan(Some(0), 1.0).reset_at == Some(1.0));
        let p = c.plan(Some(0), 1.025);
        assert_eq!(p.steps.len(), 2);
        assert!((c.carried() - 0.005).abs() < 1e-9, "{}", c.carried());
        assert_eq!(c.plan(Some(0), 1.03).steps.len(), 1);
        assert!(c.plan(Some(0), 1.02).reset_at.is_some(), "time backwards");
        assert!(c.plan(Some(1), 1.05).reset_at.is_some(), "another clip");
        c.step = 0.02;
        assert!(c.plan(Some(1), 1.10).reset_at.is_some(), "another step");
        assert!(c.plan(Some(1), 100.0).reset_at.is_some(), "a jump too far to simulate");
        let p = SpringClock::from_zero(0.25, 1.0);
        assert_eq!((p.reset_at, p.steps), (Some(0.0), vec![0.25, 0.5, 0.75, 1.0]));
    }
}
