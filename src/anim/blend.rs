//! Blending clip layers, as ozz-animation's BlendingJob does: every layer is a local pose with
//! a weight. Translations and scales are weighted sums; rotations are the weighted sum of the
//! layers' quaternions, each first flipped into the first layer's hemisphere, then normalized.
//! Where the weights add up to less than 1 the rest pose fills the remainder; where they add up
//! to more they are scaled to 1. Plain data in, plain data out.

use glam::{Quat, Vec3, Vec4};

use crate::scene::Transform;

/// One layer of a blend: a clip, the clip time it is sampled at, and its weight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Layer {
    pub clip: usize,
    pub time: f32,
    pub weight: f32,
}

/// A crossfade from one clip to another over `duration` seconds of playback.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crossfade {
    pub from: usize,
    /// Clip time of `from` (it keeps playing while it fades out).
    pub from_time: f32,
    pub duration: f32,
    /// Seconds since the fade began.
    pub elapsed: f32,
}

impl Crossfade {
    /// The incoming clip's weight: 0 at the start, 1 at the end, linear in between.
    pub fn weight(&self) -> f32 {
        if self.duration > 0.0 { (self.elapsed / self.duration).clamp(0.0, 1.0) } else { 1.0 }
    }

    pub fn done(&self) -> bool {
        self.weight() >= 1.0
    }
}

/// Blends `layers` (weight, local pose indexed by node) over `rest` into `out`. Non-finite
/// and negative weights count as 0; no layer with weight leaves the rest pose.
pub fn blend_poses(layers: &[(f32, &[Transform])], rest: &[Transform], out: &mut Vec<Transform>) {
    out.clear();
    out.extend_from_slice(rest);
    let weight = |w: f32| if w.is_finite() && w > 0.0 { w } else { 0.0 };
    let total: f32 = layers.iter().map(|(w, _)| weight(*w)).sum();
    if total <= 0.0 {
        return;
    }
    // One layer with all the weight is that pose, bit for bit (no renormalization).
    let mut live = layers.iter().filter(|(w, _)| weight(*w) > 0.0);
    if let (Some(&(w, pose)), None) = (live.next(), live.next())
        && w >= 1.0
    {
        for (o, p) in out.iter_mut().zip(pose) {
            *o = *p;
        }
        return;
    }
    // Above 1 the layers share the whole; below it the rest pose takes what is left.
    let (scale, rest_weight) = if total > 1.0 { (1.0 / total, 0.0) } else { (1.0, 1.0 - total) };
    for (node, o) in out.iter_mut().enumerate() {
        let r = rest[node];
        let mut t = r.translation * rest_weight;
        let mut s = r.scale * rest_weight;
        let mut q = Vec4::ZERO;
        // The hemisphere reference: the first layer that has weight.
        let mut reference: Option<Vec4> = None;
        for &(w, pose) in layers {
            let w = weight(w) * scale;
            if w == 0.0 {
                continue;
            }
            let p = pose.get(node).copied().unwrap_or(r);
            t += p.translation * w;
            s += p.scale * w;
            let v = Vec4::from(p.rotation);
            let refv = *reference.get_or_insert(v);
            q += if v.dot(refv) < 0.0 { -v } else { v } * w;
        }
        if rest_weight > 0.0 {
            let v = Vec4::from(r.rotation);
            let refv = reference.unwrap_or(v);
            q += if v.dot(refv) < 0.0 { -v } else { v } * rest_weight;
        }
        let len = q.length();
        o.translation = t;
        o.scale = if s.is_finite() { s } else { Vec3::ONE };
        // Opposite rotations of equal weight cancel: keep the first layer's.
        o.rotation = if len > 1e-6 && len.is_finite() {
            Quat::from_vec4(q / len)
        } else {
            reference.map_or(r.rotation, Quat::from_vec4)
        };
    }
}

/// `--blend CLIP:WEIGHT` as the command line writes it.
pub fn parse_blend_arg(s: &str) -> Result<(String, f32), String> {
    let (clip, weight) = s.rsplit_once(':').ok_or_else(|| format!("{s:?}: expected CLIP:WEIGHT"))?;
    let w: f32 = weight.parse().map_err(|_| format!("{s:?}: weight {weight:?} is not a number"))?;
    if clip.is_empty() || !w.is_finite() || w < 0.0 {
        return Err(format!("{s:?}: expected a clip and a weight ≥ 0"));
    }
    Ok((clip.to_string(), w))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tr(t: Vec3, q: Quat) -> Transform {
        Transform { translation: t, rotation: q, scale: Vec3::ONE }
    }

    #[test]
    fn weights_below_one_are_filled_by_the_rest_pose_and_above_one_normalized() {
        let rest = [tr(Vec3::ZERO, Quat::IDENTITY)];
        let a = [tr(Vec3::X * 2.0, Quat::IDENTITY)];
        let mut out = Vec::new();
        blend_poses(&[(0.25, &a)], &rest, &mut out);
        assert!((out[0].translation - Vec3::X * 0.5).length() < 1e-6, "{}", out[0].translation);
        blend_poses(&[(2.0, &a), (2.0, &rest)], &rest, &mut out);
        assert!((out[0].translation - Vec3::X).length() < 1e-6, "{}", out[0].translation);
        blend_poses(&[(0.0, &a), (f32::NAN, &a)], &rest, &mut out);
        assert_eq!(out[0], rest[0]);
    }

    #[test]
    fn rotations_are_sign_aligned_to_the_first_layer() {
        // The same rotation written as q and −q must blend to itself, not cancel.
        let q = Quat::from_rotation_y(1.0);
        let rest = [tr(Vec3::ZERO, Quat::IDENTITY)];
        let (a, b) = ([tr(Vec3::ZERO, q)], [tr(Vec3::ZERO, -q)]);
        let mut out = Vec::new();
        blend_poses(&[(0.5, &a), (0.5, &b)], &rest, &mut out);
        assert!(out[0].rotation.dot(q).abs() > 1.0 - 1e-6, "{:?}", out[0].rotation);
        assert!((out[0].rotation.length() - 1.0).abs() < 1e-6);
    }

    #[test]
    fn blend_arguments_parse_or_say_why_not() {
        assert_eq!(parse_blend_arg("Walk:0.25").unwrap(), ("Walk".to_string(), 0.25));
        assert_eq!(parse_blend_arg("a:b:1").unwrap(), ("a:b".to_string(), 1.0));
        assert!(
            parse_blend_arg("Walk").is_err()
                && parse_blend_arg("Walk:x").is_err()
                && parse_blend_arg("Walk:-1").is_err()
        );
    }
}
