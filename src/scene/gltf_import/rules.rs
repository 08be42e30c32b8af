//! The glTF-Validator's rules that the JSON alone decides and the `gltf` crate does not
//! check: references and dependencies, duplicates, value ranges, extensions, node transforms,
//! skin hierarchies, animation and POSITION bounds, image MIME types and URIs. Each fault the
//! validator counts as an error becomes a warning naming its JSON pointer (the file still
//! shows, as the validator's readers would show it); an index that cannot be one refuses the
//! file; a sampler enum the crate cannot read is dropped with a warning (the default applies).
//! One pass over the JSON, nothing over the binary data.

use std::collections::{HashMap, HashSet};

use serde_json::{Map, Value};

/// Property names whose values index a top-level array (checked for fitting a `u32`).
const INDEX_KEYS: &[&str] = &[
    "bufferView",
    "buffer",
    "material",
    "indices",
    "mesh",
    "skin",
    "camera",
    "source",
    "sampler",
    "index",
    "node",
    "input",
    "output",
    "inverseBindMatrices",
    "skeleton",
    "scene",
];

/// glTF sampler filters and wraps (OpenGL enums) the `gltf` crate reads.
const MAG_FILTERS: &[u64] = &[9728, 9729];
const MIN_FILTERS: &[u64] = &[9728, 9729, 9984, 9985, 9986, 9987];
const WRAPS: &[u64] = &[33071, 33648, 10497];

/// Checks `top`, repairing what the crate cannot read; faults go to `warnings`, refusals to
/// `errors`.
pub(super) fn check(top: &mut Map<String, Value>, warnings: &mut Vec<String>, errors: &mut Vec<String>) {
    check_indices_in(top, "", errors);
    repair_samplers(top, warnings);
    repair_enums(top, warnings);
    let top = &*top;
    check_extensions(top, warnings);
    check_dependencies(top, warnings);
    check_unique(top, warnings);
    check_ranges(top, warnings);
    check_numeric_arrays(top, warnings);
    let parents = parents(top);
    check_nodes(top, warnings);
    check_skins(top, &parents, warnings);
    check_skin_scenes(top, warnings);
    check_usage(top, warnings);
    check_views_of_uses(top, warnings);
    check_primitive_shapes(top, warnings);
    check_bounds_present(top, warnings);
    check_weights(top, warnings);
    check_images(top, warnings);
}

fn items<'a>(top: &'a Map<String, Value>, key: &str) -> &'a [Value] {
    top.get(key).and_then(Value::as_array).map_or(&[], Vec::as_slice)
}

fn index(v: Option<&Value>) -> Option<usize> {
    v.and_then(Value::as_u64).map(|i| i as usize)
}

/// An index past `u32::MAX` (the crate would wrap it onto another object) refuses the file.
fn check_indices_in(m: &Map<String, Value>, ptr: &str, errors: &mut Vec<String>) {
    // A number that is not a u32 (negative, fractional, too big); other types are the crate's.
    let too_big = |x: &Value| x.is_number() && x.as_u64().is_none_or(|i| i > u32::MAX as u64);
    for (k, x) in m {
        if k == "extras" || k == "extensions" {
            continue;
        }
        let here = format!("{ptr}/{k}");
        let index_list = matches!(k.as_str(), "children" | "nodes" | "joints");
        let scalar = !x.is_array() && !x.is_object();
        if INDEX_KEYS.contains(&k.as_str())
            && (too_big(x) || (!x.is_number() && scalar) || (ptr.is_empty() && !x.is_number()))
        {
            errors.push(format!("{here}: {x} is not a valid index"));
        } else if index_list && let Some(a) = x.as_array() {
            if let Some((i, e)) = a.iter().enumerate().find(|(_, e)| too_big(e)) {
                errors.push(format!("{here}/{i}: {e} is not a valid index"));
            }
            check_indices(x, &here, errors);
        } else if k == "attributes" || k == "targets" {
            // Attribute maps: every value is an accessor index.
            check_index_map(x, &here, errors);
        } else {
            check_indices(x, &here, errors);
        }
    }
}

/// `attributes` (an object of indices) or `targets` (an array of such objects).
fn check_index_map(v: &Value, ptr: &str, errors: &mut Vec<String>) {
    let too_big = |x: &Value| x.is_number() && x.as_u64().is_none_or(|i| i > u32::MAX as u64);
    match v {
        Value::Object(m) => {
            if let Some((k, x)) = m.iter().find(|(_, x)| too_big(x)) {
                errors.push(format!("{ptr}/{k}: {x} is not a valid index"));
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                check_index_map(x, &format!("{ptr}/{i}"), errors);
            }
        }
        _ => {}
    }
}

