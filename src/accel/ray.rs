//! Rays and hits: what a query takes and returns, and how a secondary ray leaves a hit
//! (origin offsets, `docs/design/ray-offsets.md`).

use glam::{Vec2, Vec3};

use super::triangle;

/// A ray with unit direction `d`, valid for t in (0, `tmax`).
#[derive(Clone, Copy, Debug)]
pub struct Ray {
    pub o: Vec3,
    pub d: Vec3,
    pub tmax: f32,
    /// The BVH slot of a triangle this ray leaves and so never hits ([`Ray::NO_SKIP`]: none).
    /// Set by [`Hit::spawn`]: a ray leaving a plane cannot hit it again, but near the plane
    /// the computed t can round to a few 1e-7 even from an origin offset beyond the hit
    /// point's error bound (a floor in y = 0 has error bound 0 in y, so the offset is one
    /// ulp of 0). obvhs's absolute node epsilon used to hide this by culling the flat box of
    /// the triangle left (see `Accel::t_scale`); without it the every-feature Mitsuba
    /// agreement failed (Whitted block z² 270). pbrt-v4 rejects t below a bound δt of its
    /// rounding instead, but δt grows with the triangle's extent along the ray and rejected
    /// true hits: TIR rays in the corner of a 0.2 × 6 glass rod escaped through the adjacent
    /// face (pixels at 0.73 instead of 1).
    pub skip: u32,
    /// When `skip` is an instance's slot: the slot, in its prototype's BVH, of the triangle
    /// this ray leaves (the rest of the instance is tested); [`Ray::NO_SKIP`] otherwise.
    pub skip_inner: u32,
}

impl Ray {
    /// No primitive is skipped.
    pub const NO_SKIP: u32 = u32::MAX;

    /// An unbounded ray.
    pub fn new(o: Vec3, d: Vec3) -> Self {
        Ray {
            o,
            d,
            tmax: f32::INFINITY,
            skip: Self::NO_SKIP,
            skip_inner: Self::NO_SKIP,
        }
    }
}

/// A surface hit.
#[derive(Clone, Copy, Debug)]
pub struct Hit {
    pub t: f32,
    /// The hit point and its absolute floating-point error bound.
    pub p: Vec3,
    pub p_err: Vec3,
    /// The hit point moved onto the smooth surface that the vertex normals imply (Hanika,
    /// Ray Tracing Gems II ch. 4); equals `p` for spheres and flat-shaded triangles. Shadow
    /// rays start here, so coarse smooth meshes show no shadow-terminator staircase.
    pub p_shading: Vec3,
    /// Unit geometric normal by winding (triangles) or outward (spheres); not flipped.
    pub ng: Vec3,
    /// Unit shading normal (interpolated vertex normal), on the same side as `ng`.
    pub ns: Vec3,
    pub uv: Vec2,
    /// Barycentrics (b1, b2) of the hit in the triangle's vertices 1 and 2 (vertex 0 has
    /// 1 − b1 − b2), for attributes the integrator interpolates only when it needs them
    /// (normal-map tangents); zero for spheres.
    pub bary: Vec2,
    pub material: u32,
    /// The ray arrived on the side `ng` points to.
    pub front: bool,
    /// What was hit.
    pub prim: PrimRef,
    /// The BVH slot of what was hit, for [`Ray::skip`] (only for triangles).
    pub(super) slot: u32,
    /// For a triangle of an instance: its slot in the prototype's BVH ([`Ray::skip_inner`]).
    pub(super) inner: u32,
}

/// A primitive of the scene: triangle `index` of mesh `mesh`, or sphere `index` when
/// `mesh == PrimRef::SPHERE`. In an instance (`instance` not [`PrimRef::NONE`]), `mesh`
/// indexes `Scene::prototypes` instead of `Scene::meshes`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PrimRef {
    pub mesh: u32,
    pub index: u32,
    /// The instance hit (`Scene::instances`), or [`PrimRef::NONE`].
    pub instance: u32,
}

impl PrimRef {
    pub const SPHERE: u32 = u32::MAX;
    /// No instance: a world-space mesh or a sphere.
    pub const NONE: u32 = u32::MAX;

