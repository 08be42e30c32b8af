//! The pose loop's kernels: a primitive's influences packed for skinning it at many poses,
//! LBS of every vertex into a reused buffer, and the per-triangle area test of
//! STRETCHED_TRIANGLES with a squared-area pre-test, both in vertex or triangle chunks on
//! every core.
//!
//! Exactness: the blended matrix is summed in the order [`super::influences`] gives (slot
//! order, weights above zero), with the same glam operations the plain loop used, so every
//! skinned position is the same float; the pre-test only skips triangles it proves cannot
//! pass the area test (see [`Stretch::test`]), and the rest take the plain test.

use glam::{Mat4, Vec3A};
use rayon::prelude::*;

use crate::scene::Primitive;

/// Vertices per parallel skinning chunk.
const VERTEX_CHUNK: usize = 16 * 1024;
/// Triangles per parallel area chunk.
const TRIANGLE_CHUNK: usize = 16 * 1024;

/// Influences of a primitive packed for the pose loop: vertex `v`'s are
/// `start[v]..start[v + 1]` of `joint` and `weight`, those with weight above zero, in slot
/// order.
pub(super) struct Packed {
    start: Vec<u32>,
    joint: Vec<u32>,
    weight: Vec<f32>,
    /// Where few vertices have a list of their own (a generated or smoothly painted rig
    /// repeats each ring's weights all round it): the different lists, blended once per pose.
    shared: Option<Shared>,
}

/// The different influence lists of a [`Packed`] primitive: list `l` is
/// `lists.start[l]..start[l + 1]` of `lists.joint`/`lists.weight`, and `list[v]` is vertex
/// `v`'s ([`NO_LIST`] for a vertex without influences).
struct Shared {
    list: Vec<u32>,
    lists: Lists,
}

/// Influence lists, each `start[i]..start[i + 1]` of `joint` and `weight`.
#[derive(Default)]
struct Lists {
    start: Vec<u32>,
    joint: Vec<u32>,
    weight: Vec<f32>,
}

/// [`Shared::list`] of a vertex without influences (it stays put).
const NO_LIST: u32 = u32::MAX;
/// Most different lists the shared form keeps: a batch's blended matrices
/// (`POSE_BATCH` × this × 64 bytes, 16 MiB) stay bounded whatever the file.
const MAX_LISTS: usize = 4096;
/// The shared form needs at least this many vertices per list to pay for blending each
/// list at every pose.
const VERTICES_PER_LIST: usize = 8;

impl Lists {
    /// Blended matrix of list `l` with `palette` (joints past it act as the identity), by
    /// the operations [`Packed::skin`] uses, so skinning with it gives the same float.
    #[inline(always)]
    fn blend(&self, palette: &[Mat4], l: usize) -> Mat4 {
        let (a, b) = (self.start[l] as usize, self.start[l + 1] as usize);
        let get = |k: usize| palette.get(self.joint[k] as usize).copied().unwrap_or(Mat4::IDENTITY);
        if b - a == 1 && self.weight[a] == 1.0 {
            return get(a);
        }
        let mut m = Mat4::ZERO;
        for k in a..b {
            m += get(k) * self.weight[k];
        }
        m
    }
}

