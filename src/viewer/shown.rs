//! The model on screen and its posed character: the per-frame steps that advance the
//! timeline and pose the character the panels show and picking reads.

use crate::crowd::{self, Crowd};
use crate::instance::Instance;
use crate::model::Model;
use crate::playback::Playback;
use crate::scene::Aabb;
use crate::skeleton::{self, JointMarker};
use crate::ui::{ClipInfo, PanelState};

use super::state::{ViewerState, contains};

/// The shared asset, the one character the timeline drives, and what is derived from them.
pub struct Shown {
    pub model: Model,
    pub instance: Instance,
    pub clip_infos: Vec<ClipInfo>,
    /// Copies of the character on a grid (instance count > 1), rebuilt when the count or
    /// the clip changes.
    pub crowd: Option<Crowd>,
    /// Joints of the current pose, and the one under the mouse (index into `markers`).
    pub markers: Vec<JointMarker>,
    pub hovered: Option<usize>,
    /// Motion trails and ghosts of the character.
    pub motion: super::motion::MotionRun,
    /// The IK step's state: handles, the drag, warm starts (see [`super::ik`]).
    pub ik: super::ik::IkRun,
    /// The foot lock's plan for (clip, rotation blend), made when the panel's foot lock is
    /// first on for them.
    pub foot: Option<(usize, crate::anim::sample::RotationBlend, crate::ik::foot::FootPlan)>,
    /// The model's spring bones and the character's state of them.
    pub springs: super::springs::SpringRun,
}

impl Shown {
    pub fn new(model: Model) -> Self {
        Self {
            clip_infos: model.scene.clips.iter().map(ClipInfo::new).collect(),
            springs: super::springs::SpringRun::new(&model.scene),
            instance: model.instance(),
            model,
            crowd: None,
            markers: Vec::new(),
            hovered: None,
            motion: Default::default(),
            ik: Default::default(),
            foot: None,
        }
    }

    pub fn clip_duration(&self, playback: &Playback) -> f32 {
        playback.clip.and_then(|c| self.model.scene.clips.get(c)).map_or(0.0, |c| c.duration)
    }

    /// Where the character stands: the model, or the crowd's grid of `instances` copies.
    pub fn character_bounds(&self, playback: &Playback, instances: usize) -> Aabb {
        let model = &self.model;
        let n = instances.clamp(1, crowd::MAX_INSTANCES);
        if n == 1 || playback.clip.is_none() || crowd::skinned_node(&model.scene).is_none() {
            return model.bounds;
        }
        crowd::grid_bounds(&model.bounds, n, crowd::spacing(&model.bounds))
    }
}

/// The crowd of `count` copies playing `clip`, made again when either changed; None when the
/// model cannot make one (no skinned mesh).
pub fn crowd_for<'a>(slot: &'a mut Option<Crowd>, model: &Model, clip: usize, count: usize) -> Option<&'a mut Crowd> {
    if slot.as_ref().is_none_or(|c| c.len() != count || c.clip != clip) {
        *slot = Crowd::new(&model.scene, clip, count, crowd::spacing(&model.bounds), None).ok();
    }
    slot.as_mut()
}

/// Step 1: the timeline moves on by `dt` seconds (a long stall — window dragged, debugger —
/// must not jump the animation far ahead).
pub fn advance(state: &mut ViewerState, shown: &Shown, dt: f32) {
    let duration = shown.clip_duration(&state.playback);
    state.playback.advance(dt.min(0.1), duration);
    if let Some(f) = state.playback.crossfade {
        let from = shown.model.scene.clips.get(f.from).map_or(0.0, |c| c.duration);
        state.playback.advance_crossfade(dt.min(0.1), from);
    }
}

