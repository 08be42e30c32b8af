//! Rig check (#11): each problem put into a generated rig gives its finding, a clean rig none;
//! the shared samples give what their rigs really have; the CLI's JSON and exit codes.

mod common;

use std::process::Command;

use sinew::check::rig::{Defect, rig};
use sinew::check::{self, Finding, Options, Severity};
use sinew::scene::{import_file, import_slice};

fn findings_of(bytes: &[u8]) -> Vec<Finding> {
    let scene = import_slice(bytes, "rig.glb", None).expect("generated rig imports");
    // The importer itself warns about weight sums; nothing else may be repaired.
    let repaired: Vec<&String> = scene.warnings.iter().filter(|w| !w.contains("weights of vertex")).collect();
    assert!(repaired.is_empty(), "the generated rig imports cleanly: {repaired:?}");
    check::check(&scene, Options::default())
}

fn show(f: &[Finding]) -> String {
    f.iter().map(|f| format!("\n  {} {} {:?} {}", f.code, f.object, f.count, f.message)).collect()
}

#[test]
fn clean_rig_gives_no_findings() {
    let f = findings_of(&rig(None));
    assert!(f.is_empty(), "clean rig: {}", show(&f));
}

/// Each defect alone: its code on its object (and count where it is known exactly).
#[test]
fn each_defect_gives_its_finding() {
    use check::*;
    let expected: [(Defect, &str, &str, Option<usize>); 10] = [
        (Defect::WeightsNotNormalized, WEIGHTS_NOT_NORMALIZED, "/meshes/0/primitives/0", Some(16)),
        (Defect::TooManyInfluences, TOO_MANY_INFLUENCES, "/meshes/0/primitives/0", Some(16)),
        (Defect::UnweightedVertex, UNWEIGHTED_VERTEX, "/meshes/0/primitives/0", Some(16)),
        (Defect::UnusedJoint, UNUSED_JOINT, "/skins/0/joints/3", None),
        (Defect::BindPoseMismatch, BIND_POSE_MISMATCH, "/skins/0/joints/2", None),
        // Keys 1..8 of the scale track are non-uniform; key 0 is (1, 1, 1).
        (Defect::NonUniformScale, NON_UNIFORM_SCALE, "/animations/0/channels/2", Some(8)),
        // The negated key 4 flips against both neighbours.
        (Defect::HemisphereFlip, QUATERNION_HEMISPHERE_FLIP, "/animations/0/channels/0", Some(2)),
        (Defect::JointCap, JOINT_CAP, "/skins/0", Some(300)),
        (Defect::CandyWrapper, CANDY_WRAPPER_RISK, "/skins/0/joints/2", None),
        (Defect::StretchedTriangles, STRETCHED_TRIANGLES, "/meshes/0/primitives/0", None),
    ];
    assert_eq!(expected.len(), Defect::ALL.len());
    for (defect, code, object, count) in expected {
        let f = findings_of(&rig(Some(defect)));
        let hit = f.iter().find(|x| x.code == code).unwrap_or_else(|| panic!("{defect:?}: no {code}: {}", show(&f)));
        assert_eq!(hit.object, object, "{defect:?}: {}", show(&f));
        if count.is_some() {
            assert_eq!(hit.count, count, "{defect:?}: {}", show(&f));
        }
        assert!(!hit.message.is_empty());
        // Only the problem put in (plus what it implies: spare joints are unused, a twist
        // squeezes triangles).
        let implied: &[&str] = match defect {
            Defect::JointCap => &[UNUSED_JOINT],
            Defect::CandyWrapper => &[STRETCHED_TRIANGLES],
            _ => &[],
        };
        let other: Vec<&Finding> = f.iter().filter(|x| x.code != code && !implied.contains(&x.code)).collect();
        assert!(other.is_empty(), "{defect:?} gave other findings: {other:?}");
        eprintln!("{defect:?}: {}", show(&f));
        match defect {
            Defect::UnweightedVertex => assert_eq!(hit.severity, Severity::Error),
            Defect::UnusedJoint => assert_eq!(hit.severity, Severity::Info),
            _ => assert_eq!(hit.severity, Severity::Warning, "{defect:?}"),
        }
        if defect == Defect::BindPoseMismatch {
            let offset = hit.value.unwrap();
            assert!((offset - 0.5).abs() < 1e-4, "tip's bind matrix moved 0.5: offset {offset}");
        }
        if defect == Defect::CandyWrapper {
            let (deg, t) = (hit.value.unwrap(), hit.time.unwrap());
            assert!((deg - 120.0).abs() < 0.1 && (t - 2.0).abs() < 1e-3, "120° at the end: {deg}° at {t} s");
        }
        if defect == Defect::JointCap {
            assert!(hit.message.contains("256") && !hit.message.contains("1024 joints"), "{}", hit.message);
        }
    }
}

