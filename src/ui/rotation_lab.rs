//! The rotation lab: two orientations interpolated by every method — the paths of the
//! joint's axes on a sphere, the angular speed over t, the determinant and orthogonality
//! error of the matrix result — and a gimbal: an orientation as Euler angles in a chosen
//! order, three rings, and which degree of freedom gimbal lock takes away.

use std::f64::consts::PI;

use glam::{DMat3, DQuat, DVec3, Quat};

use crate::anim::euler::{self, EulerOrder};
use crate::anim::rotation_lab::{self, Gimbal, Lab};
use crate::anim::sample::RotationBlend;

/// Within this many degrees of ±90° the middle ring counts as locked.
pub const LOCK_TOLERANCE_DEG: f64 = 1.0;
/// Samples of t the lab runs.
const SAMPLES: usize = 41;

/// What the lab edits: the two orientations (Euler XYZ, degrees), the methods shown, the
/// current t, and the gimbal's order and angles (degrees).
#[derive(Clone, Debug, PartialEq)]
pub struct LabView {
    pub open: bool,
    pub a_deg: [f64; 3],
    pub b_deg: [f64; 3],
    pub t: f64,
    pub shown: Vec<RotationBlend>,
    pub order: EulerOrder,
    pub gimbal_deg: [f64; 3],
    /// Ring being dragged, and the last angle change a drag made (ring, degrees): what a
    /// window test reads back.
    pub dragging: Option<usize>,
    /// Where each ring was last drawn (points, outer first): what a drag is tested against.
    pub ring_curves: Vec<Vec<egui::Pos2>>,
    cache: Option<([f64; 3], [f64; 3], Lab)>,
}

impl Default for LabView {
    fn default() -> Self {
        // The lecture's example: from the identity to 90° about X.
        Self {
            open: false,
            a_deg: [0.0; 3],
            b_deg: [90.0, 0.0, 0.0],
            t: 0.5,
            shown: vec![RotationBlend::Slerp, RotationBlend::Nlerp, RotationBlend::Matrix],
            order: EulerOrder::Xyz,
            gimbal_deg: [20.0, 40.0, 10.0],
            dragging: None,
            ring_curves: Vec::new(),
            cache: None,
        }
    }
}

/// A colour per method, stable across frames.
fn color(blend: RotationBlend) -> egui::Color32 {
    let i = RotationBlend::ALL.iter().position(|&b| b == blend).unwrap_or(0);
    const PALETTE: [egui::Color32; 6] = [
        egui::Color32::from_rgb(255, 200, 60),
        egui::Color32::from_rgb(90, 200, 255),
        egui::Color32::from_rgb(255, 90, 120),
        egui::Color32::from_rgb(120, 230, 120),
        egui::Color32::from_rgb(200, 140, 255),
        egui::Color32::from_rgb(255, 150, 60),
    ];
    PALETTE[i % PALETTE.len()]
}

fn quat_deg(order: EulerOrder, deg: [f64; 3]) -> DQuat {
    euler::to_quat(order, deg.map(f64::to_radians))
}

/// The lab's window, while open.
pub fn lab_window(ctx: &egui::Context, view: &mut LabView) {
    let mut open = view.open;
    egui::Window::new("Rotation lab").open(&mut open).default_width(520.0).show(ctx, |ui| {
        interpolation_section(ui, view);
        ui.separator();
        gimbal_section(ui, view);
    });
    view.open = open;
}

