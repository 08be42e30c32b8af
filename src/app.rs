//! winit glue: window, surface, input → camera, egui, and drawing with the [`Renderer`].
//! Only wiring lives here; state changes go through the camera, the model and the panels.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use glam::Vec2;
use winit::application::ApplicationHandler;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, EventLoop};
use winit::keyboard::{Key, NamedKey};
use winit::window::{Window, WindowId};

use crate::camera::{Camera, DragKind};
use crate::crowd::{self, Crowd};
use crate::mc::{self, Metaballs};
use crate::model::Model;
use crate::playback::Playback;
use crate::render::mc_gpu::GpuMarchingCubes;
use crate::render::{
    DrawItem, FrameItems, Gpu, LineVertex, Material, MeshId, ModelOptions, Renderer, VertexFormat, egui_pass, gpu,
};
use crate::skeleton::{self, JointMarker};
use crate::ui::{self, ClipInfo, MetaballPanel, PanelState};
use crate::view::{self, SceneMode, SkinningMode};

/// Everything that exists only while a window does.
struct Gfx {
    window: Arc<Window>,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    gpu: Gpu,
    renderer: Renderer,
    egui_state: egui_winit::State,
    egui_renderer: egui_wgpu::Renderer,
    /// The metaballs surface: rewritten by the CPU path, or written by the compute passes.
    cpu_mesh: MeshId,
    gpu_mesh: MeshId,
    /// Made on first use of the GPU path.
    mc_gpu: Option<GpuMarchingCubes>,
}

struct App {
    model: Model,
    playback: Playback,
    clip_infos: Vec<ClipInfo>,
    camera: Camera,
    panel: PanelState,
    egui_ctx: egui::Context,
    gfx: Option<Gfx>,
    mouse: Vec2,
    last_frame: Instant,
    frames: u64,
    error: Option<String>,
    /// The 3D view: the window minus the panels, in physical pixels (x, y, w, h).
    view_rect: [f32; 4],
    /// Joints of the current pose, and the one under the mouse (index into `markers`).
    markers: Vec<JointMarker>,
    hovered: Option<usize>,
    overlay: Vec<LineVertex>,
    /// Where the left button went down, to tell a click from a drag.
    press: Option<Vec2>,
    /// Whether the last frame was split, to reframe when a view's width halves or doubles.
    was_split: bool,
    metaballs: Metaballs,
    mb_panel: MetaballPanel,
    slice: mc::slice::Slice,
    /// The scene mode the camera and grid were last framed for.
    framed_mode: SceneMode,
    /// The instance count the camera and grid were last framed for.
    framed_instances: usize,
    /// Copies of the character on a grid (instance count > 1), rebuilt when the count or
    /// the clip changes.
    crowd: Option<Crowd>,
    items: FrameItems,
    /// Print the Metaballs panel's control rectangles once (SINEW_LOG_WIDGETS=1).
    log_widgets: bool,
    /// SINEW_LOG_WIDGETS=1 also prints what a window test needs to predict the picture: the
    /// 3D view's rectangle when it changes, the clip and time when playback pauses, and the
    /// camera after a drag.
    log_state: bool,
    /// What the metaballs mesh on the GPU was made from (params, time, GPU path).
    mb_last: Option<(mc::MetaballParams, f32, bool)>,
    /// The height the slice view was last cut at.
    slice_at: Option<f32>,
}

/// The crowd of `count` copies playing `clip`, made again when either changed; None when the
/// model cannot make one (no skinned mesh).
fn crowd_for<'a>(slot: &'a mut Option<Crowd>, model: &Model, clip: usize, count: usize) -> Option<&'a mut Crowd> {
    if slot.as_ref().is_none_or(|c| c.len() != count || c.clip != clip) {
        *slot = Crowd::new(&model.scene, clip, count, crowd::spacing(&model.bounds), None).ok();
    }
    slot.as_mut()
}

/// Where the character stands: the model, or the crowd's grid of `instances` copies.
fn character_bounds(model: &Model, playback: &Playback, instances: usize) -> crate::scene::Aabb {
    let n = instances.clamp(1, crowd::MAX_INSTANCES);
    if n == 1 || playback.clip.is_none() || crowd::skinned_node(&model.scene).is_none() {
        return model.bounds;
    }
    crowd::grid_bounds(&model.bounds, n, crowd::spacing(&model.bounds))
}

