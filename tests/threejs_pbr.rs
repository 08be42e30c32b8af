//! Beside three.js (#21): three.js r187 (`../shared/peers` pins it) renders the same scenes as
//! `sinew render` in headless Chromium (Debian's `chromium`, SwiftShader WebGL 2), and the
//! mean per-pixel difference over the model's pixels is reported per model.
//!
//! The scenes: a generated metal-rough sphere grid (tests/common/sphere_grid.rs: 5 roughness
//! steps 0…1, a metal row over a dielectric row) and CesiumMan at t = 1 s of its clip (three.js
//! poses it with its AnimationMixer). Both carry a KHR_lights_punctual directional light of
//! intensity 0, so a viewer that adds a default key light to files without lights adds none:
//! the light is the environment alone. The environment is a Radiance `.hdr` written by the
//! test (sky gradient, floor, three bright discs), loaded by three.js's HDRLoader and
//! PMREMGenerator and by sinew via `--env`; `--background none` on both with sinew's clear
//! colour; exposure 0 EV; Khronos PBR Neutral (three's NeutralToneMapping); sRGB output;
//! 512×512; 4× MSAA on both (sinew's default; WebGL's antialias, which reports 4 samples).
//!
//! The camera: sinew frames the model (`Camera::framing` from the model's bounds, yaw 30°,
//! pitch 15°, vertical fov 45°). three's PerspectiveCamera gets the same eye (`Camera::eye`),
//! the same camera-to-world quaternion (both cameras look down their −Z with +Y up), the same
//! vertical fov in degrees, near and far (`Camera::clip_planes`), aspect = width/height. The
//! mapping is checked: probe points (sphere centres, bounds corners) projected by three.js's
//! camera land on the pixel sinew's view-projection puts them at, within 0.05 px.
//!
//! The measure: the mask is every pixel where either render is not the clear colour (more
//! than 3/255 from it in some channel); the difference of a pixel is the mean over R, G, B of
//! |sinew − three| in 8-bit units; the figure is its mean over the mask. A control (three.js
//! with tone mapping off, i.e. a wrong tone map) shows what a wrong look measures.
//! Files (both PNGs, a ×4 difference image, side by side) go to `target/tmp/threejs_pbr/`.
//!
//! Needs node, npm (to install the pinned three once), chromium and a GPU adapter: under
//! `CI=true` their absence fails; elsewhere the test says why it skips.
//! `SINEW_CHROMIUM=PATH` names another Chromium binary; `SINEW_THREEJS_CAUSES=1` adds the
//! diagnostic pictures that measure each cause of a difference (see `CAUSES`).

mod common;
#[path = "common/sphere_grid.rs"]
mod sphere_grid;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use glam::Vec3;
use image::{Rgba, RgbaImage};
use serde_json::json;
use sinew::camera::Camera;
use sinew::headless::RenderOptions;
use sinew::model::Model;

const SIZE: u32 = 512;
/// The goal on the sphere grid, in 8-bit units.
const GRID_GOAL: f64 = 4.0;
/// CesiumMan's bound: looser than the grid's goal (a texture, skinning, thin silhouettes:
/// measured 2.3), and under 1/1.5 of what a wrong tone map measures (the control, 9.4).
const CESIUM_BOUND: f64 = 6.0;

/// node, the pinned three.js package and chromium, or None (with a note) off CI.
struct Peer {
    three: PathBuf,
    chromium: String,
}

fn skip_or_fail(why: String) -> Option<Peer> {
    assert!(!common::on_ci(), "CI is set but the three.js comparison cannot run: {why}");
    eprintln!("note: {why}; test skipped");
    None
}

fn peer() -> Option<Peer> {
    let chromium = std::env::var("SINEW_CHROMIUM").unwrap_or_else(|_| "chromium".into());
    if !Command::new(&chromium).arg("--version").output().is_ok_and(|o| o.status.success()) {
        return skip_or_fail(format!("{chromium} (headless Chromium, Debian package `chromium`) is not installed"));
    }
    if !Command::new("node").arg("--version").output().is_ok_and(|o| o.status.success()) {
        return skip_or_fail("node is not installed".into());
    }
    let peers = std::env::var("PEERS_DIR").unwrap_or_else(|_| "/tmp/sinew-peers".into());
    let three = PathBuf::from(peers).join("threejs/node_modules/three");
    if !three.join("package.json").exists() {
        // run.sh installs the pinned three (npm ci) before any three.js peer; `load` on a
        // sample is its cheapest run.
        let run = format!("{}/../shared/peers/run.sh", env!("CARGO_MANIFEST_DIR"));
        let sample = common::sample("CesiumMan.glb")?;
        let out = Command::new("bash").args([run.as_str(), "load", sample.to_str().unwrap(), "--runs", "1"]).output();
        if !three.join("package.json").exists() {
            let why = out.map_or_else(|e| e.to_string(), |o| String::from_utf8_lossy(&o.stderr).into_owned());
            return skip_or_fail(format!("three.js could not be installed by ../shared/peers/run.sh (npm): {why}"));
        }
    }
    Some(Peer { three, chromium })
}

