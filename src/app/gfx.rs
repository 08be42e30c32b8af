//! The window's GPU side: surface, renderer, egui painter; acquiring a frame, drawing the 3D
//! view and the panels into it, the `P` screenshot, presenting.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use winit::event_loop::ActiveEventLoop;
use winit::window::Window;

use crate::render::timing::{EGUI_PASS, FRAME_PASSES, GpuTimer, Stages};
use crate::render::{FrameItems, Gpu, Renderer, egui_pass, gpu};
use crate::viewer::metaballs::MetaballMeshes;
use crate::viewer::state::ViewerState;

use super::App;

/// Everything that exists only while a window does.
pub(super) struct Gfx {
    pub window: Arc<Window>,
    pub surface: wgpu::Surface<'static>,
    pub config: wgpu::SurfaceConfiguration,
    pub gpu: Gpu,
    pub renderer: Renderer,
    pub egui_state: egui_winit::State,
    pub egui_renderer: egui_wgpu::Renderer,
    /// The metaballs surface's meshes in the renderer's store.
    pub meshes: MetaballMeshes,
    /// GPU timestamps of the scene pass (0) and the egui pass (1), while frames are logged.
    pub gpu_timer: Option<GpuTimer>,
    /// The 3D view's own target, when the surface can be copied into.
    pub view_target: Option<ViewTarget>,
}

/// A colour texture the size of the 3D view: the scene pass (and its MSAA targets) cover only
/// the view, not the panels around it, and the result is copied into the surface. On a
/// software rasterizer clearing and resolving the panels' share of a 4× target cost more than
/// the copy. `SINEW_VIEW_IN_WINDOW=1` draws into the surface directly (to measure).
pub(super) struct ViewTarget {
    texture: wgpu::Texture,
    /// Through the renderer's (sRGB) format.
    view: wgpu::TextureView,
    size: (u32, u32),
}

/// What the egui pass paints this frame.
pub(super) struct EguiPaint<'a> {
    pub ctx: &'a egui::Context,
    pub output: egui::FullOutput,
}

impl App {
    pub(super) fn create_gfx(&mut self, event_loop: &ActiveEventLoop) -> Result<Gfx, String> {
        let title = format!("sinew — {}", self.shown.model.scene.name);
        let window = event_loop
            .create_window(
                Window::default_attributes()
                    .with_title(title)
                    .with_inner_size(winit::dpi::LogicalSize::new(1280.0, 800.0)),
            )
            .map_err(|e| format!("cannot create window: {e}"))?;
        // Keys work at once, without a click into the window first.
        window.focus_window();
        let window = Arc::new(window);
        let instance = gpu::instance();
        let surface = instance.create_surface(window.clone()).map_err(|e| format!("cannot create surface: {e}"))?;
        let gpu = Gpu::new(instance, Some(&surface)).map_err(|e| e.to_string())?;
        // A GPU validation error must not take the viewer down with the user's session; it is
        // logged (tests render headless, where the default handler still panics).
        gpu.device.on_uncaptured_error(Arc::new(|e| log::error!("GPU error: {e}")));
        let (config, scene_format) = surface_config(&surface, &gpu, window.inner_size());
        surface.configure(&gpu.device, &config);
        let panel = &mut self.state.panel;
        panel.msaa_options = gpu.sample_counts(config.format);
        if !panel.msaa_options.contains(&panel.msaa) {
            let n = gpu.sample_count_for(config.format, panel.msaa);
            eprintln!("sinew: {}x MSAA is not offered by {}; using {n}x", panel.msaa, gpu.adapter_name());
            panel.msaa = n;
        }
        let mut renderer = Renderer::with_msaa(&gpu, scene_format, panel.msaa);
        renderer.set_scene(&gpu, &self.shown.model.scene, &self.shown.model.bounds);
        let egui_state = egui_winit::State::new(
            self.egui_ctx.clone(),
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            None,
            Some(gpu.device.limits().max_texture_dimension_2d as usize),
        );
        let egui_renderer = egui_wgpu::Renderer::new(&gpu.device, config.format, egui_wgpu::RendererOptions::default());
        panel.adapter = gpu.adapter_name();
        let meshes = MetaballMeshes::new(&mut renderer);
        let gpu_timer = if self.log.frames { GpuTimer::new(&gpu, FRAME_PASSES) } else { None };
        self.state.mb_panel.gpu_available = true;
        self.state.mb_panel.wireframe_available = renderer.has_wireframe();
        self.state.camera.set_home(&self.shown.model.bounds, aspect(&config));
        eprintln!(
            "sinew: window open on {} ({}x{}, {}x MSAA, {:?}, surface {:?}, 3D view {:?}; MSAA offered: {:?})",
            gpu.adapter_name(),
            config.width,
            config.height,
            renderer.sample_count(),
            config.present_mode,
            config.format,
            renderer.color_format(),
            self.state.panel.msaa_options
        );
        let view_target = None;
        Ok(Gfx { window, surface, config, gpu, renderer, egui_state, egui_renderer, meshes, gpu_timer, view_target })
    }
}

