// The environment behind the model (`--background env`): a full-screen triangle whose pixels
// look up the unblurred cube along their view ray, then the same exposure and tone mapping
// the pbr shader applies (Khronos PBR Neutral, three.js's ACES fit, or none). Drawn first in
// the scene pass, at the far plane, without depth writes.

struct Background {
    inv_view_proj: mat4x4<f32>,
    world_to_env: mat3x3<f32>,
    // x = intensity, y = exposure scale (2^EV), z = tone map (0 none, 1 PBR Neutral, 2 ACES)
    params: vec4<f32>,
};

@group(0) @binding(0) var env_cube: texture_cube<f32>;
@group(0) @binding(1) var env_sampler: sampler;
@group(0) @binding(2) var<uniform> bg: Background;

struct VsOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) ndc: vec2<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> VsOut {
    let p = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u)) * 2.0 - 1.0;
    var out: VsOut;
    out.pos = vec4<f32>(p, 1.0, 1.0);
    out.ndc = p;
    return out;
}

fn pbr_neutral(c_in: vec3<f32>) -> vec3<f32> {
    let start = 0.8 - 0.04;
    let desaturation = 0.15;
    var c = c_in;
    let x = min(c.r, min(c.g, c.b));
    let offset = select(0.04, x - 6.25 * x * x, x < 0.08);
    c -= offset;
    let peak = max(c.r, max(c.g, c.b));
    if peak < start {
        return c;
    }
    let d = 1.0 - start;
    let new_peak = 1.0 - d * d / (peak + d - start);
    c *= new_peak / peak;
    let g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
    return mix(c, vec3<f32>(new_peak), g);
}

fn aces(c_in: vec3<f32>) -> vec3<f32> {
    let input = mat3x3<f32>(vec3<f32>(0.59719, 0.07600, 0.02840), vec3<f32>(0.35458, 0.90834, 0.13383), vec3<f32>(0.04823, 0.01566, 0.83777));
    let output = mat3x3<f32>(vec3<f32>(1.60475, -0.10208, -0.00327), vec3<f32>(-0.53108, 1.10813, -0.07276), vec3<f32>(-0.07367, -0.00605, 1.07602));
    let v = input * (c_in / 0.6);
    let a = v * (v + 0.0245786) - 0.000090537;
    let b = v * (0.983729 * v + 0.4329510) + 0.238081;
    return clamp(output * (a / b), vec3<f32>(0.0), vec3<f32>(1.0));
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    let near = bg.inv_view_proj * vec4<f32>(in.ndc, 0.0, 1.0);
    let far = bg.inv_view_proj * vec4<f32>(in.ndc, 1.0, 1.0);
    let dir = normalize(far.xyz / far.w - near.xyz / near.w);
    var c = textureSampleLevel(env_cube, env_sampler, bg.world_to_env * dir, 0.0).rgb * bg.params.x * bg.params.y;
    if bg.params.z > 1.5 {
        c = aces(c);
    } else if bg.params.z > 0.5 {
        c = pbr_neutral(c);
    }
    return vec4<f32>(c, 1.0);
}
