//! `sinew bench X`: benchmarks that print the figures the issues ask for, one file each.
//!
//! A new benchmark is a file here with its clap `Args` and `run`, and one variant of
//! [`BenchCommand`].

mod anim;
mod crowd;
mod ibl;
mod ik;
mod load;
mod metaballs;
mod skin;
mod springs;

use super::common::{Context, Outcome};

// The variants' help texts are the doc comments of their `Args` structs.
#[derive(clap::Subcommand, Debug)]
pub enum BenchCommand {
    Anim(anim::AnimArgs),
    Crowd(crowd::CrowdArgs),
    Ibl(ibl::IblArgs),
    Ik(ik::IkArgs),
    Metaballs(metaballs::MetaballsArgs),
    Load(load::LoadArgs),
    Skin(skin::SkinArgs),
    Springs(springs::SpringsArgs),
}

/// Runs the benchmark `command` names.
pub fn run(command: BenchCommand, ctx: &Context) -> Outcome {
    match command {
        BenchCommand::Anim(a) => anim::run(a, ctx),
        BenchCommand::Crowd(a) => crowd::run(a, ctx),
        BenchCommand::Ibl(a) => ibl::run(a, ctx),
        BenchCommand::Ik(a) => ik::run(a, ctx),
        BenchCommand::Metaballs(a) => metaballs::run(a, ctx),
        BenchCommand::Load(a) => load::run(a, ctx),
        BenchCommand::Skin(a) => skin::run(a, ctx),
        BenchCommand::Springs(a) => springs::run(a, ctx),
    }
}

/// A benchmark's result: one JSON object, or its one-line summary.
fn print_report(json: bool, report: &impl serde::Serialize, summary: String) {
    if json {
        println!("{}", serde_json::to_string(report).expect("report serializes"));
    } else {
        println!("{summary}");
    }
}
