//! Motion trails and onion-skin ghosts, against computations that do not share sinew's code:
//! the joint's world path from an f64 evaluation of the file's own accessors, ghost pictures
//! against plain renders at the ghosts' times, and each ghost's pixels against the one-layer
//! blend of its lit colour over the background computed here.

mod common;

use glam::{DMat4, DQuat, DVec3};
use sinew::instance::Instance;
use sinew::model::Model;
use sinew::motion::trail::{self, TrailSpec};

/// The world position of node `target` at `time` of animation `clip`, evaluated in f64 from
/// the raw accessors: LINEAR translation (lerp), rotation (shortest-arc slerp) and scale,
/// STEP holds; the node hierarchy from the default scene's roots.
fn world_position(bytes: &[u8], clip: usize, time: f64, target: usize) -> DVec3 {
    world_position_over(bytes, clip, time, target, None)
}

/// [`world_position`] with node `over.0`'s local rotation replaced by `over.1` after sampling.
fn world_position_over(bytes: &[u8], clip: usize, time: f64, target: usize, over: Option<(usize, DQuat)>) -> DVec3 {
    let gltf = gltf::Gltf::from_slice(bytes).unwrap();
    let blob = gltf.blob.as_deref();
    let get = |b: gltf::Buffer| match b.source() {
        gltf::buffer::Source::Bin => blob,
        _ => None,
    };
    let doc = &gltf.document;
    let mut trs: Vec<(DVec3, DQuat, DVec3)> = doc
        .nodes()
        .map(|n| {
            let (t, r, s) = n.transform().decomposed();
            let d3 = |v: [f32; 3]| DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64);
            (d3(t), DQuat::from_xyzw(r[0] as f64, r[1] as f64, r[2] as f64, r[3] as f64), d3(s))
        })
        .collect();
    for ch in doc.animations().nth(clip).unwrap().channels() {
        let r = ch.reader(get);
        let times: Vec<f64> = r.read_inputs().unwrap().map(|t| t as f64).collect();
        let (k, s) = match times.iter().rposition(|&x| x <= time) {
            None => (0, 0.0),
            Some(k) if k + 1 >= times.len() => (k, 0.0),
            Some(k) => (k, (time - times[k]) / (times[k + 1] - times[k])),
        };
        let step = ch.sampler().interpolation() == gltf::animation::Interpolation::Step;
        let s = if step { 0.0 } else { s };
        let k1 = (k + 1).min(times.len() - 1);
        let node = &mut trs[ch.target().node().index()];
        use gltf::animation::util::ReadOutputs;
        match r.read_outputs().unwrap() {
            ReadOutputs::Translations(it) => {
                let v: Vec<DVec3> = it.map(|x| DVec3::new(x[0] as f64, x[1] as f64, x[2] as f64)).collect();
                node.0 = v[k].lerp(v[k1], s);
            }
            ReadOutputs::Scales(it) => {
                let v: Vec<DVec3> = it.map(|x| DVec3::new(x[0] as f64, x[1] as f64, x[2] as f64)).collect();
                node.2 = v[k].lerp(v[k1], s);
            }
            ReadOutputs::Rotations(it) => {
                let v: Vec<DQuat> = it
                    .into_f32()
                    .map(|q| DQuat::from_xyzw(q[0] as f64, q[1] as f64, q[2] as f64, q[3] as f64))
                    .collect();
                node.1 = v[k].slerp(v[k1], s);
            }
            ReadOutputs::MorphTargetWeights(_) => {}
        }
    }
    if let Some((n, q)) = over {
        trs[n].1 = q;
    }
    let parent: Vec<Option<usize>> = {
        let mut p = vec![None; doc.nodes().len()];
        for n in doc.nodes() {
            for c in n.children() {
                p[c.index()] = Some(n.index());
            }
        }
        p
    };
    let mut m = DMat4::IDENTITY;
    let mut at = Some(target);
    while let Some(n) = at {
        let (t, r, s) = trs[n];
        m = DMat4::from_scale_rotation_translation(s, r, t) * m;
        at = parent[n];
    }
    m.w_axis.truncate()
}

