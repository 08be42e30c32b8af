//! The renderer: one [`Renderer`] draws a list of [`DrawItem`]s into a window surface or an
//! offscreen texture. Items refer to meshes in the [`MeshStore`] — glTF primitives (skinned
//! in the vertex shader with palettes from [`crate::skin::stage`]), dynamic meshes such as the
//! metaballs (rewritten by the CPU or written by compute passes and drawn indirectly), and
//! line meshes (the ground grid, overlays). The window and headless paths build the same
//! items.

pub mod egui_pass;
mod ghost_skin;
pub mod gpu;
pub mod ibl;
pub mod lighting;
mod lines;
pub mod mc_gpu;
mod mesh;
pub mod shadow;
mod skin_cache;
pub mod skin_check;
pub mod store;
pub mod timing;
pub mod triangle_order;
mod variant;
pub mod vertex;

use std::sync::atomic::{AtomicU32, Ordering};

use glam::{Mat4, Vec3};
use wgpu::util::DeviceExt;

pub use gpu::{Gpu, GpuError};
pub use lines::LineVertex;
pub use shadow::ShadowMap;
pub use store::{MeshId, MeshStore, VertexFormat};
pub use vertex::GpuVertex;

use crate::camera::Camera;
use crate::scene::{Aabb, Scene};
use crate::skin::stage::{PaletteRange, Palettes};
use timing::{GpuTimer, SCENE_PASS, SHADOW_PASS};

pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// Offscreen colour format; sRGB so that shading happens in linear space.
pub const OFFSCREEN_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// The metaballs' base colour (linear): a warm clay, apart from the characters' materials.
pub const METABALL_COLOR: [f32; 4] = [0.85, 0.42, 0.25, 1.0];
/// Background colour (linear).
pub const CLEAR_COLOR: wgpu::Color = wgpu::Color { r: 0.045, g: 0.05, b: 0.062, a: 1.0 };

pub use crate::view::{Look, SkinningMode, ToneMap};
pub use lighting::{LightingInputs, PunctualLight};

/// Shader constants SKIN_LBS / SKIN_DQS.
const SHADER_LBS: u32 = 0;
const SHADER_DQS: u32 = 1;
const SHADER_BLEND: u32 = 2;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct CameraUniform {
    view_proj: [f32; 16],
    eye: [f32; 4],
    /// The inspection views' key light (weights, ghosts, metaballs keep their old look).
    light_dir: [f32; 4],
    /// x: exposure scale 2^EV, y: tone mapping (`ToneMap::shader_id`), z: 1 = clay.
    look: [f32; 4],
}

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct DrawUniform {
    model: [f32; 16],
    base_color: [f32; 4],
    /// x: palette offset, y: skinned, z: 1 = PBR shading (0: inspection), w: shader skinning mode.
    flags: [u32; 4],
    /// x: weight view on, y: the joint (index into the skin) whose weights are shown.
    view: [u32; 4],
    /// x: instanced, y: instance 0's world matrix (index into the instance buffer, single
    /// draws too), z: palette stride (joints per instance), w: translucent (alpha kept).
    instance: [u32; 4],
    /// First morph delta, vertex count, target count (0: none), first weight.
    morph: [u32; 4],
    /// x: 1 when the vertices' DQS shares come from a blend map, y: its first entry; z: 1 when
    /// each instance has its own tint (`instance_tints[w + i]`) and morph weights (a ghost).
    blend_map: [u32; 4],
    /// The draw's skin cache region (render/skin_cache.rs): first entry, first instance
    /// index, vertices per instance, 1 when the shadow pass writes it this frame.
    cache: [u32; 4],
}

/// How an item is shaded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Linear RGBA factor.
    pub base_color: [f32; 4],
    /// The glTF material (textures and factors) to shade with (see [`Renderer::set_scene`]);
    /// None: a plain white dielectric of roughness 0.5 tinted `base_color`.
    pub gltf_material: Option<usize>,
    /// glTF BLEND: drawn after the opaque items, far to near by the view depth of this point
    /// (the primitive's bounds' centre, in the item's model space).
    pub blend: Option<Vec3>,
    /// Face normals instead of the vertex normals.
    pub flat: bool,
    /// Polygons as lines (where the adapter can; filled otherwise).
    pub wireframe: bool,
    /// Lines only: drawn over everything instead of depth-tested.
    pub on_top: bool,
    /// Weight view: colour by the weight of this joint (index into the item's skin);
    /// `Some(u32::MAX)` shows weight 0 (meshes of other skins, unskinned meshes).
    pub weight_joint: Option<u32>,
    /// Translucent (onion-skin ghosts): after every opaque item, every translucent item's depth
    /// first, then their colour blended with the tint's alpha where they are nearest, so each
    /// pixel blends its nearest translucent surface once over what is behind it.
    pub translucent: bool,
    /// Instanced ghosts: instance `i` is tinted `FrameItems::instance_tints[k + i]` (instead of
    /// `base_color`) and morphed by its own weights, `i · targets` after the draw's.
    pub instance_tints: Option<u32>,
    /// A glTF material that is not double-sided: only its front is drawn (variant::Cull).
    pub single_sided: bool,
}

impl Default for Material {
    fn default() -> Self {
        Self {
            base_color: [1.0; 4],
            gltf_material: None,
            blend: None,
            flat: false,
            wireframe: false,
            on_top: false,
            weight_joint: None,
            translucent: false,
            instance_tints: None,
            single_sided: false,
        }
    }
}

/// One thing to draw: a mesh from the store, where, how, and (for skinned meshes) which
/// joints of this frame's palettes deform it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrawItem {
    pub mesh: MeshId,
    pub transform: Mat4,
    pub material: Material,
    pub skin: Option<PaletteRange>,
    /// Many copies in one instanced draw; None: one copy.
    pub instances: Option<Instances>,
    /// Morph targets to apply (before skinning), and where the draw's weights start in
    /// [`FrameItems::morph_weights`].
    pub morph: Option<MorphDraw>,
    /// The primitive's per-vertex DQS share map (`_DQS_BLEND`) in the renderer's per-vertex
    /// data, for [`SkinningMode::Blend`]; None: the frame's one share.
    pub dqs_map: Option<u32>,
}

/// A draw's morph targets: the primitive's deltas and the draw's weights.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MorphDraw {
    pub slot: mesh::MorphSlot,
    pub weights: u32,
}

/// Instanced drawing of one item: instance `i` is skinned by the joints at
/// `skin.offset + i · palette_stride` and drawn with the world matrix
/// `instance_models[models + i]` (see [`FrameItems::instance_models`]), which is its
/// placement times the item's `transform`, multiplied once on the CPU so that an instanced
/// vertex costs what a single draw's does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Instances {
    /// The instances drawn are `first..first + count`.
    pub first: u32,
    pub count: u32,
    /// Index of instance 0's world matrix.
    pub models: u32,
    /// Joints per instance; 0 when every instance shares one palette.
    pub palette_stride: u32,
}

impl DrawItem {
    /// The same picture as one plain item per instance (the way before instancing; for
    /// benchmarks and tests), appended to `out`.
    pub fn expand_instances(&self, instance_models: &[Mat4], out: &mut Vec<DrawItem>) {
        let Some(inst) = self.instances else {
            out.push(*self);
            return;
        };
        for i in inst.first..inst.first + inst.count {
            out.push(DrawItem {
                transform: instance_models[(inst.models + i) as usize],
                skin: self.skin.map(|r| PaletteRange { offset: r.offset + i * inst.palette_stride }),
                instances: None,
                ..*self
            });
        }
    }
}

