//! Step 3 of a frame: the egui panels, run before the items are built so their buttons act
//! on this frame. Each panel edits its part of the [`ViewerState`]; what they draw over the
//! 3D view (the arcball, the Split labels, the hovered joint's name) is painted here too.

use std::path::PathBuf;

use glam::Vec3;

use crate::playback::Playback;
use crate::ui::{self, ClipInfo, PanelState};
use crate::view::SkinningMode;

use super::shown::Shown;
use super::state::{ViewerState, rect_px, split_rects};

/// What the panels left for the rest of the frame.
pub struct PanelsOut {
    pub egui: egui::FullOutput,
    /// What the panels left free: the 3D view (points).
    pub ui_free: egui::Rect,
    /// The help overlay's rows and rectangle, when shown.
    pub help: Option<(Vec<(String, String)>, egui::Rect)>,
    /// A file the open-file window chose.
    pub open_chosen: Option<PathBuf>,
}

/// Runs every panel on `raw` input. `arcball`: the rotation drag's view rectangle and arc.
pub fn run(
    ctx: &egui::Context,
    raw: egui::RawInput,
    state: &mut ViewerState,
    shown: &Shown,
    slice: &crate::mc::slice::Slice,
    arcball: Option<([f32; 4], Vec<Vec3>)>,
) -> PanelsOut {
    let ViewerState { panel, playback, mb_panel, curves, spacing, open_dialog, mouse, .. } = state;
    let clips = &shown.clip_infos;
    let hovered = shown.hovered.map(|i| shown.model.scene.nodes[shown.markers[i].node].name.as_str());
    let (mut ui_free, mut help, mut open_chosen) = (egui::Rect::NOTHING, None, None);
    let egui = ctx.run_ui(raw, |ui| {
        ui::info_panel(ui, panel);
        seek_to_finding(panel, playback, clips);
        ui::timeline_panel(ui, clips, playback, &mut curves.open);
        let duration = playback.clip.and_then(|c| clips.get(c)).map_or(0.0, |c| c.duration);
        ui::curves::curves_bottom(ui, curves, playback.time, duration);
        // The Motion section's switch opens the chart; its window's close button closes it.
        spacing.open = panel.motion.spacing_open;
        ui::spacing::spacing_panel(ui, spacing, &shown.model.scene, playback.clip, playback.blend, playback.time);
        panel.motion.spacing_open = spacing.open;
        ui::metaballs_panel(ui, mb_panel, slice);
        ui::ik::ik_panel(ui, &mut panel.ik);
        ui_free = ui.available_rect_before_wrap();
        help = ui::help::help_overlay(ui.ctx(), &mut panel.show_help);
        open_chosen = ui::open::open_window(ui.ctx(), open_dialog);
        let joints = super::motion::lab_joints(&panel.motion.lab, (&shown.model.scene, &shown.instance), playback);
        ui::rotation_lab::lab_window(ui.ctx(), &mut panel.motion.lab, joints.as_joints());
        paint_over_view(ui, panel.skinning, ui_free, arcball.as_ref(), hovered, *mouse);
    });
    PanelsOut { egui, ui_free, help, open_chosen }
}

/// A rig-check finding clicked: show its worst pose, paused.
fn seek_to_finding(panel: &mut PanelState, playback: &mut Playback, clips: &[ClipInfo]) {
    if let Some((c, t)) = panel.seek_requested.take()
        && c < clips.len()
    {
        playback.clip = Some(c);
        playback.time = t;
        playback.playing = false;
        playback.crossfade = None;
    }
}

/// The arcball and its drag arc, the Split view labels, and the hovered joint's name.
fn paint_over_view(
    ui: &mut egui::Ui,
    skinning: SkinningMode,
    ui_free: egui::Rect,
    arcball: Option<&([f32; 4], Vec<Vec3>)>,
    hovered: Option<&str>,
    mouse: glam::Vec2,
) {
    if let Some(([x, y, w, h], arc)) = arcball {
        let ppp = ui.ctx().pixels_per_point();
        let (c, s) = (egui::pos2((x + w * 0.5) / ppp, (y + h * 0.5) / ppp), w.min(*h) * 0.5 / ppp);
        let painter = ui.painter();
        painter.circle_stroke(c, s, egui::Stroke::new(1.5, egui::Color32::from_white_alpha(90)));
        let pts: Vec<egui::Pos2> = arc.iter().map(|p| egui::pos2(c.x + p.x * s, c.y - p.y * s)).collect();
        painter.add(egui::Shape::line(pts, egui::Stroke::new(2.5, egui::Color32::from_rgb(255, 190, 60))));
    }
    let ppp = ui.ctx().pixels_per_point();
    if skinning == SkinningMode::Split {
        let r = split_rects(rect_px(ui_free, ppp), SkinningMode::Split);
        ui::view_labels(ui, &[(r[0], "LBS"), (r[1], "DQS")], ppp);
    }
    if let Some(name) = hovered {
        let at = egui::pos2(mouse.x / ppp + 14.0, mouse.y / ppp - 6.0);
        ui.painter().text(at, egui::Align2::LEFT_BOTTOM, name, egui::FontId::proportional(15.0), egui::Color32::WHITE);
    }
}