fn check_indices(v: &Value, ptr: &str, errors: &mut Vec<String>) {
    match v {
        Value::Object(m) => check_indices_in(m, ptr, errors),
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                check_indices(x, &format!("{ptr}/{i}"), errors);
            }
        }
        _ => {}
    }
}

/// Sampler filters and wraps outside glTF's lists: dropped, so the default applies.
fn repair_samplers(top: &mut Map<String, Value>, warnings: &mut Vec<String>) {
    let Some(Value::Array(samplers)) = top.get_mut("samplers") else { return };
    for (i, s) in samplers.iter_mut().enumerate() {
        let Some(s) = s.as_object_mut() else { continue };
        for (key, allowed) in
            [("magFilter", MAG_FILTERS), ("minFilter", MIN_FILTERS), ("wrapS", WRAPS), ("wrapT", WRAPS)]
        {
            if let Some(v) = s.get(key)
                && !v.as_u64().is_some_and(|x| allowed.contains(&x))
            {
                warnings.push(format!("/samplers/{i}/{key}: {v} is not one of {allowed:?}; the default is used"));
                s.remove(key);
            }
        }
    }
}

/// Enums the crate cannot read, repaired the way a reader falls back: an unknown channel
/// path leaves the channel without a target (skipped), an unknown interpolation is LINEAR
/// (the default), an unknown buffer view target is dropped, an accessor component type or
/// type that is not even a number or string is marked unknown (the accessor is unreadable).
fn repair_enums(top: &mut Map<String, Value>, warnings: &mut Vec<String>) {
    let empty = &mut Vec::new();
    let anims = top.get_mut("animations").and_then(Value::as_array_mut).unwrap_or(empty);
    for (a, anim) in anims.iter_mut().enumerate() {
        for (c, ch) in anim.get_mut("channels").and_then(Value::as_array_mut).into_iter().flatten().enumerate() {
            let Some(t) = ch.get_mut("target").and_then(Value::as_object_mut) else { continue };
            let path = t.get("path").cloned().unwrap_or(Value::Null);
            if !matches!(path.as_str(), Some("translation" | "rotation" | "scale" | "weights")) {
                warnings.push(format!(
                    "/animations/{a}/channels/{c}/target/path: {path} is not an animated property; channel skipped"
                ));
                t.insert("path".into(), Value::from("translation"));
                t.remove("node");
            }
        }
        for (s, smp) in anim.get_mut("samplers").and_then(Value::as_array_mut).into_iter().flatten().enumerate() {
            let Some(smp) = smp.as_object_mut() else { continue };
            if let Some(i) = smp.get("interpolation")
                && !matches!(i.as_str(), Some("LINEAR" | "STEP" | "CUBICSPLINE"))
            {
                warnings.push(format!(
                    "/animations/{a}/samplers/{s}/interpolation: {i} is not an interpolation; LINEAR used"
                ));
                smp.insert("interpolation".into(), Value::from("LINEAR"));
            }
        }
    }
    if let Some(Value::Array(views)) = top.get_mut("bufferViews") {
        for (v, view) in views.iter_mut().enumerate() {
            let Some(view) = view.as_object_mut() else { continue };
            if let Some(t) = view.get("target")
                && !t.as_u64().is_some_and(|t| t == 34962 || t == 34963)
            {
                warnings.push(format!("/bufferViews/{v}/target: {t} is not a buffer view target; ignored"));
                view.remove("target");
            }
        }
    }
    if let Some(Value::Array(accs)) = top.get_mut("accessors") {
        for (i, acc) in accs.iter_mut().enumerate().filter_map(|(i, a)| Some((i, a.as_object_mut()?))) {
            let sparse_type = acc.get("sparse").and_then(|s| s.get("indices")).and_then(|x| x.get("componentType"));
            if let Some(t) = sparse_type
                && !t.as_u64().is_some_and(|t| matches!(t, 5121 | 5123 | 5125))
            {
                warnings.push(format!(
                    "/accessors/{i}/sparse/indices/componentType: {t} is not an index type; the sparse values are ignored"
                ));
                acc.remove("sparse");
            }
            if acc.get("componentType").is_some_and(|t| t.as_u64().is_none_or(|t| t > u32::MAX as u64)) {
                acc.insert("componentType".into(), Value::from(0));
            }
            if acc.get("type").is_some_and(|t| !t.is_string()) {
                acc.insert("type".into(), Value::from("not a type"));
            }
        }
    }
}

