//! Scalar fields for marching cubes: metaballs with three kernels, implicit primitives, and
//! CSG on implicit functions, plus their sampling onto a regular grid.
//!
//! Convention: an implicit function `f` is negative inside and positive outside (like a
//! signed distance), so CSG is union = min(a, b), intersection = max(a, b), subtraction
//! a − b = max(a, −b). Metaballs are `f(p) = τ − Σ kernel(p)`: inside where the blobs' sum
//! exceeds the threshold τ. A [`Grid`] stores the *density* `d = −f` and is polygonized at
//! iso value 0 (three.js's field is stored as is, at iso 80), so "inside" is always "above
//! the iso value".

use glam::Vec3;

/// The falloff of one blob.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize)]
pub enum Kernel {
    /// h·exp(−σ r²): smooth, infinite support (lecture-notes metaballs).
    #[default]
    Gauss,
    /// Wyvill, McPheeters & Wyvill's soft object (1986), h·(1 − 4/9 a⁶ + 17/9 a⁴ − 22/9 a²)
    /// with a = r/R, zero for r ≥ R: finite support, so empty space is skipped.
    Wyvill,
    /// three.js's MarchingCubes ball: max(0, s/(1e-6 + r²) − 12) with r in the unit cube
    /// (half the distance in our [−1, 1] space), threshold 80.
    Three,
}

impl Kernel {
    pub const ALL: [Kernel; 3] = [Kernel::Gauss, Kernel::Wyvill, Kernel::Three];

    pub fn label(self) -> &'static str {
        match self {
            Self::Gauss => "gauss",
            Self::Wyvill => "wyvill",
            Self::Three => "three",
        }
    }
}

/// three.js's `subtract` in `addBall`, and its default isolation.
pub const THREE_SUBTRACT: f32 = 12.0;
pub const THREE_ISOLATION: f32 = 80.0;

/// One blob: centre, strength `h` and size (σ for Gauss, the support radius R for Wyvill,
/// three.js's `strength` for Three).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Blob {
    pub center: Vec3,
    pub strength: f32,
    pub size: f32,
}

/// An implicit primitive; `value` is its signed distance (negative inside).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Primitive {
    Sphere {
        center: Vec3,
        radius: f32,
    },
    /// About the Y axis through `center`.
    Torus {
        center: Vec3,
        major: f32,
        minor: f32,
    },
    /// The half-space `n·p < offset` is inside.
    Plane {
        normal: Vec3,
        offset: f32,
    },
    Box {
        center: Vec3,
        half: Vec3,
    },
}

impl Primitive {
    pub fn value(&self, p: Vec3) -> f32 {
        match *self {
            Self::Sphere { center, radius } => (p - center).length() - radius,
            Self::Torus { center, major, minor } => {
                let q = p - center;
                let ring = (q.x * q.x + q.z * q.z).sqrt() - major;
                (ring * ring + q.y * q.y).sqrt() - minor
            }
            Self::Plane { normal, offset } => normal.dot(p) - offset,
            Self::Box { center, half } => {
                let q = (p - center).abs() - half;
                q.max(Vec3::ZERO).length() + q.x.max(q.y).max(q.z).min(0.0)
            }
        }
    }

    /// ∇value (unit length where the distance is exact).
    pub fn gradient(&self, p: Vec3) -> Vec3 {
        match *self {
            Self::Sphere { center, .. } => (p - center).normalize_or(Vec3::Y),
            Self::Torus { center, major, .. } => {
                let q = p - center;
                let radial = Vec3::new(q.x, 0.0, q.z).normalize_or(Vec3::X);
                (q - radial * major).normalize_or(Vec3::Y)
            }
            Self::Plane { normal, .. } => normal.normalize_or(Vec3::Y),
            Self::Box { center, half } => {
                let d = p - center;
                let q = d.abs() - half;
                let s = d.signum();
                if q.max_element() > 0.0 {
                    (q.max(Vec3::ZERO) * s).normalize_or(Vec3::Y)
                } else if q.x >= q.y && q.x >= q.z {
                    Vec3::new(s.x, 0.0, 0.0)
                } else if q.y >= q.z {
                    Vec3::new(0.0, s.y, 0.0)
                } else {
                    Vec3::new(0.0, 0.0, s.z)
                }
            }
        }
    }
}

