// Onion-skin ghosts skinned once per frame: a compute pass over the same skinning functions
// the vertex shader calls (concatenated after skinning.wgsl by render/ghost_skin.rs). Each job
// is one ghost item (a primitive, every ghost as one instance) in one view's skinning mode; it
// writes every ghost's morphed and skinned vertices, which the ghosts' depth step and colour
// step both read (vs_ghost in ghost_vertex.wgsl) instead of skinning each vertex twice.

struct GhostJob {
    // x: vertex count, y: instance 0's palette offset, z: SKIN_LBS, SKIN_DQS or SKIN_BLEND,
    // w: the blend's DQS share (f32 bits). As Draw.flags / Draw.view in mesh.wgsl.
    info: vec4<u32>,
    // As Draw.morph (w: instance 0's first weight; instance i's is i · targets later).
    morph: vec4<u32>,
    // As Draw.blend_map (x, y only).
    blend_map: vec4<u32>,
    // x: the primitive's first vertex in `sources`, y: instance count, z: palette stride
    // (joints per instance), w: the first vertex this job writes in `skinned`.
    job: vec4<u32>,
    // x: 1 when skinned (else morphed only, as vs_main).
    extra: vec4<u32>,
}

struct SourceVertex {
    position: vec4<f32>,
    normal: vec4<f32>,
    joints0: vec4<u32>,
    joints1: vec4<u32>,
    weights0: vec4<f32>,
    weights1: vec4<f32>,
}

@group(0) @binding(0) var<uniform> params: GhostJob;
@group(0) @binding(1) var<storage, read> palette: array<mat4x4<f32>>;
@group(0) @binding(2) var<storage, read> joint_dqs: array<JointDq>;
@group(0) @binding(3) var<storage, read> sources: array<SourceVertex>;
// Per vertex: the skinned position (xyz) and handedness (w), then the normal (xyz).
@group(0) @binding(4) var<storage, read_write> skinned: array<vec4<f32>>;
@group(0) @binding(5) var<storage, read> morph_deltas: array<vec4<f32>>;
@group(0) @binding(6) var<storage, read> morph_weights: array<f32>;

@compute @workgroup_size(64)
fn cs_ghost_skin(@builtin(global_invocation_id) id: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {
    let i = id.x + id.y * groups.x * 64u;
    let count = params.info.x;
    if (count == 0u || i >= count * params.job.y) {
        return;
    }
    let instance = i / count;
    let vertex = i % count;
    let v = sources[params.job.x + vertex];
    var info = params.morph;
    info.w = info.w + instance * info.z;
    // Ghosts are shaded without normal maps, so their tangent is zero.
    let m = morph_vertex(info, vertex, v.position.xyz, v.normal.xyz, vec3<f32>(0.0));
    var s = Skinned(m.position, m.normal, 1.0, vec3<f32>(0.0));
    if (SKIN_MODE != SKIN_NONE && params.extra.x == 1u) {
        let inf = Influences(v.joints0, v.joints1, v.weights0, v.weights1);
        let t = dqs_share(params.blend_map, vertex, bitcast<f32>(params.info.w));
        s = skin_vertex_t(params.info.z, inf, m.position, m.normal, m.tangent, params.info.y + instance * params.job.z, t);
    }
    let at = 2u * (params.job.w + i);
    skinned[at] = vec4<f32>(s.position, s.handed);
    skinned[at + 1u] = vec4<f32>(s.normal, 0.0);
}