/// One model as both renderers see it.
struct Case {
    name: &'static str,
    file: PathBuf,
    /// Clip index and time (s), or the rest pose.
    pose: Option<(usize, f32)>,
    camera: Camera,
    probes: Vec<Vec3>,
}

fn camera_json(c: &Camera) -> serde_json::Value {
    let (near, far) = c.clip_planes();
    let (e, q) = (c.eye(), c.rotation);
    json!({ "position": [e.x, e.y, e.z], "quaternion": [q.x, q.y, q.z, q.w],
            "fov_y_deg": c.fov_y.to_degrees(), "near": near, "far": far })
}

/// Where sinew's camera puts `p` (pixels, origin top-left).
fn sinew_pixel(c: &Camera, p: Vec3) -> [f64; 2] {
    let ndc = c.view_projection(1.0).project_point3(p);
    [(ndc.x as f64 + 1.0) * 0.5 * SIZE as f64, (1.0 - ndc.y as f64) * 0.5 * SIZE as f64]
}

/// One three.js picture of a case: a tag, its tone mapping, and the diagnostic variants of
/// tests/threejs/page.mjs it runs with.
type Variant = (&'static str, &'static str, &'static [&'static str]);

/// The pictures every run makes: the comparison itself and the control (tone mapping off).
const VARIANTS: &[Variant] = &[("three", "neutral", &[]), ("three-no-tonemap", "none", &[])];
/// With `SINEW_THREEJS_CAUSES=1`, three.js changed one way at a time toward sinew's model
/// (SH9 diffuse, the `image` crate's RGBE decode, and both), so each cause of a difference is
/// measured by how much of it goes away; and once away from it (single scattering, which
/// sinew had before it added the multiple-scattering term), to show what that costs.
const CAUSES: &[Variant] = &[
    ("three-single-scatter", "neutral", &["single_scatter"]),
    ("three-sh-diffuse", "neutral", &["sh_diffuse"]),
    ("three-rgbe-256", "neutral", &["rgbe_256"]),
    ("three-sh-rgbe", "neutral", &["sh_diffuse", "rgbe_256"]),
    ("three-sh-rgbe-no-tonemap", "none", &["sh_diffuse", "rgbe_256"]),
];

/// Renders every case in every variant with three.js in one Chromium run; returns, per case,
/// the images by tag and three's report of its first picture.
fn three_render(
    peer: &Peer,
    dir: &Path,
    env: &str,
    cases: &[Case],
    variants: &[Variant],
) -> Vec<(BTreeMap<&'static str, RgbaImage>, serde_json::Value)> {
    let mut jobs = Vec::new();
    for c in cases {
        for (tag, tone, changes) in variants {
            jobs.push(
                json!({ "name": format!("{}-{tag}", c.name), "model": c.file.file_name().unwrap().to_str().unwrap(),
                "env": env, "clip": c.pose.map(|p| p.0), "time": c.pose.map_or(0.0, |p| p.1),
                "width": SIZE, "height": SIZE, "exposure_ev": 0.0, "tone_mapping": tone, "variants": changes,
                "clear": [sinew::render::CLEAR_COLOR.r, sinew::render::CLEAR_COLOR.g, sinew::render::CLEAR_COLOR.b],
                "camera": camera_json(&c.camera),
                "probes": c.probes.iter().map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>() }),
            );
        }
    }
    std::fs::write(dir.join("jobs.json"), serde_json::to_vec_pretty(&jobs).unwrap()).unwrap();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/threejs/render.mjs");
    // SwiftShader takes 10–45 s a picture on this 2-core machine under load.
    let timeout = (90 * jobs.len() + 60).to_string();
    let out = Command::new("node")
        .arg(&script)
        .args(["--three", peer.three.to_str().unwrap(), "--files", dir.to_str().unwrap(), "--chromium", &peer.chromium])
        .args(["--timeout", &timeout])
        .output()
        .expect("node runs");
    let log = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "three.js in chromium failed ({}):\n{log}", out.status);
    cases
        .iter()
        .map(|c| {
            let mut images = BTreeMap::new();
            for (tag, _, _) in variants {
                let name = format!("{}-{tag}", c.name);
                let raw = std::fs::read(dir.join(format!("{name}.rgba"))).unwrap();
                let img = RgbaImage::from_raw(SIZE, SIZE, raw).expect("three.js wrote width×height×4 bytes");
                img.save(dir.join(format!("{name}.png"))).unwrap();
                images.insert(*tag, img);
            }
            let first = format!("{}-{}.json", c.name, variants[0].0);
            (images, serde_json::from_slice(&std::fs::read(dir.join(first)).unwrap()).unwrap())
        })
        .collect()
}