#[test]
fn a_trail_is_the_joints_world_path_at_every_frame_and_key() {
    // The character's walk (LINEAR keys): the left foot swings through an arc.
    let path = common::asset(sinew::assets::DEFAULT_MODEL);
    let bytes = std::fs::read(&path).unwrap();
    let model = Model::load(&path).unwrap();
    let scene = &model.scene;
    let walk = model.find_clip("walk").unwrap();
    let node = scene.nodes.iter().position(|n| n.name == "foot.L").unwrap();
    let clip = &scene.clips[walk];
    let spec = TrailSpec { nodes: vec![node], window: None, fps: 30.0 };
    let mut scratch = Instance::new(scene);
    let mut pose = |t: f32, i: &mut Instance| i.pose_at(scene, Some(walk), t, Default::default());
    let trails = trail::sample(scene, Some(clip), &spec, (0.0, clip.duration), &mut pose, &mut scratch);
    let t = &trails[0];
    let frames = (clip.duration * 30.0).round() as usize + 1;
    assert_eq!(t.points.len(), frames, "one point per frame of {} s", clip.duration);
    let size = model.bounds.max - model.bounds.min;
    let tolerance = 1e-5 * size.length() as f64;
    for (&time, p) in t.times.iter().zip(&t.points) {
        let expect = world_position(&bytes, walk, time as f64, node);
        let err = (p.as_dvec3() - expect).length();
        assert!(err < tolerance, "t = {time}: trail {p} vs f64 {expect} ({err:e})");
    }
    assert!(!t.keys.is_empty(), "no key markers");
    for (&time, k) in t.key_times.iter().zip(&t.keys) {
        let expect = world_position(&bytes, walk, time as f64, node);
        assert!((k.as_dvec3() - expect).length() < tolerance, "key at {time}: {k} vs {expect}");
    }
    // The foot swings: the path is not a point, and it is an arc, not a line (some frame lies
    // off the line from the first point to the farthest one).
    let a = t.points[0];
    let far = t.points.iter().copied().max_by(|p, q| p.distance(a).total_cmp(&q.distance(a))).unwrap();
    assert!(a.distance(far) > 0.05 * size.length(), "the foot hardly moves: {a} → {far}");
    let chord = (far - a).normalize();
    let off = t.points.iter().map(|&p| ((p - a) - chord * (p - a).dot(chord)).length()).fold(0.0, f32::max);
    assert!(off > 0.01 * size.length(), "the path is straight: {off}");
    // A window keeps only the frames within it.
    let mut w = t.clone();
    trail::keep_within(&mut w, 0.2, 0.4);
    assert!(w.times.iter().all(|&s| (0.2 - 1e-5..=0.4 + 1e-5).contains(&s)) && w.times.len() == 7);
    assert_eq!(w.points.len(), w.times.len());
}

