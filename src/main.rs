//! The `sinew` command line: the viewer, and headless `render` / `info`.
//!
//! Exit codes: 0 success, 1 the file was refused, 2 a usage error, 3 another failure
//! (no GPU adapter, output not writable).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use sinew::headless::{self, RenderOptions};
use sinew::instance::Instance;
use sinew::model::Model;
use sinew::render::SkinningMode;
use sinew::skin::Skinning;
use sinew::{assets, export, scene};

#[derive(Parser)]
#[command(name = "sinew", version, about = "A glTF animation viewer", args_conflicts_with_subcommands = true)]
struct Cli {
    /// A .gltf or .glb file to open (default: the project's own model in assets/).
    file: Option<PathBuf>,
    /// What the 3D view shows first: character, metaballs or both (key M cycles them; default:
    /// as last time).
    #[arg(long, value_parser = parse_scene)]
    scene: Option<sinew::view::SceneMode>,
    /// Start from the default settings (the settings file is rewritten on exit).
    #[arg(long)]
    reset_settings: bool,
    /// Let the model's buffer and image URIs name files outside its folder (never devices).
    #[arg(long, global = true)]
    allow_outside_files: bool,
    /// Reload FILE when it changes on disk (the camera, clip, time and skinning mode stay).
    #[arg(long, requires = "file")]
    watch: bool,
    /// How many copies of the character the viewer starts with (the Crowd slider, 1 to 1000).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..=1000))]
    instances: u64,
    /// MSAA samples per pixel: 1, 4, or 8 where the adapter has it (default: as last time, 4
    /// at first; the panel's MSAA buttons change it).
    #[arg(long, value_parser = parse_msaa)]
    msaa: Option<u32>,
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Render one frame offscreen and write a PNG.
    Render {
        file: PathBuf,
        #[arg(long)]
        out: PathBuf,
        /// Image size as WIDTHxHEIGHT.
        #[arg(long, default_value = "800x600", value_parser = parse_size)]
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
        #[arg(long, value_parser = parse_msaa)]
        msaa: Option<u32>,
    },
    /// Write the posed model in world space as PLY or OBJ (by the --out extension).
    Export {
        file: PathBuf,
        /// posed.ply or posed.obj
        #[arg(long)]
        out: PathBuf,
        #[command(flatten)]
        pose: PoseArgs,
        /// CPU reference skinning to use: lbs or dqs.
        #[arg(long, default_value = "lbs", value_parser = parse_cpu_skinning)]
        skinning: Skinning,
    },
    /// Benchmarks that print the figures the issues ask for.
    #[command(subcommand)]
    Bench(BenchCommand),
    /// Print the model summary (counts, clips, warnings).
    Info {
        file: PathBuf,
        /// Print one JSON object (format documented in README.md).
        #[arg(long)]
        json: bool,
    },
    /// Rig check: what will deform badly in an engine (weights, bind pose, scale, twist, …).
    /// Exit 0 without error-level findings, 1 with any (or when the file is refused).
    Check {
        file: PathBuf,
        /// Print one JSON object {"file", "findings": [{"code", "severity", "object", "count",
        /// "message"}]}.
        #[arg(long)]
        json: bool,
        /// Check only this clip (name or index) in the animation checks.
        #[arg(long)]
        clip: Option<String>,
        /// Also write a report to share: HTML for .html, else Markdown, with pictures of the
        /// worst poses (Split view: LBS | DQS) in PATH's folder where a GPU is available.
        #[arg(long, value_name = "PATH")]
        report: Option<PathBuf>,
    },
    /// Marching-cubes metaballs: render a picture or export the mesh (deterministic for the
    /// same arguments).
    #[command(group(clap::ArgGroup::new("output").required(true).args(["out", "export"])))]
    Metaballs {
        /// Grid points per axis over [-1, 1] (16-256).
        #[arg(long, default_value_t = 64, value_parser = clap::value_parser!(u32).range(16..=256))]
        res: u32,
        /// Number of blobs (1-64).
        #[arg(long, default_value_t = 12, value_parser = clap::value_parser!(u32).range(1..=64))]
        blobs: u32,
        /// Animation time in seconds.
        #[arg(long, default_value_t = 0.0, value_parser = parse_time, allow_negative_numbers = true)]
        time: f32,
        /// Which family of blob paths (0: the benchmark's).
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// gauss, wyvill or three.
        #[arg(long, default_value = "gauss", value_parser = parse_kernel)]
        kernel: sinew::mc::Kernel,
        /// Threshold τ (default: the kernel's).
        #[arg(long)]
        threshold: Option<f32>,
        /// none, subtract-torus, union-torus, intersect-sphere, subtract-box, subtract-plane.
        #[arg(long, default_value = "none", value_parser = parse_csg)]
        csg: sinew::mc::CsgPreset,
        /// Polygonize with the GPU compute passes.
        #[arg(long)]
        gpu: bool,
        /// Write a PNG.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Write the mesh as OBJ or PLY (by the extension).
        #[arg(long)]
        export: Option<PathBuf>,
        #[arg(long, default_value = "800x600", value_parser = parse_size)]
        size: (u32, u32),
        #[command(flatten)]
        angles: ViewAngles,
        #[arg(long)]
        wireframe: bool,
        /// Flat shading (face normals).
        #[arg(long)]
        flat: bool,
    },
    /// Regenerate the project's own models into DIR.
    #[command(hide = true)]
    GenAssets { dir: PathBuf },
    /// Write a large skinned tentacle (about TRIANGLES triangles) to OUT, for load tests.
    #[command(hide = true)]
    GenBig {
        out: PathBuf,
        #[arg(long, default_value_t = 1_000_000)]
        triangles: usize,
    },
}

