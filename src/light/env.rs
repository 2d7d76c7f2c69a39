//! Importance sampling of the environment map: a piecewise-constant 2D distribution over the
//! map's texel cells, proportional to the mean luminance of the bilinear lookup over each cell
//! × sin θ (the solid angle a cell spans), built once per render. Rows are picked by their
//! marginal, then a cell within the row; the point inside the cell is uniform in (u, v).
//!
//! The lookup interpolates between texel centres, so a cell's radiance also draws on its eight
//! neighbours: weighing cells by their own texel alone gives the half-texel rim around a sun
//! zero pdf and leaves it to BSDF samples (fireflies on diffuse surfaces: 3 % block noise
//! where Mitsuba, whose sampling follows its bilinear lookup, has 1 %, at 256 spp in
//! `tests/mitsuba_env.rs`).
//!
//! A constant environment is sampled uniformly over the sphere.

use glam::{Vec2, Vec3};

use crate::scene::environment::{EnvMap, Environment};

/// The distribution for one environment.
pub enum EnvSampler {
    Constant,
    Map(MapDistribution),
}

/// Row marginal and per-row conditional cdfs of a map.
pub struct MapDistribution {
    width: usize,
    height: usize,
    /// Cumulative row weights, normalised: `row_cdf[j]` is P(row ≤ j).
    row_cdf: Vec<f32>,
    /// Cumulative texel weights within each row, normalised per row (`width` per row).
    col_cdf: Vec<f32>,
    /// The texel pdf in (u, v) space, `width × height` (sums to width·height over the map).
    pdf_uv: Vec<f32>,
}

impl EnvSampler {
    pub fn new(env: &Environment) -> EnvSampler {
        match env {
            Environment::Constant(_) => EnvSampler::Constant,
            Environment::Map(m) => EnvSampler::Map(MapDistribution::new(m)),
        }
    }

    /// Bytes the sampling tables take (none for a constant).
    pub fn memory_bytes(&self) -> usize {
        match self {
            EnvSampler::Constant => 0,
            EnvSampler::Map(d) => d.memory_bytes(),
        }
    }

    /// A direction towards the environment and its solid-angle pdf.
    #[inline]
    pub fn sample(&self, env: &Environment, u: Vec2) -> Option<(Vec3, f32)> {
        match (self, env) {
            (EnvSampler::Map(d), Environment::Map(m)) => d.sample(m, u),
            _ => Some((
                crate::sampling::uniform_sphere(u),
                0.25 * std::f32::consts::FRAC_1_PI,
            )),
        }
    }

    /// The solid-angle pdf of sampling direction `d`.
    #[inline]
    pub fn pdf(&self, env: &Environment, d: Vec3) -> f32 {
        match (self, env) {
            (EnvSampler::Map(dist), Environment::Map(m)) => dist.pdf(m, d),
            _ => 0.25 * std::f32::consts::FRAC_1_PI,
        }
    }
}

/// Luminance weights (Rec. 709), as the distribution weighs texels.
fn luminance(c: Vec3) -> f32 {
    c.dot(Vec3::new(0.2126, 0.7152, 0.0722))
}

/// Weights of the texels before, at and after a cell along one axis in the mean of the
/// bilinear lookup over that cell (∫ of the tent between neighbouring texel centres).
const CELL_MEAN: [f32; 3] = [0.125, 0.75, 0.125];

/// The mean luminance of [`EnvMap::lookup`] over each texel's cell (u wraps, v clamps, as
/// the lookup does), written into `out` (w × h). Separable: across each row into `out`, then
/// down the columns keeping two unfiltered rows, so that a large map costs no second table.
fn cell_luminance(m: &EnvMap, out: &mut [f32]) {
    let (w, h) = (m.width as usize, m.height as usize);
    for j in 0..h {
        let texel = |i: usize| luminance(m.texels[j * w + i % w]);
        for i in 0..w {
            out[j * w + i] = (0..3).map(|a| CELL_MEAN[a] * texel(i + w + a - 1)).sum();
        }
    }
    // Unfiltered rows j − 1 (clamped) and j.
    let mut above = out[..w].to_vec();
    let mut here = vec![0.0f32; w];
    for j in 0..h {
        here.copy_from_slice(&out[j * w..(j + 1) * w]);
        for i in 0..w {
            let below = if j + 1 < h {
                out[(j + 1) * w + i]
            } else {
                here[i]
            };
            out[j * w + i] =
                CELL_MEAN[0] * above[i] + CELL_MEAN[1] * here[i] + CELL_MEAN[2] * below;
        }
        std::mem::swap(&mut above, &mut here);
    }
}

