//! `sinew render` end to end on the software rasterizer: real files, the real pipeline, and
//! pictures checked where the model must be.

mod common;

use std::path::Path;
use std::process::Command;

use sinew::headless::RenderOptions;
use sinew::model::Model;

use common::{background, is_background};

/// Pixel rectangle (x0, y0, x1, y1) covering the projected bounding box.
fn projected_box(model: &Model, opts: &RenderOptions) -> (u32, u32, u32, u32) {
    let cam = opts.camera(model);
    let vp = cam.view_projection(opts.width as f32 / opts.height as f32);
    let (mut x0, mut y0, mut x1, mut y1) = (f32::MAX, f32::MAX, f32::MIN, f32::MIN);
    for c in model.bounds.corners() {
        let p = vp.project_point3(c);
        let (x, y) = ((p.x + 1.0) * 0.5 * opts.width as f32, (1.0 - p.y) * 0.5 * opts.height as f32);
        x0 = x0.min(x);
        y0 = y0.min(y);
        x1 = x1.max(x);
        y1 = y1.max(y);
    }
    let clamp = |v: f32, m: u32| v.clamp(0.0, m as f32) as u32;
    (clamp(x0, opts.width), clamp(y0, opts.height), clamp(x1.ceil(), opts.width), clamp(y1.ceil(), opts.height))
}

/// Renders `file` with the CLI and checks size and coverage; returns the fraction of the
/// projected box that the model covers.
fn render_and_check(file: &Path, width: u32, height: u32) -> f32 {
    let out = common::temp_dir("render").join(format!("{}.png", file.file_stem().unwrap().to_string_lossy()));
    let status = Command::new(common::sinew_bin())
        .args([
            "render",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--size",
            &format!("{width}x{height}"),
            "--no-grid",
        ])
        .status()
        .unwrap();
    assert!(status.success(), "sinew render {} failed: {status}", file.display());
    let img = image::open(&out).unwrap().to_rgba8();
    assert_eq!(img.dimensions(), (width, height), "PNG has the requested size");

    let model = Model::load(file).unwrap();
    let opts = RenderOptions { width, height, show_grid: false, ..Default::default() };
    let (x0, y0, x1, y1) = projected_box(&model, &opts);
    assert!(x1 > x0 + 10 && y1 > y0 + 10, "projected box too small: {:?}", (x0, y0, x1, y1));
    let bg = background();
    let (mut inside, mut outside) = (0u32, 0u32);
    for (x, y, p) in img.enumerate_pixels() {
        if is_background(p, bg) {
            continue;
        }
        if x + 2 >= x0 && x <= x1 + 2 && y + 2 >= y0 && y <= y1 + 2 {
            inside += 1;
        } else {
            outside += 1;
        }
    }
    let area = ((x1 - x0) * (y1 - y0)) as f32;
    let coverage = inside as f32 / area;
    eprintln!(
        "{}: box {:?}, model covers {:.1}% of it, {outside} pixels outside",
        file.display(),
        (x0, y0, x1, y1),
        coverage * 100.0
    );
    // The model fills a real part of its box (a blank or all-background image fails) and
    // nothing is drawn away from it (the grid is off).
    assert!(coverage > 0.08, "{}: model covers only {:.2}% of its projected box", file.display(), coverage * 100.0);
    assert!(outside < width * height / 200, "{}: {outside} pixels drawn outside the model's box", file.display());
    // The frame is framed: the box takes a good part of the image.
    assert!(area > 0.15 * (width * height) as f32, "{}: box covers only {area} px", file.display());
    coverage
}

#[test]
fn render_every_sample_model() {
    if common::gpu().is_none() {
        return;
    }
    let Some(dir) = common::samples() else { return };
    for name in ["CesiumMan.glb", "RiggedSimple.glb", "Fox.glb", "SimpleSkin.gltf", "MorphStressTest.gltf"] {
        render_and_check(&dir.join("gltf").join(name), 320, 240);
    }
}

#[test]
fn render_own_default_model_in_portrait() {
    if common::gpu().is_none() {
        return;
    }
    render_and_check(&common::asset(sinew::assets::TENTACLE_MODEL), 240, 360);
}

