//! The key light's shadow and `KHR_lights_punctual`, checked against computations written
//! here: rays cast from the camera to the ground and from the ground to the light, the
//! CPU-skinned vertices projected along the light, and the file's node transforms composed
//! by hand.

mod common;

use glam::{Mat4, Quat, Vec3};
use serde_json::json;

use sinew::headless::{self, RenderOptions};
use sinew::instance::Instance;
use sinew::model::Model;
use sinew::render::shadow::{self, DEFAULT_KEY_TOWARDS, LIGHT_POINT, LIGHT_SPOT};
use sinew::render::{OFFSCREEN_FORMAT, Renderer};
use sinew::scene::lights::LightKind;

/// Little-endian bytes of f32s.
fn floats(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|f| f.to_le_bytes()).collect()
}

/// A `.gltf` with one buffer (data URI) holding `chunks` back to back, each a FLOAT accessor
/// (`(values, type)`), and the given meshes, nodes and extensions filled in by `doc`.
fn gltf_with(chunks: &[(&[f32], &str)], indices: &[u32], doc: serde_json::Value) -> Vec<u8> {
    let mut bin = Vec::new();
    let mut views = Vec::new();
    let mut accessors = Vec::new();
    for (values, ty) in chunks {
        let comps = if *ty == "VEC3" { 3 } else { 2 };
        let n = values.len() / comps;
        let (mut lo, mut hi) = (vec![f32::MAX; comps], vec![f32::MIN; comps]);
        for (i, v) in values.iter().enumerate() {
            lo[i % comps] = lo[i % comps].min(*v);
            hi[i % comps] = hi[i % comps].max(*v);
        }
        views.push(json!({"buffer": 0, "byteOffset": bin.len(), "byteLength": values.len() * 4}));
        accessors.push(
            json!({"bufferView": views.len() - 1, "componentType": 5126, "count": n, "type": ty, "min": lo, "max": hi}),
        );
        bin.extend(floats(values));
    }
    views.push(json!({"buffer": 0, "byteOffset": bin.len(), "byteLength": indices.len() * 4}));
    accessors
        .push(json!({"bufferView": views.len() - 1, "componentType": 5125, "count": indices.len(), "type": "SCALAR"}));
    bin.extend(indices.iter().flat_map(|i| i.to_le_bytes()));
    let b64 = {
        use std::fmt::Write;
        // Plain base64 (the test's own, so nothing of sinew writes its input).
        const T: &[u8] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        let mut s = String::new();
        for c in bin.chunks(3) {
            let n = (c[0] as u32) << 16 | (*c.get(1).unwrap_or(&0) as u32) << 8 | *c.get(2).unwrap_or(&0) as u32;
            for k in 0..4 {
                if k <= c.len() {
                    s.write_char(T[(n >> (18 - 6 * k) & 63) as usize] as char).unwrap();
                } else {
                    s.push('=');
                }
            }
        }
        s
    };
    let mut root = json!({
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": bin.len(), "uri": format!("data:application/octet-stream;base64,{b64}")}],
        "bufferViews": views,
        "accessors": accessors,
    });
    for (k, v) in doc.as_object().unwrap() {
        root[k] = v.clone();
    }
    serde_json::to_vec(&root).unwrap()
}

/// A cube of half side `h` centred at the origin (24 vertices with face normals) and a tiny
/// triangle, whose positions (and normals), followed by their indices.
fn cube_and_marker(h: f32, marker: Vec3) -> (Vec<f32>, Vec<f32>, Vec<u32>) {
    let (mut p, mut n, mut idx) = (Vec::new(), Vec::new(), Vec::new());
    for axis in 0..3 {
        for sign in [-1.0f32, 1.0] {
            let mut normal = [0.0; 3];
            normal[axis] = sign;
            let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
            let base = (p.len() / 3) as u32;
            for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                let mut q = [0.0; 3];
                q[axis] = sign * h;
                q[u] = a * h;
                q[v] = b * h;
                p.extend(q);
                n.extend(normal);
            }
            idx.extend([base, base + 1, base + 2, base, base + 2, base + 3]);
        }
    }
    // The marker: 1 mm wide, lying on the ground, so the model's bounds reach down to it.
    let base = (p.len() / 3) as u32;
    for d in [Vec3::ZERO, Vec3::new(1e-3, 0.0, 0.0), Vec3::new(0.0, 0.0, 1e-3)] {
        p.extend((marker + d).to_array());
        n.extend([0.0, 1.0, 0.0]);
    }
    idx.extend([base, base + 1, base + 2]);
    (p, n, idx)
}

