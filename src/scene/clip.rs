//! Keyframe animation as plain data: a [`Clip`] holds [`Track`]s exactly as the file stores
//! them (after validation). Scene data, so the scene does not depend on the algorithms in
//! [`crate::anim`] that sample them.

use glam::{Quat, Vec3};

/// How values between two keys are computed (glTF 2.0, Appendix C).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Interpolation {
    Step,
    Linear,
    /// Cubic Hermite; keys store (in-tangent, value, out-tangent).
    CubicSpline,
}

/// Which property of the node a track drives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Property {
    Translation,
    Rotation,
    Scale,
    Weights,
}

/// Key values. For CUBICSPLINE every key has three entries: in-tangent, value, out-tangent.
#[derive(Clone, Debug, PartialEq)]
pub enum Keys {
    Vec3(Vec<Vec3>),
    Quat(Vec<Quat>),
    /// Morph weights: `width` values per entry.
    Scalars {
        width: usize,
        values: Vec<f32>,
    },
}

impl Keys {
    /// Number of stored entries (keys × 3 for cubic splines).
    pub fn len(&self) -> usize {
        match self {
            Keys::Vec3(v) => v.len(),
            Keys::Quat(v) => v.len(),
            Keys::Scalars { width, values } => values.len() / (*width).max(1),
        }
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// One animated property of one node.
#[derive(Clone, Debug, PartialEq)]
pub struct Track {
    pub node: usize,
    pub property: Property,
    pub interpolation: Interpolation,
    /// Key times in seconds, finite and strictly increasing.
    pub times: Vec<f32>,
    pub keys: Keys,
}

/// A named animation.
#[derive(Clone, Debug, PartialEq)]
pub struct Clip {
    pub name: String,
    /// The last key time of any track, in seconds.
    pub duration: f32,
    pub tracks: Vec<Track>,
}

impl Clip {
    /// The nodes whose translation, rotation or scale the clip animates, ascending, each once.
    pub fn animated_nodes(&self) -> Vec<usize> {
        let mut nodes: Vec<usize> =
            self.tracks.iter().filter(|t| t.property != Property::Weights).map(|t| t.node).collect();
        nodes.sort_unstable();
        nodes.dedup();
        nodes
    }
}
