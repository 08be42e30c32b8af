//! Two-bone and aim solves side by side, one per SIMD lane (f32 SoA, as the packed sampling
//! path of `anim::sample` keeps its lanes): the crowd's path, where lane i is one limb of
//! character i. The math is [`super::two_bone`]'s — the law of cosines about the hinge axis,
//! the end onto the start→target line, the mid joint into the pole's half-plane — written
//! branch-free over lanes (each branch of the scalar solve is a lane mask here).
//!
//! The solves are generic over [`Lanes`]: four lanes in glam's `Vec4`, or eight in [`F8`] (two
//! `Vec4`s, each operation done on both). Eight lanes are not there for width: the solve is one
//! long chain of dependent square roots and divisions, so one quad alone leaves the core
//! waiting on latencies, and a second independent quad in the same instructions fills them.
//! Each lane sees the same operations in the same order at either width, so the same bits.
//!
//! Differences from [`super::two_bone::TwoBoneJob`]: positions and frames come as lanes rather
//! than matrices, and the hinge axis is given in world space (the crowd finds it from the
//! clip's bend in world space, so going through the mid joint's frame and back is a waste).
//! The outputs are the world rotations (for refreshing the moved globals as a rigid motion
//! about each pivot) as well as the local corrections.

use std::ops::{Add, BitAnd, Div, Mul, Neg, Sub};

use glam::{BVec4A, Mat3A, Mat4, Quat, Vec3, Vec3A, Vec4};

pub(crate) use super::two_bone::sqrt4;
use super::two_bone::{TwoBoneJob, soften_reach};

/// A lane mask: which lanes a comparison held in.
pub trait LaneMask: Copy + BitAnd<Output = Self> {
    fn any(self) -> bool;
    fn all(self) -> bool;
    /// Lane `i`.
    fn test(&self, i: usize) -> bool;
}

/// A register's worth (or two) of f32 lanes: what the packed solves are written over.
pub trait Lanes:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
{
    type Mask: LaneMask;
    /// How many lanes.
    const N: usize;
    const ZERO: Self;
    const ONE: Self;
    const NEG_ONE: Self;
    fn splat(v: f32) -> Self;
    /// Lane `i` is `f(i)`.
    fn from_fn(f: impl FnMut(usize) -> f32) -> Self;
    /// Lane `i`.
    fn lane(self, i: usize) -> f32;
    fn sqrt(self) -> Self;
    fn recip(self) -> Self;
    fn abs(self) -> Self;
    fn max(self, o: Self) -> Self;
    fn min(self, o: Self) -> Self;
    fn clamp(self, lo: Self, hi: Self) -> Self;
    fn cmpgt(self, o: Self) -> Self::Mask;
    fn cmplt(self, o: Self) -> Self::Mask;
    fn cmpge(self, o: Self) -> Self::Mask;
    fn cmple(self, o: Self) -> Self::Mask;
    fn cmpne(self, o: Self) -> Self::Mask;
    /// Lane by lane: `a` where `mask`, else `b`.
    fn select(mask: Self::Mask, a: Self, b: Self) -> Self;
}

impl LaneMask for BVec4A {
    #[inline(always)]
    fn any(self) -> bool {
        BVec4A::any(self)
    }
    #[inline(always)]
    fn all(self) -> bool {
        BVec4A::all(self)
    }
    #[inline(always)]
    fn test(&self, i: usize) -> bool {
        BVec4A::test(*self, i)
    }
}

impl Lanes for Vec4 {
    type Mask = BVec4A;
    const N: usize = 4;
    const ZERO: Self = Vec4::ZERO;
    const ONE: Self = Vec4::ONE;
    const NEG_ONE: Self = Vec4::NEG_ONE;
    #[inline(always)]
    fn splat(v: f32) -> Self {
        Vec4::splat(v)
    }
    #[inline(always)]
    fn from_fn(f: impl FnMut(usize) -> f32) -> Self {
        Vec4::from_array(std::array::from_fn(f))
    }
    #[inline(always)]
    fn lane(self, i: usize) -> f32 {
        self[i]
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        sqrt4(self)
    }
    #[inline(always)]
    fn recip(self) -> Self {
        Vec4::recip(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Vec4::abs(self)
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        Vec4::max(self, o)
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        Vec4::min(self, o)
    }
    #[inline(always)]
    fn clamp(self, lo: Self, hi: Self) -> Self {
        Vec4::clamp(self, lo, hi)
    }
    #[inline(always)]
    fn cmpgt(self, o: Self) -> BVec4A {
        Vec4::cmpgt(self, o)
    }
    #[inline(always)]
    fn cmplt(self, o: Self) -> BVec4A {
        Vec4::cmplt(self, o)
    }
    #[inline(always)]
    fn cmpge(self, o: Self) -> BVec4A {
        Vec4::cmpge(self, o)
    }
    #[inline(always)]
    fn cmple(self, o: Self) -> BVec4A {
        Vec4::cmple(self, o)
    }
    #[inline(always)]
    fn cmpne(self, o: Self) -> BVec4A {
        Vec4::cmpne(self, o)
    }
    #[inline(always)]
    fn select(mask: BVec4A, a: Self, b: Self) -> Self {
        Vec4::select(mask, a, b)
    }
}

/// Eight lanes as two `Vec4`s (lanes 0–3, 4–7): every operation on both halves, two
/// independent chains in one instruction stream.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct F8(pub Vec4, pub Vec4);

/// [`F8`]'s mask.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct M8(pub BVec4A, pub BVec4A);

impl BitAnd for M8 {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        M8(self.0 & o.0, self.1 & o.1)
    }
}

