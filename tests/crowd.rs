//! Crowds on the software rasterizer: 1 000 Fox instances in one instanced draw per
//! primitive, every instance where its placement puts it, and instance k's pixels equal to
//! a single, plainly drawn Fox posed by the reference path at k's clip time.

mod common;

use std::process::Command;

use sinew::anim::sample::RotationBlend;
use sinew::camera::Camera;
use sinew::crowd::{self, Crowd};
use sinew::headless::render_items;
use sinew::items::{ModelOptions, push_model};
use sinew::model::Model;
use sinew::render::{FrameItems, OFFSCREEN_FORMAT, Renderer, SkinningMode};

/// Fox's Walk clip.
const WALK: usize = 1;

use common::{background, is_background};

fn fox() -> Option<Model> {
    let path = common::sample("Fox.glb")?;
    Some(Model::load(&path).expect("Fox.glb imports"))
}

fn primitives(model: &Model, crowd: &Crowd) -> u32 {
    let s = &model.scene;
    s.meshes[s.nodes[crowd.mesh_node].mesh.unwrap()].primitives.iter().filter(|p| !p.indices.is_empty()).count() as u32
}

#[test]
fn thousand_foxes_in_one_instanced_draw_per_primitive_all_visible() {
    let Some(gpu) = common::gpu() else { return };
    let Some(model) = fox() else { return };
    let mut pose = model.instance();
    let mut renderer = Renderer::new(&gpu, OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, &model.scene, &model.bounds);
    pose.pose_at(&model.scene, Some(WALK), 0.0, RotationBlend::Slerp);
    let gap = crowd::spacing(&model.bounds);
    let mut c = Crowd::new(&model.scene, WALK, 1000, gap, None).unwrap();
    c.step(0.25, 2, false);
    let mut items = FrameItems::default();
    c.push(&renderer, &mut items, &model.scene, pose.globals[c.mesh_node], None);
    assert_eq!(items.items.len() as u32, primitives(&model, &c));

    // From straight above, so every instance has its own patch of screen.
    let (w, h) = (720, 720);
    let bounds = crowd::grid_bounds(&model.bounds, c.len(), gap);
    let camera = Camera::framing(&bounds, 1.0, 0.0, 89.0);
    let img = render_items(&gpu, &mut renderer, &camera, &items, SkinningMode::Lbs, (w, h));
    assert_eq!(renderer.draw_calls(), primitives(&model, &c), "one instanced draw per primitive");
    img.save(std::env::temp_dir().join("sinew-crowd-1000.png")).unwrap();

    let bg = background();
    let covered = img.pixels().filter(|p| !is_background(p, bg)).count();
    assert!(covered > (w * h) as usize / 40, "the frame is nearly blank: {covered} pixels");
    // Each instance's body lands where its placement puts it.
    let vp = camera.view_projection(1.0);
    let centre = model.bounds.center();
    let missing: Vec<usize> = (0..c.len())
        .filter(|&i| {
            let p = vp.project_point3(centre + crowd::grid_offset(i, c.len(), gap));
            let (x, y) = (((p.x + 1.0) * 0.5 * w as f32) as i32, ((1.0 - p.y) * 0.5 * h as f32) as i32);
            !(-3..=3).any(|dy| {
                (-3..=3).any(|dx| {
                    let (px, py) = ((x + dx).clamp(0, w as i32 - 1), (y + dy).clamp(0, h as i32 - 1));
                    !is_background(img.get_pixel(px as u32, py as u32), bg)
                })
            })
        })
        .collect();
    assert!(
        missing.is_empty(),
        "{} instances not drawn at their place, e.g. {:?}",
        missing.len(),
        &missing[..missing.len().min(10)]
    );
}

