//! Stability where textbook methods fail (issue 5): eight cases, each a scene or a ray set on
//! which the textbook method (fixed ε offsets, Möller–Trumbore, the b² − 4ac quadratic, f32
//! world coordinates, raw shading normals, a truncated or biased estimator) goes wrong, and on
//! which snell's method must hold.
//!
//! The tests assert only snell's behaviour; how the naive variants fail on the same inputs is
//! measured by `examples/stability_charts.rs` and shown in `docs/stability.md`.
//!
//! 1. the default room scaled by 1e-4 … 1e5 and moved 1e5 from the origin renders like the
//!    scale-1 room;
//! 2. rays from inside closed meshes aimed exactly at vertices and edges never escape;
//! 3. coarse smooth-shaded mirror and glass spheres show no black or NaN pixels, shading normals
//!    leak no light (the shadow-terminator state is printed);
//! 4. grazing angles, total internal reflection, Fresnel at exactly 90°, and ior = 1 glass that
//!    vanishes;
//! 5. furnace tests with a constant environment (path tracer);
//! 6. degenerate and extreme input renders without NaN, panic or hang;
//! 7. tessellated spheres converge to the analytic one, which is exact and smaller;
//! 8. a strong normal map at grazing view angles gives no invalid shading normal (the naive
//!    bent normal's failure rate is measured here too, in the test's output).
//!
//! Images are small (at most 96²) so that the whole file runs in about 15 s on 2 cores in the
//! fast-test profile; every test prints its measurements
//! (`cargo test --profile fast-test --test stability -- --nocapture`).

use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;
use std::time::{Duration, Instant};

use glam::{DMat4, DVec3, Vec2, Vec3};
use rayon::prelude::*;
use snell::accel::{triangle, Accel, Ray, RayOffset, TriangleTest};
use snell::bsdf::{self, fresnel_dielectric, refract, Frame};
use snell::film::Film;
use snell::render::{self, IntegratorKind, RenderOptions, Setup};
use snell::scene::builder::{LocalMesh, SphereHint};
use snell::scene::spheres::uv_sphere;
use snell::scene::{Bsdf, Camera, Light, LoadOptions, Material, Mesh, Scene, SceneBuilder};

// =============================================================================================
// Scene helpers
// =============================================================================================

