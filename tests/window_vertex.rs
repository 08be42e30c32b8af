//! Picking a vertex of the skinned mesh in a real window (scripts/window_vertex.sh): the test
//! reads where the 3D view is and the pose it paused at from the viewer's log, projects the
//! CPU-skinned mesh itself (`Instance::posed_world`, not the picker's skinning) with the
//! window's camera, chooses the vertex nearest the eye (nothing can hide it: every triangle
//! lies at or behind its nearest vertex), clicks where it lands, and checks that the viewer
//! picked that vertex and that its trail is on screen where the headless render puts it.

mod common;
#[path = "common/window.rs"]
#[allow(dead_code)]
mod harness;

use std::process::Command;
use std::time::{Duration, Instant};

use glam::{Vec2, Vec3};
use harness::{mismatch, parse_log, read_log};

/// Whether triangle `t` lies across the segment from `eye` to `p`, short of `p` (Möller–Trumbore
/// in f64, written here apart from the picker's).
fn blocks(eye: Vec3, p: Vec3, t: &[Vec3; 3]) -> bool {
    let (o, d) = (eye.as_dvec3(), (p - eye).as_dvec3());
    let [a, b, c] = t.map(|v| v.as_dvec3());
    let (e1, e2) = (b - a, c - a);
    let q = d.cross(e2);
    let det = e1.dot(q);
    if det.abs() < 1e-18 {
        return false;
    }
    let s = o - a;
    let u = s.dot(q) / det;
    let r = s.cross(e1);
    let v = d.dot(r) / det;
    let t = e2.dot(r) / det;
    // Short of p by more than a millimetre in a few metres: the vertex's own faces meet it at 1.
    u >= 0.0 && v >= 0.0 && u + v <= 1.0 && t > 1e-6 && t < 1.0 - 1e-3
}

/// The last 3D view rectangle the log names, and the first (the one the camera was framed for).
fn views(log: &str) -> ([f32; 4], [f32; 4]) {
    let v: Vec<[f32; 4]> = log
        .lines()
        .filter(|l| l.starts_with("sinew: view "))
        .map(|l| {
            let n: Vec<f32> = l.split_whitespace().skip(2).map(|t| t.parse().unwrap()).collect();
            [n[0], n[1], n[2], n[3]]
        })
        .collect();
    (*v.first().expect("no view logged"), *v.last().unwrap())
}

