//! Materials: glTF's metallic-roughness model, its textures and samplers, as plain data.
//! Values outside their range are clamped with a warning naming the JSON pointer.

use std::collections::HashMap;

use super::{Importer, Stage};
use crate::scene::{AlphaMode, Filter, Material, Sampler, Texture, TextureRef, Wrap};
use gltf::texture::{MagFilter, MinFilter, WrappingMode};

/// Which of a material's textures a reference is, for messages and pointers.
const SLOT_NAMES: [&str; 5] = [
    "pbrMetallicRoughness/baseColorTexture",
    "pbrMetallicRoughness/metallicRoughnessTexture",
    "normalTexture",
    "occlusionTexture",
    "emissiveTexture",
];

fn wrap(w: WrappingMode) -> Wrap {
    match w {
        WrappingMode::ClampToEdge => Wrap::ClampToEdge,
        WrappingMode::MirroredRepeat => Wrap::MirroredRepeat,
        WrappingMode::Repeat => Wrap::Repeat,
    }
}

/// A glTF sampler as plain data (absent filters: linear, with linear mipmaps).
pub(super) fn sampler(s: &gltf::texture::Sampler) -> Sampler {
    let mag = match s.mag_filter() {
        Some(MagFilter::Nearest) => Filter::Nearest,
        _ => Filter::Linear,
    };
    let (min, mipmap) = match s.min_filter() {
        Some(MinFilter::Nearest) => (Filter::Nearest, None),
        Some(MinFilter::Linear) => (Filter::Linear, None),
        Some(MinFilter::NearestMipmapNearest) => (Filter::Nearest, Some(Filter::Nearest)),
        Some(MinFilter::LinearMipmapNearest) => (Filter::Linear, Some(Filter::Nearest)),
        Some(MinFilter::NearestMipmapLinear) => (Filter::Nearest, Some(Filter::Linear)),
        Some(MinFilter::LinearMipmapLinear) | None => (Filter::Linear, Some(Filter::Linear)),
    };
    Sampler { mag, min, mipmap, wrap_s: wrap(s.wrap_s()), wrap_t: wrap(s.wrap_t()) }
}

