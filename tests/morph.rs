//! Morph targets: `sinew export` of MorphStressTest (8 targets on 2 primitives, 3 clips of
//! weight tracks) equals the morph formula p + Σ wₜ·Δpₜ computed here from the raw accessors
//! with the `gltf` crate (no sinew code), every vertex, at several times of every clip.

mod common;

use std::process::Command;

use glam::DVec3;

/// Standard base64 (the test's own decoder, not the importer's).
fn base64(s: &str) -> Vec<u8> {
    let val = |c: u8| match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'+' => 62,
        b'/' => 63,
        _ => panic!("not base64: {c}"),
    } as u32;
    let bytes: Vec<u8> = s.bytes().filter(|&c| c != b'=').collect();
    let mut out = Vec::new();
    for chunk in bytes.chunks(4) {
        let mut acc = 0u32;
        for (i, &c) in chunk.iter().enumerate() {
            acc |= val(c) << (18 - 6 * i);
        }
        out.extend_from_slice(&acc.to_be_bytes()[1..chunk.len()]);
    }
    out
}

/// Floats of an accessor (no sparse data, tightly packed or strided FLOAT).
fn floats(acc: &gltf::Accessor, buffers: &[Vec<u8>]) -> Vec<f64> {
    let view = acc.view().expect("a buffer view");
    let data = &buffers[view.buffer().index()];
    let comps = acc.dimensions().multiplicity();
    let stride = view.stride().unwrap_or(4 * comps);
    assert_eq!(acc.data_type(), gltf::accessor::DataType::F32);
    let base = view.offset() + acc.offset();
    (0..acc.count())
        .flat_map(|e| {
            (0..comps).map(move |c| {
                let at = base + e * stride + 4 * c;
                f32::from_le_bytes([data[at], data[at + 1], data[at + 2], data[at + 3]]) as f64
            })
        })
        .collect()
}

/// The weights of LINEAR weight track `track` at time `t` (clamped to the keys).
fn weights_at(times: &[f64], values: &[f64], targets: usize, t: f64) -> Vec<f64> {
    let key = |k: usize| &values[k * targets..(k + 1) * targets];
    if t <= times[0] {
        return key(0).to_vec();
    }
    let last = times.len() - 1;
    if t >= times[last] {
        return key(last).to_vec();
    }
    let k = times.windows(2).position(|w| t >= w[0] && t < w[1]).unwrap();
    let s = (t - times[k]) / (times[k + 1] - times[k]);
    key(k).iter().zip(key(k + 1)).map(|(a, b)| a + (b - a) * s).collect()
}

fn exported_positions(file: &std::path::Path, clip: &str, t: f64) -> Vec<DVec3> {
    let out = common::temp_dir("morph").join(format!("{clip}-{t}.obj"));
    let status = Command::new(common::sinew_bin())
        .args([
            "export",
            file.to_str().unwrap(),
            "--clip",
            clip,
            "--time",
            &format!("{t}"),
            "--out",
            out.to_str().unwrap(),
        ])
        .status()
        .unwrap();
    assert!(status.success());
    std::fs::read_to_string(&out)
        .unwrap()
        .lines()
        .filter_map(|l| l.strip_prefix("v "))
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            DVec3::new(v[0], v[1], v[2])
        })
        .collect()
}

