//! The viewer's motion step: motion trails of the chosen joints and onion-skin ghosts,
//! posed the way the timeline poses the character (its clip, layers and crossfade, shifted
//! in time). Trails are sampled over the whole clip once per change of what they depend on;
//! a window around the current time is a slice of that. A picked vertex's trail is skinned
//! the way the view draws the mesh; the rotation lab's gimbal override is applied to every
//! pose here too, so trails and ghosts show the joint as the 3D view does.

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
    scratch: Option<Instance>,
}

/// Trails and ghosts are sampled at this many frames per second (glTF has no frame rate).
pub const FPS: f32 = 30.0;

impl MotionRun {
    /// Brings the trails and ghosts up to date with the view and the timeline. Nothing asked
    /// for costs nothing; trails are sampled again only when their key changes, cut again only
    /// when the time moves under a window, and ghosts posed again only when the time moves.
    pub fn step(&mut self, view: &MotionView, ik: &IkPanel, playback: &Playback, scene: &Scene, skin: VertexSkinning) {
        let no_trails = view.trail_nodes.is_empty() && view.trail_vertex.is_none();
        if no_trails && view.ghosts.count == 0 && !view.ghosts.at_keys {
            self.whole.clear();
            self.ghosts.clear();
            (self.key, self.ghost_key, self.window_for) = (None, None, None);
            return;
        }
        let key = key_of(view, ik, playback, skin);
        if self.key.as_ref() != Some(&key) {
            let scratch = self.scratch.get_or_insert_with(|| Instance::new(scene));
            let clip = playback.clip.and_then(|c| scene.clips.get(c));
            let spec = TrailSpec { nodes: view.trail_nodes.clone(), window: None, fps: FPS };
            let span = (0.0, clip.map_or(0.0, |c| c.duration));
            let mut ik_state = IkState::default();
            let mut pose = |t: f32, i: &mut Instance| {
                pose_shifted(scene, playback, t, i);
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
            let ik = ghost_key.as_ref().and_then(|k| k.0.ik.clone());
            self.pose_ghosts(view, &ik, playback, scene);
            self.ghost_key = ghost_key;
        }
    }

    /// The trails to draw this frame: the whole clip's, or their window.
    pub fn trails(&self) -> &[Trail] {
        if self.window_for.is_some() { &self.windowed } else { &self.whole }
    }

    fn pose_ghosts(
        &mut self,
        view: &MotionView,
        ik: &Option<(IkRequest, IkSettings)>,
        playback: &Playback,
        scene: &Scene,
    ) {
        let clip = playback.clip.and_then(|c| scene.clips.get(c));
        let wanted = ghosts::ghosts(&view.ghosts, scene, clip, playback.time, playback.looping);
        self.ghosts.truncate(wanted.len());
        while self.ghosts.len() < wanted.len() {
            self.ghosts.push((Instance::new(scene), [0.0; 4]));
        }
        for ((instance, tint), g) in self.ghosts.iter_mut().zip(&wanted) {
            pose_shifted(scene, playback, g.time, instance);
            apply_override(view, scene, instance);
            apply_ik(ik, scene, instance, &mut IkState::default());
            *tint = g.tint;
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
    }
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
