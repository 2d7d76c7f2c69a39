//! The environment: radiance arriving from infinitely far away along every direction that
//! leaves the scene. A constant (`--background`) or an equirectangular (lat-long) map
//! (`--env FILE`), as a Blender world's Background or Environment Texture gives it.
//!
//! Directions are snell's (glTF's) Y-up world. The map is placed as Cycles places the same
//! image in a Blender world once the scene is exported to Y-up glTF (Blender (x, y, z) → glTF
//! (x, z, −y)): the image's centre looks along +X, its top row is +Y, and u grows from +X
//! towards +Z. `--env-rotate` turns the map about +Y as a Z rotation of Blender's Mapping node
//! turns the world (`docs/environment.md`). `tests/blender_env.rs` holds this placement and the
//! sign of the turn to Cycles' renders of a one-hot map (`models/blender-env/`).

use std::path::Path;
use std::sync::Arc;

use glam::{Vec2, Vec3};

use crate::{Error, Result};

/// What rays that leave the scene see.
#[derive(Clone, Debug, PartialEq)]
pub enum Environment {
    /// The same radiance from every direction (black: no environment).
    Constant(Vec3),
    /// An equirectangular map.
    Map(Arc<EnvMap>),
}

impl Default for Environment {
    fn default() -> Self {
        Environment::Constant(Vec3::ZERO)
    }
}

/// A lat-long radiance map, texels row by row from the top (+Y) down, already multiplied by
/// the strength.
#[derive(Clone, Debug, PartialEq)]
pub struct EnvMap {
    /// File name, for `snell info` and the summary.
    pub name: String,
    pub width: u32,
    pub height: u32,
    pub texels: Vec<Vec3>,
    /// Blender's Background strength the texels were multiplied by.
    pub strength: f32,
    /// Turn about +Y [radians]: a direction d looks up the map at `R_y(rotation) · d`.
    pub rotation: f32,
}

impl Environment {
    /// Whether anything comes from the environment.
    pub fn is_black(&self) -> bool {
        match self {
            Environment::Constant(c) => c.max_element() <= 0.0,
            Environment::Map(_) => false,
        }
    }

    /// Radiance arriving along −`d` (seen by a ray travelling along unit `d`).
    #[inline]
    pub fn radiance(&self, d: Vec3) -> Vec3 {
        match self {
            Environment::Constant(c) => *c,
            Environment::Map(m) => m.lookup(m.uv(d)),
        }
    }

    /// One line for `snell info` and the render summary.
    pub fn describe(&self) -> String {
        match self {
            Environment::Constant(c) => format!("constant {:?}", c.to_array()),
            Environment::Map(m) => format!(
                "'{}' ({}×{}, strength {}, rotation {:.1}°)",
                m.name,
                m.width,
                m.height,
                m.strength,
                m.rotation.to_degrees()
            ),
        }
    }
}

impl EnvMap {
    /// Reads an equirectangular `.exr` or `.hdr` (linear radiance) and multiplies it by
    /// `strength`. Non-finite or negative texels are an error naming the first one.
    pub fn load(path: &Path, strength: f32, rotation_deg: f32) -> Result<EnvMap> {
        let bad = |msg: String| Error::bad(path, "environment map", msg);
        if !(strength.is_finite() && strength >= 0.0) {
            return Err(Error::Usage(format!(
                "--env-strength {strength}: must be a finite number ≥ 0"
            )));
        }
        if !rotation_deg.is_finite() {
            return Err(Error::Usage(format!(
                "--env-rotate {rotation_deg}: must be a finite angle in degrees"
            )));
        }
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        let format = match ext.as_deref() {
            Some("exr") => image::ImageFormat::OpenExr,
            Some("hdr") => image::ImageFormat::Hdr,
            _ => {
                return Err(bad(
                    "an environment map is an equirectangular .exr or .hdr file".into(),
                ))
            }
        };
        // Decoded straight into the texel array, which is all the map keeps: the peak while
        // loading stays near the map's float32 RGB size (`snell bench --only env`).
        let (width, height, mut texels) = match format {
            image::ImageFormat::OpenExr => read_exr(path)?,
            _ => read_hdr(path)?,
        };
        if width < 2 || height < 1 {
            return Err(bad(format!(
                "{width}×{height} is too small for a lat-long map"
            )));
        }
        for (i, t) in texels.iter_mut().enumerate() {
            if !t.is_finite() || t.min_element() < 0.0 {
                let (x, y) = (i as u32 % width, i as u32 / width);
                return Err(bad(format!(
                    "texel ({x}, {y}) is {:?}: radiance must be finite and not negative",
                    t.to_array()
                )));
            }
            *t *= strength;
        }
        Ok(EnvMap {
            name: path.file_name().map_or_else(
                || path.display().to_string(),
                |n| n.to_string_lossy().into(),
            ),
            width,
            height,
            texels,
            strength,
            rotation: rotation_deg.to_radians(),
        })
    }

