//! PNG line charts drawn with `plotters` on its bitmap backend: linear or log axes, one line
//! with markers per series (or markers alone), optional per-point labels, dashed horizontal
//! reference lines, a legend right of the plot, tick labels and a colour-blind palette.
//!
//! [`Chart::save`] draws what the benchmark needs. [`Chart::save_with`] adds, through a
//! [`Layout`], what `examples/stability_charts.rs` needs on top: named categories along x,
//! fixed axis ranges, a "0" line under a log y axis, dashed series.
//!
//! Text is DejaVu Sans, bundled in `assets/` (licence in `assets/README.md`) and compiled in,
//! so that a chart renders the same on a machine without system fonts, CI included.

use std::path::Path;
use std::sync::OnceLock;

use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, Ranged, ValueFormatter};
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::{Error, Result};

type Rgb = [u8; 3];

const BLACK_INK: Rgb = [20, 20, 20];
const GRID: Rgb = [225, 225, 225];
const GRID_MINOR: Rgb = [243, 243, 243];
const AXIS: Rgb = [90, 90, 90];

/// Series colours, chosen to stay apart for colour-blind readers and in greyscale.
const PALETTE: [Rgb; 8] = [
    [0, 114, 178],
    [213, 94, 0],
    [0, 158, 115],
    [204, 121, 167],
    [230, 159, 0],
    [86, 180, 233],
    [120, 120, 120],
    [0, 0, 0],
];

/// Font sizes in pixels: title, axis titles, tick and legend text, per-point labels.
const TITLE_PX: u32 = 20;
const DESC_PX: u32 = 16;
const TEXT_PX: u32 = 14;
const LABEL_PX: u32 = 12;
/// Dash and gap lengths of reference lines and dashed series, in pixels.
const DASH: (u32, u32) = (8, 6);

/// The family name the bundled font is registered under.
const FONT: &str = "snell-dejavu-sans";
static FONT_BYTES: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// Registers the bundled font with `plotters` (once per process) and returns its family name,
/// for any code that draws text with `plotters` (the heat map of [`crate::compare`] too).
pub fn font_family() -> Result<&'static str> {
    static OK: OnceLock<bool> = OnceLock::new();
    let ok = *OK.get_or_init(|| {
        plotters::style::register_font(FONT, FontStyle::Normal, FONT_BYTES).is_ok()
    });
    if ok {
        Ok(FONT)
    } else {
        Err(Error::Other(
            "the bundled chart font assets/DejaVuSans.ttf does not parse".into(),
        ))
    }
}

/// A `plotters` error as the crate's error.
pub(crate) fn draw_error(e: impl std::fmt::Display) -> Error {
    Error::Other(format!("drawing a chart: {e}"))
}

/// One line of a chart.
#[derive(Clone, Debug, Default)]
pub struct Series {
    pub name: String,
    /// Points in data units; non-finite (or, on a log axis, non-positive) ones are skipped.
    pub points: Vec<(f64, f64)>,
    /// Optional text drawn next to each point (same length as `points`, or empty).
    pub labels: Vec<String>,
    /// Draw only markers, no connecting line.
    pub markers_only: bool,
}

/// A horizontal reference line (e.g. a target) with its legend text.
#[derive(Clone, Debug)]
pub struct HLine {
    pub y: f64,
    pub name: String,
}

/// A chart: axes, series, reference lines.
#[derive(Clone, Debug, Default)]
pub struct Chart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub x_log: bool,
    pub y_log: bool,
    pub series: Vec<Series>,
    pub hlines: Vec<HLine>,
    /// On a linear y axis, include 0 in the range.
    pub y_from_zero: bool,
}

/// Layout beyond [`Chart`]'s own fields; the default draws exactly what [`Chart::save`] draws.
#[derive(Clone, Debug, Default)]
pub struct Layout {
    /// Names of the categories at x = 0, 1, 2, …: they replace the numeric x tick labels (and
    /// `x_log` is ignored). Points may sit between categories, to keep series apart.
    pub x_categories: Vec<String>,
    /// The x range in data units instead of the data's extent (numeric axes only).
    pub x_range: Option<(f64, f64)>,
    /// The y range in data units instead of the data's extent.
    pub y_range: Option<(f64, f64)>,
    /// On a log y axis: values at or below the bottom of the range, 0 included, are drawn on
    /// the bottom line, which is labelled "0" (a count of failures that drops to none stays
    /// visible). Without `y_range` the bottom is the decade below the smallest positive value.
    pub y_zero_floor: bool,
    /// Indices into [`Chart::series`] of the series drawn with dashed lines.
    pub dashed: Vec<usize>,
}

