//! The rotation lab: two orientations interpolated by every method — the paths of the
//! joint's axes on a sphere, the angular speed over t, the determinant and orthogonality
//! error of the matrix result — and a gimbal: an orientation as Euler angles in a chosen
//! order, three rings, and which degree of freedom gimbal lock takes away. With a joint
//! chosen, the gimbal shows that joint's current local rotation and a ring drag turns the joint
//! itself (a pose override on the shown character, [`GimbalOverride`]).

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
    /// The joint (node) the gimbal acts on; None: the lab's own orientation.
    pub joint: Option<usize>,
    /// The rotation a ring drag gave the joint, kept over the animation until released.
    pub pose_override: Option<GimbalOverride>,
    cache: Option<([f64; 3], [f64; 3], Lab)>,
}

/// A joint's local rotation set from the gimbal's Euler angles (radians, in `order`) over
/// whatever poses the character: what the 3D view, the trails and the ghosts then show.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GimbalOverride {
    pub node: usize,
    pub order: EulerOrder,
    pub angles: [f64; 3],
}

impl GimbalOverride {
    /// The local rotation these angles make (see [`euler::to_quat`]).
    pub fn rotation(&self) -> Quat {
        let q = euler::to_quat(self.order, self.angles);
        Quat::from_xyzw(q.x as f32, q.y as f32, q.z as f32, q.w as f32).normalize()
    }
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
            joint: None,
            pose_override: None,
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

/// The joints the gimbal can act on, and the chosen one's local rotation in this frame's pose.
#[derive(Clone, Copy, Debug, Default)]
pub struct LabJoints<'a> {
    /// (node, name) of every joint.
    pub joints: &'a [(usize, String)],
    /// The chosen joint's current local rotation (after any override).
    pub current: Option<Quat>,
    /// Its rotation keys around the timeline's time (the clip's keys before and after it).
    pub keys: Option<(Quat, Quat)>,
}

impl LabView {
    /// Follows the chosen joint: with no override, the gimbal shows the joint's `current`
    /// local rotation decomposed in the chosen order; an override shows its own angles (kept
    /// as dragged, not re-decomposed, so a drag through ±90° goes on smoothly).
    pub fn follow_joint(&mut self, current: Option<Quat>) {
        if self.pose_override.is_some_and(|o| Some(o.node) != self.joint) {
            self.pose_override = None;
        }
        match (self.pose_override, self.joint, current) {
            (Some(o), _, _) => self.gimbal_deg = o.angles.map(f64::to_degrees),
            (None, Some(_), Some(q)) => {
                let q = DQuat::from_xyzw(q.x as f64, q.y as f64, q.z as f64, q.w as f64);
                self.gimbal_deg = euler::from_quat(self.order, q).map(f64::to_degrees);
            }
            _ => {}
        }
    }

    /// Turns ring `ring` (0: the first axis of the order) by `delta_deg`, the other two angles
    /// unchanged: what a drag on that ring does. With a joint chosen this sets the joint's
    /// pose override to the gimbal's new angles.
    pub fn turn_ring(&mut self, ring: usize, delta_deg: f64) {
        let Some(a) = self.gimbal_deg.get_mut(ring) else { return };
        *a = (*a + delta_deg).clamp(-180.0, 180.0);
        if let Some(node) = self.joint {
            let angles = self.gimbal_deg.map(f64::to_radians);
            self.pose_override = Some(GimbalOverride { node, order: self.order, angles });
        }
    }

    /// A new order: an override keeps its rotation, now written in the new order's angles.
    pub fn set_order(&mut self, order: EulerOrder) {
        if order == self.order {
            return;
        }
        self.order = order;
        if let Some(o) = &mut self.pose_override {
            *o = GimbalOverride { order, angles: euler::from_quat(order, euler::to_quat(o.order, o.angles)), ..*o };
            self.gimbal_deg = o.angles.map(f64::to_degrees);
        }
    }

