//! The outer layers of a glTF asset: the GLB container, the JSON, `asset.version`, the
//! `extensionsRequired` policy and the `gltf` crate's schema validation, each failure reported
//! as one located line.

use gltf::json;
use gltf::json::validation::{Checked, Validate};
use gltf::mesh::Semantic;

use super::SUPPORTED_EXTENSIONS;
use crate::scene::SceneBuilder;
use crate::{Error, Result};

const GLB_JSON: u32 = 0x4E4F_534A;
const GLB_BIN: u32 = 0x004E_4942;

/// Splits off the GLB container if there is one and parses the JSON.
/// The parsed JSON, the GLB binary chunk if any, and the JSON text.
type Container<'b> = (json::Root, Option<&'b [u8]>, &'b [u8]);

pub(super) fn parse_container<'b>(name: &str, bytes: &'b [u8]) -> Result<Container<'b>> {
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

pub(super) fn check_version(name: &str, root: &json::Root) -> Result<()> {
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
pub(super) fn check_extensions(
    name: &str,
    root: &mut json::Root,
    builder: &mut SceneBuilder,
) -> Result<()> {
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
pub(super) fn precheck(name: &str, root: &json::Root) -> Result<()> {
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
pub(super) fn validate(name: &str, root: &json::Root, builder: &mut SceneBuilder) -> Result<()> {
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

#[cfg(test)]
mod tests {
    use super::*;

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
