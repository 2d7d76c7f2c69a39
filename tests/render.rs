//! Whole renders with analytic answers: Lambert under a point light, a mirror, glass, and
//! bit-identical output for any thread count.

use std::sync::Arc;

#[path = "support/scratch.rs"]
mod scratch;

use glam::{DMat4, DVec3, Vec2, Vec3};
use snell::render::{self, IntegratorKind, RenderOptions, Setup};
use snell::scene::builder::{LocalMesh, SphereHint};
use snell::scene::{Bsdf, Camera, Light, LoadOptions, Material, Scene, SceneBuilder};

fn mat(name: &str, bsdf: Bsdf, emission: Vec3) -> Material {
    Material {
        name: name.into(),
        bsdf,
        emission,
        double_sided: true,
        two_sided_emission: true,
        absorption: Vec3::ZERO,
        alpha: Default::default(),
        notes: vec![],
        textures: Default::default(),
        pbr: None,
    }
}

/// A quad with corners `c`, `c+u`, `c+u+v`, `c+v`, front face along u×v.
fn quad(c: Vec3, u: Vec3, v: Vec3, material: u32) -> Arc<LocalMesh> {
    Arc::new(LocalMesh {
        name: "quad".into(),
        positions: vec![c, c + u, c + u + v, c + v],
        normals: vec![],
        uvs: vec![],
        tangents: Vec::new(),
        indices: vec![[0, 1, 2], [0, 2, 3]],
        material,
    })
}

/// A closed axis-aligned box with outward faces.
fn cuboid(lo: Vec3, hi: Vec3, material: u32) -> Arc<LocalMesh> {
    Arc::new(snell::scene::Mesh::cuboid(lo, hi, material))
}

fn setup(scene: Scene, camera: Camera, size: u32, spp: u32, kind: IntegratorKind) -> Setup {
    Setup {
        scene,
        camera,
        width: size,
        height: size,
        spp,
        integrator: kind,
        max_depth: kind.default_max_depth(),
        seed: 1,
        sampler: Default::default(),
    }
}

fn pixel(film: &snell::film::Film, x: u32, y: u32) -> Vec3 {
    let p = film.beauty[(y * film.width() + x) as usize];
    Vec3::new(p[0], p[1], p[2])
}

fn quiet() -> RenderOptions {
    RenderOptions::default()
}

/// A Lambert floor y = 0 of albedo `rho`, 10 × 10 around the origin, facing up.
fn add_floor(b: &mut SceneBuilder, rho: f32) {
    let m = b.add_material(mat(
        "floor",
        Bsdf::Diffuse {
            albedo: Vec3::splat(rho),
        },
        Vec3::ZERO,
    ));
    b.add_mesh(
        quad(
            Vec3::new(-5.0, 0.0, 5.0),
            Vec3::new(10.0, 0.0, 0.0),
            Vec3::new(0.0, 0.0, -10.0),
            m,
        ),
        DMat4::IDENTITY,
        "floor",
        SphereHint::Detect,
    );
}

/// Diffuse plane y = 0, albedo ρ, point light of I W/sr at height h: L = ρ/π · I cosθ / d².
#[test]
fn lambert_plane_under_a_point_light_matches_the_analytic_value() {
    let rho = 0.5;
    let intensity = 10.0;
    let h = 2.0;
    let mut b = SceneBuilder::new("test", &LoadOptions::default());
    add_floor(&mut b, rho);
    b.add_light(
        Light::Point {
            position: Vec3::new(0.0, h, 0.0),
            intensity: Vec3::splat(intensity),
        },
        DMat4::IDENTITY,
    );
    let scene = b.finish().unwrap();
    let off = scene.world_offset.as_vec3();
    let cam = Camera::look_at(
        "top",
        Vec3::new(0.0, 6.0, 0.0) - off,
        Vec3::ZERO - off,
        Vec3::Z,
        30f32.to_radians(),
    )
    .unwrap();
    for kind in [IntegratorKind::Whitted, IntegratorKind::Path] {
        let mut s = setup(scene.clone(), cam.clone(), 33, 16, kind);
        s.max_depth = 2; // path: direct light only, as the analytic answer
        let (film, _) = render::render(&s, &quiet()).unwrap();
        assert_eq!(film.nonfinite_count(), 0);
        for (x, y) in [(16u32, 16u32), (4, 16), (16, 28), (30, 3)] {
            // Hit point of the pixel centre ray on the plane.
            let ray =
                render::camera_ray(&s.camera, 33, 33, Vec2::new(x as f32 + 0.5, y as f32 + 0.5));
            let t = -(ray.o.y + off.y) / ray.d.y;
            let p = ray.o + ray.d * t + off;
            let to_light = Vec3::new(0.0, h, 0.0) - p;
            let d2 = to_light.length_squared();
            let cos = to_light.normalize().y;
            let expect = rho / std::f32::consts::PI * intensity * cos / d2;
            let got = pixel(&film, x, y);
            // The pixel integrates a smooth function over its footprint: agree to 1 %.
            assert!(
                (got.x - expect).abs() < 0.01 * expect,
                "{kind:?} pixel {x},{y}: {got} vs {expect}"
            );
            assert_eq!(got.x, got.y);
        }
    }
}

