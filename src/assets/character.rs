//! `assets/sinew.glb`, the default character: a stylized figure of 23 joints (hips, spine,
//! chest, neck, head; clavicle, upper arm, forearm, forearm twist and hand per side; thigh,
//! shin, foot and toe per leg) with one smooth skinned mesh.
//!
//! The body is an implicit surface, capsules of varying radius joined by a smooth minimum,
//! polygonized by sinew's own marching cubes: a closed mesh of about 20 000 vertices. Each vertex
//! is weighted by its distance to the bones (the nearest bone and those within a blend width
//! of it), smoothed twice over the mesh and cut to the 4 largest. Three clips: `walk` (LINEAR),
//! `wave` (CUBICSPLINE, with a STEP blink) and `twist` (LINEAR, the forearms twist to 150°, past
//! where LBS collapses, and a squash-and-stretch). Two morph targets, `blink` and `squash`,
//! named in `extras.targetNames`.
//!
//! Only +, −, ×, ÷ and sqrt are used on the geometry, so the bytes are the same on every
//! machine (sin and cos, for the keys, come from Rust's own `f32` functions on a few values).

use std::f32::consts::PI;

use glam::{Mat4, Quat, Vec3};
use serde_json::{Value, json};

use super::GlbWriter;
use crate::mc::field::Grid;
use crate::mc::polygonize::{Mesh, Normals, Polygonizer, Region};

/// File name of [`character`].
pub const CHARACTER_MODEL: &str = "sinew.glb";

/// Grid points per axis for the body surface (over the 1.95 m cube that holds it).
const GRID: usize = 150;
/// Distance over which a vertex blends from its nearest bone to the next ones (metres).
const BLEND: f32 = 0.07;

/// A joint: its rest-pose bone from `head` (the joint's position) to `tail`, in model space.
struct Joint {
    name: String,
    parent: Option<usize>,
    head: Vec3,
    tail: Vec3,
}

fn v(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::new(x, y, z)
}

/// The direction of the arms in the rest pose (an A-pose, 30° below the horizontal).
fn arm_direction(side: f32) -> Vec3 {
    v(0.866_025_4 * side, -0.5, 0.0)
}

/// The ponytail's joints (under `head`) and the tail's (under `hips`), root to tip; the last
/// of each is only the tip (a bone of its own so the tip's mesh follows the last bone).
const PONYTAIL: [[f32; 3]; 6] = [
    [0.0, 1.78, -0.09],
    [0.0, 1.73, -0.15],
    [0.0, 1.65, -0.18],
    [0.0, 1.56, -0.19],
    [0.0, 1.47, -0.19],
    [0.0, 1.39, -0.18],
];
const TAIL: [[f32; 3]; 7] = [
    [0.0, 0.90, -0.12],
    [0.0, 0.86, -0.18],
    [0.0, 0.80, -0.23],
    [0.0, 0.72, -0.26],
    [0.0, 0.63, -0.27],
    [0.0, 0.54, -0.27],
    [0.0, 0.46, -0.26],
];

/// The joints of a chain of `points` under `parent`, named `name.0`, `name.1`, …; the last
/// bone ends a little beyond the last point.
fn add_chain(j: &mut Vec<Joint>, name: &str, parent: usize, points: &[[f32; 3]]) {
    let mut parent = parent;
    for (k, p) in points.iter().enumerate() {
        let head = Vec3::from(*p);
        let tail = match points.get(k + 1) {
            Some(n) => Vec3::from(*n),
            None => head + (head - Vec3::from(points[k - 1])) * 0.5,
        };
        j.push(Joint { name: format!("{name}.{k}"), parent: Some(parent), head, tail });
        parent = j.len() - 1;
    }
}

