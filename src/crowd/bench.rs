//! `sinew bench crowd`: per frame, the CPU part (advance, sample, palettes for every
//! instance) and the whole frame rendered headless with one instanced draw per primitive,
//! against the same frame drawn the old way (one draw per instance and primitive), frames
//! interleaved so both see the same machine state.

use std::path::PathBuf;
use std::time::Instant;

use super::{Crowd, grid_bounds, spacing};
use crate::camera::Camera;
use crate::model::Model;
use crate::render::{FrameItems, Gpu, OFFSCREEN_FORMAT, Renderer, SkinningMode};

/// Seconds a crossfade of `--blend` takes (it restarts when done, so it is always active).
pub const FADE_SECONDS: f32 = 0.8;

/// What `sinew bench crowd` runs.
#[derive(Clone, Debug, PartialEq)]
pub struct CrowdBenchOptions {
    pub model: PathBuf,
    /// Clip name; None takes the first clip.
    pub clip: Option<String>,
    pub instances: usize,
    /// Threads for sampling and palettes, the calling one included.
    pub threads: usize,
    /// Also time the CPU part with every odd instance crossfading into the next clip.
    pub blend: bool,
    /// Timed CPU frames (after a tenth as many, at least 10, to warm up).
    pub frames: usize,
    /// Timed rendered frames per way of drawing.
    pub render_frames: usize,
    pub width: u32,
    pub height: u32,
}

impl CrowdBenchOptions {
    /// 1000 instances, 1 thread, 300 CPU frames, 20 rendered frames at 800×600.
    pub fn new(model: impl Into<PathBuf>) -> Self {
        Self {
            model: model.into(),
            clip: None,
            instances: 1000,
            threads: 1,
            blend: false,
            frames: 300,
            render_frames: 20,
            width: 800,
            height: 600,
        }
    }
}

/// Median, 10th and 90th percentile of milliseconds.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct Spread {
    pub median: f64,
    pub p10: f64,
    pub p90: f64,
}

impl Spread {
    pub fn of(ms: &mut [f64]) -> Self {
        if ms.is_empty() {
            return Self::default();
        }
        ms.sort_by(f64::total_cmp);
        let pick = |p: f64| ms[((ms.len() - 1) as f64 * p).round() as usize];
        Self { median: pick(0.5), p10: pick(0.1), p90: pick(0.9) }
    }
}

/// Figures of one [`run_crowd_bench`].
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CrowdBenchReport {
    pub model: String,
    pub clip: String,
    pub adapter: String,
    pub instances: usize,
    pub threads: usize,
    /// Threads actually used ([`Crowd::threads_used`]).
    pub threads_used: usize,
    pub joints: usize,
    /// Drawable primitives of the crowd's mesh node.
    pub primitives: usize,
    pub vertices_per_instance: usize,
    pub frames: usize,
    pub render_frames: usize,
    pub width: u32,
    pub height: u32,
    /// CPU ms per frame for all instances: advance, sample, LBS palettes.
    pub cpu_ms_median: f64,
    pub cpu: Spread,
    /// The same with every odd instance crossfading (`--blend` only).
    pub blend_clip: Option<String>,
    pub blend_cpu_ms_median: Option<f64>,
    pub blend_cpu: Option<Spread>,
    /// One whole frame, instanced: CPU part, items, upload, draw, wait for the GPU.
    pub frame_ms_median: f64,
    pub frame: Spread,
    /// The drawing part alone (items, upload, draw, wait), instanced and one draw per instance.
    pub draw_ms_median: f64,
    pub separate_draw_ms_median: f64,
    pub separate_draw: Spread,
    /// separate / instanced drawing time.
    pub separate_over_instanced: f64,
    /// The CPU side of drawing alone (items, upload, recording, submit; no GPU wait), each way.
    pub submit_ms_median: f64,
    pub separate_submit_ms_median: f64,
    /// Draw calls the renderer issued per frame each way.
    pub draw_calls: u32,
    pub separate_draw_calls: u32,
    /// Largest palette difference to the reference path (crossfading instances included
    /// with `--blend`), relative to the model size; see [`crate::anim::bench::AnimBenchReport`].
    pub max_rel_error: f32,
}

impl CrowdBenchReport {
    pub fn summary(&self) -> String {
        let blend = match (&self.blend_clip, self.blend_cpu_ms_median) {
            (Some(c), Some(ms)) => format!(", with half crossfading into '{c}' {ms:.3} ms"),
            _ => String::new(),
        };
        format!(
            "{} '{}' x{} ({} joints, {} primitive(s)), {} thread(s) used: CPU sample + palettes {:.3} ms/frame (p10 {:.3}, p90 {:.3}){blend}; \
             on {} at {}x{}: frame {:.2} ms, drawing instanced {:.2} ms ({} draws) vs one draw per instance {:.2} ms ({} draws), {:.2}x; \
             CPU side of drawing {:.3} ms vs {:.3} ms; max rel. error {:.1e}",
            self.model,
            self.clip,
            self.instances,
            self.joints,
            self.primitives,
            self.threads_used,
            self.cpu_ms_median,
            self.cpu.p10,
            self.cpu.p90,
            self.adapter,
            self.width,
            self.height,
            self.frame_ms_median,
            self.draw_ms_median,
            self.draw_calls,
            self.separate_draw_ms_median,
            self.separate_draw_calls,
            self.separate_over_instanced,
            self.submit_ms_median,
            self.separate_submit_ms_median,
            self.max_rel_error,
        )
    }
}

