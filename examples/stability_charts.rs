//! Measures the eight stability cases of `tests/stability.rs` for snell's methods and for the
//! textbook variants, and writes one CSV and one PNG chart per measurement into a directory:
//!
//! ```text
//! cargo run --profile fast-test --example stability_charts -- docs/stability
//! cargo run --profile fast-test --example stability_charts -- /tmp/stability 2 5   # only cases 2 and 5
//! ```
//!
//! Everything is traced by the library. The textbook variants are the ones snell keeps
//! selectable — `RenderOptions { offset: RayOffset::Fixed(ε), triangle_test:
//! TriangleTest::MollerTrumbore, .. }`, `Accel::triangle_test`, the b² − 4ac quadratic
//! `accel::sphere::intersect_naive` — plus f32 world coordinates (the scene's re-centring
//! undone before the render) and, for the shading-normal cases, the direction a raw shading
//! normal gives at each first hit, measured with snell's own hit records and BSDF helpers.
//! The charts are drawn by `snell::plot`; `docs/stability.md` explains each one and
//! quotes the numbers printed here.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use glam::{DMat4, DVec3, Vec2, Vec3};
use rayon::prelude::*;
use snell::accel::{sphere, triangle, Accel, Hit, Ray, RayOffset, TriangleTest};
use snell::bsdf::{fresnel_dielectric, reflect, refract};
use snell::film::Film;
use snell::plot::{Chart, HLine, Layout, Series};
use snell::render::{self, IntegratorKind, RenderOptions, Setup};
use snell::scene::builder::{LocalMesh, SphereHint};
use snell::scene::spheres::uv_sphere;
use snell::scene::{Bsdf, Camera, Light, LoadOptions, Material, Scene, SceneBuilder, SpotLight};
use snell::{Error, Result};

#[path = "../tests/support/geometry.rs"]
mod geometry;
use geometry::*;
#[path = "../tests/support/normal_mapped.rs"]
mod normal_mapped;

/// One case: writes its CSVs and charts into the directory and appends to the summary.
type CaseFn = fn(&Path, &mut String) -> Result<()>;

/// Size of every chart, in pixels: wider than the benchmark's, for the legends' long names.
const CHART_W: u32 = 1200;
const CHART_H: u32 = 620;

fn main() -> Result<()> {
    let out = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "docs/stability".into()),
    );
    std::fs::create_dir_all(&out).map_err(|e| Error::io(&out, e))?;
    let t0 = Instant::now();
    let mut summary = String::new();
    let cases: [(&str, CaseFn); 8] = [
        ("1 scale", case1_scale),
        ("2 watertight", case2_watertight),
        ("3 shading normals", case3_shading_normals),
        ("4 grazing and TIR", case4_grazing),
        ("5 furnace", case5_furnace),
        ("6 degenerate input", case6_degenerate),
        ("7 tessellation", case7_tessellation),
        ("8 normal maps", case8_normal_maps),
    ];
    let only: Vec<String> = std::env::args().skip(2).collect();
    for (name, f) in cases {
        if !only.is_empty() && !only.iter().any(|o| name.starts_with(o.as_str())) {
            continue;
        }
        let t = Instant::now();
        eprintln!("== case {name}");
        let _ = writeln!(summary, "\n## case {name}");
        f(&out, &mut summary)?;
        eprintln!("   ({:.1} s)", t.elapsed().as_secs_f64());
    }
    let _ = writeln!(summary, "\ntotal {:.0} s", t0.elapsed().as_secs_f64());
    // The summary of a full run is kept with the charts; a partial run only prints its part.
    if only.is_empty() {
        let path = out.join("summary.txt");
        std::fs::write(&path, &summary).map_err(|e| Error::io(&path, e))?;
    }
    print!("{summary}");
    Ok(())
}

/// Writes `rows` (the first is the header) as CSV.
fn write_csv(path: &Path, rows: &[Vec<String>]) -> Result<()> {
    let mut s = String::new();
    for r in rows {
        s.push_str(&r.join(","));
        s.push('\n');
    }
    std::fs::write(path, s).map_err(|e| Error::io(path, e))
}

/// A series of points with a line and markers.
fn line(name: impl Into<String>, points: Vec<(f64, f64)>) -> Series {
    Series {
        name: name.into(),
        points,
        ..Default::default()
    }
}