/// How a primitive is combined with the blobs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize)]
pub enum CsgOp {
    #[default]
    Union,
    Intersect,
    /// Blobs minus the primitive.
    Subtract,
}

impl CsgOp {
    pub const ALL: [CsgOp; 3] = [CsgOp::Union, CsgOp::Intersect, CsgOp::Subtract];

    pub fn label(self) -> &'static str {
        match self {
            Self::Union => "union",
            Self::Intersect => "intersect",
            Self::Subtract => "subtract",
        }
    }

    /// The combined implicit value: min, max, max(a, −b).
    pub fn apply(self, a: f32, b: f32) -> f32 {
        match self {
            Self::Union => a.min(b),
            Self::Intersect => a.max(b),
            Self::Subtract => a.max(-b),
        }
    }

    /// Which operand decides the value, and with which sign its gradient enters.
    fn active(self, a: f32, b: f32) -> (bool, f32) {
        match self {
            Self::Union => (a <= b, 1.0),
            Self::Intersect => (a >= b, 1.0),
            Self::Subtract if a >= -b => (true, 1.0),
            Self::Subtract => (false, -1.0),
        }
    }
}

/// Metaballs, optionally combined with one primitive.
#[derive(Clone, Debug, PartialEq)]
pub struct MetaballField {
    pub kernel: Kernel,
    pub blobs: Vec<Blob>,
    /// τ: the blobs' sum at the surface.
    pub threshold: f32,
    pub csg: Option<(CsgOp, Primitive)>,
}

/// The Wyvill soft-object polynomial for a² = (r/R)² < 1.
fn wyvill(a2: f32) -> f32 {
    if a2 >= 1.0 {
        return 0.0;
    }
    let a4 = a2 * a2;
    1.0 - (4.0 / 9.0) * a4 * a2 + (17.0 / 9.0) * a4 - (22.0 / 9.0) * a2
}

/// d/d(a²) of [`wyvill`].
fn wyvill_slope(a2: f32) -> f32 {
    if a2 >= 1.0 {
        return 0.0;
    }
    -(12.0 / 9.0) * a2 * a2 + (34.0 / 9.0) * a2 - 22.0 / 9.0
}

impl MetaballField {
    /// Σ kernel(p) over the blobs.
    pub fn blob_sum(&self, p: Vec3) -> f32 {
        self.blobs.iter().map(|b| self.kernel_at(b, (p - b.center).length_squared())).sum()
    }

    fn kernel_at(&self, b: &Blob, r2: f32) -> f32 {
        match self.kernel {
            Kernel::Gauss => b.strength * (-b.size * r2).exp(),
            Kernel::Wyvill => b.strength * wyvill(r2 / (b.size * b.size)),
            Kernel::Three => (b.size / (1e-6 + 0.25 * r2) - THREE_SUBTRACT).max(0.0),
        }
    }

    /// The implicit value f(p): negative inside.
    pub fn value(&self, p: Vec3) -> f32 {
        let f = self.threshold - self.blob_sum(p);
        match self.csg {
            Some((op, prim)) => op.apply(f, prim.value(p)),
            None => f,
        }
    }

    /// ∇f(p), analytic: the outward normal direction.
    pub fn gradient(&self, p: Vec3) -> Vec3 {
        let blobs = || {
            let mut g = Vec3::ZERO;
            for b in &self.blobs {
                let d = p - b.center;
                let r2 = d.length_squared();
                // d(kernel)/d(r²) · d(r²)/dp, with d(r²)/dp = 2d; f = τ − Σ, so negate.
                let slope = match self.kernel {
                    Kernel::Gauss => -b.size * b.strength * (-b.size * r2).exp(),
                    Kernel::Wyvill => b.strength * wyvill_slope(r2 / (b.size * b.size)) / (b.size * b.size),
                    Kernel::Three => {
                        let q = 1e-6 + 0.25 * r2;
                        if b.size / q - THREE_SUBTRACT > 0.0 { -0.25 * b.size / (q * q) } else { 0.0 }
                    }
                };
                g -= d * (2.0 * slope);
            }
            g
        };
        match self.csg {
            Some((op, prim)) => {
                let (a, b) = (self.threshold - self.blob_sum(p), prim.value(p));
                match op.active(a, b) {
                    (true, _) => blobs(),
                    (false, sign) => prim.gradient(p) * sign,
                }
            }
            None => blobs(),
        }
    }

