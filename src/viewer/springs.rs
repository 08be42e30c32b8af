//! The spring bones in the viewer: one step of the frame pipeline, after the character is
//! posed (sampling, blending) and before its palettes are used.
//!
//! The springs run on a clock of their own that only moves forward: the clip's time moves
//! it by what the timeline advanced (a loop's wrap counts as going on, not back), so a
//! looping clip does not reset its springs at every loop; a jump (scrubbing, another clip)
//! resets them. Each internal step is posed at its own clip time, so the motion is the same
//! at any frame rate (`spring::clock`). The springs panel's scales and wind are applied to
//! a copy of the rig at each step (the scene is not edited), and its shake moves the
//! character's roots sideways at each step's time.
//!
//! The model's node constraints (`VRMC_node_constraint`) run here too, in the order `render`
//! and `export` use: on every sampled pose (the frame's, and each step's own) before the
//! springs step on it, so the springs follow constrained parents.

use glam::Vec3;

use crate::anim::sample::clip_time;
use crate::constraint::ConstraintRig;
use crate::instance::Instance;
use crate::playback::Playback;
use crate::scene::Scene;
use crate::spring::tune::Tuning;
use crate::spring::{SpringClock, SpringRig, SpringState};
use crate::ui::springs::SpringPanel;

/// How long a shake lasts (seconds of the springs' clock).
pub const SHAKE_SECONDS: f64 = 0.5;

/// The model's springs and one character's state of them.
#[derive(Clone, Debug, Default)]
pub struct SpringRun {
    /// None: the model has no springs (or the job refused them, `error` says why). The copy
    /// that is stepped, with the panel's tuning applied.
    pub rig: Option<SpringRig>,
    /// The rig as the file gives it, what the tuning scales.
    base: Option<SpringRig>,
    pub error: Option<String>,
    state: SpringState,
    clock: Option<SpringClock>,
    /// The springs' own forward clock (seconds), and the clip and clip time it last saw.
    forward: f64,
    last: Option<(Option<usize>, f32)>,
    /// A shake going on: the forward clock time it started and its amplitude (metres).
    shake: Option<(f64, f32)>,
    /// The model's node constraints (None: it has none, or the job refused them, and
    /// `constraint_error` says why).
    constraints: Option<ConstraintRig>,
    pub constraint_error: Option<String>,
    /// Internal steps this run has taken (tests: what a cache saved).
    steps: u64,
}

impl SpringRun {
    pub fn new(scene: &Scene) -> Self {
        let mut run = if scene.springs.is_empty() {
            Self::default()
        } else {
            match SpringRig::new(scene) {
                Ok(rig) => Self::with_rig(rig),
                Err(e) => Self { error: Some(e.to_string()), ..Self::default() },
            }
        };
        if !scene.constraints.is_empty() {
            match ConstraintRig::new(scene) {
                Ok(rig) => run.constraints = Some(rig),
                Err(e) => run.constraint_error = Some(e.to_string()),
            }
        }
        run
    }

    /// The model's node constraints on a sampled pose (nothing when it has none).
    pub fn constrain(&self, scene: &Scene, instance: &mut Instance) {
        if let Some(rig) = &self.constraints {
            instance.apply_constraints(scene, rig);
        }
    }

    /// A run of `rig` (tests give one made apart from the scene).
    pub fn with_rig(rig: SpringRig) -> Self {
        Self { state: rig.state(), base: Some(rig.clone()), rig: Some(rig), ..Self::default() }
    }

    /// The same rig with a fresh state and clock (the motion trails' own run).
    pub fn fresh(&self) -> Self {
        let run = match &self.base {
            Some(rig) => Self::with_rig(rig.clone()),
            None => Self { error: self.error.clone(), ..Self::default() },
        };
        Self { constraints: self.constraints.clone(), constraint_error: self.constraint_error.clone(), ..run }
    }

    /// Internal steps this run has taken since it was made.
    pub fn steps_taken(&self) -> u64 {
        self.steps
    }

    /// Spring joints of the model (0 when it has none).
    pub fn joint_count(&self) -> usize {
        self.rig.as_ref().map_or(0, |r| r.joint_nodes().len())
    }

