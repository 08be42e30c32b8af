// Lit, textured, skinned triangles, concatenated after skinning.wgsl by render/mesh.rs.
// Shading is glTF 2.0's metallic-roughness model (Appendix B) as the Khronos sample renderer
// evaluates it, under the punctual lights and the environment of group 3 (render/lighting.rs),
// then exposure and tone mapping; the target's sRGB encode comes after.

struct Camera {
    view_proj: mat4x4<f32>,
    eye: vec4<f32>,
    // xyz: direction towards the inspection views' key light (world space).
    light_dir: vec4<f32>,
    // x: exposure scale 2^EV, y: tone mapping (TONEMAP_*), z: 1 = clay.
    look: vec4<f32>,
}

struct Draw {
    model: mat4x4<f32>,
    base_color: vec4<f32>,
    // x: palette offset, y: 1 when skinned, z: 1 = PBR shading (0: the inspection views'
    // shading: weights, ghosts), w: SKIN_LBS or SKIN_DQS.
    flags: vec4<u32>,
    // x: 1 = colour by the weight of joint y (index into the skin's joints); z: 1 = flat
    // shading (face normals from screen-space derivatives); w: the DQS share of SKIN_BLEND
    // (f32 bits).
    view: vec4<u32>,
    // Instance i (0 for a single draw) has the world matrix instance_models[y + i] (placement ·
    // model, multiplied on the CPU) and its joints start z · i after the palette offset (z = 0:
    // one palette for all). x: 1 when instanced. One path for both: a branch on instancing made
    // lavapipe's single draws several times slower.
    instance: vec4<u32>,
    // Morph targets (see morph_vertex): first delta, vertex count, target count (0: none),
    // first weight.
    morph: vec4<u32>,
    // The per-vertex DQS share map of SKIN_BLEND (see dqs_share): x = 1 when used, y = its
    // first entry in morph_deltas. z = 1: instanced ghosts, instance i tinted
    // instance_tints[w + i] and morphed by its own weights, i · (target count) after the draw's.
    blend_map: vec4<u32>,
    // The skin cache (render/skin_cache.rs) region of a draw the shadow pass skinned this
    // frame: x = its first entry, y = the draw's first instance index, z = vertices per
    // instance, w = 1 when the shadow pass writes it (read by SKIN_CACHED pipelines).
    cache: vec4<u32>,
}

@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<storage, read> palette: array<mat4x4<f32>>;
@group(0) @binding(2) var<storage, read> joint_dqs: array<JointDq>;
@group(0) @binding(3) var<storage, read> instance_models: array<mat4x4<f32>>;
@group(0) @binding(4) var<storage, read> morph_deltas: array<vec4<f32>>;
@group(0) @binding(5) var<storage, read> morph_weights: array<f32>;
@group(0) @binding(6) var<storage, read> instance_tints: array<vec4<f32>>;
// Per cached vertex: (position, sign(det)), (normal, 0), (tangent, 0), as vs_main's Skinned.
@group(0) @binding(8) var<storage, read> skin_cache: array<vec4<f32>>;
@group(1) @binding(0) var<uniform> draw: Draw;
// The material: five textures and their samplers, then the factors.
@group(2) @binding(0) var base_texture: texture_2d<f32>;
@group(2) @binding(1) var base_sampler: sampler;
@group(2) @binding(2) var mr_texture: texture_2d<f32>;
@group(2) @binding(3) var mr_sampler: sampler;
@group(2) @binding(4) var normal_texture: texture_2d<f32>;
@group(2) @binding(5) var normal_sampler: sampler;
@group(2) @binding(6) var occlusion_texture: texture_2d<f32>;
@group(2) @binding(7) var occlusion_sampler: sampler;
@group(2) @binding(8) var emissive_texture: texture_2d<f32>;
@group(2) @binding(9) var emissive_sampler: sampler;

