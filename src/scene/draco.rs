//! `KHR_draco_mesh_compression`: a primitive's attributes and indices decoded from a Draco
//! bitstream by Google's decoder (third_party/draco, built by build.rs with the `draco`
//! feature), then checked against the accessors the primitive declares.
//!
//! The decoder is C++ behind a small C interface (native/draco_shim.cc), so what it may
//! allocate is bounded here first: the bitstream's header and its face count are read in
//! Rust and must match the accessors (whose sizes the importer caps per file) before Draco
//! sees the bytes; every buffer the decoder writes into is sized on this side.
//!
//! The result is plain bytes per accessor, tightly packed in the accessor's declared
//! component type, which the importer then reads like any buffer view.

use std::collections::HashMap;

use serde_json::Value;

/// One primitive that carries the extension, as the JSON writes it.
#[derive(Clone, Debug, PartialEq)]
pub struct DracoPrimitive {
    pub mesh: usize,
    pub primitive: usize,
    /// The buffer view holding the Draco bitstream.
    pub view: usize,
    /// (semantic, Draco unique id, accessor index) for every compressed attribute.
    pub attributes: Vec<(String, u32, usize)>,
    /// The indices accessor.
    pub indices: usize,
    /// The primitive has morph targets (stored uncompressed, in the points' order).
    pub has_targets: bool,
}

impl DracoPrimitive {
    /// The extension's JSON pointer.
    pub fn here(&self) -> String {
        format!("/meshes/{}/primitives/{}/extensions/KHR_draco_mesh_compression", self.mesh, self.primitive)
    }
}

/// What a Draco bitstream's header says, read without the decoder.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Header {
    pub version: (u8, u8),
    /// 0: sequential, 1: edgebreaker.
    pub method: u8,
    /// Faces the connectivity declares.
    pub faces: Option<u64>,
    /// Points (sequential encoding only).
    pub points: Option<u64>,
}

/// An accessor's declared layout and bounds, from the JSON.
#[derive(Clone, Debug, PartialEq)]
struct Declared {
    component_type: u64,
    components: usize,
    count: usize,
    min: Option<Vec<f64>>,
    max: Option<Vec<f64>>,
}

fn accessor(root: &Value, i: usize) -> Result<Declared, String> {
    let a = root.pointer(&format!("/accessors/{i}")).ok_or_else(|| format!("/accessors/{i}: does not exist"))?;
    let components = match a.get("type").and_then(Value::as_str) {
        Some("SCALAR") => 1,
        Some("VEC2") => 2,
        Some("VEC3") => 3,
        Some("VEC4") | Some("MAT2") => 4,
        Some("MAT3") => 9,
        Some("MAT4") => 16,
        other => return Err(format!("/accessors/{i}/type: {other:?} is not a glTF type")),
    };
    let nums = |key: &str| {
        a.get(key).and_then(Value::as_array).map(|v| v.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)).collect())
    };
    Ok(Declared {
        component_type: a.get("componentType").and_then(Value::as_u64).unwrap_or(0),
        components,
        count: a.get("count").and_then(Value::as_u64).unwrap_or(0) as usize,
        min: nums("min"),
        max: nums("max"),
    })
}

