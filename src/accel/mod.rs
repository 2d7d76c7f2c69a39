//! Ray queries against the scene: one obvhs CWBVH over the boxes of every triangle and sphere,
//! with snell's own intersection tests in the traversal callback.
//!
//! The BVH knows no materials: a hit reports geometry (point, error bound, normals, uv) and the
//! material index; the integrator decides what it means. Primitive data is stored in BVH leaf
//! order, so the callback reads slot `i` directly instead of going through
//! `primitive_indices` (obvhs passes slots, not original ids).
//!
//! CWBVH rather than BVH2: on the emissive room (64², 16 spp, path, depth 8) the whole render
//! took 831 M instructions with CWBVH and 1151 M with BVH2 (callgrind, same image), and
//! obvhs's BVH2 nodes cost more memory per triangle.
//!
//! obvhs's traversal is not conservative as it comes, and three things are done about it here
//! (each found by `tests/stability.rs`): the ray's reciprocal direction is exact and has no −0
//! component (`bvh_ray`), distances are scaled so that obvhs's absolute node epsilon is
//! harmless (`t_scale`), and primitive boxes are padded against the rounding of the slab test.
//! Rays spawned at a triangle skip it (`Ray::skip`), which that epsilon used to do by accident.
//!
//! The traversal loops themselves are in `traverse`: obvhs's, inlined into each copy of the
//! render loop, with an AVX2 node test where the CPU has it.
//!
//! Small scenes skip the BVH: `flat` tests every primitive, eight triangles at a time
//! (`docs/design/small-scenes.md`).
//!
//! What a query takes and returns is in `ray`: [`Ray`], [`Hit`] and how a secondary ray leaves
//! a surface ([`offset_origin`]). `stats` counts the rays traced; `cache` reads the size of the
//! last-level cache, which decides whether traversals prefetch.

pub mod build;
mod cache;
mod flat;
mod ray;
pub mod sphere;
mod stats;
mod traverse;
pub mod triangle;

pub use ray::{offset_origin, Hit, PrimRef, Ray, RayOffset};
pub use stats::take_ray_count;

use std::time::{Duration, Instant};

use glam::{Vec2, Vec3, Vec3A};
use obvhs::{aabb::Aabb, cwbvh::CwBvh, BvhBuildParams};
use rayon::prelude::*;

use crate::scene::{Alpha, Scene};
use crate::simd::{Isa, Portable};
use cache::last_level_cache_bytes;
use sphere::is_sphere;
use stats::count_ray;
use triangle::RayShear;

/// The obvhs ray for `ray`, in obvhs distance units (world distance × `t_scale`).
///
/// - The reciprocal direction is exact: obvhs's own constructor clamps components below
///   f32::EPSILON to ±1/EPSILON, which gives rays with tiny direction components (aimed at a
///   vertex at cos(π/2) ≈ 6e-17) wrong slab distances, so they missed the boxes of the
///   triangles they hit. A zero component gets f32::MAX: its products overflow to ±inf where
///   they should, and where one meets 0·inf (NaN), SSE max/min drop the NaN operand, so the slab
///   test only gets more permissive.
/// - −0 components become +0: obvhs picks the ray octant by `d < 0` (false for −0) but the
///   slab distances by the sign of 1/d (negative for −0), so a ray with a −0 component (the
///   shadow ray of a sun straight overhead, `-Vec3::Y`) missed every box it started in.
/// - Only the signs of `direction` are read by the CWBVH traversal, so it stays unscaled;
///   `inv_direction` carries the scale: t_obvhs = (p − o)·t_scale/d = t·t_scale.
#[inline]
fn bvh_ray(ray: &Ray, t_scale: f32) -> obvhs::ray::Ray {
    // x + 0.0 turns −0 into +0 and leaves every other value unchanged.
    let d = ray.d + Vec3::ZERO;
    let inv = |d: f32| {
        let i = t_scale / d;
        if i.is_finite() {
            i
        } else {
            f32::MAX.copysign(d)
        }
    };
    obvhs::ray::Ray {
        origin: ray.o.into(),
        direction: d.into(),
        inv_direction: Vec3A::new(inv(d.x), inv(d.y), inv(d.z)),
        tmin: 0.0,
        tmax: ray.tmax * t_scale,
    }
}

