//! Measures the seven stability cases of issue 5 for snell's methods and for the textbook
//! variants, and writes one CSV and one PNG chart per measurement into a directory:
//!
//! ```text
//! cargo run --profile fast-test --example stability_charts -- docs/stability
//! cargo run --profile fast-test --example stability_charts -- docs/stability 2 5   # only cases 2 and 5
//! ```
//!
//! The textbook variants are the ones snell keeps selectable (fixed ε offsets through
//! `RenderOptions::offset`, Möller–Trumbore through `Accel::triangle_test`, the b² − 4ac sphere
//! quadratic `accel::sphere::intersect_naive`) plus a few that exist only here, in
//! [`mini`]: a small specular tracer built on snell's own hit records and BSDF helpers with one
//! switch per textbook shortcut (no shading-normal fold, origin offset along the ray, f32 world
//! coordinates without re-centring, no geometric-side test for direct light). With every
//! switch off it computes what snell's Whitted integrator computes; `main` checks that.
//!
//! The charts are drawn by the small plotter at the end of this file (no dependency beyond
//! `image`). `docs/stability.md` explains each chart and quotes the numbers printed here.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use glam::{DMat4, DVec3, Vec2, Vec3};
use rayon::prelude::*;
use snell::accel::{sphere, triangle, Accel, Ray, RayOffset, TriangleTest};
use snell::film::Film;
use snell::render::{self, IntegratorKind, RenderOptions, Setup};
use snell::scene::builder::{LocalMesh, SphereHint};
use snell::scene::spheres::uv_sphere;
use snell::scene::{Bsdf, Camera, Light, LoadOptions, Material, Scene, SceneBuilder};

use plot::{Chart, Kind, Scale, Series, XAxis};

/// One case: writes its CSVs and charts into the directory and appends to the summary.
type CaseFn = fn(&Path, &mut String);

fn main() {
    let out = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "docs/stability".into()),
    );
    std::fs::create_dir_all(&out).expect("cannot create the output directory");
    let t0 = Instant::now();
    let mut summary = String::new();
    let cases: [(&str, CaseFn); 7] = [
        ("1 scale", case1_scale),
        ("2 watertight", case2_watertight),
        ("3 shading normals", case3_shading_normals),
        ("4 grazing and TIR", case4_grazing),
        ("5 furnace", case5_furnace),
        ("6 degenerate input", case6_degenerate),
        ("7 tessellation", case7_tessellation),
    ];
    let only: Vec<String> = std::env::args().skip(2).collect();
    for (name, f) in cases {
        if !only.is_empty() && !only.iter().any(|o| name.starts_with(o.as_str())) {
            continue;
        }
        let t = Instant::now();
        eprintln!("== case {name}");
        let _ = writeln!(summary, "\n## case {name}");
        f(&out, &mut summary);
        eprintln!("   ({:.1} s)", t.elapsed().as_secs_f64());
    }
    let _ = writeln!(summary, "\ntotal {:.0} s", t0.elapsed().as_secs_f64());
    // The summary of a full run is kept with the charts; a partial run only prints its part.
    if only.is_empty() {
        std::fs::write(out.join("summary.txt"), &summary).expect("write summary");
    }
    print!("{summary}");
}

/// Writes `rows` (the first is the header) as CSV.
fn write_csv(path: &Path, rows: &[Vec<String>]) {
    let mut s = String::new();
    for r in rows {
        s.push_str(&r.join(","));
        s.push('\n');
    }
    std::fs::write(path, s).expect("write csv");
}

fn save(chart: &Chart, path: &Path) {
    chart.save(path).expect("write png");
}

// =============================================================================================
// Scenes (the same as tests/stability.rs builds)
// =============================================================================================

fn material(name: &str, bsdf: Bsdf, emission: Vec3) -> Material {
    Material {
        name: name.into(),
        bsdf,
        emission,
        double_sided: true,
        notes: vec![],
        textures: Default::default(),
    }
}

fn diffuse(albedo: Vec3) -> Material {
    material("diffuse", Bsdf::Diffuse { albedo }, Vec3::ZERO)
}

fn mirror(c: f32) -> Material {
    material(
        "mirror",
        Bsdf::Mirror {
            color: Vec3::splat(c),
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

#[path = "../tests/support/geometry.rs"]
mod geometry;
use geometry::*;

/// The default room of `models/` placed by `xf`, light × `gain`.
fn room(xf: DMat4, gain: f64, spheres: SphereModel) -> (Scene, Camera) {
    let mut b = builder();
    let white = b.add_material(diffuse(Vec3::splat(0.75)));
    let red = b.add_material(diffuse(Vec3::new(0.63, 0.065, 0.05)));
    let green = b.add_material(diffuse(Vec3::new(0.14, 0.45, 0.091)));
    let mirror_m = b.add_material(mirror(0.95));
    let glass_m = b.add_material(glass(1.5));
    for (c, u, v, m) in [
        ([-1.0, 0.0, -1.0], [0.0, 0.0, 2.0], [2.0, 0.0, 0.0], white),
        ([-1.0, 2.0, -1.0], [2.0, 0.0, 0.0], [0.0, 0.0, 2.0], white),
        ([-1.0, 0.0, -1.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0], white),
        ([-1.0, 0.0, -1.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0], red),
        ([1.0, 0.0, -1.0], [0.0, 0.0, 2.0], [0.0, 2.0, 0.0], green),
    ] {
        b.add_mesh(quad(c, u, v, m), xf, "wall", SphereHint::Detect);
    }
    add_sphere(
        &mut b,
        spheres,
        xf,
        DVec3::new(-0.45, 0.35, -0.3),
        0.35,
        mirror_m,
    );
    add_sphere(
        &mut b,
        spheres,
        xf,
        DVec3::new(0.45, 0.35, 0.25),
        0.35,
        glass_m,
    );
    b.add_light(
        Light::Point {
            position: Vec3::new(0.0, 1.8, 0.0),
            intensity: Vec3::splat((2.0 * gain) as f32),
        },
        xf,
    );
    b.add_camera(
        "Camera",
        xf * DMat4::from_translation(DVec3::new(0.0, 1.0, 3.4)),
        40f32.to_radians(),
        Some(1.0),
    );
    let scene = b.finish().expect("room");
    let cam = scene.cameras[0].clone();
    (scene, cam)
}

/// A camera given in world coordinates, moved into the scene's re-centred frame.
fn camera(scene: &Scene, from: DVec3, at: DVec3, yfov_deg: f32) -> Camera {
    let off = scene.world_offset;
    let up = if (at - from).normalize().y.abs() > 0.99 {
        Vec3::Z
    } else {
        Vec3::Y
    };
    Camera::look_at(
        "c",
        (from - off).as_vec3(),
        (at - off).as_vec3(),
        up,
        yfov_deg.to_radians(),
    )
    .expect("camera")
}

/// Undoes the re-centring: every position goes back to its f32 world coordinate, as a
/// renderer that stores world coordinates in f32 would hold them.
fn decentre(scene: &Scene, cam: &Camera) -> (Scene, Camera) {
    let off = scene.world_offset;
    let w = |p: Vec3| (p.as_dvec3() + off).as_vec3();
    let mut s = scene.clone();
    for m in &mut s.meshes {
        for p in &mut m.positions {
            *p = w(*p);
        }
    }
    for sp in &mut s.spheres {
        sp.center = w(sp.center);
    }
    for l in &mut s.lights {
        match l {
            Light::Point { position, .. } | Light::Spot { position, .. } => {
                *position = w(*position)
            }
            Light::Directional { .. } => {}
        }
    }
    s.world_offset = DVec3::ZERO;
    let mut c = cam.clone();
    c.position = w(c.position);
    (s, c)
}

fn setup(
    scene: Scene,
    camera: Camera,
    size: u32,
    spp: u32,
    kind: IntegratorKind,
    max_depth: u32,
    seed: u64,
) -> Setup {
    Setup {
        scene,
        camera,
        width: size,
        height: size,
        spp,
        integrator: kind,
        max_depth,
        seed,
        sampler: Default::default(),
    }
}

/// Renders; returns the film, the seconds taken and the non-finite sample count (pixels +
/// dropped samples).
fn render_with(s: &Setup, opts: &RenderOptions) -> (Film, f64, u64) {
    let t = Instant::now();
    let (film, stats) = render::render(s, opts).expect("render");
    let bad = film.nonfinite_count() as u64 + stats.dropped_samples;
    (film, t.elapsed().as_secs_f64(), bad)
}

fn lum(film: &Film, i: usize) -> f64 {
    let p = film.beauty[i];
    (p[0] as f64 + p[1] as f64 + p[2] as f64) / 3.0
}

/// Mean 8×8-block relative error (as `snell compare`).
fn block_error(a: &Film, b: &Film) -> f64 {
    let (w, h) = (b.width() as usize, b.height() as usize);
    let mean_b = b.mean_rgb().iter().sum::<f64>() / 3.0;
    let eps = 0.01 * mean_b.abs();
    let (mut sum, mut blocks) = (0.0, 0usize);
    for by in (0..h).step_by(8) {
        for bx in (0..w).step_by(8) {
            let (mut sa, mut sb, mut n) = (0.0, 0.0, 0usize);
            for y in by..(by + 8).min(h) {
                for x in bx..(bx + 8).min(w) {
                    let i = y * w + x;
                    for c in 0..3 {
                        let va = a.beauty[i][c] as f64;
                        sa += if va.is_finite() { va } else { 0.0 };
                        sb += b.beauty[i][c] as f64;
                    }
                    n += 3;
                }
            }
            sum += ((sa - sb) / n as f64).abs() / ((sb / n as f64).abs() + eps);
            blocks += 1;
        }
    }
    sum / blocks as f64
}

/// Fraction of pixels whose luminance differs from the reference by more than `rel` (relative,
/// with a floor of 1 % of the reference's mean so that dark pixels are judged fairly), counting
/// non-finite pixels as differing.
fn differing_fraction(a: &Film, b: &Film, rel: f64) -> f64 {
    let n = b.beauty.len();
    let mean = (0..n).map(|i| lum(b, i)).sum::<f64>() / n as f64;
    let bad = (0..n)
        .filter(|&i| {
            let (x, y) = (lum(a, i), lum(b, i));
            !x.is_finite() || (x - y).abs() > rel * (y.abs() + 0.01 * mean)
        })
        .count();
    bad as f64 / n as f64
}

fn f(v: f64) -> String {
    format!("{v:.6e}")
}

// =============================================================================================
// Case 1: the room across scales, 1e5 from the origin
// =============================================================================================

fn case1_scale(out: &Path, sum: &mut String) {
    let scales = [1e-4, 1e-3, 1e-2, 1e-1, 1.0, 1e1, 1e2, 1e3, 1e4, 1e5];
    let far = DVec3::splat(1e5);
    let (size, spp) = (96, 4);
    let whitted = |scene: Scene, cam: Camera, seed| {
        setup(scene, cam, size, spp, IntegratorKind::Whitted, 8, seed)
    };
    let (s1, c1) = room(DMat4::IDENTITY, 1.0, SphereModel::Analytic);
    let opts = RenderOptions::default();
    let (reference, _, _) = render_with(&whitted(s1.clone(), c1.clone(), 1), &opts);
    let (other_seed, _, _) = render_with(&whitted(s1.clone(), c1.clone(), 2), &opts);
    const REL: f64 = 0.05;
    let noise_frac = differing_fraction(&other_seed, &reference, REL);
    let noise_block = block_error(&other_seed, &reference);
    // Path tracer reference for snell's path line.
    let path =
        |scene: Scene, cam: Camera, seed| setup(scene, cam, 48, 16, IntegratorKind::Path, 16, seed);
    let (path_ref, _, _) = render_with(&path(s1, c1, 1), &opts);

    let methods: [(&str, Option<RayOffset>, bool); 6] = [
        (
            "snell: error bounds, re-centred",
            Some(RayOffset::ErrorBounds),
            true,
        ),
        ("fixed eps = 1e-4", Some(RayOffset::Fixed(1e-4)), true),
        ("fixed eps = 1e-2", Some(RayOffset::Fixed(1e-2)), true),
        (
            "error bounds, f32 world coords",
            Some(RayOffset::ErrorBounds),
            false,
        ),
        (
            "fixed eps = 1e-4, f32 world coords",
            Some(RayOffset::Fixed(1e-4)),
            false,
        ),
        ("snell path tracer", None, true),
    ];
    let mut rows = vec![vec![
        "method".to_string(),
        "scale".into(),
        "offset_from_origin".into(),
        "differing_pixel_fraction".into(),
        "block_error".into(),
        "nonfinite".into(),
    ]];
    let mut series = vec![];
    for (name, offset, recentre) in methods {
        let mut pts = vec![];
        for &s in &scales {
            let xf = DMat4::from_translation(far) * DMat4::from_scale(DVec3::splat(s));
            let (mut scene, mut cam) = room(xf, s * s, SphereModel::Analytic);
            if !recentre {
                (scene, cam) = decentre(&scene, &cam);
            }
            let (img, reference) = match offset {
                Some(o) => (
                    render_with(
                        &whitted(scene, cam, 1),
                        &RenderOptions {
                            offset: o,
                            ..Default::default()
                        },
                    ),
                    &reference,
                ),
                None => (render_with(&path(scene, cam, 1), &opts), &path_ref),
            };
            let (img, _, bad) = img;
            let frac = differing_fraction(&img, reference, REL);
            let be = block_error(&img, reference);
            pts.push((s, frac));
            rows.push(vec![
                name.into(),
                f(s),
                "1e5".into(),
                f(frac),
                f(be),
                bad.to_string(),
            ]);
            let _ = writeln!(sum, "{name:40} scale {s:7.0e}: {:7.3}% pixels differ > 5%, block error {:8.4}%, non-finite {bad}", frac * 100.0, be * 100.0);
        }
        series.push(Series::new(name, pts));
    }
    rows.push(vec![
        "noise floor (other seed, Whitted)".into(),
        "1".into(),
        "0".into(),
        f(noise_frac),
        f(noise_block),
        "0".into(),
    ]);
    let _ = writeln!(
        sum,
        "noise floor (scale 1, other seed): {:.3}% pixels differ > 5%, block error {:.4}%",
        noise_frac * 100.0,
        noise_block * 100.0
    );
    write_csv(&out.join("case1_scale.csv"), &rows);
    save(
        &Chart {
            title: "1. The default room scaled, 1e5 from the origin".into(),
            x_label: "scale of the room (translated by 1e5 on each axis)".into(),
            y_label: "pixels differing > 5% from scale 1".into(),
            x: XAxis::Numeric(Scale::Log {
                min: 1e-4,
                max: 1e5,
                zero_floor: false,
            }),
            y: Scale::Log {
                min: 1e-4,
                max: 1.0,
                zero_floor: true,
            },
            kind: Kind::Lines,
            series,
            h_lines: vec![(noise_frac, "noise floor: same room, other seed".into())],
            bar_values: false,
        },
        &out.join("case1_scale.png"),
    );
}

// =============================================================================================
// Case 2: watertightness
// =============================================================================================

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
    let mut next: HashMap<u32, Vec<u32>> = HashMap::new();
    for &(a, b) in directed.keys() {
        if !directed.contains_key(&(b, a)) {
            next.entry(a).or_default().push(b);
        }
    }
    let mut starts: Vec<u32> = next.keys().copied().collect();
    starts.sort_unstable();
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
                f.push([lp[(k + 1) % lp.len()], lp[k], ci]);
            }
        }
    }
}

