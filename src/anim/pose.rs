//! Pose → global matrices → joint palettes.
//!
//! A pose is one local [`Transform`] per node. Globals are computed in one pass over
//! [`Scene::order`] (parents first). Joint matrices follow the glTF definition
//! `inverse(global(mesh node)) · global(joint) · inverseBindMatrix(joint)`, so skinned
//! positions come out in the mesh node's space and the mesh node's global places them.
//!
//! [`SkinPlan`] is the fast path for many instances: only the nodes one palette depends on,
//! poses in SIMD-friendly [`SoaTransform`] blocks, `Affine3A` products.

use glam::{Affine3A, Mat3, Mat3A, Mat4, Quat, Vec3, Vec3A, Vec4};

use crate::scene::{Scene, Transform};
/// The joint matrix formula is the skin stage's (skinning sits below posing); posing code
/// reaches it here.
pub use crate::skin::stage::joint_palette;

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

/// [`global_matrices`] for a pose in which some nodes' linear parts are general 3×3 matrices
/// (matrix-lerp rotations, see [`crate::anim::sample::sample_clip_linear`]): node `i`'s local
/// matrix is `T · linear[i] · S` where `linear[i]` is `Some`, `T · R · S` elsewhere (and
/// where `linear` is shorter than the node list). Kept apart from [`global_matrices`] so the
/// usual path does not pay for the lookup.
pub fn global_matrices_linear(scene: &Scene, local: &[Transform], linear: &[Option<Mat3>], out: &mut Vec<Mat4>) {
    out.resize(scene.nodes.len(), Mat4::IDENTITY);
    for &i in &scene.order {
        let node = &scene.nodes[i];
        let m = node.rest_matrix.unwrap_or_else(|| local_matrix(&local[i], linear.get(i).copied().flatten()));
        out[i] = match node.parent {
            Some(p) => out[p] * m,
            None => m,
        };
    }
}

/// `T · L · S` with `L` = `linear`, or the rotation's matrix when `linear` is None (then this
/// is [`Transform::to_mat4`]).
pub fn local_matrix(t: &Transform, linear: Option<Mat3>) -> Mat4 {
    let Some(l) = linear else { return t.to_mat4() };
    Mat4::from_cols(
        (l.x_axis * t.scale.x).extend(0.0),
        (l.y_axis * t.scale.y).extend(0.0),
        (l.z_axis * t.scale.z).extend(0.0),
        t.translation.extend(1.0),
    )
}

// ---- fast path: many instances of one skinned mesh -------------------------------------

/// Marks a slot without a parent in [`SkinPlan`].
const NO_PARENT: u32 = u32::MAX;

/// Four node-local transforms in structure-of-arrays form: lane `i` of every field belongs to
/// the same node. Sampling and TRS → matrix conversion then handle four nodes per instruction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SoaTransform {
    /// Rotation components x, y, z, w.
    pub rotation: [Vec4; 4],
    /// Translation components x, y, z.
    pub translation: [Vec4; 3],
    /// Scale components x, y, z.
    pub scale: [Vec4; 3],
}

impl SoaTransform {
    /// Four identity transforms.
    pub const IDENTITY: Self = Self {
        rotation: [Vec4::ZERO, Vec4::ZERO, Vec4::ZERO, Vec4::ONE],
        translation: [Vec4::ZERO; 3],
        scale: [Vec4::ONE; 3],
    };

    /// Lane `lane` (0..4) as a plain transform.
    pub fn lane(&self, lane: usize) -> Transform {
        let [x, y, z, w] = self.rotation;
        let [tx, ty, tz] = self.translation;
        let [sx, sy, sz] = self.scale;
        Transform {
            translation: Vec3::new(tx[lane], ty[lane], tz[lane]),
            rotation: Quat::from_xyzw(x[lane], y[lane], z[lane], w[lane]),
            scale: Vec3::new(sx[lane], sy[lane], sz[lane]),
        }
    }

    /// Writes `t` into lane `lane` (0..4).
    pub fn set_lane(&mut self, lane: usize, t: &Transform) {
        for (c, v) in self.rotation.iter_mut().zip(t.rotation.to_array()) {
            c[lane] = v;
        }
        for (c, v) in self.translation.iter_mut().zip(t.translation.to_array()) {
            c[lane] = v;
        }
        for (c, v) in self.scale.iter_mut().zip(t.scale.to_array()) {
            c[lane] = v;
        }
    }

