// Lit, textured, skinned triangles, concatenated after skinning.wgsl by render/mesh.rs.

struct Camera {
    view_proj: mat4x4<f32>,
    eye: vec4<f32>,
    // xyz: direction towards the key light (world space).
    light_dir: vec4<f32>,
}

struct Draw {
    model: mat4x4<f32>,
    base_color: vec4<f32>,
    // x: palette offset, y: 1 when skinned, z: 1 when textured, w: SKIN_LBS or SKIN_DQS.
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
}

@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<storage, read> palette: array<mat4x4<f32>>;
@group(0) @binding(2) var<storage, read> joint_dqs: array<JointDq>;
@group(0) @binding(3) var<storage, read> instance_models: array<mat4x4<f32>>;
@group(0) @binding(4) var<storage, read> morph_deltas: array<vec4<f32>>;
@group(0) @binding(5) var<storage, read> morph_weights: array<f32>;
@group(0) @binding(6) var<storage, read> instance_tints: array<vec4<f32>>;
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
    // Weight of the selected joint (weight view only).
    @location(3) weight: f32,
    // sign(det) of model · skin: -1 where the triangle is mirrored, so its front is clockwise.
    @location(4) handed: f32,
    // The base colour: the draw's, or an instanced ghost's own tint.
    @location(5) @interpolate(flat) tint: vec4<f32>,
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
    let m = morph_vertex(info, vertex, v.position, v.normal);
    var s = Skinned(m.position, m.normal, 1.0);
    if (draw.flags.y == 1u) {
        let t = dqs_share(draw.blend_map, vertex, bitcast<f32>(draw.view.w));
        s = skin_vertex_t(draw.flags.w, inf, m.position, m.normal, offset, t);
    }
    let world = model * vec4<f32>(s.position, 1.0);
    var out: VertexOut;
    out.clip = camera.view_proj * world;
    out.world_pos = world.xyz;
    out.normal = normal_matrix(model) * s.normal;
    out.handed = s.handed * handedness(model);
    out.uv = v.uv;
    out.tint = tint;
    var w = 0.0;
    if (draw.view.x == 1u && draw.flags.y == 1u) {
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

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    var base = in.tint;
    if (draw.flags.z == 1u) {
        base = base * textureSample(base_texture, base_sampler, in.uv);
    }
    if (draw.view.x == 1u) {
        base = vec4<f32>(weight_ramp(in.weight), 1.0);
    }
    // Normals point to the outside (skinning.wgsl, normal3). glTF's front-face rule: a
    // mirrored triangle's outside is its clockwise side, which the rasterizer calls the back.
    var n = normalize(in.normal);
    if (front != (in.handed > 0.0)) {
        n = -n;
    }
    let v = normalize(camera.eye.xyz - in.world_pos);
    if (draw.view.z == 1u) {
        // Flat: the face's own normal, turned to the viewer. (A uniform branch, so the
        // derivatives are allowed here, and only flat items pay for them.)
        n = normalize(cross(dpdx(in.world_pos), dpdy(in.world_pos)));
        if (dot(n, v) < 0.0) {
            n = -n;
        }
    }
    let l = normalize(camera.light_dir.xyz);
    let h = normalize(l + v);
    let diffuse = max(dot(n, l), 0.0);
    let spec = pow(max(dot(n, h), 0.0), 48.0) * 0.15;
    // Sky/ground hemisphere ambient keeps the unlit side readable.
    let ambient = mix(vec3<f32>(0.16, 0.15, 0.14), vec3<f32>(0.32, 0.34, 0.38), n.y * 0.5 + 0.5);
    let rgb = base.rgb * (ambient + vec3<f32>(0.85) * diffuse) + vec3<f32>(spec);
    // Opaque items write alpha 1 whatever their colour's alpha; translucent ones keep it.
    return vec4<f32>(rgb, select(1.0, base.a, draw.instance.w == 1u));
}

// A translucent item's depth step writes no colour: the cheapest fragment that fits the pass.
@fragment
fn fs_depth() -> @location(0) vec4<f32> {
    return vec4<f32>(0.0);
}
