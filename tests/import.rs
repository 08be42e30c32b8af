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
    // No NORMAL in the file: glTF 2.0 §3.7.2.1 asks for flat normals. The accessor's 10 shared
    // vertices stay as they are (the renderer derives each face's normal), marked flat, with
    // zero normals standing for "none".
    assert_eq!((sum.vertices, sum.triangles), (10, 8));
    let p = &s.meshes[0].primitives[0];
    assert!(p.flat, "a primitive without NORMAL must be marked flat");
    assert!(p.normals.iter().all(|n| *n == glam::Vec3::ZERO) && p.normals.len() == 10);
    // The tutorial's mesh spans (0, 0, 0) to (1, 2, 0).
    assert!(p.positions.contains(&glam::Vec3::ZERO) && p.positions.contains(&glam::Vec3::new(1.0, 2.0, 0.0)));
    // A file with normals is not flat.
    if let Some(c) = load("CesiumMan.glb") {
        assert!(c.meshes.iter().flat_map(|m| &m.primitives).all(|p| !p.flat));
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
    let path = common::asset(sinew::assets::TENTACLE_MODEL);
    let on_disk = std::fs::read(&path).expect("assets/ has the default model");
    assert!(
        on_disk == sinew::assets::tentacle(),
        "assets/{} is stale: run `sinew gen-assets assets`",
        sinew::assets::TENTACLE_MODEL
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

    // A tiny file must not make a huge allocation: 10 M zero-filled positions are refused.
    let huge = br#"{"asset":{"version":"2.0"},
        "accessors":[{"componentType":5126,"count":10000000,"type":"VEC3","min":[0,0,0],"max":[0,0,0]}],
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
    rebuild_text(glb, &serde_json::to_vec(json).unwrap())
}

/// The same GLB with its JSON chunk replaced by `text` (which need not be valid JSON).
fn rebuild_text(glb: &[u8], text: &[u8]) -> Vec<u8> {
    let len = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
    // The binary chunk after its 8-byte header.
    let bin = &glb[20 + len + 8..];
    sinew::assets::glb_container(text, bin)
}

/// Files whose behaviour does not yet match the validator's verdict, each with the reason.
/// The corpus test fails when a file outside this list mismatches, and when a listed file
/// starts to match (so the list can only shrink).
const KNOWN_GAPS: &[(&str, &str)] = &[];

/// What importing one corpus file gave.
enum Outcome {
    Clean,
    Warned(Vec<String>),
    Refused(String),
}

/// The validator's corpus: every file with errors loads with a warning naming an object the
/// report points at, or is refused with a message naming it; every error-free file loads;
/// nothing panics. Prints the table and fails on any mismatch outside [`KNOWN_GAPS`].
#[test]
fn validator_corpus_matches_the_validator() {
    let Some(invalid) = common::corpus() else { return };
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
    assert!(files.len() >= 60, "corpus has {} files", files.len());
    // [error-free, with errors] x [clean, warned, refused, mismatch]
    let mut table = [[0usize; 4]; 2];
    let (mut mismatches, mut fixed_gaps, mut lines) = (Vec::new(), Vec::new(), Vec::new());
    for f in &files {
        let rel = f.strip_prefix(&invalid).unwrap().to_string_lossy().replace('\\', "/");
        let report: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(format!("{}.report.json", f.display())).unwrap()).unwrap();
        let errors = report["issues"]["numErrors"].as_u64().unwrap();
        let pointers: Vec<String> = report["issues"]["messages"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|m| m["severity"].as_u64() == Some(0))
            .map(|m| m["pointer"].as_str().unwrap_or("").to_string())
            .collect();
        let outcome = match import_file(f) {
            Ok(s) if s.warnings.is_empty() => Outcome::Clean,
            Ok(s) => Outcome::Warned(s.warnings),
            Err(e) => Outcome::Refused(e.to_string()),
        };
        if let Outcome::Refused(msg) = &outcome {
            assert!(!msg.contains("internal error"), "{rel}: import panicked inside: {msg}");
        }
        let named = |msgs: &[String]| pointers.iter().any(|p| msgs.iter().any(|m| common::names_object(m, p)));
        let (column, problem) = match (&outcome, errors) {
            (Outcome::Clean, 0) => (0, None),
            (Outcome::Warned(_), 0) => (1, None),
            (Outcome::Refused(m), 0) => (2, Some(format!("error-free file refused: {m}"))),
            (Outcome::Clean, _) => (0, Some(format!("loaded without a warning; validator: {pointers:?}"))),
            (Outcome::Warned(w), _) if named(w) => (1, None),
            (Outcome::Warned(w), _) => (1, Some(format!("no warning names {pointers:?}: {w:?}"))),
            (Outcome::Refused(m), _) if named(std::slice::from_ref(m)) => (2, None),
            (Outcome::Refused(m), _) => (2, Some(format!("refusal does not name {pointers:?}: {m}"))),
        };
        let row = usize::from(errors > 0);
        let gap = KNOWN_GAPS.iter().find(|(name, _)| *name == rel);
        match (problem, gap) {
            (Some(p), None) => {
                table[row][3] += 1;
                mismatches.push(format!("{rel}: {p}"));
            }
            (Some(_), Some(_)) => {
                table[row][3] += 1;
                table[row][column] += 1;
            }
            (None, Some(_)) => {
                fixed_gaps.push(rel.clone());
                table[row][column] += 1;
            }
            (None, None) => table[row][column] += 1,
        }
        // The message that names a reported object (else the first one), as evidence.
        let first = match &outcome {
            Outcome::Clean => String::new(),
            Outcome::Warned(w) => {
                w.iter().find(|m| pointers.iter().any(|p| common::names_object(m, p))).unwrap_or(&w[0]).clone()
            }
            Outcome::Refused(m) => m.clone(),
        };
        lines.push(format!("  {rel:<52} {errors:>3} {:<8} {first}", ["clean", "warned", "refused"][column]));
    }
    eprintln!("validator corpus, {} files (errors: the validator's count):", files.len());
    for l in &lines {
        eprintln!("{l}");
    }
    eprintln!("                       loaded clean | loaded with warnings | refused with message | mismatches");
    for (row, name) in ["validator: no errors", "validator: errors   "].iter().enumerate() {
        let [c, w, r, m] = table[row];
        eprintln!("  {name}  {c:>12} | {w:>20} | {r:>20} | {m:>10}");
    }
    eprintln!("known gaps ({}):", KNOWN_GAPS.len());
    for (name, why) in KNOWN_GAPS {
        eprintln!("  {name}: {why}");
    }
    assert!(mismatches.is_empty(), "{} files do not match the validator:\n{}", mismatches.len(), mismatches.join("\n"));
    assert!(fixed_gaps.is_empty(), "these files match now; remove them from KNOWN_GAPS: {fixed_gaps:?}");
}