#[test]
fn ghosts_show_the_character_at_their_times_tinted_over_the_background_only_there() {
    let Some(gpu) = common::gpu() else { return };
    let path = common::asset(sinew::assets::DEFAULT_MODEL);
    let model = Model::load(&path).unwrap();
    let scene = &model.scene;
    let walk = model.find_clip("walk").unwrap();
    let posed = |t: f32| {
        let mut i = Instance::new(scene);
        i.pose_at(scene, Some(walk), t, Default::default());
        i
    };
    let mut renderer = sinew::render::Renderer::with_msaa(&gpu, sinew::render::OFFSCREEN_FORMAT, 1);
    renderer.set_scene(&gpu, scene, &model.bounds);
    let opts = sinew::headless::RenderOptions {
        width: 320,
        height: 240,
        show_grid: false,
        msaa: Some(1),
        ..Default::default()
    };
    let now = 0.5;
    let spec = sinew::motion::ghosts::GhostSpec { count: 1, step_frames: 6, fps: 30.0, at_keys: false };
    let ghosts = sinew::motion::ghosts::ghosts(&spec, scene, Some(&scene.clips[walk]), now, false);
    assert_eq!(ghosts.len(), 2);
    let plain = sinew::headless::render_image(&gpu, &mut renderer, &model, &posed(now), &opts);
    let alone: Vec<_> = ghosts
        .iter()
        .map(|g| sinew::headless::render_image(&gpu, &mut renderer, &model, &posed(g.time), &opts))
        .collect();
    let with = sinew::headless::RenderOptions {
        ghosts: sinew::headless::Ghosts(ghosts.iter().map(|g| (posed(g.time), g.tint)).collect()),
        ..opts.clone()
    };
    let ghosted = sinew::headless::render_image(&gpu, &mut renderer, &model, &posed(now), &with);
    let bg = common::background();
    let (mut outside, mut tinted, mut inside_changed) = (0, 0, 0);
    for (x, y, p) in ghosted.enumerate_pixels() {
        let base = plain.get_pixel(x, y);
        let in_model = !common::is_background(base, bg);
        let in_ghost = alone.iter().any(|a| !common::is_background(a.get_pixel(x, y), bg));
        let changed = p.0[..3].iter().zip(&base.0[..3]).any(|(a, b)| a.abs_diff(*b) > 2);
        if changed && !in_ghost {
            outside += 1;
        }
        if in_ghost && !in_model && changed {
            tinted += 1;
        }
        if in_model && !in_ghost && changed {
            inside_changed += 1;
        }
    }
    let ghost_only = (0..240u32)
        .flat_map(|y| (0..320u32).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            common::is_background(plain.get_pixel(x, y), bg)
                && alone.iter().any(|a| !common::is_background(a.get_pixel(x, y), bg))
        })
        .count();
    eprintln!(
        "ghosts: {tinted} of {ghost_only} ghost-only px tinted, {outside} changed outside, {inside_changed} inside the model only"
    );
    // Nothing changes where no ghost is; where only a ghost is, it shows (translucent).
    assert!(outside < 20, "{outside} px changed outside every ghost's silhouette");
    assert!(inside_changed < 20, "{inside_changed} px of the model changed where no ghost is");
    assert!(ghost_only > 300 && tinted * 10 > ghost_only * 9, "ghosts show on {tinted} of {ghost_only} px");

    // Each ghost is one translucent layer: where only ghost k covers the background (and its
    // neighbours too, away from edges), the pixel is the blend, in linear light, of the ghost
    // lit in its tint (rendered alone, opaque) over the background with the tint's alpha,
    // worked out here from the two pictures.
    let camera = opts.camera(&model);
    let lit: Vec<image::RgbaImage> = ghosts
        .iter()
        .map(|g| {
            let mut items = sinew::render::FrameItems::default();
            let tint = [g.tint[0], g.tint[1], g.tint[2], 1.0];
            let o = sinew::items::ModelOptions { tint: Some(tint), ..Default::default() };
            sinew::items::push_model(&renderer, &mut items, scene, &posed(g.time), &o);
            let skinning = sinew::render::SkinningMode::Lbs;
            sinew::headless::render_items(&gpu, &mut renderer, &camera, &items, skinning, (320, 240))
        })
        .collect();
    let lin = |c: u8| {
        let c = c as f64 / 255.0;
        if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
    };
    let enc = |l: f64| {
        let c = if l <= 0.0031308 { l * 12.92 } else { 1.055 * l.powf(1.0 / 2.4) - 0.055 };
        (c * 255.0).round()
    };
    let only = |x: u32, y: u32| -> Option<usize> {
        if !common::is_background(plain.get_pixel(x, y), bg) {
            return None;
        }
        let covering: Vec<usize> =
            (0..alone.len()).filter(|&k| !common::is_background(alone[k].get_pixel(x, y), bg)).collect();
        (covering.len() == 1).then(|| covering[0])
    };
    let (mut checked, mut worst) = (0, 0.0f64);
    for y in 1..239 {
        for x in 1..319 {
            let Some(k) = only(x, y) else { continue };
            if [(x - 1, y), (x + 1, y), (x, y - 1), (x, y + 1)].iter().any(|&(u, v)| only(u, v) != Some(k)) {
                continue;
            }
            let a = ghosts[k].tint[3] as f64;
            let (got, l, b) = (ghosted.get_pixel(x, y).0, lit[k].get_pixel(x, y).0, plain.get_pixel(x, y).0);
            for c in 0..3 {
                let want = enc(a * lin(l[c]) + (1.0 - a) * lin(b[c]));
                worst = worst.max((got[c] as f64 - want).abs());
            }
            checked += 1;
        }
    }
    eprintln!("ghosts: {checked} ghost-only px are the one-layer blend within {worst} of 255");
    assert!(checked > 200, "only {checked} pixels to check the blend on");
    assert!(worst <= 3.0, "a ghost pixel is {worst}/255 off the one-layer blend of its lit colour over the background");
}

