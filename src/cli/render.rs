//! `sinew render FILE --out PNG`: one frame offscreen, with the viewer's renderer.

use std::path::PathBuf;

use sinew::headless::{self, RenderOptions};
use sinew::model::Model;
use sinew::render::SkinningMode;

use super::common::{self, Context, Exit, Outcome, PoseArgs, ViewAngles, fail};

/// Render one frame offscreen and write a PNG.
#[derive(clap::Args, Debug)]
pub struct RenderArgs {
    file: PathBuf,
    #[arg(long)]
    out: PathBuf,
    /// Image size as WIDTHxHEIGHT.
    #[arg(long, default_value = "800x600", value_parser = common::parse_size)]
    size: (u32, u32),
    #[command(flatten)]
    angles: ViewAngles,
    /// Camera distance from the model's centre (default: frame the model).
    #[arg(long, value_parser = parse_distance)]
    distance: Option<f32>,
    /// Leave out the ground grid.
    #[arg(long)]
    no_grid: bool,
    #[command(flatten)]
    pose: PoseArgs,
    #[command(flatten)]
    ik: super::ik::IkArgs,
    /// GPU skinning: lbs, dqs, split (LBS left, DQS right) or blend (see --dqs-blend).
    #[arg(long, default_value = "lbs", value_parser = parse_skinning_mode)]
    skinning: SkinningMode,
    /// With --skinning blend: the DQS share of weight-blended skinning, 0 (LBS) to 1 (DQS).
    #[arg(long, default_value_t = 0.5, value_parser = parse_unit)]
    dqs_blend: f32,
    /// With --skinning blend: use --dqs-blend everywhere, ignoring the file's per-vertex
    /// DQS shares (the _DQS_BLEND vertex attribute), which are used by default.
    #[arg(long)]
    no_dqs_map: bool,
    /// Weight view: colour the mesh by the weights of this joint (name, or index in skin 0).
    #[arg(long)]
    weights: Option<String>,
    /// Draw the skeleton overlay.
    #[arg(long)]
    skeleton: bool,
    /// Highlight the vertices of the first rig-check finding with this code (as
    /// `sinew check` lists them; e.g. UNWEIGHTED_VERTEX).
    #[arg(long, conflicts_with = "highlight_finding")]
    highlight: Option<String>,
    /// Highlight the vertices of rig-check finding N (0 = the first `sinew check` lists).
    #[arg(long)]
    highlight_finding: Option<usize>,
    /// MSAA samples per pixel: 1, 4, or 8 where the adapter has it (default 4).
    #[arg(long, value_parser = common::parse_msaa)]
    msaa: Option<u32>,
    #[command(flatten)]
    motion: super::motion::MotionArgs,
    /// The key light's shadow on the model and on the ground under the grid: on or off.
    #[arg(long, default_value = "on", value_parser = parse_on_off, action = clap::ArgAction::Set)]
    shadows: bool,
    #[command(flatten)]
    look: LookArgs,
    /// Image-based light from an equirectangular Radiance .hdr, or `studio` (generated).
    #[arg(long, value_name = "FILE.hdr|studio")]
    env: Option<String>,
    /// Turn the environment about +Y, degrees.
    #[arg(long, default_value_t = 0.0, value_parser = parse_degrees, requires = "env")]
    env_rotate: f32,
    /// Scale the environment's radiance.
    #[arg(long, default_value_t = 1.0, value_parser = parse_intensity, requires = "env")]
    env_intensity: f32,
    /// Behind the model: `env` (the environment, unblurred) or `none` (the clear colour).
    #[arg(long, default_value = "none", value_parser = ["env", "none"], requires = "env")]
    background: String,
}

/// Exposure, tone mapping and clay (`sinew render`, `sinew bench skin`).
#[derive(clap::Args, Debug, Clone, Copy)]
pub struct LookArgs {
    /// Exposure in EV: the light × 2^EV before tone mapping.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true, value_parser = parse_ev)]
    pub exposure: f32,
    /// Tone mapping: neutral (Khronos PBR Neutral), aces (ACES filmic, as three.js) or none.
    #[arg(long, default_value = "neutral", value_parser = parse_tonemap)]
    pub tonemap: sinew::render::ToneMap,
    /// Clay: every material a plain grey (linear 0.5, roughness 0.5, not metallic, no
    /// textures), to judge deformation alone.
    #[arg(long)]
    pub clay: bool,
}

impl LookArgs {
    pub fn look(&self) -> sinew::render::Look {
        sinew::render::Look { exposure: self.exposure, tone_map: self.tonemap, clay: self.clay }
    }
}

fn parse_ev(s: &str) -> Result<f32, String> {
    match s.parse::<f32>() {
        Ok(v) if v.is_finite() && v.abs() <= 20.0 => Ok(v),
        _ => Err(format!("{s:?} is not an exposure in EV from -20 to 20")),
    }
}

fn parse_tonemap(s: &str) -> Result<sinew::render::ToneMap, String> {
    sinew::render::ToneMap::parse(s).ok_or_else(|| format!("{s:?} is not neutral, aces or none"))
}

