//! Spring bones end to end: `assets/sinew.vrm` (the character with a ponytail and a tail as
//! `VRMC_springBone` chains) opens like a `.glb` with its springs, humanoid map and
//! expressions; broken VRM extensions give warnings naming the JSON pointer; and sinew's
//! springs agree with the reference implementation, `@pixiv/three-vrm-springbone` 3.5.5 on
//! `three` 0.187.0, run in node (`tests/springs/oracle.mjs`, installed with npm into a cache
//! folder the way `tests/gltfpack.rs` installs gltfpack).

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use glam::Vec3;
use sinew::model::Model;
use sinew::spring::SpringRig;

fn vrm() -> Model {
    Model::load(&common::asset("sinew.vrm")).expect("assets/sinew.vrm")
}

#[test]
fn committed_vrm_matches_its_generator() {
    let committed = std::fs::read(common::asset("sinew.vrm")).unwrap();
    assert!(
        committed == sinew::assets::character::character_vrm(),
        "assets/sinew.vrm differs from its generator: run `sinew gen-assets assets/`"
    );
}

#[test]
fn the_vrm_opens_with_its_springs_humanoid_expressions_and_material() {
    let m = vrm();
    let s = &m.scene;
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    let names =
        |js: &[sinew::scene::vrm::SpringJoint]| js.iter().map(|j| s.nodes[j.node].name.clone()).collect::<Vec<_>>();
    assert_eq!(s.springs.springs.len(), 2);
    assert_eq!(names(&s.springs.springs[0].joints), (0..6).map(|k| format!("ponytail.{k}")).collect::<Vec<_>>());
    assert_eq!(names(&s.springs.springs[1].joints), (0..7).map(|k| format!("tail.{k}")).collect::<Vec<_>>());
    assert_eq!((s.springs.colliders.len(), s.springs.collider_groups.len()), (5, 3));
    let vrm = s.vrm.as_ref().expect("VRMC_vrm");
    assert_eq!(vrm.spec_version, "1.0");
    for (bone, node) in [("head", "head"), ("hips", "hips"), ("leftHand", "hand.L"), ("rightUpperLeg", "thigh.R")] {
        assert_eq!(vrm.bone(bone).map(|n| s.nodes[n].name.as_str()), Some(node), "{bone}");
    }
    assert_eq!(vrm.expressions.len(), 1);
    assert_eq!(
        (vrm.expressions[0].name.as_str(), vrm.expressions[0].morph_binds.clone()),
        ("blink", vec![(0, 0, 1.0)])
    );
    // The MToon material draws with its base colour.
    assert_eq!(s.materials[0].base_color, [0.36, 0.62, 0.78, 1.0]);
    let clips: Vec<&str> = s.clips.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(clips, ["walk", "wave", "twist", "swing"]);
    let rig = SpringRig::new(s).unwrap();
    let lengths = rig.chain_lengths();
    assert!(lengths.iter().all(|&l| l > 0.3 && l < 0.6), "{lengths:?}");
}