/// Interior points of a closed mesh by exact crossing parity along three directions.
fn interior_points(p: &[Vec3], f: &[[u32; 3]], want: usize, seed: u64) -> Vec<Vec3> {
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
    let cands: Vec<Vec3> = {
        let mut s = snell::sampling::Sampler::new(3, 5, seed);
        (0..want * 8)
            .map(|_| {
                lo + (hi - lo) * (Vec3::new(s.next_f32(), s.next_f32(), s.next_f32()) * 0.8 + 0.1)
            })
            .collect()
    };
    let inside: Vec<Vec3> = cands
        .par_iter()
        .copied()
        .filter(|c| {
            dirs.iter().all(|d| {
                f.iter()
                    .filter(|t| triangle::hits_exact(*c, *d, &t.map(|i| p[i as usize])))
                    .count()
                    % 2
                    == 1
            })
        })
        .collect();
    inside.into_iter().take(want).collect()
}

fn bunny() -> Option<(Vec<Vec3>, Vec<[u32; 3]>)> {
    let path = Path::new("../shared/scenes/meshes-classic/stanford-bunny.obj");
    let scene = snell::scene::obj::load(
        path,
        &LoadOptions {
            auto_spheres: false,
            ..LoadOptions::default()
        },
    )
    .ok()?;
    let mut p = vec![];
    let mut f = vec![];
    for m in &scene.meshes {
        let base = p.len() as u32;
        p.extend_from_slice(&m.positions);
        f.extend(m.indices.iter().map(|t| t.map(|i| i + base)));
    }
    close_holes(&mut p, &mut f);
    Some((p, f))
}

/// Escapes among rays from `origins` to `targets` (escape: the occlusion query finds nothing).
fn escapes(accel: &Accel, origins: &[Vec3], targets: &[Vec3]) -> (u64, u64) {
    origins
        .par_iter()
        .map(|&o| {
            let (mut n, mut e) = (0u64, 0u64);
            for &q in targets {
                let Some(d) = (q - o).try_normalize() else {
                    continue;
                };
                n += 1;
                if !accel.occluded(&Ray::new(o, d)) {
                    e += 1;
                }
            }
            (n, e)
        })
        .reduce(|| (0, 0), |a, b| (a.0 + b.0, a.1 + b.1))
}

/// Triangles as vertex indices.
type Faces = Vec<[u32; 3]>;

fn case2_watertight(out: &Path, sum: &mut String) {
    const RAYS: usize = 10_000_000;
    let mut meshes: Vec<(String, Vec<Vec3>, Faces, bool)> = vec![];
    let (ip, ifc) = icosphere(4);
    meshes.push((
        "icosphere".into(),
        ip.iter().map(|q| q.as_vec3()).collect(),
        ifc.clone(),
        true,
    ));
    let (up, _, uf) = uv_sphere(DVec3::ZERO, 1.0, 48, 24);
    let (wp, wf) = weld(&up, &uf, 1e-9);
    meshes.push((
        "UV sphere (welded)".into(),
        wp.iter().map(|q| q.as_vec3()).collect(),
        wf,
        true,
    ));
    meshes.push((
        "UV sphere (as generated)".into(),
        up.iter().map(|q| q.as_vec3()).collect(),
        uf,
        true,
    ));
    let c = DVec3::new(1e5, -1e5, 1e5);
    meshes.push((
        "icosphere r=100 at 1e5".into(),
        ip.iter().map(|q| (c + *q * 100.0).as_vec3()).collect(),
        ifc.clone(),
        true,
    ));
    meshes.push((
        "icosphere r=1 at 1e5".into(),
        ip.iter().map(|q| (c + *q).as_vec3()).collect(),
        ifc,
        true,
    ));
    if let Some((bp, bf)) = bunny() {
        let far: Vec<Vec3> = bp
            .iter()
            .map(|q| (q.as_dvec3() * 100.0 + c).as_vec3())
            .collect();
        meshes.push(("bunny".into(), bp, bf.clone(), false));
        meshes.push(("bunny x100 at 1e5".into(), far, bf, false));
    }
    let mut rows = vec![vec![
        "mesh".to_string(),
        "triangles".into(),
        "closed".into(),
        "test".into(),
        "rays".into(),
        "escapes".into(),
        "escapes_per_10M".into(),
    ]];
    let mut mt_pts = vec![];
    let mut wt_pts = vec![];
    let mut cats = vec![];
    for (k, (name, p, fc, is_sphere)) in meshes.into_iter().enumerate() {
        let closed = is_closed(&p, &fc);
        let tg = targets(&p, &fc, 6);
        let want = RAYS.div_ceil(tg.len());
        let origins: Vec<Vec3> = if is_sphere {
            // Points inside the ball (the centre first).
            let (lo, hi) = p
                .iter()
                .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(a, b), q| {
                    (a.min(*q), b.max(*q))
                });
            let (cc, r) = ((lo + hi) * 0.5, (hi - lo).max_element() * 0.5);
            let mut s = snell::sampling::Sampler::new(9, 9, k as u64);
            let mut v = vec![cc];
            while v.len() < want {
                let q = Vec3::new(s.next_f32(), s.next_f32(), s.next_f32()) * 2.0 - 1.0;
                if q.length() < 0.9 {
                    v.push(cc + q * r);
                }
            }
            v
        } else {
            interior_points(&p, &fc, want, k as u64)
        };
        let scene = raw_scene(p, fc);
        let tris = scene.triangle_count();
        let mut accel = Accel::build(&scene);
        for test in [TriangleTest::MollerTrumbore, TriangleTest::Watertight] {
            accel.triangle_test = test;
            let t = Instant::now();
            let (n, e) = escapes(&accel, &origins, &tg);
            let per = e as f64 * 1e7 / n as f64;
            rows.push(vec![
                name.clone(),
                tris.to_string(),
                closed.to_string(),
                format!("{test:?}"),
                n.to_string(),
                e.to_string(),
                f(per),
            ]);
            let _ = writeln!(sum, "{name:28} {test:15?}: {e:7} escapes in {n} rays ({per:.1} per 10 M), closed {closed}, {:.1} s", t.elapsed().as_secs_f64());
            match test {
                TriangleTest::MollerTrumbore => mt_pts.push((k as f64, per)),
                TriangleTest::Watertight => wt_pts.push((k as f64, per)),
            }
        }
        cats.push(name);
    }
    write_csv(&out.join("case2_watertight.csv"), &rows);
    let ymax = mt_pts
        .iter()
        .chain(&wt_pts)
        .map(|p| p.1)
        .fold(1.0, f64::max);
    save(
        &Chart {
            title: "2. Rays from inside closed meshes, aimed at vertices and edges".into(),
            x_label: "closed mesh (f32 world coordinates)".into(),
            y_label: "escapes per 10 M rays".into(),
            x: XAxis::Categories(cats),
            y: Scale::Log {
                min: 0.1,
                max: 10f64.powf(ymax.log10().ceil() + 0.3),
                zero_floor: true,
            },
            kind: Kind::Bars,
            series: vec![
                Series::new("Moller-Trumbore", mt_pts),
                Series::new("watertight (snell)", wt_pts),
            ],
            h_lines: vec![],
            bar_values: true,
        },
        &out.join("case2_watertight.png"),
    );
}

// =============================================================================================
// The textbook variants that snell does not offer as options
// =============================================================================================

/// A specular-only Whitted tracer on snell's hit records and BSDF helpers, with switches for
/// textbook shortcuts. With `fold = true` and `Origin::ErrorBounds` it follows exactly the
/// rules of `snell::integrator::whitted` for mirrors and glass (checked in case 3).
mod mini {
    use super::*;
    use snell::accel::Hit;
    use snell::integrator::bsdf::{self, Frame};
    use snell::integrator::specular::{fresnel_dielectric, reflect, refract};

    /// snell's `MIN_BRANCH_WEIGHT`.
    const MIN_BRANCH_WEIGHT: f32 = 1e-5;

    #[derive(Clone, Copy, Debug, PartialEq)]
    pub enum Origin {
        /// snell: along the geometric normal by the hit point's error bound.
        ErrorBounds,
        /// Textbook: `p + ε·w` (equivalently tmin = ε), whatever the angle to the surface.
        AlongRay(f32),
        /// The error-bound offset alone, without any other guard against finding the surface
        /// just left (snell's spawned rays also skip the triangle they leave).
        OffsetOnly,
    }

