//! Random numbers and the warps that turn them into directions and points.
//!
//! Every camera sample owns a [`Sampler`] seeded from (pixel, sample index, seed) alone, as
//! pbrt-v4's samplers are: the image is bit-identical for any thread count, tile order, crop or
//! sample range. The [`Pattern`] says how its numbers are made: independent uniforms, or, by
//! default, Sobol' points stratified per pixel for the dimensions that matter most.

use glam::{Vec2, Vec3};

/// SplitMix64 finaliser: a strong 64-bit mixer for seeding.
#[inline]
fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// A uniform number in [0, 1) from a ray's origin and direction (pbrt-v4's `HashFloat` for
/// alpha tests): the decision whether a ray passes a partly covered surface then needs no
/// number from the sample's stream, whose order stays that of opaque scenes. The ray is random,
/// so the number is too.
#[inline]
pub fn hash_ray(o: Vec3, d: Vec3) -> f32 {
    let bits = |v: Vec3| {
        (v.x.to_bits() as u64) ^ ((v.y.to_bits() as u64) << 21) ^ ((v.z.to_bits() as u64) << 42)
    };
    let h = mix64(bits(o) ^ mix64(bits(d).wrapping_add(0x9e37_79b9_7f4a_7c15)));
    (h >> 40) as f32 * (1.0 / (1u64 << 24) as f32)
}

/// How the random numbers of a camera sample are made.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Pattern {
    /// Independent uniforms (xoshiro128+) in every dimension, as Mitsuba's `independent`
    /// sampler.
    /// Per-pixel sample variances then estimate the error honestly.
    Independent,
    /// The first [`SOBOL_REQUESTS`] requests of a sample (the pixel position and the first
    /// bounce of a path) from Sobol' points, independent uniforms after. Each request's order
    /// of a pixel's samples is shuffled by a hash-based Owen scramble of the sample index
    /// (Burley 2020, as Cycles' default sampler), which decorrelates the requests from each
    /// other and from neighbouring pixels; the points are then randomised by a per-pixel,
    /// per-request digital shift (an XOR). A pixel's first 2ᵐ samples are then a (0, m, 2)-net
    /// in every 2D request: stratified in every grid of 2ᵐ equal cells, so the image converges
    /// faster than with independent samples where the integrand is smooth.
    #[default]
    Sobol,
}

impl Pattern {
    /// The name used by `--sampler` and the EXR header.
    pub fn name(self) -> &'static str {
        match self {
            Pattern::Independent => "independent",
            Pattern::Sobol => "sobol",
        }
    }
}

/// Requests (1D or 2D) of a sample served by Sobol' points under [`Pattern::Sobol`]: the pixel
/// position, then the path tracer's four at the first hit (light choice, point on the light,
/// lobe choice, direction). Each costs a few dozen integer operations more than an independent
/// one. On the bench scenes, the second bounce's four lowered the error at 64 spp by a further
/// 1–4 % only, for about 3 % more time (`docs/design/sampling.md`).
pub const SOBOL_REQUESTS: u32 = 5;

/// The random numbers of one camera sample: a xoshiro128+ stream, preceded under
/// [`Pattern::Sobol`] by scrambled Sobol' points.
///
/// xoshiro128+ (Blackman and Vigna 2018) is the generator its authors give for floating-point
/// numbers: its weak lowest bits are the ones [`unit`] drops. Its step is 32-bit shifts, xors
/// and one add, which vectorise across lanes; PCG32's 64-bit multiply has no AVX2 instruction
/// (`docs/design/sampling.md`).
#[derive(Clone, Debug)]
pub struct Sampler {
    s: [u32; 4],
    /// The sample index with its bits reversed (what the Owen scramble of the index takes).
    index_rev: u32,
    /// Per-pixel key of the next Sobol' request; advanced by a Weyl step per request.
    key: u32,
    /// Sobol' requests left; 0 under [`Pattern::Independent`].
    sobol_left: u32,
}

