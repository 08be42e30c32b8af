//! CPU reference skinning. Used for bounds, export and tests; the GPU path mirrors the math.
//!
//! Two methods: Linear Blend Skinning ([`lbs`]) and Dual Quaternion Skinning ([`dqs()`], the
//! math in the [`dqs`](mod@dqs) module), chosen by [`Skinning`].

pub mod bench;
pub mod dqs;
pub mod stage;

use glam::{Mat3, Mat4, Vec3};

use crate::scene::{Aabb, Primitive, Scene};

pub use dqs::{DualQuat, GpuJointDq, JointDq, dqs, dqs_without_antipodality_fix, joint_dq, joint_dqs};

/// Which skinning method deforms the mesh.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub enum Skinning {
    /// Linear Blend Skinning: blend matrices (fast; collapses under twist, "candy wrapper").
    #[default]
    Lbs,
    /// Dual Quaternion Skinning: blend rigid transforms as dual quaternions, scale separately.
    Dqs,
}

/// What CPU skinning reads, as slices (the shape of ozz-animation's skinning job), so a morph
/// step can hand over its own positions and normals. Empty `joints`: not skinned.
#[derive(Clone, Copy, Debug)]
pub struct SkinInput<'a> {
    pub positions: &'a [Vec3],
    pub normals: &'a [Vec3],
    pub joints: &'a [[u16; 8]],
    pub weights: &'a [[f32; 8]],
}

impl<'a> SkinInput<'a> {
    pub fn of(prim: &'a Primitive) -> Self {
        Self { positions: &prim.positions, normals: &prim.normals, joints: &prim.joints, weights: &prim.weights }
    }
}

/// Starts an output: cleared, or for vertices without skin data filled with the input (they
/// move with their node only). Returns true when there is skinning left to do.
pub(crate) fn begin_output(input: SkinInput, positions: &mut Vec<Vec3>, normals: &mut Vec<Vec3>) -> bool {
    positions.clear();
    normals.clear();
    if input.joints.is_empty() {
        positions.extend_from_slice(input.positions);
        normals.extend_from_slice(input.normals);
        return false;
    }
    true
}

/// The normal transform of a linear map `a`: `cofactor(a)·sign(det a)`, which is `a⁻ᵀ` up to
/// the positive factor `|det a|`. Through a mirror (`det a < 0`) normals stay on the outside
/// of the surface, the side that glTF's front-face rule for mirrored nodes (clockwise is
/// front) makes the front; the plain cofactor would turn them inwards. Unlike the inverse it
/// exists for singular `a` too (the normal of the flattened surface). Every skinning path,
/// CPU and WGSL, LBS and DQS, uses this convention.
#[inline(always)]
pub fn normal_matrix(a: Mat3) -> Mat3 {
    let (a0, a1, a2) = (a.x_axis, a.y_axis, a.z_axis);
    let c = Mat3::from_cols(a1.cross(a2), a2.cross(a0), a0.cross(a1));
    // det a = a0 · (a1 × a2).
    if a0.dot(c.x_axis) < 0.0 { -c } else { c }
}

/// Linear Blend Skinning of one primitive: `p' = Σ wᵢ Mᵢ p`, normals through
/// [`normal_matrix`] of the blended matrix. Vertices whose weights are all zero stay put.
pub fn lbs(prim: &Primitive, palette: &[Mat4], positions: &mut Vec<Vec3>, normals: &mut Vec<Vec3>) {
    lbs_input(SkinInput::of(prim), palette, positions, normals);
}

/// [`lbs`] over slices.
pub fn lbs_input(input: SkinInput, palette: &[Mat4], positions: &mut Vec<Vec3>, normals: &mut Vec<Vec3>) {
    if !begin_output(input, positions, normals) {
        return;
    }
    for v in 0..input.positions.len() {
        let mut m = Mat4::ZERO;
        let mut total = 0.0;
        for k in 0..8 {
            let w = input.weights[v][k];
            if w > 0.0 {
                let j = input.joints[v][k] as usize;
                m += palette.get(j).copied().unwrap_or(Mat4::IDENTITY) * w;
                total += w;
            }
        }
        if total == 0.0 {
            m = Mat4::IDENTITY;
        }
        positions.push(m.transform_point3(input.positions[v]));
        let n = normal_matrix(Mat3::from_mat4(m)) * input.normals[v];
        normals.push(n.try_normalize().unwrap_or(input.normals[v]));
    }
}

