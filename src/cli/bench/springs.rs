//! `sinew bench springs`: the spring bones' cost for a crowd.

use crate::cli::common::{Context, Exit, Outcome, fail};

/// Spring bones: ms per frame for CHARACTERS × JOINTS spring joints with COLLIDERS colliders
/// each (one step of 1/120 s a frame, posing included), on 1 and 2 threads.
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
        "{} characters × {} spring joints, {} colliders each: {:.3} ms per frame on 1 thread, {:.3} ms on 2",
        r.characters, r.joints, r.colliders, r.ms_1_thread, r.ms_2_threads
    );
    super::print_report(args.json, &r, summary);
    Ok(())
}
