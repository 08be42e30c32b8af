//! The mutations of tests/oracle.rs: each changes one thing in a [`Doc`] and says what, or
//! returns None when the document has nothing it applies to.

use serde_json::{Value, json};

use crate::gltf_gen::{Doc, Rng, jpeg_4x4, png_4x4};

/// Files written next to the model by a mutation (an image file, a broken one).
pub type Resources = Vec<(String, Vec<u8>)>;
type Mutation = fn(&mut Doc, &mut Rng, &mut Resources) -> Option<String>;

/// The mutations with their weights (how often each is drawn).
pub const MUTATIONS: &[(u32, &str, Mutation)] = &[
    (12, "remove a field", remove_field),
    (10, "retype a value", retype_value),
    (10, "number out of range", number_out_of_range),
    (4, "array element", array_element),
    (6, "accessor count", accessor_count),
    (4, "accessor offset", accessor_offset),
    (4, "view length or offset", view_length),
    (4, "byte stride", byte_stride),
    (2, "buffer length", buffer_length),
    (3, "component type or type", component_type),
    (3, "accessor bounds", accessor_bounds),
    (5, "index data", index_data),
    (5, "float data", float_data),
    (4, "weights and joints data", skin_data),
    (5, "node matrix", node_matrix),
    (4, "node rotation and scale", node_rotation),
    (4, "inverse bind matrices", ibm),
    (4, "skin joints", skin_joints),
    (5, "sampler keys", sampler_keys),
    (4, "sampler and channel", sampler_channel),
    (4, "morph targets", morph_targets),
    (6, "images", images),
    (3, "textures and materials", textures),
    (4, "attributes", attributes),
    (3, "primitive mode and indices", primitive),
    (3, "node hierarchy", hierarchy),
    (3, "buffer URI", buffer_uri),
    (2, "asset and extensions", asset),
];

/// Draws one mutation by weight and applies it (up to 8 tries for one that applies).
pub fn mutate(doc: &mut Doc, rng: &mut Rng, res: &mut Resources) -> String {
    let total: u32 = MUTATIONS.iter().map(|m| m.0).sum();
    for _ in 0..8 {
        let mut r = rng.below(total as usize) as u32;
        for (w, name, f) in MUTATIONS {
            if r < *w {
                // A mutation that trips over what an earlier one left (an emptied array) is
                // undone and another drawn: the generator's own slips are not under test.
                let before = doc.clone();
                match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| f(doc, rng, res))) {
                    Ok(Some(what)) => return format!("{name}: {what}"),
                    Ok(None) => {}
                    Err(_) => *doc = before,
                }
                break;
            }
            r -= w;
        }
    }
    "nothing applied".into()
}

/// Every JSON pointer in `v` (objects and arrays included), but not inside buffer data URIs.
fn pointers(v: &Value, at: String, out: &mut Vec<String>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                let p = format!("{at}/{k}");
                out.push(p.clone());
                pointers(x, p, out);
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                let p = format!("{at}/{i}");
                out.push(p.clone());
                pointers(x, p, out);
            }
        }
        _ => {}
    }
}

fn random_pointer(doc: &Doc, rng: &mut Rng, keep: impl Fn(&Value) -> bool) -> Option<String> {
    let mut all = Vec::new();
    pointers(&doc.json, String::new(), &mut all);
    all.retain(|p| doc.json.pointer(p).is_some_and(&keep));
    (!all.is_empty()).then(|| all[rng.below(all.len())].clone())
}

/// Splits `/a/b/3` into (`/a/b`, `3`).
fn parent_and_key(p: &str) -> (&str, &str) {
    p.rsplit_once('/').unwrap()
}

fn remove_field(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let p = random_pointer(doc, rng, |_| true)?;
    let (parent, key) = parent_and_key(&p);
    match doc.json.pointer_mut(parent)? {
        Value::Object(m) => {
            m.remove(key);
        }
        Value::Array(a) => {
            a.remove(key.parse::<usize>().ok()?);
        }
        _ => return None,
    }
    Some(format!("removed {p}"))
}