impl LaneMask for M8 {
    #[inline(always)]
    fn any(self) -> bool {
        (self.0 | self.1).any()
    }
    #[inline(always)]
    fn all(self) -> bool {
        (self.0 & self.1).all()
    }
    #[inline(always)]
    fn test(&self, i: usize) -> bool {
        if i < 4 { self.0.test(i) } else { self.1.test(i - 4) }
    }
}

macro_rules! f8_binop {
    ($tr:ident, $f:ident) => {
        impl $tr for F8 {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                F8(self.0.$f(o.0), self.1.$f(o.1))
            }
        }
    };
}
f8_binop!(Add, add);
f8_binop!(Sub, sub);
f8_binop!(Mul, mul);
f8_binop!(Div, div);

impl Neg for F8 {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        F8(-self.0, -self.1)
    }
}

impl Lanes for F8 {
    type Mask = M8;
    const N: usize = 8;
    const ZERO: Self = F8(Vec4::ZERO, Vec4::ZERO);
    const ONE: Self = F8(Vec4::ONE, Vec4::ONE);
    const NEG_ONE: Self = F8(Vec4::NEG_ONE, Vec4::NEG_ONE);
    #[inline(always)]
    fn splat(v: f32) -> Self {
        F8(Vec4::splat(v), Vec4::splat(v))
    }
    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f32) -> Self {
        let lo = Vec4::from_array(std::array::from_fn(&mut f));
        F8(lo, Vec4::from_array(std::array::from_fn(|i| f(i + 4))))
    }
    #[inline(always)]
    fn lane(self, i: usize) -> f32 {
        if i < 4 { self.0[i] } else { self.1[i - 4] }
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F8(sqrt4(self.0), sqrt4(self.1))
    }
    #[inline(always)]
    fn recip(self) -> Self {
        F8(self.0.recip(), self.1.recip())
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F8(self.0.abs(), self.1.abs())
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        F8(self.0.max(o.0), self.1.max(o.1))
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        F8(self.0.min(o.0), self.1.min(o.1))
    }
    #[inline(always)]
    fn clamp(self, lo: Self, hi: Self) -> Self {
        F8(self.0.clamp(lo.0, hi.0), self.1.clamp(lo.1, hi.1))
    }
    #[inline(always)]
    fn cmpgt(self, o: Self) -> M8 {
        M8(self.0.cmpgt(o.0), self.1.cmpgt(o.1))
    }
    #[inline(always)]
    fn cmplt(self, o: Self) -> M8 {
        M8(self.0.cmplt(o.0), self.1.cmplt(o.1))
    }
    #[inline(always)]
    fn cmpge(self, o: Self) -> M8 {
        M8(self.0.cmpge(o.0), self.1.cmpge(o.1))
    }
    #[inline(always)]
    fn cmple(self, o: Self) -> M8 {
        M8(self.0.cmple(o.0), self.1.cmple(o.1))
    }
    #[inline(always)]
    fn cmpne(self, o: Self) -> M8 {
        M8(self.0.cmpne(o.0), self.1.cmpne(o.1))
    }
    #[inline(always)]
    fn select(m: M8, a: Self, b: Self) -> Self {
        F8(Vec4::select(m.0, a.0, b.0), Vec4::select(m.1, a.1, b.1))
    }
}

/// Eight lanes as two quads, for the code that gathers inputs and writes results back a quad
/// at a time around an eight-lane solve: [`F8`], or [`A8`] in the AVX2 path.
pub trait Octet: Lanes {
    /// Lanes 0–3 from `lo`, 4–7 from `hi`.
    fn pair(lo: Vec4, hi: Vec4) -> Self;
    /// Lanes 0–3 and 4–7.
    fn halves(self) -> [Vec4; 2];
}

impl Octet for F8 {
    #[inline(always)]
    fn pair(lo: Vec4, hi: Vec4) -> Self {
        F8(lo, hi)
    }
    #[inline(always)]
    fn halves(self) -> [Vec4; 2] {
        [self.0, self.1]
    }
}

#[cfg(target_arch = "x86_64")]
pub(crate) use avx::A8;

/// Eight lanes in one 256-bit AVX register: the operations `Vec4`'s SSE code does (the same
/// instructions, twice as wide; `select` as a blend, bit for bit the same on comparison masks).
///
/// Only for code compiled for AVX2 and run on a CPU that has it: the operations are AVX
/// instructions whatever the caller's target features (`ik::bench`'s AVX2 crowd path is the
/// one user, behind `is_x86_feature_detected!`).
#[cfg(target_arch = "x86_64")]
mod avx {
    use std::arch::x86_64::*;
    use std::ops::{Add, BitAnd, Div, Mul, Neg, Sub};

    use glam::Vec4;

    use super::{LaneMask, Lanes, Octet};

    /// Eight f32 lanes in a `__m256`.
    #[derive(Clone, Copy, Debug)]
    pub struct A8(__m256);

    /// [`A8`]'s mask (all bits of a lane set or clear).
    #[derive(Clone, Copy, Debug)]
    pub struct MA8(__m256);

    const fn splat_const(v: f32) -> A8 {
        // SAFETY: a __m256 is eight f32s; building one runs no AVX instruction.
        A8(unsafe { std::mem::transmute::<[f32; 8], __m256>([v; 8]) })
    }

    // SAFETY (every `unsafe` block below): AVX instructions, which this type is documented
    // to be used with only where the CPU has them.
    impl BitAnd for MA8 {
        type Output = Self;
        #[inline(always)]
        fn bitand(self, o: Self) -> Self {
            MA8(unsafe { _mm256_and_ps(self.0, o.0) })
        }
    }

