//! `sinew export` end to end: world-space PLY/OBJ of the posed model, vertex for vertex.

mod common;

use std::process::Command;

use glam::Vec3;

/// Vertex positions of an ASCII PLY written by sinew.
fn read_ply(text: &str) -> (Vec<Vec3>, usize) {
    let mut lines = text.lines();
    let (mut verts, mut faces) = (0usize, 0usize);
    for l in lines.by_ref() {
        if let Some(n) = l.strip_prefix("element vertex ") {
            verts = n.trim().parse().unwrap();
        } else if let Some(n) = l.strip_prefix("element face ") {
            faces = n.trim().parse().unwrap();
        } else if l == "end_header" {
            break;
        }
    }
    let pos = lines
        .by_ref()
        .take(verts)
        .map(|l| {
            let v: Vec<f32> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            Vec3::new(v[0], v[1], v[2])
        })
        .collect();
    (pos, faces)
}

fn export(file: &std::path::Path, out: &std::path::Path, extra: &[&str]) -> std::process::Output {
    Command::new(common::sinew_bin())
        .args(["export", file.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .args(extra)
        .output()
        .unwrap()
}

#[test]
fn cesium_man_export_moves_over_the_clip() {
    let Some(file) = common::sample("CesiumMan.glb") else { return };
    let dir = common::temp_dir("export");
    let mut boxes = Vec::new();
    for t in ["0", "0.5", "1.0", "1.5"] {
        let out = dir.join(format!("cesium-{t}.ply"));
        let run = export(&file, &out, &["--clip", "0", "--time", t]);
        assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
        let (pos, faces) = read_ply(&std::fs::read_to_string(&out).unwrap());
        assert_eq!(pos.len(), 3273, "as many vertices as the file has");
        assert_eq!(faces, 4672);
        assert!(pos.iter().all(|p| p.is_finite()));
        let (mn, mx) =
            pos.iter().fold((Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)), |(a, b), p| (a.min(*p), b.max(*p)));
        boxes.push((mn, mx));
    }
    // The walk moves the limbs: the bounding box changes over the clip.
    let moved = boxes
        .windows(2)
        .filter(|w| (w[0].0 - w[1].0).abs().max_element() > 0.01 || (w[0].1 - w[1].1).abs().max_element() > 0.01)
        .count();
    assert!(moved >= 2, "bounding box barely changes: {boxes:?}");
}

#[test]
fn export_obj_and_ply_agree_and_bad_arguments_are_refused() {
    let file = common::asset(sinew::assets::DEFAULT_MODEL);
    let dir = common::temp_dir("export-formats");
    let (ply, obj) = (dir.join("t.ply"), dir.join("t.obj"));
    assert!(export(&file, &ply, &["--time", "0.7"]).status.success());
    assert!(export(&file, &obj, &["--clip", "wave", "--time", "0.7"]).status.success());
    let (pos, _) = read_ply(&std::fs::read_to_string(&ply).unwrap());
    let obj_pos: Vec<Vec3> = std::fs::read_to_string(&obj)
        .unwrap()
        .lines()
        .filter_map(|l| l.strip_prefix("v "))
        .map(|l| {
            let v: Vec<f32> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            Vec3::new(v[0], v[1], v[2])
        })
        .collect();
    assert_eq!(pos, obj_pos, "both formats carry the same f32 values");

    // Written values are the CPU reference exactly (shortest round-trip floats).
    let mut model = sinew::model::Model::load(&file).unwrap();
    model.pose_at(Some(0), 0.7, sinew::anim::sample::RotationBlend::Slerp);
    let posed = sinew::skin::posed_world(&model.scene, &model.globals);
    assert_eq!(posed[0].positions, pos);

    assert_eq!(export(&file, &dir.join("x.stl"), &[]).status.code(), Some(2), "unknown extension");
    assert_eq!(export(&file, &ply, &["--clip", "nope"]).status.code(), Some(2), "unknown clip");
    assert_eq!(export(&file, &ply, &["--time", "nan"]).status.code(), Some(2), "bad time");
}

/// A rigid (unskinned) mesh on a child of an animated node follows the animation.
#[test]
fn rigid_prop_follows_its_animated_parent() {
    use sinew::anim::{Clip, Interpolation, Keys, Property, Track};
    use sinew::scene::{Mesh, Node, Primitive, Scene, Transform};
    let node = |name: &str, parent, children, mesh| Node {
        name: name.into(),
        parent,
        children,
        rest: Transform { translation: Vec3::new(0.0, 1.0, 0.0), ..Transform::IDENTITY },
        rest_matrix: None,
        mesh,
        skin: None,
    };
    let prim = Primitive {
        positions: vec![Vec3::ZERO, Vec3::X, Vec3::Z],
        normals: vec![Vec3::Y; 3],
        uvs: vec![[0.0; 2]; 3],
        indices: vec![0, 1, 2],
        ..Default::default()
    };
    let scene = Scene {
        name: "prop".into(),
        nodes: vec![node("arm", None, vec![1], None), node("prop", Some(0), vec![], Some(0))],
        roots: vec![0],
        order: vec![0, 1],
        meshes: vec![Mesh { name: "prop".into(), primitives: vec![prim] }],
        clips: vec![Clip {
            name: "slide".into(),
            duration: 1.0,
            tracks: vec![Track {
                node: 0,
                property: Property::Translation,
                interpolation: Interpolation::Linear,
                times: vec![0.0, 1.0],
                keys: Keys::Vec3(vec![Vec3::ZERO, Vec3::new(4.0, 0.0, 0.0)]),
            }],
        }],
        ..Default::default()
    };
    let mut model = sinew::model::Model::from_scene(scene);
    let blend = sinew::anim::sample::RotationBlend::Slerp;
    model.pose_at(Some(0), 0.0, blend);
    let at0 = sinew::skin::posed_world(&model.scene, &model.globals)[0].positions.clone();
    model.pose_at(Some(0), 0.5, blend);
    let at_half = sinew::skin::posed_world(&model.scene, &model.globals)[0].positions.clone();
    // Parent slides to x = 2 at t = 0.5; the child adds its own rest offset of y = 1.
    assert!((at0[0] - Vec3::new(0.0, 1.0, 0.0)).length() < 1e-6, "{:?}", at0[0]);
    assert!((at_half[0] - Vec3::new(2.0, 1.0, 0.0)).length() < 1e-6, "{:?}", at_half[0]);
    assert!((at_half[1] - Vec3::new(3.0, 1.0, 0.0)).length() < 1e-6);
}