/// The pixel centre (x, y) of an image `w`×`h` as a world ray (origin, unit direction).
fn pixel_ray(inv_vp: Mat4, x: u32, y: u32, w: u32, h: u32) -> (Vec3, Vec3) {
    let nx = (x as f32 + 0.5) / w as f32 * 2.0 - 1.0;
    let ny = 1.0 - (y as f32 + 0.5) / h as f32 * 2.0;
    let a = inv_vp.project_point3(Vec3::new(nx, ny, 0.0));
    let b = inv_vp.project_point3(Vec3::new(nx, ny, 1.0));
    (a, (b - a).normalize())
}

/// Whether the ray from `o` along `d` meets the box `c ± h` (slabs).
fn hits_box(o: Vec3, d: Vec3, c: Vec3, h: f32) -> bool {
    let (mut t0, mut t1) = (0.0f32, f32::INFINITY);
    for k in 0..3 {
        let (lo, hi) = (c[k] - h, c[k] + h);
        if d[k].abs() < 1e-9 {
            if o[k] < lo || o[k] > hi {
                return false;
            }
            continue;
        }
        let (a, b) = ((lo - o[k]) / d[k], (hi - o[k]) / d[k]);
        t0 = t0.max(a.min(b));
        t1 = t1.min(a.max(b));
    }
    t0 <= t1
}

fn render(model: &Model, opts: &RenderOptions) -> Option<image::RgbaImage> {
    let gpu = common::gpu()?;
    let mut renderer = Renderer::new(&gpu, OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, &model.scene, &model.bounds);
    let instance = Instance::new(&model.scene);
    Some(headless::render_image(&gpu, &mut renderer, model, &instance, opts))
}

/// A cube floating over the ground, lit by a file's directional light whose node turns −Z to
/// `travel`: where a ray from the ground towards the light meets the cube, the ground is
/// darker than with `--shadows off` by at least 12/255; where it misses a cube half as large
/// again (and the camera sees the ground), the pixel is the same within 1/255.
#[test]
fn a_cube_shadow_falls_where_the_rays_say() {
    let (h, centre) = (0.3f32, Vec3::new(0.0, 1.0, 0.0));
    let travel = Vec3::new(0.45, -1.0, -0.35).normalize();
    let rotation = Quat::from_rotation_arc(Vec3::NEG_Z, travel);
    let (p, n, idx) = cube_and_marker(h, Vec3::new(-1.0, -centre.y, 1.0));
    let doc = json!({
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [{"type": "directional", "intensity": 3.0}]}},
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}],
        "nodes": [
            {"mesh": 0, "translation": centre.to_array()},
            {"rotation": rotation.to_array(), "translation": [5.0, 9.0, -3.0],
             "extensions": {"KHR_lights_punctual": {"light": 0}}}
        ],
        "scenes": [{"nodes": [0, 1]}],
        "scene": 0,
    });
    let bytes = gltf_with(&[(&p, "VEC3"), (&n, "VEC3")], &idx, doc);
    let file = common::write_model("shadow-cube", &[("cube.gltf", &bytes)]);
    let model = Model::load(&file).unwrap();
    assert_eq!(model.bounds.min.y, 0.0, "the marker sets the ground");
    let opts = RenderOptions { width: 320, height: 240, pitch_deg: 40.0, ..RenderOptions::default() };
    let Some(on) = render(&model, &opts) else { return };
    let off = render(&model, &RenderOptions { shadows: false, ..opts.clone() }).unwrap();
    let dir = common::temp_dir("shadow-cube");
    on.save(dir.join("on.png")).unwrap();
    off.save(dir.join("off.png")).unwrap();
    eprintln!("pictures in {}", dir.display());
    let inv = opts.camera(&model).view_projection(320.0 / 240.0).inverse();
    let (mut inside, mut outside) = (Vec::new(), Vec::new());
    for y in 0..240 {
        for x in 0..320 {
            let (o, d) = pixel_ray(inv, x, y, 320, 240);
            if d.y >= -1e-4 || hits_box(o, d, centre, h * 1.5) {
                continue;
            }
            let g = o + d * (-o.y / d.y);
            if hits_box(g, -travel, centre, h * 0.8) {
                inside.push((x, y));
            } else if !hits_box(g, -travel, centre, h * 1.5) {
                outside.push((x, y));
            }
        }
    }
    assert!(inside.len() > 200 && outside.len() > 5000, "{} inside, {} outside", inside.len(), outside.len());
    let mean = |p: &image::Rgba<u8>| (p.0[0] as f32 + p.0[1] as f32 + p.0[2] as f32) / 3.0;
    let too_light: Vec<_> =
        inside.iter().filter(|&&(x, y)| mean(off.get_pixel(x, y)) - mean(on.get_pixel(x, y)) < 12.0).collect();
    assert!(
        too_light.is_empty(),
        "{} of {} shadowed pixels not darker by 12: {:?}",
        too_light.len(),
        inside.len(),
        too_light
            .iter()
            .take(5)
            .map(|&&(x, y)| (x, y, on.get_pixel(x, y).0, off.get_pixel(x, y).0))
            .collect::<Vec<_>>()
    );
    let changed: Vec<_> = outside
        .iter()
        .filter(|&&(x, y)| (0..3).any(|k| (on.get_pixel(x, y).0[k] as i32 - off.get_pixel(x, y).0[k] as i32).abs() > 1))
        .collect();
    assert!(
        changed.is_empty(),
        "{} of {} lit pixels changed: {:?}",
        changed.len(),
        outside.len(),
        &changed[..changed.len().min(5)]
    );
}

