//! egui panels. Each panel is a function of the state it edits; nothing else reaches into it.

pub mod curves;
pub mod expressions;
pub mod help;
pub mod ik;
pub mod metaballs;
pub mod motion;
pub mod open;
pub mod rotation_lab;
pub mod spacing;
pub mod springs;
pub mod timeline;

pub use metaballs::{MetaballPanel, metaballs_panel};
pub use timeline::{ClipInfo, timeline_panel};

use crate::scene::Summary;
use crate::view::SkinningMode;

/// Labels ("LBS", "DQS") centred at the top of each view rectangle, given in pixels;
/// `pixels_per_point` converts them to egui points.
pub fn view_labels(ui: &mut egui::Ui, labels: &[([f32; 4], &str)], pixels_per_point: f32) {
    let painter = ui.painter();
    for ([x, y, w, _], text) in labels {
        let pos = egui::pos2((x + w * 0.5) / pixels_per_point, (y / pixels_per_point) + 8.0);
        let galley = painter.layout_no_wrap(text.to_string(), egui::FontId::proportional(22.0), egui::Color32::WHITE);
        let rect = egui::Align2::CENTER_TOP.anchor_size(pos, galley.size()).expand2(egui::vec2(10.0, 4.0));
        painter.rect_filled(rect, 4.0, egui::Color32::from_black_alpha(150));
        painter.galley(rect.min + egui::vec2(10.0, 4.0), galley, egui::Color32::WHITE);
    }
}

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
    /// Exposure, tone mapping and clay (the Light section).
    pub look: crate::view::Look,
    pub show_grid: bool,
    /// Lock the feet of the playing clip on the grid's plane (`--foot-lock`).
    pub foot_lock: bool,
    /// Set by the buttons; the app acts on them and clears them.
    pub frame_requested: bool,
    pub reset_requested: bool,
    pub skinning: SkinningMode,
    pub show_skeleton: bool,
    /// Run the model's spring bones (`spring_joints` of them; no checkbox when 0).
    pub springs_on: bool,
    pub spring_joints: usize,
    /// The Springs section's scales, wind, colliders and shake.
    pub springs: springs::SpringPanel,
    /// The VRM's expressions and their weights.
    pub expressions: expressions::ExpressionPanel,
    /// Colour the mesh by the weights of `weight_joint`.
    pub weight_view: bool,
    /// (skin, index into its joints).
    pub weight_joint: (usize, usize),
    /// Every joint as (skin, joint, name), for the weight-view list, and each one's node.
    pub joints: Vec<(usize, usize, String)>,
    pub joint_nodes: Vec<usize>,
    /// Motion trails and onion-skin ghosts.
    pub motion: motion::MotionView,
    /// The keys-and-mouse overlay.
    pub show_help: bool,
    /// Reload the file when it changes on disk; offered when the model came from a file.
    pub watch: bool,
    pub can_watch: bool,
    /// Recently opened files (most recent first), and the one the user picked to open.
    pub recent: Vec<std::path::PathBuf>,
    pub open_requested: Option<std::path::PathBuf>,
    /// The "Open…" button was pressed (the app opens the file dialog).
    pub open_dialog_requested: bool,
    /// MSAA samples per pixel, and the counts the adapter offers (1, 4, 8 …).
    pub msaa: u32,
    pub msaa_options: Vec<u32>,
    /// Where the panel's MSAA buttons were drawn (points), for the window tests' log.
    pub widget_rects: Vec<(String, egui::Rect)>,
    /// A short note under the heading (where a screenshot went) and when it goes away.
    pub toast: Option<(String, std::time::Instant)>,
    /// Copies of the character drawn on a grid, each at its own time (1 = just the one).
    pub instances: usize,
    /// Morph targets of the model's first morphed mesh: names, the weights shown (the pose's,
    /// or the sliders' while `morph_override` is on).
    pub morph_names: Vec<String>,
    pub morph_weights: Vec<f32>,
    pub morph_override: bool,
    /// The DQS share of Blend skinning.
    pub dqs_blend: f32,
    /// The model has a per-vertex DQS share map (`_DQS_BLEND`), and whether to use it.
    pub has_dqs_map: bool,
    pub use_dqs_map: bool,
    /// A file loading in the background (name, since when), and the cancel button's request.
    pub loading: Option<(String, std::time::Instant)>,
    pub cancel_load: bool,
    /// The rig check's findings for the loaded model, the one last clicked, and the clip time
    /// a click asked the timeline to jump to.
    pub rig_findings: Vec<crate::check::Finding>,
    pub rig_selected: Option<usize>,
    pub seek_requested: Option<(usize, f32)>,
    /// Where the Rig check section drew its header (`None`) and each finding (`Some(i)`) last
    /// frame, in points, for the window tests (SINEW_LOG_WIDGETS=1).
    pub rig_rects: Vec<(Option<usize>, egui::Rect)>,
    /// The IK panel: goals, solver and settings (see [`ik`]).
    pub ik: ik::IkPanel,
}

