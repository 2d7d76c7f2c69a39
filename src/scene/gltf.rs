//! glTF 2.0 loader: `.gltf` (external or `data:` buffers) and `.glb`, fed into a [`SceneBuilder`].
//!
//! This module owns everything between the bytes of a glTF asset and the builder: the GLB
//! container, the `extensionsRequired` policy, buffer resolution, bounds-checked accessor
//! decoding, the node-hierarchy walk (f64 transforms, cycle and shared-child checks), and the
//! mapping of cameras, `KHR_lights_punctual` lights and PBR materials onto snell's scene IR.
//!
//! The `gltf` crate provides the JSON types and most of the schema validation. Accessors are
//! decoded here instead of with the crate's readers, because those trust offsets and lengths
//! (they can panic or silently return fewer elements on a short buffer); every read below is
//! range-checked first and a failure names the accessor, buffer view or buffer.

use std::borrow::Cow;
use std::collections::{HashMap, HashSet};
use std::path::Path;
use std::sync::Arc;

use glam::{DMat4, DQuat, DVec3, DVec4, Vec2, Vec3};
use gltf::accessor::{DataType, Dimensions};
use gltf::json;
use gltf::json::validation::{Checked, Validate};
use gltf::mesh::{Mode, Semantic};

use super::builder::{LocalMesh, SphereHint};
use super::texture::{check_image, load_texture, Filter, ImageCheck, Wrap};
use super::{
    Bsdf, Light, LightUnits, LoadOptions, Material, MaterialTextures, Scene, SceneBuilder, Texture,
    TextureRef,
};
use crate::{Error, Result};

/// Extensions snell can honour when a file lists them in `extensionsRequired`.
pub const SUPPORTED_EXTENSIONS: &[&str] = &[
    "KHR_lights_punctual",
    "KHR_materials_transmission",
    "KHR_materials_ior",
    "KHR_materials_emissive_strength",
    "KHR_materials_specular",
    "KHR_materials_volume",
    "KHR_texture_transform",
];

/// Luminous efficacy used to turn candela / lux into W/sr / W/m² (the inverse of Blender's
/// default export, and what Cycles renders).
const LUMENS_PER_WATT: f32 = 683.0;

/// Upper bound on the element count of an accessor without a buffer view (all zeros, possibly
/// patched by sparse values): such a count costs memory without any bytes backing it.
const MAX_IMPLICIT_ELEMENTS: usize = 1 << 26;

/// Loads a `.gltf` or `.glb` file; external buffers are read relative to the file's directory.
pub fn load(path: &Path, opts: &LoadOptions) -> Result<Scene> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let read = |uri: &str| -> std::result::Result<Vec<u8>, String> {
        let file = dir.join(uri);
        std::fs::read(&file).map_err(|e| format!("cannot read '{}': {e}", file.display()))
    };
    load_bytes(&path.display().to_string(), &bytes, &read, opts)
}

/// Loads a `.gltf` (JSON) or `.glb` held in memory. `name` names the asset in messages;
/// `resources` returns the bytes of an external (relative, percent-decoded) URI such as
/// `room.bin`, or `None` when it does not exist. `data:` URIs are decoded here.
pub fn load_from_memory(
    name: &str,
    bytes: &[u8],
    resources: &dyn Fn(&str) -> Option<Vec<u8>>,
    opts: &LoadOptions,
) -> Result<Scene> {
    let read = |uri: &str| resources(uri).ok_or_else(|| format!("resource '{uri}' not found"));
    load_bytes(name, bytes, &read, opts)
}

/// Reads an external URI; the error is a human-readable reason.
type UriReader<'r> = dyn Fn(&str) -> std::result::Result<Vec<u8>, String> + 'r;

fn load_bytes(name: &str, bytes: &[u8], read: &UriReader, opts: &LoadOptions) -> Result<Scene> {
    let (mut root, bin, text) = parse_container(name, bytes)?;
    let precise = precise_node_transforms(&root, text);
    let mut builder = SceneBuilder::new(name, opts);
    check_version(name, &root)?;
    check_extensions(name, &mut root, &mut builder)?;
    precheck(name, &root)?;
    validate(name, &root, &mut builder)?;
    let doc = gltf::Document::from_json_without_validation(root);
    let buffers = load_buffers(name, &doc, bin, read)?;
    let textures = decode_images(name, &doc, &buffers, read, &mut builder)?;
    let ctx = Ctx {
        name,
        doc: &doc,
        buffers: &buffers,
        precise: &precise,
    };
    let mut st = State {
        builder,
        meshes: HashMap::new(),
        materials: HashMap::new(),
        images: HashMap::new(),
        textures,
        camera_names: HashSet::new(),
        counts: Counts::default(),
    };
    walk(&ctx, &mut st, opts)?;
    st.report_counts(&ctx);
    st.builder.finish()
}

// ---------------------------------------------------------------------------------------------
// Container, version, extensions, validation
// ---------------------------------------------------------------------------------------------

const GLB_JSON: u32 = 0x4E4F_534A;
const GLB_BIN: u32 = 0x004E_4942;

/// Splits off the GLB container if there is one and parses the JSON.
/// The parsed JSON, the GLB binary chunk if any, and the JSON text.
type Container<'b> = (json::Root, Option<&'b [u8]>, &'b [u8]);

fn parse_container<'b>(name: &str, bytes: &'b [u8]) -> Result<Container<'b>> {
    if bytes.is_empty() {
        return Err(Error::bad(name, "file", "the file is empty"));
    }
    if bytes.starts_with(b"glTF") {
        let (json_chunk, bin) = split_glb(name, bytes)?;
        Ok((
            parse_json(name, json_chunk, "GLB JSON chunk")?,
            bin,
            json_chunk,
        ))
    } else {
        // A BOM is forbidden by the spec but harmless; serde_json would reject it.
        let text = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
        Ok((parse_json(name, text, "JSON")?, None, text))
    }
}

/// A node's transform numbers as written in the file, in f64.
#[derive(Clone, Copy, Default)]
struct PreciseTrs {
    matrix: Option<[f64; 16]>,
    translation: Option<[f64; 3]>,
    rotation: Option<[f64; 4]>,
    scale: Option<[f64; 3]>,
}

/// gltf-json stores node transforms as f32, which 1e5 units from the origin rounds positions
/// by millimetres, enough to open gaps between the walls of a room. When some node sits that
/// far out, the numbers are read again from the text in f64; otherwise f32 loses nothing that
/// matters and the second parse is skipped.
fn precise_node_transforms(root: &json::Root, text: &[u8]) -> Vec<PreciseTrs> {
    const FAR: f32 = 1e3;
    let far = root.nodes.iter().any(|n| {
        n.translation
            .is_some_and(|t| t.iter().any(|x| x.abs() >= FAR))
            || n.matrix
                .is_some_and(|m| m[12..15].iter().any(|x| x.abs() >= FAR))
    });
    if !far {
        return Vec::new();
    }
    let Ok(value) = serde_json::from_slice::<serde_json::Value>(text) else {
        return Vec::new();
    };
    fn numbers<const N: usize>(v: Option<&serde_json::Value>) -> Option<[f64; N]> {
        let a = v?.as_array()?;
        if a.len() != N {
            return None;
        }
        let mut out = [0.0; N];
        for (o, x) in out.iter_mut().zip(a) {
            *o = x.as_f64()?;
        }
        Some(out)
    }
    let Some(nodes) = value.get("nodes").and_then(|n| n.as_array()) else {
        return Vec::new();
    };
    nodes
        .iter()
        .map(|n| PreciseTrs {
            matrix: numbers(n.get("matrix")),
            translation: numbers(n.get("translation")),
            rotation: numbers(n.get("rotation")),
            scale: numbers(n.get("scale")),
        })
        .collect()
}

