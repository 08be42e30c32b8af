//! The JSON of a glTF file, checked and repaired before the `gltf` crate reads it.
//!
//! The crate's serde types stop at the first surprise with a line and column. Here the JSON is
//! read as plain values first, so that a fault is named by its JSON pointer (`/meshes/0`),
//! what the spec allows but the crate does not read (a channel without a target node, a scene
//! without `nodes`, `1.0` where an integer is due) is repaired, and what the validator counts
//! as an error but does not stop a viewer (an empty array, a non-unit node rotation) becomes a
//! warning.

use std::collections::HashSet;

use serde_json::{Map, Value};

/// The parsed document and what was found on the way.
pub(super) struct Parsed {
    pub root: gltf::json::Root,
    pub warnings: Vec<String>,
    /// (animation, channel) pairs whose target names no node (spec-legal; skipped).
    pub nodeless_channels: HashSet<(usize, usize)>,
}

/// The top-level arrays of objects, each with the properties its objects must have.
const COLLECTIONS: &[(&str, &[&str])] = &[
    ("accessors", &["componentType", "count", "type"]),
    ("animations", &["channels", "samplers"]),
    ("buffers", &["byteLength"]),
    ("bufferViews", &["buffer", "byteLength"]),
    ("cameras", &["type"]),
    ("images", &[]),
    ("materials", &[]),
    ("meshes", &["primitives"]),
    ("nodes", &[]),
    ("samplers", &[]),
    ("scenes", &[]),
    ("skins", &["joints"]),
    ("textures", &[]),
];

/// Most faults listed in one refusal.
const MAX_LISTED: usize = 8;

/// Reads, checks and repairs the JSON text of a glTF file.
pub(super) fn parse(text: &[u8]) -> Result<Parsed, String> {
    let mut root: Value = serde_json::from_slice(text).map_err(|e| {
        let at = pointer_at(text, e.line(), e.column()).map(|p| format!(" (in {p})")).unwrap_or_default();
        format!("not valid JSON{at}: {e}")
    })?;
    let mut found = Found::default();
    tidy(&mut root, "", &mut found);
    let Value::Object(top) = &mut root else {
        return Err("/: the top level must be a JSON object".into());
    };
    // A file of another major version is judged by nothing else.
    if let Some(v) = top.get("asset").and_then(|a| a.get("version")).and_then(Value::as_str)
        && !v.starts_with("2.")
        && v.split_once('.').is_some_and(|(major, minor)| major.parse::<u64>().is_ok() && minor.parse::<u64>().is_ok())
    {
        return Err(format!("/asset/version: {v} is not glTF 2.x"));
    }
    check_structure(top, &mut found);
    if !found.errors.is_empty() {
        return Err(list(&found.errors));
    }
    check_values(top, &mut found);
    super::rules::check(top, &mut found.warnings, &mut found.errors);
    if !found.errors.is_empty() {
        return Err(list(&found.errors));
    }
    drop_unknown_attributes(top, &mut found);
    let nodeless_channels = repair(top);
    // Through text, not `from_value`: `extras` are raw JSON, which only the text reader keeps.
    let text = serde_json::to_vec(&root).map_err(|e| e.to_string())?;
    let parsed = gltf::json::Root::from_slice(&text)
        .map_err(|e| root.as_object().and_then(which_object_fails).unwrap_or_else(|| e.to_string()))?;
    Ok(Parsed { root: parsed, warnings: found.warnings, nodeless_channels })
}

fn list(errors: &[String]) -> String {
    let more =
        if errors.len() > MAX_LISTED { format!(" (and {} more)", errors.len() - MAX_LISTED) } else { String::new() };
    format!("{}{more}", errors.iter().take(MAX_LISTED).cloned().collect::<Vec<_>>().join("; "))
}

#[derive(Default)]
struct Found {
    warnings: Vec<String>,
    errors: Vec<String>,
}