/// Step 2: the character's pose, morph weights and joints; first, because the panels show
/// them and picking needs them.
pub fn pose(state: &mut ViewerState, shown: &mut Shown) {
    let (scene, playback) = (&shown.model.scene, &state.playback);
    let single = playback.crossfade.is_none() && playback.layers.is_empty();
    if !single {
        let durations: Vec<f32> = scene.clips.iter().map(|c| c.duration).collect();
        let layers = playback.frame_layers(&durations);
        shown.instance.pose_layers(scene, &layers, playback.blend);
    } else {
        shown.instance.pose_at(scene, playback.clip, playback.time, playback.blend);
    }
    // The springs pose the single clip again at each internal step's own time, so they run
    // on the sampled pose, before the layers that edit it (the gimbal's override, foot lock,
    // IK) and that keep the spring joints' locals.
    let duration = shown.clip_duration(&state.playback);
    let Shown { model, instance, springs, .. } = &mut *shown;
    let knobs = &mut state.panel.springs;
    if std::mem::take(&mut knobs.shake_requested) {
        springs.start_shake(knobs.shake_amplitude);
    }
    let on = state.panel.springs_on;
    super::springs::step(on, knobs, &state.playback, duration, &model.scene, instance, springs);
    super::motion::apply_override(&state.panel.motion, &shown.model.scene, &mut shown.instance);
    if let (true, true, Some(clip)) = (single, state.panel.foot_lock, state.playback.clip) {
        lock_feet(&mut shown.foot, &shown.model, &mut shown.instance, clip, &state.playback);
    }
    let scene = &shown.model.scene;
    // The IK layer: after sampling and blending, before anything reads the pose.
    let reach = 0.35 * (shown.model.bounds.max - shown.model.bounds.min).length();
    super::ik::solve(&mut state.panel.ik, &mut shown.ik, scene, &mut shown.instance, reach);
    if let Some(vrm) = &scene.vrm {
        super::expressions::apply(vrm, &state.panel.expressions.weights, &mut shown.instance);
    }
    sync_morph_sliders(state, &mut shown.instance);
    let panel = &state.panel;
    if panel.show_skeleton || panel.weight_view {
        skeleton::joint_markers(scene, &shown.instance.globals, &mut shown.markers);
    } else {
        shown.markers.clear();
    }
    let rects = state.view_rects();
    let vp = state.camera.view_projection(rects[0][2] / rects[0][3].max(1.0));
    let view_mouse = rects.iter().find(|r| contains(**r, state.mouse)).copied();
    shown.hovered = match view_mouse {
        Some(r) if panel.show_skeleton || panel.weight_view => {
            skeleton::pick_joint(&shown.markers, vp, r, state.mouse, 12.0)
        }
        _ => None,
    };
}

/// The foot lock on the single clip's pose (the plan read from the clip's start once per clip
/// and blend; a model without feet is left as the clip poses it).
fn lock_feet(
    cache: &mut Option<(usize, crate::anim::sample::RotationBlend, crate::ik::foot::FootPlan)>,
    model: &Model,
    instance: &mut Instance,
    clip: usize,
    playback: &Playback,
) {
    use crate::ik::foot;
    let scene = &model.scene;
    if cache.as_ref().is_none_or(|(c, b, _)| *c != clip || *b != playback.blend) {
        let base = foot::rest_ground(scene);
        let Ok(rig) = foot::FootRig::find(scene, base) else { return };
        let mut source = Instance::new(scene);
        let mut pose = |t: f32, l: &mut Vec<crate::scene::Transform>, g: &mut Vec<glam::Mat4>| {
            source.pose_at(scene, Some(clip), t, playback.blend);
            l.clone_from(&source.local);
            g.clone_from(&source.globals);
        };
        let ground = crate::ik::ground::Ground::Plane { height: base };
        let settings = crate::ik::contact::ContactSettings::default();
        let duration = scene.clips.get(clip).map_or(0.0, |c| c.duration);
        let Ok(plan) = foot::plan(scene, rig, ground, settings, duration, &mut pose) else { return };
        *cache = Some((clip, playback.blend, plan));
    }
    if let Some((_, _, plan)) = cache.as_ref() {
        // The clip's own pose stays where the lock cannot be solved (a non-finite pose).
        let _ = instance.apply_foot_lock(scene, plan, playback.time);
    }
}

/// The morph sliders: while set by hand they are the weights of every morphed node,
/// otherwise they show the pose's.
fn sync_morph_sliders(state: &mut ViewerState, instance: &mut Instance) {
    let Some(first) = instance.morph.iter().position(|w| !w.is_empty()) else { return };
    if state.panel.morph_override {
        let wanted = state.panel.morph_weights.clone();
        for w in instance.morph.iter_mut().filter(|w| !w.is_empty()) {
            w.iter_mut().zip(&wanted).for_each(|(w, v)| *w = *v);
        }
    } else {
        state.panel.morph_weights.clone_from(&instance.morph[first]);
    }
}

/// What the panel lists about `model`: its summary, joints, morph targets and DQS maps.
pub fn fill_panel(panel: &mut PanelState, model: &Model) {
    panel.morph_names = morph_names(model);
    panel.has_dqs_map = has_dqs_map(model);
    panel.morph_weights = vec![0.0; panel.morph_names.len()];
    panel.summary = model.scene.summary();
    panel.spring_joints = model.scene.springs.joint_count();
    panel.expressions = crate::ui::expressions::ExpressionPanel::for_vrm(model.scene.vrm.as_ref());
    if let Err(e) = crate::spring::SpringRig::new(&model.scene) {
        panel.spring_joints = 0;
        panel.summary.warnings.push(format!("{e}; the spring bones are off"));
    }
    panel.joints = joint_list(model);
    panel.joint_nodes = model.scene.skins.iter().flat_map(|s| s.joints.iter().copied()).collect();
    // Another model's joints: its trails start afresh.
    panel.motion.trail_nodes.clear();
}

