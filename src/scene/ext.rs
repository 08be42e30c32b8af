//! The glTF extensions sinew reads beyond the core spec, as files from gltfpack and
//! glTF-Transform use them:
//! - `KHR_mesh_quantization`: integer and normalized POSITION, NORMAL, TANGENT and TEXCOORD,
//!   read by the importer's accessor reader (the dequantizing transforms are ordinary node
//!   transforms and inverse bind matrices);
//! - `EXT_meshopt_compression`: buffer views decoded here with meshoptimizer's decoder;
//! - `KHR_draco_mesh_compression`: Draco-compressed primitives, decoded in `scene::draco`
//!   (with the default `draco` feature);
//! - `KHR_texture_transform`: the base colour texture's UV transform, baked into the texture
//!   coordinates (sinew's shading samples that one texture);
//! - material extensions that only add to the core material: sinew shades with the core
//!   fields, which stay valid.
//!
//! Anything else in `extensionsRequired` is refused by name. The `gltf` crate parses none of
//! these, so the importer reads them from the raw JSON.

use serde_json::Value;

/// Extensions a file may require and still be shown as its author meant (within sinew's
/// shading).
pub const SUPPORTED: &[&str] = &[
    "KHR_mesh_quantization",
    "EXT_meshopt_compression",
    #[cfg(feature = "draco")]
    "KHR_draco_mesh_compression",
    "KHR_texture_transform",
    "KHR_materials_unlit",
    "KHR_materials_emissive_strength",
    "KHR_materials_ior",
    "KHR_materials_specular",
    "KHR_materials_transmission",
    "KHR_materials_volume",
    "KHR_materials_clearcoat",
    "KHR_materials_sheen",
    "KHR_lights_punctual",
];

/// The message for a required extension sinew does not read.
pub fn unsupported(name: &str, index: usize) -> String {
    format!(
        "/extensionsRequired/{index}: the file requires {name}, which sinew does not read (it reads {})",
        SUPPORTED.join(", ")
    )
}

/// The JSON of a `.gltf` or of a GLB's first chunk.
pub fn raw_json(bytes: &[u8]) -> Result<Value, String> {
    let json = if bytes.starts_with(b"glTF") {
        let word = |at: usize| bytes.get(at..at + 4).map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize);
        let (len, kind) = (word(12).ok_or("GLB: no JSON chunk")?, word(16).ok_or("GLB: no JSON chunk")?);
        if kind != 0x4E4F_534A {
            return Err("GLB: the first chunk is not JSON".into());
        }
        bytes.get(20..20usize.saturating_add(len)).ok_or("GLB: the JSON chunk is cut short")?
    } else {
        bytes
    };
    serde_json::from_slice(json).map_err(|e| format!("JSON: {e}"))
}

/// How an `EXT_meshopt_compression` view was encoded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshoptMode {
    Attributes,
    Triangles,
    Indices,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshoptFilter {
    None,
    Octahedral,
    Quaternion,
    Exponential,
}

/// One compressed buffer view: where its encoded bytes are and what they decode to.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshoptView {
    pub view: usize,
    pub buffer: usize,
    pub offset: usize,
    pub length: usize,
    pub stride: usize,
    pub count: usize,
    pub mode: MeshoptMode,
    pub filter: MeshoptFilter,
}

impl MeshoptView {
    pub fn decoded_len(&self) -> Option<usize> {
        self.count.checked_mul(self.stride)
    }
}

/// Buffers marked `EXT_meshopt_compression.fallback`: they may come without data.
pub fn fallback_buffers(root: &Value) -> Vec<usize> {
    let Some(buffers) = root.get("buffers").and_then(Value::as_array) else { return Vec::new() };
    (0..buffers.len())
        .filter(|&i| buffers[i].pointer("/extensions/EXT_meshopt_compression/fallback") == Some(&Value::Bool(true)))
        .collect()
}

