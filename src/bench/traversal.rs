//! The traversal micro-benchmark: closest-hit and shadow rays per second on the heavy mesh,
//! through snell's [`Accel`] and through raw obvhs (its `Triangle::intersect`, Möller–Trumbore)
//! on the same rays and a BVH built from the same boxes with the same preset; and BVH build
//! time against traversal speed for every obvhs preset ([`bench_traversal`]).

use std::time::{Duration, Instant};

use glam::{Vec2, Vec3A};
use obvhs::cwbvh::CwBvh;
use obvhs::ray::RayHit;
use obvhs::triangle::Triangle;
use obvhs::BvhBuildParams;
use rayon::prelude::*;

use super::stats::median;
use super::Config;
use crate::accel::{Accel, Ray, RayOffset};
use crate::render::camera_ray;
use crate::sampling::{cosine_hemisphere, Sampler};
use crate::scene::{Light, Scene};
use crate::{simd, Result};

/// The traversal benchmark's figures on the heavy mesh (medians over `runs`; rays per second).
#[derive(Clone, Debug)]
pub struct TraversalResult {
    pub triangles: usize,
    pub threads: usize,
    pub primary: usize,
    pub bounce: usize,
    pub shadow: usize,
    pub snell_closest: f64,
    pub raw_closest: f64,
    pub snell_shadow: f64,
    pub raw_shadow: f64,
    pub snell_closest_hits: usize,
    pub raw_closest_hits: usize,
    pub snell_shadow_hits: usize,
    pub raw_shadow_hits: usize,
    pub snell_build: f64,
    pub raw_build: f64,
    pub snell_bytes: usize,
    pub raw_bytes: usize,
}

/// One obvhs preset: build seconds and closest-hit rays per second, snell and raw obvhs.
#[derive(Clone, Debug)]
pub struct PresetResult {
    pub name: &'static str,
    pub snell_build: f64,
    pub snell_closest: f64,
    pub raw_build: f64,
    pub raw_closest: f64,
}

/// The named obvhs presets the bench compares.
pub fn presets() -> Vec<(&'static str, BvhBuildParams)> {
    vec![
        ("fastest", BvhBuildParams::fastest_build()),
        ("very_fast", BvhBuildParams::very_fast_build()),
        ("fast", BvhBuildParams::fast_build()),
        ("medium", BvhBuildParams::medium_build()),
        ("slow", BvhBuildParams::slow_build()),
    ]
}

/// Rays for the benchmark, made once from the scene.
pub struct RaySets {
    /// Camera rays through random film positions of a square image.
    pub primary: Vec<Ray>,
    /// Cosine-distributed rays leaving the primary hits (incoherent).
    pub bounce: Vec<Ray>,
    /// Rays from the primary hits towards the point light, bounded by its distance.
    pub shadow: Vec<Ray>,
}

impl RaySets {
    /// Primary + bounce rays (the closest-hit workload).
    pub fn closest(&self) -> Vec<Ray> {
        self.primary.iter().chain(&self.bounce).copied().collect()
    }
}

/// Makes `n` camera rays and, from their hits, the bounce and shadow rays.
pub fn make_rays(accel: &Accel, scene: &Scene, n: usize) -> RaySets {
    let cam = scene
        .cameras
        .first()
        .cloned()
        .or_else(|| scene.auto_camera())
        .expect("camera");
    let light = scene.lights.iter().find_map(|l| match l {
        Light::Point { position, .. } => Some(*position),
        _ => None,
    });
    let res = 1024u32;
    let mut primary = Vec::with_capacity(n);
    let mut bounce = Vec::with_capacity(n);
    let mut shadow = Vec::with_capacity(n);
    for i in 0..n {
        let mut s = Sampler::new(i as u64, 0, 0xbe9c);
        let pos = Vec2::new(s.next_f32(), s.next_f32()) * res as f32;
        let ray = camera_ray(&cam, res, res, pos);
        primary.push(ray);
        if let Some(h) = accel.intersect(&ray) {
            let n_side = if h.front { h.ns } else { -h.ns };
            let w = cosine_hemisphere(n_side, s.next_2d());
            bounce.push(h.spawn(w, RayOffset::ErrorBounds));
            if let Some(lp) = light {
                if let Some((r, _)) = h.spawn_to(lp, RayOffset::ErrorBounds) {
                    shadow.push(r);
                }
            }
        }
    }
    let _ = crate::accel::take_ray_count();
    RaySets {
        primary,
        bounce,
        shadow,
    }
}

/// Raw obvhs: a CWBVH over `obvhs::triangle::Triangle`s, triangles stored in BVH leaf order.
pub struct RawBvh {
    pub bvh: CwBvh,
    pub tris: Vec<Triangle>,
    pub build_seconds: f64,
}

