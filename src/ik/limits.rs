//! Joint limits and their projection: a limit keeps a joint's local rotation, measured from a
//! reference rotation, inside a set, and [`JointLimit::project`] returns the nearest rotation
//! in it (swing–twist decomposition about the limit's axis).
//!
//! With `r = reference⁻¹ · rotation`, the deviation in the reference frame:
//! * **hinge**: `r` must be a turn about `axis` by an angle in `min..=max`;
//! * **ball**: `r = swing · twist`, the twist about `axis` within `twist_min..=twist_max` and
//!   the swing (which moves `axis`) at most `swing_max` radians.

use glam::{DQuat, DVec3, Quat, Vec3};

/// The kind of a joint's limit; angles in radians, axes in the reference frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LimitKind {
    /// One degree of freedom: a turn about `axis` between `min` and `max`.
    Hinge { axis: Vec3, min: f32, max: f32 },
    /// A swing cone around `axis` (half angle `swing_max`) and a twist range about it.
    Ball { axis: Vec3, swing_max: f32, twist_min: f32, twist_max: f32 },
}

/// A limit on one joint's local rotation, relative to `reference` (e.g. its rest rotation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimit {
    pub reference: Quat,
    pub kind: LimitKind,
}

/// `q` split as `swing · twist` with the twist about unit `axis`: returns (swing, twist
/// angle in −π..π).
pub fn swing_twist(q: DQuat, axis: DVec3) -> (DQuat, f64) {
    let q = if q.w < 0.0 { -q } else { q };
    let p = axis * axis.dot(DVec3::new(q.x, q.y, q.z));
    let twist = DQuat::from_xyzw(p.x, p.y, p.z, q.w);
    let len = twist.length();
    if len < 1e-12 {
        // A half turn perpendicular to the axis: all swing.
        return (q, 0.0);
    }
    let twist = twist / len;
    let angle = 2.0 * f64::atan2(DVec3::new(twist.x, twist.y, twist.z).dot(axis), twist.w);
    let angle = if angle > std::f64::consts::PI { angle - std::f64::consts::TAU } else { angle };
    (q * twist.conjugate(), angle)
}

impl JointLimit {
    /// The rotation nearest `rotation` that the limit allows (f64 in, f64 out).
    pub fn project(&self, rotation: DQuat) -> DQuat {
        let reference = self.reference.as_dquat();
        let r = reference.conjugate() * rotation;
        let r = match self.kind {
            LimitKind::Hinge { axis, min, max } => {
                let axis = axis.as_dvec3().normalize();
                let (_, angle) = swing_twist(r, axis);
                DQuat::from_axis_angle(axis, angle.clamp(min as f64, max as f64))
            }
            LimitKind::Ball { axis, swing_max, twist_min, twist_max } => {
                let axis = axis.as_dvec3().normalize();
                let (swing, angle) = swing_twist(r, axis);
                let twist = DQuat::from_axis_angle(axis, angle.clamp(twist_min as f64, twist_max as f64));
                let swing = if swing.w < 0.0 { -swing } else { swing };
                let swing_angle = 2.0 * swing.w.clamp(-1.0, 1.0).acos();
                let swing = if swing_angle > swing_max as f64 {
                    let v = DVec3::new(swing.x, swing.y, swing.z);
                    let dir = v.try_normalize().unwrap_or(axis.any_orthonormal_vector());
                    DQuat::from_axis_angle(dir, swing_max as f64)
                } else {
                    swing
                };
                swing * twist
            }
        };
        (reference * r).normalize()
    }

    /// Whether `rotation` is inside the limit, within `tol` radians.
    pub fn contains(&self, rotation: DQuat, tol: f64) -> bool {
        let p = self.project(rotation);
        p.dot(rotation).abs().min(1.0).acos() * 2.0 <= tol
    }

    /// Checks the limit's numbers: finite, a non-zero axis, min ≤ max, a swing in 0…π.
    pub fn validate(&self, joint: usize) -> Result<(), super::IkError> {
        let bad = |what: &str| Err(super::IkError::Mismatch(format!("joint {joint}: limit {what}")));
        if !self.reference.is_finite() || self.reference.length_squared() < 1e-12 {
            return bad("reference rotation is not a finite non-zero quaternion");
        }
        match self.kind {
            LimitKind::Hinge { axis, min, max } => {
                super::check_direction(&format!("joint {joint}: hinge axis"), axis)?;
                if !(min.is_finite() && max.is_finite() && min <= max) {
                    return bad(&format!("hinge range {min}..{max} is not a finite min ≤ max"));
                }
            }
            LimitKind::Ball { axis, swing_max, twist_min, twist_max } => {
                super::check_direction(&format!("joint {joint}: ball axis"), axis)?;
                if !(0.0..=std::f32::consts::PI).contains(&swing_max) {
                    return bad(&format!("swing cone {swing_max} is outside 0…π"));
                }
                if !(twist_min.is_finite() && twist_max.is_finite() && twist_min <= twist_max) {
                    return bad(&format!("twist range {twist_min}..{twist_max} is not a finite min ≤ max"));
                }
            }
        }
        Ok(())
    }
}
