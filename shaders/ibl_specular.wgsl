// One GGX-prefiltered mip of the specular cube (N = V = R, Karis 2013), importance sampled,
// each sample read from the source chain at the mip whose texel matches the sample's solid
// angle (Křivánek & Colbert 2008), which keeps bright small sources from becoming fireflies.

const FILTER_SAMPLES: u32 = 64u;

struct Params {
    // x = alpha (roughness²), y = samples, z = source face size (mip 0), w = source mips
    v: vec4<f32>,
};

@group(0) @binding(0) var src: texture_cube<f32>;
@group(0) @binding(1) var src_sampler: sampler;
@group(0) @binding(2) var dst: texture_storage_2d_array<rgba16float, write>;
@group(0) @binding(3) var<uniform> params: Params;

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(dst).x;
    if id.x >= size || id.y >= size {
        return;
    }
    let alpha = params.v.x;
    let n_samples = u32(params.v.y);
    let src_size = params.v.z;
    let max_lod = params.v.w - 1.0;
    let n = face_dir(id.z, (vec2<f32>(id.xy) + 0.5) / f32(size));
    // Solid angle of one source texel (at a face centre).
    let omega_p = 4.0 * PI / (6.0 * src_size * src_size);
    var sum = vec3<f32>(0.0);
    var weight = 0.0;
    for (var i = 0u; i < n_samples; i++) {
        let h = sample_ggx(hammersley(i, n_samples), alpha, n);
        let n_h = dot(n, h);
        let l = 2.0 * n_h * h - n;
        let n_l = dot(n, l);
        if n_l > 0.0 {
            // pdf of l with n = v: D(h)·(n·h) / (4 v·h) = D / 4.
            let pdf = d_ggx(n_h, alpha) * 0.25;
            // The sample's solid angle, as if at least FILTER_SAMPLES were taken: with fewer
            // (the narrow low-roughness lobes) a full-size footprint would blur the lobe itself.
            let omega_s = 1.0 / (f32(max(n_samples, FILTER_SAMPLES)) * pdf + 1e-6);
            let lod = clamp(0.5 * log2(omega_s / omega_p), 0.0, max_lod);
            sum += textureSampleLevel(src, src_sampler, l, lod).rgb * n_l;
            weight += n_l;
        }
    }
    textureStore(dst, id.xy, id.z, vec4<f32>(sum / max(weight, 1e-6), 1.0));
}
