//! Rig check (`sinew check`): what will go wrong with this character in an engine, found from
//! the imported [`Scene`] alone (plain data in, [`Finding`]s out; no GPU).
//!
//! Objects are JSON pointers into the file (`/skins/0/joints/3`, `/meshes/1/primitives/0`,
//! `/animations/2/channels/5`). Mesh, skin, node and animation indices are the file's; primitive
//! and channel indices count what the importer kept, so they shift only where the import
//! warnings say a primitive or channel was skipped.
//!
//! Pose-dependent checks sample every clip at [`SAMPLE_HZ`] plus its last key, with slerp.

mod bound;
mod posed;
pub mod report;
pub mod rig;
mod weld;

use std::collections::HashSet;

use glam::{Mat4, Quat, Vec3};
#[cfg(test)]
use rayon::prelude::*;

use crate::anim::pose;
use crate::anim::sample::{self, RotationBlend, SampleContext};
use crate::anim::{Interpolation, Keys, Property};
use crate::scene::{Primitive, Scene};

/// `|Σw − 1|` above this is [`WEIGHTS_NOT_NORMALIZED`]: wider than the rounding of 8-bit
/// normalized weights (4 × ½ / 255 ≈ 0.008) so quantized files stay quiet.
pub const WEIGHT_SUM_EPSILON: f32 = 0.01;
/// Influences most engines keep per vertex.
pub const MAX_INFLUENCES: usize = 4;
/// A rest-pose offset counts as a bind-pose mismatch above this fraction of the mesh's bounding
/// box diagonal (float noise in exported matrices stays well below it).
pub const BIND_EPSILON_REL: f32 = 1e-4;
/// Scale components differing by more than this fraction of the largest are non-uniform.
pub const SCALE_EPSILON_REL: f32 = 1e-3;
/// Joint counts that common skinning paths cap a skin at: 8-bit joint indices / many
/// engines' 256-bone skins, and 1024 for the larger uniform- or texture-based palettes.
pub const JOINT_CAPS: [usize; 2] = [256, 1024];
/// Twist of a joint about its bone relative to its parent above this, in degrees, is where
/// LBS visibly collapses the blended vertices (the candy wrapper).
pub const TWIST_LIMIT_DEG: f32 = 90.0;
/// A triangle whose area grows or shrinks by more than this factor between the rest pose
/// and a clip's pose is stretched.
pub const AREA_FACTOR: f32 = 4.0;
/// Float slack on [`AREA_FACTOR`], so a triangle at exactly 4× (SimpleSkin's at 90°) is not
/// reported as "more than" it.
const AREA_SLACK: f32 = 1e-3;
/// Area floor of STRETCHED_TRIANGLES, as a fraction of the primitive's median rest area: a
/// sliver (marching-cubes and decimated meshes have many) changes its area by large factors
/// while staying invisible, so growth is measured against at least this floor and a triangle
/// below it is not reported for shrinking.
pub const SLIVER_REL: f32 = 0.25;
/// Poses the pose loop tests each primitive at in one go (their palettes kept together).
const POSE_BATCH: usize = 64;
/// Sampling rate of the pose-dependent checks (CANDY_WRAPPER_RISK, STRETCHED_TRIANGLES).
pub const SAMPLE_HZ: f32 = 30.0;

pub const WEIGHTS_NOT_NORMALIZED: &str = "WEIGHTS_NOT_NORMALIZED";
pub const TOO_MANY_INFLUENCES: &str = "TOO_MANY_INFLUENCES";
pub const UNWEIGHTED_VERTEX: &str = "UNWEIGHTED_VERTEX";
pub const UNUSED_JOINT: &str = "UNUSED_JOINT";
pub const BIND_POSE_MISMATCH: &str = "BIND_POSE_MISMATCH";
pub const NON_UNIFORM_SCALE: &str = "NON_UNIFORM_SCALE";
pub const QUATERNION_HEMISPHERE_FLIP: &str = "QUATERNION_HEMISPHERE_FLIP";
pub const JOINT_CAP: &str = "JOINT_CAP";
pub const CANDY_WRAPPER_RISK: &str = "CANDY_WRAPPER_RISK";
pub const STRETCHED_TRIANGLES: &str = "STRETCHED_TRIANGLES";

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    Error,
    Warning,
    Info,
}

impl Severity {
    pub fn as_str(self) -> &'static str {
        match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
            Severity::Info => "info",
        }
    }
}

/// One thing wrong with the rig.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Finding {
    pub code: &'static str,
    pub severity: Severity,
    /// JSON pointer to the object in the file.
    pub object: String,
    /// Affected vertices, triangles, keys or joints, where that applies.
    pub count: Option<usize>,
    pub message: String,
    /// Figures for tests and tools (not printed): the bind offset, a twist angle in degrees, an
    /// area ratio; and the clip time where it applies.
    #[serde(skip)]
    pub value: Option<f32>,
    #[serde(skip)]
    pub time: Option<f32>,
    /// The clip `time` belongs to (index into `Scene::clips`).
    #[serde(skip)]
    pub clip: Option<usize>,
    /// The vertices a finding about vertices or triangles is about (WEIGHTS_NOT_NORMALIZED,
    /// TOO_MANY_INFLUENCES, UNWEIGHTED_VERTEX, BIND_POSE_MISMATCH, STRETCHED_TRIANGLES), for
    /// the viewer's highlight. Not in `--json`.
    #[serde(skip)]
    pub vertices: Option<Vertices>,
}

impl Finding {
    fn new(code: &'static str, severity: Severity, object: String, count: Option<usize>, message: String) -> Self {
        Self { code, severity, object, count, message, value: None, time: None, clip: None, vertices: None }
    }
}

