//! Arcball orbit camera after Shoemake, "ARCBALL" (Graphics Interface '92).
//!
//! The camera orbits `target` at `distance`; `rotation` is the unit quaternion that takes
//! camera space to world space (camera looks down its −Z, +Y up). A drag maps both mouse
//! points onto a unit sphere in camera space and forms `q = [p₁ × p₂, p₁ · p₂]`, which turns
//! by *twice* the arc between them — Shoemake's choice, which makes the drag reversible and
//! free of hysteresis. The object, seen from the camera, turns by `q`, so the camera turns by
//! `q⁻¹`. The rotation is renormalized after every update and never goes through Euler angles.

use glam::{Mat4, Quat, Vec2, Vec3};

use crate::scene::Aabb;

/// Vertical field of view in radians.
pub const DEFAULT_FOV_Y: f32 = 45.0 * std::f32::consts::PI / 180.0;
/// The default viewing direction: a little from the right and above.
pub const DEFAULT_YAW_DEG: f32 = 30.0;
pub const DEFAULT_PITCH_DEG: f32 = 15.0;

#[derive(Clone, Copy, Debug)]
struct Drag {
    kind: DragKind,
    start_mouse: Vec2,
    start_rotation: Quat,
    start_target: Vec3,
}

/// What a mouse drag does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DragKind {
    Rotate,
    Pan,
}

/// An orbit camera with arcball rotation, pan, zoom and framing.
#[derive(Clone, Debug)]
pub struct Camera {
    pub target: Vec3,
    pub distance: f32,
    /// Camera-to-world rotation (unit quaternion).
    pub rotation: Quat,
    pub fov_y: f32,
    /// Radius of the framed bounds; sets clip planes and zoom limits.
    pub scene_radius: f32,
    home_rotation: Quat,
    home_bounds: Aabb,
    drag: Option<Drag>,
}

impl Default for Camera {
    fn default() -> Self {
        let rotation = yaw_pitch(DEFAULT_YAW_DEG, DEFAULT_PITCH_DEG);
        let bounds = Aabb { min: Vec3::splat(-1.0), max: Vec3::splat(1.0) };
        let mut c = Self {
            target: Vec3::ZERO,
            distance: 5.0,
            rotation,
            fov_y: DEFAULT_FOV_Y,
            scene_radius: 1.0,
            home_rotation: rotation,
            home_bounds: bounds,
            drag: None,
        };
        c.frame(&bounds, 1.0);
        c
    }
}

/// Rotation that looks at the target from `yaw` degrees around +Y and `pitch` degrees above.
pub fn yaw_pitch(yaw_deg: f32, pitch_deg: f32) -> Quat {
    (Quat::from_rotation_y(yaw_deg.to_radians()) * Quat::from_rotation_x(-pitch_deg.to_radians())).normalize()
}

/// Maps a mouse position (pixels, origin top-left) onto the unit arcball sphere in camera
/// space. The sphere fills the shorter side of the viewport; points outside it land on its rim.
pub fn sphere_point(mouse: Vec2, viewport: Vec2) -> Vec3 {
    let s = viewport.x.min(viewport.y).max(1.0);
    let x = (2.0 * mouse.x - viewport.x) / s;
    let y = (viewport.y - 2.0 * mouse.y) / s;
    let r2 = x * x + y * y;
    if r2 <= 1.0 {
        Vec3::new(x, y, (1.0 - r2).sqrt())
    } else {
        let r = r2.sqrt();
        Vec3::new(x / r, y / r, 0.0)
    }
}

/// The screen axis a constrained drag turns about (camera space): +Y for a mostly horizontal
/// mouse movement, +X otherwise.
pub fn constraint_axis(delta: Vec2) -> Vec3 {
    if delta.x.abs() >= delta.y.abs() { Vec3::Y } else { Vec3::X }
}

/// Points of the drag arc from `a` to `b` on the arcball (camera space, unit), for drawing:
/// `n + 1` points along the great circle.
pub fn drag_arc(a: Vec3, b: Vec3, n: usize) -> Vec<Vec3> {
    let q = Quat::from_rotation_arc(a, b);
    (0..=n).map(|k| Quat::IDENTITY.slerp(q, k as f32 / n.max(1) as f32) * a).collect()
}

