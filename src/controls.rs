//! Every key and mouse action of the viewer, in one table: the window's key handling looks keys
//! up here and the help overlay lists this table, so the two cannot drift apart.

use winit::keyboard::{Key, NamedKey};

/// What a key does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    FrameModel,
    ResetView,
    PlayPause,
    StepBack,
    StepForward,
    SkinningLbs,
    SkinningDqs,
    SkinningSplit,
    SkinningBlend,
    Skeleton,
    WeightView,
    SceneMode,
    Screenshot,
    Curves,
    Open,
    Help,
    Quit,
}

/// A key as the table names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KeyName {
    /// A character key, matched without regard to case.
    Char(&'static str),
    Named(NamedKey),
}

impl KeyName {
    fn matches(&self, key: &Key) -> bool {
        match (self, key) {
            (KeyName::Char(c), Key::Character(k)) => k.eq_ignore_ascii_case(c),
            (KeyName::Named(n), Key::Named(k)) => n == k,
            _ => false,
        }
    }

    /// How the help overlay writes the key.
    pub fn label(&self) -> String {
        match self {
            KeyName::Char(c) => c.to_uppercase(),
            KeyName::Named(NamedKey::Space) => "Space".into(),
            KeyName::Named(NamedKey::ArrowLeft) => "←".into(),
            KeyName::Named(NamedKey::ArrowRight) => "→".into(),
            KeyName::Named(NamedKey::Escape) => "Esc".into(),
            KeyName::Named(n) => format!("{n:?}"),
        }
    }
}

/// One row of the table: the keys that do it, the action, and what a person reads.
pub struct Binding {
    pub keys: &'static [KeyName],
    pub action: Action,
    pub what: &'static str,
}

use KeyName::{Char, Named};

pub const KEYS: &[Binding] = &[
    Binding { keys: &[Char("f")], action: Action::FrameModel, what: "frame the model's bounds" },
    Binding { keys: &[Char("r")], action: Action::ResetView, what: "reset the view" },
    Binding { keys: &[Named(NamedKey::Space)], action: Action::PlayPause, what: "play / pause" },
    Binding { keys: &[Named(NamedKey::ArrowLeft)], action: Action::StepBack, what: "one frame (1/60 s) back" },
    Binding { keys: &[Named(NamedKey::ArrowRight)], action: Action::StepForward, what: "one frame forward" },
    Binding { keys: &[Char("1")], action: Action::SkinningLbs, what: "skinning: LBS" },
    Binding { keys: &[Char("2")], action: Action::SkinningDqs, what: "skinning: DQS" },
    Binding { keys: &[Char("3")], action: Action::SkinningSplit, what: "skinning: Split (LBS left, DQS right)" },
    Binding {
        keys: &[Char("4")],
        action: Action::SkinningBlend,
        what: "skinning: LBS and DQS blended (the panel's slider)",
    },
    Binding { keys: &[Char("b")], action: Action::Skeleton, what: "skeleton overlay (hover a joint for its name)" },
    Binding { keys: &[Char("w")], action: Action::WeightView, what: "weight view; click near a joint for its weights" },
    Binding { keys: &[Char("m")], action: Action::SceneMode, what: "show: character → metaballs → both" },
    Binding { keys: &[Char("p")], action: Action::Screenshot, what: "save a PNG of the 3D view in the current folder" },
    Binding { keys: &[Char("c")], action: Action::Curves, what: "curves: a node's channels over the clip" },
    Binding {
        keys: &[Char("o")],
        action: Action::Open,
        what: "open a file (Ctrl+O too): the native dialog, or sinew's own where there is none",
    },
    Binding { keys: &[Char("h"), Char("?")], action: Action::Help, what: "this help" },
    Binding { keys: &[Named(NamedKey::Escape)], action: Action::Quit, what: "quit" },
];

/// Mouse actions, for the help overlay (the window handles them itself).
pub const MOUSE: &[(&str, &str)] = &[
    ("left drag", "rotate about the target (arcball); hold Shift for one screen axis"),
    ("left drag on an IK handle", "move its goal in the plane facing you (Shift: along the view); IK panel"),
    ("right or middle drag", "pan"),
    ("mouse wheel", "zoom toward the target"),
    ("drop a file", "open it"),
];

/// The action bound to `key`, if any.
pub fn action_for(key: &Key) -> Option<Action> {
    KEYS.iter().find(|b| b.keys.iter().any(|k| k.matches(key))).map(|b| b.action)
}

/// The input a window event carries, as the window log names it (`SINEW_LOG_WIDGETS=1`):
/// `cursor X Y` (physical pixels in the window), `mouse BUTTON STATE`, `key KEY STATE`; None
/// for any other event. The window tests wait for these lines to know the viewer has taken an
/// input before they wait for the frame that shows it.
pub fn input_note(event: &winit::event::WindowEvent) -> Option<String> {
    use winit::event::WindowEvent as E;
    match event {
        E::CursorMoved { position: p, .. } => Some(format!("cursor {:.0} {:.0}", p.x, p.y)),
        E::MouseInput { state, button, .. } => Some(format!("mouse {button:?} {state:?}")),
        E::KeyboardInput { event: k, .. } => Some(format!("key {:?} {:?}", k.logical_key, k.state)),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// scripts/window_lib.sh waits for exactly these words.
    #[test]
    fn input_notes_name_the_pointer_and_the_buttons_and_nothing_else() {
        use winit::dpi::PhysicalPosition;
        use winit::event::{DeviceId, ElementState, MouseButton, WindowEvent};
        let device_id = DeviceId::dummy();
        let moved = WindowEvent::CursorMoved { device_id, position: PhysicalPosition::new(136.0, 516.0) };
        assert_eq!(input_note(&moved).as_deref(), Some("cursor 136 516"));
        let up = WindowEvent::MouseInput { device_id, state: ElementState::Released, button: MouseButton::Left };
        assert_eq!(input_note(&up).as_deref(), Some("mouse Left Released"));
        assert_eq!(input_note(&WindowEvent::Focused(true)), None);
    }

    #[test]
    fn every_action_has_one_row_and_no_key_is_bound_twice() {
        for (i, a) in KEYS.iter().enumerate() {
            assert!(KEYS[i + 1..].iter().all(|b| b.action != a.action), "{:?} twice", a.action);
            for k in a.keys {
                let owners = KEYS.iter().filter(|b| b.keys.contains(k)).count();
                assert_eq!(owners, 1, "{k:?} is bound {owners} times");
            }
        }
        assert_eq!(action_for(&Key::Character("F".into())), Some(Action::FrameModel));
        assert_eq!(action_for(&Key::Character("?".into())), Some(Action::Help));
        assert_eq!(action_for(&Key::Named(NamedKey::Space)), Some(Action::PlayPause));
        assert_eq!(action_for(&Key::Character("z".into())), None);
        assert_eq!(action_for(&Key::Character("o".into())), Some(Action::Open));
    }
}
