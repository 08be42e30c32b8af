//! The curves view: for one node of the current clip, its rotation (quaternion x, y, z, w),
//! translation and scale channels over the clip, sampled with the reference sampler, with the
//! keys as dots, CUBICSPLINE tangents as handles, and the playhead. [`curves_for`] makes plain
//! data; [`curves_panel`] only paints it.

use glam::{Quat, Vec3};

use crate::anim::sample::{RotationBlend, SampleContext, sample_clip};
use crate::anim::{Clip, Interpolation, Keys, Property, Track};
use crate::scene::Transform;

/// Samples per curve over the clip.
pub const SAMPLES: usize = 240;

/// One channel group (a property) of the selected node.
#[derive(Clone, Debug, PartialEq)]
pub struct Channel {
    pub property: Property,
    pub interpolation: Interpolation,
    /// (time, components) along the clip: 4 components for rotations, 3 otherwise.
    pub samples: Vec<(f32, Vec<f32>)>,
    /// (time, components) of every key.
    pub keys: Vec<(f32, Vec<f32>)>,
    /// CUBICSPLINE only: (in-tangent, out-tangent) per key, per second.
    pub tangents: Vec<(Vec<f32>, Vec<f32>)>,
}

/// The curves of `node` in `clip`, sampled with `blend` for LINEAR rotations (the view shows
/// what the viewer plays).
pub fn curves_for(clip: &Clip, node: usize, rest: Transform, blend: RotationBlend) -> Vec<Channel> {
    let q = |q: Quat| vec![q.x, q.y, q.z, q.w];
    let v = |v: Vec3| vec![v.x, v.y, v.z];
    let mut out = Vec::new();
    for track in clip.tracks.iter().filter(|t| t.node == node && t.property != Property::Weights) {
        // One track alone, sampled into a pose of just this node.
        let single =
            Clip { name: String::new(), duration: clip.duration, tracks: vec![Track { node: 0, ..track.clone() }] };
        let mut ctx = SampleContext::new(&single);
        let mut pose = [rest];
        let samples = (0..SAMPLES)
            .map(|i| {
                let t = clip.duration * i as f32 / (SAMPLES - 1) as f32;
                pose[0] = rest;
                sample_clip(&single, t, &mut ctx, blend, &mut pose);
                let p = pose[0];
                let c = match track.property {
                    Property::Rotation => q(p.rotation),
                    Property::Translation => v(p.translation),
                    _ => v(p.scale),
                };
                (t, c)
            })
            .collect();
        let cubic = track.interpolation == Interpolation::CubicSpline;
        let entry = |i: usize| -> Vec<f32> {
            match &track.keys {
                Keys::Vec3(k) => v(k[i]),
                Keys::Quat(k) => q(k[i]),
                Keys::Scalars { .. } => Vec::new(),
            }
        };
        let keys =
            track.times.iter().enumerate().map(|(k, &t)| (t, entry(if cubic { 3 * k + 1 } else { k }))).collect();
        let tangents =
            if cubic { (0..track.times.len()).map(|k| (entry(3 * k), entry(3 * k + 2))).collect() } else { Vec::new() };
        out.push(Channel { property: track.property, interpolation: track.interpolation, samples, keys, tangents });
    }
    out.sort_by_key(|c| match c.property {
        Property::Rotation => 0,
        Property::Translation => 1,
        _ => 2,
    });
    out
}

const COLORS: [egui::Color32; 4] = [
    egui::Color32::from_rgb(235, 90, 80),
    egui::Color32::from_rgb(110, 200, 90),
    egui::Color32::from_rgb(90, 150, 240),
    egui::Color32::from_rgb(220, 220, 220),
];

/// What the curves view shows and edits: open or not, which node, and the curves the app
/// made for it (remade when the clip, node or rotation blend changes).
#[derive(Clone, Debug, Default)]
pub struct CurvesView {
    pub open: bool,
    /// Animated nodes of the current clip: (node, name), and the clip they were listed for.
    pub nodes: Vec<(usize, String)>,
    pub nodes_for: Option<usize>,
    pub node: Option<usize>,
    /// (clip, node, blend) the channels were made for.
    pub made_for: Option<(usize, usize, RotationBlend)>,
    pub channels: Vec<Channel>,
}

/// The bottom panel above the timeline, while open.
pub fn curves_bottom(ui: &mut egui::Ui, view: &mut CurvesView, time: f32, duration: f32) {
    if !view.open {
        return;
    }
    egui::Panel::bottom("curves").resizable(true).default_size(260.0).show(ui, |ui| {
        ui.horizontal(|ui| {
            ui.label("curves of");
            let current =
                view.node.and_then(|n| view.nodes.iter().find(|(m, _)| *m == n)).map_or("…", |(_, s)| s.as_str());
            egui::ComboBox::from_id_salt("curves node").selected_text(current).show_ui(ui, |ui| {
                for (n, name) in &view.nodes {
                    ui.selectable_value(&mut view.node, Some(*n), name);
                }
            });
        });
        egui::ScrollArea::vertical().show(ui, |ui| {
            let title = view.node.map_or(String::new(), |n| format!("node {n}"));
            curves_panel(ui, &title, &view.channels, time, duration);
        });
    });
}