#[test]
fn morph_stress_test_exports_equal_the_morph_formula() {
    let Some(file) = common::sample("MorphStressTest.gltf") else { return };
    let text = std::fs::read_to_string(&file).unwrap();
    let gltf = gltf::Gltf::from_slice(text.as_bytes()).unwrap();
    let buffers: Vec<Vec<u8>> = gltf
        .buffers()
        .map(|b| match b.source() {
            gltf::buffer::Source::Uri(uri) => base64(uri.split_once(";base64,").expect("a data URI").1),
            gltf::buffer::Source::Bin => panic!("no GLB chunk in a .gltf"),
        })
        .collect();
    // The one node has no transform, so its world space is the mesh's.
    let node = gltf.nodes().next().unwrap();
    assert!(matches!(node.transform(), gltf::scene::Transform::Decomposed { translation: [0.0, 0.0, 0.0], .. }));
    let mesh = node.mesh().unwrap();
    let targets = mesh.weights().map_or(0, |w| w.len());
    assert_eq!(targets, 8);
    let prims: Vec<(Vec<f64>, Vec<Vec<f64>>)> = mesh
        .primitives()
        .map(|p| {
            let base = floats(&p.get(&gltf::Semantic::Positions).unwrap(), &buffers);
            let deltas = p.morph_targets().map(|t| floats(&t.positions().unwrap(), &buffers)).collect();
            (base, deltas)
        })
        .collect();
    let mut all = Vec::new();
    for (base, _) in &prims {
        all.extend(base.chunks_exact(3).map(|c| DVec3::new(c[0], c[1], c[2])));
    }
    let (lo, hi) = all.iter().fold((DVec3::MAX, DVec3::MIN), |(a, b), p| (a.min(*p), b.max(*p)));
    let diag = (hi - lo).length();
    let mut worst = 0.0f64;
    for anim in gltf.animations() {
        let channel = anim.channels().next().unwrap();
        assert_eq!(channel.target().property(), gltf::animation::Property::MorphTargetWeights);
        let sampler = channel.sampler();
        assert_eq!(sampler.interpolation(), gltf::animation::Interpolation::Linear);
        let times = floats(&sampler.input(), &buffers);
        let values = floats(&sampler.output(), &buffers);
        let name = anim.name().unwrap().to_string();
        let end = *times.last().unwrap();
        let mut peak = 0.0f64;
        for f in [0.0, 0.23, 0.5, 0.77, 1.0] {
            // Times as f32 to the command line, so both sides sample the same instant.
            let t = (end * f) as f32 as f64;
            let w = weights_at(&times, &values, targets, t);
            let mut want = Vec::new();
            for (base, deltas) in &prims {
                for v in 0..base.len() / 3 {
                    let mut p = DVec3::new(base[3 * v], base[3 * v + 1], base[3 * v + 2]);
                    for (k, d) in deltas.iter().enumerate() {
                        p += w[k] * DVec3::new(d[3 * v], d[3 * v + 1], d[3 * v + 2]);
                    }
                    want.push(p);
                }
            }
            let got = exported_positions(&file, &name, t);
            assert_eq!(got.len(), want.len(), "{name} t = {t}: vertex count");
            let err = got.iter().zip(&want).map(|(a, b)| (*a - *b).length()).fold(0.0, f64::max) / diag;
            worst = worst.max(err);
            assert!(err < 1e-5, "{name} t = {t:.3}: a vertex is {err:.2e} of the diagonal off the morph formula");
            peak = w.iter().fold(peak, |m, &x| m.max(x));
        }
        // Some sampled time has a target well weighted, or the check proves little.
        assert!(peak > 0.1, "{name}: the sampled weights stay below {peak}");
    }
    eprintln!("MorphStressTest: exports within {worst:.2e} of the bounding-box diagonal of the morph formula");
}

#[test]
fn target_names_and_default_weights_are_imported() {
    let scene = sinew::scene::import_file(&common::asset(sinew::assets::character::CHARACTER_MODEL)).unwrap();
    let mesh = &scene.meshes[0];
    assert_eq!(mesh.target_names, ["blink", "squash"]);
    assert_eq!(mesh.weights, [0.0, 0.0]);
    assert_eq!(mesh.target_count(), 2);
    let p = &mesh.primitives[0];
    assert!(p.targets.iter().all(|t| t.positions.len() == p.positions.len()));
    // The squash target moves every vertex but those on the ground.
    let moved = p.targets[1].positions.iter().filter(|d| d.length() > 1e-4).count();
    assert!(moved * 10 > p.positions.len() * 9, "squash moves only {moved} vertices");
}

/// The character posed at `t` of walk with morph weights `w` on every morphed node.
fn posed_character(w: &[f32]) -> (sinew::model::Model, sinew::instance::Instance) {
    let model = sinew::model::Model::load(&common::asset(sinew::assets::character::CHARACTER_MODEL)).unwrap();
    let mut pose = model.instance();
    pose.pose_at(&model.scene, Some(0), 0.3, sinew::anim::sample::RotationBlend::Slerp);
    for m in pose.morph.iter_mut().filter(|m| !m.is_empty()) {
        m.copy_from_slice(w);
    }
    (model, pose)
}

