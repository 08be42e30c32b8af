//! The glTF material model (#21), each check against a computation written here in f64:
//! a sphere under one directional light against the BRDF of glTF 2.0 Appendix B evaluated
//! from each pixel's ray-sphere normal; a normal-mapped plane (and a mirrored, a UV-flipped
//! and a skinned-through-a-mirrored-joint copy) against the map's normals; alpha MASK at the
//! cutoff; BLEND far before near; MikkTSpace tangents of a plane whose answer is known.

#![allow(clippy::needless_range_loop)]

mod common;

use glam::{Quat, Vec3};
use serde_json::{Value, json};
use sinew::camera::Camera;
use sinew::headless::{self, RenderOptions};
use sinew::instance::Instance;
use sinew::model::Model;
use sinew::render::{LightingInputs, Look, OFFSCREEN_FORMAT, PunctualLight, Renderer, ToneMap};

/// A GLB written piece by piece: one binary buffer, its views and accessors, and images.
#[derive(Default)]
struct Glb {
    bin: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
    images: Vec<Value>,
}

impl Glb {
    fn view(&mut self, bytes: &[u8]) -> usize {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        self.views.push(json!({ "buffer": 0, "byteOffset": self.bin.len(), "byteLength": bytes.len() }));
        self.bin.extend_from_slice(bytes);
        self.views.len() - 1
    }

    fn floats(&mut self, data: &[f32], ty: &str, comps: usize) -> usize {
        let bytes: Vec<u8> = data.iter().flat_map(|f| f.to_le_bytes()).collect();
        let view = self.view(&bytes);
        let mut acc = json!({ "bufferView": view, "componentType": 5126, "count": data.len() / comps, "type": ty });
        if ty == "VEC3" {
            let (mut lo, mut hi) = ([f32::MAX; 3], [f32::MIN; 3]);
            for p in data.chunks(3) {
                for k in 0..3 {
                    lo[k] = lo[k].min(p[k]);
                    hi[k] = hi[k].max(p[k]);
                }
            }
            acc["min"] = json!(lo);
            acc["max"] = json!(hi);
        }
        self.accessors.push(acc);
        self.accessors.len() - 1
    }

    fn indices(&mut self, idx: &[u32]) -> usize {
        let bytes: Vec<u8> = idx.iter().flat_map(|i| i.to_le_bytes()).collect();
        let view = self.view(&bytes);
        self.accessors.push(json!({ "bufferView": view, "componentType": 5125, "count": idx.len(), "type": "SCALAR" }));
        self.accessors.len() - 1
    }

    fn joints(&mut self, count: usize) -> usize {
        let view = self.view(&vec![0u8; 4 * count]);
        self.accessors.push(json!({ "bufferView": view, "componentType": 5121, "count": count, "type": "VEC4" }));
        self.accessors.len() - 1
    }

    fn png(&mut self, img: &image::RgbaImage) -> usize {
        let mut bytes = Vec::new();
        img.write_to(&mut std::io::Cursor::new(&mut bytes), image::ImageFormat::Png).unwrap();
        let view = self.view(&bytes);
        self.images.push(json!({ "bufferView": view, "mimeType": "image/png" }));
        self.images.len() - 1
    }

    /// The GLB of `doc` (its buffers, views, accessors and images are filled in).
    fn finish(mut self, mut doc: Value) -> Vec<u8> {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        doc["asset"] = json!({ "version": "2.0" });
        doc["buffers"] = json!([{ "byteLength": self.bin.len() }]);
        doc["bufferViews"] = Value::Array(self.views);
        doc["accessors"] = Value::Array(self.accessors);
        if !self.images.is_empty() {
            doc["images"] = Value::Array(self.images);
        }
        let mut text = serde_json::to_vec(&doc).unwrap();
        while !text.len().is_multiple_of(4) {
            text.push(b' ');
        }
        let total = 12 + 8 + text.len() + 8 + self.bin.len();
        let mut out = Vec::with_capacity(total);
        out.extend_from_slice(b"glTF");
        out.extend_from_slice(&2u32.to_le_bytes());
        out.extend_from_slice(&(total as u32).to_le_bytes());
        out.extend_from_slice(&(text.len() as u32).to_le_bytes());
        out.extend_from_slice(b"JSON");
        out.extend_from_slice(&text);
        out.extend_from_slice(&(self.bin.len() as u32).to_le_bytes());
        out.extend_from_slice(b"BIN\0");
        out.extend_from_slice(&self.bin);
        out
    }
}

/// A picture of `size` in linear radiance: no grid, no MSAA, 0 EV, no tone mapping.
fn linear_options(size: (u32, u32)) -> RenderOptions {
    RenderOptions {
        width: size.0,
        height: size.1,
        show_grid: false,
        msaa: Some(1),
        look: Look { exposure: 0.0, tone_map: ToneMap::None, clay: false },
        ..RenderOptions::default()
    }
}

/// A UV sphere of radius 1 at the origin: positions, normals (exact), uvs, indices.
fn sphere(g: &mut Glb, rings: usize, segments: usize) -> Value {
    let (mut p, mut n, mut uv, mut idx) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for r in 0..=rings {
        let theta = std::f64::consts::PI * r as f64 / rings as f64;
        for s in 0..=segments {
            let phi = 2.0 * std::f64::consts::PI * s as f64 / segments as f64;
            let d = [theta.sin() * phi.cos(), theta.cos(), -theta.sin() * phi.sin()];
            p.extend(d.map(|x| x as f32));
            n.extend(d.map(|x| x as f32));
            uv.extend([s as f32 / segments as f32, r as f32 / rings as f32]);
        }
    }
    let w = segments as u32 + 1;
    for r in 0..rings as u32 {
        for s in 0..segments as u32 {
            let (a, b, c, d) = (r * w + s, r * w + s + 1, (r + 1) * w + s, (r + 1) * w + s + 1);
            idx.extend([a, c, b, b, c, d]);
        }
    }
    let attributes = json!({
        "POSITION": g.floats(&p, "VEC3", 3),
        "NORMAL": g.floats(&n, "VEC3", 3),
        "TEXCOORD_0": g.floats(&uv, "VEC2", 2),
    });
    json!({ "attributes": attributes, "indices": g.indices(&idx) })
}

fn srgb_encode(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    255.0 * if x <= 0.0031308 { 12.92 * x } else { 1.055 * x.powf(1.0 / 2.4) - 0.055 }
}

type V3 = [f64; 3];
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn norm(a: V3) -> V3 {
    let l = dot(a, a).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}
fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// glTF 2.0 Appendix B, written out from the spec in f64: the BRDF times N·L of a material
/// (base colour, metallic, roughness) for normal n, view v and light l, all unit.
fn brdf_cos(base: V3, metallic: f64, roughness: f64, n: V3, v: V3, l: V3) -> V3 {
    let nl = dot(n, l);
    if nl <= 0.0 {
        return [0.0; 3];
    }
    let h = norm(add(l, v));
    let (nv, nh, vh) = (dot(n, v).abs().max(1e-4), dot(n, h).max(0.0), dot(v, h).max(0.0));
    let a = roughness * roughness;
    let a2 = a * a;
    let d = a2 / (std::f64::consts::PI * (nh * nh * (a2 - 1.0) + 1.0).powi(2));
    // Smith height-correlated: V = 0.5 / (N·L √(N·V²(1−α²)+α²) + N·V √(N·L²(1−α²)+α²)).
    let vis = 0.5 / (nl * (nv * nv * (1.0 - a2) + a2).sqrt() + nv * (nl * nl * (1.0 - a2) + a2).sqrt());
    let spec = vis * d;
    let x = (1.0 - vh).powi(5);
    let mut out = [0.0; 3];
    for c in 0..3 {
        let f_dielectric = 0.04 + 0.96 * x;
        let dielectric = (1.0 - f_dielectric) * base[c] / std::f64::consts::PI + f_dielectric * spec;
        let metal = spec * (base[c] + (1.0 - base[c]) * x);
        out[c] = ((1.0 - metallic) * dielectric + metallic * metal) * nl;
    }
    out
}

/// The test's camera: at +Z looking down −Z (no rotation), so a pixel's ray is computed here
/// from the field of view alone.
struct View {
    eye: V3,
    fov_y: f64,
    size: (u32, u32),
}

impl View {
    #[allow(clippy::field_reassign_with_default)]
    fn camera(&self) -> Camera {
        let mut c = Camera::default();
        c.target = Vec3::ZERO;
        c.rotation = Quat::IDENTITY;
        c.distance = self.eye[2] as f32;
        c.fov_y = self.fov_y as f32;
        c.scene_radius = 3.0;
        c
    }

    /// The unit ray through the centre of pixel (x, y).
    fn ray(&self, x: u32, y: u32) -> V3 {
        let (w, h) = (self.size.0 as f64, self.size.1 as f64);
        let t = (self.fov_y * 0.5).tan();
        let sx = (2.0 * (x as f64 + 0.5) / w - 1.0) * t * w / h;
        let sy = (1.0 - 2.0 * (y as f64 + 0.5) / h) * t;
        norm([sx, sy, -1.0])
    }
}

