// Compute entry point over the same skinning functions the vertex shader uses, so a test can
// run exactly the GPU code on real data and read the results back. Concatenated after
// skinning.wgsl by render/skin_check.rs.

struct CheckParams {
    // x: vertex count, y: palette offset, z: SKIN_LBS, SKIN_DQS or SKIN_BLEND, w: the blend's
    // DQS share (f32 bits).
    info: vec4<u32>,
    // As Draw.morph and Draw.blend_map in mesh.wgsl.
    morph: vec4<u32>,
    blend_map: vec4<u32>,
}

struct CheckVertex {
    position: vec4<f32>,
    normal: vec4<f32>,
    joints0: vec4<u32>,
    joints1: vec4<u32>,
    weights0: vec4<f32>,
    weights1: vec4<f32>,
}

@group(0) @binding(0) var<uniform> params: CheckParams;
@group(0) @binding(1) var<storage, read> palette: array<mat4x4<f32>>;
@group(0) @binding(2) var<storage, read> joint_dqs: array<JointDq>;
@group(0) @binding(3) var<storage, read> vertices: array<CheckVertex>;
// Per vertex: position (xyz) then normal (xyz), each padded to vec4.
@group(0) @binding(4) var<storage, read_write> results: array<vec4<f32>>;
@group(0) @binding(5) var<storage, read> morph_deltas: array<vec4<f32>>;
@group(0) @binding(6) var<storage, read> morph_weights: array<f32>;

@compute @workgroup_size(64)
fn cs_skin(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if (i >= params.info.x) {
        return;
    }
    let v = vertices[i];
    let inf = Influences(v.joints0, v.joints1, v.weights0, v.weights1);
    // The tangent input is unused by the check (its results are positions and normals).
    let m = morph_vertex(params.morph, i, v.position.xyz, v.normal.xyz, vec3<f32>(1.0, 0.0, 0.0));
    let t = dqs_share(params.blend_map, i, bitcast<f32>(params.info.w));
    let s = skin_vertex_t(params.info.z, inf, m.position, m.normal, m.tangent, params.info.y, t);
    results[2u * i] = vec4<f32>(s.position, 1.0);
    results[2u * i + 1u] = vec4<f32>(s.normal, 0.0);
}