/// A compact tick label: plain decimals between 1e-3 and 1e5, else `2e-5` style.
pub fn fmt_tick(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        let e = a.log10().floor() as i32;
        let m = v / 10f64.powi(e);
        let mr = (m * 10.0).round() / 10.0;
        if (mr - mr.round()).abs() < 1e-9 {
            return format!("{}e{}", mr.round() as i64, e);
        }
        return format!("{mr}e{e}");
    }
    // Three significant digits, trailing zeros trimmed.
    let digits = (3 - 1 - a.log10().floor() as i32).max(0) as usize;
    let s = format!("{v:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// An axis in plotting units: log10 of the data on a log axis, the data itself otherwise.
#[derive(Clone, Copy, Debug)]
struct Axis {
    log: bool,
    lo: f64,
    hi: f64,
    /// Zero floor: values below `lo` (and 0) are drawn at `lo`, labelled "0".
    floor: bool,
}

impl Axis {
    fn from_values(values: impl Iterator<Item = f64>, log: bool, from_zero: bool) -> Axis {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for v in values {
            if !v.is_finite() || (log && v <= 0.0) {
                continue;
            }
            let t = if log { v.log10() } else { v };
            lo = lo.min(t);
            hi = hi.max(t);
        }
        if !lo.is_finite() {
            (lo, hi) = (0.0, 1.0);
        }
        if !log && from_zero {
            lo = lo.min(0.0);
            hi = hi.max(0.0);
        }
        if hi - lo < 1e-12 {
            let pad = if log { 0.5 } else { lo.abs().max(1.0) * 0.1 };
            lo -= pad;
            hi += pad;
        }
        let pad = (hi - lo) * 0.06;
        let lo_padded = if !log && from_zero && lo == 0.0 {
            0.0
        } else {
            lo - pad
        };
        Axis {
            log,
            lo: lo_padded,
            hi: hi + pad,
            floor: false,
        }
    }

    /// The axis of `values` under a layout's fixed range and zero floor.
    fn with_layout(
        values: impl Iterator<Item = f64> + Clone,
        log: bool,
        from_zero: bool,
        range: Option<(f64, f64)>,
        zero_floor: bool,
    ) -> Axis {
        let floor = log && zero_floor;
        let mut a = match range {
            Some((lo, hi)) if !log || (lo > 0.0 && hi > lo) => Axis {
                log,
                lo: if log { lo.log10() } else { lo },
                hi: if log { hi.log10() } else { hi },
                floor,
            },
            _ => Axis::from_values(values.clone(), log, from_zero),
        };
        if floor && range.is_none() {
            // One decade below the smallest positive value, on a decade, so that the "0" line
            // is a tick of its own.
            let min = values
                .filter(|v| v.is_finite() && *v > 0.0)
                .fold(f64::INFINITY, f64::min);
            a.lo = if min.is_finite() {
                min.log10().floor() - 1.0
            } else {
                a.lo
            };
            a.floor = true;
        }
        a
    }

    /// The plotting coordinate of data value `v`, or `None` when `v` cannot be shown.
    fn coord(&self, v: f64) -> Option<f64> {
        if !v.is_finite() || v.is_nan() {
            return None;
        }
        if !self.log {
            return Some(v);
        }
        if v <= 0.0 {
            return self.floor.then_some(self.lo);
        }
        let t = v.log10();
        Some(if self.floor { t.max(self.lo) } else { t })
    }

    /// The label of the tick at plotting coordinate `t`.
    fn label(&self, t: f64) -> String {
        if self.floor && (t - self.lo).abs() < 1e-9 {
            return "0".into();
        }
        fmt_tick(if self.log { 10f64.powf(t) } else { t })
    }

    /// Ticks: (value, labelled?) inside the range.
    fn ticks(&self) -> Vec<(f64, bool)> {
        let mut out = Vec::new();
        if self.log {
            let span = self.hi - self.lo;
            let labelled: &[u32] = if span < 0.8 {
                &[1, 2, 3, 4, 5, 6, 7, 8, 9]
            } else if span < 2.2 {
                &[1, 2, 5]
            } else {
                &[1]
            };
            let step = if span > 8.0 {
                (span / 6.0).ceil() as i32
            } else {
                1
            };
            for d in self.lo.floor() as i32..=self.hi.ceil() as i32 {
                for m in 1..10u32 {
                    let v = m as f64 * 10f64.powi(d);
                    let t = v.log10();
                    if t < self.lo - 1e-9 || t > self.hi + 1e-9 {
                        continue;
                    }
                    let major = labelled.contains(&m) && (m != 1 || d.rem_euclid(step) == 0);
                    if step > 1 && m != 1 {
                        continue;
                    }
                    out.push((v, major));
                }
            }
        } else {
            let span = self.hi - self.lo;
            let raw = span / 6.0;
            let mag = 10f64.powf(raw.log10().floor());
            let step = [1.0, 2.0, 2.5, 5.0, 10.0]
                .iter()
                .map(|m| m * mag)
                .find(|s| span / s <= 7.0)
                .unwrap_or(10.0 * mag);
            let mut v = (self.lo / step).ceil() * step;
            while v <= self.hi + 1e-9 * span {
                out.push((if v.abs() < step * 1e-9 { 0.0 } else { v }, true));
                v += step;
            }
        }
        out
    }

    /// Major and minor ticks in plotting coordinates.
    fn key_points(&self) -> (Vec<f64>, Vec<f64>) {
        let (mut major, mut minor) = (vec![], vec![]);
        for (v, m) in self.ticks() {
            let t = if self.log { v.log10() } else { v };
            if m {
                major.push(t);
            } else {
                minor.push(t);
            }
        }
        if self.floor && major.first().is_none_or(|t| (t - self.lo).abs() > 1e-9) {
            major.insert(0, self.lo);
        }
        (major, minor)
    }
}

fn rgb(c: Rgb) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}

