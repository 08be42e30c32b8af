//! DQS blends worked out by hand, for the CPU (tests/skinning_cpu.rs) and the GPU
//! (tests/gpu_skinning.rs). Every number is written out; nothing here calls sinew's DQS code.
//!
//! Four rigid joints as unit dual quaternions `(real; dual)`, `dual = ½·(t, 0)·real`
//! (xyzw, quaternion product with `t` as a pure quaternion):
//!
//! | joint | real               | t         | dual                 |
//! |-------|--------------------|-----------|----------------------|
//! | J0    | ( 0,  0, 0,    1)  | (0, 0, 0) | (0,    0,    0,   0) |
//! | J1    | ( 0,  0, 0.8, 0.6) | (1, 0, 0) | (0.3, −0.4,  0,   0) |
//! | J2    | ( 0,  0, 0.8,−0.6) | (0, 1, 0) | (0.4, −0.3,  0,   0) |
//! | J3    | (−0.6, 0, 0, −0.8) | (0, 0, 2) | (0,   −0.6, −0.8, 0) |
//!
//! J1 turns +106.26° about Z; J2 is −106.26° about Z; J3 is +73.74° about X written in the
//! w < 0 hemisphere. Pairwise real-part dot products: J0·J1 = 0.6, J0·J2 = −0.6,
//! J0·J3 = −0.8, J1·J2 = 0.28, J2·J3 = 0.48: the four sit in different hemispheres, and which
//! ones get flipped depends on the pivot.
//!
//! The vertex is p = (0.5, 0.25, −1), n = (1, 0, 0). A unit blend (r; d) moves it to
//! `p' = p + 2 r.xyz × (r.xyz × p + r.w p) + 2 (r.w d.xyz − d.w r.xyz + r.xyz × d.xyz)`.

#![allow(dead_code)]

use glam::{Quat, Vec3};

/// `(real, dual)` of J0..J3 as in the table (xyzw).
pub const JOINTS: [([f32; 4], [f32; 4]); 4] = [
    ([0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 0.0]),
    ([0.0, 0.0, 0.8, 0.6], [0.3, -0.4, 0.0, 0.0]),
    ([0.0, 0.0, 0.8, -0.6], [0.4, -0.3, 0.0, 0.0]),
    ([-0.6, 0.0, 0.0, -0.8], [0.0, -0.6, -0.8, 0.0]),
];

pub const P: Vec3 = Vec3::new(0.5, 0.25, -1.0);
pub const N: Vec3 = Vec3::X;

/// One vertex's influences (8 slots) and what DQS must give for it.
pub struct Case {
    pub name: &'static str,
    pub joints: [u16; 8],
    pub weights: [f32; 8],
    pub position: Vec3,
    pub normal: Vec3,
    /// What the old rule (pivot = first influence with weight > 0) gave: far from the above.
    pub old_rule_position: Vec3,
}

/// Case 1, three influences, the light one first: w = (0.1, 0.45, 0.45) on (J0, J1, J2).
/// Pivot J1 (heaviest, first of the two 0.45s): J0·J1 > 0, J2·J1 > 0, no flips.
///   real = 0.1(0,0,0,1) + 0.45(0,0,0.8,0.6) + 0.45(0,0,0.8,−0.6) = (0, 0, 0.72, 0.1)
///   dual = 0.45(0.3,−0.4,0,0) + 0.45(0.4,−0.3,0,0)             = (0.315, −0.315, 0, 0)
///   |real| = √0.5284 = 0.726911; r = (0, 0, 0.990492, 0.137568), d = (0.433339, −0.433339, 0, 0)
///   t = (0.977668, 0.739213, 0); rotation 164.19° about Z
///   p' = (0.428463, 0.634936, −1), n' = (−0.962150, 0.272521, 0)
/// The old pivot J0 flips J2 (J0·J2 < 0) and J1, J2 cancel: real = (0, 0, 0, 0.64), i.e. no
/// rotation at all, p' = (0.359375, 0.109375, −1).
pub const THREE: Case = Case {
    name: "3 influences",
    joints: [0, 1, 2, 0, 0, 0, 0, 0],
    weights: [0.1, 0.45, 0.45, 0.0, 0.0, 0.0, 0.0, 0.0],
    position: Vec3::new(0.428_463_3, 0.634_935_7, -1.0),
    normal: Vec3::new(-0.962_149_9, 0.272_520_8, 0.0),
    old_rule_position: Vec3::new(0.359_375, 0.109_375, -1.0),
};

/// Case 2, four influences spread over both weight vec4s (slots 0, 3, 4, 6):
/// w = (0.15, 0.2, 0.4, 0.25) on (J0, J1, J2, J3). Pivot J2 (0.4): J0·J2 = −0.6 → flip J0;
/// J1·J2 = 0.28, J3·J2 = 0.48 → keep.
///   real = −0.15(0,0,0,1) + 0.2(0,0,0.8,0.6) + 0.4(0,0,0.8,−0.6) + 0.25(−0.6,0,0,−0.8)
///        = (−0.15, 0, 0.48, −0.47)
///   dual = 0.2(0.3,−0.4,0,0) + 0.4(0.4,−0.3,0,0) + 0.25(0,−0.6,−0.8,0) = (0.22, −0.35, −0.2, 0)
///   |real| = √0.4738 = 0.688331; r = (−0.217918, 0, 0.697339, −0.682811)
///   t = (0.272689, 1.013508, 0.618404)
///   p' = (0.828409, 0.818067, −0.364183), n' = (0.027438, −0.952301, −0.303926)
/// The old pivot J0 flips J2 and J3 instead: real = (0.15, 0, −0.16, 0.71),
/// p' = (0.496378, 0.824339, −0.248008).
pub const FOUR: Case = Case {
    name: "4 influences",
    joints: [0, 9, 9, 1, 2, 9, 3, 9],
    weights: [0.15, 0.0, 0.0, 0.2, 0.4, 0.0, 0.25, 0.0],
    position: Vec3::new(0.828_408_6, 0.818_066_7, -0.364_183_2),
    normal: Vec3::new(0.027_437_7, -0.952_300_5, -0.303_925_7),
    old_rule_position: Vec3::new(0.496_378_1, 0.824_339, -0.248_008),
};

pub const CASES: [Case; 2] = [THREE, FOUR];

/// The joints as quaternion pairs.
pub fn joint_quats() -> Vec<(Quat, Quat)> {
    JOINTS.iter().map(|(r, d)| (Quat::from_array(*r), Quat::from_array(*d))).collect()
}
