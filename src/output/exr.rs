//! The EXR: beauty `R,G,B,A` at the top level plus `albedo.{R,G,B}`, `normal.{X,Y,Z}`,
//! `depth.Z` layers in one part (the layout Blender's compositor and Nuke read as layers),
//! with the sample count, window and what the render was made from (seed, integrator, depth,
//! camera and scene fingerprints) in the header for merging farm parts. On request, the
//! Cryptomatte layers `CryptoObject00…`, `CryptoMaterial00…` (always float32) with their
//! `cryptomatte/<key>/…` attributes ([`crate::cryptomatte`]).
//!
//! Sample batches (`render --sample-range`, `merge --keep-sums`) also carry the exact
//! fixed-point pixel sums ([`PixelSums`]) as 32-bit unsigned channels `snell.sum.*`, so that
//! `snell merge` adds them exactly instead of averaging rounded means.

use std::path::Path;

use exr::prelude::*;

use crate::cryptomatte::{self, IdCounts, Kind, Matte};
use crate::film::{Film, PassSums, PixelSums, Provenance, LIGHT_PASSES};
use crate::{Error, Result};

/// Which compositing layers to write besides the beauty.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Aovs {
    pub albedo: bool,
    pub normal: bool,
    pub depth: bool,
    /// Cryptomatte per object (`CryptoObject00…`) and per material (`CryptoMaterial00…`).
    pub crypto_object: bool,
    pub crypto_material: bool,
    /// Cryptomatte ranks per type (`--cryptomatte-ranks`): ⌈ranks / 2⌉ layers of two.
    pub crypto_ranks: u32,
    /// The light-path passes to write, bit i for [`LIGHT_PASSES`]`[i]`.
    pub light_passes: u16,
}

impl Default for Aovs {
    fn default() -> Self {
        Aovs {
            albedo: true,
            normal: true,
            depth: true,
            crypto_object: false,
            crypto_material: false,
            crypto_ranks: crate::cryptomatte::DEFAULT_RANKS,
            light_passes: 0,
        }
    }
}

impl Aovs {
    /// No layer besides the beauty.
    pub const NONE: Aovs = Aovs {
        albedo: false,
        normal: false,
        depth: false,
        crypto_object: false,
        crypto_material: false,
        crypto_ranks: crate::cryptomatte::DEFAULT_RANKS,
        light_passes: 0,
    };

    /// Every light-path pass.
    pub const ALL_LIGHT_PASSES: u16 = (1 << LIGHT_PASSES.len()) - 1;

    /// Whether light-path pass `i` ([`LIGHT_PASSES`]) is written.
    pub fn light_pass(&self, i: usize) -> bool {
        self.light_passes & (1 << i) != 0
    }

    /// The Cryptomatte types asked for.
    pub fn mattes(&self) -> Vec<Kind> {
        Kind::ALL
            .into_iter()
            .filter(|k| match k {
                Kind::Object => self.crypto_object,
                Kind::Material => self.crypto_material,
            })
            .collect()
    }
}

/// Header attribute holding the samples per pixel of the file.
pub const ATTR_SPP: &str = "snell.spp";
/// Header attribute holding the first sample index of the file's sample range.
pub const ATTR_FIRST_SAMPLE: &str = "snell.firstSample";
/// Header attribute, only on an interrupted render: the samples per pixel it was asked for
/// (`snell.spp` has those taken).
pub const ATTR_REQUESTED_SPP: &str = "snell.requestedSpp";
/// Header attribute holding the full image size and the window: `W H X0 Y0 X1 Y1`.
pub const ATTR_WINDOW: &str = "snell.window";

