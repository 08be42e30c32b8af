// Marching cubes over a density grid (render/mc_gpu.rs), the GPU form of src/mc/polygonize.rs.
//
// A point of the region lo..=hi owns its +x, +y, +z edges and the cell it is the lowest
// corner of. The per-point passes tile the region in bricks of 16 × 16 × 4 points, one brick
// per workgroup, each invocation taking a column of 4 points along z (a workgroup scan per
// 1024 points rather than per 256: the scan's barriers are most of a pass's cost where the
// driver runs invocations as coroutines, as llvmpipe does; and no division is needed to find
// a point). cs_classify writes each brick's (vertex, triangle) counts to `blocks`; cs_scan
// and cs_add turn those into exclusive offsets, level by level; cs_edges and cs_triangles
// recount their brick, scan it in workgroup memory and write at brick offset + local offset,
// so no per-point count array is stored. `vbase` keeps each point's first vertex (<< 3) and
// its crossed-edge bits, which is how a cell finds the shared vertex on each of its edges.

const WG: u32 = 256u;
const TILE: u32 = 16u;
const COLUMN: u32 = 8u;

struct Params {
    n: u32,
    lo: u32,
    hi: u32,
    // Points per axis in the region: hi − lo + 1.
    m: u32,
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

// Layout of `tables`: triangle count per case, then TRI_TABLE (16 per case, −1 ends), then
// each edge as its lower corner's offset bits (x | y << 1 | z << 2) | axis << 3.
const T_COUNTS: u32 = 0u;
const T_TRIS: u32 = 256u;
const T_EDGES: u32 = 4352u;

// polygonize::T_EPS: keeps vertices off the grid points.
const T_EPS: f32 = 1e-4;
// Normals whose squared length is not a positive finite f32 become +y, as on the CPU.
const F32_MAX: f32 = 3.40282347e38;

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
// Per vertex, its packed grid edge (cs_edges → cs_vertex_attributes).
@group(0) @binding(9) var<storage, read_write> vertex_edges: array<u32>;

var<workgroup> scratch: array<vec2<u32>, WG>;
var<workgroup> brick_total: vec2<u32>;

// Workgroup `wid`'s index in the dispatch, which is its brick's slot in `blocks`.
fn brick_index(wid: vec3<u32>, groups: vec3<u32>) -> u32 {
    return wid.x + groups.x * (wid.y + groups.y * wid.z);
}

// The region-relative first point of invocation `lid`'s column.
fn column_start(wid: vec3<u32>, lid: vec3<u32>) -> vec3<u32> {
    return vec3<u32>(wid.x * TILE + lid.x, wid.y * TILE + lid.y, wid.z * COLUMN);
}

fn in_region(l: vec3<u32>) -> bool {
    return all(l < vec3<u32>(params.m));
}

fn region_index(l: vec3<u32>) -> u32 {
    return l.x + params.m * (l.y + params.m * l.z);
}

fn value(g: vec3<u32>) -> f32 {
    return field[g.x + params.n * (g.y + params.n * g.z)];
}

fn axis_step(axis: u32) -> vec3<u32> {
    return vec3<u32>(u32(axis == 0u), u32(axis == 1u), u32(axis == 2u));
}

// The values at region point `l` and its +x, +x+y, +y neighbours: corners 0–3 of the cell at
// `l`, and 4–7 of the cell below (tables::CORNERS). Clamped to the grid; what the clamp
// repeats lies outside the region's edges and cells and is never used.
fn face(l: vec3<u32>) -> vec4<f32> {
    let g = l + vec3<u32>(params.lo);
    let last = params.n - 1u;
    let x1 = min(g.x + 1u, last);
    let y1 = min(g.y + 1u, last);
    let z = min(g.z, last);
    return vec4<f32>(
        value(vec3<u32>(g.x, g.y, z)),
        value(vec3<u32>(x1, g.y, z)),
        value(vec3<u32>(x1, y1, z)),
        value(vec3<u32>(g.x, y1, z)),
    );
}

// Bit c set when corner c of the cell between faces `bottom` and `top` is below the iso value.
fn corner_bits(bottom: vec4<f32>, top: vec4<f32>) -> u32 {
    let iso = vec4<f32>(params.iso);
    let b = vec4<u32>(bottom < iso) | (vec4<u32>(top < iso) << vec4<u32>(4u));
    return (b.x | (b.y << 1u) | (b.z << 2u) | (b.w << 3u));
}

// Bit `axis` set when region point `l`'s edge along `axis` (corner 0 to corner 1, 3 or 4)
// is in the region and crossed.
fn crossings(l: vec3<u32>, bits: u32) -> u32 {
    let last = params.m - 1u;
    let x = select(0u, (bits ^ (bits >> 1u)) & 1u, l.x < last);
    let y = select(0u, (bits ^ (bits >> 3u)) & 1u, l.y < last);
    let z = select(0u, (bits ^ (bits >> 4u)) & 1u, l.z < last);
    return x | (y << 1u) | (z << 2u);
}

// The case of the cell at region point `l`, or 0 (no triangles) on the region's upper faces.
fn cell_case(l: vec3<u32>, bits: u32) -> u32 {
    return select(bits, 0u, any(l >= vec3<u32>(params.m - 1u)));
}

fn corner_offset(bits: i32) -> vec3<u32> {
    let b = u32(bits);
    return vec3<u32>(b & 1u, (b >> 1u) & 1u, (b >> 2u) & 1u);
}

fn triangle_count(case_index: u32) -> u32 {
    return u32(tables[T_COUNTS + case_index]);
}

// What brick `b` (of `bricks`) emits, (vertices, triangles), once the scan has run: the next
// brick's offset minus its own, the same in every invocation, so an empty brick (most of them)
// can return before any other work.
fn brick_counts(li: u32, b: u32, bricks: u32) -> vec2<u32> {
    if (li == 0u) {
        let next = select(blocks[params.totals_at], blocks[b + 1u], b + 1u < bricks);
        brick_total = next - blocks[b];
    }
    return workgroupUniformLoad(&brick_total);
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

@compute @workgroup_size(16, 16, 1)
fn cs_classify(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(num_workgroups) groups: vec3<u32>,
    @builtin(local_invocation_id) lid: vec3<u32>,
    @builtin(local_invocation_index) li: u32,
) {
    let column = column_start(wid, lid);
    var bottom = face(column);
    var counts = vec2<u32>(0u);
    for (var k = 0u; k < COLUMN; k++) {
        let l = column + vec3<u32>(0u, 0u, k);
        if (in_region(l)) {
            let top = face(l + vec3<u32>(0u, 0u, 1u));
            let bits = corner_bits(bottom, top);
            bottom = top;
            counts += vec2<u32>(countOneBits(crossings(l, bits)), triangle_count(cell_case(l, bits)));
        }
    }
    workgroup_scan(li, counts);
    if (li == 0u) {
        blocks[brick_index(wid, groups)] = scratch[WG - 1u];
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
    let lo = select(g - vec3<u32>(1u), vec3<u32>(0u), g == vec3<u32>(0u));
    let hi = min(g + vec3<u32>(1u), vec3<u32>(params.n - 1u));
    let d = vec3<f32>(
        value(vec3<u32>(lo.x, g.y, g.z)) - value(vec3<u32>(hi.x, g.y, g.z)),
        value(vec3<u32>(g.x, lo.y, g.z)) - value(vec3<u32>(g.x, hi.y, g.z)),
        value(vec3<u32>(g.x, g.y, lo.z)) - value(vec3<u32>(g.x, g.y, hi.z)),
    );
    return d / vec3<f32>(max(hi - lo, vec3<u32>(1u)));
}

// The vertex on grid point `g`'s edge along `axis`: clamped linear interpolation of the
// position and of the two ends' gradients.
fn write_vertex(at: u32, g: vec3<u32>, axis: u32) {
    let along = axis_step(axis);
    let g1 = g + along;
    let v0 = value(g);
    let t = clamp((params.iso - v0) / (value(g1) - v0), T_EPS, 1.0 - T_EPS);
    let position = params.origin + (vec3<f32>(g) + vec3<f32>(along) * t) * params.step;
    let n0 = gradient(g);
    let n = n0 + (gradient(g1) - n0) * t;
    let len2 = dot(n, n);
    var normal = vec3<f32>(0.0, 1.0, 0.0);
    if (len2 > 0.0 && len2 <= F32_MAX) {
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

// Numbers the crossed edges of each brick: every point with one gets its `vbase` word, and
// each of its vertices the packed edge (x | y << 10 | z << 20 | axis << 30) that
// cs_vertex_attributes then evaluates, one invocation per vertex rather than per point.
@compute @workgroup_size(16, 16, 1)
fn cs_edges(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(num_workgroups) groups: vec3<u32>,
    @builtin(local_invocation_id) lid: vec3<u32>,
    @builtin(local_invocation_index) li: u32,
) {
    let brick = brick_index(wid, groups);
    if (brick_counts(li, brick, groups.x * groups.y * groups.z).x == 0u) {
        return;
    }
    let column = column_start(wid, lid);
    var bottom = face(column);
    var masks: array<u32, COLUMN>;
    var count = 0u;
    for (var k = 0u; k < COLUMN; k++) {
        let l = column + vec3<u32>(0u, 0u, k);
        if (in_region(l)) {
            let top = face(l + vec3<u32>(0u, 0u, 1u));
            masks[k] = crossings(l, corner_bits(bottom, top));
            bottom = top;
            count += countOneBits(masks[k]);
        }
    }
    var at = blocks[brick].x + workgroup_scan(li, vec2<u32>(count, 0u)).x;
    for (var k = 0u; k < COLUMN; k++) {
        let mask = masks[k];
        if (mask == 0u) {
            continue;
        }
        // Only points with a crossed edge are ever looked up.
        let l = column + vec3<u32>(0u, 0u, k);
        vbase[region_index(l)] = (at << 3u) | mask;
        let g = l + vec3<u32>(params.lo);
        for (var axis = 0u; axis < 3u; axis++) {
            if ((mask & (1u << axis)) != 0u) {
                if (at < params.vertex_capacity) {
                    vertex_edges[at] = g.x | (g.y << 10u) | (g.z << 20u) | (axis << 30u);
                }
                at++;
            }
        }
    }
}

@compute @workgroup_size(256)
fn cs_vertex_attributes(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(num_workgroups) groups: vec3<u32>,
    @builtin(local_invocation_index) li: u32,
) {
    // Dispatches wider than 65535 workgroups fold into y.
    let at = (wid.x + groups.x * wid.y) * WG + li;
    if (at >= min(blocks[params.totals_at].x, params.vertex_capacity)) {
        return;
    }
    let e = vertex_edges[at];
    write_vertex(at, vec3<u32>(e & 1023u, (e >> 10u) & 1023u, (e >> 20u) & 1023u), e >> 30u);
}

// The shared vertex on table edge `e` of the cell at region point `l`: the first vertex of
// the edge's owner point plus the number of that point's crossed edges on lower axes.
fn edge_vertex(l: vec3<u32>, e: u32) -> u32 {
    let bits = tables[T_EDGES + e];
    let word = vbase[region_index(l + corner_offset(bits))];
    let axis = u32(bits) >> 3u;
    return (word >> 3u) + countOneBits(word & ((1u << axis) - 1u));
}

@compute @workgroup_size(16, 16, 1)
fn cs_triangles(
    @builtin(workgroup_id) wid: vec3<u32>,
    @builtin(num_workgroups) groups: vec3<u32>,
    @builtin(local_invocation_id) lid: vec3<u32>,
    @builtin(local_invocation_index) li: u32,
) {
    let brick = brick_index(wid, groups);
    if (brick_counts(li, brick, groups.x * groups.y * groups.z).y == 0u) {
        return;
    }
    let column = column_start(wid, lid);
    var bottom = face(column);
    var cases: array<u32, COLUMN>;
    var count = 0u;
    for (var k = 0u; k < COLUMN; k++) {
        let l = column + vec3<u32>(0u, 0u, k);
        if (in_region(l)) {
            let top = face(l + vec3<u32>(0u, 0u, 1u));
            cases[k] = cell_case(l, corner_bits(bottom, top));
            bottom = top;
            count += triangle_count(cases[k]);
        }
    }
    var at = 3u * (blocks[brick].y + workgroup_scan(li, vec2<u32>(0u, count)).y);
    for (var k = 0u; k < COLUMN; k++) {
        let l = column + vec3<u32>(0u, 0u, k);
        let corners = 3u * triangle_count(cases[k]);
        for (var e = 0u; e < corners; e++) {
            if (at < params.index_capacity) {
                indices[at] = edge_vertex(l, u32(tables[T_TRIS + 16u * cases[k] + e]));
            }
            at++;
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
