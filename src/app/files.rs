//! The window's files: opening (dialog, drop, recent list), reloading a watched file, putting
//! a loaded model on screen, and the settings remembered between runs.

use std::path::PathBuf;
use std::time::Instant;

use crate::loader::{LoadKind, Loaded};
use crate::model::Model;
use crate::playback::Playback;
use crate::render::Renderer;
use crate::settings::Settings;
use crate::view;
use crate::viewer::metaballs::MetaballMeshes;
use crate::viewer::shown::{self, Shown};
use crate::watch::FileWatch;

use super::{App, ViewerOptions};

/// A finished load: the model and its rig check, or why it was refused.
type LoadResult = Result<(Model, Vec<crate::check::Finding>), crate::scene::ImportError>;

impl App {
    /// Loads the remembered settings (unless reset) and applies them under what the command
    /// line asked for.
    pub(super) fn apply_settings(&mut self, options: &ViewerOptions) {
        if let Some(file) = self.settings_path.as_deref().filter(|_| !options.reset_settings) {
            let (settings, warning) = Settings::load(file);
            if let Some(w) = warning {
                eprintln!("sinew: {w}");
                self.state.panel.toast = Some((w, Instant::now() + std::time::Duration::from_secs(8)));
            }
            self.settings = settings;
        }
        self.state.take_settings(&self.settings, options.scene, options.watch, options.msaa);
        if let Some(p) = self.shown.model.path.clone() {
            self.settings.opened(&p);
        }
        let panel = &mut self.state.panel;
        panel.recent = self.settings.recent.clone();
        if self.log.state {
            eprintln!("sinew: model {}", self.shown.model.scene.name);
            eprintln!(
                "sinew: settings skinning={} grid={} skeleton={} scene={} msaa={} recent={}",
                panel.skinning.label(),
                panel.show_grid,
                panel.show_skeleton,
                self.state.mb_panel.scene.label(),
                panel.msaa,
                panel.recent.len()
            );
        }
    }

    /// Writes what should be remembered (at exit).
    pub(super) fn save_settings(&mut self) {
        let Some(file) = self.settings_path.clone() else { return };
        self.state.store_settings(&mut self.settings);
        match self.settings.save(&file) {
            Ok(()) => eprintln!("sinew: settings saved to {}", file.display()),
            Err(e) => eprintln!("sinew: cannot save settings: {e}"),
        }
    }

    /// Starts or stops polling the open file as the panel's "watch" says.
    pub(super) fn sync_watch(&mut self) {
        let path = self.shown.model.path.clone().filter(|_| self.state.panel.watch);
        if self.watch.as_ref().map(|w| &w.path) != path.as_ref() {
            self.watch = path.map(FileWatch::new);
        }
    }

    /// `--watch`: the file changed on disk. Reload it keeping the camera, clip, time and
    /// skinning mode; a refused reload shows the banner and keeps the last good model.
    pub(super) fn reload(&mut self) {
        let Some(path) = self.shown.model.path.clone() else { return };
        self.start_load(path, LoadKind::Reload);
    }

    /// Loads `path` in the background; on failure the current model stays and the banner
    /// explains why.
    pub(super) fn open(&mut self, path: PathBuf) {
        self.start_load(path, LoadKind::Open);
    }

    /// Loads on the worker thread; [`App::finish_load`] puts the result on screen.
    fn start_load(&mut self, path: PathBuf, kind: LoadKind) {
        eprintln!("sinew: loading {}", path.display());
        self.frames_at_load = self.frames;
        self.loader.start(path, kind, self.import);
    }

