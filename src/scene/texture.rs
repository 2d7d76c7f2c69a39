//! Image textures: decoded once at load time into RGB texels (an 8-bit image's bytes, f32
//! for deeper ones) and sampled with the sampler's wrap modes, bilinearly unless the file asks
//! for nearest texels.
//!
//! Colour textures (base colour, emission, MTL `map_Kd`) are stored sRGB-encoded by glTF and
//! MTL; data textures (roughness, metalness, normals, MTL `map_d`) are read as stored
//! ([`Texture::into_data`]). 8-bit images keep their encoded bytes and are decoded after
//! filtering, as Cycles does with byte textures: a magnified texture then blends its texels the
//! way Blender shows them (filtering linear values instead makes a dark/bright edge measurably
//! brighter: +4 % over a magnified checker floor). Deeper images are decoded to linear once.

use glam::{Vec2, Vec3};

use crate::sampling::{bilerp, Lerp};

/// Largest image snell samples (either side, in texels): larger files are refused before their
/// pixels are allocated.
pub const MAX_SIDE: u32 = 16_384;

/// How texture coordinates outside [0, 1] map back into the image (glTF sampler wrap modes).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Wrap {
    #[default]
    Repeat,
    ClampToEdge,
    MirroredRepeat,
}

/// Reconstruction filter between texels.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Filter {
    #[default]
    Bilinear,
    Nearest,
}

/// How texel values are stored.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Encoding {
    /// Linear values.
    #[default]
    Linear,
    /// sRGB-encoded values, decoded after filtering.
    Srgb,
}

/// Texel values as stored, row by row.
#[derive(Clone, Debug, PartialEq)]
pub enum Texels {
    /// An 8-bit image's bytes, R, G, B per texel, each `k` read as `k / 255`: a quarter of
    /// the memory of f32 RGB (a 4096² image takes 50 MB, not 201 MB), the decoder's buffer
    /// as it is (`docs/design/textures.md`).
    Bytes(Vec<u8>),
    /// A deeper image's values, or values computed at load time.
    Float(Vec<Vec3>),
}

impl Texels {
    /// Texel `k`'s value: for bytes, the f32 that `k / 255` rounds to.
    #[inline]
    pub fn get(&self, k: usize) -> Vec3 {
        match self {
            Texels::Bytes(b) => {
                let p = &b[3 * k..3 * k + 3];
                Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32) / 255.0
            }
            Texels::Float(v) => v[k],
        }
    }

    pub fn len(&self) -> usize {
        match self {
            Texels::Bytes(b) => b.len() / 3,
            Texels::Float(v) => v.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Every texel's value, in order.
    pub fn iter(&self) -> impl Iterator<Item = Vec3> + '_ {
        (0..self.len()).map(|k| self.get(k))
    }

    /// The values as f32, for changing them in place (bytes are converted first).
    pub fn floats_mut(&mut self) -> &mut Vec<Vec3> {
        if let Texels::Bytes(_) = self {
            *self = Texels::Float(self.iter().collect());
        }
        match self {
            Texels::Float(v) => v,
            Texels::Bytes(_) => unreachable!("converted above"),
        }
    }
}

impl From<Vec<Vec3>> for Texels {
    fn from(v: Vec<Vec3>) -> Texels {
        Texels::Float(v)
    }
}

impl FromIterator<Vec3> for Texels {
    fn from_iter<I: IntoIterator<Item = Vec3>>(iter: I) -> Texels {
        Texels::Float(iter.into_iter().collect())
    }
}

/// A decoded image, rows from the top of the image down (v = 0 is the top row, glTF's
/// convention).
#[derive(Clone, Debug)]
pub struct Texture {
    /// Where the image came from (file name, or the glTF element), for `snell info`.
    pub name: String,
    pub width: u32,
    pub height: u32,
    pub texels: Texels,
    /// What `texels` hold; [`Texture::sample`] always returns linear values.
    pub encoding: Encoding,
    /// Mean texel value: light selection weighs textured emitters by it.
    pub average: Vec3,
    /// Per-texel alpha (linear), for images that have an alpha channel.
    pub alphas: Option<Vec<f32>>,
}