fn retype_value(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let p = random_pointer(doc, rng, |_| true)?;
    let v = doc.json.pointer_mut(&p)?;
    let new = match (rng.below(6), &*v) {
        (0, Value::String(_)) | (1, Value::String(_)) => json!(1),
        (0, _) => json!("x"),
        (1, _) => json!(true),
        (2, _) => json!({}),
        (3, _) => json!([]),
        (4, Value::Number(n)) => json!([n.clone()]),
        (4, _) => Value::Null,
        (_, Value::Array(a)) if !a.is_empty() => a[0].clone(),
        _ => json!(0.5),
    };
    let text = format!("{p} = {new}");
    *v = new;
    Some(text)
}

fn number_out_of_range(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let p = random_pointer(doc, rng, Value::is_number)?;
    let v = doc.json.pointer_mut(&p)?;
    let x = v.as_f64()?;
    let new = match rng.below(9) {
        0 => json!(-1),
        1 => json!(x + 1.0),
        2 => json!(x - 1.0),
        3 => json!(4294967296u64),
        4 => json!(x + 0.5),
        5 => json!(0),
        6 => json!(x * 2.0 + 3.0),
        7 => json!(-x - 0.25),
        _ => json!(1e30),
    };
    // The validator walks every element of an accessor (2^32 of them takes it minutes); a
    // count stays within a thousand times the real one. tests/import.rs covers huge counts.
    let new =
        if p.ends_with("/count") && new.as_f64().is_some_and(|n| n > 1e6) { json!(x as u64 * 1000 + 7) } else { new };
    let text = format!("{p}: {x} -> {new}");
    *v = new;
    Some(text)
}

fn array_element(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let p = random_pointer(doc, rng, |v| v.as_array().is_some_and(|a| !a.is_empty()))?;
    let a = doc.json.pointer_mut(&p)?.as_array_mut()?;
    let k = rng.below(a.len());
    Some(match rng.below(3) {
        0 => {
            let e = a[k].clone();
            a.push(e);
            format!("{p}: element {k} repeated at the end")
        }
        1 => {
            a.clear();
            format!("{p}: emptied")
        }
        _ => {
            a.swap(0, k);
            a.truncate(a.len().max(2) - 1);
            format!("{p}: element {k} moved first, last dropped")
        }
    })
}

fn some_index(doc: &Doc, rng: &mut Rng, key: &str) -> Option<usize> {
    let n = doc.count(key);
    (n > 0).then(|| rng.below(n))
}

fn accessor_count(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let a = some_index(doc, rng, "accessors")?;
    let c = doc.json["accessors"][a]["count"].as_u64()?;
    let new = *rng.pick(&[0, c.saturating_sub(1), c + 1, c * 2, 1, c.saturating_sub(3)]);
    doc.json["accessors"][a]["count"] = json!(new);
    Some(format!("accessor {a} count {c} -> {new}"))
}

fn accessor_offset(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let a = some_index(doc, rng, "accessors")?;
    let o = doc.json["accessors"][a]["byteOffset"].as_u64().unwrap_or(0);
    let new = o + *rng.pick(&[1u64, 2, 4, 12, 16, 1000]);
    doc.json["accessors"][a]["byteOffset"] = json!(new);
    Some(format!("accessor {a} byteOffset {o} -> {new}"))
}

fn view_length(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let v = some_index(doc, rng, "bufferViews")?;
    let view = &mut doc.json["bufferViews"][v];
    let (len, off) = (view["byteLength"].as_u64()?, view["byteOffset"].as_u64().unwrap_or(0));
    if rng.chance(2) {
        let new = *rng.pick(&[len.saturating_sub(1), len / 2, len + 4, 0, len.saturating_sub(4)]);
        view["byteLength"] = json!(new);
        Some(format!("buffer view {v} byteLength {len} -> {new}"))
    } else {
        let new = off + *rng.pick(&[1u64, 2, 4, 8, 100_000]);
        view["byteOffset"] = json!(new);
        Some(format!("buffer view {v} byteOffset {off} -> {new}"))
    }
}

fn byte_stride(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let v = some_index(doc, rng, "bufferViews")?;
    let s = *rng.pick(&[0u64, 1, 3, 4, 8, 12, 16, 20, 64, 252, 256]);
    if rng.chance(6) {
        doc.json["bufferViews"][v].as_object_mut()?.remove("byteStride");
        return Some(format!("buffer view {v} byteStride removed"));
    }
    doc.json["bufferViews"][v]["byteStride"] = json!(s);
    Some(format!("buffer view {v} byteStride {s}"))
}

