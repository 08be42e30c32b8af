//! Marching cubes over a regular grid (Lorensen & Cline 1987) into an indexed mesh: one
//! shared vertex per crossed grid edge, positions by linear interpolation along the edge,
//! triangles from the 256-case table in [`super::tables`].
//!
//! Speed comes from doing work only where the surface is: each grid row's "below the iso
//! value" flags are packed into 64-bit words, so crossed edges along x are `row ^ row >> 1`,
//! along y and z the XOR of neighbouring rows, and a cell row's active cells are a handful of
//! word operations — empty and full space costs a few instructions per 64 cells. Vertices are
//! made once per crossed edge (an edge pass, as in Flying Edges) and cells only look their
//! ids up. Slabs of z layers run in parallel (rayon), each writing into scratch that is kept
//! between frames, and are stitched with a prefix sum.

use bytemuck::{Pod, Zeroable};
use rayon::prelude::*;

use super::field::Grid;
use super::tables::TRI_TABLE;

/// One output vertex, as the renderer's dynamic meshes take it.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct MeshVertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
}

/// An indexed triangle mesh.
#[derive(Clone, Debug, Default)]
pub struct Mesh {
    pub vertices: Vec<MeshVertex>,
    pub indices: Vec<u32>,
}

impl Mesh {
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    pub fn clear(&mut self) {
        self.vertices.clear();
        self.indices.clear();
    }
}

/// Which cells to polygonize: `lo..hi` on every axis (cell `x` has corners `x` and `x + 1`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Region {
    pub lo: usize,
    pub hi: usize,
}

impl Region {
    /// Every cell of an `n`-point grid.
    pub fn all(n: usize) -> Self {
        Self { lo: 0, hi: n.saturating_sub(1) }
    }

    /// three.js's cells: corners 1..=res−2, i.e. `(res − 3)³` cells.
    pub fn three(res: usize) -> Self {
        Self { lo: 1, hi: res.saturating_sub(2).max(1) }
    }
}

/// Vertex normals: from the grid by central differences (what three.js and VTK do), unit
/// length or as the differences come (three.js's, left for the shader to normalize), or none
/// (the caller fills them, e.g. analytically from the field).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Normals {
    Grid,
    GridUnnormalized,
    None,
}

/// Crossing parameters are kept this far from an edge's ends, so that a value exactly at the
/// iso level never puts two vertices of one triangle on the same point: the smallest
/// triangle has an area of about (T_EPS·step)²/2.
pub const T_EPS: f32 = 1e-4;

/// `case` from the packed bits of a cell's four corner columns; swaps the bit order of the
/// rows at y+1 to the table's corner numbering (corners 3, 2 and 7, 6).
const fn case_lut() -> [u8; 256] {
    let mut lut = [0u8; 256];
    let mut k = 0;
    while k < 256 {
        let swapped = (k & 0b0011_0011) | (k & 0b0100_0100) << 1 | (k & 0b1000_1000) >> 1;
        lut[k] = swapped as u8;
        k += 1;
    }
    lut
}
const CASE: [u8; 256] = case_lut();

/// Indices (3 per triangle) of each case.
const TRI_INDICES: [u8; 256] = {
    let mut t = [0u8; 256];
    let mut c = 0;
    while c < 256 {
        t[c] = (super::tables::triangle_count(c) * 3) as u8;
        c += 1;
    }
    t
};

/// Points per axis the polygonizer takes (16 words of flags per row).
pub const MAX_POINTS: usize = 1024;

/// A slab runner specialized for `words` words per row (their loops unroll).
type SlabFn = fn(&Ctx, usize, usize, &mut Slab);

fn slab_fn(words: usize) -> Option<SlabFn> {
    macro_rules! by_words {
        ($($w:literal)*) => {
            match words {
                $($w => Some(run_slab::<$w> as SlabFn),)*
                _ => None,
            }
        };
    }
    by_words!(1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16)
}

