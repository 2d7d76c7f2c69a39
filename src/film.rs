//! The film: per-pixel averages of the camera samples, beauty plus the compositing layers, and
//! the exact per-pixel sums they are divided from.
//!
//! Samples are summed in fixed point (integers), not in floating point: integer addition is
//! associative, so a pixel's sum does not depend on how its sample stream was split — into
//! the render's sample passes, or into farm batches (`--sample-range`) summed by `snell merge`.
//! That is what makes a merged farm render bit-identical to the single-process one.

/// Fractional bits of the wide sums (beauty RGB, depth). An f32 of magnitude ≥ 2^-36 converts
/// exactly; smaller ones are truncated (below 1.5e-11 of absolute radiance).
const WIDE_FRAC: i32 = 60;
/// Largest binary exponent of a wide sample: magnitudes are capped below 2^42 (4.4e12) so that
/// 2^24 samples (the `--spp` limit) cannot overflow an i128, and a merge checks the rest.
const WIDE_MAX_EXP: i32 = 42;
/// Fractional bits of the narrow sums (alpha, albedo, normal: values of order 1).
const NARROW_FRAC: i32 = 32;
/// Narrow samples are capped below 2^6 (albedo above 1 is legal in an MTL): 2^24 samples of
/// 2^38 stay below 2^63.
const NARROW_MAX_EXP: i32 = 6;

/// 2^`e` (an exponent in f64's normal range), exact.
#[inline(always)]
const fn exp2(e: i32) -> f64 {
    f64::from_bits(((e + 1023) as u64) << 52)
}

/// `v` × 2^`frac` as an f64, magnitude capped at the largest f32 below 2^`max_exp`, or 0 if
/// `v` is not finite (callers drop those first). Exact: an f32 is an f64, and a power of two
/// scales it without rounding; converting the result to an integer then truncates toward zero.
/// (A float conversion rather than shifts of the mantissa: fewer instructions for the same
/// integers, on every platform; `docs/design/render-loop.md`.)
#[inline(always)]
fn scaled(v: f32, frac: i32, max_exp: i32) -> f64 {
    if !v.is_finite() {
        return 0.0;
    }
    let cap = f32::from_bits((((max_exp + 127) as u32) << 23) - 1);
    f64::from(v.clamp(-cap, cap)) * exp2(frac)
}

#[inline]
fn wide(v: f32) -> i128 {
    let x = scaled(v, WIDE_FRAC, WIDE_MAX_EXP);
    // Radiance and depth below 2^(63 − WIDE_FRAC) fit a 64-bit conversion (one instruction);
    // the 128-bit one is a library call.
    if x.abs() < exp2(63) {
        x as i64 as i128
    } else {
        x as i128
    }
}

#[inline]
fn narrow(v: f32) -> i64 {
    // |x| < 2^(NARROW_MAX_EXP + NARROW_FRAC) = 2^38.
    scaled(v, NARROW_FRAC, NARROW_MAX_EXP) as i64
}

fn wide_f64(s: i128) -> f64 {
    s as f64 * (-WIDE_FRAC as f64).exp2()
}

fn narrow_f64(s: i64) -> f64 {
    s as f64 * (-NARROW_FRAC as f64).exp2()
}

/// Exact running sums of one pixel's samples, in fixed point.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PixelSums {
    /// Radiance of the samples whose radiance was finite.
    pub rgb: [i128; 3],
    /// Camera distance of the samples that hit.
    pub depth: i128,
    /// Coverage of all samples.
    pub alpha: i64,
    /// Albedo and world-space shading normal of the samples that hit.
    pub albedo: [i64; 3],
    pub normal: [i64; 3],
    /// Samples that hit a surface.
    pub hits: u32,
}

impl PixelSums {
    /// Adds a sample's (finite) radiance.
    #[inline]
    pub fn add_radiance(&mut self, rgb: [f32; 3]) {
        for (s, v) in self.rgb.iter_mut().zip(rgb) {
            *s += wide(v);
        }
    }

    /// Adds a sample's coverage.
    #[inline]
    pub fn add_alpha(&mut self, alpha: f32) {
        self.alpha += narrow(alpha);
    }

    /// Adds the first hit of a sample that hit something. (Always inlined into the render
    /// loop's copies, as the per-ray functions.)
    #[inline(always)]
    pub fn add_hit(&mut self, albedo: [f32; 3], normal: [f32; 3], depth: f32) {
        self.hits += 1;
        for c in 0..3 {
            self.albedo[c] += narrow(albedo[c]);
            self.normal[c] += narrow(normal[c]);
        }
        self.depth += wide(depth);
    }