fn parse_json(name: &str, text: &[u8], element: &str) -> Result<json::Root> {
    // Some writers pad the GLB JSON chunk with NULs instead of spaces.
    let end = text
        .iter()
        .rposition(|&b| b != 0 && !b.is_ascii_whitespace())
        .map_or(0, |i| i + 1);
    let text = &text[..end];
    if text.iter().find(|b| !b.is_ascii_whitespace()) != Some(&b'{') {
        return Err(Error::bad(
            name,
            element,
            "not glTF: the JSON must be an object starting with '{'",
        ));
    }
    json::deserialize::from_slice::<json::Root>(text)
        .map_err(|e| Error::bad(name, element, format!("invalid glTF JSON: {e}")))
}

/// The JSON chunk and the optional BIN chunk of a GLB file, with every length checked.
fn split_glb<'b>(name: &str, bytes: &'b [u8]) -> Result<(&'b [u8], Option<&'b [u8]>)> {
    let u32_at = |off: usize| {
        bytes
            .get(off..off.checked_add(4)?)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    };
    let (Some(version), Some(length)) = (u32_at(4), u32_at(8)) else {
        return Err(Error::bad(
            name,
            "GLB header",
            format!("only {} bytes: a GLB header needs 12", bytes.len()),
        ));
    };
    if version != 2 {
        return Err(Error::bad(
            name,
            "GLB header",
            format!("GLB version {version}: only version 2 is supported"),
        ));
    }
    let length = length as usize;
    if length < 20 {
        return Err(Error::bad(
            name,
            "GLB header",
            format!("total length {length} is too small for a header and a JSON chunk"),
        ));
    }
    if length > bytes.len() {
        return Err(Error::bad(
            name,
            "GLB header",
            format!(
                "the header says {length} bytes but the file has {} (truncated?)",
                bytes.len()
            ),
        ));
    }
    let mut pos = 12usize;
    let mut chunk = 0usize;
    let mut json_chunk = None;
    let mut bin = None;
    while pos < length {
        let element = format!("GLB chunk {chunk}");
        let (Some(chunk_len), Some(kind)) = (u32_at(pos), u32_at(pos + 4)) else {
            return Err(Error::bad(
                name,
                element,
                format!("truncated chunk header at byte {pos}"),
            ));
        };
        let start = pos + 8;
        let end = start
            .checked_add(chunk_len as usize)
            .filter(|&e| e <= length)
            .ok_or_else(|| {
                Error::bad(
                    name,
                    &element,
                    format!(
                        "chunk length {chunk_len} at byte {pos} runs past the end of the data \
                         ({length} bytes)"
                    ),
                )
            })?;
        let data = &bytes[start..end];
        match (chunk, kind) {
            (0, GLB_JSON) => json_chunk = Some(data),
            (0, _) => {
                return Err(Error::bad(
                    name,
                    element,
                    format!("the first chunk must be JSON, found type 0x{kind:08x}"),
                ))
            }
            (_, GLB_JSON) => {
                return Err(Error::bad(name, element, "a second JSON chunk"));
            }
            (_, GLB_BIN) if bin.is_none() => bin = Some(data),
            // The spec says to ignore chunks of unknown type.
            _ => {}
        }
        pos = end;
        chunk += 1;
    }
    let json_chunk = json_chunk.ok_or_else(|| Error::bad(name, "GLB chunk 0", "no JSON chunk"))?;
    Ok((json_chunk, bin))
}

fn check_version(name: &str, root: &json::Root) -> Result<()> {
    let major = |v: &str| v.split('.').next().map(str::to_owned).unwrap_or_default();
    if major(&root.asset.version) != "2" {
        return Err(Error::bad(
            name,
            "asset.version",
            format!(
                "glTF version '{}': snell reads glTF 2.x",
                root.asset.version
            ),
        ));
    }
    if let Some(min) = &root.asset.min_version {
        if min.as_str() != "2.0" {
            return Err(Error::bad(
                name,
                "asset.minVersion",
                format!("the file needs glTF {min}: snell reads glTF 2.0"),
            ));
        }
    }
    Ok(())
}

/// Rejects unsupported required extensions, and warns about used-but-unsupported ones.
fn check_extensions(name: &str, root: &mut json::Root, builder: &mut SceneBuilder) -> Result<()> {
    for (i, ext) in root.extensions_required.iter().enumerate() {
        if !SUPPORTED_EXTENSIONS.contains(&ext.as_str()) {
            return Err(Error::bad(
                name,
                format!("extensionsRequired[{i}]"),
                format!(
                    "required extension {ext} is not supported by snell (supported: {})",
                    SUPPORTED_EXTENSIONS.join(", ")
                ),
            ));
        }
    }
    // The crate's validation rejects required extensions it has no parser switch for
    // (KHR_materials_specular, KHR_materials_volume), although snell handles them: the check
    // above replaces it.
    root.extensions_required.clear();
    for ext in &root.extensions_used {
        if !SUPPORTED_EXTENSIONS.contains(&ext.as_str()) {
            builder.warn(format!(
                "extension {ext} is used by the file but not supported: ignored"
            ));
        }
    }
    Ok(())
}

