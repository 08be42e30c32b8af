//! Line drawing: the ground grid under the model (lines on the plane y = bounds.min.y, spaced
//! by a power of ten that suits the model's size, every fifth line brighter) and overlays
//! drawn on top of everything (the skeleton). Both are line meshes in the mesh store.

use glam::{Vec3, Vec4};

use super::DEPTH_FORMAT;
use crate::scene::Aabb;

/// One end of a line: world position and straight (linear) RGBA with alpha.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
pub struct LineVertex {
    pub position: [f32; 3],
    pub color: [f32; 4],
}

/// How lines meet the depth buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineDepth {
    /// Hidden behind the model (the grid).
    Tested,
    /// Always visible (overlays).
    OnTop,
}

/// The line pipeline; line meshes live in the [`super::store::MeshStore`].
pub struct LinePipeline {
    pub pipeline: wgpu::RenderPipeline,
}

/// Line endpoints and colours of the grid for `bounds`.
pub fn grid_lines(bounds: &Aabb) -> Vec<LineVertex> {
    let (center, size) =
        if bounds.is_empty() { (Vec3::ZERO, 2.0) } else { (bounds.center(), bounds.diagonal().max(1e-3)) };
    let spacing = 10f32.powf((size / 4.0).log10().floor());
    let half_lines = ((size * 1.5 / spacing).ceil() as i32).clamp(5, 200);
    let y = if bounds.is_empty() { 0.0 } else { bounds.min.y };
    let cx = (center.x / spacing).round() * spacing;
    let cz = (center.z / spacing).round() * spacing;
    let half = half_lines as f32 * spacing;
    let mut out = Vec::new();
    for i in -half_lines..=half_lines {
        let major = i.rem_euclid(5) == 0;
        let o = i as f32 * spacing;
        let color = if major { Vec4::new(0.26, 0.27, 0.30, 0.9) } else { Vec4::new(0.12, 0.125, 0.14, 0.6) };
        // Fade toward the rim so the grid has no hard edge.
        let fade = 1.0 - (i.abs() as f32 / half_lines as f32).powi(2);
        let c = (color * Vec4::new(1.0, 1.0, 1.0, fade)).to_array();
        let mut line = |a: Vec3, b: Vec3| {
            out.push(LineVertex { position: a.to_array(), color: c });
            out.push(LineVertex { position: b.to_array(), color: c });
        };
        line(Vec3::new(cx + o, y, cz - half), Vec3::new(cx + o, y, cz + half));
        line(Vec3::new(cx - half, y, cz + o), Vec3::new(cx + half, y, cz + o));
    }
    out
}

impl LinePipeline {
    pub fn new(
        device: &wgpu::Device,
        frame_layout: &wgpu::BindGroupLayout,
        color_format: wgpu::TextureFormat,
        samples: u32,
        depth: LineDepth,
        topology: wgpu::PrimitiveTopology,
    ) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("lines.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/lines.wgsl").into()),
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("line pipeline layout"),
            bind_group_layouts: &[Some(frame_layout)],
            immediate_size: 0,
        });
        const ATTRS: [wgpu::VertexAttribute; 2] = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x4];
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("line pipeline"),
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<LineVertex>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &ATTRS,
                })],
            },
            primitive: wgpu::PrimitiveState { topology, ..Default::default() },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(false),
                depth_compare: Some(match depth {
                    LineDepth::Tested => wgpu::CompareFunction::LessEqual,
                    LineDepth::OnTop => wgpu::CompareFunction::Always,
                }),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: wgpu::MultisampleState { count: samples, ..Default::default() },
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: color_format,
                    blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        Self { pipeline }
    }
}
