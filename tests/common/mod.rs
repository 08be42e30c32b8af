//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

pub mod dq_cases;

/// Pixels of `a` and `b` (same size) that differ visibly: more than 24/255 in a colour channel.
pub fn visibly_different(a: &image::RgbaImage, b: &image::RgbaImage) -> usize {
    a.pixels().zip(b.pixels()).filter(|(p, q)| (0..3).any(|k| (p.0[k] as i32 - q.0[k] as i32).abs() > 24)).count()
}

/// True on CI, where nothing that the tests need may be missing.
pub fn on_ci() -> bool {
    std::env::var_os("CI").is_some_and(|v| !v.is_empty() && v != "false" && v != "0")
}

/// `../shared/samples` next to the checkout, when present. On CI its absence is a failure;
/// elsewhere the caller skips with a note.
pub fn samples() -> Option<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/samples");
    if dir.join("gltf").is_dir() {
        return Some(dir);
    }
    assert!(!on_ci(), "CI is set but {} is missing", dir.display());
    eprintln!("note: {} not found; test skipped", dir.display());
    None
}

pub fn sample(name: &str) -> Option<PathBuf> {
    samples().map(|d| d.join("gltf").join(name))
}

/// A headless GPU, or None (with a note) off CI. On CI a missing adapter fails the test.
pub fn gpu() -> Option<sinew::render::Gpu> {
    match sinew::render::Gpu::headless() {
        Ok(g) => {
            eprintln!("adapter: {}", g.adapter_name());
            Some(g)
        }
        Err(e) => {
            assert!(!on_ci(), "CI is set but no GPU adapter is available: {e}");
            eprintln!("note: no GPU adapter ({e}); test skipped");
            None
        }
    }
}

pub fn sinew_bin() -> &'static str {
    env!("CARGO_BIN_EXE_sinew")
}

/// The project's own generated assets.
pub fn asset(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets").join(name)
}

pub fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sinew-test-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The validator corpus `../shared/samples/invalid`; on CI its absence is a failure.
pub fn corpus() -> Option<PathBuf> {
    let dir = samples()?.join("invalid");
    if dir.is_dir() {
        return Some(dir);
    }
    assert!(!on_ci(), "CI is set but {} is missing", dir.display());
    eprintln!("note: {} not found; test skipped", dir.display());
    None
}

/// Writes `files` (name, bytes) into a fresh temporary folder `tag/model` and returns the
/// path of the first one; `tag` itself is the model folder's parent, for files outside it.
pub fn write_model(tag: &str, files: &[(&str, &[u8])]) -> PathBuf {
    let dir = temp_dir(tag).join("model");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for (name, bytes) in files {
        std::fs::write(dir.join(name), bytes).unwrap();
    }
    dir.join(files[0].0)
}

/// Three positions of one triangle, little-endian f32 (36 bytes).
pub fn triangle_bytes() -> Vec<u8> {
    [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0].iter().flat_map(|f| f.to_le_bytes()).collect()
}

/// The clear colour as it lands in an sRGB image.
pub fn background() -> [u8; 3] {
    let c = sinew::render::CLEAR_COLOR;
    let enc = |x: f64| {
        let s = if x <= 0.0031308 { 12.92 * x } else { 1.055 * x.powf(1.0 / 2.4) - 0.055 };
        (s * 255.0).round() as u8
    };
    [enc(c.r), enc(c.g), enc(c.b)]
}

/// Within 3 of the clear colour in every channel.
pub fn is_background(p: &image::Rgba<u8>, bg: [u8; 3]) -> bool {
    (0..3).all(|i| (p.0[i] as i32 - bg[i] as i32).abs() <= 3)
}

/// `/accessors/3/min/0` -> the kind and index a message must name: `/accessors/3` or
/// `accessor 3`. Pointers without an index (`/meshes`, `/asset/version`) need the kind only;
/// an empty pointer (GLB container errors) needs no place.
pub fn names_object(msg: &str, pointer: &str) -> bool {
    let seg: Vec<&str> = pointer.split('/').filter(|s| !s.is_empty()).collect();
    let Some(&kind) = seg.first() else { return true };
    let human = match kind {
        "accessors" => "accessor",
        "animations" => "animation",
        "buffers" => "buffer",
        "bufferViews" => "buffer view",
        "cameras" => "camera",
        "images" => "image",
        "materials" => "material",
        "meshes" => "mesh",
        "nodes" => "node",
        "samplers" => "sampler",
        "scenes" => "scene",
        "skins" => "skin",
        "textures" => "texture",
        other => other,
    };
    let Some(index) = seg.get(1).filter(|s| s.parse::<usize>().is_ok()) else {
        return msg.contains(kind) || msg.contains(human);
    };
    // The index must end there: "accessor 1" does not name accessor 12.
    let ends = |needle: String| {
        msg.match_indices(&needle).any(|(at, _)| !msg[at + needle.len()..].starts_with(|c: char| c.is_ascii_digit()))
    };
    ends(format!("/{kind}/{index}")) || ends(format!("{human} {index}"))
}
