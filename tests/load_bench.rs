//! `sinew bench load`: the import time of a file split into the importer's stages.

mod common;

use std::process::Command;

const STAGES: [&str; 9] =
    ["read", "parse", "validate", "buffers", "extensions", "decode", "normals", "images", "scene"];

#[test]
fn bench_load_reports_stages_that_sum_to_at_most_the_total() {
    let path = common::asset("sinew.glb");
    let out = Command::new(common::sinew_bin())
        .args(["bench", "load"])
        .arg(&path)
        .args(["--runs", "3", "--json"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let total = j["total_ms"].as_f64().expect("total_ms");
    assert!(total > 0.0, "total_ms {total}");
    let mut sum = 0.0;
    for stage in STAGES {
        let key = format!("{stage}_ms");
        let v = j[&key].as_f64().unwrap_or_else(|| panic!("{key} missing: {j}"));
        assert!(v >= 0.0, "{key} = {v}");
        sum += v;
    }
    assert!(sum <= total + 1e-9, "stages sum to {sum} ms, more than the total {total} ms: {j}");
    assert!(j["total_ms_min"].as_f64().unwrap() <= total);
    assert_eq!(j["runs"], 3);
    assert_eq!(j["bytes"].as_u64(), Some(std::fs::metadata(&path).unwrap().len()));
    assert!(j["mb_per_s"].as_f64().unwrap() > 0.0);
    assert!(j["triangles"].as_u64().unwrap() > 0);
    // The one-line summary names every stage.
    let out =
        Command::new(common::sinew_bin()).args(["bench", "load"]).arg(&path).args(["--runs", "1"]).output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    for stage in STAGES {
        assert!(text.contains(stage), "{stage} missing from {text}");
    }
}

#[test]
fn bench_load_exit_codes() {
    let run = |args: &[&str]| Command::new(common::sinew_bin()).args(args).output().unwrap();
    let asset = common::asset("sinew.glb");
    let asset = asset.to_str().unwrap();
    // Usage errors: no file, a run count out of range, an unknown flag.
    assert_eq!(run(&["bench", "load"]).status.code(), Some(2));
    assert_eq!(run(&["bench", "load", asset, "--runs", "0"]).status.code(), Some(2));
    assert_eq!(run(&["bench", "load", asset, "--frames", "3"]).status.code(), Some(2));
    // A refused file: not glTF, and a missing one.
    let dir = common::temp_dir("load-bench");
    let bad = dir.join("bad.glb");
    std::fs::write(&bad, b"glTF\x02\0\0\0\x0c\0\0\0").unwrap();
    let out = run(&["bench", "load", bad.to_str().unwrap(), "--json"]);
    assert_eq!(out.status.code(), Some(1), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(out.stdout.is_empty());
    assert!(String::from_utf8_lossy(&out.stderr).contains("bad.glb"));
    assert_eq!(run(&["bench", "load", dir.join("missing.glb").to_str().unwrap()]).status.code(), Some(1));
    let _ = std::fs::remove_dir_all(&dir);
}

/// `import_file_summary` (what `sinew info` prints) gives what the full import's summary
/// gives, and the same refusals, for every file at hand: the project's assets, a generated
/// large tentacle, the sample models and the whole validator corpus.
#[test]
fn summary_import_matches_the_full_import() {
    use sinew::scene::{ImportOptions, import_file_summary, import_file_with};
    let mut files: Vec<std::path::PathBuf> = std::fs::read_dir(common::asset(""))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "glb" || e == "gltf"))
        .collect();
    let dir = common::temp_dir("summary-import");
    let big = dir.join("tentacle.glb");
    std::fs::write(&big, sinew::assets::tentacle_with(120, 64)).unwrap();
    files.push(big);
    let mut stack: Vec<std::path::PathBuf> = common::sample("").into_iter().chain(common::corpus()).collect();
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|e| e == "glb" || e == "gltf") {
                files.push(p);
            }
        }
    }
    let (mut loaded, mut refused) = (0, 0);
    for f in &files {
        let options = ImportOptions::default();
        let full = import_file_with(f, options).map(|s| s.summary()).map_err(|e| e.to_string());
        let summary = import_file_summary(f, options).map_err(|e| e.to_string());
        assert_eq!(full, summary, "{}", f.display());
        if full.is_ok() { loaded += 1 } else { refused += 1 }
    }
    eprintln!("{} files: {loaded} loaded, {refused} refused, the same summary or refusal both ways", files.len());
    assert!(loaded >= 4);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The triangles of `model` posed at `t` of clip 0 (LBS), each as its three world positions
