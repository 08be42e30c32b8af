//! The Springs section of the left panel: the spring bones on or off, gravity and
//! stiffness scales, a gusting wind, the colliders drawn, and "shake" (the character's root
//! swung sideways for a moment, to see the follow-through). The viewer's spring step
//! (`viewer::springs`) reads it.

use glam::Vec3;

/// What the Springs section edits.
#[derive(Clone, Debug, PartialEq)]
pub struct SpringPanel {
    pub gravity_scale: f32,
    pub stiffness_scale: f32,
    /// The wind's direction (normalized when used), strength (the gravity term's units) and
    /// gust frequency (Hz; 0: steady).
    pub wind_dir: Vec3,
    pub wind_strength: f32,
    pub gust_hz: f32,
    pub show_colliders: bool,
    /// "shake" clicked: the viewer starts a shake and clears it.
    pub shake_requested: bool,
    /// The shake's sideways amplitude (metres).
    pub shake_amplitude: f32,
}

impl Default for SpringPanel {
    fn default() -> Self {
        Self {
            gravity_scale: 1.0,
            stiffness_scale: 1.0,
            wind_dir: Vec3::X,
            wind_strength: 0.0,
            gust_hz: 0.5,
            show_colliders: false,
            shake_requested: false,
            shake_amplitude: 0.15,
        }
    }
}

impl SpringPanel {
    /// The wind at `t` seconds of the springs' clock: the direction times the strength,
    /// gusting between half and the whole of it, `strength·(0.75 + 0.25·sin 2π·f·t)`.
    pub fn wind_at(&self, t: f64) -> Vec3 {
        let dir = self.wind_dir.normalize_or_zero();
        let gust = if self.gust_hz > 0.0 {
            0.75 + 0.25 * (std::f64::consts::TAU * self.gust_hz as f64 * t).sin()
        } else {
            1.0
        };
        dir * (self.wind_strength * gust as f32)
    }
}

/// The section (shown when the model has `joints` spring joints): `on` is the panel's
/// spring switch; where its header and switch are drawn goes into `rects` (the window log).
pub fn springs_section(
    ui: &mut egui::Ui,
    on: &mut bool,
    joints: usize,
    panel: &mut SpringPanel,
    rects: &mut Vec<(String, egui::Rect)>,
) {
    let header =
        egui::CollapsingHeader::new(egui::RichText::new("Springs").strong()).id_salt("springs").show(ui, |ui| {
            let r = ui
                .checkbox(on, format!("spring bones ({joints} joints)"))
                .on_hover_text("VRMC_springBone: hair and tails follow through at a fixed 1/120 s step");
            rects.push(("springs-on".into(), r.rect));
            ui.add(egui::Slider::new(&mut panel.gravity_scale, 0.0..=5.0).text("gravity ×"));
            ui.add(egui::Slider::new(&mut panel.stiffness_scale, 0.0..=5.0).text("stiffness ×"));
            ui.add(egui::Slider::new(&mut panel.wind_strength, 0.0..=5.0).text("wind"))
                .on_hover_text("added to each joint's gravity term, gusting at the frequency below");
            ui.horizontal(|ui| {
                ui.label("toward");
                for (name, d) in [("+X", Vec3::X), ("−X", Vec3::NEG_X), ("+Z", Vec3::Z), ("−Z", Vec3::NEG_Z)] {
                    ui.selectable_value(&mut panel.wind_dir, d, name);
                }
            });
            ui.add(egui::Slider::new(&mut panel.gust_hz, 0.0..=3.0).text("gust Hz"));
            ui.checkbox(&mut panel.show_colliders, "show colliders");
            ui.horizontal(|ui| {
                panel.shake_requested |=
                    ui.button("shake").on_hover_text("swing the root sideways for a moment").clicked();
                ui.add(egui::Slider::new(&mut panel.shake_amplitude, 0.0..=0.5).text("m"));
            });
        });
    rects.push(("springs-header".into(), header.header_response.rect));
}