/// The camera's direction around the target.
#[derive(clap::Args, Clone, Copy, Debug)]
struct ViewAngles {
    /// Camera yaw around +Y in degrees.
    #[arg(long, default_value_t = sinew::camera::DEFAULT_YAW_DEG, allow_negative_numbers = true)]
    yaw: f32,
    /// Camera pitch above the horizon in degrees.
    #[arg(long, default_value_t = sinew::camera::DEFAULT_PITCH_DEG, allow_negative_numbers = true)]
    pitch: f32,
}

/// Which pose to show: a clip and a time. Without them: the first clip at 0 s (the frame the
/// viewer opens on), or the rest pose for a model without clips.
#[derive(clap::Args, Clone, Debug)]
struct PoseArgs {
    /// Clip name or index.
    #[arg(long)]
    clip: Option<String>,
    /// Clip time in seconds (clamped to the clip).
    #[arg(long, value_parser = parse_time, allow_negative_numbers = true)]
    time: Option<f32>,
    /// Blend in another clip at the same time with this weight (repeatable); the --clip clip
    /// keeps 1 − the sum (without --clip, the rest pose fills what is left).
    #[arg(long = "blend", value_name = "CLIP:WEIGHT", value_parser = sinew::anim::blend::parse_blend_arg)]
    blend: Vec<(String, f32)>,
}

