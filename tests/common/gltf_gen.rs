//! A seeded generator of glTF files for the differential test against the Khronos
//! glTF-Validator (tests/oracle.rs): mutations of real files (the project's assets, the shared
//! samples, a tiny file with one of everything sinew reads) that remove, retype or push out of
//! range one field, or break one rule on purpose (indices, counts, offsets, strides, URIs,
//! matrices, quaternions, skins, samplers, morph targets, images).
//!
//! Each case has its own random stream, seeded from (run seed, case number), so one case
//! can be rebuilt alone.

use serde_json::{Value, json};

/// xorshift64*, seeded through splitmix64.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64, case: u64) -> Self {
        let mut z = seed ^ case.wrapping_mul(0x9E37_79B9_7F4A_7C15);
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        Rng((z ^ (z >> 31)) | 1)
    }
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// 0..n (0 when n is 0).
    pub fn below(&mut self, n: usize) -> usize {
        if n == 0 { 0 } else { (self.next() % n as u64) as usize }
    }
    pub fn chance(&mut self, one_in: u64) -> bool {
        self.next().is_multiple_of(one_in)
    }
    pub fn pick<'a, T>(&mut self, v: &'a [T]) -> &'a T {
        &v[self.below(v.len())]
    }
}

/// A glTF document as mutations see it: the JSON, with every buffer's bytes apart (the
/// container and the buffers' URIs are chosen when the file is written).
#[derive(Clone)]
pub struct Doc {
    pub json: Value,
    pub buffers: Vec<Vec<u8>>,
}

/// Files beside a model: (name, bytes).
pub type Files = Vec<(String, Vec<u8>)>;

/// One generated file: the bytes the validator and sinew read, and the files next to it.
pub struct Case {
    pub name: String,
    pub bytes: Vec<u8>,
    pub resources: Vec<(String, Vec<u8>)>,
    /// Which base and what was done to it, for the report.
    pub what: String,
}

impl Doc {
    /// Reads a `.glb` or a `.gltf` whose buffers are data URIs (the forms the bases come in).
    pub fn parse(bytes: &[u8]) -> Doc {
        let (mut json, bin): (Value, Option<Vec<u8>>) = if bytes.starts_with(b"glTF") {
            let len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
            let json = serde_json::from_slice(&bytes[20..20 + len]).unwrap();
            let rest = &bytes[20 + len..];
            (json, (rest.len() >= 8).then(|| rest[8..].to_vec()))
        } else {
            (serde_json::from_slice(bytes).unwrap(), None)
        };
        let mut buffers = Vec::new();
        for b in json["buffers"].as_array_mut().into_iter().flatten() {
            let data = match b.get("uri").and_then(Value::as_str) {
                Some(uri) => base64_decode(uri.split_once(',').unwrap().1),
                None => bin.clone().unwrap_or_default(),
            };
            b.as_object_mut().unwrap().remove("uri");
            buffers.push(data);
        }
        Doc { json, buffers }
    }

    /// Writes the document as a GLB (buffer 0 in the BIN chunk), a `.gltf` with data URIs, or
    /// a `.gltf` with `.bin` files beside it. A buffer whose `uri` a mutation set keeps it.
    pub fn write(mut self, form: usize, name: &str, mut resources: Files) -> (String, Vec<u8>, Files) {
        let mut bin = None;
        let n = self.json["buffers"].as_array().map_or(0, Vec::len);
        for i in 0..n {
            let data = self.buffers.get(i).cloned().unwrap_or_default();
            let b = &mut self.json["buffers"][i];
            if !b.is_object() || b.get("uri").is_some() {
                continue;
            }
            if form == 0 && i == 0 {
                bin = Some(data);
            } else if form == 1 {
                b["uri"] = json!(format!("data:application/octet-stream;base64,{}", base64_encode(&data)));
            } else {
                let file = format!("buffer{i}.bin");
                b["uri"] = json!(file);
                resources.push((file, data));
            }
        }
        let text = serde_json::to_vec(&self.json).unwrap();
        if form == 0 {
            (format!("{name}.glb"), sinew::assets::glb_container(&text, &bin.unwrap_or_default()), resources)
        } else {
            (format!("{name}.gltf"), text, resources)
        }
    }

    /// The JSON array `key` (created when absent), for appending.
    pub fn list(&mut self, key: &str) -> &mut Vec<Value> {
        if !self.json[key].is_array() {
            self.json[key] = json!([]);
        }
        self.json[key].as_array_mut().unwrap()
    }

    pub fn count(&self, key: &str) -> usize {
        self.json[key].as_array().map_or(0, Vec::len)
    }

