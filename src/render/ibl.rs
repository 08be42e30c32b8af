//! Image-based light: an [`Environment`] (CPU data) prefiltered on the GPU into the maps the
//! pbr shader reads through group(3) (see `src/render/lighting.rs`):
//!
//! - **cube**: the equirect resampled into a cube (Rgba16Float, face = the equirect's width / 4
//!   rounded down to a power of two, 64 to 1024: 256 for a 1024×512 map), one bilinear sample
//!   per texel (a face texel spans about one equirect pixel), with a box-filtered mip chain (the source for the next stages).
//! - **specular**: [`SPECULAR_MIPS`] mips; mip m is GGX-prefiltered for roughness
//!   m/(mips-1) with N = V = R (Karis 2013), mip 0 the unblurred source. Importance sampled
//!   ([`SPECULAR_SAMPLES`] per texel per mip), each sample read from the source chain at the
//!   level matching its solid angle (Křivánek & Colbert 2008, without their +1 bias, and
//!   sized as if at least 64 samples were taken, so the narrow lobes of mips 1–2 are not
//!   blurred by the filter itself) so small bright lights do not turn into fireflies.
//! - **SH9 irradiance**: the radiance projected onto the nine real SH functions (from the
//!   64-texel level of the source chain), convolved with the clamped cosine and divided by π:
//!   Lambert diffuse = albedo · Σ sh\[i\]·Y_i(n). Read back to the CPU (it goes in a uniform).
//! - **BRDF table**: [`LUT_SIZE`]² Rg16Float, the split-sum integral with Smith
//!   height-correlated GGX visibility, [`LUT_SAMPLES`] samples per texel.
//!
//! Rotation (about +Y) and intensity are [`EnvView`] parameters that go into the
//! [`EnvUniform`], never into the maps: changing them costs nothing.

use std::time::Instant;

use wgpu::util::DeviceExt;

use super::gpu::Gpu;
use crate::env::Environment;

/// Mips of the specular cube (roughness 0, 0.2, … 1).
pub const SPECULAR_MIPS: u32 = 6;
/// GGX samples per texel for specular mips 1..=5 (mip 0 is a copy of the source). Few are
/// needed where the source-level filtering does the blurring; the small rough mips are cheap.
pub const SPECULAR_SAMPLES: [u32; SPECULAR_MIPS as usize] = [0, 16, 32, 64, 128, 128];
/// Side of the BRDF table.
pub const LUT_SIZE: u32 = 128;
/// Samples per BRDF table texel (many: the table does not depend on the environment, so it is
/// made once per [`Prefilter`], and grazing rough texels need them).
pub const LUT_SAMPLES: u32 = 1024;
/// The face size of the source-chain level the SH projection reads (or the face, if smaller).
const SH_FACE: u32 = 64;
const CUBE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;

const COMMON_WGSL: &str = include_str!("../../shaders/ibl_common.wgsl");

/// The cube face size for an equirect `width` pixels wide: width/4 rounded down to a power
/// of two, from 64 to 1024.
pub fn face_size(width: u32) -> u32 {
    let quarter = (width / 4).max(1);
    (1u32 << (31 - quarter.leading_zeros())).clamp(64, 1024)
}

/// Milliseconds per prefiltering stage, each measured from its submit to the GPU being done.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StageTimes {
    /// Upload, equirect → cube and the source mip chain.
    pub cube_ms: f64,
    /// Mip 0 copy and the GGX mips.
    pub specular_ms: f64,
    /// SH9 projection and its read back.
    pub sh_ms: f64,
    /// The BRDF table: made once per [`Prefilter`] (it does not depend on the environment),
    /// so this is what that first time cost.
    pub lut_ms: f64,
}

impl StageTimes {
    /// What a change of environment costs: cube, specular and SH.
    pub fn environment_ms(&self) -> f64 {
        self.cube_ms + self.specular_ms + self.sh_ms
    }

    /// All stages together, the BRDF table included.
    pub fn total_ms(&self) -> f64 {
        self.environment_ms() + self.lut_ms
    }
}

