//! Image comparison: the numbers behind `snell compare` and the agreement tests against Mitsuba.
//!
//! Every metric is a plain statistic over the R, G, B channels of two equally sized linear HDR
//! images, a *test* image and a *reference*. A pixel with any non-finite channel in either image
//! is counted (per image) and left out of every sum, so one NaN cannot hide the rest of the
//! picture. The comparison is a measurement, never a verdict: thresholds belong to the caller.

use std::fmt;
use std::path::Path;

use plotters::prelude::*;

use crate::{Error, Result};

/// Side length of the square blocks of [`Metrics::block_rel_error`].
pub const BLOCK: u32 = 8;

/// Stabiliser of the relative errors: small next to 1, so that values near 0 do not blow up.
const REL_EPS: f64 = 0.01;

/// Agreement of a test image with a reference.
///
/// Definitions (sums run over pixels where both images are finite; `a` = test, `b` = reference,
/// per channel unless stated otherwise):
/// - `rmse` = √(mean (a−b)²)
/// - `rel_mse` = mean (a−b)² / (b² + 0.01)
/// - `mae` = mean |a−b|
/// - `brightness_ratio` = mean a / mean b (1 when both are 0, +∞ when only `b` is 0)
/// - `block_rel_error`: the image is cut into 8×8 blocks (the last row and column of blocks may
///   be smaller). For each block with at least one finite pixel, `A` and `B` are the means of the
///   test and reference over that block's pixels and channels. The block's error is
///   |A − B| / (|B| + ε) with ε = 0.01 · |mean b| (the reference's image mean), so a dark block
///   is judged against a fraction of the image's brightness rather than its own near-zero level.
///   `block_rel_error` is the mean of the block errors.
/// - `nonfinite_test` / `nonfinite_ref`: pixels with a NaN or infinite channel, per image.
#[derive(Clone, Debug, PartialEq)]
pub struct Metrics {
    pub rmse: f64,
    pub rel_mse: f64,
    pub mae: f64,
    pub brightness_ratio: f64,
    pub block_rel_error: f64,
    pub nonfinite_test: usize,
    pub nonfinite_ref: usize,
    pub width: u32,
    pub height: u32,
}

impl Metrics {
    /// One JSON object with every field; non-finite numbers become `null`.
    pub fn to_json(&self) -> String {
        serde_json::json!({
            "width": self.width,
            "height": self.height,
            "rmse": self.rmse,
            "rel_mse": self.rel_mse,
            "mae": self.mae,
            "brightness_ratio": self.brightness_ratio,
            "block_rel_error": self.block_rel_error,
            "nonfinite_test": self.nonfinite_test,
            "nonfinite_ref": self.nonfinite_ref,
        })
        .to_string()
    }
}

impl fmt::Display for Metrics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "size               {}×{}", self.width, self.height)?;
        writeln!(f, "RMSE               {:.6}", self.rmse)?;
        writeln!(f, "relative MSE       {:.6}", self.rel_mse)?;
        writeln!(f, "MAE                {:.6}", self.mae)?;
        writeln!(
            f,
            "brightness ratio   {:.5} ({:+.3}%)",
            self.brightness_ratio,
            (self.brightness_ratio - 1.0) * 100.0
        )?;
        writeln!(
            f,
            "8×8 block error    {:.5} ({:.3}%)",
            self.block_rel_error,
            self.block_rel_error * 100.0
        )?;
        write!(
            f,
            "non-finite pixels  test {}, reference {}",
            self.nonfinite_test, self.nonfinite_ref
        )
    }
}

fn finite(p: &[f32; 3]) -> bool {
    p.iter().all(|c| c.is_finite())
}

fn channel_mean(p: &[f32; 3]) -> f64 {
    (p[0] as f64 + p[1] as f64 + p[2] as f64) / 3.0
}