/// An emitter seen in a 45° mirror of colour 0.8: exactly 0.8 × its radiance.
#[test]
fn mirror_shows_the_reflected_colour() {
    let le = Vec3::new(1.0, 0.5, 0.25);
    let mut b = SceneBuilder::new("test", &LoadOptions::default());
    let mirror = b.add_material(mat(
        "mirror",
        Bsdf::Mirror {
            color: Vec3::splat(0.8),
        },
        Vec3::ZERO,
    ));
    let light = b.add_material(mat("light", Bsdf::Diffuse { albedo: Vec3::ZERO }, le));
    // Mirror through (0,0,-2), normal (1,0,1)/√2: the camera's −Z rays go to −X.
    let s2 = std::f32::consts::FRAC_1_SQRT_2;
    b.add_mesh(
        quad(
            Vec3::new(-s2, -1.0, -2.0 - s2),
            Vec3::new(2.0 * s2, 0.0, 2.0 * s2),
            Vec3::new(0.0, 2.0, 0.0),
            mirror,
        ),
        DMat4::IDENTITY,
        "mirror",
        SphereHint::Detect,
    );
    // Emitter at x = −3 facing +X.
    b.add_mesh(
        quad(
            Vec3::new(-3.0, -5.0, 3.0),
            Vec3::new(0.0, 0.0, -10.0),
            Vec3::new(0.0, 10.0, 0.0),
            light,
        ),
        DMat4::IDENTITY,
        "light",
        SphereHint::Detect,
    );
    let scene = b.finish().unwrap();
    let off = scene.world_offset.as_vec3();
    let cam = Camera::look_at(
        "c",
        -off,
        Vec3::new(0.0, 0.0, -1.0) - off,
        Vec3::Y,
        10f32.to_radians(),
    )
    .unwrap();
    let (film, _) =
        render::render(&setup(scene, cam, 9, 4, IntegratorKind::Whitted), &quiet()).unwrap();
    let got = pixel(&film, 4, 4);
    assert!((got - le * 0.8).abs().max_element() < 1e-5, "{got}");
}