#[test]
fn broken_vrm_extensions_and_unlit_materials_import_with_warnings_not_refusals() {
    let gltf = |ext: &str| {
        format!(
            r#"{{"asset":{{"version":"2.0"}},"nodes":[{{"name":"a","children":[1]}},{{"name":"b","translation":[0,1,0]}}],
            "scenes":[{{"nodes":[0]}}],"extensionsUsed":["VRMC_springBone","VRMC_vrm","KHR_materials_unlit"],
            "extensionsRequired":["KHR_materials_unlit"],
            "materials":[{{"pbrMetallicRoughness":{{"baseColorFactor":[0.5,0.25,1,1]}},"extensions":{{"KHR_materials_unlit":{{}}}}}}],
            "extensions":{ext}}}"#
        )
    };
    let cases = [
        (
            r#"{"VRMC_springBone":{"specVersion":"1.0","springs":[{"joints":[{"node":0},{"node":7}]}]}}"#,
            "/extensions/VRMC_springBone/springs/0/joints/1/node: node 7 does not exist",
        ),
        (r#"{"VRMC_springBone":{"specVersion":"0.9"}}"#, "/extensions/VRMC_springBone/specVersion"),
        (
            r#"{"VRMC_vrm":{"specVersion":"1.0","humanoid":{"humanBones":{"head":{"node":"x"}}}}}"#,
            "/extensions/VRMC_vrm/humanoid/humanBones/head/node",
        ),
    ];
    for (ext, pointer) in cases {
        let s =
            sinew::scene::import_slice(gltf(ext).as_bytes(), "t.gltf", None).unwrap_or_else(|e| panic!("{ext}: {e}"));
        assert!(s.warnings.iter().any(|w| w.contains(pointer)), "{ext}: {:?}", s.warnings);
        assert_eq!(s.materials[0].base_color, [0.5, 0.25, 1.0, 1.0]);
    }
    // A good spring in the same file reads, and runs.
    let ok =
        r#"{"VRMC_springBone":{"specVersion":"1.0","springs":[{"joints":[{"node":0,"stiffness":-1},{"node":1}]}]}}"#;
    let s = sinew::scene::import_slice(gltf(ok).as_bytes(), "t.gltf", None).unwrap();
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    let e = SpringRig::new(&s).unwrap_err().to_string();
    assert!(e.contains("/extensions/VRMC_springBone/springs/0/joints/0: stiffness -1 is negative"), "{e}");
}

/// The reference's install: `tests/springs/` copied into a cache folder, `npm ci` there once.
fn oracle_dir() -> Option<PathBuf> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/springs");
    let dst = std::env::temp_dir().join("sinew-spring-oracle");
    std::fs::create_dir_all(&dst).ok()?;
    for f in ["package.json", "package-lock.json", "oracle.mjs"] {
        std::fs::copy(src.join(f), dst.join(f)).ok()?;
    }
    let installed = dst.join("node_modules/@pixiv/three-vrm-springbone/package.json").is_file()
        && dst.join("node_modules/three/package.json").is_file();
    if !installed {
        let out =
            Command::new("npm").args(["ci", "--no-audit", "--no-fund", "--loglevel=error"]).current_dir(&dst).output();
        let ok = out.as_ref().is_ok_and(|o| o.status.success());
        if !ok {
            let why = match &out {
                Ok(o) => String::from_utf8_lossy(&o.stderr).into_owned(),
                Err(e) => e.to_string(),
            };
            assert!(!common::on_ci(), "CI is set but npm could not install the spring oracle: {why}");
            eprintln!("note: npm could not install three-vrm ({why}); test skipped");
            return None;
        }
    }
    Some(dst)
}

/// sinew's spring joints' world positions, frame by frame, driven as `oracle.mjs` drives
/// three-vrm: reset on the clip at t = 0, then per frame k the clip at k·step and one step.
fn sinew_frames(m: &Model, rig: &SpringRig, clip: usize, frames: usize, step: f64, nodes: &[usize]) -> Vec<Vec<Vec3>> {
    let s = &m.scene;
    let mut pose = m.instance();
    let mut state = rig.state();
    let blend = sinew::anim::sample::RotationBlend::Slerp;
    pose.pose_at(s, Some(clip), 0.0, blend);
    rig.reset(s, &mut state, &mut pose.local, &mut pose.globals);
    (1..=frames)
        .map(|k| {
            pose.pose_at(s, Some(clip), (k as f64 * step) as f32, blend);
            rig.step(s, &mut state, &mut pose.local, &mut pose.globals, step);
            nodes.iter().map(|&n| pose.globals[n].w_axis.truncate()).collect()
        })
        .collect()
}