/// Every primitive with the extension, checked against the extension's rules (errors name
/// the JSON pointer).
pub fn primitives(root: &Value) -> Result<Vec<DracoPrimitive>, String> {
    let mut out = Vec::new();
    let Some(meshes) = root.get("meshes").and_then(Value::as_array) else { return Ok(out) };
    for (m, mesh) in meshes.iter().enumerate() {
        let Some(prims) = mesh.get("primitives").and_then(Value::as_array) else { continue };
        for (p, prim) in prims.iter().enumerate() {
            let Some(ext) = prim.pointer("/extensions/KHR_draco_mesh_compression") else { continue };
            let here = format!("/meshes/{m}/primitives/{p}/extensions/KHR_draco_mesh_compression");
            let view = ext
                .get("bufferView")
                .and_then(Value::as_u64)
                .ok_or_else(|| format!("{here}/bufferView: missing or not an index"))? as usize;
            let mode = prim.get("mode").and_then(Value::as_u64).unwrap_or(4);
            if mode != 4 && mode != 5 && mode != 6 {
                return Err(format!(
                    "/meshes/{m}/primitives/{p}/mode: {mode} is not a triangle mode, as Draco meshes are"
                ));
            }
            let has_targets = prim.get("targets").and_then(Value::as_array).is_some_and(|t| !t.is_empty());
            let indices = prim.get("indices").and_then(Value::as_u64).ok_or_else(|| {
                format!("/meshes/{m}/primitives/{p}/indices: a Draco primitive needs its indices accessor")
            })? as usize;
            let ids = ext
                .get("attributes")
                .and_then(Value::as_object)
                .ok_or_else(|| format!("{here}/attributes: missing or not an object"))?;
            let mut attributes = Vec::new();
            for (sem, id) in ids {
                let id = id
                    .as_u64()
                    .and_then(|x| u32::try_from(x).ok())
                    .ok_or_else(|| format!("{here}/attributes/{sem}: not a Draco attribute id"))?;
                let acc = prim.pointer(&format!("/attributes/{}", sem.replace('~', "~0").replace('/', "~1")));
                let acc = acc
                    .and_then(Value::as_u64)
                    .ok_or_else(|| format!("{here}/attributes/{sem}: the primitive has no {sem} attribute for it"))?
                    as usize;
                attributes.push((sem.clone(), id, acc));
            }
            out.push(DracoPrimitive { mesh: m, primitive: p, view, attributes, indices, has_targets });
        }
    }
    Ok(out)
}

fn varint(b: &[u8], at: &mut usize) -> Option<u64> {
    let mut v = 0u64;
    for shift in (0..64).step_by(7) {
        let byte = *b.get(*at)?;
        *at += 1;
        v |= u64::from(byte & 0x7f) << shift;
        if byte & 0x80 == 0 {
            return Some(v);
        }
    }
    None
}

/// Reads a Draco mesh bitstream's header and the counts at the start of its connectivity.
pub fn header(b: &[u8]) -> Result<Header, String> {
    if b.len() < 11 || &b[..5] != b"DRACO" {
        return Err("not a Draco bitstream (no DRACO header)".into());
    }
    let (major, minor, kind, method) = (b[5], b[6], b[7], b[8]);
    if kind != 1 {
        return Err(format!("the Draco bitstream is not a triangle mesh (geometry type {kind})"));
    }
    if !(1..=2).contains(&major) || (major == 2 && minor > 2) {
        return Err(format!("Draco bitstream version {major}.{minor} is not one sinew reads (1.x to 2.2)"));
    }
    if method > 1 {
        return Err(format!("Draco encoding method {method} is unknown"));
    }
    let flags = u16::from_le_bytes([b[9], b[10]]);
    let short = || "the Draco bitstream is cut short in its connectivity header".to_string();
    let mut h = Header { version: (major, minor), method, faces: None, points: None };
    // Metadata would come before the counts that bound what the decoder allocates; glTF
    // exporters (glTF-Transform, gltf-pipeline, Blender) write none.
    if flags & 0x8000 != 0 {
        return Err("the Draco bitstream carries metadata, which sinew does not read".into());
    }
    let mut at = 11;
    let v = (major, minor);
    let u32_at = |at: &mut usize| -> Option<u64> {
        let w = b.get(*at..*at + 4)?;
        *at += 4;
        Some(u64::from(u32::from_le_bytes([w[0], w[1], w[2], w[3]])))
    };
    if method == 0 {
        let (faces, points) =
            if v < (2, 2) { (u32_at(&mut at), u32_at(&mut at)) } else { (varint(b, &mut at), varint(b, &mut at)) };
        h.faces = Some(faces.ok_or_else(short)?);
        h.points = Some(points.ok_or_else(short)?);
    } else {
        at += 1; // the traversal's kind
        if v < (2, 2) {
            let new = if v < (2, 0) { u32_at(&mut at) } else { varint(b, &mut at) };
            new.ok_or_else(short)?;
        }
        let read = |at: &mut usize| if v < (2, 0) { u32_at(at) } else { varint(b, at) };
        read(&mut at).ok_or_else(short)?;
        h.faces = Some(read(&mut at).ok_or_else(short)?);
    }
    Ok(h)
}

