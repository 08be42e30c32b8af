//! The mesh pipeline's bind group 3, "lighting": the environment (prefiltered specular cube,
//! BRDF lookup table, SH9 irradiance), the shadow map of the shadow-casting light, and the
//! punctual lights, in the layout `shaders/mesh.wgsl` declares (the fixed interface between
//! the `pbr`, `ibl` and `shadow` parts of #21). Until a provider hands real resources in,
//! each part has its real "absent" state: a black 1×1 cube, shadows disabled, zero lights.

use glam::{Mat3, Mat4, Vec3};
use wgpu::util::DeviceExt;

use super::Gpu;
use super::gpu::storage_entry;

/// A uniform buffer binding (the mesh module has its own; this one keeps the two apart).
fn uniform_entry(binding: u32, visibility: wgpu::ShaderStages) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

/// A punctual light (KHR_lights_punctual) in world space, as `lights` holds it.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct PunctualLight {
    /// xyz, w = type: 0 directional, 1 point, 2 spot.
    pub position: [f32; 4],
    /// xyz = the direction the light travels (the node's −Z), w = range (0 = infinite).
    pub direction: [f32; 4],
    /// rgb = colour × intensity (lux for directional, candela for point and spot).
    pub color: [f32; 4],
    /// x = cos(inner cone angle), y = cos(outer cone angle) (spot lights).
    pub cone: [f32; 4],
}

pub const LIGHT_DIRECTIONAL: f32 = 0.0;
pub const LIGHT_POINT: f32 = 1.0;
pub const LIGHT_SPOT: f32 = 2.0;

impl PunctualLight {
    /// A directional light travelling along `direction` with `rgb` illuminance (lux).
    pub fn directional(direction: Vec3, rgb: [f32; 3]) -> Self {
        let d = direction.normalize_or(Vec3::NEG_Y);
        Self {
            position: [0.0, 0.0, 0.0, LIGHT_DIRECTIONAL],
            direction: d.extend(0.0).to_array(),
            color: [rgb[0], rgb[1], rgb[2], 0.0],
            cone: [0.0; 4],
        }
    }
}

/// The environment as the shader reads it (the contract's `EnvUniform`).
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
pub struct EnvUniform {
    /// SH9 irradiance, already /π and convolved (rgb in xyz).
    pub sh: [[f32; 4]; 9],
    /// mat3x3 in WGSL's layout: three columns of vec4.
    pub world_to_env: [[f32; 4]; 3],
    /// x = intensity, y = specular mip count, z = 1 if an environment is present.
    pub params: [f32; 4],
}

/// The lights as the shader reads them (the contract's `LightsUniform`).
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
pub struct LightsUniform {
    pub shadow_view_proj: [f32; 16],
    /// x = 1 if enabled, y = depth bias, z = normal-offset bias (world units), w = 1/size.
    pub shadow: [f32; 4],
    /// x = number of lights, y = index of the shadow-casting light (or u32::MAX).
    pub counts: [u32; 4],
}

/// An environment's GPU resources as group 3 binds them (provided by the `ibl` work).
pub struct EnvironmentView<'a> {
    /// Cube, Rgba16Float, mip m prefiltered for roughness m / (mips − 1).
    pub specular: &'a wgpu::TextureView,
    pub mip_count: u32,
    /// Rg16Float, uv = (N·V, roughness).
    pub brdf_lut: &'a wgpu::TextureView,
    pub sh: [[f32; 4]; 9],
    /// World → environment rotation (`--env-rotate`).
    pub world_to_env: Mat3,
    pub intensity: f32,
}

/// A shadow map as group 3 binds it (provided by the `shadow` work).
pub struct ShadowView<'a> {
    pub view: &'a wgpu::TextureView,
    pub view_proj: Mat4,
    /// The light in [`LightingInputs::lights`] that casts it.
    pub light: u32,
    pub depth_bias: f32,
    pub normal_offset: f32,
    pub size: u32,
}

/// What group 3 is built from; None parts take their absent state.
pub struct LightingInputs<'a> {
    pub env: Option<EnvironmentView<'a>>,
    pub shadow: Option<ShadowView<'a>>,
    pub lights: &'a [PunctualLight],
    /// Diffuse SH9 irradiance used when there is no environment (zeros: none), so a file
    /// can be seen before an environment exists; the specular cube stays black then.
    pub ambient_sh: [[f32; 4]; 9],
}

