//! Dual Quaternion Skinning (Kavan, Collins, Žára, O'Sullivan: "Geometric Skinning with
//! Approximate Dual Quaternion Blending", ACM TOG 27(4), 2008).
//!
//! Each joint matrix `M = [A | t]` is split into a rigid part, blended as dual quaternions, and a
//! non-rigid part `S` (scale, shear, reflection), blended linearly and applied first, as §4 of
//! the paper proposes: `A = R·S` with `R` the rotation of the polar decomposition of `A`.
//!
//! Per vertex, with influences `k` (slots with `w_k > 0`):
//!
//! 1. `S = Σ w_k S_k`, `p_s = S·p`, `n_s = sign(det S)·cofactor(S)·n` (see
//!    [`super::normal_matrix`]: outward through mirrors, as LBS);
//! 2. `b = Σ w_k σ_k q̂_k` with `σ_k = sign(dot(real_p, real_k))` for the pivot `p`, the
//!    heaviest influence (the first of equal weights) — the antipodality fix: `q̂` and `−q̂`
//!    are the same transform, blending must not mix them;
//! 3. `q̂ = b / |b.real|`, `p' = q̂(p_s)`, `n' = normalize(rotation of n_s by q̂.real)`.
//!
//! The GPU shader implements exactly these steps from [`GpuJointDq`] data.

use glam::{DMat3, DQuat, DVec3, Mat3, Mat4, Quat, Vec3, Vec4, Vec4Swizzles};

use crate::scene::Primitive;

/// A dual quaternion `real + ε·dual`; a rigid transform when `real` is a unit quaternion and
/// `dual · conj(real)` has zero scalar part.
///
/// From a rotation `q` and a translation `t`: `real = q`, `dual = ½·(t, 0)·q` (quaternion
/// product, `t` as a pure quaternion). A unit `(r, d)` maps a point `p` to
/// `p' = p + 2·r.xyz × (r.xyz × p + r.w·p) + 2·(r.w·d.xyz − d.w·r.xyz + r.xyz × d.xyz)`,
/// i.e. rotation by `r` followed by the translation `t = 2·d·conj(r)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DualQuat {
    pub real: Quat,
    pub dual: Quat,
}

impl Default for DualQuat {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl DualQuat {
    /// The identity transform.
    pub const IDENTITY: Self = Self { real: Quat::IDENTITY, dual: Quat::from_xyzw(0.0, 0.0, 0.0, 0.0) };

    /// Rotation `q` (unit) followed by translation `t`: `dual = ½·(t, 0)·q`.
    pub fn from_rotation_translation(q: Quat, t: Vec3) -> Self {
        Self { real: q, dual: Quat::from_xyzw(t.x, t.y, t.z, 0.0) * q * 0.5 }
    }

    /// The translation `2·dual·conj(real)` (vector part) of a unit dual quaternion.
    pub fn translation(&self) -> Vec3 {
        let (r, rw) = (self.real.xyz(), self.real.w);
        let (d, dw) = (self.dual.xyz(), self.dual.w);
        2.0 * (rw * d - dw * r + r.cross(d))
    }

    /// Rotates `v` by the unit `real` part: `v + 2·r.xyz × (r.xyz × v + r.w·v)`.
    pub fn rotate_vector3(&self, v: Vec3) -> Vec3 {
        let r = self.real.xyz();
        v + 2.0 * r.cross(r.cross(v) + self.real.w * v)
    }

    /// Transforms the point `p` by this unit dual quaternion (rotation, then translation).
    pub fn transform_point3(&self, p: Vec3) -> Vec3 {
        self.rotate_vector3(p) + self.translation()
    }
}

/// A joint matrix split for DQS: `M = [R·S | t]` with the rigid part `[R | t]` as `dq`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointDq {
    pub dq: DualQuat,
    /// `S = Rᵀ·A`: scale, shear and any reflection; identity (up to rounding) for rigid joints.
    pub scale: Mat3,
}

impl Default for JointDq {
    fn default() -> Self {
        Self::IDENTITY
    }
}

/// One joint as the GPU reads it (80 bytes). WGSL:
/// `struct JointDq { real: vec4<f32>, dual: vec4<f32>, scale: array<vec4<f32>, 3> }`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct GpuJointDq {
    /// Rotation quaternion `[x, y, z, w]`.
    pub real: [f32; 4],
    /// Dual part `[x, y, z, w]`.
    pub dual: [f32; 4],
    /// The three columns of `S`, each padded with `w = 0`.
    pub scale: [[f32; 4]; 3],
}

