//! The spacing and timing chart of the selected joint ([`crate::anim::spacing`]) in a window,
//! drawn with egui_plot: the same three bands as `sinew plot` writes ([`crate::plot`]) —
//! speed, angular speed and the spacing ruler — on one linked time axis, with the key times,
//! the CUBICSPLINE tangent rates and the playhead, and a line of words per key interval.
//!
//! The chart is cached in [`SpacingView`], keyed by (clip, node, rotation blend, frame rate),
//! so an open window samples the clip only when one of those changes.

use egui_plot::{Line, MarkerShape, Plot, PlotPoints, Points, VLine};

use crate::anim::Property;
use crate::anim::sample::RotationBlend;
use crate::anim::spacing::{DEFAULT_FPS, Measure, Spacing, spacing_chart};
use crate::plot::{ANGULAR_COLOR, RULER_COLOR, SPEED_COLOR, TANGENT_COLOR, ruler};
use crate::scene::Scene;

/// What the spacing window shows and edits, and the chart made for it.
#[derive(Clone, Debug, Default)]
pub struct SpacingView {
    pub open: bool,
    /// The joint (a node) the chart is for; `None` or a node the clip does not animate
    /// picks the first node it animates.
    pub node: Option<usize>,
    /// Frames per second the clip is sampled at; 0 means [`DEFAULT_FPS`].
    pub fps: f32,
    /// Nodes with translation, rotation or scale tracks in the clip `nodes_for`: (node, name).
    pub nodes: Vec<(usize, String)>,
    pub nodes_for: Option<usize>,
    /// (clip, node, blend, fps bits) the chart was made for.
    pub made_for: Option<(usize, usize, RotationBlend, u32)>,
    /// The chart, or why there is none.
    pub chart: Option<Result<Spacing, String>>,
    /// How many charts have been computed (each one samples the whole clip).
    pub computed: usize,
}

impl SpacingView {
    /// Forgets everything made for the old scene; call it when a new file is shown (node and
    /// clip indices mean other things there).
    pub fn forget(&mut self) {
        (self.nodes_for, self.made_for, self.chart, self.node) = (None, None, None, None);
        self.nodes.clear();
    }

    /// The frame rate in use.
    pub fn fps(&self) -> f32 {
        if self.fps > 0.0 { self.fps } else { DEFAULT_FPS }
    }

    /// Lists the clip's animated nodes and remakes the chart when the clip, node, blend or
    /// frame rate changed since the last call; otherwise does nothing.
    pub fn refresh(&mut self, scene: &Scene, clip: Option<usize>, blend: RotationBlend) {
        let Some((clip, c)) = clip.and_then(|i| scene.clips.get(i).map(|c| (i, c))) else {
            (self.made_for, self.chart) = (None, None);
            return;
        };
        if self.nodes_for != Some(clip) {
            self.nodes = c.animated_nodes().into_iter().map(|n| (n, scene.nodes[n].name.clone())).collect();
            self.nodes_for = Some(clip);
        }
        if self.node.is_none_or(|n| !self.nodes.iter().any(|(m, _)| *m == n)) {
            self.node = self.nodes.first().map(|(n, _)| *n);
        }
        let Some(node) = self.node else {
            (self.made_for, self.chart) = (None, Some(Err(format!("clip {:?} animates no joint", c.name))));
            return;
        };
        let key = (clip, node, blend, self.fps().to_bits());
        if self.made_for != Some(key) {
            self.chart = Some(spacing_chart(scene, c, node, self.fps(), blend).map_err(|e| e.to_string()));
            self.made_for = Some(key);
            self.computed += 1;
        }
    }
}

fn color(c: [u8; 3]) -> egui::Color32 {
    egui::Color32::from_rgb(c[0], c[1], c[2])
}

/// The spacing window, while `view.open`: the chart of `view.node` in clip `clip` of `scene`
/// sampled with `blend`, the playhead at clip time `time`.
pub fn spacing_panel(
    ui: &mut egui::Ui,
    view: &mut SpacingView,
    scene: &Scene,
    clip: Option<usize>,
    blend: RotationBlend,
    time: f32,
) {
    if !view.open {
        return;
    }
    view.refresh(scene, clip, blend);
    let mut open = view.open;
    egui::Window::new("Spacing and timing")
        .open(&mut open)
        .default_pos([270.0, 20.0])
        .default_size([560.0, 480.0])
        .show(ui.ctx(), |ui| {
            controls(ui, view);
            match &view.chart {
                None => {
                    ui.label("Pick a clip to see its spacing.");
                }
                Some(Err(e)) => {
                    ui.colored_label(egui::Color32::from_rgb(230, 120, 90), e);
                }
                Some(Ok(s)) => chart(ui, s, time),
            }
        });
    view.open = open;
}