#[test]
fn ghosts_are_one_instanced_draw_per_primitive_and_step_however_many_there_are() {
    let Some(gpu) = common::gpu() else { return };
    let model = Model::load(&common::asset(sinew::assets::DEFAULT_MODEL)).unwrap();
    let scene = &model.scene;
    let walk = model.find_clip("walk").unwrap();
    let posed = |t: f32| {
        let mut i = Instance::new(scene);
        i.pose_at(scene, Some(walk), t, Default::default());
        i
    };
    let prims: u32 =
        scene.mesh_nodes().map(|n| scene.meshes[scene.nodes[n].mesh.unwrap()].primitives.len() as u32).sum();
    let mut renderer = sinew::render::Renderer::with_msaa(&gpu, sinew::render::OFFSCREEN_FORMAT, 1);
    renderer.set_scene(&gpu, scene, &model.bounds);
    let opts = sinew::headless::RenderOptions {
        width: 160,
        height: 120,
        show_grid: false,
        msaa: Some(1),
        ..Default::default()
    };
    sinew::headless::render_image(&gpu, &mut renderer, &model, &posed(0.5), &opts);
    let plain = renderer.draw_calls();
    for n in [1usize, 3, 8] {
        let ghosts = (0..n).map(|k| (posed(k as f32 * 0.1), [0.3, 0.5, 1.0, 0.3])).collect();
        let with = sinew::headless::RenderOptions { ghosts: sinew::headless::Ghosts(ghosts), ..opts.clone() };
        sinew::headless::render_image(&gpu, &mut renderer, &model, &posed(0.5), &with);
        let calls = renderer.draw_calls();
        eprintln!("ghosts: {n} ghosts add {} draw calls to {plain} ({prims} primitives)", calls - plain);
        // Each primitive: one depth step and one colour step for all the ghosts.
        assert_eq!(calls - plain, 2 * prims, "{n} ghosts");
    }
}

#[test]
fn ghosts_are_skinned_once_for_both_steps_and_not_again_while_their_poses_stand() {
    let Some(gpu) = common::gpu() else { return };
    let model = Model::load(&common::asset(sinew::assets::DEFAULT_MODEL)).unwrap();
    let scene = &model.scene;
    let walk = model.find_clip("walk").unwrap();
    let posed = |t: f32| {
        let mut i = Instance::new(scene);
        i.pose_at(scene, Some(walk), t, Default::default());
        i
    };
    let prims: u32 =
        scene.mesh_nodes().map(|n| scene.meshes[scene.nodes[n].mesh.unwrap()].primitives.len() as u32).sum();
    let mut renderer = sinew::render::Renderer::with_msaa(&gpu, sinew::render::OFFSCREEN_FORMAT, 1);
    renderer.set_scene(&gpu, scene, &model.bounds);
    let opts = sinew::headless::RenderOptions {
        width: 160,
        height: 120,
        show_grid: false,
        msaa: Some(1),
        ..Default::default()
    };
    let at = |t0: f32| {
        let ghosts = (0..3).map(|k| (posed(t0 + k as f32 * 0.15), [0.3, 0.5, 1.0, 0.3])).collect();
        sinew::headless::RenderOptions { ghosts: sinew::headless::Ghosts(ghosts), ..opts.clone() }
    };
    let mut render = |o: &sinew::headless::RenderOptions| {
        let img = sinew::headless::render_image(&gpu, &mut renderer, &model, &posed(0.5), o);
        (img, renderer.ghost_skin_runs())
    };
    let (first, runs) = render(&at(0.1));
    // One compute job per primitive (every ghost in it), for both steps.
    assert_eq!(runs, prims);
    let (again, runs_again) = render(&at(0.1));
    assert_eq!(runs_again, runs, "the same poses were skinned again");
    assert!(first == again, "the kept vertices draw another picture");
    let (moved, runs_moved) = render(&at(0.6));
    assert_eq!(runs_moved, 2 * prims, "new poses were not skinned");
    let diff = common::visibly_different(&first, &moved);
    assert!(diff > 200, "the ghosts at other times changed only {diff} px");
    let (back, _) = render(&at(0.1));
    assert!(back == first, "the first poses again draw another picture");
    // Split: each half skins its ghosts in its own mode.
    let split = sinew::headless::RenderOptions { skinning: sinew::render::SkinningMode::Split, ..at(0.1) };
    let (_, runs_split) = render(&split);
    assert_eq!(runs_split, 5 * prims);
}

