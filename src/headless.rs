//! Offscreen rendering to an image with the same [`Renderer`] the window uses.

use std::path::Path;

use crate::camera::{Camera, DEFAULT_PITCH_DEG, DEFAULT_YAW_DEG};
use crate::instance::Instance;
use crate::items::{self, ModelOptions};
use crate::model::Model;
use crate::render::gpu::LABEL_FORMAT;
pub use crate::render::gpu::offscreen_target;
use crate::render::{FrameItems, Gpu, OFFSCREEN_FORMAT, Renderer, SkinningMode};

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
    pub skinning: SkinningMode,
    /// The DQS share of [`SkinningMode::Blend`].
    pub dqs_blend: f32,
    /// Blend with `dqs_blend` everywhere, ignoring the file's per-vertex `_DQS_BLEND` maps.
    pub ignore_dqs_maps: bool,
    /// Weight view: colour by the weights of (skin, joint).
    pub weight_joint: Option<(usize, usize)>,
    /// Draw the skeleton overlay.
    pub skeleton: bool,
    /// The skeleton as 1-pixel lines (what it was) instead of outlined solids.
    pub thin_skeleton: bool,
    /// Vertices to highlight (rig-check findings'), drawn as dots over everything.
    pub highlight: Vec<crate::check::Vertices>,
    /// MSAA samples per pixel ([`render_to_png`] refuses a count the adapter lacks); None:
    /// the default, 4× or the most the adapter has below it.
    pub msaa: Option<u32>,
    /// Motion trails to draw over the model (see [`crate::motion::trail`]).
    pub trails: Vec<crate::motion::trail::Trail>,
    /// Onion-skin ghosts: the character at other times, translucent in their tints.
    pub ghosts: Ghosts,
    /// Exposure, tone mapping, clay.
    pub look: crate::render::Look,
    /// Image-based light: the environment, its rotation and intensity, the background.
    pub env: crate::env::EnvOptions,
}

/// Posed ghosts and their tints (linear RGB, alpha the opacity), drawn in this order.
#[derive(Clone, Default)]
pub struct Ghosts(pub Vec<(Instance, [f32; 4])>);

impl std::fmt::Debug for Ghosts {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let tints: Vec<_> = self.0.iter().map(|(_, t)| t).collect();
        f.debug_tuple("Ghosts").field(&tints).finish()
    }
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
            skinning: SkinningMode::Lbs,
            dqs_blend: 0.5,
            ignore_dqs_maps: false,
            weight_joint: None,
            skeleton: false,
            thin_skeleton: false,
            highlight: Vec::new(),
            msaa: None,
            trails: Vec::new(),
            ghosts: Ghosts::default(),
            look: crate::render::Look::default(),
            env: crate::env::EnvOptions::default(),
        }
    }
}

impl RenderOptions {
    /// The camera these options describe for `model`.
    pub fn camera(&self, model: &Model) -> Camera {
        // Split shows the model twice, each in half the width.
        let halves = if self.skinning == SkinningMode::Split { 2.0 } else { 1.0 };
        let aspect = self.width as f32 / halves / self.height.max(1) as f32;
        let mut cam = Camera::framing(&model.bounds, aspect, self.yaw_deg, self.pitch_deg);
        if let Some(d) = self.distance {
            cam.distance = d;
        }
        cam
    }
}

/// Renders one frame of `model` as `instance` poses it and returns it as RGBA8 (sRGB).
pub fn render_image(
    gpu: &Gpu,
    renderer: &mut Renderer,
    model: &Model,
    instance: &Instance,
    opts: &RenderOptions,
) -> image::RgbaImage {
    render_with_camera(gpu, renderer, model, instance, opts, &opts.camera(model))
}