/// Shoemake's drag quaternion `[p₁ × p₂, p₁ · p₂]` between two unit sphere points.
pub fn drag_rotation(p1: Vec3, p2: Vec3) -> Quat {
    let c = p1.cross(p2);
    let q = Quat::from_xyzw(c.x, c.y, c.z, p1.dot(p2));
    // Antipodal points give a zero quaternion; no rotation is the only safe answer.
    q.try_normalize().unwrap_or(Quat::IDENTITY)
}

/// Right-handed perspective projection with depth mapped to 0..1 (wgpu's clip space).
pub fn perspective_rh(fov_y: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
    let f = 1.0 / (fov_y * 0.5).tan();
    let r = far / (near - far);
    Mat4::from_cols(
        glam::Vec4::new(f / aspect, 0.0, 0.0, 0.0),
        glam::Vec4::new(0.0, f, 0.0, 0.0),
        glam::Vec4::new(0.0, 0.0, r, -1.0),
        glam::Vec4::new(0.0, 0.0, r * near, 0.0),
    )
}

trait TryNormalize: Sized {
    fn try_normalize(self) -> Option<Self>;
}
impl TryNormalize for Quat {
    fn try_normalize(self) -> Option<Self> {
        let l = self.length();
        (l > 1e-12 && l.is_finite()).then(|| self / l)
    }
}

impl Camera {
    /// A camera looking at `bounds` from `yaw`/`pitch` degrees, framed for `aspect`.
    pub fn framing(bounds: &Aabb, aspect: f32, yaw_deg: f32, pitch_deg: f32) -> Self {
        let rotation = yaw_pitch(yaw_deg, pitch_deg);
        let mut c = Self { rotation, home_rotation: rotation, ..Self::default() };
        c.home_bounds = *bounds;
        c.frame(bounds, aspect);
        c
    }

    /// World position of the eye.
    pub fn eye(&self) -> Vec3 {
        self.target + self.rotation * Vec3::new(0.0, 0.0, self.distance)
    }

    pub fn view(&self) -> Mat4 {
        (Mat4::from_translation(self.target)
            * Mat4::from_quat(self.rotation)
            * Mat4::from_translation(Vec3::new(0.0, 0.0, self.distance)))
        .inverse()
    }

    /// Near and far planes that keep the whole scene (and the grid around it) in range.
    pub fn clip_planes(&self) -> (f32, f32) {
        let r = self.scene_radius.max(1e-4);
        let near = (self.distance - 3.0 * r).max(self.distance * 0.01).max(1e-4);
        let far = self.distance + 12.0 * r;
        (near, far)
    }

    /// Projection with wgpu's 0..1 depth range.
    pub fn projection(&self, aspect: f32) -> Mat4 {
        let (near, far) = self.clip_planes();
        perspective_rh(self.fov_y, aspect.max(1e-4), near, far)
    }

    pub fn view_projection(&self, aspect: f32) -> Mat4 {
        self.projection(aspect) * self.view()
    }

    /// Centers `bounds` and backs off until its bounding sphere fits both fields of view.
    pub fn frame(&mut self, bounds: &Aabb, aspect: f32) {
        let (center, radius) = if bounds.is_empty() || !bounds.min.is_finite() || !bounds.max.is_finite() {
            (Vec3::ZERO, 1.0)
        } else {
            (bounds.center(), (bounds.diagonal() * 0.5).max(1e-3))
        };
        let half_y = self.fov_y * 0.5;
        let half_x = (half_y.tan() * aspect.max(1e-4)).atan();
        let half = half_y.min(half_x);
        self.target = center;
        self.scene_radius = radius;
        self.distance = radius / half.sin() * 1.05;
    }

    /// Sets the bounds that `F` frames and `R` returns to, and frames them.
    pub fn set_home(&mut self, bounds: &Aabb, aspect: f32) {
        self.home_bounds = *bounds;
        self.frame(bounds, aspect);
    }

    /// `F`: frame the model's bounds, keeping the current direction.
    pub fn frame_home(&mut self, aspect: f32) {
        let b = self.home_bounds;
        self.frame(&b, aspect);
    }

    /// `R`: the initial direction and framing.
    pub fn reset(&mut self, aspect: f32) {
        self.rotation = self.home_rotation;
        self.drag = None;
        self.frame_home(aspect);
    }

    pub fn begin_drag(&mut self, kind: DragKind, mouse: Vec2) {
        self.drag = Some(Drag { kind, start_mouse: mouse, start_rotation: self.rotation, start_target: self.target });
    }

