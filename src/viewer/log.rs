//! What the viewer tells a window test (`SINEW_LOG_WIDGETS=1`) and a measurement
//! (`SINEW_LOG_FRAMES=1`) on stderr: widget rectangles in physical pixels each time they
//! move, the 3D view's rectangle, what the help and open windows show, and per-stage frame
//! times. Everything here only prints; nothing the person sees depends on it.

use crate::render::Gpu;
use crate::render::timing::{EGUI_PASS, GpuTimer, SCENE_PASS, SHADOW_PASS, Stages};

use super::panels::PanelsOut;
use super::state::{ViewerState, rect_px};

#[derive(Default)]
pub struct WindowLog {
    /// Print the Metaballs panel's control rectangles once.
    widgets_once: bool,
    /// SINEW_LOG_WIDGETS=1: what a window test needs to predict the picture.
    pub state: bool,
    /// Per-stage frame times, logged as medians every 60 frames (SINEW_LOG_FRAMES=1 or
    /// SINEW_LOG_WIDGETS=1).
    pub frames: bool,
    pub stages: Stages,
    rig_rects: Vec<(Option<usize>, egui::Rect)>,
    highlight: usize,
    help_shown: bool,
    open_shown: bool,
    open_rects: Vec<(String, egui::Rect)>,
    panel_widgets: Vec<(String, egui::Rect)>,
    motion_widgets: Vec<(String, egui::Rect)>,
    section_widgets: Vec<(String, egui::Rect)>,
    /// The springs switch and the expression weights as last logged.
    springs_on: Option<bool>,
    expressions: Vec<f32>,
    picking_vertex: bool,
}

impl WindowLog {
    /// Reads the switches from the environment, once.
    pub fn from_env() -> Self {
        let widgets = std::env::var_os("SINEW_LOG_WIDGETS").is_some();
        let frames = std::env::var_os("SINEW_LOG_FRAMES").is_some() || widgets;
        let stages = if frames { Stages::recording() } else { Stages::default() };
        Self { widgets_once: widgets, state: widgets, frames, stages, ..Self::default() }
    }

    /// Start of a frame: the smoothed frame time the panel shows (every 60 frames), and the
    /// per-stage medians over the last 60 frames with the GPU passes that arrived.
    pub fn frame_start(&mut self, frames: u64, state: &ViewerState, gpu: &Gpu, timer: Option<&mut GpuTimer>, dt: f32) {
        if self.state && frames > 0 && frames.is_multiple_of(60) {
            eprintln!("sinew: frame {frames} ms {:.1}", state.panel.stats.frame_ms);
        }
        if !self.frames {
            return;
        }
        if let Some(t) = timer {
            for passes in t.collect(gpu) {
                for (stage, pass) in [("gpu_3d", SCENE_PASS), ("gpu_egui", EGUI_PASS), ("gpu_shadow", SHADOW_PASS)] {
                    if let Some(ms) = passes[pass as usize] {
                        self.stages.add(stage, ms);
                    }
                }
            }
        }
        self.stages.add("interval", dt as f64 * 1000.0);
    }

    /// The stage line, once 60 frames were recorded: window and view size, MSAA.
    pub fn stages_line(&mut self, window: (u32, u32), view_rect: [f32; 4], msaa: u32) {
        if self.frames && self.stages.len() >= 60 {
            let [_, _, vw, vh] = view_rect;
            eprintln!("sinew: stages {}x{} view {vw}x{vh} msaa {msaa} ms {}", window.0, window.1, self.stages.line());
            self.stages.clear();
        }
    }

