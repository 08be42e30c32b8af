//! A real window under Xvfb: the viewer starts and animates, pauses, and mouse drags turn the
//! model exactly as the arcball predicts (checked against headless renders of the same pose);
//! the Metaballs panel's controls change the surface; keys work without a window manager or a
//! click; O opens sinew's own "Open file" window where no portal answers; a motion trail
//! (`--trail`) is on screen where the headless render puts it. Runs the
//! scripts/window_*.sh scripts, which share one harness (scripts/window_lib.sh: a private Xvfb,
//! xdotool, ImageMagick's import, and waits on the viewer's log instead of fixed sleeps); the
//! Rust side of it is tests/common/window.rs.

mod common;
#[path = "common/window.rs"]
mod harness;

use glam::{Quat, Vec3};
use harness::{mismatch, parse_log, parse_view, read_log, run_window_script, view_changes, view_pixels_of};

/// The camera turn a drag from `a` to `b` (pixels in a `w`×`h` view) should make, written out
/// here from Shoemake's paper rather than taken from `sinew::camera`: both points go onto the
/// unit sphere that fills the view's shorter side, and the turn is q = [p₁ × p₂, p₁ · p₂]
/// (twice the arc between them). The surface point under the cursor follows the cursor, so
/// the camera (camera-to-world rotation R) turns the other way: R' = R · q⁻¹. With an `axis`
/// (a Shift-drag) both points are first projected onto the plane across it.
fn predicted_turn(a: (f32, f32), b: (f32, f32), size: (f32, f32)) -> Quat {
    predicted_turn_about(a, b, size, None)
}

fn predicted_turn_about(a: (f32, f32), b: (f32, f32), (w, h): (f32, f32), axis: Option<Vec3>) -> Quat {
    let on_sphere = |(x, y): (f32, f32)| {
        let s = w.min(h);
        let (u, v) = ((2.0 * x - w) / s, (h - 2.0 * y) / s);
        let r2 = u * u + v * v;
        assert!(r2 < 1.0, "the test's drags stay inside the arcball");
        Vec3::new(u, v, (1.0 - r2).sqrt())
    };
    let (mut p1, mut p2) = (on_sphere(a), on_sphere(b));
    if let Some(axis) = axis {
        p1 = (p1 - axis * p1.dot(axis)).normalize();
        p2 = (p2 - axis * p2.dot(axis)).normalize();
    }
    let c = p1.cross(p2);
    Quat::from_xyzw(c.x, c.y, c.z, p1.dot(p2)).normalize()
}

