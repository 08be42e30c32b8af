//! Weight-blended skinning (LBS and DQS results mixed by a global factor, or per vertex by a
//! `_DQS_BLEND` map): 0 is exactly LBS and 1 exactly DQS, on the GPU's compute check and
//! through the renderer, and in between it is the CPU reference's mix, different from both.

mod common;

use sinew::anim::sample::RotationBlend;
use sinew::headless::RenderOptions;
use sinew::instance::Instance;
use sinew::model::Model;
use sinew::render::skin_check::{blend_skin_on_gpu, skin_on_gpu};
use sinew::skin::Skinning;
use sinew::view::SkinningMode;

/// The candy-wrapper limb at 150° of twist, where LBS and DQS differ most.
fn twisted() -> (Model, Instance) {
    let m = Model::load(&common::asset(sinew::assets::TWIST_MODEL)).unwrap();
    let mut pose = m.instance();
    pose.pose_at(&m.scene, Some(0), 1.5 * 2.0 / 1.8, RotationBlend::Slerp);
    (m, pose)
}

#[test]
fn blend_factor_0_and_1_are_exactly_lbs_and_dqs_on_the_gpu() {
    let Some(gpu) = common::gpu() else { return };
    let (m, pose) = twisted();
    let node = m.scene.mesh_nodes().next().unwrap();
    let prim = &m.scene.meshes[0].primitives[0];
    let mut palette = Vec::new();
    sinew::anim::pose::joint_palette(&m.scene, 0, node, &pose.globals, &mut palette);
    let (lbs, dqs) =
        (skin_on_gpu(&gpu, prim, &palette, Skinning::Lbs), skin_on_gpu(&gpu, prim, &palette, Skinning::Dqs));
    assert!(blend_skin_on_gpu(&gpu, prim, &palette, 0.0) == lbs, "blend 0 is not LBS bit for bit");
    assert!(blend_skin_on_gpu(&gpu, prim, &palette, 1.0) == dqs, "blend 1 is not DQS bit for bit");
    let half = blend_skin_on_gpu(&gpu, prim, &palette, 0.5);
    let (mut cp, mut cn) = (Vec::new(), Vec::new());
    sinew::skin::blend(prim, &palette, 0.5, &mut cp, &mut cn);
    let diag = m.bounds.diagonal();
    let worst =
        |a: &[glam::Vec3], b: &[glam::Vec3]| a.iter().zip(b).map(|(x, y)| (*x - *y).length()).fold(0.0f32, f32::max);
    let (dp, dn) = (worst(&half.0, &cp) / diag, worst(&half.1, &cn));
    let (from_lbs, from_dqs) = (worst(&half.0, &lbs.0) / diag, worst(&half.0, &dqs.0) / diag);
    eprintln!("blend 0.5: GPU vs CPU {dp:.2e} (normals {dn:.2e}); {from_lbs:.3} from LBS, {from_dqs:.3} from DQS");
    assert!(dp < 1e-5 && dn < 1e-4, "GPU blend differs from the CPU reference");
    assert!(from_lbs > 0.01 && from_dqs > 0.01, "a half blend is neither LBS nor DQS");
}

#[test]
fn the_renderer_blends_between_the_lbs_and_dqs_pictures() {
    let Some(gpu) = common::gpu() else { return };
    let (m, pose) = twisted();
    let mut renderer = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, &m.scene, &m.bounds);
    let mut render = |skinning, dqs_blend| {
        let opts = RenderOptions { width: 200, height: 300, skinning, dqs_blend, ..Default::default() };
        sinew::headless::render_image(&gpu, &mut renderer, &m, &pose, &opts)
    };
    let (lbs, dqs) = (render(SkinningMode::Lbs, 0.5), render(SkinningMode::Dqs, 0.5));
    let (b0, b1, half) =
        (render(SkinningMode::Blend, 0.0), render(SkinningMode::Blend, 1.0), render(SkinningMode::Blend, 0.5));
    let differ =
        |a: &image::RgbaImage, b: &image::RgbaImage| a.pixels().zip(b.pixels()).filter(|(p, q)| p != q).count();
    assert_eq!(differ(&b0, &lbs), 0, "Blend at 0 is not the LBS picture");
    assert_eq!(differ(&b1, &dqs), 0, "Blend at 1 is not the DQS picture");
    let (hl, hd) = (differ(&half, &lbs), differ(&half, &dqs));
    eprintln!("Blend 0.5 differs from LBS in {hl} px, from DQS in {hd} px");
    assert!(hl > 200 && hd > 200, "a half blend shows one of the two");
}