    pub struct Tracer<'a> {
        pub accel: &'a Accel<'a>,
        /// Keep reflected/refracted directions on their side of the geometric surface.
        pub fold: bool,
        pub origin: Origin,
        pub max_depth: u32,
        pub background: f32,
    }

    /// The dielectric branches taken at face value from the shading normal (no fold).
    fn raw_branches(f: &Frame, ior: f32) -> (bsdf::Branch, Option<bsdf::Transmission>) {
        let (n1, n2) = if f.front { (1.0, ior) } else { (ior, 1.0) };
        let eta = n1 / n2;
        let i = -f.wo;
        let fr = fresnel_dielectric(f.wo.dot(f.ns).max(0.0), eta);
        let t = if fr < 1.0 {
            refract(i, f.ns, eta).map(|t| (t, 1.0 - fr, eta * eta))
        } else {
            None
        };
        ((reflect(i, f.ns), fr), t)
    }

    impl Tracer<'_> {
        fn spawn(&self, hit: &Hit, w: Vec3) -> Ray {
            match self.origin {
                Origin::ErrorBounds => hit.spawn(w, RayOffset::ErrorBounds),
                Origin::AlongRay(eps) => Ray::new(hit.p + w * eps, w),
                Origin::OffsetOnly => Ray::new(
                    snell::accel::offset_origin(
                        hit.p,
                        hit.p_err,
                        hit.ng,
                        w,
                        RayOffset::ErrorBounds,
                    ),
                    w,
                ),
            }
        }

        /// Grey radiance along `ray` among mirrors and glass in a uniform environment.
        pub fn trace(&self, ray: Ray, depth: u32, weight: f32) -> f32 {
            let Some(hit) = self.accel.intersect(&ray) else {
                return self.background;
            };
            let m = &self.accel.scene().materials[hit.material as usize];
            let s = if hit.front { 1.0 } else { -1.0 };
            let fr = Frame {
                wo: -ray.d,
                ns: hit.ns * s,
                ng: hit.ng * s,
                front: hit.front,
            };
            if depth >= self.max_depth {
                return 0.0;
            }
            // snell's `scatters_from`: one-sided materials are black from the back.
            if !(hit.front || m.double_sided || matches!(m.bsdf, Bsdf::Dielectric { .. })) {
                return 0.0;
            }
            match m.bsdf {
                Bsdf::Mirror { color } => {
                    let r = reflect(ray.d, fr.ns);
                    let r = if self.fold {
                        bsdf::keep_side(r, fr.ng, true)
                    } else {
                        r
                    };
                    let c = color.max_element();
                    if weight * c > MIN_BRANCH_WEIGHT {
                        color.x * self.trace(self.spawn(&hit, r), depth + 1, weight * c)
                    } else {
                        0.0
                    }
                }
                Bsdf::Dielectric { ior, tint } => {
                    let ((r, f), t) = if self.fold {
                        bsdf::dielectric_branches(&fr, ior)
                    } else {
                        raw_branches(&fr, ior)
                    };
                    let mut l = 0.0;
                    if weight * f > MIN_BRANCH_WEIGHT {
                        l += f * self.trace(self.spawn(&hit, r), depth + 1, weight * f);
                    }
                    if let Some((t, ft, scale)) = t {
                        let w = weight * ft * tint.max_element();
                        if w > MIN_BRANCH_WEIGHT {
                            l += tint.x
                                * (ft * scale)
                                * self.trace(self.spawn(&hit, t), depth + 1, w);
                        }
                    }
                    l
                }
                Bsdf::Diffuse { .. } => 0.0,
            }
        }
    }

    /// Whether a direction derived from the shading normal at `hit` (ray along `d`) lands on the
    /// wrong side of the facet: the mirror reflection below it, or for glass the reflection
    /// below or the refraction above it.
    pub fn wrong_side(hit: &Hit, d: Vec3, b: &Bsdf) -> bool {
        let s = if hit.front { 1.0 } else { -1.0 };
        let fr = Frame {
            wo: -d,
            ns: hit.ns * s,
            ng: hit.ng * s,
            front: hit.front,
        };
        match *b {
            Bsdf::Mirror { .. } => reflect(d, fr.ns).dot(fr.ng) <= 0.0,
            Bsdf::Dielectric { ior, .. } => {
                let ((r, _), t) = raw_branches(&fr, ior);
                r.dot(fr.ng) <= 0.0 || t.is_some_and(|(t, _, _)| t.dot(fr.ng) >= 0.0)
            }
            Bsdf::Diffuse { .. } => false,
        }
    }

    /// How direct light from a point light is evaluated on a smooth-shaded mesh.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub enum Direct {
        /// Textbook: cosine with the shading normal, shadow ray from the hit point.
        ShadingCosine,
        /// Hanika: cosine with the shading normal, shadow ray from the smooth surface implied by
        /// the vertex normals, offset to the front of the facet.
        ShadingCosineLifted,
    }

    /// Direct light of a point light (`pos`, `intensity` W/sr) on a diffuse surface of albedo
    /// `rho` seen along `ray` (the first hit only).
    pub fn direct(
        accel: &Accel,
        ray: &Ray,
        pos: Vec3,
        intensity: f32,
        rho: f32,
        mode: Direct,
    ) -> f32 {
        let Some(hit) = accel.intersect(ray) else {
            return 0.0;
        };
        let s = if hit.front { 1.0 } else { -1.0 };
        let (ns, ng) = (hit.ns * s, hit.ng * s);
        let to = pos - hit.p;
        let w = to.normalize();
        let cos = w.dot(ns);
        if cos <= 0.0 {
            return 0.0;
        }
        let o = match mode {
            Direct::ShadingCosine => {
                snell::accel::offset_origin(hit.p, hit.p_err, hit.ng, w, RayOffset::ErrorBounds)
            }
            Direct::ShadingCosineLifted => {
                let err = hit.p_err + (hit.p_shading - hit.p).abs() * triangle::gamma(3);
                snell::accel::offset_origin(hit.p_shading, err, hit.ng, ng, RayOffset::ErrorBounds)
            }
        };
        let v = pos - o;
        let dist = v.length();
        let mut shadow = Ray::new(o, v / dist);
        shadow.tmax = dist * (1.0 - 1e-4);
        if accel.occluded(&shadow) {
            return 0.0;
        }
        rho / std::f32::consts::PI * intensity * cos / to.length_squared()
    }
}

/// snell's own integrator on one ray (Whitted or path), through its public `Context`.
fn snell_sample(accel: &Accel, kind: IntegratorKind, depth: u32, ray: Ray, key: (u64, u64)) -> f32 {
    let ctx = snell::integrator::Context::new(accel, kind, depth);
    let mut s = snell::sampling::Sampler::new(key.0, key.1, 1);
    ctx.sample(ray, &mut s).radiance.x
}

fn pixel_rays(cam: &Camera, size: u32) -> Vec<Ray> {
    (0..size * size)
        .map(|i| {
            render::camera_ray(
                cam,
                size,
                size,
                Vec2::new((i % size) as f32 + 0.5, (i / size) as f32 + 0.5),
            )
        })
        .collect()
}

// =============================================================================================
// Case 3: shading normals on coarse meshes
// =============================================================================================

const TESS: [(u32, u32); 8] = [
    (6, 3),
    (8, 4),
    (12, 6),
    (16, 8),
    (24, 12),
    (32, 16),
    (48, 24),
    (64, 32),
];

fn lone_sphere(m: Material, model: SphereModel, background: Vec3) -> (Scene, Camera) {
    let mut b = builder();
    let mi = b.add_material(m);
    add_sphere(&mut b, model, DMat4::IDENTITY, DVec3::ZERO, 1.0, mi);
    b.set_background(background);
    let scene = b.finish().unwrap();
    let cam = camera(&scene, DVec3::new(0.3, 0.2, 3.2), DVec3::ZERO, 42.0);
    (scene, cam)
}