#[test]
fn gpu_morph_then_skin_equals_the_cpu_reference() {
    let Some(gpu) = common::gpu() else { return };
    let (model, pose) = posed_character(&[0.6, 0.8]);
    let scene = &model.scene;
    let node = scene.mesh_nodes().next().unwrap();
    let prim = &scene.meshes[0].primitives[0];
    let mut palette = Vec::new();
    sinew::anim::pose::joint_palette(scene, 0, node, &pose.globals, &mut palette);
    let diag = model.bounds.diagonal();
    for skinning in [sinew::skin::Skinning::Lbs, sinew::skin::Skinning::Dqs] {
        // The CPU reference: morph (skin::morphed), then skin.
        let morphed = sinew::skin::morphed(prim, &[0.6, 0.8]).expect("weights apply");
        let (mut cp, mut cn) = (Vec::new(), Vec::new());
        match skinning {
            sinew::skin::Skinning::Lbs => sinew::skin::lbs(&morphed, &palette, &mut cp, &mut cn),
            sinew::skin::Skinning::Dqs => {
                let mut joints = Vec::new();
                sinew::skin::joint_dqs(&palette, &mut joints);
                sinew::skin::dqs(&morphed, &joints, &mut cp, &mut cn);
            }
        }
        let (gp, gn) = sinew::render::skin_check::morph_skin_on_gpu(&gpu, prim, &[0.6, 0.8], &palette, skinning);
        let dp = cp.iter().zip(&gp).map(|(a, b)| (*a - *b).length()).fold(0.0f32, f32::max) / diag;
        let dn = cn.iter().zip(&gn).map(|(a, b)| (*a - *b).length()).fold(0.0f32, f32::max);
        // Without the morph the GPU would be far off: the squash moves vertices by centimetres.
        let unmorphed = sinew::render::skin_check::skin_on_gpu(&gpu, prim, &palette, skinning).0;
        let off = cp.iter().zip(&unmorphed).map(|(a, b)| (*a - *b).length()).fold(0.0f32, f32::max) / diag;
        eprintln!(
            "{skinning:?}: GPU morph + skin vs CPU: positions {dp:.2e} of the diagonal, normals {dn:.2e}; unmorphed {off:.2e}"
        );
        assert!(dp < 1e-5 && dn < 1e-4, "{skinning:?}: GPU morph + skin differs: {dp:.2e}, {dn:.2e}");
        assert!(off > 1e-2, "the weights change too little to test ({off:.2e})");
    }
}

#[test]
fn the_renderer_draws_morphed_meshes_like_the_cpu_reference() {
    let Some(gpu) = common::gpu() else { return };
    let (model, pose) = posed_character(&[0.0, 0.8]);
    // The CPU reference as a static mesh: morphed and skinned on the CPU, drawn rigid.
    let posed = sinew::skin::posed_world_morphed(&model.scene, &pose.globals, &pose.morph, sinew::skin::Skinning::Lbs);
    let mut scene = model.scene.clone();
    let node = scene.mesh_nodes().next().unwrap();
    let mut prim = scene.meshes[0].primitives[0].clone();
    prim.positions = posed[0].positions.clone();
    prim.normals = posed[0].normals.clone();
    prim.joints.clear();
    prim.weights.clear();
    prim.targets.clear();
    scene.meshes[0].primitives = vec![prim];
    scene.nodes[node].skin = None;
    scene.clips.clear();
    let mut reference = sinew::model::Model::from_scene(scene);
    // The posed vertices are in world space: draw the node with identity.
    let mut reference_pose = reference.instance();
    reference_pose.globals[node] = glam::Mat4::IDENTITY;
    reference.bounds = model.bounds;
    let opts = sinew::headless::RenderOptions { width: 240, height: 320, ..Default::default() };
    let render = |m: &sinew::model::Model, pose: &sinew::instance::Instance| {
        let mut r = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
        r.set_scene(&gpu, &m.scene, &model.bounds);
        sinew::headless::render_image(&gpu, &mut r, m, pose, &opts)
    };
    let (gpu_img, cpu_img) = (render(&model, &pose), render(&reference, &reference_pose));
    let (plain, plain_pose) = posed_character(&[0.0, 0.0]);
    let unsquashed = render(&plain, &plain_pose);
    let differ = common::visibly_different;
    let (d, squash) = (differ(&gpu_img, &cpu_img), differ(&gpu_img, &unsquashed));
    eprintln!("renderer: morphed GPU draw vs CPU reference: {d} px differ; vs weight 0: {squash} px");
    assert!(squash > 500, "the squash weight changes only {squash} px");
    assert!(d < 30, "the GPU-morphed draw differs from the CPU reference in {d} px");
}