/// The prefiltered maps of one environment (the fixed interface of issue #21's group(3)).
pub struct EnvironmentMaps {
    /// Cube view of every mip: mip m is GGX-prefiltered for roughness m/(mip_count-1).
    pub specular: wgpu::TextureView,
    pub mip_count: u32,
    /// Rg16Float, uv = (N·V, roughness): F0·r + g is the split-sum specular factor.
    pub brdf_lut: wgpu::TextureView,
    /// Irradiance SH9 (rgb in xyz), already convolved and divided by π.
    pub sh: [[f32; 4]; 9],
    /// Cube view of mip 0 only: the unblurred environment, for the background.
    pub background: wgpu::TextureView,
    /// Linear min/mag/mip, clamp to edge.
    pub sampler: wgpu::Sampler,
    /// Texels per cube face at mip 0.
    pub face_size: u32,
    /// The environment's name (file path or "studio").
    pub name: String,
    /// What building these maps cost.
    pub times: StageTimes,
    pub specular_texture: wgpu::Texture,
    pub lut_texture: wgpu::Texture,
}

impl EnvironmentMaps {
    /// Prefilters `env` (compiling the pipelines and making the BRDF table first: keep a
    /// [`Prefilter`] to build again).
    pub fn build(gpu: &Gpu, env: &Environment) -> Result<Self, String> {
        Prefilter::new(gpu)?.build(gpu, env)
    }
}

/// How the maps are seen: rotation about +Y (degrees) and an intensity scale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvView {
    pub rotate_deg: f32,
    pub intensity: f32,
}

impl Default for EnvView {
    fn default() -> Self {
        Self { rotate_deg: 0.0, intensity: 1.0 }
    }
}

/// World → environment directions for an environment turned `rotate_deg` about +Y: the
/// inverse rotation (a light turned to +θ is found by looking up the direction turned −θ).
pub fn world_to_env(rotate_deg: f32) -> glam::Mat3 {
    glam::Mat3::from_rotation_y(-rotate_deg.to_radians())
}

/// The `EnvUniform` of group(3) binding 3, laid out as WGSL lays it out (mat3x3 columns padded
/// to vec4).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct EnvUniform {
    pub sh: [[f32; 4]; 9],
    pub world_to_env: [[f32; 4]; 3],
    /// x = intensity, y = specular mip count, z = 1 if an environment is present, w = 0.
    pub params: [f32; 4],
}

impl EnvUniform {
    /// The uniform for `maps` seen through `view`.
    pub fn new(maps: &EnvironmentMaps, view: EnvView) -> Self {
        Self { sh: maps.sh, params: [view.intensity, maps.mip_count as f32, 1.0, 0.0], ..Self::absent(view) }
    }

    /// No environment: zero light, the rotation still filled in.
    pub fn absent(view: EnvView) -> Self {
        let m = world_to_env(view.rotate_deg);
        let col = |c: glam::Vec3| [c.x, c.y, c.z, 0.0];
        Self {
            sh: [[0.0; 4]; 9],
            world_to_env: [col(m.x_axis), col(m.y_axis), col(m.z_axis)],
            params: [view.intensity, 1.0, 0.0, 0.0],
        }
    }
}

/// The prefiltering pipelines, compiled once per device.
pub struct Prefilter {
    cube: wgpu::ComputePipeline,
    downsample: wgpu::ComputePipeline,
    specular: wgpu::ComputePipeline,
    sh: wgpu::ComputePipeline,
    sampler: wgpu::Sampler,
    /// The BRDF table and the milliseconds it took.
    lut: (wgpu::Texture, f64),
}

fn compute_pipeline(device: &wgpu::Device, name: &str, body: &str) -> wgpu::ComputePipeline {
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(name),
        source: wgpu::ShaderSource::Wgsl(format!("{COMMON_WGSL}\n{body}").into()),
    });
    device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some(name),
        layout: None,
        module: &module,
        entry_point: Some("main"),
        compilation_options: Default::default(),
        cache: None,
    })
}

