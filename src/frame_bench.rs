//! `sinew bench skin`: frame time of LBS against DQS, rendered headless on one adapter in one
//! run, plus the CPU reference skinning throughput for both.

use std::time::Instant;

use crate::anim::sample::RotationBlend;
use crate::camera::Camera;
use crate::instance::Instance;
use crate::items::{self, ModelOptions};
use crate::model::Model;
use crate::render::timing::{EGUI_PASS, FRAME_PASSES, GpuTimer, SCENE_PASS, SHADOW_PASS, Stages, median};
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
    /// Also time LBS frames with this many onion-skin ghosts of the character (posed each
    /// frame, drawn translucent), interleaved with the plain frames.
    pub ghosts: usize,
    /// The key light's shadow in every frame (the default look); when on, LBS frames with and
    /// without it are also timed, interleaved, for what the shadow pass costs.
    pub shadows: bool,
    /// Also time LBS frames in clay and in the single-light shading sinew had before PBR
    /// (#21's "today's frame"), interleaved with the PBR frames.
    pub clay: bool,
    /// Image-based light from this environment in every frame (`--env`); prefiltered once
    /// before the timed frames, as the viewer does when the environment changes.
    pub env: Option<std::sync::Arc<crate::env::Environment>>,
    /// Draw with the generic mesh pipelines, which decide every feature at run time, instead
    /// of the variants built for each draw (what the variants save, on the same adapter).
    pub generic_shaders: bool,
}

impl Default for SkinBenchOptions {
    fn default() -> Self {
        Self {
            instances: 1,
            width: 800,
            height: 600,
            frames: 60,
            msaa: crate::render::gpu::DEFAULT_MSAA,
            ui: false,
            ghosts: 0,
            shadows: true,
            clay: false,
            env: None,
            generic_shaders: false,
        }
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
    /// With `--ghosts N`: N, the LBS frame with the ghosts (median), and what the ghosts add
    /// over the plain frame as a multiple of that frame (the goal: at most N).
    pub ghosts: usize,
    pub ghosted_lbs_ms_median: Option<f64>,
    pub ghosts_cost_over_character: Option<f64>,
    /// With the shadow on: LBS frames with and without it (medians, interleaved), and what
    /// the shadow (its depth pass and the ground receiver) adds as a share of the frame.
    pub shadowed_lbs_ms_median: Option<f64>,
    pub unshadowed_lbs_ms_median: Option<f64>,
    pub shadow_cost_over_frame: Option<f64>,
    /// With `--clay`: LBS frame medians, interleaved, of the PBR look, clay, and the old
    /// single-light shading; and PBR over the old shading (#21's goal: at most 1.5).
    pub pbr_ms_median: Option<f64>,
    pub clay_ms_median: Option<f64>,
    pub old_shading_ms_median: Option<f64>,
    pub pbr_over_old: Option<f64>,
    pub pbr_over_clay: Option<f64>,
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
        ) + &self.ghost_summary()
            + &self.shadow_summary()
            + &self.clay_summary()
    }

    fn shadow_summary(&self) -> String {
        match (self.shadowed_lbs_ms_median, self.unshadowed_lbs_ms_median, self.shadow_cost_over_frame) {
            (Some(on), Some(off), Some(x)) => format!(
                "\nshadow: LBS {on:.3} ms/frame with it, {off:.3} without; the shadow adds {:.3} ms ({:.1}% of the frame)",
                on - off,
                x * 100.0
            ),
            _ => String::new(),
        }
    }

    fn clay_summary(&self) -> String {
        match (self.pbr_ms_median, self.clay_ms_median, self.old_shading_ms_median) {
            (Some(pbr), Some(clay), Some(old)) => format!(
                "\nPBR {pbr:.3} ms/frame, clay {clay:.3} ms/frame, old single-light shading {old:.3} ms/frame: \
                 PBR/old {:.3}, PBR/clay {:.3}",
                pbr / old.max(1e-9),
                pbr / clay.max(1e-9)
            ),
            _ => String::new(),
        }
    }

    fn ghost_summary(&self) -> String {
        match (self.ghosted_lbs_ms_median, self.ghosts_cost_over_character) {
            (Some(ms), Some(x)) => format!(
                "\nwith {} ghosts: LBS {ms:.3} ms/frame; the ghosts add {x:.2}x the plain frame ({:.2}x per ghost)",
                self.ghosts,
                x / self.ghosts.max(1) as f64
            ),
            _ => String::new(),
        }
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

impl Panels {
    fn new(model: &Model, gpu: &Gpu) -> Self {
        let mut panel = crate::ui::PanelState::new(model.scene.summary(), Vec::new());
        panel.adapter = gpu.adapter_name();
        Self {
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
    }

    /// Lays out the panels on a `w`×`h` screen; returns the rectangle they leave for the 3D
    /// view (`[x, y, width, height]`) and what egui wants painted.
    fn run(&mut self, (w, h): (u32, u32)) -> ([f32; 4], egui::FullOutput) {
        let raw = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(w as f32, h as f32))),
            ..Default::default()
        };
        let mut free = egui::Rect::NOTHING;
        let out = self.ctx.run_ui(raw, |ui| {
            crate::ui::info_panel(ui, &mut self.panel);
            crate::ui::timeline_panel(ui, &self.clips, &mut self.playback, &mut self.curves.open);
            crate::ui::metaballs_panel(ui, &mut self.metaballs, &self.slice);
            free = ui.available_rect_before_wrap();
        });
        ([free.min.x, free.min.y, free.width().max(1.0), free.height().max(1.0)], out)
    }

    /// Records the egui pass over `view`; returns the command buffers egui needs submitted first.
    fn paint(
        &mut self,
        gpu: &Gpu,
        encoder: &mut wgpu::CommandEncoder,
        view: &wgpu::TextureView,
        size: (u32, u32),
        out: egui::FullOutput,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) -> Vec<wgpu::CommandBuffer> {
        let extra = crate::render::egui_pass::paint(
            gpu,
            &mut self.renderer,
            encoder,
            view,
            size,
            &self.ctx,
            (out.shapes, &out.textures_delta, out.pixels_per_point),
            timestamps,
        );
        for id in &out.textures_delta.free {
            self.renderer.free_texture(id);
        }
        extra
    }
}