fn case3_shading_normals(out: &Path, sum: &mut String) {
    let size = 128u32;
    let cats: Vec<String> = TESS.iter().map(|(s, r)| format!("{s}×{r}")).collect();
    let mut rows = vec![vec![
        "chart".to_string(),
        "material".into(),
        "tessellation".into(),
        "variant".into(),
        "value".into(),
    ]];
    // ---- (a) black pixels on mirror and glass spheres in a white environment ----
    let mut series = vec![];
    let (mut wrong_pts, mut wrong_series) = (vec![], vec![]);
    let mut max_dev_from_snell = 0.0f32;
    // A one-sided mirror (Mitsuba's default without `twosided`): a ray that reaches its
    // inside finds black, as a raw shading-normal reflection through the facet does.
    for (mname, m) in [
        (
            "mirror",
            Material {
                double_sided: false,
                ..mirror(1.0)
            },
        ),
        ("glass", glass(1.5)),
    ] {
        for fold in [true, false] {
            let mut pts = vec![];
            for (k, &(s, r)) in TESS.iter().enumerate() {
                let (scene, cam) = lone_sphere(m.clone(), SphereModel::Mesh(s, r), Vec3::ONE);
                let accel = Accel::build(&scene);
                let tr = mini::Tracer {
                    accel: &accel,
                    fold,
                    origin: mini::Origin::ErrorBounds,
                    max_depth: 16,
                    background: 1.0,
                };
                let rays = pixel_rays(&cam, size);
                let res: Vec<(bool, f32, f32, bool)> = rays
                    .par_iter()
                    .enumerate()
                    .map(|(i, ray)| {
                        let hit = accel.intersect(ray);
                        let v = tr.trace(*ray, 0, 1.0);
                        let dev = if fold {
                            (v - snell_sample(
                                &accel,
                                IntegratorKind::Whitted,
                                16,
                                *ray,
                                (i as u64, 0),
                            ))
                            .abs()
                        } else {
                            0.0
                        };
                        (
                            hit.is_some(),
                            v,
                            dev,
                            hit.is_some_and(|h| mini::wrong_side(&h, ray.d, &m.bsdf)),
                        )
                    })
                    .collect();
                let covered = res.iter().filter(|r| r.0).count();
                let black = res.iter().filter(|r| r.0 && r.1 < 0.5).count();
                if fold {
                    let wrong = res.iter().filter(|r| r.3).count() as f64 / covered.max(1) as f64;
                    rows.push(vec![
                        "wrong_side_first_hit".into(),
                        mname.into(),
                        cats[k].clone(),
                        "raw shading normal".into(),
                        f(wrong),
                    ]);
                    wrong_pts.push((k as f64, wrong));
                    let _ = writeln!(sum, "{mname:6} {:6} first hits whose raw reflected/refracted direction is on the wrong side of the facet: {:6.2}%", cats[k], wrong * 100.0);
                }
                max_dev_from_snell = res.iter().map(|r| r.2).fold(max_dev_from_snell, f32::max);
                let frac = black as f64 / covered.max(1) as f64;
                pts.push((k as f64, frac));
                let variant = if fold {
                    "snell (fold)"
                } else {
                    "raw shading normal"
                };
                rows.push(vec![
                    "black".into(),
                    mname.into(),
                    cats[k].clone(),
                    variant.into(),
                    f(frac),
                ]);
                let _ = writeln!(sum, "{mname:6} {:6} {variant:20}: {:6.2}% of sphere pixels black (< 0.5 in a white environment)", cats[k], frac * 100.0);
            }
            series.push(Series::new(
                format!(
                    "{mname}, {}",
                    if fold {
                        "snell (folded to the geometric side)"
                    } else {
                        "textbook (shading normal as is)"
                    }
                ),
                pts,
            ));
        }
        // For the one-sided mirror these are exactly its black pixels; for glass they are the
        // rays the fold corrects (which a white environment does not show as black).
        let wrong = std::mem::take(&mut wrong_pts);
        if mname == "glass" {
            wrong_series.push(
                Series::new(
                    "glass: first hits whose raw direction crosses the facet",
                    wrong,
                )
                .dashed(),
            );
        }
    }
    series.extend(wrong_series);
    let _ = writeln!(
        sum,
        "mini tracer vs snell's Whitted on the same rays: max difference {max_dev_from_snell:e}"
    );
    save(
        &Chart {
            title: "3a. Black pixels (< 0.5) on coarse smooth spheres in a white environment"
                .into(),
            x_label: "UV sphere segments × rings (smooth vertex normals)".into(),
            y_label: "fraction of the sphere's pixels".into(),
            x: XAxis::Categories(cats.clone()),
            y: Scale::Log {
                min: 1e-4,
                max: 1.0,
                zero_floor: true,
            },
            kind: Kind::Lines,
            series,
            h_lines: vec![],
            bar_values: false,
        },
        &out.join("case3_black_pixels.png"),
    );

    // ---- (b) the shadow terminator on a diffuse sphere under a point light ----
    let (light, intensity, rho) = (Vec3::new(-6.0, 0.5, 0.0), 40.0f32, 0.8f32);
    let diffuse_sphere = |model| {
        let mut b = builder();
        let mi = b.add_material(diffuse(Vec3::splat(rho)));
        add_sphere(&mut b, model, DMat4::IDENTITY, DVec3::ZERO, 1.0, mi);
        b.add_light(
            Light::Point {
                position: light,
                intensity: Vec3::splat(intensity),
            },
            DMat4::IDENTITY,
        );
        let scene = b.finish().unwrap();
        let cam = camera(&scene, DVec3::new(0.0, 0.0, 3.5), DVec3::ZERO, 40.0);
        (scene, cam)
    };
    let (ascene, acam) = diffuse_sphere(SphereModel::Analytic);
    let aaccel = Accel::build(&ascene);
    let arays = pixel_rays(&acam, size);
    let off = ascene.world_offset.as_vec3();
    let analytic: Vec<(bool, f32)> = arays
        .iter()
        .enumerate()
        .map(|(i, r)| {
            (
                aaccel.intersect(r).is_some(),
                snell_sample(&aaccel, IntegratorKind::Whitted, 4, *r, (i as u64, 0)),
            )
        })
        .collect();
    let mut tseries = vec![];
    for variant in [
        "snell",
        "textbook: shading cosine, shadow ray from the hit point",
        "Hanika: shading cosine, shadow ray from the smooth surface",
    ] {
        let mut pts = vec![];
        for (k, &(s, r)) in TESS.iter().enumerate() {
            let (scene, cam) = diffuse_sphere(SphereModel::Mesh(s, r));
            let accel = Accel::build(&scene);
            let lp = light - off;
            let vals: Vec<(bool, f32)> = pixel_rays(&cam, size)
                .par_iter()
                .enumerate()
                .map(|(i, ray)| {
                    let v = match variant {
                        "snell" => {
                            snell_sample(&accel, IntegratorKind::Whitted, 4, *ray, (i as u64, 0))
                        }
                        v if v.starts_with("textbook") => mini::direct(
                            &accel,
                            ray,
                            lp,
                            intensity,
                            rho,
                            mini::Direct::ShadingCosine,
                        ),
                        _ => mini::direct(
                            &accel,
                            ray,
                            lp,
                            intensity,
                            rho,
                            mini::Direct::ShadingCosineLifted,
                        ),
                    };
                    (accel.intersect(ray).is_some(), v)
                })
                .collect();
            let (mut lit, mut lost, mut err, mut tot) = (0, 0, 0.0f64, 0.0f64);
            for (a, m) in analytic.iter().zip(&vals) {
                if a.0 && m.0 {
                    tot += a.1 as f64;
                    err += (a.1 - m.1).abs() as f64;
                    if a.1 > 0.0 {
                        lit += 1;
                        if m.1 == 0.0 {
                            lost += 1;
                        }
                    }
                }
            }
            let frac = lost as f64 / lit.max(1) as f64;
            pts.push((k as f64, frac));
            rows.push(vec![
                "terminator_black".into(),
                "diffuse".into(),
                cats[k].clone(),
                variant.into(),
                f(frac),
            ]);
            rows.push(vec![
                "terminator_rel_error".into(),
                "diffuse".into(),
                cats[k].clone(),
                variant.into(),
                f(err / tot),
            ]);
            let _ = writeln!(sum, "terminator {:6} {variant:55}: {:6.2}% of lit pixels black, mean abs error {:.2}% of the analytic mean", cats[k], frac * 100.0, err / tot * 100.0);
        }
        let series = Series::new(variant, pts);
        tseries.push(if variant.starts_with("textbook") {
            series.dashed()
        } else {
            series
        });
    }
    save(
        &Chart {
            title: "3b. Shadow terminator on a coarse smooth diffuse sphere".into(),
            x_label: "UV sphere segments × rings".into(),
            y_label: "analytic-lit pixels black on the mesh".into(),
            x: XAxis::Categories(cats.clone()),
            y: Scale::Log {
                min: 1e-3,
                max: 1.0,
                zero_floor: true,
            },
            kind: Kind::Lines,
            series: tseries,
            h_lines: vec![],
            bar_values: false,
        },
        &out.join("case3_terminator.png"),
    );

    // ---- (c) light leaks through a bent-normal quad, light behind the geometric surface ----
    let lean = Vec3::new(60f32.to_radians().sin(), 60f32.to_radians().cos(), 0.0);
    let mut b = builder();
    let mi = b.add_material(Material {
        double_sided: false,
        ..diffuse(Vec3::ONE)
    });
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
            indices: vec![[0, 1, 2], [0, 2, 3]],
            material: mi,
        }),
        DMat4::IDENTITY,
        "bent",
        SphereHint::Detect,
    );
    let lpos = Vec3::new(4.0, -0.3, 0.0);
    b.add_light(
        Light::Point {
            position: lpos,
            intensity: Vec3::splat(10.0),
        },
        DMat4::IDENTITY,
    );
    let scene = b.finish().unwrap();
    let cam = camera(&scene, DVec3::new(0.0, 3.0, 0.0), DVec3::ZERO, 30.0);
    let accel = Accel::build(&scene);
    let lp = lpos - scene.world_offset.as_vec3();
    let rays = pixel_rays(&cam, 64);
    let covered: Vec<usize> = (0..rays.len())
        .filter(|&i| accel.intersect(&rays[i]).is_some())
        .collect();
    for variant in ["snell", "textbook", "Hanika"] {
        let lit = covered
            .iter()
            .filter(|&&i| {
                let v = match variant {
                    "snell" => {
                        snell_sample(&accel, IntegratorKind::Whitted, 4, rays[i], (i as u64, 0))
                    }
                    "textbook" => {
                        mini::direct(&accel, &rays[i], lp, 10.0, 1.0, mini::Direct::ShadingCosine)
                    }
                    _ => mini::direct(
                        &accel,
                        &rays[i],
                        lp,
                        10.0,
                        1.0,
                        mini::Direct::ShadingCosineLifted,
                    ),
                };
                v > 0.0
            })
            .count();
        let frac = lit as f64 / covered.len().max(1) as f64;
        rows.push(vec![
            "leak".into(),
            "diffuse".into(),
            "bent quad".into(),
            variant.into(),
            f(frac),
        ]);
        let _ = writeln!(sum, "leak through a bent-normal quad, light behind it, {variant:8}: {:.1}% of its pixels lit", frac * 100.0);
    }
    write_csv(&out.join("case3_shading_normals.csv"), &rows);
}

// =============================================================================================
// Case 4: grazing angles, total internal reflection, ior = 1
// =============================================================================================

fn glass_scene(shape: &str, ior: f32, model: SphereModel, xf: DMat4) -> Scene {
    let mut b = builder();
    let g = b.add_material(glass(ior));
    match shape {
        "slab" => b.add_mesh(
            cuboid(
                DVec3::new(-2.0, -0.1, -2.0),
                DVec3::new(2.0, 0.1, 2.0),
                g,
                false,
            ),
            xf,
            "slab",
            SphereHint::Detect,
        ),
        "rod" => b.add_mesh(
            cuboid(
                DVec3::new(-0.1, -0.1, -6.0),
                DVec3::new(0.1, 0.1, 0.0),
                g,
                false,
            ),
            xf,
            "rod",
            SphereHint::Detect,
        ),
        _ => add_sphere(&mut b, model, xf, DVec3::ZERO, 1.0, g),
    }
    b.set_background(Vec3::ONE);
    b.finish().unwrap()
}

fn case4_grazing(out: &Path, sum: &mut String) {
    let size = 48;
    let mut rows = vec![vec![
        "variant".to_string(),
        "scene".into(),
        "mean".into(),
        "abs_error".into(),
        "pixels_off_by_1pct".into(),
        "nonfinite".into(),
    ]];
    // Scenes in a white environment: the slab seen from decreasing elevations (down to exactly
    // edge-on), the light guide seen into its end, the sphere's grazing rim.
    let slab = glass_scene("slab", 1.5, SphereModel::Analytic, DMat4::IDENTITY);
    let rod = glass_scene("rod", 1.5, SphereModel::Analytic, DMat4::IDENTITY);
    let ball = glass_scene("sphere", 1.5, SphereModel::Analytic, DMat4::IDENTITY);
    let mut scenes: Vec<(String, Scene, Camera)> = vec![];
    for e in [30.0f64, 10.0, 3.0, 1.0, 0.1, 0.0] {
        let r = e.to_radians();
        let cam = camera(
            &slab,
            DVec3::new(0.0, 6.0 * r.sin(), 6.0 * r.cos()),
            DVec3::ZERO,
            30.0,
        );
        scenes.push((format!("slab {e}°"), slab.clone(), cam));
    }
    let cam = camera(
        &rod,
        DVec3::new(0.02, 0.01, 0.6),
        DVec3::new(0.0, 0.0, -6.0),
        25.0,
    );
    scenes.push(("light guide".into(), rod, cam));
    let cam = camera(
        &ball,
        DVec3::new(0.0, 0.0, 4.0),
        DVec3::new(1.0, 0.0, 0.0),
        4.0,
    );
    scenes.push(("sphere rim".into(), ball, cam));
    let cats: Vec<String> = scenes.iter().map(|s| s.0.clone()).collect();
    let variants = [
        "snell Whitted, depth 8 (default)",
        "snell Whitted, depth 64",
        "snell path, depth 256",
        "offset by error bounds only (depth 64)",
        "textbook: origin p + 1e-4 w (depth 64)",
    ];
    let mut series = vec![];
    for v in variants {
        let mut pts = vec![];
        for (k, (name, scene, cam)) in scenes.iter().enumerate() {
            let (vals, bad): (Vec<f64>, u64) = if v.starts_with("snell") {
                let (kind, depth, spp) = match v {
                    "snell Whitted, depth 8 (default)" => (IntegratorKind::Whitted, 8, 4),
                    "snell Whitted, depth 64" => (IntegratorKind::Whitted, 64, 4),
                    _ => (IntegratorKind::Path, 256, 64),
                };
                let s = setup(scene.clone(), cam.clone(), size, spp, kind, depth, 1);
                let (film, _, bad) = render_with(&s, &RenderOptions::default());
                ((0..film.beauty.len()).map(|i| lum(&film, i)).collect(), bad)
            } else {
                let accel = Accel::build(scene);
                let origin = if v.starts_with("textbook") {
                    mini::Origin::AlongRay(1e-4)
                } else {
                    mini::Origin::OffsetOnly
                };
                let tr = mini::Tracer {
                    accel: &accel,
                    fold: true,
                    origin,
                    max_depth: 64,
                    background: 1.0,
                };
                let vals: Vec<f64> = pixel_rays(cam, size)
                    .par_iter()
                    .map(|r| tr.trace(*r, 0, 1.0) as f64)
                    .collect();
                let bad = vals.iter().filter(|x| !x.is_finite()).count() as u64;
                (vals, bad)
            };
            let mean = vals.iter().filter(|x| x.is_finite()).sum::<f64>() / vals.len() as f64;
            let off = vals
                .iter()
                .filter(|x| !x.is_finite() || (**x - 1.0).abs() > 0.01)
                .count() as f64
                / vals.len() as f64;
            let err = (mean - 1.0).abs();
            pts.push((k as f64, err));
            rows.push(vec![
                v.into(),
                name.clone(),
                f(mean),
                f(err),
                f(off),
                bad.to_string(),
            ]);
            let _ = writeln!(sum, "{name:12} {v:42}: mean {mean:.6} (|1 − mean| {err:.1e}), {:5.2}% pixels off by > 1%, non-finite {bad}", off * 100.0);
        }
        series.push(Series::new(v, pts));
    }
    save(
        &Chart {
            title: "4. Glass at grazing angles and in total internal reflection".into(),
            x_label: "scene (white environment; the glass must show it unchanged)".into(),
            y_label: "|1 - mean pixel value|".into(),
            x: XAxis::Categories(cats),
            y: Scale::Log {
                min: 1e-7,
                max: 1.0,
                zero_floor: true,
            },
            kind: Kind::Bars,
            series,
            h_lines: vec![],
            bar_values: false,
        },
        &out.join("case4_grazing.png"),
    );

    // ---- ior = 1: the glass must vanish ----
    let board = |with: Option<SphereModel>| {
        let mut b = builder();
        let g = b.add_material(glass(1.0));
        let bright = b.add_material(material(
            "a",
            Bsdf::Diffuse { albedo: Vec3::ZERO },
            Vec3::new(1.0, 0.6, 0.2),
        ));
        let dark = b.add_material(material(
            "b",
            Bsdf::Diffuse { albedo: Vec3::ZERO },
            Vec3::new(0.1, 0.2, 0.9),
        ));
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
        if let Some(model) = with {
            add_sphere(
                &mut b,
                model,
                DMat4::IDENTITY,
                DVec3::new(-0.5, 0.2, 0.0),
                0.8,
                g,
            );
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
        }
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
        render_with(
            &setup(scene, cam, 96, 4, IntegratorKind::Whitted, 8, 1),
            &RenderOptions::default(),
        )
        .0
    };
    let without = board(None);
    for (label, model) in [
        ("analytic sphere + box", SphereModel::Analytic),
        ("16×8 smooth mesh sphere + box", SphereModel::Mesh(16, 8)),
        ("64×32 smooth mesh sphere + box", SphereModel::Mesh(64, 32)),
    ] {
        let with = board(Some(model));
        let n = with.beauty.len();
        let d = |i: usize| {
            (0..3)
                .map(|c| (with.beauty[i][c] - without.beauty[i][c]).abs())
                .fold(0.0f32, f32::max)
        };
        let max = (0..n).map(d).fold(0.0f32, f32::max);
        let differ = (0..n).filter(|&i| d(i) > 1e-4).count();
        rows.push(vec![
            format!("ior=1 Whitted, {label}"),
            "-".into(),
            f(max as f64),
            "-".into(),
            f(differ as f64 / n as f64),
            "0".into(),
        ]);
        let _ = writeln!(sum, "ior = 1, Whitted, {label:32}: max pixel difference {max:.2e}, {differ} of {n} pixels differ by > 1e-4");
    }
    write_csv(&out.join("case4_grazing.csv"), &rows);
}