/// The sampler the maps are read with: linear min/mag/mip, clamp to edge.
pub fn env_sampler(device: &wgpu::Device) -> wgpu::Sampler {
    device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("environment"),
        address_mode_u: wgpu::AddressMode::ClampToEdge,
        address_mode_v: wgpu::AddressMode::ClampToEdge,
        address_mode_w: wgpu::AddressMode::ClampToEdge,
        mag_filter: wgpu::FilterMode::Linear,
        min_filter: wgpu::FilterMode::Linear,
        mipmap_filter: wgpu::MipmapFilterMode::Linear,
        ..Default::default()
    })
}

fn cube_texture(device: &wgpu::Device, label: &str, face: u32, mips: u32, extra: wgpu::TextureUsages) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d { width: face, height: face, depth_or_array_layers: 6 },
        mip_level_count: mips,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: CUBE_FORMAT,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::STORAGE_BINDING | extra,
        view_formats: &[],
    })
}

/// A view of `texture`'s mips `base..base+count`, as a cube or as a 6-layer array.
fn cube_view(texture: &wgpu::Texture, base: u32, count: u32, cube: bool) -> wgpu::TextureView {
    texture.create_view(&wgpu::TextureViewDescriptor {
        dimension: Some(if cube { wgpu::TextureViewDimension::Cube } else { wgpu::TextureViewDimension::D2Array }),
        base_mip_level: base,
        mip_level_count: Some(count),
        base_array_layer: 0,
        array_layer_count: Some(6),
        ..Default::default()
    })
}

fn bind_group(
    device: &wgpu::Device,
    pipeline: &wgpu::ComputePipeline,
    resources: &[wgpu::BindingResource],
) -> wgpu::BindGroup {
    let entries: Vec<wgpu::BindGroupEntry> = resources
        .iter()
        .enumerate()
        .map(|(i, r)| wgpu::BindGroupEntry { binding: i as u32, resource: r.clone() })
        .collect();
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: None,
        layout: &pipeline.get_bind_group_layout(0),
        entries: &entries,
    })
}

fn dispatch(
    encoder: &mut wgpu::CommandEncoder,
    pipeline: &wgpu::ComputePipeline,
    group: &wgpu::BindGroup,
    groups: [u32; 3],
) {
    let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor::default());
    pass.set_pipeline(pipeline);
    pass.set_bind_group(0, group, &[]);
    pass.dispatch_workgroups(groups[0], groups[1], groups[2]);
}

/// Submits `encoder` and waits for the GPU: the milliseconds that took.
fn submit_wait(gpu: &Gpu, encoder: wgpu::CommandEncoder, start: Instant) -> Result<f64, String> {
    gpu.queue.submit([encoder.finish()]);
    gpu.device
        .poll(wgpu::PollType::Wait { submission_index: None, timeout: None })
        .map_err(|e| format!("waiting for the GPU: {e}"))?;
    Ok(start.elapsed().as_secs_f64() * 1e3)
}

/// Copies `buffer` (`size` bytes) out after the GPU is done with it.
pub(crate) fn read_buffer(gpu: &Gpu, buffer: &wgpu::Buffer, size: u64) -> Result<Vec<u8>, String> {
    let staging = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("ibl readback"),
        size,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    encoder.copy_buffer_to_buffer(buffer, 0, &staging, 0, size);
    gpu.queue.submit([encoder.finish()]);
    let slice = staging.slice(..);
    slice.map_async(wgpu::MapMode::Read, |_| {});
    gpu.device
        .poll(wgpu::PollType::Wait { submission_index: None, timeout: None })
        .map_err(|e| format!("waiting for the GPU: {e}"))?;
    let data = slice.get_mapped_range().map_err(|e| format!("reading back: {e:?}"))?.to_vec();
    staging.unmap();
    Ok(data)
}

fn groups_for(size: u32) -> u32 {
    size.div_ceil(8)
}

