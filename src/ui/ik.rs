//! The IK panel (right side, shown while "inverse kinematics" is ticked in the left panel):
//! the goals found from joint names (hands, feet, head) or added by picking a joint, each
//! with enabled, weight, pin/release and its remaining error; the look-at goal; the solver
//! and its settings. What it edits is plain data ([`IkPanel`]); the viewer's IK step
//! (`viewer::ik`) solves it each frame and writes the errors back.

use glam::Vec3;

use crate::ik::layer::{IkSettings, Solver};

/// One position goal: node `node`'s origin pulled to `target`.
#[derive(Clone, Debug, PartialEq)]
pub struct GoalEntry {
    pub node: usize,
    pub name: String,
    /// What it was found as ("left hand" …), or "picked".
    pub role: String,
    pub enabled: bool,
    pub weight: f32,
    /// Pinned: the goal stays at `target` (world). Released: it follows the clip (the handle
    /// sits where the clip puts the joint) and the solve leaves the limb alone.
    pub pinned: bool,
    pub target: Vec3,
    /// The joint's remaining distance from the goal after the solve (world units); None
    /// while it follows the clip.
    pub error: Option<f32>,
}

/// The look-at goal: the head (spread over neck and spine) turned toward `target`.
#[derive(Clone, Debug, PartialEq)]
pub struct LookGoal {
    /// The head node, when the model has one (found by name).
    pub head: Option<usize>,
    pub enabled: bool,
    pub weight: f32,
    pub pinned: bool,
    pub target: Vec3,
    /// The angle left between the head's forward axis and the target, degrees.
    pub error_deg: Option<f32>,
}

impl Default for LookGoal {
    fn default() -> Self {
        Self { head: None, enabled: true, weight: 1.0, pinned: false, target: Vec3::ZERO, error_deg: None }
    }
}

/// What the IK panel edits.
#[derive(Clone, Debug, PartialEq)]
pub struct IkPanel {
    /// The panel is shown, and with it the handles in the 3D view.
    pub open: bool,
    pub goals: Vec<GoalEntry>,
    pub look: LookGoal,
    pub solver: Solver,
    pub settings: IkSettings,
    /// Joints that end a limb (node, name), offered by "add goal…".
    pub candidates: Vec<(usize, String)>,
    /// The next click in the 3D view near a joint adds it as a goal.
    pub picking: bool,
    /// What the last solve or pick said (an error, a refused joint).
    pub note: Option<String>,
    /// Where the panel's controls were drawn (points), for the window tests' log.
    pub widget_rects: Vec<(String, egui::Rect)>,
}

impl Default for IkPanel {
    fn default() -> Self {
        Self {
            open: false,
            goals: Vec::new(),
            look: LookGoal::default(),
            solver: Solver::TwoBone,
            settings: IkSettings::default(),
            candidates: Vec::new(),
            picking: false,
            note: None,
            widget_rects: Vec::new(),
        }
    }
}

impl IkPanel {
    /// Adds node `node` as a goal (released, so it follows the clip until dragged or
    /// pinned); false when it is one already.
    pub fn add_goal(&mut self, node: usize, name: &str, role: &str) -> bool {
        if self.goals.iter().any(|g| g.node == node) {
            return false;
        }
        self.goals.push(GoalEntry {
            node,
            name: name.to_string(),
            role: role.to_string(),
            enabled: true,
            weight: 1.0,
            pinned: false,
            target: Vec3::ZERO,
            error: None,
        });
        true
    }

    /// Whether any goal (or the look-at) is pinned and enabled: the solve has work to do.
    pub fn any_active(&self) -> bool {
        self.goals.iter().any(|g| g.enabled && g.pinned && g.weight > 0.0)
            || (self.look.head.is_some() && self.look.enabled && self.look.pinned && self.look.weight > 0.0)
    }
}

const SOLVERS: [(Solver, &str, &str); 4] = [
    (Solver::TwoBone, "two-bone", "analytic, per limb: law of cosines, pole from the clip's bend"),
    (Solver::Ccd, "CCD", "cyclic coordinate descent on each limb's chain"),
    (Solver::Fabrik, "FABRIK", "forward and backward reaching on each limb's chain"),
    (Solver::Dls, "DLS", "all goals at once: damped least squares, staying near the clip"),
];