/// Header attribute holding `--seed`, in decimal (a string: EXR has no 64-bit integer type).
pub const ATTR_SEED: &str = "snell.seed";
/// Header attribute holding the sample pattern's name, `sobol` or `independent`.
pub const ATTR_SAMPLER: &str = "snell.sampler";
/// Header attribute holding the integrator's name, `path` or `whitted`.
pub const ATTR_INTEGRATOR: &str = "snell.integrator";
/// Header attribute holding the resolved `--max-depth`.
pub const ATTR_MAX_DEPTH: &str = "snell.maxDepth";
/// Header attribute holding the camera's fingerprint, 16 hex digits
/// ([`crate::fingerprint::camera`]).
pub const ATTR_CAMERA: &str = "snell.camera";
/// Header attribute holding the scene's fingerprint, 16 hex digits
/// ([`crate::fingerprint::scene`]).
pub const ATTR_SCENE: &str = "snell.scene";

/// Prefix of the channels holding the exact sums.
const SUM_PREFIX: &str = "snell.sum.";

/// The sum channels: name and width in 32-bit words (little end first: `R.0` is the low word).
fn sum_fields() -> Vec<(String, usize)> {
    let mut v = Vec::new();
    for c in ["R", "G", "B"] {
        v.push((c.to_string(), 4));
    }
    v.push(("depth".into(), 4));
    v.push(("A".into(), 2));
    for c in ["R", "G", "B"] {
        v.push((format!("albedo{c}"), 2));
    }
    for c in ["X", "Y", "Z"] {
        v.push((format!("normal{c}"), 2));
    }
    v.push(("hits".into(), 1));
    v
}

/// The fields of `s` in [`sum_fields`] order, as two's-complement 128-bit words.
fn sum_values(s: &PixelSums) -> [u128; 12] {
    let w = |v: i128| v as u128;
    let n = |v: i64| v as i128 as u128;
    [
        w(s.rgb[0]),
        w(s.rgb[1]),
        w(s.rgb[2]),
        w(s.depth),
        n(s.alpha),
        n(s.albedo[0]),
        n(s.albedo[1]),
        n(s.albedo[2]),
        n(s.normal[0]),
        n(s.normal[1]),
        n(s.normal[2]),
        s.hits as u128,
    ]
}

/// The pass sum channels ([`PassSums`]): name and width in 32-bit words, light then colour.
fn pass_sum_fields() -> Vec<(String, usize)> {
    let mut v = Vec::new();
    for (i, words) in PassSums::LIGHT
        .iter()
        .map(|&i| (i, 4))
        .chain(PassSums::COLOR.iter().map(|&i| (i, 2)))
    {
        for c in ["R", "G", "B"] {
            v.push((format!("{}.{c}", LIGHT_PASSES[i]), words));
        }
    }
    v
}

/// The fields of `s` in [`pass_sum_fields`] order, as two's-complement 128-bit words.
fn pass_sum_values(s: &PassSums) -> Vec<u128> {
    let light = s.light.iter().flatten().map(|&v| v as u128);
    light
        .chain(s.color.iter().flatten().map(|&v| v as i128 as u128))
        .collect()
}

