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