impl Sampler {
    /// The independent stream of sample `sample` of pixel `pixel` (row-major index in the full
    /// image).
    pub fn new(pixel: u64, sample: u64, seed: u64) -> Self {
        Self::with_pattern(pixel, sample, seed, Pattern::Independent)
    }

    /// Sample `sample` of pixel `pixel` under `pattern`. The xoshiro128+ stream is the same
    /// for both patterns.
    pub fn with_pattern(pixel: u64, sample: u64, seed: u64, pattern: Pattern) -> Self {
        let a = mix64(pixel ^ mix64(seed.wrapping_add(0x9e37_79b9_7f4a_7c15)));
        let b = mix64(sample.wrapping_add(a));
        let c = mix64(b ^ 0x5851_f42d_4c95_7f2d);
        // The all-zero state is xoshiro's one fixed point; a 2⁻¹²⁸ chance, but excluded.
        let lo = if (b | c) == 0 { 1 } else { b as u32 };
        Sampler {
            s: [lo, (b >> 32) as u32, c as u32, (c >> 32) as u32],
            // Sobol' indices are 32-bit: a pixel's 2³² samples would take centuries.
            index_rev: (sample as u32).reverse_bits(),
            key: (a >> 32) as u32,
            sobol_left: match pattern {
                Pattern::Independent => 0,
                Pattern::Sobol => SOBOL_REQUESTS,
            },
        }
    }

    /// This request's point of Sobol' dimension 0 (the shuffled index, bit-reversed) and the
    /// request's key, from which its scrambles' seeds are hashed.
    #[inline(always)]
    fn sobol_request(&mut self) -> (u32, u32) {
        let k = self.key;
        self.key = k.wrapping_add(0x9e37_79b9);
        self.sobol_left -= 1;
        (lk_permute(self.index_rev, hash32(k)), k)
    }

    /// Next 32-bit integer of the stream (its lowest bits are the weakest; see [`Sampler`]).
    #[inline(always)]
    pub fn next_u32(&mut self) -> u32 {
        xoshiro_step(&mut self.s)
    }

    /// Uniform in [0, 1): the next request's number.
    #[inline(always)]
    pub fn next_f32(&mut self) -> f32 {
        if self.sobol_left > 0 {
            let (t, k) = self.sobol_request();
            return unit(t ^ hash32(k ^ 0x68bc_21eb));
        }
        unit(self.next_u32())
    }

    /// Two uniforms in [0, 1)²: the next request's pair.
    #[inline(always)]
    pub fn next_2d(&mut self) -> Vec2 {
        if self.sobol_left > 0 {
            let (t, k) = self.sobol_request();
            let x = t ^ hash32(k ^ 0x68bc_21eb);
            let y = sobol1_of_reversed(t) ^ hash32(k ^ 0x02e5_be93);
            return Vec2::new(unit(x), unit(y));
        }
        let x = unit(self.next_u32());
        Vec2::new(x, unit(self.next_u32()))
    }
}

/// The top 24 bits of `x` as a float in [0, 1).
#[inline(always)]
fn unit(x: u32) -> f32 {
    (x >> 8) as f32 * (1.0 / 16_777_216.0)
}

/// One xoshiro128+ step of state `s`: its output, and `s` advanced.
#[inline(always)]
fn xoshiro_step(s: &mut [u32; 4]) -> u32 {
    let out = s[0].wrapping_add(s[3]);
    let t = s[1] << 9;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = s[3].rotate_left(11);
    out
}

/// A 32-bit integer hash with low bias (Wellons' `lowbias32`): the seeds of the scrambles.
#[inline(always)]
fn hash32(mut x: u32) -> u32 {
    x ^= x >> 16;
    x = x.wrapping_mul(0x7feb_352d);
    x ^= x >> 15;
    x = x.wrapping_mul(0x846c_a68b);
    x ^ (x >> 16)
}

