//! Onion-skin ghosts skinned once per frame. On a software rasterizer a ghost's cost is its
//! vertex work, and each ghost is drawn twice (its depth step, then its colour step, see
//! [`super::Material::translucent`]); skinning in the vertex shader did that work twice. This
//! compute pass (shaders/ghost_skin.wgsl, over the same skinning.wgsl functions the vertex
//! shader calls) morphs and skins every ghost's vertices once into a storage buffer that both
//! steps read (`vs_ghost`), and runs only when the ghosts' inputs changed since the last pass
//! (the poses move when the time does; a paused viewer re-skins nothing).

use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};

use super::mesh::{GpuScene, SKINNING_WGSL, storage_entry, storage_rw_entry, uniform_entry};
use super::{DrawUniform, FrameInput, Gpu, MeshId};
use crate::scene::Scene;

/// A primitive's vertex as the compute pass reads it (`SourceVertex` in ghost_skin.wgsl).
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct SourceVertex {
    position: [f32; 4],
    normal: [f32; 4],
    joints0: [u32; 4],
    joints1: [u32; 4],
    weights0: [f32; 4],
    weights1: [f32; 4],
}

/// One ghost item in one view (`GhostJob` in ghost_skin.wgsl).
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct GhostJob {
    info: [u32; 4],
    morph: [u32; 4],
    blend_map: [u32; 4],
    job: [u32; 4],
    extra: [u32; 4],
}

/// Bytes per skinned vertex in the output: position + handedness, normal.
const OUT_VERTEX_BYTES: u64 = 32;

pub(super) struct GhostSkin {
    /// One pipeline per skinning mode (by `variant::skin_slot`), so a job skins its vertices
    /// one way only; built the first time a job needs it.
    pipelines: [Option<wgpu::ComputePipeline>; 4],
    module: wgpu::ShaderModule,
    pipeline_layout: wgpu::PipelineLayout,
    layout: wgpu::BindGroupLayout,
    /// Per drawable primitive in the store: its first vertex in `sources`, its vertex count.
    primitives: HashMap<MeshId, (u32, u32)>,
    sources: wgpu::Buffer,
    params: wgpu::Buffer,
    params_capacity: usize,
    params_stride: u64,
    output: wgpu::Buffer,
    /// Vertices `output` holds.
    output_capacity: u64,
    max_output_bytes: u64,
    // This frame's jobs, their uniform bytes, and what they read (to tell whether it changed).
    jobs: Vec<GhostJob>,
    job_bytes: Vec<u8>,
    /// Vertices this frame's jobs write.
    written: u64,
    key: Vec<u8>,
    last_key: Vec<u8>,
    /// This frame's jobs must run (their inputs differ from the last pass's).
    dirty: bool,
    /// The last prepared pass was encoded (atomic: `encode` takes `&self`, as render does).
    encoded: AtomicBool,
    /// Jobs encoded since the renderer was made (tests: re-skinned only when needed).
    runs: AtomicU32,
    group: Option<wgpu::BindGroup>,
}

fn entry(binding: u32, b: &wgpu::Buffer) -> wgpu::BindGroupEntry<'_> {
    wgpu::BindGroupEntry { binding, resource: b.as_entire_binding() }
}

fn buffer(device: &wgpu::Device, label: &str, size: u64, usage: wgpu::BufferUsages) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: size.max(OUT_VERTEX_BYTES),
        usage: usage | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

