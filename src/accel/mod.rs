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
mod instance;
mod ray;
pub mod sphere;
mod stats;
mod traverse;
pub mod triangle;

pub use ray::{offset_origin, Hit, PrimRef, Ray, RayOffset};
pub use stats::take_ray_count;

use std::time::{Duration, Instant};

use glam::{Mat3, Vec2, Vec3, Vec3A};
use obvhs::{aabb::Aabb, cwbvh::CwBvh, BvhBuildParams};
use rayon::prelude::*;

use crate::scene::{mesh_bounds, transform_box, Alpha, Mesh, Scene};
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
    /// Triangles of the world-space meshes (the first sphere's id).
    triangles: u32,
    /// Spheres (the first instance's id is `triangles + spheres`).
    spheres: u32,
    /// Per prototype: its BVH in object space (`instance`).
    blas: Vec<instance::Blas>,
    /// Per instance: its transforms and prototype.
    placed: Vec<instance::Placed>,
    /// Per prototype: whether it is flat-shaded (as `flat_shaded`).
    proto_flat_shaded: Vec<bool>,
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
/// holds each mesh's first), spheres after the `triangles` of them, and instances after the
/// `spheres` (as triangle 0 of their prototype: the hit record finds the triangle).
#[inline]
fn prim_ref(mesh_first: &[u32], (triangles, spheres): (u32, u32), id: u32) -> PrimRef {
    if id >= triangles {
        let index = id - triangles;
        return match index.checked_sub(spheres) {
            Some(i) => PrimRef {
                mesh: 0,
                index: 0,
                instance: i,
            },
            None => PrimRef {
                mesh: PrimRef::SPHERE,
                index,
                instance: PrimRef::NONE,
            },
        };
    }
    // The last mesh starting at or before id (empty meshes share their successor's start).
    let mesh = mesh_first.partition_point(|&f| f <= id) - 1;
    PrimRef {
        mesh: mesh as u32,
        index: id - mesh_first[mesh],
        instance: PrimRef::NONE,
    }
}

/// The marker of instance `i` in a slot: a sphere's (see [`is_sphere`]) with NaN for radius.
#[inline]
fn instance_marker(i: u32) -> [Vec3; 3] {
    [Vec3::new(f32::from_bits(i), 0.0, 0.0), Vec3::NAN, Vec3::NAN]
}

/// Whether sphere-marked slot data `v` is an instance's marker, and which instance.
#[inline(always)]
fn marked_instance(v: &[Vec3; 3]) -> Option<u32> {
    v[1].x.is_nan().then(|| v[0].x.to_bits())
}

/// obvhs distance per world distance for a tree whose boxes span `diag` (see `Accel::t_scale`).
fn t_scale_for(diag: f32) -> f32 {
    2f32.powi(
        (2f32.powi(40) / diag.max(f32::MIN_POSITIVE))
            .log2()
            .round()
            .clamp(-100.0, 100.0) as i32,
    )
}

/// The leaf for primitive `id` with box (`lo`, `hi`), padded against the slab test's rounding
/// by ulps of its coordinates, `k` of them, and of the diagonal `diag` of its tree.
fn padded_leaf(lo: Vec3, hi: Vec3, diag: f32, id: u32, k: f32) -> obvhs::bvh2::node::Bvh2Node {
    let pad = (lo.abs().max(hi.abs()) + (hi - lo)) * (k * f32::EPSILON)
        + Vec3::splat(diag * (8.0 * f32::EPSILON));
    build::leaf(Aabb::new((lo - pad).into(), (hi + pad).into()), id)
}

/// The box of triangle `v`.
#[inline]
fn triangle_box(v: &[Vec3; 3]) -> (Vec3, Vec3) {
    (v[0].min(v[1]).min(v[2]), v[0].max(v[1]).max(v[2]))
}

/// The vertices of triangle `tri` of `m`; a point that no ray hits if any is not finite
/// (loaders refuse them; a hand-made scene may have them).
fn triangle_of(m: &Mesh, tri: u32) -> [Vec3; 3] {
    let v = m.indices[tri as usize].map(|i| m.positions[i as usize]);
    if v.iter().all(|p| p.is_finite()) {
        v
    } else {
        [Vec3::ZERO; 3]
    }
}

