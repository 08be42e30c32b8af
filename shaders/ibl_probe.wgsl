// Reads the maps back the way a shader sees them (tests, debugging): for each query
// (xyz = a world direction, w = lod), the specular cube at world_to_env·dir (mode 0), the SH
// irradiance there (mode 1), or the BRDF table at uv = xy (mode 2); times the intensity.

struct EnvUniform {
    sh: array<vec4<f32>, 9>,
    world_to_env: mat3x3<f32>,
    params: vec4<f32>,
};

@group(0) @binding(0) var env_specular: texture_cube<f32>;
@group(0) @binding(1) var env_sampler: sampler;
@group(0) @binding(2) var brdf_lut: texture_2d<f32>;
@group(0) @binding(3) var<uniform> env: EnvUniform;
@group(0) @binding(4) var<storage, read> queries: array<vec4<f32>>;
@group(0) @binding(5) var<storage, read_write> results: array<vec4<f32>>;
@group(0) @binding(6) var<uniform> mode: vec4<u32>;

fn sh_irradiance(n: vec3<f32>) -> vec3<f32> {
    let y = sh_basis(n);
    var e = vec3<f32>(0.0);
    for (var k = 0u; k < 9u; k++) {
        e += env.sh[k].rgb * y[k];
    }
    return e;
}

@compute @workgroup_size(64, 1, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    if id.x >= arrayLength(&queries) {
        return;
    }
    let q = queries[id.x];
    let d = env.world_to_env * normalize(q.xyz);
    var c = vec3<f32>(0.0);
    switch mode.x {
        case 0u: { c = textureSampleLevel(env_specular, env_sampler, d, q.w).rgb * env.params.x; }
        case 1u: { c = sh_irradiance(d) * env.params.x; }
        default: { c = vec3<f32>(textureSampleLevel(brdf_lut, env_sampler, q.xy, 0.0).rg, 0.0); }
    }
    results[id.x] = vec4<f32>(c, 1.0);
}