/// The left panel's switch for the IK panel.
pub fn ik_toggle(ui: &mut egui::Ui, panel: &mut IkPanel) {
    let r = ui
        .checkbox(&mut panel.open, "inverse kinematics")
        .on_hover_text("the IK panel, and a handle in the view for each goal: drag one to move the goal");
    panel.widget_rects.retain(|(n, _)| n != "ik-open");
    panel.widget_rects.push(("ik-open".into(), r.rect));
}

/// The IK panel on the right, when open.
pub fn ik_panel(ui: &mut egui::Ui, panel: &mut IkPanel) {
    if !panel.open {
        return;
    }
    egui::Panel::right("ik").default_size(250.0).show(ui, |ui| {
        ui.heading("Inverse kinematics");
        ui.label(
            egui::RichText::new("drag a handle: the goal moves in the plane facing you (Shift: toward or away)")
                .small(),
        );
        ui.separator();
        solver_section(ui, panel);
        ui.separator();
        egui::ScrollArea::vertical().max_height(420.0).show(ui, |ui| goals_section(ui, panel));
        ui.separator();
        add_section(ui, panel);
        if let Some(n) = &panel.note {
            ui.label(egui::RichText::new(n).small().color(egui::Color32::from_rgb(240, 150, 80)));
        }
    });
}

/// The solver and its settings.
fn solver_section(ui: &mut egui::Ui, panel: &mut IkPanel) {
    ui.horizontal_wrapped(|ui| {
        for (s, label, hover) in SOLVERS {
            ui.selectable_value(&mut panel.solver, s, label).on_hover_text(hover);
        }
    });
    let st = &mut panel.settings;
    match panel.solver {
        Solver::TwoBone => {
            ui.add(egui::Slider::new(&mut st.soften, 0.5..=1.0).text("soften").fixed_decimals(2))
                .on_hover_text("softening starts at this share of the limb's reach (1: none)");
            let mut deg = st.twist.to_degrees();
            ui.add(egui::Slider::new(&mut deg, -180.0..=180.0).text("pole twist °").fixed_decimals(0))
                .on_hover_text("turns the bend plane (the pole) about the start→goal line");
            st.twist = deg.to_radians();
        }
        _ => {
            ui.add(egui::Slider::new(&mut st.iterations, 1..=256).logarithmic(true).text("iterations"));
            let what = if panel.solver == Solver::Dls { "tolerance (world)" } else { "tolerance (× length)" };
            ui.add(egui::Slider::new(&mut st.tolerance, 1e-7..=1e-2).logarithmic(true).text(what));
            if panel.solver == Solver::Dls {
                ui.add(egui::Slider::new(&mut st.damping, 1e-6..=1.0).logarithmic(true).text("damping μ"))
                    .on_hover_text("the first Levenberg–Marquardt damping; it adapts from there");
            }
        }
    }
    if ui.small_button("default settings").clicked() {
        *st = IkSettings::default();
    }
}

/// One row per goal: enabled, name, weight, pin/release, the remaining error.
fn goals_section(ui: &mut egui::Ui, panel: &mut IkPanel) {
    if panel.goals.is_empty() && panel.look.head.is_none() {
        ui.label("no hands, feet or head found by name: add a goal below");
    }
    let mut remove = None;
    for (i, g) in panel.goals.iter_mut().enumerate() {
        ui.horizontal(|ui| {
            ui.checkbox(&mut g.enabled, "").on_hover_text("solve this goal");
            ui.label(egui::RichText::new(&g.name).strong()).on_hover_text(&g.role);
            if ui.small_button("×").on_hover_text("remove the goal").clicked() {
                remove = Some(i);
            }
        });
        ui.horizontal(|ui| {
            ui.add(egui::Slider::new(&mut g.weight, 0.0..=1.0).text("w").fixed_decimals(2));
            let pin = ui.small_button(if g.pinned { "release" } else { "pin" });
            let pin = pin.on_hover_text(if g.pinned { "follow the clip again" } else { "hold it where it is now" });
            panel.widget_rects.retain(|(n, _)| *n != format!("ik-pin-{}", g.name));
            panel.widget_rects.push((format!("ik-pin-{}", g.name), pin.rect));
            if pin.clicked() {
                g.pinned ^= true;
            }
        });
        ui.label(egui::RichText::new(error_text(g)).small());
    }
    if let Some(i) = remove {
        panel.goals.remove(i);
    }
    if panel.look.head.is_some() {
        let l = &mut panel.look;
        ui.horizontal(|ui| {
            ui.checkbox(&mut l.enabled, "");
            ui.label(egui::RichText::new("look-at").strong()).on_hover_text("the head, spread over neck and spine");
        });
        ui.horizontal(|ui| {
            ui.add(egui::Slider::new(&mut l.weight, 0.0..=1.0).text("w").fixed_decimals(2));
            if ui.small_button(if l.pinned { "release" } else { "pin" }).clicked() {
                l.pinned ^= true;
            }
        });
        let text = match l.error_deg {
            Some(e) if l.pinned => format!("{e:.2}° off the target"),
            _ => "follows the clip: drag its handle".into(),
        };
        ui.label(egui::RichText::new(text).small());
    }
    if panel.goals.iter().any(|g| g.pinned) && ui.button("release all").clicked() {
        panel.goals.iter_mut().for_each(|g| g.pinned = false);
        panel.look.pinned = false;
    }
}