fn buffer_length(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let b = some_index(doc, rng, "buffers")?;
    let len = doc.json["buffers"][b]["byteLength"].as_u64()?;
    let new = *rng.pick(&[len + 1, len + 8, len.saturating_sub(1), len / 2, 0]);
    doc.json["buffers"][b]["byteLength"] = json!(new);
    Some(format!("buffer {b} byteLength {len} -> {new}"))
}

fn component_type(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let a = some_index(doc, rng, "accessors")?;
    if rng.chance(2) {
        let t = *rng.pick(&[5120u64, 5121, 5122, 5123, 5124, 5125, 5126, 1234]);
        doc.json["accessors"][a]["componentType"] = json!(t);
        Some(format!("accessor {a} componentType {t}"))
    } else if rng.chance(3) {
        doc.json["accessors"][a]["normalized"] = json!(true);
        Some(format!("accessor {a} normalized"))
    } else {
        let t = *rng.pick(&["SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4", "VEC5"]);
        doc.json["accessors"][a]["type"] = json!(t);
        Some(format!("accessor {a} type {t}"))
    }
}

fn accessor_bounds(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let a = some_index(doc, rng, "accessors")?;
    let acc = doc.json["accessors"][a].as_object_mut()?;
    let key = if rng.chance(2) { "min" } else { "max" };
    match (rng.below(3), acc.get_mut(key)) {
        (0, Some(_)) => {
            acc.remove(key);
            Some(format!("accessor {a} {key} removed"))
        }
        (1, Some(Value::Array(v))) if !v.is_empty() => {
            let k = rng.below(v.len());
            let x = v[k].as_f64().unwrap_or(0.0);
            // Tighter than the data: some element is now out of the declared bound.
            v[k] = json!(if key == "min" { x + 0.25 } else { x - 0.25 });
            Some(format!("accessor {a} {key}[{k}] tightened"))
        }
        (_, Some(Value::Array(v))) => {
            v.push(json!(0));
            Some(format!("accessor {a} {key} one value too many"))
        }
        _ => None,
    }
}

/// Accessors used as `what` by some primitive (e.g. "indices", "POSITION").
fn primitive_accessors(doc: &Doc, what: &str) -> Vec<usize> {
    let mut out = Vec::new();
    for m in doc.json["meshes"].as_array().into_iter().flatten() {
        for p in m["primitives"].as_array().into_iter().flatten() {
            let v = if what == "indices" { &p["indices"] } else { &p["attributes"][what] };
            out.extend(v.as_u64().map(|x| x as usize));
        }
    }
    out
}

fn index_data(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let list = primitive_accessors(doc, "indices");
    let a = *list.get(rng.below(list.len()))?;
    let count = doc.json["accessors"][a]["count"].as_u64()? as usize;
    let k = rng.below(count);
    let restart = match doc.json["accessors"][a]["componentType"].as_u64()? {
        5121 => 255.0,
        5123 => 65535.0,
        _ => 4294967295.0,
    };
    let v = if rng.chance(2) { restart } else { (1000 + rng.below(100)) as f64 };
    doc.write_element(a, k, &[v]).then(|| format!("accessor {a} index {k} = {v}"))
}

fn float_accessor(doc: &Doc, rng: &mut Rng) -> Option<usize> {
    let floats: Vec<usize> = (0..doc.count("accessors"))
        .filter(|&a| doc.json["accessors"][a]["componentType"].as_u64() == Some(5126) && doc.element(a, 0).is_some())
        .collect();
    floats.get(rng.below(floats.len())).copied()
}

fn float_data(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let a = float_accessor(doc, rng)?;
    let count = doc.json["accessors"][a]["count"].as_u64()? as usize;
    let k = rng.below(count);
    let mut e = doc.read_element(a, k)?;
    let c = rng.below(e.len());
    e[c] = *rng.pick(&[f64::NAN, f64::INFINITY, -1e9, 1e9, e[c] * 1.5 + 0.5, -e[c], 0.0]);
    let text = format!("accessor {a} element {k} component {c} = {}", e[c]);
    doc.write_element(a, k, &e).then_some(text)
}

