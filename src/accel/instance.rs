//! The second level of the BVH: one obvhs CWBVH per prototype (a mesh several nodes share),
//! in its object space, entered from the instance's slot of the top-level BVH
//! (`docs/design/instancing.md`).
//!
//! A ray enters an instance transformed into object space without normalising its direction,
//! so that a distance along it is the world distance: the top-level traversal compares the
//! instance's hits with everything else as they are. The hit point is rebuilt from the
//! barycentrics in object space and carried to world space with its error bound (pbrt-v4's
//! `Transform` of a `Point3fi`), so that rays leave instanced surfaces as they leave baked ones.

use glam::{Affine3A, Mat3, Vec3};
use obvhs::cwbvh::CwBvh;

use super::triangle::{self, gamma, RayShear};
use super::{bvh_ray, traverse, Ray, TriangleTest};
use crate::simd::Isa;

/// A prototype's BVH: slot data in leaf order, as the top level's.
pub(super) struct Blas {
    pub bvh: CwBvh,
    /// Per slot: the triangle's object-space vertices.
    pub data: Vec<[Vec3; 3]>,
    /// Per slot: the triangle's index in the prototype.
    pub ids: Vec<u32>,
}

impl Blas {
    /// Bytes held by the nodes and the per-slot arrays.
    pub fn memory_bytes(&self) -> usize {
        self.bvh.nodes.len() * std::mem::size_of::<obvhs::cwbvh::node::CwBvhNode>()
            + self.data.len() * std::mem::size_of::<[Vec3; 3]>()
            + self.ids.len() * 4
    }
}

/// What a query needs of one instance.
pub(super) struct Placed {
    /// The prototype (`Scene::prototypes`, and its [`Blas`]).
    pub mesh: u32,
    pub to_world: Affine3A,
    pub to_object: Affine3A,
    /// The normals' transform to world space: the inverse transpose of `to_world`'s linear
    /// part (unit length is restored after it).
    pub normal: Mat3,
    /// obvhs distance per world distance inside the instance, a power of two chosen from the
    /// instance's world box as `Accel::t_scale` is from the scene's.
    pub t_scale: f32,
}

/// A hit inside an instance: world distance, slot in the prototype's BVH, barycentrics.
#[derive(Clone, Copy, Debug)]
pub(super) struct InnerHit {
    pub t: f32,
    pub slot: u32,
    pub b: [f32; 3],
}

/// The ray in `p`'s object space (same parameter t).
#[inline(always)]
fn object_ray(p: &Placed, ray: &Ray, tmax: f32, skip: u32) -> Ray {
    Ray {
        o: p.to_object.transform_point3(ray.o),
        d: p.to_object.transform_vector3(ray.d),
        tmax,
        skip,
        skip_inner: Ray::NO_SKIP,
    }
}

/// The closest hit of `ray` in (0, `tmax`) with the instance `p` of `blas`, skipping its slot
/// `skip`; with `any`, the first hit found (its slot and barycentrics unset). Always inlined,
/// as every per-ray function (`crate::simd`): a copy compiled outside the render loop's
/// dispatched copies has no AVX2, so its node test called each intrinsic as a function (32 %
/// of a forest render's samples in this function and 40 % in the intrinsics it called).
#[inline(always)]
pub(super) fn query<I: Isa>(
    blas: &Blas,
    p: &Placed,
    (ray, tmax, skip): (&Ray, f32, u32),
    (test, prefetch): (TriangleTest, bool),
    any: bool,
) -> Option<InnerHit> {
    let r = object_ray(p, ray, tmax, skip);
    let sh = RayShear::new(r.d);
    let mut t = BlasTest {
        blas,
        ray: &r,
        sh: &sh,
        k: p.t_scale,
        test,
        prefetch,
        hit: InnerHit {
            t: tmax,
            slot: Ray::NO_SKIP,
            b: [0.0; 3],
        },
    };
    let br = bvh_ray(&r, p.t_scale);
    if any {
        return traverse::any::<I>(&blas.bvh, br, &mut t).then_some(t.hit);
    }
    let (slot, _) = traverse::closest::<I>(&blas.bvh, br, &mut t)?;
    Some(InnerHit { slot, ..t.hit })
}

/// The primitive test of a prototype's BVH, in obvhs distance units.
struct BlasTest<'a> {
    blas: &'a Blas,
    ray: &'a Ray,
    sh: &'a RayShear,
    k: f32,
    test: TriangleTest,
    prefetch: bool,
    /// The last hit accepted (world distance and barycentrics): the closest so far, as the
    /// traversal keeps every t below its current `tmax`.
    hit: InnerHit,
}

impl traverse::PrimitiveTest for BlasTest<'_> {
    #[inline(always)]
    fn test(&mut self, r: &obvhs::ray::Ray, slot: usize) -> f32 {
        if slot as u32 == self.ray.skip {
            return f32::INFINITY;
        }
        let v = &self.blas.data[slot];
        let tmax = r.tmax / self.k;
        let h = match self.test {
            TriangleTest::Watertight => {
                triangle::intersect_watertight(self.ray.o, self.sh, v, 0.0, tmax)
            }
            TriangleTest::MollerTrumbore => {
                triangle::intersect_moller_trumbore(self.ray.o, self.ray.d, v, 0.0, tmax)
            }
        };
        match h {
            Some(h) if h.t * self.k < r.tmax => {
                self.hit.t = h.t;
                self.hit.b = h.b;
                h.t * self.k
            }
            _ => f32::INFINITY,
        }
    }

    #[inline(always)]
    fn prefetching(&self) -> bool {
        self.prefetch
    }

    #[inline(always)]
    fn prefetch(&self, first: usize, last: usize) {
        if let Some(d) = self.blas.data.get(first..=last) {
            traverse::prefetch_lines(d);
        }
    }
}

/// Point `p` with error bound `err` carried by `xf`, with the bound of the transform's own
/// rounding added (pbrt-v4's `Transform::operator()(Point3fi)`, affine case).
#[inline]
pub(super) fn transform_point_err(xf: &Affine3A, p: Vec3, err: Vec3) -> (Vec3, Vec3) {
    let m = Mat3::from(xf.matrix3);
    let a = Mat3::from_cols(m.x_axis.abs(), m.y_axis.abs(), m.z_axis.abs());
    let g = gamma(3);
    let e = (a * err) * (1.0 + g) + (a * p.abs() + Vec3::from(xf.translation).abs()) * g;
    (xf.transform_point3(p), e)
}
