// Shared by the ibl_* shaders (prepended to each): cube face directions, the equirect
// mapping, GGX sampling and the SH9 basis. Conventions: see src/render/ibl.rs.

const PI: f32 = 3.14159265358979;
// The largest finite f16: brighter radiance would become inf in an Rgba16Float texel.
const HALF_MAX: f32 = 65504.0;

// The direction through (u, v) in [0,1]² of cube `face` (Vulkan/D3D layer order +X -X +Y -Y
// +Z -Z, v down the face).
fn face_dir(face: u32, uv: vec2<f32>) -> vec3<f32> {
    let s = uv.x * 2.0 - 1.0;
    let t = uv.y * 2.0 - 1.0;
    var d: vec3<f32>;
    switch face {
        case 0u: { d = vec3<f32>(1.0, -t, -s); }
        case 1u: { d = vec3<f32>(-1.0, -t, s); }
        case 2u: { d = vec3<f32>(s, 1.0, t); }
        case 3u: { d = vec3<f32>(s, -1.0, -t); }
        case 4u: { d = vec3<f32>(s, -t, 1.0); }
        default: { d = vec3<f32>(-s, -t, -1.0); }
    }
    return normalize(d);
}

// Van der Corput / Hammersley point i of n.
fn hammersley(i: u32, n: u32) -> vec2<f32> {
    return vec2<f32>((f32(i) + 0.5) / f32(n), f32(reverseBits(i)) * 2.3283064365386963e-10);
}

// A half vector around `n` distributed as GGX D(h)·(n·h) for alpha = roughness².
fn sample_ggx(xi: vec2<f32>, alpha: f32, n: vec3<f32>) -> vec3<f32> {
    let a2 = alpha * alpha;
    let phi = 2.0 * PI * xi.y;
    let cos_t = sqrt((1.0 - xi.x) / (1.0 + (a2 - 1.0) * xi.x));
    let sin_t = sqrt(max(1.0 - cos_t * cos_t, 0.0));
    let h = vec3<f32>(sin_t * cos(phi), sin_t * sin(phi), cos_t);
    let up = select(vec3<f32>(1.0, 0.0, 0.0), vec3<f32>(0.0, 0.0, 1.0), abs(n.z) < 0.999);
    let tx = normalize(cross(up, n));
    let ty = cross(n, tx);
    return normalize(tx * h.x + ty * h.y + n * h.z);
}

fn d_ggx(n_h: f32, alpha: f32) -> f32 {
    let a2 = alpha * alpha;
    let f = n_h * n_h * (a2 - 1.0) + 1.0;
    return a2 / (PI * f * f);
}

// The nine real SH basis functions: l=0; l=1 (y, z, x); l=2 (xy, yz, 3z²-1, xz, x²-y²).
fn sh_basis(d: vec3<f32>) -> array<f32, 9> {
    return array<f32, 9>(
        0.282094792,
        0.488602512 * d.y,
        0.488602512 * d.z,
        0.488602512 * d.x,
        1.092548431 * d.x * d.y,
        1.092548431 * d.y * d.z,
        0.315391565 * (3.0 * d.z * d.z - 1.0),
        1.092548431 * d.x * d.z,
        0.546274215 * (d.x * d.x - d.y * d.y),
    );
}
