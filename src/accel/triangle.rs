//! Ray–triangle intersection: the watertight test of Woop, Benthin and Wald (JCGT 2013), and
//! Möller–Trumbore kept for comparison.
//!
//! Möller–Trumbore computes each edge test with its own rounding, so a ray through a shared
//! edge can miss both triangles (measured: 2–4 leaks per million rays from inside a closed
//! mesh). The watertight test shears the triangle into ray space, where the three edge functions
//! of neighbouring triangles are evaluated on identical inputs, and falls back to f64 when an
//! edge function rounds to exactly zero.

use glam::{DVec3, Vec3};

use crate::simd::Lane;

/// Per-ray constants of the watertight test (Woop et al.): the axis permutation that makes
/// the direction's largest component z (with x, y swapped when it is negative, preserving the
/// winding), and the shear that maps the ray onto the +z axis.
///
/// The shear is applied per vertex as `a[kx] − sx·a[kz]` with scalar arithmetic on the
/// permuted components. This is the same rounding as three dot products with the row vectors
/// `e_kx − sx·e_kz` (the zero terms are exact), but 41 instead of 66 instructions per
/// triangle here: SSE2 has no horizontal dot product.
#[derive(Clone, Copy, Debug)]
pub struct RayShear {
    k: [usize; 3],
    s: [f32; 3],
}

impl RayShear {
    /// Precomputes the shear for direction `d` (need not be unit length, must be non-zero).
    /// Always inlined, as every per-ray function (`crate::simd`): left to the compiler it was
    /// a call compiled without the render loop's CPU features (3 % of a forest render).
    #[inline(always)]
    pub fn new(d: Vec3) -> Self {
        let a = d.abs();
        let kz = if a.x > a.y {
            if a.x > a.z {
                0
            } else {
                2
            }
        } else if a.y > a.z {
            1
        } else {
            2
        };
        let d = d.to_array();
        // The x, y axes for each kz, swapped when d[kz] < 0: a table rather than a branch, as
        // that sign is a coin flip from ray to ray and a mispredicted branch costs ~15 cycles.
        const KXY: [[usize; 2]; 6] = [[1, 2], [2, 1], [2, 0], [0, 2], [0, 1], [1, 0]];
        let [kx, ky] = KXY[kz * 2 + (d[kz] < 0.0) as usize];
        // One division: the shear need not be the correctly rounded quotient, only the same
        // for every triangle the ray is tested against (which is what makes it watertight).
        let inv = 1.0 / d[kz];
        RayShear {
            k: [kx, ky, kz],
            s: [d[kx] * inv, d[ky] * inv, inv],
        }
    }

    /// The ray's constants for [`shear`] in lanes of `L`: the permutation, the origin's
    /// permuted components and the shear, splatted.
    #[inline(always)]
    pub(crate) fn lanes<L: Lane>(&self, o: Vec3) -> ([usize; 3], [L; 3], [L; 3]) {
        // Written out, not `array::map`: that is an ordinary function, compiled without the
        // dispatch copy's target features, and not always inlined.
        let o = o.to_array();
        let [kx, ky, kz] = self.k;
        let s = self.s;
        (
            self.k,
            [L::splat(o[kx]), L::splat(o[ky]), L::splat(o[kz])],
            [L::splat(s[0]), L::splat(s[1]), L::splat(s[2])],
        )
    }
}

/// Ray-space (sheared, origin-relative) coordinates of vertex `p` (`p[axis]`, one value or a
/// lane per triangle), for the ray constants of [`RayShear::lanes`].
#[inline(always)]
pub(crate) fn shear<L: Lane>(k: [usize; 3], o: &[L; 3], s: &[L; 3], p: &[L; 3]) -> [L; 3] {
    let [kx, ky, kz] = k;
    let z = p[kz] - o[2];
    [
        (p[kx] - o[0]) - s[0] * z,
        (p[ky] - o[1]) - s[1] * z,
        s[2] * z,
    ]
}

