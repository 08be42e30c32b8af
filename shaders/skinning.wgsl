// Skinning functions shared by the vertex shader (mesh.wgsl) and the compute check
// (skin_check.wgsl): both concatenate this file and call `skin_vertex`, so a test that runs
// the compute entry point runs exactly the GPU skinning code.
//
// The including file declares, before use:
//   palette:       array<mat4x4<f32>>  joint matrices (LBS), one range per skinned mesh node
//   joint_dqs:     array<JointDq>      the same joints as unit dual quaternions + scale (DQS)
//   morph_deltas:  array<vec4<f32>>    per-vertex data of primitives: morph targets (per
//                                      target, per vertex, Δposition then Δnormal, xyz) and
//                                      DQS blend maps (four vertices' shares to an entry)
//   morph_weights: array<f32>          the morph weights of every draw
// The CPU reference with the same math is src/skin/ (lbs, dqs).

const SKIN_LBS: u32 = 0u;
const SKIN_DQS: u32 = 1u;
// LBS and DQS results mixed by a factor t (weight-blended skinning).
const SKIN_BLEND: u32 = 2u;
// SKIN_MODE values beyond the modes: the draw's mode read at run time, or no skinning.
const SKIN_ANY: u32 = 3u;
const SKIN_NONE: u32 = 4u;

// The skinning a pipeline is built for (a pipeline-overridable constant, render/variant.rs):
// one of the modes, SKIN_NONE, or SKIN_ANY to follow the `mode` argument. Software rasterizers
// such as lavapipe run both sides of a branch under a lane mask even when no lane takes one,
// so a pipeline that can reach only one mode leaves the others' code out instead of paying for
// all three on every vertex.
override SKIN_MODE: u32 = 3u;

// Some vertex of the mesh has a second set of four influences (JOINTS_1/WEIGHTS_1). False:
// the skinning reads the first four only (most files), instead of testing the second set on
// every vertex — a test lavapipe evaluates without skipping.
override EIGHT_INFLUENCES: bool = true;

// The mode a vertex is skinned in: the pipeline's when it has one, else the draw's.
fn pipeline_mode(mode: u32) -> u32 {
    return select(mode, SKIN_MODE, SKIN_MODE != SKIN_ANY);
}

struct Influences {
    joints0: vec4<u32>,
    joints1: vec4<u32>,
    weights0: vec4<f32>,
    weights1: vec4<f32>,
}

// One joint for DQS: the rigid part as a unit dual quaternion (real, dual; xyzw), and the
// scale/shear part S (columns; w unused) that Kavan et al. apply before the rigid blend.
struct JointDq {
    real: vec4<f32>,
    dual: vec4<f32>,
    scale: array<vec4<f32>, 3>,
}

struct Skinned {
    position: vec3<f32>,
    normal: vec3<f32>,
    // sign(det) of the skin's linear part: -1 where a mirrored joint turns the winding.
    handed: f32,
    // The tangent through the skin's linear part (not the cofactor: tangents lie in the
    // surface and move with it), unit. The bitangent's sign needs `handed` as well.
    tangent: vec3<f32>,
}

fn influence_joint(inf: Influences, k: u32) -> u32 {
    if (k < 4u) {
        return inf.joints0[k];
    }
    return inf.joints1[k - 4u];
}

fn influence_weight(inf: Influences, k: u32) -> f32 {
    if (k < 4u) {
        return inf.weights0[k];
    }
    return inf.weights1[k - 4u];
}

// Σ wᵢ Mᵢ over up to 8 influences, in influence order. Weights were renormalized on import;
// a vertex whose weights are all zero follows its node rigidly (identity). The second set is
// skipped when it is empty (most files: 4 influences at most), which a software rasterizer's
// SIMD batches can branch over.
fn lbs_matrix(inf: Influences, offset: u32) -> mat4x4<f32> {
    var m = mat4x4<f32>(vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0), vec4<f32>(0.0));
    var total = 0.0;
    for (var k = 0u; k < 4u; k = k + 1u) {
        let w = inf.weights0[k];
        if (w > 0.0) {
            m = m + palette[offset + inf.joints0[k]] * w;
            total = total + w;
        }
    }
    if (EIGHT_INFLUENCES && any(inf.weights1 > vec4<f32>(0.0))) {
        for (var k = 0u; k < 4u; k = k + 1u) {
            let w = inf.weights1[k];
            if (w > 0.0) {
                m = m + palette[offset + inf.joints1[k]] * w;
                total = total + w;
            }
        }
    }
    if (total <= 0.0) {
        return mat4x4<f32>(vec4<f32>(1.0, 0.0, 0.0, 0.0), vec4<f32>(0.0, 1.0, 0.0, 0.0),
                           vec4<f32>(0.0, 0.0, 1.0, 0.0), vec4<f32>(0.0, 0.0, 0.0, 1.0));
    }
    return m;
}