const DT: f32 = 1.0 / 60.0;

/// Times `frames` CPU steps of `crowd` (after a warm-up).
fn time_cpu(crowd: &mut Crowd, frames: usize, threads: usize) -> Vec<f64> {
    for _ in 0..(frames / 10).max(10) {
        crowd.step(DT, threads, false);
    }
    (0..frames)
        .map(|_| {
            let t0 = Instant::now();
            crowd.step(DT, threads, false);
            t0.elapsed().as_secs_f64() * 1e3
        })
        .collect()
}

/// Largest reference error over a few instances (odd ones crossfade), relative to the model size.
fn rel_error(crowd: &Crowd, model: &Model) -> f32 {
    let scene = &model.scene;
    let n = crowd.len();
    let size = scene.skins[crowd.skin].inverse_bind.iter().map(|m| m.w_axis.truncate().length()).fold(1.0, f32::max);
    let picks = [0, 1, n / 3, n / 2 + 1, n.saturating_sub(1)];
    picks
        .iter()
        .filter(|&&i| i < n)
        .map(|&i| crowd.sampler.reference_error(scene, crowd.skin, crowd.mesh_node, crowd.clip, i))
        .fold(0.0, f32::max)
        / size
}

/// Loads the model and measures; fails without a skinned mesh, a clip, or an adapter, and
/// when the packed palettes stray from the reference path.
pub fn run_crowd_bench(opts: &CrowdBenchOptions) -> Result<CrowdBenchReport, String> {
    let model = Model::load(&opts.model).map_err(|e| format!("{}: {e}", opts.model.display()))?;
    let names: Vec<String> = model.scene.clips.iter().map(|c| c.name.clone()).collect();
    let clip = pick_clip(opts, &names)?;
    if opts.instances == 0 || opts.frames == 0 {
        return Err("instances and frames must be at least 1".into());
    }
    let threads = opts.threads.max(1);
    let gap = spacing(&model.bounds);
    let mut crowd = Crowd::new(&model.scene, clip, opts.instances, gap, None)?;
    let cpu = Spread::of(&mut time_cpu(&mut crowd, opts.frames, threads));
    let mut max_rel_error = rel_error(&crowd, &model);

    let into = (clip + 1) % names.len();
    let blend = if opts.blend {
        let mut fading = Crowd::new(&model.scene, clip, opts.instances, gap, Some((into, FADE_SECONDS)))?;
        let spread = Spread::of(&mut time_cpu(&mut fading, opts.frames, threads));
        max_rel_error = max_rel_error.max(rel_error(&fading, &model));
        Some(spread)
    } else {
        None
    };
    crate::anim::bench::check_rel_error(max_rel_error)?;

    let drawn = time_drawing(&model, &mut crowd, clip, opts, gap, threads)?;
    let scene = &model.scene;
    let mesh = &scene.meshes[scene.nodes[crowd.mesh_node].mesh.unwrap_or(0)];
    Ok(CrowdBenchReport {
        model: opts.model.file_name().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default(),
        clip: names[clip].clone(),
        adapter: drawn.adapter,
        instances: opts.instances,
        threads,
        threads_used: crowd.threads_used(threads),
        joints: crowd.sampler.joint_count(),
        primitives: mesh.primitives.iter().filter(|p| !p.indices.is_empty()).count(),
        vertices_per_instance: mesh.primitives.iter().map(|p| p.positions.len()).sum(),
        frames: opts.frames,
        render_frames: opts.render_frames.max(1),
        width: drawn.size.0,
        height: drawn.size.1,
        cpu_ms_median: cpu.median,
        cpu,
        blend_clip: blend.map(|_| names[into].clone()),
        blend_cpu_ms_median: blend.map(|s| s.median),
        blend_cpu: blend,
        frame_ms_median: drawn.frame.median,
        frame: drawn.frame,
        draw_ms_median: drawn.instanced.median,
        separate_draw_ms_median: drawn.separate.median,
        separate_draw: drawn.separate,
        separate_over_instanced: drawn.separate.median / drawn.instanced.median.max(1e-9),
        submit_ms_median: drawn.submit.median,
        separate_submit_ms_median: drawn.separate_submit.median,
        draw_calls: drawn.calls,
        separate_draw_calls: drawn.separate_calls,
        max_rel_error,
    })
}

/// The clip `opts` names (the first when it names none).
fn pick_clip(opts: &CrowdBenchOptions, names: &[String]) -> Result<usize, String> {
    match &opts.clip {
        None if names.is_empty() => Err(format!("{}: no animation clips", opts.model.display())),
        None => Ok(0),
        Some(name) => names
            .iter()
            .position(|c| c == name)
            .ok_or_else(|| format!("no clip named '{name}' (clips: {})", names.join(", "))),
    }
}

