//! A small PNG line-chart plotter for the benchmark: linear or log axes, one line (with
//! markers) per series, optional per-point labels, horizontal reference lines, a legend and
//! tick labels drawn with the built-in bitmap font ([`super::font`]).

use std::path::Path;

use super::font;
use crate::{Error, Result};

type Rgb = [u8; 3];

const WHITE: Rgb = [255, 255, 255];
const BLACK: Rgb = [20, 20, 20];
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

/// Text is drawn at this many screen pixels per font pixel.
const SCALE: u32 = 2;
const ADVANCE: u32 = (font::GLYPH_W + 1) * SCALE;
/// Left edge of the rotated y-axis title.
const Y_TITLE_X: i64 = 12;
const LINE_H: u32 = (font::GLYPH_H + 1) * SCALE;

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

/// An RGB raster with anti-aliased drawing primitives.
struct Canvas {
    w: u32,
    h: u32,
    px: Vec<Rgb>,
}

impl Canvas {
    fn new(w: u32, h: u32) -> Self {
        Canvas {
            w,
            h,
            px: vec![WHITE; (w * h) as usize],
        }
    }

    fn blend(&mut self, x: i64, y: i64, c: Rgb, a: f64) {
        if x < 0 || y < 0 || x >= self.w as i64 || y >= self.h as i64 || a <= 0.0 {
            return;
        }
        let a = a.min(1.0);
        let p = &mut self.px[(y as u32 * self.w + x as u32) as usize];
        for k in 0..3 {
            p[k] = (p[k] as f64 * (1.0 - a) + c[k] as f64 * a).round() as u8;
        }
    }

    fn rect(&mut self, x0: i64, y0: i64, x1: i64, y1: i64, c: Rgb) {
        for y in y0.max(0)..y1.min(self.h as i64) {
            for x in x0.max(0)..x1.min(self.w as i64) {
                self.blend(x, y, c, 1.0);
            }
        }
    }