    /// Appends `bytes` to buffer 0 (4-aligned) as a new buffer view; returns its index.
    pub fn push_view(&mut self, bytes: &[u8], target: Option<u32>) -> usize {
        if self.buffers.is_empty() || self.count("buffers") == 0 || !self.json["buffers"][0].is_object() {
            self.buffers.insert(0, Vec::new());
            self.list("buffers").insert(0, json!({ "byteLength": 0 }));
        }
        let b = &mut self.buffers[0];
        while !b.len().is_multiple_of(4) {
            b.push(0);
        }
        let mut v = json!({ "buffer": 0, "byteOffset": b.len(), "byteLength": bytes.len() });
        if let Some(t) = target {
            v["target"] = json!(t);
        }
        b.extend_from_slice(bytes);
        while !b.len().is_multiple_of(4) {
            b.push(0);
        }
        let len = b.len();
        self.json["buffers"][0]["byteLength"] = json!(len);
        self.list("bufferViews").push(v);
        self.count("bufferViews") - 1
    }

    /// A float accessor of `comps`-wide elements over a new view; min/max when `bounds`.
    pub fn push_floats(&mut self, v: &[f32], ty: &str, comps: usize, bounds: bool, target: Option<u32>) -> usize {
        let bytes: Vec<u8> = v.iter().flat_map(|f| f.to_le_bytes()).collect();
        let view = self.push_view(&bytes, target);
        let mut a = json!({ "bufferView": view, "componentType": 5126, "type": ty, "count": v.len() / comps });
        if bounds {
            let (mut lo, mut hi) = (vec![f32::MAX; comps], vec![f32::MIN; comps]);
            for e in v.chunks(comps) {
                for c in 0..comps {
                    lo[c] = lo[c].min(e[c]);
                    hi[c] = hi[c].max(e[c]);
                }
            }
            a["min"] = json!(lo);
            a["max"] = json!(hi);
        }
        self.list("accessors").push(a);
        self.count("accessors") - 1
    }

    /// Where element `k` of accessor `a` starts: (buffer, byte offset), its component type
    /// and component count; None when the accessor has no (valid) view or `k` is past its end.
    pub fn element(&self, a: usize, k: usize) -> Option<(usize, usize, u64, usize)> {
        let acc = &self.json["accessors"][a];
        let view = &self.json["bufferViews"][acc["bufferView"].as_u64()? as usize];
        let ct = acc["componentType"].as_u64()?;
        let comps = match acc["type"].as_str()? {
            "SCALAR" => 1,
            "VEC2" => 2,
            "VEC3" => 3,
            "VEC4" | "MAT2" => 4,
            "MAT3" => 9,
            "MAT4" => 16,
            _ => return None,
        };
        let size = match ct {
            5120 | 5121 => 1,
            5122 | 5123 => 2,
            5125 | 5126 => 4,
            _ => return None,
        };
        let stride = view["byteStride"].as_u64().map_or(size * comps, |s| s as usize);
        let buffer = view["buffer"].as_u64()? as usize;
        let at = view["byteOffset"].as_u64().unwrap_or(0) as usize
            + acc["byteOffset"].as_u64().unwrap_or(0) as usize
            + k * stride;
        let count = acc["count"].as_u64()? as usize;
        let end = at + size * comps;
        (k < count && end <= self.buffers.get(buffer)?.len()).then_some((buffer, at, ct, comps))
    }

    /// Writes `values` (as the accessor's component type) into element `k` of accessor `a`.
    pub fn write_element(&mut self, a: usize, k: usize, values: &[f64]) -> bool {
        let Some((buffer, at, ct, comps)) = self.element(a, k) else { return false };
        let b = &mut self.buffers[buffer];
        for (c, v) in values.iter().take(comps).enumerate() {
            match ct {
                5126 => b[at + 4 * c..at + 4 * c + 4].copy_from_slice(&(*v as f32).to_le_bytes()),
                5125 => b[at + 4 * c..at + 4 * c + 4].copy_from_slice(&(*v as u32).to_le_bytes()),
                5122 | 5123 => b[at + 2 * c..at + 2 * c + 2].copy_from_slice(&(*v as i64 as u16).to_le_bytes()),
                _ => b[at + c] = *v as i64 as u8,
            }
        }
        true
    }