impl JointDq {
    /// The identity joint (used for out-of-range joint indices, as [`super::lbs`] does).
    pub const IDENTITY: Self = Self { dq: DualQuat::IDENTITY, scale: Mat3::IDENTITY };

    /// The GPU layout of this joint.
    pub fn to_gpu(&self) -> GpuJointDq {
        let col = |c: Vec3| [c.x, c.y, c.z, 0.0];
        GpuJointDq {
            real: self.dq.real.to_array(),
            dual: self.dq.dual.to_array(),
            scale: [col(self.scale.x_axis), col(self.scale.y_axis), col(self.scale.z_axis)],
        }
    }

    /// Applies the joint to a point: `R·(S·p) + t`, i.e. the matrix it was made from.
    pub fn transform_point3(&self, p: Vec3) -> Vec3 {
        self.dq.transform_point3(self.scale * p)
    }
}

/// Splits an affine joint matrix into [`JointDq`]: `A` (upper 3×3) `= R·S` with `R` the
/// rotation of the polar decomposition of `A` (of `A·diag(−1, 1, 1)` when `det A < 0`, so `R`
/// stays a rotation), `S = Rᵀ·A`, and `t` the translation column. The last row is ignored.
pub fn joint_dq(m: Mat4) -> JointDq {
    let a = Mat3::from_mat4(m).as_dmat3();
    let t = m.w_axis.xyz();
    let flip = a.determinant() < 0.0;
    // Negating one column makes the determinant positive; S keeps the reflection.
    let a_pos = if flip { DMat3::from_cols(-a.x_axis, a.y_axis, a.z_axis) } else { a };
    let r = polar_rotation(a_pos).unwrap_or_else(|| orthonormal_frame(a_pos));
    let q = DQuat::from_mat3(&r).normalize().as_quat().normalize();
    // S from the rotation actually stored, so that R·S reproduces A to rounding.
    let rq = DMat3::from_quat(q.as_dquat());
    let scale = (rq.transpose() * a).as_mat3();
    // The dual part `½·(t, 0)·q` in f64, then rounded once.
    let dq = q.as_dquat();
    let dual = (DQuat::from_xyzw(t.x as f64, t.y as f64, t.z as f64, 0.0) * dq * 0.5).as_quat();
    JointDq { dq: DualQuat { real: q, dual }, scale }
}

/// [`joint_dq`] of every palette matrix into `out` (cleared first).
pub fn joint_dqs(palette: &[Mat4], out: &mut Vec<JointDq>) {
    out.clear();
    out.extend(palette.iter().map(|&m| joint_dq(m)));
}

fn frobenius(m: DMat3) -> f64 {
    (m.x_axis.length_squared() + m.y_axis.length_squared() + m.z_axis.length_squared()).sqrt()
}

/// The orthogonal factor of the polar decomposition of `a` (`det a > 0`) by Higham's scaled
/// Newton iteration `X ← ½(γX + X⁻ᵀ/γ)`, in f64. `None` when `a` is (nearly) singular.
fn polar_rotation(a: DMat3) -> Option<DMat3> {
    let norm = frobenius(a);
    if !norm.is_finite() || a.determinant() <= 1e-12 * norm * norm * norm {
        return None;
    }
    let mut x = a;
    let mut scaled = true;
    for _ in 0..20 {
        let inv_t = x.inverse().transpose();
        // Frobenius-norm scaling speeds up strongly scaled matrices; near convergence γ ≈ 1
        // only adds rounding, so it is switched off there.
        let g = if scaled { (frobenius(inv_t) / frobenius(x)).sqrt() } else { 1.0 };
        let next = (x * g + inv_t * (1.0 / g)) * 0.5;
        let diff = frobenius(next - x);
        x = next;
        if diff < 1e-2 {
            scaled = false;
        }
        if diff <= 1e-14 {
            break;
        }
    }
    x.is_finite().then_some(x)
}