#[test]
fn three_vrm_agrees_within_1e5_of_the_chain_length_over_600_frames() {
    let m = vrm();
    let s = &m.scene;
    let rig = SpringRig::new(s).unwrap();
    let clip = s.clips.iter().position(|c| c.name == "swing").unwrap();
    let (frames, step) = (600usize, 1.0 / 120.0);
    let chains: Vec<Vec<usize>> =
        s.springs.springs.iter().map(|sp| sp.joints.iter().map(|j| j.node).collect()).collect();
    let nodes: Vec<usize> = chains.concat();
    let ours = sinew_frames(&m, &rig, clip, frames, step, &nodes);
    // The springs do move: the tips swing by more than a tenth of their chain.
    let rest = sinew_frames(&m, &SpringRig::default(), clip, frames, step, &nodes);
    let lengths = rig.chain_lengths();
    let swing = ours.iter().zip(&rest).map(|(a, b)| a[5].distance(b[5])).fold(0.0, f32::max);
    assert!(swing > 0.1 * lengths[0], "the ponytail's tip moved only {swing} off the unsprung pose");

    let Some(dir) = oracle_dir() else { return };
    let out = dir.join(format!("frames-{}.json", std::process::id()));
    let list = nodes.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(",");
    let file = common::asset("sinew.vrm");
    let run = Command::new("node")
        .arg(dir.join("oracle.mjs"))
        .args([file.to_str().unwrap(), "swing", &frames.to_string(), &format!("{step:.17}"), &list])
        .arg(&out)
        .output();
    let ok = run.as_ref().is_ok_and(|o| o.status.success());
    if !ok {
        let why = match &run {
            Ok(o) => String::from_utf8_lossy(&o.stderr).into_owned(),
            Err(e) => e.to_string(),
        };
        assert!(!common::on_ci(), "CI is set but the spring oracle could not run: {why}");
        eprintln!("note: node could not run the spring oracle ({why}); test skipped");
        return;
    }
    let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
    std::fs::remove_file(&out).ok();
    assert_eq!(json["joints"], 11, "three-vrm made a different number of joint pairs");
    let theirs = json["frames"].as_array().unwrap();
    assert_eq!(theirs.len(), frames);
    let theirs: Vec<Vec<f64>> =
        theirs.iter().map(|row| row.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()).collect();
    let worst = compare(&theirs, &ours, &chains, &lengths);
    for (c, &(e, frame, joint)) in worst.iter().enumerate() {
        let name = &s.springs.springs[c].name;
        eprintln!(
            "{name}: sinew and three-vrm agree within {e:.2e} of the chain length ({:.3} m) over {frames} frames at 1/120 s \
             (worst: frame {frame}, joint {joint})",
            lengths[c]
        );
        assert!(e < 1e-5, "{name}: frame {frame} joint {joint} is {e:.2e} of the chain length off three-vrm");
    }
    // The comparison can tell: 1% more drag, or no colliders, puts sinew off three-vrm.
    let mut variant = m.scene.clone();
    variant.springs.springs.iter_mut().flat_map(|sp| sp.joints.iter_mut()).for_each(|j| j.drag_force *= 1.01);
    let drag = sinew_frames(&m, &SpringRig::new(&variant).unwrap(), clip, frames, step, &nodes);
    let mut variant = m.scene.clone();
    variant.springs.springs.iter_mut().for_each(|sp| sp.collider_groups.clear());
    let free = sinew_frames(&m, &SpringRig::new(&variant).unwrap(), clip, frames, step, &nodes);
    for (what, frames) in [("1% more drag", drag), ("no colliders", free)] {
        let off = compare(&theirs, &frames, &chains, &lengths);
        eprintln!("with {what}: {:.2e} and {:.2e} of the chain length off three-vrm", off[0].0, off[1].0);
        assert!(off.iter().all(|o| o.0 > 1e-4), "with {what} sinew still agrees with three-vrm: {off:?}");
    }
}

/// Per chain: the largest distance between the two runs' joints as a share of the chain's
/// length, and the frame (from 1) and joint where it is.
fn compare(
    theirs: &[Vec<f64>],
    ours: &[Vec<Vec3>],
    chains: &[Vec<usize>],
    lengths: &[f32],
) -> Vec<(f64, usize, usize)> {
    let mut worst = vec![(0.0f64, 0usize, 0usize); chains.len()];
    for (f, (row, mine)) in theirs.iter().zip(ours).enumerate() {
        let mut at = 0;
        for (c, chain) in chains.iter().enumerate() {
            for k in 0..chain.len() {
                let p = glam::DVec3::new(row[3 * at], row[3 * at + 1], row[3 * at + 2]);
                let e = p.distance(mine[at].as_dvec3()) / lengths[c] as f64;
                if e > worst[c].0 {
                    worst[c] = (e, f + 1, k);
                }
                at += 1;
            }
        }
    }
    worst
}