/// Every `extensions` key is declared in `extensionsUsed`; every required one is used.
fn check_extensions(top: &Map<String, Value>, warnings: &mut Vec<String>) {
    let names =
        |key: &str| -> Vec<String> { items(top, key).iter().filter_map(Value::as_str).map(str::to_string).collect() };
    let used = names("extensionsUsed");
    for (i, r) in names("extensionsRequired").iter().enumerate() {
        if !used.contains(r) {
            warnings.push(format!("/extensionsRequired/{i}: {r} is required but not in extensionsUsed"));
        }
    }
    fn walk_map(m: &Map<String, Value>, ptr: &str, used: &[String], warnings: &mut Vec<String>) {
        for (k, x) in m {
            if k == "extras" {
                continue;
            }
            let here = format!("{ptr}/{k}");
            if x.is_null() {
                warnings.push(format!("{here}: null is not a valid value; ignored"));
            }
            if k == "extensions"
                && let Some(exts) = x.as_object()
            {
                for name in exts.keys().filter(|n| !used.contains(n)) {
                    warnings.push(format!("{here}/{name}: extension not declared in extensionsUsed"));
                }
            }
            walk(x, &here, used, warnings);
        }
    }
    fn walk(v: &Value, ptr: &str, used: &[String], warnings: &mut Vec<String>) {
        match v {
            Value::Object(m) => walk_map(m, ptr, used, warnings),
            Value::Array(a) => {
                for (i, x) in a.iter().enumerate() {
                    walk(x, &format!("{ptr}/{i}"), used, warnings);
                }
            }
            _ => {}
        }
    }
    walk_map(top, "", &used, warnings);
}

/// Properties that need another one: a node's `skin` its `mesh`, an accessor's `byteOffset`
/// its `bufferView`, `extensionsRequired` an `extensionsUsed`.
fn check_dependencies(top: &Map<String, Value>, warnings: &mut Vec<String>) {
    for (i, n) in items(top, "nodes").iter().enumerate() {
        if n.get("skin").is_some() && n.get("mesh").is_none() {
            warnings.push(format!("/nodes/{i}/skin: a skin without a mesh; ignored"));
        }
    }
    for (i, a) in items(top, "accessors").iter().enumerate() {
        if a.get("byteOffset").is_some() && a.get("bufferView").is_none() {
            warnings.push(format!("/accessors/{i}/byteOffset: set without a bufferView"));
        }
    }
    for (i, img) in items(top, "images").iter().enumerate() {
        if img.get("bufferView").is_some() && img.get("mimeType").is_none() {
            warnings.push(format!("/images/{i}/bufferView: set without a mimeType"));
        }
    }
    if top.contains_key("extensionsRequired") && !top.contains_key("extensionsUsed") {
        warnings.push("/extensionsRequired: set without extensionsUsed".into());
    }
}

/// Arrays whose elements must differ.
fn check_unique(top: &Map<String, Value>, warnings: &mut Vec<String>) {
    let mut lists: Vec<(String, &Value)> = Vec::new();
    for key in ["extensionsUsed", "extensionsRequired"] {
        if let Some(v) = top.get(key) {
            lists.push((format!("/{key}"), v));
        }
    }
    for (coll, key) in [("scenes", "nodes"), ("nodes", "children"), ("skins", "joints")] {
        for (i, o) in items(top, coll).iter().enumerate() {
            if let Some(v) = o.get(key) {
                lists.push((format!("/{coll}/{i}/{key}"), v));
            }
        }
    }
    for (ptr, v) in lists {
        let Some(a) = v.as_array() else { continue };
        let mut seen = HashSet::new();
        if let Some(k) = a.iter().position(|e| !seen.insert(e.to_string())) {
            warnings.push(format!("{ptr}/{k}: {} is listed twice", a[k]));
        }
    }
}

/// A number at `v`, checked against `ok`; the warning names `ptr`.
fn range(v: Option<&Value>, ptr: &str, what: &str, ok: impl Fn(f64) -> bool, warnings: &mut Vec<String>) {
    if let Some(x) = v.and_then(Value::as_f64)
        && !ok(x)
    {
        warnings.push(format!("{ptr}: {x} is out of range ({what})"));
    }
}

