//! The spring bones in the viewer: one step of the frame pipeline, after the character is
//! posed (sampling, blending) and before its palettes are used.
//!
//! The springs run on a clock of their own that only moves forward: the clip's time moves
//! it by what the timeline advanced (a loop's wrap counts as going on, not back), so a
//! looping clip does not reset its springs at every loop; a jump (scrubbing, another clip)
//! resets them. Each internal step is posed at its own clip time, so the motion is the same
//! at any frame rate (`spring::clock`).

use crate::anim::sample::clip_time;
use crate::playback::Playback;
use crate::scene::Scene;
use crate::spring::{SpringClock, SpringRig, SpringState};

use crate::instance::Instance;
use crate::model::Model;

/// The model's springs and one character's state of them.
#[derive(Clone, Debug, Default)]
pub struct SpringRun {
    /// None: the model has no springs (or the job refused them, `error` says why).
    pub rig: Option<SpringRig>,
    pub error: Option<String>,
    state: SpringState,
    clock: Option<SpringClock>,
    /// The springs' own forward clock (seconds), and the clip and clip time it last saw.
    forward: f64,
    last: Option<(Option<usize>, f32)>,
}

impl SpringRun {
    pub fn new(scene: &Scene) -> Self {
        if scene.springs.is_empty() {
            return Self::default();
        }
        match SpringRig::new(scene) {
            Ok(rig) => Self { state: rig.state(), rig: Some(rig), ..Self::default() },
            Err(e) => Self { error: Some(e.to_string()), ..Self::default() },
        }
    }

    /// Spring joints of the model (0 when it has none).
    pub fn joint_count(&self) -> usize {
        self.rig.as_ref().map_or(0, |r| r.joint_nodes().len())
    }
}

/// How far the springs' clock moves for a frame at `clip`/`time` after `last`, or None
/// for a jump.
fn moved(last: &mut Option<(Option<usize>, f32)>, playback: &Playback, duration: f32) -> Option<f64> {
    let now = (playback.clip, playback.time);
    let last = last.replace(now)?;
    if last.0 != now.0 {
        return None;
    }
    let mut d = (now.1 - last.1) as f64;
    // A wrap of a looping clip (forward or, playing in reverse, backward) goes on.
    if playback.looping && duration > 0.0 && d.abs() > duration as f64 * 0.5 {
        d -= d.signum() * duration as f64;
    }
    (d >= 0.0).then_some(d)
}

/// Step 2b: the springs on the posed character (`instance` of `model`, posed by the
/// timeline `playback` whose clip lasts `duration`), when the panel's switch `on` is set.
pub fn step(
    on: bool,
    playback: &Playback,
    duration: f32,
    model: &Model,
    instance: &mut Instance,
    springs: &mut SpringRun,
) {
    if !on {
        springs.last = None;
        return;
    }
    let SpringRun { rig, state: spring_state, clock, forward, last, .. } = springs;
    let Some(rig) = rig.as_ref() else { return };
    let scene = &model.scene;
    let moved = moved(last, playback, duration);
    let clock = clock.get_or_insert_with(|| SpringClock::new(crate::spring::DEFAULT_STEP));
    match moved {
        Some(d) => *forward += d,
        None => {
            clock.restart();
            *forward = 0.0;
        }
    }
    let plan = clock.plan(playback.clip, *forward);
    if plan.reset_at.is_some() {
        instance.reset_springs(scene, rig, spring_state);
        return;
    }
    // Crossfades and layers: every step on the frame's pose (the single clip is posed at
    // each step's own time).
    let single = playback.crossfade.is_none() && playback.layers.is_empty();
    let frame_time = playback.time;
    for &t in &plan.steps {
        if single {
            let back = (*forward - t) as f32;
            let at = clip_time(frame_time - back, duration, playback.looping);
            instance.pose_at(scene, playback.clip, at, playback.blend);
        }
        instance.step_springs(scene, rig, spring_state, plan.step);
    }
    if single && !plan.steps.is_empty() {
        instance.pose_at(scene, playback.clip, frame_time, playback.blend);
    }
    instance.hold_springs(scene, rig, spring_state);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::viewer::shown::Shown;

    fn vrm() -> Shown {
        let bytes = crate::assets::character::character_vrm();
        Shown::new(Model::from_scene(crate::scene::import_slice(&bytes, "sinew.vrm", None).unwrap()))
    }

    /// The spring joints' world positions after playing `swing` for `seconds` at `fps`.
    fn play(shown: &mut Shown, fps: f32, seconds: f32, on: bool) -> Vec<glam::Vec3> {
        let clip = shown.model.scene.clips.iter().position(|c| c.name == "swing").unwrap();
        let mut playback = Playback { clip: Some(clip), playing: true, ..Playback::default() };
        let duration = shown.clip_duration(&playback);
        for f in 0..=(seconds * fps).round() as usize {
            if f > 0 {
                playback.advance(1.0 / fps, duration);
            }
            shown.instance.pose_at(&shown.model.scene, playback.clip, playback.time, playback.blend);
            let Shown { model, instance, springs, .. } = &mut *shown;
            step(on, &playback, duration, model, instance, springs);
        }
        let nodes = shown.springs.rig.as_ref().unwrap().joint_nodes();
        nodes.iter().map(|&n| shown.instance.globals[n].w_axis.truncate()).collect()
    }

    #[test]
    fn the_viewer_springs_do_not_depend_on_the_frame_rate_and_go_on_through_a_loop() {
        let mut shown = vrm();
        let len = shown.springs.rig.as_ref().unwrap().chain_lengths()[0];
        // 7 s: past the 5 s clip's loop, which must not reset the springs.
        let base = play(&mut shown, 60.0, 7.0, true);
        assert_eq!(shown.springs.state.resets, 1, "the springs reset at the loop");
        for fps in [30.0, 144.0] {
            let other = play(&mut vrm(), fps, 7.0, true);
            let worst = base.iter().zip(&other).map(|(a, b)| a.distance(*b)).fold(0.0, f32::max) / len;
            assert!(worst < 1e-4, "{fps} FPS is {worst:.2e} of the chain length off 60 FPS");
        }
        let off = play(&mut vrm(), 60.0, 7.0, false);
        let moved = base.iter().zip(&off).map(|(a, b)| a.distance(*b)).fold(0.0, f32::max);
        assert!(moved > 0.02, "the springs moved the joints by only {moved} m");
    }
}
