//! The skinned mesh pipeline and the scene's geometry on the GPU.

use std::collections::HashMap;

use wgpu::util::DeviceExt;

use super::store::{MeshId, MeshStore, VertexFormat};
use super::triangle_order;
use super::variant::Features;
use super::vertex::GpuVertex;
use super::{DEPTH_FORMAT, Gpu};
use crate::scene::{AlphaMode, Filter, Material, Primitive, Sampler, Scene, Texture, Wrap};

/// The shared skinning functions (shaders/skinning.wgsl).
pub const SKINNING_WGSL: &str = include_str!("../../shaders/skinning.wgsl");
/// A draw's morph-then-skin step (shaders/morph_skin.wgsl), after [`SKINNING_WGSL`].
pub const MORPH_SKIN_WGSL: &str = include_str!("../../shaders/morph_skin.wgsl");

/// The WGSL source of the mesh shader: the shared skinning functions plus the mesh stages
/// (and the ghosts' vertex stage, shaders/ghost_vertex.wgsl).
pub fn shader_source() -> String {
    let ghost = include_str!("../../shaders/ghost_vertex.wgsl");
    format!("{SKINNING_WGSL}\n{MORPH_SKIN_WGSL}\n{}\n{ghost}", include_str!("../../shaders/mesh.wgsl"))
}

/// What a mesh pipeline writes: colour and depth, depth only, or blended colour over a depth
/// already written.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Step {
    Opaque,
    Depth,
    Colour,
    /// glTF BLEND: blended over what is drawn, depth-tested but not written (items sorted
    /// far to near).
    Blend,
}

/// The mesh pipelines built per [`Features`] (see [`super::variant`]), on first use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// Skinned glTF primitives ([`GpuVertex`]).
    Opaque,
    /// glTF BLEND primitives, after every opaque item, far to near.
    Blend,
    /// Translucent items (onion-skin ghosts) in two steps: all their depth alone, then their
    /// colour alpha-blended where they are that depth, so each pixel shows one layer (hidden
    /// faces, and ghosts behind the nearest, do not blend in too).
    TranslucentDepth,
    Translucent,
    /// The colour step of ghosts skinned by the ghost-skin compute pass (`vs_ghost`).
    Ghost,
}

pub struct MeshPipeline {
    pub frame_layout: wgpu::BindGroupLayout,
    pub draw_layout: wgpu::BindGroupLayout,
    material_layout: wgpu::BindGroupLayout,
    /// Group 3 (see [`super::lighting`]).
    pub lighting_layout: wgpu::BindGroupLayout,
    shader: MeshShader,
    /// The variants built so far, and where each (kind, features) is among them.
    variants: Vec<wgpu::RenderPipeline>,
    variant_index: HashMap<(Kind, Features), u32>,
    /// The depth step of ghosts skinned by the ghost-skin compute pass (`vs_ghost_depth`).
    pub ghost_depth: wgpu::RenderPipeline,
    /// Position + normal meshes ([`crate::mc::MeshVertex`]), e.g. metaballs.
    pub plain: wgpu::RenderPipeline,
    /// The same as lines, where the adapter can draw polygons as lines.
    pub wireframe: Option<wgpu::RenderPipeline>,
}

/// The vertex layout of [`crate::mc::MeshVertex`].
fn plain_layout() -> wgpu::VertexBufferLayout<'static> {
    const ATTRS: [wgpu::VertexAttribute; 2] = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
    wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<crate::mc::MeshVertex>() as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &ATTRS,
    }
}

/// The ghosts read no vertex attributes (the compute pass skinned them): none fetched.
fn no_attributes() -> wgpu::VertexBufferLayout<'static> {
    wgpu::VertexBufferLayout { attributes: &[], ..GpuVertex::layout() }
}

pub use super::gpu::{storage_entry, storage_rw_entry};

pub fn uniform_entry(binding: u32, visibility: wgpu::ShaderStages, dynamic: bool) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: dynamic,
            min_binding_size: None,
        },
        count: None,
    }
}