/// A material's use of a texture: which image, how it is wrapped and filtered, and the affine
/// map of texture coordinates (`KHR_texture_transform`) applied before the lookup.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextureRef {
    /// Index into [`crate::scene::Scene::textures`].
    pub texture: u32,
    pub wrap: [Wrap; 2],
    pub filter: Filter,
    /// Rows of the 2×3 matrix `[u', v'] = M · [u, v, 1]`; the identity when absent.
    pub transform: [Vec3; 2],
}

impl TextureRef {
    /// The identity texture-coordinate transform.
    pub const IDENTITY: [Vec3; 2] = [Vec3::X, Vec3::Y];

    /// A reference to `texture` with repeat wrapping, bilinear filtering and no transform.
    pub fn new(texture: u32) -> Self {
        TextureRef {
            texture,
            wrap: [Wrap::Repeat; 2],
            filter: Filter::Bilinear,
            transform: Self::IDENTITY,
        }
    }

    /// `KHR_texture_transform`: `translation · rotation · scale`, rotation counter-clockwise
    /// in the image as the extension defines it.
    pub fn with_transform(mut self, offset: Vec2, rotation: f32, scale: Vec2) -> Self {
        let (s, c) = rotation.sin_cos();
        self.transform = [
            Vec3::new(c * scale.x, s * scale.y, offset.x),
            Vec3::new(-s * scale.x, c * scale.y, offset.y),
        ];
        self
    }

    /// Texture coordinates after the transform.
    #[inline]
    pub fn map(&self, uv: Vec2) -> Vec2 {
        let p = uv.extend(1.0);
        Vec2::new(self.transform[0].dot(p), self.transform[1].dot(p))
    }
}

/// Which channel of a data texture a slot reads (glTF packs several parameters in one image).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Channel {
    R,
    G,
    B,
    /// The image's alpha (1 where it has none).
    A,
}

/// A scalar parameter read from one channel of a texture (as data: never sRGB-decoded).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChannelRef {
    pub r: TextureRef,
    pub channel: Channel,
}

/// A tangent-space normal map: rgb = (n + 1)/2, read as data, x and y times `scale` (glTF's
/// `normalTexture.scale`, Blender's Normal Map strength).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalMap {
    pub r: TextureRef,
    pub scale: f32,
}

/// Texture slots of a material; each multiplies the corresponding factor
/// ([`crate::scene::Material::pbr`] holds the factors of the data slots).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MaterialTextures {
    /// Multiplies the BSDF colour (diffuse albedo, mirror colour, glass tint).
    pub base_color: Option<TextureRef>,
    /// Multiplies the emitted radiance.
    pub emission: Option<TextureRef>,
    /// Multiplies the roughness (glTF `metallicRoughnessTexture` G, MTL `map_Pr`).
    pub roughness: Option<ChannelRef>,
    /// Multiplies the metalness (glTF `metallicRoughnessTexture` B, MTL `map_Pm`).
    pub metallic: Option<ChannelRef>,
    /// Multiplies the transmission factor (`transmissionTexture` R).
    pub transmission: Option<ChannelRef>,
    /// Multiplies `specularFactor` (`specularTexture` A).
    pub specular: Option<ChannelRef>,
    /// Multiplies `specularColorFactor` (`specularColorTexture`, a colour: sRGB).
    pub specular_color: Option<TextureRef>,
    /// Multiplies the clear coat's weight (`clearcoatTexture` R).
    pub coat: Option<ChannelRef>,
    /// Multiplies the clear coat's roughness (`clearcoatRoughnessTexture` G).
    pub coat_roughness: Option<ChannelRef>,
    /// Bends the shading normal of the base, where the mesh has tangents
    /// (`crate::integrator::normal_mapped`).
    pub normal: Option<NormalMap>,
    /// Bends the clear coat's normal (`clearcoatNormalTexture`).
    pub coat_normal: Option<NormalMap>,
    /// Multiplies the coverage factor ([`crate::scene::Alpha`]) in place of the base colour's
    /// alpha (MTL `map_d`: a scalar map of its own).
    pub alpha: Option<ChannelRef>,
}

