//! Weight-blended skinning (LBS and DQS results mixed by a global factor): 0 is exactly LBS and
//! 1 exactly DQS, on the GPU's compute check and through the renderer, and in between it is the
//! CPU reference's mix, different from both.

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