/// The mesh pipelines' bind group layouts: the frame (camera, palettes, instances, morphs),
/// one draw (dynamic offset into the draw records), the material (five textures, their
/// samplers, the factors).
fn bind_group_layouts(device: &wgpu::Device) -> [wgpu::BindGroupLayout; 3] {
    let vf = wgpu::ShaderStages::VERTEX_FRAGMENT;
    let frame_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("frame: camera + joint palettes + instance world matrices"),
        entries: &[
            uniform_entry(0, vf, false),
            storage_entry(1, wgpu::ShaderStages::VERTEX),
            storage_entry(2, wgpu::ShaderStages::VERTEX),
            storage_entry(3, wgpu::ShaderStages::VERTEX),
            storage_entry(4, wgpu::ShaderStages::VERTEX),
            storage_entry(5, wgpu::ShaderStages::VERTEX),
            storage_entry(6, wgpu::ShaderStages::VERTEX),
            storage_entry(7, wgpu::ShaderStages::VERTEX),
            storage_entry(8, wgpu::ShaderStages::VERTEX),
        ],
    });
    let draw_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("draw: model + material factors"),
        entries: &[wgpu::BindGroupLayoutEntry {
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: true,
                min_binding_size: wgpu::BufferSize::new(std::mem::size_of::<super::DrawUniform>() as u64),
            },
            ..uniform_entry(0, vf, true)
        }],
    });
    let mut entries: Vec<wgpu::BindGroupLayoutEntry> = (0..TEXTURE_SLOTS as u32)
        .flat_map(|k| {
            let f = wgpu::ShaderStages::FRAGMENT;
            [
                wgpu::BindGroupLayoutEntry {
                    binding: 2 * k,
                    visibility: f,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 2 * k + 1,
                    visibility: f,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ]
        })
        .collect();
    entries.push(uniform_entry(2 * TEXTURE_SLOTS as u32, wgpu::ShaderStages::FRAGMENT, false));
    let material_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("material: textures, samplers, factors"),
        entries: &entries,
    });
    [frame_layout, draw_layout, material_layout]
}

/// One pipeline of the mesh shader: `entry`'s vertex stage, the fragment stage that fits
/// `step`, built with `constants` (see [`super::variant`]).
struct PipelineSpec<'a> {
    label: &'a str,
    entry: &'a str,
    buffer: wgpu::VertexBufferLayout<'static>,
    polygon_mode: wgpu::PolygonMode,
    step: Step,
    constants: &'a [(&'a str, f64)],
    cull_mode: Option<wgpu::Face>,
}

/// The mesh shader module and what every pipeline of it shares.
struct MeshShader {
    layout: wgpu::PipelineLayout,
    module: wgpu::ShaderModule,
    color_format: wgpu::TextureFormat,
    samples: u32,
}

impl MeshShader {
    fn build(&self, device: &wgpu::Device, spec: &PipelineSpec) -> wgpu::RenderPipeline {
        let step = spec.step;
        let compilation_options = wgpu::PipelineCompilationOptions { constants: spec.constants, ..Default::default() };
        device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(spec.label),
            layout: Some(&self.layout),
            vertex: wgpu::VertexState {
                module: &self.module,
                entry_point: Some(spec.entry),
                compilation_options: compilation_options.clone(),
                buffers: &[Some(spec.buffer.clone())],
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::TriangleList,
                // Only single-sided glTF materials are culled (variant::Cull); the rest is drawn
                // from both sides.
                cull_mode: spec.cull_mode,
                polygon_mode: spec.polygon_mode,
                ..Default::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(!matches!(step, Step::Colour | Step::Blend)),
                depth_compare: Some(match step {
                    Step::Colour => wgpu::CompareFunction::LessEqual,
                    _ => wgpu::CompareFunction::Less,
                }),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: wgpu::MultisampleState { count: self.samples, ..Default::default() },
            fragment: Some(wgpu::FragmentState {
                module: &self.module,
                entry_point: Some(match (step, spec.entry) {
                    (Step::Depth, _) => "fs_depth",
                    (_, "vs_plain") => "fs_plain",
                    _ => "fs_main",
                }),
                compilation_options,
                targets: &[Some(wgpu::ColorTargetState {
                    format: self.color_format,
                    blend: matches!(step, Step::Colour | Step::Blend).then_some(wgpu::BlendState::ALPHA_BLENDING),
                    write_mask: match step {
                        Step::Depth => wgpu::ColorWrites::empty(),
                        _ => wgpu::ColorWrites::ALL,
                    },
                })],
            }),
            multiview_mask: None,
            cache: None,
        })
    }
}

