//! Radiance `.hdr` (RGBE) files: read into an [`Environment`] with the size checked before
//! anything large is allocated, and written (so other tools can load the generated studio).

use std::io::{BufReader, Cursor, Read};
use std::path::Path;

use image::ImageDecoder;
use image::codecs::hdr::{HdrDecoder, HdrEncoder};

use super::{Environment, MAX_SIDE};

/// The most pixels a file may hold (8192 × 4096: 400 MiB as f32 RGB).
pub const MAX_PIXELS: u64 = 8192 * 4096;

/// Pixels per byte above which a file cannot hold what its header claims: Radiance's run
/// length encoding stores at most 127 pixels of one channel in 2 bytes, so a real file has at
/// most ~16 pixels per byte (old-style repeat markers could go further; they are not made by
/// any current tool).
const MAX_PIXELS_PER_BYTE: u64 = 64;

/// Reads `path` as an equirectangular Radiance `.hdr`. Errors name the file and say what is
/// wrong: not an HDR, truncated, too large, or non-finite values.
pub fn read(path: &Path) -> Result<Environment, String> {
    let name = path.display().to_string();
    let file = std::fs::File::open(path).map_err(|e| format!("{name}: cannot open: {e}"))?;
    let len = file.metadata().map(|m| m.len()).unwrap_or(u64::MAX);
    decode(&name, BufReader::new(file), len)
}

/// Reads a Radiance `.hdr` held in memory; `name` is used in messages.
pub fn read_bytes(name: &str, bytes: &[u8]) -> Result<Environment, String> {
    decode(name, Cursor::new(bytes), bytes.len() as u64)
}

fn decode(name: &str, reader: impl Read, len: u64) -> Result<Environment, String> {
    let decoder = HdrDecoder::new(reader).map_err(|e| format!("{name}: not a Radiance .hdr file ({e})"))?;
    let (width, height) = decoder.dimensions();
    let pixels = width as u64 * height as u64;
    if width < 2 || height < 1 || width > MAX_SIDE || height > MAX_SIDE || pixels > MAX_PIXELS {
        return Err(format!(
            "{name}: {width}×{height} pixels is not a usable environment (2 to {MAX_SIDE} per side, at most {MAX_PIXELS} pixels)"
        ));
    }
    if pixels > len.saturating_mul(MAX_PIXELS_PER_BYTE) {
        return Err(format!("{name}: truncated: the header says {width}×{height} but the file has only {len} bytes"));
    }
    let mut data = vec![0f32; pixels as usize * 3];
    decoder.read_image(bytemuck::cast_slice_mut(&mut data)).map_err(|e| match e {
        image::ImageError::IoError(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
            format!("{name}: truncated: the pixel data ends before {width}×{height} pixels")
        }
        e => format!("{name}: bad pixel data ({e})"),
    })?;
    let env = Environment {
        width,
        height,
        pixels: data.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect(),
        name: name.to_string(),
    };
    env.validate()?;
    Ok(env)
}

/// `env` as the bytes of a Radiance `.hdr` file (RGBE: about 1% precision per channel).
pub fn encode(env: &Environment) -> Result<Vec<u8>, String> {
    env.validate()?;
    let rgb: Vec<image::Rgb<f32>> = env.pixels.iter().map(|&p| image::Rgb(p)).collect();
    let mut out = Vec::new();
    HdrEncoder::new(&mut out)
        .encode(&rgb, env.width as usize, env.height as usize)
        .map_err(|e| format!("{}: cannot encode as .hdr: {e}", env.name))?;
    Ok(out)
}

/// Writes `env` to `path` as a Radiance `.hdr`.
pub fn write(env: &Environment, path: &Path) -> Result<(), String> {
    let bytes = encode(env)?;
    std::fs::write(path, bytes).map_err(|e| format!("{}: cannot write: {e}", path.display()))
}