/// Most vertices a finding keeps for the highlight (the rest are counted in
/// [`Vertices::total`]).
pub const MAX_HIGHLIGHT: usize = 4096;

/// Vertices of one primitive that a finding is about: indices into
/// `scene.meshes[mesh].primitives[primitive].positions` (the importer's vertices, which is
/// what the renderer draws), at most [`MAX_HIGHLIGHT`] of them spread evenly over all
/// `total`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Vertices {
    pub mesh: usize,
    pub primitive: usize,
    pub indices: Vec<u32>,
    pub total: usize,
}

impl Vertices {
    /// `vs` (ascending) of primitive `primitive` of mesh `mesh`, capped.
    pub fn capped(mesh: usize, primitive: usize, vs: &[usize]) -> Self {
        let step = vs.len().div_ceil(MAX_HIGHLIGHT).max(1);
        let indices = vs.iter().step_by(step).map(|&v| v as u32).collect();
        Self { mesh, primitive, indices, total: vs.len() }
    }
}

/// What clicking a finding in the viewer does: select a joint (skin, joint) for the skeleton
/// and weight view, and/or scrub a clip to a time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Target {
    pub joint: Option<(usize, usize)>,
    pub seek: Option<(usize, f32)>,
}

impl Finding {
    pub fn target(&self) -> Target {
        let parts: Vec<&str> = self.object.split('/').collect();
        let joint = match parts.as_slice() {
            ["", "skins", s, "joints", j] => s.parse().ok().zip(j.parse().ok()),
            _ => None,
        };
        Target { joint, seek: self.clip.zip(self.time) }
    }
}

/// What `--json` prints.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Report {
    pub file: String,
    pub findings: Vec<Finding>,
}

impl Report {
    pub fn has_errors(&self) -> bool {
        self.findings.iter().any(|f| f.severity == Severity::Error)
    }
}

/// Which clips the animation checks look at: all, or one (`--clip`).
#[derive(Clone, Copy, Debug, Default)]
pub struct Options {
    pub clip: Option<usize>,
}

/// Every check on `scene`, errors first.
pub fn check(scene: &Scene, options: Options) -> Vec<Finding> {
    check_merged(scene, options, true)
}

/// [`check`], with exact repeats of a vertex checked once (`merge`) or each on its own (the
/// reference the merged check is tested against).
fn check_merged(scene: &Scene, options: Options, merge: bool) -> Vec<Finding> {
    let mut out = Vec::new();
    let clips: Vec<usize> = match options.clip {
        Some(c) if c < scene.clips.len() => vec![c],
        Some(_) => Vec::new(),
        None => (0..scene.clips.len()).collect(),
    };
    // RUST_LOG=sinew::check=debug: each stage's time.
    let mut clock = std::time::Instant::now();
    let mut lap = |stage: &str| {
        log::debug!("{stage}: {:.1} ms", clock.elapsed().as_secs_f64() * 1e3);
        clock = std::time::Instant::now();
    };
    // Exact repeats of a vertex (an unindexed file's) are checked once: see `weld`.
    let welds = if merge {
        weld::weld_all(scene)
    } else {
        scene.meshes.iter().map(|m| m.primitives.iter().map(|_| None).collect()).collect()
    };
    lap("weld");
    weights(scene, &welds, &mut out);
    lap("weights");
    unused_joints(scene, &welds, &mut out);
    joint_caps(scene, &mut out);
    lap("joints");
    bind_pose(scene, &welds, &mut out);
    lap("bind pose");
    scales(scene, &clips, &mut out);
    hemisphere(scene, &clips, &mut out);
    lap("keys");
    posed(scene, &clips, &welds, &mut out);
    lap("posed");
    note_shifted_indices(scene, &mut out);
    out.sort_by_key(|f| f.severity);
    out
}

/// Primitive and channel numbers count what the importer kept; where its warnings say it
/// skipped some of that mesh or animation, the message says so (the pointer may be early).
fn note_shifted_indices(scene: &Scene, out: &mut [Finding]) {
    for f in out.iter_mut() {
        let parts: Vec<&str> = f.object.split('/').collect();
        let prefix = match parts.as_slice() {
            ["", "meshes", m, "primitives", _] => format!("mesh {m} primitive "),
            ["", "animations", a, "channels", _] => format!("animation {a} ("),
            _ => continue,
        };
        if scene.warnings.iter().any(|w| w.starts_with(&prefix) && w.contains("skipped")) {
            f.message +=
                " (the import skipped some of its siblings, so the index counts the kept ones: see `sinew info`)";
        }
    }
}

fn node_name(scene: &Scene, n: usize) -> String {
    let name = &scene.nodes[n].name;
    if name.is_empty() { format!("node {n}") } else { format!("'{name}'") }
}

fn mesh_label(scene: &Scene, m: usize, p: usize) -> String {
    format!("mesh '{}' primitive {p}", scene.meshes[m].name)
}

/// (mesh node, mesh, skin) for every skinned mesh node of the displayed scene.
fn skinned_nodes(scene: &Scene) -> Vec<(usize, usize, usize)> {
    scene
        .mesh_nodes()
        .filter_map(|n| {
            let node = &scene.nodes[n];
            let (m, s) = (node.mesh?, node.skin?);
            (m < scene.meshes.len() && s < scene.skins.len()).then_some((n, m, s))
        })
        .collect()
}

/// Influences of vertex `v` with weight above zero.
fn influences(p: &Primitive, v: usize) -> impl Iterator<Item = (usize, f32)> + '_ {
    (0..8).filter(move |&k| p.weights[v][k] > 0.0).map(move |k| (p.joints[v][k] as usize, p.weights[v][k]))
}