/// Per-slab scratch, kept between frames.
#[derive(Default)]
struct Slab {
    /// Vertex ids by edge: x and y edges of two point layers, z edges between them.
    ids: Vec<u32>,
    mesh: Mesh,
    /// Vertices this slab owns (its top layer's belong to the next slab).
    own: usize,
}

/// Marching cubes with its scratch (bit rows, vertex-id layers, per-slab meshes), reused so
/// that a frame allocates nothing once the buffers have grown.
#[derive(Default)]
pub struct Polygonizer {
    /// Words per row.
    words: usize,
    /// Below-iso bits, `words` per row, rows `y + n·z`.
    bits: Vec<u64>,
    slabs: Vec<Slab>,
}

/// What a slab needs to read.
struct Ctx<'a> {
    grid: &'a Grid,
    iso: f32,
    region: Region,
    normals: Normals,
    bits: &'a [u64],
    /// Every point of the region has all six neighbours in the grid.
    inner: bool,
}

impl Ctx<'_> {
    /// Row (y, z) as `W` words (`W` = words, a constant so the word loops unroll).
    #[inline(always)]
    fn row_w<const W: usize>(&self, y: usize, z: usize) -> &[u64; W] {
        let at = (y + self.grid.n * z) * W;
        self.bits[at..at + W].try_into().expect("W words per row")
    }

    /// Bits `lo..=hi` (points) or `lo..hi` (edges and cells) of word `w`.
    fn mask(&self, w: usize, last: usize) -> u64 {
        let (lo, hi) = (self.region.lo, last);
        let start = w * 64;
        if hi < start || lo >= start + 64 {
            return 0;
        }
        let from = lo.saturating_sub(start);
        let to = (hi - start).min(63);
        (u64::MAX << from) & (u64::MAX >> (63 - to))
    }

    fn value(&self, x: usize, y: usize, z: usize) -> f32 {
        let n = self.grid.n;
        self.grid.values[x + n * (y + n * z)]
    }

    /// −∇d at a grid point by central differences (one-sided at the grid's faces).
    fn gradient(&self, x: usize, y: usize, z: usize) -> [f32; 3] {
        let n = self.grid.n;
        let d = |a: usize, b: usize, c: usize, axis: usize| {
            let (mut lo, mut hi) = ([a, b, c], [a, b, c]);
            lo[axis] = lo[axis].saturating_sub(1);
            hi[axis] = (hi[axis] + 1).min(n - 1);
            let span = (hi[axis] - lo[axis]).max(1) as f32;
            (self.value(lo[0], lo[1], lo[2]) - self.value(hi[0], hi[1], hi[2])) / span
        };
        [d(x, y, z, 0), d(x, y, z, 1), d(x, y, z, 2)]
    }

    /// −∇d at flat index `i` by central differences, when all six neighbours exist.
    #[inline(always)]
    fn gradient_inner(&self, i: usize) -> [f32; 3] {
        let (v, n) = (&self.grid.values, self.grid.n);
        let nn = n * n;
        [(v[i - 1] - v[i + 1]) * 0.5, (v[i - n] - v[i + n]) * 0.5, (v[i - nn] - v[i + nn]) * 0.5]
    }

    /// The vertex on the edge from point (x, y, z) one step along `axis`.
    #[inline(always)]
    fn vertex(&self, x: usize, y: usize, z: usize, axis: usize) -> MeshVertex {
        let n = self.grid.n;
        let i0 = x + n * (y + n * z);
        let i1 = i0 + [1, n, n * n][axis];
        let (v0, v1) = (self.grid.values[i0], self.grid.values[i1]);
        let t = ((self.iso - v0) / (v1 - v0)).clamp(T_EPS, 1.0 - T_EPS);
        let mut p = [x as f32, y as f32, z as f32];
        p[axis] += t;
        let g = self.grid;
        let position = [g.origin.x + p[0] * g.step, g.origin.y + p[1] * g.step, g.origin.z + p[2] * g.step];
        let normal = match self.normals {
            Normals::Grid | Normals::GridUnnormalized => {
                let (g0, g1) = if self.inner {
                    (self.gradient_inner(i0), self.gradient_inner(i1))
                } else {
                    let mut b = [x, y, z];
                    b[axis] += 1;
                    (self.gradient(x, y, z), self.gradient(b[0], b[1], b[2]))
                };
                let n: [f32; 3] = std::array::from_fn(|k| g0[k] + (g1[k] - g0[k]) * t);
                let len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
                if self.normals == Normals::GridUnnormalized {
                    n
                } else if len2 > 0.0 && len2.is_finite() {
                    let inv = 1.0 / len2.sqrt();
                    n.map(|c| c * inv)
                } else {
                    [0.0, 1.0, 0.0]
                }
            }
            Normals::None => [0.0; 3],
        };
        MeshVertex { position, normal }
    }
}

