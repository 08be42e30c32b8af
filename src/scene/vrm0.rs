//! VRM 0.x (`extensions.VRM`) mapped onto the 1.0 plain data of `scene::vrm`, the way
//! `@pixiv/three-vrm` 3.5.5 imports it (`VRMSpringBoneLoaderPlugin._v0Import`,
//! `VRMExpressionLoaderPlugin._v0Import`), so the spring job and the panels need no 0.x path:
//!
//! - `secondaryAnimation.boneGroups[g]`: one setting (`stiffiness` [sic], `gravityPower`,
//!   `gravityDir`, `dragForce`, `hitRadius`, `center`, `colliderGroups`) for every node under
//!   each of its `bones` (chain roots, every descendant included). A node's pair is the node →
//!   its first child; a node's other children start chains of their own. A leaf's tail is
//!   0.07 m along its own translation (three-vrm's `setInitState`): sinew adds that tail as
//!   a node (named `… (VRM 0.x tail)`, no mesh) so the leaf turns as three-vrm turns it.
//! - `secondaryAnimation.colliderGroups[i]`: spheres on a node; the offset's z is negated
//!   ("z is opposite in VRM0.0", as three-vrm reads it).
//! - `blendShapeMaster.blendShapeGroups`: expressions; a 0.x preset name becomes its 1.0 name
//!   (`joy` → `happy`, `a` → `aa`, …), a bind names a mesh (every node that uses the mesh is
//!   bound) and its weight 0…100 becomes 0…1 (missing: 100).
//! - `humanoid.humanBones` (a list of `{bone, node}`) becomes the bone map.
//!
//! 1.0 wins where a file has both: the springs are read from 0.x only when the file does not
//! use `VRMC_springBone` (three-vrm's rule), the rest only when there is no `VRMC_vrm`.
//! Nothing refuses the file: a broken part is left out with a warning naming its pointer.

use glam::Vec3;
use serde_json::{Map, Value};

use super::vrm::{
    self, Collider, ColliderGroup, ColliderShape, Expression, Spring, SpringBones, SpringJoint, Vrm, array, index,
    number, object,
};
use super::{Node, Scene, Transform};

/// How far a leaf's virtual tail sits along the leaf's translation (three-vrm's 0.07 m).
pub const LEAF_TAIL: f32 = 0.07;

/// 0.x preset names and their 1.0 names (three-vrm's `v0v1PresetNameMap`).
const PRESETS: [(&str, &str); 17] = [
    ("a", "aa"),
    ("e", "ee"),
    ("i", "ih"),
    ("o", "oh"),
    ("u", "ou"),
    ("blink", "blink"),
    ("joy", "happy"),
    ("angry", "angry"),
    ("sorrow", "sad"),
    ("fun", "relaxed"),
    ("lookup", "lookUp"),
    ("lookdown", "lookDown"),
    ("lookleft", "lookLeft"),
    ("lookright", "lookRight"),
    ("blink_l", "blinkLeft"),
    ("blink_r", "blinkRight"),
    ("neutral", "neutral"),
];

const BASE: &str = "/extensions/VRM";

/// The springs of `secondaryAnimation`, and the leaves that need a virtual tail node (the
/// springs name those tails by the node indices they will get, `nodes.len()` on).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Secondary {
    pub springs: SpringBones,
    pub leaf_tails: Vec<usize>,
}

/// Reads the file's `VRM` 0.x extension into `scene` where the 1.0 extensions gave nothing.
pub fn apply(root: &Value, scene: &mut Scene) {
    let Some(ext) = root.get("extensions").and_then(|e| e.get(vrm::VRM0)) else { return };
    let used = |n: &str| root.get("extensionsUsed").and_then(Value::as_array).is_some_and(|a| a.iter().any(|e| e == n));
    if !used(vrm::SPRING_BONE) && scene.springs.is_empty() && ext.get("secondaryAnimation").is_some() {
        match read_secondary(ext, &scene.nodes, &mut scene.warnings) {
            Ok(s) => install(scene, s),
            Err(why) => scene.warnings.push(format!("{why}; the file's VRM 0.x spring bones are ignored")),
        }
    }
    if scene.vrm.is_none() {
        match read_vrm(ext, &scene.nodes) {
            Ok(v) => scene.vrm = Some(v),
            Err(why) => scene.warnings.push(format!("{why}; the file's VRM 0.x data are ignored")),
        }
    }
}

