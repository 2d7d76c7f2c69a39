//! Images: decoded once before the walk, so that a missing or corrupt one is an error naming
//! it, and bound to materials as [`TextureRef`]s with their sampler and texture transform.

use std::borrow::Cow;
use std::collections::HashSet;

use glam::Vec2;

use super::buffers::read_uri;
use super::{Ctx, State, UriReader};
use crate::scene::texture::{load_or_check, Filter, ImageCheck, Wrap};
use crate::scene::{SceneBuilder, Texture, TextureRef};
use crate::{Error, Result};

/// Reads and decodes every image once, so that a missing or corrupt one is an error naming it
/// now (formats snell cannot read are a warning). The images a material's base-colour or
/// emissive, metallic-roughness or normal slot samples come back as textures, for [`texture_ref`] to bind; the others are
/// only checked.
pub(super) fn decode_images(
    name: &str,
    doc: &gltf::Document,
    buffers: &[Cow<'_, [u8]>],
    read: &UriReader,
    builder: &mut SceneBuilder,
) -> Result<Vec<Option<Texture>>> {
    let root = doc.as_json();
    // Every material, used by the scene or not: which materials the walk reaches is not known
    // yet. Indices are in range: `validate` checked them.
    let mut sampled = HashSet::new();
    for m in &root.materials {
        let info = |i: &Option<gltf::json::texture::Info>| i.as_ref().map(|i| i.index.value());
        let ext = m.extensions.as_ref();
        let specular = ext.and_then(|e| e.specular.as_ref());
        let clearcoat = ext.and_then(|e| e.others.get("KHR_materials_clearcoat"));
        let indices = [
            info(&m.pbr_metallic_roughness.base_color_texture),
            info(&m.emissive_texture),
            info(&m.pbr_metallic_roughness.metallic_roughness_texture),
            m.normal_texture.as_ref().map(|n| n.index.value()),
            ext.and_then(|e| e.transmission.as_ref())
                .and_then(|t| info(&t.transmission_texture)),
            specular.and_then(|s| info(&s.specular_texture)),
            specular.and_then(|s| info(&s.specular_color_texture)),
        ]
        .into_iter()
        .flatten()
        .chain(
            COAT_TEXTURES
                .iter()
                .filter_map(|k| json_index(clearcoat?.get(*k)?)),
        );
        for index in indices {
            if let Some(t) = root.textures.get(index) {
                sampled.insert(t.source.value());
            }
        }
    }
    let mut out = Vec::with_capacity(root.images.len());
    // From the JSON, not `gltf::Image::source`, which panics on a bufferView without mimeType.
    for (i, img) in root.images.iter().enumerate() {
        let element = format!("images[{i}]");
        let mime = img.mime_type.as_ref().map(|m| m.0.as_str());
        let (bytes, label, file): (Cow<'_, [u8]>, String, &str) = match (&img.uri, img.buffer_view)
        {
            (Some(uri), None) => {
                let label = if uri.starts_with("data:") {
                    "data URI".to_owned()
                } else {
                    format!("'{uri}'")
                };
                let data = read_uri(name, &element, uri, read)?;
                (Cow::Owned(data), label, uri.as_str())
            }
            (None, Some(v)) => {
                let data = doc
                    .views()
                    .nth(v.value())
                    .and_then(|view| {
                        let b = buffers.get(view.buffer().index())?;
                        b.get(view.offset()..view.offset().checked_add(view.length())?)
                    })
                    .ok_or_else(|| {
                        Error::bad(
                            name,
                            &element,
                            format!(
                                "bufferView {} is missing or lies outside its buffer",
                                v.value()
                            ),
                        )
                    })?;
                (Cow::Borrowed(data), format!("bufferView {}", v.value()), "")
            }
            _ => {
                return Err(Error::bad(
                    name,
                    element,
                    "an image needs exactly one of uri and bufferView",
                ))
            }
        };
        let texture_name = img.name.clone().unwrap_or_else(|| element.clone());
        let checked = load_or_check(&texture_name, file, mime, &bytes, sampled.contains(&i));
        match checked {
            Ok(ImageCheck::Readable(t)) => out.push(t),
            Ok(ImageCheck::Unsupported(f)) => {
                builder.warn(format!(
                    "{element} ({label}): {f} images are not supported: ignored"
                ));
                out.push(None);
            }
            Err(e) => return Err(Error::bad(name, element, format!("{label}: {e}"))),
        }
    }
    Ok(out)
}

/// A texture reference: the image [`decode_images`] decoded (moved into the builder on first
/// use), the sampler's wrap modes and filter, and the texture transform. `None` when the image
/// is in a format snell does not read (already reported): the material keeps its factor.
pub(super) fn texture_ref(
    ctx: &Ctx,
    st: &mut State,
    info: &gltf::texture::Info,
    at: &str,
    data: bool,
) -> Result<Option<TextureRef>> {
    let Some(mut r) = image_ref(st, &info.texture(), data) else {
        return Ok(None);
    };
    if let Some(tt) = info.texture_transform() {
        let (o, rot, sc) = (tt.offset(), tt.rotation(), tt.scale());
        if !(o.iter().chain(&sc).all(|x| x.is_finite()) && rot.is_finite()) {
            return Err(ctx.bad(
                format!("{at}.extensions.KHR_texture_transform"),
                "offset, rotation and scale must be finite",
            ));
        }
        r = r.with_transform(Vec2::from(o), rot, Vec2::from(sc));
    }
    Ok(Some(r))
}

/// The textures of `KHR_materials_clearcoat`, which the gltf crate does not parse.
pub(super) const COAT_TEXTURES: [&str; 3] = [
    "clearcoatTexture",
    "clearcoatRoughnessTexture",
    "clearcoatNormalTexture",
];

/// The `index` of a textureInfo given as raw JSON.
fn json_index(v: &serde_json::Value) -> Option<usize> {
    v.get("index")?.as_u64().map(|i| i as usize)
}

/// A textureInfo the gltf crate leaves as raw JSON (an extension it does not parse): its
/// reference, its `texCoord` (or the transform's), and its `scale` (1 when absent).
pub(super) fn json_texture_ref(
    ctx: &Ctx,
    st: &mut State,
    v: &serde_json::Value,
    at: &str,
    data: bool,
) -> Result<Option<(TextureRef, u32, f32)>> {
    let index =
        json_index(v).ok_or_else(|| ctx.bad(format!("{at}.index"), "missing or not an index"))?;
    let tex = ctx.doc.textures().nth(index).ok_or_else(|| {
        ctx.bad(
            format!("{at}.index"),
            format!("texture {index} does not exist"),
        )
    })?;
    let number = |key: &str, default: f64| -> Result<f64> {
        match v.get(key) {
            None => Ok(default),
            Some(x) => x
                .as_f64()
                .filter(|x| x.is_finite())
                .ok_or_else(|| ctx.bad(format!("{at}.{key}"), "must be a finite number")),
        }
    };
    let scale = number("scale", 1.0)? as f32;
    let mut set = number("texCoord", 0.0)? as u32;
    let Some(mut r) = image_ref(st, &tex, data) else {
        return Ok(None);
    };
    if let Some(t) = v
        .get("extensions")
        .and_then(|e| e.get("KHR_texture_transform"))
    {
        let (tr, s) = json_transform(ctx, t, &format!("{at}.extensions.KHR_texture_transform"))?;
        r = tr.apply(r);
        set = s.unwrap_or(set);
    }
    Ok(Some((r, set, scale)))
}

/// A `KHR_texture_transform` read from raw JSON (on a `normalTexture` or an extension's
/// texture, which the gltf crate does not read it on), and its `texCoord` override.
pub(super) fn json_transform(
    ctx: &Ctx,
    v: &serde_json::Value,
    at: &str,
) -> Result<(Transform, Option<u32>)> {
    let bad = || {
        ctx.bad(
            at.to_owned(),
            "offset, rotation and scale must be finite numbers",
        )
    };
    let pair = |key: &str, default: [f32; 2]| -> Result<[f32; 2]> {
        match v.get(key) {
            None => Ok(default),
            Some(x) => {
                let a = x.as_array().filter(|a| a.len() == 2).ok_or_else(bad)?;
                let f = |i: usize| a[i].as_f64().map(|x| x as f32).filter(|x| x.is_finite());
                Ok([f(0).ok_or_else(bad)?, f(1).ok_or_else(bad)?])
            }
        }
    };
    let rotation = match v.get("rotation") {
        None => 0.0,
        Some(x) => x
            .as_f64()
            .map(|x| x as f32)
            .filter(|x| x.is_finite())
            .ok_or_else(bad)?,
    };
    let set = v.get("texCoord").and_then(|x| x.as_u64()).map(|x| x as u32);
    Ok((
        Transform {
            offset: Vec2::from(pair("offset", [0.0, 0.0])?),
            rotation,
            scale: Vec2::from(pair("scale", [1.0, 1.0])?),
        },
        set,
    ))
}

/// `KHR_texture_transform`'s three parts.
pub(super) struct Transform {
    offset: Vec2,
    rotation: f32,
    scale: Vec2,
}

impl Transform {
    fn apply(&self, r: TextureRef) -> TextureRef {
        r.with_transform(self.offset, self.rotation, self.scale)
    }
}

/// A `normalTexture`'s reference with its sampler and `KHR_texture_transform`, and its
/// `texCoord` (the transform's when it overrides it).
pub(super) fn normal_ref(
    ctx: &Ctx,
    st: &mut State,
    nt: &gltf::material::NormalTexture,
    at: &str,
) -> Result<Option<(TextureRef, u32)>> {
    // Normals are data: the image's values, never sRGB-decoded.
    let Some(r) = image_ref(st, &nt.texture(), true) else {
        return Ok(None);
    };
    match nt.extension_value("KHR_texture_transform") {
        None => Ok(Some((r, nt.tex_coord()))),
        Some(t) => {
            let (tr, set) =
                json_transform(ctx, t, &format!("{at}.extensions.KHR_texture_transform"))?;
            Ok(Some((tr.apply(r), set.unwrap_or(nt.tex_coord()))))
        }
    }
}

/// [`texture_ref`] without a texture transform: the image and its sampler.
pub(super) fn image_ref(
    st: &mut State,
    tex: &gltf::texture::Texture,
    data: bool,
) -> Option<TextureRef> {
    let i = tex.source().index();
    let texture = match st.images.get(&(i, data)) {
        Some(&k) => k,
        None => {
            // An image may serve as colour and as data: each use gets its own texture.
            let decoded = st.textures.get(i).and_then(Option::clone)?;
            let decoded = if data { decoded.into_data() } else { decoded };
            let k = st.builder.add_texture(decoded);
            st.images.insert((i, data), k);
            k
        }
    };
    let sampler = tex.sampler();
    let wrap = |m: gltf::texture::WrappingMode| match m {
        gltf::texture::WrappingMode::ClampToEdge => Wrap::ClampToEdge,
        gltf::texture::WrappingMode::MirroredRepeat => Wrap::MirroredRepeat,
        gltf::texture::WrappingMode::Repeat => Wrap::Repeat,
    };
    let filter = match sampler.mag_filter() {
        Some(gltf::texture::MagFilter::Nearest) => Filter::Nearest,
        _ => Filter::Bilinear,
    };
    Some(TextureRef {
        wrap: [wrap(sampler.wrap_s()), wrap(sampler.wrap_t())],
        filter,
        ..TextureRef::new(texture)
    })
}
