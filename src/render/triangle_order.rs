//! The order the GPU draws a primitive's triangles in, chosen so that each vertex's uses come
//! close together and the vertex stage shades it once rather than once per use.
//!
//! Tipsify (Sander, Nehab & Barczak, "Fast Triangle Reordering for Vertex Locality and
//! Reduced Overdraw", SIGGRAPH 2007): walk the mesh fan by fan, from the vertex most recently
//! brought into a cache of `cache` entries that still has triangles left, and skip to a dead
//! end's vertex when the fan runs dry.
//!
//! Why it matters here: lavapipe (and any GPU) reuses a shaded vertex only while it is still in
//! a small cache of recent indices. lavapipe's draw module (Mesa's vsplit) keeps a
//! direct-mapped table of 256 indices, cleared every 1023 indices, and shades the vertex stage
//! on one thread before the rasterizer starts. CesiumMan in its file order shades 9481 vertex
//! invocations for 3273 vertices; this order shades about 3721 ([`vsplit_invocations`]
//! simulates that table; the tests check the drop on a shuffled grid).
//!
//! Only the order of whole triangles changes: every triangle keeps its three indices in their
//! order (so its winding and provoking vertex), and no vertex is renumbered, so everything that
//! indexes vertices (morph targets, the skin cache, blend maps, ghosts) is untouched.

/// The cache the walk aims at, in vertices. The drop is flat from 16 to 128 on CesiumMan
/// (3773, 3721, 3726 invocations at 16, 24, 32).
pub const CACHE: usize = 24;

