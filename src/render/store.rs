//! The mesh store: every mesh the renderer can draw, by id — static meshes uploaded once
//! (glTF primitives, the ground grid), dynamic meshes rewritten by the CPU every frame (grown
//! when needed, never reallocated otherwise), and meshes written by compute passes and drawn
//! indirectly.

use crate::mc::MeshVertex;

use super::lines::LineVertex;
use super::vertex::GpuVertex;

/// A mesh in the [`MeshStore`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct MeshId(pub(crate) usize);

/// The vertex layout of a mesh, which decides its pipeline.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VertexFormat {
    /// [`GpuVertex`]: position, normal, uv and 8 joint influences (glTF primitives).
    Skinned,
    /// [`MeshVertex`]: position and normal (metaballs).
    Plain,
    /// [`LineVertex`] pairs, no indices (grid, overlays).
    Lines,
    /// [`LineVertex`] triangles, no indices, lit by their colour only (the solid skeleton).
    Solids,
}

impl VertexFormat {
    /// Drawn without an index buffer.
    pub fn unindexed(self) -> bool {
        matches!(self, VertexFormat::Lines | VertexFormat::Solids)
    }
}

/// What draws the mesh's elements.
pub(crate) enum Count {
    /// `draw_indexed(0..n)` (or `draw(0..n)` for lines).
    Direct(u32),
    /// `draw_indexed_indirect` from this buffer (written on the GPU).
    Indirect(wgpu::Buffer),
}

pub(crate) struct GpuMesh {
    pub format: VertexFormat,
    pub vertices: Option<wgpu::Buffer>,
    pub indices: Option<wgpu::Buffer>,
    pub count: Count,
    /// A skinned mesh with some vertex weighted by a second set of four influences.
    pub eight_influences: bool,
    /// The joints some vertex of a skinned mesh is weighted by, ascending (their handedness
    /// decides which side is the front: variant::Cull); None: unknown, any joint.
    pub joints: Option<Vec<u16>>,
    /// Capacities in bytes of the buffers (dynamic meshes grow them).
    vertex_bytes: u64,
    index_bytes: u64,
}

#[derive(Default)]
pub struct MeshStore {
    meshes: Vec<Option<GpuMesh>>,
}

fn stride(format: VertexFormat) -> usize {
    match format {
        VertexFormat::Skinned => std::mem::size_of::<GpuVertex>(),
        VertexFormat::Plain => std::mem::size_of::<MeshVertex>(),
        VertexFormat::Lines | VertexFormat::Solids => std::mem::size_of::<LineVertex>(),
    }
}

/// The joints some vertex gives a weight other than 0, ascending.
fn weighted_joints(vertices: &[GpuVertex]) -> Vec<u16> {
    let mut used = vec![false; usize::from(u16::MAX) + 1];
    for v in vertices {
        let pairs = v.joints0.iter().zip(&v.weights0).chain(v.joints1.iter().zip(&v.weights1));
        for (&j, &w) in pairs {
            used[usize::from(j)] |= w != 0.0;
        }
    }
    (0..=u16::MAX).filter(|&j| used[usize::from(j)]).collect()
}

impl MeshStore {
    fn insert(&mut self, mesh: GpuMesh) -> MeshId {
        if let Some(i) = self.meshes.iter().position(Option::is_none) {
            self.meshes[i] = Some(mesh);
            return MeshId(i);
        }
        self.meshes.push(Some(mesh));
        MeshId(self.meshes.len() - 1)
    }

    pub(crate) fn get(&self, id: MeshId) -> Option<&GpuMesh> {
        self.meshes.get(id.0)?.as_ref()
    }

    /// Frees a mesh; its id may be reused.
    pub fn remove(&mut self, id: MeshId) {
        if let Some(m) = self.meshes.get_mut(id.0) {
            *m = None;
        }
    }

    /// An empty mesh to be filled with [`MeshStore::write`] (or [`MeshStore::set_indirect`]).
    pub fn add_dynamic(&mut self, format: VertexFormat) -> MeshId {
        self.insert(GpuMesh {
            format,
            vertices: None,
            indices: None,
            count: Count::Direct(0),
            eight_influences: format == VertexFormat::Skinned,
            joints: None,
            vertex_bytes: 0,
            index_bytes: 0,
        })
    }