/// The watertight test up to its division, for the sheared vertices `a`, `b`, `c` of one
/// triangle (`L = f32`) or of eight (`L = F8`): the edge functions, their sum and the distance
/// scaled by it. Every caller takes these values from here, so a triangle tested alone and in
/// a packet gives the same bits.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Edges<L: Lane> {
    pub u: L,
    pub v: L,
    pub w: L,
    pub det: L,
    pub t_scaled: L,
}

impl<L: Lane> Edges<L> {
    #[inline(always)]
    pub fn new(a: [L; 3], b: [L; 3], c: [L; 3]) -> Self {
        Self::from_uvw(
            c[0] * b[1] - c[1] * b[0],
            a[0] * c[1] - a[1] * c[0],
            b[0] * a[1] - b[1] * a[0],
            [a[2], b[2], c[2]],
        )
    }

    /// The sum and scaled distance of edge functions `u`, `v`, `w` (`z`: the vertices'
    /// sheared z).
    #[inline(always)]
    fn from_uvw(u: L, v: L, w: L, z: [L; 3]) -> Self {
        Edges {
            u,
            v,
            w,
            det: u + v + w,
            t_scaled: u * z[0] + v * z[1] + w * z[2],
        }
    }

    /// Lanes where an edge function is exactly zero: their f32 result is not final, the edge
    /// is decided in f64 ([`intersect_watertight`]).
    #[inline(always)]
    pub fn zero(&self) -> L::Mask {
        let z = L::splat(0.0);
        self.u.eq(z) | self.v.eq(z) | self.w.eq(z)
    }

    /// Lanes where the ray crosses the triangle in front of its origin: the edge functions do
    /// not have opposite signs, and t = t_scaled/det > 0 (both of one sign and non-zero; NaN
    /// compares false).
    #[inline(always)]
    pub fn crosses(&self) -> L::Mask {
        let z = L::splat(0.0);
        let neg = self.u.lt(z) | self.v.lt(z) | self.w.lt(z);
        let pos = self.u.gt(z) | self.v.gt(z) | self.w.gt(z);
        let same_sign =
            (self.det.gt(z) & self.t_scaled.gt(z)) | (self.det.lt(z) & self.t_scaled.lt(z));
        !(neg & pos) & same_sign
    }
}

/// The test's last step, on one triangle's values or on eight: the distance, the
/// barycentrics, and whether the distance is in (`tmin`, `tmax`).
#[inline(always)]
pub(crate) fn finish_lanes<L: Lane>(e: &Edges<L>, tmin: L, tmax: L) -> (L, [L; 3], L::Mask) {
    let inv = L::splat(1.0) / e.det;
    let t = e.t_scaled * inv;
    (
        t,
        [e.u * inv, e.v * inv, e.w * inv],
        t.gt(tmin) & t.lt(tmax),
    )
}

/// [`finish_lanes`] on one triangle: the hit if its distance is in (`tmin`, `tmax`).
#[inline(always)]
pub(crate) fn finish(e: Edges<f32>, tmin: f32, tmax: f32) -> Option<TriHit> {
    let (t, b, hit) = finish_lanes(&e, tmin, tmax);
    hit.then_some(TriHit { t, b })
}

/// A hit on a triangle: distance and barycentrics of v0, v1, v2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriHit {
    pub t: f32,
    pub b: [f32; 3],
}