/// One frame's lap times, kept only for the timed LBS frames.
struct Laps<'s> {
    stages: Option<&'s mut Stages>,
    lap: Instant,
}

impl Laps<'_> {
    fn mark(&mut self, name: &'static str) {
        if let Some(s) = self.stages.as_deref_mut() {
            s.lap(name, &mut self.lap);
        }
    }
}

/// Everything a benchmark frame draws with: the adapter, the renderer, the offscreen target,
/// the panels, the camera framing the crowd, and the clip time.
struct SkinBench<'m> {
    model: &'m Model,
    gpu: Gpu,
    samples: u32,
    renderer: Renderer,
    _texture: wgpu::Texture,
    view: wgpu::TextureView,
    /// The same target without sRGB encoding, as egui paints it.
    ui_view: wgpu::TextureView,
    panels: Option<Panels>,
    timer: Option<GpuTimer>,
    camera: Camera,
    clip: Option<usize>,
    duration: f32,
    time: f32,
    items: FrameItems,
    size: (u32, u32),
    instances: u32,
    /// Onion-skin ghosts posed each frame (drawn only by `frame_ghosted`).
    ghosts: Vec<(Instance, [f32; 4])>,
    ghosts_on: bool,
    /// The key light's shadow in this frame.
    shadows_on: bool,
}

impl<'m> SkinBench<'m> {
    fn new(model: &'m Model, opts: &SkinBenchOptions) -> Result<Self, String> {
        let gpu = Gpu::headless().map_err(|e| e.to_string())?;
        let samples = crate::render::gpu::check_msaa(&gpu, OFFSCREEN_FORMAT, opts.msaa)?;
        let mut renderer = Renderer::with_msaa(&gpu, OFFSCREEN_FORMAT, samples);
        renderer.set_shader_variants(!opts.generic_shaders);
        renderer.set_scene(&gpu, &model.scene, &model.bounds);
        if let Some(environment) = &opts.env {
            let env = crate::env::EnvOptions {
                environment: Some(environment.clone()),
                rotate_deg: 0.0,
                intensity: 1.0,
                background: false,
            };
            crate::headless::set_environment(&gpu, &mut renderer, &env)?;
        }
        let (w, h) = (opts.width.max(1), opts.height.max(1));
        let (texture, view) = crate::headless::offscreen_target(&gpu, "bench target", (w, h));
        let ui_view = texture.create_view(&wgpu::TextureViewDescriptor {
            format: Some(wgpu::TextureFormat::Rgba8Unorm),
            ..Default::default()
        });
        let panels = opts.ui.then(|| Panels::new(model, &gpu));
        let timer = GpuTimer::new(&gpu, FRAME_PASSES);
        // Frame the whole crowd: the grid of instances is `cols` wide and deep.
        let cols = (opts.instances.max(1) as f32).sqrt().ceil();
        let mut camera = Camera::framing(&model.bounds, w as f32 / h as f32, 30.0, 25.0);
        let r = camera.scene_radius;
        camera.distance *= cols.max(1.0);
        camera.target.z -= (cols - 1.0) * r * 1.1;
        let clip = (!model.scene.clips.is_empty()).then_some(0);
        let duration = clip.map_or(0.0, |c| model.scene.clips[c].duration);
        Ok(Self {
            model,
            gpu,
            samples,
            renderer,
            _texture: texture,
            view,
            ui_view,
            panels,
            timer,
            camera,
            clip,
            duration,
            time: 0.0,
            items: FrameItems::default(),
            size: (w, h),
            instances: opts.instances.max(1),
            ghosts: Vec::new(),
            ghosts_on: false,
            shadows_on: opts.shadows,
        })
    }