fn skeleton() -> Vec<Joint> {
    let mut j: Vec<Joint> = Vec::new();
    let mut add = |name: &str, parent: Option<usize>, head: Vec3, tail: Vec3| {
        j.push(Joint { name: name.to_string(), parent, head, tail });
        j.len() - 1
    };
    let hips = add("hips", None, v(0.0, 0.95, 0.0), v(0.0, 1.10, 0.0));
    let spine = add("spine", Some(hips), v(0.0, 1.10, 0.0), v(0.0, 1.30, 0.0));
    let chest = add("chest", Some(spine), v(0.0, 1.30, 0.0), v(0.0, 1.50, 0.0));
    let neck = add("neck", Some(chest), v(0.0, 1.50, 0.0), v(0.0, 1.60, 0.0));
    add("head", Some(neck), v(0.0, 1.60, 0.0), v(0.0, 1.84, 0.0));
    for (side, s) in [("L", 1.0f32), ("R", -1.0)] {
        let d = arm_direction(s);
        let shoulder = v(0.17 * s, 1.45, 0.0);
        let elbow = shoulder + d * 0.28;
        let mid = elbow + d * 0.13;
        let wrist = elbow + d * 0.26;
        let clavicle = add(&format!("clavicle.{side}"), Some(chest), v(0.03 * s, 1.45, 0.0), shoulder);
        let upper = add(&format!("upperarm.{side}"), Some(clavicle), shoulder, elbow);
        let fore = add(&format!("forearm.{side}"), Some(upper), elbow, mid);
        let twist = add(&format!("forearm_twist.{side}"), Some(fore), mid, wrist);
        add(&format!("hand.{side}"), Some(twist), wrist, wrist + d * 0.11);
    }
    for (side, s) in [("L", 1.0f32), ("R", -1.0)] {
        let (hip, knee, ankle) = (v(0.10 * s, 0.92, 0.0), v(0.10 * s, 0.50, 0.015), v(0.10 * s, 0.09, 0.0));
        let ball = v(0.10 * s, 0.035, 0.12);
        let thigh = add(&format!("thigh.{side}"), Some(hips), hip, knee);
        let shin = add(&format!("shin.{side}"), Some(thigh), knee, ankle);
        let foot = add(&format!("foot.{side}"), Some(shin), ankle, ball);
        add(&format!("toe.{side}"), Some(foot), ball, ball + v(0.0, 0.0, 0.08));
    }
    j
}

/// [`skeleton`] with the ponytail and the tail after the 23 joints.
fn skeleton_with_springs() -> Vec<Joint> {
    let mut j = skeleton();
    let (head, hips) = (find(&j, "head"), find(&j, "hips"));
    add_chain(&mut j, "ponytail", head, &PONYTAIL);
    add_chain(&mut j, "tail", hips, &TAIL);
    j
}

/// A capsule from `a` to `b` whose radius goes from `ra` to `rb`.
#[derive(Clone, Copy)]
struct Part {
    a: Vec3,
    b: Vec3,
    ra: f32,
    rb: f32,
    /// Smooth-union width with the parts before it.
    k: f32,
}

impl Part {
    fn distance(&self, p: Vec3) -> f32 {
        let (pa, ba) = (p - self.a, self.b - self.a);
        let len2 = ba.dot(ba);
        let h = if len2 > 0.0 { (pa.dot(ba) / len2).clamp(0.0, 1.0) } else { 0.0 };
        (pa - ba * h).length() - (self.ra + (self.rb - self.ra) * h)
    }
}

/// Polynomial smooth minimum (blends within `k`).
fn smin(a: f32, b: f32, k: f32) -> f32 {
    let h = (0.5 + 0.5 * (b - a) / k).clamp(0.0, 1.0);
    b + (a - b) * h - k * h * (1.0 - h)
}

/// The eyes' centres and radius (morph target `blink` closes them).
const EYE_Y: f32 = 1.725;
const EYE_Z: f32 = 0.098;
const EYE_R: f32 = 0.024;