/// What a click in the viewer's Rig check list does: select the joint, scrub to the worst time.
#[test]
fn findings_point_the_viewer_at_joint_and_time() {
    let f = findings_of(&rig(Some(Defect::CandyWrapper)));
    let candy = f.iter().find(|x| x.code == check::CANDY_WRAPPER_RISK).unwrap();
    let t = candy.target();
    assert_eq!(t.joint, Some((0, 2)));
    let (clip, time) = t.seek.unwrap();
    assert_eq!(clip, 0);
    assert!((time - 2.0).abs() < 1e-3, "{time}");
    let f = findings_of(&rig(Some(Defect::StretchedTriangles)));
    let stretched = f.iter().find(|x| x.code == check::STRETCHED_TRIANGLES).unwrap();
    assert_eq!(stretched.target().joint, None);
    assert!(stretched.target().seek.is_some());
    let f = findings_of(&rig(Some(Defect::JointCap)));
    let cap = f.iter().find(|x| x.code == check::JOINT_CAP).unwrap();
    assert_eq!(cap.target(), check::Target::default());
}

#[test]
fn simple_skin_bind_pose_mismatch_is_half_a_unit() {
    let Some(path) = common::sample("SimpleSkin.gltf") else { return };
    let f = check::check(&import_file(&path).unwrap(), Options::default());
    let hit = f.iter().find(|x| x.code == check::BIND_POSE_MISMATCH).unwrap_or_else(|| panic!("{}", show(&f)));
    let offset = hit.value.unwrap();
    eprintln!("SimpleSkin: offset {offset}: {}", hit.message);
    assert!((offset - 0.5).abs() < 1e-5, "offset {offset}");
    assert!(hit.object.starts_with("/skins/0/joints/"), "{}", hit.object);
    assert!(hit.message.contains("0.5000"), "{}", hit.message);
    // Every one of its 10 vertices moves (the file's vertices: the normal-less strip is drawn
    // flat without duplicating them).
    assert_eq!(hit.count, Some(10), "{}", hit.message);
}

/// Real characters: no errors. The warnings they do get are printed (and were checked by
/// hand: CesiumMan's two arm tracks flip hemisphere, Fox's root joints carry no weights).
#[test]
fn real_characters_give_no_errors() {
    let mut files = vec![common::asset("sinew.glb")];
    for name in ["CesiumMan.glb", "Fox.glb"] {
        let Some(p) = common::sample(name) else { return };
        files.push(p);
    }
    for path in files {
        let f = check::check(&import_file(&path).unwrap(), Options::default());
        eprintln!("{}: {}", path.display(), show(&f));
        let errors: Vec<&Finding> = f.iter().filter(|x| x.severity == Severity::Error).collect();
        assert!(errors.is_empty(), "{}: {errors:?}", path.display());
    }
}

#[test]
fn candy_wrapper_on_twist_not_on_bend() {
    let twist = check::check(&import_file(&common::asset("twist.glb")).unwrap(), Options::default());
    let hit = twist.iter().find(|x| x.code == check::CANDY_WRAPPER_RISK).unwrap_or_else(|| panic!("{}", show(&twist)));
    let t = hit.time.unwrap();
    assert!(t > 1.8, "worst twist near the end of the 2 s clip: {t}");
    assert_eq!(hit.object, "/skins/0/joints/1");
    let bend = check::check(&import_file(&common::asset("bend.glb")).unwrap(), Options::default());
    assert!(!bend.iter().any(|x| x.code == check::CANDY_WRAPPER_RISK), "{}", show(&bend));
}