    pub fn end_drag(&mut self) {
        self.drag = None;
    }

    pub fn is_dragging(&self) -> bool {
        self.drag.is_some()
    }

    /// The two arcball points of a rotation drag to `mouse` (camera space), constrained to one
    /// screen axis with `constrain`; None outside a rotation drag.
    pub fn drag_points(&self, mouse: Vec2, viewport: Vec2, constrain: bool) -> Option<(Vec3, Vec3)> {
        let d = self.drag.filter(|d| d.kind == DragKind::Rotate)?;
        let (p1, p2) = (sphere_point(d.start_mouse, viewport), sphere_point(mouse, viewport));
        if !constrain {
            return Some((p1, p2));
        }
        let axis = constraint_axis(mouse - d.start_mouse);
        let flat = |p: Vec3| (p - axis * p.dot(axis)).try_normalize();
        Some(flat(p1).zip(flat(p2)).unwrap_or((Vec3::Z, Vec3::Z)))
    }

    /// Where a rotation drag started (view pixels), for drawing the arcball.
    pub fn rotate_drag_start(&self) -> Option<Vec2> {
        self.drag.filter(|d| d.kind == DragKind::Rotate).map(|d| d.start_mouse)
    }

    /// Updates the camera for the mouse at `mouse` during a drag.
    pub fn drag_to(&mut self, mouse: Vec2, viewport: Vec2) {
        self.drag_to_constrained(mouse, viewport, false);
    }

    /// [`Camera::drag_to`]; with `constrain` (Shift) a rotation turns about one screen axis
    /// only: the vertical one for a mostly horizontal drag, else the horizontal one. Both
    /// sphere points are projected onto the plane across that axis first (Shoemake's
    /// constrained arcball), so the turn is exactly about it.
    pub fn drag_to_constrained(&mut self, mouse: Vec2, viewport: Vec2, constrain: bool) {
        let Some(d) = self.drag else { return };
        match d.kind {
            DragKind::Rotate => {
                let (p1, p2) = self.drag_points(mouse, viewport, constrain).unwrap_or((Vec3::Z, Vec3::Z));
                let q = drag_rotation(p1, p2);
                self.rotation = (d.start_rotation * q.conjugate()).normalize();
            }
            DragKind::Pan => {
                let world_per_pixel = 2.0 * self.distance * (self.fov_y * 0.5).tan() / viewport.y.max(1.0);
                let delta = mouse - d.start_mouse;
                let right = self.rotation * Vec3::X;
                let up = self.rotation * Vec3::Y;
                self.target = d.start_target + (-delta.x * right + delta.y * up) * world_per_pixel;
            }
        }
    }