/// [`render_image`] from `camera` instead of the options' yaw, pitch and distance (a window
/// test predicts the camera a drag leads to).
pub fn render_with_camera(
    gpu: &Gpu,
    renderer: &mut Renderer,
    model: &Model,
    instance: &Instance,
    opts: &RenderOptions,
    camera: &Camera,
) -> image::RgbaImage {
    renderer.set_look(opts.look);
    let mut items = FrameItems::default();
    let model_opts = ModelOptions { weight_joint: opts.weight_joint, ..ModelOptions::default() };
    items.dqs_blend = opts.dqs_blend;
    items.ignore_dqs_maps = opts.ignore_dqs_maps;
    items::push_model(renderer, &mut items, &model.scene, instance, &model_opts);
    items::push_ghosts(renderer, &mut items, &model.scene, &opts.ghosts.0, glam::Mat4::IDENTITY);
    if opts.show_grid {
        renderer.push_grid(&mut items);
    }
    if !opts.trails.is_empty() {
        let tick = crate::motion::trail::tick_size(camera.scene_radius);
        items::push_trails(renderer, gpu, &mut items, &opts.trails, tick, &mut Vec::new());
    }
    if opts.skeleton {
        let mut markers = Vec::new();
        let mut overlay = Vec::new();
        crate::skeleton::joint_markers(&model.scene, &instance.globals, &mut markers);
        if opts.thin_skeleton {
            crate::skeleton::skeleton_lines(&markers, camera.scene_radius, opts.weight_joint, &mut overlay);
            renderer.push_overlay(gpu, &mut items, &overlay);
        } else {
            crate::skeleton::skeleton_solids(&markers, camera.scene_radius, opts.weight_joint, &mut overlay);
            renderer.push_overlay_solids(gpu, &mut items, &overlay);
        }
    }
    if !opts.highlight.is_empty() {
        let (mut points, mut all, mut dots) = (Vec::new(), Vec::new(), Vec::new());
        for vertices in &opts.highlight {
            crate::highlight::points(
                &model.scene,
                instance,
                vertices,
                opts.skinning,
                opts.dqs_blend,
                opts.ignore_dqs_maps,
                &mut points,
            );
            all.extend_from_slice(&points);
        }
        crate::highlight::dots(&all, camera, opts.height as f32, &mut dots);
        renderer.push_highlight(gpu, &mut items, &dots);
    }
    render_items(gpu, renderer, camera, &items, opts.skinning, (opts.width, opts.height))
}

/// Renders `items` as the window would (Split labelled "LBS" / "DQS") into a new `size`
/// texture and reads it back as RGBA8 (sRGB).
pub fn render_items(
    gpu: &Gpu,
    renderer: &mut Renderer,
    camera: &Camera,
    items: &FrameItems,
    skinning: SkinningMode,
    size: (u32, u32),
) -> image::RgbaImage {
    let (w, h) = (size.0.max(1), size.1.max(1));
    let device = &gpu.device;
    let (texture, view) = offscreen_target(gpu, "offscreen colour", (w, h));
    let input = items.input(camera, None, skinning);
    renderer.prepare(gpu, &input, (w, h));
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("offscreen frame") });
    renderer.render(&mut encoder, &view);
    if skinning == SkinningMode::Split {
        let rects = renderer.view_rects();
        let label_view =
            texture.create_view(&wgpu::TextureViewDescriptor { format: Some(LABEL_FORMAT), ..Default::default() });
        paint_labels(gpu, &mut encoder, &label_view, (w, h), &[(rects[0], "LBS"), (rects[1], "DQS")]);
    }
    read_texture(gpu, encoder, &texture, w, h)
}

/// Draws each label centred at the top of its rectangle (pixels) with egui, as the window
/// does, so headless pictures are labelled the same way.
fn paint_labels(
    gpu: &Gpu,
    encoder: &mut wgpu::CommandEncoder,
    view: &wgpu::TextureView,
    size: (u32, u32),
    labels: &[([f32; 4], &str)],
) {
    let ctx = egui::Context::default();
    let raw = egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(size.0 as f32, size.1 as f32))),
        ..Default::default()
    };
    let out = ctx.run_ui(raw, |ui| crate::ui::view_labels(ui, labels, 1.0));
    let mut renderer = egui_wgpu::Renderer::new(&gpu.device, LABEL_FORMAT, egui_wgpu::RendererOptions::default());
    let extra = crate::render::egui_pass::paint(
        gpu,
        &mut renderer,
        encoder,
        view,
        size,
        &ctx,
        (out.shapes, &out.textures_delta, out.pixels_per_point),
        None,
    );
    gpu.queue.submit(extra);
}

/// Copies `texture` (RGBA8, `w`×`h`) back to the CPU after submitting `encoder`.
pub fn read_texture(
    gpu: &Gpu,
    encoder: wgpu::CommandEncoder,
    texture: &wgpu::Texture,
    w: u32,
    h: u32,
) -> image::RgbaImage {
    read_texture_region(gpu, encoder, texture, [0, 0], w, h)
}

