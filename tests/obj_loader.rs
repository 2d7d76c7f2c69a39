//! Tests of the OBJ + MTL loader (`snell::scene::obj::load`): small files written by each test,
//! the Cornell boxes in `../shared/scenes`, and the project's own `models/room.obj`.

use std::path::{Path, PathBuf};

use glam::{DVec3, Vec3};
use snell::scene::{obj, spheres, Bsdf, LoadOptions, Material, Metal, NonMetal, Scene};

#[path = "support/scratch.rs"]
mod scratch;

/// A fresh directory for one test's files.
fn temp_dir(test: &str) -> PathBuf {
    scratch::fresh(&format!("snell-obj-{test}"))
}

/// Writes `scene.obj` (and `scene.mtl` when given) and returns the OBJ path.
fn write(test: &str, obj_text: &str, mtl_text: Option<&str>) -> PathBuf {
    let dir = temp_dir(test);
    if let Some(m) = mtl_text {
        std::fs::write(dir.join("scene.mtl"), m).unwrap();
    }
    let p = dir.join("scene.obj");
    std::fs::write(&p, obj_text).unwrap();
    p
}

fn load(p: &Path) -> Scene {
    obj::load(p, &LoadOptions::default())
        .unwrap_or_else(|e| panic!("loading {} failed: {e}", p.display()))
}

fn material<'a>(s: &'a Scene, name: &str) -> &'a Material {
    s.materials
        .iter()
        .find(|m| m.name == name)
        .unwrap_or_else(|| panic!("no material '{name}' in {:?}", names(s)))
}

fn names(s: &Scene) -> Vec<&str> {
    s.materials.iter().map(|m| m.name.as_str()).collect()
}

fn has_warning(s: &Scene, needle: &str) -> bool {
    s.warnings.iter().any(|w| w.contains(needle))
}

fn close(a: Vec3, b: Vec3) -> bool {
    (a - b).abs().max_element() < 1e-5
}

/// One triangle per material, each after its `usemtl`.
fn obj_with_materials(mats: &[&str]) -> String {
    let mut s = String::from("mtllib scene.mtl\n");
    for (i, m) in mats.iter().enumerate() {
        let x = i as f32 * 2.0;
        s += &format!(
            "o obj_{m}\nv {x} 0 0\nv {} 0 0\nv {x} 1 0\nusemtl {m}\nf -3 -2 -1\n",
            x + 1.0
        );
    }
    s
}

#[test]
fn classic_mtl_maps_illum_to_diffuse_mirror_and_glass() {
    let mtl = "\
newmtl plastic
Kd 0.5 0.4 0.3
Ks 0.7 0.7 0.7
Ns 32
illum 2

newmtl chrome
Kd 0.1 0.1 0.1
Ks 0.9 0.8 0.7
illum 3

newmtl fresnel_mirror
Ks 0.95
illum 5

newmtl glass
Kd 0 0 0
Ni 1.33
Tf 0.9 1 0.8
illum 7

newmtl clear
Ni 1.5
illum 4

newmtl lamp
Kd 0.78 0.78 0.78
Ke 17 12 4
illum 2
";
    let p = write(
        "classic",
        &obj_with_materials(&[
            "plastic",
            "chrome",
            "fresnel_mirror",
            "glass",
            "clear",
            "lamp",
        ]),
        Some(mtl),
    );
    let s = load(&p);
    assert_eq!(s.meshes.len(), 6);

    // As Blender's OBJ importer reads it: Specular IOR Level = mean Ks (glTF's factor is
    // twice that), roughness = 1 − √(Ns / 1000).
    let plastic = material(&s, "plastic");
    let Bsdf::Layered(NonMetal {
        base,
        specular,
        roughness,
        ..
    }) = plastic.bsdf
    else {
        panic!("{:?}", plastic.bsdf)
    };
    assert!(close(base, Vec3::new(0.5, 0.4, 0.3)));
    assert!((specular - 1.4).abs() < 1e-5, "{specular}");
    assert!(
        (roughness - (1.0 - 0.032f32.sqrt())).abs() < 1e-5,
        "{roughness}"
    );
    assert!(
        plastic
            .notes
            .iter()
            .any(|n| n.contains("Ks 0.7 Ns 32: a dielectric layer of level 0.70")),
        "{:?}",
        plastic.notes
    );
    assert!(plastic.double_sided && !plastic.is_emissive());

    assert_eq!(
        material(&s, "chrome").bsdf,
        Bsdf::Mirror {
            color: Vec3::new(0.9, 0.8, 0.7)
        }
    );
    assert_eq!(
        material(&s, "fresnel_mirror").bsdf,
        Bsdf::Mirror {
            color: Vec3::splat(0.95)
        }
    );
    assert_eq!(
        material(&s, "glass").bsdf,
        Bsdf::Dielectric {
            ior: 1.33,
            tint: Vec3::new(0.9, 1.0, 0.8)
        }
    );
    assert_eq!(
        material(&s, "clear").bsdf,
        Bsdf::Dielectric {
            ior: 1.5,
            tint: Vec3::ONE
        }
    );
    let lamp = material(&s, "lamp");
    assert!(close(lamp.emission, Vec3::new(17.0, 12.0, 4.0)));
    assert_eq!(
        lamp.bsdf,
        Bsdf::Diffuse {
            albedo: Vec3::splat(0.78)
        }
    );
    assert!(s.has_light());
    assert!(s
        .meshes
        .iter()
        .all(|m| (m.material as usize) < s.materials.len()));
}

#[test]
fn blender_pbr_fields_decide_over_illum() {
    // As Blender's OBJ exporter writes them with PBR extensions (illum says plastic).
    let mtl = "\
newmtl metal
Kd 0.9 0.6 0.2
Ks 0.5 0.5 0.5
Pr 0.000000
Pm 1.000000
illum 2

newmtl rough_metal
Kd 0.8 0.8 0.8
Pr 0.3
Pm 0.7
illum 2

newmtl glass
Kd 0.8 0.9 1.0
Ni 1.45
Pr 0.0
Pm 0.0
Tf 1.0 1.0 1.0
illum 2

newmtl paint
Kd 0.2 0.3 0.4
Ks 0.5 0.5 0.5
Pr 0.3
Pm 0.0
illum 3

newmtl glass_looking_but_pbr
Kd 0.5 0.5 0.5
Pr 0.5
d 1.0
";
    let p = write(
        "pbr",
        &obj_with_materials(&[
            "metal",
            "rough_metal",
            "glass",
            "paint",
            "glass_looking_but_pbr",
        ]),
        Some(mtl),
    );
    let s = load(&p);
    assert_eq!(
        material(&s, "metal").bsdf,
        Bsdf::Mirror {
            color: Vec3::new(0.9, 0.6, 0.2)
        }
    );
    let rough = material(&s, "rough_metal");
    assert_eq!(
        rough.bsdf,
        Bsdf::Conductor(Metal {
            f0: Vec3::splat(0.8),
            roughness: 0.3,
            ggx: snell::scene::GgxMode::Multiscatter,
            coat: Default::default()
        })
    );
    assert!(!rough.notes.iter().any(|n| n.contains("rendered smooth")));
    assert!(rough.notes.iter().any(|n| n.contains("Pm 0.7")));
    assert_eq!(
        material(&s, "glass").bsdf,
        Bsdf::Dielectric {
            ior: 1.45,
            tint: Vec3::new(0.8, 0.9, 1.0)
        }
    );
    // Blender's Ks 0.5 is Principled's default Specular IOR Level: its dielectric layer
    // (F0 0.04 for Ni 1.5, roughness Pr) over the Kd base, as Cycles layers it.
    let paint = material(&s, "paint");
    assert_eq!(
        paint.bsdf,
        Bsdf::Layered(NonMetal {
            base: Vec3::new(0.2, 0.3, 0.4),
            ior: 1.5,
            specular: 1.0,
            specular_color: Vec3::ONE,
            roughness: 0.3,
            ggx: snell::scene::GgxMode::Multiscatter,
            coat: Default::default()
        })
    );
    // The glass warning is for classic materials only: PBR says what it is.
    assert!(!has_warning(&s, "looks like glass"), "{:?}", s.warnings);
}

