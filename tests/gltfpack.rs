//! Files as real pipelines ship them: gltfpack 1.3.0's output (`../shared/peers/run.sh
//! gltfpack`) of the shared samples, quantized (KHR_mesh_quantization, KHR_texture_transform)
//! and meshopt-compressed (`-cc`, EXT_meshopt_compression), poses like the originals at
//! several times of every clip and renders without visible difference. gltfpack reorders and
//! welds vertices, so posed vertices are compared as point sets.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use glam::Vec3;
use sinew::model::Model;

/// Runs gltfpack on `input`; None (with a note) off CI when node/npm or gltfpack cannot run.
fn gltfpack(input: &Path, out: &Path, args: &[&str]) -> Option<()> {
    let run = format!("{}/../shared/peers/run.sh", env!("CARGO_MANIFEST_DIR"));
    let mut cmd = Command::new("bash");
    cmd.args([run.as_str(), "gltfpack", "-i", input.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    cmd.args(args);
    let result = cmd.output();
    let ok = result.as_ref().is_ok_and(|o| o.status.success() && out.exists());
    if !ok {
        let why = match &result {
            Ok(o) => String::from_utf8_lossy(&o.stderr).into_owned(),
            Err(e) => e.to_string(),
        };
        assert!(!common::on_ci(), "CI is set but gltfpack (node, npm) could not run: {why}");
        eprintln!("note: gltfpack could not run ({why}); test skipped");
        return None;
    }
    Some(())
}

/// Posed world-space vertices of every drawn primitive (LBS, sinew's CPU reference).
fn posed_points(model: &Model, clip: usize, t: f32) -> Vec<Vec3> {
    let mut pose = model.instance();
    pose.pose_at(&model.scene, Some(clip), t, sinew::anim::sample::RotationBlend::Slerp);
    sinew::skin::posed_world(&model.scene, &pose.globals).into_iter().flat_map(|p| p.positions).collect()
}

/// The largest distance from a point of `a` to its nearest point of `b`.
fn farthest_nearest(a: &[Vec3], b: &[Vec3]) -> f32 {
    a.iter().map(|p| b.iter().map(|q| p.distance_squared(*q)).fold(f32::MAX, f32::min)).fold(0.0, f32::max).sqrt()
}

fn required_extensions(file: &Path) -> Vec<String> {
    let root = sinew::scene::ext::raw_json(&std::fs::read(file).unwrap()).unwrap();
    root["extensionsRequired"]
        .as_array()
        .map_or(Vec::new(), |a| a.iter().map(|e| e.as_str().unwrap().to_string()).collect())
}

#[test]
fn gltfpack_output_poses_and_renders_like_the_original() {
    let Some(samples) = common::samples() else { return };
    let gpu = common::gpu();
    let dir = common::temp_dir("gltfpack");
    for name in ["CesiumMan.glb", "Fox.glb"] {
        let source = samples.join("gltf").join(name);
        let original = Model::load(&source).unwrap();
        let diag = original.bounds.diagonal();
        // gltfpack's defaults resample clips at 30 Hz and keep 12 bits of rotation, which moves
        // CesiumMan's and Fox's vertices by up to 4e-3 of the diagonal between keys: that is
        // gltfpack's choice, not sinew's reading. With the keys kept (`-af 0`) and 16-bit
        // rotations what remains is the mesh quantization, held to 1e-3.
        let exact = ["-af", "0", "-ar", "16"];
        for (tag, args, tolerance, wanted) in [
            ("quantized", &exact[..], 1e-3, &["KHR_mesh_quantization"][..]),
            (
                "meshopt",
                &["-cc", "-af", "0", "-ar", "16"][..],
                1e-3,
                &["KHR_mesh_quantization", "EXT_meshopt_compression"][..],
            ),
            ("default", &[][..], 5e-3, &["KHR_mesh_quantization"][..]),
            ("default -cc", &["-cc"][..], 5e-3, &["KHR_mesh_quantization", "EXT_meshopt_compression"][..]),
        ] {
            let packed_path: PathBuf = dir.join(format!("{}-{name}", tag.replace(' ', "")));
            if gltfpack(&source, &packed_path, args).is_none() {
                return;
            }
            let required = required_extensions(&packed_path);
            for ext in wanted {
                assert!(
                    required.iter().any(|r| r == ext),
                    "{tag} {name}: gltfpack did not require {ext}: {required:?}"
                );
            }
            let packed = Model::load(&packed_path).unwrap_or_else(|e| panic!("{tag} {name}: {e}"));
            assert!(packed.scene.warnings.is_empty(), "{tag} {name}: warnings {:?}", packed.scene.warnings);
            let names = |m: &Model| m.scene.clips.iter().map(|c| c.name.clone()).collect::<Vec<_>>();
            assert_eq!(names(&packed), names(&original), "{tag} {name}: clips");
            let mut worst = 0.0f32;
            for c in 0..original.scene.clips.len() {
                let d = original.scene.clips[c].duration;
                for f in [0.0, 0.31, 0.62, 0.93] {
                    let t = d * f;
                    let (a, b) = (posed_points(&original, c, t), posed_points(&packed, c, t));
                    // Both ways: every original vertex has a packed one nearby and vice versa.
                    let e = farthest_nearest(&a, &b).max(farthest_nearest(&b, &a)) / diag;
                    worst = worst.max(e);
                    assert!(
                        e < tolerance,
                        "{tag} {name}: clip {c} t = {t:.3}: a vertex is {e:.2e} of the diagonal away"
                    );
                }
            }
            eprintln!("{tag} {name}: posed point sets agree within {worst:.2e} of the bounding-box diagonal");

            // The pictures: the same pose from the same camera (framed on the original).
            let Some(gpu) = gpu.as_ref() else { continue };
            let opts = sinew::headless::RenderOptions { width: 320, height: 320, ..Default::default() };
            let camera = opts.camera(&original);
            let bounds = original.bounds;
            let picture = |m: &Model| {
                let t = m.scene.clips[0].duration * 0.4;
                let mut pose = m.instance();
                pose.pose_at(&m.scene, Some(0), t, sinew::anim::sample::RotationBlend::Slerp);
                let mut r = sinew::render::Renderer::new(gpu, sinew::render::OFFSCREEN_FORMAT);
                r.set_scene(gpu, &m.scene, &bounds);
                sinew::headless::render_with_camera(gpu, &mut r, m, &pose, &opts, &camera)
            };
            let (a, b) = (picture(&original), picture(&packed));
            let differ = common::visibly_different(&a, &b);
            let share = differ as f64 / (320.0 * 320.0);
            eprintln!("{tag} {name}: {differ} of 102400 pixels differ visibly ({:.3}%)", share * 100.0);
            assert!(share < 0.003, "{tag} {name}: {:.2}% of the picture differs", share * 100.0);
        }
    }
}

#[test]
fn unsupported_required_extensions_are_refused_by_name() {
    let dir = common::temp_dir("basisu");
    let file = dir.join("basisu.gltf");
    let json = r#"{ "asset": { "version": "2.0" },
        "extensionsUsed": ["KHR_mesh_quantization", "KHR_texture_basisu"],
        "extensionsRequired": ["KHR_mesh_quantization", "KHR_texture_basisu"],
        "nodes": [ {} ], "scenes": [ { "nodes": [0] } ] }"#;
    std::fs::write(&file, json).unwrap();
    let err = Model::load(&file).err().expect("a file that requires Basis Universal textures is refused").to_string();
    // The message names the extension and where it is required, and says what sinew reads.
    for part in ["/extensionsRequired/1", "KHR_texture_basisu", "does not read", "EXT_meshopt_compression"] {
        assert!(err.contains(part), "the refusal does not say {part:?}: {err}");
    }
    // The same file requiring only what sinew reads loads.
    std::fs::write(&file, json.replace(", \"KHR_texture_basisu\"", "")).unwrap();
    Model::load(&file).unwrap_or_else(|e| panic!("a file requiring KHR_mesh_quantization alone: {e}"));
}
