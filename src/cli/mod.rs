//! The `sinew` command line: the top-level [`Cli`], and the [`Command`] each subcommand's file
//! answers.
//!
//! A module of the binary, not of the library: clap's types stay out of the library's API, and
//! tests drive the command line through the built program (`CARGO_BIN_EXE_sinew`).
//!
//! A subcommand is one file here holding its clap `Args` struct (whose doc comment is its
//! help text) and its `run(args, &Context) -> Outcome`, plus one variant of [`Command`] and
//! its line in [`run`]. What several subcommands share (the exit codes, opening a model, the
//! pose and camera flags, the value parsers) is in [`common`].

mod bench;
mod check;
mod common;
mod env;
mod export;
mod generate;
mod ik;
mod info;
mod metaballs;
mod motion;
mod plot;
mod render;
mod view;

use clap::{Parser, Subcommand};

pub use common::Exit;
use common::{Context, Outcome};

/// The whole command line: the viewer's flags (no subcommand), or a subcommand.
#[derive(Parser, Debug)]
#[command(name = "sinew", version, about = "A glTF animation viewer", args_conflicts_with_subcommands = true)]
pub struct Cli {
    #[command(flatten)]
    view: view::ViewArgs,
    #[command(subcommand)]
    command: Option<Command>,
}

// The variants' help texts are the doc comments of their `Args` structs.
#[derive(Subcommand, Debug)]
enum Command {
    Render(Box<render::RenderArgs>),
    Export(export::ExportArgs),
    /// Benchmarks that print the figures the issues ask for.
    #[command(subcommand)]
    Bench(bench::BenchCommand),
    Info(info::InfoArgs),
    /// Environments for image-based light (the generated studio as a .hdr).
    #[command(subcommand)]
    Env(env::EnvCommand),
    Check(check::CheckArgs),
    Metaballs(metaballs::MetaballsArgs),
    Plot(plot::PlotArgs),
    #[command(hide = true)]
    GenAssets(generate::GenAssetsArgs),
    #[command(hide = true)]
    GenBig(generate::GenBigArgs),
}

/// Runs what `cli` asks for. Every failure has been reported on stderr when this returns it.
pub fn run(cli: Cli) -> Outcome {
    let ctx = Context { import: sinew::scene::ImportOptions { allow_outside_files: cli.view.allow_outside_files } };
    let Some(command) = cli.command else {
        return view::run(cli.view, &ctx);
    };
    match command {
        Command::Render(a) => render::run(*a, &ctx),
        Command::Export(a) => export::run(a, &ctx),
        Command::Bench(c) => bench::run(c, &ctx),
        Command::Info(a) => info::run(a, &ctx),
        Command::Env(c) => env::run(c, &ctx),
        Command::Check(a) => check::run(a, &ctx),
        Command::Metaballs(a) => metaballs::run(a, &ctx),
        Command::Plot(a) => plot::run(a, &ctx),
        Command::GenAssets(a) => generate::run_assets(a, &ctx),
        Command::GenBig(a) => generate::run_big(a, &ctx),
    }
}

#[cfg(test)]
mod tests {
    use clap::CommandFactory;

    use super::*;

    /// clap's own consistency checks (ids that `requires`/groups name exist, no two flags
    /// share a name, …), which otherwise only run when a flag is parsed in a debug build.
    #[test]
    fn the_command_line_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn a_subcommand_reads_its_flags_and_the_global_one() {
        let cli = Cli::try_parse_from(["sinew", "render", "a.glb", "--out", "b.png", "--allow-outside-files"]).unwrap();
        assert!(cli.view.allow_outside_files);
        assert!(matches!(cli.command, Some(Command::Render(_))));
        let err = Cli::try_parse_from(["sinew", "render", "a.glb", "--out", "b.png", "--size", "9"]).unwrap_err();
        assert_eq!(err.kind(), clap::error::ErrorKind::ValueValidation);
    }
}