    impl LaneMask for MA8 {
        #[inline(always)]
        fn any(self) -> bool {
            unsafe { _mm256_movemask_ps(self.0) != 0 }
        }
        #[inline(always)]
        fn all(self) -> bool {
            unsafe { _mm256_movemask_ps(self.0) == 0xff }
        }
        #[inline(always)]
        fn test(&self, i: usize) -> bool {
            unsafe { (_mm256_movemask_ps(self.0) >> i) & 1 != 0 }
        }
    }

    macro_rules! a8_binop {
        ($tr:ident, $f:ident, $op:ident) => {
            impl $tr for A8 {
                type Output = Self;
                #[inline(always)]
                fn $f(self, o: Self) -> Self {
                    A8(unsafe { $op(self.0, o.0) })
                }
            }
        };
    }
    a8_binop!(Add, add, _mm256_add_ps);
    a8_binop!(Sub, sub, _mm256_sub_ps);
    a8_binop!(Mul, mul, _mm256_mul_ps);
    a8_binop!(Div, div, _mm256_div_ps);

    impl Neg for A8 {
        type Output = Self;
        #[inline(always)]
        fn neg(self) -> Self {
            A8(unsafe { _mm256_xor_ps(_mm256_set1_ps(-0.0), self.0) })
        }
    }

    macro_rules! a8_cmp {
        ($f:ident, $pred:ident) => {
            #[inline(always)]
            fn $f(self, o: Self) -> MA8 {
                MA8(unsafe { _mm256_cmp_ps::<$pred>(self.0, o.0) })
            }
        };
    }

    impl Lanes for A8 {
        type Mask = MA8;
        const N: usize = 8;
        const ZERO: Self = splat_const(0.0);
        const ONE: Self = splat_const(1.0);
        const NEG_ONE: Self = splat_const(-1.0);
        #[inline(always)]
        fn splat(v: f32) -> Self {
            A8(unsafe { _mm256_set1_ps(v) })
        }
        #[inline(always)]
        fn from_fn(f: impl FnMut(usize) -> f32) -> Self {
            let a: [f32; 8] = std::array::from_fn(f);
            A8(unsafe { _mm256_loadu_ps(a.as_ptr()) })
        }
        #[inline(always)]
        fn lane(self, i: usize) -> f32 {
            // SAFETY: a __m256 is eight f32s.
            let a = unsafe { std::mem::transmute::<__m256, [f32; 8]>(self.0) };
            a[i]
        }
        #[inline(always)]
        fn sqrt(self) -> Self {
            A8(unsafe { _mm256_sqrt_ps(self.0) })
        }
        #[inline(always)]
        fn recip(self) -> Self {
            // As glam's SSE `recip`: a true division.
            A8(unsafe { _mm256_div_ps(_mm256_set1_ps(1.0), self.0) })
        }
        #[inline(always)]
        fn abs(self) -> Self {
            A8(unsafe { _mm256_and_ps(self.0, _mm256_castsi256_ps(_mm256_set1_epi32(0x7fff_ffff))) })
        }
        #[inline(always)]
        fn max(self, o: Self) -> Self {
            A8(unsafe { _mm256_max_ps(self.0, o.0) })
        }
        #[inline(always)]
        fn min(self, o: Self) -> Self {
            A8(unsafe { _mm256_min_ps(self.0, o.0) })
        }
        #[inline(always)]
        fn clamp(self, lo: Self, hi: Self) -> Self {
            // glam's order: max with the floor, then min with the ceiling.
            self.max(lo).min(hi)
        }
        // The predicates of SSE's cmpgt/lt/ge/le (ordered) and cmpneq (unordered).
        a8_cmp!(cmpgt, _CMP_GT_OS);
        a8_cmp!(cmplt, _CMP_LT_OS);
        a8_cmp!(cmpge, _CMP_GE_OS);
        a8_cmp!(cmple, _CMP_LE_OS);
        a8_cmp!(cmpne, _CMP_NEQ_UQ);
        #[inline(always)]
        fn select(m: MA8, a: Self, b: Self) -> Self {
            A8(unsafe { _mm256_blendv_ps(b.0, a.0, m.0) })
        }
    }

    impl Octet for A8 {
        #[inline(always)]
        fn pair(lo: Vec4, hi: Vec4) -> Self {
            A8(unsafe { _mm256_set_m128(hi.into(), lo.into()) })
        }
        #[inline(always)]
        fn halves(self) -> [Vec4; 2] {
            unsafe { [_mm256_castps256_ps128(self.0).into(), _mm256_extractf128_ps::<1>(self.0).into()] }
        }
    }
}

/// 3-vectors, one per lane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct V3<L> {
    pub x: L,
    pub y: L,
    pub z: L,
}

/// Quaternions, one per lane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Q<L> {
    pub x: L,
    pub y: L,
    pub z: L,
    pub w: L,
}

/// Four 3-vectors, one per lane.
pub type V3x4 = V3<Vec4>;
/// Four quaternions, one per lane.
pub type Q4 = Q<Vec4>;

impl<L: Lanes> V3<L> {
    pub const ZERO: Self = Self { x: L::ZERO, y: L::ZERO, z: L::ZERO };

    /// The same vector in every lane.
    #[inline(always)]
    pub fn splat(v: Vec3) -> Self {
        Self { x: L::splat(v.x), y: L::splat(v.y), z: L::splat(v.z) }
    }

