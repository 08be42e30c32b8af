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
            // Optional extras where the adapter has them: wireframe (metaballs panel) and GPU
            // timestamps (benchmarks).
            required_features: adapter.features()
                & (wgpu::Features::POLYGON_MODE_LINE | wgpu::Features::TIMESTAMP_QUERY),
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

    /// The MSAA sample count to use for `format`: 4 when supported, else 1.
    pub fn sample_count(&self, format: wgpu::TextureFormat) -> u32 {
        let flags = self.adapter.get_texture_format_features(format).flags;
        let depth = self.adapter.get_texture_format_features(super::DEPTH_FORMAT).flags;
        if flags.sample_count_supported(4) && depth.sample_count_supported(4) { 4 } else { 1 }
    }
}
