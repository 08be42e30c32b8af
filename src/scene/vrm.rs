//! The VRM 1.0 extensions as plain data: `VRMC_springBone` 1.0 (spring chains, colliders,
//! collider groups, center space) and `VRMC_vrm` 1.0 (the humanoid bone map, expressions,
//! first-person and look-at kept as data).
//!
//! [`read`] takes the file's raw JSON (the `gltf` crate does not know these extensions) and
//! never refuses the file: a broken or unknown part is left out with a warning that names its
//! JSON pointer. The spring job (`crate::spring`, above this layer) checks the ranges the spec
//! gives (stiffness ≥ 0, drag 0…1, …) and simulates.

use glam::Vec3;
use serde_json::Value;

/// The `VRMC_springBone` extension's name.
pub const SPRING_BONE: &str = "VRMC_springBone";
/// The `VRMC_vrm` extension's name.
pub const VRM: &str = "VRMC_vrm";
/// The VRM 0.x extension's name (read by `scene::vrm0`).
pub const VRM0: &str = "VRM";

/// One spring joint (`springs[i].joints[j]`); its settings drive the pair it heads
/// (this joint → the next one). The last joint of a chain is only a tail.
#[derive(Clone, Debug, PartialEq)]
pub struct SpringJoint {
    pub node: usize,
    /// The tail sphere's radius for collisions (meters, ≥ 0; default 0).
    pub hit_radius: f32,
    /// The pull back toward the rest direction (≥ 0; default 1).
    pub stiffness: f32,
    /// Gravity's strength (≥ 0; default 0).
    pub gravity_power: f32,
    /// Gravity's direction in world space, used as given (default −Y).
    pub gravity_dir: Vec3,
    /// Velocity lost per step, 0…1 (default 0.5).
    pub drag_force: f32,
}

impl SpringJoint {
    /// A joint on `node` with the spec's defaults.
    pub fn new(node: usize) -> Self {
        Self { node, hit_radius: 0.0, stiffness: 1.0, gravity_power: 0.0, gravity_dir: Vec3::NEG_Y, drag_force: 0.5 }
    }
}

/// One spring chain (`springs[i]`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Spring {
    pub name: String,
    /// Root to tip; each joint an ancestor of the next.
    pub joints: Vec<SpringJoint>,
    /// Indices into [`SpringBones::collider_groups`].
    pub collider_groups: Vec<usize>,
    /// The node whose space the inertia is evaluated in (None: world space).
    pub center: Option<usize>,
}

/// A collider's shape in its node's local space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ColliderShape {
    Sphere {
        offset: Vec3,
        radius: f32,
    },
    /// From `offset` to `tail`, with half-spheres at both ends.
    Capsule {
        offset: Vec3,
        tail: Vec3,
        radius: f32,
    },
}

/// A collider (`colliders[i]`): a shape on a node.
#[derive(Clone, Debug, PartialEq)]
pub struct Collider {
    pub node: usize,
    pub shape: ColliderShape,
}

/// A named set of colliders (`colliderGroups[i]`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ColliderGroup {
    pub name: String,
    /// Indices into [`SpringBones::colliders`].
    pub colliders: Vec<usize>,
}

/// The whole `VRMC_springBone` extension (empty when the file has none).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SpringBones {
    pub colliders: Vec<Collider>,
    pub collider_groups: Vec<ColliderGroup>,
    pub springs: Vec<Spring>,
}

impl SpringBones {
    pub fn is_empty(&self) -> bool {
        self.springs.is_empty()
    }
    /// Every spring joint, in file order.
    pub fn joint_count(&self) -> usize {
        self.springs.iter().map(|s| s.joints.len()).sum()
    }
}

/// One expression (`expressions.preset.*` or `expressions.custom.*`) kept as data.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Expression {
    pub name: String,
    /// A preset name (`happy`, `aa`, `blink`, …) rather than a custom one.
    pub preset: bool,
    pub is_binary: bool,
    /// (node, morph target index, weight 0…1).
    pub morph_binds: Vec<(usize, usize, f32)>,
}

