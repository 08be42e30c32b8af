//! `sinew plot FILE --joint NAME --out chart.png|chart.svg`: the spacing and timing chart.

use std::path::PathBuf;

use sinew::anim::sample::RotationBlend;
use sinew::anim::spacing::{self, DEFAULT_FPS};
use sinew::model::Model;
use sinew::plot::{self, Format};

use super::common::{self, Context, Exit, Outcome, fail};

/// Write the spacing and timing chart of one joint as a PNG or SVG: its world speed and
/// angular speed over the clip with the key times marked, and the animator's spacing ruler
/// per key interval (where each in-between frame falls by distance travelled, and the ease).
#[derive(clap::Args, Debug)]
pub struct PlotArgs {
    file: PathBuf,
    /// The joint: a node name, or an index into skin 0's joints.
    #[arg(long)]
    joint: String,
    /// Clip name or index (default: the first clip with tracks for the joint).
    #[arg(long)]
    clip: Option<String>,
    /// Frames per second the clip is sampled at (glTF stores none).
    #[arg(long, default_value_t = DEFAULT_FPS, value_parser = parse_fps)]
    fps: f32,
    /// The chart file: .png or .svg.
    #[arg(long)]
    out: PathBuf,
    /// Picture size as WIDTHxHEIGHT.
    #[arg(long, default_value = "900x600", value_parser = common::parse_size)]
    size: (u32, u32),
}

/// Samples the joint, draws the chart and writes it. A bad extension, an unknown joint or
/// clip, or a clip without tracks for the joint exits 2; an unwritable file exits 3.
pub fn run(args: PlotArgs, ctx: &Context) -> Outcome {
    let Some(format) = Format::from_path(&args.out) else {
        let out = args.out.display();
        return Err(fail(Exit::Usage, format!("--out {out}: the chart is written as .png or .svg")));
    };
    let model = common::open_model(&args.file, ctx.import)?;
    common::print_warnings(&model);
    let node = find_node(&model, &args.joint)?;
    let clip = match &args.clip {
        Some(c) => common::find_clip(&model, c)?,
        None => first_clip_for(&model, node)?,
    };
    let scene = &model.scene;
    let c = &scene.clips[clip];
    let chart = spacing::spacing_chart(scene, c, node, args.fps, RotationBlend::Slerp)
        .map_err(|e| fail(Exit::Usage, format!("{}: {e}", scene.name)))?;
    let title = format!("{} · clip {:?} · {} fps", scene.nodes[node].name, c.name, args.fps);
    let bytes = plot::chart_bytes(&chart, &title, args.size, format).map_err(|e| fail(Exit::Failed, e))?;
    common::write_file(&args.out, bytes)
}

/// `--joint`: a node of that exact name, else a joint index of skin 0; exit 2 naming some
/// of the joints there are.
fn find_node(model: &Model, joint: &str) -> Outcome<usize> {
    let s = &model.scene;
    if let Some(n) = s.nodes.iter().position(|n| n.name == joint) {
        return Ok(n);
    }
    if let Some((skin, j)) = model.find_joint(joint) {
        return Ok(s.skins[skin].joints[j]);
    }
    let names: Vec<&str> = s.skins.iter().flat_map(|k| &k.joints).map(|&n| s.nodes[n].name.as_str()).collect();
    let some = if names.is_empty() {
        "it has no skin".to_string()
    } else {
        let more = if names.len() > 8 { ", …" } else { "" };
        format!("joints: {}{more}", names[..names.len().min(8)].join(", "))
    };
    Err(fail(Exit::Usage, format!("no joint {joint:?} in {} ({some})", s.name)))
}

/// The first clip with a translation, rotation or scale track for `node`; exit 2 when none.
fn first_clip_for(model: &Model, node: usize) -> Outcome<usize> {
    let s = &model.scene;
    let animates =
        |c: &sinew::anim::Clip| c.tracks.iter().any(|t| t.node == node && t.property != sinew::anim::Property::Weights);
    s.clips.iter().position(animates).ok_or_else(|| {
        let name = &s.nodes[node].name;
        fail(Exit::Usage, format!("no clip of {} ({} clips) has tracks for joint {name:?}", s.name, s.clips.len()))
    })
}

/// `--fps N`: a number above 0, up to 1000.
fn parse_fps(s: &str) -> Result<f32, String> {
    let v: f32 = s.parse().map_err(|_| format!("{s:?} is not a number"))?;
    if v.is_finite() && v > 0.0 && v <= 1000.0 {
        Ok(v)
    } else {
        Err("expected frames per second above 0, up to 1000".into())
    }
}
