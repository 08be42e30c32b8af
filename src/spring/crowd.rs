//! Many characters of one rig stepped together: the crowd path of the spring job.
//!
//! [`SpringRig::step`] is exact and general (f64, every descendant posed again after each
//! head turns); a crowd of the same character needs neither the generality nor a whole pose
//! per joint. [`CrowdRig`] takes a rig whose springs are plain chains (each tail the head's
//! child, no center space, colliders not under a spring head, chain bases not moved by
//! another spring) and [`Crowd`] keeps the state of many characters packed [`LANES`] to a
//! block, one lane per character (structure of arrays, so each operation runs across the
//! block's characters at once). A step walks each chain down from its base's world frame,
//! places each collider once per block, allocates nothing, and runs the blocks in parallel
//! (rayon); [`Crowd::steps`] runs a frame's steps block by block in one pass. The arithmetic
//! is the f64 job's, in [`Lane`] precision with fused multiply-adds, rearranged where that
//! saves work without changing the result beyond rounding (each step's start-of-step tails
//! carried from the last step's by the base's motion, `now · was⁻¹` worked out once per
//! base, instead of the chain walked twice; where a chain's base is a rotation times a
//! scale and its links' scales are uniform — a character's usual case — `rest⁻¹·m⁻¹·v` as
//! `rest⁻¹·mᵀ·v` and the rest axis unit by the base's 1/σ, else by the adjugate alone
//! (only the direction is used), its rows made before the tail is known; the arc
//! quaternion and the rest rotation folded into one constant map of that unnormalized
//! direction and its length; one `1/|q|²` giving both the unit rotation and the next
//! frame); `tests::crowd_*`, `tests::the_general_path_*` and
//! `tests::the_conformal_path_and_the_general_path_agree` bound the difference. A chain's
//! bound skips the colliders out of its reach, which changes no float
//! (`tests::the_chain_bound_changes_no_float`).
//!
//! 16 characters a block: each [`W`] is two AVX registers, so every instruction stream
//! carries two independent chains of dependent operations (a chain's joints depend each on
//! the last; with 8 the core waited on one). `sinew bench springs`, 2 threads: 0.85 ms
//! against 0.95 with 8 lanes in one alternating run; 32 lanes were not vectorized.

use std::ops::{Add, Div, Mul, Neg, Sub};

use glam::{DMat3, DQuat, DVec3, Mat4, Quat, Vec3};
use rayon::prelude::*;

use super::SpringRig;
use crate::scene::vrm::ColliderShape;
use crate::scene::{Scene, Transform};

/// The precision of the packed arithmetic: f32; f64 lanes followed the f64 job more
/// closely (about 9e-6 of the chain length against 5.1e-5 in
/// `tests::crowd_follows_the_f64_job…`) at 2.3× the time (`sinew bench springs`, 8 lanes).
pub type Lane = f32;
/// Characters per block.
pub const LANES: usize = 16;
/// The sign bit of a [`Lane`].
const SIGN: u32 = 1 << 31;
/// The least positive [`Lane`].
const TINY: Lane = Lane::from_bits(1);

/// A yes or no per character: all bits set or none, so comparisons, `and` and selects are
/// plain vector compares and bit operations.
#[derive(Clone, Copy, Debug)]
#[repr(align(32))]
struct Mask([u32; LANES]);

impl Mask {
    #[inline(always)]
    fn splat(b: bool) -> Mask {
        Mask([if b { u32::MAX } else { 0 }; LANES])
    }
    #[inline(always)]
    fn or(self, o: Mask) -> Mask {
        Mask(std::array::from_fn(|i| self.0[i] | o.0[i]))
    }
}

/// One number per character of a block (aligned as an AVX register).
#[derive(Clone, Copy, Debug)]
#[repr(align(32))]
struct W([Lane; LANES]);

macro_rules! lanewise {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for W {
            type Output = W;
            #[inline(always)]
            fn $f(self, o: W) -> W {
                W(std::array::from_fn(|i| self.0[i] $op o.0[i]))
            }
        }
    };
}
lanewise!(Add, add, +);
lanewise!(Sub, sub, -);
lanewise!(Mul, mul, *);
lanewise!(Div, div, /);

impl Neg for W {
    type Output = W;
    #[inline(always)]
    fn neg(self) -> W {
        W(self.0.map(|v| -v))
    }
}

impl W {
    #[inline(always)]
    fn splat(v: Lane) -> W {
        W([v; LANES])
    }
    /// `self · b + c` with one rounding (a fused multiply-add: one instruction where the
    /// step is built with FMA, the C library's exact `fmaf` elsewhere, so the same floats).
    #[inline(always)]
    fn madd(self, b: W, c: W) -> W {
        W(std::array::from_fn(|i| self.0[i].mul_add(b.0[i], c.0[i])))
    }
    #[inline(always)]
    fn sqrt(self) -> W {
        W(self.0.map(|v| v.sqrt()))
    }
    /// Where `self` is finite and at least `lo` (≥ 0; NaN fails), by the bits: non-negative
    /// floats order as their bits do as integers, so two integer compares (the float
    /// compares against ∞ were compiled lane by lane, as scalar class tests).
    #[inline(always)]
    fn within(self, lo: Lane) -> Mask {
        let (lo, inf) = (lo.to_bits() as i32, Lane::INFINITY.to_bits() as i32);
        Mask(std::array::from_fn(|i| {
            let b = self.0[i].to_bits() as i32;
            if lo <= b && b < inf { u32::MAX } else { 0 }
        }))
    }
    #[inline(always)]
    fn lt(self, o: W) -> Mask {
        Mask(std::array::from_fn(|i| if self.0[i] < o.0[i] { u32::MAX } else { 0 }))
    }
    #[inline(always)]
    fn le(self, o: W) -> Mask {
        Mask(std::array::from_fn(|i| if self.0[i] <= o.0[i] { u32::MAX } else { 0 }))
    }
    /// `self` with its sign flipped where `o` is negative (a multiply by ±1, by bits).
    #[inline(always)]
    fn times_sign_of(self, o: W) -> W {
        W(std::array::from_fn(|i| Lane::from_bits(self.0[i].to_bits() ^ (o.0[i].to_bits() & SIGN))))
    }
    #[inline(always)]
    fn abs(self) -> W {
        W(self.0.map(|v| Lane::from_bits(v.to_bits() & !SIGN)))
    }
    /// `a` where `m`, else `b`, by bits.
    #[inline(always)]
    fn select(m: Mask, a: W, b: W) -> W {
        W(std::array::from_fn(|i| Lane::from_bits((a.0[i].to_bits() & m.0[i]) | (b.0[i].to_bits() & !m.0[i]))))
    }
}