    /// One frame (the clip 1/60 s on): pose, panels, palettes, upload, draw, wait for the GPU.
    /// Returns its milliseconds; `timed` LBS frames also record their stages.
    fn frame(&mut self, mode: SkinningMode, instance: &mut Instance, timed: bool, stages: &mut Stages) -> f64 {
        let recorded = timed && mode == SkinningMode::Lbs;
        // Read before the clock starts, so the frame's wall time does not include it.
        let cpu0 = recorded.then(process_cpu_ms).flatten();
        let start = Instant::now();
        let mut laps = Laps { stages: if recorded { Some(stages) } else { None }, lap: start };
        let duration = self.duration;
        self.time = if duration > 0.0 { (self.time + 1.0 / 60.0) % duration } else { 0.0 };
        instance.pose_at(&self.model.scene, self.clip, self.time, RotationBlend::Slerp);
        laps.mark("pose");
        // The panels first, as in the window: the 3D view goes where they leave room.
        let mut viewport = None;
        let mut ui_out = None;
        if let Some(p) = self.panels.as_mut() {
            let (free, out) = p.run(self.size);
            (viewport, ui_out) = (Some(free), Some(out));
            laps.mark("egui_run");
        }
        self.items.clear();
        let model_opts = ModelOptions {
            instances: self.instances,
            spacing: self.camera.scene_radius * 2.2,
            ..ModelOptions::default()
        };
        items::push_model(&self.renderer, &mut self.items, &self.model.scene, instance, &model_opts);
        // The shadow as the viewer draws it: fitted to the whole crowd, the file's lights.
        self.items.shadows = self.shadows_on;
        let crowd = crate::crowd::grid_bounds(&self.model.bounds, self.instances as usize, model_opts.spacing);
        self.items.shadow_focus = Some(crowd);
        crate::render::shadow::frame_lights(&self.model.scene, &instance.globals, &mut self.items.lights);
        if self.ghosts_on {
            self.push_ghosts(&model_opts);
        }
        laps.mark("palettes");
        let input = self.items.input(&self.camera, viewport, mode);
        self.renderer.prepare(&self.gpu, &input, self.size);
        laps.mark("upload");
        self.draw(ui_out, timed, &mut laps);
        let ms = start.elapsed().as_secs_f64() * 1000.0;
        if let Some(s) = laps.stages {
            s.add("frame", ms);
            if let (Some(a), Some(b)) = (cpu0, process_cpu_ms()) {
                s.add("cpu", b - a);
            }
        }
        ms
    }

    /// Poses the ghosts around this frame's time (as the viewer does, 2 frames apart at 30
    /// fps) and adds them, translucent.
    fn push_ghosts(&mut self, model_opts: &ModelOptions) {
        let scene = &self.model.scene;
        let n = self.ghosts.len();
        let spec = crate::motion::ghosts::GhostSpec { count: n.div_ceil(2), ..Default::default() };
        let clip = self.clip.map(|c| &scene.clips[c]);
        let times = crate::motion::ghosts::ghosts(&spec, scene, clip, self.time, true);
        for ((ghost, tint), g) in self.ghosts.iter_mut().zip(&times) {
            ghost.pose_at(scene, self.clip, g.time, RotationBlend::Slerp);
            *tint = g.tint;
        }
        items::push_ghosts(&self.renderer, &mut self.items, scene, &self.ghosts, model_opts.transform);
    }