    /// A and B set to two orientations (written as XYZ degrees, as the fields show them).
    pub fn set_keys(&mut self, a: Quat, b: Quat) {
        let deg = |q: Quat| {
            let q = DQuat::from_xyzw(q.x as f64, q.y as f64, q.z as f64, q.w as f64);
            euler::from_quat(EulerOrder::Xyz, q).map(f64::to_degrees)
        };
        (self.a_deg, self.b_deg) = (deg(a), deg(b));
    }

    /// The gimbal as the panel shows it.
    pub fn gimbal(&self) -> Gimbal {
        Gimbal::from_angles(self.order, self.gimbal_deg.map(f64::to_radians), LOCK_TOLERANCE_DEG.to_radians())
    }
}

/// The lab's window, while open; `joints`: what the gimbal can act on.
pub fn lab_window(ctx: &egui::Context, view: &mut LabView, joints: LabJoints) {
    let mut open = view.open;
    view.follow_joint(joints.current);
    egui::Window::new("Rotation lab").open(&mut open).default_width(520.0).show(ctx, |ui| {
        if let Some((a, b)) = joints.keys
            && ui
                .button("A, B: the joint's keys around now")
                .on_hover_text(
                    "interpolate the chosen joint's own two rotation keys either side of the timeline's time",
                )
                .clicked()
        {
            view.set_keys(a, b);
        }
        interpolation_section(ui, view);
        ui.separator();
        gimbal_section(ui, view, joints.joints);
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
fn gimbal_section(ui: &mut egui::Ui, view: &mut LabView, joints: &[(usize, String)]) {
    ui.label(egui::RichText::new("Gimbal").strong());
    joint_row(ui, view, joints);
    ui.horizontal(|ui| {
        let mut order = view.order;
        egui::ComboBox::from_id_salt("gimbal-order").selected_text(order.name()).show_ui(ui, |ui| {
            for o in EulerOrder::ALL {
                ui.selectable_value(&mut order, o, o.name());
            }
        });
        view.set_order(order);
        let axes = view.order.axes();
        for (k, axis) in axes.into_iter().enumerate() {
            let mut d = view.gimbal_deg[k];
            let r = ui.add(egui::DragValue::new(&mut d).range(-180.0..=180.0).speed(1.0).prefix(format!("{axis} ")));
            if r.changed() {
                view.turn_ring(k, d - view.gimbal_deg[k]);
            }
        }
    });
    let gimbal = view.gimbal();
    rings(ui, view, &gimbal);
    match &gimbal.lock {
        Some(lost) => ui.colored_label(egui::Color32::from_rgb(255, 120, 100), lost.describe()),
        None => {
            ui.label(format!("no lock: the middle angle is {:.1}° from ±90°", (90.0 - view.gimbal_deg[1].abs()).abs()))
        }
    };
}

/// Which joint the gimbal acts on (or the lab's own orientation), and the override's release.
fn joint_row(ui: &mut egui::Ui, view: &mut LabView, joints: &[(usize, String)]) {
    ui.horizontal(|ui| {
        let name = |n: Option<usize>| {
            n.and_then(|n| joints.iter().find(|(m, _)| *m == n))
                .map_or("the lab's own orientation", |(_, s)| s.as_str())
        };
        let mut joint = view.joint;
        egui::ComboBox::from_id_salt("gimbal-joint").selected_text(name(joint)).show_ui(ui, |ui| {
            ui.selectable_value(&mut joint, None, name(None));
            for (n, s) in joints {
                ui.selectable_value(&mut joint, Some(*n), s);
            }
        });
        if joint != view.joint {
            view.joint = joint;
            view.pose_override = None;
        }
        if view.pose_override.is_some() && ui.small_button("release").on_hover_text("back to the animation").clicked() {
            view.pose_override = None;
        }
    });
    if view.joint.is_some() {
        let what = if view.pose_override.is_some() { "set by the gimbal (over the animation)" } else { "as animated" };
        ui.label(egui::RichText::new(format!("the joint's local rotation, {what}")).small());
    }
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
        let dx = response.drag_delta().x as f64;
        if dx != 0.0 {
            view.turn_ring(k, dx);
        }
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
        let _ = ctx.run_ui(raw, |ui| lab_window(ui.ctx(), view, LabJoints::default()));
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
