//! Marching-cubes metaballs: fields and CSG ([`field`]), the polygonizer ([`polygonize`]) and
//! its case table ([`tables`]), topology checks ([`topology`]), marching squares on a slice
//! ([`slice`]), and the animated scene the panel, the CLI and the benchmark share
//! ([`Metaballs`]). Plain data in, plain data out; no GPU here (see `render::mc_gpu`).

pub mod bench;
pub mod field;
pub mod polygonize;
mod simd;
pub mod slice;
pub mod tables;
pub mod topology;

use std::time::Instant;

use glam::Vec3;
use rayon::prelude::*;

pub use field::{Blob, CsgOp, Grid, Kernel, MetaballField, Primitive};
pub use polygonize::{Mesh, MeshVertex, Normals, Polygonizer, Region};

/// Runs `f(z, layer)` over the `layer`-sized chunks of `data`: in parallel when the pool has
/// threads and the grid is big enough to pay for them, in order otherwise (a small grid's
/// whole frame is tens of microseconds, less than waking a worker).
pub(crate) fn for_each_layer<T: Send>(data: &mut [T], layer: usize, f: impl Fn(usize, &mut [T]) + Sync + Send) {
    if layer == 0 {
        return;
    }
    if rayon::current_num_threads() <= 1 || data.len() < PARALLEL_MIN {
        data.chunks_mut(layer).enumerate().for_each(|(z, c)| f(z, c));
    } else {
        data.par_chunks_mut(layer).enumerate().with_min_len(4).for_each(|(z, c)| f(z, c));
    }
}

/// Layer loops (fields, classification) over grids with fewer values than this run on one
/// thread; measured here, 2 threads start paying off at about 40³.
pub(crate) const PARALLEL_MIN: usize = 40 * 40 * 40;

/// The polygonizer splits into slabs only from this many grid values (about 72³): below it the
/// stitching costs more than the second thread saves.
pub(crate) const SLABS_MIN: usize = 72 * 72 * 72;

/// A primitive combined with the blobs, as the panel and `--csg` name them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize)]
pub enum CsgPreset {
    #[default]
    None,
    SubtractTorus,
    UnionTorus,
    IntersectSphere,
    SubtractBox,
    SubtractPlane,
}

impl CsgPreset {
    pub const ALL: [CsgPreset; 6] = [
        Self::None,
        Self::SubtractTorus,
        Self::UnionTorus,
        Self::IntersectSphere,
        Self::SubtractBox,
        Self::SubtractPlane,
    ];

    /// The name `--csg` takes.
    pub fn label(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::SubtractTorus => "subtract-torus",
            Self::UnionTorus => "union-torus",
            Self::IntersectSphere => "intersect-sphere",
            Self::SubtractBox => "subtract-box",
            Self::SubtractPlane => "subtract-plane",
        }
    }

    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.label() == s)
    }

    /// The operation and primitive (in the [−1, 1]³ metaball space).
    pub fn csg(self) -> Option<(CsgOp, Primitive)> {
        let torus = Primitive::Torus { center: Vec3::new(0.0, -0.1, 0.0), major: 0.45, minor: 0.16 };
        Some(match self {
            Self::None => return None,
            Self::SubtractTorus => (CsgOp::Subtract, torus),
            Self::UnionTorus => (CsgOp::Union, torus),
            Self::IntersectSphere => (CsgOp::Intersect, Primitive::Sphere { center: Vec3::ZERO, radius: 0.62 }),
            Self::SubtractBox => {
                (CsgOp::Subtract, Primitive::Box { center: Vec3::new(0.35, 0.0, 0.35), half: Vec3::splat(0.3) })
            }
            Self::SubtractPlane => (CsgOp::Subtract, Primitive::Plane { normal: Vec3::Y, offset: 0.1 }),
        })
    }
}

/// Everything the Metaballs panel and `sinew metaballs` set.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct MetaballParams {
    /// 1–64.
    pub blobs: usize,
    /// Grid points per axis over [−1, 1] (16–256).
    pub resolution: usize,
    pub kernel: Kernel,
    /// τ, in the kernel's units.
    pub threshold: f32,
    /// σ (Gauss), support radius R (Wyvill) or three.js's ball strength (Three).
    pub size: f32,
    /// h, each blob's peak (Gauss, Wyvill; Three ignores it).
    pub strength: f32,
    /// Animation speed (1 = the benchmark's pace: 1/120 of a unit per frame at 60 fps).
    pub speed: f32,
    pub csg: CsgPreset,
    /// Which family of Lissajous paths the blobs follow (0: the benchmark's).
    pub seed: u64,
}

impl Default for MetaballParams {
    fn default() -> Self {
        Self::for_kernel(Kernel::Gauss, 12, 64)
    }
}