/// Compares `test` against `reference`, both `w`×`h` row-major RGB; see [`Metrics`].
///
/// Slices shorter than `w·h` are compared over the pixels both have (callers that read files
/// get a size check from [`compare_files`]); a pixel outside both counts as absent, not as an
/// error.
pub fn compare(test: &[[f32; 3]], reference: &[[f32; 3]], w: u32, h: u32) -> Metrics {
    let n = (w as usize)
        .saturating_mul(h as usize)
        .min(test.len())
        .min(reference.len());
    let (test, reference) = (&test[..n], &reference[..n]);

    let nonfinite_test = test.iter().filter(|p| !finite(p)).count();
    let nonfinite_ref = reference.iter().filter(|p| !finite(p)).count();

    let mut count = 0usize;
    let (mut se, mut rel, mut ae, mut sum_a, mut sum_b) = (0.0f64, 0.0, 0.0, 0.0, 0.0);
    for (a, b) in test.iter().zip(reference) {
        if !(finite(a) && finite(b)) {
            continue;
        }
        count += 1;
        for c in 0..3 {
            let (x, y) = (a[c] as f64, b[c] as f64);
            let d = x - y;
            se += d * d;
            rel += d * d / (y * y + REL_EPS);
            ae += d.abs();
            sum_a += x;
            sum_b += y;
        }
    }
    let samples = (count * 3) as f64;
    let mean = |s: f64| if count == 0 { 0.0 } else { s / samples };
    let (mean_a, mean_b) = (mean(sum_a), mean(sum_b));
    let brightness_ratio = if mean_b != 0.0 {
        mean_a / mean_b
    } else if mean_a == 0.0 {
        1.0
    } else {
        f64::INFINITY
    };

    Metrics {
        rmse: mean(se).sqrt(),
        rel_mse: mean(rel),
        mae: mean(ae),
        brightness_ratio,
        block_rel_error: block_error(test, reference, w as usize, n, mean_b.abs() * REL_EPS),
        nonfinite_test,
        nonfinite_ref,
        width: w,
        height: h,
    }
}

/// Mean relative error of 8×8 block means; `n` pixels present, `eps` the absolute stabiliser.
fn block_error(test: &[[f32; 3]], reference: &[[f32; 3]], w: usize, n: usize, eps: f64) -> f64 {
    if w == 0 || n == 0 {
        return 0.0;
    }
    let rows = n.div_ceil(w);
    let b = BLOCK as usize;
    let (mut total, mut blocks) = (0.0f64, 0usize);
    for by in (0..rows).step_by(b) {
        for bx in (0..w).step_by(b) {
            let (mut sa, mut sb, mut k) = (0.0f64, 0.0f64, 0usize);
            for y in by..(by + b).min(rows) {
                for x in bx..(bx + b).min(w) {
                    let i = y * w + x;
                    if i >= n || !(finite(&test[i]) && finite(&reference[i])) {
                        continue;
                    }
                    sa += channel_mean(&test[i]);
                    sb += channel_mean(&reference[i]);
                    k += 1;
                }
            }
            if k == 0 {
                continue;
            }
            let (ma, mb) = (sa / k as f64, sb / k as f64);
            let denom = mb.abs() + eps;
            // An all-black reference and an all-black test agree; anything else against a
            // zero denominator is as wrong as it gets.
            total += if denom > 0.0 {
                (ma - mb).abs() / denom
            } else if ma == mb {
                0.0
            } else {
                1.0
            };
            blocks += 1;
        }
    }
    if blocks == 0 {
        0.0
    } else {
        total / blocks as f64
    }
}

type FlatLayer = exr::prelude::Layer<exr::prelude::AnyChannels<exr::prelude::FlatSamples>>;

fn find_channel<'a>(
    layer: &'a FlatLayer,
    name: &str,
) -> Option<&'a exr::prelude::AnyChannel<exr::prelude::FlatSamples>> {
    layer.channel_data.list.iter().find(|c| c.name.eq(name))
}

