//! The spacing and timing chart ([`crate::anim::spacing`]) as a picture, PNG or SVG, drawn with
//! `plotters`. `sinew plot` writes it; the viewer's panel draws the same chart with egui_plot.
//!
//! Three bands share one time axis (seconds): the speed `|v|` of the node's world position
//! (units/s), its angular speed (degrees/s), and the animator's ruler: per key interval a
//! line from key to key (tall ticks), a tick where each in-between frame falls by distance
//! travelled (mapped onto the interval's width, so even spacing lines up with the frames'
//! timing ticks below it and an ease bunches at the keys), and the ease of each end. Key
//! times are grey verticals in the curves; CUBICSPLINE tangent rates (in the node's local
//! space) are crosses (in-tangent) and circles (out-tangent) at the keys.
//!
//! Text uses egui's embedded Ubuntu Light through plotters' `ab_glyph` backend: no system
//! font is looked up.

use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::anim::Property;
use crate::anim::spacing::{Measure, Pace, Spacing};

/// The speed curve's colour (sRGB).
pub const SPEED_COLOR: [u8; 3] = [220, 80, 50];
/// The angular speed curve's colour.
pub const ANGULAR_COLOR: [u8; 3] = [40, 110, 220];
/// The ruler's in-between ticks.
pub const RULER_COLOR: [u8; 3] = [30, 150, 80];
/// CUBICSPLINE tangent markers.
pub const TANGENT_COLOR: [u8; 3] = [150, 60, 170];

const KEY_COLOR: RGBColor = RGBColor(175, 175, 175);
const FONT: &str = "sans-serif";

/// The picture formats [`write_chart`] knows, by file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Png,
    Svg,
}

impl Format {
    /// `.png` or `.svg` (any case); `None` for anything else.
    pub fn from_path(path: &std::path::Path) -> Option<Self> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "png" => Some(Format::Png),
            "svg" => Some(Format::Svg),
            _ => None,
        }
    }
}

/// The chart of `s` as the bytes of a `format` file of `size` pixels, `title` on top.
pub fn chart_bytes(s: &Spacing, title: &str, size: (u32, u32), format: Format) -> Result<Vec<u8>, String> {
    register_font()?;
    let (w, h) = size;
    match format {
        Format::Svg => {
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
                draw(&root, s, title)?;
                root.present().map_err(|e| e.to_string())?;
            }
            Ok(svg.into_bytes())
        }
        Format::Png => {
            let mut rgb = vec![0u8; w as usize * h as usize * 3];
            {
                let root = BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area();
                draw(&root, s, title)?;
                root.present().map_err(|e| e.to_string())?;
            }
            let img = image::RgbImage::from_raw(w, h, rgb).ok_or("chart buffer has the wrong size")?;
            let mut png = std::io::Cursor::new(Vec::new());
            img.write_to(&mut png, image::ImageFormat::Png).map_err(|e| format!("PNG encoding: {e}"))?;
            Ok(png.into_inner())
        }
    }
}

fn register_font() -> Result<(), String> {
    static ONCE: Once = Once::new();
    let mut result = Ok(());
    ONCE.call_once(|| {
        result = plotters::style::register_font(FONT, FontStyle::Normal, epaint_default_fonts::UBUNTU_LIGHT)
            .map_err(|_| "the embedded chart font did not load".to_string());
    });
    result
}

fn rgb(c: [u8; 3]) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}

/// The chart's end time: the last frame or key, at least a millisecond.
fn end_time(s: &Spacing) -> f32 {
    let last = s.frames.last().copied().unwrap_or(0.0).max(s.keys.last().copied().unwrap_or(0.0));
    last.max(1e-3)
}