/// Writes `film` to `path` (atomically), float32 or float16 channels; with its exact sums as
/// well when the film holds them.
pub fn write_exr(path: &Path, film: &Film, aovs: Aovs, half: bool) -> Result<()> {
    let size = (film.width() as usize, film.height() as usize);
    let chan = |name: &str, v: Vec<f32>| {
        let samples = if half {
            FlatSamples::F16(v.into_iter().map(f16::from_f32).collect())
        } else {
            FlatSamples::F32(v)
        };
        AnyChannel::new(name, samples)
    };
    let mut channels = Vec::new();
    for (c, name) in ["R", "G", "B", "A"].iter().enumerate() {
        channels.push(chan(name, film.beauty.iter().map(|p| p[c]).collect()));
    }
    if aovs.albedo {
        for (c, name) in ["albedo.R", "albedo.G", "albedo.B"].iter().enumerate() {
            channels.push(chan(name, film.albedo.iter().map(|p| p[c]).collect()));
        }
    }
    if aovs.normal {
        for (c, name) in ["normal.X", "normal.Y", "normal.Z"].iter().enumerate() {
            channels.push(chan(name, film.normal.iter().map(|p| p[c]).collect()));
        }
    }
    if aovs.depth {
        channels.push(chan("depth.Z", film.depth.clone()));
    }
    let mut crypto_attrs = Vec::new();
    for m in film
        .mattes
        .iter()
        .filter(|m| aovs.mattes().contains(&m.kind))
    {
        crypto_attrs.extend(matte_channels(
            m,
            film.spp,
            aovs.crypto_ranks,
            &mut channels,
        ));
    }
    if aovs.light_passes != 0 && !film.passes.is_empty() {
        for (i, name) in LIGHT_PASSES.iter().enumerate() {
            if aovs.light_pass(i) {
                for (c, ch) in ["R", "G", "B"].iter().enumerate() {
                    let v = film.passes.iter().map(|p| p[i][c]).collect();
                    channels.push(chan(&format!("{name}.{ch}"), v));
                }
            }
        }
    }
    if !film.pass_sums.is_empty() {
        let values: Vec<Vec<u128>> = film.pass_sums.iter().map(pass_sum_values).collect();
        for (f, (name, words)) in pass_sum_fields().into_iter().enumerate() {
            for k in 0..words {
                let data = values.iter().map(|v| (v[f] >> (32 * k)) as u32).collect();
                channels.push(AnyChannel::new(
                    format!("{SUM_PREFIX}{name}.{k}").as_str(),
                    FlatSamples::U32(data),
                ));
            }
        }
    }
    if !film.sums.is_empty() {
        let values: Vec<[u128; 12]> = film.sums.iter().map(sum_values).collect();
        for (f, (name, words)) in sum_fields().into_iter().enumerate() {
            for k in 0..words {
                let data = values.iter().map(|v| (v[f] >> (32 * k)) as u32).collect();
                channels.push(AnyChannel::new(
                    format!("{SUM_PREFIX}{name}.{k}").as_str(),
                    FlatSamples::U32(data),
                ));
            }
        }
    }
    let mut attrs = LayerAttributes::default();
    attrs
        .other
        .insert(Text::from(ATTR_SPP), AttributeValue::I32(film.spp as i32));
    attrs.other.insert(
        Text::from(ATTR_FIRST_SAMPLE),
        AttributeValue::I32(film.first_sample as i32),
    );
    if let Some(n) = film.requested_spp {
        attrs.other.insert(
            Text::from(ATTR_REQUESTED_SPP),
            AttributeValue::I32(n as i32),
        );
    }
    let [x0, y0, x1, y1] = film.window;
    attrs.other.insert(
        Text::from(ATTR_WINDOW),
        AttributeValue::Text(Text::from(
            format!(
                "{} {} {x0} {y0} {x1} {y1}",
                film.full_width, film.full_height
            )
            .as_str(),
        )),
    );
    let text = |v: String| AttributeValue::Text(Text::from(v.as_str()));
    let p = &film.provenance;
    let provenance = [
        (ATTR_SEED, p.seed.map(|v| text(v.to_string()))),
        (ATTR_SAMPLER, p.sampler.clone().map(text)),
        (ATTR_INTEGRATOR, p.integrator.clone().map(text)),
        (
            ATTR_MAX_DEPTH,
            p.max_depth.map(|v| AttributeValue::I32(v as i32)),
        ),
        (ATTR_CAMERA, p.camera.map(|v| text(format!("{v:016x}")))),
        (ATTR_SCENE, p.scene.map(|v| text(format!("{v:016x}")))),
    ];
    for (name, value) in provenance {
        if let Some(v) = value {
            attrs.other.insert(Text::from(name), v);
        }
    }
    for (name, value) in crypto_attrs {
        attrs.other.insert(Text::from(name.as_str()), text(value));
    }
    attrs.software_name = Some(Text::from(concat!("snell ", env!("CARGO_PKG_VERSION"))));
    let layer = Layer::new(
        size,
        attrs,
        Encoding::SMALL_LOSSLESS,
        AnyChannels::sort(channels.into()),
    );
    let image = Image::from_layer(layer);
    super::atomic_write(path, |tmp| {
        image
            .write()
            .to_file(tmp)
            .map_err(|e| Error::Other(format!("{}: cannot write EXR: {e}", path.display())))
    })
}