/// World-space vertices of one drawn primitive.
#[derive(Clone, Debug, Default)]
pub struct PosedPrimitive {
    pub node: usize,
    pub mesh: usize,
    pub primitive: usize,
    pub positions: Vec<Vec3>,
    pub normals: Vec<Vec3>,
}

/// Weight-blended skinning (Maya's third method): the LBS and DQS results of one primitive
/// mixed, `t` = 0 exactly LBS, 1 exactly DQS, normals renormalized; what the shader's
/// SKIN_BLEND computes.
pub fn blend(prim: &Primitive, palette: &[Mat4], t: f32, positions: &mut Vec<Vec3>, normals: &mut Vec<Vec3>) {
    let mut joints = Vec::new();
    joint_dqs(palette, &mut joints);
    if t <= 0.0 {
        return lbs(prim, palette, positions, normals);
    }
    if t >= 1.0 {
        return dqs(prim, &joints, positions, normals);
    }
    let (mut dp, mut dn) = (Vec::new(), Vec::new());
    lbs(prim, palette, positions, normals);
    dqs(prim, &joints, &mut dp, &mut dn);
    for (p, q) in positions.iter_mut().zip(&dp) {
        *p = p.lerp(*q, t);
    }
    for (n, m) in normals.iter_mut().zip(&dn) {
        *n = n.lerp(*m, t).try_normalize().unwrap_or(*n);
    }
}

/// Weight-blended skinning with a DQS share per vertex (`shares[v]`, e.g. the file's
/// `_DQS_BLEND` map in [`Primitive::dqs_blend`]): vertex by vertex what [`blend`] gives for
/// that share, so a share of 0 is exactly LBS and 1 exactly DQS.
pub fn blend_per_vertex(
    prim: &Primitive,
    palette: &[Mat4],
    shares: &[f32],
    positions: &mut Vec<Vec3>,
    normals: &mut Vec<Vec3>,
) {
    let mut joints = Vec::new();
    joint_dqs(palette, &mut joints);
    let (mut dp, mut dn) = (Vec::new(), Vec::new());
    lbs(prim, palette, positions, normals);
    dqs(prim, &joints, &mut dp, &mut dn);
    for (v, &t) in shares.iter().enumerate().take(positions.len()) {
        if t >= 1.0 {
            (positions[v], normals[v]) = (dp[v], dn[v]);
        } else if t > 0.0 {
            positions[v] = positions[v].lerp(dp[v], t);
            normals[v] = normals[v].lerp(dn[v], t).try_normalize().unwrap_or(normals[v]);
        }
    }
}

/// Every primitive of every mesh node in the displayed scene, skinned with LBS and placed in
/// world space, in glTF order (node order, then primitive order); morph targets at the
/// meshes' default weights.
pub fn posed_world(scene: &Scene, globals: &[Mat4]) -> Vec<PosedPrimitive> {
    posed_world_with(scene, globals, Skinning::Lbs)
}

/// [`posed_world`] with the given skinning method.
pub fn posed_world_with(scene: &Scene, globals: &[Mat4], skinning: Skinning) -> Vec<PosedPrimitive> {
    posed_world_morphed(scene, globals, &[], skinning)
}

/// A primitive with its morph targets applied at `weights` (see [`morph_into`]). None when no
/// target has a weight (use the primitive as it is).
pub fn morphed(prim: &Primitive, weights: &[f32]) -> Option<Primitive> {
    let (mut p, mut n) = (Vec::new(), Vec::new());
    morph_into(prim, weights, &mut p, &mut n).then(|| Primitive { positions: p, normals: n, ..prim.clone() })
}