/// "follows the clip", or the remaining distance (in mm, the scene's unit being the metre).
pub fn error_text(g: &GoalEntry) -> String {
    match g.error {
        Some(e) if g.pinned && g.enabled => format!("{:.2} mm from the goal", e * 1000.0),
        _ if g.pinned => "pinned, not solved (disabled)".into(),
        _ => "follows the clip: drag its handle".into(),
    }
}

/// "add goal…" from the limb ends, or by clicking near a joint in the view.
fn add_section(ui: &mut egui::Ui, panel: &mut IkPanel) {
    let mut chosen = None;
    ui.horizontal(|ui| {
        egui::ComboBox::from_id_salt("ik-add").selected_text("add goal…").width(130.0).show_ui(ui, |ui| {
            for (node, name) in &panel.candidates {
                if !panel.goals.iter().any(|g| g.node == *node) && ui.selectable_label(false, name).clicked() {
                    chosen = Some((*node, name.clone()));
                }
            }
        });
        ui.toggle_value(&mut panel.picking, "pick in view")
            .on_hover_text("the next click near a joint in the 3D view adds it as a goal");
    });
    if let Some((node, name)) = chosen {
        panel.add_goal(node, &name, "picked");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(panel: &mut IkPanel, events: Vec<egui::Event>, ctx: &egui::Context) {
        let raw = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1280.0, 800.0))),
            events,
            ..Default::default()
        };
        let _ = ctx.run_ui(raw, |ui| {
            egui::Panel::left("l").show(ui, |ui| ik_toggle(ui, panel));
            ik_panel(ui, panel);
        });
    }

    /// The panel draws, and its pin button (found where it logged it) pins and releases the
    /// goal; a closed panel draws nothing of itself.
    #[test]
    fn pin_button_pins_and_releases() {
        let mut panel = IkPanel { open: true, ..Default::default() };
        assert!(panel.add_goal(3, "hand.R", "right hand"));
        assert!(!panel.add_goal(3, "hand.R", "right hand"), "a goal once only");
        let ctx = egui::Context::default();
        run(&mut panel, vec![], &ctx);
        run(&mut panel, vec![], &ctx);
        let pin = panel.widget_rects.iter().find(|(n, _)| n == "ik-pin-hand.R").map(|r| r.1).expect("pin drawn");
        let at = pin.center();
        let click = |pressed| egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: Default::default(),
        };
        for expect in [true, false] {
            run(&mut panel, vec![egui::Event::PointerMoved(at)], &ctx);
            run(&mut panel, vec![click(true), click(false)], &ctx);
            assert_eq!(panel.goals[0].pinned, expect);
        }
        assert!(!panel.any_active());
        panel.goals[0].pinned = true;
        assert!(panel.any_active());
        panel.goals[0].weight = 0.0;
        assert!(!panel.any_active(), "a goal of weight 0 asks nothing");
    }

    #[test]
    fn error_text_says_what_the_goal_does() {
        let mut g = GoalEntry {
            node: 0,
            name: "foot.L".into(),
            role: "left foot".into(),
            enabled: true,
            weight: 1.0,
            pinned: false,
            target: Vec3::ZERO,
            error: Some(0.0021),
        };
        assert!(error_text(&g).starts_with("follows the clip"));
        g.pinned = true;
        assert_eq!(error_text(&g), "2.10 mm from the goal");
    }
}