#[test]
fn grid_distance_and_angles_each_do_what_they_say() {
    let Some(gpu) = common::gpu() else { return };
    let model = Model::load(&common::asset(sinew::assets::TENTACLE_MODEL)).unwrap();
    let mut renderer = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, &model.scene, &model.bounds);
    let (w, h) = (400u32, 300u32);
    // The key light's shadow off: with it on the grid brings the ground receiver too, whose
    // shadow touches the model's antialiased edges (tests/shadow.rs checks the shadow).
    let plain = RenderOptions { width: w, height: h, show_grid: false, shadows: false, ..Default::default() };
    let pose = model.instance();
    let mut render = |o: &RenderOptions| sinew::headless::render_image(&gpu, &mut renderer, &model, &pose, o);
    let bg = background();
    let drawn = |img: &image::RgbaImage| -> Vec<(u32, u32)> {
        img.enumerate_pixels().filter(|(_, _, p)| !is_background(p, bg)).map(|(x, y, _)| (x, y)).collect()
    };
    let framed = render(&plain);
    let model_px = drawn(&framed);
    assert!(model_px.len() > 3000, "the framed model covers only {} px", model_px.len());

    // The grid: the model stays as it was, and every added pixel lies below the horizon (the
    // ground is seen from above at the default pitch): y > h/2 − tan(pitch)/tan(fov/2)·h/2.
    let grid = render(&RenderOptions { show_grid: true, ..plain.clone() });
    let kept = model_px.iter().filter(|&&(x, y)| grid.get_pixel(x, y) == framed.get_pixel(x, y)).count();
    assert!(kept * 100 >= model_px.len() * 97, "the grid changed the model: {kept} of {} px kept", model_px.len());
    let fov = plain.camera(&model).fov_y;
    let horizon = h as f32 / 2.0 * (1.0 - sinew::camera::DEFAULT_PITCH_DEG.to_radians().tan() / (fov / 2.0).tan());
    let added: Vec<(u32, u32)> =
        drawn(&grid).into_iter().filter(|&(x, y)| is_background(framed.get_pixel(x, y), bg)).collect();
    let above = added.iter().filter(|&&(_, y)| (y as f32) < horizon - 1.0).count();
    eprintln!("grid: {} px added, {above} above the horizon at y = {horizon:.1}", added.len());
    assert!(added.len() > 2000, "the grid adds only {} px", added.len());
    assert_eq!(above, 0, "grid pixels above the horizon");

    // Twice the framed distance: the model covers about a quarter of the pixels (perspective
    // scales lengths by 1/distance), around the same centre.
    let d = plain.camera(&model).distance;
    let far = drawn(&render(&RenderOptions { distance: Some(2.0 * d), ..plain.clone() }));
    let ratio = far.len() as f32 / model_px.len() as f32;
    let centre = |px: &[(u32, u32)]| {
        let n = px.len().max(1) as f32;
        (px.iter().map(|p| p.0 as f32).sum::<f32>() / n, px.iter().map(|p| p.1 as f32).sum::<f32>() / n)
    };
    let (c0, c1) = (centre(&model_px), centre(&far));
    eprintln!("distance ×2: {} → {} px (ratio {ratio:.3}); centre {c0:?} → {c1:?}", model_px.len(), far.len());
    assert!((0.18..0.32).contains(&ratio), "at twice the distance the model covers {ratio:.3} of its pixels");
    // The far model's centre moves toward the picture's centre by half its offset.
    for k in 0..2 {
        let mid = [w, h][k] as f32 / 2.0;
        let (near_off, far_off) = ([c0.0, c0.1][k] - mid, [c1.0, c1.1][k] - mid);
        assert!((far_off - near_off / 2.0).abs() < 4.0, "axis {k}: centre offset {near_off:.1} → {far_off:.1}");
    }

    // Yaw 120°, pitch 60°: the model lands inside its bounding box as projected by that camera,
    // and the silhouette is another one (overlap well under the whole).
    let turned_opts = RenderOptions { yaw_deg: 120.0, pitch_deg: 60.0, ..plain.clone() };
    let turned = drawn(&render(&turned_opts));
    let inside = |px: &[(u32, u32)], (x0, y0, x1, y1): (u32, u32, u32, u32)| {
        px.iter().filter(|&&(x, y)| x + 2 >= x0 && x <= x1 + 2 && y + 2 >= y0 && y <= y1 + 2).count()
    };
    let boxed = projected_box(&model, &turned_opts);
    let inn = inside(&turned, boxed);
    let set: std::collections::HashSet<(u32, u32)> = model_px.iter().copied().collect();
    let common = turned.iter().filter(|p| set.contains(p)).count();
    let iou = common as f32 / (model_px.len() + turned.len() - common) as f32;
    eprintln!(
        "yaw 120 pitch 60: {} px, {inn} inside its box {boxed:?}; overlap with the default view {iou:.2}",
        turned.len()
    );
    assert!(turned.len() > 1000, "the turned model covers only {} px", turned.len());
    assert_eq!(inn, turned.len(), "model pixels outside the turned camera's projected box");
    assert!(iou < 0.6, "the turned view overlaps the default one by {iou:.2}: angles ignored?");
}

