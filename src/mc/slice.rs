//! Marching squares on one z-slice of a grid: the isoline over a heat map, for the panel's
//! slice view (drawn with the egui painter).

use super::field::Grid;

/// One slice: its values and the isoline's segments, both in the slice's unit square
/// (x right, y up: point (i, j) is at (i/(n−1), j/(n−1))).
#[derive(Clone, Debug, Default)]
pub struct Slice {
    pub n: usize,
    pub values: Vec<f32>,
    pub segments: Vec<[[f32; 2]; 2]>,
}

/// Cuts `grid` at layer `z` and traces the iso line. Saddles (two opposite corners above)
/// are resolved by the cell centre's average, so neighbours always agree on the shared edge.
pub fn slice(grid: &Grid, iso: f32, z: usize, out: &mut Slice) {
    let n = grid.n;
    out.n = n;
    out.values.clear();
    out.segments.clear();
    if n < 2 {
        return;
    }
    let z = z.min(n - 1);
    out.values.extend_from_slice(&grid.values[n * n * z..n * n * (z + 1)]);
    let v = |x: usize, y: usize| out.values[x + n * y];
    let scale = 1.0 / (n - 1) as f32;
    // Corners counter-clockwise: (0,0), (1,0), (1,1), (0,1); edge k joins corner k and k+1.
    let corner = [(0usize, 0usize), (1, 0), (1, 1), (0, 1)];
    let mut segments = Vec::new();
    for y in 0..n - 1 {
        for x in 0..n - 1 {
            let c: [f32; 4] = std::array::from_fn(|k| v(x + corner[k].0, y + corner[k].1));
            let inside: [bool; 4] = c.map(|a| a >= iso);
            let case = inside.iter().enumerate().fold(0, |m, (k, &b)| m | ((b as usize) << k));
            if case == 0 || case == 15 {
                continue;
            }
            let point = |e: usize| {
                let (a, b) = (e, (e + 1) % 4);
                let t = ((iso - c[a]) / (c[b] - c[a])).clamp(0.0, 1.0);
                let (pa, pb) = (corner[a], corner[b]);
                let px = x as f32 + pa.0 as f32 + (pb.0 as f32 - pa.0 as f32) * t;
                let py = y as f32 + pa.1 as f32 + (pb.1 as f32 - pa.1 as f32) * t;
                [px * scale, py * scale]
            };
            let crossed: Vec<usize> = (0..4).filter(|&e| inside[e] != inside[(e + 1) % 4]).collect();
            if crossed.len() == 2 {
                segments.push([point(crossed[0]), point(crossed[1])]);
            } else {
                // Saddle: the centre's side stays connected; the corners on the other side
                // are cut off, each by the segment between its two edges.
                let centre_inside = c.iter().sum::<f32>() * 0.25 >= iso;
                for k in (0..4).filter(|&k| inside[k] != centre_inside) {
                    segments.push([point((k + 3) % 4), point(k)]);
                }
            }
        }
    }
    out.segments = segments;
}

/// The slice of `field` at height `z01` (0..1 over [−1, 1]) on `res`² points, evaluated
/// directly from the field (so it does not depend on which path polygonized the volume).
pub fn slice_field(field: &super::MetaballField, res: usize, z01: f32, out: &mut Slice) {
    let n = res.max(2);
    let step = 2.0 / (n - 1) as f32;
    let z = -1.0 + 2.0 * z01.clamp(0.0, 1.0);
    let mut grid = Grid { n, origin: glam::Vec3::new(-1.0, -1.0, z), step, values: Vec::with_capacity(n * n) };
    for j in 0..n {
        for i in 0..n {
            let p = glam::Vec3::new(-1.0 + step * i as f32, -1.0 + step * j as f32, z);
            grid.values.push(-field.value(p));
        }
    }
    slice(&grid, 0.0, 0, out);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_circle_slice_is_one_closed_loop_at_the_radius() {
        // d = r − |p| for r = 0.613 about the centre: one loop, every point at radius 0.613 (off the grid points).
        let n = 41;
        let step = 2.0 / (n - 1) as f32;
        let mut grid = Grid { n, origin: glam::Vec3::splat(-1.0), step, values: Vec::new() };
        for j in 0..n {
            for i in 0..n {
                let (x, y) = (-1.0 + step * i as f32, -1.0 + step * j as f32);
                grid.values.push(0.613 - (x * x + y * y).sqrt());
            }
        }
        let mut out = Slice::default();
        slice(&grid, 0.0, 0, &mut out);
        assert!(out.segments.len() > 40, "{} segments", out.segments.len());
        // Closed: every end point is shared by exactly two segments.
        let ends: Vec<[f32; 2]> = out.segments.iter().flatten().copied().collect();
        for p in &ends {
            let twins = ends.iter().filter(|q| (q[0] - p[0]).abs() < 1e-5 && (q[1] - p[1]).abs() < 1e-5).count();
            assert_eq!(twins, 2, "open isoline at {p:?}");
            // Unit square → [−1, 1]: within a cell's chord error of the radius.
            let (x, y) = (p[0] * 2.0 - 1.0, p[1] * 2.0 - 1.0);
            assert!(((x * x + y * y).sqrt() - 0.613).abs() < step * 0.2, "({x}, {y})");
        }
    }
}
