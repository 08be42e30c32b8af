//! A generated rig for the rig check's tests: a clean three-joint limb, and the same limb with
//! one problem put in on purpose ([`Defect`]), so each finding can be shown to appear — and a
//! clean rig to give none.
//!
//! The limb: a closed cylinder (radius 0.25, y = 0..2, 41 rings of 16 vertices, then two caps),
//! joints `root` (y = 0), `mid` (y = 0.7), `tip` (y = 1.4) in a chain, weights blended over
//! ±0.3 around each joint. Clip `wave` (2 s, LINEAR keys every 0.25 s) bends `mid` and `tip`
//! about +Z from 0° to 45° each.

use std::f32::consts::PI;

use glam::{Mat4, Quat, Vec3};
use serde_json::json;

use crate::assets::{GlbWriter, chain_weights, cylinder};

/// Vertices per ring of the limb.
pub const SEGMENTS: usize = 16;
const RINGS: usize = 41;
const JOINT_Y: [f32; 3] = [0.0, 0.7, 1.4];

/// One problem to put into the rig.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Defect {
    /// Ring 0's weights scaled by 0.5 (16 vertices sum to 0.5).
    WeightsNotNormalized,
    /// Ring 10 gets a second weight set: 5 influences per vertex (16 vertices), root's share
    /// split over root and three helper joints (skin joints 3–5) that sit on it.
    TooManyInfluences,
    /// Ring 5's weights all zero (16 vertices).
    UnweightedVertex,
    /// A fourth joint `spare` (child of `tip`, skin joint 3) that no vertex uses.
    UnusedJoint,
    /// `tip`'s inverse bind matrix moved 0.5 along x (skin joint 2).
    BindPoseMismatch,
    /// Channel 2: `tip` scales to (1.2, 1, 1) over the clip.
    NonUniformScale,
    /// Key 4 of channel 0 (`mid`'s rotation) negated: the same rotation on the far hemisphere.
    HemisphereFlip,
    /// 300 joints (the extra 297 are unused leaves under `tip`).
    JointCap,
    /// `tip` twists about its bone (+Y) to 120° instead of bending (skin joint 2).
    CandyWrapper,
    /// One vertex of ring 30 (in `tip`'s segment) weighted to `root`: a bad paint stroke.
    StretchedTriangles,
}

impl Defect {
    pub const ALL: [Defect; 10] = [
        Defect::WeightsNotNormalized,
        Defect::TooManyInfluences,
        Defect::UnweightedVertex,
        Defect::UnusedJoint,
        Defect::BindPoseMismatch,
        Defect::NonUniformScale,
        Defect::HemisphereFlip,
        Defect::JointCap,
        Defect::CandyWrapper,
        Defect::StretchedTriangles,
    ];
}

/// JOINTS_n and WEIGHTS_n of one set.
type WeightSet = (Vec<[u16; 4]>, Vec<[f32; 4]>);

/// The limb as a `.glb`, clean (`None`) or with one defect.
pub fn rig(defect: Option<Defect>) -> Vec<u8> {
    sized(defect, RINGS, SEGMENTS)
}

/// The clean limb with `rings` × `segments` vertices (for timing the check on big meshes;
/// the ring numbers in [`Defect`] assume the default size).
pub fn sized_clean(rings: usize, segments: usize) -> Vec<u8> {
    sized(None, rings, segments)
}

