//! glTF 2.0 loader: `.gltf` (external or `data:` buffers) and `.glb`, fed into a [`SceneBuilder`].
//!
//! The stages run in the order of [`load_bytes`], each in its own module: `container` (GLB,
//! JSON, version, `extensionsRequired`, schema validation), `buffers` (buffers and URIs),
//! `images` (decoded before the walk), then the walk of `nodes` (f64 transforms, cameras), which
//! builds `meshes` (through `accessors`, bounds-checked) with their `materials`, and `lights`.
//! This module holds what they share: the read-only [`Ctx`] and the walk's [`State`].
//!
//! The `gltf` crate provides the JSON types and most of the schema validation; accessors are
//! decoded here instead (see `accessors`).

mod accessors;
mod buffers;
mod container;
mod images;
mod lights;
mod materials;
mod meshes;
mod nodes;

use std::borrow::Cow;
use std::collections::{HashMap, HashSet};
use std::path::Path;
use std::sync::Arc;

use buffers::load_buffers;
use container::{check_extensions, check_version, parse_container, precheck, validate};
use images::decode_images;
use nodes::{precise_node_transforms, walk, PreciseTrs};

use super::builder::LocalMesh;
use super::{LoadOptions, Scene, SceneBuilder, Texture};
use crate::{Error, Result};

/// Extensions snell can honour when a file lists them in `extensionsRequired`.
pub const SUPPORTED_EXTENSIONS: &[&str] = &[
    "KHR_lights_punctual",
    "KHR_materials_transmission",
    "KHR_materials_ior",
    "KHR_materials_emissive_strength",
    "KHR_materials_specular",
    "KHR_materials_volume",
    "KHR_materials_clearcoat",
    "KHR_texture_transform",
    "EXT_mesh_gpu_instancing",
    // Metadata (authorship, licences): nothing to render.
    "KHR_xmp",
    "KHR_xmp_json_ld",
];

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
}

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
    /// Builder texture of each (image, read as data) use.
    images: HashMap<(usize, bool), u32>,
    /// The images materials sample, decoded by [`decode_images`] (indexed like `images`; `None`
    /// for the others, for an unsupported format, and once moved into the builder).
    textures: Vec<Option<Texture>>,
    camera_names: HashSet<String>,
    counts: Counts,
}

impl State {
    fn report_counts(&mut self, ctx: &Ctx) {
        let c = &self.counts;
        let findings = [
            (
                c.no_normals,
                "primitive(s) without NORMAL: shaded with flat geometric normals",
            ),
            (
                c.bad_normals,
                "primitive(s) with zero-length normals: shaded with flat geometric normals",
            ),
            (
                c.bad_uvs,
                "primitive(s) with non-finite texture coordinates: dropped",
            ),
            (
                c.missing_uv_sets,
                "primitive(s) lack the TEXCOORD set their material's texture uses: textured \
                 with the colour at uv (0, 0)",
            ),
            (
                c.non_triangles,
                "point/line primitive(s) skipped (snell renders triangles only)",
            ),
            (
                c.leftover_indices,
                "primitive(s) with an index count that is not a multiple of 3: trailing \
                 indices ignored",
            ),
            (
                c.skinned,
                "skinned node(s): skins are not supported, rendered with the node transform",
            ),
            (
                c.morphed,
                "mesh(es) with morph targets: rendered as the base shape",
            ),
            (
                c.ranged_lights,
                "light(s) with a range: ignored (lights fall off with the inverse square)",
            ),
            (
                ctx.doc.as_json().animations.len(),
                "animation(s) ignored: the scene is rendered in its rest pose",
            ),
        ];
        for (count, what) in findings {
            if count > 0 {
                self.builder.warn(format!("{count} {what}"));
            }
        }
    }
}