/// The DQS share the map test gives a rest-pose vertex of the twist limb: 0 (LBS) on the −x
/// side, 1 (DQS) on the +x side, a ramp in between.
fn share_of(p: glam::Vec3) -> f32 {
    (0.5 + p.x * 3.0).clamp(0.0, 1.0)
}

/// The twist limb with a `_DQS_BLEND` map of [`share_of`], at 150° of twist.
fn twisted_with_map() -> (Model, Instance) {
    let bytes = sinew::assets::twist_with_dqs_map(&share_of);
    let m = Model::from_scene(sinew::scene::import_slice(&bytes, "map.glb", None).unwrap());
    let mut pose = m.instance();
    pose.pose_at(&m.scene, Some(0), 1.5 * 2.0 / 1.8, RotationBlend::Slerp);
    (m, pose)
}

#[test]
fn a_per_vertex_dqs_blend_map_picks_lbs_dqs_or_their_mix_vertex_by_vertex() {
    let (m, pose) = twisted_with_map();
    assert!(m.scene.warnings.is_empty(), "{:?}", m.scene.warnings);
    let prim = &m.scene.meshes[0].primitives[0];
    let want: Vec<f32> = prim.positions.iter().map(|p| share_of(*p)).collect();
    assert_eq!(prim.dqs_blend, want, "the imported map is the generated one");
    let (zeros, ones) = (want.iter().filter(|t| **t == 0.0).count(), want.iter().filter(|t| **t == 1.0).count());
    assert!(zeros > 300 && ones > 300 && zeros + ones < want.len(), "the map needs 0s, 1s and a ramp");

    // The CPU reference against LBS and DQS computed apart and mixed here by hand.
    let node = m.scene.mesh_nodes().next().unwrap();
    let palette = pose.palette_of(&m.scene, node).unwrap();
    let (mut lp, mut ln, mut dp, mut dn, mut bp, mut bn) = Default::default();
    sinew::skin::lbs(prim, palette, &mut lp, &mut ln);
    let mut joints = Vec::new();
    sinew::skin::joint_dqs(palette, &mut joints);
    sinew::skin::dqs(prim, &joints, &mut dp, &mut dn);
    sinew::skin::blend_per_vertex(prim, palette, &prim.dqs_blend, &mut bp, &mut bn);
    let diag = m.bounds.diagonal();
    for (v, &t) in want.iter().enumerate() {
        let (lp, dp): (&[glam::Vec3], &[glam::Vec3]) = (&lp, &dp);
        let expect = lp[v] + (dp[v] - lp[v]) * t;
        if t == 0.0 {
            assert_eq!(bp[v], lp[v], "vertex {v}: share 0 is LBS exactly");
        } else if t == 1.0 {
            assert_eq!(bp[v], dp[v], "vertex {v}: share 1 is DQS exactly");
        }
        assert!((bp[v] - expect).length() < 1e-6 * diag, "vertex {v} (share {t}): {} vs {expect}", bp[v]);
    }
    // The twist makes the two sides differ: LBS pinches, DQS keeps the radius.
    let apart = lp.iter().zip(&dp).map(|(a, b)| (*a - *b).length()).fold(0.0f32, f32::max) / diag;
    assert!(apart > 0.02, "LBS and DQS are too close here to test ({apart:.3})");

    // The GPU's compute check reads the map as the vertex shader does.
    let Some(gpu) = common::gpu() else { return };
    let (gp, gn) = sinew::render::skin_check::blend_map_skin_on_gpu(&gpu, prim, palette);
    let worst =
        |a: &[glam::Vec3], b: &[glam::Vec3]| a.iter().zip(b).map(|(x, y)| (*x - *y).length()).fold(0.0, f32::max);
    let (ep, en) = (worst(&gp, &bp) / diag, worst(&gn, &bn));
    eprintln!("_DQS_BLEND map: GPU vs CPU {ep:.2e} of the diagonal (normals {en:.2e}); LBS and DQS {apart:.3} apart");
    assert!(ep < 1e-5 && en < 1e-4, "GPU blend map differs from the CPU reference");
}

