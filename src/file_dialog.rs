//! The native "Open file" dialog (`O`, Ctrl+O, the panel's "Open…" button), run on a thread of
//! its own so the window keeps drawing while it is up, with the answer polled by the event
//! loop and the file handed to the [`crate::loader`].
//!
//! The dialog is `rfd`'s: on Linux it asks the xdg desktop portal over D-Bus (libdbus, loaded
//! at run time) and falls back to `zenity`. Neither exists under a bare X server (Xvfb, CI), and
//! rfd then answers "no file" just as for a cancel. So the viewer first looks whether a portal
//! can be reached at all, and treats a "no file" that comes back faster than a person could
//! cancel as "unavailable": in both cases it shows its own in-app dialog
//! ([`crate::ui::open`]) with the reason.

use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, channel};
use std::time::{Duration, Instant};

/// What the dialog answered.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Pick {
    Chosen(PathBuf),
    Cancelled,
    /// No native dialog here, and why (for the in-app dialog's message).
    Unavailable(String),
}

/// A "no file" answer quicker than this was no person's cancel: the dialog never showed.
const NO_PERSON_IS_THIS_QUICK: Duration = Duration::from_millis(400);

/// Why no native dialog can show here, if that is known before trying: turned off by
/// `SINEW_NO_NATIVE_DIALOG`, or (Linux) neither a D-Bus session bus for the desktop portal
/// nor `zenity`.
pub fn unavailable_reason() -> Option<String> {
    if std::env::var_os("SINEW_NO_NATIVE_DIALOG").is_some() {
        return Some("the native dialog is turned off (SINEW_NO_NATIVE_DIALOG is set)".into());
    }
    if cfg!(all(unix, not(target_vendor = "apple"))) {
        let bus = std::env::var_os("DBUS_SESSION_BUS_ADDRESS").is_some()
            || std::env::var_os("XDG_RUNTIME_DIR").is_some_and(|d| Path::new(&d).join("bus").exists());
        if !bus && !on_path("zenity") {
            return Some(
                "no D-Bus session bus to reach the desktop portal (DBUS_SESSION_BUS_ADDRESS is unset) and no zenity"
                    .into(),
            );
        }
    }
    None
}

fn on_path(program: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|p| std::env::split_paths(&p).any(|d| d.join(program).is_file()))
}

/// Opens the native dialog on a worker thread, starting in `folder`; the answer arrives on
/// the returned channel (at once, as `Unavailable`, when there is no native dialog here).
pub fn pick_model(folder: Option<PathBuf>) -> Receiver<Pick> {
    pick_file("Open a glTF model", ("glTF, VRM", &["gltf", "glb", "vrm"]), folder)
}

/// [`pick_model`] for an environment: a Radiance `.hdr`.
pub fn pick_environment(folder: Option<PathBuf>) -> Receiver<Pick> {
    pick_file("Open an environment (.hdr)", ("Radiance HDR", &["hdr"]), folder)
}

fn pick_file(
    title: &'static str,
    filter: (&'static str, &'static [&'static str]),
    folder: Option<PathBuf>,
) -> Receiver<Pick> {
    let (tx, rx) = channel();
    if let Some(why) = unavailable_reason() {
        let _ = tx.send(Pick::Unavailable(why));
        return rx;
    }
    std::thread::spawn(move || {
        let start = Instant::now();
        let mut dialog =
            rfd::FileDialog::new().set_title(title).add_filter(filter.0, filter.1).add_filter("all files", &["*"]);
        if let Some(f) = folder {
            dialog = dialog.set_directory(f);
        }
        // A panic in the platform code must not take the viewer down: it becomes "unavailable".
        let answer = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| dialog.pick_file()));
        let pick = match answer {
            Ok(Some(p)) => Pick::Chosen(p),
            Ok(None) if start.elapsed() < NO_PERSON_IS_THIS_QUICK => Pick::Unavailable(
                "the desktop portal (org.freedesktop.portal.Desktop) did not answer, and zenity is missing or failed"
                    .into(),
            ),
            Ok(None) => Pick::Cancelled,
            Err(_) => Pick::Unavailable("the native dialog failed".into()),
        };
        let _ = tx.send(pick);
    });
    rx
}

/// What the in-app dialog lists for `folder`: its sub-folders, then its `.gltf`/`.glb` files,
/// each sorted by name (hidden entries left out); an error when the folder cannot be read.
pub fn list_folder(folder: &Path) -> Result<(Vec<PathBuf>, Vec<PathBuf>), String> {
    let entries = std::fs::read_dir(folder).map_err(|e| format!("cannot list {}: {e}", folder.display()))?;
    let (mut dirs, mut files) = (Vec::new(), Vec::new());
    for e in entries.flatten() {
        let path = e.path();
        if e.file_name().to_string_lossy().starts_with('.') {
            continue;
        }
        if path.is_dir() {
            dirs.push(path);
        } else if is_model(&path) {
            files.push(path);
        }
    }
    dirs.sort();
    files.sort();
    Ok((dirs, files))
}

/// Whether `path` is named like a glTF file (a `.vrm` is a GLB with the VRM extensions).
pub fn is_model(path: &Path) -> bool {
    path.extension().is_some_and(|x| ["gltf", "glb", "vrm"].iter().any(|e| x.eq_ignore_ascii_case(e)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_listing_has_folders_then_models() {
        let dir = std::env::temp_dir().join(format!("sinew-list-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("sub")).unwrap();
        std::fs::create_dir_all(dir.join(".hidden")).unwrap();
        for f in ["b.glb", "a.GLTF", "notes.txt", "c.bin", "d.vrm"] {
            std::fs::write(dir.join(f), b"x").unwrap();
        }
        let (dirs, files) = list_folder(&dir).unwrap();
        assert_eq!(dirs, vec![dir.join("sub")]);
        assert_eq!(files, vec![dir.join("a.GLTF"), dir.join("b.glb"), dir.join("d.vrm")]);
        assert!(list_folder(&dir.join("missing")).unwrap_err().contains("cannot list"));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
