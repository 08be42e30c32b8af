//! The skin stage: pose → joint palettes for the GPU, once per frame, for every skinned mesh
//! node: matrices for LBS and, when a view needs them, dual quaternions (with the scale part)
//! for DQS. The renderer only uploads what this builds.

use glam::Mat4;

use super::dqs::{self, GpuJointDq};
use crate::scene::Scene;

/// Joint matrices of `skin` as seen from `mesh_node`, from every node's global matrix:
/// `inverse(global(mesh node)) · global(joint) · inverseBindMatrix(joint)` (glTF), so skinned
/// positions come out in the mesh node's space. `out` is resized to the joint count.
pub fn joint_palette(scene: &Scene, skin: usize, mesh_node: usize, globals: &[Mat4], out: &mut Vec<Mat4>) {
    let skin = &scene.skins[skin];
    let inv_mesh = globals[mesh_node].inverse();
    out.clear();
    out.extend(skin.joints.iter().zip(&skin.inverse_bind).map(|(&j, ibm)| inv_mesh * globals[j] * *ibm));
}

/// Where one skin's joints start in the palettes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PaletteRange {
    pub offset: u32,
}

/// Joint palettes of one frame; buffers are kept between frames.
#[derive(Clone, Default)]
pub struct Palettes {
    /// Joint matrices (LBS).
    pub lbs: Vec<Mat4>,
    /// Joint dual quaternions + scale (DQS), parallel to `lbs` when built.
    pub dqs: Vec<GpuJointDq>,
    scratch: Vec<Mat4>,
}

impl Palettes {
    pub fn clear(&mut self) {
        self.lbs.clear();
        self.dqs.clear();
    }

    /// Appends the palette of `skin` as used by `mesh_node` in the pose `globals`; builds the
    /// dual quaternions too when `with_dqs`.
    pub fn push_skin(
        &mut self,
        scene: &Scene,
        skin: usize,
        mesh_node: usize,
        globals: &[Mat4],
        with_dqs: bool,
    ) -> PaletteRange {
        joint_palette(scene, skin, mesh_node, globals, &mut self.scratch);
        let offset = self.lbs.len() as u32;
        self.lbs.extend_from_slice(&self.scratch);
        if with_dqs {
            // Keep the two palettes parallel even if an earlier skin was pushed without DQS.
            self.dqs.resize(offset as usize, dqs::JointDq::IDENTITY.to_gpu());
            self.dqs.extend(self.scratch.iter().map(|m| dqs::joint_dq(*m).to_gpu()));
        }
        PaletteRange { offset }
    }

    /// The skin stage for one pose: appends the palette of every skinned mesh node of `scene`
    /// in the pose `globals` (with the DQS joints when `with_dqs`) and records in `ranges`,
    /// indexed by node, where each starts (None for nodes without a skinned mesh).
    pub fn push_pose(
        &mut self,
        scene: &Scene,
        globals: &[Mat4],
        with_dqs: bool,
        ranges: &mut Vec<Option<PaletteRange>>,
    ) {
        ranges.clear();
        ranges.resize(scene.nodes.len(), None);
        for node in scene.mesh_nodes() {
            if let Some(s) = scene.nodes[node].skin {
                ranges[node] = Some(self.push_skin(scene, s, node, globals, with_dqs));
            }
        }
    }

    /// The joint matrices of `range` for `skin` (its joint count long).
    pub fn lbs_of(&self, scene: &Scene, skin: usize, range: PaletteRange) -> &[Mat4] {
        let start = range.offset as usize;
        &self.lbs[start..start + scene.skins[skin].joints.len()]
    }

    /// Appends many instances' palettes at once (instance-major runs, e.g. one per thread of
    /// a crowd) and their DQS joints when there are any; identity joints fill what the DQS
    /// runs leave out, so the two palettes stay parallel.
    pub fn push_instances<'a>(
        &mut self,
        lbs: impl IntoIterator<Item = &'a [Mat4]>,
        dqs: impl IntoIterator<Item = &'a [GpuJointDq]>,
    ) -> PaletteRange {
        let offset = self.lbs.len();
        for run in lbs {
            self.lbs.extend_from_slice(run);
        }
        let mut dqs = dqs.into_iter().filter(|r| !r.is_empty()).peekable();
        // Without DQS joints (an LBS frame) the DQS palette stays as short as it was.
        if dqs.peek().is_some() {
            self.dqs.resize(offset, dqs::JointDq::IDENTITY.to_gpu());
            for run in dqs {
                self.dqs.extend_from_slice(run);
            }
            self.dqs.resize(self.lbs.len(), dqs::JointDq::IDENTITY.to_gpu());
        }
        PaletteRange { offset: offset as u32 }
    }
}
