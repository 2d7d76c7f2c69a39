//! The images `snell export-mitsuba` writes beside `scene.xml` for textured materials.
//!
//! Mitsuba's `bitmap` looks an image up and filters it; it cannot multiply it by a factor,
//! pick one channel of it, square it or compare it with a cut-off. Each such use of a snell
//! texture is therefore baked into an image of its own, of the values Mitsuba is to filter:
//! - colour (base colour, emission): factor × linear texel as float RGB (EXR), or, with a
//!   factor of one, the 8-bit sRGB texels as they are (PNG, which Mitsuba decodes itself);
//! - data (roughness, coat): one channel, mapped texel by texel, as a float `Y` image (EXR);
//! - cut-offs (metal or not, glass or not, alpha MASK): a 0/1 image of snell's own filtered
//!   lookup compared with the cut-off, sampled at up to 8× the texture's resolution, so that
//!   Mitsuba's bilinear blend between its texels narrows to a fraction of a source texel;
//! - tangent-space normals with their scale applied, as float RGB (EXR, read `raw`);
//! - a soft spot light's profile, [`spot_falloff`] over the `spot` emitter's image plane, as a
//!   float `Y` image (EXR, read `raw`): see [`Images::spot`].
//!
//! Baking commutes with bilinear filtering where the map is linear in the texel (factors,
//! scales, BLEND opacity): those lookups are Mitsuba's exactly. Non-linear maps (α =
//! roughness², the clear coat's gloss) are filtered after mapping in Mitsuba and before in
//! snell, which differs only between texels of different values.

use std::collections::HashMap;
use std::io::Cursor;

use glam::{Vec2, Vec3};

use crate::light::spot_falloff;
use crate::scene::texture::{srgb_to_linear, Channel, ChannelRef, Encoding, Filter, TextureRef};
use crate::scene::{Scene, Texture};
use crate::{Error, Result};

/// Folder of the images, relative to `scene.xml`.
pub const DIR: &str = "textures";

/// Largest side of an upsampled cut-off image: beyond, the cut-off is sampled at the
/// texture's own resolution (the bilinear ramp is then one texel wide, as for any large map).
const CUTOFF_SIDE: u32 = 1024;
/// Largest upsampling factor of a cut-off image.
const CUTOFF_UPSAMPLING: u32 = 8;

/// Side of a spot light's profile image. Mitsuba's bilinear lookup of it is within 0.003 %
/// of snell's cone power and 0.003 of its profile for cones up to 89° ([`spot_error`],
/// `tests::spot_profile_image`); a 90° cone maps the hemisphere onto the centre texels and
/// cannot be read (`export_limits` says so).
pub const SPOT_SIDE: u32 = 256;

/// Texel values of one written image, rows from the top (v = 0) down, as snell's textures.
#[derive(Clone, Debug, PartialEq)]
pub enum Pixels {
    /// sRGB-encoded 8-bit RGB, written as PNG.
    Srgb8(Vec<[u8; 3]>),
    /// Linear float RGB, written as EXR.
    Rgb(Vec<Vec3>),
    /// One linear float channel, written as EXR channel `Y` (Mitsuba reads it as a
    /// monochrome texture).
    Y(Vec<f32>),
}

/// One image file of the export.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// Path relative to `scene.xml` (`textures/…`).
    pub file: String,
    pub width: u32,
    pub height: u32,
    pub pixels: Pixels,
}

