//! Buffers and the URIs they and images name: the GLB binary chunk, external files (through
//! the caller's reader) and `data:` URIs (base64 or percent-encoded).

use std::borrow::Cow;

use super::UriReader;
use crate::{Error, Result};

pub(super) fn load_buffers<'b>(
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

pub(super) fn read_uri(name: &str, element: &str, uri: &str, read: &UriReader) -> Result<Vec<u8>> {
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

/// Standard (and URL-safe) base64, padding optional, ASCII whitespace skipped: writers in the
/// wild drop the padding, wrap long lines and use either alphabet.
fn base64_decode(s: &str) -> std::result::Result<Vec<u8>, String> {
    use base64::engine::{DecodePaddingMode, GeneralPurpose, GeneralPurposeConfig};
    use base64::Engine as _;
    const TOLERANT: GeneralPurpose = GeneralPurpose::new(
        &base64::alphabet::STANDARD,
        GeneralPurposeConfig::new()
            .with_decode_padding_mode(DecodePaddingMode::Indifferent)
            .with_decode_allow_trailing_bits(true),
    );
    let symbols: Vec<u8> = s
        .bytes()
        .filter(|c| !c.is_ascii_whitespace())
        .map(|c| match c {
            b'-' => b'+',
            b'_' => b'/',
            c => c,
        })
        .collect();
    TOLERANT.decode(&symbols).map_err(|e| {
        use base64::DecodeError as D;
        // The decoder counts symbols; the message counts characters of the URI as written.
        let at = |k: usize| {
            s.char_indices()
                .filter(|(_, c)| !c.is_ascii_whitespace())
                .nth(k)
                .map_or(s.len(), |(i, _)| i)
        };
        match e {
            D::InvalidByte(k, b'=') => {
                format!("base64 data continues after '=' at offset {}", at(k))
            }
            D::InvalidByte(k, _) | D::InvalidLastSymbol { offset: k, .. } => {
                let c = s[at(k)..].chars().next().unwrap_or('?');
                format!("invalid base64 character {c:?} at offset {}", at(k))
            }
            D::InvalidLength(_) | D::InvalidPadding => {
                "truncated base64 data (one character too many or too few)".to_owned()
            }
        }
    })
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
        assert_eq!(base64_decode("Zm9v\r\n YmFy").unwrap(), b"foobar");
        assert_eq!(base64_decode("-_8").unwrap(), [0xfb, 0xff]);
        assert_eq!(base64_decode("+/8=").unwrap(), [0xfb, 0xff]);
        let e = base64_decode("Zm\n*v").unwrap_err();
        assert!(e.contains("'*' at offset 3"), "{e}");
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
}
