//! MTL texture statements onto [`MaterialTextures`] slots: each statement's options, its image
//! (decoded once, when the library was checked) read as colour or as data, and the channel a
//! scalar map reads.

use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};

use glam::{Vec2, Vec3};

use super::parse::{map_class, MtlTexture};
use crate::scene::texture::{load_texture, ImageCheck, Wrap};
use crate::scene::{
    Channel, ChannelRef, MaterialTextures, NormalMap, SceneBuilder, Texture, TextureRef,
};
use crate::{Error, Result};

/// The slot a map statement binds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Slot {
    /// `map_Kd`: colour, sRGB.
    BaseColor,
    /// `map_Pr`: data.
    Roughness,
    /// `map_Pm`: data.
    Metallic,
    /// `map_d`: data.
    Alpha,
    /// `norm`, or `map_Bump`/`bump` as Blender writes them: a tangent-space normal map, data.
    Normal,
}

/// A map statement of a material as `materials::map_material` found it in tobj's material:
/// the slot, the keyword that names it in messages, and the statement's text after it.
pub(super) struct Request {
    pub(super) slot: Slot,
    pub(super) key: &'static str,
    pub(super) spec: String,
}

/// Where each material's map statements were written: (material, `map_class` of the keyword)
/// → (library, line, keyword as written). The last statement of a class wins, as in tobj.
pub(super) struct Statements(HashMap<(String, String), (PathBuf, usize, String)>);

impl Statements {
    pub(super) fn new(all: Vec<(PathBuf, MtlTexture)>) -> Self {
        let mut map = HashMap::new();
        for (file, t) in all {
            map.insert((t.material, map_class(&t.key)), (file, t.line, t.key));
        }
        Statements(map)
    }

    fn find(&self, material: &str, key: &str) -> Option<&(PathBuf, usize, String)> {
        self.0.get(&(material.to_owned(), map_class(key)))
    }
}

/// How an image is read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Use {
    /// sRGB-encoded colour (`map_Kd`).
    Colour,
    /// The stored values (`Texture::into_data`).
    Data,
    /// The stored values' luminance in every channel: a colour image read as one number.
    Luminance,
}

/// One parsed map statement of a material.
pub(super) struct Map {
    pub(super) slot: Slot,
    /// The file messages name: the library when the statement's line is known, else the OBJ.
    file: PathBuf,
    /// `line N: material 'm' map_Pr` (or without the line), for messages.
    element: String,
    /// `map_Pr 'rough.png'`, for notes.
    pub(super) what: String,
    /// The image as written, and where it is read.
    name: String,
    full: PathBuf,
    offset: Vec2,
    scale: Vec2,
    clamp: bool,
    /// `-bm` (a normal map's strength), 1 without.
    pub(super) strength: f32,
    /// `-imfchan`: the channel a scalar map reads.
    imfchan: Option<char>,
    /// Set by [`Images::resolve`].
    usage: Use,
    pub(super) channel: Channel,
    /// Whether every texel of the image is grey (r = g = b).
    pub(super) grey: bool,
}

impl Map {
    /// The statement's error: `file: line N: material 'm' key: msg`.
    pub(super) fn error(&self, msg: impl Into<String>) -> Error {
        Error::bad(&self.file, &self.element, msg)
    }

    /// A warning about the statement, located as its errors are.
    pub(super) fn warning(&self, msg: impl std::fmt::Display) -> String {
        format!("{}: {}: {msg}", self.file.display(), self.element)
    }
}