/// Walks every value: integral floats become integers (`1.0` is a valid index in JSON, not
/// to serde), empty arrays are reported, and `extensions` that are not objects are reported
/// and dropped.
fn tidy(v: &mut Value, ptr: &str, found: &mut Found) {
    match v {
        Value::Number(n) => {
            if let Some(f) = n.as_f64().filter(|_| n.is_f64())
                && f.fract() == 0.0
                && f.abs() < 9.0e15
            {
                *v = Value::from(f as i64);
            }
        }
        Value::Array(items) => {
            if items.is_empty() {
                found.warnings.push(format!("{ptr}: empty array (omit the property instead)"));
            }
            for (i, item) in items.iter_mut().enumerate() {
                tidy(item, &format!("{ptr}/{i}"), found);
            }
        }
        Value::Object(map) => {
            if let Some(ext) = map.get_mut("extensions") {
                let here = format!("{ptr}/extensions");
                match ext {
                    Value::Object(exts) => exts.retain(|name, e| {
                        let ok = e.is_object();
                        if !ok {
                            found.warnings.push(format!("{here}/{name}: an extension must be a JSON object; ignored"));
                        }
                        ok
                    }),
                    _ => {
                        found.warnings.push(format!("{here}: must be a JSON object; ignored"));
                        map.remove("extensions");
                    }
                }
            }
            for (key, item) in map.iter_mut() {
                // What extensions and extras hold is theirs to define.
                if key == "extras" || key == "extensions" {
                    continue;
                }
                tidy(item, &format!("{ptr}/{key}"), found);
            }
        }
        _ => {}
    }
}

/// Shapes the `gltf` crate needs: collections are arrays of objects with their required
/// properties. Faults here refuse the file.
fn check_structure(top: &Map<String, Value>, found: &mut Found) {
    let need = |found: &mut Found, obj: &Map<String, Value>, ptr: &str, keys: &[&str]| {
        for k in keys {
            if !obj.contains_key(*k) {
                found.errors.push(format!("{ptr}: missing required property {k:?}"));
            }
        }
    };
    match top.get("asset") {
        Some(Value::Object(a)) => need(found, a, "/asset", &["version"]),
        Some(_) => found.errors.push("/asset: must be a JSON object".into()),
        None => found.errors.push("/: missing required property \"asset\"".into()),
    }
    for (name, required) in COLLECTIONS {
        let Some(v) = top.get(*name) else { continue };
        let Value::Array(items) = v else {
            found.errors.push(format!("/{name}: must be an array"));
            continue;
        };
        for (i, item) in items.iter().enumerate() {
            let ptr = format!("/{name}/{i}");
            let Value::Object(obj) = item else {
                found.errors.push(format!("{ptr}: must be a JSON object"));
                continue;
            };
            need(found, obj, &ptr, required);
            for_each_object(obj, "sparse", &ptr, |o, p| need(found, o, p, &["count", "indices", "values"]));
            if let Some(Value::Object(sparse)) = obj.get("sparse") {
                let p = format!("{ptr}/sparse");
                for_each_object(sparse, "indices", &p, |o, p| need(found, o, p, &["bufferView", "componentType"]));
                for_each_object(sparse, "values", &p, |o, p| need(found, o, p, &["bufferView"]));
            }
            for_each_object(obj, "channels", &ptr, |o, p| {
                need(found, o, p, &["sampler", "target"]);
                for_each_object(o, "target", p, |t, p| need(found, t, p, &["path"]));
            });
            if *name == "animations" {
                for_each_object(obj, "samplers", &ptr, |o, p| need(found, o, p, &["input", "output"]));
            }
            for_each_object(obj, "primitives", &ptr, |o, p| need(found, o, p, &["attributes"]));
            for_each_object(obj, "perspective", &ptr, |o, p| need(found, o, p, &["yfov", "znear"]));
            for_each_object(obj, "orthographic", &ptr, |o, p| need(found, o, p, &["xmag", "ymag", "zfar", "znear"]));
            if *name == "materials" {
                let pbr = format!("{ptr}/pbrMetallicRoughness");
                for key in ["normalTexture", "occlusionTexture", "emissiveTexture"] {
                    for_each_object(obj, key, &ptr, |o, p| need(found, o, p, &["index"]));
                }
                if let Some(Value::Object(m)) = obj.get("pbrMetallicRoughness") {
                    for key in ["baseColorTexture", "metallicRoughnessTexture"] {
                        for_each_object(m, key, &pbr, |o, p| need(found, o, p, &["index"]));
                    }
                }
            }
        }
    }
}