/// Watertight intersection of the ray (`o`, shear of its direction) with triangle `v` in
/// the open interval (`tmin`, `tmax`).
///
/// Always inlined: it runs once per candidate primitive, and the out-of-line call with its
/// `Option<TriHit>` returned through memory cost a fifth of the test.
#[inline(always)]
pub fn intersect_watertight(
    o: Vec3,
    sh: &RayShear,
    v: &[Vec3; 3],
    tmin: f32,
    tmax: f32,
) -> Option<TriHit> {
    let (k, o, s) = sh.lanes::<f32>(o);
    let a = shear(k, &o, &s, &v[0].to_array());
    let b = shear(k, &o, &s, &v[1].to_array());
    let c = shear(k, &o, &s, &v[2].to_array());
    let mut e = Edges::new(a, b, c);
    if e.zero() {
        // An edge function is exactly zero in f32: decide the edge in f64, where the products
        // of f32 values are exact, so both triangles sharing the edge agree.
        let f = |p: f32, q: f32, r: f32, s: f32| (p as f64 * q as f64 - r as f64 * s as f64) as f32;
        e = Edges::from_uvw(
            f(c[0], b[1], c[1], b[0]),
            f(a[0], c[1], a[1], c[0]),
            f(b[0], a[1], b[1], a[0]),
            [a[2], b[2], c[2]],
        );
    }
    if !e.crosses() {
        return None;
    }
    finish(e, tmin, tmax)
}

/// Möller–Trumbore (the textbook test). Not watertight; kept for the stability charts.
#[inline]
pub fn intersect_moller_trumbore(
    o: Vec3,
    d: Vec3,
    v: &[Vec3; 3],
    tmin: f32,
    tmax: f32,
) -> Option<TriHit> {
    let e1 = v[1] - v[0];
    let e2 = v[2] - v[0];
    let p = d.cross(e2);
    let det = e1.dot(p);
    if det.abs() < f32::MIN_POSITIVE {
        return None;
    }
    let inv = 1.0 / det;
    let s = o - v[0];
    let b1 = s.dot(p) * inv;
    if !(0.0..=1.0).contains(&b1) {
        return None;
    }
    let q = s.cross(e1);
    let b2 = d.dot(q) * inv;
    if b2 < 0.0 || b1 + b2 > 1.0 {
        return None;
    }
    let t = e2.dot(q) * inv;
    if !(t > tmin && t < tmax) {
        return None;
    }
    Some(TriHit {
        t,
        b: [1.0 - b1 - b2, b1, b2],
    })
}

/// pbrt-v4's γ(n) = nε/(1 − nε), ε = half an ulp of 1.
#[inline]
pub fn gamma(n: i32) -> f32 {
    let e = f32::EPSILON * 0.5;
    (n as f32 * e) / (1.0 - n as f32 * e)
}

/// The hit point from barycentrics and its absolute floating-point error bound
/// (pbrt-v4: γ(7)·Σ|bᵢ pᵢ|).
#[inline]
pub fn hit_point(v: &[Vec3; 3], b: [f32; 3]) -> (Vec3, Vec3) {
    let p = v[0] * b[0] + v[1] * b[1] + v[2] * b[2];
    let err = ((v[0] * b[0]).abs() + (v[1] * b[1]).abs() + (v[2] * b[2]).abs()) * gamma(7);
    (p, err)
}