/// Parses a map statement: options `-o` (offset) and `-s` (scale) become the texture
/// transform, `-clamp on` clamps, `-bm` is a normal map's strength and `-imfchan` the channel
/// a scalar map reads; other options are skipped with a warning. The file is found relative
/// to the OBJ's folder (where Blender writes it, next to the library).
pub(super) fn parse_map(
    obj: &Path,
    dir: &Path,
    material: &str,
    req: &Request,
    statements: &Statements,
    builder: &mut SceneBuilder,
) -> Result<Map> {
    let (file, element, key) = match statements.find(material, req.key) {
        Some((mtl, line, key)) => (
            mtl.clone(),
            format!("line {line}: material '{material}' {key}"),
            key.clone(),
        ),
        None => (
            obj.to_owned(),
            format!("material '{material}' {}", req.key),
            req.key.to_owned(),
        ),
    };
    let bad = |msg: String| Error::bad(&file, &element, msg);
    let ignored = |opt: &str| format!("{}: {element}: option {opt} ignored", file.display());
    let words: Vec<&str> = req.spec.split_whitespace().collect();
    let (mut offset, mut scale, mut clamp) = (Vec2::ZERO, Vec2::ONE, false);
    let (mut strength, mut imfchan) = (1.0f32, None);
    let scalar = matches!(req.slot, Slot::Roughness | Slot::Metallic | Slot::Alpha);
    let number = |w: Option<&&str>, opt: &str| -> Result<f32> {
        w.and_then(|w| w.parse::<f32>().ok())
            .filter(|v| v.is_finite())
            .ok_or_else(|| bad(format!("option {opt} needs finite numbers")))
    };
    let mut i = 0;
    while i < words.len() && words[i].starts_with('-') && words.len() - i > 1 {
        let opt = words[i];
        // How many numbers follow the option (at most `k`; -o, -s and -t take 1 to 3).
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
            "-bm" => {
                let v = number(words.get(i + 1), opt)?;
                if req.slot == Slot::Normal {
                    // Blender's importer clamps the Normal Map strength at 0.
                    strength = v.max(0.0);
                } else {
                    builder.warn(ignored(opt));
                }
                i += 2;
            }
            "-imfchan" => {
                let c = words[i + 1].to_ascii_lowercase();
                match c.as_str() {
                    "r" | "g" | "b" | "m" | "l" if scalar => imfchan = c.chars().next(),
                    _ => builder.warn(ignored(&format!("{opt} {}", words[i + 1]))),
                }
                i += 2;
            }
            "-blendu" | "-blendv" | "-cc" | "-type" | "-texres" | "-boost" => {
                builder.warn(ignored(opt));
                i += 2;
            }
            "-mm" => {
                builder.warn(ignored(opt));
                i += 1 + takes(2).max(1);
            }
            "-t" => {
                builder.warn(ignored(opt));
                i += 1 + takes(3).max(1);
            }
            _ => break,
        }
    }
    let name = words.get(i..).map(|w| w.join(" ")).unwrap_or_default();
    if name.is_empty() {
        return Err(bad(format!("'{}' names no image file", req.spec)));
    }
    let full = dir.join(name.replace('\\', "/"));
    Ok(Map {
        slot: req.slot,
        what: format!("{key} '{name}'"),
        file,
        element,
        name,
        full,
        offset,
        scale,
        clamp,
        strength,
        imfchan,
        usage: Use::Colour,
        channel: Channel::R,
        grey: false,
    })
}

/// The images the materials' maps read: decoded while the libraries were checked, then
/// bound once per (file, use). An image bound one way only moves into the scene; one read two
/// ways (colour and data) is copied.
pub(super) struct Images<'r> {
    /// Reads an image the check did not decode (the file system, or memory for the fuzzer).
    read: &'r dyn Fn(&Path) -> std::io::Result<Vec<u8>>,
    decoded: HashMap<PathBuf, Option<Texture>>,
    bound: HashMap<(PathBuf, Use), u32>,
    planned: HashSet<(PathBuf, Use)>,
    /// Planned uses of each file not yet bound.
    left: HashMap<PathBuf, usize>,
}

/// Rec. 709 luminance weights, as Blender converts a colour to a number.
const LUMINANCE: Vec3 = Vec3::new(0.2126, 0.7152, 0.0722);

impl<'r> Images<'r> {
    pub(super) fn new(
        decoded: HashMap<PathBuf, Option<Texture>>,
        read: &'r dyn Fn(&Path) -> std::io::Result<Vec<u8>>,
    ) -> Self {
        Images {
            read,
            decoded,
            bound: HashMap::new(),
            planned: HashSet::new(),
            left: HashMap::new(),
        }
    }

    /// The image `map` names: the one decoded when the library was checked, or, when the check
    /// resolved the name differently (relative to a library in another folder, or a name with
    /// spaces, of which it took the last word), read now. `None`: a format snell does not
    /// read (a warning).
    fn source(&mut self, map: &Map, builder: &mut SceneBuilder) -> Result<Option<&Texture>> {
        if !self.decoded.contains_key(&map.full) {
            let bytes = (self.read)(&map.full)
                .map_err(|e| map.error(format!("cannot read '{}': {e}", map.full.display())))?;
            let t = match load_texture(&map.name, &map.name, None, &bytes) {
                Ok(ImageCheck::Readable(t)) => Some(t),
                Ok(ImageCheck::Unsupported(f)) => {
                    builder.warn(map.warning(format!("{f} images are not supported: ignored")));
                    None
                }
                Err(e) => return Err(map.error(format!("'{}': {e}", map.full.display()))),
            };
            self.decoded.insert(map.full.clone(), t);
        }
        Ok(self.decoded.get(&map.full).and_then(Option::as_ref))
    }

