//! Where buffer and image bytes come from: data URIs and files next to the model.
//!
//! A downloaded model must not make the viewer read devices or files elsewhere on the machine,
//! nor read without end: files are read only when they are regular files inside the model's
//! folder (unless [`ImportOptions::allow_outside_files`] is set), and never past a stated
//! length (a buffer's `byteLength`, [`MAX_IMAGE_FILE_BYTES`] for images). Other URI schemes
//! (`http:`, …) are never fetched.

use std::io::Read;
use std::path::{Path, PathBuf};

/// Choices the caller makes about what an import may read.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ImportOptions {
    /// Also read files that URIs place outside the model's folder (absolute paths, `..`,
    /// symbolic links leading out). Devices and other non-regular files stay refused.
    pub allow_outside_files: bool,
}

/// The most bytes read for one image given by URI (the decoder then applies its own limits).
pub const MAX_IMAGE_FILE_BYTES: u64 = 64 << 20;

/// How much of a file a URI may give.
#[derive(Clone, Copy, Debug)]
pub(super) enum Limit {
    /// A buffer: its first `byteLength` bytes (a longer file is fine, the rest is not part of it).
    Prefix(u64),
    /// An image: the whole file, refused when it is longer.
    Whole(u64),
}

impl Limit {
    fn bytes(self) -> u64 {
        match self {
            Limit::Prefix(n) | Limit::Whole(n) => n,
        }
    }
}

/// Why a URI gave no bytes.
#[derive(Debug)]
pub(super) enum Unread {
    /// A scheme sinew does not fetch (`http:`, `https:`, …): load the rest, warn.
    NotFetched(String),
    /// A bad URI, a missing or forbidden file: the message says which and why.
    Refused(String),
}

/// Resolves and reads URIs relative to one model's folder.
pub(super) struct Sources {
    base_dir: Option<PathBuf>,
    options: ImportOptions,
}

impl Sources {
    pub(super) fn new(base_dir: Option<&Path>, options: ImportOptions) -> Self {
        Self { base_dir: base_dir.map(Path::to_path_buf), options }
    }

    /// The bytes that `uri` names within `limit`, with the data URI's media type (if any).
    /// `what` names the object for messages ("buffer 0"). A data URI lies inside the model
    /// file, which bounds it already.
    pub(super) fn read(&self, uri: &str, limit: Limit, what: &str) -> Result<(Vec<u8>, Option<String>), Unread> {
        if let Some(rest) = uri.strip_prefix("data:") {
            let (header, payload) = rest
                .split_once(',')
                .ok_or_else(|| Unread::Refused(format!("{what}: data URI has no ',' before its data")))?;
            let (mime, base64) = match header.strip_suffix(";base64") {
                Some(m) => (m, true),
                None => (header, false),
            };
            let bytes = if base64 {
                base64_decode(payload).ok_or_else(|| Unread::Refused(format!("{what}: data URI has invalid base64")))?
            } else {
                // RFC 2397: without ";base64" the data are percent-encoded octets.
                percent_decode_bytes(payload)
            };
            let mime = mime.split(';').next().unwrap_or("").to_string();
            return Ok((bytes, Some(mime)));
        }
        if let Some(scheme) = uri_scheme(uri) {
            return Err(Unread::NotFetched(format!(
                "{what}: {uri:?} was not fetched (sinew reads data URIs and local files, not {scheme}: URIs)"
            )));
        }
        let path = self.resolve(uri, what).map_err(Unread::Refused)?;
        if let Limit::Whole(max) = limit
            && let Ok(meta) = std::fs::metadata(&path)
            && meta.len() > max
        {
            return Err(Unread::Refused(format!(
                "{what}: {} has {} bytes, more than the {} MiB sinew reads for one file of this kind",
                path.display(),
                meta.len(),
                max >> 20
            )));
        }
        read_regular_file(&path, limit.bytes(), what).map_err(Unread::Refused).map(|b| (b, None))
    }

    /// The file a relative URI names, checked against the folder rule.
    fn resolve(&self, uri: &str, what: &str) -> Result<PathBuf, String> {
        let Some(dir) = &self.base_dir else {
            return Err(format!("{what}: refers to external file {uri:?} but no folder was given"));
        };
        let decoded = percent_decode(uri);
        let outside = |why: &str| {
            format!(
                "{what}: {uri:?} {why}, outside the model's folder {}; sinew reads only files inside it \
                 (--allow-outside-files lifts this)",
                dir.display()
            )
        };
        let relative = Path::new(&decoded);
        if relative.is_absolute() && !self.options.allow_outside_files {
            return Err(outside("is an absolute path"));
        }
        let path = dir.join(relative);
        let real = path.canonicalize().map_err(|e| format!("{what}: cannot read {}: {e}", path.display()))?;
        if !self.options.allow_outside_files {
            let real_dir =
                dir.canonicalize().map_err(|e| format!("{what}: cannot read folder {}: {e}", dir.display()))?;
            if !real.starts_with(&real_dir) {
                return Err(outside(&format!("resolves to {}", real.display())));
            }
        }
        Ok(real)
    }
}

