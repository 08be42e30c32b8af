//! `sinew plot`: the spacing and timing chart as PNG and SVG, end to end through the binary.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use glam::Vec3;
use serde_json::json;

/// A file whose node "mover" (child of "still") goes from 0 to 3 along X in one second with
/// `interpolation`: LINEAR, or CUBICSPLINE with zero tangents (an ease at both keys).
fn mover_file(tag: &str, interpolation: &str) -> PathBuf {
    let mut g = sinew::assets::GlbWriter::default();
    let input = g.times(&[0.0, 1.0]);
    let (a, b) = (Vec3::ZERO, Vec3::X * 3.0);
    let values = if interpolation == "CUBICSPLINE" { vec![a, a, a, a, b, a] } else { vec![a, b] };
    let output = g.vec3(&values, false, None);
    let bytes = g.finish(json!({
        "scene": 0,
        "scenes": [{ "nodes": [0] }],
        "nodes": [{ "name": "still", "children": [1] }, { "name": "mover" }],
        "animations": [{ "name": "move",
            "samplers": [{ "input": input, "output": output, "interpolation": interpolation }],
            "channels": [{ "sampler": 0, "target": { "node": 1, "path": "translation" } }] }],
    }));
    common::write_model(tag, &[("mover.glb", &bytes)])
}

fn plot(file: &Path, args: &[&str]) -> std::process::Output {
    Command::new(common::sinew_bin()).arg("plot").arg(file).args(args).output().unwrap()
}

fn near(p: &image::Rgb<u8>, c: [u8; 3]) -> bool {
    (0..3).all(|i| (p.0[i] as i32 - c[i] as i32).abs() <= 12)
}

/// Rows of the top band (the speed curve) holding pixels of the speed colour.
fn speed_rows(png: &Path) -> (u32, u32, Vec<u32>) {
    let img = image::open(png).unwrap().to_rgb8();
    let (w, h) = img.dimensions();
    let rows =
        (0..h * 2 / 5).filter(|&y| (0..w).any(|x| near(img.get_pixel(x, y), sinew::plot::SPEED_COLOR))).collect();
    (w, h, rows)
}

#[test]
fn png_has_the_size_and_the_speed_curve_and_shows_the_ease() {
    let dir = common::temp_dir("plot-png");
    let (lin, cub) = (dir.join("linear.png"), dir.join("cubic.png"));
    for (file, out) in [(mover_file("plot-lin", "LINEAR"), &lin), (mover_file("plot-cub", "CUBICSPLINE"), &cub)] {
        let o = plot(&file, &["--joint", "mover", "--out", out.to_str().unwrap(), "--size", "640x420"]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let (w, h, linear) = speed_rows(&lin);
    assert_eq!((w, h), (640, 420));
    let (_, _, cubic) = speed_rows(&cub);
    // Constant speed is one flat line (a stroke 2 px wide); the ease rises and falls.
    assert!(!linear.is_empty() && linear.len() <= 4, "linear speed rows {linear:?}");
    assert!(cubic.len() > 40, "cubic speed covers {} rows", cubic.len());
    assert_ne!(std::fs::read(&lin).unwrap(), std::fs::read(&cub).unwrap());
}

#[test]
fn svg_is_xml_with_a_line_per_series() {
    let dir = common::temp_dir("plot-svg");
    let out = dir.join("chart.svg");
    let file = mover_file("plot-svg-model", "CUBICSPLINE");
    let o = plot(&file, &["--joint", "mover", "--fps", "24", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(&out).unwrap();
    let mut reader = quick_xml::Reader::from_str(&svg);
    let mut strokes = Vec::new();
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Eof) => break,
            Ok(quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e)) => {
                if matches!(e.name().as_ref(), b"polyline" | b"path") {
                    let stroke =
                        e.try_get_attribute("stroke").unwrap().map(|a| String::from_utf8_lossy(&a.value).into_owned());
                    strokes.extend(stroke);
                }
            }
            Ok(_) => {}
            Err(e) => panic!("the SVG is not XML at {}: {e}", reader.buffer_position()),
        }
    }
    let hex = |c: [u8; 3]| format!("#{:02X}{:02X}{:02X}", c[0], c[1], c[2]);
    for (series, c) in [("speed", sinew::plot::SPEED_COLOR), ("angular", sinew::plot::ANGULAR_COLOR)] {
        assert_eq!(strokes.iter().filter(|s| **s == hex(c)).count(), 1, "{series}: one line");
    }
    // The ruler: one tick per in-between frame (23 at 24 fps between keys at 0 and 1 s).
    let ticks = strokes.iter().filter(|s| **s == hex(sinew::plot::RULER_COLOR)).count();
    assert_eq!(ticks, 23);
}