    /// A line of width `width` from `a` to `b` (pixel centres at integer + 0.5), optionally
    /// dashed with the given on/off lengths.
    fn line(&mut self, a: (f64, f64), b: (f64, f64), width: f64, c: Rgb, dash: Option<(f64, f64)>) {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len2 = dx * dx + dy * dy;
        let r = width * 0.5;
        let x0 = (a.0.min(b.0) - r - 1.0).floor() as i64;
        let x1 = (a.0.max(b.0) + r + 1.0).ceil() as i64;
        let y0 = (a.1.min(b.1) - r - 1.0).floor() as i64;
        let y1 = (a.1.max(b.1) + r + 1.0).ceil() as i64;
        for y in y0.max(0)..y1.min(self.h as i64) {
            for x in x0.max(0)..x1.min(self.w as i64) {
                let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
                let t = if len2 > 0.0 {
                    (((px - a.0) * dx + (py - a.1) * dy) / len2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                if let Some((on, off)) = dash {
                    let s = t * len2.sqrt();
                    if s % (on + off) > on {
                        continue;
                    }
                }
                let (qx, qy) = (a.0 + t * dx, a.1 + t * dy);
                let d = ((px - qx).powi(2) + (py - qy).powi(2)).sqrt();
                self.blend(x, y, c, r + 0.5 - d);
            }
        }
    }

    /// A filled marker of one of four shapes centred at `p`.
    fn marker(&mut self, p: (f64, f64), shape: usize, c: Rgb) {
        let r = 4.5;
        for y in (p.1 - r - 2.0) as i64..=(p.1 + r + 2.0) as i64 {
            for x in (p.0 - r - 2.0) as i64..=(p.0 + r + 2.0) as i64 {
                let (dx, dy) = (x as f64 + 0.5 - p.0, y as f64 + 0.5 - p.1);
                // Signed distance-like measure per shape: ≤ 0 inside.
                let d = match shape % 4 {
                    0 => (dx * dx + dy * dy).sqrt() - r,
                    1 => dx.abs().max(dy.abs()) - r * 0.85,
                    2 => (dx.abs() + dy.abs()) / std::f64::consts::SQRT_2 - r * 0.8,
                    _ => {
                        // Upward triangle.
                        let k = 0.866;
                        (dy - r * 0.6).max(-dy * 0.5 + dx.abs() * k - r * 0.55)
                    }
                };
                self.blend(x, y, c, 0.5 - d);
            }
        }
    }

    fn text(&mut self, x: i64, y: i64, s: &str, c: Rgb) {
        for (i, ch) in s.chars().enumerate() {
            let ox = x + (i as u32 * ADVANCE) as i64;
            for gy in 0..font::GLYPH_H {
                for gx in 0..font::GLYPH_W {
                    if font::ink(ch, gx, gy) {
                        let (sx, sy) = (ox + (gx * SCALE) as i64, y + (gy * SCALE) as i64);
                        self.rect(sx, sy, sx + SCALE as i64, sy + SCALE as i64, c);
                    }
                }
            }
        }
    }

    /// Text rotated 90° counter-clockwise (reads bottom to top), its first character at the
    /// bottom, the text's top edge at `x`.
    fn text_vertical(&mut self, x: i64, y_bottom: i64, s: &str, c: Rgb) {
        for (i, ch) in s.chars().enumerate() {
            let oy = y_bottom - ((i as u32 + 1) * ADVANCE) as i64;
            for gy in 0..font::GLYPH_H {
                for gx in 0..font::GLYPH_W {
                    if font::ink(ch, gx, gy) {
                        // (gx, gy) → screen (gy, W-1-gx) rotated CCW.
                        let sx = x + (gy * SCALE) as i64;
                        let sy = oy + ((font::GLYPH_W - 1 - gx) * SCALE) as i64 + SCALE as i64;
                        self.rect(sx, sy, sx + SCALE as i64, sy + SCALE as i64, c);
                    }
                }
            }
        }
    }
}

fn text_width(s: &str) -> i64 {
    (s.chars().count() as u32 * ADVANCE) as i64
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

/// An axis mapping data values onto a pixel span.
#[derive(Clone, Copy, Debug)]
struct Axis {
    log: bool,
    lo: f64,
    hi: f64,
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
        }
    }

    /// Position in [0, 1] of data value `v`, or `None` when `v` cannot be shown.
    fn frac(&self, v: f64) -> Option<f64> {
        if !v.is_finite() || (self.log && v <= 0.0) {
            return None;
        }
        let t = if self.log { v.log10() } else { v };
        Some((t - self.lo) / (self.hi - self.lo))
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
}

impl Chart {
    /// Renders the chart to an RGB raster of `w`×`h` pixels (row-major).
    fn draw(&self, w: u32, h: u32) -> Canvas {
        let mut c = Canvas::new(w, h);
        let entries: Vec<&str> = self
            .series
            .iter()
            .map(|s| s.name.as_str())
            .chain(self.hlines.iter().map(|l| l.name.as_str()))
            .collect();
        let legend_w = entries.iter().map(|s| text_width(s)).max().unwrap_or(0) + 50;
        let xs = self
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.0));
        let ys = self
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .chain(self.hlines.iter().map(|l| l.y));
        let ax = Axis::from_values(xs, self.x_log, false);
        let ay = Axis::from_values(ys, self.y_log, self.y_from_zero);
        // Room left of the plot for the widest y tick label and, left of it, the rotated axis
        // title (one glyph high), so that the two never overlap.
        let widest_tick = ay
            .ticks()
            .into_iter()
            .filter(|&(_, major)| major)
            .map(|(v, _)| text_width(&fmt_tick(v)))
            .max()
            .unwrap_or(0);
        let title_w = (font::GLYPH_H * SCALE) as i64;
        let left = (Y_TITLE_X + title_w + 8 + widest_tick + 10).max(96);
        let (right, top, bottom) = (w as i64 - legend_w - 20, 48i64, h as i64 - 64);
        let to_px = |x: f64, y: f64| -> Option<(f64, f64)> {
            let fx = ax.frac(x)?;
            let fy = ay.frac(y)?;
            Some((
                left as f64 + fx * (right - left) as f64,
                bottom as f64 - fy * (bottom - top) as f64,
            ))
        };

        // Grid and ticks.
        for (v, major) in ax.ticks() {
            let Some(f) = ax.frac(v) else { continue };
            let x = left as f64 + f * (right - left) as f64;
            let col = if major { GRID } else { GRID_MINOR };
            c.line((x, top as f64), (x, bottom as f64), 1.0, col, None);
            c.line(
                (x, bottom as f64),
                (x, bottom as f64 + if major { 6.0 } else { 3.0 }),
                1.0,
                AXIS,
                None,
            );
            if major {
                let s = fmt_tick(v);
                c.text(x as i64 - text_width(&s) / 2, bottom + 10, &s, BLACK);
            }
        }
        for (v, major) in ay.ticks() {
            let Some(f) = ay.frac(v) else { continue };
            let y = bottom as f64 - f * (bottom - top) as f64;
            let col = if major { GRID } else { GRID_MINOR };
            c.line((left as f64, y), (right as f64, y), 1.0, col, None);
            c.line(
                (left as f64 - if major { 6.0 } else { 3.0 }, y),
                (left as f64, y),
                1.0,
                AXIS,
                None,
            );
            if major {
                let s = fmt_tick(v);
                c.text(left - 10 - text_width(&s), y as i64 - 7, &s, BLACK);
            }
        }
        // Frame.
        let (l, r, t, b) = (left as f64, right as f64, top as f64, bottom as f64);
        c.line((l, b), (r, b), 1.5, AXIS, None);
        c.line((l, t), (l, b), 1.5, AXIS, None);
        c.line((l, t), (r, t), 1.0, AXIS, None);
        c.line((r, t), (r, b), 1.0, AXIS, None);

        // Reference lines.
        for (i, hl) in self.hlines.iter().enumerate() {
            if let Some(f) = ay.frac(hl.y) {
                let y = b - f * (b - t);
                let col = PALETTE[(self.series.len() + i) % PALETTE.len()];
                c.line((l, y), (r, y), 1.5, col, Some((8.0, 6.0)));
            }
        }
        // Series: lines, then markers, then labels.
        for (i, s) in self.series.iter().enumerate() {
            let col = PALETTE[i % PALETTE.len()];
            let pts: Vec<(f64, f64)> = s.points.iter().filter_map(|p| to_px(p.0, p.1)).collect();
            if !s.markers_only {
                for w2 in pts.windows(2) {
                    c.line(w2[0], w2[1], 2.5, col, None);
                }
            }
            for p in &pts {
                c.marker(*p, i, col);
            }
        }
        for (i, s) in self.series.iter().enumerate() {
            let col = PALETTE[i % PALETTE.len()];
            for (p, label) in s.points.iter().zip(&s.labels) {
                if let Some(q) = to_px(p.0, p.1) {
                    let tx = (q.0 as i64 + 8).min(right - text_width(label) - 2);
                    // Even series label above their points, odd ones below.
                    let ty = if i % 2 == 0 {
                        q.1 as i64 - 20
                    } else {
                        q.1 as i64 + 6
                    };
                    c.text(tx, ty, label, col);
                }
            }
        }

        // Title and axis labels.
        c.text(left, 14, &self.title, BLACK);
        c.text(
            (left + right) / 2 - text_width(&self.x_label) / 2,
            h as i64 - 28,
            &self.x_label,
            BLACK,
        );
        c.text_vertical(
            Y_TITLE_X,
            (top + bottom) / 2 + text_width(&self.y_label) / 2,
            &self.y_label,
            BLACK,
        );

        // Legend, right of the plot.
        let lx = right + 20;
        let mut ly = top + 4;
        for (i, s) in self.series.iter().enumerate() {
            let col = PALETTE[i % PALETTE.len()];
            let yc = ly as f64 + 7.0;
            if !s.markers_only {
                c.line((lx as f64, yc), (lx as f64 + 30.0, yc), 2.5, col, None);
            }
            c.marker((lx as f64 + 15.0, yc), i, col);
            c.text(lx + 40, ly, &s.name, BLACK);
            ly += LINE_H as i64 + 4;
        }
        for (i, hl) in self.hlines.iter().enumerate() {
            let col = PALETTE[(self.series.len() + i) % PALETTE.len()];
            let yc = ly as f64 + 7.0;
            c.line(
                (lx as f64, yc),
                (lx as f64 + 30.0, yc),
                1.5,
                col,
                Some((8.0, 6.0)),
            );
            c.text(lx + 40, ly, &hl.name, BLACK);
            ly += LINE_H as i64 + 4;
        }
        c
    }

