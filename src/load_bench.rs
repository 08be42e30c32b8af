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
    /// The median import.
    pub total_ms: f64,
    pub total_ms_min: f64,
    /// `bytes` over `total_ms`, in 10^6 bytes per second.
    pub mb_per_s: f64,
    pub read_ms: f64,
    pub parse_ms: f64,
    pub validate_ms: f64,
    pub buffers_ms: f64,
    pub extensions_ms: f64,
    pub decode_ms: f64,
    pub normals_ms: f64,
    pub images_ms: f64,
    pub scene_ms: f64,
}

impl LoadBenchReport {
    pub fn summary(&self) -> String {
        let t = self.timings();
        let stages: Vec<String> = t.stages().iter().map(|(name, ms)| format!("{name} {ms:.2}")).collect();
        format!(
            "{} ({:.1} MB, {} vertices, {} triangles, {} warnings): import {:.2} ms (median of {}, min {:.2}), \
             {:.0} MB/s; stages (ms): {}",
            self.file,
            self.bytes as f64 / 1e6,
            self.vertices,
            self.triangles,
            self.warnings,
            self.total_ms,
            self.runs,
            self.total_ms_min,
            self.mb_per_s,
            stages.join(", ")
        )
    }

    /// The stage split as [`ImportTimings`].
    pub fn timings(&self) -> ImportTimings {
        ImportTimings {
            read_ms: self.read_ms,
            parse_ms: self.parse_ms,
            validate_ms: self.validate_ms,
            buffers_ms: self.buffers_ms,
            extensions_ms: self.extensions_ms,
            decode_ms: self.decode_ms,
            normals_ms: self.normals_ms,
            images_ms: self.images_ms,
            scene_ms: self.scene_ms,
            total_ms: self.total_ms,
        }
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
        total_ms: m.total_ms,
        total_ms_min,
        mb_per_s: if m.total_ms > 0.0 { bytes as f64 / 1e6 / (m.total_ms / 1e3) } else { 0.0 },
        read_ms: m.read_ms,
        parse_ms: m.parse_ms,
        validate_ms: m.validate_ms,
        buffers_ms: m.buffers_ms,
        extensions_ms: m.extensions_ms,
        decode_ms: m.decode_ms,
        normals_ms: m.normals_ms,
        images_ms: m.images_ms,
        scene_ms: m.scene_ms,
    })
}
