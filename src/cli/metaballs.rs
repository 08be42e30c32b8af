//! `sinew metaballs`: marching-cubes metaballs as a picture (--out) or a mesh (--export).

use std::path::{Path, PathBuf};

use sinew::export;
use sinew::headless::{self, MetaballRender};
use sinew::mc::{CsgPreset, Kernel};

use super::common::{self, Context, Exit, Outcome, ViewAngles, fail};

/// Marching-cubes metaballs: render a picture or export the mesh (deterministic for the
/// same arguments).
#[derive(clap::Args, Debug)]
#[command(group(clap::ArgGroup::new("output").required(true).args(["out", "export"])))]
pub struct MetaballsArgs {
    /// Grid points per axis over [-1, 1] (16-256).
    #[arg(long, default_value_t = 64, value_parser = clap::value_parser!(u32).range(16..=256))]
    res: u32,
    /// Number of blobs (1-64).
    #[arg(long, default_value_t = 12, value_parser = clap::value_parser!(u32).range(1..=64))]
    blobs: u32,
    /// Animation time in seconds.
    #[arg(long, default_value_t = 0.0, value_parser = common::parse_time, allow_negative_numbers = true)]
    time: f32,
    /// Which family of blob paths (0: the benchmark's).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// gauss, wyvill or three.
    #[arg(long, default_value = "gauss", value_parser = parse_kernel)]
    kernel: Kernel,
    /// Threshold τ (default: the kernel's).
    #[arg(long)]
    threshold: Option<f32>,
    /// none, subtract-torus, union-torus, intersect-sphere, subtract-box, subtract-plane.
    #[arg(long, default_value = "none", value_parser = parse_csg)]
    csg: CsgPreset,
    /// Polygonize with the GPU compute passes.
    #[arg(long)]
    gpu: bool,
    /// Write a PNG.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Write the mesh as OBJ or PLY (by the extension).
    #[arg(long)]
    export: Option<PathBuf>,
    #[arg(long, default_value = "800x600", value_parser = common::parse_size)]
    size: (u32, u32),
    #[command(flatten)]
    angles: ViewAngles,
    #[arg(long)]
    wireframe: bool,
    /// Flat shading (face normals).
    #[arg(long)]
    flat: bool,
}

/// Polygonizes the field and writes the mesh (--export, which wins over --out) or the
/// picture, then reports the counts and times on stderr. No GPU where one is needed (--gpu
/// or --out) or an unwritable output exits 3; an --export extension other than .obj/.ply
/// exits 2.
pub fn run(args: MetaballsArgs, _ctx: &Context) -> Outcome {
    let r = scene(&args);
    let device = if args.gpu || args.out.is_some() {
        Some(sinew::render::Gpu::headless().map_err(|e| fail(Exit::Failed, e))?)
    } else {
        None
    };
    let stats = if let Some(path) = &args.export {
        let format = export::Format::from_path(path)
            .ok_or_else(|| fail(Exit::Usage, format!("{}: the mesh is written as .obj or .ply", path.display())))?;
        let (mesh, stats) = headless::metaball_mesh(device.as_ref(), &r).map_err(|e| fail(Exit::Failed, e))?;
        common::write_file(path, export::mesh_text(&mesh, format, &export_comment(&args)))?;
        stats
    } else {
        let path = args.out.as_ref().expect("clap requires --out or --export");
        let gpu = device.as_ref().expect("made for --out");
        let (img, stats) = headless::metaballs_image(gpu, &r).map_err(|e| fail(Exit::Failed, e))?;
        save_png(&img, path)?;
        stats
    };
    eprintln!(
        "sinew: metaballs res {}, {} blobs ({}, csg {}, {}): {} triangles, {} vertices; field {:.2} ms, polygonize {:.2} ms",
        args.res,
        args.blobs,
        args.kernel.label(),
        args.csg.label(),
        if args.gpu { "gpu" } else { "cpu" },
        stats.triangles,
        stats.vertices,
        stats.field_ms,
        stats.polygonize_ms
    );
    Ok(())
}

/// The field, the polygonizer and the camera the flags ask for.
fn scene(args: &MetaballsArgs) -> MetaballRender {
    let mut params = sinew::mc::MetaballParams::for_kernel(args.kernel, args.blobs as usize, args.res as usize);
    params.seed = args.seed;
    params.csg = args.csg;
    if let Some(t) = args.threshold {
        params.threshold = t;
    }
    MetaballRender {
        params,
        time: args.time,
        gpu_path: args.gpu,
        width: args.size.0,
        height: args.size.1,
        yaw_deg: args.angles.yaw,
        pitch_deg: args.angles.pitch,
        wireframe: args.wireframe,
        flat: args.flat,
    }
}

/// The exported file's comment: the command line that makes the same mesh.
fn export_comment(args: &MetaballsArgs) -> String {
    format!(
        "sinew metaballs --res {} --blobs {} --time {} --seed {} --kernel {} --csg {}{}",
        args.res,
        args.blobs,
        args.time,
        args.seed,
        args.kernel.label(),
        args.csg.label(),
        if args.gpu { " --gpu" } else { "" }
    )
}

fn save_png(img: &image::RgbaImage, path: &Path) -> Outcome {
    img.save(path).map_err(|e| fail(Exit::Failed, format!("cannot write {}: {e}", path.display())))
}

fn parse_kernel(s: &str) -> Result<Kernel, String> {
    Kernel::ALL
        .into_iter()
        .find(|k| k.label() == s.to_ascii_lowercase())
        .ok_or_else(|| "expected gauss, wyvill or three".into())
}

fn parse_csg(s: &str) -> Result<CsgPreset, String> {
    CsgPreset::parse(&s.to_ascii_lowercase()).ok_or_else(|| {
        let names: Vec<&str> = CsgPreset::ALL.iter().map(|p| p.label()).collect();
        format!("expected one of {}", names.join(", "))
    })
}