fn material(name: &str, bsdf: Bsdf, emission: Vec3) -> Material {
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

fn diffuse(name: &str, albedo: Vec3) -> Material {
    material(name, Bsdf::Diffuse { albedo }, Vec3::ZERO)
}

fn mirror(color: f32) -> Material {
    material(
        "mirror",
        Bsdf::Mirror {
            color: Vec3::splat(color),
        },
        Vec3::ZERO,
    )
}

fn glass(ior: f32) -> Material {
    material(
        "glass",
        Bsdf::Dielectric {
            ior,
            tint: Vec3::ONE,
        },
        Vec3::ZERO,
    )
}

/// A black emitter lighting from its front side only (double-sided ones emit from both).
fn emitter(radiance: Vec3) -> Material {
    Material {
        double_sided: false,
        two_sided_emission: false,
        absorption: Vec3::ZERO,
        alpha: Default::default(),
        ..material("light", Bsdf::Diffuse { albedo: Vec3::ZERO }, radiance)
    }
}

#[path = "support/geometry.rs"]
mod geometry;
#[path = "support/scratch.rs"]
mod scratch;
use geometry::*;

/// What the room contains besides its walls.
#[derive(Clone, Copy, Debug)]
struct RoomSpec {
    /// Object → world placement of the whole room (scale, rotation, translation), composed in
    /// f64 as a glTF root node would be.
    xf: DMat4,
    /// Multiplies the light's 2 W/sr; the square of the scale keeps the image unchanged.
    light_gain: f64,
    spheres: SphereModel,
    glass_ior: f32,
}

impl Default for RoomSpec {
    fn default() -> Self {
        RoomSpec {
            xf: DMat4::IDENTITY,
            light_gain: 1.0,
            spheres: SphereModel::Analytic,
            glass_ior: 1.5,
        }
    }
}

/// The default room of `models/` (see `models/README.md`): 2 m Cornell-style room open
/// towards +z, a mirror and a glass sphere of radius 0.35, a 2 W/sr point light at
/// (0, 1.8, 0), camera at (0, 1, 3.4) looking down −z with a 40° vertical field of view.
fn room(spec: &RoomSpec) -> (Scene, Camera) {
    let mut b = builder();
    let white = b.add_material(diffuse("white", Vec3::splat(0.75)));
    let red = b.add_material(diffuse("red", Vec3::new(0.63, 0.065, 0.05)));
    let green = b.add_material(diffuse("green", Vec3::new(0.14, 0.45, 0.091)));
    let mirror_m = b.add_material(mirror(0.95));
    let glass_m = b.add_material(glass(spec.glass_ior));
    let xf = spec.xf;
    let walls = [
        ([-1.0, 0.0, -1.0], [0.0, 0.0, 2.0], [2.0, 0.0, 0.0], white),
        ([-1.0, 2.0, -1.0], [2.0, 0.0, 0.0], [0.0, 0.0, 2.0], white),
        ([-1.0, 0.0, -1.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0], white),
        ([-1.0, 0.0, -1.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0], red),
        ([1.0, 0.0, -1.0], [0.0, 0.0, 2.0], [0.0, 2.0, 0.0], green),
    ];
    for (c, u, v, m) in walls {
        b.add_mesh(quad(c, u, v, m), xf, "wall", SphereHint::Detect);
    }
    add_sphere(
        &mut b,
        spec.spheres,
        xf,
        DVec3::new(-0.45, 0.35, -0.3),
        0.35,
        mirror_m,
    );
    add_sphere(
        &mut b,
        spec.spheres,
        xf,
        DVec3::new(0.45, 0.35, 0.25),
        0.35,
        glass_m,
    );
    b.add_light(
        Light::Point {
            position: Vec3::new(0.0, 1.8, 0.0),
            intensity: Vec3::splat((2.0 * spec.light_gain) as f32),
        },
        xf,
    );
    b.add_camera(
        "Camera",
        xf * DMat4::from_translation(DVec3::new(0.0, 1.0, 3.4)),
        40f32.to_radians(),
        Some(1.0),
    );
    let scene = b.finish().expect("the room builds");
    let cam = scene.cameras[0].clone();
    (scene, cam)
}

/// A camera given in world (file) coordinates, moved into the scene's re-centred frame.
fn camera(scene: &Scene, from: DVec3, at: DVec3, yfov_deg: f32) -> Camera {
    let off = scene.world_offset;
    let up = if (at - from).normalize().y.abs() > 0.99 {
        Vec3::Z
    } else {
        Vec3::Y
    };
    Camera::look_at(
        "test",
        (from - off).as_vec3(),
        (at - off).as_vec3(),
        up,
        yfov_deg.to_radians(),
    )
    .expect("valid camera")
}

fn setup(
    scene: Scene,
    camera: Camera,
    size: u32,
    spp: u32,
    kind: IntegratorKind,
    max_depth: u32,
) -> Setup {
    Setup {
        scene,
        camera,
        width: size,
        height: size,
        spp,
        integrator: kind,
        max_depth,
        seed: 7,
        sampler: Default::default(),
    }
}

/// Renders and checks what every render must satisfy: no NaN/Inf pixel and no camera sample
/// dropped for being non-finite (the film hides dropped samples, so count them too).
fn render_ok(s: &Setup, opts: &RenderOptions) -> (Film, Duration) {
    let t = Instant::now();
    let (film, stats) = render::render(s, opts).expect("render");
    let dt = t.elapsed();
    assert_eq!(film.nonfinite_count(), 0, "non-finite pixels");
    assert_eq!(
        stats.dropped_samples, 0,
        "camera samples with a non-finite radiance"
    );
    (film, dt)
}

fn default_opts() -> RenderOptions {
    RenderOptions::default()
}

fn rgb(film: &Film, i: usize) -> Vec3 {
    let p = film.beauty[i];
    Vec3::new(p[0], p[1], p[2])
}

fn luminance(film: &Film, i: usize) -> f32 {
    let p = film.beauty[i];
    (p[0] + p[1] + p[2]) / 3.0
}

/// Mean 8×8-block relative error of `a` against the reference `b`, as `snell compare`
/// defines it: per block |A − B| / (|B| + 0.01·mean(b)), averaged over blocks.
fn block_error(a: &Film, b: &Film) -> f64 {
    let (w, h) = (b.width() as usize, b.height() as usize);
    assert_eq!((a.width() as usize, a.height() as usize), (w, h));
    let mean_b = b.mean_rgb().iter().sum::<f64>() / 3.0;
    let eps = 0.01 * mean_b.abs();
    let mut sum = 0.0;
    let mut blocks = 0usize;
    for by in (0..h).step_by(8) {
        for bx in (0..w).step_by(8) {
            let (mut sa, mut sb, mut n) = (0.0f64, 0.0f64, 0usize);
            for y in by..(by + 8).min(h) {
                for x in bx..(bx + 8).min(w) {
                    let i = y * w + x;
                    for c in 0..3 {
                        sa += a.beauty[i][c] as f64;
                        sb += b.beauty[i][c] as f64;
                    }
                    n += 3;
                }
            }
            let (ma, mb) = (sa / n as f64, sb / n as f64);
            sum += (ma - mb).abs() / (mb.abs() + eps);
            blocks += 1;
        }
    }
    sum / blocks as f64
}

// =============================================================================================
// Case 1: shadow acne and self-intersection across scale, far from the origin
// =============================================================================================

/// The room scaled by `s` about the origin and moved to (1e5, 1e5, 1e5): the builder composes
/// in f64 and re-centres before converting to f32, and the ray offsets follow the
/// floating-point error of each hit, so the image must not change (same seed: the same
/// samples, only the units differ).
#[test]
fn case1_room_renders_alike_at_every_scale_far_from_the_origin() {
    let t0 = Instant::now();
    let far = DVec3::splat(1e5);
    for (kind, size, spp, depth) in [
        (IntegratorKind::Whitted, 96, 4, 8),
        (IntegratorKind::Path, 48, 16, 16),
    ] {
        let (scene, cam) = room(&RoomSpec::default());
        let (reference, _) = render_ok(&setup(scene, cam, size, spp, kind, depth), &default_opts());
        for s in [1e-4, 1e-3, 1e-2, 1e-1, 1e1, 1e2, 1e3, 1e4, 1e5] {
            let spec = RoomSpec {
                xf: DMat4::from_translation(far) * DMat4::from_scale(DVec3::splat(s)),
                light_gain: s * s,
                ..RoomSpec::default()
            };
            let (scene, cam) = room(&spec);
            let (img, _) = render_ok(&setup(scene, cam, size, spp, kind, depth), &default_opts());
            let e = block_error(&img, &reference);
            let ratio = img.mean_rgb()[0] / reference.mean_rgb()[0];
            eprintln!("case 1 {kind:?} scale {s:e} at 1e5: block error {:.5}%, brightness ratio {ratio:.6}", e * 100.0);
            assert!(e < 0.01, "{kind:?} scale {s}: block error {e}");
            assert!(
                (ratio - 1.0).abs() < 0.01,
                "{kind:?} scale {s}: brightness {ratio}"
            );
        }
    }
    eprintln!("case 1 took {:.1?}", t0.elapsed());
}

/// The acceptance sweep of issue 5, through the file loader rather than the builder: the
/// default room file `models/room.gltf` with every node under one parent scaled by 1e-3 and
/// 1e4 and translated to (1e5, 1e5, 1e5) (the light's intensity scaled by the square of the
/// scale), rendered from its own (equally transformed) camera, must stay within 1 % 8×8-block
/// error of the untransformed file's render, with no NaN or Inf pixel.
#[test]
fn case1_default_room_file_scaled_and_far_matches_scale_one() {
    let t0 = Instant::now();
    let models = Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
    let dir = scratch::fresh("snell-stability-sweep");
    std::fs::copy(models.join("room.bin"), dir.join("room.bin")).expect("copy room.bin");
    let gltf: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(models.join("room.gltf")).expect("room.gltf"),
    )
    .expect("json");
    let file_for = |scale: f64, offset: f64| {
        let mut g = gltf.clone();
        let roots = g["scenes"][0]["nodes"].clone();
        let nodes = g["nodes"].as_array_mut().expect("nodes");
        nodes.push(serde_json::json!({
            "name": "world",
            "scale": [scale, scale, scale],
            "translation": [offset, offset, offset],
            "children": roots,
        }));
        let parent = nodes.len() - 1;
        g["scenes"][0]["nodes"] = serde_json::json!([parent]);
        for l in g["extensions"]["KHR_lights_punctual"]["lights"]
            .as_array_mut()
            .expect("lights")
        {
            let i = l["intensity"].as_f64().expect("intensity");
            l["intensity"] = serde_json::json!(i * scale * scale);
        }
        let path = dir.join(format!("room_{scale:e}_{offset:e}.gltf"));
        std::fs::write(&path, serde_json::to_string(&g).unwrap()).expect("write gltf");
        path
    };
    for (kind, size, spp) in [
        (IntegratorKind::Whitted, 96, 4),
        (IntegratorKind::Path, 64, 16),
    ] {
        let render_file = |path: &Path| {
            let scene = snell::scene::load(path, &LoadOptions::default()).expect("load");
            let o = render::SetupOptions {
                width: Some(size),
                height: Some(size),
                spp: Some(spp),
                integrator: kind,
                seed: 3,
                ..Default::default()
            };
            let s = render::resolve(scene, &o).expect("setup");
            render_ok(&s, &default_opts()).0
        };
        let reference = render_file(&file_for(1.0, 0.0));
        for scale in [1e-3, 1e4] {
            let img = render_file(&file_for(scale, 1e5));
            let e = block_error(&img, &reference);
            eprintln!(
                "case 1 file sweep {kind:?} scale {scale:e} at 1e5: block error {:.5}%",
                e * 100.0
            );
            assert!(e < 0.01, "{kind:?} scale {scale:e}: block error {e}");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    eprintln!("case 1 (file sweep) took {:.1?}", t0.elapsed());
}

// =============================================================================================
// Case 2: watertightness
// =============================================================================================

/// Fills every hole of a mesh with a fan around the centroid of the hole's boundary loop,
/// oriented like the surrounding triangles. Vertices are identified by exact position.
fn close_holes(p: &mut Vec<Vec3>, f: &mut Vec<[u32; 3]>) {
    let mut id: HashMap<[u32; 3], u32> = HashMap::new();
    let canon: Vec<u32> = (0..p.len())
        .map(|i| {
            *id.entry(p[i].to_array().map(f32::to_bits))
                .or_insert(i as u32)
        })
        .collect();
    for t in f.iter_mut() {
        *t = t.map(|i| canon[i as usize]);
    }
    let mut directed: HashMap<(u32, u32), u32> = HashMap::new();
    for t in f.iter() {
        for k in 0..3 {
            *directed.entry((t[k], t[(k + 1) % 3])).or_insert(0) += 1;
        }
    }
    // Boundary edges a→b have no b→a; the hole is walked along them.
    let mut next: HashMap<u32, Vec<u32>> = HashMap::new();
    for &(a, b) in directed.keys() {
        if !directed.contains_key(&(b, a)) {
            next.entry(a).or_default().push(b);
        }
    }
    let starts: Vec<u32> = {
        let mut s: Vec<u32> = next.keys().copied().collect();
        s.sort_unstable();
        s
    };
    for s in starts {
        while let Some(b0) = next.get_mut(&s).and_then(|v| v.pop()) {
            let mut lp = vec![s];
            let mut cur = b0;
            while cur != s {
                lp.push(cur);
                cur = match next.get_mut(&cur).and_then(|v| v.pop()) {
                    Some(n) => n,
                    None => break,
                };
            }
            let c = lp.iter().map(|&i| p[i as usize].as_dvec3()).sum::<DVec3>() / lp.len() as f64;
            p.push(c.as_vec3());
            let ci = (p.len() - 1) as u32;
            for k in 0..lp.len() {
                let (a, b) = (lp[k], lp[(k + 1) % lp.len()]);
                f.push([b, a, ci]);
            }
        }
    }
}

/// Rays from each origin to each target: (rays, escapes). A ray escapes when the occlusion
/// query or the closest-hit query reports nothing (from inside a closed mesh both must hit).
fn count_escapes(
    scene: &Scene,
    test: TriangleTest,
    origins: &[Vec3],
    targets: &[Vec3],
) -> (u64, u64) {
    let mut accel = Accel::build(scene);
    accel.triangle_test = test;
    let accel = &accel;
    origins
        .iter()
        .map(|&o| {
            targets
                .par_chunks(4096)
                .map(|chunk| {
                    let (mut n, mut e) = (0u64, 0u64);
                    for &q in chunk {
                        let Some(d) = (q - o).try_normalize() else {
                            continue;
                        };
                        let ray = Ray::new(o, d);
                        n += 1;
                        if !accel.occluded(&ray) || accel.intersect(&ray).is_none() {
                            e += 1;
                        }
                    }
                    (n, e)
                })
                .reduce(|| (0, 0), |a, b| (a.0 + b.0, a.1 + b.1))
        })
        .fold((0, 0), |a, b| (a.0 + b.0, a.1 + b.1))
}

/// Points strictly inside a closed mesh: candidates whose exact (f64) crossing count is odd
/// along three unrelated directions.
fn interior_points(p: &[Vec3], f: &[[u32; 3]], want: usize) -> Vec<Vec3> {
    let (lo, hi) = p
        .iter()
        .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(a, b), q| {
            (a.min(*q), b.max(*q))
        });
    let dirs = [
        Vec3::new(0.31, 0.87, -0.38).normalize(),
        Vec3::new(-0.72, 0.12, 0.68).normalize(),
        Vec3::new(0.05, -0.64, -0.77).normalize(),
    ];
    let mut s = snell::sampling::Sampler::new(3, 5, 11);
    let mut out = vec![];
    for _ in 0..400 {
        let c = lo
            + (hi - lo) * Vec3::new(s.next_f32(), s.next_f32(), s.next_f32()) * 0.8
            + (hi - lo) * 0.1;
        let inside = dirs.iter().all(|d| {
            let n = f
                .iter()
                .filter(|t| triangle::hits_exact(c, *d, &t.map(|i| p[i as usize])))
                .count();
            n % 2 == 1
        });
        if inside {
            out.push(c);
            if out.len() == want {
                break;
            }
        }
    }
    out
}

/// The bunny of `../shared/scenes/meshes-classic` (or `$SNELL_SHARED_SCENES/meshes-classic`,
/// as `tests/mitsuba.rs` finds the shared scenes), its holes (the scan's open bottom) closed.
/// A missing file fails the test: it never skips.
fn bunny() -> (Vec<Vec3>, Vec<[u32; 3]>) {
    let dir = std::env::var_os("SNELL_SHARED_SCENES")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/scenes"));
    let path = dir.join("meshes-classic/stanford-bunny.obj");
    let scene = snell::scene::obj::load(
        &path,
        &LoadOptions {
            auto_spheres: false,
            ..LoadOptions::default()
        },
    )
    .unwrap_or_else(|e| {
        panic!(
            "{}: {e}; set SNELL_SHARED_SCENES to the shared scenes folder",
            path.display()
        )
    });
    let mut p = vec![];
    let mut f = vec![];
    for m in &scene.meshes {
        let base = p.len() as u32;
        p.extend_from_slice(&m.positions);
        f.extend(m.indices.iter().map(|t| t.map(|i| i + base)));
    }
    close_holes(&mut p, &mut f);
    (p, f)
}

/// Triangles as vertex indices.
type Faces = Vec<[u32; 3]>;

/// From inside closed meshes — an icosphere, a welded UV sphere, the bunny, and meshes 1e5 from
/// the origin in raw f32 — rays aimed exactly at every vertex and at points of every edge must
/// all hit the surface with the watertight test (Möller–Trumbore lets some through: the chart).
#[test]
fn case2_rays_from_inside_closed_meshes_never_escape() {
    let t0 = Instant::now();
    let mut cases: Vec<(String, Vec<Vec3>, Faces, u32)> = vec![];
    let (ip, ifc) = icosphere(4);
    cases.push((
        "icosphere L4".into(),
        ip.iter().map(|q| q.as_vec3()).collect(),
        ifc.clone(),
        6,
    ));
    let (up, un, uf) = uv_sphere(DVec3::ZERO, 1.0, 48, 24);
    let _ = un;
    let (wp, wf) = weld(&up, &uf, 1e-9);
    cases.push((
        "UV sphere 48x24 (welded)".into(),
        wp.iter().map(|q| q.as_vec3()).collect(),
        wf,
        6,
    ));
    // Far from the origin in f32: vertices snap to a grid of 1/128 (radius 1) or stay fine
    // enough (radius 100); some triangles become slivers or collapse, the surface stays closed.
    for (r, name) in [
        (1.0, "icosphere r=1 at 1e5 (raw f32)"),
        (100.0, "icosphere r=100 at 1e5 (raw f32)"),
    ] {
        let c = DVec3::new(1e5, -1e5, 1e5);
        cases.push((
            name.into(),
            ip.iter().map(|q| (c + *q * r).as_vec3()).collect(),
            ifc.clone(),
            6,
        ));
    }
    let (bp, bf) = bunny();
    cases.push(("bunny (holes closed)".into(), bp, bf, 2));
    let mut total = 0;
    for (name, p, f, per_edge) in cases {
        assert!(is_closed(&p, &f), "{name} is not closed");
        let mut origins = interior_points(&p, &f, 2);
        // The centre of the bounds, when inside (spheres), is the classic worst case: rays
        // through vertices hit fans of triangles head-on.
        let (lo, hi) = p
            .iter()
            .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(a, b), q| {
                (a.min(*q), b.max(*q))
            });
        if !name.starts_with("bunny") {
            origins.push((lo + hi) * 0.5);
        }
        assert!(!origins.is_empty(), "{name}: no interior point found");
        let tg = targets(&p, &f, per_edge);
        let scene = raw_scene(p, f);
        let (n, e) = count_escapes(&scene, TriangleTest::Watertight, &origins, &tg);
        eprintln!(
            "case 2 {name}: {e} escapes in {n} rays ({} origins)",
            origins.len()
        );
        assert_eq!(e, 0, "{name}: {e} of {n} rays escaped");
        total += n;
    }
    assert!(total >= 100_000, "only {total} rays");
    eprintln!("case 2: {total} rays, took {:.1?}", t0.elapsed());
}