// =============================================================================================
// Case 5: furnace tests
// =============================================================================================

fn case5_furnace(out: &Path, sum: &mut String) {
    let depths = [1u32, 2, 3, 4, 6, 8, 12, 16, 24, 32, 64, 128, 1024];
    let cats: Vec<String> = depths.iter().map(|d| d.to_string()).collect();
    let mut rows = vec![vec![
        "object".to_string(),
        "max_depth".into(),
        "measured".into(),
        "expected".into(),
        "rel_error".into(),
        "std_error".into(),
    ]];
    // (name, scene + camera, expected, whole image?)
    let mut objects: Vec<(String, Scene, Camera, f64, bool)> = vec![];
    for (name, m, expect, model) in [
        (
            "white diffuse sphere",
            diffuse(Vec3::ONE),
            1.0,
            SphereModel::Analytic,
        ),
        (
            "grey 0.5 diffuse sphere",
            diffuse(Vec3::splat(0.5)),
            0.5,
            SphereModel::Analytic,
        ),
        ("mirror sphere", mirror(1.0), 1.0, SphereModel::Analytic),
        ("glass sphere", glass(1.5), 1.0, SphereModel::Analytic),
        (
            "white diffuse 64×32 mesh",
            diffuse(Vec3::ONE),
            1.0,
            SphereModel::Mesh(64, 32),
        ),
        (
            "glass 64×32 mesh",
            glass(1.5),
            1.0,
            SphereModel::Mesh(64, 32),
        ),
    ] {
        let (s, c) = lone_sphere(m, model, Vec3::ONE);
        objects.push((name.into(), s, c, expect, false));
    }
    for rho in [0.5f32, 0.8, 0.95] {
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
        objects.push((
            format!("inside a box, albedo {rho}, emission 1"),
            scene,
            cam,
            1.0 / (1.0 - rho as f64),
            true,
        ));
    }
    let mut series = vec![];
    for (name, scene, cam, expect, whole) in objects {
        let mut pts = vec![];
        for &d in &depths {
            let spp = if whole { 64 } else { 32 };
            let (film, _, bad) = render_with(
                &setup(
                    scene.clone(),
                    cam.clone(),
                    32,
                    spp,
                    IntegratorKind::Path,
                    d,
                    1,
                ),
                &RenderOptions::default(),
            );
            let idx: Vec<usize> = (0..film.beauty.len())
                .filter(|&i| whole || film.beauty[i][3] == 1.0)
                .collect();
            let vals: Vec<f64> = idx.iter().map(|&i| lum(&film, i)).collect();
            let mean = vals.iter().sum::<f64>() / vals.len() as f64;
            let var =
                vals.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (vals.len() as f64 - 1.0);
            let se = (var / vals.len() as f64).sqrt() / expect;
            let rel = (mean - expect).abs() / expect;
            pts.push((depths.iter().position(|x| *x == d).unwrap() as f64, rel));
            rows.push(vec![
                name.clone(),
                d.to_string(),
                f(mean),
                f(expect),
                f(rel),
                f(se),
            ]);
            if [2, 8, 16, 1024].contains(&d) {
                let _ = writeln!(sum, "{name:38} max depth {d:4}: {mean:.5} vs {expect:.4} (rel. error {:.3}%, ±{:.3}% std. error), non-finite {bad}", rel * 100.0, se * 100.0);
            }
        }
        series.push(Series::new(name, pts));
    }
    write_csv(&out.join("case5_furnace.csv"), &rows);
    save(
        &Chart {
            title: "5. Furnace tests (path tracer, uniform environment = 1)".into(),
            x_label: "max depth (path segments)".into(),
            y_label: "relative error of the mean".into(),
            x: XAxis::Categories(cats),
            y: Scale::Log {
                min: 1e-5,
                max: 2.0,
                zero_floor: true,
            },
            kind: Kind::Lines,
            series,
            h_lines: vec![],
            bar_values: false,
        },
        &out.join("case5_furnace.png"),
    );
}

// =============================================================================================
// Case 6: degenerate and extreme input
// =============================================================================================

fn case6_degenerate(out: &Path, sum: &mut String) {
    // ---- naive versus stable ray–sphere quadratic on small, far spheres ----
    // Up to 1e6: beyond it the ulp of t itself approaches r, and an f32 direction can barely
    // be aimed inside the sphere, so no f32 method can be judged.
    let ratios: Vec<f64> = (2..=12).map(|k| 10f64.powf(k as f64 * 0.5)).collect();
    let mut rows = vec![vec![
        "method".to_string(),
        "distance_over_radius".into(),
        "rays".into(),
        "misses".into(),
        "wrong_distance".into(),
        "failure_fraction".into(),
    ]];
    let mut naive_pts = vec![];
    let mut stable_pts = vec![];
    let n = 20_000;
    for &ratio in &ratios {
        let r = 1.0f32;
        let dir = DVec3::new(0.6, 0.1, -0.8).normalize();
        let c = (dir * ratio).as_vec3();
        let (mut fails_n, mut fails_s, mut miss_n, mut miss_s) = (0, 0, 0, 0);
        let mut s = snell::sampling::Sampler::new(1, 2, 3);
        let (t1, t2) = snell::sampling::basis(dir.as_vec3());
        for _ in 0..n {
            // A point uniformly inside 90 % of the sphere's disk, seen from the origin.
            let u = snell::sampling::concentric_disk(s.next_2d()) * 0.9;
            let target =
                c.as_dvec3() + (t1.as_dvec3() * u.x as f64 + t2.as_dvec3() * u.y as f64) * r as f64;
            let d = target.normalize().as_vec3();
            // Exact near root in f64 of this f32 ray (whose direction is unit only to rounding).
            let (dd, cc) = (d.as_dvec3(), c.as_dvec3());
            let (a, b) = (dd.length_squared(), dd.dot(cc));
            let disc = b * b - a * (cc.length_squared() - 1.0);
            let exact = (b - disc.max(0.0).sqrt()) / a;
            // Far away, t itself is only representable to its ulp: allow 4 of them on top of
            // 1 % of the radius.
            let tol = 0.01 * r as f64 + 4.0 * f32::EPSILON as f64 * exact;
            for (naive, fails, miss) in [
                (true, &mut fails_n, &mut miss_n),
                (false, &mut fails_s, &mut miss_s),
            ] {
                let t = if naive {
                    sphere::intersect_naive(Vec3::ZERO, d, c, r, 0.0, f32::INFINITY)
                } else {
                    sphere::intersect(Vec3::ZERO, d, c, r, 0.0, f32::INFINITY)
                };
                // The f32 ray itself may miss (exact disc < 0) at the largest ratios: then a
                // hit is the failure.
                match (t, disc >= 0.0) {
                    (None, true) => {
                        *miss += 1;
                        *fails += 1;
                    }
                    (Some(_), false) => *fails += 1,
                    (Some(t), true) if (t as f64 - exact).abs() > tol => *fails += 1,
                    _ => {}
                }
            }
        }
        for (name, fails, miss, pts) in [
            ("naive b²-4ac", fails_n, miss_n, &mut naive_pts),
            ("stable (snell)", fails_s, miss_s, &mut stable_pts),
        ] {
            let frac = fails as f64 / n as f64;
            pts.push((ratio, frac));
            rows.push(vec![
                name.into(),
                f(ratio),
                n.to_string(),
                miss.to_string(),
                (fails - miss).to_string(),
                f(frac),
            ]);
            if (ratio.log10() * 2.0).round() as i32 % 2 == 0 {
                let _ = writeln!(sum, "sphere at distance/radius {ratio:8.0e}, {name:15}: {:6.2}% of rays miss or hit more than 1% of r + 4 ulp off ({miss} misses)", frac * 100.0);
            }
        }
    }
    write_csv(&out.join("case6_sphere_quadratic.csv"), &rows);
    save(
        &Chart {
            title: "6. Rays aimed inside a small, far sphere".into(),
            x_label: "distance / radius".into(),
            y_label: "rays missing or off by > 1% r + 4 ulp".into(),
            x: XAxis::Numeric(Scale::Log {
                min: 10.0,
                max: 1e6,
                zero_floor: false,
            }),
            y: Scale::Log {
                min: 1e-4,
                max: 1.0,
                zero_floor: true,
            },
            kind: Kind::Lines,
            series: vec![
                Series::new("naive b²-4ac quadratic", naive_pts),
                Series::new("stable quadratic (snell)", stable_pts),
            ],
            h_lines: vec![],
            bar_values: false,
        },
        &out.join("case6_sphere_quadratic.png"),
    );

    // ---- degenerate scenes: time and non-finite samples ----
    let mut rows = vec![vec![
        "scene".to_string(),
        "integrator".into(),
        "seconds".into(),
        "nonfinite".into(),
    ]];
    let base = |b: &mut SceneBuilder| {
        let white = b.add_material(diffuse(Vec3::splat(0.7)));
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
    let mut scenes: Vec<(&str, Scene, Camera)> = vec![];
    {
        let mut b = builder();
        base(&mut b);
        let m = b.add_material(mirror(0.9));
        b.add_sphere("tiny", DVec3::new(0.3, 0.5, 0.0), 1e-6, m);
        let s = b.finish().unwrap();
        let c = camera(
            &s,
            DVec3::new(0.3, 0.5, 3e-6),
            DVec3::new(0.3, 0.5, 0.0),
            60.0,
        );
        scenes.push(("mirror sphere r = 1e-6 filling the view", s, c));
    }
    {
        let mut b = builder();
        let white = base(&mut b);
        let g = b.add_material(glass(1.5));
        b.add_sphere("planet", DVec3::new(0.0, -1e6, 0.0), 1e6, white);
        b.add_sphere("ball", DVec3::new(0.0, 0.5, 0.0), 0.5, g);
        let s = b.finish().unwrap();
        let c = camera(
            &s,
            DVec3::new(0.0, 1.0, 3.0),
            DVec3::new(0.0, 0.3, 0.0),
            40.0,
        );
        scenes.push(("glass ball on a planet of r = 1e6", s, c));
    }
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
        let s = b.finish().unwrap();
        let c1 = camera(
            &s,
            DVec3::new(-0.5, 0.7, 0.1),
            DVec3::new(0.0, 0.5, -2.0),
            70.0,
        );
        let c2 = camera(
            &s,
            DVec3::new(0.8, 0.6, -0.2),
            DVec3::new(0.8, 0.6, 1.0),
            70.0,
        );
        scenes.push(("camera inside a glass sphere", s.clone(), c1));
        scenes.push(("camera and light inside a mirror sphere", s, c2));
    }
    for (name, scene, cam) in scenes {
        for (kind, depth) in [(IntegratorKind::Whitted, 16), (IntegratorKind::Path, 1024)] {
            let (_, secs, bad) = render_with(
                &setup(scene.clone(), cam.clone(), 64, 16, kind, depth, 1),
                &RenderOptions::default(),
            );
            rows.push(vec![
                name.into(),
                format!("{kind:?}"),
                f(secs),
                bad.to_string(),
            ]);
            let _ = writeln!(sum, "{name:42} {kind:?} (depth {depth}): {secs:.2} s for 64² × 16 spp, non-finite {bad}");
        }
    }
    write_csv(&out.join("case6_degenerate_scenes.csv"), &rows);
}