struct MaterialFactors {
    // rgb: emissive (strength applied), w: normal scale.
    emissive: vec4<f32>,
    // metallic, roughness, occlusion strength, alpha cutoff.
    params: vec4<f32>,
    // x: bit k = texture slot k bound (base, metallic-roughness, normal, occlusion, emissive);
    // y: bit k = slot k reads TEXCOORD_1; z: alpha mode (ALPHA_*); w: double-sided.
    flags: vec4<u32>,
}
@group(2) @binding(10) var<uniform> material: MaterialFactors;

// The lighting group: the fixed interface of #21 (see render/lighting.rs).
@group(3) @binding(0) var env_specular: texture_cube<f32>;
@group(3) @binding(1) var env_sampler: sampler;
@group(3) @binding(2) var brdf_lut: texture_2d<f32>;
struct EnvUniform {
    sh: array<vec4<f32>, 9>,
    world_to_env: mat3x3<f32>,
    // x = intensity, y = specular mip count, z = 1 if an environment is present.
    params: vec4<f32>,
}
@group(3) @binding(3) var<uniform> env: EnvUniform;
@group(3) @binding(4) var shadow_map: texture_depth_2d;
@group(3) @binding(5) var shadow_sampler: sampler_comparison;
struct LightsUniform {
    shadow_view_proj: mat4x4<f32>,
    // x = 1 if enabled, y = depth bias, z = normal-offset bias (world units), w = 1/size.
    shadow: vec4<f32>,
    // x = number of lights, y = index of the shadow-casting light (or 0xffffffff).
    counts: vec4<u32>,
}
@group(3) @binding(6) var<uniform> lights_info: LightsUniform;
struct PunctualLight {
    position: vec4<f32>,
    direction: vec4<f32>,
    color: vec4<f32>,
    cone: vec4<f32>,
}
@group(3) @binding(7) var<storage, read> lights: array<PunctualLight>;

// What a pipeline can reach (pipeline-overridable constants, render/variant.rs): a pipeline
// built for one material and frame leaves out the code of the textures, alpha mode, shading,
// shadow and environment it cannot meet, because software rasterizers (lavapipe) execute a
// branch that no lane takes under an empty mask instead of jumping over it. The defaults keep
// everything, decided at run time by the uniforms as before.
// Bit k: texture slot k may be bound (base, metallic-roughness, normal, occlusion, emissive).
override TEXTURES: u32 = 31u;
override ALPHA_MASK_ON: bool = true;
// SHADING_PBR or SHADING_INSPECTION (ghosts, the weight view, the old look), or SHADING_ANY:
// the draw's flags.z.
override SHADING: u32 = 2u;
override SHADOW_ON: bool = true;
override IBL_ON: bool = true;
// Some light is a point or spot light (false: directional lights only).
override POSITIONAL_LIGHTS_ON: bool = true;
override WEIGHTS_ON: bool = true;
override FLAT_ON: bool = true;
// TONEMAP_NONE/NEUTRAL/ACES, or TONEMAP_ANY: camera.look.y.
override TONEMAP_MODE: u32 = 3u;
// The draw's vertices were morphed and skinned this frame by the shadow pass's vertex stage
// (shadow_cache.wgsl): read them from the skin cache instead of skinning again.
override SKIN_CACHED: bool = false;
const SHADING_INSPECTION: u32 = 0u;
const SHADING_PBR: u32 = 1u;
const SHADING_ANY: u32 = 2u;
const TONEMAP_ANY: u32 = 3u;