#[inline(always)]
fn and(a: Mask, b: Mask) -> Mask {
    Mask(std::array::from_fn(|i| a.0[i] & b.0[i]))
}

/// The least lane, or NaN if one is NaN (such a gap skips nothing: no reach is below it).
/// By integer keys that order as the floats do (the float minimum had compiled lane by
/// lane, a branch per lane for NaN); a NaN lane's key is 0, whose float is a NaN.
#[inline(always)]
fn lowest(w: W) -> Lane {
    let keys: [u32; LANES] = std::array::from_fn(|i| {
        let (v, b) = (w.0[i], w.0[i].to_bits());
        let key = if b & SIGN != 0 { !b } else { b | SIGN };
        if v.is_nan() { 0 } else { key }
    });
    let k = keys.iter().fold(u32::MAX, |a, &b| a.min(b));
    Lane::from_bits(if k & SIGN != 0 { k & !SIGN } else { !k })
}

/// The greatest lane of lanes that are not negative; NaN if one is NaN or negative (such a
/// reach skips nothing). Non-negative floats order as their bits, so an integer maximum
/// (the float one had compiled lane by lane, a branch per lane for NaN).
#[inline(always)]
fn highest(w: W) -> Lane {
    let bits: [u32; LANES] = std::array::from_fn(|i| {
        let b = w.0[i].to_bits();
        if b & SIGN != 0 { u32::MAX } else { b }
    });
    Lane::from_bits(bits.iter().fold(0, |a, &b| a.max(b)))
}

#[inline(always)]
fn any(m: Mask) -> bool {
    m.0.iter().fold(0, |a, &b| a | b) != 0
}

#[inline(always)]
fn all(m: Mask) -> bool {
    m.0.iter().fold(u32::MAX, |a, &b| a & b) == u32::MAX
}

/// A vector per character.
#[derive(Clone, Copy, Debug)]
struct V3 {
    x: W,
    y: W,
    z: W,
}

impl Add for V3 {
    type Output = V3;
    #[inline(always)]
    fn add(self, o: V3) -> V3 {
        V3 { x: self.x + o.x, y: self.y + o.y, z: self.z + o.z }
    }
}

impl Sub for V3 {
    type Output = V3;
    #[inline(always)]
    fn sub(self, o: V3) -> V3 {
        V3 { x: self.x - o.x, y: self.y - o.y, z: self.z - o.z }
    }
}

impl Mul<W> for V3 {
    type Output = V3;
    #[inline(always)]
    fn mul(self, s: W) -> V3 {
        V3 { x: self.x * s, y: self.y * s, z: self.z * s }
    }
}

impl V3 {
    const ZERO: V3 = V3 { x: W([0.0; LANES]), y: W([0.0; LANES]), z: W([0.0; LANES]) };

    #[inline(always)]
    fn splat(v: [Lane; 3]) -> V3 {
        V3 { x: W::splat(v[0]), y: W::splat(v[1]), z: W::splat(v[2]) }
    }
    #[inline(always)]
    fn dot(self, o: V3) -> W {
        self.z.madd(o.z, self.y.madd(o.y, self.x * o.x))
    }
    /// `self · s + c`, fused.
    #[inline(always)]
    fn madd(self, s: W, c: V3) -> V3 {
        V3 { x: self.x.madd(s, c.x), y: self.y.madd(s, c.y), z: self.z.madd(s, c.z) }
    }
    #[inline(always)]
    fn cross(self, o: V3) -> V3 {
        V3 { x: self.y * o.z - self.z * o.y, y: self.z * o.x - self.x * o.z, z: self.x * o.y - self.y * o.x }
    }
    #[inline(always)]
    fn select(m: Mask, a: V3, b: V3) -> V3 {
        V3 { x: W::select(m, a.x, b.x), y: W::select(m, a.y, b.y), z: W::select(m, a.z, b.z) }
    }
    /// glam's `normalize_or_zero`: times the reciprocal length, zero where that is not finite.
    #[inline(always)]
    fn normalize_or_zero(self) -> V3 {
        let rcp = W::splat(1.0) / self.dot(self).sqrt();
        // Finite and above zero (NaN fails both).
        let ok = rcp.within(TINY);
        V3::select(ok, self * rcp, V3::ZERO)
    }
    fn set(&mut self, l: usize, v: DVec3) {
        (self.x.0[l], self.y.0[l], self.z.0[l]) = (v.x as Lane, v.y as Lane, v.z as Lane);
    }
    fn get(&self, l: usize) -> DVec3 {
        DVec3::new(self.x.0[l] as f64, self.y.0[l] as f64, self.z.0[l] as f64)
    }
}

/// A 3×3 matrix per character, by columns.
#[derive(Clone, Copy, Debug)]
struct M3([V3; 3]);