impl Shared {
    /// The different lists of `packed`, or None where there are more than
    /// `n / VERTICES_PER_LIST` (or [`MAX_LISTS`]) of them.
    fn find(packed: &Packed) -> Option<Self> {
        let n = packed.start.len() - 1;
        let cap = (n / VERTICES_PER_LIST).min(MAX_LISTS);
        let key = |v: usize| {
            let r = packed.start[v] as usize..packed.start[v + 1] as usize;
            (packed.joint[r.clone()].to_vec(), packed.weight[r].iter().map(|w| w.to_bits()).collect::<Vec<u32>>())
        };
        let mut seen: std::collections::HashMap<(Vec<u32>, Vec<u32>), u32> = Default::default();
        let mut lists = Lists { start: vec![0], ..Default::default() };
        let mut list = Vec::with_capacity(n);
        // Neighbours mostly share a list: compare with the last vertex's before hashing.
        let mut last: Option<(usize, u32)> = None;
        for v in 0..n {
            let r = packed.start[v] as usize..packed.start[v + 1] as usize;
            if r.is_empty() {
                list.push(NO_LIST);
                continue;
            }
            if let Some((u, l)) = last {
                let q = packed.start[u] as usize..packed.start[u + 1] as usize;
                if packed.joint[q.clone()] == packed.joint[r.clone()]
                    && packed.weight[q]
                        .iter()
                        .map(|w| w.to_bits())
                        .eq(packed.weight[r.clone()].iter().map(|w| w.to_bits()))
                {
                    list.push(l);
                    continue;
                }
            }
            let next = seen.len() as u32;
            let l = *seen.entry(key(v)).or_insert(next);
            if l == next {
                if seen.len() > cap {
                    return None;
                }
                lists.joint.extend_from_slice(&packed.joint[r.clone()]);
                lists.weight.extend_from_slice(&packed.weight[r]);
                lists.start.push(lists.joint.len() as u32);
            }
            list.push(l);
            last = Some((v, l));
        }
        Some(Self { list, lists })
    }

    /// Every list blended with each palette of `palettes` (`joints` apiece), pose by pose:
    /// pose `b`'s list `l` at `b · lists + l`.
    fn blend_all(&self, palettes: &[Mat4], joints: usize, poses: usize) -> Vec<Mat4> {
        let count = self.lists.start.len() - 1;
        let mut out = vec![Mat4::ZERO; poses * count];
        if count == 0 {
            return out;
        }
        out.par_chunks_mut(count).enumerate().for_each(|(b, o)| {
            let palette = &palettes[b * joints..(b + 1) * joints];
            for (l, m) in o.iter_mut().enumerate() {
                *m = self.lists.blend(palette, l);
            }
        });
        out
    }

    /// LBS of vertex `v` at `pos` with its list's blended matrix from `blended`.
    #[inline(always)]
    fn skin(&self, blended: &[Mat4], v: usize, pos: glam::Vec3) -> Vec3A {
        match self.list[v] {
            NO_LIST => pos.into(),
            l => blended[l as usize].transform_point3a(pos.into()),
        }
    }
}

impl Packed {
    pub(super) fn new(p: &Primitive) -> Self {
        Self::of(p, 0..p.positions.len() as u32)
    }

    /// The influences of `p`'s vertices `source` (in that order: packed vertex `u` is
    /// accessor vertex `source[u]`).
    pub(super) fn of(p: &Primitive, source: impl ExactSizeIterator<Item = u32>) -> Self {
        let mut packed = Self::unshared(p, source);
        packed.shared = Shared::find(&packed);
        packed
    }

    /// [`Self::of`] without the shared lists (each vertex blends its own).
    fn unshared(p: &Primitive, source: impl ExactSizeIterator<Item = u32>) -> Self {
        let n = source.len();
        let mut start = Vec::with_capacity(n + 1);
        let (mut joint, mut weight) = (Vec::with_capacity(n * 2), Vec::with_capacity(n * 2));
        start.push(0);
        for v in source {
            for (j, w) in super::influences(p, v as usize) {
                joint.push(j as u32);
                weight.push(w);
            }
            start.push(joint.len() as u32);
        }
        Self { start, joint, weight, shared: None }
    }

    /// LBS of vertex `v` at `pos` with `palette` (joints past it act as the identity);
    /// unweighted vertices stay put.
    #[inline(always)]
    fn skin(&self, palette: &[Mat4], v: usize, pos: glam::Vec3) -> Vec3A {
        let (a, b) = (self.start[v] as usize, self.start[v + 1] as usize);
        let get = |k: usize| palette.get(self.joint[k] as usize).copied().unwrap_or(Mat4::IDENTITY);
        match b - a {
            0 => pos.into(),
            // One full influence: `0 + M·1` is M (up to the sign of zeros), so skip the sum.
            1 if self.weight[a] == 1.0 => get(a).transform_point3a(pos.into()),
            _ => {
                let mut m = Mat4::ZERO;
                for k in a..b {
                    m += get(k) * self.weight[k];
                }
                m.transform_point3a(pos.into())
            }
        }
    }

