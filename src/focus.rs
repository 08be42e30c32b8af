//! Keyboard focus without a window manager. winit's `focus_window()` asks the window manager
//! (`_NET_ACTIVE_WINDOW`), so under a bare X server (Xvfb, a kiosk session) nobody answers and
//! keys go nowhere until a click. On X11 the viewer then sets the input focus itself with the
//! core protocol's `SetInputFocus`, over a connection of its own (x11rb, which winit already
//! uses).

use winit::raw_window_handle::{HasWindowHandle, RawWindowHandle};
use winit::window::Window;

/// Gives `window` the X input focus. `Ok(false)`: not an X11 window (Wayland, macOS,
/// Windows), nothing done. Fails while the window is not yet viewable (X's `BadMatch`).
pub fn take_keyboard_focus(window: &Window) -> Result<bool, String> {
    let handle = window.window_handle().map_err(|e| format!("no window handle: {e}"))?;
    let id = match handle.as_raw() {
        RawWindowHandle::Xlib(h) => h.window as u32,
        RawWindowHandle::Xcb(h) => h.window.get(),
        _ => return Ok(false),
    };
    set_input_focus(id)?;
    Ok(true)
}

#[cfg(all(unix, not(target_vendor = "apple")))]
fn set_input_focus(window: u32) -> Result<(), String> {
    use x11rb::connection::Connection;
    use x11rb::protocol::xproto::{ConnectionExt, InputFocus};
    let (conn, _) = x11rb::connect(None).map_err(|e| format!("cannot reach the X server: {e}"))?;
    conn.set_input_focus(InputFocus::PARENT, window, x11rb::CURRENT_TIME)
        .map_err(|e| e.to_string())?
        .check()
        .map_err(|e| format!("SetInputFocus: {e}"))?;
    conn.flush().map_err(|e| e.to_string())
}

#[cfg(not(all(unix, not(target_vendor = "apple"))))]
fn set_input_focus(_window: u32) -> Result<(), String> {
    Ok(())
}
