//! `sinew export FILE --out posed.ply|posed.obj`: the posed model in world space.

use std::path::PathBuf;

use sinew::export;
use sinew::skin::Skinning;

use super::common::{self, Context, Exit, Outcome, PoseArgs, fail};

/// Write the posed model in world space as PLY or OBJ (by the --out extension).
#[derive(clap::Args, Debug)]
pub struct ExportArgs {
    file: PathBuf,
    /// posed.ply or posed.obj
    #[arg(long)]
    out: PathBuf,
    #[command(flatten)]
    pose: PoseArgs,
    #[command(flatten)]
    ik: super::ik::IkArgs,
    /// CPU reference skinning to use: lbs or dqs.
    #[arg(long, default_value = "lbs", value_parser = parse_cpu_skinning)]
    skinning: Skinning,
}

/// Skins the pose on the CPU and writes it; reports the counts on stderr. An --out extension
/// other than .ply/.obj (checked before the file is read) or an unknown clip exits 2.
pub fn run(args: ExportArgs, ctx: &Context) -> Outcome {
    let Some(format) = export::Format::from_path(&args.out) else {
        return Err(fail(Exit::Usage, format!("--out must end in .ply or .obj: {}", args.out.display())));
    };
    let model = common::open_model(&args.file, ctx.import)?;
    let mut instance = args.pose.posed_instance(&model)?;
    args.ik.apply(&model, &args.pose, &mut instance)?;
    let posed = export::export_order(instance.posed_world(&model.scene, args.skinning));
    let comment = format!(
        "sinew export of {} (skinning {}, world space)",
        model.scene.name,
        if args.skinning == Skinning::Dqs { "dqs" } else { "lbs" }
    );
    common::write_file(&args.out, export::to_text(&model.scene, &posed, format, &comment))?;
    let verts: usize = posed.iter().map(|p| p.positions.len()).sum();
    eprintln!("sinew: wrote {verts} vertices in {} primitives to {}", posed.len(), args.out.display());
    Ok(())
}

fn parse_cpu_skinning(s: &str) -> Result<Skinning, String> {
    match s.to_ascii_lowercase().as_str() {
        "lbs" => Ok(Skinning::Lbs),
        "dqs" => Ok(Skinning::Dqs),
        _ => Err("expected lbs or dqs".into()),
    }
}