impl MapDistribution {
    fn new(m: &EnvMap) -> MapDistribution {
        let (w, h) = (m.width as usize, m.height as usize);
        // Cell luminances first; turned into the pdf below.
        let mut pdf_uv = vec![0.0f32; w * h];
        cell_luminance(m, &mut pdf_uv);
        let mut col_cdf = vec![0.0f32; w * h];
        let mut row_weight = vec![0.0f64; h];
        for j in 0..h {
            let sin_theta = (((j as f64 + 0.5) / h as f64) * std::f64::consts::PI).sin();
            let mut acc = 0.0f64;
            let row = &mut col_cdf[j * w..(j + 1) * w];
            for (i, c) in row.iter_mut().enumerate() {
                acc += pdf_uv[j * w + i] as f64 * sin_theta;
                *c = acc as f32;
            }
            row_weight[j] = acc;
            if acc > 0.0 {
                for c in row.iter_mut() {
                    *c = (*c as f64 / acc) as f32;
                }
            } else {
                // A black row is never picked; its cdf stays uniform so that lookups are safe.
                for (i, c) in row.iter_mut().enumerate() {
                    *c = (i + 1) as f32 / w as f32;
                }
            }
        }
        let total: f64 = row_weight.iter().sum();
        let mut row_cdf = vec![0.0f32; h];
        let mut acc = 0.0f64;
        for j in 0..h {
            acc += row_weight[j];
            row_cdf[j] = if total > 0.0 {
                (acc / total) as f32
            } else {
                (j + 1) as f32 / h as f32
            };
            let sin_theta = (((j as f64 + 0.5) / h as f64) * std::f64::consts::PI).sin();
            for i in 0..w {
                let wt = if total > 0.0 {
                    pdf_uv[j * w + i] as f64 * sin_theta / total
                } else {
                    1.0 / (w * h) as f64
                };
                // Density in (u, v): the cell's probability over its area 1/(w·h).
                pdf_uv[j * w + i] = (wt * (w * h) as f64) as f32;
            }
        }
        MapDistribution {
            width: w,
            height: h,
            row_cdf,
            col_cdf,
            pdf_uv,
        }
    }

    /// Picks the cell of `cdf` that `u` falls in; returns it and `u` rescaled within it.
    #[inline]
    fn pick(cdf: &[f32], u: f32) -> (usize, f32) {
        let i = cdf.partition_point(|&c| c <= u).min(cdf.len() - 1);
        let lo = if i == 0 { 0.0 } else { cdf[i - 1] };
        let span = cdf[i] - lo;
        let t = if span > 0.0 {
            ((u - lo) / span).clamp(0.0, 1.0)
        } else {
            0.5
        };
        (i, t)
    }

    fn sample(&self, m: &EnvMap, u: Vec2) -> Option<(Vec3, f32)> {
        let (j, tv) = Self::pick(&self.row_cdf, u.y);
        let (i, tu) = Self::pick(&self.col_cdf[j * self.width..(j + 1) * self.width], u.x);
        let p = self.pdf_uv[j * self.width + i];
        if !(p > 0.0) {
            return None;
        }
        let uv = Vec2::new(
            (i as f32 + tu) / self.width as f32,
            (j as f32 + tv) / self.height as f32,
        );
        let (d, sin_theta) = m.direction(uv);
        if sin_theta <= 0.0 {
            return None;
        }
        Some((
            d,
            p / (2.0 * std::f32::consts::PI * std::f32::consts::PI * sin_theta),
        ))
    }

    fn pdf(&self, m: &EnvMap, d: Vec3) -> f32 {
        let uv = m.uv(d);
        let i = ((uv.x * self.width as f32) as usize).min(self.width - 1);
        let j = ((uv.y * self.height as f32) as usize).min(self.height - 1);
        let sin_theta = (1.0 - d.y * d.y).max(0.0).sqrt();
        if sin_theta <= 0.0 {
            return 0.0;
        }
        self.pdf_uv[j * self.width + i]
            / (2.0 * std::f32::consts::PI * std::f32::consts::PI * sin_theta)
    }

