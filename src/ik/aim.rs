//! Aim / look-at, after ozz-animation's IKAimJob: turn a joint so that a ray fixed in its frame
//! (from `offset` along `forward`, the eyes) passes through a target, then about the target
//! direction so its `up` axis leans toward a pole vector. [`AimChainJob`] spreads the same
//! turn over a chain (spine, neck, head), each joint taking an equal share of what is left and
//! the last one finishing it.

use glam::{Mat4, Quat, Vec3, Vec3A};

use super::{IkError, check_direction, check_finite, check_unit};
use crate::scene::Transform;

/// Inputs of one aim solve. `forward`, `up` and `offset` are in the joint's frame; the
/// target and the pole in the global matrices' space.
#[derive(Clone, Copy, Debug)]
pub struct AimJob {
    /// The joint's global matrix.
    pub joint: Mat4,
    pub target: Vec3,
    pub forward: Vec3,
    pub up: Vec3,
    /// Direction the up axis should lean toward (world).
    pub pole: Vec3,
    /// Where the ray starts, in the joint's frame (the eyes, for a head).
    pub offset: Vec3,
    /// Extra turn about the aim direction, radians.
    pub twist: f32,
    pub weight: f32,
}

impl Default for AimJob {
    fn default() -> Self {
        Self {
            joint: Mat4::IDENTITY,
            target: Vec3::Z,
            forward: Vec3::Z,
            up: Vec3::Y,
            pole: Vec3::Y,
            offset: Vec3::ZERO,
            twist: 0.0,
            weight: 1.0,
        }
    }
}

/// The result: a correction of the joint's local rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AimOutput {
    pub correction: Quat,
    /// False when the target is inside the offset's sphere (the offset is then ignored) or
    /// the weight is below 1.
    pub reached: bool,
}

/// The shortest rotation from `u` to `v` (any lengths; antiparallel: π about a perpendicular).
fn arc(u: Vec3A, v: Vec3A) -> Quat {
    let (Some(u), Some(v)) = (u.try_normalize(), v.try_normalize()) else { return Quat::IDENTITY };
    let d = u.dot(v);
    if d < -1.0 + 1e-6 {
        let a = u.any_orthonormal_vector();
        return Quat::from_xyzw(a.x, a.y, a.z, 0.0);
    }
    let w = if d < 0.0 { 0.5 * (u + v).length_squared() } else { 1.0 + d };
    let c = u.cross(v);
    Quat::from_xyzw(c.x, c.y, c.z, w).normalize()
}

impl AimJob {
    /// Checks the inputs: finite, non-zero forward, up and pole, weight in 0…1.
    pub fn validate(&self) -> Result<(), IkError> {
        if !self.joint.is_finite() {
            return Err(IkError::NotFinite { what: "aim joint matrix".into(), value: format!("{}", self.joint) });
        }
        check_finite("aim target", self.target)?;
        check_finite("aim offset", self.offset)?;
        check_direction("aim forward axis", self.forward)?;
        check_direction("aim up axis", self.up)?;
        check_direction("aim pole vector", self.pole)?;
        check_unit("aim weight", self.weight)?;
        if !self.twist.is_finite() {
            return Err(IkError::NotFinite { what: "aim twist angle".into(), value: self.twist.to_string() });
        }
        Ok(())
    }

    /// Validates, then solves.
    pub fn run(&self) -> Result<AimOutput, IkError> {
        self.validate()?;
        Ok(self.solve())
    }

