//! Several meshes, skins and clips at once: a generated file with two skinned limbs (each its
//! own skin) and a rigid box, one clip turning both limbs and moving the box. Every part follows
//! the same pose: on the CPU (the posed vertices against rotations worked out here) and on the
//! GPU (the picture against the CPU-posed mesh drawn static).

mod common;

use std::f32::consts::FRAC_PI_2;

use glam::{Quat, Vec3};
use serde_json::json;
use sinew::anim::sample::RotationBlend;
use sinew::assets::{GlbWriter, cylinder};
use sinew::model::Model;

/// Limb A (skin 0) stands at x = −1 and bends about Z; limb B (skin 1) at x = +1 bends about
/// X; the box (no skin) rises by 1. All in one 1 s clip.
fn two_skins_and_a_box() -> Vec<u8> {
    let mut g = GlbWriter::default();
    let (pos, nrm, idx) = cylinder(0.2, 2.0, 21, 16);
    let limb = |g: &mut GlbWriter| g.skinned_chain_mesh(&pos, &nrm, &idx, &[0.0, 1.0], 0.5);
    let (attr_a, idx_a, ibm_a) = limb(&mut g);
    let (attr_b, idx_b, ibm_b) = limb(&mut g);
    let (bp, bn, bi) = cylinder(0.3, 0.3, 2, 8);
    let box_attr = json!({ "POSITION": g.vec3(&bp, true, Some(34962)), "NORMAL": g.vec3(&bn, false, Some(34962)) });
    let box_idx = g.indices_u32(&bi);
    let times = g.times(&[0.0, 1.0]);
    let turn_a = g.quats(&[Quat::IDENTITY, Quat::from_rotation_z(FRAC_PI_2)]);
    let turn_b = g.quats(&[Quat::IDENTITY, Quat::from_rotation_x(FRAC_PI_2)]);
    let rise = g.vec3(&[Vec3::new(0.0, 0.0, 2.0), Vec3::new(0.0, 1.0, 2.0)], false, None);
    // Both limbs are bound on the axis (joints at y = 0 and 1); their roots stand at x = ∓1, so
    // each limb is drawn there.
    let doc = json!({
        "scene": 0,
        "scenes": [{ "nodes": [0, 1, 3, 4, 6] }],
        "nodes": [
            { "name": "limb A", "mesh": 0, "skin": 0 },
            { "name": "A root", "translation": [-1.0, 0.0, 0.0], "children": [2] },
            { "name": "A upper", "translation": [0.0, 1.0, 0.0] },
            { "name": "limb B", "mesh": 1, "skin": 1 },
            { "name": "B root", "translation": [1.0, 0.0, 0.0], "children": [5] },
            { "name": "B upper", "translation": [0.0, 1.0, 0.0] },
            { "name": "box", "mesh": 2, "translation": [0.0, 0.0, 2.0] },
        ],
        "meshes": [
            { "primitives": [{ "attributes": attr_a, "indices": idx_a }] },
            { "primitives": [{ "attributes": attr_b, "indices": idx_b }] },
            { "primitives": [{ "attributes": box_attr, "indices": box_idx }] },
        ],
        "skins": [
            { "joints": [1, 2], "inverseBindMatrices": ibm_a },
            { "joints": [4, 5], "inverseBindMatrices": ibm_b },
        ],
        "animations": [{ "name": "all",
            "samplers": [
                { "input": times, "output": turn_a, "interpolation": "LINEAR" },
                { "input": times, "output": turn_b, "interpolation": "LINEAR" },
                { "input": times, "output": rise, "interpolation": "LINEAR" },
            ],
            "channels": [
                { "sampler": 0, "target": { "node": 2, "path": "rotation" } },
                { "sampler": 1, "target": { "node": 5, "path": "rotation" } },
                { "sampler": 2, "target": { "node": 6, "path": "translation" } },
            ] }],
    });
    g.finish(doc)
}

/// Where a rest vertex of a part should be at the clip's end.
type Expected = Box<dyn Fn(Vec3) -> Vec3>;