/// Checks that would otherwise panic inside the `gltf` crate's validation.
fn precheck(name: &str, root: &json::Root) -> Result<()> {
    // gltf-json's primitive hook indexes `accessors` with the POSITION index unchecked.
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, prim) in mesh.primitives.iter().enumerate() {
            if let Some(a) = prim.attributes.get(&Checked::Valid(Semantic::Positions)) {
                if a.value() >= root.accessors.len() {
                    return Err(Error::bad(
                        name,
                        format!("meshes[{m}].primitives[{p}].attributes[\"POSITION\"]"),
                        format!(
                            "accessor {} does not exist (the file has {})",
                            a.value(),
                            root.accessors.len()
                        ),
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Schema validation by the `gltf` crate, reported as one located line.
fn validate(name: &str, root: &json::Root, builder: &mut SceneBuilder) -> Result<()> {
    let mut errors: Vec<(json::Path, json::validation::Error)> = Vec::new();
    root.validate(root, json::Path::new, &mut |path, err| {
        errors.push((path(), err))
    });
    // POSITION min/max are required by the spec but snell never reads them: tolerate.
    let before = errors.len();
    errors.retain(|(path, _)| {
        let p = path.as_str();
        !(p.ends_with("[\"POSITION\"].min") || p.ends_with("[\"POSITION\"].max"))
    });
    if errors.len() < before {
        builder.warn("POSITION accessors without valid min/max (required by glTF): tolerated");
    }
    let Some((path, err)) = errors.first() else {
        return Ok(());
    };
    use json::validation::Error as V;
    let what = match err {
        V::IndexOutOfBounds => "index out of range: no such element",
        V::Invalid => "invalid value",
        V::Missing => "required property missing",
        V::Oversize => "value too large",
        V::Unsupported => "not supported",
    };
    let more = match errors.len() - 1 {
        0 => String::new(),
        1 => " (and 1 more problem)".to_owned(),
        n => format!(" (and {n} more problems)"),
    };
    Err(Error::bad(name, path.as_str(), format!("{what}{more}")))
}

// ---------------------------------------------------------------------------------------------
// Buffers and accessors
// ---------------------------------------------------------------------------------------------

fn load_buffers<'b>(
    name: &str,
    doc: &gltf::Document,
    bin: Option<&'b [u8]>,
    read: &UriReader,
) -> Result<Vec<Cow<'b, [u8]>>> {
    let mut out = Vec::new();
    for b in doc.buffers() {
        let i = b.index();
        let element = format!("buffers[{i}]");
        let (data, what): (Cow<'b, [u8]>, String) = match b.source() {
            gltf::buffer::Source::Bin => match bin {
                Some(bin) if i == 0 => (Cow::Borrowed(bin), "the GLB binary chunk".into()),
                _ => {
                    return Err(Error::bad(
                        name,
                        element,
                        "the buffer has no uri and is not the binary chunk of a .glb",
                    ))
                }
            },
            gltf::buffer::Source::Uri(uri) => {
                let data = read_uri(name, &element, uri, read)?;
                let what = if uri.starts_with("data:") {
                    "the data URI".to_owned()
                } else {
                    format!("'{uri}'")
                };
                (Cow::Owned(data), what)
            }
        };
        if data.len() < b.length() {
            return Err(Error::bad(
                name,
                element,
                format!(
                    "{what} has {} bytes but byteLength is {} (truncated?)",
                    data.len(),
                    b.length()
                ),
            ));
        }
        out.push(data);
    }
    Ok(out)
}

/// Reads and decodes every image once, so that a missing or corrupt one is an error naming it
/// now (formats snell cannot read are a warning). The images a material's base-colour or
/// emissive slot samples come back as textures, for [`texture_ref`] to bind; the others are
/// only checked.
fn decode_images(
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
        ];
        for info in slots.into_iter().flatten() {
            if let Some(t) = root.textures.get(info.index.value()) {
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
        let checked = if sampled.contains(&i) {
            let texture_name = img.name.clone().unwrap_or_else(|| element.clone());
            load_texture(&texture_name, file, mime, &bytes).map(|c| match c {
                ImageCheck::Readable(t) => ImageCheck::Readable(Some(t)),
                ImageCheck::Unsupported(f) => ImageCheck::Unsupported(f),
            })
        } else {
            check_image(file, mime, &bytes).map(|c| match c {
                ImageCheck::Readable(()) => ImageCheck::Readable(None),
                ImageCheck::Unsupported(f) => ImageCheck::Unsupported(f),
            })
        };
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

fn read_uri(name: &str, element: &str, uri: &str, read: &UriReader) -> Result<Vec<u8>> {
    if let Some(rest) = uri.strip_prefix("data:") {
        let (meta, payload) = rest
            .split_once(',')
            .ok_or_else(|| Error::bad(name, element, "data URI without a ',' separator"))?;
        return if meta.ends_with(";base64") {
            base64_decode(payload).map_err(|e| Error::bad(name, element, format!("data URI: {e}")))
        } else {
            Ok(percent_decode(payload))
        };
    }
    if let Some(scheme) = uri_scheme(uri) {
        return Err(Error::bad(
            name,
            element,
            format!("URI scheme '{scheme}:' is not supported (use a relative path or a data: URI)"),
        ));
    }
    let path = String::from_utf8_lossy(&percent_decode(uri)).into_owned();
    read(&path).map_err(|e| Error::bad(name, element, e))
}

/// The scheme of an absolute URI (`http`, `file`, …); `None` for relative references.
/// One-letter "schemes" are Windows drive letters, i.e. paths.
fn uri_scheme(uri: &str) -> Option<&str> {
    let (scheme, _) = uri.split_once(':')?;
    let mut chars = scheme.chars();
    let first = chars.next()?;
    (scheme.len() > 1
        && first.is_ascii_alphabetic()
        && chars.all(|c| c.is_ascii_alphanumeric() || matches!(c, '+' | '-' | '.')))
    .then_some(scheme)
}

fn percent_decode(s: &str) -> Vec<u8> {
    let b = s.as_bytes();
    let hex = |c: u8| (c as char).to_digit(16).map(|d| d as u8);
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            if let (Some(h), Some(l)) = (
                b.get(i + 1).copied().and_then(hex),
                b.get(i + 2).copied().and_then(hex),
            ) {
                out.push(h << 4 | l);
                i += 3;
                continue;
            }
        }
        out.push(b[i]);
        i += 1;
    }
    out
}

/// Standard (and URL-safe) base64, padding optional, ASCII whitespace skipped.
fn base64_decode(s: &str) -> std::result::Result<Vec<u8>, String> {
    let mut out = Vec::with_capacity(s.len() / 4 * 3 + 3);
    let mut acc = 0u32;
    let mut bits = 0u32;
    let mut padded = false;
    for (i, c) in s.bytes().enumerate() {
        let v = match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' | b'-' => 62,
            b'/' | b'_' => 63,
            b'=' => {
                padded = true;
                continue;
            }
            c if c.is_ascii_whitespace() => continue,
            _ => {
                return Err(format!(
                    "invalid base64 character {:?} at offset {i}",
                    c as char
                ))
            }
        };
        if padded {
            return Err(format!("base64 data continues after '=' at offset {i}"));
        }
        acc = (acc << 6) | u32::from(v);
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
            acc &= (1 << bits) - 1;
        }
    }
    if bits == 6 {
        return Err("truncated base64 data (one character too many or too few)".into());
    }
    Ok(out)
}

/// What every stage of the walk reads: the document and its loaded buffers (images are read
/// before the walk, by `decode_images`).
struct Ctx<'a> {
    name: &'a str,
    doc: &'a gltf::Document,
    buffers: &'a [Cow<'a, [u8]>],
    /// f64 node transforms where they matter (empty otherwise), indexed like `nodes`.
    precise: &'a [PreciseTrs],
}

impl<'a> Ctx<'a> {
    fn bad(&self, element: impl Into<String>, message: impl Into<String>) -> Error {
        Error::bad(self.name, element, message)
    }

    /// The bytes of a buffer view, checked against its buffer.
    fn view_bytes(&self, view: &gltf::buffer::View) -> Result<&'a [u8]> {
        let b = view.buffer().index();
        let element = format!("bufferViews[{}]", view.index());
        let buf: &'a [u8] = self
            .buffers
            .get(b)
            .ok_or_else(|| self.bad(&element, format!("buffer {b} does not exist")))?;
        let (start, len) = (view.offset(), view.length());
        start
            .checked_add(len)
            .and_then(|end| buf.get(start..end))
            .ok_or_else(|| {
                self.bad(
                    &element,
                    format!(
                        "bytes {start}..{} lie outside buffer {b} ({} bytes)",
                        start.saturating_add(len),
                        buf.len()
                    ),
                )
            })
    }

    /// The bytes of `count` elements of `size` bytes, `stride` apart, `offset` bytes into a
    /// view; returns them with the effective stride.
    fn strided(
        &self,
        view: &gltf::buffer::View,
        offset: usize,
        count: usize,
        size: usize,
        stride: Option<usize>,
        element: &str,
    ) -> Result<(&'a [u8], usize)> {
        let bytes = self.view_bytes(view)?;
        let stride = stride.unwrap_or(size);
        if stride < size {
            return Err(self.bad(
                element,
                format!(
                    "byteStride {stride} of buffer view {} is smaller than the element size {size}",
                    view.index()
                ),
            ));
        }
        if count == 0 {
            return Ok((&[], stride));
        }
        let end = (count - 1)
            .checked_mul(stride)
            .and_then(|n| n.checked_add(size))
            .and_then(|n| n.checked_add(offset));
        match end {
            Some(end) if end <= bytes.len() => Ok((&bytes[offset..end], stride)),
            _ => Err(self.bad(
                element,
                format!(
                    "{count} elements of {size} bytes (stride {stride}) from byte {offset} do not \
                     fit in buffer view {} ({} bytes)",
                    view.index(),
                    bytes.len()
                ),
            )),
        }
    }

    /// Decodes every element of an accessor (dense part, then sparse substitutions).
    fn read_accessor<T: Copy>(
        &self,
        acc: &gltf::Accessor,
        element: &str,
        zero: T,
        decode: &dyn Fn(&[u8]) -> T,
    ) -> Result<Vec<T>> {
        let count = acc.count();
        let size = acc.size();
        let mut out: Vec<T> = match acc.view() {
            Some(view) => {
                let (bytes, stride) =
                    self.strided(&view, acc.offset(), count, size, view.stride(), element)?;
                (0..count)
                    .map(|i| decode(&bytes[i * stride..i * stride + size]))
                    .collect()
            }
            None => {
                if count > MAX_IMPLICIT_ELEMENTS {
                    return Err(self.bad(
                        element,
                        format!("count {count} without a bufferView is implausibly large"),
                    ));
                }
                vec![zero; count]
            }
        };
        if let Some(sparse) = acc.sparse() {
            let n = sparse.count();
            if n > count {
                return Err(self.bad(
                    element,
                    format!("sparse count {n} exceeds the accessor count {count}"),
                ));
            }
            let indices = sparse.indices();
            let isize_ = indices.index_type().size();
            let (ib, _) =
                self.strided(&indices.view(), indices.offset(), n, isize_, None, element)?;
            let values = sparse.values();
            let (vb, _) = self.strided(&values.view(), values.offset(), n, size, None, element)?;
            for k in 0..n {
                let target = read_uint(&ib[k * isize_..(k + 1) * isize_]) as usize;
                let slot = out.get_mut(target).ok_or_else(|| {
                    self.bad(
                        element,
                        format!("sparse index {target} is out of range (count {count})"),
                    )
                })?;
                *slot = decode(&vb[k * size..(k + 1) * size]);
            }
        }
        Ok(out)
    }

    /// A float vector attribute of `N` components; integer types are read per `normalized`.
    fn read_vecs<const N: usize>(
        &self,
        acc: &gltf::Accessor,
        element: &str,
    ) -> Result<Vec<[f32; N]>> {
        let want = match N {
            2 => Dimensions::Vec2,
            3 => Dimensions::Vec3,
            _ => Dimensions::Vec4,
        };
        if acc.dimensions() != want {
            return Err(self.bad(
                element,
                format!("type is {:?}, expected {want:?}", acc.dimensions()),
            ));
        }
        let comp = component_reader(acc.data_type(), acc.normalized());
        let step = acc.data_type().size();
        self.read_accessor(acc, element, [0.0; N], &|b: &[u8]| {
            std::array::from_fn(|k| comp(&b[k * step..(k + 1) * step]))
        })
    }

    /// An index accessor: SCALAR of unsigned bytes, shorts or ints.
    fn read_indices(&self, acc: &gltf::Accessor, element: &str) -> Result<Vec<u32>> {
        if acc.dimensions() != Dimensions::Scalar
            || !matches!(
                acc.data_type(),
                DataType::U8 | DataType::U16 | DataType::U32
            )
        {
            return Err(self.bad(
                element,
                format!(
                    "indices must be SCALAR unsigned integers, found {:?} {:?}",
                    acc.dimensions(),
                    acc.data_type()
                ),
            ));
        }
        self.read_accessor(acc, element, 0, &read_uint)
    }
}

