//! GPU skinning equals the CPU reference: the WGSL skinning functions run in a compute shader
//! (the same functions the vertex shader calls) on real models, a 1000-joint skin renders as
//! the CPU says it should, and Split shows LBS and DQS side by side.

mod common;

use glam::{Mat4, Quat, Vec3};
use sinew::anim::pose;
use sinew::anim::sample::RotationBlend;
use sinew::headless::{self, RenderOptions};
use sinew::model::Model;
use sinew::render::{Renderer, SkinningMode, skin_check};
use sinew::scene::{Mesh, Node, Primitive, Scene, Skin, Transform};
use sinew::skin::{self, GpuJointDq, Skinning};

/// Largest GPU−CPU position difference over every skinned primitive of `model`, relative to
/// the bounding-box diagonal.
fn gpu_cpu_error(gpu: &sinew::render::Gpu, model: &Model, skinning: Skinning) -> f32 {
    let scene = &model.scene;
    let diag = model.bounds.diagonal().max(1e-6);
    let mut worst = 0.0f32;
    let mut palette = Vec::new();
    let mut checked = 0;
    for node in scene.mesh_nodes() {
        let Some(s) = scene.nodes[node].skin else { continue };
        pose::joint_palette(scene, s, node, &model.globals, &mut palette);
        for prim in &scene.meshes[scene.nodes[node].mesh.unwrap()].primitives {
            let (gp, gn) = skin_check::skin_on_gpu(gpu, prim, &palette, skinning);
            let (mut cp, mut cn) = (Vec::new(), Vec::new());
            match skinning {
                Skinning::Lbs => skin::lbs(prim, &palette, &mut cp, &mut cn),
                Skinning::Dqs => {
                    let mut joints = Vec::new();
                    skin::joint_dqs(&palette, &mut joints);
                    skin::dqs(prim, &joints, &mut cp, &mut cn);
                }
            }
            assert_eq!(gp.len(), cp.len());
            for i in 0..cp.len() {
                worst = worst.max((gp[i] - cp[i]).length() / diag);
                assert!(gp[i].is_finite() && gn[i].is_finite(), "vertex {i} not finite on the GPU");
                // Normals agree in direction (both unit).
                assert!(gn[i].dot(cn[i]) > 0.999, "normal {i}: gpu {:?} cpu {:?}", gn[i], cn[i]);
            }
            checked += cp.len();
        }
    }
    assert!(checked > 0, "{}: no skinned vertices", scene.name);
    worst
}

#[test]
fn gpu_skinning_equals_cpu_on_cesium_man_and_fox() {
    let Some(gpu) = common::gpu() else { return };
    let Some(dir) = common::samples() else { return };
    for (name, clip) in [("CesiumMan.glb", 0usize), ("Fox.glb", 2)] {
        let mut model = Model::load(&dir.join("gltf").join(name)).unwrap();
        let duration = model.scene.clips[clip].duration;
        for t in [0.0, duration * 0.37, duration * 0.81] {
            model.pose_at(Some(clip), t, RotationBlend::Slerp);
            for skinning in [Skinning::Lbs, Skinning::Dqs] {
                let err = gpu_cpu_error(&gpu, &model, skinning);
                eprintln!("{name} t={t:.3} {skinning:?}: max |gpu - cpu| = {err:.2e} of the diagonal");
                assert!(err <= 1e-4, "{name} t={t} {skinning:?}: GPU differs from CPU by {err} of the diagonal");
            }
        }
    }
}