    /// A load finished: open or reload with its model, or show why it was refused.
    pub(super) fn finish_load(&mut self, loaded: Loaded) {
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
                let mut playback = self.state.playback.clone();
                let clips = model.scene.clips.len();
                playback.clip = playback.clip.filter(|&c| c < clips).or((clips > 0).then_some(0));
                if let Some(d) = playback.clip.map(|c| model.scene.clips[c].duration) {
                    playback.time = playback.time.clamp(0.0, d);
                }
                playback.crossfade = None;
                playback.layers.retain(|&(c, _)| c < clips);
                self.install(model, findings);
                self.state.playback = playback;
                eprintln!("sinew: reloaded {}", path.display());
            }
            Err(e) => {
                eprintln!("sinew: refused reload of {}: {e}", path.display());
                self.state.panel.banner = Some(format!("{}: {e}", path.display()));
            }
        }
        self.refresh = true;
    }

    fn opened(&mut self, path: PathBuf, result: LoadResult) {
        match result {
            Ok((model, findings)) => {
                self.install(model, findings);
                let blend = self.state.playback.blend;
                self.state.playback =
                    Playback { blend, ..Playback::for_clip_count(self.shown.model.scene.clips.len()) };
                if let Some(g) = &mut self.gfx {
                    let state = &mut self.state;
                    state.framed_mode = state.mb_panel.scene;
                    self.shown.crowd = None;
                    let character = self.shown.character_bounds(&state.playback, state.panel.instances);
                    let bounds = view::view_bounds(state.framed_mode, &character);
                    g.renderer.set_grid(&g.gpu, &bounds);
                    state.camera.set_home(&bounds, state.view_aspect());
                }
                eprintln!("sinew: opened {}", path.display());
                self.settings.opened(&path);
                self.state.panel.recent = self.settings.recent.clone();
            }
            Err(e) => {
                eprintln!("sinew: refused {}: {e}", path.display());
                self.state.panel.banner = Some(format!("{}: {e}", path.display()));
            }
        }
    }

    /// Puts `model` on screen in place of the current one (the camera is left alone).
    fn install(&mut self, model: Model, findings: Vec<crate::check::Finding>) {
        self.shown = Shown::new(model);
        let panel = &mut self.state.panel;
        shown::fill_panel(panel, &self.shown.model);
        panel.weight_joint = (0, 0);
        panel.rig_findings = findings;
        panel.rig_selected = None;
        // The start-up model's check, if still running, no longer applies.
        self.first_check = None;
        // A new scene: the curves view lists and samples it afresh.
        (self.state.curves.nodes_for, self.state.curves.made_for) = (None, None);
        self.state.spacing.forget();
        panel.banner = None;
        panel.can_watch = self.shown.model.path.is_some();
        if let Some(g) = &mut self.gfx {
            g.renderer.set_scene(&g.gpu, &self.shown.model.scene, &self.shown.model.bounds);
            g.window.set_title(&format!("sinew — {}", self.shown.model.scene.name));
        }
        self.sync_watch();
    }

    /// The folder a file dialog starts in: the open file's, else the current one.
    fn dialog_folder(&self) -> PathBuf {
        let cwd = std::env::current_dir().unwrap_or_else(|_| PathBuf::from("/"));
        let folder = self.shown.model.path.as_deref().and_then(|p| p.parent()).map(std::path::Path::to_path_buf);
        match folder {
            Some(f) if f.as_os_str().is_empty() => cwd,
            Some(f) => cwd.join(f),
            None => cwd,
        }
    }

    /// `O`, Ctrl+O or "Open…": the native dialog on its own thread (the answer is polled in
    /// `about_to_wait`), or sinew's own window where there is none.
    pub(super) fn request_open(&mut self) {
        if self.native_pick.is_some() || self.state.open_dialog.open {
            return;
        }
        self.native_pick = Some(crate::file_dialog::pick_model(Some(self.dialog_folder())));
        self.next_frame = Some(Instant::now());
    }

    /// The native dialog's answer, once it came.
    pub(super) fn poll_native_pick(&mut self) {
        use crate::file_dialog::Pick;
        let Some(answer) = self.native_pick.as_ref().and_then(|rx| rx.try_recv().ok()) else { return };
        self.native_pick = None;
        match answer {
            Pick::Chosen(path) => self.open(path),
            Pick::Cancelled => eprintln!("sinew: open cancelled"),
            Pick::Unavailable(why) => {
                eprintln!("sinew: native file dialog unavailable: {why}");
                let folder = self.dialog_folder();
                self.state.open_dialog.show(folder, why);
                self.log.open_dialog_reset();
            }
        }
        self.next_frame = Some(Instant::now());
    }

    /// The panel's MSAA choice changed: a renderer with the new sample count, holding the
    /// same scene, grid and metaballs meshes.
    pub(super) fn rebuild_renderer(&mut self) {
        let Some(g) = &mut self.gfx else { return };
        let state = &mut self.state;
        let mut r = Renderer::with_msaa(&g.gpu, g.renderer.color_format(), state.panel.msaa);
        r.set_scene(&g.gpu, &self.shown.model.scene, &self.shown.model.bounds);
        let character = self.shown.character_bounds(&state.playback, state.panel.instances);
        r.set_grid(&g.gpu, &view::view_bounds(state.framed_mode, &character));
        // The metaballs are polygonized and uploaded again into the new store.
        let compute = g.meshes.compute.take();
        g.meshes = MetaballMeshes { compute, ..MetaballMeshes::new(&mut r) };
        // The environment's maps carry over (the background pass is rebuilt for the new count).
        r.env.set_maps(&g.gpu, g.renderer.env.maps.take());
        g.renderer = r;
        self.mb.invalidate();
        self.shown.crowd = None;
        state.panel.msaa = g.renderer.sample_count();
        eprintln!("sinew: MSAA {}x", state.panel.msaa);
    }
}