/// `sinew render` of one case, through the command line as a user runs it.
fn sinew_render(dir: &Path, env: &Path, c: &Case, tonemap: &str) -> RgbaImage {
    let mut tag = if tonemap == "neutral" { String::new() } else { format!("-{tonemap}") };
    if env.file_name().is_some_and(|f| f != "env.hdr") {
        tag += &format!("-{}", env.file_stem().unwrap().to_string_lossy());
    }
    let out = dir.join(format!("{}-sinew{tag}.png", c.name));
    let size = format!("{SIZE}x{SIZE}");
    let mut cmd = Command::new(common::sinew_bin());
    cmd.arg("render").arg(&c.file).arg("--out").arg(&out).args(["--size", &size, "--no-grid"]);
    cmd.arg("--env").arg(env).args(["--background", "none", "--exposure", "0", "--tonemap", tonemap]);
    // Shadows off where sinew has them: three.js casts none here.
    if sinew_has_flag("--shadows") {
        cmd.args(["--shadows", "off"]);
    }
    if let Some((clip, t)) = c.pose {
        cmd.args(["--clip", &clip.to_string(), "--time", &t.to_string()]);
    }
    let o = cmd.output().unwrap();
    assert!(o.status.success(), "sinew render {} failed: {}", c.name, String::from_utf8_lossy(&o.stderr));
    image::open(&out).unwrap().to_rgba8()
}

fn sinew_has_flag(flag: &str) -> bool {
    let o = Command::new(common::sinew_bin()).args(["render", "--help"]).output().unwrap();
    String::from_utf8_lossy(&o.stdout).contains(flag)
}

/// The comparison of two renders over the model's pixels.
#[derive(Debug, Default)]
struct Diff {
    /// Pixels where either render is not the clear colour.
    mask: usize,
    /// Of those, pixels only one render covers (silhouette disagreement).
    one_sided: usize,
    /// Mean over the mask of the pixel's mean |Δ| over R, G, B (8-bit units).
    mean: f64,
    /// The same over pixels both renders cover (the shading alone).
    mean_both: f64,
    p95: f64,
    max: f64,
    /// Mean signed difference (a − b) per channel over the mask.
    signed: [f64; 3],
}

fn pixel_diff(p: &Rgba<u8>, q: &Rgba<u8>) -> f64 {
    (0..3).map(|k| (p.0[k] as f64 - q.0[k] as f64).abs()).sum::<f64>() / 3.0
}

fn compare(a: &RgbaImage, b: &RgbaImage, region: impl Fn(u32, u32) -> bool) -> Diff {
    let bg = common::background();
    let mut d = Diff::default();
    let (mut all, mut both_sum, mut both_n) = (Vec::new(), 0.0, 0usize);
    for (x, y, p) in a.enumerate_pixels() {
        let q = b.get_pixel(x, y);
        let (fa, fb) = (!common::is_background(p, bg), !common::is_background(q, bg));
        if !(fa || fb) || !region(x, y) {
            continue;
        }
        let v = pixel_diff(p, q);
        all.push(v);
        if fa && fb {
            both_sum += v;
            both_n += 1;
        } else {
            d.one_sided += 1;
        }
        for k in 0..3 {
            d.signed[k] += p.0[k] as f64 - q.0[k] as f64;
        }
    }
    d.mask = all.len();
    let n = all.len().max(1) as f64;
    d.mean = all.iter().sum::<f64>() / n;
    d.mean_both = both_sum / both_n.max(1) as f64;
    d.signed = d.signed.map(|s| s / n);
    all.sort_by(f64::total_cmp);
    d.p95 = all.get(((all.len() as f64 * 0.95) as usize).min(all.len().saturating_sub(1))).copied().unwrap_or(0.0);
    d.max = all.last().copied().unwrap_or(0.0);
    d
}