/// Which ray–triangle test to use (the textbook one is kept for the stability charts).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TriangleTest {
    #[default]
    Watertight,
    MollerTrumbore,
}

/// Name of the obvhs build preset [`Accel::build`] uses.
///
/// `fast` rather than obvhs's `medium`: on the 1 M-triangle mesh `snell bench` measured
/// 0.88 s against 1.07 s to build (`docs/design/bvh.md`), with closest-hit
/// speed within the run's noise (1.62 against 1.33–1.55 M rays/s); `fastest` builds faster
/// still but drops reinsertion and leaves one primitive per leaf.
pub const DEFAULT_PRESET: &str = "fast";

/// The obvhs parameters of [`DEFAULT_PRESET`].
pub fn default_build_params() -> BvhBuildParams {
    BvhBuildParams::fast_build()
}

/// The scene's acceleration structure and ray queries.
pub struct Accel<'s> {
    scene: &'s Scene,
    bvh: CwBvh,
    /// Per BVH slot: triangle vertices, or a sphere as `[centre, (radius, NaN, NaN), NaN]`
    /// (see [`is_sphere`]), so that the traversal callback reads one array.
    data: Vec<[Vec3; 3]>,
    /// Per BVH slot: the primitive's id, triangles numbered through the meshes in order and
    /// spheres after them (obvhs's `primitive_indices`, taken over: 4 bytes per slot where a
    /// `PrimRef` would be 8).
    ids: Vec<u32>,
    /// The id of each mesh's first triangle.
    mesh_first: Vec<u32>,
    /// Triangles in the scene (the first sphere's id).
    triangles: u32,
    /// The exhaustive index of a small scene (see `flat`), used instead of the BVH.
    flat: Option<flat::Flat>,
    /// Per BVH slot of a small scene (the `flat` index): the primitive and, for a triangle, its
    /// unit geometric normal, so that its hit record needs no search through `mesh_first` and
    /// no normalisation (a square root and a division on each path's serial chain). Empty for
    /// BVH scenes, where it would cost 20 bytes per triangle.
    slot_prims: Vec<(PrimRef, Vec3)>,
    /// Per slot, whether its primitive is a light's surface (`Alpha::Light`), which shadow
    /// rays pass; empty in scenes without one.
    passable: Vec<bool>,
    /// Per mesh: every triangle's three vertex normals are one normal, that of its plane
    /// (a flat-shaded export). Such hits take the geometric normal and skip the
    /// interpolation and the shading-point lift, which are no-ops there.
    flat_shaded: Vec<bool>,
    /// Which triangle test the callback runs.
    pub triangle_test: TriangleTest,
    /// Whether BVH traversals prefetch the hit children (`traverse::prefetch_hits`): only when
    /// the nodes and primitive data are larger than the last-level cache, where their loads
    /// miss; on smaller trees the prefetches cost about 3.6 % (`docs/design/bvh.md`).
    pub prefetch: bool,
    /// obvhs distance per world distance, a power of two so that conversions are exact.
    /// obvhs's CWBVH node test clamps the entry distance to an absolute 1e-4
    /// (`cwbvh::node::EPSILON`), which culled every box ending closer than 1e-4 world units to
    /// the ray origin and broke scenes a few millimetres across (measured: the room at scale
    /// 1e-4 rendered 63 % off). Mapping the scene diagonal to 2^40 units makes that epsilon
    /// 1e-16 of the scene at any scale, and still leaves f32 room for distances 1e26 times the
    /// scene (larger ones overflow to inf, which the slab test orders correctly).
    t_scale: f32,
    /// Time spent building.
    pub build_time: Duration,
}

/// The primitive with id `id`: triangles are numbered through the meshes in order (`mesh_first`
/// holds each mesh's first), spheres after the `triangles` of them.
#[inline]
fn prim_ref(mesh_first: &[u32], triangles: u32, id: u32) -> PrimRef {
    if id >= triangles {
        return PrimRef {
            mesh: PrimRef::SPHERE,
            index: id - triangles,
        };
    }
    // The last mesh starting at or before id (empty meshes share their successor's start).
    let mesh = mesh_first.partition_point(|&f| f <= id) - 1;
    PrimRef {
        mesh: mesh as u32,
        index: id - mesh_first[mesh],
    }
}