/// Merged vertices per `[mesh][primitive]` (see [`weld`]).
type Welds = [Vec<Option<weld::Welded>>];

fn weights(scene: &Scene, welds: &Welds, out: &mut Vec<Finding>) {
    for (m, mesh) in scene.meshes.iter().enumerate() {
        for (pi, p) in mesh.primitives.iter().enumerate() {
            if !p.is_skinned() {
                continue;
            }
            let w = welds[m][pi].as_ref();
            let object = format!("/meshes/{m}/primitives/{pi}");
            let n = p.positions.len();
            let off: Vec<usize> = weld::select(p, w, |v| {
                let s = p.weight_sums.get(v).copied().unwrap_or(1.0);
                s > 0.0 && (s - 1.0).abs() > WEIGHT_SUM_EPSILON
            });
            if let Some(&worst) =
                off.iter().max_by(|&&a, &&b| (p.weight_sums[a] - 1.0).abs().total_cmp(&(p.weight_sums[b] - 1.0).abs()))
            {
                let mut f = Finding::new(
                    WEIGHTS_NOT_NORMALIZED,
                    Severity::Warning,
                    object.clone(),
                    Some(off.len()),
                    format!(
                        "{}: {} of {n} vertices have weights that do not sum to 1 (±{WEIGHT_SUM_EPSILON}); worst: vertex {} sums to {:.4}. sinew renormalizes them, engines may not",
                        mesh_label(scene, m, pi),
                        off.len(),
                        worst,
                        p.weight_sums[worst]
                    ),
                );
                f.vertices = Some(Vertices::capped(m, pi, &off));
                out.push(f);
            }
            let many: Vec<usize> = weld::select(p, w, |v| influences(p, v).count() > MAX_INFLUENCES);
            if let Some(&first) = many.first() {
                let most = many.iter().map(|&v| influences(p, v).count()).max().unwrap_or(0);
                let mut f = Finding::new(
                    TOO_MANY_INFLUENCES,
                    Severity::Warning,
                    object.clone(),
                    Some(many.len()),
                    format!(
                        "{}: {} vertices have more than {MAX_INFLUENCES} joint influences (up to {most}, first: vertex {}); engines that keep {MAX_INFLUENCES} drop the smallest and the shape changes",
                        mesh_label(scene, m, pi),
                        many.len(),
                        first
                    ),
                );
                f.vertices = Some(Vertices::capped(m, pi, &many));
                out.push(f);
            }
            let none: Vec<usize> = weld::select(p, w, |v| influences(p, v).next().is_none());
            if let Some(&first) = none.first() {
                let mut f = Finding::new(
                    UNWEIGHTED_VERTEX,
                    Severity::Error,
                    object,
                    Some(none.len()),
                    format!(
                        "{}: {} of {n} skinned vertices have all weights zero (first: vertex {}); they do not follow any joint (engines leave them behind or collapse them to the origin)",
                        mesh_label(scene, m, pi),
                        none.len(),
                        first
                    ),
                );
                f.vertices = Some(Vertices::capped(m, pi, &none));
                out.push(f);
            }
        }
    }
}

/// Joints of skin `s` that some vertex of a mesh drawn with it depends on.
fn used_joints(scene: &Scene, welds: &Welds, s: usize) -> Vec<bool> {
    let mut used = vec![false; scene.skins[s].joints.len()];
    let meshes: HashSet<usize> = skinned_nodes(scene).into_iter().filter(|x| x.2 == s).map(|x| x.1).collect();
    for &m in &meshes {
        for (pi, p) in scene.meshes[m].primitives.iter().enumerate().filter(|(_, p)| p.is_skinned()) {
            for v in weld::visit(p, welds[m][pi].as_ref()) {
                for (j, _) in influences(p, v) {
                    if let Some(u) = used.get_mut(j) {
                        *u = true;
                    }
                }
            }
        }
    }
    used
}

fn unused_joints(scene: &Scene, welds: &Welds, out: &mut Vec<Finding>) {
    let drawn: HashSet<usize> = skinned_nodes(scene).into_iter().map(|x| x.2).collect();
    for s in 0..scene.skins.len() {
        // A skin no drawn mesh uses says nothing about its joints.
        if !drawn.contains(&s) {
            continue;
        }
        for (j, used) in used_joints(scene, welds, s).into_iter().enumerate() {
            if !used {
                let n = scene.skins[s].joints[j];
                out.push(Finding::new(
                    UNUSED_JOINT,
                    Severity::Info,
                    format!("/skins/{s}/joints/{j}"),
                    None,
                    format!(
                        "joint {j} ({}, /nodes/{n}) of skin '{}': no vertex depends on it (fine for a helper or end bone; otherwise it costs a palette slot for nothing)",
                        node_name(scene, n),
                        scene.skins[s].name
                    ),
                ));
            }
        }
    }
}

fn joint_caps(scene: &Scene, out: &mut Vec<Finding>) {
    for (s, skin) in scene.skins.iter().enumerate() {
        let over: Vec<String> = JOINT_CAPS.iter().filter(|&&c| skin.joints.len() > c).map(|c| c.to_string()).collect();
        if !over.is_empty() {
            out.push(Finding::new(
                JOINT_CAP,
                Severity::Warning,
                format!("/skins/{s}"),
                Some(skin.joints.len()),
                format!(
                    "skin '{}' has {} joints, more than the common cap(s) of {} joints per skin (8-bit joint indices and many engines stop at 256; GPU palettes often at 1024): split the mesh",
                    skin.name,
                    skin.joints.len(),
                    over.join(" and ")
                ),
            ));
        }
    }
}