    /// Lane `i`.
    #[inline(always)]
    pub fn lane(&self, i: usize) -> Vec3 {
        Vec3::new(self.x.lane(i), self.y.lane(i), self.z.lane(i))
    }

    #[inline(always)]
    pub fn dot(self, o: Self) -> L {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    #[inline(always)]
    pub fn cross(self, o: Self) -> Self {
        Self { x: self.y * o.z - self.z * o.y, y: self.z * o.x - self.x * o.z, z: self.x * o.y - self.y * o.x }
    }

    #[inline(always)]
    pub fn length_squared(self) -> L {
        self.dot(self)
    }

    #[inline(always)]
    pub fn scale(self, s: L) -> Self {
        Self { x: self.x * s, y: self.y * s, z: self.z * s }
    }

    /// Lane by lane: `a` where `mask`, else `b`.
    #[inline(always)]
    pub fn select(mask: L::Mask, a: Self, b: Self) -> Self {
        Self { x: L::select(mask, a.x, b.x), y: L::select(mask, a.y, b.y), z: L::select(mask, a.z, b.z) }
    }
}

impl V3<Vec4> {
    /// Lane i is `v[i]`.
    #[inline(always)]
    pub fn from_lanes(v: [Vec3; 4]) -> Self {
        Self {
            x: Vec4::new(v[0].x, v[1].x, v[2].x, v[3].x),
            y: Vec4::new(v[0].y, v[1].y, v[2].y, v[3].y),
            z: Vec4::new(v[0].z, v[1].z, v[2].z, v[3].z),
        }
    }

    /// All four lanes at once (one 4×4 transpose).
    #[inline(always)]
    pub fn to_lanes(self) -> [Vec3; 4] {
        let t = Mat4::from_cols(self.x, self.y, self.z, Vec4::ZERO).transpose();
        [t.x_axis, t.y_axis, t.z_axis, t.w_axis].map(Vec4::truncate)
    }

    /// [`V3x4::to_lanes`] as `Vec3A`s (w = 0): each lane stays a whole register, with no
    /// 12-byte stores for a 16-byte load to wait on.
    #[inline(always)]
    pub fn to_lanes_a(self) -> [Vec3A; 4] {
        let t = Mat4::from_cols(self.x, self.y, self.z, Vec4::ZERO).transpose();
        [t.x_axis, t.y_axis, t.z_axis, t.w_axis].map(Vec3A::from_vec4)
    }
}

impl<L: Octet> V3<L> {
    /// Lanes 0–7 from two quads.
    #[inline(always)]
    pub fn pair(lo: V3x4, hi: V3x4) -> Self {
        Self { x: L::pair(lo.x, hi.x), y: L::pair(lo.y, hi.y), z: L::pair(lo.z, hi.z) }
    }

    /// Lanes 0–3 and 4–7.
    #[inline(always)]
    pub fn halves(self) -> [V3x4; 2] {
        let (x, y, z) = (self.x.halves(), self.y.halves(), self.z.halves());
        [V3 { x: x[0], y: y[0], z: z[0] }, V3 { x: x[1], y: y[1], z: z[1] }]
    }
}

impl<L: Lanes> Add for V3<L> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self { x: self.x + o.x, y: self.y + o.y, z: self.z + o.z }
    }
}

impl<L: Lanes> Sub for V3<L> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self { x: self.x - o.x, y: self.y - o.y, z: self.z - o.z }
    }
}

impl<L: Lanes> Neg for V3<L> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self { x: -self.x, y: -self.y, z: -self.z }
    }
}

impl<L: Lanes> Q<L> {
    pub const IDENTITY: Self = Self { x: L::ZERO, y: L::ZERO, z: L::ZERO, w: L::ONE };

    /// From a vector part and a scalar part.
    #[inline(always)]
    pub fn new(v: V3<L>, w: L) -> Self {
        Self { x: v.x, y: v.y, z: v.z, w }
    }

    #[inline(always)]
    pub fn vector(&self) -> V3<L> {
        V3 { x: self.x, y: self.y, z: self.z }
    }

    /// Lane `i`.
    #[inline(always)]
    pub fn lane(&self, i: usize) -> Quat {
        Quat::from_xyzw(self.x.lane(i), self.y.lane(i), self.z.lane(i), self.w.lane(i))
    }

    /// Lane `i` is `f(i)` (for the rare lanes a scalar fallback makes).
    #[inline(always)]
    pub fn from_fn(f: impl Fn(usize) -> Quat) -> Self {
        Self {
            x: L::from_fn(|i| f(i).x),
            y: L::from_fn(|i| f(i).y),
            z: L::from_fn(|i| f(i).z),
            w: L::from_fn(|i| f(i).w),
        }
    }

    #[inline(always)]
    pub fn length_squared(&self) -> L {
        self.x * self.x + self.y * self.y + self.z * self.z + self.w * self.w
    }

    /// Each lane divided by its length (lanes of zero length become NaN: callers mask them).
    #[inline(always)]
    pub fn normalize(self) -> Self {
        let inv = self.length_squared().sqrt().recip();
        Self { x: self.x * inv, y: self.y * inv, z: self.z * inv, w: self.w * inv }
    }

    /// The Hamilton product `self * o` lane by lane.
    #[inline(always)]
    pub fn mul_quat(self, o: Self) -> Self {
        let (a, b) = (self.vector(), o.vector());
        let v = b.scale(self.w) + a.scale(o.w) + a.cross(b);
        Self::new(v, self.w * o.w - a.dot(b))
    }