    /// The sums of both, or `None` if a sum overflows (only a merge of absurdly many samples).
    pub fn checked_add(&self, o: &PixelSums) -> Option<PixelSums> {
        let mut r = PixelSums {
            hits: self.hits.checked_add(o.hits)?,
            depth: self.depth.checked_add(o.depth)?,
            alpha: self.alpha.checked_add(o.alpha)?,
            ..Default::default()
        };
        for c in 0..3 {
            r.rgb[c] = self.rgb[c].checked_add(o.rgb[c])?;
            r.albedo[c] = self.albedo[c].checked_add(o.albedo[c])?;
            r.normal[c] = self.normal[c].checked_add(o.normal[c])?;
        }
        Some(r)
    }
}

/// The light-path passes, Cycles' names, in the order of [`Film::passes`]: per lobe
/// (diffuse, glossy, transmission) the direct light, the indirect light and the colour, then
/// the emission and the environment seen directly. Direct and indirect are divided by the
/// colour, so that Combined = Σ (Dir + Ind) × Col + Emit + Env.
pub const LIGHT_PASSES: [&str; 11] = [
    "DiffDir", "DiffInd", "DiffCol", "GlossDir", "GlossInd", "GlossCol", "TransDir", "TransInd",
    "TransCol", "Emit", "Env",
];

/// Exact running sums of one pixel's light-path passes, in fixed point as [`PixelSums`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PassSums {
    /// The light, by [`PassSums::LIGHT`]'s order: direct and indirect of each lobe, Emit, Env.
    pub light: [[i128; 3]; 8],
    /// The colour of each lobe.
    pub color: [[i64; 3]; 3],
}

impl PassSums {
    /// Where each of [`PassSums::light`]'s sums goes in [`LIGHT_PASSES`].
    pub const LIGHT: [usize; 8] = [0, 1, 3, 4, 6, 7, 9, 10];
    /// Where each of [`PassSums::color`]'s sums goes in [`LIGHT_PASSES`].
    pub const COLOR: [usize; 3] = [2, 5, 8];

    /// Adds a sample's passes: `light` in [`PassSums::LIGHT`]'s order, the lobes' colours.
    /// A sample's light is mostly in one or two of the eight passes: the others are skipped
    /// (converting them cost the emissive room 10 % of its instructions with `--aov light`,
    /// callgrind as in `docs/design/light-passes.md`).
    #[inline]
    pub fn add(&mut self, light: [[f32; 3]; 8], color: [[f32; 3]; 3]) {
        for (s, v) in self.light.iter_mut().zip(light) {
            if v != [0.0; 3] {
                for c in 0..3 {
                    s[c] += wide(v[c]);
                }
            }
        }
        for (s, v) in self.color.iter_mut().zip(color) {
            if v != [0.0; 3] {
                for c in 0..3 {
                    s[c] += narrow(v[c]);
                }
            }
        }
    }

    /// The sums of both, or `None` if a sum overflows.
    pub fn checked_add(&self, o: &PassSums) -> Option<PassSums> {
        let mut r = *self;
        for (a, b) in r.light.iter_mut().zip(&o.light) {
            for c in 0..3 {
                a[c] = a[c].checked_add(b[c])?;
            }
        }
        for (a, b) in r.color.iter_mut().zip(&o.color) {
            for c in 0..3 {
                a[c] = a[c].checked_add(b[c])?;
            }
        }
        Some(r)
    }

    /// The sums as real numbers: light in [`PassSums::LIGHT`]'s order, colours.
    pub fn to_f64(&self) -> ([[f64; 3]; 8], [[f64; 3]; 3]) {
        (
            self.light.map(|v| v.map(wide_f64)),
            self.color.map(|v| v.map(narrow_f64)),
        )
    }
}

/// A pixel's passes ([`LIGHT_PASSES`]' order) from the sums of `n` samples: light in
/// [`PassSums::LIGHT`]'s order, colours. Direct and indirect light are divided by their lobe's
/// colour sum channel by channel, with Cycles' rule where a channel's colour is 0
/// (`safe_divide_even_color`: the mean of the other channels' quotients, or 0).
pub fn resolve_passes(light: [[f64; 3]; 8], color: [[f64; 3]; 3], n: f64) -> [[f32; 3]; 11] {
    let mut out = [[0.0f32; 3]; 11];
    for lobe in 0..3 {
        let col = color[lobe];
        for k in 0..2 {
            out[PassSums::LIGHT[2 * lobe + k]] = divide_even(light[2 * lobe + k], col);
        }
        out[PassSums::COLOR[lobe]] = col.map(|v| (v / n) as f32);
    }
    for k in 6..8 {
        out[PassSums::LIGHT[k]] = light[k].map(|v| (v / n) as f32);
    }
    out
}

