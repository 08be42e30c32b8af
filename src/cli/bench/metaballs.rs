//! `sinew bench metaballs`: the three.js metaball benchmark scene, on the CPU or the GPU.

use sinew::mc::bench::McBenchOptions;

use crate::cli::common::{Context, Exit, Outcome, fail};

/// The three.js metaball benchmark scene: ms per frame (field + polygonize) and triangles.
#[derive(clap::Args, Debug)]
pub struct MetaballsArgs {
    /// Grid resolution (points per axis), as three.js's `resolution`.
    #[arg(long, default_value_t = 64, value_parser = clap::value_parser!(u32).range(4..=512))]
    res: u32,
    #[arg(long, default_value_t = 20, value_parser = clap::value_parser!(u32).range(1..=1000))]
    blobs: u32,
    /// Timed frames (after frame 0 and 20 warm-up frames).
    #[arg(long, default_value_t = 100)]
    frames: usize,
    /// CPU threads (1 = single-threaded, as the peers run).
    #[arg(long, default_value_t = 1)]
    threads: usize,
    /// Run the GPU compute path instead of the CPU one.
    #[arg(long)]
    gpu: bool,
    /// CPU field in three.js's exact f64 arithmetic (default: f32, exact near the surface).
    #[arg(long)]
    exact: bool,
    #[arg(long)]
    json: bool,
}

/// Prints the report; a failure (no GPU for --gpu) exits 3.
pub fn run(args: MetaballsArgs, _ctx: &Context) -> Outcome {
    let opts = McBenchOptions {
        res: args.res as usize,
        blobs: args.blobs as usize,
        frames: args.frames,
        threads: args.threads,
        exact: args.exact,
    };
    let report = if args.gpu { sinew::render::mc_gpu::run_bench(&opts) } else { sinew::mc::bench::run_cpu(&opts) }
        .map_err(|e| fail(Exit::Failed, e))?;
    super::print_report(args.json, &report, report.summary());
    Ok(())
}