    /// A mesh uploaded once.
    pub fn add_static(
        &mut self,
        device: &wgpu::Device,
        format: VertexFormat,
        vertices: &[u8],
        indices: &[u32],
    ) -> MeshId {
        let id = self.add_dynamic(format);
        let vb = super::buffer_init(device, "static vertices", vertices, wgpu::BufferUsages::VERTEX);
        let count = if format.unindexed() { vertices.len() / stride(format) } else { indices.len() };
        let ib = (!format.unindexed()).then(|| {
            super::buffer_init(device, "static indices", bytemuck::cast_slice(indices), wgpu::BufferUsages::INDEX)
        });
        if let Some(Some(m)) = self.meshes.get_mut(id.0) {
            m.vertex_bytes = vertices.len() as u64;
            m.index_bytes = std::mem::size_of_val(indices) as u64;
            m.vertices = Some(vb);
            m.indices = ib;
            m.count = Count::Direct(count as u32);
            if format == VertexFormat::Skinned {
                // Unreadable as vertices (misaligned): assume the second set is used.
                let verts = bytemuck::try_cast_slice::<u8, GpuVertex>(vertices).ok();
                m.eight_influences = verts.is_none_or(|v| v.iter().any(|x| x.weights1 != [0.0; 4]));
                m.joints = verts.map(weighted_joints);
            }
        }
        id
    }

    /// Rewrites a dynamic mesh. Buffers grow to the next power of two when too small and are
    /// reused otherwise; only the bytes given are uploaded.
    pub fn write(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, id: MeshId, vertices: &[u8], indices: &[u32]) {
        let Some(Some(m)) = self.meshes.get_mut(id.0) else { return };
        let grow = |buf: &mut Option<wgpu::Buffer>, cap: &mut u64, need: u64, usage, label| {
            if need > *cap || buf.is_none() {
                *cap = need.max(256).next_power_of_two();
                *buf = Some(device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some(label),
                    size: *cap,
                    usage: usage | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                }));
            }
        };
        grow(
            &mut m.vertices,
            &mut m.vertex_bytes,
            vertices.len() as u64,
            wgpu::BufferUsages::VERTEX,
            "dynamic vertices",
        );
        if !vertices.is_empty() {
            queue.write_buffer(m.vertices.as_ref().expect("grown"), 0, vertices);
        }
        let count = if m.format.unindexed() {
            vertices.len() / stride(m.format)
        } else {
            let bytes: &[u8] = bytemuck::cast_slice(indices);
            grow(&mut m.indices, &mut m.index_bytes, bytes.len() as u64, wgpu::BufferUsages::INDEX, "dynamic indices");
            if !bytes.is_empty() {
                queue.write_buffer(m.indices.as_ref().expect("grown"), 0, bytes);
            }
            indices.len()
        };
        m.count = Count::Direct(count as u32);
    }

    /// Points a mesh at buffers written on the GPU, drawn with `draw_indexed_indirect`.
    pub fn set_indirect(&mut self, id: MeshId, vertices: &wgpu::Buffer, indices: &wgpu::Buffer, args: &wgpu::Buffer) {
        let Some(Some(m)) = self.meshes.get_mut(id.0) else { return };
        m.vertices = Some(vertices.clone());
        m.indices = Some(indices.clone());
        m.vertex_bytes = vertices.size();
        m.index_bytes = indices.size();
        m.count = Count::Indirect(args.clone());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weighted_joints_are_those_some_vertex_gives_a_weight_in_either_set() {
        let v = |joints0: [u16; 4], weights0: [f32; 4], joints1: [u16; 4], weights1: [f32; 4]| GpuVertex {
            joints0,
            weights0,
            joints1,
            weights1,
            ..GpuVertex::default()
        };
        let verts = [
            // Joint 9 appears with weight 0 only; joint 0 has a weight in the third slot.
            v([3, 9, 0, 0], [0.5, 0.0, 0.5, 0.0], [0; 4], [0.0; 4]),
            v([65535, 1, 0, 0], [1.0, 0.0, 0.0, 0.0], [7, 0, 0, 0], [0.25, 0.0, 0.0, 0.0]),
        ];
        assert_eq!(weighted_joints(&verts), [0, 3, 7, 65535]);
    }
}