/// The schema's minimums and maximums.
fn check_ranges(top: &Map<String, Value>, w: &mut Vec<String>) {
    let unit = |x: f64| (0.0..=1.0).contains(&x);
    for (i, m) in items(top, "materials").iter().enumerate() {
        let p = format!("/materials/{i}");
        let pbr = m.get("pbrMetallicRoughness");
        for (k, key) in [("pbrMetallicRoughness", "baseColorFactor"), ("", "emissiveFactor")] {
            let arr = if k.is_empty() { m.get(key) } else { pbr.and_then(|x| x.get(key)) };
            for (c, x) in arr.and_then(Value::as_array).into_iter().flatten().enumerate() {
                let at = if k.is_empty() { format!("{p}/{key}/{c}") } else { format!("{p}/{k}/{key}/{c}") };
                range(Some(x), &at, "0..1", unit, w);
            }
        }
        for key in ["metallicFactor", "roughnessFactor"] {
            range(pbr.and_then(|x| x.get(key)), &format!("{p}/pbrMetallicRoughness/{key}"), "0..1", unit, w);
        }
        range(m.get("alphaCutoff"), &format!("{p}/alphaCutoff"), "at least 0", |x| x >= 0.0, w);
        let strength = m.get("occlusionTexture").and_then(|o| o.get("strength"));
        range(strength, &format!("{p}/occlusionTexture/strength"), "0..1", unit, w);
    }
    for (i, a) in items(top, "accessors").iter().enumerate() {
        range(a.get("count"), &format!("/accessors/{i}/count"), "at least 1", |x| x >= 1.0, w);
        let sparse = a.get("sparse").and_then(|s| s.get("count"));
        range(sparse, &format!("/accessors/{i}/sparse/count"), "at least 1", |x| x >= 1.0, w);
    }
    for (i, b) in items(top, "buffers").iter().enumerate() {
        range(b.get("byteLength"), &format!("/buffers/{i}/byteLength"), "at least 1", |x| x >= 1.0, w);
    }
    for (i, c) in items(top, "cameras").iter().enumerate() {
        if let Some(p) = c.get("perspective") {
            let at = format!("/cameras/{i}/perspective");
            range(p.get("yfov"), &format!("{at}/yfov"), "more than 0", |x| x > 0.0, w);
            range(p.get("aspectRatio"), &format!("{at}/aspectRatio"), "more than 0", |x| x > 0.0, w);
            range(p.get("zfar"), &format!("{at}/zfar"), "more than 0", |x| x > 0.0, w);
        }
        if let Some(o) = c.get("orthographic") {
            let at = format!("/cameras/{i}/orthographic");
            range(o.get("znear"), &format!("{at}/znear"), "at least 0", |x| x >= 0.0, w);
            range(o.get("zfar"), &format!("{at}/zfar"), "more than 0", |x| x > 0.0, w);
            for key in ["xmag", "ymag"] {
                range(o.get(key), &format!("{at}/{key}"), "not 0", |x| x != 0.0, w);
            }
        }
    }
}

/// Arrays of numbers hold numbers only (the crate keeps min/max as raw JSON).
fn check_numeric_arrays(top: &Map<String, Value>, w: &mut Vec<String>) {
    let mut check = |v: Option<&Value>, ptr: String| {
        if let Some(a) = v.and_then(Value::as_array)
            && let Some(k) = a.iter().position(|x| !x.is_number())
        {
            w.push(format!("{ptr}/{k}: {} is not a number", a[k]));
        }
    };
    for (i, a) in items(top, "accessors").iter().enumerate() {
        check(a.get("min"), format!("/accessors/{i}/min"));
        check(a.get("max"), format!("/accessors/{i}/max"));
    }
    for (i, m) in items(top, "meshes").iter().enumerate() {
        check(m.get("weights"), format!("/meshes/{i}/weights"));
    }
    for (i, n) in items(top, "nodes").iter().enumerate() {
        check(n.get("weights"), format!("/nodes/{i}/weights"));
    }
    for (i, a) in items(top, "accessors").iter().enumerate() {
        for key in ["min", "max"] {
            if a.get(key).is_some_and(|v| !v.is_array() && !v.is_null()) {
                w.push(format!("/accessors/{i}/{key}: must be an array of numbers; ignored"));
            }
        }
    }
}

/// Each node's parent (the first one found; a second is the crate's and the hierarchy's
/// check).
fn parents(top: &Map<String, Value>) -> HashMap<usize, usize> {
    let mut out = HashMap::new();
    for (i, n) in items(top, "nodes").iter().enumerate() {
        for c in n.get("children").and_then(Value::as_array).into_iter().flatten().filter_map(|c| index(Some(c))) {
            out.entry(c).or_insert(i);
        }
    }
    out
}

/// The node and its ancestors, nearest first (stops at a loop).
fn ancestry(n: usize, parents: &HashMap<usize, usize>) -> Vec<usize> {
    let mut out = vec![n];
    let mut seen = HashSet::from([n]);
    let mut at = n;
    while let Some(&p) = parents.get(&at) {
        if !seen.insert(p) {
            break;
        }
        out.push(p);
        at = p;
    }
    out
}

