//! `sinew info FILE [--json]`: the model summary.

use std::path::PathBuf;

use sinew::scene;

use super::common::{Context, Exit, Outcome, fail};

/// Print the model summary (counts, clips, warnings).
#[derive(clap::Args, Debug)]
pub struct InfoArgs {
    file: PathBuf,
    /// Print one JSON object (format documented in README.md).
    #[arg(long)]
    json: bool,
}

/// Prints the summary as a table or one JSON object; a refused file exits 1.
pub fn run(args: InfoArgs, ctx: &Context) -> Outcome {
    // The summary needs neither a posed model with framing bounds nor the arrays that
    // only drawing uses; the file is read and checked as for the viewer.
    let s = scene::import_file_summary(&args.file, ctx.import)
        .map_err(|e| fail(Exit::Refused, format!("{}: {e}", args.file.display())))?;
    if args.json {
        println!("{}", serde_json::to_string_pretty(&s).expect("summary serializes"));
        return Ok(());
    }
    println!("file        {}", s.file);
    println!("nodes       {}", s.nodes);
    println!("meshes      {}", s.meshes);
    println!("primitives  {}", s.primitives);
    println!("vertices    {}", s.vertices);
    println!("triangles   {}", s.triangles);
    println!("skins       {}", s.skins);
    println!("joints      {}", s.joints);
    println!("clips       {}", s.clips.len());
    for c in &s.clips {
        println!("  {:<20} {:>8.3} s  {} tracks", c.name, c.duration, c.tracks);
    }
    for w in &s.warnings {
        println!("warning     {w}");
    }
    Ok(())
}