/// What `VRMC_vrm` 1.0 gives beyond plain glTF.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Vrm {
    pub spec_version: String,
    /// The avatar's name from `meta.name`.
    pub name: String,
    /// Humanoid bone name (`hips`, `leftUpperArm`, …) → node, in the file's order.
    pub humanoid: Vec<(String, usize)>,
    pub expressions: Vec<Expression>,
    /// `firstPerson` and `lookAt` as the file gives them (not used yet).
    pub first_person: Option<Value>,
    pub look_at: Option<Value>,
}

impl Vrm {
    /// The node of humanoid bone `bone` (`"head"`, `"leftHand"`, …).
    pub fn bone(&self, bone: &str) -> Option<usize> {
        self.humanoid.iter().find(|(b, _)| b == bone).map(|&(_, n)| n)
    }
}

/// The spring bones and VRM data of a file's JSON (`node_count` nodes), and the warnings.
pub fn read(root: &Value, node_count: usize, warnings: &mut Vec<String>) -> (SpringBones, Option<Vrm>) {
    let exts = root.get("extensions");
    let springs = match exts.and_then(|e| e.get(SPRING_BONE)) {
        Some(ext) => read_spring_bones(ext, node_count).unwrap_or_else(|why| {
            warnings.push(format!("{why}; the file's spring bones are ignored"));
            SpringBones::default()
        }),
        None => SpringBones::default(),
    };
    let vrm = exts.and_then(|e| e.get(VRM)).and_then(|ext| match read_vrm(ext, node_count) {
        Ok(v) => Some(v),
        Err(why) => {
            warnings.push(format!("{why}; the file's VRMC_vrm data are ignored"));
            None
        }
    });
    (springs, vrm)
}

/// `ptr`: the JSON pointer of `v` for messages.
pub(super) fn object<'a>(v: &'a Value, ptr: &str) -> Result<&'a serde_json::Map<String, Value>, String> {
    v.as_object().ok_or_else(|| format!("{ptr}: must be a JSON object"))
}

pub(super) fn array<'a>(v: Option<&'a Value>, ptr: &str) -> Result<&'a [Value], String> {
    match v {
        None => Ok(&[]),
        Some(Value::Array(a)) => Ok(a),
        Some(_) => Err(format!("{ptr}: must be an array")),
    }
}

/// A non-negative integer index below `len` (what it indexes: `what`).
pub(super) fn index(v: Option<&Value>, ptr: &str, len: usize, what: &str) -> Result<usize, String> {
    let v = v.ok_or_else(|| format!("{ptr}: missing"))?;
    let i = v.as_u64().ok_or_else(|| format!("{ptr}: {v} is not a non-negative integer"))?;
    if i as usize >= len || i > u32::MAX as u64 {
        return Err(format!("{ptr}: {what} {i} does not exist ({len} {what}s)"));
    }
    Ok(i as usize)
}

pub(super) fn number(v: Option<&Value>, ptr: &str, default: f32) -> Result<f32, String> {
    match v {
        None => Ok(default),
        Some(x) => {
            let f = x.as_f64().ok_or_else(|| format!("{ptr}: {x} is not a number"))?;
            // A finite f64 beyond f32's range would become infinite.
            if !f.is_finite() || f.abs() > f32::MAX as f64 {
                return Err(format!("{ptr}: {f} is not a finite number"));
            }
            Ok(f as f32)
        }
    }
}

fn vec3(v: Option<&Value>, ptr: &str, default: Vec3) -> Result<Vec3, String> {
    let Some(v) = v else { return Ok(default) };
    let a = v.as_array().filter(|a| a.len() == 3).ok_or_else(|| format!("{ptr}: must be an array of 3 numbers"))?;
    let mut out = [0.0; 3];
    for (k, x) in a.iter().enumerate() {
        out[k] = number(Some(x), &format!("{ptr}/{k}"), 0.0)?;
    }
    Ok(Vec3::from_array(out))
}

pub(super) fn name(v: &serde_json::Map<String, Value>) -> String {
    v.get("name").and_then(Value::as_str).unwrap_or_default().to_string()
}