impl MeshPipeline {
    pub fn new(device: &wgpu::Device, color_format: wgpu::TextureFormat, samples: u32) -> Self {
        let [frame_layout, draw_layout, material_layout] = bind_group_layouts(device);
        let lighting_layout = super::lighting::Lighting::layout(device);
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("mesh pipeline layout"),
            bind_group_layouts: &[
                Some(&frame_layout),
                Some(&draw_layout),
                Some(&material_layout),
                Some(&lighting_layout),
            ],
            immediate_size: 0,
        });
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("mesh.wgsl"),
            source: wgpu::ShaderSource::Wgsl(shader_source().into()),
        });
        let shader = MeshShader { layout, module, color_format, samples };
        let fill = wgpu::PolygonMode::Fill;
        let spec = |label, entry, buffer, polygon_mode, step| PipelineSpec {
            label,
            entry,
            buffer,
            polygon_mode,
            step,
            constants: &[],
            cull_mode: None,
        };
        let ghost_depth =
            shader.build(device, &spec("ghost depth", "vs_ghost_depth", no_attributes(), fill, Step::Depth));
        let plain = shader.build(device, &spec("plain mesh pipeline", "vs_plain", plain_layout(), fill, Step::Opaque));
        let wireframe = device.features().contains(wgpu::Features::POLYGON_MODE_LINE).then(|| {
            let line = wgpu::PolygonMode::Line;
            shader.build(device, &spec("wireframe pipeline", "vs_plain", plain_layout(), line, Step::Opaque))
        });
        Self {
            frame_layout,
            draw_layout,
            material_layout,
            lighting_layout,
            shader,
            variants: Vec::new(),
            variant_index: HashMap::new(),
            ghost_depth,
            plain,
            wireframe,
        }
    }

    /// The variant of `kind` for a draw with `features`, built on first use; its index for
    /// [`MeshPipeline::variant_pipeline`].
    pub fn variant(&mut self, device: &wgpu::Device, kind: Kind, features: Features) -> u32 {
        // A stage that does not read a feature does not split variants by it.
        let features = match kind {
            Kind::TranslucentDepth => features.vertex_only(),
            Kind::Ghost => features.fragment_only(),
            _ => features,
        };
        if let Some(&i) = self.variant_index.get(&(kind, features)) {
            return i;
        }
        let (label, entry, buffer, step) = match kind {
            Kind::Opaque => ("mesh pipeline", "vs_main", GpuVertex::layout(), Step::Opaque),
            Kind::Blend => ("alpha blend", "vs_main", GpuVertex::layout(), Step::Blend),
            Kind::TranslucentDepth => ("translucent depth", "vs_main", GpuVertex::layout(), Step::Depth),
            Kind::Translucent => ("translucent colour", "vs_main", GpuVertex::layout(), Step::Colour),
            Kind::Ghost => ("ghost colour", "vs_ghost", no_attributes(), Step::Colour),
        };
        let constants = features.constants();
        // Translucent steps draw both sides (a ghost's nearest surface, whichever it is).
        let cull_mode = match kind {
            Kind::Opaque | Kind::Blend => features.cull.face(),
            _ => None,
        };
        let spec = PipelineSpec {
            label,
            entry,
            buffer,
            polygon_mode: wgpu::PolygonMode::Fill,
            step,
            constants: &constants,
            cull_mode,
        };
        let pipeline = self.shader.build(device, &spec);
        let index = self.variants.len() as u32;
        self.variants.push(pipeline);
        self.variant_index.insert((kind, features), index);
        index
    }

    /// A variant built by [`MeshPipeline::variant`].
    pub fn variant_pipeline(&self, index: u32) -> &wgpu::RenderPipeline {
        &self.variants[index as usize]
    }

    /// Variants built so far (each is one shader compile).
    pub fn variant_count(&self) -> usize {
        self.variants.len()
    }

    /// The frame's bind group: every buffer the vertex stage reads, one argument each.
    pub fn frame_group(
        &self,
        device: &wgpu::Device,
        [camera, palette, dqs, instance_models, morph_deltas]: [&wgpu::Buffer; 5],
        morph_weights: &wgpu::Buffer,
        instance_tints: &wgpu::Buffer,
        [ghost_skinned, skin_cache]: [&wgpu::Buffer; 2],
    ) -> wgpu::BindGroup {
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("frame group"),
            layout: &self.frame_layout,
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: camera.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 1, resource: palette.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 2, resource: dqs.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 3, resource: instance_models.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 4, resource: morph_deltas.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 5, resource: morph_weights.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 6, resource: instance_tints.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 7, resource: ghost_skinned.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 8, resource: skin_cache.as_entire_binding() },
            ],
        })
    }

    pub fn draw_group(&self, device: &wgpu::Device, draws: &wgpu::Buffer) -> wgpu::BindGroup {
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("draw group"),
            layout: &self.draw_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                    buffer: draws,
                    offset: 0,
                    size: wgpu::BufferSize::new(std::mem::size_of::<super::DrawUniform>() as u64),
                }),
            }],
        })
    }

    /// The material bind group of items without a glTF material (metaballs, ghosts, the
    /// ground): white, dielectric, roughness 0.5.
    pub fn white_group(&self, gpu: &Gpu) -> wgpu::BindGroup {
        let mut textures = Textures::new();
        let plain = Material { metallic: 0.0, roughness: 0.5, ..Material::default() };
        self.material_group(gpu, &mut textures, &plain, &[])
    }

    /// One material's bind group: its textures (white where absent) and factors.
    fn material_group(&self, gpu: &Gpu, textures: &mut Textures, m: &Material, images: &[Texture]) -> wgpu::BindGroup {
        let uniform = material_uniform(m, images.len());
        let buffer = gpu.device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("material factors"),
            contents: bytemuck::bytes_of(&uniform),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let mut views = Vec::with_capacity(TEXTURE_SLOTS);
        let mut samplers = Vec::with_capacity(TEXTURE_SLOTS);
        for (slot, r) in m.texture_slots().into_iter().enumerate() {
            let r = r.filter(|r| r.image < images.len());
            // Base colour and emissive hold colours (sRGB); the others hold data (linear).
            let srgb = slot == 0 || slot == 4;
            let sampler = r.map_or(Sampler::default(), |r| r.sampler);
            views.push(match r {
                Some(r) => textures.view(gpu, &images[r.image], r.image, srgb, sampler.mipmap.is_some()),
                None => textures.white(gpu, srgb),
            });
            samplers.push(textures.sampler(&gpu.device, sampler));
        }
        let mut entries: Vec<wgpu::BindGroupEntry> = Vec::with_capacity(2 * TEXTURE_SLOTS + 1);
        for (k, (view, sampler)) in views.iter().zip(&samplers).enumerate() {
            entries.push(wgpu::BindGroupEntry {
                binding: 2 * k as u32,
                resource: wgpu::BindingResource::TextureView(view),
            });
            entries.push(wgpu::BindGroupEntry {
                binding: 2 * k as u32 + 1,
                resource: wgpu::BindingResource::Sampler(sampler),
            });
        }
        entries.push(wgpu::BindGroupEntry { binding: 2 * TEXTURE_SLOTS as u32, resource: buffer.as_entire_binding() });
        gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("material group"),
            layout: &self.material_layout,
            entries: &entries,
        })
    }
}

