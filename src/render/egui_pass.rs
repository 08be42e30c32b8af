//! Painting egui's output over a rendered frame: the window's panels and the headless labels
//! go through this one path.

use super::Gpu;

/// Uploads egui's texture changes and geometry and records a pass that draws `shapes` over
/// what `view` already holds. Returns command buffers to submit before `encoder`. Textures
/// egui frees must be freed by the caller after the frame is submitted. `timestamps` times
/// the pass on the GPU.
#[allow(clippy::too_many_arguments)]
pub fn paint(
    gpu: &Gpu,
    renderer: &mut egui_wgpu::Renderer,
    encoder: &mut wgpu::CommandEncoder,
    view: &wgpu::TextureView,
    size: (u32, u32),
    ctx: &egui::Context,
    output: (Vec<egui::epaint::ClippedShape>, &egui::TexturesDelta, f32),
    timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
) -> Vec<wgpu::CommandBuffer> {
    let (shapes, textures, pixels_per_point) = output;
    let prims = ctx.tessellate(shapes, pixels_per_point);
    let screen = egui_wgpu::ScreenDescriptor { size_in_pixels: [size.0, size.1], pixels_per_point };
    for (id, deltas) in &textures.set {
        for delta in deltas {
            renderer.update_texture(&gpu.device, &gpu.queue, *id, delta);
        }
    }
    let extra = renderer.update_buffers(&gpu.device, &gpu.queue, encoder, &prims, &screen);
    let mut pass = encoder
        .begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("egui pass"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations { load: wgpu::LoadOp::Load, store: wgpu::StoreOp::Store },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: timestamps,
            occlusion_query_set: None,
            multiview_mask: None,
        })
        .forget_lifetime();
    renderer.render(&mut pass, &prims, &screen);
    extra
}