#[derive(Subcommand)]
enum BenchCommand {
    /// Per frame: advance every instance by 1/60 s, sample, globals, joint palette.
    Anim {
        /// Model to animate (default: Fox.glb from ../shared/samples, else the project's model).
        #[arg(long)]
        model: Option<PathBuf>,
        /// Clip name (default: the first clip).
        #[arg(long)]
        clip: Option<String>,
        #[arg(long, default_value_t = 1000)]
        instances: usize,
        #[arg(long, default_value_t = 1)]
        threads: usize,
        /// Timed frames.
        #[arg(long, default_value_t = 300)]
        frames: usize,
        /// Print one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// A crowd: CPU ms per frame for sampling + palettes of every instance, and the frame
    /// rendered headless in one instanced draw per primitive vs one draw per instance.
    Crowd {
        /// Model (default: Fox.glb from ../shared/samples, else the project's model).
        #[arg(long)]
        model: Option<PathBuf>,
        /// Clip name (default: the first clip).
        #[arg(long)]
        clip: Option<String>,
        #[arg(long, default_value_t = 1000, value_parser = clap::value_parser!(u64).range(1..=1_000_000))]
        instances: u64,
        #[arg(long, default_value_t = 1)]
        threads: usize,
        /// Also time the CPU part with crossfades into the next clip active on half of the instances.
        #[arg(long)]
        blend: bool,
        /// Timed CPU frames.
        #[arg(long, default_value_t = 300)]
        frames: usize,
        /// Timed rendered frames (each way of drawing).
        #[arg(long, default_value_t = 20)]
        render_frames: usize,
        #[arg(long, default_value = "800x600", value_parser = parse_size)]
        size: (u32, u32),
        #[arg(long)]
        json: bool,
    },
    /// The three.js metaball benchmark scene: ms per frame (field + polygonize) and triangles.
    Metaballs {
        /// Grid resolution (points per axis), as three.js's `resolution`.
        #[arg(long, default_value_t = 64, value_parser = clap::value_parser!(u32).range(4..=512))]
        res: u32,
        #[arg(long, default_value_t = 20, value_parser = clap::value_parser!(u32).range(1..=1000))]
        blobs: u32,
        /// Timed frames (after frame 0 and 20 warm-up frames).
        #[arg(long, default_value_t = 100)]
        frames: usize,
        /// CPU threads (1 = single-threaded, as the peers run).
        #[arg(long, default_value_t = 1)]
        threads: usize,
        /// Run the GPU compute path instead of the CPU one.
        #[arg(long)]
        gpu: bool,
        /// CPU field in three.js's exact f64 arithmetic (default: f32, exact near the surface).
        #[arg(long)]
        exact: bool,
        #[arg(long)]
        json: bool,
    },
    /// Import time of one file, split into the importer's stages (median of the runs), and MB/s.
    Load {
        file: PathBuf,
        /// Timed imports.
        #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u64).range(1..=1000))]
        runs: u64,
        /// Print one JSON object (keys in README.md).
        #[arg(long)]
        json: bool,
    },
    /// Frame time of LBS vs DQS rendered headless (same adapter, one run), and CPU skinning rates.
    Skin {
        /// Model (default: CesiumMan.glb from ../shared/samples, else the project's model).
        #[arg(long)]
        model: Option<PathBuf>,
        /// Draw the model this many times (e.g. 100 for the heavy case).
        #[arg(long, default_value_t = 1)]
        instances: u32,
        #[arg(long, default_value = "800x600", value_parser = parse_size)]
        size: (u32, u32),
        /// Timed frames per mode.
        #[arg(long, default_value_t = 60)]
        frames: usize,
        /// MSAA samples per pixel (1, 4, or 8 where the adapter has it).
        #[arg(long, default_value_t = 4, value_parser = parse_msaa)]
        msaa: u32,
        /// Also paint the viewer's panels with egui over each frame, as the window does, so the
        /// per-stage times compare with the window's.
        #[arg(long)]
        ui: bool,
        #[arg(long)]
        json: bool,
    },
}

fn parse_msaa(s: &str) -> Result<u32, String> {
    match s.parse::<u32>() {
        Ok(n) if [1, 2, 4, 8, 16].contains(&n) => Ok(n),
        _ => Err(format!("{s:?}: MSAA samples are 1, 2, 4, 8 or 16")),
    }
}

fn parse_scene(s: &str) -> Result<sinew::view::SceneMode, String> {
    sinew::view::SceneMode::ALL
        .into_iter()
        .find(|m| m.label() == s.to_ascii_lowercase())
        .ok_or_else(|| "expected character, metaballs or both".into())
}

fn parse_kernel(s: &str) -> Result<sinew::mc::Kernel, String> {
    sinew::mc::Kernel::ALL
        .into_iter()
        .find(|k| k.label() == s.to_ascii_lowercase())
        .ok_or_else(|| "expected gauss, wyvill or three".into())
}

fn parse_csg(s: &str) -> Result<sinew::mc::CsgPreset, String> {
    sinew::mc::CsgPreset::parse(&s.to_ascii_lowercase()).ok_or_else(|| {
        let names: Vec<&str> = sinew::mc::CsgPreset::ALL.iter().map(|p| p.label()).collect();
        format!("expected one of {}", names.join(", "))
    })
}

fn parse_cpu_skinning(s: &str) -> Result<Skinning, String> {
    match s.to_ascii_lowercase().as_str() {
        "lbs" => Ok(Skinning::Lbs),
        "dqs" => Ok(Skinning::Dqs),
        _ => Err("expected lbs or dqs".into()),
    }
}

/// A model for a benchmark: `name` from ../shared/samples when present, else the project's own.
fn sample_or_default(name: &str) -> PathBuf {
    let sample = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/samples/gltf").join(name);
    if sample.exists() {
        sample
    } else {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("assets").join(assets::DEFAULT_MODEL)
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

fn parse_unit(s: &str) -> Result<f32, String> {
    let v: f32 = s.parse().map_err(|_| format!("{s:?} is not a number"))?;
    if (0.0..=1.0).contains(&v) { Ok(v) } else { Err("expected a number from 0 to 1".into()) }
}

fn parse_time(s: &str) -> Result<f32, String> {
    let t: f32 = s.parse().map_err(|_| format!("bad time {s:?}"))?;
    if !t.is_finite() {
        return Err("time must be a finite number of seconds".into());
    }
    Ok(t)
}

/// An instance of `model` posed as `pose` asks (always with slerp: renders and exports are
/// references).
fn posed_instance(model: &Model, pose: &PoseArgs) -> Result<Instance, ExitCode> {
    let mut instance = Instance::new(&model.scene);
    let find = |model: &Model, c: &str| {
        model.find_clip(c).ok_or_else(|| {
            let names: Vec<String> =
                model.scene.clips.iter().enumerate().map(|(i, c)| format!("{i}: {}", c.name)).collect();
            eprintln!(
                "sinew: no clip {c:?} in {} (clips: {})",
                model.scene.name,
                if names.is_empty() { "none".into() } else { names.join(", ") }
            );
            ExitCode::from(2)
        })
    };
    let clip = match &pose.clip {
        Some(c) => Some(find(model, c)?),
        // With --blend and no --clip the blend layers are the whole pose.
        None if pose.blend.is_empty() => (!model.scene.clips.is_empty()).then_some(0),
        None => None,
    };
    let at = |model: &Model, c: usize| pose.time.unwrap_or(0.0).clamp(0.0, model.scene.clips[c].duration);
    let slerp = sinew::anim::sample::RotationBlend::Slerp;
    if pose.blend.is_empty() {
        let time = clip.map_or(0.0, |c| at(model, c));
        instance.pose_at(&model.scene, clip, time, slerp);
        return Ok(instance);
    }
    let mut layers = Vec::new();
    for (name, weight) in &pose.blend {
        let c = find(model, name)?;
        layers.push(sinew::anim::blend::Layer { clip: c, time: at(model, c), weight: *weight });
    }
    if let Some(c) = clip {
        let rest: f32 = pose.blend.iter().map(|(_, w)| w).sum();
        layers.insert(0, sinew::anim::blend::Layer { clip: c, time: at(model, c), weight: (1.0 - rest).max(0.0) });
    }
    instance.pose_layers(&model.scene, &layers, slerp);
    Ok(instance)
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s.split_once(['x', 'X']).ok_or("expected WIDTHxHEIGHT, for example 800x600")?;
    let w: u32 = w.trim().parse().map_err(|_| format!("bad width {w:?}"))?;
    let h: u32 = h.trim().parse().map_err(|_| format!("bad height {h:?}"))?;
    if !(1..=16384).contains(&w) || !(1..=16384).contains(&h) {
        return Err("width and height must be between 1 and 16384".into());
    }
    Ok((w, h))
}

fn parse_distance(s: &str) -> Result<f32, String> {
    let d: f32 = s.parse().map_err(|_| format!("bad distance {s:?}"))?;
    if !(d.is_finite() && d > 0.0) {
        return Err("distance must be a positive number".into());
    }
    Ok(d)
}

/// `sinew render --highlight CODE | --highlight-finding N`: that rig-check finding's vertices.
fn highlighted(
    model: &Model,
    code: Option<&str>,
    index: Option<usize>,
) -> Result<Vec<sinew::check::Vertices>, ExitCode> {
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
        eprintln!("sinew: no {what} in {} ({} findings: see `sinew check`)", model.scene.name, findings.len());
        return Err(ExitCode::from(2));
    };
    match &f.vertices {
        Some(v) => Ok(vec![v.clone()]),
        None => {
            eprintln!("sinew: {} {} is not about vertices: nothing to highlight", f.code, f.object);
            Err(ExitCode::from(2))
        }
    }
}

/// Most pictures a check report renders (the first findings with a worst time).
const REPORT_PICTURES: usize = 4;

/// `sinew check --report`: the page, and Split-view pictures of the worst poses next to it,
/// with the vertices of findings about vertices highlighted (the dots at their LBS
/// positions in both halves); skipped with a note in the page when no GPU renders them.
fn write_check_report(path: &Path, report: &sinew::check::Report, scene: scene::Scene) -> Result<(), ExitCode> {
    use sinew::check::report::{self, Picture};
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let stem = path.file_stem().map_or_else(|| "report".into(), |s| s.to_string_lossy().into_owned());
    let model = Model::from_scene(scene);
    let mut instance = Instance::new(&model.scene);
    let (mut pictures, mut note) = (Vec::new(), None);
    // One picture per pose: a finding's worst time, or the rest pose for findings about
    // vertices that have none; the vertices of every finding pictured in it highlighted.
    // Findings with the same pose share its picture.
    type Pose = Option<(usize, u32)>;
    let mut poses: Vec<(Pose, Vec<usize>)> = Vec::new();
    for (i, f) in report.findings.iter().enumerate() {
        let pose = match f.target().seek {
            Some((clip, time)) => Some((clip, time.to_bits())),
            None if f.vertices.is_some() => None,
            None => continue,
        };
        if let Some((_, members)) = poses.iter_mut().find(|(p, _)| *p == pose) {
            members.push(i);
        } else if poses.len() < REPORT_PICTURES {
            poses.push((pose, vec![i]));
        }
    }
    for (pose, members) in &poses {
        let (clip, time) = pose.map_or((None, 0.0), |(c, t)| (Some(c), f32::from_bits(t)));
        instance.pose_at(&model.scene, clip, time, sinew::anim::sample::RotationBlend::Slerp);
        let name = format!("{stem}-{}.png", members[0]);
        let opts = RenderOptions {
            width: 800,
            height: 500,
            skinning: SkinningMode::Split,
            skeleton: true,
            highlight: members.iter().filter_map(|&i| report.findings[i].vertices.clone()).collect(),
            ..RenderOptions::default()
        };
        if let Err(e) = headless::render_to_png(&model, &instance, &opts, &dir.join(&name)) {
            eprintln!("sinew: report pictures skipped: {e}");
            note = Some(format!("Pictures skipped: {e}"));
            break;
        }
        for &i in members {
            let f = &report.findings[i];
            let when = match clip {
                Some(c) => format!("clip '{}', t = {time:.3} s", model.scene.clips[c].name),
                None => "rest pose".to_string(),
            };
            let marked = if f.vertices.is_some() { "; its vertices marked in magenta" } else { "" };
            let caption = format!("{} at {}, {when} (left LBS, right DQS{marked})", f.code, f.object);
            pictures.push(Picture { finding: i, path: name.clone(), caption });
        }
    }
    pictures.sort_by_key(|p| p.finding);
    let html = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("html") || e.eq_ignore_ascii_case("htm"));
    let text = if html {
        report::html(report, &pictures, note.as_deref())
    } else {
        report::markdown(report, &pictures, note.as_deref())
    };
    std::fs::write(path, text).map_err(|e| {
        eprintln!("sinew: cannot write {}: {e}", path.display());
        ExitCode::from(3)
    })
}

fn load(path: &Path, options: scene::ImportOptions) -> Result<Model, ExitCode> {
    let scene = scene::import_file_with(path, options).map_err(|e| {
        eprintln!("sinew: {}: {e}", path.display());
        ExitCode::from(1)
    })?;
    let mut model = Model::from_scene(scene);
    model.path = Some(path.to_path_buf());
    Ok(model)
}

/// The default model: `assets/` of the source tree, or the same model generated in memory.
fn default_model() -> Result<Model, ExitCode> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets").join(assets::DEFAULT_MODEL);
    if path.exists() {
        return load(&path, scene::ImportOptions::default());
    }
    let bytes = assets::character::character();
    let scene = scene::import_slice(&bytes, assets::DEFAULT_MODEL, None).map_err(|e| {
        eprintln!("sinew: built-in model: {e}");
        ExitCode::from(1)
    })?;
    Ok(Model::from_scene(scene))
}