fn interpolation_section(ui: &mut egui::Ui, view: &mut LabView) {
    ui.label(egui::RichText::new("Interpolating two orientations").strong());
    for (label, deg) in [("A (XYZ °)", &mut view.a_deg), ("B (XYZ °)", &mut view.b_deg)] {
        ui.horizontal(|ui| {
            ui.label(label);
            for d in deg.iter_mut() {
                ui.add(egui::DragValue::new(d).range(-180.0..=180.0).speed(1.0));
            }
        });
    }
    ui.horizontal_wrapped(|ui| {
        for blend in RotationBlend::ALL {
            let mut on = view.shown.contains(&blend);
            if ui.checkbox(&mut on, egui::RichText::new(blend.name()).color(color(blend))).changed() {
                view.shown.retain(|&b| b != blend);
                if on {
                    view.shown.push(blend);
                }
            }
        }
    });
    ui.add(egui::Slider::new(&mut view.t, 0.0..=1.0).text("t"));
    let stale = view.cache.as_ref().is_none_or(|(a, b, _)| *a != view.a_deg || *b != view.b_deg);
    if stale {
        let (a, b) = (quat_deg(EulerOrder::Xyz, view.a_deg), quat_deg(EulerOrder::Xyz, view.b_deg));
        let q = |q: DQuat| Quat::from_xyzw(q.x as f32, q.y as f32, q.z as f32, q.w as f32);
        view.cache =
            rotation_lab::run(q(a), q(b), SAMPLES, &RotationBlend::ALL).ok().map(|l| (view.a_deg, view.b_deg, l));
    }
    let Some((_, _, lab)) = &view.cache else { return };
    ui.horizontal(|ui| {
        sphere(ui, lab, &view.shown, view.t);
        speed_plot(ui, lab, &view.shown);
    });
    numbers(ui, lab, &view.shown, view.t);
}

/// Orthographic view of the unit sphere, turned so all three axes show.
fn project(p: DVec3) -> egui::Vec2 {
    let r = DMat3::from_rotation_x(-0.45) * DMat3::from_rotation_y(0.6);
    let q = r * p;
    egui::vec2(q.x as f32, -q.y as f32)
}