#[test]
fn exit_codes_follow_the_contract() {
    let bin = common::sinew_bin();
    let dir = common::temp_dir("exit");
    let bad = dir.join("bad.gltf");
    std::fs::write(&bad, b"{ \"asset\": { \"version\": \"2.0\" }, \"nodes\": [ { \"mesh\": 3 } ] }").unwrap();
    let out = Command::new(bin)
        .args(["render", bad.to_str().unwrap(), "--out", dir.join("x.png").to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1), "refused file exits 1");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("/nodes/0/mesh"), "message names the place: {err}");
    assert!(!dir.join("x.png").exists());

    let out = Command::new(bin).args(["info", "/nonexistent/file.glb"]).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let out = Command::new(bin).args(["render", "x.glb"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "missing --out is a usage error");
    let out = Command::new(bin).args(["render", "x.glb", "--out", "y.png", "--size", "800by600"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "bad --size is a usage error");
    let out = Command::new(bin).args(["frobnicate"]).output().unwrap();
    assert_ne!(out.status.code(), Some(0));
}

#[test]
fn info_json_is_stable() {
    let out = Command::new(common::sinew_bin())
        .args(["info", common::asset(sinew::assets::TENTACLE_MODEL).to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in
        ["file", "nodes", "meshes", "primitives", "vertices", "triangles", "skins", "joints", "clips", "warnings"]
    {
        assert!(v.get(key).is_some(), "missing key {key}");
    }
    assert_eq!(v["joints"], 4);
    assert_eq!(v["clips"][0]["name"], "wave");
    assert!(v["clips"][0]["duration"].as_f64().unwrap() > 1.9);
}

/// The weight view colours by the selected joint's weights: on the twist cylinder joint 1
/// (the upper one) is red at the top and blue at the bottom; the skeleton draws on top.
#[test]
fn weight_view_and_skeleton_overlay_show_where_expected() {
    let Some(gpu) = common::gpu() else { return };
    let model = Model::load(&common::asset("twist.glb")).unwrap();
    let mut renderer = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, &model.scene, &model.bounds);
    let opts = RenderOptions { width: 300, height: 300, show_grid: false, pitch_deg: 0.0, ..Default::default() };
    let (x0, y0, x1, y1) = projected_box(&model, &opts);
    let pose = model.instance();
    let weights = sinew::headless::render_image(
        &gpu,
        &mut renderer,
        &model,
        &pose,
        &RenderOptions { weight_joint: Some((0, 1)), ..opts.clone() },
    );
    let (cx, h) = ((x0 + x1) / 2, y1 - y0);
    let mean = |ya: u32, yb: u32| {
        let px: Vec<_> = (ya..yb).map(|y| weights.get_pixel(cx, y).0).collect();
        let avg = |i: usize| px.iter().map(|p| p[i] as f32).sum::<f32>() / px.len() as f32;
        (avg(0), avg(2))
    };
    let (top_r, top_b) = mean(y0 + h / 8, y0 + h / 4);
    let (bot_r, bot_b) = mean(y1 - h / 4, y1 - h / 8);
    eprintln!("weight view: top r {top_r:.0} b {top_b:.0}, bottom r {bot_r:.0} b {bot_b:.0}");
    assert!(top_r > top_b + 60.0, "top of the twist is not red for joint 1");
    assert!(bot_b > bot_r + 40.0, "bottom of the twist is not blue for joint 1");

    let plain = sinew::headless::render_image(&gpu, &mut renderer, &model, &pose, &opts);
    let bones = sinew::headless::render_image(
        &gpu,
        &mut renderer,
        &model,
        &pose,
        &RenderOptions { skeleton: true, ..opts.clone() },
    );
    let changed: Vec<(u32, u32)> =
        plain.enumerate_pixels().filter(|(x, y, p)| *p != bones.get_pixel(*x, *y)).map(|(x, y, _)| (x, y)).collect();
    assert!(changed.len() > 30, "the skeleton overlay drew {} pixels", changed.len());
    // Drawn on top of the mesh, along the cylinder's axis: near the centre column.
    let on_axis = changed.iter().filter(|(x, _)| x.abs_diff(cx) <= 8).count();
    assert!(on_axis * 10 >= changed.len() * 8, "{on_axis} of {} overlay pixels near the axis", changed.len());
}

/// Every file of the validator corpus that imports also renders: no wgpu validation error
/// (which panics), whatever odd geometry it holds.
#[test]
fn every_importable_corpus_file_renders() {
    let Some(gpu) = common::gpu() else { return };
    let Some(dir) = common::samples() else { return };
    let mut renderer = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
    let mut stack = vec![dir.join("invalid")];
    let mut rendered = 0;
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
                continue;
            }
            if !matches!(p.extension().and_then(|x| x.to_str()), Some("gltf" | "glb")) {
                continue;
            }
            let Ok(model) = Model::load(&p) else { continue };
            renderer.set_scene(&gpu, &model.scene, &model.bounds);
            for skinning in [sinew::render::SkinningMode::Lbs, sinew::render::SkinningMode::Split] {
                let img = sinew::headless::render_image(
                    &gpu,
                    &mut renderer,
                    &model,
                    &model.instance(),
                    &RenderOptions { width: 48, height: 32, skinning, ..Default::default() },
                );
                assert_eq!(img.dimensions(), (48, 32), "{}", p.display());
            }
            rendered += 1;
        }
    }
    eprintln!("rendered {rendered} corpus files");
    assert!(rendered > 50);
}