/// The scene's triangles as obvhs triangles (mesh order, as [`Accel`] gathers them).
pub fn obvhs_triangles(scene: &Scene) -> Vec<Triangle> {
    let mut out = Vec::with_capacity(scene.triangle_count());
    for m in &scene.meshes {
        for t in &m.indices {
            let [a, b, c] = t.map(|i| Vec3A::from(m.positions[i as usize]));
            out.push(Triangle {
                v0: a,
                v1: b,
                v2: c,
            });
        }
    }
    out
}

impl RawBvh {
    /// Builds from the triangles' boxes with the builder [`Accel`] uses
    /// (`accel::build::build_cwbvh`), so the tree has the same shape; with `from_tris`, through obvhs' own `build_cwbvh_from_tris` instead
    /// (which honours the preset's `pre_split`).
    pub fn build(tris: &[Triangle], params: BvhBuildParams, from_tris: bool) -> RawBvh {
        let start = Instant::now();
        let mut core = Duration::default();
        let bvh = if from_tris {
            obvhs::cwbvh::builder::build_cwbvh_from_tris(tris, params, &mut core)
        } else {
            crate::accel::build::build_cwbvh(tris, params)
        };
        let tris = bvh
            .primitive_indices
            .iter()
            .map(|&i| tris[i as usize])
            .collect();
        RawBvh {
            bvh,
            tris,
            build_seconds: start.elapsed().as_secs_f64(),
        }
    }

    /// Bytes of nodes, index array and triangles.
    pub fn memory_bytes(&self) -> usize {
        self.bvh.nodes.len() * std::mem::size_of::<obvhs::cwbvh::node::CwBvhNode>()
            + self.bvh.primitive_indices.len() * 4
            + self.tris.len() * std::mem::size_of::<Triangle>()
    }

    #[inline]
    fn closest(&self, r: &Ray) -> bool {
        let ray = obvhs::ray::Ray::new(r.o.into(), r.d.into(), 0.0, r.tmax);
        let mut hit = RayHit::none();
        self.bvh
            .ray_traverse(ray, &mut hit, |ray, slot| self.tris[slot].intersect(ray))
    }

    #[inline]
    fn occluded(&self, r: &Ray) -> bool {
        let ray = obvhs::ray::Ray::new(r.o.into(), r.d.into(), 0.0, r.tmax);
        !self
            .bvh
            .ray_traverse_miss(ray, |ray, slot| self.tris[slot].intersect(ray))
    }
}

/// One timed pass: rays per second and how many rays hit / were blocked.
#[derive(Clone, Copy, Debug)]
pub struct Pass {
    pub rays_per_second: f64,
    pub hits: usize,
}

const CHUNK: usize = 2048;

fn timed(pool: &rayon::ThreadPool, rays: &[Ray], f: &(dyn Fn(&Ray) -> bool + Sync)) -> Pass {
    timed_chunks(pool, rays, &|c| c.iter().filter(|r| f(r)).count())
}

/// As [`timed`], with `count` giving the hits of a chunk of rays.
fn timed_chunks(
    pool: &rayon::ThreadPool,
    rays: &[Ray],
    count: &(dyn Fn(&[Ray]) -> usize + Sync),
) -> Pass {
    let t = Instant::now();
    let hits: usize = pool.install(|| rays.par_chunks(CHUNK).map(count).sum());
    let s = t.elapsed().as_secs_f64();
    Pass {
        rays_per_second: rays.len() as f64 / s.max(1e-12),
        hits,
    }
}

/// How many of `rays` hit something (`closest`: closest-hit queries with the full hit record)
/// or are blocked (shadow queries), as a [`simd::Kernel`]: like a render tile, snell's queries
/// run in the widest copy the CPU supports (`docs/design/cpu-dispatch.md`), so these figures
/// are the renderer's.
struct Count<'a> {
    accel: &'a Accel<'a>,
    rays: &'a [Ray],
    closest: bool,
}

impl simd::Kernel for Count<'_> {
    type Output = usize;

    // A loop rather than iterator closures, and always inlined, so that the queries become
    // part of each copy of `simd::dispatch`.
    #[inline(always)]
    fn run<I: simd::Isa>(self) -> usize {
        let mut n = 0;
        for r in self.rays {
            n += if self.closest {
                self.accel.intersect_in::<I>(r).is_some()
            } else {
                self.accel.occluded_in::<I>(r)
            } as usize;
        }
        n
    }
}

/// [`Count`] in the copy `simd::dispatch` picks.
fn count_dispatch(accel: &Accel, rays: &[Ray], closest: bool) -> usize {
    simd::dispatch(Count {
        accel,
        rays,
        closest,
    })
}

/// Closest hit through snell's Accel (full hit record, as the integrators get it).
pub fn snell_closest(pool: &rayon::ThreadPool, a: &Accel, rays: &[Ray]) -> Pass {
    let p = timed_chunks(pool, rays, &|c| count_dispatch(a, c, true));
    pool.broadcast(|_| crate::accel::take_ray_count());
    p
}

/// Occlusion through snell's Accel.
pub fn snell_shadow(pool: &rayon::ThreadPool, a: &Accel, rays: &[Ray]) -> Pass {
    let p = timed_chunks(pool, rays, &|c| count_dispatch(a, c, false));
    pool.broadcast(|_| crate::accel::take_ray_count());
    p
}