/// One marker per category for each series, the series side by side around each category's
/// x (what grouped bars would show), every marker labelled with its value.
fn dots(series: Vec<(String, Vec<(f64, f64)>)>, labelled: bool) -> Vec<Series> {
    let n = series.len() as f64;
    series
        .into_iter()
        .enumerate()
        .map(|(i, (name, pts))| {
            let shift = (i as f64 - (n - 1.0) / 2.0) * 0.5 / n;
            Series {
                name,
                labels: if labelled {
                    pts.iter().map(|p| snell::plot::fmt_tick(p.1)).collect()
                } else {
                    vec![]
                },
                points: pts.into_iter().map(|(x, y)| (x + shift, y)).collect(),
                markers_only: true,
            }
        })
        .collect()
}

/// A chart with log axes (x numeric unless `layout` names categories), written as
/// `out/file`.
fn save(out: &Path, file: &str, chart: Chart, layout: Layout) -> Result<()> {
    let chart = Chart {
        x_log: true,
        y_log: true,
        ..chart
    };
    chart.save_with(&layout, &out.join(file), CHART_W, CHART_H)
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
        two_sided_emission: true,
        absorption: Vec3::ZERO,
        alpha: Default::default(),
        notes: vec![],
        textures: Default::default(),
        pbr: None,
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

/// The default room of `models/` placed by `xf`, light × `gain`.
fn room(xf: DMat4, gain: f64, spheres: SphereModel) -> Result<(Scene, Camera)> {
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
    let scene = b.finish()?;
    let cam = scene.cameras[0].clone();
    Ok((scene, cam))
}

/// A camera given in world coordinates, moved into the scene's re-centred frame.
fn camera(scene: &Scene, from: DVec3, at: DVec3, yfov_deg: f32) -> Result<Camera> {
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
    .ok_or_else(|| Error::Usage(format!("no camera from {from} towards {at}")))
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
            Light::Point { position, .. } | Light::Spot(SpotLight { position, .. }) => {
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
fn render_with(s: &Setup, opts: &RenderOptions) -> Result<(Film, f64, u64)> {
    let t = Instant::now();
    let (film, stats) = render::render(s, opts)?;
    let bad = film.nonfinite_count() as u64 + stats.dropped_samples;
    Ok((film, t.elapsed().as_secs_f64(), bad))
}

/// The textbook way of tracing: a fixed offset ε along the normal and Möller–Trumbore.
fn textbook(eps: f32) -> RenderOptions {
    RenderOptions {
        offset: RayOffset::Fixed(eps),
        triangle_test: TriangleTest::MollerTrumbore,
        ..Default::default()
    }
}

fn lum(film: &Film, i: usize) -> f64 {
    let p = film.beauty[i];
    (p[0] as f64 + p[1] as f64 + p[2] as f64) / 3.0
}

/// Mean 8×8-block relative error of `a` against `b`, as `snell compare` measures it.
fn block_error(a: &Film, b: &Film) -> f64 {
    let rgb = |f: &Film| -> Vec<[f32; 3]> { f.beauty.iter().map(|p| [p[0], p[1], p[2]]).collect() };
    snell::compare::compare(&rgb(a), &rgb(b), b.width(), b.height()).block_rel_error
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

fn case1_scale(out: &Path, sum: &mut String) -> Result<()> {
    let scales = [1e-4, 1e-3, 1e-2, 1e-1, 1.0, 1e1, 1e2, 1e3, 1e4, 1e5];
    let far = DVec3::splat(1e5);
    let (size, spp) = (96, 4);
    let whitted = |scene: Scene, cam: Camera, seed| {
        setup(scene, cam, size, spp, IntegratorKind::Whitted, 8, seed)
    };
    let (s1, c1) = room(DMat4::IDENTITY, 1.0, SphereModel::Analytic)?;
    let opts = RenderOptions::default();
    let (reference, _, _) = render_with(&whitted(s1.clone(), c1.clone(), 1), &opts)?;
    let (other_seed, _, _) = render_with(&whitted(s1.clone(), c1.clone(), 2), &opts)?;
    const REL: f64 = 0.05;
    let noise_frac = differing_fraction(&other_seed, &reference, REL);
    let noise_block = block_error(&other_seed, &reference);
    // Path tracer reference for snell's path line.
    let path =
        |scene: Scene, cam: Camera, seed| setup(scene, cam, 48, 16, IntegratorKind::Path, 16, seed);
    let (path_ref, _, _) = render_with(&path(s1, c1, 1), &opts)?;

    // (name, Whitted options or None for the path tracer, re-centred?)
    let methods: [(&str, Option<RenderOptions>, bool); 6] = [
        (
            "snell: error bounds, re-centred",
            Some(RenderOptions::default()),
            true,
        ),
        ("textbook: fixed eps = 1e-4", Some(textbook(1e-4)), true),
        ("textbook: fixed eps = 1e-2", Some(textbook(1e-2)), true),
        (
            "error bounds, f32 world coords",
            Some(RenderOptions::default()),
            false,
        ),
        (
            "textbook: fixed eps = 1e-4, f32 world coords",
            Some(textbook(1e-4)),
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
    for (name, options, recentre) in methods {
        let mut pts = vec![];
        for &s in &scales {
            let xf = DMat4::from_translation(far) * DMat4::from_scale(DVec3::splat(s));
            let (mut scene, mut cam) = room(xf, s * s, SphereModel::Analytic)?;
            if !recentre {
                (scene, cam) = decentre(&scene, &cam);
            }
            let ((img, _, bad), reference) = match &options {
                Some(o) => (render_with(&whitted(scene, cam, 1), o)?, &reference),
                None => (render_with(&path(scene, cam, 1), &opts)?, &path_ref),
            };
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
        series.push(line(name, pts));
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
    write_csv(&out.join("case1_scale.csv"), &rows)?;
    save(
        out,
        "case1_scale.png",
        Chart {
            title: "1. The default room scaled, 1e5 from the origin".into(),
            x_label: "scale of the room (translated by 1e5 on each axis)".into(),
            y_label: "pixels differing > 5% from scale 1".into(),
            series,
            hlines: vec![HLine {
                y: noise_frac,
                name: "noise floor: same room, other seed".into(),
            }],
            ..Default::default()
        },
        Layout {
            x_range: Some((1e-4, 1e5)),
            y_range: Some((1e-4, 1.0)),
            y_zero_floor: true,
            ..Default::default()
        },
    )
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

fn case2_watertight(out: &Path, sum: &mut String) -> Result<()> {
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
    write_csv(&out.join("case2_watertight.csv"), &rows)?;
    let ymax = mt_pts
        .iter()
        .chain(&wt_pts)
        .map(|p| p.1)
        .fold(1.0, f64::max);
    save(
        out,
        "case2_watertight.png",
        Chart {
            title: "2. Rays from inside closed meshes, aimed at vertices and edges".into(),
            x_label: "closed mesh (f32 world coordinates)".into(),
            y_label: "escapes per 10 M rays".into(),
            series: dots(
                vec![
                    ("textbook: Moller-Trumbore".into(), mt_pts),
                    ("watertight (snell)".into(), wt_pts),
                ],
                true,
            ),
            ..Default::default()
        },
        Layout {
            x_categories: cats,
            y_range: Some((0.1, 10f64.powf(ymax.log10().ceil() + 0.3))),
            y_zero_floor: true,
            ..Default::default()
        },
    )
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

fn lone_sphere(m: Material, model: SphereModel, background: Vec3) -> Result<(Scene, Camera)> {
    let mut b = builder();
    let mi = b.add_material(m);
    add_sphere(&mut b, model, DMat4::IDENTITY, DVec3::ZERO, 1.0, mi);
    b.set_background(background);
    let scene = b.finish()?;
    let cam = camera(&scene, DVec3::new(0.3, 0.2, 3.2), DVec3::ZERO, 42.0)?;
    Ok((scene, cam))
}

/// Camera rays through the pixel centres of a `size`² image.
fn pixel_rays(cam: &Camera, size: u32) -> Vec<Ray> {
    (0..size * size)
        .map(|i| {
            let pos = Vec2::new((i % size) as f32 + 0.5, (i / size) as f32 + 0.5);
            render::camera_ray(cam, size, size, pos)
        })
        .collect()
}

/// Whether the textbook, which takes the shading normal at `hit` at face value, sends the ray
/// along `d` to the wrong side of the facet: the mirror reflection below it, or for glass the
/// reflection below or the refraction above it. snell folds such directions back
/// (`bsdf::keep_side`); a one-sided textbook mirror shows black exactly where this holds.
fn raw_direction_crosses_the_facet(hit: &Hit, d: Vec3, b: &Bsdf) -> bool {
    let s = if hit.front { 1.0 } else { -1.0 };
    let (ns, ng) = (hit.ns * s, hit.ng * s);
    let r = reflect(d, ns);
    match *b {
        Bsdf::Mirror { .. } => r.dot(ng) <= 0.0,
        Bsdf::Dielectric { ior, .. } => {
            let eta = if hit.front { 1.0 / ior } else { ior };
            let t = (fresnel_dielectric((-d).dot(ns).max(0.0), eta) < 1.0)
                .then(|| refract(d, ns, eta))
                .flatten();
            r.dot(ng) <= 0.0 || t.is_some_and(|t| t.dot(ng) >= 0.0)
        }
        // Lobes that are sampled, not followed: the BSDF keeps them on their side.
        Bsdf::Diffuse { .. }
        | Bsdf::Conductor(..)
        | Bsdf::RoughDielectric(..)
        | Bsdf::Layered(..) => false,
    }
}

/// Fraction of the covered pixels of `film` (alpha 1) that satisfy `pred` (given the index).
fn covered_fraction(film: &Film, pred: impl Fn(usize) -> bool) -> f64 {
    let covered: Vec<usize> = (0..film.beauty.len())
        .filter(|&i| film.beauty[i][3] == 1.0)
        .collect();
    covered.iter().filter(|&&i| pred(i)).count() as f64 / covered.len().max(1) as f64
}

fn case3_shading_normals(out: &Path, sum: &mut String) -> Result<()> {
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
    // A one-sided mirror (Mitsuba's default without `twosided`): a ray that reaches its
    // inside finds black, as a raw shading-normal reflection through the facet does.
    let mut series = vec![];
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
        let (mut black_pts, mut wrong_pts) = (vec![], vec![]);
        for (k, &(s, r)) in TESS.iter().enumerate() {
            let (scene, cam) = lone_sphere(m.clone(), SphereModel::Mesh(s, r), Vec3::ONE)?;
            let accel = Accel::build(&scene);
            let hits: Vec<Option<(Hit, Vec3)>> = pixel_rays(&cam, size)
                .par_iter()
                .map(|ray| accel.intersect(ray).map(|h| (h, ray.d)))
                .collect();
            let first = hits.iter().flatten();
            let wrong = first
                .clone()
                .filter(|(h, d)| raw_direction_crosses_the_facet(h, *d, &m.bsdf))
                .count() as f64
                / first.count().max(1) as f64;
            let (film, _, bad) = render_with(
                &setup(scene, cam, size, 1, IntegratorKind::Whitted, 16, 1),
                &RenderOptions::default(),
            )?;
            let black = covered_fraction(&film, |i| lum(&film, i) < 0.5);
            for (variant, v) in [("snell (fold)", black), ("raw shading normal", wrong)] {
                rows.push(vec![
                    if variant.starts_with("snell") {
                        "black"
                    } else {
                        "wrong_side_first_hit"
                    }
                    .into(),
                    mname.into(),
                    cats[k].clone(),
                    variant.into(),
                    f(v),
                ]);
            }
            let _ = writeln!(sum, "{mname:6} {:6}: snell {:6.2}% of sphere pixels black (< 0.5 in a white environment), non-finite {bad}; raw shading-normal direction on the wrong side of the facet at {:6.2}% of first hits", cats[k], black * 100.0, wrong * 100.0);
            black_pts.push((k as f64, black));
            wrong_pts.push((k as f64, wrong));
        }
        series.push(line(format!("{mname}, snell (folded): black"), black_pts));
        let what = if mname == "mirror" {
            "mirror, textbook (raw normal): black"
        } else {
            "glass, textbook: ray crosses the facet"
        };
        series.push(line(what, wrong_pts));
    }
    save(
        out,
        "case3_black_pixels.png",
        Chart {
            title: "3a. Coarse smooth spheres in a white environment (Whitted, depth 16)".into(),
            x_label: "UV sphere segments × rings (smooth vertex normals)".into(),
            y_label: "fraction of the sphere's pixels".into(),
            series,
            ..Default::default()
        },
        Layout {
            x_categories: cats.clone(),
            y_range: Some((1e-4, 1.0)),
            y_zero_floor: true,
            dashed: vec![1, 3],
            ..Default::default()
        },
    )?;

    // ---- (b) the shadow terminator on a diffuse sphere under a point light ----
    let (light, intensity, rho) = (Vec3::new(-6.0, 0.5, 0.0), 40.0f32, 0.8f32);
    let diffuse_sphere = |model| -> Result<Film> {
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
        let scene = b.finish()?;
        let cam = camera(&scene, DVec3::new(0.0, 0.0, 3.5), DVec3::ZERO, 40.0)?;
        let s = setup(scene, cam, size, 1, IntegratorKind::Whitted, 4, 1);
        Ok(render_with(&s, &RenderOptions::default())?.0)
    };
    let analytic = diffuse_sphere(SphereModel::Analytic)?;
    let mut pts = vec![];
    for (k, &(s, r)) in TESS.iter().enumerate() {
        let mesh = diffuse_sphere(SphereModel::Mesh(s, r))?;
        let both = |i: usize| analytic.beauty[i][3] == 1.0 && mesh.beauty[i][3] == 1.0;
        let lit = |i: usize| both(i) && lum(&analytic, i) > 0.0;
        let frac = covered_fraction(&mesh, |i| lit(i) && lum(&mesh, i) == 0.0)
            / covered_fraction(&mesh, lit).max(1e-12);
        let (mut err, mut tot) = (0.0, 0.0);
        for i in (0..mesh.beauty.len()).filter(|&i| both(i)) {
            tot += lum(&analytic, i);
            err += (lum(&analytic, i) - lum(&mesh, i)).abs();
        }
        pts.push((k as f64, frac));
        for (chart, v) in [
            ("terminator_black", frac),
            ("terminator_rel_error", err / tot),
        ] {
            rows.push(vec![
                chart.into(),
                "diffuse".into(),
                cats[k].clone(),
                "snell".into(),
                f(v),
            ]);
        }
        let _ = writeln!(sum, "terminator {:6} snell: {:6.2}% of lit pixels black, mean abs error {:.2}% of the analytic mean", cats[k], frac * 100.0, err / tot * 100.0);
    }
    save(
        out,
        "case3_terminator.png",
        Chart {
            title: "3b. Shadow terminator on a coarse smooth diffuse sphere".into(),
            x_label: "UV sphere segments × rings".into(),
            y_label: "analytic-lit pixels black on the mesh".into(),
            series: vec![line("snell", pts)],
            ..Default::default()
        },
        Layout {
            x_categories: cats,
            y_range: Some((1e-3, 1.0)),
            y_zero_floor: true,
            ..Default::default()
        },
    )?;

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
            tangents: Vec::new(),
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
    let scene = b.finish()?;
    let cam = camera(&scene, DVec3::new(0.0, 3.0, 0.0), DVec3::ZERO, 30.0)?;
    let accel = Accel::build(&scene);
    let lp = lpos - scene.world_offset.as_vec3();
    // The textbook shading cosine lights every hit whose shading normal faces the light (the
    // plane is the only geometry, so nothing shadows it).
    let hits: Vec<Hit> = pixel_rays(&cam, 64)
        .iter()
        .filter_map(|r| accel.intersect(r))
        .collect();
    let textbook_lit =
        hits.iter().filter(|h| h.ns.dot(lp - h.p) > 0.0).count() as f64 / hits.len().max(1) as f64;
    let (film, _, _) = render_with(
        &setup(scene, cam, 64, 1, IntegratorKind::Whitted, 4, 1),
        &RenderOptions::default(),
    )?;
    let snell_lit = covered_fraction(&film, |i| lum(&film, i) > 0.0);
    for (variant, frac) in [("snell", snell_lit), ("textbook", textbook_lit)] {
        rows.push(vec![
            "leak".into(),
            "diffuse".into(),
            "bent quad".into(),
            variant.into(),
            f(frac),
        ]);
        let _ = writeln!(sum, "leak through a bent-normal quad, light behind it, {variant:8}: {:.1}% of its pixels lit", frac * 100.0);
    }
    write_csv(&out.join("case3_shading_normals.csv"), &rows)
}

// =============================================================================================
// Case 4: grazing angles, total internal reflection, ior = 1
// =============================================================================================

fn glass_scene(shape: &str, ior: f32, model: SphereModel, xf: DMat4) -> Result<Scene> {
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
    b.finish()
}

fn case4_grazing(out: &Path, sum: &mut String) -> Result<()> {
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
    let slab = glass_scene("slab", 1.5, SphereModel::Analytic, DMat4::IDENTITY)?;
    let rod = glass_scene("rod", 1.5, SphereModel::Analytic, DMat4::IDENTITY)?;
    let ball = glass_scene("sphere", 1.5, SphereModel::Analytic, DMat4::IDENTITY)?;
    let mut scenes: Vec<(String, Scene, Camera)> = vec![];
    for e in [30.0f64, 10.0, 3.0, 1.0, 0.1, 0.0] {
        let r = e.to_radians();
        let cam = camera(
            &slab,
            DVec3::new(0.0, 6.0 * r.sin(), 6.0 * r.cos()),
            DVec3::ZERO,
            30.0,
        )?;
        scenes.push((format!("slab {e}°"), slab.clone(), cam));
    }
    let cam = camera(
        &rod,
        DVec3::new(0.02, 0.01, 0.6),
        DVec3::new(0.0, 0.0, -6.0),
        25.0,
    )?;
    scenes.push(("light guide".into(), rod, cam));
    let cam = camera(
        &ball,
        DVec3::new(0.0, 0.0, 4.0),
        DVec3::new(1.0, 0.0, 0.0),
        4.0,
    )?;
    scenes.push(("sphere rim".into(), ball, cam));
    let cats: Vec<String> = scenes.iter().map(|s| s.0.clone()).collect();
    // (name, integrator, max depth, spp, options)
    let variants = [
        (
            "snell Whitted, depth 8 (default)",
            IntegratorKind::Whitted,
            8,
            4,
            RenderOptions::default(),
        ),
        (
            "snell Whitted, depth 64",
            IntegratorKind::Whitted,
            64,
            4,
            RenderOptions::default(),
        ),
        (
            "snell path, depth 256",
            IntegratorKind::Path,
            256,
            64,
            RenderOptions::default(),
        ),
        (
            "textbook: fixed eps = 1e-4, Moller-Trumbore (Whitted, depth 64)",
            IntegratorKind::Whitted,
            64,
            4,
            textbook(1e-4),
        ),
    ];
    let mut series = vec![];
    for (v, kind, depth, spp, opts) in variants {
        let mut pts = vec![];
        for (k, (name, scene, cam)) in scenes.iter().enumerate() {
            let s = setup(scene.clone(), cam.clone(), size, spp, kind, depth, 1);
            let (film, _, bad) = render_with(&s, &opts)?;
            let vals: Vec<f64> = (0..film.beauty.len()).map(|i| lum(&film, i)).collect();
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
        series.push((v.to_string(), pts));
    }
    save(
        out,
        "case4_grazing.png",
        Chart {
            title: "4. Glass at grazing angles and in total internal reflection".into(),
            x_label: "scene (white environment; the glass must show it unchanged)".into(),
            y_label: "|1 - mean pixel value|".into(),
            series: dots(series, false),
            ..Default::default()
        },
        Layout {
            x_categories: cats,
            y_range: Some((1e-7, 1.0)),
            y_zero_floor: true,
            ..Default::default()
        },
    )?;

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
        let scene = b.finish()?;
        let cam = camera(
            &scene,
            DVec3::new(0.1, 0.05, 2.5),
            DVec3::new(0.0, 0.0, -3.0),
            60.0,
        )?;
        Ok::<_, Error>(
            render_with(
                &setup(scene, cam, 96, 4, IntegratorKind::Whitted, 8, 1),
                &RenderOptions::default(),
            )?
            .0,
        )
    };
    let without = board(None)?;
    for (label, model) in [
        ("analytic sphere + box", SphereModel::Analytic),
        ("16×8 smooth mesh sphere + box", SphereModel::Mesh(16, 8)),
        ("64×32 smooth mesh sphere + box", SphereModel::Mesh(64, 32)),
    ] {
        let with = board(Some(model))?;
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
    write_csv(&out.join("case4_grazing.csv"), &rows)
}

// =============================================================================================
// Case 5: furnace tests
// =============================================================================================

fn case5_furnace(out: &Path, sum: &mut String) -> Result<()> {
    let depths = [1u32, 2, 3, 4, 6, 8, 12, 16, 24, 32, 64, 128, 1024];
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
        let (s, c) = lone_sphere(m, model, Vec3::ONE)?;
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
        let scene = b.finish()?;
        let cam = camera(
            &scene,
            DVec3::new(0.2, -0.1, 0.5),
            DVec3::new(-0.3, 0.2, -1.0),
            90.0,
        )?;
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
            )?;
            let idx: Vec<usize> = (0..film.beauty.len())
                .filter(|&i| whole || film.beauty[i][3] == 1.0)
                .collect();
            let vals: Vec<f64> = idx.iter().map(|&i| lum(&film, i)).collect();
            let mean = vals.iter().sum::<f64>() / vals.len() as f64;
            let var =
                vals.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (vals.len() as f64 - 1.0);
            let se = (var / vals.len() as f64).sqrt() / expect;
            let rel = (mean - expect).abs() / expect;
            pts.push((d as f64, rel));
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
        series.push(line(name, pts));
    }
    write_csv(&out.join("case5_furnace.csv"), &rows)?;
    save(
        out,
        "case5_furnace.png",
        Chart {
            title: "5. Furnace tests (path tracer, uniform environment = 1)".into(),
            x_label: "max depth (path segments)".into(),
            y_label: "relative error of the mean".into(),
            series,
            ..Default::default()
        },
        Layout {
            y_range: Some((1e-5, 2.0)),
            y_zero_floor: true,
            ..Default::default()
        },
    )
}

// =============================================================================================
// Case 6: degenerate and extreme input
// =============================================================================================

fn case6_degenerate(out: &Path, sum: &mut String) -> Result<()> {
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
    write_csv(&out.join("case6_sphere_quadratic.csv"), &rows)?;
    save(
        out,
        "case6_sphere_quadratic.png",
        Chart {
            title: "6. Rays aimed inside a small, far sphere".into(),
            x_label: "distance / radius".into(),
            y_label: "rays missing or off by > 1% r + 4 ulp".into(),
            series: vec![
                line("textbook: naive b²-4ac quadratic", naive_pts),
                line("stable quadratic (snell)", stable_pts),
            ],
            ..Default::default()
        },
        Layout {
            x_range: Some((10.0, 1e6)),
            y_range: Some((1e-4, 1.0)),
            y_zero_floor: true,
            ..Default::default()
        },
    )?;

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
        let s = b.finish()?;
        let c = camera(
            &s,
            DVec3::new(0.3, 0.5, 3e-6),
            DVec3::new(0.3, 0.5, 0.0),
            60.0,
        )?;
        scenes.push(("mirror sphere r = 1e-6 filling the view", s, c));
    }
    {
        let mut b = builder();
        let white = base(&mut b);
        let g = b.add_material(glass(1.5));
        b.add_sphere("planet", DVec3::new(0.0, -1e6, 0.0), 1e6, white);
        b.add_sphere("ball", DVec3::new(0.0, 0.5, 0.0), 0.5, g);
        let s = b.finish()?;
        let c = camera(
            &s,
            DVec3::new(0.0, 1.0, 3.0),
            DVec3::new(0.0, 0.3, 0.0),
            40.0,
        )?;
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
        let s = b.finish()?;
        let c1 = camera(
            &s,
            DVec3::new(-0.5, 0.7, 0.1),
            DVec3::new(0.0, 0.5, -2.0),
            70.0,
        )?;
        let c2 = camera(
            &s,
            DVec3::new(0.8, 0.6, -0.2),
            DVec3::new(0.8, 0.6, 1.0),
            70.0,
        )?;
        scenes.push(("camera inside a glass sphere", s.clone(), c1));
        scenes.push(("camera and light inside a mirror sphere", s, c2));
    }
    for (name, scene, cam) in scenes {
        for (kind, depth) in [(IntegratorKind::Whitted, 16), (IntegratorKind::Path, 1024)] {
            let (_, secs, bad) = render_with(
                &setup(scene.clone(), cam.clone(), 64, 16, kind, depth, 1),
                &RenderOptions::default(),
            )?;
            rows.push(vec![
                name.into(),
                format!("{kind:?}"),
                f(secs),
                bad.to_string(),
            ]);
            let _ = writeln!(sum, "{name:42} {kind:?} (depth {depth}): {secs:.2} s for 64² × 16 spp, non-finite {bad}");
        }
    }
    write_csv(&out.join("case6_degenerate_scenes.csv"), &rows)
}

// =============================================================================================
// Case 7: tessellated versus analytic sphere
// =============================================================================================

fn case7_tessellation(out: &Path, sum: &mut String) -> Result<()> {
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
    let median_time = |s: &Setup| -> Result<f64> {
        let mut t = vec![];
        for _ in 0..3 {
            t.push(render_with(s, &RenderOptions::default())?.1);
        }
        t.sort_by(|a, b| a.total_cmp(b));
        Ok(t[1])
    };
    let (ascene, acam) = room(DMat4::IDENTITY, 1.0, SphereModel::Analytic)?;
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
    let (analytic, _, _) = render_with(&asetup, &RenderOptions::default())?;
    let atime = median_time(&asetup)?;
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
        let (scene, cam) = room(DMat4::IDENTITY, 1.0, SphereModel::Mesh(s, r))?;
        let tris = (scene.triangle_count() - 10) / 2;
        let mem = Accel::build(&scene).memory_bytes();
        let st = setup(scene, cam, size, spp, IntegratorKind::Whitted, 8, 1);
        let (film, _, _) = render_with(&st, &RenderOptions::default())?;
        let secs = median_time(&st)?;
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
    write_csv(&out.join("case7_tessellation.csv"), &rows)?;
    save(
        out,
        "case7_tessellation.png",
        Chart {
            title: "7. Tessellated spheres against analytic spheres (default room)".into(),
            x_label: "triangles per sphere".into(),
            y_label: "error, and cost relative to analytic".into(),
            series: vec![
                line("8x8 block error vs analytic render", err_pts),
                line("render time / analytic render time", time_pts),
                line("BVH + primitive memory / analytic", mem_pts),
            ],
            hlines: vec![
                HLine {
                    y: 1.0,
                    name: "analytic cost = 1".into(),
                },
                HLine {
                    y: 0.01,
                    name: "1% error".into(),
                },
            ],
            ..Default::default()
        },
        Layout {
            x_range: Some((10.0, 1e6)),
            y_range: Some((1e-6, 1e5)),
            dashed: vec![1, 2],
            ..Default::default()
        },
    )
}

// =============================================================================================
// Case 8: normal maps at grazing view angles
// =============================================================================================

fn case8_normal_maps(out: &Path, sum: &mut String) -> Result<()> {
    let scene = normal_mapped::normal_mapped_plane();
    let mut rows = vec![vec![
        "elevation_deg".to_string(),
        "invalid_naive".into(),
        "invalid_snell".into(),
    ]];
    let (mut naive_pts, mut snell_pts) = (vec![], vec![]);
    for elev in [1.0f32, 2.0, 3.0, 5.0, 10.0, 20.0, 30.0, 45.0, 60.0] {
        let (naive, corrected) = normal_mapped::invalid_normal_fractions(&scene, elev, 4000);
        naive_pts.push((elev as f64, naive));
        snell_pts.push((elev as f64, corrected));
        rows.push(vec![f(elev as f64), f(naive), f(corrected)]);
        let _ = writeln!(
            sum,
            "elevation {elev:>4}°: invalid shading normals: as is {:5.1} %, snell {:.1} %",
            100.0 * naive,
            100.0 * corrected
        );
    }
    write_csv(&out.join("case8_normal_maps.csv"), &rows)?;
    save(
        out,
        "case8_normal_maps.png",
        Chart {
            title: "8. Strong normal map seen at grazing angles (4000 view rays each)".into(),
            x_label: "view elevation above the plane (degrees)".into(),
            y_label: "fraction of hits with an invalid shading normal".into(),
            series: vec![
                line("bent normal as is (black or leaking)", naive_pts),
                line("snell: bsdf::valid_normal (Cycles' rule)", snell_pts),
            ],
            ..Default::default()
        },
        Layout {
            x_range: Some((0.8, 80.0)),
            y_range: Some((1e-4, 1.0)),
            y_zero_floor: true,
            ..Default::default()
        },
    )
}