fn spec_version(ext: &serde_json::Map<String, Value>, ptr: &str, known: &[&str]) -> Result<String, String> {
    match ext.get("specVersion").and_then(Value::as_str) {
        Some(v) if known.contains(&v) => Ok(v.to_string()),
        Some(v) => Err(format!("{ptr}/specVersion: {v:?} is not a version sinew reads ({})", known.join(", "))),
        None => Err(format!("{ptr}/specVersion: missing")),
    }
}

fn read_spring_bones(ext: &Value, node_count: usize) -> Result<SpringBones, String> {
    let base = format!("/extensions/{SPRING_BONE}");
    let ext = object(ext, &base)?;
    spec_version(ext, &base, &["1.0", "1.0-beta"])?;
    let mut out = SpringBones::default();
    for (i, c) in array(ext.get("colliders"), &format!("{base}/colliders"))?.iter().enumerate() {
        let here = format!("{base}/colliders/{i}");
        out.colliders.push(read_collider(c, &here, node_count)?);
    }
    for (i, g) in array(ext.get("colliderGroups"), &format!("{base}/colliderGroups"))?.iter().enumerate() {
        let here = format!("{base}/colliderGroups/{i}");
        let g = object(g, &here)?;
        let list = array(g.get("colliders"), &format!("{here}/colliders"))?;
        let colliders = list
            .iter()
            .enumerate()
            .map(|(k, c)| index(Some(c), &format!("{here}/colliders/{k}"), out.colliders.len(), "collider"))
            .collect::<Result<_, _>>()?;
        out.collider_groups.push(ColliderGroup { name: name(g), colliders });
    }
    for (i, s) in array(ext.get("springs"), &format!("{base}/springs"))?.iter().enumerate() {
        let here = format!("{base}/springs/{i}");
        out.springs.push(read_spring(s, &here, node_count, out.collider_groups.len())?);
    }
    Ok(out)
}

fn read_collider(c: &Value, here: &str, node_count: usize) -> Result<Collider, String> {
    let c = object(c, here)?;
    let node = index(c.get("node"), &format!("{here}/node"), node_count, "node")?;
    let shape_ptr = format!("{here}/shape");
    let shape = object(c.get("shape").ok_or_else(|| format!("{shape_ptr}: missing"))?, &shape_ptr)?;
    let shape = match (shape.get("sphere"), shape.get("capsule")) {
        (Some(s), None) => {
            let p = format!("{shape_ptr}/sphere");
            let s = object(s, &p)?;
            ColliderShape::Sphere {
                offset: vec3(s.get("offset"), &format!("{p}/offset"), Vec3::ZERO)?,
                radius: number(s.get("radius"), &format!("{p}/radius"), 0.0)?,
            }
        }
        (None, Some(s)) => {
            let p = format!("{shape_ptr}/capsule");
            let s = object(s, &p)?;
            ColliderShape::Capsule {
                offset: vec3(s.get("offset"), &format!("{p}/offset"), Vec3::ZERO)?,
                tail: vec3(s.get("tail"), &format!("{p}/tail"), Vec3::ZERO)?,
                radius: number(s.get("radius"), &format!("{p}/radius"), 0.0)?,
            }
        }
        _ => return Err(format!("{shape_ptr}: must have exactly one of sphere and capsule")),
    };
    Ok(Collider { node, shape })
}

fn read_spring(s: &Value, here: &str, node_count: usize, group_count: usize) -> Result<Spring, String> {
    let s = object(s, here)?;
    let groups = array(s.get("colliderGroups"), &format!("{here}/colliderGroups"))?;
    let collider_groups = groups
        .iter()
        .enumerate()
        .map(|(k, g)| index(Some(g), &format!("{here}/colliderGroups/{k}"), group_count, "collider group"))
        .collect::<Result<_, _>>()?;
    let center = match s.get("center") {
        None => None,
        c => Some(index(c, &format!("{here}/center"), node_count, "node")?),
    };
    let mut joints = Vec::new();
    for (j, joint) in array(s.get("joints"), &format!("{here}/joints"))?.iter().enumerate() {
        let p = format!("{here}/joints/{j}");
        let o = object(joint, &p)?;
        let d = SpringJoint::new(0);
        joints.push(SpringJoint {
            node: index(o.get("node"), &format!("{p}/node"), node_count, "node")?,
            hit_radius: number(o.get("hitRadius"), &format!("{p}/hitRadius"), d.hit_radius)?,
            stiffness: number(o.get("stiffness"), &format!("{p}/stiffness"), d.stiffness)?,
            gravity_power: number(o.get("gravityPower"), &format!("{p}/gravityPower"), d.gravity_power)?,
            gravity_dir: vec3(o.get("gravityDir"), &format!("{p}/gravityDir"), d.gravity_dir)?,
            drag_force: number(o.get("dragForce"), &format!("{p}/dragForce"), d.drag_force)?,
        });
    }
    Ok(Spring { name: name(s), joints, collider_groups, center })
}

