// Scalar fields for the GPU marching cubes (render/mc_gpu.rs): the same fields as
// src/mc/field.rs, one invocation per grid point, written as density at index x + n·(y + n·z).

const KIND_GAUSS: u32 = 0u;
const KIND_WYVILL: u32 = 1u;
const KIND_THREE_KERNEL: u32 = 2u;
// three.js's benchmark field (three::ThreeField): raw sums, no padding, stored as is.
const KIND_THREE_SCENE: u32 = 3u;

const CSG_NONE: u32 = 0u;
const CSG_UNION: u32 = 1u;
const CSG_INTERSECT: u32 = 2u;
const CSG_SUBTRACT: u32 = 3u;

const PRIM_SPHERE: u32 = 0u;
const PRIM_TORUS: u32 = 1u;
const PRIM_PLANE: u32 = 2u;
const PRIM_BOX: u32 = 3u;

const THREE_SUBTRACT: f32 = 12.0;

struct FieldDesc {
    n: u32,
    kind: u32,
    blobs: u32,
    threshold: f32,
    origin: vec3<f32>,
    step: f32,
    csg: u32,
    prim: u32,
    // three.js scene: the ball strength, `size` (= res) and how many floor rows addPlaneY touches.
    three_strength: f32,
    three_size: f32,
    // Sphere: centre, radius. Torus: centre, major. Plane: normal, offset. Box: centre.
    prim_a: vec4<f32>,
    // Torus: minor in x. Box: half extents.
    prim_b: vec4<f32>,
    plane_rows: u32,
}

// Metaballs: centre (mesh space), h and size. three.js: position in the unit cube and the
// ball's half-open voxel box lo..hi.
struct Blob {
    center: vec3<f32>,
    strength: f32,
    size: f32,
    lo: vec4<u32>,
    hi: vec4<u32>,
}

@group(0) @binding(0) var<uniform> desc: FieldDesc;
@group(0) @binding(1) var<storage, read> blobs: array<Blob>;
@group(0) @binding(2) var<storage, read_write> field: array<f32>;

fn wyvill(a2: f32) -> f32 {
    if (a2 >= 1.0) {
        return 0.0;
    }
    let a4 = a2 * a2;
    return 1.0 - (4.0 / 9.0) * a4 * a2 + (17.0 / 9.0) * a4 - (22.0 / 9.0) * a2;
}

// Σ kernel over the blobs, in the CPU's operation order (Gauss as the product of its three
// separable factors, as sample_closed builds it). The CPU also drops Gauss terms below
// 1e-7·τ; summing them here moves the density by far less than the tests' tolerance.
fn blob_sum(p: vec3<f32>) -> f32 {
    var sum = 0.0;
    for (var i = 0u; i < desc.blobs; i++) {
        let b = blobs[i];
        let d = p - b.center;
        switch desc.kind {
            case KIND_GAUSS: {
                let e = exp(-b.size * d * d);
                sum += b.strength * e.z * e.y * e.x;
            }
            case KIND_WYVILL: {
                let r2 = d.x * d.x + (d.y * d.y + d.z * d.z);
                sum += b.strength * wyvill(r2 / (b.size * b.size));
            }
            default: {
                let r2 = d.x * d.x + (d.y * d.y + d.z * d.z);
                sum += max(b.size / (1e-6 + 0.25 * r2) - THREE_SUBTRACT, 0.0);
            }
        }
    }
    return sum;
}

fn primitive_value(p: vec3<f32>) -> f32 {
    let a = desc.prim_a;
    let b = desc.prim_b;
    switch desc.prim {
        case PRIM_SPHERE: {
            return length(p - a.xyz) - a.w;
        }
        case PRIM_TORUS: {
            let q = p - a.xyz;
            let ring = sqrt(q.x * q.x + q.z * q.z) - a.w;
            return sqrt(ring * ring + q.y * q.y) - b.x;
        }
        case PRIM_PLANE: {
            return dot(a.xyz, p) - a.w;
        }
        default: {
            let q = abs(p - a.xyz) - b.xyz;
            return length(max(q, vec3<f32>(0.0))) + min(max(q.x, max(q.y, q.z)), 0.0);
        }
    }
}

// MetaballField::value with CsgOp::apply.
fn implicit_value(p: vec3<f32>) -> f32 {
    let f = desc.threshold - blob_sum(p);
    switch desc.csg {
        case CSG_UNION: {
            return min(f, primitive_value(p));
        }
        case CSG_INTERSECT: {
            return max(f, primitive_value(p));
        }
        case CSG_SUBTRACT: {
            return max(f, -primitive_value(p));
        }
        default: {
            return f;
        }
    }
}

// sample_closed: density −f, with the outermost layer forced outside so the surface closes.
fn closed_density(g: vec3<u32>) -> f32 {
    let p = desc.origin + desc.step * vec3<f32>(g);
    let d = -implicit_value(p);
    let last = desc.n - 1u;
    if (any(g == vec3<u32>(0u)) || any(g == vec3<u32>(last))) {
        return min(d, -1e-6);
    }
    return d;
}

// ThreeField::field, dense: every ball whose box holds the voxel, in order, then the floor.
fn three_density(g: vec3<u32>) -> f32 {
    let size = desc.three_size;
    let u = vec3<f32>(g) / size;
    var v = 0.0;
    for (var i = 0u; i < desc.blobs; i++) {
        let b = blobs[i];
        if (all(g >= b.lo.xyz) && all(g < b.hi.xyz)) {
            let f = u - b.center;
            let val = desc.three_strength / (1e-6 + f.x * f.x + f.y * f.y + f.z * f.z) - THREE_SUBTRACT;
            if (val > 0.0) {
                v += val;
            }
        }
    }
    if (g.y < desc.plane_rows) {
        let val = 2.0 / (0.0001 + u.y * u.y) - 12.0;
        if (val > 0.0) {
            v += val;
        }
    }
    return v;
}

@compute @workgroup_size(8, 8, 4)
fn cs_field(@builtin(global_invocation_id) g: vec3<u32>) {
    let n = desc.n;
    if (any(g >= vec3<u32>(n))) {
        return;
    }
    let i = g.x + n * (g.y + n * g.z);
    if (desc.kind == KIND_THREE_SCENE) {
        field[i] = three_density(g);
    } else {
        field[i] = closed_density(g);
    }
}
