//! `VRMC_node_constraint` 1.0 as plain data: a node's roll, aim or rotation constraint by a
//! source node. [`read`] takes the file's raw JSON and never refuses the file: a broken
//! constraint is left out with a warning naming its JSON pointer. The job that applies them
//! is `crate::constraint` (above this layer).

use glam::Vec3;
use serde_json::Value;

use super::vrm::{index, number, object};

/// The extension's name.
pub const NODE_CONSTRAINT: &str = "VRMC_node_constraint";

/// What a constraint does to its node's rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ConstraintKind {
    /// Transfers the source's rotation about `axis` (a unit X, Y or Z of the destination).
    Roll { axis: Vec3 },
    /// Turns the destination so its `axis` (±X, ±Y or ±Z) points at the source.
    Aim { axis: Vec3 },
    /// Transfers the source's local rotation from its rest (local to local).
    Rotation,
}

/// One node's constraint (`nodes[node].extensions.VRMC_node_constraint`).
#[derive(Clone, Debug, PartialEq)]
pub struct NodeConstraint {
    /// The destination.
    pub node: usize,
    pub source: usize,
    /// 0…1 (default 1): slerp from the destination's rest rotation.
    pub weight: f32,
    pub kind: ConstraintKind,
}

/// Every node's constraint, in node order, and the warnings for the broken ones.
pub fn read(root: &Value, warnings: &mut Vec<String>) -> Vec<NodeConstraint> {
    let nodes = root.get("nodes").and_then(Value::as_array).map(Vec::as_slice).unwrap_or_default();
    let mut out = Vec::new();
    for (i, n) in nodes.iter().enumerate() {
        let Some(ext) = n.get("extensions").and_then(|e| e.get(NODE_CONSTRAINT)) else { continue };
        let here = format!("/nodes/{i}/extensions/{NODE_CONSTRAINT}");
        match read_one(ext, &here, i, nodes.len()) {
            Ok(c) => out.push(c),
            Err(why) => warnings.push(format!("{why}; the constraint is ignored")),
        }
    }
    out
}

