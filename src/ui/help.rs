//! The help overlay (`H` or `?`, or the panel's `?` button): every key and mouse action, listed
//! from [`crate::controls`], the table the key handling uses.

use crate::controls::{KEYS, MOUSE};

/// Draws the overlay while `open`; returns the rows it listed (key labels, action) and its
/// rectangle in points, for the window test's log.
pub fn help_overlay(ctx: &egui::Context, open: &mut bool) -> Option<(Vec<(String, String)>, egui::Rect)> {
    if !*open {
        return None;
    }
    let mut rows = Vec::new();
    let response = egui::Window::new("Keys and mouse")
        .open(open)
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::vec2(0.0, 0.0))
        .show(ctx, |ui| {
            egui::Grid::new("help keys").num_columns(2).striped(true).spacing([18.0, 4.0]).show(ui, |ui| {
                for b in KEYS {
                    let keys = b.keys.iter().map(|k| k.label()).collect::<Vec<_>>().join(" / ");
                    ui.label(egui::RichText::new(&keys).monospace().strong());
                    ui.label(b.what);
                    ui.end_row();
                    rows.push((keys, b.what.to_string()));
                }
                for (input, what) in MOUSE {
                    ui.label(egui::RichText::new(*input).strong());
                    ui.label(*what);
                    ui.end_row();
                    rows.push((input.to_string(), what.to_string()));
                }
            });
            ui.add_space(4.0);
            ui.label(egui::RichText::new("H or ? closes this.").weak());
        });
    response.map(|r| (rows, r.response.rect))
}
