//! `sinew check FILE`: the rig check, as a table, JSON, and a report page with pictures.

use std::path::{Path, PathBuf};

use sinew::check::report::{self, Picture};
use sinew::headless::{self, RenderOptions};
use sinew::instance::Instance;
use sinew::model::Model;
use sinew::render::SkinningMode;
use sinew::scene;

use super::common::{self, Context, Exit, Outcome, fail};

/// Rig check: what will deform badly in an engine (weights, bind pose, scale, twist, …).
/// Exit 0 without error-level findings, 1 with any (or when the file is refused).
#[derive(clap::Args, Debug)]
pub struct CheckArgs {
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
}

/// Checks the rig and prints the findings; exit 1 with error-level findings or a refused
/// file, 2 for an unknown --clip, 3 when the report cannot be written.
pub fn run(args: CheckArgs, ctx: &Context) -> Outcome {
    let start = std::time::Instant::now();
    let scene = scene::import_file_with(&args.file, ctx.import)
        .map_err(|e| fail(Exit::Refused, format!("{}: {e}", args.file.display())))?;
    let clip = match &args.clip {
        Some(c) => Some(find_clip(&scene, c)?),
        None => None,
    };
    let imported = start.elapsed().as_secs_f64();
    let report = sinew::check::Report {
        file: args.file.display().to_string(),
        findings: sinew::check::check(&scene, sinew::check::Options { clip }),
    };
    // RUST_LOG=info: the two stages' times (the check's speed figure is the second).
    log::info!("import {imported:.3} s, check {:.3} s", start.elapsed().as_secs_f64() - imported);
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report).expect("report serializes"));
    } else {
        print!("{}", sinew::check::table(&report));
    }
    if let Some(path) = &args.report {
        write_report(path, &report, scene)?;
    }
    if report.has_errors() { Err(Exit::Refused) } else { Ok(()) }
}

/// `--clip C`: a clip name, else an index below the clip count; exit 2 when neither.
fn find_clip(scene: &scene::Scene, c: &str) -> Outcome<usize> {
    scene
        .clips
        .iter()
        .position(|x| x.name == c)
        .or_else(|| c.parse::<usize>().ok().filter(|&i| i < scene.clips.len()))
        .ok_or_else(|| fail(Exit::Usage, format!("no clip {c:?} in {} ({} clips)", scene.name, scene.clips.len())))
}

/// Most pictures a check report renders (the first findings with a worst time).
const REPORT_PICTURES: usize = 4;

/// A pictured pose: a clip and the bits of its time (so poses compare exactly), or the rest
/// pose.
type Pose = Option<(usize, u32)>;

/// `sinew check --report`: the page, and Split-view pictures of the worst poses next to it,
/// with the vertices of findings about vertices highlighted (the dots at their LBS
/// positions in both halves); skipped with a note in the page when no GPU renders them.
fn write_report(path: &Path, report: &sinew::check::Report, scene: scene::Scene) -> Outcome {
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let stem = path.file_stem().map_or_else(|| "report".into(), |s| s.to_string_lossy().into_owned());
    let model = Model::from_scene(scene);
    let (pictures, note) = render_pictures(&model, report, &picture_poses(report), dir, &stem);
    let html = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("html") || e.eq_ignore_ascii_case("htm"));
    let text = if html {
        report::html(report, &pictures, note.as_deref())
    } else {
        report::markdown(report, &pictures, note.as_deref())
    };
    common::write_file(path, text)
}

/// One picture per pose: a finding's worst time, or the rest pose for findings about vertices
/// that have none; findings with the same pose share its picture (at most
/// [`REPORT_PICTURES`] poses, in the order of their first finding).
fn picture_poses(report: &sinew::check::Report) -> Vec<(Pose, Vec<usize>)> {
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
    poses
}

/// Renders each pose as `STEM-FIRST.png` in `dir`, the vertices of every finding pictured in
/// it highlighted; the pictures by finding, and the note for the page when rendering failed
/// (the pictures stop there).
fn render_pictures(
    model: &Model,
    report: &sinew::check::Report,
    poses: &[(Pose, Vec<usize>)],
    dir: &Path,
    stem: &str,
) -> (Vec<Picture>, Option<String>) {
    let mut instance = Instance::new(&model.scene);
    let (mut pictures, mut note) = (Vec::new(), None);
    for (pose, members) in poses {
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
        if let Err(e) = headless::render_to_png(model, &instance, &opts, &dir.join(&name)) {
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
    (pictures, note)
}
