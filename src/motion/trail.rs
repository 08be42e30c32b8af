//! Motion trails (Maya's motion trail, Blender's motion path): a joint's world position over
//! the clip — or a window around the current time — as a line, with a tick at every frame
//! (spacing is the distance between ticks) and a marker at every key of the joint's tracks.

use glam::Vec3;

use super::{PoseAt, frame_times};
use crate::anim::Clip;
use crate::instance::Instance;
use crate::render::LineVertex;
use crate::scene::Scene;

/// Which joints, over which times.
#[derive(Clone, Debug, PartialEq)]
pub struct TrailSpec {
    pub nodes: Vec<usize>,
    /// Seconds before and after the current time; None: the whole clip.
    pub window: Option<f32>,
    /// Ticks per second (the frames the path is sampled at).
    pub fps: f32,
}

/// One joint's (or one vertex's) path.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trail {
    /// The joint's node; for a vertex trail ([`sample_vertex`]), the mesh node it is on.
    pub node: usize,
    /// The frame times and the joint's world position at each.
    pub times: Vec<f32>,
    pub points: Vec<Vec3>,
    /// The joint's world position at each key time of its tracks (and its parents' when it
    /// has none of its own) inside the sampled span, and those times.
    pub keys: Vec<Vec3>,
    pub key_times: Vec<f32>,
}

/// The key times that move `node`: its own tracks' keys, else its nearest animated parent's
/// (a joint driven only from above moves at its parent's keys). Sorted, deduplicated.
pub fn key_times(scene: &Scene, clip: &Clip, node: usize) -> Vec<f32> {
    let mut at = Some(node);
    while let Some(n) = at {
        let mut times: Vec<f32> =
            clip.tracks.iter().filter(|t| t.node == n).flat_map(|t| t.times.iter().copied()).collect();
        if !times.is_empty() {
            times.sort_by(f32::total_cmp);
            times.dedup_by(|a, b| (*a - *b).abs() < 1e-6);
            return times;
        }
        at = scene.nodes.get(n).and_then(|node| node.parent);
    }
    Vec::new()
}

/// The span a trail covers at `time` in a clip of `duration`.
pub fn span(spec: &TrailSpec, time: f32, duration: f32) -> (f32, f32) {
    match spec.window {
        Some(w) => ((time - w).max(0.0), (time + w).min(duration)),
        None => (0.0, duration),
    }
}

/// Samples every joint of `spec` over `[start, end]` by posing `scratch` through `pose`, and
/// at the clip's key times inside it. `clip`: the clip whose keys are marked (None: no keys).
pub fn sample(
    scene: &Scene,
    clip: Option<&Clip>,
    spec: &TrailSpec,
    (start, end): (f32, f32),
    pose: &mut impl PoseAt,
    scratch: &mut Instance,
) -> Vec<Trail> {
    let mut times = Vec::new();
    frame_times(start, end, spec.fps, &mut times);
    let mut trails: Vec<Trail> = spec
        .nodes
        .iter()
        .map(|&node| Trail { node, times: times.clone(), points: Vec::with_capacity(times.len()), ..Trail::default() })
        .collect();
    for &t in &times {
        pose.pose_at(t, scratch);
        for trail in &mut trails {
            trail.points.push(scratch.globals[trail.node].w_axis.truncate());
        }
    }
    let Some(clip) = clip else { return trails };
    for trail in &mut trails {
        for t in key_times(scene, clip, trail.node).into_iter().filter(|&t| t >= start - 1e-5 && t <= end + 1e-5) {
            pose.pose_at(t, scratch);
            trail.keys.push(scratch.globals[trail.node].w_axis.truncate());
            trail.key_times.push(t);
        }
    }
    trails
}

/// A tick's length for a scene of `radius`: small beside the character, visible at any zoom
/// that frames it.
pub fn tick_size(radius: f32) -> f32 {
    radius * 0.025
}

/// A vertex of the skinned mesh: primitive `primitive` of mesh `mesh`, its `index` in the
/// primitive's accessors.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VertexRef {
    pub mesh: usize,
    pub primitive: usize,
    pub index: u32,
}