/// Little-endian unsigned integer of 1, 2 or 4 bytes.
fn read_uint(b: &[u8]) -> u32 {
    match *b {
        [x] => u32::from(x),
        [x, y] => u32::from(u16::from_le_bytes([x, y])),
        [x, y, z, w] => u32::from_le_bytes([x, y, z, w]),
        _ => 0,
    }
}

/// Decoder of one component to f32, with glTF's normalisation rules for integers.
fn component_reader(ty: DataType, normalized: bool) -> fn(&[u8]) -> f32 {
    fn f32_(b: &[u8]) -> f32 {
        f32::from_le_bytes([b[0], b[1], b[2], b[3]])
    }
    fn u8_(b: &[u8]) -> f32 {
        f32::from(b[0])
    }
    fn u8n(b: &[u8]) -> f32 {
        f32::from(b[0]) / 255.0
    }
    fn i8_(b: &[u8]) -> f32 {
        f32::from(b[0] as i8)
    }
    fn i8n(b: &[u8]) -> f32 {
        (f32::from(b[0] as i8) / 127.0).max(-1.0)
    }
    fn u16_(b: &[u8]) -> f32 {
        f32::from(u16::from_le_bytes([b[0], b[1]]))
    }
    fn u16n(b: &[u8]) -> f32 {
        f32::from(u16::from_le_bytes([b[0], b[1]])) / 65535.0
    }
    fn i16_(b: &[u8]) -> f32 {
        f32::from(i16::from_le_bytes([b[0], b[1]]))
    }
    fn i16n(b: &[u8]) -> f32 {
        (f32::from(i16::from_le_bytes([b[0], b[1]])) / 32767.0).max(-1.0)
    }
    fn u32_(b: &[u8]) -> f32 {
        u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f32
    }
    match (ty, normalized) {
        (DataType::F32, _) => f32_,
        (DataType::U8, false) => u8_,
        (DataType::U8, true) => u8n,
        (DataType::I8, false) => i8_,
        (DataType::I8, true) => i8n,
        (DataType::U16, false) => u16_,
        (DataType::U16, true) => u16n,
        (DataType::I16, false) => i16_,
        (DataType::I16, true) => i16n,
        (DataType::U32, _) => u32_,
    }
}

// ---------------------------------------------------------------------------------------------
// The walk
// ---------------------------------------------------------------------------------------------

/// Findings counted over the whole file and reported once each.
#[derive(Default)]
struct Counts {
    no_normals: usize,
    bad_normals: usize,
    bad_uvs: usize,
    missing_uv_sets: usize,
    non_triangles: usize,
    leftover_indices: usize,
    skinned: usize,
    morphed: usize,
    ranged_lights: usize,
}

/// Mutable state of the walk.
struct State {
    builder: SceneBuilder,
    /// glTF mesh index → one shared local mesh per triangle primitive.
    meshes: HashMap<usize, Vec<Arc<LocalMesh>>>,
    /// glTF material index (`None`: the default) → builder material index.
    materials: HashMap<Option<usize>, u32>,
    /// glTF image index → builder texture index.
    images: HashMap<usize, u32>,
    /// The images materials sample, decoded by [`decode_images`] (indexed like `images`; `None`
    /// for the others, for an unsupported format, and once moved into the builder).
    textures: Vec<Option<Texture>>,
    camera_names: HashSet<String>,
    counts: Counts,
}

impl State {
    fn report_counts(&mut self, ctx: &Ctx) {
        let c = &self.counts;
        let mut w = Vec::new();
        if c.no_normals > 0 {
            w.push(format!(
                "{} primitive(s) without NORMAL: shaded with flat geometric normals",
                c.no_normals
            ));
        }
        if c.bad_normals > 0 {
            w.push(format!(
                "{} primitive(s) with zero-length normals: shaded with flat geometric normals",
                c.bad_normals
            ));
        }
        if c.bad_uvs > 0 {
            w.push(format!(
                "{} primitive(s) with non-finite texture coordinates: dropped",
                c.bad_uvs
            ));
        }
        if c.missing_uv_sets > 0 {
            w.push(format!(
                "{} primitive(s) lack the TEXCOORD set their material's texture uses: \
                 textured with the colour at uv (0, 0)",
                c.missing_uv_sets
            ));
        }
        if c.non_triangles > 0 {
            w.push(format!(
                "{} point/line primitive(s) skipped (snell renders triangles only)",
                c.non_triangles
            ));
        }
        if c.leftover_indices > 0 {
            w.push(format!(
                "{} primitive(s) with an index count that is not a multiple of 3: \
                 trailing indices ignored",
                c.leftover_indices
            ));
        }
        if c.skinned > 0 {
            w.push(format!(
                "{} skinned node(s): skins are not supported, rendered with the node transform",
                c.skinned
            ));
        }
        if c.morphed > 0 {
            w.push(format!(
                "{} mesh(es) with morph targets: rendered as the base shape",
                c.morphed
            ));
        }
        if c.ranged_lights > 0 {
            w.push(format!(
                "{} light(s) with a range: ignored (lights fall off with the inverse square)",
                c.ranged_lights
            ));
        }
        let animations = ctx.doc.as_json().animations.len();
        if animations > 0 {
            w.push(format!(
                "{animations} animation(s) ignored: the scene is rendered in its rest pose"
            ));
        }
        for msg in w {
            self.builder.warn(msg);
        }
    }
}

