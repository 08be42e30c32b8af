//! `sinew bench springs`: the spring bones' cost for a crowd.

use sinew::spring::bench::{self, ColliderLayout, SpringBench};

use crate::cli::common::{Context, Exit, Outcome, fail};

/// Spring bones: ms per frame for CHARACTERS × JOINTS spring joints with COLLIDERS colliders
/// each, a frame at --fps (default 60, the viewer's rate) running the 1/120 s steps that fall in
/// it (two at 60, one at 120): the crowd path on 1 and 2 threads (each root's matrix made per
/// step), and the exact job on 1 (each pose composed).
#[derive(clap::Args, Debug)]
pub struct SpringsArgs {
    #[arg(long, default_value_t = 1000, value_parser = clap::value_parser!(u64).range(1..=100_000))]
    characters: u64,
    #[arg(long, default_value_t = 40, value_parser = clap::value_parser!(u64).range(1..=1000))]
    joints: u64,
    #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(u64).range(0..=100))]
    colliders: u64,
    /// Where the colliders sit: `body` (a column below the chains' roots) or `near` (about
    /// the roots, where no chain's bound rules one out: every joint tests every collider).
    #[arg(long = "collider-layout", default_value = "body", value_parser = ["body", "near"])]
    collider_layout: String,
    /// Timed frames (after as many warm-up frames).
    #[arg(long, default_value_t = 60)]
    frames: usize,
    /// Frames per second: a frame runs the 1/120 s steps that fall in it (60: two, 120: one).
    #[arg(long, default_value_t = 60.0)]
    fps: f64,
    /// Leave the exact job out (it takes most of the run; `exact_ms_1_thread` is null).
    #[arg(long = "no-exact")]
    no_exact: bool,
    #[arg(long)]
    json: bool,
}

pub fn run(args: SpringsArgs, _ctx: &Context) -> Outcome {
    if !(args.fps.is_finite() && args.fps > 0.0) {
        return Err(fail(Exit::Usage, format!("--fps {}: frames per second must be above 0", args.fps)));
    }
    let layout = if args.collider_layout == "near" { ColliderLayout::Near } else { ColliderLayout::Body };
    let r = bench::run(SpringBench {
        characters: args.characters as usize,
        joints: args.joints as usize,
        colliders: args.colliders as usize,
        layout,
        frames: args.frames,
        fps: args.fps,
        exact: !args.no_exact,
    })
    .map_err(|e| fail(Exit::Failed, e))?;
    let exact = r.exact_ms_1_thread.map_or(String::new(), |e| {
        format!("; exact job {e:.3} ms on 1 ({:.1}× the crowd's 1-thread time)", e / r.ms_1_thread)
    });
    let summary = format!(
        "{} characters × {} spring joints, {} colliders each ({} layout), {} FPS ({} steps of 1/120 s a frame): crowd path ({}) {:.3} ms per frame on 1 thread (fastest frame {:.3}), {:.3} ms on 2 (fastest {:.3}){exact}",
        r.characters,
        r.joints,
        r.colliders,
        args.collider_layout,
        r.fps,
        r.steps_per_frame,
        r.lanes,
        r.ms_1_thread,
        r.ms_1_thread_min,
        r.ms_2_threads,
        r.ms_2_threads_min,
    );
    super::print_report(args.json, &r, summary);
    Ok(())
}
