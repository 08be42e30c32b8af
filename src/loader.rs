//! Loading a model on a worker thread, so the window keeps drawing the current one meanwhile.
//! One load at a time: starting another (or cancelling) makes the running one's result be
//! dropped when it arrives.

use std::path::PathBuf;
use std::sync::mpsc::{Receiver, Sender, channel};
use std::time::Instant;

use crate::model::Model;
use crate::scene::{ImportError, ImportOptions};

/// What to do with a model once it is loaded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LoadKind {
    /// A new file: framed afresh.
    Open,
    /// The same file changed on disk (`--watch`): camera, clip and time stay.
    Reload,
}

/// A finished load.
pub struct Loaded {
    pub path: PathBuf,
    pub kind: LoadKind,
    /// The model and its rig check (run here too: it takes as long as the load on big files).
    pub result: Result<(Model, Vec<crate::check::Finding>), ImportError>,
    pub seconds: f32,
}

/// The running load, as the panel shows it.
#[derive(Clone, Debug)]
pub struct Pending {
    pub path: PathBuf,
    pub kind: LoadKind,
    pub since: Instant,
}

pub struct Loader {
    tx: Sender<(u64, Loaded)>,
    rx: Receiver<(u64, Loaded)>,
    /// The load whose result is wanted (others are dropped).
    generation: u64,
    pub pending: Option<Pending>,
}

impl Default for Loader {
    fn default() -> Self {
        let (tx, rx) = channel();
        Self { tx, rx, generation: 0, pending: None }
    }
}

impl Loader {
    /// Starts loading `path` on a worker thread (any running load is abandoned).
    pub fn start(&mut self, path: PathBuf, kind: LoadKind, options: ImportOptions) {
        self.generation += 1;
        let (generation, tx, file) = (self.generation, self.tx.clone(), path.clone());
        let since = Instant::now();
        std::thread::spawn(move || {
            let result = Model::load_with(&file, options).map(|m| {
                let findings = crate::check::check(&m.scene, crate::check::Options::default());
                (m, findings)
            });
            let seconds = since.elapsed().as_secs_f32();
            // The viewer may be gone or want another file by now: both are fine.
            let _ = tx.send((generation, Loaded { path: file, kind, result, seconds }));
        });
        self.pending = Some(Pending { path, kind, since });
    }

    /// Abandons the running load (its result will be dropped).
    pub fn cancel(&mut self) {
        self.generation += 1;
        self.pending = None;
    }

    /// The wanted load, once it has finished.
    pub fn poll(&mut self) -> Option<Loaded> {
        while let Ok((generation, loaded)) = self.rx.try_recv() {
            if generation == self.generation && self.pending.is_some() {
                self.pending = None;
                return Some(loaded);
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_load_arrives_and_a_cancelled_one_does_not() {
        let file = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets").join(crate::assets::TWIST_MODEL);
        let mut l = Loader::default();
        l.start(file.clone(), LoadKind::Open, ImportOptions::default());
        l.cancel();
        l.start(file.clone(), LoadKind::Reload, ImportOptions::default());
        let t0 = Instant::now();
        let loaded = loop {
            if let Some(x) = l.poll() {
                break x;
            }
            assert!(t0.elapsed().as_secs() < 30, "no result");
            std::thread::sleep(std::time::Duration::from_millis(5));
        };
        assert_eq!(loaded.kind, LoadKind::Reload, "the cancelled Open never arrives");
        assert!(loaded.result.is_ok() && l.pending.is_none());
        std::thread::sleep(std::time::Duration::from_millis(200));
        assert!(l.poll().is_none(), "the cancelled load's result was dropped");
    }
}