/// Walks the chosen scene depth-first with f64 world transforms.
fn walk(ctx: &Ctx, st: &mut State, opts: &LoadOptions) -> Result<()> {
    let root = ctx.doc.as_json();
    let parents = parents(ctx)?;
    let (roots, at): (Vec<usize>, String) = match opts.scene_index {
        Some(s) => match root.scenes.get(s) {
            Some(scene) => (
                scene.nodes.iter().map(|n| n.value()).collect(),
                format!("scenes[{s}]"),
            ),
            None => {
                return Err(ctx.bad(
                    "scenes",
                    format!(
                        "scene {s} requested but the file has {} scene(s)",
                        root.scenes.len()
                    ),
                ))
            }
        },
        None => {
            let s = root
                .scene
                .map(|s| s.value())
                .or((!root.scenes.is_empty()).then_some(0));
            match s.and_then(|s| root.scenes.get(s).map(|sc| (s, sc))) {
                Some((s, scene)) => (
                    scene.nodes.iter().map(|n| n.value()).collect(),
                    format!("scenes[{s}]"),
                ),
                None => {
                    st.builder
                        .warn("the file has no scenes: rendering every root node");
                    (
                        (0..root.nodes.len())
                            .filter(|&i| parents[i].is_none())
                            .collect(),
                        "nodes".to_owned(),
                    )
                }
            }
        }
    };
    let mut seen = HashSet::new();
    for (k, &r) in roots.iter().enumerate() {
        if let Some(p) = parents.get(r).copied().flatten() {
            return Err(ctx.bad(
                format!("{at}.nodes[{k}]"),
                format!("node {r} is a scene root but also a child of node {p}"),
            ));
        }
        if !seen.insert(r) {
            return Err(ctx.bad(
                format!("{at}.nodes[{k}]"),
                format!("node {r} is listed twice as a scene root"),
            ));
        }
    }

    let nodes: Vec<gltf::Node> = ctx.doc.nodes().collect();
    let mut visited = vec![false; nodes.len()];
    let mut stack: Vec<(usize, DMat4)> =
        roots.iter().rev().map(|&r| (r, DMat4::IDENTITY)).collect();
    while let Some((i, parent)) = stack.pop() {
        let node = nodes
            .get(i)
            .ok_or_else(|| ctx.bad(&at, format!("node {i} does not exist")))?;
        if std::mem::replace(&mut visited[i], true) {
            return Err(ctx.bad(
                format!("nodes[{i}]"),
                "node reached twice: the node hierarchy is not a tree",
            ));
        }
        let world = parent * local_transform(ctx, node)?;
        if !world.is_finite() {
            return Err(ctx.bad(
                format!("nodes[{i}]"),
                "the world transform overflows (non-finite)",
            ));
        }
        visit(ctx, st, node, world)?;
        for child in node.children().collect::<Vec<_>>().into_iter().rev() {
            stack.push((child.index(), world));
        }
    }
    Ok(())
}

/// Parent of every node; errors on a node with two parents and on cycles.
fn parents(ctx: &Ctx) -> Result<Vec<Option<usize>>> {
    let nodes = &ctx.doc.as_json().nodes;
    let mut parent: Vec<Option<usize>> = vec![None; nodes.len()];
    for (i, node) in nodes.iter().enumerate() {
        for (k, c) in node.children.iter().flatten().enumerate() {
            let c = c.value();
            let slot = parent.get_mut(c).ok_or_else(|| {
                ctx.bad(
                    format!("nodes[{i}].children[{k}]"),
                    format!("node {c} does not exist"),
                )
            })?;
            match *slot {
                Some(p) if p == i => {
                    return Err(ctx.bad(
                        format!("nodes[{i}].children[{k}]"),
                        format!("node {c} is listed twice as a child"),
                    ))
                }
                Some(p) => {
                    return Err(ctx.bad(
                        format!("nodes[{i}].children[{k}]"),
                        format!("node {c} has two parents (nodes {p} and {i})"),
                    ))
                }
                None => *slot = Some(i),
            }
        }
    }
    // With one parent each, a cycle is a chain of parents that comes back to itself.
    let mut mark = vec![usize::MAX; nodes.len()];
    for start in 0..nodes.len() {
        let mut cur = start;
        loop {
            if mark[cur] == start {
                let label = node_label(nodes, cur);
                return Err(ctx.bad(
                    format!("nodes[{cur}]"),
                    format!("{label} is its own ancestor: the node hierarchy has a cycle"),
                ));
            }
            if mark[cur] != usize::MAX {
                break;
            }
            mark[cur] = start;
            match parent[cur] {
                Some(p) => cur = p,
                None => break,
            }
        }
    }
    Ok(parent)
}

fn node_label(nodes: &[json::Node], i: usize) -> String {
    match nodes.get(i).and_then(|n| n.name.as_deref()) {
        Some(name) => format!("node {i} '{name}'"),
        None => format!("node {i}"),
    }
}

/// The node's local transform (matrix or TRS) in f64.
fn local_transform(ctx: &Ctx, node: &gltf::Node) -> Result<DMat4> {
    let i = node.index();
    let json = &ctx.doc.as_json().nodes[i];
    let precise = ctx.precise.get(i).copied().unwrap_or_default();
    let m = if let Some(m) = json.matrix {
        let m = DMat4::from_cols_array(&precise.matrix.unwrap_or(m.map(f64::from)));
        if (m.row(3) - DVec4::W).abs().max_element() > 1e-6 {
            return Err(ctx.bad(
                format!("nodes[{i}].matrix"),
                "not an affine transform (the last row must be 0 0 0 1)",
            ));
        }
        m
    } else {
        let f32s = |v: Option<[f32; 3]>, d: f64| v.map_or([d; 3], |v| v.map(f64::from));
        let t = precise
            .translation
            .unwrap_or_else(|| f32s(json.translation, 0.0));
        let s = precise.scale.unwrap_or_else(|| f32s(json.scale, 1.0));
        let [x, y, z, w] = precise.rotation.unwrap_or_else(|| {
            json.rotation
                .map_or([0.0, 0.0, 0.0, 1.0], |q| q.0.map(f64::from))
        });
        let (t, s) = (DVec3::from(t), DVec3::from(s));
        let q = DQuat::from_xyzw(x, y, z, w);
        let len = q.length();
        if !(len.is_finite() && len > 1e-9) {
            return Err(ctx.bad(
                format!("nodes[{i}].rotation"),
                "the rotation quaternion is zero or not finite",
            ));
        }
        DMat4::from_scale_rotation_translation(s, q / len, t)
    };
    if !m.is_finite() {
        return Err(ctx.bad(format!("nodes[{i}]"), "the transform has non-finite values"));
    }
    Ok(m)
}

/// Adds what one node carries: mesh instances, a camera, a light.
fn visit(ctx: &Ctx, st: &mut State, node: &gltf::Node, world: DMat4) -> Result<()> {
    let i = node.index();
    let node_name = node
        .name()
        .map(str::to_owned)
        .unwrap_or_else(|| format!("node {i}"));
    if let Some(mesh) = node.mesh() {
        if node.skin().is_some() {
            st.counts.skinned += 1;
        }
        let prims = match st.meshes.get(&mesh.index()) {
            Some(p) => p.clone(),
            None => {
                let p = build_mesh(ctx, st, &mesh)?;
                st.meshes.insert(mesh.index(), p.clone());
                p
            }
        };
        let hint = if sphere_tagged(node.extras()) {
            SphereHint::Tagged
        } else {
            SphereHint::Detect
        };
        let many = prims.len() > 1;
        for (k, lm) in prims.into_iter().enumerate() {
            let name = if many {
                format!("{node_name}/{k}")
            } else {
                node_name.clone()
            };
            st.builder.add_mesh(lm, world, name, hint);
        }
    }
    if let Some(cam) = node.camera() {
        add_camera(ctx, st, cam.index(), node, world)?;
    }
    let light = ctx.doc.as_json().nodes[i]
        .extensions
        .as_ref()
        .and_then(|e| e.khr_lights_punctual.as_ref())
        .map(|l| l.light.value());
    if let Some(l) = light {
        add_light(ctx, st, l, world)?;
    }
    Ok(())
}

/// `extras.sphere` truthy: `true`, a non-zero number, or a string such as "1" / "true".
fn sphere_tagged(extras: &json::Extras) -> bool {
    let Some(raw) = extras else { return false };
    let Ok(serde_json::Value::Object(map)) = serde_json::from_str(raw.get()) else {
        return false;
    };
    match map.get("sphere") {
        Some(serde_json::Value::Bool(b)) => *b,
        Some(serde_json::Value::Number(n)) => n.as_f64().is_some_and(|x| x != 0.0),
        Some(serde_json::Value::String(s)) => {
            matches!(s.trim().to_ascii_lowercase().as_str(), "1" | "true" | "yes")
        }
        _ => false,
    }
}

