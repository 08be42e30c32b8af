//! winit glue: window, surface, input → camera, egui, and drawing with the [`Renderer`].
//! Only wiring lives here; state changes go through the camera, the model and the panels.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use glam::{Vec2, Vec3};
use winit::application::ApplicationHandler;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::window::{Window, WindowId};

use crate::camera::{Camera, DragKind};
use crate::controls::{self, Action};
use crate::crowd::{self, Crowd};
use crate::loader::{LoadKind, Loaded, Loader};

/// A finished load: the model and its rig check, or why it was refused.
type LoadResult = Result<(Model, Vec<crate::check::Finding>), crate::scene::ImportError>;
use crate::instance::Instance;
use crate::mc::{self, Metaballs};
use crate::model::Model;
use crate::playback::Playback;
use crate::render::mc_gpu::GpuMarchingCubes;
use crate::render::timing::{GpuTimer, Stages};
use crate::render::{
    DrawItem, FrameItems, Gpu, LineVertex, Material, MeshId, ModelOptions, Renderer, VertexFormat, egui_pass, gpu,
};
use crate::settings::Settings;
use crate::skeleton::{self, JointMarker};
use crate::ui::{self, ClipInfo, MetaballPanel, PanelState};
use crate::view::{self, SceneMode, SkinningMode};
use crate::watch::FileWatch;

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
    /// GPU timestamps of the scene pass (0) and the egui pass (1), while frames are logged.
    gpu_timer: Option<GpuTimer>,
    /// The 3D view's own target, when the surface can be copied into.
    view_target: Option<ViewTarget>,
}

/// A colour texture the size of the 3D view: the scene pass (and its MSAA targets) cover only
/// the view, not the panels around it, and the result is copied into the surface. On a
/// software rasterizer clearing and resolving the panels' share of a 4× target cost more than
/// the copy. `SINEW_VIEW_IN_WINDOW=1` draws into the surface directly (to measure).
struct ViewTarget {
    texture: wgpu::Texture,
    /// Through the renderer's (sRGB) format.
    view: wgpu::TextureView,
    size: (u32, u32),
}