fn colour(i: usize) -> RGBColor {
    rgb(PALETTE[i % PALETTE.len()])
}

/// The marker shape of series `i`: it changes when the palette wraps, so that no two of the
/// first 32 series look alike.
fn shape(i: usize) -> usize {
    i + i / PALETTE.len()
}

/// A filled marker of one of four shapes (circle, square, diamond, triangle) centred on the
/// pixel `at`.
fn marker(at: (i32, i32), shape: usize, c: RGBColor) -> Polygon<(i32, i32)> {
    let pts: Vec<(i32, i32)> = match shape % 4 {
        0 => (0..16)
            .map(|k| {
                let a = k as f64 * std::f64::consts::TAU / 16.0;
                (
                    (4.5 * a.cos()).round() as i32,
                    (4.5 * a.sin()).round() as i32,
                )
            })
            .collect(),
        1 => vec![(-4, -4), (4, -4), (4, 4), (-4, 4)],
        2 => vec![(0, -5), (5, 0), (0, 5), (-5, 0)],
        _ => vec![(0, -5), (5, 4), (-5, 4)],
    };
    Polygon::new(
        pts.into_iter()
            .map(|(x, y)| (at.0 + x, at.1 + y))
            .collect::<Vec<_>>(),
        c.filled(),
    )
}

/// A dashed polyline in pixels.
fn dashed<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    pts: Vec<(i32, i32)>,
    style: ShapeStyle,
) -> Result<()> {
    for e in DashedLineSeries::new(pts, DASH.0, DASH.1, style) {
        area.draw(&e).map_err(draw_error)?;
    }
    Ok(())
}

/// A linear axis in plotting units whose grid lines and ticks are exactly the given ones
/// (`plotters`' own key points would pick other values on a log axis).
struct Ticked {
    lo: f64,
    hi: f64,
    major: Vec<f64>,
    minor: Vec<f64>,
}

impl Ranged for Ticked {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, v: &f64, limit: (i32, i32)) -> i32 {
        let f = (v - self.lo) / (self.hi - self.lo);
        limit.0 + (f * (limit.1 - limit.0) as f64).round() as i32
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.minor.clone()
        } else {
            self.major.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.lo..self.hi
    }
}

impl ValueFormatter<f64> for Ticked {
    fn format(v: &f64) -> String {
        fmt_tick(*v)
    }
}

impl Chart {
    fn legend_entries(&self) -> impl Iterator<Item = &str> {
        self.series
            .iter()
            .map(|s| s.name.as_str())
            .chain(self.hlines.iter().map(|l| l.name.as_str()))
    }

