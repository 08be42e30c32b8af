//! winit glue: the window, its events and its frames. A frame is a short pipeline of steps
//! over plain data (see [`crate::viewer`]): advance the timeline, pose the character, run the
//! panels, build the items, draw and present. Everything the person controls lives in
//! [`ViewerState`]; this module only routes events to it and wires the steps to the surface.

mod files;
mod gfx;
mod input;

use std::path::PathBuf;
use std::time::Instant;

use winit::application::ApplicationHandler;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::window::WindowId;

use crate::crowd;
use crate::loader::Loader;
use crate::model::Model;
use crate::settings::Settings;
use crate::ui::PanelState;
use crate::view::SceneMode;
use crate::viewer::items::{self, Scratch, Target};
use crate::viewer::log::WindowLog;
use crate::viewer::metaballs::MetaballsRun;
use crate::viewer::panels;
use crate::viewer::shown::{self, Shown};
use crate::viewer::state::{ViewerState, rect_px};
use crate::watch::FileWatch;

use gfx::{EguiPaint, Gfx};

struct App {
    state: ViewerState,
    shown: Shown,
    scratch: Scratch,
    mb: MetaballsRun,
    log: WindowLog,
    egui_ctx: egui::Context,
    gfx: Option<Gfx>,
    last_frame: Instant,
    frames: u64,
    error: Option<String>,
    /// When the next frame is due: now while something moves (playback, blobs, a fade, an
    /// egui animation), at egui's requested time, or never until an event comes.
    next_frame: Option<Instant>,
    /// Something the panels show changed after they were laid out: one more frame.
    refresh: bool,
    /// The open file, polled for changes while the panel's "watch" is on.
    watch: Option<FileWatch>,
    /// What is remembered between runs, and where (None: no config folder).
    settings: Settings,
    settings_path: Option<PathBuf>,
    import: crate::scene::ImportOptions,
    /// Opens and reloads run here, off the event loop.
    loader: Loader,
    /// The start-up model's rig check, until it arrives.
    first_check: Option<std::sync::mpsc::Receiver<Vec<crate::check::Finding>>>,
    /// `frames` when the running load started (the log says how many frames the load let by).
    frames_at_load: u64,
    /// The native dialog's answer while it is up.
    native_pick: Option<std::sync::mpsc::Receiver<crate::file_dialog::Pick>>,
    /// The Environment section's "Open…" dialog, while it is open.
    env_pick: Option<std::sync::mpsc::Receiver<crate::file_dialog::Pick>>,
    /// The window has keyboard focus (winit said so); until then the viewer takes it itself
    /// a few times after its first frames (no window manager hands it over).
    focused: bool,
    focus_tries: u32,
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
    /// Joints (nodes) whose motion trails show from the start (`--trail`).
    pub trail: Vec<usize>,
    /// Start with the foot lock on (`--foot-lock`; the panel's checkbox).
    pub foot_lock: bool,
}

