//! Pose → global matrices → joint palettes.
//!
//! A pose is one local [`Transform`] per node. Globals are computed in one pass over
//! [`Scene::order`] (parents first). Joint matrices follow the glTF definition
//! `inverse(global(mesh node)) · global(joint) · inverseBindMatrix(joint)`, so skinned
//! positions come out in the mesh node's space and the mesh node's global places them.

use glam::Mat4;

use crate::scene::{Scene, Transform};

/// The rest pose: every node's own transform from the file.
pub fn rest_pose(scene: &Scene) -> Vec<Transform> {
    scene.nodes.iter().map(|n| n.rest).collect()
}

/// Global (world) matrices for every node from local transforms; `out` is resized as needed.
pub fn global_matrices(scene: &Scene, local: &[Transform], out: &mut Vec<Mat4>) {
    out.resize(scene.nodes.len(), Mat4::IDENTITY);
    for &i in &scene.order {
        let node = &scene.nodes[i];
        // glTF forbids animating matrix nodes, so a kept matrix is always the rest one.
        let m = node.rest_matrix.unwrap_or_else(|| local[i].to_mat4());
        out[i] = match node.parent {
            Some(p) => out[p] * m,
            None => m,
        };
    }
}

/// Joint matrices of `skin` as seen from `mesh_node`; `out` is resized to the joint count.
pub fn joint_palette(scene: &Scene, skin: usize, mesh_node: usize, globals: &[Mat4], out: &mut Vec<Mat4>) {
    let skin = &scene.skins[skin];
    let inv_mesh = globals[mesh_node].inverse();
    out.clear();
    out.extend(
        skin.joints
            .iter()
            .zip(&skin.inverse_bind)
            .map(|(&j, ibm)| inv_mesh * globals[j] * *ibm),
    );
}