/// glTF 2.0 §3.5.2: a matrix alone, decomposable into translation, rotation and scale; no
/// animation of a node given by a matrix.
fn check_nodes(top: &Map<String, Value>, w: &mut Vec<String>) {
    let mut with_matrix = HashSet::new();
    for (i, n) in items(top, "nodes").iter().enumerate() {
        let Some(m) = n.get("matrix").and_then(Value::as_array) else { continue };
        with_matrix.insert(i);
        if ["translation", "rotation", "scale"].iter().any(|k| n.get(*k).is_some()) {
            w.push(format!("/nodes/{i}/matrix: set together with translation, rotation or scale (the matrix is used)"));
        }
        let v: Vec<f32> = m.iter().filter_map(Value::as_f64).map(|x| x as f32).collect();
        if v.len() == 16 && !is_trs(&v) {
            w.push(format!("/nodes/{i}/matrix: not decomposable into translation, rotation and scale"));
        }
    }
    for (a, anim) in items(top, "animations").iter().enumerate() {
        for (c, ch) in anim.get("channels").and_then(Value::as_array).into_iter().flatten().enumerate() {
            let node = index(ch.get("target").and_then(|t| t.get("node")));
            let path = ch.get("target").and_then(|t| t.get("path")).and_then(Value::as_str);
            if node.is_some_and(|n| with_matrix.contains(&n)) && path != Some("weights") {
                w.push(format!(
                    "/animations/{a}/channels/{c}/target: animates node {} which has a matrix (the animation wins)",
                    node.unwrap_or(0)
                ));
            }
        }
    }
}

/// A column-major 4×4 matrix that is T·R·S: last row (0, 0, 0, 1), invertible, and its
/// decomposition multiplies back to it.
fn is_trs(m: &[f32]) -> bool {
    let mat = glam::Mat4::from_cols_slice(m);
    if mat.row(3) != glam::Vec4::W || !mat.is_finite() || !super::checks::is_invertible(&glam::Mat3::from_mat4(mat)) {
        return false;
    }
    let (s, r, t) = mat.to_scale_rotation_translation();
    let back = glam::Mat4::from_scale_rotation_translation(s, r, t);
    let scale = mat.to_cols_array().iter().fold(1.0f32, |a, x| a.max(x.abs()));
    back.to_cols_array().iter().zip(mat.to_cols_array()).all(|(a, b)| (a - b).abs() <= 1e-4 * scale)
}

/// A skin's joints share a root; its `skeleton` is an ancestor (or one) of every joint; a
/// node drawn with the skin is in a scene with its joints; a skinned node's mesh has joints.
fn check_skins(top: &Map<String, Value>, parents: &HashMap<usize, usize>, w: &mut Vec<String>) {
    let nodes = items(top, "nodes").len();
    for (s, skin) in items(top, "skins").iter().enumerate() {
        let joints: Vec<usize> = skin
            .get("joints")
            .and_then(Value::as_array)
            .into_iter()
            .flatten()
            .filter_map(|j| index(Some(j)))
            .filter(|&j| j < nodes)
            .collect();
        let lines: Vec<Vec<usize>> = joints.iter().map(|&j| ancestry(j, parents)).collect();
        let roots: HashSet<usize> = lines.iter().filter_map(|l| l.last().copied()).collect();
        if roots.len() > 1 {
            w.push(format!("/skins/{s}/joints: the joints have no common root (roots {:?})", sorted(&roots)));
        }
        if let Some(sk) = index(skin.get("skeleton"))
            && sk < nodes
            && let Some(k) = lines.iter().position(|l| !l.contains(&sk))
        {
            w.push(format!("/skins/{s}/skeleton: node {sk} is not an ancestor of joint node {}", joints[k]));
        }
    }
    let meshes = items(top, "meshes");
    for (n, node) in items(top, "nodes").iter().enumerate() {
        let (Some(_), Some(m)) = (index(node.get("skin")), index(node.get("mesh"))) else { continue };
        let skinned = meshes
            .get(m)
            .and_then(|m| m.get("primitives"))
            .and_then(Value::as_array)
            .is_some_and(|p| p.iter().any(|p| p.get("attributes").and_then(|a| a.get("JOINTS_0")).is_some()));
        if meshes.get(m).is_some() && !skinned {
            w.push(format!("/nodes/{n}/skin: mesh {m} has no JOINTS_0 to skin with"));
        }
    }
}

/// A node drawn with a skin is in a scene that holds the skin's joints.
fn check_skin_scenes(top: &Map<String, Value>, w: &mut Vec<String>) {
    let nodes = items(top, "nodes");
    let skins = items(top, "skins");
    for scene in items(top, "scenes") {
        let mut inside = HashSet::new();
        let mut stack: Vec<usize> =
            scene.get("nodes").and_then(Value::as_array).into_iter().flatten().filter_map(|n| index(Some(n))).collect();
        while let Some(n) = stack.pop() {
            if n < nodes.len() && inside.insert(n) {
                stack.extend(
                    nodes[n]
                        .get("children")
                        .and_then(Value::as_array)
                        .into_iter()
                        .flatten()
                        .filter_map(|c| index(Some(c))),
                );
            }
        }
        let mut drawn: Vec<usize> = inside.iter().copied().collect();
        drawn.sort_unstable();
        for n in drawn {
            let Some(skin) = index(nodes[n].get("skin")).and_then(|s| skins.get(s)) else { continue };
            let joints =
                skin.get("joints").and_then(Value::as_array).into_iter().flatten().filter_map(|j| index(Some(j)));
            if let Some(j) = joints.filter(|j| *j < nodes.len()).find(|j| !inside.contains(j)) {
                w.push(format!("/nodes/{n}: its skin's joint node {j} is not in the scene that draws it"));
            }
        }
    }
}