/// `a / b` per channel; where b's channel is 0, Cycles' `safe_divide_even_color` fills it from
/// the others' quotients (so that a grey light divided by a colour with a zero channel stays
/// grey), and 0 when all are.
fn divide_even(a: [f64; 3], b: [f64; 3]) -> [f32; 3] {
    let q: Vec<Option<f64>> = (0..3).map(|c| (b[c] != 0.0).then(|| a[c] / b[c])).collect();
    let known: Vec<f64> = q.iter().flatten().copied().collect();
    let fill = if known.is_empty() {
        0.0
    } else {
        known.iter().sum::<f64>() / known.len() as f64
    };
    [0, 1, 2].map(|c| q[c].unwrap_or(fill) as f32)
}

/// What a render was made from besides its size, window and samples, recorded in the EXR
/// header (`snell.seed`, `snell.sampler`, `snell.integrator`, `snell.maxDepth`, `snell.camera`, `snell.scene`)
/// so that `snell merge` can refuse parts of different renders. A field is `None` when its
/// file was written by a snell that did not record it.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Provenance {
    /// `--seed`.
    pub seed: Option<u64>,
    /// `--sampler`'s name (`sobol`, `independent`).
    pub sampler: Option<String>,
    /// The integrator's name (`path`, `whitted`); a string, so that a file naming one this
    /// build does not know still reads.
    pub integrator: Option<String>,
    /// `--max-depth` as resolved (the integrator's default when not given).
    pub max_depth: Option<u32>,
    /// [`crate::fingerprint::camera`] of the camera rendered.
    pub camera: Option<u64>,
    /// [`crate::fingerprint::scene`] of the scene rendered.
    pub scene: Option<u64>,
}

/// A rendered image region with its layers, row-major, top row first.
#[derive(Clone, Debug)]
pub struct Film {
    /// Size of the full image this film is (a part of).
    pub full_width: u32,
    pub full_height: u32,
    /// The rendered region `[x0, y0, x1, y1)` in full-image pixels.
    pub window: [u32; 4],
    /// Samples per pixel actually taken.
    pub spp: u32,
    /// Index of the first sample of the stream this film holds (sample ranges for farms).
    pub first_sample: u32,
    /// The samples per pixel the render was asked for, when it stopped short of them
    /// (interrupted, e.g. a pre-empted farm job); `None` for a complete film. Lets the merge
    /// name a partial part instead of only finding a gap in the sample ranges.
    pub requested_spp: Option<u32>,
    /// Linear RGB + coverage alpha.
    pub beauty: Vec<[f32; 4]>,
    pub albedo: Vec<[f32; 3]>,
    /// World-space shading normal of the first hit (average over samples that hit).
    pub normal: Vec<[f32; 3]>,
    /// Camera distance of the first hit (average over samples that hit), ∞ where none hit.
    pub depth: Vec<f32>,
    /// The exact sums the pixels were divided from, when kept (sample batches for a merge);
    /// empty otherwise.
    pub sums: Vec<PixelSums>,
    /// What the film was rendered from.
    pub provenance: Provenance,
    /// The Cryptomatte types rendered (`--aov crypto_object,crypto_material`), empty when none
    /// were asked for.
    pub mattes: Vec<crate::cryptomatte::Matte>,
    /// The light-path passes ([`LIGHT_PASSES`]), when they were rendered; empty otherwise.
    pub passes: Vec<[[f32; 3]; 11]>,
    /// Their exact sums, when kept with [`Film::sums`].
    pub pass_sums: Vec<PassSums>,
}

impl Film {
    /// An empty (black) film for the window.
    pub fn new(full_width: u32, full_height: u32, window: [u32; 4]) -> Self {
        let n = ((window[2] - window[0]) * (window[3] - window[1])) as usize;
        Film {
            full_width,
            full_height,
            window,
            spp: 0,
            first_sample: 0,
            requested_spp: None,
            beauty: vec![[0.0; 4]; n],
            albedo: vec![[0.0; 3]; n],
            normal: vec![[0.0; 3]; n],
            depth: vec![f32::INFINITY; n],
            sums: Vec::new(),
            provenance: Provenance::default(),
            mattes: Vec::new(),
            passes: Vec::new(),
            pass_sums: Vec::new(),
        }
    }

