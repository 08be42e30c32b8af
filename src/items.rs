//! Item producers: what a posed character is drawn as. The renderer draws [`DrawItem`]s and
//! knows nothing of instances or crowds; this module turns an [`Instance`] (its globals,
//! palettes and morph weights) into the renderer's plain [`NodeDraw`]s, one per mesh node.
//!
//! [`DrawItem`]: crate::render::DrawItem

use glam::Mat4;

use crate::crowd;
use crate::instance::Instance;
use crate::render::{FrameItems, GhostNode, Instances, NodeDraw, Renderer};
use crate::scene::Scene;
use crate::skin::stage::PaletteRange;

/// How [`push_model`] draws the glTF scene.
#[derive(Clone, Copy, Debug)]
pub struct ModelOptions {
    /// Colour skinned meshes by the weights of this joint: (skin, index into its joints).
    pub weight_joint: Option<(usize, usize)>,
    /// Draw every mesh this many times on a square grid, `spacing` apart, all in this pose, in
    /// one instanced draw per primitive (benchmarks).
    pub instances: u32,
    pub spacing: f32,
    /// Moves the whole model (e.g. beside the metaballs).
    pub transform: Mat4,
    /// Translucent in this colour: an onion-skin ghost (see [`crate::motion::ghosts`]).
    pub tint: Option<[f32; 4]>,
}

impl Default for ModelOptions {
    fn default() -> Self {
        Self { weight_joint: None, instances: 1, spacing: 0.0, transform: Mat4::IDENTITY, tint: None }
    }
}

/// Adds the glTF scene's primitives as `instance` poses and skins them (its palettes from
/// the skin stage and its morph weights), one item per primitive; with `opts.instances > 1`
/// each item is one instanced draw of every copy (all in this pose, on the crowd's grid).
pub fn push_model(
    renderer: &Renderer,
    frame: &mut FrameItems,
    scene: &Scene,
    instance: &Instance,
    opts: &ModelOptions,
) {
    let instances = opts.instances.max(1);
    let base = frame.palettes.push_instances([instance.palettes.lbs.as_slice()], [instance.palettes.dqs.as_slice()]);
    for node in scene.mesh_nodes() {
        let skin = instance
            .palette_ranges
            .get(node)
            .copied()
            .flatten()
            .map(|r| PaletteRange { offset: base.offset + r.offset });
        let transform = opts.transform * instance.globals[node];
        let models = frame.instance_models.len() as u32;
        let copies = (instances > 1).then_some(Instances { first: 0, count: instances, models, palette_stride: 0 });
        if instances > 1 {
            let grid = crowd::grid_placements(instances as usize, opts.spacing);
            frame.instance_models.extend(grid.map(|p| p * transform));
        }
        let morph = instance.morph.get(node).map_or(&[][..], Vec::as_slice);
        let weight_joint = opts.weight_joint.filter(|_| opts.tint.is_none());
        let draw = NodeDraw { node, transform, skin, instances: copies, morph, weight_joint, tint: opts.tint };
        renderer.push_node(frame, scene, draw);
    }
}

/// Adds onion-skin ghosts (posed instances and their tints) as one instanced, translucent draw
/// per primitive of each mesh node ([`Renderer::push_ghosts`]): their palettes follow one
/// another in the frame, so ghost `i`'s joints are `i` palettes after the first's. `transform`
/// moves them all, as [`ModelOptions::transform`] moves the model.
pub fn push_ghosts(
    renderer: &Renderer,
    frame: &mut FrameItems,
    scene: &Scene,
    ghosts: &[(Instance, [f32; 4])],
    transform: Mat4,
) {
    let Some((first, _)) = ghosts.first() else { return };
    let stride = first.palettes.lbs.len();
    if ghosts.iter().any(|(g, _)| g.palettes.lbs.len() != stride || g.palettes.dqs.len() != first.palettes.dqs.len()) {
        // Not one scene's instances: one instanced draw cannot index their palettes.
        return;
    }
    let lbs = ghosts.iter().map(|(g, _)| g.palettes.lbs.as_slice());
    let base = frame.palettes.push_instances(lbs, ghosts.iter().map(|(g, _)| g.palettes.dqs.as_slice()));
    let tints: Vec<[f32; 4]> = ghosts.iter().map(|(_, t)| *t).collect();
    let mut transforms = Vec::with_capacity(ghosts.len());
    for node in scene.mesh_nodes() {
        let skin =
            first.palette_ranges.get(node).copied().flatten().map(|r| PaletteRange { offset: base.offset + r.offset });
        transforms.clear();
        transforms.extend(ghosts.iter().map(|(g, _)| transform * g.globals[node]));
        let morph: Vec<&[f32]> = ghosts.iter().map(|(g, _)| g.morph.get(node).map_or(&[][..], Vec::as_slice)).collect();
        let draw = GhostNode {
            node,
            skin,
            palette_stride: stride as u32,
            transforms: &transforms,
            morph: &morph,
            tints: &tints,
        };
        renderer.push_ghosts(frame, scene, &draw);
    }
}

/// Adds a trail's lines (see [`crate::motion::trail::lines`]), drawn over everything.
pub fn push_trails(
    renderer: &mut Renderer,
    gpu: &crate::render::Gpu,
    frame: &mut FrameItems,
    trails: &[crate::motion::trail::Trail],
    tick: f32,
    scratch: &mut Vec<crate::render::LineVertex>,
) {
    scratch.clear();
    for t in trails {
        crate::motion::trail::lines(t, tick, scratch);
    }
    renderer.push_trail_lines(gpu, frame, scratch);
}
