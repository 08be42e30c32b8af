//! Euler (Tait–Bryan) angles in the six orders, their decomposition, Euler-angle lerp, and
//! gimbal lock. Pure f64 math over glam's `DQuat`/`DMat3`.
//!
//! Conventions (one for the whole crate): right-handed, column vectors, glam's column-major
//! matrices. Order `XYZ` with angles `[a, b, c]` (radians) means
//!
//! ```text
//! R = Rx(a) · Ry(b) · Rz(c)
//! ```
//!
//! that is *intrinsic* rotations — first about X, then about the once-turned Y, then about the
//! twice-turned Z — which is the same as *extrinsic* rotations about the fixed Z, then Y, then
//! X. Angle `k` always belongs to the `k`-th letter of the order. The decomposition returns the
//! middle angle in `[−π/2, π/2]` and the others in `(−π, π]`; at gimbal lock (middle angle
//! ±90°, where only the first ± third angle is defined) it puts everything in the first angle
//! and returns a third angle of 0.

use std::f64::consts::{FRAC_PI_2, TAU};
use std::fmt;

use glam::{DMat3, DQuat, DVec3};

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
pub enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// The unit vector along the axis.
    pub fn unit(self) -> DVec3 {
        match self {
            Axis::X => DVec3::X,
            Axis::Y => DVec3::Y,
            Axis::Z => DVec3::Z,
        }
    }

    fn index(self) -> usize {
        self as usize
    }
}

impl fmt::Display for Axis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Axis::X => "X",
            Axis::Y => "Y",
            Axis::Z => "Z",
        })
    }
}

/// The six Tait–Bryan orders (three different axes). See the module doc for the convention.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, serde::Serialize)]
pub enum EulerOrder {
    /// `Rx(a)·Ry(b)·Rz(c)`.
    #[default]
    Xyz,
    /// `Rx(a)·Rz(b)·Ry(c)`.
    Xzy,
    /// `Ry(a)·Rx(b)·Rz(c)`.
    Yxz,
    /// `Ry(a)·Rz(b)·Rx(c)`.
    Yzx,
    /// `Rz(a)·Rx(b)·Ry(c)`.
    Zxy,
    /// `Rz(a)·Ry(b)·Rx(c)`: yaw–pitch–roll with Z up.
    Zyx,
}

impl EulerOrder {
    pub const ALL: [EulerOrder; 6] =
        [EulerOrder::Xyz, EulerOrder::Xzy, EulerOrder::Yxz, EulerOrder::Yzx, EulerOrder::Zxy, EulerOrder::Zyx];

    /// The three axes, first (outermost ring) to last.
    pub fn axes(self) -> [Axis; 3] {
        use Axis::*;
        match self {
            EulerOrder::Xyz => [X, Y, Z],
            EulerOrder::Xzy => [X, Z, Y],
            EulerOrder::Yxz => [Y, X, Z],
            EulerOrder::Yzx => [Y, Z, X],
            EulerOrder::Zxy => [Z, X, Y],
            EulerOrder::Zyx => [Z, Y, X],
        }
    }

    /// Lower-case letters, as the command line writes them: "xyz", "zyx", ...
    pub fn name(self) -> &'static str {
        match self {
            EulerOrder::Xyz => "xyz",
            EulerOrder::Xzy => "xzy",
            EulerOrder::Yxz => "yxz",
            EulerOrder::Yzx => "yzx",
            EulerOrder::Zxy => "zxy",
            EulerOrder::Zyx => "zyx",
        }
    }

    /// The order named by three letters (any case), e.g. "XYZ".
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|o| o.name().eq_ignore_ascii_case(s))
    }

    /// +1 for the cyclic orders (XYZ, YZX, ZXY), −1 for the others: `eᵢ × eⱼ = parity · eₖ`.
    fn parity(self) -> f64 {
        match self {
            EulerOrder::Xyz | EulerOrder::Yzx | EulerOrder::Zxy => 1.0,
            _ => -1.0,
        }
    }

    fn indices(self) -> [usize; 3] {
        self.axes().map(Axis::index)
    }
}

impl fmt::Display for EulerOrder {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [a, b, c] = self.axes();
        write!(f, "{a}{b}{c}")
    }
}

/// `x` wrapped into `[−π, π]`.
pub fn wrap_angle(x: f64) -> f64 {
    x - TAU * (x / TAU).round()
}