/// The morph step: `prim`'s positions p + Σ wₜ·Δpₜ and normals n + Σ wₜ·Δnₜ (renormalized
/// when a target moves them) into `positions` and `normals` (their buffers reused), ready for
/// [`SkinInput`]. Returns false, leaving the outputs alone, when no target has a weight.
pub fn morph_into(prim: &Primitive, weights: &[f32], positions: &mut Vec<Vec3>, normals: &mut Vec<Vec3>) -> bool {
    let live = || weights.iter().zip(&prim.targets).filter(|(w, _)| **w != 0.0 && w.is_finite());
    if live().next().is_none() {
        return false;
    }
    positions.clone_from(&prim.positions);
    normals.clone_from(&prim.normals);
    for (&w, t) in live() {
        if t.positions.len() == positions.len() {
            positions.iter_mut().zip(&t.positions).for_each(|(p, d)| *p += w * *d);
        }
        if t.normals.len() == normals.len() {
            normals.iter_mut().zip(&t.normals).for_each(|(n, d)| *n += w * *d);
        }
    }
    if live().any(|(_, t)| !t.normals.is_empty()) {
        for (n, n0) in normals.iter_mut().zip(&prim.normals) {
            *n = n.try_normalize().unwrap_or(*n0);
        }
    }
    true
}

/// [`posed_world_with`] with morph weights per node (`morph[node]`, as [`crate::model::Model`]
/// keeps them); a node without an entry uses its mesh's default weights. Morphing comes before
/// skinning, as glTF 2.0 implies.
pub fn posed_world_morphed(
    scene: &Scene,
    globals: &[Mat4],
    morph: &[Vec<f32>],
    skinning: Skinning,
) -> Vec<PosedPrimitive> {
    let mut out = Vec::new();
    // The skin stage the renderer uses; the CPU makes its own DQS joints from its matrices.
    let (mut palettes, mut ranges) = (stage::Palettes::default(), Vec::new());
    palettes.push_pose(scene, globals, false, &mut ranges);
    let mut joints = Vec::new();
    for node in scene.mesh_nodes() {
        let n = &scene.nodes[node];
        let mesh = n.mesh.unwrap();
        let world = globals[node];
        let nworld = normal_matrix(Mat3::from_mat4(world));
        let palette = match (n.skin, ranges[node]) {
            (Some(s), Some(r)) => palettes.lbs_of(scene, s, r),
            _ => &[],
        };
        if skinning == Skinning::Dqs {
            joint_dqs(palette, &mut joints);
        }
        let weights = morph.get(node).filter(|w| !w.is_empty()).unwrap_or(&scene.meshes[mesh].weights);
        let (mut mp, mut mn) = (Vec::new(), Vec::new());
        for (pi, prim) in scene.meshes[mesh].primitives.iter().enumerate() {
            // Morph first (into scratch), then skin those positions and normals.
            let mut input = SkinInput::of(prim);
            if morph_into(prim, weights, &mut mp, &mut mn) {
                input.positions = &mp;
                input.normals = &mn;
            }
            let (mut p, mut nr) = (Vec::new(), Vec::new());
            match skinning {
                Skinning::Lbs => lbs_input(input, palette, &mut p, &mut nr),
                Skinning::Dqs => dqs::dqs_input(input, &joints, &mut p, &mut nr),
            }
            p.iter_mut().for_each(|v| *v = world.transform_point3(*v));
            nr.iter_mut().for_each(|v| *v = (nworld * *v).try_normalize().unwrap_or(*v));
            out.push(PosedPrimitive { node, mesh, primitive: pi, positions: p, normals: nr });
        }
    }
    out
}

/// World bounds of the posed scene.
pub fn world_bounds(posed: &[PosedPrimitive]) -> Aabb {
    let mut b = Aabb::EMPTY;
    posed.iter().flat_map(|p| p.positions.iter()).for_each(|&v| b.extend(v));
    b
}