fn render(path: &std::path::Path, view: &View, lights: &[PunctualLight]) -> Option<image::RgbaImage> {
    let gpu = common::gpu()?;
    let model = Model::load(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    for w in &model.scene.warnings {
        eprintln!("warning: {w}");
    }
    let mut instance = Instance::new(&model.scene);
    instance.pose_at(&model.scene, None, 0.0, sinew::anim::sample::RotationBlend::Slerp);
    let opts = linear_options(view.size);
    // Every picture twice: by the pipelines built for these materials (what sinew draws) and
    // by the generic ones that decide every feature at run time; they must agree exactly, so
    // a variant never leaves out a normal map, a mask or a texture its material needs.
    let [special, generic] = [true, false].map(|variants| {
        let mut renderer = Renderer::with_msaa(&gpu, OFFSCREEN_FORMAT, 1);
        renderer.set_shader_variants(variants);
        renderer.set_scene(&gpu, &model.scene, &model.bounds);
        renderer.set_lighting(&gpu, &LightingInputs { env: None, shadow: None, lights, ambient_sh: [[0.0; 4]; 9] });
        headless::render_with_camera(&gpu, &mut renderer, &model, &instance, &opts, &view.camera())
    });
    let off = special.pixels().zip(generic.pixels()).filter(|(p, q)| p != q).count();
    assert_eq!(off, 0, "{}: {off} pixels differ between the shader variants and the generic pipeline", path.display());
    Some(special)
}

/// Light travelling along `d` with illuminance `e` (lux, white).
fn sun(d: V3, e: f32) -> PunctualLight {
    PunctualLight::directional(Vec3::new(d[0] as f32, d[1] as f32, d[2] as f32), [e; 3])
}

/// Tolerance for the analytic comparisons, in 8-bit sRGB steps: half a step of quantization
/// plus the rasterization (the sphere's facets: its interpolated normals are within
/// 1 − cos(π/96) of the true ones at these pixels) and f32 shading. Measured on lavapipe:
/// at most 0.63/255 over 579 sphere pixels and 492 normal-map pixels.
const ANALYTIC_TOLERANCE: f64 = 1.5;

#[test]
fn a_sphere_under_one_directional_light_matches_the_brdf() {
    let view = View { eye: [0.0, 0.0, 4.0], fov_y: 0.6, size: (240, 240) };
    let light_dir = norm([0.4, -0.5, -0.75]);
    let to_light = light_dir.map(|x| -x);
    let illuminance = 2.5;
    for (base, metallic, roughness) in
        [([0.8, 0.3, 0.2], 0.0, 0.5), ([0.9, 0.7, 0.3], 1.0, 0.35), ([0.5, 0.5, 0.5], 0.0, 1.0)]
    {
        let mut g = Glb::default();
        let prim = sphere(&mut g, 96, 192);
        let material = json!({ "pbrMetallicRoughness": {
            "baseColorFactor": [base[0], base[1], base[2], 1.0], "metallicFactor": metallic, "roughnessFactor": roughness } });
        let mut prim = prim;
        prim["material"] = json!(0);
        let doc = json!({ "scene": 0, "scenes": [{ "nodes": [0] }], "nodes": [{ "mesh": 0 }],
            "meshes": [{ "primitives": [prim] }], "materials": [material] });
        let path = common::write_model(&format!("pbr-sphere-{metallic}-{roughness}"), &[("s.glb", &g.finish(doc))]);
        let Some(img) = render(&path, &view, &[sun(light_dir, illuminance as f32)]) else { return };
        let (mut checked, mut worst) = (0, 0.0f64);
        // A grid of pixels over the sphere's disc, away from its silhouette.
        for py in (20..220).step_by(12) {
            for px in (20..220).step_by(12) {
                let d = view.ray(px, py);
                // Ray-sphere: |e + t d| = 1.
                let b = dot(view.eye, d);
                let c = dot(view.eye, view.eye) - 1.0;
                let disc = b * b - c;
                if disc <= 0.0 {
                    continue;
                }
                let t = -b - disc.sqrt();
                let hit = add(view.eye, d.map(|x| x * t));
                let n = norm(hit);
                let v = d.map(|x| -x);
                if dot(n, v) < 0.35 {
                    continue;
                }
                let want = brdf_cos(base, metallic, roughness, n, v, to_light).map(|x| srgb_encode(x * illuminance));
                let got = img.get_pixel(px, py).0;
                for k in 0..3 {
                    let err = (got[k] as f64 - want[k]).abs();
                    worst = worst.max(err);
                    assert!(
                        err <= ANALYTIC_TOLERANCE,
                        "base {base:?} metallic {metallic} roughness {roughness}: pixel ({px}, {py}) n {n:?} channel {k}: got {got:?}, want {want:?}"
                    );
                }
                checked += 1;
            }
        }
        assert!(checked >= 20, "only {checked} pixels checked");
        eprintln!("metallic {metallic} roughness {roughness}: {checked} pixels, worst {worst:.2}/255");
    }
}

/// The normal map: 16×16 texels, each a known tilt (a ripple in u and v), as 8-bit RGB.
fn bump_map() -> image::RgbaImage {
    image::RgbaImage::from_fn(16, 16, |i, j| {
        let (u, v) = ((i as f64 + 0.5) / 16.0, (j as f64 + 0.5) / 16.0);
        let n = norm([
            0.6 * (2.0 * std::f64::consts::PI * u).sin(),
            0.5 * (2.0 * std::f64::consts::PI * 2.0 * v).cos(),
            1.0,
        ]);
        let enc = |x: f64| ((x * 0.5 + 0.5) * 255.0).round() as u8;
        image::Rgba([enc(n[0]), enc(n[1]), enc(n[2]), 255])
    })
}

/// The map's normal at texel (i, j) as the shader decodes it (tangent space, unit).
fn decoded(map: &image::RgbaImage, i: u32, j: u32) -> V3 {
    let p = map.get_pixel(i, j).0;
    norm([0, 1, 2].map(|k| p[k] as f64 / 255.0 * 2.0 - 1.0))
}

/// A 2×2 plane in z = 0 facing +Z, u along +x, glTF's v down the image (v = (1 − y) / 2).
fn plane(g: &mut Glb, flip_u: bool, skinned: bool) -> Value {
    let corners = [[-1.0f32, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
    let p: Vec<f32> = corners.iter().flat_map(|c| [c[0], c[1], 0.0]).collect();
    let n: Vec<f32> = corners.iter().flat_map(|_| [0.0, 0.0, 1.0]).collect();
    let uv: Vec<f32> = corners
        .iter()
        .flat_map(|c| {
            let u = (c[0] + 1.0) / 2.0;
            [if flip_u { 1.0 - u } else { u }, (1.0 - c[1]) / 2.0]
        })
        .collect();
    let mut attributes = json!({
        "POSITION": g.floats(&p, "VEC3", 3),
        "NORMAL": g.floats(&n, "VEC3", 3),
        "TEXCOORD_0": g.floats(&uv, "VEC2", 2),
    });
    if skinned {
        attributes["JOINTS_0"] = json!(g.joints(4));
        attributes["WEIGHTS_0"] = json!(g.floats(&[1.0, 0.0, 0.0, 0.0].repeat(4), "VEC4", 4));
    }
    json!({ "attributes": attributes, "indices": g.indices(&[0, 1, 2, 0, 2, 3]), "material": if flip_u { 1 } else { 0 } })
}

#[test]
fn normal_maps_shade_as_the_map_says_mirrored_flipped_and_skinned_too() {
    let map = bump_map();
    // The UV-flipped copy's map: mirrored in u, its x (red) negated.
    let flipped = image::RgbaImage::from_fn(16, 16, |i, j| {
        let p = map.get_pixel(15 - i, j).0;
        image::Rgba([255 - p[0], p[1], p[2], 255])
    });
    let mut g = Glb::default();
    let (m0, m1) = (g.png(&map), g.png(&flipped));
    let meshes = json!([
        { "primitives": [plane(&mut g, false, false)] },
        { "primitives": [plane(&mut g, true, false)] },
        { "primitives": [plane(&mut g, false, true)] },
    ]);
    let nearest = json!([{ "magFilter": 9728, "minFilter": 9728 }]);
    let mat = |t: usize| {
        json!({ "pbrMetallicRoughness": { "metallicFactor": 0.0, "roughnessFactor": 1.0 },
        "normalTexture": { "index": t } })
    };
    // Copies at x = −4.4 (plain), −2.2 (mirrored by its node), 0 (UV-flipped), 2.2 (skinned
    // to a joint that mirrors).
    let doc = json!({
        "scene": 0, "scenes": [{ "nodes": [0, 1, 2, 3, 4] }],
        "nodes": [
            { "mesh": 0, "translation": [-3.3, 0.0, 0.0] },
            { "mesh": 0, "translation": [-1.1, 0.0, 0.0], "scale": [-1.0, 1.0, 1.0] },
            { "mesh": 1, "translation": [1.1, 0.0, 0.0] },
            { "mesh": 2, "skin": 0 },
            { "translation": [3.3, 0.0, 0.0], "scale": [-1.0, 1.0, 1.0] },
        ],
        "skins": [{ "joints": [4] }],
        "meshes": meshes,
        "materials": [mat(0), mat(1)],
        "samplers": nearest,
        "textures": [{ "source": m0, "sampler": 0 }, { "source": m1, "sampler": 0 }],
    });
    let path = common::write_model("pbr-normal-map", &[("n.glb", &g.finish(doc))]);
    let view = View { eye: [0.0, 0.0, 9.0], fov_y: 0.75, size: (480, 160) };
    let to_light = norm([-0.3, 0.4, 1.0]);
    let e = 2.0;
    let Some(img) = render(&path, &view, &[sun(to_light.map(|x| -x), e as f32)]) else { return };
    let (mut checked, mut worst) = ([0; 4], 0.0f64);
    for py in (0..160).step_by(3) {
        for px in (0..480).step_by(3) {
            let d = view.ray(px, py);
            let t = -view.eye[2] / d[2];
            let (x, y) = (view.eye[0] + t * d[0], view.eye[1] + t * d[1]);
            // Which copy, and the point in its own (object) space.
            let copy = ((x + 4.4) / 2.2).floor();
            if !(0.0..4.0).contains(&copy) {
                continue;
            }
            let copy = copy as usize;
            let cx = -3.3 + 2.2 * copy as f64;
            let mirrored = copy == 1 || copy == 3;
            let ox = if mirrored { cx - x } else { x - cx };
            if ox.abs() > 0.95 || y.abs() > 0.95 {
                continue;
            }
            // The texel under the point (of the plain map: the flipped copy shows it too).
            let (u, v) = ((ox + 1.0) / 2.0 * 16.0, (1.0 - y) / 2.0 * 16.0);
            if (u - u.round()).abs() < 0.15 || (v - v.round()).abs() < 0.15 {
                continue;
            }
            let m = decoded(&map, u.floor() as u32, v.floor() as u32);
            // Tangent +X, bitangent +Y, normal +Z in object space; a mirror in x turns x.
            let n = if mirrored { [-m[0], m[1], m[2]] } else { m };
            let vdir = d.map(|x| -x);
            let want = brdf_cos([1.0; 3], 0.0, 1.0, n, vdir, to_light).map(|c| srgb_encode(c * e));
            let got = img.get_pixel(px, py).0;
            for k in 0..3 {
                let err = (got[k] as f64 - want[k]).abs();
                worst = worst.max(err);
                assert!(
                    err <= ANALYTIC_TOLERANCE,
                    "copy {copy} at ({x:.3}, {y:.3}) n {n:?}: got {got:?}, want {want:?}"
                );
            }
            checked[copy] += 1;
        }
    }
    assert!(checked.iter().all(|&c| c >= 20), "pixels checked per copy: {checked:?}");
    eprintln!("normal map: {checked:?} pixels per copy, worst {worst:.2}/255");
}

/// A quad of `alpha`-mode material facing the camera at depth z, from x0 to x1.
fn quad(g: &mut Glb, x0: f32, x1: f32, z: f32, material: usize) -> Value {
    let p = [x0, -1.0, z, x1, -1.0, z, x1, 1.0, z, x0, 1.0, z];
    let uv = [0.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0];
    let n = [0.0, 0.0, 1.0].repeat(4);
    json!({ "attributes": { "POSITION": g.floats(&p, "VEC3", 3), "NORMAL": g.floats(&n, "VEC3", 3),
        "TEXCOORD_0": g.floats(&uv, "VEC2", 2) }, "indices": g.indices(&[0, 1, 2, 0, 2, 3]), "material": material })
}

#[test]
fn alpha_mask_cuts_exactly_at_the_cutoff() {
    // Eight texels of alpha around the cutoff 0.5 (127/255 < 0.5 ≤ 128/255).
    let alphas = [0u8, 64, 126, 127, 128, 129, 200, 255];
    let tex = image::RgbaImage::from_fn(8, 1, |i, _| image::Rgba([255, 255, 255, alphas[i as usize]]));
    let mut g = Glb::default();
    let img_index = g.png(&tex);
    let prim = quad(&mut g, -2.0, 2.0, 0.0, 0);
    let doc = json!({ "scene": 0, "scenes": [{ "nodes": [0] }], "nodes": [{ "mesh": 0 }],
        "meshes": [{ "primitives": [prim] }],
        "materials": [{ "alphaMode": "MASK", "alphaCutoff": 0.5, "emissiveFactor": [1.0, 1.0, 1.0],
            "pbrMetallicRoughness": { "baseColorTexture": { "index": 0 }, "metallicFactor": 0.0 } }],
        "samplers": [{ "magFilter": 9728, "minFilter": 9728 }],
        "textures": [{ "source": img_index, "sampler": 0 }] });
    let path = common::write_model("pbr-mask", &[("m.glb", &g.finish(doc))]);
    let view = View { eye: [0.0, 0.0, 5.0], fov_y: 0.9, size: (320, 80) };
    let Some(img) = render(&path, &view, &[]) else { return };
    let bg = common::background();
    for (i, &a) in alphas.iter().enumerate() {
        // The pixel over texel i's centre: x = −2 + 4 (i + 0.5) / 8 at y = 0.
        let x = -2.0 + 4.0 * (i as f64 + 0.5) / 8.0;
        let t = (0.9f64 * 0.5).tan();
        let px = ((x / (5.0 * t * 4.0) + 1.0) * 0.5 * 320.0) as u32;
        let p = img.get_pixel(px, 40);
        let kept = f64::from(a) / 255.0 >= 0.5;
        assert_eq!(!common::is_background(p, bg), kept, "texel {i} (alpha {a}/255): pixel {px} is {p:?}");
    }
}

#[test]
fn alpha_blend_draws_far_before_near_whatever_the_file_order() {
    let view = View { eye: [0.0, 0.0, 5.0], fov_y: 0.9, size: (160, 80) };
    let mut pictures = Vec::new();
    for near_first in [false, true] {
        let mut g = Glb::default();
        // Red far (z = −1) on the left, blue near (z = 0) on the right, overlapping in the middle.
        let far = quad(&mut g, -1.5, 0.5, -1.0, 0);
        let near = quad(&mut g, -0.5, 1.5, 0.0, 1);
        let nodes =
            if near_first { json!([{ "mesh": 1 }, { "mesh": 0 }]) } else { json!([{ "mesh": 0 }, { "mesh": 1 }]) };
        let mat = |e: [f32; 3]| {
            json!({ "alphaMode": "BLEND", "emissiveFactor": e,
            "pbrMetallicRoughness": { "baseColorFactor": [0.0, 0.0, 0.0, 0.5], "metallicFactor": 0.0 } })
        };
        let doc = json!({ "scene": 0, "scenes": [{ "nodes": [0, 1] }], "nodes": nodes,
            "meshes": [{ "primitives": [far] }, { "primitives": [near] }],
            "materials": [mat([1.0, 0.0, 0.0]), mat([0.0, 0.0, 1.0])] });
        let path = common::write_model(&format!("pbr-blend-{near_first}"), &[("b.glb", &g.finish(doc))]);
        let Some(img) = render(&path, &view, &[]) else { return };
        pictures.push(img);
    }
    // At the centre both overlap: near over (far over background), each at alpha 0.5, in
    // linear light (the target blends linear values).
    let c = sinew::render::CLEAR_COLOR;
    let bg = [c.r, c.g, c.b];
    let far = [1.0, 0.0, 0.0];
    let near = [0.0, 0.0, 1.0];
    let want: Vec<f64> = (0..3).map(|k| srgb_encode(near[k] * 0.5 + (far[k] * 0.5 + bg[k] * 0.5) * 0.5)).collect();
    for (order, img) in pictures.iter().enumerate() {
        let got = img.get_pixel(80, 40).0;
        for k in 0..3 {
            assert!((got[k] as f64 - want[k]).abs() <= 2.0, "file order {order}: got {got:?}, want {want:?}");
        }
    }
}

#[test]
fn single_sided_materials_show_their_front_only_and_a_mirror_keeps_the_front() {
    // Five emissive quads in a row, 2 wide, seen from +z. A quad "facing" the camera winds
    // counter-clockwise seen from +z (its normal +z); one facing away winds the other way.
    // glTF: a single-sided material is culled from behind; a double-sided one is not; a
    // mirrored node (det < 0) flips which winding is the front, so the same quad under it
    // faces the same way in the world and is shown or hidden the same.
    let cases: [(&str, bool, bool, bool, bool); 5] = [
        // (what, faces the camera, double-sided, mirrored, shown)
        ("single-sided, front", true, false, false, true),
        ("single-sided, back", false, false, false, false),
        ("double-sided, back", false, true, false, true),
        ("single-sided, front, mirrored", true, false, true, true),
        ("single-sided, back, mirrored", false, false, true, false),
    ];
    let mut g = Glb::default();
    let mut meshes = Vec::new();
    let mut nodes = Vec::new();
    for (i, &(_, facing, double_sided, mirrored, _)) in cases.iter().enumerate() {
        // Local x from −0.9 to 0.9 about the node's centre; a mirrored node has scale x −1.
        let p = [-0.9f32, -1.0, 0.0, 0.9, -1.0, 0.0, 0.9, 1.0, 0.0, -0.9, 1.0, 0.0];
        let z = if facing { 1.0 } else { -1.0 };
        let n = [0.0, 0.0, z].repeat(4);
        // Under a mirror the counter-clockwise local triangle shows clockwise on screen, so a
        // quad meant to face the camera keeps its local winding and its local +z normal.
        let idx: [u32; 6] = if facing { [0, 1, 2, 0, 2, 3] } else { [0, 2, 1, 0, 3, 2] };
        meshes.push(json!({ "primitives": [{ "attributes": { "POSITION": g.floats(&p, "VEC3", 3),
            "NORMAL": g.floats(&n, "VEC3", 3) }, "indices": g.indices(&idx), "material": usize::from(double_sided) }] }));
        let x = -4.0 + 2.0 * i as f32;
        let scale = if mirrored { [-1.0, 1.0, 1.0] } else { [1.0, 1.0, 1.0] };
        nodes.push(json!({ "mesh": i, "translation": [x, 0.0, 0.0], "scale": scale }));
    }
    let mat = |double: bool| {
        json!({ "doubleSided": double, "emissiveFactor": [1.0, 1.0, 1.0],
            "pbrMetallicRoughness": { "baseColorFactor": [0.0, 0.0, 0.0, 1.0], "metallicFactor": 0.0 } })
    };
    let doc = json!({ "scene": 0, "scenes": [{ "nodes": (0..cases.len()).collect::<Vec<_>>() }], "nodes": nodes,
        "meshes": meshes, "materials": [mat(false), mat(true)] });
    let path = common::write_model("pbr-sides", &[("s.glb", &g.finish(doc))]);
    let view = View { eye: [0.0, 0.0, 6.0], fov_y: 0.9, size: (400, 80) };
    let Some(img) = render(&path, &view, &[]) else { return };
    let bg = common::background();
    for (i, &(what, .., shown)) in cases.iter().enumerate() {
        // The pixel over quad i's centre (x = −4 + 2i at y = 0, z = 0).
        let x = -4.0 + 2.0 * i as f64;
        let half_width = 6.0 * (0.9f64 * 0.5).tan() * 5.0;
        let px = ((x / half_width + 1.0) * 0.5 * 400.0) as u32;
        let p = img.get_pixel(px, 40);
        assert_eq!(!common::is_background(p, bg), shown, "{what}: pixel {px} is {p:?}");
    }
}

#[test]
fn a_skin_that_mirrors_some_vertices_and_not_others_is_drawn_from_both_sides() {
    // One single-sided quad at z = 0 turned away from the camera, two corners weighted to
    // joint 0 and two to joint 1. Joint 1 either is the identity (the quad shows its back:
    // culled) or mirrors z, which moves no vertex of the quad but makes its corners disagree
    // on which side is the front: then both sides are drawn.
    for (mirror, shown) in [(false, false), (true, true)] {
        let mut g = Glb::default();
        let p = [-1.0f32, -1.0, 0.0, 1.0, -1.0, 0.0, 1.0, 1.0, 0.0, -1.0, 1.0, 0.0];
        let n = [0.0, 0.0, -1.0].repeat(4);
        let joints: Vec<u8> = [[0u8, 0, 0, 0], [1, 0, 0, 0], [1, 0, 0, 0], [0, 0, 0, 0]].concat();
        let view = g.view(&joints);
        g.accessors.push(json!({ "bufferView": view, "componentType": 5121, "count": 4, "type": "VEC4" }));
        let joints = g.accessors.len() - 1;
        let prim = json!({ "attributes": { "POSITION": g.floats(&p, "VEC3", 3), "NORMAL": g.floats(&n, "VEC3", 3),
            "JOINTS_0": joints, "WEIGHTS_0": g.floats(&[1.0, 0.0, 0.0, 0.0].repeat(4), "VEC4", 4) },
            "indices": g.indices(&[0, 2, 1, 0, 3, 2]), "material": 0 });
        let joint1 = if mirror { json!({ "scale": [1.0, 1.0, -1.0] }) } else { json!({}) };
        let doc = json!({ "scene": 0, "scenes": [{ "nodes": [0, 1, 2] }],
            "nodes": [{ "mesh": 0, "skin": 0 }, {}, joint1], "skins": [{ "joints": [1, 2] }],
            "meshes": [{ "primitives": [prim] }],
            "materials": [{ "emissiveFactor": [1.0, 1.0, 1.0],
                "pbrMetallicRoughness": { "baseColorFactor": [0.0, 0.0, 0.0, 1.0], "metallicFactor": 0.0 } }] });
        let path = common::write_model(&format!("pbr-mixed-mirror-{mirror}"), &[("m.glb", &g.finish(doc))]);
        let view = View { eye: [0.0, 0.0, 5.0], fov_y: 0.9, size: (160, 80) };
        let Some(img) = render(&path, &view, &[]) else { return };
        let p = img.get_pixel(80, 40);
        assert_eq!(!common::is_background(p, common::background()), shown, "joint 1 mirrors: {mirror}; centre {p:?}");
    }
}

#[test]
fn mikktspace_tangents_of_a_plane_are_the_known_ones() {
    // A normal-mapped plane without TANGENT: the importer computes MikkTSpace tangents, +X
    // with w = +1 for u along +x and v down the image; −X with w = −1 when u is mirrored.
    for flip in [false, true] {
        let mut g = Glb::default();
        let map = g.png(&bump_map());
        let prim = plane(&mut g, flip, false);
        let doc = json!({ "scene": 0, "scenes": [{ "nodes": [0] }], "nodes": [{ "mesh": 0 }],
            "meshes": [{ "primitives": [prim] }],
            "materials": [{ "normalTexture": { "index": 0 } }, { "normalTexture": { "index": 0 } }],
            "textures": [{ "source": map }] });
        let path = common::write_model(&format!("pbr-tangents-{flip}"), &[("t.glb", &g.finish(doc))]);
        let model = Model::load(&path).unwrap();
        let p = &model.scene.meshes[0].primitives[0];
        let want = if flip { [-1.0, 0.0, 0.0, -1.0] } else { [1.0, 0.0, 0.0, 1.0] };
        assert_eq!(p.tangents.len(), 4);
        for t in &p.tangents {
            assert!((0..4).all(|k| (t[k] - want[k]).abs() < 1e-5), "flip {flip}: {t:?} != {want:?}");
        }
    }
}

#[test]
fn materials_import_every_factor_texture_and_sampler() {
    let mut g = Glb::default();
    let img = g.png(&bump_map());
    let prim = plane(&mut g, false, false);
    let doc = json!({ "scene": 0, "scenes": [{ "nodes": [0] }], "nodes": [{ "mesh": 0 }],
        "meshes": [{ "primitives": [prim] }],
        "extensionsUsed": ["KHR_materials_emissive_strength"],
        "materials": [{
            "pbrMetallicRoughness": { "baseColorFactor": [0.1, 0.2, 0.3, 0.4], "metallicFactor": 0.25, "roughnessFactor": 0.75,
                "baseColorTexture": { "index": 0 }, "metallicRoughnessTexture": { "index": 1, "texCoord": 1 } },
            "normalTexture": { "index": 0, "scale": 0.5 }, "occlusionTexture": { "index": 1, "strength": 0.3 },
            "emissiveTexture": { "index": 0 }, "emissiveFactor": [1.0, 0.5, 0.0],
            "extensions": { "KHR_materials_emissive_strength": { "emissiveStrength": 4.0 } },
            "alphaMode": "MASK", "alphaCutoff": 0.25, "doubleSided": true }, { "normalTexture": { "index": 0 } }],
        "samplers": [{ "magFilter": 9728, "minFilter": 9985, "wrapS": 33071, "wrapT": 33648 }],
        "textures": [{ "source": img }, { "source": img, "sampler": 0 }] });
    let path = common::write_model("pbr-materials", &[("m.glb", &g.finish(doc))]);
    let scene = Model::load(&path).unwrap().scene;
    use sinew::scene::{AlphaMode, Filter, Wrap};
    let m = &scene.materials[0];
    assert_eq!(m.base_color, [0.1, 0.2, 0.3, 0.4]);
    assert_eq!((m.metallic, m.roughness, m.normal_scale, m.occlusion_strength), (0.25, 0.75, 0.5, 0.3));
    assert_eq!(m.emissive, [4.0, 2.0, 0.0]);
    assert_eq!((m.alpha_mode, m.alpha_cutoff, m.double_sided), (AlphaMode::Mask, 0.25, true));
    let mr = m.metallic_roughness_texture.unwrap();
    assert_eq!(mr.tex_coord, 1);
    assert_eq!(
        (mr.sampler.mag, mr.sampler.min, mr.sampler.mipmap),
        (Filter::Nearest, Filter::Linear, Some(Filter::Nearest))
    );
    assert_eq!((mr.sampler.wrap_s, mr.sampler.wrap_t), (Wrap::ClampToEdge, Wrap::MirroredRepeat));
    // One image, decoded once, used by every slot.
    assert_eq!(scene.textures.len(), 1);
    assert!(m.texture_slots().iter().all(|t| t.is_some_and(|t| t.image == 0)));
}

#[test]
fn out_of_range_factors_are_clamped_with_a_warning_naming_the_pointer() {
    let mut g = Glb::default();
    let prim = plane(&mut g, false, false);
    let doc = json!({ "scene": 0, "scenes": [{ "nodes": [0] }], "nodes": [{ "mesh": 0 }],
        "meshes": [{ "primitives": [prim] }],
        "materials": [{ "pbrMetallicRoughness": { "roughnessFactor": 1.5 } }, {}] });
    let path = common::write_model("pbr-range", &[("r.glb", &g.finish(doc))]);
    let Ok(model) = Model::load(&path) else { return };
    let w = model.scene.warnings.join("\n");
    assert!(w.contains("/materials/0/pbrMetallicRoughness/roughnessFactor"), "{w}");
    assert_eq!(model.scene.materials[0].roughness, 1.0);
}

/// The single-scattering directional albedo of GGX with F = 1 (what the split-sum LUT's
/// A + B holds for a white metal), ∫ D·V·4·(n·l)(v·h)/(n·h) over GGX-sampled half vectors,
/// in f64 with 4096 Hammersley samples.
fn single_scattering_albedo(n_dot_v: f64, roughness: f64) -> f64 {
    let a = (roughness * roughness).max(1e-4);
    let v = [(1.0 - n_dot_v * n_dot_v).max(0.0).sqrt(), 0.0, n_dot_v];
    let count = 4096u32;
    let mut sum = 0.0;
    for i in 0..count {
        let e1 = (i as f64 + 0.5) / count as f64;
        let e2 = (i.reverse_bits() as f64) / 4_294_967_296.0;
        let phi = 2.0 * std::f64::consts::PI * e2;
        let cos_t = ((1.0 - e1) / (1.0 + (a * a - 1.0) * e1)).sqrt();
        let sin_t = (1.0 - cos_t * cos_t).sqrt();
        let h = [sin_t * phi.cos(), sin_t * phi.sin(), cos_t];
        let vh = dot(v, h);
        let l = [2.0 * vh * h[0] - v[0], 2.0 * vh * h[1] - v[1], 2.0 * vh * h[2] - v[2]];
        let (nl, nh) = (l[2], h[2]);
        if nl <= 0.0 || vh <= 0.0 {
            continue;
        }
        let a2 = a * a;
        let vis =
            0.5 / (nl * (n_dot_v * n_dot_v * (1.0 - a2) + a2).sqrt() + n_dot_v * (nl * nl * (1.0 - a2) + a2).sqrt());
        sum += vis * 4.0 * nl * vh / nh;
    }
    sum / count as f64
}

#[test]
fn white_furnace_spheres_vanish_into_a_uniform_environment() {
    let Some(gpu) = common::gpu() else { return };
    let roughness = [0.0, 0.25, 0.5, 0.75, 1.0];
    let mut g = Glb::default();
    let prim = sphere(&mut g, 48, 96);
    let (mut meshes, mut nodes, mut materials, mut centres) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (row, metallic) in [(0, 0.0), (1, 1.0)] {
        for (col, &r) in roughness.iter().enumerate() {
            let mut p = prim.clone();
            p["material"] = json!(materials.len());
            materials.push(json!({ "pbrMetallicRoughness": { "baseColorFactor": [1.0, 1.0, 1.0, 1.0],
                "metallicFactor": metallic, "roughnessFactor": r } }));
            let c = [-5.0 + 2.5 * col as f64, 1.25 - 2.5 * row as f64, 0.0];
            nodes.push(json!({ "mesh": meshes.len(), "translation": c }));
            meshes.push(json!({ "primitives": [p] }));
            centres.push((c, metallic, r));
        }
    }
    let doc = json!({ "scene": 0, "scenes": [{ "nodes": (0..nodes.len()).collect::<Vec<_>>() }], "nodes": nodes,
        "meshes": meshes, "materials": materials });
    let path = common::write_model("pbr-furnace", &[("f.glb", &g.finish(doc))]);
    let white = sinew::env::Environment::uniform([1.0; 3], 64, 32);
    let view = View { eye: [0.0, 0.0, 14.0], fov_y: 0.5, size: (500, 200) };
    let img = render_in_environment(&gpu, &path, white, true, &view);
    let background = img.get_pixel(2, 2).0;
    assert!(background[..3].iter().all(|&c| c >= 254), "the background is the white environment: {background:?}");
    // Tolerance: 8-bit steps of sRGB near white are 0.008 in linear; 3 steps cover the
    // cube's and LUT's half floats and their filtering.
    const TOLERANCE: f64 = 3.0;
    let mut worst_loss: Vec<f64> = vec![0.0; roughness.len()];
    let mut checked = 0;
    for py in 0..200 {
        for px in 0..500 {
            let d = view.ray(px, py);
            for &(c, metallic, r) in &centres {
                let o = [view.eye[0] - c[0], view.eye[1] - c[1], view.eye[2] - c[2]];
                let b = dot(o, d);
                let disc = b * b - (dot(o, o) - 1.0);
                if disc <= 0.0 {
                    continue;
                }
                let t = -b - disc.sqrt();
                let n = norm(add(o, d.map(|x| x * t)));
                let nv = -dot(n, d);
                if nv < 0.3 {
                    continue;
                }
                // Dielectric: mix(diffuse, specular, F) of a white surface under white light is
                // 1 whatever F. A white metal keeps A + B of the split sum by single scattering;
                // the multiple-scattering term (Fdez-Agüera 2019, as the Khronos renderer adds
                // it) gives back exactly the rest for F0 = 1, so every sphere should vanish.
                let single = if metallic == 1.0 { single_scattering_albedo(nv, r) } else { 1.0 };
                let k = roughness.iter().position(|&x| x == r).unwrap();
                if metallic == 1.0 {
                    worst_loss[k] = worst_loss[k].max(1.0 - single);
                }
                let want = srgb_encode(1.0);
                let got = img.get_pixel(px, py).0;
                for ch in 0..3 {
                    assert!(
                        (got[ch] as f64 - want).abs() <= TOLERANCE,
                        "metallic {metallic} roughness {r} at ({px}, {py}), n·v {nv:.3}: got {got:?}, want {want:.1}"
                    );
                }
                checked += 1;
            }
        }
    }
    assert!(checked > 2000, "only {checked} sphere pixels");
    // The energy single scattering alone would lose (what the multiple-scattering term gives
    // back), largest at the roughest white metal: from the f64 integral at these pixels
    // (n·v ≥ 0.3), roughness 0: 0, 0.25: 2.7%, 0.5: 16%, 0.75: 37%, 1: 69%; bounded at 1%, 5%,
    // 20%, 45%, 75% so a change in the LUT's model shows.
    eprintln!(
        "white furnace: {checked} sphere pixels within {TOLERANCE}/255 of the background; single scattering alone would lose per roughness {roughness:?}: {worst_loss:.3?}"
    );
    let bounds = [0.01, 0.05, 0.2, 0.45, 0.75];
    assert!(worst_loss.iter().zip(bounds).all(|(l, b)| *l < b), "{worst_loss:?} over {bounds:?}");
}

/// The test's smooth grey sky over a dark floor, brighter towards +X: strongly directional,
/// so where the image-based light gathers from matters, and smooth, so the cube's resolution
/// does not.
fn sky(d: V3) -> f64 {
    let s = 0.5 + 0.5 * (3.0 * d[1]).tanh();
    (0.08 + 0.9 * s) * (0.75 + 0.25 * d[0])
}

/// A point of the 2-D Hammersley set, rotated by a per-pixel offset (Cranley–Patterson) so
/// neighbouring pixels do not share one pattern.
fn hammersley(i: u32, n: u32, shift: [f64; 2]) -> [f64; 2] {
    let a = ((i as f64 + 0.5) / n as f64 + shift[0]).fract();
    let b = (i.reverse_bits() as f64 / 4_294_967_296.0 + shift[1]).fract();
    [a, b]
}

/// An orthonormal frame (t, b) around the unit n.
fn frame(n: V3) -> (V3, V3) {
    let up = if n[2].abs() < 0.999 { [0.0, 0.0, 1.0] } else { [1.0, 0.0, 0.0] };
    let t = norm([up[1] * n[2] - up[2] * n[1], up[2] * n[0] - up[0] * n[2], up[0] * n[1] - up[1] * n[0]]);
    (t, [n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2], n[0] * t[1] - n[1] * t[0]])
}

fn along(t: V3, b: V3, n: V3, x: f64, y: f64, z: f64) -> V3 {
    [t[0] * x + b[0] * y + n[0] * z, t[1] * x + b[1] * y + n[1] * z, t[2] * x + b[2] * y + n[2] * z]
}

/// The single-scattering reflection of `sky` by glTF's BRDF (`brdf_cos`, grey material):
/// ∫ L(l) f(l, v) (n·l) dl in f64, light directions from GGX-sampled half vectors.
fn reflected_single(base: f64, metallic: f64, roughness: f64, n: V3, v: V3, shift: [f64; 2]) -> f64 {
    let a = (roughness * roughness).max(1e-3);
    let (t, b) = frame(n);
    let count = 1024;
    let mut sum = 0.0;
    for i in 0..count {
        let [e1, e2] = hammersley(i, count, shift);
        let phi = 2.0 * std::f64::consts::PI * e2;
        let cos_t = ((1.0 - e1) / (1.0 + (a * a - 1.0) * e1)).sqrt();
        let sin_t = (1.0 - cos_t * cos_t).sqrt();
        let h = along(t, b, n, sin_t * phi.cos(), sin_t * phi.sin(), cos_t);
        let vh = dot(v, h);
        let l = [2.0 * vh * h[0] - v[0], 2.0 * vh * h[1] - v[1], 2.0 * vh * h[2] - v[2]];
        if dot(n, l) <= 0.0 || vh <= 0.0 {
            continue;
        }
        // pdf(l) = D(h)(n·h) / (4 v·h).
        let a2 = a * a;
        let d = a2 / (std::f64::consts::PI * (cos_t * cos_t * (a2 - 1.0) + 1.0).powi(2));
        let pdf = d * cos_t / (4.0 * vh);
        sum += sky(l) * brdf_cos([base; 3], metallic, roughness, n, v, l)[0] / pdf;
    }
    sum / count as f64
}

/// Kulla & Conty's (2017) multiple-scattering lobe f_ms = F_ms (1 − E(μo))(1 − E(μi)) /
/// (π (1 − E_avg)), F_ms = F_avg² E_avg / (1 − F_avg (1 − E_avg)), integrated against `sky`
/// in f64 (cosine-sampled light directions); E from `single_scattering_albedo`.
fn reflected_multiple(f0: f64, n: V3, n_dot_v: f64, albedo: &[f64]) -> f64 {
    let e = |mu: f64| {
        let x = mu.clamp(0.0, 1.0) * (albedo.len() - 1) as f64;
        let (i, f) = (x.floor() as usize, x.fract());
        albedo[i] * (1.0 - f) + albedo[(i + 1).min(albedo.len() - 1)] * f
    };
    let e_avg = (0..256).map(|k| (k as f64 + 0.5) / 256.0).map(|mu| 2.0 * e(mu) * mu / 256.0).sum::<f64>();
    let f_avg = f0 + (1.0 - f0) / 21.0;
    let f_ms = f_avg * f_avg * e_avg / (1.0 - f_avg * (1.0 - e_avg));
    let (t, b) = frame(n);
    let count = 1024;
    let mut sum = 0.0;
    for i in 0..count {
        let [e1, e2] = hammersley(i, count, [0.0, 0.0]);
        let (cos_t, sin_t, phi) = ((1.0 - e1).sqrt(), e1.sqrt(), 2.0 * std::f64::consts::PI * e2);
        let l = along(t, b, n, sin_t * phi.cos(), sin_t * phi.sin(), cos_t);
        // Cosine sampling: pdf = cos/π, so f·cos/pdf = π f.
        sum += sky(l) * (1.0 - e(cos_t)) / (1.0 - e_avg);
    }
    f_ms * (1.0 - e(n_dot_v)) * sum / count as f64
}

/// Image-based light against physics: under a smooth, strongly directional sky, black
/// dielectrics (specular alone) and white metals reflect what the f64 integral of glTF's BRDF
/// (single scattering, `reflected_single`) plus Kulla & Conty's multiple-scattering lobe
/// (`reflected_multiple`) gives, within what the split sum itself costs (mean |error| over
/// each sphere's pixels at n·v ≥ 0.2, measured on lavapipe 3.7%, 5.5%, 3.3%, 2.1%). The
/// bounds fail for the weighting sinew had before (the Khronos renderer's roughness-dependent
/// Fresnel, the multiple scattering lit by the mirror's radiance, the lobe read along the
/// mirror: 17.6%, 22.2%, 12.0%, 13.7%), and for each of those three alone: with the
/// Fresnel 17.3%, 16.5% on the dielectrics; along the mirror 10.6%, 7.3%, 5.4%; multiple
/// scattering by radiance 7.9%, 4.9% on the metals.
#[test]
fn image_based_light_matches_the_f64_integral_under_a_directional_sky() {
    let Some(gpu) = common::gpu() else { return };
    // (metallic, roughness, base, bound on the mean |relative error| over the sphere's pixels)
    let spheres = [(0.0, 0.3, 0.0, 0.05), (0.0, 0.6, 0.0, 0.08), (1.0, 0.6, 1.0, 0.06), (1.0, 1.0, 1.0, 0.04)];
    let mut g = Glb::default();
    let prim = sphere(&mut g, 48, 96);
    let (mut meshes, mut nodes, mut materials) = (Vec::new(), Vec::new(), Vec::new());
    let centre = |k: usize| [-3.75 + 2.5 * k as f64, 0.0, 0.0];
    for (k, &(metallic, r, base, _)) in spheres.iter().enumerate() {
        let mut p = prim.clone();
        p["material"] = json!(k);
        materials.push(json!({ "pbrMetallicRoughness": { "baseColorFactor": [base, base, base, 1.0],
            "metallicFactor": metallic, "roughnessFactor": r } }));
        nodes.push(json!({ "mesh": k, "translation": centre(k) }));
        meshes.push(json!({ "primitives": [p] }));
    }
    let doc = json!({ "scene": 0, "scenes": [{ "nodes": (0..nodes.len()).collect::<Vec<_>>() }], "nodes": nodes,
        "meshes": meshes, "materials": materials });
    let path = common::write_model("pbr-sky", &[("s.glb", &g.finish(doc))]);
    let env = sinew::env::Environment::from_fn("sky", 256, 128, |d| [sky(d); 3]);
    let view = View { eye: [0.0, 0.0, 12.0], fov_y: 0.45, size: (480, 160) };
    let img = render_in_environment(&gpu, &path, env, false, &view);
    let linear = |c: u8| {
        let s = c as f64 / 255.0;
        if s <= 0.04045 { s / 12.92 } else { ((s + 0.055) / 1.055).powf(2.4) }
    };
    for (k, &(metallic, r, base, bound)) in spheres.iter().enumerate() {
        let albedo: Vec<f64> = (0..=32).map(|i| single_scattering_albedo((i as f64 / 32.0).max(1e-3), r)).collect();
        let f0 = if metallic == 1.0 { base } else { 0.04 };
        let c = centre(k);
        let (mut n_px, mut err, mut signed) = (0, 0.0, 0.0);
        for py in (0..view.size.1).step_by(2) {
            for px in (0..view.size.0).step_by(2) {
                let d = view.ray(px, py);
                let o = [view.eye[0] - c[0], view.eye[1] - c[1], view.eye[2] - c[2]];
                let b = dot(o, d);
                let disc = b * b - (dot(o, o) - 1.0);
                if disc <= 0.0 {
                    continue;
                }
                let n = norm(add(o, d.map(|x| x * (-b - disc.sqrt()))));
                let v = d.map(|x| -x);
                let nv = dot(n, v);
                // Away from the silhouette, where the sphere's facets and the pixel's
                // coverage dominate.
                if nv < 0.2 {
                    continue;
                }
                let shift = [(px as f64 * 0.618).fract(), (py as f64 * 0.382).fract()];
                let want = reflected_single(base, metallic, r, n, v, shift) + reflected_multiple(f0, n, nv, &albedo);
                let got = linear(img.get_pixel(px, py).0[0]);
                err += (got - want).abs() / want;
                signed += (got - want) / want;
                n_px += 1;
            }
        }
        assert!(n_px > 100, "only {n_px} pixels of sphere {k}");
        let (err, signed) = (err / n_px as f64, signed / n_px as f64);
        eprintln!(
            "metallic {metallic} roughness {r}: {n_px} px, mean |error| {:.1}% (signed {:+.1}%) of the f64 integral",
            100.0 * err,
            100.0 * signed
        );
        assert!(err <= bound, "metallic {metallic} roughness {r}: mean |error| {err:.3} over {bound}");
    }
}

/// The model at `path` lit by `env` alone (no punctual light, no tone mapping), seen from
/// `view`.
fn render_in_environment(
    gpu: &sinew::render::Gpu,
    path: &std::path::Path,
    env: sinew::env::Environment,
    background: bool,
    view: &View,
) -> image::RgbaImage {
    let model = Model::load(path).unwrap();
    let mut instance = Instance::new(&model.scene);
    instance.pose_at(&model.scene, None, 0.0, sinew::anim::sample::RotationBlend::Slerp);
    let mut renderer = Renderer::with_msaa(gpu, OFFSCREEN_FORMAT, 1);
    renderer.set_scene(gpu, &model.scene, &model.bounds);
    let env = sinew::env::EnvOptions {
        environment: Some(std::sync::Arc::new(env)),
        rotate_deg: 0.0,
        intensity: 1.0,
        background,
    };
    headless::set_environment(gpu, &mut renderer, &env).unwrap();
    let maps = renderer.env.maps.as_ref().unwrap();
    let (specular, lut, sh, mips) = (maps.specular.clone(), maps.brdf_lut.clone(), maps.sh, maps.mip_count);
    let view_env = sinew::render::lighting::EnvironmentView {
        specular: &specular,
        mip_count: mips,
        brdf_lut: &lut,
        sh,
        world_to_env: glam::Mat3::IDENTITY,
        intensity: 1.0,
    };
    renderer.set_lighting(
        gpu,
        &LightingInputs { env: Some(view_env), shadow: None, lights: &[], ambient_sh: [[0.0; 4]; 9] },
    );
    let opts = linear_options(view.size);
    headless::render_with_camera(gpu, &mut renderer, &model, &instance, &opts, &view.camera())
}