/// |a − b| ×4 per channel on black, and the three images side by side (three, sinew, diff).
fn write_images(dir: &Path, name: &str, three: &RgbaImage, sinew: &RgbaImage) {
    let diff = RgbaImage::from_fn(SIZE, SIZE, |x, y| {
        let (p, q) = (three.get_pixel(x, y), sinew.get_pixel(x, y));
        let c = |k: usize| ((p.0[k] as i32 - q.0[k] as i32).unsigned_abs() * 4).min(255) as u8;
        Rgba([c(0), c(1), c(2), 255])
    });
    diff.save(dir.join(format!("{name}-diff.png"))).unwrap();
    let mut side = RgbaImage::new(SIZE * 3, SIZE);
    for (i, img) in [three, sinew, &diff].into_iter().enumerate() {
        image::imageops::replace(&mut side, img, i as i64 * SIZE as i64, 0);
    }
    side.save(dir.join(format!("{name}-side.png"))).unwrap();
}

fn report(label: &str, d: &Diff) {
    println!(
        "{label}: mean {:.2}/255 over {} px (shading alone {:.2}, p95 {:.1}, max {:.0}; {} px covered by one only; sinew − three per channel {:+.2} {:+.2} {:+.2})",
        d.mean, d.mask, d.mean_both, d.p95, d.max, d.one_sided, d.signed[0], d.signed[1], d.signed[2]
    );
}

/// The grid's spheres one by one: the disc each covers on screen (centre and projected radius).
fn sphere_regions(cam: &Camera) -> Vec<(String, [f64; 2], f64)> {
    let mut out = Vec::new();
    for row in 0..sphere_grid::ROWS {
        for col in 0..sphere_grid::COLS {
            let c = Vec3::from(sphere_grid::centre(col, row));
            let px = sinew_pixel(cam, c);
            let depth = (c - cam.eye()).length() as f64;
            let r = sphere_grid::RADIUS as f64 / (depth * (cam.fov_y as f64 * 0.5).tan()) * SIZE as f64 * 0.5;
            let kind = if row == 0 { "metal" } else { "dielectric" };
            out.push((format!("{kind} r={:.2}", sphere_grid::roughness(col)), px, r * 1.15));
        }
    }
    out
}

/// Per-sphere means of `a` against `b` on one line.
fn per_sphere(cam: &Camera, a: &RgbaImage, b: &RgbaImage) -> String {
    let parts: Vec<String> = sphere_regions(cam)
        .into_iter()
        .map(|(label, centre, r)| {
            let inside = |x: u32, y: u32| (x as f64 + 0.5 - centre[0]).hypot(y as f64 + 0.5 - centre[1]) <= r;
            format!("{label} {:.1}", compare(a, b, inside).mean)
        })
        .collect();
    parts.join(", ")
}

/// The whole comparison of one model; returns its mean difference and the control's.
fn beside_three(name: &'static str, glb: Vec<u8>, pose: Option<(usize, f32)>) -> Option<(f64, f64)> {
    let peer = peer()?;
    common::gpu()?;
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("threejs_pbr").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    println!("output: {}", dir.display());
    let (ew, eh) = (512, 256);
    let env = dir.join("env.hdr");
    std::fs::write(&env, sphere_grid::rgbe_hdr(ew, eh, &sphere_grid::test_environment(ew, eh))).unwrap();
    let file = dir.join(format!("{name}.glb"));
    std::fs::write(&file, glb).unwrap();

    let model = Model::load(&file).unwrap();
    let camera = RenderOptions { width: SIZE, height: SIZE, ..RenderOptions::default() }.camera(&model);
    let mut probes: Vec<Vec3> = model.bounds.corners().to_vec();
    let grid = pose.is_none();
    if grid {
        for row in 0..sphere_grid::ROWS {
            probes.extend((0..sphere_grid::COLS).map(|col| Vec3::from(sphere_grid::centre(col, row))));
        }
    }
    let cases = [Case { name, file, pose, camera, probes }];
    let c = &cases[0];

    let causes = std::env::var_os("SINEW_THREEJS_CAUSES").is_some_and(|v| v == "1");
    let variants: Vec<Variant> = VARIANTS.iter().chain(if causes { CAUSES } else { &[] }).copied().collect();
    let (images, info) = three_render(&peer, &dir, "env.hdr", &cases, &variants).pop().unwrap();
    println!("three.js r{}: {} ({} MSAA samples)", info["three"], info["vendor"], info["samples"]);
    // The camera mapping: every probe on the same pixel in both.
    for (p, t) in c.probes.iter().zip(info["probes"].as_array().unwrap()) {
        let s = sinew_pixel(&c.camera, *p);
        let t = [t[0].as_f64().unwrap(), t[1].as_f64().unwrap()];
        let off = ((s[0] - t[0]).powi(2) + (s[1] - t[1]).powi(2)).sqrt();
        assert!(off < 0.05, "{name}: probe {p} at {s:?} in sinew, {t:?} in three.js");
    }
    // The clear colour reaches both images the same (the mask depends on it).
    let bg = common::background();
    let three_img = &images["three"];
    assert!(
        common::is_background(three_img.get_pixel(0, 0), bg),
        "three.js clear {:?} vs {bg:?}",
        three_img.get_pixel(0, 0)
    );
    let sinew_img = sinew_render(&dir, &env, c, "neutral");
    assert!(common::is_background(sinew_img.get_pixel(0, 0), bg), "sinew clear {:?}", sinew_img.get_pixel(0, 0));
    write_images(&dir, name, three_img, &sinew_img);

    let d = compare(&sinew_img, three_img, |_, _| true);
    let wrong = compare(&images["three-no-tonemap"], three_img, |_, _| true);
    report(&format!("{name} sinew vs three.js"), &d);
    report(&format!("{name} control: three.js tone mapping off vs on"), &wrong);
    if grid {
        println!("  per sphere: {}", per_sphere(&c.camera, &sinew_img, three_img));
    }
    if causes {
        let sinew_linear = sinew_render(&dir, &env, c, "none");
        for (tag, tone, _) in CAUSES {
            let ours = if *tone == "none" { &sinew_linear } else { &sinew_img };
            report(&format!("  cause: sinew vs {tag}"), &compare(ours, &images[tag], |_, _| true));
            if grid {
                println!("    per sphere: {}", per_sphere(&c.camera, ours, &images[tag]));
            }
        }
    }
    if causes && grid {
        uniform_environment(&peer, &dir, c);
    }
    Some((d.mean, wrong.mean))
}