/// An emitter behind a glass slab at normal incidence: transmitted (1−F)²·Σ F²ᵏ = (1−F)/(1+F).
#[test]
fn glass_slab_and_sphere_transmit_the_fresnel_fraction() {
    let le = Vec3::new(1.0, 0.5, 0.25);
    let f = 0.04f32; // ((1.5 − 1)/(1.5 + 1))²
    let expect = le * ((1.0 - f) / (1.0 + f));
    for shape in ["slab", "sphere"] {
        let mut b = SceneBuilder::new("test", &LoadOptions::default());
        let glass = b.add_material(mat(
            "glass",
            Bsdf::Dielectric {
                ior: 1.5,
                tint: Vec3::ONE,
            },
            Vec3::ZERO,
        ));
        let light = b.add_material(mat("light", Bsdf::Diffuse { albedo: Vec3::ZERO }, le));
        if shape == "slab" {
            b.add_mesh(
                cuboid(
                    Vec3::new(-2.0, -2.0, -3.0),
                    Vec3::new(2.0, 2.0, -2.0),
                    glass,
                ),
                DMat4::IDENTITY,
                "slab",
                SphereHint::Detect,
            );
        } else {
            b.add_sphere("ball", DVec3::new(0.0, 0.0, -4.0), 1.0, glass);
        }
        // Emitter plane at z = −10 facing +Z.
        b.add_mesh(
            quad(
                Vec3::new(-50.0, -50.0, -10.0),
                Vec3::new(100.0, 0.0, 0.0),
                Vec3::new(0.0, 100.0, 0.0),
                light,
            ),
            DMat4::IDENTITY,
            "light",
            SphereHint::Detect,
        );
        let scene = b.finish().unwrap();
        let off = scene.world_offset.as_vec3();
        let cam = Camera::look_at(
            "c",
            -off,
            Vec3::new(0.0, 0.0, -1.0) - off,
            Vec3::Y,
            0.5f32.to_radians(),
        )
        .unwrap();
        let (film, _) =
            render::render(&setup(scene, cam, 5, 4, IntegratorKind::Whitted), &quiet()).unwrap();
        let got = pixel(&film, 2, 2);
        assert!(
            (got - expect).abs().max_element() < 2e-3 * le.max_element(),
            "{shape}: {got} vs {expect}"
        );
    }
}

/// The same image, to the bit, for 1 and 2 threads (and for a split sample range).
/// A closed white room with a glass ball, an area lamp and a point light; with `tiles`, a
/// floor of 200 small triangles too, so that the scene is queried through the BVH rather
/// than exhaustively (small scenes, `accel::flat`).
/// A white room 4 × 4 × 4 around the origin (floor at y = −1) and the materials white
/// (albedo 0.7), glass (index 1.5) and a light of radiance `emission`, in that order.
fn white_room(emission: f32) -> (SceneBuilder, [u32; 3]) {
    let mut b = SceneBuilder::new("test", &LoadOptions::default());
    let white = b.add_material(mat(
        "white",
        Bsdf::Diffuse {
            albedo: Vec3::splat(0.7),
        },
        Vec3::ZERO,
    ));
    let glass = b.add_material(mat(
        "glass",
        Bsdf::Dielectric {
            ior: 1.5,
            tint: Vec3::ONE,
        },
        Vec3::ZERO,
    ));
    let light = b.add_material(mat(
        "light",
        Bsdf::Diffuse { albedo: Vec3::ZERO },
        Vec3::splat(emission),
    ));
    b.add_mesh(
        cuboid(Vec3::new(-2.0, -1.0, -2.0), Vec3::new(2.0, 3.0, 2.0), white),
        DMat4::IDENTITY,
        "room",
        SphereHint::Detect,
    );
    (b, [white, glass, light])
}

fn glass_room(tiles: bool) -> (Scene, Camera) {
    let (mut b, [white, glass, light]) = white_room(5.0);
    b.add_mesh(
        quad(
            Vec3::new(-0.5, 2.99, 0.5),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 0.0, -1.0),
            light,
        ),
        DMat4::IDENTITY,
        "lamp",
        SphereHint::Detect,
    );
    b.add_sphere("ball", DVec3::new(0.0, 0.0, 0.0), 0.6, glass);
    if tiles {
        for i in 0..10 {
            for j in 0..10 {
                let c = Vec3::new(-2.0 + 0.4 * i as f32, -0.99, -2.0 + 0.4 * j as f32);
                b.add_mesh(
                    quad(
                        c,
                        Vec3::new(0.0, 0.0, 0.38),
                        Vec3::new(0.38, 0.0, 0.0),
                        white,
                    ),
                    DMat4::IDENTITY,
                    "tile",
                    SphereHint::Detect,
                );
            }
        }
    }
    b.add_light(
        Light::Point {
            position: Vec3::new(1.0, 2.0, 1.0),
            intensity: Vec3::splat(1.0),
        },
        DMat4::IDENTITY,
    );
    let scene = b.finish().unwrap();
    let off = scene.world_offset.as_vec3();
    let cam = Camera::look_at(
        "c",
        Vec3::new(0.0, 1.0, 1.9) - off,
        Vec3::new(0.0, 0.0, 0.0) - off,
        Vec3::Y,
        70f32.to_radians(),
    )
    .unwrap();
    (scene, cam)
}

