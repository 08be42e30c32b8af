//! The scene as plain data: nodes, meshes, skins, materials, textures and clips.
//!
//! Everything downstream (animation, skinning, rendering, export) reads these types; only
//! [`gltf_import`] knows about the `gltf` crate. Conventions follow glTF: right-handed, +Y up,
//! column-major matrices multiplied on the left (`parent * child`), quaternions `(x, y, z, w)`.

pub mod clip;
pub mod draco;
pub mod ext;
pub mod gltf_import;
pub mod lights;
pub mod limits;
pub mod node_constraint;
pub mod vrm;
pub mod vrm0;

use glam::{Mat4, Quat, Vec3};

use clip::Clip;

pub use gltf_import::{
    ImportError, ImportOptions, ImportTimings, MAX_DECODED_BYTES, MAX_IMAGE_FILE_BYTES, import_file,
    import_file_summary, import_file_timed, import_file_with, import_slice, import_slice_with,
};

/// A node's local transform as translation, rotation, scale (applied scale first).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    pub translation: Vec3,
    pub rotation: Quat,
    pub scale: Vec3,
}

impl Default for Transform {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Transform {
    pub const IDENTITY: Self = Self { translation: Vec3::ZERO, rotation: Quat::IDENTITY, scale: Vec3::ONE };

    /// `T * R * S`, the matrix glTF defines for a TRS node.
    pub fn to_mat4(&self) -> Mat4 {
        Mat4::from_scale_rotation_translation(self.scale, self.rotation, self.translation)
    }
}

/// One node of the hierarchy.
#[derive(Clone, Debug)]
pub struct Node {
    pub name: String,
    pub parent: Option<usize>,
    pub children: Vec<usize>,
    /// The transform the file gives; animation overrides parts of it.
    pub rest: Transform,
    /// Set when the file gave a matrix that TRS cannot express exactly (shear); used as-is
    /// because glTF forbids animating matrix nodes.
    pub rest_matrix: Option<Mat4>,
    pub mesh: Option<usize>,
    pub skin: Option<usize>,
}

impl Node {
    /// The local matrix at rest.
    pub fn rest_local(&self) -> Mat4 {
        self.rest_matrix.unwrap_or_else(|| self.rest.to_mat4())
    }
}

/// A mesh: a list of triangle primitives, and the default weights and names of their morph
/// targets (every primitive of a mesh has the same targets).
#[derive(Clone, Debug, Default)]
pub struct Mesh {
    pub name: String,
    pub primitives: Vec<Primitive>,
    /// `mesh.weights`, one per target (zeros when the file gives none).
    pub weights: Vec<f32>,
    /// `mesh.extras.targetNames` when the file has them.
    pub target_names: Vec<String>,
}

impl Mesh {
    /// Morph targets per primitive.
    pub fn target_count(&self) -> usize {
        self.primitives.iter().map(|p| p.targets.len()).max().unwrap_or(0)
    }
}

/// One morph target of a primitive: per-vertex deltas, each empty when the target has none.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MorphTarget {
    pub positions: Vec<Vec3>,
    pub normals: Vec<Vec3>,
}

/// Triangle geometry with per-vertex attributes, all arrays the same length as `positions`.
#[derive(Clone, Debug, Default)]
pub struct Primitive {
    pub positions: Vec<Vec3>,
    pub normals: Vec<Vec3>,
    pub uvs: Vec<[f32; 2]>,
    /// Up to 8 influences per vertex (JOINTS_0/1 + WEIGHTS_0/1); empty when not skinned.
    pub joints: Vec<[u16; 8]>,
    /// Weights matching `joints`, renormalized to sum to 1 (all zero: follow the node rigidly).
    pub weights: Vec<[f32; 8]>,
    /// Each vertex's weight sum as the file stored it, before that renormalization (empty
    /// when not skinned); the rig check reports sums away from 1.
    pub weight_sums: Vec<f32>,
    /// The file has no NORMAL: glTF asks for flat normals, so the renderer shades it with each
    /// triangle's own normal (the fragment stage's screen-space derivatives of the position,
    /// skinned and morphed), and `normals` hold zeros. The accessor's vertices are kept as
    /// they are (none duplicated), so vertex `i` is the file's vertex `i`.
    pub flat: bool,
    /// Triangle list indices (always present; generated when the file has none).
    pub indices: Vec<u32>,
    pub material: Option<usize>,
    /// Morph targets (applied before skinning: glTF 2.0 §3.7.2.2).
    pub targets: Vec<MorphTarget>,
    /// The per-vertex DQS share of weight-blended skinning (0 = LBS, 1 = DQS), from the
    /// custom attribute [`DQS_BLEND_ATTRIBUTE`]; empty when the file has none.
    pub dqs_blend: Vec<f32>,
}

/// The custom vertex attribute (SCALAR; FLOAT, or normalized UNSIGNED_BYTE/SHORT) that holds
/// each vertex's DQS share for weight-blended skinning, Maya's per-vertex blend map.
pub const DQS_BLEND_ATTRIBUTE: &str = "_DQS_BLEND";

impl Primitive {
    pub fn is_skinned(&self) -> bool {
        !self.joints.is_empty()
    }
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }
}