    /// Every vertex of `positions` (the packed ones) skinned with `palette` into `out`
    /// (resized, not reallocated once grown).
    pub(super) fn skin_all(&self, positions: &[glam::Vec3], palette: &[Mat4], out: &mut Vec<Vec3A>) {
        out.resize(positions.len(), Vec3A::ZERO);
        let blended = self.shared.as_ref().map(|s| s.blend_all(palette, palette.len(), 1));
        out.par_chunks_mut(VERTEX_CHUNK).enumerate().for_each(|(c, chunk)| {
            let base = c * VERTEX_CHUNK;
            self.skin_range(palette, blended.as_deref(), base, &positions[base..base + chunk.len()], chunk);
        });
    }

    /// Vertices `first..` (at `positions`) skinned into `out`: with their lists' matrices in
    /// `blended` where the primitive shares lists, else with `palette`.
    #[inline(always)]
    fn skin_range(
        &self,
        palette: &[Mat4],
        blended: Option<&[Mat4]>,
        first: usize,
        positions: &[glam::Vec3],
        out: &mut [Vec3A],
    ) {
        match (&self.shared, blended) {
            (Some(s), Some(b)) => {
                for (i, (o, &pos)) in out.iter_mut().zip(positions).enumerate() {
                    *o = s.skin(b, first + i, pos);
                }
            }
            _ => {
                for (i, (o, &pos)) in out.iter_mut().zip(positions).enumerate() {
                    *o = self.skin(palette, first + i, pos);
                }
            }
        }
    }
}

/// The cross product `(b − a) × (c − a)` of triangle `t` (twice its area as a vector) with
/// vertex `i` at `positions[i − base]`; indices outside read the origin, never panic.
#[inline(always)]
fn cross(positions: &[Vec3A], base: u32, t: &[u32]) -> Vec3A {
    let get = |i: u32| positions.get(i.wrapping_sub(base) as usize).copied().unwrap_or(Vec3A::ZERO);
    let (a, b, c) = (get(t[0]), get(t[1]), get(t[2]));
    (b - a).cross(c - a)
}

/// Area of triangle `t` (three indices), as the plain loop computed it.
#[inline(always)]
pub(super) fn area(positions: &[Vec3A], t: &[u32]) -> f32 {
    0.5 * cross(positions, 0, t).length()
}

/// Triangle areas of `positions` indexed by `indices`.
pub(super) fn areas(positions: &[Vec3A], indices: &[u32]) -> Vec<f32> {
    indices.par_chunks_exact(3).with_min_len(4096).map(|t| area(positions, t)).collect()
}

/// The worst stretched triangle of a pose: (factor, triangle, area ratio).
pub(super) type Worst = (f32, usize, f32);

/// The larger factor, the first triangle of equal ones.
fn better(a: Worst, b: Worst) -> Worst {
    if b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)).is_gt() { b } else { a }
}

/// The STRETCHED_TRIANGLES test of one primitive against its rest areas, at many poses.
pub(super) struct Stretch<'a> {
    /// The vertices skinned (the primitive's, or welded: [`super::weld`]), their triangles
    /// and influences.
    pub positions: &'a [glam::Vec3],
    pub indices: &'a [u32],
    pub packed: &'a Packed,
    pub rest: &'a [f32],
    /// The sliver floor ([`super::SLIVER_REL`] of the median rest area).
    pub tiny: f32,
    /// Factor beyond which a triangle is stretched (with its float slack).
    pub limit: f32,
}

/// Relative margin of the pre-test: far above the few float roundings between the squared
/// and the plain test (~1e-6), far below anything that matters.
const PRETEST_MARGIN: f32 = 1e-4;

/// Triangles per chunk of the chunked pose loop.
const LOCAL_TRIANGLES: usize = 4096;