    /// After the panels ran: the open dialog, the help overlay, and the widgets that moved.
    pub fn panels(&mut self, state: &ViewerState, out: &PanelsOut) {
        let ppp = out.egui.pixels_per_point;
        if self.state && state.open_dialog.open {
            // The dialog's reason, and where its field and files are each time that changes
            // (the window settles its size over its first frames).
            if !self.open_shown {
                self.open_shown = true;
                self.open_rects.clear();
                eprintln!("sinew: open dialog shown: {}", state.open_dialog.why);
            }
            if state.open_dialog.widget_rects != self.open_rects {
                self.open_rects.clone_from(&state.open_dialog.widget_rects);
                widgets(&self.open_rects, ppp);
            }
        }
        if self.state && out.help.is_some() != self.help_shown {
            // What the overlay lists, and where (pixels).
            self.help_shown = out.help.is_some();
            match &out.help {
                Some((rows, r)) => {
                    let [x, y, w, h] = rect_px(*r, ppp);
                    eprintln!("sinew: help shown {x:.0} {y:.0} {w:.0} {h:.0}");
                    for (keys, what) in rows {
                        eprintln!("sinew: help row {keys} | {what}");
                    }
                }
                None => eprintln!("sinew: help hidden"),
            }
        }
        if self.state && state.panel.widget_rects != self.panel_widgets {
            // For scripts/window_settings.sh (the MSAA buttons), each time they move.
            self.panel_widgets.clone_from(&state.panel.widget_rects);
            widgets(&self.panel_widgets, ppp);
        }
        if self.state && state.panel.motion.widget_rects != self.motion_widgets {
            // For scripts/window_vertex.sh (the Motion section and its "pick vertex").
            self.motion_widgets.clone_from(&state.panel.motion.widget_rects);
            widgets(&self.motion_widgets, ppp);
        }
        self.sections(state, ppp);
        if self.state && state.panel.motion.picking_vertex != self.picking_vertex {
            self.picking_vertex = state.panel.motion.picking_vertex;
            eprintln!("sinew: picking vertex {}", if self.picking_vertex { "on" } else { "off" });
        }
        if self.widgets_once && !state.mb_panel.widget_rects.is_empty() {
            // For scripts/window_metaballs.sh.
            self.widgets_once = false;
            widgets(&state.mb_panel.widget_rects, ppp);
        }
        if self.state && state.panel.rig_rects != self.rig_rects {
            // For scripts/window_rig.sh.
            self.rig_rects.clone_from(&state.panel.rig_rects);
            for (what, r) in &self.rig_rects {
                let [x, y, w, h] = rect_px(*r, ppp);
                let name = what.map_or_else(|| "rig-header".to_string(), |i| format!("rig-finding-{i}"));
                eprintln!("sinew: widget {name} {x:.0} {y:.0} {w:.0} {h:.0}");
            }
        }
    }

    /// For scripts/window_springs.sh: the Springs and Expressions sections' widgets each time
    /// they move, the springs switch and the expression weights each time they change.
    fn sections(&mut self, state: &ViewerState, ppp: f32) {
        if !self.state {
            return;
        }
        let p = &state.panel;
        if p.section_rects != self.section_widgets {
            self.section_widgets.clone_from(&p.section_rects);
            widgets(&self.section_widgets, ppp);
        }
        if self.springs_on != Some(p.springs_on) {
            self.springs_on = Some(p.springs_on);
            eprintln!("sinew: springs {}", if p.springs_on { "on" } else { "off" });
        }
        if p.expressions.weights != self.expressions {
            for (k, w) in p.expressions.weights.iter().enumerate() {
                if self.expressions.get(k) != Some(w) {
                    eprintln!("sinew: expression {k} {} weight {w}", p.expressions.names[k]);
                }
            }
            self.expressions.clone_from(&p.expressions.weights);
        }
    }

    /// The 3D view's rectangle, when it changes.
    pub fn view(&self, old: [f32; 4], new: [f32; 4]) {
        if self.state && new != old {
            let [x, y, w, h] = new;
            eprintln!("sinew: view {x} {y} {w} {h}");
        }
    }

    /// How many vertices the rig-check highlight shows, when that changes.
    pub fn highlight(&mut self, vertices: usize) {
        if self.state && vertices != self.highlight {
            self.highlight = vertices;
            eprintln!("sinew: highlight {vertices} vertices");
        }
    }

    /// A new open dialog: its opening is logged again.
    pub fn open_dialog_reset(&mut self) {
        self.open_shown = false;
    }
}

fn widgets<S: std::fmt::Display>(rects: &[(S, egui::Rect)], ppp: f32) {
    for (name, r) in rects {
        let [x, y, w, h] = rect_px(*r, ppp);
        eprintln!("sinew: widget {name} {x:.0} {y:.0} {w:.0} {h:.0}");
    }
}
