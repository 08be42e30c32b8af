//! Spring bones (secondary motion) as `VRMC_springBone` 1.0 specifies them, with the
//! reference implementation's details (`@pixiv/three-vrm-springbone` 3.5.5, the oracle of
//! `tests/springs.rs`).
//!
//! A job over a posed skeleton, like the IK solvers: [`SpringRig::new`] checks a scene's
//! [`SpringBones`] (the ranges the spec gives, chains that are chains) and precomputes each
//! joint pair; [`SpringRig::reset`] and [`SpringRig::step`] read and write the caller's
//! locals and globals and a [`SpringState`] the caller owns (one per character, so crowds keep
//! their own). It runs after sampling, blending and IK, before the skin stage.
//!
//! One step of `dt` seconds, for each pair (head joint → next joint, the tail) in evaluation
//! order (an ancestor joint, or the joint a collider hangs under, first; else file order):
//! 1. Verlet: `next = current + (current − prev)·(1 − drag)` in the center space, to world,
//!    `+ axis·stiffness·dt + gravityDir·gravityPower·dt`, where `axis` is the rest direction
//!    of the tail under the head's parent as posed now;
//! 2. the length kept: `next` is put back at the bone's length from the head;
//! 3. each collider of the spring's groups pushes `next` out of its sphere or capsule grown
//!    by the joint's hit radius, and the length is kept again;
//! 4. the head turns from its rest rotation by the arc from the rest axis to `next`.
//!
//! The arithmetic is f64 (the reference's JavaScript numbers); the pose stays f32.

pub mod bench;
pub mod clock;
pub mod crowd;
mod fan;
// The viewer's springs panel (scales and wind on a copy of the rig's joints).
pub mod tune;

use glam::{DMat4, DQuat, DVec3, Mat4, Quat, Vec3};

use crate::anim::pose;
use crate::scene::vrm::{ColliderShape, SpringBones, SpringJoint};
use crate::scene::{Scene, Transform};

pub use clock::{Plan, SpringClock};

/// The default internal step: 1/120 s.
pub const DEFAULT_STEP: f64 = 1.0 / 120.0;

/// Why a scene's springs cannot run; the message names the joint by its JSON pointer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("/extensions/VRMC_springBone/springs/{spring}{at}: {why}")]
pub struct SpringError {
    pub spring: usize,
    /// `/joints/J` (or empty for the spring itself).
    pub at: String,
    pub why: String,
}

fn err<T>(spring: usize, joint: Option<usize>, why: impl Into<String>) -> Result<T, SpringError> {
    let at = joint.map(|j| format!("/joints/{j}")).unwrap_or_default();
    Err(SpringError { spring, at, why: why.into() })
}

/// One head → tail pair, precomputed at rest.
#[derive(Clone, Debug)]
struct Pair {
    spring: usize,
    node: usize,
    child: usize,
    parent: Option<usize>,
    joint: SpringJoint,
    /// The head's local matrix and rotation at rest.
    initial_local: DMat4,
    initial_rotation: DQuat,
    /// The tail's position in the head's space at rest, and its direction.
    initial_child: DVec3,
    axis: DVec3,
    /// Colliders in the order they push (the spring's groups in order, each group's list).
    colliders: Vec<usize>,
    center: Option<usize>,
    /// The head's descendants, parents first: posed again after the head turns.
    descendants: Vec<usize>,
}

/// A scene's springs, checked and ready to run (shared by every character of the scene).
#[derive(Clone, Debug, Default)]
pub struct SpringRig {
    pairs: Vec<Pair>,
    colliders: Vec<(usize, ColliderShape)>,
    /// Per collider: whether its node hangs under a spring head (it moves within a step, so
    /// it is placed when used; the others are placed once per step).
    moving: Vec<bool>,
    /// Per spring: the pairs' rest lengths summed (the chain length), and its first pair.
    chains: Vec<(f32, usize)>,
}

/// One character's spring state: each pair's tail now and one step before (in its center
/// space), the rotation the head was last given, and each chain root's last position.
#[derive(Clone, Debug, Default)]
pub struct SpringState {
    current: Vec<DVec3>,
    prev: Vec<DVec3>,
    rotations: Vec<Quat>,
    roots: Vec<Vec3>,
    /// Scratch of a step: each tail at its start, each still collider in world space.
    tails_at_start: Vec<DVec3>,
    world_colliders: Vec<WorldShape>,
    /// Whether [`SpringRig::reset`] has run.
    pub ready: bool,
    /// Resets since the state was made (teleports included), for tests and the panel.
    pub resets: u32,
}