    /// Decides how `map` reads its image: colour for `map_Kd`, data for the others, and for a
    /// scalar map its channel. `false` when the image is in a format snell does not read
    /// (reported when the library was read).
    ///
    /// A scalar map reads its `-imfchan` channel (`m`, matte, is alpha; `l` luminance); without
    /// it, `map_d` reads the image's alpha when it has one (Blender's importer links the
    /// image's Alpha output) and the others, and `map_d` without alpha, the luminance (the MTL
    /// default for scalar maps, and Blender's conversion of a colour linked to a number).
    /// For a grey image the luminance is its R channel.
    pub(super) fn resolve(&mut self, map: &mut Map, builder: &mut SceneBuilder) -> Result<bool> {
        let Some(t) = self.source(map, builder)? else {
            return Ok(false);
        };
        // Only data maps need it (a colour map's texels would be scanned for nothing).
        let grey = map.slot != Slot::BaseColor && t.texels.iter().all(|c| c.x == c.y && c.y == c.z);
        let alpha = t.alphas.is_some();
        map.grey = grey;
        let luminance = if grey {
            (Use::Data, Channel::R)
        } else {
            (Use::Luminance, Channel::R)
        };
        (map.usage, map.channel) = match map.slot {
            Slot::BaseColor => (Use::Colour, Channel::R),
            Slot::Normal => (Use::Data, Channel::R),
            Slot::Roughness | Slot::Metallic | Slot::Alpha => match map.imfchan {
                Some('r') => (Use::Data, Channel::R),
                Some('g') => (Use::Data, Channel::G),
                Some('b') => (Use::Data, Channel::B),
                Some('m') => {
                    if !alpha {
                        builder.warn(map.warning(
                            "-imfchan m: the image has no alpha channel, which reads as 1",
                        ));
                    }
                    (Use::Data, Channel::A)
                }
                Some(_) => luminance,
                None if map.slot == Slot::Alpha && alpha => (Use::Data, Channel::A),
                None => luminance,
            },
        };
        Ok(true)
    }

    /// Counts `map` as a use of its image, so that [`Images::bind`] knows when it is the last.
    pub(super) fn plan(&mut self, map: &Map) {
        if self.planned.insert((map.full.clone(), map.usage)) {
            *self.left.entry(map.full.clone()).or_default() += 1;
        }
    }

    /// The reference `map` binds, its image added to the scene on first use (`None`: the
    /// image was not readable, as [`Images::resolve`] said).
    pub(super) fn bind(&mut self, map: &Map, builder: &mut SceneBuilder) -> Option<TextureRef> {
        let key = (map.full.clone(), map.usage);
        let texture = match self.bound.get(&key) {
            Some(&k) => k,
            None => {
                let left = self.left.entry(map.full.clone()).or_default();
                *left = left.saturating_sub(1);
                let t = if *left == 0 {
                    self.decoded.remove(&map.full).flatten()
                } else {
                    self.decoded.get(&map.full).cloned().flatten()
                }?;
                let t = match map.usage {
                    Use::Colour => t,
                    Use::Data => t.into_data(),
                    Use::Luminance => luminance(t.into_data()),
                };
                let k = builder.add_texture(t);
                self.bound.insert(key, k);
                k
            }
        };
        // -o and -s act on OBJ's coordinates, whose v runs up; the scene's runs down (v ↦ 1 − v).
        let offset = Vec2::new(map.offset.x, 1.0 - map.scale.y - map.offset.y);
        let mut r = TextureRef::new(texture).with_transform(offset, 0.0, map.scale);
        if map.clamp {
            r.wrap = [Wrap::ClampToEdge; 2];
        }
        Some(r)
    }
}

/// A data texture's luminance in every channel (alpha kept).
fn luminance(mut t: Texture) -> Texture {
    for c in t.texels.floats_mut() {
        *c = Vec3::splat(c.dot(LUMINANCE));
    }
    t.average = Vec3::splat(t.average.dot(LUMINANCE));
    t.name = format!("{} (luminance)", t.name);
    t
}

/// Puts `r` into `map`'s slot.
pub(super) fn set_slot(textures: &mut MaterialTextures, map: &Map, r: TextureRef) {
    let data = ChannelRef {
        r,
        channel: map.channel,
    };
    match map.slot {
        Slot::BaseColor => textures.base_color = Some(r),
        Slot::Roughness => textures.roughness = Some(data),
        Slot::Metallic => textures.metallic = Some(data),
        Slot::Alpha => textures.alpha = Some(data),
        Slot::Normal => {
            textures.normal = Some(NormalMap {
                r,
                scale: map.strength,
            })
        }
    }
}