#[test]
fn the_renderer_uses_the_map_in_blend_mode_and_the_slider_when_told_to_ignore_it() {
    let Some(gpu) = common::gpu() else { return };
    let (m, pose) = twisted_with_map();
    let mut renderer = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, &m.scene, &m.bounds);
    let opts = RenderOptions { width: 240, height: 320, show_grid: false, yaw_deg: 0.0, ..Default::default() };
    let mut render = |o: RenderOptions| sinew::headless::render_image(&gpu, &mut renderer, &m, &pose, &o);
    let mapped = render(RenderOptions { skinning: SkinningMode::Blend, dqs_blend: 0.0, ..opts.clone() });
    let ignored =
        render(RenderOptions { skinning: SkinningMode::Blend, dqs_blend: 0.0, ignore_dqs_maps: true, ..opts.clone() });
    let lbs = render(RenderOptions { skinning: SkinningMode::Lbs, ..opts.clone() });
    let dqs = render(RenderOptions { skinning: SkinningMode::Dqs, ..opts.clone() });
    for (name, img) in [("map", &mapped), ("lbs", &lbs), ("dqs", &dqs)] {
        img.save(std::env::temp_dir().join(format!("sinew-dqs-{name}.png"))).unwrap();
    }
    let differ =
        |a: &image::RgbaImage, b: &image::RgbaImage| a.pixels().zip(b.pixels()).filter(|(p, q)| p != q).count();
    assert_eq!(differ(&ignored, &lbs), 0, "ignoring the map, Blend at 0 is the LBS picture");
    let (from_lbs, from_dqs) = (differ(&mapped, &lbs), differ(&mapped, &dqs));
    eprintln!("Blend with the _DQS_BLEND map differs from LBS in {from_lbs} px, from DQS in {from_dqs} px");
    assert!(from_lbs > 200 && from_dqs > 200, "with the map the picture is neither all LBS nor all DQS");

    // Through the vertex shader it is the CPU reference: the CPU-blended mesh drawn static.
    let node = m.scene.mesh_nodes().next().unwrap();
    let prim = &m.scene.meshes[0].primitives[0];
    let (mut bp, mut bn) = (Vec::new(), Vec::new());
    sinew::skin::blend_per_vertex(prim, pose.palette_of(&m.scene, node).unwrap(), &prim.dqs_blend, &mut bp, &mut bn);
    let mut scene = m.scene.clone();
    let world = pose.globals[node];
    let p = &mut scene.meshes[0].primitives[0];
    p.positions = bp.iter().map(|v| world.transform_point3(*v)).collect();
    p.normals = bn.iter().map(|n| world.transform_vector3(*n).normalize()).collect();
    (p.joints, p.weights, p.dqs_blend) = Default::default();
    scene.nodes[node].skin = None;
    scene.clips.clear();
    let mut reference = Model::from_scene(scene);
    reference.bounds = m.bounds;
    let mut reference_pose = reference.instance();
    reference_pose.globals[node] = glam::Mat4::IDENTITY;
    let mut r = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
    r.set_scene(&gpu, &reference.scene, &reference.bounds);
    let cpu = sinew::headless::render_image(&gpu, &mut r, &reference, &reference_pose, &opts);
    let close = common::visibly_different;
    let off = close(&mapped, &cpu);
    eprintln!("the mapped draw differs from the CPU-blended mesh in {off} px");
    assert!(off < 30, "the GPU's blend map differs from the CPU reference on screen ({off} px)");
}

#[test]
fn a_dqs_blend_map_outside_0_to_1_is_refused_by_name() {
    let bytes = sinew::assets::twist_with_dqs_map(&|p: glam::Vec3| if p.y > 1.9 { 1.5 } else { 0.0 });
    let err = sinew::scene::import_slice(&bytes, "bad.glb", None).expect_err("a share of 1.5 is refused").to_string();
    assert!(err.contains("_DQS_BLEND") && err.contains("1.5"), "{err}");
}
