//! `sinew bench ik [--cases FILE] [--json]`: the IK solvers on the peer's cases and a crowd.

use std::path::PathBuf;

use sinew::ik::bench::{self, BenchSettings};

use crate::cli::common::{Context, Exit, Outcome, fail};

/// IK solvers on three chains × 1 000 targets (the cases `../shared/peers/run.sh ik
/// --dump-cases FILE` writes, or the same ones generated here), and 1 000 characters × four
/// two-bone goals plus a look-at per frame on 1 and 2 threads.
#[derive(clap::Args, Debug)]
pub struct IkArgs {
    /// The peer's cases file (default: generate the same cases).
    #[arg(long)]
    cases: Option<PathBuf>,
    /// Generate the cases with this seed instead of the peer's (a second target set on the
    /// same three chains; not with --cases).
    #[arg(long, conflicts_with = "cases")]
    seed: Option<u32>,
    /// Print one JSON object: {"chains": [...], "crowd": {...}}.
    #[arg(long)]
    json: bool,
}

/// Prints the report; an unreadable cases file exits 1.
pub fn run(args: IkArgs, _ctx: &Context) -> Outcome {
    let cases = match (&args.cases, args.seed) {
        (Some(p), _) => Some(bench::read_cases(p).map_err(|e| fail(Exit::Refused, e))?),
        (None, Some(0)) => return Err(fail(Exit::Refused, "--seed 0: xorshift needs a non-zero seed".to_string())),
        (None, Some(seed)) => Some(bench::generate_cases_seeded(1000, seed)),
        (None, None) => None,
    };
    let report = bench::run(cases, &BenchSettings::default()).map_err(|e| fail(Exit::Failed, e))?;
    if args.json {
        println!("{}", report.to_json())
    } else {
        print!("{}", report.table())
    }
    Ok(())
}