/// A joint's settings checked against the ranges the spec gives.
fn check_joint(s: usize, j: usize, joint: &SpringJoint) -> Result<(), SpringError> {
    let finite = [joint.hit_radius, joint.stiffness, joint.gravity_power, joint.drag_force];
    if !finite.iter().all(|x| x.is_finite()) || !joint.gravity_dir.is_finite() {
        return err(s, Some(j), "a setting is not a finite number");
    }
    if joint.stiffness < 0.0 {
        return err(s, Some(j), format!("stiffness {} is negative (must be ≥ 0)", joint.stiffness));
    }
    if joint.gravity_power < 0.0 {
        return err(s, Some(j), format!("gravityPower {} is negative (must be ≥ 0)", joint.gravity_power));
    }
    if !(0.0..=1.0).contains(&joint.drag_force) {
        return err(s, Some(j), format!("dragForce {} is outside 0…1", joint.drag_force));
    }
    if joint.hit_radius < 0.0 {
        return err(s, Some(j), format!("hitRadius {} is negative (must be ≥ 0)", joint.hit_radius));
    }
    Ok(())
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

/// Rest globals of the scene (f64), for the pairs' rest geometry.
fn rest_globals(scene: &Scene) -> Vec<DMat4> {
    let mut g = Vec::new();
    pose::global_matrices(scene, &pose::rest_pose(scene), &mut g);
    g.iter().map(Mat4::as_dmat4).collect()
}

impl SpringRig {
    /// Checks `scene.springs` and precomputes the pairs. Errors name the spring and joint.
    pub fn new(scene: &Scene) -> Result<Self, SpringError> {
        Self::with(scene, &scene.springs)
    }

    /// [`SpringRig::new`] for springs given apart from the scene (tests, generated rigs).
    pub fn with(scene: &Scene, bones: &SpringBones) -> Result<Self, SpringError> {
        let n = scene.nodes.len();
        let rest = rest_globals(scene);
        let mut pairs = Vec::new();
        let mut chains = Vec::new();
        let mut owner: Vec<Option<usize>> = vec![None; n];
        for (s, spring) in bones.springs.iter().enumerate() {
            if spring.joints.len() < 2 {
                return err(s, None, format!("{} joints; a spring needs at least 2", spring.joints.len()));
            }
            let mut colliders = Vec::new();
            for &g in &spring.collider_groups {
                let Some(group) = bones.collider_groups.get(g) else {
                    return err(s, None, format!("collider group {g} does not exist"));
                };
                for &c in &group.colliders {
                    if c >= bones.colliders.len() || bones.colliders[c].node >= n {
                        return err(s, None, format!("collider {c} of group {g} does not exist"));
                    }
                    colliders.push(c);
                }
            }
            if let Some(c) = spring.center
                && (c >= n || (c != spring.joints[0].node && !is_ancestor(scene, c, spring.joints[0].node)))
            {
                return err(s, None, format!("center {c} is not joint 0 or one of its ancestors"));
            }
            // The spec forbids one joint in two chains (a tail included).
            for (j, joint) in spring.joints.iter().enumerate() {
                if let Some(&Some(other)) = owner.get(joint.node)
                    && other != s
                {
                    return err(s, Some(j), format!("node {} is already a joint of spring {other}", joint.node));
                }
                if let Some(o) = owner.get_mut(joint.node) {
                    *o = Some(s);
                }
            }
            let first = pairs.len();
            let mut length = 0.0;
            for (j, w) in spring.joints.windows(2).enumerate() {
                let (head, tail) = (&w[0], &w[1]);
                check_joint(s, j, head)?;
                for (k, node) in [(j, head.node), (j + 1, tail.node)] {
                    if node >= n {
                        return err(s, Some(k), format!("node {node} does not exist ({n} nodes)"));
                    }
                }
                if !is_ancestor(scene, head.node, tail.node) {
                    return err(s, Some(j + 1), format!("node {} is not a descendant of joint {j}'s", tail.node));
                }
                if scene.nodes[head.node].rest_matrix.is_some() {
                    return err(s, Some(j), "the node has a (sheared) matrix, which cannot be turned");
                }
                let initial_child = rest[head.node].inverse().transform_point3(rest[tail.node].w_axis.truncate());
                if initial_child.length() <= 1e-9 || !initial_child.is_finite() {
                    return err(s, Some(j + 1), "the tail sits on its head (a bone of zero length)");
                }
                length += rest[head.node].transform_vector3(initial_child).length() as f32;
                let node = &scene.nodes[head.node];
                pairs.push(Pair {
                    spring: s,
                    node: head.node,
                    child: tail.node,
                    parent: node.parent,
                    joint: head.clone(),
                    initial_local: node.rest.to_mat4().as_dmat4(),
                    initial_rotation: node.rest.rotation.as_dquat(),
                    initial_child,
                    axis: initial_child.normalize(),
                    colliders: colliders.clone(),
                    center: spring.center,
                    descendants: scene.order.iter().copied().filter(|&d| is_ancestor(scene, head.node, d)).collect(),
                });
            }
            chains.push((length, first));
        }
        let order = evaluation_order(scene, &pairs, bones);
        let pairs: Vec<Pair> = order.into_iter().map(|i| pairs[i].clone()).collect();
        let colliders: Vec<(usize, ColliderShape)> = bones.colliders.iter().map(|c| (c.node, c.shape)).collect();
        let moving = colliders
            .iter()
            .map(|&(n, _)| pairs.iter().any(|p: &Pair| p.node == n || is_ancestor(scene, p.node, n)))
            .collect();
        let mut rig = Self { pairs, colliders, moving, chains: Vec::new() };
        // The chains' first pairs, found again after sorting.
        rig.chains = chains
            .iter()
            .enumerate()
            .map(|(s, &(len, _))| (len, rig.pairs.iter().position(|p| p.spring == s).unwrap_or(0)))
            .collect();
        Ok(rig)
    }

    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }

    /// Each spring's chain length at rest (the sum of its bones' world lengths).
    pub fn chain_lengths(&self) -> Vec<f32> {
        self.chains.iter().map(|c| c.0).collect()
    }

    /// The spring joints' nodes, heads then the tails no head shares, in evaluation order.
    pub fn joint_nodes(&self) -> Vec<usize> {
        let mut out: Vec<usize> = self.pairs.iter().map(|p| p.node).collect();
        for p in &self.pairs {
            if !out.contains(&p.child) {
                out.push(p.child);
            }
        }
        out
    }

    /// A fresh state for one character (made ready by the first [`SpringRig::reset`]).
    pub fn state(&self) -> SpringState {
        let k = self.pairs.len();
        SpringState {
            current: vec![DVec3::ZERO; k],
            prev: vec![DVec3::ZERO; k],
            rotations: self.pairs.iter().map(|p| p.initial_rotation.as_quat()).collect(),
            roots: vec![Vec3::ZERO; self.chains.len()],
            tails_at_start: Vec::new(),
            world_colliders: Vec::new(),
            ready: false,
            resets: 0,
        }
    }

    /// Puts every spring at rest on the current pose: heads at their rest rotation, tails
    /// still (no velocity) where that puts them. `globals` must be the pose of `local`.
    pub fn reset(&self, scene: &Scene, state: &mut SpringState, local: &mut [Transform], globals: &mut Vec<Mat4>) {
        if state.current.len() != self.pairs.len() {
            *state = self.state();
        }
        for (k, p) in self.pairs.iter().enumerate() {
            local[p.node].rotation = p.initial_rotation.as_quat();
            state.rotations[k] = local[p.node].rotation;
        }
        pose::global_matrices(scene, local, globals);
        for (k, p) in self.pairs.iter().enumerate() {
            let tail = globals[p.node].as_dmat4().transform_point3(p.initial_child);
            let c = self.world_to_center(p, globals).transform_point3(tail);
            (state.current[k], state.prev[k]) = (c, c);
        }
        self.note_roots(state, globals);
        state.ready = true;
        state.resets += 1;
    }

    fn note_roots(&self, state: &mut SpringState, globals: &[Mat4]) {
        for (s, &(_, first)) in self.chains.iter().enumerate() {
            state.roots[s] = globals[self.pairs[first].node].w_axis.truncate();
        }
    }

    /// Whether a chain root moved more than two chain lengths since the last step: a
    /// teleport, after which the springs start again from rest rather than fly.
    pub fn teleported(&self, state: &SpringState, globals: &[Mat4]) -> bool {
        self.chains.iter().enumerate().any(|(s, &(len, first))| {
            let now = globals[self.pairs[first].node].w_axis.truncate();
            now.distance(state.roots[s]) > 2.0 * len
        })
    }

    fn world_to_center(&self, p: &Pair, globals: &[Mat4]) -> DMat4 {
        p.center.map_or(DMat4::IDENTITY, |c| globals[c].as_dmat4().inverse())
    }

    /// One step of `dt` seconds on the current pose (`local` and its `globals`, as the clip
    /// and IK left them): the spring joints' rotations are replaced and `globals` updated.
    /// A state that is not ready, or a teleported root, is reset instead of stepped.
    pub fn step(
        &self,
        scene: &Scene,
        state: &mut SpringState,
        local: &mut [Transform],
        globals: &mut Vec<Mat4>,
        dt: f64,
    ) {
        if !state.ready || state.current.len() != self.pairs.len() || self.teleported(state, globals) {
            self.reset(scene, state, local, globals);
            return;
        }
        // The heads keep the rotation the springs gave them (the clip's is ignored), and each
        // bone's length is measured to where its tail was at the start of the step, as the
        // reference does.
        for (k, p) in self.pairs.iter().enumerate() {
            local[p.node].rotation = state.rotations[k];
        }
        pose::global_matrices(scene, local, globals);
        let mut tails_at_start = std::mem::take(&mut state.tails_at_start);
        tails_at_start.clear();
        tails_at_start.extend(self.pairs.iter().map(|p| globals[p.child].w_axis.truncate().as_dvec3()));
        let mut still = std::mem::take(&mut state.world_colliders);
        still.clear();
        still.extend(self.colliders.iter().map(|&(n, shape)| WorldShape::new(shape, &globals[n].as_dmat4())));
        for (k, p) in self.pairs.iter().enumerate() {
            let parent = p.parent.map_or(DMat4::IDENTITY, |i| globals[i].as_dmat4());
            let head = globals[p.node].w_axis.truncate().as_dvec3();
            let length = tails_at_start[k].distance(head);
            let rest_frame = parent * p.initial_local;
            let axis = rest_frame.transform_vector3(p.axis).normalize_or_zero();
            let to_center = self.world_to_center(p, globals);
            let from_center = p.center.map_or(DMat4::IDENTITY, |c| globals[c].as_dmat4());
            let j = &p.joint;
            let (current, prev) = (state.current[k], state.prev[k]);
            let inertia = current + (current - prev) * (1.0 - j.drag_force as f64);
            let mut next = from_center.transform_point3(inertia)
                + axis * (j.stiffness as f64 * dt)
                + j.gravity_dir.as_dvec3() * (j.gravity_power as f64 * dt);
            next = keep_length(head, next, length, axis);
            for &c in &p.colliders {
                let (node, shape) = self.colliders[c];
                let moved;
                let world = if self.moving[c] {
                    moved = WorldShape::new(shape, &globals[node].as_dmat4());
                    &moved
                } else {
                    &still[c]
                };
                if let Some(push) = world.push(next, j.hit_radius as f64) {
                    next = keep_length(head, next + push, length, axis);
                }
            }
            state.prev[k] = current;
            state.current[k] = to_center.transform_point3(next);
            let to = rest_frame.inverse().transform_point3(next).normalize_or_zero();
            let arc = if to == DVec3::ZERO { DQuat::IDENTITY } else { DQuat::from_rotation_arc(p.axis, to) };
            let rotation = (p.initial_rotation * arc).normalize().as_quat();
            local[p.node].rotation = rotation;
            state.rotations[k] = rotation;
            let parent32 = p.parent.map_or(Mat4::IDENTITY, |i| globals[i]);
            globals[p.node] = parent32 * local[p.node].to_mat4();
            for &d in &p.descendants {
                let node = &scene.nodes[d];
                let m = node.rest_matrix.unwrap_or_else(|| local[d].to_mat4());
                globals[d] = node.parent.map_or(m, |q| globals[q] * m);
            }
        }
        (state.tails_at_start, state.world_colliders) = (tails_at_start, still);
        self.note_roots(state, globals);
    }

    /// The heads given the rotations `state` holds, without a step: a frame between two
    /// steps. Does nothing to a state that is not ready.
    pub fn hold(&self, scene: &Scene, state: &SpringState, local: &mut [Transform], globals: &mut Vec<Mat4>) {
        if !state.ready || state.rotations.len() != self.pairs.len() {
            return;
        }
        for (k, p) in self.pairs.iter().enumerate() {
            local[p.node].rotation = state.rotations[k];
        }
        pose::global_matrices(scene, local, globals);
    }

    /// The world position of every pair's tail as the state holds it (tests).
    pub fn tails(&self, state: &SpringState, globals: &[Mat4]) -> Vec<Vec3> {
        self.pairs
            .iter()
            .enumerate()
            .map(|(k, p)| {
                let from = p.center.map_or(DMat4::IDENTITY, |c| globals[c].as_dmat4());
                from.transform_point3(state.current[k]).as_vec3()
            })
            .collect()
    }
}

