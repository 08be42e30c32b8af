//! Import of the third-party sample models (counts from shared/samples/gltf/LICENSES.md), the
//! project's own assets, and the Khronos validator's corpus of bad files.

mod common;

use sinew::anim::{Interpolation, Property};
use sinew::scene::{Scene, import_file};

fn load(name: &str) -> Option<Scene> {
    let path = common::sample(name)?;
    Some(import_file(&path).unwrap_or_else(|e| panic!("{name}: {e}")))
}

fn interpolations(scene: &Scene) -> Vec<Interpolation> {
    let mut v: Vec<_> = scene.clips.iter().flat_map(|c| c.tracks.iter().map(|t| t.interpolation)).collect();
    v.sort_by_key(|i| *i as u8);
    v.dedup();
    v
}

#[test]
fn cesium_man_has_one_skin_of_19_joints_and_one_clip() {
    let Some(s) = load("CesiumMan.glb") else { return };
    let sum = s.summary();
    assert_eq!((sum.skins, sum.joints, sum.clips.len()), (1, 19, 1));
    assert_eq!((sum.meshes, sum.primitives, sum.vertices, sum.triangles), (1, 1, 3273, 4672));
    assert_eq!(interpolations(&s), vec![Interpolation::Step, Interpolation::Linear]);
    assert_eq!(s.textures.len(), 1, "CesiumMan has one base colour texture");
    assert!(s.meshes[0].primitives[0].is_skinned());
    assert!(sum.clips[0].duration > 1.0);
}

#[test]
fn rigged_simple_has_one_skin_of_4_joints() {
    let Some(s) = load("RiggedSimple.glb") else { return };
    let sum = s.summary();
    assert_eq!((sum.skins, sum.joints, sum.clips.len()), (1, 4, 1));
    assert_eq!(interpolations(&s), vec![Interpolation::Step, Interpolation::Linear]);
}

#[test]
fn fox_has_24_joints_and_three_linear_clips() {
    let Some(s) = load("Fox.glb") else { return };
    let sum = s.summary();
    assert_eq!((sum.skins, sum.joints), (1, 24));
    let names: Vec<&str> = sum.clips.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["Survey", "Walk", "Run"]);
    assert_eq!(interpolations(&s), vec![Interpolation::Linear]);
}

#[test]
fn simple_skin_reads_data_uri_buffers() {
    let Some(s) = load("SimpleSkin.gltf") else { return };
    let sum = s.summary();
    assert_eq!((sum.skins, sum.joints, sum.clips.len()), (1, 2, 1));
    // No NORMAL in the file: flat normals, as glTF 2.0 §3.7.2.1 requires, so each of the 8
    // triangles has its own 3 vertices (the file has 10 shared ones).
    assert_eq!((sum.vertices, sum.triangles), (24, 8));
    let p = &s.meshes[0].primitives[0];
    // The tutorial's mesh spans (0, 0, 0) to (1, 2, 0).
    assert!(p.positions.contains(&glam::Vec3::ZERO) && p.positions.contains(&glam::Vec3::new(1.0, 2.0, 0.0)));
    for t in p.indices.chunks_exact(3) {
        let [a, b, c] = [t[0], t[1], t[2]].map(|i| p.positions[i as usize]);
        let face = (b - a).cross(c - a).normalize();
        for &i in t {
            let n = p.normals[i as usize];
            assert!((n - face).length() < 1e-5, "vertex {i}: normal {n} is not its face's {face}");
        }
    }
}

#[test]
fn morph_stress_test_has_clips_and_no_skin() {
    let Some(s) = load("MorphStressTest.gltf") else { return };
    let sum = s.summary();
    assert_eq!(sum.skins, 0);
    let names: Vec<&str> = sum.clips.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["Individuals", "Pulse", "TheWave"]);
    assert!(s.clips.iter().all(|c| c.tracks.iter().all(|t| t.property == Property::Weights)));
}

#[test]
fn own_default_asset_matches_its_generator() {
    let path = common::asset(sinew::assets::DEFAULT_MODEL);
    let on_disk = std::fs::read(&path).expect("assets/ has the default model");
    assert!(
        on_disk == sinew::assets::tentacle(),
        "assets/{} is stale: run `sinew gen-assets assets`",
        sinew::assets::DEFAULT_MODEL
    );
    let s = import_file(&path).unwrap();
    assert_eq!(s.summary().joints, 4);
}