/// A decoded Draco mesh: point count, faces (3 point ids each) and attributes by unique id.
pub struct Mesh {
    #[cfg(feature = "draco")]
    raw: std::ptr::NonNull<ffi::SinewDraco>,
}

/// One decoded attribute's layout.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Attribute {
    pub components: usize,
    /// Draco's data type: 1 i8, 2 u8, 3 i16, 4 u16, 5 i32, 6 u32, 9 f32 (others are refused).
    pub data_type: i32,
    pub normalized: bool,
}

impl Attribute {
    /// The glTF componentType of the same layout, if there is one.
    pub fn gltf_component_type(&self) -> Option<u64> {
        Some(match self.data_type {
            1 => 5120,
            2 => 5121,
            3 => 5122,
            4 => 5123,
            6 => 5125,
            9 => 5126,
            _ => return None,
        })
    }
}

fn component_size(component_type: u64) -> Option<usize> {
    match component_type {
        5120 | 5121 => Some(1),
        5122 | 5123 => Some(2),
        5125 | 5126 => Some(4),
        _ => None,
    }
}

fn type_name(component_type: u64) -> &'static str {
    match component_type {
        5120 => "BYTE",
        5121 => "UNSIGNED_BYTE",
        5122 => "SHORT",
        5123 => "UNSIGNED_SHORT",
        5125 => "UNSIGNED_INT",
        5126 => "FLOAT",
        _ => "an unknown type",
    }
}

#[cfg(feature = "draco")]
mod ffi {
    #[repr(C)]
    pub struct SinewDraco {
        _private: [u8; 0],
    }
    unsafe extern "C" {
        pub fn sinew_draco_decode(data: *const u8, len: usize, msg: *mut u8, msg_len: usize) -> *mut SinewDraco;
        pub fn sinew_draco_free(m: *mut SinewDraco);
        pub fn sinew_draco_num_points(m: *const SinewDraco) -> u32;
        pub fn sinew_draco_num_faces(m: *const SinewDraco) -> u32;
        pub fn sinew_draco_faces(m: *const SinewDraco, out: *mut u32, out_len: usize) -> i32;
        pub fn sinew_draco_attribute(
            m: *const SinewDraco,
            id: u32,
            components: *mut i32,
            data_type: *mut i32,
            normalized: *mut i32,
        ) -> i32;
        pub fn sinew_draco_attribute_values(m: *const SinewDraco, id: u32, out: *mut u8, out_len: usize) -> i32;
    }
}

#[cfg(feature = "draco")]
impl Mesh {
    /// Decodes a Draco mesh bitstream (the caller has bounded it with [`header`]).
    pub fn decode(bytes: &[u8]) -> Result<Self, String> {
        let mut msg = [0u8; 256];
        // SAFETY: `bytes` and `msg` are valid for the lengths passed; the shim catches every
        // C++ exception and writes at most `msg.len()` bytes (NUL included).
        let raw = unsafe { ffi::sinew_draco_decode(bytes.as_ptr(), bytes.len(), msg.as_mut_ptr(), msg.len()) };
        match std::ptr::NonNull::new(raw) {
            Some(raw) => Ok(Self { raw }),
            None => {
                let end = msg.iter().position(|&c| c == 0).unwrap_or(msg.len());
                Err(format!("Draco could not decode it: {}", String::from_utf8_lossy(&msg[..end])))
            }
        }
    }

    pub fn points(&self) -> usize {
        // SAFETY: `raw` is a live mesh owned by self.
        unsafe { ffi::sinew_draco_num_points(self.raw.as_ptr()) as usize }
    }

    pub fn faces(&self) -> Vec<u32> {
        // SAFETY: as above.
        let n = unsafe { ffi::sinew_draco_num_faces(self.raw.as_ptr()) } as usize;
        let mut out = vec![0u32; n * 3];
        // SAFETY: `out` has room for 3 ids per face, as the length passed says.
        let status = unsafe { ffi::sinew_draco_faces(self.raw.as_ptr(), out.as_mut_ptr(), out.len()) };
        debug_assert_eq!(status, 0);
        out
    }