/// Vertex `index` of the first primitive in a PLY that `sinew export` wrote.
fn ply_vertex(path: &std::path::Path, index: usize) -> glam::Vec3 {
    let text = std::fs::read_to_string(path).unwrap();
    let body = text.split("end_header\n").nth(1).unwrap();
    let v: Vec<f32> = body.lines().nth(index).unwrap().split_whitespace().take(3).map(|x| x.parse().unwrap()).collect();
    glam::Vec3::new(v[0], v[1], v[2])
}

#[test]
fn a_vertex_trail_is_the_exported_vertex_over_time() {
    let path = common::asset(sinew::assets::DEFAULT_MODEL);
    let model = Model::load(&path).unwrap();
    let scene = &model.scene;
    let walk = model.find_clip("walk").unwrap();
    let vertex = trail::VertexRef { mesh: 0, primitive: 0, index: 5000 };
    let mut scratch = Instance::new(scene);
    let mut pose = |t: f32, i: &mut Instance| i.pose_at(scene, Some(walk), t, Default::default());
    let skinning = (sinew::render::SkinningMode::Lbs, 0.5, false);
    let duration = scene.clips[walk].duration;
    let t = trail::sample_vertex(
        scene,
        Some(&scene.clips[walk]),
        vertex,
        skinning,
        (0.0, duration, 30.0),
        &mut pose,
        &mut scratch,
    )
    .expect("vertex 5000 is drawn");
    let dir = common::temp_dir("vertex-trail");
    let size = (model.bounds.max - model.bounds.min).length();
    for k in (0..t.times.len()).step_by(5) {
        let out = dir.join(format!("f{k}.ply"));
        let time = format!("{}", t.times[k]);
        let status = std::process::Command::new(common::sinew_bin())
            .args(["export", path.to_str().unwrap(), "--out", out.to_str().unwrap(), "--clip", "walk", "--time", &time])
            .status()
            .unwrap();
        assert!(status.success());
        let exported = ply_vertex(&out, 5000);
        let err = exported.distance(t.points[k]);
        assert!(err < 1e-5 * size, "t = {time}: trail {} vs export {exported}", t.points[k]);
    }
    // The walk moves the vertex: the trail is not a point.
    let spread = t.points.iter().map(|p| p.distance(t.points[0])).fold(0.0, f32::max);
    assert!(spread > 0.01 * size, "vertex 5000 hardly moves ({spread})");
    // A vertex past the primitive is not drawn: no trail.
    let past = trail::VertexRef { index: 1 << 30, ..vertex };
    assert!(trail::sample_vertex(scene, None, past, skinning, (0.0, 0.1, 30.0), &mut pose, &mut scratch).is_none());
}

/// The viewer's state as the window starts it on `model` (see `App::new`), paused.
fn viewer_state(model: &Model) -> sinew::viewer::state::ViewerState {
    use sinew::viewer::shown;
    let mut panel = sinew::ui::PanelState::new(model.scene.summary(), shown::joint_list(model));
    shown::fill_panel(&mut panel, model);
    let mut state =
        sinew::viewer::state::ViewerState::new(panel, &model.bounds, model.scene.clips.len(), Default::default());
    state.playback.playing = false;
    state
}