/// Positions of `p` skinned with `palette` (LBS; unweighted vertices stay put): the plain
/// loop the pose loop's kernels are tested against.
#[cfg(test)]
fn skin_positions(p: &Primitive, palette: &[Mat4], out: &mut Vec<Vec3>) {
    out.resize(p.positions.len(), Vec3::ZERO);
    out.par_iter_mut().enumerate().with_min_len(4096).for_each(|(v, o)| {
        let mut m = Mat4::ZERO;
        let mut any = false;
        for (j, w) in influences(p, v) {
            m += palette.get(j).copied().unwrap_or(Mat4::IDENTITY) * w;
            any = true;
        }
        *o = if any { m.transform_point3(p.positions[v]) } else { p.positions[v] };
    });
}

fn bind_pose(scene: &Scene, welds: &Welds, out: &mut Vec<Finding>) {
    let mut globals = Vec::new();
    pose::global_matrices(scene, &pose::rest_pose(scene), &mut globals);
    let mut palette = Vec::new();
    // Worst per skin: (offset, worst joint, vertices beyond epsilon, mismatched joints, mesh,
    // and those vertices of the primitive).
    type Worst = (f32, usize, usize, HashSet<usize>, usize, Vertices);
    let mut worst: Vec<Option<Worst>> = vec![None; scene.skins.len()];
    for (node, m, s) in skinned_nodes(scene) {
        pose::joint_palette(scene, s, node, &globals, &mut palette);
        for (pi, p) in scene.meshes[m].primitives.iter().enumerate().filter(|(_, p)| p.is_skinned()) {
            let w = welds[m][pi].as_ref();
            // Every accessor vertex sits where its merged vertex does: the same box.
            let mut bounds = crate::scene::Aabb::EMPTY;
            w.map_or(&p.positions, |w| &w.positions).iter().for_each(|&v| bounds.extend(v));
            let eps = (BIND_EPSILON_REL * bounds.diagonal()).max(1e-6);
            let mut beyond = Vec::new();
            let mut joints = HashSet::new();
            let (mut max, mut max_joint) = (0.0f32, 0);
            // Repeats of a merged vertex give its values again: none changes `max` (a strict
            // comparison) or `joints`, and `beyond` is spread to them below.
            for v in weld::visit(p, w) {
                let mut m4 = Mat4::ZERO;
                let mut any = false;
                for (j, w) in influences(p, v) {
                    let pj = palette.get(j).copied().unwrap_or(Mat4::IDENTITY);
                    m4 += pj * w;
                    any = true;
                    let dj = (pj.transform_point3(p.positions[v]) - p.positions[v]).length();
                    if dj > eps {
                        joints.insert(j);
                    }
                    if dj > max {
                        (max, max_joint) = (dj, j);
                    }
                }
                let d = if any { (m4.transform_point3(p.positions[v]) - p.positions[v]).length() } else { 0.0 };
                if d > eps && d.is_finite() {
                    beyond.push(v);
                }
            }
            if let Some(w) = w {
                let mut hit = vec![false; w.source.len()];
                beyond.iter().for_each(|&v| hit[w.remap[v] as usize] = true);
                beyond = weld::spread(w, &hit);
            }
            if !beyond.is_empty() && worst[s].as_ref().is_none_or(|w| max > w.0) {
                let highlight = Vertices::capped(m, pi, &beyond);
                worst[s] = Some((max, max_joint, beyond.len(), joints, m, highlight));
            }
        }
    }
    for (s, w) in worst.into_iter().enumerate() {
        let Some((offset, j, beyond, joints, m, highlight)) = w else { continue };
        let skin = &scene.skins[s];
        let n = skin.joints[j];
        let mut f = Finding::new(
            BIND_POSE_MISMATCH,
            Severity::Warning,
            format!("/skins/{s}/joints/{j}"),
            Some(beyond),
            format!(
                "skin '{}': the inverse bind matrices of {} of {} joints are not the inverse of their rest pose, so without animation {beyond} vertices of mesh '{}' sit up to {offset:.4} away from the modelled shape (worst: joint {j}, {}, /nodes/{n})",
                skin.name,
                joints.len(),
                skin.joints.len(),
                scene.meshes[m].name,
                node_name(scene, n)
            ),
        );
        f.value = Some(offset);
        f.vertices = Some(highlight);
        out.push(f);
    }
}

fn joint_nodes(scene: &Scene) -> Vec<usize> {
    let mut v: Vec<usize> = scene.skins.iter().flat_map(|s| s.joints.iter().copied()).collect();
    v.sort_unstable();
    v.dedup();
    v
}

fn non_uniform(s: Vec3) -> bool {
    let big = s.abs().max_element();
    big > 0.0 && ((s.x - s.y).abs().max((s.y - s.z).abs()).max((s.x - s.z).abs()) > SCALE_EPSILON_REL * big)
}

