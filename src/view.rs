//! What the viewer shows: plain choices that the panels edit and the renderer reads.

/// Which skinning the vertex shader runs; `Split` draws LBS on the left half of the view and
/// DQS on the right, from the same pose and camera.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub enum SkinningMode {
    #[default]
    Lbs,
    Dqs,
    Split,
    /// Weight-blended skinning (Maya's third method): LBS and DQS results mixed by a global
    /// factor, 0 = LBS, 1 = DQS (see `FrameItems::dqs_blend`).
    Blend,
}

impl SkinningMode {
    pub const ALL: [SkinningMode; 4] = [SkinningMode::Lbs, SkinningMode::Dqs, SkinningMode::Split, SkinningMode::Blend];

    /// The mode named by its label, any case ("lbs", "DQS", "split").
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.label().eq_ignore_ascii_case(s))
    }

    pub fn label(self) -> &'static str {
        match self {
            Self::Lbs => "LBS",
            Self::Dqs => "DQS",
            Self::Split => "Split",
            Self::Blend => "Blend",
        }
    }
}

/// Which of the two halves of sinew the 3D view shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub enum SceneMode {
    /// The glTF character.
    #[default]
    Character,
    /// The marching-cubes metaballs.
    Metaballs,
    /// Both, the metaballs beside the character.
    Both,
}

impl SceneMode {
    pub const ALL: [SceneMode; 3] = [SceneMode::Character, SceneMode::Metaballs, SceneMode::Both];

    /// The mode named by its label ("character", "metaballs", "both"), any case.
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.label().eq_ignore_ascii_case(s))
    }

    pub fn label(self) -> &'static str {
        match self {
            Self::Character => "character",
            Self::Metaballs => "metaballs",
            Self::Both => "both",
        }
    }

    pub fn shows_character(self) -> bool {
        self != Self::Metaballs
    }

    pub fn shows_metaballs(self) -> bool {
        self != Self::Character
    }
}

use glam::{Mat4, Vec3};

use crate::scene::Aabb;

/// Where the metaballs' [−1, 1]³ box goes: at the origin when shown alone; beside the
/// character, as tall as it, when both are shown.
pub fn metaball_transform(mode: SceneMode, character: &Aabb) -> Mat4 {
    if mode != SceneMode::Both || character.is_empty() {
        return Mat4::IDENTITY;
    }
    let s = ((character.max.y - character.min.y).max(character.diagonal() * 0.3) * 0.5).max(1e-3);
    let at = Vec3::new(character.max.x + 1.3 * s, character.min.y + s, character.center().z);
    Mat4::from_scale_rotation_translation(Vec3::splat(s), glam::Quat::IDENTITY, at)
}

/// The bounds the camera frames and the grid lies under for `mode`.
pub fn view_bounds(mode: SceneMode, character: &Aabb) -> Aabb {
    let mut b = Aabb::EMPTY;
    if mode.shows_character() {
        b = *character;
    }
    if mode.shows_metaballs() {
        let t = metaball_transform(mode, character);
        for c in (Aabb { min: Vec3::splat(-1.0), max: Vec3::splat(1.0) }).corners() {
            b.extend(t.transform_point3(c));
        }
    }
    b
}

/// The tone mapping at the end of the mesh shader (after exposure, before the sRGB encode).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub enum ToneMap {
    /// Khronos PBR Neutral (KhronosGroup/ToneMapping).
    #[default]
    Neutral,
    /// ACES filmic, the Narkowicz/Hill fit three.js's `ACESFilmicToneMapping` uses.
    Aces,
    /// Linear, clamped by the target.
    None,
}

impl ToneMap {
    pub const ALL: [ToneMap; 3] = [ToneMap::Neutral, ToneMap::Aces, ToneMap::None];

    /// The tone mapping named by its label ("neutral", "aces", "none"), any case.
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.label().eq_ignore_ascii_case(s))
    }

    pub fn label(self) -> &'static str {
        match self {
            Self::Neutral => "neutral",
            Self::Aces => "aces",
            Self::None => "none",
        }
    }

    /// The shader's constant (mesh.wgsl `TONEMAP_*`).
    pub fn shader_id(self) -> u32 {
        match self {
            Self::None => 0,
            Self::Neutral => 1,
            Self::Aces => 2,
        }
    }
}

/// How the light is turned into pixels: exposure, tone mapping, and clay (every material a
/// plain grey, to judge deformation alone).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct Look {
    /// Exposure in EV: radiance × 2^EV before tone mapping.
    pub exposure: f32,
    pub tone_map: ToneMap,
    pub clay: bool,
}

/// Clay's base colour (linear grey, the albedo of a mid-grey card), roughness and metalness.
pub const CLAY_BASE_COLOR: f32 = 0.5;
pub const CLAY_ROUGHNESS: f32 = 0.5;