impl Image {
    /// The file's bytes: PNG for [`Pixels::Srgb8`], EXR (lossless ZIP) otherwise.
    pub fn encode(&self) -> Result<Vec<u8>> {
        let fail = |e: String| Error::Other(format!("{}: cannot encode: {e}", self.file));
        let (w, h) = (self.width as usize, self.height as usize);
        let mut out = Vec::new();
        match &self.pixels {
            Pixels::Srgb8(px) => {
                let bytes: Vec<u8> = px.iter().flatten().copied().collect();
                let img = image::RgbImage::from_raw(self.width, self.height, bytes)
                    .ok_or_else(|| fail("pixel count does not match the size".into()))?;
                img.write_to(&mut Cursor::new(&mut out), image::ImageFormat::Png)
                    .map_err(|e| fail(e.to_string()))?;
            }
            Pixels::Rgb(_) | Pixels::Y(_) => {
                use exr::prelude::*;
                let chan = |name: &str, v: Vec<f32>| AnyChannel::new(name, FlatSamples::F32(v));
                let channels: Vec<_> = match &self.pixels {
                    Pixels::Rgb(px) => ["R", "G", "B"]
                        .iter()
                        .enumerate()
                        .map(|(c, name)| chan(name, px.iter().map(|p| p[c]).collect()))
                        .collect(),
                    Pixels::Y(v) => vec![chan("Y", v.clone())],
                    Pixels::Srgb8(_) => unreachable!("matched above"),
                };
                let layer = Layer::new(
                    (w, h),
                    LayerAttributes::default(),
                    Encoding::SMALL_LOSSLESS,
                    AnyChannels::sort(channels.into()),
                );
                exr::prelude::Image::from_layer(layer)
                    .write()
                    .to_buffered(Cursor::new(&mut out))
                    .map_err(|e| fail(e.to_string()))?;
            }
        }
        Ok(out)
    }
}

/// What a data image holds per texel, from the channel's linear value `v`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DataMap {
    /// `factor × v`.
    Scale(f32),
    /// `max(factor × v, floor)`: a roughness with snell's smallest rough value.
    ScaleMin(f32, f32),
    /// `max(factor × v, floor)²`: a GGX α from a roughness.
    Squared(f32, f32),
    /// Mitsuba `principled`'s `clearcoat_gloss` for a coat roughness `factor × v`.
    CoatGloss(f32),
}

impl DataMap {
    fn apply(self, v: f32) -> f32 {
        match self {
            DataMap::Scale(f) => f * v,
            DataMap::ScaleMin(f, lo) => (f * v).max(lo),
            DataMap::Squared(f, lo) => (f * v).max(lo).powi(2),
            DataMap::CoatGloss(f) => coat_gloss(f * v),
        }
    }

    fn key(self) -> String {
        match self {
            DataMap::Scale(f) => format!("scale {}", f.to_bits()),
            DataMap::ScaleMin(f, lo) => format!("min {} {}", f.to_bits(), lo.to_bits()),
            DataMap::Squared(f, lo) => format!("sq {} {}", f.to_bits(), lo.to_bits()),
            DataMap::CoatGloss(f) => format!("gloss {}", f.to_bits()),
        }
    }
}

/// `principled`'s coat gloss for a coat roughness: Disney's coat maps gloss g to
/// α = lerp(0.1, 0.001, g); snell's coat has α = roughness².
pub fn coat_gloss(roughness: f32) -> f32 {
    ((0.1 - roughness * roughness) / 0.099).clamp(0.0, 1.0)
}

/// The images of one export, each written once however many parameters read it.
#[derive(Default)]
pub struct Images {
    pub list: Vec<Image>,
    by_key: HashMap<String, String>,
}

impl Images {
    /// The file of the image baked under `key`, baking it with `make` the first time.
    fn get(
        &mut self,
        key: String,
        stem: &str,
        make: impl FnOnce() -> Result<(u32, u32, Pixels)>,
    ) -> Result<String> {
        if let Some(f) = self.by_key.get(&key) {
            return Ok(f.clone());
        }
        let (width, height, pixels) = make()?;
        let ext = match pixels {
            Pixels::Srgb8(_) => "png",
            _ => "exr",
        };
        let file = format!("{DIR}/{}_{stem}.{ext}", self.list.len());
        let (width, height, pixels) = at_least_2x2(width, height, pixels);
        self.list.push(Image {
            file: file.clone(),
            width,
            height,
            pixels,
        });
        self.by_key.insert(key, file.clone());
        Ok(file)
    }