/// An accessor serves one kind of use: vertex data, indices, inverse bind matrices, key
/// times or keyed values.
fn check_usage(top: &Map<String, Value>, w: &mut Vec<String>) {
    let mut uses: Vec<(Option<usize>, &str, String)> = Vec::new();
    for (m, mesh) in items(top, "meshes").iter().enumerate() {
        for (p, prim) in mesh.get("primitives").and_then(Value::as_array).into_iter().flatten().enumerate() {
            let here = format!("/meshes/{m}/primitives/{p}");
            for (k, a) in prim.get("attributes").and_then(Value::as_object).into_iter().flatten() {
                uses.push((index(Some(a)), "vertex data", format!("{here}/attributes/{k}")));
            }
            for (t, target) in prim.get("targets").and_then(Value::as_array).into_iter().flatten().enumerate() {
                for (k, a) in target.as_object().into_iter().flatten() {
                    uses.push((index(Some(a)), "vertex data", format!("{here}/targets/{t}/{k}")));
                }
            }
            uses.push((index(prim.get("indices")), "indices", format!("{here}/indices")));
        }
    }
    for (s, skin) in items(top, "skins").iter().enumerate() {
        uses.push((
            index(skin.get("inverseBindMatrices")),
            "inverse bind matrices",
            format!("/skins/{s}/inverseBindMatrices"),
        ));
    }
    for (a, anim) in items(top, "animations").iter().enumerate() {
        for (s, smp) in anim.get("samplers").and_then(Value::as_array).into_iter().flatten().enumerate() {
            uses.push((index(smp.get("input")), "key times", format!("/animations/{a}/samplers/{s}/input")));
            uses.push((index(smp.get("output")), "keyed values", format!("/animations/{a}/samplers/{s}/output")));
        }
    }
    let mut first: HashMap<usize, &str> = HashMap::new();
    for (acc, kind, ptr) in &uses {
        let Some(acc) = acc else { continue };
        let was = *first.entry(*acc).or_insert(kind);
        if was != *kind {
            w.push(format!("{ptr}: accessor {acc} is used as {kind} here but as {was} elsewhere"));
        }
    }
}