impl M3 {
    #[inline(always)]
    fn mul_vec(&self, v: V3) -> V3 {
        self.0[2].madd(v.z, self.0[1].madd(v.y, self.0[0] * v.x))
    }
    /// `self · v + t`, fused.
    #[inline(always)]
    fn mul_vec_add(&self, v: V3, t: V3) -> V3 {
        self.0[2].madd(v.z, self.0[1].madd(v.y, self.0[0].madd(v.x, t)))
    }
    #[inline(always)]
    fn mul(&self, o: &M3) -> M3 {
        M3([self.mul_vec(o.0[0]), self.mul_vec(o.0[1]), self.mul_vec(o.0[2])])
    }
    /// The adjugate's rows (`det · self⁻¹` by rows) and the determinant.
    #[inline(always)]
    fn adjugate(&self) -> ([V3; 3], W) {
        let [a, b, c] = self.0;
        let bc = b.cross(c);
        ([bc, c.cross(a), a.cross(b)], a.dot(bc))
    }
    /// `self · o` for `o` given by rows.
    #[inline(always)]
    fn mul_rows(&self, rows: &[V3; 3]) -> M3 {
        let col = |j: fn(&V3) -> W| V3 { x: j(&rows[0]), y: j(&rows[1]), z: j(&rows[2]) };
        M3([self.mul_vec(col(|r| r.x)), self.mul_vec(col(|r| r.y)), self.mul_vec(col(|r| r.z))])
    }
}

/// A constant 3×3 matrix (the rig's), by columns.
type C3 = [[Lane; 3]; 3];

/// An affine frame per character (a node's world matrix).
#[derive(Clone, Copy, Debug)]
struct Frame {
    m: M3,
    t: V3,
}

impl Frame {
    #[inline(always)]
    fn point(&self, p: [Lane; 3]) -> V3 {
        self.m.mul_vec_add(V3::splat(p), self.t)
    }
    /// The frame of a link's head under this one, turned by `q` (a unit quaternion).
    #[inline(always)]
    fn child(&self, link: &Link, q: &Q) -> Frame {
        self.child_at(link, q.matrix(), self.point(link.t))
    }
    /// [`Self::child`] by the rotation matrix `r`, with the head `self.point(link.t)` at hand.
    #[inline(always)]
    fn child_at(&self, link: &Link, r: M3, head: V3) -> Frame {
        let s = link.scale;
        // Always multiplied (by 1 is exact): a branch on the rig's unit scale made the
        // compiler break the rotation into lanes and gather them again.
        let rs = M3([r.0[0] * W::splat(s[0]), r.0[1] * W::splat(s[1]), r.0[2] * W::splat(s[2])]);
        Frame { m: self.m.mul(&rs), t: head }
    }
    fn set(&mut self, l: usize, m: &Mat4) {
        let cols = [m.x_axis, m.y_axis, m.z_axis];
        for (c, v) in self.m.0.iter_mut().zip(cols) {
            c.set(l, v.truncate().as_dvec3());
        }
        self.t.set(l, m.w_axis.truncate().as_dvec3());
    }
}

/// A rotation per character.
#[derive(Clone, Copy, Debug)]
struct Q {
    x: W,
    y: W,
    z: W,
    w: W,
}

impl Q {
    #[inline(always)]
    fn splat(q: [Lane; 4]) -> Q {
        Q { x: W::splat(q[0]), y: W::splat(q[1]), z: W::splat(q[2]), w: W::splat(q[3]) }
    }
    /// The rotation matrix of a unit quaternion.
    #[inline(always)]
    fn matrix(self) -> M3 {
        self.matrix_by(self.x + self.x, self.y + self.y, self.z + self.z)
    }
    /// The rotation matrix of any nonzero quaternion given `1/|q|²` (`2/|q|²` in place of
    /// 2: no root, and no normalized quaternion needed first).
    #[inline(always)]
    fn matrix_by_inverse_norm2(self, r: W) -> M3 {
        let s = r + r;
        self.matrix_by(self.x * s, self.y * s, self.z * s)
    }
    #[inline(always)]
    fn scale(self, s: W) -> Q {
        Q { x: self.x * s, y: self.y * s, z: self.z * s, w: self.w * s }
    }
    #[inline(always)]
    fn dot(self, o: Q) -> W {
        self.w.madd(o.w, self.z.madd(o.z, self.y.madd(o.y, self.x * o.x)))
    }
    #[inline(always)]
    fn matrix_by(self, x2: W, y2: W, z2: W) -> M3 {
        let one = W::splat(1.0);
        let (xx, xy, xz) = (self.x * x2, self.x * y2, self.x * z2);
        let (yy, yz, zz) = (self.y * y2, self.y * z2, self.z * z2);
        let (wx, wy, wz) = (self.w * x2, self.w * y2, self.w * z2);
        M3([
            V3 { x: one - (yy + zz), y: xy + wz, z: xz - wy },
            V3 { x: xy - wz, y: one - (xx + zz), z: yz + wx },
            V3 { x: xz + wy, y: yz - wx, z: one - (xx + yy) },
        ])
    }
    #[inline(always)]
    fn select(m: Mask, a: Q, b: Q) -> Q {
        Q { x: W::select(m, a.x, b.x), y: W::select(m, a.y, b.y), z: W::select(m, a.z, b.z), w: W::select(m, a.w, b.w) }
    }
    // The cast is needed when `Lane` is f64.
    #[allow(clippy::unnecessary_cast)]
    fn get(&self, l: usize) -> Quat {
        Quat::from_xyzw(self.x.0[l] as f32, self.y.0[l] as f32, self.z.0[l] as f32, self.w.0[l] as f32)
    }
}

/// One head → tail pair of a chain, its rest geometry and settings in lane precision.
#[derive(Clone, Debug)]
struct Link {
    node: usize,
    child: usize,
    /// The head's rest translation and scale, and the tail's translation under the head.
    t: [Lane; 3],
    scale: [Lane; 3],
    tail_t: [Lane; 3],
    /// The inverse of the head's rest rotation·scale, and the rest axis under the head's
    /// parent (rotation·scale·axis) and under the head.
    rest_inv: C3,
    axis_parent: [Lane; 3],
    axis: [Lane; 3],
    /// `axis_parent` over its length and the scales of the chain's links above this one:
    /// in a conformal chain (see [`Chain::conformal`]) the parent's matrix times this, times
    /// 1/σ of the chain's base, is the rest axis in world space at unit length.
    axis_conformal: [Lane; 3],
    /// The scales of the chain's links above this one over this one's own: in a conformal
    /// chain, σ of the base times this times the bone's length is the length of the tail's
    /// direction under the rest frame (`rest⁻¹·mᵀ·v`, its rest a rotation times a scale).
    len_conformal: Lane,
    /// The head's rotation for a direction `u` under its rest frame, unnormalized, is
    /// `turn · u + rotation · |u|` (the arc quaternion `[axis × u, |u| + axis · u]`, which is
    /// `|u|` times glam's `from_rotation_arc(axis, u/|u|)`, after the rest rotation; rows
    /// x, y, z, w); `flip` is the turn where `u` is opposite the axis (a half turn about an
    /// axis across it).
    turn: [[Lane; 3]; 4],
    flip: [Lane; 4],
    rotation: [Lane; 4],
    keep: Lane,
    stiffness: Lane,
    gravity: [Lane; 3],
    hit: Lane,
    colliders: Vec<usize>,
}

