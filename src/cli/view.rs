//! `sinew [FILE]`: open the viewer window (the top-level flags; no subcommand).

use std::path::PathBuf;

use super::common::{self, Context, Exit, Outcome, fail};

/// The viewer's flags, flattened into the top level of the command line.
#[derive(clap::Args, Debug)]
pub struct ViewArgs {
    /// A .gltf or .glb file to open (default: the project's own model in assets/).
    pub file: Option<PathBuf>,
    /// What the 3D view shows first: character, metaballs or both (key M cycles them; default:
    /// as last time).
    #[arg(long, value_parser = parse_scene)]
    pub scene: Option<sinew::view::SceneMode>,
    /// Start from the default settings (the settings file is rewritten on exit).
    #[arg(long)]
    pub reset_settings: bool,
    /// Let the model's buffer and image URIs name files outside its folder (never devices).
    // Global: every subcommand has it, and reads it through `Context::import`. It sits here so
    // that the top-level help keeps its order.
    #[arg(long, global = true)]
    pub allow_outside_files: bool,
    /// Reload FILE when it changes on disk (the camera, clip, time and skinning mode stay).
    #[arg(long, requires = "file")]
    pub watch: bool,
    /// How many copies of the character the viewer starts with (the Crowd slider, 1 to 1000).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..=1000))]
    pub instances: u64,
    /// MSAA samples per pixel: 1, 4, or 8 where the adapter has it (default: as last time, 4
    /// at first; the panel's MSAA buttons change it).
    #[arg(long, value_parser = common::parse_msaa)]
    pub msaa: Option<u32>,
    /// Start with motion trails of these joints (names or indices in skin 0, comma-separated;
    /// the Motion section adds and clears them).
    #[arg(long, value_delimiter = ',', value_name = "JOINT[,JOINT…]")]
    pub trail: Vec<String>,
    /// Start with the foot lock on: the playing clip's planted feet locked where they land, on
    /// the grid's plane (the panel's "foot lock" checkbox).
    #[arg(long)]
    pub foot_lock: bool,
}

/// Opens FILE (or the default model) and runs the viewer until its window closes; a window or
/// GPU that cannot be made exits 3.
pub fn run(args: ViewArgs, ctx: &Context) -> Outcome {
    let model = match &args.file {
        Some(f) => common::open_model(f, ctx.import)?,
        None => common::default_model()?,
    };
    let mut trail = Vec::new();
    for name in &args.trail {
        let Some((skin, joint)) = model.find_joint(name.trim()) else {
            return Err(fail(Exit::Usage, format!("--trail: no joint {name:?} in {}", model.scene.name)));
        };
        trail.push(model.scene.skins[skin].joints[joint]);
    }
    let options = sinew::app::ViewerOptions {
        trail,
        scene: args.scene,
        watch: args.watch,
        import: ctx.import,
        reset_settings: args.reset_settings,
        instances: args.instances as usize,
        msaa: args.msaa,
        foot_lock: args.foot_lock,
    };
    sinew::app::run(model, options).map_err(|e| fail(Exit::Failed, e))
}

fn parse_scene(s: &str) -> Result<sinew::view::SceneMode, String> {
    sinew::view::SceneMode::ALL
        .into_iter()
        .find(|m| m.label() == s.to_ascii_lowercase())
        .ok_or_else(|| "expected character, metaballs or both".into())
}