impl Prefilter {
    /// Compiles the compute pipelines and makes the BRDF table.
    pub fn new(gpu: &Gpu) -> Result<Self, String> {
        let d = &gpu.device;
        let lut = brdf_lut(gpu)?;
        Ok(Self {
            cube: compute_pipeline(d, "ibl cube", include_str!("../../shaders/ibl_cube.wgsl")),
            downsample: compute_pipeline(d, "ibl downsample", include_str!("../../shaders/ibl_downsample.wgsl")),
            specular: compute_pipeline(d, "ibl specular", include_str!("../../shaders/ibl_specular.wgsl")),
            sh: compute_pipeline(d, "ibl sh", include_str!("../../shaders/ibl_sh.wgsl")),
            sampler: env_sampler(d),
            lut,
        })
    }

    /// Prefilters `env` into its maps; each stage is submitted and waited for on its own so
    /// its cost can be reported ([`EnvironmentMaps::times`]).
    pub fn build(&self, gpu: &Gpu, env: &Environment) -> Result<EnvironmentMaps, String> {
        env.validate()?;
        let max = gpu.device.limits().max_texture_dimension_2d;
        if env.width > max || env.height > max {
            return Err(format!(
                "{}: {}×{} is larger than this GPU's {max}-texel textures",
                env.name, env.width, env.height
            ));
        }
        let face = face_size(env.width);
        let chain = face.trailing_zeros() + 1;
        let mut times = StageTimes::default();
        let source = self.source_cube(gpu, env, face, chain, &mut times)?;
        let specular = self.specular_mips(gpu, &source, face, chain, &mut times)?;
        let sh = self.project_sh(gpu, &source, face, &mut times)?;
        let lut_texture = self.lut.0.clone();
        times.lut_ms = self.lut.1;
        Ok(EnvironmentMaps {
            specular: cube_view(&specular, 0, SPECULAR_MIPS, true),
            mip_count: SPECULAR_MIPS,
            brdf_lut: lut_texture.create_view(&Default::default()),
            sh,
            background: cube_view(&specular, 0, 1, true),
            sampler: self.sampler.clone(),
            face_size: face,
            name: env.name.clone(),
            times,
            specular_texture: specular,
            lut_texture,
        })
    }

    /// Uploads the equirect, resamples it into a cube and box-filters the whole mip chain.
    fn source_cube(
        &self,
        gpu: &Gpu,
        env: &Environment,
        face: u32,
        chain: u32,
        times: &mut StageTimes,
    ) -> Result<wgpu::Texture, String> {
        let start = Instant::now();
        let d = &gpu.device;
        let rgba: Vec<[f32; 4]> = env.pixels.iter().map(|p| [p[0], p[1], p[2], 1.0]).collect();
        let equirect = d.create_texture_with_data(
            &gpu.queue,
            &wgpu::TextureDescriptor {
                label: Some("equirect"),
                size: wgpu::Extent3d { width: env.width, height: env.height, depth_or_array_layers: 1 },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: wgpu::TextureFormat::Rgba32Float,
                usage: wgpu::TextureUsages::TEXTURE_BINDING,
                view_formats: &[],
            },
            wgpu::util::TextureDataOrder::LayerMajor,
            bytemuck::cast_slice(&rgba),
        );
        let source = cube_texture(d, "ibl source", face, chain, wgpu::TextureUsages::COPY_SRC);
        let mut encoder = d.create_command_encoder(&Default::default());
        let eq_view = equirect.create_view(&Default::default());
        let dst = cube_view(&source, 0, 1, false);
        let group = bind_group(
            d,
            &self.cube,
            &[wgpu::BindingResource::TextureView(&eq_view), wgpu::BindingResource::TextureView(&dst)],
        );
        dispatch(&mut encoder, &self.cube, &group, [groups_for(face), groups_for(face), 6]);
        for level in 1..chain {
            let src = cube_view(&source, level - 1, 1, false);
            let dst = cube_view(&source, level, 1, false);
            let group = bind_group(
                d,
                &self.downsample,
                &[wgpu::BindingResource::TextureView(&src), wgpu::BindingResource::TextureView(&dst)],
            );
            let size = face >> level;
            dispatch(&mut encoder, &self.downsample, &group, [groups_for(size), groups_for(size), 6]);
        }
        times.cube_ms = submit_wait(gpu, encoder, start)?;
        Ok(source)
    }