/// SH9 of a sky/ground gradient (`sky` irradiance straight up, `ground` straight down,
/// linear in between: E(n) = mix(ground, sky, (n.y + 1) / 2)), as Lambert irradiance / π
/// in the contract's basis. Only l = 0 and the y term of l = 1 are needed: E is affine in n.y.
pub fn gradient_sh(sky: [f32; 3], ground: [f32; 3]) -> [[f32; 4]; 9] {
    // Y00 = 0.282095, Y1-1 = 0.488603·y: E = a + b·y with a = (sky+ground)/2, b = (sky−ground)/2.
    let mut sh = [[0.0; 4]; 9];
    for (c, (s, g)) in sky.iter().zip(ground).enumerate() {
        sh[0][c] = (s + g) * 0.5 / 0.282_095;
        sh[1][c] = (s - g) * 0.5 / 0.488_603;
    }
    sh
}

/// The group 3 layout and its absent resources.
pub struct Lighting {
    pub layout: wgpu::BindGroupLayout,
    black_cube: wgpu::TextureView,
    black_lut: wgpu::TextureView,
    no_shadow: wgpu::TextureView,
    env_sampler: wgpu::Sampler,
    shadow_sampler: wgpu::Sampler,
    env_buffer: wgpu::Buffer,
    info_buffer: wgpu::Buffer,
    lights_buffer: wgpu::Buffer,
    lights_capacity: usize,
    /// What the group binds now: the environment's cube and LUT (None: the absent ones) and
    /// the shadow map (None: the absent one), so a frame's lights can rebind it.
    env_views: Option<(wgpu::TextureView, wgpu::TextureView)>,
    shadow_view: Option<wgpu::TextureView>,
    /// Whether the last lights written have a shadow (the uniform's shadow.x), and a point
    /// or spot light.
    shadow_on: bool,
    positional_on: bool,
    pub group: wgpu::BindGroup,
}

fn texture_entry(
    binding: u32,
    dim: wgpu::TextureViewDimension,
    sample: wgpu::TextureSampleType,
) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Texture { sample_type: sample, view_dimension: dim, multisampled: false },
        count: None,
    }
}

fn sampler_entry(binding: u32, ty: wgpu::SamplerBindingType) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Sampler(ty),
        count: None,
    }
}

/// A 1×1 texture of `format` filled with zeros (`layers` 6 for a cube).
fn zero_texture(
    gpu: &Gpu,
    label: &str,
    format: wgpu::TextureFormat,
    layers: u32,
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d { width: 1, height: 1, depth_or_array_layers: layers },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage: usage | wgpu::TextureUsages::TEXTURE_BINDING,
        view_formats: &[],
    })
}

