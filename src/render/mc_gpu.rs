//! Marching cubes as wgpu compute passes (placeholder until the GPU path lands).

use crate::mc::bench::{McBenchOptions, McBenchReport};

pub struct GpuMcInput<'a> {
    pub field: &'a crate::mc::MetaballField,
    pub res: usize,
}

pub fn closed_input(field: &crate::mc::MetaballField, res: usize) -> GpuMcInput<'_> {
    GpuMcInput { field, res }
}

pub struct GpuMarchingCubes {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    indirect: wgpu::Buffer,
}

impl GpuMarchingCubes {
    pub fn new(device: &wgpu::Device) -> Self {
        let make = |usage| {
            device.create_buffer(&wgpu::BufferDescriptor { label: None, size: 256, usage, mapped_at_creation: false })
        };
        Self {
            vertices: make(wgpu::BufferUsages::VERTEX),
            indices: make(wgpu::BufferUsages::INDEX),
            indirect: make(wgpu::BufferUsages::INDIRECT),
        }
    }
    pub fn run(&mut self, _gpu: &super::Gpu, _input: &GpuMcInput) -> (usize, usize) {
        (0, 0)
    }
    pub fn read_mesh(&self, _gpu: &super::Gpu) -> crate::mc::Mesh {
        crate::mc::Mesh::default()
    }
    pub fn last_timings(&self) -> (f64, f64) {
        (0.0, 0.0)
    }
    pub fn vertex_buffer(&self) -> &wgpu::Buffer {
        &self.vertices
    }
    pub fn index_buffer(&self) -> &wgpu::Buffer {
        &self.indices
    }
    pub fn indirect_buffer(&self) -> &wgpu::Buffer {
        &self.indirect
    }
}

/// `sinew bench metaballs --gpu`.
pub fn run_bench(_opts: &McBenchOptions) -> Result<McBenchReport, String> {
    Err("the GPU metaball path is not built yet".into())
}
