//! Step 4 of a frame: what the 3D view shows this frame, as the renderer's items — the
//! character (or its crowd), the metaballs, the grid and the overlays. Each producer adds
//! its own items; a new thing on screen is one more producer here.

use glam::Vec3;

use crate::crowd;
use crate::items::{self, ModelOptions};
use crate::render::{FrameItems, Gpu, LineVertex, Renderer};
use crate::skeleton;
use crate::view::{self, SkinningMode};

use super::metaballs::{self, MetaballMeshes, MetaballsRun};
use super::shown::Shown;
use super::state::ViewerState;

/// What building a frame's items keeps between frames, so it does not allocate.
#[derive(Default)]
pub struct Scratch {
    pub items: FrameItems,
    overlay: Vec<LineVertex>,
    trail_lines: Vec<LineVertex>,
    collider_lines: Vec<LineVertex>,
    /// The selected rig-check finding's vertices this frame (world) and their dots.
    pub highlight_points: Vec<Vec3>,
    highlight_dots: Vec<LineVertex>,
}

/// The GPU side the producers upload into.
pub struct Target<'a> {
    pub gpu: &'a Gpu,
    pub renderer: &'a mut Renderer,
    pub meshes: &'a mut MetaballMeshes,
}

/// Builds this frame's items into `scratch.items`; true when the panels showed something
/// stale this frame (one more frame is due).
pub fn build(
    state: &mut ViewerState,
    shown: &mut Shown,
    mb: &mut MetaballsRun,
    scratch: &mut Scratch,
    target: Target,
    dt: f32,
) -> bool {
    let items = &mut scratch.items;
    items.clear();
    items.dqs_blend = state.panel.dqs_blend;
    items.ignore_dqs_maps = !state.panel.use_dqs_map;
    let mode = state.mb_panel.scene;
    let character = shown.character_bounds(&state.playback, state.panel.instances);
    items.shadows = state.panel.shadows;
    if mode.shows_character() {
        // The key light's shadow is fitted to the character (or crowd) over its clip.
        items.shadow_focus = Some(character);
        crate::render::shadow::frame_lights(&shown.model.scene, &shown.instance.globals, &mut items.lights);
        push_character(state, shown, target.renderer, items, dt);
        push_ghosts(state, shown, target.renderer, items);
    }
    let mut stale = false;
    if mode.shows_metaballs() {
        let playing = state.playback.playing;
        let (mesh, changed) = mb.step(&mut state.mb_panel, playing, dt, (target.gpu, target.renderer, target.meshes));
        stale = changed;
        items.items.push(metaballs::item(mesh, view::metaball_transform(mode, &character), &state.mb_panel));
    }
    push_overlays(state, shown, scratch, target.gpu, target.renderer);
    push_ik_handles(state, shown, target.gpu, target.renderer, &mut scratch.items);
    stale
}

/// The character: the one the timeline poses, or a crowd of copies each at its own phase.
fn push_character(state: &ViewerState, shown: &mut Shown, renderer: &Renderer, items: &mut FrameItems, dt: f32) {
    let panel = &state.panel;
    let weight = panel.weight_view.then_some(panel.weight_joint);
    let count = panel.instances.clamp(1, crowd::MAX_INSTANCES);
    let clip = state.playback.clip.filter(|_| count > 1);
    let Shown { model, instance, crowd: slot, ik, .. } = shown;
    match clip.and_then(|c| super::shown::crowd_for(slot, model, c, count)) {
        Some(c) => {
            // Every instance keeps its own phase and follows the timeline's speed and pause.
            let playback = &state.playback;
            let step = if playback.playing { dt.min(0.1) * playback.speed } else { 0.0 };
            c.step(step, 2, panel.skinning != SkinningMode::Lbs);
            // With IK goals pinned, each copy is posed and solved on its own (viewer::ik).
            let times: Vec<f32> = (0..c.len()).map(|k| c.sampler.time(k)).collect();
            if let Some(copies) = super::ik::crowd(&panel.ik, ik, &model.scene, c.clip, &times, playback.blend) {
                for ((copy, _), place) in copies.iter().zip(&c.placements) {
                    let opts = ModelOptions { weight_joint: weight, transform: *place, ..ModelOptions::default() };
                    items::push_model(renderer, items, &model.scene, copy, &opts);
                }
                return;
            }
            let transform = instance.globals[c.mesh_node];
            c.push(renderer, items, &model.scene, transform, weight);
        }
        None => {
            let opts = ModelOptions { weight_joint: weight, ..ModelOptions::default() };
            items::push_model(renderer, items, &model.scene, instance, &opts);
        }
    }
}

