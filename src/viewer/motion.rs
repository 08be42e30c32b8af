//! The viewer's motion step: motion trails of the chosen joints and onion-skin ghosts,
//! posed the way the timeline poses the character (its clip, layers and crossfade, shifted
//! in time). Trails are sampled over the whole clip once per change of what they depend on;
//! a window around the current time is a slice of that. A picked vertex's trail is skinned
//! the way the view draws the mesh; the rotation lab's gimbal override is applied to every
//! pose here too, so trails and ghosts show the joint as the 3D view does. With the spring
//! bones on, the trails are simulated: the springs run forward from the clip's start through
//! the times the sampler visits (a time before the last starts them again from 0), so a
//! spring joint's trail is its simulated path; the ghosts too show the springs as `render`
//! and `export` simulate them at the ghost's time (from 0 at the fixed step), the run kept at
//! the earliest ghost between frames so that moving on only steps from there. The model's
//! node constraints are applied to every pose here, as to the character's.

use crate::anim::sample::RotationBlend;
use crate::ik::layer::{IkRequest, IkSettings, IkState};
use crate::instance::Instance;
use crate::motion::ghosts;
use crate::motion::trail::{self, Trail, TrailSpec, VertexRef};
use crate::playback::Playback;
use crate::scene::Scene;
use crate::ui::ik::IkPanel;
use crate::ui::motion::MotionView;
use crate::ui::rotation_lab::GimbalOverride;
use crate::ui::springs::SpringPanel;
use crate::view::SkinningMode;

/// How the view skins the mesh (mode, DQS share of Blend, Blend ignoring the per-vertex
/// shares): what a vertex trail follows.
pub type VertexSkinning = (SkinningMode, f32, bool);

/// What the trails were sampled for: the view's joints, the clip, the layers and the blend.
#[derive(Clone, Debug, PartialEq)]
struct TrailKey {
    nodes: Vec<usize>,
    clip: Option<usize>,
    layers: Vec<(usize, f32)>,
    blend: RotationBlend,
    /// The picked vertex, with the skinning it follows (the share's bits).
    vertex: Option<(VertexRef, SkinningMode, u32, bool)>,
    pose_override: Option<GimbalOverride>,
    /// The IK panel's pinned goals and settings (None: no goal is pinned).
    ik: Option<(IkRequest, IkSettings)>,
    /// The springs panel's scales and wind while the springs run (None: off).
    springs: Option<SpringPanel>,
}

/// The springs of a trail's (or the ghosts') poses: a run of their own, stepped forward to
/// each time the sampler asks for (started again from 0 when a time comes before the last).
#[derive(Clone)]
struct TrailSprings {
    base: super::springs::SpringRun,
    run: super::springs::SpringRun,
    knobs: SpringPanel,
    last: Option<f32>,
}

impl TrailSprings {
    /// `instance`, posed at `t` by `playback`, gets the springs simulated from 0 to `t`.
    fn pose(&mut self, scene: &Scene, playback: &Playback, duration: f32, t: f32, instance: &mut Instance) {
        let at = |time: f32| Playback { time, looping: false, ..playback.clone() };
        if self.last.is_none_or(|l| t < l) {
            self.run = self.base.fresh();
            if t > 0.0 {
                pose_shifted(scene, playback, 0.0, instance);
                super::springs::step(true, &self.knobs, &at(0.0), duration, scene, instance, &mut self.run);
                pose_shifted(scene, playback, t, instance);
            }
        }
        super::springs::step(true, &self.knobs, &at(t), duration, scene, instance, &mut self.run);
        self.last = Some(t);
    }
}