/// Reads the beauty R, G, B channels of an EXR as f32, whatever their pixel type.
///
/// Takes the first layer (part) that has channels named exactly `R`, `G` and `B`, preferring
/// a layer without a layer name (the top level); snell's files, Mitsuba's `hdrfilm` output and
/// multi-part files all qualify. Returns `(width, height, pixels)` in row-major order.
pub fn read_rgb_exr(path: impl AsRef<Path>) -> Result<(u32, u32, Vec<[f32; 3]>)> {
    let path = path.as_ref();
    let image = exr::prelude::read_all_flat_layers_from_file(path).map_err(|e| match e {
        exr::error::Error::Io(io) => Error::io(path, io),
        other => Error::bad(path, "EXR", other.to_string()),
    })?;
    let mut layers: Vec<_> = image.layer_data.iter().collect();
    // Stable sort: unnamed (top-level) layers first, file order otherwise.
    layers.sort_by_key(|l| l.attributes.layer_name.is_some());
    for layer in layers {
        let (Some(r), Some(g), Some(b)) = (
            find_channel(layer, "R"),
            find_channel(layer, "G"),
            find_channel(layer, "B"),
        ) else {
            continue;
        };
        let (w, h) = (layer.size.0, layer.size.1);
        let n = w * h;
        for c in [r, g, b] {
            if c.sample_data.len() != n {
                return Err(Error::bad(
                    path,
                    format!("channel {}", c.name),
                    format!(
                        "{} samples for a {w}×{h} layer (subsampled channels are not supported)",
                        c.sample_data.len()
                    ),
                ));
            }
        }
        let (Ok(wu), Ok(hu)) = (u32::try_from(w), u32::try_from(h)) else {
            return Err(Error::bad(path, "data window", "image too large"));
        };
        let mut pixels = vec![[0f32; 3]; n];
        for (k, c) in [r, g, b].into_iter().enumerate() {
            for (p, v) in pixels.iter_mut().zip(c.sample_data.values_as_f32()) {
                p[k] = v;
            }
        }
        return Ok((wu, hu, pixels));
    }
    Err(Error::bad(
        path,
        "channels",
        "no layer has channels named R, G and B",
    ))
}

/// Reads two EXRs with [`read_rgb_exr`] and compares them; different sizes are an error.
pub fn compare_files(test: impl AsRef<Path>, reference: impl AsRef<Path>) -> Result<Metrics> {
    let (test, reference) = (test.as_ref(), reference.as_ref());
    let (tw, th, a) = read_rgb_exr(test)?;
    let (rw, rh, b) = read_rgb_exr(reference)?;
    if (tw, th) != (rw, rh) {
        return Err(Error::bad(
            test,
            "image size",
            format!(
                "{tw}×{th} differs from {} ({rw}×{rh}); compare needs images of the same size",
                reference.display()
            ),
        ));
    }
    Ok(compare(&a, &b, tw, th))
}

// ---------------------------------------------------------------------------------------------
// Heat map

/// Relative errors at the left and right ends of the (logarithmic) legend.
const HEAT_MIN: f64 = 1e-3;
const HEAT_MAX: f64 = 1.0;
/// Colour of pixels that are non-finite in either image.
const NONFINITE_RGB: [u8; 3] = [255, 0, 255];
/// Legend geometry, in output pixels.
const MIN_CANVAS_W: usize = 200;
const MARGIN: usize = 8;
const BAR_H: usize = 10;
const TICK_H: usize = 4;
/// Pixel size of the legend's tick labels.
const LABEL_PX: usize = 12;

/// Stops of the false-colour ramp (dark violet → blue → teal → green → yellow), evenly spaced.
const RAMP: [[f64; 3]; 5] = [
    [68.0, 1.0, 84.0],
    [59.0, 82.0, 139.0],
    [33.0, 145.0, 140.0],
    [94.0, 201.0, 98.0],
    [253.0, 231.0, 37.0],
];