/// The textures a material binds: base colour, metallic-roughness, normal, occlusion, emissive.
pub const TEXTURE_SLOTS: usize = 5;

/// A material's factors as the shader reads them (`MaterialFactors` in mesh.wgsl).
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
pub struct MaterialUniform {
    /// rgb: emissive (strength applied), w: normal scale.
    pub emissive: [f32; 4],
    /// metallic, roughness, occlusion strength, alpha cutoff.
    pub params: [f32; 4],
    /// x: bit k set when texture slot k is bound; y: bit k set when slot k reads TEXCOORD_1;
    /// z: alpha mode (0 opaque, 1 mask, 2 blend); w: double-sided.
    pub flags: [u32; 4],
}

/// `m`'s factors; texture references past `images` (not decoded) count as absent.
pub fn material_uniform(m: &Material, images: usize) -> MaterialUniform {
    let (mut bound, mut set1) = (0u32, 0u32);
    for (k, r) in m.texture_slots().into_iter().enumerate() {
        if let Some(r) = r.filter(|r| r.image < images) {
            bound |= 1 << k;
            set1 |= ((r.tex_coord == 1) as u32) << k;
        }
    }
    let mode = match m.alpha_mode {
        AlphaMode::Opaque => 0,
        AlphaMode::Mask => 1,
        AlphaMode::Blend => 2,
    };
    MaterialUniform {
        emissive: [m.emissive[0], m.emissive[1], m.emissive[2], m.normal_scale],
        params: [m.metallic, m.roughness, m.occlusion_strength, m.alpha_cutoff],
        flags: [bound, set1, mode, m.double_sided as u32],
    }
}

