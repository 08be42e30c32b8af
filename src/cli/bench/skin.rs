//! `sinew bench skin`: LBS vs DQS frame time, rendered headless, and CPU skinning rates.

use std::path::PathBuf;

use sinew::frame_bench::{SkinBenchOptions, run_skin_bench};

use crate::cli::common::{self, Context, Exit, Outcome, fail};

/// Frame time of LBS vs DQS rendered headless (same adapter, one run), and CPU skinning rates.
#[derive(clap::Args, Debug)]
pub struct SkinArgs {
    /// Model (default: CesiumMan.glb from ../shared/samples, else the project's model).
    #[arg(long)]
    model: Option<PathBuf>,
    /// Draw the model this many times (e.g. 100 for the heavy case).
    #[arg(long, default_value_t = 1)]
    instances: u32,
    #[arg(long, default_value = "800x600", value_parser = common::parse_size)]
    size: (u32, u32),
    /// Timed frames per mode.
    #[arg(long, default_value_t = 60)]
    frames: usize,
    /// MSAA samples per pixel (1, 4, or 8 where the adapter has it).
    #[arg(long, default_value_t = 4, value_parser = common::parse_msaa)]
    msaa: u32,
    /// Also paint the viewer's panels with egui over each frame, as the window does, so the
    /// per-stage times compare with the window's.
    #[arg(long)]
    ui: bool,
    /// Also time frames with N onion-skin ghosts of the model (translucent, posed every frame)
    /// against plain frames, interleaved.
    #[arg(long, default_value_t = 0, value_parser = clap::value_parser!(u32).range(0..=64))]
    ghosts: u32,
    /// The key light's shadow in every frame: on (the default look; frames with and without
    /// it are also timed, interleaved) or off.
    #[arg(long, default_value = "on", value_parser = crate::cli::render::parse_on_off, action = clap::ArgAction::Set)]
    shadows: bool,
    /// Also time frames in clay and in the old single-light shading against the PBR frame,
    /// interleaved, and print the ratios (#21's goal: PBR at most 1.5x the old frame).
    #[arg(long)]
    clay: bool,
    /// Image-based light in every frame: an equirectangular Radiance `.hdr`, or `studio`
    /// (the generated environment), as `sinew render --env` takes it.
    #[arg(long)]
    env: Option<String>,
    /// Draw with the generic mesh pipelines (every feature decided at run time) instead of
    /// the shader variants built per draw, to measure what the variants save.
    #[arg(long)]
    generic_shaders: bool,
    #[arg(long)]
    json: bool,
}

/// Prints the report; a refused model exits 1, a failed render (no GPU) 3.
pub fn run(args: SkinArgs, ctx: &Context) -> Outcome {
    let path = args.model.unwrap_or_else(|| common::sample_or_default("CesiumMan.glb"));
    let model = common::open_model(&path, ctx.import)?;
    let opts = SkinBenchOptions {
        instances: args.instances,
        width: args.size.0,
        height: args.size.1,
        frames: args.frames,
        msaa: args.msaa,
        ui: args.ui,
        ghosts: args.ghosts as usize,
        shadows: args.shadows,
        clay: args.clay,
        env: match &args.env {
            Some(e) => {
                Some(std::sync::Arc::new(sinew::env::EnvSource::parse(e).load().map_err(|e| fail(Exit::Refused, e))?))
            }
            None => None,
        },
        generic_shaders: args.generic_shaders,
    };
    let report = run_skin_bench(&model, &opts).map_err(|e| fail(Exit::Failed, e))?;
    super::print_report(args.json, &report, report.summary());
    Ok(())
}
