//! Marching cubes as wgpu compute passes: the field (shaders/mc_field.wgsl), then
//! classification, a multi-level block scan and emission (shaders/mc_polygonize.wgsl) into a
//! vertex buffer of [`MeshVertex`], a u32 index buffer and `DrawIndexedIndirectArgs`, so the
//! renderer draws the mesh without reading it back. The mesh is the CPU [`Polygonizer`]'s:
//! one shared vertex per crossed edge, the same clamped interpolation and case table.
//!
//! A frame is two submissions: field + counts + scan, then (after reading the two totals
//! and growing the outputs if they are too small) vertices + triangles + draw arguments.
//!
//! [`Polygonizer`]: crate::mc::Polygonizer

use std::time::Instant;

use bytemuck::{Pod, Zeroable};
use glam::Vec3;
use wgpu::util::DeviceExt;

use super::Gpu;
use super::mesh::{storage_entry, storage_rw_entry, uniform_entry};
use crate::mc::bench::{McBenchOptions, McBenchReport, position_sum, quantile};
use crate::mc::field::{self, three};
use crate::mc::tables::{CORNERS, EDGES, TRI_TABLE, triangle_count};
use crate::mc::{CsgOp, Kernel, Mesh, MetaballField, Primitive, Region};

/// Where the densities come from.
pub enum GpuFieldSource<'a> {
    /// `n`³ values computed elsewhere (e.g. the CPU's, so both paths see the same field).
    Upload(&'a [f32]),
    /// Metaballs sampled as [`field::sample_closed`] does (density, padding forced outside).
    Metaballs(&'a MetaballField),
    /// three.js's benchmark field ([`three::ThreeField::field`]) in f32, `n` = res.
    Three { balls: &'a [[f64; 3]], strength: f64, floor: bool },
}

/// One polygonization: an `n`³ grid at `origin + step·(x, y, z)`, cells `region`, surface
/// where the density crosses `iso` (inside above it).
pub struct GpuMcInput<'a> {
    pub n: usize,
    pub origin: Vec3,
    pub step: f32,
    pub iso: f32,
    pub region: Region,
    pub source: GpuFieldSource<'a>,
}

/// Metaballs on the closed grid exactly as [`field::sample_closed`] lays it out: `res + 2`
/// points per axis, origin −1 − step, step 2/(res − 1), every cell, iso 0.
pub fn closed_input(field: &MetaballField, res: usize) -> GpuMcInput<'_> {
    let res = res.max(2);
    let n = res + 2;
    let step = 2.0 / (res - 1) as f32;
    GpuMcInput {
        n,
        origin: Vec3::splat(-1.0 - step),
        step,
        iso: 0.0,
        region: Region::all(n),
        source: GpuFieldSource::Metaballs(field),
    }
}

/// Invocations per workgroup of the polygonize passes (`WG` in the shader).
const WG: u32 = 256;
/// Every per-point workgroup (both shaders) takes a brick of TILE × TILE × COLUMN points, one
/// column along z per invocation.
const TILE: u32 = 16;
const COLUMN: u32 = 8;
/// Block-scan levels the uniform buffer has room for: 256⁸ workgroups, far beyond any grid.
const MAX_LEVELS: usize = 8;
/// The first vertex of a point is stored shifted left by 3 next to its crossed-edge bits.
const MAX_VERTICES: u64 = 1 << 29;

/// `Params` in mc_polygonize.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Default, Pod, Zeroable)]
struct Params {
    n: u32,
    lo: u32,
    hi: u32,
    m: u32,
    origin: [f32; 3],
    step: f32,
    iso: f32,
    vertex_capacity: u32,
    index_capacity: u32,
    totals_at: u32,
}

/// `ScanLevel` in mc_polygonize.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Pod, Zeroable)]
struct ScanLevel {
    offset: u32,
    count: u32,
    next: u32,
    _pad: u32,
}

/// `FieldDesc` in mc_field.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Default, Pod, Zeroable)]
struct FieldDesc {
    n: u32,
    kind: u32,
    blobs: u32,
    threshold: f32,
    origin: [f32; 3],
    step: f32,
    csg: u32,
    prim: u32,
    three_strength: f32,
    three_size: f32,
    prim_a: [f32; 4],
    prim_b: [f32; 4],
    plane_rows: u32,
    _pad: [u32; 3],
}

/// `Blob` in mc_field.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Default, Pod, Zeroable)]
struct GpuBlob {
    center: [f32; 3],
    strength: f32,
    size: f32,
    _pad: [f32; 3],
    lo: [u32; 4],
    hi: [u32; 4],
}

const KIND_THREE_SCENE: u32 = 3;

/// The scan levels over `groups` workgroup sums: each level's sums go to the next; the last
/// level fits one workgroup and its `next` is where the grand totals land.
fn scan_levels(groups: u32) -> Vec<ScanLevel> {
    let mut levels = Vec::new();
    let (mut offset, mut count) = (0, groups);
    loop {
        let next = offset + count;
        levels.push(ScanLevel { offset, count, next, _pad: 0 });
        if count <= WG {
            return levels;
        }
        offset = next;
        count = count.div_ceil(WG);
    }
}

/// The bricks covering `m`³ points (the per-point passes' dispatch).
fn bricks(m: u32) -> [u32; 3] {
    [m.div_ceil(TILE), m.div_ceil(TILE), m.div_ceil(COLUMN)]
}

/// Per case its triangle count, then TRI_TABLE, then each edge's lower corner and axis,
/// packed as mc_polygonize.wgsl's `tables` reads them.
fn table_words() -> Vec<i32> {
    let bits = |c: [u32; 3]| (c[0] | c[1] << 1 | c[2] << 2) as i32;
    let mut words: Vec<i32> = (0..256).map(|c| triangle_count(c) as i32).collect();
    words.extend(TRI_TABLE.iter().flatten().map(|&e| e as i32));
    words.extend(EDGES.iter().map(|&[a, b]| {
        let (ca, cb) = (CORNERS[a], CORNERS[b]);
        let axis = (0..3).find(|&k| ca[k] != cb[k]).expect("an edge joins two corners") as i32;
        bits(ca) | axis << 3
    }));
    words
}