/// Closest hit through raw obvhs.
pub fn raw_closest(pool: &rayon::ThreadPool, b: &RawBvh, rays: &[Ray]) -> Pass {
    timed(pool, rays, &|r| b.closest(r))
}

/// Occlusion through raw obvhs.
pub fn raw_shadow(pool: &rayon::ThreadPool, b: &RawBvh, rays: &[Ray]) -> Pass {
    timed(pool, rays, &|r| b.occluded(r))
}

/// Times closest-hit and shadow rays on `heavy` through snell and raw obvhs with the default
/// preset, then build time and closest-hit speed for every preset.
pub(crate) fn bench_traversal(
    heavy: &Scene,
    cfg: &Config,
    pool: &rayon::ThreadPool,
) -> Result<(TraversalResult, Vec<PresetResult>)> {
    eprintln!(
        "traversal: {} triangles, {} camera rays",
        heavy.triangle_count(),
        cfg.traversal_rays
    );
    // The preset Accel::build uses, so that these figures are the renderer's.
    let preset = crate::accel::default_build_params();
    let accel = Accel::build_with(heavy, preset);
    let rays = make_rays(&accel, heavy, cfg.traversal_rays);
    let closest = rays.closest();
    let tris = obvhs_triangles(heavy);
    let raw = RawBvh::build(&tris, preset, false);

    let mut sc = Vec::new();
    let mut rc = Vec::new();
    let mut ss = Vec::new();
    let mut rs = Vec::new();
    let mut hits = (0, 0, 0, 0);
    for _ in 0..cfg.runs {
        let a = snell_closest(pool, &accel, &closest);
        let b = raw_closest(pool, &raw, &closest);
        let c = snell_shadow(pool, &accel, &rays.shadow);
        let d = raw_shadow(pool, &raw, &rays.shadow);
        sc.push(a.rays_per_second);
        rc.push(b.rays_per_second);
        ss.push(c.rays_per_second);
        rs.push(d.rays_per_second);
        hits = (a.hits, b.hits, c.hits, d.hits);
    }
    let mut sb = Vec::new();
    let mut rb = Vec::new();
    for _ in 0..cfg.runs {
        sb.push(Accel::build_with(heavy, preset).build_time.as_secs_f64());
        rb.push(RawBvh::build(&tris, preset, false).build_seconds);
    }
    let tr = TraversalResult {
        triangles: heavy.triangle_count(),
        threads: pool.current_num_threads(),
        primary: rays.primary.len(),
        bounce: rays.bounce.len(),
        shadow: rays.shadow.len(),
        snell_closest: median(&sc),
        raw_closest: median(&rc),
        snell_shadow: median(&ss),
        raw_shadow: median(&rs),
        snell_closest_hits: hits.0,
        raw_closest_hits: hits.1,
        snell_shadow_hits: hits.2,
        raw_shadow_hits: hits.3,
        snell_build: median(&sb),
        raw_build: median(&rb),
        snell_bytes: accel.memory_bytes(),
        raw_bytes: raw.memory_bytes(),
    };
    eprintln!(
        "  closest hit: snell {:.2} M rays/s, raw obvhs {:.2} M rays/s (×{:.2}); shadow: snell {:.2}, raw {:.2} (×{:.2})",
        tr.snell_closest / 1e6,
        tr.raw_closest / 1e6,
        tr.raw_closest / tr.snell_closest,
        tr.snell_shadow / 1e6,
        tr.raw_shadow / 1e6,
        tr.raw_shadow / tr.snell_shadow
    );
    drop(raw);
    drop(accel);

    let mut presets_out = Vec::new();
    let preset_runs = if cfg.quick { 1 } else { cfg.runs };
    for (name, p) in presets() {
        let mut sbt = Vec::new();
        let mut sct = Vec::new();
        let mut rbt = Vec::new();
        let mut rct = Vec::new();
        for _ in 0..preset_runs {
            let a = Accel::build_with(heavy, p);
            sbt.push(a.build_time.as_secs_f64());
            sct.push(snell_closest(pool, &a, &closest).rays_per_second);
            drop(a);
            let r = RawBvh::build(&tris, p, true);
            rbt.push(r.build_seconds);
            rct.push(raw_closest(pool, &r, &closest).rays_per_second);
        }
        let pr = PresetResult {
            name,
            snell_build: median(&sbt),
            snell_closest: median(&sct),
            raw_build: median(&rbt),
            raw_closest: median(&rct),
        };
        eprintln!(
            "  preset {name:<10} snell build {:.3} s, {:.2} M rays/s; raw obvhs build {:.3} s, {:.2} M rays/s",
            pr.snell_build,
            pr.snell_closest / 1e6,
            pr.raw_build,
            pr.raw_closest / 1e6
        );
        presets_out.push(pr);
    }
    Ok((tr, presets_out))
}
