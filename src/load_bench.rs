//! `sinew bench load`: how long importing one file takes, split into the importer's stages
//! (read, parse, validate, buffers, extensions, decode, normals, images, scene).

use std::path::PathBuf;

use crate::scene::{self, ImportError, ImportOptions, ImportTimings};

/// What to measure.
#[derive(Clone, Debug)]
pub struct LoadBenchOptions {
    pub file: PathBuf,
    /// Timed imports (each reads the file again).
    pub runs: usize,
    pub import: ImportOptions,
}

/// Figures of one run of the benchmark. The stage times are those of the import whose total
/// is the median, so they sum to at most `total_ms`.
#[derive(Clone, Debug, serde::Serialize)]
pub struct LoadBenchReport {
    pub file: String,
    /// The model file's size in bytes (external buffers and images not counted).
    pub bytes: u64,
    pub runs: usize,
    pub vertices: usize,
    pub triangles: usize,
    pub warnings: usize,
    pub total_ms_min: f64,
    /// `bytes` over the median total, in 10^6 bytes per second.
    pub mb_per_s: f64,
    /// The median import's stages and total (`total_ms`), flattened into the JSON.
    #[serde(flatten)]
    pub median: ImportTimings,
}

impl LoadBenchReport {
    pub fn summary(&self) -> String {
        let t = self.median;
        let stages: Vec<String> = t.stages().iter().map(|(name, ms)| format!("{name} {ms:.2}")).collect();
        format!(
            "{} ({:.1} MB, {} vertices, {} triangles, {} warnings): import {:.2} ms (median of {}, min {:.2}), \
             {:.0} MB/s; stages (ms): {}",
            self.file,
            self.bytes as f64 / 1e6,
            self.vertices,
            self.triangles,
            self.warnings,
            t.total_ms,
            self.runs,
            self.total_ms_min,
            self.mb_per_s,
            stages.join(", ")
        )
    }
}

/// Imports `opts.file` `opts.runs` times; a refused file ends the benchmark with its error.
pub fn run_load_bench(opts: &LoadBenchOptions) -> Result<LoadBenchReport, ImportError> {
    let runs = opts.runs.max(1);
    let mut all: Vec<ImportTimings> = Vec::with_capacity(runs);
    let mut summary = None;
    for _ in 0..runs {
        let (scene, t) = scene::import_file_timed(&opts.file, opts.import)?;
        summary.get_or_insert_with(|| scene.summary());
        all.push(t);
    }
    let bytes = std::fs::metadata(&opts.file).map(|m| m.len()).unwrap_or(0);
    let total_ms_min = all.iter().map(|t| t.total_ms).fold(f64::INFINITY, f64::min);
    all.sort_by(|a, b| a.total_ms.total_cmp(&b.total_ms));
    let m = all[all.len() / 2];
    let s = summary.expect("at least one run");
    Ok(LoadBenchReport {
        file: opts.file.display().to_string(),
        bytes,
        runs,
        vertices: s.vertices,
        triangles: s.triangles,
        warnings: s.warnings.len(),
        total_ms_min,
        mb_per_s: if m.total_ms > 0.0 { bytes as f64 / 1e6 / (m.total_ms / 1e3) } else { 0.0 },
        median: m,
    })
}