/// The tangent rates of the rotation tracks (`rotation`) or the translation tracks as (time, rate, is out-tangent), for markers.
fn tangent_points(s: &Spacing, rotation: bool, scale: f32) -> Vec<(f32, f32, bool)> {
    let wanted = |p: Property| (p == Property::Rotation) == rotation && p != Property::Scale;
    let mut pts = Vec::new();
    for t in s.tangents.iter().filter(|t| wanted(t.property)) {
        for (k, &time) in t.times.iter().enumerate() {
            pts.push((time, t.in_rates[k] * scale, false));
            pts.push((time, t.out_rates[k] * scale, true));
        }
    }
    pts
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, s: &Spacing, title: &str) -> Result<(), String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let root = root.titled(title, (FONT, 18)).map_err(|e| e.to_string())?;
    let h = root.dim_in_pixel().1;
    let (top, rest) = root.split_vertically(h * 2 / 5);
    let (mid, bottom) = rest.split_vertically(h * 2 / 5);
    let speed: Vec<(f32, f32)> = s.speed.clone();
    // The markers are the joint's own track, in its parent's space: beside a moving parent
    // they differ from the world curve, and the caption says so.
    let marked = |name: &str, t: &[(f32, f32, bool)]| {
        if t.is_empty() { name.to_string() } else { format!("{name} · x / o: own track's in / out tangent (local)") }
    };
    let tangents = tangent_points(s, false, 1.0);
    curve(&top, s, &marked("speed |v| (units/s)", &tangents), &speed, &tangents, rgb(SPEED_COLOR))?;
    let deg = 180.0 / std::f32::consts::PI;
    let angular: Vec<(f32, f32)> = s.angular_speed.iter().map(|&(t, w)| (t, w * deg)).collect();
    let tangents = tangent_points(s, true, deg);
    curve(&mid, s, &marked("angular speed (deg/s)", &tangents), &angular, &tangents, rgb(ANGULAR_COLOR))?;
    draw_ruler(&bottom, s)
}

/// One band: `points` as a line, the key times as verticals, `tangents` as markers.
fn curve<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    s: &Spacing,
    caption: &str,
    points: &[(f32, f32)],
    tangents: &[(f32, f32, bool)],
    color: RGBColor,
) -> Result<(), String> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let top = points.iter().map(|p| p.1).chain(tangents.iter().map(|p| p.1)).fold(0.0f32, f32::max);
    let top = if top.is_finite() && top > 1e-9 { top * 1.1 } else { 1.0 };
    let mut chart = ChartBuilder::on(area)
        .margin(6)
        .caption(caption, (FONT, 14))
        .x_label_area_size(22)
        .y_label_area_size(52)
        .build_cartesian_2d(0f32..end_time(s), 0f32..top)
        .map_err(err)?;
    chart
        .configure_mesh()
        // Only the key times are verticals; the value grid stays faint.
        .disable_x_mesh()
        .light_line_style(RGBColor(246, 246, 246))
        .bold_line_style(RGBColor(228, 228, 228))
        .label_style((FONT, 11))
        .draw()
        .map_err(err)?;
    chart.draw_series(s.keys.iter().map(|&t| PathElement::new(vec![(t, 0.0), (t, top)], KEY_COLOR))).map_err(err)?;
    chart.draw_series(LineSeries::new(points.iter().copied(), color.stroke_width(2))).map_err(err)?;
    let marker = rgb(TANGENT_COLOR);
    let outs = tangents.iter().filter(|p| p.2);
    chart.draw_series(outs.map(|&(t, v, _)| Circle::new((t, v), 4, marker.stroke_width(2)))).map_err(err)?;
    let ins = tangents.iter().filter(|p| !p.2);
    chart.draw_series(ins.map(|&(t, v, _)| Cross::new((t, v), 4, marker.stroke_width(2)))).map_err(err)?;
    Ok(())
}

/// Words for the ease of an interval's two ends.
pub fn ease_label(start: Pace, end: Pace) -> String {
    let word = |p: Pace, dir: &str| match p {
        Pace::Slow => Some(format!("slow {dir}")),
        Pace::Fast => Some(format!("fast {dir}")),
        Pace::Even => None,
    };
    match (word(start, "out"), word(end, "in")) {
        (None, None) => "even".into(),
        (Some(a), None) => a,
        (None, Some(b)) => b,
        (Some(a), Some(b)) => format!("{a}, {b}"),
    }
}