/// What one frame shows.
pub struct FrameInput<'a> {
    pub items: &'a [DrawItem],
    /// The palettes the items' skins index.
    pub palettes: &'a Palettes,
    /// World matrices of instanced items ([`Instances::models`]).
    pub instance_models: &'a [Mat4],
    /// Morph weights the items' [`MorphDraw::weights`] index.
    pub morph_weights: &'a [f32],
    /// Instanced ghosts' tints ([`Material::instance_tints`]).
    pub instance_tints: &'a [[f32; 4]],
    /// The DQS share in [`SkinningMode::Blend`] (0 = LBS, 1 = DQS).
    pub dqs_blend: f32,
    /// In [`SkinningMode::Blend`], primitives with a per-vertex map (`_DQS_BLEND`) take their
    /// vertices' shares from it instead of `dqs_blend`, unless this is set.
    pub ignore_dqs_maps: bool,
    pub camera: &'a Camera,
    /// The frame's punctual lights in world space (empty: the default key light).
    pub lights: &'a [PunctualLight],
    /// What casts the key light's shadow: the character's (or crowd's) bounds.
    pub shadow_focus: Option<Aabb>,
    /// Draw the key light's shadow (`--shadows on`).
    pub shadows: bool,
    /// The part of the target to draw into, in pixels `(x, y, width, height)`; None: all of it.
    pub viewport: Option<[f32; 4]>,
    pub skinning: SkinningMode,
}

/// A frame's items and palettes, kept between frames so building a frame does not allocate.
#[derive(Default)]
pub struct FrameItems {
    pub items: Vec<DrawItem>,
    pub palettes: Palettes,
    /// The world matrix of every instance of instanced items.
    pub instance_models: Vec<Mat4>,
    /// The morph weights of every morphed item.
    pub morph_weights: Vec<f32>,
    /// The tints (linear RGBA) of instanced ghosts ([`Material::instance_tints`]).
    pub instance_tints: Vec<[f32; 4]>,
    /// The DQS share of [`SkinningMode::Blend`] (a setting: `clear` keeps it).
    pub dqs_blend: f32,
    /// Ignore the per-vertex `_DQS_BLEND` maps (a setting: `clear` keeps it).
    pub ignore_dqs_maps: bool,
    /// The frame's punctual lights ([`shadow::frame_lights`]; empty: the default key light).
    pub lights: Vec<PunctualLight>,
    /// The bounds the key light's shadow map is fitted to (None: no shadow this frame).
    pub shadow_focus: Option<Aabb>,
    /// Draw the key light's shadow (a setting: `clear` keeps it).
    pub shadows: bool,
}

impl FrameItems {
    pub fn clear(&mut self) {
        self.items.clear();
        self.lights.clear();
        self.shadow_focus = None;
        self.palettes.clear();
        self.instance_models.clear();
        self.morph_weights.clear();
        self.instance_tints.clear();
    }

    /// This frame as [`Renderer::prepare`] takes it.
    pub fn input<'a>(
        &'a self,
        camera: &'a Camera,
        viewport: Option<[f32; 4]>,
        skinning: SkinningMode,
    ) -> FrameInput<'a> {
        FrameInput {
            items: &self.items,
            palettes: &self.palettes,
            instance_models: &self.instance_models,
            morph_weights: &self.morph_weights,
            instance_tints: &self.instance_tints,
            dqs_blend: self.dqs_blend,
            ignore_dqs_maps: self.ignore_dqs_maps,
            camera,
            lights: &self.lights,
            shadow_focus: self.shadow_focus,
            shadows: self.shadows,
            viewport,
            skinning,
        }
    }
}

/// One skinned mesh node drawn many times in one instanced draw per primitive (a crowd):
/// palettes already in the frame, one placement per instance.
#[derive(Clone, Copy, Debug)]
pub struct InstancedNode<'a> {
    pub node: usize,
    /// Instance 0's palette; instance `i`'s starts `i · joints` later.
    pub skin: PaletteRange,
    pub joints: u32,
    /// The node's transform (its global matrix), before each placement.
    pub transform: Mat4,
    pub placements: &'a [Mat4],
    pub weight_joint: Option<(usize, usize)>,
}

/// One mesh node as [`Renderer::push_node`] draws it: plain data, whoever posed it.
#[derive(Clone, Copy, Debug)]
pub struct NodeDraw<'a> {
    pub node: usize,
    pub transform: Mat4,
    /// The node's joints in the frame's palettes (None: unskinned).
    pub skin: Option<PaletteRange>,
    pub instances: Option<Instances>,
    /// The node's morph weights; empty: its mesh's defaults.
    pub morph: &'a [f32],
    /// Weight view: (skin, index into its joints).
    pub weight_joint: Option<(usize, usize)>,
    /// Drawn translucent in this colour (linear RGB, alpha the opacity) instead of the
    /// file's materials: an onion-skin ghost.
    pub tint: Option<[f32; 4]>,
}

/// Onion-skin ghosts of one mesh node, all in one instanced draw per primitive (and step):
/// ghost `i` placed by `transforms[i]`, skinned by the joints at `skin.offset + i ·
/// palette_stride`, morphed by `morph[i]` (empty: the mesh's defaults) and tinted `tints[i]`
/// (linear RGB, alpha the opacity).
#[derive(Clone, Copy, Debug)]
pub struct GhostNode<'a> {
    pub node: usize,
    pub skin: Option<PaletteRange>,
    pub palette_stride: u32,
    pub transforms: &'a [Mat4],
    pub morph: &'a [&'a [f32]],
    pub tints: &'a [[f32; 4]],
}

/// Colour and depth attachments of one size.
struct Targets {
    size: (u32, u32),
    msaa: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
}

/// One draw: which item, its uniform offset.
#[derive(Clone, Copy)]
struct DrawRecord {
    item: usize,
    uniform_offset: u32,
    /// A translucent item's first step: its depth alone (see `MeshPipeline::translucent_depth`).
    depth_only: bool,
    /// Instanced ghosts skinned by the ghost-skin pass this frame: drawn with `vs_ghost`.
    pre_skinned: bool,
    /// The shadow pass skins this draw into the skin cache, and the picture reads it there.
    cached: bool,
    /// What the draw can reach in the mesh shader (the frame-wide features are added when
    /// its pipeline is chosen).
    features: variant::Features,
    /// Its mesh pipeline variant ([`mesh::MeshPipeline::variant`]); None: not a mesh draw.
    pipeline: Option<u32>,
}

/// A viewport and the draws that go into it.
struct View {
    viewport: Option<[f32; 4]>,
    draws: std::ops::Range<usize>,
}

pub struct Renderer {
    color_format: wgpu::TextureFormat,
    sample_count: u32,
    mesh: mesh::MeshPipeline,
    lines: lines::LinePipeline,
    lines_on_top: lines::LinePipeline,
    /// Unlit coloured triangles drawn over everything (the solid skeleton).
    solids_on_top: lines::LinePipeline,
    pub store: MeshStore,
    camera_buffer: wgpu::Buffer,
    palette_buffer: wgpu::Buffer,
    dq_buffer: wgpu::Buffer,
    palette_capacity: usize,
    instance_buffer: wgpu::Buffer,
    instance_capacity: usize,
    /// The scene's morph deltas (made by `set_scene`) and this frame's morph weights.
    morph_delta_buffer: wgpu::Buffer,
    morph_weight_buffer: wgpu::Buffer,
    morph_weight_capacity: usize,
    /// Instanced ghosts' tints, one vec4 per instance.
    tint_buffer: wgpu::Buffer,
    tint_capacity: usize,
    frame_group: wgpu::BindGroup,
    /// The frame group of the shadow pass: the same, less the skin cache (which the pass
    /// writes through its own group).
    shadow_frame_group: wgpu::BindGroup,
    /// Skins instanced ghosts once per frame for both their steps.
    ghost_skin: ghost_skin::GhostSkin,
    /// What the shadow pass skinned this frame, for the picture to read.
    skin_cache: skin_cache::SkinCache,
    draw_buffer: wgpu::Buffer,
    draw_capacity: usize,
    draw_stride: u64,
    draw_group: wgpu::BindGroup,
    scene: Option<mesh::GpuScene>,
    white_group: wgpu::BindGroup,
    /// Group 3: environment, shadow map, punctual lights.
    lighting: lighting::Lighting,
    look: Look,
    /// The lights [`Renderer::set_lighting`] fixed (empty: none at all); None: each frame's
    /// own ([`FrameInput::lights`]), or the default key light when the frame has none.
    lights_override: Option<Vec<PunctualLight>>,
    /// Every item in the single-light shading sinew had before PBR (`bench skin --clay`'s
    /// "today's frame").
    old_shading: bool,
    /// Pipelines built per draw's features ([`Renderer::set_shader_variants`]).
    shader_variants: bool,
    grid: Option<MeshId>,
    /// The grid's height (the ground receiver's plane).
    grid_y: f32,
    /// The key light's shadow map, its pass and the ground receiver.
    shadow: shadow::ShadowPass,
    overlay: MeshId,
    overlay_solids: MeshId,
    /// The vertex highlight's dots (solids, on top of the skeleton).
    overlay_highlight: MeshId,
    /// The IK handles' discs (viewer::handles), over everything.
    overlay_handles: MeshId,
    /// Motion trails (lines, on top).
    overlay_trails: MeshId,
    targets: Option<Targets>,
    // Scratch kept between frames so a frame does not allocate.
    items: Vec<DrawItem>,
    /// Each of `items`' cull, the same in every view.
    item_culls: Vec<variant::Cull>,
    draws: Vec<DrawRecord>,
    /// Translucent items' colour steps, held back until every translucent depth step is in.
    translucent_colour: Vec<DrawRecord>,
    views: Vec<View>,
    draw_bytes: Vec<u8>,
    /// World matrices of this frame's instances, then of its single draws.
    models: Vec<Mat4>,
    /// Draw calls the last [`Renderer::render`] recorded (atomic: `render` takes `&self`).
    draw_calls: AtomicU32,
    /// The environment (image-based light maps, rotation, intensity, background).
    pub env: ibl::SceneEnv,
}

