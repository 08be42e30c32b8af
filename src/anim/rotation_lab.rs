//! The rotation lab: the lecture's "interpolating orientations" as plain data. Two
//! orientations are interpolated by every [`RotationBlend`] at `n` evenly spaced `t` in
//! `[0, 1]`, and for each method the lab reports what a person should see:
//!
//! - where the joint's three axes go (the columns of the method's 3×3 result: points on the
//!   unit sphere for rotations; for matrix and raw lerp the columns as they are, not
//!   normalized, so they dip inside the sphere);
//! - the rotation angle from the first orientation and the angular speed over `t` (finite
//!   differences: the angle between consecutive rotations over Δt): constant for slerp, not
//!   for nlerp;
//! - the determinant and the orthogonality error `‖MᵀM − I‖` (Frobenius) of the 3×3 result:
//!   0.5 and 0.5 halfway between the identity and 90° about X under matrix lerp;
//! - the angle between the method's rotation and slerp's at the same `t`.
//!
//! And for the gimbal: Euler angles in each order ([`crate::anim::euler`], intrinsic,
//! `XYZ` = Rx·Ry·Rz) and [`gimbal_lock`]. Everything is computed in f64 (the sampler's f32
//! formulas agree with these to ~1e-6; squad, which needs neighbour keys, is the sampler's
//! f32 squad over the two orientations as the only keys). No GPU, no UI: the viewer's panel
//! draws this.

use std::fmt;

use glam::{DMat3, DQuat, DVec3, DVec4, Quat};

use super::euler::{self, angle_between};
pub use super::euler::{Axis, Combined, EulerOrder, LostDof, gimbal_lock};
use super::sample::{self, RotationBlend};

/// Most samples of `t` one lab run takes.
pub const MAX_SAMPLES: usize = 100_000;

/// Why the lab cannot run.
#[derive(Clone, Debug, PartialEq)]
pub enum LabError {
    /// Orientation `which` ("a" or "b") is not a usable quaternion: zero or non-finite.
    NotARotation { which: &'static str, length: f64 },
    /// Fewer than 2 or more than [`MAX_SAMPLES`] samples.
    Samples(usize),
}

impl fmt::Display for LabError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LabError::NotARotation { which, length } => {
                write!(
                    f,
                    "rotation lab: orientation {which} is not a rotation (|q| = {length}; needs a finite, non-zero quaternion)"
                )
            }
            LabError::Samples(n) => write!(f, "rotation lab: {n} samples of t (needs 2 to {MAX_SAMPLES})"),
        }
    }
}

impl std::error::Error for LabError {}

/// What one blend gives at one `t`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interpolated {
    /// The 3×3 the renderer would use as the joint's linear part (before scale).
    pub matrix: DMat3,
    /// Its rotation: the matrix itself for the rotation blends, the normalized quaternion for
    /// raw lerp, the polar factor for matrix lerp.
    pub rotation: DQuat,
}

/// `b` or `−b`, whichever is on `a`'s side of the 4-sphere.
fn aligned(a: DQuat, b: DQuat) -> DVec4 {
    let b = DVec4::from(b);
    if DVec4::from(a).dot(b) < 0.0 { -b } else { b }
}

/// Shortest-arc slerp in f64, the textbook formula.
pub fn slerp(a: DQuat, b: DQuat, s: f64) -> DQuat {
    let (va, vb) = (DVec4::from(a), aligned(a, b));
    let omega = 2.0 * (va - vb).length().atan2((va + vb).length());
    if omega < 1e-9 {
        return DQuat::from_vec4(va.lerp(vb, s).normalize());
    }
    DQuat::from_vec4((va * ((1.0 - s) * omega).sin() + vb * (s * omega).sin()) / omega.sin())
}

/// The polar factor of `(1 − s)·R(a) + s·R(b)`: `R(a)·R_u(φ)` with `R(a)ᵀR(b) = R_u(θ)` and
/// φ = atan2(s sin θ, 1 − s + s cos θ) (see [`RotationBlend::Matrix`]).
pub fn matrix_lerp_rotation(a: DQuat, b: DQuat, s: f64) -> DQuat {
    let d = a.conjugate() * b;
    let d = if d.w < 0.0 { -d } else { d };
    let len = d.xyz().length();
    if len < 1e-15 {
        return a;
    }
    let theta = 2.0 * len.atan2(d.w);
    let phi = (s * theta.sin()).atan2(1.0 - s + s * theta.cos());
    a * DQuat::from_axis_angle(d.xyz() / len, phi)
}

