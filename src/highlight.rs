//! The vertex highlight: the vertices a rig-check finding is about ([`Vertices`]), skinned
//! on the CPU at the current pose, drawn as bright dots with a dark outline over everything
//! (one more solid overlay of the renderer, after the skeleton). The window draws it for the
//! finding clicked in the Rig check list, `sinew render --highlight` and the check report's
//! pictures draw the same.

use glam::{Mat4, Vec3};

use crate::camera::Camera;
use crate::check::Vertices;
use crate::instance::Instance;
use crate::render::LineVertex;
use crate::scene::{Primitive, Scene};
use crate::skin::{self, JointDq};
use crate::view::SkinningMode;

/// The dots' fill (linear RGBA): magenta, a colour no material, weight ramp or overlay
/// of the viewer uses (sRGB (255, 0, 255) on screen).
pub const HIGHLIGHT_COLOR: [f32; 4] = [1.0, 0.0, 1.0, 1.0];
/// The outline around each dot.
pub const OUTLINE_COLOR: [f32; 4] = [0.02, 0.0, 0.02, 1.0];
/// Fill radius of a dot on screen, in pixels; the outline is [`OUTLINE_PX`] wider.
pub const DOT_PX: f32 = 3.5;
pub const OUTLINE_PX: f32 = 1.5;
/// Segments of each dot's disk.
const SEGMENTS: usize = 12;

/// Whether an sRGB pixel is the highlight's fill (allowing for the edges' blending).
pub fn is_highlight_pixel(p: [u8; 3]) -> bool {
    p[0] > 200 && p[2] > 200 && p[1] < 80
}

/// Vertex `v` of `p` with the morph weights `weights` applied (glTF: before skinning).
fn morphed_vertex(p: &Primitive, weights: &[f32], v: usize) -> Vec3 {
    let mut pos = p.positions[v];
    for (&w, t) in weights.iter().zip(&p.targets) {
        if w != 0.0 && w.is_finite() && t.positions.len() == p.positions.len() {
            pos += w * t.positions[v];
        }
    }
    pos
}

/// LBS of one vertex, as [`skin::lbs`] computes it.
fn lbs_vertex(p: &Primitive, palette: &[Mat4], v: usize, pos: Vec3) -> Vec3 {
    let mut m = Mat4::ZERO;
    let mut total = 0.0;
    for k in 0..8 {
        let w = p.weights[v][k];
        if w > 0.0 {
            m += palette.get(p.joints[v][k] as usize).copied().unwrap_or(Mat4::IDENTITY) * w;
            total += w;
        }
    }
    if total == 0.0 { pos } else { m.transform_point3(pos) }
}

/// World positions of `vertices` on every node of the displayed scene that draws their mesh,
/// as `instance` poses it, skinned the way `skinning` shows the model (Split: its LBS half;
/// Blend: `dqs_blend` of DQS, or the vertex's `_DQS_BLEND` share unless `ignore_dqs_maps`),
/// with the instance's morph weights (else the mesh's defaults), into `out`. Indices past the
/// primitive are left out.
pub fn points(
    scene: &Scene,
    instance: &Instance,
    vertices: &Vertices,
    skinning: SkinningMode,
    dqs_blend: f32,
    ignore_dqs_maps: bool,
    out: &mut Vec<Vec3>,
) {
    out.clear();
    let (globals, morph) = (&instance.globals, &instance.morph);
    let mut dqs = Vec::<JointDq>::new();
    let dq_share = match skinning {
        SkinningMode::Lbs | SkinningMode::Split => 0.0,
        SkinningMode::Dqs => 1.0,
        SkinningMode::Blend => dqs_blend.clamp(0.0, 1.0),
    };
    for node in scene.mesh_nodes() {
        let n = &scene.nodes[node];
        if n.mesh != Some(vertices.mesh) {
            continue;
        }
        let Some(p) = scene.meshes[vertices.mesh].primitives.get(vertices.primitive) else { continue };
        let weights = morph.get(node).filter(|w| !w.is_empty()).unwrap_or(&scene.meshes[vertices.mesh].weights);
        let palette = instance.palette_of(scene, node).filter(|_| p.is_skinned()).unwrap_or_default();
        let skinned = !palette.is_empty();
        // The file's per-vertex shares, in Blend mode.
        let map = (skinning == SkinningMode::Blend && !ignore_dqs_maps && p.dqs_blend.len() == p.positions.len())
            .then_some(&p.dqs_blend);
        if skinned && (dq_share > 0.0 || map.is_some()) {
            skin::joint_dqs(palette, &mut dqs);
        }
        let world = globals[node];
        for &v in &vertices.indices {
            let v = v as usize;
            if v >= p.positions.len() {
                continue;
            }
            let pos = morphed_vertex(p, weights, v);
            let dq_share = map.map_or(dq_share, |m| m[v]);
            let local = if !skinned {
                pos
            } else {
                let lbs = if dq_share < 1.0 { lbs_vertex(p, palette, v, pos) } else { Vec3::ZERO };
                if dq_share > 0.0 {
                    let n0 = p.normals.get(v).copied().unwrap_or(Vec3::Y);
                    let (d, _) = skin::dqs::dqs_vertex(&dqs, &p.joints[v], &p.weights[v], pos, n0, true);
                    lbs.lerp(d, dq_share)
                } else {
                    lbs
                }
            };
            out.push(world.transform_point3(local));
        }
    }
}

/// A dot facing `camera` at every point of `points`, [`DOT_PX`] pixels in radius on a view
/// `view_height` pixels high, outlined: every outline first, then every fill, as triangles
/// (three [`LineVertex`]es each) for [`crate::render::Renderer::push_highlight`].
pub fn dots(points: &[Vec3], camera: &Camera, view_height: f32, out: &mut Vec<LineVertex>) {
    out.clear();
    let (eye, forward) = (camera.eye(), camera.rotation * -Vec3::Z);
    let (right, up) = (camera.rotation * Vec3::X, camera.rotation * Vec3::Y);
    // World size of one pixel at unit depth.
    let pixel = 2.0 * (camera.fov_y * 0.5).tan() / view_height.max(1.0);
    let ring: Vec<(f32, f32)> = (0..=SEGMENTS)
        .map(|k| {
            let a = std::f32::consts::TAU * k as f32 / SEGMENTS as f32;
            (a.cos(), a.sin())
        })
        .collect();
    for (radius_px, color) in [(DOT_PX + OUTLINE_PX, OUTLINE_COLOR), (DOT_PX, HIGHLIGHT_COLOR)] {
        for &p in points {
            let depth = (p - eye).dot(forward);
            if depth <= 0.0 {
                continue;
            }
            let r = radius_px * pixel * depth;
            let vertex = |(c, s): (f32, f32)| LineVertex { position: (p + (right * c + up * s) * r).to_array(), color };
            for w in ring.windows(2) {
                out.push(LineVertex { position: p.to_array(), color });
                out.push(vertex(w[0]));
                out.push(vertex(w[1]));
            }
        }
    }
}