    /// The map coordinates (u across, v down, both in [0, 1]) that direction `d` looks up.
    #[inline]
    pub fn uv(&self, d: Vec3) -> Vec2 {
        let (s, c) = self.rotation.sin_cos();
        let (x, z) = (c * d.x + s * d.z, c * d.z - s * d.x);
        let phi = z.atan2(x);
        Vec2::new(
            0.5 + phi * (0.5 * std::f32::consts::FRAC_1_PI),
            d.y.clamp(-1.0, 1.0).acos() * std::f32::consts::FRAC_1_PI,
        )
    }

    /// The unit direction whose [`EnvMap::uv`] is `uv`, and sin θ there.
    #[inline]
    pub fn direction(&self, uv: Vec2) -> (Vec3, f32) {
        let theta = uv.y * std::f32::consts::PI;
        let phi = (uv.x - 0.5) * std::f32::consts::TAU;
        let (st, ct) = theta.sin_cos();
        let (sp, cp) = phi.sin_cos();
        let (x, z) = (st * cp, st * sp);
        // Undo the turn: R_y(−rotation).
        let (s, c) = self.rotation.sin_cos();
        (Vec3::new(c * x - s * z, ct, s * x + c * z), st)
    }

    /// Bilinear lookup (u wraps around, v clamps at the poles), texel centres at (i + ½)/w, as
    /// Cycles' Linear interpolation has them.
    #[inline]
    pub fn lookup(&self, uv: Vec2) -> Vec3 {
        let x = uv.x * self.width as f32 - 0.5;
        let y = uv.y * self.height as f32 - 0.5;
        if !(x.is_finite() && y.is_finite()) {
            return Vec3::ZERO;
        }
        let (x0, y0) = (x.floor(), y.floor());
        let (i, j) = (x0 as i64, y0 as i64);
        let c = [
            self.texel(i, j),
            self.texel(i + 1, j),
            self.texel(i, j + 1),
            self.texel(i + 1, j + 1),
        ];
        crate::sampling::bilerp(c, Vec2::new(x - x0, y - y0))
    }

    /// Texel column `i`, row `j` as the lookup reads it: `i` wraps around, `j` clamps at
    /// the poles.
    #[inline]
    pub fn texel(&self, i: i64, j: i64) -> Vec3 {
        let (w, h) = (self.width as i64, self.height as i64);
        self.texels[(j.clamp(0, h - 1) * w + i.rem_euclid(w)) as usize]
    }
}