fn sized(defect: Option<Defect>, rings: usize, segments: usize) -> Vec<u8> {
    let (positions, normals, indices) = cylinder(0.25, 2.0, rings, segments);
    let ((jw, ww), second) = limb_weights(defect, &positions, segments);
    // Buffer order is the file's layout: attributes, indices, inverse binds, clip.
    let mut g = GlbWriter::default();
    let mut attributes = json!({
        "POSITION": g.vec3(&positions, true, Some(34962)),
        "NORMAL": g.vec3(&normals, false, Some(34962)),
        "JOINTS_0": g.joints_u16(&jw),
        "WEIGHTS_0": g.vec4(&ww, Some(34962)),
    });
    if let Some((j1, w1)) = second {
        attributes["JOINTS_1"] = json!(g.joints_u16(&j1));
        attributes["WEIGHTS_1"] = json!(g.vec4(&w1, Some(34962)));
    }
    let idx = g.indices_u32(&indices);
    let spares = Spares::of(defect);
    let ibm = g.mat4(&inverse_binds(defect, spares));
    let (samplers, channels) = wave_clip(&mut g, defect);
    let extra = spares.count;
    let doc = json!({
        "scene": 0,
        "scenes": [{ "name": "rig check limb", "nodes": [0, 1] }],
        "nodes": limb_nodes(spares),
        "meshes": [{ "name": "limb", "primitives": [{ "attributes": attributes, "indices": idx }] }],
        "skins": [{ "name": "limb rig", "joints": (1..4 + extra).collect::<Vec<_>>(), "inverseBindMatrices": ibm, "skeleton": 1 }],
        "animations": [{ "name": "wave", "samplers": samplers, "channels": channels }],
    });
    g.finish(doc)
}

/// The chain's weights (set 0) with the defect's weight changes, and the second set that
/// [`Defect::TooManyInfluences`] adds.
fn limb_weights(defect: Option<Defect>, positions: &[Vec3], segments: usize) -> (WeightSet, Option<WeightSet>) {
    let ring = |r: usize| r * segments..(r + 1) * segments;
    let (mut jw, mut ww) = chain_weights(positions, &JOINT_Y, 0.3);
    let mut second: Option<WeightSet> = None;
    match defect {
        Some(Defect::WeightsNotNormalized) => ring(0).for_each(|v| ww[v].iter_mut().for_each(|w| *w *= 0.5)),
        Some(Defect::UnweightedVertex) => ring(5).for_each(|v| ww[v] = [0.0; 4]),
        Some(Defect::TooManyInfluences) => {
            let (mut j1, mut w1) = (vec![[0u16; 4]; positions.len()], vec![[0f32; 4]; positions.len()]);
            // Ring 10 blends root and mid; root's share is split over root and three helper
            // joints that sit exactly on it, so the shape is the same but with 5 influences.
            for v in ring(10) {
                let [r, m, _, _] = ww[v];
                let q = if jw[v][0] == 0 { r } else { m } / 4.0;
                let mid = if jw[v][0] == 0 { m } else { r };
                (jw[v], ww[v]) = ([0, 3, 4, 5], [q; 4]);
                (j1[v], w1[v]) = ([1, 0, 0, 0], [mid, 0.0, 0.0, 0.0]);
            }
            second = Some((j1, w1));
        }
        Some(Defect::StretchedTriangles) => {
            let v = ring(30).start;
            (jw[v], ww[v]) = ([0, 0, 0, 0], [1.0, 0.0, 0.0, 0.0]);
        }
        _ => {}
    }
    ((jw, ww), second)
}

/// Joints beyond root, mid and tip (nodes 4.., skin joints 3..): helpers on root
/// ([`Defect::TooManyInfluences`]), else leaves 0.5 above tip, each turned about +Y.
#[derive(Clone, Copy)]
struct Spares {
    count: usize,
    under_root: bool,
}

impl Spares {
    fn of(defect: Option<Defect>) -> Self {
        let (count, under_root) = match defect {
            Some(Defect::UnusedJoint) => (1, false),
            Some(Defect::JointCap) => (297, false),
            Some(Defect::TooManyInfluences) => (3, true),
            _ => (0, false),
        };
        Self { count, under_root }
    }

    /// Spare `e`'s local translation and rotation.
    fn local(self, e: usize) -> (Vec3, Quat) {
        if self.under_root {
            (Vec3::ZERO, Quat::IDENTITY)
        } else {
            (Vec3::new(0.0, 0.5, 0.0), Quat::from_rotation_y(2.0 * PI * e as f32 / self.count as f32))
        }
    }
}