fn skin_data(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let key = *rng.pick(&["JOINTS_0", "WEIGHTS_0", "NORMAL", "TANGENT", "COLOR_0", "TEXCOORD_0"]);
    let list = primitive_accessors(doc, key);
    let a = *list.get(rng.below(list.len()))?;
    let count = doc.json["accessors"][a]["count"].as_u64()? as usize;
    let k = rng.below(count);
    let mut e = doc.read_element(a, k)?;
    let c = rng.below(e.len());
    match key {
        "JOINTS_0" if rng.chance(2) => e[c] = 200.0,
        "JOINTS_0" => {
            let n = e.len();
            e[(c + 1) % n] = e[c]
        }
        "WEIGHTS_0" if rng.chance(2) => e[c] = -0.25,
        _ => e[c] += 0.5,
    }
    let text = format!("{key} accessor {a} element {k} = {e:?}");
    doc.write_element(a, k, &e).then_some(text)
}

fn node_matrix(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let n = some_index(doc, rng, "nodes")?;
    let (m, what): ([f64; 16], &str) = match rng.below(5) {
        // Shear: not decomposable into TRS.
        0 => ([1.0, 0.0, 0.0, 0.0, 0.7, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], "shear"),
        1 => ([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], "singular"),
        2 => ([1.0, 0.0, 0.0, 0.5, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], "projective"),
        3 => ([0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 2.0, 3.0, 1.0], "a rotation and move"),
        _ => ([2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0], "a scale"),
    };
    let node = doc.json["nodes"][n].as_object_mut()?;
    node.insert("matrix".into(), json!(m));
    if !rng.chance(3) {
        node.remove("translation");
        node.remove("rotation");
        node.remove("scale");
    }
    Some(format!("node {n} matrix {what}"))
}

fn node_rotation(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let n = some_index(doc, rng, "nodes")?;
    let node = doc.json["nodes"][n].as_object_mut()?;
    let (key, v) = match rng.below(4) {
        0 => ("rotation", json!([0.0, 0.0, 0.0, 2.0])),
        1 => ("rotation", json!([0.0, 0.0, 0.0, 0.0])),
        2 => ("rotation", json!([0.5, 0.5, 0.5, 0.6])),
        _ => ("scale", json!([0.0, 1.0, 1.0])),
    };
    let text = format!("node {n} {key} {v}");
    node.insert(key.into(), v);
    Some(text)
}

fn ibm(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let s = some_index(doc, rng, "skins")?;
    let a = doc.json["skins"][s]["inverseBindMatrices"].as_u64()? as usize;
    let count = doc.json["accessors"][a]["count"].as_u64()? as usize;
    match rng.below(3) {
        0 => {
            doc.json["accessors"][a]["count"] = json!(count.saturating_sub(1));
            Some(format!("skin {s} IBM accessor {a} count {count} -> {}", count.saturating_sub(1)))
        }
        1 => {
            let k = rng.below(count);
            let zero = [0.0; 16];
            doc.write_element(a, k, &zero).then(|| format!("skin {s} IBM {k} all zero"))
        }
        _ => {
            let k = rng.below(count);
            let mut m = doc.read_element(a, k)?;
            m[3] = 0.5;
            doc.write_element(a, k, &m).then(|| format!("skin {s} IBM {k} projective row"))
        }
    }
}

fn skin_joints(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let s = some_index(doc, rng, "skins")?;
    let joints = doc.json["skins"][s]["joints"].as_array()?.clone();
    if joints.is_empty() {
        return None;
    }
    match rng.below(4) {
        0 => {
            // A second root, made a joint: the joints have no common root.
            let n = doc.count("nodes");
            doc.list("nodes").push(json!({ "name": "stray" }));
            let k = rng.below(joints.len());
            doc.json["skins"][s]["joints"][k] = json!(n);
            if let Some(sc) = doc.json["scenes"][0]["nodes"].as_array_mut() {
                sc.push(json!(n));
            }
            Some(format!("skin {s} joint {k} -> a new root node {n}"))
        }
        1 => {
            let k = rng.below(joints.len());
            doc.json["skins"][s]["joints"].as_array_mut()?.push(joints[k].clone());
            Some(format!("skin {s} joint {k} listed twice"))
        }
        2 => {
            let n = some_index(doc, rng, "nodes")?;
            doc.json["skins"][s]["skeleton"] = json!(n);
            Some(format!("skin {s} skeleton -> node {n}"))
        }
        _ => {
            doc.json["skins"][s]["joints"] = json!([]);
            Some(format!("skin {s} without joints"))
        }
    }
}

