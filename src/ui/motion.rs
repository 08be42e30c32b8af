//! The Motion section of the left panel: motion trails for chosen joints and onion-skin
//! ghosts around the current frame.

use crate::motion::ghosts::GhostSpec;

/// What the Motion section edits.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MotionView {
    /// Joints (nodes) whose paths are drawn.
    pub trail_nodes: Vec<usize>,
    /// Seconds before and after the current time; 0: the whole clip.
    pub trail_window: f32,
    pub ghosts: GhostSpec,
    /// The spacing and timing chart's window (see [`super::spacing`]).
    pub spacing_open: bool,
    /// The rotation lab's window (interpolation methods side by side, the gimbal).
    pub lab: super::rotation_lab::LabView,
    /// "pick vertex" is on: the next click in the 3D view picks the vertex under the cursor
    /// (see `viewer::vertex_pick`).
    pub picking_vertex: bool,
    /// The skinned-mesh vertex whose path is drawn, skinned as the view shows the mesh.
    pub trail_vertex: Option<crate::motion::trail::VertexRef>,
    /// Where the section's header and its "pick vertex" button were drawn (points), for the
    /// window tests' log.
    pub widget_rects: Vec<(String, egui::Rect)>,
}

/// The section: a joint list to add trails from, the trail window, and the ghosts' count,
/// spacing and "at keys" switch. `joints`: (skin, joint, name) as the weight view lists them;
/// `node_of`: each joint's node.
pub fn motion_section(ui: &mut egui::Ui, view: &mut MotionView, joints: &[(usize, usize, String)], node_of: &[usize]) {
    // Closed at first, so the panel below it keeps its place.
    view.widget_rects.clear();
    let r = egui::CollapsingHeader::new(egui::RichText::new("Motion").strong())
        .id_salt("motion")
        .show(ui, |ui| motion_controls(ui, view, joints, node_of));
    view.widget_rects.insert(0, ("motion-header".into(), r.header_response.rect));
}

/// The vertex trail's row: "pick vertex" (the next click in the 3D view picks one), the
/// picked vertex as MESH:PRIM:INDEX, and its clear button.
fn vertex_row(ui: &mut egui::Ui, view: &mut MotionView) {
    ui.horizontal(|ui| {
        let r = ui
            .selectable_label(view.picking_vertex, "pick vertex")
            .on_hover_text("click a vertex of the mesh in the 3D view: its path over the clip, skinned as shown");
        if r.clicked() {
            view.picking_vertex ^= true;
        }
        view.widget_rects.push(("pick-vertex".into(), r.rect));
        if let Some(v) = view.trail_vertex {
            ui.label(egui::RichText::new(format!("vertex {}:{}:{}", v.mesh, v.primitive, v.index)).small());
            if ui.small_button("clear").clicked() {
                view.trail_vertex = None;
            }
        } else if view.picking_vertex {
            ui.label(egui::RichText::new("click the mesh…").small());
        }
    });
}

fn motion_controls(ui: &mut egui::Ui, view: &mut MotionView, joints: &[(usize, usize, String)], node_of: &[usize]) {
    ui.horizontal(|ui| {
        ui.label("trail");
        egui::ComboBox::from_id_salt("trail-joint").selected_text("add joint…").show_ui(ui, |ui| {
            for (k, (_, _, name)) in joints.iter().enumerate() {
                let Some(&node) = node_of.get(k) else { continue };
                if !view.trail_nodes.contains(&node) && ui.selectable_label(false, name).clicked() {
                    view.trail_nodes.push(node);
                }
            }
        });
        if !view.trail_nodes.is_empty() && ui.small_button("clear").clicked() {
            view.trail_nodes.clear();
        }
    });
    vertex_row(ui, view);
    if !view.trail_nodes.is_empty() || view.trail_vertex.is_some() {
        let names: Vec<&str> = view
            .trail_nodes
            .iter()
            .filter_map(|n| node_of.iter().position(|m| m == n).map(|k| joints[k].2.as_str()))
            .collect();
        if !names.is_empty() {
            ui.label(egui::RichText::new(names.join(", ")).small());
        }
        ui.add(egui::Slider::new(&mut view.trail_window, 0.0..=2.0).text("window s (0: clip)"));
    }
    ui.horizontal(|ui| {
        let mut n = view.ghosts.count as u32;
        ui.add(egui::Slider::new(&mut n, 0..=8).text("ghosts"));
        view.ghosts.count = n as usize;
    });
    ui.checkbox(&mut view.spacing_open, "spacing and timing chart");
    ui.checkbox(&mut view.lab.open, "rotation lab (interpolation, gimbal)");
    if view.ghosts.count > 0 || view.ghosts.at_keys {
        ui.horizontal(|ui| {
            ui.add(egui::Slider::new(&mut view.ghosts.step_frames, 1..=10).text("frames apart"));
            ui.checkbox(&mut view.ghosts.at_keys, "at keys");
        });
    } else {
        ui.checkbox(&mut view.ghosts.at_keys, "ghosts at keys");
    }
}