    /// Whether this is a triangle of an instance.
    #[inline]
    pub fn in_instance(&self) -> bool {
        self.instance != Self::NONE
    }
}

/// How secondary-ray origins leave the surface.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum RayOffset {
    /// Along the geometric normal by the floating-point error bound of the hit point, then one
    /// ulp outward (pbrt-v4 `OffsetRayOrigin`): correct at any scene scale.
    #[default]
    ErrorBounds,
    /// The textbook fixed ε·n, kept for the stability charts.
    Fixed(f32),
}

/// The origin for a ray leaving `p` (error bound `err`, unit geometric normal `ng`) in direction
/// `w`: pushed to the side of the surface `w` points to.
#[inline(always)]
pub fn offset_origin(p: Vec3, err: Vec3, ng: Vec3, w: Vec3, mode: RayOffset) -> Vec3 {
    let n = if w.dot(ng) < 0.0 { -ng } else { ng };
    match mode {
        RayOffset::Fixed(eps) => p + n * eps,
        RayOffset::ErrorBounds => {
            let d = ng.abs().dot(err);
            let po = p + n * d;
            // Round away from p: the addition itself may have rounded back towards the surface.
            Vec3::new(
                ulp_step(po.x, n.x),
                ulp_step(po.y, n.y),
                ulp_step(po.z, n.z),
            )
        }
    }
}

/// `x` moved one ulp in the direction of the sign of `dir` (`next_up`/`next_down`; unchanged
/// for `dir == 0` and for non-finite `x`), on the bits: a third of the instructions of the
/// std functions' general case, and this runs three times per spawned ray.
#[inline(always)]
fn ulp_step(x: f32, dir: f32) -> f32 {
    // Selects rather than branches: the signs differ from ray to ray, and a mispredicted
    // branch costs more than computing every case.
    let bits = x.to_bits();
    // Same sign: the magnitude grows (bits + 1); opposite: it shrinks towards zero.
    let stepped = f32::from_bits(if (x > 0.0) == (dir > 0.0) {
        bits.wrapping_add(1)
    } else {
        bits.wrapping_sub(1)
    });
    let moved = if x == 0.0 {
        f32::from_bits(1).copysign(dir)
    } else {
        stepped
    };
    if dir == 0.0 || !x.is_finite() {
        x
    } else {
        moved
    }
}

impl Hit {
    /// A ray leaving this hit in unit direction `w`.
    #[inline(always)]
    pub fn spawn(&self, w: Vec3, mode: RayOffset) -> Ray {
        Ray {
            skip: self.skip(mode),
            skip_inner: self.inner,
            ..Ray::new(offset_origin(self.p, self.p_err, self.ng, w, mode), w)
        }
    }

    /// The slot a ray spawned here skips: the triangle it leaves, except for the textbook
    /// fixed offset (kept pure for the stability charts).
    #[inline]
    fn skip(&self, mode: RayOffset) -> u32 {
        match mode {
            RayOffset::ErrorBounds => self.slot,
            RayOffset::Fixed(_) => Ray::NO_SKIP,
        }
    }

    /// A shadow ray from this hit towards point `target`, stopping short of it by the relative
    /// amount `1e-4` (the target may itself be a surface with its own error).
    #[inline(always)]
    pub fn spawn_to(&self, target: Vec3, mode: RayOffset) -> Option<(Ray, f32)> {
        let (o, _) = self.shadow_origin(target, mode);
        self.ray_to(o, target, mode)
    }

    /// [`Hit::spawn_to`] for a light sample whose unit direction `wi` from `p` to `target` is
    /// known. When the ray starts at `p` (no shading-point lift) with the error-bound offset,
    /// its origin is within a few ulps of `p`, so it keeps `wi` and measures the distance
    /// along it with a dot product: the square root and the division of a new direction were
    /// on the shadow ray's serial chain.
    #[inline(always)]
    pub fn spawn_towards(&self, target: Vec3, wi: Vec3, mode: RayOffset) -> Option<Ray> {
        let (o, lifted) = self.shadow_origin(target, mode);
        if lifted || mode != RayOffset::ErrorBounds {
            return self.ray_to(o, target, mode).map(|(r, _)| r);
        }
        let dist = (target - o).dot(wi);
        if !(dist > 0.0) || !dist.is_finite() {
            return None;
        }
        Some(Ray {
            o,
            d: wi,
            tmax: dist * (1.0 - 1e-4),
            skip: self.skip(mode),
            skip_inner: self.inner,
        })
    }

