//! The GLB container (glTF 2.0 §4.4): a 12-byte header, a JSON chunk, an optional BIN chunk.
//!
//! Read here rather than by the `gltf` crate so that each fault gets its own message, and so
//! that what the spec tolerates (bytes after the stated length, unknown chunks) loads with a
//! warning.

const MAGIC: &[u8; 4] = b"glTF";
const CHUNK_JSON: u32 = 0x4E4F_534A;
const CHUNK_BIN: u32 = 0x004E_4942;

/// The chunks of a GLB file.
#[derive(Debug)]
pub(super) struct Glb<'a> {
    pub json: &'a [u8],
    pub bin: Option<&'a [u8]>,
    pub warnings: Vec<String>,
}

/// Whether `bytes` start like a GLB file.
pub(super) fn is_glb(bytes: &[u8]) -> bool {
    bytes.starts_with(MAGIC)
}

fn u32_at(b: &[u8], at: usize) -> Option<u32> {
    Some(u32::from_le_bytes(b.get(at..at + 4)?.try_into().ok()?))
}

/// Splits a GLB file into its chunks; the error names the fault and its byte offset.
pub(super) fn parse(bytes: &[u8]) -> Result<Glb<'_>, String> {
    let mut warnings = Vec::new();
    if bytes.len() < 12 {
        return Err(format!("GLB header: the file has {} bytes, a header needs 12", bytes.len()));
    }
    let version = u32_at(bytes, 4).unwrap_or(0);
    if version != 2 {
        return Err(format!("GLB header: version {version} is not 2"));
    }
    let length = u32_at(bytes, 8).unwrap_or(0) as usize;
    if length > bytes.len() {
        return Err(format!("GLB header: length {length} but the file has only {} bytes", bytes.len()));
    }
    if length < 12 {
        return Err(format!("GLB header: length {length} is shorter than the header"));
    }
    if length < bytes.len() {
        warnings.push(format!(
            "GLB header: length {length} but the file has {} bytes; the {} bytes after it are ignored",
            bytes.len(),
            bytes.len() - length
        ));
    }
    let body = &bytes[..length];
    let (mut json, mut bin) = (None, None);
    let mut at = 12;
    let mut chunk = 0;
    while at < body.len() {
        let (Some(len), Some(kind)) = (u32_at(body, at), u32_at(body, at + 4)) else {
            return Err(format!("GLB chunk {chunk} at byte {at}: its 8-byte header runs past the end of the file"));
        };
        let len = len as usize;
        let start = at + 8;
        let Some(data) = start.checked_add(len).and_then(|end| body.get(start..end)) else {
            return Err(format!(
                "GLB chunk {chunk} at byte {at}: length {len} runs past the end of the file ({} bytes)",
                body.len()
            ));
        };
        if !len.is_multiple_of(4) {
            warnings.push(format!("GLB chunk {chunk} at byte {at}: length {len} is not a multiple of 4"));
        }
        match (chunk, kind) {
            (0, CHUNK_JSON) => json = Some(data),
            (0, _) => return Err(format!("GLB chunk 0: type 0x{kind:08X} where the JSON chunk must come first")),
            (_, CHUNK_BIN) if bin.is_none() && chunk == 1 => bin = Some(data),
            (_, CHUNK_BIN | CHUNK_JSON) => {
                warnings.push(format!("GLB chunk {chunk} at byte {at}: a second {} chunk; ignored", chunk_name(kind)))
            }
            // Unknown chunks are allowed and skipped.
            _ => {}
        }
        at = start + len;
        chunk += 1;
    }
    let json = json.ok_or("GLB: the file has no JSON chunk")?;
    if json.is_empty() {
        return Err("GLB chunk 0: the JSON chunk is empty".into());
    }
    Ok(Glb { json, bin, warnings })
}

fn chunk_name(kind: u32) -> &'static str {
    if kind == CHUNK_BIN { "BIN" } else { "JSON" }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chunk(kind: u32, data: &[u8]) -> Vec<u8> {
        [&(data.len() as u32).to_le_bytes()[..], &kind.to_le_bytes(), data].concat()
    }

    fn glb(chunks: &[Vec<u8>], extra: &[u8]) -> Vec<u8> {
        let body: Vec<u8> = chunks.concat();
        let len = (12 + body.len()) as u32;
        [&MAGIC[..], &2u32.to_le_bytes(), &len.to_le_bytes(), &body, extra].concat()
    }

    #[test]
    fn chunks_are_split_and_faults_named() {
        let ok = glb(&[chunk(CHUNK_JSON, b"{}  "), chunk(CHUNK_BIN, &[1, 2, 3, 4])], &[]);
        let g = parse(&ok).unwrap();
        assert_eq!((g.json, g.bin, g.warnings.len()), (&b"{}  "[..], Some(&[1u8, 2, 3, 4][..]), 0));

        let extra = glb(&[chunk(CHUNK_JSON, b"{}  ")], &[0; 8]);
        assert!(parse(&extra).unwrap().warnings[0].contains("the 8 bytes after it are ignored"));

        let two = glb(&[chunk(CHUNK_JSON, b"{}  "), chunk(CHUNK_BIN, &[0; 4]), chunk(CHUNK_BIN, &[0; 4])], &[]);
        assert!(parse(&two).unwrap().warnings[0].contains("chunk 2 at byte 36: a second BIN chunk"));

        let bin_first = glb(&[chunk(CHUNK_BIN, &[0; 4])], &[]);
        assert!(parse(&bin_first).unwrap_err().contains("JSON chunk must come first"));

        let mut cut = ok.clone();
        cut.truncate(30);
        assert!(parse(&cut).unwrap_err().contains("but the file has only 30 bytes"));
        assert!(parse(&ok[..8]).unwrap_err().contains("a header needs 12"));
        let mut short = ok.clone();
        short[12..16].copy_from_slice(&100u32.to_le_bytes());
        assert!(parse(&short).unwrap_err().contains("GLB chunk 0 at byte 12: length 100 runs past the end"));
    }
}
