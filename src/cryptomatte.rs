//! Cryptomatte (the Psyop specification, version 1.2.0): ID mattes per object and per
//! material that a compositor (Nuke, Fusion, Blender) pulls by name.
//!
//! This module owns the ids (MurmurHash3_x86_32 of the name, seed 0, turned into a float by
//! the specification's `uint32_to_float32`), the manifest, the per-pixel table of how many
//! samples each id covers, and its ranking. The render loop fills the tables from each camera
//! sample's first hit; `output::exr` writes and reads the `{typename}00…` layers and the
//! `cryptomatte/<key>/…` header attributes.
//!
//! snell's pixel filter is a box over the pixel with every sample weighted equally, so an id's
//! coverage is the number of samples whose first hit has that id over the pixel's samples.
//! Integer counts make the tables independent of the thread count, the tiling and how the
//! sample range is split. Samples that hit nothing have no id (the specification records the
//! hash 0 for them, which is also what an empty rank holds): the coverages of a pixel sum to
//! its fraction of samples that hit, 1 where the pixel is covered.

use std::collections::BTreeMap;

use crate::accel::PrimRef;
use crate::scene::Scene;

/// The ranks written when `--cryptomatte-ranks` is not given (the specification's suggested
/// default: three layers).
pub const DEFAULT_RANKS: u32 = 6;
/// The most ranks snell writes (50 layers).
pub const MAX_RANKS: u32 = 100;

/// MurmurHash3_x86_32 of `data` with `seed`.
///
/// Written here rather than taken from a crate: no MurmurHash3 crate is among the project's
/// kept dependencies, and the algorithm is these few lines, checked against the
/// specification's test vectors below.
pub fn murmur3_32(data: &[u8], seed: u32) -> u32 {
    const C1: u32 = 0xcc9e_2d51;
    const C2: u32 = 0x1b87_3593;
    let mix = |k: u32| k.wrapping_mul(C1).rotate_left(15).wrapping_mul(C2);
    let mut h = seed;
    let mut blocks = data.chunks_exact(4);
    for b in &mut blocks {
        let k = u32::from_le_bytes([b[0], b[1], b[2], b[3]]);
        h = (h ^ mix(k))
            .rotate_left(13)
            .wrapping_mul(5)
            .wrapping_add(0xe654_6b64);
    }
    let tail = blocks.remainder();
    if !tail.is_empty() {
        let k = tail
            .iter()
            .rev()
            .fold(0u32, |k, &byte| (k << 8) | byte as u32);
        h ^= mix(k);
    }
    h ^= data.len() as u32;
    h ^= h >> 16;
    h = h.wrapping_mul(0x85eb_ca6b);
    h ^= h >> 13;
    h = h.wrapping_mul(0xc2b2_ae35);
    h ^ (h >> 16)
}

/// The specification's `uint32_to_float32`, as the bits of the float: the hash bit for bit,
/// except that an exponent of all zeros (zero, subnormals) or all ones (inf, NaN) has its
/// lowest bit flipped, to 1 or 254. That is the prose's "clamp the exponent to [1, 254]"; the
/// reference code flips the bit, which gives the same float.
pub fn hash_to_float_bits(hash: u32) -> u32 {
    let exp = (hash >> 23) & 0xff;
    if exp == 0 || exp == 0xff {
        hash ^ 1 << 23
    } else {
        hash
    }
}

/// The id of `name` as the bits of the float stored in the pixels and, as 8 hex digits, in
/// the manifest. Names are hashed as their UTF-8 bytes.
pub fn id_of(name: &str) -> u32 {
    hash_to_float_bits(murmur3_32(name.as_bytes(), 0))
}

/// The id as the float a pixel holds.
pub fn id_float(id: u32) -> f32 {
    f32::from_bits(id)
}

/// What a Cryptomatte type groups samples by.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Kind {
    /// The object hit: a glTF node (the node name; a node whose mesh has several primitives
    /// gives one object per primitive, `node/k`), an OBJ object or group, an analytic sphere.
    Object,
    /// The material hit (`Material::name`).
    Material,
}

impl Kind {
    /// Both kinds, in the order their layers are written.
    pub const ALL: [Kind; 2] = [Kind::Object, Kind::Material];