fn sampler(doc: &Doc, rng: &mut Rng) -> Option<(usize, usize)> {
    let a = some_index(doc, rng, "animations")?;
    let n = doc.json["animations"][a]["samplers"].as_array()?.len();
    (n > 0).then(|| (a, rng.below(n)))
}

fn sampler_keys(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let (a, s) = sampler(doc, rng)?;
    let smp = doc.json["animations"][a]["samplers"][s].clone();
    let input = smp["input"].as_u64()? as usize;
    let count = doc.json["accessors"][input]["count"].as_u64()? as usize;
    match rng.below(5) {
        0 if count >= 2 => {
            let k = 1 + rng.below(count - 1);
            let prev = doc.read_element(input, k - 1)?;
            doc.write_element(input, k, &prev).then(|| format!("animation {a} sampler {s}: time {k} repeats {k}-1"))
        }
        1 => doc.write_element(input, 0, &[-1.0]).then(|| format!("animation {a} sampler {s}: time 0 negative")),
        2 => {
            doc.json["accessors"][input].as_object_mut()?.remove(if rng.chance(2) { "min" } else { "max" });
            Some(format!("animation {a} sampler {s}: input bounds removed"))
        }
        3 => {
            let out = smp["output"].as_u64()? as usize;
            let c = doc.json["accessors"][out]["count"].as_u64()?;
            doc.json["accessors"][out]["count"] = json!(c.saturating_sub(1));
            Some(format!("animation {a} sampler {s}: output count {c} -> {}", c.saturating_sub(1)))
        }
        _ => {
            // A rotation key that is not a unit quaternion.
            let ch = doc.json["animations"][a]["channels"]
                .as_array()?
                .iter()
                .find(|c| c["sampler"].as_u64() == Some(s as u64) && c["target"]["path"] == "rotation")?;
            let _ = ch;
            let out = smp["output"].as_u64()? as usize;
            let k = rng.below(doc.json["accessors"][out]["count"].as_u64()? as usize);
            doc.write_element(out, k, &[0.0, 0.0, 0.0, 3.0])
                .then(|| format!("animation {a} sampler {s}: rotation {k} length 3"))
        }
    }
}

fn sampler_channel(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let (a, s) = sampler(doc, rng)?;
    let anim = &mut doc.json["animations"][a];
    match rng.below(4) {
        0 => {
            let i = *rng.pick(&["STEP", "LINEAR", "CUBICSPLINE", "SPLINE", "linear"]);
            anim["samplers"][s]["interpolation"] = json!(i);
            Some(format!("animation {a} sampler {s} interpolation {i}"))
        }
        1 => {
            let c = anim["channels"].as_array()?.len();
            if c == 0 {
                return None;
            }
            let k = rng.below(c);
            let p = *rng.pick(&["weights", "scale", "translation", "rotation", "matrix"]);
            anim["channels"][k]["target"]["path"] = json!(p);
            Some(format!("animation {a} channel {k} path {p}"))
        }
        2 => {
            let ch = anim["channels"].as_array_mut().filter(|c| !c.is_empty())?;
            let k = rng.below(ch.len());
            let dup = ch[k].clone();
            ch.push(dup);
            Some(format!("animation {a} channel {k} duplicated"))
        }
        _ => {
            let other = rng.below(doc.count("accessors"));
            let which = if rng.chance(2) { "input" } else { "output" };
            doc.json["animations"][a]["samplers"][s][which] = json!(other);
            Some(format!("animation {a} sampler {s} {which} -> accessor {other}"))
        }
    }
}

fn morph_targets(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let m = some_index(doc, rng, "meshes")?;
    let mesh = &mut doc.json["meshes"][m];
    let targets = mesh["primitives"][0]["targets"].as_array()?.clone();
    if targets.is_empty() {
        return None;
    }
    let t = rng.below(targets.len());
    match rng.below(5) {
        0 => {
            let a = targets[t]["POSITION"].as_u64()? as usize;
            doc.json["accessors"][a].as_object_mut()?.remove("min");
            Some(format!("mesh {m} target {t}: POSITION accessor {a} without min"))
        }
        1 => {
            let other = rng.below(doc.count("accessors"));
            doc.json["meshes"][m]["primitives"][0]["targets"][t]["POSITION"] = json!(other);
            Some(format!("mesh {m} target {t}: POSITION -> accessor {other}"))
        }
        2 => {
            mesh["weights"] = json!(vec![0.5; targets.len() + 1]);
            Some(format!("mesh {m}: one weight too many"))
        }
        3 => {
            mesh["primitives"][0]["targets"].as_array_mut()?.pop();
            let prims = mesh["primitives"].as_array()?.len();
            Some(format!("mesh {m}: primitive 0 loses a target ({prims} primitives)"))
        }
        _ => {
            let n = some_index(doc, rng, "nodes")?;
            doc.json["nodes"][n]["weights"] = json!([0.25, 0.5]);
            Some(format!("node {n}: two weights"))
        }
    }
}

