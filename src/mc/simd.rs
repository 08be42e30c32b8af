//! The inner loops that decide the metaball frame time: classification, compiled for AVX2 when
//! the CPU has it (chosen at run time, so the binary still runs on any x86-64), and the ball
//! rows, inlined into a field layer that is dispatched the same way. Every path performs the
//! same IEEE operations in the same order, so the results do not depend on the CPU.

/// For rows `y` in `rows` of one z layer (`layer` holds its n × n values, x fastest): sets bit
/// `b` of word `w` of row y in `out` (`words` per row) when value `64·w + b` is below `iso`
/// (false for NaN). One dispatch per layer.
pub fn classify_layer(
    layer: &[f32],
    n: usize,
    rows: std::ops::RangeInclusive<usize>,
    iso: f32,
    words: usize,
    out: &mut [u64],
) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2, checked just above.
        unsafe { classify_layer_avx2(layer, n, rows, iso, words, out) };
        return;
    }
    for y in rows {
        classify_row_plain(&layer[y * n..y * n + n], iso, &mut out[y * words..y * words + words]);
    }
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
fn classify_layer_avx2(
    layer: &[f32],
    n: usize,
    rows: std::ops::RangeInclusive<usize>,
    iso: f32,
    words: usize,
    out: &mut [u64],
) {
    use std::arch::x86_64::*;
    let t = _mm256_set1_ps(iso);
    let full = n / 8;
    for y in rows {
        let row = &layer[y * n..y * n + n];
        let bits = &mut out[y * words..y * words + words];
        bits.fill(0);
        for block in 0..full {
            // SAFETY: block·8 + 8 ≤ n = row.len().
            let v = unsafe { _mm256_loadu_ps(row.as_ptr().add(block * 8)) };
            let m = _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_LT_OQ>(v, t)) as u32 as u64;
            bits[block / 8] |= m << (block % 8 * 8);
        }
        if !n.is_multiple_of(8) && n >= 8 {
            // The last 8 values, overlapping the blocks before: OR-ing a bit twice is harmless,
            // and there is no scalar tail.
            let at = n - 8;
            // SAFETY: at + 8 = n = row.len().
            let v = unsafe { _mm256_loadu_ps(row.as_ptr().add(at)) };
            let m = _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_LT_OQ>(v, t)) as u32 as u64;
            let (w, b) = (at / 64, at % 64);
            bits[w] |= m << b;
            if b > 56 {
                bits[w + 1] |= m >> (64 - b);
            }
        } else {
            for (x, &v) in row.iter().enumerate().skip(full * 8) {
                bits[x / 64] |= ((v < iso) as u64) << (x % 64);
            }
        }
    }
}

/// three.js's `addBall` along one row: `v += max(0, s / (ax + fy2 + fz2) − sub)` in f64,
/// stored to f32 (`ax` holds 1e-6 + fx² per x). Inlined into the caller, which is compiled for
/// AVX2 where the CPU has it (see `field::three`).
#[inline(always)]
pub fn add_ball_row(row: &mut [f32], ax: &[f64], fy2: f64, fz2: f64, strength: f64, subtract: f64) {
    for (v, &a) in row.iter_mut().zip(ax) {
        let val = strength / (a + fy2 + fz2) - subtract;
        // `if (val > 0) field += val`: adding +0.0 leaves an f32 unchanged.
        let add = if val > 0.0 { val } else { 0.0 };
        *v = (*v as f64 + add) as f32;
    }
}

/// The same in f32 (twice the lanes per division): `v += max(0, s / (ax + fy2 + fz2) − sub)`.
/// Not bit-identical to three.js; see `three::Precision::Fast`.
#[inline(always)]
pub fn add_ball_row_f32(row: &mut [f32], ax: &[f32], fy2: f32, fz2: f32, strength: f32, subtract: f32) {
    for (v, &a) in row.iter_mut().zip(ax) {
        let val = strength / (a + fy2 + fz2) - subtract;
        *v += if val > 0.0 { val } else { 0.0 };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dispatched_classification_equals_the_plain_one() {
        for n in [5usize, 28, 63, 64, 67, 125, 200] {
            let layer: Vec<f32> = (0..n * n).map(|i| ((i * 37 % 101) as f32 - 50.0) * 0.7).collect();
            let words = n.div_ceil(64);
            let mut a = vec![u64::MAX; n * words];
            classify_layer(&layer, n, 1..=n - 2, 3.5, words, &mut a);
            for y in 1..n - 1 {
                let mut b = vec![0u64; words];
                classify_row_plain(&layer[y * n..y * n + n], 3.5, &mut b);
                assert_eq!(a[y * words..y * words + words], b[..], "n {n} row {y}");
                assert_eq!(a[y * words] & 1, (layer[y * n] < 3.5) as u64);
            }
            assert_eq!(a[..words], vec![u64::MAX; words][..], "rows outside the range are left alone");
            assert_eq!(a[(n - 1) * words..], vec![u64::MAX; words][..], "rows outside the range are left alone");
        }
    }
}