#[test]
fn window_drags_turn_the_model_as_the_arcball_predicts() {
    let model_path = common::asset(sinew::assets::TENTACLE_MODEL);
    let Some((out, log)) = run_window_script("window_test.sh", "window", &[model_path.to_str().unwrap()]) else {
        return;
    };
    let shot = |name: &str| harness::shot(&out, &format!("shot-{name}"));
    let wl = parse_log(&log);
    let view = wl.view;
    let [vx, vy, vw, vh] = view;
    eprintln!("window test: 3D view at {view:?}, paused at clip {} t = {} s", wl.clip, wl.time);
    assert!(vw > 400 && vh > 400, "the 3D view is {vw}×{vh}");
    assert!(!log.contains("GPU error") && !log.contains("panicked"), "viewer log: {log}");

    // Already moving: with no input the animation changes the 3D view.
    let animated = view_changes(&shot("before"), &shot("moving"), view);
    eprintln!("window test: {animated} px of the 3D view changed with no input (animation)");
    assert!(animated > 500, "the model is not moving: {animated} px changed");
    // Paused: two shots without input are the same picture, so what changes later is input.
    let (paused, paused_b) = (shot("paused-a"), shot("paused-b"));
    let still = view_changes(&paused, &paused_b, view);
    assert_eq!(still, 0, "{still} px of the 3D view changed while paused with no input");

    // Paused and untouched, the viewer sleeps: under 5% of one core over 5 s.
    let idle = std::fs::read_to_string(out.join("idle-cpu.txt")).unwrap();
    let v: Vec<f64> = idle.split_whitespace().map(|t| t.parse().unwrap()).collect();
    let share = v[0] / v[1] / v[2];
    eprintln!("window test: paused and untouched, the viewer used {:.1}% of one core", share * 100.0);
    assert!(share < 0.05, "a paused viewer keeps {:.0}% of a core busy", share * 100.0);

    // Headless renders of the paused pose at the view's size, from the starting camera and
    // from the cameras the drags should lead to.
    let gpu = common::gpu().expect("the window test found a GPU, so headless must too");
    let model = sinew::model::Model::load(&model_path).unwrap();
    let mut pose = model.instance();
    pose.pose_at(&model.scene, Some(wl.clip), wl.time, sinew::anim::sample::RotationBlend::Slerp);
    let mut renderer = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, &model.scene, &model.bounds);
    let opts = sinew::headless::RenderOptions { width: vw, height: vh, ..Default::default() };
    let home = opts.camera(&model);
    let mut render = |rotation: Quat| {
        let mut camera = home.clone();
        camera.rotation = rotation;
        sinew::headless::render_with_camera(&gpu, &mut renderer, &model, &pose, &opts, &camera)
    };
    let start = render(home.rotation);
    let m_start = mismatch(&paused, view, &start);
    eprintln!(
        "window test: paused window vs headless at the same time and camera: {:.2}% of the view differs",
        m_start * 100.0
    );
    assert!(m_start < 0.002, "the window does not show what headless renders: {:.2}% differ", m_start * 100.0);

    // The drags as scripts/window_test.sh makes them: from the view's centre, 120 px right,
    // then (after R) 100 px down; the viewer takes positions relative to the view.
    let centre = ((vw / 2) as f32, ((vy + vh / 2) - vy) as f32);
    let size = (vw as f32, vh as f32);
    let cases = [
        ("yaw", "a horizontal drag to the right", (centre.0 + 120.0, centre.1)),
        ("pitch", "a vertical drag down", (centre.0, centre.1 + 100.0)),
    ];
    assert_eq!(
        wl.drags.len(),
        3,
        "exactly the three drags in the 3D view turn the camera (not the one from the panel)"
    );
    for (k, (name, what, end)) in cases.into_iter().enumerate() {
        let q = predicted_turn(centre, end, size);
        let (axis, angle) = q.to_axis_angle();
        let expected = (home.rotation * q.inverse()).normalize();
        let opposite = (home.rotation * q).normalize();
        // The camera the viewer logged is the one predicted (the sign of a quaternion is free).
        let logged = wl.drags[k];
        assert!(logged.dot(expected).abs() > 0.9999, "{what}: camera {logged:?}, expected {expected:?}");
        let after = shot(name);
        let (m_expected, m_opposite, m_none) = (
            mismatch(&after, view, &render(expected)),
            mismatch(&after, view, &render(opposite)),
            mismatch(&after, view, &start),
        );
        eprintln!(
            "window test: {what} (turn {:.1}° about {axis:.2}): differs from the predicted view by {:.2}%, from the opposite turn by {:.2}%, from no turn by {:.2}%",
            angle.to_degrees(),
            m_expected * 100.0,
            m_opposite * 100.0,
            m_none * 100.0
        );
        // A horizontal drag turns about the view's vertical axis, a vertical one about its
        // horizontal axis.
        let main = if k == 0 { axis.y.abs() } else { axis.x.abs() };
        assert!(main > 0.99, "{what}: turn axis {axis}");
        assert!(m_expected < 0.002, "{what}: the window differs from the predicted view by {:.2}%", m_expected * 100.0);
        assert!(m_opposite > 0.03 && m_none > 0.03, "{what}: the turn is too small to tell its direction");
    }
    // A Shift-drag down and to the right turns about the vertical axis only: the picture is the
    // pure yaw of the constrained points, not the free turn of the same drag.
    let end = (centre.0 + 120.0, centre.1 + 45.0);
    let q = predicted_turn_about(centre, end, size, Some(Vec3::Y));
    let free = predicted_turn(centre, end, size);
    let (expected, unconstrained) =
        ((home.rotation * q.inverse()).normalize(), (home.rotation * free.inverse()).normalize());
    assert!(wl.drags[2].dot(expected).abs() > 0.9999, "Shift-drag: camera {:?}, expected {expected:?}", wl.drags[2]);
    let after = shot("shift-yaw");
    let (m_axis, m_free) = (mismatch(&after, view, &render(expected)), mismatch(&after, view, &render(unconstrained)));
    eprintln!(
        "window test: Shift-drag (turn {:.1}° about Y): {:.2}% off the one-axis view, {:.2}% off the free turn",
        q.to_axis_angle().1.to_degrees(),
        m_axis * 100.0,
        m_free * 100.0
    );
    assert!(m_axis < 0.002 && m_free > 0.02, "the Shift-drag is not a turn about the vertical axis");
    // Mid-drag the arcball circle and the drag arc (orange) are drawn over the view.
    let arc = view_pixels_of(&shot("dragging"), view, |p| p[0] > 230 && (170..210).contains(&p[1]) && p[2] < 90);
    eprintln!("window test: {arc} px of the drag arc drawn mid-drag");
    assert!(arc > 60, "no drag arc while dragging ({arc} px)");
    assert_eq!(view_pixels_of(&paused, view, |p| p[0] > 230 && (170..210).contains(&p[1]) && p[2] < 90), 0);

    // R returned to the starting camera; a drag that starts on the panel left it there.
    for name in ["reset", "panel-drag"] {
        let changed = view_changes(&paused, &shot(name), view);
        eprintln!("window test: {name}: {changed} px of the 3D view differ from the paused start");
        assert_eq!(changed, 0, "{name}: the 3D view changed");
    }

    // H showed the help overlay over the view, listing every row of the key table the handler
    // uses; ? hid it again and left the view as it was.
    let (help_on, help_off) = (shot("help-on"), shot("help-off"));
    let covered = view_changes(&paused, &help_on, view);
    eprintln!("window test: the help overlay changed {covered} px of the 3D view");
    assert!(covered > 20_000, "H shows no overlay ({covered} px changed)");
    assert_eq!(view_changes(&paused, &help_off, view), 0, "? did not hide the overlay");
    let listed: Vec<&str> = log.lines().filter_map(|l| l.strip_prefix("sinew: help row ")).collect();
    for b in sinew::controls::KEYS {
        let keys = b.keys.iter().map(|k| k.label()).collect::<Vec<_>>().join(" / ");
        assert!(
            listed.contains(&format!("{keys} | {}", b.what).as_str()),
            "the overlay does not list {keys}: {listed:?}"
        );
    }
    assert!(log.contains("sinew: help hidden"), "the overlay did not close");
    // P saved the 3D view: the same size as the view, and (paused) the same picture as the
    // view in the screenshot taken after it.
    let saved: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.file_name().unwrap().to_string_lossy().starts_with("sinew-") && p.extension().is_some_and(|x| x == "png")
        })
        .collect();
    assert_eq!(saved.len(), 1, "P saved {} PNGs: {saved:?}", saved.len());
    let png = image::open(&saved[0]).unwrap().to_rgba8();
    assert_eq!(png.dimensions(), (vw, vh), "the screenshot is not the 3D view's size");
    let m_png = mismatch(&shot("after-p"), view, &png);
    eprintln!(
        "window test: P saved {} ({}×{}), {:.3}% off the view on screen",
        saved[0].display(),
        vw,
        vh,
        m_png * 100.0
    );
    assert!(m_png < 0.002, "the saved PNG differs from the 3D view by {:.2}%", m_png * 100.0);

    // Key 3 switched to Split: the DQS label's bright text appears in the upper right half of
    // the 3D view, where the single view had only background.
    let split = shot("split");
    let label_pixels = |img: &image::RgbImage| {
        (vx + vw / 2 + 20..vx + vw - 20)
            .flat_map(|x| (vy..vy + 45).map(move |y| (x, y)))
            .filter(|&(x, y)| img.get_pixel(x, y).0.iter().all(|&c| c > 220))
            .count()
    };
    let (before_label, split_label) = (label_pixels(&paused), label_pixels(&split));
    eprintln!("window test: label pixels in the right half's top band: {before_label} before, {split_label} in Split");
    assert!(split_label > before_label + 30, "Split view (key 3) shows no DQS label");
    // After a resize and back, playing again: frames still come and change.
    let resumed = view_changes(&shot("resized-a"), &shot("resized-b"), view);
    eprintln!("window test: after the resize, {resumed} px changed while playing");
    assert!(resumed > 500, "no new frames after a resize: {resumed} px changed");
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
    let Some((out, log)) = run_window_script("window_metaballs.sh", "window-metaballs", &[]) else { return };
    let shot = |name: &str| harness::shot(&out, &format!("mb-{name}"));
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
    eprintln!("metaballs window: slice view blue {blue_before} → {blue_after} px");
    assert!(blue_after > 5000 && blue_before < 500, "no heat map under the slice checkbox");
    // The z slider sweeps the slice through the grid: some heights cut the blob (warm inside,
    // a white isoline), and the picture changes with the height.
    let warm = |p: &[u8; 3]| p[0] as i32 > p[2] as i32 + 60;
    let sweep: Vec<image::RgbImage> = (1..=5).map(|k| shot(&format!("slice-{k}"))).collect();
    let cuts: Vec<(usize, usize)> = sweep.iter().map(|img| (area(img, &warm), area(img, &white))).collect();
    eprintln!("metaballs window: slice sweep (warm px, isoline px) per height: {cuts:?}");
    assert!(cuts.iter().any(|&(w, i)| w > 50 && i > 20), "no height of the slice shows the blob and its isoline");
    assert!(cuts.iter().any(|c| *c != cuts[0]), "the z slider does not move the slice");
    assert!(!log.contains("panicked") && !log.contains("GPU error"), "viewer log: {log}");
    // Started without a file, the viewer opened the project's character.
    assert!(log.contains(&format!("sinew: model {}", sinew::assets::DEFAULT_MODEL)), "viewer log: {log}");
}