impl PanelState {
    pub fn new(summary: Summary, joints: Vec<(usize, usize, String)>) -> Self {
        Self {
            summary,
            adapter: String::new(),
            stats: FrameStats::default(),
            banner: None,
            look: crate::view::Look::default(),
            show_grid: true,
            foot_lock: false,
            frame_requested: false,
            reset_requested: false,
            skinning: SkinningMode::Lbs,
            show_skeleton: false,
            springs_on: true,
            spring_joints: 0,
            springs: springs::SpringPanel::default(),
            expressions: expressions::ExpressionPanel::default(),
            weight_view: false,
            weight_joint: (0, 0),
            joints,
            joint_nodes: Vec::new(),
            motion: motion::MotionView::default(),
            show_help: false,
            watch: false,
            can_watch: false,
            recent: Vec::new(),
            open_requested: None,
            open_dialog_requested: false,
            msaa: crate::render::gpu::DEFAULT_MSAA,
            msaa_options: Vec::new(),
            widget_rects: Vec::new(),
            toast: None,
            instances: 1,
            morph_names: Vec::new(),
            morph_weights: Vec::new(),
            morph_override: false,
            dqs_blend: 0.5,
            has_dqs_map: false,
            use_dqs_map: true,
            loading: None,
            cancel_load: false,
            rig_findings: Vec::new(),
            rig_rects: Vec::new(),
            rig_selected: None,
            seek_requested: None,
            ik: ik::IkPanel::default(),
        }
    }
}

impl PanelState {
    /// A rig-check finding clicked: its joint in the skeleton and weight view, its worst time
    /// on the timeline (the app applies `seek_requested`).
    /// What a click on finding `i` does: select it (its joint in the skeleton and weight
    /// view, its worst time on the timeline, its vertices highlighted in the 3D view), or,
    /// when it is already selected, clear the selection and the highlight.
    pub fn select_finding(&mut self, i: usize) {
        let Some(f) = self.rig_findings.get(i) else { return };
        if self.rig_selected == Some(i) {
            self.rig_selected = None;
            return;
        }
        let target = f.target();
        self.rig_selected = Some(i);
        if let Some(j) = target.joint {
            self.weight_joint = j;
            self.weight_view = true;
            self.show_skeleton = true;
        }
        self.seek_requested = target.seek;
    }
}

/// The weight view's colour ramp (the same stops as `weight_ramp` in shaders/mesh.wgsl), as
/// sRGB bytes for the legend.
pub fn weight_ramp(w: f32) -> egui::Color32 {
    let stops = [[0.05, 0.08, 0.35], [0.0, 0.55, 0.9], [0.1, 0.8, 0.2], [0.95, 0.85, 0.1], [0.9, 0.1, 0.05]];
    let t = w.clamp(0.0, 1.0) * 4.0;
    let i = (t.floor() as usize).min(3);
    let f = t - i as f32;
    let c: Vec<f32> = (0..3).map(|k| stops[i][k] * (1.0 - f) + stops[i + 1][k] * f).collect();
    egui::Color32::from(egui::Rgba::from_rgb(c[0], c[1], c[2]))
}

