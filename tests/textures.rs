//! Textures end to end: glTF `baseColorTexture` / `emissiveTexture` from data URIs, external
//! files and GLB buffer views, samplers, `texCoord` sets, `KHR_texture_transform`; MTL
//! `map_Kd`; and the errors for missing or broken images.

use std::path::PathBuf;

use glam::{Vec2, Vec3};
use serde_json::json;
use snell::scene::texture::srgb_to_linear;
use snell::scene::{gltf, obj, LoadOptions, Scene};

#[path = "support/scratch.rs"]
mod scratch;

fn dir(name: &str) -> PathBuf {
    scratch::fresh(&format!("snell-textures-{name}"))
}

#[path = "support/images.rs"]
mod images;
use images::{base64, png, png_rgba};

/// A unit quad in the z = 0 plane facing +z, with two UV sets (set 1 = set 0 mirrored in u),
/// as one buffer: positions, normals, uv0, uv1, u16 indices.
fn quad_buffer() -> Vec<u8> {
    let mut b = Vec::new();
    let pos = [
        [-0.5f32, -0.5, 0.0],
        [0.5, -0.5, 0.0],
        [0.5, 0.5, 0.0],
        [-0.5, 0.5, 0.0],
    ];
    let uv0 = [[0.0f32, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]];
    for p in pos {
        p.iter().for_each(|x| b.extend_from_slice(&x.to_le_bytes()));
    }
    for _ in 0..4 {
        [0.0f32, 0.0, 1.0]
            .iter()
            .for_each(|x| b.extend_from_slice(&x.to_le_bytes()));
    }
    for t in uv0 {
        t.iter().for_each(|x| b.extend_from_slice(&x.to_le_bytes()));
    }
    for t in uv0 {
        [1.0 - t[0], t[1]]
            .iter()
            .for_each(|x| b.extend_from_slice(&x.to_le_bytes()));
    }
    for i in [0u16, 1, 2, 0, 2, 3] {
        b.extend_from_slice(&i.to_le_bytes());
    }
    b
}