// =============================================================================================
// Case 7: tessellated versus analytic sphere
// =============================================================================================

fn case7_tessellation(out: &Path, sum: &mut String) {
    let tess = [
        (8u32, 4u32),
        (16, 8),
        (32, 16),
        (64, 32),
        (128, 64),
        (256, 128),
        (512, 256),
    ];
    let size = 128;
    let spp = 16;
    let median_time = |s: &Setup| {
        let mut t: Vec<f64> = (0..3)
            .map(|_| render_with(s, &RenderOptions::default()).1)
            .collect();
        t.sort_by(|a, b| a.total_cmp(b));
        t[1]
    };
    let (ascene, acam) = room(DMat4::IDENTITY, 1.0, SphereModel::Analytic);
    let amem = Accel::build(&ascene).memory_bytes();
    let asetup = setup(
        ascene.clone(),
        acam.clone(),
        size,
        spp,
        IntegratorKind::Whitted,
        8,
        1,
    );
    let (analytic, _, _) = render_with(&asetup, &RenderOptions::default());
    let atime = median_time(&asetup);
    let mut rows = vec![vec![
        "spheres".to_string(),
        "triangles_per_sphere".into(),
        "block_error".into(),
        "render_seconds".into(),
        "accel_bytes".into(),
    ]];
    rows.push(vec![
        "analytic".into(),
        "0".into(),
        f(0.0),
        f(atime),
        amem.to_string(),
    ]);
    let _ = writeln!(
        sum,
        "analytic spheres: render {atime:.3} s, accel {amem} bytes"
    );
    let (mut err_pts, mut time_pts, mut mem_pts) = (vec![], vec![], vec![]);
    for (s, r) in tess {
        let (scene, cam) = room(DMat4::IDENTITY, 1.0, SphereModel::Mesh(s, r));
        let tris = (scene.triangle_count() - 10) / 2;
        let mem = Accel::build(&scene).memory_bytes();
        let st = setup(scene, cam, size, spp, IntegratorKind::Whitted, 8, 1);
        let (film, _, _) = render_with(&st, &RenderOptions::default());
        let secs = median_time(&st);
        let e = block_error(&film, &analytic);
        err_pts.push((tris as f64, e));
        time_pts.push((tris as f64, secs / atime));
        mem_pts.push((tris as f64, mem as f64 / amem as f64));
        rows.push(vec![
            format!("{s}x{r}"),
            tris.to_string(),
            f(e),
            f(secs),
            mem.to_string(),
        ]);
        let _ = writeln!(sum, "{s:3}×{r:3} ({tris:6} triangles per sphere): block error {:6.3}%, render {secs:.3} s ({:.2}× analytic), accel {mem} bytes ({:.0}× analytic)", e * 100.0, secs / atime, mem as f64 / amem as f64);
    }
    write_csv(&out.join("case7_tessellation.csv"), &rows);
    save(
        &Chart {
            title: "7. Tessellated spheres against analytic spheres (default room)".into(),
            x_label: "triangles per sphere".into(),
            y_label: "error, and cost relative to analytic".into(),
            x: XAxis::Numeric(Scale::Log {
                min: 10.0,
                max: 1e6,
                zero_floor: false,
            }),
            y: Scale::Log {
                min: 1e-6,
                max: 1e5,
                zero_floor: false,
            },
            kind: Kind::Lines,
            series: vec![
                Series::new("8x8 block error vs analytic render", err_pts),
                Series::new("render time / analytic render time", time_pts).dashed(),
                Series::new("BVH + primitive memory / analytic", mem_pts).dashed(),
            ],
            h_lines: vec![(1.0, "analytic cost = 1".into()), (0.01, "1% error".into())],
            bar_values: false,
        },
        &out.join("case7_tessellation.png"),
    );
}
// =============================================================================================
// A small chart plotter: line charts (linear or log axes) and grouped bar charts into PNG,
// with a built-in 5×7 bitmap font, so the charts need no dependency beyond `image`.
// =============================================================================================

mod plot {
    use image::{Rgb, RgbImage};

    /// Colours of successive series (a colour-blind-friendly qualitative palette).
    pub const PALETTE: [[u8; 3]; 10] = [
        [0, 114, 178],
        [213, 94, 0],
        [0, 158, 115],
        [204, 121, 167],
        [230, 159, 0],
        [86, 180, 233],
        [90, 90, 90],
        [150, 40, 40],
        [120, 90, 200],
        [160, 150, 20],
    ];

    /// One line (or one bar group member) of a chart.
    #[derive(Clone, Debug)]
    pub struct Series {
        pub name: String,
        /// (x, y) points; for bar charts x is the category index.
        pub points: Vec<(f64, f64)>,
        pub dashed: bool,
    }

