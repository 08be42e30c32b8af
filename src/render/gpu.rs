//! Instance, adapter and device setup, shared by the window and headless paths.

use std::fmt;

/// Why no GPU device could be made.
#[derive(Debug)]
pub struct GpuError(pub String);

impl fmt::Display for GpuError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for GpuError {}

/// A device and queue plus what the renderer needs to know about the adapter.
pub struct Gpu {
    pub instance: wgpu::Instance,
    pub adapter: wgpu::Adapter,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
}

/// An instance with the backends from `WGPU_BACKEND`, else the primary ones (Vulkan, Metal,
/// DX12): on Linux without a GPU that is Mesa's lavapipe.
pub fn instance() -> wgpu::Instance {
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
    if std::env::var_os("WGPU_BACKEND").is_none() {
        desc.backends = wgpu::Backends::PRIMARY;
    }
    wgpu::Instance::new(desc)
}

impl Gpu {
    /// A device for offscreen rendering.
    pub fn headless() -> Result<Self, GpuError> {
        Self::new(instance(), None)
    }

    /// A device that can present to `surface` (made from `instance`).
    pub fn new(instance: wgpu::Instance, surface: Option<&wgpu::Surface<'_>>) -> Result<Self, GpuError> {
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: surface,
            apply_limit_buckets: false,
        }))
        .map_err(|e| {
            GpuError(format!(
                "no GPU adapter found ({e}); on Debian/Ubuntu install Mesa's software Vulkan: apt-get install mesa-vulkan-drivers libvulkan1"
            ))
        })?;
        let downlevel = adapter.get_downlevel_capabilities();
        if !downlevel.flags.contains(wgpu::DownlevelFlags::VERTEX_STORAGE) {
            return Err(GpuError(format!(
                "adapter {} cannot read storage buffers in vertex shaders, which GPU skinning needs",
                adapter.get_info().name
            )));
        }
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("sinew device"),
            // Optional extras where the adapter has them: wireframe (metaballs panel), GPU
            // timestamps (benchmarks), and vertex stages that write storage (the skin cache).
            required_features: adapter.features()
                & (wgpu::Features::POLYGON_MODE_LINE
                    | wgpu::Features::TIMESTAMP_QUERY
                    | wgpu::Features::VERTEX_WRITABLE_STORAGE),
            required_limits: adapter.limits(),
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
            memory_hints: wgpu::MemoryHints::Performance,
            trace: wgpu::Trace::Off,
        }))
        .map_err(|e| GpuError(format!("cannot open the GPU device: {e}")))?;
        Ok(Self { instance, adapter, device, queue })
    }

    /// "name (backend)" for logs, the panel and test output.
    pub fn adapter_name(&self) -> String {
        let info = self.adapter.get_info();
        format!("{} ({:?})", info.name, info.backend)
    }

    /// The MSAA sample counts (1, 2, 4, 8, 16) the adapter supports for a `format` colour
    /// target together with the depth buffer, read from the adapter's format features rather
    /// than assumed; 1 is always in the list.
    pub fn sample_counts(&self, format: wgpu::TextureFormat) -> Vec<u32> {
        let flags = self.adapter.get_texture_format_features(format).flags;
        let depth = self.adapter.get_texture_format_features(super::DEPTH_FORMAT).flags;
        let mut counts = vec![1];
        counts.extend(
            [2, 4, 8, 16].into_iter().filter(|&n| flags.sample_count_supported(n) && depth.sample_count_supported(n)),
        );
        counts
    }

    /// The sample count to use for `format` when `wanted` is asked for: `wanted` where
    /// supported, else the largest supported count below it (1 at least).
    pub fn sample_count_for(&self, format: wgpu::TextureFormat, wanted: u32) -> u32 {
        self.sample_counts(format).into_iter().filter(|&n| n <= wanted.max(1)).max().unwrap_or(1)
    }

    /// The default MSAA sample count for `format`: 4 when supported, else the largest below.
    pub fn sample_count(&self, format: wgpu::TextureFormat) -> u32 {
        self.sample_count_for(format, DEFAULT_MSAA)
    }
}

/// The MSAA sample count used when nothing asks for another.
pub const DEFAULT_MSAA: u32 = 4;

/// Checks a `--msaa N` request against what the adapter offers for `format`: the count, or a
/// message that names the supported ones.
pub fn check_msaa(gpu: &Gpu, format: wgpu::TextureFormat, wanted: u32) -> Result<u32, String> {
    let counts = gpu.sample_counts(format);
    if counts.contains(&wanted) {
        Ok(wanted)
    } else {
        let list = counts.iter().map(u32::to_string).collect::<Vec<_>>().join(", ");
        Err(format!("--msaa {wanted}: {} supports {list}× MSAA for {format:?}", gpu.adapter_name()))
    }
}

/// The format egui paints labels in (a view of the sRGB offscreen texture).
pub const LABEL_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// A `size` colour target in [`OFFSCREEN_FORMAT`](super::OFFSCREEN_FORMAT) that can be read
/// back (and labelled by egui through a [`LABEL_FORMAT`] view), with its view: what headless
/// renders and the benchmarks draw into.
pub fn offscreen_target(gpu: &Gpu, label: &str, size: (u32, u32)) -> (wgpu::Texture, wgpu::TextureView) {
    let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d { width: size.0.max(1), height: size.1.max(1), depth_or_array_layers: 1 },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: super::OFFSCREEN_FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        // egui writes gamma-space colours; it draws the labels through a non-sRGB view.
        view_formats: &[LABEL_FORMAT],
    });
    let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
    (texture, view)
}

/// A read-only storage buffer binding.
pub fn storage_entry(binding: u32, visibility: wgpu::ShaderStages) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only: true },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

/// A read-write storage buffer binding of a compute pass.
pub fn storage_rw_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::COMPUTE,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only: false },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}