fn read_vrm(ext: &Value, node_count: usize) -> Result<Vrm, String> {
    let base = format!("/extensions/{VRM}");
    let ext = object(ext, &base)?;
    let spec_version = spec_version(ext, &base, &["1.0", "1.0-beta"])?;
    let name = ext.get("meta").and_then(|m| m.get("name")).and_then(Value::as_str).unwrap_or_default().to_string();
    let mut humanoid = Vec::new();
    let bones_ptr = format!("{base}/humanoid/humanBones");
    if let Some(bones) = ext.get("humanoid").and_then(|h| h.get("humanBones")) {
        for (bone, v) in object(bones, &bones_ptr)? {
            let p = format!("{bones_ptr}/{bone}");
            let node = index(object(v, &p)?.get("node"), &format!("{p}/node"), node_count, "node")?;
            humanoid.push((bone.clone(), node));
        }
    }
    let mut expressions = Vec::new();
    for (kind, preset) in [("preset", true), ("custom", false)] {
        let p = format!("{base}/expressions/{kind}");
        let Some(list) = ext.get("expressions").and_then(|e| e.get(kind)) else { continue };
        for (ename, e) in object(list, &p)? {
            expressions.push(read_expression(ename, e, &format!("{p}/{ename}"), preset, node_count)?);
        }
    }
    Ok(Vrm {
        spec_version,
        name,
        humanoid,
        expressions,
        first_person: ext.get("firstPerson").cloned(),
        look_at: ext.get("lookAt").cloned(),
    })
}

