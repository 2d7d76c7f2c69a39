//! Small images made in a test: PNG bytes and the data URI a glTF file embeds them with, and
//! float RGB EXR files (environment maps).

use base64::Engine as _;

/// A PNG of `w`×`h` 8-bit RGB texels given by `f(x, y)`.
#[allow(dead_code)]
pub fn png(w: u32, h: u32, f: impl Fn(u32, u32) -> [u8; 3]) -> Vec<u8> {
    let img = image::RgbImage::from_fn(w, h, |x, y| image::Rgb(f(x, y)));
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png)
        .unwrap();
    out
}

/// Standard base64 (with padding), as data URIs carry it.
#[allow(dead_code)]
pub fn base64(bytes: &[u8]) -> String {
    base64::engine::general_purpose::STANDARD.encode(bytes)
}

/// A PNG of `w`×`h` 8-bit RGBA texels given by `f(x, y)`.
#[allow(dead_code)]
pub fn png_rgba(w: u32, h: u32, f: impl Fn(u32, u32) -> [u8; 4]) -> Vec<u8> {
    let img = image::RgbaImage::from_fn(w, h, |x, y| image::Rgba(f(x, y)));
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png)
        .unwrap();
    out
}

/// An EXR file of `w`×`h` float RGB texels given by `f(x, y)` (row 0 at the top): an
/// equirectangular map as `--env` reads it.
#[allow(dead_code)]
pub fn write_exr(
    path: &std::path::Path,
    w: usize,
    h: usize,
    f: impl Fn(usize, usize) -> [f32; 3] + Sync,
) {
    exr::prelude::write_rgb_file(path, w, h, |x, y| {
        let v = f(x, y);
        (v[0], v[1], v[2])
    })
    .unwrap();
}