#[derive(Clone, Debug)]
struct Chain {
    /// Index into [`CrowdRig::inputs`] of the first head's parent.
    base: usize,
    links: std::ops::Range<usize>,
    length: Lane,
    /// The colliders any of its links tests (for the chain's bound), and the largest hit
    /// radius among its links.
    colliders: Vec<usize>,
    hit: Lane,
    /// Every link's scale the same along its three axes (up to sign), and the chain's scales
    /// multiplied from the base within 1e-4…1e4: a base frame that is a rotation times a
    /// scale (σ) makes every frame down the chain one too, whose inverse is its transpose
    /// over σ² ([`Block::step_chain`]'s conformal path).
    conformal: bool,
}

#[derive(Clone, Copy, Debug)]
struct Shape {
    input: usize,
    a: [Lane; 3],
    /// The capsule's tail (None: a sphere).
    b: Option<[Lane; 3]>,
    radius: Lane,
}

/// A [`SpringRig`] in the form the crowd path runs (shared by every character).
#[derive(Clone, Debug)]
pub struct CrowdRig {
    /// The nodes whose world matrices each character gives a step: the chains' bases, then
    /// the colliders' nodes.
    pub inputs: Vec<usize>,
    /// The inputs that are some chain's base, each once.
    base_inputs: Vec<usize>,
    chains: Vec<Chain>,
    links: Vec<Link>,
    shapes: Vec<Shape>,
    /// Whether a chain skips the colliders its bound puts out of reach (the same floats
    /// either way; off in tests to show it).
    pub(crate) bound: bool,
    /// Whether a chain whose base is a rotation times a scale takes the conformal path (the
    /// transpose for the inverse; off in tests to compare the general path).
    pub(crate) conformal: bool,
}

/// [`Link::turn`]: the rest rotation times the arc quaternion's linear part, column by
/// column (`[axis × e_j, axis · e_j]` for each unit vector `e_j`), as rows.
fn turn_rows(rotation: DQuat, axis: DVec3) -> [[Lane; 3]; 4] {
    let cols = [DVec3::X, DVec3::Y, DVec3::Z].map(|e| {
        let c = axis.cross(e);
        (rotation * DQuat::from_xyzw(c.x, c.y, c.z, axis.dot(e))).to_array()
    });
    std::array::from_fn(|i| std::array::from_fn(|j| cols[j][i] as Lane))
}

/// [`Link::flip`]: the rest rotation after a half turn about an axis across `axis`
/// (glam's choice in `from_rotation_arc` for opposite vectors).
fn flip_of(rotation: DQuat, axis: DVec3) -> [Lane; 4] {
    let half = DQuat::from_axis_angle(axis.any_orthonormal_vector(), std::f64::consts::PI);
    (rotation * half).normalize().to_array().map(|v| v as Lane)
}

/// `v` over its length and `scale` (zero where `v` is).
fn unit_over(v: DVec3, scale: f64) -> DVec3 {
    let l = v.length();
    if l > 0.0 { v / (l * scale) } else { DVec3::ZERO }
}

fn lane3(v: DVec3) -> [Lane; 3] {
    [v.x as Lane, v.y as Lane, v.z as Lane]
}

fn input_of(inputs: &mut Vec<usize>, node: usize) -> usize {
    inputs.iter().position(|&n| n == node).unwrap_or_else(|| {
        inputs.push(node);
        inputs.len() - 1
    })
}

