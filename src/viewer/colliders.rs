//! The springs panel's "show colliders": each spring collider (`VRMC_springBone`
//! sphere or capsule) as a wire overlay at its world position in the shown pose — three
//! great circles per sphere, and per capsule the circles at both ends joined by four lines.

use glam::{Mat4, Vec3};

use crate::render::LineVertex;
use crate::scene::Scene;
use crate::scene::vrm::ColliderShape;

/// Segments per circle.
const SEGMENTS: usize = 24;
const COLOR: [f32; 4] = [1.0, 0.55, 0.1, 1.0];

/// A collider in world space: its segment's ends (equal for a sphere) and radius, placed
/// the way the spring job places them (offset and tail through the node's matrix, the radius
/// as given).
pub fn world_shapes(scene: &Scene, globals: &[Mat4]) -> Vec<(Vec3, Vec3, f32)> {
    let place = |node: usize, p: Vec3| globals.get(node).map(|m| m.transform_point3(p));
    scene
        .springs
        .colliders
        .iter()
        .filter_map(|c| match c.shape {
            ColliderShape::Sphere { offset, radius } => place(c.node, offset).map(|a| (a, a, radius)),
            ColliderShape::Capsule { offset, tail, radius } => {
                Some((place(c.node, offset)?, place(c.node, tail)?, radius))
            }
        })
        .collect()
}

/// Appends line-list vertices of every collider of `scene` posed by `globals` to `out`.
pub fn wire(scene: &Scene, globals: &[Mat4], out: &mut Vec<LineVertex>) {
    for (a, b, r) in world_shapes(scene, globals) {
        if !(a.is_finite() && b.is_finite() && r.is_finite() && r > 0.0) {
            continue;
        }
        for centre in if a == b { vec![a] } else { vec![a, b] } {
            for (u, v) in [(Vec3::X, Vec3::Y), (Vec3::Y, Vec3::Z), (Vec3::Z, Vec3::X)] {
                circle(centre, u * r, v * r, out);
            }
        }
        if a != b {
            let (u, v) = (b - a).normalize().any_orthonormal_pair();
            for d in [u, -u, v, -v] {
                out.push(LineVertex { position: (a + d * r).to_array(), color: COLOR });
                out.push(LineVertex { position: (b + d * r).to_array(), color: COLOR });
            }
        }
    }
}

fn circle(c: Vec3, u: Vec3, v: Vec3, out: &mut Vec<LineVertex>) {
    let at = |k: usize| {
        let a = std::f32::consts::TAU * k as f32 / SEGMENTS as f32;
        (c + u * a.cos() + v * a.sin()).to_array()
    };
    for k in 0..SEGMENTS {
        out.push(LineVertex { position: at(k), color: COLOR });
        out.push(LineVertex { position: at(k + 1), color: COLOR });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_collider_is_drawn_at_its_world_place_in_the_pose() {
        let bytes = crate::assets::character::character_vrm();
        let scene = crate::scene::import_slice(&bytes, "sinew.vrm", None).unwrap();
        let mut inst = crate::instance::Instance::new(&scene);
        let clip = scene.clips.iter().position(|c| c.name == "swing");
        inst.pose_at(&scene, clip, 1.3, Default::default());
        let (mut spheres, mut capsules) = (0, 0);
        for c in &scene.springs.colliders {
            let mut one = scene.clone();
            one.springs.colliders = vec![c.clone()];
            let mut lines = Vec::new();
            wire(&one, &inst.globals, &mut lines);
            let pts: Vec<Vec3> = lines.iter().map(|l| Vec3::from_array(l.position)).collect();
            // The node's world matrix applied by hand (column-major), in f64.
            let m = inst.globals[c.node].as_dmat4();
            let world = |p: Vec3| {
                let p = p.as_dvec3();
                (m.x_axis.truncate() * p.x
                    + m.y_axis.truncate() * p.y
                    + m.z_axis.truncate() * p.z
                    + m.w_axis.truncate())
                .as_vec3()
            };
            match c.shape {
                ColliderShape::Sphere { offset, radius } => {
                    spheres += 1;
                    let centre = world(offset);
                    let mean = pts.iter().sum::<Vec3>() / pts.len() as f32;
                    assert!(mean.distance(centre) < 1e-4, "sphere drawn at {mean}, not {centre}");
                    for p in &pts {
                        assert!((p.distance(centre) - radius).abs() < 1e-4, "a wire point is off the sphere");
                    }
                }
                ColliderShape::Capsule { offset, tail, radius } => {
                    capsules += 1;
                    let (a, b) = (world(offset), world(tail));
                    let mean = pts.iter().sum::<Vec3>() / pts.len() as f32;
                    assert!(mean.distance((a + b) * 0.5) < 1e-4, "capsule drawn around {mean}");
                    // Every vertex (circles and the joining lines' ends) is on an end's sphere.
                    for p in &pts {
                        let d = (p.distance(a) - radius).abs().min((p.distance(b) - radius).abs());
                        assert!(d < 1e-4, "a wire point is {d} off the capsule's end spheres");
                    }
                }
            }
        }
        assert!(spheres > 0 && capsules > 0, "sinew.vrm has {spheres} spheres and {capsules} capsules");
    }
}
