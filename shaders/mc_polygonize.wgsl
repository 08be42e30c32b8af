// Marching cubes over a density grid (render/mc_gpu.rs), the GPU form of src/mc/polygonize.rs.
//
// Every pass walks the region's points lo..=hi in linear order, 256 to a workgroup; a point
// owns its +x, +y, +z edges and the cell it is the lowest corner of. cs_classify writes each
// workgroup's (vertex, triangle) counts to `blocks`; cs_scan and cs_add turn those into
// exclusive offsets, level by level; cs_vertices and cs_triangles recount their workgroup,
// scan it in workgroup memory and write at block offset + local offset, so no per-point
// count array is ever stored. `vbase` keeps each point's first vertex (<< 3) and its crossed
// edge bits, which is how a cell finds the shared vertex of each of its edges.

const WG: u32 = 256u;

struct Params {
    n: u32,
    lo: u32,
    // Points per axis in the region (hi − lo + 1), and their count m³.
    m: u32,
    points: u32,
    origin: vec3<f32>,
    step: f32,
    iso: f32,
    vertex_capacity: u32,
    index_capacity: u32,
    // Where the scan leaves the grand totals in `blocks`.
    totals_at: u32,
}

// One level of the block scan: its start and length in `blocks`, and where its workgroups'
// sums go.
struct ScanLevel {
    offset: u32,
    count: u32,
    next: u32,
}

// Layout of `tables`: triangle count per case, then TRI_TABLE (16 per case, −1 ends),
// then each edge as its lower corner's offset bits (x | y << 1 | z << 2) | axis << 3, then
// each corner's offset bits.
const T_COUNTS: u32 = 0u;
const T_TRIS: u32 = 256u;
const T_EDGES: u32 = 4352u;
const T_CORNERS: u32 = 4364u;

// polygonize::T_EPS: keeps vertices off the grid points.
const T_EPS: f32 = 1e-4;

@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var<storage, read> field: array<f32>;
@group(0) @binding(2) var<storage, read> tables: array<i32>;
@group(0) @binding(3) var<storage, read_write> blocks: array<vec2<u32>>;
@group(0) @binding(4) var<storage, read_write> vbase: array<u32>;
// MeshVertex: position xyz, normal xyz, as six floats (a vec3 array would pad to 16 bytes).
@group(0) @binding(5) var<storage, read_write> vertices: array<f32>;
@group(0) @binding(6) var<storage, read_write> indices: array<u32>;
// DrawIndexedIndirectArgs.
@group(0) @binding(7) var<storage, read_write> indirect: array<u32, 5>;
@group(0) @binding(8) var<uniform> level: ScanLevel;

var<workgroup> scratch: array<vec2<u32>, WG>;

// The grid point of region point `i`.
fn point_of(i: u32) -> vec3<u32> {
    let m = params.m;
    return vec3<u32>(i % m, (i / m) % m, i / (m * m)) + vec3<u32>(params.lo);
}

fn grid_index(g: vec3<u32>) -> u32 {
    return g.x + params.n * (g.y + params.n * g.z);
}

fn value(g: vec3<u32>) -> f32 {
    return field[grid_index(g)];
}

fn axis_step(axis: u32) -> vec3<u32> {
    return vec3<u32>(u32(axis == 0u), u32(axis == 1u), u32(axis == 2u));
}

// Bit `axis` set when the point's edge along `axis` exists in the region and is crossed.
fn crossings(g: vec3<u32>) -> u32 {
    let hi = params.lo + params.m - 1u;
    let below = value(g) < params.iso;
    var mask = 0u;
    for (var axis = 0u; axis < 3u; axis++) {
        if (g[axis] < hi && (value(g + axis_step(axis)) < params.iso) != below) {
            mask |= 1u << axis;
        }
    }
    return mask;
}

// The case of the cell whose lowest corner is `g` (bit c: corner c below the iso value), or
// none (0) when `g` is on the region's upper faces.
fn cell_case(g: vec3<u32>) -> u32 {
    let hi = params.lo + params.m - 1u;
    if (any(g >= vec3<u32>(hi))) {
        return 0u;
    }
    var case_index = 0u;
    for (var c = 0u; c < 8u; c++) {
        let bits = u32(tables[T_CORNERS + c]);
        let corner = g + vec3<u32>(bits & 1u, (bits >> 1u) & 1u, (bits >> 2u) & 1u);
        if (value(corner) < params.iso) {
            case_index |= 1u << c;
        }
    }
    return case_index;
}

fn triangle_count(case_index: u32) -> u32 {
    return u32(tables[T_COUNTS + case_index]);
}

// Exclusive prefix of `v` over the workgroup (Hillis–Steele); the workgroup total is left in
// scratch[WG − 1]. Every invocation must call it.
fn workgroup_scan(li: u32, v: vec2<u32>) -> vec2<u32> {
    scratch[li] = v;
    workgroupBarrier();
    for (var d = 1u; d < WG; d <<= 1u) {
        var add = vec2<u32>(0u);
        if (li >= d) {
            add = scratch[li - d];
        }
        workgroupBarrier();
        scratch[li] += add;
        workgroupBarrier();
    }
    return scratch[li] - v;
}

// Dispatches wider than 65535 workgroups fold into y.
fn group_index(wid: vec3<u32>, groups: vec3<u32>) -> u32 {
    return wid.x + wid.y * groups.x;
}

