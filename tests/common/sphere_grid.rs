//! Scenes for image comparisons of the material model: a metal-rough sphere grid as a GLB, and
//! an equirectangular Radiance `.hdr` writer (RGBE with the new run-length scanlines, which
//! three.js's HDRLoader and the `image` crate both read).
#![allow(dead_code)]

use serde_json::json;

/// The grid's layout: `COLS` roughness steps 0…1 left to right; row 0 (top) metal, row 1
/// (bottom) dielectric.
pub const COLS: usize = 5;
pub const ROWS: usize = 2;
pub const RADIUS: f32 = 0.4;
pub const SPACING: f32 = 1.0;
/// Linear base colours: a gold-like metal and a brick-red dielectric.
pub const METAL_COLOUR: [f32; 3] = [0.95, 0.72, 0.35];
pub const DIELECTRIC_COLOUR: [f32; 3] = [0.70, 0.16, 0.10];

/// Centre of sphere (`col`, `row`).
pub fn centre(col: usize, row: usize) -> [f32; 3] {
    let x = (col as f32 - (COLS as f32 - 1.0) * 0.5) * SPACING;
    let y = ((ROWS as f32 - 1.0) * 0.5 - row as f32) * SPACING;
    [x, y, 0.0]
}

/// Roughness of column `col`: 0, 0.25, …, 1.
pub fn roughness(col: usize) -> f32 {
    col as f32 / (COLS as f32 - 1.0)
}

/// A UV sphere of `RADIUS` (`seg` around, `seg / 2` rings): positions, normals, UVs, u32 indices.
fn uv_sphere(seg: usize) -> (Vec<f32>, Vec<f32>, Vec<f32>, Vec<u32>) {
    let rings = seg / 2;
    let (mut p, mut n, mut uv, mut idx) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for r in 0..=rings {
        let theta = std::f64::consts::PI * r as f64 / rings as f64;
        for s in 0..=seg {
            let phi = 2.0 * std::f64::consts::PI * s as f64 / seg as f64;
            let d = [theta.sin() * phi.cos(), theta.cos(), -theta.sin() * phi.sin()];
            n.extend(d.iter().map(|&c| c as f32));
            p.extend(d.iter().map(|&c| (c * RADIUS as f64) as f32));
            uv.extend([s as f32 / seg as f32, r as f32 / rings as f32]);
        }
    }
    let w = seg as u32 + 1;
    for r in 0..rings as u32 {
        for s in 0..seg as u32 {
            let (a, b) = (r * w + s, (r + 1) * w + s);
            // Counter-clockwise seen from outside.
            idx.extend([a, b, a + 1, a + 1, b, b + 1]);
        }
    }
    (p, n, uv, idx)
}

fn push_bytes(bin: &mut Vec<u8>, views: &mut Vec<serde_json::Value>, bytes: &[u8], target: u32) -> usize {
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    views.push(json!({ "buffer": 0, "byteOffset": bin.len(), "byteLength": bytes.len(), "target": target }));
    bin.extend_from_slice(bytes);
    views.len() - 1
}

