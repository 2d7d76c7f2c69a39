//! Importance sampling of the environment map: a piecewise-constant 2D distribution over the
//! map's texel cells, proportional to the mean luminance of the bilinear lookup over each cell
//! × sin θ (the solid angle a cell spans), built once per render. Rows are picked by their
//! marginal, then a cell within the row; the point inside the cell is uniform in (u, v).
//! Each cdf carries a guide table (the cut-point method: one bucket of u per cell, holding
//! the first cell that u can fall in), so a pick reads two or three entries where a binary
//! search over a row would chain nine dependent loads: the same cell, the same image
//! (`docs/design/environment-sampling.md`).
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
    /// The rows: `cdf` is P(row ≤ j) (`pdf` the row's probability × height, not read).
    rows: Vec<Cell>,
    /// The texels, row by row: `cdf` cumulative within the row (normalised per row), `pdf`
    /// the texel's density in (u, v) space (sums to width·height over the map).
    cells: Vec<Cell>,
    /// Whether the guides are filled (not for a side over 65 536 texels: searched).
    guided: bool,
}

/// One entry of a cdf, with what a sample landing there reads next to it: one cache line
/// rather than three arrays, for tables too large for the caches beside the scene's BVH.
#[derive(Clone, Copy, Default)]
struct Cell {
    cdf: f32,
    pdf: f32,
    /// The guide of the cell's row (see [`fill_guide`]): the first cell a `u` in bucket
    /// (this cell's index) can fall in.
    guide: u16,
}