    pub fn attribute(&self, id: u32) -> Option<Attribute> {
        let (mut c, mut t, mut n) = (0i32, 0i32, 0i32);
        // SAFETY: the three out-pointers are valid i32s.
        let found = unsafe { ffi::sinew_draco_attribute(self.raw.as_ptr(), id, &mut c, &mut t, &mut n) };
        (found == 1).then_some(Attribute { components: c.max(0) as usize, data_type: t, normalized: n != 0 })
    }

    /// Attribute `id`'s values for every point in its own type, tightly packed.
    pub fn values(&self, id: u32, a: Attribute) -> Result<Vec<u8>, String> {
        let size = a.gltf_component_type().and_then(component_size).ok_or("its data type is not a glTF one")?;
        let len = self.points().checked_mul(a.components * size).ok_or("too large")?;
        let mut out = vec![0u8; len];
        // SAFETY: `out` holds `len` bytes, which the shim checks against what it writes.
        let status = unsafe { ffi::sinew_draco_attribute_values(self.raw.as_ptr(), id, out.as_mut_ptr(), len) };
        match status {
            0 => Ok(out),
            _ => Err(format!("its values could not be read (Draco status {status})")),
        }
    }
}

#[cfg(feature = "draco")]
impl Drop for Mesh {
    fn drop(&mut self) {
        // SAFETY: `raw` came from sinew_draco_decode and is freed once.
        unsafe { ffi::sinew_draco_free(self.raw.as_ptr()) }
    }
}

#[cfg(not(feature = "draco"))]
impl Mesh {
    pub fn decode(_bytes: &[u8]) -> Result<Self, String> {
        Err("this sinew was built without the `draco` feature".into())
    }
    pub fn points(&self) -> usize {
        0
    }
    pub fn faces(&self) -> Vec<u32> {
        Vec::new()
    }
    pub fn attribute(&self, _id: u32) -> Option<Attribute> {
        None
    }
    pub fn values(&self, _id: u32, _a: Attribute) -> Result<Vec<u8>, String> {
        Err("built without Draco".into())
    }
}

/// Decodes every Draco primitive of `root`. `view` gives a buffer view's bytes; `charge`
/// counts decoded bytes against the file's cap. Returns the decoded bytes by accessor index.
pub fn decode_all<'v>(
    root: &Value,
    view: impl Fn(usize) -> Result<&'v [u8], String>,
    mut charge: impl FnMut(u64, &str) -> Result<(), String>,
) -> Result<HashMap<usize, Vec<u8>>, String> {
    let mut out: HashMap<usize, Vec<u8>> = HashMap::new();
    for prim in primitives(root)? {
        let here = prim.here();
        let bytes = view(prim.view).map_err(|e| format!("{here}/bufferView: {e}"))?;
        let decoded = decode_primitive(root, &prim, bytes, &mut charge).map_err(|e| format!("{here}: {e}"))?;
        for (acc, data) in decoded {
            match out.get(&acc) {
                Some(prev) if *prev != data => {
                    return Err(format!("{here}: accessor {acc} is decoded differently by two Draco primitives"));
                }
                _ => {
                    out.insert(acc, data);
                }
            }
        }
    }
    Ok(out)
}