/// A Laine–Karras style permutation: each output bit depends only on the same and lower input
/// bits, so applied to bit-reversed numbers it is a nested uniform (Owen) scramble. The
/// constants are Vegdahl's (2021), which scramble better than Laine and Karras's own.
#[inline(always)]
fn lk_permute(mut x: u32, seed: u32) -> u32 {
    x ^= x.wrapping_mul(0x3d20_adea);
    x = x.wrapping_add(seed);
    x = x.wrapping_mul((seed >> 16) | 1);
    x ^= x.wrapping_mul(0x0552_6c56);
    x ^ x.wrapping_mul(0x53a2_2864)
}

/// Sobol' dimension 1 of the index whose bits reversed are `t`, from four byte tables.
#[inline(always)]
fn sobol1_of_reversed(t: u32) -> u32 {
    let tab = &SOBOL1;
    tab[0][(t & 0xff) as usize]
        ^ tab[1][((t >> 8) & 0xff) as usize]
        ^ tab[2][((t >> 16) & 0xff) as usize]
        ^ tab[3][(t >> 24) as usize]
}

/// `SOBOL1[k][b]`: Sobol' dimension 1 of the index whose reversed bits are `b << 8k`. Bit j of
/// the reversed index is bit 31 − j of the index. Dimension 1's generator (the polynomial
/// x + 1) has the columns vⱼ = vⱼ₋₁ ⊕ (vⱼ₋₁ ≫ 1) from v₀ = 2³¹.
static SOBOL1: [[u32; 256]; 4] = sobol1_tables();

