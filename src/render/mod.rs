//! The renderer: one [`Renderer`] draws the scene into a window surface or an offscreen
//! texture. Per frame the caller passes the scene, the node globals of the current pose and
//! the camera; the renderer builds joint palettes, uploads them to a storage buffer and the
//! vertex shader skins with them.

pub mod gpu;
mod grid;
mod mesh;

use glam::{Mat4, Vec3};
use wgpu::util::DeviceExt;

pub use gpu::{Gpu, GpuError};
pub use mesh::GpuVertex;

use crate::anim::pose;
use crate::camera::Camera;
use crate::scene::{Aabb, Scene};

pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// Offscreen colour format; sRGB so that shading happens in linear space.
pub const OFFSCREEN_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// Background colour (linear).
pub const CLEAR_COLOR: wgpu::Color = wgpu::Color { r: 0.045, g: 0.05, b: 0.062, a: 1.0 };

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
    /// x: palette offset, y: skinned, z: textured.
    flags: [u32; 4],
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
}

/// Colour and depth attachments of one size.
struct Targets {
    size: (u32, u32),
    msaa: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
}

pub struct Renderer {
    color_format: wgpu::TextureFormat,
    sample_count: u32,
    mesh: mesh::MeshPipeline,
    grid: grid::GridPipeline,
    camera_buffer: wgpu::Buffer,
    palette_buffer: wgpu::Buffer,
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
    joint_scratch: Vec<Mat4>,
    draws: Vec<(usize, usize, u32)>,
    draw_bytes: Vec<u8>,
    viewport: Option<[f32; 4]>,
}

impl Renderer {
    pub fn new(gpu: &Gpu, color_format: wgpu::TextureFormat) -> Self {
        let device = &gpu.device;
        let sample_count = gpu.sample_count(color_format);
        let mesh = mesh::MeshPipeline::new(device, color_format, sample_count);
        let grid = grid::GridPipeline::new(device, &mesh.frame_layout, color_format, sample_count);
        let camera_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("camera uniform"),
            size: std::mem::size_of::<CameraUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let palette_capacity = 256;
        let palette_buffer = Self::palette_buffer(device, palette_capacity);
        let frame_group = mesh.frame_group(device, &camera_buffer, &palette_buffer);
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
            camera_buffer,
            palette_buffer,
            palette_capacity,
            frame_group,
            draw_buffer,
            draw_capacity,
            draw_stride,
            draw_group,
            scene: None,
            targets: None,
            palette: Vec::new(),
            joint_scratch: Vec::new(),
            draws: Vec::new(),
            draw_bytes: Vec::new(),
            viewport: None,
        }
    }

    pub fn sample_count(&self) -> u32 {
        self.sample_count
    }

    pub fn color_format(&self) -> wgpu::TextureFormat {
        self.color_format
    }

    fn palette_buffer(device: &wgpu::Device, joints: usize) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("joint palette storage"),
            size: (joints * 64) as u64,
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

    /// Uploads the scene's geometry and textures, and a ground grid under `bounds`.
    pub fn set_scene(&mut self, gpu: &Gpu, scene: &Scene, bounds: &Aabb) {
        self.scene = Some(mesh::GpuScene::upload(gpu, &self.mesh, scene));
        self.grid.set_bounds(&gpu.device, bounds);
    }

    /// Builds palettes and per-draw data for this frame and uploads them.
    pub fn prepare(&mut self, gpu: &Gpu, frame: &FrameInput, size: (u32, u32)) {
        let (device, queue) = (&gpu.device, &gpu.queue);
        self.ensure_targets(device, size);
        self.viewport = frame.viewport.filter(|v| v[2] >= 1.0 && v[3] >= 1.0);
        let aspect = match self.viewport {
            Some(v) => v[2] / v[3],
            None => size.0 as f32 / size.1.max(1) as f32,
        };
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
        self.draws.clear();
        self.draw_bytes.clear();
        for node in scene.mesh_nodes() {
            let n = &scene.nodes[node];
            let mesh = n.mesh.unwrap_or(0);
            let offset = self.palette.len() as u32;
            let skinned = match n.skin {
                Some(s) => {
                    pose::joint_palette(scene, s, node, frame.globals, &mut self.joint_scratch);
                    self.palette.extend_from_slice(&self.joint_scratch);
                    true
                }
                None => false,
            };
            for (pi, prim) in scene.meshes[mesh].primitives.iter().enumerate() {
                let material = prim.material.and_then(|m| scene.materials.get(m)).cloned().unwrap_or_default();
                let textured = material.base_color_texture.is_some()
                    && self.scene.as_ref().is_some_and(|s| s.has_texture(prim.material));
                let draw = DrawUniform {
                    model: frame.globals[node].to_cols_array(),
                    base_color: material.base_color,
                    flags: [offset, (skinned && prim.is_skinned()) as u32, textured as u32, 0],
                };
                let start = self.draw_bytes.len();
                self.draw_bytes.extend_from_slice(bytemuck::bytes_of(&draw));
                self.draw_bytes.resize(start + self.draw_stride as usize, 0);
                self.draws.push((mesh, pi, (self.draws.len() as u64 * self.draw_stride) as u32));
            }
        }
        if self.palette.is_empty() {
            self.palette.push(Mat4::IDENTITY);
        }
        let mut rebind = false;
        if self.palette.len() > self.palette_capacity {
            self.palette_capacity = self.palette.len().next_power_of_two();
            self.palette_buffer = Self::palette_buffer(device, self.palette_capacity);
            rebind = true;
        }
        if self.draws.len() > self.draw_capacity {
            self.draw_capacity = self.draws.len().next_power_of_two();
            self.draw_buffer = Self::draw_buffer(device, self.draw_capacity, self.draw_stride);
            self.draw_group = self.mesh.draw_group(device, &self.draw_buffer);
        }
        if rebind {
            self.frame_group = self.mesh.frame_group(device, &self.camera_buffer, &self.palette_buffer);
        }
        queue.write_buffer(&self.palette_buffer, 0, bytemuck::cast_slice(&self.palette));
        if !self.draw_bytes.is_empty() {
            queue.write_buffer(&self.draw_buffer, 0, &self.draw_bytes);
        }
        self.grid.visible = frame.show_grid;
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
        if let Some([x, y, w, h]) = self.viewport {
            pass.set_viewport(x, y, w, h, 0.0, 1.0);
        }
        if let Some(scene) = &self.scene {
            pass.set_pipeline(&self.mesh.pipeline);
            pass.set_bind_group(0, &self.frame_group, &[]);
            for &(mesh, prim, offset) in &self.draws {
                let Some(p) = scene.primitive(mesh, prim) else { continue };
                pass.set_bind_group(1, &self.draw_group, &[offset]);
                pass.set_bind_group(2, scene.material_group(p.material), &[]);
                pass.set_vertex_buffer(0, p.vertices.slice(..));
                pass.set_index_buffer(p.indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..p.index_count, 0, 0..1);
            }
        }
        self.grid.draw(&mut pass, &self.frame_group);
    }
}

/// Helper for buffers made from data.
fn buffer_init(device: &wgpu::Device, label: &str, contents: &[u8], usage: wgpu::BufferUsages) -> wgpu::Buffer {
    device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some(label), contents, usage })
}
