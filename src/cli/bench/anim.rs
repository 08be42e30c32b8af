//! `sinew bench anim`: the CPU animation stages of many instances.

use std::path::PathBuf;

use sinew::anim::bench::{AnimBenchOptions, run_anim_bench};

use crate::cli::common::{self, Context, Exit, Outcome, fail};

/// Per frame: advance every instance by 1/60 s, sample, globals, joint palette.
#[derive(clap::Args, Debug)]
pub struct AnimArgs {
    /// Model to animate (default: Fox.glb from ../shared/samples, else the project's model).
    #[arg(long)]
    model: Option<PathBuf>,
    /// Clip name (default: the first clip).
    #[arg(long)]
    clip: Option<String>,
    #[arg(long, default_value_t = 1000)]
    instances: usize,
    #[arg(long, default_value_t = 1)]
    threads: usize,
    /// Timed frames.
    #[arg(long, default_value_t = 300)]
    frames: usize,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

/// Prints the report (pretty JSON with --json); a refused model or clip exits 1.
pub fn run(args: AnimArgs, _ctx: &Context) -> Outcome {
    let model = args.model.unwrap_or_else(|| common::sample_or_default("Fox.glb"));
    let opts = AnimBenchOptions {
        model,
        clip: args.clip,
        instances: args.instances,
        threads: args.threads,
        frames: args.frames,
    };
    let report = run_anim_bench(&opts).map_err(|e| fail(Exit::Refused, e))?;
    if args.json {
        println!("{}", report.to_json());
    } else {
        println!("{}", report.summary());
    }
    Ok(())
}
