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
        let slots = [
            &m.pbr_metallic_roughness.base_color_texture,
            &m.emissive_texture,
            &m.pbr_metallic_roughness.metallic_roughness_texture,
        ];
        let normal = m.normal_texture.as_ref().map(|n| n.index.value());
        let transmission = m
            .extensions
            .as_ref()
            .and_then(|e| e.transmission.as_ref())
            .and_then(|t| t.transmission_texture.as_ref())
            .map(|i| i.index.value());
        for index in slots
            .into_iter()
            .flatten()
            .map(|i| i.index.value())
            .chain(normal)
            .chain(transmission)
        {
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

/// [`texture_ref`] without a texture transform: the image and its sampler. (The gltf crate
/// reads `KHR_texture_transform` only on `textureInfo`s, not on `normalTexture`.)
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