#[test]
fn export_at_a_time_is_a_function_of_the_file_and_the_time() {
    let dir = common::temp_dir("springs-export");
    let file = common::asset("sinew.vrm");
    let export = |name: &str, extra: &[&str]| -> Result<Vec<u8>, String> {
        let out = dir.join(name);
        let o = Command::new(common::sinew_bin())
            .args(["export", file.to_str().unwrap(), "--clip", "swing", "--time", "2.5", "--out"])
            .arg(&out)
            .args(extra)
            .output()
            .unwrap();
        if !o.status.success() {
            return Err(format!("exit {:?}: {}", o.status.code(), String::from_utf8_lossy(&o.stderr)));
        }
        Ok(std::fs::read(&out).unwrap())
    };
    let a = export("a.ply", &[]).unwrap();
    let b = export("b.ply", &[]).unwrap();
    assert!(a == b, "two exports at the same time differ");
    let still = export("still.ply", &["--no-springs"]).unwrap();
    assert!(a != still, "--no-springs changed nothing");
    let finer = export("finer.ply", &["--spring-step", "0.004166666666666667"]).unwrap();
    assert!(finer != a, "--spring-step changed nothing");
    let e = export("bad.ply", &["--spring-step", "0"]).unwrap_err();
    assert!(e.contains("exit Some(2)") && e.contains("spring step"), "{e}");
}

/// The GLB's JSON and binary chunks.
fn glb_parts(bytes: &[u8]) -> (serde_json::Value, Vec<u8>) {
    let word = |at: usize| u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()) as usize;
    let json_len = word(12);
    let json = serde_json::from_slice(&bytes[20..20 + json_len]).unwrap();
    let bin_at = 20 + json_len;
    (json, bytes[bin_at + 8..bin_at + 8 + word(bin_at)].to_vec())
}

fn glb(json: &serde_json::Value, bin: &[u8]) -> Vec<u8> {
    let mut j = serde_json::to_vec(json).unwrap();
    j.resize(j.len().div_ceil(4) * 4, b' ');
    let mut b = bin.to_vec();
    b.resize(b.len().div_ceil(4) * 4, 0);
    let mut out = b"glTF".to_vec();
    out.extend(2u32.to_le_bytes());
    out.extend(((28 + j.len() + b.len()) as u32).to_le_bytes());
    out.extend((j.len() as u32).to_le_bytes());
    out.extend(b"JSON");
    out.extend(j);
    out.extend((b.len() as u32).to_le_bytes());
    out.extend(b"BIN\0");
    out.extend(b);
    out
}