impl Renderer {
    /// A renderer for `color_format` targets with the default MSAA ([`gpu::DEFAULT_MSAA`],
    /// or the largest count below it that the adapter supports).
    pub fn new(gpu: &Gpu, color_format: wgpu::TextureFormat) -> Self {
        Self::with_msaa(gpu, color_format, gpu::DEFAULT_MSAA)
    }

    /// A renderer with `samples`× MSAA (1: none), or the largest supported count below it.
    pub fn with_msaa(gpu: &Gpu, color_format: wgpu::TextureFormat, samples: u32) -> Self {
        let device = &gpu.device;
        let sample_count = gpu.sample_count_for(color_format, samples);
        let mesh = mesh::MeshPipeline::new(device, color_format, sample_count);
        let line = |depth, topology| {
            lines::LinePipeline::new(device, &mesh.frame_layout, color_format, sample_count, depth, topology)
        };
        let lines = line(lines::LineDepth::Tested, wgpu::PrimitiveTopology::LineList);
        let lines_on_top = line(lines::LineDepth::OnTop, wgpu::PrimitiveTopology::LineList);
        let solids_on_top = line(lines::LineDepth::OnTop, wgpu::PrimitiveTopology::TriangleList);
        let camera_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("camera uniform"),
            size: std::mem::size_of::<CameraUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let palette_capacity = 256;
        let (palette_buffer, dq_buffer) = Self::palette_buffers(device, palette_capacity);
        let instance_capacity = 16;
        let instance_buffer = Self::instance_buffer(device, instance_capacity);
        let morph_delta_buffer = Self::storage_buffer(device, "morph deltas", 16);
        let morph_weight_capacity = 64;
        let morph_weight_buffer = Self::storage_buffer(device, "morph weights", 4 * morph_weight_capacity as u64);
        let tint_capacity = 16;
        let tint_buffer = Self::storage_buffer(device, "instance tints", 16 * tint_capacity as u64);
        let buffers = [&camera_buffer, &palette_buffer, &dq_buffer, &instance_buffer, &morph_delta_buffer];
        let ghost_skin = ghost_skin::GhostSkin::new(device);
        let skin_cache = skin_cache::SkinCache::new(device);
        let (frame_group, shadow_frame_group) =
            frame_groups(&mesh, device, buffers, [&morph_weight_buffer, &tint_buffer], &ghost_skin, &skin_cache);
        let align = device.limits().min_uniform_buffer_offset_alignment as u64;
        let draw_stride = (std::mem::size_of::<DrawUniform>() as u64).div_ceil(align) * align;
        let draw_capacity = 64;
        let draw_buffer = Self::draw_buffer(device, draw_capacity, draw_stride);
        let draw_group = mesh.draw_group(device, &draw_buffer);
        let mut store = MeshStore::default();
        let overlay = store.add_dynamic(VertexFormat::Lines);
        let overlay_solids = store.add_dynamic(VertexFormat::Solids);
        let overlay_highlight = store.add_dynamic(VertexFormat::Solids);
        let overlay_handles = store.add_dynamic(VertexFormat::Solids);
        let overlay_trails = store.add_dynamic(VertexFormat::Lines);
        let white_group = mesh.white_group(gpu);
        let shadow = shadow::ShadowPass::new(
            device,
            [&mesh.frame_layout, &mesh.draw_layout],
            color_format,
            sample_count,
            skin_cache.supported.then(|| skin_cache.buffer()),
        );
        let mut lighting = lighting::Lighting::new(gpu, mesh.lighting_layout.clone());
        let look = Look::default();
        lighting.set(gpu, &Self::default_lighting(&[]));
        Self {
            lighting,
            look,
            lights_override: None,
            old_shading: false,
            shader_variants: true,
            color_format,
            sample_count,
            mesh,
            lines,
            lines_on_top,
            solids_on_top,
            store,
            camera_buffer,
            palette_buffer,
            dq_buffer,
            palette_capacity,
            instance_buffer,
            instance_capacity,
            morph_delta_buffer,
            morph_weight_buffer,
            morph_weight_capacity,
            tint_buffer,
            tint_capacity,
            frame_group,
            shadow_frame_group,
            ghost_skin,
            skin_cache,
            draw_buffer,
            draw_capacity,
            draw_stride,
            draw_group,
            scene: None,
            white_group,
            grid: None,
            grid_y: 0.0,
            shadow,
            overlay,
            overlay_solids,
            overlay_highlight,
            overlay_handles,
            overlay_trails,
            targets: None,
            items: Vec::new(),
            item_culls: Vec::new(),
            draws: Vec::new(),
            translucent_colour: Vec::new(),
            views: Vec::new(),
            draw_bytes: Vec::new(),
            models: Vec::new(),
            draw_calls: AtomicU32::new(0),
            env: ibl::SceneEnv::new(color_format, sample_count),
        }
    }

    /// Ghost items (one per primitive and view) the ghost-skin pass has skinned since the
    /// renderer was made: it runs only when the ghosts' poses (or morph weights, skinning mode)
    /// changed since its last run.
    pub fn ghost_skin_runs(&self) -> u32 {
        self.ghost_skin.runs()
    }

    /// Draw calls (of any kind) the last [`Renderer::render`] recorded.
    pub fn draw_calls(&self) -> u32 {
        self.draw_calls.load(Ordering::Relaxed)
    }

    pub fn sample_count(&self) -> u32 {
        self.sample_count
    }

    pub fn color_format(&self) -> wgpu::TextureFormat {
        self.color_format
    }

    /// Whether wireframe materials draw as lines on this adapter.
    pub fn has_wireframe(&self) -> bool {
        self.mesh.wireframe.is_some()
    }

    /// Exposure, tone mapping and clay for the frames that follow (the background pass
    /// applies the same exposure and tone mapping).
    pub fn set_look(&mut self, look: Look) {
        self.look = look;
        self.env.exposure_ev = look.exposure;
        self.env.tone_map = match look.tone_map {
            ToneMap::Neutral => ibl::ToneMap::Neutral,
            ToneMap::Aces => ibl::ToneMap::Aces,
            ToneMap::None => ibl::ToneMap::None,
        };
    }

    /// Rebuilds group 3 from the renderer's environment (`env`: its maps, rotation and
    /// intensity; without maps the sky/ground ambient of [`Renderer::default_lighting`]) and
    /// `lights` (none: the default key light). Call after changing `env`.
    /// Lights given here replace every frame's; none leaves them to each frame (the file's,
    /// or the default key light).
    pub fn update_lighting(&mut self, gpu: &Gpu, lights: &[PunctualLight]) {
        self.lights_override = (!lights.is_empty()).then(|| lights.to_vec());
        let mut inputs = Self::default_lighting(lights);
        inputs.env = self.env.maps.as_ref().map(|m| lighting::EnvironmentView {
            specular: &m.specular,
            mip_count: m.mip_count,
            brdf_lut: &m.brdf_lut,
            sh: m.sh,
            world_to_env: ibl::world_to_env(self.env.view.rotate_deg),
            intensity: self.env.view.intensity,
        });
        self.lighting.set(gpu, &inputs);
    }

