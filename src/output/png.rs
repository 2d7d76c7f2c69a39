//! The PNG preview: sRGB-encoded, clamped to [0, 1].

use std::path::Path;

use crate::film::Film;
use crate::{Error, Result};

/// The sRGB transfer function of a linear value in [0, 1].
pub fn srgb_encode(v: f32) -> f32 {
    let v = if v.is_finite() {
        v.clamp(0.0, 1.0)
    } else {
        0.0
    };
    if v <= 0.003_130_8 {
        12.92 * v
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    }
}

/// Writes the beauty pass of `film` as an 8-bit sRGB PNG.
pub fn write_png(path: &Path, film: &Film) -> Result<()> {
    let (w, h) = (film.width(), film.height());
    let mut img = image::RgbImage::new(w, h);
    for (i, p) in film.beauty.iter().enumerate() {
        let px = image::Rgb([0, 1, 2].map(|c| (srgb_encode(p[c]) * 255.0 + 0.5) as u8));
        img.put_pixel(i as u32 % w, i as u32 / w, px);
    }
    super::atomic_write(path, |tmp| {
        img.save_with_format(tmp, image::ImageFormat::Png)
            .map_err(|e| Error::Other(format!("{}: cannot write PNG: {e}", path.display())))
    })
}
