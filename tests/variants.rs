//! Shader variants (render/variant.rs): a pipeline built for one draw's features must draw
//! exactly what the generic pipeline, which decides every feature at run time from the
//! uniforms, draws. Each case renders the same frame both ways and compares the pixels; a
//! variant that left out a texture, the mask, the shadow, the environment, the weight view or
//! the skinning mode its draw needs would differ there by far more than rounding.
//!
//! With the shadow on, the variants' vertex stage reads what the shadow pass skinned into the
//! skin cache (render/skin_cache.rs) while the generic pipelines skin every vertex themselves,
//! so the same comparison checks the cache: a wrong region, instance or vertex would move the
//! character.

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

/// A frame and what drew it: the variants built, the draws that read the skin cache, and
/// whether the adapter has the cache.
struct Drawn {
    image: image::RgbaImage,
    variants: usize,
    cached: (usize, bool),
}

/// The frame of `model` at `time` with `opts`, by variants or by the generic pipelines.
fn frame(gpu: &Gpu, model: &Model, time: f32, opts: &RenderOptions, variants: bool) -> Drawn {
    let mut renderer = Renderer::with_msaa(gpu, OFFSCREEN_FORMAT, 1);
    renderer.set_shader_variants(variants);
    renderer.set_scene(gpu, &model.scene, &model.bounds);
    headless::set_environment(gpu, &mut renderer, &opts.env).unwrap();
    let clip = (!model.scene.clips.is_empty()).then_some(0);
    let mut instance = Instance::new(&model.scene);
    instance.pose_at(&model.scene, clip, time, RotationBlend::Slerp);
    let image = headless::render_image(gpu, &mut renderer, model, &instance, opts);
    Drawn { image, variants: renderer.pipeline_variants(), cached: renderer.skin_cache_draws() }
}

/// Compares the two ways for one case; returns the pixels that are not background.
fn same_both_ways(gpu: &Gpu, name: &str, model: &Model, time: f32, opts: &RenderOptions) -> usize {
    let special = frame(gpu, model, time, opts, true);
    let generic = frame(gpu, model, time, opts, false);
    expect_cache(name, opts.shadows, special.cached);
    compare(name, [&special, &generic])
}

/// With the shadow on, the variants read the skin cache where the adapter has it (so the
/// comparison covers it); without, nothing does.
fn expect_cache(name: &str, shadow: bool, (cached, supported): (usize, bool)) {
    eprintln!("{name}: {cached} draw(s) read the skin cache (adapter has it: {supported})");
    match (shadow, supported) {
        (true, true) => assert!(cached > 0, "{name}: the shadow pass skinned nothing for the picture"),
        (true, false) if common::on_ci() => panic!("{name}: lavapipe lets a vertex stage write storage"),
        (false, _) => assert_eq!(cached, 0, "{name}: no shadow pass, yet a draw reads the cache"),
        _ => {}
    }
}

/// The pixels of the variants' frame against the generic one's; returns the drawn pixels.
fn compare(name: &str, [special, generic]: [&Drawn; 2]) -> usize {
    let (built, generic_built) = (special.variants, generic.variants);
    let (special, generic) = (&special.image, &generic.image);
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
            ("Blend, shadow", RenderOptions { skinning: SkinningMode::Blend, ..base.clone() }),
            // The shadow pass draws the first view: its draws read the cache, the second
            // view's (DQS) skin themselves.
            ("Split, shadow", RenderOptions { skinning: SkinningMode::Split, ..base.clone() }),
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
    // Meshes that use the second set of four influences get pipelines that read it
    // (EIGHT_INFLUENCES): the character with every other vertex's influences moved from set 0
    // to set 1. A variant that skipped set 1 would leave those vertices in the rest pose.
    let mut moved = Model::load(&common::asset("sinew.glb")).unwrap();
    let mut in_set_1 = 0;
    for p in moved.scene.meshes.iter_mut().flat_map(|m| m.primitives.iter_mut()) {
        for (v, (j, w)) in p.joints.iter_mut().zip(p.weights.iter_mut()).enumerate() {
            if v % 2 == 0 && w[4..].iter().all(|x| *x == 0.0) {
                j.rotate_right(4);
                w.rotate_right(4);
                in_set_1 += 1;
            }
        }
    }
    assert!(in_set_1 > 100, "only {in_set_1} vertices moved to the second set");
    same_both_ways(&gpu, "project character, influences in set 1", &moved, 0.4, &base);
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

/// A crowd's instanced draw reads each instance's own region of the skin cache: instances 3
/// to 7 of a 12-Fox crowd (so instance indices do not start at 0), each at its own clip time,
/// with the shadow, by variants (from the cache) and by the generic pipelines (skinning
/// every instance themselves).
#[test]
fn crowd_instances_read_their_own_skinned_vertices() {
    let Some(gpu) = common::gpu() else { return };
    let Some(path) = common::sample("Fox.glb") else {
        assert!(!common::on_ci(), "Fox.glb is missing from ../shared/samples");
        return;
    };
    let model = Model::load(&path).unwrap();
    let walk = 1;
    let gap = sinew::crowd::spacing(&model.bounds);
    let mut crowd = sinew::crowd::Crowd::new(&model.scene, walk, 12, gap, None).unwrap();
    crowd.step(0.4, 2, false);
    let mut pose = model.instance();
    pose.pose_at(&model.scene, Some(walk), 0.0, RotationBlend::Slerp);
    let transform = pose.globals[sinew::crowd::skinned_node(&model.scene).unwrap().0];
    let bounds = sinew::crowd::grid_bounds(&model.bounds, 12, gap);
    let camera = sinew::camera::Camera::framing(&bounds, 4.0 / 3.0, 30.0, 25.0);
    let drawn: Vec<Drawn> = [true, false]
        .into_iter()
        .map(|variants| {
            let mut renderer = Renderer::with_msaa(&gpu, OFFSCREEN_FORMAT, 1);
            renderer.set_shader_variants(variants);
            renderer.set_scene(&gpu, &model.scene, &model.bounds);
            let mut items = sinew::render::FrameItems::default();
            crowd.push(&renderer, &mut items, &model.scene, transform, None);
            for item in &mut items.items {
                let inst = item.instances.as_mut().expect("one instanced item per primitive");
                (inst.first, inst.count) = (3, 5);
            }
            (items.shadows, items.shadow_focus) = (true, Some(bounds));
            let image = headless::render_items(&gpu, &mut renderer, &camera, &items, SkinningMode::Lbs, (320, 240));
            Drawn { image, variants: renderer.pipeline_variants(), cached: renderer.skin_cache_draws() }
        })
        .collect();
    expect_cache("Fox crowd, instances 3..8", true, drawn[0].cached);
    compare("Fox crowd, instances 3..8", [&drawn[0], &drawn[1]]);
}