const PI: f32 = 3.141592653589793;
const TONEMAP_NONE: u32 = 0u;
const TONEMAP_NEUTRAL: u32 = 1u;
const TONEMAP_ACES: u32 = 2u;
const ALPHA_MASK: u32 = 1u;
const ALPHA_BLEND: u32 = 2u;
const CLAY_BASE: f32 = 0.5;
const CLAY_ROUGHNESS: f32 = 0.5;

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
    @location(3) joints0: vec4<u32>,
    @location(4) joints1: vec4<u32>,
    @location(5) weights0: vec4<f32>,
    @location(6) weights1: vec4<f32>,
    @location(7) tangent: vec4<f32>,
    @location(8) color: vec4<f32>,
    @location(9) uv1: vec2<f32>,
}

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world_pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
    // Weight of the selected joint (weight view only).
    @location(3) weight: f32,
    // sign(det) of model · skin: -1 where the triangle is mirrored, so its front is clockwise.
    @location(4) handed: f32,
    // The base colour: the draw's, or an instanced ghost's own tint.
    @location(5) @interpolate(flat) tint: vec4<f32>,
    // World tangent (xyz, not unit) and w = the file's sign × `handed`, so that the
    // bitangent cross(n, t) · w follows a mirror (zero xyz: no tangents).
    @location(6) tangent: vec4<f32>,
    @location(7) color: vec4<f32>,
    @location(8) uv1: vec2<f32>,
}

@vertex
fn vs_main(v: VertexIn, @builtin(instance_index) instance: u32, @builtin(vertex_index) vertex: u32) -> VertexOut {
    let inf = Influences(v.joints0, v.joints1, v.weights0, v.weights1);
    // For a single draw this is its draw.model, so it computes what it did before instancing.
    let model = instance_models[draw.instance.y + instance];
    let offset = draw.flags.x + instance * draw.instance.z;
    // Morph first, then skin. Every primitive has its own vertex buffer, so vertex_index is
    // the vertex's index in the primitive.
    // Instanced ghosts (blend_map.z = 1) each have their own weights and tint; without a
    // branch, so other draws pay one multiply and one read.
    let per = draw.blend_map.z;
    var info = draw.morph;
    info.w = info.w + instance * info.z * per;
    let tint = select(draw.base_color, instance_tints[draw.blend_map.w + instance * per], per == 1u);
    var s: Skinned;
    if (SKIN_CACHED) {
        let at = 3u * (draw.cache.x + (instance - draw.cache.y) * draw.cache.z + vertex);
        let p = skin_cache[at];
        s = Skinned(p.xyz, skin_cache[at + 1u].xyz, p.w, skin_cache[at + 2u].xyz);
    } else {
        s = morph_and_skin(info, inf, vertex, v.position, v.normal, v.tangent.xyz, offset);
    }
    let world = model * vec4<f32>(s.position, 1.0);
    var out: VertexOut;
    out.clip = camera.view_proj * world;
    out.world_pos = world.xyz;
    out.normal = normal_matrix(model) * s.normal;
    out.handed = s.handed * handedness(model);
    out.uv = v.uv;
    out.tint = tint;
    // Tangents move with the surface: the linear part, no cofactor.
    let has_tangent = dot(v.tangent.xyz, v.tangent.xyz) > 0.0;
    let t_world = mat3x3<f32>(model[0].xyz, model[1].xyz, model[2].xyz) * s.tangent;
    out.tangent = select(vec4<f32>(0.0), vec4<f32>(t_world, v.tangent.w * out.handed), has_tangent);
    out.color = v.color;
    out.uv1 = v.uv1;
    var w = 0.0;
    if (WEIGHTS_ON && draw.view.x == 1u && draw.flags.y == 1u) {
        for (var k = 0u; k < 8u; k = k + 1u) {
            if (influence_joint(inf, k) == draw.view.y) {
                w = w + influence_weight(inf, k);
            }
        }
    }
    out.weight = w;
    return out;
}

struct PlainIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
}

