//! Metaballs end to end through the CLI: exported meshes are watertight and consistently
//! oriented for many seeded fields, the CPU and GPU paths agree, pictures are not blank and
//! show what the arguments ask for, and `bench metaballs` reproduces three.js's triangle
//! counts on the peers' benchmark scene.

mod common;

use std::path::Path;
use std::process::Command;

use sinew::mc::topology::{self, Topology};
use sinew::mc::{Mesh, MeshVertex};

fn sinew(args: &[&str]) -> std::process::Output {
    Command::new(common::sinew_bin()).args(args).output().expect("run sinew")
}

fn ok(args: &[&str]) -> String {
    let out = sinew(args);
    assert!(out.status.success(), "sinew {args:?} failed: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Reads what `sinew metaballs --export x.obj` writes: v, vn, and f a//a b//b c//c lines.
fn read_obj(path: &Path) -> Mesh {
    let text = std::fs::read_to_string(path).unwrap();
    let (mut pos, mut nor, mut indices) = (Vec::new(), Vec::new(), Vec::new());
    for line in text.lines() {
        let mut it = line.split_whitespace();
        match it.next() {
            Some("v") => pos.push([0; 3].map(|_| it.next().unwrap().parse::<f32>().unwrap())),
            Some("vn") => nor.push([0; 3].map(|_| it.next().unwrap().parse::<f32>().unwrap())),
            Some("f") => {
                for c in it {
                    indices.push(c.split("//").next().unwrap().parse::<u32>().unwrap() - 1);
                }
            }
            _ => {}
        }
    }
    assert_eq!(pos.len(), nor.len());
    let vertices = pos.into_iter().zip(nor).map(|(position, normal)| MeshVertex { position, normal }).collect();
    Mesh { vertices, indices }
}

fn topology_of(mesh: &Mesh, res: usize) -> Topology {
    let step = 2.0 / (res - 1) as f32;
    topology::check(mesh, topology::DEGENERATE_AREA * step * step)
}

#[test]
fn seeded_fields_export_watertight_meshes_and_both_paths_agree() {
    let dir = common::temp_dir("mc-export");
    let gpu = common::gpu().is_some();
    let mut checked = 0;
    for (kernel, csg) in
        [("gauss", "none"), ("wyvill", "subtract-torus"), ("three", "none"), ("gauss", "intersect-sphere")]
    {
        for (res, blobs, seed) in [(20, 5, 1), (37, 17, 2), (64, 40, 3)] {
            let args = |path: &str| {
                vec![
                    "metaballs".to_string(),
                    "--res".into(),
                    res.to_string(),
                    "--blobs".into(),
                    blobs.to_string(),
                    "--seed".into(),
                    seed.to_string(),
                    "--time".into(),
                    format!("{}", seed as f32 * 2.3),
                    "--kernel".into(),
                    kernel.into(),
                    "--csg".into(),
                    csg.into(),
                    "--export".into(),
                    path.into(),
                ]
            };
            let cpu_path = dir.join(format!("{kernel}-{csg}-{res}-cpu.obj"));
            let a = args(cpu_path.to_str().unwrap());
            ok(&a.iter().map(String::as_str).collect::<Vec<_>>());
            let cpu = read_obj(&cpu_path);
            let t = topology_of(&cpu, res);
            let what = format!("{kernel} csg {csg} res {res} blobs {blobs} seed {seed}");
            assert!(t.triangles > 50, "{what}: {t:?}");
            assert!(t.watertight(), "{what}: not closed or misoriented: {t:?}");
            assert_eq!(t.degenerate, 0, "{what}: {t:?}");
            // Closed orientable surfaces: χ = 2 − 2g per component, so even and ≤ 2·components.
            assert!(t.euler % 2 == 0 && t.euler <= 2 * t.components as i64, "{what}: {t:?}");
            // Deterministic: the same arguments give the same bytes.
            let again = dir.join(format!("{kernel}-{csg}-{res}-again.obj"));
            ok(&args(again.to_str().unwrap()).iter().map(String::as_str).collect::<Vec<_>>());
            assert_eq!(std::fs::read(&cpu_path).unwrap(), std::fs::read(&again).unwrap(), "{what}: not deterministic");
            if gpu {
                let gpu_path = dir.join(format!("{kernel}-{csg}-{res}-gpu.obj"));
                let mut g = args(gpu_path.to_str().unwrap());
                g.push("--gpu".into());
                ok(&g.iter().map(String::as_str).collect::<Vec<_>>());
                let gm = read_obj(&gpu_path);
                let gt = topology_of(&gm, res);
                assert!(gt.watertight() && gt.degenerate == 0, "{what} (GPU): {gt:?}");
                assert_eq!(
                    (gt.triangles, gt.vertices, gt.euler),
                    (t.triangles, t.vertices, t.euler),
                    "{what}: CPU vs GPU"
                );
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 12);
}

/// Share of pixels in `img` whose colour is the metaballs' clay (red well above blue).
fn clay(img: &image::RgbaImage) -> f32 {
    let n = img.pixels().filter(|p| p.0[0] as i32 > p.0[2] as i32 + 50 && p.0[1] as i32 > p.0[2] as i32).count();
    n as f32 / (img.width() * img.height()) as f32
}

#[test]
fn a_metaballs_picture_shows_the_blobs_and_changes_with_the_arguments() {
    if common::gpu().is_none() {
        return;
    }
    let dir = common::temp_dir("mc-png");
    let shot = |name: &str, extra: &[&str]| {
        let p = dir.join(name);
        let mut args = vec!["metaballs", "--size", "320x240", "--out", p.to_str().unwrap()];
        args.extend_from_slice(extra);
        ok(&args);
        image::open(&p).unwrap().to_rgba8()
    };
    let plain = shot("plain.png", &[]);
    assert_eq!(plain.dimensions(), (320, 240));
    // The blobs fill a good part of the middle of the picture and none of its corners.
    let share = clay(&plain);
    assert!(share > 0.05, "only {:.1}% clay-coloured pixels", share * 100.0);
    for (x, y) in [(2, 2), (317, 2)] {
        let p = plain.get_pixel(x, y).0;
        assert!(p[0] as i32 <= p[2] as i32 + 50, "corner ({x}, {y}) is clay: {p:?}");
    }
    // One blob is smaller than twelve; a torus cut out of them removes surface; each changes
    // only that argument.
    let one = shot("one.png", &["--blobs", "1"]);
    assert!(clay(&one) < share * 0.6, "1 blob {:.3} vs 12 blobs {share:.3}", clay(&one));
    let cut = shot("cut.png", &["--csg", "intersect-sphere"]);
    let differ = plain.pixels().zip(cut.pixels()).filter(|(a, b)| a != b).count();
    assert!(differ > 500, "intersect-sphere changed only {differ} pixels");
    assert!(clay(&cut) < share, "intersecting with a sphere cannot add surface");
    // Later in time the blobs have moved.
    let later = shot("later.png", &["--time", "4"]);
    assert!(plain.pixels().zip(later.pixels()).filter(|(a, b)| a != b).count() > 500);
    // Flat shading keeps the silhouette and changes the shading inside it; wireframe lets the
    // background show between the lines.
    let flat = shot("flat.png", &["--flat"]);
    let silhouette =
        |img: &image::RgbaImage| img.pixels().filter(|p| p.0[0] as i32 > p.0[2] as i32 + 50).count() as f32;
    let (s0, s1) = (silhouette(&plain), silhouette(&flat));
    assert!((s1 / s0 - 1.0).abs() < 0.02, "flat shading changed the silhouette: {s0} → {s1}");
    let shaded = plain.pixels().zip(flat.pixels()).filter(|(a, b)| a != b).count();
    assert!(shaded > 1000, "flat shading changed only {shaded} pixels");
    // (On a coarse grid, where the lines are far enough apart at this size.)
    let coarse = shot("coarse.png", &["--res", "16"]);
    let wire = shot("wire.png", &["--res", "16", "--wireframe"]);
    assert!(clay(&wire) < clay(&coarse) * 0.8, "wireframe {:.3} vs filled {:.3}", clay(&wire), clay(&coarse));
}

#[test]
fn bench_metaballs_reproduces_three_js_triangle_counts_on_the_benchmark_scene() {
    let Some(samples) = common::samples() else { return };
    let results = samples.join("../peers/results/mc.json");
    assert!(results.is_file(), "{} is missing", results.display());
    let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&results).unwrap()).unwrap();
    let configs = json["results"].as_array().expect("results");
    assert!(configs.len() >= 9);
    for c in configs {
        let (res, blobs) = (c["res"].as_u64().unwrap(), c["blobs"].as_u64().unwrap());
        let three = c["triangles_t0"].as_u64().unwrap();
        let out = sinew(&[
            "bench",
            "metaballs",
            "--res",
            &res.to_string(),
            "--blobs",
            &blobs.to_string(),
            "--frames",
            "2",
            "--json",
        ]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        for key in ["ms_median", "ms_field_median", "ms_polygonize_median", "triangles_t0"] {
            assert!(r.get(key).is_some(), "bench JSON lacks {key}");
        }
        assert_eq!(r["triangles_t0"].as_u64().unwrap(), three, "res {res} blobs {blobs}: triangles at t=0");
        // The vertex sum over the soup agrees to float precision (f32 positions vs three's f64).
        let (ours, theirs) = (r["position_sum_t0"].as_f64().unwrap(), c["position_sum_t0"].as_f64().unwrap());
        assert!((ours - theirs).abs() < 1e-5 * three as f64 * 3.0, "res {res} blobs {blobs}: Σ {ours} vs {theirs}");
        assert_eq!(r["cells_polygonized"].as_u64().unwrap(), (res - 3).pow(3));
    }
}

#[test]
fn usage_errors_exit_2() {
    for args in [
        vec!["metaballs"],
        vec!["metaballs", "--out", "a.png", "--export", "b.obj"],
        vec!["metaballs", "--res", "8", "--out", "a.png"],
        vec!["metaballs", "--kernel", "cubic", "--out", "a.png"],
        vec!["metaballs", "--csg", "xor", "--out", "a.png"],
        vec!["metaballs", "--export", "mesh.stl"],
    ] {
        let out = sinew(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    }
}