    /// `v` turned by the rotation this quaternion stands for, of any non-zero length
    /// (`q v q⁻¹`, which needs no normalization: the 2/|q|² factor does it).
    #[inline(always)]
    pub fn rotate(self, v: V3<L>) -> V3<L> {
        let q = self.vector();
        let k = L::splat(2.0) / self.length_squared();
        let t = q.cross(v).scale(k);
        v + t.scale(self.w) + q.cross(t)
    }

    /// Lane by lane: `a` where `mask`, else `b`.
    #[inline(always)]
    pub fn select(mask: L::Mask, a: Self, b: Self) -> Self {
        Self {
            x: L::select(mask, a.x, b.x),
            y: L::select(mask, a.y, b.y),
            z: L::select(mask, a.z, b.z),
            w: L::select(mask, a.w, b.w),
        }
    }
}

impl Q<Vec4> {
    /// All four lanes at once (one 4×4 transpose).
    #[inline(always)]
    pub fn to_lanes(self) -> [Quat; 4] {
        let t = Mat4::from_cols(self.x, self.y, self.z, self.w).transpose();
        [t.x_axis, t.y_axis, t.z_axis, t.w_axis].map(Quat::from_vec4)
    }

    /// Lane i is `q[i]`.
    #[inline(always)]
    pub fn from_lanes(q: [Quat; 4]) -> Self {
        Self {
            x: Vec4::new(q[0].x, q[1].x, q[2].x, q[3].x),
            y: Vec4::new(q[0].y, q[1].y, q[2].y, q[3].y),
            z: Vec4::new(q[0].z, q[1].z, q[2].z, q[3].z),
            w: Vec4::new(q[0].w, q[1].w, q[2].w, q[3].w),
        }
    }

    /// Each lane's rotation matrix (unit quaternions) as four `Mat3A`s: the columns made in
    /// lanes (glam's `Mat3A::from_quat` formula, four at a time) and then transposed out,
    /// rather than four scalar conversions.
    #[inline(always)]
    pub fn to_mat3_lanes(self) -> [Mat3A; 4] {
        let (x2, y2, z2) = (self.x + self.x, self.y + self.y, self.z + self.z);
        let (xx, xy, xz) = (self.x * x2, self.x * y2, self.x * z2);
        let (yy, yz, zz) = (self.y * y2, self.y * z2, self.z * z2);
        let (wx, wy, wz) = (self.w * x2, self.w * y2, self.w * z2);
        let one = Vec4::ONE;
        let cx = V3x4 { x: one - (yy + zz), y: xy + wz, z: xz - wy }.to_lanes_a();
        let cy = V3x4 { x: xy - wz, y: one - (xx + zz), z: yz + wx }.to_lanes_a();
        let cz = V3x4 { x: xz + wy, y: yz - wx, z: one - (xx + yy) }.to_lanes_a();
        std::array::from_fn(|i| Mat3A::from_cols(cx[i], cy[i], cz[i]))
    }
}

impl<L: Octet> Q<L> {
    /// Lanes 0–3 and 4–7.
    #[inline(always)]
    pub fn halves(self) -> [Q4; 2] {
        let (x, y, z, w) = (self.x.halves(), self.y.halves(), self.z.halves(), self.w.halves());
        [Q { x: x[0], y: y[0], z: z[0], w: w[0] }, Q { x: x[1], y: y[1], z: z[1], w: w[1] }]
    }
}

/// Two-bone solves side by side (see the module's notes for what differs from [`TwoBoneJob`]).
#[derive(Clone, Copy, Debug)]
pub struct TwoBoneJobN<L> {
    /// World positions of the start, mid and end joints.
    pub start: V3<L>,
    pub mid: V3<L>,
    pub end: V3<L>,
    /// The rotation-and-scale columns of the start and mid joints' global matrices (for the
    /// corrections in the joints' own frames).
    pub start_axes: [V3<L>; 3],
    pub mid_axes: [V3<L>; 3],
    pub target: V3<L>,
    pub pole: V3<L>,
    /// The mid joint's hinge axis in world space (need not be unit).
    pub axis: V3<L>,
    pub twist: L,
    pub soften: L,
    pub weight: L,
}

/// Four two-bone solves.
pub type TwoBoneJob4 = TwoBoneJobN<Vec4>;

/// The results of the solves.
#[derive(Clone, Copy, Debug)]
pub struct TwoBoneOutputN<L: Lanes> {
    /// The turns in world space: the start joint's about the start, the mid joint's about
    /// the mid (applied first).
    pub start_world: Q<L>,
    pub mid_world: Q<L>,
    /// The same turns in the joints' own frames (`local.rotation * correction`).
    pub start_correction: Q<L>,
    pub mid_correction: Q<L>,
    pub reached: L::Mask,
}

/// The results of four solves.
pub type TwoBoneOutput4 = TwoBoneOutputN<Vec4>;

/// The columns of a matrix's upper 3×3 as lanes.
fn axes_of(m: [&Mat4; 4]) -> [V3x4; 3] {
    let (axes, _) = matrix_lanes(m);
    axes
}

/// Four matrices as lanes: the columns of their upper 3×3 and their translations. Each
/// column of the four is one 4×4 transpose (shuffles) rather than sixteen scalar loads.
#[inline(always)]
pub fn matrix_lanes(m: [&Mat4; 4]) -> ([V3x4; 3], V3x4) {
    let col = |c: usize| {
        let t = Mat4::from_cols(m[0].col(c), m[1].col(c), m[2].col(c), m[3].col(c)).transpose();
        V3x4 { x: t.x_axis, y: t.y_axis, z: t.z_axis }
    };
    ([col(0), col(1), col(2)], col(3))
}