impl Stretch<'_> {
    /// `(factor, area ratio)` when triangle `ix` (rest area `a0`) is stretched in `pos`
    /// (vertex `i` at `pos[i − base]`): the area grows or shrinks by more than `limit`,
    /// growth measured against at least `tiny` and slivers below it never reported for
    /// shrinking.
    ///
    /// The pre-test compares the squared cross product `l²` (area = ½·√l²) with the squared
    /// bounds `(2·d·k)²` and `(2·d/k)²`, `d = max(a0, tiny)`, `k = limit·(1 − 1e-4)`: a
    /// triangle inside both is at most `k·(1 + few ulp) < limit` times `d` and at least
    /// `1/limit` of it, so the plain test would reject it too. NaN and infinite `l²` fail
    /// the pre-test and take the plain one; so does any `d` outside 1e-15..1e15, where the
    /// squares could leave the normal float range.
    #[cfg(test)]
    fn test(&self, pos: &[Vec3A], base: u32, ix: &[u32], a0: f32) -> Option<(f32, f32)> {
        self.test_within(pos, base, ix, a0, self.bounds(a0))
    }

    /// The pre-test's bounds `(hi², lo²)` on `l²` for rest area `a0`: inside both
    /// (`lo² ≤ l² ≤ hi²`) the triangle is not stretched. `lo²` is 0 for slivers (never
    /// reported for shrinking; `l²` is a sum of squares, so only NaN fails `l² ≥ 0`), and
    /// `hi²` is −1 (nothing passes) where `d` leaves 1e-15..1e15.
    #[inline(always)]
    fn bounds(&self, a0: f32) -> (f32, f32) {
        let tiny = self.tiny;
        let d = a0.max(tiny);
        if !(d > 1e-15 && d < 1e15) {
            return (-1.0, 0.0);
        }
        let k = self.limit * (1.0 - PRETEST_MARGIN);
        let (hi, lo) = (2.0 * d * k, 2.0 * d / k);
        (hi * hi, if a0 < tiny { 0.0 } else { lo * lo })
    }

    /// [`Self::test`] with the bounds of its rest area worked out before.
    #[inline(always)]
    fn test_within(&self, pos: &[Vec3A], base: u32, ix: &[u32], a0: f32, (hi2, lo2): (f32, f32)) -> Option<(f32, f32)> {
        let c = cross(pos, base, ix);
        let l2 = c.length_squared();
        if l2 <= hi2 && l2 >= lo2 {
            return None;
        }
        // The plain test.
        let tiny = self.tiny;
        let d = a0.max(tiny);
        let a1 = 0.5 * c.length();
        let r = a1 / d;
        if r < 1.0 && a0 < tiny {
            return None;
        }
        let factor = if r > 1.0 { r } else { 1.0 / r.max(1e-9) };
        (factor > self.limit && factor.is_finite()).then_some((factor, r))
    }

    /// Tests triangles `first..` (`ix`, `rest`, `flags` theirs; their pre-test bounds, or
    /// None to work them out) in `pos`, flagging the stretched ones; the worst.
    #[inline(always)]
    fn triangles(
        &self,
        pos: &[Vec3A],
        base: u32,
        first: usize,
        ix: &[u32],
        bounds: Option<&[(f32, f32)]>,
        flags: &mut [bool],
    ) -> Option<Worst> {
        let rest = &self.rest[first..first + flags.len()];
        let mut worst: Option<Worst> = None;
        for (i, (t, (&a0, flag))) in ix.chunks_exact(3).zip(rest.iter().zip(flags.iter_mut())).enumerate() {
            let b = bounds.map_or_else(|| self.bounds(a0), |b| b[i]);
            if let Some((factor, r)) = self.test_within(pos, base, t, a0, b) {
                *flag = true;
                let hit = (factor, first + i, r);
                worst = Some(worst.map_or(hit, |w| better(w, hit)));
            }
        }
        worst
    }

    /// The vertex range `lo..hi` each chunk of [`LOCAL_TRIANGLES`] triangles uses (indices
    /// past the vertices left out), when the mesh is local enough for the chunked loop: the
    /// ranges add up to at most twice the vertices.
    fn chunk_ranges(&self) -> Option<Vec<(u32, u32)>> {
        let n = self.positions.len() as u32;
        let tris = self.rest.len();
        let ranges: Vec<(u32, u32)> = self.indices[..tris * 3]
            .chunks(LOCAL_TRIANGLES * 3)
            .map(|ix| {
                let (lo, hi) =
                    ix.iter().filter(|&&i| i < n).fold((u32::MAX, 0), |(lo, hi), &i| (lo.min(i), hi.max(i + 1)));
                (lo.min(hi), hi)
            })
            .collect();
        let used: u64 = ranges.iter().map(|&(lo, hi)| (hi - lo) as u64).sum();
        (used <= 2 * n as u64).then_some(ranges)
    }

    /// The test at `poses` poses — pose `b` skins with `palettes[b·joints..][..joints]`
    /// (joints past it act as the identity) — flagging stretched triangles in `flags`; each
    /// pose's worst.
    ///
    /// Local meshes (most: see [`Self::chunk_ranges`]) run chunk by chunk, every pose of the
    /// batch while the chunk's indices, rest areas and vertices stay in cache; others skin the
    /// whole primitive per pose.
    pub(super) fn batch(
        &self,
        palettes: &[Mat4],
        joints: usize,
        poses: usize,
        flags: &mut [bool],
    ) -> Vec<Option<Worst>> {
        let palette = |b: usize| &palettes[b * joints..(b + 1) * joints];
        let tris = self.rest.len();
        let indices = &self.indices[..tris * 3];
        let Some(ranges) = self.chunk_ranges() else {
            return self.batch_whole(palettes, joints, poses, flags);
        };
        // Shared lists: each blended once per pose here, not once per vertex below.
        let blended = self.packed.shared.as_ref().map(|s| s.blend_all(palettes, joints, poses));
        let lists = self.packed.shared.as_ref().map_or(0, |s| s.lists.start.len() - 1);
        let per_chunk: Vec<Vec<Option<Worst>>> = indices
            .par_chunks(LOCAL_TRIANGLES * 3)
            .zip(flags.par_chunks_mut(LOCAL_TRIANGLES))
            .zip(ranges.par_iter())
            .enumerate()
            .map(|(c, ((ix, flags), &(lo, hi)))| {
                let mut local = vec![Vec3A::ZERO; (hi - lo) as usize];
                let first = c * LOCAL_TRIANGLES;
                let bounds: Vec<(f32, f32)> =
                    self.rest[first..first + flags.len()].iter().map(|&a0| self.bounds(a0)).collect();
                // A chunk on one matrix list: passed over at the poses where that proves
                // none of its triangles stretched (see `bound`).
                let one = self.packed.shared.as_ref().and_then(|s| {
                    super::bound::OneList::of(self.positions, ix, &bounds, |i| {
                        Some(s.list[i]).filter(|&l| l != NO_LIST)
                    })
                });
                (0..poses)
                    .map(|b| {
                        let mats = blended.as_deref().map(|m| &m[b * lists..(b + 1) * lists]);
                        if let (Some(one), Some(m)) = (&one, mats)
                            && one.proves(&m[one.list as usize])
                        {
                            return None;
                        }
                        let (l, h) = (lo as usize, hi as usize);
                        self.packed.skin_range(palette(b), mats, l, &self.positions[l..h], &mut local);
                        self.triangles(&local, lo, first, ix, Some(&bounds), flags)
                    })
                    .collect()
            })
            .collect();
        (0..poses).map(|b| per_chunk.iter().filter_map(|w| w[b]).reduce(better)).collect()
    }

    /// [`Self::batch`] for any mesh: the whole primitive skinned per pose, then its
    /// triangles tested, each step on every core.
    fn batch_whole(&self, palettes: &[Mat4], joints: usize, poses: usize, flags: &mut [bool]) -> Vec<Option<Worst>> {
        let tris = self.rest.len();
        let indices = &self.indices[..tris * 3];
        let mut buf = Vec::new();
        (0..poses)
            .map(|b| {
                self.packed.skin_all(self.positions, &palettes[b * joints..(b + 1) * joints], &mut buf);
                let buf = &buf;
                indices
                    .par_chunks(TRIANGLE_CHUNK * 3)
                    .zip(flags.par_chunks_mut(TRIANGLE_CHUNK))
                    .enumerate()
                    .filter_map(|(c, (ix, flags))| self.triangles(buf, 0, c * TRIANGLE_CHUNK, ix, None, flags))
                    .reduce_with(better)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use glam::{Quat, Vec3};

    use super::*;
    use crate::check::rig::{Defect, rig};

    /// The old pose loop's per-triangle test, verbatim: the reference.
    fn plain(pos: &[Vec3], ix: &[u32], a0: f32, tiny: f32, limit: f32) -> Option<(f32, f32)> {
        let a1 = super::super::area(pos, ix);
        let r = a1 / a0.max(tiny);
        if r < 1.0 && a0 < tiny {
            return None;
        }
        let factor = if r > 1.0 { r } else { 1.0 / r.max(1e-9) };
        (factor > limit && factor.is_finite()).then_some((factor, r))
    }

    /// Packed skinning gives the plain loop's positions, and the pre-tested area test its
    /// verdicts, on every generated rig under random palettes (scaled, squashed, rotated
    /// joints, so triangles cross the limit both ways).
    #[test]
    fn kernels_match_the_plain_loop() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut rnd = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 40) as f32 / (1u64 << 24) as f32
        };
        let mut files: Vec<Vec<u8>> = Defect::ALL.iter().map(|&d| rig(Some(d))).collect();
        files.push(rig(None));
        files.push(crate::assets::tentacle_with(30, 24));
        let (mut flagged, mut total, mut shared) = (0, 0, 0);
        for bytes in files {
            let scene = crate::scene::import_slice(&bytes, "rig.glb", None).unwrap();
            let prims = scene.meshes.iter().flat_map(|m| &m.primitives).filter(|p| p.is_skinned());
            // Each primitive with its shared lists (where it has few) and without.
            let packs =
                prims.flat_map(|p| [(p, Packed::new(p)), (p, Packed::unshared(p, 0..p.positions.len() as u32))]);
            for (p, pk) in packs {
                shared += pk.shared.is_some() as usize;
                let joints = p.joints.iter().flatten().map(|&j| j as usize + 1).max().unwrap_or(1);
                let rest = super::super::areas(&p.positions, &p.indices);
                let tiny = 0.25 * rest.iter().copied().fold(0.0, f32::max);
                for _ in 0..8 {
                    // Joint 0 may be left out of the palette: joints past it are the identity.
                    let palette: Vec<Mat4> = (0..joints - (rnd() < 0.3) as usize)
                        .map(|_| {
                            let s = Vec3::new(0.2 + 3.0 * rnd(), 0.2 + 3.0 * rnd(), 0.2 + 3.0 * rnd());
                            let q = Quat::from_euler(glam::EulerRot::XYZ, 6.0 * rnd(), 6.0 * rnd(), 6.0 * rnd());
                            Mat4::from_scale_rotation_translation(s, q, Vec3::new(rnd(), rnd(), rnd()))
                        })
                        .collect();
                    let mut want = Vec::new();
                    super::super::skin_positions(p, &palette, &mut want);
                    let mut got = Vec::new();
                    pk.skin_all(&p.positions, &palette, &mut got);
                    for (a, b) in want.iter().zip(&got) {
                        assert_eq!(*a, Vec3::from(*b));
                    }
                    let limit = 4.0 * (1.0 + 1e-3);
                    let test =
                        Stretch { positions: &p.positions, indices: &p.indices, packed: &pk, rest: &rest, tiny, limit };
                    let mut want_worst: Option<Worst> = None;
                    let mut want_flags = vec![false; rest.len()];
                    for (t, ix) in p.indices.chunks_exact(3).enumerate() {
                        let verdict = plain(&want, ix, rest[t], tiny, limit);
                        assert_eq!(verdict, test.test(&got, 0, ix, rest[t]), "triangle {t}");
                        want_flags[t] = verdict.is_some();
                        if let Some((f, r)) = verdict
                            && want_worst.is_none_or(|w| f > w.0)
                        {
                            want_worst = Some((f, t, r));
                        }
                        flagged += verdict.is_some() as usize;
                        total += 1;
                    }
                    // The batch, chunked (these meshes are local) and whole, gives the same.
                    let batch: Vec<Mat4> = palette.iter().chain(&palette).copied().collect();
                    for chunked in [true, false] {
                        let mut flags = vec![false; rest.len()];
                        let worst = if chunked {
                            assert!(test.chunk_ranges().is_some());
                            test.batch(&batch, palette.len(), 2, &mut flags)
                        } else {
                            test.batch_whole(&batch, palette.len(), 2, &mut flags)
                        };
                        assert_eq!(worst, vec![want_worst; 2]);
                        assert_eq!(flags, want_flags);
                    }
                }
            }
        }
        // The limbs repeat each ring's weights: most primitives share lists.
        assert!(shared >= 10, "{shared} primitives with shared lists");
        // Both verdicts occur often enough to mean something.
        assert!(flagged > total / 20 && flagged < total * 19 / 20, "{flagged} of {total} stretched");
    }

    /// A limb on one joint (every vertex weight 1 on joint 0, so one list and one chunk),
    /// posed rigidly at random with uniform scales around the limit (×2.05 grows areas past
    /// 4×, ×0.49 shrinks them past ¼) and translations up to 10⁶ (large float error): the
    /// batch's flags and worst are the plain loop's every time, the proof holds at some poses
    /// and fails at others, and never where the plain loop finds a stretched triangle.
    #[test]
    fn rigid_chunks_are_passed_over_only_where_none_stretches() {
        let scene = crate::scene::import_slice(&rig(None), "rig.glb", None).unwrap();
        let mut p = scene.meshes[0].primitives[0].clone();
        p.joints.iter_mut().for_each(|j| *j = [0; 8]);
        p.weights.iter_mut().for_each(|w| *w = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        let pk = Packed::new(&p);
        assert_eq!(pk.shared.as_ref().map(|s| s.lists.start.len() - 1), Some(1), "one list");
        let rest = super::super::areas(&p.positions, &p.indices);
        let mut sorted = rest.clone();
        sorted.sort_by(f32::total_cmp);
        let tiny = 0.25 * sorted[sorted.len() / 2];
        let limit = 4.0 * (1.0 + 1e-3);
        let test = Stretch { positions: &p.positions, indices: &p.indices, packed: &pk, rest: &rest, tiny, limit };
        assert!(test.chunk_ranges().is_some() && rest.len() <= LOCAL_TRIANGLES, "one chunk");
        let bounds: Vec<(f32, f32)> = rest.iter().map(|&a0| test.bounds(a0)).collect();
        let one = crate::check::bound::OneList::of(&p.positions, &p.indices, &bounds, |i| {
            Some(pk.shared.as_ref().unwrap().list[i]).filter(|&l| l != NO_LIST)
        })
        .expect("every corner on the one list");
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut rnd = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 40) as f32 / (1u64 << 24) as f32
        };
        let (mut proved, mut refused, mut stretched) = (0, 0, 0);
        for k in 0..200 {
            let s = [1.0, 0.9, 1.1, 1.9, 2.05, 0.49, 0.51, 3.0][k % 8];
            let reach = [1.0, 10.0, 1e3, 1e6][k / 8 % 4];
            let q = Quat::from_euler(glam::EulerRot::XYZ, 6.0 * rnd(), 6.0 * rnd(), 6.0 * rnd());
            let t = Vec3::new(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5) * reach;
            let palette = vec![Mat4::from_scale_rotation_translation(Vec3::splat(s), q, t)];
            let mut want = Vec::new();
            super::super::skin_positions(&p, &palette, &mut want);
            let mut want_flags = vec![false; rest.len()];
            let mut want_worst: Option<Worst> = None;
            for (t, ix) in p.indices.chunks_exact(3).enumerate() {
                if let Some((f, r)) = plain(&want, ix, rest[t], tiny, limit) {
                    want_flags[t] = true;
                    if want_worst.is_none_or(|w| f > w.0) {
                        want_worst = Some((f, t, r));
                    }
                }
            }
            let mut flags = vec![false; rest.len()];
            assert_eq!(test.batch(&palette, 1, 1, &mut flags), vec![want_worst], "pose {k}");
            assert_eq!(flags, want_flags, "pose {k}");
            let blended = pk.shared.as_ref().unwrap().blend_all(&palette, 1, 1);
            if one.proves(&blended[0]) {
                assert!(want_worst.is_none(), "pose {k}: proved, but the plain loop finds {want_worst:?}");
                proved += 1;
            } else {
                refused += 1;
            }
            stretched += want_worst.is_some() as usize;
        }
        assert!(
            proved >= 40 && refused >= 40 && stretched >= 40,
            "{proved} proved, {refused} not, {stretched} stretched"
        );
    }
}