    /// `factor` × the colour of texture `r`, clamped to [0, 1] when `clamp` (reflectances).
    pub fn colour(
        &mut self,
        scene: &Scene,
        r: &TextureRef,
        factor: Vec3,
        clamp: bool,
    ) -> Result<String> {
        let t = texture(scene, r.texture)?;
        let plain = t.encoding == Encoding::Srgb && factor == Vec3::ONE;
        let f = factor.to_array().map(f32::to_bits);
        let key = format!("colour {} {f:?} {plain} {clamp}", r.texture);
        self.get(key, "colour", || {
            let px = if plain {
                // Stored k/255: the round trip is exact.
                Pixels::Srgb8(
                    t.texels
                        .iter()
                        .map(|c| {
                            c.to_array()
                                .map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
                        })
                        .collect(),
                )
            } else {
                Pixels::Rgb(
                    (0..t.texels.len())
                        .map(|k| {
                            let c = linear(t, k) * factor;
                            if clamp {
                                c.clamp(Vec3::ZERO, Vec3::ONE)
                            } else {
                                c.max(Vec3::ZERO)
                            }
                        })
                        .collect(),
                )
            };
            Ok((t.width, t.height, px))
        })
    }

    /// One channel of a texture, mapped texel by texel.
    pub fn data(&mut self, scene: &Scene, c: &ChannelRef, map: DataMap) -> Result<String> {
        let t = texture(scene, c.r.texture)?;
        let key = format!("data {} {:?} {}", c.r.texture, c.channel, map.key());
        self.get(key, "data", || {
            let v = (0..t.texels.len())
                .map(|k| map.apply(channel(t, k, c.channel)))
                .collect();
            Ok((t.width, t.height, Pixels::Y(v)))
        })
    }

    /// 1 where `factor ×` snell's filtered lookup of channel `c` (the image's alpha for
    /// [`Channel::A`]) reaches `cutoff`, else 0, at up to [`CUTOFF_UPSAMPLING`]× the texture's
    /// resolution. A nearest-filtered texture is compared texel by texel (then exact).
    pub fn cutoff(
        &mut self,
        scene: &Scene,
        c: &ChannelRef,
        factor: f32,
        cutoff: f32,
    ) -> Result<String> {
        let t = texture(scene, c.r.texture)?;
        let key = format!(
            "cutoff {} {:?} {:?} {:?} {} {}",
            c.r.texture,
            c.channel,
            c.r.wrap,
            c.r.filter,
            factor.to_bits(),
            cutoff.to_bits()
        );
        self.get(key, "cutoff", || {
            let s = match c.r.filter {
                Filter::Nearest => 1,
                Filter::Bilinear => {
                    (CUTOFF_SIDE / t.width.max(t.height).max(1)).clamp(1, CUTOFF_UPSAMPLING)
                }
            };
            let (w, h) = (t.width * s, t.height * s);
            // snell's lookup in the texture's own coordinates: wrap and filter as the
            // material's, without its uv transform (Mitsuba's bitmap applies that).
            let id = ChannelRef {
                r: TextureRef {
                    transform: TextureRef::IDENTITY,
                    ..c.r
                },
                channel: c.channel,
            };
            let v = (0..h)
                .flat_map(|j| (0..w).map(move |i| (i, j)))
                .map(|(i, j)| {
                    let uv = Vec2::new((i as f32 + 0.5) / w as f32, (j as f32 + 0.5) / h as f32);
                    let a = match id.channel {
                        Channel::A => t.alpha(&id.r, uv),
                        _ => t.channel(&id, uv),
                    };
                    (factor * a >= cutoff) as u32 as f32
                })
                .collect();
            Ok((w, h, Pixels::Y(v)))
        })
    }

    /// `clamp(factor × alpha)`: the image's alpha as a BLEND opacity.
    pub fn opacity(&mut self, scene: &Scene, r: &TextureRef, factor: f32) -> Result<String> {
        let t = texture(scene, r.texture)?;
        let key = format!("opacity {} {}", r.texture, factor.to_bits());
        self.get(key, "opacity", || {
            let v = (0..t.texels.len())
                .map(|k| (factor * alpha(t, k)).clamp(0.0, 1.0))
                .collect();
            Ok((t.width, t.height, Pixels::Y(v)))
        })
    }

