//! What the person controls: plain data that keys and panels edit, the frame steps read and
//! the settings persist. Nothing here touches the window or the GPU.

use glam::{Vec2, Vec3};

use crate::camera::Camera;
use crate::controls::Action;
use crate::playback::Playback;
use crate::settings::Settings;
use crate::ui::curves::CurvesView;
use crate::ui::open::OpenDialog;
use crate::ui::{MetaballPanel, PanelState};
use crate::view::{SceneMode, SkinningMode};

pub struct ViewerState {
    pub playback: Playback,
    pub camera: Camera,
    pub panel: PanelState,
    pub mb_panel: MetaballPanel,
    pub curves: CurvesView,
    /// The spacing and timing chart window.
    pub spacing: crate::ui::spacing::SpacingView,
    /// sinew's own "Open file" window (where the native dialog is unavailable).
    pub open_dialog: OpenDialog,
    /// The mouse in physical pixels, and where the left button went down (a click or a drag).
    pub mouse: Vec2,
    pub press: Option<Vec2>,
    /// Shift is held: rotation drags turn about one screen axis.
    pub shift: bool,
    /// The 3D view: the window minus the panels, in physical pixels (x, y, w, h).
    pub view_rect: [f32; 4],
    /// `P` was pressed: save the next frame's 3D view.
    pub screenshot: bool,
    /// Whether the last frame was split, to reframe when a view's width halves or doubles.
    pub was_split: bool,
    /// The scene mode and instance count the camera and grid were last framed for.
    pub framed_mode: SceneMode,
    pub framed_instances: usize,
}

/// What a key asks of the window rather than of the state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Request {
    Quit,
    Open,
}

impl ViewerState {
    /// The state a window of 1280×800 starts with: `panel` (filled for the model), the camera
    /// framing `bounds` from the default angles, `clips` clips on the timeline, showing `scene`.
    pub fn new(panel: PanelState, bounds: &crate::scene::Aabb, clips: usize, scene: SceneMode) -> Self {
        let (yaw, pitch) = (crate::camera::DEFAULT_YAW_DEG, crate::camera::DEFAULT_PITCH_DEG);
        Self {
            camera: Camera::framing(bounds, 1280.0 / 800.0, yaw, pitch),
            playback: Playback::for_clip_count(clips),
            panel,
            mb_panel: MetaballPanel { scene, ..MetaballPanel::default() },
            curves: Default::default(),
            spacing: Default::default(),
            open_dialog: Default::default(),
            mouse: Vec2::ZERO,
            press: None,
            shift: false,
            view_rect: [0.0, 0.0, 1280.0, 800.0],
            screenshot: false,
            was_split: false,
            framed_mode: scene,
            framed_instances: 1,
        }
    }

    /// Applies a key's action (`duration`: the current clip's); what only the window can do
    /// comes back as a [`Request`].
    pub fn apply(&mut self, action: Action, duration: f32) -> Option<Request> {
        let a = self.view_aspect();
        match action {
            Action::FrameModel => self.camera.frame_home(a),
            Action::ResetView => self.camera.reset(a),
            // Esc closes the open-file window first.
            Action::Quit if self.open_dialog.open => self.open_dialog.open = false,
            Action::Quit => return Some(Request::Quit),
            Action::Open => return Some(Request::Open),
            Action::SkinningLbs => self.panel.skinning = SkinningMode::Lbs,
            Action::SkinningDqs => self.panel.skinning = SkinningMode::Dqs,
            Action::SkinningSplit => self.panel.skinning = SkinningMode::Split,
            Action::SkinningBlend => self.panel.skinning = SkinningMode::Blend,
            Action::Skeleton => self.panel.show_skeleton ^= true,
            Action::WeightView => self.panel.weight_view ^= true,
            Action::SceneMode => {
                // Character → metaballs → both.
                let all = SceneMode::ALL;
                let i = all.iter().position(|&m| m == self.mb_panel.scene).unwrap_or(0);
                self.mb_panel.scene = all[(i + 1) % all.len()];
            }
            Action::PlayPause => self.playback.toggle(duration),
            Action::StepBack => self.playback.step(-1, duration),
            Action::StepForward => self.playback.step(1, duration),
            Action::Screenshot => self.screenshot = true,
            Action::Curves => self.curves.open ^= true,
            Action::Help => self.panel.show_help ^= true,
        }
        None
    }

