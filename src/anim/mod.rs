//! Algorithms over keyframe animation: sampling ([`sample`]), local-to-global and joint
//! matrices ([`pose`]), clip layers ([`blend`]), Euler angles ([`euler`]) and every rotation
//! blend side by side ([`rotation_lab`]). The clips themselves are plain scene data
//! ([`crate::scene::clip`]).

pub mod bench;
pub mod blend;
pub mod euler;
pub mod pose;
pub mod rotation_lab;
pub mod sample;
pub mod spacing;

// Clips are scene data (src/scene/clip.rs); the algorithms here work on them.
pub use crate::scene::clip::{Clip, Interpolation, Keys, Property, Track};

/// For unit tests: `../shared/samples/gltf/NAME`, which CI has. When it is missing a test
/// fails on CI (`CI` set, not `false`/`0`) and elsewhere gets `None` with a note saying what
/// it skipped.
#[cfg(test)]
pub(crate) fn shared_sample(name: &str, skipped: &str) -> Option<std::path::PathBuf> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/samples/gltf").join(name);
    if path.exists() {
        return Some(path);
    }
    let ci = std::env::var_os("CI").is_some_and(|v| !v.is_empty() && v != "false" && v != "0");
    assert!(!ci, "CI is set but {} is missing ({skipped} needs it)", path.display());
    eprintln!("note: {} missing; skipped {skipped}", path.display());
    None
}