impl GhostSkin {
    pub fn new(device: &wgpu::Device) -> Self {
        let c = wgpu::ShaderStages::COMPUTE;
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("ghost skin"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: true,
                        min_binding_size: wgpu::BufferSize::new(std::mem::size_of::<GhostJob>() as u64),
                    },
                    ..uniform_entry(0, c, true)
                },
                storage_entry(1, c),
                storage_entry(2, c),
                storage_entry(3, c),
                storage_rw_entry(4),
                storage_entry(5, c),
                storage_entry(6, c),
            ],
        });
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("ghost_skin.wgsl"),
            source: wgpu::ShaderSource::Wgsl(
                format!("{SKINNING_WGSL}\n{}", include_str!("../../shaders/ghost_skin.wgsl")).into(),
            ),
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("ghost skin layout"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let align = device.limits().min_uniform_buffer_offset_alignment as u64;
        let params_stride = (std::mem::size_of::<GhostJob>() as u64).div_ceil(align) * align;
        let limits = device.limits();
        let max_output_bytes = limits.max_storage_buffer_binding_size.min(limits.max_buffer_size);
        let storage = wgpu::BufferUsages::STORAGE;
        Self {
            pipelines: Default::default(),
            module,
            pipeline_layout,
            layout,
            primitives: HashMap::new(),
            sources: buffer(device, "ghost skin sources", 0, storage),
            params: buffer(device, "ghost skin jobs", 8 * params_stride, wgpu::BufferUsages::UNIFORM),
            params_capacity: 8,
            params_stride,
            output: buffer(device, "ghost skinned vertices", 0, storage),
            output_capacity: 1,
            max_output_bytes,
            jobs: Vec::new(),
            job_bytes: Vec::new(),
            written: 0,
            key: Vec::new(),
            last_key: Vec::new(),
            dirty: false,
            encoded: AtomicBool::new(false),
            runs: AtomicU32::new(0),
            group: None,
        }
    }

    /// The buffer the ghosts' vertex stage reads (binding 7 of the frame group).
    pub fn output(&self) -> &wgpu::Buffer {
        &self.output
    }

    /// Ghost items skinned by this pass since the renderer was made (one per item and view).
    pub fn runs(&self) -> u32 {
        self.runs.load(Ordering::Relaxed)
    }

    /// Uploads every drawable primitive's vertices (positions, normals, influences) for the pass.
    pub fn set_scene(&mut self, gpu: &Gpu, scene: &Scene, gpu_scene: &GpuScene) {
        self.primitives.clear();
        self.last_key.clear();
        let mut verts = Vec::new();
        for (mi, mesh) in scene.meshes.iter().enumerate() {
            for (pi, p) in mesh.primitives.iter().enumerate() {
                let Some((id, _)) = gpu_scene.primitive(mi, pi) else { continue };
                // In the store's vertex order (repeats merged), which the item's indices use.
                let order: Vec<usize> = match gpu_scene.vertex_map(id) {
                    Some(map) => map.iter().map(|&v| v as usize).collect(),
                    None => (0..p.positions.len()).collect(),
                };
                self.primitives.insert(id, (verts.len() as u32, order.len() as u32));
                let skinned = p.is_skinned();
                verts.extend(order.into_iter().map(|v| {
                    let (j, w) = if skinned { (p.joints[v], p.weights[v]) } else { ([0; 8], [0.0; 8]) };
                    let j = j.map(u32::from);
                    SourceVertex {
                        position: p.positions[v].extend(1.0).to_array(),
                        normal: p.normals.get(v).map_or([0.0; 4], |n| n.extend(0.0).to_array()),
                        joints0: [j[0], j[1], j[2], j[3]],
                        joints1: [j[4], j[5], j[6], j[7]],
                        weights0: [w[0], w[1], w[2], w[3]],
                        weights1: [w[4], w[5], w[6], w[7]],
                    }
                }));
            }
        }
        let bytes: &[u8] = bytemuck::cast_slice(&verts);
        self.sources = buffer(&gpu.device, "ghost skin sources", bytes.len() as u64, wgpu::BufferUsages::STORAGE);
        gpu.queue.write_buffer(&self.sources, 0, bytes);
    }

    /// Starts a frame's jobs.
    pub fn begin(&mut self) {
        self.jobs.clear();
        self.key.clear();
        self.written = 0;
    }

    /// Adds a job for the instanced ghost item drawn on `mesh` with uniforms `draw` (as the
    /// vertex shader would skin it) and `count` instances; returns the item's first vertex in
    /// the output and its vertex count, for `vs_ghost` (None: not a primitive the pass knows,
    /// or past the buffer limit: the item keeps skinning in `vs_main`).
    pub fn job(&mut self, mesh: MeshId, draw: &DrawUniform, count: u32, frame: &FrameInput) -> Option<(u32, u32)> {
        let &(first, vertices) = self.primitives.get(&mesh)?;
        let total = u64::from(vertices) * u64::from(count);
        if (self.written + total) * OUT_VERTEX_BYTES > self.max_output_bytes || self.written + total > u32::MAX as u64 {
            return None;
        }
        let base = self.written as u32;
        let stride = draw.instance[2];
        let job = GhostJob {
            info: [vertices, draw.flags[0], draw.flags[3], draw.view[3]],
            morph: draw.morph,
            blend_map: [draw.blend_map[0], draw.blend_map[1], 0, 0],
            job: [first, count, stride, base],
            extra: [draw.flags[1], 0, 0, 0],
        };
        self.written += total;
        self.jobs.push(job);
        // What the job reads from this frame: its palettes and its morph weights.
        self.key.extend_from_slice(bytemuck::bytes_of(&job));
        let joints = draw.flags[0] as usize..(draw.flags[0] as usize + (count * stride) as usize);
        let clamp = |r: &std::ops::Range<usize>, len: usize| r.start.min(len)..r.end.min(len);
        self.key.extend_from_slice(bytemuck::cast_slice(&frame.palettes.lbs[clamp(&joints, frame.palettes.lbs.len())]));
        self.key.extend_from_slice(bytemuck::cast_slice(&frame.palettes.dqs[clamp(&joints, frame.palettes.dqs.len())]));
        let w = draw.morph[3] as usize..(draw.morph[3] + count * draw.morph[2]) as usize;
        self.key.extend_from_slice(bytemuck::cast_slice(&frame.morph_weights[clamp(&w, frame.morph_weights.len())]));
        Some((base, vertices))
    }

    /// After the frame's buffers are written: grows the output and job buffers, writes the
    /// jobs, and decides whether the pass runs. Returns true when the output buffer was
    /// replaced (the frame group must be rebuilt).
    pub fn finish(&mut self, gpu: &Gpu, [palette, dqs, deltas, weights]: [&wgpu::Buffer; 4]) -> bool {
        let device = &gpu.device;
        let mut grown = false;
        if self.written > self.output_capacity {
            self.output_capacity = self.written.next_power_of_two();
            let size = self.output_capacity * OUT_VERTEX_BYTES;
            self.output = buffer(device, "ghost skinned vertices", size, wgpu::BufferUsages::STORAGE);
            grown = true;
        }
        if self.jobs.is_empty() {
            self.dirty = false;
            return grown;
        }
        let unchanged = !grown && self.key == self.last_key && self.encoded.load(Ordering::Relaxed);
        self.dirty = !unchanged;
        if unchanged {
            return false;
        }
        std::mem::swap(&mut self.key, &mut self.last_key);
        self.encoded.store(false, Ordering::Relaxed);
        if self.jobs.len() > self.params_capacity {
            self.params_capacity = self.jobs.len().next_power_of_two();
            let size = self.params_capacity as u64 * self.params_stride;
            self.params = buffer(device, "ghost skin jobs", size, wgpu::BufferUsages::UNIFORM);
        }
        for j in &self.jobs {
            let slot = job_slot(j);
            if self.pipelines[slot].is_none() {
                self.pipelines[slot] = Some(device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                    label: Some("ghost skin"),
                    layout: Some(&self.pipeline_layout),
                    module: &self.module,
                    entry_point: Some("cs_ghost_skin"),
                    compilation_options: wgpu::PipelineCompilationOptions {
                        constants: &[("SKIN_MODE", super::variant::SKIN_SLOTS[slot] as f64)],
                        ..Default::default()
                    },
                    cache: None,
                }));
            }
        }
        self.job_bytes.clear();
        for j in &self.jobs {
            let at = self.job_bytes.len();
            self.job_bytes.extend_from_slice(bytemuck::bytes_of(j));
            self.job_bytes.resize(at + self.params_stride as usize, 0);
        }
        gpu.queue.write_buffer(&self.params, 0, &self.job_bytes);
        self.group = Some(device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("ghost skin group"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                        buffer: &self.params,
                        offset: 0,
                        size: wgpu::BufferSize::new(std::mem::size_of::<GhostJob>() as u64),
                    }),
                },
                entry(1, palette),
                entry(2, dqs),
                entry(3, &self.sources),
                entry(4, &self.output),
                entry(5, deltas),
                entry(6, weights),
            ],
        }));
        grown
    }

    /// Records the pass (before the scene pass reads its output) when this frame needs it.
    pub fn encode(&self, encoder: &mut wgpu::CommandEncoder) {
        let Some(group) = self.group.as_ref().filter(|_| self.dirty) else { return };
        let mut pass = encoder
            .begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some("ghost skin"), timestamp_writes: None });
        for (k, j) in self.jobs.iter().enumerate() {
            let groups = (j.info[0] as u64 * j.job[1] as u64).div_ceil(64);
            if groups == 0 {
                continue;
            }
            let Some(pipeline) = &self.pipelines[job_slot(j)] else { continue };
            pass.set_pipeline(pipeline);
            // Past 65 535 groups in x, the rest go to y (the shader flattens them).
            let (x, y) = (groups.min(65_535) as u32, groups.div_ceil(65_535) as u32);
            pass.set_bind_group(0, group, &[(k as u64 * self.params_stride) as u32]);
            pass.dispatch_workgroups(x, y, 1);
        }
        self.encoded.store(true, Ordering::Relaxed);
        self.runs.fetch_add(self.jobs.len() as u32, Ordering::Relaxed);
    }
}

/// The pipeline slot of a job: its skinning mode, or unskinned.
fn job_slot(j: &GhostJob) -> usize {
    super::variant::skin_slot(if j.extra[0] == 1 { j.info[2] } else { super::variant::SKIN_NONE })
}