fn film_bits(f: &snell::film::Film) -> Vec<u32> {
    f.beauty
        .iter()
        .flatten()
        .map(|v| v.to_bits())
        .collect::<Vec<_>>()
}

/// `beauty_only` (`--aov none`, the benchmark) skips the first-hit layers' sums and nothing
/// else: the beauty and alpha are the same bits.
#[test]
fn beauty_only_renders_give_the_same_beauty() {
    let (scene, cam) = glass_room(false);
    let s = setup(scene, cam, 32, 8, IntegratorKind::Path);
    let (full, _) = render::render(&s, &quiet()).unwrap();
    let (lean, _) = render::render(
        &s,
        &RenderOptions {
            beauty_only: true,
            ..quiet()
        },
    )
    .unwrap();
    assert!(full.mean_rgb()[0] > 0.0);
    assert!(film_bits(&full) == film_bits(&lean));
    assert!(full.albedo.iter().any(|a| a[0] > 0.0));
    assert!(lean.albedo.iter().all(|a| a[0] == 0.0));
}

#[test]
fn renders_are_bit_identical_for_any_thread_count() {
    for tiles in [false, true] {
        let (scene, cam) = glass_room(tiles);
        for kind in [IntegratorKind::Whitted, IntegratorKind::Path] {
            let s = setup(scene.clone(), cam.clone(), 40, 8, kind);
            let one = RenderOptions {
                threads: Some(1),
                ..Default::default()
            };
            let two = RenderOptions {
                threads: Some(2),
                ..Default::default()
            };
            let (a, _) = render::render(&s, &one).unwrap();
            let (b, _) = render::render(&s, &two).unwrap();
            assert_eq!(a.nonfinite_count(), 0);
            assert!(a.mean_rgb()[0] > 0.0);
            assert_eq!(film_bits(&a), film_bits(&b), "{kind:?}, tiles {tiles}");
        }
    }
}

/// The render loop is compiled once per instruction set (portable, x86-64-v3, x86-64-v4;
/// `snell::simd`): the dispatched copy and the portable one must give the same bits, or tiles
/// rendered on different farm machines would not merge exactly. The portable copy runs in a
/// child process, where `SNELL_SIMD=baseline` selects it.
#[test]
fn renders_are_bit_identical_for_every_render_loop() {
    eprintln!("this CPU runs the {} copy", snell::simd::level().name());
    let dir = scratch::fresh("simd-copies");
    let models = concat!(env!("CARGO_MANIFEST_DIR"), "/models");
    for scene in ["room.gltf", "room-emissive.gltf"] {
        for integrator in ["whitted", "path"] {
            let bits: Vec<Vec<u32>> = [None, Some("baseline")]
                .into_iter()
                .map(|simd| {
                    let out = dir.join(format!("{scene}-{integrator}-{simd:?}.exr"));
                    let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_snell"));
                    c.args([
                        "render",
                        &format!("{models}/{scene}"),
                        "--width",
                        "48",
                        "--spp",
                        "8",
                    ])
                    .args(["--integrator", integrator, "--quiet", "--aov", "none", "-o"])
                    .arg(&out);
                    match simd {
                        Some(v) => c.env("SNELL_SIMD", v),
                        None => c.env_remove("SNELL_SIMD"),
                    };
                    let o = c.output().unwrap();
                    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
                    let (_, _, px) = snell::compare::read_rgb_exr(&out).unwrap();
                    assert!(px.iter().any(|p| p[0] > 0.0));
                    px.iter().flat_map(|p| p.map(f32::to_bits)).collect()
                })
                .collect();
            assert!(
                bits[0] == bits[1],
                "{scene} {integrator}: the portable copy differs"
            );
        }
    }
}