/// The surface's configuration, and the format the 3D pass draws through.
fn surface_config(
    surface: &wgpu::Surface,
    gpu: &Gpu,
    size: winit::dpi::PhysicalSize<u32>,
) -> (wgpu::SurfaceConfiguration, wgpu::TextureFormat) {
    let caps = surface.get_capabilities(&gpu.adapter);
    // The 3D pass shades in linear space and writes through an sRGB view; egui paints in
    // gamma space, as it is designed to, straight into the plain (non-sRGB) surface. That also
    // spares a software rasterizer the sRGB decode and encode of every blended egui pixel,
    // which doubled the egui pass on lavapipe (see the README's frame-time table).
    let scene_format = caps.formats.iter().copied().find(|f| f.is_srgb()).unwrap_or(caps.formats[0]);
    let plain = scene_format.remove_srgb_suffix();
    // SINEW_SURFACE_SRGB=1 keeps the sRGB surface for egui too (to measure the difference).
    let srgb_surface = std::env::var_os("SINEW_SURFACE_SRGB").is_some();
    let (format, view_formats) = if plain != scene_format && caps.formats.contains(&plain) && !srgb_surface {
        (plain, vec![scene_format])
    } else {
        (scene_format, vec![])
    };
    let config = wgpu::SurfaceConfiguration {
        // COPY_SRC where offered, so `P` can read the 3D view back.
        // COPY_DST where offered, so the 3D view can be drawn in a target of its own size
        // and copied in (see `ViewTarget`).
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT
            | (caps.usages & (wgpu::TextureUsages::COPY_SRC | wgpu::TextureUsages::COPY_DST)),
        format,
        width: size.width.max(1),
        height: size.height.max(1),
        present_mode: wgpu::PresentMode::AutoVsync,
        desired_maximum_frame_latency: 2,
        alpha_mode: caps.alpha_modes[0],
        view_formats,
        color_space: Default::default(),
    };
    (config, scene_format)
}

pub(super) fn aspect(config: &wgpu::SurfaceConfiguration) -> f32 {
    config.width.max(1) as f32 / config.height.max(1) as f32
}