// =============================================================================================
// Case 3: shading normals on coarse meshes
// =============================================================================================

const COARSE: [(u32, u32); 4] = [(8, 4), (16, 8), (32, 16), (64, 32)];

/// A coarse smooth sphere of `material` at the origin, radius 1, alone in an environment of
/// radiance `background`, seen from (0.3, 0.2, 3.2).
fn lone_sphere(m: Material, model: SphereModel, background: Vec3) -> (Scene, Camera) {
    let mut b = builder();
    let mi = b.add_material(m);
    add_sphere(&mut b, model, DMat4::IDENTITY, DVec3::ZERO, 1.0, mi);
    b.set_background(background);
    let scene = b.finish().unwrap();
    let cam = camera(&scene, DVec3::new(0.3, 0.2, 3.2), DVec3::ZERO, 42.0);
    (scene, cam)
}

/// Mirror and glass spheres of 8×4 … 64×32 smooth-shaded segments in a white environment
/// (Whitted): every reflected or refracted ray must leave on the side of the geometric surface
/// it was meant for, so every pixel sees the environment — no black pixel, no NaN. Taking
/// the shading normal at face value sends reflections into the mesh (black pixels).
#[test]
fn case3_coarse_smooth_mirror_and_glass_spheres_have_no_black_pixels() {
    let t0 = Instant::now();
    for (seg, rings) in COARSE {
        // The mirror must show the environment exactly. Glass may lose a little: with smooth
        // normals on a coarse polyhedron a few refracted rays fall into endless total internal
        // reflection orbits (measured: the darkest 8×4 pixel keeps 0.68), which no depth limit
        // recovers — so the glass is held to its mean.
        // The mirror is one-sided, so a reflection sent through the facet would find black.
        let one_sided_mirror = Material {
            double_sided: false,
            two_sided_emission: false,
            absorption: Vec3::ZERO,
            alpha: Default::default(),
            ..mirror(1.0)
        };
        for (name, m, mean_floor) in [
            ("mirror", one_sided_mirror, 0.9999),
            ("glass", glass(1.5), 0.99),
        ] {
            let (scene, cam) = lone_sphere(m, SphereModel::Mesh(seg, rings), Vec3::ONE);
            let s = setup(scene, cam, 64, 4, IntegratorKind::Whitted, 16);
            let (film, _) = render_ok(&s, &default_opts());
            let n = film.beauty.len();
            let min = (0..n)
                .map(|i| luminance(&film, i))
                .fold(f32::INFINITY, f32::min);
            let max = (0..n).map(|i| luminance(&film, i)).fold(0.0f32, f32::max);
            let dark = (0..n).filter(|&i| luminance(&film, i) < 0.5).count();
            let mean = film.mean_rgb()[0];
            eprintln!("case 3 {name} {seg}x{rings}: mean {mean:.5} min {min:.4} max {max:.4}, {dark} pixels below 0.5");
            assert_eq!(dark, 0, "{name} {seg}x{rings}: black pixels");
            assert!(
                mean >= mean_floor && max <= 1.0 + 1e-4,
                "{name} {seg}x{rings}: mean {mean}, max {max}"
            );
            if name == "mirror" {
                assert!(min >= 0.999, "mirror {seg}x{rings}: darkest pixel {min}");
            }
        }
    }
    eprintln!("case 3 (spheres) took {:.1?}", t0.elapsed());
}