fn address(w: Wrap) -> wgpu::AddressMode {
    match w {
        Wrap::Repeat => wgpu::AddressMode::Repeat,
        Wrap::MirroredRepeat => wgpu::AddressMode::MirrorRepeat,
        Wrap::ClampToEdge => wgpu::AddressMode::ClampToEdge,
    }
}

fn filter(f: Filter) -> wgpu::FilterMode {
    match f {
        Filter::Nearest => wgpu::FilterMode::Nearest,
        Filter::Linear => wgpu::FilterMode::Linear,
    }
}

/// The GPU textures and samplers of a scene's materials, each made once: an image is
/// uploaded once per encoding it is used in (sRGB colour or linear data) and per whether a
/// sampler asks for mipmaps.
struct Textures {
    views: HashMap<(usize, bool, bool), wgpu::TextureView>,
    samplers: HashMap<(u8, u8, u8, u8, u8), wgpu::Sampler>,
    white: [Option<wgpu::TextureView>; 2],
}

impl Textures {
    fn new() -> Self {
        Self { views: HashMap::new(), samplers: HashMap::new(), white: [None, None] }
    }

    fn white(&mut self, gpu: &Gpu, srgb: bool) -> wgpu::TextureView {
        self.white[srgb as usize]
            .get_or_insert_with(|| {
                upload_texture(gpu, &Texture { width: 1, height: 1, rgba8: vec![255; 4] }, srgb, false)
            })
            .clone()
    }

    fn view(&mut self, gpu: &Gpu, t: &Texture, image: usize, srgb: bool, mips: bool) -> wgpu::TextureView {
        self.views.entry((image, srgb, mips)).or_insert_with(|| upload_texture(gpu, t, srgb, mips)).clone()
    }

    fn sampler(&mut self, device: &wgpu::Device, s: Sampler) -> wgpu::Sampler {
        let key = (s.mag as u8, s.min as u8, s.mipmap.map_or(2, |m| m as u8), s.wrap_s as u8, s.wrap_t as u8);
        self.samplers
            .entry(key)
            .or_insert_with(|| {
                device.create_sampler(&wgpu::SamplerDescriptor {
                    label: Some("material sampler"),
                    address_mode_u: address(s.wrap_s),
                    address_mode_v: address(s.wrap_t),
                    mag_filter: filter(s.mag),
                    min_filter: filter(s.min),
                    mipmap_filter: match s.mipmap {
                        Some(Filter::Nearest) | None => wgpu::MipmapFilterMode::Nearest,
                        Some(Filter::Linear) => wgpu::MipmapFilterMode::Linear,
                    },
                    // No mipmaps asked for: level 0 only (the texture may have a chain for
                    // another use).
                    lod_max_clamp: if s.mipmap.is_some() { 32.0 } else { 0.0 },
                    ..Default::default()
                })
            })
            .clone()
    }
}

/// A drawable primitive: its mesh in the store and its glTF material.
type StoredPrimitive = (MeshId, Option<usize>);

/// Where a primitive's morph targets sit in the renderer's delta buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MorphSlot {
    /// First vec4 entry.
    pub base: u32,
    pub vertices: u32,
    pub targets: u32,
}