/// Adds the leaves' tail nodes to the scene and sets its springs.
fn install(scene: &mut Scene, s: Secondary) {
    for leaf in s.leaf_tails {
        let at = scene.nodes.len();
        let translation = scene.nodes[leaf].rest.translation.normalize_or_zero() * LEAF_TAIL;
        scene.nodes.push(Node {
            name: format!("{} (VRM 0.x tail)", scene.nodes[leaf].name),
            parent: Some(leaf),
            children: Vec::new(),
            rest: Transform { translation, ..Transform::IDENTITY },
            rest_matrix: None,
            mesh: None,
            skin: None,
        });
        scene.nodes[leaf].children.push(at);
        // Parents come first in `order`; a leaf outside it is never posed, nor its tail.
        if scene.order.contains(&leaf) {
            scene.order.push(at);
        }
    }
    scene.springs = s.springs;
}

/// A `{x, y, z}` object (missing components 0), or `default` when absent.
fn xyz(v: Option<&Value>, ptr: &str, default: Vec3) -> Result<Vec3, String> {
    let Some(v) = v else { return Ok(default) };
    let o = object(v, ptr)?;
    let c = |k: &str| number(o.get(k), &format!("{ptr}/{k}"), 0.0);
    Ok(Vec3::new(c("x")?, c("y")?, c("z")?))
}

/// `secondaryAnimation` as 1.0 springs (see the module's notes for the mapping).
pub fn read_secondary(ext: &Value, nodes: &[Node], warnings: &mut Vec<String>) -> Result<Secondary, String> {
    let base = format!("{BASE}/secondaryAnimation");
    let sa = object(object(ext, BASE)?.get("secondaryAnimation").unwrap_or(&Value::Null), &base)?;
    let mut out = Secondary::default();
    let n = nodes.len();
    for (i, g) in array(sa.get("colliderGroups"), &format!("{base}/colliderGroups"))?.iter().enumerate() {
        let here = format!("{base}/colliderGroups/{i}");
        let g = object(g, &here)?;
        let node = index(g.get("node"), &format!("{here}/node"), n, "node")?;
        let mut group = ColliderGroup { name: format!("colliderGroups/{i}"), colliders: Vec::new() };
        for (k, c) in array(g.get("colliders"), &format!("{here}/colliders"))?.iter().enumerate() {
            let p = format!("{here}/colliders/{k}");
            let c = object(c, &p)?;
            // "z is opposite in VRM0.0" (three-vrm).
            let offset = xyz(c.get("offset"), &format!("{p}/offset"), Vec3::ZERO)? * Vec3::new(1.0, 1.0, -1.0);
            let radius = number(c.get("radius"), &format!("{p}/radius"), 0.0)?;
            group.colliders.push(out.springs.colliders.len());
            out.springs.colliders.push(Collider { node, shape: ColliderShape::Sphere { offset, radius } });
        }
        out.springs.collider_groups.push(group);
    }
    let mut taken = vec![false; n];
    for (g, bg) in array(sa.get("boneGroups"), &format!("{base}/boneGroups"))?.iter().enumerate() {
        let here = format!("{base}/boneGroups/{g}");
        let bg = object(bg, &here)?;
        let joint = group_setting(bg, &here, warnings)?;
        let groups = array(bg.get("colliderGroups"), &format!("{here}/colliderGroups"))?;
        let collider_groups = groups
            .iter()
            .enumerate()
            .map(|(k, c)| {
                let len = out.springs.collider_groups.len();
                index(Some(c), &format!("{here}/colliderGroups/{k}"), len, "collider group")
            })
            .collect::<Result<Vec<_>, _>>()?;
        // `center` −1 (UniVRM's "none") or absent: world space.
        let center = match bg.get("center") {
            None => None,
            Some(c) if c.as_i64() == Some(-1) => None,
            c => Some(index(c, &format!("{here}/center"), n, "node")?),
        };
        for (k, b) in array(bg.get("bones"), &format!("{here}/bones"))?.iter().enumerate() {
            let p = format!("{here}/bones/{k}");
            let root = index(Some(b), &p, n, "node")?;
            for chain in chains(nodes, root, &mut taken, &p, warnings) {
                let tail = chain.tail.map(|leaf| {
                    out.leaf_tails.push(leaf);
                    n + out.leaf_tails.len() - 1
                });
                let joints = chain.nodes.iter().chain(tail.as_ref()).map(|&node| SpringJoint { node, ..joint.clone() });
                let name = nodes[root].name.clone();
                let name = format!("{} ({here})", if name.is_empty() { format!("node {root}") } else { name });
                out.springs.springs.push(Spring {
                    name,
                    joints: joints.collect(),
                    collider_groups: collider_groups.clone(),
                    center,
                });
            }
        }
    }
    Ok(out)
}