/// Trails and ghosts between frames.
#[derive(Default)]
pub struct MotionRun {
    key: Option<TrailKey>,
    /// The whole clip's trails, and the window of them shown (when a window is set), with the
    /// time and window it was cut for.
    whole: Vec<Trail>,
    windowed: Vec<Trail>,
    window_for: Option<(f32, f32)>,
    /// This frame's ghosts: posed instances and their tints.
    pub ghosts: Vec<(Instance, [f32; 4])>,
    /// What the ghosts were posed for (the trails' key, the time, the spec).
    ghost_key: Option<(TrailKey, f32, crate::motion::ghosts::GhostSpec)>,
    /// With the springs on: the ghosts' spring run as it was at the earliest ghost's time,
    /// for the key it was simulated with; the next poses resume from it when their times
    /// are all later (the timeline moved on), else start from 0 again.
    ghost_springs: Option<(TrailKey, TrailSprings)>,
    /// Springs simulated for the ghosts (steps taken by the ghosts' runs; tests).
    pub ghost_spring_steps: u64,
    scratch: Option<Instance>,
}

/// Trails and ghosts are sampled at this many frames per second (glTF has no frame rate).
pub const FPS: f32 = 30.0;

impl MotionRun {
    /// Brings the trails and ghosts up to date with the view and the timeline. Nothing asked
    /// for costs nothing; trails are sampled again only when their key changes, cut again only
    /// when the time moves under a window, and ghosts posed again only when the time moves.
    ///
    /// `springs`: the model's springs (and its node constraints), and the panel's knobs
    /// while the springs are on.
    pub fn step(
        &mut self,
        view: &MotionView,
        ik: &IkPanel,
        playback: &Playback,
        scene: &Scene,
        skin: VertexSkinning,
        (model_springs, knobs): (&super::springs::SpringRun, Option<&SpringPanel>),
    ) {
        let springs = knobs.filter(|_| model_springs.rig.is_some()).map(|k| (model_springs, k));
        let no_trails = view.trail_nodes.is_empty() && view.trail_vertex.is_none();
        if no_trails && view.ghosts.count == 0 && !view.ghosts.at_keys {
            self.whole.clear();
            self.ghosts.clear();
            (self.key, self.ghost_key, self.window_for) = (None, None, None);
            return;
        }
        let mut key = key_of(view, ik, playback, skin);
        key.springs = springs.map(|(_, k)| trail_knobs(k));
        if self.key.as_ref() != Some(&key) {
            let scratch = self.scratch.get_or_insert_with(|| Instance::new(scene));
            let clip = playback.clip.and_then(|c| scene.clips.get(c));
            let spec = TrailSpec { nodes: view.trail_nodes.clone(), window: None, fps: FPS };
            let span = (0.0, clip.map_or(0.0, |c| c.duration));
            let mut ik_state = IkState::default();
            let duration = span.1;
            let mut sim = springs.map(|(run, knobs)| TrailSprings {
                base: run.fresh(),
                run: run.fresh(),
                knobs: knobs.clone(),
                last: None,
            });
            let mut pose = |t: f32, i: &mut Instance| {
                pose_shifted(scene, playback, t, i);
                match &mut sim {
                    Some(sim) => sim.pose(scene, playback, duration, t, i),
                    None => model_springs.constrain(scene, i),
                }
                apply_override(view, scene, i);
                apply_ik(&key.ik, scene, i, &mut ik_state);
            };
            self.whole = trail::sample(scene, clip, &spec, span, &mut pose, scratch);
            if let Some(v) = view.trail_vertex {
                // Split shows both: the LBS half's path and the DQS half's.
                let modes: &[SkinningMode] = match skin.0 {
                    SkinningMode::Split => &[SkinningMode::Lbs, SkinningMode::Dqs],
                    m => &[m],
                };
                for &m in modes {
                    let at = (span.0, span.1, FPS);
                    let t = trail::sample_vertex(scene, clip, v, (m, skin.1, skin.2), at, &mut pose, scratch);
                    self.whole.extend(t);
                }
            }
            self.key = Some(key.clone());
            self.window_for = None;
        }
        let window = (view.trail_window > 0.0).then_some((playback.time, view.trail_window));
        if window.is_none() {
            self.window_for = None;
        } else if self.window_for != window {
            self.windowed.clone_from(&self.whole);
            let (lo, hi) = (playback.time - view.trail_window, playback.time + view.trail_window);
            for t in &mut self.windowed {
                trail::keep_within(t, lo, hi);
            }
            self.window_for = window;
        }
        let ghost_key = Some((key, playback.time, view.ghosts));
        if self.ghost_key != ghost_key {
            let key = ghost_key.as_ref().map(|k| &k.0);
            if let Some(key) = key {
                self.pose_ghosts(view, key, playback, scene, (model_springs, springs.map(|(_, k)| k)));
            }
            self.ghost_key = ghost_key;
        }
    }

