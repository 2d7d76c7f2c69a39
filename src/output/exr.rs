//! The EXR: beauty `R,G,B,A` at the top level plus `albedo.{R,G,B}`, `normal.{X,Y,Z}`,
//! `depth.Z` layers in one part (the layout Blender's compositor and Nuke read as layers),
//! with the sample count and window in the header for merging farm parts.

use std::path::Path;

use exr::prelude::*;

use crate::film::Film;
use crate::{Error, Result};

/// Which compositing layers to write besides the beauty.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Aovs {
    pub albedo: bool,
    pub normal: bool,
    pub depth: bool,
}

impl Default for Aovs {
    fn default() -> Self {
        Aovs {
            albedo: true,
            normal: true,
            depth: true,
        }
    }
}

/// Header attribute holding the samples per pixel of the file.
pub const ATTR_SPP: &str = "snell.spp";
/// Header attribute holding the first sample index of the file's sample range.
pub const ATTR_FIRST_SAMPLE: &str = "snell.firstSample";
/// Header attribute holding the full image size and the window: `W H X0 Y0 X1 Y1`.
pub const ATTR_WINDOW: &str = "snell.window";

/// Writes `film` to `path` (atomically), float32 or float16 channels.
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
    let mut attrs = LayerAttributes::default();
    attrs
        .other
        .insert(Text::from(ATTR_SPP), AttributeValue::I32(film.spp as i32));
    attrs.other.insert(
        Text::from(ATTR_FIRST_SAMPLE),
        AttributeValue::I32(film.first_sample as i32),
    );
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