#[test]
fn ambient_above_one_without_ke_is_emission_with_a_warning() {
    let mtl = "newmtl light\nKa 20 20 20\nKd 1 1 1\nKs 0 0 0\n\nnewmtl wall\nKa 0.5 0.5 0.5\nKd 0.5 0.5 0.5\n";
    let s = load(&write(
        "ka",
        &obj_with_materials(&["light", "wall"]),
        Some(mtl),
    ));
    assert!(close(material(&s, "light").emission, Vec3::splat(20.0)));
    assert!(!material(&s, "wall").is_emissive());
    assert!(
        has_warning(&s, "Ka 20 above 1 with no Ke: interpreted as emission"),
        "{:?}",
        s.warnings
    );
}

#[test]
fn classic_material_that_looks_like_glass_warns() {
    let mtl = "newmtl Window_Glass\nKd 0.8 0.8 0.8\nillum 2\n\nnewmtl veil\nKd 0.5 0.5 0.5\nd 0.4\n\nnewmtl ok_glass\nNi 1.5\nd 0.5\nillum 7\n";
    let s = load(&write(
        "glasswarn",
        &obj_with_materials(&["Window_Glass", "veil", "ok_glass"]),
        Some(mtl),
    ));
    assert!(has_warning(
        &s,
        "'Window_Glass' looks like glass (its name)"
    ));
    assert!(has_warning(&s, "'veil' looks like glass (d 0.4)"));
    assert!(!has_warning(&s, "'ok_glass' looks like glass"));
    // `d` is coverage.
    assert_eq!(
        material(&s, "veil").alpha,
        snell::scene::Alpha::Blend { factor: 0.4 }
    );
}

#[test]
fn quads_and_ngons_are_triangulated() {
    let obj = "\
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 3 0 0
v 4 0 0
v 4.5 1 0
v 3.5 2 0
v 2.5 1 0
o quad
f 1 2 3 4
o pentagon
f 5 6 7 8 9
";
    let s = load(&write("ngons", obj, None));
    assert_eq!(s.triangle_count(), 2 + 3);
    assert_eq!(s.meshes.len(), 2);
    // No mtllib: the default material; no vn: flat normals, said once with the count.
    assert_eq!(s.materials.len(), 1);
    assert_eq!(s.materials[0].name, "default");
    assert_eq!(
        s.warnings,
        ["2 object(s) without vn normals: shaded with flat geometric normals"]
    );
}

#[test]
fn missing_mtl_is_a_warning_and_a_grey_default() {
    let obj = "mtllib nowhere.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
    let s = load(&write("nomtl", obj, None));
    assert!(
        has_warning(&s, "nowhere.mtl' (mtllib at line 1) not found"),
        "{:?}",
        s.warnings
    );
    assert!(has_warning(&s, "'red' (line 5)"), "{:?}", s.warnings);
    assert_eq!(s.meshes.len(), 1);
    let m = &s.materials[s.meshes[0].material as usize];
    assert_eq!(m.name, "default");
    assert_eq!(
        m.bsdf,
        Bsdf::Diffuse {
            albedo: Vec3::splat(0.8)
        }
    );
}

#[test]
fn faces_before_any_usemtl_get_the_default() {
    let obj = "mtllib scene.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nusemtl red\nf 3 2 1\n";
    let s = load(&write("nousemtl", obj, Some("newmtl red\nKd 1 0 0\n")));
    let used: Vec<&str> = s
        .meshes
        .iter()
        .map(|m| s.materials[m.material as usize].name.as_str())
        .collect();
    assert_eq!(used.len(), 2);
    assert!(
        used.contains(&"default") && used.contains(&"red"),
        "{used:?}"
    );
}

#[test]
fn a_face_referencing_a_missing_vertex_names_its_line() {
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n# comment\nf 1 2 3\nf 1 2 9\n";
    let e = obj::load(&write("badref", obj, None), &LoadOptions::default()).unwrap_err();
    let msg = e.to_string();
    assert!(e.is_bad_input());
    assert!(msg.contains("line 6"), "{msg}");
    assert!(msg.contains("vertex 9"), "{msg}");

    for (bad, line) in [
        ("v 0 0 0\nv 1 0 0\nf 1 2 -3\n", 3),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 4),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n", 4),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n", 4),
        ("v 0 0 0\nf 1 2 3\nv 1 0 0\nv 0 1 0\n", 2),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/2/3/4 2 3\n", 4),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf a b c\n", 4),
    ] {
        let e = obj::load(&write("badref2", bad, None), &LoadOptions::default()).unwrap_err();
        assert!(
            e.to_string().contains(&format!("line {line}:")),
            "{bad:?}: {e}"
        );
    }
}

#[test]
fn non_finite_or_malformed_numbers_name_their_line() {
    for (bad, line) in [
        ("v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n", 2),
        ("v 0 0 0\nv 1 0 inf\nv 0 1 0\nf 1 2 3\n", 2),
        ("v 0 0 0\nv 1 0 1e39\nv 0 1 0\nf 1 2 3\n", 2),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 NaN\nf 1 2 3\n", 4),
        ("v 0 0\n", 1),
        ("v 0 0 x\n", 1),
        ("v 0 0 0 0\n", 1),
    ] {
        let e = obj::load(&write("nan", bad, None), &LoadOptions::default()).unwrap_err();
        assert!(e.is_bad_input());
        assert!(
            e.to_string().contains(&format!("line {line}:")),
            "{bad:?}: {e}"
        );
    }
}

#[test]
fn malformed_mtl_names_its_file_and_line() {
    let obj = "mtllib scene.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n";
    for (mtl, line) in [
        ("newmtl a\nKd 0.5 0.5\n", 2),
        ("newmtl a\n\nNs ten\n", 3),
        ("newmtl a\nillum 2.5\n", 2),
        ("newmtl a\nKd spectral foo.rfl\n", 2),
        ("newmtl a\nKe 1 nan 1\n", 2),
        ("newmtl\n", 1),
    ] {
        let e = obj::load(&write("badmtl", obj, Some(mtl)), &LoadOptions::default()).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("scene.mtl") && msg.contains(&format!("line {line}:")),
            "{mtl:?}: {msg}"
        );
    }
}

