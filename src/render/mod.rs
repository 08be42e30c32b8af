//! The renderer: one [`Renderer`] draws the scene into a window surface or an offscreen
//! texture. Per frame the caller passes the scene, the node globals of the current pose and
//! the camera; the renderer builds the joint palettes (matrices for LBS, dual quaternions for
//! DQS), uploads them to storage buffers and the vertex shader skins with them.

pub mod egui_pass;
pub mod gpu;
pub mod mc_gpu;
mod lines;
mod mesh;
pub mod skin_check;

use glam::{Mat4, Vec3};
use wgpu::util::DeviceExt;

pub use gpu::{Gpu, GpuError};
pub use lines::LineVertex;
pub use mesh::GpuVertex;

use crate::anim::pose;
use crate::camera::Camera;
use crate::scene::{Aabb, Scene};
use crate::skin::dqs::{self, GpuJointDq};

pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// Offscreen colour format; sRGB so that shading happens in linear space.
pub const OFFSCREEN_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// Background colour (linear).
pub const CLEAR_COLOR: wgpu::Color = wgpu::Color { r: 0.045, g: 0.05, b: 0.062, a: 1.0 };

/// Which skinning the vertex shader runs; `Split` draws LBS on the left half of the view and
/// DQS on the right, from the same pose and camera.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub enum SkinningMode {
    #[default]
    Lbs,
    Dqs,
    Split,
}

impl SkinningMode {
    pub fn label(self) -> &'static str {
        match self {
            Self::Lbs => "LBS",
            Self::Dqs => "DQS",
            Self::Split => "Split",
        }
    }
}

/// Shader constants SKIN_LBS / SKIN_DQS.
const SHADER_LBS: u32 = 0;
const SHADER_DQS: u32 = 1;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct CameraUniform {
    view_proj: [f32; 16],
    eye: [f32; 4],
    light_dir: [f32; 4],
}

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct DrawUniform {
    model: [f32; 16],
    base_color: [f32; 4],
    /// x: palette offset, y: skinned, z: textured, w: shader skinning mode.
    flags: [u32; 4],
    /// x: weight view on, y: the joint (index into the skin) whose weights are shown.
    view: [u32; 4],
}

/// What one frame shows.
pub struct FrameInput<'a> {
    pub scene: &'a Scene,
    /// Global matrix of every node for the current pose.
    pub globals: &'a [Mat4],
    pub camera: &'a Camera,
    pub show_grid: bool,
    /// The part of the target to draw into, in pixels `(x, y, width, height)`; None: all of it.
    pub viewport: Option<[f32; 4]>,
    pub skinning: SkinningMode,
    /// Colour skinned meshes by the weights of this joint: (skin, index into its joints).
    pub weight_joint: Option<(usize, usize)>,
    /// Lines drawn on top of everything (the skeleton overlay).
    pub overlay: &'a [LineVertex],
    /// Draw every mesh this many times on a square grid (benchmarks of heavy scenes).
    pub instances: u32,
}

impl<'a> FrameInput<'a> {
    /// A plain frame: whole target, LBS, grid on, no overlay, one instance.
    pub fn new(scene: &'a Scene, globals: &'a [Mat4], camera: &'a Camera) -> Self {
        Self {
            scene,
            globals,
            camera,
            show_grid: true,
            viewport: None,
            skinning: SkinningMode::Lbs,
            weight_joint: None,
            overlay: &[],
            instances: 1,
        }
    }
}

/// Colour and depth attachments of one size.
struct Targets {
    size: (u32, u32),
    msaa: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
}

/// One draw: which primitive, its uniform offset.
#[derive(Clone, Copy)]
struct DrawRecord {
    mesh: usize,
    primitive: usize,
    uniform_offset: u32,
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
    grid: lines::LinePipeline,
    overlay: lines::LinePipeline,
    camera_buffer: wgpu::Buffer,
    palette_buffer: wgpu::Buffer,
    dq_buffer: wgpu::Buffer,
    palette_capacity: usize,
    frame_group: wgpu::BindGroup,
    draw_buffer: wgpu::Buffer,
    draw_capacity: usize,
    draw_stride: u64,
    draw_group: wgpu::BindGroup,
    scene: Option<mesh::GpuScene>,
    targets: Option<Targets>,
    // Scratch kept between frames so a frame does not allocate.
    palette: Vec<Mat4>,
    dq_palette: Vec<GpuJointDq>,
    joint_scratch: Vec<Mat4>,
    draws: Vec<DrawRecord>,
    views: Vec<View>,
    draw_bytes: Vec<u8>,
}

