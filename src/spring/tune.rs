//! The viewer's knobs on a rig (the springs panel): gravity and stiffness scaled and a wind
//! added as one more gravity-like term, applied to a copy of the rig's joints so the scene's
//! own springs are never edited.

use glam::Vec3;

use super::SpringRig;

/// Scales on the file's settings and an extra acceleration (the wind, m/s per step term
/// like `gravityDir·gravityPower`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tuning {
    pub gravity_scale: f32,
    pub stiffness_scale: f32,
    pub wind: Vec3,
}

impl Default for Tuning {
    fn default() -> Self {
        Self { gravity_scale: 1.0, stiffness_scale: 1.0, wind: Vec3::ZERO }
    }
}

impl SpringRig {
    /// Writes `base`'s joints with `tuning` into this rig (a clone of `base`; no allocation):
    /// stiffness × its scale (negative scales count as 0), and the gravity term
    /// `gravityDir·gravityPower·scale + wind` given back as a direction and a power.
    pub fn tune_from(&mut self, base: &SpringRig, tuning: &Tuning) {
        let gs = tuning.gravity_scale.max(0.0);
        let ks = tuning.stiffness_scale.max(0.0);
        let wind = if tuning.wind.is_finite() { tuning.wind } else { Vec3::ZERO };
        for (p, b) in self.pairs.iter_mut().zip(&base.pairs) {
            p.joint.stiffness = b.joint.stiffness * ks;
            let g = b.joint.gravity_dir * b.joint.gravity_power * gs + wind;
            let power = g.length();
            p.joint.gravity_power = power;
            p.joint.gravity_dir = if power > 0.0 { g / power } else { b.joint.gravity_dir };
        }
    }
}
