//! Inverse kinematics: solvers over a pose's locals and globals, in the style of
//! ozz-animation's jobs (plain data in, `validate()` then `run()`, no hidden state; whatever a
//! solver carries from frame to frame, the caller owns).
//!
//! * [`two_bone`]: the analytic shoulder–elbow–wrist solve (law of cosines, pole vector, mid
//!   axis, twist, soften, weight).
//! * [`aim`]: point a joint's forward axis at a target (look-at), and spread the turn over a
//!   chain (spine, neck, head).
//! * [`chain`]: CCD (Wang & Chen 1991) and FABRIK (Aristidou & Lasenby 2011) on a joint chain,
//!   with per-joint [`limits`].
//! * [`dls`]: "the real IK problem": several goals at once, minimizing the deviation from the
//!   clip's pose, damped least squares with Levenberg–Marquardt damping.
//! * [`layer`]: goals on a scene's pose, run after sampling and blending and before the skin
//!   stage.
//! * [`discover`]: hands, feet and head found from joint names.
//! * [`foot`]: feet on the ground: contacts ([`contact`]) locked where they landed, on a
//!   plane, a slope or the metaballs ([`ground`]), the pelvis lowered so both feet reach.
//! * [`bench`]: `sinew bench ik` (the peer's chains and targets, and a crowd).
//!
//! Conventions: glTF's (right-handed, column vectors, `parent * child`). A *correction* is a
//! rotation in a joint's own frame, applied as `local.rotation * correction`. Hot paths are
//! f32; the iterative solvers accumulate in f64 so that 20-joint chains reach 1e-4 of their
//! length and better.

pub mod aim;
pub mod bench;
pub mod chain;
pub mod contact;
pub mod discover;
pub mod dls;
pub mod foot;
pub mod ground;
pub mod layer;
pub mod limits;
pub mod packed;
pub mod two_bone;

use glam::{DQuat, DVec3, Vec3};

/// Why a job refused to run, naming the input at fault.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum IkError {
    /// A position, direction or number that is NaN or infinite.
    #[error("{what} is not finite ({value})")]
    NotFinite { what: String, value: String },
    /// A direction that has no length (a zero pole vector or axis).
    #[error("{what} has zero length")]
    ZeroLength { what: String },
    /// A weight or ratio outside its range.
    #[error("{what} = {value} is outside {range}")]
    OutOfRange { what: String, value: f32, range: &'static str },
    /// Joints that do not form a parent → child chain.
    #[error("not a chain: {0}")]
    NotAChain(String),
    /// A joint name that is not in the scene.
    #[error("no joint {name:?} in {scene}{hint}")]
    UnknownJoint { name: String, scene: String, hint: String },
    /// Inputs whose lengths disagree.
    #[error("{0}")]
    Mismatch(String),
}

/// Checks that every component of `v` is finite.
pub(crate) fn check_finite(what: &str, v: Vec3) -> Result<(), IkError> {
    if v.is_finite() { Ok(()) } else { Err(IkError::NotFinite { what: what.to_string(), value: format!("{v}") }) }
}

/// Checks that `v` is finite and not (nearly) zero.
pub(crate) fn check_direction(what: &str, v: Vec3) -> Result<(), IkError> {
    check_finite(what, v)?;
    if v.length_squared() < 1e-20 { Err(IkError::ZeroLength { what: what.to_string() }) } else { Ok(()) }
}

/// Checks `0 ≤ x ≤ 1`.
pub(crate) fn check_unit(what: &str, x: f32) -> Result<(), IkError> {
    if (0.0..=1.0).contains(&x) {
        Ok(())
    } else {
        Err(IkError::OutOfRange { what: what.to_string(), value: x, range: "0…1" })
    }
}

/// The shortest rotation taking direction `from` onto direction `to` (any lengths, f64).
/// Opposite directions turn by π about an axis perpendicular to `from`; a zero vector gives
/// the identity. One square root for both lengths and one to normalize: (a × b, |a||b| + a·b)
/// is a multiple of the unit quaternion.
pub fn arc_f64(from: DVec3, to: DVec3) -> DQuat {
    let (lf2, lt2) = (from.length_squared(), to.length_squared());
    if !(lf2 > 1e-300 && lt2 > 1e-300) {
        return DQuat::IDENTITY;
    }
    let ll = (lf2 * lt2).sqrt();
    let d = from.dot(to);
    if d < (-1.0 + 1e-15) * ll {
        return DQuat::from_axis_angle(from.normalize().any_orthonormal_vector(), std::f64::consts::PI);
    }
    let c = from.cross(to);
    // |a||b| + a·b cancels when the two are nearly opposite; |a × b|² / (|a||b| − a·b) is the
    // same number without the cancellation.
    let w = if d < 0.0 { c.length_squared() / (ll - d) } else { ll + d };
    DQuat::from_xyzw(c.x, c.y, c.z, w).normalize()
}