impl MetaballParams {
    /// Defaults that give blobs of about a quarter of the domain for `kernel`.
    pub fn for_kernel(kernel: Kernel, blobs: usize, resolution: usize) -> Self {
        let (threshold, size, strength) = match kernel {
            Kernel::Gauss => (0.5, 14.0, 1.0),
            Kernel::Wyvill => (0.3, 0.42, 1.0),
            Kernel::Three => (field::THREE_ISOLATION, field::three::strength(blobs) as f32, 1.0),
        };
        Self {
            blobs: blobs.clamp(1, 64),
            resolution: resolution.clamp(16, 256),
            kernel,
            threshold,
            size,
            strength,
            speed: 1.0,
            csg: CsgPreset::None,
            seed: 0,
        }
    }

    /// The field at animation time `t` (seconds of the benchmark's simulation clock).
    pub fn field(&self, t: f32) -> MetaballField {
        let blobs = (0..self.blobs.clamp(1, 64))
            .map(|i| {
                let path = i + 64 * self.seed as usize % 1_000_000;
                let u = field::three::ball_position(path, t as f64 * self.speed as f64);
                Blob {
                    center: Vec3::new(u[0] as f32, u[1] as f32, u[2] as f32) * 2.0 - Vec3::ONE,
                    strength: self.strength,
                    size: self.size,
                }
            })
            .collect();
        MetaballField { kernel: self.kernel, blobs, threshold: self.threshold, csg: self.csg.csg() }
    }
}

/// Figures of the last update, for the panel and the CLI.
#[derive(Clone, Copy, Debug, Default, serde::Serialize)]
pub struct McStats {
    pub triangles: usize,
    pub vertices: usize,
    pub field_ms: f32,
    pub polygonize_ms: f32,
}

/// The CPU path: field → closed grid → marching cubes → analytic normals, with every buffer
/// kept between frames.
#[derive(Default)]
pub struct Metaballs {
    pub grid: Grid,
    sampler: field::SampleScratch,
    polygonizer: Polygonizer,
    pub mesh: Mesh,
    pub stats: McStats,
}

impl Metaballs {
    /// Rebuilds the mesh of `field` (e.g. `params.field(t)`) sampled at `res` points per axis.
    pub fn update(&mut self, field: &MetaballField, res: usize) {
        let start = Instant::now();
        field::sample_closed_with(field, res, &mut self.grid, &mut self.sampler);
        let sampled = Instant::now();
        let region = Region::all(self.grid.n);
        self.polygonizer.run(&self.grid, 0.0, region, Normals::None, &mut self.mesh);
        analytic_normals(field, &self.grid, &mut self.mesh);
        self.stats = McStats {
            triangles: self.mesh.triangle_count(),
            vertices: self.mesh.vertices.len(),
            field_ms: (sampled - start).as_secs_f32() * 1e3,
            polygonize_ms: sampled.elapsed().as_secs_f32() * 1e3,
        };
    }
}

/// Normals from the field's analytic gradient (∇f points outwards). Vertices on the closing
/// caps at the grid's outer layer take the cap's outward axis.
pub fn analytic_normals(field: &MetaballField, grid: &Grid, mesh: &mut Mesh) {
    let lo = grid.origin + Vec3::splat(grid.step * 0.5);
    let hi = grid.origin + Vec3::splat(grid.step * (grid.n as f32 - 1.5));
    mesh.vertices.par_iter_mut().for_each(|v| {
        let p = Vec3::from(v.position);
        let cap = Vec3::select(p.cmplt(lo), -Vec3::ONE, Vec3::ZERO) + Vec3::select(p.cmpgt(hi), Vec3::ONE, Vec3::ZERO);
        let n = if cap != Vec3::ZERO { cap } else { field.gradient(p) };
        v.normal = n.normalize_or(Vec3::Y).to_array();
    });
}

/// One frame of the three.js benchmark scene (`../shared/peers/README.md`), for
/// `sinew bench metaballs`: the exact field, then marching cubes over three's cells.
#[derive(Default)]
pub struct ThreeBench {
    field: field::three::ThreeField,
    balls: Vec<[f64; 3]>,
    pub grid: Grid,
    polygonizer: Polygonizer,
    pub mesh: Mesh,
}

impl ThreeBench {
    /// The field of frame `frame` (with the floor plane), in mesh space [−1, 1).
    pub fn field(&mut self, res: usize, blobs: usize, frame: usize, precision: field::three::Precision) {
        let t = field::three::frame_time(frame);
        self.balls.clear();
        self.balls.extend((0..blobs).map(|i| field::three::ball_position(i, t)));
        self.field.field(res, &self.balls, field::three::strength(blobs), true, precision, &mut self.grid.values);
        self.grid.n = res;
        self.grid.origin = Vec3::splat(-1.0);
        self.grid.step = 2.0 / res as f32;
    }

