//! Random numbers and the warps that turn them into directions and points.
//!
//! Every camera sample owns a [`Sampler`] seeded from (pixel, sample index, seed) alone, as
//! pbrt-v4's `IndependentSampler` does: the image is bit-identical for any thread count, tile
//! order, crop or sample range.

use glam::{Vec2, Vec3};

/// SplitMix64 finaliser: a strong 64-bit mixer for seeding.
#[inline]
fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// A PCG32 stream for one camera sample.
#[derive(Clone, Debug)]
pub struct Sampler {
    state: u64,
    inc: u64,
}

impl Sampler {
    /// The stream of sample `sample` of pixel `pixel` (row-major index in the full image).
    pub fn new(pixel: u64, sample: u64, seed: u64) -> Self {
        let a = mix64(pixel ^ mix64(seed.wrapping_add(0x9e37_79b9_7f4a_7c15)));
        let b = mix64(sample.wrapping_add(a));
        let mut s = Sampler {
            state: 0,
            inc: (mix64(a ^ 0x5851_f42d_4c95_7f2d) << 1) | 1,
        };
        s.next_u32();
        s.state = s.state.wrapping_add(b);
        s.next_u32();
        s
    }

    /// Next uniform 32-bit integer.
    #[inline]
    pub fn next_u32(&mut self) -> u32 {
        let old = self.state;
        self.state = old
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(self.inc);
        let xorshifted = (((old >> 18) ^ old) >> 27) as u32;
        let rot = (old >> 59) as u32;
        xorshifted.rotate_right(rot)
    }

    /// Uniform in [0, 1).
    #[inline]
    pub fn next_f32(&mut self) -> f32 {
        (self.next_u32() >> 8) as f32 * (1.0 / 16_777_216.0)
    }

    /// Two uniforms in [0, 1)².
    #[inline]
    pub fn next_2d(&mut self) -> Vec2 {
        Vec2::new(self.next_f32(), self.next_f32())
    }
}

/// An orthonormal basis (t, b) completing the unit vector `n` (Duff et al. 2017).
#[inline]
pub fn basis(n: Vec3) -> (Vec3, Vec3) {
    let sign = 1f32.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    (
        Vec3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x),
        Vec3::new(b, sign + n.y * n.y * a, -n.y),
    )
}

/// Cosine-weighted direction on the hemisphere around unit `n`; pdf = cosθ/π.
#[inline]
pub fn cosine_hemisphere(n: Vec3, u: Vec2) -> Vec3 {
    to_world(n, cosine_local(u))
}

/// Cosine-weighted direction on the hemisphere around +z; pdf = z/π.
///
/// Malley's method with the polar map of the disk: radius √u₀, angle 2πu₁, height √(1 − u₀).
/// With independent samples it has the concentric map's distribution, but it needs no
/// division and its parts do not depend on each other, and it depends on `u` alone: the path
/// tracer computes it before the intersection that gives the normal, so that its square roots
/// and sine and cosine overlap the intersection instead of lengthening the path's serial
/// chain. The result is unit length to a few ulp (r² + z² = 1 by construction), so it is not
/// normalised again.
#[inline]
pub fn cosine_local(u: Vec2) -> Vec3 {
    let r = u.x.sqrt();
    let (s, c) = sin_cos_turn(u.y);
    Vec3::new(r * c, r * s, (1.0 - u.x).sqrt())
}

/// sin and cos of the angle 2π`t` for `t` in [0, 1], within 4e-7: the nearest quarter turn
/// is exact (`4t` rounded), the rest is at most an eighth of a turn, where short Taylor
/// polynomials suffice. Inline arithmetic and selects: glibc's `sincosf` is a call, around
/// which the render loop spills its vector registers, and it reduces arbitrary arguments.
#[inline]
pub fn sin_cos_turn(t: f32) -> (f32, f32) {
    let q4 = t * 4.0;
    let q = q4.round();
    let x = (q4 - q) * std::f32::consts::FRAC_PI_2;
    let x2 = x * x;
    let s = x * (1.0 + x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0))));
    let c = 1.0 + x2 * (-0.5 + x2 * (1.0 / 24.0 + x2 * (-1.0 / 720.0 + x2 * (1.0 / 40320.0))));
    // Rotate by q quarter turns: (s, c) → (c, −s) → (−s, −c) → (−c, s).
    let q = q as i32;
    let (a, b) = if q & 1 != 0 { (c, s) } else { (s, c) };
    let sin = if q & 2 != 0 { -a } else { a };
    let cos = if (q + 1) & 2 != 0 { -b } else { b };
    (sin, cos)
}

/// The local direction `w` (z along unit `n`) in world space.
#[inline]
pub fn to_world(n: Vec3, w: Vec3) -> Vec3 {
    let (t, b) = basis(n);
    t * w.x + b * w.y + n * w.z
}