#[test]
fn missing_and_unreadable_files_name_their_path() {
    // A missing input is the user's mistake (bad input, exit 2); a path that exists but cannot be
    // read as a file (here a directory) is an I/O failure (exit 1). Both name the path.
    let dir = temp_dir("missing");
    let e = obj::load(&dir.join("absent.obj"), &LoadOptions::default()).unwrap_err();
    assert!(e.is_bad_input(), "{e}");
    assert!(e.to_string().contains("absent.obj"), "{e}");
    let not_a_file = dir.join("folder.obj");
    std::fs::create_dir_all(&not_a_file).unwrap();
    let e = obj::load(&not_a_file, &LoadOptions::default()).unwrap_err();
    assert!(!e.is_bad_input(), "{e}");
    assert!(e.to_string().contains("folder.obj"), "{e}");
}

#[test]
fn legal_forms_tobj_dislikes_are_accepted() {
    // Inline comments, `Kd r`, `vt u`, vertex colours on some vertices, a tab after usemtl,
    // a polyline (`l`, skipped, not made a face), Latin-1 bytes in a comment.
    // Also two libraries on one mtllib line.
    let mut obj = b"mtllib scene.mtl more.mtl # libraries\n# caf\xe9\n".to_vec();
    obj.extend_from_slice(
        b"v 0 0 0 # origin\nv 1 0 0 1 0 0\nv 0 1 0\nvt 0.5\nusemtl\tgrey\nf 1/1 2/1 3/1 # tri\nl 1 2 3\np 1\n",
    );
    let dir = temp_dir("legal");
    std::fs::write(
        dir.join("scene.mtl"),
        "newmtl grey\nKd 0.25 # dark\nNs 10 # x\n",
    )
    .unwrap();
    std::fs::write(dir.join("more.mtl"), "newmtl blue # comment\nKd 0 0 1\n").unwrap();
    std::fs::write(dir.join("scene.obj"), obj).unwrap();
    let s = load(&dir.join("scene.obj"));
    assert_eq!(s.triangle_count(), 1);
    assert_eq!(
        material(&s, "grey").bsdf,
        Bsdf::Diffuse {
            albedo: Vec3::splat(0.25)
        }
    );
    assert_eq!(s.materials[s.meshes[0].material as usize].name, "grey");
    assert!(matches!(material(&s, "blue").bsdf, Bsdf::Diffuse { .. }));
    assert!(has_warning(
        &s,
        "line elements ('l') skipped (first at line 9)"
    ));
    assert!(has_warning(&s, "point elements ('p')"));
    assert!(has_warning(&s, "vertices carry colours"));
    // Texture coordinates follow the scene's glTF convention (v down).
    assert_eq!(s.meshes[0].uvs.len(), 3);
    assert!((s.meshes[0].uvs[0].y - 1.0).abs() < 1e-6);
}

#[test]
fn normals_are_used_and_faces_without_vn_are_flat() {
    let obj = "\
v 0 0 0
v 1 0 0
v 0 1 0
vn 0 0 2
vn 1 0 0
o smooth
f 1//1 2//1 3//1
o mixed
f 1//2 2//2 3
o flat
f 3 2 1
";
    let s = load(&write("normals", obj, None));
    let mesh = |n: &str| s.meshes.iter().find(|m| m.name == n).unwrap();
    let smooth = mesh("smooth");
    assert_eq!(smooth.normals.len(), 3);
    assert!(close(smooth.normals[0], Vec3::Z), "normals are unit length");
    // The corner without vn takes the face's normal; the others keep theirs.
    let mixed = mesh("mixed");
    let [a, b, c] = mixed.indices[0].map(|i| mixed.normals[i as usize]);
    assert!(
        close(a, Vec3::X) && close(b, Vec3::X),
        "{:?}",
        mixed.normals
    );
    assert!(close(c, Vec3::Z), "{:?}", mixed.normals);
    assert!(mesh("flat").normals.is_empty());
    assert!(
        has_warning(&s, "1 object(s) without vn normals"),
        "{:?}",
        s.warnings
    );
    assert_eq!(s.warnings.len(), 1, "{:?}", s.warnings);
}

/// One face of a smooth sphere without `vn` is flat, and every other face keeps the
/// interpolated normals the file gives (radial ones), instead of the whole mesh going flat.
#[test]
fn one_face_without_vn_leaves_the_rest_of_a_smooth_sphere_smooth() {
    // A face of the middle band (the poles' triangles are thin).
    let text = sphere_obj(DVec3::ZERO, 1.0, Some(32 * 8));
    let opts = LoadOptions {
        auto_spheres: false,
        ..Default::default()
    };
    let s = obj::load(&write("onevn", &text, None), &opts).unwrap();
    assert_eq!(s.meshes.len(), 1);
    let m = &s.meshes[0];
    assert_eq!(m.normals.len(), m.positions.len());
    let centre = (-s.world_offset).as_vec3();
    let mut flat_faces = 0;
    for tri in &m.indices {
        let [pa, pb, pc] = tri.map(|i| m.positions[i as usize]);
        let radial = tri.iter().all(|&i| {
            close(
                m.normals[i as usize],
                (m.positions[i as usize] - centre).normalize(),
            )
        });
        if radial {
            continue;
        }
        let face = (pb - pa).cross(pc - pa).normalize();
        for &i in tri {
            assert!(close(m.normals[i as usize], face), "flat face, corner {i}");
        }
        flat_faces += 1;
    }
    assert_eq!(flat_faces, 1, "only the face without vn is flat");
    assert!(!has_warning(&s, "others do not"), "{:?}", s.warnings);
}

/// Writes a smooth UV sphere as OBJ text (positions, radial normals, 1-based faces); the face
/// `without_vn`, if any, names no normals.
fn sphere_obj(c: DVec3, r: f64, without_vn: Option<usize>) -> String {
    let (p, n, t) = spheres::uv_sphere(c, r, 32, 16);
    let mut s = String::from("o ball\n");
    for q in &p {
        s += &format!("v {} {} {}\n", q.x, q.y, q.z);
    }
    for q in &n {
        s += &format!("vn {} {} {}\n", q.x, q.y, q.z);
    }
    for (k, f) in t.iter().enumerate() {
        let [a, b, c] = f.map(|i| i + 1);
        if Some(k) == without_vn {
            s += &format!("f {a} {b} {c}\n");
        } else {
            s += &format!("f {a}//{a} {b}//{b} {c}//{c}\n");
        }
    }
    s
}