/// R = R_first(a) · R_mid(b) · R_last(c) for an order's three axis letters, in f64.
fn euler_quat(axes: [DVec3; 3], deg: [f64; 3]) -> DQuat {
    let r = |k: usize| DQuat::from_axis_angle(axes[k], deg[k].to_radians());
    r(0) * r(1) * r(2)
}

#[test]
fn the_gimbal_turns_the_chosen_joint_and_its_child_lands_where_f64_fk_says() {
    use sinew::anim::euler::EulerOrder;
    use sinew::viewer::shown::{self, Shown};
    let path = common::asset(sinew::assets::DEFAULT_MODEL);
    let bytes = std::fs::read(&path).unwrap();
    let model = Model::load(&path).unwrap();
    let scene = model.scene.clone();
    let hand = scene.nodes.iter().position(|n| n.name == "hand.R").unwrap();
    let joint = scene.nodes[hand].parent.expect("the hand hangs from the forearm");
    let walk = model.find_clip("walk").unwrap();
    let mut state = viewer_state(&model);
    (state.playback.clip, state.playback.time) = (Some(walk), 0.4);
    let mut shown = Shown::new(model);
    shown::pose(&mut state, &mut shown);
    let animated = shown.instance.local[joint].rotation;
    // The gimbal on the forearm, in ZYX: the rings show the joint's own rotation.
    let lab = &mut state.panel.motion.lab;
    lab.joint = Some(joint);
    lab.set_order(EulerOrder::Zyx);
    lab.follow_joint(Some(animated));
    let zyx = [DVec3::Z, DVec3::Y, DVec3::X];
    let before = lab.gimbal_deg;
    let shown_q = euler_quat(zyx, before);
    let a = animated.as_dquat();
    assert!(shown_q.dot(a).abs() > 1.0 - 1e-9, "the rings show {before:?}, not the joint's rotation {animated:?}");
    // A turn of the middle (Y) ring by 25°: that angle only, and the joint takes it.
    lab.turn_ring(1, 25.0);
    let after = lab.gimbal_deg;
    assert_eq!((after[0], after[2]), (before[0], before[2]), "a middle-ring turn changed another angle");
    assert!((after[1] - before[1] - 25.0).abs() < 1e-9);
    shown::pose(&mut state, &mut shown);
    let want = euler_quat(zyx, after);
    let got = shown.instance.local[joint].rotation.as_dquat();
    assert!(got.dot(want).abs() > 1.0 - 1e-7, "local rotation {got:?}, the test's Euler angles give {want:?}");
    // The hand (the forearm's child) lands where f64 forward kinematics puts it.
    let fk = world_position_over(&bytes, walk, 0.4, hand, Some((joint, want)));
    let free = world_position(&bytes, walk, 0.4, hand);
    let at = shown.instance.globals[hand].w_axis.truncate().as_dvec3();
    eprintln!("gimbal: hand at {at:?}, f64 FK {fk:?}, without the override {free:?}");
    assert!(at.distance(fk) < 1e-4, "the posed hand is {} from f64 FK", at.distance(fk));
    assert!(fk.distance(free) > 1e-2, "the override hardly moves the hand: the test proves nothing");
    // The override stays over the animation as time moves.
    state.playback.time = 0.7;
    shown::pose(&mut state, &mut shown);
    let later = world_position_over(&bytes, walk, 0.7, hand, Some((joint, want)));
    assert!(shown.instance.globals[hand].w_axis.truncate().as_dvec3().distance(later) < 1e-4);
    // The middle angle at 90°: locked, and the panel says which degree of freedom is lost.
    let lab = &mut state.panel.motion.lab;
    lab.turn_ring(1, 90.0 - lab.gimbal_deg[1]);
    let lock = lab.gimbal().lock.expect("the middle angle at 90° is gimbal lock");
    let said = lock.describe();
    assert!(said.contains("Z and X rings coincide") && said.contains("degree of freedom is lost"), "{said}");
    // Released: the joint is animated again.
    lab.pose_override = None;
    state.playback.time = 0.4;
    shown::pose(&mut state, &mut shown);
    assert!(shown.instance.local[joint].rotation.as_dquat().dot(a).abs() > 1.0 - 1e-9);
}
