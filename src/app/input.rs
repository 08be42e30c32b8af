//! Step 0: winit's events routed to the state — the mouse to the arcball camera and joint
//! picking, keys through the one key table ([`crate::controls`]) to [`ViewerState::apply`],
//! files dropped or chosen to the loader — and the background work polled between frames.

use std::time::{Duration, Instant};

use glam::Vec2;
use winit::event::{ElementState, KeyEvent, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::ActiveEventLoop;

use crate::camera::DragKind;
use crate::controls::{self, Action};
use crate::viewer::ik;
use crate::viewer::state::{Request, ViewerState, contains};

use super::App;

impl App {
    /// Routes one window event: egui sees it first, and keeps what it uses.
    pub(super) fn route(&mut self, event_loop: &ActiveEventLoop, event: WindowEvent) {
        let Some(g) = &mut self.gfx else { return };
        let response = g.egui_state.on_window_event(&g.window, &event);
        let egui_pointer = self.egui_ctx.egui_wants_pointer_input() || self.egui_ctx.is_pointer_over_egui();
        let egui_keys = self.egui_ctx.egui_wants_keyboard_input();
        if self.log.state
            && let Some(note) = controls::input_note(&event)
        {
            eprintln!("sinew: input {note}");
        }
        // Input, a resize or a dropped file can change the picture: draw the next frame.
        if !matches!(event, WindowEvent::RedrawRequested) {
            g.window.request_redraw();
        }
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => {
                // Size 0 means minimized: keep the old configuration and skip drawing.
                if size.width > 0 && size.height > 0 {
                    g.config.width = size.width;
                    g.config.height = size.height;
                    g.surface.configure(&g.gpu.device, &g.config);
                }
                g.window.request_redraw();
            }
            WindowEvent::CursorMoved { position, .. } => {
                self.state.mouse = Vec2::new(position.x as f32, position.y as f32);
                if self.shown.ik.drag.is_some() {
                    self.ik_drag();
                } else if self.state.camera.is_dragging() {
                    let (m, vp) = self.state.view_mouse();
                    self.state.camera.drag_to_constrained(m, vp, self.state.shift);
                }
            }
            WindowEvent::MouseInput { state, button, .. } => {
                let free = !egui_pointer && !response.consumed;
                self.mouse_button(state, button, free);
            }
            WindowEvent::MouseWheel { delta, .. } if !egui_pointer => {
                let steps = match delta {
                    MouseScrollDelta::LineDelta(_, y) => y,
                    MouseScrollDelta::PixelDelta(p) => p.y as f32 / 40.0,
                };
                self.state.camera.zoom(steps);
            }
            WindowEvent::KeyboardInput { event, .. } if event.state == ElementState::Pressed && !egui_keys => {
                self.key(event_loop, &event);
            }
            WindowEvent::ModifiersChanged(m) => self.state.shift = m.state().shift_key(),
            WindowEvent::Focused(f) => self.focused |= f,
            WindowEvent::DroppedFile(path) => self.open(path),
            WindowEvent::RedrawRequested => self.draw(),
            _ => {}
        }
    }

    /// A mouse button: a press inside the 3D view (`free`: not egui's) starts a drag; a
    /// release ends it, and a click (not a drag) near a joint picks it for the weight view.
    fn mouse_button(&mut self, pressed: ElementState, button: MouseButton, free: bool) {
        let s = &self.state;
        match pressed {
            // Only a press inside the 3D view starts a drag: one on a panel's empty
            // background is not egui's (it consumes nothing) but must not turn the model.
            ElementState::Pressed if free && contains(s.view_rect, s.mouse) => {
                // A press on an IK handle drags its goal and never turns the camera.
                if button == MouseButton::Left && self.ik_press() {
                    return;
                }
                let s = &mut self.state;
                let kind = match button {
                    // Picking a vertex: a left click picks, it does not turn the model.
                    MouseButton::Left if s.panel.motion.picking_vertex => None,
                    MouseButton::Left => Some(DragKind::Rotate),
                    MouseButton::Right | MouseButton::Middle => Some(DragKind::Pan),
                    _ => None,
                };
                if let Some(k) = kind {
                    let (m, _) = s.view_mouse();
                    s.camera.begin_drag(k, m);
                }
                if button == MouseButton::Left {
                    s.press = Some(s.mouse);
                }
            }
            ElementState::Released => {
                self.ik_release();
                let s = &mut self.state;
                if self.log.state && s.camera.is_dragging() {
                    let q = s.camera.rotation;
                    eprintln!("sinew: camera rotation {} {} {} {}", q.x, q.y, q.z, q.w);
                }
                s.camera.end_drag();
                let clicked = s.press.take().is_some_and(|p| p.distance(s.mouse) < 4.0);
                if clicked && button == MouseButton::Left && s.panel.motion.picking_vertex {
                    crate::viewer::vertex_pick::click(s, &self.shown, self.log.state);
                    return;
                }
                if clicked
                    && button == MouseButton::Left
                    && s.panel.weight_view
                    && let Some(i) = self.shown.hovered
                {
                    s.panel.weight_joint = (self.shown.markers[i].skin, self.shown.markers[i].joint);
                }
            }
            _ => {}
        }
    }

    /// A left press in the 3D view, offered to the IK handles first (viewer::ik): true when
    /// it grabbed one (or picked a joint as a new goal).
    fn ik_press(&mut self) -> bool {
        let s = &mut self.state;
        let rects = s.view_rects();
        let view = ik::ViewInput { camera: &s.camera, rects: &rects, mouse: s.mouse, shift: s.shift };
        let shown = &mut self.shown;
        let taken = ik::press(&mut s.panel.ik, &mut shown.ik, &shown.model.scene, &shown.instance, view);
        if taken && self.log.state {
            eprintln!("sinew: ik press taken");
        }
        taken
    }

    /// The pointer moved while a goal is dragged.
    fn ik_drag(&mut self) {
        let s = &mut self.state;
        let rects = s.view_rects();
        let view = ik::ViewInput { camera: &s.camera, rects: &rects, mouse: s.mouse, shift: s.shift };
        ik::drag_to(&mut s.panel.ik, &mut self.shown.ik, view);
    }

    /// The button went up: a goal drag ends (its goal stays pinned).
    fn ik_release(&mut self) {
        if let Some(id) = ik::release(&mut self.shown.ik)
            && self.log.state
        {
            let goal = match id {
                ik::HandleId::Goal(i) => self.state.panel.ik.goals.get(i).map(|g| (g.name.clone(), g.target)),
                ik::HandleId::LookAt => Some(("look-at".into(), self.state.panel.ik.look.target)),
            };
            if let Some((name, p)) = goal {
                eprintln!("sinew: ik drag end {name} {:?} {:?} {:?}", p.x, p.y, p.z);
            }
        }
    }

    /// A key, looked up in the one key table and applied to the state.
    fn key(&mut self, event_loop: &ActiveEventLoop, event: &KeyEvent) {
        let Some(action) = controls::action_for(&event.logical_key) else { return };
        if self.log.state {
            eprintln!("sinew: key action {action:?}");
        }
        let duration = self.shown.clip_duration(&self.state.playback);
        match self.state.apply(action, duration) {
            Some(Request::Quit) => event_loop.exit(),
            Some(Request::Open) => self.request_open(),
            None => {}
        }
        if action == Action::PlayPause && self.log.state && !self.state.playback.playing {
            log_paused(&self.state);
        }
    }

    /// Between frames: the first rig check, a finished or cancelled load, the file dialog's
    /// answer, a file picked in the panel, and the watched file.
    pub(super) fn poll_background(&mut self) {
        if let Some(findings) = self.first_check.as_ref().and_then(|rx| rx.try_recv().ok()) {
            self.state.panel.rig_findings = findings;
            self.first_check = None;
            self.next_frame = Some(Instant::now());
        }
        if let Some(loaded) = self.loader.poll() {
            self.finish_load(loaded);
            self.next_frame = Some(Instant::now());
        }
        if std::mem::take(&mut self.state.panel.cancel_load) {
            self.loader.cancel();
            eprintln!("sinew: load cancelled");
        }
        self.state.panel.loading = self.loader.pending.as_ref().map(|p| {
            let name =
                p.path.file_name().map_or_else(|| p.path.display().to_string(), |n| n.to_string_lossy().into_owned());
            (name, p.since)
        });
        if self.loader.pending.is_some() {
            // The panel's load note ticks; the model keeps animating meanwhile.
            self.due_within(Duration::from_millis(100));
        }
        self.poll_native_pick();
        if std::mem::take(&mut self.state.panel.open_dialog_requested) {
            self.request_open();
        }
        if self.native_pick.is_some() {
            // Look for the dialog's answer a few times a second.
            self.due_within(Duration::from_millis(100));
        }
        if let Some(path) = self.state.panel.open_requested.take() {
            self.open(path);
            self.next_frame = Some(Instant::now());
        }
        self.sync_watch();
        if self.watch.as_mut().is_some_and(|w| w.poll(Instant::now())) {
            self.reload();
            self.next_frame = Some(Instant::now());
        }
    }

    /// The next frame comes within `d` at the latest.
    fn due_within(&mut self, d: Duration) {
        let soon = Instant::now() + d;
        self.next_frame = Some(self.next_frame.map_or(soon, |t| t.min(soon)));
    }
}

fn log_paused(state: &ViewerState) {
    let clip = state.playback.clip.map_or(-1, |c| c as i64);
    eprintln!("sinew: paused clip {clip} time {:?}", state.playback.time);
}