/// A primitive's morph deltas as the shader reads them (`morph_vertex` in skinning.wgsl): per
/// target, per vertex, Δposition, Δnormal, Δtangent, each a vec4 (w unused; absent deltas
/// are 0).
pub fn morph_deltas(p: &Primitive) -> Vec<[f32; 4]> {
    let n = p.positions.len();
    let mut out = Vec::with_capacity(p.targets.len() * n * 3);
    for t in &p.targets {
        for v in 0..n {
            let d = |list: &[glam::Vec3]| list.get(v).map_or([0.0; 4], |d| d.extend(0.0).to_array());
            out.push(d(&t.positions));
            out.push(d(&t.normals));
            out.push(d(&t.tangents));
        }
    }
    out
}

/// A primitive's per-vertex DQS shares ([`Primitive::dqs_blend`]) as the shader reads them
/// (`dqs_share` in skinning.wgsl): four vertices to a vec4 entry.
pub fn blend_map_entries(p: &Primitive) -> Vec<[f32; 4]> {
    p.dqs_blend.chunks(4).map(|c| std::array::from_fn(|i| c.get(i).copied().unwrap_or(0.0))).collect()
}

/// Whether a primitive's GPU vertices may be merged: nothing else is indexed by its vertex
/// numbers (morph deltas and DQS blend maps are, in the delta buffer).
fn morph_free_and_unmapped(p: &Primitive) -> bool {
    p.targets.is_empty() && p.dqs_blend.is_empty()
}

/// A primitive's vertices and indices as the store holds them: repeats merged when `may_weld`
/// (with the map back to the file's vertices), and opaque or masked triangles in the order
/// that reuses shaded vertices; blended ones keep the file's order, which is their drawing
/// order.
fn gpu_vertices(scene: &Scene, p: &Primitive, may_weld: bool) -> (Vec<GpuVertex>, Vec<u32>, Option<Vec<u32>>) {
    let mut verts = GpuVertex::from_primitive(p);
    let mut indices = p.indices.clone();
    let mut map = None;
    if let Some(w) = may_weld.then(|| super::vertex::weld(&verts, &indices)).flatten() {
        verts = w.kept.iter().map(|&i| verts[i as usize]).collect();
        indices = w.indices;
        map = Some(w.kept);
    }
    let blended = p.material.and_then(|m| scene.materials.get(m)).is_some_and(|m| m.alpha_mode == AlphaMode::Blend);
    if !blended {
        indices = triangle_order::optimize(&indices, verts.len());
    }
    (verts, indices, map)
}

/// The scene's primitives in the mesh store, with their materials' bind groups.
pub struct GpuScene {
    /// Per mesh, per primitive (None: not drawable).
    meshes: Vec<Vec<Option<StoredPrimitive>>>,
    /// Per mesh, per primitive: its morph targets' place in `deltas` (None: no targets).
    morph: Vec<Vec<Option<MorphSlot>>>,
    /// Per mesh, per primitive: its DQS blend map's first entry in `deltas` (None: no map).
    blend_maps: Vec<Vec<Option<u32>>>,
    /// Stored primitives whose GPU vertices are not the file's list: the file vertex of each.
    vertex_maps: HashMap<MeshId, Vec<u32>>,
    /// Every primitive's morph deltas, for the renderer's storage buffer (never empty).
    pub deltas: Vec<[f32; 4]>,
    /// One per material, then the default one (no material).
    material_groups: Vec<wgpu::BindGroup>,
    /// The same materials' bound texture slots (bits) and whether they are alpha-masked.
    material_features: Vec<(u32, bool)>,
    /// Per mesh, per primitive: the centre of its bounds (for sorting blended items).
    centers: Vec<Vec<glam::Vec3>>,
}

