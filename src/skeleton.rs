//! The skeleton overlay: bones from each joint to its parent joint (leaf joints included) and
//! joints, as outlined solids (or as thin lines), and picking the joint nearest the mouse.

use glam::{Mat4, Vec2, Vec3};

use crate::render::LineVertex;
use crate::scene::Scene;

/// One joint of one skin, placed in world space for the current pose.
#[derive(Clone, Debug, PartialEq)]
pub struct JointMarker {
    pub skin: usize,
    /// Index into the skin's joints (what the weight view selects).
    pub joint: usize,
    /// The joint's node (its name is `scene.nodes[node].name`).
    pub node: usize,
    pub position: Vec3,
    /// World position of the parent joint, when the parent node is a joint of the same skin.
    pub parent: Option<Vec3>,
    /// For a leaf joint (no child joints): the end of a stub bone that repeats its incoming
    /// bone in the leaf's own frame, so the leaf's rotation shows. glTF stores no bone length.
    pub leaf_tip: Option<Vec3>,
}

/// Every joint of every skin drawn in the scene.
pub fn joint_markers(scene: &Scene, globals: &[Mat4], out: &mut Vec<JointMarker>) {
    out.clear();
    for (s, skin) in scene.skins.iter().enumerate() {
        for (j, &node) in skin.joints.iter().enumerate() {
            let parent =
                scene.nodes[node].parent.filter(|p| skin.joints.contains(p)).map(|p| globals[p].w_axis.truncate());
            let is_leaf = !scene.nodes[node].children.iter().any(|c| skin.joints.contains(c));
            let offset = scene.nodes[node].rest.translation;
            let leaf_tip = (is_leaf && parent.is_some() && offset.length_squared() > 0.0)
                .then(|| globals[node].transform_point3(offset));
            let position = globals[node].w_axis.truncate();
            out.push(JointMarker { skin: s, joint: j, node, position, parent, leaf_tip });
        }
    }
}

/// Lines for the overlay: bones in light orange, joint crosses (larger and white when
/// `highlight` names that joint) sized from the model's `radius`.
pub fn skeleton_lines(
    markers: &[JointMarker],
    radius: f32,
    highlight: Option<(usize, usize)>,
    out: &mut Vec<LineVertex>,
) {
    out.clear();
    let bone = [1.0, 0.7, 0.25, 0.95];
    let joint = [1.0, 0.95, 0.6, 1.0];
    let picked = [1.0, 1.0, 1.0, 1.0];
    let mut push = |a: Vec3, b: Vec3, c: [f32; 4]| {
        out.push(LineVertex { position: a.to_array(), color: c });
        out.push(LineVertex { position: b.to_array(), color: c });
    };
    for m in markers {
        if let Some(p) = m.parent {
            push(p, m.position, bone);
        }
        if let Some(tip) = m.leaf_tip {
            push(m.position, tip, [bone[0], bone[1], bone[2], 0.6]);
        }
        let is_picked = highlight == Some((m.skin, m.joint));
        let r = radius * if is_picked { 0.05 } else { 0.02 };
        let c = if is_picked { picked } else { joint };
        for axis in [Vec3::X, Vec3::Y, Vec3::Z] {
            push(m.position - axis * r, m.position + axis * r, c);
        }
    }
}

/// The solid skeleton, as triangles (three [`LineVertex`]es each) drawn over the model: every
/// bone an octahedron from its parent joint to the joint (thick at a fifth of its length),
/// every joint a small octahedron, the picked one larger and white. Each solid is drawn twice,
/// first a larger dark copy and then the lit one over it, which leaves a dark outline: the
/// bones read on light and on dark models alike. Faces are shaded by a fixed light.
pub fn skeleton_solids(
    markers: &[JointMarker],
    radius: f32,
    highlight: Option<(usize, usize)>,
    out: &mut Vec<LineVertex>,
) {
    out.clear();
    let light = Vec3::new(0.35, 0.85, 0.4).normalize();
    let bone_color = Vec3::new(1.0, 0.62, 0.18);
    let joint_color = Vec3::new(1.0, 0.9, 0.5);
    let picked_color = Vec3::new(1.0, 1.0, 1.0);
    // (axis start, axis end, width, colour) of every solid; outlines first, then fills.
    let mut solids: Vec<(Vec3, Vec3, f32, Vec3)> = Vec::new();
    let thin = radius * 0.012;
    for m in markers {
        for (a, b) in [(m.parent, Some(m.position)), (m.leaf_tip.map(|_| m.position), m.leaf_tip)] {
            if let (Some(a), Some(b)) = (a, b) {
                let len = (b - a).length();
                if len > 1e-6 {
                    solids.push((a, b, (len * 0.12).clamp(thin * 0.5, thin * 2.5), bone_color));
                }
            }
        }
        let picked = highlight == Some((m.skin, m.joint));
        let r = radius * if picked { 0.035 } else { 0.016 };
        let c = if picked { picked_color } else { joint_color };
        solids.push((m.position - Vec3::Y * r, m.position + Vec3::Y * r, r, c));
    }
    // `color` None: the dark outline, a little wider and longer than the solid.
    let mut emit = |a: Vec3, b: Vec3, w: f32, color: Option<Vec3>| {
        let axis = b - a;
        let len = axis.length().max(1e-9);
        let d = axis / len;
        let u = d.any_orthonormal_vector();
        let v = d.cross(u);
        // A bone swells a fifth of the way along; a joint (length 2w) at its middle.
        let at = if (len - 2.0 * w).abs() < 1e-6 * len.max(1.0) { 0.5 } else { 0.2 };
        let c0 = a + axis * at;
        let (w, a, b) = match color {
            Some(_) => (w, a, b),
            None => (w * 1.45, a - d * w * 0.45, b + d * w * 0.45),
        };
        let ring = [c0 + u * w, c0 + v * w, c0 - u * w, c0 - v * w];
        for k in 0..4 {
            let (r0, r1) = (ring[k], ring[(k + 1) % 4]);
            for (p, q, r) in [(a, r1, r0), (b, r0, r1)] {
                let n = (q - p).cross(r - p).normalize_or_zero();
                let rgb = match color {
                    Some(c) => c * (0.45 + 0.55 * n.dot(light).abs()),
                    None => Vec3::new(0.06, 0.04, 0.02),
                };
                let c = [rgb.x, rgb.y, rgb.z, 1.0];
                for x in [p, q, r] {
                    out.push(LineVertex { position: x.to_array(), color: c });
                }
            }
        }
    };
    for &(a, b, w, _) in &solids {
        emit(a, b, w, None);
    }
    for &(a, b, w, c) in &solids {
        emit(a, b, w, Some(c));
    }
}