/// The solid-angle pdf of a direction drawn uniformly over the sphere (a constant
/// environment's).
const UNIFORM_PDF: f32 = 0.25 * std::f32::consts::FRAC_1_PI;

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

    /// A direction towards the environment, its solid-angle pdf and the radiance arriving
    /// from it (looked up at the sample's own map coordinates, not through `d`'s).
    #[inline]
    pub fn sample(&self, env: &Environment, u: Vec2) -> Option<(Vec3, f32, Vec3)> {
        match (self, env) {
            (EnvSampler::Map(d), Environment::Map(m)) => d.sample(m, u),
            _ => {
                let d = crate::sampling::uniform_sphere(u);
                Some((d, UNIFORM_PDF, env.radiance(d)))
            }
        }
    }

    /// The solid-angle pdf of sampling direction `d`.
    #[inline]
    pub fn pdf(&self, env: &Environment, d: Vec3) -> f32 {
        match (self, env) {
            (EnvSampler::Map(dist), Environment::Map(m)) => dist.pdf(m.uv(d), d),
            _ => UNIFORM_PDF,
        }
    }

    /// The radiance arriving along −`d` and the solid-angle pdf of sampling `d`, from one
    /// turn of `d` into map coordinates.
    #[inline]
    pub fn radiance_and_pdf(&self, env: &Environment, d: Vec3) -> (Vec3, f32) {
        match (self, env) {
            (EnvSampler::Map(dist), Environment::Map(m)) => {
                let uv = m.uv(d);
                (m.lookup(uv), dist.pdf(uv, d))
            }
            _ => (env.radiance(d), UNIFORM_PDF),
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
/// the lookup does), handed to `row(j, cells)` row by row from the top. Separable: across
/// each row, then down the columns from three rows filtered across, so that a large map costs
/// no second table.
fn cell_luminance(m: &EnvMap, mut row: impl FnMut(usize, &[f32])) {
    let (w, h) = (m.width as usize, m.height as usize);
    let across = |j: usize, out: &mut [f32]| {
        let texel = |i: usize| luminance(m.texels[j * w + i % w]);
        for (i, o) in out.iter_mut().enumerate() {
            *o = (0..3).map(|a| CELL_MEAN[a] * texel(i + w + a - 1)).sum();
        }
    };
    // Rows j − 1 (clamped), j and j + 1 (clamped), filtered across.
    let (mut above, mut here, mut below) = (vec![0.0f32; w], vec![0.0f32; w], vec![0.0f32; w]);
    across(0, &mut here);
    above.copy_from_slice(&here);
    let mut cells = vec![0.0f32; w];
    for j in 0..h {
        if j + 1 < h {
            across(j + 1, &mut below);
        } else {
            below.copy_from_slice(&here);
        }
        for (i, c) in cells.iter_mut().enumerate() {
            *c = CELL_MEAN[0] * above[i] + CELL_MEAN[1] * here[i] + CELL_MEAN[2] * below[i];
        }
        row(j, &cells);
        std::mem::swap(&mut above, &mut here);
        std::mem::swap(&mut here, &mut below);
    }
}

impl MapDistribution {
    fn new(m: &EnvMap) -> MapDistribution {
        let (w, h) = (m.width as usize, m.height as usize);
        let sin_theta = |j: usize| (((j as f64 + 0.5) / h as f64) * std::f64::consts::PI).sin();
        // Cell luminances into `pdf` first; turned into the density below.
        let mut cells = vec![Cell::default(); w * h];
        let mut row_weight = vec![0.0f64; h];
        cell_luminance(m, |j, lum| {
            let row = &mut cells[j * w..(j + 1) * w];
            let mut acc = 0.0f64;
            for (c, &l) in row.iter_mut().zip(lum) {
                c.pdf = l;
                acc += l as f64 * sin_theta(j);
                c.cdf = acc as f32;
            }
            row_weight[j] = acc;
            if acc > 0.0 {
                for c in row.iter_mut() {
                    c.cdf = (c.cdf as f64 / acc) as f32;
                }
            } else {
                // A black row is never picked; its cdf stays uniform so that lookups are safe.
                for (i, c) in row.iter_mut().enumerate() {
                    c.cdf = (i + 1) as f32 / w as f32;
                }
            }
        });
        let total: f64 = row_weight.iter().sum();
        let mut rows = vec![Cell::default(); h];
        let mut acc = 0.0f64;
        for j in 0..h {
            acc += row_weight[j];
            rows[j].cdf = if total > 0.0 {
                (acc / total) as f32
            } else {
                (j + 1) as f32 / h as f32
            };
            rows[j].pdf = if total > 0.0 {
                (row_weight[j] / total * h as f64) as f32
            } else {
                1.0
            };
            for c in &mut cells[j * w..(j + 1) * w] {
                let wt = if total > 0.0 {
                    c.pdf as f64 * sin_theta(j) / total
                } else {
                    1.0 / (w * h) as f64
                };
                // Density in (u, v): the cell's probability over its area 1/(w·h).
                c.pdf = (wt * (w * h) as f64) as f32;
            }
        }
        let guided = w <= GUIDE_MAX && h <= GUIDE_MAX;
        if guided {
            fill_guide(&mut rows);
            for row in cells.chunks_exact_mut(w) {
                fill_guide(row);
            }
        }
        MapDistribution {
            width: w,
            height: h,
            rows,
            cells,
            guided,
        }
    }

    /// Picks the cell of `cdf` that `u` falls in (the first whose cdf exceeds `u`), searching
    /// only between the two cells the guide names for u's bucket (all of them without
    /// guides); returns it and `u` rescaled within it.
    #[inline]
    fn pick(cdf: &[Cell], guided: bool, u: f32) -> (usize, f32) {
        let n = cdf.len();
        let (from, to) = if guided {
            let k = bucket(u, n);
            let to = cdf.get(k + 1).map_or(n - 1, |c| c.guide as usize);
            (cdf[k].guide as usize, to)
        } else {
            (0, n - 1)
        };
        let i = (from + cdf[from..=to].partition_point(|c| c.cdf <= u)).min(n - 1);
        let lo = if i == 0 { 0.0 } else { cdf[i - 1].cdf };
        let span = cdf[i].cdf - lo;
        let t = if span > 0.0 {
            ((u - lo) / span).clamp(0.0, 1.0)
        } else {
            0.5
        };
        (i, t)
    }

    fn sample(&self, m: &EnvMap, u: Vec2) -> Option<(Vec3, f32, Vec3)> {
        let (j, tv) = Self::pick(&self.rows, self.guided, u.y);
        let row = &self.cells[j * self.width..(j + 1) * self.width];
        let (i, tu) = Self::pick(row, self.guided, u.x);
        let p = row[i].pdf;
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
            m.lookup(uv),
        ))
    }

    /// The pdf of direction `d`, whose map coordinates are `uv`.
    fn pdf(&self, uv: Vec2, d: Vec3) -> f32 {
        let i = ((uv.x * self.width as f32) as usize).min(self.width - 1);
        let j = ((uv.y * self.height as f32) as usize).min(self.height - 1);
        let sin_theta = (1.0 - d.y * d.y).max(0.0).sqrt();
        if sin_theta <= 0.0 {
            return 0.0;
        }
        self.cells[j * self.width + i].pdf
            / (2.0 * std::f32::consts::PI * std::f32::consts::PI * sin_theta)
    }

    /// Bytes the tables take.
    pub fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Cell>() * (self.rows.len() + self.cells.len())
    }
}