struct App {
    /// The shared asset, and the one character the timeline drives (a crowd has its own).
    model: Model,
    instance: Instance,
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
    /// The selected rig-check finding's vertices this frame (world) and their dots.
    highlight_points: Vec<Vec3>,
    highlight_dots: Vec<LineVertex>,
    /// The Rig check rectangles last logged (SINEW_LOG_WIDGETS=1), and the highlight's size.
    logged_rig_rects: Vec<(Option<usize>, egui::Rect)>,
    logged_highlight: usize,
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
    /// When the next frame is due: now while something moves (playback, blobs, a fade, an
    /// egui animation), at egui's requested time, or never until an event comes.
    next_frame: Option<Instant>,
    /// Something the panels show changed after they were laid out: one more frame.
    refresh: bool,
    /// `P` was pressed: save the next frame's 3D view.
    screenshot: bool,
    /// Shift is held: rotation drags turn about one screen axis.
    shift: bool,
    /// The open file, polled for changes while the panel's "watch" is on.
    watch: Option<FileWatch>,
    /// What is remembered between runs, and where (None: no config folder).
    settings: Settings,
    settings_path: Option<PathBuf>,
    curves: ui::curves::CurvesView,
    import: crate::scene::ImportOptions,
    /// Opens and reloads run here, off the event loop.
    loader: Loader,
    /// The start-up model's rig check, until it arrives.
    first_check: Option<std::sync::mpsc::Receiver<Vec<crate::check::Finding>>>,
    /// `frames` when the running load started (the log says how many frames the load let by).
    frames_at_load: u64,
    /// Whether the help overlay was shown last frame (its rows are logged when it opens).
    help_logged: bool,
    /// sinew's own "Open file" window (where the native dialog is unavailable), and the
    /// native dialog's answer while it is up.
    open_dialog: ui::open::OpenDialog,
    native_pick: Option<std::sync::mpsc::Receiver<crate::file_dialog::Pick>>,
    /// Whether the open dialog's opening was logged, and the widget rectangles last logged.
    open_logged: bool,
    open_rects_logged: Vec<(String, egui::Rect)>,
    /// The left panel's widget rectangles as last logged.
    panel_widgets_logged: Vec<(String, egui::Rect)>,
    /// The window has keyboard focus (winit said so); until then the viewer takes it itself
    /// a few times after its first frames (no window manager hands it over).
    focused: bool,
    focus_tries: u32,
    /// Per-stage frame times, logged as medians every 60 frames (SINEW_LOG_FRAMES=1 or
    /// SINEW_LOG_WIDGETS=1).
    log_frames: bool,
    stages: Stages,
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

/// Whether any skinned primitive carries a per-vertex DQS share map (`_DQS_BLEND`).
fn has_dqs_map(model: &Model) -> bool {
    model.scene.meshes.iter().flat_map(|m| &m.primitives).any(|p| p.is_skinned() && !p.dqs_blend.is_empty())
}

/// The names of the first morphed mesh's targets (`extras.targetNames`, else "target k").
fn morph_names(model: &Model) -> Vec<String> {
    let Some(mesh) = model.scene.meshes.iter().find(|m| m.target_count() > 0) else { return Vec::new() };
    (0..mesh.target_count())
        .map(|t| mesh.target_names.get(t).cloned().unwrap_or_else(|| format!("target {t}")))
        .collect()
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
    /// What the 3D view shows first (None: as the settings remember).
    pub scene: Option<SceneMode>,
    /// Ignore the saved settings (`--reset-settings`).
    pub reset_settings: bool,
    /// Reload the file when it changes on disk (`--watch`).
    pub watch: bool,
    /// What opened and reloaded files may read.
    pub import: crate::scene::ImportOptions,
    /// Copies of the character (the Crowd slider's start value; 0 counts as 1).
    pub instances: usize,
    /// MSAA samples per pixel (`--msaa N`; None: as the settings remember).
    pub msaa: Option<u32>,
}

/// Opens the viewer on `model` and runs until the window closes.
pub fn run(model: Model, options: ViewerOptions) -> Result<(), String> {
    let event_loop = EventLoop::new().map_err(|e| format!("cannot open a window: {e}"))?;
    let mut panel = PanelState::new(model.scene.summary(), joint_list(&model));
    // The first model's rig check runs beside the window opening, not before it.
    let first_check = {
        let (tx, rx) = std::sync::mpsc::channel();
        let scene = model.scene.clone();
        std::thread::spawn(move || {
            let _ = tx.send(crate::check::check(&scene, crate::check::Options::default()));
        });
        Some(rx)
    };
    panel.instances = options.instances.clamp(1, crowd::MAX_INSTANCES);
    let log_frames = std::env::var_os("SINEW_LOG_FRAMES").is_some() || std::env::var_os("SINEW_LOG_WIDGETS").is_some();
    let mut app = App {
        camera: Camera::framing(
            &model.bounds,
            1280.0 / 800.0,
            crate::camera::DEFAULT_YAW_DEG,
            crate::camera::DEFAULT_PITCH_DEG,
        ),
        playback: Playback::for_clip_count(model.scene.clips.len()),
        clip_infos: model.scene.clips.iter().map(ClipInfo::new).collect(),
        instance: model.instance(),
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
        highlight_points: Vec::new(),
        highlight_dots: Vec::new(),
        logged_rig_rects: Vec::new(),
        logged_highlight: 0,
        press: None,
        was_split: false,
        metaballs: Metaballs::default(),
        mb_panel: MetaballPanel { scene: options.scene.unwrap_or_default(), ..MetaballPanel::default() },
        slice: mc::slice::Slice::default(),
        framed_mode: options.scene.unwrap_or_default(),
        framed_instances: 1,
        crowd: None,
        items: FrameItems::default(),
        log_widgets: std::env::var_os("SINEW_LOG_WIDGETS").is_some(),
        log_state: std::env::var_os("SINEW_LOG_WIDGETS").is_some(),
        mb_last: None,
        slice_at: None,
        next_frame: Some(Instant::now()),
        refresh: false,
        screenshot: false,
        shift: false,
        watch: None,
        import: options.import,
        loader: Loader::default(),
        first_check,
        frames_at_load: 0,
        settings: Settings::default(),
        settings_path: crate::settings::path(),
        curves: ui::curves::CurvesView::default(),
        help_logged: false,
        open_dialog: ui::open::OpenDialog::default(),
        native_pick: None,
        open_logged: false,
        open_rects_logged: Vec::new(),
        panel_widgets_logged: Vec::new(),
        focused: false,
        focus_tries: 0,
        log_frames,
        stages: if log_frames { Stages::recording() } else { Stages::default() },
    };
    app.panel.morph_names = morph_names(&app.model);
    app.panel.has_dqs_map = has_dqs_map(&app.model);
    app.panel.morph_weights = vec![0.0; app.panel.morph_names.len()];
    app.apply_settings(&options);
    app.panel.can_watch = app.model.path.is_some();
    app.sync_watch();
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
        // Keys work at once, without a click into the window first.
        window.focus_window();
        let window = Arc::new(window);
        let instance = gpu::instance();
        let surface = instance.create_surface(window.clone()).map_err(|e| format!("cannot create surface: {e}"))?;
        let gpu = Gpu::new(instance, Some(&surface)).map_err(|e| e.to_string())?;
        // A GPU validation error must not take the viewer down with the user's session; it is
        // logged (tests render headless, where the default handler still panics).
        gpu.device.on_uncaptured_error(Arc::new(|e| log::error!("GPU error: {e}")));
        let caps = surface.get_capabilities(&gpu.adapter);
        // The 3D pass shades in linear space and writes through an sRGB view; egui paints in
        // gamma space, as it is designed to, straight into the plain (non-sRGB) surface. That also
        // spares a software rasterizer the sRGB decode and encode of every blended egui pixel,
        // which doubled the egui pass on lavapipe (see the README's frame-time table).
        let scene_format = caps.formats.iter().copied().find(|f| f.is_srgb()).unwrap_or(caps.formats[0]);
        let plain = scene_format.remove_srgb_suffix();
        // SINEW_SURFACE_SRGB=1 keeps the sRGB surface for egui too (to measure the difference).
        let srgb_surface = std::env::var_os("SINEW_SURFACE_SRGB").is_some();
        let (format, view_formats) = if plain != scene_format && caps.formats.contains(&plain) && !srgb_surface {
            (plain, vec![scene_format])
        } else {
            (scene_format, vec![])
        };
        let size = window.inner_size();
        let config = wgpu::SurfaceConfiguration {
            // COPY_SRC where offered, so `P` can read the 3D view back.
            // COPY_DST where offered, so the 3D view can be drawn in a target of its own size
            // and copied in (see `ViewTarget`).
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                | (caps.usages & (wgpu::TextureUsages::COPY_SRC | wgpu::TextureUsages::COPY_DST)),
            format,
            width: size.width.max(1),
            height: size.height.max(1),
            present_mode: wgpu::PresentMode::AutoVsync,
            desired_maximum_frame_latency: 2,
            alpha_mode: caps.alpha_modes[0],
            view_formats,
            color_space: Default::default(),
        };
        surface.configure(&gpu.device, &config);
        self.panel.msaa_options = gpu.sample_counts(format);
        if !self.panel.msaa_options.contains(&self.panel.msaa) {
            let n = gpu.sample_count_for(format, self.panel.msaa);
            eprintln!("sinew: {}x MSAA is not offered by {}; using {n}x", self.panel.msaa, gpu.adapter_name());
            self.panel.msaa = n;
        }
        let mut renderer = Renderer::with_msaa(&gpu, scene_format, self.panel.msaa);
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
        let gpu_timer = if self.log_frames { GpuTimer::new(&gpu, 2) } else { None };
        self.mb_panel.gpu_available = true;
        self.mb_panel.wireframe_available = renderer.has_wireframe();
        self.camera.set_home(&self.model.bounds, aspect(&config));
        eprintln!(
            "sinew: window open on {} ({}x{}, {}x MSAA, {:?}, surface {:?}, 3D view {:?}; MSAA offered: {:?})",
            gpu.adapter_name(),
            config.width,
            config.height,
            renderer.sample_count(),
            config.present_mode,
            config.format,
            renderer.color_format(),
            self.panel.msaa_options
        );
        Ok(Gfx {
            window,
            surface,
            config,
            gpu,
            renderer,
            egui_state,
            egui_renderer,
            cpu_mesh,
            gpu_mesh,
            mc_gpu,
            gpu_timer,
            view_target: None,
        })
    }