impl Importer<'_> {
    /// A texture reference with `image` the glTF image index (resolved to a decoded texture
    /// by [`Importer::resolve_textures`]); None with a warning when it cannot be used.
    fn texture_ref(&mut self, texture: gltf::Texture, tex_coord: u32, at: &str) -> Option<TextureRef> {
        if tex_coord > 1 {
            self.warnings
                .push(format!("{at}: uses TEXCOORD_{tex_coord}; only TEXCOORD_0 and _1 are read, texture ignored"));
            return None;
        }
        let doc = self.doc.as_json();
        // `source` may be absent (an extension supplies the image).
        let image = doc.textures.get(texture.index()).map(|t| t.source.value()).filter(|&s| s < doc.images.len())?;
        Some(TextureRef { image, sampler: sampler(&texture.sampler()), tex_coord })
    }

    /// `value` clamped to `lo..=hi` (non-finite: `fallback`), with a warning naming `at`.
    fn ranged(&mut self, value: f32, lo: f32, hi: f32, fallback: f32, at: &str) -> f32 {
        if !value.is_finite() {
            self.warnings.push(format!("{at}: {value} is not finite; using {fallback}"));
            return fallback;
        }
        if value < lo || value > hi {
            let c = value.clamp(lo, hi);
            self.warnings.push(format!("{at}: {value} is outside {lo}..{hi}; clamped to {c}"));
            return c;
        }
        value
    }

    /// Every material, its textures' images still glTF image indices.
    pub(super) fn materials(&mut self) -> Vec<Material> {
        let doc = self.doc;
        doc.materials().map(|m| self.material(&m)).collect()
    }

    fn material(&mut self, m: &gltf::Material) -> Material {
        let i = m.index().unwrap_or(0);
        let at = |rest: &str| format!("/materials/{i}/{rest}");
        let pbr = m.pbr_metallic_roughness();
        let mut base_color = pbr.base_color_factor();
        for (k, c) in base_color.iter_mut().enumerate() {
            *c = self.ranged(*c, 0.0, 1.0, 1.0, &at(&format!("pbrMetallicRoughness/baseColorFactor/{k}")));
        }
        let metallic = self.ranged(pbr.metallic_factor(), 0.0, 1.0, 1.0, &at("pbrMetallicRoughness/metallicFactor"));
        let roughness = self.ranged(pbr.roughness_factor(), 0.0, 1.0, 1.0, &at("pbrMetallicRoughness/roughnessFactor"));
        let strength = m.emissive_strength().unwrap_or(1.0);
        let strength = self.ranged(
            strength,
            0.0,
            f32::MAX,
            1.0,
            &at("extensions/KHR_materials_emissive_strength/emissiveStrength"),
        );
        let mut emissive = m.emissive_factor();
        for (k, c) in emissive.iter_mut().enumerate() {
            *c = self.ranged(*c, 0.0, 1.0, 0.0, &at(&format!("emissiveFactor/{k}"))) * strength;
        }
        let alpha_cutoff = self.ranged(m.alpha_cutoff().unwrap_or(0.5), 0.0, f32::MAX, 0.5, &at("alphaCutoff"));
        let mut out = Material {
            name: m.name().map(str::to_string).unwrap_or_else(|| format!("material {i}")),
            base_color,
            metallic,
            roughness,
            emissive,
            alpha_mode: match m.alpha_mode() {
                gltf::material::AlphaMode::Opaque => AlphaMode::Opaque,
                gltf::material::AlphaMode::Mask => AlphaMode::Mask,
                gltf::material::AlphaMode::Blend => AlphaMode::Blend,
            },
            alpha_cutoff,
            double_sided: m.double_sided(),
            ..Material::default()
        };
        if let Some(t) = pbr.base_color_texture() {
            out.base_color_texture = self.texture_ref(t.texture(), t.tex_coord(), &at(SLOT_NAMES[0]));
        }
        if let Some(t) = pbr.metallic_roughness_texture() {
            out.metallic_roughness_texture = self.texture_ref(t.texture(), t.tex_coord(), &at(SLOT_NAMES[1]));
        }
        if let Some(n) = m.normal_texture() {
            out.normal_texture = self.texture_ref(n.texture(), n.tex_coord(), &at(SLOT_NAMES[2]));
            out.normal_scale = self.ranged(n.scale(), f32::MIN, f32::MAX, 1.0, &at("normalTexture/scale"));
        }
        if let Some(o) = m.occlusion_texture() {
            out.occlusion_texture = self.texture_ref(o.texture(), o.tex_coord(), &at(SLOT_NAMES[3]));
            out.occlusion_strength = self.ranged(o.strength(), 0.0, 1.0, 1.0, &at("occlusionTexture/strength"));
        }
        if let Some(t) = m.emissive_texture() {
            out.emissive_texture = self.texture_ref(t.texture(), t.tex_coord(), &at(SLOT_NAMES[4]));
        }
        out
    }

    /// Decodes the images the materials use (each once, whatever its uses) and points the
    /// materials' references at the decoded textures; a bad image becomes a warning and the
    /// references to it are dropped (drawn without that texture).
    pub(super) fn resolve_textures(&mut self, materials: &mut [Material]) -> Vec<Texture> {
        let mut textures = Vec::new();
        let mut by_image: HashMap<usize, Option<usize>> = HashMap::new();
        for (mi, m) in materials.iter_mut().enumerate() {
            let slots = [
                &mut m.base_color_texture,
                &mut m.metallic_roughness_texture,
                &mut m.normal_texture,
                &mut m.occlusion_texture,
                &mut m.emissive_texture,
            ];
            for (slot, name) in slots.into_iter().zip(SLOT_NAMES) {
                let Some(r) = slot.as_mut() else { continue };
                let img = r.image;
                let resolved = if self.bad_images.contains(&img) {
                    None
                } else {
                    *by_image.entry(img).or_insert_with(|| {
                        match self.clock.time(Stage::Images, || self.decode_image(img)) {
                            Ok(t) => {
                                textures.push(t);
                                Some(textures.len() - 1)
                            }
                            Err(msg) => {
                                self.warnings.push(format!(
                                    "image {img} (/materials/{mi}/{name}): {msg}; drawn without texture"
                                ));
                                None
                            }
                        }
                    })
                };
                match resolved {
                    Some(t) => r.image = t,
                    None => *slot = None,
                }
            }
        }
        textures
    }
}