/// A card of alpha a in front of an emitter passes 1 − a of its light to the camera, and a
/// card between a point light and a Lambert plane passes 1 − a of the shadow: stochastically,
/// unbiased, for camera and shadow rays alike. A masked card at alpha below its cutoff is not
/// there at all.
#[test]
fn partly_covered_cards_pass_light_in_proportion_to_alpha() {
    use snell::scene::Alpha;
    let le = Vec3::new(1.0, 0.5, 0.25);
    for (alpha, pass) in [
        (Alpha::Blend { factor: 0.25 }, 0.75),
        (
            Alpha::Mask {
                factor: 0.4,
                cutoff: 0.5,
            },
            1.0,
        ),
        (
            Alpha::Mask {
                factor: 0.6,
                cutoff: 0.5,
            },
            0.0,
        ),
    ] {
        let mut b = SceneBuilder::new("test", &LoadOptions::default());
        let mut card = mat("card", Bsdf::Diffuse { albedo: Vec3::ZERO }, Vec3::ZERO);
        card.alpha = alpha;
        let card = b.add_material(card);
        let light = b.add_material(mat("light", Bsdf::Diffuse { albedo: Vec3::ZERO }, le));
        b.add_mesh(
            quad(
                Vec3::new(-1.0, -1.0, -1.0),
                Vec3::new(2.0, 0.0, 0.0),
                Vec3::new(0.0, 2.0, 0.0),
                card,
            ),
            DMat4::IDENTITY,
            "card",
            SphereHint::Detect,
        );
        b.add_mesh(
            quad(
                Vec3::new(-5.0, -5.0, -3.0),
                Vec3::new(10.0, 0.0, 0.0),
                Vec3::new(0.0, 10.0, 0.0),
                light,
            ),
            DMat4::IDENTITY,
            "light",
            SphereHint::Detect,
        );
        let scene = b.finish().unwrap();
        let off = scene.world_offset.as_vec3();
        let cam = Camera::look_at(
            "c",
            -off,
            Vec3::new(0.0, 0.0, -1.0) - off,
            Vec3::Y,
            10f32.to_radians(),
        )
        .unwrap();
        let (film, _) =
            render::render(&setup(scene, cam, 4, 4096, IntegratorKind::Path), &quiet()).unwrap();
        let got = (0..4)
            .flat_map(|x| (0..4).map(move |y| (x, y)))
            .map(|(x, y)| pixel(&film, x, y))
            .sum::<Vec3>()
            / 16.0;
        let want = le * pass;
        assert!(
            (got - want).abs().max_element() < 0.01,
            "{alpha:?}: {got} against {want}"
        );
    }

    // Shadow rays: a Lambert floor under a point light, half covered by a card of alpha 0.25.
    let mut b = SceneBuilder::new("test", &LoadOptions::default());
    let floor = b.add_material(mat(
        "floor",
        Bsdf::Diffuse {
            albedo: Vec3::splat(0.5),
        },
        Vec3::ZERO,
    ));
    let mut card = mat("card", Bsdf::Diffuse { albedo: Vec3::ZERO }, Vec3::ZERO);
    card.alpha = Alpha::Blend { factor: 0.25 };
    card.double_sided = true;
    let card = b.add_material(card);
    b.add_mesh(
        quad(
            Vec3::new(-1.0, 0.0, 1.0),
            Vec3::new(2.0, 0.0, 0.0),
            Vec3::new(0.0, 0.0, -2.0),
            floor,
        ),
        DMat4::IDENTITY,
        "floor",
        SphereHint::Detect,
    );
    b.add_mesh(
        quad(
            Vec3::new(-5.0, 0.5, 5.0),
            Vec3::new(10.0, 0.0, 0.0),
            Vec3::new(0.0, 0.0, -10.0),
            card,
        ),
        DMat4::IDENTITY,
        "card",
        SphereHint::Detect,
    );
    b.add_light(
        Light::Point {
            position: Vec3::new(0.0, 1.0, 0.0),
            intensity: Vec3::ONE,
        },
        DMat4::IDENTITY,
    );
    let scene = b.finish().unwrap();
    let off = scene.world_offset.as_vec3();
    // From between the card and the floor, looking down at the floor's centre.
    let cam = Camera::look_at(
        "c",
        Vec3::new(0.0, 0.3, 0.0) - off,
        Vec3::new(0.0, 0.0, 0.0) - off,
        Vec3::Z,
        2f32.to_radians(),
    )
    .unwrap();
    let (film, _) =
        render::render(&setup(scene, cam, 2, 8192, IntegratorKind::Path), &quiet()).unwrap();
    // E = I / d² at normal incidence, radiance = albedo/π · E, times the card's 1 − alpha.
    let want = 0.5 / std::f32::consts::PI * 0.75;
    let got = (0..2)
        .flat_map(|x| (0..2).map(move |y| (x, y)))
        .map(|(x, y)| pixel(&film, x, y).x)
        .sum::<f32>()
        / 4.0;
    assert!(
        (got - want).abs() < 0.01 * want + 2e-3,
        "{got} against {want}"
    );
}