/// The set bits of `word` (index `w`) as absolute positions.
#[inline]
fn for_bits(mut word: u64, w: usize, mut f: impl FnMut(usize)) {
    while word != 0 {
        let b = word.trailing_zeros() as usize;
        f(w * 64 + b);
        word &= word - 1;
    }
}

/// `row >> 1` across word boundaries: bit x of the result is bit x+1 of the row.
#[inline]
fn shr1(row: &[u64], w: usize) -> u64 {
    let next = if w + 1 < row.len() { row[w + 1] << 63 } else { 0 };
    (row[w] >> 1) | next
}

/// Bits x and x+1 of a row.
#[inline]
fn two_bits(row: &[u64], x: usize) -> usize {
    let (w, b) = (x / 64, x % 64);
    let lo = (row[w] >> b) as usize;
    if b == 63 { (lo & 1) | (((row.get(w + 1).copied().unwrap_or(0) & 1) as usize) << 1) } else { lo & 3 }
}

impl Polygonizer {
    pub fn new() -> Self {
        Self::default()
    }

    /// Polygonizes `grid` at `iso` (inside: values ≥ iso) over `region` into `out`
    /// (cleared first), in as many slabs as the current rayon pool has threads.
    pub fn run(&mut self, grid: &Grid, iso: f32, region: Region, normals: Normals, out: &mut Mesh) {
        out.clear();
        let n = grid.n;
        if n < 2 || region.hi <= region.lo || region.hi >= n {
            return;
        }
        let Some(slab_fn) = slab_fn(n.div_ceil(64)) else {
            log::warn!("marching cubes: {n} points per axis is more than the {MAX_POINTS} supported");
            return;
        };
        self.classify(grid, iso, region);
        let cells = region.hi - region.lo;
        // Slabs of at least 16 layers, one per thread; small grids in one go.
        let slabs =
            if n * n * n < super::SLABS_MIN { 1 } else { rayon::current_num_threads().clamp(1, (cells / 16).max(1)) };
        self.slabs.resize_with(slabs.max(self.slabs.len()), Slab::default);
        let inner = region.lo >= 1 && region.hi + 2 <= n;
        let ctx = Ctx { grid, iso, region, normals, bits: &self.bits, inner };
        let layers = |s: usize| (region.lo + cells * s / slabs, region.lo + cells * (s + 1) / slabs);
        if slabs == 1 {
            let slab = &mut self.slabs[0];
            std::mem::swap(&mut slab.mesh, out);
            slab_fn(&ctx, region.lo, region.hi, slab);
            std::mem::swap(&mut slab.mesh, out);
            return;
        }
        self.slabs[..slabs].par_iter_mut().enumerate().for_each(|(s, slab)| {
            let (z0, z1) = layers(s);
            slab_fn(&ctx, z0, z1, slab);
        });
        // Stitch: slab s's top layer is slab s+1's first block, in the same order.
        let slabs = &mut self.slabs[..slabs];
        let last = slabs.len() - 1;
        slabs[last].own = slabs[last].mesh.vertices.len();
        let mut vbase = Vec::with_capacity(slabs.len() + 1);
        let mut ibase = Vec::with_capacity(slabs.len() + 1);
        let (mut v, mut i) = (0usize, 0usize);
        for s in slabs.iter() {
            vbase.push(v);
            ibase.push(i);
            v += s.own;
            i += s.mesh.indices.len();
        }
        vbase.push(v);
        out.vertices.resize(v, MeshVertex::default());
        out.indices.resize(i, 0);
        let mut vparts = Vec::with_capacity(slabs.len());
        let mut iparts = Vec::with_capacity(slabs.len());
        let (mut vrest, mut irest) = (&mut out.vertices[..], &mut out.indices[..]);
        for s in slabs.iter() {
            let (a, b) = vrest.split_at_mut(s.own);
            vparts.push(a);
            vrest = b;
            let (a, b) = irest.split_at_mut(s.mesh.indices.len());
            iparts.push(a);
            irest = b;
        }
        slabs.par_iter().zip(vparts).zip(iparts).enumerate().for_each(|(k, ((s, vp), ip))| {
            vp.copy_from_slice(&s.mesh.vertices[..s.own]);
            let (own, base, next) = (s.own as u32, vbase[k] as u32, vbase[k + 1] as u32);
            for (d, &src) in ip.iter_mut().zip(&s.mesh.indices) {
                *d = if src < own { base + src } else { next + (src - own) };
            }
        });
    }