impl CrowdRig {
    /// The crowd form of `rig` (made from `scene`), or why its springs are not plain chains.
    pub fn new(scene: &Scene, rig: &SpringRig) -> Result<Self, String> {
        let moved = |n: usize| rig.pairs.iter().any(|p| p.node == n || p.descendants.contains(&n));
        let (mut inputs, mut chains, mut links) = (Vec::new(), Vec::new(), Vec::new());
        for (s, &(length, first)) in rig.chains.iter().enumerate() {
            let count = rig.pairs.iter().filter(|p| p.spring == s).count();
            let mut at = Some(first);
            let start = links.len();
            // The scales multiplied from the base down to the current link's parent, and
            // whether every link's scale so far is uniform.
            let (mut above, mut uniform) = (1.0f64, true);
            while let Some(k) = at {
                let p = &rig.pairs[k];
                if p.center.is_some() {
                    return Err(format!("spring {s} has a center space"));
                }
                if scene.nodes[p.child].parent != Some(p.node) {
                    return Err(format!("spring {s}: node {} is not node {}'s child", p.child, p.node));
                }
                let rest = DMat3::from_mat4(p.initial_local);
                let node = &scene.nodes[p.node];
                let j = &p.joint;
                links.push(Link {
                    node: p.node,
                    child: p.child,
                    t: lane3(node.rest.translation.as_dvec3()),
                    scale: lane3(node.rest.scale.as_dvec3()),
                    tail_t: lane3(scene.nodes[p.child].rest.translation.as_dvec3()),
                    rest_inv: rest.inverse().to_cols_array_2d().map(|c| c.map(|v| v as Lane)),
                    axis_parent: lane3(rest * p.axis),
                    axis: lane3(p.axis),
                    axis_conformal: lane3(unit_over(rest * p.axis, above)),
                    len_conformal: {
                        let own = node.rest.scale.abs().x as f64;
                        if own > 0.0 { (above / own) as Lane } else { 0.0 }
                    },
                    turn: turn_rows(p.initial_rotation, p.axis),
                    flip: flip_of(p.initial_rotation, p.axis),
                    rotation: p.initial_rotation.to_array().map(|v| v as Lane),
                    keep: 1.0 - j.drag_force as Lane,
                    stiffness: j.stiffness as Lane,
                    gravity: lane3(j.gravity_dir.as_dvec3() * j.gravity_power as f64),
                    hit: j.hit_radius as Lane,
                    colliders: p.colliders.clone(),
                });
                let sc = node.rest.scale.abs().as_dvec3();
                uniform &= sc.x == sc.y && sc.y == sc.z;
                above *= sc.x;
                uniform &= (1e-4..=1e4).contains(&above);
                at = rig.pairs.iter().position(|q| q.spring == s && q.node == p.child);
            }
            if links.len() - start != count {
                return Err(format!("spring {s}'s joints are not one chain"));
            }
            let Some(base) = scene.nodes[rig.pairs[first].node].parent.filter(|&b| !moved(b)) else {
                return Err(format!("spring {s}'s first joint has no parent, or a spring moves it"));
            };
            let mut colliders: Vec<usize> = links[start..].iter().flat_map(|l: &Link| l.colliders.clone()).collect();
            colliders.sort_unstable();
            colliders.dedup();
            let hit = links[start..].iter().map(|l: &Link| l.hit).fold(0.0, Lane::max);
            let base = input_of(&mut inputs, base);
            let range = start..links.len();
            chains.push(Chain { base, links: range, length: length as Lane, colliders, hit, conformal: uniform });
        }
        let mut shapes = Vec::new();
        for (c, &(node, shape)) in rig.colliders.iter().enumerate() {
            if rig.moving[c] {
                return Err(format!("collider {c} hangs under a spring joint"));
            }
            let input = input_of(&mut inputs, node);
            shapes.push(match shape {
                ColliderShape::Sphere { offset, radius } => {
                    Shape { input, a: lane3(offset.as_dvec3()), b: None, radius: radius as Lane }
                }
                ColliderShape::Capsule { offset, tail, radius } => Shape {
                    input,
                    a: lane3(offset.as_dvec3()),
                    b: Some(lane3(tail.as_dvec3())),
                    radius: radius as Lane,
                },
            });
        }
        let mut base_inputs: Vec<usize> = chains.iter().map(|c: &Chain| c.base).collect();
        base_inputs.sort_unstable();
        base_inputs.dedup();
        Ok(Self { inputs, base_inputs, chains, links, shapes, bound: true, conformal: true })
    }

    /// A crowd of `characters` characters, not ready (the first step resets them).
    pub fn crowd(&self, characters: usize) -> Crowd {
        let frame = Frame { m: M3([V3::ZERO; 3]), t: V3::ZERO };
        let block = Block {
            current: vec![V3::ZERO; self.links.len()],
            prev: vec![V3::ZERO; self.links.len()],
            rotations: self.links.iter().map(|l| Q::splat(l.rotation)).collect(),
            roots: vec![V3::ZERO; self.chains.len()],
            ready: false,
            frames: vec![frame; self.inputs.len()],
            shapes: vec![
                WorldShape {
                    a: V3::ZERO,
                    ab: V3::ZERO,
                    len2: W::splat(0.0),
                    radius: W::splat(0.0),
                    mid: V3::ZERO,
                    bound: W::splat(0.0),
                    sphere: true
                };
                self.shapes.len()
            ],
            tails: vec![V3::ZERO; self.links.len()],
            ends: vec![V3::ZERO; self.links.len()],
            bases: vec![frame; self.inputs.len()],
            base_steps: vec![
                BaseStep {
                    carry: frame.m,
                    carry_ok: false,
                    conformal: false,
                    sigma: W::splat(0.0),
                    inv_sigma: W::splat(0.0)
                };
                self.inputs.len()
            ],
            gaps: vec![Lane::NEG_INFINITY; self.shapes.len()],
        };
        Crowd { characters, blocks: vec![block; characters.div_ceil(LANES)] }
    }
}

/// A collider placed in world space for a block's characters (see [`super::WorldShape`]).
#[derive(Clone, Copy, Debug)]
struct WorldShape {
    a: V3,
    ab: V3,
    len2: W,
    radius: W,
    /// A capsule's middle and a radius about it a little over half its length plus its
    /// radius: a point farther than that (plus the hit radius) cannot touch it.
    mid: V3,
    bound: W,
    /// A sphere: `ab` is zero, the nearest point `a` (the rig's, the same in every lane).
    sphere: bool,
}

/// What a step needs of a chain base's motion, worked out once per base (chains share them).
#[derive(Clone, Copy, Debug)]
struct BaseStep {
    /// `now · was⁻¹` (the last step's ends carried to this step's base), where the last
    /// base has an inverse in every lane (`carry_ok`).
    carry: M3,
    carry_ok: bool,
    /// The base's matrix is a rotation times a scale σ in every lane, σ and 1/σ.
    conformal: bool,
    sigma: W,
    inv_sigma: W,
}

/// [`LANES`] characters' state and the scratch of their step.
#[derive(Clone, Debug)]
struct Block {
    current: Vec<V3>,
    prev: Vec<V3>,
    rotations: Vec<Q>,
    roots: Vec<V3>,
    ready: bool,
    frames: Vec<Frame>,
    shapes: Vec<WorldShape>,
    /// Each bone's tail where the frames put it at the start of this step (scratch).
    tails: Vec<V3>,
    /// Each bone's tail where the frames put it at the end of the last step, under the
    /// inputs of that step (`bases`): this step's `tails` are those moved with the inputs.
    ends: Vec<V3>,
    bases: Vec<Frame>,
    /// Per input that is a chain base (scratch).
    base_steps: Vec<BaseStep>,
    /// Per collider, for the chain being stepped: how far beyond the collider's reach the
    /// chain's root is in the lane where it is nearest (scratch; see [`Block::gaps`]).
    gaps: Vec<Lane>,
}