/// What [`Accel`] stores per slot for primitive `p`: a triangle's vertices, or a sphere's
/// marker (see [`is_sphere`]).
fn slot_data(scene: &Scene, p: PrimRef) -> [Vec3; 3] {
    if p.mesh == PrimRef::SPHERE {
        let s = &scene.spheres[p.index as usize];
        return [s.center, Vec3::new(s.radius, f32::NAN, f32::NAN), Vec3::NAN];
    }
    let m = &scene.meshes[p.mesh as usize];
    let v = m.indices[p.index as usize].map(|i| m.positions[i as usize]);
    // Loaders refuse non-finite vertices; a hand-made scene's become a point that no ray hits
    // (and that the sphere marker cannot be mistaken for).
    if v.iter().all(|p| p.is_finite()) {
        v
    } else {
        [Vec3::ZERO; 3]
    }
}

impl<'s> Accel<'s> {
    /// Builds the BVH over all of `scene`'s primitives ([`DEFAULT_PRESET`]).
    pub fn build(scene: &'s Scene) -> Self {
        Self::build_with(scene, default_build_params())
    }

    /// Builds with explicit obvhs parameters (the benchmark compares presets).
    pub fn build_with(scene: &'s Scene, params: BvhBuildParams) -> Self {
        let split = scene.triangle_count() + scene.spheres.len() >= build::SPLIT_MIN_PRIMITIVES;
        Self::build_split(scene, params, split)
    }

    /// [`Accel::build_with`], choosing whether the BVH conversion runs split (`accel::build`).
    fn build_split(scene: &'s Scene, params: BvhBuildParams, split: bool) -> Self {
        let start = Instant::now();
        let triangles = scene.triangle_count() as u32;
        let mut mesh_first = Vec::with_capacity(scene.meshes.len());
        let mut first = 0;
        for m in &scene.meshes {
            mesh_first.push(first);
            first += m.indices.len() as u32;
        }
        let count = triangles + scene.spheres.len() as u32;
        let slot_data = |id: u32| slot_data(scene, prim_ref(&mesh_first, triangles, id));
        // The slab test rounds: a ray through a vertex or an edge can graze the box of the
        // triangle it hits and miss it (measured: 1 escape in 146 k rays from inside an
        // icosphere), and a flat triangle's box has no thickness at all. Pad each box by ulps
        // of its coordinates (obvhs quantizes child boxes in world coordinates: without this
        // term 414 of 146 k rays escaped a unit icosphere 1e5 from the origin in raw f32) and
        // of the scene diagonal, which bounds |p − o| for every ray starting in the scene
        // (obvhs evaluates (q·extent + p − o)/d with p the node's grid origin).
        let diag = scene.bounds().map_or(0.0, |(lo, hi)| (hi - lo).length());
        let leaves = (0..count)
            .into_par_iter()
            .map(|id| {
                let d = slot_data(id);
                let (lo, hi) = if is_sphere(&d) {
                    let r = Vec3::splat(d[1].x);
                    (d[0] - r, d[0] + r)
                } else {
                    (d[0].min(d[1]).min(d[2]), d[0].max(d[1]).max(d[2]))
                };
                let pad = (lo.abs().max(hi.abs()) + (hi - lo)) * (4.0 * f32::EPSILON)
                    + Vec3::splat(diag * (8.0 * f32::EPSILON));
                build::leaf(Aabb::new((lo - pad).into(), (hi + pad).into()), id)
            })
            .collect();
        let mut bvh = build::build_cwbvh_from_leaves(leaves, params, split);
        // Slot i holds the data of the primitive the BVH stores there, read from the scene
        // only now: no copy in id order lives through the build (36 bytes a triangle less at
        // its peak, `docs/design/bvh.md`). The index list itself becomes the slot → id table.
        let data: Vec<[Vec3; 3]> = bvh
            .primitive_indices
            .par_iter()
            .map(|&id| slot_data(id))
            .collect();
        let ids = std::mem::take(&mut bvh.primitive_indices);
        let t_scale = 2f32.powi(
            (2f32.powi(40) / diag.max(f32::MIN_POSITIVE))
                .log2()
                .round()
                .clamp(-100.0, 100.0) as i32,
        );
        let flat = (data.len() <= flat::FLAT_MAX_PRIMITIVES).then(|| flat::Flat::new(&data));
        let flat_shaded: Vec<bool> = scene.meshes.iter().map(is_flat_shaded).collect();
        let mut accel = Accel {
            scene,
            bvh,
            data,
            ids,
            mesh_first,
            triangles,
            flat,
            slot_prims: Vec::new(),
            passable: Vec::new(),
            flat_shaded,
            triangle_test: TriangleTest::Watertight,
            prefetch: false,
            t_scale,
            build_time: start.elapsed(),
        };
        accel.prefetch = accel.memory_bytes() > last_level_cache_bytes();
        if accel.flat.is_some() {
            accel.slot_prims = (accel.ids.iter().zip(&accel.data))
                .map(|(&id, v)| (accel.prim_ref(id), geometric_normal(v)))
                .collect();
        }
        if scene.materials.iter().any(|m| m.alpha == Alpha::Light) {
            let light = |pr: PrimRef| {
                let m = if pr.mesh == PrimRef::SPHERE {
                    scene.spheres[pr.index as usize].material
                } else {
                    scene.meshes[pr.mesh as usize].material
                };
                scene.materials[m as usize].alpha == Alpha::Light
            };
            accel.passable = accel
                .ids
                .iter()
                .map(|&id| light(accel.prim_ref(id)))
                .collect();
        }
        accel.build_time = start.elapsed();
        accel
    }