    /// Writes the chart as a PNG of `w`×`h` pixels (atomically).
    pub fn save(&self, path: &Path, w: u32, h: u32) -> Result<()> {
        let c = self.draw(w, h);
        let mut img = image::RgbImage::new(w, h);
        for (i, p) in c.px.iter().enumerate() {
            img.put_pixel(i as u32 % w, i as u32 / w, image::Rgb(*p));
        }
        crate::output::atomic_write(path, |tmp| {
            img.save_with_format(tmp, image::ImageFormat::Png)
                .map_err(|e| Error::Other(format!("{}: cannot write PNG: {e}", path.display())))
        })
    }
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
        assert!(a.frac(1e-4).unwrap() > 0.0 && a.frac(1e-1).unwrap() < 1.0);
    }

    #[test]
    fn a_chart_draws_its_series() {
        let ch = Chart {
            title: "t".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            x_log: true,
            y_log: true,
            series: vec![Series {
                name: "a".into(),
                points: vec![(1.0, 1.0), (10.0, 0.1)],
                ..Default::default()
            }],
            ..Default::default()
        };
        let c = ch.draw(400, 300);
        let coloured = c.px.iter().filter(|p| **p == PALETTE[0]).count();
        assert!(coloured > 50);
    }

    /// Long y tick labels (`0.002`, `5e-4`) stay clear of the rotated y-axis title's column.
    #[test]
    fn y_ticks_leave_room_for_the_axis_title() {
        let ch = Chart {
            title: "t".into(),
            x_label: "x".into(),
            y_label: String::new(),
            x_log: true,
            y_log: true,
            series: vec![Series {
                name: "a".into(),
                points: vec![(0.2, 0.012), (5.0, 2e-4)],
                ..Default::default()
            }],
            ..Default::default()
        };
        let c = ch.draw(1000, 620);
        let column = Y_TITLE_X + (font::GLYPH_H * SCALE) as i64;
        for y in 0..c.h as usize {
            for x in 0..column as usize {
                assert_ne!(c.px[y * c.w as usize + x], BLACK, "ink at ({x}, {y})");
            }
        }
    }
}