/// Every buffer view with `EXT_meshopt_compression`, checked against the extension's rules
/// (errors name the view by JSON pointer).
pub fn meshopt_views(root: &Value) -> Result<Vec<MeshoptView>, String> {
    let mut out = Vec::new();
    let Some(views) = root.get("bufferViews").and_then(Value::as_array) else { return Ok(out) };
    for (i, v) in views.iter().enumerate() {
        let Some(ext) = v.pointer("/extensions/EXT_meshopt_compression") else { continue };
        let here = format!("/bufferViews/{i}/extensions/EXT_meshopt_compression");
        let num = |key: &str, default: Option<u64>| -> Result<usize, String> {
            match ext.get(key) {
                Some(x) => {
                    x.as_u64().map(|x| x as usize).ok_or_else(|| format!("{here}/{key}: not a non-negative integer"))
                }
                None => default.map(|d| d as usize).ok_or_else(|| format!("{here}: {key} is missing")),
            }
        };
        let mode = match ext.get("mode").and_then(Value::as_str) {
            Some("ATTRIBUTES") => MeshoptMode::Attributes,
            Some("TRIANGLES") => MeshoptMode::Triangles,
            Some("INDICES") => MeshoptMode::Indices,
            other => return Err(format!("{here}/mode: {other:?} is not ATTRIBUTES, TRIANGLES or INDICES")),
        };
        let filter = match ext.get("filter").and_then(Value::as_str) {
            None | Some("NONE") => MeshoptFilter::None,
            Some("OCTAHEDRAL") => MeshoptFilter::Octahedral,
            Some("QUATERNION") => MeshoptFilter::Quaternion,
            Some("EXPONENTIAL") => MeshoptFilter::Exponential,
            Some(other) => return Err(format!("{here}/filter: {other:?} is not a meshopt filter")),
        };
        let view = MeshoptView {
            view: i,
            buffer: num("buffer", None)?,
            offset: num("byteOffset", Some(0))?,
            length: num("byteLength", None)?,
            stride: num("byteStride", None)?,
            count: num("count", None)?,
            mode,
            filter,
        };
        let stride_ok = match mode {
            MeshoptMode::Attributes => view.stride.is_multiple_of(4) && (4..=256).contains(&view.stride),
            MeshoptMode::Triangles | MeshoptMode::Indices => view.stride == 2 || view.stride == 4,
        };
        if !stride_ok {
            return Err(format!("{here}/byteStride: {} is not allowed for {mode:?}", view.stride));
        }
        if mode == MeshoptMode::Triangles && !view.count.is_multiple_of(3) {
            return Err(format!("{here}/count: {} indices is not a whole number of triangles", view.count));
        }
        let filter_ok = match filter {
            MeshoptFilter::None => true,
            _ if mode != MeshoptMode::Attributes => false,
            MeshoptFilter::Octahedral => view.stride == 4 || view.stride == 8,
            MeshoptFilter::Quaternion => view.stride == 8,
            MeshoptFilter::Exponential => true,
        };
        if !filter_ok {
            return Err(format!("{here}/filter: {filter:?} does not fit {mode:?} with byteStride {}", view.stride));
        }
        let declared = v.get("byteLength").and_then(Value::as_u64).unwrap_or(0) as usize;
        if view.decoded_len() != Some(declared) {
            return Err(format!(
                "{here}: count {} × byteStride {} is not the view's byteLength {declared}",
                view.count, view.stride
            ));
        }
        out.push(view);
    }
    Ok(out)
}

/// Decodes one view's encoded bytes (`src`, already cut to `offset..offset + length` of its
/// buffer) into `count × stride` bytes, then applies its filter.
pub fn decode_meshopt(v: &MeshoptView, src: &[u8]) -> Result<Vec<u8>, String> {
    let here = format!("/bufferViews/{}/extensions/EXT_meshopt_compression", v.view);
    // A small compressed file can claim any count: the per-file cap bounds it.
    let cap = super::limits::MAX_DECODED_BYTES;
    let len = v
        .decoded_len()
        .filter(|&n| n as u64 <= cap)
        .ok_or_else(|| format!("{here}: {} × {} bytes is more than sinew decodes ({cap} bytes)", v.count, v.stride))?;
    // u32 storage keeps the destination aligned for the filters, which work on 16- and 32-bit
    // words in place.
    let mut words = vec![0u32; len.div_ceil(4)];
    let dst = words.as_mut_ptr().cast::<std::ffi::c_void>();
    // SAFETY: `dst` has room for `count × stride` bytes and `src` is a valid slice; the
    // decoders write at most that many bytes and read only `src.len()` bytes, returning
    // non-zero for malformed input.
    let status = unsafe {
        match v.mode {
            MeshoptMode::Attributes => {
                meshopt::ffi::meshopt_decodeVertexBuffer(dst, v.count, v.stride, src.as_ptr(), src.len())
            }
            MeshoptMode::Triangles => {
                meshopt::ffi::meshopt_decodeIndexBuffer(dst, v.count, v.stride, src.as_ptr(), src.len())
            }
            MeshoptMode::Indices => {
                meshopt::ffi::meshopt_decodeIndexSequence(dst, v.count, v.stride, src.as_ptr(), src.len())
            }
        }
    };
    if status != 0 {
        return Err(format!("{here}: the compressed data is malformed (meshoptimizer error {status})"));
    }
    // SAFETY: the buffer holds `count` elements of `stride` bytes, aligned to 4, and the
    // stride fits the filter (checked in `meshopt_views`).
    unsafe {
        match v.filter {
            MeshoptFilter::None => {}
            MeshoptFilter::Octahedral => meshopt::ffi::meshopt_decodeFilterOct(dst, v.count, v.stride),
            MeshoptFilter::Quaternion => meshopt::ffi::meshopt_decodeFilterQuat(dst, v.count, v.stride),
            MeshoptFilter::Exponential => meshopt::ffi::meshopt_decodeFilterExp(dst, v.count, v.stride),
        }
    }
    let mut bytes: Vec<u8> = words.iter().flat_map(|w| w.to_ne_bytes()).collect();
    bytes.truncate(len);
    Ok(bytes)
}

