//! The "Metaballs" panel: what the 3D view shows (character, metaballs, both), the field's
//! parameters, the CPU/GPU path, shading, live statistics and a marching-squares slice view.
//! It edits [`MetaballPanel`] only; the app runs the polygonizer from it.

use crate::mc::slice::Slice;
use crate::mc::{CsgPreset, Kernel, McStats, MetaballParams};
use crate::view::SceneMode;

/// What the Metaballs panel shows and edits.
#[derive(Clone, Debug)]
pub struct MetaballPanel {
    pub scene: SceneMode,
    pub params: MetaballParams,
    /// Animation time of the blobs (seconds of the benchmark's clock).
    pub time: f32,
    pub paused: bool,
    pub wireframe: bool,
    pub flat: bool,
    /// Polygonize with the compute shaders instead of the CPU.
    pub gpu: bool,
    pub gpu_available: bool,
    pub wireframe_available: bool,
    pub show_slice: bool,
    /// Height of the slice, 0..1 over the grid.
    pub slice_at: f32,
    pub stats: McStats,
    /// Which path made `stats`.
    pub stats_path: &'static str,
    /// Where the main controls were drawn this frame (egui points), so a test driving the
    /// real window can find them.
    pub widget_rects: Vec<(&'static str, egui::Rect)>,
}

impl Default for MetaballPanel {
    fn default() -> Self {
        Self {
            scene: SceneMode::Character,
            params: MetaballParams::default(),
            time: 0.0,
            paused: false,
            wireframe: false,
            flat: false,
            gpu: false,
            gpu_available: false,
            wireframe_available: false,
            show_slice: false,
            slice_at: 0.5,
            stats: McStats::default(),
            stats_path: "cpu",
            widget_rects: Vec::new(),
        }
    }
}

/// The panel (a right side panel). `slice` is the current slice, drawn as a heat map with
/// its isoline when the slice view is on.
pub fn metaballs_panel(ui: &mut egui::Ui, state: &mut MetaballPanel, slice: &Slice) {
    state.widget_rects.clear();
    egui::Panel::right("metaballs").default_size(250.0).show(ui, |ui| {
        egui::ScrollArea::vertical().show(ui, |ui| {
            let mut rects = Vec::new();
            ui.heading("Metaballs");
            ui.horizontal(|ui| {
                ui.label("show");
                for m in SceneMode::ALL {
                    let r = ui.selectable_value(&mut state.scene, m, m.label());
                    rects.push((m.label(), r.rect));
                }
            });
            if !state.scene.shows_metaballs() {
                ui.label(egui::RichText::new("Choose metaballs or both to see the blobs.").small());
            }
            ui.separator();
            let p = &mut state.params;
            let before = p.kernel;
            egui::ComboBox::from_label("kernel").selected_text(p.kernel.label()).show_ui(ui, |ui| {
                for k in Kernel::ALL {
                    ui.selectable_value(&mut p.kernel, k, k.label());
                }
            });
            if p.kernel != before {
                // Each kernel has its own units: start from its defaults.
                let (blobs, res, csg, seed, speed) = (p.blobs, p.resolution, p.csg, p.seed, p.speed);
                *p = MetaballParams { csg, seed, speed, ..MetaballParams::for_kernel(p.kernel, blobs, res) };
            }
            rects.push(("blobs", ui.add(egui::Slider::new(&mut p.blobs, 1..=64).text("blobs")).rect));
            rects.push(("resolution", ui.add(egui::Slider::new(&mut p.resolution, 16..=256).text("resolution")).rect));
            let (t_range, s_range, s_label) = match p.kernel {
                Kernel::Gauss => (0.05..=2.0, 2.0..=60.0, "size σ"),
                Kernel::Wyvill => (0.05..=0.95, 0.1..=1.0, "radius R"),
                Kernel::Three => (10.0..=300.0, 0.1..=2.0, "ball strength"),
            };
            rects.push(("threshold", ui.add(egui::Slider::new(&mut p.threshold, t_range).text("threshold τ")).rect));
            ui.add(egui::Slider::new(&mut p.size, s_range).text(s_label));
            if p.kernel != Kernel::Three {
                ui.add(egui::Slider::new(&mut p.strength, 0.1..=3.0).text("strength h"));
            }
            ui.add(egui::Slider::new(&mut p.speed, 0.0..=8.0).text("speed"));
            rects.push(("pause", ui.checkbox(&mut state.paused, "pause").rect));
            egui::ComboBox::from_label("CSG").selected_text(p.csg.label()).show_ui(ui, |ui| {
                for c in CsgPreset::ALL {
                    ui.selectable_value(&mut p.csg, c, c.label());
                }
            });
            ui.separator();
            ui.horizontal(|ui| {
                ui.label("path");
                rects.push(("cpu", ui.selectable_value(&mut state.gpu, false, "CPU").rect));
                ui.add_enabled_ui(state.gpu_available, |ui| {
                    rects.push(("gpu", ui.selectable_value(&mut state.gpu, true, "GPU").rect));
                });
            });
            ui.add_enabled(state.wireframe_available, egui::Checkbox::new(&mut state.wireframe, "wireframe"));
            ui.horizontal(|ui| {
                ui.label("shading");
                ui.selectable_value(&mut state.flat, false, "smooth");
                ui.selectable_value(&mut state.flat, true, "flat");
            });
            ui.separator();
            let s = &state.stats;
            egui::Grid::new("mc stats").num_columns(2).striped(true).show(ui, |ui| {
                for (k, v) in [
                    ("path", state.stats_path.to_string()),
                    ("triangles", s.triangles.to_string()),
                    ("vertices", s.vertices.to_string()),
                    ("field", format!("{:.2} ms", s.field_ms)),
                    ("polygonize", format!("{:.2} ms", s.polygonize_ms)),
                ] {
                    ui.label(k);
                    ui.label(v);
                    ui.end_row();
                }
            });
            ui.separator();
            rects.push(("slice", ui.checkbox(&mut state.show_slice, "slice view (marching squares)").rect));
            if state.show_slice {
                ui.add(egui::Slider::new(&mut state.slice_at, 0.0..=1.0).text("z"));
                slice_view(ui, slice);
            }
            state.widget_rects = rects;
        });
    });
}

/// The slice as a heat map (blue outside, orange inside, by density) with its isoline.
fn slice_view(ui: &mut egui::Ui, slice: &Slice) {
    let side = ui.available_width().min(230.0);
    let (rect, _) = ui.allocate_exact_size(egui::vec2(side, side), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, egui::Color32::BLACK);
    let n = slice.n;
    if n < 2 {
        return;
    }
    let peak = slice.values.iter().fold(1e-6f32, |m, v| m.max(v.abs()));
    // Samples sit at i/(n − 1) of the square, so each covers that spacing.
    let cell = rect.width() / (n - 1) as f32;
    // y up: row j is drawn from the bottom.
    let at = |u: f32, v: f32| egui::pos2(rect.left() + u * rect.width(), rect.bottom() - v * rect.height());
    let step = (n / 64).max(1);
    for j in (0..n).step_by(step) {
        for i in (0..n).step_by(step) {
            let d = slice.values[i + n * j] / peak;
            let c = if d >= 0.0 {
                egui::Color32::from_rgb((80.0 + 175.0 * d.sqrt()) as u8, (40.0 + 100.0 * d) as u8, 20)
            } else {
                egui::Color32::from_rgb(10, 20, (40.0 + 120.0 * (-d).sqrt()) as u8)
            };
            let (u, v) = (i as f32 / (n - 1) as f32, j as f32 / (n - 1) as f32);
            let r =
                egui::Rect::from_center_size(at(u, v), egui::vec2(cell * step as f32 + 0.5, cell * step as f32 + 0.5));
            painter.rect_filled(r, 0.0, c);
        }
    }
    let stroke = egui::Stroke::new(1.5, egui::Color32::WHITE);
    for [a, b] in &slice.segments {
        painter.line_segment([at(a[0], a[1]), at(b[0], b[1])], stroke);
    }
}