/// Poses the model, prints its import warnings, renders and writes the PNG. An unknown clip,
/// joint or finding exits 2; no GPU or an unwritable PNG exits 3.
pub fn run(args: RenderArgs, ctx: &Context) -> Outcome {
    let model = common::open_model(&args.file, ctx.import)?;
    let mut instance = args.pose.posed_instance(&model)?;
    args.ik.apply(&model, &args.pose, &mut instance)?;
    common::print_warnings(&model);
    let highlight = highlighted(&model, args.highlight.as_deref(), args.highlight_finding)?;
    let weight_joint = match &args.weights {
        Some(j) => Some(find_joint(&model, j)?),
        None => None,
    };
    let opts = RenderOptions {
        width: args.size.0,
        height: args.size.1,
        yaw_deg: args.angles.yaw,
        pitch_deg: args.angles.pitch,
        distance: args.distance,
        show_grid: !args.no_grid,
        skinning: args.skinning,
        dqs_blend: args.dqs_blend,
        ignore_dqs_maps: args.no_dqs_map,
        weight_joint,
        skeleton: args.skeleton,
        thin_skeleton: false,
        highlight,
        msaa: args.msaa,
        trails: args.motion.trails(&model, &args.pose, (args.skinning, args.dqs_blend, args.no_dqs_map))?,
        ghosts: args.motion.ghosts(&model, &args.pose)?,
        shadows: args.shadows,
        look: args.look.look(),
        env: env_options(&args)?,
    };
    headless::render_to_png(&model, &instance, &opts, &args.out).map_err(|e| fail(Exit::Failed, e))
}

/// `on` or `off`.
pub(crate) fn parse_on_off(s: &str) -> Result<bool, String> {
    match s {
        "on" => Ok(true),
        "off" => Ok(false),
        _ => Err(format!("{s:?} is not on or off")),
    }
}

/// `--env`, `--env-rotate`, `--env-intensity`, `--background`: a bad or missing .hdr exits 1.
fn env_options(args: &RenderArgs) -> Outcome<sinew::env::EnvOptions> {
    let environment = match &args.env {
        Some(s) => {
            Some(std::sync::Arc::new(sinew::env::EnvSource::parse(s).load().map_err(|e| fail(Exit::Refused, e))?))
        }
        None => None,
    };
    Ok(sinew::env::EnvOptions {
        environment,
        rotate_deg: args.env_rotate,
        intensity: args.env_intensity,
        background: args.background == "env",
    })
}

/// `--env-rotate DEG`: a finite number of degrees.
fn parse_degrees(s: &str) -> Result<f32, String> {
    let v: f32 = s.parse().map_err(|_| format!("{s:?} is not a number of degrees"))?;
    if v.is_finite() { Ok(v) } else { Err("degrees must be finite".into()) }
}

/// `--env-intensity X`: a finite number ≥ 0.
fn parse_intensity(s: &str) -> Result<f32, String> {
    let v: f32 = s.parse().map_err(|_| format!("{s:?} is not a number"))?;
    if v.is_finite() && v >= 0.0 { Ok(v) } else { Err("intensity must be a finite number ≥ 0".into()) }
}

/// `--weights JOINT`: the joint as (skin, index in its joints); exit 2 when the model has no
/// such joint.
fn find_joint(model: &Model, joint: &str) -> Outcome<(usize, usize)> {
    model.find_joint(joint).ok_or_else(|| {
        let joints = model.scene.summary().joints;
        fail(Exit::Usage, format!("no joint {joint:?} in {} ({joints} joints)", model.scene.name))
    })
}

/// `--highlight CODE | --highlight-finding N`: that rig-check finding's vertices; exit 2 when
/// there is no such finding or it is not about vertices.
fn highlighted(model: &Model, code: Option<&str>, index: Option<usize>) -> Outcome<Vec<sinew::check::Vertices>> {
    if code.is_none() && index.is_none() {
        return Ok(Vec::new());
    }
    let findings = sinew::check::check(&model.scene, sinew::check::Options::default());
    let found = match (code, index) {
        (Some(c), _) => findings.iter().find(|f| f.code.eq_ignore_ascii_case(c)),
        (None, Some(i)) => findings.get(i),
        (None, None) => None,
    };
    let Some(f) = found else {
        let what = code.map_or_else(|| format!("finding {}", index.unwrap_or(0)), |c| format!("{c} finding"));
        let n = findings.len();
        return Err(fail(Exit::Usage, format!("no {what} in {} ({n} findings: see `sinew check`)", model.scene.name)));
    };
    match &f.vertices {
        Some(v) => Ok(vec![v.clone()]),
        None => Err(fail(Exit::Usage, format!("{} {} is not about vertices: nothing to highlight", f.code, f.object))),
    }
}

fn parse_skinning_mode(s: &str) -> Result<SkinningMode, String> {
    match s.to_ascii_lowercase().as_str() {
        "lbs" => Ok(SkinningMode::Lbs),
        "dqs" => Ok(SkinningMode::Dqs),
        "split" => Ok(SkinningMode::Split),
        "blend" => Ok(SkinningMode::Blend),
        _ => Err("expected lbs, dqs, split or blend".into()),
    }
}

/// `--dqs-blend T`: a number from 0 to 1.
fn parse_unit(s: &str) -> Result<f32, String> {
    let v: f32 = s.parse().map_err(|_| format!("{s:?} is not a number"))?;
    if (0.0..=1.0).contains(&v) { Ok(v) } else { Err("expected a number from 0 to 1".into()) }
}

/// `--distance D`: a positive finite number.
fn parse_distance(s: &str) -> Result<f32, String> {
    let d: f32 = s.parse().map_err(|_| format!("bad distance {s:?}"))?;
    if !(d.is_finite() && d > 0.0) {
        return Err("distance must be a positive number".into());
    }
    Ok(d)
}
