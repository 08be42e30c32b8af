//! Picking a vertex of the skinned mesh under the cursor, for a vertex motion trail: every
//! vertex skinned on the CPU as the view draws it (this pose, this skinning mode — Split: the
//! half under the cursor), projected with the view's camera, and kept only where nothing of
//! the mesh is nearer along the cursor's ray than the nearest triangle it hits (so a vertex
//! on the far side of the body is never picked through it). Of those, the nearest to the
//! cursor on screen.

use glam::{Mat4, Vec2, Vec3, Vec4};

use crate::check::Vertices;
use crate::instance::Instance;
use crate::motion::trail::VertexRef;
use crate::scene::Scene;
use crate::view::SkinningMode;

/// How far from the cursor (pixels) a vertex may be and still be picked.
pub const PICK_RADIUS_PX: f32 = 12.0;

/// How the view skins and shows the mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PickView {
    /// The view's camera, for views of the rectangle's aspect.
    pub view_proj: Mat4,
    /// The view's rectangle in pixels (x, y, w, h).
    pub rect: [f32; 4],
    /// The skinning of that view (Split is resolved to the half's LBS or DQS by the caller).
    pub skinning: SkinningMode,
    pub dqs_blend: f32,
    pub ignore_dqs_maps: bool,
}

/// The picked vertex, where it is (world), and how far from the cursor it lies on screen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Picked {
    pub vertex: VertexRef,
    pub world: Vec3,
    pub pixel_distance: f32,
}

/// One primitive's vertices in world space as the view skins them (the first node drawing
/// its mesh: the one a vertex trail follows).
struct PosedPrim {
    mesh: usize,
    primitive: usize,
    positions: Vec<Vec3>,
}

fn posed(scene: &Scene, instance: &Instance, view: &PickView) -> Vec<PosedPrim> {
    let mut out = Vec::new();
    let mut seen = Vec::new();
    for node in scene.mesh_nodes() {
        let Some(mesh) = scene.nodes[node].mesh else { continue };
        if seen.contains(&mesh) {
            continue;
        }
        seen.push(mesh);
        for (primitive, p) in scene.meshes[mesh].primitives.iter().enumerate() {
            let n = p.positions.len();
            let which = Vertices { mesh, primitive, indices: (0..n as u32).collect(), total: n };
            let mut positions = Vec::with_capacity(n);
            let (s, b, ig) = (view.skinning, view.dqs_blend, view.ignore_dqs_maps);
            crate::highlight::points(scene, instance, &which, s, b, ig, &mut positions);
            // Only the first node's copy (the points of every node drawing the mesh follow).
            positions.truncate(n);
            out.push(PosedPrim { mesh, primitive, positions });
        }
    }
    out
}

/// `p` on screen (pixels) and its depth along the view (clip w); None behind the eye.
fn project(vp: Mat4, [x, y, w, h]: [f32; 4], p: Vec3) -> Option<(Vec2, f32)> {
    let c = vp * p.extend(1.0);
    if c.w <= 1e-6 {
        return None;
    }
    let ndc = c.truncate() / c.w;
    Some((Vec2::new(x + (ndc.x * 0.5 + 0.5) * w, y + (0.5 - ndc.y * 0.5) * h), c.w))
}

/// The cursor's ray in world space: from the near plane, towards the far one (unit direction).
fn cursor_ray(vp: Mat4, [x, y, w, h]: [f32; 4], mouse: Vec2) -> Option<(Vec3, Vec3)> {
    let ndc = Vec2::new((mouse.x - x) / w.max(1.0) * 2.0 - 1.0, 1.0 - (mouse.y - y) / h.max(1.0) * 2.0);
    let inv = vp.inverse();
    let at = |z: f32| {
        let p = inv * Vec4::new(ndc.x, ndc.y, z, 1.0);
        (p.w.abs() > 1e-12).then(|| p.truncate() / p.w)
    };
    let (near, far) = (at(0.0)?, at(1.0)?);
    let dir = (far - near).try_normalize()?;
    Some((near, dir))
}