/// One primitive: header bounds, decode, then each accessor's layout, count and bounds.
fn decode_primitive(
    root: &Value,
    prim: &DracoPrimitive,
    bytes: &[u8],
    charge: &mut impl FnMut(u64, &str) -> Result<(), String>,
) -> Result<Vec<(usize, Vec<u8>)>, String> {
    let here = prim.here();
    let ind = accessor(root, prim.indices)?;
    let isize = match (ind.component_type, ind.components) {
        (5121, 1) => 1,
        (5123, 1) => 2,
        (5125, 1) => 4,
        _ => return Err(format!("/accessors/{}: indices must be unsigned SCALAR", prim.indices)),
    };
    let h = header(bytes)?;
    // Only the sequential method keeps the points in the order the uncompressed morph targets
    // follow (glTF-Transform picks it for such primitives); edgebreaker reorders them.
    if prim.has_targets && h.method != 0 {
        return Err(format!(
            "/meshes/{}/primitives/{}/targets: morph targets on an edgebreaker-coded Draco primitive \
             cannot be matched to its reordered points",
            prim.mesh, prim.primitive
        ));
    }
    if let Some(f) = h.faces
        && f.checked_mul(3) != Some(ind.count as u64)
    {
        return Err(format!(
            "the bitstream has {f} faces but the indices accessor {} declares count {} (3 per face)",
            prim.indices, ind.count
        ));
    }
    let counts: Vec<usize> =
        prim.attributes.iter().map(|a| accessor(root, a.2).map(|d| d.count)).collect::<Result<_, _>>()?;
    if let (Some(p), Some(&c)) = (h.points, counts.first())
        && p != c as u64
    {
        return Err(format!("the bitstream has {p} points but the accessors declare count {c}"));
    }
    // What the decoder will hold is about what the accessors say; charge it before.
    let mut total = (ind.count as u64).saturating_mul(4);
    for &c in &counts {
        total = total.saturating_add((c as u64).saturating_mul(16));
    }
    charge(total, &here)?;
    let at = std::time::Instant::now();
    let mesh = Mesh::decode(bytes)?;
    log::debug!("{here}: Draco decoded {} bytes in {:.2} ms", bytes.len(), at.elapsed().as_secs_f64() * 1e3);
    let points = mesh.points();
    let mut out = Vec::new();
    let faces = mesh.faces();
    if faces.len() != ind.count {
        return Err(format!(
            "{} indices decoded, the indices accessor {} declares {}",
            faces.len(),
            prim.indices,
            ind.count
        ));
    }
    if let Some(bad) = faces.iter().find(|&&i| i as usize >= points) {
        return Err(format!("decoded index {bad} is not below the {points} points"));
    }
    let max_index = if isize == 4 { u32::MAX as usize } else { (1usize << (8 * isize)) - 1 };
    if points > max_index + 1 {
        return Err(format!("/accessors/{}: {points} points do not fit its component type", prim.indices));
    }
    let mut ib = Vec::with_capacity(faces.len() * isize);
    for i in faces {
        ib.extend_from_slice(&i.to_le_bytes()[..isize]);
    }
    out.push((prim.indices, ib));
    let at = std::time::Instant::now();
    for (sem, id, acc) in &prim.attributes {
        let data = decode_attribute(root, &mesh, *id, *acc, points).map_err(|e| format!("attributes/{sem}: {e}"))?;
        out.push((*acc, data));
    }
    log::debug!("{here}: attributes read out in {:.2} ms", at.elapsed().as_secs_f64() * 1e3);
    Ok(out)
}

/// Attribute `id` as accessor `acc` declares it: type, count and min/max must agree.
fn decode_attribute(root: &Value, mesh: &Mesh, id: u32, acc: usize, points: usize) -> Result<Vec<u8>, String> {
    let d = accessor(root, acc)?;
    let a = mesh.attribute(id).ok_or_else(|| format!("Draco attribute {id} is not in the bitstream"))?;
    let ours = a.gltf_component_type();
    if ours != Some(d.component_type) || a.components != d.components {
        let theirs = ours.map_or("a type glTF lacks", type_name);
        return Err(format!(
            "Draco attribute {id} holds {} × {theirs}, but /accessors/{acc} declares {} × {}",
            a.components,
            d.components,
            type_name(d.component_type)
        ));
    }
    if points != d.count {
        return Err(format!("{points} points decoded, but /accessors/{acc}/count is {}", d.count));
    }
    let bytes = mesh.values(id, a).map_err(|e| format!("Draco attribute {id}: {e}"))?;
    check_bounds(&bytes, &d, acc)?;
    Ok(bytes)
}