fn ramp(t: f64) -> [u8; 3] {
    let t = t.clamp(0.0, 1.0) * (RAMP.len() - 1) as f64;
    let i = (t.floor() as usize).min(RAMP.len() - 2);
    let f = t - i as f64;
    let mut out = [0u8; 3];
    for c in 0..3 {
        out[c] = (RAMP[i][c] + (RAMP[i + 1][c] - RAMP[i][c]) * f).round() as u8;
    }
    out
}

/// Position of a relative error on the logarithmic legend, 0 at [`HEAT_MIN`] (and below).
fn heat_t(e: f64) -> f64 {
    // NaN lands here too.
    if e.is_nan() || e <= HEAT_MIN {
        return 0.0;
    }
    (e / HEAT_MIN).log10() / (HEAT_MAX / HEAT_MIN).log10()
}

/// Per-pixel relative error drawn by [`write_heatmap`]: channel mean of |a−b| / (|b| + 0.01).
fn pixel_rel_error(a: &[f32; 3], b: &[f32; 3]) -> f64 {
    (0..3)
        .map(|c| (a[c] as f64 - b[c] as f64).abs() / ((b[c] as f64).abs() + REL_EPS))
        .sum::<f64>()
        / 3.0
}

/// Writes a false-colour PNG of the per-pixel relative error of `test` against `reference`.
///
/// The error of a pixel is the mean over channels of |a−b| / (|b| + 0.01), drawn on a
/// logarithmic scale from 0.001 (and below) to 1 (and above); a legend bar with tick labels
/// sits under the image. Pixels non-finite in either image are magenta. The file is written
/// atomically: a temporary file in the same directory, renamed over `out_png`.
pub fn write_heatmap(
    test: &[[f32; 3]],
    reference: &[[f32; 3]],
    w: u32,
    h: u32,
    out_png: impl AsRef<Path>,
) -> Result<()> {
    let out = out_png.as_ref();
    let (wu, hu) = (w as usize, h as usize);
    let n = wu.saturating_mul(hu);
    if test.len() != n || reference.len() != n {
        return Err(Error::Usage(format!(
            "heat map of a {w}×{h} image needs {n} pixels per image, got {} and {}",
            test.len(),
            reference.len()
        )));
    }
    if w == 0 || h == 0 {
        return Err(Error::Usage("heat map of an empty image".into()));
    }

    let legend_h = MARGIN + BAR_H + TICK_H + 2 + LABEL_PX + MARGIN;
    let cw = wu.max(MIN_CANVAS_W);
    let ch = hu + legend_h;
    let bg = [24u8, 24, 24];
    let fg = RGBColor(230, 230, 230);
    let mut px = bg.repeat(cw * ch);
    for y in 0..hu {
        for x in 0..wu {
            let i = y * wu + x;
            let (a, b) = (&test[i], &reference[i]);
            let c = if finite(a) && finite(b) {
                ramp(heat_t(pixel_rel_error(a, b)))
            } else {
                NONFINITE_RGB
            };
            let o = (y * cw + x) * 3;
            px[o..o + 3].copy_from_slice(&c);
        }
    }
    draw_legend(&mut px, cw, ch, hu, fg)?;
    crate::plot::write_png(out, px, cw as u32, ch as u32)
}