    /// How far from a blob's centre its kernel can still reach a sum of `tiny`; beyond that
    /// the blob is skipped. Exact (finite support) for Wyvill and Three.
    fn reach(&self, b: &Blob, tiny: f32) -> f32 {
        match self.kernel {
            Kernel::Gauss => ((b.strength.abs() / tiny).max(1.0).ln() / b.size.max(1e-6)).sqrt(),
            Kernel::Wyvill => b.size,
            Kernel::Three => 2.0 * (b.size / THREE_SUBTRACT).max(0.0).sqrt(),
        }
    }
}

/// Samples on a regular grid: `n` points per axis, value `[x + n·(y + n·z)]` at
/// `origin + step·(x, y, z)`.
#[derive(Clone, Debug, Default)]
pub struct Grid {
    pub n: usize,
    pub origin: Vec3,
    pub step: f32,
    pub values: Vec<f32>,
}

impl Grid {
    pub fn point(&self, x: usize, y: usize, z: usize) -> Vec3 {
        self.origin + Vec3::new(x as f32, y as f32, z as f32) * self.step
    }

    /// Resizes for `n`³ samples, keeping the allocation when it is large enough.
    pub fn resize(&mut self, n: usize) {
        self.n = n;
        self.values.resize(n * n * n, 0.0);
    }
}

/// The density of the sum's skip threshold: contributions below it are dropped (Gauss tails).
const GAUSS_TINY: f32 = 1e-7;

/// Samples `field` as density `d = −f` on `res`³ points spanning [−1, 1]³, plus one layer
/// of padding all round that is forced outside (d < 0), so the polygonized surface is closed
/// where blobs reach the edge of the grid. The grid has `res + 2` points per axis.
pub fn sample_closed(field: &MetaballField, res: usize, grid: &mut Grid) {
    sample_closed_with(field, res, grid, &mut SampleScratch::default());
}

/// Per-blob tables of [`sample_closed_with`], kept between frames so sampling allocates
/// nothing once they have grown.
#[derive(Default)]
pub struct SampleScratch {
    coords: Vec<f32>,
    reach: Vec<f32>,
    /// exp(−σ(u − c)²) along x, y and z for each Gauss blob: 3·n values a blob.
    gauss: Vec<f32>,
}