/// Adds a textured material on mesh 0's first primitive whose image is `image`.
fn use_image(doc: &mut Doc, image: Value) -> usize {
    let i = doc.count("images");
    doc.list("images").push(image);
    let t = doc.count("textures");
    doc.list("textures").push(json!({ "source": i }));
    let m = doc.count("materials");
    doc.list("materials").push(json!({ "pbrMetallicRoughness": { "baseColorTexture": { "index": t } } }));
    if doc.json["meshes"][0]["primitives"][0].is_object() {
        doc.json["meshes"][0]["primitives"][0]["material"] = json!(m);
    }
    i
}

fn images(doc: &mut Doc, rng: &mut Rng, res: &mut Resources) -> Option<String> {
    let png = png_4x4();
    let what = match rng.below(8) {
        0 => {
            let i = use_image(doc, json!({ "uri": "missing.png" }));
            format!("image {i}: missing file")
        }
        1 => {
            res.push(("garbage.png".into(), b"\x89PNG\r\n\x1a\nnot really a png".to_vec()));
            let i = use_image(doc, json!({ "uri": "garbage.png" }));
            format!("image {i}: PNG signature, then garbage")
        }
        2 => {
            res.push(("cut.png".into(), png[..png.len() / 2].to_vec()));
            let i = use_image(doc, json!({ "uri": "cut.png" }));
            format!("image {i}: PNG cut in half")
        }
        3 => {
            let v = doc.push_view(&png, None);
            let mime = *rng.pick(&["image/jpeg", "image/gif", "image/ktx2", "text/plain"]);
            let i = use_image(doc, json!({ "bufferView": v, "mimeType": mime }));
            format!("image {i}: PNG declared {mime}")
        }
        4 => {
            let v = doc.push_view(&jpeg_4x4()[..20], None);
            let i = use_image(doc, json!({ "bufferView": v, "mimeType": "image/jpeg" }));
            format!("image {i}: JPEG cut after 20 bytes")
        }
        5 => {
            let uri = format!("data:image/jpeg;base64,{}", crate::gltf_gen::base64_encode(&png));
            let i = use_image(doc, json!({ "uri": uri }));
            format!("image {i}: PNG in a data URI that says JPEG")
        }
        6 => {
            res.push(("noise.bin".into(), (0..64u8).map(|b| b.wrapping_mul(37)).collect()));
            let i = use_image(doc, json!({ "uri": "noise.bin" }));
            format!("image {i}: not an image format")
        }
        _ => {
            let i = some_index(doc, rng, "images")?;
            doc.json["images"][i] = json!({ "uri": "gone.jpg" });
            format!("image {i}: replaced by a missing file")
        }
    };
    Some(what)
}

fn textures(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    match rng.below(4) {
        0 => {
            let t = some_index(doc, rng, "textures")?;
            doc.json["textures"][t]["source"] = json!(99);
            Some(format!("texture {t}: source 99"))
        }
        1 => {
            let m = some_index(doc, rng, "materials")?;
            let pbr = &mut doc.json["materials"][m]["pbrMetallicRoughness"];
            if !pbr["baseColorTexture"].is_object() {
                return None;
            }
            pbr["baseColorTexture"]["texCoord"] = json!(1);
            Some(format!("material {m}: base colour from TEXCOORD_1"))
        }
        2 => {
            let s = some_index(doc, rng, "samplers")?;
            let (k, v) = *rng.pick(&[("magFilter", 9984u64), ("minFilter", 1), ("wrapS", 33648), ("wrapT", 7)]);
            doc.json["samplers"][s][k] = json!(v);
            Some(format!("sampler {s}: {k} {v}"))
        }
        _ => {
            let m = some_index(doc, rng, "materials")?;
            let f = rng.pick(&[json!([1.5, 0.0, 0.0, 1.0]), json!([1, 1, 1]), json!([-0.5, 0, 0, 1])]).clone();
            doc.json["materials"][m]["pbrMetallicRoughness"]["baseColorFactor"] = f.clone();
            Some(format!("material {m}: baseColorFactor {f}"))
        }
    }
}