fn body_parts() -> Vec<Part> {
    let p = |a: Vec3, b: Vec3, ra: f32, rb: f32, k: f32| Part { a, b, ra, rb, k };
    let mut parts = vec![
        p(v(-0.07, 0.93, 0.0), v(0.07, 0.93, 0.0), 0.13, 0.13, 0.05),
        p(v(0.0, 0.95, 0.0), v(0.0, 1.32, 0.0), 0.12, 0.14, 0.06),
        p(v(-0.09, 1.34, 0.0), v(0.09, 1.34, 0.0), 0.12, 0.12, 0.06),
        p(v(0.0, 1.45, 0.0), v(0.0, 1.62, 0.0), 0.045, 0.045, 0.04),
        p(v(0.0, 1.68, 0.0), v(0.0, 1.76, 0.005), 0.105, 0.10, 0.04),
        p(v(0.0, 1.70, 0.105), v(0.0, 1.68, 0.118), 0.016, 0.012, 0.012),
    ];
    for s in [1.0f32, -1.0] {
        parts.push(p(v(EYE_R * 1.7 * s, EYE_Y, EYE_Z), v(EYE_R * 1.7 * s, EYE_Y, EYE_Z), EYE_R, EYE_R, 0.006));
        let d = arm_direction(s);
        let shoulder = v(0.17 * s, 1.45, 0.0);
        let (elbow, wrist) = (shoulder + d * 0.28, shoulder + d * 0.54);
        parts.push(p(v(0.04 * s, 1.44, 0.0), shoulder, 0.06, 0.06, 0.05));
        parts.push(p(shoulder, elbow, 0.058, 0.046, 0.03));
        parts.push(p(elbow, wrist, 0.046, 0.034, 0.02));
        parts.push(p(wrist + d * 0.03, wrist + d * 0.09, 0.038, 0.03, 0.02));
        let (hip, knee, ankle) = (v(0.10 * s, 0.90, 0.0), v(0.10 * s, 0.50, 0.015), v(0.10 * s, 0.09, 0.0));
        parts.push(p(hip, knee, 0.085, 0.06, 0.05));
        parts.push(p(knee, ankle, 0.058, 0.04, 0.02));
        parts.push(p(ankle + v(0.0, -0.03, -0.03), ankle + v(0.0, -0.05, 0.17), 0.045, 0.038, 0.03));
    }
    parts
}

/// [`body_parts`] with a ponytail and a tail, thin capsules along the chains.
fn body_parts_with_springs() -> Vec<Part> {
    let mut parts = body_parts();
    for (chain, r0, r1) in [(&PONYTAIL[..], 0.03f32, 0.012f32), (&TAIL[..], 0.035, 0.015)] {
        let n = chain.len() - 1;
        for k in 0..n {
            let (ra, rb) = (r0 + (r1 - r0) * k as f32 / n as f32, r0 + (r1 - r0) * (k + 1) as f32 / n as f32);
            parts.push(Part { a: Vec3::from(chain[k]), b: Vec3::from(chain[k + 1]), ra, rb, k: 0.01 });
        }
    }
    parts
}

/// Signed distance to the body (negative inside).
fn body(parts: &[Part], p: Vec3) -> f32 {
    let mut d = parts[0].distance(p);
    for part in &parts[1..] {
        d = smin(d, part.distance(p), part.k);
    }
    d
}

/// The body's closed mesh with outward normals from the distance's gradient.
fn body_mesh(parts: &[Part]) -> Mesh {
    let (lo, size) = (v(-0.975, -0.02, -0.975), 1.95f32);
    let step = size / (GRID - 1) as f32;
    let mut grid = Grid { n: GRID, origin: lo, step, values: vec![0.0; GRID * GRID * GRID] };
    for z in 0..GRID {
        for y in 0..GRID {
            for x in 0..GRID {
                let p = grid.point(x, y, z);
                // Outside the figure's slab the surface is far: skip the capsules there.
                let far = p.z.abs() > 0.32 || p.y > 1.9 || p.x.abs() > 0.85;
                grid.values[x + GRID * (y + GRID * z)] = if far { -1.0 } else { -body(parts, p) };
            }
        }
    }
    let mut mesh = Mesh::default();
    Polygonizer::new().run(&grid, 0.0, Region::all(GRID), Normals::None, &mut mesh);
    let h = step * 0.5;
    for vert in &mut mesh.vertices {
        let p = Vec3::from(vert.position);
        let d = |e: Vec3| body(parts, p + e) - body(parts, p - e);
        let g = v(d(v(h, 0.0, 0.0)), d(v(0.0, h, 0.0)), d(v(0.0, 0.0, h)));
        vert.normal = g.try_normalize().unwrap_or(Vec3::Y).to_array();
    }
    mesh
}

/// Distance from `p` to the segment a–b.
fn segment_distance(p: Vec3, a: Vec3, b: Vec3) -> f32 {
    let (pa, ba) = (p - a, b - a);
    let h = (pa.dot(ba) / ba.dot(ba).max(1e-12)).clamp(0.0, 1.0);
    (pa - ba * h).length()
}