/// A prototype's BVH (see `instance`).
fn build_blas(m: &Mesh, params: BvhBuildParams) -> instance::Blas {
    let diag = mesh_bounds(m).map_or(0.0, |(lo, hi)| (hi - lo).length());
    let count = m.indices.len() as u32;
    let leaves = (0..count)
        .into_par_iter()
        .map(|id| {
            let (lo, hi) = triangle_box(&triangle_of(m, id));
            padded_leaf(lo, hi, diag, id, 4.0)
        })
        .collect();
    let split = count as usize >= build::SPLIT_MIN_PRIMITIVES;
    let mut bvh = build::build_cwbvh_from_leaves(leaves, params, split);
    let data = (bvh.primitive_indices.par_iter())
        .map(|&id| triangle_of(m, id))
        .collect();
    let ids = std::mem::take(&mut bvh.primitive_indices);
    instance::Blas { bvh, data, ids }
}

/// What [`Accel`] stores per slot for primitive `p`: a triangle's vertices, or a sphere's
/// or an instance's marker (see [`is_sphere`]).
fn slot_data(scene: &Scene, p: PrimRef) -> [Vec3; 3] {
    if p.in_instance() {
        return instance_marker(p.instance);
    }
    if p.mesh == PrimRef::SPHERE {
        let s = &scene.spheres[p.index as usize];
        return [s.center, Vec3::new(s.radius, f32::NAN, f32::NAN), Vec3::NAN];
    }
    // A non-finite triangle becomes a point, which the sphere marker cannot be mistaken for.
    triangle_of(&scene.meshes[p.mesh as usize], p.index)
}

impl<'s> Accel<'s> {
    /// Builds the BVH over all of `scene`'s primitives ([`DEFAULT_PRESET`]).
    pub fn build(scene: &'s Scene) -> Self {
        Self::build_with(scene, default_build_params())
    }

    /// Builds with explicit obvhs parameters (the benchmark compares presets).
    pub fn build_with(scene: &'s Scene, params: BvhBuildParams) -> Self {
        let split = scene.world_triangle_count() + scene.spheres.len() + scene.instances.len()
            >= build::SPLIT_MIN_PRIMITIVES;
        Self::build_split(scene, params, split)
    }