/// The skinning section: LBS | DQS | Split, the skeleton overlay, and the weight view with its
/// joint list and legend.
fn skinning_section(ui: &mut egui::Ui, state: &mut PanelState) {
    ui.label(egui::RichText::new("Skinning").strong());
    ui.horizontal(|ui| {
        for (mode, key) in
            [(SkinningMode::Lbs, "1"), (SkinningMode::Dqs, "2"), (SkinningMode::Split, "3"), (SkinningMode::Blend, "4")]
        {
            ui.selectable_value(&mut state.skinning, mode, mode.label()).on_hover_text(format!("key {key}"));
        }
    });
    if state.skinning == SkinningMode::Blend {
        if state.has_dqs_map {
            ui.checkbox(&mut state.use_dqs_map, "per-vertex map (_DQS_BLEND)")
                .on_hover_text("the file's per-vertex DQS shares; the slider applies where a mesh has none");
        }
        ui.add(egui::Slider::new(&mut state.dqs_blend, 0.0..=1.0).text("LBS ↔ DQS").fixed_decimals(2))
            .on_hover_text("weight-blended skinning: 0 is LBS, 1 is DQS");
    }
    ui.checkbox(&mut state.show_skeleton, "skeleton (B)");
    if state.joints.is_empty() {
        return;
    }
    ui.checkbox(&mut state.weight_view, "weight view (W)");
    if state.weight_view {
        let current = state
            .joints
            .iter()
            .find(|(s, j, _)| (*s, *j) == state.weight_joint)
            .map_or_else(|| "?".to_string(), |(_, _, n)| n.clone());
        egui::ComboBox::from_id_salt("weight joint").selected_text(current).width(200.0).show_ui(ui, |ui| {
            for (s, j, name) in &state.joints {
                ui.selectable_value(&mut state.weight_joint, (*s, *j), format!("{name}  (skin {s}, joint {j})"));
            }
        });
        ui.label(egui::RichText::new("or click near a joint in the view").small());
        let (rect, _) = ui.allocate_exact_size(egui::vec2(200.0, 14.0), egui::Sense::hover());
        let steps = 40;
        for k in 0..steps {
            let x0 = rect.left() + rect.width() * k as f32 / steps as f32;
            let x1 = rect.left() + rect.width() * (k + 1) as f32 / steps as f32;
            let r = egui::Rect::from_x_y_ranges(x0..=x1, rect.y_range());
            ui.painter().rect_filled(r, 0.0, weight_ramp((k as f32 + 0.5) / steps as f32));
        }
        ui.horizontal(|ui| {
            ui.label("weight 0");
            ui.add_space(120.0);
            ui.label("1");
        });
    }
}

/// The Light section: tone mapping, exposure (EV) and clay.
pub fn light_section(ui: &mut egui::Ui, look: &mut crate::view::Look) {
    ui.label(egui::RichText::new("Light").strong());
    ui.horizontal(|ui| {
        ui.label("tone mapping");
        for t in crate::view::ToneMap::ALL {
            ui.selectable_value(&mut look.tone_map, t, t.label());
        }
    });
    ui.add(egui::Slider::new(&mut look.exposure, -6.0..=6.0).text("exposure (EV)").fixed_decimals(1))
        .on_hover_text("the light × 2^EV before tone mapping");
    ui.checkbox(&mut look.clay, "clay")
        .on_hover_text("every material a plain grey (roughness 0.5): judge the deformation alone");
}

/// The crowd slider: how many copies of the character the view draws.
fn crowd_section(ui: &mut egui::Ui, state: &mut PanelState) {
    ui.label(egui::RichText::new("Crowd").strong());
    ui.add(
        egui::Slider::new(&mut state.instances, 1..=crate::crowd::MAX_INSTANCES).logarithmic(true).text("instances"),
    )
    .on_hover_text("copies on a grid, each at its own time in the current clip; one instanced draw per primitive");
}

/// The left panel: file, counts, frame time, warnings, and the refusal banner.
pub fn info_panel(ui: &mut egui::Ui, state: &mut PanelState) {
    egui::Panel::left("info").default_size(260.0).show(ui, |ui| {
        ui.horizontal(|ui| {
            ui.heading("sinew");
            if ui.button("?").on_hover_text("keys and mouse (H)").clicked() {
                state.show_help ^= true;
            }
        });
        notes_section(ui, state);
        ui.separator();
        file_section(ui, state);
        ui.separator();
        frame_section(ui, state);
        ui.separator();
        skinning_section(ui, state);
        ui.separator();
        crowd_section(ui, state);
        ui.separator();
        light_section(ui, &mut state.look);
        ui.separator();
        if !state.morph_names.is_empty() {
            morph_section(ui, state);
            ui.separator();
        }
        if state.spring_joints > 0 {
            springs::springs_section(ui, &mut state.springs_on, state.spring_joints, &mut state.springs);
        }
        expressions::expressions_section(ui, &mut state.expressions);
        motion::motion_section(ui, &mut state.motion, &state.joints, &state.joint_nodes);
        ik::ik_toggle(ui, &mut state.ik);
        ui.separator();
        rig_section(ui, state);
        ui.separator();
        ui.checkbox(&mut state.show_grid, "ground grid");
        ui.checkbox(&mut state.foot_lock, "foot lock (feet planted on the grid)");
        ui.horizontal(|ui| {
            state.frame_requested |= ui.button("Frame (F)").clicked();
            state.reset_requested |= ui.button("Reset (R)").clicked();
        });
        warnings_section(ui, state);
        ui.separator();
        ui.label(egui::RichText::new("Open… (O), or drop a .gltf/.glb file on the window.").small());
    });
}