#[test]
fn clip_option_limits_the_animation_checks() {
    let scene = import_slice(&rig(Some(Defect::HemisphereFlip)), "rig.glb", None).unwrap();
    assert!(!check::check(&scene, Options { clip: Some(0) }).is_empty());
    // A clip index past the end checks no clip.
    assert!(check::check(&scene, Options { clip: Some(1) }).is_empty());
}

#[test]
fn cli_json_and_exit_codes() {
    let dir = common::temp_dir("check-cli");
    let bad = dir.join("unweighted.glb");
    std::fs::write(&bad, rig(Some(Defect::UnweightedVertex))).unwrap();
    let clean = dir.join("clean.glb");
    std::fs::write(&clean, rig(None)).unwrap();
    let run = |args: &[&str]| Command::new(common::sinew_bin()).args(args).output().unwrap();

    let out = run(&["check", bad.to_str().unwrap(), "--json"]);
    assert_eq!(out.status.code(), Some(1), "an error-level finding exits 1");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    assert_eq!(v["file"].as_str().unwrap(), bad.to_str().unwrap());
    let f = &v["findings"][0];
    assert_eq!(f["code"], "UNWEIGHTED_VERTEX");
    assert_eq!(f["severity"], "error");
    assert_eq!(f["object"], "/meshes/0/primitives/0");
    assert_eq!(f["count"], 16);
    assert!(f["message"].as_str().unwrap().contains("limb"));
    let keys: Vec<&String> = f.as_object().unwrap().keys().collect();
    assert_eq!(keys.len(), 5, "{keys:?}");

    let out = run(&["check", clean.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).contains("0 finding"));

    // Warnings alone exit 0; the table names the code.
    let warn = dir.join("flip.glb");
    std::fs::write(&warn, rig(Some(Defect::HemisphereFlip))).unwrap();
    let out = run(&["check", warn.to_str().unwrap(), "--clip", "wave"]);
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).contains("QUATERNION_HEMISPHERE_FLIP"));

    assert_eq!(run(&["check", clean.to_str().unwrap(), "--clip", "nope"]).status.code(), Some(2));
    assert_eq!(run(&["check"]).status.code(), Some(2));
    assert_eq!(run(&["check", dir.join("missing.glb").to_str().unwrap()]).status.code(), Some(1));
}

/// `--report`: the HTML table names every finding; with a GPU the worst pose is pictured
/// (findings with the same pose share one picture).
#[test]
fn cli_report_html_and_markdown() {
    let dir = common::temp_dir("check-report");
    let model = common::asset("twist.glb");
    let html = dir.join("twist.html");
    let out = Command::new(common::sinew_bin())
        .args(["check", model.to_str().unwrap(), "--report", html.to_str().unwrap()])
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let page = std::fs::read_to_string(&html).unwrap();
    assert!(page.starts_with("<!doctype html>") && page.contains("CANDY_WRAPPER_RISK"), "{page}");
    assert!(page.contains("STRETCHED_TRIANGLES") && page.contains("/skins/0/joints/1"));
    if common::gpu().is_some() {
        assert!(dir.join("twist-0.png").is_file(), "{page}");
        assert!(!dir.join("twist-1.png").exists(), "the same pose is rendered once");
        assert_eq!(page.matches("src=\"twist-0.png\"").count(), 2, "{page}");
    }
    let md = dir.join("twist.md");
    let out = Command::new(common::sinew_bin())
        .args(["check", model.to_str().unwrap(), "--report", md.to_str().unwrap(), "--json"])
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let text = std::fs::read_to_string(&md).unwrap();
    assert!(text.starts_with("# Rig check") && text.contains("| 0 | warning | `CANDY_WRAPPER_RISK` |"), "{text}");
}