/// The sphere grid as a GLB: one shared sphere mesh per material (`COLS × ROWS` materials and
/// nodes), and a directional light of intensity `light_lux` (KHR_lights_punctual, travelling
/// along −Y·0.6 − Z·0.8 rotated, see the node) so a viewer that adds its own key light to files
/// without lights uses this one; 0 keeps the picture image-based only.
pub fn sphere_grid_glb(light_lux: f32) -> Vec<u8> {
    let (p, n, uv, idx) = uv_sphere(64);
    let f32s = |v: &[f32]| v.iter().flat_map(|f| f.to_le_bytes()).collect::<Vec<u8>>();
    let (mut bin, mut views) = (Vec::new(), Vec::new());
    let vp = push_bytes(&mut bin, &mut views, &f32s(&p), 34962);
    let vn = push_bytes(&mut bin, &mut views, &f32s(&n), 34962);
    let vt = push_bytes(&mut bin, &mut views, &f32s(&uv), 34962);
    let vi = push_bytes(&mut bin, &mut views, &idx.iter().flat_map(|i| i.to_le_bytes()).collect::<Vec<u8>>(), 34963);
    let count = p.len() / 3;
    let accessors = json!([
        { "bufferView": vp, "componentType": 5126, "type": "VEC3", "count": count,
          "min": [-RADIUS, -RADIUS, -RADIUS], "max": [RADIUS, RADIUS, RADIUS] },
        { "bufferView": vn, "componentType": 5126, "type": "VEC3", "count": count },
        { "bufferView": vt, "componentType": 5126, "type": "VEC2", "count": count },
        { "bufferView": vi, "componentType": 5125, "type": "SCALAR", "count": idx.len() }
    ]);
    let (mut materials, mut meshes, mut nodes) = (Vec::new(), Vec::new(), Vec::new());
    for row in 0..ROWS {
        for col in 0..COLS {
            let metal = row == 0;
            let c = if metal { METAL_COLOUR } else { DIELECTRIC_COLOUR };
            materials.push(
                json!({ "name": format!("{}-r{:.2}", if metal { "metal" } else { "dielectric" }, roughness(col)),
                "pbrMetallicRoughness": { "baseColorFactor": [c[0], c[1], c[2], 1.0],
                "metallicFactor": if metal { 1.0 } else { 0.0 }, "roughnessFactor": roughness(col) } }),
            );
            meshes.push(json!({ "primitives": [{ "attributes": { "POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2 },
                "indices": 3, "material": materials.len() - 1 }] }));
            nodes.push(json!({ "name": format!("sphere-{col}-{row}"), "mesh": meshes.len() - 1, "translation": centre(col, row) }));
        }
    }
    // The light's node: −Z turned down and back (a light from above, in front and to the right).
    let q = glam::Quat::from_rotation_arc(glam::Vec3::NEG_Z, glam::Vec3::new(-0.4, -0.7, -0.6).normalize());
    nodes.push(json!({ "name": "key", "rotation": [q.x, q.y, q.z, q.w],
        "extensions": { "KHR_lights_punctual": { "light": 0 } } }));
    let roots: Vec<usize> = (0..nodes.len()).collect();
    let doc = json!({
        "asset": { "version": "2.0", "generator": "sinew tests/common/sphere_grid.rs" },
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": { "KHR_lights_punctual": { "lights": [
            { "name": "key", "type": "directional", "color": [1.0, 1.0, 1.0], "intensity": light_lux }] } },
        "buffers": [{ "byteLength": bin.len() }],
        "bufferViews": views, "accessors": accessors, "materials": materials, "meshes": meshes,
        "nodes": nodes, "scenes": [{ "nodes": roots }], "scene": 0
    });
    sinew::assets::glb_container(&serde_json::to_vec(&doc).unwrap(), &bin)
}

/// Adds a directional light of `light_lux` (as [`sphere_grid_glb`]'s) to a GLB's JSON, so a
/// file without lights is lit the same way by viewers with and without a default key light.
pub fn with_light(glb: &[u8], light_lux: f32) -> Vec<u8> {
    let len = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
    let mut doc: serde_json::Value = serde_json::from_slice(&glb[20..20 + len]).unwrap();
    let rest = &glb[20 + len..];
    let bin = if rest.len() >= 8 { rest[8..].to_vec() } else { Vec::new() };
    let q = glam::Quat::from_rotation_arc(glam::Vec3::NEG_Z, glam::Vec3::new(-0.4, -0.7, -0.6).normalize());
    let used = doc["extensionsUsed"].as_array().cloned().unwrap_or_default();
    let mut used: Vec<serde_json::Value> = used.into_iter().filter(|e| e != "KHR_lights_punctual").collect();
    used.push(json!("KHR_lights_punctual"));
    doc["extensionsUsed"] = json!(used);
    doc["extensions"]["KHR_lights_punctual"] = json!({ "lights": [{ "name": "key", "type": "directional", "color": [1.0, 1.0, 1.0], "intensity": light_lux }] });
    let nodes = doc["nodes"].as_array_mut().unwrap();
    nodes.push(json!({ "name": "key", "rotation": [q.x, q.y, q.z, q.w], "extensions": { "KHR_lights_punctual": { "light": 0 } } }));
    let key = nodes.len() - 1;
    let scene = doc["scene"].as_u64().unwrap_or(0) as usize;
    doc["scenes"][scene]["nodes"].as_array_mut().unwrap().push(json!(key));
    sinew::assets::glb_container(&serde_json::to_vec(&doc).unwrap(), &bin)
}

