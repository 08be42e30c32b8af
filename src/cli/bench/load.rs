//! `sinew bench load FILE`: import time split into the importer's stages.

use std::path::PathBuf;

use sinew::load_bench::{LoadBenchOptions, run_load_bench};

use crate::cli::common::{Context, Exit, Outcome, fail};

/// Import time of one file, split into the importer's stages (median of the runs), and MB/s.
#[derive(clap::Args, Debug)]
pub struct LoadArgs {
    file: PathBuf,
    /// Timed imports.
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u64).range(1..=1000))]
    runs: u64,
    /// Print one JSON object (keys in README.md).
    #[arg(long)]
    json: bool,
}

/// Prints the report; a refused file exits 1.
pub fn run(args: LoadArgs, ctx: &Context) -> Outcome {
    let opts = LoadBenchOptions { file: args.file.clone(), runs: args.runs as usize, import: ctx.import };
    let report = run_load_bench(&opts).map_err(|e| fail(Exit::Refused, format!("{}: {e}", args.file.display())))?;
    super::print_report(args.json, &report, report.summary());
    Ok(())
}