/// The decoded values' per-component min/max against the declared ones. Floats may differ by
/// Draco's quantization (the bounds are the originals'), up to 1/64 of the range; integers
/// are exact (Draco's integer coding is lossless).
fn check_bounds(bytes: &[u8], d: &Declared, acc: usize) -> Result<(), String> {
    if d.min.is_none() && d.max.is_none() {
        return Ok(());
    }
    let size = component_size(d.component_type).unwrap_or(4);
    let n = d.components;
    let mut lo = vec![f64::INFINITY; n];
    let mut hi = vec![f64::NEG_INFINITY; n];
    for (k, c) in bytes.chunks_exact(size).enumerate() {
        let v = match d.component_type {
            5120 => f64::from(c[0] as i8),
            5121 => f64::from(c[0]),
            5122 => f64::from(i16::from_le_bytes([c[0], c[1]])),
            5123 => f64::from(u16::from_le_bytes([c[0], c[1]])),
            5125 => f64::from(u32::from_le_bytes([c[0], c[1], c[2], c[3]])),
            _ => f64::from(f32::from_le_bytes([c[0], c[1], c[2], c[3]])),
        };
        if !v.is_finite() {
            return Err(format!("decoded value {} of /accessors/{acc} is not finite", k / n));
        }
        lo[k % n] = lo[k % n].min(v);
        hi[k % n] = hi[k % n].max(v);
    }
    let float = d.component_type == 5126;
    for c in 0..n {
        let range = hi[c] - lo[c];
        let tol = if float { range / 64.0 + 1e-5 * hi[c].abs().max(lo[c].abs()).max(1.0) } else { 0.0 };
        for (key, decoded, declared) in [("min", lo[c], &d.min), ("max", hi[c], &d.max)] {
            if let Some(v) = declared.as_ref().and_then(|v| v.get(c))
                && (decoded - v).abs() > tol
            {
                return Err(format!("/accessors/{acc}/{key}/{c}: declares {v} but the decoded values reach {decoded}"));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headers_are_read_and_checked_without_the_decoder() {
        // Sequential 2.2: faces 3 (varint), points 300 (varint 0xac 0x02).
        let seq = [b'D', b'R', b'A', b'C', b'O', 2, 2, 1, 0, 0, 0, 3, 0xac, 0x02];
        assert_eq!(header(&seq).unwrap(), Header { version: (2, 2), method: 0, faces: Some(3), points: Some(300) });
        // Edgebreaker 2.2: traversal kind, encoded vertices 5, faces 129 (0x81 0x01).
        let eb = [b'D', b'R', b'A', b'C', b'O', 2, 2, 1, 1, 0, 0, 0, 5, 0x81, 0x01];
        assert_eq!(header(&eb).unwrap().faces, Some(129));
        assert!(header(&eb[..13]).unwrap_err().contains("cut short"));
        assert!(header(b"DRACX\x02\x02\x01\x01\x00\x00").unwrap_err().contains("no DRACO header"));
        let cloud = [b'D', b'R', b'A', b'C', b'O', 2, 2, 0, 1, 0, 0];
        assert!(header(&cloud).unwrap_err().contains("not a triangle mesh"));
        let future = [b'D', b'R', b'A', b'C', b'O', 2, 9, 1, 1, 0, 0];
        assert!(header(&future).unwrap_err().contains("version 2.9"));
        let metadata = [b'D', b'R', b'A', b'C', b'O', 2, 2, 1, 1, 0, 0x80, 0, 5, 0x81, 0x01];
        assert!(header(&metadata).unwrap_err().contains("metadata"));
    }

    #[test]
    fn the_extension_json_is_checked() {
        let root: Value = serde_json::json!({ "meshes": [ { "primitives": [
            { "attributes": { "POSITION": 0 }, "indices": 1,
              "extensions": { "KHR_draco_mesh_compression": { "bufferView": 0, "attributes": { "NORMAL": 1 } } } }
        ] } ] });
        assert_eq!(
            primitives(&root).unwrap_err(),
            "/meshes/0/primitives/0/extensions/KHR_draco_mesh_compression/attributes/NORMAL: \
             the primitive has no NORMAL attribute for it"
        );
    }

    #[test]
    fn bounds_allow_quantization_but_not_another_attribute() {
        let d = Declared { component_type: 5126, components: 1, count: 3, min: Some(vec![0.0]), max: Some(vec![1.0]) };
        let floats = |v: &[f32]| v.iter().flat_map(|x| x.to_le_bytes()).collect::<Vec<u8>>();
        assert!(check_bounds(&floats(&[0.0, 0.5, 1.001]), &d, 7).is_ok());
        let e = check_bounds(&floats(&[0.0, 0.5, 2.0]), &d, 7).unwrap_err();
        assert_eq!(e, "/accessors/7/max/0: declares 1 but the decoded values reach 2");
    }
}