/// The joint list and the frame rate.
fn controls(ui: &mut egui::Ui, view: &mut SpacingView) {
    ui.horizontal(|ui| {
        ui.label("joint");
        let current =
            view.node.and_then(|n| view.nodes.iter().find(|(m, _)| *m == n)).map_or("…", |(_, s)| s.as_str());
        egui::ComboBox::from_id_salt("spacing joint").selected_text(current).show_ui(ui, |ui| {
            for (n, name) in &view.nodes {
                ui.selectable_value(&mut view.node, Some(*n), name);
            }
        });
        let mut fps = view.fps();
        ui.add(egui::DragValue::new(&mut fps).range(1.0..=240.0).speed(0.2).suffix(" fps"));
        view.fps = fps.round().clamp(1.0, 240.0);
    });
}

/// The three bands and the words per key interval.
fn chart(ui: &mut egui::Ui, s: &Spacing, time: f32) {
    let pts = |v: &[(f32, f32)], scale: f32| -> PlotPoints<'static> {
        v.iter().map(|&(t, y)| [t as f64, (y * scale) as f64]).collect()
    };
    let deg = 180.0 / std::f32::consts::PI;
    let bands: [(&str, PlotPoints, [u8; 3], bool, f32); 2] = [
        ("speed |v| (units/s)", pts(&s.speed, 1.0), SPEED_COLOR, false, 1.0),
        ("angular speed (deg/s)", pts(&s.angular_speed, deg), ANGULAR_COLOR, true, deg),
    ];
    for (name, points, c, rotation, scale) in bands {
        ui.label(egui::RichText::new(name).small());
        let (ins, outs) = tangent_markers(s, rotation, scale);
        Plot::new(name)
            .height(110.0)
            .link_axis(egui::Id::unique("spacing time"), [true, false])
            .include_y(0.0)
            .allow_scroll(false)
            .show(ui, |p| {
                key_lines(p, s, time);
                p.line(Line::new(name, points).color(color(c)).width(2.0));
                let marker = color(TANGENT_COLOR);
                p.points(
                    Points::new("in-tangent (own track, local)", ins)
                        .shape(MarkerShape::Cross)
                        .radius(4.0)
                        .color(marker),
                );
                p.points(
                    Points::new("out-tangent (own track, local)", outs)
                        .shape(MarkerShape::Circle)
                        .radius(4.0)
                        .color(marker),
                );
            });
    }
    ui.label(egui::RichText::new("spacing: in-betweens by distance (above the line), frames by time (below)").small());
    let r = ruler(s);
    Plot::new("spacing ruler")
        .height(70.0)
        .link_axis(egui::Id::unique("spacing time"), [true, false])
        .include_y(0.0)
        .include_y(1.0)
        .show_axes([true, false])
        .allow_scroll(false)
        .show(ui, |p| {
            let tick = |x: f32, y0: f64, y1: f64| PlotPoints::from(vec![[x as f64, y0], [x as f64, y1]]);
            let grey = egui::Color32::from_gray(150);
            for &t in &r.frames {
                p.line(Line::new("frames", tick(t, 0.12, 0.3)).color(grey).width(1.0));
            }
            for &(a, b) in &r.lines {
                let line = PlotPoints::from(vec![[a as f64, 0.45], [b as f64, 0.45]]);
                p.line(Line::new("keys", line).color(egui::Color32::WHITE).width(1.0));
            }
            for &t in &r.keys {
                p.line(Line::new("keys", tick(t, 0.25, 0.7)).color(egui::Color32::WHITE).width(2.0));
            }
            for &x in &r.inbetweens {
                p.line(Line::new("in-betweens", tick(x, 0.45, 0.62)).color(color(RULER_COLOR)).width(2.0));
            }
            p.vline(VLine::new("now", time).color(egui::Color32::from_rgb(240, 110, 70)));
        });
    intervals(ui, s);
}

/// Grey key verticals and the orange playhead.
fn key_lines(p: &mut egui_plot::PlotUi, s: &Spacing, time: f32) {
    for &k in &s.keys {
        p.vline(VLine::new("keys", k).color(egui::Color32::from_gray(90)).width(1.0));
    }
    p.vline(VLine::new("now", time).color(egui::Color32::from_rgb(240, 110, 70)));
}

/// CUBICSPLINE tangent rates of the rotation (or the translation) tracks: (in, out) markers.
fn tangent_markers(s: &Spacing, rotation: bool, scale: f32) -> (PlotPoints<'static>, PlotPoints<'static>) {
    let tracks = || {
        s.tangents
            .iter()
            .filter(move |t| (t.property == Property::Rotation) == rotation && t.property != Property::Scale)
    };
    let at = |rates: fn(&crate::anim::spacing::TrackTangents) -> &Vec<f32>| -> PlotPoints<'static> {
        tracks().flat_map(|t| t.times.iter().zip(rates(t)).map(|(&k, &r)| [k as f64, (r * scale) as f64])).collect()
    };
    (at(|t| &t.in_rates), at(|t| &t.out_rates))
}