    /// Loads the remembered settings (unless reset) and applies them under what the command
    /// line asked for.
    fn apply_settings(&mut self, options: &ViewerOptions) {
        if let Some(file) = self.settings_path.as_deref().filter(|_| !options.reset_settings) {
            let (settings, warning) = Settings::load(file);
            if let Some(w) = warning {
                eprintln!("sinew: {w}");
                self.panel.toast = Some((w, Instant::now() + std::time::Duration::from_secs(8)));
            }
            self.settings = settings;
        }
        let s = &self.settings;
        self.panel.skinning = SkinningMode::parse(&s.skinning).unwrap_or_default();
        self.panel.show_grid = s.show_grid;
        self.panel.show_skeleton = s.show_skeleton;
        let scene = options.scene.unwrap_or_else(|| SceneMode::parse(&s.scene).unwrap_or_default());
        self.mb_panel.scene = scene;
        self.framed_mode = scene;
        self.panel.watch = options.watch || s.watch;
        self.panel.msaa = options.msaa.unwrap_or(s.msaa).max(1);
        if let Some(p) = self.model.path.clone() {
            self.settings.opened(&p);
        }
        self.panel.recent = self.settings.recent.clone();
        if self.log_state {
            eprintln!("sinew: model {}", self.model.scene.name);
            eprintln!(
                "sinew: settings skinning={} grid={} skeleton={} scene={} msaa={} recent={}",
                self.panel.skinning.label(),
                self.panel.show_grid,
                self.panel.show_skeleton,
                scene.label(),
                self.panel.msaa,
                self.panel.recent.len()
            );
        }
    }

    /// Remakes the curves view's data when its clip, node or blend changed.
    fn refresh_curves(&mut self) {
        let v = &mut self.curves;
        let Some(clip) = self.playback.clip.filter(|_| v.open) else { return };
        let scene = &self.model.scene;
        let Some(c) = scene.clips.get(clip) else { return };
        if v.nodes_for != Some(clip) {
            let mut nodes: Vec<usize> =
                c.tracks.iter().filter(|t| t.property != crate::anim::Property::Weights).map(|t| t.node).collect();
            nodes.sort_unstable();
            nodes.dedup();
            v.nodes = nodes.iter().map(|&n| (n, scene.nodes[n].name.clone())).collect();
            v.nodes_for = Some(clip);
        }
        if v.node.is_none_or(|n| !v.nodes.iter().any(|(m, _)| *m == n)) {
            v.node = v.nodes.first().map(|(n, _)| *n);
        }
        let Some(node) = v.node else { return };
        let key = (clip, node, self.playback.blend);
        if v.made_for != Some(key) {
            v.channels = ui::curves::curves_for(c, node, scene.nodes[node].rest, self.playback.blend);
            v.made_for = Some(key);
        }
    }

    /// Writes what should be remembered (at exit).
    fn save_settings(&mut self) {
        let Some(file) = self.settings_path.clone() else { return };
        let s = &mut self.settings;
        s.skinning = self.panel.skinning.label().to_ascii_lowercase();
        s.show_grid = self.panel.show_grid;
        s.show_skeleton = self.panel.show_skeleton;
        s.scene = self.mb_panel.scene.label().into();
        s.watch = self.panel.watch;
        s.msaa = self.panel.msaa;
        match s.save(&file) {
            Ok(()) => eprintln!("sinew: settings saved to {}", file.display()),
            Err(e) => eprintln!("sinew: cannot save settings: {e}"),
        }
    }

    /// Starts or stops polling the open file as the panel's "watch" says.
    fn sync_watch(&mut self) {
        let path = self.model.path.clone().filter(|_| self.panel.watch);
        if self.watch.as_ref().map(|w| &w.path) != path.as_ref() {
            self.watch = path.map(FileWatch::new);
        }
    }

    /// `--watch`: the file changed on disk. Reload it keeping the camera, clip, time and
    /// skinning mode; a refused reload shows the banner and keeps the last good model.
    fn reload(&mut self) {
        let Some(path) = self.model.path.clone() else { return };
        self.start_load(path, LoadKind::Reload);
    }

    /// Loads on the worker thread; [`App::finish_load`] puts the result on screen.
    fn start_load(&mut self, path: PathBuf, kind: LoadKind) {
        eprintln!("sinew: loading {}", path.display());
        self.frames_at_load = self.frames;
        self.loader.start(path, kind, self.import);
    }

    /// A load finished: open or reload with its model, or show why it was refused.
    fn finish_load(&mut self, loaded: Loaded) {
        let drawn = self.frames - self.frames_at_load;
        eprintln!(
            "sinew: load of {} took {:.2} s; {drawn} frames drawn meanwhile",
            loaded.path.display(),
            loaded.seconds
        );
        match loaded.kind {
            LoadKind::Open => self.opened(loaded.path, loaded.result),
            LoadKind::Reload => self.reloaded(loaded.path, loaded.result),
        }
    }