/// Pixels darker with the shadow than without by more than 8/255 where the picture without
/// it shows the bare background (the ground receiver, not the character or the grid lines).
fn shadow_mask(on: &image::RgbaImage, off: &image::RgbaImage) -> Vec<bool> {
    let bg = common::background();
    on.pixels()
        .zip(off.pixels())
        .map(|(a, b)| {
            let darker = (0..3).map(|k| b.0[k] as i32 - a.0[k] as i32).sum::<i32>() > 24;
            darker && common::is_background(b, bg)
        })
        .collect()
}

/// CesiumMan at two times of its walk, under the default key light: the ground's shadow lies
/// where the CPU-skinned vertices of that time, projected along the light onto the ground,
/// land on screen, and it changes between the two times.
#[test]
fn the_shadow_follows_the_pose() {
    let Some(file) = common::sample("CesiumMan.glb") else { return };
    let model = Model::load(&file).unwrap();
    let (w, h) = (320u32, 240u32);
    let opts = RenderOptions { width: w, height: h, pitch_deg: 60.0, yaw_deg: 200.0, ..RenderOptions::default() };
    let Some(gpu) = common::gpu() else { return };
    let mut renderer = Renderer::new(&gpu, OFFSCREEN_FORMAT);
    renderer.set_scene(&gpu, &model.scene, &model.bounds);
    let vp = opts.camera(&model).view_projection(w as f32 / h as f32);
    let travel = -DEFAULT_KEY_TOWARDS;
    let ground = model.bounds.min.y;
    let mut masks = Vec::new();
    for time in [0.0f32, 0.5] {
        let mut instance = Instance::new(&model.scene);
        instance.pose_at(&model.scene, Some(0), time, Default::default());
        let on = headless::render_image(&gpu, &mut renderer, &model, &instance, &opts);
        let off = headless::render_image(
            &gpu,
            &mut renderer,
            &model,
            &instance,
            &RenderOptions { shadows: false, ..opts.clone() },
        );
        let mask = shadow_mask(&on, &off);
        // Every vertex along the light onto the ground, then onto the screen.
        let mut predicted = vec![false; (w * h) as usize];
        let mut hits = Vec::new();
        for prim in instance.posed_world(&model.scene, sinew::skin::Skinning::Lbs) {
            for v in &prim.positions {
                let g = *v + travel * ((v.y - ground) / -travel.y);
                let s = vp.project_point3(g);
                let (x, y) = ((s.x + 1.0) * 0.5 * w as f32, (1.0 - s.y) * 0.5 * h as f32);
                if x < 2.0 || y < 2.0 || x >= w as f32 - 2.0 || y >= h as f32 - 2.0 {
                    continue;
                }
                hits.push((x as i32, y as i32));
                for dy in -2..=2 {
                    for dx in -2..=2 {
                        predicted[((y as i32 + dy) * w as i32 + x as i32 + dx) as usize] = true;
                    }
                }
            }
        }
        let shadowed = mask.iter().filter(|&&m| m).count();
        let explained = mask.iter().zip(&predicted).filter(|(m, p)| **m && **p).count();
        assert!(shadowed > 150, "t={time}: only {shadowed} shadow pixels");
        assert!(
            explained as f32 >= 0.9 * shadowed as f32,
            "t={time}: {explained} of {shadowed} shadow pixels where vertices project"
        );
        // Projected vertices on the bare ground fall in the shadow (within a pixel: PCF edges).
        let near_mask =
            |x: i32, y: i32| (-1..=1).any(|dy| (-1..=1).any(|dx| mask[((y + dy) * w as i32 + x + dx) as usize]));
        let bare: Vec<_> = hits
            .iter()
            .filter(|&&(x, y)| common::is_background(off.get_pixel(x as u32, y as u32), common::background()))
            .collect();
        let inside = bare.iter().filter(|&&&(x, y)| near_mask(x, y)).count();
        assert!(
            bare.len() > 100 && inside as f32 >= 0.85 * bare.len() as f32,
            "t={time}: {inside} of {} ground vertices in the shadow",
            bare.len()
        );
        masks.push(mask);
    }
    let moved = masks[0].iter().zip(&masks[1]).filter(|(a, b)| a != b).count();
    assert!(moved > 100, "the shadow moved by only {moved} pixels between the two times");
}