    /// Element `k` of accessor `a` as f64 (integers as stored).
    pub fn read_element(&self, a: usize, k: usize) -> Option<Vec<f64>> {
        let (buffer, at, ct, comps) = self.element(a, k)?;
        let b = &self.buffers[buffer];
        Some(
            (0..comps)
                .map(|c| match ct {
                    5126 => f32::from_le_bytes(b[at + 4 * c..at + 4 * c + 4].try_into().unwrap()) as f64,
                    5125 => u32::from_le_bytes(b[at + 4 * c..at + 4 * c + 4].try_into().unwrap()) as f64,
                    5123 => u16::from_le_bytes(b[at + 2 * c..at + 2 * c + 2].try_into().unwrap()) as f64,
                    5122 => i16::from_le_bytes(b[at + 2 * c..at + 2 * c + 2].try_into().unwrap()) as f64,
                    5120 => b[at + c] as i8 as f64,
                    _ => b[at + c] as f64,
                })
                .collect(),
        )
    }
}

/// A 4×4 RGBA PNG (for the tiny base and the image mutations).
pub fn png_4x4() -> Vec<u8> {
    let img = image::RgbaImage::from_fn(4, 4, |x, y| image::Rgba([(x * 60) as u8, (y * 60) as u8, 200, 255]));
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png).unwrap();
    out
}

/// A 4×4 JPEG.
pub fn jpeg_4x4() -> Vec<u8> {
    let img = image::RgbImage::from_fn(4, 4, |x, y| image::Rgb([(x * 60) as u8, (y * 60) as u8, 200]));
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Jpeg).unwrap();
    out
}

