//! `--watch`: notices when the open file changes on disk, by polling its size and modification
//! time (no platform watcher needed, and a file replaced by rename is seen too). A change is
//! reported once the file has stayed the same for a moment, so a file still being written is
//! not read half-way.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant, SystemTime};

/// How often the file is looked at, and how long it must stay unchanged before a reload.
pub const POLL: Duration = Duration::from_millis(250);
pub const SETTLE: Duration = Duration::from_millis(300);

type Stamp = Option<(SystemTime, u64)>;

fn stamp(path: &Path) -> Stamp {
    let m = std::fs::metadata(path).ok()?;
    Some((m.modified().ok()?, m.len()))
}

pub struct FileWatch {
    pub path: PathBuf,
    /// What the last load saw.
    loaded: Stamp,
    /// A change seen but not yet settled: its stamp and when it was first seen.
    pending: Option<(Stamp, Instant)>,
    next_poll: Instant,
}

impl FileWatch {
    pub fn new(path: PathBuf) -> Self {
        let loaded = stamp(&path);
        Self { path, loaded, pending: None, next_poll: Instant::now() + POLL }
    }

    /// When to look next.
    pub fn next_poll(&self) -> Instant {
        self.next_poll
    }

    /// Looks at the file if it is time; true when it changed and has settled (then the
    /// caller reloads it, and the new state counts as loaded whether or not it imports).
    pub fn poll(&mut self, now: Instant) -> bool {
        if now < self.next_poll {
            return false;
        }
        self.next_poll = now + POLL;
        let current = stamp(&self.path);
        if current == self.loaded {
            self.pending = None;
            return false;
        }
        match self.pending {
            Some((seen, since)) if seen == current && now.duration_since(since) >= SETTLE => {
                self.loaded = current;
                self.pending = None;
                // A file that vanished (mid-replace) is not reloaded; its return will be.
                current.is_some()
            }
            Some((seen, _)) if seen == current => false,
            _ => {
                self.pending = Some((current, now));
                false
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_change_is_reported_once_after_it_settles() {
        let dir = std::env::temp_dir().join(format!("sinew-watch-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("m.glb");
        std::fs::write(&file, b"one").unwrap();
        let mut w = FileWatch::new(file.clone());
        let t0 = Instant::now();
        assert!(!w.poll(t0 + POLL), "unchanged");
        std::fs::write(&file, b"two, longer").unwrap();
        let t1 = t0 + POLL * 2;
        assert!(!w.poll(t1), "seen, not settled yet");
        assert!(w.poll(t1 + SETTLE + POLL), "settled: reload");
        assert!(!w.poll(t1 + SETTLE + POLL * 3), "reported once");
        std::fs::remove_file(&file).unwrap();
        assert!(
            !w.poll(t1 + SETTLE + POLL * 5) && !w.poll(t1 + SETTLE * 3 + POLL * 7),
            "a missing file is not reloaded"
        );
    }
}
