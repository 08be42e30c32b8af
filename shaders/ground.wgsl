// The ground receiver: a quad in the grid's plane, under the character, that shows only the
// key light's shadow (black at an opacity, transparent where lit), so the feet meet the
// floor; drawn after the opaque items and the grid, blended (so it darkens the grid lines too),
// depth-tested (so it never darkens what stands on it) and writing no depth.

struct Ground {
    // The camera's world → clip.
    view_proj: mat4x4<f32>,
    // World → the shadow map's clip space (render/shadow.rs fits it).
    shadow_view_proj: mat4x4<f32>,
    // xyz: the quad's centre (y = the grid's height), w: its half size.
    area: vec4<f32>,
    // x: the shadow's opacity, y: depth bias, z: 1 / shadow map size, w: unused.
    params: vec4<f32>,
}

@group(0) @binding(0) var<uniform> ground: Ground;
@group(0) @binding(1) var shadow_map: texture_depth_2d;
@group(0) @binding(2) var shadow_sampler: sampler_comparison;

struct GroundOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    // -1…1 across the quad, for the fade at its rim.
    @location(1) local: vec2<f32>,
}

@vertex
fn vs_ground(@builtin(vertex_index) i: u32) -> GroundOut {
    // Two triangles: (0,1,2) (2,1,3) over the corners (-1,-1) (1,-1) (-1,1) (1,1).
    let corner = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(-1.0, 1.0),
        vec2<f32>(-1.0, 1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
    );
    let c = corner[i];
    let world = vec3<f32>(ground.area.x + c.x * ground.area.w, ground.area.y, ground.area.z + c.y * ground.area.w);
    var out: GroundOut;
    out.clip = ground.view_proj * vec4<f32>(world, 1.0);
    out.world = world;
    out.local = c;
    return out;
}

// The fraction of the key light that reaches `world` (1 lit, 0 shadowed): a PCF of hardware
// 2×2 comparisons; outside the map is lit.
fn lit_fraction(world: vec3<f32>) -> f32 {
    let clip = ground.shadow_view_proj * vec4<f32>(world, 1.0);
    let ndc = clip.xyz / clip.w;
    let uv = vec2<f32>(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5);
    let depth = ndc.z - ground.params.y;
    let texel = ground.params.z;
    // As the mesh shader's shadow_factor: four bilinear comparisons half a texel around.
    var sum = 0.0;
    for (var y = 0; y < 2; y = y + 1) {
        for (var x = 0; x < 2; x = x + 1) {
            let o = (vec2<f32>(f32(x), f32(y)) - 0.5) * texel;
            sum = sum + textureSampleCompareLevel(shadow_map, shadow_sampler, uv + o, depth);
        }
    }
    let inside = all(uv >= vec2<f32>(0.0)) && all(uv <= vec2<f32>(1.0)) && depth <= 1.0;
    return select(1.0, sum * 0.25, inside);
}

@fragment
fn fs_ground(in: GroundOut) -> @location(0) vec4<f32> {
    let shadow = 1.0 - lit_fraction(in.world);
    // Fade out over the outer fifth of the quad: no hard edge where the area ends.
    let rim = max(abs(in.local.x), abs(in.local.y));
    let fade = 1.0 - smoothstep(0.8, 1.0, rim);
    return vec4<f32>(0.0, 0.0, 0.0, ground.params.x * shadow * fade);
}