/// The spring state of many characters of one [`CrowdRig`], packed by blocks of [`LANES`].
#[derive(Clone, Debug)]
pub struct Crowd {
    characters: usize,
    blocks: Vec<Block>,
}

/// The rows of `rest⁻¹ · m⁻¹` up to a positive factor (the adjugate times det's sign: no
/// division; only the direction of the product is used) for a link below a parent of world
/// matrix `m`, and where `m` has an inverse. Made before the tail is known, so the tail's
/// direction under the rest frame is one matrix-vector product after it.
#[inline(always)]
fn local_rows(link: &Link, m: &M3) -> ([V3; 3], Mask) {
    let ([a, b, d], det) = m.adjugate();
    let sign = |r: V3| V3 { x: r.x.times_sign_of(det), y: r.y.times_sign_of(det), z: r.z.times_sign_of(det) };
    let (a, b, d) = (sign(a), sign(b), sign(d));
    let c = &link.rest_inv;
    let row = |i: usize| d.madd(W::splat(c[2][i]), b.madd(W::splat(c[1][i]), a * W::splat(c[0][i])));
    ([row(0), row(1), row(2)], det.abs().within(TINY))
}

/// Where `m` is a rotation times a scale σ (its columns at right angles and of one length,
/// within 1e-6 of σ², and σ² within 1e-20…1e20), σ and 1/σ: its inverse is then `mᵀ/σ²`.
#[inline(always)]
fn conformal_scale(m: &M3) -> (Mask, W, W) {
    let [a, b, c] = m.0;
    let s2 = a.dot(a);
    let tol = s2 * W::splat(1e-6);
    let small = |x: W| x.abs().lt(tol);
    let ok = and(and(small(b.dot(b) - s2), small(c.dot(c) - s2)), and(small(a.dot(b)), small(a.dot(c))));
    let ok = and(and(ok, small(b.dot(c))), and(W::splat(1e-20).le(s2), s2.le(W::splat(1e20))));
    let sigma = s2.sqrt();
    (ok, sigma, W::splat(1.0) / sigma)
}

/// `p` put at `length` from `head` (along `fallback` where `p` is on `head`).
#[inline(always)]
fn keep_length(head: V3, p: V3, length: W, fallback: V3) -> V3 {
    let d = p - head;
    let l2 = d.dot(d);
    let dir = V3::select(W::splat(0.0).lt(l2), d * (W::splat(1.0) / l2.sqrt()), fallback);
    dir.madd(length, head)
}

impl Crowd {
    pub fn len(&self) -> usize {
        self.characters
    }

    pub fn is_empty(&self) -> bool {
        self.characters == 0
    }

    /// One step of `dt` seconds for every character. `inputs` holds each character's world
    /// matrices of [`CrowdRig::inputs`], character by character. A character not ready yet,
    /// or whose chain root moved more than two chain lengths (a teleport), is reset instead,
    /// as [`SpringRig::step`] does.
    pub fn step(&mut self, rig: &CrowdRig, inputs: &[Mat4], dt: f64) -> Result<(), String> {
        self.steps(rig, inputs, 1, dt)
    }

    /// `steps` steps of `dt` seconds in one pass: `inputs` holds the matrices of each step
    /// in turn (each as [`Self::step`] takes them). The same floats as `steps` calls of
    /// [`Self::step`]; a block runs all its steps while its state is in the cache, and the
    /// threads meet once (the viewer's 60 Hz frame is two 1/120 s steps).
    pub fn steps(&mut self, rig: &CrowdRig, inputs: &[Mat4], steps: usize, dt: f64) -> Result<(), String> {
        let (per, n) = (rig.inputs.len(), self.characters);
        if inputs.len() != steps * n * per {
            return Err(format!("{} input matrices for {n} characters × {per} × {steps} steps", inputs.len()));
        }
        if n == 0 {
            return Ok(());
        }
        self.blocks.par_iter_mut().enumerate().for_each(|(b, block)| {
            // By index, not `chunks_exact`: a rig with no springs has no inputs (size 0).
            for s in 0..steps {
                block.load(&inputs[s * n * per..(s + 1) * n * per], b, n, per);
                block.step_fast(rig, dt as Lane);
            }
        });
        Ok(())
    }

    /// Character `c`'s spring joints' rotations written into its locals.
    pub fn apply(&self, rig: &CrowdRig, c: usize, local: &mut [Transform]) {
        let (b, l) = (c / LANES, c % LANES);
        for (k, link) in rig.links.iter().enumerate() {
            local[link.node].rotation = self.blocks[b].rotations[k].get(l);
        }
    }

    /// Character `c`'s tails in world space, each with its node.
    pub fn tails(&self, rig: &CrowdRig, c: usize) -> Vec<(usize, Vec3)> {
        let (b, l) = (c / LANES, c % LANES);
        rig.links.iter().enumerate().map(|(k, link)| (link.child, self.blocks[b].current[k].get(l).as_vec3())).collect()
    }
}

impl Block {
    /// Block `b`'s frames from the characters' input matrices (`per` a character; a part
    /// block repeats its last character in the spare lanes).
    fn load(&mut self, inputs: &[Mat4], b: usize, n: usize, per: usize) {
        for l in 0..LANES {
            let c = (b * LANES + l).min(n - 1);
            for (f, m) in self.frames.iter_mut().zip(&inputs[c * per..(c + 1) * per]) {
                f.set(l, m);
            }
        }
    }

    /// [`Self::step`] compiled for AVX2 where the CPU has it (one 8-lane register per [`W`]
    /// instead of two SSE ones; the same IEEE operations, so the same results), else the
    /// portable build.
    fn step_fast(&mut self, rig: &CrowdRig, dt: Lane) {
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
            // SAFETY: the CPU has AVX2 and FMA (checked above).
            unsafe { self.step_avx2(rig, dt) };
            return;
        }
        self.step(rig, dt);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn step_avx2(&mut self, rig: &CrowdRig, dt: Lane) {
        self.step(rig, dt);
    }

