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

pub(crate) fn bench_springs(chains: usize, colliders: usize) -> SpringBones {
    let colliders: Vec<Collider> = (0..colliders)
        .map(|i| {
            let y = 0.8 + 0.6 * i as f32 / colliders.max(1) as f32;
            let shape = if i % 2 == 0 {
                ColliderShape::Sphere { offset: Vec3::new(0.0, y, 0.0), radius: 0.12 }
            } else {
                ColliderShape::Capsule { offset: Vec3::new(-0.1, y, 0.0), tail: Vec3::new(0.1, y, 0.0), radius: 0.1 }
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
