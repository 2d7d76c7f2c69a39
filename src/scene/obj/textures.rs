//! `map_Kd` onto a [`TextureRef`]: the statement's options and the decoded image.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use glam::Vec2;

use crate::scene::texture::{load_texture, ImageCheck, Wrap};
use crate::scene::{SceneBuilder, Texture, TextureRef};
use crate::{Error, Result};

/// Binds a `map_Kd` statement: options `-o` (offset) and `-s` (scale) become the texture
/// transform, `-clamp on` clamps; other options are skipped with a warning. The file is found
/// relative to the OBJ's folder (where Blender writes it); its texture is the one decoded when
/// the library was checked (`decoded`, by path), and is added to the builder once per path.
pub(super) fn diffuse_texture(
    obj: &Path,
    dir: &Path,
    material: &str,
    spec: &str,
    images: &mut HashMap<PathBuf, u32>,
    decoded: &mut HashMap<PathBuf, Option<Texture>>,
    builder: &mut SceneBuilder,
) -> Result<Option<TextureRef>> {
    let element = format!("material '{material}' map_Kd");
    let bad = |msg: String| Error::bad(obj, &element, msg);
    let words: Vec<&str> = spec.split_whitespace().collect();
    let (mut offset, mut scale, mut clamp) = (Vec2::ZERO, Vec2::ONE, false);
    let mut i = 0;
    let number = |w: Option<&&str>, opt: &str| -> Result<f32> {
        w.and_then(|w| w.parse::<f32>().ok())
            .filter(|v| v.is_finite())
            .ok_or_else(|| bad(format!("option {opt} needs finite numbers")))
    };
    while i < words.len() && words[i].starts_with('-') && words.len() - i > 1 {
        let opt = words[i];
        // How many numbers follow each option (at most; -o/-s take 1 to 3).
        let takes = |k: usize| -> usize {
            words[i + 1..]
                .iter()
                .take(k)
                .take_while(|w| w.parse::<f32>().is_ok())
                .count()
        };
        match opt {
            "-o" | "-s" => {
                let n = takes(3).max(1);
                let u = number(words.get(i + 1), opt)?;
                let v = if n >= 2 {
                    number(words.get(i + 2), opt)?
                } else {
                    u
                };
                if opt == "-o" {
                    offset = Vec2::new(u, v);
                } else {
                    scale = Vec2::new(u, v);
                }
                i += 1 + n;
            }
            "-clamp" => {
                clamp = words
                    .get(i + 1)
                    .is_some_and(|w| w.eq_ignore_ascii_case("on"));
                i += 2;
            }
            "-blendu" | "-blendv" | "-cc" | "-imfchan" | "-type" | "-texres" => {
                builder.warn(format!(
                    "{}: {element}: option {opt} ignored",
                    obj.display()
                ));
                i += 2;
            }
            "-mm" => {
                builder.warn(format!("{}: {element}: option -mm ignored", obj.display()));
                i += 3;
            }
            "-bm" | "-t" => {
                builder.warn(format!(
                    "{}: {element}: option {opt} ignored",
                    obj.display()
                ));
                i += 1 + takes(3).max(1);
            }
            _ => break,
        }
    }
    let file = words.get(i..).map(|w| w.join(" ")).unwrap_or_default();
    if file.is_empty() {
        return Err(bad(format!("'{spec}' names no image file")));
    }
    let full = dir.join(file.replace('\\', "/"));
    let texture = match images.get(&full) {
        Some(&k) => k,
        None => {
            let t = match decoded.remove(&full) {
                Some(Some(t)) => t,
                // A format snell does not decode was reported when the library was read.
                Some(None) => return Ok(None),
                // The check resolved the name differently: relative to a library in another
                // folder, or (a name with spaces) its last word only. Read this path now.
                None => {
                    let bytes = std::fs::read(&full)
                        .map_err(|e| bad(format!("cannot read '{}': {e}", full.display())))?;
                    match load_texture(&file, &file, None, &bytes) {
                        Ok(ImageCheck::Readable(t)) => t,
                        Ok(ImageCheck::Unsupported(f)) => {
                            builder.warn(format!(
                                "{}: {element}: {f} images are not supported: ignored",
                                obj.display()
                            ));
                            return Ok(None);
                        }
                        Err(e) => return Err(bad(format!("'{}': {e}", full.display()))),
                    }
                }
            };
            let k = builder.add_texture(t);
            images.insert(full, k);
            k
        }
    };
    // -o and -s act on OBJ's coordinates, whose v runs up; the scene's runs down (v ↦ 1 − v).
    let offset = Vec2::new(offset.x, 1.0 - scale.y - offset.y);
    let mut r = TextureRef::new(texture).with_transform(offset, 0.0, scale);
    if clamp {
        r.wrap = [Wrap::ClampToEdge; 2];
    }
    Ok(Some(r))
}