/// Whether any skinned primitive carries a per-vertex DQS share map (`_DQS_BLEND`).
fn has_dqs_map(model: &Model) -> bool {
    model.scene.meshes.iter().flat_map(|m| &m.primitives).any(|p| p.is_skinned() && !p.dqs_blend.is_empty())
}

/// The names of the first morphed mesh's targets (`extras.targetNames`, else "target k").
fn morph_names(model: &Model) -> Vec<String> {
    let Some(mesh) = model.scene.meshes.iter().find(|m| m.target_count() > 0) else { return Vec::new() };
    (0..mesh.target_count())
        .map(|t| mesh.target_names.get(t).cloned().unwrap_or_else(|| format!("target {t}")))
        .collect()
}

/// (skin, joint, name) of every joint, for the weight view's list.
pub fn joint_list(model: &Model) -> Vec<(usize, usize, String)> {
    let s = &model.scene;
    s.skins
        .iter()
        .enumerate()
        .flat_map(|(si, skin)| skin.joints.iter().enumerate().map(move |(j, &n)| (si, j, s.nodes[n].name.clone())))
        .collect()
}

/// Remakes the curves view's data when its clip, node or blend changed.
pub fn refresh_curves(state: &mut ViewerState, shown: &Shown) {
    let v = &mut state.curves;
    let Some(clip) = state.playback.clip.filter(|_| v.open) else { return };
    let scene = &shown.model.scene;
    let Some(c) = scene.clips.get(clip) else { return };
    if v.nodes_for != Some(clip) {
        v.nodes = c.animated_nodes().into_iter().map(|n| (n, scene.nodes[n].name.clone())).collect();
        v.nodes_for = Some(clip);
    }
    if v.node.is_none_or(|n| !v.nodes.iter().any(|(m, _)| *m == n)) {
        v.node = v.nodes.first().map(|(n, _)| *n);
    }
    let Some(node) = v.node else { return };
    let key = (clip, node, state.playback.blend);
    if v.made_for != Some(key) {
        v.channels = crate::ui::curves::curves_for(c, node, scene.nodes[node].rest, state.playback.blend);
        v.made_for = Some(key);
    }
}

/// After the panels, once the 3D view's size is known: frame the camera when the view first
/// appears or what it shows changed (the returned bounds need a new ground grid), fit again
/// when Split halves or doubles the view, and act on the panel's frame and reset buttons.
pub fn reframe(state: &mut ViewerState, shown: &Shown, first_frame: bool) -> Option<Aabb> {
    let a = state.view_aspect();
    let mut grid = None;
    let panel = &mut state.panel;
    if first_frame || state.mb_panel.scene != state.framed_mode || panel.instances != state.framed_instances {
        state.framed_mode = state.mb_panel.scene;
        state.framed_instances = panel.instances;
        let bounds =
            crate::view::view_bounds(state.framed_mode, &shown.character_bounds(&state.playback, panel.instances));
        state.camera.set_home(&bounds, a);
        grid = Some(bounds);
    }
    let split = panel.skinning == crate::view::SkinningMode::Split;
    if split != state.was_split {
        // Each view just became half (or twice) as wide: fit the model again.
        state.was_split = split;
        state.camera.frame_home(a);
    }
    if std::mem::take(&mut panel.frame_requested) {
        state.camera.frame_home(a);
    }
    if std::mem::take(&mut panel.reset_requested) {
        state.camera.reset(a);
    }
    grid
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_viewer_locks_the_feet_as_the_headless_path_does() {
        let scene = crate::scene::import_slice(&crate::assets::character::character(), "sinew.glb", None).unwrap();
        let model = Model::from_scene(scene);
        let scene = &model.scene;
        let playback = Playback { clip: Some(0), time: 0.22, ..Playback::default() };
        let mut cache = None;
        let mut viewer = Instance::new(scene);
        viewer.pose_at(scene, playback.clip, playback.time, playback.blend);
        let clip_pose = viewer.globals.clone();
        lock_feet(&mut cache, &model, &mut viewer, 0, &playback);
        let (_, _, plan) = cache.as_ref().expect("the character has feet");
        let mut headless = Instance::new(scene);
        headless.pose_at(scene, Some(0), 0.22, playback.blend);
        headless.apply_foot_lock(scene, plan, 0.22).unwrap();
        assert_eq!(viewer.globals, headless.globals);
        assert_ne!(viewer.globals, clip_pose, "0.22 s is inside a contact: the lock moves the legs");
    }
}