    /// The profile of a spot light with cones `inner` < `outer` (radians) as the `texture` of
    /// Mitsuba's `spot` emitter with `beam_width` = `cutoff_angle` = `outer`, whose own
    /// falloff is then a hard edge at `outer` and leaves the profile to the image
    /// ([`spot_profile`]). One image per distinct pair of cones.
    pub fn spot(&mut self, inner: f32, outer: f32) -> Result<String> {
        let key = format!("spot {} {}", inner.to_bits(), outer.to_bits());
        self.get(key, "spot", || {
            Ok((
                SPOT_SIDE,
                SPOT_SIDE,
                Pixels::Y(spot_profile(inner, outer, SPOT_SIDE)),
            ))
        })
    }

    /// A tangent-space normal map with x and y times `scale`, encoded (n + 1)/2 again.
    /// Mitsuba's `normalmap` has no strength: the scale is applied here. Where it pushes a
    /// component past ±1 the texel is divided by its largest component (the direction, all
    /// that counts after normalisation, is kept).
    pub fn normal(&mut self, scene: &Scene, r: &TextureRef, scale: f32) -> Result<String> {
        let t = texture(scene, r.texture)?;
        let key = format!("normal {} {}", r.texture, scale.to_bits());
        self.get(key, "normal", || {
            let px = (0..t.texels.len())
                .map(|k| {
                    let c = linear(t, k) * 2.0 - Vec3::ONE;
                    let n = Vec3::new(c.x * scale, c.y * scale, c.z);
                    let m = n.abs().max_element();
                    let n = if m > 1.0 { n / m } else { n };
                    (n + Vec3::ONE) * 0.5
                })
                .collect();
            Ok((t.width, t.height, Pixels::Rgb(px)))
        })
    }
}

/// Mitsuba's `spot` looks its `texture` up at uv = ½ + ½·(x, y)/(z·tan(cutoff_angle)) for
/// the direction (x, y, z) in its frame (z along the axis): the image is the plane z = 1
/// seen through the cone, the cone's rim the circle inscribed in it. Texel (i, j) of a
/// `side`² image (centre uv = ((i + ½)/side, (j + ½)/side), as Mitsuba's bilinear lookup
/// places it) holds snell's [`spot_falloff`] of the direction through it, at tan θ =
/// 2·|uv − ½|·tan(outer). The profile is radially symmetric about the image centre, so which
/// way Mitsuba's u and v run does not matter; texels outside the rim hold 0.
pub fn spot_profile(inner: f32, outer: f32, side: u32) -> Vec<f32> {
    let tan_outer = outer.tan().abs();
    let n = side as f32;
    (0..side)
        .flat_map(|j| (0..side).map(move |i| (i, j)))
        .map(|(i, j)| {
            let d = Vec2::new((i as f32 + 0.5) / n - 0.5, (j as f32 + 0.5) / n - 0.5);
            let tan_theta = 2.0 * d.length() * tan_outer;
            spot_falloff(1.0 / (1.0 + tan_theta * tan_theta).sqrt(), inner, outer)
        })
        .collect()
}

/// How far Mitsuba's reading of [`spot_profile`] is from snell's [`spot_falloff`], over
/// directions of the cone spread evenly in solid angle (4·`side` cosines × 64 azimuths):
/// the relative error of the cone's power (∫ profile dω) and the largest difference. Mitsuba's
/// reading is its uv of the direction (in f32, as it computes it) and a bilinear lookup
/// clamped at the border.
pub fn spot_error(inner: f32, outer: f32, side: u32) -> (f64, f32) {
    let img = spot_profile(inner, outer, side);
    let texel = |i: i64, j: i64| {
        let c = |k: i64| k.clamp(0, side as i64 - 1) as usize;
        img[c(j) * side as usize + c(i)]
    };
    let lookup = |u: f32, v: f32| {
        let (x, y) = (u * side as f32 - 0.5, v * side as f32 - 0.5);
        let (i, j) = (x.floor(), y.floor());
        let (fx, fy) = (x - i, y - j);
        let (i, j) = (i as i64, j as i64);
        let top = texel(i, j) * (1.0 - fx) + texel(i + 1, j) * fx;
        let bottom = texel(i, j + 1) * (1.0 - fx) + texel(i + 1, j + 1) * fx;
        top * (1.0 - fy) + bottom * fy
    };
    let tan_outer = outer.tan().abs();
    let cos_outer = outer.cos() as f64;
    let (k, m) = (4 * side, 64);
    let (mut image, mut snell, mut worst) = (0.0f64, 0.0f64, 0.0f32);
    for q in 0..k {
        let c = cos_outer + (q as f64 + 0.5) / k as f64 * (1.0 - cos_outer);
        let exact = spot_falloff(c as f32, inner, outer);
        let sin = (1.0 - c * c).max(0.0).sqrt();
        for p in 0..m {
            let phi = std::f64::consts::TAU * (p as f64 + 0.5) / m as f64;
            let (x, y, z) = ((sin * phi.cos()) as f32, (sin * phi.sin()) as f32, c as f32);
            let u = 0.5 + 0.5 * x / (z * tan_outer);
            let v = 0.5 + 0.5 * y / (z * tan_outer);
            let tex = lookup(u, v);
            worst = worst.max((tex - exact).abs());
            image += tex as f64;
            snell += exact as f64;
        }
    }
    ((image - snell).abs() / snell, worst)
}

