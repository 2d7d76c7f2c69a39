//! glTF `normalTexture`: the file's `TANGENT` or MikkTSpace tangents, the texture bound as data
//! with its `scale`, and the shading normal it gives at a hit (tangent +x = +u, +y = up the
//! image), through the loader, the BVH and the integrators' [`normal_mapped`].

use glam::{Vec2, Vec3};
use serde_json::json;
use snell::accel::{Accel, Ray};
use snell::integrator::{bent_normal, normal_mapped, Context, IntegratorKind};
use snell::render::{self, RenderOptions, Setup};
use snell::scene::{gltf, Camera, Light, LoadOptions, Scene};

#[path = "support/images.rs"]
mod images;
use images::{base64, png};

/// A unit quad in z = 0 facing +z (u along +x, v down the image = along −y), optionally with
/// a `TANGENT` of `tangent` at every vertex; `material` with a 1×1 normal texture of `texel`.
fn quad(material: serde_json::Value, texel: [u8; 3], tangent: Option<[f32; 4]>) -> String {
    let mut b = Vec::new();
    let put =
        |b: &mut Vec<u8>, v: &[f32]| v.iter().for_each(|x| b.extend_from_slice(&x.to_le_bytes()));
    for p in [
        [-0.5f32, -0.5, 0.0],
        [0.5, -0.5, 0.0],
        [0.5, 0.5, 0.0],
        [-0.5, 0.5, 0.0],
    ] {
        put(&mut b, &p);
    }
    for _ in 0..4 {
        put(&mut b, &[0.0, 0.0, 1.0]);
    }
    for t in [[0.0f32, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]] {
        put(&mut b, &t);
    }
    for i in [0u16, 1, 2, 0, 2, 3] {
        b.extend_from_slice(&i.to_le_bytes());
    }
    let mut attributes = json!({ "POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2 });
    let mut views = vec![
        json!({ "buffer": 0, "byteOffset": 0, "byteLength": 48 }),
        json!({ "buffer": 0, "byteOffset": 48, "byteLength": 48 }),
        json!({ "buffer": 0, "byteOffset": 96, "byteLength": 32 }),
        json!({ "buffer": 0, "byteOffset": 128, "byteLength": 12 }),
    ];
    let mut accessors = vec![
        json!({ "bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
              "min": [-0.5, -0.5, 0.0], "max": [0.5, 0.5, 0.0] }),
        json!({ "bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3" }),
        json!({ "bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2" }),
        json!({ "bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR" }),
    ];
    if let Some(t) = tangent {
        b.extend_from_slice(&[0; 4]);
        let off = b.len();
        for _ in 0..4 {
            put(&mut b, &t);
        }
        views.push(json!({ "buffer": 0, "byteOffset": off, "byteLength": 64 }));
        accessors
            .push(json!({ "bufferView": 4, "componentType": 5126, "count": 4, "type": "VEC4" }));
        attributes["TANGENT"] = json!(4);
    }
    let mut material = material;
    material["extensions"]["KHR_materials_specular"] = json!({ "specularFactor": 0.0 });
    let img = png(1, 1, |_, _| texel);
    json!({
        "asset": { "version": "2.0" },
        "extensionsUsed": ["KHR_materials_specular"],
        "scene": 0,
        "scenes": [{ "nodes": [0] }],
        "nodes": [{ "mesh": 0 }],
        "meshes": [{ "primitives": [{ "attributes": attributes, "indices": 3, "material": 0 }]}],
        "materials": [material],
        "textures": [{ "source": 0 }],
        "images": [{ "uri": format!("data:image/png;base64,{}", base64(&img)) }],
        "buffers": [{ "byteLength": b.len(),
            "uri": format!("data:application/octet-stream;base64,{}", base64(&b)) }],
        "bufferViews": views,
        "accessors": accessors,
    })
    .to_string()
}

fn load(text: &str) -> Scene {
    gltf::load_from_memory(
        "quad.gltf",
        text.as_bytes(),
        &|_| None,
        &LoadOptions::default(),
    )
    .unwrap()
}

fn mapped(texel: [u8; 3], scale: Option<f32>) -> Scene {
    let mut nt = json!({ "index": 0 });
    if let Some(s) = scale {
        nt["scale"] = json!(s);
    }
    load(&quad(json!({ "normalTexture": nt }), texel, None))
}

/// The raw and the view-corrected shading normal where a ray from `o` along `d` hits.
fn normals_at(scene: &Scene, o: Vec3, d: Vec3) -> (Vec3, Vec3, Vec3) {
    let accel = Accel::build(scene);
    let ctx = Context::new(&accel, IntegratorKind::Path, 4);
    let hit = accel
        .intersect(&Ray::new(o, d.normalize()))
        .expect("the ray hits the quad");
    let m = &scene.materials[hit.material as usize];
    let map = m
        .textures
        .normal
        .as_ref()
        .expect("a normal-mapped material");
    let raw = bent_normal(scene, map, &hit).unwrap_or(hit.ns);
    let mut bent = hit;
    normal_mapped(&ctx, ctx.features, m, &mut bent, d.normalize());
    (hit.ns, raw, bent.ns)
}

#[test]
fn tangent_attribute_is_read_and_normal_texture_bound_as_data_with_scale() {
    let text = quad(
        json!({ "normalTexture": { "index": 0, "scale": 0.5 } }),
        [128, 128, 255],
        Some([0.0, 1.0, 0.0, -1.0]),
    );
    let s = load(&text);
    let mesh = &s.meshes[0];
    assert_eq!(mesh.tangents.len(), 4);
    for t in &mesh.tangents {
        assert!(
            (t.truncate() - Vec3::Y).length() < 1e-6 && t.w == -1.0,
            "{t}"
        );
    }
    let tex = &s.materials[0].textures;
    let map = tex.normal.expect("a normal map");
    assert_eq!(map.scale, 0.5);
    // Data, not sRGB: 128 reads 128/255.
    let t = &s.textures[map.r.texture as usize];
    let v = t.sample(&map.r, Vec2::splat(0.5));
    assert!((v.x - 128.0 / 255.0).abs() < 1e-6, "{v}");
    assert!(
        !s.warnings.iter().any(|w| w.contains("normalTexture")),
        "{:?}",
        s.warnings
    );
    // A TANGENT that is no VEC4 is refused, naming the accessor.
    let bad = text.replace(
        r#""componentType":5126,"count":4,"type":"VEC4""#,
        r#""componentType":5126,"count":4,"type":"VEC3""#,
    );
    assert_ne!(bad, text);
    let e = gltf::load_from_memory(
        "quad.gltf",
        bad.as_bytes(),
        &|_| None,
        &LoadOptions::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("TANGENT") && e.contains("accessor 4"), "{e}");
}

#[test]
fn mikktspace_tangents_are_generated_when_the_file_has_none() {
    let s = mapped([128, 128, 255], None);
    let mesh = &s.meshes[0];
    assert_eq!(mesh.tangents.len(), mesh.positions.len());
    assert_eq!(s.materials[0].textures.normal.map(|n| n.scale), Some(1.0));
    for (t, n) in mesh.tangents.iter().zip(&mesh.normals) {
        assert!(t.truncate().dot(*n).abs() < 1e-5, "{t} ⟂ {n}");
        assert!((t.truncate() - Vec3::X).length() < 1e-5, "{t} along +u");
        assert_eq!(t.w, 1.0, "bitangent up the image");
    }
    // Without a normal texture no tangents are made.
    let plain = load(&quad(json!({}), [128, 128, 255], None));
    assert!(plain.meshes[0].tangents.is_empty());
}

#[test]
fn a_flat_map_leaves_the_normal_and_a_tilted_one_bends_it_in_tangent_space() {
    let o = Vec3::new(0.1, 0.2, 2.0);
    let d = -o + Vec3::new(0.1, 0.1, 0.0);
    let (ns, raw, fixed) = normals_at(&mapped([128, 128, 255], None), o, d);
    assert!((ns - Vec3::Z).length() < 1e-6);
    // 128/255 is 0.004 off 0.5: a flat map tilts by less than 0.5°.
    assert!(
        (raw - Vec3::Z).length() < 1e-2 && fixed == raw,
        "{raw} {fixed}"
    );

    // +x in the texture = +u = world +x; +y = up the image = world +y (v runs along −y).
    let (_, raw, _) = normals_at(&mapped([255, 128, 128], None), o, d);
    assert!(raw.x > 0.7 && raw.y.abs() < 0.01, "{raw}");
    let (_, raw, _) = normals_at(&mapped([128, 255, 128], None), o, d);
    assert!(raw.y > 0.7 && raw.x.abs() < 0.01, "{raw}");
    // scale multiplies x and y: 0 flattens any map.
    let (_, raw, _) = normals_at(&mapped([255, 128, 200], Some(0.0)), o, d);
    assert!((raw - Vec3::Z).length() < 1e-6, "{raw}");
    let (_, half, _) = normals_at(&mapped([255, 128, 200], Some(0.5)), o, d);
    let (_, full, _) = normals_at(&mapped([255, 128, 200], None), o, d);
    let slope = |n: Vec3| n.x / n.z;
    assert!(
        (slope(half) * 2.0 - slope(full)).abs() < 1e-4,
        "{half} {full}"
    );
}

/// Renders the quad under a point light: a flat normal map renders as the unmapped quad.
#[test]
fn a_flat_normal_map_renders_like_no_map() {
    let render_of = |mut scene: Scene| {
        scene.lights.push(Light::Point {
            position: Vec3::new(0.3, 0.4, 1.5),
            intensity: Vec3::splat(2.0),
        });
        let setup = Setup {
            camera: Camera {
                name: "cam".into(),
                position: Vec3::new(0.0, -0.6, 1.6),
                forward: Vec3::new(0.0, 0.6, -1.6).normalize(),
                up: Vec3::new(0.0, 1.6, 0.6).normalize(),
                yfov: 0.7,
                aspect: None,
            },
            scene,
            width: 16,
            height: 16,
            spp: 4,
            integrator: IntegratorKind::Path,
            max_depth: 4,
            seed: 3,
            sampler: Default::default(),
        };
        render::render(&setup, &RenderOptions::default()).unwrap().0
    };
    let flat = render_of(mapped([128, 128, 255], None));
    let none = render_of(load(&quad(json!({}), [128, 128, 255], None)));
    let (mut sum, mut diff) = (0.0f64, 0.0f64);
    for (a, b) in flat.beauty.iter().zip(&none.beauty) {
        for k in 0..3 {
            sum += b[k] as f64;
            diff += (a[k] - b[k]).abs() as f64;
        }
    }
    assert!(sum > 0.0);
    assert!(diff / sum < 0.01, "relative difference {}", diff / sum);
}
