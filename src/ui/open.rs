//! sinew's own "Open file" window, for where the native dialog is unavailable (no desktop
//! portal, e.g. a bare X server): a path field (Enter opens a file, or enters a folder), the
//! current folder's sub-folders and `.gltf`/`.glb` files to click, and why the native dialog
//! did not show.

use std::path::{Path, PathBuf};

use crate::file_dialog::{is_model, list_folder};

/// A folder's listing: its sub-folders and model files, or why it could not be read.
type Listing = Result<(Vec<PathBuf>, Vec<PathBuf>), String>;

/// The window's state.
#[derive(Clone, Debug, Default)]
pub struct OpenDialog {
    pub open: bool,
    /// What the path field holds.
    pub path: String,
    /// The folder listed.
    pub folder: PathBuf,
    /// Why the native dialog is unavailable.
    pub why: String,
    /// A path that could not be opened or listed.
    pub error: Option<String>,
    /// The listing of `folder` (sub-folders, model files), made when the folder changes.
    listing: Option<(PathBuf, Listing)>,
    /// Put the keyboard focus into the path field on the next frame.
    focus_field: bool,
    /// Where the path field and the listing's first rows were last drawn (points).
    pub widget_rects: Vec<(String, egui::Rect)>,
}

impl OpenDialog {
    /// Shows the window on `folder`, saying `why` the native dialog is not used.
    pub fn show(&mut self, folder: PathBuf, why: String) {
        self.path = format!("{}/", folder.display());
        self.folder = folder;
        self.why = why;
        self.error = None;
        self.listing = None;
        self.open = true;
        self.focus_field = true;
    }

    /// Enter in the field, or a click in the listing: a folder is entered, a file is returned
    /// to open.
    fn go(&mut self, path: PathBuf) -> Option<PathBuf> {
        if path.is_dir() {
            self.path = format!("{}/", path.display());
            self.folder = path;
            self.error = None;
            self.focus_field = true;
            None
        } else if path.is_file() {
            self.open = false;
            Some(path)
        } else {
            self.error = Some(format!("{} does not exist", path.display()));
            None
        }
    }
}

/// The field's text as a path: `~/` is the home folder, a relative path is under the folder
/// shown.
fn resolve(text: &str, folder: &Path) -> PathBuf {
    let t = text.trim();
    let p = match t.strip_prefix("~/") {
        Some(rest) => std::env::var_os("HOME").map_or_else(|| PathBuf::from(t), |h| PathBuf::from(h).join(rest)),
        None => PathBuf::from(t),
    };
    if p.is_absolute() { p } else { folder.join(p) }
}

/// Draws the window while it is open; returns the file to open when one was chosen.
pub fn open_window(ctx: &egui::Context, state: &mut OpenDialog) -> Option<PathBuf> {
    if !state.open {
        return None;
    }
    state.widget_rects.clear();
    if state.listing.as_ref().is_none_or(|(f, _)| *f != state.folder) {
        state.listing = Some((state.folder.clone(), list_folder(&state.folder)));
    }
    let mut chosen: Option<PathBuf> = None;
    let mut open = true;
    egui::Window::new("Open file")
        .open(&mut open)
        .collapsible(false)
        .resizable(false)
        .default_width(460.0)
        .anchor(egui::Align2::CENTER_CENTER, egui::vec2(0.0, 0.0))
        .show(ctx, |ui| {
            ui.label(
                egui::RichText::new(format!("The native file dialog is unavailable: {}.", state.why))
                    .color(egui::Color32::from_rgb(240, 200, 90)),
            );
            ui.label("Type a path and press Enter, or pick a file below.");
            let field = ui
                .add(egui::TextEdit::singleline(&mut state.path).desired_width(440.0).hint_text("/path/to/model.glb"));
            state.widget_rects.push(("open-path".into(), field.rect));
            if std::mem::take(&mut state.focus_field) {
                field.request_focus();
            }
            if field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
                let p = resolve(&state.path, &state.folder);
                chosen = chosen.take().or_else(|| state.go(p));
            }
            if let Some(e) = &state.error {
                ui.colored_label(egui::Color32::from_rgb(240, 90, 80), e);
            }
            ui.separator();
            ui.label(egui::RichText::new(state.folder.display().to_string()).small().weak());
            let mut clicked: Option<PathBuf> = None;
            egui::ScrollArea::vertical().max_height(260.0).show(ui, |ui| {
                if let Some(parent) = state.folder.parent()
                    && ui.selectable_label(false, "../").clicked()
                {
                    clicked = Some(parent.to_path_buf());
                }
                match state.listing.as_ref().map(|(_, l)| l) {
                    Some(Ok((dirs, files))) => {
                        for d in dirs {
                            let name = d.file_name().map_or_else(String::new, |n| n.to_string_lossy().into_owned());
                            if ui.selectable_label(false, format!("{name}/")).clicked() {
                                clicked = Some(d.clone());
                            }
                        }
                        for f in files.iter().filter(|f| is_model(f)) {
                            let name = f.file_name().map_or_else(String::new, |n| n.to_string_lossy().into_owned());
                            let r = ui.selectable_label(false, &name);
                            state.widget_rects.push((format!("open-file {name}"), r.rect));
                            if r.clicked() {
                                clicked = Some(f.clone());
                            }
                        }
                        if dirs.is_empty() && files.is_empty() {
                            ui.label(egui::RichText::new("no folders or .gltf/.glb files here").weak());
                        }
                    }
                    Some(Err(e)) => {
                        ui.colored_label(egui::Color32::from_rgb(240, 90, 80), e);
                    }
                    None => {}
                }
            });
            if let Some(p) = clicked {
                chosen = chosen.take().or_else(|| state.go(p));
            }
        });
    if !open {
        state.open = false;
    }
    chosen
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_resolve_against_the_folder_and_folders_are_entered() {
        let folder = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        assert_eq!(resolve("assets/twist.glb", &folder), folder.join("assets/twist.glb"));
        assert_eq!(resolve(" /tmp/x.glb ", &folder), PathBuf::from("/tmp/x.glb"));
        let mut d = OpenDialog::default();
        d.show(folder.clone(), "test".into());
        assert!(d.go(folder.join("assets")).is_none(), "a folder is entered");
        assert_eq!(d.folder, folder.join("assets"));
        let file = folder.join("assets").join(crate::assets::TWIST_MODEL);
        assert_eq!(d.go(file.clone()), Some(file));
        assert!(!d.open, "choosing a file closes the window");
        d.show(folder.clone(), "test".into());
        assert!(d.go(folder.join("no-such.glb")).is_none());
        assert!(d.error.as_ref().unwrap().contains("does not exist"));
    }

    /// The window draws its field and lists the assets folder's models.
    #[test]
    fn the_window_lists_the_folder() {
        let mut d = OpenDialog::default();
        d.show(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets"), "no portal".into());
        let ctx = egui::Context::default();
        for _ in 0..2 {
            let raw = egui::RawInput {
                screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1280.0, 800.0))),
                ..Default::default()
            };
            let _ = ctx.run_ui(raw, |ui| {
                let _ = open_window(ui.ctx(), &mut d);
            });
        }
        let names: Vec<&str> = d.widget_rects.iter().map(|(n, _)| n.as_str()).collect();
        assert!(names.contains(&"open-path"), "{names:?}");
        assert!(names.contains(&format!("open-file {}", crate::assets::TWIST_MODEL).as_str()), "{names:?}");
    }
}