/// Under a uniform environment every normalized prefilter gives the same radiance, so what
/// differs there (three.js changed toward sinew's model as in "sh-rgbe") is the BRDF's
/// split-sum factor (the LUTs); the rest of the test environment's difference is prefiltering.
fn uniform_environment(peer: &Peer, dir: &Path, c: &Case) {
    let env = dir.join("uniform.hdr");
    std::fs::write(&env, sphere_grid::rgbe_hdr(64, 32, &[[0.5, 0.5, 0.5]; 64 * 32])).unwrap();
    let variants: &[Variant] =
        &[("three-uniform", "neutral", &[]), ("three-uniform-sh-rgbe", "neutral", &["sh_diffuse", "rgbe_256"])];
    let (images, _) = three_render(peer, dir, "uniform.hdr", std::slice::from_ref(c), variants).pop().unwrap();
    let ours = sinew_render(dir, &env, c, "neutral");
    for (tag, _, _) in variants {
        report(&format!("  uniform environment: sinew vs {tag}"), &compare(&ours, &images[tag], |_, _| true));
        println!("    per sphere: {}", per_sphere(&c.camera, &ours, &images[tag]));
    }
}

/// The goal: at most 4/255 mean on the sphere grid (measured 2.41; 7.01 before the
/// image-based light gathered multiple scattering from the irradiance, read the lobe along
/// its dominant direction and dropped the double-counted Fresnel, see README). A wrong tone
/// map (the control, 12.8) or three.js without multiple scattering breaks it.
#[test]
fn sphere_grid_beside_three_js() {
    let Some((mean, control)) = beside_three("sphere_grid", sphere_grid::sphere_grid_glb(0.0), None) else { return };
    // The measure must be able to fail: a wrong tone map measures well over the goal.
    assert!(control > 1.5 * GRID_GOAL, "the control measures only {control:.2}");
    println!("sphere grid: mean {mean:.2}/255; the issue's goal {GRID_GOAL}/255");
    assert!(
        mean <= GRID_GOAL,
        "sphere grid: mean difference {mean:.2}/255 is over the goal {GRID_GOAL}/255 (target/tmp/threejs_pbr/sphere_grid)"
    );
}

/// CesiumMan at t = 1 s: reported, held to a looser bound that a wrong tone map breaks.
#[test]
fn cesium_man_beside_three_js() {
    let Some(cesium) = common::sample("CesiumMan.glb") else { return };
    let glb = sphere_grid::with_light(&std::fs::read(&cesium).unwrap(), 0.0);
    let Some((mean, control)) = beside_three("CesiumMan", glb, Some((0, 1.0))) else { return };
    assert!(control > 1.5 * CESIUM_BOUND, "the control measures only {control:.2}");
    assert!(
        mean <= CESIUM_BOUND,
        "CesiumMan: mean difference {mean:.2}/255 is over {CESIUM_BOUND}/255 (target/tmp/threejs_pbr/CesiumMan)"
    );
}