/// Uniform point on the unit disk (Shirley–Chiu concentric map).
#[inline]
pub fn concentric_disk(u: Vec2) -> Vec2 {
    let o = u * 2.0 - Vec2::ONE;
    if o.x == 0.0 && o.y == 0.0 {
        return Vec2::ZERO;
    }
    let (r, theta) = if o.x.abs() > o.y.abs() {
        (o.x, std::f32::consts::FRAC_PI_4 * (o.y / o.x))
    } else {
        (
            o.y,
            std::f32::consts::FRAC_PI_2 - std::f32::consts::FRAC_PI_4 * (o.x / o.y),
        )
    };
    Vec2::new(theta.cos(), theta.sin()) * r
}

/// Uniform barycentrics (b1, b2) on a triangle (b0 = 1 − b1 − b2).
#[inline]
pub fn uniform_triangle(u: Vec2) -> (f32, f32) {
    let su = u.x.sqrt();
    (1.0 - su, u.y * su)
}

/// Uniform direction on the unit sphere.
#[inline]
pub fn uniform_sphere(u: Vec2) -> Vec3 {
    let z = 1.0 - 2.0 * u.x;
    let r = (1.0 - z * z).max(0.0).sqrt();
    let phi = 2.0 * std::f32::consts::PI * u.y;
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// Uniform direction in the cone of half-angle acos(`cos_max`) around unit `axis`;
/// pdf = 1 / (2π (1 − cos_max)).
#[inline]
pub fn uniform_cone(axis: Vec3, cos_max: f32, u: Vec2) -> Vec3 {
    let cos_t = 1.0 - u.x * (1.0 - cos_max);
    let sin_t = (1.0 - cos_t * cos_t).max(0.0).sqrt();
    let phi = 2.0 * std::f32::consts::PI * u.y;
    let (t, b) = basis(axis);
    (t * (sin_t * phi.cos()) + b * (sin_t * phi.sin()) + axis * cos_t).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_depend_only_on_their_key() {
        let a: Vec<u32> = (0..4)
            .map(|_| 0)
            .scan(Sampler::new(5, 7, 1), |s, _| Some(s.next_u32()))
            .collect();
        let b: Vec<u32> = (0..4)
            .map(|_| 0)
            .scan(Sampler::new(5, 7, 1), |s, _| Some(s.next_u32()))
            .collect();
        let c: Vec<u32> = (0..4)
            .map(|_| 0)
            .scan(Sampler::new(5, 8, 1), |s, _| Some(s.next_u32()))
            .collect();
        assert_eq!(a, b);
        assert_ne!(a, c);
    }

    #[test]
    fn uniforms_are_in_range_with_the_right_mean() {
        let mut s = Sampler::new(1, 2, 3);
        let n = 100_000;
        let mut sum = 0.0f64;
        for _ in 0..n {
            let x = s.next_f32();
            assert!((0.0..1.0).contains(&x));
            sum += x as f64;
        }
        assert!((sum / n as f64 - 0.5).abs() < 0.005);
    }

    #[test]
    fn basis_is_orthonormal() {
        for n in [
            Vec3::Z,
            -Vec3::Z,
            Vec3::new(0.3, -0.5, 0.8).normalize(),
            Vec3::X,
        ] {
            let (t, b) = basis(n);
            assert!(t.dot(b).abs() < 1e-6 && t.dot(n).abs() < 1e-6 && b.dot(n).abs() < 1e-6);
            assert!((t.length() - 1.0).abs() < 1e-6 && (b.length() - 1.0).abs() < 1e-6);
        }
    }

    #[test]
    fn sin_cos_turn_is_within_4e7_of_the_f64_functions() {
        let mut worst = 0.0f64;
        for i in 0..=1_000_000u32 {
            let t = i as f32 / 1_000_000.0;
            let (s, c) = sin_cos_turn(t);
            let a = std::f64::consts::TAU * t as f64;
            worst = worst
                .max((s as f64 - a.sin()).abs())
                .max((c as f64 - a.cos()).abs());
        }
        assert!(worst < 4e-7, "worst error {worst:e}");
    }

    #[test]
    fn cosine_hemisphere_has_mean_cosine_two_thirds() {
        let mut s = Sampler::new(0, 0, 0);
        let n = Vec3::new(0.0, 1.0, 0.0);
        let mut sum = 0.0;
        for _ in 0..100_000 {
            let d = cosine_hemisphere(n, s.next_2d());
            assert!(d.dot(n) >= 0.0);
            assert!((d.length() - 1.0).abs() < 1e-6, "{d} is not unit length");
            sum += d.dot(n) as f64;
        }
        assert!((sum / 100_000.0 - 2.0 / 3.0).abs() < 0.005);
    }
}