/// Onion-skin ghosts of the single character (a crowd's copies each have their own time),
/// translucent after it; the motion step also samples the trails drawn with the overlays.
fn push_ghosts(state: &ViewerState, shown: &mut Shown, renderer: &Renderer, items: &mut FrameItems) {
    if state.panel.instances > 1 {
        return;
    }
    let Shown { model, motion, springs, .. } = shown;
    let skin = (state.panel.skinning, state.panel.dqs_blend, !state.panel.use_dqs_map);
    let springs = (&*springs, state.panel.springs_on.then_some(&state.panel.springs));
    motion.step(&state.panel.motion, &state.panel.ik, &state.playback, &model.scene, skin, springs);
    items::push_ghosts(renderer, items, &model.scene, &motion.ghosts, glam::Mat4::IDENTITY);
}

/// The ground grid, the solid skeleton, the motion trails, and the clicked rig-check
/// finding's vertices skinned at this frame's pose, over everything (in that order: the dots
/// stay in front).
fn push_overlays(state: &ViewerState, shown: &Shown, scratch: &mut Scratch, gpu: &Gpu, renderer: &mut Renderer) {
    let panel = &state.panel;
    let items = &mut scratch.items;
    if panel.show_grid {
        renderer.push_grid(items);
    }
    scratch.overlay.clear();
    if panel.show_skeleton {
        let weight = panel.weight_view.then_some(panel.weight_joint);
        skeleton::skeleton_solids(&shown.markers, state.camera.scene_radius, weight, &mut scratch.overlay);
    }
    renderer.push_overlay_solids(gpu, items, &scratch.overlay);
    scratch.collider_lines.clear();
    if panel.springs.show_colliders && state.mb_panel.scene.shows_character() && panel.instances <= 1 {
        super::colliders::wire(&shown.model.scene, &shown.instance.globals, &mut scratch.collider_lines);
        renderer.push_overlay(gpu, items, &scratch.collider_lines);
    }
    let trails = shown.motion.trails();
    if state.mb_panel.scene.shows_character() && panel.instances <= 1 && !trails.is_empty() {
        let tick = crate::motion::trail::tick_size(state.camera.scene_radius);
        items::push_trails(renderer, gpu, items, trails, tick, &mut scratch.trail_lines);
    }
    let selected = panel.rig_selected.and_then(|i| panel.rig_findings.get(i));
    // (A crowd's copies each have their own pose: the highlight is for the single model.)
    let single = state.mb_panel.scene.shows_character() && panel.instances <= 1;
    match selected.and_then(|f| f.vertices.as_ref()).filter(|_| single) {
        Some(v) => {
            let points = &mut scratch.highlight_points;
            let (scene, instance) = (&shown.model.scene, &shown.instance);
            crate::highlight::points(scene, instance, v, panel.skinning, panel.dqs_blend, !panel.use_dqs_map, points);
            let view_height = state.view_rects()[0][3];
            crate::highlight::dots(points, &state.camera, view_height, &mut scratch.highlight_dots);
            renderer.push_highlight(gpu, items, &scratch.highlight_dots);
        }
        None => scratch.highlight_points.clear(),
    }
}

/// The IK handles (see [`super::ik`]), placed for this frame's camera and drawn over
/// everything, while the IK panel is open and the character is shown.
fn push_ik_handles(state: &ViewerState, shown: &mut Shown, gpu: &Gpu, renderer: &mut Renderer, items: &mut FrameItems) {
    if !state.mb_panel.scene.shows_character() {
        shown.ik.handles.clear();
    }
    let rects = state.view_rects();
    super::ik::project(&mut shown.ik, &state.camera, &rects, state.mouse);
    let markers = super::ik::markers(&mut shown.ik, &state.panel.ik, &state.camera, rects[0][3]);
    renderer.push_handles(gpu, items, markers);
}
