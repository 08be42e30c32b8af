//! Shader variants: which code a mesh pipeline keeps.
//!
//! `shaders/mesh.wgsl` and `shaders/skinning.wgsl` declare pipeline-overridable constants
//! (`TEXTURES`, `ALPHA_MASK_ON`, `SHADING`, `SHADOW_ON`, `IBL_ON`, `POSITIONAL_LIGHTS_ON`,
//! `WEIGHTS_ON`, `FLAT_ON`, `TONEMAP_MODE`, `SKIN_MODE`).
//! Their defaults keep every path, chosen per draw by the uniforms. A pipeline built for one
//! draw's [`Features`] leaves out what that draw cannot reach, which matters on software
//! rasterizers: lavapipe runs a branch that no lane takes under an empty lane mask rather than
//! jumping over it, so an unbound texture, an absent shadow or an unused skinning mode still
//! cost their full price there (CesiumMan's frame was twice the pre-PBR one with everything
//! switched off). The uniforms still decide inside a variant, so a variant is never wrong for
//! a draw whose features are a subset of its own.

/// `SKIN_MODE` values (skinning.wgsl): the three modes, then "the draw's" and "unskinned".
pub const SKIN_ANY: u32 = 3;
pub const SKIN_NONE: u32 = 4;
/// `TONEMAP_MODE`'s "the camera's" (mesh.wgsl); the modes are `ToneMap::shader_id`'s.
pub const TONEMAP_ANY: u32 = 3;

/// Passes that keep one pipeline per skinning mode (the shadow casters, the ghost-skin
/// compute pass) index them by this: LBS, DQS, Blend, then anything else as unskinned.
pub const SKIN_SLOTS: [u32; 4] = [0, 1, 2, SKIN_NONE];

/// The slot of `skin` (a `SKIN_MODE` value) in [`SKIN_SLOTS`].
pub fn skin_slot(skin: u32) -> usize {
    (skin as usize).min(3)
}

/// What one draw can reach in the mesh shader; the key of a pipeline variant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Features {
    /// Bit k: texture slot k is bound (base, metallic-roughness, normal, occlusion, emissive).
    pub textures: u32,
    pub alpha_mask: bool,
    /// The PBR path; false for the inspection shading only (ghosts, the weight view).
    pub pbr: bool,
    /// The frame's key light casts a shadow.
    pub shadow: bool,
    /// The frame has an environment (image-based light).
    pub ibl: bool,
    /// The frame has a point or spot light.
    pub positional_lights: bool,
    /// Colour by one joint's weight.
    pub weights: bool,
    /// Face normals from screen-space derivatives (`--flat`, primitives without normals).
    pub flat: bool,
    /// The frame's tone mapping (`ToneMap::shader_id`), or [`TONEMAP_ANY`].
    pub tone_map: u32,
    /// Only the PBR path or only the inspection shading is reachable (false: both, by the
    /// draw's flag; only [`Features::ALL`]).
    pub exact_shading: bool,
    /// `SKIN_LBS`, `SKIN_DQS`, `SKIN_BLEND`, [`SKIN_ANY`] or [`SKIN_NONE`].
    pub skin: u32,
    /// Some vertex has a second set of four influences (false: the skinning reads four).
    pub eight_influences: bool,
    /// The shadow pass left the draw's morphed and skinned vertices in the skin cache
    /// (render/skin_cache.rs): the vertex stage reads them instead.
    pub skin_cached: bool,
    /// The side of its triangles the rasterizer drops (no shader constant: pipeline state).
    pub cull: Cull,
}

/// Which side of a draw's triangles the rasterizer drops. glTF: a material that is not
/// double-sided shows its front only, the counter-clockwise side, or the clockwise one where
/// the transform mirrors (det < 0). Dropped before the fragment stage, which on lavapipe is
/// most of a frame: there a back face drawn before the front that hides it costs as much.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Cull {
    /// Both sides drawn: double-sided, or a skin that mirrors some vertices and not others.
    #[default]
    None,
    /// Every vertex keeps its handedness: the counter-clockwise side is the front.
    Back,
    /// Every vertex is mirrored: the clockwise side is the front.
    Front,
}

impl Cull {
    /// For a single-sided draw, from whether some vertex keeps its handedness and whether
    /// some vertex is mirrored (sign(det) of its world matrix times its joints', as the
    /// shader's `handed`); both: both sides are drawn.
    pub fn single_sided(some_kept: bool, some_mirrored: bool) -> Cull {
        match (some_kept, some_mirrored) {
            (true, true) => Cull::None,
            (false, true) => Cull::Front,
            _ => Cull::Back,
        }
    }

    pub fn face(self) -> Option<wgpu::Face> {
        match self {
            Cull::None => None,
            Cull::Back => Some(wgpu::Face::Back),
            Cull::Front => Some(wgpu::Face::Front),
        }
    }
}