#[test]
fn watch_reloads_a_changed_file_and_keeps_the_last_good_one() {
    let (first, second) = (common::asset(sinew::assets::TENTACLE_MODEL), common::asset(sinew::assets::TWIST_MODEL));
    let Some((out, log)) =
        run_window_script("window_watch.sh", "window-watch", &[first.to_str().unwrap(), second.to_str().unwrap()])
    else {
        return;
    };
    let shot = |name: &str| harness::shot(&out, &format!("watch-{name}"));
    let (a, b, c) = (shot("a"), shot("b"), shot("c"));
    let wl = parse_log(&log);
    let view = wl.view;
    assert!(log.contains("sinew: reloaded") && log.contains("sinew: refused reload"), "viewer log: {log}");
    assert!(!log.contains("panicked") && !log.contains("GPU error"), "viewer log: {log}");
    // The new model is on screen, from the camera the first one had (a reload keeps the view),
    // at the paused time (clamped to its clip): the headless render of exactly that.
    let gpu = common::gpu().expect("the window test found a GPU, so headless must too");
    let old = sinew::model::Model::load(&first).unwrap();
    let new = sinew::model::Model::load(&second).unwrap();
    let mut new_pose = new.instance();
    let t = wl.time.min(new.scene.clips[0].duration);
    new_pose.pose_at(&new.scene, Some(0), t, sinew::anim::sample::RotationBlend::Slerp);
    let opts = sinew::headless::RenderOptions { width: view[2], height: view[3], ..Default::default() };
    let camera = opts.camera(&old);
    let mut renderer = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, &new.scene, &new.bounds);
    let want = sinew::headless::render_with_camera(&gpu, &mut renderer, &new, &new_pose, &opts, &camera);
    let (changed, m_new) = (view_changes(&a, &b, view), mismatch(&b, view, &want));
    eprintln!("watch: the reload changed {changed} px; {:.2}% off the new model from the kept camera", m_new * 100.0);
    assert!(changed > 5000, "the reload did not change the picture ({changed} px)");
    assert!(
        m_new < 0.005,
        "after the reload the view is not the new model from the old camera ({:.2}%)",
        m_new * 100.0
    );
    // The broken file: the 3D view keeps the last good model, and the red banner shows in the
    // left panel.
    assert_eq!(view_changes(&b, &c, view), 0, "a refused reload changed the 3D view");
    let banner =
        |img: &image::RgbImage| view_pixels_of(img, [0, 0, view[0], 300], |p| p[0] > 90 && p[1] < 50 && p[2] < 50);
    eprintln!("watch: banner pixels {} before, {} after the broken file", banner(&b), banner(&c));
    assert!(banner(&b) == 0 && banner(&c) > 500, "no red banner for the refused reload");
    // The large file loaded on a worker thread: the window kept drawing (and animating) while
    // it loaded, and then showed it.
    let last = log.lines().rfind(|l| l.starts_with("sinew: load of")).expect("no load logged");
    let nums: Vec<f64> = last.split_whitespace().filter_map(|t| t.parse().ok()).collect();
    let (seconds, frames) = (nums[0], nums[1]);
    eprintln!("watch: the 1 000 000-triangle reload took {seconds:.2} s, {frames} frames drawn meanwhile");
    assert!(seconds > 0.2, "the large load took only {seconds} s: too quick to show anything");
    assert!(frames >= 3.0, "the window stopped while the large file loaded ({frames} frames in {seconds:.2} s)");
    assert_eq!(log.matches("sinew: reloaded").count(), 2, "the large file was not shown");
    assert!(view_changes(&c, &shot("d"), view) > 2000, "the large model is not on screen");
}

#[test]
fn settings_persist_and_a_corrupt_file_gives_the_defaults() {
    let model = common::asset(sinew::assets::TENTACLE_MODEL);
    let Some((out, _)) = run_window_script("window_settings.sh", "window-settings", &[model.to_str().unwrap()]) else {
        return;
    };
    let log = |n: u32| read_log(&out.join(format!("viewer-{n}.log")));
    for n in 1..=3 {
        let l = log(n);
        assert!(l.contains("first frame presented") && !l.contains("panicked"), "run {n}: {l}");
        assert!(l.contains("sinew: settings saved"), "run {n} did not save its settings on Esc: {l}");
    }
    // Run 1 starts from nothing (LBS) and picks Split; run 2 starts in Split; run 3 finds the
    // file corrupt, says so, and starts from the defaults.
    assert!(log(1).contains("settings skinning=LBS"), "{}", log(1));
    assert!(log(2).contains("settings skinning=Split"), "{}", log(2));
    assert!(log(3).contains("are not valid") && log(3).contains("settings skinning=LBS"), "{}", log(3));
    // The MSAA button clicked in run 1 switched the view to 1× at once and was remembered.
    assert!(log(1).contains("sinew: MSAA 1x"), "the MSAA button did nothing: {}", log(1));
    assert!(log(2).contains("msaa=1") && log(2).contains("1x MSAA"), "1× MSAA not remembered: {}", log(2));
    assert!(log(3).contains("msaa=4"), "{}", log(3));
    // The pictures agree: the Split labels are on screen in run 2 only.
    let shot = |n: u32| harness::shot(&out, &format!("settings-{n}"));
    let wl = parse_view(&log(2));
    let [vx, vy, vw, _] = wl;
    let label = |img: &image::RgbImage| {
        (vx + vw / 2 + 20..vx + vw - 20)
            .flat_map(|x| (vy..vy + 45).map(move |y| (x, y)))
            .filter(|&(x, y)| img.get_pixel(x, y).0.iter().all(|&c| c > 220))
            .count()
    };
    let (l1, l2, l3) = (label(&shot(1)), label(&shot(2)), label(&shot(3)));
    eprintln!("settings: DQS label pixels per run: {l1}, {l2}, {l3}");
    assert!(l1 == 0 && l2 > 30 && l3 == 0, "Split remembered in run 2 only: {l1}, {l2}, {l3}");
}