    /// The four local matrices `T * R * S`, same formula as [`Transform::to_mat4`] (which
    /// also keeps a non-unit quaternion's scaling, so raw-lerp poses match too).
    #[inline(always)]
    fn write_affines(&self, out: &mut [Affine3A; 4]) {
        let [x, y, z, w] = self.rotation;
        let [sx, sy, sz] = self.scale;
        let (x2, y2, z2) = (x + x, y + y, z + z);
        let (xx, xy, xz) = (x * x2, x * y2, x * z2);
        let (yy, yz, zz) = (y * y2, y * z2, z * z2);
        let (wx, wy, wz) = (w * x2, w * y2, w * z2);
        let one = Vec4::ONE;
        // Columns in SoA form, then one 4x4 transpose each turns them into per-lane columns.
        let cx = Mat4::from_cols((one - (yy + zz)) * sx, (xy + wz) * sx, (xz - wy) * sx, Vec4::ZERO).transpose();
        let cy = Mat4::from_cols((xy - wz) * sy, (one - (xx + zz)) * sy, (yz + wx) * sy, Vec4::ZERO).transpose();
        let cz = Mat4::from_cols((xz + wy) * sz, (yz - wx) * sz, (one - (xx + yy)) * sz, Vec4::ZERO).transpose();
        let [tx, ty, tz] = self.translation;
        let ct = Mat4::from_cols(tx, ty, tz, Vec4::ZERO).transpose();
        for (lane, o) in out.iter_mut().enumerate() {
            *o = Affine3A {
                matrix3: Mat3A::from_cols(
                    Vec3A::from_vec4(cx.col(lane)),
                    Vec3A::from_vec4(cy.col(lane)),
                    Vec3A::from_vec4(cz.col(lane)),
                ),
                translation: Vec3A::from_vec4(ct.col(lane)),
            };
        }
    }
}

/// Everything needed to turn local poses of one skinned mesh node into joint palettes
/// quickly: only the nodes the palette depends on (joints, the mesh node and their
/// ancestors), renumbered as dense *slots* in parents-first order.
#[derive(Clone, Debug)]
pub struct SkinPlan {
    /// Slot → scene node.
    nodes: Vec<usize>,
    /// Slot → parent slot (always smaller) or [`NO_PARENT`].
    parents: Vec<u32>,
    /// Scene node → slot.
    slot_of_node: Vec<Option<u32>>,
    /// Slots whose local matrix is fixed (matrix nodes, which glTF forbids animating).
    fixed: Vec<(u32, Affine3A)>,
    /// Slots from the mesh node's root down to the mesh node.
    mesh_chain: Vec<u32>,
    /// Joint index → slot.
    joints: Vec<u32>,
    inverse_bind: Vec<Affine3A>,
    /// Set when an inverse bind matrix has a non-affine last row; then used as given.
    inverse_bind_mat4: Option<Vec<Mat4>>,
    /// Rest pose in SoA blocks of four slots.
    rest: Vec<SoaTransform>,
}

/// Per-thread working memory for [`SkinPlan::palette`].
#[derive(Clone, Debug, Default)]
pub struct PoseScratch {
    locals: Vec<Affine3A>,
    model: Vec<Affine3A>,
}