/// The joint whose screen position is nearest `mouse` within `max_px` pixels.
/// `view_proj` maps world to clip space of a viewport at `viewport` (x, y, w, h).
pub fn pick_joint(
    markers: &[JointMarker],
    view_proj: Mat4,
    viewport: [f32; 4],
    mouse: Vec2,
    max_px: f32,
) -> Option<usize> {
    let [x, y, w, h] = viewport;
    let mut best: Option<(usize, f32)> = None;
    for (i, m) in markers.iter().enumerate() {
        let c = view_proj * m.position.extend(1.0);
        if c.w <= 0.0 {
            continue;
        }
        let ndc = c.truncate() / c.w;
        let screen = Vec2::new(x + (ndc.x + 1.0) * 0.5 * w, y + (1.0 - ndc.y) * 0.5 * h);
        let d = screen.distance(mouse);
        if d <= max_px && best.is_none_or(|(_, bd)| d < bd) {
            best = Some((i, d));
        }
    }
    best.map(|(i, _)| i)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::anim::pose;

    #[test]
    fn markers_include_leaf_joints_and_bones_to_parents() {
        let bytes = crate::assets::tentacle();
        let scene = crate::scene::import_slice(&bytes, "t.glb", None).unwrap();
        let mut globals = Vec::new();
        pose::global_matrices(&scene, &pose::rest_pose(&scene), &mut globals);
        let mut markers = Vec::new();
        joint_markers(&scene, &globals, &mut markers);
        assert_eq!(markers.len(), 4);
        // The root joint has no parent joint; the leaf (last) has a bone to the joint below.
        assert!(markers[0].parent.is_none());
        let leaf = &markers[3];
        assert_eq!(leaf.parent, Some(markers[2].position));
        assert!((leaf.position.y - 1.5).abs() < 1e-5, "{:?}", leaf.position);
        let mut lines = Vec::new();
        skeleton_lines(&markers, 1.0, Some((0, 3)), &mut lines);
        // The leaf gets a stub continuing its bone: straight up at rest.
        let tip = leaf.leaf_tip.expect("leaf stub");
        assert!((tip - leaf.position - Vec3::new(0.0, 0.5, 0.0)).length() < 1e-5, "{tip:?}");
        assert!(markers[..3].iter().all(|m| m.leaf_tip.is_none()));
        // 3 bones + 1 stub + 4 crosses of 3 lines, two vertices each.
        assert_eq!(lines.len(), (3 + 1 + 4 * 3) * 2);
    }

    #[test]
    fn picking_finds_the_nearest_joint_on_screen() {
        let m = |y: f32| JointMarker {
            skin: 0,
            joint: 0,
            node: 0,
            position: Vec3::new(0.0, y, 0.0),
            parent: None,
            leaf_tip: None,
        };
        let markers = vec![m(0.0), m(0.5)];
        // Orthographic-like identity: world y maps to NDC y.
        let vp = Mat4::IDENTITY;
        let viewport = [0.0, 0.0, 100.0, 100.0];
        assert_eq!(pick_joint(&markers, vp, viewport, Vec2::new(50.0, 26.0), 5.0), Some(1));
        assert_eq!(pick_joint(&markers, vp, viewport, Vec2::new(50.0, 49.0), 5.0), Some(0));
        assert_eq!(pick_joint(&markers, vp, viewport, Vec2::new(90.0, 90.0), 5.0), None);
    }
}