    /// The scene this structure indexes.
    pub fn scene(&self) -> &'s Scene {
        self.scene
    }

    /// Bytes held by the BVH and the per-primitive arrays.
    pub fn memory_bytes(&self) -> usize {
        // obvhs's primitive_indices is empty: `ids` took it over.
        self.bvh.nodes.len() * std::mem::size_of::<obvhs::cwbvh::node::CwBvhNode>()
            + self.data.len() * std::mem::size_of::<[Vec3; 3]>()
            + self.ids.len() * 4
            + self.mesh_first.len() * 4
    }

    /// The primitive with id `id` (see `ids`).
    #[inline]
    fn prim_ref(&self, id: u32) -> PrimRef {
        prim_ref(&self.mesh_first, self.triangles, id)
    }

    /// The hit of `ray` with the primitive in `slot` in (0, `tmax`): its distance and, for a
    /// triangle, barycentrics.
    #[inline(always)]
    fn test_slot(
        &self,
        slot: usize,
        ray: &Ray,
        sh: &RayShear,
        tmax: f32,
    ) -> Option<(f32, Option<[f32; 3]>)> {
        if slot as u32 == ray.skip {
            return None;
        }
        let (o, d) = (ray.o, ray.d);
        let v = &self.data[slot];
        if is_sphere(v) {
            sphere::intersect(o, d, v[0], v[1].x, 0.0, tmax).map(|t| (t, None))
        } else {
            match self.triangle_test {
                TriangleTest::Watertight => triangle::intersect_watertight(o, sh, v, 0.0, tmax),
                TriangleTest::MollerTrumbore => {
                    triangle::intersect_moller_trumbore(o, d, v, 0.0, tmax)
                }
            }
            .map(|h| (h.t, Some(h.b)))
        }
    }

    /// The small-scene index, when it is in use (it runs the watertight test only).
    #[inline]
    fn flat(&self) -> Option<&flat::Flat> {
        match self.triangle_test {
            TriangleTest::Watertight => self.flat.as_ref(),
            TriangleTest::MollerTrumbore => None,
        }
    }

    /// The closest hit along `ray`, if any (outside a dispatch kernel).
    pub fn intersect(&self, ray: &Ray) -> Option<Hit> {
        self.intersect_in::<Portable>(ray)
    }

    /// Whether anything blocks `ray` before its `tmax` (outside a dispatch kernel).
    pub fn occluded(&self, ray: &Ray) -> bool {
        self.occluded_in::<Portable>(ray)
    }

    /// The closest hit along `ray`, if any, computing in the lanes of `I`. (Always inlined, as
    /// every per-ray function: the render loop is compiled once per instruction set, see
    /// `crate::simd`.)
    #[inline(always)]
    pub fn intersect_in<I: Isa>(&self, ray: &Ray) -> Option<Hit> {
        count_ray();
        let sh = RayShear::new(ray.d);
        if let Some(f) = self.flat() {
            let h = f.closest::<I::W>(ray, &sh, &self.data)?;
            return Some(self.hit_record(ray, h.slot as usize, h.t, h.b));
        }
        let mut test = SlotTest::new(self, ray, &sh);
        let (slot, t) = traverse::closest::<I>(&self.bvh, bvh_ray(ray, self.t_scale), &mut test)?;
        Some(self.hit_record(ray, slot as usize, t / self.t_scale, test.closest_b))
    }

    /// Whether anything blocks `ray` before its `tmax`, computing in the lanes of `I`.
    #[inline(always)]
    pub fn occluded_in<I: Isa>(&self, ray: &Ray) -> bool {
        count_ray();
        let sh = RayShear::new(ray.d);
        if let Some(f) = self.flat() {
            return f.any::<I::W>(ray, &sh, &self.data);
        }
        let mut test = SlotTest::new(self, ray, &sh);
        traverse::any::<I>(&self.bvh, bvh_ray(ray, self.t_scale), &mut test)
    }

    /// [`Accel::occluded_in`] for a shadow ray, which passes lights' surfaces
    /// (`Alpha::Light`): an any-hit query that ignores them, so that a scene with area lights
    /// from Blender pays no closest-hit search per shadow ray.
    #[inline(always)]
    pub fn occluded_past_lights_in<I: Isa>(&self, ray: &Ray) -> bool {
        if self.passable.is_empty() {
            return self.occluded_in::<I>(ray);
        }
        count_ray();
        let sh = RayShear::new(ray.d);
        let blocks = |slot: u32| !self.passable[slot as usize];
        if let Some(f) = self.flat() {
            return f.any_where::<I::W>(ray, &sh, &self.data, blocks);
        }
        let mut test = PassTest {
            inner: SlotTest::new(self, ray, &sh),
            passable: &self.passable,
        };
        traverse::any::<I>(&self.bvh, bvh_ray(ray, self.t_scale), &mut test)
    }

    /// Reconstructs the full hit record of the closest hit (done once per ray, not per test)
    /// from its distance and, for a triangle, the barycentrics of the test.
    #[inline(always)]
    fn hit_record(&self, ray: &Ray, slot: usize, t: f32, b: Option<[f32; 3]>) -> Hit {
        let (pr, ng) = match self.slot_prims.get(slot) {
            Some(&(pr, ng)) => (pr, Some(ng)),
            None => (self.prim_ref(self.ids[slot]), None),
        };
        let v = &self.data[slot];
        if pr.mesh == PrimRef::SPHERE {
            let s = &self.scene.spheres[pr.index as usize];
            let (p, n, p_err) = sphere::hit_point(ray.o, ray.d, t, s.center, s.radius);
            return Hit {
                t,
                p,
                p_err,
                p_shading: p,
                ng: n,
                ns: n,
                // Spheres carry no texture coordinates (no material of snell's needs them).
                uv: Vec2::ZERO,
                bary: Vec2::ZERO,
                material: s.material,
                front: ray.d.dot(n) < 0.0,
                prim: pr,
                // A ray leaving a sphere may hit it again (refraction into it).
                slot: Ray::NO_SKIP,
            };
        }
        let mesh = &self.scene.meshes[pr.mesh as usize];
        let b = b.unwrap_or([1.0 / 3.0; 3]);
        let (p, p_err) = triangle::hit_point(v, b);
        let ng = ng.unwrap_or_else(|| geometric_normal(v));
        let idx = mesh.indices[pr.index as usize];
        let mut ns = ng;
        let mut p_shading = p;
        if !mesh.normals.is_empty() && !self.flat_shaded[pr.mesh as usize] {
            let vn = idx.map(|i| mesh.normals[i as usize]);
            let n = vn[0] * b[0] + vn[1] * b[1] + vn[2] * b[2];
            if let Some(n) = n.try_normalize() {
                // A vertex normal may point against the winding (bad export): keep it on ng's side.
                ns = if n.dot(ng) < 0.0 { -n } else { n };
            }
            // Project p onto each vertex's tangent plane where it lies below it, and blend.
            let mut lift = Vec3::ZERO;
            for k in 0..3 {
                let d = (p - v[k]).dot(vn[k]).min(0.0);
                lift -= vn[k] * (d * b[k]);
            }
            if lift.is_finite() {
                p_shading = p + lift;
            }
        }
        let uv = if mesh.uvs.is_empty() {
            Vec2::new(b[1], b[2])
        } else {
            mesh.uvs[idx[0] as usize] * b[0]
                + mesh.uvs[idx[1] as usize] * b[1]
                + mesh.uvs[idx[2] as usize] * b[2]
        };
        Hit {
            t,
            p,
            p_err,
            p_shading,
            ng,
            ns,
            uv,
            bary: Vec2::new(b[1], b[2]),
            material: mesh.material,
            front: ray.d.dot(ng) < 0.0,
            prim: pr,
            slot: slot as u32,
        }
    }
}

