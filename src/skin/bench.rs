//! CPU skinning throughput: LBS against DQS on one primitive, single-threaded.

use std::hint::black_box;
use std::time::Instant;

use glam::{Mat4, Vec3};

use super::{dqs, joint_dqs, lbs};
use crate::scene::Primitive;

/// Vertices each timed run covers at least, so a run is long against the timer's resolution.
const MIN_VERTICES_PER_RUN: usize = 1 << 16;

/// Vertices per second of [`lbs`] and [`dqs()`] on `prim` with `palette`, single-threaded:
/// the median over `repeats` runs (at least one), each run skinning the primitive as often as
/// it takes to cover 65 536 vertices. The palette → dual quaternion
/// conversion happens once per frame per joint, not per vertex, so it is not timed.
/// Returns `(lbs, dqs)`.
pub fn cpu_skinning_bench(prim: &Primitive, palette: &[Mat4], repeats: usize) -> (f64, f64) {
    let n = prim.positions.len().max(1);
    let passes = MIN_VERTICES_PER_RUN.div_ceil(n);
    let mut joints = Vec::new();
    joint_dqs(palette, &mut joints);
    let (mut p, mut nr) = (Vec::<Vec3>::new(), Vec::<Vec3>::new());
    let mut measure = |skin: &mut dyn FnMut(&mut Vec<Vec3>, &mut Vec<Vec3>)| {
        skin(&mut p, &mut nr); // warm-up: caches and output capacity
        let mut rates: Vec<f64> = (0..repeats.max(1))
            .map(|_| {
                let start = Instant::now();
                for _ in 0..passes {
                    skin(&mut p, &mut nr);
                    black_box((&p, &nr));
                }
                (passes * n) as f64 / start.elapsed().as_secs_f64().max(1e-9)
            })
            .collect();
        rates.sort_by(f64::total_cmp);
        rates[rates.len() / 2]
    };
    let lbs_rate = measure(&mut |p, nr| lbs(black_box(prim), black_box(palette), p, nr));
    let dqs_rate = measure(&mut |p, nr| dqs(black_box(prim), black_box(&joints), p, nr));
    (lbs_rate, dqs_rate)
}