/// What [`time_drawing`] measured, each way of drawing.
struct Drawn {
    adapter: String,
    size: (u32, u32),
    /// Whole frames, instanced.
    frame: Spread,
    instanced: Spread,
    separate: Spread,
    submit: Spread,
    separate_submit: Spread,
    calls: u32,
    separate_calls: u32,
}

/// Renders the crowd's frames headless, each drawn instanced and then one draw per
/// instance; the first three frames grow buffers and are not timed.
fn time_drawing(
    model: &Model,
    crowd: &mut Crowd,
    clip: usize,
    opts: &CrowdBenchOptions,
    gap: f32,
    threads: usize,
) -> Result<Drawn, String> {
    // Rendering: the crowd's mesh node in the clip's pose at 0 (its global matrix).
    let gpu = Gpu::headless().map_err(|e| e.to_string())?;
    let mut renderer = Renderer::new(&gpu, OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, &model.scene, &model.bounds);
    let mut instance = crate::instance::Instance::new(&model.scene);
    instance.pose_at(&model.scene, Some(clip), 0.0, crate::anim::sample::RotationBlend::Slerp);
    let (w, h) = (opts.width.max(1), opts.height.max(1));
    let (_texture, view) = crate::render::gpu::offscreen_target(&gpu, "crowd bench target", (w, h));
    let bounds = grid_bounds(&model.bounds, opts.instances, gap);
    let camera = Camera::framing(&bounds, w as f32 / h as f32, 30.0, 25.0);
    let (mut items, mut separate) = (FrameItems::default(), FrameItems::default());
    let target = Target { gpu: &gpu, view: &view, camera: &camera, size: (w, h) };
    let transform = instance.globals[crowd.mesh_node];
    let (mut frame_ms, mut inst_ms, mut sep_ms) = (Vec::new(), Vec::new(), Vec::new());
    let (mut inst_cpu, mut sep_cpu) = (Vec::new(), Vec::new());
    let (mut calls, mut sep_calls) = (0, 0);
    for f in 0..opts.render_frames.max(1) + 3 {
        let t0 = Instant::now();
        crowd.step(DT, threads, false);
        let cpu_ms = t0.elapsed().as_secs_f64() * 1e3;
        let t1 = Instant::now();
        items.clear();
        crowd.push(&renderer, &mut items, &model.scene, transform, None);
        let build_ms = t1.elapsed().as_secs_f64() * 1e3;
        let (enc, ms, c) = target.draw(&mut renderer, &items);
        // The old way: the same palettes, one plain item per instance and primitive.
        let t2 = Instant::now();
        separate.clear();
        separate.palettes.lbs.extend_from_slice(&items.palettes.lbs);
        for item in &items.items {
            item.expand_instances(&items.instance_models, &mut separate.items);
        }
        let sep_build_ms = t2.elapsed().as_secs_f64() * 1e3;
        let (senc, sms, sc) = target.draw(&mut renderer, &separate);
        (calls, sep_calls) = (c, sc);
        if f >= 3 {
            // The first frames grow buffers and compile nothing worth timing.
            frame_ms.push(cpu_ms + build_ms + ms);
            inst_ms.push(build_ms + ms);
            sep_ms.push(sep_build_ms + sms);
            inst_cpu.push(build_ms + enc);
            sep_cpu.push(sep_build_ms + senc);
        }
    }
    Ok(Drawn {
        adapter: gpu.adapter_name(),
        size: (w, h),
        frame: Spread::of(&mut frame_ms),
        instanced: Spread::of(&mut inst_ms),
        separate: Spread::of(&mut sep_ms),
        submit: Spread::of(&mut inst_cpu),
        separate_submit: Spread::of(&mut sep_cpu),
        calls,
        separate_calls: sep_calls,
    })
}

/// Where the bench draws: the adapter, the offscreen target, the camera.
struct Target<'a> {
    gpu: &'a Gpu,
    view: &'a wgpu::TextureView,
    camera: &'a Camera,
    size: (u32, u32),
}

impl Target<'_> {
    /// Uploads and draws `frame` (LBS), waits for the GPU: (ms until submitted, ms until
    /// the GPU is done, draw calls).
    fn draw(&self, renderer: &mut Renderer, frame: &FrameItems) -> (f64, f64, u32) {
        let gpu = self.gpu;
        let t0 = Instant::now();
        renderer.prepare(gpu, &frame.input(self.camera, None, SkinningMode::Lbs), self.size);
        let mut encoder = gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("crowd") });
        renderer.render(&mut encoder, self.view);
        gpu.queue.submit([encoder.finish()]);
        let submitted = t0.elapsed().as_secs_f64() * 1e3;
        let _ = gpu.device.poll(wgpu::PollType::Wait { submission_index: None, timeout: None });
        (submitted, t0.elapsed().as_secs_f64() * 1e3, renderer.draw_calls())
    }
}