/// At most `max_len` bytes of a regular file (devices, pipes and folders are refused, so that
/// `/dev/zero` cannot be read until memory runs out).
pub(super) fn read_regular_file(path: &Path, max_len: u64, what: &str) -> Result<Vec<u8>, String> {
    let meta = std::fs::metadata(path).map_err(|e| format!("{what}: cannot read {}: {e}", path.display()))?;
    if !meta.is_file() {
        return Err(format!("{what}: {} is not a regular file; refused", path.display()));
    }
    let file = std::fs::File::open(path).map_err(|e| format!("{what}: cannot read {}: {e}", path.display()))?;
    let mut out = Vec::with_capacity(meta.len().min(max_len) as usize);
    file.take(max_len).read_to_end(&mut out).map_err(|e| format!("{what}: cannot read {}: {e}", path.display()))?;
    Ok(out)
}

/// `http` of `http://…`: an RFC 3986 scheme (a letter, then letters, digits, `+-.`) before
/// `:`. A one-letter scheme is a Windows drive (`C:`), treated as a path.
fn uri_scheme(uri: &str) -> Option<&str> {
    let (scheme, _) = uri.split_once(':')?;
    let mut chars = scheme.chars();
    let first = chars.next()?;
    (first.is_ascii_alphabetic()
        && scheme.len() > 1
        && chars.all(|c| c.is_ascii_alphanumeric() || matches!(c, '+' | '-' | '.')))
    .then_some(scheme)
}

pub(super) fn base64_decode(s: &str) -> Option<Vec<u8>> {
    fn val(c: u8) -> Option<u32> {
        Some(match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' | b'-' => 62,
            b'/' | b'_' => 63,
            _ => return None,
        } as u32)
    }
    let bytes: Vec<u8> = s.bytes().filter(|c| !c.is_ascii_whitespace() && *c != b'=').collect();
    let mut out = Vec::with_capacity(bytes.len() * 3 / 4);
    for chunk in bytes.chunks(4) {
        let mut acc = 0u32;
        for (i, &c) in chunk.iter().enumerate() {
            acc |= val(c)? << (18 - 6 * i);
        }
        match chunk.len() {
            4 => out.extend_from_slice(&[(acc >> 16) as u8, (acc >> 8) as u8, acc as u8]),
            3 => out.extend_from_slice(&[(acc >> 16) as u8, (acc >> 8) as u8]),
            2 => out.push((acc >> 16) as u8),
            _ => return None,
        }
    }
    Some(out)
}

fn percent_decode_bytes(s: &str) -> Vec<u8> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        let hex = |c: u8| (c as char).to_digit(16);
        if b[i] == b'%'
            && i + 2 < b.len()
            && let (Some(h), Some(l)) = (hex(b[i + 1]), hex(b[i + 2]))
        {
            out.push((h * 16 + l) as u8);
            i += 3;
            continue;
        }
        out.push(b[i]);
        i += 1;
    }
    out
}

pub(super) fn percent_decode(s: &str) -> String {
    String::from_utf8_lossy(&percent_decode_bytes(s)).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_round_trips_known_values() {
        assert_eq!(base64_decode("aGVsbG8=").unwrap(), b"hello");
        assert_eq!(base64_decode("aGVsbG8hIQ==").unwrap(), b"hello!!");
        assert!(base64_decode("a$bc").is_none());
    }

    #[test]
    fn percent_decoding_handles_spaces() {
        assert_eq!(percent_decode("my%20file.bin"), "my file.bin");
        assert_eq!(percent_decode("100%"), "100%");
        assert_eq!(percent_decode("%4"), "%4");
        assert_eq!(percent_decode_bytes("%00%ff"), [0, 255]);
    }

    #[test]
    fn schemes_are_told_from_paths() {
        assert_eq!(uri_scheme("http://example.com/a.bin"), Some("http"));
        assert_eq!(uri_scheme("s3+x.y-z:a"), Some("s3+x.y-z"));
        assert_eq!(uri_scheme("C:/models/a.bin"), None);
        assert_eq!(uri_scheme("a.bin"), None);
        assert_eq!(uri_scheme(":"), None);
        assert_eq!(uri_scheme("1http:x"), None);
    }

    #[test]
    fn data_uris_in_base64_and_percent_encoding() {
        let s = Sources::new(None, ImportOptions::default());
        let (b, mime) =
            s.read("data:application/octet-stream;base64,aGVsbG8=", Limit::Prefix(100), "buffer 0").unwrap();
        assert_eq!((b.as_slice(), mime.as_deref()), (&b"hello"[..], Some("application/octet-stream")));
        let (b, mime) = s.read("data:application/gltf-buffer,%01%02ab", Limit::Prefix(100), "buffer 0").unwrap();
        assert_eq!((b.as_slice(), mime.as_deref()), (&[1u8, 2, b'a', b'b'][..], Some("application/gltf-buffer")));
        assert!(
            matches!(s.read("http://x/y.bin", Limit::Prefix(100), "buffer 0"), Err(Unread::NotFetched(m)) if m.contains("not fetched"))
        );
    }
}
