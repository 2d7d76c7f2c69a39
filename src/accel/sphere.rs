//! Ray–sphere intersection with the numerically stable quadratic (Ray Tracing Gems, ch. 7).
//!
//! The textbook discriminant b² − 4ac cancels catastrophically when the sphere is small against
//! its distance; computing it from the ray's perpendicular distance to the centre does not, and
//! the near root is taken from c/q so that neither root is the difference of close numbers.

use glam::Vec3;

use super::triangle::gamma;

/// The nearest root of the ray (`o`, unit `d`) with the sphere in (`tmin`, `tmax`).
#[inline]
pub fn intersect(o: Vec3, d: Vec3, center: Vec3, radius: f32, tmin: f32, tmax: f32) -> Option<f32> {
    let f = o - center;
    let b = -f.dot(d);
    let l = f + d * b;
    let r2 = radius * radius;
    let disc = r2 - l.length_squared();
    if disc < 0.0 {
        return None;
    }
    let c = f.length_squared() - r2;
    let q = b + disc.sqrt().copysign(b);
    let (mut t0, mut t1) = if q == 0.0 { (0.0, 0.0) } else { (c / q, q) };
    if t0 > t1 {
        std::mem::swap(&mut t0, &mut t1);
    }
    if t0 > tmin && t0 < tmax {
        Some(t0)
    } else if t1 > tmin && t1 < tmax {
        Some(t1)
    } else {
        None
    }
}

/// The textbook quadratic, for the stability comparison only.
pub fn intersect_naive(
    o: Vec3,
    d: Vec3,
    center: Vec3,
    radius: f32,
    tmin: f32,
    tmax: f32,
) -> Option<f32> {
    let f = o - center;
    let b = 2.0 * f.dot(d);
    let c = f.length_squared() - radius * radius;
    let disc = b * b - 4.0 * c;
    if disc < 0.0 {
        return None;
    }
    let s = disc.sqrt();
    [(-b - s) * 0.5, (-b + s) * 0.5]
        .into_iter()
        .find(|t| *t > tmin && *t < tmax)
}

/// The hit point re-projected onto the sphere, its outward unit normal and the error bound of
/// the point (pbrt-v4: γ(5) of the magnitude, plus the centre's share).
#[inline]
pub fn hit_point(o: Vec3, d: Vec3, t: f32, center: Vec3, radius: f32) -> (Vec3, Vec3, Vec3) {
    let raw = o + d * t - center;
    let n = raw.try_normalize().unwrap_or(Vec3::Z);
    let local = n * radius;
    let p = center + local;
    let err = (local.abs() + center.abs()) * gamma(5) + p.abs() * gamma(1);
    (p, n, err)
}

/// Whether slot data holds a sphere (marked by NaN where a triangle has its third vertex;
/// `Accel::build_with` never stores a non-finite triangle).
#[inline(always)]
pub(crate) fn is_sphere(v: &[Vec3; 3]) -> bool {
    v[2].x.is_nan()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hits_front_and_back() {
        let c = Vec3::new(0.0, 0.0, -5.0);
        let t = intersect(Vec3::ZERO, -Vec3::Z, c, 1.0, 0.0, f32::INFINITY).unwrap();
        assert!((t - 4.0).abs() < 1e-6);
        let t = intersect(c, -Vec3::Z, c, 1.0, 0.0, f32::INFINITY).unwrap();
        assert!((t - 1.0).abs() < 1e-6);
        assert!(intersect(Vec3::ZERO, Vec3::Z, c, 1.0, 0.0, f32::INFINITY).is_none());
        assert!(intersect(
            Vec3::new(2.0, 0.0, 0.0),
            -Vec3::Z,
            c,
            1.0,
            0.0,
            f32::INFINITY
        )
        .is_none());
    }

    #[test]
    fn a_tiny_far_sphere_is_hit_where_the_textbook_quadratic_fails() {
        // Radius 1e-3 at distance 1e4: b² − 4ac loses every digit of r² in f32.
        let c = Vec3::new(0.0, 0.0, -1e4);
        let r = 1e-3;
        let o = Vec3::new(0.0, 0.0, 0.0);
        let d = Vec3::new(0.0, 0.5e-7, -1.0).normalize();
        let t = intersect(o, d, c, r, 0.0, f32::INFINITY).expect("stable test hits");
        // Within a few ulps of 1e4 (the exact root is 1e4 − r·cos, r ≪ ulp).
        assert!((t - 1e4).abs() < 4e-3, "t = {t}");
    }

    #[test]
    fn hit_point_lies_on_the_sphere_within_its_error_bound() {
        let c = Vec3::new(1e3, -2e3, 5e2);
        let r = 3.0;
        let o = c + Vec3::new(10.0, 1.0, 2.0);
        let d = (c - o).normalize();
        let t = intersect(o, d, c, r, 0.0, f32::INFINITY).unwrap();
        let (p, n, err) = hit_point(o, d, t, c, r);
        let exact = c.as_dvec3() + n.as_dvec3().normalize() * r as f64;
        assert!(((p.as_dvec3() - exact).abs() - err.as_dvec3()).max_element() <= 0.0);
    }
}
