//! The timeline panel: clip, play/pause, loop, speed, a scrubber with the clip's key times as
//! ticks, frame stepping, and the rotation-blend teaching switch. Edits only [`Playback`].

use crate::anim::Clip;
use crate::anim::euler::EulerOrder;
use crate::anim::sample::RotationBlend;
use crate::playback::{MAX_SPEED, MIN_SPEED, Playback};

/// What the timeline shows about one clip (computed once per model).
#[derive(Clone, Debug)]
pub struct ClipInfo {
    pub name: String,
    pub duration: f32,
    /// Distinct key times of all tracks, sorted.
    pub key_times: Vec<f32>,
}

impl ClipInfo {
    pub fn new(clip: &Clip) -> Self {
        let mut key_times: Vec<f32> = clip.tracks.iter().flat_map(|t| t.times.iter().copied()).collect();
        key_times.sort_by(f32::total_cmp);
        key_times.dedup_by(|a, b| (*a - *b).abs() < 1e-5);
        Self { name: clip.name.clone(), duration: clip.duration, key_times }
    }
}

/// The bottom panel. Does nothing visible for a model without clips beyond saying so.
pub fn timeline_panel(ui: &mut egui::Ui, clips: &[ClipInfo], playback: &mut Playback, curves_open: &mut bool) {
    egui::Panel::bottom("timeline").show(ui, |ui| {
        ui.add_space(4.0);
        if clips.is_empty() {
            ui.label("This model has no animation.");
            ui.add_space(4.0);
            return;
        }
        let current = playback.clip.unwrap_or(0).min(clips.len() - 1);
        ui.horizontal(|ui| {
            egui::ComboBox::from_id_salt("clip").selected_text(&clips[current].name).show_ui(ui, |ui| {
                for (i, c) in clips.iter().enumerate() {
                    if ui.selectable_label(i == current, format!("{}  ({:.2} s)", c.name, c.duration)).clicked() {
                        playback.clip = Some(i);
                        playback.time = 0.0;
                    }
                }
            });
            let duration = clips[playback.clip.unwrap_or(0).min(clips.len() - 1)].duration;
            if ui.button("< frame").on_hover_text("one frame back").clicked() {
                playback.step(-1, duration);
            }
            let label = if playback.playing { "pause" } else { "play" };
            if ui.button(label).on_hover_text("space").clicked() {
                playback.toggle(duration);
            }
            if ui.button("frame >").on_hover_text("one frame forward").clicked() {
                playback.step(1, duration);
            }
            ui.checkbox(&mut playback.looping, "loop");
            ui.add(egui::Slider::new(&mut playback.speed, MIN_SPEED..=MAX_SPEED).text("speed").fixed_decimals(2));
            if ui.small_button("1×").clicked() {
                playback.speed = 1.0;
            }
            ui.separator();
            ui.checkbox(curves_open, "curves").on_hover_text("the selected node's channels over the clip");
        });
        // Its own row: six choices and an order do not fit beside the transport.
        ui.horizontal(|ui| blend_choice(ui, &mut playback.blend));
        let info = &clips[playback.clip.unwrap_or(0).min(clips.len() - 1)];
        scrubber(ui, info, playback);
        if clips.len() > 1 {
            blend_row(ui, clips, playback);
        }
        ui.add_space(4.0);
    });
}

/// The rotation-blend teaching switch.
fn blend_choice(ui: &mut egui::Ui, blend: &mut RotationBlend) {
    ui.label("rotation blend:");
    ui.radio_value(blend, RotationBlend::Slerp, "slerp").on_hover_text("correct: constant speed, unit length");
    ui.radio_value(blend, RotationBlend::Nlerp, "nlerp").on_hover_text("normalized lerp: uneven speed");
    ui.radio_value(blend, RotationBlend::Lerp, "lerp").on_hover_text("raw lerp: the mesh shrinks between distant keys");
    ui.radio_value(blend, RotationBlend::Squad, "squad")
        .on_hover_text("Shoemake's spherical spline through the keys: smooth across keys, not glTF's curve");
    ui.radio_value(blend, RotationBlend::Matrix, "matrix").on_hover_text(
        "the keys' rotation matrices lerped entry by entry, not re-orthonormalized: the mesh shears and shrinks",
    );
    euler_choice(ui, blend);
}