/// A smooth-shaded quad in y = 0 whose vertex normals lean 60° towards +x, lit by a point
/// light below the plane but inside the leaning normals' hemisphere: no light may arrive
/// through the geometric surface (diffuse shading, mirror reflection, both integrators).
#[test]
fn case3_shading_normals_leak_no_light_through_the_surface() {
    let lean = Vec3::new(60f32.to_radians().sin(), 60f32.to_radians().cos(), 0.0);
    for (name, m) in [
        ("diffuse", diffuse("d", Vec3::ONE)),
        ("mirror", mirror(1.0)),
    ] {
        let mut b = builder();
        let mi = b.add_material(Material {
            double_sided: false,
            two_sided_emission: false,
            absorption: Vec3::ZERO,
            alpha: Default::default(),
            ..m
        });
        let light = b.add_material(emitter(Vec3::splat(10.0)));
        b.add_mesh(
            Arc::new(LocalMesh {
                name: "bent".into(),
                positions: vec![
                    Vec3::new(-1.0, 0.0, 1.0),
                    Vec3::new(1.0, 0.0, 1.0),
                    Vec3::new(1.0, 0.0, -1.0),
                    Vec3::new(-1.0, 0.0, -1.0),
                ],
                normals: vec![lean; 4],
                uvs: vec![],
                tangents: Vec::new(),
                indices: vec![[0, 1, 2], [0, 2, 3]],
                material: mi,
            }),
            DMat4::IDENTITY,
            "bent",
            SphereHint::Detect,
        );
        // An emitter below the plane (facing up) and a point light below it, both on the side the
        // vertex normals lean to, both behind the geometric surface.
        b.add_mesh(
            quad([3.0, -0.5, 2.0], [0.0, 0.0, -4.0], [4.0, 0.0, 0.0], light),
            DMat4::IDENTITY,
            "lamp",
            SphereHint::Detect,
        );
        b.add_light(
            Light::Point {
                position: Vec3::new(4.0, -0.3, 0.0),
                intensity: Vec3::splat(10.0),
            },
            DMat4::IDENTITY,
        );
        let scene = b.finish().unwrap();
        let cam = camera(&scene, DVec3::new(0.0, 3.0, 0.0), DVec3::ZERO, 30.0);
        for kind in [IntegratorKind::Whitted, IntegratorKind::Path] {
            let s = setup(scene.clone(), cam.clone(), 24, 16, kind, 8);
            let (film, _) = render_ok(&s, &default_opts());
            let lit = (0..film.beauty.len())
                .filter(|&i| film.depth[i].is_finite() && rgb(&film, i).max_element() > 0.0)
                .count();
            eprintln!("case 3 leak {name} {kind:?}: {lit} lit pixels on the plane");
            assert_eq!(
                lit, 0,
                "{name} {kind:?}: light leaked through the geometric surface"
            );
        }
    }
}

/// The shadow-terminator state, reported (not asserted): a diffuse coarse sphere under a point
/// light against the analytic sphere — which fraction of the pixels lit on the analytic sphere
/// are black on the mesh. The cos test against the geometric normal (needed against leaks)
/// turns whole facets black near the terminator: a stair-stepped terminator.
#[test]
fn case3_shadow_terminator_state_is_reported() {
    let render_sphere = |model| {
        let mut b = builder();
        let mi = b.add_material(diffuse("grey", Vec3::splat(0.8)));
        add_sphere(&mut b, model, DMat4::IDENTITY, DVec3::ZERO, 1.0, mi);
        b.add_light(
            Light::Point {
                position: Vec3::new(-6.0, 0.5, 0.0),
                intensity: Vec3::splat(40.0),
            },
            DMat4::IDENTITY,
        );
        let scene = b.finish().unwrap();
        let cam = camera(&scene, DVec3::new(0.0, 0.0, 3.5), DVec3::ZERO, 40.0);
        render_ok(
            &setup(scene, cam, 64, 4, IntegratorKind::Whitted, 4),
            &default_opts(),
        )
        .0
    };
    let analytic = render_sphere(SphereModel::Analytic);
    for (seg, rings) in COARSE {
        let mesh = render_sphere(SphereModel::Mesh(seg, rings));
        let (mut lit, mut lost) = (0, 0);
        for i in 0..analytic.beauty.len() {
            if analytic.beauty[i][3] == 1.0
                && mesh.beauty[i][3] == 1.0
                && luminance(&analytic, i) > 0.0
            {
                lit += 1;
                if luminance(&mesh, i) == 0.0 {
                    lost += 1;
                }
            }
        }
        eprintln!(
            "case 3 terminator {seg}x{rings}: {lost} of {lit} lit pixels black ({:.2}%)",
            100.0 * lost as f64 / lit.max(1) as f64
        );
    }
}

// =============================================================================================
// Case 4: total internal reflection, grazing angles, ior = 1
// =============================================================================================

/// Exactly grazing incidence: Fresnel is total reflection from both sides, and the dielectric
/// branches stay finite (the textbook cos_t = √(1 − sin²) formulas produce 0/0 there).
#[test]
fn case4_fresnel_at_exactly_90_degrees_is_finite_and_total() {
    for eta in [1.0 / 1.5, 1.5, 1.0 / 2.4, 1.333] {
        assert_eq!(fresnel_dielectric(0.0, eta), 1.0, "eta {eta}");
        assert!(fresnel_dielectric(f32::MIN_POSITIVE, eta).is_finite());
        // Exactly at the critical angle from inside.
        if eta > 1.0 {
            let sin_c = 1.0 / eta;
            let cos_c = (1.0 - sin_c * sin_c).sqrt();
            let f = fresnel_dielectric(cos_c, eta);
            assert!(f.is_finite() && (0.0..=1.0).contains(&f), "critical: {f}");
        }
    }
    // A ray skimming the surface, from outside and from inside.
    for front in [true, false] {
        let f = Frame::new(Vec3::X, Vec3::Y, Vec3::Y, front);
        let ((r, fr), t) = bsdf::dielectric_branches(&f, 1.5);
        assert!(r.is_finite() && fr == 1.0, "front {front}: {r} {fr}");
        assert!(t.is_none_or(|(t, w)| t.is_finite() && w.is_finite()));
        assert!(refract(-Vec3::X, Vec3::Y, 1.0 / 1.5).is_none_or(|t| t.is_finite()));
    }
}