fn attributes(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let m = some_index(doc, rng, "meshes")?;
    let attrs = doc.json["meshes"][m]["primitives"][0]["attributes"].as_object_mut()?;
    let keys: Vec<String> = attrs.keys().cloned().collect();
    let k = keys.get(rng.below(keys.len()))?.clone();
    match rng.below(3) {
        0 => {
            let to =
                *rng.pick(&["FOO", "TEXCOORD_3", "JOINTS_1", "COLOR_0", "_CUSTOM", "TANGENT", "NORMAL", "position"]);
            let v = attrs.remove(&k)?;
            attrs.insert(to.into(), v);
            Some(format!("mesh {m}: attribute {k} renamed {to}"))
        }
        1 => {
            let n = doc.count("accessors");
            let a = rng.below(n);
            doc.json["meshes"][m]["primitives"][0]["attributes"][&k] = json!(a);
            Some(format!("mesh {m}: {k} -> accessor {a}"))
        }
        _ => {
            attrs.remove(&k);
            Some(format!("mesh {m}: {k} removed"))
        }
    }
}

fn primitive(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let m = some_index(doc, rng, "meshes")?;
    let p = &mut doc.json["meshes"][m]["primitives"][0];
    if !p.is_object() {
        return None;
    }
    if rng.chance(2) {
        let mode = rng.below(8);
        p["mode"] = json!(mode);
        Some(format!("mesh {m}: mode {mode}"))
    } else {
        let a = rng.below(doc.count("accessors"));
        doc.json["meshes"][m]["primitives"][0]["indices"] = json!(a);
        Some(format!("mesh {m}: indices -> accessor {a}"))
    }
}

fn hierarchy(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    let n = some_index(doc, rng, "nodes")?;
    let c = some_index(doc, rng, "nodes")?;
    match rng.below(3) {
        0 => {
            doc.json["nodes"][n]["children"] = json!([c]);
            Some(format!("node {n}: children [{c}]"))
        }
        1 => {
            let s = some_index(doc, rng, "scenes")?;
            doc.json["scenes"][s]["nodes"].as_array_mut()?.push(json!(c));
            Some(format!("scene {s}: node {c} added"))
        }
        _ => {
            let sk = doc.json["nodes"][n]["skin"].take();
            let text = format!("node {n}: skin removed (was {sk})");
            doc.json["nodes"][n].as_object_mut()?.remove("skin");
            doc.json["nodes"][c]["skin"] = if sk.is_null() { json!(0) } else { sk };
            Some(format!("{text}, node {c} gets it"))
        }
    }
}

fn buffer_uri(doc: &mut Doc, rng: &mut Rng, res: &mut Resources) -> Option<String> {
    let b = some_index(doc, rng, "buffers")?;
    let uri = match rng.below(5) {
        0 => "missing.bin".to_string(),
        1 => "data:text/plain;base64,AAAA".to_string(),
        2 => "data:application/octet-stream;base64,!!!!".to_string(),
        3 => {
            res.push(("short.bin".into(), vec![0; 8]));
            "short.bin".to_string()
        }
        _ => "has space.bin".to_string(),
    };
    doc.json["buffers"][b]["uri"] = json!(uri);
    Some(format!("buffer {b}: uri {uri}"))
}

fn asset(doc: &mut Doc, rng: &mut Rng, _: &mut Resources) -> Option<String> {
    match rng.below(4) {
        0 => {
            let v = *rng.pick(&["1.0", "2.1", "3.0", "2", "two"]);
            doc.json["asset"]["version"] = json!(v);
            Some(format!("asset version {v}"))
        }
        1 => {
            doc.json["asset"]["minVersion"] = json!("2.1");
            Some("asset minVersion 2.1".into())
        }
        2 => {
            doc.json["extensionsRequired"] = json!(["KHR_materials_unlit"]);
            Some("KHR_materials_unlit required, not used".into())
        }
        _ => {
            doc.json["nodes"][0]["extensions"] = json!({ "EXT_unknown": {} });
            Some("node 0: undeclared extension".into())
        }
    }
}
