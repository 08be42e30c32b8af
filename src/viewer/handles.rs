//! IK handles on screen: where a world point lands in a view rectangle, which handle is under
//! the mouse, where a drag puts a goal, and the markers drawn for them. Plain math over the
//! camera; nothing here knows about goals or panels.
//!
//! A drag keeps the goal on the plane through where it was grabbed, facing the camera (normal:
//! the camera's forward axis), the grabbed point staying under the cursor; with Shift it moves
//! along the view ray through that point instead (toward or away from the eye, staying under
//! the same pixel), by one pixel's world size at its depth per pixel of vertical mouse motion
//! (up: away).

use glam::{Mat4, Vec2, Vec3, Vec4};

use crate::camera::Camera;
use crate::render::LineVertex;

/// How near the cursor (pixels) a handle is taken.
pub const PICK_PX: f32 = 12.0;
/// A handle's radius on screen and its dark outline (pixels).
pub const HANDLE_PX: f32 = 7.0;
pub const OUTLINE_PX: f32 = 2.0;

/// The view-projection of `camera` for a view rectangle `[x, y, w, h]` (pixels).
pub fn view_projection(camera: &Camera, rect: [f32; 4]) -> Mat4 {
    camera.view_projection(rect[2].max(1.0) / rect[3].max(1.0))
}

/// Where world point `p` lands in the window (pixels), through view-projection `vp` into
/// `rect`; None behind the eye.
pub fn project(vp: Mat4, rect: [f32; 4], p: Vec3) -> Option<Vec2> {
    let c = vp * p.extend(1.0);
    if c.w <= 1e-12 {
        return None;
    }
    let ndc = c.truncate() / c.w;
    let [x, y, w, h] = rect;
    Some(Vec2::new(x + (ndc.x + 1.0) * 0.5 * w, y + (1.0 - ndc.y) * 0.5 * h))
}

/// The index of the nearest of `points` within `max_px` of `mouse`.
pub fn nearest(points: impl IntoIterator<Item = Vec2>, mouse: Vec2, max_px: f32) -> Option<usize> {
    let mut best: Option<(usize, f32)> = None;
    for (i, p) in points.into_iter().enumerate() {
        let d = p.distance(mouse);
        if d <= max_px && best.is_none_or(|(_, b)| d < b) {
            best = Some((i, d));
        }
    }
    best.map(|(i, _)| i)
}

/// The world ray (origin, unit direction) under window pixel `mouse` of view `rect`.
pub fn ray(camera: &Camera, rect: [f32; 4], mouse: Vec2) -> (Vec3, Vec3) {
    let inv = view_projection(camera, rect).inverse();
    let [x, y, w, h] = rect;
    let ndc = Vec2::new((mouse.x - x) / w.max(1.0) * 2.0 - 1.0, 1.0 - (mouse.y - y) / h.max(1.0) * 2.0);
    let at = |z: f32| {
        let p: Vec4 = inv * Vec4::new(ndc.x, ndc.y, z, 1.0);
        p.truncate() / p.w
    };
    let (near, far) = (at(0.0), at(1.0));
    (near, (far - near).normalize_or(camera.rotation * -Vec3::Z))
}

/// Where a drag grabbed at `anchor` (world) under pixel `anchor_mouse` puts the goal with the
/// cursor at `mouse`: on the camera-facing plane through `anchor`, or (`along_view`) along the
/// view ray through it.
pub fn dragged(
    camera: &Camera,
    rect: [f32; 4],
    anchor: Vec3,
    anchor_mouse: Vec2,
    mouse: Vec2,
    along_view: bool,
) -> Vec3 {
    let forward = camera.rotation * -Vec3::Z;
    let eye = camera.eye();
    if along_view {
        let depth = (anchor - eye).dot(forward).max(1e-6);
        let pixel = 2.0 * (camera.fov_y * 0.5).tan() * depth / rect[3].max(1.0);
        let dir = (anchor - eye).normalize_or(forward);
        // Up (y decreasing) pushes the goal away.
        return anchor + dir * ((anchor_mouse.y - mouse.y) * pixel);
    }
    let on_plane = |m: Vec2| {
        let (o, d) = ray(camera, rect, m);
        let denom = d.dot(forward);
        if denom.abs() < 1e-9 {
            return None;
        }
        Some(o + d * ((anchor - o).dot(forward) / denom))
    };
    match (on_plane(anchor_mouse), on_plane(mouse)) {
        // The grab offset stays: the point that was under the cursor follows it.
        (Some(a), Some(b)) => anchor + (b - a),
        _ => anchor,
    }
}