/// Buffer views by use: no byteStride for inverse bind matrices and sparse data, a target
/// that matches the use (vertex data or indices).
fn check_views_of_uses(top: &Map<String, Value>, w: &mut Vec<String>) {
    let accessors = items(top, "accessors");
    let views = items(top, "bufferViews");
    let view_of = |a: Option<usize>| index(a.and_then(|a| accessors.get(a)).and_then(|a| a.get("bufferView")));
    let stride = |v: Option<usize>| v.and_then(|v| views.get(v)).is_some_and(|v| v.get("byteStride").is_some());
    let target = |v: Option<usize>| v.and_then(|v| views.get(v)).and_then(|v| v.get("target")).and_then(Value::as_u64);
    for (s, skin) in items(top, "skins").iter().enumerate() {
        if stride(view_of(index(skin.get("inverseBindMatrices")))) {
            w.push(format!("/skins/{s}/inverseBindMatrices: its buffer view has a byteStride (not allowed)"));
        }
    }
    for (i, a) in accessors.iter().enumerate() {
        for part in ["indices", "values"] {
            let v = index(a.get("sparse").and_then(|s| s.get(part)).and_then(|p| p.get("bufferView")));
            if stride(v) {
                w.push(format!(
                    "/accessors/{i}/sparse/{part}/bufferView: a sparse {part} buffer view has a byteStride"
                ));
            }
        }
    }
    // Data that is neither vertices nor indices lives in views without a target.
    let mut other: Vec<(Option<usize>, String)> = Vec::new();
    for (s, skin) in items(top, "skins").iter().enumerate() {
        other.push((view_of(index(skin.get("inverseBindMatrices"))), format!("/skins/{s}/inverseBindMatrices")));
    }
    for (a, anim) in items(top, "animations").iter().enumerate() {
        for (s, smp) in anim.get("samplers").and_then(Value::as_array).into_iter().flatten().enumerate() {
            for key in ["input", "output"] {
                other.push((view_of(index(smp.get(key))), format!("/animations/{a}/samplers/{s}/{key}")));
            }
        }
    }
    for (i, a) in accessors.iter().enumerate() {
        for part in ["indices", "values"] {
            let v = index(a.get("sparse").and_then(|s| s.get(part)).and_then(|p| p.get("bufferView")));
            other.push((v, format!("/accessors/{i}/sparse/{part}/bufferView")));
        }
    }
    let image_views: HashMap<usize, usize> = items(top, "images")
        .iter()
        .enumerate()
        .filter_map(|(i, img)| Some((index(img.get("bufferView"))?, i)))
        .collect();
    for (i, img) in items(top, "images").iter().enumerate() {
        other.push((index(img.get("bufferView")), format!("/images/{i}/bufferView")));
    }
    for (m, mesh) in items(top, "meshes").iter().enumerate() {
        for (p, prim) in mesh.get("primitives").and_then(Value::as_array).into_iter().flatten().enumerate() {
            let here = format!("/meshes/{m}/primitives/{p}");
            for (k, a) in prim.get("attributes").and_then(Value::as_object).into_iter().flatten() {
                other.push((view_of(index(Some(a))), format!("{here}/attributes/{k}")));
            }
            other.push((view_of(index(prim.get("indices"))), format!("{here}/indices")));
        }
    }
    for (v, ptr) in other {
        // An image's bytes are no accessor's data.
        if let Some(img) = v.and_then(|v| image_views.get(&v))
            && !ptr.starts_with("/images/")
        {
            w.push(format!("{ptr}: its buffer view {} holds image {img}, not accessor data", v.unwrap_or(0)));
        }
        let vertex_or_index = ptr.contains("/attributes/") || ptr.ends_with("/indices");
        if let Some(t) = target(v).filter(|_| !vertex_or_index) {
            w.push(format!(
                "{ptr}: its buffer view {} has target {t}, which is for vertex or index data",
                v.unwrap_or(0)
            ));
        }
    }
    for (m, mesh) in items(top, "meshes").iter().enumerate() {
        for (p, prim) in mesh.get("primitives").and_then(Value::as_array).into_iter().flatten().enumerate() {
            let here = format!("/meshes/{m}/primitives/{p}");
            for (k, a) in prim.get("attributes").and_then(Value::as_object).into_iter().flatten() {
                if target(view_of(index(Some(a)))) == Some(34963) {
                    w.push(format!("{here}/attributes/{k}: its buffer view is marked as index data (target 34963)"));
                }
            }
            if target(view_of(index(prim.get("indices")))) == Some(34962) {
                w.push(format!("{here}/indices: its buffer view is marked as vertex data (target 34962)"));
            }
        }
    }
}

/// Attribute sets numbered from 0 without gaps (TEXCOORD_0, TEXCOORD_1, …); no empty morph
/// target or attribute map.
fn check_primitive_shapes(top: &Map<String, Value>, w: &mut Vec<String>) {
    for (m, mesh) in items(top, "meshes").iter().enumerate() {
        for (p, prim) in mesh.get("primitives").and_then(Value::as_array).into_iter().flatten().enumerate() {
            let here = format!("/meshes/{m}/primitives/{p}");
            if let Some(attrs) = prim.get("attributes").and_then(Value::as_object) {
                for family in ["TEXCOORD", "COLOR", "JOINTS", "WEIGHTS"] {
                    let mut sets: Vec<u64> =
                        attrs.keys().filter_map(|k| k.strip_prefix(family)?.strip_prefix('_')?.parse().ok()).collect();
                    sets.sort_unstable();
                    if sets.iter().enumerate().any(|(i, s)| *s != i as u64) {
                        w.push(format!("{here}/attributes: {family} sets {sets:?} do not run 0, 1, 2, …"));
                    }
                }
                if attrs.is_empty() {
                    w.push(format!("{here}/attributes: empty"));
                }
            }
            for (t, target) in prim.get("targets").and_then(Value::as_array).into_iter().flatten().enumerate() {
                if target.as_object().is_some_and(Map::is_empty) {
                    w.push(format!("{here}/targets/{t}: an empty morph target"));
                }
            }
        }
    }
}

fn sorted(s: &HashSet<usize>) -> Vec<usize> {
    let mut v: Vec<usize> = s.iter().copied().collect();
    v.sort();
    v
}

