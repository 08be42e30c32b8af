//! The scene as plain data: nodes, meshes, skins, materials, textures and clips.
//!
//! Everything downstream (animation, skinning, rendering, export) reads these types; only
//! [`gltf_import`] knows about the `gltf` crate. Conventions follow glTF: right-handed, +Y up,
//! column-major matrices multiplied on the left (`parent * child`), quaternions `(x, y, z, w)`.

pub mod clip;
pub mod draco;
pub mod ext;
pub mod gltf_import;
pub mod limits;
pub mod node_constraint;
pub mod tangents;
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
    /// TANGENT deltas (xyz; empty when absent).
    pub tangents: Vec<Vec3>,
}

/// Triangle geometry with per-vertex attributes, all arrays the same length as `positions`.
#[derive(Clone, Debug, Default)]
pub struct Primitive {
    pub positions: Vec<Vec3>,
    pub normals: Vec<Vec3>,
    pub uvs: Vec<[f32; 2]>,
    /// TEXCOORD_1 (empty when absent: the renderer reads TEXCOORD_0 then).
    pub uvs1: Vec<[f32; 2]>,
    /// COLOR_0 as linear RGBA (empty when absent: white).
    pub colors: Vec<[f32; 4]>,
    /// Tangents (xyz unit, w = ±1 bitangent sign): the file's TANGENT, else MikkTSpace ones
    /// computed at import for primitives whose material has a normal map; empty otherwise.
    pub tangents: Vec<[f32; 4]>,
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

/// How a material's alpha is used (glTF `alphaMode`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AlphaMode {
    /// Alpha ignored: fully opaque.
    #[default]
    Opaque,
    /// Opaque where alpha ≥ the cutoff, discarded below it.
    Mask,
    /// Blended over what is behind (drawn after the opaque items, far before near).
    Blend,
}

/// A texture filter (glTF sampler `magFilter`/`minFilter`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Filter {
    Nearest,
    #[default]
    Linear,
}

/// A texture wrap mode (glTF sampler `wrapS`/`wrapT`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Wrap {
    #[default]
    Repeat,
    MirroredRepeat,
    ClampToEdge,
}

/// A glTF sampler as plain data. `mipmap` is the minification's mip filter (None: the
/// `minFilter` asks for no mipmaps, so none are made or read).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sampler {
    pub mag: Filter,
    pub min: Filter,
    pub mipmap: Option<Filter>,
    pub wrap_s: Wrap,
    pub wrap_t: Wrap,
}

impl Default for Sampler {
    /// glTF leaves an absent filter to the viewer: linear with linear mipmaps; wraps repeat.
    fn default() -> Self {
        Self {
            mag: Filter::Linear,
            min: Filter::Linear,
            mipmap: Some(Filter::Linear),
            wrap_s: Wrap::Repeat,
            wrap_t: Wrap::Repeat,
        }
    }
}

/// A material's use of a texture: the decoded image ([`Scene::textures`] index), its
/// sampler and the UV set (0: TEXCOORD_0, 1: TEXCOORD_1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TextureRef {
    pub image: usize,
    pub sampler: Sampler,
    pub tex_coord: u32,
}

/// A glTF metallic-roughness material (glTF 2.0 §3.9 and Appendix B).
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    pub name: String,
    /// Linear RGBA factor.
    pub base_color: [f32; 4],
    /// sRGB-encoded RGBA.
    pub base_color_texture: Option<TextureRef>,
    pub metallic: f32,
    pub roughness: f32,
    /// Linear; B = metalness, G = roughness (times the factors).
    pub metallic_roughness_texture: Option<TextureRef>,
    /// Linear tangent-space normal map.
    pub normal_texture: Option<TextureRef>,
    pub normal_scale: f32,
    /// Linear; R = occlusion.
    pub occlusion_texture: Option<TextureRef>,
    pub occlusion_strength: f32,
    /// Linear RGB factor times `KHR_materials_emissive_strength` (1 without it).
    pub emissive: [f32; 3],
    /// sRGB-encoded RGB.
    pub emissive_texture: Option<TextureRef>,
    pub alpha_mode: AlphaMode,
    pub alpha_cutoff: f32,
    pub double_sided: bool,
}

impl Default for Material {
    /// glTF's default material, with the viewer's light grey base colour.
    fn default() -> Self {
        Self {
            name: "default".into(),
            base_color: [0.8, 0.8, 0.8, 1.0],
            base_color_texture: None,
            metallic: 0.0,
            roughness: 0.5,
            metallic_roughness_texture: None,
            normal_texture: None,
            normal_scale: 1.0,
            occlusion_texture: None,
            occlusion_strength: 1.0,
            emissive: [0.0; 3],
            emissive_texture: None,
            alpha_mode: AlphaMode::Opaque,
            alpha_cutoff: 0.5,
            double_sided: false,
        }
    }
}

impl Material {
    /// Every texture the material uses, in the shader's binding order (base colour,
    /// metallic-roughness, normal, occlusion, emissive).
    pub fn texture_slots(&self) -> [Option<TextureRef>; 5] {
        [
            self.base_color_texture,
            self.metallic_roughness_texture,
            self.normal_texture,
            self.occlusion_texture,
            self.emissive_texture,
        ]
    }
}

/// A decoded image, RGBA8 as stored (sRGB for colour uses, linear data for the others: the
/// renderer picks the upload format per use).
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