/// `assets/sinew.vrm` written two ways with the same springs, written here apart from the
/// readers: as VRM 0.x (`VRM`: `secondaryAnimation` bone groups rooted at each chain's first
/// joint, sphere colliders with z negated, `blendShapeMaster`, the humanoid list) and as
/// VRM 1.0 with the same spheres (0.x has no capsules: each capsule becomes a sphere at either
/// end). `flip_z: false` writes the 0.x offsets unflipped (to show the axis matters).
fn vrm0_and_spheres(flip_z: bool) -> (Vec<u8>, Vec<u8>) {
    use serde_json::{Value, json};
    let (doc, bin) = glb_parts(&std::fs::read(common::asset("sinew.vrm")).unwrap());
    let sb = &doc["extensions"]["VRMC_springBone"];
    let (mut spheres, mut groups_of) = (Vec::new(), Vec::new());
    for c in sb["colliders"].as_array().unwrap() {
        let shape = &c["shape"];
        let mut ids = Vec::new();
        let ends: Vec<(&Value, &Value)> = match (shape.get("sphere"), shape.get("capsule")) {
            (Some(s), _) => vec![(&s["offset"], &s["radius"])],
            (_, Some(k)) => vec![(&k["offset"], &k["radius"]), (&k["tail"], &k["radius"])],
            _ => unreachable!(),
        };
        for (o, r) in ends {
            ids.push(spheres.len());
            spheres.push((
                c["node"].as_u64().unwrap(),
                [0usize, 1, 2].map(|k| o[k].as_f64().unwrap()),
                r.as_f64().unwrap(),
            ));
        }
        groups_of.push(ids);
    }
    let groups: Vec<Vec<usize>> = sb["colliderGroups"]
        .as_array()
        .unwrap()
        .iter()
        .map(|g| {
            g["colliders"]
                .as_array()
                .unwrap()
                .iter()
                .flat_map(|c| groups_of[c.as_u64().unwrap() as usize].clone())
                .collect()
        })
        .collect();
    // VRM 1.0 with spheres only.
    let mut v1 = doc.clone();
    let colliders: Vec<Value> = spheres
        .iter()
        .map(|(n, o, r)| json!({ "node": n, "shape": { "sphere": { "offset": o, "radius": r } } }))
        .collect();
    v1["extensions"]["VRMC_springBone"]["colliders"] = json!(colliders);
    for (g, list) in groups.iter().enumerate() {
        v1["extensions"]["VRMC_springBone"]["colliderGroups"][g]["colliders"] = json!(list);
    }
    // VRM 0.x.
    let z = if flip_z { -1.0 } else { 1.0 };
    // 0.x puts a collider group on one node: one group per 1.0 collider (its spheres).
    let collider_groups: Vec<Value> = groups_of
        .iter()
        .map(|list| {
            let cs: Vec<Value> = list
                .iter()
                .map(|&c| {
                    let (_, o, r) = spheres[c];
                    json!({ "offset": { "x": o[0], "y": o[1], "z": z * o[2] }, "radius": r })
                })
                .collect();
            json!({ "node": spheres[list[0]].0, "colliders": cs })
        })
        .collect();
    let groups_1 = sb["colliderGroups"].as_array().unwrap();
    let bone_groups: Vec<Value> = sb["springs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            let j = &s["joints"][0];
            let groups: Vec<Value> = s["colliderGroups"]
                .as_array()
                .unwrap()
                .iter()
                .flat_map(|g| groups_1[g.as_u64().unwrap() as usize]["colliders"].as_array().unwrap().clone())
                .collect();
            assert!(s["joints"].as_array().unwrap().iter().all(|k| k["stiffness"] == j["stiffness"]));
            json!({ "comment": s["name"], "stiffiness": j["stiffness"], "gravityPower": j["gravityPower"],
                    "gravityDir": { "x": j["gravityDir"][0], "y": j["gravityDir"][1], "z": j["gravityDir"][2] },
                    "dragForce": j["dragForce"], "hitRadius": j["hitRadius"], "center": -1,
                    "bones": [j["node"]], "colliderGroups": groups })
        })
        .collect();
    let vrm = &doc["extensions"]["VRMC_vrm"];
    let bones: Vec<Value> = vrm["humanoid"]["humanBones"]
        .as_object()
        .unwrap()
        .iter()
        .map(|(b, n)| json!({ "bone": b, "node": n["node"] }))
        .collect();
    let mut v0 = doc.clone();
    v0["extensionsUsed"] = json!(["VRM"]);
    v0["materials"][0].as_object_mut().unwrap().remove("extensions");
    v0["extensions"] = json!({ "VRM": {
        "specVersion": "0.0", "meta": { "title": "sinew" },
        "humanoid": { "humanBones": bones },
        "blendShapeMaster": { "blendShapeGroups": [{ "name": "Blink", "presetName": "blink", "binds": [{ "mesh": 0, "index": 0, "weight": 100 }] }] },
        "secondaryAnimation": { "boneGroups": bone_groups, "colliderGroups": collider_groups }
    } });
    (glb(&v0, &bin), glb(&v1, &bin))
}

