//! One character's per-instance state over a shared asset ([`crate::model::Model`]'s scene):
//! the clip layers it was last posed with, its pose (local transforms, node globals, morph
//! weights) and its joint palettes from the skin stage. Many instances of one asset are a
//! crowd (whose packed, SIMD form is [`crate::crowd`]); several layers of one instance are a
//! blend. Nothing here owns the scene: every call takes it.

use glam::{Mat3, Mat4};

use crate::anim::blend::{self, Layer};
use crate::anim::pose;
use crate::anim::sample::{self, RotationBlend, SampleContext};
use crate::scene::{Scene, Transform};
use crate::skin::stage::{PaletteRange, Palettes};
use crate::skin::{self, PosedPrimitive, Skinning};

#[derive(Clone)]
pub struct Instance {
    /// The layers of the last pose (one of weight 1 for a single clip; empty: rest pose).
    pub layers: Vec<Layer>,
    /// Local transform of every node in the current pose.
    pub local: Vec<Transform>,
    /// The general 3×3 linear part of nodes whose local matrix the matrix-lerp rotation blend
    /// made more than rotation and scale (indexed by node, `T · linear · S`); empty when the
    /// pose used another blend. `globals` already include it.
    pub linear: Vec<Option<Mat3>>,
    /// Global matrix of every node in the current pose.
    pub globals: Vec<Mat4>,
    /// Morph target weights of every node in the current pose (empty for nodes whose mesh has
    /// no targets): the mesh's defaults, then the clips' weight tracks where they have one.
    pub morph: Vec<Vec<f32>>,
    /// Joint palettes of the current pose (LBS matrices and DQS joints), from the skin stage.
    pub palettes: Palettes,
    /// Where each node's palette starts in `palettes` (indexed by node; None: not skinned).
    pub palette_ranges: Vec<Option<PaletteRange>>,
    /// One sampling context per clip, so playback keeps its key cursors.
    contexts: Vec<SampleContext>,
    /// Every node's rest transform, and one sampled pose per blend layer (kept between frames).
    rest: Vec<Transform>,
    layer_poses: Vec<Vec<Transform>>,
    /// Each layer's general linear parts (matrix lerp only).
    layer_linear: Vec<Vec<Option<Mat3>>>,
}

impl Instance {
    /// An instance of `scene` in its rest pose.
    pub fn new(scene: &Scene) -> Self {
        let mut i = Self {
            layers: Vec::new(),
            local: pose::rest_pose(scene),
            linear: Vec::new(),
            globals: Vec::new(),
            morph: Vec::new(),
            palettes: Palettes::default(),
            palette_ranges: Vec::new(),
            contexts: scene.clips.iter().map(SampleContext::new).collect(),
            rest: pose::rest_pose(scene),
            layer_poses: Vec::new(),
            layer_linear: Vec::new(),
        };
        i.pose_at(scene, None, 0.0, RotationBlend::Slerp);
        i
    }

    /// Poses the instance: rest transforms, then `clip` sampled at `time` (clip seconds),
    /// then globals. Allocates nothing once the buffers exist.
    pub fn pose_at(&mut self, scene: &Scene, clip: Option<usize>, time: f32, blend: RotationBlend) {
        self.local.clear();
        self.local.extend_from_slice(&self.rest);
        self.layers.clear();
        self.linear.clear();
        let general = blend.is_general_linear();
        if general {
            self.linear.resize(scene.nodes.len(), None);
        }
        if let Some(c) = clip.filter(|&c| c < scene.clips.len()) {
            let (clip, ctx) = (&scene.clips[c], &mut self.contexts[c]);
            if general {
                sample::sample_clip_linear(clip, time, ctx, blend, &mut self.local, &mut self.linear);
            } else {
                sample::sample_clip(clip, time, ctx, blend, &mut self.local);
            }
            self.layers.push(Layer { clip: c, time, weight: 1.0 });
        }
        if general {
            pose::global_matrices_linear(scene, &self.local, &self.linear, &mut self.globals);
        } else {
            pose::global_matrices(scene, &self.local, &mut self.globals);
        }
        self.pose_morph(scene);
        self.skin(scene);
    }