/// POSITION accessors (of primitives and morph targets) and animation inputs declare min
/// and max.
fn check_bounds_present(top: &Map<String, Value>, w: &mut Vec<String>) {
    let accessors = items(top, "accessors");
    let bounded = |a: Option<usize>| {
        a.and_then(|a| accessors.get(a)).is_none_or(|a| a.get("min").is_some() && a.get("max").is_some())
    };
    for (m, mesh) in items(top, "meshes").iter().enumerate() {
        for (p, prim) in mesh.get("primitives").and_then(Value::as_array).into_iter().flatten().enumerate() {
            let here = format!("/meshes/{m}/primitives/{p}");
            if !bounded(index(prim.get("attributes").and_then(|a| a.get("POSITION")))) {
                w.push(format!("{here}/attributes/POSITION: the accessor has no min and max"));
            }
            for (t, target) in prim.get("targets").and_then(Value::as_array).into_iter().flatten().enumerate() {
                if !bounded(index(target.get("POSITION"))) {
                    w.push(format!("{here}/targets/{t}/POSITION: the accessor has no min and max"));
                }
            }
        }
    }
    for (a, anim) in items(top, "animations").iter().enumerate() {
        for (s, smp) in anim.get("samplers").and_then(Value::as_array).into_iter().flatten().enumerate() {
            if !bounded(index(smp.get("input"))) {
                w.push(format!("/animations/{a}/samplers/{s}/input: the key times accessor has no min and max"));
            }
        }
    }
}

/// A node's morph weights match its mesh's target count.
fn check_weights(top: &Map<String, Value>, w: &mut Vec<String>) {
    let meshes = items(top, "meshes");
    for (n, node) in items(top, "nodes").iter().enumerate() {
        let (Some(weights), Some(mesh)) =
            (node.get("weights").and_then(Value::as_array), index(node.get("mesh")).and_then(|m| meshes.get(m)))
        else {
            continue;
        };
        let targets = mesh
            .get("primitives")
            .and_then(|p| p.get(0))
            .and_then(|p| p.get("targets"))
            .and_then(Value::as_array)
            .map_or(0, Vec::len);
        if weights.len() != targets {
            w.push(format!("/nodes/{n}/weights: {} weights for {targets} morph targets", weights.len()));
        }
    }
}

/// Image MIME types are PNG or JPEG (textures cannot use others without an extension), an
/// image's buffer view has no stride, URIs parse.
fn check_images(top: &Map<String, Value>, w: &mut Vec<String>) {
    let images = items(top, "images");
    let views = items(top, "bufferViews");
    for (i, img) in images.iter().enumerate() {
        if let Some(v) = index(img.get("bufferView")).and_then(|v| views.get(v))
            && v.get("byteStride").is_some()
        {
            w.push(format!("/images/{i}/bufferView: an image's buffer view must not have a byteStride"));
        }
    }
    for (t, tex) in items(top, "textures").iter().enumerate() {
        let Some(img) = index(tex.get("source")).and_then(|s| images.get(s)) else { continue };
        if let Some(mime) = img.get("mimeType").and_then(Value::as_str)
            && !matches!(mime, "image/png" | "image/jpeg")
        {
            w.push(format!("/textures/{t}/source: image MIME type {mime:?} is neither image/png nor image/jpeg"));
        }
    }
    for key in ["buffers", "images"] {
        for (i, o) in items(top, key).iter().enumerate() {
            if let Some(uri) = o.get("uri").and_then(Value::as_str)
                && !is_uri(uri)
            {
                w.push(format!("/{key}/{i}/uri: {:?} is not a valid URI", truncate(uri)));
            }
        }
    }
}

fn truncate(s: &str) -> String {
    s.chars().take(60).collect()
}

/// RFC 3986 characters only, `%` followed by two hex digits.
fn is_uri(uri: &str) -> bool {
    let b = uri.as_bytes();
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'%' => {
                if !(b.get(i + 1).is_some_and(u8::is_ascii_hexdigit) && b.get(i + 2).is_some_and(u8::is_ascii_hexdigit))
                {
                    return false;
                }
                i += 3;
                continue;
            }
            b' ' | b'"' | b'<' | b'>' | b'\\' | b'^' | b'`' | b'{' | b'|' | b'}' => return false,
            c if c < 0x20 || c == 0x7f => return false,
            _ => {}
        }
        i += 1;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trs_matrices_are_told_from_others() {
        let trs = glam::Mat4::from_scale_rotation_translation(
            glam::Vec3::new(1.0, 2.0, 3.0),
            glam::Quat::from_rotation_y(0.7),
            glam::Vec3::new(4.0, 5.0, 6.0),
        );
        assert!(is_trs(&trs.to_cols_array()));
        let mut shear = glam::Mat4::IDENTITY.to_cols_array();
        shear[4] = 0.7;
        assert!(!is_trs(&shear));
        let mut singular = glam::Mat4::IDENTITY.to_cols_array();
        singular[5] = 0.0;
        assert!(!is_trs(&singular));
        let mut projective = glam::Mat4::IDENTITY.to_cols_array();
        projective[3] = 0.5;
        assert!(!is_trs(&projective));
    }

    #[test]
    fn uris_with_spaces_or_bad_escapes_are_not_uris() {
        assert!(is_uri("a%20b.bin") && is_uri("data:application/octet-stream;base64,AAAA"));
        assert!(!is_uri("a b.bin") && !is_uri("a%2.bin") && !is_uri("a%zz"));
    }
}