/// The rotation `R_first(a) · R_mid(b) · R_last(c)` for `angles = [a, b, c]`.
pub fn to_quat(order: EulerOrder, angles: [f64; 3]) -> DQuat {
    let [i, j, k] = order.axes();
    DQuat::from_axis_angle(i.unit(), angles[0])
        * DQuat::from_axis_angle(j.unit(), angles[1])
        * DQuat::from_axis_angle(k.unit(), angles[2])
}

/// The same rotation as a matrix.
pub fn to_matrix(order: EulerOrder, angles: [f64; 3]) -> DMat3 {
    DMat3::from_quat(to_quat(order, angles))
}

/// Below this |cos(middle angle)| the first and last angles are treated as one (the
/// decomposition's gimbal-lock branch). f64 entries are good to ~1e-16, so this only catches
/// the truly degenerate case.
const LOCK_COS: f64 = 1e-12;

/// Euler angles of the rotation matrix `m` in `order` (see the module doc for the ranges).
/// `m` should be a rotation; for other matrices the angles fit its entries as well as the
/// formulas allow.
pub fn from_matrix(order: EulerOrder, m: DMat3) -> [f64; 3] {
    let [i, j, k] = order.indices();
    let p = order.parity();
    // r(row, col): glam stores columns.
    let r = |row: usize, col: usize| m.col(col)[row];
    // R[i][k] = p·sin b; row i is (cos b cos c, ·, ·) up to signs, so its other two entries
    // give cos b.
    let cos_b = r(i, i).hypot(r(i, j));
    let b = (p * r(i, k)).atan2(cos_b);
    if cos_b > LOCK_COS {
        let a = (-p * r(j, k)).atan2(r(k, k));
        let c = (-p * r(i, j)).atan2(r(i, i));
        [a, b, c]
    } else {
        // Locked: R = R_i(a + p·sin b·c)·R_j(b), so column j is R_i(a')·e_j.
        let a = (p * r(k, j)).atan2(r(j, j));
        [a, b, 0.0]
    }
}

/// Euler angles of the unit quaternion `q` in `order` (normalized first).
pub fn from_quat(order: EulerOrder, q: DQuat) -> [f64; 3] {
    from_matrix(order, DMat3::from_quat(q.normalize()))
}

/// Euler-angle lerp from `a` (s = 0) to `b` (s = 1): both decomposed in `order`, each angle
/// moved by `s` times its difference wrapped into `[−π, π]` (the shorter way round, angle by
/// angle), then recomposed. A rotation, but neither the shortest path nor constant speed, and
/// wild near gimbal lock, where the decomposition of nearby orientations jumps.
pub fn lerp(order: EulerOrder, a: DQuat, b: DQuat, s: f64) -> DQuat {
    let (ea, eb) = (from_quat(order, a), from_quat(order, b));
    let angles = std::array::from_fn(|n| ea[n] + s * wrap_angle(eb[n] - ea[n]));
    to_quat(order, angles)
}

/// How the first and last angles act once they turn about the same line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Combined {
    /// The two axes point the same way: only `first + last` matters.
    Sum,
    /// They point opposite ways: only `first − last` matters.
    Difference,
}

/// What gimbal lock takes away: with the middle angle at ±90° the first and last rings lie on
/// one line, the three angles only span two directions of rotation, and no small change of
/// them turns the joint about `lost_axis`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LostDof {
    pub order: EulerOrder,
    /// The axis of the middle angle, the one at ±90°.
    pub middle: Axis,
    /// +1 at +90°, −1 at −90°.
    pub middle_sign: f64,
    /// The first and last axes, which now coincide.
    pub coincident: (Axis, Axis),
    pub combined: Combined,
    /// The direction (a unit vector in the frame the angles rotate from: the joint's parent)
    /// that the angles can no longer turn about: `R_first(a) · e_last`.
    pub lost_axis: DVec3,
}

impl LostDof {
    /// One sentence for the panel.
    pub fn describe(&self) -> String {
        let (f, l) = self.coincident;
        let op = if self.combined == Combined::Sum { '+' } else { '−' };
        let d = self.lost_axis;
        format!(
            "gimbal lock ({}, {} at {}90°): the {f} and {l} rings coincide, only {f} {op} {l} matters, \
             and no change of the angles turns about ({:.2}, {:.2}, {:.2}) — one degree of freedom is lost",
            self.order,
            self.middle,
            if self.middle_sign > 0.0 { '+' } else { '−' },
            d.x,
            d.y,
            d.z
        )
    }
}