    /// Mip 0 copied from the source, mips 1.. GGX-prefiltered from the source chain.
    fn specular_mips(
        &self,
        gpu: &Gpu,
        source: &wgpu::Texture,
        face: u32,
        chain: u32,
        times: &mut StageTimes,
    ) -> Result<wgpu::Texture, String> {
        let start = Instant::now();
        let d = &gpu.device;
        let specular = cube_texture(
            d,
            "ibl specular",
            face,
            SPECULAR_MIPS,
            wgpu::TextureUsages::COPY_DST | wgpu::TextureUsages::COPY_SRC,
        );
        let mut encoder = d.create_command_encoder(&Default::default());
        encoder.copy_texture_to_texture(
            source.as_image_copy(),
            specular.as_image_copy(),
            wgpu::Extent3d { width: face, height: face, depth_or_array_layers: 6 },
        );
        let src = cube_view(source, 0, chain, true);
        let mut params = Vec::new();
        for mip in 1..SPECULAR_MIPS {
            let roughness = mip as f32 / (SPECULAR_MIPS - 1) as f32;
            let v = [roughness * roughness, SPECULAR_SAMPLES[mip as usize] as f32, face as f32, chain as f32];
            params.push(d.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("ibl specular params"),
                contents: bytemuck::cast_slice(&v),
                usage: wgpu::BufferUsages::UNIFORM,
            }));
        }
        for mip in 1..SPECULAR_MIPS {
            let dst = cube_view(&specular, mip, 1, false);
            let group = bind_group(
                d,
                &self.specular,
                &[
                    wgpu::BindingResource::TextureView(&src),
                    wgpu::BindingResource::Sampler(&self.sampler),
                    wgpu::BindingResource::TextureView(&dst),
                    params[mip as usize - 1].as_entire_binding(),
                ],
            );
            let size = (face >> mip).max(1);
            dispatch(&mut encoder, &self.specular, &group, [groups_for(size), groups_for(size), 6]);
        }
        times.specular_ms = submit_wait(gpu, encoder, start)?;
        Ok(specular)
    }

    /// The SH9 irradiance coefficients, read back.
    fn project_sh(
        &self,
        gpu: &Gpu,
        source: &wgpu::Texture,
        face: u32,
        times: &mut StageTimes,
    ) -> Result<[[f32; 4]; 9], String> {
        let start = Instant::now();
        let d = &gpu.device;
        let level = (face / SH_FACE.min(face)).trailing_zeros();
        let src = cube_view(source, level, 1, false);
        let out = d.create_buffer(&wgpu::BufferDescriptor {
            label: Some("ibl sh"),
            size: 9 * 16,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let group = bind_group(d, &self.sh, &[wgpu::BindingResource::TextureView(&src), out.as_entire_binding()]);
        let mut encoder = d.create_command_encoder(&Default::default());
        dispatch(&mut encoder, &self.sh, &group, [1, 1, 1]);
        gpu.queue.submit([encoder.finish()]);
        let bytes = read_buffer(gpu, &out, 9 * 16)?;
        let floats: &[f32] = bytemuck::cast_slice(&bytes);
        let mut sh = [[0.0; 4]; 9];
        for (k, c) in sh.iter_mut().enumerate() {
            c.copy_from_slice(&floats[k * 4..k * 4 + 4]);
        }
        times.sh_ms = start.elapsed().as_secs_f64() * 1e3;
        Ok(sh)
    }
}

/// The split-sum BRDF table, and the milliseconds it took (pipeline compile included).
fn brdf_lut(gpu: &Gpu) -> Result<(wgpu::Texture, f64), String> {
    let start = Instant::now();
    let d = &gpu.device;
    let pipeline = compute_pipeline(d, "ibl lut", include_str!("../../shaders/ibl_lut.wgsl"));
    let bytes = (LUT_SIZE * LUT_SIZE * 4) as u64;
    let out = d.create_buffer(&wgpu::BufferDescriptor {
        label: Some("ibl lut"),
        size: bytes,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let params = d.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("ibl lut params"),
        contents: bytemuck::cast_slice(&[LUT_SIZE, LUT_SAMPLES, 0, 0]),
        usage: wgpu::BufferUsages::UNIFORM,
    });
    let lut = d.create_texture(&wgpu::TextureDescriptor {
        label: Some("brdf lut"),
        size: wgpu::Extent3d { width: LUT_SIZE, height: LUT_SIZE, depth_or_array_layers: 1 },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rg16Float,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    let group = bind_group(d, &pipeline, &[out.as_entire_binding(), params.as_entire_binding()]);
    let mut encoder = d.create_command_encoder(&Default::default());
    dispatch(&mut encoder, &pipeline, &group, [groups_for(LUT_SIZE), groups_for(LUT_SIZE), 1]);
    encoder.copy_buffer_to_texture(
        wgpu::TexelCopyBufferInfo {
            buffer: &out,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(LUT_SIZE * 4),
                rows_per_image: Some(LUT_SIZE),
            },
        },
        lut.as_image_copy(),
        wgpu::Extent3d { width: LUT_SIZE, height: LUT_SIZE, depth_or_array_layers: 1 },
    );
    let ms = submit_wait(gpu, encoder, start)?;
    Ok((lut, ms))
}

/// What [`probe`] reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProbeMode {
    /// The specular cube at `world_to_env · dir`, lod = the query's w, × intensity.
    Specular = 0,
    /// The SH irradiance at `world_to_env · dir` (already /π), × intensity.
    Irradiance = 1,
    /// The BRDF table at uv = the query's xy: (r, g, 0).
    Lut = 2,
}

/// Reads the maps the way a shader does, one result per query (xyz = world direction,
/// w = lod): for tests and debugging pictures.
pub fn probe(
    gpu: &Gpu,
    maps: &EnvironmentMaps,
    view: EnvView,
    mode: ProbeMode,
    queries: &[[f32; 4]],
) -> Result<Vec<[f32; 4]>, String> {
    let d = &gpu.device;
    let pipeline = compute_pipeline(d, "ibl probe", include_str!("../../shaders/ibl_probe.wgsl"));
    let init = |label: &str, contents: &[u8], usage| {
        d.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some(label), contents, usage })
    };
    let uniform = init("env uniform", bytemuck::bytes_of(&EnvUniform::new(maps, view)), wgpu::BufferUsages::UNIFORM);
    let q = init("probe queries", bytemuck::cast_slice(queries), wgpu::BufferUsages::STORAGE);
    let mode_buf = init("probe mode", bytemuck::cast_slice(&[mode as u32, 0, 0, 0]), wgpu::BufferUsages::UNIFORM);
    let size = (queries.len() * 16) as u64;
    let results = d.create_buffer(&wgpu::BufferDescriptor {
        label: Some("probe results"),
        size,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let group = bind_group(
        d,
        &pipeline,
        &[
            wgpu::BindingResource::TextureView(&maps.specular),
            wgpu::BindingResource::Sampler(&maps.sampler),
            wgpu::BindingResource::TextureView(&maps.brdf_lut),
            uniform.as_entire_binding(),
            q.as_entire_binding(),
            results.as_entire_binding(),
            mode_buf.as_entire_binding(),
        ],
    );
    let mut encoder = d.create_command_encoder(&Default::default());
    dispatch(&mut encoder, &pipeline, &group, [(queries.len() as u32).div_ceil(64), 1, 1]);
    gpu.queue.submit([encoder.finish()]);
    let bytes = read_buffer(gpu, &results, size)?;
    Ok(bytemuck::cast_slice::<u8, [f32; 4]>(&bytes).to_vec())
}

/// How linear radiance becomes display values at the end of a shader (the pbr shader's
/// choice; the background follows it).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ToneMap {
    None,
    /// Khronos PBR Neutral (the default after #21).
    #[default]
    Neutral,
    /// three.js's ACES filmic fit.
    Aces,
}