/// The ruler band as plain data (time axis in seconds, both pictures draw it): per key
/// interval its line, a tick at each key, a tick where each in-between falls by spacing
/// (`start + fraction · (end − start)`), every frame's timing tick, and the ease label.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Ruler {
    /// (start, end) of each key interval's line.
    pub lines: Vec<(f32, f32)>,
    pub keys: Vec<f32>,
    /// Where the in-betweens fall by distance travelled, mapped onto the time axis.
    pub inbetweens: Vec<f32>,
    /// Every frame's time.
    pub frames: Vec<f32>,
    /// (start, end, words) per key interval: "slow out, slow in", "even", "hold", …
    pub labels: Vec<(f32, f32, String)>,
}

/// The ruler of `s`.
pub fn ruler(s: &Spacing) -> Ruler {
    let mut r = Ruler { frames: s.frames.clone(), keys: s.keys.clone(), ..Ruler::default() };
    for iv in &s.intervals {
        r.lines.push((iv.start, iv.end));
        r.inbetweens.extend(iv.inbetweens.iter().map(|&(_, f)| iv.start + f * (iv.end - iv.start)));
        let label = match iv.measure {
            Measure::Still => "hold".to_string(),
            _ => ease_label(iv.start_pace, iv.end_pace),
        };
        r.labels.push((iv.start, iv.end, label));
    }
    r
}

/// The ruler band: [`ruler`] drawn, in-between ticks above the line, frame ticks below, and
/// the ease label where there is room.
fn draw_ruler<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, s: &Spacing) -> Result<(), String> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let end = end_time(s);
    let mut chart = ChartBuilder::on(area)
        .margin(6)
        .caption("spacing: in-betweens by distance travelled (above), frames by time (below)", (FONT, 14))
        .x_label_area_size(22)
        .y_label_area_size(52)
        .build_cartesian_2d(0f32..end, 0f32..1f32)
        .map_err(err)?;
    chart.configure_mesh().disable_mesh().y_labels(0).label_style((FONT, 11)).draw().map_err(err)?;
    let r = ruler(s);
    let tick =
        |x: f32, y0: f32, y1: f32, c: RGBColor, w: u32| PathElement::new(vec![(x, y0), (x, y1)], c.stroke_width(w));
    chart.draw_series(r.frames.iter().map(|&t| tick(t, 0.12, 0.3, KEY_COLOR, 1))).map_err(err)?;
    let lines = r.lines.iter().map(|&(a, b)| PathElement::new(vec![(a, 0.45), (b, 0.45)], BLACK.stroke_width(1)));
    chart.draw_series(lines).map_err(err)?;
    chart.draw_series(r.keys.iter().map(|&t| tick(t, 0.25, 0.7, BLACK, 2))).map_err(err)?;
    chart.draw_series(r.inbetweens.iter().map(|&x| tick(x, 0.45, 0.62, rgb(RULER_COLOR), 2))).map_err(err)?;
    let width_px = chart.plotting_area().dim_in_pixel().0 as f32;
    let fits = |a: f32, b: f32, label: &str| (b - a) / end * width_px > 7.0 * label.len() as f32;
    let labels = r.labels.into_iter().filter(|(a, b, l)| fits(*a, *b, l));
    let texts = labels.map(|(a, _, l)| Text::new(l, (a, 0.95), (FONT, 11).into_font().color(&BLACK)));
    chart.draw_series(texts).map_err(err)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ease_words_name_each_slow_or_fast_end() {
        assert_eq!(ease_label(Pace::Even, Pace::Even), "even");
        assert_eq!(ease_label(Pace::Slow, Pace::Even), "slow out");
        assert_eq!(ease_label(Pace::Even, Pace::Fast), "fast in");
        assert_eq!(ease_label(Pace::Slow, Pace::Slow), "slow out, slow in");
    }

    #[test]
    fn formats_are_known_by_extension_in_any_case() {
        use std::path::Path;
        assert_eq!(Format::from_path(Path::new("a/chart.PNG")), Some(Format::Png));
        assert_eq!(Format::from_path(Path::new("chart.svg")), Some(Format::Svg));
        assert_eq!(Format::from_path(Path::new("chart.pdf")), None);
        assert_eq!(Format::from_path(Path::new("chart")), None);
    }
}