/// A rotation for a singular `a` (a joint scaled to zero along some axis): any rotation `R`
/// gives `R·(Rᵀ·A) = A`, so this only has to be sensible for blending. Gram–Schmidt on the
/// columns, longest first, completed to a right-handed frame.
fn orthonormal_frame(a: DMat3) -> DMat3 {
    let cols = [a.x_axis, a.y_axis, a.z_axis];
    let axes = [DVec3::X, DVec3::Y, DVec3::Z];
    let mut order = [0usize, 1, 2];
    order.sort_by(|&i, &j| cols[j].length_squared().total_cmp(&cols[i].length_squared()));
    let e0 = cols[order[0]].try_normalize().unwrap_or(axes[order[0]]);
    let e1 = [cols[order[1]], axes[order[1]]]
        .into_iter()
        .find_map(|c| (c - e0 * e0.dot(c)).try_normalize())
        .unwrap_or_else(|| e0.any_orthonormal_vector());
    let mut out = [DVec3::ZERO; 3];
    out[order[0]] = e0;
    out[order[1]] = e1;
    out[order[2]] = e0.cross(e1);
    let mut m = DMat3::from_cols(out[0], out[1], out[2]);
    if m.determinant() < 0.0 {
        out[order[2]] = -out[order[2]];
        m = DMat3::from_cols(out[0], out[1], out[2]);
    }
    m
}

/// One vertex through DQS: `joint_ids`/`weights` as in [`Primitive`], `p`/`n` in bind space.
/// `antipodality_fix = false` leaves out the sign correction (only for demonstrating why it
/// is needed). Returns the skinned position and unit normal.
#[inline(always)]
pub fn dqs_vertex(
    joints: &[JointDq],
    joint_ids: &[u16; 8],
    weights: &[f32; 8],
    p: Vec3,
    n: Vec3,
    antipodality_fix: bool,
) -> (Vec3, Vec3) {
    // The antipodality pivot is the heaviest influence (the first of equal ones): glTF does
    // not order weights, and a light pivot between two heavy joints would split them.
    let mut pivot: Option<(f32, usize)> = None;
    for (k, &w) in weights.iter().enumerate() {
        if w > 0.0 && pivot.is_none_or(|(best, _)| w > best) {
            pivot = Some((w, k));
        }
    }
    let Some((_, pk)) = pivot else {
        // No influence: the vertex follows the mesh node rigidly.
        return (p, n);
    };
    let joint = |k: usize| joints.get(joint_ids[k] as usize).unwrap_or(&JointDq::IDENTITY);
    let rp = Vec4::from(joint(pk).dq.real);
    let mut s = Mat3::ZERO;
    let mut real = Vec4::ZERO;
    let mut dual = Vec4::ZERO;
    for (k, &w) in weights.iter().enumerate() {
        if w > 0.0 {
            let j = joint(k);
            let (r, d) = (Vec4::from(j.dq.real), Vec4::from(j.dq.dual));
            let sw = if antipodality_fix && rp.dot(r) < 0.0 { -w } else { w };
            s += j.scale * w;
            real += r * sw;
            dual += d * sw;
        }
    }
    let ps = s * p;
    let ns = super::normal_matrix(s) * n;
    let len = real.length();
    // With the fix `dot(real, real_p) ≥ w_p > 0`, so `len > 0`; only the unfixed blend of
    // opposite quaternions can cancel, and then there is no rotation to apply.
    let dq = if len > 0.0 {
        DualQuat { real: Quat::from_vec4(real / len), dual: Quat::from_vec4(dual / len) }
    } else {
        DualQuat { real: Quat::IDENTITY, dual: Quat::from_xyzw(0.0, 0.0, 0.0, 0.0) }
    };
    let pos = dq.transform_point3(ps);
    let nrm = dq.rotate_vector3(ns).try_normalize().unwrap_or(n);
    (pos, nrm)
}

fn dqs_impl(
    input: super::SkinInput,
    joints: &[JointDq],
    positions: &mut Vec<Vec3>,
    normals: &mut Vec<Vec3>,
    antipodality_fix: bool,
) {
    if !super::begin_output(input, positions, normals) {
        return;
    }
    positions.reserve(input.positions.len());
    normals.reserve(input.positions.len());
    for (((p, n), ids), w) in input.positions.iter().zip(input.normals).zip(input.joints).zip(input.weights) {
        let (p, n) = dqs_vertex(joints, ids, w, *p, *n, antipodality_fix);
        positions.push(p);
        normals.push(n);
    }
}

/// Dual Quaternion Skinning of one primitive (same shape as [`super::lbs`]; `joints` from
/// [`joint_dqs`] of the palette). Vertices whose weights are all zero stay put; joint indices
/// past `joints` act as the identity joint.
pub fn dqs(prim: &Primitive, joints: &[JointDq], positions: &mut Vec<Vec3>, normals: &mut Vec<Vec3>) {
    dqs_impl(super::SkinInput::of(prim), joints, positions, normals, true);
}

