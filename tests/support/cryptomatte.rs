//! Reading Cryptomatte layers from an EXR as a compositor does, without snell's reader: the
//! `cryptomatte/<key>/…` attributes, the manifest and the id/coverage channels. Included with
//! `#[path]` by the Cryptomatte tests.

#![allow(dead_code)]

use std::collections::BTreeMap;
use std::path::Path;

use exr::prelude::*;

/// What a compositor reads from one Cryptomatte type of the EXR: the header attributes, the
/// manifest, and per pixel the (id, coverage) ranks.
pub struct Read {
    pub attrs: BTreeMap<String, String>,
    pub manifest: BTreeMap<String, u32>,
    pub ranks: Vec<Vec<(f32, f32)>>,
}

pub fn read_type(path: &Path, typename: &str) -> Read {
    let image = read_all_flat_layers_from_file(path).unwrap();
    let layer = &image.layer_data[0];
    let key = format!(
        "{:08x}",
        snell::cryptomatte::murmur3_32(typename.as_bytes(), 0)
    )[..7]
        .to_string();
    let mut attrs = BTreeMap::new();
    for (name, value) in &layer.attributes.other {
        let name = name.to_string();
        if let (Some(field), AttributeValue::Text(t)) =
            (name.strip_prefix(&format!("cryptomatte/{key}/")), value)
        {
            attrs.insert(field.to_string(), t.to_string());
        }
    }
    let manifest: BTreeMap<String, String> = serde_json::from_str(&attrs["manifest"]).unwrap();
    let manifest = manifest
        .into_iter()
        .map(|(n, h)| (n, u32::from_str_radix(&h, 16).unwrap()))
        .collect();
    let chan = |name: String| -> Option<Vec<f32>> {
        let c = layer
            .channel_data
            .list
            .iter()
            .find(|c| c.name.eq(name.as_str()))?;
        match &c.sample_data {
            FlatSamples::F32(d) => Some(d.clone()),
            other => panic!("{name}: {other:?} is not float32"),
        }
    };
    let n = layer.size.0 * layer.size.1;
    let mut ranks = vec![Vec::new(); n];
    for l in 0.. {
        let Some(r) = chan(format!("{typename}{l:02}.R")) else {
            break;
        };
        let [g, b, a] = ["G", "B", "A"].map(|c| chan(format!("{typename}{l:02}.{c}")).unwrap());
        for i in 0..n {
            ranks[i].push((r[i], g[i]));
            ranks[i].push((b[i], a[i]));
        }
    }
    Read {
        attrs,
        manifest,
        ranks,
    }
}

/// The matte of `name`: the summed coverage of the ranks holding its manifest id.
pub fn matte(r: &Read, name: &str) -> Vec<f32> {
    let id = f32::from_bits(r.manifest[name]);
    r.ranks
        .iter()
        .map(|p| p.iter().filter(|(i, _)| *i == id).map(|(_, c)| c).sum())
        .collect()
}