// The normal transform of the 3×3 map with columns a, b, c: the cofactor matrix times
// sign(det), i.e. the inverse-transpose up to the positive factor |det|. The plain cofactor
// is det·inverse-transpose, which points normals inwards through a mirror (det < 0); with the
// sign they stay outside, on the side glTF's front-face rule for mirrored nodes (clockwise
// is front) makes the front, as in the CPU reference (skin::normal_matrix). Cheap, and
// defined for singular maps. The caller renormalizes.
fn normal3(a: vec3<f32>, b: vec3<f32>, c: vec3<f32>) -> mat3x3<f32> {
    let cof = mat3x3<f32>(cross(b, c), cross(c, a), cross(a, b));
    return cof * handedness3(a, cof[0]);
}

// sign(det) of the map with first column a and first cofactor column b × c, as ±1.
fn handedness3(a: vec3<f32>, cof0: vec3<f32>) -> f32 {
    return select(1.0, -1.0, dot(a, cof0) < 0.0);
}

fn normal_matrix(m: mat4x4<f32>) -> mat3x3<f32> {
    return normal3(m[0].xyz, m[1].xyz, m[2].xyz);
}

// sign(det) of the upper 3×3 of m.
fn handedness(m: mat4x4<f32>) -> f32 {
    return handedness3(m[0].xyz, cross(m[1].xyz, m[2].xyz));
}

fn safe_normalize(v: vec3<f32>, fallback: vec3<f32>) -> vec3<f32> {
    let l = length(v);
    if (l > 0.0) {
        return v / l;
    }
    return fallback;
}

fn skin_lbs(inf: Influences, p: vec3<f32>, n: vec3<f32>, tg: vec3<f32>, offset: u32) -> Skinned {
    let m = lbs_matrix(inf, offset);
    let linear = mat3x3<f32>(m[0].xyz, m[1].xyz, m[2].xyz);
    return Skinned((m * vec4<f32>(p, 1.0)).xyz, safe_normalize(normal_matrix(m) * n, n), handedness(m), safe_normalize(linear * tg, tg));
}

// Rotation of v by the unit quaternion q.
fn quat_rotate(q: vec4<f32>, v: vec3<f32>) -> vec3<f32> {
    return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v);
}

// Dual quaternion linear blending (Kavan, Collins, Žára, O'Sullivan, ACM TOG 2008):
// blend the scale parts linearly and apply them first, blend the dual quaternions with the
// antipodality fix (flip an influence whose real part points away from the pivot's),
// normalize by the real part's length, then transform. The pivot is the heaviest influence
// (the first of equal weights): glTF does not order weights, and a light pivot between two
// heavy joints in different hemispheres would split them. Same rule as src/skin/dqs.rs.
fn skin_dqs(inf: Influences, p: vec3<f32>, n: vec3<f32>, tg: vec3<f32>, offset: u32) -> Skinned {
    // Influences 4..8 only when the vertex has any (as in lbs_matrix).
    let count = select(4u, 8u, EIGHT_INFLUENCES && any(inf.weights1 > vec4<f32>(0.0)));
    var pivot = 8u;
    var heaviest = 0.0;
    for (var k = 0u; k < count; k = k + 1u) {
        let w = influence_weight(inf, k);
        if (w > heaviest) {
            pivot = k;
            heaviest = w;
        }
    }
    if (pivot == 8u) {
        return Skinned(p, n, 1.0, tg);
    }
    let rp = joint_dqs[offset + influence_joint(inf, pivot)].real;
    var s0 = vec3<f32>(0.0);
    var s1 = vec3<f32>(0.0);
    var s2 = vec3<f32>(0.0);
    var real = vec4<f32>(0.0);
    var dual = vec4<f32>(0.0);
    for (var k = 0u; k < count; k = k + 1u) {
        let w = influence_weight(inf, k);
        if (w > 0.0) {
            let j = joint_dqs[offset + influence_joint(inf, k)];
            s0 = s0 + j.scale[0].xyz * w;
            s1 = s1 + j.scale[1].xyz * w;
            s2 = s2 + j.scale[2].xyz * w;
            var sw = w;
            if (dot(rp, j.real) < 0.0) {
                sw = -w;
            }
            real = real + j.real * sw;
            dual = dual + j.dual * sw;
        }
    }
    let ps = s0 * p.x + s1 * p.y + s2 * p.z;
    let ns = normal3(s0, s1, s2) * n;
    let ts = s0 * tg.x + s1 * tg.y + s2 * tg.z;
    let len = length(real);
    let r = real / len;
    let d = dual / len;
    let moved = quat_rotate(r, ps) + 2.0 * (r.w * d.xyz - d.w * r.xyz + cross(r.xyz, d.xyz));
    // R is a rotation, so the handedness is the blended S's.
    return Skinned(moved, safe_normalize(quat_rotate(r, ns), n), handedness3(s0, cross(s1, s2)), safe_normalize(quat_rotate(r, ts), tg));
}