impl SkinPlan {
    /// Plans palettes of `skin` drawn by `mesh_node`.
    pub fn new(scene: &Scene, skin: usize, mesh_node: usize) -> Self {
        let sk = &scene.skins[skin];
        let mut needed = vec![false; scene.nodes.len()];
        for &start in sk.joints.iter().chain(std::iter::once(&mesh_node)) {
            let mut n = Some(start);
            while let Some(i) = n {
                if needed[i] {
                    break;
                }
                needed[i] = true;
                n = scene.nodes[i].parent;
            }
        }
        // Parents first: the scene order, then any needed node outside the displayed scene
        // by depth.
        let mut nodes: Vec<usize> = scene.order.iter().copied().filter(|&n| needed[n]).collect();
        let mut seen = vec![false; scene.nodes.len()];
        nodes.iter().for_each(|&n| seen[n] = true);
        let depth = |mut n: usize| {
            let mut d = 0;
            while let Some(p) = scene.nodes[n].parent {
                n = p;
                d += 1;
            }
            d
        };
        let mut rest_nodes: Vec<usize> = (0..scene.nodes.len()).filter(|&n| needed[n] && !seen[n]).collect();
        rest_nodes.sort_by_key(|&n| depth(n));
        nodes.extend(rest_nodes);

        let mut slot_of_node = vec![None; scene.nodes.len()];
        for (s, &n) in nodes.iter().enumerate() {
            slot_of_node[n] = Some(s as u32);
        }
        let parents: Vec<u32> =
            nodes.iter().map(|&n| scene.nodes[n].parent.and_then(|p| slot_of_node[p]).unwrap_or(NO_PARENT)).collect();
        let fixed = nodes
            .iter()
            .enumerate()
            .filter_map(|(s, &n)| scene.nodes[n].rest_matrix.map(|m| (s as u32, Affine3A::from_mat4(m))))
            .collect();
        let mut mesh_chain = Vec::new();
        let mut n = Some(mesh_node);
        while let Some(i) = n {
            mesh_chain.push(slot_of_node[i].unwrap());
            n = scene.nodes[i].parent;
        }
        mesh_chain.reverse();
        let joints = sk.joints.iter().map(|&j| slot_of_node[j].unwrap()).collect();
        let affine = |m: &Mat4| m.row(3).abs_diff_eq(Vec4::W, 1e-6);
        let inverse_bind = sk.inverse_bind.iter().map(|m| Affine3A::from_mat4(*m)).collect();
        let inverse_bind_mat4 = (!sk.inverse_bind.iter().all(affine)).then(|| sk.inverse_bind.clone());
        let mut rest = vec![SoaTransform::IDENTITY; nodes.len().div_ceil(4)];
        for (s, &n) in nodes.iter().enumerate() {
            rest[s / 4].set_lane(s % 4, &scene.nodes[n].rest);
        }
        Self { nodes, parents, slot_of_node, fixed, mesh_chain, joints, inverse_bind, inverse_bind_mat4, rest }
    }

    /// Number of slots (nodes the palette depends on).
    pub fn slot_count(&self) -> usize {
        self.nodes.len()
    }

    /// Number of joints, i.e. the palette length.
    pub fn joint_count(&self) -> usize {
        self.joints.len()
    }

    /// Scene node of each slot.
    pub fn slot_nodes(&self) -> &[usize] {
        &self.nodes
    }

    /// Slot of a scene node, `None` when the palette does not depend on it.
    pub fn slot_of_node(&self, node: usize) -> Option<usize> {
        self.slot_of_node.get(node).copied().flatten().map(|s| s as usize)
    }

    /// The rest pose as SoA blocks (`slot_count().div_ceil(4)` of them): the starting value of
    /// a pose buffer that [`crate::anim::sample::PackedClip::sample`] then updates.
    pub fn rest_pose(&self) -> &[SoaTransform] {
        &self.rest
    }

    /// Working memory sized for this plan.
    pub fn scratch(&self) -> PoseScratch {
        PoseScratch {
            locals: vec![Affine3A::IDENTITY; self.rest.len() * 4],
            model: vec![Affine3A::IDENTITY; self.nodes.len()],
        }
    }