/// Rewrites the JSON chunk of a GLB.
fn edit_glb(glb: &[u8], edit: impl FnOnce(&mut serde_json::Value)) -> Vec<u8> {
    let len = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
    let mut doc: serde_json::Value = serde_json::from_slice(&glb[20..20 + len]).unwrap();
    edit(&mut doc);
    let bin = &glb[20 + len + 8..];
    sinew::assets::glb_container(&serde_json::to_vec(&doc).unwrap(), bin)
}

/// A channel the importer skips shifts the kept channels' numbers: the message says so.
#[test]
fn skipped_channel_is_noted_in_the_message() {
    let glb = edit_glb(&rig(Some(Defect::HemisphereFlip)), |doc| {
        let ch = doc["animations"][0]["channels"].as_array_mut().unwrap();
        ch.insert(0, serde_json::json!({ "sampler": 1, "target": { "node": 999, "path": "rotation" } }));
    });
    let scene = import_slice(&glb, "rig.glb", None).unwrap();
    assert!(!scene.warnings.is_empty());
    let f = check::check(&scene, Options::default());
    let flip = f.iter().find(|x| x.code == check::QUATERNION_HEMISPHERE_FLIP).unwrap();
    assert!(flip.message.contains("skipped some"), "{}", flip.message);
    // Without a skipped channel there is no such note.
    let f = findings_of(&rig(Some(Defect::HemisphereFlip)));
    assert!(!f[0].message.contains("skipped some"));
}

/// Every file of the validator corpus that imports: the check finishes without panicking.
#[test]
fn validator_corpus_never_panics() {
    let Some(invalid) = common::corpus() else { return };
    let mut stack = vec![invalid];
    let mut checked = 0;
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if matches!(p.extension().and_then(|x| x.to_str()), Some("gltf" | "glb"))
                && let Ok(scene) = import_file(&p)
            {
                let _ = check::check(&scene, Options::default());
                checked += 1;
            }
        }
    }
    assert!(checked > 0);
}

/// The speed figure: a 1 000 000-triangle skinned limb with a 2 s clip, sampled at
/// 30 Hz. Prints the time; run with `--ignored` (release) to get it.
#[test]
#[ignore]
fn speed_one_million_triangles() {
    // 501 rings × 998 segments ≈ 1 000 000 side triangles (+ caps).
    let scene = import_slice(&sinew::check::rig::sized_clean(502, 998), "big.glb", None).unwrap();
    let tris = scene.summary().triangles;
    let start = std::time::Instant::now();
    let f = check::check(&scene, Options::default());
    let s = start.elapsed().as_secs_f64();
    eprintln!("check of {tris} triangles, {} clip(s): {s:.3} s, {} findings", scene.clips.len(), f.len());
    assert!(tris >= 1_000_000);
}

/// Writes the generated rigs (clean and each defect) into `$SINEW_RIGS_DIR` for
/// `scripts/check_compare.sh`, which compares two builds' `--json` on them.
#[test]
#[ignore]
fn write_rigs_for_comparison() {
    let Some(dir) = std::env::var_os("SINEW_RIGS_DIR") else { return };
    let dir = std::path::PathBuf::from(dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("rig-clean.glb"), rig(None)).unwrap();
    for d in Defect::ALL {
        std::fs::write(dir.join(format!("rig-{d:?}.glb")), rig(Some(d))).unwrap();
    }
}