/// Texture `i` of `scene`, checked: the index in range and the texels (and alphas) as many
/// as its size says.
pub fn texture(scene: &Scene, i: u32) -> Result<&Texture> {
    let bad = |what: &str| {
        Error::bad(
            &scene.source,
            format!("texture {i}"),
            format!("{what}: cannot be exported to Mitsuba"),
        )
    };
    let t = scene
        .textures
        .get(i as usize)
        .ok_or_else(|| bad("index out of range"))?;
    let n = t.width as usize * t.height as usize;
    if n == 0 || t.texels.len() != n || t.alphas.as_ref().is_some_and(|a| a.len() != n) {
        return Err(bad(&format!(
            "'{}' is {}×{} but holds {} texels",
            t.name,
            t.width,
            t.height,
            t.texels.len()
        )));
    }
    if !t.texels.iter().all(|c| c.is_finite()) || !t.alphas.iter().flatten().all(|a| a.is_finite())
    {
        return Err(bad(&format!("'{}' has non-finite texels", t.name)));
    }
    Ok(t)
}

/// Texel `k`'s linear colour (snell decodes sRGB texels after filtering; Mitsuba filters
/// what it is given).
fn linear(t: &Texture, k: usize) -> Vec3 {
    match t.encoding {
        Encoding::Srgb => t.texels.get(k).map(srgb_to_linear),
        Encoding::Linear => t.texels.get(k),
    }
}

fn alpha(t: &Texture, k: usize) -> f32 {
    t.alphas.as_ref().map_or(1.0, |a| a[k])
}

/// Channel `c` of texel `k`, as [`Texture::channel`] reads it.
fn channel(t: &Texture, k: usize, c: Channel) -> f32 {
    match c {
        Channel::R => linear(t, k).x,
        Channel::G => linear(t, k).y,
        Channel::B => linear(t, k).z,
        Channel::A => alpha(t, k),
    }
}

/// Whether some texel of channel `c`, times `factor`, reaches `cutoff` and whether some falls
/// below: filtered values lie between texel values, so these say which sides of a cut-off a
/// material shows.
pub fn sides(t: &Texture, c: Channel, factor: f32, cutoff: f32) -> (bool, bool) {
    let (mut above, mut below) = (false, false);
    for k in 0..t.texels.len() {
        if factor * channel(t, k, c) >= cutoff {
            above = true;
        } else {
            below = true;
        }
        if above && below {
            break;
        }
    }
    (above, below)
}