fn scales(scene: &Scene, clips: &[usize], out: &mut Vec<Finding>) {
    let joints = joint_nodes(scene);
    for &n in &joints {
        let node = &scene.nodes[n];
        // A kept matrix is one TRS cannot express (shear): non-uniform by definition.
        let rest = node.rest_matrix.map(|m| m.to_scale_rotation_translation().0).unwrap_or(node.rest.scale);
        if non_uniform(rest) || node.rest_matrix.is_some() {
            out.push(Finding::new(
                NON_UNIFORM_SCALE,
                Severity::Warning,
                format!("/nodes/{n}"),
                None,
                format!(
                    "joint {} has a non-uniform rest scale ({:.4}, {:.4}, {:.4}){}: DQS handles scale apart from the rotation and some engines ignore it",
                    node_name(scene, n),
                    rest.x,
                    rest.y,
                    rest.z,
                    if node.rest_matrix.is_some() { " with shear" } else { "" }
                ),
            ));
        }
    }
    for &c in clips {
        let clip = &scene.clips[c];
        for (t, track) in clip.tracks.iter().enumerate() {
            let (Property::Scale, Keys::Vec3(keys)) = (track.property, &track.keys) else { continue };
            if joints.binary_search(&track.node).is_err() {
                continue;
            }
            let stride = if track.interpolation == Interpolation::CubicSpline { 3 } else { 1 };
            let off = stride / 2;
            let bad: Vec<usize> = (0..track.times.len())
                .filter(|&k| keys.get(k * stride + off).is_some_and(|&s| non_uniform(s)))
                .collect();
            if let (Some(&first), Some(&last)) = (bad.first(), bad.last()) {
                let s = keys[first * stride + off];
                let mut f = Finding::new(
                    NON_UNIFORM_SCALE,
                    Severity::Warning,
                    format!("/animations/{c}/channels/{t}"),
                    Some(bad.len()),
                    format!(
                        "clip '{}' scales joint {} non-uniformly at {} of {} keys, t = {:.3}–{:.3} s (first: ({:.3}, {:.3}, {:.3})): DQS handles scale apart from the rotation and some engines ignore it",
                        clip.name,
                        node_name(scene, track.node),
                        bad.len(),
                        track.times.len(),
                        track.times[first],
                        track.times[last],
                        s.x,
                        s.y,
                        s.z
                    ),
                );
                (f.time, f.clip) = (Some(track.times[first]), Some(c));
                out.push(f);
            }
        }
    }
}

fn hemisphere(scene: &Scene, clips: &[usize], out: &mut Vec<Finding>) {
    for &c in clips {
        let clip = &scene.clips[c];
        for (t, track) in clip.tracks.iter().enumerate() {
            let (Property::Rotation, Keys::Quat(keys)) = (track.property, &track.keys) else { continue };
            if track.interpolation == Interpolation::Step {
                continue;
            }
            let stride = if track.interpolation == Interpolation::CubicSpline { 3 } else { 1 };
            let off = stride / 2;
            let values: Vec<Quat> =
                (0..track.times.len()).filter_map(|k| keys.get(k * stride + off).copied()).collect();
            let flips: Vec<usize> =
                values.windows(2).enumerate().filter(|(_, w)| w[0].dot(w[1]) < 0.0).map(|(k, _)| k).collect();
            if let Some(&k) = flips.first() {
                let mut f = Finding::new(
                    QUATERNION_HEMISPHERE_FLIP,
                    Severity::Warning,
                    format!("/animations/{c}/channels/{t}"),
                    Some(flips.len()),
                    format!(
                        "clip '{}', rotation of {}: {} consecutive key pair(s) have a negative dot product (first: keys {k} and {}, t = {:.3} s); nlerp and component-wise interpolation take the long way round (slerp corrects it): negate the second key",
                        clip.name,
                        node_name(scene, track.node),
                        flips.len(),
                        k + 1,
                        track.times[k]
                    ),
                );
                (f.time, f.clip) = (Some(track.times[k]), Some(c));
                out.push(f);
            }
        }
    }
}

/// Sample times of a clip: every 1/SAMPLE_HZ s and its last key.
fn sample_times(duration: f32) -> Vec<f32> {
    if !(duration.is_finite() && duration > 0.0) {
        return vec![0.0];
    }
    // Bounded so a file with an absurd duration cannot make the check run for hours.
    let n = ((duration * SAMPLE_HZ).ceil() as usize).min(100_000);
    let mut t: Vec<f32> = (0..n).map(|k| k as f32 / SAMPLE_HZ).collect();
    t.push(duration);
    t
}

/// Twist angle (radians, 0..π) of `q` about the unit `axis`.
fn twist_angle(q: Quat, axis: Vec3) -> f32 {
    let along = Vec3::new(q.x, q.y, q.z).dot(axis).abs();
    2.0 * along.atan2(q.w.abs())
}

/// Pose-dependent checks: candy-wrapper twist and stretched triangles over every clip.
fn posed(scene: &Scene, clips: &[usize], welds: &Welds, out: &mut Vec<Finding>) {
    if clips.is_empty() {
        return;
    }
    let started = std::time::Instant::now();
    let nodes = skinned_nodes(scene);
    let pairs = twist_pairs(scene, &nodes, welds);
    log::debug!("posed: joint pairs {:.1} ms", started.elapsed().as_secs_f64() * 1e3);
    let rest = RestAreas::new(scene, &nodes, welds);
    log::debug!("posed: rest areas {:.1} ms", started.elapsed().as_secs_f64() * 1e3);
    let worst = sweep_poses(scene, clips, &pairs, &rest, welds);
    twist_findings(scene, clips, &pairs, &worst.twist, out);
    stretch_findings(scene, &rest, &worst, out);
}

/// A joint pair the candy-wrapper check watches: (skin, joint, parent joint, bone axis in
/// bind space).
type TwistPair = (usize, usize, usize, Vec3);

