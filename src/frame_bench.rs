//! `sinew bench skin`: frame time of LBS against DQS, rendered headless on one adapter in one
//! run, plus the CPU reference skinning throughput for both.

use std::time::Instant;

use crate::anim::sample::RotationBlend;
use crate::camera::Camera;
use crate::instance::Instance;
use crate::model::Model;
use crate::render::{FrameItems, Gpu, ModelOptions, OFFSCREEN_FORMAT, Renderer, SkinningMode};

/// What to measure.
#[derive(Clone, Debug)]
pub struct SkinBenchOptions {
    pub instances: u32,
    pub width: u32,
    pub height: u32,
    /// Timed frames per mode.
    pub frames: usize,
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
    pub frames: usize,
    pub lbs_ms_median: f64,
    pub dqs_ms_median: f64,
    /// DQS frame time over LBS frame time.
    pub dqs_over_lbs: f64,
    pub cpu_lbs_vertices_per_second: f64,
    pub cpu_dqs_vertices_per_second: f64,
}

impl SkinBenchReport {
    pub fn summary(&self) -> String {
        format!(
            "{} x{} ({} vertices/frame) at {}x{} on {}: LBS {:.3} ms/frame, DQS {:.3} ms/frame, DQS/LBS {:.3}; \
             CPU reference (1 core): LBS {:.1} M vertices/s, DQS {:.1} M vertices/s",
            self.model,
            self.instances,
            self.vertices_per_frame,
            self.width,
            self.height,
            self.adapter,
            self.lbs_ms_median,
            self.dqs_ms_median,
            self.dqs_over_lbs,
            self.cpu_lbs_vertices_per_second / 1e6,
            self.cpu_dqs_vertices_per_second / 1e6
        )
    }
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Renders `model` (first clip, advancing 1/60 s per frame) with LBS and with DQS, frames
/// interleaved so both see the same machine state. Each frame: pose, palettes, upload, draw,
/// and wait for the GPU to finish.
pub fn run_skin_bench(model: &Model, opts: &SkinBenchOptions) -> Result<SkinBenchReport, String> {
    let gpu = Gpu::headless().map_err(|e| e.to_string())?;
    let mut renderer = Renderer::new(&gpu, OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, &model.scene, &model.bounds);
    let (w, h) = (opts.width.max(1), opts.height.max(1));
    let (_texture, view) = crate::headless::offscreen_target(&gpu, "bench target", (w, h));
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
    let mut frame = |mode: SkinningMode, instance: &mut Instance| -> f64 {
        let start = Instant::now();
        time = if duration > 0.0 { (time + 1.0 / 60.0) % duration } else { 0.0 };
        instance.pose_at(&model.scene, clip, time, RotationBlend::Slerp);
        items.clear();
        let model_opts = ModelOptions {
            instances: opts.instances.max(1),
            spacing: camera.scene_radius * 2.2,
            ..ModelOptions::default()
        };
        renderer.push_model(&mut items, &model.scene, instance, &model_opts);
        let input = items.input(&camera, None, mode);
        renderer.prepare(&gpu, &input, (w, h));
        let mut encoder =
            gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("bench frame") });
        renderer.render(&mut encoder, &view);
        gpu.queue.submit([encoder.finish()]);
        let _ = gpu.device.poll(wgpu::PollType::Wait { submission_index: None, timeout: None });
        start.elapsed().as_secs_f64() * 1000.0
    };
    for _ in 0..10 {
        frame(SkinningMode::Lbs, &mut instance);
        frame(SkinningMode::Dqs, &mut instance);
    }
    let (mut lbs, mut dqs) = (Vec::new(), Vec::new());
    for _ in 0..opts.frames.max(1) {
        lbs.push(frame(SkinningMode::Lbs, &mut instance));
        dqs.push(frame(SkinningMode::Dqs, &mut instance));
    }
    let (lbs_ms, dqs_ms) = (median(&mut lbs), median(&mut dqs));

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
        frames: opts.frames.max(1),
        lbs_ms_median: lbs_ms,
        dqs_ms_median: dqs_ms,
        dqs_over_lbs: dqs_ms / lbs_ms.max(1e-9),
        cpu_lbs_vertices_per_second: cpu_lbs,
        cpu_dqs_vertices_per_second: cpu_dqs,
    })
}