/// A point and a spot light on nodes under a parent: the importer reads what the file says,
/// and the frame's lights sit where the parent · child matrices composed here put them.
#[test]
fn punctual_lights_import_and_follow_their_nodes() {
    let (p, n, idx) = cube_and_marker(0.2, Vec3::ZERO);
    let parent_t = Vec3::new(1.0, 2.0, 3.0);
    let parent_r = Quat::from_rotation_y(0.7);
    let spot_t = Vec3::new(0.5, 1.5, -0.25);
    let spot_r = Quat::from_rotation_x(-0.9);
    let doc = json!({
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"name": "bulb", "type": "point", "color": [1.0, 0.8, 0.6], "intensity": 40.0, "range": 12.5},
            {"name": "cone", "type": "spot", "color": [0.2, 0.4, 1.0], "intensity": 250.0,
             "spot": {"innerConeAngle": 0.25, "outerConeAngle": 0.6}},
            {"type": "spot", "spot": {"innerConeAngle": 0.8, "outerConeAngle": 0.6}}
        ]}},
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}],
        "nodes": [
            {"mesh": 0, "children": [1, 2, 3], "translation": parent_t.to_array(), "rotation": parent_r.to_array()},
            {"translation": [0.0, 3.0, 0.0], "extensions": {"KHR_lights_punctual": {"light": 0}}},
            {"translation": spot_t.to_array(), "rotation": spot_r.to_array(), "scale": [2.0, 2.0, 2.0],
             "extensions": {"KHR_lights_punctual": {"light": 1}}},
            {"extensions": {"KHR_lights_punctual": {"light": 2}}}
        ],
        "scenes": [{"nodes": [0]}],
        "scene": 0,
    });
    let bytes = gltf_with(&[(&p, "VEC3"), (&n, "VEC3")], &idx, doc);
    let file = common::write_model("shadow-lights", &[("lights.gltf", &bytes)]);
    let model = Model::load(&file).unwrap();
    let l = &model.scene.lights;
    assert_eq!(l.lights[0].name, "bulb");
    assert_eq!(l.lights[0].kind, LightKind::Point);
    assert_eq!((l.lights[0].color, l.lights[0].intensity, l.lights[0].range), ([1.0, 0.8, 0.6], 40.0, Some(12.5)));
    assert_eq!(l.lights[1].kind, LightKind::Spot { inner: 0.25, outer: 0.6 });
    assert_eq!((l.lights[1].color, l.lights[1].intensity, l.lights[1].range), ([0.2, 0.4, 1.0], 250.0, None));
    assert_eq!(l.nodes.len(), 2, "the broken spot (inner ≥ outer) is left out");
    let warned =
        model.scene.warnings.iter().any(|w| w.contains("/extensions/KHR_lights_punctual/lights/2/spot/innerConeAngle"));
    assert!(warned, "{:?}", model.scene.warnings);

    let instance = Instance::new(&model.scene);
    let mut lights = Vec::new();
    shadow::frame_lights(&model.scene, &instance.globals, &mut lights);
    assert_eq!(lights.len(), 2);
    // Composed here: the parent's T·R, then each child's T·R·S.
    let parent = Mat4::from_translation(parent_t) * Mat4::from_quat(parent_r);
    let bulb = parent * Vec3::new(0.0, 3.0, 0.0).extend(1.0);
    let spot = parent * Mat4::from_translation(spot_t) * Mat4::from_quat(spot_r) * Mat4::from_scale(Vec3::splat(2.0));
    let spot_pos = spot.col(3).truncate();
    let spot_dir = (-spot.col(2).truncate()).normalize();
    let close = |a: &[f32], b: Vec3| (Vec3::from_slice(&a[..3]) - b).length() < 1e-5;
    assert!(close(&lights[0].position, bulb.truncate()) && lights[0].position[3] == LIGHT_POINT, "{:?}", lights[0]);
    assert_eq!(lights[0].direction[3], 12.5);
    assert!(close(&lights[0].color, Vec3::new(40.0, 32.0, 24.0)));
    assert!(close(&lights[1].position, spot_pos) && lights[1].position[3] == LIGHT_SPOT, "{:?}", lights[1]);
    assert!(close(&lights[1].direction, spot_dir), "{:?} vs {spot_dir}", lights[1].direction);
    assert!((lights[1].cone[0] - 0.25f32.cos()).abs() < 1e-6 && (lights[1].cone[1] - 0.6f32.cos()).abs() < 1e-6);
    // No directional light: nothing casts (the default key is only for files without lights).
    assert_eq!(shadow::key_light(&lights), None);
}