/// Lane i is the translation of `m[i]`.
#[inline(always)]
pub fn translation_lanes(m: [&Mat4; 4]) -> V3x4 {
    let t = Mat4::from_cols(m[0].w_axis, m[1].w_axis, m[2].w_axis, m[3].w_axis).transpose();
    V3x4 { x: t.x_axis, y: t.y_axis, z: t.z_axis }
}

/// Which lanes of a column's length² are 1 to within a few ulps (an unscaled joint's), where
/// dividing by the length (or its square) is dividing by 1 to within f32's precision.
#[inline(always)]
fn unit<L: Lanes>(l2: L) -> L::Mask {
    (l2 - L::ONE).abs().cmple(L::splat(4.0 * f32::EPSILON))
}

/// `v` (lanes) in the frames of `axes`: the dots with the columns over the columns' lengths
/// (columns of unit length as they are: no square root or division where every lane has them,
/// which an unscaled skeleton's globals do).
#[inline(always)]
pub fn to_frames<L: Lanes>(axes: &[V3<L>; 3], v: V3<L>) -> V3<L> {
    // Plain calls, no closures: a closure is not always inlined, and one left out of the
    // AVX2 path's function would not have its instruction set.
    #[inline(always)]
    fn d<L: Lanes>(a: V3<L>, l2: L, v: V3<L>) -> L {
        L::select(unit(l2), a.dot(v), a.dot(v) / l2.max(L::splat(1e-30)).sqrt())
    }
    let l2 = [axes[0].length_squared(), axes[1].length_squared(), axes[2].length_squared()];
    if (unit(l2[0]) & unit(l2[1]) & unit(l2[2])).all() {
        return V3 { x: axes[0].dot(v), y: axes[1].dot(v), z: axes[2].dot(v) };
    }
    V3 { x: d(axes[0], l2[0], v), y: d(axes[1], l2[1], v), z: d(axes[2], l2[2], v) }
}

/// The turn about unit `n` taking the part of `u` perpendicular to `n` onto that of `v`, lane
/// by lane (as `two_bone::turn_about`); identity where either part is not longer than `eps`.
/// Unnormalized: length² is 2(1 + cos θ), or 1 for a half turn.
#[inline(always)]
fn turn_about4<L: Lanes>(n: V3<L>, u: V3<L>, v: V3<L>, eps: L) -> Q<L> {
    let pu = u - n.scale(n.dot(u));
    let pv = v - n.scale(n.dot(v));
    let (lu2, lv2) = (pu.length_squared(), pv.length_squared());
    let ok = lu2.cmpgt(eps * eps) & lv2.cmpgt(eps * eps);
    let inv = (lu2 * lv2).sqrt().recip();
    let c = pu.dot(pv) * inv;
    let s = n.dot(pu.cross(pv)) * inv;
    // 1 + cos θ cancels near a half turn; sin²θ / (1 − cos θ) is the same number without it.
    let w = L::select(c.cmplt(L::ZERO), s * s / (L::ONE - c), L::ONE + c);
    let half = w.cmple(L::splat(1e-12));
    let q = Q::select(half, Q::new(n, L::ZERO), Q::new(n.scale(s), w));
    Q::select(ok, q, Q::IDENTITY)
}

/// nlerp from the identity by `w`, lane by lane (sign-aligned), normalized.
#[inline(always)]
fn weighted4<L: Lanes>(q: Q<L>, w: L) -> Q<L> {
    let q = q.normalize();
    if w.cmpge(L::ONE).all() {
        return q;
    }
    let flip = L::select(q.w.cmplt(L::ZERO), L::NEG_ONE, L::ONE) * w;
    let one_w = L::ONE - w;
    let l = Q { x: q.x * flip, y: q.y * flip, z: q.z * flip, w: q.w * flip + one_w }.normalize();
    Q::select(w.cmpge(L::ONE), q, l)
}

/// The same unit turn `(sin, cos)` of half of each lane's `twist` about `u`, the scalar
/// `sin_cos` per lane (a rare path: the crowd's goals have no twist).
#[inline(always)]
fn twist_turn<L: Lanes>(u: V3<L>, twist: L) -> Q<L> {
    let sin = L::from_fn(|i| (0.5 * twist.lane(i)).sin_cos().0);
    let cos = L::from_fn(|i| (0.5 * twist.lane(i)).sin_cos().1);
    Q::new(u.scale(sin), cos)
}

impl TwoBoneJobN<Vec4> {
    /// Four scalar jobs packed (validated or not: the solve checks nothing). The hinge axis
    /// goes to world space through each mid matrix, as the scalar solve takes it.
    pub fn from_jobs(jobs: &[TwoBoneJob; 4]) -> Self {
        let pos = |f: fn(&TwoBoneJob) -> Vec3| V3x4::from_lanes(std::array::from_fn(|i| f(&jobs[i])));
        let lanes = |f: fn(&TwoBoneJob) -> f32| Vec4::from_array(std::array::from_fn(|i| f(&jobs[i])));
        Self {
            start: pos(|j| j.start.w_axis.truncate()),
            mid: pos(|j| j.mid.w_axis.truncate()),
            end: pos(|j| j.end.w_axis.truncate()),
            start_axes: axes_of(std::array::from_fn(|i| &jobs[i].start)),
            mid_axes: axes_of(std::array::from_fn(|i| &jobs[i].mid)),
            target: pos(|j| j.target),
            pole: pos(|j| j.pole),
            axis: pos(|j| j.mid.transform_vector3(j.mid_axis)),
            twist: lanes(|j| j.twist),
            soften: lanes(|j| j.soften),
            weight: lanes(|j| j.weight),
        }
    }
}