/// Candy wrapper: the (joint, nearest joint ancestor) pairs of each skin that share vertices —
/// only there does LBS blend the two — with the bone axis between them.
fn twist_pairs(scene: &Scene, nodes: &[(usize, usize, usize)], welds: &Welds) -> Vec<TwistPair> {
    let mut pairs = Vec::new();
    for s in 0..scene.skins.len() {
        let skin = &scene.skins[s];
        let shared = shared_joint_pairs(scene, nodes, welds, s);
        for (j, &n) in skin.joints.iter().enumerate() {
            // The nearest ancestor that is a joint of this skin.
            let mut up = scene.nodes[n].parent;
            let parent = loop {
                match up {
                    Some(a) => match skin.joints.iter().position(|&x| x == a) {
                        Some(p) => break Some(p),
                        None => up = scene.nodes[a].parent,
                    },
                    None => break None,
                }
            };
            let Some(p) = parent else { continue };
            if !shared.contains(&(p.min(j), p.max(j))) {
                continue;
            }
            let (Some(ij), Some(ip)) = (skin.inverse_bind.get(j), skin.inverse_bind.get(p)) else { continue };
            let axis = ij.inverse().w_axis.truncate() - ip.inverse().w_axis.truncate();
            if let Some(axis) = axis.try_normalize() {
                pairs.push((s, j, p, axis));
            }
        }
    }
    pairs
}

/// The joint pairs `(a, b)`, `a < b`, that influence one vertex together in a mesh drawn
/// with skin `s`.
fn shared_joint_pairs(
    scene: &Scene,
    nodes: &[(usize, usize, usize)],
    welds: &Welds,
    s: usize,
) -> HashSet<(usize, usize)> {
    let mut shared = HashSet::new();
    for &(_, m, _) in nodes.iter().filter(|x| x.2 == s) {
        for (pi, p) in scene.meshes[m].primitives.iter().enumerate().filter(|(_, p)| p.is_skinned()) {
            // Neighbouring vertices mostly share their joints: each vertex's set is
            // compared with the last one's before any pair goes into the set.
            let mut last = ([0usize; 8], usize::MAX);
            for v in weld::visit(p, welds[m][pi].as_ref()) {
                let mut inf = [0usize; 8];
                let mut n = 0;
                for (j, _) in influences(p, v) {
                    inf[n] = j;
                    n += 1;
                }
                if n < 2 || (n == last.1 && inf[..n] == last.0[..n]) {
                    continue;
                }
                last = (inf, n);
                for &a in &inf[..n] {
                    for &b in &inf[..n] {
                        if a < b {
                            shared.insert((a, b));
                        }
                    }
                }
            }
        }
    }
    shared
}

/// Stretched triangles: per skinned (mesh node, primitive), the rest pose's triangle areas,
/// the sliver floor below which a triangle is not judged, and the packed vertices.
struct RestAreas {
    /// (mesh node, mesh, skin, primitive).
    prims: Vec<(usize, usize, usize, usize)>,
    /// Of the merged vertices where the primitive has them (see [`weld`]).
    packed: Vec<posed::Packed>,
    areas: Vec<Vec<f32>>,
    /// [`SLIVER_REL`] of the median rest area (at least the smallest positive float).
    tiny: Vec<f32>,
}

impl RestAreas {
    fn new(scene: &Scene, nodes: &[(usize, usize, usize)], welds: &Welds) -> Self {
        let mut globals = Vec::new();
        pose::global_matrices(scene, &pose::rest_pose(scene), &mut globals);
        let mut palette = Vec::new();
        let mut buf = Vec::new();
        let mut areas: Vec<Vec<f32>> = Vec::new();
        let mut prims = Vec::new();
        let mut packed = Vec::new();
        for &(node, m, s) in nodes {
            pose::joint_palette(scene, s, node, &globals, &mut palette);
            for (pi, p) in scene.meshes[m].primitives.iter().enumerate().filter(|(_, p)| p.is_skinned()) {
                let w = welds[m][pi].as_ref();
                let pk = match w {
                    Some(w) => posed::Packed::of(p, w.source.iter().copied()),
                    None => posed::Packed::new(p),
                };
                let (positions, indices) = w.map_or((&p.positions, &p.indices), |w| (&w.positions, &w.indices));
                pk.skin_all(positions, &palette, &mut buf);
                areas.push(posed::areas(&buf, indices));
                prims.push((node, m, s, pi));
                packed.push(pk);
            }
        }
        let tiny = areas
            .iter()
            .map(|a| {
                let mut sorted = a.clone();
                let mid = sorted.len() / 2;
                let median =
                    if sorted.is_empty() { 0.0 } else { *sorted.select_nth_unstable_by(mid, f32::total_cmp).1 };
                (SLIVER_REL * median).max(f32::MIN_POSITIVE)
            })
            .collect();
        Self { prims, packed, areas, tiny }
    }
}

/// (factor, clip, time, triangle, area ratio)
type Stretch = (f32, usize, f32, usize, f32);

/// What the pose sweep found.
struct Worst {
    /// Per (clip, pair): the largest twist and its time.
    twist: Vec<Vec<(f32, f32)>>,
    /// Per primitive: the worst stretch in any clip.
    stretch: Vec<Option<Stretch>>,
    /// Per primitive and triangle: beyond the factor in any clip.
    stretched: Vec<Vec<bool>>,
}