/// The highlight: a headless render of a rig with a known set of vertices (ring 5's 16
/// unweighted ones; at the worst pose, the corners of the stretched triangles) shows
/// highlight-coloured pixels at the projections of exactly those vertices — computed here
/// from the camera and the CPU reference skinning, not the highlight's own code — and none
/// far from them; without the highlight there are none.
#[test]
fn highlight_marks_exactly_the_finding_vertices() {
    use sinew::anim::sample::RotationBlend;
    use sinew::headless::{RenderOptions, render_image};
    use sinew::highlight::{DOT_PX, OUTLINE_PX, is_highlight_pixel};
    use sinew::model::Model;
    use sinew::render::{OFFSCREEN_FORMAT, Renderer};
    let Some(gpu) = common::gpu() else { return };
    let cases = [
        (Defect::UnweightedVertex, check::UNWEIGHTED_VERTEX),
        (Defect::WeightsNotNormalized, check::WEIGHTS_NOT_NORMALIZED),
        (Defect::StretchedTriangles, check::STRETCHED_TRIANGLES),
    ];
    for (defect, code) in cases {
        let scene = import_slice(&rig(Some(defect)), "rig.glb", None).unwrap();
        let f = check::check(&scene, Options::default()).into_iter().find(|f| f.code == code).unwrap();
        let v = f.vertices.clone().unwrap_or_else(|| panic!("{code} carries no vertices"));
        assert_eq!((v.mesh, v.primitive), (0, 0));
        let ring = |r: u32| (r * 16..(r + 1) * 16).collect::<Vec<u32>>();
        match defect {
            Defect::UnweightedVertex => assert_eq!((v.indices.clone(), v.total), (ring(5), 16)),
            Defect::WeightsNotNormalized => assert_eq!((v.indices.clone(), v.total), (ring(0), 16)),
            // The repainted vertex of ring 30 is a corner of every stretched triangle.
            _ => assert!(v.indices.contains(&(30 * 16)) && v.total == v.indices.len(), "{v:?}"),
        }
        let model = Model::from_scene(scene);
        let mut pose = model.instance();
        if let Some((clip, t)) = f.target().seek {
            pose.pose_at(&model.scene, Some(clip), t, RotationBlend::Slerp);
        }
        let (w, h) = (480u32, 360u32);
        let opts =
            RenderOptions { width: w, height: h, show_grid: false, highlight: vec![v.clone()], ..Default::default() };
        let mut renderer = Renderer::new(&gpu, OFFSCREEN_FORMAT);
        renderer.set_scene(&gpu, &model.scene, &model.bounds);
        let lit = render_image(&gpu, &mut renderer, &model, &pose, &opts);
        let plain =
            render_image(&gpu, &mut renderer, &model, &pose, &RenderOptions { highlight: Vec::new(), ..opts.clone() });
        lit.save(common::temp_dir("check-highlight").join(format!("{code}.png"))).unwrap();

        // Where the vertices land: CPU LBS, then the camera's projection.
        let posed = sinew::skin::posed_world(&model.scene, &pose.globals);
        let prim = posed.iter().find(|p| p.mesh == 0 && p.primitive == 0).unwrap();
        let vp = opts.camera(&model).view_projection(w as f32 / h as f32);
        let spots: Vec<(f32, f32)> = v
            .indices
            .iter()
            .map(|&i| {
                let p = vp.project_point3(prim.positions[i as usize]);
                ((p.x + 1.0) * 0.5 * w as f32, (1.0 - p.y) * 0.5 * h as f32)
            })
            .collect();
        let hot = |img: &image::RgbaImage| -> Vec<(f32, f32)> {
            img.enumerate_pixels()
                .filter(|(_, _, p)| is_highlight_pixel([p[0], p[1], p[2]]))
                .map(|(x, y, _)| (x as f32 + 0.5, y as f32 + 0.5))
                .collect()
        };
        let near = |(x, y): (f32, f32), (a, b): (f32, f32)| ((x - a).powi(2) + (y - b).powi(2)).sqrt();
        let (on, off) = (hot(&lit), hot(&plain));
        assert!(off.is_empty(), "{code}: {} highlight-coloured pixels without the highlight", off.len());
        // Every pixel within a dot (plus a pixel of rasterization) of some vertex.
        let far: Vec<_> =
            on.iter().filter(|&&q| spots.iter().all(|&s| near(q, s) > DOT_PX + OUTLINE_PX + 1.0)).collect();
        assert!(far.is_empty(), "{code}: {} highlight pixels far from every vertex, e.g. {:?}", far.len(), far[0]);
        // Every vertex has highlight pixels right at it (the dot's fill is on top).
        for (i, &s) in spots.iter().enumerate() {
            let at = on.iter().filter(|&&q| near(q, s) <= DOT_PX).count();
            assert!(at >= 4, "{code}: vertex {} at {s:?} has {at} highlight pixels", v.indices[i]);
        }
        eprintln!("{code}: {} vertices, {} highlight pixels, all within a dot of them", spots.len(), on.len());
    }
}

