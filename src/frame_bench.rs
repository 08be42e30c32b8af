//! `sinew bench skin`: frame time of LBS against DQS, rendered headless on one adapter in one
//! run, plus the CPU reference skinning throughput for both.

use std::time::Instant;

use crate::anim::sample::RotationBlend;
use crate::camera::Camera;
use crate::instance::Instance;
use crate::items::{self, ModelOptions};
use crate::model::Model;
use crate::render::timing::{GpuTimer, Stages, median};
use crate::render::{FrameItems, Gpu, OFFSCREEN_FORMAT, Renderer, SkinningMode};

/// What to measure.
#[derive(Clone, Debug)]
pub struct SkinBenchOptions {
    pub instances: u32,
    pub width: u32,
    pub height: u32,
    /// Timed frames per mode.
    pub frames: usize,
    /// MSAA samples per pixel (refused when the adapter lacks it).
    pub msaa: u32,
    /// Paint the viewer's panels with egui over each frame, and draw the 3D view into the
    /// rectangle they leave, as the window does.
    pub ui: bool,
}

impl Default for SkinBenchOptions {
    fn default() -> Self {
        Self { instances: 1, width: 800, height: 600, frames: 60, msaa: crate::render::gpu::DEFAULT_MSAA, ui: false }
    }
}

/// One stage's median.
#[derive(Clone, Debug, serde::Serialize)]
pub struct StageMs {
    pub stage: String,
    pub ms: f64,
}

/// Figures of one run.
#[derive(Clone, Debug, serde::Serialize)]
pub struct SkinBenchReport {
    pub model: String,
    pub adapter: String,
    pub instances: u32,
    pub vertices_per_frame: usize,
    pub width: u32,
    pub height: u32,
    pub msaa: u32,
    pub ui: bool,
    pub frames: usize,
    pub lbs_ms_median: f64,
    pub dqs_ms_median: f64,
    /// DQS frame time over LBS frame time.
    pub dqs_over_lbs: f64,
    /// Where an LBS frame's time goes (medians): CPU stages, the wait for the GPU, and the GPU
    /// passes from timestamp queries (`gpu_3d`: the scene pass with its MSAA resolve;
    /// `gpu_egui`: the panels).
    pub stages: Vec<StageMs>,
    pub cpu_lbs_vertices_per_second: f64,
    pub cpu_dqs_vertices_per_second: f64,
}

impl SkinBenchReport {
    pub fn summary(&self) -> String {
        let stages = self.stages.iter().map(|s| format!("{}={:.2}", s.stage, s.ms)).collect::<Vec<_>>().join(" ");
        format!(
            "{} x{} ({} vertices/frame) at {}x{}, {}x MSAA{} on {}: LBS {:.3} ms/frame, DQS {:.3} ms/frame, DQS/LBS {:.3}; \
             CPU reference (1 core): LBS {:.1} M vertices/s, DQS {:.1} M vertices/s\nLBS stages (ms): {stages}",
            self.model,
            self.instances,
            self.vertices_per_frame,
            self.width,
            self.height,
            self.msaa,
            if self.ui { ", with the panels" } else { "" },
            self.adapter,
            self.lbs_ms_median,
            self.dqs_ms_median,
            self.dqs_over_lbs,
            self.cpu_lbs_vertices_per_second / 1e6,
            self.cpu_dqs_vertices_per_second / 1e6
        )
    }
}

/// The viewer's panels for `model`, run headless (for [`SkinBenchOptions::ui`]).
struct Panels {
    ctx: egui::Context,
    renderer: egui_wgpu::Renderer,
    panel: crate::ui::PanelState,
    clips: Vec<crate::ui::ClipInfo>,
    playback: crate::playback::Playback,
    metaballs: crate::ui::MetaballPanel,
    slice: crate::mc::slice::Slice,
    curves: crate::ui::curves::CurvesView,
}