    /// Packs "value < iso" for every point row of the region into bit rows.
    fn classify(&mut self, grid: &Grid, iso: f32, region: Region) {
        let n = grid.n;
        let words = n.div_ceil(64);
        self.words = words;
        self.bits.resize(n * n * words, 0);
        let (lo, hi) = (region.lo, region.hi);
        super::for_each_layer(&mut self.bits, n * words, |z, layer| {
            if z < lo || z > hi {
                return;
            }
            let values = &grid.values[n * n * z..n * n * (z + 1)];
            super::simd::classify_layer(values, n, lo..=hi, iso, words, layer);
        });
    }
}

/// Slab of cell layers `z0..z1`: vertices of point layers z0..=z1 (x and y edges) and of the
/// z edges between them, then triangles; vertex order L(z0), Z(z0), L(z0+1), …, Z(z1−1), L(z1)
/// so that L(z1) comes last and is the next slab's first block.
fn run_slab<const W: usize>(ctx: &Ctx, z0: usize, z1: usize, slab: &mut Slab) {
    let n = ctx.grid.n;
    let nn = n * n;
    slab.ids.resize(5 * nn, u32::MAX);
    slab.mesh.clear();
    let (ids, mesh) = (&mut slab.ids, &mut slab.mesh);
    // Layout of `ids`: [x edges of layer A | y edges of A | x of B | y of B | z edges].
    let (mut a, mut b) = (0usize, 2 * nn);
    let zoff = 4 * nn;
    layer_xy::<W>(ctx, z0, &mut ids[a..a + 2 * nn], mesh);
    for z in z0..z1 {
        z_edges::<W>(ctx, z, &mut ids[zoff..zoff + nn], mesh);
        if z + 1 == z1 {
            slab.own = mesh.vertices.len();
        }
        layer_xy::<W>(ctx, z + 1, &mut ids[b..b + 2 * nn], mesh);
        cells::<W>(ctx, z, ids, [a, a + nn, b, b + nn, zoff], mesh);
        std::mem::swap(&mut a, &mut b);
    }
}

/// Vertices on the crossed x and y edges of point layer `z`; ids into `ids[..nn]` (x) and
/// `ids[nn..]` (y), indexed `x + n·y`.
fn layer_xy<const W: usize>(ctx: &Ctx, z: usize, ids: &mut [u32], mesh: &mut Mesh) {
    let n = ctx.grid.n;
    let (lo, hi) = (ctx.region.lo, ctx.region.hi);
    let (xids, yids) = ids.split_at_mut(n * n);
    for y in lo..=hi {
        let row = ctx.row_w::<W>(y, z);
        for w in 0..W {
            let cross = (row[w] ^ shr1(row, w)) & ctx.mask(w, hi - 1);
            for_bits(cross, w, |x| {
                xids[x + n * y] = mesh.vertices.len() as u32;
                mesh.vertices.push(ctx.vertex(x, y, z, 0));
            });
        }
        if y < hi {
            let up = ctx.row_w::<W>(y + 1, z);
            for w in 0..W {
                let cross = (row[w] ^ up[w]) & ctx.mask(w, hi);
                for_bits(cross, w, |x| {
                    yids[x + n * y] = mesh.vertices.len() as u32;
                    mesh.vertices.push(ctx.vertex(x, y, z, 1));
                });
            }
        }
    }
}

