//! KHR_draco_mesh_compression as glTF-Transform 4.5.1 writes it (`gltf-transform draco`, npm
//! `@gltf-transform/cli`, installed once into a cache folder), from the project's character,
//! CesiumMan and Fox, at several quantizations and both Draco methods. Two oracles that share
//! no code with sinew's decoding path: Google's own decoder in its npm build (`draco3dgltf`,
//! tests/draco/oracle.mjs) on the same bytes, and the original files, which the decoded mesh
//! must match within the quantization step. A corrupted or cut Draco buffer is refused with a
//! message that names the primitive, never a panic.
//!
//! Off CI the test is skipped with a note when node/npm cannot install the tools; with CI set
//! that is a failure.

mod common;

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use glam::Vec3;
use serde_json::Value;
use sinew::model::Model;
use sinew::scene::Primitive;

/// Where glTF-Transform and draco3dgltf are installed (reused between runs).
fn tools() -> Option<PathBuf> {
    let dir = std::env::var_os("SINEW_GLTF_TRANSFORM_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join("sinew-gltf-transform"));
    std::fs::create_dir_all(&dir).unwrap();
    let bin = dir.join("node_modules/.bin/gltf-transform");
    if !bin.exists() || !dir.join("node_modules/draco3dgltf").exists() {
        let out = Command::new("npm")
            .args([
                "install",
                "--no-audit",
                "--no-fund",
                "--loglevel=error",
                "@gltf-transform/cli@4.5.1",
                "draco3dgltf@1.5.9",
            ])
            .current_dir(&dir)
            .output();
        if !out.as_ref().is_ok_and(|o| o.status.success()) || !bin.exists() {
            let why = match &out {
                Ok(o) => String::from_utf8_lossy(&o.stderr).into_owned(),
                Err(e) => e.to_string(),
            };
            assert!(!common::on_ci(), "CI is set but glTF-Transform could not be installed with npm: {why}");
            eprintln!("note: glTF-Transform could not be installed ({why}); test skipped");
            return None;
        }
    }
    // The oracle script resolves draco3dgltf from where it lies.
    std::fs::copy(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/draco/oracle.mjs"), dir.join("oracle.mjs"))
        .unwrap();
    Some(dir)
}

fn compress(tools: &Path, input: &Path, out: &Path, args: &[&str]) {
    let o = Command::new(tools.join("node_modules/.bin/gltf-transform"))
        .arg("draco")
        .arg(input)
        .arg(out)
        .args(args)
        .output()
        .expect("gltf-transform runs");
    assert!(o.status.success(), "gltf-transform draco {args:?}: {}", String::from_utf8_lossy(&o.stderr));
}

/// draco3dgltf's decoding of every Draco primitive: (mesh, primitive) → (indices, attributes).
type Oracle = HashMap<(usize, usize), (Vec<u32>, HashMap<String, Vec<f32>>)>;

fn oracle(tools: &Path, file: &Path) -> Oracle {
    let o = Command::new("node").arg(tools.join("oracle.mjs")).arg(file).output().expect("node runs");
    assert!(o.status.success(), "oracle: {}", String::from_utf8_lossy(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let mut out = Oracle::new();
    for p in v["primitives"].as_array().unwrap() {
        let key = (p["mesh"].as_u64().unwrap() as usize, p["primitive"].as_u64().unwrap() as usize);
        let indices = p["indices"].as_array().unwrap().iter().map(|x| x.as_u64().unwrap() as u32).collect();
        let attrs = p["attributes"]
            .as_object()
            .unwrap()
            .iter()
            .map(|(k, v)| (k.clone(), v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap() as f32).collect()))
            .collect();
        out.insert(key, (indices, attrs));
    }
    out
}

/// Sinew's primitive against Google's decoder, vertex by vertex and index by index.
fn same_as_oracle(tag: &str, p: &Primitive, (indices, attrs): &(Vec<u32>, HashMap<String, Vec<f32>>)) {
    assert_eq!(&p.indices, indices, "{tag}: indices differ from draco3dgltf's");
    let pos = &attrs["POSITION"];
    assert_eq!(p.positions.len() * 3, pos.len(), "{tag}: point count");
    for (i, v) in p.positions.iter().enumerate() {
        let o = Vec3::from_slice(&pos[3 * i..]);
        assert!(v.distance(o) <= 1e-6 * o.length().max(1.0), "{tag}: position {i} is {v}, draco3dgltf {o}");
    }
    if let Some(n) = attrs.get("NORMAL") {
        for (i, v) in p.normals.iter().enumerate() {
            let o = Vec3::from_slice(&n[3 * i..]).normalize();
            assert!(v.distance(o) < 1e-5, "{tag}: normal {i} is {v}, draco3dgltf {o}");
        }
    }
    if let Some(uv) = attrs.get("TEXCOORD_0") {
        for (i, v) in p.uvs.iter().enumerate() {
            assert!((v[0] - uv[2 * i]).abs() < 1e-6 && (v[1] - uv[2 * i + 1]).abs() < 1e-6, "{tag}: uv {i}");
        }
    }
    if let (Some(j), Some(w)) = (attrs.get("JOINTS_0"), attrs.get("WEIGHTS_0")) {
        for i in 0..p.positions.len() {
            // Influences as joint → weight (sinew keeps them renormalized to a sum of 1 and
            // may store a zero-weight slot's joint as 0).
            let sum: f32 = w[4 * i..4 * i + 4].iter().sum();
            let theirs = influences((0..4).map(|k| (j[4 * i + k] as u16, w[4 * i + k] / sum)));
            let ours = influences((0..8).map(|k| (p.joints[i][k], p.weights[i][k])));
            assert_eq!(theirs.len(), ours.len(), "{tag}: influences of vertex {i}: {theirs:?} / {ours:?}");
            for ((a, x), (b, y)) in theirs.iter().zip(&ours) {
                assert!(a == b && (x - y).abs() < 1e-5, "{tag}: influences of vertex {i}: {theirs:?} / {ours:?}");
            }
        }
    }
}

/// Non-zero influences summed per joint, by joint.
fn influences(it: impl Iterator<Item = (u16, f32)>) -> Vec<(u16, f32)> {
    let mut m = std::collections::BTreeMap::new();
    for (j, w) in it.filter(|x| x.1 > 0.0) {
        *m.entry(j).or_insert(0.0) += w;
    }
    m.into_iter().collect()
}

/// The largest distance from a point of `a` to its nearest point of `b`, looked up in a grid
/// of cells `reach` wide (the 27 cells around a point): a point with nothing of `b` in reach
/// counts as infinitely far, so the result is exact whenever it is at most `reach`.
fn nearest(a: &[Vec3], b: &[Vec3], reach: f32) -> f32 {
    let cell = |p: Vec3| (p / reach).floor().as_ivec3();
    let mut grid: HashMap<glam::IVec3, Vec<Vec3>> = HashMap::new();
    for q in b {
        grid.entry(cell(*q)).or_default().push(*q);
    }
    let mut worst = 0.0f32;
    for p in a {
        let c = cell(*p);
        let mut best = f32::INFINITY;
        for x in -1..=1 {
            for y in -1..=1 {
                for z in -1..=1 {
                    for q in grid.get(&(c + glam::IVec3::new(x, y, z))).into_iter().flatten() {
                        best = best.min(p.distance(*q));
                    }
                }
            }
        }
        worst = worst.max(best);
    }
    worst
}

/// Draco's quantization step for `bits` over the primitive's largest extent.
fn step(p: &Primitive, bits: u32) -> f32 {
    let lo = p.positions.iter().fold(Vec3::splat(f32::MAX), |a, b| a.min(*b));
    let hi = p.positions.iter().fold(Vec3::splat(f32::MIN), |a, b| a.max(*b));
    (hi - lo).max_element() / ((1u32 << bits) - 1) as f32
}

/// Decoded against the original primitive: every decoded point within the quantization step
/// of an original vertex (and back), the triangles equal as triangles of original positions,
/// joints equal and weights within the generic attributes' step at the matched vertices.
fn same_as_original(tag: &str, d: &Primitive, o: &Primitive, bits: u32) -> f32 {
    let tol = step(o, bits) * 0.87 + 1e-7;
    let (there, back) = (nearest(&d.positions, &o.positions, tol), nearest(&o.positions, &d.positions, tol));
    assert!(
        there <= tol && back <= tol,
        "{tag}: points {there:.3e} / {back:.3e} from the originals (step·√3/2 = {tol:.3e})"
    );
    assert_eq!(d.triangle_count(), o.triangle_count(), "{tag}: triangle count");
    // Topology: every decoded triangle is an original one (same corners in the same turning
    // order, each within the step), one to one. Matched by a hash of the first corner.
    let cell = |p: Vec3| (p / (4.0 * tol)).floor().as_ivec3();
    let mut grid: HashMap<glam::IVec3, Vec<usize>> = HashMap::new();
    for (t, tri) in o.indices.chunks(3).enumerate() {
        grid.entry(cell(o.positions[tri[0] as usize])).or_default().push(t);
    }
    let mut used = vec![false; o.triangle_count()];
    let mut unmatched = 0;
    for tri in d.indices.chunks(3) {
        let v = [0, 1, 2].map(|k| d.positions[tri[k] as usize]);
        let found = (0..3).find_map(|r| {
            let c = cell(v[r]);
            let near =
                (-1..=1).flat_map(|x| (-1..=1).flat_map(move |y| (-1..=1).map(move |z| c + glam::IVec3::new(x, y, z))));
            near.flat_map(|c| grid.get(&c).into_iter().flatten()).copied().find(|&t| {
                !used[t] && (0..3).all(|k| o.positions[o.indices[3 * t + k] as usize].distance(v[(r + k) % 3]) <= tol)
            })
        });
        match found {
            Some(t) => used[t] = true,
            None => unmatched += 1,
        }
    }
    assert_eq!(unmatched, 0, "{tag}: {unmatched} of {} decoded triangles are no original triangle", d.triangle_count());
    if o.is_skinned() {
        let mut at: HashMap<glam::IVec3, Vec<usize>> = HashMap::new();
        for (k, p) in o.positions.iter().enumerate() {
            at.entry(cell(*p)).or_default().push(k);
        }
        let wtol = 2.0 / 4095.0 + 1e-6;
        for i in 0..d.positions.len() {
            let ours = influences((0..8).map(|c| (d.joints[i][c], d.weights[i][c])));
            let c = cell(d.positions[i]);
            let near =
                (-1..=1).flat_map(|x| (-1..=1).flat_map(move |y| (-1..=1).map(move |z| c + glam::IVec3::new(x, y, z))));
            // Any original vertex within the step will do (several may share a place).
            let ok = near.flat_map(|c| at.get(&c).into_iter().flatten()).any(|&m| {
                let theirs = influences((0..8).map(|c| (o.joints[m][c], o.weights[m][c])));
                // A weight quantized to 0 drops its joint: compare over the union.
                let weight = |v: &[(u16, f32)], j: u16| v.iter().find(|x| x.0 == j).map_or(0.0, |x| x.1);
                o.positions[m].distance(d.positions[i]) <= tol
                    && ours.iter().chain(&theirs).all(|&(j, _)| (weight(&ours, j) - weight(&theirs, j)).abs() <= wtol)
            });
            assert!(ok, "{tag}: vertex {i}: influences {ours:?} match no original vertex at its place");
        }
    }
    there / tol
}

/// Posed world-space vertices of every drawn primitive (LBS, sinew's CPU reference).
fn posed_points(model: &Model, clip: usize, t: f32) -> Vec<Vec3> {
    let mut pose = model.instance();
    pose.pose_at(&model.scene, Some(clip), t, sinew::anim::sample::RotationBlend::Slerp);
    sinew::skin::posed_world(&model.scene, &pose.globals).into_iter().flat_map(|p| p.positions).collect()
}

fn picture(
    gpu: &sinew::render::Gpu,
    m: &Model,
    bounds: &sinew::scene::Aabb,
    camera: &sinew::camera::Camera,
) -> image::RgbaImage {
    let opts = sinew::headless::RenderOptions { width: 320, height: 320, ..Default::default() };
    let t = m.scene.clips.first().map_or(0.0, |c| c.duration * 0.4);
    let mut pose = m.instance();
    pose.pose_at(&m.scene, (!m.scene.clips.is_empty()).then_some(0), t, sinew::anim::sample::RotationBlend::Slerp);
    let mut r = sinew::render::Renderer::new(gpu, sinew::render::OFFSCREEN_FORMAT);
    r.set_scene(gpu, &m.scene, bounds);
    sinew::headless::render_with_camera(gpu, &mut r, m, &pose, &opts, camera)
}

#[test]
fn draco_files_decode_like_googles_decoder_and_pose_like_the_originals() {
    let Some(tools) = tools() else { return };
    let Some(samples) = common::samples() else { return };
    let gpu = common::gpu();
    let dir = common::temp_dir("draco");
    let character = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/sinew.glb");
    let sources = [character, samples.join("gltf/CesiumMan.glb"), samples.join("gltf/Fox.glb")];
    // (tag, gltf-transform arguments, position bits)
    let settings: [(&str, &[&str], u32); 3] = [
        ("default", &[], 14),
        ("sequential-16", &["--method", "sequential", "--quantize-position", "16", "--quantize-generic", "16"], 16),
        ("coarse-11", &["--quantize-position", "11", "--quantize-normal", "8", "--quantize-texcoord", "10"], 11),
    ];
    for source in &sources {
        let name = source.file_name().unwrap().to_string_lossy().into_owned();
        let original = Model::load(source).unwrap();
        let diag = original.bounds.diagonal();
        for (tag, args, bits) in settings {
            let tag = format!("{name} {tag}");
            let out = dir.join(format!("{}-{name}", tag.replace(' ', "-")));
            compress(&tools, source, &out, args);
            let root = sinew::scene::ext::raw_json(&std::fs::read(&out).unwrap()).unwrap();
            assert!(root["extensionsRequired"].to_string().contains("KHR_draco_mesh_compression"), "{tag}: not Draco");
            let model = Model::load(&out).unwrap_or_else(|e| panic!("{tag}: {e}"));
            assert!(model.scene.warnings.is_empty(), "{tag}: warnings {:?}", model.scene.warnings);
            let google = oracle(&tools, &out);
            assert!(!google.is_empty(), "{tag}: no Draco primitive");
            let mut worst = 0.0f32;
            for (&(m, p), decoded) in &google {
                let ours = &model.scene.meshes[m].primitives[p];
                same_as_oracle(&format!("{tag} mesh {m} primitive {p}"), ours, decoded);
                let orig = &original.scene.meshes[m].primitives[p];
                worst = worst.max(same_as_original(&format!("{tag} mesh {m} primitive {p}"), ours, orig, bits));
            }
            // Posed like the original at four times of every clip: point sets within the
            // quantization's error (the step over the mesh's extent, as a share of the
            // diagonal, with room for the joints' scale).
            let tolerance = 3.0 / ((1u32 << bits) - 1) as f32;
            let mut posed = 0.0f32;
            for c in 0..original.scene.clips.len() {
                let d = original.scene.clips[c].duration;
                for f in [0.0, 0.31, 0.62, 0.93] {
                    let (a, b) = (posed_points(&original, c, d * f), posed_points(&model, c, d * f));
                    let reach = tolerance * diag;
                    let e = nearest(&a, &b, reach).max(nearest(&b, &a, reach)) / diag;
                    posed = posed.max(e);
                    assert!(
                        e < tolerance,
                        "{tag}: clip {c} t = {:.3}: a posed vertex is {e:.2e} of the diagonal away",
                        d * f
                    );
                }
            }
            eprintln!(
                "{tag}: equal to draco3dgltf; points within {:.2} of the quantization step·√3/2 of the originals; \
                 posed point sets within {posed:.2e} of the diagonal (bound {tolerance:.1e})",
                worst
            );
            let Some(gpu) = gpu.as_ref() else { continue };
            let opts = sinew::headless::RenderOptions { width: 320, height: 320, ..Default::default() };
            let camera = opts.camera(&original);
            let (a, b) =
                (picture(gpu, &original, &original.bounds, &camera), picture(gpu, &model, &original.bounds, &camera));
            let differ = common::visibly_different(&a, &b);
            let share = differ as f64 / (320.0 * 320.0);
            eprintln!("{tag}: {differ} of 102400 pixels differ visibly ({:.3}%)", share * 100.0);
            assert!(share < 0.005, "{tag}: {:.2}% of the picture differs", share * 100.0);
        }
    }
}

/// The GLB at `file` with the Draco view of primitive 0 handed to `change`.
fn with_draco_bytes(file: &Path, change: impl Fn(&mut Value, &mut Vec<u8>)) -> Vec<u8> {
    let bytes = std::fs::read(file).unwrap();
    let mut root = sinew::scene::ext::raw_json(&bytes).unwrap();
    let json_len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let bin_at = 20 + json_len;
    let bin_len = u32::from_le_bytes(bytes[bin_at..bin_at + 4].try_into().unwrap()) as usize;
    let mut bin = bytes[bin_at + 8..bin_at + 8 + bin_len].to_vec();
    change(&mut root, &mut bin);
    sinew::assets::glb_container(&serde_json::to_vec(&root).unwrap(), &bin)
}

fn draco_view(root: &Value) -> (usize, usize, usize) {
    let v = root["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["bufferView"]
        .as_u64()
        .unwrap() as usize;
    let view = &root["bufferViews"][v];
    (v, view["byteOffset"].as_u64().unwrap_or(0) as usize, view["byteLength"].as_u64().unwrap() as usize)
}

#[test]
fn a_broken_draco_buffer_is_refused_naming_the_primitive() {
    let Some(tools) = tools() else { return };
    let Some(samples) = common::samples() else { return };
    let dir = common::temp_dir("draco-broken");
    let file = dir.join("fox.glb");
    compress(&tools, &samples.join("gltf/Fox.glb"), &file, &[]);
    let here = "/meshes/0/primitives/0/extensions/KHR_draco_mesh_compression";
    let load = |bytes: &[u8]| sinew::scene::import_slice(bytes, "broken.glb", None);
    let refusal = |bytes: &[u8], what: &str| match load(bytes) {
        Ok(_) => panic!("{what}"),
        Err(e) => e.to_string(),
    };
    // Cut short: the view keeps only half of the bitstream.
    let cut = with_draco_bytes(&file, |root, _| {
        let (v, _, len) = draco_view(root);
        root["bufferViews"][v]["byteLength"] = Value::from(len / 2);
    });
    let e = refusal(&cut, "a cut Draco buffer is refused");
    assert!(e.contains(here) && e.contains("Draco"), "{e}");
    // Not Draco at all.
    let zeros = with_draco_bytes(&file, |root, bin| {
        let (_, off, len) = draco_view(root);
        bin[off..off + len].fill(0);
    });
    let e = refusal(&zeros, "zeros are refused");
    assert!(e.contains(here) && e.contains("no DRACO header"), "{e}");
    // A face count that does not match the indices accessor.
    let wrong = with_draco_bytes(&file, |root, _| {
        let idx = root["meshes"][0]["primitives"][0]["indices"].as_u64().unwrap() as usize;
        let n = root["accessors"][idx]["count"].as_u64().unwrap();
        root["accessors"][idx]["count"] = Value::from(n + 3);
    });
    let e = refusal(&wrong, "a wrong count is refused");
    assert!(e.contains(here) && e.contains("faces"), "{e}");
    // Random corruption, seeded: every result is a clean refusal or a file that loads, never
    // a panic; a loaded file's positions are finite.
    let mut seed = 0x9e37_79b9u32;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 17;
        seed ^= seed << 5;
        seed
    };
    let (mut refused, mut loaded) = (0, 0);
    for round in 0..300 {
        let flips: Vec<(u32, u8)> = (0..1 + next() % 8).map(|_| (next(), (next() % 255 + 1) as u8)).collect();
        let bytes = with_draco_bytes(&file, |root, bin| {
            let (_, off, len) = draco_view(root);
            for &(at, x) in &flips {
                bin[off + at as usize % len] ^= x;
            }
        });
        match load(&bytes) {
            Err(e) => {
                refused += 1;
                assert!(e.to_string().contains("/meshes/0/primitives/0"), "round {round}: {e}");
            }
            Ok(scene) => {
                loaded += 1;
                for p in scene.meshes.iter().flat_map(|m| &m.primitives) {
                    assert!(p.positions.iter().all(|v| v.is_finite()), "round {round}: a position is not finite");
                }
            }
        }
    }
    eprintln!("300 corrupted Draco buffers (seed 0x9e3779b9): {refused} refused, {loaded} loaded");
    assert!(refused > 0);
}