/// A glass slab (a box 4 × 0.2 × 4) and a glass sphere seen at grazing angles in a white
/// environment: glass neither absorbs nor emits, so every pixel must show the environment —
/// up to what the depth limit truncates — at any angle, including rays that bounce many times
/// inside (Whitted traces both Fresnel branches; the path tracer picks one).
#[test]
fn case4_glass_at_grazing_angles_conserves_energy() {
    let t0 = Instant::now();
    for shape in ["slab", "sphere", "rod"] {
        let mut b = builder();
        let g = b.add_material(glass(1.5));
        match shape {
            "slab" => b.add_mesh(
                cuboid(
                    DVec3::new(-2.0, -0.1, -2.0),
                    DVec3::new(2.0, 0.1, 2.0),
                    g,
                    false,
                ),
                DMat4::IDENTITY,
                "slab",
                SphereHint::Detect,
            ),
            // A light guide: rays entering its end bounce by total internal reflection along it.
            "rod" => b.add_mesh(
                cuboid(
                    DVec3::new(-0.1, -0.1, -6.0),
                    DVec3::new(0.1, 0.1, 0.0),
                    g,
                    false,
                ),
                DMat4::IDENTITY,
                "rod",
                SphereHint::Detect,
            ),
            _ => b.add_sphere("ball", DVec3::ZERO, 1.0, g),
        }
        b.set_background(Vec3::ONE);
        let scene = b.finish().unwrap();
        let views: Vec<(DVec3, DVec3, f32)> = match shape {
            // Elevation above the slab: 10°, 1°, 0.1° and exactly edge-on.
            "slab" => [10.0f64, 1.0, 0.1, 0.0]
                .iter()
                .map(|a: &f64| {
                    (
                        DVec3::new(0.0, 6.0 * a.to_radians().sin(), 6.0 * a.to_radians().cos()),
                        DVec3::ZERO,
                        30.0,
                    )
                })
                .collect(),
            "rod" => vec![(
                DVec3::new(0.02, 0.01, 0.6),
                DVec3::new(0.0, 0.0, -6.0),
                25.0,
            )],
            // The sphere's silhouette: a narrow view of its grazing rim.
            _ => vec![(DVec3::new(0.0, 0.0, 4.0), DVec3::new(1.0, 0.0, 0.0), 4.0)],
        };
        for (from, at, fov) in views {
            let cam = camera(&scene, from, at, fov);
            for (kind, depth, spp, tol) in [
                (IntegratorKind::Whitted, 64, 2, 2e-3),
                (IntegratorKind::Path, 256, 64, 3e-3),
            ] {
                let s = setup(scene.clone(), cam.clone(), 32, spp, kind, depth);
                let (film, _) = render_ok(&s, &default_opts());
                let n = film.beauty.len();
                let mean = film.mean_rgb()[0];
                let min = (0..n)
                    .map(|i| luminance(&film, i))
                    .fold(f32::INFINITY, f32::min);
                let max = (0..n).map(|i| luminance(&film, i)).fold(0.0f32, f32::max);
                eprintln!("case 4 {shape} from {from:?} {kind:?}: mean {mean:.5}, min {min:.4}, max {max:.4}");
                assert!(
                    (mean - 1.0).abs() < tol,
                    "{shape} {kind:?} {from:?}: mean {mean}"
                );
                if kind == IntegratorKind::Whitted {
                    // Whitted splits deterministically: every pixel is the environment.
                    assert!(
                        min > 0.97 && max < 1.0 + 1e-4,
                        "{shape} {from:?}: range {min}..{max}"
                    );
                }
            }
        }
    }
    eprintln!("case 4 (grazing) took {:.1?}", t0.elapsed());
}

/// Glass of index 1 is no interface at all: the image must equal the image without it —
/// exactly (to rounding) for Whitted in front of emitters (an analytic sphere, a box and a
/// coarse smooth mesh sphere), within noise for the path tracer in the emissive room. (Shadow rays treat any surface as opaque, as Mitsuba's do, so the Whitted
/// scene has no punctual light.)
#[test]
fn case4_glass_of_index_one_vanishes() {
    // Whitted: a checkerboard of emitters seen through an analytic sphere and a flat box.
    let board = |with_glass: bool| {
        let mut b = builder();
        let g = b.add_material(glass(1.0));
        let bright = b.add_material(emitter(Vec3::new(1.0, 0.6, 0.2)));
        let dark = b.add_material(emitter(Vec3::new(0.1, 0.2, 0.9)));
        for j in 0..8 {
            for i in 0..8 {
                let m = if (i + j) % 2 == 0 { bright } else { dark };
                let (x, y) = (-2.0 + i as f64 * 0.5, -2.0 + j as f64 * 0.5);
                b.add_mesh(
                    quad([x, y, -3.0], [0.5, 0.0, 0.0], [0.0, 0.5, 0.0], m),
                    DMat4::IDENTITY,
                    "tile",
                    SphereHint::Detect,
                );
            }
        }
        if with_glass {
            b.add_sphere("ball", DVec3::new(-0.5, 0.2, 0.0), 0.8, g);
            b.add_mesh(
                cuboid(
                    DVec3::new(0.3, -1.2, -1.0),
                    DVec3::new(1.4, 0.4, 0.5),
                    g,
                    false,
                ),
                DMat4::IDENTITY,
                "slab",
                SphereHint::Detect,
            );
            // A coarse smooth-shaded mesh sphere: where its shading normal faces away from the
            // ray, Fresnel and Snell taken at face value reflect totally — index 1 must not.
            add_sphere(
                &mut b,
                SphereModel::Mesh(16, 8),
                DMat4::IDENTITY,
                DVec3::new(0.9, 1.1, -0.5),
                0.5,
                g,
            );
        }
        // A far wall keeps the scene bounds (and so the re-centring) identical.
        b.add_mesh(
            quad([-2.0, -2.0, -3.5], [4.0, 0.0, 0.0], [0.0, 4.0, 0.0], dark),
            DMat4::IDENTITY,
            "back",
            SphereHint::Detect,
        );
        b.add_mesh(
            quad([-2.0, -2.0, 3.0], [0.0, 4.0, 0.0], [4.0, 0.0, 0.0], dark),
            DMat4::IDENTITY,
            "front",
            SphereHint::Detect,
        );
        let scene = b.finish().unwrap();
        let cam = camera(
            &scene,
            DVec3::new(0.1, 0.05, 2.5),
            DVec3::new(0.0, 0.0, -3.0),
            60.0,
        );
        render_ok(
            &setup(scene, cam, 64, 4, IntegratorKind::Whitted, 8),
            &default_opts(),
        )
        .0
    };
    let (with, without) = (board(true), board(false));
    let n = with.beauty.len();
    let max_diff = (0..n)
        .map(|i| (rgb(&with, i) - rgb(&without, i)).abs().max_element())
        .fold(0.0f32, f32::max);
    let differing = (0..n)
        .filter(|&i| (rgb(&with, i) - rgb(&without, i)).abs().max_element() > 1e-4)
        .count();
    eprintln!("case 4 ior=1 Whitted: max difference {max_diff:e}, {differing} of {n} pixels differ by > 1e-4");
    assert!(differing * 1000 <= n, "{differing} pixels differ");
    assert!(max_diff < 0.05);

    // Path tracer: the emissive-ceiling room with and without an index-1 glass sphere.
    let emissive_room = |with_glass: bool, seed: u64| {
        let mut b = builder();
        let white = b.add_material(diffuse("white", Vec3::splat(0.75)));
        let red = b.add_material(diffuse("red", Vec3::new(0.63, 0.065, 0.05)));
        let green = b.add_material(diffuse("green", Vec3::new(0.14, 0.45, 0.091)));
        // The whole ceiling emits: light reaching the floor through the sphere is then found
        // by BSDF sampling often enough for a small test (shadow rays see glass as opaque, so
        // under the sphere only BSDF sampling brings light — unbiased, but noisier).
        let lamp = b.add_material(Material {
            double_sided: false,
            two_sided_emission: false,
            absorption: Vec3::ZERO,
            alpha: Default::default(),
            ..emitter(Vec3::splat(2.0))
        });
        let g = b.add_material(glass(1.0));
        for (c, u, v, m) in [
            ([-1.0, 0.0, -1.0], [0.0, 0.0, 2.0], [2.0, 0.0, 0.0], white),
            ([-1.0, 2.0, -1.0], [2.0, 0.0, 0.0], [0.0, 0.0, 2.0], lamp),
            ([-1.0, 0.0, -1.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0], white),
            ([-1.0, 0.0, -1.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0], red),
            ([1.0, 0.0, -1.0], [0.0, 0.0, 2.0], [0.0, 2.0, 0.0], green),
        ] {
            b.add_mesh(
                quad(c, u, v, m),
                DMat4::IDENTITY,
                "wall",
                SphereHint::Detect,
            );
        }
        if with_glass {
            b.add_sphere("ball", DVec3::new(0.1, 0.6, 0.0), 0.5, g);
        }
        let scene = b.finish().unwrap();
        let cam = camera(
            &scene,
            DVec3::new(0.0, 1.0, 3.4),
            DVec3::new(0.0, 1.0, 0.0),
            40.0,
        );
        let mut s = setup(scene, cam, 32, 128, IntegratorKind::Path, 16);
        s.seed = seed;
        render_ok(&s, &default_opts()).0
    };
    let reference = emissive_room(false, 1);
    let other = emissive_room(false, 2);
    let glass_one = emissive_room(true, 3);
    let noise = block_error(&other, &reference);
    let e = block_error(&glass_one, &reference);
    let ratio = glass_one.mean_rgb()[0] / reference.mean_rgb()[0];
    let noise_ratio = other.mean_rgb()[0] / reference.mean_rgb()[0];
    eprintln!(
        "case 4 ior=1 path: block error {:.3}% (noise floor, other seed: {:.3}%), brightness ratio {ratio:.5} (other seed {noise_ratio:.5})",
        e * 100.0,
        noise * 100.0
    );
    // Under the sphere only BSDF sampling finds the light, so those blocks are noisier than
    // the noise floor measured without the sphere: allow three times it.
    assert!(e < 3.0 * noise + 0.002, "block error {e} vs noise {noise}");
    assert!((ratio - 1.0).abs() < 0.01, "brightness ratio {ratio}");
}