/// Calls `f` with `obj[key]` when it is an object, or with each object of it when it is an
/// array; a value of another type is left to the `gltf` crate's message.
fn for_each_object(obj: &Map<String, Value>, key: &str, ptr: &str, mut f: impl FnMut(&Map<String, Value>, &str)) {
    match obj.get(key) {
        Some(Value::Object(o)) => f(o, &format!("{ptr}/{key}")),
        Some(Value::Array(items)) => {
            for (i, item) in items.iter().enumerate() {
                if let Value::Object(o) = item {
                    f(o, &format!("{ptr}/{key}/{i}"));
                }
            }
        }
        _ => {}
    }
}

fn number(v: Option<&Value>) -> Option<f64> {
    v.and_then(Value::as_f64)
}

/// Values the validator counts as errors that a viewer can still show: warnings. A glTF
/// major version other than 2 refuses the file.
fn check_values(top: &Map<String, Value>, found: &mut Found) {
    let asset = top.get("asset").and_then(Value::as_object);
    let version = |key: &str| -> Option<(u64, u64)> {
        let s = asset?.get(key)?.as_str()?;
        let (major, minor) = s.split_once('.')?;
        Some((major.parse().ok()?, minor.parse().ok()?))
    };
    match version("version") {
        Some((2, _)) => {}
        Some((major, minor)) => found.errors.push(format!("/asset/version: {major}.{minor} is not glTF 2.x")),
        None => found.errors.push("/asset/version: must be a string \"major.minor\"".into()),
    }
    if let (Some(min), Some(v)) = (version("minVersion"), version("version"))
        && min > v
    {
        found.warnings.push(format!("/asset/minVersion: {}.{} is greater than version {}.{}", min.0, min.1, v.0, v.1));
    }
    let items = |name: &str| top.get(name).and_then(Value::as_array).cloned().unwrap_or_default();
    for (i, cam) in items("cameras").iter().enumerate() {
        if let Some(o) = cam.get("orthographic") {
            let (near, far) = (number(o.get("znear")), number(o.get("zfar")));
            if let (Some(n), Some(f)) = (near, far)
                && f <= n
            {
                found.warnings.push(format!("/cameras/{i}/orthographic: zfar {f} is not greater than znear {n}"));
            }
        }
        if let Some(p) = cam.get("perspective") {
            let (near, far) = (number(p.get("znear")), number(p.get("zfar")));
            if near.is_some_and(|n| n <= 0.0) || matches!((near, far), (Some(n), Some(f)) if f <= n) {
                found
                    .warnings
                    .push(format!("/cameras/{i}/perspective: znear {near:?} and zfar {far:?} are out of range"));
            }
        }
    }
    for (i, node) in items("nodes").iter().enumerate() {
        if let Some(r) = node.get("rotation").and_then(Value::as_array)
            && r.len() == 4
        {
            let len = r.iter().filter_map(Value::as_f64).map(|x| x * x).sum::<f64>().sqrt();
            if (len - 1.0).abs() > 5e-4 {
                found.warnings.push(format!("/nodes/{i}/rotation: length {len:.4} is not 1; normalized"));
            }
        }
        if node.get("weights").is_some() && node.get("mesh").is_none() {
            found.warnings.push(format!("/nodes/{i}/weights: the node has no mesh to weight; ignored"));
        }
    }
}

/// glTF 2.0 §3.7.2.1 attribute names: the known semantics, `TEXCOORD_n`-style sets without
/// leading zeros, or an application's `_NAME`.
fn is_attribute_name(name: &str) -> bool {
    if matches!(name, "POSITION" | "NORMAL" | "TANGENT") || (name.starts_with('_') && name.len() > 1) {
        return true;
    }
    let Some((semantic, set)) = name.rsplit_once('_') else { return false };
    matches!(semantic, "TEXCOORD" | "COLOR" | "JOINTS" | "WEIGHTS")
        && !set.is_empty()
        && set.bytes().all(|b| b.is_ascii_digit())
        && (set == "0" || !set.starts_with('0'))
}

