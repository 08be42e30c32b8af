//! `sinew gen-big --layout`: the large tentacle written in several glTF layouts, so the
//! import is measured on more than one way of storing the same mesh.

use glam::Vec3;
use serde_json::{Value, json};

use super::GlbWriter;

/// How the large tentacle's mesh is stored. Every layout has the same triangles, skin and
/// clip; only the storage differs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BigLayout {
    /// Indexed, with NORMAL (the default, and the small tentacle asset's layout).
    Normals,
    /// Indexed, without NORMAL (drawn flat).
    NoNormals,
    /// Not indexed (three vertices per triangle) and without NORMAL.
    Unindexed,
    /// Indexed with NORMAL, split into [`PARTS_PRIMS`] primitives of one mesh.
    ManyPrims,
    /// Indexed with NORMAL, split into [`PARTS_NODES`] nodes, each with its own mesh, all
    /// skinned by the one skin.
    ManyNodes,
    /// Indexed with NORMAL; POSITION stores every 8th vertex through a sparse substitution
    /// (its slot in the dense view is zero).
    Sparse,
}

/// Primitives of [`BigLayout::ManyPrims`].
pub const PARTS_PRIMS: usize = 100;
/// Nodes (and meshes) of [`BigLayout::ManyNodes`].
pub const PARTS_NODES: usize = 1000;

impl BigLayout {
    /// Every layout, with its command-line name.
    pub const ALL: [(&'static str, BigLayout); 6] = [
        ("normals", BigLayout::Normals),
        ("no-normals", BigLayout::NoNormals),
        ("unindexed", BigLayout::Unindexed),
        ("many-prims", BigLayout::ManyPrims),
        ("many-nodes", BigLayout::ManyNodes),
        ("sparse", BigLayout::Sparse),
    ];

    /// The layout called `name` on the command line.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.iter().find(|(n, _)| *n == name).map(|(_, l)| *l)
    }

    pub fn name(self) -> &'static str {
        Self::ALL.iter().find(|(_, l)| *l == self).map_or("?", |(n, _)| n)
    }
}

/// A skinned chain mesh to store: positions, normals, indices and the chain's joints.
pub(super) struct ChainMesh<'a> {
    pub positions: &'a [Vec3],
    pub normals: &'a [Vec3],
    pub indices: &'a [u32],
    pub joint_y: &'a [f32],
    pub blend: f32,
}

/// Writes `m` in `layout`; returns the glTF meshes, the nodes that draw them (each skinned by
/// skin 0; the caller adds them to the scene) and the inverse bind matrices accessor.
pub(super) fn write_mesh(g: &mut GlbWriter, m: &ChainMesh, layout: BigLayout) -> (Vec<Value>, Vec<Value>, usize) {
    let material = 0;
    let one = |attributes: Value, idx: Option<usize>| {
        let mut p = json!({ "attributes": attributes, "material": material });
        if let Some(i) = idx {
            p["indices"] = json!(i);
        }
        p
    };
    let tentacle_node = |mesh: usize| json!({ "name": "tentacle", "mesh": mesh, "skin": 0 });
    match layout {
        BigLayout::Normals => {
            let (attributes, idx, ibm) = g.skinned_chain_mesh(m.positions, m.normals, m.indices, m.joint_y, m.blend);
            let mesh = json!({ "name": "tentacle", "primitives": [one(attributes, Some(idx))] });
            (vec![mesh], vec![tentacle_node(0)], ibm)
        }
        BigLayout::NoNormals | BigLayout::Unindexed => {
            let (positions, indices) = if layout == BigLayout::Unindexed {
                (m.indices.iter().map(|&i| m.positions[i as usize]).collect(), Vec::new())
            } else {
                (m.positions.to_vec(), m.indices.to_vec())
            };
            let (jw, ww) = super::chain_weights(&positions, m.joint_y, m.blend);
            let attributes = json!({
                "POSITION": g.vec3(&positions, true, Some(34962)),
                "JOINTS_0": g.joints_u16(&jw),
                "WEIGHTS_0": g.vec4(&ww, Some(34962)),
            });
            let idx = (!indices.is_empty()).then(|| g.indices_u32(&indices));
            let ibm = g.mat4(&super::chain_ibm(m.joint_y));
            let mesh = json!({ "name": "tentacle", "primitives": [one(attributes, idx)] });
            (vec![mesh], vec![tentacle_node(0)], ibm)
        }
        BigLayout::ManyPrims | BigLayout::ManyNodes => {
            let parts = if layout == BigLayout::ManyPrims { PARTS_PRIMS } else { PARTS_NODES };
            let mut prims = Vec::new();
            for (positions, normals, indices) in split(m, parts) {
                let sub = ChainMesh { positions: &positions, normals: &normals, indices: &indices, ..*m };
                let (attributes, idx) = chain_attributes(g, &sub);
                prims.push(one(attributes, Some(idx)));
            }
            let ibm = g.mat4(&super::chain_ibm(m.joint_y));
            if layout == BigLayout::ManyPrims {
                (vec![json!({ "name": "tentacle", "primitives": prims })], vec![tentacle_node(0)], ibm)
            } else {
                let meshes = prims
                    .into_iter()
                    .enumerate()
                    .map(|(k, p)| json!({ "name": format!("part{k}"), "primitives": [p] }));
                let nodes = (0..parts).map(|k| json!({ "name": format!("part{k}"), "mesh": k, "skin": 0 }));
                (meshes.collect(), nodes.collect(), ibm)
            }
        }
        BigLayout::Sparse => {
            let (jw, ww) = super::chain_weights(m.positions, m.joint_y, m.blend);
            let attributes = json!({
                "POSITION": sparse_positions(g, m.positions),
                "NORMAL": g.vec3(m.normals, false, Some(34962)),
                "JOINTS_0": g.joints_u16(&jw),
                "WEIGHTS_0": g.vec4(&ww, Some(34962)),
            });
            let idx = g.indices_u32(m.indices);
            let ibm = g.mat4(&super::chain_ibm(m.joint_y));
            let mesh = json!({ "name": "tentacle", "primitives": [one(attributes, Some(idx))] });
            (vec![mesh], vec![tentacle_node(0)], ibm)
        }
    }
}

