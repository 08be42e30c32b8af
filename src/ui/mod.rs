//! egui panels. Each panel is a function of the state it edits; nothing else reaches into it.

pub mod timeline;

pub use timeline::{ClipInfo, timeline_panel};

use crate::scene::Summary;

/// Frame-time statistics, smoothed so the numbers are readable.
#[derive(Clone, Debug, Default)]
pub struct FrameStats {
    pub frame_ms: f32,
    pub fps: f32,
}

impl FrameStats {
    /// Adds one frame of `dt` seconds (exponential moving average).
    pub fn add(&mut self, dt: f32) {
        let ms = dt * 1000.0;
        self.frame_ms = if self.frame_ms == 0.0 { ms } else { self.frame_ms * 0.9 + ms * 0.1 };
        self.fps = if self.frame_ms > 0.0 { 1000.0 / self.frame_ms } else { 0.0 };
    }
}

/// What the panel shows and edits.
#[derive(Clone, Debug)]
pub struct PanelState {
    pub summary: Summary,
    pub adapter: String,
    pub stats: FrameStats,
    /// Set when a file was refused; the previous model stays on screen.
    pub banner: Option<String>,
    pub show_grid: bool,
    /// Set by the buttons; the app acts on them and clears them.
    pub frame_requested: bool,
    pub reset_requested: bool,
}

/// The left panel: file, counts, frame time, warnings, and the refusal banner.
pub fn info_panel(ui: &mut egui::Ui, state: &mut PanelState) {
    egui::Panel::left("info").default_size(260.0).show(ui, |ui| {
        ui.heading("sinew");
        if let Some(msg) = &state.banner {
            let mut close = false;
            egui::Frame::new().fill(egui::Color32::from_rgb(110, 30, 30)).inner_margin(6.0).corner_radius(4.0).show(
                ui,
                |ui| {
                    ui.colored_label(egui::Color32::WHITE, format!("File refused: {msg}"));
                    ui.label(
                        egui::RichText::new("The previous model is still shown.").color(egui::Color32::LIGHT_GRAY),
                    );
                    close = ui.button("Dismiss").clicked();
                },
            );
            if close {
                state.banner = None;
            }
        }
        ui.separator();
        let s = &state.summary;
        ui.label(egui::RichText::new(&s.file).strong());
        egui::Grid::new("counts").num_columns(2).striped(true).show(ui, |ui| {
            for (k, v) in [
                ("nodes", s.nodes),
                ("meshes", s.meshes),
                ("primitives", s.primitives),
                ("vertices", s.vertices),
                ("triangles", s.triangles),
                ("skins", s.skins),
                ("joints", s.joints),
                ("clips", s.clips.len()),
            ] {
                ui.label(k);
                ui.label(v.to_string());
                ui.end_row();
            }
        });
        if !s.clips.is_empty() {
            ui.collapsing("clips", |ui| {
                for c in &s.clips {
                    ui.label(format!("{}  {:.2} s  ({} tracks)", c.name, c.duration, c.tracks));
                }
            });
        }
        ui.separator();
        ui.label(format!("{:.2} ms/frame  {:.0} FPS", state.stats.frame_ms, state.stats.fps));
        ui.label(egui::RichText::new(&state.adapter).small());
        ui.separator();
        ui.checkbox(&mut state.show_grid, "ground grid");
        ui.horizontal(|ui| {
            state.frame_requested |= ui.button("Frame (F)").clicked();
            state.reset_requested |= ui.button("Reset (R)").clicked();
        });
        if !s.warnings.is_empty() {
            ui.separator();
            ui.collapsing(format!("{} load warnings", s.warnings.len()), |ui| {
                egui::ScrollArea::vertical().max_height(200.0).show(ui, |ui| {
                    for w in &s.warnings {
                        ui.label(egui::RichText::new(w).small().color(egui::Color32::YELLOW));
                    }
                });
            });
        }
        ui.separator();
        ui.label(egui::RichText::new("Drop a .gltf/.glb file on the window to open it.").small());
    });
}