    /// Takes the remembered settings, under what the command line asked for (`scene`,
    /// `watch`, `msaa`).
    pub fn take_settings(&mut self, s: &Settings, scene: Option<SceneMode>, watch: bool, msaa: Option<u32>) {
        self.panel.skinning = SkinningMode::parse(&s.skinning).unwrap_or_default();
        self.panel.show_grid = s.show_grid;
        self.panel.show_skeleton = s.show_skeleton;
        let scene = scene.unwrap_or_else(|| SceneMode::parse(&s.scene).unwrap_or_default());
        self.mb_panel.scene = scene;
        self.framed_mode = scene;
        self.panel.watch = watch || s.watch;
        self.panel.msaa = msaa.unwrap_or(s.msaa).max(1);
        self.panel.look = crate::view::Look {
            exposure: if s.exposure.is_finite() { s.exposure.clamp(-6.0, 6.0) } else { 0.0 },
            tone_map: crate::view::ToneMap::parse(&s.tonemap).unwrap_or_default(),
            clay: s.clay,
        };
    }

    /// Writes what is remembered between runs into `s`.
    pub fn store_settings(&self, s: &mut Settings) {
        s.skinning = self.panel.skinning.label().to_ascii_lowercase();
        s.show_grid = self.panel.show_grid;
        s.show_skeleton = self.panel.show_skeleton;
        s.scene = self.mb_panel.scene.label().into();
        s.watch = self.panel.watch;
        s.msaa = self.panel.msaa;
        s.tonemap = self.panel.look.tone_map.label().into();
        s.exposure = self.panel.look.exposure;
        s.clay = self.panel.look.clay;
    }

    /// The view rectangles (pixels): the whole 3D area, or its two halves in Split.
    pub fn view_rects(&self) -> Vec<[f32; 4]> {
        split_rects(self.view_rect, self.panel.skinning)
    }

    /// Aspect of one view (half the 3D area in Split).
    pub fn view_aspect(&self) -> f32 {
        let r = self.view_rects()[0];
        r[2].max(1.0) / r[3].max(1.0)
    }

    /// Mouse position relative to the view it is over (the first one if none), and its size.
    pub fn view_mouse(&self) -> (Vec2, Vec2) {
        let rects = self.view_rects();
        let [x, y, w, h] = rects.iter().copied().find(|r| contains(*r, self.mouse)).unwrap_or(rects[0]);
        (self.mouse - Vec2::new(x, y), Vec2::new(w, h))
    }

    /// The arcball and the drag arc while rotating (Shoemake draws both), in pixels: the
    /// view rectangle under the mouse and the arc's points on the unit ball.
    pub fn arcball(&self) -> Option<([f32; 4], Vec<Vec3>)> {
        let (m, vp) = self.view_mouse();
        let rects = self.view_rects();
        let r = rects.iter().copied().find(|r| contains(*r, self.mouse)).unwrap_or(rects[0]);
        self.camera.drag_points(m, vp, self.shift).map(|(a, b)| (r, crate::camera::drag_arc(a, b, 24)))
    }
}

/// The view rectangles (pixels) for a mode: the whole 3D area, or its two halves in Split
/// (the renderer splits the same way).
pub fn split_rects(r: [f32; 4], mode: SkinningMode) -> Vec<[f32; 4]> {
    let [x, y, w, h] = r;
    if mode == SkinningMode::Split {
        let hw = (w * 0.5).floor().max(1.0);
        vec![[x, y, hw, h], [x + hw, y, w - hw, h]]
    } else {
        vec![r]
    }
}

pub fn contains([x, y, w, h]: [f32; 4], p: Vec2) -> bool {
    p.x >= x && p.y >= y && p.x < x + w && p.y < y + h
}

/// An egui rectangle (points) in pixels as (x, y, w, h).
pub fn rect_px(r: egui::Rect, ppp: f32) -> [f32; 4] {
    [r.min.x * ppp, r.min.y * ppp, r.width() * ppp, r.height() * ppp]
}