    /// Sets pixel `idx` (window-relative, row-major) to the averages of `s` over `spp`
    /// samples. The one place sums become pixels, for the render and the merge alike.
    pub fn resolve_pixel(&mut self, idx: usize, s: &PixelSums, spp: u32) {
        let n = spp as f64;
        let [r, g, b] = s.rgb.map(|v| (wide_f64(v) / n) as f32);
        self.beauty[idx] = [r, g, b, (narrow_f64(s.alpha) / n) as f32];
        self.albedo[idx] = s.albedo.map(|v| (narrow_f64(v) / n) as f32);
        self.normal[idx] = glam::DVec3::from_array(s.normal.map(narrow_f64))
            .normalize_or_zero()
            .as_vec3()
            .to_array();
        self.depth[idx] = if s.hits > 0 {
            (wide_f64(s.depth) / s.hits as f64) as f32
        } else {
            f32::INFINITY
        };
    }

    /// Width of the window.
    pub fn width(&self) -> u32 {
        self.window[2] - self.window[0]
    }

    /// Height of the window.
    pub fn height(&self) -> u32 {
        self.window[3] - self.window[1]
    }

    /// Count of non-finite beauty values (a render must have none).
    pub fn nonfinite_count(&self) -> usize {
        self.beauty
            .iter()
            .flatten()
            .filter(|v| !v.is_finite())
            .count()
    }

    /// Mean of the beauty RGB over all pixels.
    pub fn mean_rgb(&self) -> [f64; 3] {
        let mut m = [0.0f64; 3];
        for p in &self.beauty {
            for c in 0..3 {
                m[c] += p[c] as f64;
            }
        }
        let n = self.beauty.len().max(1) as f64;
        m.map(|v| v / n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_point_is_exact_for_ordinary_values() {
        for v in [1.0f32, 0.1, 3.75e-5, 1234.567, -0.5, 1e-10, 65504.0] {
            assert_eq!(wide_f64(wide(v)), v as f64, "{v}");
        }
        for v in [1.0f32, 0.1, -0.3141593, 0.01] {
            assert_eq!(narrow_f64(narrow(v)), v as f64, "{v}");
        }
        // Below 2^-9 the narrow sums keep 2^-32 absolute precision, not every mantissa bit.
        assert!((narrow_f64(narrow(0.001)) - 0.001f32 as f64).abs() < 2f64.powi(-32));
        assert_eq!(wide(f32::NAN), 0);
        assert_eq!(wide(f32::MIN_POSITIVE), 0);
        // Capped, not wrapped.
        assert!(wide(f32::MAX) > 0 && wide(-f32::MAX) < 0);
        assert!(narrow(1e30) > 0);
    }

    /// The conversions against exact integer arithmetic on the f32's mantissa and exponent,
    /// over bit patterns of every exponent and sign, around the 64-bit fast path's edge (8.0)
    /// and the caps.
    #[test]
    fn fixed_point_truncates_toward_zero_and_caps() {
        let exact = |v: f32, frac: i32, max_exp: i32| -> i128 {
            if !v.is_finite() {
                return 0;
            }
            let cap = (1i128 << (max_exp + frac)) - (1i128 << (max_exp + frac - 24));
            let (bits, exp) = (v.to_bits(), ((v.to_bits() >> 23) & 0xff) as i32);
            let mant = ((bits & 0x7f_ffff) | if exp != 0 { 0x80_0000 } else { 0 }) as i128;
            let shift = exp.max(1) - 150 + frac;
            let mag = match shift {
                s if s >= 0 => (mant << s.min(100)).min(cap),
                s if s > -64 => mant >> -s,
                _ => 0,
            };
            if bits >> 31 != 0 {
                -mag
            } else {
                mag
            }
        };
        let mut x = 0x9e37_79b9u32;
        let mut vals: Vec<f32> = (0..200_000)
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 17;
                x ^= x << 5;
                f32::from_bits(x)
            })
            .collect();
        for e in [8.0f32, 64.0, 2f32.powi(42)] {
            vals.extend([e, -e, e.next_down(), e.next_up(), -e.next_down()]);
        }
        for v in vals {
            assert_eq!(wide(v), exact(v, WIDE_FRAC, WIDE_MAX_EXP), "{v:e}");
            assert_eq!(
                narrow(v) as i128,
                exact(v, NARROW_FRAC, NARROW_MAX_EXP),
                "{v:e}"
            );
        }
    }

    #[test]
    fn split_sums_are_identical() {
        let vals: Vec<f32> = (0..1000)
            .map(|i| ((i * 7919) % 1013) as f32 * 0.37e-3 + 1e-7 * i as f32)
            .collect();
        let mut one = PixelSums::default();
        for v in &vals {
            one.add_radiance([*v; 3]);
        }
        let (mut a, mut b) = (PixelSums::default(), PixelSums::default());
        for v in &vals[..333] {
            a.add_radiance([*v; 3]);
        }
        for v in &vals[333..] {
            b.add_radiance([*v; 3]);
        }
        assert_eq!(a.checked_add(&b), Some(one));
    }
}