/// The screenshot note, the running load (with its cancel button), the refusal banner.
fn notes_section(ui: &mut egui::Ui, state: &mut PanelState) {
    if let Some((note, until)) = &state.toast {
        if std::time::Instant::now() < *until {
            ui.label(egui::RichText::new(note).color(egui::Color32::from_rgb(140, 220, 140)));
            ui.ctx().request_repaint_after(std::time::Duration::from_millis(250));
        } else {
            state.toast = None;
        }
    }
    if let Some((name, since)) = &state.loading {
        ui.horizontal(|ui| {
            ui.spinner();
            ui.label(format!("loading {name}… {:.1} s", since.elapsed().as_secs_f32()));
            state.cancel_load |= ui.small_button("cancel").clicked();
        });
    }
    if let Some(msg) = &state.banner {
        let mut close = false;
        egui::Frame::new().fill(egui::Color32::from_rgb(110, 30, 30)).inner_margin(6.0).corner_radius(4.0).show(
            ui,
            |ui| {
                ui.colored_label(egui::Color32::WHITE, format!("File refused: {msg}"));
                ui.label(egui::RichText::new("The previous model is still shown.").color(egui::Color32::LIGHT_GRAY));
                close = ui.button("Dismiss").clicked();
            },
        );
        if close {
            state.banner = None;
        }
    }
}

/// The open file (Open…, watch, recent files), its counts and clips.
fn file_section(ui: &mut egui::Ui, state: &mut PanelState) {
    let s = &state.summary;
    ui.horizontal(|ui| {
        state.open_dialog_requested |= ui.button("Open…").on_hover_text("open a .gltf/.glb file (O, Ctrl+O)").clicked();
        ui.label(egui::RichText::new(&s.file).strong());
        if state.can_watch {
            ui.checkbox(&mut state.watch, "watch").on_hover_text("reload when the file changes on disk");
        }
    });
    if state.recent.len() > 1 {
        egui::ComboBox::from_id_salt("recent").selected_text("recent files…").show_ui(ui, |ui| {
            for f in state.recent.iter().skip(1) {
                let name = f.file_name().map_or_else(|| f.display().to_string(), |n| n.to_string_lossy().into_owned());
                if ui.selectable_label(false, name).on_hover_text(f.display().to_string()).clicked() {
                    state.open_requested = Some(f.clone());
                }
            }
        });
    }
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
}

/// Frame time, adapter, MSAA.
fn frame_section(ui: &mut egui::Ui, state: &mut PanelState) {
    ui.label(format!("{:.2} ms/frame  {:.0} FPS", state.stats.frame_ms, state.stats.fps));
    ui.label(egui::RichText::new(&state.adapter).small());
    if state.msaa_options.len() > 1 {
        ui.horizontal(|ui| {
            ui.label("MSAA");
            state.widget_rects.clear();
            for &n in &state.msaa_options {
                let r = ui
                    .selectable_value(&mut state.msaa, n, format!("{n}×"))
                    .on_hover_text("samples per pixel of the 3D view (remembered)");
                state.widget_rects.push((format!("msaa-{n}"), r.rect));
            }
        });
    }
}

/// The importer's warnings, when there are any.
fn warnings_section(ui: &mut egui::Ui, state: &PanelState) {
    let s = &state.summary;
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
}

/// Morph target weights: what the pose gives, or sliders that override it.
fn morph_section(ui: &mut egui::Ui, state: &mut PanelState) {
    ui.horizontal(|ui| {
        ui.label("Morph targets");
        ui.checkbox(&mut state.morph_override, "set by hand")
            .on_hover_text("off: the mesh's default weights and the clip's weight track");
    });
    let editable = state.morph_override;
    for (name, w) in state.morph_names.iter().zip(state.morph_weights.iter_mut()) {
        ui.add_enabled(editable, egui::Slider::new(w, 0.0..=1.0).text(name.as_str()).fixed_decimals(2));
    }
}