fn buffer(device: &wgpu::Device, label: &str, size: u64, usage: wgpu::BufferUsages) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: size.max(16),
        usage,
        mapped_at_creation: false,
    })
}

/// Replaces `buf` with a `size`-byte one when it is smaller; true when it did.
fn ensure(device: &wgpu::Device, buf: &mut wgpu::Buffer, size: u64, label: &str) -> bool {
    if buf.size() >= size {
        return false;
    }
    *buf = buffer(device, label, size, buf.usage());
    true
}

fn wait(gpu: &Gpu) {
    gpu.device.poll(wgpu::PollType::Wait { submission_index: None, timeout: None }).expect("wait for GPU");
}

/// Submits `encoder` and waits for it; the wall-clock ms it took.
fn submit_and_wait(gpu: &Gpu, encoder: wgpu::CommandEncoder) -> f64 {
    let start = Instant::now();
    gpu.queue.submit([encoder.finish()]);
    wait(gpu);
    start.elapsed().as_secs_f64() * 1e3
}

/// Maps `buf` (MAP_READ), waits, and copies its first `len` bytes out.
fn read_mapped(gpu: &Gpu, buf: &wgpu::Buffer, len: u64) -> Vec<u8> {
    if len == 0 {
        return Vec::new();
    }
    let slice = buf.slice(..len);
    slice.map_async(wgpu::MapMode::Read, |r| r.expect("map marching-cubes readback"));
    wait(gpu);
    let bytes = slice.get_mapped_range().expect("mapped readback").to_vec();
    buf.unmap();
    bytes
}

/// Copies `len` bytes of `src` back to the CPU (tests and frame 0 of the benchmark).
fn read_back(gpu: &Gpu, src: &wgpu::Buffer, len: u64) -> Vec<u8> {
    if len == 0 {
        return Vec::new();
    }
    let staging = buffer(&gpu.device, "mc staging", len, wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ);
    let mut encoder = gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("mc readback") });
    encoder.copy_buffer_to_buffer(src, 0, &staging, 0, len);
    gpu.queue.submit([encoder.finish()]);
    read_mapped(gpu, &staging, len)
}

/// Timestamp queries: 0–1 around the field pass, 2–3 around counting and the scan, 4–5
/// around emission. The field's pair resolves to offset 0, the rest to 256, so a frame
/// without a field pass never resolves queries it did not write.
struct Timer {
    queries: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    read: wgpu::Buffer,
}

impl Timer {
    fn new(device: &wgpu::Device) -> Self {
        let queries = device.create_query_set(&wgpu::QuerySetDescriptor {
            label: Some("mc timestamps"),
            ty: wgpu::QueryType::Timestamp,
            count: 6,
        });
        let resolve = buffer(
            device,
            "mc timestamp resolve",
            512,
            wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
        );
        let read =
            buffer(device, "mc timestamp read", 512, wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ);
        Self { queries, resolve, read }
    }

    fn writes(&self, first: u32) -> wgpu::ComputePassTimestampWrites<'_> {
        wgpu::ComputePassTimestampWrites {
            query_set: &self.queries,
            beginning_of_pass_write_index: Some(first),
            end_of_pass_write_index: Some(first + 1),
        }
    }

    fn resolve(&self, encoder: &mut wgpu::CommandEncoder, field: bool) {
        if field {
            encoder.resolve_query_set(&self.queries, 0..2, &self.resolve, 0);
        }
        encoder.resolve_query_set(&self.queries, 2..6, &self.resolve, 256);
        encoder.copy_buffer_to_buffer(&self.resolve, 0, &self.read, 0, 512);
    }

    /// (field, polygonize) in ms, once the frame's last submission has been made.
    fn read(&self, gpu: &Gpu, field: bool) -> (f64, f64) {
        let bytes = read_mapped(gpu, &self.read, 512);
        let ticks: Vec<u64> = bytemuck::pod_collect_to_vec(&bytes);
        let ms = gpu.queue.get_timestamp_period() as f64 * 1e-6;
        let span = |a: usize, b: usize| ticks[b].saturating_sub(ticks[a]) as f64 * ms;
        let field_ms = if field { span(0, 1) } else { 0.0 };
        (field_ms, span(32, 33) + span(34, 35))
    }
}

/// The pipelines and buffers of the GPU marching cubes, kept between frames; outputs grow
/// (to powers of two) only when a frame needs more.
pub struct GpuMarchingCubes {
    field_pipeline: wgpu::ComputePipeline,
    field_layout: wgpu::BindGroupLayout,
    classify: wgpu::ComputePipeline,
    scan: wgpu::ComputePipeline,
    add: wgpu::ComputePipeline,
    emit_edges: wgpu::ComputePipeline,
    emit_vertices: wgpu::ComputePipeline,
    emit_triangles: wgpu::ComputePipeline,
    emit_indirect: wgpu::ComputePipeline,
    layout: wgpu::BindGroupLayout,
    desc: wgpu::Buffer,
    blobs: wgpu::Buffer,
    params: wgpu::Buffer,
    levels: wgpu::Buffer,
    level_stride: u64,
    tables: wgpu::Buffer,
    field: wgpu::Buffer,
    blocks: wgpu::Buffer,
    vbase: wgpu::Buffer,
    vertices: wgpu::Buffer,
    /// Each vertex's packed grid edge, between the edge and the vertex pass.
    vertex_edges: wgpu::Buffer,
    indices: wgpu::Buffer,
    indirect: wgpu::Buffer,
    totals: wgpu::Buffer,
    timer: Option<Timer>,
    /// Rebuilt when a buffer they hold has been replaced.
    field_group: Option<wgpu::BindGroup>,
    group: Option<wgpu::BindGroup>,
    n: usize,
    counts: (usize, usize),
    timings: (f64, f64),
}

