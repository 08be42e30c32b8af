//! What the viewer remembers between runs: skinning mode, grid, skeleton, scene mode, the watch
//! switch, the MSAA sample count and the recent files (the last opened first). A small JSON file in the platform's
//! config folder (`SINEW_CONFIG_DIR` overrides it, for tests); a missing or corrupt file gives
//! the defaults with a warning, never a failure.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

/// Recent files kept.
pub const MAX_RECENT: usize = 8;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// "lbs", "dqs" or "split".
    pub skinning: String,
    pub show_grid: bool,
    pub show_skeleton: bool,
    /// "character", "metaballs" or "both".
    pub scene: String,
    pub watch: bool,
    /// MSAA samples per pixel (1, 4, or 8 where the adapter has it).
    pub msaa: u32,
    /// Most recent first; the first is the last file opened.
    pub recent: Vec<PathBuf>,
    /// "neutral", "aces" or "none".
    pub tonemap: String,
    /// Exposure in EV.
    pub exposure: f32,
    pub clay: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            skinning: "lbs".into(),
            show_grid: true,
            show_skeleton: false,
            scene: "character".into(),
            watch: false,
            msaa: crate::render::gpu::DEFAULT_MSAA,
            recent: Vec::new(),
            tonemap: "neutral".into(),
            exposure: 0.0,
            clay: false,
        }
    }
}

/// Where the settings live: `$SINEW_CONFIG_DIR/settings.json`, else the platform's config
/// folder for sinew (for example `~/.config/sinew/settings.json` on Linux).
pub fn path() -> Option<PathBuf> {
    if let Some(dir) = std::env::var_os("SINEW_CONFIG_DIR") {
        return Some(PathBuf::from(dir).join("settings.json"));
    }
    directories::ProjectDirs::from("", "", "sinew").map(|d| d.config_dir().join("settings.json"))
}

impl Settings {
    /// Reads `file`: the defaults and a warning when it is missing (no warning), unreadable or
    /// not valid settings.
    pub fn load(file: &Path) -> (Self, Option<String>) {
        match std::fs::read(file) {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => (Self::default(), None),
            Err(e) => (Self::default(), Some(format!("cannot read settings {}: {e}; using defaults", file.display()))),
            Ok(bytes) => match serde_json::from_slice::<Settings>(&bytes) {
                Ok(s) => (s, None),
                Err(e) => {
                    (Self::default(), Some(format!("settings {} are not valid ({e}); using defaults", file.display())))
                }
            },
        }
    }

    /// Writes `file` (and its folder), replacing it in one step so a crash never leaves half
    /// a file.
    pub fn save(&self, file: &Path) -> Result<(), String> {
        if let Some(dir) = file.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        let tmp = file.with_extension("json.tmp");
        let text = serde_json::to_string_pretty(self).map_err(|e| e.to_string())?;
        std::fs::write(&tmp, text).map_err(|e| format!("{}: {e}", tmp.display()))?;
        std::fs::rename(&tmp, file).map_err(|e| format!("{}: {e}", file.display()))
    }

    /// Puts `file` first in the recent list.
    pub fn opened(&mut self, file: &Path) {
        let file = file.canonicalize().unwrap_or_else(|_| file.to_path_buf());
        self.recent.retain(|f| *f != file);
        self.recent.insert(0, file);
        self.recent.truncate(MAX_RECENT);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settings_round_trip_and_bad_files_give_defaults() {
        let dir = std::env::temp_dir().join(format!("sinew-settings-{}", std::process::id()));
        let file = dir.join("settings.json");
        let _ = std::fs::remove_file(&file);
        assert_eq!(Settings::load(&file), (Settings::default(), None), "missing: defaults, quietly");
        let mut s = Settings { skinning: "dqs".into(), show_grid: false, msaa: 1, ..Settings::default() };
        for k in 0..10 {
            s.opened(Path::new(&format!("/tmp/m{k}.glb")));
        }
        s.opened(Path::new("/tmp/m3.glb"));
        assert_eq!(s.recent.len(), MAX_RECENT);
        assert_eq!(s.recent[0], Path::new("/tmp/m3.glb"));
        s.save(&file).unwrap();
        assert_eq!(Settings::load(&file).0, s);
        std::fs::write(&file, b"{ not json").unwrap();
        let (loaded, warning) = Settings::load(&file);
        assert_eq!(loaded, Settings::default());
        assert!(warning.unwrap().contains("not valid"));
        // Fields from an older or newer version: what is known is kept.
        std::fs::write(&file, br#"{ "skinning": "split", "future": 1 }"#).unwrap();
        assert_eq!(Settings::load(&file).0.skinning, "split");
    }
}