    /// Draws the chart into an RGB buffer of `w`×`h` pixels (row-major).
    fn draw(&self, layout: &Layout, w: u32, h: u32) -> Result<Vec<u8>> {
        let family = font_family()?;
        let font = |px: u32| (family, px).into_font().color(&rgb(BLACK_INK));
        let mut buf = vec![255u8; (w as usize) * (h as usize) * 3];
        {
            let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
            let width = |s: &str, px: u32| -> Result<i32> {
                Ok(root.estimate_text_size(s, &font(px)).map_err(draw_error)?.0 as i32)
            };

            let categories = !layout.x_categories.is_empty();
            let xs = self
                .series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.0));
            let ys = self
                .series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.1))
                .chain(self.hlines.iter().map(|l| l.y));
            let ax = if categories {
                let n = layout.x_categories.len() as f64;
                Axis {
                    log: false,
                    lo: -0.5,
                    hi: n - 0.5,
                    floor: false,
                }
            } else {
                Axis::with_layout(xs, self.x_log, false, layout.x_range, false)
            };
            let ay = Axis::with_layout(
                ys,
                self.y_log,
                self.y_from_zero,
                layout.y_range,
                layout.y_zero_floor,
            );
            let (x_major, x_minor) = if categories {
                (
                    (0..layout.x_categories.len()).map(|i| i as f64).collect(),
                    vec![],
                )
            } else {
                ax.key_points()
            };
            let (y_major, y_minor) = ay.key_points();

            // Room for the legend right of the plot, for the widest y tick label left of it
            // and, for category names, for up to three wrapped lines below it.
            let mut legend_w = 0;
            for s in self.legend_entries() {
                legend_w = legend_w.max(width(s, TEXT_PX)?);
            }
            let legend_w = legend_w + 64;
            let mut widest_tick = 0;
            for &t in &y_major {
                widest_tick = widest_tick.max(width(&ay.label(t), TEXT_PX)?);
            }
            let slot =
                (w as i32 - legend_w - widest_tick - 60) / layout.x_categories.len().max(1) as i32;
            let wrapped: Vec<Vec<String>> = layout
                .x_categories
                .iter()
                .map(|c| wrap(c, |s| width(s, TEXT_PX).unwrap_or(0), slot - 6))
                .collect();
            let x_rows = wrapped.iter().map(Vec::len).max().unwrap_or(1) as u32;
            let (plot_area, _) = root.split_horizontally(w as i32 - legend_w);

            let mut chart = ChartBuilder::on(&plot_area)
                .caption(&self.title, font(TITLE_PX))
                .margin(12)
                .x_label_area_size(24 + x_rows * (TEXT_PX + 4) + DESC_PX)
                .y_label_area_size(widest_tick as u32 + 18 + DESC_PX + 8)
                .build_cartesian_2d(
                    Ticked {
                        lo: ax.lo,
                        hi: ax.hi,
                        major: x_major,
                        minor: x_minor,
                    },
                    Ticked {
                        lo: ay.lo,
                        hi: ay.hi,
                        major: y_major.clone(),
                        minor: y_minor,
                    },
                )
                .map_err(draw_error)?;
            let x_fmt = |t: &f64| {
                if categories {
                    String::new()
                } else {
                    ax.label(*t)
                }
            };
            let y_fmt = |t: &f64| ay.label(*t);
            chart
                .configure_mesh()
                .x_desc(&self.x_label)
                .y_desc(&self.y_label)
                .x_label_formatter(&x_fmt)
                .y_label_formatter(&y_fmt)
                .label_style(font(TEXT_PX))
                .axis_desc_style(font(DESC_PX))
                .bold_line_style(rgb(GRID))
                .light_line_style(rgb(GRID_MINOR))
                .axis_style(rgb(AXIS).stroke_width(2))
                .draw()
                .map_err(draw_error)?;

            // Category names, centred under their ticks and wrapped to their slot.
            for (i, lines) in wrapped.iter().enumerate() {
                let (px, py) = chart.backend_coord(&(i as f64, ay.lo));
                for (k, line) in lines.iter().enumerate() {
                    let y = py + 10 + k as i32 * (TEXT_PX as i32 + 4);
                    let x = px - width(line, TEXT_PX)? / 2;
                    root.draw(&Text::new(line.clone(), (x, y), font(TEXT_PX)))
                        .map_err(draw_error)?;
                }
            }

            let x_ends = (ax.lo, ax.hi);
            for (i, hl) in self.hlines.iter().enumerate() {
                let Some(y) = ay.coord(hl.y) else { continue };
                let style = colour(self.series.len() + i).stroke_width(2);
                chart
                    .draw_series(DashedLineSeries::new(
                        [(x_ends.0, y), (x_ends.1, y)],
                        DASH.0,
                        DASH.1,
                        style,
                    ))
                    .map_err(draw_error)?;
            }
            let plotted: Vec<Vec<(f64, f64)>> = self
                .series
                .iter()
                .map(|s| {
                    s.points
                        .iter()
                        .filter_map(|&(x, y)| {
                            let x = if categories { Some(x) } else { ax.coord(x) };
                            Some((x?, ay.coord(y)?))
                        })
                        .collect()
                })
                .collect();
            for (i, (s, pts)) in self.series.iter().zip(&plotted).enumerate() {
                let style = colour(i).stroke_width(3);
                if !s.markers_only {
                    if layout.dashed.contains(&i) {
                        chart
                            .draw_series(DashedLineSeries::new(
                                pts.iter().copied(),
                                DASH.0,
                                DASH.1,
                                style,
                            ))
                            .map_err(draw_error)?;
                    } else {
                        chart
                            .draw_series(LineSeries::new(pts.iter().copied(), style))
                            .map_err(draw_error)?;
                    }
                }
                for p in pts {
                    root.draw(&marker(chart.backend_coord(p), shape(i), colour(i)))
                        .map_err(draw_error)?;
                }
            }
            // Labels last, over every line; even series above their points, odd ones below.
            let right = chart.backend_coord(&(ax.hi, ay.lo)).0;
            for (i, s) in self.series.iter().enumerate() {
                let style = (family, LABEL_PX).into_font().color(&colour(i));
                for (&(x, y), label) in s.points.iter().zip(&s.labels) {
                    let x = if categories { Some(x) } else { ax.coord(x) };
                    let (Some(x), Some(y)) = (x, ay.coord(y)) else {
                        continue;
                    };
                    let (px, py) = chart.backend_coord(&(x, y));
                    let tx = (px + 8).min(right - width(label, LABEL_PX)? - 2);
                    let ty = if i % 2 == 0 { py - 18 } else { py + 6 };
                    root.draw(&Text::new(label.clone(), (tx, ty), style.clone()))
                        .map_err(draw_error)?;
                }
            }

            // Legend, right of the plot, from the top of the plotting area down.
            let top = chart.backend_coord(&(ax.lo, ay.hi)).1;
            let row = TEXT_PX as i32 + 10;
            let legend_x = w as i32 - legend_w + 8;
            for (k, name) in self.legend_entries().enumerate() {
                let y = top + 4 + k as i32 * row;
                let yc = y + TEXT_PX as i32 / 2;
                let line = vec![(legend_x, yc), (legend_x + 30, yc)];
                if let Some(s) = self.series.get(k) {
                    let style = colour(k).stroke_width(3);
                    if layout.dashed.contains(&k) && !s.markers_only {
                        dashed(&root, line, style)?;
                    } else if !s.markers_only {
                        root.draw(&PathElement::new(line, style))
                            .map_err(draw_error)?;
                    }
                    root.draw(&marker((legend_x + 15, yc), shape(k), colour(k)))
                        .map_err(draw_error)?;
                } else {
                    dashed(&root, line, colour(k).stroke_width(2))?;
                }
                root.draw(&Text::new(
                    name.to_string(),
                    (legend_x + 40, y - 1),
                    font(TEXT_PX),
                ))
                .map_err(draw_error)?;
            }
            root.present().map_err(draw_error)?;
        }
        Ok(buf)
    }

    /// Writes the chart as a PNG of `w`×`h` pixels (atomically).
    pub fn save(&self, path: &Path, w: u32, h: u32) -> Result<()> {
        self.save_with(&Layout::default(), path, w, h)
    }

    /// [`Chart::save`] with the extras of `layout`.
    pub fn save_with(&self, layout: &Layout, path: &Path, w: u32, h: u32) -> Result<()> {
        let buf = self.draw(layout, w, h)?;
        write_png(path, buf, w, h)
    }
}

