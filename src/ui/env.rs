//! The Environment section: which environment lights the model (none, the generated studio,
//! or a `.hdr` file: "Open…" or a typed path), its rotation and intensity, and whether it is
//! drawn behind the model. Plain state; the app prefilters when the choice changes.

/// What the Environment section shows and asks for.
#[derive(Clone, Debug, PartialEq)]
pub struct EnvPanel {
    /// "none", "studio" or a `.hdr` path: what the person chose (remembered).
    pub choice: String,
    /// What the renderer holds now (the app sets it after prefiltering); differs from
    /// `choice` while a change is pending.
    pub applied: String,
    /// The path field's text.
    pub path_text: String,
    pub rotate_deg: f32,
    pub intensity: f32,
    pub background: bool,
    /// The "Open…" button was pressed (the app opens the native dialog).
    pub open_requested: bool,
    /// The last load's error, shown under the rows.
    pub error: Option<String>,
}

impl Default for EnvPanel {
    fn default() -> Self {
        Self {
            choice: "none".into(),
            applied: "none".into(),
            path_text: String::new(),
            rotate_deg: 0.0,
            intensity: 1.0,
            background: false,
            open_requested: false,
            error: None,
        }
    }
}

/// The section's rows.
pub fn env_section(ui: &mut egui::Ui, p: &mut EnvPanel) {
    ui.horizontal(|ui| {
        ui.label("Environment");
        ui.selectable_value(&mut p.choice, "none".to_string(), "none");
        ui.selectable_value(&mut p.choice, "studio".to_string(), "studio")
            .on_hover_text("the generated studio: grey sky, floor, three softboxes");
        if ui.button("Open…").on_hover_text("an equirectangular Radiance .hdr").clicked() {
            p.open_requested = true;
        }
    });
    ui.horizontal(|ui| {
        ui.add(egui::TextEdit::singleline(&mut p.path_text).hint_text("path/to/file.hdr").desired_width(150.0));
        if ui.button("Load").clicked() && !p.path_text.trim().is_empty() {
            p.choice = p.path_text.trim().to_string();
        }
    });
    if p.choice != "none" && p.choice != "studio" {
        ui.label(egui::RichText::new(&p.choice).small());
    }
    ui.add(egui::Slider::new(&mut p.rotate_deg, -180.0..=180.0).text("rotation °"));
    ui.add(egui::Slider::new(&mut p.intensity, 0.0..=4.0).text("intensity"));
    ui.checkbox(&mut p.background, "show behind the model");
    if let Some(e) = &p.error {
        ui.label(egui::RichText::new(e).small().color(egui::Color32::YELLOW));
    }
}