/// The Rig check list in a real window: a click on a finding about vertices highlights them
/// in the 3D view (highlight-coloured dots appear there), a second click clears them.
#[test]
fn rig_check_click_highlights_the_vertices_and_a_second_click_clears_them() {
    use sinew::check::rig::{Defect, rig};
    let dir = common::temp_dir("window-rig-model");
    let model = dir.join("unweighted.glb");
    std::fs::write(&model, rig(Some(Defect::UnweightedVertex))).unwrap();
    let Some((out, log)) = run_window_script("window_rig.sh", "window-rig", &[model.to_str().unwrap()]) else {
        return;
    };
    let view = parse_view(&log);
    let shot = |name: &str| harness::shot(&out, &format!("rig-{name}"));
    let hot = |img: &image::RgbImage| view_pixels_of(img, view, |p| sinew::highlight::is_highlight_pixel(*p));
    let (open, on, off) = (hot(&shot("open")), hot(&shot("on")), hot(&shot("off")));
    eprintln!("rig window: highlight pixels in the 3D view: {open} open, {on} clicked, {off} clicked again");
    assert!(log.contains("sinew: highlight 16 vertices"), "viewer log: {log}");
    assert_eq!(open, 0, "highlight pixels before any click");
    // 16 dots of radius 3.5 px: ~600 px (fewer where dots overlap at the ring's sides).
    assert!(on > 16 * 12, "only {on} highlight pixels after the click");
    assert_eq!(off, 0, "the second click left {off} highlight pixels");
    assert!(!log.contains("panicked") && !log.contains("GPU error"), "viewer log: {log}");
}

/// Under bare Xvfb (no window manager) the viewer takes the keyboard focus itself: H, pressed
/// with no focus given and no click, shows the help overlay.
#[test]
fn keys_work_without_a_window_manager_or_a_click() {
    let model = common::asset(sinew::assets::TENTACLE_MODEL);
    let Some((out, log)) = run_window_script("window_focus.sh", "window-focus", &[model.to_str().unwrap()]) else {
        return;
    };
    assert!(!log.contains("panicked") && !log.contains("GPU error"), "viewer log: {log}");
    assert!(log.contains("sinew: took the keyboard focus"), "the viewer did not take the focus: {log}");
    assert!(log.contains("sinew: help shown"), "H did not reach the viewer: {log}");
    let shot = |name: &str| harness::shot(&out, &format!("focus-{name}"));
    let view = parse_view(&log);
    let covered = view_changes(&shot("before"), &shot("help"), view);
    eprintln!("focus: H without a click changed {covered} px of the 3D view (the overlay)");
    assert!(covered > 20_000, "no overlay on screen ({covered} px changed)");
}

/// O opens sinew's own "Open file" window where the native dialog is unavailable (bare Xvfb: no
/// desktop portal), saying why; a typed path and Enter open that model, and the letters typed
/// into the field (h, r, …) did not act as keys: the new model is shown from the camera the
/// drag left, exactly as headless renders it.
#[test]
fn open_dialog_falls_back_and_typing_a_path_opens_it() {
    let (first, second) = (common::asset(sinew::assets::TENTACLE_MODEL), common::asset(sinew::assets::TWIST_MODEL));
    let Some((out, log)) =
        run_window_script("window_open.sh", "window-open", &[first.to_str().unwrap(), second.to_str().unwrap()])
    else {
        return;
    };
    assert!(!log.contains("panicked") && !log.contains("GPU error"), "viewer log: {log}");
    let shown = log.lines().position(|l| l.starts_with("sinew: open dialog shown: ")).expect("no open dialog");
    let why = &log.lines().nth(shown).unwrap()["sinew: open dialog shown: ".len()..];
    eprintln!("open: the native dialog is unavailable: {why}");
    assert!(log.contains("native file dialog unavailable") && why.len() > 10, "no reason given: {log}");
    let opened = log.lines().position(|l| l.starts_with("sinew: opened ")).expect("the typed path was not opened");
    assert!(log.lines().nth(opened).unwrap().ends_with("rh-second.glb"), "{log}");
    let typed: Vec<&str> =
        log.lines().skip(shown).take(opened - shown).filter(|l| l.starts_with("sinew: key action")).collect();
    assert!(typed.is_empty(), "keys typed into the path field acted: {typed:?}");
    assert!(!log.contains("sinew: help shown"), "typing h into the field toggled the help");
    // The dialog was on screen where its path field was logged.
    // Where the field was last logged (the window settles its size over its first frames).
    let field = log.lines().rfind(|l| l.starts_with("sinew: widget open-path ")).unwrap();
    let r: Vec<f32> = field.split_whitespace().skip(3).map(|t| t.parse().unwrap()).collect();
    let shot = |name: &str| harness::shot(&out, &format!("open-{name}"));
    let field_rect = [r[0] as u32, r[1] as u32, r[2] as u32, r[3] as u32];
    let drawn = view_changes(&shot("before"), &shot("dialog"), field_rect);
    let typed_px = view_changes(&shot("dialog"), &shot("typed"), field_rect);
    eprintln!("open: the path field {field_rect:?}: {drawn} px drawn, {typed_px} px changed by typing");
    assert!(drawn > 500 && typed_px > 100, "the dialog's path field is not on screen");
    // The new model, paused, from the dragged camera: the headless render of exactly that.
    let view = parse_view(&log);
    let drag = log.lines().rfind(|l| l.starts_with("sinew: camera rotation")).expect("no drag logged");
    let q: Vec<f32> = drag.split_whitespace().skip(3).map(|t| t.parse().unwrap()).collect();
    let pause = log.lines().rfind(|l| l.starts_with("sinew: paused")).unwrap();
    let p: Vec<&str> = pause.split_whitespace().collect();
    let (clip, time): (usize, f32) = (p[3].parse().unwrap(), p[5].parse().unwrap());
    let gpu = common::gpu().expect("the window test found a GPU, so headless must too");
    let new = sinew::model::Model::load(&second).unwrap();
    let mut new_pose = new.instance();
    new_pose.pose_at(&new.scene, Some(clip), time, sinew::anim::sample::RotationBlend::Slerp);
    let opts = sinew::headless::RenderOptions { width: view[2], height: view[3], ..Default::default() };
    let mut camera = opts.camera(&new);
    camera.rotation = Quat::from_xyzw(q[0], q[1], q[2], q[3]);
    let mut renderer = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, &new.scene, &new.bounds);
    let want = sinew::headless::render_with_camera(&gpu, &mut renderer, &new, &new_pose, &opts, &camera);
    let mut home = camera.clone();
    home.rotation = opts.camera(&new).rotation;
    let unturned = sinew::headless::render_with_camera(&gpu, &mut renderer, &new, &new_pose, &opts, &home);
    let after = shot("after");
    let (m_want, m_home) = (mismatch(&after, view, &want), mismatch(&after, view, &unturned));
    eprintln!(
        "open: the opened model differs {:.2}% from headless at the dragged camera, {:.2}% from the reset camera",
        m_want * 100.0,
        m_home * 100.0
    );
    assert!(m_want < 0.005, "the view is not the opened model from the kept camera ({:.2}%)", m_want * 100.0);
    assert!(m_home > 0.01, "the drag was too small to tell a reset");
}

