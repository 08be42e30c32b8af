//! The two inner loops that decide the metaball frame time, compiled for AVX2 when
//! the CPU has them (chosen at run time, so the binary still runs on any x86-64) and plainly
//! elsewhere. Both are exact: the same IEEE operations in the same order on every path.

/// Sets bit `b` of `out[w]` when `row[64·w + b] < iso` (false for NaN).
pub fn classify_row(row: &[f32], iso: f32, out: &mut [u64]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2, checked just above.
        unsafe { classify_row_avx2(row, iso, out) };
        return;
    }
    classify_row_plain(row, iso, out)
}

fn classify_row_plain(row: &[f32], iso: f32, out: &mut [u64]) {
    for (w, o) in out.iter_mut().enumerate() {
        let chunk = &row[(w * 64).min(row.len())..(w * 64 + 64).min(row.len())];
        let mut m = 0u64;
        for (b, &v) in chunk.iter().enumerate() {
            m |= ((v < iso) as u64) << b;
        }
        *o = m;
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn classify_row_avx2(row: &[f32], iso: f32, out: &mut [u64]) {
    use std::arch::x86_64::*;
    let t = _mm256_set1_ps(iso);
    let full = row.len() / 8;
    for (w, o) in out.iter_mut().enumerate() {
        let mut m = 0u64;
        for k in 0..8 {
            let block = w * 8 + k;
            let bits = if block < full {
                // SAFETY: block·8 + 8 ≤ row.len().
                let v = unsafe { _mm256_loadu_ps(row.as_ptr().add(block * 8)) };
                _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_LT_OQ>(v, t)) as u32 as u64
            } else {
                let mut b = 0u64;
                for (i, &v) in row.iter().skip(block * 8).take(8).enumerate() {
                    b |= ((v < iso) as u64) << i;
                }
                b
            };
            m |= bits << (k * 8);
        }
        *o = m;
    }
}

/// three.js's `addBall` along one row: `v += max(0, s / (ax + fy2 + fz2) − sub)` in f64,
/// stored to f32 (`ax` holds 1e-6 + fx² per x).
pub fn add_ball_row(row: &mut [f32], ax: &[f64], fy2: f64, fz2: f64, strength: f64, subtract: f64) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            unsafe { add_ball_row_avx2(row, ax, fy2, fz2, strength, subtract) };
            return;
        }
    }
    add_ball_row_plain(row, ax, fy2, fz2, strength, subtract)
}

#[inline(always)]
fn add_ball_row_plain(row: &mut [f32], ax: &[f64], fy2: f64, fz2: f64, strength: f64, subtract: f64) {
    for (v, &a) in row.iter_mut().zip(ax) {
        let val = strength / (a + fy2 + fz2) - subtract;
        // `if (val > 0) field += val`: adding +0.0 leaves an f32 unchanged.
        let add = if val > 0.0 { val } else { 0.0 };
        *v = (*v as f64 + add) as f32;
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn add_ball_row_avx2(row: &mut [f32], ax: &[f64], fy2: f64, fz2: f64, strength: f64, subtract: f64) {
    add_ball_row_plain(row, ax, fy2, fz2, strength, subtract)
}

/// The same in f32 (eight lanes a division instead of four): `v += max(0, s / (ax + fy2 +
/// fz2) − sub)`. Not bit-identical to three.js; see `three::Precision::Fast`.
pub fn add_ball_row_f32(row: &mut [f32], ax: &[f32], fy2: f32, fz2: f32, strength: f32, subtract: f32) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2, checked just above.
        unsafe { add_ball_row_f32_avx2(row, ax, fy2, fz2, strength, subtract) };
        return;
    }
    add_ball_row_f32_plain(row, ax, fy2, fz2, strength, subtract)
}

#[inline(always)]
fn add_ball_row_f32_plain(row: &mut [f32], ax: &[f32], fy2: f32, fz2: f32, strength: f32, subtract: f32) {
    for (v, &a) in row.iter_mut().zip(ax) {
        let val = strength / (a + fy2 + fz2) - subtract;
        *v += if val > 0.0 { val } else { 0.0 };
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn add_ball_row_f32_avx2(row: &mut [f32], ax: &[f32], fy2: f32, fz2: f32, strength: f32, subtract: f32) {
    add_ball_row_f32_plain(row, ax, fy2, fz2, strength, subtract)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dispatched_kernels_equal_the_plain_ones_bit_for_bit() {
        let row: Vec<f32> = (0..200).map(|i| ((i * 37 % 101) as f32 - 50.0) * 0.7).collect();
        let (mut a, mut b) = (vec![0u64; 4], vec![0u64; 4]);
        classify_row(&row, 3.5, &mut a);
        classify_row_plain(&row, 3.5, &mut b);
        assert_eq!(a, b);
        assert_eq!(a[0] & 1, (row[0] < 3.5) as u64);
        let ax: Vec<f64> = (0..157).map(|i| 1e-6 + (i as f64 / 128.0 - 0.4).powi(2)).collect();
        let mut r1: Vec<f32> = (0..157).map(|i| i as f32 * 0.3).collect();
        let mut r2 = r1.clone();
        add_ball_row(&mut r1, &ax, 0.01, 0.002, 0.64, 12.0);
        add_ball_row_plain(&mut r2, &ax, 0.01, 0.002, 0.64, 12.0);
        assert_eq!(
            r1.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            r2.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
        );
        assert!(r1.iter().zip(0..).any(|(v, i)| *v != i as f32 * 0.3), "the ball added something");
    }
}