/// Whether `angles` (radians, in `order`) are in gimbal lock: `Some` exactly when the middle
/// angle, wrapped into `[−π, π]`, is within `tolerance` radians of ±90°, i.e.
/// `| |b| − π/2 | ≤ tolerance`. Non-finite angles or a negative/non-finite tolerance give None.
pub fn gimbal_lock(order: EulerOrder, angles: [f64; 3], tolerance: f64) -> Option<LostDof> {
    if !angles.iter().all(|a| a.is_finite()) || tolerance.is_nan() || tolerance < 0.0 || tolerance.is_infinite() {
        return None;
    }
    let b = wrap_angle(angles[1]);
    if (b.abs() - FRAC_PI_2).abs() > tolerance {
        return None;
    }
    let [first, middle, last] = order.axes();
    let middle_sign = if b >= 0.0 { 1.0 } else { -1.0 };
    // R_j(±90°)·e_k = ±parity·e_i: the last axis lands on the first, same way or opposite.
    let combined = if order.parity() * middle_sign > 0.0 { Combined::Sum } else { Combined::Difference };
    // The angles' rotation directions are e_i, R_i(a)·e_j and ±e_i; the lost one is
    // perpendicular to both: R_i(a)·(e_i × e_j) ∥ R_i(a)·e_k.
    let lost_axis = DQuat::from_axis_angle(first.unit(), angles[0]) * last.unit();
    Some(LostDof { order, middle, middle_sign, coincident: (first, last), combined, lost_axis })
}

/// The angle (radians, in `[0, π]`) of the rotation taking `a` to `b`; sign-blind.
pub fn angle_between(a: DQuat, b: DQuat) -> f64 {
    let d = a.normalize().conjugate() * b.normalize();
    2.0 * d.xyz().length().atan2(d.w.abs())
}

#[cfg(test)]
mod tests {
    use std::f64::consts::PI;

    use super::*;

    /// Elementary rotation matrix written out by hand (column vectors, right-handed), rows
    /// as nested arrays: m[row][col].
    fn elementary(axis: Axis, t: f64) -> [[f64; 3]; 3] {
        let (s, c) = t.sin_cos();
        match axis {
            Axis::X => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
            Axis::Y => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
            Axis::Z => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
        }
    }

    fn mul(a: [[f64; 3]; 3], b: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
        std::array::from_fn(|r| std::array::from_fn(|c| (0..3).map(|k| a[r][k] * b[k][c]).sum()))
    }

    fn by_hand(order: EulerOrder, angles: [f64; 3]) -> [[f64; 3]; 3] {
        let [i, j, k] = order.axes();
        mul(mul(elementary(i, angles[0]), elementary(j, angles[1])), elementary(k, angles[2]))
    }

    fn close(m: DMat3, h: [[f64; 3]; 3], eps: f64) -> bool {
        (0..3).all(|r| (0..3).all(|c| (m.col(c)[r] - h[r][c]).abs() <= eps))
    }

    #[test]
    fn composition_is_the_product_of_elementary_rotations_in_order() {
        for order in EulerOrder::ALL {
            for angles in [[0.3, -0.7, 1.9], [2.5, 1.2, -3.0], [-1.0, 0.1, 0.4]] {
                assert!(close(to_matrix(order, angles), by_hand(order, angles), 1e-12), "{order} {angles:?}");
            }
        }
    }

    #[test]
    fn decomposition_round_trips_away_from_lock_and_recomposes_at_lock() {
        let mut seed = 11u64;
        let mut rnd = |lo: f64, hi: f64| {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            lo + (hi - lo) * ((seed >> 11) as f64 / (1u64 << 53) as f64)
        };
        for order in EulerOrder::ALL {
            for _ in 0..200 {
                let angles = [rnd(-3.1, 3.1), rnd(-1.5, 1.5), rnd(-3.1, 3.1)];
                let got = from_matrix(order, to_matrix(order, angles));
                for n in 0..3 {
                    assert!((got[n] - angles[n]).abs() < 1e-9, "{order} {angles:?} → {got:?}");
                }
            }
            // At ±90° the angles are not unique, but they must give the same rotation.
            for b in [FRAC_PI_2, -FRAC_PI_2] {
                let angles = [0.7, b, -0.4];
                let m = to_matrix(order, angles);
                let got = from_matrix(order, m);
                assert!(close(to_matrix(order, got), by_hand(order, angles), 1e-9), "{order} {angles:?} → {got:?}");
                assert!((got[1] - b).abs() < 1e-7);
            }
        }
    }

