//! GPU skinning equals the CPU reference: the WGSL skinning functions run in a compute shader
//! (the same functions the vertex shader calls) on real models, a 1000-joint skin renders as
//! the CPU says it should, and Split shows LBS and DQS side by side.

mod common;

use glam::{Mat4, Quat, Vec3};
use sinew::anim::pose;
use sinew::anim::sample::RotationBlend;
use sinew::headless::{self, RenderOptions};
use sinew::instance::Instance;
use sinew::model::Model;
use sinew::render::{Renderer, SkinningMode, skin_check};
use sinew::scene::{Mesh, Node, Primitive, Scene, Skin, Transform};
use sinew::skin::{self, GpuJointDq, Skinning};

/// Largest GPU−CPU position difference over every skinned primitive of `model`, relative to
/// the bounding-box diagonal.
fn gpu_cpu_error(gpu: &sinew::render::Gpu, model: &Model, pose: &Instance, skinning: Skinning) -> f32 {
    let scene = &model.scene;
    let diag = model.bounds.diagonal().max(1e-6);
    let mut worst = 0.0f32;
    let mut palette = Vec::new();
    let mut checked = 0;
    for node in scene.mesh_nodes() {
        let Some(s) = scene.nodes[node].skin else { continue };
        pose::joint_palette(scene, s, node, &pose.globals, &mut palette);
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
                // Normals agree in direction (both unit); a primitive without normals in the
                // file (Fox) is drawn flat from its faces, and its zero normals stay zero.
                if prim.flat {
                    assert!(gn[i] == glam::Vec3::ZERO && cn[i] == glam::Vec3::ZERO, "normal {i} of a flat primitive");
                } else {
                    assert!(gn[i].dot(cn[i]) > 0.999, "normal {i}: gpu {:?} cpu {:?}", gn[i], cn[i]);
                }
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
        let model = Model::load(&dir.join("gltf").join(name)).unwrap();
        let mut pose = model.instance();
        let duration = model.scene.clips[clip].duration;
        for t in [0.0, duration * 0.37, duration * 0.81] {
            pose.pose_at(&model.scene, Some(clip), t, RotationBlend::Slerp);
            for skinning in [Skinning::Lbs, Skinning::Dqs] {
                let err = gpu_cpu_error(&gpu, &model, &pose, skinning);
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
        // Counter-clockwise seen from +Y, the side the normals give: the material is
        // single-sided, so only that side is drawn.
        prim.indices.extend_from_slice(&[base, base + 2, base + 1, base, base + 3, base + 2]);
    }
    Scene {
        name: format!("{joints} joints"),
        nodes,
        roots: (0..=joints).collect(),
        order: (0..=joints).collect(),
        meshes: vec![Mesh { name: "quads".into(), primitives: vec![prim], ..Default::default() }],
        skins: vec![Skin {
            name: "big".into(),
            joints: (1..=joints).collect(),
            inverse_bind: (0..joints).map(|k| Mat4::from_translation(-bind(k))).collect(),
        }],
        ..Default::default()
    }
}

/// `model` in its current pose skinned on the CPU with `skinning`, as a static scene (one
/// unskinned node per drawn primitive, world space), framed by the same bounds.
fn cpu_static_copy(model: &Model, pose: &Instance, skinning: Skinning) -> Model {
    let scene = &model.scene;
    let posed = skin::posed_world_with(scene, &pose.globals, skinning);
    let (mut nodes, mut meshes) = (Vec::new(), Vec::new());
    for (i, pp) in posed.iter().enumerate() {
        let mut prim = scene.meshes[pp.mesh].primitives[pp.primitive].clone();
        prim.positions = pp.positions.clone();
        prim.normals = pp.normals.clone();
        prim.joints.clear();
        prim.weights.clear();
        meshes.push(Mesh { name: format!("cpu {i}"), primitives: vec![prim], ..Default::default() });
        nodes.push(Node {
            name: format!("cpu {i}"),
            parent: None,
            children: vec![],
            rest: Transform::IDENTITY,
            rest_matrix: None,
            mesh: Some(i),
            skin: None,
        });
    }
    let n = nodes.len();
    let mut reference = Model::from_scene(Scene {
        name: format!("{} (CPU {skinning:?})", scene.name),
        nodes,
        roots: (0..n).collect(),
        order: (0..n).collect(),
        meshes,
        materials: scene.materials.clone(),
        textures: scene.textures.clone(),
        ..Default::default()
    });
    reference.bounds = model.bounds;
    reference
}

fn render(gpu: &sinew::render::Gpu, model: &Model, pose: &Instance, opts: &RenderOptions) -> image::RgbaImage {
    let mut renderer = Renderer::new(gpu, sinew::render::OFFSCREEN_FORMAT);
    renderer.set_scene(gpu, &model.scene, &model.bounds);
    headless::render_image(gpu, &mut renderer, model, pose, opts)
}

/// [`render`] of a static model (its rest pose).
fn render_rest(gpu: &sinew::render::Gpu, model: &Model, opts: &RenderOptions) -> image::RgbaImage {
    render(gpu, model, &model.instance(), opts)
}

/// Pixels of `want` (from `rows` on) that are not background, and pixels of `got` that
/// differ from `want` by more than 24 in a channel; `got` is read at column offset `x0`.
fn pixel_diff(got: &image::RgbaImage, x0: u32, want: &image::RgbaImage, rows: u32) -> (usize, usize) {
    let bg = want.get_pixel(0, want.height() - 1).0;
    let (mut covered, mut differ) = (0, 0);
    for y in rows..want.height() {
        for x in 0..want.width() {
            let (a, b) = (got.get_pixel(x + x0, y).0, want.get_pixel(x, y).0);
            covered += (b != bg) as usize;
            differ += (0..3).any(|i| (a[i] as i32 - b[i] as i32).abs() > 24) as usize;
        }
    }
    (covered, differ)
}

#[test]
fn thousand_joint_skin_matches_cpu_on_gpu_and_on_screen() {
    let Some(gpu) = common::gpu() else { return };
    let model = Model::from_scene(many_joint_scene(1000));
    let pose = model.instance();
    assert_eq!(model.scene.skins[0].joints.len(), 1000);
    for skinning in [Skinning::Lbs, Skinning::Dqs] {
        let err = gpu_cpu_error(&gpu, &model, &pose, skinning);
        eprintln!("1000 joints {skinning:?}: max |gpu - cpu| = {err:.2e} of the diagonal");
        assert!(err <= 1e-4, "{skinning:?}: {err}");
    }
    // Through the real renderer (vertex shader, not the compute check): each mode's picture
    // equals the CPU-skinned mesh of the same mode drawn as a static mesh.
    let opts = RenderOptions { width: 320, height: 240, show_grid: false, pitch_deg: 60.0, ..Default::default() };
    let mut pictures = Vec::new();
    for (skinning, mode) in [(Skinning::Lbs, SkinningMode::Lbs), (Skinning::Dqs, SkinningMode::Dqs)] {
        let opts = RenderOptions { skinning: mode, ..opts.clone() };
        let skinned = render(&gpu, &model, &pose, &opts);
        let expected = render_rest(&gpu, &cpu_static_copy(&model, &pose, skinning), &opts);
        let (covered, differ) = pixel_diff(&skinned, 0, &expected, 0);
        eprintln!("1000 joints {skinning:?}: {covered} pixels covered, {differ} differ from the CPU-skinned picture");
        assert!(covered > 2000, "the quads cover only {covered} pixels");
        assert!(differ * 100 < covered, "{skinning:?}: {differ} of {covered} pixels differ from the CPU reference");
        pictures.push(expected);
    }
    // The check has teeth: the two modes' references are far apart here.
    let (covered, differ) = pixel_diff(&pictures[0], 0, &pictures[1], 0);
    eprintln!("1000 joints: CPU LBS and CPU DQS pictures differ in {differ} of {covered} pixels");
    assert!(
        differ * 10 > covered,
        "LBS and DQS look alike here ({differ} of {covered}): the test cannot tell them apart"
    );
}

#[test]
fn split_halves_are_the_cpu_lbs_and_cpu_dqs_pictures() {
    // The twist limb at 180°: LBS collapses to a candy wrapper, DQS keeps its radius, so a
    // wrong DQS (or LBS in the DQS half) shows. Each half is compared with the CPU-skinned
    // static mesh of its mode and with the single-mode GPU render, below the label band.
    let Some(gpu) = common::gpu() else { return };
    let model = Model::from_scene(
        sinew::scene::import_slice(&sinew::assets::twist(), sinew::assets::TWIST_MODEL, None).unwrap(),
    );
    let mut pose = model.instance();
    pose.pose_at(&model.scene, Some(0), 2.0, RotationBlend::Slerp);
    let (w, h, label_rows) = (320, 300, 40);
    let split = RenderOptions {
        width: 2 * w,
        height: h,
        show_grid: false,
        skinning: SkinningMode::Split,
        ..Default::default()
    };
    let split_img = render(&gpu, &model, &pose, &split);
    for (half, skinning, mode) in [(0, Skinning::Lbs, SkinningMode::Lbs), (1, Skinning::Dqs, SkinningMode::Dqs)] {
        let opts = RenderOptions { width: w, height: h, skinning: mode, ..split.clone() };
        let cpu = render_rest(&gpu, &cpu_static_copy(&model, &pose, skinning), &opts);
        let single = render(&gpu, &model, &pose, &opts);
        let (covered, differ_cpu) = pixel_diff(&split_img, half * w, &cpu, label_rows);
        let (_, differ_single) = pixel_diff(&split_img, half * w, &single, label_rows);
        eprintln!(
            "split {mode:?} half: {covered} px covered, {differ_cpu} differ from CPU {skinning:?}, {differ_single} from the {mode:?} render"
        );
        assert!(covered > 3000, "{mode:?} half nearly blank: {covered}");
        assert!(
            differ_cpu * 100 < covered,
            "{mode:?} half: {differ_cpu} of {covered} px differ from the CPU {skinning:?} mesh"
        );
        assert!(
            differ_single * 100 < covered,
            "{mode:?} half: {differ_single} of {covered} px differ from the single-mode render"
        );
    }
    // Teeth: the two CPU references differ a lot, so a DQS half showing LBS would fail above.
    let lbs = render_rest(
        &gpu,
        &cpu_static_copy(&model, &pose, Skinning::Lbs),
        &RenderOptions { width: w, height: h, ..split.clone() },
    );
    let dqs = render_rest(
        &gpu,
        &cpu_static_copy(&model, &pose, Skinning::Dqs),
        &RenderOptions { width: w, height: h, ..split.clone() },
    );
    let (covered, differ) = pixel_diff(&lbs, 0, &dqs, label_rows);
    eprintln!("twist 180°: CPU LBS and DQS differ in {differ} of {covered} px");
    assert!(differ * 20 > covered, "LBS and DQS pictures too alike ({differ} of {covered})");
}

#[test]
fn mirrored_joints_skin_and_shade_like_the_plain_rig_on_the_gpu() {
    // Every joint of this rig is a reflection (root scale (−1, 1, 1)). GPU normals must follow
    // the CPU's outward convention in both modes, and the rest pose (the same cylinder as the
    // plain bend limb) must look the same as the plain rig's.
    let Some(gpu) = common::gpu() else { return };
    let load = |bytes: Vec<u8>| Model::from_scene(sinew::scene::import_slice(&bytes, "limb.glb", None).unwrap());
    let mut mirrored = load(sinew::assets::mirrored_bend());
    let mut mirrored_pose = mirrored.instance();
    let plain = load(sinew::assets::bend());
    let mut plain_pose = plain.instance();
    for t in [0.0, 1.0, 2.0] {
        mirrored_pose.pose_at(&mirrored.scene, Some(0), t, RotationBlend::Slerp);
        for skinning in [Skinning::Lbs, Skinning::Dqs] {
            // Also asserts GPU and CPU normals agree (dot > 0.999) vertex by vertex.
            let err = gpu_cpu_error(&gpu, &mirrored, &mirrored_pose, skinning);
            assert!(err <= 1e-4, "t={t} {skinning:?}: {err}");
        }
    }
    mirrored_pose.pose_at(&mirrored.scene, Some(0), 0.0, RotationBlend::Slerp);
    plain_pose.pose_at(&plain.scene, Some(0), 0.0, RotationBlend::Slerp);
    // Its clip bends the other way, so frame both alike.
    mirrored.bounds = plain.bounds;
    let mesh_node = mirrored.scene.mesh_nodes().next().unwrap();
    let mut palette = Vec::new();
    pose::joint_palette(&mirrored.scene, 0, mesh_node, &mirrored_pose.globals, &mut palette);
    assert!(palette.iter().all(|m| m.determinant() < 0.0), "every joint mirrored");
    let prim = &mirrored.scene.meshes[0].primitives[0];
    for skinning in [Skinning::Lbs, Skinning::Dqs] {
        let (p, n) = skin_check::skin_on_gpu(&gpu, prim, &palette, skinning);
        // Side vertices (41 rings of 32): outward is away from the Y axis.
        for i in 0..41 * 32 {
            let out = Vec3::new(p[i].x, 0.0, p[i].z).normalize();
            assert!(n[i].dot(out) > 0.999, "{skinning:?} vertex {i}: GPU normal {:?}, outward {out:?}", n[i]);
        }
    }
    for mode in [SkinningMode::Lbs, SkinningMode::Dqs] {
        let opts = RenderOptions { width: 240, height: 240, show_grid: false, skinning: mode, ..Default::default() };
        let (got, want) = (render(&gpu, &mirrored, &mirrored_pose, &opts), render(&gpu, &plain, &plain_pose, &opts));
        let (covered, differ) = pixel_diff(&got, 0, &want, 0);
        eprintln!("mirrored rig {mode:?}: {differ} of {covered} px differ from the plain rig");
        assert!(covered > 2000, "{covered}");
        assert!(differ * 100 < covered, "{mode:?}: mirrored rig shaded differently ({differ} of {covered} px)");
    }
    // A mirrored node (no skin): the CPU-posed plain limb under a node scaled (−1, 1, 1).
    let mut node_mirrored = cpu_static_copy(&plain, &plain_pose, Skinning::Lbs);
    node_mirrored.scene.nodes[0].rest.scale = Vec3::new(-1.0, 1.0, 1.0);
    let node_pose = Instance::new(&node_mirrored.scene);
    assert!(node_pose.globals[0].determinant() < 0.0);
    let opts = RenderOptions { width: 240, height: 240, show_grid: false, ..Default::default() };
    let (covered, differ) =
        pixel_diff(&render(&gpu, &node_mirrored, &node_pose, &opts), 0, &render(&gpu, &plain, &plain_pose, &opts), 0);
    eprintln!("mirrored node: {differ} of {covered} px differ from the plain rig");
    assert!(differ * 100 < covered, "mirrored node shaded differently ({differ} of {covered} px)");
}

#[test]
fn split_render_of_cesium_man_shows_two_different_non_blank_halves() {
    if common::gpu().is_none() {
        return;
    }
    let Some(file) = common::sample("CesiumMan.glb") else { return };
    let dir = common::temp_dir("split");
    let cli = |mode: &str, size: &str| {
        let out = dir.join(format!("{mode}.png"));
        let status = std::process::Command::new(common::sinew_bin())
            .args(["render", file.to_str().unwrap(), "--skinning", mode, "--time", "1.2", "--size", size, "--no-grid"])
            .args(["--out", out.to_str().unwrap()])
            .status()
            .unwrap();
        assert!(status.success(), "sinew render --skinning {mode}");
        image::open(&out).unwrap().to_rgba8()
    };
    let img = cli("split", "640x360");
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
    // Each half is its mode's own picture (same camera, half the width).
    for (half, mode) in [(0, "lbs"), (1, "dqs")] {
        let single = cli(mode, "320x360");
        let (covered, differ) = pixel_diff(&img, half * 320, &single, 60);
        eprintln!("split half {half} vs --skinning {mode}: {differ} of {covered} px differ");
        assert!(differ * 100 < covered, "split half {half} is not the {mode} picture ({differ} of {covered} px)");
    }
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

#[test]
fn eight_influences_skin_like_the_cpu_on_the_gpu() {
    // Vertices with 5 to 8 influences (JOINTS_1/WEIGHTS_1 in use, some of set 0 left empty)
    // beside ones with at most 4: the shader's second set must be read when present.
    let Some(gpu) = common::gpu() else { return };
    let mut prim = Primitive::default();
    let mut palette = Vec::new();
    for j in 0..12 {
        let a = j as f32 * 0.37;
        let q = Quat::from_euler(glam::EulerRot::XYZ, a, 1.3 * a, -0.7 * a);
        palette.push(Mat4::from_rotation_translation(q, Vec3::new(a.sin(), a.cos(), 0.3 * a)));
    }
    for v in 0..200u16 {
        let x = v as f32 * 0.05;
        prim.positions.push(Vec3::new(x.sin(), x * 0.1, x.cos()));
        prim.normals.push(Vec3::new(x.sin(), 0.0, x.cos()));
        let count = 1 + (v % 8) as usize;
        let mut joints = [0u16; 8];
        let mut weights = [0f32; 8];
        for k in 0..count {
            // Every third vertex leaves a slot of set 0 empty and fills set 1 instead.
            let slot = if v % 3 == 0 && k == 1 { 7 } else { k };
            joints[slot] = (v + 5 * k as u16) % 12;
            weights[slot] = 1.0 + k as f32;
        }
        let sum: f32 = weights.iter().sum();
        weights.iter_mut().for_each(|w| *w /= sum);
        prim.joints.push(joints);
        prim.weights.push(weights);
    }
    assert!(prim.weights.iter().filter(|w| w[4..].iter().any(|x| *x > 0.0)).count() > 50);
    for skinning in [Skinning::Lbs, Skinning::Dqs] {
        let (gp, gn) = skin_check::skin_on_gpu(&gpu, &prim, &palette, skinning);
        let (mut cp, mut cn) = (Vec::new(), Vec::new());
        match skinning {
            Skinning::Lbs => skin::lbs(&prim, &palette, &mut cp, &mut cn),
            Skinning::Dqs => {
                let mut joints = Vec::new();
                skin::joint_dqs(&palette, &mut joints);
                skin::dqs(&prim, &joints, &mut cp, &mut cn);
            }
        }
        let worst = gp.iter().zip(&cp).map(|(a, b)| (*a - *b).length()).fold(0.0f32, f32::max);
        let worst_n = gn.iter().zip(&cn).map(|(a, b)| (*a - *b).length()).fold(0.0f32, f32::max);
        eprintln!("8 influences {skinning:?}: max |gpu - cpu| = {worst:.2e} (normals {worst_n:.2e})");
        assert!(worst < 1e-5 && worst_n < 1e-4, "{skinning:?}: GPU differs from CPU: {worst:.2e}, {worst_n:.2e}");
    }
}