impl MaterialTextures {
    /// Whether no texture slot is bound.
    pub fn is_empty(&self) -> bool {
        self.slots().next().is_none()
    }

    /// The bound slots, each with its name (as `snell info` and the export call it) and, for a
    /// data slot, the channel it reads.
    pub fn slots(&self) -> impl Iterator<Item = (&'static str, TextureRef, Option<Channel>)> {
        let colour = |name, r: Option<TextureRef>| r.map(|r| (name, r, None));
        let data = |name, c: Option<ChannelRef>| c.map(|c| (name, c.r, Some(c.channel)));
        let normal = |name, n: Option<NormalMap>| n.map(|n| (name, n.r, None));
        [
            colour("colour", self.base_color),
            colour("emission", self.emission),
            data("roughness", self.roughness),
            data("metallic", self.metallic),
            data("transmission", self.transmission),
            data("specular", self.specular),
            colour("specular colour", self.specular_color),
            data("coat", self.coat),
            data("coat roughness", self.coat_roughness),
            normal("normal", self.normal),
            normal("coat normal", self.coat_normal),
            data("alpha", self.alpha),
        ]
        .into_iter()
        .flatten()
    }

    /// Whether a slot other than the base colour and emission is bound: the material's model
    /// then varies over the surface and is mapped per hit ([`crate::scene::Scene::bsdf_at`]).
    pub fn varies_model(&self) -> bool {
        self.roughness.is_some()
            || self.metallic.is_some()
            || self.transmission.is_some()
            || self.specular.is_some()
            || self.specular_color.is_some()
            || self.coat.is_some()
            || self.coat_roughness.is_some()
    }
}

/// What reading a texture image found.
#[derive(Debug, PartialEq)]
pub enum ImageCheck<T> {
    /// It decodes (PNG, JPEG): the texture, or `()` for an image that was only validated.
    Readable(T),
    /// A format snell does not read (TGA, BMP, KTX2…), named: a warning, the texture is ignored.
    Unsupported(String),
}

/// Decodes an image that a material samples (`file` is its file name or URI, for the format
/// when the bytes do not tell; `name` names the texture in `snell info`). Loaders call this
/// once per image, at load time, so that a missing, truncated or corrupt image is reported
/// when the scene loads, not mid-render. `Err` is the human-readable reason the image is
/// unreadable, for the caller to locate.
pub fn load_texture(
    name: &str,
    file: &str,
    mime: Option<&str>,
    bytes: &[u8],
) -> Result<ImageCheck<Texture>, String> {
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_SIDE);
    limits.max_image_height = Some(MAX_SIDE);
    Ok(match decode(file, mime, bytes, limits)? {
        ImageCheck::Readable(img) => ImageCheck::Readable(Texture::from_image(name, img)?),
        ImageCheck::Unsupported(f) => ImageCheck::Unsupported(f),
    })
}

/// [`load_texture`] for an image a material samples (`sampled`), [`check_image`] for one that
/// only has to be readable: both loaders read every image they name once, one way or the other.
pub fn load_or_check(
    name: &str,
    file: &str,
    mime: Option<&str>,
    bytes: &[u8],
    sampled: bool,
) -> Result<ImageCheck<Option<Texture>>, String> {
    Ok(if sampled {
        match load_texture(name, file, mime, bytes)? {
            ImageCheck::Readable(t) => ImageCheck::Readable(Some(t)),
            ImageCheck::Unsupported(f) => ImageCheck::Unsupported(f),
        }
    } else {
        match check_image(file, mime, bytes)? {
            ImageCheck::Readable(()) => ImageCheck::Readable(None),
            ImageCheck::Unsupported(f) => ImageCheck::Unsupported(f),
        }
    })
}