    /// The type name: the layers are `{typename}00`, `{typename}01`, ….
    pub fn typename(self) -> &'static str {
        match self {
            Kind::Object => "CryptoObject",
            Kind::Material => "CryptoMaterial",
        }
    }

    /// The `--aov` name that asks for it.
    pub fn aov_name(self) -> &'static str {
        match self {
            Kind::Object => "crypto_object",
            Kind::Material => "crypto_material",
        }
    }

    /// The header key of this type: the first 7 hex digits of the hash of its type name (the
    /// specification's suggestion, and what Blender does), so that it is the same in every
    /// frame and shot.
    pub fn key(self) -> String {
        format!("{:08x}", murmur3_32(self.typename().as_bytes(), 0))[..7].to_string()
    }
}

/// The header attribute `cryptomatte/<key>/<field>` of a type.
pub fn attribute(key: &str, field: &str) -> String {
    format!("cryptomatte/{key}/{field}")
}

/// The value of the `hash` attribute.
pub const HASH: &str = "MurmurHash3_32";
/// The value of the `conversion` attribute.
pub const CONVERSION: &str = "uint32_to_float32";

/// How many samples of one pixel had each id as their first hit, ranked: the highest count
/// first, ties by id, so that the order does not depend on the order samples came in.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct IdCounts(Vec<(u32, u32)>);

impl IdCounts {
    /// Counts one more sample of `id`. Pixels see few ids, so a linear search beats a map.
    #[inline]
    pub fn add(&mut self, id: u32, count: u32) {
        match self.0.iter_mut().find(|(i, _)| *i == id) {
            Some((_, c)) => *c += count,
            None => self.0.push((id, count)),
        }
    }

    /// Adds the counts of `other` (another sample batch of the same pixel).
    pub fn merge(&mut self, other: &IdCounts) {
        for &(id, c) in &other.0 {
            self.add(id, c);
        }
        self.rank();
    }

    /// Orders the entries by rank.
    pub fn rank(&mut self) {
        self.0
            .sort_unstable_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    }

    /// The (id, sample count) pairs, highest rank first once [`IdCounts::rank`] ran.
    pub fn entries(&self) -> &[(u32, u32)] {
        &self.0
    }

    /// The first `ranks` entries as (id float, coverage) over `spp` samples; (0, 0) where
    /// the pixel has fewer ids.
    pub fn ranked(&self, ranks: usize, spp: u32) -> Vec<(f32, f32)> {
        let mut out = vec![(0.0, 0.0); ranks];
        for (o, &(id, c)) in out.iter_mut().zip(&self.0) {
            *o = (id_float(id), coverage(c, spp));
        }
        out
    }

    /// The table read back from ranks of (id float, coverage) over `spp` samples: the counts
    /// are recovered exactly (see [`count_of`]); empty ranks (coverage 0) are skipped.
    pub fn from_ranked(ranks: &[(f32, f32)], spp: u32) -> IdCounts {
        let mut t = IdCounts::default();
        for &(id, cov) in ranks {
            let c = count_of(cov, spp);
            if c > 0 {
                t.add(id.to_bits(), c);
            }
        }
        t.rank();
        t
    }
}

/// The coverage of `count` of `spp` equally weighted samples.
pub fn coverage(count: u32, spp: u32) -> f32 {
    (count as f64 / spp as f64) as f32
}

/// The largest sample count whose coverages [`count_of`] reads back exactly: the f32
/// coverage of `count` is within count·2^-24 of the true ratio, under half a sample while
/// counts stay below 2^23.
pub const MAX_EXACT_SPP: u32 = 1 << 23;

/// The sample count that [`coverage`] over `spp` samples turned into `cov`.
pub fn count_of(cov: f32, spp: u32) -> u32 {
    if !(cov > 0.0) {
        return 0;
    }
    (cov as f64 * spp as f64).round().min(spp as f64) as u32
}

/// The ids of every object and material of a scene, looked up per sample by the render loop.
#[derive(Clone, Debug)]
pub struct SceneIds {
    /// Per mesh, then per sphere, then per instance.
    objects: Vec<u32>,
    meshes: usize,
    spheres: usize,
    materials: Vec<u32>,
    /// Name → id, per kind.
    pub manifests: BTreeMap<Kind, BTreeMap<String, u32>>,
}