// Unskinned position + normal meshes (metaballs).
@vertex
fn vs_plain(v: PlainIn) -> VertexOut {
    let world = draw.model * vec4<f32>(v.position, 1.0);
    var out: VertexOut;
    out.clip = camera.view_proj * world;
    out.world_pos = world.xyz;
    out.normal = normal_matrix(draw.model) * v.normal;
    out.uv = vec2<f32>(0.0);
    out.weight = 0.0;
    out.handed = handedness(draw.model);
    out.tint = draw.base_color;
    out.tangent = vec4<f32>(0.0);
    out.color = vec4<f32>(1.0);
    out.uv1 = vec2<f32>(0.0);
    return out;
}

// Weight → colour: dark blue (0) through cyan, green, yellow to red (1).
fn weight_ramp(w: f32) -> vec3<f32> {
    let t = clamp(w, 0.0, 1.0);
    let c0 = vec3<f32>(0.05, 0.08, 0.35);
    let c1 = vec3<f32>(0.0, 0.55, 0.9);
    let c2 = vec3<f32>(0.1, 0.8, 0.2);
    let c3 = vec3<f32>(0.95, 0.85, 0.1);
    let c4 = vec3<f32>(0.9, 0.1, 0.05);
    if (t < 0.25) { return mix(c0, c1, t * 4.0); }
    if (t < 0.5) { return mix(c1, c2, (t - 0.25) * 4.0); }
    if (t < 0.75) { return mix(c2, c3, (t - 0.5) * 4.0); }
    return mix(c3, c4, (t - 0.75) * 4.0);
}


// ---- glTF 2.0 Appendix B, as the Khronos sample renderer evaluates it ----

// Fresnel-Schlick.
fn f_schlick(f0: vec3<f32>, v_dot_h: f32) -> vec3<f32> {
    let x = clamp(1.0 - v_dot_h, 0.0, 1.0);
    let x2 = x * x;
    return f0 + (vec3<f32>(1.0) - f0) * (x2 * x2 * x);
}

// Smith height-correlated visibility V = G / (4 N·L N·V), alpha = roughness².
fn v_ggx(n_dot_l: f32, n_dot_v: f32, alpha: f32) -> f32 {
    let a2 = alpha * alpha;
    let gv = n_dot_l * sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2);
    let gl = n_dot_v * sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2);
    let g = gv + gl;
    return select(0.0, 0.5 / g, g > 0.0);
}

// Trowbridge-Reitz (GGX) distribution.
fn d_ggx(n_dot_h: f32, alpha: f32) -> f32 {
    let a2 = alpha * alpha;
    let f = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    return a2 / (PI * f * f);
}

struct Surface {
    base: vec3<f32>,
    metallic: f32,
    roughness: f32,
    n: vec3<f32>,
    v: vec3<f32>,
}

// The BRDF times N·L for light arriving from l: mix(dielectric, metal, metallic) with the
// dielectric = mix(Lambert, specular, Fresnel(0.04)) and the metal = specular · Fresnel(base).
fn brdf_cos(s: Surface, l: vec3<f32>) -> vec3<f32> {
    let n_dot_l = clamp(dot(s.n, l), 0.0, 1.0);
    if (n_dot_l <= 0.0) {
        return vec3<f32>(0.0);
    }
    let h = normalize(l + s.v);
    let n_dot_v = clamp(abs(dot(s.n, s.v)), 0.0001, 1.0);
    let n_dot_h = clamp(dot(s.n, h), 0.0, 1.0);
    let v_dot_h = clamp(dot(s.v, h), 0.0, 1.0);
    let alpha = s.roughness * s.roughness;
    let spec = v_ggx(n_dot_l, n_dot_v, alpha) * d_ggx(n_dot_h, alpha);
    let diffuse = s.base / PI;
    let dielectric = mix(diffuse, vec3<f32>(spec), f_schlick(vec3<f32>(0.04), v_dot_h));
    let metal = spec * f_schlick(s.base, v_dot_h);
    return mix(dielectric, metal, s.metallic) * n_dot_l;
}