    #[inline(always)]
    fn step(&mut self, rig: &CrowdRig, dt: Lane) {
        for (w, s) in self.shapes.iter_mut().zip(&rig.shapes) {
            let f = &self.frames[s.input];
            let a = f.point(s.a);
            // A match, not `map_or`: its closure was compiled outside the AVX2 build (a call
            // and scalar `fmaf`s per capsule).
            let ab = match s.b {
                Some(b) => f.point(b) - a,
                None => V3::ZERO,
            };
            let (len2, radius) = (ab.dot(ab), W::splat(s.radius));
            // 1e-3 of slack over the exact bound, far more than its rounding.
            let bound = (len2.sqrt() * W::splat(0.5) + radius) * W::splat(1.001) + W::splat(1e-6);
            *w = WorldShape { a, ab, len2, radius, mid: a + ab * W::splat(0.5), bound, sphere: s.b.is_none() };
        }
        let mut reset = Mask::splat(!self.ready);
        for (chain, root) in rig.chains.iter().zip(&self.roots) {
            let now = self.frames[chain.base].point(rig.links[chain.links.start].t);
            let d = now - *root;
            let limit = W::splat(2.0 * chain.length);
            let far = (limit * limit).lt(d.dot(d));
            reset = reset.or(far);
        }
        if self.ready {
            for &b in &rig.base_inputs {
                let (now, was) = (&self.frames[b], &self.bases[b]);
                let (rows, det) = was.m.adjugate();
                let carry_ok = all(det.abs().within(TINY));
                let inv = W::splat(1.0) / det;
                let carry = now.m.mul_rows(&[rows[0] * inv, rows[1] * inv, rows[2] * inv]);
                let (ok, sigma, inv_sigma) = conformal_scale(&now.m);
                self.base_steps[b] = BaseStep { carry, carry_ok, conformal: all(ok), sigma, inv_sigma };
            }
        }
        for (s, chain) in rig.chains.iter().enumerate() {
            if self.ready {
                let base = self.base_steps[chain.base];
                if rig.conformal && chain.conformal && base.conformal {
                    self.step_chain::<true>(rig, chain, dt, base.sigma, base.inv_sigma);
                } else {
                    self.step_chain::<false>(rig, chain, dt, W::splat(0.0), W::splat(0.0));
                }
            }
            if any(reset) {
                self.reset_chain(rig, chain, reset);
            }
            self.roots[s] = self.frames[chain.base].point(rig.links[chain.links.start].t);
        }
        self.bases.copy_from_slice(&self.frames);
        self.ready = true;
    }

    #[inline(always)]
    fn reset_chain(&mut self, rig: &CrowdRig, chain: &Chain, mask: Mask) {
        let mut f = self.frames[chain.base];
        for k in chain.links.clone() {
            let link = &rig.links[k];
            let q = Q::splat(link.rotation);
            f = f.child(link, &q);
            let tail = f.point(link.tail_t);
            self.rotations[k] = Q::select(mask, q, self.rotations[k]);
            self.current[k] = V3::select(mask, tail, self.current[k]);
            self.prev[k] = V3::select(mask, tail, self.prev[k]);
            self.ends[k] = V3::select(mask, tail, self.ends[k]);
        }
    }

    /// Each bone's tail at the start of the step, posed by the last step's rotations on this
    /// step's base: the last step's ends carried by the base's motion (`now · was⁻¹`, one
    /// matrix per chain instead of the chain's frames again), or, where the last base has
    /// no inverse, the frames walked down again.
    #[inline(always)]
    fn start_tails(&mut self, rig: &CrowdRig, chain: &Chain) {
        let (now, was) = (self.frames[chain.base], self.bases[chain.base]);
        let base = &self.base_steps[chain.base];
        if !base.carry_ok {
            let mut f = now;
            for k in chain.links.clone() {
                f = f.child(&rig.links[k], &self.rotations[k]);
                self.tails[k] = f.point(rig.links[k].tail_t);
            }
            return;
        }
        let m = base.carry;
        for k in chain.links.clone() {
            self.tails[k] = m.mul_vec_add(self.ends[k] - was.t, now.t);
        }
    }

    /// One step of `chain`. `CONFORMAL`: the base's matrix is a rotation times a scale σ
    /// (1/σ is `inv_sigma`) and so is every frame down the chain (see [`Chain::conformal`]):
    /// a frame's inverse is its transpose over σ², so the tail's direction under the rest
    /// frame is `rest⁻¹ · mᵀ · v` (no adjugate), and the rest axis in world space is unit by
    /// 1/σ (no root). Else the general path, by the adjugate.
    #[inline(always)]
    fn step_chain<const CONFORMAL: bool>(&mut self, rig: &CrowdRig, chain: &Chain, dt: Lane, sigma: W, inv_sigma: W) {
        // Each bone's length is measured to where its tail was at the start of the step.
        self.start_tails(rig, chain);
        let mut parent = self.frames[chain.base];
        let root = parent.point(rig.links[chain.links.start].t);
        if rig.bound {
            self.gaps(chain, root);
        }
        for k in chain.links.clone() {
            let link = &rig.links[k];
            let head = parent.point(link.t);
            // The last bone's tail is this head (a chain: each tail is the next head).
            if k > chain.links.start {
                self.ends[k - 1] = head;
            }
            let d = self.tails[k] - head;
            let length = d.dot(d).sqrt();
            let (rows, ok, axis) = if CONFORMAL {
                let axis = parent.m.mul_vec(V3::splat(link.axis_conformal)) * inv_sigma;
                ([V3::ZERO; 3], Mask::splat(true), axis)
            } else {
                let (rows, ok) = local_rows(link, &parent.m);
                (rows, ok, parent.m.mul_vec(V3::splat(link.axis_parent)).normalize_or_zero())
            };
            let (current, prev) = (self.current[k], self.prev[k]);
            let inertia = (current - prev).madd(W::splat(link.keep), current);
            let next = axis.madd(W::splat(link.stiffness * dt), inertia) + V3::splat(link.gravity) * W::splat(dt);
            let mut next = keep_length(head, next, length, axis);
            // Every candidate of this link lies at `length` from its head: within `reach`
            // of the root (the triangle inequality), so a collider whose gap is wider than
            // that touches none of them (exact; see `gaps`). The lanes' largest distance
            // plus their largest length is at least their largest sum: one scalar root.
            let reach = if rig.bound {
                let r = head - root;
                (highest(r.dot(r)).sqrt() + highest(length)) * 1.001
            } else {
                Lane::INFINITY
            };
            for &c in &link.colliders {
                if reach < self.gaps[c] {
                    continue;
                }
                next = self.collide(c, link.hit, head, next, length, axis);
            }
            self.prev[k] = current;
            self.current[k] = next;
            let v = next - head;
            let u = if CONFORMAL {
                let m = &parent.m.0;
                let w = V3 { x: m[0].dot(v), y: m[1].dot(v), z: m[2].dot(v) };
                let c = &link.rest_inv;
                V3::splat(c[2]).madd(w.z, V3::splat(c[1]).madd(w.y, V3::splat(c[0]) * w.x))
            } else {
                V3 { x: rows[0].dot(v), y: rows[1].dot(v), z: rows[2].dot(v) }
            };
            // |u|: in a conformal chain σ of the parent's frame times the bone's length (the
            // tail was put at `length` from the head) over the rest's scale: no root.
            let len = if CONFORMAL { length * (sigma * W::splat(link.len_conformal)) } else { u.dot(u).sqrt() };
            let turn = turn(link, ok, u, len);
            // 1/|q|² once: the unit rotation by its root, the frame by twice it (doubling is
            // exact, so the same floats as 2/|q|²).
            let r = W::splat(1.0) / turn.dot(turn);
            self.rotations[k] = turn.scale(r.sqrt());
            parent = parent.child_at(link, turn.matrix_by_inverse_norm2(r), head);
        }
        if let Some(last) = chain.links.clone().last() {
            self.ends[last] = parent.point(rig.links[last].tail_t);
        }
    }

