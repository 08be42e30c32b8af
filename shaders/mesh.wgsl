// Lit, textured, skinned triangles. Concatenated after skinning.wgsl's declarations by
// render/mesh.rs (the palette binding is declared here, first).

struct Camera {
    view_proj: mat4x4<f32>,
    eye: vec4<f32>,
    // xyz: direction towards the key light (world space).
    light_dir: vec4<f32>,
}

struct Draw {
    model: mat4x4<f32>,
    base_color: vec4<f32>,
    // x: palette offset, y: 1 when skinned, z: 1 when textured.
    flags: vec4<u32>,
}

@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<storage, read> palette: array<mat4x4<f32>>;
@group(1) @binding(0) var<uniform> draw: Draw;
@group(2) @binding(0) var base_texture: texture_2d<f32>;
@group(2) @binding(1) var base_sampler: sampler;

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
    @location(3) joints0: vec4<u32>,
    @location(4) joints1: vec4<u32>,
    @location(5) weights0: vec4<f32>,
    @location(6) weights1: vec4<f32>,
}

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world_pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
}

@vertex
fn vs_main(v: VertexIn) -> VertexOut {
    var skin = mat4x4<f32>(vec4<f32>(1.0, 0.0, 0.0, 0.0), vec4<f32>(0.0, 1.0, 0.0, 0.0),
                           vec4<f32>(0.0, 0.0, 1.0, 0.0), vec4<f32>(0.0, 0.0, 0.0, 1.0));
    if (draw.flags.y == 1u) {
        skin = lbs_matrix(Influences(v.joints0, v.joints1, v.weights0, v.weights1), draw.flags.x);
    }
    let m = draw.model * skin;
    let world = m * vec4<f32>(v.position, 1.0);
    var out: VertexOut;
    out.clip = camera.view_proj * world;
    out.world_pos = world.xyz;
    out.normal = normal_matrix(m) * v.normal;
    out.uv = v.uv;
    return out;
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    var base = draw.base_color;
    if (draw.flags.z == 1u) {
        base = base * textureSample(base_texture, base_sampler, in.uv);
    }
    var n = normalize(in.normal);
    if (!front) {
        n = -n;
    }
    let l = normalize(camera.light_dir.xyz);
    let v = normalize(camera.eye.xyz - in.world_pos);
    let h = normalize(l + v);
    let diffuse = max(dot(n, l), 0.0);
    let spec = pow(max(dot(n, h), 0.0), 48.0) * 0.15;
    // Sky/ground hemisphere ambient keeps the unlit side readable.
    let ambient = mix(vec3<f32>(0.16, 0.15, 0.14), vec3<f32>(0.32, 0.34, 0.38), n.y * 0.5 + 0.5);
    let rgb = base.rgb * (ambient + vec3<f32>(0.85) * diffuse) + vec3<f32>(spec);
    return vec4<f32>(rgb, 1.0);
}