impl Lighting {
    pub fn layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {
        use wgpu::TextureSampleType as S;
        use wgpu::TextureViewDimension as D;
        let f = wgpu::ShaderStages::FRAGMENT;
        device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("lighting: environment, shadow map, punctual lights"),
            entries: &[
                texture_entry(0, D::Cube, S::Float { filterable: true }),
                sampler_entry(1, wgpu::SamplerBindingType::Filtering),
                texture_entry(2, D::D2, S::Float { filterable: true }),
                uniform_entry(3, f),
                texture_entry(4, D::D2, S::Depth),
                sampler_entry(5, wgpu::SamplerBindingType::Comparison),
                uniform_entry(6, f),
                storage_entry(7, f),
            ],
        })
    }

    /// The absent state (no environment, no shadow, no lights) in `layout` (the mesh
    /// pipeline's group 3 layout, from [`Lighting::layout`]).
    pub fn new(gpu: &Gpu, layout: wgpu::BindGroupLayout) -> Self {
        let device = &gpu.device;
        let copy = wgpu::TextureUsages::COPY_DST;
        // Fresh textures read as zeros: black radiance, a zero LUT.
        let cube = zero_texture(gpu, "absent environment", wgpu::TextureFormat::Rgba16Float, 6, copy);
        let black_cube = cube.create_view(&wgpu::TextureViewDescriptor {
            dimension: Some(wgpu::TextureViewDimension::Cube),
            ..Default::default()
        });
        gpu.queue.write_texture(
            cube.as_image_copy(),
            &[0u8; 8 * 6],
            wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(8), rows_per_image: Some(1) },
            wgpu::Extent3d { width: 1, height: 1, depth_or_array_layers: 6 },
        );
        let lut = zero_texture(gpu, "absent BRDF LUT", wgpu::TextureFormat::Rg16Float, 1, copy);
        gpu.queue.write_texture(
            lut.as_image_copy(),
            &[0u8; 4],
            wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(4), rows_per_image: Some(1) },
            wgpu::Extent3d { width: 1, height: 1, depth_or_array_layers: 1 },
        );
        let black_lut = lut.create_view(&Default::default());
        let shadow = zero_texture(
            gpu,
            "absent shadow map",
            wgpu::TextureFormat::Depth32Float,
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        let no_shadow = shadow.create_view(&Default::default());
        let env_sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("environment sampler"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            mipmap_filter: wgpu::MipmapFilterMode::Linear,
            ..Default::default()
        });
        let shadow_sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("shadow sampler"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            compare: Some(wgpu::CompareFunction::LessEqual),
            ..Default::default()
        });
        let init = |label, contents: &[u8], usage| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents,
                usage: usage | wgpu::BufferUsages::COPY_DST,
            })
        };
        let env_buffer =
            init("environment uniform", &[0u8; std::mem::size_of::<EnvUniform>()], wgpu::BufferUsages::UNIFORM);
        let info_buffer =
            init("lights uniform", &[0u8; std::mem::size_of::<LightsUniform>()], wgpu::BufferUsages::UNIFORM);
        let lights_buffer = init("punctual lights", &[0u8; 64], wgpu::BufferUsages::STORAGE);
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("lighting group (absent)"),
            layout: &layout,
            entries: &Self::entries(
                &black_cube,
                &env_sampler,
                &black_lut,
                &env_buffer,
                &no_shadow,
                &shadow_sampler,
                &info_buffer,
                &lights_buffer,
            ),
        });
        let mut out = Self {
            layout,
            black_cube,
            black_lut,
            no_shadow,
            env_sampler,
            shadow_sampler,
            env_buffer,
            info_buffer,
            lights_buffer,
            lights_capacity: 1,
            env_views: None,
            shadow_on: false,
            positional_on: false,
            shadow_view: None,
            group,
        };
        out.write_uniforms(gpu, &LightingInputs { env: None, shadow: None, lights: &[], ambient_sh: [[0.0; 4]; 9] });
        out
    }

    #[allow(clippy::too_many_arguments)]
    fn entries<'a>(
        cube: &'a wgpu::TextureView,
        env_sampler: &'a wgpu::Sampler,
        lut: &'a wgpu::TextureView,
        env: &'a wgpu::Buffer,
        shadow: &'a wgpu::TextureView,
        shadow_sampler: &'a wgpu::Sampler,
        info: &'a wgpu::Buffer,
        lights: &'a wgpu::Buffer,
    ) -> [wgpu::BindGroupEntry<'a>; 8] {
        use wgpu::BindingResource as R;
        let e = |binding, resource| wgpu::BindGroupEntry { binding, resource };
        [
            e(0, R::TextureView(cube)),
            e(1, R::Sampler(env_sampler)),
            e(2, R::TextureView(lut)),
            e(3, env.as_entire_binding()),
            e(4, R::TextureView(shadow)),
            e(5, R::Sampler(shadow_sampler)),
            e(6, info.as_entire_binding()),
            e(7, lights.as_entire_binding()),
        ]
    }

    /// Writes the uniforms and lights of `inputs`; returns whether the bind group must be
    /// rebuilt (the lights buffer grew).
    fn write_uniforms(&mut self, gpu: &Gpu, inputs: &LightingInputs) -> bool {
        let env = match &inputs.env {
            Some(e) => {
                let m = e.world_to_env;
                EnvUniform {
                    sh: e.sh,
                    world_to_env: [
                        m.x_axis.extend(0.0).to_array(),
                        m.y_axis.extend(0.0).to_array(),
                        m.z_axis.extend(0.0).to_array(),
                    ],
                    params: [e.intensity, e.mip_count as f32, 1.0, 0.0],
                }
            }
            None => EnvUniform {
                sh: inputs.ambient_sh,
                world_to_env: [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]],
                params: [1.0, 1.0, 0.0, 0.0],
            },
        };
        gpu.queue.write_buffer(&self.env_buffer, 0, bytemuck::bytes_of(&env));
        self.write_lights(gpu, inputs.shadow.as_ref(), inputs.lights)
    }

    /// Writes the shadow's uniform and the lights; returns whether the lights buffer grew.
    fn write_lights(&mut self, gpu: &Gpu, shadow: Option<&ShadowView>, lights: &[PunctualLight]) -> bool {
        let info = match shadow {
            Some(s) => LightsUniform {
                shadow_view_proj: s.view_proj.to_cols_array(),
                shadow: [1.0, s.depth_bias, s.normal_offset, 1.0 / s.size.max(1) as f32],
                counts: [lights.len() as u32, s.light, 0, 0],
            },
            None => LightsUniform {
                shadow_view_proj: Mat4::IDENTITY.to_cols_array(),
                shadow: [0.0; 4],
                counts: [lights.len() as u32, u32::MAX, 0, 0],
            },
        };
        gpu.queue.write_buffer(&self.info_buffer, 0, bytemuck::bytes_of(&info));
        self.shadow_on = shadow.is_some();
        self.positional_on = lights.iter().any(|l| l.position[3] != LIGHT_DIRECTIONAL);
        let mut grew = false;
        if lights.len() > self.lights_capacity {
            self.lights_capacity = lights.len().next_power_of_two();
            self.lights_buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("punctual lights"),
                size: (self.lights_capacity * std::mem::size_of::<PunctualLight>()) as u64,
                usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            grew = true;
        }
        if !lights.is_empty() {
            gpu.queue.write_buffer(&self.lights_buffer, 0, bytemuck::cast_slice(lights));
        }
        grew
    }

    /// Rebuilds group 3 from `inputs` (the parts that are None take their absent state).
    pub fn set(&mut self, gpu: &Gpu, inputs: &LightingInputs) {
        self.write_uniforms(gpu, inputs);
        self.env_views = inputs.env.as_ref().map(|e| (e.specular.clone(), e.brdf_lut.clone()));
        self.shadow_view = inputs.shadow.as_ref().map(|s| s.view.clone());
        self.rebind(gpu);
    }

    /// This frame's shadow and lights, the environment left as the last [`Lighting::set`]
    /// made it. The group is rebuilt only when the lights buffer grew or a shadow map is bound
    /// for the first time (the renderer's map is one texture for its whole life).
    pub fn set_frame(&mut self, gpu: &Gpu, shadow: Option<ShadowView>, lights: &[PunctualLight]) {
        let grew = self.write_lights(gpu, shadow.as_ref(), lights);
        let new_map = shadow.as_ref().is_some_and(|s| self.shadow_view.as_ref() != Some(s.view));
        if new_map {
            self.shadow_view = shadow.map(|s| s.view.clone());
        }
        if grew || new_map {
            self.rebind(gpu);
        }
    }

    /// What the group holds now, the frame-wide features of the mesh shader's variants.
    pub fn features(&self) -> LightingFeatures {
        LightingFeatures { ibl: self.env_views.is_some(), shadow: self.shadow_on, positional: self.positional_on }
    }

    fn rebind(&mut self, gpu: &Gpu) {
        let (cube, lut) = self.env_views.as_ref().map_or((&self.black_cube, &self.black_lut), |(c, l)| (c, l));
        let shadow = self.shadow_view.as_ref().unwrap_or(&self.no_shadow);
        let entries = Self::entries(
            cube,
            &self.env_sampler,
            lut,
            &self.env_buffer,
            shadow,
            &self.shadow_sampler,
            &self.info_buffer,
            &self.lights_buffer,
        );
        self.group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("lighting group"),
            layout: &self.layout,
            entries: &entries,
        });
    }
}

/// What the lighting group holds ([`Lighting::features`]).
#[derive(Clone, Copy, Debug)]
pub struct LightingFeatures {
    /// An environment (image-based light).
    pub ibl: bool,
    /// A shadow map in use.
    pub shadow: bool,
    /// A point or spot light among the lights.
    pub positional: bool,
}

#[cfg(test)]
mod tests {
    use super::gradient_sh;

    /// The gradient's SH9, evaluated with the contract's basis constants, gives back the sky
    /// straight up, the ground straight down and their mean at the horizon.
    #[test]
    fn gradient_sh_reproduces_the_gradient() {
        let sh = gradient_sh([0.4, 0.5, 0.6], [0.1, 0.1, 0.1]);
        let e = |y: f32| sh[0][1] * 0.282_095 + sh[1][1] * 0.488_603 * y;
        assert!((e(1.0) - 0.5).abs() < 1e-5 && (e(-1.0) - 0.1).abs() < 1e-5 && (e(0.0) - 0.3).abs() < 1e-5);
    }
}
