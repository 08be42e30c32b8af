// The morph-then-skin step of a draw, shared by mesh.wgsl's vs_main and the shadow pass's
// skin-cache writer (shadow_cache.wgsl), so that what the cache holds is what vs_main would
// compute. Concatenated after skinning.wgsl by render/mesh.rs and render/shadow.rs; the
// including file declares `draw` (flags, view, morph, blend_map as mesh.wgsl's Draw).

fn morph_and_skin(info: vec4<u32>, inf: Influences, vertex: u32, p: vec3<f32>, n: vec3<f32>, tg: vec3<f32>, offset: u32) -> Skinned {
    let m = morph_vertex(info, vertex, p, n, tg);
    var s = Skinned(m.position, m.normal, 1.0, m.tangent);
    if (SKIN_MODE != SKIN_NONE && draw.flags.y == 1u) {
        let t = dqs_share(draw.blend_map, vertex, bitcast<f32>(draw.view.w));
        s = skin_vertex_t(draw.flags.w, inf, m.position, m.normal, m.tangent, offset, t);
    }
    return s;
}