/// The glTF BRDF (Appendix B, written here in f64) times N·L: the dielectric's Lambert and
/// GGX specular mixed by Fresnel–Schlick from 0.04, Smith height-correlated visibility.
fn brdf_cos(base: f64, roughness: f64, n: [f64; 3], v: [f64; 3], l: [f64; 3]) -> f64 {
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let norm = |a: [f64; 3]| {
        let m = dot(a, a).sqrt();
        [a[0] / m, a[1] / m, a[2] / m]
    };
    let h = norm([l[0] + v[0], l[1] + v[1], l[2] + v[2]]);
    let (nl, nv, nh, vh) = (dot(n, l).max(0.0), dot(n, v).abs().max(1e-4), dot(n, h).max(0.0), dot(v, h).max(0.0));
    let a2 = (roughness * roughness).powi(2);
    let d = a2 / (std::f64::consts::PI * (nh * nh * (a2 - 1.0) + 1.0).powi(2));
    let vis = 0.5 / (nl * (nv * nv * (1.0 - a2) + a2).sqrt() + nv * (nl * nl * (1.0 - a2) + a2).sqrt());
    let f = 0.04 + 0.96 * (1.0 - vh).powi(5);
    ((1.0 - f) * base / std::f64::consts::PI + f * d * vis) * nl
}