    /// Poses the instance from weighted clip layers (see [`crate::anim::blend`]): each
    /// layer's clip sampled at its time over the rest pose, the poses blended, then globals.
    /// One layer of weight 1 gives what [`Instance::pose_at`] gives.
    pub fn pose_layers(&mut self, scene: &Scene, layers: &[Layer], blend: RotationBlend) {
        let general = blend.is_general_linear();
        let n = layers.len().max(self.layer_poses.len());
        self.layer_poses.resize_with(n, Vec::new);
        self.layer_linear.resize_with(n, Vec::new);
        for ((l, pose), lin) in layers.iter().zip(self.layer_poses.iter_mut()).zip(self.layer_linear.iter_mut()) {
            pose.clear();
            pose.extend_from_slice(&self.rest);
            lin.clear();
            lin.resize(if general { scene.nodes.len() } else { 0 }, None);
            if let Some(clip) = scene.clips.get(l.clip) {
                sample::sample_clip_linear(clip, l.time, &mut self.contexts[l.clip], blend, pose, lin);
            }
        }
        let weighted: Vec<(f32, &[Transform])> =
            layers.iter().zip(&self.layer_poses).map(|(l, p)| (l.weight, p.as_slice())).collect();
        blend::blend_poses(&weighted, &self.rest, &mut self.local);
        if general {
            let with_linear: Vec<blend::LinearLayer> =
                weighted.iter().zip(&self.layer_linear).map(|(&(w, p), lin)| (w, p, lin.as_slice())).collect();
            blend::blend_linear(&with_linear, &self.rest, &mut self.linear);
            pose::global_matrices_linear(scene, &self.local, &self.linear, &mut self.globals);
        } else {
            self.linear.clear();
            pose::global_matrices(scene, &self.local, &mut self.globals);
        }
        self.layers.clear();
        self.layers.extend_from_slice(layers);
        self.pose_morph(scene);
        self.skin(scene);
    }

    /// Morph weights for the current layers: each layer's weight track (or the mesh defaults
    /// where the clip has none) weighted like the poses, the defaults filling what is left
    /// below 1.
    fn pose_morph(&mut self, scene: &Scene) {
        self.morph.resize_with(scene.nodes.len(), Vec::new);
        for (node, out) in self.morph.iter_mut().enumerate() {
            out.clear();
            let Some(mesh) = scene.nodes[node].mesh.and_then(|m| scene.meshes.get(m)) else { continue };
            let defaults = &mesh.weights;
            if defaults.is_empty() {
                continue;
            }
            out.resize(defaults.len(), 0.0);
            let mut tmp = defaults.clone();
            let mut total = 0.0f32;
            for l in self.layers.iter().filter(|l| l.weight > 0.0 && l.weight.is_finite()) {
                let Some(clip) = scene.clips.get(l.clip) else { continue };
                tmp.copy_from_slice(defaults);
                sample::sample_weights(clip, l.time, &mut self.contexts[l.clip], node, &mut tmp);
                out.iter_mut().zip(&tmp).for_each(|(o, w)| *o += l.weight * w);
                total += l.weight;
            }
            if total > 1.0 {
                out.iter_mut().for_each(|o| *o /= total);
            } else {
                out.iter_mut().zip(defaults).for_each(|(o, d)| *o += (1.0 - total) * d);
            }
        }
    }

    /// The skin stage on the current pose: the palettes of every skinned mesh node, LBS and
    /// DQS (a few microseconds for a character; crowds take the packed path instead).
    fn skin(&mut self, scene: &Scene) {
        self.palettes.clear();
        self.palettes.push_pose(scene, &self.globals, true, &mut self.palette_ranges);
    }

    /// The IK layer on the current pose (after sampling and blending, before the skin stage):
    /// corrects the locals toward `request`'s goals, then recomputes the globals and the
    /// palettes, so skinning, morphs and export all see the corrected pose. `state` is the
    /// caller's warm start between frames.
    pub fn apply_ik(
        &mut self,
        scene: &Scene,
        request: &crate::ik::layer::IkRequest,
        state: &mut crate::ik::layer::IkState,
    ) -> Result<crate::ik::layer::IkReport, crate::ik::IkError> {
        self.apply_ik_with(scene, request, &crate::ik::layer::IkSettings::default(), state)
    }