impl Renderer {
    pub fn new(gpu: &Gpu, color_format: wgpu::TextureFormat) -> Self {
        let device = &gpu.device;
        let sample_count = gpu.sample_count(color_format);
        let mesh = mesh::MeshPipeline::new(device, color_format, sample_count);
        let grid =
            lines::LinePipeline::new(device, &mesh.frame_layout, color_format, sample_count, lines::LineDepth::Tested);
        let overlay =
            lines::LinePipeline::new(device, &mesh.frame_layout, color_format, sample_count, lines::LineDepth::OnTop);
        let camera_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("camera uniform"),
            size: std::mem::size_of::<CameraUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let palette_capacity = 256;
        let (palette_buffer, dq_buffer) = Self::palette_buffers(device, palette_capacity);
        let frame_group = mesh.frame_group(device, &camera_buffer, &palette_buffer, &dq_buffer);
        let align = device.limits().min_uniform_buffer_offset_alignment as u64;
        let draw_stride = (std::mem::size_of::<DrawUniform>() as u64).div_ceil(align) * align;
        let draw_capacity = 64;
        let draw_buffer = Self::draw_buffer(device, draw_capacity, draw_stride);
        let draw_group = mesh.draw_group(device, &draw_buffer);
        Self {
            color_format,
            sample_count,
            mesh,
            grid,
            overlay,
            camera_buffer,
            palette_buffer,
            dq_buffer,
            palette_capacity,
            frame_group,
            draw_buffer,
            draw_capacity,
            draw_stride,
            draw_group,
            scene: None,
            targets: None,
            palette: Vec::new(),
            dq_palette: Vec::new(),
            joint_scratch: Vec::new(),
            draws: Vec::new(),
            views: Vec::new(),
            draw_bytes: Vec::new(),
        }
    }

    pub fn sample_count(&self) -> u32 {
        self.sample_count
    }

    pub fn color_format(&self) -> wgpu::TextureFormat {
        self.color_format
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
        (make("joint matrices (LBS)", 64), make("joint dual quaternions (DQS)", std::mem::size_of::<GpuJointDq>()))
    }

    fn draw_buffer(device: &wgpu::Device, draws: usize, stride: u64) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("per-draw uniforms"),
            size: draws as u64 * stride,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    /// Uploads the scene's geometry and textures, and a ground grid under `bounds`.
    pub fn set_scene(&mut self, gpu: &Gpu, scene: &Scene, bounds: &Aabb) {
        self.scene = Some(mesh::GpuScene::upload(gpu, &self.mesh, scene));
        self.grid.set_grid(&gpu.device, bounds);
    }