/// The next mip level of an RGBA8 image: a 2×2 box filter, in linear light for sRGB
/// colour (`srgb`), on the stored values for data (alpha averaged as is); odd sizes clamp at
/// the edge.
fn downsample(src: &[u8], w: u32, h: u32, srgb: bool) -> (Vec<u8>, u32, u32) {
    let to_linear = |c: u8| {
        let c = c as f32 / 255.0;
        if !srgb {
            c
        } else if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    let lut: Vec<f32> = (0..=255).map(to_linear).collect();
    let to_srgb = |l: f32| {
        let s = if !srgb {
            l
        } else if l <= 0.0031308 {
            l * 12.92
        } else {
            1.055 * l.powf(1.0 / 2.4) - 0.055
        };
        (s.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
    };
    let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
    let mut out = Vec::with_capacity((nw * nh * 4) as usize);
    for y in 0..nh {
        for x in 0..nw {
            let mut acc = [0.0f32; 4];
            for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                let (sx, sy) = ((2 * x + dx).min(w - 1), (2 * y + dy).min(h - 1));
                let p = ((sy * w + sx) * 4) as usize;
                for c in 0..3 {
                    acc[c] += lut[src[p + c] as usize];
                }
                acc[3] += src[p + 3] as f32;
            }
            out.extend_from_slice(&[
                to_srgb(acc[0] / 4.0),
                to_srgb(acc[1] / 4.0),
                to_srgb(acc[2] / 4.0),
                (acc[3] / 4.0 + 0.5) as u8,
            ]);
        }
    }
    (out, nw, nh)
}

/// Uploads a texture, sRGB-encoded colour or linear data, with a full mip chain (made on
/// the CPU) when `mips`, so that distant, minified textures do not shimmer.
fn upload_texture(gpu: &Gpu, t: &Texture, srgb: bool, mips: bool) -> wgpu::TextureView {
    let (w, h) = (t.width.max(1), t.height.max(1));
    let levels = if mips { 32 - w.max(h).leading_zeros() } else { 1 };
    let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("material texture"),
        size: wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
        mip_level_count: levels,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: if srgb { wgpu::TextureFormat::Rgba8UnormSrgb } else { wgpu::TextureFormat::Rgba8Unorm },
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    let (mut data, mut lw, mut lh) = (t.rgba8.clone(), w, h);
    for level in 0..levels {
        gpu.queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &texture,
                mip_level: level,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            &data,
            wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(4 * lw), rows_per_image: Some(lh) },
            wgpu::Extent3d { width: lw, height: lh, depth_or_array_layers: 1 },
        );
        if level + 1 < levels {
            (data, lw, lh) = downsample(&data, lw, lh, srgb);
        }
    }
    texture.create_view(&wgpu::TextureViewDescriptor::default())
}

/// `f` of every primitive, per mesh, in glTF order (the shape of [`GpuScene`]'s tables).
fn per_primitive<T>(scene: &Scene, mut f: impl FnMut(&Primitive) -> Option<T>) -> Vec<Vec<Option<T>>> {
    scene.meshes.iter().map(|m| m.primitives.iter().map(&mut f).collect()).collect()
}

impl GpuScene {
    /// Uploads every primitive into `store` and makes the material bind groups.
    pub fn upload(gpu: &Gpu, pipeline: &MeshPipeline, store: &mut MeshStore, scene: &Scene) -> Self {
        let device = &gpu.device;
        let mut deltas = vec![[0.0f32; 4]];
        let morph = per_primitive(scene, |p| {
            (!p.targets.is_empty()).then(|| {
                let slot = MorphSlot {
                    base: deltas.len() as u32,
                    vertices: p.positions.len() as u32,
                    targets: p.targets.len() as u32,
                };
                deltas.extend(morph_deltas(p));
                slot
            })
        });
        // Blend maps after every morph target, in the same buffer.
        let blend_maps = per_primitive(scene, |p| {
            (p.is_skinned() && p.dqs_blend.len() == p.positions.len()).then(|| {
                let base = deltas.len() as u32;
                deltas.extend(blend_map_entries(p));
                base
            })
        });
        let mut vertex_maps = Vec::new();
        let meshes = per_primitive(scene, |p| {
            (!p.indices.is_empty()).then(|| {
                let (verts, indices, map) = gpu_vertices(scene, p, morph_free_and_unmapped(p));
                let id = store.add_static(device, VertexFormat::Skinned, bytemuck::cast_slice(&verts), &indices);
                vertex_maps.push((id, map));
                (id, p.material)
            })
        });
        let vertex_maps = vertex_maps.into_iter().filter_map(|(id, map)| Some((id, map?))).collect();
        let mut textures = Textures::new();
        let mut material_groups: Vec<wgpu::BindGroup> =
            scene.materials.iter().map(|m| pipeline.material_group(gpu, &mut textures, m, &scene.textures)).collect();
        material_groups.push(pipeline.material_group(gpu, &mut textures, &Material::default(), &[]));
        let material_features = scene
            .materials
            .iter()
            .map(|m| {
                let u = material_uniform(m, scene.textures.len());
                (u.flags[0], u.flags[2] == 1)
            })
            .collect();
        let centers = scene
            .meshes
            .iter()
            .map(|m| {
                m.primitives
                    .iter()
                    .map(|p| {
                        let mut b = crate::scene::Aabb::EMPTY;
                        p.positions.iter().for_each(|&q| b.extend(q));
                        if b.is_empty() { glam::Vec3::ZERO } else { b.center() }
                    })
                    .collect()
            })
            .collect();
        Self { meshes, morph, blend_maps, deltas, material_groups, material_features, centers, vertex_maps }
    }