/// Vertices on the crossed z edges between point layers `z` and `z + 1`.
fn z_edges<const W: usize>(ctx: &Ctx, z: usize, ids: &mut [u32], mesh: &mut Mesh) {
    let n = ctx.grid.n;
    let (lo, hi) = (ctx.region.lo, ctx.region.hi);
    for y in lo..=hi {
        let (r0, r1) = (ctx.row_w::<W>(y, z), ctx.row_w::<W>(y, z + 1));
        for w in 0..W {
            let cross = (r0[w] ^ r1[w]) & ctx.mask(w, hi);
            for_bits(cross, w, |x| {
                ids[x + n * y] = mesh.vertices.len() as u32;
                mesh.vertices.push(ctx.vertex(x, y, z, 2));
            });
        }
    }
}

/// Triangles of cell layer `z`. `bases`: where x/y ids of layer z, x/y of layer z+1 and the
/// z ids start in `ids`.
fn cells<const W: usize>(ctx: &Ctx, z: usize, ids: &[u32], bases: [usize; 5], mesh: &mut Mesh) {
    let n = ctx.grid.n;
    let (lo, hi) = (ctx.region.lo, ctx.region.hi);
    let [xa, ya, xb, yb, zz] = bases;
    // Where each table edge's id lives, relative to the cell's `x + n·y` (padded to 16 so a
    // masked edge number needs no bounds check).
    let off: [usize; 16] = [xa, ya + 1, xa + n, ya, xb, yb + 1, xb + n, yb, zz, zz + 1, zz + n + 1, zz + n, 0, 0, 0, 0];
    for y in lo..hi {
        let (r00, r10, r01, r11) =
            (ctx.row_w::<W>(y, z), ctx.row_w::<W>(y + 1, z), ctx.row_w::<W>(y, z + 1), ctx.row_w::<W>(y + 1, z + 1));
        for w in 0..W {
            let all = r00[w] & r10[w] & r01[w] & r11[w];
            let any = r00[w] | r10[w] | r01[w] | r11[w];
            let all_next = shr1(r00, w) & shr1(r10, w) & shr1(r01, w) & shr1(r11, w);
            let any_next = shr1(r00, w) | shr1(r10, w) | shr1(r01, w) | shr1(r11, w);
            let active = (any | any_next) & !(all & all_next) & ctx.mask(w, hi - 1);
            for_bits(active, w, |x| {
                let k = two_bits(r00, x) | two_bits(r10, x) << 2 | two_bits(r01, x) << 4 | two_bits(r11, x) << 6;
                let case = CASE[k] as usize;
                let c = x + n * y;
                // Always 15 lookups straight into the spare capacity (a table row's unused
                // entries are −1, which the mask sends to a valid slot), so there is no
                // loop whose length depends on the case; then the length grows by the case's
                // count.
                let count = TRI_INDICES[case] as usize;
                let len = mesh.indices.len();
                mesh.indices.reserve(15);
                let spare = &mut mesh.indices.spare_capacity_mut()[..15];
                for (slot, &e) in spare.iter_mut().zip(&TRI_TABLE[case][..15]) {
                    slot.write(ids[off[e as usize & 15] + c]);
                }
                // SAFETY: `count` ≤ 15 and the first 15 spare slots were written just above.
                unsafe { mesh.indices.set_len(len + count) };
            });
        }
    }
}