    pub fn look(&self) -> Look {
        self.look
    }

    /// Draw every item in the old single-light shading (for timing it against PBR).
    pub fn set_old_shading(&mut self, on: bool) {
        self.old_shading = on;
    }

    /// Group 3 from `inputs` (an environment, a shadow map, punctual lights).
    /// Its lights replace every frame's from now on (none: no punctual light at all); the
    /// shadow map is the renderer's own, drawn each frame from the key light among them.
    pub fn set_lighting(&mut self, gpu: &Gpu, inputs: &LightingInputs) {
        self.lights_override = Some(inputs.lights.to_vec());
        self.lighting.set(gpu, inputs);
    }

    /// The light a file is seen in until an environment and the shadow work provide
    /// theirs: `lights`, or when there are none the default key light
    /// ([`shadow::DEFAULT_KEY_LIGHT`]), with a sky/ground gradient as diffuse ambient and no specular
    /// environment.
    pub fn default_lighting(lights: &[PunctualLight]) -> LightingInputs<'_> {
        // The default key light (render::shadow), the one that casts the shadow.
        const KEY: [PunctualLight; 1] = [shadow::DEFAULT_KEY_LIGHT];
        LightingInputs {
            env: None,
            shadow: None,
            lights: if lights.is_empty() { &KEY } else { lights },
            ambient_sh: lighting::gradient_sh([0.38, 0.40, 0.45], [0.16, 0.15, 0.14]),
        }
    }

    fn storage_buffer(device: &wgpu::Device, label: &str, size: u64) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: size.max(16),
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    fn rebuild_frame_group(&mut self, device: &wgpu::Device) {
        let buffers = [
            &self.camera_buffer,
            &self.palette_buffer,
            &self.dq_buffer,
            &self.instance_buffer,
            &self.morph_delta_buffer,
        ];
        let per_draw = [&self.morph_weight_buffer, &self.tint_buffer];
        (self.frame_group, self.shadow_frame_group) =
            frame_groups(&self.mesh, device, buffers, per_draw, &self.ghost_skin, &self.skin_cache);
    }

    /// The joint matrix and joint dual-quaternion storage buffers for `joints` joints.
    fn palette_buffers(device: &wgpu::Device, joints: usize) -> (wgpu::Buffer, wgpu::Buffer) {
        let make = |label, size: usize| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: (joints * size) as u64,
                usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })
        };
        (
            make("joint matrices (LBS)", 64),
            make("joint dual quaternions (DQS)", std::mem::size_of::<crate::skin::GpuJointDq>()),
        )
    }

    fn instance_buffer(device: &wgpu::Device, instances: usize) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("instance world matrices"),
            size: (instances * 64) as u64,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    fn draw_buffer(device: &wgpu::Device, draws: usize, stride: u64) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("per-draw uniforms"),
            size: draws as u64 * stride,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    /// Uploads the scene's geometry and textures into the store (replacing the previous
    /// scene's), and a ground grid under `bounds`.
    pub fn set_scene(&mut self, gpu: &Gpu, scene: &Scene, bounds: &Aabb) {
        if let Some(old) = self.scene.take() {
            for id in old.mesh_ids() {
                self.store.remove(id);
            }
        }
        let gpu_scene = mesh::GpuScene::upload(gpu, &self.mesh, &mut self.store, scene);
        self.ghost_skin.set_scene(gpu, scene, &gpu_scene);
        let deltas: &[u8] = bytemuck::cast_slice(&gpu_scene.deltas);
        self.morph_delta_buffer = Self::storage_buffer(&gpu.device, "morph deltas", deltas.len() as u64);
        gpu.queue.write_buffer(&self.morph_delta_buffer, 0, deltas);
        self.scene = Some(gpu_scene);
        self.rebuild_frame_group(&gpu.device);
        self.set_grid(gpu, bounds);
    }

    /// A ground grid under `bounds` (see [`Renderer::push_grid`]).
    pub fn set_grid(&mut self, gpu: &Gpu, bounds: &Aabb) {
        if let Some(old) = self.grid.take() {
            self.store.remove(old);
        }
        let lines = lines::grid_lines(bounds);
        self.grid_y = if bounds.is_empty() { 0.0 } else { bounds.min.y };
        self.grid = Some(self.store.add_static(&gpu.device, VertexFormat::Lines, bytemuck::cast_slice(&lines), &[]));
    }

    /// Adds one instanced item per primitive of `n.node`, its instances at `n.placements`.
    pub fn push_instanced(&self, frame: &mut FrameItems, scene: &Scene, n: &InstancedNode) {
        if n.placements.is_empty() {
            return;
        }
        let models = frame.instance_models.len() as u32;
        frame.instance_models.extend(n.placements.iter().map(|p| *p * n.transform));
        let inst = Instances { first: 0, count: n.placements.len() as u32, models, palette_stride: n.joints };
        let draw = NodeDraw {
            node: n.node,
            transform: n.transform,
            skin: Some(n.skin),
            instances: Some(inst),
            morph: &[],
            weight_joint: n.weight_joint,
            tint: None,
        };
        self.push_node(frame, scene, draw);
    }

    /// Adds the items of one mesh node's primitives (one item each).
    pub fn push_node(&self, frame: &mut FrameItems, scene: &Scene, draw: NodeDraw) {
        let NodeDraw { node, transform, skin, instances, morph, weight_joint, tint } = draw;
        let Some(gpu_scene) = &self.scene else { return };
        let n = &scene.nodes[node];
        let mesh = n.mesh.unwrap_or(0);
        for (pi, prim) in scene.meshes[mesh].primitives.iter().enumerate() {
            let Some((id, material)) = gpu_scene.primitive(mesh, pi) else { continue };
            let m = material.and_then(|m| scene.materials.get(m)).cloned().unwrap_or_default();
            let skinned = skin.filter(|_| prim.is_skinned() && n.skin.is_some());
            let morph = gpu_scene.morph_slot(mesh, pi).map(|slot| {
                let weights = frame.morph_weights.len() as u32;
                // A node without weights of its own draws its mesh's defaults.
                let source = if morph.is_empty() { &scene.meshes[mesh].weights[..] } else { morph };
                frame.morph_weights.extend((0..slot.targets as usize).map(|t| source.get(t).copied().unwrap_or(0.0)));
                MorphDraw { slot, weights }
            });
            let material = match tint {
                Some(tint) => Material { base_color: tint, translucent: true, flat: prim.flat, ..Material::default() },
                None => Material {
                    base_color: m.base_color,
                    gltf_material: material.filter(|&i| i < scene.materials.len()),
                    blend: (m.alpha_mode == crate::scene::AlphaMode::Blend).then(|| gpu_scene.center(mesh, pi)),
                    // No NORMAL in the file: the faces' own normals, from the fragment stage.
                    flat: prim.flat,
                    single_sided: !m.double_sided,
                    weight_joint: weight_joint.map(|(s, j)| {
                        // Meshes of other skins show weight 0 everywhere.
                        if n.skin == Some(s) && skinned.is_some() { j as u32 } else { u32::MAX }
                    }),
                    ..Material::default()
                },
            };
            frame.items.push(DrawItem {
                mesh: id,
                transform,
                material,
                skin: skinned,
                instances,
                morph,
                dqs_map: skinned.and_then(|_| gpu_scene.blend_map(mesh, pi)),
            });
        }
    }

    /// Adds the items of ghosts of one mesh node: one instanced, translucent item per primitive
    /// whose instances carry their own world matrix, palette, morph weights and tint.
    pub fn push_ghosts(&self, frame: &mut FrameItems, scene: &Scene, g: &GhostNode) {
        let count = g.transforms.len().min(g.tints.len());
        if count == 0 {
            return;
        }
        let models = frame.instance_models.len() as u32;
        frame.instance_models.extend_from_slice(&g.transforms[..count]);
        let tints = frame.instance_tints.len() as u32;
        frame.instance_tints.extend_from_slice(&g.tints[..count]);
        let inst = Instances { first: 0, count: count as u32, models, palette_stride: g.palette_stride };
        let first = frame.items.len();
        let morph_of = |i: usize| g.morph.get(i).copied().unwrap_or(&[]);
        let draw = NodeDraw {
            node: g.node,
            transform: g.transforms[0],
            skin: g.skin,
            instances: Some(inst),
            morph: morph_of(0),
            weight_joint: None,
            tint: Some(g.tints[0]),
        };
        self.push_node(frame, scene, draw);
        let defaults = scene.nodes[g.node].mesh.and_then(|m| scene.meshes.get(m)).map_or(&[][..], |m| &m.weights[..]);
        for item in &mut frame.items[first..] {
            item.material.instance_tints = Some(tints);
            // Every instance's weights in a row, `targets` apart (instance 0's from push_node
            // are left unused).
            if let Some(md) = &mut item.morph {
                md.weights = frame.morph_weights.len() as u32;
                for i in 0..count {
                    let source = if morph_of(i).is_empty() { defaults } else { morph_of(i) };
                    let targets = 0..md.slot.targets as usize;
                    frame.morph_weights.extend(targets.map(|t| source.get(t).copied().unwrap_or(0.0)));
                }
            }
        }
    }

    /// Adds the ground grid.
    pub fn push_grid(&self, frame: &mut FrameItems) {
        if let Some(grid) = self.grid {
            frame.items.push(DrawItem {
                mesh: grid,
                transform: Mat4::IDENTITY,
                material: Material::default(),
                skin: None,
                instances: None,
                morph: None,
                dqs_map: None,
            });
        }
    }

    /// Uploads `triangles` (three vertices each) as this frame's solid overlay and adds it,
    /// over everything, in the order given (so outlines drawn first stay behind fills).
    pub fn push_overlay_solids(&mut self, gpu: &Gpu, frame: &mut FrameItems, triangles: &[LineVertex]) {
        self.push_on_top(gpu, frame, self.overlay_solids, triangles);
    }

    /// Uploads `triangles` as this frame's vertex highlight (see [`crate::highlight`]) and
    /// adds it over everything; push it after the skeleton so the dots stay in front.
    pub fn push_highlight(&mut self, gpu: &Gpu, frame: &mut FrameItems, triangles: &[LineVertex]) {
        self.push_on_top(gpu, frame, self.overlay_highlight, triangles);
    }

    /// Uploads `triangles` as this frame's IK handles and adds them over everything; push
    /// them last so they stay in front.
    pub fn push_handles(&mut self, gpu: &Gpu, frame: &mut FrameItems, triangles: &[LineVertex]) {
        self.push_on_top(gpu, frame, self.overlay_handles, triangles);
    }

    /// Writes `vertices` into the overlay mesh `mesh` (lines or solids, by its format) and adds
    /// it, drawn over everything.
    fn push_on_top(&mut self, gpu: &Gpu, frame: &mut FrameItems, mesh: MeshId, vertices: &[LineVertex]) {
        if vertices.is_empty() {
            return;
        }
        self.store.write(&gpu.device, &gpu.queue, mesh, bytemuck::cast_slice(vertices), &[]);
        frame.items.push(DrawItem {
            mesh,
            transform: Mat4::IDENTITY,
            material: Material { on_top: true, ..Material::default() },
            skin: None,
            instances: None,
            morph: None,
            dqs_map: None,
        });
    }

    /// Uploads `lines` (pairs of vertices) as this frame's motion trails and adds them, on top.
    pub fn push_trail_lines(&mut self, gpu: &Gpu, frame: &mut FrameItems, lines: &[LineVertex]) {
        self.push_on_top(gpu, frame, self.overlay_trails, lines);
    }

    /// Uploads `lines` (pairs of vertices) as this frame's overlay and adds it, on top.
    pub fn push_overlay(&mut self, gpu: &Gpu, frame: &mut FrameItems, lines: &[LineVertex]) {
        self.push_on_top(gpu, frame, self.overlay, lines);
    }

    /// Builds the per-draw data of this frame and uploads it with the palettes.
    pub fn prepare(&mut self, gpu: &Gpu, frame: &FrameInput, size: (u32, u32)) {
        self.ensure_targets(&gpu.device, size);
        let (halves, aspect) = views_of(frame, size);
        self.write_camera(&gpu.queue, frame.camera, aspect);
        // The shadow first: whether it is drawn decides which draws the skin cache serves.
        let grid_shown = self.grid.is_some_and(|g| frame.items.iter().any(|i| i.mesh == g));
        let shadow_frame = shadow::ShadowFrame {
            enabled: frame.shadows,
            lights: self.lights_override.as_deref().unwrap_or(frame.lights),
            default_key: self.lights_override.is_none(),
            focus: frame.shadow_focus,
            ground_y: grid_shown.then_some(self.grid_y),
            camera_view_proj: frame.camera.view_projection(aspect),
            viewport: halves[0].0.map_or((size.0 as f32, size.1 as f32), |v| (v[2], v[3])),
        };
        self.shadow.prepare(&gpu.device, &gpu.queue, &shadow_frame);
        self.build_draws(frame, &halves);
        self.upload(gpu, frame);
        let map = &self.shadow.map;
        let view = self.shadow.key.filter(|_| map.enabled).map(|k| lighting::ShadowView {
            view: &map.view,
            view_proj: map.view_proj,
            light: k as u32,
            depth_bias: map.depth_bias,
            normal_offset: map.normal_bias,
            size: map.size,
        });
        self.lighting.set_frame(gpu, view, &self.shadow.lights);
        self.choose_pipelines(&gpu.device);
    }

    /// What a draw can reach in the mesh shader, from its uniform and material.
    fn draw_features(&self, item: &DrawItem, draw: &DrawUniform) -> variant::Features {
        let material = item.material.gltf_material;
        let (textures, alpha_mask) = self.scene.as_ref().map_or((0, false), |s| s.material_features(material));
        variant::Features {
            textures,
            alpha_mask,
            pbr: draw.flags[2] == 1,
            exact_shading: true,
            shadow: false,
            ibl: false,
            positional_lights: false,
            weights: draw.view[0] == 1,
            flat: draw.view[2] == 1,
            tone_map: self.look.tone_map.shader_id(),
            skin: if draw.flags[1] == 1 { draw.flags[3] } else { variant::SKIN_NONE },
            eight_influences: self.store.get(item.mesh).is_none_or(|m| m.eight_influences),
            skin_cached: false,
            // Set with the frame's palettes (Renderer::draw_cull).
            cull: variant::Cull::None,
        }
    }

    /// Which side of `item`'s triangles the rasterizer drops: none unless its material is
    /// single-sided; then the back, or the front where every instance's world matrix times
    /// every joint matrix its mesh is weighted by mirrors (both sides where some do and some
    /// do not, or where that is not known).
    fn draw_cull(&self, item: &DrawItem, frame: &FrameInput) -> variant::Cull {
        if !item.material.single_sided {
            return variant::Cull::None;
        }
        let (first, count, stride) = item.instances.map_or((0, 1, 0), |i| (i.first, i.count, i.palette_stride));
        let joints = match item.skin {
            Some(_) => match self.store.get(item.mesh).and_then(|m| m.joints.as_deref()) {
                Some(joints) => joints,
                None => return variant::Cull::None,
            },
            None => &[],
        };
        let (mut kept, mut mirrored) = (false, false);
        for i in first..first + count {
            let model = match item.instances {
                Some(inst) => frame.instance_models.get((inst.models + i) as usize),
                None => Some(&item.transform),
            };
            let Some(model) = model else { return variant::Cull::None };
            let model_mirrors = variant::mirrors(model);
            let mut note = |m: bool| if m { mirrored = true } else { kept = true };
            // Unskinned, or skinned with no weight (every vertex at the origin, as the shader's
            // zero matrix keeps the world matrix's handedness).
            let Some(range) = item.skin.filter(|_| !joints.is_empty()) else {
                note(model_mirrors);
                continue;
            };
            for &j in joints {
                let at = range.offset as usize + (i * stride) as usize + usize::from(j);
                let Some(joint) = frame.palettes.lbs.get(at) else { return variant::Cull::None };
                note(model_mirrors != variant::mirrors(joint));
            }
        }
        variant::Cull::single_sided(kept, mirrored)
    }

    /// Each mesh draw's pipeline: the variant for its features and this frame's environment
    /// and shadow (built the first time they meet).
    fn choose_pipelines(&mut self, device: &wgpu::Device) {
        let lit = self.lighting.features();
        let generic = !self.shader_variants;
        if self.shadow.active() {
            let first_view = self.views.first().map_or(0..0, |v| v.draws.clone());
            for d in &self.draws[first_view] {
                self.shadow.prepare_caster(device, caster_key(d));
            }
        }
        for d in &mut self.draws {
            let item = &self.items[d.item];
            let m = &item.material;
            let skinned = self.store.get(item.mesh).is_some_and(|mesh| mesh.format == VertexFormat::Skinned);
            let kind = match (d.pre_skinned, d.depth_only) {
                _ if !skinned => None,
                (true, true) => None,
                (true, false) => Some(mesh::Kind::Ghost),
                _ if m.translucent && d.depth_only => Some(mesh::Kind::TranslucentDepth),
                _ if m.translucent => Some(mesh::Kind::Translucent),
                _ if m.blend.is_some() => Some(mesh::Kind::Blend),
                _ => Some(mesh::Kind::Opaque),
            };
            let features = match generic {
                true => variant::Features { cull: d.features.cull, ..variant::Features::ALL },
                false => variant::Features {
                    ibl: lit.ibl,
                    shadow: lit.shadow,
                    positional_lights: lit.positional,
                    ..d.features
                },
            };
            d.pipeline = kind.map(|k| self.mesh.variant(device, k, features));
        }
    }

    /// Whether draws get pipelines built for their features (the default) or the generic
    /// pipelines that decide everything at run time (to check the variants against them).
    pub fn set_shader_variants(&mut self, on: bool) {
        self.shader_variants = on;
    }

    /// Draws of the last [`Renderer::prepare`] whose vertices the shadow pass skinned into the
    /// skin cache, and whether the adapter has the cache at all (`VERTEX_WRITABLE_STORAGE`).
    pub fn skin_cache_draws(&self) -> (usize, bool) {
        (self.draws.iter().filter(|d| d.cached).count(), self.skin_cache.supported)
    }

    /// Mesh pipeline variants built so far (each is one shader compile).
    pub fn pipeline_variants(&self) -> usize {
        self.mesh.variant_count()
    }

    /// The key light's shadow map of the last [`Renderer::prepare`] (`enabled` false: none).
    pub fn shadow_map(&self) -> &ShadowMap {
        &self.shadow.map
    }

    /// The lights of the last [`Renderer::prepare`] and which one casts the
    /// shadow.
    pub fn frame_lights(&self) -> (&[PunctualLight], Option<usize>) {
        (&self.shadow.lights, self.shadow.key)
    }

    /// The shadow pass: the first view's opaque skinned items (in that view's skinning mode),
    /// depth only, from the key light. Returns its draw calls.
    fn render_shadow(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) -> u32 {
        let Some(view) = self.views.first().filter(|_| self.shadow.active()) else { return 0 };
        let mut pass = self.shadow.begin(encoder, timestamps);
        pass.set_bind_group(0, &self.shadow_frame_group, &[]);
        let mut calls = 0;
        for d in &self.draws[view.draws.clone()] {
            let item = &self.items[d.item];
            let Some((vertices, indices, n)) = shadow_caster(&self.store, item) else { continue };
            match (d.cached, self.shadow.cache_writer(caster_key(d)), self.shadow.caster(caster_key(d))) {
                (true, Some((writer, cache)), _) => {
                    pass.set_pipeline(writer);
                    pass.set_bind_group(3, cache, &[]);
                }
                (false, _, Some(caster)) => pass.set_pipeline(caster),
                _ => continue,
            }
            pass.set_bind_group(1, &self.draw_group, &[d.uniform_offset]);
            pass.set_vertex_buffer(0, vertices.slice(..));
            pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..n, 0, item.instances.map_or(0..1, |i| i.first..i.first + i.count));
            calls += 1;
        }
        calls
    }

    /// The camera and key light of this frame, for views of `aspect`.
    fn write_camera(&self, queue: &wgpu::Queue, camera: &Camera, aspect: f32) {
        let eye = camera.eye();
        let look = &self.look;
        // The inspection views' key light: from above, to the upper left of the viewer.
        let light = (camera.rotation * Vec3::new(-0.45, 0.55, 0.7)).normalize() + Vec3::new(0.0, 0.35, 0.0);
        let cam = CameraUniform {
            view_proj: camera.view_projection(aspect).to_cols_array(),
            eye: eye.extend(1.0).to_array(),
            light_dir: light.normalize().extend(0.0).to_array(),
            look: [look.exposure.exp2(), look.tone_map.shader_id() as f32, look.clay as u32 as f32, 0.0],
        };
        queue.write_buffer(&self.camera_buffer, 0, bytemuck::bytes_of(&cam));
        self.env.write_camera(queue, camera.view_projection(aspect));
    }

    /// One draw record per item and view (the views' shader modes), depth-tested items first,
    /// then what is drawn on top; the world matrices of single draws after the instances'.
    fn build_draws(&mut self, frame: &FrameInput, halves: &ViewModes) {
        self.items.clear();
        self.draws.clear();
        self.views.clear();
        self.draw_bytes.clear();
        self.ghost_skin.begin();
        self.skin_cache.begin();
        // Every skinned item reads its world matrix from the instance buffer (a single draw
        // is one instance), so the vertex shader has one path and no branch on instancing.
        self.models.clear();
        self.models.extend_from_slice(frame.instance_models);
        let single_models = self.models.len() as u32;
        let mut singles = 0u32;
        // Opaque items, then blended ones far to near, then translucent ones (ghosts) over
        // them, then what is drawn on top.
        let opaque = |i: &&DrawItem| !i.material.on_top && !i.material.translucent && i.material.blend.is_none();
        self.items.extend(frame.items.iter().filter(opaque));
        let first_blend = self.items.len();
        self.items.extend(frame.items.iter().filter(|i| !i.material.on_top && i.material.blend.is_some()));
        let view_proj = frame.camera.view_projection(1.0);
        let depth = |i: &DrawItem| {
            let model =
                i.instances.and_then(|n| frame.instance_models.get(n.models as usize)).copied().unwrap_or(i.transform);
            let c = view_proj * (model * i.material.blend.unwrap_or_default().extend(1.0));
            c.w
        };
        self.items[first_blend..].sort_by(|a, b| depth(b).total_cmp(&depth(a)));
        self.items.extend(frame.items.iter().filter(|i| !i.material.on_top && i.material.translucent));
        self.items.extend(frame.items.iter().filter(|i| i.material.on_top));
        let mut culls = std::mem::take(&mut self.item_culls);
        culls.clear();
        culls.extend(self.items.iter().map(|item| self.draw_cull(item, frame)));
        self.item_culls = culls;
        for &(viewport, shader_mode) in halves.iter().filter(|h| h.1 != u32::MAX) {
            let start = self.draws.len();
            for (index, item) in self.items.iter().enumerate() {
                let model_index = match item.instances {
                    Some(i) => i.models,
                    None => {
                        singles += 1;
                        single_models + singles - 1
                    }
                };
                let mut draw = draw_uniform(item, shader_mode, model_index, frame);
                if self.old_shading {
                    draw.flags[2] = 0;
                }
                let features = self.draw_features(item, &draw);
                // Instanced ghosts: skinned once by the ghost-skin pass, placed by vs_ghost.
                let ghost =
                    item.instances.filter(|_| item.material.translucent && item.material.instance_tints.is_some());
                let pre = ghost.and_then(|i| self.ghost_skin.job(item.mesh, &draw, i.count, frame));
                if let Some((first, vertices)) = pre {
                    draw.flags[0] = first;
                    draw.flags[1] = vertices;
                }
                let cached = self.views.is_empty()
                    && self.shadow.active()
                    && assign_skin_cache(&self.store, &mut self.skin_cache, item, &mut draw);
                let features = variant::Features { skin_cached: cached, cull: self.item_culls[index], ..features };
                if item.instances.is_none() {
                    self.models.push(item.transform);
                }
                let at = self.draw_bytes.len();
                self.draw_bytes.extend_from_slice(bytemuck::bytes_of(&draw));
                self.draw_bytes.resize(at + self.draw_stride as usize, 0);
                let uniform_offset = at as u32;
                let record = DrawRecord {
                    item: index,
                    uniform_offset,
                    depth_only: false,
                    pre_skinned: pre.is_some(),
                    cached,
                    features,
                    pipeline: None,
                };
                if item.material.translucent {
                    // Every translucent depth step first, then every colour step: at each pixel
                    // the nearest ghost is blended once, whatever the order of ghosts and
                    // primitives.
                    self.draws.push(DrawRecord { depth_only: true, ..record });
                    self.translucent_colour.push(record);
                } else {
                    self.draws.append(&mut self.translucent_colour);
                    self.draws.push(record);
                }
            }
            self.draws.append(&mut self.translucent_colour);
            self.views.push(View { viewport, draws: start..self.draws.len() });
        }
    }

    /// Grows the buffers that are too small for this frame and writes the palettes, the
    /// instances' world matrices, the morph weights and the draw records.
    fn upload(&mut self, gpu: &Gpu, frame: &FrameInput) {
        let (device, queue) = (&gpu.device, &gpu.queue);
        let palettes = frame.palettes;
        let joints = palettes.lbs.len().max(1);
        let instances = self.models.len().max(1);
        if joints > self.palette_capacity || instances > self.instance_capacity {
            if joints > self.palette_capacity {
                self.palette_capacity = joints.next_power_of_two();
                (self.palette_buffer, self.dq_buffer) = Self::palette_buffers(device, self.palette_capacity);
            }
            if instances > self.instance_capacity {
                self.instance_capacity = instances.next_power_of_two();
                self.instance_buffer = Self::instance_buffer(device, self.instance_capacity);
            }
            self.rebuild_frame_group(device);
        }
        if frame.morph_weights.len() > self.morph_weight_capacity {
            self.morph_weight_capacity = frame.morph_weights.len().next_power_of_two();
            self.morph_weight_buffer =
                Self::storage_buffer(device, "morph weights", 4 * self.morph_weight_capacity as u64);
            self.rebuild_frame_group(device);
        }
        if !frame.morph_weights.is_empty() {
            queue.write_buffer(&self.morph_weight_buffer, 0, bytemuck::cast_slice(frame.morph_weights));
        }
        if frame.instance_tints.len() > self.tint_capacity {
            self.tint_capacity = frame.instance_tints.len().next_power_of_two();
            self.tint_buffer = Self::storage_buffer(device, "instance tints", 16 * self.tint_capacity as u64);
            self.rebuild_frame_group(device);
        }
        if !frame.instance_tints.is_empty() {
            queue.write_buffer(&self.tint_buffer, 0, bytemuck::cast_slice(frame.instance_tints));
        }
        if !self.models.is_empty() {
            queue.write_buffer(&self.instance_buffer, 0, bytemuck::cast_slice(&self.models));
        }
        if self.draws.len() > self.draw_capacity {
            self.draw_capacity = self.draws.len().next_power_of_two();
            self.draw_buffer = Self::draw_buffer(device, self.draw_capacity, self.draw_stride);
            self.draw_group = self.mesh.draw_group(device, &self.draw_buffer);
        }
        if !palettes.lbs.is_empty() {
            queue.write_buffer(&self.palette_buffer, 0, bytemuck::cast_slice(&palettes.lbs));
        }
        if !palettes.dqs.is_empty() {
            queue.write_buffer(&self.dq_buffer, 0, bytemuck::cast_slice(&palettes.dqs));
        }
        if !self.draw_bytes.is_empty() {
            queue.write_buffer(&self.draw_buffer, 0, &self.draw_bytes);
        }
        let read = [&self.palette_buffer, &self.dq_buffer, &self.morph_delta_buffer, &self.morph_weight_buffer];
        let ghosts_grew = self.ghost_skin.finish(gpu, read);
        let cache_grew = self.skin_cache.finish(device);
        if cache_grew {
            self.shadow.set_cache(device, self.skin_cache.buffer());
        }
        if ghosts_grew || cache_grew {
            self.rebuild_frame_group(device);
        }
    }

    fn ensure_targets(&mut self, device: &wgpu::Device, size: (u32, u32)) {
        let size = (size.0.max(1), size.1.max(1));
        if self.targets.as_ref().is_some_and(|t| t.size == size) {
            return;
        }
        let extent = wgpu::Extent3d { width: size.0, height: size.1, depth_or_array_layers: 1 };
        let make = |label, format, samples| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: extent,
                    mip_level_count: 1,
                    sample_count: samples,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        };
        let msaa = (self.sample_count > 1).then(|| make("msaa colour", self.color_format, self.sample_count));
        let depth = make("depth", DEPTH_FORMAT, self.sample_count);
        self.targets = Some(Targets { size, msaa, depth });
    }

    /// Records the scene pass into `view` (cleared first). Call [`Renderer::prepare`] before.
    pub fn render(&self, encoder: &mut wgpu::CommandEncoder, view: &wgpu::TextureView) {
        self.render_timed(encoder, view, None);
    }

    /// [`Renderer::render`] with GPU timestamps from `timer` (one that has begun a frame):
    /// its pass [`SCENE_PASS`] times the scene pass (which includes the MSAA resolve into
    /// `view`), its pass [`SHADOW_PASS`] the shadow map's depth pass.
    pub fn render_timed(&self, encoder: &mut wgpu::CommandEncoder, view: &wgpu::TextureView, timer: Option<&GpuTimer>) {
        let Some(targets) = &self.targets else { return };
        self.ghost_skin.encode(encoder);
        let shadow_calls = self.render_shadow(encoder, timer.and_then(|t| t.writes(SHADOW_PASS)));
        let timestamps = timer.and_then(|t| t.writes(SCENE_PASS));
        let (color, resolve) = match &targets.msaa {
            Some(msaa) => (msaa, Some(view)),
            None => (view, None),
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("scene pass"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: color,
                depth_slice: None,
                resolve_target: resolve,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(CLEAR_COLOR),
                    store: if resolve.is_some() { wgpu::StoreOp::Discard } else { wgpu::StoreOp::Store },
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &targets.depth,
                depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard }),
                stencil_ops: None,
            }),
            timestamp_writes: timestamps,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        let (tw, th) = (targets.size.0 as f32, targets.size.1 as f32);
        let mut calls = shadow_calls;
        for v in &self.views {
            let [x, y, w, h] = v.viewport.unwrap_or([0.0, 0.0, tw, th]);
            pass.set_viewport(x, y, w, h, 0.0, 1.0);
            // The background first, behind everything the view draws.
            self.env.draw_background(&mut pass);
            // The ground receiver after the opaque items and the grid (it writes no depth and
            // is depth-tested, so it darkens the grid and the floor, not what stands on it),
            // before anything blended.
            let mut ground_drawn = false;
            for d in &self.draws[v.draws.clone()] {
                let item = &self.items[d.item];
                let m = &item.material;
                if !ground_drawn && (m.translucent || m.on_top || m.blend.is_some()) {
                    calls += self.shadow.draw_ground(&mut pass);
                    ground_drawn = true;
                }
                let Some(mesh) = self.store.get(item.mesh) else { continue };
                let Some(vertices) = &mesh.vertices else { continue };
                pass.set_bind_group(0, &self.frame_group, &[]);
                if mesh.format.unindexed() {
                    let pipe = match (mesh.format, m.on_top) {
                        (VertexFormat::Solids, _) => &self.solids_on_top,
                        (_, true) => &self.lines_on_top,
                        _ => &self.lines,
                    };
                    let store::Count::Direct(n) = mesh.count else { continue };
                    if n == 0 {
                        continue;
                    }
                    pass.set_pipeline(&pipe.pipeline);
                    pass.set_vertex_buffer(0, vertices.slice(..));
                    pass.draw(0..n, 0..1);
                    calls += 1;
                    continue;
                }
                let Some(indices) = &mesh.indices else { continue };
                let pipeline = match (mesh.format, m.wireframe, &self.mesh.wireframe) {
                    (VertexFormat::Skinned, _, _) if d.pre_skinned && d.depth_only => &self.mesh.ghost_depth,
                    (VertexFormat::Skinned, _, _) => match d.pipeline {
                        Some(p) => self.mesh.variant_pipeline(p),
                        None => continue,
                    },
                    (_, true, Some(wire)) => wire,
                    _ => &self.mesh.plain,
                };
                pass.set_pipeline(pipeline);
                pass.set_bind_group(1, &self.draw_group, &[d.uniform_offset]);
                let group = match (&self.scene, m.gltf_material) {
                    (Some(s), Some(t)) => s.material_group(Some(t)),
                    _ => &self.white_group,
                };
                pass.set_bind_group(2, group, &[]);
                pass.set_bind_group(3, &self.lighting.group, &[]);
                pass.set_vertex_buffer(0, vertices.slice(..));
                pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
                // Instance indices start at `first`, so the shader indexes world matrices and
                // palettes by them directly.
                let range = item.instances.map_or(0..1, |i| i.first..i.first + i.count);
                match &mesh.count {
                    store::Count::Direct(0) => {}
                    store::Count::Direct(n) => {
                        pass.draw_indexed(0..*n, 0, range);
                        calls += 1;
                    }
                    store::Count::Indirect(args) => {
                        pass.draw_indexed_indirect(args, 0);
                        calls += 1;
                    }
                }
            }
            if !ground_drawn {
                calls += self.shadow.draw_ground(&mut pass);
            }
        }
        self.draw_calls.store(calls, Ordering::Relaxed);
    }

    /// The viewports of this frame's views (one, or two for Split), for labels.
    pub fn view_rects(&self) -> Vec<[f32; 4]> {
        let (tw, th) = self.targets.as_ref().map_or((1.0, 1.0), |t| (t.size.0 as f32, t.size.1 as f32));
        self.views.iter().map(|v| v.viewport.unwrap_or([0.0, 0.0, tw, th])).collect()
    }
}

