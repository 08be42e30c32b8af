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