const fn sobol1_tables() -> [[u32; 256]; 4] {
    let mut cols = [0u32; 32];
    let mut v = 1u32 << 31;
    let mut j = 0;
    while j < 32 {
        cols[j] = v;
        v ^= v >> 1;
        j += 1;
    }
    let mut tab = [[0u32; 256]; 4];
    let mut byte = 0;
    while byte < 4 {
        let mut b = 0;
        while b < 256 {
            let mut x = 0u32;
            let mut bit = 0;
            while bit < 8 {
                if b & (1 << bit) != 0 {
                    x ^= cols[31 - (byte * 8 + bit)];
                }
                bit += 1;
            }
            tab[byte][b] = x;
            b += 1;
        }
        byte += 1;
    }
    tab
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
/// It has the concentric map's distribution, but it needs no division and its parts do not
/// depend on each other. (Stratified points keep their strata less distorted through the
/// concentric map: with the first bounce's Sobol' points it lowered mesh-1m's error by 2–7 %
/// at equal spp, `docs/design/sampling.md`.) And it depends on `u` alone: the path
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
    // `q4.round()` for q4 ≥ 0, exactly, as a truncation and a select: `round` can be a call
    // (without SSE4.1, in the portable copy of the loop), around which registers spill.
    let tr = q4.trunc();
    let q = if q4 - tr >= 0.5 { tr + 1.0 } else { tr };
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

/// x ∈ [0, 1) with density ∝ (1 − x)·a + x·b (a, b ≥ 0), by inverting its cdf at `u`:
/// monotone in `u`. The root u(a + b) / (a + √((1 − u)a² + u·b²)) has no cancellation when
/// a ≈ b. Uniform when both are 0.
#[inline]
pub fn linear(u: f32, a: f32, b: f32) -> f32 {
    if !(a + b > 0.0) {
        return u;
    }
    if u == 0.0 && a == 0.0 {
        return 0.0;
    }
    let x = u * (a + b) / (a + ((1.0 - u) * a * a + u * b * b).sqrt());
    x.min(1.0f32.next_down())
}

/// A point of the unit square with density ∝ the bilinear blend of the corner weights `c`
/// ([`bilerp`]'s order; not negative), from `u`: the marginal in y, then x given y, each by
/// [`linear`]. Returns the point and its density ([`bilinear_density`]).
#[inline]
pub fn bilinear(u: Vec2, c: [f32; 4]) -> (Vec2, f32) {
    let y = linear(u.y, c[0] + c[1], c[2] + c[3]);
    let x = linear(u.x, c[0].lerp(c[2], y), c[1].lerp(c[3], y));
    let p = Vec2::new(x, y);
    (p, bilinear_density(c, p))
}

/// The density of [`bilinear`] at `p`: the blend at `p` over the corners' mean (1 if all are
/// 0: uniform).
#[inline]
pub fn bilinear_density(c: [f32; 4], p: Vec2) -> f32 {
    let sum = c[0] + c[1] + c[2] + c[3];
    if !(sum > 0.0) {
        return 1.0;
    }
    4.0 * bilerp(c, p) / sum
}

/// What is blended linearly: texels of textures and environment maps, bilinear weights.
pub trait Lerp: Copy {
    fn lerp(self, other: Self, t: f32) -> Self;
}

impl Lerp for Vec3 {
    #[inline]
    fn lerp(self, other: Self, t: f32) -> Self {
        Vec3::lerp(self, other, t)
    }
}

impl Lerp for f32 {
    #[inline]
    fn lerp(self, other: Self, t: f32) -> Self {
        self + (other - self) * t
    }
}

/// The bilinear blend of the corner values `c` at (0, 0), (1, 0), (0, 1), (1, 1) at `f`:
/// across first, then down (the texture filter's and the environment lookup's order).
#[inline]
pub fn bilerp<T: Lerp>(c: [T; 4], f: Vec2) -> T {
    let top = c[0].lerp(c[1], f.x);
    let bottom = c[2].lerp(c[3], f.x);
    top.lerp(bottom, f.y)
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

    /// The first 2ᵐ samples of `request` (after `request` earlier requests of the path
    /// tracer's kinds) of pixel `pixel` under the Sobol' pattern.
    fn sobol_points(pixel: u64, request: u32, m: u32) -> Vec<Vec2> {
        (0..1u64 << m)
            .map(|i| {
                let mut s = Sampler::with_pattern(pixel, i, 3, Pattern::Sobol);
                for r in 0..request {
                    if r % 2 == 0 {
                        s.next_2d();
                    } else {
                        s.next_f32();
                    }
                }
                s.next_2d()
            })
            .collect()
    }

    #[test]
    fn every_2d_sobol_request_is_a_0_m_2_net() {
        for pixel in [0u64, 1, 77, 1 << 20] {
            for request in [0, 2, 4] {
                for m in [2u32, 5, 8, 10] {
                    let pts = sobol_points(pixel, request, m);
                    // Every grid of 2^a × 2^(m−a) cells holds exactly one point per cell.
                    for a in 0..=m {
                        let mut seen = vec![false; 1 << m];
                        for p in &pts {
                            let cx = (p.x * (1u32 << a) as f32) as usize;
                            let cy = (p.y * (1u32 << (m - a)) as f32) as usize;
                            let cell = (cx << (m - a)) | cy;
                            assert!(!seen[cell], "pixel {pixel} request {request} m {m} a {a}");
                            seen[cell] = true;
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn sobol_dimension_1_matches_its_generator() {
        // Direct: the XOR of the columns vₖ (v₀ = 2³¹, vₖ = vₖ₋₁ ⊕ vₖ₋₁ ≫ 1) for the set
        // bits k of the index: indices 1 to 4 give 1/2, 3/4, 1/4 and 5/8.
        let direct = |mut i: u32| {
            let (mut v, mut x) = (1u32 << 31, 0u32);
            while i != 0 {
                if i & 1 != 0 {
                    x ^= v;
                }
                i >>= 1;
                v ^= v >> 1;
            }
            x
        };
        assert_eq!(
            (1..5).map(direct).collect::<Vec<_>>(),
            [0x8000_0000, 0xc000_0000, 0x4000_0000, 0xa000_0000]
        );
        let mut s = Sampler::new(1, 2, 3);
        for i in (0..4096).chain((0..100_000).map(|_| s.next_u32())) {
            assert_eq!(sobol1_of_reversed(i.reverse_bits()), direct(i), "index {i}");
        }
    }

    #[test]
    fn a_1d_sobol_request_is_stratified_and_later_requests_are_independent() {
        let m = 9u32;
        let mut seen = vec![false; 1 << m];
        for i in 0..1u64 << m {
            let mut s = Sampler::with_pattern(5, i, 0, Pattern::Sobol);
            s.next_2d();
            let u = s.next_f32();
            let cell = (u * (1u32 << m) as f32) as usize;
            assert!(!seen[cell], "two samples in stratum {cell}");
            seen[cell] = true;
        }
        // Requests must not be correlated with each other (they share the sample index), and
        // the independent numbers after the Sobol' requests must be uniform.
        let n = 1u64 << 16;
        let mut sums = [0.0f64; 4];
        for k in 0..n {
            let mut s = Sampler::with_pattern(k >> 6, k & 63, 0, Pattern::Sobol);
            let p = s.next_2d();
            let q = s.next_2d();
            let mut late = 0.0;
            for _ in SOBOL_REQUESTS - 2..SOBOL_REQUESTS + 2 {
                late = s.next_f32();
            }
            let (x, y, z, w) = (p.x - 0.5, p.y - 0.5, q.x - 0.5, late - 0.5);
            sums[0] += (x * z) as f64;
            sums[1] += (y * q.y - 0.5 * y) as f64;
            sums[2] += (x * w) as f64;
            sums[3] += w as f64;
        }
        // Uncorrelated uniforms: each sum's standard deviation is n^½/12 (products) or
        // n^½/√12; allow five of them.
        let sd = (n as f64).sqrt();
        for (i, v) in sums.iter().enumerate() {
            let tol = if i == 3 {
                5.0 * sd / 12f64.sqrt()
            } else {
                5.0 * sd / 12.0
            };
            assert!(v.abs() < tol, "sum {i} = {v}, tolerance {tol}");
        }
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

    #[test]
    fn bilinear_lands_as_often_as_its_density_says() {
        // Corners with a zero, a flat pair and steep ones; an 8 × 8 histogram of a stratified
        // grid of u against the density's integral over each bin (midpoint rule, 8² points).
        for c in [
            [0.1f32, 2.0, 0.5, 3.0],
            [0.0, 0.0, 1.0, 1.0],
            [5.0, 0.0, 0.0, 0.2],
        ] {
            let (n, bins) = (400usize, 8usize);
            let mut hist = vec![0.0f64; bins * bins];
            for b in 0..n {
                for a in 0..n {
                    let u = Vec2::new((a as f32 + 0.5) / n as f32, (b as f32 + 0.5) / n as f32);
                    let (p, d) = bilinear(u, c);
                    assert!(
                        (0.0..1.0).contains(&p.x) && (0.0..1.0).contains(&p.y),
                        "{p}"
                    );
                    assert!((d - bilinear_density(c, p)).abs() < 1e-6);
                    hist[(p.y * bins as f32) as usize * bins + (p.x * bins as f32) as usize] +=
                        1.0 / (n * n) as f64;
                }
            }
            for (k, &got) in hist.iter().enumerate() {
                let (bx, by) = ((k % bins) as f32, (k / bins) as f32);
                let mut want = 0.0f64;
                for j in 0..8 {
                    for i in 0..8 {
                        let p = Vec2::new(
                            (bx + (i as f32 + 0.5) / 8.0) / bins as f32,
                            (by + (j as f32 + 0.5) / 8.0) / bins as f32,
                        );
                        want += bilinear_density(c, p) as f64 / (64 * bins * bins) as f64;
                    }
                }
                assert!((got - want).abs() < 2e-3, "{c:?} bin {k}: {got} vs {want}");
            }
        }
        // Monotone in each coordinate, and the ends map to the ends.
        assert_eq!(linear(0.0, 0.0, 1.0), 0.0);
        assert!(linear(1.0, 1.0, 3.0) > 0.999_999);
        assert!(linear(0.3, 1.0, 1.0) == 0.3);
        let xs: Vec<f32> = (0..=100)
            .map(|i| linear(i as f32 / 100.0, 0.2, 7.0))
            .collect();
        assert!(xs.windows(2).all(|w| w[0] <= w[1]));
    }
}