/// One line of words per key interval: its times, ease and what was measured.
fn intervals(ui: &mut egui::Ui, s: &Spacing) {
    egui::CollapsingHeader::new(format!("{} key intervals", s.intervals.len())).id_salt("spacing intervals").show(
        ui,
        |ui| {
            egui::ScrollArea::vertical().max_height(140.0).show(ui, |ui| {
                for (iv, (_, _, words)) in s.intervals.iter().zip(ruler(s).labels) {
                    let what = match iv.measure {
                        Measure::Distance => format!("{:.3} units", iv.travelled),
                        Measure::Angle => format!("{:.1}°", iv.travelled.to_degrees()),
                        Measure::Still => "still".into(),
                    };
                    let n = iv.inbetweens.len();
                    ui.label(
                        egui::RichText::new(format!(
                            "{:.3}–{:.3} s · {words} · {what} · {n} in-betweens · quarters {:.2} / {:.2}",
                            iv.start, iv.end, iv.start_ratio, iv.end_ratio
                        ))
                        .small(),
                    );
                }
            });
        },
    );
}

#[cfg(test)]
mod tests {
    use glam::Vec3;

    use super::*;
    use crate::anim::{Clip, Interpolation, Keys, Track};
    use crate::scene::{Node, Transform};

    fn scene() -> Scene {
        let node = |name: &str| Node {
            name: name.into(),
            parent: None,
            children: Vec::new(),
            rest: Transform::IDENTITY,
            rest_matrix: None,
            mesh: None,
            skin: None,
        };
        let track = |node| Track {
            node,
            property: Property::Translation,
            interpolation: Interpolation::Linear,
            times: vec![0.0, 1.0],
            keys: Keys::Vec3(vec![Vec3::ZERO, Vec3::X]),
        };
        let clip = Clip { name: "c".into(), duration: 1.0, tracks: vec![track(1), track(2)] };
        Scene {
            nodes: vec![node("a"), node("b"), node("c")],
            roots: vec![0, 1, 2],
            order: vec![0, 1, 2],
            clips: vec![clip],
            ..Default::default()
        }
    }

    #[test]
    fn the_chart_is_remade_only_when_its_key_changes() {
        let s = scene();
        let mut v = SpacingView { open: true, ..Default::default() };
        v.refresh(&s, Some(0), RotationBlend::Slerp);
        assert_eq!((v.node, v.computed), (Some(1), 1), "the first animated node");
        assert_eq!(v.nodes, vec![(1, "b".to_string()), (2, "c".to_string())]);
        v.refresh(&s, Some(0), RotationBlend::Slerp);
        assert_eq!(v.computed, 1, "nothing changed: no resampling");
        v.node = Some(2);
        v.refresh(&s, Some(0), RotationBlend::Slerp);
        v.refresh(&s, Some(0), RotationBlend::Nlerp);
        v.fps = 24.0;
        v.refresh(&s, Some(0), RotationBlend::Nlerp);
        assert_eq!(v.computed, 4, "node, blend and fps each remake it");
        let Some(Ok(chart)) = &v.chart else { panic!("{:?}", v.chart) };
        assert_eq!((chart.node, chart.frames.len()), (2, 25));
        v.node = Some(0);
        v.refresh(&s, Some(0), RotationBlend::Nlerp);
        assert_eq!(v.node, Some(1), "a node the clip does not animate falls back to the first");
        v.refresh(&s, None, RotationBlend::Nlerp);
        assert!(v.chart.is_none());
    }

    #[test]
    fn the_window_draws_without_panicking() {
        let s = scene();
        let mut v = SpacingView { open: true, ..Default::default() };
        let ctx = egui::Context::default();
        let mut shapes = 0;
        for _ in 0..2 {
            let raw = egui::RawInput {
                screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(900.0, 700.0))),
                ..Default::default()
            };
            let out = ctx.run_ui(raw, |ui| spacing_panel(ui, &mut v, &s, Some(0), RotationBlend::Slerp, 0.5));
            shapes = out.shapes.len();
        }
        assert!(shapes > 0, "the open window paints");
        assert_eq!(v.computed, 1, "two frames, one chart");
        v.open = false;
        let out = ctx
            .run_ui(egui::RawInput::default(), |ui| spacing_panel(ui, &mut v, &s, Some(0), RotationBlend::Nlerp, 0.5));
        assert!(out.shapes.is_empty(), "closed: nothing painted");
        assert_eq!(v.computed, 1, "closed: nothing sampled");
        assert!(matches!(v.chart, Some(Ok(_))));
    }
}