/// A point light from the file over a grey plane, no environment, no tone mapping: at
/// chosen pixels the picture is KHR_lights_punctual's falloff, intensity · (1 − (d/range)⁴)₊
/// / d², times the BRDF and N·L, all computed here from the pixel's ray.
#[test]
fn a_point_light_falls_off_as_the_spec_says() {
    let s = 2.0f32;
    let p = [-s, 0.0, -s, s, 0.0, -s, s, 0.0, s, -s, 0.0, s];
    let n = [0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0];
    let (light, intensity, range, base, roughness) = ([0.3f64, 0.9, -0.2], 1.5f64, 2.5f64, 0.8f64, 0.7f64);
    let doc = json!({
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "intensity": intensity, "range": range}]}},
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [base, base, base, 1.0], "metallicFactor": 0.0, "roughnessFactor": roughness}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
        "nodes": [{"mesh": 0}, {"translation": light, "extensions": {"KHR_lights_punctual": {"light": 0}}}],
        "scenes": [{"nodes": [0, 1]}],
        "scene": 0,
    });
    let bytes = gltf_with(&[(&p, "VEC3"), (&n, "VEC3")], &[0, 2, 1, 0, 3, 2], doc);
    let file = common::write_model("shadow-point", &[("point.gltf", &bytes)]);
    let model = Model::load(&file).unwrap();
    let Some(gpu) = common::gpu() else { return };
    let mut renderer = Renderer::with_msaa(&gpu, OFFSCREEN_FORMAT, 1);
    renderer.set_scene(&gpu, &model.scene, &model.bounds);
    // No environment and no ambient; the file's point light where its node puts it.
    let mut lights = Vec::new();
    shadow::frame_lights(&model.scene, &Instance::new(&model.scene).globals, &mut lights);
    assert_eq!(lights.len(), 1);
    let none = sinew::render::LightingInputs { env: None, shadow: None, lights: &lights, ambient_sh: [[0.0; 4]; 9] };
    renderer.set_lighting(&gpu, &none);
    let look = sinew::render::Look { exposure: 0.0, tone_map: sinew::render::ToneMap::None, clay: false };
    let (w, h) = (240u32, 180u32);
    let opts = RenderOptions {
        width: w,
        height: h,
        pitch_deg: 50.0,
        show_grid: false,
        msaa: Some(1),
        look,
        ..RenderOptions::default()
    };
    let img = headless::render_image(&gpu, &mut renderer, &model, &Instance::new(&model.scene), &opts);
    let cam = opts.camera(&model);
    let inv = cam.view_projection(w as f32 / h as f32).inverse();
    let eye = cam.eye().as_dvec3();
    let srgb = |x: f64| {
        let x = x.clamp(0.0, 1.0);
        255.0 * if x <= 0.0031308 { 12.92 * x } else { 1.055 * x.powf(1.0 / 2.4) - 0.055 }
    };
    let (mut checked, mut worst) = (0, 0.0f64);
    for y in (4..h).step_by(8) {
        for x in (4..w).step_by(8) {
            let (o, d) = pixel_ray(inv, x, y, w, h);
            if d.y >= -1e-3 {
                continue;
            }
            let g = (o + d * (-o.y / d.y)).as_dvec3();
            if g.x.abs() > 1.8 || g.z.abs() > 1.8 {
                continue;
            }
            let to = glam::DVec3::from_array(light) - g;
            let dist = to.length();
            let falloff = (1.0 - (dist / range).powi(4)).clamp(0.0, 1.0) / (dist * dist);
            let v = (eye - g).normalize();
            let radiance =
                intensity * falloff * brdf_cos(base, roughness, [0.0, 1.0, 0.0], v.to_array(), (to / dist).to_array());
            if !(0.01..0.9).contains(&radiance) {
                continue;
            }
            let want = srgb(radiance);
            let got = img.get_pixel(x, y).0;
            let err = (0..3).map(|k| (got[k] as f64 - want).abs()).fold(0.0, f64::max);
            worst = worst.max(err);
            assert!(err <= 3.0, "pixel ({x}, {y}) at {g}: {got:?}, the spec gives {want:.1} (d = {dist:.3})");
            checked += 1;
        }
    }
    assert!(checked > 100, "only {checked} pixels checked");
    eprintln!("{checked} pixels within {worst:.2} of the spec's falloff");
}

/// `--shadows on|off` as a user types it: both values parse (a bool flag in clap takes no
/// value unless told to, which once made `--shadows off` an error), off changes the picture
/// only by the shadow, and anything else is refused naming the value.
#[test]
fn the_shadows_flag_takes_on_and_off() {
    let dir = common::temp_dir("shadow-flag");
    let run = |value: &str| {
        let out = dir.join(format!("{value}.png"));
        let o = std::process::Command::new(common::sinew_bin())
            .arg("render")
            .arg(common::asset("sinew.glb"))
            .args(["--size", "200x150", "--msaa", "1", "--shadows", value, "--out"])
            .arg(&out)
            .output()
            .unwrap();
        (o, out)
    };
    let (on, on_png) = run("on");
    if !on.status.success() && !common::on_ci() {
        eprintln!("skipped: no GPU adapter ({})", String::from_utf8_lossy(&on.stderr));
        return;
    }
    assert!(on.status.success(), "--shadows on: {}", String::from_utf8_lossy(&on.stderr));
    let (off, off_png) = run("off");
    assert!(off.status.success(), "--shadows off: {}", String::from_utf8_lossy(&off.stderr));
    let a = image::open(on_png).unwrap().to_rgba8();
    let b = image::open(off_png).unwrap().to_rgba8();
    let differing = a.pixels().zip(b.pixels()).filter(|(p, q)| p != q).count();
    assert!(differing > 0, "the shadow changes some pixels");
    let (bad, _) = run("maybe");
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("maybe"));
}
