//! The vertex layouts the store holds and the pipelines read (plain data: the store sizes
//! buffers by them, the mesh pipeline describes them to wgpu).

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use crate::scene::Primitive;
use crate::word_hash;

/// One interleaved vertex: attributes plus up to 8 joint influences.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, bytemuck::Pod, bytemuck::Zeroable)]
pub struct GpuVertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    pub uv: [f32; 2],
    pub joints0: [u16; 4],
    pub joints1: [u16; 4],
    pub weights0: [f32; 4],
    pub weights1: [f32; 4],
    /// xyz unit, w = ±1 (bitangent = cross(normal, tangent) · w); zero when the primitive
    /// has none (its normal map, if any, is then ignored).
    pub tangent: [f32; 4],
    /// COLOR_0, linear RGBA (white when absent).
    pub color: [f32; 4],
    /// TEXCOORD_1 (TEXCOORD_0 when absent, so a texture that asks for set 1 still reads something).
    pub uv1: [f32; 2],
}

impl GpuVertex {
    const ATTRIBUTES: [wgpu::VertexAttribute; 10] = wgpu::vertex_attr_array![
        0 => Float32x3, 1 => Float32x3, 2 => Float32x2, 3 => Uint16x4, 4 => Uint16x4,
        5 => Float32x4, 6 => Float32x4, 7 => Float32x4, 8 => Float32x4, 9 => Float32x2
    ];

    pub fn layout() -> wgpu::VertexBufferLayout<'static> {
        wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<Self>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &Self::ATTRIBUTES,
        }
    }

    /// The vertices of a primitive as the shader reads them.
    pub fn from_primitive(p: &Primitive) -> Vec<Self> {
        (0..p.positions.len())
            .map(|v| {
                let (j, w) = if p.is_skinned() { (p.joints[v], p.weights[v]) } else { ([0; 8], [0.0; 8]) };
                Self {
                    position: p.positions[v].to_array(),
                    normal: p.normals[v].to_array(),
                    uv: p.uvs[v],
                    joints0: [j[0], j[1], j[2], j[3]],
                    joints1: [j[4], j[5], j[6], j[7]],
                    weights0: [w[0], w[1], w[2], w[3]],
                    weights1: [w[4], w[5], w[6], w[7]],
                    tangent: p.tangents.get(v).copied().unwrap_or([0.0; 4]),
                    color: p.colors.get(v).copied().unwrap_or([1.0; 4]),
                    uv1: p.uvs1.get(v).copied().unwrap_or(p.uvs[v]),
                }
            })
            .collect()
    }
}

/// A primitive's vertices with every repeat of a bit-identical vertex merged into its first
/// occurrence: `kept[g]` is the file vertex the GPU's vertex `g` is, and `indices` draw the
/// same triangles over them. None when no two vertices are equal.
///
/// Why: files without indices (Fox, and every exporter that writes a triangle soup) repeat a
/// shared vertex once per triangle, and the vertex stage then skins it once per triangle; Fox
/// has 1728 vertices of which 434 differ. A vertex and its copy give the same output, so
/// drawing the merged ones is exact. (Flat-shaded files are no exception: their normals come
/// from the fragment stage's derivatives, not from the vertex.)
pub struct Welded {
    pub kept: Vec<u32>,
    pub indices: Vec<u32>,
}

/// See [`Welded`]. None also where merging would not pay: a list with at least three triangle
/// corners per vertex already shares its vertices (an indexed mesh). Indices out of range are
/// left to the caller's checks: the list is then returned unmerged.
///
/// (`check::weld` merges by the skinning attributes alone, for the rig check; this one
/// needs every attribute the vertex stage reads, so it compares whole vertices.)
pub fn weld(vertices: &[GpuVertex], indices: &[u32]) -> Option<Welded> {
    if indices.len() >= 3 * vertices.len() || indices.iter().any(|&i| i as usize >= vertices.len()) {
        return None;
    }
    let mut first: HashMap<&[u8], u32, BuildHasherDefault<WordHasher>> =
        HashMap::with_capacity_and_hasher(vertices.len(), Default::default());
    let mut kept = Vec::new();
    let remap: Vec<u32> = vertices
        .iter()
        .enumerate()
        .map(|(i, v)| {
            *first.entry(bytemuck::bytes_of(v)).or_insert_with(|| {
                kept.push(i as u32);
                kept.len() as u32 - 1
            })
        })
        .collect();
    (kept.len() < vertices.len())
        .then(|| Welded { kept, indices: indices.iter().map(|&i| remap[i as usize]).collect() })
}

/// A hash of a vertex's bytes eight at a time (the default SipHash took 3× as long on a
/// million 112-byte vertices).
#[derive(Default)]
struct WordHasher(u64);

impl Hasher for WordHasher {
    fn write(&mut self, bytes: &[u8]) {
        let mut words = bytes.chunks_exact(8);
        for w in &mut words {
            self.0 = word_hash::mix(self.0, u64::from_le_bytes(w.try_into().unwrap_or_default()));
        }
        for &b in words.remainder() {
            self.0 = word_hash::mix(self.0, u64::from(b));
        }
    }

    fn finish(&self) -> u64 {
        word_hash::finish(self.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vertex(x: f32, uv: f32, joint: u16) -> GpuVertex {
        GpuVertex { position: [x, 0.0, 0.0], uv: [uv, 0.0], joints0: [joint, 0, 0, 0], ..GpuVertex::default() }
    }

    #[test]
    fn merges_only_bit_identical_vertices_and_draws_the_same_triangles() {
        // A triangle soup of two triangles sharing an edge, plus near-copies that must stay.
        let a = vertex(0.0, 0.0, 0);
        let b = vertex(1.0, 0.0, 0);
        let c = vertex(0.0, 1.0, 0);
        let d = vertex(1.0, 1.0, 0);
        let b_other_uv = vertex(1.0, 0.5, 0);
        let b_other_joint = vertex(1.0, 0.0, 1);
        let b_negative_zero = GpuVertex { normal: [-0.0, 0.0, 0.0], ..b };
        let verts = [a, b, c, b, d, c, b_other_uv, b_other_joint, b_negative_zero];
        let indices: Vec<u32> = (0..9).collect();
        let w = weld(&verts, &indices).expect("copies merged");
        assert_eq!(w.kept, [0, 1, 2, 4, 6, 7, 8]);
        // Every triangle reads the same vertex data it read before.
        for (&old, &new) in indices.iter().zip(&w.indices) {
            let (o, n) = (verts[old as usize], verts[w.kept[new as usize] as usize]);
            assert_eq!(bytemuck::bytes_of(&o), bytemuck::bytes_of(&n));
        }
    }

    #[test]
    fn leaves_distinct_or_unreadable_lists_alone() {
        let verts = [vertex(0.0, 0.0, 0), vertex(1.0, 0.0, 0), vertex(2.0, 0.0, 0)];
        assert!(weld(&verts, &[0, 1, 2]).is_none());
        assert!(weld(&[verts[0], verts[0]], &[0, 1, 5]).is_none());
        // Three corners per vertex or more: an indexed mesh, left as it is even with a repeat.
        assert!(weld(&[verts[0], verts[0]], &[0, 1, 0, 1, 0, 1]).is_none());
        assert!(weld(&[verts[0], verts[0]], &[0, 1, 0, 1, 0]).is_some());
    }
}
