// The shadow pass's skin-cache writer (render/skin_cache.rs): vs_shadow for a draw the picture
// will read from the cache, which also leaves the morphed and skinned position, normal and
// tangent of each vertex there, so the picture's vertex stage (mesh.wgsl, SKIN_CACHED) does
// not skin it again. Concatenated after shadow.wgsl only where the adapter lets a vertex stage
// write storage buffers. A vertex shared by several triangles may run more than once; every
// run writes the same values.

@group(3) @binding(0) var<storage, read_write> skin_cache: array<vec4<f32>>;

@vertex
fn vs_shadow_cache(v: VertexIn, @builtin(instance_index) instance: u32, @builtin(vertex_index) vertex: u32) -> @builtin(position) vec4<f32> {
    let s = caster_vertex(v, instance, vertex);
    let at = 3u * (draw.cache.x + (instance - draw.cache.y) * draw.cache.z + vertex);
    skin_cache[at] = vec4<f32>(s.position, s.handed);
    skin_cache[at + 1u] = vec4<f32>(s.normal, 0.0);
    skin_cache[at + 2u] = vec4<f32>(s.tangent, 0.0);
    return caster_clip(s.position, instance);
}