/// `indices` (a triangle list over `vertex_count` vertices) with its triangles reordered for
/// vertex reuse. Returned unchanged when it is not a whole triangle list over those vertices.
pub fn optimize(indices: &[u32], vertex_count: usize) -> Vec<u32> {
    let n = vertex_count;
    if !indices.len().is_multiple_of(3) || indices.len() < 6 || indices.iter().any(|&i| i as usize >= n) {
        return indices.to_vec();
    }
    let triangles = indices.len() / 3;
    // Each vertex's triangles, as offsets into one array.
    let mut start = vec![0u32; n + 1];
    for &i in indices {
        start[i as usize + 1] += 1;
    }
    for v in 0..n {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut adjacent = vec![0u32; indices.len()];
    for (k, &i) in indices.iter().enumerate() {
        let slot = &mut fill[i as usize];
        adjacent[*slot as usize] = (k / 3) as u32;
        *slot += 1;
    }
    // Triangles each vertex still has to emit, and when it last entered the cache.
    let mut live: Vec<u32> = (0..n).map(|v| start[v + 1] - start[v]).collect();
    let mut entered = vec![0usize; n];
    let mut emitted = vec![false; triangles];
    let mut out = Vec::with_capacity(indices.len());
    let mut dead_ends: Vec<u32> = Vec::new();
    let mut candidates: Vec<u32> = Vec::new();
    let k = CACHE;
    // The cache clock starts one cache past zero, so no vertex starts inside it.
    let mut time = k + 1;
    let mut scan = 0usize;
    let mut fan = Some(0usize);
    while let Some(f) = fan {
        candidates.clear();
        for &t in &adjacent[start[f] as usize..start[f + 1] as usize] {
            let t = t as usize;
            if emitted[t] {
                continue;
            }
            emitted[t] = true;
            for &v in &indices[3 * t..3 * t + 3] {
                out.push(v);
                dead_ends.push(v);
                candidates.push(v);
                let vi = v as usize;
                live[vi] -= 1;
                if time - entered[vi] > k {
                    entered[vi] = time;
                    time += 1;
                }
            }
        }
        // The next fan: the candidate that entered the cache longest ago and will still be
        // in it after its remaining triangles (each adds up to two new vertices).
        let mut best = None;
        let mut best_priority = 0;
        for &v in &candidates {
            let vi = v as usize;
            if live[vi] == 0 {
                continue;
            }
            let age = time - entered[vi];
            let priority = if age + 2 * live[vi] as usize <= k { age } else { 0 };
            if priority > best_priority {
                best_priority = priority;
                best = Some(vi);
            }
        }
        fan = best.or_else(|| {
            while let Some(d) = dead_ends.pop() {
                if live[d as usize] > 0 {
                    return Some(d as usize);
                }
            }
            while scan < n {
                if live[scan] > 0 {
                    return Some(scan);
                }
                scan += 1;
            }
            None
        });
    }
    debug_assert_eq!(out.len(), indices.len());
    out
}

/// How many vertex-stage invocations lavapipe's draw module (Mesa's vsplit, direct-mapped
/// table of 256 indices, cleared every 1023 indices of a triangle list) runs for `indices`.
pub fn vsplit_invocations(indices: &[u32]) -> usize {
    const TABLE: usize = 256;
    const SEGMENT: usize = 1023;
    let mut shaded = 0;
    for segment in indices.chunks(SEGMENT) {
        let mut table = [u32::MAX; TABLE];
        for &i in segment {
            let slot = &mut table[i as usize % TABLE];
            if *slot != i {
                *slot = i;
                shaded += 1;
            }
        }
    }
    shaded
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A w × h grid of quads as two triangles each, over (w+1)(h+1) vertices.
    fn grid(w: u32, h: u32) -> Vec<u32> {
        let mut out = Vec::new();
        for y in 0..h {
            for x in 0..w {
                let v = y * (w + 1) + x;
                out.extend([v, v + 1, v + w + 1, v + 1, v + w + 2, v + w + 1]);
            }
        }
        out
    }

    /// The triangles shuffled by a fixed-seed permutation (a xorshift), each kept whole.
    fn shuffled(indices: &[u32], seed: u64) -> Vec<u32> {
        let mut tris: Vec<[u32; 3]> = indices.chunks(3).map(|t| [t[0], t[1], t[2]]).collect();
        let mut s = seed;
        for i in (1..tris.len()).rev() {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            tris.swap(i, (s % (i as u64 + 1)) as usize);
        }
        tris.concat()
    }

    /// Each triangle as its rotation that starts with its smallest index, sorted: equal for two
    /// lists exactly when they hold the same triangles with the same windings.
    fn canonical(indices: &[u32]) -> Vec<[u32; 3]> {
        let mut tris: Vec<[u32; 3]> = indices
            .chunks(3)
            .map(|t| {
                let r = (0..3).min_by_key(|&r| t[r]).unwrap();
                [t[r], t[(r + 1) % 3], t[(r + 2) % 3]]
            })
            .collect();
        tris.sort_unstable();
        tris
    }

    #[test]
    fn keeps_every_triangle_whole_with_its_winding() {
        let input = shuffled(&grid(40, 30), 7);
        let out = optimize(&input, 41 * 31);
        assert_eq!(out.len(), input.len());
        assert_eq!(canonical(&out), canonical(&input));
        // Each output triangle is one of the input's, in the same rotation (not only winding).
        let set: std::collections::HashSet<[u32; 3]> = input.chunks(3).map(|t| [t[0], t[1], t[2]]).collect();
        assert!(out.chunks(3).all(|t| set.contains(&[t[0], t[1], t[2]])));
    }

    #[test]
    fn a_shuffled_grid_shades_each_vertex_about_once() {
        let input = shuffled(&grid(60, 60), 11);
        let vertices = 61 * 61;
        let before = vsplit_invocations(&input);
        let after = vsplit_invocations(&optimize(&input, vertices));
        // Shuffled, nearly every index is a miss (six uses per vertex); reordered, each vertex
        // is shaded little more than once (segment edges shade their border twice).
        assert!(before as f64 > 4.0 * vertices as f64, "before {before}");
        assert!((after as f64) < 1.5 * vertices as f64, "after {after} for {vertices} vertices");
    }

    #[test]
    fn separate_pieces_and_degenerate_triangles_all_come_out() {
        // Two grids far apart in index space, a degenerate triangle, a repeated triangle.
        let mut input = grid(5, 5);
        input.extend(grid(3, 3).iter().map(|i| i + 100));
        input.extend([7, 7, 7, 0, 1, 6, 0, 1, 6]);
        let out = optimize(&input, 120);
        assert_eq!(canonical(&out), canonical(&input));
    }

    #[test]
    fn leaves_lists_it_cannot_read_as_they_are() {
        let broken = [0, 1, 2, 3, 4];
        assert_eq!(optimize(&broken, 5), broken);
        let out_of_range = [0, 1, 2, 2, 1, 9];
        assert_eq!(optimize(&out_of_range, 5), out_of_range);
        assert!(optimize(&[], 0).is_empty());
    }

    #[test]
    fn the_simulated_table_counts_hits_and_misses() {
        // 0..3 then the same three again: three misses. 0 and 256 share a slot: both miss.
        assert_eq!(vsplit_invocations(&[0, 1, 2, 0, 1, 2]), 3);
        assert_eq!(vsplit_invocations(&[0, 256, 0]), 3);
        // The table is cleared every 1023 indices.
        let repeated: Vec<u32> = (0..2046).map(|i| (i % 3) as u32).collect();
        assert_eq!(vsplit_invocations(&repeated), 6);
    }
}