#[test]
fn the_solid_skeleton_covers_far_more_than_thin_lines_on_light_and_dark_models() {
    let Some(file) = common::sample("CesiumMan.glb") else { return };
    let Some(gpu) = common::gpu() else { return };
    let light = Model::load(&file).unwrap();
    // The same figure in near-black, no texture: bones must read on a dark model too.
    let mut dark = Model::load(&file).unwrap();
    for m in &mut dark.scene.materials {
        m.base_color = [0.04, 0.04, 0.05, 1.0];
        m.base_color_texture = None;
    }
    for (name, model) in [("light", light), ("dark", dark)] {
        let mut pose = model.instance();
        pose.pose_at(&model.scene, Some(0), 0.5, sinew::anim::sample::RotationBlend::Slerp);
        let mut renderer = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
        renderer.set_scene(&gpu, &model.scene, &model.bounds);
        let base = RenderOptions { width: 400, height: 400, show_grid: false, ..Default::default() };
        let mut render = |o: &RenderOptions| sinew::headless::render_image(&gpu, &mut renderer, &model, &pose, o);
        let plain = render(&base);
        let thin = render(&RenderOptions { skeleton: true, thin_skeleton: true, ..base.clone() });
        let solid = render(&RenderOptions { skeleton: true, ..base.clone() });
        let bg = background();
        let model_px = plain.pixels().filter(|p| !is_background(p, bg)).count();
        let changed = |img: &image::RgbaImage| {
            img.pixels()
                .zip(plain.pixels())
                .filter(|(p, q)| (0..3).any(|k| (p.0[k] as i32 - q.0[k] as i32).abs() > 40))
                .count()
        };
        let (t, s) = (changed(&thin) as f64 / model_px as f64, changed(&solid) as f64 / model_px as f64);
        eprintln!(
            "{name} CesiumMan: the skeleton covers {:.1}% of the model's pixels as solids, {:.1}% as 1-pixel lines",
            s * 100.0,
            t * 100.0
        );
        assert!(s > 2.0 * t && s > 0.15, "{name}: solids cover {:.1}%, lines {:.1}%", s * 100.0, t * 100.0);
    }
}