/// `KHR_texture_transform` on a texture info: uv' = offset + R(rotation) · (scale ⊙ uv), with
/// R's columns (cos, sin) and (−sin, cos) as the extension's GLSL writes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UvTransform {
    pub offset: [f32; 2],
    pub rotation: f32,
    pub scale: [f32; 2],
    /// A `texCoord` override: which TEXCOORD set the transform applies to.
    pub tex_coord: Option<usize>,
}

impl UvTransform {
    pub fn apply(&self, [u, v]: [f32; 2]) -> [f32; 2] {
        let (s, c) = self.rotation.sin_cos();
        let (x, y) = (u * self.scale[0], v * self.scale[1]);
        [self.offset[0] + c * x - s * y, self.offset[1] + s * x + c * y]
    }

    /// The transform on material `m`'s base colour texture, if it has one.
    pub fn base_color(root: &Value, m: usize) -> Option<Self> {
        let t = root.pointer(&format!(
            "/materials/{m}/pbrMetallicRoughness/baseColorTexture/extensions/KHR_texture_transform"
        ))?;
        let pair = |key: &str, default: [f32; 2]| {
            t.get(key)
                .and_then(Value::as_array)
                .filter(|a| a.len() == 2)
                .and_then(|a| Some([a[0].as_f64()? as f32, a[1].as_f64()? as f32]))
                .filter(|p| p.iter().all(|x| x.is_finite()))
                .unwrap_or(default)
        };
        let rotation = t.get("rotation").and_then(Value::as_f64).filter(|r| r.is_finite()).unwrap_or(0.0) as f32;
        let tex_coord = t.get("texCoord").and_then(Value::as_u64).map(|x| x as usize);
        Some(Self { offset: pair("offset", [0.0, 0.0]), rotation, scale: pair("scale", [1.0, 1.0]), tex_coord })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn texture_transform_follows_the_extensions_matrix() {
        // A quarter turn maps u to v: (1, 0) → (0, 1), as R·(1, 0) is R's first column.
        let t = UvTransform {
            offset: [0.5, 0.25],
            rotation: std::f32::consts::FRAC_PI_2,
            scale: [2.0, 3.0],
            tex_coord: None,
        };
        let [u, v] = t.apply([1.0, 0.0]);
        assert!((u - 0.5).abs() < 1e-6 && (v - 2.25).abs() < 1e-6, "{u} {v}");
        let [u, v] = t.apply([0.0, 1.0]);
        assert!((u - (0.5 - 3.0)).abs() < 1e-6 && (v - 0.25).abs() < 1e-6, "{u} {v}");
    }

    #[test]
    fn meshopt_views_are_checked_before_decoding() {
        let root: Value = serde_json::json!({
            "bufferViews": [
                { "buffer": 1, "byteLength": 48, "extensions": { "EXT_meshopt_compression":
                    { "buffer": 0, "byteLength": 10, "byteStride": 6, "count": 8, "mode": "ATTRIBUTES" } } },
                { "buffer": 1, "byteLength": 12 }
            ]
        });
        assert_eq!(
            meshopt_views(&root).unwrap_err(),
            "/bufferViews/0/extensions/EXT_meshopt_compression/byteStride: 6 is not allowed for Attributes"
        );
        let bad_len: Value = serde_json::json!({ "bufferViews": [ { "buffer": 1, "byteLength": 7, "extensions": {
            "EXT_meshopt_compression": { "buffer": 0, "byteLength": 10, "byteStride": 4, "count": 4, "mode": "ATTRIBUTES" } } } ] });
        assert!(meshopt_views(&bad_len).unwrap_err().contains("is not the view's byteLength 7"));
        // Garbage bytes are refused by the decoder, not read out of bounds.
        let v = MeshoptView {
            view: 0,
            buffer: 0,
            offset: 0,
            length: 5,
            stride: 4,
            count: 1000,
            mode: MeshoptMode::Attributes,
            filter: MeshoptFilter::None,
        };
        assert!(decode_meshopt(&v, &[0xa0, 1, 2, 3, 4]).unwrap_err().contains("malformed"));
    }
}