fn run(cli: Cli) -> Result<(), ExitCode> {
    let import = scene::ImportOptions { allow_outside_files: cli.allow_outside_files };
    match cli.command {
        None => {
            let model = match &cli.file {
                Some(f) => load(f, import)?,
                None => default_model()?,
            };
            let options = sinew::app::ViewerOptions {
                scene: cli.scene,
                watch: cli.watch,
                import,
                reset_settings: cli.reset_settings,
                instances: cli.instances as usize,
                msaa: cli.msaa,
            };
            sinew::app::run(model, options).map_err(|e| {
                eprintln!("sinew: {e}");
                ExitCode::from(3)
            })
        }
        Some(Command::Render {
            file,
            out,
            size,
            angles,
            distance,
            no_grid,
            pose,
            skinning,
            dqs_blend,
            no_dqs_map,
            weights,
            skeleton,
            highlight,
            highlight_finding,
            msaa,
        }) => {
            let model = load(&file, import)?;
            let instance = posed_instance(&model, &pose)?;
            for w in &model.scene.warnings {
                eprintln!("sinew: warning: {w}");
            }
            let highlight = highlighted(&model, highlight.as_deref(), highlight_finding)?;
            let opts = RenderOptions {
                width: size.0,
                height: size.1,
                yaw_deg: angles.yaw,
                pitch_deg: angles.pitch,
                distance,
                show_grid: !no_grid,
                skinning,
                dqs_blend,
                ignore_dqs_maps: no_dqs_map,
                weight_joint: match &weights {
                    Some(j) => Some(model.find_joint(j).ok_or_else(|| {
                        eprintln!(
                            "sinew: no joint {j:?} in {} ({} joints)",
                            model.scene.name,
                            model.scene.summary().joints
                        );
                        ExitCode::from(2)
                    })?),
                    None => None,
                },
                skeleton,
                thin_skeleton: false,
                highlight,
                msaa,
            };
            headless::render_to_png(&model, &instance, &opts, &out).map_err(|e| {
                eprintln!("sinew: {e}");
                ExitCode::from(3)
            })
        }
        Some(Command::Info { file, json }) => {
            // The summary needs neither a posed model with framing bounds nor the arrays that
            // only drawing uses; the file is read and checked as for the viewer.
            let s = scene::import_file_summary(&file, import).map_err(|e| {
                eprintln!("sinew: {}: {e}", file.display());
                ExitCode::from(1)
            })?;
            if json {
                println!("{}", serde_json::to_string_pretty(&s).expect("summary serializes"));
            } else {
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
            }
            Ok(())
        }
        Some(Command::Check { file, json, clip, report: report_path }) => {
            let start = std::time::Instant::now();
            let scene = scene::import_file_with(&file, import).map_err(|e| {
                eprintln!("sinew: {}: {e}", file.display());
                ExitCode::from(1)
            })?;
            let clip = match clip {
                Some(c) => Some(
                    scene
                        .clips
                        .iter()
                        .position(|x| x.name == c)
                        .or_else(|| c.parse::<usize>().ok().filter(|&i| i < scene.clips.len()))
                        .ok_or_else(|| {
                            eprintln!("sinew: no clip {c:?} in {} ({} clips)", scene.name, scene.clips.len());
                            ExitCode::from(2)
                        })?,
                ),
                None => None,
            };
            let imported = start.elapsed().as_secs_f64();
            let report = sinew::check::Report {
                file: file.display().to_string(),
                findings: sinew::check::check(&scene, sinew::check::Options { clip }),
            };
            // RUST_LOG=info: the two stages' times (the check's speed figure is the second).
            log::info!("import {imported:.3} s, check {:.3} s", start.elapsed().as_secs_f64() - imported);
            if json {
                println!("{}", serde_json::to_string_pretty(&report).expect("report serializes"));
            } else {
                print!("{}", sinew::check::table(&report));
            }
            if let Some(path) = report_path {
                write_check_report(&path, &report, scene)?;
            }
            if report.has_errors() { Err(ExitCode::from(1)) } else { Ok(()) }
        }
        Some(Command::Export { file, out, pose, skinning }) => {
            let Some(format) = export::Format::from_path(&out) else {
                eprintln!("sinew: --out must end in .ply or .obj: {}", out.display());
                return Err(ExitCode::from(2));
            };
            let model = load(&file, import)?;
            let instance = posed_instance(&model, &pose)?;
            let posed = export::export_order(instance.posed_world(&model.scene, skinning));
            let comment = format!(
                "sinew export of {} (skinning {}, world space)",
                model.scene.name,
                if skinning == Skinning::Dqs { "dqs" } else { "lbs" }
            );
            std::fs::write(&out, export::to_text(&model.scene, &posed, format, &comment)).map_err(|e| {
                eprintln!("sinew: cannot write {}: {e}", out.display());
                ExitCode::from(3)
            })?;
            let verts: usize = posed.iter().map(|p| p.positions.len()).sum();
            eprintln!("sinew: wrote {verts} vertices in {} primitives to {}", posed.len(), out.display());
            Ok(())
        }
        Some(Command::Bench(BenchCommand::Anim { model, clip, instances, threads, frames, json })) => {
            let model = model.unwrap_or_else(|| sample_or_default("Fox.glb"));
            let opts = sinew::anim::bench::AnimBenchOptions { model, clip, instances, threads, frames };
            let report = sinew::anim::bench::run_anim_bench(&opts).map_err(|e| {
                eprintln!("sinew: {e}");
                ExitCode::from(1)
            })?;
            if json {
                println!("{}", report.to_json());
            } else {
                println!("{}", report.summary());
            }
            Ok(())
        }
        Some(Command::Bench(BenchCommand::Crowd {
            model,
            clip,
            instances,
            threads,
            blend,
            frames,
            render_frames,
            size,
            json,
        })) => {
            let model = model.unwrap_or_else(|| sample_or_default("Fox.glb"));
            let opts = sinew::crowd::bench::CrowdBenchOptions {
                model,
                clip,
                instances: instances as usize,
                threads,
                blend,
                frames,
                render_frames,
                width: size.0,
                height: size.1,
            };
            let report = sinew::crowd::bench::run_crowd_bench(&opts).map_err(|e| {
                eprintln!("sinew: {e}");
                ExitCode::from(1)
            })?;
            print_report(json, &report, report.summary());
            Ok(())
        }
        Some(Command::Bench(BenchCommand::Skin { model, instances, size, frames, msaa, ui, json })) => {
            let path = model.unwrap_or_else(|| sample_or_default("CesiumMan.glb"));
            let model = load(&path, import)?;
            let opts =
                sinew::frame_bench::SkinBenchOptions { instances, width: size.0, height: size.1, frames, msaa, ui };
            let report = sinew::frame_bench::run_skin_bench(&model, &opts).map_err(|e| {
                eprintln!("sinew: {e}");
                ExitCode::from(3)
            })?;
            print_report(json, &report, report.summary());
            Ok(())
        }
        Some(Command::Bench(BenchCommand::Load { file, runs, json })) => {
            let opts = sinew::load_bench::LoadBenchOptions { file: file.clone(), runs: runs as usize, import };
            let report = sinew::load_bench::run_load_bench(&opts).map_err(|e| {
                eprintln!("sinew: {}: {e}", file.display());
                ExitCode::from(1)
            })?;
            print_report(json, &report, report.summary());
            Ok(())
        }
        Some(Command::Bench(BenchCommand::Metaballs { res, blobs, frames, threads, gpu, exact, json })) => {
            let opts =
                sinew::mc::bench::McBenchOptions { res: res as usize, blobs: blobs as usize, frames, threads, exact };
            let report = if gpu { sinew::render::mc_gpu::run_bench(&opts) } else { sinew::mc::bench::run_cpu(&opts) }
                .map_err(|e| {
                eprintln!("sinew: {e}");
                ExitCode::from(3)
            })?;
            print_report(json, &report, report.summary());
            Ok(())
        }
        Some(Command::Metaballs {
            res,
            blobs,
            time,
            seed,
            kernel,
            threshold,
            csg,
            gpu,
            out,
            export,
            size,
            angles,
            wireframe,
            flat,
        }) => {
            let mut params = sinew::mc::MetaballParams::for_kernel(kernel, blobs as usize, res as usize);
            params.seed = seed;
            params.csg = csg;
            if let Some(t) = threshold {
                params.threshold = t;
            }
            let r = headless::MetaballRender {
                params,
                time,
                gpu_path: gpu,
                width: size.0,
                height: size.1,
                yaw_deg: angles.yaw,
                pitch_deg: angles.pitch,
                wireframe,
                flat,
            };
            let device = if gpu || out.is_some() {
                Some(sinew::render::Gpu::headless().map_err(|e| {
                    eprintln!("sinew: {e}");
                    ExitCode::from(3)
                })?)
            } else {
                None
            };
            let fail = |e: String| {
                eprintln!("sinew: {e}");
                ExitCode::from(3)
            };
            let stats = if let Some(path) = &export {
                let format = export::Format::from_path(path).ok_or_else(|| {
                    eprintln!("sinew: {}: the mesh is written as .obj or .ply", path.display());
                    ExitCode::from(2)
                })?;
                let (mesh, stats) = headless::metaball_mesh(device.as_ref(), &r).map_err(fail)?;
                let comment = format!(
                    "sinew metaballs --res {res} --blobs {blobs} --time {time} --seed {seed} --kernel {} --csg {}{}",
                    kernel.label(),
                    csg.label(),
                    if gpu { " --gpu" } else { "" }
                );
                std::fs::write(path, export::mesh_text(&mesh, format, &comment))
                    .map_err(|e| fail(format!("cannot write {}: {e}", path.display())))?;
                stats
            } else {
                let path = out.as_ref().expect("clap requires --out or --export");
                let gpu = device.as_ref().expect("made for --out");
                let (img, stats) = headless::metaballs_image(gpu, &r).map_err(fail)?;
                img.save(path).map_err(|e| fail(format!("cannot write {}: {e}", path.display())))?;
                stats
            };
            eprintln!(
                "sinew: metaballs res {res}, {blobs} blobs ({}, csg {}, {}): {} triangles, {} vertices; field {:.2} ms, polygonize {:.2} ms",
                kernel.label(),
                csg.label(),
                if gpu { "gpu" } else { "cpu" },
                stats.triangles,
                stats.vertices,
                stats.field_ms,
                stats.polygonize_ms
            );
            Ok(())
        }
        Some(Command::GenBig { out, triangles }) => {
            let segments = 500usize;
            let rings = (triangles / (2 * segments)).max(2);
            std::fs::write(&out, assets::tentacle_with(rings, segments)).map_err(|e| {
                eprintln!("sinew: {}: {e}", out.display());
                ExitCode::from(3)
            })?;
            println!("wrote {} ({} rings × {segments})", out.display(), rings);
            Ok(())
        }
        Some(Command::GenAssets { dir }) => {
            std::fs::create_dir_all(&dir).map_err(|e| {
                eprintln!("sinew: {}: {e}", dir.display());
                ExitCode::from(3)
            })?;
            for (name, bytes) in assets::all() {
                let p = dir.join(name);
                std::fs::write(&p, bytes).map_err(|e| {
                    eprintln!("sinew: {}: {e}", p.display());
                    ExitCode::from(3)
                })?;
                println!("wrote {}", p.display());
            }
            Ok(())
        }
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

/// Mesa's Vulkan loader complains on stderr when XDG_RUNTIME_DIR is unset (common on CI and
/// over ssh); give it a private one so headless output stays clean.
fn ensure_runtime_dir() {
    if std::env::var_os("XDG_RUNTIME_DIR").is_some() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("sinew-runtime-{}", std::process::id()));
    if std::fs::create_dir_all(&dir).is_ok() {
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let _ = std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o700));
        }
        // SAFETY: called first thing in main, before any other thread exists.
        unsafe { std::env::set_var("XDG_RUNTIME_DIR", &dir) };
    }
}

fn main() -> ExitCode {
    ensure_runtime_dir();
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(code) => code,
    }
}