    /// The chain's bound, per collider it tests: its `root`'s distance to the collider's
    /// middle less its reach (the collider's bound, grown by the chain's largest hit radius,
    /// with 1e-3 of slack and 1e-5 of the coordinates' size for rounding) in the lane where
    /// that is least. A point nearer the root than that in every lane touches nothing.
    #[inline(always)]
    fn gaps(&mut self, chain: &Chain, root: V3) {
        let size = |v: V3| v.x.abs() + v.y.abs() + v.z.abs();
        for &c in &chain.colliders {
            let s = &self.shapes[c];
            let d = root - s.mid;
            let slack = (size(root) + size(s.mid)) * W::splat(1e-5) + W::splat(1e-6);
            let gap = d.dot(d).sqrt() - (s.bound + W::splat(chain.hit)) * W::splat(1.001) - slack;
            self.gaps[c] = lowest(gap);
        }
    }

    /// `next` pushed out of collider `c` (grown by `hit`) where it is inside, the length kept.
    #[inline(always)]
    fn collide(&self, c: usize, hit: Lane, head: V3, next: V3, length: W, axis: V3) -> V3 {
        let s = &self.shapes[c];
        let zero = W::splat(0.0);
        let d = if s.sphere {
            next - s.a
        } else {
            // Far from the capsule's middle in every lane: it touches nothing (exact: the
            // bound is over the true reach), and the projection below is not needed.
            let m = next - s.mid;
            let bound = W::splat(hit) + s.bound;
            if !any(m.dot(m).lt(bound * bound)) {
                return next;
            }
            let along = s.ab.dot(next - s.a);
            // 0 where `along ≤ 0`, else 1 where `len2 ≤ along`, else the ratio, lane by lane
            // by selects (the division's other lanes are thrown away).
            let t = W::select(along.le(zero), zero, W::select(s.len2.le(along), W::splat(1.0), along / s.len2));
            next - (s.a + s.ab * t)
        };
        // Squared distances first: most tails touch nothing, and then no root is taken.
        let len2 = d.dot(d);
        let reach = W::splat(hit) + s.radius;
        if !any(len2.lt(reach * reach)) {
            return next;
        }
        let len = len2.sqrt();
        let dist = len - reach;
        let inside = and(dist.lt(zero), zero.lt(len));
        let pushed = keep_length(head, next + d * (-dist / len), length, axis);
        V3::select(inside, pushed, next)
    }
}

/// The head's rotation, unnormalized, for its tail's direction `u` under the rest frame (up
/// to a positive factor): its rest rotation turned by the arc from the rest axis to `u`
/// ([`Link::turn`]: glam's `from_rotation_arc` scaled by `|u|`, so `u` is not normalized).
/// `len` is |u| (in a conformal chain worked out from the bone's length, no root). Where
/// `u` is zero, not finite, or the parent has no inverse (`ok` false), the rest rotation;
/// where it is opposite the axis, [`Link::flip`].
#[inline(always)]
fn turn(link: &Link, ok: Mask, u: V3, len: W) -> Q {
    let t = &link.turn;
    let r = link.rotation;
    let row = |i: usize| {
        u.z.madd(W::splat(t[i][2]), u.y.madd(W::splat(t[i][1]), u.x.madd(W::splat(t[i][0]), len * W::splat(r[i]))))
    };
    let q = Q { x: row(0), y: row(1), z: row(2), w: row(3) };
    // As `normalize_or_zero` decides: 1/|u| finite and above zero.
    let ok = and(ok, len.within(1.0 / Lane::MAX));
    let q = Q::select(ok, q, Q::splat(r));
    let axis = V3::splat(link.axis);
    // `axis · u < -|u|·(1 - 2ε)` by squares, of `u` itself (`len` may be |u| rounded
    // otherwise): exactly opposite directions are found on either path.
    let (au, near) = (axis.dot(u), W::splat((1.0 - 2.0 * Lane::EPSILON) * (1.0 - 2.0 * Lane::EPSILON)));
    let opposite = and(and(ok, au.lt(W::splat(0.0))), (u.dot(u) * near).lt(au * au));
    if any(opposite) { Q::select(opposite, Q::splat(link.flip), q) } else { q }
}

#[cfg(test)]
mod tests;