/// Whether a transform mirrors (det < 0 of its upper 3×3), as skinning.wgsl's `handedness`.
pub fn mirrors(m: &glam::Mat4) -> bool {
    glam::Mat3::from_mat4(*m).determinant() < 0.0
}

impl Features {
    /// Everything, decided at run time: the shader's defaults.
    pub const ALL: Features = Features {
        textures: 0b1_1111,
        alpha_mask: true,
        pbr: true,
        shadow: true,
        ibl: true,
        positional_lights: true,
        weights: true,
        flat: true,
        tone_map: TONEMAP_ANY,
        exact_shading: false,
        skin: SKIN_ANY,
        eight_influences: true,
        skin_cached: false,
        cull: Cull::None,
    };

    /// Only what a vertex stage reads (for depth-only steps): the skinning.
    pub fn vertex_only(self) -> Features {
        Features {
            skin: self.skin,
            eight_influences: self.eight_influences,
            skin_cached: self.skin_cached,
            ..Features::ALL
        }
    }

    /// Only what a fragment stage reads (for stages that skin nothing themselves).
    pub fn fragment_only(self) -> Features {
        Features { skin: SKIN_ANY, eight_influences: true, skin_cached: false, cull: Cull::None, ..self }
    }

    /// The pipeline-overridable constants that build this variant.
    pub fn constants(&self) -> [(&'static str, f64); 12] {
        let b = |v: bool| v as u32 as f64;
        // SHADING: 0 inspection, 1 PBR, 2 either (mesh.wgsl).
        let shading = if self.exact_shading { self.pbr as u32 } else { 2 };
        [
            ("TEXTURES", self.textures as f64),
            ("ALPHA_MASK_ON", b(self.alpha_mask)),
            ("SHADING", shading as f64),
            ("SHADOW_ON", b(self.shadow)),
            ("IBL_ON", b(self.ibl)),
            ("POSITIONAL_LIGHTS_ON", b(self.positional_lights)),
            ("WEIGHTS_ON", b(self.weights)),
            ("FLAT_ON", b(self.flat)),
            ("TONEMAP_MODE", self.tone_map as f64),
            ("SKIN_MODE", self.skin as f64),
            ("EIGHT_INFLUENCES", b(self.eight_influences)),
            ("SKIN_CACHED", b(self.skin_cached)),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The constants name every override the shaders declare, with the shaders' defaults for
    /// [`Features::ALL`] (so the generic variant is the shader as written).
    #[test]
    fn a_single_sided_draw_culls_by_the_one_handedness_of_its_transforms() {
        use glam::{Mat4, Vec3};
        let kept = Mat4::from_scale(Vec3::new(2.0, 1.0, 0.5));
        let mirror = Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0));
        let two_mirrors = Mat4::from_scale(Vec3::new(-1.0, -1.0, 1.0));
        assert!(!mirrors(&kept) && mirrors(&mirror) && !mirrors(&two_mirrors));
        // A mirrored joint under a mirrored world matrix keeps its handedness (the shader
        // multiplies the two signs).
        assert_eq!(mirrors(&(mirror * mirror)), mirrors(&mirror) != mirrors(&mirror));
        assert_eq!(Cull::single_sided(true, false), Cull::Back);
        assert_eq!(Cull::single_sided(false, true), Cull::Front);
        assert_eq!(Cull::single_sided(true, true), Cull::None);
        assert_eq!(Cull::Front.face(), Some(wgpu::Face::Front));
        assert_eq!(Cull::None.face(), None);
        // Culling is pipeline state, not a shader constant: the generic and the special
        // pipelines of one draw differ in nothing else.
        assert_eq!(Features { cull: Cull::Back, ..Features::ALL }.constants(), Features::ALL.constants());
    }

    #[test]
    fn constants_match_the_shaders_overrides() {
        let src = format!("{}{}", include_str!("../../shaders/skinning.wgsl"), include_str!("../../shaders/mesh.wgsl"));
        let declared: Vec<(String, String)> = src
            .lines()
            .filter_map(|l| l.strip_prefix("override "))
            .map(|l| {
                let (name, rest) = l.split_once(':').unwrap();
                let default = rest.split('=').nth(1).unwrap().trim().trim_end_matches(';').trim_end_matches('u');
                (name.trim().to_string(), default.to_string())
            })
            .collect();
        let ours = Features::ALL.constants();
        assert_eq!(declared.len(), ours.len(), "{declared:?}");
        for (name, value) in ours {
            let (_, default) = declared.iter().find(|(n, _)| n == name).expect(name);
            let default = match default.as_str() {
                "true" => 1.0,
                "false" => 0.0,
                d => d.parse().unwrap(),
            };
            assert_eq!(value, default, "{name}");
        }
    }
}