fn skin_vertex(mode: u32, inf: Influences, p: vec3<f32>, n: vec3<f32>, tg: vec3<f32>, offset: u32) -> Skinned {
    if (mode == SKIN_DQS) {
        return skin_dqs(inf, p, n, tg, offset);
    }
    return skin_lbs(inf, p, n, tg, offset);
}

// Morph targets (glTF 2.0 §3.7.2.2), applied before skinning: p + Σ wₜ·Δpₜ and n + Σ wₜ·Δnₜ,
// the normal renormalized, as the CPU reference (skin::morphed) does. `info`: x = the
// primitive's first entry in morph_deltas, y = its vertex count, z = its target count (0: no
// morphing), w = the draw's first weight in morph_weights.
struct Morphed {
    position: vec3<f32>,
    normal: vec3<f32>,
    // The tangent plus Σ wₜ·Δtₜ (TANGENT deltas, zero when the file has none), renormalized.
    tangent: vec3<f32>,
}

// Per target and vertex three vec4 entries: Δposition, Δnormal, Δtangent.
fn morph_vertex(info: vec4<u32>, vertex: u32, p: vec3<f32>, n: vec3<f32>, tg: vec3<f32>) -> Morphed {
    var mp = p;
    var mn = n;
    var mt = tg;
    var moved = false;
    for (var t = 0u; t < info.z; t = t + 1u) {
        let w = morph_weights[info.w + t];
        if (w != 0.0) {
            let at = info.x + 3u * (t * info.y + vertex);
            mp = mp + w * morph_deltas[at].xyz;
            mn = mn + w * morph_deltas[at + 1u].xyz;
            mt = mt + w * morph_deltas[at + 2u].xyz;
            moved = true;
        }
    }
    if (moved && dot(mn, mn) > 0.0) {
        mn = normalize(mn);
    } else {
        mn = n;
    }
    mt = safe_normalize(mt, tg);
    return Morphed(mp, mn, mt);
}

// Weight-blended skinning: the LBS and DQS results mixed, t = 0 exactly LBS and t = 1 exactly
// DQS (neither is computed then), the normal renormalized. The CPU reference is skin::blend.
fn skin_blend(inf: Influences, p: vec3<f32>, n: vec3<f32>, tg: vec3<f32>, offset: u32, t: f32) -> Skinned {
    if (t <= 0.0) {
        return skin_lbs(inf, p, n, tg, offset);
    }
    if (t >= 1.0) {
        return skin_dqs(inf, p, n, tg, offset);
    }
    let a = skin_lbs(inf, p, n, tg, offset);
    let b = skin_dqs(inf, p, n, tg, offset);
    let normal = safe_normalize(mix(a.normal, b.normal, t), a.normal);
    return Skinned(mix(a.position, b.position, t), normal, a.handed, safe_normalize(mix(a.tangent, b.tangent, t), a.tangent));
}

// The DQS share of `vertex` for SKIN_BLEND: from the primitive's per-vertex blend map
// (_DQS_BLEND, four shares to an entry of morph_deltas from map.y) when map.x == 1, else the
// draw's `t`. The CPU reference is skin::blend_per_vertex.
fn dqs_share(map: vec4<u32>, vertex: u32, t: f32) -> f32 {
    if (map.x == 1u) {
        return morph_deltas[map.y + vertex / 4u][vertex % 4u];
    }
    return t;
}

// skin_vertex with the blend mode: `t` is the DQS share when mode is SKIN_BLEND.
fn skin_vertex_t(mode_in: u32, inf: Influences, p: vec3<f32>, n: vec3<f32>, tg: vec3<f32>, offset: u32, t: f32) -> Skinned {
    let mode = pipeline_mode(mode_in);
    if (mode == SKIN_BLEND) {
        return skin_blend(inf, p, n, tg, offset, t);
    }
    return skin_vertex(mode, inf, p, n, tg, offset);
}