#[test]
fn refusals_name_the_object_and_the_problem() {
    // A JOINTS_0 value past the end of the skin, in a file built in memory.
    let bytes = sinew::assets::tentacle();
    let mut g = gltf_json_of(&bytes);
    g["skins"][0]["joints"] = serde_json::json!([1, 2]);
    let err = sinew::scene::import_slice(&rebuild(&bytes, &g), "bad.glb", None).unwrap_err().to_string();
    assert!(
        err.contains("JOINTS_0 of mesh 0 primitive 0") && err.contains("out of range for skin 0 with 2 joints"),
        "{err}"
    );

    let err = sinew::scene::import_slice(b"not a gltf", "x.gltf", None).unwrap_err().to_string();
    assert!(err.contains("not a valid glTF"), "{err}");

    // A tiny file must not make a huge allocation: 100 M zero-filled positions are refused.
    let huge = br#"{"asset":{"version":"2.0"},
        "accessors":[{"componentType":5126,"count":100000000,"type":"VEC3","min":[0,0,0],"max":[0,0,0]}],
        "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]}"#;
    let err = sinew::scene::import_slice(huge, "huge.gltf", None).unwrap_err().to_string();
    assert!(
        err.contains("accessor 0 (POSITION of mesh 0 primitive 0)") && err.contains("without a buffer view"),
        "{err}"
    );

    // Every truncation of a valid GLB is refused (or loads), never a panic.
    for cut in (0..bytes.len()).step_by(97) {
        if let Err(e) = sinew::scene::import_slice(&bytes[..cut], "cut.glb", None) {
            assert!(!e.to_string().contains("internal error"), "cut at {cut}: {e}");
        }
    }
}

/// The JSON chunk of a GLB.
fn gltf_json_of(glb: &[u8]) -> serde_json::Value {
    let len = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
    serde_json::from_slice(&glb[20..20 + len]).unwrap()
}

/// The same GLB with its JSON chunk replaced.
fn rebuild(glb: &[u8], json: &serde_json::Value) -> Vec<u8> {
    let len = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
    // The binary chunk after its 8-byte header.
    let bin = &glb[20 + len + 8..];
    sinew::assets::glb_container(&serde_json::to_vec(json).unwrap(), bin)
}

/// Every file of the validator corpus: never a panic; a refusal has a message that names a
/// place (JSON pointer or object index); files the validator finds error-free load, except
/// the few that the `gltf` crate's JSON parser cannot read (listed, so the list cannot grow
/// unnoticed).
#[test]
fn validator_corpus_never_panics_and_valid_files_load() {
    let Some(dir) = common::samples() else { return };
    let known_parser_limits = [
        "accessor/unknown_type.gltf",
        "glb/extra_data.glb",
        "json/integer_written_as_float.gltf",
        "root/extras_non_object.gltf",
        "root/named_objects.gltf",
        "root/unused_objects.gltf",
        "scene/custom_property.gltf",
    ];
    let invalid = dir.join("invalid");
    let mut files = Vec::new();
    let mut stack = vec![invalid.clone()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if matches!(p.extension().and_then(|x| x.to_str()), Some("gltf" | "glb")) {
                files.push(p);
            }
        }
    }
    files.sort();
    assert!(files.len() > 100, "corpus has {} files", files.len());
    let (mut loaded, mut refused, mut unexpected) = (0, 0, Vec::new());
    for f in &files {
        let rel = f.strip_prefix(&invalid).unwrap().to_string_lossy().replace('\\', "/");
        let report: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(format!("{}.report.json", f.display())).unwrap()).unwrap();
        let errors = report["issues"]["numErrors"].as_u64().unwrap();
        match import_file(f) {
            Ok(_) => loaded += 1,
            Err(e) => {
                refused += 1;
                let msg = e.to_string();
                assert!(!msg.contains("internal error"), "{rel}: import panicked inside: {msg}");
                assert!(msg.len() > 10, "{rel}: message too short: {msg:?}");
                if errors == 0 && !known_parser_limits.contains(&rel.as_str()) {
                    unexpected.push(format!("{rel}: {msg}"));
                }
            }
        }
    }
    eprintln!("validator corpus: {} files, {loaded} loaded, {refused} refused", files.len());
    assert!(unexpected.is_empty(), "error-free files refused:\n{}", unexpected.join("\n"));
}