#[test]
fn instance_k_equals_a_single_fox_at_k_time() {
    let Some(gpu) = common::gpu() else { return };
    let Some(model) = fox() else { return };
    let mut pose = model.instance();
    let mut renderer = Renderer::new(&gpu, OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, &model.scene, &model.bounds);
    pose.pose_at(&model.scene, Some(WALK), 0.0, RotationBlend::Slerp);
    let transform = pose.globals[crowd::skinned_node(&model.scene).unwrap().0];
    let gap = crowd::spacing(&model.bounds);
    let mut c = Crowd::new(&model.scene, WALK, 1000, gap, None).unwrap();
    let (w, h) = (320, 240);
    let bg = background();
    for mode in [SkinningMode::Lbs, SkinningMode::Dqs] {
        c.step(0.4, 2, mode == SkinningMode::Dqs);
        for k in [0, 1, 637, 999] {
            // The crowd's one instanced item, drawing only instance k (instance index k).
            let mut crowd_items = FrameItems::default();
            c.push(&renderer, &mut crowd_items, &model.scene, transform, None);
            for item in &mut crowd_items.items {
                let inst = item.instances.as_mut().unwrap();
                (inst.first, inst.count) = (k as u32, 1);
            }
            // A single Fox the plain way: the reference sampler at k's time, placed at k's cell.
            let time = c.sampler.time(k);
            pose.pose_at(&model.scene, Some(WALK), time, RotationBlend::Slerp);
            let mut single = FrameItems::default();
            push_model(&renderer, &mut single, &model.scene, &pose, &ModelOptions::default());
            let at = glam::Mat4::from_translation(crowd::grid_offset(k, c.len(), gap));
            for item in &mut single.items {
                assert!(item.instances.is_none());
                item.transform = at * item.transform;
            }
            let mut b = model.bounds;
            let shift = crowd::grid_offset(k, c.len(), gap);
            (b.min, b.max) = (b.min + shift, b.max + shift);
            let camera = Camera::framing(&b, w as f32 / h as f32, 30.0, 15.0);
            let a = render_items(&gpu, &mut renderer, &camera, &crowd_items, mode, (w, h));
            let s = render_items(&gpu, &mut renderer, &camera, &single, mode, (w, h));
            let covered = a.pixels().filter(|p| !is_background(p, bg)).count();
            assert!(covered > 3000, "{mode:?} instance {k}: nearly blank ({covered} pixels)");
            // Both paths round differently in f32 (about 1e-6 of the model size): a few edge
            // pixels may flip, a different pose or place moves thousands.
            let differ = common::visibly_different(&a, &s);
            eprintln!("{mode:?} instance {k} (t = {time:.3}): {differ} of {covered} pixels differ");
            if differ > 20 {
                a.save(std::env::temp_dir().join(format!("sinew-crowd-{k}-instanced.png"))).unwrap();
                s.save(std::env::temp_dir().join(format!("sinew-crowd-{k}-single.png"))).unwrap();
            }
            assert!(differ <= 20, "{mode:?} instance {k} (t = {time}): {differ} of {covered} pixels differ");
        }
    }
}

#[test]
fn bench_crowd_reports_cpu_and_frame_times() {
    if common::gpu().is_none() {
        return;
    }
    let Some(path) = common::sample("Fox.glb") else { return };
    let out = Command::new(common::sinew_bin())
        .args(["bench", "crowd", "--model"])
        .arg(&path)
        .args(["--instances", "12", "--threads", "2", "--blend", "--frames", "5", "--render-frames", "1"])
        .args(["--size", "64x48", "--json"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in ["cpu_ms_median", "frame_ms_median", "blend_cpu_ms_median", "separate_draw_ms_median"] {
        assert!(j[key].as_f64().is_some_and(|v| v > 0.0), "{key}: {}", j[key]);
    }
    assert_eq!(j["draw_calls"], 1);
    assert_eq!(j["separate_draw_calls"], 12);
    assert_eq!(j["blend_clip"], "Walk", "the clip after the first (Survey)");
    assert!(j["max_rel_error"].as_f64().unwrap() <= 1e-5);
}
