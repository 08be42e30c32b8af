//! The Expressions section of the left panel: the VRM's expressions (`VRMC_vrm`
//! `expressions.preset`/`custom`), a weight slider each; the viewer drives their
//! morph-target binds on the shown character (`viewer::expressions`).

/// What the Expressions section edits: one weight (0…1) per expression of the model, in
/// the file's order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ExpressionPanel {
    pub names: Vec<String>,
    pub weights: Vec<f32>,
}

impl ExpressionPanel {
    /// The panel for `vrm`'s expressions, every weight 0.
    pub fn for_vrm(vrm: Option<&crate::scene::vrm::Vrm>) -> Self {
        let names: Vec<String> = vrm.map_or_else(Vec::new, |v| v.expressions.iter().map(|e| e.name.clone()).collect());
        Self { weights: vec![0.0; names.len()], names }
    }
}

/// The section (nothing when the model has no expressions); where its header and sliders
/// are drawn goes into `rects` (the window log: `expression-K` is the K-th slider's rail).
pub fn expressions_section(ui: &mut egui::Ui, panel: &mut ExpressionPanel, rects: &mut Vec<(String, egui::Rect)>) {
    if panel.names.is_empty() {
        return;
    }
    let header = egui::CollapsingHeader::new(egui::RichText::new("Expressions").strong()).id_salt("expressions");
    let header = header.show(ui, |ui| {
        for (k, (name, w)) in panel.names.iter().zip(panel.weights.iter_mut()).enumerate() {
            let r = ui.add(egui::Slider::new(w, 0.0..=1.0).text(name).fixed_decimals(2));
            // The rail is the slider's own width from the left of the widget (its label after).
            let rail = egui::Rect::from_min_size(r.rect.min, egui::vec2(ui.spacing().slider_width, r.rect.height()));
            rects.push((format!("expression-{k}"), rail));
        }
        if ui.small_button("all 0").clicked() {
            panel.weights.iter_mut().for_each(|w| *w = 0.0);
        }
    });
    rects.push(("expressions-header".into(), header.header_response.rect));
}