/// Attributes whose names are not glTF semantics are reported and ignored (the `gltf` crate
/// would refuse the file without saying which).
fn drop_unknown_attributes(top: &mut Map<String, Value>, found: &mut Found) {
    let Some(Value::Array(meshes)) = top.get_mut("meshes") else { return };
    for (m, mesh) in meshes.iter_mut().enumerate() {
        let Some(Value::Array(prims)) = mesh.get_mut("primitives") else { continue };
        for (p, prim) in prims.iter_mut().enumerate() {
            let Some(Value::Object(attrs)) = prim.get_mut("attributes") else { continue };
            attrs.retain(|name, _| {
                let ok = is_attribute_name(name);
                if !ok {
                    found.warnings.push(format!(
                        "/meshes/{m}/primitives/{p}/attributes/{name}: not a glTF attribute name; ignored"
                    ));
                }
                ok
            });
        }
    }
}

/// What the spec allows and the `gltf` crate cannot read. Returns the channels left without
/// a target node (they get an index past every node and are skipped later).
fn repair(top: &mut Map<String, Value>) -> HashSet<(usize, usize)> {
    if let Some(Value::Array(scenes)) = top.get_mut("scenes") {
        for s in scenes.iter_mut().filter_map(Value::as_object_mut) {
            s.entry("nodes").or_insert_with(|| Value::Array(Vec::new()));
        }
    }
    let mut nodeless = HashSet::new();
    if let Some(Value::Array(anims)) = top.get_mut("animations") {
        for (a, anim) in anims.iter_mut().enumerate() {
            let Some(Value::Array(channels)) = anim.get_mut("channels") else { continue };
            for (c, ch) in channels.iter_mut().enumerate() {
                if let Some(Value::Object(t)) = ch.get_mut("target")
                    && !t.contains_key("node")
                {
                    t.insert("node".into(), Value::from(u32::MAX));
                    nodeless.insert((a, c));
                }
            }
        }
    }
    nodeless
}

/// The first top-level object the `gltf` crate cannot read, as "/meshes/3: why".
fn which_object_fails(top: &Map<String, Value>) -> Option<String> {
    fn first<T: serde::de::DeserializeOwned>(top: &Map<String, Value>, name: &str) -> Option<String> {
        let items = top.get(name)?.as_array()?;
        items
            .iter()
            .enumerate()
            .find_map(|(i, v)| serde_json::from_str::<T>(&v.to_string()).err().map(|e| format!("/{name}/{i}: {e}")))
    }
    use gltf::json;
    let asset = top.get("asset").and_then(|a| serde_json::from_str::<json::Asset>(&a.to_string()).err());
    asset
        .map(|e| format!("/asset: {e}"))
        .or_else(|| first::<json::Accessor>(top, "accessors"))
        .or_else(|| first::<json::Animation>(top, "animations"))
        .or_else(|| first::<json::Buffer>(top, "buffers"))
        .or_else(|| first::<json::buffer::View>(top, "bufferViews"))
        .or_else(|| first::<json::Camera>(top, "cameras"))
        .or_else(|| first::<json::Image>(top, "images"))
        .or_else(|| first::<json::Material>(top, "materials"))
        .or_else(|| first::<json::Mesh>(top, "meshes"))
        .or_else(|| first::<json::Node>(top, "nodes"))
        .or_else(|| first::<json::texture::Sampler>(top, "samplers"))
        .or_else(|| first::<json::Scene>(top, "scenes"))
        .or_else(|| first::<json::Skin>(top, "skins"))
        .or_else(|| first::<json::Texture>(top, "textures"))
}