/// Mitsuba pads images smaller than 2×2 (its bilinear lookup needs a cell), which would
/// change their values; doubling a one-texel side instead leaves every lookup as it was.
fn at_least_2x2(w: u32, h: u32, px: Pixels) -> (u32, u32, Pixels) {
    fn grow<T: Copy>(w: u32, h: u32, v: Vec<T>) -> (u32, u32, Vec<T>) {
        let (sx, sy) = (if w < 2 { 2 } else { 1 }, if h < 2 { 2 } else { 1 });
        if sx == 1 && sy == 1 {
            return (w, h, v);
        }
        let (nw, nh) = (w * sx, h * sy);
        let out = (0..nh)
            .flat_map(|j| (0..nw).map(move |i| (i, j)))
            .map(|(i, j)| v[((j / sy) * w + i / sx) as usize])
            .collect();
        (nw, nh, out)
    }
    match px {
        Pixels::Srgb8(v) => {
            let (w, h, v) = grow(w, h, v);
            (w, h, Pixels::Srgb8(v))
        }
        Pixels::Rgb(v) => {
            let (w, h, v) = grow(w, h, v);
            (w, h, Pixels::Rgb(v))
        }
        Pixels::Y(v) => {
            let (w, h, v) = grow(w, h, v);
            (w, h, Pixels::Y(v))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene_with(t: Texture) -> Scene {
        Scene {
            source: "t.gltf".into(),
            textures: vec![t],
            ..Default::default()
        }
    }

    fn tex(w: u32, h: u32, encoding: Encoding, f: impl Fn(u32, u32) -> Vec3) -> Texture {
        let texels: Vec<Vec3> = (0..h)
            .flat_map(|j| (0..w).map(move |i| (i, j)))
            .map(|(i, j)| f(i, j))
            .collect();
        Texture {
            name: "t".into(),
            width: w,
            height: h,
            alphas: None,
            average: Vec3::ZERO,
            texels: texels.into(),
            encoding,
        }
    }

    #[test]
    fn plain_srgb_colour_is_copied_and_factors_are_baked_linear() {
        let t = tex(2, 2, Encoding::Srgb, |i, j| {
            Vec3::splat((i + 2 * j) as f32 * 85.0 / 255.0)
        });
        let s = scene_with(t);
        let mut im = Images::default();
        let r = TextureRef::new(0);
        let a = im.colour(&s, &r, Vec3::ONE, true).unwrap();
        assert!(a.ends_with(".png"), "{a}");
        assert_eq!(im.colour(&s, &r, Vec3::ONE, true).unwrap(), a, "baked once");
        let Pixels::Srgb8(px) = &im.list[0].pixels else {
            panic!("{:?}", im.list[0].pixels)
        };
        assert_eq!(px[3], [255; 3]);
        let b = im.colour(&s, &r, Vec3::splat(0.5), true).unwrap();
        assert!(b.ends_with(".exr") && b != a);
        let Pixels::Rgb(px) = &im.list[1].pixels else {
            panic!()
        };
        assert!((px[1].x - 0.5 * srgb_to_linear(85.0 / 255.0)).abs() < 1e-6);
        assert!(im.list.iter().all(|i| i.encode().is_ok()));
    }

    #[test]
    fn spot_profile_image() {
        // The image is snell's falloff at its texel centres: 1 at the centre, 0 at the rim.
        let (inner, outer) = (0.25f32, 0.45f32);
        let n = 16;
        let img = spot_profile(inner, outer, n);
        assert_eq!(img.len(), 256);
        assert_eq!(img[8 * 16 + 8], 1.0);
        // Beyond the rim (the inscribed circle): texels (0, 3) and (0, 0).
        assert_eq!(img[3 * 16], 0.0);
        assert_eq!(img[0], 0.0);
        // Texel (14, 8), in the blend, is (6.5, 0.5) texels from the centre:
        // tan θ = 2·|(6.5, 0.5)/16|·tan(outer).
        let t = 2.0 * (Vec2::new(6.5, 0.5) / 16.0).length() * outer.tan();
        let want = spot_falloff(1.0 / (1.0 + t * t).sqrt(), inner, outer);
        assert!(want > 0.0 && want < 1.0, "{want}");
        assert!((img[8 * 16 + 14] - want).abs() < 1e-6);
        // Mitsuba's bilinear reading of the image keeps the cone's power (and every
        // direction) close to snell's, up to wide cones; measured at SPOT_SIDE.
        for (inner, outer, power_max) in [
            (0.25f32, 0.45f32, 1e-4),
            (10f32.to_radians(), 30f32.to_radians(), 1e-4),
            (0.0, 45f32.to_radians(), 1e-4),
            (50f32.to_radians(), 60f32.to_radians(), 1e-4),
            (1f32.to_radians(), 2f32.to_radians(), 1e-4),
            (60f32.to_radians(), 80f32.to_radians(), 1e-4),
            (80f32.to_radians(), 89f32.to_radians(), 1e-4),
        ] {
            let (power, worst) = spot_error(inner, outer, SPOT_SIDE);
            eprintln!(
                "spot {:.1}°/{:.1}° at {SPOT_SIDE}²: power {:.4} %, largest difference {worst:.4}",
                inner.to_degrees(),
                outer.to_degrees(),
                100.0 * power
            );
            assert!(power < power_max, "{inner} {outer}: {power}");
            assert!(worst < 0.005, "{inner} {outer}: {worst}");
        }
        // A 90° cone maps the whole hemisphere onto the centre texel: not readable.
        let (power, _) = spot_error(0.0, std::f32::consts::FRAC_PI_2, SPOT_SIDE);
        assert!(power > 0.5, "{power}");
    }

    #[test]
    fn data_maps_and_cutoffs() {
        let t = tex(4, 1, Encoding::Linear, |i, _| {
            Vec3::new(0.0, i as f32 / 3.0, 1.0)
        });
        let s = scene_with(t);
        let mut im = Images::default();
        let c = ChannelRef {
            r: TextureRef::new(0),
            channel: Channel::G,
        };
        im.data(&s, &c, DataMap::Squared(0.5, 0.01)).unwrap();
        let Pixels::Y(v) = &im.list[0].pixels else {
            panic!()
        };
        assert_eq!(v.len(), 8, "a one-texel side is doubled");
        assert!(
            (v[0] - 1e-4).abs() < 1e-9 && (v[3] - 0.25).abs() < 1e-6,
            "{v:?}"
        );
        im.cutoff(&s, &c, 1.0, 0.5).unwrap();
        let img = &im.list[1];
        assert_eq!((img.width, img.height), (32, 8));
        let Pixels::Y(v) = &img.pixels else { panic!() };
        // Repeat wrap: the filtered lookup crosses 0.5 halfway between texels 1 and 2 (at
        // u = 0.5) and again between texel 3 and, wrapped, texel 0 (at u = 1 = 0).
        assert_eq!(v[0], 0.0);
        assert_eq!(v[15], 0.0);
        assert_eq!(v[16], 1.0);
        assert_eq!(v[31], 1.0);
        assert_eq!(sides(&s.textures[0], Channel::G, 1.0, 0.5), (true, true));
        assert_eq!(sides(&s.textures[0], Channel::B, 1.0, 0.5), (true, false));
    }

    #[test]
    fn normal_scale_is_baked_and_kept_in_range() {
        // Normals (0.5, 0, 1) and (1, 0, 0), encoded.
        let t = tex(2, 2, Encoding::Linear, |i, _| {
            if i == 0 {
                Vec3::new(0.75, 0.5, 1.0)
            } else {
                Vec3::new(1.0, 0.5, 0.5)
            }
        });
        let s = scene_with(t);
        let mut im = Images::default();
        im.normal(&s, &TextureRef::new(0), 0.5).unwrap();
        im.normal(&s, &TextureRef::new(0), 4.0).unwrap();
        let Pixels::Rgb(half) = &im.list[0].pixels else {
            panic!()
        };
        assert!((half[0] - Vec3::new(0.625, 0.5, 1.0)).length() < 1e-6);
        let Pixels::Rgb(four) = &im.list[1].pixels else {
            panic!()
        };
        // (0.5·4, 0, 1) → divided by 2 → (1, 0, 0.5).
        assert!(
            (four[0] - Vec3::new(1.0, 0.5, 0.75)).length() < 1e-6,
            "{}",
            four[0]
        );
    }

    #[test]
    fn bad_textures_are_errors() {
        let mut t = tex(2, 2, Encoding::Linear, |_, _| Vec3::ONE);
        t.texels.floats_mut().pop();
        let s = scene_with(t);
        assert!(Images::default()
            .colour(&s, &TextureRef::new(0), Vec3::ONE, true)
            .is_err());
        assert!(Images::default()
            .colour(&s, &TextureRef::new(7), Vec3::ONE, true)
            .is_err());
        let mut t = tex(2, 2, Encoding::Linear, |_, _| Vec3::ONE);
        t.texels.floats_mut()[0].x = f32::NAN;
        assert!(texture(&scene_with(t), 0).is_err());
    }
}