impl GpuMarchingCubes {
    pub fn new(device: &wgpu::Device) -> Self {
        use wgpu::BufferUsages as U;
        let cs = wgpu::ShaderStages::COMPUTE;
        let field_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("mc field layout"),
            entries: &[uniform_entry(0, cs, false), storage_entry(1, cs), storage_rw_entry(2)],
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("mc polygonize layout"),
            entries: &[
                uniform_entry(0, cs, false),
                storage_entry(1, cs),
                storage_entry(2, cs),
                storage_rw_entry(3),
                storage_rw_entry(4),
                storage_rw_entry(5),
                storage_rw_entry(6),
                storage_rw_entry(7),
                uniform_entry(8, cs, true),
                storage_rw_entry(9),
            ],
        });
        let field_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("mc_field.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/mc_field.wgsl").into()),
        });
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("mc_polygonize.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/mc_polygonize.wgsl").into()),
        });
        let pipeline = |layout: &wgpu::BindGroupLayout, module: &wgpu::ShaderModule, entry: &str| {
            device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(entry),
                layout: Some(&device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                    label: Some(entry),
                    bind_group_layouts: &[Some(layout)],
                    immediate_size: 0,
                })),
                module,
                entry_point: Some(entry),
                compilation_options: Default::default(),
                cache: None,
            })
        };
        let level_stride = (device.limits().min_uniform_buffer_offset_alignment as u64).max(16);
        let tables = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("mc tables"),
            contents: bytemuck::cast_slice(&table_words()),
            usage: U::STORAGE,
        });
        Self {
            field_pipeline: pipeline(&field_layout, &field_module, "cs_field"),
            classify: pipeline(&layout, &module, "cs_classify"),
            scan: pipeline(&layout, &module, "cs_scan"),
            add: pipeline(&layout, &module, "cs_add"),
            emit_edges: pipeline(&layout, &module, "cs_edges"),
            emit_vertices: pipeline(&layout, &module, "cs_vertex_attributes"),
            emit_triangles: pipeline(&layout, &module, "cs_triangles"),
            emit_indirect: pipeline(&layout, &module, "cs_indirect"),
            field_layout,
            layout,
            desc: buffer(device, "mc field desc", size_of::<FieldDesc>() as u64, U::UNIFORM | U::COPY_DST),
            blobs: buffer(device, "mc blobs", 64 * 64, U::STORAGE | U::COPY_DST),
            params: buffer(device, "mc params", size_of::<Params>() as u64, U::UNIFORM | U::COPY_DST),
            levels: buffer(device, "mc scan levels", level_stride * MAX_LEVELS as u64, U::UNIFORM | U::COPY_DST),
            level_stride,
            tables,
            field: buffer(device, "mc field", 16, U::STORAGE | U::COPY_DST | U::COPY_SRC),
            blocks: buffer(device, "mc blocks", 16, U::STORAGE | U::COPY_SRC),
            vbase: buffer(device, "mc vertex bases", 16, U::STORAGE),
            vertices: buffer(device, "mc vertices", 24 * 1024, U::VERTEX | U::STORAGE | U::COPY_SRC),
            vertex_edges: buffer(device, "mc vertex edges", 4 * 1024, U::STORAGE),
            indices: buffer(device, "mc indices", 4 * 4096, U::INDEX | U::STORAGE | U::COPY_SRC),
            indirect: buffer(device, "mc draw args", 20, U::INDIRECT | U::STORAGE | U::COPY_DST | U::COPY_SRC),
            totals: buffer(device, "mc totals", 8, U::COPY_DST | U::MAP_READ),
            timer: device.features().contains(wgpu::Features::TIMESTAMP_QUERY).then(|| Timer::new(device)),
            field_group: None,
            group: None,
            n: 0,
            counts: (0, 0),
            timings: (0.0, 0.0),
        }
    }

    /// Polygonizes metaballs on the closed grid (as the CPU `Metaballs` does) and returns the
    /// figures the panel and the CLI show.
    pub fn run_metaballs(&mut self, gpu: &Gpu, field: &MetaballField, res: usize) -> crate::mc::McStats {
        let (vertices, triangles) = self.run(gpu, &closed_input(field, res));
        let (field_ms, poly_ms) = self.last_timings();
        crate::mc::McStats { triangles, vertices, field_ms: field_ms as f32, polygonize_ms: poly_ms as f32 }
    }

    pub fn vertex_buffer(&self) -> &wgpu::Buffer {
        &self.vertices
    }

    pub fn index_buffer(&self) -> &wgpu::Buffer {
        &self.indices
    }

    /// `DrawIndexedIndirectArgs` of the last run, for `draw_indexed_indirect(.., 0)`.
    pub fn indirect_buffer(&self) -> &wgpu::Buffer {
        &self.indirect
    }

    /// GPU ms of the last run: (field, polygonize), from timestamp queries when the device
    /// has them, else wall-clock around separately waited submissions.
    pub fn last_timings(&self) -> (f64, f64) {
        self.timings
    }

    /// Runs all passes and waits for them; returns (vertices, triangles). Meshes larger than
    /// the device's storage bindings hold are cut short (with a warning); the counts stay true.
    pub fn run(&mut self, gpu: &Gpu, input: &GpuMcInput) -> (usize, usize) {
        let n = input.n;
        let limit = gpu.device.limits().max_storage_buffer_binding_size;
        assert!(n >= 2 && (n as u64).pow(3) * 4 <= limit, "a {n}³ grid does not fit a {limit}-byte storage binding");
        assert!(n <= 1024, "grid coordinates are packed in 10 bits");
        let Region { lo, hi } = input.region;
        let m = if hi > lo && hi < n { hi + 1 - lo } else { 0 };
        let bricks = bricks(m as u32);
        let levels = scan_levels(bricks.iter().product());
        self.grow_grid(&gpu.device, n, m, &levels);
        self.n = n;
        let field_pass = self.write_field_source(gpu, input);
        let mut params = Params {
            n: n as u32,
            lo: lo as u32,
            hi: hi as u32,
            m: m as u32,
            origin: input.origin.to_array(),
            step: input.step,
            iso: input.iso,
            vertex_capacity: (self.vertices.size() / 24) as u32,
            index_capacity: (self.indices.size() / 4) as u32,
            totals_at: levels.last().map_or(0, |l| l.next),
        };
        gpu.queue.write_buffer(&self.params, 0, bytemuck::bytes_of(&params));
        self.write_levels(gpu, &levels);
        self.ensure_groups(&gpu.device);

        let new_encoder = || gpu.device.create_command_encoder(&Default::default());
        let mut encoder = new_encoder();
        let mut field_ms = 0.0;
        if field_pass {
            self.record_field(&mut encoder, n);
            if self.timer.is_none() {
                field_ms = submit_and_wait(gpu, encoder);
                encoder = new_encoder();
            }
        }
        if m == 0 {
            gpu.queue.write_buffer(&self.indirect, 0, bytemuck::cast_slice(&[0u32, 1, 0, 0, 0]));
            // This submission holds the field pass, unless it was timed on its own above.
            let wall = submit_and_wait(gpu, encoder);
            self.counts = (0, 0);
            self.timings = (field_ms + wall, 0.0);
            return self.counts;
        }

        self.record_count(&mut encoder, &levels, bricks, params.totals_at);
        let start = Instant::now();
        gpu.queue.submit([encoder.finish()]);
        let [vertices, triangles]: [u32; 2] = bytemuck::pod_read_unaligned(&read_mapped(gpu, &self.totals, 8));
        let count_ms = start.elapsed().as_secs_f64() * 1e3;
        self.counts = (vertices as usize, triangles as usize);
        if self.grow_outputs(&gpu.device, vertices as u64, triangles as u64) {
            params.vertex_capacity = (self.vertices.size() / 24) as u32;
            params.index_capacity = (self.indices.size() / 4) as u32;
            gpu.queue.write_buffer(&self.params, 0, bytemuck::bytes_of(&params));
            self.ensure_groups(&gpu.device);
        }
        if vertices > params.vertex_capacity || 3 * triangles as u64 > params.index_capacity as u64 {
            log::warn!(
                "marching cubes: {vertices} vertices, {triangles} triangles exceed the GPU buffers; mesh cut short"
            );
        }

        let mut encoder = new_encoder();
        self.record_emit(&mut encoder, bricks, vertices.min(params.vertex_capacity));
        self.timings = match &self.timer {
            Some(timer) => {
                timer.resolve(&mut encoder, field_pass);
                gpu.queue.submit([encoder.finish()]);
                timer.read(gpu, field_pass)
            }
            None => (field_ms, count_ms + submit_and_wait(gpu, encoder)),
        };
        self.counts
    }

    /// Sizes the field (`n`³), the vertex bases (`m`³ region points) and the block sums.
    fn grow_grid(&mut self, device: &wgpu::Device, n: usize, m: usize, levels: &[ScanLevel]) {
        let blocks = levels.last().map_or(1, |l| l.next + 1) as u64;
        let grown = [
            ensure(device, &mut self.field, (n as u64).pow(3) * 4, "mc field"),
            ensure(device, &mut self.vbase, (m as u64).pow(3) * 4, "mc vertex bases"),
            ensure(device, &mut self.blocks, blocks * 8, "mc blocks"),
        ];
        if grown[0] {
            self.field_group = None;
        }
        if grown.contains(&true) {
            self.group = None;
        }
    }

    /// Grows the vertex and index buffers to powers of two that hold `vertices` and
    /// `triangles`, within the device's binding limit; true when either was replaced.
    fn grow_outputs(&mut self, device: &wgpu::Device, vertices: u64, triangles: u64) -> bool {
        let limit = device.limits().max_storage_buffer_binding_size.min(device.limits().max_buffer_size);
        let size = |count: u64, bytes: u64| (count.next_power_of_two() * bytes).min(limit / bytes * bytes);
        let v = ensure(device, &mut self.vertices, size(vertices.min(MAX_VERTICES), 24), "mc vertices");
        let capacity = self.vertices.size() / 24;
        let v = v | ensure(device, &mut self.vertex_edges, capacity * 4, "mc vertex edges");
        let i = ensure(device, &mut self.indices, size(3 * triangles, 4), "mc indices");
        if v || i {
            self.group = None;
        }
        v || i
    }

    /// Writes the field's description (true: a field pass must run) or the uploaded values.
    fn write_field_source(&mut self, gpu: &Gpu, input: &GpuMcInput) -> bool {
        let n = input.n;
        let mut desc =
            FieldDesc { n: n as u32, origin: input.origin.to_array(), step: input.step, ..Default::default() };
        let blobs: Vec<GpuBlob> = match &input.source {
            GpuFieldSource::Upload(values) => {
                assert_eq!(values.len(), n * n * n, "an uploaded field has n³ values");
                gpu.queue.write_buffer(&self.field, 0, bytemuck::cast_slice(values));
                return false;
            }
            GpuFieldSource::Metaballs(field) => {
                describe_metaballs(field, &mut desc);
                field
                    .blobs
                    .iter()
                    .map(|b| GpuBlob {
                        center: b.center.to_array(),
                        strength: b.strength,
                        size: b.size,
                        ..Default::default()
                    })
                    .collect()
            }
            GpuFieldSource::Three { balls, strength, floor } => describe_three(n, balls, *strength, *floor, &mut desc),
        };
        desc.blobs = blobs.len() as u32;
        gpu.queue.write_buffer(&self.desc, 0, bytemuck::bytes_of(&desc));
        let bytes = (blobs.len().max(1) * size_of::<GpuBlob>()) as u64;
        if ensure(&gpu.device, &mut self.blobs, bytes.next_power_of_two(), "mc blobs") {
            self.field_group = None;
        }
        if !blobs.is_empty() {
            gpu.queue.write_buffer(&self.blobs, 0, bytemuck::cast_slice(&blobs));
        }
        true
    }

    /// One uniform slot per scan level, at the device's dynamic-offset alignment.
    fn write_levels(&self, gpu: &Gpu, levels: &[ScanLevel]) {
        assert!(levels.len() <= MAX_LEVELS);
        let mut bytes = vec![0u8; self.levels.size() as usize];
        for (k, l) in levels.iter().enumerate() {
            let at = k * self.level_stride as usize;
            bytes[at..at + size_of::<ScanLevel>()].copy_from_slice(bytemuck::bytes_of(l));
        }
        gpu.queue.write_buffer(&self.levels, 0, &bytes);
    }

    fn ensure_groups(&mut self, device: &wgpu::Device) {
        fn entry(binding: u32, buffer: &wgpu::Buffer) -> wgpu::BindGroupEntry<'_> {
            wgpu::BindGroupEntry { binding, resource: buffer.as_entire_binding() }
        }
        if self.field_group.is_none() {
            self.field_group = Some(device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("mc field group"),
                layout: &self.field_layout,
                entries: &[entry(0, &self.desc), entry(1, &self.blobs), entry(2, &self.field)],
            }));
        }
        if self.group.is_none() {
            let level = wgpu::BufferBinding {
                buffer: &self.levels,
                offset: 0,
                size: wgpu::BufferSize::new(size_of::<ScanLevel>() as u64),
            };
            self.group = Some(device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("mc polygonize group"),
                layout: &self.layout,
                entries: &[
                    entry(0, &self.params),
                    entry(1, &self.field),
                    entry(2, &self.tables),
                    entry(3, &self.blocks),
                    entry(4, &self.vbase),
                    entry(5, &self.vertices),
                    entry(6, &self.indices),
                    entry(7, &self.indirect),
                    entry(9, &self.vertex_edges),
                    wgpu::BindGroupEntry { binding: 8, resource: wgpu::BindingResource::Buffer(level) },
                ],
            }));
        }
    }

    fn pass<'e>(&self, encoder: &'e mut wgpu::CommandEncoder, label: &str, first_query: u32) -> wgpu::ComputePass<'e> {
        encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some(label),
            timestamp_writes: self.timer.as_ref().map(|t| t.writes(first_query)),
        })
    }

    fn record_field(&self, encoder: &mut wgpu::CommandEncoder, n: usize) {
        let mut pass = self.pass(encoder, "mc field", 0);
        pass.set_pipeline(&self.field_pipeline);
        pass.set_bind_group(0, self.field_group.as_ref(), &[]);
        let [x, y, z] = bricks(n as u32);
        pass.dispatch_workgroups(x, y, z);
    }

    /// Per-workgroup counts, the block scan down to the totals, and their copy to `totals`.
    fn record_count(&self, encoder: &mut wgpu::CommandEncoder, levels: &[ScanLevel], bricks: [u32; 3], totals_at: u32) {
        {
            let mut pass = self.pass(encoder, "mc count", 2);
            let group = self.group.as_ref();
            pass.set_pipeline(&self.classify);
            pass.set_bind_group(0, group, &[0]);
            pass.dispatch_workgroups(bricks[0], bricks[1], bricks[2]);
            let slot = |k: usize| [(k as u64 * self.level_stride) as u32];
            pass.set_pipeline(&self.scan);
            for (k, l) in levels.iter().enumerate() {
                pass.set_bind_group(0, group, &slot(k));
                pass.dispatch_workgroups(l.count.div_ceil(WG), 1, 1);
            }
            pass.set_pipeline(&self.add);
            for (k, l) in levels.iter().enumerate().rev().skip(1) {
                pass.set_bind_group(0, group, &slot(k));
                pass.dispatch_workgroups(l.count.div_ceil(WG), 1, 1);
            }
        }
        encoder.copy_buffer_to_buffer(&self.blocks, totals_at as u64 * 8, &self.totals, 0, 8);
    }

    /// Edges, vertices (one invocation each), triangles and the draw arguments.
    fn record_emit(&self, encoder: &mut wgpu::CommandEncoder, [x, y, z]: [u32; 3], vertices: u32) {
        let mut pass = self.pass(encoder, "mc emit", 4);
        pass.set_bind_group(0, self.group.as_ref(), &[0]);
        pass.set_pipeline(&self.emit_edges);
        pass.dispatch_workgroups(x, y, z);
        let groups = vertices.div_ceil(WG).max(1);
        let fold = groups.div_ceil(65535);
        pass.set_pipeline(&self.emit_vertices);
        pass.dispatch_workgroups(groups.div_ceil(fold), fold, 1);
        pass.set_pipeline(&self.emit_triangles);
        pass.dispatch_workgroups(x, y, z);
        pass.set_pipeline(&self.emit_indirect);
        pass.dispatch_workgroups(1, 1, 1);
    }

    /// The last run's densities, `n`³ values (tests).
    pub fn read_field(&self, gpu: &Gpu) -> Vec<f32> {
        bytemuck::pod_collect_to_vec(&read_back(gpu, &self.field, (self.n as u64).pow(3) * 4))
    }

    /// Copies the mesh back (tests).
    pub fn read_mesh(&self, gpu: &Gpu) -> Mesh {
        let vertices = (self.counts.0 as u64).min(self.vertices.size() / 24);
        let indices = (3 * self.counts.1 as u64).min(self.indices.size() / 4);
        Mesh {
            vertices: bytemuck::pod_collect_to_vec(&read_back(gpu, &self.vertices, vertices * 24)),
            indices: bytemuck::pod_collect_to_vec(&read_back(gpu, &self.indices, indices * 4)),
        }
    }
}