impl SceneIds {
    /// Hashes the names of `scene`'s objects and materials.
    pub fn new(scene: &Scene) -> SceneIds {
        let names = |v: Vec<&str>| -> (Vec<u32>, BTreeMap<String, u32>) {
            let ids: Vec<u32> = v.iter().map(|n| id_of(n)).collect();
            let manifest = v.iter().map(|n| n.to_string()).zip(ids.clone()).collect();
            (ids, manifest)
        };
        let (objects, om) = names(
            scene
                .meshes
                .iter()
                .map(|m| m.name.as_str())
                .chain(scene.spheres.iter().map(|s| s.name.as_str()))
                .chain(scene.instances.iter().map(|i| i.name.as_str()))
                .collect(),
        );
        let (materials, mm) = names(scene.materials.iter().map(|m| m.name.as_str()).collect());
        SceneIds {
            objects,
            meshes: scene.meshes.len(),
            spheres: scene.spheres.len(),
            materials,
            manifests: BTreeMap::from([(Kind::Object, om), (Kind::Material, mm)]),
        }
    }

    /// The object id of primitive `p`.
    #[inline]
    pub fn object(&self, p: PrimRef) -> u32 {
        if p.in_instance() {
            self.objects[self.meshes + self.spheres + p.instance as usize]
        } else if p.mesh == PrimRef::SPHERE {
            self.objects[self.meshes + p.index as usize]
        } else {
            self.objects[p.mesh as usize]
        }
    }

    /// The id of material `m`.
    #[inline]
    pub fn material(&self, m: u32) -> u32 {
        self.materials[m as usize]
    }
}

/// The per-pixel sample counts of both kinds.
#[derive(Clone, Debug, Default)]
pub struct PixelIds {
    pub object: IdCounts,
    pub material: IdCounts,
}

/// One Cryptomatte type of a film: its manifest and per-pixel tables.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Matte {
    pub kind: Kind,
    /// Name → id.
    pub manifest: BTreeMap<String, u32>,
    /// Per pixel of the film's window, row-major, ranked.
    pub pixels: Vec<IdCounts>,
}

impl Matte {
    /// The manifest as the specification's JSON: `{"name":"hex8", …}`, names sorted.
    pub fn manifest_json(&self) -> String {
        let m: serde_json::Map<String, serde_json::Value> = self
            .manifest
            .iter()
            .map(|(n, id)| (n.clone(), serde_json::Value::String(format!("{id:08x}"))))
            .collect();
        serde_json::Value::Object(m).to_string()
    }

    /// The manifest read from its JSON, `None` if it is not an object of 8-hex-digit strings.
    pub fn parse_manifest(json: &str) -> Option<BTreeMap<String, u32>> {
        let v: serde_json::Value = serde_json::from_str(json).ok()?;
        v.as_object()?
            .iter()
            .map(|(n, h)| {
                let h = h.as_str().filter(|h| h.len() == 8)?;
                Some((n.clone(), u32::from_str_radix(h, 16).ok()?))
            })
            .collect()
    }