/// The BVH traversal's primitive test: [`Accel::test_slot`] in obvhs distance units.
struct SlotTest<'s, 'a> {
    accel: &'s Accel<'a>,
    ray: &'s Ray,
    sh: &'s RayShear,
    /// World to obvhs distance: a power of two, so the conversions are exact.
    k: f32,
    /// The barycentrics of the closest hit so far: the traversal keeps a returned t exactly
    /// when it is below the current `tmax`, so whatever passes that test here is what it keeps.
    closest_b: Option<[f32; 3]>,
}

impl<'s, 'a> SlotTest<'s, 'a> {
    #[inline(always)]
    fn new(accel: &'s Accel<'a>, ray: &'s Ray, sh: &'s RayShear) -> Self {
        SlotTest {
            accel,
            ray,
            sh,
            k: accel.t_scale,
            closest_b: None,
        }
    }
}

impl traverse::PrimitiveTest for SlotTest<'_, '_> {
    #[inline(always)]
    fn test(&mut self, r: &obvhs::ray::Ray, slot: usize) -> f32 {
        match self
            .accel
            .test_slot(slot, self.ray, self.sh, r.tmax / self.k)
        {
            Some((t, b)) if t * self.k < r.tmax => {
                self.closest_b = b;
                t * self.k
            }
            _ => f32::INFINITY,
        }
    }