/// Orientations `a` to `b` (unit) at `s` by `blend`, in f64.
pub fn interpolate(a: DQuat, b: DQuat, s: f64, blend: RotationBlend) -> Interpolated {
    let rotation_only = |q: DQuat| Interpolated { matrix: DMat3::from_quat(q), rotation: q };
    match blend {
        RotationBlend::Slerp => rotation_only(slerp(a, b, s)),
        RotationBlend::Nlerp => rotation_only(DQuat::from_vec4(DVec4::from(a).lerp(aligned(a, b), s).normalize())),
        RotationBlend::Lerp => {
            // What the renderer does with the raw quaternion: the usual formula, which no
            // longer gives a rotation.
            let raw = DQuat::from_vec4(DVec4::from(a).lerp(aligned(a, b), s));
            Interpolated { matrix: DMat3::from_quat(raw), rotation: raw.normalize() }
        }
        RotationBlend::Squad => {
            let keys = [a.as_quat(), b.as_quat()];
            rotation_only(sample::squad(&keys, 0, 1, s as f32).as_dquat().normalize())
        }
        RotationBlend::Matrix => Interpolated {
            matrix: DMat3::from_quat(a) * (1.0 - s) + DMat3::from_quat(b) * s,
            rotation: matrix_lerp_rotation(a, b, s),
        },
        RotationBlend::Euler(order) => rotation_only(euler::lerp(order, a, b, s)),
    }
}

/// `‖MᵀM − I‖`, Frobenius: 0 exactly for orthogonal matrices.
pub fn orthogonality_error(m: DMat3) -> f64 {
    let e = m.transpose() * m - DMat3::IDENTITY;
    [e.x_axis, e.y_axis, e.z_axis].iter().map(|c| c.length_squared()).sum::<f64>().sqrt()
}

/// One blend over the lab's `t` samples.
#[derive(Clone, Debug, PartialEq)]
pub struct MethodTrace {
    pub blend: RotationBlend,
    /// Per sample: the columns of the 3×3 result, i.e. where the joint's X, Y and Z axes go.
    pub axes: Vec<[DVec3; 3]>,
    /// Per sample: the angle (radians) from the first orientation to the result's rotation.
    pub angle: Vec<f64>,
    /// `n − 1` values, one per interval `[tᵢ, tᵢ₊₁]`: the angle between the two rotations
    /// over Δt (radians per unit t). Slerp's equals the total angle everywhere.
    pub angular_speed: Vec<f64>,
    /// Per sample: det of the 3×3 result (1 for rotations).
    pub det: Vec<f64>,
    /// Per sample: [`orthogonality_error`] of the 3×3 result.
    pub orthogonality_error: Vec<f64>,
    /// Per sample: the angle between this rotation and slerp's.
    pub off_slerp: Vec<f64>,
}

impl MethodTrace {
    /// Largest minus smallest angular speed: 0 for constant speed.
    pub fn speed_spread(&self) -> f64 {
        let (lo, hi) =
            self.angular_speed.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
        if self.angular_speed.is_empty() { 0.0 } else { hi - lo }
    }
}

/// A lab run: the two orientations, the samples of `t`, and one trace per method.
#[derive(Clone, Debug, PartialEq)]
pub struct Lab {
    pub a: DQuat,
    /// `b` as given (normalized); the methods take the shortest arc to it.
    pub b: DQuat,
    /// Angle of the rotation from `a` to `b`, in `[0, π]`.
    pub total_angle: f64,
    pub t: Vec<f64>,
    pub methods: Vec<MethodTrace>,
}

impl Lab {
    /// The trace of `blend`, if the run had it.
    pub fn trace(&self, blend: RotationBlend) -> Option<&MethodTrace> {
        self.methods.iter().find(|m| m.blend == blend)
    }
}

fn unit(q: Quat, which: &'static str) -> Result<DQuat, LabError> {
    let q = q.as_dquat();
    let length = q.length();
    if !length.is_finite() || length < 1e-9 {
        return Err(LabError::NotARotation { which, length });
    }
    Ok(q / length)
}

