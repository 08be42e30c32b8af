// The split-sum BRDF table (Karis 2013) with the pbr shader's visibility (Smith
// height-correlated GGX): texel (i, j) holds (r, g) for N·V = (i+0.5)/size, roughness =
// (j+0.5)/size, so that the specular factor is F0·r + g. Written as packed f16 pairs, then
// copied into the Rg16Float texture (Rg16Float is not a core storage format).

struct Params {
    // x = size, y = samples
    v: vec4<u32>,
};

@group(0) @binding(0) var<storage, read_write> out: array<u32>;
@group(0) @binding(1) var<uniform> params: Params;

fn v_smith_correlated(n_v: f32, n_l: f32, alpha: f32) -> f32 {
    let a2 = alpha * alpha;
    let gv = n_l * sqrt(n_v * n_v * (1.0 - a2) + a2);
    let gl = n_v * sqrt(n_l * n_l * (1.0 - a2) + a2);
    return 0.5 / (gv + gl);
}

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = params.v.x;
    if id.x >= size || id.y >= size {
        return;
    }
    let n_samples = params.v.y;
    let n_v = (f32(id.x) + 0.5) / f32(size);
    let roughness = (f32(id.y) + 0.5) / f32(size);
    let alpha = roughness * roughness;
    let v = vec3<f32>(sqrt(1.0 - n_v * n_v), 0.0, n_v);
    let n = vec3<f32>(0.0, 0.0, 1.0);
    var r = 0.0;
    var g = 0.0;
    for (var i = 0u; i < n_samples; i++) {
        let h = sample_ggx(hammersley(i, n_samples), alpha, n);
        let v_h = dot(v, h);
        let l = 2.0 * v_h * h - v;
        let n_l = l.z;
        if n_l > 0.0 && v_h > 0.0 {
            // f·cos / pdf with pdf = D·(n·h)/(4 v·h) and f = D·Vis·F.
            let w = v_smith_correlated(n_v, n_l, alpha) * 4.0 * n_l * v_h / h.z;
            let fc = pow(1.0 - v_h, 5.0);
            r += (1.0 - fc) * w;
            g += fc * w;
        }
    }
    out[id.y * size + id.x] = pack2x16float(vec2<f32>(r, g) / f32(n_samples));
}
