//! The viewer's metaballs step: the surface is polygonized (on the CPU, or by the compute
//! passes) and uploaded only when its field changed, so a paused view costs nothing.

use glam::Mat4;

use crate::mc::slice::{self, Slice};
use crate::mc::{MetaballParams, Metaballs};
use crate::render::mc_gpu::GpuMarchingCubes;
use crate::render::{DrawItem, Gpu, Material, MeshId, Renderer, VertexFormat};
use crate::ui::MetaballPanel;

/// The metaballs surface between frames: the CPU polygonizer, the slice view, and what the
/// meshes on the GPU were last made from.
#[derive(Default)]
pub struct MetaballsRun {
    pub metaballs: Metaballs,
    pub slice: Slice,
    /// What the metaballs mesh on the GPU was made from (params, time, GPU path).
    last: Option<(MetaballParams, f32, bool)>,
    /// The height the slice view was last cut at.
    slice_at: Option<f32>,
}

/// The two meshes the surface is drawn from (rewritten by the CPU path, or written by the
/// compute passes), in one renderer's store.
pub struct MetaballMeshes {
    pub cpu: MeshId,
    pub gpu: MeshId,
    /// Made on first use of the GPU path.
    pub compute: Option<GpuMarchingCubes>,
}

impl MetaballMeshes {
    pub fn new(renderer: &mut Renderer) -> Self {
        let cpu = renderer.store.add_dynamic(VertexFormat::Plain);
        let gpu = renderer.store.add_dynamic(VertexFormat::Plain);
        Self { cpu, gpu, compute: None }
    }
}

impl MetaballsRun {
    /// The meshes are gone (a new renderer): polygonize and upload again next frame.
    pub fn invalidate(&mut self) {
        self.last = None;
    }

    /// Advances the blobs by `dt` (unless paused), rebuilds the surface and slice if their
    /// field changed, and returns the mesh to draw and whether the panel showed stale stats
    /// or slice this frame (then one more frame is due).
    pub fn step(
        &mut self,
        mb: &mut MetaballPanel,
        playing: bool,
        dt: f32,
        (gpu, renderer, meshes): (&Gpu, &mut Renderer, &mut MetaballMeshes),
    ) -> (MeshId, bool) {
        // Space pauses everything; the panel's checkbox pauses the blobs alone.
        if !mb.paused && playing {
            mb.time += dt.min(0.1);
        }
        let key = (mb.params.clone(), mb.time, mb.gpu);
        let changed = self.last.as_ref() != Some(&key);
        let slice_stale = mb.show_slice && (changed || self.slice_at != Some(mb.slice_at));
        let field = (changed || slice_stale).then(|| mb.params.field(mb.time));
        let mesh = if mb.gpu {
            if let Some(field) = field.as_ref().filter(|_| changed) {
                // The compute pipelines are made the first time the GPU path is chosen.
                let mc = meshes.compute.get_or_insert_with(|| GpuMarchingCubes::new(&gpu.device));
                mb.stats = mc.run_metaballs(gpu, field, mb.params.resolution);
                mb.stats_path = "gpu";
                // The compute path may have grown its buffers.
                renderer.store.set_indirect(meshes.gpu, mc.vertex_buffer(), mc.index_buffer(), mc.indirect_buffer());
            }
            meshes.gpu
        } else {
            if let Some(field) = field.as_ref().filter(|_| changed) {
                self.metaballs.update(field, mb.params.resolution);
                mb.stats = self.metaballs.stats;
                mb.stats_path = "cpu";
                let m = &self.metaballs.mesh;
                let (device, queue) = (&gpu.device, &gpu.queue);
                renderer.store.write(device, queue, meshes.cpu, bytemuck::cast_slice(&m.vertices), &m.indices);
            }
            meshes.cpu
        };
        self.last = Some(key);
        if let Some(field) = field.as_ref().filter(|_| slice_stale) {
            slice::slice_field(field, mb.params.resolution.min(96), mb.slice_at, &mut self.slice);
            self.slice_at = Some(mb.slice_at);
        } else if !mb.show_slice {
            // Hidden: cut it again when it is shown.
            self.slice_at = None;
        }
        (mesh, changed || slice_stale)
    }
}

/// The metaballs surface as one item, at `transform`, shaded as the panel says.
pub fn item(mesh: MeshId, transform: Mat4, mb: &MetaballPanel) -> DrawItem {
    DrawItem {
        mesh,
        transform,
        material: Material {
            base_color: crate::render::METABALL_COLOR,
            flat: mb.flat,
            wireframe: mb.wireframe,
            ..Material::default()
        },
        skin: None,
        instances: None,
        morph: None,
        dqs_map: None,
    }
}