    impl Series {
        pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
            Series {
                name: name.into(),
                points,
                dashed: false,
            }
        }
        pub fn dashed(mut self) -> Self {
            self.dashed = true;
            self
        }
    }

    /// How values map to pixels along one axis.
    #[derive(Clone, Copy, Debug)]
    #[allow(dead_code)] // the charts of this file happen to use only log scales
    pub enum Scale {
        Linear {
            min: f64,
            max: f64,
        },
        /// Logarithmic from `min` to `max`; with `zero_floor`, values ≤ `min` (including 0) are
        /// drawn on the bottom line, which is labelled "0".
        Log {
            min: f64,
            max: f64,
            zero_floor: bool,
        },
    }

    impl Scale {
        fn frac(&self, v: f64) -> f64 {
            match *self {
                Scale::Linear { min, max } => (v - min) / (max - min),
                Scale::Log { min, max, .. } => {
                    let v = if v > min { v } else { min };
                    (v.log10() - min.log10()) / (max.log10() - min.log10())
                }
            }
        }

        /// Tick positions and labels.
        fn ticks(&self) -> Vec<(f64, String)> {
            match *self {
                Scale::Linear { min, max } => {
                    let span = max - min;
                    let raw = span / 6.0;
                    let mag = 10f64.powf(raw.log10().floor());
                    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
                        .iter()
                        .map(|m| m * mag)
                        .find(|s| span / s <= 7.0)
                        .unwrap_or(mag * 10.0);
                    let mut out = vec![];
                    let mut v = (min / step).ceil() * step;
                    while v <= max + step * 1e-9 {
                        out.push((v, fmt_tick(v, step)));
                        v += step;
                    }
                    out
                }
                Scale::Log {
                    min,
                    max,
                    zero_floor,
                } => {
                    let (a, b) = (min.log10().ceil() as i32, max.log10().floor() as i32);
                    let every = ((b - a) / 8).max(1);
                    let mut out: Vec<(f64, String)> = (a..=b)
                        .filter(|e| (e - a) % every == 0)
                        .map(|e| (10f64.powi(e), pow10_label(e)))
                        .collect();
                    if zero_floor {
                        if let Some(first) = out.first_mut() {
                            if (first.0 - min).abs() < min * 1e-9 {
                                first.1 = "0".into();
                            }
                        }
                    }
                    out
                }
            }
        }
    }

    fn pow10_label(e: i32) -> String {
        match e {
            0 => "1".into(),
            1 => "10".into(),
            2 => "100".into(),
            -1 => "0.1".into(),
            -2 => "0.01".into(),
            _ => format!("1e{e}"),
        }
    }

    fn fmt_tick(v: f64, step: f64) -> String {
        if v.abs() < step * 1e-9 {
            return "0".into();
        }
        let decimals = (-step.log10().floor()).max(0.0) as usize
            + if (step / 10f64.powf(step.log10().floor()) - 2.5).abs() < 1e-9 {
                1
            } else {
                0
            };
        format!("{v:.decimals$}")
    }

    /// What the x axis shows.
    #[derive(Clone, Debug)]
    pub enum XAxis {
        Numeric(Scale),
        /// Named categories at x = 0, 1, 2, …
        Categories(Vec<String>),
    }

    #[derive(Clone, Copy, Debug, PartialEq)]
    pub enum Kind {
        Lines,
        Bars,
    }

    /// A chart: title, axes, series.
    #[derive(Clone, Debug)]
    pub struct Chart {
        pub title: String,
        pub x_label: String,
        pub y_label: String,
        pub x: XAxis,
        pub y: Scale,
        pub kind: Kind,
        pub series: Vec<Series>,
        /// Horizontal reference lines (value, label).
        pub h_lines: Vec<(f64, String)>,
        /// Print each bar's value above it.
        pub bar_values: bool,
    }

    const W: u32 = 1000;
    /// Height of the plot part; the legend rows below it add to the image height.
    const H: u32 = 620;
    const LEGEND_ROW: i32 = 24;
    const LEFT: i32 = 96;
    const RIGHT: i32 = 24;
    const TOP: i32 = 56;
    const BOTTOM: i32 = 92;
    const WHITE: [u8; 3] = [255, 255, 255];
    const BLACK: [u8; 3] = [20, 20, 20];
    const GRID: [u8; 3] = [226, 226, 226];

    struct Canvas {
        img: RgbImage,
    }

    impl Canvas {
        fn put(&mut self, x: i32, y: i32, c: [u8; 3]) {
            if x >= 0 && y >= 0 && (x as u32) < self.img.width() && (y as u32) < self.img.height() {
                self.img.put_pixel(x as u32, y as u32, Rgb(c));
            }
        }

        fn rect(&mut self, x0: i32, y0: i32, x1: i32, y1: i32, c: [u8; 3]) {
            for y in y0.min(y1)..=y0.max(y1) {
                for x in x0.min(x1)..=x0.max(x1) {
                    self.put(x, y, c);
                }
            }
        }

        fn dot(&mut self, x: f64, y: f64, r: f64, c: [u8; 3]) {
            let ri = r.ceil() as i32;
            for dy in -ri..=ri {
                for dx in -ri..=ri {
                    let (px, py) = (x.round() as i32 + dx, y.round() as i32 + dy);
                    let d2 = (px as f64 - x).powi(2) + (py as f64 - y).powi(2);
                    if d2 <= r * r {
                        self.put(px, py, c);
                    }
                }
            }
        }

        /// A thick line; `dash` = Some(period) draws it dashed. Returns nothing; `phase` lets
        /// a polyline keep its dash pattern across segments.
        fn line(
            &mut self,
            a: (f64, f64),
            b: (f64, f64),
            width: f64,
            c: [u8; 3],
            dash: Option<f64>,
            phase: &mut f64,
        ) {
            let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
            let steps = (len * 2.0).ceil().max(1.0) as usize;
            for i in 0..=steps {
                let t = i as f64 / steps as f64;
                let s = *phase + t * len;
                if let Some(p) = dash {
                    if (s / p).fract() > 0.6 {
                        continue;
                    }
                }
                self.dot(a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t, width / 2.0, c);
            }
            *phase += len;
        }

        fn text(&mut self, x: i32, y: i32, s: &str, scale: i32, c: [u8; 3]) {
            let mut cx = x;
            for ch in s.chars() {
                let g = super::font::glyph(ch);
                let drop = super::font::descent(ch) * scale;
                for (row, bits) in g.iter().enumerate() {
                    for col in 0..5 {
                        if bits & (0b10000 >> col) != 0 {
                            self.rect(
                                cx + col * scale,
                                y + drop + row as i32 * scale,
                                cx + col * scale + scale - 1,
                                y + drop + row as i32 * scale + scale - 1,
                                c,
                            );
                        }
                    }
                }
                cx += 6 * scale;
            }
        }

        /// Text rotated 90° counter-clockwise, starting at (x, y) and running upwards.
        fn text_up(&mut self, x: i32, y: i32, s: &str, scale: i32, c: [u8; 3]) {
            let mut cy = y;
            for ch in s.chars() {
                let g = super::font::glyph(ch);
                let drop = super::font::descent(ch) * scale;
                for (row, bits) in g.iter().enumerate() {
                    for col in 0..5 {
                        if bits & (0b10000 >> col) != 0 {
                            let px = x + drop + row as i32 * scale;
                            let py = cy - col * scale;
                            self.rect(px, py - scale + 1, px + scale - 1, py, c);
                        }
                    }
                }
                cy -= 6 * scale;
            }
        }
    }

    /// A long category label in two lines, split at the space nearest its middle.
    fn split_label(s: &str) -> Vec<String> {
        let mid = s.chars().count() / 2;
        let best = s
            .char_indices()
            .filter(|(_, c)| *c == ' ')
            .map(|(i, _)| i)
            .min_by_key(|&i| (s[..i].chars().count() as i64 - mid as i64).abs());
        match best {
            Some(i) => vec![s[..i].to_string(), s[i + 1..].to_string()],
            None => vec![s.to_string()],
        }
    }

    pub fn text_width(s: &str, scale: i32) -> i32 {
        s.chars().count() as i32 * 6 * scale - scale
    }

    impl Chart {
        /// Renders the chart into a PNG at `path`.
        pub fn save(&self, path: &std::path::Path) -> image::ImageResult<()> {
            // Legend entries are laid out in rows below the x-axis label, wrapping at the width.
            let mut legend_pos = vec![];
            let (mut lx, mut row) = (LEFT, 0);
            for s in &self.series {
                let w = text_width(&s.name, 2) + 64;
                if lx + w > W as i32 - RIGHT && lx > LEFT {
                    lx = LEFT;
                    row += 1;
                }
                legend_pos.push((lx, row));
                lx += w;
            }
            let rows = if self.series.is_empty() { 0 } else { row + 1 };
            let mut cv = Canvas {
                img: RgbImage::from_pixel(W, H + (rows * LEGEND_ROW) as u32 + 8, Rgb(WHITE)),
            };
            let (x0, x1) = (LEFT, W as i32 - RIGHT);
            let (y0, y1) = (TOP, H as i32 - BOTTOM);
            let n_cat = match &self.x {
                XAxis::Categories(c) => c.len(),
                _ => 0,
            };
            let px = |x: f64| -> f64 {
                match &self.x {
                    XAxis::Numeric(s) => x0 as f64 + s.frac(x) * (x1 - x0) as f64,
                    XAxis::Categories(_) => x0 as f64 + (x + 0.5) / n_cat as f64 * (x1 - x0) as f64,
                }
            };
            let py = |y: f64| -> f64 {
                y1 as f64 - self.y.frac(y).clamp(-0.02, 1.02) * (y1 - y0) as f64
            };

            // Grid and tick labels.
            for (v, label) in self.y.ticks() {
                let y = py(v).round() as i32;
                cv.rect(x0, y, x1, y, GRID);
                cv.rect(x0 - 6, y, x0, y, BLACK);
                cv.text(x0 - 10 - text_width(&label, 2), y - 7, &label, 2, BLACK);
            }
            match &self.x {
                XAxis::Numeric(s) => {
                    for (v, label) in s.ticks() {
                        let x = px(v).round() as i32;
                        cv.rect(x, y0, x, y1, GRID);
                        cv.rect(x, y1, x, y1 + 6, BLACK);
                        cv.text(x - text_width(&label, 2) / 2, y1 + 12, &label, 2, BLACK);
                    }
                }
                XAxis::Categories(cats) => {
                    let slot = (x1 - x0) / cats.len().max(1) as i32 - 6;
                    for (i, c) in cats.iter().enumerate() {
                        let x = px(i as f64).round() as i32;
                        // One line if it fits its slot, else two lines split at a space, at the
                        // larger size that fits.
                        let lines = if text_width(c, 2) <= slot {
                            vec![c.clone()]
                        } else {
                            split_label(c)
                        };
                        let widest = lines.iter().map(|l| text_width(l, 2)).max().unwrap_or(0);
                        let scale = if widest <= slot { 2 } else { 1 };
                        for (k, l) in lines.iter().enumerate() {
                            cv.text(
                                x - text_width(l, scale) / 2,
                                y1 + 10 + k as i32 * 9 * scale,
                                l,
                                scale,
                                BLACK,
                            );
                        }
                    }
                }
            }
            // Reference lines.
            for (v, label) in &self.h_lines {
                let y = py(*v);
                let mut ph = 0.0;
                cv.line(
                    (x0 as f64, y),
                    (x1 as f64, y),
                    1.5,
                    [120, 120, 120],
                    Some(10.0),
                    &mut ph,
                );
                cv.text(
                    x1 - 6 - text_width(label, 1),
                    y.round() as i32 - 10,
                    label,
                    1,
                    [90, 90, 90],
                );
            }

            match self.kind {
                Kind::Lines => {
                    for (k, s) in self.series.iter().enumerate() {
                        let c = PALETTE[k % PALETTE.len()];
                        let pts: Vec<(f64, f64)> = s
                            .points
                            .iter()
                            .filter(|p| p.0.is_finite() && p.1.is_finite())
                            .map(|p| (px(p.0), py(p.1)))
                            .collect();
                        let mut ph = 0.0;
                        for w in pts.windows(2) {
                            cv.line(w[0], w[1], 3.0, c, s.dashed.then_some(14.0), &mut ph);
                        }
                        for p in &pts {
                            cv.dot(p.0, p.1, 4.5, c);
                            cv.dot(p.0, p.1, 2.0, WHITE);
                        }
                    }
                }
                Kind::Bars => {
                    let groups = n_cat.max(1) as f64;
                    let slot = (x1 - x0) as f64 / groups;
                    let nser = self.series.len().max(1) as f64;
                    let bar = slot * 0.8 / nser;
                    let base = py(match self.y {
                        Scale::Linear { min, .. } => min.max(0.0),
                        Scale::Log { min, .. } => min,
                    });
                    for (k, s) in self.series.iter().enumerate() {
                        let c = PALETTE[k % PALETTE.len()];
                        for &(x, y) in &s.points {
                            let left = x0 as f64 + x * slot + slot * 0.1 + k as f64 * bar;
                            let top = py(y);
                            cv.rect(
                                left.round() as i32 + 1,
                                top.round() as i32,
                                (left + bar).round() as i32 - 1,
                                base.round() as i32,
                                c,
                            );
                            if self.bar_values {
                                let label = fmt_value(y);
                                let tw = text_width(&label, 1);
                                cv.text(
                                    (left + bar / 2.0).round() as i32 - tw / 2,
                                    top.round() as i32 - 11,
                                    &label,
                                    1,
                                    BLACK,
                                );
                            }
                        }
                    }
                }
            }

            // Frame, title, axis labels.
            cv.rect(x0, y0, x1, y0, BLACK);
            cv.rect(x0, y1, x1, y1, BLACK);
            cv.rect(x0, y0, x0, y1, BLACK);
            cv.rect(x1, y0, x1, y1, BLACK);
            let ts = if text_width(&self.title, 3) <= W as i32 - 20 {
                3
            } else {
                2
            };
            cv.text(
                (W as i32 - text_width(&self.title, ts)) / 2,
                14,
                &self.title,
                ts,
                BLACK,
            );
            cv.text(
                (x0 + x1 - text_width(&self.x_label, 2)) / 2,
                H as i32 - 30,
                &self.x_label,
                2,
                BLACK,
            );
            let ys = if text_width(&self.y_label, 2) <= y1 - y0 {
                2
            } else {
                1
            };
            cv.text_up(
                12,
                (y0 + y1 + text_width(&self.y_label, ys)) / 2,
                &self.y_label,
                ys,
                BLACK,
            );

            for (k, s) in self.series.iter().enumerate() {
                let c = PALETTE[k % PALETTE.len()];
                let (lx, row) = legend_pos[k];
                let yy = H as i32 + row * LEGEND_ROW - 6;
                let mut ph = 0.0;
                match self.kind {
                    Kind::Lines => {
                        cv.line(
                            ((lx + 4) as f64, (yy + 7) as f64),
                            ((lx + 40) as f64, (yy + 7) as f64),
                            3.0,
                            c,
                            s.dashed.then_some(14.0),
                            &mut ph,
                        );
                        cv.dot((lx + 22) as f64, (yy + 7) as f64, 4.5, c);
                        cv.dot((lx + 22) as f64, (yy + 7) as f64, 2.0, WHITE);
                    }
                    Kind::Bars => cv.rect(lx + 8, yy, lx + 38, yy + 14, c),
                }
                cv.text(lx + 48, yy, &s.name, 2, BLACK);
            }
            cv.img.save(path)
        }
    }

    /// A compact number for bar labels.
    pub fn fmt_value(v: f64) -> String {
        if v == 0.0 {
            "0".into()
        } else if v.abs() >= 1e4 || v.abs() < 1e-2 {
            format!("{v:.1e}")
        } else if v.fract() == 0.0 {
            format!("{v:.0}")
        } else {
            format!("{v:.3}")
        }
    }
}

// =============================================================================================
// The 5×7 bitmap font of the charts (drawn for this project): each glyph is seven rows of five
// bits, most significant bit on the left; letters with descenders start at the x-height and are
// drawn two rows lower.
// =============================================================================================