#[test]
fn a_smooth_closed_sphere_mesh_becomes_an_analytic_sphere() {
    let c = DVec3::new(0.5, -1.0, 2.0);
    let p = write("sphere", &sphere_obj(c, 0.75, None), None);
    let s = load(&p);
    assert_eq!(s.spheres.len(), 1, "{:?}", s.warnings);
    assert!(s.meshes.is_empty());
    let sp = &s.spheres[0];
    let world = sp.center.as_dvec3() + s.world_offset;
    assert!(world.distance(c) < 1e-5, "{world}");
    assert!((sp.radius - 0.75).abs() < 1e-5);
    assert_eq!(sp.name, "ball");

    let off = obj::load(
        &p,
        &LoadOptions {
            auto_spheres: false,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(off.spheres.is_empty());
    assert_eq!(off.meshes.len(), 1);
}

fn shared(rel: &str) -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/scenes")
        .join(rel);
    assert!(p.exists(), "test scene {} is missing", p.display());
    p
}

#[test]
fn mcguire_cornell_box_original() {
    let s = load(&shared("cornell-box-mcguire/CornellBox-Original.obj"));
    let light = material(&s, "light");
    assert!(close(light.emission, Vec3::new(17.0, 12.0, 4.0)));
    assert_eq!(
        material(&s, "leftWall").bsdf,
        Bsdf::Diffuse {
            albedo: Vec3::new(0.63, 0.065, 0.05)
        }
    );
    assert!(s.spheres.is_empty());
    // 8 objects: floor, ceiling, back, left and right walls, two boxes, light.
    assert_eq!(s.meshes.len(), 8, "{:?}", s.warnings);
    assert!(s.triangle_count() >= 30);
    assert!(s.meshes.iter().all(|m| m.normals.is_empty()));
    assert_eq!(
        s.warnings,
        ["8 object(s) without vn normals: shaded with flat geometric normals"]
    );
}

#[test]
fn mcguire_cornell_box_sphere() {
    let s = load(&shared("cornell-box-mcguire/CornellBox-Sphere.obj"));
    assert_eq!(
        material(&s, "leftSphere").bsdf,
        Bsdf::Mirror {
            color: Vec3::splat(0.95)
        }
    );
    assert_eq!(
        material(&s, "rightSphere").bsdf,
        Bsdf::Dielectric {
            ior: 2.5,
            tint: Vec3::splat(0.1)
        }
    );
    assert!(close(material(&s, "light").emission, Vec3::splat(10.0)));
    // Both spheres are smooth, closed and round to the file's 4 decimals: analytic.
    let mut got: Vec<&str> = s.spheres.iter().map(|s| s.name.as_str()).collect();
    got.sort();
    assert_eq!(got, ["leftSphere", "rightSphere"], "{:?}", s.warnings);
    for sp in &s.spheres {
        assert!(
            sp.radius > 0.2 && sp.radius < 0.4,
            "{}: {}",
            sp.name,
            sp.radius
        );
    }
}

#[test]
fn tinyobj_cornell_box_light_comes_from_ka() {
    let s = load(&shared("cornell-box-tinyobj/cornell_box.obj"));
    assert!(close(material(&s, "light").emission, Vec3::splat(20.0)));
    assert!(has_warning(&s, "'light': Ka 20 above 1 with no Ke"));
    assert!(s.has_light());
}

/// `models/room.obj` (written by `cargo run --example gen_models`): the walls stay meshes, the
/// two untagged smooth spheres are detected, the materials map as the README says.
#[test]
fn the_generated_room_obj_loads() {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/room.obj");
    assert!(p.exists(), "{} is missing", p.display());
    let s = load(&p);
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    assert_eq!(s.meshes.len(), 5);
    assert_eq!(s.triangle_count(), 10);
    assert_eq!(
        material(&s, "mirror").bsdf,
        Bsdf::Mirror {
            color: Vec3::splat(0.95)
        }
    );
    assert_eq!(
        material(&s, "glass").bsdf,
        Bsdf::Dielectric {
            ior: 1.5,
            tint: Vec3::ONE
        }
    );
    assert_eq!(
        material(&s, "red").bsdf,
        Bsdf::Diffuse {
            albedo: Vec3::new(0.63, 0.065, 0.05)
        }
    );
    assert!(s.materials.iter().all(|m| m.notes.is_empty()));
    let (lo, hi) = s.bounds().unwrap();
    let size = hi - lo;
    assert!(close(size, Vec3::splat(2.0)), "{size}");
    for (name, centre, mat) in [
        ("mirror_sphere", DVec3::new(-0.45, 0.35, -0.3), "mirror"),
        ("glass_sphere", DVec3::new(0.45, 0.35, 0.25), "glass"),
    ] {
        let sp = s.spheres.iter().find(|x| x.name == name).unwrap();
        let c = sp.center.as_dvec3() + s.world_offset;
        assert!(c.distance(centre) < 1e-5, "{name}: {c}");
        assert!((sp.radius - 0.35).abs() < 1e-5);
        assert_eq!(s.materials[sp.material as usize].name, mat);
    }
}

/// `models/room.gltf` and `models/room.obj` describe the same room: same bounds, spheres and
/// materials (the glTF adds the camera and the point light, 1366 cd = 2 W/sr).
#[test]
fn the_generated_gltf_and_obj_rooms_agree() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
    let o = load(&dir.join("room.obj"));
    let g = snell::scene::load(&dir.join("room.gltf"), &LoadOptions::default())
        .unwrap_or_else(|e| panic!("room.gltf: {e}"));
    assert!(g.warnings.is_empty(), "{:?}", g.warnings);
    let (olo, ohi) = o.bounds().unwrap();
    let (glo, ghi) = g.bounds().unwrap();
    let shift = (o.world_offset - g.world_offset).as_vec3();
    assert!(close(olo + shift, glo) && close(ohi + shift, ghi));
    assert_eq!(o.triangle_count(), g.triangle_count());
    assert_eq!(g.spheres.len(), 2);
    for sg in &g.spheres {
        let so = o.spheres.iter().find(|s| s.name == sg.name).unwrap();
        assert!(close(so.center + shift, sg.center) && (so.radius - sg.radius).abs() < 1e-5);
        assert_eq!(
            o.materials[so.material as usize].bsdf, g.materials[sg.material as usize].bsdf,
            "{}",
            sg.name
        );
    }
    assert_eq!(g.cameras.len(), 1);
    let cam = &g.cameras[0];
    let pos = cam.position.as_dvec3() + g.world_offset;
    assert!(pos.distance(DVec3::new(0.0, 1.0, 3.4)) < 1e-5);
    assert!(close(cam.forward, Vec3::NEG_Z) && (cam.yfov - 40f32.to_radians()).abs() < 1e-6);
    match g.lights.as_slice() {
        [snell::scene::Light::Point {
            position,
            intensity,
        }] => {
            let p = position.as_dvec3() + g.world_offset;
            assert!(p.distance(DVec3::new(0.0, 1.8, 0.0)) < 1e-5);
            assert!(close(*intensity, Vec3::splat(2.0)), "{intensity}");
        }
        l => panic!("expected one point light, got {l:?}"),
    }
    let e = snell::scene::load(&dir.join("room-emissive.gltf"), &LoadOptions::default())
        .unwrap_or_else(|e| panic!("room-emissive.gltf: {e}"));
    assert!(e.lights.is_empty() && e.spheres.len() == 2);
    let light = e.materials.iter().find(|m| m.name == "light").unwrap();
    assert!(close(light.emission, Vec3::splat(15.0)));
    assert_eq!(light.bsdf, Bsdf::Diffuse { albedo: Vec3::ZERO });
}