/// Decodes an image that no material samples (a glTF image no material uses, an MTL `bump`
/// map) and drops it: a file that is there must still be readable. The checks and messages
/// of [`load_texture`], without its size bound ([`MAX_SIDE`]), since nothing is kept.
pub fn check_image(file: &str, mime: Option<&str>, bytes: &[u8]) -> Result<ImageCheck<()>, String> {
    Ok(match decode(file, mime, bytes, image::Limits::default())? {
        ImageCheck::Readable(_) => ImageCheck::Readable(()),
        ImageCheck::Unsupported(f) => ImageCheck::Unsupported(f),
    })
}

/// The format comes from the bytes, else from the MIME type, else from the file extension.
/// The image crate's default limits (512 MiB per allocation) bound a forged header.
fn decode(
    file: &str,
    mime: Option<&str>,
    bytes: &[u8],
    limits: image::Limits,
) -> Result<ImageCheck<image::DynamicImage>, String> {
    use image::ImageFormat;
    if bytes.is_empty() {
        return Err("empty file".into());
    }
    let format = image::guess_format(bytes)
        .ok()
        .or_else(|| mime.and_then(ImageFormat::from_mime_type))
        .or_else(|| ImageFormat::from_path(file).ok());
    let Some(format) = format else {
        return Err("not an image in any known format".into());
    };
    // EXR and Radiance HDR are read for environment maps only (`scene::environment`): a
    // material texture in them stays unsupported, as glTF allows PNG and JPEG alone.
    if !format.reading_enabled() || matches!(format, ImageFormat::OpenExr | ImageFormat::Hdr) {
        return Ok(ImageCheck::Unsupported(format!("{format:?}")));
    }
    let mut reader = image::ImageReader::with_format(std::io::Cursor::new(bytes), format);
    reader.limits(limits);
    reader.decode().map(ImageCheck::Readable).map_err(|e| {
        // Decoder messages may span lines; errors are one line.
        let e: Vec<String> = e.to_string().split_whitespace().map(String::from).collect();
        format!("unreadable {format:?} image: {}", e.join(" "))
    })
}

impl Texture {
    /// Texels from a decoded image: 8-bit images keep their sRGB-encoded values (decoded after
    /// filtering), deeper ones are decoded to linear now.
    fn from_image(name: &str, img: image::DynamicImage) -> Result<Texture, String> {
        let (width, height) = (img.width(), img.height());
        if width == 0 || height == 0 {
            return Err("the image is empty".into());
        }
        // 8-bit alpha is read from its bytes: `to_rgba32f` would first make a copy of the whole
        // image at 16 bytes per texel.
        let alphas = img.color().has_alpha().then(|| match &img {
            image::DynamicImage::ImageRgba8(b) => b.pixels().map(|p| byte_alpha(p[3])).collect(),
            image::DynamicImage::ImageLumaA8(b) => b.pixels().map(|p| byte_alpha(p[1])).collect(),
            _ => img
                .to_rgba32f()
                .pixels()
                .map(|p| p[3].clamp(0.0, 1.0))
                .collect(),
        });
        let (texels, encoding) = match img {
            image::DynamicImage::ImageLuma8(_)
            | image::DynamicImage::ImageLumaA8(_)
            | image::DynamicImage::ImageRgb8(_)
            | image::DynamicImage::ImageRgba8(_) => (
                // An RGB image's buffer becomes the texels as it is, without a copy.
                Texels::Bytes(img.into_rgb8().into_raw()),
                Encoding::Srgb,
            ),
            _ => (
                Texels::Float(
                    img.to_rgb32f()
                        .pixels()
                        .map(|p| Vec3::new(p[0], p[1], p[2]).map(srgb_to_linear))
                        .collect(),
                ),
                Encoding::Linear,
            ),
        };
        let linear = |t: Vec3| match encoding {
            Encoding::Srgb => t.map(srgb_to_linear),
            Encoding::Linear => t,
        };
        let sum: glam::DVec3 = texels.iter().map(|t| linear(t).as_dvec3()).sum();
        let average = (sum / texels.len() as f64).as_vec3();
        Ok(Texture {
            name: name.to_owned(),
            width,
            height,
            texels,
            encoding,
            average,
            alphas,
        })
    }