    /// The origin of a shadow ray towards `target`, and whether it was lifted off `p` onto
    /// the smooth surface.
    #[inline(always)]
    fn shadow_origin(&self, target: Vec3, mode: RayOffset) -> (Vec3, bool) {
        let w = target - self.p;
        // From the front, towards the outside, start on the smooth surface (see `p_shading`).
        let base = if self.front && w.dot(self.ng) > 0.0 {
            self.p_shading
        } else {
            self.p
        };
        let err = self.p_err + (base - self.p).abs() * triangle::gamma(3);
        (offset_origin(base, err, self.ng, w, mode), base != self.p)
    }

    /// The ray from `o` to `target`, stopping short by `1e-4` of the distance.
    #[inline(always)]
    fn ray_to(&self, o: Vec3, target: Vec3, mode: RayOffset) -> Option<(Ray, f32)> {
        let v = target - o;
        let dist = v.length();
        if !(dist > 0.0) || !dist.is_finite() {
            return None;
        }
        // One division for the three components (the direction's last-bit rounding is free).
        let d = v * (1.0 / dist);
        Some((
            Ray {
                o,
                d,
                tmax: dist * (1.0 - 1e-4),
                // The origin is on the side of w (lifted on the front for p_shading), so
                // this ray cannot cross the plane of the triangle it leaves either.
                skip: self.skip(mode),
                skip_inner: self.inner,
            },
            dist,
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accel::triangle::RayShear;

    #[test]
    fn ulp_step_is_next_up_and_next_down() {
        let xs = [
            0.0f32,
            -0.0,
            1.0,
            -1.0,
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
            f32::from_bits(1),
            -f32::from_bits(1),
            f32::MAX,
            -f32::MAX,
            3.5e-20,
            -7.25e12,
        ];
        for x in xs {
            assert_eq!(ulp_step(x, 1.0).to_bits(), x.next_up().to_bits(), "{x} up");
            assert_eq!(
                ulp_step(x, -0.5).to_bits(),
                x.next_down().to_bits(),
                "{x} down"
            );
            assert_eq!(ulp_step(x, 0.0).to_bits(), x.to_bits());
        }
        assert!(ulp_step(f32::NAN, 1.0).is_nan());
        // Unlike next_down(inf) = MAX: an origin at infinity is not moved.
        assert_eq!(ulp_step(f32::INFINITY, -1.0), f32::INFINITY);
    }

    #[test]
    fn offset_origin_leaves_the_surface_at_any_scale() {
        for scale in [1e-4f32, 1.0, 1e5] {
            let v = [
                Vec3::new(0.0, 0.0, 0.0) * scale + Vec3::splat(1e5 * (scale > 1.0) as i32 as f32),
                Vec3::new(1.0, 0.0, 0.2) * scale + Vec3::splat(1e5 * (scale > 1.0) as i32 as f32),
                Vec3::new(0.0, 1.0, 0.1) * scale + Vec3::splat(1e5 * (scale > 1.0) as i32 as f32),
            ];
            let (p, err) = triangle::hit_point(&v, [0.3, 0.3, 0.4]);
            let ng = (v[1] - v[0]).cross(v[2] - v[0]).normalize();
            for w in [ng, -ng, (ng + Vec3::X).normalize()] {
                let o = offset_origin(p, err, ng, w, RayOffset::ErrorBounds);
                let sh = RayShear::new(w);
                assert!(
                    triangle::intersect_watertight(o, &sh, &v, 0.0, f32::INFINITY).is_none(),
                    "scale {scale}"
                );
            }
        }
    }
}