// =============================================================================================
// Case 5: energy conservation (furnace tests)
// =============================================================================================

/// Pixels whose every sample hit the object, and those none of whose samples did.
fn split_coverage(film: &Film) -> (Vec<usize>, Vec<usize>) {
    let n = film.beauty.len();
    (
        (0..n).filter(|&i| film.beauty[i][3] == 1.0).collect(),
        (0..n).filter(|&i| film.beauty[i][3] == 0.0).collect(),
    )
}

fn mean_of(film: &Film, idx: &[usize]) -> f64 {
    idx.iter().map(|&i| luminance(film, i) as f64).sum::<f64>() / idx.len().max(1) as f64
}

/// A lone convex object in a uniform environment L sees only the environment: a surface of
/// albedo ρ reflects ρ·L after one bounce, so white diffuse, perfect mirror and clear glass
/// render as L, grey 0.5 diffuse as 0.5 L (path tracer, long paths allowed). Inside a closed
/// emitting enclosure of albedo ρ every ray sees Le/(1 − ρ), the infinite bounce sum.
#[test]
fn case5_furnace_tests() {
    let t0 = Instant::now();
    let bg = Vec3::ONE;
    let objects: Vec<(&str, Material, f64)> = vec![
        ("white diffuse", diffuse("white", Vec3::ONE), 1.0),
        ("grey 0.5 diffuse", diffuse("grey", Vec3::splat(0.5)), 0.5),
        ("mirror", mirror(1.0), 1.0),
        ("clear glass", glass(1.5), 1.0),
    ];
    for (name, m, expect) in objects {
        for model in [SphereModel::Analytic, SphereModel::Mesh(64, 32)] {
            let (scene, cam) = lone_sphere(m.clone(), model, bg);
            let s = setup(scene, cam, 32, 64, IntegratorKind::Path, 1024);
            let (film, _) = render_ok(&s, &default_opts());
            let (on, off) = split_coverage(&film);
            let (m_on, m_off) = (mean_of(&film, &on), mean_of(&film, &off));
            eprintln!(
                "case 5 {name} {model:?}: object {m_on:.5} (expect {expect}), around it {m_off:.5}"
            );
            // Mesh spheres: shading normals are not the geometric ones, so a few diffuse
            // samples leave below the facet and are dropped (measured: well under 1 %).
            let tol = if model == SphereModel::Analytic {
                2e-3
            } else {
                1e-2
            };
            assert!(
                (m_on - expect).abs() < tol * expect,
                "{name} {model:?}: {m_on} vs {expect}"
            );
            assert!(
                (m_off - 1.0).abs() < 1e-2,
                "{name} {model:?}: background {m_off}"
            );
        }
    }
    // Inside a closed diffuse box of albedo ρ emitting Le everywhere: L = Le / (1 − ρ).
    for rho in [0.5f32, 0.8] {
        let mut b = builder();
        let m = b.add_material(material(
            "wall",
            Bsdf::Diffuse {
                albedo: Vec3::splat(rho),
            },
            Vec3::ONE,
        ));
        b.add_mesh(
            cuboid(DVec3::splat(-1.0), DVec3::splat(1.0), m, true),
            DMat4::IDENTITY,
            "box",
            SphereHint::Detect,
        );
        let scene = b.finish().unwrap();
        let cam = camera(
            &scene,
            DVec3::new(0.2, -0.1, 0.5),
            DVec3::new(-0.3, 0.2, -1.0),
            90.0,
        );
        let s = setup(scene, cam, 24, 128, IntegratorKind::Path, 1024);
        let (film, _) = render_ok(&s, &default_opts());
        let mean = film.mean_rgb()[0];
        let expect = 1.0 / (1.0 - rho as f64);
        eprintln!("case 5 enclosure rho {rho}: {mean:.4} (expect {expect})");
        assert!(
            (mean - expect).abs() < 0.01 * expect,
            "enclosure {rho}: {mean}"
        );
    }
    eprintln!("case 5 took {:.1?}", t0.elapsed());
}

// =============================================================================================
// Case 6: degenerate and extreme input
// =============================================================================================

/// Renders `scene` from `cam` with both integrators: finite, no dropped sample, bounded time.
fn survives(name: &str, scene: &Scene, cam: &Camera) {
    for (kind, depth) in [(IntegratorKind::Whitted, 16), (IntegratorKind::Path, 64)] {
        let s = setup(scene.clone(), cam.clone(), 24, 4, kind, depth);
        let (_, dt) = render_ok(&s, &default_opts());
        eprintln!("case 6 {name} {kind:?}: {dt:.1?}");
        assert!(dt < Duration::from_secs(20), "{name} {kind:?} took {dt:?}");
    }
}