    #[inline(always)]
    fn prefetching(&self) -> bool {
        self.accel.prefetch
    }

    #[inline(always)]
    fn prefetch(&self, first: usize, last: usize) {
        if let Some(d) = self.accel.data.get(first..=last) {
            traverse::prefetch_lines(d);
        }
    }
}

/// [`SlotTest`] that lets rays through the slots marked `passable`.
struct PassTest<'s, 'a> {
    inner: SlotTest<'s, 'a>,
    passable: &'s [bool],
}

impl traverse::PrimitiveTest for PassTest<'_, '_> {
    #[inline(always)]
    fn test(&mut self, r: &obvhs::ray::Ray, slot: usize) -> f32 {
        if self.passable[slot] {
            f32::INFINITY
        } else {
            self.inner.test(r, slot)
        }
    }

    #[inline(always)]
    fn prefetching(&self) -> bool {
        self.inner.prefetching()
    }

    #[inline(always)]
    fn prefetch(&self, first: usize, last: usize) {
        self.inner.prefetch(first, last)
    }
}

/// The unit normal of triangle `v` by its winding (+z for a degenerate one, which no ray hits).
#[inline(always)]
fn geometric_normal(v: &[Vec3; 3]) -> Vec3 {
    (v[1] - v[0]).cross(v[2] - v[0]).normalize_or(Vec3::Z)
}