    /// [`Accel::build_with`], choosing whether the BVH conversion runs split (`accel::build`).
    fn build_split(scene: &'s Scene, params: BvhBuildParams, split: bool) -> Self {
        let start = Instant::now();
        let triangles = scene.world_triangle_count() as u32;
        let spheres = scene.spheres.len() as u32;
        let mut mesh_first = Vec::with_capacity(scene.meshes.len());
        let mut first = 0;
        for m in &scene.meshes {
            mesh_first.push(first);
            first += m.indices.len() as u32;
        }
        let count = triangles + spheres + scene.instances.len() as u32;
        let slot_data = |id: u32| slot_data(scene, prim_ref(&mesh_first, (triangles, spheres), id));
        let blas: Vec<instance::Blas> = (scene.prototypes.iter())
            .map(|m| build_blas(m, params))
            .collect();
        let proto_box: Vec<Option<(Vec3, Vec3)>> =
            scene.prototypes.iter().map(mesh_bounds).collect();
        let instance_box = |i: u32| {
            let inst = &scene.instances[i as usize];
            proto_box[inst.mesh as usize].map(|(lo, hi)| transform_box(&inst.to_world, lo, hi))
        };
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
                match (is_sphere(&d), marked_instance(&d)) {
                    // The placed box rounds on top of the slab test: pad it by more ulps.
                    (true, Some(i)) => {
                        let (lo, hi) = instance_box(i).unwrap_or((Vec3::ZERO, Vec3::ZERO));
                        padded_leaf(lo, hi, diag, id, 16.0)
                    }
                    (true, None) => {
                        let r = Vec3::splat(d[1].x);
                        padded_leaf(d[0] - r, d[0] + r, diag, id, 4.0)
                    }
                    _ => {
                        let (lo, hi) = triangle_box(&d);
                        padded_leaf(lo, hi, diag, id, 4.0)
                    }
                }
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
        let t_scale = t_scale_for(diag);
        // The small-scene index tests triangles and spheres only.
        let flat = (data.len() <= flat::FLAT_MAX_PRIMITIVES && scene.instances.is_empty())
            .then(|| flat::Flat::new(&data));
        let flat_shaded: Vec<bool> = scene.meshes.iter().map(is_flat_shaded).collect();
        let placed = (0..scene.instances.len() as u32)
            .map(|i| {
                let inst = &scene.instances[i as usize];
                let diag = instance_box(i).map_or(0.0, |(lo, hi)| (hi - lo).length());
                instance::Placed {
                    mesh: inst.mesh,
                    to_world: inst.to_world,
                    to_object: inst.to_world.inverse(),
                    normal: Mat3::from(inst.to_world.matrix3).inverse().transpose(),
                    t_scale: t_scale_for(diag),
                }
            })
            .collect();
        let mut accel = Accel {
            scene,
            bvh,
            data,
            ids,
            mesh_first,
            triangles,
            spheres,
            blas,
            placed,
            proto_flat_shaded: scene.prototypes.iter().map(is_flat_shaded).collect(),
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
                let m = if pr.in_instance() {
                    let inst = &scene.instances[pr.instance as usize];
                    scene.prototypes[inst.mesh as usize].material
                } else if pr.mesh == PrimRef::SPHERE {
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
            + self.blas.iter().map(|b| b.memory_bytes()).sum::<usize>()
            + self.placed.len() * std::mem::size_of::<instance::Placed>()
    }

    /// The primitive with id `id` (see `ids`).
    #[inline]
    fn prim_ref(&self, id: u32) -> PrimRef {
        prim_ref(&self.mesh_first, (self.triangles, self.spheres), id)
    }

    /// The hit of `ray` with the primitive in `slot` in (0, `tmax`): its distance and, for a
    /// triangle, barycentrics; for an instance's triangle also its slot in the prototype's BVH
    /// in `inner`. An any-hit query (`any`) stops at any hit inside an instance.
    #[inline(always)]
    fn test_slot<I: Isa>(
        &self,
        slot: usize,
        ray: &Ray,
        sh: &RayShear,
        tmax: f32,
        (any, inner): (bool, &mut u32),
    ) -> Option<(f32, Option<[f32; 3]>)> {
        // Only an instance's slot is entered although the ray leaves it (at another triangle).
        if slot as u32 == ray.skip && ray.skip_inner == Ray::NO_SKIP {
            return None;
        }
        let (o, d) = (ray.o, ray.d);
        let v = &self.data[slot];
        if is_sphere(v) {
            if let Some(i) = marked_instance(v) {
                return self.test_instance::<I>(slot, i, ray, tmax, (any, inner));
            }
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

    /// [`Accel::test_slot`] for instance `i` in `slot`.
    #[inline(always)]
    fn test_instance<I: Isa>(
        &self,
        slot: usize,
        i: u32,
        ray: &Ray,
        tmax: f32,
        (any, inner): (bool, &mut u32),
    ) -> Option<(f32, Option<[f32; 3]>)> {
        let p = &self.placed[i as usize];
        let blas = &self.blas[p.mesh as usize];
        let skip = if slot as u32 == ray.skip {
            ray.skip_inner
        } else {
            Ray::NO_SKIP
        };
        let how = (self.triangle_test, self.prefetch);
        let h = instance::query::<I>(blas, p, (ray, tmax, skip), how, any)?;
        *inner = h.slot;
        Some((h.t, Some(h.b)))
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
        let mut test = SlotTest::<I>::new(self, ray, &sh, false);
        let (slot, t) = traverse::closest::<I>(&self.bvh, bvh_ray(ray, self.t_scale), &mut test)?;
        let (t, b) = (t / self.t_scale, test.closest_b);
        if test.closest_inner != Ray::NO_SKIP {
            return Some(self.instance_hit_record(ray, slot, test.closest_inner, t, b));
        }
        Some(self.hit_record(ray, slot as usize, t, b))
    }

    /// Whether anything blocks `ray` before its `tmax`, computing in the lanes of `I`.
    #[inline(always)]
    pub fn occluded_in<I: Isa>(&self, ray: &Ray) -> bool {
        count_ray();
        let sh = RayShear::new(ray.d);
        if let Some(f) = self.flat() {
            return f.any::<I::W>(ray, &sh, &self.data);
        }
        let mut test = SlotTest::<I>::new(self, ray, &sh, true);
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
            inner: SlotTest::<I>::new(self, ray, &sh, true),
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
                inner: Ray::NO_SKIP,
            };
        }
        let mesh = &self.scene.meshes[pr.mesh as usize];
        let b = b.unwrap_or([1.0 / 3.0; 3]);
        let ng = ng.unwrap_or_else(|| geometric_normal(v));
        let f = surface(mesh, self.flat_shaded[pr.mesh as usize], v, pr.index, b, ng);
        Hit {
            t,
            p: f.p,
            p_err: f.p_err,
            p_shading: f.p_shading,
            ng,
            ns: f.ns,
            uv: f.uv,
            bary: Vec2::new(b[1], b[2]),
            material: mesh.material,
            front: ray.d.dot(ng) < 0.0,
            prim: pr,
            slot: slot as u32,
            inner: Ray::NO_SKIP,
        }
    }

    /// [`Accel::hit_record`] for a triangle of the instance in top-level `slot`, in slot
    /// `inner` of its prototype's BVH: the surface found in object space, then placed.
    fn instance_hit_record(
        &self,
        ray: &Ray,
        slot: u32,
        inner: u32,
        t: f32,
        b: Option<[f32; 3]>,
    ) -> Hit {
        let i = marked_instance(&self.data[slot as usize]).unwrap_or_default();
        let p = &self.placed[i as usize];
        let blas = &self.blas[p.mesh as usize];
        let mesh = &self.scene.prototypes[p.mesh as usize];
        let v = &blas.data[inner as usize];
        let tri = blas.ids[inner as usize];
        let b = b.unwrap_or([1.0 / 3.0; 3]);
        let f = surface(
            mesh,
            self.proto_flat_shaded[p.mesh as usize],
            v,
            tri,
            b,
            geometric_normal(v),
        );
        let (pw, p_err) = instance::transform_point_err(&p.to_world, f.p, f.p_err);
        let ng = (p.normal * geometric_normal(v)).normalize_or(Vec3::Z);
        // The side is decided again in world space: a non-uniform scale does not keep the
        // sign of ns · ng.
        let ns = (p.normal * f.ns).normalize_or(ng);
        let ns = if ns.dot(ng) < 0.0 { -ns } else { ns };
        Hit {
            t,
            p: pw,
            p_err,
            // Unlifted (flat-shaded, or above every vertex's tangent plane), it is the hit point.
            p_shading: if f.p_shading == f.p {
                pw
            } else {
                p.to_world.transform_point3(f.p_shading)
            },
            ng,
            ns,
            uv: f.uv,
            bary: Vec2::new(b[1], b[2]),
            material: mesh.material,
            front: ray.d.dot(ng) < 0.0,
            prim: PrimRef {
                mesh: p.mesh,
                index: tri,
                instance: i,
            },
            slot,
            inner,
        }
    }
}

/// What [`surface`] finds at a triangle hit, in the triangle's own space.
struct Surface {
    p: Vec3,
    p_err: Vec3,
    ns: Vec3,
    p_shading: Vec3,
    uv: Vec2,
}

/// The hit point at barycentrics `b` of triangle `tri` of `mesh` (vertices `v`, unit geometric
/// normal `ng`), its error bound, shading normal, shading point and texture coordinates.
#[inline(always)]
fn surface(
    mesh: &Mesh,
    flat_shaded: bool,
    v: &[Vec3; 3],
    tri: u32,
    b: [f32; 3],
    ng: Vec3,
) -> Surface {
    let (p, p_err) = triangle::hit_point(v, b);
    let idx = mesh.indices[tri as usize];
    let mut ns = ng;
    let mut p_shading = p;
    if !mesh.normals.is_empty() && !flat_shaded {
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
    Surface {
        p,
        p_err,
        ns,
        p_shading,
        uv,
    }
}

/// The BVH traversal's primitive test: [`Accel::test_slot`] in obvhs distance units.
struct SlotTest<'s, 'a, I> {
    accel: &'s Accel<'a>,
    ray: &'s Ray,
    sh: &'s RayShear,
    /// World to obvhs distance: a power of two, so the conversions are exact.
    k: f32,
    /// An any-hit query.
    any: bool,
    /// The barycentrics of the closest hit so far: the traversal keeps a returned t exactly
    /// when it is below the current `tmax`, so whatever passes that test here is what it keeps.
    closest_b: Option<[f32; 3]>,
    /// The closest hit's slot in its instance's prototype BVH ([`Ray::NO_SKIP`] outside one).
    closest_inner: u32,
    isa: std::marker::PhantomData<I>,
}

impl<'s, 'a, I: Isa> SlotTest<'s, 'a, I> {
    #[inline(always)]
    fn new(accel: &'s Accel<'a>, ray: &'s Ray, sh: &'s RayShear, any: bool) -> Self {
        SlotTest {
            accel,
            ray,
            sh,
            k: accel.t_scale,
            any,
            closest_b: None,
            closest_inner: Ray::NO_SKIP,
            isa: std::marker::PhantomData,
        }
    }
}

impl<I: Isa> traverse::PrimitiveTest for SlotTest<'_, '_, I> {
    #[inline(always)]
    fn test(&mut self, r: &obvhs::ray::Ray, slot: usize) -> f32 {
        let mut inner = Ray::NO_SKIP;
        match self.accel.test_slot::<I>(
            slot,
            self.ray,
            self.sh,
            r.tmax / self.k,
            (self.any, &mut inner),
        ) {
            Some((t, b)) if t * self.k < r.tmax => {
                self.closest_b = b;
                self.closest_inner = inner;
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
struct PassTest<'s, 'a, I> {
    inner: SlotTest<'s, 'a, I>,
    passable: &'s [bool],
}

impl<I: Isa> traverse::PrimitiveTest for PassTest<'_, '_, I> {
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

#[cfg(test)]
mod instance_tests {
    use super::*;
    use crate::scene::{Instance, Material, Mesh};
    use glam::{Affine3A, Quat};

    /// A bumpy grid with smooth normals, texture coordinates and a box of spread triangles.
    fn proto() -> Mesh {
        let mut m = Mesh::default();
        let n = 12;
        for j in 0..=n {
            for i in 0..=n {
                let (u, v) = (i as f32 / n as f32, j as f32 / n as f32);
                let z = 0.1 * (6.0 * u).sin() * (5.0 * v).cos();
                m.positions.push(Vec3::new(u - 0.5, v - 0.5, z));
                m.normals.push(
                    Vec3::new(
                        -0.6 * (6.0 * u).cos() * (5.0 * v).cos(),
                        0.5 * (6.0 * u).sin() * (5.0 * v).sin(),
                        1.0,
                    )
                    .normalize(),
                );
                m.uvs.push(Vec2::new(u, v));
            }
        }
        for j in 0..n {
            for i in 0..n {
                let a = j * (n + 1) + i;
                m.indices.push([a, a + 1, a + n + 2]);
                m.indices.push([a, a + n + 2, a + n + 1]);
            }
        }
        m
    }

    fn scene() -> Scene {
        let xfs = [
            Affine3A::from_translation(Vec3::new(0.0, 0.0, -1.0)),
            Affine3A::from_scale_rotation_translation(
                Vec3::new(1.5, 0.5, 2.0),
                Quat::from_rotation_y(0.7) * Quat::from_rotation_x(-0.4),
                Vec3::new(1.2, 0.3, -0.5),
            ),
            // A mirror image.
            Affine3A::from_scale_rotation_translation(
                Vec3::new(-1.0, 1.0, 1.0),
                Quat::from_rotation_z(0.3),
                Vec3::new(-1.1, -0.2, 0.2),
            ),
        ];
        Scene {
            prototypes: vec![proto()],
            instances: (xfs.iter().enumerate())
                .map(|(i, &to_world)| Instance {
                    name: format!("i{i}"),
                    mesh: 0,
                    to_world,
                })
                .collect(),
            spheres: vec![crate::scene::Sphere {
                name: "s".into(),
                center: Vec3::new(0.0, 1.2, 0.0),
                radius: 0.3,
                material: 0,
            }],
            materials: vec![Material::default_grey()],
            ..Default::default()
        }
    }

    /// The two-level BVH finds what the same scene with its instances copied into world space
    /// finds: the same hits, to rounding, and the same shading data.
    #[test]
    fn instances_hit_what_their_copies_hit() {
        let inst = scene();
        let baked = inst.baked();
        let (a, b) = (Accel::build(&inst), Accel::build(&baked));
        assert!(a.flat.is_none() && !a.blas.is_empty());
        let mut s = crate::sampling::Sampler::new(0, 0, 7);
        let (mut hits, mut differ) = (0, 0);
        for _ in 0..20_000 {
            let o = Vec3::new(s.next_f32() * 6.0 - 3.0, s.next_f32() * 6.0 - 3.0, 3.0);
            let t = Vec3::new(s.next_f32() * 4.0 - 2.0, s.next_f32() * 4.0 - 2.0, -1.0);
            let ray = Ray::new(o, (t - o).normalize());
            let (ha, hb) = (a.intersect(&ray), b.intersect(&ray));
            assert_eq!(a.occluded(&ray), ha.is_some());
            match (ha, hb) {
                (Some(x), Some(y)) => {
                    hits += 1;
                    assert!((x.t - y.t).abs() <= 1e-4 * y.t, "{} {}", x.t, y.t);
                    assert!((x.p - y.p).length() < 1e-4);
                    assert!(
                        x.ng.dot(y.ng) > 0.9999,
                        "{} {} {:?} {:?}",
                        x.ng,
                        y.ng,
                        x.prim,
                        y.prim
                    );
                    // Normals interpolated before the placement or after it differ under a
                    // non-uniform scale (pbrt-v4 interpolates in object space, as here).
                    assert!(
                        x.ns.dot(y.ns) > 0.99,
                        "{} {} {} {:?} {:?}",
                        x.ns,
                        y.ns,
                        x.ng,
                        x.prim,
                        y.prim
                    );
                    assert!((x.uv - y.uv).length() < 1e-4);
                    assert_eq!(x.front, y.front);
                    assert!(x.p_err.max_element() < 1e-5);
                    assert_eq!(x.prim.in_instance(), y.prim.mesh != PrimRef::SPHERE);
                }
                (None, None) => {}
                // A ray through a shared edge may round to either side of it.
                (x, y) => {
                    differ += 1;
                    assert!(differ < 5, "{x:?} vs {y:?}");
                }
            }
        }
        assert!(hits > 2_000, "{hits}");
    }

    /// A ray leaving an instanced triangle skips that triangle only: it still hits the rest of
    /// the same instance (a fold of the surface), and never the triangle it leaves.
    #[test]
    fn rays_leaving_an_instance_skip_only_their_triangle() {
        let inst = scene();
        let a = Accel::build(&inst);
        let mut s = crate::sampling::Sampler::new(1, 0, 9);
        let mut again = 0;
        for _ in 0..5_000 {
            let o = Vec3::new(s.next_f32() * 2.0 - 1.0, s.next_f32() * 2.0 - 1.0, 3.0);
            let Some(h) = a.intersect(&Ray::new(o, (Vec3::new(0.0, 0.0, -1.0) - o).normalize()))
            else {
                continue;
            };
            if !h.prim.in_instance() {
                continue;
            }
            // Grazing along the surface, both ways.
            for w in [
                h.ns.any_orthonormal_vector(),
                -h.ns.any_orthonormal_vector(),
            ] {
                let r = h.spawn((w + h.ng * 0.05).normalize(), RayOffset::ErrorBounds);
                if let Some(h2) = a.intersect(&r) {
                    assert!(
                        !(h2.prim == h.prim && h2.t < 1e-4),
                        "self-hit at t = {}",
                        h2.t
                    );
                    again += usize::from(h2.prim.instance == h.prim.instance);
                }
            }
        }
        assert!(again > 0, "no ray came back to its own instance");
    }
}