/// A skin: joints (node indices) and their inverse bind matrices.
#[derive(Clone, Debug, Default)]
pub struct Skin {
    pub name: String,
    pub joints: Vec<usize>,
    pub inverse_bind: Vec<Mat4>,
}

/// The part of a glTF material the renderer uses.
#[derive(Clone, Debug)]
pub struct Material {
    pub name: String,
    /// Linear RGBA factor.
    pub base_color: [f32; 4],
    pub base_color_texture: Option<usize>,
    pub double_sided: bool,
}

impl Default for Material {
    fn default() -> Self {
        Self { name: "default".into(), base_color: [0.8, 0.8, 0.8, 1.0], base_color_texture: None, double_sided: false }
    }
}

/// A decoded image, RGBA8 in sRGB encoding (as glTF base color textures are).
#[derive(Clone, Debug)]
pub struct Texture {
    pub width: u32,
    pub height: u32,
    pub rgba8: Vec<u8>,
}

/// An axis-aligned bounding box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub min: Vec3,
    pub max: Vec3,
}

impl Aabb {
    pub const EMPTY: Self = Self { min: Vec3::splat(f32::INFINITY), max: Vec3::splat(f32::NEG_INFINITY) };

    pub fn is_empty(&self) -> bool {
        self.min.x > self.max.x
    }
    pub fn extend(&mut self, p: Vec3) {
        self.min = self.min.min(p);
        self.max = self.max.max(p);
    }
    pub fn center(&self) -> Vec3 {
        (self.min + self.max) * 0.5
    }
    pub fn diagonal(&self) -> f32 {
        (self.max - self.min).length()
    }
    pub fn corners(&self) -> [Vec3; 8] {
        let (a, b) = (self.min, self.max);
        [
            Vec3::new(a.x, a.y, a.z),
            Vec3::new(b.x, a.y, a.z),
            Vec3::new(a.x, b.y, a.z),
            Vec3::new(b.x, b.y, a.z),
            Vec3::new(a.x, a.y, b.z),
            Vec3::new(b.x, a.y, b.z),
            Vec3::new(a.x, b.y, b.z),
            Vec3::new(b.x, b.y, b.z),
        ]
    }
}

/// A whole imported file.
#[derive(Clone, Debug, Default)]
pub struct Scene {
    /// File name (or "memory") for display.
    pub name: String,
    pub nodes: Vec<Node>,
    /// Root nodes of the displayed scene (the file's default scene, else its first).
    pub roots: Vec<usize>,
    /// Nodes of the displayed scene, every parent before its children, followed by any
    /// nodes outside it that its skins use as joints (posed, never drawn).
    pub order: Vec<usize>,
    pub meshes: Vec<Mesh>,
    pub skins: Vec<Skin>,
    pub materials: Vec<Material>,
    pub textures: Vec<Texture>,
    pub clips: Vec<Clip>,
    /// The file's `VRMC_springBone` spring chains and colliders (empty when it has none).
    pub springs: vrm::SpringBones,
    /// The file's `VRMC_vrm` data: humanoid bone map, expressions (None when it has none).
    pub vrm: Option<vrm::Vrm>,
    /// The file's `VRMC_node_constraint` constraints, in node order (applied by `constraint`).
    pub constraints: Vec<node_constraint::NodeConstraint>,
    /// The file's `KHR_lights_punctual` lights and the nodes that carry them (empty: none).
    pub lights: lights::Lights,
    /// Problems that were repaired or primitives that were skipped, each naming the object.
    pub warnings: Vec<String>,
}

/// Counts shown in the panel and by `sinew info`.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Summary {
    pub file: String,
    pub nodes: usize,
    pub meshes: usize,
    pub primitives: usize,
    pub vertices: usize,
    pub triangles: usize,
    pub skins: usize,
    pub joints: usize,
    pub clips: Vec<ClipSummary>,
    pub warnings: Vec<String>,
}

#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ClipSummary {
    pub name: String,
    pub duration: f32,
    pub tracks: usize,
}

impl Scene {
    pub fn summary(&self) -> Summary {
        let prims = || self.meshes.iter().flat_map(|m| m.primitives.iter());
        Summary {
            file: self.name.clone(),
            nodes: self.nodes.len(),
            meshes: self.meshes.len(),
            primitives: prims().count(),
            vertices: prims().map(|p| p.positions.len()).sum(),
            triangles: prims().map(|p| p.triangle_count()).sum(),
            skins: self.skins.len(),
            joints: self.skins.iter().map(|s| s.joints.len()).sum(),
            clips: self
                .clips
                .iter()
                .map(|c| ClipSummary { name: c.name.clone(), duration: c.duration, tracks: c.tracks.len() })
                .collect(),
            warnings: self.warnings.clone(),
        }
    }

    /// Nodes of the displayed scene that carry a mesh, parents first.
    pub fn mesh_nodes(&self) -> impl Iterator<Item = usize> + '_ {
        self.order.iter().copied().filter(|&n| self.nodes[n].mesh.is_some() && self.is_displayed(n))
    }

    /// Whether node `n` belongs to the displayed scene (its topmost ancestor is a root).
    pub fn is_displayed(&self, mut n: usize) -> bool {
        while let Some(p) = self.nodes[n].parent {
            n = p;
        }
        self.roots.contains(&n)
    }
}