/// POSITION, NORMAL, JOINTS_0, WEIGHTS_0 and indices of one part.
fn chain_attributes(g: &mut GlbWriter, m: &ChainMesh) -> (Value, usize) {
    let (jw, ww) = super::chain_weights(m.positions, m.joint_y, m.blend);
    let attributes = json!({
        "POSITION": g.vec3(m.positions, true, Some(34962)),
        "NORMAL": g.vec3(m.normals, false, Some(34962)),
        "JOINTS_0": g.joints_u16(&jw),
        "WEIGHTS_0": g.vec4(&ww, Some(34962)),
    });
    (attributes, g.indices_u32(m.indices))
}

/// The triangles cut into `parts` runs of consecutive triangles, each with its own compact
/// vertices (shared vertices are repeated in every part that uses them).
fn split(m: &ChainMesh, parts: usize) -> Vec<(Vec<Vec3>, Vec<Vec3>, Vec<u32>)> {
    let tris = m.indices.len() / 3;
    let per = tris.div_ceil(parts.max(1)).max(1);
    let mut remap = vec![u32::MAX; m.positions.len()];
    let mut out = Vec::new();
    for chunk in m.indices.chunks(per * 3) {
        let (mut p, mut n, mut idx) = (Vec::new(), Vec::new(), Vec::with_capacity(chunk.len()));
        for &i in chunk {
            let slot = &mut remap[i as usize];
            if *slot == u32::MAX {
                *slot = p.len() as u32;
                p.push(m.positions[i as usize]);
                n.push(m.normals[i as usize]);
            }
            idx.push(*slot);
        }
        for &i in chunk {
            remap[i as usize] = u32::MAX;
        }
        out.push((p, n, idx));
    }
    out
}

/// A POSITION accessor whose every 8th vertex comes from a sparse substitution.
fn sparse_positions(g: &mut GlbWriter, positions: &[Vec3]) -> usize {
    let picked: Vec<u32> = (0..positions.len() as u32).step_by(8).collect();
    let mut base = positions.to_vec();
    for &i in &picked {
        base[i as usize] = Vec3::ZERO;
    }
    let values: Vec<Vec3> = picked.iter().map(|&i| positions[i as usize]).collect();
    let acc = g.vec3(&base, false, Some(34962));
    let iview = g.push_view(bytemuck::cast_slice(&picked), None);
    let vview = g.push_view(bytemuck::cast_slice(&values), None);
    let mn = positions.iter().fold(Vec3::splat(f32::MAX), |a, b| a.min(*b));
    let mx = positions.iter().fold(Vec3::splat(f32::MIN), |a, b| a.max(*b));
    let a = &mut g.accessors[acc];
    a["min"] = json!(mn.to_array());
    a["max"] = json!(mx.to_array());
    a["sparse"] = json!({
        "count": picked.len(),
        "indices": { "bufferView": iview, "componentType": 5125 },
        "values": { "bufferView": vview },
    });
    acc
}