mod font {
    const GLYPHS: &[(char, [u8; 7])] = &[
        (' ', [0, 0, 0, 0, 0, 0, 0]),
        (
            '0',
            [
                0b01110, 0b10001, 0b10011, 0b10101, 0b11001, 0b10001, 0b01110,
            ],
        ),
        (
            '1',
            [
                0b00100, 0b01100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110,
            ],
        ),
        (
            '2',
            [
                0b01110, 0b10001, 0b00001, 0b00010, 0b00100, 0b01000, 0b11111,
            ],
        ),
        (
            '3',
            [
                0b11110, 0b00001, 0b00001, 0b01110, 0b00001, 0b00001, 0b11110,
            ],
        ),
        (
            '4',
            [
                0b00010, 0b00110, 0b01010, 0b10010, 0b11111, 0b00010, 0b00010,
            ],
        ),
        (
            '5',
            [
                0b11111, 0b10000, 0b11110, 0b00001, 0b00001, 0b10001, 0b01110,
            ],
        ),
        (
            '6',
            [
                0b00110, 0b01000, 0b10000, 0b11110, 0b10001, 0b10001, 0b01110,
            ],
        ),
        (
            '7',
            [
                0b11111, 0b00001, 0b00010, 0b00100, 0b01000, 0b01000, 0b01000,
            ],
        ),
        (
            '8',
            [
                0b01110, 0b10001, 0b10001, 0b01110, 0b10001, 0b10001, 0b01110,
            ],
        ),
        (
            '9',
            [
                0b01110, 0b10001, 0b10001, 0b01111, 0b00001, 0b00010, 0b01100,
            ],
        ),
        (
            'A',
            [
                0b01110, 0b10001, 0b10001, 0b11111, 0b10001, 0b10001, 0b10001,
            ],
        ),
        (
            'B',
            [
                0b11110, 0b10001, 0b10001, 0b11110, 0b10001, 0b10001, 0b11110,
            ],
        ),
        (
            'C',
            [
                0b01110, 0b10001, 0b10000, 0b10000, 0b10000, 0b10001, 0b01110,
            ],
        ),
        (
            'D',
            [
                0b11100, 0b10010, 0b10001, 0b10001, 0b10001, 0b10010, 0b11100,
            ],
        ),
        (
            'E',
            [
                0b11111, 0b10000, 0b10000, 0b11110, 0b10000, 0b10000, 0b11111,
            ],
        ),
        (
            'F',
            [
                0b11111, 0b10000, 0b10000, 0b11110, 0b10000, 0b10000, 0b10000,
            ],
        ),
        (
            'G',
            [
                0b01110, 0b10001, 0b10000, 0b10111, 0b10001, 0b10001, 0b01111,
            ],
        ),
        (
            'H',
            [
                0b10001, 0b10001, 0b10001, 0b11111, 0b10001, 0b10001, 0b10001,
            ],
        ),
        (
            'I',
            [
                0b01110, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110,
            ],
        ),
        (
            'J',
            [
                0b00111, 0b00010, 0b00010, 0b00010, 0b00010, 0b10010, 0b01100,
            ],
        ),
        (
            'K',
            [
                0b10001, 0b10010, 0b10100, 0b11000, 0b10100, 0b10010, 0b10001,
            ],
        ),
        (
            'L',
            [
                0b10000, 0b10000, 0b10000, 0b10000, 0b10000, 0b10000, 0b11111,
            ],
        ),
        (
            'M',
            [
                0b10001, 0b11011, 0b10101, 0b10101, 0b10001, 0b10001, 0b10001,
            ],
        ),
        (
            'N',
            [
                0b10001, 0b10001, 0b11001, 0b10101, 0b10011, 0b10001, 0b10001,
            ],
        ),
        (
            'O',
            [
                0b01110, 0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b01110,
            ],
        ),
        (
            'P',
            [
                0b11110, 0b10001, 0b10001, 0b11110, 0b10000, 0b10000, 0b10000,
            ],
        ),
        (
            'Q',
            [
                0b01110, 0b10001, 0b10001, 0b10001, 0b10101, 0b10010, 0b01101,
            ],
        ),
        (
            'R',
            [
                0b11110, 0b10001, 0b10001, 0b11110, 0b10100, 0b10010, 0b10001,
            ],
        ),
        (
            'S',
            [
                0b01111, 0b10000, 0b10000, 0b01110, 0b00001, 0b00001, 0b11110,
            ],
        ),
        (
            'T',
            [
                0b11111, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100,
            ],
        ),
        (
            'U',
            [
                0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b01110,
            ],
        ),
        (
            'V',
            [
                0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b01010, 0b00100,
            ],
        ),
        (
            'W',
            [
                0b10001, 0b10001, 0b10001, 0b10101, 0b10101, 0b10101, 0b01010,
            ],
        ),
        (
            'X',
            [
                0b10001, 0b10001, 0b01010, 0b00100, 0b01010, 0b10001, 0b10001,
            ],
        ),
        (
            'Y',
            [
                0b10001, 0b10001, 0b01010, 0b00100, 0b00100, 0b00100, 0b00100,
            ],
        ),
        (
            'Z',
            [
                0b11111, 0b00001, 0b00010, 0b00100, 0b01000, 0b10000, 0b11111,
            ],
        ),
        ('a', [0, 0, 0b01110, 0b00001, 0b01111, 0b10001, 0b01111]),
        (
            'b',
            [
                0b10000, 0b10000, 0b10110, 0b11001, 0b10001, 0b10001, 0b11110,
            ],
        ),
        ('c', [0, 0, 0b01110, 0b10000, 0b10000, 0b10001, 0b01110]),
        (
            'd',
            [
                0b00001, 0b00001, 0b01101, 0b10011, 0b10001, 0b10001, 0b01111,
            ],
        ),
        ('e', [0, 0, 0b01110, 0b10001, 0b11111, 0b10000, 0b01110]),
        (
            'f',
            [
                0b00110, 0b01001, 0b01000, 0b11100, 0b01000, 0b01000, 0b01000,
            ],
        ),
        (
            'g',
            [
                0b01111, 0b10001, 0b10001, 0b01111, 0b00001, 0b00001, 0b01110,
            ],
        ),
        (
            'h',
            [
                0b10000, 0b10000, 0b10110, 0b11001, 0b10001, 0b10001, 0b10001,
            ],
        ),
        (
            'i',
            [0b00100, 0, 0b01100, 0b00100, 0b00100, 0b00100, 0b01110],
        ),
        (
            'j',
            [0b00010, 0, 0b00110, 0b00010, 0b00010, 0b10010, 0b01100],
        ),
        (
            'k',
            [
                0b10000, 0b10000, 0b10010, 0b10100, 0b11000, 0b10100, 0b10010,
            ],
        ),
        (
            'l',
            [
                0b01100, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110,
            ],
        ),
        ('m', [0, 0, 0b11010, 0b10101, 0b10101, 0b10001, 0b10001]),
        ('n', [0, 0, 0b10110, 0b11001, 0b10001, 0b10001, 0b10001]),
        ('o', [0, 0, 0b01110, 0b10001, 0b10001, 0b10001, 0b01110]),
        (
            'p',
            [
                0b11110, 0b10001, 0b10001, 0b11110, 0b10000, 0b10000, 0b10000,
            ],
        ),
        (
            'q',
            [
                0b01111, 0b10001, 0b10001, 0b01111, 0b00001, 0b00001, 0b00001,
            ],
        ),
        ('r', [0, 0, 0b10110, 0b11001, 0b10000, 0b10000, 0b10000]),
        ('s', [0, 0, 0b01110, 0b10000, 0b01110, 0b00001, 0b11110]),
        (
            't',
            [
                0b01000, 0b01000, 0b11100, 0b01000, 0b01000, 0b01001, 0b00110,
            ],
        ),
        ('u', [0, 0, 0b10001, 0b10001, 0b10001, 0b10011, 0b01101]),
        ('v', [0, 0, 0b10001, 0b10001, 0b10001, 0b01010, 0b00100]),
        ('w', [0, 0, 0b10001, 0b10001, 0b10101, 0b10101, 0b01010]),
        ('x', [0, 0, 0b10001, 0b01010, 0b00100, 0b01010, 0b10001]),
        (
            'y',
            [
                0b10001, 0b10001, 0b10001, 0b01111, 0b00001, 0b10001, 0b01110,
            ],
        ),
        ('z', [0, 0, 0b11111, 0b00010, 0b00100, 0b01000, 0b11111]),
        ('.', [0, 0, 0, 0, 0, 0b01100, 0b01100]),
        (',', [0, 0, 0, 0, 0b01100, 0b00100, 0b01000]),
        (':', [0, 0b01100, 0b01100, 0, 0b01100, 0b01100, 0]),
        (';', [0, 0b01100, 0b01100, 0, 0b01100, 0b00100, 0b01000]),
        ('-', [0, 0, 0, 0b11111, 0, 0, 0]),
        ('+', [0, 0b00100, 0b00100, 0b11111, 0b00100, 0b00100, 0]),
        ('=', [0, 0, 0b11111, 0, 0b11111, 0, 0]),
        (
            '(',
            [
                0b00010, 0b00100, 0b01000, 0b01000, 0b01000, 0b00100, 0b00010,
            ],
        ),
        (
            ')',
            [
                0b01000, 0b00100, 0b00010, 0b00010, 0b00010, 0b00100, 0b01000,
            ],
        ),
        (
            '[',
            [
                0b01110, 0b01000, 0b01000, 0b01000, 0b01000, 0b01000, 0b01110,
            ],
        ),
        (
            ']',
            [
                0b01110, 0b00010, 0b00010, 0b00010, 0b00010, 0b00010, 0b01110,
            ],
        ),
        (
            '/',
            [
                0b00001, 0b00010, 0b00010, 0b00100, 0b01000, 0b01000, 0b10000,
            ],
        ),
        (
            '%',
            [
                0b11000, 0b11001, 0b00010, 0b00100, 0b01000, 0b10011, 0b00011,
            ],
        ),
        ('_', [0, 0, 0, 0, 0, 0, 0b11111]),
        ('\'', [0b00100, 0b00100, 0b01000, 0, 0, 0, 0]),
        (
            '<',
            [
                0b00010, 0b00100, 0b01000, 0b10000, 0b01000, 0b00100, 0b00010,
            ],
        ),
        (
            '>',
            [
                0b01000, 0b00100, 0b00010, 0b00001, 0b00010, 0b00100, 0b01000,
            ],
        ),
        ('*', [0, 0b00100, 0b10101, 0b01110, 0b10101, 0b00100, 0]),
        (
            '#',
            [
                0b01010, 0b01010, 0b11111, 0b01010, 0b11111, 0b01010, 0b01010,
            ],
        ),
        (
            '?',
            [0b01110, 0b10001, 0b00001, 0b00010, 0b00100, 0, 0b00100],
        ),
        (
            '!',
            [0b00100, 0b00100, 0b00100, 0b00100, 0b00100, 0, 0b00100],
        ),
        (
            '&',
            [
                0b01100, 0b10010, 0b10100, 0b01000, 0b10101, 0b10010, 0b01101,
            ],
        ),
        ('|', [0b00100; 7]),
        ('^', [0b00100, 0b01010, 0b10001, 0, 0, 0, 0]),
        ('~', [0, 0, 0b01000, 0b10101, 0b00010, 0, 0]),
        ('×', [0, 0b10001, 0b01010, 0b00100, 0b01010, 0b10001, 0]),
        ('ε', [0, 0, 0b01111, 0b10000, 0b11110, 0b10000, 0b01111]),
        ('°', [0b01100, 0b10010, 0b10010, 0b01100, 0, 0, 0]),
        ('²', [0b01100, 0b10010, 0b00100, 0b01000, 0b11110, 0, 0]),
        (
            '≤',
            [0b00010, 0b00100, 0b01000, 0b00100, 0b00010, 0, 0b01110],
        ),
        (
            'ρ',
            [
                0b01110, 0b10001, 0b10001, 0b11110, 0b10000, 0b10000, 0b10000,
            ],
        ),
        (
            'η',
            [
                0b10110, 0b11001, 0b10001, 0b10001, 0b10001, 0b00001, 0b00001,
            ],
        ),
        ('–', [0, 0, 0, 0b11111, 0, 0, 0]),
        ('—', [0, 0, 0, 0b11111, 0, 0, 0]),
    ];

    /// Rows by which a glyph is drawn below the others: letters with descenders are designed
    /// from the x-height down.
    pub fn descent(c: char) -> i32 {
        if matches!(c, 'g' | 'p' | 'q' | 'y' | 'ρ' | 'η') {
            2
        } else {
            0
        }
    }

    /// The rows of `c`'s glyph ('?' for characters the font lacks).
    pub fn glyph(c: char) -> [u8; 7] {
        GLYPHS
            .iter()
            .find(|(k, _)| *k == c)
            .or_else(|| GLYPHS.iter().find(|(k, _)| *k == '?'))
            .map(|(_, g)| *g)
            .unwrap_or([0; 7])
    }
}