    /// Marching cubes over three's cells `[1, res−3]³`, normals by central differences left
    /// unnormalized, as three.js leaves them (the shader normalizes).
    pub fn polygonize(&mut self) {
        let region = Region::three(self.grid.n);
        self.polygonizer.run(&self.grid, field::THREE_ISOLATION, region, Normals::GridUnnormalized, &mut self.mesh);
    }
}

#[cfg(test)]
mod tests {
    use super::topology::{Topology, check};
    use super::*;

    /// Samples `field` closed at `res` and polygonizes it with analytic normals.
    fn mesh_of(field: &MetaballField, res: usize) -> (Mesh, Grid) {
        let mut grid = Grid::default();
        field::sample_closed(field, res, &mut grid);
        let mut mesh = Mesh::default();
        Polygonizer::new().run(&grid, 0.0, Region::all(grid.n), Normals::None, &mut mesh);
        analytic_normals(field, &grid, &mut mesh);
        (mesh, grid)
    }

    fn topo(mesh: &Mesh, grid: &Grid) -> Topology {
        check(mesh, topology::DEGENERATE_AREA * grid.step * grid.step)
    }

    fn gauss(blobs: &[Vec3], sigma: f32) -> MetaballField {
        MetaballField {
            kernel: Kernel::Gauss,
            blobs: blobs.iter().map(|&c| Blob { center: c, strength: 1.0, size: sigma }).collect(),
            threshold: 0.5,
            csg: None,
        }
    }

    #[test]
    fn one_blob_is_a_closed_sphere_at_the_analytic_radius() {
        let c = Vec3::new(0.05, -0.03, 0.02);
        let field = gauss(&[c], 12.0);
        // h·exp(−σ r²) = τ  ⇒  r = √(ln(h/τ)/σ).
        let radius = (2.0f32.ln() / 12.0).sqrt();
        for res in [16, 33, 64] {
            let (mesh, grid) = mesh_of(&field, res);
            let t = topo(&mesh, &grid);
            assert!(t.watertight(), "res {res}: {t:?}");
            assert_eq!((t.euler, t.components, t.degenerate), (2, 1, 0), "res {res}: {t:?}");
            for v in &mesh.vertices {
                let p = Vec3::from(v.position) - c;
                assert!(
                    (p.length() - radius).abs() < 0.5 * grid.step,
                    "res {res}: vertex at {} vs {radius}",
                    p.length()
                );
                assert!(Vec3::from(v.normal).dot(p.normalize()) > 0.99, "res {res}: normal not outward");
            }
            // Triangles wound outwards too: the face normal agrees with the position.
            for t in mesh.indices.chunks_exact(3) {
                let [a, b, d] = [t[0], t[1], t[2]].map(|i| Vec3::from(mesh.vertices[i as usize].position));
                assert!((b - a).cross(d - a).dot((a + b + d) / 3.0 - c) > 0.0, "res {res}: inward triangle");
            }
        }
    }

    #[test]
    fn two_blobs_are_two_spheres_apart_and_one_surface_together() {
        let apart = gauss(&[Vec3::new(-0.5, 0.0, 0.0), Vec3::new(0.5, 0.0, 0.0)], 14.0);
        let (mesh, grid) = mesh_of(&apart, 48);
        let t = topo(&mesh, &grid);
        assert!(t.watertight(), "{t:?}");
        assert_eq!((t.components, t.euler), (2, 4), "two spheres: {t:?}");
        let merged = gauss(&[Vec3::new(-0.12, 0.0, 0.0), Vec3::new(0.12, 0.0, 0.0)], 14.0);
        let (mesh, grid) = mesh_of(&merged, 48);
        let t = topo(&mesh, &grid);
        assert!(t.watertight(), "{t:?}");
        assert_eq!((t.components, t.euler), (1, 2), "one genus-0 surface: {t:?}");
    }

    #[test]
    fn a_torus_has_euler_characteristic_zero_and_csg_stays_closed() {
        let torus = Primitive::Torus { center: Vec3::ZERO, major: 0.5, minor: 0.2 };
        let field =
            MetaballField { kernel: Kernel::Gauss, blobs: vec![], threshold: 0.5, csg: Some((CsgOp::Union, torus)) };
        let (mesh, grid) = mesh_of(&field, 48);
        let t = topo(&mesh, &grid);
        assert!(t.watertight(), "{t:?}");
        assert_eq!((t.components, t.euler, t.degenerate), (1, 0, 0), "torus: {t:?}");
        // Blobs minus a torus, and every other preset: closed and consistently oriented.
        for preset in CsgPreset::ALL {
            let params = MetaballParams { csg: preset, ..MetaballParams::for_kernel(Kernel::Gauss, 12, 40) };
            let (mesh, grid) = mesh_of(&params.field(0.7), 40);
            let t = topo(&mesh, &grid);
            assert!(t.watertight() && t.degenerate == 0, "{preset:?}: {t:?}");
            assert!(t.triangles > 100, "{preset:?}: {t:?}");
        }
    }