#[test]
fn gpu_dqs_matches_blends_worked_out_by_hand() {
    // Independent of the CPU port: joints given as literal dual quaternions, expected
    // positions and normals computed by hand (tests/common/dq_cases.rs), 3 and 4 influences
    // in different hemispheres, the heaviest not first.
    use common::dq_cases;
    let Some(gpu) = common::gpu() else { return };
    let joints: Vec<GpuJointDq> = dq_cases::JOINTS
        .iter()
        .map(|&(real, dual)| GpuJointDq {
            real,
            dual,
            scale: [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]],
        })
        .collect();
    let prim = Primitive {
        positions: vec![dq_cases::P; 2],
        normals: vec![dq_cases::N; 2],
        uvs: vec![[0.0; 2]; 2],
        joints: dq_cases::CASES.iter().map(|c| c.joints).collect(),
        weights: dq_cases::CASES.iter().map(|c| c.weights).collect(),
        ..Default::default()
    };
    let (p, n) = skin_check::skin_dq_on_gpu(&gpu, &prim, &joints);
    for (i, case) in dq_cases::CASES.iter().enumerate() {
        eprintln!("GPU {}: p' = {:?} (by hand {:?}), n' = {:?}", case.name, p[i], case.position, n[i]);
        assert!(p[i].abs_diff_eq(case.position, 1e-5), "{}: GPU {:?}, by hand {:?}", case.name, p[i], case.position);
        assert!(n[i].abs_diff_eq(case.normal, 1e-5), "{}: GPU normal {:?}, by hand {:?}", case.name, n[i], case.normal);
    }
}

