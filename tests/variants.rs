//! Shader variants (render/variant.rs): a pipeline built for one draw's features must draw
//! exactly what the generic pipeline, which decides every feature at run time from the
//! uniforms, draws. Each case renders the same frame both ways and compares the pixels; a
//! variant that left out a texture, the mask, the shadow, the environment, the weight view or
//! the skinning mode its draw needs would differ there by far more than rounding.

mod common;

use std::sync::Arc;

use sinew::anim::sample::RotationBlend;
use sinew::headless::{self, Ghosts, RenderOptions};
use sinew::instance::Instance;
use sinew::model::Model;
use sinew::render::{Gpu, OFFSCREEN_FORMAT, Renderer};
use sinew::view::SkinningMode;

/// Rounding may move a channel by one step where the folded code orders a sum differently.
const TOLERANCE: i32 = 1;

/// The frame of `model` at `time` with `opts`, by variants or by the generic pipelines; and
/// how many variants the renderer built.
fn frame(gpu: &Gpu, model: &Model, time: f32, opts: &RenderOptions, variants: bool) -> (image::RgbaImage, usize) {
    let mut renderer = Renderer::with_msaa(gpu, OFFSCREEN_FORMAT, 1);
    renderer.set_shader_variants(variants);
    renderer.set_scene(gpu, &model.scene, &model.bounds);
    headless::set_environment(gpu, &mut renderer, &opts.env).unwrap();
    let clip = (!model.scene.clips.is_empty()).then_some(0);
    let mut instance = Instance::new(&model.scene);
    instance.pose_at(&model.scene, clip, time, RotationBlend::Slerp);
    let img = headless::render_image(gpu, &mut renderer, model, &instance, opts);
    (img, renderer.pipeline_variants())
}

/// Compares the two ways for one case; returns the pixels that are not background.
fn same_both_ways(gpu: &Gpu, name: &str, model: &Model, time: f32, opts: &RenderOptions) -> usize {
    let (special, built) = frame(gpu, model, time, opts, true);
    let (generic, generic_built) = frame(gpu, model, time, opts, false);
    let mut worst = (0, 0, 0);
    let mut off = 0;
    for (x, y, p) in special.enumerate_pixels() {
        let q = generic.get_pixel(x, y);
        let d = (0..4).map(|k| (p.0[k] as i32 - q.0[k] as i32).abs()).max().unwrap();
        if d > TOLERANCE {
            off += 1;
        }
        if d > worst.0 {
            worst = (d, x, y);
        }
    }
    let bg = common::background();
    let drawn = generic.pixels().filter(|p| !common::is_background(p, bg)).count();
    eprintln!(
        "{name}: {built} variant(s) vs {generic_built} generic; {off} of {drawn} drawn pixels differ by more \
         than {TOLERANCE}/255 (worst {} at {}, {})",
        worst.0, worst.1, worst.2
    );
    assert_eq!(
        off, 0,
        "{name}: the variants draw {off} pixels differently (worst {} at {}, {})",
        worst.0, worst.1, worst.2
    );
    assert!(drawn > 500, "{name}: only {drawn} pixels drawn, the case shows nothing");
    drawn
}

#[test]
fn every_variant_draws_what_the_generic_pipeline_draws() {
    let Some(gpu) = common::gpu() else { return };
    let studio = Arc::new(sinew::env::studio::studio(128, 64).unwrap());
    let env = sinew::env::EnvOptions { environment: Some(studio), ..Default::default() };
    let base = RenderOptions { width: 240, height: 180, msaa: Some(1), ..RenderOptions::default() };
    let mut models = vec![("project character", Model::load(&common::asset("sinew.glb")).unwrap())];
    for name in ["CesiumMan.glb", "Fox.glb", "MorphStressTest.gltf"] {
        match common::sample(name) {
            Some(p) => models.push((name, Model::load(&p).unwrap())),
            None if common::on_ci() => panic!("{name} is missing from ../shared/samples"),
            None => {}
        }
    }
    for (name, model) in &models {
        let cases: Vec<(&str, RenderOptions)> = vec![
            ("LBS, shadow, no environment", base.clone()),
            (
                "DQS, studio environment, shadow",
                RenderOptions { skinning: SkinningMode::Dqs, env: env.clone(), ..base.clone() },
            ),
            ("Blend, no shadow", RenderOptions { skinning: SkinningMode::Blend, shadows: false, ..base.clone() }),
            (
                "Split, environment, no shadow",
                RenderOptions { skinning: SkinningMode::Split, shadows: false, env: env.clone(), ..base.clone() },
            ),
            ("weights of joint 1", RenderOptions { weight_joint: Some((0, 1)), ..base.clone() }),
            ("clay", RenderOptions { look: sinew::render::Look { clay: true, ..Default::default() }, ..base.clone() }),
        ];
        for (case, opts) in cases {
            same_both_ways(&gpu, &format!("{name}, {case}"), model, 0.4, &opts);
        }
    }
    // Ghosts: translucent draws skinned by the ghost-skin pass (vs_ghost with fs_main).
    let (_, model) = &models[0];
    let ghost = |t: f32| {
        let mut i = Instance::new(&model.scene);
        i.pose_at(&model.scene, Some(0), t, RotationBlend::Slerp);
        i
    };
    let ghosts = Ghosts(vec![(ghost(0.1), [0.2, 0.4, 1.0, 0.4]), (ghost(0.7), [1.0, 0.4, 0.2, 0.4])]);
    same_both_ways(&gpu, "project character, 2 ghosts", model, 0.4, &RenderOptions { ghosts, ..base.clone() });
}