    #[test]
    fn blobs_cut_by_the_grid_are_closed_by_caps_on_its_faces() {
        // A blob centred on the +x face and one in a corner: both stick out of [−1, 1]³.
        let field = gauss(&[Vec3::new(1.0, 0.0, 0.0), Vec3::new(-1.0, -1.0, 1.0)], 6.0);
        let (mesh, grid) = mesh_of(&field, 32);
        let t = topo(&mesh, &grid);
        assert!(t.watertight(), "{t:?}");
        assert_eq!((t.components, t.euler), (2, 4), "{t:?}");
        let cap = mesh.vertices.iter().filter(|v| v.position[0] > 1.0).count();
        assert!(cap > 10, "the +x cap lies on the padding layer: {cap} vertices");
    }

    #[test]
    fn the_fast_three_field_gives_the_exact_fields_mesh() {
        use field::three::Precision;
        for (res, blobs) in [(28, 10), (28, 50), (64, 20), (97, 13)] {
            for frame in [0, 1, 37, 400] {
                let (mut exact, mut fast) = (ThreeBench::default(), ThreeBench::default());
                exact.field(res, blobs, frame, Precision::Exact);
                fast.field(res, blobs, frame, Precision::Fast { iso: field::THREE_ISOLATION });
                // Near the surface (values within a factor of 2 of the iso value) the f32 sum
                // stays well inside NEAR_ISO of the exact one, as `Precision::Fast` claims.
                let iso = field::THREE_ISOLATION;
                let worst = exact
                    .grid
                    .values
                    .iter()
                    .zip(&fast.grid.values)
                    .filter(|(a, _)| (iso * 0.5..iso * 2.0).contains(*a))
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f32::max);
                assert!(worst < field::three::NEAR_ISO * 0.1, "res {res} blobs {blobs} frame {frame}: {worst}");
                // Every sample on the same side of the iso value.
                let sides =
                    exact.grid.values.iter().zip(&fast.grid.values).filter(|(a, b)| (**a < iso) != (**b < iso)).count();
                assert_eq!(sides, 0, "res {res} blobs {blobs} frame {frame}: {sides} samples changed side");
                exact.polygonize();
                fast.polygonize();
                assert_eq!(exact.mesh.indices, fast.mesh.indices, "res {res} blobs {blobs} frame {frame}");
                let moved = exact
                    .mesh
                    .vertices
                    .iter()
                    .zip(&fast.mesh.vertices)
                    .map(|(a, b)| (Vec3::from(a.position) - Vec3::from(b.position)).length())
                    .fold(0.0, f32::max);
                assert!(
                    moved < 1e-4 * exact.grid.step,
                    "res {res}: vertices moved {moved} (field differs by ≤ {worst})"
                );
            }
        }
    }

    #[test]
    fn every_kernel_and_seed_gives_a_watertight_mesh_in_one_or_many_slabs() {
        let mut slab_runs = 0;
        for kernel in Kernel::ALL {
            for seed in 0..4 {
                for res in [16, 29, 80] {
                    let params =
                        MetaballParams { seed, ..MetaballParams::for_kernel(kernel, 3 + 5 * seed as usize, res) };
                    let field = params.field(seed as f32 * 1.7);
                    let mut grid = Grid::default();
                    field::sample_closed(&field, res, &mut grid);
                    let mut single = Mesh::default();
                    Polygonizer::new().run(&grid, 0.0, Region::all(grid.n), Normals::Grid, &mut single);
                    let t = topo(&single, &grid);
                    assert!(t.watertight() && t.degenerate == 0, "{kernel:?} seed {seed} res {res}: {t:?}");
                    // The same through 3 slabs stitched together: identical mesh.
                    let pool = rayon::ThreadPoolBuilder::new().num_threads(3).build().unwrap();
                    let mut multi = Mesh::default();
                    pool.install(|| {
                        // Only grids past the slab threshold take the slab path (res 80 here).
                        if grid.values.len() < SLABS_MIN {
                            return;
                        }
                        Polygonizer::new().run(&grid, 0.0, Region::all(grid.n), Normals::Grid, &mut multi);
                        assert_eq!(multi.vertices, single.vertices, "{kernel:?} seed {seed} res {res}");
                        assert_eq!(multi.indices, single.indices, "{kernel:?} seed {seed} res {res}");
                        slab_runs += 1;
                    });
                }
            }
        }
        assert_eq!(slab_runs, 12, "every res-80 field went through the slab path");
    }
}