    /// Starts a shake of `amplitude` metres now (the panel's "shake").
    pub fn start_shake(&mut self, amplitude: f32) {
        self.shake = Some((self.forward, amplitude));
    }

    /// The roots' sideways offset at forward clock time `t` (zero outside a shake).
    pub fn shake_offset(&self, t: f64) -> Vec3 {
        self.shake.map_or(Vec3::ZERO, |(start, a)| shake_offset(t - start, a))
    }
}

/// A shake's offset `s` seconds in: `a·sin²(π·s/D)` along +X (out and back, still at both
/// ends), zero outside `0…D`.
pub fn shake_offset(s: f64, a: f32) -> Vec3 {
    if !(0.0..=SHAKE_SECONDS).contains(&s) {
        return Vec3::ZERO;
    }
    let k = (std::f64::consts::PI * s / SHAKE_SECONDS).sin();
    Vec3::X * (a as f64 * k * k) as f32
}

/// Moves the scene's root nodes by `offset` in the instance's pose (locals and globals).
fn shift_roots(scene: &Scene, instance: &mut Instance, offset: Vec3) {
    if offset == Vec3::ZERO {
        return;
    }
    for (n, node) in scene.nodes.iter().enumerate() {
        if node.parent.is_none() {
            instance.local[n].translation += offset;
        }
    }
    crate::anim::pose::global_matrices(scene, &instance.local, &mut instance.globals);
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

/// Step 2b: the springs on the posed character (`instance` of `scene`, posed by the
/// timeline `playback` whose clip lasts `duration`), when the panel's switch `on` is set,
/// with the springs panel's scales, wind and shake.
pub fn step(
    on: bool,
    knobs: &SpringPanel,
    playback: &Playback,
    duration: f32,
    scene: &Scene,
    instance: &mut Instance,
    springs: &mut SpringRun,
) {
    springs.constrain(scene, instance);
    if !on {
        springs.last = None;
        return;
    }
    let moved = moved(&mut springs.last, playback, duration);
    let clock = springs.clock.get_or_insert_with(|| SpringClock::new(crate::spring::DEFAULT_STEP));
    match moved {
        Some(d) => springs.forward += d,
        None => {
            clock.restart();
            springs.forward = 0.0;
            springs.shake = None;
        }
    }
    let plan = clock.plan(playback.clip, springs.forward);
    springs.steps += plan.steps.len() as u64;
    let SpringRun { rig, base, state: spring_state, forward, shake, constraints, .. } = springs;
    let constrain = |instance: &mut Instance| {
        if let Some(c) = constraints.as_ref() {
            instance.apply_constraints(scene, c);
        }
    };
    let (Some(rig), Some(base)) = (rig.as_mut(), base.as_ref()) else { return };
    let offset_at = |t: f64| shake.map_or(Vec3::ZERO, |(start, a)| shake_offset(t - start, a));
    if plan.reset_at.is_some() {
        shift_roots(scene, instance, offset_at(*forward));
        instance.reset_springs(scene, rig, spring_state);
        return;
    }
    // Crossfades and layers: every step on the frame's pose (the single clip is posed at
    // each step's own time).
    let single = playback.crossfade.is_none() && playback.layers.is_empty();
    let frame_time = playback.time;
    let frame_pose = (!single).then(|| instance.local.clone());
    for &t in &plan.steps {
        match &frame_pose {
            None => {
                let back = (*forward - t) as f32;
                let at = clip_time(frame_time - back, duration, playback.looping);
                instance.pose_at(scene, playback.clip, at, playback.blend);
                constrain(instance);
            }
            Some(local) => {
                instance.local.clone_from(local);
                crate::anim::pose::global_matrices(scene, &instance.local, &mut instance.globals);
            }
        }
        shift_roots(scene, instance, offset_at(t));
        let tuning = Tuning {
            gravity_scale: knobs.gravity_scale,
            stiffness_scale: knobs.stiffness_scale,
            wind: knobs.wind_at(t),
        };
        rig.tune_from(base, &tuning);
        instance.step_springs(scene, rig, spring_state, plan.step);
    }
    if !plan.steps.is_empty() {
        match &frame_pose {
            None => {
                instance.pose_at(scene, playback.clip, frame_time, playback.blend);
                constrain(instance);
            }
            Some(local) => {
                instance.local.clone_from(local);
                crate::anim::pose::global_matrices(scene, &instance.local, &mut instance.globals);
            }
        }
    }
    shift_roots(scene, instance, offset_at(*forward));
    if shake.is_some_and(|(start, _)| *forward - start > SHAKE_SECONDS) {
        *shake = None;
    }
    instance.hold_springs(scene, rig, spring_state);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Model;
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
            step(on, &SpringPanel::default(), &playback, duration, &model.scene, instance, springs);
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

    /// The springs on the still rest pose for `frames` frames of `dt` with `knobs`; the
    /// world positions of every spring's joints (file order) after them.
    fn still(shown: &mut Shown, knobs: &SpringPanel, frames: usize, dt: f32) -> Vec<Vec<glam::Vec3>> {
        let mut playback = Playback { clip: None, looping: false, ..Playback::default() };
        for f in 0..frames {
            playback.time = f as f32 * dt;
            shown.instance.pose_at(&shown.model.scene, None, playback.time, playback.blend);
            let Shown { model, instance, springs, .. } = &mut *shown;
            step(true, knobs, &playback, 0.0, &model.scene, instance, springs);
        }
        let g = &shown.instance.globals;
        shown
            .model
            .scene
            .springs
            .springs
            .iter()
            .map(|s| s.joints.iter().map(|j| g[j.node].w_axis.truncate()).collect())
            .collect()
    }

    /// The rest pose's world positions of every spring's joints, by FK in the test.
    fn rest_joints(shown: &Shown) -> Vec<Vec<glam::Vec3>> {
        let scene = &shown.model.scene;
        let world = |mut n: usize| {
            let mut m = glam::DMat4::IDENTITY;
            loop {
                let node = &scene.nodes[n];
                let r = &node.rest;
                let local = glam::DMat4::from_scale_rotation_translation(
                    r.scale.as_dvec3(),
                    r.rotation.as_dquat(),
                    r.translation.as_dvec3(),
                );
                m = node.rest_matrix.map_or(local, |x| x.as_dmat4()) * m;
                match node.parent {
                    Some(p) => n = p,
                    None => return m.w_axis.truncate().as_vec3(),
                }
            }
        };
        scene.springs.springs.iter().map(|s| s.joints.iter().map(|j| world(j.node)).collect()).collect()
    }

    /// The same model with springs that no collider touches (a free chain to predict).
    fn free_of_colliders(shown: &mut Shown) {
        let mut bones = shown.model.scene.springs.clone();
        bones.springs.iter_mut().for_each(|s| s.collider_groups.clear());
        shown.springs = SpringRun::with_rig(SpringRig::with(&shown.model.scene, &bones).unwrap());
    }

    #[test]
    fn gravity_off_and_stiffness_high_keep_the_rest_shape_and_gravity_on_does_not() {
        let rest = rest_joints(&vrm());
        let len = vrm().springs.rig.as_ref().unwrap().chain_lengths()[0];
        let worst = |got: &[Vec<glam::Vec3>]| {
            got.iter().flatten().zip(rest.iter().flatten()).map(|(a, b)| a.distance(*b)).fold(0.0, f32::max) / len
        };
        let stiff = SpringPanel { gravity_scale: 0.0, stiffness_scale: 4.0, ..SpringPanel::default() };
        let mut shown = vrm();
        free_of_colliders(&mut shown);
        let kept = worst(&still(&mut shown, &stiff, 240, 1.0 / 60.0));
        assert!(kept < 1e-4, "gravity 0: the chains left their rest shape by {kept:.2e} of the chain length");
        let heavy = SpringPanel { gravity_scale: 3.0, ..SpringPanel::default() };
        let mut shown = vrm();
        free_of_colliders(&mut shown);
        let sagged = worst(&still(&mut shown, &heavy, 240, 1.0 / 60.0));
        assert!(sagged > 0.05, "gravity ×3 moved the chains by only {sagged:.2e} of the chain length");
    }

    #[test]
    fn one_step_of_wind_and_scaled_stiffness_moves_the_first_tail_where_the_verlet_rule_says() {
        let wind = glam::Vec3::new(0.0, 0.0, 1.0);
        let knobs = SpringPanel {
            gravity_scale: 0.0,
            stiffness_scale: 2.0,
            wind_dir: wind,
            wind_strength: 3.0,
            gust_hz: 0.0,
            ..SpringPanel::default()
        };
        let mut shown = vrm();
        free_of_colliders(&mut shown);
        let rest = rest_joints(&shown);
        // Frame 0 resets; frame 1, 1.5 steps later, makes one step (half a step carried).
        let dt = crate::spring::DEFAULT_STEP;
        let got = still(&mut shown, &knobs, 2, (1.5 * dt) as f32);
        let bones = &shown.model.scene.springs;
        for (s, spring) in bones.springs.iter().enumerate() {
            // The first bone of each chain: its head's parent is no spring joint, so the
            // rule applies to the rest pose: next = tail + axis·k·dt + wind·dt, length kept.
            let (head, tail) = (rest[s][0].as_dvec3(), rest[s][1].as_dvec3());
            let axis = (tail - head).normalize();
            let k = spring.joints[0].stiffness as f64 * 2.0;
            let next = tail + axis * (k * dt) + wind.as_dvec3() * (3.0 * dt);
            let want = head + (next - head).normalize() * (tail - head).length();
            let off = got[s][1].as_dvec3().distance(want);
            assert!(off < 1e-5, "spring {s}: the first tail is {off:.2e} m from the prediction");
            assert!(want.distance(tail) > 1e-4, "spring {s}: the wind hardly moves the tail");
        }
    }

    #[test]
    fn a_shake_moves_the_root_out_and_back_and_the_springs_follow_through() {
        // Per frame: the root's offset from rest and the spring joints' world positions.
        let run = |shake: bool| {
            let mut shown = vrm();
            let mut playback = Playback { clip: None, looping: false, ..Playback::default() };
            let (mut roots, mut joints) = (Vec::new(), Vec::new());
            for f in 0..90 {
                playback.time = f as f32 / 60.0;
                if shake && f == 10 {
                    shown.springs.start_shake(0.2);
                }
                shown.instance.pose_at(&shown.model.scene, None, playback.time, playback.blend);
                let Shown { model, instance, springs, .. } = &mut shown;
                step(true, &SpringPanel::default(), &playback, 0.0, &model.scene, instance, springs);
                let root = model.scene.nodes.iter().position(|n| n.parent.is_none()).unwrap();
                roots.push(instance.local[root].translation - model.scene.nodes[root].rest.translation);
                let nodes = springs.rig.as_ref().unwrap().joint_nodes();
                joints.push(nodes.iter().map(|&n| instance.globals[n].w_axis.truncate()).collect::<Vec<_>>());
            }
            (roots, joints)
        };
        let (roots, shaken) = run(true);
        let (_, calm) = run(false);
        for (f, r) in roots.iter().enumerate() {
            // a·sin²(π·s/D), s from the shake's start (the clock of frame 9, when it was asked).
            let s = (f as f64 - 9.0) / 60.0;
            let want =
                if (0.0..=0.5).contains(&s) { 0.2 * (std::f64::consts::PI * s / 0.5).sin().powi(2) } else { 0.0 };
            assert!((r.x as f64 - want).abs() < 1e-5 && r.y == 0.0 && r.z == 0.0, "frame {f}: root moved by {r}");
        }
        // Carried rigidly, each joint would sit at its calm place plus the root's offset; the
        // springs lag behind it instead.
        let mut lag: f32 = 0.0;
        for f in 0..roots.len() {
            for (a, b) in shaken[f].iter().zip(&calm[f]) {
                lag = lag.max(a.distance(*b + roots[f]));
            }
        }
        assert!(lag > 0.01, "the springs moved rigidly with the root (lag {lag} m)");
    }

    #[test]
    fn a_spring_joints_trail_is_its_simulated_path() {
        let mut shown = vrm();
        let scene = &shown.model.scene;
        let clip = scene.clips.iter().position(|c| c.name == "swing").unwrap();
        let tip = scene.springs.springs[0].joints.last().unwrap().node;
        let view = crate::ui::motion::MotionView { trail_nodes: vec![tip], ..Default::default() };
        let playback = Playback { clip: Some(clip), looping: false, playing: false, ..Playback::default() };
        let ik = crate::ui::ik::IkPanel::default();
        let skin = (crate::view::SkinningMode::Lbs, 0.0, false);
        let knobs = SpringPanel::default();
        let mut clip_only = crate::viewer::motion::MotionRun::default();
        clip_only.step(&view, &ik, &playback, scene, skin, (&shown.springs, None));
        let mut simulated = crate::viewer::motion::MotionRun::default();
        simulated.step(&view, &ik, &playback, scene, skin, (&shown.springs, Some(&knobs)));
        let trail = simulated.trails()[0].clone();
        assert!(trail.points.len() > 100, "{} points", trail.points.len());
        // The reference: the springs stepped through the trail's times from the start.
        let duration = scene.clips[clip].duration;
        let mut run = shown.springs.fresh();
        let mut pb = playback.clone();
        let mut worst: f32 = 0.0;
        for (&t, p) in trail.times.iter().zip(&trail.points) {
            pb.time = t;
            shown.instance.pose_at(&shown.model.scene, pb.clip, t, pb.blend);
            step(true, &knobs, &pb, duration, &shown.model.scene, &mut shown.instance, &mut run);
            worst = worst.max(shown.instance.globals[tip].w_axis.truncate().distance(*p));
        }
        assert!(worst < 1e-5, "the trail is {worst} m off the stepped springs");
        let apart =
            trail.points.iter().zip(&clip_only.trails()[0].points).map(|(a, b)| a.distance(*b)).fold(0.0, f32::max);
        assert!(apart > 0.02, "the simulated trail is only {apart} m from the clip's");
    }

    /// The reference for a pose at `t`: `render`/`export`'s definition, written out here — the
    /// springs reset on the pose at 0 and stepped at the fixed step to `t`, each step on the
    /// clip posed at its own time with the node constraints applied, then held at `t`.
    fn from_zero(scene: &Scene, clip: usize, t: f32, constraints: bool) -> Instance {
        let rig = SpringRig::new(scene).unwrap();
        let cons = crate::constraint::ConstraintRig::new(scene).unwrap();
        let mut state = rig.state();
        let mut i = Instance::new(scene);
        let pose = |i: &mut Instance, at: f32| {
            i.pose_at(scene, Some(clip), at, Default::default());
            if constraints {
                i.apply_constraints(scene, &cons);
            }
        };
        pose(&mut i, 0.0);
        i.reset_springs(scene, &rig, &mut state);
        let plan = SpringClock::from_zero(crate::spring::DEFAULT_STEP, t as f64);
        for &at in &plan.steps {
            pose(&mut i, at as f32);
            i.step_springs(scene, &rig, &mut state, plan.step);
        }
        pose(&mut i, t);
        i.hold_springs(scene, &rig, &state);
        i
    }

    #[test]
    fn ghosts_show_the_springs_simulated_from_zero_to_their_times_and_moving_on_steps_from_the_first() {
        let shown = vrm();
        let scene = &shown.model.scene;
        let clip = scene.clips.iter().position(|c| c.name == "swing").unwrap();
        let tip = scene.springs.springs[0].joints.last().unwrap().node;
        let spec = crate::motion::ghosts::GhostSpec { count: 2, step_frames: 6, fps: 30.0, at_keys: false };
        let view = crate::ui::motion::MotionView { ghosts: spec, ..Default::default() };
        let ik = crate::ui::ik::IkPanel::default();
        let skin = (crate::view::SkinningMode::Lbs, 0.0, false);
        let knobs = SpringPanel::default();
        let mut run = crate::viewer::motion::MotionRun::default();
        let mut clip_only = crate::viewer::motion::MotionRun::default();
        let mut playback = Playback { clip: Some(clip), looping: false, playing: false, ..Playback::default() };
        let mut steps = Vec::new();
        for now in [2.0f32, 2.1, 1.0] {
            playback.time = now;
            let before = run.ghost_spring_steps;
            run.step(&view, &ik, &playback, scene, skin, (&shown.springs, Some(&knobs)));
            clip_only.step(&view, &ik, &playback, scene, skin, (&shown.springs, None));
            steps.push(run.ghost_spring_steps - before);
            let times = crate::motion::ghosts::ghosts(&spec, scene, Some(&scene.clips[clip]), now, false);
            assert_eq!(run.ghosts.len(), 4);
            let mut apart: f32 = 0.0;
            for (((g, _), (c, _)), gt) in run.ghosts.iter().zip(&clip_only.ghosts).zip(&times) {
                let want = from_zero(scene, clip, gt.time, false).globals[tip].w_axis.truncate();
                let got = g.globals[tip].w_axis.truncate();
                assert!(
                    got.distance(want) < 1e-5,
                    "at {now}: the ghost at {} is {} m off",
                    gt.time,
                    got.distance(want)
                );
                apart = apart.max(c.globals[tip].w_axis.truncate().distance(got));
            }
            assert!(apart > 0.02, "at {now}: the simulated ghosts are only {apart} m from the clip's pose");
        }
        // From 0 to 2.4 s at 1/120 s is 288 steps; moving on by 0.1 s resumes at the earliest
        // ghost (1.6 s): 1.7 … 2.5 s, about 108; going back starts from 0 again (to 1.4 s, 168).
        eprintln!("ghost spring steps: {steps:?}");
        assert!(steps[0] >= 280 && steps[1] < 130 && steps[2] >= 160, "{steps:?}");
    }

    #[test]
    fn node_constraints_pose_the_viewers_character_before_its_springs_as_render_does() {
        let bytes = crate::assets::character::character_vrm();
        let mut scene = crate::scene::import_slice(&bytes, "sinew.vrm", None).unwrap();
        let node = |name: &str| scene.nodes.iter().position(|n| n.name == name).unwrap();
        let (head, forearm) = (node("head"), node("forearm.L"));
        // The head (the ponytail's parent) follows the left forearm's turn from its rest.
        scene.constraints.push(crate::scene::node_constraint::NodeConstraint {
            node: head,
            source: forearm,
            weight: 1.0,
            kind: crate::scene::node_constraint::ConstraintKind::Rotation,
        });
        let shown = Shown::new(Model::from_scene(scene));
        let clip = shown.model.scene.clips.iter().position(|c| c.name == "swing").unwrap();
        let tip = shown.model.scene.springs.springs[0].joints.last().unwrap().node;
        // Frames at 60 FPS to 1.5 s, then one at 1.5 s + half a step (so both runs take the
        // same 180 steps whatever the rounding of the frame times).
        let end = 1.5 + 0.5 / 120.0;
        let times: Vec<f32> = (0..=90).map(|k| k as f32 / 60.0).chain([end]).collect();
        for on in [false, true] {
            let mut shown = Shown::new(Model::from_scene(shown.model.scene.clone()));
            let mut playback = Playback { clip: Some(clip), looping: false, ..Playback::default() };
            let duration = shown.clip_duration(&playback);
            for &t in &times {
                playback.time = t;
                shown.instance.pose_at(&shown.model.scene, playback.clip, t, playback.blend);
                let Shown { model, instance, springs, .. } = &mut shown;
                step(on, &SpringPanel::default(), &playback, duration, &model.scene, instance, springs);
            }
            let scene = &shown.model.scene;
            // The rotation constraint's rule in f64: head = rest_head · rest_forearm⁻¹ · forearm.
            let (r, l) = (&scene.nodes, &shown.instance.local);
            let d = |q: glam::Quat| q.as_dquat();
            let want = d(r[head].rest.rotation) * d(r[forearm].rest.rotation).inverse() * d(l[forearm].rotation);
            let have = d(l[head].rotation);
            let off = want.dot(have).abs().min(1.0).acos() * 2.0;
            assert!(off < 1e-4, "springs {on}: the head is {off} rad off its constraint");
            let mut plain = Instance::new(scene);
            plain.pose_at(scene, Some(clip), end, Default::default());
            let turned = d(plain.local[head].rotation).dot(have).abs().min(1.0).acos() * 2.0;
            assert!(turned > 0.05, "the constraint turned the head by only {turned} rad");
            if on {
                let got = shown.instance.globals[tip].w_axis.truncate();
                let want = from_zero(scene, clip, end, true).globals[tip].w_axis.truncate();
                assert!(got.distance(want) < 1e-5, "the ponytail tip is {} m off render's", got.distance(want));
                let unconstrained = from_zero(scene, clip, end, false).globals[tip].w_axis.truncate();
                let moved = got.distance(unconstrained);
                assert!(moved > 0.01, "the constrained head moved the ponytail tip by only {moved} m");
            }
        }
    }
}