impl Gfx {
    /// The surface's next texture; None skips this frame (a timeout, or the surface was
    /// reconfigured or recreated).
    pub fn acquire(&mut self) -> Option<wgpu::SurfaceTexture> {
        match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(f) | wgpu::CurrentSurfaceTexture::Suboptimal(f) => Some(f),
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => None,
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Validation => {
                self.surface.configure(&self.gpu.device, &self.config);
                None
            }
            wgpu::CurrentSurfaceTexture::Lost => {
                // Recreate the surface for the same window.
                match self.gpu.instance.create_surface(self.window.clone()) {
                    Ok(s) => {
                        self.surface = s;
                        self.surface.configure(&self.gpu.device, &self.config);
                    }
                    Err(e) => log::error!("surface lost and cannot be recreated: {e}"),
                }
                None
            }
        }
    }

    /// Steps 5 and 6 of a frame: the renderer draws `items` into the 3D view, egui paints the
    /// panels around it, and the frame is presented. With `screenshot`, the 3D view is saved
    /// first; the note says where (or why not).
    pub fn draw_and_present(
        &mut self,
        frame: wgpu::SurfaceTexture,
        (items, state): (&FrameItems, &ViewerState),
        egui: EguiPaint,
        screenshot: bool,
        (stages, lap): (&mut Stages, &mut Instant),
    ) -> Option<String> {
        let size = (self.config.width, self.config.height);
        let [vx, vy, vw, vh] = state.view_rect.map(|v| v.round().max(0.0) as u32);
        let (vw, vh) = (vw.clamp(1, size.0 - vx.min(size.0 - 1)), vh.clamp(1, size.1 - vy.min(size.1 - 1)));
        // The 3D view in a target of its own size, copied into the surface, where the surface
        // can be copied into; else drawn into the surface's view rectangle.
        let own_target = frame.texture.usage().contains(wgpu::TextureUsages::COPY_DST)
            && std::env::var_os("SINEW_VIEW_IN_WINDOW").is_none();
        if own_target {
            self.ensure_view_target((vw, vh));
        }
        let target = self.view_target.as_ref().filter(|_| own_target);
        let input = match target {
            Some(_) => items.input(&state.camera, None, state.panel.skinning),
            None => items.input(&state.camera, Some(state.view_rect), state.panel.skinning),
        };
        self.renderer.set_look(state.panel.look);
        self.renderer.prepare(&self.gpu, &input, target.map_or(size, |t| t.size));
        stages.lap("upload", lap);
        let mut encoder =
            self.gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("window frame") });
        let timed = self.gpu_timer.as_mut().is_some_and(GpuTimer::begin);
        let timer = self.gpu_timer.as_ref().filter(|_| timed);
        let view = frame.texture.create_view(&wgpu::TextureViewDescriptor {
            format: Some(self.renderer.color_format()),
            ..Default::default()
        });
        self.renderer.render_timed(&mut encoder, target.map_or(&view, |t| &t.view), timer);
        if let Some(t) = target {
            copy_into(&mut encoder, &t.texture, &frame.texture, [vx, vy], (vw, vh));
        }
        stages.lap("encode_3d", lap);
        let ui_view = frame.texture.create_view(&wgpu::TextureViewDescriptor::default());
        let out = egui.output;
        let extra = egui_pass::paint(
            &self.gpu,
            &mut self.egui_renderer,
            &mut encoder,
            &ui_view,
            size,
            egui.ctx,
            (out.shapes, &out.textures_delta, out.pixels_per_point),
            timer.and_then(|t| t.writes(EGUI_PASS)),
        );
        if let Some(t) = timer {
            t.resolve(&mut encoder);
        }
        stages.lap("egui_paint", lap);
        self.gpu.queue.submit(extra.into_iter().chain([encoder.finish()]));
        if let Some(t) = self.gpu_timer.as_mut().filter(|_| timed) {
            t.after_submit();
        }
        stages.lap("submit", lap);
        let note =
            screenshot.then(|| match save_view(&self.gpu, &frame.texture, self.config.format, state.view_rect) {
                Ok(path) => format!("saved {}", path.display()),
                Err(e) => format!("screenshot failed: {e}"),
            });
        for id in &out.textures_delta.free {
            self.egui_renderer.free_texture(id);
        }
        self.window.pre_present_notify();
        self.gpu.queue.present(frame);
        stages.lap("present", lap);
        note
    }

    /// A view target of `size` (made again when the 3D view's size changed).
    fn ensure_view_target(&mut self, (vw, vh): (u32, u32)) {
        if self.view_target.as_ref().is_some_and(|t| t.size == (vw, vh)) {
            return;
        }
        let texture = self.gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("3D view"),
            size: wgpu::Extent3d { width: vw, height: vh, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: self.config.format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[self.renderer.color_format()],
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor {
            format: Some(self.renderer.color_format()),
            ..Default::default()
        });
        self.view_target = Some(ViewTarget { texture, view, size: (vw, vh) });
    }
}