/// Interpolates `a` → `b` by every blend in `methods` (all of them: [`RotationBlend::ALL`]) at
/// `samples` evenly spaced `t` from 0 to 1 inclusive.
pub fn run(a: Quat, b: Quat, samples: usize, methods: &[RotationBlend]) -> Result<Lab, LabError> {
    let (a, b) = (unit(a, "a")?, unit(b, "b")?);
    if !(2..=MAX_SAMPLES).contains(&samples) {
        return Err(LabError::Samples(samples));
    }
    let t: Vec<f64> = (0..samples).map(|i| i as f64 / (samples - 1) as f64).collect();
    let reference: Vec<DQuat> = t.iter().map(|&s| slerp(a, b, s)).collect();
    let methods = methods
        .iter()
        .map(|&blend| {
            let at: Vec<Interpolated> = t.iter().map(|&s| interpolate(a, b, s, blend)).collect();
            let angular_speed = at
                .windows(2)
                .zip(t.windows(2))
                .map(|(p, s)| angle_between(p[0].rotation, p[1].rotation) / (s[1] - s[0]))
                .collect();
            MethodTrace {
                blend,
                axes: at.iter().map(|r| [r.matrix.x_axis, r.matrix.y_axis, r.matrix.z_axis]).collect(),
                angle: at.iter().map(|r| angle_between(a, r.rotation)).collect(),
                angular_speed,
                det: at.iter().map(|r| r.matrix.determinant()).collect(),
                orthogonality_error: at.iter().map(|r| orthogonality_error(r.matrix)).collect(),
                off_slerp: at.iter().zip(&reference).map(|(r, s)| angle_between(r.rotation, *s)).collect(),
            }
        })
        .collect();
    Ok(Lab { a, b, total_angle: angle_between(a, b), t, methods })
}

/// The gimbal of one orientation in one order: its Euler angles (radians, see
/// [`crate::anim::euler`]) and whether they are locked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gimbal {
    pub order: EulerOrder,
    pub angles: [f64; 3],
    pub lock: Option<LostDof>,
}

impl Gimbal {
    /// The gimbal of `q` in `order`, locked when the middle angle is within `tolerance` radians
    /// of ±90°.
    pub fn of(q: DQuat, order: EulerOrder, tolerance: f64) -> Self {
        Self::from_angles(order, euler::from_quat(order, q), tolerance)
    }

    /// The gimbal at the given angles (kept as given, not re-decomposed).
    pub fn from_angles(order: EulerOrder, angles: [f64; 3], tolerance: f64) -> Self {
        Self { order, angles, lock: gimbal_lock(order, angles, tolerance) }
    }

    /// Ring `ring` (0 = first axis) set to `angle`, the other two angles unchanged: what a drag
    /// on that ring does. `ring` past 2 changes nothing.
    pub fn with_angle(&self, ring: usize, angle: f64, tolerance: f64) -> Self {
        let mut angles = self.angles;
        if let Some(a) = angles.get_mut(ring) {
            *a = angle;
        }
        Self::from_angles(self.order, angles, tolerance)
    }

    /// The orientation these angles make.
    pub fn rotation(&self) -> DQuat {
        euler::to_quat(self.order, self.angles)
    }
}

/// Euler angles of `q` in every order.
pub fn euler_angles(q: DQuat) -> [(EulerOrder, [f64; 3]); 6] {
    EulerOrder::ALL.map(|o| (o, euler::from_quat(o, q)))
}

#[cfg(test)]
mod tests {
    use std::f64::consts::FRAC_PI_2;

    use super::*;
    use crate::anim::sample::{SampleContext, sample_clip, sample_clip_linear};
    use crate::anim::{Clip, Interpolation, Keys, Property, Track};
    use crate::scene::Transform;

    type M = [[f64; 3]; 3];