    /// The trails to draw this frame: the whole clip's, or their window.
    pub fn trails(&self) -> &[Trail] {
        if self.window_for.is_some() { &self.windowed } else { &self.whole }
    }

    /// Poses the ghosts at their times; with the springs on (`springs.1`), each ghost's
    /// springs simulated from 0 to its time, in time order from the run kept at the earliest
    /// ghost when every time is past it.
    fn pose_ghosts(
        &mut self,
        view: &MotionView,
        key: &TrailKey,
        playback: &Playback,
        scene: &Scene,
        (model_springs, knobs): (&super::springs::SpringRun, Option<&SpringPanel>),
    ) {
        let clip = playback.clip.and_then(|c| scene.clips.get(c));
        let duration = clip.map_or(0.0, |c| c.duration);
        let wanted = ghosts::ghosts(&view.ghosts, scene, clip, playback.time, playback.looping);
        self.ghosts.truncate(wanted.len());
        while self.ghosts.len() < wanted.len() {
            self.ghosts.push((Instance::new(scene), [0.0; 4]));
        }
        let mut order: Vec<usize> = (0..wanted.len()).collect();
        order.sort_by(|&a, &b| wanted[a].time.total_cmp(&wanted[b].time));
        let fresh = || TrailSprings {
            base: model_springs.fresh(),
            run: model_springs.fresh(),
            knobs: knobs.map(trail_knobs).unwrap_or_default(),
            last: None,
        };
        let first = order.first().map(|&k| wanted[k].time);
        let mut sim = knobs.map(|_| match self.ghost_springs.take() {
            Some((k, s)) if &k == key && first.is_some_and(|t| s.last.is_some_and(|l| l <= t)) => s,
            _ => fresh(),
        });
        for (rank, &k) in order.iter().enumerate() {
            let (instance, tint) = &mut self.ghosts[k];
            let t = wanted[k].time;
            pose_shifted(scene, playback, t, instance);
            match &mut sim {
                Some(sim) => {
                    let before = sim.run.steps_taken();
                    sim.pose(scene, playback, duration, t, instance);
                    self.ghost_spring_steps += sim.run.steps_taken().saturating_sub(before);
                    if rank == 0 {
                        self.ghost_springs = Some((key.clone(), sim.clone()));
                    }
                }
                None => model_springs.constrain(scene, instance),
            }
            apply_override(view, scene, instance);
            apply_ik(&key.ik, scene, instance, &mut IkState::default());
            *tint = wanted[k].tint;
        }
    }

    /// The model changed: every cache is stale.
    pub fn reset(&mut self) {
        *self = Self::default();
    }
}

fn key_of(view: &MotionView, ik: &IkPanel, playback: &Playback, (mode, share, ignore): VertexSkinning) -> TrailKey {
    let request = super::ik::request(ik);
    let ik = (!request.goals.is_empty() || request.look_at.is_some()).then_some((request, ik.settings));
    TrailKey {
        nodes: view.trail_nodes.clone(),
        clip: playback.clip,
        layers: playback.layers.clone(),
        blend: playback.blend,
        vertex: view.trail_vertex.map(|v| (v, mode, share.to_bits(), ignore)),
        pose_override: view.lab.pose_override,
        ik,
        springs: None,
    }
}

/// What of the springs panel a trail depends on (not the colliders shown or the shake).
fn trail_knobs(k: &SpringPanel) -> SpringPanel {
    SpringPanel { show_colliders: false, shake_requested: false, shake_amplitude: 0.0, ..k.clone() }
}

