//! A loaded model: the imported scene plus what every view of it needs (pose globals, bounds).

use std::path::{Path, PathBuf};

use glam::Mat4;

use crate::anim::pose;
use crate::scene::{self, Aabb, ImportError, Scene};
use crate::skin;

pub struct Model {
    pub scene: Scene,
    pub path: Option<PathBuf>,
    /// Global matrix of every node in the current pose.
    pub globals: Vec<Mat4>,
    /// World bounds of the rest pose (what framing uses).
    pub bounds: Aabb,
}

impl Model {
    pub fn load(path: &Path) -> Result<Self, ImportError> {
        let scene = scene::import_file(path)?;
        let mut m = Self::from_scene(scene);
        m.path = Some(path.to_path_buf());
        Ok(m)
    }

    pub fn from_scene(scene: Scene) -> Self {
        let mut globals = Vec::new();
        pose::global_matrices(&scene, &pose::rest_pose(&scene), &mut globals);
        let bounds = skin::world_bounds(&skin::posed_world(&scene, &globals));
        Self { scene, path: None, globals, bounds }
    }
}