fn read_one(ext: &Value, here: &str, node: usize, node_count: usize) -> Result<NodeConstraint, String> {
    let ext = object(ext, here)?;
    match ext.get("specVersion").and_then(Value::as_str) {
        Some("1.0") | Some("1.0-beta") => {}
        Some(v) => return Err(format!("{here}/specVersion: {v:?} is not a version sinew reads (1.0)")),
        None => return Err(format!("{here}/specVersion: missing")),
    }
    let cp = format!("{here}/constraint");
    let c = object(ext.get("constraint").ok_or_else(|| format!("{cp}: missing"))?, &cp)?;
    let present: Vec<&str> = ["roll", "aim", "rotation"].into_iter().filter(|k| c.contains_key(*k)).collect();
    let [kind] = present[..] else {
        return Err(format!("{cp}: must have exactly one of roll, aim and rotation (has {})", present.len()));
    };
    let p = format!("{cp}/{kind}");
    let body = object(&c[kind], &p)?;
    let source = index(body.get("source"), &format!("{p}/source"), node_count, "node")?;
    if source == node {
        return Err(format!("{p}/source: the node constrains itself"));
    }
    let weight = number(body.get("weight"), &format!("{p}/weight"), 1.0)?;
    if !(0.0..=1.0).contains(&weight) {
        return Err(format!("{p}/weight: {weight} is outside 0…1"));
    }
    let axis = |key: &str, names: &[(&str, Vec3)]| -> Result<Vec3, String> {
        let v = body.get(key).ok_or_else(|| format!("{p}/{key}: missing"))?;
        let s = v.as_str().unwrap_or_default();
        let all: Vec<&str> = names.iter().map(|n| n.0).collect();
        names
            .iter()
            .find(|n| n.0 == s)
            .map(|n| n.1)
            .ok_or_else(|| format!("{p}/{key}: {v} is not one of {}", all.join(", ")))
    };
    let kind = match kind {
        "roll" => ConstraintKind::Roll { axis: axis("rollAxis", &[("X", Vec3::X), ("Y", Vec3::Y), ("Z", Vec3::Z)])? },
        "aim" => ConstraintKind::Aim {
            axis: axis(
                "aimAxis",
                &[
                    ("PositiveX", Vec3::X),
                    ("NegativeX", Vec3::NEG_X),
                    ("PositiveY", Vec3::Y),
                    ("NegativeY", Vec3::NEG_Y),
                    ("PositiveZ", Vec3::Z),
                    ("NegativeZ", Vec3::NEG_Z),
                ],
            )?,
        },
        _ => ConstraintKind::Rotation,
    };
    Ok(NodeConstraint { node, source, weight, kind })
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn file(ext: Value) -> Value {
        json!({ "nodes": [{}, { "extensions": { "VRMC_node_constraint": ext } }, {}] })
    }

    #[test]
    fn each_kind_reads_with_its_axis_and_weight() {
        let cases = [
            (
                json!({ "roll": { "source": 0, "rollAxis": "Y", "weight": 0.5 } }),
                ConstraintKind::Roll { axis: Vec3::Y },
                0.5,
            ),
            (json!({ "aim": { "source": 2, "aimAxis": "NegativeZ" } }), ConstraintKind::Aim { axis: Vec3::NEG_Z }, 1.0),
            (json!({ "rotation": { "source": 0, "weight": 0.0 } }), ConstraintKind::Rotation, 0.0),
        ];
        for (c, kind, weight) in cases {
            let mut w = Vec::new();
            let got = read(&file(json!({ "specVersion": "1.0", "constraint": c })), &mut w);
            assert!(w.is_empty(), "{w:?}");
            assert_eq!(got.len(), 1);
            assert_eq!((got[0].node, got[0].kind, got[0].weight), (1, kind, weight));
        }
    }

    #[test]
    fn a_broken_constraint_is_a_warning_naming_the_pointer() {
        let base = "/nodes/1/extensions/VRMC_node_constraint";
        let cases = [
            (json!({ "specVersion": "0.9", "constraint": {} }), format!("{base}/specVersion")),
            (json!({ "specVersion": "1.0" }), format!("{base}/constraint: missing")),
            (
                json!({ "specVersion": "1.0", "constraint": { "roll": { "source": 0, "rollAxis": "X" }, "rotation": { "source": 0 } } }),
                format!("{base}/constraint: must have exactly one"),
            ),
            (
                json!({ "specVersion": "1.0", "constraint": { "roll": { "source": 0, "rollAxis": "W" } } }),
                format!("{base}/constraint/roll/rollAxis: \"W\" is not one of X, Y, Z"),
            ),
            (
                json!({ "specVersion": "1.0", "constraint": { "aim": { "source": 0 } } }),
                format!("{base}/constraint/aim/aimAxis: missing"),
            ),
            (
                json!({ "specVersion": "1.0", "constraint": { "rotation": { "source": 9 } } }),
                format!("{base}/constraint/rotation/source: node 9 does not exist"),
            ),
            (
                json!({ "specVersion": "1.0", "constraint": { "rotation": { "source": 1 } } }),
                format!("{base}/constraint/rotation/source: the node constrains itself"),
            ),
            (
                json!({ "specVersion": "1.0", "constraint": { "rotation": { "source": 0, "weight": 1.5 } } }),
                format!("{base}/constraint/rotation/weight: 1.5 is outside 0…1"),
            ),
        ];
        for (ext, pointer) in cases {
            let mut w = Vec::new();
            assert!(read(&file(ext.clone()), &mut w).is_empty(), "{ext}");
            assert_eq!(w.len(), 1, "{ext}: {w:?}");
            assert!(w[0].starts_with(&pointer) && w[0].ends_with("the constraint is ignored"), "{ext}: {}", w[0]);
        }
    }
}