#[test]
fn names_object_matches_kind_and_index() {
    assert!(common::names_object("accessor 3 (POSITION of mesh 0 primitive 0): bad", "/accessors/3/min/0"));
    assert!(common::names_object("at /accessors/3: bad", "/accessors/3"));
    assert!(!common::names_object("accessor 31: bad", "/accessors/3"));
    assert!(!common::names_object("accessor 2: bad", "/accessors/3"));
    assert!(common::names_object("mesh 0 primitive 1: skipped", "/meshes/0/primitives/1/attributes/POSITION"));
    assert!(common::names_object("buffer view 0: too long", "/bufferViews/0/byteLength"));
    assert!(common::names_object("anything", ""));
    assert!(common::names_object("/asset/version: 1.0 is not supported", "/asset/version"));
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
/// loads has unit normals and can be posed and skinned (LBS and DQS) over its clip without a
/// panic or a non-finite position or normal. About a quarter of the mutations leave a loadable
/// file (most refusals are indices or joints knocked out of range): a loader that refused
/// everything would fail here, and so would one that refused nothing.
#[test]
fn corrupted_files_never_panic_or_produce_nan() {
    use sinew::skin::Skinning;
    let good = sinew::assets::tentacle();
    let mut seed = 0x9E3779B97F4A7C15u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    let runs = 2000;
    let (mut loaded, mut refused, mut with_warnings) = (0, 0, 0);
    for run in 0..runs {
        let mut bytes = good.clone();
        for _ in 0..(1 + next() % 8) {
            let at = (next() as usize) % bytes.len();
            bytes[at] = next() as u8;
        }
        match sinew::scene::import_slice(&bytes, "fuzz.glb", None) {
            Ok(scene) => {
                loaded += 1;
                with_warnings += usize::from(!scene.warnings.is_empty());
                for p in scene.meshes.iter().flat_map(|m| &m.primitives) {
                    // Unit normals, or, for a primitive without NORMAL (drawn flat), zeros.
                    assert!(
                        p.normals.iter().all(|n| if p.flat {
                            *n == glam::Vec3::ZERO
                        } else {
                            n.is_finite() && (n.length() - 1.0).abs() < 1e-4
                        }),
                        "run {run}: imported normals must be finite and unit (zero when flat)"
                    );
                }
                let model = sinew::model::Model::from_scene(scene);
                let mut pose = model.instance();
                for clip in 0..model.scene.clips.len() {
                    let d = model.scene.clips[clip].duration;
                    for t in [0.0, d * 0.5, d] {
                        pose.pose_at(&model.scene, Some(clip), t, sinew::anim::sample::RotationBlend::Slerp);
                        for skinning in [Skinning::Lbs, Skinning::Dqs] {
                            for p in sinew::skin::posed_world_with(&model.scene, &pose.globals, skinning) {
                                assert!(
                                    p.positions.iter().all(|v| v.is_finite()),
                                    "run {run}: non-finite vertex ({skinning:?})"
                                );
                                assert!(
                                    p.normals.iter().all(|n| n.is_finite()),
                                    "run {run}: non-finite normal ({skinning:?})"
                                );
                            }
                        }
                    }
                }
            }
            Err(e) => {
                refused += 1;
                assert!(!e.to_string().contains("internal error"), "run {run}: {e}");
            }
        }
    }
    eprintln!("corruption: {runs} runs, {loaded} loaded ({with_warnings} with warnings), {refused} refused");
    assert!(loaded * 10 >= runs, "only {loaded} of {runs} mutated files loaded (about a quarter should)");
    assert!(refused > 0, "no mutation was refused: the checks see nothing");
}

// ---- scenes, size limits and what a file may read ------------------------------------

/// A `.gltf` with one triangle mesh read from buffer 0 at `uri` (36 bytes declared), drawn by
/// node 0 at x = -5 and node 1 at x = +5, which are the roots of scene 0 and scene 1.
fn two_scene_gltf(uri: &str, default_scene: Option<usize>) -> Vec<u8> {
    let mut g = serde_json::json!({
        "asset": { "version": "2.0" },
        "buffers": [{ "uri": uri, "byteLength": 36 }],
        "bufferViews": [{ "buffer": 0, "byteLength": 36 }],
        "accessors": [{ "bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                        "min": [0, 0, 0], "max": [1, 1, 0] }],
        "meshes": [{ "primitives": [{ "attributes": { "POSITION": 0 } }] }],
        "nodes": [{ "mesh": 0, "translation": [-5, 0, 0] }, { "mesh": 0, "translation": [5, 0, 0] }],
        "scenes": [{ "nodes": [0] }, { "nodes": [1] }],
    });
    if let Some(s) = default_scene {
        g["scene"] = s.into();
    }
    serde_json::to_vec(&g).unwrap()
}

#[test]
fn only_the_default_scene_is_drawn() {
    for (default, drawn, x) in [(None, 0, -5.0), (Some(0), 0, -5.0), (Some(1), 1, 5.0)] {
        let path = common::write_model(
            "scenes",
            &[("two.gltf", &two_scene_gltf("tri.bin", default)), ("tri.bin", &common::triangle_bytes())],
        );
        let scene = import_file(&path).unwrap();
        assert_eq!(scene.nodes.len(), 2, "every node is kept");
        assert_eq!(scene.roots, vec![drawn], "scene {default:?}");
        assert_eq!(scene.mesh_nodes().collect::<Vec<_>>(), vec![drawn], "scene {default:?}: only its node is drawn");
        let model = sinew::model::Model::from_scene(scene);
        let posed = sinew::skin::posed_world(&model.scene, &model.instance().globals);
        assert_eq!(posed.len(), 1, "scene {default:?}: one primitive drawn");
        assert!(
            posed[0].positions.iter().all(|p| (p.x - x).abs() <= 1.0),
            "scene {default:?}: {:?}",
            posed[0].positions
        );
    }
}

#[test]
fn joints_outside_the_displayed_scene_are_still_posed() {
    // Node 0 (scene 0) is a skinned mesh whose joint, node 1, belongs to no scene and sits at
    // y = 2: the joint's global must be computed although it is not drawn.
    let tri = common::triangle_bytes();
    let joints: Vec<u8> = [0u8; 12].to_vec();
    let weights: Vec<u8> = [1.0f32, 0.0, 0.0, 0.0].repeat(3).iter().flat_map(|f| f.to_le_bytes()).collect();
    let ibm: Vec<u8> = glam::Mat4::IDENTITY.to_cols_array().iter().flat_map(|f| f.to_le_bytes()).collect();
    let bin = [tri.as_slice(), &joints, &weights, &ibm].concat();
    let json = serde_json::json!({
        "asset": { "version": "2.0" },
        "buffers": [{ "uri": "skin.bin", "byteLength": bin.len() }],
        "bufferViews": [
            { "buffer": 0, "byteLength": 36 },
            { "buffer": 0, "byteOffset": 36, "byteLength": 12 },
            { "buffer": 0, "byteOffset": 48, "byteLength": 48 },
            { "buffer": 0, "byteOffset": 96, "byteLength": 64 }],
        "accessors": [
            { "bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0] },
            { "bufferView": 1, "componentType": 5121, "count": 3, "type": "VEC4" },
            { "bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4" },
            { "bufferView": 3, "componentType": 5126, "count": 1, "type": "MAT4" }],
        "meshes": [{ "primitives": [{ "attributes": { "POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2 } }] }],
        "skins": [{ "joints": [1], "inverseBindMatrices": 3 }],
        "nodes": [{ "mesh": 0, "skin": 0 }, { "translation": [0, 2, 0] }],
        "scenes": [{ "nodes": [0] }],
        "scene": 0,
    });
    let path =
        common::write_model("outside-joint", &[("s.gltf", &serde_json::to_vec(&json).unwrap()), ("skin.bin", &bin)]);
    let scene = import_file(&path).unwrap();
    assert_eq!(scene.mesh_nodes().collect::<Vec<_>>(), vec![0]);
    assert!(!scene.is_displayed(1) && scene.order.contains(&1), "joint posed but not drawn: {:?}", scene.order);
    let model = sinew::model::Model::from_scene(scene);
    let posed = sinew::skin::posed_world(&model.scene, &model.instance().globals);
    assert!((posed[0].positions[0].y - 2.0).abs() < 1e-6, "skinned by the joint at y = 2: {:?}", posed[0].positions);
}

#[test]
fn total_decoded_size_is_capped_per_file() {
    // 400 accessors of 1 M elements each (12 MB as f32, 4.8 GB in all), none too big alone:
    // half without a buffer view, half sparse over one 8-byte view. The JSON is a few kB and
    // the refusal comes before anything is allocated.
    let n = 400;
    let accessors: Vec<serde_json::Value> = (0..n)
        .map(|i| {
            let mut a = serde_json::json!({ "componentType": 5126, "count": 1_000_000, "type": "VEC3",
                                            "min": [0, 0, 0], "max": [0, 0, 0] });
            if i % 2 == 1 {
                a["sparse"] = serde_json::json!({ "count": 1,
                    "indices": { "bufferView": 0, "componentType": 5125 }, "values": { "bufferView": 0 } });
            }
            a
        })
        .collect();
    let g = serde_json::json!({
        "asset": { "version": "2.0" },
        "buffers": [{ "uri": "data:application/octet-stream;base64,AAAAAAAAAAA=", "byteLength": 8 }],
        "bufferViews": [{ "buffer": 0, "byteLength": 8 }],
        "accessors": accessors,
        "meshes": [{ "primitives": (0..n).map(|i| serde_json::json!({ "attributes": { "POSITION": i } })).collect::<Vec<_>>() }],
        "nodes": [{ "mesh": 0 }],
        "scenes": [{ "nodes": [0] }],
    });
    let bytes = serde_json::to_vec(&g).unwrap();
    assert!(bytes.len() < 100_000, "the crafted file is small: {} bytes", bytes.len());
    let t = std::time::Instant::now();
    let err = sinew::scene::import_slice(&bytes, "many.gltf", None).unwrap_err().to_string();
    assert!(err.contains("more than 1024 MiB") && err.contains("POSITION of mesh 0 primitive"), "{err}");
    assert!(t.elapsed().as_secs_f32() < 2.0, "refused before decoding: {:?}", t.elapsed());
    assert_eq!(sinew::scene::MAX_DECODED_BYTES, 1 << 30);

    // One accessor used by many primitives counts once per use.
    let g = serde_json::json!({
        "asset": { "version": "2.0" },
        "accessors": [{ "componentType": 5126, "count": 5_000_000, "type": "VEC3", "min": [0, 0, 0], "max": [0, 0, 0] }],
        "meshes": [{ "primitives": (0..100).map(|_| serde_json::json!({ "attributes": { "POSITION": 0 } })).collect::<Vec<_>>() }],
        "nodes": [{ "mesh": 0 }],
        "scenes": [{ "nodes": [0] }],
    });
    let err = sinew::scene::import_slice(&serde_json::to_vec(&g).unwrap(), "reuse.gltf", None).unwrap_err().to_string();
    assert!(err.contains("accessor 0 (POSITION of mesh 0 primitive") && err.contains("counting each use"), "{err}");
}

fn import_with(path: &std::path::Path, allow_outside_files: bool) -> Result<Scene, String> {
    sinew::scene::import_file_with(path, sinew::scene::ImportOptions { allow_outside_files }).map_err(|e| e.to_string())
}

#[test]
fn uris_read_only_regular_files_inside_the_folder() {
    let tri = common::triangle_bytes();
    // The folder's parent holds a valid buffer that the model may not reach by default.
    let parent = common::temp_dir("uris");
    std::fs::write(parent.join("outside.bin"), &tri).unwrap();
    let outside = parent.join("outside.bin").canonicalize().unwrap();
    let depth = parent.canonicalize().unwrap().components().count();
    let up_to_root = "../".repeat(depth + 2);
    let cases: [(String, &str, &str); 4] = [
        ("/dev/zero".into(), "is an absolute path, outside the model's folder", "is not a regular file"),
        (format!("{up_to_root}dev/zero"), "resolves to /dev/zero, outside the model's folder", "is not a regular file"),
        ("../outside.bin".into(), "outside the model's folder", ""),
        (outside.display().to_string(), "is an absolute path, outside the model's folder", ""),
    ];
    for (uri, default_refusal, allowed_refusal) in &cases {
        let path = common::write_model("uris", &[("m.gltf", &two_scene_gltf(uri, None))]);
        let err = import_with(&path, false).expect_err(uri);
        assert!(
            err.contains("buffer 0") && err.contains(default_refusal) && err.contains("--allow-outside-files"),
            "{uri}: {err}"
        );
        match import_with(&path, true) {
            Err(e) => assert!(!allowed_refusal.is_empty() && e.contains(allowed_refusal), "{uri} allowed: {e}"),
            Ok(s) => assert!(allowed_refusal.is_empty() && s.summary().triangles == 1, "{uri} allowed loads"),
        }
    }
    // A symbolic link inside the folder that leads out is outside too.
    let path = common::write_model("uris", &[("m.gltf", &two_scene_gltf("link.bin", None))]);
    std::os::unix::fs::symlink("/dev/zero", path.with_file_name("link.bin")).unwrap();
    let err = import_with(&path, false).unwrap_err();
    assert!(err.contains("resolves to /dev/zero, outside the model's folder"), "{err}");

    // A file longer than byteLength: only byteLength bytes are read, so an accessor reaching
    // past them is refused although the file has the bytes.
    let long = [tri.as_slice(), &[0u8; 1000]].concat();
    let path = common::write_model("uris", &[("m.gltf", &two_scene_gltf("tri.bin", None)), ("tri.bin", &long)]);
    assert_eq!(import_with(&path, false).unwrap().summary().triangles, 1);
    let mut g: serde_json::Value = serde_json::from_slice(&two_scene_gltf("tri.bin", None)).unwrap();
    g["bufferViews"][0]["byteLength"] = 72.into();
    g["accessors"][0]["count"] = 6.into();
    std::fs::write(&path, serde_json::to_vec(&g).unwrap()).unwrap();
    let err = import_with(&path, false).unwrap_err();
    assert!(err.contains("buffer view 0: bytes 0..72 exceed buffer 0 of 36 bytes"), "{err}");
}

#[test]
fn unfetched_buffers_and_odd_primitives_load_what_they_can() {
    // Mesh 0 reads an http buffer (not fetched), mesh 1 a data URI: mesh 1 is drawn, mesh 0's
    // primitive is skipped with a warning naming it.
    let mut g: serde_json::Value = serde_json::from_slice(&two_scene_gltf("http://example.com/tri.bin", None)).unwrap();
    let push = |g: &mut serde_json::Value, key: &str, v: serde_json::Value| g[key].as_array_mut().unwrap().push(v);
    push(
        &mut g,
        "buffers",
        serde_json::json!({ "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA", "byteLength": 36 }),
    );
    push(&mut g, "bufferViews", serde_json::json!({ "buffer": 1, "byteLength": 36 }));
    let mut acc = g["accessors"][0].clone();
    acc["bufferView"] = 1.into();
    push(&mut g, "accessors", acc);
    push(&mut g, "meshes", serde_json::json!({ "primitives": [{ "attributes": { "POSITION": 1 } }] }));
    g["nodes"][0]["mesh"] = 1.into();
    g["nodes"][0]["children"] = serde_json::json!([1]);
    g["scenes"] = serde_json::json!([{ "nodes": [0] }]);
    let s = sinew::scene::import_slice(&serde_json::to_vec(&g).unwrap(), "http.gltf", None).unwrap();
    let w = s.warnings.join("\n");
    assert!(w.contains("buffer 0: \"http://example.com/tri.bin\" was not fetched"), "{w}");
    assert!(w.contains("mesh 0 primitive 0:") && w.contains("primitive skipped"), "{w}");
    assert_eq!((s.meshes[0].primitives.len(), s.meshes[1].primitives.len()), (0, 1));

    // A buffer as a percent-encoded (not base64) data URI, in a GLB.
    let enc: String = common::triangle_bytes().iter().map(|b| format!("%{b:02X}")).collect();
    let json = two_scene_gltf(&format!("data:application/octet-stream,{enc}"), None);
    let s = sinew::scene::import_slice(&sinew::assets::glb_container(&json, &[]), "pct.glb", None).unwrap();
    assert_eq!(s.meshes[0].primitives[0].positions[1], glam::Vec3::X);

    // A primitive without POSITION is skipped with a warning; the others load.
    let mut g: serde_json::Value =
        serde_json::from_slice(&two_scene_gltf(&format!("data:application/octet-stream,{enc}"), None)).unwrap();
    g["meshes"][0]["primitives"].as_array_mut().unwrap().push(serde_json::json!({ "attributes": { "NORMAL": 0 } }));
    let s = sinew::scene::import_slice(&serde_json::to_vec(&g).unwrap(), "nopos.gltf", None).unwrap();
    assert_eq!(s.meshes[0].primitives.len(), 1);
    assert!(
        s.warnings.iter().any(|w| w.contains("mesh 0 primitive 1: has no POSITION; primitive skipped")),
        "{:?}",
        s.warnings
    );
}

/// A valid one-triangle file: buffer 0 is 64 bytes (positions, then a NaN at byte 36, then
/// zeros), one view over all of it, accessor 0 the positions.
fn checked_triangle() -> serde_json::Value {
    let mut bin = common::triangle_bytes();
    bin.extend_from_slice(&f32::NAN.to_le_bytes());
    bin.resize(64, 0);
    let b64 = {
        // Plain base64, to keep the test free of the importer's own decoder.
        const A: &[u8] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        let mut s = String::new();
        for c in bin.chunks(3) {
            let n = (c[0] as u32) << 16 | (*c.get(1).unwrap_or(&0) as u32) << 8 | *c.get(2).unwrap_or(&0) as u32;
            for k in 0..4 {
                s.push(if k <= c.len() { A[(n >> (18 - 6 * k) & 63) as usize] as char } else { '=' });
            }
        }
        s
    };
    serde_json::json!({
        "asset": { "version": "2.0" },
        "buffers": [{ "uri": format!("data:application/octet-stream;base64,{b64}"), "byteLength": 64 }],
        "bufferViews": [{ "buffer": 0, "byteLength": 64 }],
        "accessors": [{ "bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                        "min": [0, 0, 0], "max": [1, 1, 0] }],
        "meshes": [{ "primitives": [{ "attributes": { "POSITION": 0 } }] }],
        "nodes": [{ "mesh": 0 }],
        "scenes": [{ "nodes": [0] }],
    })
}

/// Adds primitive 1, drawn as POINTS (so not loaded, but still checked), with one vertex whose
/// JOINTS_0 are zeros and whose normalized UNSIGNED_BYTE weights are (0, 0, 128, 63) / 255:
/// two live influences on joint 0, summing to 0.749.
fn influences_in_a_points_primitive(g: &mut serde_json::Value) {
    let accessors = g["accessors"].as_array_mut().unwrap();
    accessors.push(serde_json::json!({ "bufferView": 0, "componentType": 5121, "count": 1, "type": "VEC4" }));
    accessors.push(serde_json::json!({ "bufferView": 0, "byteOffset": 12, "componentType": 5121,
                                       "normalized": true, "count": 1, "type": "VEC4" }));
    g["meshes"][0]["primitives"]
        .as_array_mut()
        .unwrap()
        .push(serde_json::json!({ "mode": 0, "attributes": { "POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2 } }));
}

/// Warnings of a file that loads, or its refusal as the only message.
fn messages(g: &serde_json::Value) -> (bool, Vec<String>) {
    match sinew::scene::import_slice(&serde_json::to_vec(g).unwrap(), "check.gltf", None) {
        Ok(s) => (true, s.warnings),
        Err(e) => (false, vec![e.to_string()]),
    }
}

/// Each fault the validator reports, made in an otherwise valid file: the file loads with a
/// warning naming the object (or, where the data cannot be read, is refused naming it).
#[test]
fn validator_errors_become_warnings_that_name_the_object() {
    let (loads, w) = messages(&checked_triangle());
    assert!(loads && w.is_empty(), "the base file is clean: {w:?}");
    type Edit = fn(&mut serde_json::Value);
    let cases: &[(&str, Edit, bool, &str)] = &[
        (
            "misaligned offset",
            |g| g["accessors"][0]["byteOffset"] = 2.into(),
            true,
            "accessor 0: byteOffset 2 (buffer view 0 at 0) is not a multiple of its component size 4",
        ),
        (
            "offset without view",
            |g| {
                g["accessors"]
                    .as_array_mut()
                    .unwrap()
                    .push(serde_json::json!({ "componentType": 5126, "count": 3, "type": "VEC3", "byteOffset": 4 }))
            },
            true,
            "accessor 1: byteOffset 4 without a bufferView",
        ),
        (
            "sparse count",
            |g| {
                g["accessors"].as_array_mut().unwrap().push(serde_json::json!({
            "componentType": 5126, "count": 3, "type": "SCALAR",
            "sparse": { "count": 5, "indices": { "bufferView": 0, "componentType": 5121 }, "values": { "bufferView": 0 } } }))
            },
            true,
            "accessor 1: sparse count 5 is more than the accessor's count 3",
        ),
        (
            "max not reached",
            |g| g["accessors"][0]["max"] = serde_json::json!([2, 1, 0]),
            true,
            "accessor 0: declared max 2 of component 0 is not the data's max 1",
        ),
        (
            "data beyond max",
            |g| g["accessors"][0]["max"] = serde_json::json!([0.5, 1, 0]),
            true,
            "accessor 0: component 0 reaches 1 beyond its declared max 0.5",
        ),
        (
            "min/max length",
            |g| {
                let mut a = g["accessors"][0].clone();
                a["min"] = serde_json::json!([0, 0]);
                g["accessors"].as_array_mut().unwrap().push(a);
            },
            true,
            "accessor 1: min has 2 values for 3 components",
        ),
        (
            "NaN element",
            |g| {
                g["accessors"].as_array_mut().unwrap().push(
            serde_json::json!({ "bufferView": 0, "byteOffset": 36, "componentType": 5126, "count": 1, "type": "SCALAR" }))
            },
            true,
            "accessor 1: component 0 of element 0 is NaN (floats must be finite)",
        ),
        (
            "stride too big",
            |g| g["bufferViews"][0]["byteStride"] = 256.into(),
            false,
            "/bufferViews/0/byteStride: Invalid value",
        ),
        (
            "stride past the view",
            |g| {
                g["bufferViews"]
                    .as_array_mut()
                    .unwrap()
                    .push(serde_json::json!({ "buffer": 0, "byteLength": 8, "byteStride": 12 }));
            },
            true,
            "buffer view 1: byteStride 12 is more than its byteLength 8",
        ),
        (
            "stride below element",
            |g| g["bufferViews"][0]["byteStride"] = 8.into(),
            false,
            "accessor 0 (POSITION of mesh 0 primitive 0): byteStride 8 of buffer view 0 is smaller than the element (12 bytes)",
        ),
        (
            "view beyond buffer",
            |g| g["bufferViews"][0]["byteLength"] = 100.into(),
            false,
            "buffer view 0: bytes 0..100 exceed buffer 0 of 64 bytes",
        ),
        (
            "offset beyond view",
            |g| g["accessors"][0]["byteOffset"] = 40.into(),
            false,
            "accessor 0 (POSITION of mesh 0 primitive 0): needs 76 bytes from buffer view 0 but it has 64",
        ),
        (
            "index out of range",
            |g| {
                g["accessors"].as_array_mut().unwrap().push(serde_json::json!({ "bufferView": 0, "byteOffset": 12, "componentType": 5121, "count": 3, "type": "SCALAR" }));
                g["meshes"][0]["primitives"][0]["indices"] = 1.into();
            },
            false,
            "accessor 1 (indices of mesh 0 primitive 0): index 128 at position 2 is out of range for 3 vertices",
        ),
        (
            "unknown accessor type, used",
            |g| g["accessors"][0]["type"] = "VEC9".into(),
            false,
            "accessor 0 (POSITION of mesh 0 primitive 0): /accessors/0/type is not a glTF accessor type",
        ),
        (
            "unknown component type, used as joints",
            |g| {
                g["accessors"]
                    .as_array_mut()
                    .unwrap()
                    .push(serde_json::json!({ "bufferView": 0, "componentType": 7, "count": 3, "type": "VEC4" }));
                g["accessors"]
                    .as_array_mut()
                    .unwrap()
                    .push(serde_json::json!({ "bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC4" }));
                g["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = 1.into();
                g["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = 2.into();
            },
            false,
            "accessor 1 (JOINTS_0 of mesh 0 primitive 0): /accessors/1/componentType is not a glTF accessor type",
        ),
        (
            "weights not summing to 1",
            influences_in_a_points_primitive,
            true,
            "mesh 0 primitive 1: the weights of vertex 0 sum to 0.7490, not 1",
        ),
        (
            "joint named twice",
            influences_in_a_points_primitive,
            true,
            "mesh 0 primitive 1: vertex 0 names joint 0 in two influences",
        ),
        (
            "attribute name with a leading zero",
            |g| g["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_01"] = 0.into(),
            true,
            "/meshes/0/primitives/0/attributes/TEXCOORD_01: not a glTF attribute name; ignored",
        ),
        (
            "non-unit node rotation",
            |g| g["nodes"][0]["rotation"] = serde_json::json!([0, 0, 0, 2]),
            true,
            "/nodes/0/rotation: length 2.0000 is not 1; normalized",
        ),
        ("empty array", |g| g["nodes"][0]["children"] = serde_json::json!([]), true, "/nodes/0/children: empty array"),
        (
            "unused UNSIGNED_INT attribute",
            |g| {
                g["accessors"]
                    .as_array_mut()
                    .unwrap()
                    .push(serde_json::json!({ "bufferView": 0, "componentType": 5125, "count": 3, "type": "SCALAR" }));
                g["meshes"][0]["primitives"][0]["attributes"]["_ID"] = 1.into();
            },
            true,
            "accessor 1 (_ID of mesh 0 primitive 0): vertex attributes cannot be UNSIGNED_INT",
        ),
    ];
    let mut failed = Vec::new();
    for (name, edit, should_load, expected) in cases {
        let mut g = checked_triangle();
        edit(&mut g);
        let (loads, msgs) = messages(&g);
        if loads != *should_load || !msgs.iter().any(|m| m.contains(expected)) {
            failed.push(format!(
                "{name}: expected {} with {expected:?}, got loads={loads} {msgs:?}",
                if *should_load { "a load" } else { "a refusal" }
            ));
        }
    }
    assert!(failed.is_empty(), "{}", failed.join("\n"));
}

#[test]
fn image_uris_are_bounded_and_stay_in_the_folder() {
    let with_image = |uri: &str| {
        let mut g: serde_json::Value = serde_json::from_slice(&two_scene_gltf("tri.bin", None)).unwrap();
        g["images"] = serde_json::json!([{ "uri": uri }]);
        g["textures"] = serde_json::json!([{ "source": 0 }]);
        g["materials"] = serde_json::json!([{ "pbrMetallicRoughness": { "baseColorTexture": { "index": 0 } } }]);
        g["meshes"][0]["primitives"][0]["material"] = 0.into();
        serde_json::to_vec(&g).unwrap()
    };
    let tri = common::triangle_bytes();
    for (uri, expected) in [
        ("/dev/zero", "is an absolute path, outside the model's folder"),
        ("../../../../../../../../../../dev/zero", "resolves to /dev/zero, outside the model's folder"),
        ("big.png", "has 68157440 bytes, more than the 64 MiB sinew reads"),
    ] {
        let path = common::write_model("images", &[("m.gltf", &with_image(uri)), ("tri.bin", &tri)]);
        // A sparse file: 65 MiB stated, nothing written.
        std::fs::File::create(path.with_file_name("big.png")).unwrap().set_len(65 << 20).unwrap();
        let s = import_with(&path, false).unwrap_or_else(|e| panic!("{uri}: a bad image is a warning: {e}"));
        let w = s.warnings.join("\n");
        assert!(w.contains("image 0 (base color of material 0)") && w.contains(expected), "{uri}: {w}");
        assert!(s.textures.is_empty() && s.summary().triangles == 1, "{uri}: drawn without the texture");
    }
    assert_eq!(sinew::scene::MAX_IMAGE_FILE_BYTES, 64 << 20);
}

/// `sinew info` on a model whose buffer is `/dev/zero` answers at once with the reason (the
/// report that started this read until memory ran out).
#[test]
fn info_refuses_a_device_buffer_quickly() {
    let path = common::write_model("cli-dev", &[("m.gltf", &two_scene_gltf("/dev/zero", None))]);
    for extra in [&[][..], &["--allow-outside-files"][..]] {
        let mut child = std::process::Command::new(common::sinew_bin())
            .arg("info")
            .arg(&path)
            .args(extra)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let start = std::time::Instant::now();
        while child.try_wait().unwrap().is_none() {
            if start.elapsed().as_secs() > 20 {
                child.kill().unwrap();
                panic!("sinew info {extra:?} still running after 20 s");
            }
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{extra:?}: {err}");
        let expected = if extra.is_empty() { "outside the model's folder" } else { "/dev/zero is not a regular file" };
        assert!(err.contains("buffer 0") && err.contains(expected), "{extra:?}: {err}");
    }
}

/// Corruption aimed at the JSON (where the checks and repairs live): single-byte edits of the
/// text and of its digits. Never a panic; a refusal names a place (a JSON pointer, or an
/// object kind and index).
#[test]
fn corrupted_json_never_panics() {
    let glb = sinew::assets::tentacle();
    let json = serde_json::to_vec(&gltf_json_of(&glb)).unwrap();
    let mut seed = 0x2545F4914F6CDD1Du64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    let alphabet = b"0123456789-.e,:[]{}\" ";
    let (mut loaded, mut refused) = (0, 0);
    for run in 0..3000 {
        let mut text = json.clone();
        for _ in 0..(1 + next() % 3) {
            let at = (next() as usize) % text.len();
            text[at] = alphabet[(next() as usize) % alphabet.len()];
        }
        match sinew::scene::import_slice(&rebuild_text(&glb, &text), "j.glb", None) {
            Ok(_) => loaded += 1,
            Err(e) => {
                refused += 1;
                let msg = e.to_string();
                assert!(!msg.contains("internal error"), "run {run}: {msg}");
                let kinds = ["accessor ", "buffer ", "buffer view ", "mesh ", "node ", "skin ", "scene ", "animation "];
                let named = msg.contains(" /") || msg.contains("(in /") || kinds.iter().any(|k| msg.contains(k));
                assert!(named, "run {run}: the refusal names no place: {msg}");
            }
        }
    }
    eprintln!("json corruption: {loaded} loaded, {refused} refused");
    assert!(loaded > 0 && refused > 0, "edits of the JSON both break and keep files");
}