#[test]
fn the_window_shows_the_motion_trail_where_the_headless_render_puts_it() {
    let model_path = common::asset(sinew::assets::DEFAULT_MODEL);
    let args = [model_path.to_str().unwrap(), "hand.R"];
    let Some((out, log)) = run_window_script("window_trail.sh", "window-trail", &args) else { return };
    let wl = parse_log(&log);
    let [_, _, vw, vh] = wl.view;
    let shot = harness::shot(&out, "trail-paused");
    // The headless picture of the paused pose from the starting camera, with the right hand's
    // trail over the clip the window plays, sampled as `render --trail` samples it.
    let gpu = common::gpu().expect("the window test found a GPU, so headless must too");
    let model = sinew::model::Model::load(&model_path).unwrap();
    let scene = &model.scene;
    let node = scene.nodes.iter().position(|n| n.name == "hand.R").unwrap();
    let clip = &scene.clips[wl.clip];
    let slerp = sinew::anim::sample::RotationBlend::Slerp;
    let mut pose = model.instance();
    pose.pose_at(scene, Some(wl.clip), wl.time, slerp);
    let spec = sinew::motion::trail::TrailSpec { nodes: vec![node], window: None, fps: 30.0 };
    let mut scratch = model.instance();
    let mut at = |t: f32, i: &mut sinew::instance::Instance| i.pose_at(scene, Some(wl.clip), t, slerp);
    let trails = sinew::motion::trail::sample(scene, Some(clip), &spec, (0.0, clip.duration), &mut at, &mut scratch);
    let mut renderer = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, scene, &model.bounds);
    let opts = sinew::headless::RenderOptions { width: vw, height: vh, trails, ..Default::default() };
    let with = sinew::headless::render_image(&gpu, &mut renderer, &model, &pose, &opts);
    let plain_opts = sinew::headless::RenderOptions { width: vw, height: vh, ..Default::default() };
    let plain = sinew::headless::render_image(&gpu, &mut renderer, &model, &pose, &plain_opts);
    // Where the trail is: the pixels the trail changes in the headless pictures.
    let trail_px: Vec<(u32, u32)> = with
        .enumerate_pixels()
        .filter(|(x, y, p)| p.0[..3].iter().zip(&plain.get_pixel(*x, *y).0[..3]).any(|(a, b)| a.abs_diff(*b) > 40))
        .map(|(x, y, _)| (x, y))
        .collect();
    let m = mismatch(&shot, wl.view, &with);
    let m_plain = mismatch(&shot, wl.view, &plain);
    eprintln!(
        "window trail: {} trail px headless; window vs headless with the trail {:.3}% differ, without it {:.3}%",
        trail_px.len(),
        m * 100.0,
        m_plain * 100.0
    );
    assert!(trail_px.len() > 80, "the headless trail covers only {} px", trail_px.len());
    assert!(m < 0.002, "the window does not show the trail where headless puts it: {:.2}% differ", m * 100.0);
    // The trail's pixels are a small share of the view: what proves them on screen is that the
    // window matches the render with the trail better than the one without it.
    assert!(m_plain > m, "the trail is not on screen: the window matches the render without it as well");
    assert!(!log.contains("GPU error") && !log.contains("panicked"), "viewer log: {log}");
}

/// The fields after `prefix` of the last line of `log` that starts with it.
fn last_fields<'a>(log: &'a str, prefix: &str) -> Option<Vec<&'a str>> {
    log.lines().rfind(|l| l.starts_with(prefix)).map(|l| l[prefix.len()..].split_whitespace().collect())
}

fn nums(fields: &[&str]) -> Vec<f32> {
    fields.iter().map(|t| t.parse().unwrap_or_else(|_| panic!("not a number: {t} in {fields:?}"))).collect()
}

/// The IK handle of `name` as last logged (window pixels).
fn ik_handle(log: &str, name: &str) -> (f32, f32) {
    let v = nums(&last_fields(log, &format!("sinew: ik handle {name} ")).expect("no handle logged"));
    (v[0], v[1])
}

/// Every IK handle as last logged.
fn ik_handles(log: &str) -> Vec<(f32, f32)> {
    let mut last = std::collections::BTreeMap::new();
    for l in log.lines().filter_map(|l| l.strip_prefix("sinew: ik handle ")) {
        let f: Vec<&str> = l.split_whitespace().collect();
        last.insert(f[0].to_string(), (f[1].parse().unwrap(), f[2].parse().unwrap()));
    }
    last.into_values().collect()
}

/// The IK goal of `name` as last logged: pinned, and its target (world).
fn ik_goal(log: &str, name: &str) -> (bool, Vec3) {
    let f = last_fields(log, &format!("sinew: ik goal {name} ")).expect("no goal logged");
    let v = nums(&f[1..4]);
    (f[0] == "pinned", Vec3::new(v[0], v[1], v[2]))
}

/// [`mismatch`] leaving out the discs of `radius` px around `handles` (window pixels): the
/// handles are drawn in the window and not by `render`.
fn mismatch_without_handles(
    shot: &image::RgbImage,
    view: [u32; 4],
    render: &image::RgbaImage,
    handles: &[(f32, f32)],
    radius: f32,
) -> f64 {
    let [x0, y0, w, h] = view;
    let (mut bad, mut counted) = (0usize, 0usize);
    for y in 0..h {
        for x in 0..w {
            let (wx, wy) = ((x0 + x) as f32 + 0.5, (y0 + y) as f32 + 0.5);
            if handles.iter().any(|&(hx, hy)| (wx - hx).hypot(wy - hy) <= radius) {
                continue;
            }
            counted += 1;
            let (p, q) = (shot.get_pixel(x0 + x, y0 + y).0, render.get_pixel(x, y).0);
            if (0..3).any(|k| (p[k] as i32 - q[k] as i32).abs() > 24) {
                bad += 1;
            }
        }
    }
    bad as f64 / counted as f64
}

