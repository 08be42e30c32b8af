//! `sinew bench metaballs`: the three.js benchmark scene (`../shared/peers/README.md`), timed
//! per frame as three.js's script times it (field, then polygonize), on the CPU with a chosen
//! number of threads, or on the GPU.

use std::time::Instant;

use super::ThreeBench;

#[derive(Clone, Debug)]
pub struct McBenchOptions {
    pub res: usize,
    pub blobs: usize,
    /// Timed frames (after frame 0, untimed, and 20 warm-up frames).
    pub frames: usize,
    pub threads: usize,
    /// Compute the field bit-identically to three.js (f64) instead of the f32 fast path
    /// (which gives the same mesh topology; see `field::three::Precision`).
    pub exact: bool,
}

/// What one configuration measured. Milliseconds per frame.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct McBenchReport {
    pub res: usize,
    pub blobs: usize,
    pub threads: usize,
    /// "cpu" or "gpu (adapter)".
    pub path: String,
    pub frames: usize,
    pub ms_median: f64,
    pub ms_p10: f64,
    pub ms_p90: f64,
    pub ms_field_median: f64,
    pub ms_polygonize_median: f64,
    pub triangles_t0: usize,
    pub vertices_t0: usize,
    /// Σ of every triangle corner's x + y + z at frame 0, as three.js's soup sums it.
    pub position_sum_t0: f64,
    pub cells_polygonized: usize,
    /// "exact" (three.js's f64 arithmetic) or "fast" (f32, exact near the iso value).
    pub field_precision: String,
}

impl McBenchReport {
    pub fn summary(&self) -> String {
        let how = if self.path == "cpu" {
            format!("cpu, {} thread{}", self.threads, if self.threads == 1 { "" } else { "s" })
        } else {
            self.path.clone()
        };
        format!(
            "metaballs res {} blobs {} ({how}, {} field): {:.3} ms/frame median (p10 {:.3}, p90 {:.3}); \
             field {:.3} ms, polygonize {:.3} ms; {} triangles, {} vertices at t=0 over {} cells; {} frames",
            self.res,
            self.blobs,
            self.field_precision,
            self.ms_median,
            self.ms_p10,
            self.ms_p90,
            self.ms_field_median,
            self.ms_polygonize_median,
            self.triangles_t0,
            self.vertices_t0,
            self.cells_polygonized,
            self.frames
        )
    }
}

/// Quantile `q` of `v` (sorted in place), by linear interpolation like the peers' scripts.
pub fn quantile(v: &mut [f64], q: f64) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    let at = q * (v.len() - 1) as f64;
    let (i, f) = (at.floor() as usize, at.fract());
    if i + 1 < v.len() { v[i] * (1.0 - f) + v[i + 1] * f } else { v[i] }
}

/// Σ x + y + z over every triangle corner.
pub fn position_sum(mesh: &super::Mesh) -> f64 {
    mesh.indices
        .iter()
        .map(|&i| {
            let p = mesh.vertices[i as usize].position;
            p[0] as f64 + p[1] as f64 + p[2] as f64
        })
        .sum()
}

/// Runs the CPU benchmark in a rayon pool of `threads` threads.
pub fn run_cpu(opts: &McBenchOptions) -> Result<McBenchReport, String> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.threads.max(1))
        .build()
        .map_err(|e| format!("cannot start {} threads: {e}", opts.threads))?;
    Ok(pool.install(|| {
        let mut b = ThreeBench::default();
        let (res, blobs) = (opts.res, opts.blobs);
        let precision = if opts.exact {
            super::field::three::Precision::Exact
        } else {
            super::field::three::Precision::Fast { iso: super::field::THREE_ISOLATION }
        };
        b.field(res, blobs, 0, precision);
        b.polygonize();
        let mut report = McBenchReport {
            res,
            blobs,
            threads: opts.threads.max(1),
            path: "cpu".into(),
            triangles_t0: b.mesh.triangle_count(),
            vertices_t0: b.mesh.vertices.len(),
            position_sum_t0: position_sum(&b.mesh),
            cells_polygonized: res.saturating_sub(3).pow(3),
            field_precision: if opts.exact { "exact" } else { "fast" }.into(),
            ..Default::default()
        };
        for f in 1..=20 {
            b.field(res, blobs, f, precision);
            b.polygonize();
        }
        let (mut total, mut field, mut poly) = (Vec::new(), Vec::new(), Vec::new());
        for f in 21..21 + opts.frames.max(1) {
            let t0 = Instant::now();
            b.field(res, blobs, f, precision);
            let t1 = Instant::now();
            b.polygonize();
            let t2 = Instant::now();
            field.push((t1 - t0).as_secs_f64() * 1e3);
            poly.push((t2 - t1).as_secs_f64() * 1e3);
            total.push((t2 - t0).as_secs_f64() * 1e3);
        }
        report.frames = total.len();
        report.ms_median = quantile(&mut total, 0.5);
        report.ms_p10 = quantile(&mut total, 0.1);
        report.ms_p90 = quantile(&mut total, 0.9);
        report.ms_field_median = quantile(&mut field, 0.5);
        report.ms_polygonize_median = quantile(&mut poly, 0.5);
        report
    }))
}