    /// Builds palettes and per-draw data for this frame and uploads them.
    pub fn prepare(&mut self, gpu: &Gpu, frame: &FrameInput, size: (u32, u32)) {
        let (device, queue) = (&gpu.device, &gpu.queue);
        self.ensure_targets(device, size);
        let full = frame.viewport.filter(|v| v[2] >= 1.0 && v[3] >= 1.0);
        let [x, y, w, h] = full.unwrap_or([0.0, 0.0, size.0 as f32, size.1.max(1) as f32]);
        // Split: two halves side by side, LBS left and DQS right, one camera for both.
        let halves: Vec<(Option<[f32; 4]>, u32)> = match frame.skinning {
            SkinningMode::Lbs => vec![(full, SHADER_LBS)],
            SkinningMode::Dqs => vec![(full, SHADER_DQS)],
            SkinningMode::Split => {
                let hw = (w * 0.5).floor().max(1.0);
                vec![(Some([x, y, hw, h]), SHADER_LBS), (Some([x + hw, y, w - hw, h]), SHADER_DQS)]
            }
        };
        let aspect = halves[0].0.map_or(w / h, |v| v[2] / v[3].max(1.0));
        let eye = frame.camera.eye();
        // Key light from above, to the upper left of the viewer.
        let light = (frame.camera.rotation * Vec3::new(-0.45, 0.55, 0.7)).normalize() + Vec3::new(0.0, 0.35, 0.0);
        let cam = CameraUniform {
            view_proj: frame.camera.view_projection(aspect).to_cols_array(),
            eye: eye.extend(1.0).to_array(),
            light_dir: light.normalize().extend(0.0).to_array(),
        };
        queue.write_buffer(&self.camera_buffer, 0, bytemuck::bytes_of(&cam));

        let scene = frame.scene;
        self.palette.clear();
        self.dq_palette.clear();
        self.draws.clear();
        self.views.clear();
        self.draw_bytes.clear();
        // Palettes once per skinned mesh node. The dual quaternions (a polar decomposition per
        // joint) are only made when a view skins with DQS; LBS never reads their buffer.
        let needs_dqs = frame.skinning != SkinningMode::Lbs;
        let mut offsets = Vec::new();
        for node in scene.mesh_nodes() {
            let offset = self.palette.len() as u32;
            if let Some(s) = scene.nodes[node].skin {
                pose::joint_palette(scene, s, node, frame.globals, &mut self.joint_scratch);
                self.palette.extend_from_slice(&self.joint_scratch);
                if needs_dqs {
                    self.dq_palette.extend(self.joint_scratch.iter().map(|m| dqs::joint_dq(*m).to_gpu()));
                }
            }
            offsets.push((node, offset));
        }
        let instances = frame.instances.max(1);
        let cols = (instances as f32).sqrt().ceil() as u32;
        let spacing = frame.camera.scene_radius * 2.2;
        for &(viewport, shader_mode) in &halves {
            let start = self.draws.len();
            for i in 0..instances {
                let shift = Vec3::new((i % cols) as f32 - (cols - 1) as f32 * 0.5, 0.0, -((i / cols) as f32)) * spacing;
                for &(node, offset) in &offsets {
                    let n = &scene.nodes[node];
                    let mesh = n.mesh.unwrap_or(0);
                    for (pi, prim) in scene.meshes[mesh].primitives.iter().enumerate() {
                        let material = prim.material.and_then(|m| scene.materials.get(m)).cloned().unwrap_or_default();
                        let textured = self.scene.as_ref().is_some_and(|s| s.has_texture(prim.material));
                        let skinned = n.skin.is_some() && prim.is_skinned();
                        let draw = DrawUniform {
                            model: (Mat4::from_translation(shift) * frame.globals[node]).to_cols_array(),
                            base_color: material.base_color,
                            flags: [offset, skinned as u32, textured as u32, shader_mode],
                            view: match frame.weight_joint {
                                // Meshes of other skins show weight 0 everywhere.
                                Some((s, j)) => [1, if n.skin == Some(s) { j as u32 } else { u32::MAX }, 0, 0],
                                None => [0; 4],
                            },
                        };
                        let at = self.draw_bytes.len();
                        self.draw_bytes.extend_from_slice(bytemuck::bytes_of(&draw));
                        self.draw_bytes.resize(at + self.draw_stride as usize, 0);
                        let uniform_offset = (self.draws.len() as u64 * self.draw_stride) as u32;
                        self.draws.push(DrawRecord { mesh, primitive: pi, uniform_offset });
                    }
                }
            }
            self.views.push(View { viewport, draws: start..self.draws.len() });
        }
        if self.palette.is_empty() {
            self.palette.push(Mat4::IDENTITY);
        }
        if self.palette.len() > self.palette_capacity {
            self.palette_capacity = self.palette.len().next_power_of_two();
            (self.palette_buffer, self.dq_buffer) = Self::palette_buffers(device, self.palette_capacity);
            self.frame_group =
                self.mesh.frame_group(device, &self.camera_buffer, &self.palette_buffer, &self.dq_buffer);
        }
        if self.draws.len() > self.draw_capacity {
            self.draw_capacity = self.draws.len().next_power_of_two();
            self.draw_buffer = Self::draw_buffer(device, self.draw_capacity, self.draw_stride);
            self.draw_group = self.mesh.draw_group(device, &self.draw_buffer);
        }
        queue.write_buffer(&self.palette_buffer, 0, bytemuck::cast_slice(&self.palette));
        if !self.dq_palette.is_empty() {
            queue.write_buffer(&self.dq_buffer, 0, bytemuck::cast_slice(&self.dq_palette));
        }
        if !self.draw_bytes.is_empty() {
            queue.write_buffer(&self.draw_buffer, 0, &self.draw_bytes);
        }
        self.grid.visible = frame.show_grid;
        self.overlay.set_lines(device, queue, frame.overlay);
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
        let Some(targets) = &self.targets else { return };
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
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        let (tw, th) = (targets.size.0 as f32, targets.size.1 as f32);
        for v in &self.views {
            let [x, y, w, h] = v.viewport.unwrap_or([0.0, 0.0, tw, th]);
            pass.set_viewport(x, y, w, h, 0.0, 1.0);
            if let Some(scene) = &self.scene {
                pass.set_pipeline(&self.mesh.pipeline);
                pass.set_bind_group(0, &self.frame_group, &[]);
                for d in &self.draws[v.draws.clone()] {
                    let Some(p) = scene.primitive(d.mesh, d.primitive) else { continue };
                    pass.set_bind_group(1, &self.draw_group, &[d.uniform_offset]);
                    pass.set_bind_group(2, scene.material_group(p.material), &[]);
                    pass.set_vertex_buffer(0, p.vertices.slice(..));
                    pass.set_index_buffer(p.indices.slice(..), wgpu::IndexFormat::Uint32);
                    pass.draw_indexed(0..p.index_count, 0, 0..1);
                }
            }
            self.grid.draw(&mut pass, &self.frame_group);
            self.overlay.draw(&mut pass, &self.frame_group);
        }
    }

    /// The viewports of this frame's views (one, or two for Split), for labels.
    pub fn view_rects(&self) -> Vec<[f32; 4]> {
        let (tw, th) = self.targets.as_ref().map_or((1.0, 1.0), |t| (t.size.0 as f32, t.size.1 as f32));
        self.views.iter().map(|v| v.viewport.unwrap_or([0.0, 0.0, tw, th])).collect()
    }
}

/// Helper for buffers made from data.
fn buffer_init(device: &wgpu::Device, label: &str, contents: &[u8], usage: wgpu::BufferUsages) -> wgpu::Buffer {
    device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some(label), contents, usage })
}
