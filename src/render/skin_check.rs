//! Runs the WGSL skinning functions (shaders/skinning.wgsl, the same code the vertex shader
//! calls) in a compute shader over a primitive and reads the results back, so tests can
//! compare exactly the GPU skinning with the CPU reference.

use glam::{Mat4, Vec3};
use wgpu::util::DeviceExt;

use super::Gpu;
use super::mesh::{SKINNING_WGSL, storage_entry, uniform_entry};
use crate::scene::Primitive;
use crate::skin::Skinning;
use crate::skin::dqs;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct CheckVertex {
    position: [f32; 4],
    normal: [f32; 4],
    joints0: [u32; 4],
    joints1: [u32; 4],
    weights0: [f32; 4],
    weights1: [f32; 4],
}

/// Skins `prim` with `palette` (joint matrices; DQS derives its dual quaternions from them as
/// the renderer does) on the GPU. Returns positions and normals in the mesh node's space.
pub fn skin_on_gpu(gpu: &Gpu, prim: &Primitive, palette: &[Mat4], skinning: Skinning) -> (Vec<Vec3>, Vec<Vec3>) {
    morph_skin_on_gpu(gpu, prim, &[], palette, skinning)
}

/// [`skin_on_gpu`] with `prim`'s morph targets at `weights` applied first, by the same WGSL
/// the vertex shader runs (`morph_vertex`).
pub fn morph_skin_on_gpu(
    gpu: &Gpu,
    prim: &Primitive,
    weights: &[f32],
    palette: &[Mat4],
    skinning: Skinning,
) -> (Vec<Vec3>, Vec<Vec3>) {
    let (mats, dq) = palettes(palette);
    run_morphed(gpu, prim, weights, &mats, &dq, CheckMode::of(skinning))
}

/// Weight-blended skinning of `prim` on the GPU: the shader's SKIN_BLEND with DQS share `t`.
pub fn blend_skin_on_gpu(gpu: &Gpu, prim: &Primitive, palette: &[Mat4], t: f32) -> (Vec<Vec3>, Vec<Vec3>) {
    let (mats, dq) = palettes(palette);
    run_morphed(gpu, prim, &[], &mats, &dq, CheckMode { mode: 2, blend: t, map: false })
}

/// [`blend_skin_on_gpu`] with the primitive's per-vertex DQS shares ([`Primitive::dqs_blend`],
/// laid out as the renderer lays out blend maps) instead of one share.
pub fn blend_map_skin_on_gpu(gpu: &Gpu, prim: &Primitive, palette: &[Mat4]) -> (Vec<Vec3>, Vec<Vec3>) {
    let (mats, dq) = palettes(palette);
    run_morphed(gpu, prim, &[], &mats, &dq, CheckMode { mode: 2, blend: 0.0, map: true })
}

/// The LBS matrices (at least one) and the dual quaternions the renderer derives from them.
fn palettes(palette: &[Mat4]) -> (Vec<Mat4>, Vec<dqs::GpuJointDq>) {
    let mut mats = palette.to_vec();
    if mats.is_empty() {
        mats.push(Mat4::IDENTITY);
    }
    let dq = mats.iter().map(|m| dqs::joint_dq(*m).to_gpu()).collect();
    (mats, dq)
}

/// The shader's skinning mode (SKIN_LBS, SKIN_DQS, SKIN_BLEND) and the blend's DQS share.
#[derive(Clone, Copy)]
struct CheckMode {
    mode: u32,
    blend: f32,
    /// Use the primitive's per-vertex DQS shares.
    map: bool,
}

impl CheckMode {
    fn of(skinning: Skinning) -> Self {
        let mode = match skinning {
            Skinning::Lbs => 0,
            Skinning::Dqs => 1,
        };
        Self { mode, blend: 0.0, map: false }
    }
}

