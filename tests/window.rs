//! A real window under Xvfb: the viewer starts, presents frames, and a mouse drag turns the
//! model; the Metaballs panel's controls change the surface. Runs scripts/window_test.sh and
//! scripts/window_metaballs.sh (xvfb-run, ImageMagick's import, xdotool).

mod common;

use std::process::Command;

fn tools_present() -> bool {
    ["xvfb-run", "import", "xdotool"]
        .iter()
        .all(|t| Command::new("sh").args(["-c", &format!("command -v {t}")]).output().is_ok_and(|o| o.status.success()))
}

/// Runs `scripts/{script}` against the viewer and returns its output folder and the viewer's
/// log; None (with a note) when the tools or a GPU are missing off CI.
fn run_window_script(script: &str, tag: &str) -> Option<(std::path::PathBuf, String)> {
    if !tools_present() {
        assert!(!common::on_ci(), "CI is set but xvfb-run/import/xdotool are missing");
        eprintln!("note: xvfb-run, import or xdotool missing; window test skipped");
        return None;
    }
    common::gpu()?;
    let out = common::temp_dir(tag);
    let script = format!("{}/scripts/{script}", env!("CARGO_MANIFEST_DIR"));
    let run = Command::new("bash").args([&script, common::sinew_bin(), out.to_str().unwrap()]).output().unwrap();
    let log = std::fs::read_to_string(out.join("viewer.log")).unwrap_or_default();
    assert!(
        run.status.success(),
        "window script failed\nstdout: {}\nstderr: {}\nviewer log: {log}",
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
    Some((out, log))
}

#[test]
fn window_shows_the_model_and_a_drag_turns_it() {
    let Some((out, log)) = run_window_script("window_test.sh", "window") else { return };
    let log = log.as_str();
    let before = image::open(out.join("shot-before.png")).unwrap().to_rgb8();
    let after = image::open(out.join("shot-after.png")).unwrap().to_rgb8();
    assert_eq!(before.dimensions(), (1280, 800));

    // Neither is blank: the 3D view (right of the panel) has many colours, and the model's
    // coral colour (red well above blue) is on screen.
    for (name, img) in [("before", &before), ("after", &after)] {
        let coral = img.pixels().filter(|p| p.0[0] as i32 > p.0[2] as i32 + 60).count();
        assert!(coral > 2000, "{name}: only {coral} model-coloured pixels");
        let mut colours: Vec<[u8; 3]> = img.pixels().map(|p| p.0).collect();
        colours.sort();
        colours.dedup();
        assert!(colours.len() > 200, "{name}: only {} distinct colours", colours.len());
    }
    // Already moving: without any input the animation changed the 3D view.
    let moving = image::open(out.join("shot-moving.png")).unwrap().to_rgb8();
    let animated =
        before.enumerate_pixels().filter(|(x, y, p)| *x > 300 && *y < 700 && **p != *moving.get_pixel(*x, *y)).count();
    eprintln!("window test: {animated} pixels of the 3D view changed with no input (animation)");
    assert!(animated > 500, "the model is not moving: {animated} pixels changed");

    // The drag changed the view of the model (pixels right of the 300 px panel).
    let changed_model =
        before.enumerate_pixels().filter(|(x, y, p)| *x > 300 && **p != *after.get_pixel(*x, *y)).count();
    eprintln!("window test: {changed_model} pixels of the 3D view changed after the drag");
    assert!(changed_model > 5000, "drag changed only {changed_model} pixels");

    // Key 3 switched to Split: the DQS label's bright text appears in the upper right half of
    // the 3D view, where the single view had only background.
    let split = image::open(out.join("shot-split.png")).unwrap().to_rgb8();
    let label_pixels = |img: &image::RgbImage| {
        (800..1200)
            .flat_map(|x| (0..45).map(move |y| (x, y)))
            .filter(|&(x, y)| img.get_pixel(x, y).0.iter().all(|&c| c > 220))
            .count()
    };
    let (before_label, split_label) = (label_pixels(&after), label_pixels(&split));
    eprintln!("window test: label pixels in the right half's top band: {before_label} before, {split_label} in Split");
    assert!(split_label > before_label + 30, "Split view (key 3) shows no DQS label");
    // Space paused the animation: the 3D view holds still.
    let pa = image::open(out.join("shot-paused-a.png")).unwrap().to_rgb8();
    let pb = image::open(out.join("shot-paused-b.png")).unwrap().to_rgb8();
    let still = pa.enumerate_pixels().filter(|(x, y, p)| *x > 300 && *y < 700 && **p != *pb.get_pixel(*x, *y)).count();
    eprintln!("window test: {still} pixels changed while paused");
    assert!(still < 50, "the animation kept running after space: {still} pixels changed");
    assert!(log.contains("first frame presented") && !log.contains("panicked"), "viewer log: {log}");
}

/// The 3D view between the panels, in the 1280×800 window (the left panel ends near 260 px,
/// the Metaballs panel starts near 1022 px, the timeline near 735 px).
fn view_pixels(img: &image::RgbImage) -> impl Iterator<Item = (u32, u32, &image::Rgb<u8>)> {
    img.enumerate_pixels().filter(|(x, y, _)| (280..1000).contains(x) && *y < 720)
}

fn view_diff(a: &image::RgbImage, b: &image::RgbImage) -> usize {
    view_pixels(a).filter(|(x, y, p)| **p != *b.get_pixel(*x, *y)).count()
}

/// Pixels of the 3D view in the metaballs' clay colour.
fn clay_pixels(img: &image::RgbImage) -> usize {
    view_pixels(img).filter(|(_, _, p)| p.0[0] as i32 > p.0[2] as i32 + 50 && p.0[1] as i32 > p.0[2] as i32).count()
}

#[test]
fn metaballs_panel_sliders_change_the_surface_in_a_real_window() {
    let Some((out, log)) = run_window_script("window_metaballs.sh", "window-metaballs") else { return };
    let shot = |name: &str| image::open(out.join(format!("mb-{name}.png"))).unwrap().to_rgb8();
    let (moving_a, moving_b) = (shot("moving-a"), shot("moving-b"));
    let (paused_a, paused_b) = (shot("paused-a"), shot("paused-b"));
    let (one, coarse) = (shot("one-blob"), shot("coarse"));
    // The blobs move on their own, and the pause checkbox stops them: any later change is
    // the sliders' doing.
    let moved = view_diff(&moving_a, &moving_b);
    let still = view_diff(&paused_a, &paused_b);
    eprintln!("metaballs window: {moved} px moved unpaused, {still} px while paused");
    assert!(moved > 2000, "the blobs are not animating: {moved} px changed");
    assert!(still < 50, "the blobs kept moving after pause: {still} px changed");
    // Twelve blobs cover much of the view; the blobs slider at its left end leaves one.
    let (many, single) = (clay_pixels(&paused_b), clay_pixels(&one));
    eprintln!("metaballs window: clay pixels {many} with 12 blobs, {single} with 1");
    assert!(many > 20_000, "12 blobs cover only {many} px");
    assert!(single > 1_000 && single * 3 < many, "blobs slider: {many} → {single} px");
    // The resolution slider at 16 points per axis facets the same blob: the picture changes,
    // the blob stays about as large.
    let faceted = view_diff(&one, &coarse);
    let coarse_clay = clay_pixels(&coarse);
    eprintln!("metaballs window: resolution slider changed {faceted} px; clay {single} → {coarse_clay}");
    assert!(faceted > 300, "resolution slider changed only {faceted} px");
    assert!(coarse_clay * 2 > single && coarse_clay < single * 2, "the coarse blob is not the same blob");
    // The GPU path draws the same blob (its normals come from the grid, so shading differs a
    // little): about the same clay area, and not the CPU picture pixel for pixel.
    let gpu = shot("gpu");
    let gpu_clay = clay_pixels(&gpu);
    let gpu_diff = view_diff(&coarse, &gpu);
    eprintln!("metaballs window: GPU path clay {gpu_clay} px, {gpu_diff} px differ from the CPU path");
    // Grid normals shade differently from the CPU's analytic ones: a still-drawn CPU mesh fails.
    assert!(gpu_diff > 200, "the GPU path shows the CPU picture: {gpu_diff} px differ");
    assert!(
        gpu_clay * 10 > coarse_clay * 8 && gpu_clay * 10 < coarse_clay * 12,
        "GPU path: {gpu_clay} vs {coarse_clay} px"
    );
    // The slice view appears under its checkbox in the panel: a heat map (warm inside the blob,
    // blue outside) and a white isoline where the panel had only its dark background.
    let slice = shot("slice");
    let rect = std::fs::read_to_string(out.join("slice-rect.txt")).unwrap();
    let v: Vec<u32> = rect.split_whitespace().skip(1).map(|t| t.parse().unwrap()).collect();
    let (x0, y0) = (v[0], v[1] + v[3] + 30);
    let area = |img: &image::RgbImage, test: &dyn Fn(&[u8; 3]) -> bool| {
        (x0..(x0 + 200).min(1279))
            .flat_map(|x| (y0..(y0 + 200).min(799)).map(move |y| (x, y)))
            .filter(|&(x, y)| test(&img.get_pixel(x, y).0))
            .count()
    };
    let blue = |p: &[u8; 3]| p[2] as i32 > p[0] as i32 + 40;
    let white = |p: &[u8; 3]| p.iter().all(|&c| c > 200);
    let (blue_before, blue_after) = (area(&gpu, &blue), area(&slice, &blue));
    let (white_after, warm_after) = (area(&slice, &white), area(&slice, &|p: &[u8; 3]| p[0] as i32 > p[2] as i32 + 60));
    eprintln!(
        "metaballs window: slice view blue {blue_before} → {blue_after}, warm {warm_after}, isoline {white_after} px"
    );
    assert!(blue_after > 5000 && blue_before < 500, "no heat map under the slice checkbox");
    assert!(warm_after > 50 && white_after > 20, "the slice shows no inside or no isoline");
    assert!(!log.contains("panicked") && !log.contains("GPU error"), "viewer log: {log}");
}