/// Up to 4 (joint, weight) per vertex: the nearest bone and those within [`BLEND`] of it,
/// with Wyvill's falloff, smoothed twice over the mesh's edges, then the 4 largest kept and
/// normalized.
fn skin_weights(joints: &[Joint], mesh: &Mesh) -> (Vec<[u16; 4]>, Vec<[f32; 4]>) {
    let nj = joints.len();
    let mut w: Vec<f32> = Vec::with_capacity(mesh.vertices.len() * nj);
    for vert in &mesh.vertices {
        let p = Vec3::from(vert.position);
        let d: Vec<f32> = joints.iter().map(|j| segment_distance(p, j.head, j.tail)).collect();
        let near = d.iter().copied().fold(f32::MAX, f32::min);
        w.extend(d.iter().map(|&dj| {
            let x = (dj - near) / BLEND;
            if x < 1.0 {
                let t = 1.0 - x * x;
                t * t * t
            } else {
                0.0
            }
        }));
    }
    let mut neighbours: Vec<Vec<u32>> = vec![Vec::new(); mesh.vertices.len()];
    for t in mesh.indices.chunks_exact(3) {
        for k in 0..3 {
            let (a, b) = (t[k] as usize, t[(k + 1) % 3]);
            neighbours[a].push(b);
        }
    }
    for list in &mut neighbours {
        list.sort_unstable();
        list.dedup();
    }
    for _ in 0..2 {
        let mut next = w.clone();
        for (vi, list) in neighbours.iter().enumerate() {
            if list.is_empty() {
                continue;
            }
            for j in 0..nj {
                let avg = list.iter().map(|&u| w[u as usize * nj + j]).sum::<f32>() / list.len() as f32;
                next[vi * nj + j] = 0.5 * w[vi * nj + j] + 0.5 * avg;
            }
        }
        w = next;
    }
    w.chunks_exact(nj)
        .map(|row| {
            let mut order: Vec<usize> = (0..nj).collect();
            // Largest first; ties by joint index, so the result never depends on the sort.
            order.sort_by(|&a, &b| row[b].total_cmp(&row[a]).then(a.cmp(&b)));
            let sum: f32 = order[..4].iter().map(|&j| row[j]).sum();
            let joints = std::array::from_fn(|k| if row[order[k]] > 0.0 { order[k] as u16 } else { 0 });
            let weights = std::array::from_fn(|k| row[order[k]] / sum);
            (joints, weights)
        })
        .unzip()
}

/// Morph weights for an animation output: SCALAR floats.
fn scalars(g: &mut GlbWriter, v: &[f32]) -> usize {
    g.push_accessor(bytemuck::cast_slice(v), 5126, "SCALAR", v.len(), None, json!({}))
}

fn key_times(keys: usize, duration: f32) -> Vec<f32> {
    (0..keys).map(|k| duration * k as f32 / (keys - 1) as f32).collect()
}

fn find(joints: &[Joint], name: &str) -> usize {
    joints.iter().position(|j| j.name == name).expect("joint")
}

/// One clip under construction: samplers and channels over the shared writer.
struct ClipBuilder {
    samplers: Vec<Value>,
    channels: Vec<Value>,
}

impl ClipBuilder {
    fn new() -> Self {
        Self { samplers: Vec::new(), channels: Vec::new() }
    }

    fn channel(&mut self, input: usize, output: usize, interpolation: &str, node: usize, path: &str) {
        self.samplers.push(json!({ "input": input, "output": output, "interpolation": interpolation }));
        self.channels.push(json!({ "sampler": self.samplers.len() - 1, "target": { "node": node, "path": path } }));
    }

    fn finish(self, name: &str) -> Value {
        json!({ "name": name, "samplers": self.samplers, "channels": self.channels })
    }
}

/// Node index of joint `j` (node 0 is the mesh).
fn node(j: usize) -> usize {
    j + 1
}

fn deg(d: f32) -> f32 {
    d * PI / 180.0
}