/// The kernel, threshold and CSG primitive of `field` in `desc`.
fn describe_metaballs(field: &MetaballField, desc: &mut FieldDesc) {
    desc.kind = match field.kernel {
        Kernel::Gauss => 0,
        Kernel::Wyvill => 1,
        Kernel::Three => 2,
    };
    desc.threshold = field.threshold;
    let Some((op, prim)) = field.csg else { return };
    desc.csg = match op {
        CsgOp::Union => 1,
        CsgOp::Intersect => 2,
        CsgOp::Subtract => 3,
    };
    let (kind, a, b) = match prim {
        Primitive::Sphere { center, radius } => (0, center.extend(radius), Vec3::ZERO),
        Primitive::Torus { center, major, minor } => (1, center.extend(major), Vec3::new(minor, 0.0, 0.0)),
        Primitive::Plane { normal, offset } => (2, normal.extend(offset), Vec3::ZERO),
        Primitive::Box { center, half } => (3, center.extend(0.0), half),
    };
    desc.prim = kind;
    desc.prim_a = a.to_array();
    desc.prim_b = b.extend(0.0).to_array();
}

/// three.js's scene in `desc`, and its balls with the voxel boxes `ThreeField::field` gives
/// them (in f64, as three.js computes them).
fn describe_three(res: usize, balls: &[[f64; 3]], strength: f64, floor: bool, desc: &mut FieldDesc) -> Vec<GpuBlob> {
    let size = res as f64;
    desc.kind = KIND_THREE_SCENE;
    desc.three_strength = strength as f32;
    desc.three_size = res as f32;
    if floor {
        let dist = (size * (2.0f64 / 12.0).sqrt()).min(size);
        desc.plane_rows = (0..res).take_while(|&y| (y as f64) < dist).count() as u32;
    }
    let radius = size * (strength / field::THREE_SUBTRACT as f64).sqrt();
    balls
        .iter()
        .map(|pos| {
            let (mut lo, mut hi) = ([0u32; 4], [0u32; 4]);
            for k in 0..3 {
                let c = pos[k] * size;
                lo[k] = (c - radius).floor().max(1.0) as u32;
                hi[k] = (c + radius).floor().min(size - 1.0).max(0.0) as u32;
            }
            GpuBlob { center: pos.map(|c| c as f32), lo, hi, ..Default::default() }
        })
        .collect()
}