/// A one-node file whose only animation rotates node 0 with these keys.
fn rotation_clip_file(times: &[f32], rotations: &[glam::Quat], interpolation: &str) -> Vec<u8> {
    let mut g = sinew::assets::GlbWriter::default();
    let input = g.times(times);
    let output = g.quats(rotations);
    g.finish(serde_json::json!({
        "scene": 0,
        "scenes": [{ "nodes": [0] }],
        "nodes": [{ "name": "spinner" }],
        "animations": [{ "name": "spin",
            "samplers": [{ "input": input, "output": output, "interpolation": interpolation }],
            "channels": [{ "sampler": 0, "target": { "node": 0, "path": "rotation" } }] }],
    }))
}

fn import_warnings(bytes: &[u8]) -> (Scene, String) {
    let s = sinew::scene::import_slice(bytes, "anim.glb", None).expect("a bad channel is skipped, not the file");
    let w = s.warnings.join("\n");
    (s, w)
}

#[test]
fn animation_validation_names_animation_sampler_and_key() {
    use glam::Quat;
    let q = Quat::IDENTITY;
    // Key times must increase strictly.
    let (s, w) = import_warnings(&rotation_clip_file(&[0.0, 1.0, 1.0, 2.0], &[q; 4], "LINEAR"));
    assert!(s.clips[0].tracks.is_empty(), "the bad channel is skipped");
    assert!(w.contains("animation 0 (spin) sampler 0") && w.contains("key 2 time 1 is not after key 1"), "{w}");
    // NaN times are caught the same way.
    let (_, w) = import_warnings(&rotation_clip_file(&[0.0, f32::NAN, 2.0], &[q; 3], "LINEAR"));
    assert!(w.contains("key 1 time NaN is not after key 0"), "{w}");
    // Output count must match the sampler (3× for CUBICSPLINE).
    let (_, w) = import_warnings(&rotation_clip_file(&[0.0, 1.0, 2.0], &[q; 2], "LINEAR"));
    assert!(w.contains("has 2 values, 3 keys with Linear interpolation need 3"), "{w}");
    let (_, w) = import_warnings(&rotation_clip_file(&[0.0, 1.0], &[q; 2], "CUBICSPLINE"));
    assert!(w.contains("need 6"), "{w}");
    let (s, w) = import_warnings(&rotation_clip_file(&[0.0, 1.0], &[q; 6], "CUBICSPLINE"));
    assert!(w.is_empty() && s.clips[0].tracks.len() == 1, "a valid cubic track loads: {w}");
    // Zero rotations are refused; non-unit ones are normalized with a warning.
    let (s, w) = import_warnings(&rotation_clip_file(&[0.0, 1.0], &[q, Quat::from_xyzw(0.0, 0.0, 0.0, 0.0)], "LINEAR"));
    assert!(s.clips[0].tracks.is_empty() && w.contains("rotation 1 is zero"), "{w}");
    let (s, w) = import_warnings(&rotation_clip_file(&[0.0, 1.0], &[q, Quat::from_xyzw(0.0, 0.0, 0.0, 2.0)], "LINEAR"));
    assert!(w.contains("rotation 1 has length 2.0000; normalized"), "{w}");
    let sinew::anim::Keys::Quat(keys) = &s.clips[0].tracks[0].keys else { panic!("rotation keys") };
    assert!((keys[1].length() - 1.0).abs() < 1e-6);
}

/// Random byte corruption of a valid file (fixed seed): import refuses or loads, and whatever
/// loads can be posed and skinned over its clip without a panic or a non-finite vertex.
#[test]
fn corrupted_files_never_panic_or_produce_nan() {
    let good = sinew::assets::tentacle();
    let mut seed = 0x9E3779B97F4A7C15u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    let (mut loaded, mut refused) = (0, 0);
    for _ in 0..2000 {
        let mut bytes = good.clone();
        for _ in 0..(1 + next() % 8) {
            let at = (next() as usize) % bytes.len();
            bytes[at] = next() as u8;
        }
        match sinew::scene::import_slice(&bytes, "fuzz.glb", None) {
            Ok(scene) => {
                loaded += 1;
                let mut model = sinew::model::Model::from_scene(scene);
                for clip in 0..model.scene.clips.len() {
                    let d = model.scene.clips[clip].duration;
                    for t in [0.0, d * 0.5, d] {
                        model.pose_at(Some(clip), t, sinew::anim::sample::RotationBlend::Slerp);
                        for p in sinew::skin::posed_world(&model.scene, &model.globals) {
                            assert!(p.positions.iter().all(|v| v.is_finite()), "non-finite vertex after corruption");
                        }
                    }
                }
            }
            Err(e) => {
                refused += 1;
                assert!(!e.to_string().contains("internal error"), "{e}");
            }
        }
    }
    eprintln!("corruption: {loaded} loaded, {refused} refused");
}
