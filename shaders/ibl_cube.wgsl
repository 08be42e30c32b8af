// Equirect (Rgba32Float, read with textureLoad) → cube mip 0 (Rgba16Float), one sample per
// texel at its centre, bilinear in the equirect (wrapping in u, clamped in v).

@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var dst: texture_storage_2d_array<rgba16float, write>;

fn equirect(d: vec3<f32>) -> vec3<f32> {
    let size = vec2<i32>(textureDimensions(src));
    let u = atan2(d.z, d.x) / (2.0 * PI) + 0.5;
    let v = asin(clamp(d.y, -1.0, 1.0)) / PI + 0.5;
    let p = vec2<f32>(u * f32(size.x) - 0.5, (1.0 - v) * f32(size.y) - 0.5);
    let p0 = floor(p);
    let f = p - p0;
    let x0 = (i32(p0.x) % size.x + size.x) % size.x;
    let x1 = (x0 + 1) % size.x;
    let y0 = clamp(i32(p0.y), 0, size.y - 1);
    let y1 = clamp(i32(p0.y) + 1, 0, size.y - 1);
    let a = mix(textureLoad(src, vec2<i32>(x0, y0), 0).rgb, textureLoad(src, vec2<i32>(x1, y0), 0).rgb, f.x);
    let b = mix(textureLoad(src, vec2<i32>(x0, y1), 0).rgb, textureLoad(src, vec2<i32>(x1, y1), 0).rgb, f.x);
    return mix(a, b, f.y);
}

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(dst).x;
    if id.x >= size || id.y >= size {
        return;
    }
    let c = equirect(face_dir(id.z, (vec2<f32>(id.xy) + 0.5) / f32(size)));
    textureStore(dst, id.xy, id.z, vec4<f32>(min(c, vec3<f32>(HALF_MAX)), 1.0));
}