/// Mangled copies of a small OBJ + MTL (deterministic pseudo-random edits) load or fail
/// cleanly: never a panic.
#[test]
fn mangled_files_never_panic() {
    let obj = "mtllib scene.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvn 0 0 1\n\
               o a\nusemtl m\nf 1/1/1 2/2/1 3/1/1 4/2/1\ng b\nusemtl n\nf -4 -3 -2\nl 1 2\n";
    let mtl = "newmtl m\nKd 0.5 0.5 0.5\nKs 1 1 1\nNs 10\nillum 7\nNi 1.5\nTf 1 1 1\n\
               newmtl n\nKe 1 1 1\nPr 0.5\nPm 1\nd 0.5\nmap_Kd t.png\n";
    let pieces = [
        "",
        " ",
        "/",
        "//",
        "-",
        "0",
        "-9",
        "99999999999999999999",
        "1e40",
        "nan",
        "#",
        "\t",
        "f",
        "v",
        "vt",
        "vn",
        "l",
        "Kd",
        "illum",
        "\n",
        "é",
        "-1",
    ];
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut next = move |n: usize| {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed % n as u64) as usize
    };
    let dir = temp_dir("mangled");
    let mut loaded = 0;
    for round in 0..400 {
        let mut texts = [obj.to_string(), mtl.to_string()];
        for _ in 0..3 {
            let t = &mut texts[next(2)];
            let cuts: Vec<usize> = (0..=t.len()).filter(|&i| t.is_char_boundary(i)).collect();
            let a = cuts[next(cuts.len())];
            let b = cuts[next(cuts.len())].max(a).min(a + 4);
            let b = if t.is_char_boundary(b) { b } else { a };
            t.replace_range(a..b, pieces[next(pieces.len())]);
        }
        std::fs::write(dir.join("scene.obj"), &texts[0]).unwrap();
        std::fs::write(dir.join("scene.mtl"), &texts[1]).unwrap();
        let r =
            std::panic::catch_unwind(|| obj::load(&dir.join("scene.obj"), &LoadOptions::default()));
        match r {
            Ok(Ok(_)) => loaded += 1,
            Ok(Err(e)) => assert!(e.to_string().contains("scene."), "round {round}: {e}"),
            Err(_) => panic!(
                "round {round} panicked on:\n{}\n---\n{}",
                texts[0], texts[1]
            ),
        }
    }
    assert!(loaded > 0);
}

/// OBJ says nothing about sides: an emitter emits from its front face (by winding) unless
/// the option asks for both, while its surface still shades from both sides.
#[test]
fn emitters_emit_from_the_front_face_unless_asked_for_both() {
    let mtl = "newmtl lamp\nKd 0.5 0.5 0.5\nKe 4 4 4\n";
    let p = write("emit-sides", &obj_with_materials(&["lamp"]), Some(mtl));
    let s = load(&p);
    let m = material(&s, "lamp");
    assert!(m.is_emissive() && m.double_sided && !m.two_sided_emission);
    let both = snell::scene::obj::load(
        &p,
        &LoadOptions {
            two_sided_emitters: true,
            ..LoadOptions::default()
        },
    )
    .unwrap();
    assert!(material(&both, "lamp").two_sided_emission);
}

// ---- MTL maps and Blender's PBR fields ----

/// A PNG of `w`×`h` texels given by `f(x, y)`, in any 8-bit layout (grey, RGB, RGBA).
fn png<P: image::Pixel<Subpixel = u8> + image::PixelWithColorType>(
    w: u32,
    h: u32,
    f: impl Fn(u32, u32) -> P,
) -> Vec<u8> {
    let img = image::ImageBuffer::from_fn(w, h, f);
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png)
        .unwrap();
    out
}

/// A 2×1 grey image: `left` and `right` texel values.
fn grey2(left: u8, right: u8) -> Vec<u8> {
    png(2, 1, |x, _| {
        image::Luma([if x == 0 { left } else { right }])
    })
}

/// A flat tangent-space normal map: every texel (0.5, 0.5, 1).
fn flat_normals() -> Vec<u8> {
    png(2, 2, |_, _| image::Rgb([128, 128, 255]))
}

/// One unit quad per material, with texture coordinates (u along x, OBJ's v up along y) and
/// normals unless the material's name starts with `nouv`.
fn quads_obj(mats: &[&str]) -> String {
    let mut s = String::from("mtllib scene.mtl\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n");
    for (i, m) in mats.iter().enumerate() {
        let x = i as f32 * 2.0;
        s += &format!(
            "o obj_{m}\nv {x} 0 0\nv {} 0 0\nv {} 1 0\nv {x} 1 0\nusemtl {m}\n",
            x + 1.0,
            x + 1.0
        );
        if m.starts_with("nouv") {
            s += "f -4 -3 -2 -1\n";
        } else {
            s += "f -4/1/1 -3/2/1 -2/3/1 -1/4/1\n";
        }
    }
    s
}

/// Writes the scene's OBJ, MTL and images into a fresh directory; returns the OBJ path.
fn write_maps(test: &str, mats: &[&str], mtl: &str, images: &[(&str, Vec<u8>)]) -> PathBuf {
    let p = write(test, &quads_obj(mats), Some(mtl));
    let dir = p.parent().unwrap();
    for (name, bytes) in images {
        std::fs::write(dir.join(name), bytes).unwrap();
    }
    p
}

/// The left and right texels' centres of a 2×1 image, in the scene's texture coordinates.
const LEFT: glam::Vec2 = glam::Vec2::new(0.25, 0.5);
const RIGHT: glam::Vec2 = glam::Vec2::new(0.75, 0.5);

fn has_note(m: &Material, needle: &str) -> bool {
    m.notes.iter().any(|n| n.contains(needle))
}

