//! `sinew bench load FILE`: import time split into the importer's stages; `--layouts DIR`
//! writes `gen-big`'s tentacle in every layout into DIR and times each.

use std::path::PathBuf;

use sinew::assets::{self, big::BigLayout};
use sinew::load_bench::{LoadBenchOptions, run_load_bench};

use crate::cli::common::{Context, Exit, Outcome, fail};

/// Import time of one file, split into the importer's stages (median of the runs), and MB/s.
#[derive(clap::Args, Debug)]
#[command(group(clap::ArgGroup::new("what").required(true).args(["file", "layouts"])))]
pub struct LoadArgs {
    file: Option<PathBuf>,
    /// Instead of FILE: write the `gen-big` tentacle in every layout (normals, no-normals,
    /// unindexed, many-prims, many-nodes, sparse) into DIR as big-LAYOUT.glb and time each.
    #[arg(long, value_name = "DIR")]
    layouts: Option<PathBuf>,
    /// Triangles of the `--layouts` files.
    #[arg(long, default_value_t = 1_000_000, requires = "layouts")]
    triangles: usize,
    /// Timed imports.
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u64).range(1..=1000))]
    runs: u64,
    /// Print one JSON object (keys in README.md); with `--layouts` one per line.
    #[arg(long)]
    json: bool,
}

/// Prints the report; a refused file exits 1, a file that cannot be written 3.
pub fn run(args: LoadArgs, ctx: &Context) -> Outcome {
    let files = match (&args.file, &args.layouts) {
        (Some(f), _) => vec![f.clone()],
        (None, Some(dir)) => write_layouts(dir, args.triangles)?,
        (None, None) => unreachable!("clap requires FILE or --layouts"),
    };
    for file in files {
        let opts = LoadBenchOptions { file: file.clone(), runs: args.runs as usize, import: ctx.import };
        let report = run_load_bench(&opts).map_err(|e| fail(Exit::Refused, format!("{}: {e}", file.display())))?;
        super::print_report(args.json, &report, report.summary());
    }
    Ok(())
}

/// `gen-big`'s files, one per layout, in `dir` (made if missing).
fn write_layouts(dir: &std::path::Path, triangles: usize) -> Outcome<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| fail(Exit::Failed, format!("{}: {e}", dir.display())))?;
    let segments = 500usize;
    let rings = (triangles / (2 * segments)).max(2);
    let mut out = Vec::new();
    for (name, layout) in BigLayout::ALL {
        let p = dir.join(format!("big-{name}.glb"));
        std::fs::write(&p, assets::tentacle_layout(rings, segments, layout))
            .map_err(|e| fail(Exit::Failed, format!("{}: {e}", p.display())))?;
        out.push(p);
    }
    Ok(out)
}