/// [`sample_closed`] with caller-owned scratch.
pub fn sample_closed_with(field: &MetaballField, res: usize, grid: &mut Grid, scratch: &mut SampleScratch) {
    let res = res.max(2);
    let n = res + 2;
    let step = 2.0 / (res - 1) as f32;
    grid.origin = Vec3::splat(-1.0 - step);
    grid.step = step;
    grid.resize(n);
    let SampleScratch { coords, reach, gauss } = scratch;
    coords.clear();
    coords.extend((0..n).map(|i| -1.0 - step + step * i as f32));
    let layer = n * n;
    let tiny = GAUSS_TINY * field.threshold.abs().max(1e-3);
    // Per-blob separable factors (Gauss) or boxes (finite support).
    reach.clear();
    reach.extend(field.blobs.iter().map(|b| field.reach(b, tiny)));
    gauss.clear();
    if field.kernel == Kernel::Gauss {
        for b in &field.blobs {
            for c in [b.center.x, b.center.y, b.center.z] {
                gauss.extend(coords.iter().map(|&u| (-b.size * (u - c) * (u - c)).exp()));
            }
        }
    }
    let (coords, reach, gauss) = (&*coords, &*reach, &*gauss);
    let range = |c: f32, r: f32| {
        let lo = ((c - r - coords[0]) / step).floor().max(0.0) as usize;
        let hi = (((c + r - coords[0]) / step).ceil() as isize + 1).clamp(0, n as isize) as usize;
        lo.min(n)..hi
    };
    super::for_each_layer(&mut grid.values, layer, |z, slab| {
        slab.fill(0.0);
        let pz = coords[z];
        for (bi, b) in field.blobs.iter().enumerate() {
            let r = reach[bi];
            if (pz - b.center.z).abs() > r {
                continue;
            }
            let (ys, xs) = (range(b.center.y, r), range(b.center.x, r));
            match field.kernel {
                Kernel::Gauss => {
                    let axis = |k: usize| &gauss[(3 * bi + k) * n..(3 * bi + k + 1) * n];
                    let (ex, ey, ez) = (axis(0), axis(1), axis(2));
                    let cz = b.strength * ez[z];
                    for y in ys {
                        let c = cz * ey[y];
                        if c.abs() < tiny {
                            continue;
                        }
                        let row = &mut slab[y * n..y * n + n];
                        for x in xs.clone() {
                            row[x] += c * ex[x];
                        }
                    }
                }
                _ => {
                    let dz2 = (pz - b.center.z) * (pz - b.center.z);
                    for y in ys {
                        let dy = coords[y] - b.center.y;
                        let dyz = dy * dy + dz2;
                        let row = &mut slab[y * n..y * n + n];
                        for x in xs.clone() {
                            let dx = coords[x] - b.center.x;
                            row[x] += field.kernel_at(b, dx * dx + dyz);
                        }
                    }
                }
            }
        }
        // Density −f = Σ − τ, then CSG with the primitive (density −prim).
        for y in 0..n {
            let row = &mut slab[y * n..y * n + n];
            for (x, v) in row.iter_mut().enumerate() {
                let mut f = field.threshold - *v;
                if let Some((op, prim)) = field.csg {
                    f = op.apply(f, prim.value(Vec3::new(coords[x], coords[y], pz)));
                }
                *v = -f;
            }
        }
        // The padding layer is outside.
        let border = |i: usize| i == 0 || i == n - 1;
        for y in 0..n {
            for x in 0..n {
                if border(x) || border(y) || border(z) {
                    let v = &mut slab[y * n + x];
                    *v = v.min(-1e-6);
                }
            }
        }
    });
}

/// three.js's benchmark scene, exactly as `../shared/peers/README.md` defines it.
pub mod three {

    /// Ball `i`'s Lissajous position at simulation time `t`, in the unit cube.
    pub fn ball_position(i: usize, t: f64) -> [f64; 3] {
        let i = i as f64;
        let (ax, ay, az) = (1.0 + 0.13 * i, 1.37 + 0.07 * i, 0.83 + 0.11 * i);
        [
            0.5 + 0.27 * (ax * t + 0.7 * i).sin(),
            0.42 + 0.35 * (ay * t + 1.9 * i + 0.5).sin(),
            0.5 + 0.27 * (az * t + 2.3 * i + 1.1).sin(),
        ]
    }

    /// The example's ball strength for `n` balls.
    pub fn strength(n: usize) -> f64 {
        1.2 / (((n as f64).sqrt() - 1.0) / 4.0 + 1.0)
    }

    /// Simulation time of frame `f` (the example's 0.5·dt at 60 fps).
    pub fn frame_time(f: usize) -> f64 {
        f as f64 / 120.0
    }