fn model() -> Model {
    let scene = sinew::scene::import_slice(&two_skins_and_a_box(), "multi.glb", None).unwrap();
    assert!(scene.warnings.is_empty(), "{:?}", scene.warnings);
    Model::from_scene(scene)
}

#[test]
fn every_mesh_and_skin_follows_one_pose_on_the_cpu() {
    let m = model();
    let mut pose = m.instance();
    assert_eq!((m.scene.skins.len(), m.scene.meshes.len()), (2, 3));
    pose.pose_at(&m.scene, Some(0), 1.0, RotationBlend::Slerp);
    let posed = sinew::skin::posed_world(&m.scene, &pose.globals);
    assert_eq!(posed.len(), 3, "two skinned limbs and the rigid box are drawn");
    let rest = |i: usize| &m.scene.meshes[posed[i].mesh].primitives[0].positions;
    // By hand: the limbs' upper halves (y ≥ 1.5, weighted fully to the upper joint) turn 90°
    // about their joint at (±1, 1, 0); the box rises by 1.
    let cases: [(usize, Expected); 3] = [
        (0, Box::new(|p: Vec3| Vec3::new(-1.0, 1.0, 0.0) + Quat::from_rotation_z(FRAC_PI_2) * (p - Vec3::Y))),
        (1, Box::new(|p: Vec3| Vec3::new(1.0, 1.0, 0.0) + Quat::from_rotation_x(FRAC_PI_2) * (p - Vec3::Y))),
        (2, Box::new(|p: Vec3| p + Vec3::new(0.0, 1.0, 2.0))),
    ];
    for (i, expect) in cases {
        let mut checked = 0;
        for (v, p) in rest(i).iter().enumerate() {
            if i < 2 && p.y < 1.5 {
                continue;
            }
            let want = expect(*p);
            let got = posed[i].positions[v];
            assert!((got - want).length() < 1e-4, "part {i} vertex {v}: {got} want {want}");
            checked += 1;
        }
        assert!(checked > 30, "part {i}: only {checked} vertices checked");
    }
}

#[test]
fn every_mesh_and_skin_follows_one_pose_on_the_gpu() {
    let Some(gpu) = common::gpu() else { return };
    let m = model();
    let mut pose = m.instance();
    pose.pose_at(&m.scene, Some(0), 1.0, RotationBlend::Slerp);
    // The CPU-posed parts as one static scene of rigid world-space meshes.
    let posed = sinew::skin::posed_world(&m.scene, &pose.globals);
    let mut scene = m.scene.clone();
    scene.clips.clear();
    for (i, pp) in posed.iter().enumerate() {
        let prim = &mut scene.meshes[pp.mesh].primitives[0];
        prim.positions = pp.positions.clone();
        prim.normals = pp.normals.clone();
        prim.joints.clear();
        prim.weights.clear();
        let node = pp.node;
        scene.nodes[node].skin = None;
        scene.nodes[node].rest = sinew::scene::Transform::IDENTITY;
        let _ = i;
    }
    let mut reference = Model::from_scene(scene);
    reference.bounds = m.bounds;
    let opts = sinew::headless::RenderOptions { width: 320, height: 240, ..Default::default() };
    let render = |model: &Model, pose: &sinew::instance::Instance| {
        let mut r = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
        r.set_scene(&gpu, &model.scene, &m.bounds);
        sinew::headless::render_image(&gpu, &mut r, model, pose, &opts)
    };
    let (gpu_img, cpu_img) = (render(&m, &pose), render(&reference, &reference.instance()));
    let rest = model();
    let mut rest_pose = rest.instance();
    rest_pose.pose_at(&rest.scene, Some(0), 0.0, RotationBlend::Slerp);
    let still = render(&rest, &rest_pose);
    let differ = common::visibly_different;
    let (d, moved) = (differ(&gpu_img, &cpu_img), differ(&gpu_img, &still));
    eprintln!("two skins and a box: GPU vs CPU-posed {d} px differ; the clip moved {moved} px");
    assert!(moved > 1000, "the clip moves too little to test ({moved} px)");
    assert!(d < 30, "the GPU pose differs from the CPU pose in {d} px");
}