    /// Encodes the 3D pass and the panels (timestamped when `timed`), submits, waits for the
    /// GPU, and adds the GPU pass times to the laps' stages.
    fn draw(&mut self, ui_out: Option<egui::FullOutput>, timed: bool, laps: &mut Laps) {
        let gpu = &self.gpu;
        let mut encoder =
            gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("bench frame") });
        let began = timed && self.timer.as_mut().is_some_and(GpuTimer::begin);
        let t = self.timer.as_ref().filter(|_| began);
        self.renderer.render_timed(&mut encoder, &self.view, t);
        laps.mark("encode_3d");
        let mut extra = Vec::new();
        if let (Some(p), Some(out)) = (self.panels.as_mut(), ui_out) {
            extra = p.paint(gpu, &mut encoder, &self.ui_view, self.size, out, t.and_then(|t| t.writes(EGUI_PASS)));
            laps.mark("egui_paint");
        }
        if let Some(t) = t {
            t.resolve(&mut encoder);
        }
        gpu.queue.submit(extra.into_iter().chain([encoder.finish()]));
        if began && let Some(t) = self.timer.as_mut() {
            t.after_submit();
        }
        laps.mark("submit");
        let _ = gpu.device.poll(wgpu::PollType::Wait { submission_index: None, timeout: None });
        laps.mark("gpu_wait");
        if let (Some(t), Some(s)) = (self.timer.as_mut(), laps.stages.as_deref_mut()) {
            for passes in t.collect(gpu) {
                for (stage, pass) in [("gpu_3d", SCENE_PASS), ("gpu_egui", EGUI_PASS), ("gpu_shadow", SHADOW_PASS)] {
                    if let Some(ms) = passes[pass as usize] {
                        s.add(stage, ms);
                    }
                }
            }
        }
    }
}

/// The CPU time every thread of this process has run, in ms (lavapipe's threads included),
/// so a frame's work on a software rasterizer can be told apart from time spent waiting for a
/// core another program holds. None where it cannot be read.
fn process_cpu_ms() -> Option<f64> {
    crate::spring::bench::process_cpu_ns().map(|ns| ns as f64 / 1e6)
}

/// Renders `model` (first clip, advancing 1/60 s per frame) with LBS and with DQS, frames
/// interleaved so both see the same machine state. Each frame: pose, palettes, upload, draw,
/// and wait for the GPU to finish.
pub fn run_skin_bench(model: &Model, opts: &SkinBenchOptions) -> Result<SkinBenchReport, String> {
    let mut bench = SkinBench::new(model, opts)?;
    let mut instance = Instance::new(&model.scene);
    let mut stages = Stages::recording();
    for _ in 0..10 {
        bench.frame(SkinningMode::Lbs, &mut instance, false, &mut stages);
        bench.frame(SkinningMode::Dqs, &mut instance, false, &mut stages);
    }
    let (mut lbs, mut dqs) = (Vec::new(), Vec::new());
    for _ in 0..opts.frames.max(1) {
        lbs.push(bench.frame(SkinningMode::Lbs, &mut instance, true, &mut stages));
        dqs.push(bench.frame(SkinningMode::Dqs, &mut instance, true, &mut stages));
    }
    let (lbs_ms, dqs_ms) = (median(&mut lbs), median(&mut dqs));
    let ghosted = time_ghosts(&mut bench, &mut instance, opts, &mut stages);
    let shadowed = time_shadows(&mut bench, &mut instance, opts, &mut stages);
    let looks = time_looks(&mut bench, &mut instance, opts, &mut stages);
    let stages = stages.medians().into_iter().map(|(stage, ms)| StageMs { stage, ms }).collect();
    let scene = &model.scene;
    let (cpu_lbs, cpu_dqs) = cpu_reference(scene, &instance);
    let vertices: usize = scene
        .mesh_nodes()
        .map(|n| {
            scene.meshes[scene.nodes[n].mesh.unwrap_or(0)].primitives.iter().map(|p| p.positions.len()).sum::<usize>()
        })
        .sum();
    let (w, h) = bench.size;
    Ok(SkinBenchReport {
        model: scene.name.clone(),
        adapter: bench.gpu.adapter_name(),
        instances: opts.instances.max(1),
        vertices_per_frame: vertices * opts.instances.max(1) as usize,
        width: w,
        height: h,
        msaa: bench.samples,
        ui: opts.ui,
        frames: opts.frames.max(1),
        lbs_ms_median: lbs_ms,
        dqs_ms_median: dqs_ms,
        dqs_over_lbs: dqs_ms / lbs_ms.max(1e-9),
        stages,
        cpu_lbs_vertices_per_second: cpu_lbs,
        cpu_dqs_vertices_per_second: cpu_dqs,
        ghosts: opts.ghosts,
        ghosted_lbs_ms_median: ghosted.map(|(g, _)| g),
        ghosts_cost_over_character: ghosted.map(|(g, plain)| (g - plain) / plain.max(1e-9)),
        shadowed_lbs_ms_median: shadowed.map(|(on, _)| on),
        unshadowed_lbs_ms_median: shadowed.map(|(_, off)| off),
        shadow_cost_over_frame: shadowed.map(|(on, off)| (on - off) / off.max(1e-9)),
        pbr_ms_median: looks.map(|l| l[0]),
        clay_ms_median: looks.map(|l| l[1]),
        old_shading_ms_median: looks.map(|l| l[2]),
        pbr_over_old: looks.map(|l| l[0] / l[2].max(1e-9)),
        pbr_over_clay: looks.map(|l| l[0] / l[1].max(1e-9)),
    })
}