/// `walk`: a one-second walk in place, LINEAR keys at 30 per second.
fn walk(g: &mut GlbWriter, joints: &[Joint]) -> Value {
    let times = key_times(31, 1.0);
    let input = g.times(&times);
    let mut clip = ClipBuilder::new();
    let phase = |t: f32| 2.0 * PI * t;
    let rot = |g: &mut GlbWriter, f: &dyn Fn(f32) -> Quat| g.quats(&times.iter().map(|&t| f(t)).collect::<Vec<_>>());
    let hips_t: Vec<Vec3> = times.iter().map(|&t| v(0.0, 0.95 + 0.02 * (2.0 * phase(t)).cos(), 0.0)).collect();
    let out = g.vec3(&hips_t, false, None);
    clip.channel(input, out, "LINEAR", node(find(joints, "hips")), "translation");
    let out = rot(g, &|t| Quat::from_rotation_y(deg(5.0) * phase(t).sin()));
    clip.channel(input, out, "LINEAR", node(find(joints, "hips")), "rotation");
    let out = rot(g, &|t| Quat::from_rotation_y(-deg(8.0) * phase(t).sin()));
    clip.channel(input, out, "LINEAR", node(find(joints, "chest")), "rotation");
    for (side, s) in [("L", 1.0f32), ("R", -1.0)] {
        let swing = move |t: f32| s * phase(t).sin();
        let out = rot(g, &|t| Quat::from_rotation_x(-deg(28.0) * swing(t)));
        clip.channel(input, out, "LINEAR", node(find(joints, &format!("thigh.{side}"))), "rotation");
        // The knee bends most as the leg swings forward from behind.
        let out =
            rot(g, &|t| Quat::from_rotation_x(deg(8.0) + deg(32.0) * (0.5 - 0.5 * (phase(t) * s).cos()).max(0.0)));
        clip.channel(input, out, "LINEAR", node(find(joints, &format!("shin.{side}"))), "rotation");
        let out = rot(g, &|t| Quat::from_rotation_x(deg(22.0) * swing(t)));
        clip.channel(input, out, "LINEAR", node(find(joints, &format!("upperarm.{side}"))), "rotation");
        let out = rot(g, &|t| Quat::from_rotation_x(-deg(15.0) - deg(10.0) * swing(t)));
        clip.channel(input, out, "LINEAR", node(find(joints, &format!("forearm.{side}"))), "rotation");
    }
    clip.finish("walk")
}

