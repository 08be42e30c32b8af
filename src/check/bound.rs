//! A proof that no triangle of a chunk is stretched at a pose, without skinning it: where
//! every corner of the chunk's triangles follows one blended matrix `M = [A | t]` (a rigid
//! part of a limb: one joint, weight 1), each posed cross product is `cof(A)` times the
//! rest one, whose length the singular values of `cof(A)` bound from both sides. With the
//! float error of skinning and the cross product bounded as well, a chunk whose every
//! triangle stays inside the pre-test's bounds at that pose is passed over; otherwise the
//! pose loop tests it as before, so the verdicts never change (`tests` in `posed`).
//!
//! Float error (u = 2⁻²⁴; glam's SSE operations, no fused multiply-add): a skinned
//! coordinate `((a·x + b·y) + c·z) + t` is within `γ₄·B` of the exact value, `B` the
//! largest `Σ|A_ij||p_j| + |t_i|`; an edge within `2γ₄B(1 + u) + u·E` (`E` the largest
//! exact edge component); each cross component within `4·E·ε + 2ε² + 2γ₂(E + ε)²` of the
//! exact cross of the exact edges, so its length within `√3` times that. Each bound is
//! doubled, and the pre-test's own bounds are approached no closer than 10⁻⁶.

use glam::{DVec3, Mat4, Vec3};

/// What a chunk keeps for the proof: its one matrix list and, over its triangles, the
/// ratios of the rest cross product's length to the pre-test's bounds on it.
#[derive(Clone, Copy, Debug)]
pub(super) struct OneList {
    /// The list every corner follows.
    pub list: u32,
    /// max `|c₀| / hi` and min `hi` over the triangles (`hi = √hi²`).
    max_ratio: f64,
    min_hi: f64,
    /// min `|c₀| / lo` and min `lo` over the triangles with a lower bound (`lo > 0`), or
    /// None where none has one.
    lower: Option<(f64, f64)>,
    /// Largest rest edge component and rest coordinate of a corner (absolute values).
    edge: f64,
    coord: f64,
}

const U: f64 = 1.0 / (1u64 << 24) as f64;

fn gamma(n: f64) -> f64 {
    n * U / (1.0 - n * U)
}

impl OneList {
    /// The chunk's figures: `corners` its triangles' indices (three apiece) into
    /// `positions` (the rest positions the pose loop skins), `bounds` the pre-test's
    /// `(hi², lo²)` of each; None where a corner is outside the vertices, follows another
    /// list than the first (`list_of`; None: no list), or a triangle has no upper bound.
    pub fn of(
        positions: &[Vec3],
        corners: &[u32],
        bounds: &[(f32, f32)],
        list_of: impl Fn(usize) -> Option<u32>,
    ) -> Option<Self> {
        let first = *corners.first()? as usize;
        positions.get(first)?;
        let list = list_of(first)?;
        let (mut max_ratio, mut min_hi) = (0.0f64, f64::INFINITY);
        let (mut min_lratio, mut min_lo) = (f64::INFINITY, f64::INFINITY);
        let (mut edge, mut coord) = (0.0f64, 0.0f64);
        for (t, &(hi2, lo2)) in corners.chunks_exact(3).zip(bounds) {
            if hi2 <= 0.0 || !hi2.is_finite() {
                return None;
            }
            let mut p = [DVec3::ZERO; 3];
            for (k, &i) in t.iter().enumerate() {
                let v = *positions.get(i as usize)?;
                if list_of(i as usize) != Some(list) || !v.is_finite() {
                    return None;
                }
                p[k] = v.as_dvec3();
                coord = coord.max(p[k].abs().max_element());
            }
            let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
            edge = edge.max(e1.abs().max_element()).max(e2.abs().max_element()).max((p[2] - p[1]).abs().max_element());
            let c0 = e1.cross(e2).length();
            let hi = (hi2 as f64).sqrt();
            (max_ratio, min_hi) = (max_ratio.max(c0 / hi), min_hi.min(hi));
            if lo2 > 0.0 {
                let lo = (lo2 as f64).sqrt();
                (min_lratio, min_lo) = (min_lratio.min(c0 / lo), min_lo.min(lo));
            }
        }
        let lower = min_lo.is_finite().then_some((min_lratio, min_lo));
        Some(Self { list, max_ratio, min_hi, lower, edge, coord })
    }

    /// Whether no triangle of the chunk can fail the pre-test when skinned with `m` (the
    /// list's blended matrix at the pose).
    pub fn proves(&self, m: &Mat4) -> bool {
        let a = m.to_cols_array_2d().map(|c| c.map(f64::from));
        // a[col][row]: the linear part's rows and the translation.
        let row = |i: usize| DVec3::new(a[0][i], a[1][i], a[2][i]);
        let rows = [row(0), row(1), row(2)];
        let t = DVec3::new(a[3][0], a[3][1], a[3][2]);
        if !(rows.iter().all(|r| r.is_finite()) && t.is_finite()) {
            return false;
        }
        let norm = rows.iter().map(|r| r.abs().element_sum()).fold(0.0, f64::max);
        let big = norm * self.coord + t.abs().max_element();
        let e = norm * self.edge;
        let eps = 2.0 * (2.0 * gamma(4.0) * big * (1.0 + U) + U * e);
        let delta = 2.0 * 3f64.sqrt() * (4.0 * e * eps + 2.0 * eps * eps + 2.0 * gamma(2.0) * (e + eps).powi(2));
        // cof(A) (the cross products of A's rows): |cof(A)·c| for every c lies between the
        // bounds that Gershgorin's discs give on the eigenvalues of cof(A)ᵀ·cof(A).
        let cof = [rows[1].cross(rows[2]), rows[2].cross(rows[0]), rows[0].cross(rows[1])];
        let s = |i: usize, j: usize| cof.iter().map(|r| r[i] * r[j]).sum::<f64>();
        let disc = |i: usize| ((0..3).filter(|&j| j != i).map(|j| s(i, j).abs()).sum::<f64>(), s(i, i));
        let smax2 = (0..3).map(|i| disc(i).1 + disc(i).0).fold(0.0, f64::max);
        let smin2 = (0..3).map(|i| disc(i).1 - disc(i).0).fold(f64::INFINITY, f64::min);
        let (smax, smin) = (smax2.sqrt() * (1.0 + 1e-9), smin2.max(0.0).sqrt() * (1.0 - 1e-9));
        // Computed l² is within γ₃ of the computed cross's squared length: 2u on the length.
        let (up, down) = ((1.0 - 1e-6) / (1.0 + 4.0 * U), (1.0 + 1e-6) / (1.0 - 4.0 * U));
        let upper = smax * self.max_ratio + delta / self.min_hi <= up;
        let lower = self.lower.is_none_or(|(ratio, lo)| smin * ratio - delta / lo >= down);
        upper && lower && delta.is_finite()
    }
}