/// (skin, joint, name) of every joint, for the weight view's list.
fn joint_list(model: &Model) -> Vec<(usize, usize, String)> {
    let s = &model.scene;
    s.skins
        .iter()
        .enumerate()
        .flat_map(|(si, skin)| skin.joints.iter().enumerate().map(move |(j, &n)| (si, j, s.nodes[n].name.clone())))
        .collect()
}

/// How the viewer starts.
#[derive(Clone, Debug, Default)]
pub struct ViewerOptions {
    /// What the 3D view shows first.
    pub scene: SceneMode,
    /// Copies of the character (the Crowd slider's start value; 0 counts as 1).
    pub instances: usize,
}

/// Opens the viewer on `model` and runs until the window closes.
pub fn run(model: Model, options: ViewerOptions) -> Result<(), String> {
    let event_loop = EventLoop::new().map_err(|e| format!("cannot open a window: {e}"))?;
    let mut panel = PanelState::new(model.scene.summary(), joint_list(&model));
    panel.instances = options.instances.clamp(1, crowd::MAX_INSTANCES);
    let mut app = App {
        camera: Camera::framing(
            &model.bounds,
            1280.0 / 800.0,
            crate::camera::DEFAULT_YAW_DEG,
            crate::camera::DEFAULT_PITCH_DEG,
        ),
        playback: Playback::for_clip_count(model.scene.clips.len()),
        clip_infos: model.scene.clips.iter().map(ClipInfo::new).collect(),
        model,
        panel,
        egui_ctx: egui::Context::default(),
        gfx: None,
        mouse: Vec2::ZERO,
        last_frame: Instant::now(),
        frames: 0,
        error: None,
        view_rect: [0.0, 0.0, 1280.0, 800.0],
        markers: Vec::new(),
        hovered: None,
        overlay: Vec::new(),
        press: None,
        was_split: false,
        metaballs: Metaballs::default(),
        mb_panel: MetaballPanel { scene: options.scene, ..MetaballPanel::default() },
        slice: mc::slice::Slice::default(),
        framed_mode: options.scene,
        framed_instances: 1,
        crowd: None,
        items: FrameItems::default(),
        log_widgets: std::env::var_os("SINEW_LOG_WIDGETS").is_some(),
        log_state: std::env::var_os("SINEW_LOG_WIDGETS").is_some(),
        mb_last: None,
        slice_at: None,
    };
    event_loop.run_app(&mut app).map_err(|e| format!("event loop: {e}"))?;
    match app.error {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

impl App {
    fn create_gfx(&mut self, event_loop: &ActiveEventLoop) -> Result<Gfx, String> {
        let title = format!("sinew — {}", self.model.scene.name);
        let window = event_loop
            .create_window(
                Window::default_attributes()
                    .with_title(title)
                    .with_inner_size(winit::dpi::LogicalSize::new(1280.0, 800.0)),
            )
            .map_err(|e| format!("cannot create window: {e}"))?;
        let window = Arc::new(window);
        let instance = gpu::instance();
        let surface = instance.create_surface(window.clone()).map_err(|e| format!("cannot create surface: {e}"))?;
        let gpu = Gpu::new(instance, Some(&surface)).map_err(|e| e.to_string())?;
        // A GPU validation error must not take the viewer down with the user's session; it is
        // logged (tests render headless, where the default handler still panics).
        gpu.device.on_uncaptured_error(Arc::new(|e| log::error!("GPU error: {e}")));
        let caps = surface.get_capabilities(&gpu.adapter);
        let format = caps.formats.iter().copied().find(|f| f.is_srgb()).unwrap_or(caps.formats[0]);
        let size = window.inner_size();
        let config = wgpu::SurfaceConfiguration {
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            format,
            width: size.width.max(1),
            height: size.height.max(1),
            present_mode: wgpu::PresentMode::AutoVsync,
            desired_maximum_frame_latency: 2,
            alpha_mode: caps.alpha_modes[0],
            view_formats: vec![],
            color_space: Default::default(),
        };
        surface.configure(&gpu.device, &config);
        let mut renderer = Renderer::new(&gpu, format);
        renderer.set_scene(&gpu, &self.model.scene, &self.model.bounds);
        let egui_state = egui_winit::State::new(
            self.egui_ctx.clone(),
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            None,
            Some(gpu.device.limits().max_texture_dimension_2d as usize),
        );
        let egui_renderer = egui_wgpu::Renderer::new(&gpu.device, format, egui_wgpu::RendererOptions::default());
        self.panel.adapter = gpu.adapter_name();
        let cpu_mesh = renderer.store.add_dynamic(VertexFormat::Plain);
        let gpu_mesh = renderer.store.add_dynamic(VertexFormat::Plain);
        let mc_gpu = None;
        self.mb_panel.gpu_available = true;
        self.mb_panel.wireframe_available = renderer.has_wireframe();
        self.camera.set_home(&self.model.bounds, aspect(&config));
        eprintln!(
            "sinew: window open on {} ({}x{}, {}x MSAA)",
            gpu.adapter_name(),
            config.width,
            config.height,
            renderer.sample_count()
        );
        Ok(Gfx { window, surface, config, gpu, renderer, egui_state, egui_renderer, cpu_mesh, gpu_mesh, mc_gpu })
    }

    /// Loads `path`; on failure the current model stays and the banner explains why.
    fn open(&mut self, path: PathBuf) {
        match Model::load(&path) {
            Ok(model) => {
                self.model = model;
                self.playback =
                    Playback { blend: self.playback.blend, ..Playback::for_clip_count(self.model.scene.clips.len()) };
                self.clip_infos = self.model.scene.clips.iter().map(ClipInfo::new).collect();
                self.panel.summary = self.model.scene.summary();
                self.panel.joints = joint_list(&self.model);
                self.panel.weight_joint = (0, 0);
                self.panel.banner = None;
                if let Some(g) = &mut self.gfx {
                    g.renderer.set_scene(&g.gpu, &self.model.scene, &self.model.bounds);
                    g.window.set_title(&format!("sinew — {}", self.model.scene.name));
                    self.framed_mode = self.mb_panel.scene;
                    self.crowd = None;
                    let bounds = view::view_bounds(
                        self.framed_mode,
                        &character_bounds(&self.model, &self.playback, self.panel.instances),
                    );
                    g.renderer.set_grid(&g.gpu, &bounds);
                    self.camera.set_home(&bounds, self.view_aspect());
                }
                eprintln!("sinew: opened {}", path.display());
            }
            Err(e) => {
                eprintln!("sinew: refused {}: {e}", path.display());
                self.panel.banner = Some(format!("{}: {e}", path.display()));
            }
        }
    }

    fn draw(&mut self) {
        let now = Instant::now();
        let dt = (now - self.last_frame).as_secs_f32();
        self.last_frame = now;
        // A long stall (window dragged, debugger) must not jump the animation far ahead.
        let duration = self.clip_duration();
        self.playback.advance(dt.min(0.1), duration);
        if let Some(f) = self.playback.crossfade {
            let from = self.model.scene.clips.get(f.from).map_or(0.0, |c| c.duration);
            self.playback.advance_crossfade(dt.min(0.1), from);
        }
        let Some(g) = &mut self.gfx else { return };
        if g.config.width == 0 || g.config.height == 0 {
            return;
        }
        self.panel.stats.add(dt);

        let frame = match g.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(f) | wgpu::CurrentSurfaceTexture::Suboptimal(f) => f,
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => return,
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Validation => {
                g.surface.configure(&g.gpu.device, &g.config);
                return;
            }
            wgpu::CurrentSurfaceTexture::Lost => {
                // Recreate the surface for the same window.
                match g.gpu.instance.create_surface(g.window.clone()) {
                    Ok(s) => {
                        g.surface = s;
                        g.surface.configure(&g.gpu.device, &g.config);
                    }
                    Err(e) => log::error!("surface lost and cannot be recreated: {e}"),
                }
                return;
            }
        };
        let view = frame.texture.create_view(&wgpu::TextureViewDescriptor::default());

        // Pose and joints first: the panels show them and picking needs them.
        if self.playback.crossfade.is_some() || !self.playback.layers.is_empty() {
            let durations: Vec<f32> = self.model.scene.clips.iter().map(|c| c.duration).collect();
            let layers = self.playback.frame_layers(&durations);
            self.model.pose_layers(&layers, self.playback.blend);
        } else {
            self.model.pose_at(self.playback.clip, self.playback.time, self.playback.blend);
        }
        if self.panel.show_skeleton || self.panel.weight_view {
            skeleton::joint_markers(&self.model.scene, &self.model.globals, &mut self.markers);
        } else {
            self.markers.clear();
        }
        let rects = split_rects(self.view_rect, self.panel.skinning);
        let vp = self.camera.view_projection(rects[0][2] / rects[0][3].max(1.0));
        let view_mouse = rects.iter().find(|r| contains(**r, self.mouse)).copied();
        self.hovered = match view_mouse {
            Some(r) if self.panel.show_skeleton || self.panel.weight_view => {
                skeleton::pick_joint(&self.markers, vp, r, self.mouse, 12.0)
            }
            _ => None,
        };

        // egui next, so its buttons act on this frame.
        let raw = g.egui_state.take_egui_input(&g.window);
        let panel = &mut self.panel;
        let (clips, playback) = (&self.clip_infos, &mut self.playback);
        let hovered = self.hovered.map(|i| self.model.scene.nodes[self.markers[i].node].name.as_str());
        let mouse = self.mouse;
        let mut ui_free = egui::Rect::NOTHING;
        let (mb_panel, slice) = (&mut self.mb_panel, &self.slice);
        let out = self.egui_ctx.run_ui(raw, |ui| {
            ui::info_panel(ui, panel);
            ui::timeline_panel(ui, clips, playback);
            ui::metaballs_panel(ui, mb_panel, slice);
            ui_free = ui.available_rect_before_wrap();
            let ppp = ui.ctx().pixels_per_point();
            if panel.skinning == SkinningMode::Split {
                let r = split_rects(rect_px(ui_free, ppp), SkinningMode::Split);
                ui::view_labels(ui, &[(r[0], "LBS"), (r[1], "DQS")], ppp);
            }
            if let Some(name) = &hovered {
                let at = egui::pos2(mouse.x / ppp + 14.0, mouse.y / ppp - 6.0);
                ui.painter().text(
                    at,
                    egui::Align2::LEFT_BOTTOM,
                    name,
                    egui::FontId::proportional(15.0),
                    egui::Color32::WHITE,
                );
            }
        });
        g.egui_state.handle_platform_output(&g.window, out.platform_output);
        if self.log_widgets && !self.mb_panel.widget_rects.is_empty() {
            // Physical pixels, for scripts/window_metaballs.sh.
            self.log_widgets = false;
            let ppp = out.pixels_per_point;
            for (name, r) in &self.mb_panel.widget_rects {
                let [x, y, w, h] = rect_px(*r, ppp);
                eprintln!("sinew: widget {name} {x:.0} {y:.0} {w:.0} {h:.0}");
            }
        }
        let (w, h) = (g.config.width as f32, g.config.height as f32);
        let [x0, y0, vw, vh] = rect_px(ui_free, out.pixels_per_point);
        let (x0, y0) = (x0.clamp(0.0, w - 1.0), y0.clamp(0.0, h - 1.0));
        let view_rect = [x0, y0, vw.clamp(1.0, w - x0), vh.clamp(1.0, h - y0)];
        if self.log_state && view_rect != self.view_rect {
            let [x, y, w, h] = view_rect;
            eprintln!("sinew: view {x} {y} {w} {h}");
        }
        self.view_rect = view_rect;
        let first = split_rects(self.view_rect, self.panel.skinning)[0];
        let a = first[2].max(1.0) / first[3].max(1.0);
        if self.frames == 0 || self.mb_panel.scene != self.framed_mode || self.panel.instances != self.framed_instances
        {
            // Only now is the 3D view's size known (or what it shows changed): frame it.
            self.framed_mode = self.mb_panel.scene;
            self.framed_instances = self.panel.instances;
            let bounds = view::view_bounds(
                self.framed_mode,
                &character_bounds(&self.model, &self.playback, self.panel.instances),
            );
            g.renderer.set_grid(&g.gpu, &bounds);
            self.camera.set_home(&bounds, a);
        }
        let split = self.panel.skinning == SkinningMode::Split;
        if split != self.was_split {
            // Each view just became half (or twice) as wide: fit the model again.
            self.was_split = split;
            self.camera.frame_home(a);
        }
        if std::mem::take(&mut self.panel.frame_requested) {
            self.camera.frame_home(a);
        }
        if std::mem::take(&mut self.panel.reset_requested) {
            self.camera.reset(a);
        }

        let weight = self.panel.weight_view.then_some(self.panel.weight_joint);
        self.overlay.clear();
        if self.panel.show_skeleton {
            skeleton::skeleton_lines(&self.markers, self.camera.scene_radius, weight, &mut self.overlay);
        }
        let size = (g.config.width, g.config.height);
        let items = &mut self.items;
        items.clear();
        let mode = self.mb_panel.scene;
        let character = character_bounds(&self.model, &self.playback, self.panel.instances);
        if mode.shows_character() {
            let opts = ModelOptions {
                dqs: self.panel.skinning != SkinningMode::Lbs,
                weight_joint: weight,
                ..ModelOptions::default()
            };
            let count = self.panel.instances.clamp(1, crowd::MAX_INSTANCES);
            let clip = self.playback.clip.filter(|_| count > 1);
            match clip.and_then(|c| crowd_for(&mut self.crowd, &self.model, c, count)) {
                Some(c) => {
                    // Every instance keeps its own phase and follows the timeline's speed and pause.
                    let step = if self.playback.playing { dt.min(0.1) * self.playback.speed } else { 0.0 };
                    c.step(step, 2, opts.dqs);
                    let transform = self.model.globals[c.mesh_node];
                    c.push(&g.renderer, items, &self.model.scene, transform, weight);
                }
                None => g.renderer.push_model(items, &self.model.scene, &self.model.globals, &opts),
            }
        }
        if mode.shows_metaballs() {
            let mb = &mut self.mb_panel;
            // Space pauses everything; the panel's checkbox pauses the blobs alone.
            if !mb.paused && self.playback.playing {
                mb.time += dt.min(0.1);
            }
            // Only a changed field is polygonized and uploaded again (a paused view costs nothing).
            let key = (mb.params.clone(), mb.time, mb.gpu);
            let changed = self.mb_last.as_ref() != Some(&key);
            let slice_stale = mb.show_slice && (changed || self.slice_at != Some(mb.slice_at));
            let field = (changed || slice_stale).then(|| mb.params.field(mb.time));
            let mesh = if mb.gpu {
                if let Some(field) = field.as_ref().filter(|_| changed) {
                    // The compute pipelines are made the first time the GPU path is chosen.
                    let mc = g.mc_gpu.get_or_insert_with(|| GpuMarchingCubes::new(&g.gpu.device));
                    mb.stats = mc.run_metaballs(&g.gpu, field, mb.params.resolution);
                    mb.stats_path = "gpu";
                    // The compute path may have grown its buffers.
                    g.renderer.store.set_indirect(
                        g.gpu_mesh,
                        mc.vertex_buffer(),
                        mc.index_buffer(),
                        mc.indirect_buffer(),
                    );
                }
                g.gpu_mesh
            } else {
                if let Some(field) = field.as_ref().filter(|_| changed) {
                    self.metaballs.update(field, mb.params.resolution);
                    mb.stats = self.metaballs.stats;
                    mb.stats_path = "cpu";
                    let m = &self.metaballs.mesh;
                    let (device, queue) = (&g.gpu.device, &g.gpu.queue);
                    g.renderer.store.write(device, queue, g.cpu_mesh, bytemuck::cast_slice(&m.vertices), &m.indices);
                }
                g.cpu_mesh
            };
            self.mb_last = Some(key);
            if let Some(field) = field.as_ref().filter(|_| slice_stale) {
                mc::slice::slice_field(field, mb.params.resolution.min(96), mb.slice_at, &mut self.slice);
                self.slice_at = Some(mb.slice_at);
            } else if !mb.show_slice {
                // Hidden: cut it again when it is shown.
                self.slice_at = None;
            }
            items.items.push(DrawItem {
                mesh,
                transform: view::metaball_transform(mode, &character),
                material: Material {
                    base_color: crate::render::METABALL_COLOR,
                    flat: mb.flat,
                    wireframe: mb.wireframe,
                    ..Material::default()
                },
                skin: None,
                instances: None,
            });
        }
        if self.panel.show_grid {
            g.renderer.push_grid(items);
        }
        g.renderer.push_overlay(&g.gpu, items, &self.overlay);
        let input = items.input(&self.camera, Some(self.view_rect), self.panel.skinning);
        g.renderer.prepare(&g.gpu, &input, size);
        let mut encoder =
            g.gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("window frame") });
        g.renderer.render(&mut encoder, &view);

        let extra = egui_pass::paint(
            &g.gpu,
            &mut g.egui_renderer,
            &mut encoder,
            &view,
            size,
            &self.egui_ctx,
            (out.shapes, &out.textures_delta, out.pixels_per_point),
        );
        g.gpu.queue.submit(extra.into_iter().chain([encoder.finish()]));
        for id in &out.textures_delta.free {
            g.egui_renderer.free_texture(id);
        }
        g.window.pre_present_notify();
        g.gpu.queue.present(frame);
        self.frames += 1;
        if self.frames == 1 {
            eprintln!("sinew: first frame presented");
        }
    }
}

