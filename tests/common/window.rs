//! The Rust half of the window tests' harness (the shell half is scripts/window_lib.sh): runs
//! a window script, reads the viewer's log and the screenshots, and compares pictures.

use std::path::{Path, PathBuf};
use std::process::Command;

use glam::Quat;

use crate::common;

/// The tools scripts/window_lib.sh drives the window with.
pub const TOOLS: [&str; 3] = ["Xvfb", "import", "xdotool"];

pub fn tools_present() -> bool {
    TOOLS
        .iter()
        .all(|t| Command::new("sh").args(["-c", &format!("command -v {t}")]).output().is_ok_and(|o| o.status.success()))
}

/// Runs `scripts/{script}` (which sources scripts/window_lib.sh) against the viewer and returns
/// its output folder and the viewer's log (as [`read_log`] gives it); None (with a note) when
/// the tools or a GPU are missing off CI.
pub fn run_window_script(script: &str, tag: &str, args: &[&str]) -> Option<(PathBuf, String)> {
    if !tools_present() {
        assert!(!common::on_ci(), "CI is set but one of {TOOLS:?} is missing");
        eprintln!("note: one of {TOOLS:?} is missing; window test skipped");
        return None;
    }
    common::gpu()?;
    let out = common::temp_dir(tag);
    let script = format!("{}/scripts/{script}", env!("CARGO_MANIFEST_DIR"));
    let run = Command::new("bash")
        // A settings folder of the test's own, so no run depends on another's saved state.
        .env("SINEW_CONFIG_DIR", out.join("config"))
        .args([script.as_str(), common::sinew_bin(), out.to_str().unwrap()])
        .args(args)
        .output()
        .unwrap();
    let log = read_log(&out.join("viewer.log"));
    // The script's stderr ends with what it waited for and the log's last lines.
    assert!(
        run.status.success(),
        "window script {script} failed\nstdout: {}\nstderr: {}\nviewer log (without frame and input lines; all of it in {}): {log}",
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr),
        out.join("viewer.log").display()
    );
    Some((out, log))
}

/// A viewer log without the lines the scripts wait on (`sinew: presented`, one a frame, and
/// `sinew: input`, one an input event): what the tests read is the rest. Empty if missing.
pub fn read_log(path: &Path) -> String {
    let log = std::fs::read_to_string(path).unwrap_or_default();
    log.lines()
        .filter(|l| !l.starts_with("sinew: presented ") && !l.starts_with("sinew: input "))
        .flat_map(|l| [l, "\n"])
        .collect()
}

/// A screenshot the script took: `OUT/{name}.png` as RGB.
pub fn shot(out: &Path, name: &str) -> image::RgbImage {
    image::open(out.join(format!("{name}.png"))).unwrap_or_else(|e| panic!("{name}.png: {e}")).to_rgb8()
}

/// What the viewer logged (SINEW_LOG_WIDGETS=1): the 3D view's rectangle when it paused, the
/// clip and time it paused at, and the camera rotation after each drag.
pub struct WindowLog {
    pub view: [u32; 4],
    pub clip: usize,
    pub time: f32,
    pub drags: Vec<Quat>,
}

pub fn parse_log(log: &str) -> WindowLog {
    let nums = |line: &str, skip: usize| -> Vec<f64> {
        line.split_whitespace().skip(skip).map(|t| t.parse().unwrap_or_else(|_| panic!("{line}"))).collect()
    };
    let paused = log.lines().position(|l| l.starts_with("sinew: paused")).expect("the viewer logged no pause");
    let view_line =
        log.lines().take(paused).filter(|l| l.starts_with("sinew: view ")).last().expect("no view rectangle logged");
    let v = nums(view_line, 2);
    let p: Vec<&str> = log.lines().nth(paused).unwrap().split_whitespace().collect();
    let drags = log
        .lines()
        .filter(|l| l.starts_with("sinew: camera rotation"))
        .map(|l| {
            let q = nums(l, 3);
            Quat::from_xyzw(q[0] as f32, q[1] as f32, q[2] as f32, q[3] as f32)
        })
        .collect();
    WindowLog {
        view: [v[0] as u32, v[1] as u32, v[2] as u32, v[3] as u32],
        clip: p[3].parse().unwrap(),
        time: p[5].parse().unwrap(),
        drags,
    }
}

/// The share of the 3D view's pixels (window crop at `view`) that differ from `render` by more
/// than a small amount in any channel (edges rasterize slightly differently).
pub fn mismatch(shot: &image::RgbImage, view: [u32; 4], render: &image::RgbaImage) -> f64 {
    let [x0, y0, w, h] = view;
    let mut bad = 0usize;
    for y in 0..h {
        for x in 0..w {
            let (p, q) = (shot.get_pixel(x0 + x, y0 + y).0, render.get_pixel(x, y).0);
            if (0..3).any(|k| (p[k] as i32 - q[k] as i32).abs() > 24) {
                bad += 1;
            }
        }
    }
    bad as f64 / (w * h) as f64
}

pub fn view_pixels_of(img: &image::RgbImage, [x0, y0, w, h]: [u32; 4], test: impl Fn(&[u8; 3]) -> bool) -> usize {
    (y0..y0 + h).flat_map(|y| (x0..x0 + w).map(move |x| (x, y))).filter(|&(x, y)| test(&img.get_pixel(x, y).0)).count()
}

pub fn view_changes(a: &image::RgbImage, b: &image::RgbImage, [x0, y0, w, h]: [u32; 4]) -> usize {
    (y0..y0 + h)
        .flat_map(|y| (x0..x0 + w).map(move |x| (x, y)))
        .filter(|&(x, y)| a.get_pixel(x, y) != b.get_pixel(x, y))
        .count()
}

/// The first 3D view rectangle a viewer log names.
pub fn parse_view(log: &str) -> [u32; 4] {
    let line = log.lines().find(|l| l.starts_with("sinew: view ")).expect("no view rectangle logged");
    let v: Vec<f32> = line.split_whitespace().skip(2).map(|t| t.parse().unwrap()).collect();
    [v[0] as u32, v[1] as u32, v[2] as u32, v[3] as u32]
}