/// Copies the 3D view's texture into the surface at `origin`.
fn copy_into(
    encoder: &mut wgpu::CommandEncoder,
    from: &wgpu::Texture,
    to: &wgpu::Texture,
    [x, y]: [u32; 2],
    (w, h): (u32, u32),
) {
    encoder.copy_texture_to_texture(
        wgpu::TexelCopyTextureInfo {
            texture: from,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyTextureInfo {
            texture: to,
            mip_level: 0,
            origin: wgpu::Origin3d { x, y, z: 0 },
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
    );
}

/// Copies the 3D view's rectangle of the frame just drawn into a PNG named by the local
/// date and time in the current folder.
fn save_view(
    gpu: &Gpu,
    texture: &wgpu::Texture,
    format: wgpu::TextureFormat,
    [x, y, w, h]: [f32; 4],
) -> Result<PathBuf, String> {
    if !texture.usage().contains(wgpu::TextureUsages::COPY_SRC) {
        return Err("this surface cannot be read back".into());
    }
    let (x, y, w, h) = (x as u32, y as u32, (w as u32).max(1), (h as u32).max(1));
    let encoder = gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("screenshot") });
    let mut img = crate::headless::read_texture_region(gpu, encoder, texture, [x, y], w, h);
    if matches!(format, wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb) {
        img.pixels_mut().for_each(|p| p.0.swap(0, 2));
    }
    img.pixels_mut().for_each(|p| p.0[3] = 255);
    let path = std::env::current_dir().map_err(|e| e.to_string())?.join(screenshot_name(std::time::SystemTime::now()));
    img.save(&path).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(path)
}

/// `sinew-YYYYMMDD-HHMMSS.png` in UTC (the civil date from days since 1970, Hinnant's method).
fn screenshot_name(t: std::time::SystemTime) -> String {
    let secs = t.duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_secs()) as i64;
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!("sinew-{y:04}{m:02}{d:02}-{:02}{:02}{:02}.png", rem / 3600, rem % 3600 / 60, rem % 60)
}

/// Applies the Environment section: opens its dialog when asked (and takes the answer),
/// prefilters a newly chosen environment (a bad file is shown in the section and the
/// previous one kept), and passes rotation, intensity and background on every frame (they
/// cost nothing). True when something changed that needs another frame.
pub(super) fn sync_environment(
    g: &mut Gfx,
    p: &mut crate::ui::env::EnvPanel,
    pick: &mut Option<std::sync::mpsc::Receiver<crate::file_dialog::Pick>>,
) -> bool {
    use crate::file_dialog::Pick;
    if std::mem::take(&mut p.open_requested) && pick.is_none() {
        *pick = Some(crate::file_dialog::pick_environment(None));
    }
    if let Some(answer) = pick.as_ref().and_then(|rx| rx.try_recv().ok()) {
        *pick = None;
        match answer {
            Pick::Chosen(path) => p.choice = path.display().to_string(),
            Pick::Cancelled => {}
            Pick::Unavailable(why) => {
                p.error = Some(format!("no file dialog here ({why}): type the path and press Load"))
            }
        }
    }
    let env = &mut g.renderer.env;
    env.view = crate::render::ibl::EnvView { rotate_deg: p.rotate_deg, intensity: p.intensity };
    env.background = p.background;
    if p.choice == p.applied {
        return pick.is_some();
    }
    let loaded = match p.choice.as_str() {
        "none" => Ok(None),
        s => crate::env::EnvSource::parse(s)
            .load()
            .and_then(|e| crate::render::ibl::EnvironmentMaps::build(&g.gpu, &e))
            .map(Some),
    };
    match loaded {
        Ok(maps) => {
            if let Some(m) = &maps {
                eprintln!(
                    "sinew: environment {} (cube {}², prefiltered in {:.0} ms)",
                    m.name,
                    m.face_size,
                    m.times.total_ms()
                );
            }
            g.renderer.env.set_maps(&g.gpu, maps);
            p.applied = p.choice.clone();
            p.error = None;
        }
        Err(e) => {
            eprintln!("sinew: {e}");
            p.error = Some(e);
            p.choice = p.applied.clone();
        }
    }
    true
}

#[cfg(test)]
mod tests {
    #[test]
    fn screenshot_names_carry_the_utc_date_and_time() {
        let t = std::time::UNIX_EPOCH + std::time::Duration::from_secs(1_765_670_400 + 3_723);
        assert_eq!(super::screenshot_name(t), "sinew-20251214-010203.png");
        assert_eq!(super::screenshot_name(std::time::UNIX_EPOCH), "sinew-19700101-000000.png");
    }
}