/// `sinew bench metaballs --gpu`: the three.js scene as [`crate::mc::bench::run_cpu`] runs it
/// (frame 0 untimed, 20 warm-up frames, then the timed ones), field and polygonize timed on
/// the GPU, the whole frame by the wall clock.
pub fn run_bench(opts: &McBenchOptions) -> Result<McBenchReport, String> {
    if opts.exact {
        return Err("--exact is the CPU's f64 field; the GPU path evaluates the field in f32".into());
    }
    let gpu = Gpu::headless().map_err(|e| e.to_string())?;
    let (res, blobs) = (opts.res, opts.blobs);
    let limit = gpu.device.limits().max_storage_buffer_binding_size;
    let max_res = (((limit / 4) as f64).cbrt() as usize).min(1024);
    if !(4..=max_res).contains(&res) {
        return Err(format!("res {res}: {} takes 4 to {max_res} points per axis", gpu.adapter_name()));
    }
    let mut mc = GpuMarchingCubes::new(&gpu.device);
    let strength = three::strength(blobs);
    let frame = |mc: &mut GpuMarchingCubes, f: usize| {
        let t = three::frame_time(f);
        let balls: Vec<[f64; 3]> = (0..blobs).map(|i| three::ball_position(i, t)).collect();
        let input = GpuMcInput {
            n: res,
            origin: Vec3::splat(-1.0),
            step: 2.0 / res as f32,
            iso: field::THREE_ISOLATION,
            region: Region::three(res),
            source: GpuFieldSource::Three { balls: &balls, strength, floor: true },
        };
        mc.run(&gpu, &input)
    };
    let (vertices, triangles) = frame(&mut mc, 0);
    let mut report = McBenchReport {
        res,
        blobs,
        threads: 1,
        path: format!("gpu ({})", gpu.adapter_name()),
        triangles_t0: triangles,
        vertices_t0: vertices,
        position_sum_t0: position_sum(&mc.read_mesh(&gpu)),
        cells_polygonized: res.saturating_sub(3).pow(3),
        field_precision: "f32".into(),
        ..Default::default()
    };
    for f in 1..=20 {
        frame(&mut mc, f);
    }
    let (mut total, mut field_ms, mut poly_ms) = (Vec::new(), Vec::new(), Vec::new());
    for f in 21..21 + opts.frames.max(1) {
        let start = Instant::now();
        frame(&mut mc, f);
        total.push(start.elapsed().as_secs_f64() * 1e3);
        let (a, b) = mc.last_timings();
        field_ms.push(a);
        poly_ms.push(b);
    }
    report.frames = total.len();
    report.ms_median = quantile(&mut total, 0.5);
    report.ms_p10 = quantile(&mut total, 0.1);
    report.ms_p90 = quantile(&mut total, 0.9);
    report.ms_field_median = quantile(&mut field_ms, 0.5);
    report.ms_polygonize_median = quantile(&mut poly_ms, 0.5);
    Ok(report)
}