    /// [`Instance::apply_ik`] with the solvers' settings (the viewer's IK panel's).
    pub fn apply_ik_with(
        &mut self,
        scene: &Scene,
        request: &crate::ik::layer::IkRequest,
        settings: &crate::ik::layer::IkSettings,
        state: &mut crate::ik::layer::IkState,
    ) -> Result<crate::ik::layer::IkReport, crate::ik::IkError> {
        let report = crate::ik::layer::apply_with(scene, request, settings, state, &mut self.local, &mut self.globals)?;
        self.skin(scene);
        Ok(report)
    }

    /// The foot lock on the current pose, which must be `plan`'s clip at clip time `t`
    /// ([`crate::ik::foot::apply`]), then the palettes again.
    pub fn apply_foot_lock(
        &mut self,
        scene: &Scene,
        plan: &crate::ik::foot::FootPlan,
        t: f32,
    ) -> Result<crate::ik::foot::FootFrame, crate::ik::IkError> {
        let frame = crate::ik::foot::apply(scene, plan, t, &mut self.local, &mut self.globals)?;
        self.skin(scene);
        Ok(frame)
    }

    /// The node constraints (`VRMC_node_constraint`, see [`crate::constraint`]) on the
    /// current pose: after sampling and blending, before the springs read it; then the
    /// palettes again.
    pub fn apply_constraints(&mut self, scene: &Scene, rig: &crate::constraint::ConstraintRig) {
        if rig.is_empty() {
            return;
        }
        rig.apply(scene, &mut self.local, &mut self.globals);
        self.skin(scene);
    }

    /// The spring bones on the current pose (after sampling, blending and IK, before the
    /// skin stage): one step of `dt` seconds of `rig` with this character's `state` (a reset
    /// instead when the state is new or the root teleported), then the palettes again.
    pub fn step_springs(
        &mut self,
        scene: &Scene,
        rig: &crate::spring::SpringRig,
        state: &mut crate::spring::SpringState,
        dt: f64,
    ) {
        rig.step(scene, state, &mut self.local, &mut self.globals, dt);
        self.skin(scene);
    }

    /// The springs put at rest on the current pose (see [`crate::spring::SpringRig::reset`]).
    pub fn reset_springs(
        &mut self,
        scene: &Scene,
        rig: &crate::spring::SpringRig,
        state: &mut crate::spring::SpringState,
    ) {
        rig.reset(scene, state, &mut self.local, &mut self.globals);
        self.skin(scene);
    }

    /// The spring joints given the rotations `state` holds, without a step (a frame that
    /// falls between two steps), then the palettes again.
    pub fn hold_springs(&mut self, scene: &Scene, rig: &crate::spring::SpringRig, state: &crate::spring::SpringState) {
        rig.hold(scene, state, &mut self.local, &mut self.globals);
        self.skin(scene);
    }

    /// Sets nodes' local rotations over the current pose (a pose override: the rotation lab's
    /// gimbal turning a joint), then recomputes the globals and the palettes. A node past the
    /// scene is left out; a matrix-lerp pose keeps its general linear parts elsewhere.
    pub fn override_rotations(&mut self, scene: &Scene, rotations: &[(usize, glam::Quat)]) {
        let mut any = false;
        for &(node, q) in rotations {
            let Some(t) = self.local.get_mut(node) else { continue };
            t.rotation = q;
            if let Some(l) = self.linear.get_mut(node) {
                *l = None;
            }
            any = true;
        }
        if !any {
            return;
        }
        if self.linear.is_empty() {
            pose::global_matrices(scene, &self.local, &mut self.globals);
        } else {
            pose::global_matrices_linear(scene, &self.local, &self.linear, &mut self.globals);
        }
        self.skin(scene);
    }

    /// Node `node`'s joint matrices in the current pose; None when it has no skinned mesh.
    pub fn palette_of(&self, scene: &Scene, node: usize) -> Option<&[Mat4]> {
        let range = (*self.palette_ranges.get(node)?)?;
        Some(self.palettes.lbs_of(scene, scene.nodes[node].skin?, range))
    }

    /// The CPU reference of the current pose: every primitive morphed, skinned and placed in
    /// world space (see [`skin::posed_world_morphed`]).
    pub fn posed_world(&self, scene: &Scene, skinning: Skinning) -> Vec<PosedPrimitive> {
        skin::posed_world_morphed(scene, &self.globals, &self.morph, skinning)
    }
}