/// A glTF document: the quad with `material`, `images`/`textures`/`samplers` as given, the
/// buffer as a data URI.
fn quad_gltf(
    mut material: serde_json::Value,
    images: serde_json::Value,
    samplers: serde_json::Value,
) -> String {
    // Pure Lambertian (no dielectric layer folded into the albedo), so texels read back as
    // they are.
    material["extensions"]["KHR_materials_specular"] = json!({ "specularFactor": 0.0 });
    let buf = quad_buffer();
    let n = buf.len();
    json!({
        "asset": { "version": "2.0" },
        "extensionsUsed": ["KHR_texture_transform", "KHR_materials_specular"],
        "scene": 0,
        "scenes": [{ "nodes": [0] }],
        "nodes": [{ "mesh": 0 }],
        "meshes": [{ "primitives": [{
            "attributes": { "POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2, "TEXCOORD_1": 3 },
            "indices": 4, "material": 0
        }]}],
        "materials": [material],
        "textures": [{ "source": 0, "sampler": 0 }],
        "images": images,
        "samplers": samplers,
        "buffers": [{ "byteLength": n, "uri": format!("data:application/octet-stream;base64,{}", base64(&buf)) }],
        "bufferViews": [
            { "buffer": 0, "byteOffset": 0, "byteLength": 48 },
            { "buffer": 0, "byteOffset": 48, "byteLength": 48 },
            { "buffer": 0, "byteOffset": 96, "byteLength": 32 },
            { "buffer": 0, "byteOffset": 128, "byteLength": 32 },
            { "buffer": 0, "byteOffset": 160, "byteLength": 12 }
        ],
        "accessors": [
            { "bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
              "min": [-0.5, -0.5, 0.0], "max": [0.5, 0.5, 0.0] },
            { "bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3" },
            { "bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2" },
            { "bufferView": 3, "componentType": 5126, "count": 4, "type": "VEC2" },
            { "bufferView": 4, "componentType": 5123, "count": 6, "type": "SCALAR" }
        ]
    })
    .to_string()
}

fn load_text(text: &str) -> snell::Result<Scene> {
    gltf::load_from_memory(
        "quad.gltf",
        text.as_bytes(),
        &|_| None,
        &LoadOptions::default(),
    )
}

/// 2×2 texture: red, green / blue, white (sRGB 255 and 0), as a data URI.
fn rgbw_uri() -> String {
    let p = png(2, 2, |x, y| match (x, y) {
        (0, 0) => [255, 0, 0],
        (1, 0) => [0, 255, 0],
        (0, 1) => [0, 0, 255],
        _ => [255, 255, 255],
    });
    format!("data:image/png;base64,{}", base64(&p))
}

fn albedo_at(s: &Scene, uv: Vec2) -> Vec3 {
    match s.bsdf_at(&s.materials[0], uv) {
        snell::scene::Bsdf::Diffuse { albedo } => albedo,
        b => panic!("not diffuse: {b:?}"),
    }
}

#[test]
fn base_colour_texture_multiplies_the_factor_with_nearest_and_clamp() {
    let text = quad_gltf(
        json!({ "pbrMetallicRoughness": {
            "baseColorFactor": [0.5, 1.0, 1.0, 1.0], "metallicFactor": 0.0,
            "baseColorTexture": { "index": 0 } } }),
        json!([{ "uri": rgbw_uri() }]),
        json!([{ "magFilter": 9728, "wrapS": 33071, "wrapT": 33071 }]),
    );
    let s = load_text(&text).unwrap();
    assert_eq!(s.textures.len(), 1);
    let m = &s.materials[0];
    assert!(m.textures.base_color.is_some() && m.textures.emission.is_none());
    assert!(s.spheres.is_empty(), "a textured quad stays a mesh");
    // v runs down the image: (0.25, 0.25) is the top-left texel.
    assert_eq!(
        albedo_at(&s, Vec2::new(0.25, 0.25)),
        Vec3::new(0.5, 0.0, 0.0)
    );
    assert_eq!(
        albedo_at(&s, Vec2::new(0.75, 0.25)),
        Vec3::new(0.0, 1.0, 0.0)
    );
    assert_eq!(
        albedo_at(&s, Vec2::new(0.25, 0.75)),
        Vec3::new(0.0, 0.0, 1.0)
    );
    // Clamp to edge: far outside is the nearest edge texel.
    assert_eq!(albedo_at(&s, Vec2::new(9.0, 9.0)), Vec3::new(0.5, 1.0, 1.0));
}

#[test]
fn texture_transform_and_second_uv_set() {
    // The transform's offset of half the image moves the lookup one texel column on:
    // u = 0.75 + 0.5 = 1.25 repeats to 0.25, the top-left (red) texel.
    let text = quad_gltf(
        json!({ "pbrMetallicRoughness": { "metallicFactor": 0.0,
            "baseColorTexture": { "index": 0, "texCoord": 1,
                "extensions": { "KHR_texture_transform": { "offset": [0.5, 0.0] } } } } }),
        json!([{ "uri": rgbw_uri() }]),
        json!([{ "magFilter": 9728 }]),
    );
    let s = load_text(&text).unwrap();
    // The mesh carries TEXCOORD_1 (the set the texture reads).
    assert_eq!(
        s.meshes[0].uvs[0],
        Vec2::new(1.0, 1.0),
        "vertex 0 of TEXCOORD_1"
    );
    assert_eq!(
        albedo_at(&s, Vec2::new(0.75, 0.25)),
        Vec3::new(1.0, 0.0, 0.0)
    );
}

#[test]
fn srgb_texels_are_decoded_after_bilinear_filtering() {
    let p = png(
        2,
        1,
        |x, _| if x == 0 { [0, 0, 0] } else { [128, 128, 128] },
    );
    let text = quad_gltf(
        json!({ "pbrMetallicRoughness": { "metallicFactor": 0.0,
            "baseColorTexture": { "index": 0 } } }),
        json!([{ "uri": format!("data:image/png;base64,{}", base64(&p)) }]),
        json!([{}]),
    );
    let s = load_text(&text).unwrap();
    let lin = srgb_to_linear(128.0 / 255.0);
    assert!((albedo_at(&s, Vec2::new(0.75, 0.5)).x - lin).abs() < 1e-6);
    // Halfway between the texel centres: 8-bit texels blend encoded and decode after, as
    // Cycles does (darker than the mean of the linear values).
    let mid = srgb_to_linear(0.5 * 128.0 / 255.0);
    assert!((albedo_at(&s, Vec2::new(0.5, 0.5)).x - mid).abs() < 1e-6);
    assert!(mid < lin / 2.0);
}

#[test]
fn emissive_texture_renders_exactly_where_the_camera_looks() {
    // An emissive quad filling the view, texture a constant sRGB 128: every pixel is
    // emissiveFactor × strength × linear(128/255).
    let p = png(1, 1, |_, _| [128, 128, 128]);
    let text = quad_gltf(
        json!({ "emissiveFactor": [1.0, 0.5, 0.25],
            "emissiveTexture": { "index": 0 },
            "pbrMetallicRoughness": { "baseColorFactor": [0.0, 0.0, 0.0, 1.0] } }),
        json!([{ "uri": format!("data:image/png;base64,{}", base64(&p)) }]),
        json!([{}]),
    );
    let d = dir("emissive");
    let scene = d.join("quad.gltf");
    std::fs::write(&scene, text).unwrap();
    let out = d.join("out.exr");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_snell"))
        .arg("render")
        .arg(&scene)
        .arg("-o")
        .arg(&out)
        .args([
            "--width",
            "8",
            "--height",
            "8",
            "--spp",
            "4",
            "--integrator",
            "whitted",
            "--quiet",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (w, h, px) = snell::compare::read_rgb_exr(&out).unwrap();
    let lin = srgb_to_linear(128.0 / 255.0);
    // The automatic camera frames the quad's bounding sphere: the centre pixels see the quad.
    let c = px[(h / 2 * w + w / 2) as usize];
    for (got, want) in c.iter().zip([lin, 0.5 * lin, 0.25 * lin]) {
        assert!((got - want).abs() < 1e-5, "centre pixel {c:?}, want {want}");
    }
}

#[test]
fn external_image_and_errors_name_the_element() {
    let d = dir("external");
    std::fs::write(d.join("tex.png"), png(1, 1, |_, _| [255, 255, 255])).unwrap();
    std::fs::write(d.join("broken.png"), b"\x89PNG\r\n\x1a\nnot really").unwrap();
    let mat = json!({ "pbrMetallicRoughness": { "metallicFactor": 0.0,
        "baseColorTexture": { "index": 0 } } });
    for (uri, ok) in [
        ("tex.png", true),
        ("absent.png", false),
        ("broken.png", false),
    ] {
        let path = d.join(format!("{uri}.gltf"));
        std::fs::write(
            &path,
            quad_gltf(mat.clone(), json!([{ "uri": uri }]), json!([{}])),
        )
        .unwrap();
        let r = gltf::load(&path, &LoadOptions::default());
        if ok {
            let s = r.unwrap();
            assert_eq!(s.textures[0].width, 1);
        } else {
            let e = r.unwrap_err();
            let msg = e.to_string();
            assert!(e.is_bad_input(), "{msg}");
            assert!(msg.contains("images[0]") && msg.contains(uri), "{msg}");
            assert_eq!(msg.lines().count(), 1, "{msg}");
        }
    }
}

#[test]
fn glb_embedded_image_from_a_buffer_view() {
    // Rebuild the document as GLB with the image appended to the binary chunk.
    let img = png(1, 1, |_, _| [0, 255, 0]);
    let mut bin = quad_buffer();
    let img_offset = bin.len();
    bin.extend_from_slice(&img);
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let mut doc: serde_json::Value = serde_json::from_str(&quad_gltf(
        json!({ "pbrMetallicRoughness": { "metallicFactor": 0.0,
            "baseColorTexture": { "index": 0 } } }),
        json!([{ "bufferView": 5, "mimeType": "image/png" }]),
        json!([{}]),
    ))
    .unwrap();
    doc["buffers"] = json!([{ "byteLength": bin.len() }]);
    doc["bufferViews"]
        .as_array_mut()
        .unwrap()
        .push(json!({ "buffer": 0, "byteOffset": img_offset, "byteLength": img.len() }));
    let mut text = doc.to_string().into_bytes();
    while !text.len().is_multiple_of(4) {
        text.push(b' ');
    }
    let mut glb = Vec::new();
    let total = 12 + 8 + text.len() + 8 + bin.len();
    glb.extend_from_slice(b"glTF");
    glb.extend_from_slice(&2u32.to_le_bytes());
    glb.extend_from_slice(&(total as u32).to_le_bytes());
    glb.extend_from_slice(&(text.len() as u32).to_le_bytes());
    glb.extend_from_slice(b"JSON");
    glb.extend_from_slice(&text);
    glb.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    glb.extend_from_slice(b"BIN\0");
    glb.extend_from_slice(&bin);
    let s = gltf::load_from_memory("quad.glb", &glb, &|_| None, &LoadOptions::default()).unwrap();
    assert_eq!(albedo_at(&s, Vec2::new(0.5, 0.5)), Vec3::new(0.0, 1.0, 0.0));
}

#[test]
fn mtl_map_kd_with_options_and_missing_files() {
    let d = dir("mtl");
    // 1×2 image: top row red, bottom row blue.
    std::fs::write(
        d.join("t.png"),
        png(1, 2, |_, y| if y == 0 { [255, 0, 0] } else { [0, 0, 255] }),
    )
    .unwrap();
    let obj = "mtllib s.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl a\nf 1/1 2/2 3/3\n";
    std::fs::write(d.join("s.obj"), obj).unwrap();
    // Blender writes map_Kd without Kd: the texture alone gives the colour.
    std::fs::write(d.join("s.mtl"), "newmtl a\nmap_Kd -clamp on t.png\n").unwrap();
    let s = obj::load(&d.join("s.obj"), &LoadOptions::default()).unwrap();
    let m = &s.materials[0];
    assert!(m.textures.base_color.is_some());
    // OBJ's v runs up: vt v = 1 is the top of the image (red), v = 0 the bottom (blue).
    let mesh = &s.meshes[0];
    let top = mesh.uvs.iter().find(|uv| uv.y < 0.5).copied().unwrap();
    let bottom = mesh.uvs.iter().find(|uv| uv.y > 0.5).copied().unwrap();
    assert_eq!(albedo_at(&s, top), Vec3::new(1.0, 0.0, 0.0));
    assert_eq!(albedo_at(&s, bottom), Vec3::new(0.0, 0.0, 1.0));

    std::fs::write(d.join("s.mtl"), "newmtl a\nKd 1 1 1\nmap_Kd gone.png\n").unwrap();
    let e = obj::load(&d.join("s.obj"), &LoadOptions::default()).unwrap_err();
    let msg = e.to_string();
    assert!(
        e.is_bad_input() && msg.contains("line 3") && msg.contains("gone.png"),
        "{msg}"
    );
}

/// Each image is read and decoded once at load time: the decode that checks it is the one the
/// material samples. Images nothing samples (an unused glTF image, an MTL `bump`) are still
/// read, and still refused when broken.
#[test]
fn each_image_is_read_once_and_unsampled_ones_are_still_checked() {
    use std::cell::RefCell;
    use std::collections::HashMap;
    use std::path::Path;
    let red = png(1, 1, |_, _| [255, 0, 0]);
    let reads: RefCell<HashMap<String, usize>> = RefCell::default();
    let count = |name: &str| *reads.borrow_mut().entry(name.to_string()).or_default() += 1;

    // glTF: images[0] is sampled, images[1] is not.
    let mat = json!({ "pbrMetallicRoughness": { "metallicFactor": 0.0,
        "baseColorTexture": { "index": 0 } } });
    let images = json!([{ "uri": "tex.png" }, { "uri": "unused.png" }]);
    let text = quad_gltf(mat, images, json!([{}]));
    let load = |unused: Vec<u8>| {
        reads.borrow_mut().clear();
        gltf::load_from_memory(
            "quad.gltf",
            text.as_bytes(),
            &|u: &str| {
                count(u);
                match u {
                    "tex.png" => Some(red.clone()),
                    "unused.png" => Some(unused.clone()),
                    _ => None,
                }
            },
            &LoadOptions::default(),
        )
    };
    let s = load(red.clone()).unwrap();
    assert_eq!(s.textures.len(), 1, "only the sampled image is kept");
    assert_eq!(albedo_at(&s, Vec2::splat(0.5)), Vec3::new(1.0, 0.0, 0.0));
    assert_eq!(reads.borrow()["tex.png"], 1);
    assert_eq!(reads.borrow()["unused.png"], 1);
    let e = load(b"\x89PNG\r\n\x1a\nbroken".to_vec())
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("quad.gltf: images[1]: 'unused.png': unreadable Png image"),
        "{e}"
    );

    // OBJ from memory: the map_Kd texture comes from the library's reader, once.
    let obj = "mtllib s.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl a\nf 1/1 2/2 3/3\n";
    let load = |bump: Vec<u8>| {
        reads.borrow_mut().clear();
        obj::load_from_memory(
            Path::new("s.obj"),
            obj.as_bytes(),
            &|p: &Path| {
                let name = p.to_string_lossy().into_owned();
                count(&name);
                match name.as_str() {
                    "s.mtl" => Ok(b"newmtl a\nmap_Kd t.png\nbump b.png\n".to_vec()),
                    "t.png" => Ok(red.clone()),
                    "b.png" => Ok(bump.clone()),
                    _ => Err(std::io::ErrorKind::NotFound.into()),
                }
            },
            &LoadOptions::default(),
        )
    };
    let s = load(red.clone()).unwrap();
    assert_eq!(s.textures.len(), 1, "the bump map is checked, not kept");
    let uv = s.meshes[0].uvs[0];
    assert_eq!(albedo_at(&s, uv), Vec3::new(1.0, 0.0, 0.0));
    assert_eq!(reads.borrow()["t.png"], 1);
    assert_eq!(reads.borrow()["b.png"], 1);
    let e = load(b"\xff\xd8\xff\xe0 not really".to_vec())
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("s.mtl: line 3: texture file 'b.png': unreadable Jpeg image"),
        "{e}"
    );
}

/// `metallicRoughnessTexture` is read as data (no sRGB decoding): G scales the roughness, B
/// the metalness, so one material is a rough metal on some texels and a non-metal on others.
#[test]
fn metallic_roughness_texture_switches_metal_and_scales_roughness_as_data() {
    // Left column: B 255 (metal), G 128 (roughness ≈ 0.5 × factor); right: B 0 (non-metal).
    let p = png(2, 1, |x, _| if x == 0 { [0, 128, 255] } else { [0, 64, 0] });
    let uri = format!("data:image/png;base64,{}", base64(&p));
    let text = quad_gltf(
        json!({ "pbrMetallicRoughness": {
            "baseColorFactor": [0.9, 0.6, 0.3, 1.0], "metallicFactor": 1.0, "roughnessFactor": 0.8,
            "metallicRoughnessTexture": { "index": 0 } } }),
        json!([{ "uri": uri }]),
        json!([{ "magFilter": 9728 }]),
    );
    let s = load_text(&text).expect("loads");
    let m = &s.materials[0];
    assert!(m.pbr.is_some() && m.textures.roughness.is_some() && m.textures.metallic.is_some());
    assert!(
        !m.notes
            .iter()
            .any(|n| n.contains("metallicRoughnessTexture")),
        "{:?}",
        m.notes
    );
    match s.bsdf_at(m, Vec2::new(0.25, 0.5)) {
        snell::scene::Bsdf::Conductor(snell::scene::Metal { f0, roughness, .. }) => {
            assert!((f0 - Vec3::new(0.9, 0.6, 0.3)).abs().max_element() < 1e-6);
            // Data, not colour: 128/255 × 0.8, where sRGB decoding would give 0.17.
            assert!(
                (roughness - 0.8 * 128.0 / 255.0).abs() < 1e-4,
                "{roughness}"
            );
        }
        b => panic!("expected a rough metal, got {b:?}"),
    }
    match s.bsdf_at(m, Vec2::new(0.75, 0.5)) {
        snell::scene::Bsdf::Diffuse { albedo } => {
            assert!((albedo - Vec3::new(0.9, 0.6, 0.3)).abs().max_element() < 1e-6)
        }
        b => panic!("expected the non-metal (specularFactor 0: Lambertian), got {b:?}"),
    }
}

/// `transmissionTexture` is read as data: R multiplies the transmission factor, so one
/// material is glass on some texels and opaque on others.
#[test]
fn transmission_texture_switches_glass_per_texel() {
    let p = png(2, 1, |x, _| if x == 0 { [255, 0, 0] } else { [0, 0, 0] });
    let uri = format!("data:image/png;base64,{}", base64(&p));
    let mut material = json!({ "pbrMetallicRoughness": {
        "baseColorFactor": [0.9, 0.8, 0.7, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.0 } });
    material["extensions"]["KHR_materials_transmission"] =
        json!({ "transmissionFactor": 1.0, "transmissionTexture": { "index": 0 } });
    let text = quad_gltf(
        material,
        json!([{ "uri": uri }]),
        json!([{ "magFilter": 9728 }]),
    );
    let s = load_text(&text).expect("loads");
    let m = &s.materials[0];
    assert!(m.textures.transmission.is_some() && m.pbr.is_some());
    assert!(
        !m.notes.iter().any(|n| n.contains("transmissionTexture")),
        "{:?}",
        m.notes
    );
    assert!(matches!(
        s.bsdf_at(m, Vec2::new(0.25, 0.5)),
        snell::scene::Bsdf::Dielectric { .. }
    ));
    assert!(matches!(
        s.bsdf_at(m, Vec2::new(0.75, 0.5)),
        snell::scene::Bsdf::Diffuse { .. }
    ));
}

/// `quad_gltf` with `KHR_materials_specular` set as given (the helper makes it 0).
fn with_specular(text: &str, specular: serde_json::Value) -> String {
    let mut v: serde_json::Value = serde_json::from_str(text).unwrap();
    v["materials"][0]["extensions"]["KHR_materials_specular"] = specular;
    v.to_string()
}

/// `specularTexture` is data read from A, `specularColorTexture` a colour (sRGB): both scale
/// their factors per texel, and a texel with specular 0 is pure Lambertian.
#[test]
fn specular_textures_scale_the_layer_per_texel() {
    // Left: A 255, colour (255, 128, 0); right: A 0.
    let p = png_rgba(2, 1, |x, _| {
        if x == 0 {
            [255, 128, 0, 255]
        } else {
            [255, 128, 0, 0]
        }
    });
    let uri = format!("data:image/png;base64,{}", base64(&p));
    let text = quad_gltf(
        json!({ "pbrMetallicRoughness": {
            "baseColorFactor": [0.5, 0.5, 0.5, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.4 } }),
        json!([{ "uri": uri }]),
        json!([{ "magFilter": 9728 }]),
    );
    let text = with_specular(
        &text,
        json!({ "specularFactor": 0.8, "specularTexture": { "index": 0 },
                "specularColorFactor": [1.0, 1.0, 0.5], "specularColorTexture": { "index": 0 } }),
    );
    let s = load_text(&text).expect("loads");
    let m = &s.materials[0];
    let t = &m.textures;
    assert_eq!(
        t.specular.map(|c| c.channel),
        Some(snell::scene::Channel::A)
    );
    assert!(t.specular_color.is_some() && m.pbr.is_some(), "{t:?}");
    assert!(
        !s.warnings.iter().any(|w| w.contains("specular")),
        "{:?}",
        s.warnings
    );
    match s.bsdf_at(m, Vec2::new(0.25, 0.5)) {
        snell::scene::Bsdf::Layered(snell::scene::NonMetal {
            specular,
            specular_color,
            ..
        }) => {
            assert!((specular - 0.8).abs() < 1e-6, "{specular}");
            let expect =
                Vec3::new(1.0, srgb_to_linear(128.0 / 255.0), 0.0) * Vec3::new(1.0, 1.0, 0.5);
            assert!(
                (specular_color - expect).abs().max_element() < 1e-5,
                "{specular_color} vs {expect}"
            );
        }
        b => panic!("expected the layered non-metal, got {b:?}"),
    }
    assert!(matches!(
        s.bsdf_at(m, Vec2::new(0.75, 0.5)),
        snell::scene::Bsdf::Diffuse { .. }
    ));
}

/// `KHR_materials_clearcoat`'s textures: `clearcoatTexture` R scales the weight,
/// `clearcoatRoughnessTexture` G the roughness (both data), `clearcoatNormalTexture` is the
/// coat's own normal map with its `scale`, and `KHR_texture_transform` applies on each, as on
/// `normalTexture`.
#[test]
fn clearcoat_textures_and_normal_are_bound() {
    let p = png(
        2,
        1,
        |x, _| if x == 0 { [255, 128, 0] } else { [0, 255, 0] },
    );
    let uri = format!("data:image/png;base64,{}", base64(&p));
    let transform = json!({ "KHR_texture_transform": { "scale": [2.0, 2.0] } });
    let mut material = json!({
        "pbrMetallicRoughness": {
            "baseColorFactor": [0.8, 0.1, 0.1, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.5 },
        "normalTexture": { "index": 0, "scale": 0.5, "extensions": transform },
    });
    material["extensions"]["KHR_materials_clearcoat"] = json!({
        "clearcoatFactor": 1.0, "clearcoatTexture": { "index": 0 },
        "clearcoatRoughnessFactor": 0.6, "clearcoatRoughnessTexture": { "index": 0 },
        "clearcoatNormalTexture": { "index": 0, "scale": 0.25, "extensions": transform },
    });
    let text = quad_gltf(
        material,
        json!([{ "uri": uri }]),
        json!([{ "magFilter": 9728 }]),
    );
    let text = with_specular(&text, json!({ "specularFactor": 1.0 }));
    let s = load_text(&text).expect("loads");
    let m = &s.materials[0];
    let t = &m.textures;
    assert!(
        m.notes.iter().all(|n| !n.contains("not supported")),
        "{:?}",
        m.notes
    );
    assert_eq!(t.coat.map(|c| c.channel), Some(snell::scene::Channel::R));
    assert_eq!(
        t.coat_roughness.map(|c| c.channel),
        Some(snell::scene::Channel::G)
    );
    let scaled = [Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.0, 2.0, 0.0)];
    let (n, cn) = (t.normal.unwrap(), t.coat_normal.unwrap());
    assert_eq!((n.scale, n.r.transform), (0.5, scaled));
    assert_eq!((cn.scale, cn.r.transform), (0.25, scaled));
    // The coat's weight and roughness per texel (data: 128 reads 128/255).
    let coat_at = |u: f32| match s.bsdf_at(m, Vec2::new(u, 0.5)) {
        snell::scene::Bsdf::Layered(snell::scene::NonMetal { coat, .. }) => coat,
        b => panic!("expected the layered non-metal, got {b:?}"),
    };
    let left = coat_at(0.25);
    assert_eq!(left.weight, 1.0);
    assert!(
        (left.roughness - 0.6 * 128.0 / 255.0).abs() < 1e-6,
        "{left:?}"
    );
    // R 0: no coat there.
    assert!(!coat_at(0.75).is_some());
}