/// Adds the layers `{typename}00`, `{typename}01`, … of `m` to `channels`, each of two ranks
/// as R = id, G = coverage, B = id, A = coverage, and returns its header attributes. Always
/// float32, even for `--half`: an id is the bits of a 32-bit float.
fn matte_channels(
    m: &Matte,
    spp: u32,
    ranks: u32,
    channels: &mut Vec<AnyChannel<FlatSamples>>,
) -> Vec<(String, String)> {
    let ranked: Vec<Vec<(f32, f32)>> = m
        .pixels
        .iter()
        .map(|p| p.ranked(ranks as usize, spp))
        .collect();
    let name = m.kind.typename();
    for layer in 0..ranks.div_ceil(2) as usize {
        for (c, (rank, coverage)) in [(0, false), (0, true), (1, false), (1, true)]
            .into_iter()
            .enumerate()
        {
            let r = 2 * layer + rank;
            let data = ranked
                .iter()
                .map(|p| match p.get(r) {
                    Some(&(id, cov)) => {
                        if coverage {
                            cov
                        } else {
                            id
                        }
                    }
                    None => 0.0,
                })
                .collect();
            let chan = format!("{name}{layer:02}.{}", ["R", "G", "B", "A"][c]);
            channels.push(AnyChannel::new(chan.as_str(), FlatSamples::F32(data)));
        }
    }
    let key = m.kind.key();
    vec![
        (cryptomatte::attribute(&key, "name"), name.to_string()),
        (
            cryptomatte::attribute(&key, "hash"),
            cryptomatte::HASH.to_string(),
        ),
        (
            cryptomatte::attribute(&key, "conversion"),
            cryptomatte::CONVERSION.to_string(),
        ),
        (cryptomatte::attribute(&key, "manifest"), m.manifest_json()),
    ]
}

/// The Cryptomatte types of a file snell wrote, with the ranks they hold (2 per layer).
fn read_mattes(
    path: &Path,
    layer: &exr::image::Layer<AnyChannels<FlatSamples>>,
    spp: u32,
) -> Result<(Vec<Matte>, u32)> {
    let attrs = &layer.attributes.other;
    let text = |name: &str| -> Result<Option<String>> {
        match attrs.get(&Text::from(name)) {
            None => Ok(None),
            Some(AttributeValue::Text(t)) => Ok(Some(t.to_string())),
            Some(_) => Err(Error::bad(path, name, "not a string attribute")),
        }
    };
    let n = layer.size.0 * layer.size.1;
    let mut mattes = Vec::new();
    let mut ranks = cryptomatte::DEFAULT_RANKS;
    for kind in Kind::ALL {
        let key = kind.key();
        let name_attr = cryptomatte::attribute(&key, "name");
        let Some(name) = text(&name_attr)? else {
            continue;
        };
        if name != kind.typename() {
            return Err(Error::bad(
                path,
                name_attr,
                format!("'{name}', expected '{}'", kind.typename()),
            ));
        }
        for (field, want) in [
            ("hash", cryptomatte::HASH),
            ("conversion", cryptomatte::CONVERSION),
        ] {
            let a = cryptomatte::attribute(&key, field);
            if text(&a)?.as_deref() != Some(want) {
                return Err(Error::bad(path, a, format!("missing or not '{want}'")));
            }
        }
        if spp >= cryptomatte::MAX_EXACT_SPP {
            return Err(Error::bad(
                path,
                &name_attr,
                format!(
                    "{spp} samples per pixel: Cryptomatte coverages read back exactly only below {}",
                    cryptomatte::MAX_EXACT_SPP
                ),
            ));
        }
        let manifest_attr = cryptomatte::attribute(&key, "manifest");
        let manifest = match text(&manifest_attr)? {
            None => Default::default(),
            Some(j) => Matte::parse_manifest(&j).ok_or_else(|| {
                Error::bad(path, &manifest_attr, "not a JSON object of 8-digit hex ids")
            })?,
        };
        let mut columns: Vec<Vec<f32>> = Vec::new();
        for l in 0.. {
            let names = ["R", "G", "B", "A"].map(|c| format!("{name}{l:02}.{c}"));
            let found: Vec<Option<&AnyChannel<FlatSamples>>> = names
                .iter()
                .map(|c| {
                    layer
                        .channel_data
                        .list
                        .iter()
                        .find(|ch| ch.name.eq(c.as_str()))
                })
                .collect();
            if found.iter().all(Option::is_none) {
                break;
            }
            for (c, ch) in names.iter().zip(found) {
                match ch {
                    Some(AnyChannel {
                        sample_data: FlatSamples::F32(d),
                        ..
                    }) if d.len() == n => columns.push(d.clone()),
                    _ => {
                        return Err(Error::bad(
                            path,
                            format!("channel {c}"),
                            "missing or not a full-resolution float32 channel",
                        ))
                    }
                }
            }
        }
        if columns.is_empty() {
            return Err(Error::bad(path, &name_attr, format!("no layer {name}00")));
        }
        ranks = columns.len() as u32 / 2;
        let pixels = (0..n)
            .map(|i| {
                let r: Vec<(f32, f32)> = columns.chunks(2).map(|p| (p[0][i], p[1][i])).collect();
                IdCounts::from_ranked(&r, spp)
            })
            .collect();
        mattes.push(Matte {
            kind,
            manifest,
            pixels,
        });
    }
    Ok((mattes, ranks))
}