/// Zero-area and needle triangles, duplicate vertices, zero and opposed vertex normals, a ray
/// in the plane of a triangle, spheres of radius 1e-6 and 1e6, a camera inside glass, a light
/// inside a mirror: no NaN/Inf, no panic, no hang.
#[test]
fn case6_degenerate_and_extreme_input() {
    let t0 = Instant::now();
    let base = |b: &mut SceneBuilder| {
        let white = b.add_material(diffuse("white", Vec3::splat(0.7)));
        b.add_mesh(
            quad([-2.0, 0.0, -2.0], [0.0, 0.0, 4.0], [4.0, 0.0, 0.0], white),
            DMat4::IDENTITY,
            "floor",
            SphereHint::Detect,
        );
        b.add_light(
            Light::Point {
                position: Vec3::new(0.3, 2.0, 0.5),
                intensity: Vec3::splat(3.0),
            },
            DMat4::IDENTITY,
        );
        b.set_background(Vec3::splat(0.2));
        white
    };

    // Degenerate triangles, through the builder and straight into the BVH (bypassing the
    // builder's filter).
    let junk = LocalMesh {
        name: "junk".into(),
        positions: vec![
            // zero area: repeated vertex, and three collinear points
            Vec3::new(0.0, 0.5, 0.0),
            Vec3::new(0.0, 0.5, 0.0),
            Vec3::new(0.5, 1.0, 0.0),
            Vec3::new(-0.5, 0.2, 0.0),
            Vec3::new(0.0, 0.4, 0.0),
            Vec3::new(0.5, 0.6, 0.0),
            // needles: 1e4 long and 1e-7 wide, and 1e-3 long and 1e-9 wide
            Vec3::new(-1.0, 0.3, -0.5),
            Vec3::new(1.0, 0.3, -0.5),
            Vec3::new(0.0, 0.3 + 1e-7, -0.5),
            Vec3::new(0.2, 0.8, 0.3),
            Vec3::new(0.201, 0.8, 0.3),
            Vec3::new(0.2005, 0.8 + 1e-9, 0.3),
            // a fan whose centre vertex is duplicated (same position, two indices)
            Vec3::new(-0.6, 0.6, 0.4),
            Vec3::new(-0.6, 0.6, 0.4),
            Vec3::new(-0.3, 0.6, 0.4),
            Vec3::new(-0.6, 0.9, 0.4),
            Vec3::new(-0.9, 0.6, 0.4),
        ],
        // zero normals, opposed normals (interpolating to zero), and fine ones
        normals: vec![
            Vec3::ZERO,
            Vec3::ZERO,
            Vec3::Y,
            Vec3::Z,
            -Vec3::Z,
            Vec3::Z,
            Vec3::Y,
            -Vec3::Y,
            Vec3::Y,
            Vec3::Z,
            Vec3::Z,
            -Vec3::Z,
            Vec3::Z,
            -Vec3::Z,
            Vec3::Z,
            Vec3::ZERO,
            Vec3::Z,
        ],
        uvs: vec![],
        tangents: vec![],
        indices: vec![
            [0, 1, 2],
            [3, 4, 5],
            [6, 7, 8],
            [9, 10, 11],
            [12, 14, 15],
            [13, 15, 16],
            [0, 0, 0],
        ],
        material: 0,
    };
    {
        let mut b = builder();
        let white = base(&mut b);
        let g = b.add_material(glass(1.5));
        let mut m = junk.clone();
        m.material = white;
        b.add_mesh(
            Arc::new(m.clone()),
            DMat4::IDENTITY,
            "junk",
            SphereHint::Detect,
        );
        m.material = g;
        b.add_mesh(
            Arc::new(m),
            DMat4::from_translation(DVec3::new(0.0, 0.0, 0.5)),
            "junk glass",
            SphereHint::Detect,
        );
        let scene = b.finish().unwrap();
        let cam = camera(
            &scene,
            DVec3::new(0.0, 0.7, 2.0),
            DVec3::new(0.0, 0.5, 0.0),
            50.0,
        );
        survives("degenerate triangles (builder)", &scene, &cam);
        // The same triangles straight into the BVH, with the degenerate ones kept.
        let mut raw = scene.clone();
        raw.meshes.push(Mesh {
            name: "raw junk".into(),
            positions: junk
                .positions
                .iter()
                .map(|p| *p - scene.world_offset.as_vec3())
                .collect(),
            normals: junk.normals.iter().map(|n| n.normalize_or_zero()).collect(),
            uvs: vec![],
            tangents: Vec::new(),
            indices: junk.indices.clone(),
            material: white,
        });
        survives("degenerate triangles (raw)", &raw, &cam);
        // Camera rays exactly in the plane of the floor (y = 0), and along a needle.
        let grazing = camera(
            &scene,
            DVec3::new(0.0, 0.0, 3.0),
            DVec3::new(0.0, 0.0, 0.0),
            30.0,
        );
        survives("rays in the floor's plane", &raw, &grazing);
        let along = camera(
            &scene,
            DVec3::new(-3.0, 0.3, -0.5),
            DVec3::new(1.0, 0.3, -0.5),
            10.0,
        );
        survives("rays along a needle", &raw, &along);
    }

    // Ray–triangle tests on rays parallel to the plane, through the edge and the vertex.
    let tri = [
        Vec3::new(0.0, 0.0, 0.0),
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::new(0.0, 1.0, 0.0),
    ];
    for (o, d) in [
        (Vec3::new(-1.0, 0.2, 0.0), Vec3::X),
        (Vec3::new(-1.0, 0.0, 0.0), Vec3::X),
        (Vec3::new(0.5, -1.0, 0.0), Vec3::Y),
        (
            Vec3::new(-1.0, -1.0, 0.0),
            Vec3::new(1.0, 1.0, 0.0).normalize(),
        ),
    ] {
        let h = triangle::intersect_watertight(
            o,
            &triangle::RayShear::new(d),
            &tri,
            0.0,
            f32::INFINITY,
        );
        assert!(h.is_none_or(|h| h.t.is_finite() && h.b.iter().all(|b| b.is_finite())));
        let h = triangle::intersect_moller_trumbore(o, d, &tri, 0.0, f32::INFINITY);
        assert!(h.is_none_or(|h| h.t.is_finite()));
    }

    // Directions with −0.0 components — what `-Vec3::Y`, or a sun pointing straight down,
    // gives: the BVH must find what such rays hit, and the overhead sun must cast shadows.
    {
        let mut b = builder();
        let white = b.add_material(diffuse("white", Vec3::splat(0.7)));
        b.add_mesh(
            quad([-2.0, 0.0, -2.0], [0.0, 0.0, 4.0], [4.0, 0.0, 0.0], white),
            DMat4::IDENTITY,
            "floor",
            SphereHint::Detect,
        );
        b.add_mesh(
            cuboid(
                DVec3::new(-0.3, 0.5, -0.3),
                DVec3::new(0.3, 0.8, 0.3),
                white,
                false,
            ),
            DMat4::IDENTITY,
            "box",
            SphereHint::Detect,
        );
        b.add_light(
            Light::Directional {
                direction: Vec3::new(0.0, -1.0, 0.0),
                irradiance: Vec3::splat(3.0),
            },
            DMat4::IDENTITY,
        );
        let scene = b.finish().unwrap();
        let accel = Accel::build(&scene);
        let o = Vec3::new(1.0, 2.0, 1.0) - scene.world_offset.as_vec3();
        for d in [
            -Vec3::Y,
            Vec3::new(-0.0, -1.0, 0.0),
            Vec3::new(0.0, -1.0, -0.0),
            Vec3::new(-0.0, -1.0, -0.0),
        ] {
            let ray = Ray::new(o, d);
            assert!(
                accel.intersect(&ray).is_some() && accel.occluded(&ray),
                "ray along {d:?} misses the floor"
            );
        }
        // From low on the side, the floor under the box: in the box's shadow.
        let cam = camera(&scene, DVec3::new(2.5, 0.3, 0.0), DVec3::ZERO, 10.0);
        let (film, _) = render_ok(
            &setup(scene, cam, 33, 4, IntegratorKind::Whitted, 4),
            &default_opts(),
        );
        let under = luminance(&film, 16 * 33 + 16);
        eprintln!("case 6 floor under the box, sun straight overhead: {under}");
        assert_eq!(under, 0.0, "the overhead sun casts no shadow");
    }

    // Tiny and huge spheres: radius 1e-6 seen from 3e-6 away (it fills the view), and a
    // planet of radius 1e6 under the scene.
    {
        let mut b = builder();
        base(&mut b);
        let m = b.add_material(mirror(0.9));
        let g = b.add_material(glass(1.5));
        b.add_sphere("tiny mirror", DVec3::new(0.3, 0.5, 0.0), 1e-6, m);
        b.add_sphere("tiny glass", DVec3::new(-0.3, 0.5, 0.0), 1e-6, g);
        let scene = b.finish().unwrap();
        let cam = camera(
            &scene,
            DVec3::new(0.3, 0.5, 3e-6),
            DVec3::new(0.3, 0.5, 0.0),
            60.0,
        );
        survives("mirror sphere r=1e-6 filling the view", &scene, &cam);
        let cam = camera(
            &scene,
            DVec3::new(-0.3, 0.5, 3e-6),
            DVec3::new(-0.3, 0.5, 0.0),
            60.0,
        );
        survives("glass sphere r=1e-6 filling the view", &scene, &cam);
        let cam = camera(
            &scene,
            DVec3::new(0.0, 1.0, 3.0),
            DVec3::new(0.0, 0.5, 0.0),
            40.0,
        );
        survives("spheres r=1e-6 far away", &scene, &cam);
    }
    {
        let mut b = builder();
        let white = base(&mut b);
        let g = b.add_material(glass(1.5));
        b.add_sphere("planet", DVec3::new(0.0, -1e6, 0.0), 1e6, white);
        b.add_sphere("ball", DVec3::new(0.0, 0.5, 0.0), 0.5, g);
        let scene = b.finish().unwrap();
        let cam = camera(
            &scene,
            DVec3::new(0.0, 1.0, 3.0),
            DVec3::new(0.0, 0.3, 0.0),
            40.0,
        );
        survives("planet r=1e6", &scene, &cam);
        let cam = camera(
            &scene,
            DVec3::new(0.0, 3e6, 0.0),
            DVec3::new(0.0, 0.0, 0.0),
            60.0,
        );
        survives("planet r=1e6 from space", &scene, &cam);
    }

    // A camera inside a glass sphere, and a light inside a closed mirror sphere (and the
    // camera in there with it: endless reflections, cut by the depth limit and roulette).
    {
        let mut b = builder();
        base(&mut b);
        let g = b.add_material(glass(1.5));
        let m = b.add_material(mirror(1.0));
        b.add_sphere("glass", DVec3::new(-0.6, 0.6, 0.0), 0.5, g);
        b.add_sphere("mirror", DVec3::new(0.8, 0.6, 0.0), 0.5, m);
        b.add_light(
            Light::Point {
                position: Vec3::new(0.8, 0.6, 0.1),
                intensity: Vec3::splat(5.0),
            },
            DMat4::IDENTITY,
        );
        let scene = b.finish().unwrap();
        let inside_glass = camera(
            &scene,
            DVec3::new(-0.5, 0.7, 0.1),
            DVec3::new(0.0, 0.5, -2.0),
            70.0,
        );
        survives("camera inside glass", &scene, &inside_glass);
        let inside_mirror = camera(
            &scene,
            DVec3::new(0.8, 0.6, -0.2),
            DVec3::new(0.8, 0.6, 1.0),
            70.0,
        );
        survives(
            "camera and light inside a mirror sphere",
            &scene,
            &inside_mirror,
        );
        let outside = camera(
            &scene,
            DVec3::new(0.0, 1.5, 3.0),
            DVec3::new(0.0, 0.5, 0.0),
            40.0,
        );
        survives(
            "light inside a mirror sphere, seen from outside",
            &scene,
            &outside,
        );
    }
    eprintln!("case 6 took {:.1?}", t0.elapsed());
}