/// The largest side a map's guides index with `u16`.
const GUIDE_MAX: usize = 1 << 16;

/// The bucket of `x` ∈ [0, 1] among `n`: monotone in `x`, which is all [`fill_guide`]'s bounds
/// rest on (the same f32 expression when building and when picking).
#[inline]
fn bucket(x: f32, n: usize) -> usize {
    ((x * n as f32) as usize).min(n - 1)
}

/// Fills the guide of a cdf, one bucket of u per cell (the cut-point method): cell k's
/// `guide` is the first cell whose cdf lies in bucket k or above (the last cell if none
/// does). A `u` in bucket k has its cell in `guide[k] ..= guide[k + 1]`: cells before
/// `guide[k]` have values in lower buckets, so below `u`; `guide[k + 1]`'s value is in a
/// higher bucket, so above `u`. A pick then searches about two cells on average, however
/// peaked the map.
fn fill_guide(cdf: &mut [Cell]) {
    let n = cdf.len();
    let mut k = 0;
    for i in 0..n {
        let b = bucket(cdf[i].cdf, n);
        while k <= b {
            cdf[k].guide = i as u16;
            k += 1;
        }
        if k == n {
            return;
        }
    }
    for c in &mut cdf[k..] {
        c.guide = (n - 1) as u16;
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
            let (d, p, le) = s.sample(&env, rng.next_2d()).unwrap();
            // The radiance the sample carries is the lookup through `d`, but for rounding in
            // the round trip uv → d → uv, which the 5000 texel's falloff magnifies.
            let seen = env.radiance(d);
            assert!(
                (le - seen).abs().max_element() <= 1e-5 * 5000.0,
                "{le} vs {seen} at {d}"
            );
            let q = s.pdf(&env, d);
            assert!((p - q).abs() <= 2e-3 * p.max(q), "{p} vs {q} at {d}");
            assert_eq!(s.radiance_and_pdf(&env, d), (seen, q));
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
        cell_luminance(&m, |j, row| cells[j * w..(j + 1) * w].copy_from_slice(row));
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
    fn a_guided_pick_finds_the_cell_a_search_of_the_whole_cdf_finds() {
        let mut rng = crate::sampling::Sampler::new(4, 5, 6);
        // Peaked (a sun in a dark row), flat, with black runs, and cells of zero width.
        let rows: [Vec<f32>; 5] = [
            (0..512)
                .map(|i| if i == 300 { 1e5 } else { 0.01 })
                .collect(),
            vec![1.0; 37],
            (0..64)
                .map(|i| if i % 9 < 5 { 0.0 } else { 1.0 + i as f32 })
                .collect(),
            (0..200).map(|i| ((i * 7919) % 13) as f32 * 0.3).collect(),
            vec![2.0],
        ];
        for weights in rows {
            let total: f32 = weights.iter().sum();
            let mut acc = 0.0;
            let mut cdf: Vec<Cell> = weights
                .iter()
                .map(|w| {
                    acc += w;
                    Cell {
                        cdf: acc / total,
                        ..Cell::default()
                    }
                })
                .collect();
            fill_guide(&mut cdf);
            let n = cdf.len();
            // Random u, the cdf's own values and their neighbours, bucket edges.
            let mut us: Vec<f32> = (0..4000).map(|_| rng.next_f32()).collect();
            for c in &cdf {
                us.extend([c.cdf, c.cdf.next_down(), c.cdf.next_up().min(1.0)]);
            }
            us.extend((0..=n).map(|k| k as f32 / n as f32));
            us.extend([0.0, 1.0f32.next_down()]);
            for u in us {
                let got = MapDistribution::pick(&cdf, true, u);
                let want = MapDistribution::pick(&cdf, false, u);
                assert_eq!(got.0, want.0, "u {u}, {n} cells");
                assert_eq!(got.1.to_bits(), want.1.to_bits());
            }
        }
    }

    #[test]
    fn a_constant_environment_is_sampled_uniformly() {
        let env = Environment::Constant(Vec3::ONE);
        let s = EnvSampler::new(&env);
        let (d, p, le) = s.sample(&env, Vec2::new(0.3, 0.6)).unwrap();
        assert_eq!(le, Vec3::ONE);
        assert!((d.length() - 1.0).abs() < 1e-5);
        assert!((p * 4.0 * std::f32::consts::PI - 1.0).abs() < 1e-6);
    }
}