    /// Bytes the tables take.
    pub fn memory_bytes(&self) -> usize {
        4 * (self.row_cdf.len() + self.col_cdf.len() + self.pdf_uv.len())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Arc;

    /// A dark map with one hot texel, turned.
    fn sun_map() -> Environment {
        let (w, h) = (64u32, 32u32);
        let mut texels = vec![Vec3::splat(0.05); (w * h) as usize];
        texels[(9 * w + 40) as usize] = Vec3::splat(5000.0);
        Environment::Map(Arc::new(EnvMap {
            name: "sun".into(),
            width: w,
            height: h,
            texels,
            strength: 1.0,
            rotation: 0.4,
        }))
    }

    fn env_uv(env: &Environment, d: Vec3) -> Vec2 {
        match env {
            Environment::Map(m) => m.uv(d),
            Environment::Constant(_) => unreachable!(),
        }
    }

    #[test]
    fn samples_carry_the_pdf_that_pdf_reports_and_the_pdf_integrates_to_one() {
        let env = sun_map();
        let s = EnvSampler::new(&env);
        let mut rng = crate::sampling::Sampler::new(1, 2, 3);
        let mut hot = 0;
        for _ in 0..20_000 {
            let (d, p) = s.sample(&env, rng.next_2d()).unwrap();
            let q = s.pdf(&env, d);
            assert!((p - q).abs() <= 2e-3 * p.max(q), "{p} vs {q} at {d}");
            // The cell of `d`, and whether the lookup blends the hot texel into it.
            let uv = Vec2::new(env_uv(&env, d).x * 64.0, env_uv(&env, d).y * 32.0);
            hot += ((uv.x as i32 - 40).abs() <= 1 && (uv.y as i32 - 9).abs() <= 1) as u32;
        }
        // The hot texel holds most of the luminance × sin θ: most samples land where the
        // lookup blends it in (its cell and its eight neighbours).
        assert!(hot > 19_000, "{hot}");
        // ∫ pdf dω over the sphere = 1: the midpoint rule in (u, v), 4 × 4 points per texel
        // (dω = 2π² sin θ du dv).
        let Environment::Map(m) = &env else {
            unreachable!()
        };
        let (nu, nv) = (4 * m.width as usize, 4 * m.height as usize);
        let mut sum = 0.0f64;
        for b in 0..nv {
            for a in 0..nu {
                let uv = Vec2::new((a as f32 + 0.5) / nu as f32, (b as f32 + 0.5) / nv as f32);
                let (d, st) = m.direction(uv);
                sum += (s.pdf(&env, d) * st) as f64;
            }
        }
        let integral = sum * 2.0 * std::f64::consts::PI.powi(2) / (nu * nv) as f64;
        assert!((integral - 1.0).abs() < 1e-3, "{integral}");
    }

    #[test]
    fn cells_weigh_the_mean_of_the_lookup_and_every_lit_direction_can_be_sampled() {
        // Hot texels at a corner (the u wrap and the v clamp) and inside.
        let (w, h) = (8usize, 4usize);
        let mut texels = vec![Vec3::ZERO; w * h];
        texels[0] = Vec3::splat(3.0);
        texels[2 * w + 5] = Vec3::new(1.0, 4.0, 0.5);
        let m = EnvMap {
            name: "two".into(),
            width: w as u32,
            height: h as u32,
            texels,
            strength: 1.0,
            rotation: 0.3,
        };
        let mut cells = vec![0.0f32; w * h];
        cell_luminance(&m, &mut cells);
        // The midpoint rule on 16 × 16 points per cell is exact for the lookup, which is
        // bilinear on each quarter of a cell.
        let n = 16;
        for j in 0..h {
            for i in 0..w {
                let mut sum = 0.0f32;
                for b in 0..n {
                    for a in 0..n {
                        let uv = Vec2::new(
                            (i as f32 + (a as f32 + 0.5) / n as f32) / w as f32,
                            (j as f32 + (b as f32 + 0.5) / n as f32) / h as f32,
                        );
                        sum += luminance(m.lookup(uv));
                    }
                }
                let mean = sum / (n * n) as f32;
                let got = cells[j * w + i];
                assert!(
                    (got - mean).abs() < 1e-4,
                    "cell ({i}, {j}): {got} vs {mean}"
                );
            }
        }
        let env = Environment::Map(Arc::new(m));
        let s = EnvSampler::new(&env);
        let Environment::Map(m) = &env else {
            unreachable!()
        };
        for b in 0..64 {
            for a in 0..128 {
                let uv = Vec2::new((a as f32 + 0.5) / 128.0, (b as f32 + 0.5) / 64.0);
                let (d, _) = m.direction(uv);
                if luminance(env.radiance(d)) > 0.0 {
                    assert!(s.pdf(&env, d) > 0.0, "lit but never sampled at {uv}");
                }
            }
        }
    }

    #[test]
    fn a_constant_environment_is_sampled_uniformly() {
        let env = Environment::Constant(Vec3::ONE);
        let s = EnvSampler::new(&env);
        let (d, p) = s.sample(&env, Vec2::new(0.3, 0.6)).unwrap();
        assert!((d.length() - 1.0).abs() < 1e-5);
        assert!((p * 4.0 * std::f32::consts::PI - 1.0).abs() < 1e-6);
    }
}
