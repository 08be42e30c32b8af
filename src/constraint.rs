//! `VRMC_node_constraint` 1.0: roll, aim and rotation constraints applied to a posed
//! skeleton, after sampling and before the spring bones (VRM's order: constraints are part
//! of the pose the springs follow).
//!
//! A job like the spring bones: [`ConstraintRig::new`] checks a scene's constraints (a
//! destination that can turn, no circular dependency) and orders them so each runs after the
//! constraints it reads (the spec's dependency resolution); [`ConstraintRig::apply`] writes
//! the destinations' local rotations and brings the globals under them up to date. The
//! formulas are the spec's (`srcRest`, `dstRest`: the rest rotations; `w`: the weight):
//! - rotation: `slerp(dstRest, dstRest · srcRest⁻¹ · src, w)`;
//! - roll: `δ = dstRest⁻¹ · src · srcRest⁻¹ · dstRest` (the source's turn from rest, seen in
//!   the destination's rest frame), its twist about the axis `fromTo(axis, δ·axis)⁻¹ · δ`,
//!   then `slerp(dstRest, dstRest · twist, w)`;
//! - aim: `fromTo(P · dstRest · axis, normalize(srcWorld − dstWorld))` in world space (`P`: the
//!   parent's world rotation), as a local turn `P⁻¹ · fromTo · P · dstRest`, slerped from
//!   `dstRest` by `w`.

use glam::{Mat4, Quat};

use crate::scene::node_constraint::{ConstraintKind, NodeConstraint};
use crate::scene::{Scene, Transform};

/// The most constraints a scene may have (an avatar has tens).
pub const MAX_CONSTRAINTS: usize = 4096;

/// Why a scene's constraints cannot run; names the destination node's extension.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("/nodes/{node}/extensions/VRMC_node_constraint: {why}")]
pub struct ConstraintError {
    pub node: usize,
    pub why: String,
}

#[derive(Clone, Debug)]
struct Item {
    c: NodeConstraint,
    src_rest: Quat,
    dst_rest: Quat,
    parent: Option<usize>,
    /// The destination and its descendants, parents first: their globals follow its turn.
    subtree: Vec<usize>,
}

/// A scene's constraints, checked and in evaluation order.
#[derive(Clone, Debug, Default)]
pub struct ConstraintRig {
    items: Vec<Item>,
}

fn is_ancestor(scene: &Scene, a: usize, mut n: usize) -> bool {
    while let Some(p) = scene.nodes[n].parent {
        if p == a {
            return true;
        }
        n = p;
    }
    false
}

/// Whether `a` reads what constraint `b` writes: the source's local rotation (roll,
/// rotation), or for aim any world transform above the source or the destination.
fn depends(scene: &Scene, a: &NodeConstraint, b: &NodeConstraint) -> bool {
    let d = b.node;
    match a.kind {
        ConstraintKind::Aim { .. } => d == a.source || is_ancestor(scene, d, a.source) || is_ancestor(scene, d, a.node),
        _ => d == a.source,
    }
}

impl ConstraintRig {
    /// Checks `scene.constraints` and orders them.
    pub fn new(scene: &Scene) -> Result<Self, ConstraintError> {
        Self::with(scene, &scene.constraints)
    }