/// Runs `oracle.mjs` on `file`; None (with a note) where node or npm is missing off CI.
fn run_oracle(dir: &Path, file: &Path, frames: usize, step: f64, nodes: &[usize]) -> Option<serde_json::Value> {
    let out = dir.join(format!("frames-{}-{}.json", std::process::id(), file.file_stem()?.to_str()?));
    let list = nodes.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(",");
    let run = Command::new("node")
        .arg(dir.join("oracle.mjs"))
        .args([file.to_str()?, "swing", &frames.to_string(), &format!("{step:.17}"), &list])
        .arg(&out)
        .output();
    if !run.as_ref().is_ok_and(|o| o.status.success()) {
        let why = match &run {
            Ok(o) => String::from_utf8_lossy(&o.stderr).into_owned(),
            Err(e) => e.to_string(),
        };
        assert!(!common::on_ci(), "CI is set but the spring oracle could not run: {why}");
        eprintln!("note: node could not run the spring oracle ({why}); test skipped");
        return None;
    }
    let json = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
    std::fs::remove_file(&out).ok();
    Some(json)
}

#[test]
fn vrm0_secondary_animation_runs_as_its_vrm1_twin_and_as_three_vrm() {
    let dir = common::temp_dir("springs-vrm0");
    let (v0, v1) = vrm0_and_spheres(true);
    let (p0, p1) = (dir.join("sinew-vrm0.vrm"), dir.join("sinew-spheres.vrm"));
    std::fs::write(&p0, &v0).unwrap();
    std::fs::write(&p1, &v1).unwrap();
    let (m0, m1) = (Model::load(&p0).unwrap(), Model::load(&p1).unwrap());
    assert!(m0.scene.warnings.is_empty(), "{:?}", m0.scene.warnings);
    // Each chain gains its leaf's tail (0.07 m along the leaf), one node each.
    assert_eq!(m0.scene.nodes.len(), m1.scene.nodes.len() + 2);
    let vrm = m0.scene.vrm.as_ref().unwrap();
    assert_eq!((vrm.spec_version.as_str(), vrm.bone("head")), ("0.0", m1.scene.vrm.as_ref().unwrap().bone("head")));
    assert_eq!(
        (vrm.expressions[0].name.as_str(), vrm.expressions[0].morph_binds.clone()),
        ("blink", vec![(0, 0, 1.0)])
    );
    let chains: Vec<Vec<usize>> =
        m1.scene.springs.springs.iter().map(|sp| sp.joints.iter().map(|j| j.node).collect()).collect();
    for (c, sp) in chains.iter().zip(&m0.scene.springs.springs) {
        assert_eq!(&sp.joints.iter().map(|j| j.node).collect::<Vec<_>>()[..c.len()], &c[..]);
    }
    let nodes: Vec<usize> = chains.concat();
    let clip = m1.scene.clips.iter().position(|c| c.name == "swing").unwrap();
    let (frames, step) = (600usize, 1.0 / 120.0);
    let lengths = SpringRig::new(&m1.scene).unwrap().chain_lengths();
    let ours = sinew_frames(&m0, &SpringRig::new(&m0.scene).unwrap(), clip, frames, step, &nodes);
    let twin = sinew_frames(&m1, &SpringRig::new(&m1.scene).unwrap(), clip, frames, step, &nodes);
    let as_f64 = |f: &[Vec<Vec3>]| -> Vec<Vec<f64>> {
        f.iter().map(|row| row.iter().flat_map(|p| p.as_dvec3().to_array()).collect()).collect()
    };
    let off = compare(&as_f64(&twin), &ours, &chains, &lengths);
    eprintln!("VRM 0.x vs its VRM 1.0 twin in sinew: {:.2e} and {:.2e} of the chain length", off[0].0, off[1].0);
    assert!(off.iter().all(|o| o.0 < 1e-6), "{off:?}");
    // The offsets' z flip matters: unflipped, the 0.x file runs off its twin.
    let p2 = dir.join("sinew-vrm0-unflipped.vrm");
    std::fs::write(&p2, vrm0_and_spheres(false).0).unwrap();
    let m2 = Model::load(&p2).unwrap();
    let unflipped = sinew_frames(&m2, &SpringRig::new(&m2.scene).unwrap(), clip, frames, step, &nodes);
    let off = compare(&as_f64(&twin), &unflipped, &chains, &lengths);
    eprintln!("with z unflipped: {:.2e} and {:.2e} of the chain length off the twin", off[0].0, off[1].0);
    assert!(off.iter().any(|o| o.0 > 1e-4), "{off:?}");

    let Some(oracle) = oracle_dir() else { return };
    let Some(json) = run_oracle(&oracle, &p0, frames, step, &nodes) else { return };
    assert_eq!(json["joints"], 13, "three-vrm made a different number of joint pairs (6 + 7 with the leaf tails)");
    let theirs: Vec<Vec<f64>> = json["frames"]
        .as_array()
        .unwrap()
        .iter()
        .map(|row| row.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect())
        .collect();
    assert_eq!(theirs.len(), frames);
    for (c, &(e, frame, joint)) in compare(&theirs, &ours, &chains, &lengths).iter().enumerate() {
        eprintln!(
            "VRM 0.x chain {c}: sinew and three-vrm agree within {e:.2e} of the chain length over {frames} frames at 1/120 s \
             (worst: frame {frame}, joint {joint})"
        );
        assert!(e < 1e-5, "chain {c}: frame {frame} joint {joint} is {e:.2e} of the chain length off three-vrm");
    }
}