#[test]
fn a_click_on_a_vertex_in_the_window_picks_it_and_shows_its_trail() {
    if !harness::tools_present() {
        assert!(!common::on_ci(), "CI is set but one of {:?} is missing", harness::TOOLS);
        eprintln!("note: one of {:?} is missing; window test skipped", harness::TOOLS);
        return;
    }
    let Some(gpu) = common::gpu() else { return };
    let model_path = common::asset(sinew::assets::DEFAULT_MODEL);
    let out = common::temp_dir("window-vertex");
    let script = format!("{}/scripts/window_vertex.sh", env!("CARGO_MANIFEST_DIR"));
    let mut child = Command::new("bash")
        .env("SINEW_CONFIG_DIR", out.join("config"))
        .args([script.as_str(), common::sinew_bin(), out.to_str().unwrap(), model_path.to_str().unwrap()])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Wait (on the log, not a clock) until the viewer is paused with "pick vertex" on.
    let t0 = Instant::now();
    let log = loop {
        let log = read_log(&out.join("viewer.log"));
        if log.lines().any(|l| l == "sinew: picking vertex on") {
            break log;
        }
        if child.try_wait().unwrap().is_some() || t0.elapsed() > Duration::from_secs(300) {
            let o = child.wait_with_output().unwrap();
            panic!("the script ended or stalled before picking\n{}\n{log}", String::from_utf8_lossy(&o.stderr));
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let wl = parse_log(&log);
    let (first, view) = views(&log);
    let model = sinew::model::Model::load(&model_path).unwrap();
    let scene = &model.scene;
    let mut pose = model.instance();
    let slerp = sinew::anim::sample::RotationBlend::Slerp;
    pose.pose_at(scene, Some(wl.clip), wl.time, slerp);
    // The window's camera: framed for the first view, drawn at the current view's aspect.
    let (yaw, pitch) = (sinew::camera::DEFAULT_YAW_DEG, sinew::camera::DEFAULT_PITCH_DEG);
    let camera = sinew::camera::Camera::framing(&model.bounds, first[2] / first[3], yaw, pitch);
    let vp = camera.view_projection(view[2] / view[3]);
    let project = |p: Vec3| {
        let c = vp * p.extend(1.0);
        let n = c.truncate() / c.w;
        (Vec2::new(view[0] + (n.x * 0.5 + 0.5) * view[2], view[1] + (0.5 - n.y * 0.5) * view[3]), c.w)
    };
    // Every vertex of the first node drawing each mesh (the picker's convention), LBS, and
    // the mesh's triangles in world space.
    let posed = pose.posed_world(scene, sinew::skin::Skinning::Lbs);
    let mut seen = Vec::new();
    let (mut all, mut triangles) = (Vec::new(), Vec::new());
    for p in &posed {
        if seen.contains(&(p.mesh, p.primitive)) {
            continue;
        }
        seen.push((p.mesh, p.primitive));
        for (i, &w) in p.positions.iter().enumerate() {
            let (at, depth) = project(w);
            all.push(((p.mesh, p.primitive, i as u32), w, at, depth));
        }
        let prim = &scene.meshes[p.mesh].primitives[p.primitive];
        triangles.extend(prim.indices.chunks_exact(3).map(|t| [0, 1, 2].map(|k| p.positions[t[k] as usize])));
    }
    // The click: where the vertex nearest the eye lands, to the pixel.
    let &(_, _, front, _) = all.iter().min_by(|a, b| a.3.total_cmp(&b.3)).expect("a mesh");
    let click = (front.x.round() as i32, front.y.round() as i32);
    let cursor = Vec2::new(click.0 as f32, click.1 as f32);
    // What should be picked: of the vertices no triangle hides from the eye, the nearest to
    // the cursor on screen.
    let eye = camera.eye();
    let visible = |p: Vec3| !triangles.iter().any(|t| blocks(eye, p, t));
    let mut near: Vec<_> = all.iter().filter(|v| v.2.distance(cursor) < 12.0).collect();
    near.sort_by(|a, b| a.2.distance(cursor).total_cmp(&b.2.distance(cursor)));
    let &&(expected, world, at, _) = near.iter().find(|v| visible(v.1)).expect("a visible vertex under the cursor");
    let tmp = out.join("click.tmp");
    std::fs::write(&tmp, format!("{} {}\n", click.0, click.1)).unwrap();
    std::fs::rename(&tmp, out.join("click.txt")).unwrap();
    let o = child.wait_with_output().unwrap();
    let log = read_log(&out.join("viewer.log"));
    assert!(o.status.success(), "window_vertex.sh failed\n{}\n{log}", String::from_utf8_lossy(&o.stderr));
    let line = log.lines().find(|l| l.starts_with("sinew: picked ")).expect("no pick logged");
    eprintln!("window vertex: expected {expected:?} at {at} (clicked {click:?}); the viewer: {line}");
    let picked: Vec<&str> = line.split_whitespace().collect();
    assert_eq!(picked[2], "vertex", "{line}");
    let ids: Vec<u32> = picked[3].split(':').map(|t| t.parse().unwrap()).collect();
    let got = pose.posed_world(scene, sinew::skin::Skinning::Lbs);
    let got = got.iter().find(|p| p.mesh == ids[0] as usize && p.primitive == ids[1] as usize).unwrap();
    let got_world = got.positions[ids[2] as usize];
    assert!(
        (ids[0] as usize, ids[1] as usize, ids[2]) == expected || got_world.distance(world) < 1e-5,
        "picked {:?} at {got_world}, expected {expected:?} at {world}",
        ids
    );
    // The trail on screen: the window matches the headless picture with that vertex's trail
    // better than the one without it. (The panel may have widened to name the vertex: the view
    // drawn last is the one the screenshot shows, with the camera framed for the first.)
    let (_, view) = views(&log);
    let view = view.map(f32::round);
    let shot = harness::shot(&out, "vertex-trail");
    let vertex = sinew::motion::trail::VertexRef { mesh: ids[0] as usize, primitive: ids[1] as usize, index: ids[2] };
    let clip = &scene.clips[wl.clip];
    let mut scratch = model.instance();
    let mut at_t = |t: f32, i: &mut sinew::instance::Instance| i.pose_at(scene, Some(wl.clip), t, slerp);
    let lbs = (sinew::view::SkinningMode::Lbs, 0.5, false);
    let trail = sinew::motion::trail::sample_vertex(
        scene,
        Some(clip),
        vertex,
        lbs,
        (0.0, clip.duration, 30.0),
        &mut at_t,
        &mut scratch,
    )
    .expect("the vertex is drawn");
    let mut renderer = sinew::render::Renderer::new(&gpu, sinew::render::OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, scene, &model.bounds);
    let (w, h) = (view[2] as u32, view[3] as u32);
    let opts = sinew::headless::RenderOptions { width: w, height: h, trails: vec![trail], ..Default::default() };
    let with = sinew::headless::render_with_camera(&gpu, &mut renderer, &model, &pose, &opts, &camera);
    let plain_opts = sinew::headless::RenderOptions { width: w, height: h, ..Default::default() };
    let plain = sinew::headless::render_with_camera(&gpu, &mut renderer, &model, &pose, &plain_opts, &camera);
    let trail_px = with
        .enumerate_pixels()
        .filter(|(x, y, p)| p.0[..3].iter().zip(&plain.get_pixel(*x, *y).0[..3]).any(|(a, b)| a.abs_diff(*b) > 40))
        .count();
    let rect = [view[0] as u32, view[1] as u32, w, h];
    let (m, m_plain) = (mismatch(&shot, rect, &with), mismatch(&shot, rect, &plain));
    eprintln!(
        "window vertex: {trail_px} trail px headless; window vs headless with the trail {:.3}% differ, without {:.3}%",
        m * 100.0,
        m_plain * 100.0
    );
    assert!(trail_px > 40, "the headless vertex trail covers only {trail_px} px");
    assert!(m < 0.004, "the window does not show the vertex trail where headless puts it: {:.2}% differ", m * 100.0);
    assert!(m_plain > m, "the vertex trail is not on screen: the window matches the render without it as well");
    assert!(!log.contains("GPU error") && !log.contains("panicked"), "viewer log: {log}");
}