/// Exact (f64) reference: does the ray hit the closed triangle? For tests.
pub fn hits_exact(o: Vec3, d: Vec3, v: &[Vec3; 3]) -> bool {
    let o = o.as_dvec3();
    let d = d.as_dvec3();
    let [a, b, c]: [DVec3; 3] = v.map(|p| p.as_dvec3());
    let e1 = b - a;
    let e2 = c - a;
    let p = d.cross(e2);
    let det = e1.dot(p);
    if det == 0.0 {
        return false;
    }
    let s = o - a;
    let u = s.dot(p) / det;
    let q = s.cross(e1);
    let w = d.dot(q) / det;
    u >= 0.0 && w >= 0.0 && u + w <= 1.0 && e2.dot(q) / det > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    const TRI: [Vec3; 3] = [
        Vec3::new(-1.0, -1.0, 0.0),
        Vec3::new(1.0, -1.0, 0.0),
        Vec3::new(0.0, 1.0, 0.0),
    ];

    #[test]
    fn hits_the_middle_with_the_right_distance_and_barycentrics() {
        let o = Vec3::new(0.0, 0.0, 2.0);
        let d = Vec3::new(0.0, 0.0, -1.0);
        let h = intersect_watertight(o, &RayShear::new(d), &TRI, 0.0, f32::INFINITY).unwrap();
        assert!((h.t - 2.0).abs() < 1e-6);
        let (p, _) = hit_point(&TRI, h.b);
        assert!(p.length() < 1e-6);
        assert!((h.b.iter().sum::<f32>() - 1.0).abs() < 1e-6);
        let m = intersect_moller_trumbore(o, d, &TRI, 0.0, f32::INFINITY).unwrap();
        assert!((m.t - h.t).abs() < 1e-6);
    }

    #[test]
    fn misses_outside_and_respects_the_interval() {
        let d = Vec3::new(0.0, 0.0, -1.0);
        let sh = RayShear::new(d);
        assert!(
            intersect_watertight(Vec3::new(2.0, 0.0, 1.0), &sh, &TRI, 0.0, f32::INFINITY).is_none()
        );
        assert!(intersect_watertight(Vec3::new(0.0, 0.0, 1.0), &sh, &TRI, 0.0, 0.5).is_none());
        assert!(
            intersect_watertight(Vec3::new(0.0, 0.0, -1.0), &sh, &TRI, 0.0, f32::INFINITY)
                .is_none()
        );
    }

    #[test]
    fn back_faces_are_hit_too() {
        let o = Vec3::new(0.0, 0.0, -2.0);
        let d = Vec3::new(0.0, 0.0, 1.0);
        assert!(intersect_watertight(o, &RayShear::new(d), &TRI, 0.0, f32::INFINITY).is_some());
    }

    #[test]
    fn rays_parallel_to_the_plane_miss_without_nan() {
        let o = Vec3::new(-5.0, 0.0, 0.0);
        let d = Vec3::new(1.0, 0.0, 0.0);
        let h = intersect_watertight(o, &RayShear::new(d), &TRI, 0.0, f32::INFINITY);
        assert!(h.is_none_or(|h| h.t.is_finite()));
    }

    #[test]
    fn a_ray_through_a_shared_edge_hits_one_of_the_two_triangles() {
        // Two triangles sharing the diagonal of a quad; rays aimed exactly at points of the edge.
        let a = Vec3::new(0.1, 0.2, 0.3);
        let b = Vec3::new(1.3, 0.1, 0.35);
        let c = Vec3::new(1.2, 1.1, 0.2);
        let d = Vec3::new(0.0, 1.3, 0.25);
        let t1 = [a, b, c];
        let t2 = [a, c, d];
        let o = Vec3::new(0.55, 0.61, 3.0);
        let mut misses = 0;
        // Interior points of the edge (its end points round off the quad).
        for i in 1..1000 {
            let s = i as f32 / 1000.0;
            let target = a + (c - a) * s;
            let dir = target - o;
            let sh = RayShear::new(dir);
            let h1 = intersect_watertight(o, &sh, &t1, 0.0, f32::INFINITY);
            let h2 = intersect_watertight(o, &sh, &t2, 0.0, f32::INFINITY);
            if h1.is_none() && h2.is_none() {
                misses += 1;
            }
        }
        assert_eq!(misses, 0);
    }

    #[test]
    fn error_bound_covers_the_exact_point() {
        let v = [
            Vec3::new(1e4, 2e4, 3e4),
            Vec3::new(1e4 + 1.0, 2e4, 3e4),
            Vec3::new(1e4, 2e4 + 1.0, 3e4 + 0.5),
        ];
        let b = [0.2, 0.3, 0.5];
        let (p, err) = hit_point(&v, b);
        let exact = v[0].as_dvec3() * 0.2 + v[1].as_dvec3() * 0.3 + v[2].as_dvec3() * 0.5;
        assert!(((p.as_dvec3() - exact).abs() - err.as_dvec3()).max_element() <= 0.0);
    }
}