/// A light's surface (`Alpha::Light`, Blender's area light as the add-on exports it) emits and
/// lets every ray through, as Cycles' lights do: a panel emitting down onto a Lambert floor,
/// hung between the floor and a point light and seen from above through its back. The floor
/// is lit by both as the sum of each alone (the panel blocks neither the point light's shadow
/// rays nor the camera), where an opaque panel would shadow it.
#[test]
fn light_surfaces_emit_and_let_every_ray_through() {
    use snell::scene::Alpha;
    // `bvh`: 72 triangles out of sight below the floor, so that queries use the BVH rather
    // than the small-scene index (`accel::flat`).
    let build = |point: bool, panel: Option<Alpha>, bvh: bool| {
        let mut b = SceneBuilder::new("test", &LoadOptions::default());
        add_floor(&mut b, 0.5);
        if bvh {
            let m = b.add_material(mat(
                "under",
                Bsdf::Diffuse { albedo: Vec3::ONE },
                Vec3::ZERO,
            ));
            for k in 0..36 {
                let c = Vec3::new((k % 6) as f32 - 3.0, -5.0, (k / 6) as f32 - 3.0);
                b.add_mesh(
                    quad(c, Vec3::X * 0.5, Vec3::Z * 0.5, m),
                    DMat4::IDENTITY,
                    "under",
                    SphereHint::Detect,
                );
            }
        }
        if let Some(alpha) = panel {
            let mut m = mat(
                "panel",
                Bsdf::Diffuse { albedo: Vec3::ZERO },
                Vec3::new(2.0, 1.5, 1.0),
            );
            m.alpha = alpha;
            m.double_sided = false;
            m.two_sided_emission = false;
            let m = b.add_material(m);
            // Front (u × v) facing down.
            b.add_mesh(
                quad(
                    Vec3::new(-0.6, 1.5, -0.6),
                    Vec3::new(1.2, 0.0, 0.0),
                    Vec3::new(0.0, 0.0, 1.2),
                    m,
                ),
                DMat4::IDENTITY,
                "panel",
                SphereHint::Detect,
            );
        }
        if point {
            b.add_light(
                Light::Point {
                    position: Vec3::new(0.0, 2.0, 0.0),
                    intensity: Vec3::splat(10.0),
                },
                DMat4::IDENTITY,
            );
        }
        let scene = b.finish().unwrap();
        let off = scene.world_offset.as_vec3();
        let cam = Camera::look_at(
            "top",
            Vec3::new(0.0, 6.0, 0.0) - off,
            Vec3::ZERO - off,
            Vec3::Z,
            20f32.to_radians(),
        )
        .unwrap();
        (scene, cam)
    };
    let mean = |point: bool, panel: Option<Alpha>, kind: IntegratorKind, bvh: bool| {
        let (scene, cam) = build(point, panel, bvh);
        let mut s = setup(scene, cam, 16, 256, kind);
        s.max_depth = 2; // direct light
        let (film, _) = render::render(&s, &quiet()).unwrap();
        assert_eq!(film.nonfinite_count(), 0);
        (0..16 * 16)
            .map(|i| pixel(&film, i % 16, i / 16))
            .sum::<Vec3>()
            / 256.0
    };
    for (kind, bvh) in [
        (IntegratorKind::Path, false),
        (IntegratorKind::Whitted, false),
        (IntegratorKind::Path, true),
    ] {
        let mean = |point, panel| mean(point, panel, kind, bvh);
        let both = mean(true, Some(Alpha::Light));
        let point = mean(true, None);
        let panel = mean(false, Some(Alpha::Light));
        let sum = point + panel;
        assert!(
            ((both - sum) / sum).abs().max_element() < 0.01,
            "{kind:?} (BVH {bvh}): both {both}, point {point} + panel {panel} = {sum}"
        );
        assert!(
            panel.x > 0.2 * point.x,
            "{kind:?}: the panel lights the floor: {panel}"
        );
        let opaque = mean(true, Some(Alpha::Opaque));
        assert!(
            opaque.x < 0.8 * both.x,
            "{kind:?}: an opaque panel shadows and hides the floor: {opaque} vs {both}"
        );
    }
}

