//! Emissive spheres, sampled uniformly in the cone they subtend from the shading point.

use glam::{Vec2, Vec3};

use crate::sampling::{uniform_cone, uniform_sphere};

/// A point on the sphere visible from `p` (uniform in the cone it subtends; uniform on the
/// surface when `p` is inside) and its outward normal.
pub(super) fn sample_sphere(p: Vec3, c: Vec3, r: f32, u: Vec2) -> (Vec3, Vec3) {
    let dc2 = (c - p).length_squared();
    if dc2 <= r * r * 1.0001 {
        let n = uniform_sphere(u);
        return (c + n * r, n);
    }
    let dc = dc2.sqrt();
    let axis = (c - p) / dc;
    let sin_max = r / dc;
    let cos_max = (1.0 - sin_max * sin_max).max(0.0).sqrt();
    let w = uniform_cone(axis, cos_max, u);
    // Nearest intersection of the sampled direction with the sphere.
    let t = crate::accel::sphere::intersect(p, w, c, r, 0.0, f32::INFINITY).unwrap_or(dc - r);
    let q = p + w * t;
    let n = (q - c).normalize_or(-axis);
    (c + n * r, n)
}

/// The solid-angle pdf of [`sample_sphere`] for the point `q` (normal `n`) seen from `p`.
pub(super) fn sphere_pdf(p: Vec3, c: Vec3, r: f32, q: Vec3, n: Vec3) -> f32 {
    let dc2 = (c - p).length_squared();
    if dc2 <= r * r * 1.0001 {
        let d = q - p;
        let cos_l = d.normalize_or_zero().dot(n).abs();
        if cos_l <= 0.0 {
            return 0.0;
        }
        return d.length_squared() / (cos_l * 4.0 * std::f32::consts::PI * r * r);
    }
    let sin2 = r * r / dc2;
    let cos_max = (1.0 - sin2).max(0.0).sqrt();
    // 1 − cos_max loses digits for far spheres: use sin²/(1 + cos) instead.
    let one_minus = sin2 / (1.0 + cos_max);
    1.0 / (2.0 * std::f32::consts::PI * one_minus)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_sampling_pdf_integrates_to_one_over_the_cone() {
        // Monte Carlo estimate of the subtended solid angle = E[1/pdf].
        let (p, c, r) = (Vec3::ZERO, Vec3::new(0.0, 0.0, -4.0), 1.0);
        let mut s = crate::sampling::Sampler::new(0, 0, 9);
        let mut acc = 0.0;
        let n = 20_000;
        for _ in 0..n {
            let (q, nn) = sample_sphere(p, c, r, s.next_2d());
            assert!(((q - c).length() - r).abs() < 1e-5);
            acc += 1.0 / sphere_pdf(p, c, r, q, nn) as f64;
        }
        let expect = 2.0 * std::f64::consts::PI * (1.0 - (1.0f64 - 1.0 / 16.0).sqrt());
        assert!((acc / n as f64 - expect).abs() < 1e-3 * expect);
    }
}