    /// The file vertex each of a stored primitive's GPU vertices is, when they are not the
    /// file's own list (repeats merged, [`super::vertex::weld`]); None: vertex `i` is the
    /// file's vertex `i`.
    pub fn vertex_map(&self, id: MeshId) -> Option<&[u32]> {
        self.vertex_maps.get(&id).map(Vec::as_slice)
    }

    /// The centre of a primitive's bounds in its mesh's space.
    pub fn center(&self, mesh: usize, prim: usize) -> glam::Vec3 {
        self.centers.get(mesh).and_then(|m| m.get(prim)).copied().unwrap_or_default()
    }

    /// Where a primitive's per-vertex DQS shares start in the delta buffer, if it has a map.
    pub fn blend_map(&self, mesh: usize, prim: usize) -> Option<u32> {
        self.blend_maps.get(mesh).and_then(|m| m.get(prim)).copied().flatten()
    }

    /// Where a primitive's morph targets are, if it has any.
    pub fn morph_slot(&self, mesh: usize, prim: usize) -> Option<MorphSlot> {
        self.morph.get(mesh).and_then(|m| m.get(prim)).copied().flatten()
    }

    /// The store id and material of a primitive.
    pub fn primitive(&self, mesh: usize, prim: usize) -> Option<(MeshId, Option<usize>)> {
        *self.meshes.get(mesh)?.get(prim)?
    }

    /// Every mesh id this scene put into the store (to free them).
    pub fn mesh_ids(&self) -> impl Iterator<Item = MeshId> + '_ {
        self.meshes.iter().flatten().flatten().map(|(id, _)| *id)
    }

    /// The bind group of a material; None or out of range: the white default.
    pub fn material_group(&self, material: Option<usize>) -> &wgpu::BindGroup {
        let default = self.material_groups.len() - 1;
        &self.material_groups[material.filter(|&m| m < default).unwrap_or(default)]
    }

    /// The bound texture slots (bits) of a material and whether it is alpha-masked; None or
    /// out of range: the white default's (none, no).
    pub fn material_features(&self, material: Option<usize>) -> (u32, bool) {
        material.and_then(|m| self.material_features.get(m)).copied().unwrap_or((0, false))
    }
}

#[cfg(test)]
mod tests {
    use super::downsample;

    #[test]
    fn mip_downsampling_averages_in_linear_light() {
        // Black and white halves average to mid-grey in linear light: sRGB 188, not 128.
        let src = [0, 0, 0, 255, 255, 255, 255, 255, 0, 0, 0, 255, 255, 255, 255, 255];
        let (out, w, h) = downsample(&src, 2, 2, true);
        assert_eq!((w, h), (1, 1));
        assert!((186..=190).contains(&out[0]), "{out:?}");
        assert_eq!(out[3], 255);
        // Odd sizes clamp: a 3×1 image halves to 1×1.
        let (out, w, h) = downsample(&[10, 10, 10, 255, 10, 10, 10, 255, 200, 200, 200, 255], 3, 1, true);
        assert_eq!((w, h, out[0]), (1, 1, 10));
        // Data (normal maps, metallic-roughness) average their stored values: 0 and 255 give 128.
        let (out, _, _) = downsample(&src, 2, 2, false);
        assert_eq!(out[0], 128);
    }
}