/// The JSON pointer of the innermost value that contains `line`:`column` (1-based, as serde
/// reports them), for syntax errors that serde only places by position.
fn pointer_at(text: &[u8], line: usize, column: usize) -> Option<String> {
    // Byte offset of the position.
    let mut offset = 0;
    let mut l = 1;
    while l < line {
        offset += text.get(offset..)?.iter().position(|&b| b == b'\n')? + 1;
        l += 1;
    }
    let end = (offset + column.saturating_sub(1)).min(text.len());
    // A container stack: for objects the last key, for arrays the current index.
    enum Frame {
        Object(Option<String>),
        Array(usize),
    }
    let mut stack: Vec<Frame> = Vec::new();
    let mut i = 0;
    let mut last_string: Option<String> = None;
    while i < end {
        match text[i] {
            b'"' => {
                let start = i + 1;
                i += 1;
                while i < text.len() && text[i] != b'"' {
                    i += if text[i] == b'\\' { 2 } else { 1 };
                }
                last_string = Some(String::from_utf8_lossy(&text[start..i.min(text.len())]).into_owned());
            }
            b'{' => stack.push(Frame::Object(None)),
            b'[' => stack.push(Frame::Array(0)),
            b'}' | b']' => {
                stack.pop();
            }
            b':' => {
                if let Some(Frame::Object(key)) = stack.last_mut() {
                    *key = last_string.take();
                }
            }
            b',' => match stack.last_mut() {
                Some(Frame::Array(n)) => *n += 1,
                Some(Frame::Object(key)) => *key = None,
                None => {}
            },
            _ => {}
        }
        i += 1;
    }
    let mut out = String::new();
    for f in &stack {
        match f {
            Frame::Object(Some(k)) => out.push_str(&format!("/{k}")),
            Frame::Object(None) => {}
            Frame::Array(n) => out.push_str(&format!("/{n}")),
        }
    }
    Some(if out.is_empty() { "/".into() } else { out })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn syntax_errors_are_placed_by_pointer() {
        let text = b"{\n \"cameras\": [{\"a\": 1}, {\"perspective\": {\"znear\": 1e999}}]\n}";
        let e = serde_json::from_slice::<Value>(text).unwrap_err();
        assert_eq!(pointer_at(text, e.line(), e.column()).as_deref(), Some("/cameras/1/perspective/znear"));
        let err = parse(text).err().unwrap();
        assert!(err.contains("(in /cameras/1/perspective/znear)"), "{err}");
    }

    #[test]
    fn structure_faults_name_the_object() {
        let err =
            parse(br#"{"asset":{"version":"2.0"},"meshes":[{"primitives":[{"attributes":{}}]},{}]}"#).err().unwrap();
        assert_eq!(err, "/meshes/1: missing required property \"primitives\"");
        let err = parse(br#"{"asset":{"version":"2.0"},"samplers":{}}"#).err().unwrap();
        assert_eq!(err, "/samplers: must be an array");
        let err = parse(br#"{"asset":{"version":"1.0"}}"#).err().unwrap();
        assert_eq!(err, "/asset/version: 1.0 is not glTF 2.x");
    }

    #[test]
    fn attribute_names_follow_the_spec() {
        for ok in ["POSITION", "TEXCOORD_0", "TEXCOORD_12", "JOINTS_1", "_ID", "COLOR_3"] {
            assert!(is_attribute_name(ok), "{ok}");
        }
        for bad in ["TEXCOORD_00", "TEXCOORD_01", "TEXCOORD", "INVALID_", "_", "COLOR_-1", "texcoord_0", "INVALID_1_1"]
        {
            assert!(!is_attribute_name(bad), "{bad}");
        }
    }

    #[test]
    fn spec_legal_forms_are_repaired() {
        let p = parse(
            br#"{"asset":{"version":"2.0"},"scenes":[{}],"nodes":[{"mesh":0.0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
                "accessors":[{"componentType":5126,"count":1,"type":"VEC3","min":[0,0,0],"max":[0,0,0]},
                    {"componentType":5126,"count":1,"type":"SCALAR","min":[0],"max":[0]},
                    {"componentType":5126,"count":1,"type":"VEC4"}],"extras":42,
                "animations":[{"channels":[{"sampler":0,"target":{"path":"rotation"}}],"samplers":[{"input":1,"output":2}]}]}"#,
        )
        .unwrap();
        assert!(p.warnings.is_empty(), "{:?}", p.warnings);
        assert_eq!(p.nodeless_channels, HashSet::from([(0, 0)]));
        assert_eq!(p.root.nodes[0].mesh.map(|m| m.value()), Some(0));
    }
}