/// The tiny base: one of everything sinew reads, valid for the validator. A skinned quad
/// (two triangles, u16 indices) with normals, UVs and a morph target, two joints under one
/// root, two cameras, a textured material (PNG in a buffer view), a clip animating translation, rotation,
/// scale and morph weights (LINEAR, STEP, CUBICSPLINE); the second morph target is sparse.
pub fn tiny() -> Doc {
    let mut d = Doc { json: json!({ "asset": { "version": "2.0" } }), buffers: Vec::new() };
    let pos = [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0];
    let p = d.push_floats(&pos, "VEC3", 3, true, Some(34962));
    let n = d.push_floats(&[0.0, 0.0, 1.0].repeat(4), "VEC3", 3, false, Some(34962));
    let uv = d.push_floats(&[0.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0], "VEC2", 2, false, Some(34962));
    let joints: Vec<u8> = [0u8, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0].to_vec();
    let jv = d.push_view(&joints, Some(34962));
    d.list("accessors").push(json!({ "bufferView": jv, "componentType": 5121, "type": "VEC4", "count": 4 }));
    let j = d.count("accessors") - 1;
    let w = [0.75f32, 0.25, 0.0, 0.0, 0.5, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0];
    let w = d.push_floats(&w, "VEC4", 4, false, Some(34962));
    let iv = d.push_view(&[0u16, 1, 2, 0, 2, 3].iter().flat_map(|i| i.to_le_bytes()).collect::<Vec<_>>(), Some(34963));
    d.list("accessors").push(json!({ "bufferView": iv, "componentType": 5123, "type": "SCALAR", "count": 6 }));
    let i = d.count("accessors") - 1;
    let dp = [0.0f32, 0.0, 0.5, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let t = d.push_floats(&dp, "VEC3", 3, true, None);
    let mut ibm = Vec::new();
    for y in [0.0f32, -0.5] {
        ibm.extend_from_slice(&[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, y, 0.0, 1.0]);
    }
    let ibm = d.push_floats(&ibm, "MAT4", 16, false, None);
    // A second target as a sparse accessor over zeros: vertex 2 moves up by 0.25.
    let si = d.push_view(&2u16.to_le_bytes(), None);
    let sv = d.push_view(&[0.0f32, 0.25, 0.0].iter().flat_map(|f| f.to_le_bytes()).collect::<Vec<_>>(), None);
    d.list("accessors").push(json!({ "componentType": 5126, "type": "VEC3", "count": 4,
        "min": [0.0, 0.0, 0.0], "max": [0.0, 0.25, 0.0], "sparse": { "count": 1,
        "indices": { "bufferView": si, "componentType": 5123 }, "values": { "bufferView": sv } } }));
    let t2 = d.count("accessors") - 1;
    let times = d.push_floats(&[0.0, 0.5, 1.0], "SCALAR", 1, true, None);
    let rot = [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.382_683_43, 0.923_879_5, 0.0, 0.0, 0.0, 1.0];
    let rot = d.push_floats(&rot, "VEC4", 4, false, None);
    let tr = d.push_floats(&[0.0, 0.5, 0.0, 0.1, 0.5, 0.0, 0.0, 0.5, 0.0], "VEC3", 3, false, None);
    let sc = d.push_floats(&[1.0; 9].repeat(3), "VEC3", 3, false, None);
    let mw = d.push_floats(&[0.0, 0.0, 1.0, 0.5, 0.0, 1.0], "SCALAR", 1, false, None);
    let png = png_4x4();
    let img = d.push_view(&png, None);
    d.json["images"] = json!([{ "bufferView": img, "mimeType": "image/png" }]);
    d.json["samplers"] = json!([{ "magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 33071 }]);
    d.json["textures"] = json!([{ "source": 0, "sampler": 0 }]);
    d.json["materials"] = json!([{ "pbrMetallicRoughness": { "baseColorTexture": { "index": 0 }, "baseColorFactor": [1, 0.8, 0.6, 1] } }]);
    d.json["meshes"] = json!([{ "primitives": [{ "attributes": { "POSITION": p, "NORMAL": n, "TEXCOORD_0": uv,
        "JOINTS_0": j, "WEIGHTS_0": w }, "indices": i, "material": 0, "targets": [{ "POSITION": t }, { "POSITION": t2 }] }], "weights": [0.0, 0.0] }]);
    d.json["skins"] = json!([{ "joints": [1, 2], "inverseBindMatrices": ibm, "skeleton": 1 }]);
    d.json["nodes"] = json!([
        { "mesh": 0, "skin": 0, "name": "quad" },
        { "name": "root", "children": [2], "translation": [0.0, 0.0, 0.0] },
        { "name": "tip", "translation": [0.0, 0.5, 0.0] },
        { "name": "morph", "mesh": 0, "weights": [0.5, 0.5] }
    ]);
    // Node 3 uses the skinned mesh without a skin only to carry weights: give it its own mesh.
    let mut plain = d.json["meshes"][0].clone();
    let attrs = plain["primitives"][0]["attributes"].as_object_mut().unwrap();
    attrs.remove("JOINTS_0");
    attrs.remove("WEIGHTS_0");
    d.list("meshes").push(plain);
    d.json["nodes"][3]["mesh"] = json!(1);
    // Cameras are not drawn by sinew, but their rules are checked.
    d.json["cameras"] = json!([
        { "type": "perspective", "perspective": { "yfov": 0.8, "znear": 0.1, "zfar": 100.0, "aspectRatio": 1.5 } },
        { "type": "orthographic", "orthographic": { "xmag": 1.0, "ymag": 1.0, "znear": 0.1, "zfar": 10.0 } }
    ]);
    d.list("nodes").push(json!({ "name": "eye", "camera": 0, "translation": [0.0, 0.5, 3.0] }));
    d.list("nodes").push(json!({ "name": "plan", "camera": 1 }));
    d.json["scenes"] = json!([{ "nodes": [0, 1, 3, 4, 5] }]);
    d.json["scene"] = json!(0);
    d.json["animations"] = json!([{ "name": "all", "samplers": [
        { "input": times, "output": rot, "interpolation": "LINEAR" },
        { "input": times, "output": tr, "interpolation": "STEP" },
        { "input": times, "output": sc, "interpolation": "CUBICSPLINE" },
        { "input": times, "output": mw, "interpolation": "LINEAR" }
    ], "channels": [
        { "sampler": 0, "target": { "node": 2, "path": "rotation" } },
        { "sampler": 1, "target": { "node": 2, "path": "translation" } },
        { "sampler": 2, "target": { "node": 1, "path": "scale" } },
        { "sampler": 3, "target": { "node": 3, "path": "weights" } }
    ] }]);
    d
}

pub fn base64_encode(data: &[u8]) -> String {
    const T: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(data.len().div_ceil(3) * 4);
    for c in data.chunks(3) {
        let n = (c[0] as u32) << 16 | (*c.get(1).unwrap_or(&0) as u32) << 8 | *c.get(2).unwrap_or(&0) as u32;
        for k in 0..4 {
            if k <= c.len() {
                out.push(T[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

fn base64_decode(s: &str) -> Vec<u8> {
    let val = |c: u8| match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'+' => 62,
        _ => 63,
    };
    let bytes: Vec<u8> = s.bytes().filter(|c| *c != b'=').collect();
    let mut out = Vec::with_capacity(bytes.len() * 3 / 4);
    for c in bytes.chunks(4) {
        let mut n = 0u32;
        for (k, b) in c.iter().enumerate() {
            n |= (val(*b) as u32) << (18 - 6 * k);
        }
        for k in 0..c.len() - 1 {
            out.push((n >> (16 - 8 * k)) as u8);
        }
    }
    out
}