    /// Rows m[r][c]; column vectors, right-handed.
    fn rot_x(t: f64) -> M {
        let (s, c) = t.sin_cos();
        [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
    }
    fn rot_y(t: f64) -> M {
        let (s, c) = t.sin_cos();
        [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
    }
    fn rot_z(t: f64) -> M {
        let (s, c) = t.sin_cos();
        [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    }
    fn mul(a: M, b: M) -> M {
        std::array::from_fn(|r| std::array::from_fn(|c| (0..3).map(|k| a[r][k] * b[k][c]).sum()))
    }
    fn transpose(a: M) -> M {
        std::array::from_fn(|r| std::array::from_fn(|c| a[c][r]))
    }
    /// Rotation angle of a rotation matrix, from its trace.
    fn angle_of(m: M) -> f64 {
        ((m[0][0] + m[1][1] + m[2][2] - 1.0) / 2.0).clamp(-1.0, 1.0).acos()
    }
    /// Rodrigues: rotation by `t` about unit `u`.
    fn rodrigues(u: [f64; 3], t: f64) -> M {
        let (s, c) = t.sin_cos();
        let k = [[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]];
        let k2 = mul(k, k);
        std::array::from_fn(|r| {
            std::array::from_fn(|col| (r == col) as u8 as f64 + s * k[r][col] + (1.0 - c) * k2[r][col])
        })
    }
    /// Halfway along the geodesic from `a` to `b` (both rotation matrices), by hand: the
    /// relative rotation's axis and angle, half of it.
    fn geodesic_mid(a: M, b: M) -> M {
        let r = mul(transpose(a), b);
        let theta = angle_of(r);
        let v = [r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]];
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        mul(a, rodrigues([v[0] / n, v[1] / n, v[2] / n], theta / 2.0))
    }
    fn quat_of(m: M) -> DQuat {
        DQuat::from_mat3(&DMat3::from_cols_array_2d(&transpose(m)))
    }
    fn mat_of(m: DMat3) -> M {
        std::array::from_fn(|r| std::array::from_fn(|c| m.col(c)[r]))
    }

    #[test]
    fn matrix_lerp_halfway_to_90_degrees_about_x_is_the_lectures_matrix() {
        // The lecture writes [[1,0,0],[0,.5,.5],[0,−.5,.5]] with row vectors (v' = v·M), so
        // its rows are our (glam's, column-vector) columns: X stays, Y goes to (0, .5, .5), Z
        // to (0, −.5, .5). By hand: ½·I + ½·Rx(90°), whose columns are exactly those.
        let lecture_columns = [[1.0, 0.0, 0.0], [0.0, 0.5, 0.5], [0.0, -0.5, 0.5]];
        let (a, b) = (Quat::IDENTITY, Quat::from_rotation_x(std::f32::consts::FRAC_PI_2));
        let lab = run(a, b, 3, &[RotationBlend::Matrix]).unwrap();
        let tr = lab.trace(RotationBlend::Matrix).unwrap();
        for (c, want) in lecture_columns.iter().enumerate() {
            assert!(
                (tr.axes[1][c] - DVec3::from_array(*want)).abs().max_element() < 1e-7,
                "column {c}: {}",
                tr.axes[1][c]
            );
        }
        assert!((tr.det[1] - 0.5).abs() < 1e-7, "det {}", tr.det[1]);
        // MᵀM − I = diag(0, −½, −½): Frobenius norm √½.
        assert!((tr.orthogonality_error[1] - 0.5f64.sqrt()).abs() < 1e-7);
        assert!((tr.det[0] - 1.0).abs() < 1e-7 && (tr.det[2] - 1.0).abs() < 1e-7);

        // The sampler (f32) writes the same matrix for a LINEAR track with these two keys.
        let clip = Clip {
            name: "x90".into(),
            duration: 1.0,
            tracks: vec![Track {
                node: 0,
                property: Property::Rotation,
                interpolation: Interpolation::Linear,
                times: vec![0.0, 1.0],
                keys: Keys::Quat(vec![a, b]),
            }],
        };
        let (mut local, mut linear) = (vec![Transform::IDENTITY], vec![None]);
        sample_clip_linear(&clip, 0.5, &mut SampleContext::new(&clip), RotationBlend::Matrix, &mut local, &mut linear);
        let m = linear[0].expect("matrix lerp between two keys writes a 3×3");
        for (c, want) in lecture_columns.iter().enumerate() {
            assert!((m.col(c).as_dvec3() - DVec3::from_array(*want)).abs().max_element() < 1e-6, "f32 column {c}");
        }
        assert!((m.determinant() - 0.5).abs() < 1e-6);
        // At a key the track is held: no 3×3, the key's rotation.
        sample_clip_linear(&clip, 1.0, &mut SampleContext::new(&clip), RotationBlend::Matrix, &mut local, &mut linear);
        assert_eq!((linear[0], local[0].rotation), (None, b));
    }

    #[test]
    fn euler_lerp_in_xyz_is_off_slerp_by_the_angle_computed_by_hand() {
        let (ea, eb) = ([0.3, 0.5, -0.2], [1.4, -0.6, 1.1]);
        let xyz = |e: [f64; 3]| mul(mul(rot_x(e[0]), rot_y(e[1])), rot_z(e[2]));
        let (ma, mb) = (xyz(ea), xyz(eb));
        // Euler lerp at ½ moves each angle halfway (the differences are under π); slerp at ½
        // is the geodesic midpoint. The angle between them, from the trace:
        let euler_mid = xyz([(ea[0] + eb[0]) / 2.0, (ea[1] + eb[1]) / 2.0, (ea[2] + eb[2]) / 2.0]);
        let expected = angle_of(mul(transpose(euler_mid), geodesic_mid(ma, mb)));
        assert!(expected > 0.05, "the example must separate them: {expected}");
        let (a, b) = (quat_of(ma), quat_of(mb));
        let blend = RotationBlend::Euler(EulerOrder::Xyz);
        let lab = run(a.as_quat(), b.as_quat(), 5, &[blend]).unwrap();
        let got = lab.trace(blend).unwrap().off_slerp[2];
        // f32 inputs: the quaternions were rounded once.
        assert!((got - expected).abs() < 1e-6, "lab says {got}, by hand {expected}");
        // And the sampler's f32 Euler lerp against its slerp.
        let (qa, qb) = (a.as_quat(), b.as_quat());
        let f = sample::euler_lerp(EulerOrder::Xyz, qa, qb, 0.5).as_dquat();
        let s = sample::slerp(qa, qb, 0.5).as_dquat();
        assert!((angle_between(f, s) - expected).abs() < 1e-5, "sampler: {}", angle_between(f, s));
        // At the ends they agree.
        assert!(lab.methods[0].off_slerp[0] < 1e-6 && lab.methods[0].off_slerp[4] < 1e-6);
    }

    #[test]
    fn slerp_turns_at_constant_speed_and_nlerp_does_not() {
        let a = Quat::from_axis_angle(glam::Vec3::new(1.0, 2.0, 3.0).normalize(), 0.3);
        let b = Quat::from_axis_angle(glam::Vec3::new(-2.0, 0.5, 1.0).normalize(), 2.5);
        let lab = run(a, b, 201, &RotationBlend::ALL).unwrap();
        let slerp = lab.trace(RotationBlend::Slerp).unwrap();
        assert!(slerp.speed_spread() < 1e-6, "slerp's speed varies by {}", slerp.speed_spread());
        assert!((slerp.angular_speed[0] - lab.total_angle).abs() < 1e-6);
        let nlerp = lab.trace(RotationBlend::Nlerp).unwrap();
        assert!(nlerp.speed_spread() > 1e-2, "nlerp's speed varies by only {}", nlerp.speed_spread());
        // Nlerp is fastest in the middle of the arc.
        let mid = nlerp.angular_speed.len() / 2;
        assert!(nlerp.angular_speed[mid] > nlerp.angular_speed[0]);
        // Every rotation blend stays on the sphere; matrix and raw lerp do not.
        for tr in &lab.methods {
            let worst = tr.orthogonality_error.iter().fold(0.0f64, |m, &e| m.max(e));
            let flawed = matches!(tr.blend, RotationBlend::Matrix | RotationBlend::Lerp);
            assert_eq!(worst > 1e-3, flawed, "{:?}: orthogonality error {worst}", tr.blend);
            assert!(tr.angle[0] < 1e-6 && (tr.angle[200] - lab.total_angle).abs() < 1e-5, "{:?} ends", tr.blend);
        }
    }

    #[test]
    fn the_lab_agrees_with_the_sampler_for_every_blend() {
        let (a, b) = (Quat::from_rotation_y(0.4) * Quat::from_rotation_x(-0.3), Quat::from_rotation_z(2.0));
        let clip = Clip {
            name: "ab".into(),
            duration: 1.0,
            tracks: vec![Track {
                node: 0,
                property: Property::Rotation,
                interpolation: Interpolation::Linear,
                times: vec![0.0, 1.0],
                keys: Keys::Quat(vec![a, b]),
            }],
        };
        let lab = run(a, b, 9, &RotationBlend::ALL).unwrap();
        for tr in &lab.methods {
            for (i, &t) in lab.t.iter().enumerate() {
                let (mut local, mut linear) = (vec![Transform::IDENTITY], vec![None]);
                let ctx = &mut SampleContext::new(&clip);
                sample_clip_linear(&clip, t as f32, ctx, tr.blend, &mut local, &mut linear);
                let m = linear[0].map_or_else(|| local[0].to_mat4(), glam::Mat4::from_mat3);
                let cols = [m.x_axis.truncate(), m.y_axis.truncate(), m.z_axis.truncate()];
                for (c, (col, lab_col)) in cols.iter().zip(tr.axes[i]).enumerate() {
                    let err = (col.as_dvec3() - lab_col).abs().max_element();
                    assert!(err < 2e-6, "{:?} t={t} column {c}: sampler {col} lab {lab_col}", tr.blend);
                }
                // The plain sampler's rotation is the lab's rotation part.
                let mut plain = vec![Transform::IDENTITY];
                sample_clip(&clip, t as f32, &mut SampleContext::new(&clip), tr.blend, &mut plain);
                let rot = plain[0].rotation.as_dquat();
                let off = angle_between(rot.normalize(), interpolate(lab.a, lab.b, t, tr.blend).rotation);
                assert!(off < 1e-5, "{:?} t={t}: rotation off by {off}", tr.blend);
            }
        }
    }

    #[test]
    fn matrix_lerp_rotation_part_is_the_polar_factor() {
        // M = R·S with S symmetric positive definite: check RᵀM is symmetric with positive
        // eigenvalues along and across the axis.
        let (a, b) = (DQuat::from_rotation_z(0.3), DQuat::from_axis_angle(DVec3::new(1.0, 1.0, 0.0).normalize(), 2.0));
        for s in [0.1, 0.5, 0.9] {
            let r = interpolate(a, b, s, RotationBlend::Matrix);
            let stretch = mat_of(DMat3::from_quat(r.rotation).transpose() * r.matrix);
            for (i, row) in stretch.iter().enumerate() {
                for (j, v) in row.iter().enumerate() {
                    assert!((v - stretch[j][i]).abs() < 1e-12, "s={s}: not symmetric");
                }
                assert!(row[i] > 0.0);
            }
        }
    }

    #[test]
    fn gimbal_rings_lock_at_90_degrees_and_a_drag_changes_one_angle() {
        let tol = 1e-4;
        let g = Gimbal::from_angles(EulerOrder::Xyz, [0.2, 0.5, -0.1], tol);
        assert!(g.lock.is_none());
        let dragged = g.with_angle(1, FRAC_PI_2, tol);
        assert_eq!(dragged.angles, [0.2, FRAC_PI_2, -0.1]);
        let lost = dragged.lock.expect("middle ring at 90° locks");
        assert_eq!(lost.coincident, (Axis::X, Axis::Z));
        assert!(dragged.with_angle(1, FRAC_PI_2 - 2.0 * tol, tol).lock.is_none());
        // The gimbal of an orientation recomposes to it, in every order.
        let q = DQuat::from_axis_angle(DVec3::new(0.3, -0.8, 0.5).normalize(), 2.2);
        for (order, angles) in euler_angles(q) {
            assert!(angle_between(Gimbal::from_angles(order, angles, tol).rotation(), q) < 1e-9, "{order}");
            assert!(angle_between(Gimbal::of(q, order, tol).rotation(), q) < 1e-9);
        }
    }

    #[test]
    fn bad_input_gets_a_clear_error() {
        let z = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0);
        let e = run(Quat::IDENTITY, z, 10, &RotationBlend::ALL).unwrap_err();
        assert!(e.to_string().contains("orientation b is not a rotation"), "{e}");
        let e = run(Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0), Quat::IDENTITY, 10, &RotationBlend::ALL).unwrap_err();
        assert!(e.to_string().contains("orientation a"), "{e}");
        assert_eq!(run(Quat::IDENTITY, Quat::IDENTITY, 1, &[]).unwrap_err(), LabError::Samples(1));
        // Opposite orientations: matrix lerp is singular halfway, and still no NaN.
        let lab = run(Quat::IDENTITY, Quat::from_rotation_y(std::f32::consts::PI), 3, &RotationBlend::ALL).unwrap();
        for tr in &lab.methods {
            assert!(tr.det.iter().chain(&tr.angle).chain(&tr.angular_speed).all(|v| v.is_finite()), "{:?}", tr.blend);
        }
    }
}