/// A bone group's setting, with three-vrm's defaults for what is missing; values out of the
/// spec's ranges are kept (the spring job refuses them) and warned about here by pointer.
fn group_setting(bg: &Map<String, Value>, here: &str, warnings: &mut Vec<String>) -> Result<SpringJoint, String> {
    let joint = SpringJoint {
        node: 0,
        hit_radius: number(bg.get("hitRadius"), &format!("{here}/hitRadius"), 0.0)?,
        stiffness: number(bg.get("stiffiness"), &format!("{here}/stiffiness"), 1.0)?,
        gravity_power: number(bg.get("gravityPower"), &format!("{here}/gravityPower"), 0.0)?,
        gravity_dir: xyz(bg.get("gravityDir"), &format!("{here}/gravityDir"), Vec3::NEG_Y)?,
        drag_force: number(bg.get("dragForce"), &format!("{here}/dragForce"), 0.4)?,
    };
    let bad = [
        ("stiffiness", joint.stiffness < 0.0, "is negative"),
        ("gravityPower", joint.gravity_power < 0.0, "is negative"),
        ("hitRadius", joint.hit_radius < 0.0, "is negative"),
        ("dragForce", !(0.0..=1.0).contains(&joint.drag_force), "is outside 0…1"),
    ];
    for (key, is_bad, why) in bad {
        if is_bad {
            warnings.push(format!("{here}/{key}: {} {why}; the spring job will refuse it", bg[key]));
        }
    }
    Ok(joint)
}

/// One chain of a bone group's root: nodes from a head along first children, and the leaf
/// that needs a virtual tail (None when the chain ends at a joint already taken).
struct Chain {
    nodes: Vec<usize>,
    tail: Option<usize>,
}

/// The chains under `root`, in three-vrm's traversal order of their heads (depth first).
/// A node already in a chain (two groups naming overlapping roots) ends the walk with a
/// warning: the spec forbids a joint in two chains.
fn chains(nodes: &[Node], root: usize, taken: &mut [bool], ptr: &str, warnings: &mut Vec<String>) -> Vec<Chain> {
    let mut out = Vec::new();
    let mut heads = vec![root];
    while let Some(head) = heads.pop() {
        let mut chain = Chain { nodes: Vec::new(), tail: None };
        let mut at = head;
        loop {
            if taken[at] {
                warnings.push(format!("{ptr}: node {at} is already a spring joint; its second use is left out"));
                break;
            }
            taken[at] = true;
            chain.nodes.push(at);
            let children = &nodes[at].children;
            // Side branches start chains of their own, visited in file order after this one.
            heads.extend(children.iter().skip(1).rev());
            match children.first() {
                Some(&c) => at = c,
                None => {
                    if nodes[at].rest.translation.length() > 1e-9 {
                        chain.tail = Some(at);
                    } else {
                        warnings.push(format!("{ptr}: leaf node {at} sits on its parent; it has no tail to turn"));
                    }
                    break;
                }
            }
        }
        if chain.nodes.len() + usize::from(chain.tail.is_some()) >= 2 {
            out.push(chain);
        }
    }
    out
}