fn add_camera(ctx: &Ctx, st: &mut State, ci: usize, node: &gltf::Node, world: DMat4) -> Result<()> {
    let cam = &ctx.doc.as_json().cameras[ci];
    let name = cam
        .name
        .clone()
        .or_else(|| node.name().map(str::to_owned))
        .unwrap_or_else(|| format!("camera {ci}"));
    let at = format!("cameras[{ci}]");
    match cam.type_ {
        Checked::Valid(json::camera::Type::Perspective) => {}
        Checked::Valid(json::camera::Type::Orthographic) => {
            st.builder.warn(format!(
                "camera '{name}' ({at}) is orthographic: not supported, skipped"
            ));
            return Ok(());
        }
        Checked::Invalid => return Err(ctx.bad(format!("{at}.type"), "invalid camera type")),
    }
    let p = cam
        .perspective
        .as_ref()
        .ok_or_else(|| ctx.bad(format!("{at}.perspective"), "required property missing"))?;
    if !(p.yfov > 0.0 && p.yfov < std::f32::consts::PI) {
        return Err(ctx.bad(
            format!("{at}.perspective.yfov"),
            format!("yfov {} must lie strictly between 0 and π radians", p.yfov),
        ));
    }
    let aspect = match p.aspect_ratio {
        Some(a) if a.is_finite() && a > 0.0 => Some(a),
        Some(a) => {
            st.builder.warn(format!(
                "camera '{name}': aspectRatio {a} is not positive: ignored"
            ));
            None
        }
        None => None,
    };
    // The same camera object on two nodes would give two cameras of one name.
    let name = if st.camera_names.contains(&name) {
        format!("{name} (node {})", node.index())
    } else {
        name
    };
    st.camera_names.insert(name.clone());
    st.builder.add_camera(name, world, p.yfov, aspect);
    Ok(())
}

