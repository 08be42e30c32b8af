//! Blending clip layers, as ozz-animation's BlendingJob does: every layer is a local pose with
//! a weight. Translations and scales are weighted sums; rotations are the weighted sum of the
//! layers' quaternions, each first flipped into the first layer's hemisphere, then normalized.
//! Where the weights add up to less than 1 the rest pose fills the remainder; where they add up
//! to more they are scaled to 1. Layers sampled with matrix lerp also carry general 3×3 linear
//! parts, blended with the same weights ([`blend_linear`]). Plain data in, plain data out.

use glam::{Mat3, Quat, Vec3, Vec4};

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

/// How the layers' weights share a blend.
enum Shares {
    /// No layer has weight: the rest pose.
    Rest,
    /// One layer with weight ≥ 1 and no other: that layer as is.
    Only(usize),
    /// Every layer weighted by `weight(w) · scale`, the rest pose by `rest_weight`.
    Weighted { scale: f32, rest_weight: f32 },
}

/// A layer's weight as the blend counts it: non-finite and negative weights are 0.
fn weight(w: f32) -> f32 {
    if w.is_finite() && w > 0.0 { w } else { 0.0 }
}

fn shares(weights: impl Iterator<Item = f32> + Clone) -> Shares {
    let total: f32 = weights.clone().map(weight).sum();
    if total <= 0.0 {
        return Shares::Rest;
    }
    let mut live = weights.enumerate().filter(|(_, w)| weight(*w) > 0.0);
    if let (Some((i, w)), None) = (live.next(), live.next())
        && w >= 1.0
    {
        return Shares::Only(i);
    }
    // Above 1 the layers share the whole; below it the rest pose takes what is left.
    let (scale, rest_weight) = if total > 1.0 { (1.0 / total, 0.0) } else { (1.0, 1.0 - total) };
    Shares::Weighted { scale, rest_weight }
}

/// Blends `layers` (weight, local pose indexed by node) over `rest` into `out`. Non-finite
/// and negative weights count as 0; no layer with weight leaves the rest pose.
pub fn blend_poses(layers: &[(f32, &[Transform])], rest: &[Transform], out: &mut Vec<Transform>) {
    out.clear();
    out.extend_from_slice(rest);
    let (scale, rest_weight) = match shares(layers.iter().map(|l| l.0)) {
        Shares::Rest => return,
        // One layer with all the weight is that pose, bit for bit (no renormalization).
        Shares::Only(i) => {
            for (o, p) in out.iter_mut().zip(layers[i].1) {
                *o = *p;
            }
            return;
        }
        Shares::Weighted { scale, rest_weight } => (scale, rest_weight),
    };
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

/// One layer of [`blend_linear`]: weight, local pose, and the pose's general 3×3 linear parts
/// (indexed by node; `None` or missing: the rotation's matrix).
pub type LinearLayer<'a> = (f32, &'a [Transform], &'a [Option<Mat3>]);

/// The linear parts that go with [`blend_poses`]' result when some layers were sampled with
/// matrix lerp ([`crate::anim::sample::sample_clip_linear`]): for every node where a layer with
/// weight has a 3×3, the same weighted sum blend_poses takes of translations, over every
/// layer's 3×3 (its matrix, or its rotation's) and the rest rotation's; `None` elsewhere, so
/// the blended rotation stands. Matrices need no sign alignment: R(q) = R(−q).
pub fn blend_linear(layers: &[LinearLayer], rest: &[Transform], out: &mut Vec<Option<Mat3>>) {
    out.clear();
    out.resize(rest.len(), None);
    let (scale, rest_weight) = match shares(layers.iter().map(|l| l.0)) {
        Shares::Rest => return,
        Shares::Only(i) => {
            for (o, m) in out.iter_mut().zip(layers[i].2) {
                *o = *m;
            }
            return;
        }
        Shares::Weighted { scale, rest_weight } => (scale, rest_weight),
    };
    for (node, o) in out.iter_mut().enumerate() {
        if !layers.iter().any(|&(w, _, lin)| weight(w) > 0.0 && matches!(lin.get(node), Some(Some(_)))) {
            continue;
        }
        let r = rest[node];
        let mut m = Mat3::from_quat(r.rotation) * rest_weight;
        for &(w, pose, lin) in layers {
            let w = weight(w) * scale;
            if w == 0.0 {
                continue;
            }
            let own = lin.get(node).copied().flatten();
            m += own.unwrap_or_else(|| Mat3::from_quat(pose.get(node).map_or(r.rotation, |p| p.rotation))) * w;
        }
        *o = Some(m);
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

    #[test]
    fn linear_parts_blend_with_the_pose_weights() {
        let q = Quat::from_rotation_z(1.0);
        let rest = [tr(Vec3::ZERO, Quat::IDENTITY); 2];
        let (a, b) = ([tr(Vec3::ZERO, Quat::IDENTITY); 2], [tr(Vec3::ZERO, q); 2]);
        let m = Mat3::from_cols(Vec3::X * 0.5, Vec3::Y, Vec3::Z * 2.0);
        let lin_a = [Some(m), None];
        let mut out = Vec::new();
        // A layer of weight 1 alone: its linear parts as they are.
        blend_linear(&[(1.0, &a, &lin_a)], &rest, &mut out);
        assert_eq!(out, vec![Some(m), None]);
        // Half and half: ½·M + ½·R(q) where A has a 3×3; None where no layer has one.
        blend_linear(&[(0.5, &a, &lin_a), (0.5, &b, &[])], &rest, &mut out);
        let want = m * 0.5 + Mat3::from_quat(q) * 0.5;
        assert!(out[0].unwrap().abs_diff_eq(want, 1e-6) && out[1].is_none(), "{out:?}");
        // A quarter: the rest rotation fills three quarters.
        blend_linear(&[(0.25, &a, &lin_a)], &rest, &mut out);
        assert!(out[0].unwrap().abs_diff_eq(m * 0.25 + Mat3::IDENTITY * 0.75, 1e-6));
        // No weight: the rest pose, no 3×3.
        blend_linear(&[(0.0, &a, &lin_a)], &rest, &mut out);
        assert_eq!(out, vec![None, None]);
    }
}