/// A room whose furniture is one box mesh placed four times (turned, stretched, mirrored) and
/// whose two lamps share one emissive quad: the furniture becomes instances, the lamps stay
/// world-space meshes (each is a light), and the render matches the render of the same scene
/// with every instance copied into world space.
#[test]
fn instanced_meshes_render_as_their_copies() {
    let (mut b, [white, glass, light]) = white_room(8.0);
    let lamp = quad(
        Vec3::new(-0.3, 2.99, 0.3),
        Vec3::new(0.6, 0.0, 0.0),
        Vec3::new(0.0, 0.0, -0.6),
        light,
    );
    for x in [-0.8, 0.8] {
        let at = DMat4::from_translation(DVec3::new(x, 0.0, 0.0));
        b.add_mesh(lamp.clone(), at, "lamp", SphereHint::Detect);
    }
    let unit = cuboid(Vec3::splat(-0.5), Vec3::splat(0.5), white);
    let glass_unit = cuboid(Vec3::splat(-0.5), Vec3::splat(0.5), glass);
    let places = [
        DMat4::from_translation(DVec3::new(-1.0, -0.5, -1.0)),
        DMat4::from_scale_rotation_translation(
            DVec3::new(0.5, 1.5, 0.7),
            glam::DQuat::from_rotation_y(0.6),
            DVec3::new(1.0, -0.25, -1.0),
        ),
        DMat4::from_scale_rotation_translation(
            DVec3::new(-0.6, 0.6, 0.6),
            glam::DQuat::from_rotation_y(-0.3),
            DVec3::new(0.0, -0.7, 0.0),
        ),
    ];
    for (k, xf) in places.iter().enumerate() {
        b.add_mesh(unit.clone(), *xf, format!("box{k}"), SphereHint::Detect);
    }
    for x in [-0.6, 0.7] {
        let xf = DMat4::from_scale_rotation_translation(
            DVec3::splat(0.4),
            glam::DQuat::from_rotation_z(0.5),
            DVec3::new(x, 0.6, 0.5),
        );
        b.add_mesh(glass_unit.clone(), xf, "glass box", SphereHint::Detect);
    }
    let scene = b.finish().unwrap();
    assert_eq!(scene.prototypes.len(), 2);
    assert_eq!(scene.instances.len(), 5);
    assert_eq!(scene.meshes.len(), 3, "the room and both lamps");
    let off = scene.world_offset.as_vec3();
    let cam = Camera::look_at(
        "c",
        Vec3::new(0.0, 1.0, 1.9) - off,
        Vec3::new(0.0, 0.0, -0.5) - off,
        Vec3::Y,
        70f32.to_radians(),
    )
    .unwrap();
    let baked = scene.baked();
    let render = |s: Scene| {
        render::render(
            &setup(s, cam.clone(), 24, 64, IntegratorKind::Path),
            &quiet(),
        )
        .unwrap()
        .0
    };
    let (a, b) = (render(scene), render(baked));
    let (mut diff, mut sum) = (0.0f64, 0.0f64);
    for (p, q) in a.beauty.iter().zip(&b.beauty) {
        for c in 0..3 {
            diff += (p[c] - q[c]).abs() as f64;
            sum += q[c] as f64;
        }
    }
    assert!(sum > 0.0);
    // Measured: 8e-8, the rounding of the placed hit points.
    assert!(
        diff / sum < 0.005,
        "mean relative difference {}",
        diff / sum
    );
}