/// The legend under a heat map whose image is `image_h` rows high: the colour bar, one tick per
/// decade, labels centred under the ticks but kept inside the canvas.
fn draw_legend(px: &mut [u8], cw: usize, ch: usize, image_h: usize, fg: RGBColor) -> Result<()> {
    use crate::plot::draw_error;
    let family = crate::plot::font_family()?;
    let font = (family, LABEL_PX as u32).into_font().color(&fg);
    let root = BitMapBackend::with_buffer(px, (cw as u32, ch as u32)).into_drawing_area();
    let at = |x: usize, y: usize| (x as i32, y as i32);
    let bar_x = MARGIN;
    let bar_w = cw - 2 * MARGIN;
    let bar_y = image_h + MARGIN;
    for x in 0..bar_w {
        let [r, g, b] = ramp(x as f64 / (bar_w - 1).max(1) as f64);
        let column = [at(bar_x + x, bar_y), at(bar_x + x, bar_y + BAR_H - 1)];
        root.draw(&Rectangle::new(column, RGBColor(r, g, b).filled()))
            .map_err(draw_error)?;
    }
    let decades = (HEAT_MAX / HEAT_MIN).log10().round() as usize;
    for d in 0..=decades {
        let tx = bar_x + (d * (bar_w - 1)) / decades.max(1);
        let tick = [at(tx, bar_y + BAR_H), at(tx, bar_y + BAR_H + TICK_H - 1)];
        root.draw(&Rectangle::new(tick, fg.filled()))
            .map_err(draw_error)?;
        let value = HEAT_MIN * 10f64.powi(d as i32);
        let mut label = format!("{value}");
        if d == 0 {
            label.insert(0, '<');
        } else if d == decades {
            label.insert(0, '>');
        }
        let lw = root
            .estimate_text_size(&label, &font)
            .map_err(draw_error)?
            .0 as usize;
        let lx = tx.saturating_sub(lw / 2).min(cw.saturating_sub(lw + 1));
        root.draw(&Text::new(
            label,
            at(lx, bar_y + BAR_H + TICK_H + 2),
            font.clone(),
        ))
        .map_err(draw_error)?;
    }
    root.present().map_err(draw_error)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ramp_ends_are_the_stops() {
        assert_eq!(ramp(0.0), [68, 1, 84]);
        assert_eq!(ramp(1.0), [253, 231, 37]);
        assert_eq!(ramp(-1.0), ramp(0.0));
        assert_eq!(ramp(2.0), ramp(1.0));
    }

    #[test]
    fn heat_scale_is_logarithmic() {
        assert_eq!(heat_t(0.0), 0.0);
        assert_eq!(heat_t(f64::NAN), 0.0);
        assert!((heat_t(0.01) - 1.0 / 3.0).abs() < 1e-12);
        assert!((heat_t(1.0) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn a_heat_map_has_its_legend() {
        let dir = std::env::temp_dir().join(format!("snell-heatmap-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("heat.png");
        let r = vec![[1.0f32; 3]; 64 * 16];
        let mut t = r.clone();
        t[5] = [f32::NAN; 3];
        t[6] = [2.0; 3];
        write_heatmap(&t, &r, 64, 16, &path).unwrap();
        let img = image::open(&path).unwrap().to_rgb8();
        let _ = std::fs::remove_dir_all(&dir);
        assert_eq!(img.width(), MIN_CANVAS_W as u32);
        assert_eq!(img.get_pixel(5, 0).0, NONFINITE_RGB);
        assert_eq!(img.get_pixel(0, 0).0, ramp(0.0));
        // The labels are drawn in the legend's foreground colour, anti-aliased.
        let ink = (16..img.height())
            .flat_map(|y| (0..img.width()).map(move |x| (x, y)))
            .filter(|&(x, y)| img.get_pixel(x, y).0[0] > 150 && img.get_pixel(x, y).0[2] > 150)
            .count();
        assert!(ink > 40, "{ink} label pixels");
    }

    #[test]
    fn block_error_of_partial_blocks() {
        // 10×3 image: blocks of 8×3 and 2×3 pixels, both counted.
        let r = vec![[1.0f32; 3]; 30];
        let mut t = r.clone();
        for y in 0..3 {
            t[y * 10 + 9] = [3.0; 3];
            t[y * 10 + 8] = [3.0; 3];
        }
        let m = compare(&t, &r, 10, 3);
        // Left block exact, right block 3 vs 1 with ε = 0.01.
        assert!((m.block_rel_error - 0.5 * 2.0 / 1.01).abs() < 1e-9, "{m:?}");
    }
}