// KHR_lights_punctual's range falloff: (1 − (d/range)⁴)₊ / d² (range 0: 1/d²).
fn range_attenuation(range: f32, d: f32) -> f32 {
    let inv_sq = 1.0 / max(d * d, 1e-8);
    if (range <= 0.0) {
        return inv_sq;
    }
    let r = d / range;
    return clamp(1.0 - r * r * r * r, 0.0, 1.0) * inv_sq;
}

// The shadow factor of the shadow-casting light: a percentage-closer filter, the receiver
// moved along its normal first (normal-offset bias). 1 outside the map.
fn shadow_factor(world: vec3<f32>, n: vec3<f32>) -> f32 {
    let p = world + n * lights_info.shadow.z;
    let clip = lights_info.shadow_view_proj * vec4<f32>(p, 1.0);
    let ndc = clip.xyz / clip.w;
    let uv = vec2<f32>(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5);
    if (any(uv < vec2<f32>(0.0)) || any(uv > vec2<f32>(1.0)) || ndc.z > 1.0) {
        return 1.0;
    }
    // One bilinear comparison: the 2×2 texels around the point, compared, then filtered. The
    // map has 1.5 texels per pixel (render/shadow.rs, map_size), so the wider tent four taps
    // gave was under a pixel wider, at four times the cost in every fragment lavapipe shades.
    return textureSampleCompareLevel(shadow_map, shadow_sampler, uv, ndc.z - lights_info.shadow.y);
}

// Σ over the punctual lights of radiance × BRDF × N·L.
fn punctual(s: Surface, world: vec3<f32>, n_geom: vec3<f32>) -> vec3<f32> {
    var sum = vec3<f32>(0.0);
    let count = min(lights_info.counts.x, arrayLength(&lights));
    for (var i = 0u; i < count; i = i + 1u) {
        let light = lights[i];
        var l = -light.direction.xyz;
        var intensity = light.color.rgb;
        if (POSITIONAL_LIGHTS_ON && light.position.w != 0.0) {
            let to = light.position.xyz - world;
            let d = length(to);
            l = to / max(d, 1e-8);
            intensity = intensity * range_attenuation(light.direction.w, d);
            if (light.position.w == 2.0) {
                let cd = dot(normalize(light.direction.xyz), -l);
                intensity = intensity * smoothstep(light.cone.y, light.cone.x, cd);
            }
        }
        if (SHADOW_ON && i == lights_info.counts.y && lights_info.shadow.x == 1.0) {
            intensity = intensity * shadow_factor(world, n_geom);
        }
        sum = sum + intensity * brdf_cos(s, normalize(l));
    }
    return sum;
}

// Σ sh[i] Y_i(d), the contract's basis order and constants.
fn sh_irradiance(d: vec3<f32>) -> vec3<f32> {
    var e = env.sh[0].rgb * 0.282095;
    e = e + env.sh[1].rgb * (0.488603 * d.y) + env.sh[2].rgb * (0.488603 * d.z) + env.sh[3].rgb * (0.488603 * d.x);
    e = e + env.sh[4].rgb * (1.092548 * d.x * d.y) + env.sh[5].rgb * (1.092548 * d.y * d.z);
    e = e + env.sh[6].rgb * (0.315392 * (3.0 * d.z * d.z - 1.0)) + env.sh[7].rgb * (1.092548 * d.x * d.z);
    e = e + env.sh[8].rgb * (0.546274 * (d.x * d.x - d.y * d.y));
    return max(e, vec3<f32>(0.0));
}