/// The paths of the rotated X, Y and Z axes' tips, per method (matrix lerp's columns shrink
/// inside the sphere), and where each is at t.
fn sphere(ui: &mut egui::Ui, lab: &Lab, shown: &[RotationBlend], t: f64) {
    let (rect, _) = ui.allocate_exact_size(egui::vec2(220.0, 220.0), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    let (c, s) = (rect.center(), rect.width() * 0.45);
    painter.circle_stroke(c, s, egui::Stroke::new(1.0, egui::Color32::from_gray(90)));
    let k = ((t * (lab.t.len() - 1) as f64).round() as usize).min(lab.t.len() - 1);
    for m in lab.methods.iter().filter(|m| shown.contains(&m.blend)) {
        for axis in 0..3 {
            let pts: Vec<egui::Pos2> = m.axes.iter().map(|a| c + project(a[axis]) * s).collect();
            painter.add(egui::Shape::line(pts.clone(), egui::Stroke::new(1.5, color(m.blend))));
            painter.circle_filled(pts[k], 3.0, color(m.blend));
        }
    }
    for (axis, name) in [(DVec3::X, "x"), (DVec3::Y, "y"), (DVec3::Z, "z")] {
        let at = c + project(axis) * (s * 1.08);
        painter.text(at, egui::Align2::CENTER_CENTER, name, egui::FontId::proportional(12.0), egui::Color32::GRAY);
    }
}

/// Angular speed over t (radians per unit t): flat for slerp, not for nlerp; the dashed line
/// is the total angle (slerp's constant speed).
fn speed_plot(ui: &mut egui::Ui, lab: &Lab, shown: &[RotationBlend]) {
    let (rect, _) = ui.allocate_exact_size(egui::vec2(260.0, 220.0), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_stroke(rect, 2.0, egui::Stroke::new(1.0, egui::Color32::from_gray(70)), egui::StrokeKind::Inside);
    let traces: Vec<_> = lab.methods.iter().filter(|m| shown.contains(&m.blend)).collect();
    let top = traces.iter().flat_map(|m| m.angular_speed.iter().copied()).fold(lab.total_angle, f64::max) * 1.15;
    let top = top.max(1e-6);
    let at = |t: f64, v: f64| {
        egui::pos2(
            rect.left() + 6.0 + (t as f32) * (rect.width() - 12.0),
            rect.bottom() - 16.0 - (v / top) as f32 * (rect.height() - 28.0),
        )
    };
    let flat = egui::Stroke::new(1.0, egui::Color32::from_gray(110));
    painter.add(egui::Shape::dashed_line(&[at(0.0, lab.total_angle), at(1.0, lab.total_angle)], flat, 4.0, 4.0));
    for m in traces {
        let pts: Vec<egui::Pos2> =
            m.angular_speed.iter().enumerate().map(|(i, &v)| at((lab.t[i] + lab.t[i + 1]) * 0.5, v)).collect();
        painter.add(egui::Shape::line(pts, egui::Stroke::new(1.5, color(m.blend))));
    }
    let label = egui::FontId::proportional(11.0);
    painter.text(
        rect.left_bottom() + egui::vec2(6.0, -2.0),
        egui::Align2::LEFT_BOTTOM,
        "t = 0",
        label.clone(),
        egui::Color32::GRAY,
    );
    painter.text(
        rect.right_bottom() + egui::vec2(-6.0, -2.0),
        egui::Align2::RIGHT_BOTTOM,
        "1",
        label.clone(),
        egui::Color32::GRAY,
    );
    painter.text(
        rect.left_top() + egui::vec2(6.0, 4.0),
        egui::Align2::LEFT_TOP,
        "angular speed (rad per unit t)",
        label,
        egui::Color32::GRAY,
    );
}

/// At t: each method's determinant, orthogonality error and angle off slerp.
fn numbers(ui: &mut egui::Ui, lab: &Lab, shown: &[RotationBlend], t: f64) {
    let k = ((t * (lab.t.len() - 1) as f64).round() as usize).min(lab.t.len() - 1);
    egui::Grid::new("lab-numbers").striped(true).show(ui, |ui| {
        for h in ["method", "det", "|MtM − I|", "off slerp °"] {
            ui.label(egui::RichText::new(h).strong());
        }
        ui.end_row();
        for m in lab.methods.iter().filter(|m| shown.contains(&m.blend)) {
            ui.label(egui::RichText::new(m.blend.name()).color(color(m.blend)));
            ui.label(format!("{:.3}", m.det[k]));
            ui.label(format!("{:.3}", m.orthogonality_error[k]));
            ui.label(format!("{:.2}", m.off_slerp[k].to_degrees()));
            ui.end_row();
        }
    });
}

/// The gimbal: the order, an angle per ring (dragging a ring turns that angle only), the
/// rings drawn nested (outer: the first axis), and the lost degree of freedom when locked.
fn gimbal_section(ui: &mut egui::Ui, view: &mut LabView) {
    ui.label(egui::RichText::new("Gimbal").strong());
    ui.horizontal(|ui| {
        egui::ComboBox::from_id_salt("gimbal-order").selected_text(view.order.name()).show_ui(ui, |ui| {
            for o in EulerOrder::ALL {
                ui.selectable_value(&mut view.order, o, o.name());
            }
        });
        let axes = view.order.axes();
        for (d, axis) in view.gimbal_deg.iter_mut().zip(axes) {
            ui.add(egui::DragValue::new(d).range(-180.0..=180.0).speed(1.0).prefix(format!("{axis} ")));
        }
    });
    let gimbal = Gimbal::from_angles(view.order, view.gimbal_deg.map(f64::to_radians), LOCK_TOLERANCE_DEG.to_radians());
    rings(ui, view, &gimbal);
    match &gimbal.lock {
        Some(lost) => ui.colored_label(egui::Color32::from_rgb(255, 120, 100), lost.describe()),
        None => {
            ui.label(format!("no lock: the middle angle is {:.1}° from ±90°", (90.0 - view.gimbal_deg[1].abs()).abs()))
        }
    };
}

/// Ring `k`'s axis in world space: the first ring turns about its axis, the second about its
/// axis carried by the first angle, the third carried by the first two.
pub fn ring_axes(order: EulerOrder, angles: [f64; 3]) -> [DVec3; 3] {
    let [a0, a1, a2] = order.axes().map(|a| a.unit());
    let r0 = DQuat::from_axis_angle(a0, angles[0]);
    let r1 = r0 * DQuat::from_axis_angle(a1, angles[1]);
    [a0, r0 * a1, r1 * a2]
}

fn rings(ui: &mut egui::Ui, view: &mut LabView, gimbal: &Gimbal) {
    let (rect, response) = ui.allocate_exact_size(egui::vec2(220.0, 220.0), egui::Sense::drag());
    let painter = ui.painter_at(rect);
    let c = rect.center();
    let axes = ring_axes(gimbal.order, gimbal.angles);
    let radii = [100.0f32, 82.0, 64.0];
    let colors = [
        egui::Color32::from_rgb(255, 90, 90),
        egui::Color32::from_rgb(90, 230, 90),
        egui::Color32::from_rgb(90, 150, 255),
    ];
    let mut curves = Vec::new();
    for k in 0..3 {
        let n = axes[k];
        let u = n.any_orthonormal_vector();
        let v = n.cross(u);
        let pts: Vec<egui::Pos2> = (0..=64)
            .map(|i| {
                let a = i as f64 / 64.0 * 2.0 * PI;
                c + project(u * a.cos() + v * a.sin()) * radii[k]
            })
            .collect();
        let width = if view.dragging == Some(k) { 4.0 } else { 2.5 };
        painter.add(egui::Shape::line(pts.clone(), egui::Stroke::new(width, colors[k])));
        curves.push(pts);
    }
    if response.drag_started()
        && let Some(p) = ui.input(|i| i.pointer.press_origin())
    {
        // The ring under the point where the button went down.
        view.dragging = nearest_ring(&curves, p).filter(|(_, d)| *d < 10.0).map(|(k, _)| k);
    }
    if let Some(k) = view.dragging {
        // Horizontal drag turns the ring: a degree per pixel.
        view.gimbal_deg[k] = (view.gimbal_deg[k] + response.drag_delta().x as f64).clamp(-180.0, 180.0);
    }
    if response.drag_stopped() {
        view.dragging = None;
    }
    view.ring_curves = curves;
}

/// The ring whose drawn curve passes nearest `p`, and how near (points).
fn nearest_ring(curves: &[Vec<egui::Pos2>], p: egui::Pos2) -> Option<(usize, f32)> {
    curves
        .iter()
        .enumerate()
        .map(|(k, pts)| (k, pts.iter().map(|q| q.distance(p)).fold(f32::INFINITY, f32::min)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One frame of the lab's window with `events`, in a 1280×800 screen.
    fn frame(ctx: &egui::Context, view: &mut LabView, events: Vec<egui::Event>) {
        let raw = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1280.0, 800.0))),
            events,
            ..Default::default()
        };
        let _ = ctx.run_ui(raw, |ui| lab_window(ui.ctx(), view));
    }

    /// A point of ring `k`'s curve at least 14 points from every other ring's.
    fn grab_point(curves: &[Vec<egui::Pos2>], k: usize) -> egui::Pos2 {
        *curves[k]
            .iter()
            .find(|p| {
                curves
                    .iter()
                    .enumerate()
                    .filter(|(j, _)| *j != k)
                    .all(|(_, c)| c.iter().all(|q| q.distance(**p) > 14.0))
            })
            .expect("a free stretch of the ring")
    }

    #[test]
    fn a_drag_on_a_gimbal_ring_changes_only_that_angle() {
        for k in 0..3 {
            let ctx = egui::Context::default();
            let mut view = LabView { open: true, ..LabView::default() };
            frame(&ctx, &mut view, Vec::new());
            frame(&ctx, &mut view, Vec::new());
            let before = view.gimbal_deg;
            let p = grab_point(&view.ring_curves, k);
            let button = |pressed, pos| egui::Event::PointerButton {
                pos,
                button: egui::PointerButton::Primary,
                pressed,
                modifiers: Default::default(),
            };
            frame(&ctx, &mut view, vec![egui::Event::PointerMoved(p), button(true, p)]);
            let mut at = p;
            for _ in 0..6 {
                at += egui::vec2(5.0, 0.0);
                frame(&ctx, &mut view, vec![egui::Event::PointerMoved(at)]);
            }
            frame(&ctx, &mut view, vec![button(false, at)]);
            let after = view.gimbal_deg;
            for j in 0..3 {
                if j == k {
                    assert!(
                        (after[j] - before[j]).abs() > 10.0,
                        "ring {k}: its angle moved only {before:?} → {after:?}"
                    );
                } else {
                    assert_eq!(after[j], before[j], "ring {k}'s drag changed angle {j}: {before:?} → {after:?}");
                }
            }
            assert_eq!(view.dragging, None, "the drag did not end");
        }
    }

    #[test]
    fn at_the_middle_angle_90_degrees_the_first_and_last_rings_share_an_axis() {
        for order in EulerOrder::ALL {
            let locked = ring_axes(order, [0.4, std::f64::consts::FRAC_PI_2, -0.3]);
            assert!(locked[0].cross(locked[2]).length() < 1e-12, "{order:?}: {locked:?}");
            let free = ring_axes(order, [0.4, 1.0, -0.3]);
            assert!(free[0].cross(free[2]).length() > 0.1, "{order:?}");
        }
    }
}
