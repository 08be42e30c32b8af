// The key light's shadow map: the same skinned items as the picture, depth only, seen from
// the light. Concatenated after skinning.wgsl by render/shadow.rs, so the shadow is morphed
// and skinned (LBS, DQS, blend) by the very functions the picture's vertex stage runs, with
// the same frame buffers (group 0) and per-draw records (group 1) as shaders/mesh.wgsl.

// The prefix of mesh.wgsl's Draw that the vertex stage reads (the record is larger).
struct Draw {
    model: mat4x4<f32>,
    base_color: vec4<f32>,
    flags: vec4<u32>,
    view: vec4<u32>,
    instance: vec4<u32>,
    morph: vec4<u32>,
    blend_map: vec4<u32>,
    cache: vec4<u32>,
}

struct ShadowLight {
    // World → the light's clip space (orthographic for a directional light; wgpu depth 0..1).
    view_proj: mat4x4<f32>,
}

@group(0) @binding(1) var<storage, read> palette: array<mat4x4<f32>>;
@group(0) @binding(2) var<storage, read> joint_dqs: array<JointDq>;
@group(0) @binding(3) var<storage, read> instance_models: array<mat4x4<f32>>;
@group(0) @binding(4) var<storage, read> morph_deltas: array<vec4<f32>>;
@group(0) @binding(5) var<storage, read> morph_weights: array<f32>;
@group(1) @binding(0) var<uniform> draw: Draw;
@group(2) @binding(0) var<uniform> light: ShadowLight;

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(3) joints0: vec4<u32>,
    @location(4) joints1: vec4<u32>,
    @location(5) weights0: vec4<f32>,
    @location(6) weights1: vec4<f32>,
    @location(7) tangent: vec4<f32>,
}

// mesh.wgsl's vs_main up to the skinned vertex: palette offset, morph (a ghost's own
// weights never reach here: ghosts cast no shadow), then skin.
fn caster_vertex(v: VertexIn, instance: u32, vertex: u32) -> Skinned {
    let inf = Influences(v.joints0, v.joints1, v.weights0, v.weights1);
    let offset = draw.flags.x + instance * draw.instance.z;
    return morph_and_skin(draw.morph, inf, vertex, v.position, v.normal, v.tangent.xyz, offset);
}

// Where the light sees a skinned position of this instance.
fn caster_clip(p: vec3<f32>, instance: u32) -> vec4<f32> {
    return light.view_proj * (instance_models[draw.instance.y + instance] * vec4<f32>(p, 1.0));
}

// Normals and tangents go through too (the functions' shape); nothing reads them here, so
// the compiler drops their arithmetic.
@vertex
fn vs_shadow(v: VertexIn, @builtin(instance_index) instance: u32, @builtin(vertex_index) vertex: u32) -> @builtin(position) vec4<f32> {
    return caster_clip(caster_vertex(v, instance, vertex).position, instance);
}
