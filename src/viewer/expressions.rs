//! The VRM expressions on the shown character: each expression's weight (the Expressions
//! section's slider) drives its morph-target binds, as three-vrm does it: every target an
//! expression with a weight above 0 binds is set to the sum of `weight × bind weight` over
//! those expressions (a binary expression's weight rounded to 0 or 1 first); targets no
//! weighted expression binds keep what the clip gave them.

use crate::instance::Instance;
use crate::scene::vrm::Vrm;

/// Applies `weights` (one per expression of `vrm`, in order) to `instance`'s morph weights.
/// Binds to a node or target the pose lacks are skipped.
pub fn apply(vrm: &Vrm, weights: &[f32], instance: &mut Instance) {
    let weighted = || {
        vrm.expressions.iter().zip(weights).filter_map(|(e, &w)| {
            let w = if e.is_binary { if w > 0.5 { 1.0 } else { 0.0 } } else { w.clamp(0.0, 1.0) };
            (w > 0.0).then_some((e, w))
        })
    };
    // Cleared first, then summed, so two expressions on one target add up.
    for (e, _) in weighted() {
        for &(node, index, _) in &e.morph_binds {
            if let Some(t) = instance.morph.get_mut(node).and_then(|m| m.get_mut(index)) {
                *t = 0.0;
            }
        }
    }
    for (e, w) in weighted() {
        for &(node, index, bind) in &e.morph_binds {
            if let Some(t) = instance.morph.get_mut(node).and_then(|m| m.get_mut(index)) {
                *t += w * bind;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::model::Model;
    use crate::viewer::shown::{self, Shown};
    use crate::viewer::state::ViewerState;

    /// The viewer's state on `model` as the window starts it, paused.
    fn state_for(model: &Model) -> ViewerState {
        let mut panel = crate::ui::PanelState::new(model.scene.summary(), shown::joint_list(model));
        shown::fill_panel(&mut panel, model);
        let mut state = ViewerState::new(panel, &model.bounds, model.scene.clips.len(), Default::default());
        state.playback.playing = false;
        state
    }

    #[test]
    fn an_expression_slider_reaches_the_morph_weights_its_binds_name() {
        let bytes = crate::assets::character::character_vrm();
        let mut shown = Shown::new(Model::from_scene(crate::scene::import_slice(&bytes, "sinew.vrm", None).unwrap()));
        let mut state = state_for(&shown.model);
        let vrm = shown.model.scene.vrm.clone().expect("sinew.vrm has VRMC_vrm");
        let names: Vec<String> = vrm.expressions.iter().map(|x| x.name.clone()).collect();
        assert_eq!(state.panel.expressions.names, names, "the panel lists the file's expressions");
        let (e, expr) = vrm.expressions.iter().enumerate().find(|(_, x)| !x.morph_binds.is_empty()).unwrap();
        shown::pose(&mut state, &mut shown);
        let before = shown.instance.morph.clone();
        let w = if expr.is_binary { 1.0 } else { 0.6 };
        state.panel.expressions.weights[e] = w;
        shown::pose(&mut state, &mut shown);
        for &(node, index, bind) in &expr.morph_binds {
            let got = shown.instance.morph[node][index];
            let want = w * bind;
            assert!((got - want).abs() < 1e-6, "{}: target {index} of node {node} is {got}, not {want}", expr.name);
            assert!((got - before[node][index]).abs() > 0.1, "the slider did not move target {index}");
        }
        // Back to 0: the clip's weights again.
        state.panel.expressions.weights[e] = 0.0;
        shown::pose(&mut state, &mut shown);
        assert_eq!(shown.instance.morph, before);
    }
}