/// MSAA 1× against 4× (and 8× where the adapter has it) of the same frame: both show the model,
/// they differ only near its silhouette (within 2 px of an edge of the 1× coverage mask), and
/// the multisampled one has more partly covered edge pixels (colours between the background and
/// the surface next to them).
#[test]
fn msaa_changes_only_the_silhouette_edges() {
    let Some(gpu) = common::gpu() else { return };
    let model = Model::load(&common::asset(sinew::assets::TENTACLE_MODEL)).unwrap();
    // From behind (yaw 210°), where the tentacle's cut end faces away: every geometric edge in
    // the picture is then a silhouette edge (the rim of a visible end cap is a crease inside the
    // coverage mask, which MSAA smooths too).
    let opts = RenderOptions {
        width: 320,
        height: 320,
        show_grid: false,
        yaw_deg: 210.0,
        pitch_deg: 5.0,
        ..Default::default()
    };
    let counts = gpu.sample_counts(sinew::render::OFFSCREEN_FORMAT);
    assert!(counts.contains(&1), "{counts:?}");
    if !counts.contains(&4) {
        assert!(!common::on_ci(), "CI's lavapipe offers 4× MSAA, this adapter only {counts:?}");
        eprintln!("note: no 4× MSAA on {}; test skipped", gpu.adapter_name());
        return;
    }
    let pose = model.instance();
    let render = |samples: u32| {
        let mut r = sinew::render::Renderer::with_msaa(&gpu, sinew::render::OFFSCREEN_FORMAT, samples);
        assert_eq!(r.sample_count(), samples);
        r.set_scene(&gpu, &model.scene, &model.bounds);
        sinew::headless::render_image(&gpu, &mut r, &model, &pose, &opts)
    };
    let (one, four) = (render(1), render(4));
    let bg = background();
    let (w, h) = one.dimensions();
    let covered = |img: &image::RgbaImage| img.pixels().filter(|p| !is_background(p, bg)).count();
    let (c1, c4) = (covered(&one), covered(&four));
    eprintln!("msaa: {c1} px covered at 1×, {c4} at 4× of {}", w * h);
    assert!(c1 > 2000 && c4 > 2000, "a blank render: {c1}, {c4} px covered");
    // The 1× coverage mask's edge pixels, and every pixel within 2 px (Chebyshev) of one.
    let mask = |x: i64, y: i64| {
        x >= 0 && y >= 0 && x < w as i64 && y < h as i64 && !is_background(one.get_pixel(x as u32, y as u32), bg)
    };
    let edge =
        |x: i64, y: i64| [(1, 0), (-1, 0), (0, 1), (0, -1)].iter().any(|(dx, dy)| mask(x + dx, y + dy) != mask(x, y));
    let near_edge = |x: i64, y: i64| (-2..=2).any(|dy| (-2..=2).any(|dx| edge(x + dx, y + dy)));
    let (mut differ, mut off_edge) = (0, 0);
    for y in 0..h {
        for x in 0..w {
            let (p, q) = (one.get_pixel(x, y).0, four.get_pixel(x, y).0);
            if (0..3).any(|k| (p[k] as i32 - q[k] as i32).abs() > 8) {
                differ += 1;
                if !near_edge(x as i64, y as i64) {
                    off_edge += 1;
                }
            }
        }
    }
    eprintln!("msaa: {differ} px differ between 1× and 4×, {off_edge} of them away from the silhouette");
    assert!(differ > 50, "4× looks like 1×: {differ} px differ");
    assert_eq!(off_edge, 0, "1× and 4× differ away from the silhouette edges");
    // Partly covered: not background, next to background, and under 60% as far from the
    // background colour as its brightest neighbour.
    let partial = |img: &image::RgbaImage| {
        let d = |x: i64, y: i64| {
            if x < 0 || y < 0 || x >= w as i64 || y >= h as i64 {
                return 0;
            }
            let p = img.get_pixel(x as u32, y as u32).0;
            (0..3).map(|k| (p[k] as i32 - bg[k] as i32).abs()).max().unwrap()
        };
        let mut n = 0;
        for y in 0..h as i64 {
            for x in 0..w as i64 {
                let around: Vec<i32> = [(-1, -1), (0, -1), (1, -1), (-1, 0), (1, 0), (-1, 1), (0, 1), (1, 1)]
                    .iter()
                    .map(|(dx, dy)| d(x + dx, y + dy))
                    .collect();
                let here = d(x, y);
                let brightest = *around.iter().max().unwrap();
                if here > 3 && around.iter().any(|&a| a <= 3) && (here as f32) < 0.6 * brightest as f32 {
                    n += 1;
                }
            }
        }
        n
    };
    let (p1, p4) = (partial(&one), partial(&four));
    eprintln!("msaa: partly covered edge pixels: {p1} at 1×, {p4} at 4×");
    assert!(p4 > p1 + 20 && p4 > 2 * p1, "4× does not soften the silhouette: {p1} vs {p4}");
    if counts.contains(&8) {
        let p8 = partial(&render(8));
        eprintln!("msaa: {p8} partly covered edge pixels at 8×");
        assert!(p8 > p1, "8× does not soften the silhouette");
    }
    one.save(common::temp_dir("msaa").join("msaa-1x.png")).unwrap();
    four.save(common::temp_dir("msaa").join("msaa-4x.png")).unwrap();
}

/// `--msaa` takes 1, 2, 4, 8 or 16; another count is a usage error.
#[test]
fn msaa_flag_refuses_odd_counts() {
    let out =
        Command::new(common::sinew_bin()).args(["render", "--msaa", "3", "x.glb", "--out", "x.png"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("MSAA"));
}
