//! What a use allows of an accessor's format (glTF 2.0 §3.7.2.1, §3.8.3, the validator's
//! `*_INVALID_FORMAT` rules), and what an image's bytes are (PNG or JPEG, whole or cut short)
//! read from their chunk and marker structure alone, as the validator reads them: nothing is
//! decompressed.

use gltf::accessor::{DataType, Dimensions};

/// An accessor's format: dimensions, component type, normalized.
pub(super) type Format = (Dimensions, DataType, bool);

/// The formats a vertex attribute may have; None when any is allowed (application-specific
/// `_NAME` attributes). `quantized` adds KHR_mesh_quantization's integer forms.
pub(super) fn attribute_allows(name: &str, f: Format, quantized: bool) -> Option<bool> {
    use DataType::*;
    use Dimensions::*;
    let (dims, ty, norm) = f;
    let float = ty == F32 && !norm;
    let unorm = matches!(ty, U8 | U16) && norm;
    let snorm = matches!(ty, I8 | I16) && norm;
    let small_int = matches!(ty, I8 | U8 | I16 | U16);
    let semantic = name.split('_').next().unwrap_or(name);
    Some(match semantic {
        "POSITION" => dims == Vec3 && (float || (quantized && small_int)),
        "NORMAL" => dims == Vec3 && (float || (quantized && snorm)),
        "TANGENT" => dims == Vec4 && (float || (quantized && snorm)),
        "TEXCOORD" => dims == Vec2 && (float || unorm || (quantized && small_int)),
        "COLOR" => matches!(dims, Vec3 | Vec4) && (float || unorm),
        "JOINTS" => dims == Vec4 && matches!(ty, U8 | U16) && !norm,
        "WEIGHTS" => dims == Vec4 && (float || unorm),
        _ => return None,
    })
}

/// A morph target's attribute (positions, normals and tangents are displacements: VEC3).
pub(super) fn target_allows(f: Format, quantized: bool) -> bool {
    let (dims, ty, norm) = f;
    dims == Dimensions::Vec3
        && ((ty == DataType::F32 && !norm) || (quantized && ty != DataType::U32 && ty != DataType::F32))
}

/// Indices: unsigned integer scalars, not normalized.
pub(super) fn indices_allow(f: Format) -> bool {
    f.0 == Dimensions::Scalar && matches!(f.1, DataType::U8 | DataType::U16 | DataType::U32) && !f.2
}

/// An animation sampler's input (key times) and output (by the channel's path).
pub(super) fn input_allows(f: Format) -> bool {
    f == (Dimensions::Scalar, DataType::F32, false)
}

pub(super) fn output_allows(path: gltf::animation::Property, f: Format) -> bool {
    use gltf::animation::Property::*;
    let (dims, ty, norm) = f;
    let float = ty == DataType::F32 && !norm;
    let normalized = norm && matches!(ty, DataType::I8 | DataType::U8 | DataType::I16 | DataType::U16);
    match path {
        Translation | Scale => dims == Dimensions::Vec3 && float,
        Rotation => dims == Dimensions::Vec4 && (float || normalized),
        MorphTargetWeights => dims == Dimensions::Scalar && (float || normalized),
    }
}