/// Paints `channels` one above the other, the playhead at `time` of `duration`.
pub fn curves_panel(ui: &mut egui::Ui, title: &str, channels: &[Channel], time: f32, duration: f32) {
    ui.label(egui::RichText::new(title).strong());
    if channels.is_empty() {
        ui.label("This node has no rotation, translation or scale track in this clip.");
        return;
    }
    for ch in channels {
        let name = match ch.property {
            Property::Rotation => "rotation (x y z w)",
            Property::Translation => "translation (x y z)",
            _ => "scale (x y z)",
        };
        let (lo, hi) = ch
            .samples
            .iter()
            .chain(&ch.keys)
            .flat_map(|(_, c)| c.iter().copied())
            .fold((f32::MAX, f32::MIN), |(a, b), x| (a.min(x), b.max(x)));
        let pad = ((hi - lo) * 0.08).max(1e-3);
        let (lo, hi) = (lo - pad, hi + pad);
        ui.horizontal(|ui| {
            ui.label(egui::RichText::new(format!("{name} · {:?}", ch.interpolation)).small());
            ui.label(egui::RichText::new(format!("{lo:.3} … {hi:.3}")).small().weak());
        });
        let width = ui.available_width().max(100.0);
        let (rect, _) = ui.allocate_exact_size(egui::vec2(width, 70.0), egui::Sense::hover());
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 2.0, egui::Color32::from_gray(28));
        let d = duration.max(1e-6);
        let at = |t: f32, y: f32| {
            egui::pos2(
                rect.left() + (t / d).clamp(0.0, 1.0) * rect.width(),
                rect.bottom() - (y - lo) / (hi - lo) * rect.height(),
            )
        };
        let comps = ch.samples.first().map_or(0, |(_, c)| c.len());
        for c in 0..comps {
            let pts: Vec<egui::Pos2> = ch.samples.iter().map(|(t, v)| at(*t, v[c])).collect();
            painter.add(egui::Shape::line(pts, egui::Stroke::new(1.5, COLORS[c])));
            for (k, (t, v)) in ch.keys.iter().enumerate() {
                painter.circle_filled(at(*t, v[c]), 2.5, COLORS[c]);
                // CUBICSPLINE handles: a third of the neighbouring interval along each tangent.
                if let Some((tin, tout)) = ch.tangents.get(k) {
                    let before = if k > 0 { (t - ch.keys[k - 1].0) / 3.0 } else { 0.0 };
                    let after = ch.keys.get(k + 1).map_or(0.0, |n| (n.0 - t) / 3.0);
                    let stroke = egui::Stroke::new(1.0, COLORS[c].gamma_multiply(0.6));
                    painter.line_segment([at(t - before, v[c] - tin[c] * before), at(*t, v[c])], stroke);
                    painter.line_segment([at(*t, v[c]), at(t + after, v[c] + tout[c] * after)], stroke);
                }
            }
        }
        let x = at(time, lo).x;
        painter.line_segment(
            [egui::pos2(x, rect.top()), egui::pos2(x, rect.bottom())],
            egui::Stroke::new(1.5, egui::Color32::from_rgb(240, 110, 70)),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curves_are_the_sampler_over_the_clip_with_keys_and_tangents() {
        let times = vec![0.0f32, 1.0, 2.0];
        let values = [Vec3::ZERO, Vec3::new(1.0, 2.0, 0.0), Vec3::new(0.0, 1.0, 3.0)];
        // CUBICSPLINE: (in, value, out) per key.
        let keys: Vec<Vec3> = values.iter().flat_map(|&v| [Vec3::X, v, Vec3::Y]).collect();
        let clip = Clip {
            name: "c".into(),
            duration: 2.0,
            tracks: vec![Track {
                node: 3,
                property: Property::Translation,
                interpolation: Interpolation::CubicSpline,
                times,
                keys: Keys::Vec3(keys),
            }],
        };
        let ch = curves_for(&clip, 3, Transform::IDENTITY, RotationBlend::Slerp);
        assert_eq!(ch.len(), 1);
        let c = &ch[0];
        assert_eq!(c.samples.len(), SAMPLES);
        assert_eq!(c.keys, vec![(0.0, vec![0.0, 0.0, 0.0]), (1.0, vec![1.0, 2.0, 0.0]), (2.0, vec![0.0, 1.0, 3.0])]);
        assert_eq!(c.tangents[1], (vec![1.0, 0.0, 0.0], vec![0.0, 1.0, 0.0]));
        // The samples are the sampler's: the curve passes through the keys at their times.
        let (t, v) = &c.samples[SAMPLES - 1];
        assert_eq!((*t, v.clone()), (2.0, vec![0.0, 1.0, 3.0]));
        assert!(curves_for(&clip, 2, Transform::IDENTITY, RotationBlend::Slerp).is_empty(), "other nodes have none");
    }
}
