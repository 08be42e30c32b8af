//! A loaded model: the imported scene plus what every view of it needs (the current pose,
//! its node globals, and bounds for framing).

use std::path::{Path, PathBuf};

use glam::Mat4;

use crate::anim::blend::{self, Layer};
use crate::anim::pose;
use crate::anim::sample::{self, RotationBlend, SampleContext};
use crate::scene::{self, Aabb, ImportError, Scene, Transform};
use crate::skin;

pub struct Model {
    pub scene: Scene,
    pub path: Option<PathBuf>,
    /// Local transform of every node in the current pose.
    pub local: Vec<Transform>,
    /// Global matrix of every node in the current pose.
    pub globals: Vec<Mat4>,
    /// Morph target weights of every node in the current pose (empty for nodes whose mesh has
    /// no targets): the mesh's defaults, then the clip's weight track where it has one.
    pub morph: Vec<Vec<f32>>,
    /// World bounds of the rest pose and of the first clip over its length (what framing uses).
    pub bounds: Aabb,
    /// One sampling context per clip, so playback keeps its key cursors.
    contexts: Vec<SampleContext>,
    /// Every node's rest transform, and one sampled pose per blend layer (kept between frames).
    rest: Vec<Transform>,
    layer_poses: Vec<Vec<Transform>>,
}

impl Model {
    pub fn load(path: &Path) -> Result<Self, ImportError> {
        Self::load_with(path, scene::ImportOptions::default())
    }

    /// [`Model::load`] with import options (what else the file may read).
    pub fn load_with(path: &Path, options: scene::ImportOptions) -> Result<Self, ImportError> {
        let scene = scene::import_file_with(path, options)?;
        let mut m = Self::from_scene(scene);
        m.path = Some(path.to_path_buf());
        Ok(m)
    }

    pub fn from_scene(scene: Scene) -> Self {
        let contexts = scene.clips.iter().map(SampleContext::new).collect();
        let mut m = Self {
            local: pose::rest_pose(&scene),
            rest: pose::rest_pose(&scene),
            layer_poses: Vec::new(),
            morph: Vec::new(),
            scene,
            path: None,
            globals: Vec::new(),
            bounds: Aabb::EMPTY,
            contexts,
        };
        m.pose_at(None, 0.0, RotationBlend::Slerp);
        let mut bounds = skin::world_bounds(&skin::posed_world(&m.scene, &m.globals));
        if let Some(clip) = m.scene.clips.first() {
            let duration = clip.duration;
            for k in 0..=8 {
                m.pose_at(Some(0), duration * k as f32 / 8.0, RotationBlend::Slerp);
                let b = skin::world_bounds(&skin::posed_world(&m.scene, &m.globals));
                if !b.is_empty() {
                    bounds.extend(b.min);
                    bounds.extend(b.max);
                }
            }
        }
        m.bounds = bounds;
        m.pose_at(m.scene.clips.first().map(|_| 0), 0.0, RotationBlend::Slerp);
        m
    }

    /// Poses the model: rest transforms, then `clip` sampled at `time` (clip seconds), then
    /// globals. Allocates nothing once the buffers exist.
    pub fn pose_at(&mut self, clip: Option<usize>, time: f32, blend: RotationBlend) {
        self.local.clear();
        self.local.extend(self.scene.nodes.iter().map(|n| n.rest));
        if let Some(c) = clip.filter(|&c| c < self.scene.clips.len()) {
            sample::sample_clip(&self.scene.clips[c], time, &mut self.contexts[c], blend, &mut self.local);
        }
        pose::global_matrices(&self.scene, &self.local, &mut self.globals);
        let layer = clip.map(|c| Layer { clip: c, time, weight: 1.0 });
        self.pose_morph(layer.as_slice());
    }

    /// Morph weights for `layers`: each layer's weight track (or the mesh defaults where the
    /// clip has none) weighted like the poses, the defaults filling what is left below 1.
    fn pose_morph(&mut self, layers: &[Layer]) {
        let scene = &self.scene;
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
            for l in layers.iter().filter(|l| l.weight > 0.0 && l.weight.is_finite()) {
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

    /// Poses the model from weighted clip layers (see [`crate::anim::blend`]): each layer's
    /// clip sampled at its time over the rest pose, the poses blended, then globals. One layer
    /// of weight 1 gives what [`Model::pose_at`] gives.
    pub fn pose_layers(&mut self, layers: &[Layer], blend: RotationBlend) {
        self.layer_poses.resize_with(layers.len().max(self.layer_poses.len()), Vec::new);
        for (l, pose) in layers.iter().zip(self.layer_poses.iter_mut()) {
            pose.clear();
            pose.extend_from_slice(&self.rest);
            if let Some(clip) = self.scene.clips.get(l.clip) {
                sample::sample_clip(clip, l.time, &mut self.contexts[l.clip], blend, pose);
            }
        }
        let weighted: Vec<(f32, &[Transform])> =
            layers.iter().zip(&self.layer_poses).map(|(l, p)| (l.weight, p.as_slice())).collect();
        blend::blend_poses(&weighted, &self.rest, &mut self.local);
        pose::global_matrices(&self.scene, &self.local, &mut self.globals);
        self.pose_morph(layers);
    }

    /// Finds a joint as (skin, index in its joints): by node name in any skin, else by index
    /// into skin 0.
    pub fn find_joint(&self, name_or_index: &str) -> Option<(usize, usize)> {
        let s = &self.scene;
        s.skins
            .iter()
            .enumerate()
            .find_map(|(si, skin)| skin.joints.iter().position(|&n| s.nodes[n].name == name_or_index).map(|j| (si, j)))
            .or_else(|| {
                let j = name_or_index.parse::<usize>().ok()?;
                (j < s.skins.first()?.joints.len()).then_some((0, j))
            })
    }

    /// Finds a clip by exact name, else by index.
    pub fn find_clip(&self, name_or_index: &str) -> Option<usize> {
        self.scene
            .clips
            .iter()
            .position(|c| c.name == name_or_index)
            .or_else(|| name_or_index.parse::<usize>().ok().filter(|&i| i < self.scene.clips.len()))
    }
}