/// Three columns' lanes 0–7 from two quads'.
#[inline(always)]
fn pair_axes<L: Octet>(lo: &[V3x4; 3], hi: &[V3x4; 3]) -> [V3<L>; 3] {
    [V3::pair(lo[0], hi[0]), V3::pair(lo[1], hi[1]), V3::pair(lo[2], hi[2])]
}

impl<L: Octet> TwoBoneJobN<L> {
    /// Eight lanes from two quads (lanes 0–3 from `lo`).
    #[inline(always)]
    pub fn pair(lo: &TwoBoneJob4, hi: &TwoBoneJob4) -> Self {
        let v = V3::pair;
        Self {
            start: v(lo.start, hi.start),
            mid: v(lo.mid, hi.mid),
            end: v(lo.end, hi.end),
            start_axes: pair_axes(&lo.start_axes, &hi.start_axes),
            mid_axes: pair_axes(&lo.mid_axes, &hi.mid_axes),
            target: v(lo.target, hi.target),
            pole: v(lo.pole, hi.pole),
            axis: v(lo.axis, hi.axis),
            twist: L::pair(lo.twist, hi.twist),
            soften: L::pair(lo.soften, hi.soften),
            weight: L::pair(lo.weight, hi.weight),
        }
    }
}

impl<L: Lanes> TwoBoneJobN<L> {
    /// The solves (inputs as [`TwoBoneJob::validate`] accepts them, lane by lane).
    /// Inlined into its callers so that a caller compiled for a wider instruction set (the
    /// crowd's AVX2 path) gets this in that set too.
    #[inline(always)]
    pub fn solve(&self) -> TwoBoneOutputN<L> {
        let (s, m, e, t) = (self.start, self.mid, self.end, self.target);
        let (sm, me, st) = (m - s, e - m, t - s);
        let (a2, b2, x2) = (sm.length_squared(), me.length_squared(), st.length_squared());
        let (a, b, x) = (a2.sqrt(), b2.sqrt(), x2.sqrt());
        let chain = a + b;
        let live = a.cmpgt(L::ZERO) & b.cmpgt(L::ZERO) & self.weight.cmpgt(L::ZERO);
        let mut reach = x;
        if self.soften.cmplt(L::ONE).any() {
            reach = L::from_fn(|i| soften_reach(x.lane(i), chain.lane(i), self.soften.lane(i)));
        }
        let c = reach.max((a - b).abs()).min(chain);

        // Mid joint: |s − e'| = c by a turn about the hinge axis n (see two_bone.rs).
        let n = self.axis.scale(self.axis.length_squared().sqrt().recip());
        let (an, bn) = (-n.dot(sm), n.dot(me));
        let (pa, pb) = (-sm - n.scale(an), me - n.scale(bn));
        let (la2, lb2) = (pa.length_squared(), pb.length_squared());
        let bend = la2.cmpgt(L::splat(1e-24)) & lb2.cmpgt(L::splat(1e-24));
        let (la, lb) = (la2.sqrt(), lb2.sqrt());
        let k = (((a2 + b2 - c * c) * L::splat(0.5) - an * bn) / (la * lb)).clamp(L::NEG_ONE, L::ONE);
        let ua = pa.scale(la.recip());
        let want = ua.scale(k) - n.cross(ua).scale((L::ONE - k * k).max(L::ZERO).sqrt());
        let mid_world = Q::select(live & bend, turn_about4(n, pb, want, L::ZERO), Q::IDENTITY);
        let e1 = m + mid_world.rotate(me);

        // Start joint: the end onto the target line, then the mid into the pole's half-plane.
        let se = e1 - s;
        let lse2 = se.length_squared();
        let on_line = x.cmpgt(L::splat(1e-12) * chain);
        let u_t = st.scale(x.recip());
        let d = V3::select(lse2.cmpgt(L::ZERO), se.scale(lse2.sqrt().recip()), V3::ZERO);
        let u = V3::select(on_line, u_t, d);
        let r1 = Q::select(lse2.cmpgt(L::ZERO), arc4(d, u, n), Q::IDENTITY);
        let m1 = r1.rotate(sm);
        let mut start_world = turn_about4(u, m1, self.pole, L::splat(1e-5) * a).mul_quat(r1);
        if self.twist.cmpne(L::ZERO).any() {
            start_world = twist_turn(u, self.twist).mul_quat(start_world.normalize());
        }
        // A target on the start joint with the end folded onto it has no direction to keep.
        let l2 = start_world.length_squared();
        let live_start = live & l2.cmpgt(L::ZERO) & l2.cmplt(L::splat(f32::INFINITY));
        let start_world = Q::select(live_start, start_world.normalize(), Q::IDENTITY);
        let mid_world = Q::select(live, mid_world.normalize(), Q::IDENTITY);
        let full = self.weight.cmpge(L::ONE);
        let start_local = Q::new(to_frames(&self.start_axes, start_world.vector()), start_world.w);
        let mid_local = Q::new(to_frames(&self.mid_axes, mid_world.vector()), mid_world.w);
        TwoBoneOutputN {
            start_correction: weighted4(start_local, self.weight),
            mid_correction: weighted4(mid_local, self.weight),
            start_world,
            mid_world,
            reached: live & full & (c - x).abs().cmple(L::splat(1e-5) * chain),
        }
    }
}