/// The rig check (`sinew check`): findings with a count badge; a click selects the joint
/// (skeleton and weight view), scrubs the timeline to the worst time and highlights the
/// finding's vertices in the 3D view; a second click clears it.
fn rig_section(ui: &mut egui::Ui, state: &mut PanelState) {
    use crate::check::Severity;
    let errors = state.rig_findings.iter().filter(|f| f.severity == Severity::Error).count();
    let header = egui::RichText::new(format!("Rig check ({})", state.rig_findings.len()));
    let header = if errors > 0 { header.color(egui::Color32::from_rgb(240, 90, 80)) } else { header };
    state.rig_rects.clear();
    let shown = egui::CollapsingHeader::new(header).id_salt("rig check").show(ui, |ui| {
        if state.rig_findings.is_empty() {
            ui.label("no findings");
            return;
        }
        egui::ScrollArea::vertical().max_height(220.0).show(ui, |ui| {
            let mut clicked = None;
            for (i, f) in state.rig_findings.iter().enumerate() {
                let color = match f.severity {
                    Severity::Error => egui::Color32::from_rgb(240, 90, 80),
                    Severity::Warning => egui::Color32::YELLOW,
                    Severity::Info => egui::Color32::LIGHT_GRAY,
                };
                let count = f.count.map(|c| format!(" ×{c}")).unwrap_or_default();
                let text = egui::RichText::new(format!("{} {}{count}", f.code, f.object)).small().color(color);
                let row = ui.selectable_label(state.rig_selected == Some(i), text).on_hover_text(&f.message);
                state.rig_rects.push((Some(i), row.rect));
                if row.clicked() {
                    clicked = Some(i);
                }
            }
            if let Some(i) = clicked {
                state.select_finding(i);
            }
        });
        if let Some(f) = state.rig_selected.and_then(|i| state.rig_findings.get(i)) {
            ui.label(egui::RichText::new(&f.message).small());
            if let Some(v) = &f.vertices {
                let shown = if v.indices.len() < v.total {
                    format!("{} of {} vertices highlighted", v.indices.len(), v.total)
                } else {
                    format!("{} vertices highlighted", v.total)
                };
                ui.label(egui::RichText::new(shown).small().color(egui::Color32::from_rgb(255, 80, 255)));
            }
        }
    });
    state.rig_rects.insert(0, (None, shown.header_response.rect));
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Rig check section draws (open, with findings) and a click selects joint and time.
    #[test]
    fn rig_check_section_selects_joint_and_time() {
        let bytes = crate::check::rig::rig(Some(crate::check::rig::Defect::CandyWrapper));
        let scene = crate::scene::import_slice(&bytes, "rig.glb", None).unwrap();
        let mut state = PanelState::new(scene.summary(), Vec::new());
        state.rig_findings = crate::check::check(&scene, crate::check::Options::default());
        let i = state.rig_findings.iter().position(|f| f.code == crate::check::CANDY_WRAPPER_RISK).unwrap();
        let ctx = egui::Context::default();
        for _ in 0..2 {
            let raw = egui::RawInput {
                screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1280.0, 800.0))),
                ..Default::default()
            };
            let _ = ctx.run_ui(raw, |ui| info_panel(ui, &mut state));
        }
        state.select_finding(i);
        assert_eq!((state.weight_joint, state.weight_view, state.show_skeleton), ((0, 2), true, true));
        let (clip, t) = state.seek_requested.unwrap();
        assert_eq!(clip, 0);
        assert!((t - 2.0).abs() < 1e-3);
        state.select_finding(99);
        assert_eq!(state.rig_selected, Some(i), "an index past the list changes nothing");
        // A second click on the selected finding clears the selection (and its highlight);
        // another finding replaces it.
        state.select_finding(i);
        assert_eq!(state.rig_selected, None);
        state.select_finding(i);
        state.rig_findings.push(state.rig_findings[i].clone());
        let other = state.rig_findings.len() - 1;
        state.select_finding(other);
        assert_eq!(state.rig_selected, Some(other));
    }
}