/// Reads an EXR written by snell back into a [`Film`]: beauty, the layers present, and the
/// sample count and window from the header. Layers the file lacks come back empty
/// (zero-length vectors) and are reported in the returned [`Aovs`].
pub fn read_film(path: &Path) -> Result<(Film, Aovs)> {
    let image = read_all_flat_layers_from_file(path).map_err(|e| match e {
        exr::error::Error::Io(io) => Error::io(path, io),
        other => Error::bad(path, "EXR", other.to_string()),
    })?;
    let layer = image
        .layer_data
        .first()
        .ok_or_else(|| Error::bad(path, "EXR", "the file has no image part"))?;
    let (w, h) = (layer.size.0, layer.size.1);
    let n = w * h;
    let chan = |name: &str| -> Result<Option<Vec<f32>>> {
        match layer.channel_data.list.iter().find(|c| c.name.eq(name)) {
            None => Ok(None),
            Some(c) if c.sample_data.len() == n => {
                Ok(Some(c.sample_data.values_as_f32().collect()))
            }
            Some(_) => Err(Error::bad(
                path,
                format!("channel {name}"),
                "subsampled channel",
            )),
        }
    };
    let need = |name: &str| -> Result<Vec<f32>> {
        chan(name)?.ok_or_else(|| {
            Error::bad(
                path,
                format!("channel {name}"),
                "missing (not a snell render?)",
            )
        })
    };
    let attr = |name: &str| layer.attributes.other.get(&Text::from(name));
    let spp = match attr(ATTR_SPP) {
        Some(AttributeValue::I32(v)) if *v > 0 => *v as u32,
        _ => {
            return Err(Error::bad(
                path,
                ATTR_SPP,
                "missing or invalid sample count attribute (not a snell render?)",
            ))
        }
    };
    let first_sample = match attr(ATTR_FIRST_SAMPLE) {
        Some(AttributeValue::I32(v)) if *v >= 0 => *v as u32,
        _ => 0,
    };
    let requested_spp = match attr(ATTR_REQUESTED_SPP) {
        None => None,
        Some(AttributeValue::I32(v)) if *v > 0 => Some(*v as u32),
        Some(_) => {
            return Err(Error::bad(
                path,
                ATTR_REQUESTED_SPP,
                "not a positive integer attribute",
            ))
        }
    };
    let window_text = match attr(ATTR_WINDOW) {
        Some(AttributeValue::Text(t)) => t.to_string(),
        _ => format!("{w} {h} 0 0 {w} {h}"),
    };
    let nums: Vec<u32> = window_text
        .split_whitespace()
        .filter_map(|t| t.parse().ok())
        .collect();
    let [fw, fh, x0, y0, x1, y1] = nums[..] else {
        return Err(Error::bad(
            path,
            ATTR_WINDOW,
            format!("cannot read '{window_text}'"),
        ));
    };
    if x1 <= x0
        || y1 <= y0
        || x1 > fw
        || y1 > fh
        || ((x1 - x0) as usize, (y1 - y0) as usize) != (w, h)
    {
        return Err(Error::bad(
            path,
            ATTR_WINDOW,
            format!("window '{window_text}' does not match the {w}×{h} pixels"),
        ));
    }
    let provenance = read_provenance(path, &layer.attributes)?;
    let (r, g, b, a) = (need("R")?, need("G")?, need("B")?, need("A")?);
    let mut film = Film::new(fw, fh, [x0, y0, x1, y1]);
    film.spp = spp;
    film.first_sample = first_sample;
    film.requested_spp = requested_spp;
    film.provenance = provenance;
    for i in 0..n {
        film.beauty[i] = [r[i], g[i], b[i], a[i]];
    }
    let three = |names: [&str; 3]| -> Result<Option<Vec<[f32; 3]>>> {
        match (chan(names[0])?, chan(names[1])?, chan(names[2])?) {
            (Some(x), Some(y), Some(z)) => Ok(Some((0..n).map(|i| [x[i], y[i], z[i]]).collect())),
            (None, None, None) => Ok(None),
            _ => Err(Error::bad(
                path,
                format!("layer {}", names[0]),
                "incomplete layer",
            )),
        }
    };
    let (mattes, crypto_ranks) = read_mattes(path, layer, spp)?;
    let mut aovs = Aovs {
        crypto_object: mattes.iter().any(|m| m.kind == Kind::Object),
        crypto_material: mattes.iter().any(|m| m.kind == Kind::Material),
        crypto_ranks,
        ..Aovs::NONE
    };
    film.mattes = mattes;
    match three(["albedo.R", "albedo.G", "albedo.B"])? {
        Some(v) => {
            film.albedo = v;
            aovs.albedo = true;
        }
        None => film.albedo.clear(),
    }
    match three(["normal.X", "normal.Y", "normal.Z"])? {
        Some(v) => {
            film.normal = v;
            aovs.normal = true;
        }
        None => film.normal.clear(),
    }
    match chan("depth.Z")? {
        Some(v) => {
            film.depth = v;
            aovs.depth = true;
        }
        None => film.depth.clear(),
    }
    let mut passes = vec![[[0.0f32; 3]; 11]; n];
    for (i, name) in LIGHT_PASSES.iter().enumerate() {
        let names = ["R", "G", "B"].map(|c| format!("{name}.{c}"));
        if let Some(v) = three([&names[0], &names[1], &names[2]])? {
            aovs.light_passes |= 1 << i;
            for (p, v) in passes.iter_mut().zip(v) {
                p[i] = v;
            }
        }
    }
    if aovs.light_passes != 0 {
        film.passes = passes;
    }
    film.sums = read_sums(path, &layer.channel_data.list, n)?;
    film.pass_sums = read_pass_sums(path, &layer.channel_data.list, n)?;
    Ok((film, aovs))
}