/// The renderer's environment: the maps (None: no image-based light), how they are seen,
/// and whether they are drawn behind the model.
pub struct SceneEnv {
    pub maps: Option<EnvironmentMaps>,
    pub view: EnvView,
    /// Draw the unblurred environment behind the model (`--background env`).
    pub background: bool,
    /// Exposure in EV and tone map, applied to the background as the pbr shader applies them.
    pub exposure_ev: f32,
    pub tone_map: ToneMap,
    color_format: wgpu::TextureFormat,
    sample_count: u32,
    pass: Option<BackgroundPass>,
}

struct BackgroundPass {
    pipeline: wgpu::RenderPipeline,
    uniform: wgpu::Buffer,
    group: wgpu::BindGroup,
}

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct BackgroundUniform {
    inv_view_proj: [f32; 16],
    world_to_env: [[f32; 4]; 3],
    params: [f32; 4],
}

impl SceneEnv {
    /// No environment yet, for a renderer drawing `color_format` targets at `sample_count`.
    pub fn new(color_format: wgpu::TextureFormat, sample_count: u32) -> Self {
        Self {
            maps: None,
            view: EnvView::default(),
            background: false,
            exposure_ev: 0.0,
            tone_map: ToneMap::default(),
            color_format,
            sample_count,
            pass: None,
        }
    }

