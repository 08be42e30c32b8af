//! The vertices the pose loop skins: a primitive's accessor vertices with exact repeats
//! merged.
//!
//! An unindexed file (or one split per triangle) repeats each vertex once per triangle that
//! uses it; three corners of a 1 000 000-triangle grid are 3 000 000 vertices for 500 000
//! different ones. Skinning is a function of the position, joints and weights alone, so
//! vertices equal in all three (bit for bit) skin to the same float: the pose loop skins each
//! once and the triangles read it through remapped indices, and the per-vertex checks visit
//! it once and give its verdict to its repeats. Triangle numbers do not change, so the
//! findings (triangles, vertices, and triangle corners through the primitive's own indices)
//! are the ones the unmerged checks give (`tests` in `check`).

use glam::Vec3;
use rayon::prelude::*;

use crate::scene::Primitive;
use crate::word_hash;

/// A primitive's skinned vertices, merged: `positions[u]` is accessor vertex `source[u]`'s,
/// and `indices` are the primitive's triangles over them (an index past the accessor's
/// vertices stays past these, so it still reads the origin).
pub(super) struct Welded {
    pub positions: Vec<Vec3>,
    pub indices: Vec<u32>,
    pub source: Vec<u32>,
    /// Each accessor vertex's merged vertex.
    pub remap: Vec<u32>,
}

/// Every skinned primitive's merged vertices, `[mesh][primitive]` (None: not merged).
pub(super) fn weld_all(scene: &crate::scene::Scene) -> Vec<Vec<Option<Welded>>> {
    let prims =
        |m: &crate::scene::Mesh| m.primitives.iter().map(|p| p.is_skinned().then(|| weld(p)).flatten()).collect();
    scene.meshes.iter().map(prims).collect()
}

/// The vertices of `p` a per-vertex check needs to visit, in accessor order: each merged
/// vertex's first occurrence, or every vertex.
pub(super) fn visit(p: &Primitive, w: Option<&Welded>) -> impl Iterator<Item = usize> {
    let count = w.map_or(p.positions.len(), |w| w.source.len());
    (0..count).map(move |u| w.map_or(u, |w| w.source[u] as usize))
}

/// The accessor vertices of `p` for which `test` holds, in order, testing each merged
/// vertex once (its repeats share its verdict).
pub(super) fn select(p: &Primitive, w: Option<&Welded>, test: impl Fn(usize) -> bool) -> Vec<usize> {
    let n = p.positions.len();
    match w {
        None => (0..n).filter(|&v| test(v)).collect(),
        Some(w) => {
            let hit: Vec<bool> = w.source.iter().map(|&v| test(v as usize)).collect();
            spread(w, &hit)
        }
    }
}

/// The accessor vertices whose merged vertex is flagged in `hit`.
pub(super) fn spread(w: &Welded, hit: &[bool]) -> Vec<usize> {
    // Most checks flag nothing: no pass over every accessor vertex then.
    if !hit.contains(&true) {
        return Vec::new();
    }
    (0..w.remap.len()).filter(|&v| hit[w.remap[v] as usize]).collect()
}

/// One 64-bit hash of vertex `v`'s position, joints and weights (bits).
#[inline(always)]
fn hash(p: &Primitive, v: usize) -> u64 {
    let pos = p.positions[v];
    let (j, w) = (&p.joints[v], &p.weights[v]);
    let words = [
        pos.x.to_bits() as u64 | (pos.y.to_bits() as u64) << 32,
        pos.z.to_bits() as u64 | (w[0].to_bits() as u64) << 32,
        w[1].to_bits() as u64 | (w[2].to_bits() as u64) << 32,
        j[0] as u64 | (j[1] as u64) << 16 | (j[2] as u64) << 32 | (j[3] as u64) << 48,
    ];
    word_hash::finish(words.into_iter().fold(0, word_hash::mix))
}