impl App {
    fn clip_duration(&self) -> f32 {
        self.playback.clip.and_then(|c| self.model.scene.clips.get(c)).map_or(0.0, |c| c.duration)
    }

    /// Aspect of one view (half the 3D area in Split).
    fn view_aspect(&self) -> f32 {
        let r = split_rects(self.view_rect, self.panel.skinning)[0];
        r[2].max(1.0) / r[3].max(1.0)
    }

    /// Mouse position relative to the view it is over (the first one if none), and its size.
    fn view_mouse(&self) -> (Vec2, Vec2) {
        let rects = split_rects(self.view_rect, self.panel.skinning);
        let [x, y, w, h] = rects.iter().copied().find(|r| contains(*r, self.mouse)).unwrap_or(rects[0]);
        (self.mouse - Vec2::new(x, y), Vec2::new(w, h))
    }
}

/// The view rectangles (pixels) for a mode: the whole 3D area, or its two halves in Split
/// (the renderer splits the same way).
fn split_rects(r: [f32; 4], mode: SkinningMode) -> Vec<[f32; 4]> {
    let [x, y, w, h] = r;
    if mode == SkinningMode::Split {
        let hw = (w * 0.5).floor().max(1.0);
        vec![[x, y, hw, h], [x + hw, y, w - hw, h]]
    } else {
        vec![r]
    }
}

