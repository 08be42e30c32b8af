//! `sinew bench springs`: the spring bones' cost for a crowd.

use crate::cli::common::{Context, Exit, Outcome, fail};

/// Spring bones: ms per frame for CHARACTERS × JOINTS spring joints with COLLIDERS colliders
/// each (one step of 1/120 s a frame): the crowd path on 1 and 2 threads (each root's matrix
/// made per frame), and the exact job on 1 (each pose composed).
#[derive(clap::Args, Debug)]
pub struct SpringsArgs {
    #[arg(long, default_value_t = 1000, value_parser = clap::value_parser!(u64).range(1..=100_000))]
    characters: u64,
    #[arg(long, default_value_t = 40, value_parser = clap::value_parser!(u64).range(1..=1000))]
    joints: u64,
    #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(u64).range(0..=100))]
    colliders: u64,
    /// Timed frames (after as many warm-up frames).
    #[arg(long, default_value_t = 60)]
    frames: usize,
    #[arg(long)]
    json: bool,
}

pub fn run(args: SpringsArgs, _ctx: &Context) -> Outcome {
    let r =
        sinew::spring::bench::run(args.characters as usize, args.joints as usize, args.colliders as usize, args.frames)
            .map_err(|e| fail(Exit::Failed, e))?;
    let summary = format!(
        "{} characters × {} spring joints, {} colliders each: crowd path ({}) {:.3} ms per frame on 1 thread, {:.3} ms on 2; exact job {:.3} ms on 1 ({:.1}× the crowd's 1-thread time)",
        r.characters,
        r.joints,
        r.colliders,
        r.lanes,
        r.ms_1_thread,
        r.ms_2_threads,
        r.exact_ms_1_thread,
        r.exact_ms_1_thread / r.ms_1_thread
    );
    super::print_report(args.json, &r, summary);
    Ok(())
}
