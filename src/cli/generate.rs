//! `sinew gen-assets DIR` and `sinew gen-big OUT` (hidden): the project's own generated models.
//! (Not `gen.rs`: `gen` is a reserved word in Rust 2024.)

use std::path::PathBuf;

use sinew::assets;
use sinew::assets::big::BigLayout;

use super::common::{Context, Exit, Outcome, fail};

/// Regenerate the project's own models into DIR.
#[derive(clap::Args, Debug)]
pub struct GenAssetsArgs {
    dir: PathBuf,
}

/// Write a large skinned tentacle (about TRIANGLES triangles) to OUT, for load tests.
#[derive(clap::Args, Debug)]
pub struct GenBigArgs {
    out: PathBuf,
    #[arg(long, default_value_t = 1_000_000)]
    triangles: usize,
    /// How the mesh is stored: normals (indexed, with NORMAL), no-normals, unindexed (no
    /// indices, no NORMAL), many-prims (100 primitives), many-nodes (1000 skinned nodes),
    /// sparse (every 8th POSITION through a sparse substitution).
    #[arg(long, default_value = "normals", value_parser = layout_name)]
    layout: BigLayout,
}

fn layout_name(s: &str) -> Result<BigLayout, String> {
    BigLayout::from_name(s).ok_or_else(|| {
        let names: Vec<&str> = BigLayout::ALL.iter().map(|(n, _)| *n).collect();
        format!("{s:?} is not a layout ({})", names.join(", "))
    })
}

/// Writes every asset into DIR (made if missing), one `wrote PATH` line each; exit 3 when a
/// file cannot be written.
pub fn run_assets(args: GenAssetsArgs, _ctx: &Context) -> Outcome {
    let dir = args.dir;
    std::fs::create_dir_all(&dir).map_err(|e| fail(Exit::Failed, format!("{}: {e}", dir.display())))?;
    for (name, bytes) in assets::all() {
        let p = dir.join(name);
        std::fs::write(&p, bytes).map_err(|e| fail(Exit::Failed, format!("{}: {e}", p.display())))?;
        println!("wrote {}", p.display());
    }
    Ok(())
}

/// Writes a tentacle of 500 segments around and enough rings (at least 2) for about
/// TRIANGLES triangles; exit 3 when OUT cannot be written.
pub fn run_big(args: GenBigArgs, _ctx: &Context) -> Outcome {
    let segments = 500usize;
    let rings = (args.triangles / (2 * segments)).max(2);
    std::fs::write(&args.out, assets::tentacle_layout(rings, segments, args.layout))
        .map_err(|e| fail(Exit::Failed, format!("{}: {e}", args.out.display())))?;
    println!("wrote {} ({} rings × {segments}, layout {})", args.out.display(), rings, args.layout.name());
    Ok(())
}