fn contains([x, y, w, h]: [f32; 4], p: Vec2) -> bool {
    p.x >= x && p.y >= y && p.x < x + w && p.y < y + h
}

/// An egui rectangle (points) in pixels as (x, y, w, h).
fn rect_px(r: egui::Rect, ppp: f32) -> [f32; 4] {
    [r.min.x * ppp, r.min.y * ppp, r.width() * ppp, r.height() * ppp]
}

fn aspect(config: &wgpu::SurfaceConfiguration) -> f32 {
    config.width.max(1) as f32 / config.height.max(1) as f32
}

impl ApplicationHandler for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.gfx.is_some() {
            return;
        }
        match self.create_gfx(event_loop) {
            Ok(g) => {
                g.window.request_redraw();
                self.gfx = Some(g);
            }
            Err(e) => {
                self.error = Some(e);
                event_loop.exit();
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        let Some(g) = &mut self.gfx else { return };
        let response = g.egui_state.on_window_event(&g.window, &event);
        let egui_pointer = self.egui_ctx.egui_wants_pointer_input() || self.egui_ctx.is_pointer_over_egui();
        let egui_keys = self.egui_ctx.egui_wants_keyboard_input();
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => {
                // Size 0 means minimized: keep the old configuration and skip drawing.
                if size.width > 0 && size.height > 0 {
                    g.config.width = size.width;
                    g.config.height = size.height;
                    g.surface.configure(&g.gpu.device, &g.config);
                }
                g.window.request_redraw();
            }
            WindowEvent::CursorMoved { position, .. } => {
                self.mouse = Vec2::new(position.x as f32, position.y as f32);
                if self.camera.is_dragging() {
                    let (m, vp) = self.view_mouse();
                    self.camera.drag_to(m, vp);
                }
            }
            WindowEvent::MouseInput { state, button, .. } => match state {
                // Only a press inside the 3D view starts a drag: one on a panel's empty
                // background is not egui's (it consumes nothing) but must not turn the model.
                ElementState::Pressed
                    if !egui_pointer && !response.consumed && contains(self.view_rect, self.mouse) =>
                {
                    let kind = match button {
                        MouseButton::Left => Some(DragKind::Rotate),
                        MouseButton::Right | MouseButton::Middle => Some(DragKind::Pan),
                        _ => None,
                    };
                    if let Some(k) = kind {
                        let (m, _) = self.view_mouse();
                        self.camera.begin_drag(k, m);
                    }
                    if button == MouseButton::Left {
                        self.press = Some(self.mouse);
                    }
                }
                ElementState::Released => {
                    if self.log_state && self.camera.is_dragging() {
                        let q = self.camera.rotation;
                        eprintln!("sinew: camera rotation {} {} {} {}", q.x, q.y, q.z, q.w);
                    }
                    self.camera.end_drag();
                    // A click (not a drag) near a joint picks it for the weight view.
                    let clicked = self.press.take().is_some_and(|p| p.distance(self.mouse) < 4.0);
                    if clicked
                        && button == MouseButton::Left
                        && self.panel.weight_view
                        && let Some(i) = self.hovered
                    {
                        self.panel.weight_joint = (self.markers[i].skin, self.markers[i].joint);
                    }
                }
                _ => {}
            },
            WindowEvent::MouseWheel { delta, .. } if !egui_pointer => {
                let steps = match delta {
                    MouseScrollDelta::LineDelta(_, y) => y,
                    MouseScrollDelta::PixelDelta(p) => p.y as f32 / 40.0,
                };
                self.camera.zoom(steps);
            }
            WindowEvent::KeyboardInput { event, .. } if event.state == ElementState::Pressed && !egui_keys => {
                let a = self.view_aspect();
                match event.logical_key.as_ref() {
                    Key::Character(c) if c.eq_ignore_ascii_case("f") => self.camera.frame_home(a),
                    Key::Character(c) if c.eq_ignore_ascii_case("r") => self.camera.reset(a),
                    Key::Named(NamedKey::Escape) => event_loop.exit(),
                    Key::Character("1") => self.panel.skinning = SkinningMode::Lbs,
                    Key::Character("2") => self.panel.skinning = SkinningMode::Dqs,
                    Key::Character("3") => self.panel.skinning = SkinningMode::Split,
                    Key::Character(c) if c.eq_ignore_ascii_case("b") => self.panel.show_skeleton ^= true,
                    Key::Character(c) if c.eq_ignore_ascii_case("w") => self.panel.weight_view ^= true,
                    Key::Character(c) if c.eq_ignore_ascii_case("m") => {
                        // Character → metaballs → both.
                        let all = SceneMode::ALL;
                        let i = all.iter().position(|&m| m == self.mb_panel.scene).unwrap_or(0);
                        self.mb_panel.scene = all[(i + 1) % all.len()];
                    }
                    Key::Named(NamedKey::Space) => {
                        let d = self.clip_duration();
                        self.playback.toggle(d);
                        if self.log_state && !self.playback.playing {
                            let clip = self.playback.clip.map_or(-1, |c| c as i64);
                            eprintln!("sinew: paused clip {clip} time {:?}", self.playback.time);
                        }
                    }
                    Key::Named(NamedKey::ArrowLeft) => {
                        let d = self.clip_duration();
                        self.playback.step(-1, d);
                    }
                    Key::Named(NamedKey::ArrowRight) => {
                        let d = self.clip_duration();
                        self.playback.step(1, d);
                    }
                    _ => {}
                }
            }
            WindowEvent::DroppedFile(path) => self.open(path),
            WindowEvent::RedrawRequested => self.draw(),
            _ => {}
        }
    }

    fn about_to_wait(&mut self, _event_loop: &ActiveEventLoop) {
        // Continuous redraw: the model animates and the frame time is live.
        if let Some(g) = &self.gfx {
            g.window.request_redraw();
        }
    }
}