/// Möller–Trumbore: the ray parameter where `origin + t·dir` meets triangle (a, b, c), either
/// side facing.
fn ray_triangle(origin: Vec3, dir: Vec3, a: Vec3, b: Vec3, c: Vec3) -> Option<f32> {
    let (e1, e2) = (b - a, c - a);
    let p = dir.cross(e2);
    let det = e1.dot(p);
    if det.abs() < 1e-12 {
        return None;
    }
    let inv = 1.0 / det;
    let s = origin - a;
    let u = s.dot(p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = s.cross(e1);
    let v = dir.dot(q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = e2.dot(q) * inv;
    (t > 0.0).then_some(t)
}

/// The nearest hit of the ray over every triangle: its depth along the view and the longest
/// edge of the triangle it hit (the mesh's local size, the depth test's tolerance).
fn nearest_hit(prims: &[PosedPrim], scene: &Scene, vp: Mat4, origin: Vec3, dir: Vec3) -> Option<(f32, f32)> {
    let mut best: Option<(f32, f32)> = None;
    for pp in prims {
        let prim = &scene.meshes[pp.mesh].primitives[pp.primitive];
        for tri in prim.indices.chunks_exact(3) {
            let Some([a, b, c]) = tri.iter().map(|&i| pp.positions.get(i as usize).copied()).collect::<Option<Vec<_>>>()
                .and_then(|v| <[Vec3; 3]>::try_from(v).ok())
            else {
                continue;
            };
            let Some(t) = ray_triangle(origin, dir, a, b, c) else { continue };
            if best.is_none_or(|(bt, _)| t < bt) {
                let edge = a.distance(b).max(b.distance(c)).max(c.distance(a));
                best = Some((t, edge));
            }
        }
    }
    let (t, edge) = best?;
    let depth = (vp * (origin + dir * t).extend(1.0)).w;
    Some((depth, edge))
}

/// The nearest visible skinned vertex to `mouse` (pixels) within `radius` pixels: None when
/// the cursor is not over the mesh or no vertex is near enough.
pub fn pick(scene: &Scene, instance: &Instance, view: &PickView, mouse: Vec2, radius: f32) -> Option<Picked> {
    let (origin, dir) = cursor_ray(view.view_proj, view.rect, mouse)?;
    let prims = posed(scene, instance, view);
    let (hit_depth, edge) = nearest_hit(&prims, scene, view.view_proj, origin, dir)?;
    let mut best: Option<Picked> = None;
    for pp in &prims {
        for (i, &p) in pp.positions.iter().enumerate() {
            let Some((at, depth)) = project(view.view_proj, view.rect, p) else { continue };
            let d = at.distance(mouse);
            // Visible: no farther behind the surface the cursor hits than that triangle is big.
            if d > radius || depth > hit_depth + edge || best.is_some_and(|b| b.pixel_distance <= d) {
                continue;
            }
            let vertex = VertexRef { mesh: pp.mesh, primitive: pp.primitive, index: i as u32 };
            best = Some(Picked { vertex, world: p, pixel_distance: d });
        }
    }
    best
}

/// The view under `mouse` as the window shows it: its rectangle, camera and skinning (Split:
/// LBS on the left half, DQS on the right).
pub fn view_under(state: &super::state::ViewerState, mouse: Vec2) -> Option<PickView> {
    let rects = state.view_rects();
    let k = rects.iter().position(|r| super::state::contains(*r, mouse))?;
    let rect = rects[k];
    let skinning = match state.panel.skinning {
        SkinningMode::Split if k == 0 => SkinningMode::Lbs,
        SkinningMode::Split => SkinningMode::Dqs,
        m => m,
    };
    Some(PickView {
        view_proj: state.camera.view_projection(rect[2] / rect[3].max(1.0)),
        rect,
        skinning,
        dqs_blend: state.panel.dqs_blend,
        ignore_dqs_maps: !state.panel.use_dqs_map,
    })
}

/// A click in the 3D view while the Motion section's "pick vertex" is on: the vertex under the
/// cursor becomes the vertex trail (and picking ends); `log`: say which on stderr.
pub fn click(state: &mut super::state::ViewerState, shown: &super::shown::Shown, log: bool) {
    let motion = &mut state.panel.motion;
    motion.picking_vertex = false;
    let Some(view) = view_under(state, state.mouse) else { return };
    let picked = pick(&shown.model.scene, &shown.instance, &view, state.mouse, PICK_RADIUS_PX);
    if let Some(p) = picked {
        state.panel.motion.trail_vertex = Some(p.vertex);
    }
    if log {
        match picked {
            Some(Picked { vertex: v, world: w, .. }) => {
                eprintln!("sinew: picked vertex {}:{}:{} at {} {} {}", v.mesh, v.primitive, v.index, w.x, w.y, w.z)
            }
            None => eprintln!("sinew: picked no vertex at {} {}", state.mouse.x, state.mouse.y),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ray_through_a_triangle_hits_it_at_its_distance_and_misses_beside_it() {
        let (a, b, c) = (Vec3::new(-1.0, -1.0, -5.0), Vec3::new(1.0, -1.0, -5.0), Vec3::new(0.0, 1.0, -5.0));
        let t = ray_triangle(Vec3::ZERO, -Vec3::Z, a, b, c).unwrap();
        assert!((t - 5.0).abs() < 1e-5);
        assert_eq!(ray_triangle(Vec3::new(3.0, 0.0, 0.0), -Vec3::Z, a, b, c), None);
        assert_eq!(ray_triangle(Vec3::ZERO, Vec3::Z, a, b, c), None, "behind the origin");
    }
}