/// starting from the smallest, sorted: a layout-independent picture of the mesh.
fn posed_triangles(model: &sinew::model::Model, t: f32) -> Vec<[f32; 9]> {
    let mut pose = model.instance();
    pose.pose_at(&model.scene, Some(0), t, sinew::anim::sample::RotationBlend::Slerp);
    let posed = sinew::skin::posed_world(&model.scene, &pose.globals);
    let mut out = Vec::new();
    for p in &posed {
        let prim = &model.scene.meshes[p.mesh].primitives[p.primitive];
        for tri in prim.indices.chunks(3) {
            let v = [0, 1, 2].map(|k| p.positions[tri[k] as usize].to_array());
            let r = (0..3).min_by(|&a, &b| v[a].partial_cmp(&v[b]).unwrap()).unwrap();
            let mut t = [0.0f32; 9];
            for k in 0..3 {
                t[3 * k..3 * k + 3].copy_from_slice(&v[(r + k) % 3]);
            }
            out.push(t);
        }
    }
    out.sort_by(|a, b| a.partial_cmp(b).unwrap());
    out
}

#[test]
fn every_gen_big_layout_stores_the_same_posed_triangles() {
    use sinew::assets::big::BigLayout;
    let dir = common::temp_dir("layouts");
    let (rings, segments) = (40, 50);
    let load = |layout: BigLayout| {
        let path = dir.join(format!("big-{}.glb", layout.name()));
        std::fs::write(&path, sinew::assets::tentacle_layout(rings, segments, layout)).unwrap();
        let m = sinew::model::Model::load(&path).unwrap_or_else(|e| panic!("{}: {e}", layout.name()));
        assert!(m.scene.warnings.is_empty(), "{}: {:?}", layout.name(), m.scene.warnings);
        m
    };
    let reference = load(BigLayout::Normals);
    let want = posed_triangles(&reference, 0.7);
    assert_eq!(want.len(), 2 * (rings - 1) * segments + 2 * segments);
    for (name, layout) in BigLayout::ALL {
        let m = load(layout);
        let got = posed_triangles(&m, 0.7);
        assert_eq!(got.len(), want.len(), "{name}: triangle count");
        let worst =
            got.iter().zip(&want).flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs())).fold(0.0, f32::max);
        assert!(worst < 1e-5, "{name}: a posed triangle is {worst} away from the normals layout's");
        let prims: usize = m.scene.meshes.iter().map(|x| x.primitives.len()).sum();
        let flat = m.scene.meshes.iter().flat_map(|x| &x.primitives).all(|p| p.flat);
        match layout {
            BigLayout::ManyPrims => assert_eq!(prims, sinew::assets::big::PARTS_PRIMS, "{name}"),
            BigLayout::ManyNodes => assert_eq!(m.scene.meshes.len(), sinew::assets::big::PARTS_NODES, "{name}"),
            BigLayout::NoNormals | BigLayout::Unindexed => assert!(flat, "{name}: drawn flat"),
            _ => assert!(!flat && prims == 1, "{name}"),
        }
    }
    // The file format itself: unindexed has no indices, sparse has a sparse POSITION.
    let json = |l: BigLayout| sinew::scene::ext::raw_json(&sinew::assets::tentacle_layout(rings, segments, l)).unwrap();
    assert!(json(BigLayout::Unindexed)["meshes"][0]["primitives"][0].get("indices").is_none());
    let s = json(BigLayout::Sparse);
    let pos = s["meshes"][0]["primitives"][0]["attributes"]["POSITION"].as_u64().unwrap() as usize;
    assert!(s["accessors"][pos]["sparse"]["count"].as_u64().unwrap() > 0);
}
