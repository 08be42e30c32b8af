// Irradiance SH9: project the radiance of one source mip onto the SH basis (each texel
// weighted by its solid angle), convolve with the clamped cosine (π, 2π/3, π/4) and divide
// by π, so that Lambert diffuse = albedo · Σ sh[i]·Y_i(n). One workgroup does it all.

@group(0) @binding(0) var src: texture_2d_array<f32>;
@group(0) @binding(1) var<storage, read_write> out: array<vec4<f32>, 9>;

const THREADS: u32 = 64u;
var<workgroup> partial: array<array<vec4<f32>, 9>, THREADS>;

@compute @workgroup_size(64, 1, 1)
fn main(@builtin(local_invocation_index) t: u32) {
    let size = textureDimensions(src).x;
    let total = size * size * 6u;
    var acc: array<vec4<f32>, 9>;
    for (var k = 0u; k < 9u; k++) {
        acc[k] = vec4<f32>(0.0);
    }
    for (var i = t; i < total; i += THREADS) {
        let face = i / (size * size);
        let x = i % size;
        let y = (i / size) % size;
        let uv = (vec2<f32>(f32(x), f32(y)) + 0.5) / f32(size);
        let st = uv * 2.0 - 1.0;
        // Solid angle of the texel: (2/size)² / (1 + s² + t²)^(3/2).
        let r2 = 1.0 + dot(st, st);
        let d_omega = 4.0 / (f32(size * size) * r2 * sqrt(r2));
        let c = textureLoad(src, vec2<u32>(x, y), face, 0).rgb;
        let y_lm = sh_basis(face_dir(face, uv));
        for (var k = 0u; k < 9u; k++) {
            acc[k] += vec4<f32>(c * y_lm[k], 1.0) * d_omega;
        }
    }
    partial[t] = acc;
    workgroupBarrier();
    if t == 0u {
        var sum: array<vec4<f32>, 9>;
        for (var k = 0u; k < 9u; k++) {
            sum[k] = vec4<f32>(0.0);
            for (var j = 0u; j < THREADS; j++) {
                sum[k] += partial[j][k];
            }
        }
        // The texels' solid angles sum to 4π only approximately: normalise by their sum.
        let norm = 4.0 * PI / sum[0].w;
        let band = array<f32, 9>(1.0, 2.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0, 0.25, 0.25, 0.25, 0.25, 0.25);
        for (var k = 0u; k < 9u; k++) {
            out[k] = vec4<f32>(sum[k].rgb * norm * band[k], 0.0);
        }
    }
}