/// The `snell.seed`, … attributes; each `None` when absent (a file from an older snell), an
/// error when present but unreadable.
fn read_provenance(path: &Path, attrs: &LayerAttributes) -> Result<Provenance> {
    let attr = |name: &str| attrs.other.get(&Text::from(name));
    let text = |name: &str| -> Result<Option<String>> {
        match attr(name) {
            None => Ok(None),
            Some(AttributeValue::Text(t)) => Ok(Some(t.to_string())),
            Some(_) => Err(Error::bad(path, name, "not a string attribute")),
        }
    };
    let parsed = |name: &str, radix: u32| -> Result<Option<u64>> {
        text(name)?
            .map(|t| {
                u64::from_str_radix(&t, radix)
                    .map_err(|_| Error::bad(path, name, format!("cannot read '{t}'")))
            })
            .transpose()
    };
    let max_depth = match attr(ATTR_MAX_DEPTH) {
        None => None,
        Some(AttributeValue::I32(v)) if *v >= 0 => Some(*v as u32),
        Some(_) => {
            return Err(Error::bad(
                path,
                ATTR_MAX_DEPTH,
                "not a non-negative integer attribute",
            ))
        }
    };
    let seed = parsed(ATTR_SEED, 10)?;
    Ok(Provenance {
        seed,
        // Every snell that recorded the seed but not the sampler sampled independently.
        sampler: text(ATTR_SAMPLER)?.or_else(|| seed.map(|_| "independent".to_string())),
        integrator: text(ATTR_INTEGRATOR)?,
        max_depth,
        camera: parsed(ATTR_CAMERA, 16)?,
        scene: parsed(ATTR_SCENE, 16)?,
    })
}