    /// The solve on validated inputs. In the joint's frame: λ with |offset + λ·forward| =
    /// |target| makes the ray's point at the target's distance, which one shortest arc then
    /// turns onto the target.
    pub fn solve(&self) -> AimOutput {
        if self.weight <= 0.0 {
            return AimOutput { correction: Quat::IDENTITY, reached: false };
        }
        let inv = self.joint.inverse();
        let t = Vec3A::from(inv.transform_point3(self.target));
        let f = Vec3A::from(self.forward).normalize();
        let mut o = Vec3A::from(self.offset);
        let of = o.dot(f);
        let disc = of * of - o.length_squared() + t.length_squared();
        let reached = disc >= 0.0;
        if !reached {
            o = Vec3A::ZERO;
        }
        let lambda = if reached { -of + disc.sqrt() } else { t.length() };
        let r1 = arc(o + f * lambda, t);
        let mut c = r1;
        if let Some(a) = t.try_normalize() {
            let up = r1 * Vec3A::from(self.up);
            let pole = Vec3A::from(inv.transform_vector3(self.pole));
            let (pu, pp) = (up - a * a.dot(up), pole - a * a.dot(pole));
            if pu.length_squared() > 1e-12 && pp.length_squared() > 1e-12 {
                // About the aim direction exactly, so the aim stays on the target.
                let angle = a.dot(pu.cross(pp)).atan2(pu.dot(pp));
                c = Quat::from_axis_angle(a.into(), angle) * c;
            }
            if self.twist != 0.0 {
                c = Quat::from_axis_angle(a.into(), self.twist) * c;
            }
        }
        if self.weight < 1.0 {
            let q = if c.w < 0.0 { -c } else { c };
            c = Quat::IDENTITY.lerp(q, self.weight).normalize();
        }
        AimOutput { correction: c, reached: reached && self.weight >= 1.0 }
    }
}

/// Aim spread over a chain: `locals` root first (spine … head), each joint the child of the
/// one before; the ray (`offset`, `forward`, `up`) is in the last joint's frame.
#[derive(Clone, Copy, Debug)]
pub struct AimChainJob<'a> {
    /// Global matrix of the first joint's parent.
    pub base: Mat4,
    pub locals: &'a [Transform],
    pub target: Vec3,
    pub forward: Vec3,
    pub up: Vec3,
    pub pole: Vec3,
    pub offset: Vec3,
    /// Scales every joint's share (1: the last joint ends on the target).
    pub weight: f32,
}

impl AimChainJob<'_> {
    /// Validates, then turns the joints root first, joint i of n taking 1/(n − i) of the turn
    /// that is still missing (so the shares are equal and the last one completes it). Writes
    /// the new locals to `out` and returns whether the last aim reached the target.
    pub fn run(&self, out: &mut [Transform]) -> Result<bool, IkError> {
        if self.locals.is_empty() {
            return Err(IkError::NotAChain("the aim chain has no joints".into()));
        }
        if out.len() != self.locals.len() {
            return Err(IkError::Mismatch(format!("{} output locals for {} joints", out.len(), self.locals.len())));
        }
        if !self.base.is_finite() {
            return Err(IkError::NotFinite { what: "aim chain base".into(), value: format!("{}", self.base) });
        }
        let mut job = AimJob {
            target: self.target,
            forward: self.forward,
            up: self.up,
            pole: self.pole,
            offset: self.offset,
            weight: self.weight,
            ..AimJob::default()
        };
        job.validate()?;
        out.copy_from_slice(self.locals);
        let n = out.len();
        let mut globals = vec![Mat4::IDENTITY; n];
        let mut reached = false;
        for i in 0..n {
            let mut g = self.base;
            for (gl, t) in globals.iter_mut().zip(out.iter()) {
                g *= t.to_mat4();
                *gl = g;
            }
            let (head, joint) = (globals[n - 1], globals[i]);
            let inv = joint.inverse();
            job.joint = joint;
            job.offset = inv.transform_point3(head.transform_point3(self.offset));
            job.forward = inv.transform_vector3(head.transform_vector3(self.forward));
            job.up = inv.transform_vector3(head.transform_vector3(self.up));
            job.weight = self.weight / (n - i) as f32;
            let r = job.solve();
            out[i].rotation = (out[i].rotation * r.correction).normalize();
            reached = r.reached;
        }
        Ok(reached)
    }
}