fn add_light(ctx: &Ctx, st: &mut State, li: usize, world: DMat4) -> Result<()> {
    use json::extensions::scene::khr_lights_punctual::Type;
    let at = format!("extensions.KHR_lights_punctual.lights[{li}]");
    let light = ctx
        .doc
        .as_json()
        .extensions
        .as_ref()
        .and_then(|e| e.khr_lights_punctual.as_ref())
        .and_then(|l| l.lights.get(li))
        .ok_or_else(|| ctx.bad(&at, "light does not exist"))?;
    if !(light.intensity.is_finite() && light.intensity >= 0.0) {
        return Err(ctx.bad(
            format!("{at}.intensity"),
            format!(
                "intensity {} must be finite and non-negative",
                light.intensity
            ),
        ));
    }
    let color = Vec3::from(light.color);
    if !(color.is_finite() && color.min_element() >= 0.0) {
        return Err(ctx.bad(
            format!("{at}.color"),
            "colour components must be finite and non-negative",
        ));
    }
    if light.range.is_some() {
        st.counts.ranged_lights += 1;
    }
    let scale = match st.builder.options().light_units {
        LightUnits::Photometric => 1.0 / LUMENS_PER_WATT,
        LightUnits::Radiometric => 1.0,
    };
    let power = color * light.intensity * scale;
    let light_name = light.name.clone().unwrap_or_else(|| format!("light {li}"));
    let out = match light.type_ {
        Checked::Valid(Type::Point) => Light::Point {
            position: Vec3::ZERO,
            intensity: power,
        },
        Checked::Valid(Type::Directional) => Light::Directional {
            direction: Vec3::NEG_Z,
            irradiance: power,
        },
        Checked::Valid(Type::Spot) => {
            let spot = light.spot.clone().unwrap_or_default();
            let (mut inner, mut outer) = (spot.inner_cone_angle, spot.outer_cone_angle);
            if !(inner.is_finite() && outer.is_finite()) {
                return Err(ctx.bad(format!("{at}.spot"), "cone angles must be finite"));
            }
            let half_pi = std::f32::consts::FRAC_PI_2;
            if !(outer > 0.0 && outer <= half_pi && inner >= 0.0 && inner < outer) {
                let (i0, o0) = (inner, outer);
                outer = outer.clamp(1e-4, half_pi);
                inner = inner.clamp(0.0, outer);
                st.builder.warn(format!(
                    "light '{light_name}': cone angles inner {i0} / outer {o0} outside \
                     0 ≤ inner < outer ≤ π/2: clamped to {inner} / {outer}"
                ));
            }
            Light::Spot {
                position: Vec3::ZERO,
                direction: Vec3::NEG_Z,
                intensity: power,
                inner,
                outer,
            }
        }
        Checked::Invalid => return Err(ctx.bad(format!("{at}.type"), "invalid light type")),
    };
    st.builder.add_light(out, world);
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Meshes
// ---------------------------------------------------------------------------------------------

/// One shared [`LocalMesh`] per triangle primitive of a glTF mesh.
fn build_mesh(ctx: &Ctx, st: &mut State, mesh: &gltf::Mesh) -> Result<Vec<Arc<LocalMesh>>> {
    let m = mesh.index();
    let mesh_name = mesh
        .name()
        .map(str::to_owned)
        .unwrap_or_else(|| format!("mesh {m}"));
    let many = mesh.primitives().len() > 1;
    let mut out = Vec::new();
    let mut morphed = false;
    for prim in mesh.primitives() {
        let p = prim.index();
        let at = format!("meshes[{m}].primitives[{p}]");
        let mode = prim.mode();
        if matches!(
            mode,
            Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip
        ) {
            st.counts.non_triangles += 1;
            continue;
        }
        morphed |= prim.morph_targets().len() > 0;

        let pos_acc = prim
            .get(&Semantic::Positions)
            .ok_or_else(|| ctx.bad(&at, "the primitive has no POSITION attribute"))?;
        let el = format!(
            "{at}.attributes[\"POSITION\"] (accessor {})",
            pos_acc.index()
        );
        let positions: Vec<Vec3> = ctx
            .read_vecs::<3>(&pos_acc, &el)?
            .into_iter()
            .map(Vec3::from)
            .collect();
        if let Some(k) = positions.iter().position(|p| !p.is_finite()) {
            return Err(ctx.bad(el, format!("position {k} is not finite (NaN or Inf)")));
        }
        let n = positions.len();
        if u32::try_from(n).is_err() {
            return Err(ctx.bad(el, format!("{n} vertices: more than snell indexes")));
        }

        let mut normals: Vec<Vec3> = Vec::new();
        match prim.get(&Semantic::Normals) {
            Some(acc) => {
                let el = format!("{at}.attributes[\"NORMAL\"] (accessor {})", acc.index());
                normals = ctx
                    .read_vecs::<3>(&acc, &el)?
                    .into_iter()
                    .map(Vec3::from)
                    .collect();
                if normals.len() != n {
                    return Err(ctx.bad(el, format!("{} normals for {n} positions", normals.len())));
                }
                if let Some(k) = normals.iter().position(|v| !v.is_finite()) {
                    return Err(ctx.bad(el, format!("normal {k} is not finite (NaN or Inf)")));
                }
                // A zero normal would interpolate to NaN shading: fall back to flat normals.
                if normals.iter().any(|v| v.length_squared() < 1e-12) {
                    st.counts.bad_normals += 1;
                    normals.clear();
                }
            }
            None => st.counts.no_normals += 1,
        }

        let mut uvs: Vec<Vec2> = Vec::new();
        let set = uv_set(&prim.material());
        let uv_acc = prim.get(&Semantic::TexCoords(set));
        if uv_acc.is_none() && set > 0 {
            st.counts.missing_uv_sets += 1;
        }
        if let Some(acc) = uv_acc {
            let el = format!(
                "{at}.attributes[\"TEXCOORD_{set}\"] (accessor {})",
                acc.index()
            );
            uvs = ctx
                .read_vecs::<2>(&acc, &el)?
                .into_iter()
                .map(Vec2::from)
                .collect();
            if uvs.len() != n {
                return Err(ctx.bad(el, format!("{} UVs for {n} positions", uvs.len())));
            }
            if uvs.iter().any(|v| !v.is_finite()) {
                st.counts.bad_uvs += 1;
                uvs.clear();
            }
        }

        let raw: Vec<u32> = match prim.indices() {
            Some(acc) => {
                let el = format!("{at}.indices (accessor {})", acc.index());
                let idx = ctx.read_indices(&acc, &el)?;
                if let Some((k, v)) = idx.iter().enumerate().find(|(_, &v)| v as usize >= n) {
                    return Err(ctx.bad(
                        el,
                        format!(
                            "mesh '{mesh_name}' primitive {p}: index {v} (entry {k}) is out of \
                             range, POSITION has {n} vertices"
                        ),
                    ));
                }
                idx
            }
            None => (0..n as u32).collect(),
        };
        let (triangles, leftover) = assemble(mode, &raw);
        if leftover {
            st.counts.leftover_indices += 1;
        }

        let material = material_index(ctx, st, prim.material().index())?;
        out.push(Arc::new(LocalMesh {
            name: if many {
                format!("{mesh_name}/{p}")
            } else {
                mesh_name.clone()
            },
            positions,
            normals,
            uvs,
            indices: triangles,
            material,
        }));
    }
    if morphed {
        st.counts.morphed += 1;
    }
    Ok(out)
}

/// Triangles of a triangle-list, strip or fan; also whether a list had trailing indices.
fn assemble(mode: Mode, idx: &[u32]) -> (Vec<[u32; 3]>, bool) {
    match mode {
        Mode::TriangleStrip => {
            let tris = (0..idx.len().saturating_sub(2))
                .map(|i| {
                    // glTF: odd triangles swap the last two to keep the winding.
                    if i % 2 == 0 {
                        [idx[i], idx[i + 1], idx[i + 2]]
                    } else {
                        [idx[i], idx[i + 2], idx[i + 1]]
                    }
                })
                // Repeated indices are the strip's own restart trick, not bad geometry.
                .filter(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
                .collect();
            (tris, false)
        }
        Mode::TriangleFan => {
            let tris = (1..idx.len().saturating_sub(1))
                .map(|i| [idx[i], idx[i + 1], idx[0]])
                .collect();
            (tris, false)
        }
        _ => {
            let chunks = idx.chunks_exact(3);
            let leftover = !chunks.remainder().is_empty();
            (chunks.map(|t| [t[0], t[1], t[2]]).collect(), leftover)
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Materials
// ---------------------------------------------------------------------------------------------

/// The builder index of a glTF material, converting it on first use.
fn material_index(ctx: &Ctx, st: &mut State, index: Option<usize>) -> Result<u32> {
    if let Some(&m) = st.materials.get(&index) {
        return Ok(m);
    }
    let mat = match index {
        None => Material::default_grey(),
        Some(i) => {
            let gm = ctx
                .doc
                .materials()
                .nth(i)
                .ok_or_else(|| ctx.bad(format!("materials[{i}]"), "material does not exist"))?;
            let (mut mat, warnings) = convert_material(ctx, &gm)?;
            for w in warnings {
                st.builder.warn(w);
            }
            bind_textures(ctx, st, &gm, &mut mat)?;
            mat
        }
    };
    let m = st.builder.add_material(mat);
    st.materials.insert(index, m);
    Ok(m)
}

/// Maps a glTF PBR material onto [`Bsdf`] plus emission; returns warnings to record.
fn convert_material(ctx: &Ctx, gm: &gltf::Material) -> Result<(Material, Vec<String>)> {
    let i = gm.index().unwrap_or(0);
    let at = format!("materials[{i}]");
    let name = gm
        .name()
        .map(str::to_owned)
        .unwrap_or_else(|| format!("material {i}"));
    let pbr = gm.pbr_metallic_roughness();
    let finite = |path: &str, v: &[f32]| -> Result<()> {
        if v.iter().all(|x| x.is_finite()) {
            Ok(())
        } else {
            Err(ctx.bad(format!("{at}.{path}"), "value is not finite"))
        }
    };
    let bc = pbr.base_color_factor();
    finite("pbrMetallicRoughness.baseColorFactor", &bc)?;
    let metallic = pbr.metallic_factor();
    finite("pbrMetallicRoughness.metallicFactor", &[metallic])?;
    let roughness = pbr.roughness_factor();
    finite("pbrMetallicRoughness.roughnessFactor", &[roughness])?;
    let transmission = gm.transmission().map_or(0.0, |t| t.transmission_factor());
    finite(
        "extensions.KHR_materials_transmission.transmissionFactor",
        &[transmission],
    )?;
    let ior = gm.ior().unwrap_or(1.5);
    finite("extensions.KHR_materials_ior.ior", &[ior])?;
    let emissive = gm.emissive_factor();
    finite("emissiveFactor", &emissive)?;
    let strength = gm.emissive_strength().unwrap_or(1.0);
    finite(
        "extensions.KHR_materials_emissive_strength.emissiveStrength",
        &[strength],
    )?;
    if strength < 0.0 || emissive.iter().any(|&e| e < 0.0) {
        return Err(ctx.bad(
            format!("{at}.emissiveFactor"),
            "emission must not be negative",
        ));
    }

    let mut notes = Vec::new();
    let raw = Vec3::new(bc[0], bc[1], bc[2]);
    let color = raw.clamp(Vec3::ZERO, Vec3::ONE);
    if color != raw {
        notes.push(format!(
            "baseColorFactor {:?} clamped to [0, 1]",
            [bc[0], bc[1], bc[2]]
        ));
    }
    let specular = gm.specular();
    let mut coat = 0.0;
    let bsdf = if transmission >= 0.5 {
        if transmission < 1.0 {
            notes.push(format!(
                "transmission {transmission:.2} rendered as fully transmissive glass"
            ));
        }
        if metallic > 0.0 {
            notes.push(format!(
                "metallic {metallic:.2} ignored: transmission {transmission:.2} makes it glass"
            ));
        }
        if roughness > 0.0 {
            notes.push(format!("roughness {roughness:.2} rendered as smooth glass"));
        }
        let ior = if ior < 1.0 {
            notes.push(format!("ior {ior:.3} below 1: rendered with ior 1"));
            1.0
        } else {
            ior
        };
        if let Some(s) = &specular {
            if s.specular_factor() != 1.0 || s.specular_color_factor() != [1.0; 3] {
                notes.push(format!(
                    "KHR_materials_specular (factor {:.2}) ignored: exact dielectric Fresnel",
                    s.specular_factor()
                ));
            }
        }
        if let Some(v) = gm.volume() {
            let d = v.attenuation_distance();
            if d.is_finite() && v.attenuation_color() != [1.0; 3] {
                notes.push(format!(
                    "volume attenuation (colour {:?}, distance {d}) not rendered",
                    v.attenuation_color()
                ));
            }
        }
        Bsdf::Dielectric { ior, tint: color }
    } else if metallic >= 0.5 {
        if metallic < 1.0 {
            notes.push(format!("metallic {metallic:.2} rendered as a full mirror"));
        }
        if roughness > 0.0 {
            notes.push(format!(
                "roughness {roughness:.2} rendered as a smooth mirror"
            ));
        }
        if transmission > 0.0 {
            notes.push(format!(
                "transmission {transmission:.2} below 0.5: rendered opaque"
            ));
        }
        Bsdf::Mirror { color }
    } else {
        if metallic > 0.0 {
            notes.push(format!(
                "metallic {metallic:.2} below 0.5: rendered diffuse"
            ));
        }
        if transmission > 0.0 {
            notes.push(format!(
                "transmission {transmission:.2} below 0.5: rendered opaque"
            ));
        }
        let factor = specular.as_ref().map_or(1.0, |s| s.specular_factor());
        // With a base colour texture the layer's reflectance is added after it multiplies.
        let albedo = if factor <= 0.0 {
            notes.push("specularFactor 0: pure diffuse, as rendered".to_owned());
            color
        } else {
            let f0 = (((ior - 1.0) / (ior + 1.0)).powi(2) * factor).clamp(0.0, 1.0);
            let e = super::coat_albedo(f0, roughness);
            notes.push(format!(
                "dielectric specular layer (F0 {f0:.3}, roughness {roughness:.2}) folded into \
                 the albedo as its mean reflectance {e:.3}: albedo E + (1 − E)·base"
            ));
            if pbr.base_color_texture().is_some() {
                coat = e;
                (1.0 - e) * color
            } else {
                Vec3::splat(e) + (1.0 - e) * color
            }
        };
        Bsdf::Diffuse { albedo }
    };

    let mut warnings = Vec::new();
    let alpha = match gm.alpha_mode() {
        gltf::material::AlphaMode::Opaque => None,
        gltf::material::AlphaMode::Mask => Some("MASK"),
        gltf::material::AlphaMode::Blend => Some("BLEND"),
    };
    if let Some(mode) = alpha {
        let note = format!(
            "alphaMode {mode} not supported: rendered opaque (alpha {:.2})",
            bc[3]
        );
        warnings.push(format!("material '{name}': {note}"));
        notes.push(note);
    }
    let mut textures = Vec::new();
    if pbr.metallic_roughness_texture().is_some() {
        textures.push("metallicRoughnessTexture not supported: using the factors");
    }
    if gm.normal_texture().is_some() {
        textures.push("normalTexture not supported: ignored");
    }
    if gm.occlusion_texture().is_some() {
        textures.push("occlusionTexture ignored (occlusion comes from light transport)");
    }
    if gm
        .transmission()
        .is_some_and(|t| t.transmission_texture().is_some())
    {
        textures.push("transmissionTexture not supported: using transmissionFactor");
    }
    if specular
        .as_ref()
        .is_some_and(|s| s.specular_texture().is_some() || s.specular_color_texture().is_some())
    {
        textures.push("specular textures not supported: ignored");
    }
    if gm.volume().is_some_and(|v| v.thickness_texture().is_some()) {
        textures.push("thicknessTexture not supported: ignored");
    }
    for t in textures {
        warnings.push(format!("material '{name}': {t}"));
        notes.push(t.to_owned());
    }

    Ok((
        Material {
            name,
            bsdf,
            emission: Vec3::from(emissive) * strength,
            double_sided: gm.double_sided(),
            notes,
            textures: MaterialTextures {
                coat,
                ..Default::default()
            },
        },
        warnings,
    ))
}

// ---------------------------------------------------------------------------------------------
// Textures
// ---------------------------------------------------------------------------------------------

/// The texture-coordinate set a material's textures read (`KHR_texture_transform` may override
/// `texCoord`). A mesh carries one set, so the base-colour texture's wins; the emissive
/// texture's is used when there is no base-colour texture.
fn uv_set(m: &gltf::Material) -> u32 {
    let set = |info: &gltf::texture::Info| {
        info.texture_transform()
            .and_then(|t| t.tex_coord())
            .unwrap_or_else(|| info.tex_coord())
    };
    m.pbr_metallic_roughness()
        .base_color_texture()
        .map(|i| set(&i))
        .or_else(|| m.emissive_texture().map(|i| set(&i)))
        .unwrap_or(0)
}

/// Decodes and binds the base-colour and emissive textures of `gm` onto `mat`.
fn bind_textures(ctx: &Ctx, st: &mut State, gm: &gltf::Material, mat: &mut Material) -> Result<()> {
    let i = gm.index().unwrap_or(0);
    let base_set = uv_set(gm);
    let slots = [
        (
            gm.pbr_metallic_roughness().base_color_texture(),
            format!("materials[{i}].pbrMetallicRoughness.baseColorTexture"),
        ),
        (
            gm.emissive_texture(),
            format!("materials[{i}].emissiveTexture"),
        ),
    ];
    for (k, (info, at)) in slots.into_iter().enumerate() {
        let Some(info) = info else { continue };
        let Some(r) = texture_ref(ctx, st, &info, &at)? else {
            continue;
        };
        let set = info
            .texture_transform()
            .and_then(|t| t.tex_coord())
            .unwrap_or_else(|| info.tex_coord());
        if set != base_set {
            st.builder.warn(format!(
                "material '{}': {at} reads TEXCOORD_{set} but the mesh carries TEXCOORD_{base_set} \
                 (the base colour's): sampled with TEXCOORD_{base_set}",
                mat.name
            ));
        }
        if k == 0 {
            mat.textures.base_color = Some(r);
        } else {
            mat.textures.emission = Some(r);
        }
    }
    Ok(())
}

/// A texture reference: the image [`decode_images`] decoded (moved into the builder on first
/// use), the sampler's wrap modes and filter, and the texture transform. `None` when the image
/// is in a format snell does not read (already reported): the material keeps its factor.
fn texture_ref(
    ctx: &Ctx,
    st: &mut State,
    info: &gltf::texture::Info,
    at: &str,
) -> Result<Option<TextureRef>> {
    let tex = info.texture();
    let i = tex.source().index();
    let texture = match st.images.get(&i) {
        Some(&k) => k,
        None => {
            let Some(decoded) = st.textures.get_mut(i).and_then(Option::take) else {
                return Ok(None);
            };
            let k = st.builder.add_texture(decoded);
            st.images.insert(i, k);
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
    let mut r = TextureRef {
        wrap: [wrap(sampler.wrap_s()), wrap(sampler.wrap_t())],
        filter,
        ..TextureRef::new(texture)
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_round_trips_known_vectors() {
        assert_eq!(base64_decode("").unwrap(), b"");
        assert_eq!(base64_decode("Zg==").unwrap(), b"f");
        assert_eq!(base64_decode("Zm8=").unwrap(), b"fo");
        assert_eq!(base64_decode("Zm9v").unwrap(), b"foo");
        assert_eq!(base64_decode("Zm9vYmFy").unwrap(), b"foobar");
        assert_eq!(base64_decode("Zm9vYg").unwrap(), b"foob");
        assert!(base64_decode("Zm9vY").is_err());
        assert!(base64_decode("Zm*v").is_err());
        assert!(base64_decode("Zg==Zg").is_err());
    }

    #[test]
    fn percent_decoding_and_schemes() {
        assert_eq!(percent_decode("a%20b.bin"), b"a b.bin");
        assert_eq!(percent_decode("100%"), b"100%");
        assert_eq!(percent_decode("%zz"), b"%zz");
        assert_eq!(uri_scheme("http://x/y.bin"), Some("http"));
        assert_eq!(uri_scheme("C:\\x.bin"), None);
        assert_eq!(uri_scheme("dir/x.bin"), None);
    }

    #[test]
    fn strips_and_fans_keep_winding() {
        let (t, _) = assemble(Mode::TriangleStrip, &[0, 1, 2, 3]);
        assert_eq!(t, vec![[0, 1, 2], [1, 3, 2]]);
        let (t, _) = assemble(Mode::TriangleFan, &[0, 1, 2, 3]);
        assert_eq!(t, vec![[1, 2, 0], [2, 3, 0]]);
        let (t, left) = assemble(Mode::Triangles, &[0, 1, 2, 3]);
        assert_eq!(t, vec![[0, 1, 2]]);
        assert!(left);
    }

    #[test]
    fn glb_with_short_header_or_bad_chunk_is_an_error() {
        assert!(split_glb("x.glb", b"glTF\x02\0\0\0").is_err());
        let mut glb = b"glTF".to_vec();
        glb.extend(2u32.to_le_bytes());
        glb.extend(40u32.to_le_bytes());
        glb.extend(100u32.to_le_bytes()); // JSON chunk claims 100 bytes
        glb.extend(GLB_JSON.to_le_bytes());
        glb.extend([b' '; 20]);
        let e = split_glb("x.glb", &glb).unwrap_err().to_string();
        assert!(e.contains("GLB chunk 0"), "{e}");
    }
}