/// Every pose of every clip, in batches: sample the batch's poses (twists measured on the
/// way) and build their palettes, then test each primitive at all of them at once.
fn sweep_poses(scene: &Scene, clips: &[usize], pairs: &[TwistPair], rest: &RestAreas, welds: &Welds) -> Worst {
    let rest_local = pose::rest_pose(scene);
    let mut local = rest_local.clone();
    let mut posed_globals = Vec::new();
    let mut palette = Vec::new();
    let prims = &rest.prims;
    let mut worst = Worst {
        twist: vec![vec![(0.0, 0.0); pairs.len()]; scene.clips.len()],
        stretch: vec![None; prims.len()],
        stretched: rest.areas.iter().map(|a| vec![false; a.len()]).collect(),
    };
    let poses: Vec<(usize, f32)> =
        clips.iter().flat_map(|&c| sample_times(scene.clips[c].duration).into_iter().map(move |t| (c, t))).collect();
    let limit = AREA_FACTOR * (1.0 + AREA_SLACK);
    let mut ctx: Vec<SampleContext> = scene.clips.iter().map(SampleContext::new).collect();
    let mut batch_palettes: Vec<Vec<Mat4>> = vec![Vec::new(); prims.len()];
    for batch in poses.chunks(POSE_BATCH) {
        batch_palettes.iter_mut().for_each(Vec::clear);
        for &(c, t) in batch {
            local.copy_from_slice(&rest_local);
            sample::sample_clip(&scene.clips[c], t, &mut ctx[c], RotationBlend::Slerp, &mut local);
            pose::global_matrices(scene, &local, &mut posed_globals);
            for (k, &(s, j, p, axis)) in pairs.iter().enumerate() {
                let skin = &scene.skins[s];
                let mj = posed_globals[skin.joints[j]] * skin.inverse_bind[j];
                let mp = posed_globals[skin.joints[p]] * skin.inverse_bind[p];
                let (_, q, _) = (mp.inverse() * mj).to_scale_rotation_translation();
                let a = twist_angle(q, axis);
                if a.is_finite() && a > worst.twist[c][k].0 {
                    worst.twist[c][k] = (a, t);
                }
            }
            for (k, &(node, _, s, _)) in prims.iter().enumerate() {
                pose::joint_palette(scene, s, node, &posed_globals, &mut palette);
                batch_palettes[k].extend_from_slice(&palette);
            }
        }
        for (k, &(_, m, s, pi)) in prims.iter().enumerate() {
            let p = &scene.meshes[m].primitives[pi];
            let (positions, indices) =
                welds[m][pi].as_ref().map_or((&p.positions, &p.indices), |w| (&w.positions, &w.indices));
            let test = posed::Stretch {
                positions,
                indices,
                packed: &rest.packed[k],
                rest: &rest.areas[k],
                tiny: rest.tiny[k],
                limit,
            };
            // What `joint_palette` makes per pose.
            let joints = scene.skins[s].joints.len().min(scene.skins[s].inverse_bind.len());
            let found = test.batch(&batch_palettes[k], joints, batch.len(), &mut worst.stretched[k]);
            for (&(c, t), w) in batch.iter().zip(found) {
                if let Some((factor, tri, r)) = w
                    && worst.stretch[k].is_none_or(|w| factor > w.0)
                {
                    worst.stretch[k] = Some((factor, c, t, tri, r));
                }
            }
        }
    }
    worst
}

/// [`CANDY_WRAPPER_RISK`] for each (clip, pair) that twists past [`TWIST_LIMIT_DEG`].
fn twist_findings(
    scene: &Scene,
    clips: &[usize],
    pairs: &[TwistPair],
    worst_twist: &[Vec<(f32, f32)>],
    out: &mut Vec<Finding>,
) {
    for &c in clips {
        for (k, &(s, j, p, _)) in pairs.iter().enumerate() {
            let (angle, t) = worst_twist[c][k];
            let deg = angle.to_degrees();
            if deg > TWIST_LIMIT_DEG {
                let skin = &scene.skins[s];
                let mut f = Finding::new(
                    CANDY_WRAPPER_RISK,
                    Severity::Warning,
                    format!("/skins/{s}/joints/{j}"),
                    None,
                    format!(
                        "clip '{}': joint {j} ({}) twists {deg:.1}° about its bone relative to joint {p} ({}) at t = {t:.3} s (over {TWIST_LIMIT_DEG}°): LBS collapses the vertices they share (candy wrapper); use DQS or add a twist joint",
                        scene.clips[c].name,
                        node_name(scene, skin.joints[j]),
                        node_name(scene, skin.joints[p])
                    ),
                );
                (f.value, f.time, f.clip) = (Some(deg), Some(t), Some(c));
                out.push(f);
            }
        }
    }
}

/// [`STRETCHED_TRIANGLES`] for each primitive with a triangle beyond [`AREA_FACTOR`], with
/// the stretched triangles' corners as its vertices.
fn stretch_findings(scene: &Scene, rest: &RestAreas, worst: &Worst, out: &mut Vec<Finding>) {
    for (k, &(_, m, _, pi)) in rest.prims.iter().enumerate() {
        let Some((factor, c, t, tri, ratio)) = worst.stretch[k] else { continue };
        let change = if ratio > 1.0 {
            format!("grows {ratio:.1}×")
        } else {
            format!("shrinks to {:.1}% of its rest area", 100.0 * ratio)
        };
        let stretched = &worst.stretched[k];
        let count = stretched.iter().filter(|&&b| b).count();
        let mut f = Finding::new(
            STRETCHED_TRIANGLES,
            Severity::Warning,
            format!("/meshes/{m}/primitives/{pi}"),
            Some(count),
            format!(
                "{}: {count} of {} triangles grow or shrink by more than {AREA_FACTOR}× in area between the rest pose and a clip (worst: triangle {tri} {change} in clip '{}' at t = {t:.3} s): LBS volume loss or bad weights",
                mesh_label(scene, m, pi),
                rest.areas[k].len(),
                scene.clips[c].name
            ),
        );
        (f.value, f.time, f.clip) = (Some(factor), Some(t), Some(c));
        // The corners of the stretched triangles.
        let p = &scene.meshes[m].primitives[pi];
        let mut corner = vec![false; p.positions.len()];
        for (ix, _) in p.indices.chunks_exact(3).zip(stretched).filter(|(_, s)| **s) {
            for &i in ix {
                if let Some(c) = corner.get_mut(i as usize) {
                    *c = true;
                }
            }
        }
        let vs: Vec<usize> = (0..corner.len()).filter(|&v| corner[v]).collect();
        f.vertices = Some(Vertices::capped(m, pi, &vs));
        out.push(f);
    }
}