/// Opens the viewer on `model` and runs until the window closes.
pub fn run(model: Model, options: ViewerOptions) -> Result<(), String> {
    let event_loop = EventLoop::new().map_err(|e| format!("cannot open a window: {e}"))?;
    let mut app = App::new(model, &options);
    app.apply_settings(&options);
    app.state.panel.can_watch = app.shown.model.path.is_some();
    app.state.panel.foot_lock |= options.foot_lock;
    app.sync_watch();
    event_loop.run_app(&mut app).map_err(|e| format!("event loop: {e}"))?;
    match app.error {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

impl App {
    fn new(model: Model, options: &ViewerOptions) -> Self {
        let mut panel = PanelState::new(model.scene.summary(), shown::joint_list(&model));
        shown::fill_panel(&mut panel, &model);
        panel.instances = options.instances.clamp(1, crowd::MAX_INSTANCES);
        panel.motion.trail_nodes.clone_from(&options.trail);
        // The first model's rig check runs beside the window opening, not before it.
        let (tx, rx) = std::sync::mpsc::channel();
        let scene = model.scene.clone();
        std::thread::spawn(move || {
            let _ = tx.send(crate::check::check(&scene, crate::check::Options::default()));
        });
        let scene_mode = options.scene.unwrap_or_default();
        let state = ViewerState::new(panel, &model.bounds, model.scene.clips.len(), scene_mode);
        Self {
            state,
            shown: Shown::new(model),
            scratch: Scratch::default(),
            mb: MetaballsRun::default(),
            log: WindowLog::from_env(),
            egui_ctx: egui::Context::default(),
            gfx: None,
            last_frame: Instant::now(),
            frames: 0,
            error: None,
            next_frame: Some(Instant::now()),
            refresh: false,
            watch: None,
            settings: Settings::default(),
            settings_path: crate::settings::path(),
            import: options.import,
            loader: Loader::default(),
            first_check: Some(rx),
            frames_at_load: 0,
            native_pick: None,
            env_pick: None,
            focused: false,
            focus_tries: 0,
        }
    }

    /// One frame: the pipeline's steps in order.
    fn draw(&mut self) {
        if self.gfx.as_ref().is_some_and(|g| g.renderer.sample_count() != self.state.panel.msaa) {
            self.rebuild_renderer();
        }
        let now = Instant::now();
        let dt = (now - self.last_frame).as_secs_f32();
        self.last_frame = now;
        shown::advance(&mut self.state, &self.shown, dt);
        let arcball = self.state.arcball();
        shown::refresh_curves(&mut self.state, &self.shown);
        let Some(g) = &mut self.gfx else { return };
        if g.config.width == 0 || g.config.height == 0 {
            return;
        }
        self.state.panel.stats.add(dt);
        self.log.frame_start(self.frames, &self.state, &g.gpu, g.gpu_timer.as_mut(), dt);
        self.log.stages_line((g.config.width, g.config.height), self.state.view_rect, g.renderer.sample_count());
        let mut lap = Instant::now();
        let Some(frame) = g.acquire() else { return };
        self.log.stages.lap("acquire", &mut lap);
        shown::pose(&mut self.state, &mut self.shown);
        self.log.stages.lap("pose", &mut lap);
        let raw = g.egui_state.take_egui_input(&g.window);
        let mut out = panels::run(&self.egui_ctx, raw, &mut self.state, &self.shown, &self.mb.slice, arcball);
        g.egui_state.handle_platform_output(&g.window, std::mem::take(&mut out.egui.platform_output));
        self.log.stages.lap("egui_run", &mut lap);
        self.refresh |= take_open_choice(&mut self.state, out.open_chosen.take());
        self.refresh |= gfx::sync_environment(g, &mut self.state.panel.env, &mut self.env_pick);
        self.log.panels(&self.state, &out);
        let egui_delay =
            out.egui.viewport_output.get(&egui::ViewportId::ROOT).map_or(std::time::Duration::MAX, |v| v.repaint_delay);
        let view_rect = view_rect_px(out.ui_free, out.egui.pixels_per_point, (g.config.width, g.config.height));
        self.log.view(self.state.view_rect, view_rect);
        self.state.view_rect = view_rect;
        if let Some(bounds) = shown::reframe(&mut self.state, &self.shown, self.frames == 0) {
            g.renderer.set_grid(&g.gpu, &bounds);
        }
        let target = Target { gpu: &g.gpu, renderer: &mut g.renderer, meshes: &mut g.meshes };
        self.refresh |= items::build(&mut self.state, &mut self.shown, &mut self.mb, &mut self.scratch, target, dt);
        self.log.highlight(self.scratch.highlight_points.len());
        if self.log.state {
            crate::viewer::ik::log(&mut self.shown.ik, &self.state.panel.ik, out.egui.pixels_per_point);
        }
        self.log.stages.lap("palettes", &mut lap);
        let paint = EguiPaint { ctx: &self.egui_ctx, output: out.egui };
        let screenshot = std::mem::take(&mut self.state.screenshot);
        let stages = (&mut self.log.stages, &mut lap);
        let note = g.draw_and_present(frame, (&self.scratch.items, &self.state), paint, screenshot, stages);
        if let Some(note) = note {
            eprintln!("sinew: {note}");
            self.state.panel.toast = Some((note, now + std::time::Duration::from_secs(4)));
            self.refresh = true;
        }
        self.log.stages.add("draw", (lap - now).as_secs_f64() * 1000.0);
        self.frames += 1;
        self.after_frame(now, egui_delay);
    }

    /// After a frame is presented: take the keyboard focus if no window manager gave it, and
    /// say when the next frame is due.
    fn after_frame(&mut self, now: Instant, egui_delay: std::time::Duration) {
        let Some(g) = &self.gfx else { return };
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
        let (playback, mb_panel) = (&self.state.playback, &self.state.mb_panel);
        let blobs = mb_panel.scene.shows_metaballs() && !mb_panel.paused;
        let moving = playback.playing && (playback.clip.is_some() || blobs);
        let refresh = std::mem::take(&mut self.refresh);
        self.next_frame = if moving || refresh || egui_delay.is_zero() || self.frames < 3 {
            Some(now)
        } else {
            now.checked_add(egui_delay)
        };
        if self.log.state {
            // For the window tests: every frame presented, and when the next one is due (ms;
            // 0: at once), so a test waits for a frame drawn after its input.
            let next = self.next_frame.map_or("never".into(), |t| format!("{:.0}", (t - now).as_secs_f64() * 1e3));
            eprintln!("sinew: presented {} next {next}", self.frames);
        }
        if self.frames == 1 {
            eprintln!("sinew: first frame presented");
        }
    }
}

/// The open-file window chose a file: it opens like a pick from the recent list.
fn take_open_choice(state: &mut ViewerState, chosen: Option<PathBuf>) -> bool {
    let Some(path) = chosen else { return false };
    eprintln!("sinew: open dialog chose {}", path.display());
    state.panel.open_requested = Some(path);
    true
}

/// What the panels left free (points) as the 3D view's rectangle in the window's pixels.
fn view_rect_px(ui_free: egui::Rect, ppp: f32, (w, h): (u32, u32)) -> [f32; 4] {
    let (w, h) = (w as f32, h as f32);
    let [x0, y0, vw, vh] = rect_px(ui_free, ppp);
    // Whole pixels: egui lays panels out at fractional widths, and a view that starts between
    // pixels samples every triangle half a pixel off what headless draws at that size.
    let (x1, y1) = ((x0 + vw).round(), (y0 + vh).round());
    let (x0, y0) = (x0.round().clamp(0.0, w - 1.0), y0.round().clamp(0.0, h - 1.0));
    [x0, y0, (x1 - x0).clamp(1.0, w - x0), (y1 - y0).clamp(1.0, h - y0)]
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
        self.route(event_loop, event);
    }

    fn exiting(&mut self, _event_loop: &ActiveEventLoop) {
        self.save_settings();
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        self.poll_background();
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
