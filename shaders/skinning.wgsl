// Skinning functions shared by the vertex shader (mesh.wgsl) and the compute check.
// The including file declares `palette: array<mat4x4<f32>>` (joint matrices, one range per
// skinned mesh node) before these functions.

struct Influences {
    joints0: vec4<u32>,
    joints1: vec4<u32>,
    weights0: vec4<f32>,
    weights1: vec4<f32>,
}

// Σ wᵢ Mᵢ over up to 8 influences. Weights were renormalized on import; a vertex whose
// weights are all zero follows its node rigidly (identity).
fn lbs_matrix(inf: Influences, offset: u32) -> mat4x4<f32> {
    var m = mat4x4<f32>(vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0));
    var total = 0.0;
    for (var k = 0u; k < 4u; k = k + 1u) {
        let w0 = inf.weights0[k];
        if (w0 > 0.0) {
            m = m + palette[offset + inf.joints0[k]] * w0;
            total = total + w0;
        }
        let w1 = inf.weights1[k];
        if (w1 > 0.0) {
            m = m + palette[offset + inf.joints1[k]] * w1;
            total = total + w1;
        }
    }
    if (total <= 0.0) {
        return mat4x4<f32>(vec4<f32>(1.0, 0.0, 0.0, 0.0), vec4<f32>(0.0, 1.0, 0.0, 0.0),
                           vec4<f32>(0.0, 0.0, 1.0, 0.0), vec4<f32>(0.0, 0.0, 0.0, 1.0));
    }
    return m;
}

// Inverse-transpose of the upper 3×3 up to a scale factor (the cofactor matrix): exact for
// normals through any invertible blend, and cheap. The caller renormalizes.
fn normal_matrix(m: mat4x4<f32>) -> mat3x3<f32> {
    let a = m[0].xyz;
    let b = m[1].xyz;
    let c = m[2].xyz;
    return mat3x3<f32>(cross(b, c), cross(c, a), cross(a, b));
}