/// The IK panel's pinned goals on a trail's or ghost's pose, as the character gets them (a
/// goal the solver refuses leaves that pose as the clip has it; the panel shows why).
fn apply_ik(ik: &Option<(IkRequest, IkSettings)>, scene: &Scene, instance: &mut Instance, state: &mut IkState) {
    if let Some((request, settings)) = ik {
        let _ = instance.apply_ik_with(scene, request, settings, state);
    }
}

/// The rotation lab's gimbal override (see [`crate::ui::rotation_lab::GimbalOverride`]) on the
/// posed `instance`: the joint's local rotation replaced, the globals and palettes redone.
pub fn apply_override(view: &MotionView, scene: &Scene, instance: &mut Instance) {
    if let Some(o) = view.lab.pose_override {
        instance.override_rotations(scene, &[(o.node, o.rotation())]);
    }
}

/// Poses `instance` as the timeline would at clip time `t`: the current clip at `t`, a
/// crossfade's outgoing clip and the extra layers shifted by the same amount.
pub fn pose_shifted(scene: &Scene, playback: &Playback, t: f32, instance: &mut Instance) {
    if playback.crossfade.is_none() && playback.layers.is_empty() {
        instance.pose_at(scene, playback.clip, t, playback.blend);
        return;
    }
    let mut shifted = playback.clone();
    let dt = t - playback.time;
    shifted.time = t;
    if let Some(f) = &mut shifted.crossfade {
        f.from_time += dt;
    }
    let durations: Vec<f32> = scene.clips.iter().map(|c| c.duration).collect();
    instance.pose_layers(scene, &shifted.frame_layers(&durations), playback.blend);
}

/// What the rotation lab's gimbal can act on this frame (only gathered while the lab is open).
pub struct LabJointList {
    joints: Vec<(usize, String)>,
    current: Option<glam::Quat>,
    keys: Option<(glam::Quat, glam::Quat)>,
}

impl LabJointList {
    pub fn as_joints(&self) -> crate::ui::rotation_lab::LabJoints<'_> {
        crate::ui::rotation_lab::LabJoints { joints: &self.joints, current: self.current, keys: self.keys }
    }
}

/// Every skin joint (node, name) once, the chosen joint's local rotation in this pose, and
/// the two rotation keys of the timeline's clip around its time.
pub fn lab_joints(
    lab: &crate::ui::rotation_lab::LabView,
    (scene, instance): (&Scene, &Instance),
    playback: &Playback,
) -> LabJointList {
    let mut joints = Vec::new();
    if lab.open {
        let mut nodes: Vec<usize> = scene.skins.iter().flat_map(|s| s.joints.iter().copied()).collect();
        nodes.sort_unstable();
        nodes.dedup();
        joints = nodes.into_iter().filter_map(|n| Some((n, scene.nodes.get(n)?.name.clone()))).collect();
    }
    let current = lab.joint.and_then(|n| instance.local.get(n)).map(|t| t.rotation);
    let clip = playback.clip.and_then(|c| scene.clips.get(c));
    let keys = lab.joint.zip(clip).and_then(|(n, c)| keys_around(c, n, playback.time));
    LabJointList { joints, current, keys }
}

/// Node `node`'s rotation keys before and after `time` in `clip` (the last two at its end),
/// the values of CUBICSPLINE keys without their tangents.
pub fn keys_around(clip: &crate::anim::Clip, node: usize, time: f32) -> Option<(glam::Quat, glam::Quat)> {
    use crate::anim::{Interpolation, Keys, Property};
    let track = clip.tracks.iter().find(|t| t.node == node && t.property == Property::Rotation)?;
    let Keys::Quat(q) = &track.keys else { return None };
    let n = track.times.len();
    if n < 2 {
        return None;
    }
    let k = track.times.iter().rposition(|&t| t <= time).unwrap_or(0).min(n - 2);
    let value = |i: usize| if track.interpolation == Interpolation::CubicSpline { q.get(3 * i + 1) } else { q.get(i) };
    Some((*value(k)?, *value(k + 1)?))
}