/// With `opts.clay`: LBS frames of the PBR look, clay and the old shading, interleaved (same
/// machine state); their medians in that order.
fn time_looks(
    bench: &mut SkinBench,
    instance: &mut Instance,
    opts: &SkinBenchOptions,
    stages: &mut Stages,
) -> Option<[f64; 3]> {
    if !opts.clay {
        return None;
    }
    let pbr = bench.renderer.look();
    let clay = crate::render::Look { clay: true, ..pbr };
    let mut times: [Vec<f64>; 3] = Default::default();
    for k in 0..opts.frames.max(1) + 10 {
        for (i, (look, old)) in [(pbr, false), (clay, false), (pbr, true)].into_iter().enumerate() {
            bench.renderer.set_look(look);
            bench.renderer.set_old_shading(old);
            let ms = bench.frame(SkinningMode::Lbs, instance, false, stages);
            if k >= 10 {
                times[i].push(ms);
            }
        }
    }
    bench.renderer.set_look(pbr);
    bench.renderer.set_old_shading(false);
    let [a, b, c] = &mut times;
    Some([median(a), median(b), median(c)])
}

/// With `opts.shadows`: LBS frames with the shadow interleaved with frames without it (same
/// machine state); their medians (with, without).
fn time_shadows(
    bench: &mut SkinBench,
    instance: &mut Instance,
    opts: &SkinBenchOptions,
    stages: &mut Stages,
) -> Option<(f64, f64)> {
    if !opts.shadows {
        return None;
    }
    let (mut with, mut without) = (Vec::new(), Vec::new());
    for k in 0..opts.frames.max(1) + 10 {
        bench.shadows_on = true;
        let s = bench.frame(SkinningMode::Lbs, instance, false, stages);
        bench.shadows_on = false;
        let p = bench.frame(SkinningMode::Lbs, instance, false, stages);
        if k >= 10 {
            with.push(s);
            without.push(p);
        }
    }
    bench.shadows_on = true;
    Some((median(&mut with), median(&mut without)))
}

/// With `opts.ghosts`: LBS frames with the ghosts interleaved with plain ones (same machine
/// state); their medians (ghosted, plain).
fn time_ghosts(
    bench: &mut SkinBench,
    instance: &mut Instance,
    opts: &SkinBenchOptions,
    stages: &mut Stages,
) -> Option<(f64, f64)> {
    if opts.ghosts == 0 {
        return None;
    }
    let scene = &bench.model.scene;
    bench.ghosts = (0..opts.ghosts).map(|_| (Instance::new(scene), [0.0; 4])).collect();
    let (mut with, mut without) = (Vec::new(), Vec::new());
    for k in 0..opts.frames.max(1) + 10 {
        bench.ghosts_on = true;
        let g = bench.frame(SkinningMode::Lbs, instance, false, stages);
        bench.ghosts_on = false;
        let p = bench.frame(SkinningMode::Lbs, instance, false, stages);
        if k >= 10 {
            with.push(g);
            without.push(p);
        }
    }
    Some((median(&mut with), median(&mut without)))
}

/// CPU reference skinning (vertices per second, LBS and DQS) on the first skinned
/// primitive, in `instance`'s current pose; zeros without one.
fn cpu_reference(scene: &crate::scene::Scene, instance: &Instance) -> (f64, f64) {
    let (mut cpu_lbs, mut cpu_dqs) = (0.0, 0.0);
    if let Some(node) = scene.mesh_nodes().find(|&n| scene.nodes[n].skin.is_some()) {
        let palette = instance.palette_of(scene, node).unwrap_or_default();
        if let Some(prim) = scene.meshes[scene.nodes[node].mesh.unwrap_or(0)].primitives.first() {
            (cpu_lbs, cpu_dqs) = crate::skin::bench::cpu_skinning_bench(prim, palette, 9);
        }
    }
    (cpu_lbs, cpu_dqs)
}