#[cfg(test)]
mod tests {
    use std::collections::HashMap;

    use super::*;
    use crate::mc::field::Grid;
    use crate::mc::{CsgPreset, MeshVertex, MetaballParams, Normals, Polygonizer, ThreeBench, topology};

    /// A headless device, or None (with a note) off CI; on CI a missing adapter fails.
    fn gpu() -> Option<Gpu> {
        match Gpu::headless() {
            Ok(g) => Some(g),
            Err(e) => {
                let ci = std::env::var_os("CI").is_some_and(|v| !v.is_empty() && v != "false" && v != "0");
                assert!(!ci, "CI is set but no GPU adapter is available: {e}");
                eprintln!("note: no GPU adapter ({e}); test skipped");
                None
            }
        }
    }

    fn cpu_mesh(grid: &Grid, iso: f32, region: Region) -> Mesh {
        let mut mesh = Mesh::default();
        Polygonizer::new().run(grid, iso, region, Normals::Grid, &mut mesh);
        mesh
    }

    fn upload<'a>(grid: &'a Grid, iso: f32, region: Region) -> GpuMcInput<'a> {
        GpuMcInput {
            n: grid.n,
            origin: grid.origin,
            step: grid.step,
            iso,
            region,
            source: GpuFieldSource::Upload(&grid.values),
        }
    }

    /// A vertex's grid edge, recovered from its position: two coordinates on grid points,
    /// the third strictly between two (the crossing is clamped away from the ends).
    fn edge_key(grid: &Grid, v: &MeshVertex) -> [i64; 4] {
        let u = (Vec3::from(v.position) - grid.origin) / grid.step;
        let off = |c: f32| (c - c.round()).abs();
        let axis = (0..3).max_by(|&a, &b| off(u[a]).total_cmp(&off(u[b]))).unwrap();
        let mut key = [u.x.round() as i64, u.y.round() as i64, u.z.round() as i64, axis as i64];
        key[axis] = u[axis].floor() as i64;
        key
    }

    /// The mesh's triangles as edge keys, each rotated to start at its smallest (winding kept).
    fn triangle_keys(grid: &Grid, mesh: &Mesh) -> Vec<[[i64; 4]; 3]> {
        let keys: Vec<[i64; 4]> = mesh.vertices.iter().map(|v| edge_key(grid, v)).collect();
        let mut tris: Vec<[[i64; 4]; 3]> = mesh
            .indices
            .chunks_exact(3)
            .map(|t| {
                let mut k = [keys[t[0] as usize], keys[t[1] as usize], keys[t[2] as usize]];
                let first = (0..3).min_by_key(|&i| k[i]).unwrap();
                k.rotate_left(first);
                k
            })
            .collect();
        tris.sort();
        tris
    }

    /// GPU and CPU meshes of the same grid: same counts, the same vertex on every edge (up to
    /// rounding), the same triangles, the same topology (closedness, Euler number, components).
    fn assert_same_mesh(grid: &Grid, cpu: &Mesh, gpu_mesh: &Mesh, what: &str) {
        assert_eq!(gpu_mesh.triangle_count(), cpu.triangle_count(), "{what}: triangles");
        assert_eq!(gpu_mesh.vertices.len(), cpu.vertices.len(), "{what}: vertices");
        let by_edge: HashMap<[i64; 4], &MeshVertex> = cpu.vertices.iter().map(|v| (edge_key(grid, v), v)).collect();
        assert_eq!(by_edge.len(), cpu.vertices.len(), "{what}: one CPU vertex per edge");
        for v in &gpu_mesh.vertices {
            let c =
                by_edge.get(&edge_key(grid, v)).unwrap_or_else(|| panic!("{what}: GPU vertex {v:?} on no CPU edge"));
            let d = (Vec3::from(v.position) - Vec3::from(c.position)).abs().max_element();
            assert!(d <= 1e-5, "{what}: vertex {v:?} vs CPU {c:?}");
            let dot = Vec3::from(v.normal).dot(Vec3::from(c.normal));
            assert!(dot > 0.999, "{what}: normal {v:?} vs CPU {c:?}");
        }
        assert!(triangle_keys(grid, gpu_mesh) == triangle_keys(grid, cpu), "{what}: triangles differ");
        assert_eq!(topology::check(gpu_mesh, 0.0), topology::check(cpu, 0.0), "{what}: topology");
    }

    fn cases() -> Vec<MetaballParams> {
        let mut out = Vec::new();
        for (i, (kernel, res)) in [(Kernel::Gauss, 24), (Kernel::Wyvill, 40), (Kernel::Gauss, 64), (Kernel::Wyvill, 64)]
            .into_iter()
            .enumerate()
        {
            for csg in [CsgPreset::None, CsgPreset::SubtractTorus] {
                let mut p = MetaballParams::for_kernel(kernel, 8 + 3 * i, res);
                p.csg = csg;
                p.seed = i as u64 + 1;
                out.push(p);
            }
        }
        out
    }

    /// mc_polygonize.wgsl reads a cell as two faces of corners (x, y), (x+1, y), (x+1, y+1),
    /// (x, y+1) and a point's own edges as corners 0–1, 0–3 and 0–4.
    #[test]
    fn corner_numbering_is_the_shaders() {
        let face = [[0, 0], [1, 0], [1, 1], [0, 1]];
        for (c, corner) in CORNERS.iter().enumerate() {
            assert_eq!(*corner, [face[c % 4][0], face[c % 4][1], (c / 4) as u32], "corner {c}");
        }
        assert_eq!([EDGES[0], EDGES[3], EDGES[8]], [[0, 1], [0, 3], [0, 4]]);
    }

    #[test]
    fn scan_levels_reach_one_total() {
        assert_eq!(scan_levels(1), vec![ScanLevel { offset: 0, count: 1, next: 1, _pad: 0 }]);
        let l = scan_levels(67_251);
        assert_eq!(l.iter().map(|l| l.count).collect::<Vec<_>>(), [67_251, 263, 2]);
        assert!(l.windows(2).all(|w| w[0].next == w[1].offset));
        assert_eq!(l.last().unwrap().next, 67_251 + 263 + 2);
    }

    #[test]
    fn empty_field_draws_nothing() {
        let Some(gpu) = gpu() else { return };
        let mut mc = GpuMarchingCubes::new(&gpu.device);
        let mut grid = Grid { n: 20, origin: Vec3::splat(-1.0), step: 0.1, values: vec![1.0; 8000] };
        grid.values[20 * 20 * 10 + 20 * 10 + 10] = -1.0;
        assert_eq!(mc.run(&gpu, &upload(&grid, 0.0, Region::all(20))), (6, 8), "one outside point: an octahedron");
        grid.values.fill(-1.0);
        assert_eq!(mc.run(&gpu, &upload(&grid, 0.0, Region::all(20))), (0, 0));
        let indirect: [u32; 5] = bytemuck::pod_read_unaligned(&read_back(&gpu, mc.indirect_buffer(), 20));
        assert_eq!(indirect, [0, 1, 0, 0, 0]);
    }

    #[test]
    fn same_field_gives_the_cpu_mesh() {
        let Some(gpu) = gpu() else { return };
        let mut mc = GpuMarchingCubes::new(&gpu.device);
        let mut grid = Grid::default();
        for (k, p) in cases().iter().enumerate() {
            field::sample_closed(&p.field(0.7 + k as f32), p.resolution, &mut grid);
            let what = format!("{:?} res {} {:?}", p.kernel, p.resolution, p.csg);
            let cpu = cpu_mesh(&grid, 0.0, Region::all(grid.n));
            assert!(cpu.triangle_count() > 100, "{what}: a real surface");
            let counts = mc.run(&gpu, &upload(&grid, 0.0, Region::all(grid.n)));
            assert_eq!(counts, (cpu.vertices.len(), cpu.triangle_count()), "{what}: counts");
            let mesh = mc.read_mesh(&gpu);
            assert_same_mesh(&grid, &cpu, &mesh, &what);
            assert!(topology::check(&mesh, 0.0).watertight(), "{what}: closed grid, closed surface");
        }
    }

    #[test]
    fn gpu_field_matches_sample_closed() {
        let Some(gpu) = gpu() else { return };
        let mut mc = GpuMarchingCubes::new(&gpu.device);
        let mut grid = Grid::default();
        for (k, p) in cases().iter().enumerate() {
            let field = p.field(1.9 + k as f32);
            field::sample_closed(&field, p.resolution, &mut grid);
            let what = format!("{:?} res {} {:?}", p.kernel, p.resolution, p.csg);
            let input = closed_input(&field, p.resolution);
            assert_eq!((input.n, input.origin, input.step), (grid.n, grid.origin, grid.step), "{what}: grid");
            let (_, triangles) = mc.run(&gpu, &input);
            let values = mc.read_field(&gpu);
            let (min, max) = grid.values.iter().fold((f32::MAX, f32::MIN), |(a, b), &v| (a.min(v), b.max(v)));
            let diff = values.iter().zip(&grid.values).map(|(a, b)| (a - b).abs()).fold(0.0, f32::max);
            assert!(diff < 1e-4 * (max - min), "{what}: field differs by {diff} over a range of {}", max - min);
            let cpu = cpu_mesh(&grid, 0.0, Region::all(grid.n)).triangle_count();
            assert!(triangles.abs_diff(cpu) as f64 <= 0.005 * cpu as f64, "{what}: {triangles} vs CPU {cpu} triangles");
            let t = topology::check(&mc.read_mesh(&gpu), 0.0);
            assert!(t.watertight(), "{what}: {t:?}");
        }
    }

    #[test]
    fn three_scene_matches_three_js() {
        let Some(gpu) = gpu() else { return };
        let mut mc = GpuMarchingCubes::new(&gpu.device);
        for (res, expected) in [(28, 3206), (64, 18014)] {
            let mut bench = ThreeBench::default();
            bench.field(res, 10, 0, three::Precision::Exact);
            bench.polygonize();
            assert_eq!(bench.mesh.triangle_count(), expected, "res {res}: CPU vs three.js");
            let grid = &bench.grid;
            let (_, triangles) = mc.run(&gpu, &upload(grid, field::THREE_ISOLATION, Region::three(res)));
            assert_eq!(triangles, expected, "res {res}: GPU on the CPU field");
            assert_same_mesh(grid, &bench.mesh, &mc.read_mesh(&gpu), &format!("three res {res}"));
            let indirect: [u32; 5] = bytemuck::pod_read_unaligned(&read_back(&gpu, mc.indirect_buffer(), 20));
            assert_eq!(indirect, [3 * expected as u32, 1, 0, 0, 0], "res {res}: draw arguments");

            // The GPU's own f32 field: the same scene up to rounding.
            let balls: Vec<[f64; 3]> = (0..10).map(|i| three::ball_position(i, 0.0)).collect();
            let input = GpuMcInput {
                source: GpuFieldSource::Three { balls: &balls, strength: three::strength(10), floor: true },
                ..upload(grid, field::THREE_ISOLATION, Region::three(res))
            };
            let (_, triangles) = mc.run(&gpu, &input);
            let diff = mc.read_field(&gpu).iter().zip(&grid.values).map(|(a, b)| (a - b).abs()).fold(0.0, f32::max);
            let range = grid.values.iter().fold(0.0f32, |a, &v| a.max(v));
            assert!(diff < 1e-4 * range, "res {res}: three field differs by {diff} over {range}");
            assert!(triangles.abs_diff(expected) as f64 <= 0.005 * expected as f64, "res {res}: {triangles} triangles");
        }
    }
}