/// Area of triangle `t` (three indices; out of range reads the origin, never panics): the
/// plain form of the pose loop's area test.
#[cfg(test)]
fn area(positions: &[Vec3], t: &[u32]) -> f32 {
    let [a, b, c] = [t[0], t[1], t[2]].map(|i| positions.get(i as usize).copied().unwrap_or(Vec3::ZERO));
    0.5 * (b - a).cross(c - a).length()
}

/// Triangle areas of `positions` indexed by `indices`.
#[cfg(test)]
fn areas(positions: &[Vec3], indices: &[u32]) -> Vec<f32> {
    indices.par_chunks_exact(3).with_min_len(4096).map(|t| area(positions, t)).collect()
}

/// The findings as a plain-text table (what `sinew check` prints without `--json`).
pub fn table(report: &Report) -> String {
    let mut s = format!("{}: {} finding(s)\n", report.file, report.findings.len());
    if report.findings.is_empty() {
        return s;
    }
    let ow = report.findings.iter().map(|f| f.object.len()).max().unwrap_or(6).max(6);
    s += &format!("{:<8} {:<27} {:<ow$} {:>6}  message\n", "severity", "code", "object", "count");
    for f in &report.findings {
        let count = f.count.map(|c| c.to_string()).unwrap_or_else(|| "-".into());
        s += &format!("{:<8} {:<27} {:<ow$} {:>6}  {}\n", f.severity.as_str(), f.code, f.object, count, f.message);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn twist_is_the_rotation_about_the_axis_only() {
        let q = Quat::from_rotation_y(120f32.to_radians()) * Quat::from_rotation_z(0.3);
        // A pure swing has no twist; a twist about the axis is all twist, past 180° too.
        assert!(twist_angle(Quat::from_rotation_z(1.0), Vec3::Y) < 1e-6);
        assert!((twist_angle(Quat::from_rotation_y(2.0), Vec3::Y) - 2.0).abs() < 1e-5);
        assert!((twist_angle(Quat::from_rotation_y(4.0), Vec3::Y) - (2.0 * PI_F - 4.0)).abs() < 1e-5);
        assert!(twist_angle(q, Vec3::Y).to_degrees() > 100.0);
    }
    const PI_F: f32 = std::f32::consts::PI;

    /// `p` unindexed: every triangle corner its own vertex (each attribute gathered).
    fn unindexed(p: &Primitive) -> Primitive {
        let ix: Vec<usize> = p.indices.iter().map(|&i| i as usize).collect();
        fn gather<T: Copy>(v: &[T], ix: &[usize]) -> Vec<T> {
            if v.is_empty() { Vec::new() } else { ix.iter().map(|&i| v[i]).collect() }
        }
        Primitive {
            positions: gather(&p.positions, &ix),
            normals: gather(&p.normals, &ix),
            uvs: gather(&p.uvs, &ix),
            uvs1: gather(&p.uvs1, &ix),
            colors: gather(&p.colors, &ix),
            tangents: gather(&p.tangents, &ix),
            joints: gather(&p.joints, &ix),
            weights: gather(&p.weights, &ix),
            weight_sums: gather(&p.weight_sums, &ix),
            indices: (0..ix.len() as u32).collect(),
            targets: p
                .targets
                .iter()
                .map(|t| crate::scene::MorphTarget {
                    positions: gather(&t.positions, &ix),
                    normals: gather(&t.normals, &ix),
                    tangents: gather(&t.tangents, &ix),
                })
                .collect(),
            dqs_blend: gather(&p.dqs_blend, &ix),
            ..p.clone()
        }
    }

    /// On unindexed copies of every defect rig (each vertex repeated per triangle), checking
    /// each merged vertex once gives exactly the findings of checking every vertex: codes,
    /// counts, messages, figures and the accessor vertices named.
    #[test]
    fn merged_vertices_give_the_findings_of_every_vertex() {
        let (mut with_vertices, mut merged) = (0, 0);
        let mut files: Vec<Vec<u8>> = rig::Defect::ALL.iter().map(|&d| rig::rig(Some(d))).collect();
        files.push(crate::assets::tentacle_with(30, 24));
        for bytes in files {
            let mut scene = crate::scene::import_slice(&bytes, "rig.glb", None).unwrap();
            for p in scene.meshes.iter_mut().flat_map(|m| &mut m.primitives) {
                *p = unindexed(p);
            }
            merged += weld::weld_all(&scene).iter().flatten().filter(|w| w.is_some()).count();
            let a = check_merged(&scene, Options::default(), true);
            let b = check_merged(&scene, Options::default(), false);
            assert_eq!(a, b);
            with_vertices += a.iter().filter(|f| f.vertices.is_some()).count();
        }
        assert!(merged >= rig::Defect::ALL.len(), "{merged} primitives merged");
        assert!(with_vertices >= 5, "{with_vertices} findings name vertices");
    }

    #[test]
    fn scale_uniformity_and_sample_times() {
        assert!(!non_uniform(Vec3::splat(2.0)));
        assert!(non_uniform(Vec3::new(1.0, 1.01, 1.0)));
        assert!(non_uniform(Vec3::new(-1.0, 1.0, 1.0)), "a mirror is not uniform either");
        assert!(!non_uniform(Vec3::ZERO));
        let t = sample_times(1.0);
        assert_eq!((t.len(), t[1], *t.last().unwrap()), (31, 1.0 / 30.0, 1.0));
        assert_eq!(sample_times(f32::NAN), vec![0.0]);
    }
}