/// Euler-angle lerp: a radio button, and the order it decomposes in.
fn euler_choice(ui: &mut egui::Ui, blend: &mut RotationBlend) {
    let order = match *blend {
        RotationBlend::Euler(o) => o,
        _ => EulerOrder::default(),
    };
    let selected = matches!(*blend, RotationBlend::Euler(_));
    if ui
        .radio(selected, "euler")
        .on_hover_text(
            "Euler angles lerped one by one (intrinsic, XYZ = Rx·Ry·Rz): not the shortest path, wild near gimbal lock",
        )
        .clicked()
    {
        *blend = RotationBlend::Euler(order);
    }
    egui::ComboBox::from_id_salt("euler order").selected_text(order.to_string()).width(52.0).show_ui(ui, |ui| {
        for o in EulerOrder::ALL {
            if ui.selectable_label(selected && o == order, o.to_string()).clicked() {
                *blend = RotationBlend::Euler(o);
            }
        }
    });
}

/// Crossfade to another clip, and extra clip layers with blend weights.
fn blend_row(ui: &mut egui::Ui, clips: &[ClipInfo], playback: &mut Playback) {
    ui.horizontal(|ui| {
        let current = playback.clip.unwrap_or(0);
        egui::ComboBox::from_id_salt("crossfade").selected_text("crossfade to…").show_ui(ui, |ui| {
            for (i, c) in clips.iter().enumerate().filter(|&(i, _)| i != current) {
                if ui.selectable_label(false, &c.name).clicked() {
                    playback.crossfade_to(i, playback.fade_seconds);
                }
            }
        });
        ui.add(egui::Slider::new(&mut playback.fade_seconds, 0.05..=3.0).text("s fade").fixed_decimals(2));
        if let Some(f) = playback.crossfade {
            ui.label(format!("fading from {} ({:.0}%)", clips[f.from].name, 100.0 * (1.0 - f.weight())));
        }
        ui.separator();
        let mut remove = None;
        for (k, (clip, weight)) in playback.layers.iter_mut().enumerate() {
            egui::ComboBox::from_id_salt(("layer", k)).selected_text(&clips[*clip].name).show_ui(ui, |ui| {
                for (i, c) in clips.iter().enumerate() {
                    ui.selectable_value(clip, i, &c.name);
                }
            });
            ui.add(egui::Slider::new(weight, 0.0..=1.0).fixed_decimals(2)).on_hover_text("blend weight of this layer");
            if ui.small_button("✕").clicked() {
                remove = Some(k);
            }
        }
        if let Some(k) = remove {
            playback.layers.remove(k);
        }
        if playback.layers.len() < 4 && ui.button("+ blend layer").clicked() {
            let other = (current + 1) % clips.len();
            playback.layers.push((other, 0.5));
        }
        if !playback.layers.is_empty() {
            ui.checkbox(&mut playback.sync_layers, "sync")
                .on_hover_text("layers play at the same phase (time warping)");
        }
    });
}

/// A bar the width of the panel: key ticks, the playhead, and click/drag to seek.
fn scrubber(ui: &mut egui::Ui, info: &ClipInfo, playback: &mut Playback) {
    ui.horizontal(|ui| {
        ui.monospace(format!("{:6.3} / {:.3} s", playback.time, info.duration));
        let width = ui.available_width().max(50.0);
        let (rect, response) = ui.allocate_exact_size(egui::vec2(width, 26.0), egui::Sense::click_and_drag());
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 3.0, egui::Color32::from_gray(32));
        let d = info.duration.max(1e-6);
        let x_of = |t: f32| rect.left() + (t / d).clamp(0.0, 1.0) * rect.width();
        // Ticks: thinned to one per pixel column so long clips stay cheap to draw.
        let mut last_x = f32::NEG_INFINITY;
        for &t in &info.key_times {
            let x = x_of(t);
            if x - last_x < 1.0 {
                continue;
            }
            last_x = x;
            painter.line_segment(
                [egui::pos2(x, rect.bottom() - 8.0), egui::pos2(x, rect.bottom() - 2.0)],
                egui::Stroke::new(1.0, egui::Color32::from_gray(140)),
            );
        }
        let px = x_of(playback.time);
        painter.line_segment(
            [egui::pos2(px, rect.top()), egui::pos2(px, rect.bottom())],
            egui::Stroke::new(2.0, egui::Color32::from_rgb(240, 110, 70)),
        );
        if let Some(pos) = response.interact_pointer_pos()
            && (response.dragged() || response.clicked())
        {
            playback.time = ((pos.x - rect.left()) / rect.width()).clamp(0.0, 1.0) * info.duration;
            playback.playing = false;
        }
        response.on_hover_text(format!("{} keys; click or drag to seek", info.key_times.len()));
    });
}