    /// How [`ThreeField::field`] computes.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub enum Precision {
        /// three.js's f64 arithmetic in its order, stored to f32: bit-identical values.
        Exact,
        /// f32 arithmetic (twice the lanes per division), then every sample within
        /// [`NEAR_ISO`] of `iso` is recomputed exactly. The f32 sum differs from the exact one
        /// by less than 5e-4 where the field is near 80 (each of ≤ 51 terms is ≤ 92 there, with
        /// a relative error of a few f32 ulps, plus one rounding per term), far inside
        /// NEAR_ISO, so every sample is on the same side of `iso` as in three.js and the mesh
        /// has the same cells, cases and triangles; vertex positions move by ~1e-7.
        Fast { iso: f32 },
    }

    /// Samples closer than this to the iso value are recomputed exactly in `Precision::Fast`.
    pub const NEAR_ISO: f32 = 0.01;

    use super::super::simd;

    /// Per-ball box and the squares of its x offsets, made once per frame.
    struct Ball {
        pos: [f64; 3],
        lo: [usize; 3],
        hi: [usize; 3],
        /// First x of `ax`: the box's rows are widened to whole SIMD vectors (shifted left
        /// where they would leave the grid), so a row has no scalar tail.
        row_start: usize,
        /// 1e-6 + fx² for x in row_start.., in three's evaluation order; [`PAD`] outside the
        /// box, where the ball then adds exactly +0.0 (a no-op on the field's values ≥ 0).
        ax: Vec<f64>,
        /// The same rounded to f32 (fast path).
        ax32: Vec<f32>,
    }

    /// `ax` outside a ball's box: s / (PAD + …) − sub < 0, so the ball adds nothing there.
    const PAD: f64 = 1e30;

    /// Rows are widened to a multiple of this many samples (one AVX2 vector of f32).
    const LANES: usize = 8;

    /// One sample as three.js computes it: each ball whose box holds it, in order, then the
    /// floor, in f64 with a store to f32 after each addition.
    #[allow(clippy::too_many_arguments)]
    fn exact_sample(balls: &[Ball], plane: &[f64], x: usize, y: usize, z: usize, size: f64, s: f64, sub: f64) -> f32 {
        let mut v = 0.0f32;
        for b in balls {
            let inside =
                (b.lo[0]..b.hi[0]).contains(&x) && (b.lo[1]..b.hi[1]).contains(&y) && (b.lo[2]..b.hi[2]).contains(&z);
            if !inside {
                continue;
            }
            let (fy, fz) = (y as f64 / size - b.pos[1], z as f64 / size - b.pos[2]);
            let val = s / (b.ax[x - b.row_start] + fy * fy + fz * fz) - sub;
            if val > 0.0 {
                v = (v as f64 + val) as f32;
            }
        }
        if let Some(&val) = plane.get(y)
            && val > 0.0
        {
            v = (v as f64 + val) as f32;
        }
        v
    }

    /// One frame's inputs to a z layer of the field.
    struct LayerJob<'a> {
        res: usize,
        size: f64,
        strength: f64,
        subtract: f64,
        /// strength / subtract: r² inside which a ball adds anything.
        threshold: f64,
        precision: Precision,
        balls: &'a [Ball],
        plane: &'a [f64],
        coord: &'a [f64],
    }

    impl LayerJob<'_> {
        /// Layer `z`, with the whole loop nest compiled for AVX2 when the CPU has it: one
        /// dispatch per layer, so the short rows of a small grid pay no call per row.
        fn run(&self, z: usize, slab: &mut [f32]) {
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU supports AVX2, checked just above.
                unsafe { self.run_avx2(z, slab) };
                return;
            }
            self.layer(z, slab)
        }

        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = "avx2")]
        fn run_avx2(&self, z: usize, slab: &mut [f32]) {
            self.layer(z, slab)
        }

        #[inline(always)]
        fn layer(&self, z: usize, slab: &mut [f32]) {
            let LayerJob { res, size, strength, subtract, threshold, precision, balls, plane, coord } = *self;
            slab.fill(0.0);
            for b in balls {
                if z < b.lo[2] || z >= b.hi[2] {
                    continue;
                }
                let fz = coord[z] - b.pos[2];
                let fz2 = fz * fz;
                for y in b.lo[1]..b.hi[1] {
                    let fy = coord[y] - b.pos[1];
                    let fy2 = fy * fy;
                    // A row farther from the centre than the ball's radius adds nothing: there
                    // fy² + fz² ≥ strength/subtract, so every val ≤ 0 (and 1e-6 more keeps it
                    // strictly below, far beyond rounding). Trimming rows further to the sphere
                    // was measured slower than adding the whole box row.
                    if threshold - fy2 - fz2 <= 0.0 {
                        continue;
                    }
                    let row = &mut slab[y * res + b.row_start..y * res + b.row_start + b.ax.len()];
                    match precision {
                        Precision::Exact => simd::add_ball_row(row, &b.ax, fy2, fz2, strength, subtract),
                        Precision::Fast { .. } => simd::add_ball_row_f32(
                            row,
                            &b.ax32,
                            fy2 as f32,
                            fz2 as f32,
                            strength as f32,
                            subtract as f32,
                        ),
                    }
                }
            }
            for (y, &val) in plane.iter().enumerate() {
                if val > 0.0 {
                    for v in &mut slab[y * res..y * res + res] {
                        *v = match precision {
                            Precision::Exact => (*v as f64 + val) as f32,
                            Precision::Fast { .. } => *v + val as f32,
                        };
                    }
                }
            }
            if let Precision::Fast { iso } = precision {
                for (c, chunk) in slab.chunks_mut(64).enumerate() {
                    // A branch-free count first (vectorized): most chunks have no sample
                    // near the iso value.
                    let near = chunk.iter().map(|&v| ((v - iso).abs() < NEAR_ISO) as u32).sum::<u32>();
                    if near == 0 {
                        continue;
                    }
                    for (k, v) in chunk.iter_mut().enumerate() {
                        if (*v - iso).abs() < NEAR_ISO {
                            let i = c * 64 + k;
                            *v = exact_sample(balls, plane, i % res, i / res, z, size, strength, subtract);
                        }
                    }
                }
            }
        }
    }

    /// Reusable scratch for [`ThreeField::field`].
    #[derive(Default)]
    pub struct ThreeField {
        balls: Vec<Ball>,
        coord: Vec<f64>,
        /// addPlaneY's value per y layer.
        plane: Vec<f64>,
    }

    impl ThreeField {
        /// `reset()`, `addBall` for each ball, then `addPlaneY(2, 12)` when `floor`: the same
        /// f64 arithmetic in the same order, stored into f32 as a Float32Array does, so the
        /// field is bit-identical to three.js's. Slabs of z run in parallel; every voxel still
        /// sees the balls in order.
        pub fn field(
            &mut self,
            res: usize,
            balls: &[[f64; 3]],
            strength: f64,
            floor: bool,
            precision: Precision,
            out: &mut Vec<f32>,
        ) {
            let size = res as f64;
            let subtract = super::THREE_SUBTRACT as f64;
            out.resize(res * res * res, 0.0);
            let radius = size * (strength / subtract).sqrt();
            self.balls.resize_with(balls.len(), || Ball {
                pos: [0.0; 3],
                lo: [0; 3],
                hi: [0; 3],
                row_start: 0,
                ax: Vec::new(),
                ax32: Vec::new(),
            });
            for (b, &pos) in self.balls.iter_mut().zip(balls) {
                b.pos = pos;
                for (k, &p) in pos.iter().enumerate() {
                    let c = p * size;
                    b.lo[k] = ((c - radius).floor().max(1.0)) as usize;
                    b.hi[k] = ((c + radius).floor().min(size - 1.0)).max(0.0) as usize;
                }
                let width = b.hi[0].saturating_sub(b.lo[0]);
                let padded = width.div_ceil(LANES) * LANES;
                let (start, len) = if width > 0 && padded <= res { (b.lo[0].min(res - padded), padded) } else { (b.lo[0], width) };
                b.row_start = start;
                b.ax.clear();
                b.ax.extend((start..start + len).map(|x| {
                    if !(b.lo[0]..b.hi[0]).contains(&x) {
                        return PAD;
                    }
                    let fx = x as f64 / size - pos[0];
                    0.000001 + fx * fx
                }));
                b.ax32.clear();
                b.ax32.extend(b.ax.iter().map(|&a| a as f32));
            }
            self.plane.clear();
            if floor {
                let dist = (size * (2.0f64 / 12.0).sqrt()).min(size);
                self.plane.extend((0..res).take_while(|&y| (y as f64) < dist).map(|y| {
                    let yd = y as f64 / size;
                    2.0 / (0.0001 + yd * yd) - 12.0
                }));
            }
            let layer = res * res;
            let balls = &self.balls;
            let threshold = strength / subtract;
            // i / res, as three divides (exact; a multiply by 1/res would round differently).
            self.coord.clear();
            self.coord.extend((0..res).map(|i| i as f64 / size));
            let coord = &self.coord;
            let job =
                LayerJob { res, size, strength, subtract, threshold, precision, balls, plane: &self.plane, coord };
            super::super::for_each_layer(out, layer, |z, slab| job.run(z, slab));
        }
    }
}