/// Direction (unit, world) of equirect pixel centre (`x`, `y`) in a `w × h` map, as three.js
/// reads an equirectangular texture: row 0 is +Y (up), the middle column looks along +X, a
/// quarter of the way in along −Z: u = atan2(z, x)/2π + 0.5, v(from the top) = 0.5 − asin(y)/π.
pub fn equirect_dir(x: usize, y: usize, w: usize, h: usize) -> [f64; 3] {
    let u = (x as f64 + 0.5) / w as f64;
    let v = (y as f64 + 0.5) / h as f64;
    let phi = (u - 0.5) * 2.0 * std::f64::consts::PI;
    let lat = (0.5 - v) * std::f64::consts::PI;
    [lat.cos() * phi.cos(), lat.sin(), lat.cos() * phi.sin()]
}

/// Radiance `.hdr` bytes of a `w × h` linear RGB image (rows top-down).
pub fn rgbe_hdr(w: usize, h: usize, pixels: &[[f32; 3]]) -> Vec<u8> {
    assert!((8..0x8000).contains(&w) && pixels.len() == w * h);
    let mut out = format!("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y {h} +X {w}\n").into_bytes();
    for row in pixels.chunks(w) {
        let rgbe: Vec<[u8; 4]> = row.iter().map(|&c| to_rgbe(c)).collect();
        out.extend([2, 2, (w >> 8) as u8, (w & 255) as u8]);
        for k in 0..4 {
            // Literal runs of up to 128 bytes (no repeats): the simplest valid RLE scanline.
            for run in rgbe.chunks(128) {
                out.push(run.len() as u8);
                out.extend(run.iter().map(|p| p[k]));
            }
        }
    }
    out
}

/// Ward's shared-exponent encoding (as Radiance's `float2rgbe`).
fn to_rgbe(c: [f32; 3]) -> [u8; 4] {
    let m = c[0].max(c[1]).max(c[2]);
    if m < 1e-32 {
        return [0; 4];
    }
    let e = (m as f64).log2().floor() as i32 + 1;
    let s = 256.0 / 2f64.powi(e);
    let q = |x: f32| ((x as f64 * s).floor()).clamp(0.0, 255.0) as u8;
    [q(c[0]), q(c[1]), q(c[2]), (e + 128) as u8]
}

/// The test environment: a sky gradient over a darker floor, a bright warm key disc up front
/// right, a cooler fill disc to the left and a small hot spot behind; asymmetric so a mirrored
/// or rotated reading shows. Linear radiance.
pub fn test_environment(w: usize, h: usize) -> Vec<[f32; 3]> {
    let disc = |d: [f64; 3], centre: [f64; 3], deg: f64| {
        let l = (centre[0] * centre[0] + centre[1] * centre[1] + centre[2] * centre[2]).sqrt();
        let c = (d[0] * centre[0] + d[1] * centre[1] + d[2] * centre[2]) / l;
        c >= deg.to_radians().cos()
    };
    let mut px = Vec::with_capacity(w * h);
    for y in 0..h {
        for x in 0..w {
            let d = equirect_dir(x, y, w, h);
            let c = if d[1] >= 0.0 {
                let t = d[1];
                [0.55 - 0.25 * t, 0.62 - 0.15 * t, 0.75 + 0.1 * t]
            } else {
                let t = -d[1];
                [0.30 - 0.15 * t, 0.26 - 0.13 * t, 0.22 - 0.12 * t]
            };
            let mut c = [c[0] as f32, c[1] as f32, c[2] as f32];
            if disc(d, [0.6, 0.55, 0.6], 14.0) {
                c = [9.0, 8.0, 6.5];
            } else if disc(d, [-0.9, 0.25, 0.2], 18.0) {
                c = [1.6, 2.2, 3.0];
            } else if disc(d, [0.2, 0.4, -0.9], 6.0) {
                c = [14.0, 4.0, 2.0];
            }
            px.push(c);
        }
    }
    px
}