/// A skin of `joints` joints, each owning a small quad that also leans on a far-away joint,
/// posed by giving every joint its own rotation and lift. Joint k's bind position is on a grid.
fn many_joint_scene(joints: usize) -> Scene {
    let cols = 40;
    let bind = |k: usize| Vec3::new((k % cols) as f32, 0.0, (k / cols) as f32);
    let mut nodes = vec![Node {
        name: "mesh".into(),
        parent: None,
        children: vec![],
        rest: Transform::IDENTITY,
        rest_matrix: None,
        mesh: Some(0),
        skin: Some(0),
    }];
    for k in 0..joints {
        let pose = Transform {
            translation: bind(k) + Vec3::new(0.0, (k as f32 * 0.7).sin() * 2.0, 0.0),
            rotation: Quat::from_rotation_y(k as f32 * 0.37) * Quat::from_rotation_x((k as f32 * 0.11).sin()),
            scale: Vec3::ONE,
        };
        nodes.push(Node {
            name: format!("j{k}"),
            parent: None,
            children: vec![],
            rest: pose,
            rest_matrix: None,
            mesh: None,
            skin: None,
        });
    }
    let mut prim = Primitive::default();
    for k in 0..joints {
        let base = prim.positions.len() as u32;
        for (dx, dz) in [(-0.3, -0.3), (0.3, -0.3), (0.3, 0.3), (-0.3, 0.3)] {
            prim.positions.push(bind(k) + Vec3::new(dx, 0.0, dz));
            prim.normals.push(Vec3::Y);
            prim.uvs.push([0.0, 0.0]);
            let far = (k * 7 + 500) % joints;
            prim.joints.push([k as u16, far as u16, 0, 0, 0, 0, 0, 0]);
            prim.weights.push([0.8, 0.2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        }
        prim.indices.extend_from_slice(&[base, base + 1, base + 2, base, base + 2, base + 3]);
    }
    Scene {
        name: format!("{joints} joints"),
        nodes,
        roots: (0..=joints).collect(),
        order: (0..=joints).collect(),
        meshes: vec![Mesh { name: "quads".into(), primitives: vec![prim] }],
        skins: vec![Skin {
            name: "big".into(),
            joints: (1..=joints).collect(),
            inverse_bind: (0..joints).map(|k| Mat4::from_translation(-bind(k))).collect(),
        }],
        ..Default::default()
    }
}

#[test]
fn thousand_joint_skin_matches_cpu_on_gpu_and_on_screen() {
    let Some(gpu) = common::gpu() else { return };
    let model = Model::from_scene(many_joint_scene(1000));
    assert_eq!(model.scene.skins[0].joints.len(), 1000);
    for skinning in [Skinning::Lbs, Skinning::Dqs] {
        let err = gpu_cpu_error(&gpu, &model, skinning);
        eprintln!("1000 joints {skinning:?}: max |gpu - cpu| = {err:.2e} of the diagonal");
        assert!(err <= 1e-4, "{skinning:?}: {err}");
    }
    // The same picture from the CPU-skinned mesh drawn as a static mesh.
    let posed = skin::posed_world(&model.scene, &model.globals);
    let mut static_scene = model.scene.clone();
    static_scene.skins.clear();
    static_scene.nodes.truncate(1);
    static_scene.nodes[0].skin = None;
    static_scene.roots = vec![0];
    static_scene.order = vec![0];
    let p = &mut static_scene.meshes[0].primitives[0];
    p.positions = posed[0].positions.clone();
    p.normals = posed[0].normals.clone();
    p.joints.clear();
    p.weights.clear();
    let mut reference = Model::from_scene(static_scene);
    reference.bounds = model.bounds;
    let opts = RenderOptions { width: 320, height: 240, show_grid: false, pitch_deg: 60.0, ..Default::default() };
    let mut renderer = Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, &model.scene, &model.bounds);
    let skinned = headless::render_image(&gpu, &mut renderer, &model, &opts);
    renderer.set_scene(&gpu, &reference.scene, &reference.bounds);
    let expected = headless::render_image(&gpu, &mut renderer, &reference, &opts);
    let bg = skinned.get_pixel(0, 0).0;
    let covered = expected.pixels().filter(|p| p.0 != bg).count();
    let differ = skinned
        .pixels()
        .zip(expected.pixels())
        .filter(|(a, b)| (0..3).any(|i| (a.0[i] as i32 - b.0[i] as i32).abs() > 24))
        .count();
    eprintln!("1000 joints: {covered} pixels covered, {differ} differ from the CPU-skinned picture");
    assert!(covered > 2000, "the quads cover only {covered} pixels");
    assert!(differ * 100 < covered, "{differ} of {covered} pixels differ from the CPU reference picture");
}

#[test]
fn split_render_of_cesium_man_shows_two_different_non_blank_halves() {
    if common::gpu().is_none() {
        return;
    }
    let Some(file) = common::sample("CesiumMan.glb") else { return };
    let out = common::temp_dir("split").join("split.png");
    let status = std::process::Command::new(common::sinew_bin())
        .args([
            "render",
            file.to_str().unwrap(),
            "--skinning",
            "split",
            "--time",
            "1.2",
            "--size",
            "640x360",
            "--no-grid",
        ])
        .args(["--out", out.to_str().unwrap()])
        .status()
        .unwrap();
    assert!(status.success());
    let img = image::open(&out).unwrap().to_rgb8();
    let bg = img.get_pixel(639, 359).0;
    // Below the label band: the model only.
    let (mut left, mut right, mut differ) = (0, 0, 0);
    for y in 60..360 {
        for x in 0..320 {
            let (l, r) = (img.get_pixel(x, y).0, img.get_pixel(x + 320, y).0);
            left += (l != bg) as u32;
            right += (r != bg) as u32;
            differ += (0..3).any(|i| (l[i] as i32 - r[i] as i32).abs() > 16) as u32;
        }
    }
    eprintln!("split: left {left} px, right {right} px, {differ} px differ");
    assert!(left > 2000 && right > 2000, "a half is blank: {left} / {right}");
    assert!(differ > 40, "LBS and DQS halves are the same ({differ} px differ)");
    // The labels sit at the top of each half: bright text pixels there.
    let bright = |x0: u32| {
        (x0..x0 + 320)
            .flat_map(|x| (0..50).map(move |y| (x, y)))
            .filter(|&(x, y)| img.get_pixel(x, y).0[0] > 200)
            .count()
    };
    assert!(bright(0) > 20 && bright(320) > 20, "labels missing");
}

#[test]
fn split_mode_frames_each_half() {
    // Split halves the aspect: the camera must still fit the model in each half.
    let model = Model::from_scene(sinew::scene::import_slice(&sinew::assets::tentacle(), "t.glb", None).unwrap());
    let opts = RenderOptions { width: 400, height: 300, skinning: SkinningMode::Split, ..Default::default() };
    let cam = opts.camera(&model);
    let vp = cam.view_projection(200.0 / 300.0);
    for c in model.bounds.corners() {
        let p = vp.project_point3(c);
        assert!(p.x.abs() <= 1.0 && p.y.abs() <= 1.0, "{p:?}");
    }
}