/// A vertex's world path over `[start, end]`: the vertex skinned (and morphed) as `skinning`
/// draws it — the mode, Blend's DQS share, and whether Blend ignores the file's per-vertex
/// shares — (see [`crate::highlight::points`]) at every frame, and at the clip's keys (those of
/// every track, since a vertex moves with all its joints). None when the vertex is not drawn.
pub fn sample_vertex(
    scene: &Scene,
    clip: Option<&Clip>,
    vertex: VertexRef,
    (skinning, dqs_blend, ignore_dqs_maps): (crate::view::SkinningMode, f32, bool),
    (start, end, fps): (f32, f32, f32),
    pose: &mut impl PoseAt,
    scratch: &mut Instance,
) -> Option<Trail> {
    let node = scene.mesh_nodes().find(|&n| scene.nodes[n].mesh == Some(vertex.mesh))?;
    let which = crate::check::Vertices {
        mesh: vertex.mesh,
        primitive: vertex.primitive,
        indices: vec![vertex.index],
        total: 1,
    };
    let mut out = Vec::new();
    let mut at = |t: f32, scratch: &mut Instance| {
        pose.pose_at(t, scratch);
        crate::highlight::points(scene, scratch, &which, skinning, dqs_blend, ignore_dqs_maps, &mut out);
        out.first().copied()
    };
    let mut trail = Trail { node, ..Trail::default() };
    frame_times(start, end, fps, &mut trail.times);
    for &t in &trail.times {
        trail.points.push(at(t, scratch)?);
    }
    let mut keys: Vec<f32> = clip.map_or(Vec::new(), |c| c.tracks.iter().flat_map(|t| t.times.clone()).collect());
    keys.sort_by(f32::total_cmp);
    keys.dedup_by(|a, b| (*a - *b).abs() < 1e-6);
    for t in keys.into_iter().filter(|&t| t >= start - 1e-5 && t <= end + 1e-5) {
        trail.keys.push(at(t, scratch)?);
        trail.key_times.push(t);
    }
    Some(trail)
}

/// The trail's colours: the path, the frame ticks, the key markers.
pub const PATH_COLOR: [f32; 4] = [1.0, 0.78, 0.2, 1.0];
pub const TICK_COLOR: [f32; 4] = [1.0, 1.0, 1.0, 1.0];
pub const KEY_COLOR: [f32; 4] = [1.0, 0.25, 0.45, 1.0];

/// Keeps the frames and keys of `trail` within `[lo, hi]` seconds (a window around a time).
pub fn keep_within(trail: &mut Trail, lo: f32, hi: f32) {
    let inside = |s: f32| s >= lo - 1e-5 && s <= hi + 1e-5;
    let (times, points) = (std::mem::take(&mut trail.times), std::mem::take(&mut trail.points));
    (trail.times, trail.points) = times.into_iter().zip(points).filter(|(s, _)| inside(*s)).unzip();
    let (times, keys) = (std::mem::take(&mut trail.key_times), std::mem::take(&mut trail.keys));
    (trail.key_times, trail.keys) = times.into_iter().zip(keys).filter(|(s, _)| inside(*s)).unzip();
}

/// The trail as line pairs: the path, a tick across it at every frame (`size` long, in world
/// units), and a diamond as wide as a tick at every key.
pub fn lines(trail: &Trail, size: f32, out: &mut Vec<LineVertex>) {
    let v = |p: Vec3, color: [f32; 4]| LineVertex { position: p.to_array(), color };
    for w in trail.points.windows(2) {
        out.extend([v(w[0], PATH_COLOR), v(w[1], PATH_COLOR)]);
    }
    for (i, &p) in trail.points.iter().enumerate() {
        // Across the path: perpendicular to the local direction, in the plane with +Y.
        let (a, b) = (trail.points[i.saturating_sub(1)], trail.points[(i + 1).min(trail.points.len() - 1)]);
        let dir = (b - a).normalize_or_zero();
        let side = dir.cross(Vec3::Y).try_normalize().unwrap_or(Vec3::X) * (size * 0.5);
        out.extend([v(p - side, TICK_COLOR), v(p + side, TICK_COLOR)]);
    }
    for &k in &trail.keys {
        let (x, y, z) = (Vec3::X * size * 0.5, Vec3::Y * size * 0.5, Vec3::Z * size * 0.5);
        for (a, b) in [(x, y), (y, -x), (-x, -y), (-y, x), (z, y), (y, -z), (-z, -y), (-y, z)] {
            out.extend([v(k + a, KEY_COLOR), v(k + b, KEY_COLOR)]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_trail_draws_one_segment_per_frame_step_one_tick_per_frame_and_a_diamond_per_key() {
        let trail = Trail {
            node: 0,
            times: vec![0.0, 0.5, 1.0],
            points: vec![Vec3::ZERO, Vec3::X, Vec3::new(2.0, 0.0, 0.0)],
            keys: vec![Vec3::ZERO],
            key_times: vec![0.0],
        };
        let mut out = Vec::new();
        lines(&trail, 0.1, &mut out);
        assert_eq!(out.len(), 2 * (2 + 3 + 8));
        // The middle tick lies across the path (along Z for a path along X), 0.1 long.
        let tick = &out[2 * 2 + 2..2 * 2 + 4];
        let (a, b) = (Vec3::from(tick[0].position), Vec3::from(tick[1].position));
        assert!((a.distance(b) - 0.1).abs() < 1e-6 && (a - b).x.abs() < 1e-6);
    }
}