@compute @workgroup_size(256)
fn cs_classify(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(num_workgroups) groups: vec3<u32>,
    @builtin(local_invocation_index) li: u32,
) {
    let wg = group_index(wid, groups);
    let i = wg * WG + li;
    var counts = vec2<u32>(0u);
    if (i < params.points) {
        let g = point_of(i);
        counts = vec2<u32>(countOneBits(crossings(g)), triangle_count(cell_case(g)));
    }
    workgroup_scan(li, counts);
    if (li == 0u && wg * WG < params.points) {
        blocks[wg] = scratch[WG - 1u];
    }
}

// Exclusive scan of one level in place; each workgroup's sum goes to the next level.
@compute @workgroup_size(256)
fn cs_scan(@builtin(workgroup_id) wid: vec3<u32>, @builtin(local_invocation_index) li: u32) {
    let i = wid.x * WG + li;
    var v = vec2<u32>(0u);
    if (i < level.count) {
        v = blocks[level.offset + i];
    }
    let prefix = workgroup_scan(li, v);
    if (i < level.count) {
        blocks[level.offset + i] = prefix;
    }
    if (li == 0u) {
        blocks[level.next + wid.x] = scratch[WG - 1u];
    }
}

// Adds each workgroup's scanned sum (next level) back onto its level.
@compute @workgroup_size(256)
fn cs_add(@builtin(global_invocation_id) id: vec3<u32>) {
    if (id.x < level.count) {
        blocks[level.offset + id.x] += blocks[level.next + id.x / WG];
    }
}

// −∇d at a grid point by central differences, one-sided at the grid's faces.
fn gradient(g: vec3<u32>) -> vec3<f32> {
    var out = vec3<f32>(0.0);
    for (var axis = 0u; axis < 3u; axis++) {
        var lo = g;
        var hi = g;
        lo[axis] = select(g[axis] - 1u, 0u, g[axis] == 0u);
        hi[axis] = min(g[axis] + 1u, params.n - 1u);
        let span = f32(max(hi[axis] - lo[axis], 1u));
        out[axis] = (value(lo) - value(hi)) / span;
    }
    return out;
}

fn write_vertex(at: u32, g: vec3<u32>, axis: u32) {
    if (at >= params.vertex_capacity) {
        return;
    }
    let g1 = g + axis_step(axis);
    let v0 = value(g);
    let v1 = value(g1);
    let t = clamp((params.iso - v0) / (v1 - v0), T_EPS, 1.0 - T_EPS);
    var p = vec3<f32>(g);
    p[axis] += t;
    let position = params.origin + p * params.step;
    let n0 = gradient(g);
    let n = n0 + (gradient(g1) - n0) * t;
    let len2 = dot(n, n);
    var normal = vec3<f32>(0.0, 1.0, 0.0);
    // len2 − len2 is 0 only when len2 is finite.
    if (len2 > 0.0 && len2 - len2 == 0.0) {
        normal = n * (1.0 / sqrt(len2));
    }
    let o = at * 6u;
    vertices[o] = position.x;
    vertices[o + 1u] = position.y;
    vertices[o + 2u] = position.z;
    vertices[o + 3u] = normal.x;
    vertices[o + 4u] = normal.y;
    vertices[o + 5u] = normal.z;
}

@compute @workgroup_size(256)
fn cs_vertices(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(num_workgroups) groups: vec3<u32>,
    @builtin(local_invocation_index) li: u32,
) {
    let wg = group_index(wid, groups);
    let i = wg * WG + li;
    var mask = 0u;
    if (i < params.points) {
        mask = crossings(point_of(i));
    }
    let prefix = workgroup_scan(li, vec2<u32>(countOneBits(mask), 0u));
    if (i >= params.points) {
        return;
    }
    let first = blocks[wg].x + prefix.x;
    vbase[i] = (first << 3u) | mask;
    let g = point_of(i);
    var at = first;
    for (var axis = 0u; axis < 3u; axis++) {
        if ((mask & (1u << axis)) != 0u) {
            write_vertex(at, g, axis);
            at++;
        }
    }
}

// The shared vertex on table edge `e` of the cell at `g`: its owner point's first vertex
// plus the number of that point's crossed edges on lower axes.
fn edge_vertex(g: vec3<u32>, e: u32) -> u32 {
    let bits = u32(tables[T_EDGES + e]);
    let owner = g + vec3<u32>(bits & 1u, (bits >> 1u) & 1u, (bits >> 2u) & 1u) - vec3<u32>(params.lo);
    let axis = bits >> 3u;
    let word = vbase[owner.x + params.m * (owner.y + params.m * owner.z)];
    return (word >> 3u) + countOneBits(word & ((1u << axis) - 1u));
}

@compute @workgroup_size(256)
fn cs_triangles(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(num_workgroups) groups: vec3<u32>,
    @builtin(local_invocation_index) li: u32,
) {
    let wg = group_index(wid, groups);
    let i = wg * WG + li;
    var case_index = 0u;
    if (i < params.points) {
        case_index = cell_case(point_of(i));
    }
    let count = triangle_count(case_index);
    let prefix = workgroup_scan(li, vec2<u32>(0u, count));
    if (count == 0u) {
        return;
    }
    let g = point_of(i);
    let first = 3u * (blocks[wg].y + prefix.y);
    for (var k = 0u; k < 3u * count; k++) {
        if (first + k < params.index_capacity) {
            indices[first + k] = edge_vertex(g, u32(tables[T_TRIS + 16u * case_index + k]));
        }
    }
}

@compute @workgroup_size(1)
fn cs_indirect() {
    indirect[0] = min(3u * blocks[params.totals_at].y, params.index_capacity);
    indirect[1] = 1u;
    indirect[2] = 0u;
    indirect[3] = 0u;
    indirect[4] = 0u;
}
