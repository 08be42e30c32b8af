//! A loaded model: the shared asset — the imported scene, where it came from, and bounds for
//! framing. What one character does with it (clip layers, pose, palettes) is an
//! [`Instance`]; the renderer keeps the GPU meshes.

use std::path::{Path, PathBuf};

use crate::anim::sample::RotationBlend;
use crate::instance::Instance;
use crate::scene::{self, Aabb, ImportError, Scene};
use crate::skin;

pub struct Model {
    pub scene: Scene,
    pub path: Option<PathBuf>,
    /// World bounds of the rest pose and of the first clip over its length (what framing uses).
    pub bounds: Aabb,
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
        let mut instance = Instance::new(&scene);
        let mut bounds = skin::world_bounds(&skin::posed_world(&scene, &instance.globals));
        if let Some(clip) = scene.clips.first() {
            let duration = clip.duration;
            for k in 0..=8 {
                instance.pose_at(&scene, Some(0), duration * k as f32 / 8.0, RotationBlend::Slerp);
                let b = skin::world_bounds(&skin::posed_world(&scene, &instance.globals));
                if !b.is_empty() {
                    bounds.extend(b.min);
                    bounds.extend(b.max);
                }
            }
        }
        Self { scene, path: None, bounds }
    }

    /// An instance of this model in the pose of its first clip at 0 (the rest pose without
    /// clips): what a viewer shows first.
    pub fn instance(&self) -> Instance {
        let mut i = Instance::new(&self.scene);
        i.pose_at(&self.scene, self.scene.clips.first().map(|_| 0), 0.0, RotationBlend::Slerp);
        i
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
