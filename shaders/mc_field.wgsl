// Scalar fields for the GPU marching cubes (render/mc_gpu.rs): the same fields as
// src/mc/field.rs, written as density at index x + n·(y + n·z). Each invocation fills a
// column of COLUMN points along z, so a blob's x and y terms are loaded and computed once
// per column rather than once per point.

const COLUMN: u32 = 8u;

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

// Σ kernel over the blobs at the column's points (x, y, z0 + k), in the CPU's operation
// order (Gauss as the product of its three separable factors, as sample_closed builds it).
// The CPU also drops Gauss terms below 1e-7·τ; summing them here moves the density by far
// less than the tests' tolerance.
fn blob_sums(x: u32, y: u32, z0: u32) -> array<f32, COLUMN> {
    var sums: array<f32, COLUMN>;
    let px = desc.origin.x + desc.step * f32(x);
    let py = desc.origin.y + desc.step * f32(y);
    for (var i = 0u; i < desc.blobs; i++) {
        let b = blobs[i];
        let dx = px - b.center.x;
        let dy = py - b.center.y;
        let ex = exp(-b.size * dx * dx);
        let ey = exp(-b.size * dy * dy);
        for (var k = 0u; k < COLUMN; k++) {
            let dz = desc.origin.z + desc.step * f32(z0 + k) - b.center.z;
            let r2 = dx * dx + (dy * dy + dz * dz);
            switch desc.kind {
                case KIND_GAUSS: {
                    sums[k] += b.strength * exp(-b.size * dz * dz) * ey * ex;
                }
                case KIND_WYVILL: {
                    sums[k] += b.strength * wyvill(r2 / (b.size * b.size));
                }
                default: {
                    sums[k] += max(b.size / (1e-6 + 0.25 * r2) - THREE_SUBTRACT, 0.0);
                }
            }
        }
    }
    return sums;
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

// MetaballField::value at `p` from the blobs' sum there, with CsgOp::apply.
fn implicit_value(p: vec3<f32>, sum: f32) -> f32 {
    let f = desc.threshold - sum;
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
fn closed_density(g: vec3<u32>, sum: f32) -> f32 {
    let d = -implicit_value(desc.origin + desc.step * vec3<f32>(g), sum);
    if (any(g == vec3<u32>(0u)) || any(g == vec3<u32>(desc.n - 1u))) {
        return min(d, -1e-6);
    }
    return d;
}

// ThreeField::field, dense: every ball whose box holds the point, in order, then the floor.
fn three_column(x: u32, y: u32, z0: u32) -> array<f32, COLUMN> {
    var sums: array<f32, COLUMN>;
    let size = desc.three_size;
    let u = vec2<f32>(f32(x), f32(y)) / size;
    for (var i = 0u; i < desc.blobs; i++) {
        let b = blobs[i];
        if (x < b.lo.x || x >= b.hi.x || y < b.lo.y || y >= b.hi.y) {
            continue;
        }
        let fx = u.x - b.center.x;
        let fy = u.y - b.center.y;
        let axy = 1e-6 + fx * fx + fy * fy;
        for (var k = 0u; k < COLUMN; k++) {
            let z = z0 + k;
            let fz = f32(z) / size - b.center.z;
            let val = desc.three_strength / (axy + fz * fz) - THREE_SUBTRACT;
            if (z >= b.lo.z && z < b.hi.z && val > 0.0) {
                sums[k] += val;
            }
        }
    }
    if (y < desc.plane_rows) {
        let val = 2.0 / (0.0001 + u.y * u.y) - 12.0;
        if (val > 0.0) {
            for (var k = 0u; k < COLUMN; k++) {
                sums[k] += val;
            }
        }
    }
    return sums;
}

@compute @workgroup_size(16, 16, 1)
fn cs_field(@builtin(global_invocation_id) id: vec3<u32>) {
    let n = desc.n;
    if (id.x >= n || id.y >= n) {
        return;
    }
    let z0 = id.z * COLUMN;
    let three = desc.kind == KIND_THREE_SCENE;
    var sums: array<f32, COLUMN>;
    if (three) {
        sums = three_column(id.x, id.y, z0);
    } else {
        sums = blob_sums(id.x, id.y, z0);
    }
    for (var k = 0u; k < COLUMN && z0 + k < n; k++) {
        let g = vec3<u32>(id.x, id.y, z0 + k);
        let i = g.x + n * (g.y + n * g.z);
        if (three) {
            field[i] = sums[k];
        } else {
            field[i] = closed_density(g, sums[k]);
        }
    }
}
