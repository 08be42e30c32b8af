//! Picking a vertex of the skinned mesh under the cursor, for a vertex motion trail: every
//! vertex skinned on the CPU as the view draws it (this pose, this skinning mode — Split: the
//! half under the cursor), projected with the view's camera. The cursor must be over the mesh
//! (its ray hits a triangle); of the vertices near it on screen, nearest first, the first that
//! no triangle hides from the eye (so a vertex on the far side of the body is never picked
//! through it).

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
    /// The view's camera, for views of the rectangle's aspect, and its eye.
    pub view_proj: Mat4,
    pub eye: Vec3,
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

/// Every triangle of the posed primitives, in world space.
fn triangles(prims: &[PosedPrim], scene: &Scene) -> impl Iterator<Item = [Vec3; 3]> {
    prims.iter().flat_map(move |pp| {
        let prim = &scene.meshes[pp.mesh].primitives[pp.primitive];
        prim.indices.chunks_exact(3).filter_map(|t| {
            let at = |k: usize| pp.positions.get(t[k] as usize).copied();
            Some([at(0)?, at(1)?, at(2)?])
        })
    })
}

/// Whether the cursor's ray meets the mesh at all.
fn hits(prims: &[PosedPrim], scene: &Scene, origin: Vec3, dir: Vec3) -> bool {
    triangles(prims, scene).any(|[a, b, c]| ray_triangle(origin, dir, a, b, c).is_some())
}

/// Whether `p` can be seen from `eye`: no triangle crosses the segment between them short of
/// `p` (by a thousandth of the distance, so the vertex's own faces, which meet it at `p`, and
/// round-off do not hide it).
fn visible(prims: &[PosedPrim], scene: &Scene, eye: Vec3, p: Vec3) -> bool {
    let d = p - eye;
    !triangles(prims, scene).any(|[a, b, c]| ray_triangle(eye, d, a, b, c).is_some_and(|t| t < 1.0 - 1e-3))
}

/// The nearest visible skinned vertex to `mouse` (pixels) within `radius` pixels: None when
/// the cursor is not over the mesh or no vertex is near enough.
pub fn pick(scene: &Scene, instance: &Instance, view: &PickView, mouse: Vec2, radius: f32) -> Option<Picked> {
    let (origin, dir) = cursor_ray(view.view_proj, view.rect, mouse)?;
    let prims = posed(scene, instance, view);
    if !hits(&prims, scene, origin, dir) {
        return None;
    }
    let mut near = Vec::new();
    for pp in &prims {
        for (i, &p) in pp.positions.iter().enumerate() {
            let Some((at, _)) = project(view.view_proj, view.rect, p) else { continue };
            let d = at.distance(mouse);
            if d <= radius {
                let vertex = VertexRef { mesh: pp.mesh, primitive: pp.primitive, index: i as u32 };
                near.push(Picked { vertex, world: p, pixel_distance: d });
            }
        }
    }
    // Nearest on screen first; usually the first one or two are visible, so few rays are cast.
    near.sort_by(|a, b| a.pixel_distance.total_cmp(&b.pixel_distance));
    near.into_iter().find(|p| visible(&prims, scene, view.eye, p.world))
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
        eye: state.camera.eye(),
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

    use crate::scene::{Mesh, Node, Primitive, Transform};

    /// One unskinned node with a big triangle at z = 0 (vertices 0–2) and, when `back`, a
    /// small one at z = −1 (3–5) whose first vertex is on the axis, behind the big one.
    fn scene(front: bool, back: bool) -> Scene {
        let positions = vec![
            Vec3::new(-1.0, -1.0, 0.0),
            Vec3::new(1.0, -1.0, 0.0),
            Vec3::new(0.0, 1.5, 0.0),
            Vec3::new(0.0, 0.0, -1.0),
            Vec3::new(0.3, 0.0, -1.0),
            Vec3::new(0.0, 0.3, -1.0),
        ];
        let mut indices = Vec::new();
        if front {
            indices.extend([0, 1, 2]);
        }
        if back {
            indices.extend([3, 4, 5]);
        }
        let prim = Primitive { normals: vec![Vec3::Z; 6], positions, indices, ..Primitive::default() };
        let node = Node {
            name: "n".into(),
            parent: None,
            children: Vec::new(),
            rest: Transform::IDENTITY,
            rest_matrix: None,
            mesh: Some(0),
            skin: None,
        };
        let mesh = Mesh { name: "m".into(), primitives: vec![prim], weights: Vec::new(), target_names: Vec::new() };
        Scene { nodes: vec![node], roots: vec![0], order: vec![0], meshes: vec![mesh], ..Scene::default() }
    }

    /// Looking down −Z from z = 5 into a 200 × 200 view.
    fn view() -> PickView {
        let proj = crate::camera::perspective_rh(0.8, 1.0, 0.1, 100.0);
        let view_proj = proj * Mat4::from_translation(Vec3::new(0.0, 0.0, -5.0));
        PickView {
            view_proj,
            eye: Vec3::new(0.0, 0.0, 5.0),
            rect: [0.0, 0.0, 200.0, 200.0],
            skinning: SkinningMode::Lbs,
            dqs_blend: 0.5,
            ignore_dqs_maps: false,
        }
    }

    #[test]
    fn a_vertex_behind_the_surface_under_the_cursor_is_not_picked() {
        let centre = Vec2::new(100.0, 100.0);
        // Alone, the small triangle's vertex on the axis is picked where the cursor is.
        let s = scene(false, true);
        let p = pick(&s, &Instance::new(&s), &view(), centre, PICK_RADIUS_PX).expect("the vertex under the cursor");
        assert_eq!(p.vertex.index, 3);
        assert!(p.pixel_distance < 0.01);
        // Behind the big triangle it is hidden, and the big one's corners are far off.
        let s = scene(true, true);
        assert_eq!(pick(&s, &Instance::new(&s), &view(), centre, PICK_RADIUS_PX), None);
        // Near a corner of the big one, that corner.
        let s = scene(true, false);
        let (corner, _) = project(view().view_proj, view().rect, Vec3::new(1.0, -1.0, 0.0)).unwrap();
        let p = pick(&s, &Instance::new(&s), &view(), corner + Vec2::new(-3.0, -2.0), PICK_RADIUS_PX).unwrap();
        assert_eq!(p.vertex.index, 1);
        // Off the mesh: nothing.
        assert_eq!(pick(&s, &Instance::new(&s), &view(), Vec2::new(5.0, 5.0), PICK_RADIUS_PX), None);
    }

    #[test]
    fn a_ray_through_a_triangle_hits_it_at_its_distance_and_misses_beside_it() {
        let (a, b, c) = (Vec3::new(-1.0, -1.0, -5.0), Vec3::new(1.0, -1.0, -5.0), Vec3::new(0.0, 1.0, -5.0));
        let t = ray_triangle(Vec3::ZERO, -Vec3::Z, a, b, c).unwrap();
        assert!((t - 5.0).abs() < 1e-5);
        assert_eq!(ray_triangle(Vec3::new(3.0, 0.0, 0.0), -Vec3::Z, a, b, c), None);
        assert_eq!(ray_triangle(Vec3::ZERO, Vec3::Z, a, b, c), None, "behind the origin");
    }
}