/// `sinew render --highlight CODE` and `--highlight-finding N` draw the same picture; a code
/// the file lacks or a finding not about vertices is refused.
#[test]
fn cli_render_highlight() {
    if common::gpu().is_none() {
        return;
    }
    let dir = common::temp_dir("render-highlight");
    let model = dir.join("unweighted.glb");
    std::fs::write(&model, rig(Some(Defect::UnweightedVertex))).unwrap();
    let render = |extra: &[&str], out: &str| {
        Command::new(common::sinew_bin())
            .args(["render", model.to_str().unwrap(), "--size", "200x200", "--out"])
            .arg(dir.join(out))
            .args(extra)
            .env("XDG_RUNTIME_DIR", std::env::temp_dir())
            .output()
            .unwrap()
    };
    assert!(render(&["--highlight", "UNWEIGHTED_VERTEX"], "a.png").status.success());
    assert!(render(&["--highlight-finding", "0"], "b.png").status.success());
    let (a, b) = (image::open(dir.join("a.png")).unwrap(), image::open(dir.join("b.png")).unwrap());
    assert_eq!(a.as_bytes(), b.as_bytes());
    let hot = a.to_rgb8().pixels().filter(|p| sinew::highlight::is_highlight_pixel(p.0)).count();
    assert!(hot > 100, "{hot} highlight pixels");
    assert_eq!(render(&["--highlight", "JOINT_CAP"], "c.png").status.code(), Some(2));
    assert_eq!(render(&["--highlight-finding", "7"], "c.png").status.code(), Some(2));
    let twist = common::asset("twist.glb");
    let out = Command::new(common::sinew_bin())
        .args(["render", twist.to_str().unwrap(), "--highlight", "CANDY_WRAPPER_RISK", "--out"])
        .arg(dir.join("d.png"))
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2), "a joint finding has no vertices to highlight");
}

/// `--report` pictures a finding about vertices (here at the rest pose: unweighted vertices
/// have no worst time) with its vertices highlighted.
#[test]
fn cli_report_pictures_highlight_vertex_findings() {
    if common::gpu().is_none() {
        return;
    }
    let dir = common::temp_dir("check-report-highlight");
    let model = dir.join("unweighted.glb");
    std::fs::write(&model, rig(Some(Defect::UnweightedVertex))).unwrap();
    let md = dir.join("unweighted.md");
    let out = Command::new(common::sinew_bin())
        .args(["check", model.to_str().unwrap(), "--report", md.to_str().unwrap()])
        .env("XDG_RUNTIME_DIR", std::env::temp_dir())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1), "an error-level finding exits 1");
    let text = std::fs::read_to_string(&md).unwrap();
    assert!(text.contains("](unweighted-0.png)") && text.contains("rest pose"), "{text}");
    let img = image::open(dir.join("unweighted-0.png")).unwrap().to_rgb8();
    let hot = img.pixels().filter(|p| sinew::highlight::is_highlight_pixel(p.0)).count();
    assert!(hot > 200, "{hot} highlight pixels in the report picture");
}