/// `map_Pr` and `map_Pm` are data (R of a grey image, never sRGB-decoded) multiplying `Pr`
/// and `Pm` (1 when absent); the model is chosen per hit: a metal where the metalness reaches
/// 0.5, the dielectric layer elsewhere. A colour image is read by its luminance, `-imfchan`
/// picks a channel.
#[test]
fn pbr_maps_are_data_and_switch_the_model_per_hit() {
    use snell::scene::texture::Encoding;
    use snell::scene::{Channel, GgxMode};
    let mtl = "\
newmtl maps
Kd 0.8 0.7 0.6
Ks 0.5 0.5 0.5
Ni 1.5
map_Pr rough.png
map_Pm metal.png

newmtl half
Kd 0.8 0.7 0.6
Ks 0.5 0.5 0.5
Pr 0.5
Pm 0
map_Pr rough.png

newmtl luminance
Kd 1 1 1
Pr 0.3
map_Pm red.png

newmtl channel
Kd 1 1 1
Pr 0.3
map_Pm -imfchan r red.png
";
    let p = write_maps(
        "pbr-maps",
        &["maps", "half", "luminance", "channel"],
        mtl,
        &[
            ("rough.png", grey2(128, 64)),
            ("metal.png", grey2(255, 0)),
            ("red.png", png(2, 1, |_, _| image::Rgb([255, 0, 0]))),
        ],
    );
    let s = load(&p);
    let m = material(&s, "maps");
    let rough = m.textures.roughness.expect("map_Pr bound");
    let metal = m.textures.metallic.expect("map_Pm bound");
    assert_eq!((rough.channel, metal.channel), (Channel::R, Channel::R));
    assert_eq!(
        s.textures[rough.r.texture as usize].encoding,
        Encoding::Linear
    );
    let p0 = m.pbr.expect("the model varies per hit");
    assert_eq!(
        (p0.roughness, p0.metallic),
        (1.0, 1.0),
        "no Pr/Pm: factor 1"
    );
    // Data: the stored 128/255, not its sRGB decoding (0.216).
    let (r_left, r_right) = (128.0 / 255.0, 64.0 / 255.0);
    assert_eq!(
        s.bsdf_at(m, LEFT),
        Bsdf::Conductor(Metal {
            f0: Vec3::new(0.8, 0.7, 0.6),
            roughness: r_left,
            ggx: GgxMode::Multiscatter,
            coat: Default::default()
        })
    );
    assert_eq!(
        s.bsdf_at(m, RIGHT),
        Bsdf::Layered(NonMetal {
            base: Vec3::new(0.8, 0.7, 0.6),
            ior: 1.5,
            specular: 1.0,
            specular_color: Vec3::ONE,
            roughness: r_right,
            ggx: GgxMode::Multiscatter,
            coat: Default::default()
        })
    );
    assert!(
        has_note(m, "roughness 1 × map_Pr 'rough.png'"),
        "{:?}",
        m.notes
    );
    assert!(
        has_note(m, "metalness 1 × map_Pm 'metal.png'"),
        "{:?}",
        m.notes
    );
    assert!(!has_note(m, "not rendered"), "{:?}", m.notes);

    // Pr 0.5 × the map, as the MTL spec multiplies (Blender's exporter never writes both).
    let half = material(&s, "half");
    let Bsdf::Layered(NonMetal { roughness, .. }) = s.bsdf_at(half, LEFT) else {
        panic!("{:?}", s.bsdf_at(half, LEFT))
    };
    assert!((roughness - 0.5 * r_left).abs() < 1e-6, "{roughness}");
    assert!(has_note(half, "Pr 0.5 × map_Pr"), "{:?}", half.notes);

    // A red image's luminance is 0.2126: below 0.5, a non-metal; its R channel is a metal.
    let lum = material(&s, "luminance");
    let t = &s.textures[lum.textures.metallic.unwrap().r.texture as usize];
    assert!(t.name.contains("luminance"), "{}", t.name);
    assert!((t.texels.get(0).x - 0.2126).abs() < 1e-6);
    assert!(matches!(
        s.bsdf_at(lum, LEFT),
        Bsdf::Layered(..) | Bsdf::Diffuse { .. }
    ));
    let ch = material(&s, "channel");
    assert_eq!(ch.textures.metallic.unwrap().channel, Channel::R);
    assert!(matches!(s.bsdf_at(ch, LEFT), Bsdf::Conductor(..)));

    // `snell info` names the slots with their channels, and the per-hit reading.
    let info = snell::scene::info::describe(&s);
    assert!(info.contains("roughness × texture 'rough.png' R"), "{info}");
    assert!(
        info.contains("metallic × texture 'red.png (luminance)' R"),
        "{info}"
    );
}

/// `map_d` is coverage (`Alpha::Blend`) times `d`: a grey image's R, an image's alpha when
/// it has one (Blender's importer reads the Alpha output), `-imfchan` otherwise; glass
/// ignores it.
#[test]
fn map_d_is_coverage_from_the_images_channel() {
    use snell::scene::{Alpha, Channel};
    let mtl = "\
newmtl grey
Kd 0.5 0.5 0.5
d 0.5
map_d cut.png

newmtl rgba
Kd 0.5 0.5 0.5
Pr 0.5
map_Kd leaf.png
map_d leaf.png

newmtl matte
Kd 0.5 0.5 0.5
map_d -imfchan m leaf.png

newmtl glass
Kd 1 1 1
Pr 0
Tf 1 1 1
Ni 1.5
map_d cut.png
";
    let leaf = png(2, 1, |x, _| {
        image::Rgba([0, 200, 0, if x == 0 { 0 } else { 255 }])
    });
    let p = write_maps(
        "map-d",
        &["grey", "rgba", "matte", "glass"],
        mtl,
        &[("cut.png", grey2(0, 255)), ("leaf.png", leaf)],
    );
    let s = load(&p);
    let grey = material(&s, "grey");
    assert_eq!(grey.alpha, Alpha::Blend { factor: 0.5 });
    assert_eq!(grey.textures.alpha.unwrap().channel, Channel::R);
    assert_eq!(s.opacity_at(grey, LEFT), 0.0);
    assert_eq!(s.opacity_at(grey, RIGHT), 0.5);
    assert!(has_note(grey, "d 0.5 × map_d"), "{:?}", grey.notes);
    // A cut-out is not glass: no "looks like glass" warning from map_d.
    let rgba = material(&s, "rgba");
    assert_eq!(rgba.alpha, Alpha::Blend { factor: 1.0 });
    assert_eq!(rgba.textures.alpha.unwrap().channel, Channel::A);
    assert_eq!(s.opacity_at(rgba, LEFT), 0.0);
    assert_eq!(s.opacity_at(rgba, RIGHT), 1.0);
    // The colour and the coverage read one file, each its own way.
    assert!(rgba.textures.base_color.is_some());
    let matte = material(&s, "matte");
    assert_eq!(matte.textures.alpha.unwrap().channel, Channel::A);
    assert_eq!(s.opacity_at(matte, LEFT), 0.0);
    let glass = material(&s, "glass");
    assert_eq!(glass.alpha, Alpha::Opaque);
    assert!(glass.textures.alpha.is_none());
    assert!(has_note(glass, "map_d ignored"), "{:?}", glass.notes);
    assert!(!has_warning(&s, "looks like glass ('d"), "{:?}", s.warnings);
}

/// `Pc` is a clear coat of weight `Pc` / 4 (Blender writes 4 × Coat Weight) and roughness
/// `Pcr`, on metals and non-metals, per hit too; `Pcr` alone is no coat; glass keeps none.
#[test]
fn pc_and_pcr_are_the_clear_coat() {
    use snell::scene::Coat;
    let mtl = "\
newmtl paint
Kd 0.5 0.5 0.5
Ks 0.5 0.5 0.5
Pr 0.4
Pm 0
Pc 1
Pcr 0.2

newmtl chrome
Kd 0.9 0.9 0.9
Pr 0
Pm 1
Pc 2

newmtl plain
Kd 0.5 0.5 0.5
Pr 0.4
Pm 0
Pc 0
Pcr 0.3

newmtl glass
Kd 1 1 1
Pr 0
Tf 1 1 1
Ni 1.5
Pc 1

newmtl textured
Kd 0.5 0.5 0.5
Ks 0.5 0.5 0.5
Pm 0
Pc 4
Pcr 0.1
map_Pr rough.png
";
    let p = write_maps(
        "coat",
        &["paint", "chrome", "plain", "glass", "textured"],
        mtl,
        &[("rough.png", grey2(128, 64))],
    );
    let s = load(&p);
    let coat = |b: Bsdf| match b {
        Bsdf::Layered(NonMetal { coat, .. }) | Bsdf::Conductor(Metal { coat, .. }) => coat,
        _ => Coat::NONE,
    };
    let paint = material(&s, "paint");
    assert_eq!(
        coat(paint.bsdf),
        Coat {
            weight: 0.25,
            roughness: 0.2
        }
    );
    assert!(
        has_note(paint, "clear coat of weight 0.25"),
        "{:?}",
        paint.notes
    );
    // A smooth mirror under a coat is the narrowest GGX metal; no Pcr: Blender's 0.03.
    let chrome = material(&s, "chrome");
    assert!(
        matches!(chrome.bsdf, Bsdf::Conductor(..)),
        "{:?}",
        chrome.bsdf
    );
    assert_eq!(
        coat(chrome.bsdf),
        Coat {
            weight: 0.5,
            roughness: 0.03
        }
    );
    let plain = material(&s, "plain");
    assert_eq!(coat(plain.bsdf), Coat::NONE);
    assert!(!has_note(plain, "coat"), "{:?}", plain.notes);
    let glass = material(&s, "glass");
    assert!(glass.bsdf.transmits());
    assert!(has_note(glass, "Pc ignored"), "{:?}", glass.notes);
    let textured = material(&s, "textured");
    assert!(textured.pbr.is_some());
    let want = Coat {
        weight: 1.0,
        roughness: 0.1,
    };
    assert_eq!(coat(s.bsdf_at(textured, LEFT)), want);
    assert_eq!(coat(s.bsdf_at(textured, RIGHT)), want);
}