    fn reloaded(&mut self, path: PathBuf, result: LoadResult) {
        match result {
            Ok((model, findings)) => {
                let mut playback = self.playback.clone();
                let clips = model.scene.clips.len();
                playback.clip = playback.clip.filter(|&c| c < clips).or((clips > 0).then_some(0));
                if let Some(d) = playback.clip.map(|c| model.scene.clips[c].duration) {
                    playback.time = playback.time.clamp(0.0, d);
                }
                playback.crossfade = None;
                playback.layers.retain(|&(c, _)| c < clips);
                self.install(model, findings);
                self.playback = playback;
                eprintln!("sinew: reloaded {}", path.display());
            }
            Err(e) => {
                eprintln!("sinew: refused reload of {}: {e}", path.display());
                self.panel.banner = Some(format!("{}: {e}", path.display()));
            }
        }
        self.refresh = true;
    }

    /// Puts `model` on screen in place of the current one (the camera is left alone).
    fn install(&mut self, model: Model, findings: Vec<crate::check::Finding>) {
        self.instance = model.instance();
        self.model = model;
        self.panel.morph_names = morph_names(&self.model);
        self.panel.has_dqs_map = has_dqs_map(&self.model);
        self.panel.morph_weights = vec![0.0; self.panel.morph_names.len()];
        self.clip_infos = self.model.scene.clips.iter().map(ClipInfo::new).collect();
        self.panel.summary = self.model.scene.summary();
        self.panel.joints = joint_list(&self.model);
        self.panel.weight_joint = (0, 0);
        self.panel.rig_findings = findings;
        self.panel.rig_selected = None;
        // The start-up model's check, if still running, no longer applies.
        self.first_check = None;
        // A new scene: the curves view lists and samples it afresh.
        (self.curves.nodes_for, self.curves.made_for) = (None, None);
        self.panel.banner = None;
        self.panel.can_watch = self.model.path.is_some();
        if let Some(g) = &mut self.gfx {
            g.renderer.set_scene(&g.gpu, &self.model.scene, &self.model.bounds);
            g.window.set_title(&format!("sinew — {}", self.model.scene.name));
        }
        self.sync_watch();
    }

    /// Loads `path` in the background; on failure the current model stays and the banner
    /// explains why.
    fn open(&mut self, path: PathBuf) {
        self.start_load(path, LoadKind::Open);
    }

    /// The folder a file dialog starts in: the open file's, else the current one.
    fn dialog_folder(&self) -> PathBuf {
        let cwd = std::env::current_dir().unwrap_or_else(|_| PathBuf::from("/"));
        let folder = self.model.path.as_deref().and_then(|p| p.parent()).map(std::path::Path::to_path_buf);
        match folder {
            Some(f) if f.as_os_str().is_empty() => cwd,
            Some(f) => cwd.join(f),
            None => cwd,
        }
    }

    /// `O`, Ctrl+O or "Open…": the native dialog on its own thread (the answer is polled in
    /// `about_to_wait`), or sinew's own window where there is none.
    fn request_open(&mut self) {
        if self.native_pick.is_some() || self.open_dialog.open {
            return;
        }
        self.native_pick = Some(crate::file_dialog::pick_model(Some(self.dialog_folder())));
        self.next_frame = Some(Instant::now());
    }

    /// The native dialog's answer, once it came.
    fn poll_native_pick(&mut self) {
        use crate::file_dialog::Pick;
        let Some(answer) = self.native_pick.as_ref().and_then(|rx| rx.try_recv().ok()) else { return };
        self.native_pick = None;
        match answer {
            Pick::Chosen(path) => self.open(path),
            Pick::Cancelled => eprintln!("sinew: open cancelled"),
            Pick::Unavailable(why) => {
                eprintln!("sinew: native file dialog unavailable: {why}");
                let folder = self.dialog_folder();
                self.open_dialog.show(folder, why);
                self.open_logged = false;
            }
        }
        self.next_frame = Some(Instant::now());
    }

    /// The panel's MSAA choice changed: a renderer with the new sample count, holding the
    /// same scene, grid and metaballs meshes.
    fn rebuild_renderer(&mut self) {
        let Some(g) = &mut self.gfx else { return };
        let mut r = Renderer::with_msaa(&g.gpu, g.renderer.color_format(), self.panel.msaa);
        r.set_scene(&g.gpu, &self.model.scene, &self.model.bounds);
        let bounds =
            view::view_bounds(self.framed_mode, &character_bounds(&self.model, &self.playback, self.panel.instances));
        r.set_grid(&g.gpu, &bounds);
        g.cpu_mesh = r.store.add_dynamic(VertexFormat::Plain);
        g.gpu_mesh = r.store.add_dynamic(VertexFormat::Plain);
        g.renderer = r;
        // The metaballs are polygonized and uploaded again into the new store.
        self.mb_last = None;
        self.crowd = None;
        self.panel.msaa = g.renderer.sample_count();
        eprintln!("sinew: MSAA {}x", self.panel.msaa);
    }