    /// Joint palette from a slot pose: the same matrices as [`global_matrices`] followed by
    /// [`joint_palette`], without touching nodes the palette does not depend on.
    /// `out` must hold [`Self::joint_count`] matrices.
    pub fn palette(&self, pose: &[SoaTransform], scratch: &mut PoseScratch, out: &mut [Mat4]) {
        assert!(pose.len() >= self.rest.len() && out.len() >= self.joints.len());
        if scratch.locals.len() != self.rest.len() * 4 || scratch.model.len() != self.nodes.len() {
            *scratch = self.scratch();
        }
        let locals = &mut scratch.locals[..];
        for (block, chunk) in pose.iter().zip(locals.chunks_exact_mut(4)) {
            block.write_affines(chunk.try_into().unwrap());
        }
        for &(s, m) in &self.fixed {
            locals[s as usize] = m;
        }
        // Multiplying the roots by inverse(global(mesh)) makes every product below relative to
        // the mesh node, which saves one matrix product per joint.
        let mesh = self.mesh_chain.iter().fold(Affine3A::IDENTITY, |g, &s| g * locals[s as usize]);
        let inv_mesh = mesh.inverse();
        let model = &mut scratch.model[..];
        for (i, (&p, l)) in self.parents.iter().zip(locals.iter()).enumerate() {
            // `p < i` by construction, so the parent is final.
            let parent = if p == NO_PARENT { inv_mesh } else { model[p as usize] };
            model[i] = parent * *l;
        }
        match &self.inverse_bind_mat4 {
            None => {
                for ((o, &j), ibm) in out.iter_mut().zip(&self.joints).zip(&self.inverse_bind) {
                    *o = Mat4::from(model[j as usize] * *ibm);
                }
            }
            Some(ibms) => {
                for ((o, &j), ibm) in out.iter_mut().zip(&self.joints).zip(ibms) {
                    *o = Mat4::from(model[j as usize]) * *ibm;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Node;

    #[test]
    fn soa_matrices_match_transform_to_mat4() {
        let t = |i: f32| Transform {
            translation: Vec3::new(i, -2.0 * i, 0.5),
            // Not normalized on purpose: raw-lerp poses must convert the same way.
            rotation: Quat::from_xyzw(0.1 * i, -0.3, 0.2 + i, 0.9),
            scale: Vec3::new(1.0 + i, 0.5, 2.0 - i),
        };
        let mut soa = SoaTransform::IDENTITY;
        for lane in 0..4 {
            soa.set_lane(lane, &t(lane as f32 * 0.3));
            assert_eq!(soa.lane(lane), t(lane as f32 * 0.3));
        }
        let mut out = [Affine3A::IDENTITY; 4];
        soa.write_affines(&mut out);
        for (lane, a) in out.iter().enumerate() {
            let expected = t(lane as f32 * 0.3).to_mat4();
            assert!(Mat4::from(*a).abs_diff_eq(expected, 1e-6), "lane {lane}: {a} vs {expected}");
        }
    }

    #[test]
    fn plan_keeps_only_needed_nodes_parents_first() {
        // 0 ─ 1 ─ 2 (joint)      3 (unrelated)      4 (mesh) under 0, 5 under 2 (not a joint)
        let parents = [None, Some(0), Some(1), None, Some(0), Some(2)];
        let mut scene = Scene::default();
        for &parent in &parents {
            scene.nodes.push(Node {
                name: String::new(),
                parent,
                children: Vec::new(),
                rest: Transform::IDENTITY,
                rest_matrix: None,
                mesh: None,
                skin: None,
            });
        }
        scene.order = vec![3, 0, 4, 1, 2, 5];
        scene.skins.push(crate::scene::Skin {
            name: String::new(),
            joints: vec![2],
            inverse_bind: vec![Mat4::IDENTITY],
        });
        let plan = SkinPlan::new(&scene, 0, 4);
        assert_eq!(plan.slot_nodes(), &[0, 4, 1, 2]);
        assert_eq!((plan.slot_of_node(3), plan.slot_of_node(5), plan.slot_of_node(2)), (None, None, Some(3)));
        assert_eq!(plan.joint_count(), 1);
        assert_eq!(plan.rest_pose().len(), 1);
    }

    #[test]
    fn general_linear_parts_replace_only_the_rotation() {
        let node = |parent| Node {
            name: String::new(),
            parent,
            children: Vec::new(),
            rest: Transform::IDENTITY,
            rest_matrix: None,
            mesh: None,
            skin: None,
        };
        let mut scene = Scene { nodes: vec![node(None), node(Some(0))], order: vec![0, 1], ..Scene::default() };
        scene.nodes[0].children = vec![1];
        let local = [
            Transform { translation: Vec3::new(1.0, 2.0, 3.0), rotation: Quat::from_rotation_y(0.4), scale: Vec3::ONE },
            Transform {
                translation: Vec3::new(0.0, 1.0, 0.0),
                rotation: Quat::from_rotation_x(0.3),
                scale: Vec3::new(2.0, 1.0, 0.5),
            },
        ];
        let (mut plain, mut general) = (Vec::new(), Vec::new());
        global_matrices(&scene, &local, &mut plain);
        global_matrices_linear(&scene, &local, &[None, None], &mut general);
        assert_eq!(plain, general);
        global_matrices_linear(&scene, &local, &[], &mut general);
        assert_eq!(plain, general);
        // By hand: T · M · S, column by column.
        let m = Mat3::from_cols(Vec3::new(0.5, 0.0, 0.0), Vec3::new(0.1, 0.7, 0.0), Vec3::new(0.0, 0.0, 1.0));
        global_matrices_linear(&scene, &local, &[None, Some(m)], &mut general);
        let t = local[1];
        let by_hand = Mat4::from_cols_array(&[
            0.5 * 2.0,
            0.0,
            0.0,
            0.0, //
            0.1,
            0.7,
            0.0,
            0.0, //
            0.0,
            0.0,
            0.5,
            0.0, //
            t.translation.x,
            t.translation.y,
            t.translation.z,
            1.0,
        ]);
        assert!(general[1].abs_diff_eq(plain[0] * by_hand, 1e-6), "{}", general[1]);
        assert_eq!(general[0], plain[0]);
    }
}