/// DQS of `prim` on the GPU from joints given directly as dual quaternions + scale (for
/// cases written out by hand, independent of [`dqs::joint_dq`]).
pub fn skin_dq_on_gpu(gpu: &Gpu, prim: &Primitive, joints: &[dqs::GpuJointDq]) -> (Vec<Vec3>, Vec<Vec3>) {
    let mut dq = joints.to_vec();
    if dq.is_empty() {
        dq.push(dqs::JointDq::IDENTITY.to_gpu());
    }
    // The LBS palette is bound but unused in DQS mode.
    let mats = vec![Mat4::IDENTITY; dq.len()];
    run_morphed(gpu, prim, &[], &mats, &dq, CheckMode::of(Skinning::Dqs))
}

fn run_morphed(
    gpu: &Gpu,
    prim: &Primitive,
    weights: &[f32],
    mats: &[Mat4],
    dq: &[dqs::GpuJointDq],
    mode: CheckMode,
) -> (Vec<Vec3>, Vec<Vec3>) {
    let device = &gpu.device;
    let n = prim.positions.len();
    let verts = check_vertices(prim);
    let morph = MorphInputs::new(prim, weights, mode.map);
    let init = |label, contents: &[u8], usage| {
        device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some(label), contents, usage })
    };
    let params = init(
        "check params",
        bytemuck::cast_slice(&[
            n as u32,
            0,
            mode.mode,
            mode.blend.to_bits(),
            0,
            n as u32,
            morph.targets as u32,
            0,
            mode.map as u32,
            morph.map_base,
            0,
            0,
        ]),
        wgpu::BufferUsages::UNIFORM,
    );
    let md = init("check morph deltas", bytemuck::cast_slice(&morph.deltas), wgpu::BufferUsages::STORAGE);
    let mw = init("check morph weights", bytemuck::cast_slice(&morph.weights), wgpu::BufferUsages::STORAGE);
    let pal = init("check palette", bytemuck::cast_slice(mats), wgpu::BufferUsages::STORAGE);
    let dqb = init("check dual quaternions", bytemuck::cast_slice(dq), wgpu::BufferUsages::STORAGE);
    let vin = init("check vertices", bytemuck::cast_slice(&verts), wgpu::BufferUsages::STORAGE);
    let out_size = (n.max(1) * 32) as u64;
    let out = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("check results"),
        size: out_size,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let (layout, pipeline) = check_pipeline(device);
    let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("skin check group"),
        layout: &layout,
        entries: &[
            wgpu::BindGroupEntry { binding: 0, resource: params.as_entire_binding() },
            wgpu::BindGroupEntry { binding: 1, resource: pal.as_entire_binding() },
            wgpu::BindGroupEntry { binding: 2, resource: dqb.as_entire_binding() },
            wgpu::BindGroupEntry { binding: 3, resource: vin.as_entire_binding() },
            wgpu::BindGroupEntry { binding: 4, resource: out.as_entire_binding() },
            wgpu::BindGroupEntry { binding: 5, resource: md.as_entire_binding() },
            wgpu::BindGroupEntry { binding: 6, resource: mw.as_entire_binding() },
        ],
    });
    dispatch_and_read(gpu, &pipeline, &group, &out, n)
}

/// `prim`'s vertices as the compute shader reads them (zero influences when rigid).
fn check_vertices(prim: &Primitive) -> Vec<CheckVertex> {
    (0..prim.positions.len())
        .map(|v| {
            let (j, w) = if prim.is_skinned() { (prim.joints[v], prim.weights[v]) } else { ([0; 8], [0.0; 8]) };
            let j = j.map(u32::from);
            CheckVertex {
                position: prim.positions[v].extend(1.0).to_array(),
                normal: prim.normals[v].extend(0.0).to_array(),
                joints0: [j[0], j[1], j[2], j[3]],
                joints1: [j[4], j[5], j[6], j[7]],
                weights0: [w[0], w[1], w[2], w[3]],
                weights1: [w[4], w[5], w[6], w[7]],
            }
        })
        .collect()
}