    fn opened(&mut self, path: PathBuf, result: LoadResult) {
        match result {
            Ok((model, findings)) => {
                self.install(model, findings);
                self.playback =
                    Playback { blend: self.playback.blend, ..Playback::for_clip_count(self.model.scene.clips.len()) };
                if let Some(g) = &mut self.gfx {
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
                self.settings.opened(&path);
                self.panel.recent = self.settings.recent.clone();
            }
            Err(e) => {
                eprintln!("sinew: refused {}: {e}", path.display());
                self.panel.banner = Some(format!("{}: {e}", path.display()));
            }
        }
    }

    fn draw(&mut self) {
        if self.gfx.as_ref().is_some_and(|g| g.renderer.sample_count() != self.panel.msaa) {
            self.rebuild_renderer();
        }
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
        // The arcball and the drag arc while rotating (Shoemake draws both), in pixels.
        let arcball = {
            let (m, vp) = self.view_mouse();
            let r = split_rects(self.view_rect, self.panel.skinning)
                .into_iter()
                .find(|r| contains(*r, self.mouse))
                .unwrap_or(split_rects(self.view_rect, self.panel.skinning)[0]);
            self.camera.drag_points(m, vp, self.shift).map(|(a, b)| (r, crate::camera::drag_arc(a, b, 24)))
        };
        self.refresh_curves();
        let Some(g) = &mut self.gfx else { return };
        if g.config.width == 0 || g.config.height == 0 {
            return;
        }
        self.panel.stats.add(dt);
        if self.log_state && self.frames > 0 && self.frames.is_multiple_of(60) {
            // For measurements under Xvfb: the smoothed frame time the panel shows.
            eprintln!("sinew: frame {} ms {:.1}", self.frames, self.panel.stats.frame_ms);
        }
        if self.log_frames {
            // Per-stage medians over the last 60 frames, and the GPU passes that arrived.
            if let Some(t) = &mut g.gpu_timer {
                for passes in t.collect(&g.gpu) {
                    self.stages.add("gpu_3d", passes[0]);
                    self.stages.add("gpu_egui", passes[1]);
                }
            }
            self.stages.add("interval", dt as f64 * 1000.0);
            if self.stages.len() >= 60 {
                let [_, _, vw, vh] = self.view_rect;
                eprintln!(
                    "sinew: stages {}x{} view {vw}x{vh} msaa {} ms {}",
                    g.config.width,
                    g.config.height,
                    g.renderer.sample_count(),
                    self.stages.line()
                );
                self.stages.clear();
            }
        }
        let mut lap = Instant::now();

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
        // The 3D pass draws through the sRGB view, egui into the surface's own format.
        let view = frame.texture.create_view(&wgpu::TextureViewDescriptor {
            format: Some(g.renderer.color_format()),
            ..Default::default()
        });
        let ui_view = frame.texture.create_view(&wgpu::TextureViewDescriptor::default());
        self.stages.lap("acquire", &mut lap);

        // Pose and joints first: the panels show them and picking needs them.
        if self.playback.crossfade.is_some() || !self.playback.layers.is_empty() {
            let durations: Vec<f32> = self.model.scene.clips.iter().map(|c| c.duration).collect();
            let layers = self.playback.frame_layers(&durations);
            self.instance.pose_layers(&self.model.scene, &layers, self.playback.blend);
        } else {
            self.instance.pose_at(&self.model.scene, self.playback.clip, self.playback.time, self.playback.blend);
        }
        // The morph sliders: while set by hand they are the weights of every morphed node,
        // otherwise they show the pose's.
        if let Some(first) = self.instance.morph.iter().position(|w| !w.is_empty()) {
            if self.panel.morph_override {
                let wanted = self.panel.morph_weights.clone();
                for w in self.instance.morph.iter_mut().filter(|w| !w.is_empty()) {
                    w.iter_mut().zip(&wanted).for_each(|(w, v)| *w = *v);
                }
            } else {
                self.panel.morph_weights.clone_from(&self.instance.morph[first]);
            }
        }
        if self.panel.show_skeleton || self.panel.weight_view {
            skeleton::joint_markers(&self.model.scene, &self.instance.globals, &mut self.markers);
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

        self.stages.lap("pose", &mut lap);
        // egui next, so its buttons act on this frame.
        let raw = g.egui_state.take_egui_input(&g.window);
        let panel = &mut self.panel;
        let (clips, playback) = (&self.clip_infos, &mut self.playback);
        let hovered = self.hovered.map(|i| self.model.scene.nodes[self.markers[i].node].name.as_str());
        let mouse = self.mouse;
        let mut ui_free = egui::Rect::NOTHING;
        let mut help = None;
        let (mb_panel, slice) = (&mut self.mb_panel, &self.slice);
        let curves = &mut self.curves;
        let open_dialog = &mut self.open_dialog;
        let mut open_chosen = None;
        let out = self.egui_ctx.run_ui(raw, |ui| {
            ui::info_panel(ui, panel);
            // A rig-check finding clicked: show its worst pose, paused.
            if let Some((c, t)) = panel.seek_requested.take()
                && c < clips.len()
            {
                playback.clip = Some(c);
                playback.time = t;
                playback.playing = false;
                playback.crossfade = None;
            }
            ui::timeline_panel(ui, clips, playback, &mut curves.open);
            let duration = playback.clip.and_then(|c| clips.get(c)).map_or(0.0, |c| c.duration);
            ui::curves::curves_bottom(ui, curves, playback.time, duration);
            ui::metaballs_panel(ui, mb_panel, slice);
            ui_free = ui.available_rect_before_wrap();
            help = ui::help::help_overlay(ui.ctx(), &mut panel.show_help);
            open_chosen = ui::open::open_window(ui.ctx(), open_dialog);
            if let Some(([x, y, w, h], arc)) = &arcball {
                let ppp = ui.ctx().pixels_per_point();
                let (c, s) = (egui::pos2((x + w * 0.5) / ppp, (y + h * 0.5) / ppp), w.min(*h) * 0.5 / ppp);
                let painter = ui.painter();
                painter.circle_stroke(c, s, egui::Stroke::new(1.5, egui::Color32::from_white_alpha(90)));
                let pts: Vec<egui::Pos2> = arc.iter().map(|p| egui::pos2(c.x + p.x * s, c.y - p.y * s)).collect();
                painter.add(egui::Shape::line(pts, egui::Stroke::new(2.5, egui::Color32::from_rgb(255, 190, 60))));
            }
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
        self.stages.lap("egui_run", &mut lap);
        if let Some(path) = open_chosen {
            eprintln!("sinew: open dialog chose {}", path.display());
            self.panel.open_requested = Some(path);
            self.refresh = true;
        }
        if self.log_state && self.open_dialog.open {
            // For the window test: the dialog's reason, and where its field and files are each
            // time that changes (the window settles its size over its first frames).
            if !self.open_logged {
                self.open_logged = true;
                self.open_rects_logged.clear();
                eprintln!("sinew: open dialog shown: {}", self.open_dialog.why);
            }
            if self.open_dialog.widget_rects != self.open_rects_logged {
                self.open_rects_logged.clone_from(&self.open_dialog.widget_rects);
                for (name, r) in &self.open_dialog.widget_rects {
                    let [x, y, w, h] = rect_px(*r, out.pixels_per_point);
                    eprintln!("sinew: widget {name} {x:.0} {y:.0} {w:.0} {h:.0}");
                }
            }
        }
        if self.log_state && help.is_some() != self.help_logged {
            // For the window test: what the overlay lists, and where (pixels).
            self.help_logged = help.is_some();
            match &help {
                Some((rows, r)) => {
                    let [x, y, w, h] = rect_px(*r, out.pixels_per_point);
                    eprintln!("sinew: help shown {x:.0} {y:.0} {w:.0} {h:.0}");
                    for (keys, what) in rows {
                        eprintln!("sinew: help row {keys} | {what}");
                    }
                }
                None => eprintln!("sinew: help hidden"),
            }
        }
        let egui_delay =
            out.viewport_output.get(&egui::ViewportId::ROOT).map_or(std::time::Duration::MAX, |v| v.repaint_delay);
        if self.log_state && self.panel.widget_rects != self.panel_widgets_logged {
            // Physical pixels, for scripts/window_settings.sh (the MSAA buttons), each time
            // they move.
            self.panel_widgets_logged.clone_from(&self.panel.widget_rects);
            for (name, r) in &self.panel.widget_rects {
                let [x, y, w, h] = rect_px(*r, out.pixels_per_point);
                eprintln!("sinew: widget {name} {x:.0} {y:.0} {w:.0} {h:.0}");
            }
        }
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
        if self.log_state && self.panel.rig_rects != self.logged_rig_rects {
            // Physical pixels, for scripts/window_rig.sh.
            self.logged_rig_rects.clone_from(&self.panel.rig_rects);
            for (what, r) in &self.panel.rig_rects {
                let [x, y, w, h] = rect_px(*r, out.pixels_per_point);
                let name = what.map_or_else(|| "rig-header".to_string(), |i| format!("rig-finding-{i}"));
                eprintln!("sinew: widget {name} {x:.0} {y:.0} {w:.0} {h:.0}");
            }
        }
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
            skeleton::skeleton_solids(&self.markers, self.camera.scene_radius, weight, &mut self.overlay);
        }
        let size = (g.config.width, g.config.height);
        let items = &mut self.items;
        items.clear();
        items.dqs_blend = self.panel.dqs_blend;
        items.ignore_dqs_maps = !self.panel.use_dqs_map;
        let mode = self.mb_panel.scene;
        let character = character_bounds(&self.model, &self.playback, self.panel.instances);
        if mode.shows_character() {
            let opts = ModelOptions { weight_joint: weight, ..ModelOptions::default() };
            let count = self.panel.instances.clamp(1, crowd::MAX_INSTANCES);
            let clip = self.playback.clip.filter(|_| count > 1);
            match clip.and_then(|c| crowd_for(&mut self.crowd, &self.model, c, count)) {
                Some(c) => {
                    // Every instance keeps its own phase and follows the timeline's speed and pause.
                    let step = if self.playback.playing { dt.min(0.1) * self.playback.speed } else { 0.0 };
                    c.step(step, 2, self.panel.skinning != SkinningMode::Lbs);
                    let transform = self.instance.globals[c.mesh_node];
                    c.push(&g.renderer, items, &self.model.scene, transform, weight);
                }
                None => g.renderer.push_model(items, &self.model.scene, &self.instance, &opts),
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
            // The panel showed the old stats and slice this frame: draw one more with the new.
            if changed || slice_stale {
                self.refresh = true;
            }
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
                morph: None,
                dqs_map: None,
            });
        }
        if self.panel.show_grid {
            g.renderer.push_grid(items);
        }
        g.renderer.push_overlay_solids(&g.gpu, items, &self.overlay);
        // The clicked finding's vertices, skinned at this frame's pose, over everything.
        let selected = self.panel.rig_selected.and_then(|i| self.panel.rig_findings.get(i));
        // (A crowd's copies each have their own pose: the highlight is for the single model.)
        let single = mode.shows_character() && self.panel.instances <= 1;
        match selected.and_then(|f| f.vertices.as_ref()).filter(|_| single) {
            Some(v) => {
                crate::highlight::points(
                    &self.model.scene,
                    &self.instance,
                    v,
                    self.panel.skinning,
                    self.panel.dqs_blend,
                    !self.panel.use_dqs_map,
                    &mut self.highlight_points,
                );
                let view_height = split_rects(self.view_rect, self.panel.skinning)[0][3];
                crate::highlight::dots(&self.highlight_points, &self.camera, view_height, &mut self.highlight_dots);
                g.renderer.push_highlight(&g.gpu, items, &self.highlight_dots);
            }
            None => self.highlight_points.clear(),
        }
        if self.log_state && self.highlight_points.len() != self.logged_highlight {
            self.logged_highlight = self.highlight_points.len();
            eprintln!("sinew: highlight {} vertices", self.logged_highlight);
        }
        self.stages.lap("palettes", &mut lap);
        // The 3D view in a target of its own size, copied into the surface, where the surface
        // can be copied into; else drawn into the surface's view rectangle.
        let [vx, vy, vw, vh] = self.view_rect.map(|v| v.round().max(0.0) as u32);
        let (vw, vh) = (vw.clamp(1, size.0 - vx.min(size.0 - 1)), vh.clamp(1, size.1 - vy.min(size.1 - 1)));
        let own_target = frame.texture.usage().contains(wgpu::TextureUsages::COPY_DST)
            && std::env::var_os("SINEW_VIEW_IN_WINDOW").is_none();
        if own_target && g.view_target.as_ref().is_none_or(|t| t.size != (vw, vh)) {
            let format = g.config.format;
            let texture = g.gpu.device.create_texture(&wgpu::TextureDescriptor {
                label: Some("3D view"),
                size: wgpu::Extent3d { width: vw, height: vh, depth_or_array_layers: 1 },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                view_formats: &[g.renderer.color_format()],
            });
            let view = texture.create_view(&wgpu::TextureViewDescriptor {
                format: Some(g.renderer.color_format()),
                ..Default::default()
            });
            g.view_target = Some(ViewTarget { texture, view, size: (vw, vh) });
        }
        let target = g.view_target.as_ref().filter(|_| own_target);
        let input = match target {
            Some(_) => items.input(&self.camera, None, self.panel.skinning),
            None => items.input(&self.camera, Some(self.view_rect), self.panel.skinning),
        };
        g.renderer.prepare(&g.gpu, &input, target.map_or(size, |t| t.size));
        self.stages.lap("upload", &mut lap);
        let mut encoder =
            g.gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("window frame") });
        let timed = g.gpu_timer.as_mut().is_some_and(GpuTimer::begin);
        let timer = g.gpu_timer.as_ref().filter(|_| timed);
        g.renderer.render_timed(&mut encoder, target.map_or(&view, |t| &t.view), timer.and_then(|t| t.writes(0)));
        if let Some(t) = target {
            encoder.copy_texture_to_texture(
                wgpu::TexelCopyTextureInfo {
                    texture: &t.texture,
                    mip_level: 0,
                    origin: wgpu::Origin3d::ZERO,
                    aspect: wgpu::TextureAspect::All,
                },
                wgpu::TexelCopyTextureInfo {
                    texture: &frame.texture,
                    mip_level: 0,
                    origin: wgpu::Origin3d { x: vx, y: vy, z: 0 },
                    aspect: wgpu::TextureAspect::All,
                },
                wgpu::Extent3d { width: vw, height: vh, depth_or_array_layers: 1 },
            );
        }
        self.stages.lap("encode_3d", &mut lap);

        let extra = egui_pass::paint(
            &g.gpu,
            &mut g.egui_renderer,
            &mut encoder,
            &ui_view,
            size,
            &self.egui_ctx,
            (out.shapes, &out.textures_delta, out.pixels_per_point),
            timer.and_then(|t| t.writes(1)),
        );
        if let Some(t) = timer {
            t.resolve(&mut encoder);
        }
        self.stages.lap("egui_paint", &mut lap);
        g.gpu.queue.submit(extra.into_iter().chain([encoder.finish()]));
        if let Some(t) = g.gpu_timer.as_mut().filter(|_| timed) {
            t.after_submit();
        }
        self.stages.lap("submit", &mut lap);
        if std::mem::take(&mut self.screenshot) {
            let note = match save_view(&g.gpu, &frame.texture, g.config.format, self.view_rect) {
                Ok(path) => format!("saved {}", path.display()),
                Err(e) => format!("screenshot failed: {e}"),
            };
            eprintln!("sinew: {note}");
            self.panel.toast = Some((note, now + std::time::Duration::from_secs(4)));
            self.refresh = true;
        }
        for id in &out.textures_delta.free {
            g.egui_renderer.free_texture(id);
        }
        g.window.pre_present_notify();
        g.gpu.queue.present(frame);
        self.stages.lap("present", &mut lap);
        self.stages.add("draw", (lap - now).as_secs_f64() * 1000.0);
        self.frames += 1;
        if !self.focused && self.focus_tries < 5 {
            // No window manager handed the window the keyboard: take it (X11), once it is
            // viewable; a few tries, as mapping may lag the first frames.
            self.focus_tries += 1;
            match crate::focus::take_keyboard_focus(&g.window) {
                Ok(true) => {
                    self.focused = true;
                    eprintln!("sinew: took the keyboard focus (X11 SetInputFocus)");
                }
                Ok(false) => self.focus_tries = u32::MAX,
                Err(e) => log::debug!("keyboard focus: {e}"),
            }
        }
        // Redraw only while something moves; otherwise wait for input (or egui's timer).
        let blobs = self.mb_panel.scene.shows_metaballs() && !self.mb_panel.paused;
        let moving = self.playback.playing && (self.playback.clip.is_some() || blobs);
        let refresh = std::mem::take(&mut self.refresh);
        self.next_frame = if moving || refresh || egui_delay.is_zero() || self.frames < 3 {
            Some(now)
        } else {
            now.checked_add(egui_delay)
        };
        if self.log_state {
            // The window tests wait on this: a frame is on screen, and whether (and when) the next comes.
            let next = self.next_frame.map_or("never".into(), |t| format!("{:.0}", (t - now).as_secs_f64() * 1e3));
            eprintln!("sinew: presented {} next {next}", self.frames);
        }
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

/// Copies the 3D view's rectangle of the frame just drawn into a PNG named by the local
/// date and time in the current folder.
fn save_view(
    gpu: &Gpu,
    texture: &wgpu::Texture,
    format: wgpu::TextureFormat,
    [x, y, w, h]: [f32; 4],
) -> Result<PathBuf, String> {
    if !texture.usage().contains(wgpu::TextureUsages::COPY_SRC) {
        return Err("this surface cannot be read back".into());
    }
    let (x, y, w, h) = (x as u32, y as u32, (w as u32).max(1), (h as u32).max(1));
    let encoder = gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("screenshot") });
    let mut img = crate::headless::read_texture_region(gpu, encoder, texture, [x, y], w, h);
    if matches!(format, wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb) {
        img.pixels_mut().for_each(|p| p.0.swap(0, 2));
    }
    img.pixels_mut().for_each(|p| p.0[3] = 255);
    let path = std::env::current_dir().map_err(|e| e.to_string())?.join(screenshot_name(std::time::SystemTime::now()));
    img.save(&path).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(path)
}