/// Helper for buffers made from data.
/// Up to two views: a viewport (None: the whole target) and its shader skinning mode
/// (`u32::MAX`: no such view).
type ViewModes = [(Option<[f32; 4]>, u32); 2];

/// The frame's views and their shader skinning modes (Split: two halves side by side, LBS
/// left and DQS right, one camera for both; `u32::MAX`: no second view), and one view's aspect.
fn views_of(frame: &FrameInput, size: (u32, u32)) -> (ViewModes, f32) {
    let full = frame.viewport.filter(|v| v[2] >= 1.0 && v[3] >= 1.0);
    let [x, y, w, h] = full.unwrap_or([0.0, 0.0, size.0 as f32, size.1.max(1) as f32]);
    let hw = (w * 0.5).floor().max(1.0);
    let halves: ViewModes = match frame.skinning {
        SkinningMode::Lbs => [(full, SHADER_LBS), (None, u32::MAX)],
        SkinningMode::Dqs => [(full, SHADER_DQS), (None, u32::MAX)],
        SkinningMode::Split => [(Some([x, y, hw, h]), SHADER_LBS), (Some([x + hw, y, w - hw, h]), SHADER_DQS)],
        SkinningMode::Blend => [(full, SHADER_BLEND), (None, u32::MAX)],
    };
    let aspect = halves[0].0.map_or(w / h, |v| v[2] / v[3].max(1.0));
    (halves, aspect)
}