/// What an image's bytes are.
#[derive(Debug, PartialEq, Eq)]
pub(super) enum Sniffed {
    /// A whole PNG or JPEG stream (its MIME type).
    Image(&'static str),
    /// A PNG or JPEG that is cut short or broken: the MIME type and why.
    Broken(&'static str, String),
    /// Neither PNG nor JPEG.
    Unknown,
}

const PNG_SIGNATURE: &[u8] = b"\x89PNG\r\n\x1a\n";

/// Reads the chunks of a PNG (IHDR first, to IEND) or the markers of a JPEG (to the first
/// scan, a frame header before it).
pub(super) fn sniff(b: &[u8]) -> Sniffed {
    if b.starts_with(PNG_SIGNATURE) {
        return png(&b[8..]).map_or_else(|why| Sniffed::Broken("image/png", why), |_| Sniffed::Image("image/png"));
    }
    if b.starts_with(&[0xFF, 0xD8, 0xFF]) {
        return jpeg(&b[2..]).map_or_else(|why| Sniffed::Broken("image/jpeg", why), |_| Sniffed::Image("image/jpeg"));
    }
    Sniffed::Unknown
}

fn png(mut b: &[u8]) -> Result<(), String> {
    let mut first = true;
    loop {
        if b.len() < 12 {
            return Err("the PNG stream ends before its IEND chunk".into());
        }
        let len = u32::from_be_bytes([b[0], b[1], b[2], b[3]]) as usize;
        let kind = &b[4..8];
        if first && (kind != b"IHDR" || len != 13) {
            return Err("the PNG stream does not start with a 13-byte IHDR chunk".into());
        }
        first = false;
        if len > b.len() - 12 {
            return Err(format!("PNG chunk {} is cut short", String::from_utf8_lossy(kind)));
        }
        if kind == b"IEND" {
            return Ok(());
        }
        b = &b[12 + len..];
    }
}

fn jpeg(mut b: &[u8]) -> Result<(), String> {
    let mut frame = false;
    loop {
        // Fill bytes (0xFF) may precede a marker.
        while b.len() >= 2 && b[0] == 0xFF && b[1] == 0xFF {
            b = &b[1..];
        }
        if b.len() < 4 || b[0] != 0xFF {
            return Err("the JPEG stream ends before its first scan".into());
        }
        let marker = b[1];
        let len = u16::from_be_bytes([b[2], b[3]]) as usize;
        if len < 2 || len > b.len() - 2 {
            return Err(format!("JPEG segment 0x{marker:02X} is cut short"));
        }
        match marker {
            0xC0..=0xCF if !matches!(marker, 0xC4 | 0xC8 | 0xCC) => frame = true,
            0xDA if frame => return Ok(()),
            0xDA => return Err("the JPEG stream has a scan before its frame header".into()),
            _ => {}
        }
        b = &b[2 + len..];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn encode(format: image::ImageFormat) -> Vec<u8> {
        let img = image::RgbImage::from_fn(5, 3, |x, y| image::Rgb([x as u8 * 40, y as u8 * 80, 9]));
        let mut out = Vec::new();
        img.write_to(&mut std::io::Cursor::new(&mut out), format).unwrap();
        out
    }

    #[test]
    fn whole_and_cut_images_are_told_apart() {
        for (format, mime) in [(image::ImageFormat::Png, "image/png"), (image::ImageFormat::Jpeg, "image/jpeg")] {
            let whole = encode(format);
            assert_eq!(sniff(&whole), Sniffed::Image(mime));
            for cut in [whole.len() / 2, 40, 12] {
                assert!(matches!(sniff(&whole[..cut]), Sniffed::Broken(m, _) if m == mime), "{mime} cut at {cut}");
            }
        }
        assert_eq!(sniff(b"GIF89a...."), Sniffed::Unknown);
    }

    #[test]
    fn attribute_formats_follow_the_spec() {
        use DataType::*;
        use Dimensions::*;
        assert_eq!(attribute_allows("POSITION", (Vec3, F32, false), false), Some(true));
        assert_eq!(attribute_allows("POSITION", (Vec2, F32, false), false), Some(false));
        assert_eq!(attribute_allows("POSITION", (Vec3, U16, false), false), Some(false));
        assert_eq!(attribute_allows("POSITION", (Vec3, U16, false), true), Some(true));
        assert_eq!(attribute_allows("JOINTS_0", (Vec4, U8, false), false), Some(true));
        assert_eq!(attribute_allows("JOINTS_0", (Vec4, F32, false), false), Some(false));
        assert_eq!(attribute_allows("WEIGHTS_0", (Vec4, U8, true), false), Some(true));
        assert_eq!(attribute_allows("_ANY", (Mat4, I8, false), false), None);
        assert!(indices_allow((Scalar, U16, false)) && !indices_allow((Scalar, F32, false)));
    }
}