/// `sinew-YYYYMMDD-HHMMSS.png` in UTC (the civil date from days since 1970, Hinnant's method).
fn screenshot_name(t: std::time::SystemTime) -> String {
    let secs = t.duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_secs()) as i64;
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!("sinew-{y:04}{m:02}{d:02}-{:02}{:02}{:02}.png", rem / 3600, rem % 3600 / 60, rem % 60)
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
        if self.log_state
            && let Some(note) = controls::input_note(&event)
        {
            eprintln!("sinew: input {note}");
        }
        // Input, a resize or a dropped file can change the picture: draw the next frame.
        if !matches!(event, WindowEvent::RedrawRequested) {
            g.window.request_redraw();
        }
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
                    self.camera.drag_to_constrained(m, vp, self.shift);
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
                let Some(action) = controls::action_for(&event.logical_key) else { return };
                if self.log_state {
                    eprintln!("sinew: key action {action:?}");
                }
                let a = self.view_aspect();
                let d = self.clip_duration();
                match action {
                    Action::FrameModel => self.camera.frame_home(a),
                    Action::ResetView => self.camera.reset(a),
                    // Esc closes the open-file window first.
                    Action::Quit if self.open_dialog.open => self.open_dialog.open = false,
                    Action::Quit => event_loop.exit(),
                    Action::Open => self.request_open(),
                    Action::SkinningLbs => self.panel.skinning = SkinningMode::Lbs,
                    Action::SkinningDqs => self.panel.skinning = SkinningMode::Dqs,
                    Action::SkinningSplit => self.panel.skinning = SkinningMode::Split,
                    Action::SkinningBlend => self.panel.skinning = SkinningMode::Blend,
                    Action::Skeleton => self.panel.show_skeleton ^= true,
                    Action::WeightView => self.panel.weight_view ^= true,
                    Action::SceneMode => {
                        // Character → metaballs → both.
                        let all = SceneMode::ALL;
                        let i = all.iter().position(|&m| m == self.mb_panel.scene).unwrap_or(0);
                        self.mb_panel.scene = all[(i + 1) % all.len()];
                    }
                    Action::PlayPause => {
                        self.playback.toggle(d);
                        if self.log_state && !self.playback.playing {
                            let clip = self.playback.clip.map_or(-1, |c| c as i64);
                            eprintln!("sinew: paused clip {clip} time {:?}", self.playback.time);
                        }
                    }
                    Action::StepBack => self.playback.step(-1, d),
                    Action::StepForward => self.playback.step(1, d),
                    Action::Screenshot => self.screenshot = true,
                    Action::Curves => self.curves.open ^= true,
                    Action::Help => self.panel.show_help ^= true,
                }
            }
            WindowEvent::ModifiersChanged(m) => self.shift = m.state().shift_key(),
            WindowEvent::Focused(f) => self.focused |= f,
            WindowEvent::DroppedFile(path) => self.open(path),
            WindowEvent::RedrawRequested => self.draw(),
            _ => {}
        }
    }

    fn exiting(&mut self, _event_loop: &ActiveEventLoop) {
        self.save_settings();
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        if let Some(findings) = self.first_check.as_ref().and_then(|rx| rx.try_recv().ok()) {
            self.panel.rig_findings = findings;
            self.first_check = None;
            self.next_frame = Some(Instant::now());
        }
        if let Some(loaded) = self.loader.poll() {
            self.finish_load(loaded);
            self.next_frame = Some(Instant::now());
        }
        if std::mem::take(&mut self.panel.cancel_load) {
            self.loader.cancel();
            eprintln!("sinew: load cancelled");
        }
        self.panel.loading = self.loader.pending.as_ref().map(|p| {
            let name =
                p.path.file_name().map_or_else(|| p.path.display().to_string(), |n| n.to_string_lossy().into_owned());
            (name, p.since)
        });
        if self.loader.pending.is_some() {
            // The panel's load note ticks; the model keeps animating meanwhile.
            let soon = Instant::now() + std::time::Duration::from_millis(100);
            self.next_frame = Some(self.next_frame.map_or(soon, |t| t.min(soon)));
        }
        self.poll_native_pick();
        if std::mem::take(&mut self.panel.open_dialog_requested) {
            self.request_open();
        }
        if self.native_pick.is_some() {
            // Look for the dialog's answer a few times a second.
            let soon = Instant::now() + std::time::Duration::from_millis(100);
            self.next_frame = Some(self.next_frame.map_or(soon, |t| t.min(soon)));
        }
        if let Some(path) = self.panel.open_requested.take() {
            self.open(path);
            self.next_frame = Some(Instant::now());
        }
        self.sync_watch();
        if self.watch.as_mut().is_some_and(|w| w.poll(Instant::now())) {
            self.reload();
            self.next_frame = Some(Instant::now());
        }
        // A paused, untouched viewer sleeps: frames come only while something moves (and a
        // watched file is looked at a few times a second).
        let Some(g) = &self.gfx else { return };
        let next = match (self.next_frame, self.watch.as_ref().map(FileWatch::next_poll)) {
            (Some(f), Some(w)) => Some(f.min(w)),
            (f, w) => f.or(w),
        };
        match next {
            Some(t) if t <= Instant::now() => {
                g.window.request_redraw();
                event_loop.set_control_flow(ControlFlow::Wait);
            }
            Some(t) => event_loop.set_control_flow(ControlFlow::WaitUntil(t)),
            None => event_loop.set_control_flow(ControlFlow::Wait),
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn screenshot_names_carry_the_utc_date_and_time() {
        let t = std::time::UNIX_EPOCH + std::time::Duration::from_secs(1_765_670_400 + 3_723);
        assert_eq!(super::screenshot_name(t), "sinew-20251214-010203.png");
        assert_eq!(super::screenshot_name(std::time::UNIX_EPOCH), "sinew-19700101-000000.png");
    }
}