/// A joint's rotation as a function of time.
type RotationTrack = (&'static str, Box<dyn Fn(f32) -> Quat>);

/// `wave`: the right arm goes up and waves, CUBICSPLINE keys with Catmull-Rom tangents; a
/// STEP blink on the morph weights.
fn wave(g: &mut GlbWriter, joints: &[Joint]) -> Value {
    let duration = 2.0f32;
    let times = key_times(9, duration);
    let input = g.times(&times);
    let mut clip = ClipBuilder::new();
    let lift = move |t: f32| (PI * t / duration).sin();
    let tracks: [RotationTrack; 4] = [
        ("upperarm.R", Box::new(move |t| Quat::from_rotation_z(-deg(115.0) * lift(t)))),
        (
            "forearm.R",
            Box::new(move |t| Quat::from_rotation_z(-deg(30.0) * lift(t) + deg(28.0) * lift(t) * (3.0 * PI * t).sin())),
        ),
        ("hand.R", Box::new(move |t| Quat::from_rotation_z(deg(15.0) * lift(t) * (3.0 * PI * t).sin()))),
        ("head", Box::new(move |t| Quat::from_rotation_z(-deg(8.0) * lift(t)))),
    ];
    for (name, f) in &tracks {
        let values: Vec<Quat> = times.iter().map(|&t| f(t)).collect();
        let mut out = Vec::with_capacity(values.len() * 3);
        for k in 0..values.len() {
            // glTF scales tangents by the key interval; these are per second.
            let (a, b) = (k.saturating_sub(1), (k + 1).min(values.len() - 1));
            let qb = if values[b].dot(values[a]) < 0.0 { -values[b] } else { values[b] };
            let tangent = (qb - values[a]) * (1.0 / (times[b] - times[a]));
            out.extend([tangent, values[k], tangent]);
        }
        let out = g.quats(&out);
        clip.channel(input, out, "CUBICSPLINE", node(find(joints, name)), "rotation");
    }
    let blink_t = [0.0f32, 0.6, 0.75, 1.5, 1.62];
    let blink_w = [0.0f32, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0];
    let (bi, bo) = (g.times(&blink_t), scalars(g, &blink_w));
    clip.channel(bi, bo, "STEP", 0, "weights");
    clip.finish("wave")
}

/// `twist`: both forearm twist joints turn about the forearm's axis from 0° to 150° and back
/// (LBS pinches the forearm past 90°); a squash-and-stretch on the morph weights.
fn twist(g: &mut GlbWriter, joints: &[Joint]) -> Value {
    let duration = 3.0f32;
    let times = key_times(31, duration);
    let input = g.times(&times);
    let mut clip = ClipBuilder::new();
    for (side, s) in [("L", 1.0f32), ("R", -1.0)] {
        let axis = arm_direction(s).normalize();
        let q: Vec<Quat> = times
            .iter()
            .map(|&t| {
                let u = (PI * t / duration).sin();
                Quat::from_axis_angle(axis, deg(150.0) * u * u)
            })
            .collect();
        let out = g.quats(&q);
        clip.channel(input, out, "LINEAR", node(find(joints, &format!("forearm_twist.{side}"))), "rotation");
    }
    let squash_t = [0.0f32, 0.5, 1.0, 2.0, 3.0];
    let squash_w = [0.0f32, 0.0, 0.0, 0.8, 0.0, 0.0, 0.0, 0.6, 0.0, 0.0];
    let (si, so) = (g.times(&squash_t), scalars(g, &squash_w));
    clip.channel(si, so, "LINEAR", 0, "weights");
    clip.finish("twist")
}

/// The morph targets' deltas: `blink` flattens the eyes, `squash` lowers and widens the body.
fn morph_targets(mesh: &Mesh) -> [(Vec<Vec3>, Vec<Vec3>); 2] {
    let mut blink = (Vec::new(), Vec::new());
    let mut squash = (Vec::new(), Vec::new());
    let (sx, sy) = (1.08f32, 0.88f32);
    for vert in &mesh.vertices {
        let (p, n) = (Vec3::from(vert.position), Vec3::from(vert.normal));
        let on_eye = [1.0f32, -1.0]
            .iter()
            .any(|&s| (p - v(EYE_R * 1.7 * s, EYE_Y, EYE_Z)).length() < EYE_R * 1.25 && p.z > EYE_Z - 0.005);
        blink.0.push(if on_eye { v(0.0, (EYE_Y - p.y) * 0.85, 0.0) } else { Vec3::ZERO });
        blink.1.push(Vec3::ZERO);
        squash.0.push(v(p.x * (sx - 1.0), p.y * (sy - 1.0), p.z * (sx - 1.0)));
        let m = v(n.x / sx, n.y / sy, n.z / sx).try_normalize().unwrap_or(n);
        squash.1.push(m - n);
    }
    [blink, squash]
}

/// The default character as a GLB.
pub fn character() -> Vec<u8> {
    build(false)
}

/// File name of [`character_vrm`].
pub const CHARACTER_VRM: &str = "sinew.vrm";

/// The character as a VRM 1.0 file (`assets/sinew.vrm`): the same figure with a ponytail
/// (5 spring bones under the head) and a tail (6 under the hips) as `VRMC_springBone` chains
/// colliding with a head sphere and body capsules, the humanoid bone map and a `blink`
/// expression in `VRMC_vrm`, an MToon material, and a fourth clip, `swing`, that sways the
/// hips and turns the head so the springs follow through. CC0, like everything sinew makes.
pub fn character_vrm() -> Vec<u8> {
    build(true)
}

fn build(springs: bool) -> Vec<u8> {
    let joints = if springs { skeleton_with_springs() } else { skeleton() };
    let mesh = body_mesh(&if springs { body_parts_with_springs() } else { body_parts() });
    let (jw, ww) = skin_weights(&joints, &mesh);
    let positions: Vec<Vec3> = mesh.vertices.iter().map(|m| Vec3::from(m.position)).collect();
    let normals: Vec<Vec3> = mesh.vertices.iter().map(|m| Vec3::from(m.normal)).collect();
    let mut g = GlbWriter::default();
    let attributes = json!({
        "POSITION": g.vec3(&positions, true, Some(34962)),
        "NORMAL": g.vec3(&normals, false, Some(34962)),
        "JOINTS_0": g.joints_u16(&jw),
        "WEIGHTS_0": g.vec4(&ww, Some(34962)),
    });
    let targets: Vec<Value> = morph_targets(&mesh)
        .iter()
        .map(|(dp, dn)| json!({ "POSITION": g.vec3(dp, true, Some(34962)), "NORMAL": g.vec3(dn, false, Some(34962)) }))
        .collect();
    let indices = g.indices_u32(&mesh.indices);
    let ibm: Vec<Mat4> = joints.iter().map(|j| Mat4::from_translation(-j.head)).collect();
    let ibm = g.mat4(&ibm);
    let mut clips = vec![walk(&mut g, &joints), wave(&mut g, &joints), twist(&mut g, &joints)];
    if springs {
        clips.push(swing(&mut g, &joints));
    }
    let mut nodes = vec![json!({ "name": "sinew", "mesh": 0, "skin": 0 })];
    for (k, j) in joints.iter().enumerate() {
        let local = j.head - j.parent.map_or(Vec3::ZERO, |p| joints[p].head);
        let mut n = json!({ "name": j.name, "translation": local.to_array() });
        let children: Vec<usize> = (0..joints.len()).filter(|&c| joints[c].parent == Some(k)).map(node).collect();
        if !children.is_empty() {
            n["children"] = json!(children);
        }
        nodes.push(n);
    }
    let mut material = json!({ "name": "clay", "pbrMetallicRoughness": {
        "baseColorFactor": [0.36, 0.62, 0.78, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.55 } });
    if springs {
        material["extensions"] = json!({ "VRMC_materials_mtoon": {
            "specVersion": "1.0", "shadeColorFactor": [0.2, 0.36, 0.5], "shadingToonyFactor": 0.9 } });
    }
    let mut doc = json!({
        "scene": 0,
        "scenes": [{ "name": "sinew", "nodes": [0, 1] }],
        "nodes": nodes,
        "meshes": [{
            "name": "sinew",
            "primitives": [{ "attributes": attributes, "indices": indices, "material": 0, "targets": targets }],
            "weights": [0.0, 0.0],
            "extras": { "targetNames": ["blink", "squash"] },
        }],
        "materials": [material],
        "skins": [{ "name": "sinew rig", "joints": (1..=joints.len()).collect::<Vec<_>>(), "inverseBindMatrices": ibm, "skeleton": 1 }],
        "animations": clips,
    });
    if springs {
        doc["extensionsUsed"] = json!(["VRMC_vrm", "VRMC_springBone", "VRMC_materials_mtoon"]);
        doc["extensions"] = json!({ "VRMC_vrm": vrm_extension(&joints), "VRMC_springBone": spring_extension(&joints) });
    }
    g.finish(doc)
}

/// `VRMC_vrm`: meta (CC0), the humanoid bone map, the `blink` expression.
fn vrm_extension(joints: &[Joint]) -> Value {
    let mut bones = serde_json::Map::new();
    let mut bone = |vrm: &str, ours: &str| {
        bones.insert(vrm.to_string(), json!({ "node": node(find(joints, ours)) }));
    };
    for (vrm, ours) in [("hips", "hips"), ("spine", "spine"), ("chest", "chest"), ("neck", "neck"), ("head", "head")] {
        bone(vrm, ours);
    }
    for (side, s) in [("left", "L"), ("right", "R")] {
        for (vrm, ours) in [
            ("Shoulder", "clavicle"),
            ("UpperArm", "upperarm"),
            ("LowerArm", "forearm"),
            ("Hand", "hand"),
            ("UpperLeg", "thigh"),
            ("LowerLeg", "shin"),
            ("Foot", "foot"),
            ("Toes", "toe"),
        ] {
            bone(&format!("{side}{vrm}"), &format!("{ours}.{s}"));
        }
    }
    json!({
        "specVersion": "1.0",
        "meta": {
            "name": "sinew", "version": "1", "authors": ["the sinew project"],
            "licenseUrl": "https://vrm.dev/licenses/1.0/", "otherLicenseUrl": "https://creativecommons.org/publicdomain/zero/1.0/",
            "avatarPermission": "everyone", "commercialUsage": "corporation", "allowRedistribution": true,
            "modification": "allowModificationRedistribution", "creditNotation": "unnecessary"
        },
        "humanoid": { "humanBones": bones },
        "expressions": { "preset": { "blink": { "morphTargetBinds": [{ "node": 0, "index": 0, "weight": 1.0 }] } } },
    })
}

/// `VRMC_springBone`: the ponytail against the head sphere and the chest capsule, the tail
/// against the hips and thigh capsules.
fn spring_extension(joints: &[Joint]) -> Value {
    let at = |name: &str| node(find(joints, name));
    let sphere =
        |n: &str, o: [f32; 3], r: f32| json!({ "node": at(n), "shape": { "sphere": { "offset": o, "radius": r } } });
    let capsule = |n: &str, o: [f32; 3], t: [f32; 3], r: f32| json!({ "node": at(n), "shape": { "capsule": { "offset": o, "tail": t, "radius": r } } });
    let colliders = [
        sphere("head", [0.0, 0.12, 0.0], 0.11),
        capsule("chest", [0.0, -0.2, -0.01], [0.0, 0.08, -0.01], 0.13),
        capsule("hips", [-0.07, -0.02, 0.0], [0.07, -0.02, 0.0], 0.13),
        capsule("thigh.L", [0.0, 0.0, 0.0], [0.0, -0.42, 0.015], 0.08),
        capsule("thigh.R", [0.0, 0.0, 0.0], [0.0, -0.42, 0.015], 0.08),
    ];
    let chain = |name: &str, n: usize, stiffness: f32, gravity: f32, drag: f32, hit: f32| -> Vec<Value> {
        (0..n)
            .map(|k| {
                json!({ "node": at(&format!("{name}.{k}")), "hitRadius": hit, "stiffness": stiffness,
                        "gravityPower": gravity, "gravityDir": [0.0, -1.0, 0.0], "dragForce": drag })
            })
            .collect()
    };
    json!({
        "specVersion": "1.0",
        "colliders": colliders,
        "colliderGroups": [
            { "name": "head", "colliders": [0] },
            { "name": "body", "colliders": [1, 2] },
            { "name": "legs", "colliders": [3, 4] },
        ],
        "springs": [
            { "name": "ponytail", "joints": chain("ponytail", PONYTAIL.len(), 1.2, 0.6, 0.4, 0.02), "colliderGroups": [0, 1] },
            { "name": "tail", "joints": chain("tail", TAIL.len(), 0.8, 0.4, 0.3, 0.025), "colliderGroups": [1, 2] },
        ],
    })
}

/// `swing`: five seconds of the hips swaying side to side and back and forth and turning,
/// the chest leaning and the head turning and nodding (LINEAR keys at 30 per second, periodic
/// so it loops); the spring joints are not animated, the springs move them.
fn swing(g: &mut GlbWriter, joints: &[Joint]) -> Value {
    let duration = 5.0f32;
    let times = key_times(151, duration);
    let input = g.times(&times);
    let mut clip = ClipBuilder::new();
    // Frequencies that are whole multiples of 1/5 Hz, so the clip ends where it starts.
    let w = move |cycles: f32, t: f32| 2.0 * PI * cycles * t / duration;
    let hips: Vec<Vec3> = times
        .iter()
        .map(|&t| v(0.12 * w(3.0, t).sin(), 0.95 + 0.03 * w(6.0, t).cos(), 0.06 * w(2.0, t).sin()))
        .collect();
    let out = g.vec3(&hips, false, None);
    clip.channel(input, out, "LINEAR", node(find(joints, "hips")), "translation");
    let tracks: [RotationTrack; 3] = [
        ("hips", Box::new(move |t| Quat::from_rotation_y(deg(35.0) * w(2.0, t).sin()))),
        ("chest", Box::new(move |t| Quat::from_rotation_z(deg(12.0) * w(3.0, t).sin()))),
        (
            "head",
            Box::new(move |t| {
                Quat::from_rotation_y(deg(40.0) * w(4.0, t).sin()) * Quat::from_rotation_x(deg(15.0) * w(5.0, t).sin())
            }),
        ),
    ];
    for (name, f) in &tracks {
        let q: Vec<Quat> = times.iter().map(|&t| f(t)).collect();
        let out = g.quats(&q);
        clip.channel(input, out, "LINEAR", node(find(joints, name)), "rotation");
    }
    clip.finish("swing")
}