fn read_expression(name: &str, e: &Value, here: &str, preset: bool, node_count: usize) -> Result<Expression, String> {
    let e = object(e, here)?;
    let mut morph_binds = Vec::new();
    for (k, b) in array(e.get("morphTargetBinds"), &format!("{here}/morphTargetBinds"))?.iter().enumerate() {
        let p = format!("{here}/morphTargetBinds/{k}");
        let b = object(b, &p)?;
        let node = index(b.get("node"), &format!("{p}/node"), node_count, "node")?;
        let target = index(b.get("index"), &format!("{p}/index"), u32::MAX as usize, "morph target")?;
        let weight = number(b.get("weight"), &format!("{p}/weight"), 0.0)?;
        morph_binds.push((node, target, weight));
    }
    Ok(Expression {
        name: name.to_string(),
        preset,
        is_binary: e.get("isBinary").and_then(Value::as_bool).unwrap_or(false),
        morph_binds,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn doc(ext: Value) -> Value {
        json!({ "extensionsUsed": ["VRMC_springBone"], "extensions": { "VRMC_springBone": ext } })
    }

    #[test]
    fn a_spring_with_colliders_reads_with_the_spec_defaults() {
        let root = doc(json!({
            "specVersion": "1.0",
            "colliders": [
                { "node": 0, "shape": { "sphere": { "offset": [0, 1, 0], "radius": 0.2 } } },
                { "node": 1, "shape": { "capsule": { "radius": 0.1, "tail": [0, 0.5, 0] } } }
            ],
            "colliderGroups": [{ "name": "body", "colliders": [1, 0] }],
            "springs": [{ "name": "tail", "center": 0, "colliderGroups": [0],
                          "joints": [{ "node": 1, "stiffness": 2.5, "gravityPower": 0.3 }, { "node": 2 }] }]
        }));
        let mut w = Vec::new();
        let (s, vrm) = read(&root, 3, &mut w);
        assert!(w.is_empty(), "{w:?}");
        assert!(vrm.is_none());
        assert_eq!(s.colliders[0].shape, ColliderShape::Sphere { offset: Vec3::Y, radius: 0.2 });
        assert_eq!(
            s.colliders[1].shape,
            ColliderShape::Capsule { offset: Vec3::ZERO, tail: Vec3::new(0.0, 0.5, 0.0), radius: 0.1 }
        );
        assert_eq!(s.collider_groups[0].colliders, vec![1, 0]);
        let sp = &s.springs[0];
        assert_eq!((sp.name.as_str(), sp.center, sp.collider_groups.clone()), ("tail", Some(0), vec![0]));
        let j = &sp.joints[0];
        assert_eq!((j.node, j.stiffness, j.gravity_power, j.drag_force, j.hit_radius), (1, 2.5, 0.3, 0.5, 0.0));
        assert_eq!(j.gravity_dir, Vec3::NEG_Y);
        assert_eq!(sp.joints[1], SpringJoint::new(2));
    }

    #[test]
    fn a_broken_extension_is_a_warning_naming_the_pointer() {
        let cases = [
            (json!({ "specVersion": "2.0" }), "/extensions/VRMC_springBone/specVersion"),
            (json!({ "specVersion": "1.0", "springs": [{ "joints": [{ "node": 9 }] }] }), "/springs/0/joints/0/node"),
            (
                json!({ "specVersion": "1.0", "springs": [{ "joints": [{ "node": 0, "stiffness": "x" }] }] }),
                "/springs/0/joints/0/stiffness",
            ),
            (
                json!({ "specVersion": "1.0", "colliders": [{ "node": 0, "shape": {} }] }),
                "/extensions/VRMC_springBone/colliders/0/shape",
            ),
            (
                json!({ "specVersion": "1.0", "colliderGroups": [{ "colliders": [0] }] }),
                "/colliderGroups/0/colliders/0",
            ),
            (
                json!({ "specVersion": "1.0", "springs": [{ "joints": [{ "node": 0, "gravityDir": [0, 1] }] }] }),
                "gravityDir",
            ),
        ];
        for (ext, pointer) in cases {
            let mut w = Vec::new();
            let (s, _) = read(&doc(ext.clone()), 2, &mut w);
            assert!(s.is_empty(), "{ext}");
            assert_eq!(w.len(), 1, "{ext}: {w:?}");
            assert!(w[0].contains(pointer) && w[0].contains("ignored"), "{ext}: {}", w[0]);
        }
    }

    #[test]
    fn vrm_humanoid_and_expressions_are_kept() {
        let root = json!({ "extensions": { "VRMC_vrm": {
            "specVersion": "1.0", "meta": { "name": "sinew" },
            "humanoid": { "humanBones": { "hips": { "node": 0 }, "head": { "node": 2 } } },
            "expressions": { "preset": { "happy": { "morphTargetBinds": [{ "node": 1, "index": 0, "weight": 1.0 }] } },
                             "custom": { "wink": { "isBinary": true } } }
        } } });
        let mut w = Vec::new();
        let (_, vrm) = read(&root, 3, &mut w);
        let vrm = vrm.unwrap();
        assert!(w.is_empty(), "{w:?}");
        assert_eq!((vrm.bone("head"), vrm.bone("hips"), vrm.bone("leftHand")), (Some(2), Some(0), None));
        assert_eq!(vrm.name, "sinew");
        assert_eq!(vrm.expressions.len(), 2);
        assert_eq!(vrm.expressions[0].morph_binds, vec![(1, 0, 1.0)]);
        assert!(vrm.expressions[1].is_binary && !vrm.expressions[1].preset);
        let mut w = Vec::new();
        let bad = json!({ "extensions": { "VRMC_vrm": { "specVersion": "1.0", "humanoid": { "humanBones": { "head": { "node": 7 } } } } } });
        assert!(read(&bad, 3, &mut w).1.is_none());
        assert!(w[0].contains("/extensions/VRMC_vrm/humanoid/humanBones/head/node"), "{w:?}");
    }
}