/// The `w`×`h` pixels of a 4-byte texture from `origin`, read back after `encoder`'s commands.
pub fn read_texture_region(
    gpu: &Gpu,
    mut encoder: wgpu::CommandEncoder,
    texture: &wgpu::Texture,
    origin: [u32; 2],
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
            origin: wgpu::Origin3d { x: origin[0], y: origin[1], z: 0 },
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
pub fn render_to_png(model: &Model, instance: &Instance, opts: &RenderOptions, out: &Path) -> Result<(), String> {
    let gpu = Gpu::headless().map_err(|e| e.to_string())?;
    log::info!("adapter: {}", gpu.adapter_name());
    let samples = match opts.msaa {
        Some(n) => crate::render::gpu::check_msaa(&gpu, OFFSCREEN_FORMAT, n)?,
        None => gpu.sample_count(OFFSCREEN_FORMAT),
    };
    let mut renderer = Renderer::with_msaa(&gpu, OFFSCREEN_FORMAT, samples);
    renderer.set_scene(&gpu, &model.scene, &model.bounds);
    set_environment(&gpu, &mut renderer, &opts.env)?;
    let img = render_image(&gpu, &mut renderer, model, instance, opts);
    img.save(out).map_err(|e| format!("cannot write {}: {e}", out.display()))
}

/// Prefilters `env`'s environment (if any) into `renderer`'s maps and sets how it is seen.
pub fn set_environment(gpu: &Gpu, renderer: &mut Renderer, env: &crate::env::EnvOptions) -> Result<(), String> {
    let maps = match &env.environment {
        Some(e) => Some(crate::render::ibl::EnvironmentMaps::build(gpu, e)?),
        None => None,
    };
    renderer.env.set_maps(gpu, maps);
    renderer.env.view = crate::render::ibl::EnvView { rotate_deg: env.rotate_deg, intensity: env.intensity };
    renderer.env.background = env.background;
    renderer.update_lighting(gpu, &[]);
    Ok(())
}

/// What `sinew metaballs` draws: the field, its time, the path, and the picture's settings.
#[derive(Clone, Debug)]
pub struct MetaballRender {
    pub params: crate::mc::MetaballParams,
    pub time: f32,
    pub gpu_path: bool,
    pub width: u32,
    pub height: u32,
    pub yaw_deg: f32,
    pub pitch_deg: f32,
    pub wireframe: bool,
    pub flat: bool,
}

/// The metaball mesh of `r` by the CPU path, or by the compute passes (read back), with the
/// figures of that run.
pub fn metaball_mesh(gpu: Option<&Gpu>, r: &MetaballRender) -> Result<(crate::mc::Mesh, crate::mc::McStats), String> {
    let field = r.params.field(r.time);
    if r.gpu_path {
        let gpu = gpu.ok_or("the GPU path needs an adapter")?;
        let mut mc = crate::render::mc_gpu::GpuMarchingCubes::new(&gpu.device);
        let stats = mc.run_metaballs(gpu, &field, r.params.resolution);
        return Ok((mc.read_mesh(gpu), stats));
    }
    let mut mb = crate::mc::Metaballs::default();
    mb.update(&field, r.params.resolution);
    Ok((std::mem::take(&mut mb.mesh), mb.stats))
}

/// Renders the metaballs of `r` (CPU or GPU path) over a ground grid, framed as the window
/// frames the metaballs-only view.
pub fn metaballs_image(gpu: &Gpu, r: &MetaballRender) -> Result<(image::RgbaImage, crate::mc::McStats), String> {
    let mut renderer = Renderer::new(gpu, OFFSCREEN_FORMAT);
    let bounds = crate::scene::Aabb { min: glam::Vec3::splat(-1.0), max: glam::Vec3::splat(1.0) };
    renderer.set_grid(gpu, &bounds);
    let mut items = FrameItems::default();
    let mesh_id = renderer.store.add_dynamic(crate::render::VertexFormat::Plain);
    let stats = if r.gpu_path {
        // Drawn straight from the compute passes' buffers, indirectly.
        let mut mc = crate::render::mc_gpu::GpuMarchingCubes::new(&gpu.device);
        let stats = mc.run_metaballs(gpu, &r.params.field(r.time), r.params.resolution);
        renderer.store.set_indirect(mesh_id, mc.vertex_buffer(), mc.index_buffer(), mc.indirect_buffer());
        stats
    } else {
        let (mesh, stats) = metaball_mesh(None, r)?;
        renderer.store.write(&gpu.device, &gpu.queue, mesh_id, bytemuck::cast_slice(&mesh.vertices), &mesh.indices);
        stats
    };
    items.items.push(crate::render::DrawItem {
        mesh: mesh_id,
        transform: glam::Mat4::IDENTITY,
        material: crate::render::Material {
            base_color: crate::render::METABALL_COLOR,
            flat: r.flat,
            wireframe: r.wireframe,
            ..Default::default()
        },
        skin: None,
        instances: None,
        morph: None,
        dqs_map: None,
    });
    renderer.push_grid(&mut items);
    let camera = Camera::framing(&bounds, r.width as f32 / r.height.max(1) as f32, r.yaw_deg, r.pitch_deg);
    let img = render_items(gpu, &mut renderer, &camera, &items, SkinningMode::Lbs, (r.width, r.height));
    Ok((img, stats))
}