// =============================================================================================
// Case 7: tessellated versus analytic sphere
// =============================================================================================

/// A diffuse analytic sphere under a point light matches the closed form L = ρ/π · I cosθ / d²
/// at pixel centres, which no tessellation does exactly; tessellated spheres converge to the
/// analytic render as the tessellation grows; the analytic sphere is one BVH primitive.
#[test]
fn case7_analytic_sphere_is_exact_and_tessellations_converge_to_it() {
    let t0 = Instant::now();
    let (rho, intensity) = (0.8f32, 30.0f32);
    let light = DVec3::new(2.0, 3.0, 4.0);
    let centre = DVec3::new(0.1, -0.2, 0.0);
    let radius = 1.0;
    let scene_for = |model| {
        let mut b = builder();
        let mi = b.add_material(diffuse("grey", Vec3::splat(rho)));
        add_sphere(&mut b, model, DMat4::IDENTITY, centre, radius, mi);
        b.add_light(
            Light::Point {
                position: light.as_vec3(),
                intensity: Vec3::splat(intensity),
            },
            DMat4::IDENTITY,
        );
        let scene = b.finish().unwrap();
        let cam = camera(&scene, DVec3::new(0.0, 0.0, 4.0), DVec3::ZERO, 40.0);
        (scene, cam)
    };
    let size = 64;
    let (scene, cam) = scene_for(SphereModel::Analytic);
    // 256 samples: the jittered box filter over a shading gradient is otherwise ±2 % noisy.
    let spp = 256;
    let s = setup(
        scene.clone(),
        cam.clone(),
        size,
        spp,
        IntegratorKind::Whitted,
        4,
    );
    let (analytic, _) = render_ok(&s, &default_opts());
    // Closed form at pixel centres well inside the lit part of the sphere.
    let off = scene.world_offset;
    let mut checked = 0;
    for y in (4..size).step_by(6) {
        for x in (4..size).step_by(6) {
            // The pixel is the box-filtered average of the closed form over its footprint
            // (an 8×8 grid of positions); pixels near the silhouette or the terminator, where
            // the footprint straddles two regimes, are skipped.
            let mut acc = 0.0;
            let mut ok = true;
            for k in 0..64 {
                let pos = Vec2::new(
                    x as f32 + ((k % 8) as f32 + 0.5) / 8.0,
                    y as f32 + ((k / 8) as f32 + 0.5) / 8.0,
                );
                let ray = render::camera_ray(&cam, size, size, pos);
                let (o, d) = (ray.o.as_dvec3() + off, ray.d.as_dvec3());
                let f = o - centre;
                let bq = f.dot(d);
                let disc = bq * bq - (f.length_squared() - radius * radius);
                if disc <= 0.0 {
                    ok = false;
                    break;
                }
                let p = o + d * (-bq - disc.sqrt());
                let n = (p - centre).normalize();
                let to_l = light - p;
                let cos = n.dot(to_l.normalize());
                if cos < 0.2 || n.dot(-d) < 0.3 {
                    ok = false;
                    break;
                }
                acc += rho as f64 / std::f64::consts::PI * intensity as f64 * cos
                    / to_l.length_squared();
            }
            if !ok {
                continue;
            }
            let expect = acc / 64.0;
            let got = luminance(&analytic, (y * size + x) as usize) as f64;
            assert!(
                (got - expect).abs() < 0.01 * expect,
                "pixel {x},{y}: {got} vs {expect}"
            );
            checked += 1;
        }
    }
    assert!(checked > 20, "only {checked} pixels checked");
    let mem_analytic = Accel::build(&scene).memory_bytes();
    let mut errors = vec![];
    for (seg, rings) in [(8, 4), (16, 8), (32, 16), (64, 32), (128, 64)] {
        let (scene, cam) = scene_for(SphereModel::Mesh(seg, rings));
        let mem = Accel::build(&scene).memory_bytes();
        let s = setup(scene, cam, size, 64, IntegratorKind::Whitted, 4);
        let (film, dt) = render_ok(&s, &default_opts());
        let e = block_error(&film, &analytic);
        eprintln!("case 7 {seg}x{rings}: block error {:.3}%, {mem} bytes (analytic {mem_analytic}), {dt:.1?}", e * 100.0);
        assert!(mem > mem_analytic);
        errors.push(e);
    }
    // Converging: each doubling at least does not get worse, and the finest is 10× better
    // than the coarsest.
    for w in errors.windows(2) {
        assert!(w[1] <= w[0] * 1.05 + 1e-5, "errors {errors:?}");
    }
    assert!(
        errors[errors.len() - 1] * 10.0 < errors[0],
        "errors {errors:?}"
    );
    eprintln!("case 7 took {:.1?}", t0.elapsed());
}

// Keep an eye on the offsets API the charts compare (fixed ε must stay selectable).
#[allow(dead_code)]
fn _offsets_stay_selectable() -> [RayOffset; 2] {
    [RayOffset::ErrorBounds, RayOffset::Fixed(1e-4)]
}

// =============================================================================================
// Case 8: normal maps at grazing view angles
// =============================================================================================

#[path = "support/normal_mapped.rs"]
mod normal_mapped;
use normal_mapped::{invalid_normal_fractions, normal_mapped_plane};

/// A strong normal map seen at grazing angles (1°–30° above the plane): taken as it is, the
/// bent normal faces away from the viewer or mirrors the view into the surface for a large
/// fraction of the pixels (black or leaking); snell's view correction
/// (`bsdf::valid_normal`, Cycles' rule) leaves none, and keeps every normal a unit vector.
/// The path tracer renders it under a white environment without a NaN or a black pixel.
#[test]
fn case8_normal_maps_at_grazing_angles_give_no_invalid_normals() {
    let scene = normal_mapped_plane();
    for elev in [1.0f32, 3.0, 10.0, 30.0] {
        let (naive, snell) = invalid_normal_fractions(&scene, elev, 4000);
        println!(
            "case 8: elevation {elev:>4}°: invalid shading normals naive {:5.1} %, snell {:.1} %",
            100.0 * naive,
            100.0 * snell
        );
        assert_eq!(snell, 0.0, "elevation {elev}°");
    }
    // A white environment lighting the bumped plane, seen from a grazing camera: every pixel
    // must be lit (no black pixel), and none is NaN. (Whitted lights diffuse surfaces by
    // point lights only, so the environment test is the path tracer's.)
    let mut lit = scene.clone();
    lit.environment = snell::scene::Environment::Constant(Vec3::ONE);
    let cam = camera(
        &lit,
        DVec3::new(0.0, 0.08, 1.6),
        DVec3::new(0.0, 0.0, -0.5),
        30.0,
    );
    {
        let kind = IntegratorKind::Path;
        let s = setup(lit.clone(), cam.clone(), 48, 4, kind, 4);
        let (film, _) = render_ok(&s, &default_opts());
        let black = (0..film.beauty.len())
            .filter(|&i| luminance(&film, i) <= 0.0)
            .count();
        println!(
            "case 8: {kind:?}: {black} black pixels of {}",
            film.beauty.len()
        );
        assert_eq!(black, 0, "{kind:?}");
    }
}