#[test]
fn bad_requests_exit_2_and_say_why() {
    let file = mover_file("plot-bad", "LINEAR");
    let dir = common::temp_dir("plot-bad-out");
    let png = dir.join("x.png");
    let png = png.to_str().unwrap();
    let cases: [(&[&str], &str); 5] = [
        (&["--joint", "nobody", "--out", png], "no joint \"nobody\""),
        (&["--joint", "mover", "--out", "chart.pdf"], "the chart is written as .png or .svg"),
        (&["--joint", "still", "--out", png], "no clip of mover.glb (1 clips) has tracks for joint \"still\""),
        (
            &["--joint", "still", "--clip", "move", "--out", png],
            "has no translation, rotation or scale track for node \"still\"",
        ),
        (&["--joint", "mover", "--clip", "walk", "--out", png], "no clip \"walk\""),
    ];
    for (args, want) in cases {
        let o = plot(&file, args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
    assert!(!Path::new(png).exists(), "nothing is written on a bad request");
    let o = plot(&file, &["--joint", "mover", "--fps", "0", "--out", png]);
    assert_eq!(o.status.code(), Some(2), "{}", String::from_utf8_lossy(&o.stderr));
}

/// Every animated node of every clip of the project's assets (and of the shared samples when
/// present) charts with finite values, fractions rising from 0 to 1, and one speed per frame
/// step.
#[test]
fn every_animated_joint_of_every_model_charts_with_finite_values() {
    let mut files: Vec<PathBuf> =
        ["sinew.glb", "sinew-tentacle.glb", "twist.glb", "bend.glb"].iter().map(|n| common::asset(n)).collect();
    if let Some(dir) = common::samples() {
        files.extend(
            ["CesiumMan.glb", "Fox.glb", "RiggedSimple.glb", "SimpleSkin.gltf"].map(|n| dir.join("gltf").join(n)),
        );
    }
    let mut charts = 0;
    for file in &files {
        let scene = sinew::scene::import_file(file).unwrap();
        for clip in &scene.clips {
            let mut nodes: Vec<usize> =
                clip.tracks.iter().filter(|t| t.property != sinew::anim::Property::Weights).map(|t| t.node).collect();
            nodes.sort_unstable();
            nodes.dedup();
            for node in nodes {
                let blend = sinew::anim::sample::RotationBlend::Slerp;
                let s = sinew::anim::spacing::spacing_chart(&scene, clip, node, 30.0, blend).unwrap();
                let what = format!("{} clip {:?} node {node}", file.display(), clip.name);
                assert_eq!(s.speed.len(), s.frames.len() - 1, "{what}");
                let finite = |v: &[(f32, f32)]| v.iter().all(|&(t, x)| t.is_finite() && x.is_finite() && x >= 0.0);
                assert!(finite(&s.speed) && finite(&s.angular_speed), "{what}");
                for iv in &s.intervals {
                    let f: Vec<f32> = iv.inbetweens.iter().map(|p| p.1).collect();
                    assert!(
                        f.windows(2).all(|w| w[0] <= w[1]) && f.iter().all(|x| (0.0..=1.0).contains(x)),
                        "{what}: {f:?}"
                    );
                    assert!(iv.start_ratio.is_finite() && iv.end_ratio.is_finite(), "{what}");
                }
                charts += 1;
            }
        }
    }
    assert!(charts > 20, "only {charts} charts");
    eprintln!("{charts} charts from {} files", files.len());
}