/// Whether every triangle of `m` has three equal vertex normals along its geometric normal
/// (within 1e-6 in cosine, below which the shading normal differs from the geometric one by
/// less than 0.1°; the lift of the shading point is then zero to rounding).
fn is_flat_shaded(m: &crate::scene::Mesh) -> bool {
    !m.normals.is_empty()
        && m.indices.par_iter().all(|t| {
            let [a, b, c] = t.map(|i| m.positions[i as usize]);
            let n = t.map(|i| m.normals[i as usize]);
            let Some(ng) = (b - a).cross(c - a).try_normalize() else {
                return false;
            };
            n[0] == n[1] && n[1] == n[2] && n[0].dot(ng).abs() > 1.0 - 1e-6
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Mesh, Sphere};

    fn scene_with(tris: usize) -> Scene {
        // A grid of small triangles in z = 0 plus one sphere.
        let mut m = Mesh::default();
        let n = (tris as f32).sqrt().ceil() as u32;
        for j in 0..n {
            for i in 0..n {
                let b = m.positions.len() as u32;
                let (x, y) = (i as f32 * 0.1, j as f32 * 0.1);
                m.positions
                    .push(Vec3::new(x, y, (i * 7 + j * 3) as f32 % 5.0 * 0.01));
                m.positions.push(Vec3::new(x + 0.09, y, 0.0));
                m.positions.push(Vec3::new(x, y + 0.09, 0.02));
                m.indices.push([b, b + 1, b + 2]);
            }
        }
        Scene {
            meshes: vec![m],
            spheres: vec![Sphere {
                name: "s".into(),
                center: Vec3::new(0.5, 0.5, 0.5),
                radius: 0.2,
                material: 0,
            }],
            materials: vec![crate::scene::Material::default_grey()],
            ..Default::default()
        }
    }

    /// Oracle: the BVH, and the exhaustive index of small scenes, must return what brute
    /// force over every primitive returns.
    #[test]
    fn bvh_matches_brute_force() {
        for n in [20, 400] {
            bvh_matches_brute_force_with(n, false);
        }
        // The split conversion (used from 65 536 primitives on), forced on smaller scenes:
        // the root joins eight subtrees, or fewer where the frontier reaches leaves.
        for n in [3, 5, 400, 3000] {
            bvh_matches_brute_force_with(n, true);
        }
    }

    /// Shadow rays between points of the emissive room (camera-ray hits to points on every
    /// triangle and sphere) get the same answer without the bounding triangles, of which the
    /// room has ten.
    fn bvh_matches_brute_force_with(n: usize, split: bool) {
        let scene = scene_with(n);
        let mut accel = Accel::build_split(&scene, default_build_params(), split);
        assert_eq!(accel.flat.is_some(), n < flat::FLAT_MAX_PRIMITIVES);
        if split {
            accel.flat = None;
        }
        let mut s = crate::sampling::Sampler::new(0, 0, 42);
        for _ in 0..5000 {
            let o = Vec3::new(s.next_f32() * 2.0 - 0.2, s.next_f32() * 2.0 - 0.2, 1.5);
            let target = Vec3::new(s.next_f32() * 2.0 - 0.2, s.next_f32() * 2.0 - 0.2, -0.5);
            let ray = Ray::new(o, (target - o).normalize());
            let sh = RayShear::new(ray.d);
            let mut best = f32::INFINITY;
            let m = &scene.meshes[0];
            for t in &m.indices {
                let v = t.map(|i| m.positions[i as usize]);
                if let Some(h) = triangle::intersect_watertight(ray.o, &sh, &v, 0.0, best) {
                    best = h.t;
                }
            }
            let sp = &scene.spheres[0];
            if let Some(t) = sphere::intersect(ray.o, ray.d, sp.center, sp.radius, 0.0, best) {
                best = t;
            }
            let got = accel.intersect(&ray).map(|h| h.t).unwrap_or(f32::INFINITY);
            assert_eq!(got, best);
            assert_eq!(accel.occluded(&ray), best.is_finite());
        }
    }

    /// A flat-shaded mesh (three equal vertex normals along the plane's normal) is shaded
    /// with its geometric normal; a smooth one with the interpolated normal, as before.
    #[test]
    fn flat_shaded_meshes_take_the_geometric_normal() {
        let quad = |normals: Vec<Vec3>| Mesh {
            positions: vec![
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(1.0, 1.0, 0.0),
                Vec3::new(0.0, 1.0, 0.0),
            ],
            normals,
            indices: vec![[0, 1, 2], [0, 2, 3]],
            ..Default::default()
        };
        let tilted = Vec3::new(0.3, 0.0, 1.0).normalize();
        let cases = [
            (vec![Vec3::Z; 4], true),
            // Against the winding: still flat, the normal kept on ng's side.
            (vec![-Vec3::Z; 4], true),
            (vec![Vec3::Z, tilted, Vec3::Z, Vec3::Z], false),
        ];
        for (normals, flat) in cases {
            let m = quad(normals);
            assert_eq!(is_flat_shaded(&m), flat);
            let scene = Scene {
                meshes: vec![m],
                materials: vec![crate::scene::Material::default_grey()],
                ..Default::default()
            };
            let accel = Accel::build(&scene);
            let o = Vec3::new(0.8, 0.3, 1.0);
            let h = accel.intersect(&Ray::new(o, -Vec3::Z)).unwrap();
            assert_eq!(h.ng, Vec3::Z);
            if flat {
                assert_eq!(h.ns, h.ng);
                assert_eq!(h.p_shading, h.p);
            } else {
                assert!(h.ns.dot(Vec3::Z) < 1.0 - 1e-4 && h.ns.x > 0.0, "{}", h.ns);
            }
        }
    }

    /// Rays through the shared diagonal and vertices of a quad, where edge functions round to
    /// zero and the packet lanes hand over to the scalar test: no ray leaks, and the small-
    /// scene index agrees with the BVH.
    #[test]
    fn small_scene_index_is_watertight_on_shared_edges() {
        let m = Mesh {
            positions: vec![
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(1.0, 1.0, 0.0),
                Vec3::new(0.0, 1.0, 0.0),
            ],
            indices: vec![[0, 1, 2], [0, 2, 3]],
            ..Default::default()
        };
        let scene = Scene {
            meshes: vec![m],
            materials: vec![crate::scene::Material::default_grey()],
            ..Default::default()
        };
        let flat = Accel::build(&scene);
        assert!(flat.flat.is_some());
        let mut bvh = Accel::build(&scene);
        bvh.flat = None;
        for i in 1..64 {
            let x = i as f32 / 64.0;
            for o in [Vec3::new(x, x, 1.0), Vec3::new(0.3, 0.7, 2.0)] {
                let ray = Ray::new(o, (Vec3::new(x, x, 0.0) - o).normalize());
                let a = flat.intersect(&ray).expect("leak through the diagonal");
                let b = bvh.intersect(&ray).unwrap();
                assert_eq!(a.t, b.t);
                assert!(flat.occluded(&ray));
                // The triangle the ray would leave is skipped; the other one still hides it.
                let skip = Ray {
                    skip: a.slot,
                    ..ray
                };
                assert_eq!(
                    flat.intersect(&skip).map(|h| h.t),
                    bvh.intersect(&skip).map(|h| h.t)
                );
            }
        }
    }

    /// Every slot's id leads back to the primitive whose data the slot holds, across meshes
    /// of which one is empty, and to the spheres after the triangles.
    #[test]
    fn slot_ids_map_back_to_their_primitives() {
        let tri_mesh = |n: u32, z: f32| {
            let mut m = Mesh::default();
            for k in 0..n {
                let x = k as f32;
                m.positions.extend([
                    Vec3::new(x, 0.0, z),
                    Vec3::new(x + 0.5, 0.0, z),
                    Vec3::new(x, 0.5, z),
                ]);
                m.indices.push([3 * k, 3 * k + 1, 3 * k + 2]);
            }
            m
        };
        let mut scene = scene_with(0);
        scene.meshes = vec![tri_mesh(2, 0.0), Mesh::default(), tri_mesh(3, 1.0)];
        scene.spheres.push(Sphere {
            name: "t".into(),
            center: Vec3::new(3.0, 3.0, 3.0),
            radius: 0.5,
            material: 0,
        });
        let accel = Accel::build(&scene);
        assert_eq!(accel.data.len(), 7);
        let mut seen = Vec::new();
        for slot in 0..accel.data.len() {
            let pr = accel.prim_ref(accel.ids[slot]);
            let v = &accel.data[slot];
            if pr.mesh == PrimRef::SPHERE {
                assert!(is_sphere(v));
                assert_eq!(v[0], scene.spheres[pr.index as usize].center);
            } else {
                let m = &scene.meshes[pr.mesh as usize];
                let want = m.indices[pr.index as usize].map(|i| m.positions[i as usize]);
                assert_eq!(*v, want);
            }
            seen.push((pr.mesh, pr.index));
        }
        seen.sort_unstable();
        let want = [
            (0, 0),
            (0, 1),
            (2, 0),
            (2, 1),
            (2, 2),
            (PrimRef::SPHERE, 0),
            (PrimRef::SPHERE, 1),
        ];
        assert_eq!(seen, want);
    }
}