    /// The matte of `name` at pixel `i`: the summed coverage of its id over `spp` samples.
    pub fn coverage_of(&self, name: &str, i: usize, spp: u32) -> f32 {
        let id = id_of(name);
        self.pixels[i]
            .entries()
            .iter()
            .filter(|(x, _)| *x == id)
            .map(|&(_, c)| coverage(c, spp))
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn murmur3_matches_the_specification_and_reference_vectors() {
        // The Cryptomatte specification's examples (names as UTF-8 bytes).
        assert_eq!(murmur3_32(b"torus", 0), 4053562365);
        assert_eq!(murmur3_32("равнина".as_bytes(), 0), 2518896926);
        // SMHasher's MurmurHash3_x86_32 vectors: every tail length, and the seed.
        assert_eq!(murmur3_32(b"", 0), 0);
        assert_eq!(murmur3_32(b"", 1), 0x514e_28b7);
        assert_eq!(murmur3_32(b"", 0xffff_ffff), 0x81f1_6f39);
        assert_eq!(murmur3_32(&[0, 0, 0, 0], 0), 0x2362_f9de);
        assert_eq!(murmur3_32(b"aaaa", 0x9747_b28c), 0x5a97_808a);
        assert_eq!(murmur3_32(b"aaa", 0x9747_b28c), 0x283e_0130);
        assert_eq!(murmur3_32(b"aa", 0x9747_b28c), 0x5d21_1726);
        assert_eq!(murmur3_32(b"a", 0x9747_b28c), 0x7fa0_9ea6);
        assert_eq!(murmur3_32(b"Hello, world!", 0x9747_b28c), 0x2488_4cba);
    }

    #[test]
    fn float_conversion_matches_the_specification() {
        let f = id_float(id_of("torus"));
        assert_eq!(f, -1.549_436_2e30);
        let g = id_float(id_of("равнина"));
        assert!((g as f64 / -1.319_263_121_24e-25 - 1.0).abs() < 1e-7, "{g}");
        // Exponents 0 and 255 become 1 and 254: never zero, subnormal, inf or NaN.
        for h in [
            0u32,
            1,
            0x007f_ffff,
            0x8000_0001,
            0x7f80_0000,
            0x7fff_ffff,
            0xffff_ffff,
        ] {
            let v = f32::from_bits(hash_to_float_bits(h));
            assert!(v.is_normal(), "{h:08x} → {v}");
            assert_eq!(hash_to_float_bits(h) & 0x807f_ffff, h & 0x807f_ffff);
        }
        assert_eq!(hash_to_float_bits(0x3f80_0000), 0x3f80_0000);
    }

    #[test]
    fn key_is_seven_hex_digits_of_the_type_name_hash() {
        let h = murmur3_32(b"CryptoObject", 0);
        assert_eq!(Kind::Object.key(), format!("{h:08x}")[..7]);
        assert_eq!(Kind::Object.key().len(), 7);
        assert_ne!(Kind::Object.key(), Kind::Material.key());
    }

    #[test]
    fn ranks_sort_by_coverage_then_id_and_merge_by_count() {
        let mut a = IdCounts::default();
        for id in [7, 3, 7, 9, 3, 7] {
            a.add(id, 1);
        }
        a.rank();
        assert_eq!(a.entries(), &[(7, 3), (3, 2), (9, 1)]);
        let mut tie = IdCounts::default();
        tie.add(5, 2);
        tie.add(2, 2);
        tie.rank();
        assert_eq!(tie.entries(), &[(2, 2), (5, 2)]);
        // Two batches of 6 and 2 samples weigh by their counts.
        let mut b = IdCounts::default();
        b.add(9, 2);
        b.rank();
        a.merge(&b);
        assert_eq!(a.entries(), &[(7, 3), (9, 3), (3, 2)]);
        // Truncation keeps the top ranks; empty ranks are (0, 0).
        let r = a.ranked(4, 8);
        assert_eq!(r[0], (id_float(7), 3.0 / 8.0));
        assert_eq!(r[3], (0.0, 0.0));
    }

    #[test]
    fn counts_read_back_exactly_from_coverage() {
        for spp in [1u32, 3, 7, 255, 1000, 65_537, MAX_EXACT_SPP - 1] {
            for count in [0, 1, spp / 3, spp / 2 + 1, spp - 1, spp] {
                assert_eq!(count_of(coverage(count, spp), spp), count, "{count}/{spp}");
            }
        }
        let t = IdCounts::from_ranked(&[(id_float(5), 0.25), (0.0, 0.0)], 8);
        assert_eq!(t.entries(), &[(5, 2)]);
    }

    #[test]
    fn manifest_round_trips_as_json() {
        let m = Matte {
            kind: Kind::Object,
            manifest: BTreeMap::from([
                ("bunny".to_string(), id_of("bunny")),
                ("a \"quoted\" name".to_string(), id_of("a \"quoted\" name")),
            ]),
            pixels: Vec::new(),
        };
        let j = m.manifest_json();
        assert!(j.starts_with("{\"a \\\"quoted\\\" name\":\""), "{j}");
        assert_eq!(Matte::parse_manifest(&j), Some(m.manifest.clone()));
        assert_eq!(Matte::parse_manifest("{\"x\":\"12\"}"), None);
    }
}