// Split-sum image-based light (Karis 2013) weighted as Fdez-Agüera (2019) composes it:
// [0] FssEss = F0·A + B from the LUT, the single-scattering albedo (exactly the split-sum
// integral of Schlick's Fresnel; the Khronos renderer's F0 + (max(1 − r, F0) − F0)·(1 − n·v)⁵ in
// place of F0 counts the Fresnel twice and overstates a dielectric's albedo at grazing n·v by
// 36–120%); [1] FmsEms, the multiple-scattering term, so that a white metal under a white
// environment keeps all its energy (F0 = 1: FssEss + FmsEms = A + B + (1 − A − B) = 1) rather
// than darkening at high roughness as single scattering does.
fn ibl_fresnel(f0: vec3<f32>, ab: vec2<f32>) -> array<vec3<f32>, 2> {
    let fss_ess = f0 * ab.x + ab.y;
    let ems = 1.0 - (ab.x + ab.y);
    let f_avg = f0 + (1.0 - f0) / 21.0;
    let fms_ems = ems * fss_ess * f_avg / (1.0 - f_avg * ems);
    return array<vec3<f32>, 2>(fss_ess, fms_ems);
}

// Where the specular lobe gathers most of its light: the mirror direction bent towards the
// normal as the lobe widens (Lagarde & de Rousiers 2014, "Moving Frostbite to PBR",
// getSpecularDominantDir), all the way at roughness 1, where GGX·cos is a lobe around n.
// Against an f64 Monte-Carlo integral under the three.js test's environment the split sum
// along it errs −1.5%, −3.6%, +1.2% at roughness 0.5, 0.75, 1, along the mirror −5%, −13%,
// −22% (scripts/ibl_reference.mjs); tests/pbr.rs checks the whole image-based light so.
fn specular_dominant(n: vec3<f32>, r: vec3<f32>, roughness: f32) -> vec3<f32> {
    let a = roughness * roughness;
    let smooth_ = 1.0 - a;
    return normalize(mix(n, r, smooth_ * (sqrt(smooth_) + a)));
}

// Diffuse from the SH9 irradiance; specular from the prefiltered cube at mip roughness ·
// (mips − 1) along the dominant direction; Fdez-Agüera's composition FssEss · radiance +
// (FmsEms + kD) · irradiance: multiply scattered light leaves the surface spread out as
// diffuse light does, so it gathers the irradiance, not the mirror's radiance. The
// dielectric/metal mix as for punctual lights.
fn ambient(s: Surface) -> vec3<f32> {
    let to_env = env.world_to_env;
    let irradiance = sh_irradiance(normalize(to_env * s.n));
    let diffuse = s.base * irradiance;
    if (!IBL_ON || env.params.z != 1.0) {
        return env.params.x * diffuse * (1.0 - s.metallic);
    }
    let n_dot_v = clamp(dot(s.n, s.v), 0.0001, 1.0);
    let r = to_env * specular_dominant(s.n, reflect(-s.v, s.n), s.roughness);
    let lod = s.roughness * max(env.params.y - 1.0, 0.0);
    let radiance = textureSampleLevel(env_specular, env_sampler, r, lod).rgb;
    let ab = textureSampleLevel(brdf_lut, env_sampler, vec2<f32>(n_dot_v, s.roughness), 0.0).rg;
    let wd = ibl_fresnel(vec3<f32>(0.04), ab);
    let wm = ibl_fresnel(s.base, ab);
    let dielectric = diffuse * (1.0 - wd[0] - wd[1]) + radiance * wd[0] + irradiance * wd[1];
    let metal = radiance * wm[0] + irradiance * wm[1];
    return env.params.x * mix(dielectric, metal, s.metallic);
}

// Khronos PBR Neutral (KhronosGroup/ToneMapping, the reference GLSL).
fn tonemap_neutral(c_in: vec3<f32>) -> vec3<f32> {
    let start = 0.8 - 0.04;
    let desaturation = 0.15;
    var c = c_in;
    let x = min(c.r, min(c.g, c.b));
    let offset = select(0.04, x - 6.25 * x * x, x < 0.08);
    c = c - offset;
    let peak = max(c.r, max(c.g, c.b));
    if (peak < start) {
        return c;
    }
    let d = 1.0 - start;
    let new_peak = 1.0 - d * d / (peak + d - start);
    c = c * (new_peak / peak);
    let g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
    return mix(c, vec3<f32>(new_peak), g);
}