/// One item's uniforms in a view drawn with `shader_mode`; `model_index`: its first world
/// matrix in the instance buffer.
fn draw_uniform(item: &DrawItem, shader_mode: u32, model_index: u32, frame: &FrameInput) -> DrawUniform {
    let m = &item.material;
    // flags.z: 1 = the PBR path; ghosts and the weight view keep the inspection shading.
    let pbr = !m.translucent && m.weight_joint.is_none();
    DrawUniform {
        model: item.transform.to_cols_array(),
        base_color: m.base_color,
        flags: [item.skin.map_or(0, |r| r.offset), item.skin.is_some() as u32, pbr as u32, shader_mode],
        view: [
            m.weight_joint.is_some() as u32,
            m.weight_joint.unwrap_or(0),
            m.flat as u32,
            frame.dqs_blend.clamp(0.0, 1.0).to_bits(),
        ],
        instance: match item.instances {
            Some(i) => [1, model_index, i.palette_stride, (m.translucent || m.blend.is_some()) as u32],
            None => [0, model_index, 0, (m.translucent || m.blend.is_some()) as u32],
        },
        morph: item.morph.map_or([0; 4], |d| [d.slot.base, d.slot.vertices, d.slot.targets, d.weights]),
        blend_map: {
            let (map, base) = item.dqs_map.filter(|_| !frame.ignore_dqs_maps).map_or((0, 0), |b| (1, b));
            let (tinted, first) = m.instance_tints.map_or((0, 0), |k| (1, k));
            [map, base, tinted, first]
        },
        cache: [0; 4],
    }
}