    #[test]
    fn euler_lerp_moves_every_angle_linearly_the_short_way() {
        let order = EulerOrder::Zyx;
        let (ea, eb) = ([3.0, 0.2, -0.5], [-3.0, -0.4, 0.5]);
        let (a, b) = (to_quat(order, ea), to_quat(order, eb));
        let mid = from_quat(order, lerp(order, a, b, 0.5));
        // The first angle goes 3.0 → 3.0 + 0.1416… (across ±π), not through 0.
        let first = wrap_angle(3.0 + 0.5 * (TAU - 6.0));
        assert!((wrap_angle(mid[0] - first)).abs() < 1e-9, "{mid:?}");
        assert!((mid[1] + 0.1).abs() < 1e-9 && mid[2].abs() < 1e-9, "{mid:?}");
        assert!(angle_between(lerp(order, a, b, 0.0), a) < 1e-9 && angle_between(lerp(order, a, b, 1.0), b) < 1e-9);
    }

    #[test]
    fn gimbal_lock_is_reported_exactly_within_the_tolerance_of_plus_minus_90_degrees() {
        let tol = 1e-3;
        for order in EulerOrder::ALL {
            for (b, expect) in [
                (FRAC_PI_2, true),
                (-FRAC_PI_2, true),
                (FRAC_PI_2 + 0.99 * tol, true),
                (FRAC_PI_2 - 0.99 * tol, true),
                (-FRAC_PI_2 + 0.99 * tol, true),
                (FRAC_PI_2 + 1.01 * tol, false),
                (FRAC_PI_2 - 1.01 * tol, false),
                (-FRAC_PI_2 - 1.01 * tol, false),
                (0.0, false),
                (1.0, false),
                (PI, false),
                (FRAC_PI_2 + TAU, true), // the same angle, wrapped
                (3.0 * FRAC_PI_2, true), // = −90°
            ] {
                assert_eq!(gimbal_lock(order, [0.3, b, 0.2], tol).is_some(), expect, "{order} b = {b}");
            }
            assert!(gimbal_lock(order, [f64::NAN, FRAC_PI_2, 0.0], tol).is_none());
            assert!(gimbal_lock(order, [0.0, FRAC_PI_2, 0.0], -1.0).is_none());
        }
    }

    #[test]
    fn the_lost_direction_is_the_one_the_angles_cannot_turn_about() {
        // Finite differences of R with respect to each angle span two directions at lock;
        // the reported axis must be perpendicular to all three, and the first and last
        // angle's directions must be the same line (signed as `combined` says).
        let h = 1e-6;
        for order in EulerOrder::ALL {
            for b in [FRAC_PI_2, -FRAC_PI_2] {
                let angles = [0.8, b, -0.3];
                let lost = gimbal_lock(order, angles, 1e-9).unwrap();
                let q = to_quat(order, angles);
                let omega = |n: usize| {
                    let mut e = angles;
                    e[n] += h;
                    let d = to_quat(order, e) * q.conjugate(); // world-frame angular step
                    let d = if d.w < 0.0 { -d } else { d };
                    d.xyz() * (2.0 / h)
                };
                let w: Vec<DVec3> = (0..3).map(omega).collect();
                for (n, v) in w.iter().enumerate() {
                    assert!(v.dot(lost.lost_axis).abs() < 1e-5, "{order} b={b}: angle {n} turns about the lost axis");
                }
                let same = w[0].dot(w[2]);
                assert!((same.abs() - 1.0).abs() < 1e-5, "{order} b={b}: first and last axes not on one line");
                let expect = if same > 0.0 { Combined::Sum } else { Combined::Difference };
                assert_eq!(lost.combined, expect, "{order} b={b}");
                assert_eq!(lost.coincident, (order.axes()[0], order.axes()[2]));
                assert!(lost.describe().contains("one degree of freedom is lost"));
            }
        }
    }

    #[test]
    fn orders_parse_and_print() {
        for o in EulerOrder::ALL {
            assert_eq!(EulerOrder::parse(o.name()), Some(o));
            assert_eq!(EulerOrder::parse(&o.to_string()), Some(o));
        }
        assert_eq!(EulerOrder::parse("xyx"), None);
    }
}
