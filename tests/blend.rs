//! Clip blending on the default character: a crossfade starts on clip A, ends on clip B and is
//! halfway the weighted blend worked out here; `--blend` on the command line poses the same.

mod common;

use std::process::Command;

use glam::{Quat, Vec4};
use sinew::anim::sample::RotationBlend;
use sinew::assets::character::CHARACTER_MODEL;
use sinew::instance::Instance;
use sinew::model::Model;
use sinew::playback::Playback;
use sinew::scene::Transform;

fn posed(model: &Model, inst: &mut Instance, clip: usize, t: f32) -> Vec<Transform> {
    inst.pose_at(&model.scene, Some(clip), t, RotationBlend::Slerp);
    inst.local.clone()
}

fn close(a: &[Transform], b: &[Transform], what: &str) {
    for (n, (x, y)) in a.iter().zip(b).enumerate() {
        let dq = x.rotation.dot(y.rotation).abs();
        assert!(
            (x.translation - y.translation).length() < 1e-6 && (x.scale - y.scale).length() < 1e-6 && dq > 1.0 - 1e-6,
            "{what}: node {n}: {x:?} vs {y:?}"
        );
        assert!((x.rotation.length() - 1.0).abs() < 1e-5, "{what}: node {n}: rotation not unit");
    }
}

#[test]
fn a_crossfade_starts_on_a_ends_on_b_and_is_the_weighted_blend_halfway() {
    let model = Model::load(&common::asset(CHARACTER_MODEL)).unwrap();
    let mut inst = model.instance();
    let clip = |m: &Model, name: &str| m.find_clip(name).unwrap();
    let (walk, wave) = (clip(&model, "walk"), clip(&model, "wave"));
    let durations: Vec<f32> = model.scene.clips.iter().map(|c| c.duration).collect();
    let mut p = Playback { clip: Some(walk), time: 0.3, ..Default::default() };
    p.crossfade_to(wave, 0.5);

    // Start: all walk.
    inst.pose_layers(&model.scene, &p.frame_layers(&durations), RotationBlend::Slerp);
    let start = inst.local.clone();
    close(&start, &posed(&model, &mut inst, walk, 0.3), "fade start vs walk");

    // Halfway (0.25 s of playback): walk at 0.55, wave at 0.25, half each.
    p.advance(0.25, durations[wave]);
    p.advance_crossfade(0.25, durations[walk]);
    inst.pose_layers(&model.scene, &p.frame_layers(&durations), RotationBlend::Slerp);
    let half = inst.local.clone();
    let (a, b) = (posed(&model, &mut inst, walk, 0.55), posed(&model, &mut inst, wave, 0.25));
    // By hand: translations and scales average; the rotations' sum, walk's quaternion first
    // flipped into wave's hemisphere (the incoming clip is the first layer), normalized.
    let expected: Vec<Transform> = a
        .iter()
        .zip(&b)
        .map(|(x, y)| {
            let (qa, qb) = (Vec4::from(x.rotation), Vec4::from(y.rotation));
            let qa = if qa.dot(qb) < 0.0 { -qa } else { qa };
            Transform {
                translation: (x.translation + y.translation) * 0.5,
                rotation: Quat::from_vec4((qa * 0.5 + qb * 0.5).normalize()),
                scale: (x.scale + y.scale) * 0.5,
            }
        })
        .collect();
    close(&half, &expected, "fade halfway vs the blend by hand");
    let moved = a.iter().zip(&b).filter(|(x, y)| x.rotation.dot(y.rotation).abs() < 0.999).count();
    assert!(moved >= 3, "walk and wave differ in only {moved} joints: a weak test");

    // End: the fade is over and the pose is wave's.
    p.advance(0.3, durations[wave]);
    p.advance_crossfade(0.3, durations[walk]);
    assert!(p.crossfade.is_none());
    inst.pose_layers(&model.scene, &p.frame_layers(&durations), RotationBlend::Slerp);
    let end = inst.local.clone();
    close(&end, &posed(&model, &mut inst, wave, 0.55), "fade end vs wave");
}

fn export(args: &[&str]) -> String {
    let out = common::temp_dir("blend").join(format!("{}.obj", args.join("_").replace([':', '.'], "-")));
    let file = common::asset(CHARACTER_MODEL);
    let status = Command::new(common::sinew_bin())
        .args(["export", file.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .args(args)
        .status()
        .unwrap();
    assert!(status.success(), "sinew export {args:?}");
    // Without the header line, which names the arguments.
    std::fs::read_to_string(out).unwrap().lines().filter(|l| !l.starts_with('#')).collect::<Vec<_>>().join("\n")
}

#[test]
fn blend_on_the_command_line_weighs_the_clips() {
    let walk = export(&["--clip", "walk", "--time", "0.3"]);
    let wave = export(&["--clip", "wave", "--time", "0.3"]);
    assert!(walk != wave);
    assert!(export(&["--clip", "walk", "--time", "0.3", "--blend", "wave:0"]) == walk, "weight 0 leaves walk");
    assert!(export(&["--clip", "walk", "--time", "0.3", "--blend", "wave:1"]) == wave, "weight 1 is all wave");
    let half = export(&["--clip", "walk", "--time", "0.3", "--blend", "wave:0.5"]);
    assert!(half != walk && half != wave, "a half blend is neither clip");
    let bad = Command::new(common::sinew_bin())
        .args(["export", common::asset(CHARACTER_MODEL).to_str().unwrap(), "--out", "/tmp/x.obj", "--blend", "wave"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2), "--blend without a weight is a usage error");
}