/// Inverse bind matrices: root, mid, tip at their rest heights (tip's moved for
/// [`Defect::BindPoseMismatch`]), then the spares at their rest pose.
fn inverse_binds(defect: Option<Defect>, spares: Spares) -> Vec<Mat4> {
    let mut ibm: Vec<Mat4> = JOINT_Y.iter().map(|&y| Mat4::from_translation(Vec3::new(0.0, -y, 0.0))).collect();
    if defect == Some(Defect::BindPoseMismatch) {
        ibm[2] = Mat4::from_translation(Vec3::new(0.5, 0.0, 0.0)) * ibm[2];
    }
    let base = if spares.under_root { Mat4::IDENTITY } else { Mat4::from_translation(Vec3::new(0.0, JOINT_Y[2], 0.0)) };
    ibm.extend((0..spares.count).map(|e| {
        let (t, r) = spares.local(e);
        (base * Mat4::from_rotation_translation(r, t)).inverse()
    }));
    ibm
}

/// Clip `wave`'s samplers and channels (written into `g`): mid and tip bend about +Z, or the
/// defect's keys instead.
fn wave_clip(g: &mut GlbWriter, defect: Option<Defect>) -> (Vec<serde_json::Value>, Vec<serde_json::Value>) {
    let times: Vec<f32> = (0..9).map(|k| k as f32 * 0.25).collect();
    let t_acc = g.times(&times);
    let bend = |k: usize| Quat::from_rotation_z(45f32.to_radians() * k as f32 / 8.0);
    let mut mid: Vec<Quat> = (0..9).map(bend).collect();
    if defect == Some(Defect::HemisphereFlip) {
        mid[4] = -mid[4];
    }
    let tip: Vec<Quat> = match defect {
        Some(Defect::CandyWrapper) => {
            (0..9).map(|k| Quat::from_rotation_y(120f32.to_radians() * k as f32 / 8.0)).collect()
        }
        _ => (0..9).map(bend).collect(),
    };
    let mid_acc = g.quats(&mid);
    let tip_acc = g.quats(&tip);
    let mut samplers = vec![
        json!({ "input": t_acc, "output": mid_acc, "interpolation": "LINEAR" }),
        json!({ "input": t_acc, "output": tip_acc, "interpolation": "LINEAR" }),
    ];
    let mut channels = vec![
        json!({ "sampler": 0, "target": { "node": 2, "path": "rotation" } }),
        json!({ "sampler": 1, "target": { "node": 3, "path": "rotation" } }),
    ];
    if defect == Some(Defect::NonUniformScale) {
        let s: Vec<Vec3> = (0..9).map(|k| Vec3::new(1.0 + 0.2 * k as f32 / 8.0, 1.0, 1.0)).collect();
        let s_acc = g.vec3(&s, false, None);
        samplers.push(json!({ "input": t_acc, "output": s_acc, "interpolation": "LINEAR" }));
        channels.push(json!({ "sampler": 2, "target": { "node": 3, "path": "scale" } }));
    }
    (samplers, channels)
}

/// Nodes: 0 mesh, 1 root, 2 mid, 3 tip, then the spares (under root or tip).
fn limb_nodes(spares: Spares) -> Vec<serde_json::Value> {
    let mut nodes = vec![
        json!({ "name": "limb", "mesh": 0, "skin": 0 }),
        json!({ "name": "root", "children": [2] }),
        json!({ "name": "mid", "translation": [0.0, JOINT_Y[1], 0.0], "children": [3] }),
        json!({ "name": "tip", "translation": [0.0, JOINT_Y[2] - JOINT_Y[1], 0.0] }),
    ];
    let extra = spares.count;
    if extra > 0 {
        let ids: Vec<usize> = (4..4 + extra).collect();
        if spares.under_root {
            nodes[1]["children"] = json!([2].into_iter().chain(ids).collect::<Vec<_>>());
        } else {
            nodes[3]["children"] = json!(ids);
        }
        for e in 0..extra {
            let (t, r) = spares.local(e);
            nodes.push(json!({ "name": format!("spare{e}"), "translation": t.to_array(), "rotation": r.to_array() }));
        }
    }
    nodes
}