/// The words of the sum channel `{SUM_PREFIX}{name}.{k}`, k < `words`, assembled little end
/// first and sign-extended from their width.
fn sum_channel(
    path: &Path,
    list: &[AnyChannel<FlatSamples>],
    n: usize,
    name: &str,
    words: usize,
) -> Result<Vec<u128>> {
    let mut v = vec![0u128; n];
    for k in 0..words {
        let cname = format!("{SUM_PREFIX}{name}.{k}");
        let data =
            match list.iter().find(|c| c.name.eq(cname.as_str())) {
                Some(AnyChannel {
                    sample_data: FlatSamples::U32(d),
                    ..
                }) if d.len() == n => d,
                _ => return Err(Error::bad(
                    path,
                    format!("channel {cname}"),
                    "missing or not a full-resolution 32-bit unsigned channel (incomplete sums)",
                )),
            };
        for (x, w) in v.iter_mut().zip(data) {
            *x |= (*w as u128) << (32 * k);
        }
    }
    if words < 4 {
        let bits = 32 * words as u32;
        for x in &mut v {
            *x = (((*x << (128 - bits)) as i128) >> (128 - bits)) as u128;
        }
    }
    Ok(v)
}

/// The light-path passes' exact sums; empty when the file has none.
fn read_pass_sums(
    path: &Path,
    list: &[AnyChannel<FlatSamples>],
    n: usize,
) -> Result<Vec<PassSums>> {
    let first = format!("{SUM_PREFIX}{}.R.0", LIGHT_PASSES[0]);
    if !list.iter().any(|c| c.name.eq(first.as_str())) {
        return Ok(Vec::new());
    }
    let fields = pass_sum_fields()
        .into_iter()
        .map(|(name, words)| sum_channel(path, list, n, &name, words))
        .collect::<Result<Vec<_>>>()?;
    Ok((0..n)
        .map(|i| {
            let mut s = PassSums::default();
            for (k, l) in s.light.iter_mut().enumerate() {
                *l = [0, 1, 2].map(|c| fields[3 * k + c][i] as i128);
            }
            for (k, l) in s.color.iter_mut().enumerate() {
                *l = [0, 1, 2].map(|c| fields[24 + 3 * k + c][i] as i128 as i64);
            }
            s
        })
        .collect())
}

/// The exact sums from the `snell.sum.*` channels; empty when the file has none.
fn read_sums(path: &Path, list: &[AnyChannel<FlatSamples>], n: usize) -> Result<Vec<PixelSums>> {
    let has = list
        .iter()
        .any(|c| c.name.to_string().starts_with(SUM_PREFIX));
    if !has {
        return Ok(Vec::new());
    }
    let fields = sum_fields()
        .into_iter()
        .map(|(name, words)| sum_channel(path, list, n, &name, words))
        .collect::<Result<Vec<_>>>()?;
    let wide = |f: usize, i: usize| fields[f][i] as i128;
    let narrow = |f: usize, i: usize| fields[f][i] as i128 as i64;
    Ok((0..n)
        .map(|i| PixelSums {
            rgb: [wide(0, i), wide(1, i), wide(2, i)],
            depth: wide(3, i),
            alpha: narrow(4, i),
            albedo: [narrow(5, i), narrow(6, i), narrow(7, i)],
            normal: [narrow(8, i), narrow(9, i), narrow(10, i)],
            hits: fields[11][i] as u32,
        })
        .collect())
}