/// The first RGB(A) layer of an EXR as linear texels, row by row from the top.
fn read_exr(path: &Path) -> Result<(u32, u32, Vec<Vec3>)> {
    let image = exr::prelude::read_first_rgba_layer_from_file(
        path,
        |size, _| (size.width(), vec![Vec3::ZERO; size.area()]),
        |(w, px): &mut (usize, Vec<Vec3>), pos, (r, g, b, _): (f32, f32, f32, f32)| {
            px[pos.y() * *w + pos.x()] = Vec3::new(r, g, b);
        },
    )
    .map_err(|e| match e {
        exr::error::Error::Io(io) => Error::io(path, io),
        other => Error::bad(path, "environment map", format!("unreadable EXR: {other}")),
    })?;
    let size = image.layer_data.size;
    let (w, h) = (size.width(), size.height());
    let too_large = || Error::bad(path, "environment map", format!("{w}×{h} is too large"));
    Ok((
        u32::try_from(w).map_err(|_| too_large())?,
        u32::try_from(h).map_err(|_| too_large())?,
        image.layer_data.channel_data.pixels.1,
    ))
}

/// A Radiance `.hdr` as linear texels, decoded into the texel array itself.
fn read_hdr(path: &Path) -> Result<(u32, u32, Vec<Vec3>)> {
    use image::ImageDecoder;
    let bad = |e: image::ImageError| {
        Error::bad(
            path,
            "environment map",
            format!("unreadable Hdr image: {e}"),
        )
    };
    let file = std::fs::File::open(path).map_err(|e| Error::io(path, e))?;
    let decoder =
        image::codecs::hdr::HdrDecoder::new(std::io::BufReader::new(file)).map_err(bad)?;
    let (w, h) = decoder.dimensions();
    if decoder.color_type() != image::ColorType::Rgb32F {
        return Err(Error::bad(
            path,
            "environment map",
            "not an RGB float image",
        ));
    }
    let mut texels = vec![Vec3::ZERO; w as usize * h as usize];
    decoder
        .read_image(bytemuck::cast_slice_mut(&mut texels))
        .map_err(bad)?;
    Ok((w, h, texels))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(rotation: f32) -> EnvMap {
        EnvMap {
            name: "test".into(),
            width: 8,
            height: 4,
            texels: (0..32).map(|i| Vec3::splat(i as f32)).collect(),
            strength: 1.0,
            rotation,
        }
    }

    #[test]
    fn uv_and_direction_are_inverse_and_place_the_centre_along_x() {
        for rot in [0.0f32, 0.7, -2.0] {
            let m = map(rot);
            for (u, v) in [(0.1f32, 0.2f32), (0.5, 0.5), (0.9, 0.7), (0.3, 0.95)] {
                let (d, st) = m.direction(Vec2::new(u, v));
                assert!((d.length() - 1.0).abs() < 1e-5);
                assert!((st - (v * std::f32::consts::PI).sin()).abs() < 1e-6);
                let back = m.uv(d);
                assert!(
                    (back - Vec2::new(u, v)).abs().max_element() < 1e-5,
                    "{back}"
                );
            }
        }
        let m = map(0.0);
        assert!((m.uv(Vec3::X) - Vec2::new(0.5, 0.5)).length() < 1e-6);
        assert!((m.uv(Vec3::Y).y).abs() < 1e-6);
        // u grows from +X towards +Z.
        assert!((m.uv(Vec3::Z).x - 0.75).abs() < 1e-6);
        // Turned by 90°, +X looks up what −Z did (R_y(90°)·X = −Z): u 0.25.
        let r = map(std::f32::consts::FRAC_PI_2);
        assert!((r.uv(Vec3::X).x - 0.25).abs() < 1e-5, "{}", r.uv(Vec3::X));
    }

    #[test]
    fn lookup_hits_texel_centres_and_wraps_in_u() {
        let m = map(0.0);
        let centre = |i: u32, j: u32| Vec2::new((i as f32 + 0.5) / 8.0, (j as f32 + 0.5) / 4.0);
        assert_eq!(m.lookup(centre(3, 2)), Vec3::splat(19.0));
        // Halfway between the last and first column of row 1 (texels 15 and 8).
        let v = m.lookup(Vec2::new(0.0, centre(0, 1).y));
        assert!((v.x - 11.5).abs() < 1e-5, "{v}");
        // Beyond the last row's centre: clamped.
        assert_eq!(m.lookup(Vec2::new(centre(2, 3).x, 1.0)), Vec3::splat(26.0));
    }
}