/// Vertices `a` and `b` skin alike and look alike to every check: the same bits of
/// position, joints, weights and stored weight sum.
#[inline(always)]
fn same(p: &Primitive, a: usize, b: usize) -> bool {
    let bits = |v: Vec3| [v.x, v.y, v.z].map(f32::to_bits);
    bits(p.positions[a]) == bits(p.positions[b])
        && p.joints[a] == p.joints[b]
        && p.weights[a].map(f32::to_bits) == p.weights[b].map(f32::to_bits)
        && p.weight_sums.get(a).map(|s| s.to_bits()) == p.weight_sums.get(b).map(|s| s.to_bits())
}

/// `p`'s vertices with exact repeats merged (first occurrence kept, in accessor order; see
/// [`Recent`] for which repeats are found), or
/// None where that would not pay: a primitive with at least 3 triangle corners per vertex
/// (an indexed mesh already shares its vertices), or one without a repeat.
///
/// The accessor is merged in parts of [`PART`] vertices, one table each, on every core; a
/// repeat across a part's start becomes a vertex of its own (as one found after its table
/// entry was replaced). The parts depend on the vertex count alone, so the merge does too.
pub(super) fn weld(p: &Primitive) -> Option<Welded> {
    weld_in(p, PART)
}

/// [`weld`] in parts of `part` vertices.
fn weld_in(p: &Primitive, part: usize) -> Option<Welded> {
    let n = p.positions.len();
    if n < 64 || p.indices.len() >= 3 * n || p.joints.len() != n || p.weights.len() != n {
        return None;
    }
    // Each part: its merged vertices' accessor numbers, and each of its vertices' merged
    // vertex counted from the part's first.
    let parts: Vec<(Vec<u32>, Vec<u32>)> = (0..n.div_ceil(part))
        .into_par_iter()
        .map(|k| {
            let range = k * part..n.min((k + 1) * part);
            let mut recent = Recent::new();
            let mut remap = Vec::with_capacity(range.len());
            let mut source: Vec<u32> = Vec::new();
            for v in range {
                let next = source.len() as u32;
                let u = recent.find_or_insert(hash(p, v), next, |u| same(p, source[u as usize] as usize, v));
                if u == next {
                    source.push(v as u32);
                }
                remap.push(u);
            }
            (source, remap)
        })
        .collect();
    let merged: usize = parts.iter().map(|x| x.0.len()).sum();
    log::debug!("weld: {n} vertices, {merged} after merging");
    if merged == n {
        return None;
    }
    let mut source = Vec::with_capacity(merged);
    let mut remap = vec![0u32; n];
    let mut offsets = Vec::with_capacity(parts.len());
    for (s, _) in &parts {
        offsets.push(source.len() as u32);
        source.extend_from_slice(s);
    }
    remap.par_chunks_mut(part).zip(parts.par_iter().zip(&offsets)).for_each(|(out, ((_, r), &o))| {
        out.iter_mut().zip(r).for_each(|(x, &u)| *x = u + o);
    });
    let positions = source.par_iter().with_min_len(64 * 1024).map(|&v| p.positions[v as usize]).collect();
    let indices = p
        .indices
        .par_iter()
        .with_min_len(64 * 1024)
        .map(|&i| remap.get(i as usize).copied().unwrap_or(u32::MAX))
        .collect();
    Some(Welded { positions, indices, source, remap })
}

/// Vertices per part of [`weld`]'s merge.
const PART: usize = 1 << 19;

/// The merged vertices seen lately, by hash: a two-way set-associative table small enough
/// for the core's L2 cache (each entry the hash's high half as a tag and the vertex's
/// number). A repeat is found while its vertex is still in the table; an unindexed mesh
/// repeats a vertex within the next few rows of triangles, so nearly all are. One found
/// after its entry was replaced becomes a vertex of its own again: skinned twice, to the
/// same floats, so the findings do not change — only the time. A table over every vertex
/// missed the cache on nearly every lookup (the cost of the merge).
struct Recent {
    slots: Vec<u64>,
}

const EMPTY: u64 = u64::MAX;
/// Entries of [`Recent`] (512 KiB).
const RECENT: usize = 1 << 16;

impl Recent {
    fn new() -> Self {
        Self { slots: vec![EMPTY; RECENT] }
    }