    /// [`ConstraintRig::new`] for constraints given apart from the scene (tests).
    pub fn with(scene: &Scene, constraints: &[NodeConstraint]) -> Result<Self, ConstraintError> {
        let n = scene.nodes.len();
        // The ordering recurses once per dependency: bounded, like a file's nodes are.
        if let Some(c) = constraints.get(MAX_CONSTRAINTS) {
            return Err(ConstraintError { node: c.node, why: format!("more than {MAX_CONSTRAINTS} constraints") });
        }
        for (k, c) in constraints.iter().enumerate() {
            let fail = |why: String| Err(ConstraintError { node: c.node, why });
            if c.node >= n || c.source >= n || c.node == c.source {
                return fail(format!("source {} or destination {} does not exist ({n} nodes)", c.source, c.node));
            }
            if constraints[..k].iter().any(|o| o.node == c.node) {
                return fail("a second constraint on the node".into());
            }
            if scene.nodes[c.node].rest_matrix.is_some() {
                return fail("the node has a (sheared) matrix, which cannot be turned".into());
            }
            if !(0.0..=1.0).contains(&c.weight) {
                return fail(format!("weight {} is outside 0…1", c.weight));
            }
        }
        // The spec's resolution: depth first over dependencies, a pending one met again is a circle.
        let mut order = Vec::with_capacity(constraints.len());
        let mut state = vec![0u8; constraints.len()]; // 0 new, 1 pending, 2 done
        for start in 0..constraints.len() {
            visit(scene, constraints, start, &mut state, &mut order)?;
        }
        let items = order
            .into_iter()
            .map(|k| {
                let c = constraints[k].clone();
                let subtree =
                    scene.order.iter().copied().filter(|&d| d == c.node || is_ancestor(scene, c.node, d)).collect();
                Item {
                    src_rest: scene.nodes[c.source].rest.rotation,
                    dst_rest: scene.nodes[c.node].rest.rotation,
                    parent: scene.nodes[c.node].parent,
                    subtree,
                    c,
                }
            })
            .collect();
        Ok(Self { items })
    }

    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// The destinations in the order they are evaluated.
    pub fn order(&self) -> Vec<usize> {
        self.items.iter().map(|i| i.c.node).collect()
    }

    /// Applies every constraint to `local` (the pose) and updates `globals` below each
    /// destination; `globals` must be those of `local` on entry.
    pub fn apply(&self, scene: &Scene, local: &mut [Transform], globals: &mut [Mat4]) {
        for it in &self.items {
            let c = &it.c;
            let target = match c.kind {
                ConstraintKind::Rotation => it.dst_rest * (it.src_rest.inverse() * local[c.source].rotation),
                ConstraintKind::Roll { axis } => {
                    let delta = it.dst_rest.inverse() * local[c.source].rotation * it.src_rest.inverse() * it.dst_rest;
                    let to = (delta * axis).normalize();
                    let swing = Quat::from_rotation_arc(axis, to);
                    it.dst_rest * (swing.inverse() * delta)
                }
                ConstraintKind::Aim { axis } => {
                    let parent = it.parent.map_or(Mat4::IDENTITY, |p| globals[p]);
                    let (_, p_rot, _) = parent.to_scale_rotation_translation();
                    let dst_world = parent.transform_point3(local[c.node].translation);
                    let to = globals[c.source].w_axis.truncate() - dst_world;
                    let from = (p_rot * it.dst_rest * axis).normalize();
                    // A source on the destination gives no direction: the rest rotation stays.
                    let Some(to) = to.try_normalize() else { continue };
                    p_rot.inverse() * Quat::from_rotation_arc(from, to) * p_rot * it.dst_rest
                }
            };
            local[c.node].rotation = it.dst_rest.slerp(target.normalize(), c.weight).normalize();
            for &d in &it.subtree {
                let node = &scene.nodes[d];
                let m = node.rest_matrix.unwrap_or_else(|| local[d].to_mat4());
                globals[d] = node.parent.map_or(m, |p| globals[p] * m);
            }
        }
    }
}

fn visit(
    scene: &Scene,
    cs: &[NodeConstraint],
    k: usize,
    state: &mut [u8],
    order: &mut Vec<usize>,
) -> Result<(), ConstraintError> {
    match state[k] {
        2 => return Ok(()),
        1 => return Err(ConstraintError { node: cs[k].node, why: "a circular dependency between constraints".into() }),
        _ => {}
    }
    state[k] = 1;
    for j in 0..cs.len() {
        if j != k && depends(scene, &cs[k], &cs[j]) {
            visit(scene, cs, j, state, order)?;
        }
    }
    state[k] = 2;
    order.push(k);
    Ok(())
}

#[cfg(test)]
mod tests;