    /// The image read as data (metal and roughness, normals): its stored values, not decoded
    /// from sRGB. Deep images were decoded when read, so they are encoded back.
    pub fn into_data(mut self) -> Texture {
        if self.encoding == Encoding::Linear {
            for t in self.texels.floats_mut() {
                *t = t.map(linear_to_srgb);
            }
        }
        self.encoding = Encoding::Linear;
        let sum: glam::DVec3 = self.texels.iter().map(|t| t.as_dvec3()).sum();
        self.average = (sum / self.texels.len().max(1) as f64).as_vec3();
        self
    }

    /// The texture's linear value at `uv` (v down the image), wrapped and filtered as `r` says.
    #[inline]
    pub fn sample(&self, r: &TextureRef, uv: Vec2) -> Vec3 {
        let v = self.filtered(r, uv);
        match self.encoding {
            Encoding::Linear => v,
            Encoding::Srgb => v.map(srgb_to_linear),
        }
    }

    /// The stored (possibly encoded) value at `uv`, filtered.
    #[inline]
    fn filtered(&self, r: &TextureRef, uv: Vec2) -> Vec3 {
        self.filter(r, uv, self.average, |k| self.texels.get(k))
    }

    /// Channel `c` of the texture at `uv` (data textures: stored values).
    #[inline]
    pub fn channel(&self, c: &ChannelRef, uv: Vec2) -> f32 {
        match c.channel {
            Channel::R => self.sample(&c.r, uv).x,
            Channel::G => self.sample(&c.r, uv).y,
            Channel::B => self.sample(&c.r, uv).z,
            Channel::A => self.alpha(&c.r, uv),
        }
    }

    /// The image's alpha at `uv` (1 where it has none), filtered as its colour.
    #[inline]
    pub fn alpha(&self, r: &TextureRef, uv: Vec2) -> f32 {
        match &self.alphas {
            None => 1.0,
            Some(a) => self.filter(r, uv, 1.0, |k| a[k]),
        }
    }

    /// The value of `texel` (by index) at `uv`, wrapped and filtered as `r` says; `fallback`
    /// where `uv` is not finite.
    #[inline]
    fn filter<T: Lerp>(
        &self,
        r: &TextureRef,
        uv: Vec2,
        fallback: T,
        texel: impl Fn(usize) -> T,
    ) -> T {
        let uv = r.map(uv);
        if !uv.is_finite() {
            return fallback;
        }
        let (w, h) = (self.width as i64, self.height as i64);
        // Texel centres sit at (i + ½)/w, as in glTF viewers and Cycles.
        let x = uv.x as f64 * w as f64 - 0.5;
        let y = uv.y as f64 * h as f64 - 0.5;
        let at = |i: i64, j: i64| -> T {
            let i = wrap(i, w, r.wrap[0]);
            let j = wrap(j, h, r.wrap[1]);
            texel((j * w + i) as usize)
        };
        match r.filter {
            Filter::Nearest => at((x + 0.5).floor() as i64, (y + 0.5).floor() as i64),
            Filter::Bilinear => {
                let (x0, y0) = (x.floor(), y.floor());
                let (fx, fy) = ((x - x0) as f32, (y - y0) as f32);
                let (i, j) = (x0 as i64, y0 as i64);
                let c = [at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)];
                bilerp(c, Vec2::new(fx, fy))
            }
        }
    }
}