    /// Replaces the maps (None: no environment), rebuilding the background pass's bindings.
    pub fn set_maps(&mut self, gpu: &Gpu, maps: Option<EnvironmentMaps>) {
        self.pass = maps.as_ref().map(|m| self.background_pass(gpu, m));
        self.maps = maps;
    }

    fn background_pass(&self, gpu: &Gpu, maps: &EnvironmentMaps) -> BackgroundPass {
        let d = &gpu.device;
        let module = d.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("ibl background"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/ibl_background.wgsl").into()),
        });
        let pipeline = d.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("ibl background"),
            layout: None,
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: Some(wgpu::DepthStencilState {
                format: super::DEPTH_FORMAT,
                depth_write_enabled: Some(false),
                depth_compare: Some(wgpu::CompareFunction::Always),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: wgpu::MultisampleState { count: self.sample_count, ..Default::default() },
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(self.color_format.into())],
            }),
            multiview_mask: None,
            cache: None,
        });
        let uniform = d.create_buffer(&wgpu::BufferDescriptor {
            label: Some("ibl background uniform"),
            size: std::mem::size_of::<BackgroundUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let group = d.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("ibl background"),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&maps.background) },
                wgpu::BindGroupEntry { binding: 1, resource: wgpu::BindingResource::Sampler(&maps.sampler) },
                wgpu::BindGroupEntry { binding: 2, resource: uniform.as_entire_binding() },
            ],
        });
        BackgroundPass { pipeline, uniform, group }
    }

    /// This frame's camera (`view_proj`: world → clip) for the background's view rays.
    pub fn write_camera(&self, queue: &wgpu::Queue, view_proj: glam::Mat4) {
        let Some(pass) = &self.pass else { return };
        let env = EnvUniform::absent(self.view);
        let tone = match self.tone_map {
            ToneMap::None => 0.0,
            ToneMap::Neutral => 1.0,
            ToneMap::Aces => 2.0,
        };
        let u = BackgroundUniform {
            inv_view_proj: view_proj.inverse().to_cols_array(),
            world_to_env: env.world_to_env,
            params: [self.view.intensity, self.exposure_ev.exp2(), tone, 0.0],
        };
        queue.write_buffer(&pass.uniform, 0, bytemuck::bytes_of(&u));
    }

    /// Draws the background into the current viewport of `pass` when it is switched on.
    pub fn draw_background(&self, pass: &mut wgpu::RenderPass<'_>) {
        let Some(bg) = self.pass.as_ref().filter(|_| self.background) else { return };
        pass.set_pipeline(&bg.pipeline);
        pass.set_bind_group(0, &bg.group, &[]);
        pass.draw(0..3, 0..1);
    }

    /// The uniform of group(3) binding 3 for the pbr shader: the maps' SH and mip count
    /// with this view, or the absent state.
    pub fn uniform(&self) -> EnvUniform {
        match &self.maps {
            Some(m) => EnvUniform::new(m, self.view),
            None => EnvUniform::absent(self.view),
        }
    }
}
