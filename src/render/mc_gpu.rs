//! Marching cubes as wgpu compute passes (placeholder until the GPU path lands).

use crate::mc::bench::{McBenchOptions, McBenchReport};

/// `sinew bench metaballs --gpu`.
pub fn run_bench(_opts: &McBenchOptions) -> Result<McBenchReport, String> {
    Err("the GPU metaball path is not built yet".into())
}