/// The morph deltas and weights bound for the check, laid out as the renderer lays them out
/// (`mesh::morph_deltas` from entry 0, the blend map appended after them).
struct MorphInputs {
    /// Targets applied (none when no weights are given).
    targets: usize,
    deltas: Vec<[f32; 4]>,
    /// One per target (at least one entry).
    weights: Vec<f32>,
    /// Where the blend map starts in `deltas`.
    map_base: u32,
}

impl MorphInputs {
    fn new(prim: &Primitive, weights: &[f32], use_map: bool) -> Self {
        let targets = if weights.is_empty() { 0 } else { prim.targets.len() };
        let mut deltas = vec![[0.0f32; 4]];
        if targets > 0 {
            deltas = super::mesh::morph_deltas(prim);
        }
        let mut w = weights.to_vec();
        w.resize(targets.max(1), 0.0);
        let map_base = deltas.len() as u32;
        if use_map {
            deltas.extend(super::mesh::blend_map_entries(prim));
        }
        Self { targets, deltas, weights: w, map_base }
    }
}

/// The check's bind group layout (params, palette, dual quaternions, vertices, results,
/// morph deltas, morph weights) and its compute pipeline over skin_check.wgsl.
fn check_pipeline(device: &wgpu::Device) -> (wgpu::BindGroupLayout, wgpu::ComputePipeline) {
    let cs = wgpu::ShaderStages::COMPUTE;
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("skin check layout"),
        entries: &[
            uniform_entry(0, cs, false),
            storage_entry(1, cs),
            storage_entry(2, cs),
            storage_entry(3, cs),
            wgpu::BindGroupLayoutEntry {
                binding: 4,
                visibility: cs,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Storage { read_only: false },
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            },
            storage_entry(5, cs),
            storage_entry(6, cs),
        ],
    });
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("skin_check.wgsl"),
        source: wgpu::ShaderSource::Wgsl(
            format!("{SKINNING_WGSL}\n{}", include_str!("../../shaders/skin_check.wgsl")).into(),
        ),
    });
    let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some("skin check"),
        layout: Some(&device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("skin check pipeline layout"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        })),
        module: &module,
        entry_point: Some("cs_skin"),
        compilation_options: Default::default(),
        cache: None,
    });
    (layout, pipeline)
}

/// Runs the check over `n` vertices, copies `out` back and splits it into positions and
/// normals (two `vec4`s per vertex).
fn dispatch_and_read(
    gpu: &Gpu,
    pipeline: &wgpu::ComputePipeline,
    group: &wgpu::BindGroup,
    out: &wgpu::Buffer,
    n: usize,
) -> (Vec<Vec3>, Vec<Vec3>) {
    let out_size = out.size();
    let read = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("check readback"),
        size: out_size,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("skin check") });
    {
        let mut pass = encoder
            .begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some("skin check"), timestamp_writes: None });
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, group, &[]);
        pass.dispatch_workgroups((n as u32).div_ceil(64).max(1), 1, 1);
    }
    encoder.copy_buffer_to_buffer(out, 0, &read, 0, out_size);
    gpu.queue.submit([encoder.finish()]);
    let slice = read.slice(..);
    slice.map_async(wgpu::MapMode::Read, |r| r.expect("map skin check results"));
    gpu.device.poll(wgpu::PollType::Wait { submission_index: None, timeout: None }).expect("wait for GPU");
    let data = slice.get_mapped_range().expect("mapped results");
    let floats: &[[f32; 4]] = bytemuck::cast_slice(&data);
    let positions = (0..n).map(|i| Vec3::from_slice(&floats[2 * i][..3])).collect();
    let normals = (0..n).map(|i| Vec3::from_slice(&floats[2 * i + 1][..3])).collect();
    drop(data);
    read.unmap();
    (positions, normals)
}
