// The ghosts' vertex stage: their vertices were morphed and skinned once this frame by the
// compute pass (ghost_skin.wgsl), so both translucent steps (depth, then colour) only place
// them. Concatenated after mesh.wgsl by render/mesh.rs; it computes what vs_main does for an
// instanced ghost from the same skinned values.
//
// For these draws Draw.flags.x is the draw's first vertex in `ghost_skinned` and flags.y its
// vertex count (instance i's vertices follow instance i − 1's).

@group(0) @binding(7) var<storage, read> ghost_skinned: array<vec4<f32>>;

// Where a ghost's skinned vertex lands: the same function for both steps, so the colour
// step's depth equals what the depth step wrote.
fn ghost_world(instance: u32, vertex: u32) -> vec4<f32> {
    let p = ghost_skinned[2u * (draw.flags.x + instance * draw.flags.y + vertex)];
    return instance_models[draw.instance.y + instance] * vec4<f32>(p.xyz, 1.0);
}

// The depth step: the position alone (nothing else is interpolated for it).
@vertex
fn vs_ghost_depth(@builtin(instance_index) instance: u32, @builtin(vertex_index) vertex: u32) -> @builtin(position) vec4<f32> {
    return camera.view_proj * ghost_world(instance, vertex);
}

@vertex
fn vs_ghost(@builtin(instance_index) instance: u32, @builtin(vertex_index) vertex: u32) -> VertexOut {
    let at = 2u * (draw.flags.x + instance * draw.flags.y + vertex);
    let p = ghost_skinned[at];
    let n = ghost_skinned[at + 1u].xyz;
    let model = instance_models[draw.instance.y + instance];
    let world = ghost_world(instance, vertex);
    var out: VertexOut;
    out.clip = camera.view_proj * world;
    out.world_pos = world.xyz;
    out.normal = normal_matrix(model) * n;
    out.handed = p.w * handedness(model);
    out.uv = vec2<f32>(0.0);
    out.tint = instance_tints[draw.blend_map.w + instance];
    out.weight = 0.0;
    out.tangent = vec4<f32>(0.0);
    out.color = vec4<f32>(1.0);
    out.uv1 = vec2<f32>(0.0);
    return out;
}
