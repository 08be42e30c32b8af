//! The bench character of `sinew bench springs` (and of the crowd path's tests): a root and
//! chains of spring joints fanned around it, with sphere and capsule colliders on the root.

use glam::Vec3;

use crate::scene::vrm::{Collider, ColliderGroup, ColliderShape, Spring, SpringBones, SpringJoint};
use crate::scene::{Node, Scene, Transform};

/// Spring joints per chain in the bench character.
pub(crate) const CHAIN: usize = 10;

/// A root, and `chains` chains of [`CHAIN`] spring joints (plus a tail each) fanned around it.
pub(crate) fn bench_scene(chains: usize) -> Scene {
    let node = |name: String, parent: Option<usize>, t: Vec3| Node {
        name,
        parent,
        children: Vec::new(),
        rest: Transform { translation: t, ..Transform::IDENTITY },
        rest_matrix: None,
        mesh: None,
        skin: None,
    };
    let mut nodes = vec![node("root".into(), None, Vec3::ZERO)];
    for c in 0..chains {
        let a = c as f32 / chains as f32 * std::f32::consts::TAU;
        let dir = Vec3::new(a.cos(), -0.5, a.sin()).normalize() * 0.05;
        let mut parent = 0;
        for k in 0..=CHAIN {
            let t = if k == 0 { Vec3::new(0.1 * a.cos(), 1.5, 0.1 * a.sin()) } else { dir };
            nodes.push(node(format!("c{c}.{k}"), Some(parent), t));
            parent = nodes.len() - 1;
        }
    }
    for i in 1..nodes.len() {
        let p = nodes[i].parent.unwrap_or(0);
        nodes[p].children.push(i);
    }
    let n = nodes.len();
    Scene { name: "spring bench".into(), nodes, roots: vec![0], order: (0..n).collect(), ..Default::default() }
}

/// Where the bench character's colliders sit on its root.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ColliderLayout {
    /// A column of body spheres and capsules below the chains' roots (0.8–1.4 m; the roots
    /// are at 1.5 m): the lower ones are out of reach of a chain's upper joints.
    Body,
    /// Small spheres and capsules about the chains' roots (1.45–1.55 m), each within a first
    /// bone's length of every root (plus its radius and the hit radius), so a chain's
    /// bound never rules one out: every joint tests every collider.
    Near,
}

/// The bench character's springs: `chains` chains of [`CHAIN`] joints, all colliding with
/// `colliders` colliders on the root (spheres and capsules in turn) placed as `layout` says.
pub(crate) fn bench_springs(chains: usize, colliders: usize, layout: ColliderLayout) -> SpringBones {
    let colliders: Vec<Collider> = (0..colliders)
        .map(|i| {
            let f = i as f32 / colliders.max(1) as f32;
            let (y, sphere, capsule, half) = match layout {
                ColliderLayout::Body => (0.8 + 0.6 * f, 0.12, 0.1, 0.1),
                ColliderLayout::Near => (1.45 + 0.1 * f, 0.06, 0.05, 0.05),
            };
            let shape = if i % 2 == 0 {
                ColliderShape::Sphere { offset: Vec3::new(0.0, y, 0.0), radius: sphere }
            } else {
                ColliderShape::Capsule {
                    offset: Vec3::new(-half, y, 0.0),
                    tail: Vec3::new(half, y, 0.0),
                    radius: capsule,
                }
            };
            Collider { node: 0, shape }
        })
        .collect();
    let group = ColliderGroup { name: "body".into(), colliders: (0..colliders.len()).collect() };
    let joint =
        SpringJoint { stiffness: 1.0, gravity_power: 0.5, drag_force: 0.4, hit_radius: 0.02, ..SpringJoint::new(0) };
    let springs = (0..chains)
        .map(|c| Spring {
            name: format!("c{c}"),
            joints: (0..=CHAIN).map(|k| SpringJoint { node: 1 + c * (CHAIN + 1) + k, ..joint.clone() }).collect(),
            collider_groups: vec![0],
            center: None,
        })
        .collect();
    SpringBones { colliders, collider_groups: vec![group], springs }
}