/// The same normal-less tentacle stored indexed and unindexed (`gen-big --layout
/// no-normals` / `unindexed`), with a joint moved off its bind pose and another scaled
/// non-uniformly so that vertex, triangle, joint and key findings appear: the same report.
/// Codes, severities, objects, figures, times and triangle findings (counts and messages) are
/// equal; a finding about vertices names, in the unindexed file, exactly the triangle corners
/// whose indexed vertex it names there (worked out here from the indexed file's indices), and
/// its message differs only in those numbers. The unindexed file is checked with repeats
/// merged, the indexed one (whose vertices are shared already) vertex by vertex.
#[test]
fn unindexed_and_indexed_give_the_same_report() {
    use sinew::assets::{big::BigLayout, tentacle_layout};
    // 100 rings × 24: 2 400 vertices, 4 800 triangles (and the caps), 14 400 corners.
    let edit = |glb: Vec<u8>| {
        edit_glb(&glb, |doc| {
            let nodes = doc["nodes"].as_array_mut().unwrap();
            let first_joint = nodes.iter().position(|n| n.get("mesh").is_none()).unwrap();
            let tip = &mut nodes[first_joint + 3];
            let t = tip["translation"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect::<Vec<_>>();
            tip["translation"] = serde_json::json!([t[0] + 0.05, t[1], t[2]]);
            nodes[first_joint + 1]["scale"] = serde_json::json!([1.0, 1.6, 1.0]);
            // Joint 2 scaled by a clip: channel 0's quaternions read as 3-vectors (small
            // scales, so its triangles shrink far below a quarter of their rest area).
            let out = doc["animations"][0]["samplers"][0]["output"].as_u64().unwrap() as usize;
            let input = doc["animations"][0]["samplers"][0]["input"].clone();
            let quats = doc["accessors"][out].clone();
            let accessors = doc["accessors"].as_array_mut().unwrap();
            accessors.push(serde_json::json!({
                "bufferView": quats["bufferView"], "byteOffset": quats.get("byteOffset").cloned().unwrap_or(0.into()),
                "componentType": 5126, "count": quats["count"], "type": "VEC3",
            }));
            let scale_acc = accessors.len() - 1;
            let anim = &mut doc["animations"][0];
            let sampler = anim["samplers"].as_array().unwrap().len();
            anim["samplers"].as_array_mut().unwrap().push(serde_json::json!({ "input": input, "output": scale_acc }));
            anim["channels"].as_array_mut().unwrap().push(
                serde_json::json!({ "sampler": sampler, "target": { "node": first_joint + 2, "path": "scale" } }),
            );
        })
    };
    let import = |layout| import_slice(&edit(tentacle_layout(100, 24, layout)), "t.glb", None).unwrap();
    let (indexed, unindexed) = (import(BigLayout::NoNormals), import(BigLayout::Unindexed));
    let (a, b) = (check::check(&indexed, Options::default()), check::check(&unindexed, Options::default()));
    eprintln!("indexed: {}\nunindexed: {}", show(&a), show(&b));
    let codes = |f: &[Finding]| f.iter().map(|x| x.code).collect::<std::collections::BTreeSet<_>>();
    for code in [check::BIND_POSE_MISMATCH, check::NON_UNIFORM_SCALE, check::STRETCHED_TRIANGLES] {
        assert!(codes(&a).contains(code), "no {code}: {}", show(&a));
    }
    let ix = &indexed.meshes[0].primitives[0].indices;
    assert_eq!(unindexed.meshes[0].primitives[0].positions.len(), ix.len(), "one vertex per corner");
    let digits = |s: &str| s.chars().filter(|c| !c.is_ascii_digit()).collect::<String>();
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        let what = format!("{} {}", x.code, x.object);
        assert_eq!((x.code, x.severity, &x.object), (y.code, y.severity, &y.object), "{what}");
        assert_eq!((x.value, x.time, x.clip), (y.value, y.time, y.clip), "{what}");
        match (&x.vertices, &y.vertices) {
            (Some(vx), Some(vy)) if x.code != check::STRETCHED_TRIANGLES => {
                assert_eq!(vx.total, vx.indices.len(), "{what}: all the indexed vertices are listed");
                let named: std::collections::HashSet<u32> = vx.indices.iter().copied().collect();
                let corners: Vec<u32> = (0..ix.len() as u32).filter(|&c| named.contains(&ix[c as usize])).collect();
                assert_eq!(y.count, Some(corners.len()), "{what}");
                assert_eq!(vy.total, corners.len(), "{what}");
                let step = corners.len().div_ceil(check::MAX_HIGHLIGHT).max(1);
                assert_eq!(vy.indices, corners.iter().copied().step_by(step).collect::<Vec<_>>(), "{what}");
                assert_eq!(digits(&x.message), digits(&y.message), "{what}");
            }
            _ => {
                // Triangles, joints and keys are numbered alike in both files.
                assert_eq!((x.count, &x.message), (y.count, &y.message), "{what}");
            }
        }
    }
}