/// An 8-bit alpha as `image`'s `to_rgba32f` gives it.
#[inline]
fn byte_alpha(a: u8) -> f32 {
    a as f32 / 255.0
}

/// A texel index wrapped into `0..n`. Coordinates far outside the image (|uv| ≫ 1) saturate in
/// the f64 → i64 cast, which every mode still maps into range.
#[inline]
fn wrap(i: i64, n: i64, mode: Wrap) -> i64 {
    match mode {
        Wrap::Repeat => i.rem_euclid(n),
        Wrap::ClampToEdge => i.clamp(0, n - 1),
        Wrap::MirroredRepeat => {
            let m = i.rem_euclid(2 * n);
            if m < n {
                m
            } else {
                2 * n - 1 - m
            }
        }
    }
}

/// The sRGB transfer function's encoding (IEC 61966-2-1).
pub fn linear_to_srgb(c: f32) -> f32 {
    if c <= 0.0031308 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// The sRGB transfer function's decoding (IEC 61966-2-1).
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tex(w: u32, h: u32, f: impl Fn(u32, u32) -> f32) -> Texture {
        let texels = (0..h)
            .flat_map(|j| (0..w).map(move |i| (i, j)))
            .map(|(i, j)| Vec3::splat(f(i, j)))
            .collect::<Vec<_>>()
            .into();
        Texture {
            name: "t".into(),
            width: w,
            height: h,
            texels,
            encoding: Encoding::Linear,
            average: Vec3::ZERO,
            alphas: None,
        }
    }

    #[test]
    fn bytes_read_as_the_f32_of_k_over_255_and_convert_to_floats_unchanged() {
        let bytes: Vec<[u8; 3]> = (0..=255u8).map(|k| [k, 255 - k, k / 2]).collect();
        let mut t = Texels::Bytes(bytes.concat());
        assert_eq!(t.len(), 256);
        for (k, b) in bytes.iter().enumerate() {
            let want = Vec3::new(
                b[0] as f32 / 255.0,
                b[1] as f32 / 255.0,
                b[2] as f32 / 255.0,
            );
            assert_eq!(t.get(k), want);
        }
        let before: Vec<Vec3> = t.iter().collect();
        assert_eq!(t.floats_mut(), &before);
        assert_eq!(t, Texels::Float(before));
    }

    #[test]
    fn byte_alpha_is_what_to_rgba32f_gives() {
        let img = image::RgbaImage::from_fn(256, 1, |i, _| image::Rgba([0, 0, 0, i as u8]));
        let want = image::DynamicImage::ImageRgba8(img).to_rgba32f();
        for (k, p) in want.pixels().enumerate() {
            assert_eq!(byte_alpha(k as u8).to_bits(), p[3].to_bits(), "{k}");
        }
    }

    #[test]
    fn srgb_decoding_matches_the_standard() {
        assert_eq!(srgb_to_linear(0.0), 0.0);
        assert!((srgb_to_linear(1.0) - 1.0).abs() < 1e-6);
        assert!((srgb_to_linear(0.5) - 0.214_041).abs() < 1e-5);
        assert!((srgb_to_linear(0.04) - 0.04 / 12.92).abs() < 1e-9);
    }

    #[test]
    fn bilinear_hits_texel_centres_and_interpolates_between() {
        let t = tex(2, 1, |i, _| i as f32);
        let r = TextureRef::new(0);
        assert_eq!(t.sample(&r, Vec2::new(0.25, 0.5)).x, 0.0);
        assert_eq!(t.sample(&r, Vec2::new(0.75, 0.5)).x, 1.0);
        assert!((t.sample(&r, Vec2::new(0.5, 0.5)).x - 0.5).abs() < 1e-6);
        // Repeat: the left edge blends the last texel with the first.
        assert!((t.sample(&r, Vec2::new(0.0, 0.5)).x - 0.5).abs() < 1e-6);
        let clamp = TextureRef {
            wrap: [Wrap::ClampToEdge; 2],
            ..r
        };
        assert_eq!(t.sample(&clamp, Vec2::new(0.0, 0.5)).x, 0.0);
        assert_eq!(t.sample(&clamp, Vec2::new(7.0, 0.5)).x, 1.0);
    }

    #[test]
    fn wrap_modes() {
        assert_eq!(wrap(-1, 4, Wrap::Repeat), 3);
        assert_eq!(wrap(5, 4, Wrap::Repeat), 1);
        assert_eq!(wrap(-1, 4, Wrap::ClampToEdge), 0);
        assert_eq!(wrap(4, 4, Wrap::MirroredRepeat), 3);
        assert_eq!(wrap(-1, 4, Wrap::MirroredRepeat), 0);
        assert_eq!(wrap(i64::MAX, 4, Wrap::MirroredRepeat), 0);
        assert!((0..4).contains(&wrap(i64::MIN, 4, Wrap::Repeat)));
    }

    #[test]
    fn v_runs_down_the_image_and_nearest_picks_texels() {
        let t = tex(1, 2, |_, j| j as f32);
        let r = TextureRef {
            filter: Filter::Nearest,
            ..TextureRef::new(0)
        };
        assert_eq!(t.sample(&r, Vec2::new(0.5, 0.1)).x, 0.0);
        assert_eq!(t.sample(&r, Vec2::new(0.5, 0.9)).x, 1.0);
    }

    #[test]
    fn transform_follows_khr_texture_transform() {
        // The extension's example: rotation by π/2 maps u = 1 to v = −1.
        let r = TextureRef::new(0).with_transform(
            Vec2::new(0.5, 0.0),
            std::f32::consts::FRAC_PI_2,
            Vec2::new(2.0, 1.0),
        );
        let p = r.map(Vec2::new(1.0, 0.0));
        assert!((p - Vec2::new(0.5, -2.0)).length() < 1e-6, "{p}");
        let q = r.map(Vec2::new(0.0, 1.0));
        assert!((q - Vec2::new(1.5, 0.0)).length() < 1e-6, "{q}");
    }

    #[test]
    fn garbage_is_refused_with_a_reason() {
        let decode = |bytes: &[u8]| match load_texture("x", "x.png", None, bytes)? {
            ImageCheck::Readable(t) => Ok(t),
            ImageCheck::Unsupported(f) => Err(f),
        };
        assert!(decode(b"not an image").is_err());
        assert_eq!(check_image("x", None, b"").unwrap_err(), "empty file");
        let mut png = Vec::new();
        image::RgbImage::from_pixel(2, 2, image::Rgb([255, 128, 0]))
            .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
            .unwrap();
        assert_eq!(check_image("x", None, &png), Ok(ImageCheck::Readable(())));
        let t = decode(&png).unwrap();
        assert_eq!((t.width, t.height), (2, 2));
        assert_eq!(t.encoding, Encoding::Srgb);
        assert_eq!(t.texels, Texels::Bytes([255, 128, 0].repeat(4)));
        let got = t.sample(&TextureRef::new(0), Vec2::splat(0.5));
        assert!((got.y - srgb_to_linear(128.0 / 255.0)).abs() < 1e-6);
        assert!((t.average.y - srgb_to_linear(128.0 / 255.0)).abs() < 1e-6);
        let e = decode(&png[..png.len() / 2]).unwrap_err();
        assert!(e.starts_with("unreadable Png image"), "{e}");
        assert_eq!(
            check_image("x.tga", None, &[0; 64]),
            Ok(ImageCheck::Unsupported("Tga".into()))
        );
    }
}