/// `meta`, `humanoid` and `blendShapeMaster` as 1.0's [`Vrm`].
pub fn read_vrm(ext: &Value, nodes: &[Node]) -> Result<Vrm, String> {
    let ext = object(ext, BASE)?;
    let n = nodes.len();
    let name = ext.get("meta").and_then(|m| m.get("title")).and_then(Value::as_str).unwrap_or_default().to_string();
    let mut humanoid = Vec::new();
    let bones_ptr = format!("{BASE}/humanoid/humanBones");
    for (k, b) in array(ext.get("humanoid").and_then(|h| h.get("humanBones")), &bones_ptr)?.iter().enumerate() {
        let p = format!("{bones_ptr}/{k}");
        let b = object(b, &p)?;
        let Some(bone) = b.get("bone").and_then(Value::as_str) else { return Err(format!("{p}/bone: missing")) };
        humanoid.push((bone.to_string(), index(b.get("node"), &format!("{p}/node"), n, "node")?));
    }
    let mut expressions: Vec<Expression> = Vec::new();
    let groups_ptr = format!("{BASE}/blendShapeMaster/blendShapeGroups");
    let groups = array(ext.get("blendShapeMaster").and_then(|b| b.get("blendShapeGroups")), &groups_ptr)?;
    for (k, g) in groups.iter().enumerate() {
        let p = format!("{groups_ptr}/{k}");
        let e = read_group(g, &p, nodes)?;
        // three-vrm keeps the first of two groups with one name.
        if let Some(e) = e.filter(|e| !expressions.iter().any(|x| x.name == e.name)) {
            expressions.push(e);
        }
    }
    let spec_version = ext.get("specVersion").and_then(Value::as_str).unwrap_or("0.0").to_string();
    Ok(Vrm { spec_version, name, humanoid, expressions, first_person: ext.get("firstPerson").cloned(), look_at: None })
}

/// One blend-shape group (None when it has no name at all, as three-vrm skips it).
fn read_group(g: &Value, p: &str, nodes: &[Node]) -> Result<Option<Expression>, String> {
    let g = object(g, p)?;
    let preset = g.get("presetName").and_then(Value::as_str).and_then(|v0| PRESETS.iter().find(|(a, _)| *a == v0));
    let name = match (preset, g.get("name").and_then(Value::as_str)) {
        (Some((_, v1)), _) => v1.to_string(),
        (None, Some(n)) => n.to_string(),
        (None, None) => return Ok(None),
    };
    let mut morph_binds = Vec::new();
    for (k, b) in array(g.get("binds"), &format!("{p}/binds"))?.iter().enumerate() {
        let bp = format!("{p}/binds/{k}");
        let b = object(b, &bp)?;
        if b.get("mesh").is_none() || b.get("index").is_none() {
            continue;
        }
        let mesh = index(b.get("mesh"), &format!("{bp}/mesh"), u32::MAX as usize, "mesh")?;
        let target = index(b.get("index"), &format!("{bp}/index"), u32::MAX as usize, "morph target")?;
        let weight = 0.01 * number(b.get("weight"), &format!("{bp}/weight"), 100.0)?;
        for node in (0..nodes.len()).filter(|&i| nodes[i].mesh == Some(mesh)) {
            morph_binds.push((node, target, weight));
        }
    }
    Ok(Some(Expression {
        name,
        preset: preset.is_some(),
        is_binary: g.get("isBinary").and_then(Value::as_bool).unwrap_or(false),
        morph_binds,
    }))
}

#[cfg(test)]
mod tests;