/// Sheen and anisotropy are not rendered: a note and a warning each, none when zero (Blender
/// writes `Ps 0`, `aniso 0` for every material).
#[test]
fn ps_and_aniso_are_notes_and_warnings() {
    let mtl = "\
newmtl velvet
Kd 0.5 0.5 0.5
Pr 0.5
Ps 0.5
aniso 0.4
anisor 0.25

newmtl zero
Kd 0.5 0.5 0.5
Pr 0.5
Ps 0
Pc 0
Pcr 0.03
aniso 0
anisor 0
";
    let p = write("sheen", &obj_with_materials(&["velvet", "zero"]), Some(mtl));
    let s = load(&p);
    let v = material(&s, "velvet");
    assert!(has_note(v, "Ps 0.5 (sheen) not rendered"), "{:?}", v.notes);
    assert!(
        has_note(v, "aniso 0.4 (anisotropy, rotation anisor 0.25)"),
        "{:?}",
        v.notes
    );
    assert!(
        has_warning(&s, "material 'velvet': Ps 0.5"),
        "{:?}",
        s.warnings
    );
    assert!(
        has_warning(&s, "material 'velvet': aniso 0.4"),
        "{:?}",
        s.warnings
    );
    let z = material(&s, "zero");
    assert!(z.notes.is_empty(), "{:?}", z.notes);
    assert!(!has_warning(&s, "'zero'"), "{:?}", s.warnings);
}

/// `map_Bump -bm s` (Blender's Normal Map node, strength s) and `norm` are tangent-space
/// normal maps, read as data, on meshes given MikkTSpace tangents. A grey `bump` is a height
/// map (not rendered); a mesh without texture coordinates gets no map; `bump` beside `norm` is
/// the height map.
#[test]
fn bump_and_norm_are_normal_maps_with_tangents() {
    use snell::scene::texture::Encoding;
    let mtl = "\
newmtl mapped
Kd 0.5 0.5 0.5
Pr 0.5
map_Bump -bm 0.7 n.png

newmtl height
Kd 0.5 0.5 0.5
bump h.png

newmtl nouv_only
Kd 0.5 0.5 0.5
bump -bm 2 n2.png

newmtl both
Kd 0.5 0.5 0.5
norm n.png
bump h.png
";
    let p = write_maps(
        "normal-maps",
        &["mapped", "height", "nouv_only", "both"],
        mtl,
        &[
            ("n.png", flat_normals()),
            ("n2.png", flat_normals()),
            ("h.png", png(2, 2, |x, _| image::Luma([x as u8 * 200]))),
        ],
    );
    let s = load(&p);
    let mapped = material(&s, "mapped");
    let n = mapped.textures.normal.expect("map_Bump bound");
    assert_eq!(n.scale, 0.7);
    assert_eq!(s.textures[n.r.texture as usize].encoding, Encoding::Linear);
    // Data: 128/255 stored, not decoded.
    assert_eq!(
        s.textures[n.r.texture as usize].texels.get(0).x,
        128.0 / 255.0
    );
    assert!(has_note(mapped, "strength 0.7"), "{:?}", mapped.notes);
    let mesh = |name: &str| s.meshes.iter().find(|m| m.name == name).unwrap();
    let q = mesh("obj_mapped");
    assert_eq!(q.tangents.len(), q.positions.len());
    // u runs along +x: so does the tangent, and the bitangent (v up the image) along +y.
    for t in &q.tangents {
        assert!(
            (t.truncate() - Vec3::X).length() < 1e-5 && t.w == 1.0,
            "{t}"
        );
    }
    assert!(mesh("obj_height").tangents.is_empty());

    let height = material(&s, "height");
    assert!(height.textures.normal.is_none());
    assert!(
        has_note(height, "grey image, a height map"),
        "{:?}",
        height.notes
    );
    let nouv = material(&s, "nouv_only");
    assert!(nouv.textures.normal.is_none());
    assert!(has_note(nouv, "not applied"), "{:?}", nouv.notes);
    assert!(
        has_warning(&s, "'obj_nouv_only' (no texture coordinates)"),
        "{:?}",
        s.warnings
    );
    // An image nothing samples is not kept: n.png once (as data), nothing else.
    assert_eq!(
        s.textures.len(),
        1,
        "{:?}",
        s.textures.iter().map(|t| &t.name).collect::<Vec<_>>()
    );
    let both = material(&s, "both");
    assert_eq!(both.textures.normal.map(|n| n.scale), Some(1.0));
    assert!(
        has_note(both, "bump 'h.png' not rendered"),
        "{:?}",
        both.notes
    );
}

/// A material as Blender 5.0.1's OBJ exporter writes it (`export_pbr_extensions`) when images
/// give the colour, roughness, metalness, alpha and normal: no `Pr`/`Pm`/`d`, and an `illum 6`
/// that says glass to a classic reader. It is read as the Principled material it was.
#[test]
fn blenders_pbr_export_with_every_map() {
    use snell::scene::{Channel, Coat};
    let mtl = "\
# Blender 5.0.1 MTL File: 'None'
# www.blender.org

newmtl M
Ks 0.500000 0.500000 0.500000
Ke 0.000000 0.000000 0.000000
Ni 1.500000
illum 6
Ps 0.500000
Pc 1.200000
Pcr 0.200000
aniso 0.400000
anisor 0.250000
map_Kd col.png
map_Pm metal.png
map_Pr rough.png
map_d alpha.png
map_Bump -bm 0.700000 nrm.png
";
    let p = write_maps(
        "blender-export",
        &["M"],
        mtl,
        &[
            ("col.png", png(2, 1, |_, _| image::Rgb([200, 100, 50]))),
            ("metal.png", grey2(255, 0)),
            ("rough.png", grey2(128, 64)),
            ("alpha.png", grey2(255, 0)),
            ("nrm.png", flat_normals()),
        ],
    );
    let s = load(&p);
    let m = material(&s, "M");
    assert!(!m.bsdf.transmits(), "{:?}", m.bsdf);
    let t = &m.textures;
    assert!(t.base_color.is_some() && t.normal.is_some());
    assert_eq!(t.roughness.unwrap().channel, Channel::R);
    assert_eq!(t.metallic.unwrap().channel, Channel::R);
    assert_eq!(t.alpha.unwrap().channel, Channel::R);
    assert_eq!(t.normal.unwrap().scale, 0.7);
    assert_eq!(s.opacity_at(m, RIGHT), 0.0);
    let want = Coat {
        weight: 0.3,
        roughness: 0.2,
    };
    match s.bsdf_at(m, LEFT) {
        Bsdf::Conductor(Metal {
            roughness, coat, ..
        }) => {
            assert_eq!(roughness, 128.0 / 255.0);
            assert!((coat.weight - want.weight).abs() < 1e-6 && coat.roughness == want.roughness);
        }
        b => panic!("{b:?}"),
    }
    assert!(matches!(s.bsdf_at(m, RIGHT), Bsdf::Layered(..)));
    assert!(
        has_note(m, "sheen") && has_note(m, "anisotropy"),
        "{:?}",
        m.notes
    );
    assert!(!has_warning(&s, "looks like glass"), "{:?}", s.warnings);
}

