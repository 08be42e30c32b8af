//! `sinew bench crowd`: a crowd's CPU frame, and its headless render drawn two ways.

use std::path::PathBuf;

use sinew::crowd::bench::{CrowdBenchOptions, run_crowd_bench};

use crate::cli::common::{self, Context, Exit, Outcome, fail};

/// A crowd: CPU ms per frame for sampling + palettes of every instance, and the frame
/// rendered headless in one instanced draw per primitive vs one draw per instance.
#[derive(clap::Args, Debug)]
pub struct CrowdArgs {
    /// Model (default: Fox.glb from ../shared/samples, else the project's model).
    #[arg(long)]
    model: Option<PathBuf>,
    /// Clip name (default: the first clip).
    #[arg(long)]
    clip: Option<String>,
    #[arg(long, default_value_t = 1000, value_parser = clap::value_parser!(u64).range(1..=1_000_000))]
    instances: u64,
    #[arg(long, default_value_t = 1)]
    threads: usize,
    /// Also time the CPU part with crossfades into the next clip active on half of the instances.
    #[arg(long)]
    blend: bool,
    /// Timed CPU frames.
    #[arg(long, default_value_t = 300)]
    frames: usize,
    /// Timed rendered frames (each way of drawing).
    #[arg(long, default_value_t = 20)]
    render_frames: usize,
    #[arg(long, default_value = "800x600", value_parser = common::parse_size)]
    size: (u32, u32),
    #[arg(long)]
    json: bool,
}

/// Prints the report; a failure (the model refused, no GPU) exits 1.
pub fn run(args: CrowdArgs, _ctx: &Context) -> Outcome {
    let model = args.model.unwrap_or_else(|| common::sample_or_default("Fox.glb"));
    let opts = CrowdBenchOptions {
        model,
        clip: args.clip,
        instances: args.instances as usize,
        threads: args.threads,
        blend: args.blend,
        frames: args.frames,
        render_frames: args.render_frames,
        width: args.size.0,
        height: args.size.1,
    };
    let report = run_crowd_bench(&opts).map_err(|e| fail(Exit::Refused, e))?;
    super::print_report(args.json, &report, report.summary());
    Ok(())
}