/// The shortest turn from unit `d` to unit `u`, lane by lane (as `two_bone::arc_unit`;
/// antiparallel lanes: a half turn about `fallback` made perpendicular to `d`). Unnormalized.
#[inline(always)]
fn arc4<L: Lanes>(d: V3<L>, u: V3<L>, fallback: V3<L>) -> Q<L> {
    let dd = d.dot(u);
    let w = L::select(dd.cmplt(L::ZERO), (d + u).length_squared() * L::splat(0.5), L::ONE + dd);
    let q = Q::new(d.cross(u), w);
    let opposite = dd.cmplt(L::splat(-1.0 + 1e-6));
    if !opposite.any() {
        return q;
    }
    let half = |i: usize| {
        let (d, f) = (Vec3A::from(d.lane(i)), Vec3A::from(fallback.lane(i)));
        let axis = (f - d * d.dot(f)).try_normalize().unwrap_or_else(|| d.any_orthonormal_vector());
        Quat::from_xyzw(axis.x, axis.y, axis.z, 0.0)
    };
    Q::select(opposite, Q::from_fn(half), q)
}

/// `v` (lanes) through the inverse of `axes` as a rotation with a scale per axis (the columns
/// orthogonal, as a TRS global without shear has them): each column's dot over its length²
/// (unit columns as in [`to_frames`]).
#[inline(always)]
fn to_frames_inv<L: Lanes>(axes: &[V3<L>; 3], v: V3<L>) -> V3<L> {
    #[inline(always)]
    fn d<L: Lanes>(a: V3<L>, l2: L, v: V3<L>) -> L {
        L::select(unit(l2), a.dot(v), a.dot(v) / l2.max(L::splat(1e-30)))
    }
    let l2 = [axes[0].length_squared(), axes[1].length_squared(), axes[2].length_squared()];
    if (unit(l2[0]) & unit(l2[1]) & unit(l2[2])).all() {
        return V3 { x: axes[0].dot(v), y: axes[1].dot(v), z: axes[2].dot(v) };
    }
    V3 { x: d(axes[0], l2[0], v), y: d(axes[1], l2[1], v), z: d(axes[2], l2[2], v) }
}

/// `v` over its length, lanes of zero length left zero (and a mask of the others).
#[inline(always)]
fn try_normalize4<L: Lanes>(v: V3<L>) -> (V3<L>, L::Mask) {
    let l2 = v.length_squared();
    let ok = l2.cmpgt(L::ZERO) & l2.cmplt(L::splat(f32::INFINITY));
    (V3::select(ok, v.scale(l2.sqrt().recip()), V3::ZERO), ok)
}

/// Aim solves side by side (as [`super::aim::AimJob`], lane by lane). The joint comes as its
/// origin and its global matrix's columns, which must be orthogonal (a rotation and a scale
/// per axis, no shear): the target and the pole go into its frame through them.
#[derive(Clone, Copy, Debug)]
pub struct AimJobN<L> {
    pub position: V3<L>,
    pub axes: [V3<L>; 3],
    pub target: V3<L>,
    /// In the joint's frame, as the scalar job has them.
    pub forward: V3<L>,
    pub up: V3<L>,
    pub offset: V3<L>,
    /// World direction the up axis leans toward.
    pub pole: V3<L>,
    pub twist: L,
    pub weight: L,
}

/// Four aim solves.
pub type AimJob4 = AimJobN<Vec4>;

impl<L: Octet> AimJobN<L> {
    /// Eight lanes from two quads (lanes 0–3 from `lo`).
    #[inline(always)]
    pub fn pair(lo: &AimJob4, hi: &AimJob4) -> Self {
        let v = V3::pair;
        Self {
            position: v(lo.position, hi.position),
            axes: pair_axes(&lo.axes, &hi.axes),
            target: v(lo.target, hi.target),
            forward: v(lo.forward, hi.forward),
            up: v(lo.up, hi.up),
            offset: v(lo.offset, hi.offset),
            pole: v(lo.pole, hi.pole),
            twist: L::pair(lo.twist, hi.twist),
            weight: L::pair(lo.weight, hi.weight),
        }
    }
}

impl<L: Lanes> AimJobN<L> {
    /// The corrections (the joints' local rotations times these) and which lanes reached
    /// their targets at full weight.
    /// Inlined for the same reason as [`TwoBoneJobN::solve`].
    #[inline(always)]
    pub fn solve(&self) -> (Q<L>, L::Mask) {
        let t = to_frames_inv(&self.axes, self.target - self.position);
        let (f, _) = try_normalize4(self.forward);
        let of = self.offset.dot(f);
        let disc = of * of - self.offset.length_squared() + t.length_squared();
        let reached = disc.cmpge(L::ZERO);
        let o = V3::select(reached, self.offset, V3::ZERO);
        let lambda = L::select(reached, disc.max(L::ZERO).sqrt() - of, t.length_squared().sqrt());
        let (from, from_ok) = try_normalize4(o + f.scale(lambda));
        let (a, t_ok) = try_normalize4(t);
        let r1 = Q::select(from_ok & t_ok, arc4(from, a, V3::ZERO), Q::IDENTITY);
        let pole = to_frames_inv(&self.axes, self.pole);
        // About the aim direction exactly, so the aim stays on the target.
        let lean = turn_about4(a, r1.rotate(self.up), pole, L::splat(1e-6));
        let mut c = Q::select(t_ok, lean.mul_quat(r1), r1);
        if self.twist.cmpne(L::ZERO).any() {
            c = Q::select(t_ok, twist_turn(a, self.twist).mul_quat(c.normalize()), c);
        }
        let live = self.weight.cmpgt(L::ZERO);
        let c = Q::select(live, weighted4(c, self.weight), Q::IDENTITY);
        (c, reached & self.weight.cmpge(L::ONE))
    }
}