#[test]
fn node_constraints_import_with_warnings_and_turn_the_pose() {
    let gltf = r#"{"asset":{"version":"2.0"},"extensionsUsed":["VRMC_node_constraint"],
        "nodes":[{"name":"root","children":[1,2,3]},{"name":"src","translation":[0,1,0]},
          {"name":"dst","translation":[1,0,0],"extensions":{"VRMC_node_constraint":{"specVersion":"1.0",
            "constraint":{"rotation":{"source":1,"weight":0.5}}}}},
          {"name":"bad","extensions":{"VRMC_node_constraint":{"specVersion":"1.0",
            "constraint":{"roll":{"source":1,"rollAxis":"W"}}}}}],
        "scenes":[{"nodes":[0]}]}"#;
    let s = sinew::scene::import_slice(gltf.as_bytes(), "t.gltf", None).unwrap();
    assert_eq!(s.constraints.len(), 1);
    assert_eq!((s.constraints[0].node, s.constraints[0].source, s.constraints[0].weight), (2, 1, 0.5));
    let pointer = "/nodes/3/extensions/VRMC_node_constraint/constraint/roll/rollAxis";
    assert!(s.warnings.len() == 1 && s.warnings[0].starts_with(pointer), "{:?}", s.warnings);
    let rig = sinew::constraint::ConstraintRig::new(&s).unwrap();
    let mut pose = sinew::instance::Instance::new(&s);
    pose.pose_at(&s, None, 0.0, sinew::anim::sample::RotationBlend::Slerp);
    pose.local[1].rotation = glam::Quat::from_rotation_z(1.0);
    sinew::anim::pose::global_matrices(&s, &pose.local, &mut pose.globals);
    pose.apply_constraints(&s, &rig);
    // Half the source's turn (rest: identity), and the globals follow.
    let want = glam::Quat::from_rotation_z(0.5);
    assert!(pose.local[2].rotation.abs_diff_eq(want, 1e-6), "{:?}", pose.local[2].rotation);
    assert!(pose.globals[2].abs_diff_eq(glam::Mat4::from_rotation_translation(want, Vec3::X), 1e-6));
}

