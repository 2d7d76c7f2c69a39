//! The traversal micro-benchmark: closest-hit and shadow rays per second on the heavy mesh,
//! through snell's [`Accel`] and through raw obvhs (its `Triangle::intersect`, Möller–Trumbore)
//! on the same rays and a BVH built from the same boxes with the same preset; and BVH build
//! time against traversal speed for every obvhs preset.

use std::time::{Duration, Instant};

use glam::{Vec2, Vec3A};
use obvhs::cwbvh::CwBvh;
use obvhs::ray::RayHit;
use obvhs::triangle::Triangle;
use obvhs::BvhBuildParams;
use rayon::prelude::*;

use crate::accel::{Accel, Ray, RayOffset};
use crate::render::camera_ray;
use crate::sampling::{cosine_hemisphere, Sampler};
use crate::scene::{Light, Scene};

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
/// or are blocked (shadow queries). Loops rather than iterator closures, and always inlined,
/// so that the queries become part of each copy below: like the render loop
/// (`render::accumulate_dispatch`), snell's queries run in the widest copy the CPU supports.
#[inline(always)]
fn count(a: &Accel, rays: &[Ray], closest: bool) -> usize {
    let mut n = 0;
    for r in rays {
        n += if closest {
            a.intersect(r).is_some()
        } else {
            a.occluded(r)
        } as usize;
    }
    n
}

/// [`count`] in the copy the render loop would use.
fn count_dispatch(a: &Accel, rays: &[Ray], closest: bool) -> usize {
    struct Count<'a>(&'a Accel<'a>, &'a [Ray], bool);
    impl crate::simd::Kernel for Count<'_> {
        type Output = usize;
        #[inline(always)]
        fn run(self) -> usize {
            count(self.0, self.1, self.2)
        }
    }
    crate::simd::dispatch(Count(a, rays, closest))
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
