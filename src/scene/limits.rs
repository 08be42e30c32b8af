//! How much one file may make sinew decode: the caps the importer and the extension decoders
//! (EXT_meshopt_compression) share, kept below both so neither reaches into the other.

/// Most bytes one file may decode into (accessor components counted as 4 bytes each, images
/// as RGBA8), summed over every use: many large accessors, or one accessor used by many
/// primitives, must not exhaust memory even when each read is in bounds.
pub const MAX_DECODED_BYTES: u64 = 1 << 30;