/// `p` put at `length` from `head` on the line through it (along `fallback` when on `head`).
fn keep_length(head: DVec3, p: DVec3, length: f64, fallback: DVec3) -> DVec3 {
    let d = p - head;
    let dir = if d.length_squared() > 0.0 { d.normalize() } else { fallback };
    head + dir * length
}

/// A collider placed in world space: the segment from `a` along `ab` (zero for a sphere)
/// and its radius. The shape's offset and tail are points in the collider node's space; the
/// radius is used as given, as the reference does.
#[derive(Clone, Copy, Debug, Default)]
struct WorldShape {
    a: DVec3,
    ab: DVec3,
    radius: f64,
}

impl WorldShape {
    fn new(shape: ColliderShape, world: &DMat4) -> Self {
        match shape {
            ColliderShape::Sphere { offset, radius } => {
                Self { a: world.transform_point3(offset.as_dvec3()), ab: DVec3::ZERO, radius: radius as f64 }
            }
            ColliderShape::Capsule { offset, tail, radius } => {
                let a = world.transform_point3(offset.as_dvec3());
                Self { a, ab: world.transform_point3(tail.as_dvec3()) - a, radius: radius as f64 }
            }
        }
    }

    /// How far a sphere of `hit` radius at `p` must move to leave the collider (None: it
    /// is outside).
    fn push(&self, p: DVec3, hit: f64) -> Option<DVec3> {
        let along = self.ab.dot(p - self.a);
        let len2 = self.ab.length_squared();
        let closest = if along <= 0.0 {
            self.a
        } else if len2 <= along {
            self.a + self.ab
        } else {
            self.a + self.ab * (along / len2)
        };
        let d = p - closest;
        let len = d.length();
        let dist = len - hit - self.radius;
        if dist >= 0.0 || len == 0.0 {
            return None;
        }
        Some(d / len * -dist)
    }
}