/// A pinhole written here in f64 from the camera's parameters (not its matrices): window
/// pixels of world point `p` in view `view`, and its depth along the camera's forward axis.
fn pinhole(c: &sinew::camera::Camera, [vx, vy, vw, vh]: [u32; 4], p: Vec3) -> (f64, f64, f64) {
    let q = c.rotation.as_dquat();
    let rel = p.as_dvec3() - c.eye().as_dvec3();
    let (x, y, z) = (rel.dot(q * glam::DVec3::X), rel.dot(q * glam::DVec3::Y), rel.dot(q * -glam::DVec3::Z));
    let (t, w, h) = ((c.fov_y as f64 * 0.5).tan(), vw as f64, vh as f64);
    (vx as f64 + (x / (z * t * w / h) + 1.0) * 0.5 * w, vy as f64 + (1.0 - y / (z * t)) * 0.5 * h, z)
}

/// IK handles in a real window: the right hand's handle is drawn on the hand; dragging it
/// 40 px right and 50 px up moves the goal on the plane through the hand facing the camera
/// (the f64 pinhole says where), and the window then shows what `sinew render --ik
/// hand.R=GOAL` renders headless at the same clip, time and camera (≤ 0.2% of the view's
/// pixels more than 24/255 off in a channel, the handles' discs left out), and not the
/// clip's own pose or the opposite goal; the press on the handle did not turn the camera,
/// and a drag on empty space then turns the camera and leaves the goal where it was.
#[test]
fn dragging_a_hand_handle_puts_the_hand_where_the_headless_ik_render_does() {
    let model_path = common::asset(sinew::assets::DEFAULT_MODEL);
    let (hand, other) = ("hand.R", "hand.L");
    let args = [model_path.to_str().unwrap(), hand, other];
    let Some((out, log)) = run_window_script("window_ik.sh", "window-ik", &args) else {
        return;
    };
    assert!(!log.contains("GPU error") && !log.contains("panicked"), "viewer log: {log}");
    let at = |name: &str| read_log(&out.join(format!("ik-{name}.log")));
    let (before, dragged, turned) = (at("before"), at("dragged"), at("turned"));
    let shot = |name: &str| harness::shot(&out, &format!("ik-{name}"));
    let view_of = |log: &str| {
        let v = nums(&last_fields(log, "sinew: view ").unwrap());
        [v[0] as u32, v[1] as u32, v[2] as u32, v[3] as u32]
    };
    let view = view_of(&dragged);
    assert_eq!(view, view_of(&before), "the 3D view moved between the shots");
    let paused = parse_log(&log);
    let (clip, time) = (paused.clip, paused.time);

    // The handle sits on the clip's hand, where the pinhole puts it.
    let model = sinew::model::Model::load(&model_path).unwrap();
    let scene = &model.scene;
    let node = sinew::ik::layer::find_node(scene, hand).unwrap();
    let mut pose = model.instance();
    pose.pose_at(scene, Some(clip), time, sinew::anim::sample::RotationBlend::Slerp);
    let hand_at = pose.globals[node].w_axis.truncate();
    let opts = sinew::headless::RenderOptions { width: view[2], height: view[3], ..Default::default() };
    let camera = opts.camera(&model);
    let (h0, h1) = (ik_handle(&before, hand), ik_handle(&dragged, hand));
    let (px, py, depth) = pinhole(&camera, view, hand_at);
    eprintln!("window ik: {hand}'s handle at {h0:?} px, the pinhole puts the hand at ({px:.1}, {py:.1})");
    assert!((h0.0 as f64 - px).abs() < 0.2 && (h0.1 as f64 - py).abs() < 0.2, "the handle is not on the hand");

    // The drag moved the goal 40 px right and 50 px up on the camera-facing plane, and pinned it.
    let (pinned, goal) = ik_goal(&dragged, hand);
    assert!(pinned, "the dragged goal is not pinned");
    let (gx, gy, gz) = pinhole(&camera, view, goal);
    eprintln!("window ik: goal {goal} at ({gx:.2}, {gy:.2}) px, depth {gz:.5} (the hand's {depth:.5})");
    assert!((gz - depth).abs() < 1e-4 * depth, "the goal left the plane facing the camera");
    assert!((gx - (px + 40.0)).abs() < 0.6 && (gy - (py - 50.0)).abs() < 0.6, "the goal is not under the cursor");
    assert!((h1.0 - h0.0 - 40.0).abs() < 0.6 && (h1.1 - h0.1 + 50.0).abs() < 0.6, "handle at {h1:?}");
    assert!(dragged.contains("sinew: ik press taken"), "the press was not the handle's");
    assert!(!dragged.contains("sinew: camera rotation"), "the press on the handle turned the camera");

    // The window against `sinew render --ik` at the logged goal, the clip's pose, and the
    // goal as far the other way.
    let render = |tag: &str, ik: Option<Vec3>| {
        let png = out.join(format!("render-{tag}.png"));
        let mut cmd = std::process::Command::new(common::sinew_bin());
        cmd.arg("render").arg(&model_path).arg("--out").arg(&png);
        cmd.args(["--size", &format!("{}x{}", view[2], view[3]), "--clip", &clip.to_string()]);
        cmd.args(["--time", &format!("{time:?}")]);
        if let Some(p) = ik {
            cmd.arg("--ik").arg(format!("{hand}={:?},{:?},{:?}", p.x, p.y, p.z));
        }
        let run = cmd.output().unwrap();
        assert!(run.status.success(), "sinew render: {}", String::from_utf8_lossy(&run.stderr));
        image::open(&png).unwrap().to_rgba8()
    };
    let handles = ik_handles(&dragged);
    let window = shot("dragged");
    let m = |img: &image::RgbaImage| mismatch_without_handles(&window, view, img, &handles, 14.0);
    let opposite = hand_at - (goal - hand_at);
    let (m_ik, m_clip, m_opposite) =
        (m(&render("ik", Some(goal))), m(&render("clip", None)), m(&render("opp", Some(opposite))));
    eprintln!(
        "window ik: the dragged window differs from `render --ik {hand}=goal` by {:.3}%, from the clip's pose by {:.3}%, from the opposite goal by {:.3}% ({} handles left out)",
        m_ik * 100.0,
        m_clip * 100.0,
        m_opposite * 100.0,
        handles.len()
    );
    assert!(m_ik < 0.002, "the window does not show the headless --ik pose: {:.3}% differ", m_ik * 100.0);
    assert!(m_clip > 0.002 && m_clip > 3.0 * m_ik, "the drag did not move the hand on screen");
    assert!(m_opposite > 0.002 && m_opposite > 3.0 * m_ik, "the opposite goal looks the same");

    // A drag on empty space turns the camera and leaves the goal.
    let q = nums(&last_fields(&turned, "sinew: camera rotation ").expect("the drag on empty space turned nothing"));
    let turned_to = Quat::from_xyzw(q[0], q[1], q[2], q[3]);
    assert!(turned_to.dot(camera.rotation).abs() < 0.9999, "the camera did not turn");
    assert_eq!(ik_goal(&turned, hand), (true, goal), "the drag on empty space moved the goal");
    let h2 = ik_handle(&turned, hand);
    assert!((h2.0 - h1.0).hypot(h2.1 - h1.1) > 3.0, "the pinned handle did not move with the camera");
    // And the turned window is the IK'd pose from the turned camera.
    let gpu = common::gpu().expect("the window test found a GPU, so headless must too");
    let request = sinew::ik::layer::IkRequest {
        goals: vec![sinew::ik::layer::Goal { joint: node, target: goal, weight: 1.0 }],
        ..Default::default()
    };
    pose.apply_ik(scene, &request, &mut Default::default()).unwrap();
    let mut renderer = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, scene, &model.bounds);
    let mut cam = camera.clone();
    cam.rotation = turned_to;
    let want = sinew::headless::render_with_camera(&gpu, &mut renderer, &model, &pose, &opts, &cam);
    let m_turned = mismatch_without_handles(&shot("turned"), view, &want, &ik_handles(&turned), 14.0);
    eprintln!(
        "window ik: after the drag on empty space, {:.3}% off the IK'd pose from the turned camera",
        m_turned * 100.0
    );
    assert!(m_turned < 0.002, "the turned view is not the IK'd pose from the turned camera");

    // A Shift-drag 40 px up takes the other hand's goal away along the view ray through it:
    // under the same pixel, 40 pixel-sizes (at its depth) farther.
    let deeper = at("deeper");
    let other_node = sinew::ik::layer::find_node(scene, other).unwrap();
    let start = pose.globals[other_node].w_axis.truncate();
    let (pinned, goal2) = ik_goal(&deeper, other);
    let (sx, sy, sz) = pinhole(&cam, view, start);
    let (gx, gy, gz) = pinhole(&cam, view, goal2);
    let pixel = 2.0 * (cam.fov_y as f64 * 0.5).tan() * sz / view[3] as f64;
    let moved = (goal2 - start).length() as f64;
    eprintln!(
        "window ik: the Shift-drag moved {other}'s goal {moved:.4} (40 px at its depth: {:.4}), from ({sx:.2}, {sy:.2}) to ({gx:.2}, {gy:.2}) px, depth {sz:.4} → {gz:.4}",
        40.0 * pixel
    );
    assert!(pinned && gz > sz, "the Shift-drag up did not take the goal away");
    assert!((moved - 40.0 * pixel).abs() < 0.02 * moved, "moved {moved}, expected {}", 40.0 * pixel);
    assert!((gx - sx).abs() < 0.6 && (gy - sy).abs() < 0.6, "the goal left its pixel");
    assert_eq!(ik_goal(&deeper, hand), (true, goal), "the Shift-drag moved the other goal");
    let mut after_turn = deeper.lines().skip(turned.lines().count());
    assert!(
        !after_turn.any(|l| l.starts_with("sinew: camera rotation")),
        "the Shift-drag on a handle turned the camera"
    );
    let request = sinew::ik::layer::IkRequest {
        goals: vec![
            sinew::ik::layer::Goal { joint: other_node, target: goal2, weight: 1.0 },
            sinew::ik::layer::Goal { joint: node, target: goal, weight: 1.0 },
        ],
        ..Default::default()
    };
    pose.pose_at(scene, Some(clip), time, sinew::anim::sample::RotationBlend::Slerp);
    pose.apply_ik(scene, &request, &mut Default::default()).unwrap();
    let want = sinew::headless::render_with_camera(&gpu, &mut renderer, &model, &pose, &opts, &cam);
    let m_deeper = mismatch_without_handles(&shot("deeper"), view, &want, &ik_handles(&deeper), 14.0);
    eprintln!("window ik: after the Shift-drag, {:.3}% off both hands' IK from the turned camera", m_deeper * 100.0);
    assert!(m_deeper < 0.002, "the window does not show both goals met");
}