/// A missing, unreadable or badly optioned map names the library, the line and the material.
#[test]
fn bad_maps_name_the_material_and_line() {
    let obj = quads_obj(&["a"]);
    let cases: [(&str, &[&str]); 4] = [
        (
            "newmtl a\nKd 1 1 1\nmap_Pr gone.png\n",
            &[
                "scene.mtl: line 3",
                "gone.png",
                "not found",
                "material 'a' map_Pr",
            ],
        ),
        (
            "newmtl a\nKd 1 1 1\nmap_d broken.png\n",
            &[
                "scene.mtl: line 3",
                "broken.png",
                "unreadable",
                "material 'a' map_d",
            ],
        ),
        (
            "newmtl a\nmap_Bump -bm x n.png\n",
            &["scene.mtl: line 2: material 'a' map_Bump: option -bm"],
        ),
        (
            "newmtl a\nKd 1 1 1\n\nnorm -o 1 nan n.png\n",
            &["scene.mtl: line 4: material 'a' norm: option -o"],
        ),
    ];
    for (i, (mtl, needles)) in cases.iter().enumerate() {
        let p = write(&format!("bad-map-{i}"), &obj, Some(mtl));
        let dir = p.parent().unwrap();
        std::fs::write(dir.join("broken.png"), b"\x89PNG\r\n\x1a\nbroken").unwrap();
        std::fs::write(dir.join("n.png"), flat_normals()).unwrap();
        let e = obj::load(&p, &LoadOptions::default()).unwrap_err();
        let msg = e.to_string();
        assert!(e.is_bad_input(), "{msg}");
        for n in *needles {
            assert!(msg.contains(n), "case {i}: '{n}' not in: {msg}");
        }
    }
}

/// Mangled libraries with every map statement load or fail cleanly: never a panic.
#[test]
fn mangled_map_statements_never_panic() {
    let obj = quads_obj(&["m"]);
    let mtl = "newmtl m\nKd 0.5 0.5 0.5\nKs 0.5\nPr 0.5\nPm 0.2\nPc 1\nPcr 0.1\nPs 0.2\n\
               aniso 0.1\nanisor 0\nd 0.5\nmap_Kd -o 0 0 -s 2 2 c.png\nmap_Pr -imfchan g c.png\n\
               map_Pm g.png\nmap_d -imfchan m c.png\nmap_Bump -bm 0.5 -clamp on n.png\n\
               norm n.png\n";
    let pieces = [
        "", " ", "-", "-bm", "-imfchan", "-o", "-s", "0", "-9", "1e40", "nan", "#", "\t", "map_d",
        "norm", "bump", "Pc", "Pr", "map_Pm", "\n", "é", "x.png",
    ];
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move |n: usize| {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed % n as u64) as usize
    };
    let dir = temp_dir("mangled-maps");
    std::fs::write(dir.join("scene.obj"), &obj).unwrap();
    std::fs::write(
        dir.join("c.png"),
        png(2, 2, |x, _| image::Rgba([200, 100, 0, x as u8 * 255])),
    )
    .unwrap();
    std::fs::write(dir.join("g.png"), grey2(0, 255)).unwrap();
    std::fs::write(dir.join("n.png"), flat_normals()).unwrap();
    let mut loaded = 0;
    for round in 0..300 {
        let mut t = mtl.to_string();
        for _ in 0..3 {
            let cuts: Vec<usize> = (0..=t.len()).filter(|&i| t.is_char_boundary(i)).collect();
            let a = cuts[next(cuts.len())];
            let b = cuts[next(cuts.len())].max(a).min(a + 6);
            let b = if t.is_char_boundary(b) { b } else { a };
            t.replace_range(a..b, pieces[next(pieces.len())]);
        }
        std::fs::write(dir.join("scene.mtl"), &t).unwrap();
        let r =
            std::panic::catch_unwind(|| obj::load(&dir.join("scene.obj"), &LoadOptions::default()));
        match r {
            Ok(Ok(_)) => loaded += 1,
            Ok(Err(e)) => assert!(e.to_string().contains("scene."), "round {round}: {e}"),
            Err(_) => panic!("round {round} panicked on:\n{t}"),
        }
    }
    assert!(loaded > 0);
}

/// A `map_d` cut-out lets light through: a black card over an emitter, its left half cut out
/// by the map, shows the emitter's radiance on the left and black on the right.
#[test]
fn a_map_d_cut_out_lets_light_through() {
    use snell::render::{self, IntegratorKind, RenderOptions, Setup};
    use snell::scene::Camera;
    let mtl = "newmtl card\nKd 0 0 0\nmap_d cut.png\n\nnewmtl lamp\nKd 0 0 0\nKe 1 0.5 0.25\n";
    let obj = "mtllib scene.mtl\n\
               v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\n\
               vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n\
               usemtl card\nf 1/1 2/2 3/3 4/4\n\
               v -5 -5 -3\nv 5 -5 -3\nv 5 5 -3\nv -5 5 -3\n\
               usemtl lamp\nf 5 6 7 8\n";
    let p = write("cut-out", obj, Some(mtl));
    // Alpha 0 on the left half of the card, 1 on the right.
    let cut = png(16, 1, |x, _| image::Luma([if x < 8 { 0 } else { 255 }]));
    std::fs::write(p.parent().unwrap().join("cut.png"), cut).unwrap();
    let scene = load(&p);
    let off = scene.world_offset.as_vec3();
    // 4×4 pixels over x, y in [−0.5, 0.5] at the card (z = −1).
    let yfov = 2.0 * 0.5f32.atan();
    let camera =
        Camera::look_at("c", -off, Vec3::new(0.0, 0.0, -1.0) - off, Vec3::Y, yfov).unwrap();
    let setup = Setup {
        scene,
        camera,
        width: 4,
        height: 4,
        spp: 16,
        integrator: IntegratorKind::Path,
        max_depth: IntegratorKind::Path.default_max_depth(),
        seed: 1,
        sampler: Default::default(),
    };
    let (film, _) = render::render(&setup, &RenderOptions::default()).unwrap();
    let pixel = |x: u32, y: u32| {
        let p = film.beauty[(y * film.width() + x) as usize];
        Vec3::new(p[0], p[1], p[2])
    };
    for y in 0..4 {
        // Column 0 sees the card's u in [0.25, 0.375] (cut out), column 3 u in [0.625, 0.75].
        assert!(
            close(pixel(0, y), Vec3::new(1.0, 0.5, 0.25)),
            "{}",
            pixel(0, y)
        );
        assert!(close(pixel(3, y), Vec3::ZERO), "{}", pixel(3, y));
    }
}