/// [`dqs`] over slices.
pub fn dqs_input(input: super::SkinInput, joints: &[JointDq], positions: &mut Vec<Vec3>, normals: &mut Vec<Vec3>) {
    dqs_impl(input, joints, positions, normals, true);
}

/// [`dqs`] without the antipodality fix (every `σ_k = +1`): wrong whenever two influences'
/// quaternions lie in opposite hemispheres. Exists to show that the fix matters.
pub fn dqs_without_antipodality_fix(
    prim: &Primitive,
    joints: &[JointDq],
    positions: &mut Vec<Vec3>,
    normals: &mut Vec<Vec3>,
) {
    dqs_impl(super::SkinInput::of(prim), joints, positions, normals, false);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_round_trips_through_polar_decomposition() {
        let q = Quat::from_euler(glam::EulerRot::YXZ, 0.7, -1.2, 2.9);
        let j = joint_dq(Mat4::from_rotation_translation(q, Vec3::new(1.0, -2.0, 0.5)));
        assert!(j.dq.real.dot(q).abs() > 1.0 - 1e-6, "{:?} vs {q:?}", j.dq.real);
        assert!(j.scale.abs_diff_eq(Mat3::IDENTITY, 1e-6), "{:?}", j.scale);
        assert!(j.dq.translation().abs_diff_eq(Vec3::new(1.0, -2.0, 0.5), 1e-6));
    }

    #[test]
    fn reflection_and_singular_matrices_reproduce_the_matrix() {
        let q = Quat::from_rotation_x(0.4);
        for m in [
            Mat4::from_scale_rotation_translation(Vec3::new(-1.0, 2.0, 0.5), q, Vec3::X),
            Mat4::from_scale_rotation_translation(Vec3::new(0.0, 2.0, 1.0), q, Vec3::Y),
            Mat4::from_scale_rotation_translation(Vec3::ZERO, q, Vec3::Z),
            Mat4::from_cols_array(&[1.0, 0.0, 0.0, 0.0, 3.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]),
        ] {
            let j = joint_dq(m);
            assert!(j.dq.real.is_normalized());
            for p in [Vec3::ONE, Vec3::new(-0.3, 0.8, 2.0)] {
                assert!(j.transform_point3(p).abs_diff_eq(m.transform_point3(p), 1e-5), "{m:?}");
            }
        }
    }

    #[test]
    fn polar_factor_of_scaled_and_mirrored_joints_is_the_joint_rotation() {
        let q = Quat::from_euler(glam::EulerRot::ZXY, -0.4, 2.2, 1.1);
        for s in [
            Vec3::new(2.0, 3.0, 4.0),
            Vec3::new(100.0, 0.01, 1.0),
            Vec3::new(-1.0, 1.0, 1.0),
            Vec3::new(-3.0, 1.0, 2.0),
            Vec3::splat(-0.5),
        ] {
            let j = joint_dq(Mat4::from_scale_rotation_translation(s, q, Vec3::ZERO));
            if s.x > 0.0 {
                assert!(j.dq.real.dot(q).abs() > 1.0 - 1e-6, "{s}: {:?} vs {q:?}", j.dq.real);
                assert!(j.scale.abs_diff_eq(Mat3::from_diagonal(s), 1e-4 * s.max_element()), "{s}: {:?}", j.scale);
            } else {
                // Mirrored: R is the polar factor of A·diag(−1, 1, 1), S keeps the reflection.
                let want_q = q * Quat::from_mat3(&Mat3::from_diagonal(s.signum() * Vec3::new(-1.0, 1.0, 1.0)));
                assert!(j.dq.real.dot(want_q).abs() > 1.0 - 1e-6, "{s}: {:?} vs {want_q:?}", j.dq.real);
                assert!(j.scale.determinant() < 0.0);
            }
        }
    }

    #[test]
    fn gpu_layout_is_80_bytes_of_columns() {
        assert_eq!(std::mem::size_of::<GpuJointDq>(), 80);
        let j = JointDq {
            dq: DualQuat::IDENTITY,
            scale: Mat3::from_cols(Vec3::X * 2.0, Vec3::Y, Vec3::new(0.0, 3.0, 1.0)),
        };
        let g = j.to_gpu();
        assert_eq!(g.real, [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(g.scale, [[2.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 3.0, 1.0, 0.0]]);
    }
}