/// Writes an RGB8 buffer of `w`×`h` pixels as a PNG, atomically.
pub(crate) fn write_png(path: &Path, buf: Vec<u8>, w: u32, h: u32) -> Result<()> {
    let img = image::RgbImage::from_raw(w, h, buf).ok_or_else(|| {
        Error::Other(format!(
            "{}: pixel buffer of the wrong size",
            path.display()
        ))
    })?;
    crate::output::atomic_write(path, |tmp| {
        img.save_with_format(tmp, image::ImageFormat::Png)
            .map_err(|e| Error::Other(format!("{}: cannot write PNG: {e}", path.display())))
    })
}

/// `text` broken at spaces into lines no wider than `max` pixels (a word wider than that gets
/// a line of its own).
fn wrap(text: &str, width: impl Fn(&str) -> i32, max: i32) -> Vec<String> {
    let mut lines: Vec<String> = vec![];
    for word in text.split(' ') {
        match lines.last_mut() {
            Some(l) if width(&format!("{l} {word}")) <= max => {
                l.push(' ');
                l.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_labels_are_compact() {
        assert_eq!(fmt_tick(0.01), "0.01");
        assert_eq!(fmt_tick(1000.0), "1000");
        assert_eq!(fmt_tick(2.5), "2.5");
        assert_eq!(fmt_tick(1e-5), "1e-5");
        assert_eq!(fmt_tick(1e6), "1e6");
        assert_eq!(fmt_tick(0.25), "0.25");
    }

    #[test]
    fn log_axis_has_decade_ticks() {
        let a = Axis::from_values([1e-4, 1e-1].into_iter(), true, false);
        let majors: Vec<f64> = a.ticks().iter().filter(|t| t.1).map(|t| t.0).collect();
        assert!(
            majors.iter().any(|v| (v - 1e-3).abs() < 1e-12),
            "{majors:?}"
        );
        assert!(a.lo < -4.0 && a.hi > -1.0);
    }

    #[test]
    fn a_zero_floor_puts_zero_on_the_bottom_line() {
        let a = Axis::with_layout([0.0, 1e-3, 0.5].into_iter(), true, false, None, true);
        assert_eq!(a.lo, -4.0);
        assert_eq!(a.coord(0.0), Some(-4.0));
        assert_eq!(a.coord(1e-6), Some(-4.0));
        assert_eq!(a.label(a.lo), "0");
        assert_eq!(a.key_points().0[0], -4.0);
        let fixed = Axis::with_layout([0.0].into_iter(), true, false, Some((1e-4, 1.0)), true);
        assert_eq!((fixed.lo, fixed.hi), (-4.0, 0.0));
    }

    #[test]
    fn labels_wrap_at_spaces() {
        let w = |s: &str| s.len() as i32;
        assert_eq!(wrap("bunny x100 at 1e5", w, 10), ["bunny x100", "at 1e5"]);
        assert_eq!(wrap("icosphere", w, 3), ["icosphere"]);
    }

    fn sample_chart() -> Chart {
        Chart {
            title: "Error against time".into(),
            x_label: "seconds".into(),
            y_label: "relative MSE".into(),
            x_log: true,
            y_log: true,
            series: vec![
                Series {
                    name: "snell".into(),
                    points: vec![(0.2, 0.012), (1.0, 2e-3), (5.0, 2e-4)],
                    labels: vec!["4 spp".into(), "16 spp".into(), "64 spp".into()],
                    ..Default::default()
                },
                Series {
                    name: "Mitsuba".into(),
                    points: vec![(0.3, 0.01), (1.5, 1.8e-3), (7.0, 2.2e-4)],
                    markers_only: true,
                    ..Default::default()
                },
            ],
            hlines: vec![HLine {
                y: 1e-3,
                name: "target".into(),
            }],
            ..Default::default()
        }
    }

    #[test]
    fn a_chart_draws_its_series_and_text() {
        let buf = sample_chart().draw(&Layout::default(), 800, 500).unwrap();
        let px: Vec<Rgb> = buf.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
        let count = |c: Rgb| px.iter().filter(|p| **p == c).count();
        assert!(count(PALETTE[0]) > 300, "first series");
        assert!(count(PALETTE[1]) > 100, "second series' markers");
        assert!(count(PALETTE[2]) > 100, "reference line");
        assert!(count(BLACK_INK) > 200, "text");
    }

    /// Writes the sample chart (`SNELL_PLOT_SAMPLE=/tmp/chart.png` to keep it and look at it).
    #[test]
    fn a_chart_is_written_as_png() {
        let path = std::env::var_os("SNELL_PLOT_SAMPLE")
            .map(std::path::PathBuf::from)
            .unwrap_or_else(|| {
                std::env::temp_dir().join(format!("snell-plot-{}.png", std::process::id()))
            });
        sample_chart().save(&path, 1000, 620).unwrap();
        let img = image::open(&path).unwrap();
        assert_eq!((img.width(), img.height()), (1000, 620));
        if std::env::var_os("SNELL_PLOT_SAMPLE").is_none() {
            let _ = std::fs::remove_file(&path);
        }
    }
}