#[test]
fn a_vrm0_bone_group_out_of_range_is_a_warning_then_a_refusal() {
    let gltf = r#"{"asset":{"version":"2.0"},"extensionsUsed":["VRM"],
        "nodes":[{"name":"a","children":[1]},{"name":"b","translation":[0,1,0]}],"scenes":[{"nodes":[0]}],
        "extensions":{"VRM":{"secondaryAnimation":{"boneGroups":[{"bones":[0],"dragForce":1.5}]}}}}"#;
    let s = sinew::scene::import_slice(gltf.as_bytes(), "t.gltf", None).unwrap();
    let pointer = "/extensions/VRM/secondaryAnimation/boneGroups/0/dragForce: 1.5";
    assert!(s.warnings.len() == 1 && s.warnings[0].starts_with(pointer), "{:?}", s.warnings);
    // a → b, and b's 0.07 m tail.
    assert_eq!(s.springs.springs[0].joints.iter().map(|j| j.node).collect::<Vec<_>>(), [0, 1, 2]);
    let e = SpringRig::new(&s).unwrap_err().to_string();
    assert!(e.contains("dragForce 1.5 is outside 0…1"), "{e}");
}

#[test]
fn export_applies_node_constraints_and_refuses_a_circle() {
    let dir = common::temp_dir("springs-constraint");
    let (mut doc, bin) = glb_parts(&std::fs::read(common::asset("sinew.vrm")).unwrap());
    let at = |doc: &serde_json::Value, name: &str| {
        doc["nodes"].as_array().unwrap().iter().position(|n| n["name"] == name).unwrap()
    };
    let (head, forearm, hand) = (at(&doc, "head"), at(&doc, "forearm.L"), at(&doc, "hand.L"));
    let constraint = |source: usize| {
        serde_json::json!({ "VRMC_node_constraint": {
        "specVersion": "1.0", "constraint": { "rotation": { "source": source, "weight": 1.0 } } } })
    };
    doc["extensionsUsed"].as_array_mut().unwrap().push("VRMC_node_constraint".into());
    doc["nodes"][forearm]["extensions"] = constraint(head);
    let with = dir.join("constrained.vrm");
    std::fs::write(&with, glb(&doc, &bin)).unwrap();
    doc["nodes"][head]["extensions"] = constraint(forearm);
    let circle = dir.join("circle.vrm");
    std::fs::write(&circle, glb(&doc, &bin)).unwrap();
    let export = |file: &Path, name: &str| {
        let out = dir.join(name);
        let o = Command::new(common::sinew_bin())
            .args(["export", file.to_str().unwrap(), "--clip", "swing", "--time", "1.3", "--no-springs", "--out"])
            .arg(&out)
            .output()
            .unwrap();
        (o.status.code(), String::from_utf8_lossy(&o.stderr).into_owned(), std::fs::read(&out).unwrap_or_default())
    };
    let plain = export(&common::asset("sinew.vrm"), "plain.ply");
    let constrained = export(&with, "constrained.ply");
    assert_eq!((plain.0, constrained.0), (Some(0), Some(0)), "{} {}", plain.1, constrained.1);
    assert!(plain.2 != constrained.2, "the forearm's constraint changed nothing");
    // The constrained pose is the clip's with the forearm given the head's turn from rest.
    let m = Model::load(&with).unwrap();
    let s = &m.scene;
    let mut pose = m.instance();
    let clip = s.clips.iter().position(|c| c.name == "swing").unwrap();
    pose.pose_at(s, Some(clip), 1.3, sinew::anim::sample::RotationBlend::Slerp);
    let want = s.nodes[forearm].rest.rotation * s.nodes[head].rest.rotation.inverse() * pose.local[head].rotation;
    pose.apply_constraints(s, &sinew::constraint::ConstraintRig::new(s).unwrap());
    assert!(pose.local[forearm].rotation.abs_diff_eq(want, 1e-6));
    // hand.L hangs under forearm_twist.L, under the forearm: both follow its new turn.
    let parent = s.nodes[hand].parent.unwrap();
    assert_eq!(s.nodes[parent].parent, Some(forearm));
    let hand_at = pose.globals[parent] * pose.local[hand].to_mat4();
    assert!(pose.globals[hand].abs_diff_eq(hand_at, 1e-5), "{:?} {hand_at:?}", pose.globals[hand]);
    let refused = export(&circle, "circle.ply");
    assert_eq!(refused.0, Some(2), "{}", refused.1);
    assert!(refused.1.contains("VRMC_node_constraint: a circular dependency"), "{}", refused.1);
}