// ACES filmic as three.js's ACESFilmicToneMapping (Narkowicz/Hill fit, exposure / 0.6).
fn tonemap_aces(c_in: vec3<f32>) -> vec3<f32> {
    let input_mat = mat3x3<f32>(
        vec3<f32>(0.59719, 0.07600, 0.02840),
        vec3<f32>(0.35458, 0.90834, 0.13383),
        vec3<f32>(0.04823, 0.01566, 0.83777),
    );
    let output_mat = mat3x3<f32>(
        vec3<f32>(1.60475, -0.10208, -0.00327),
        vec3<f32>(-0.53108, 1.10813, -0.07276),
        vec3<f32>(-0.07367, -0.00605, 1.07602),
    );
    var c = input_mat * (c_in / 0.6);
    let a = c * (c + 0.0245786) - 0.000090537;
    let b = c * (0.983729 * c + 0.4329510) + 0.238081;
    c = output_mat * (a / b);
    return clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
}

fn tone_map(c: vec3<f32>) -> vec3<f32> {
    let exposed = c * camera.look.x;
    let mode = select(u32(camera.look.y), TONEMAP_MODE, TONEMAP_MODE != TONEMAP_ANY);
    if (mode == TONEMAP_NEUTRAL) {
        return tonemap_neutral(exposed);
    }
    if (mode == TONEMAP_ACES) {
        return tonemap_aces(exposed);
    }
    return exposed;
}

fn has_texture(slot: u32) -> bool {
    return (TEXTURES & (1u << slot)) != 0u && (material.flags.x & (1u << slot)) != 0u;
}

fn uv_of(slot: u32, in: VertexOut) -> vec2<f32> {
    return select(in.uv, in.uv1, (material.flags.y & (1u << slot)) != 0u);
}

// The old single-light look of the inspection views (weights, ghosts, metaballs).
fn inspection(base: vec3<f32>, n: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    let l = normalize(camera.light_dir.xyz);
    let h = normalize(l + v);
    let diffuse = max(dot(n, l), 0.0);
    let spec = pow(max(dot(n, h), 0.0), 48.0) * 0.15;
    // Sky/ground hemisphere ambient keeps the unlit side readable.
    let ambient = mix(vec3<f32>(0.16, 0.15, 0.14), vec3<f32>(0.32, 0.34, 0.38), n.y * 0.5 + 0.5);
    return base * (ambient + vec3<f32>(0.85) * diffuse) + vec3<f32>(spec);
}