    /// Wheel zoom toward the target; positive `steps` moves closer.
    pub fn zoom(&mut self, steps: f32) {
        let r = self.scene_radius.max(1e-4);
        self.distance = (self.distance * 0.9f32.powf(steps)).clamp(r * 0.05, r * 50.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const VP: Vec2 = Vec2::new(800.0, 600.0);

    fn drag(cam: &mut Camera, from: Vec2, to: Vec2) {
        cam.begin_drag(DragKind::Rotate, from);
        cam.drag_to(to, VP);
        cam.end_drag();
    }

    #[test]
    fn drag_from_a_point_to_itself_is_identity() {
        let mut cam = Camera::default();
        let before = cam.rotation;
        for p in [Vec2::new(400.0, 300.0), Vec2::new(10.0, 590.0), Vec2::new(795.0, 3.0)] {
            drag(&mut cam, p, p);
            assert!(cam.rotation.abs_diff_eq(before, 1e-6), "{:?} vs {:?}", cam.rotation, before);
        }
        assert_eq!(drag_rotation(Vec3::Z, Vec3::Z), Quat::IDENTITY);
    }

    #[test]
    fn rotation_stays_unit_after_many_random_drags() {
        let mut cam = Camera::default();
        let mut seed = 0x2545F4914F6CDD1Du64;
        let mut rnd = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f32 / (1u64 << 53) as f32
        };
        for _ in 0..10_000 {
            let a = Vec2::new(rnd() * 900.0 - 50.0, rnd() * 700.0 - 50.0);
            let b = Vec2::new(rnd() * 900.0 - 50.0, rnd() * 700.0 - 50.0);
            drag(&mut cam, a, b);
            assert!((cam.rotation.length() - 1.0).abs() < 1e-5, "length {}", cam.rotation.length());
            assert!(cam.rotation.is_finite());
        }
    }

    /// Screen position (pixels) of a world point.
    fn screen(cam: &Camera, p: Vec3) -> Vec2 {
        let c = cam.view_projection(VP.x / VP.y).project_point3(p);
        Vec2::new((c.x + 1.0) * 0.5 * VP.x, (1.0 - c.y) * 0.5 * VP.y)
    }

    #[test]
    fn drag_turns_the_view_the_way_the_mouse_moved() {
        // The point of the model nearest the viewer follows the mouse.
        for (to, check) in [
            (Vec2::new(500.0, 300.0), 0usize), // right: point moves right
            (Vec2::new(300.0, 300.0), 1),      // left
            (Vec2::new(400.0, 200.0), 2),      // up (smaller y)
            (Vec2::new(400.0, 400.0), 3),      // down
        ] {
            let mut cam = Camera::default();
            let front = cam.target + cam.rotation * Vec3::new(0.0, 0.0, cam.scene_radius);
            let before = screen(&cam, front);
            drag(&mut cam, Vec2::new(400.0, 300.0), to);
            let after = screen(&cam, front);
            let moved = after - before;
            match check {
                0 => assert!(moved.x > 10.0, "{moved:?}"),
                1 => assert!(moved.x < -10.0, "{moved:?}"),
                2 => assert!(moved.y < -10.0, "{moved:?}"),
                _ => assert!(moved.y > 10.0, "{moved:?}"),
            }
        }
    }

    #[test]
    fn arcball_turns_twice_the_arc() {
        let p1 = Vec3::Z;
        let p2 = Vec3::new(0.5f32.sin(), 0.0, 0.5f32.cos());
        let (axis, angle) = drag_rotation(p1, p2).to_axis_angle();
        assert!((angle - 1.0).abs() < 1e-5, "angle {angle}");
        assert!(axis.abs_diff_eq(Vec3::Y, 1e-5));
    }

    #[test]
    fn framing_puts_the_whole_box_in_the_frustum() {
        let boxes = [
            Aabb { min: Vec3::new(-1.0, 0.0, -0.3), max: Vec3::new(1.0, 1.8, 0.3) },
            Aabb { min: Vec3::new(10.0, 10.0, 10.0), max: Vec3::new(10.1, 50.0, 10.2) },
            Aabb { min: Vec3::splat(-1e-3), max: Vec3::splat(1e-3) },
        ];
        for b in boxes {
            for aspect in [0.5, 1.0, 4.0 / 3.0, 2.5] {
                for (yaw, pitch) in [(0.0, 0.0), (30.0, 15.0), (-120.0, 80.0), (200.0, -60.0)] {
                    let cam = Camera::framing(&b, aspect, yaw, pitch);
                    let vp = cam.view_projection(aspect);
                    for c in b.corners() {
                        let p = vp * c.extend(1.0);
                        assert!(p.w > 0.0);
                        let ndc = p.truncate() / p.w;
                        assert!(
                            ndc.x.abs() <= 1.0 && ndc.y.abs() <= 1.0,
                            "{ndc:?} box {b:?} aspect {aspect} yaw {yaw}"
                        );
                        assert!((0.0..=1.0).contains(&ndc.z), "depth {}", ndc.z);
                    }
                }
            }
        }
    }

    #[test]
    fn reset_returns_home_and_pan_moves_target() {
        let b = Aabb { min: Vec3::ZERO, max: Vec3::ONE };
        let mut cam = Camera::framing(&b, 1.0, 10.0, 20.0);
        let (rot, target, dist) = (cam.rotation, cam.target, cam.distance);
        drag(&mut cam, Vec2::new(100.0, 100.0), Vec2::new(600.0, 500.0));
        cam.begin_drag(DragKind::Pan, Vec2::new(10.0, 10.0));
        cam.drag_to(Vec2::new(60.0, 10.0), VP);
        cam.end_drag();
        cam.zoom(3.0);
        assert!(!cam.target.abs_diff_eq(target, 1e-4));
        assert!(cam.distance < dist);
        cam.reset(1.0);
        assert!(cam.rotation.abs_diff_eq(rot, 1e-6));
        assert!(cam.target.abs_diff_eq(target, 1e-6));
        assert!((cam.distance - dist).abs() < 1e-5);
    }
}