/// Renders `model` (first clip, advancing 1/60 s per frame) with LBS and with DQS, frames
/// interleaved so both see the same machine state. Each frame: pose, palettes, upload, draw,
/// and wait for the GPU to finish.
pub fn run_skin_bench(model: &Model, opts: &SkinBenchOptions) -> Result<SkinBenchReport, String> {
    let gpu = Gpu::headless().map_err(|e| e.to_string())?;
    let samples = crate::render::gpu::check_msaa(&gpu, OFFSCREEN_FORMAT, opts.msaa)?;
    let mut renderer = Renderer::with_msaa(&gpu, OFFSCREEN_FORMAT, samples);
    renderer.set_scene(&gpu, &model.scene, &model.bounds);
    let (w, h) = (opts.width.max(1), opts.height.max(1));
    let (texture, view) = crate::headless::offscreen_target(&gpu, "bench target", (w, h));
    let ui_view = texture.create_view(&wgpu::TextureViewDescriptor {
        format: Some(wgpu::TextureFormat::Rgba8Unorm),
        ..Default::default()
    });
    let mut panels = opts.ui.then(|| {
        let mut panel = crate::ui::PanelState::new(model.scene.summary(), Vec::new());
        panel.adapter = gpu.adapter_name();
        Panels {
            ctx: egui::Context::default(),
            renderer: egui_wgpu::Renderer::new(
                &gpu.device,
                wgpu::TextureFormat::Rgba8Unorm,
                egui_wgpu::RendererOptions::default(),
            ),
            panel,
            clips: model.scene.clips.iter().map(crate::ui::ClipInfo::new).collect(),
            playback: crate::playback::Playback::for_clip_count(model.scene.clips.len()),
            metaballs: crate::ui::MetaballPanel::default(),
            slice: crate::mc::slice::Slice::default(),
            curves: crate::ui::curves::CurvesView::default(),
        }
    });
    let mut timer = GpuTimer::new(&gpu, 2);
    // Frame the whole crowd: the grid of instances is `cols` wide and deep.
    let cols = (opts.instances.max(1) as f32).sqrt().ceil();
    let mut camera = Camera::framing(&model.bounds, w as f32 / h as f32, 30.0, 25.0);
    let r = camera.scene_radius;
    camera.distance *= cols.max(1.0);
    camera.target.z -= (cols - 1.0) * r * 1.1;
    let clip = (!model.scene.clips.is_empty()).then_some(0);
    let duration = clip.map_or(0.0, |c| model.scene.clips[c].duration);
    let mut time = 0.0f32;
    let mut items = FrameItems::default();
    let mut instance = Instance::new(&model.scene);
    let mut stages = Stages::recording();
    let mut frame = |mode: SkinningMode, instance: &mut Instance, timed: bool| -> f64 {
        let start = Instant::now();
        let mut lap = start;
        let mut st = if timed && mode == SkinningMode::Lbs { Some(&mut stages) } else { None };
        let mut mark = |name: &'static str, lap: &mut Instant| {
            if let Some(s) = st.as_deref_mut() {
                s.lap(name, lap);
            }
        };
        time = if duration > 0.0 { (time + 1.0 / 60.0) % duration } else { 0.0 };
        instance.pose_at(&model.scene, clip, time, RotationBlend::Slerp);
        mark("pose", &mut lap);
        // The panels first, as in the window: the 3D view goes where they leave room.
        let mut viewport = None;
        let mut ui_out = None;
        if let Some(p) = panels.as_mut() {
            let raw = egui::RawInput {
                screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(w as f32, h as f32))),
                ..Default::default()
            };
            let mut free = egui::Rect::NOTHING;
            let out = p.ctx.run_ui(raw, |ui| {
                crate::ui::info_panel(ui, &mut p.panel);
                crate::ui::timeline_panel(ui, &p.clips, &mut p.playback, &mut p.curves.open);
                crate::ui::metaballs_panel(ui, &mut p.metaballs, &p.slice);
                free = ui.available_rect_before_wrap();
            });
            viewport = Some([free.min.x, free.min.y, free.width().max(1.0), free.height().max(1.0)]);
            ui_out = Some(out);
            mark("egui_run", &mut lap);
        }
        items.clear();
        let model_opts = ModelOptions {
            instances: opts.instances.max(1),
            spacing: camera.scene_radius * 2.2,
            ..ModelOptions::default()
        };
        items::push_model(&renderer, &mut items, &model.scene, instance, &model_opts);
        mark("palettes", &mut lap);
        let input = items.input(&camera, viewport, mode);
        renderer.prepare(&gpu, &input, (w, h));
        mark("upload", &mut lap);
        let mut encoder =
            gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("bench frame") });
        let began = timed && timer.as_mut().is_some_and(GpuTimer::begin);
        let t = timer.as_ref().filter(|_| began);
        renderer.render_timed(&mut encoder, &view, t.and_then(|t| t.writes(0)));
        mark("encode_3d", &mut lap);
        let mut extra = Vec::new();
        if let (Some(p), Some(out)) = (panels.as_mut(), ui_out) {
            extra = crate::render::egui_pass::paint(
                &gpu,
                &mut p.renderer,
                &mut encoder,
                &ui_view,
                (w, h),
                &p.ctx,
                (out.shapes, &out.textures_delta, out.pixels_per_point),
                t.and_then(|t| t.writes(1)),
            );
            for id in &out.textures_delta.free {
                p.renderer.free_texture(id);
            }
            mark("egui_paint", &mut lap);
        }
        if let Some(t) = t {
            t.resolve(&mut encoder);
        }
        gpu.queue.submit(extra.into_iter().chain([encoder.finish()]));
        if began && let Some(t) = timer.as_mut() {
            t.after_submit();
        }
        mark("submit", &mut lap);
        let _ = gpu.device.poll(wgpu::PollType::Wait { submission_index: None, timeout: None });
        mark("gpu_wait", &mut lap);
        if let (Some(t), Some(s)) = (timer.as_mut(), st.as_deref_mut()) {
            for passes in t.collect(&gpu) {
                s.add("gpu_3d", passes[0]);
                if panels.is_some() {
                    s.add("gpu_egui", passes[1]);
                }
            }
        }
        let ms = start.elapsed().as_secs_f64() * 1000.0;
        if let Some(s) = st {
            s.add("frame", ms);
        }
        ms
    };
    for _ in 0..10 {
        frame(SkinningMode::Lbs, &mut instance, false);
        frame(SkinningMode::Dqs, &mut instance, false);
    }
    let (mut lbs, mut dqs) = (Vec::new(), Vec::new());
    for _ in 0..opts.frames.max(1) {
        lbs.push(frame(SkinningMode::Lbs, &mut instance, true));
        dqs.push(frame(SkinningMode::Dqs, &mut instance, true));
    }
    let (lbs_ms, dqs_ms) = (median(&mut lbs), median(&mut dqs));
    let stages = stages.medians().into_iter().map(|(stage, ms)| StageMs { stage, ms }).collect();

    // CPU reference on the first skinned primitive, in the current pose.
    let scene = &model.scene;
    let (mut cpu_lbs, mut cpu_dqs) = (0.0, 0.0);
    if let Some(node) = scene.mesh_nodes().find(|&n| scene.nodes[n].skin.is_some()) {
        let palette = instance.palette_of(scene, node).unwrap_or_default();
        if let Some(prim) = scene.meshes[scene.nodes[node].mesh.unwrap_or(0)].primitives.first() {
            (cpu_lbs, cpu_dqs) = crate::skin::bench::cpu_skinning_bench(prim, palette, 9);
        }
    }
    let vertices: usize = scene
        .mesh_nodes()
        .map(|n| {
            scene.meshes[scene.nodes[n].mesh.unwrap_or(0)].primitives.iter().map(|p| p.positions.len()).sum::<usize>()
        })
        .sum();
    Ok(SkinBenchReport {
        model: scene.name.clone(),
        adapter: gpu.adapter_name(),
        instances: opts.instances.max(1),
        vertices_per_frame: vertices * opts.instances.max(1) as usize,
        width: w,
        height: h,
        msaa: samples,
        ui: opts.ui,
        frames: opts.frames.max(1),
        lbs_ms_median: lbs_ms,
        dqs_ms_median: dqs_ms,
        dqs_over_lbs: dqs_ms / lbs_ms.max(1e-9),
        stages,
        cpu_lbs_vertices_per_second: cpu_lbs,
        cpu_dqs_vertices_per_second: cpu_dqs,
    })
}