    /// The number of a recent vertex with hash `h` for which `same` holds, else `next`
    /// (entered, the set's older entry dropped).
    #[inline(always)]
    fn find_or_insert(&mut self, h: u64, next: u32, same: impl Fn(u32) -> bool) -> u32 {
        let tag = h & !0xffff_ffff;
        let set = (h >> 32) as usize & (RECENT - 2);
        for e in [self.slots[set], self.slots[set + 1]] {
            if e != EMPTY && e & !0xffff_ffff == tag && same(e as u32) {
                return e as u32;
            }
        }
        self.slots[set + 1] = self.slots[set];
        self.slots[set] = tag | next as u64;
        next
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An unindexed copy of an indexed rig welds back to about as many vertices as it had,
    /// each triangle's corners at the same positions, and a vertex differing only in one
    /// weight bit stays apart.
    #[test]
    fn unindexed_copy_welds_back_and_keeps_distinct_vertices_apart() {
        let bytes = crate::assets::tentacle_with(30, 24);
        let scene = crate::scene::import_slice(&bytes, "t.glb", None).unwrap();
        let p = scene.meshes.iter().flat_map(|m| &m.primitives).find(|p| p.is_skinned()).unwrap();
        assert!(weld(p).is_none(), "an indexed mesh is left alone");
        let mut u = p.clone();
        let corners: Vec<usize> = p.indices.iter().map(|&i| i as usize).collect();
        u.positions = corners.iter().map(|&i| p.positions[i]).collect();
        u.joints = corners.iter().map(|&i| p.joints[i]).collect();
        u.weights = corners.iter().map(|&i| p.weights[i]).collect();
        u.indices = (0..corners.len() as u32).collect();
        // Two corners of vertex `corners[0]` made different by one ulp of one weight.
        let w = &mut u.weights[0];
        let k = (0..8).find(|&k| w[k] > 0.0).unwrap();
        w[k] = f32::from_bits(w[k].to_bits() + 1);
        let welded = weld(&u).unwrap();
        let used: std::collections::HashSet<u32> = p.indices.iter().copied().collect();
        // Each vertex once, and the changed corner on its own; a repeat whose entry the
        // table dropped (three vertices in one set) may come twice.
        let len = welded.positions.len();
        assert!(len > used.len() && len <= used.len() + 8, "{len} merged vertices for {}", used.len() + 1);
        for (c, &i) in welded.indices.iter().enumerate() {
            let s = welded.source[i as usize] as usize;
            assert_eq!(welded.positions[i as usize], p.positions[corners[c]]);
            assert!(same(&u, s, c), "corner {c}");
        }
        assert_ne!(
            welded.indices[0],
            welded.indices[corners.iter().skip(1).position(|&i| i == corners[0]).unwrap() + 1]
        );
    }

    /// Repeats further apart than the table holds become vertices again, and every corner
    /// still reads a vertex equal to its own.
    #[test]
    fn far_repeats_stay_consistent() {
        // n different vertices, then each again in pairs: the pair's second is a near repeat
        // (of the first), the first a far one (of the vertex n corners back).
        let n = 4 * RECENT;
        let key = |i: usize| if i < n { i } else { (i - n) & !1 };
        let positions: Vec<Vec3> = (0..2 * n).map(|i| Vec3::new(key(i) as f32, 1.0, 2.0)).collect();
        let p = Primitive {
            joints: vec![[0; 8]; 2 * n],
            weights: vec![[1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]; 2 * n],
            indices: (0..2 * n as u32).collect(),
            positions,
            ..Default::default()
        };
        // One part, and parts of 1000 vertices (a repeat across a part's start stays apart).
        for part in [PART, 1000] {
            let w = weld_in(&p, part).expect("near repeats merge");
            assert!(w.positions.len() > n && w.positions.len() < 2 * n, "{} vertices", w.positions.len());
            assert!(w.source.windows(2).all(|s| s[0] < s[1]), "first occurrences in accessor order");
            for c in 0..2 * n {
                let u = w.indices[c] as usize;
                assert_eq!(w.remap[c] as usize, u);
                assert_eq!(w.positions[u], p.positions[c]);
                assert!(same(&p, w.source[u] as usize, c));
                // A merged vertex's repeats all lie in its own part.
                assert_eq!(w.source[u] as usize / part, c / part);
            }
        }
    }
}