/// What a handle marks, for its colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Look {
    /// The goal follows the clip.
    Free,
    /// The goal is pinned where it was put.
    Pinned,
    /// Under the cursor, or being dragged.
    Hot,
}

/// The fill colour of each look (linear RGBA), and the outline's.
pub fn color(look: Look) -> [f32; 4] {
    match look {
        Look::Free => [0.05, 0.75, 0.95, 1.0],
        Look::Pinned => [1.0, 0.42, 0.05, 1.0],
        Look::Hot => [1.0, 0.95, 0.2, 1.0],
    }
}
const OUTLINE: [f32; 4] = [0.02, 0.02, 0.03, 1.0];
const SEGMENTS: usize = 16;

/// A disc facing the camera at each of `points` (world, with its look), [`HANDLE_PX`] in
/// radius on a view `view_height` pixels tall with an [`OUTLINE_PX`] dark ring, as triangles
/// for an on-top overlay; the hot one is a third larger.
pub fn markers(points: &[(Vec3, Look)], camera: &Camera, view_height: f32, out: &mut Vec<LineVertex>) {
    out.clear();
    let (eye, forward) = (camera.eye(), camera.rotation * -Vec3::Z);
    let (right, up) = (camera.rotation * Vec3::X, camera.rotation * Vec3::Y);
    let pixel = 2.0 * (camera.fov_y * 0.5).tan() / view_height.max(1.0);
    // Every outline first, then every fill, so a fill is never covered by a neighbour's ring.
    for pass in 0..2 {
        for &(p, look) in points {
            let depth = (p - eye).dot(forward);
            if depth <= 0.0 {
                continue;
            }
            let scale = if look == Look::Hot { 1.35 } else { 1.0 };
            let (r_px, c) = if pass == 0 { (HANDLE_PX + OUTLINE_PX, OUTLINE) } else { (HANDLE_PX, color(look)) };
            let r = r_px * scale * pixel * depth;
            for k in 0..SEGMENTS {
                let a0 = std::f32::consts::TAU * k as f32 / SEGMENTS as f32;
                let a1 = std::f32::consts::TAU * (k + 1) as f32 / SEGMENTS as f32;
                let v =
                    |a: f32| LineVertex { position: (p + (right * a.cos() + up * a.sin()) * r).to_array(), color: c };
                out.extend([LineVertex { position: p.to_array(), color: c }, v(a0), v(a1)]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Aabb;

    fn camera() -> Camera {
        let b = Aabb { min: Vec3::new(-0.5, 0.0, -0.3), max: Vec3::new(0.5, 1.8, 0.3) };
        Camera::framing(&b, 800.0 / 600.0, 30.0, 15.0)
    }

    /// A pinhole written here in f64 from the camera's parameters (eye, rotation, vertical
    /// field of view), not through its matrices.
    fn pinhole(c: &Camera, rect: [f32; 4], p: Vec3) -> (f64, f64, f64) {
        let q = c.rotation.as_dquat();
        let rel = p.as_dvec3() - c.eye().as_dvec3();
        let (r, u, f) = (q * glam::DVec3::X, q * glam::DVec3::Y, q * -glam::DVec3::Z);
        let (x, y, z) = (rel.dot(r), rel.dot(u), rel.dot(f));
        let t = (c.fov_y as f64 * 0.5).tan();
        let [rx, ry, w, h] = rect.map(f64::from);
        let (nx, ny) = (x / (z * t * w / h), y / (z * t));
        (rx + (nx + 1.0) * 0.5 * w, ry + (1.0 - ny) * 0.5 * h, z)
    }

    #[test]
    fn project_agrees_with_a_pinhole() {
        let (c, rect) = (camera(), [260.0, 0.0, 800.0, 600.0]);
        let vp = view_projection(&c, rect);
        for p in [Vec3::new(0.3, 1.2, 0.1), Vec3::new(-0.4, 0.2, -0.2), Vec3::ZERO] {
            let s = project(vp, rect, p).unwrap();
            let (x, y, _) = pinhole(&c, rect, p);
            assert!((s.x as f64 - x).abs() < 1e-2 && (s.y as f64 - y).abs() < 1e-2, "{s} vs ({x}, {y})");
        }
        let behind = c.eye() + c.rotation * Vec3::Z;
        assert!(project(vp, rect, behind).is_none());
    }

    /// A plane drag keeps the goal's depth and puts it under the cursor (the pinhole says
    /// where); a Shift drag keeps it under the same pixel and changes only its depth, away
    /// when the mouse goes up.
    #[test]
    fn drags_move_in_the_camera_plane_or_along_the_view() {
        let (c, rect) = (camera(), [260.0, 30.0, 800.0, 600.0]);
        let anchor = Vec3::new(0.35, 1.1, 0.05);
        let (ax, ay, az) = pinhole(&c, rect, anchor);
        let grab = Vec2::new(ax as f32 + 0.4, ay as f32 - 0.3);
        let to = grab + Vec2::new(60.0, -45.0);
        let p = dragged(&c, rect, anchor, grab, to, false);
        let (x, y, z) = pinhole(&c, rect, p);
        assert!((z - az).abs() < 1e-5 * az, "depth {z} vs {az}");
        assert!((x - (ax + 60.0)).abs() < 0.02 && (y - (ay - 45.0)).abs() < 0.02, "({x}, {y})");
        assert_eq!(dragged(&c, rect, anchor, grab, grab, false), anchor);
        let q = dragged(&c, rect, anchor, grab, grab + Vec2::new(17.0, -20.0), true);
        let (x, y, z) = pinhole(&c, rect, q);
        assert!((x - ax).abs() < 0.02 && (y - ay).abs() < 0.02, "stays under its pixel: ({x}, {y})");
        let pixel = 2.0 * (c.fov_y as f64 * 0.5).tan() * az / rect[3] as f64;
        let moved = (q - anchor).length() as f64;
        assert!((moved - 20.0 * pixel).abs() < 1e-3 * moved, "{moved} vs {}", 20.0 * pixel);
        assert!(z > az, "up pushes it away");
    }

    #[test]
    fn nearest_takes_the_closest_within_reach() {
        let pts = [Vec2::new(10.0, 10.0), Vec2::new(30.0, 10.0), Vec2::new(14.0, 10.0)];
        assert_eq!(nearest(pts, Vec2::new(13.0, 10.0), 12.0), Some(2));
        assert_eq!(nearest(pts, Vec2::new(100.0, 10.0), 12.0), None);
    }

    /// Markers: two triangle fans per handle (outline, fill), the fill HANDLE_PX across on
    /// screen (the pinhole measures it), the hot one larger.
    #[test]
    fn markers_have_the_size_on_screen() {
        let (c, rect) = (camera(), [0.0, 0.0, 800.0, 600.0]);
        let p = Vec3::new(0.1, 1.0, 0.0);
        let mut out = Vec::new();
        markers(&[(p, Look::Free), (p, Look::Hot)], &c, rect[3], &mut out);
        assert_eq!(out.len(), 2 * 2 * SEGMENTS * 3);
        let (cx, cy, _) = pinhole(&c, rect, p);
        let radius = |v: &LineVertex| {
            let (x, y, _) = pinhole(&c, rect, Vec3::from_array(v.position));
            ((x - cx).powi(2) + (y - cy).powi(2)).sqrt()
        };
        let fills = &out[2 * SEGMENTS * 3..];
        let r_free = radius(&fills[1]);
        let r_hot = radius(&fills[SEGMENTS * 3 + 1]);
        assert!((r_free - HANDLE_PX as f64).abs() < 0.1, "{r_free}");
        assert!((r_hot - 1.35 * HANDLE_PX as f64).abs() < 0.15, "{r_hot}");
        assert_eq!(fills[1].color, color(Look::Free));
    }
}