/// The shadow caster pipeline `d` needs.
fn caster_key(d: &DrawRecord) -> shadow::CasterKey {
    shadow::CasterKey { skin: d.features.skin, eight_influences: d.features.eight_influences, write_cache: d.cached }
}

/// The picture's frame group and the shadow pass's: the same buffers, except that the shadow
/// pass, which writes the skin cache through its own group, binds a placeholder in its place.
fn frame_groups(
    mesh: &mesh::MeshPipeline,
    device: &wgpu::Device,
    buffers: [&wgpu::Buffer; 5],
    [weights, tints]: [&wgpu::Buffer; 2],
    ghosts: &ghost_skin::GhostSkin,
    cache: &skin_cache::SkinCache,
) -> (wgpu::BindGroup, wgpu::BindGroup) {
    let group = |c| mesh.frame_group(device, buffers, weights, tints, [ghosts.output(), c]);
    (group(cache.buffer()), group(cache.placeholder()))
}

/// What the shadow pass draws of `item` (its vertices, indices and index count): skinned
/// meshes with indices, not ghosts or what is drawn on top. The one rule for
/// `Renderer::render_shadow` and the skin cache, so the cache serves exactly what is cast.
fn shadow_caster<'s>(store: &'s MeshStore, item: &DrawItem) -> Option<(&'s wgpu::Buffer, &'s wgpu::Buffer, u32)> {
    if item.material.translucent || item.material.on_top {
        return None;
    }
    let mesh = store.get(item.mesh).filter(|m| m.format == VertexFormat::Skinned)?;
    match (&mesh.vertices, &mesh.indices, &mesh.count) {
        (Some(v), Some(i), &store::Count::Direct(n)) if n > 0 => Some((v, i, n)),
        _ => None,
    }
}

/// Gives `item`'s draw in the first view a skin cache region when the shadow pass (drawn
/// this frame) casts it.
fn assign_skin_cache(
    store: &MeshStore,
    cache: &mut skin_cache::SkinCache,
    item: &DrawItem,
    draw: &mut DrawUniform,
) -> bool {
    let Some((vertices, _, _)) = shadow_caster(store, item) else { return false };
    let per_instance = vertices.size() / std::mem::size_of::<GpuVertex>() as u64;
    let (first_instance, count) = item.instances.map_or((0, 1), |i| (i.first, i.count));
    let Some(first) = cache.assign(per_instance, count as u64) else { return false };
    draw.cache = [first, first_instance, per_instance as u32, 1];
    true
}

fn buffer_init(device: &wgpu::Device, label: &str, contents: &[u8], usage: wgpu::BufferUsages) -> wgpu::Buffer {
    device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some(label), contents, usage })
}
