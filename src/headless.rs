//! Offscreen rendering to an image with the same [`Renderer`] the window uses.

use std::path::Path;

use crate::camera::{Camera, DEFAULT_PITCH_DEG, DEFAULT_YAW_DEG};
use crate::model::Model;
use crate::render::{FrameInput, Gpu, OFFSCREEN_FORMAT, Renderer};

/// What `sinew render` can change about the picture.
#[derive(Clone, Debug)]
pub struct RenderOptions {
    pub width: u32,
    pub height: u32,
    pub yaw_deg: f32,
    pub pitch_deg: f32,
    /// Camera distance from the target; None frames the model as the window does.
    pub distance: Option<f32>,
    pub show_grid: bool,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            width: 800,
            height: 600,
            yaw_deg: DEFAULT_YAW_DEG,
            pitch_deg: DEFAULT_PITCH_DEG,
            distance: None,
            show_grid: true,
        }
    }
}

impl RenderOptions {
    /// The camera these options describe for `model`.
    pub fn camera(&self, model: &Model) -> Camera {
        let aspect = self.width as f32 / self.height.max(1) as f32;
        let mut cam = Camera::framing(&model.bounds, aspect, self.yaw_deg, self.pitch_deg);
        if let Some(d) = self.distance {
            cam.distance = d;
        }
        cam
    }
}

/// Renders one frame of `model` and returns it as RGBA8 (sRGB).
pub fn render_image(gpu: &Gpu, renderer: &mut Renderer, model: &Model, opts: &RenderOptions) -> image::RgbaImage {
    let (w, h) = (opts.width.max(1), opts.height.max(1));
    let camera = opts.camera(model);
    let device = &gpu.device;
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("offscreen colour"),
        size: wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: OFFSCREEN_FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
    renderer.prepare(
        gpu,
        &FrameInput {
            scene: &model.scene,
            globals: &model.globals,
            camera: &camera,
            show_grid: opts.show_grid,
            viewport: None,
        },
        (w, h),
    );
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("offscreen frame") });
    renderer.render(&mut encoder, &view);
    read_texture(gpu, encoder, &texture, w, h)
}

/// Copies `texture` (RGBA8, `w`×`h`) back to the CPU after submitting `encoder`.
pub fn read_texture(
    gpu: &Gpu,
    mut encoder: wgpu::CommandEncoder,
    texture: &wgpu::Texture,
    w: u32,
    h: u32,
) -> image::RgbaImage {
    let padded = (w * 4).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: (padded * h) as u64,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(padded), rows_per_image: Some(h) },
        },
        wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
    );
    gpu.queue.submit([encoder.finish()]);
    let slice = buffer.slice(..);
    slice.map_async(wgpu::MapMode::Read, |r| r.expect("map readback buffer"));
    gpu.device.poll(wgpu::PollType::Wait { submission_index: None, timeout: None }).expect("wait for GPU");
    let data = slice.get_mapped_range().expect("mapped readback");
    let mut pixels = Vec::with_capacity((w * h * 4) as usize);
    for row in data.chunks_exact(padded as usize) {
        pixels.extend_from_slice(&row[..(w * 4) as usize]);
    }
    drop(data);
    buffer.unmap();
    image::RgbaImage::from_raw(w, h, pixels).expect("image size")
}

/// `sinew render`: load, render, write a PNG.
pub fn render_to_png(model: &Model, opts: &RenderOptions, out: &Path) -> Result<(), String> {
    let gpu = Gpu::headless().map_err(|e| e.to_string())?;
    log::info!("adapter: {}", gpu.adapter_name());
    let mut renderer = Renderer::new(&gpu, OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, &model.scene, &model.bounds);
    let img = render_image(&gpu, &mut renderer, model, opts);
    img.save(out).map_err(|e| format!("cannot write {}: {e}", out.display()))
}