// Metaballs and wireframes (vs_plain): the inspection shading, as before.
@fragment
fn fs_plain(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    var n = normalize(in.normal);
    if (front != (in.handed > 0.0)) {
        n = -n;
    }
    let v = normalize(camera.eye.xyz - in.world_pos);
    if (draw.view.z == 1u) {
        // Flat (`--flat`): the face's own normal, turned to the viewer (a uniform branch).
        n = normalize(cross(dpdx(in.world_pos), dpdy(in.world_pos)));
        if (dot(n, v) < 0.0) {
            n = -n;
        }
    }
    return vec4<f32>(inspection(in.tint.rgb, n, v), 1.0);
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    // Uniform per draw (textures may be sampled under these branches).
    let pbr = select(draw.flags.z == 1u, SHADING == SHADING_PBR, SHADING != SHADING_ANY);
    let clay = camera.look.z == 1.0 && pbr;
    var base = in.tint;
    if (pbr) {
        base = base * in.color;
    }
    if (has_texture(0u)) {
        base = base * textureSample(base_texture, base_sampler, uv_of(0u, in));
    }
    if (WEIGHTS_ON && draw.view.x == 1u) {
        base = vec4<f32>(weight_ramp(in.weight), 1.0);
    }
    // MASK: discarded strictly below the cutoff (glTF: alpha ≥ cutoff is opaque).
    if (ALPHA_MASK_ON && pbr && material.flags.z == ALPHA_MASK) {
        if (base.a < material.params.w) {
            discard;
        }
        base.a = 1.0;
    }
    // Normals point to the outside (skinning.wgsl, normal3). glTF's front-face rule: a
    // mirrored triangle's outside is its clockwise side, which the rasterizer calls the back.
    var n = normalize(in.normal);
    let inside = front != (in.handed > 0.0);
    let v = normalize(camera.eye.xyz - in.world_pos);
    var flat_shaded = FLAT_ON && draw.view.z == 1u;
    if (flat_shaded) {
        // Flat: the face's own normal, turned to the viewer. (A uniform branch, so the
        // derivatives are allowed here, and only flat items pay for them.)
        n = normalize(cross(dpdx(in.world_pos), dpdy(in.world_pos)));
        if (dot(n, v) < 0.0) {
            n = -n;
        }
    }
    var n_geom = n;
    let mapped = !flat_shaded && pbr && !clay && has_texture(2u);
    var m = vec3<f32>(0.0, 0.0, 1.0);
    if (mapped) {
        m = textureSample(normal_texture, normal_sampler, uv_of(2u, in)).xyz * 2.0 - 1.0;
    }
    if (mapped && dot(in.tangent.xyz, in.tangent.xyz) > 0.0) {
        // Normal map: the tangent made orthogonal to n, the bitangent cross(n, t) · w (w
        // already carries sign(det), so a mirror keeps the handedness).
        let t = normalize(in.tangent.xyz - n * dot(n, in.tangent.xyz));
        let b = cross(n, t) * select(1.0, -1.0, in.tangent.w < 0.0);
        let scaled = vec3<f32>(m.xy * material.emissive.w, m.z);
        n = normalize(mat3x3<f32>(t, b, n) * scaled);
    }
    if (inside && !flat_shaded) {
        // The inside is seen: the whole frame turns (double-sided back faces).
        n = -n;
        n_geom = -n_geom;
    }
    if (!pbr) {
        let rgb = inspection(base.rgb, n, v);
        // Opaque items write alpha 1 whatever their colour's alpha; translucent ones keep it.
        return vec4<f32>(rgb, select(1.0, base.a, draw.instance.w == 1u));
    }
    var s = Surface(base.rgb, material.params.x, material.params.y, n, v);
    var occlusion = 1.0;
    var emissive = material.emissive.rgb;
    if (has_texture(1u)) {
        let mr = textureSample(mr_texture, mr_sampler, uv_of(1u, in));
        s.roughness = s.roughness * mr.g;
        s.metallic = s.metallic * mr.b;
    }
    if (has_texture(3u)) {
        let ao = textureSample(occlusion_texture, occlusion_sampler, uv_of(3u, in)).r;
        occlusion = 1.0 + material.params.z * (ao - 1.0);
    }
    if (has_texture(4u)) {
        emissive = emissive * textureSample(emissive_texture, emissive_sampler, uv_of(4u, in)).rgb;
    }
    if (clay) {
        s.base = vec3<f32>(CLAY_BASE);
        s.metallic = 0.0;
        s.roughness = CLAY_ROUGHNESS;
        occlusion = 1.0;
        emissive = vec3<f32>(0.0);
    }
    s.roughness = clamp(s.roughness, 0.0, 1.0);
    s.metallic = clamp(s.metallic, 0.0, 1.0);
    let lit = punctual(s, in.world_pos, n_geom) + ambient(s) * occlusion + emissive;
    let rgb = tone_map(lit);
    return vec4<f32>(rgb, select(1.0, base.a, draw.instance.w == 1u));
}

// A translucent item's depth step writes no colour: the cheapest fragment that fits the pass.
@fragment
fn fs_depth() -> @location(0) vec4<f32> {
    return vec4<f32>(0.0);
}
