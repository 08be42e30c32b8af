//! The vertex layouts the store holds and the pipelines read (plain data: the store sizes
//! buffers by them, the mesh pipeline describes them to wgpu).

use crate::scene::Primitive;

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
