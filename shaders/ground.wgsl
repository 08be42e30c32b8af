// The ground receiver: the patch of the grid's plane the character's shadow can fall on (the
// convex hull of its bounds' ground points and shadow tips, render/shadow.rs), that shows only
// the key light's shadow (black at an opacity, transparent where lit), so the feet meet the
// floor; drawn after the opaque items and the grid, blended (so it darkens the grid lines too),
// depth-tested (so it never darkens what stands on it) and writing no depth.

struct Ground {
    // The camera's world → clip.
    view_proj: mat4x4<f32>,
    // World → the shadow map's clip space (render/shadow.rs fits it).
    shadow_view_proj: mat4x4<f32>,
    // x: the grid's height, y: the hull's corner count.
    area: vec4<f32>,
    // x: the shadow's opacity, y: depth bias, z: 1 / shadow map size, w: unused.
    params: vec4<f32>,
    // The hull's corners (x, z), counter-clockwise in that plane, two to an entry.
    hull: array<vec4<f32>, 8>,
}

@group(0) @binding(0) var<uniform> ground: Ground;
@group(0) @binding(1) var shadow_map: texture_depth_2d;
@group(0) @binding(2) var shadow_sampler: sampler_comparison;

struct GroundOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
}

fn hull_corner(k: u32) -> vec2<f32> {
    let e = ground.hull[k / 2u];
    return select(e.xy, e.zw, k % 2u == 1u);
}

@vertex
fn vs_ground(@builtin(vertex_index) i: u32) -> GroundOut {
    // Triangle t of the fan over the hull: corners 0, t + 1, t + 2.
    let t = i / 3u;
    let c = i % 3u;
    let xz = hull_corner(select(t + c, 0u, c == 0u));
    let world = vec3<f32>(xz.x, ground.area.x, xz.y);
    var out: GroundOut;
    out.clip = ground.view_proj * vec4<f32>(world, 1.0);
    out.world = world;
    return out;
}

// The fraction of the key light that reaches `world` (1 lit, 0 shadowed): a PCF of hardware
// 2×2 comparisons; outside the map is lit.
fn lit_fraction(world: vec3<f32>) -> f32 {
    let clip = ground.shadow_view_proj * vec4<f32>(world, 1.0);
    let ndc = clip.xyz / clip.w;
    let uv = vec2<f32>(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5);
    let depth = ndc.z - ground.params.y;
    // As the mesh shader's shadow_factor: one bilinear comparison.
    let lit = textureSampleCompareLevel(shadow_map, shadow_sampler, uv, depth);
    let inside = all(uv >= vec2<f32>(0.0)) && all(uv <= vec2<f32>(1.0)) && depth <= 1.0;
    return select(1.0, lit, inside);
}

@fragment
fn fs_ground(in: GroundOut) -> @location(0) vec4<f32> {
    // Outside the hull nothing can be shadowed, so its edge never shows.
    let shadow = 1.0 - lit_fraction(in.world);
    return vec4<f32>(0.0, 0.0, 0.0, ground.params.x * shadow);
}