/// The Springs and Expressions sections in a real window (scripts/window_springs.sh) on
/// `assets/sinew.vrm`: paused, then "spring bones" unticked, the window shows what `sinew
/// render --no-springs` renders at the paused time — over the whole view (≤ 0.2% of its pixels
/// more than 24/255 off every render pixel within 1 px: the view starts at a fractional pixel) and on the ponytail's and tail's pixels (those the springs move in the
/// headless renders with and without them, simulated here from 0 as `render` does), where the
/// shot with the springs on did not (over a quarter of them off); then a drag along an expression's slider
/// changes the face only where the headless render with that morph weight (each bound target at
/// weight × bind weight, the rule written out here) differs from the one without it: at most 10%
/// of the changed pixels lie outside that region (grown by 2 px).
#[test]
fn the_springs_and_expressions_panels_change_the_window_as_the_headless_render_does() {
    use sinew::instance::Instance;
    let model_path = common::asset("sinew.vrm");
    let model = sinew::model::Model::load(&model_path).unwrap();
    let scene = &model.scene;
    let vrm = scene.vrm.as_ref().expect("sinew.vrm has VRMC_vrm");
    let k = vrm.expressions.iter().position(|e| !e.morph_binds.is_empty()).expect("an expression with binds");
    let ks = k.to_string();
    let args = [model_path.to_str().unwrap(), ks.as_str()];
    let Some((out, log)) = run_window_script("window_springs.sh", "window-springs", &args) else { return };
    assert!(!log.contains("GPU error") && !log.contains("panicked"), "viewer log: {log}");
    let wl = parse_log(&log);
    let at = |name: &str| read_log(&out.join(format!("{name}.log")));
    let view = |name: &str| {
        let l = at(name);
        let line = l.lines().rfind(|l| l.starts_with("sinew: view ")).expect("no view logged").to_string();
        let v: Vec<f32> = line.split_whitespace().skip(2).map(|t| t.parse().unwrap()).collect();
        [v[0] as u32, v[1] as u32, v[2] as u32, v[3] as u32]
    };
    let (v_on, v_off, v_face) = (view("springs-on"), view("springs-off"), view("expression"));
    assert_eq!(v_on, v_off, "the view moved when the springs went off");
    let (on, off, face) =
        (harness::shot(&out, "springs-on"), harness::shot(&out, "springs-off"), harness::shot(&out, "expression"));
    let gpu = common::gpu().expect("the window test found a GPU, so headless must too");
    let mut renderer = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, scene, &model.bounds);
    let slerp = sinew::anim::sample::RotationBlend::Slerp;
    let (clip, t) = (wl.clip, wl.time);
    let mut plain = model.instance();
    plain.pose_at(scene, Some(clip), t, slerp);
    // `render`'s springs, written out: reset on the pose at 0, fixed steps each posed at its
    // own time, held at t.
    let rig = sinew::spring::SpringRig::new(scene).unwrap();
    let mut state = rig.state();
    let mut sprung = model.instance();
    sprung.pose_at(scene, Some(clip), 0.0, slerp);
    sprung.reset_springs(scene, &rig, &mut state);
    let plan = sinew::spring::SpringClock::from_zero(sinew::spring::DEFAULT_STEP, t as f64);
    for &s in &plan.steps {
        sprung.pose_at(scene, Some(clip), s as f32, slerp);
        sprung.step_springs(scene, &rig, &mut state, plan.step);
    }
    sprung.pose_at(scene, Some(clip), t, slerp);
    sprung.hold_springs(scene, &rig, &state);
    let [_, _, vw, vh] = v_off;
    let opts = sinew::headless::RenderOptions { width: vw, height: vh, ..Default::default() };
    let mut render = |i: &Instance| sinew::headless::render_image(&gpu, &mut renderer, &model, i, &opts);
    let (r_off, r_on) = (render(&plain), render(&sprung));
    let differs = |p: [u8; 3], q: [u8; 3]| (0..3).any(|c| (p[c] as i32 - q[c] as i32).abs() > 24);
    let rgb = |img: &image::RgbaImage, x: u32, y: u32| {
        let p = img.get_pixel(x, y).0;
        [p[0], p[1], p[2]]
    };
    let [x0, y0, _, _] = v_off;
    // The view starts at a fractional pixel here (the panel's width with this model's labels),
    // so the window's pixels sit up to a pixel off the render's: a window pixel matches when a
    // render pixel within 1 px of it does.
    let off_render = |shot: &image::RgbImage, img: &image::RgbaImage, x: u32, y: u32| {
        let p = shot.get_pixel(x0 + x, y0 + y).0;
        let (lx, hx, ly, hy) = (x.saturating_sub(1), (x + 1).min(vw - 1), y.saturating_sub(1), (y + 1).min(vh - 1));
        !(ly..=hy).any(|yy| (lx..=hx).any(|xx| !differs(p, rgb(img, xx, yy))))
    };
    let share_off = |shot: &image::RgbImage, img: &image::RgbaImage| {
        let bad = (0..vh).flat_map(|y| (0..vw).map(move |x| (x, y))).filter(|&(x, y)| off_render(shot, img, x, y));
        bad.count() as f64 / (vw * vh) as f64
    };
    let tails: Vec<(u32, u32)> = (0..vh)
        .flat_map(|y| (0..vw).map(move |x| (x, y)))
        .filter(|&(x, y)| differs(rgb(&r_on, x, y), rgb(&r_off, x, y)))
        .collect();
    let off_by = |shot: &image::RgbImage| tails.iter().filter(|&&(x, y)| off_render(shot, &r_off, x, y)).count();
    let (m_off, tails_off, tails_on) = (share_off(&off, &r_off), off_by(&off), off_by(&on));
    eprintln!(
        "window springs: paused at {t} s of clip {clip}; {} px the springs move; springs off: {:.3}% of the view and {tails_off} of them off the --no-springs render, springs on: {tails_on}",
        tails.len(),
        m_off * 100.0
    );
    assert!(tails.len() > 30, "the springs move only {} px at {t} s: nothing to tell", tails.len());
    assert!(m_off < 0.002, "springs off: {:.2}% of the view differs from --no-springs", m_off * 100.0);
    assert!(tails_off * 10 <= tails.len(), "springs off: {tails_off} of {} spring px differ", tails.len());
    // (A quarter: 0.2 s in, the springs have moved the chains only a few pixels, and the 1 px
    // tolerance takes part of those.)
    assert!(
        tails_on * 4 > tails.len(),
        "springs on: the window showed the clip's pose ({tails_on} of {})",
        tails.len()
    );
    // The expression: its weight as the viewer logged it, each bound target at weight × bind.
    let face_log = at("expression");
    let w: f32 = face_log
        .lines()
        .filter_map(|l| l.strip_prefix(&format!("sinew: expression {k} ")))
        .next_back()
        .and_then(|l| l.rsplit(' ').next())
        .and_then(|w| w.parse().ok())
        .expect("no expression weight logged");
    assert!(w > 0.5, "the click set the weight to only {w}");
    let mut morphed = plain.clone();
    for &(node, target, bind) in &vrm.expressions[k].morph_binds {
        let weights = &mut morphed.morph[node];
        if weights.len() <= target {
            weights.resize(target + 1, 0.0);
        }
        weights[target] = w * bind;
    }
    let r_face = render(&morphed);
    let moved: Vec<bool> = (0..vh)
        .flat_map(|y| (0..vw).map(move |x| (x, y)))
        .map(|(x, y)| differs(rgb(&r_face, x, y), rgb(&r_off, x, y)))
        .collect();
    let near = |x: u32, y: u32| {
        let (lo_x, hi_x, lo_y, hi_y) =
            (x.saturating_sub(2), (x + 2).min(vw - 1), y.saturating_sub(2), (y + 2).min(vh - 1));
        (lo_y..=hi_y).any(|yy| (lo_x..=hi_x).any(|xx| moved[(yy * vw + xx) as usize]))
    };
    let (mut changed, mut outside) = (0usize, 0usize);
    for y in 0..vh {
        for x in 0..vw {
            if differs(face.get_pixel(x0 + x, y0 + y).0, off.get_pixel(x0 + x, y0 + y).0) {
                changed += 1;
                outside += !near(x, y) as usize;
            }
        }
    }
    assert_eq!(v_face, v_off, "the view moved with the Expressions section");
    let m_face = share_off(&face, &r_face);
    eprintln!(
        "window expression {k} at {w}: {} px move headless, {changed} changed in the window, {outside} outside; {:.3}% of the view off the render",
        moved.iter().filter(|&&m| m).count(),
        m_face * 100.0
    );
    assert!(changed > 20, "the expression changed only {changed} px of the window");
    assert!(outside * 10 <= changed, "{outside} of {changed} changed px are away from where the morph moves the face");
    assert!(m_face < 0.002, "with the expression: {:.2}% of the view differs from the headless render", m_face * 100.0);
}