/// The order pairs run in: a pair after every pair whose head is an ancestor-or-self of its
/// parent or of its colliders' nodes (the reference's dependency sort: depth first over the
/// pairs in file order; a circle is broken where it is met).
fn evaluation_order(scene: &Scene, pairs: &[Pair], bones: &SpringBones) -> Vec<usize> {
    let mut by_node: Vec<Vec<usize>> = vec![Vec::new(); scene.nodes.len()];
    for (i, p) in pairs.iter().enumerate() {
        by_node[p.node].push(i);
    }
    let deps: Vec<Vec<usize>> = pairs
        .iter()
        .map(|p| {
            let objects = p.parent.into_iter().chain(p.colliders.iter().map(|&c| bones.colliders[c].node));
            let mut out = Vec::new();
            for o in objects {
                // Ancestors from the root down, the object itself last.
                let mut chain = vec![o];
                while let Some(up) = scene.nodes[*chain.last().unwrap_or(&o)].parent {
                    chain.push(up);
                }
                for n in chain.into_iter().rev() {
                    out.extend(by_node[n].iter().copied());
                }
            }
            out
        })
        .collect();
    let (mut tried, mut done, mut order) = (vec![false; pairs.len()], vec![false; pairs.len()], Vec::new());
    fn visit(i: usize, deps: &[Vec<usize>], tried: &mut [bool], done: &mut [bool], order: &mut Vec<usize>) {
        if done[i] || tried[i] {
            return;
        }
        tried[i] = true;
        for &d in &deps[i] {
            visit(d, deps, tried, done, order);
        }
        order.push(i);
        done[i] = true;
    }
    for i in 0..pairs.len() {
        visit(i, &deps, &mut tried, &mut done, &mut order);
    }
    order
}

#[cfg(test)]
mod tests;
