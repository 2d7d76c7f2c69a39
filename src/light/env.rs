//! Importance sampling of the environment map, with a pdf proportional to the luminance of
//! the bilinear lookup × sin θ of the patch's centre, so that a light sample's weight hardly
//! varies across a sun. The map is cut into patches between texel centres: within one the
//! lookup is a bilinear blend of four texels (half patches at the poles, where v clamps).
//! A patch is picked by its weight (the mean of its four luminances × its area × sin θ):
//! a row by the rows' marginal cdf, then a patch within the row; the point inside it is drawn
//! from the bilinear blend of the four luminances (`sampling::bilinear`). Built once per
//! render. Each cdf carries a guide table (the cut-point method: one bucket of u per patch,
//! holding the first patch that u can fall in), so a pick reads two or three entries where a
//! binary search over a row would chain nine dependent loads
//! (`docs/design/environment-sampling.md`).
//!
//! A constant environment is sampled uniformly over the sphere.

use glam::{Vec2, Vec3};

use crate::scene::environment::{EnvMap, Environment};

/// The distribution for one environment.
pub enum EnvSampler {
    Constant,
    Map(MapDistribution),
}

/// Row marginal and per-row conditional cdfs over a map's patches: `width` patches across
/// (patch a between texel columns a and a + 1, wrapping) and `height + 1` rows (row b between
/// texel rows b − 1 and b, clamped: the first and last are half rows at the poles).
pub struct MapDistribution {
    width: usize,
    height: usize,
    /// The patch rows: `cdf` is P(row ≤ b) (their `pdf` stays 0: a patch's own holds it).
    rows: Vec<Cell>,
    /// The patches, row by row: `cdf` cumulative within the row (normalised per row), `pdf`
    /// the patch's mean density in (u, v) space.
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
            (EnvSampler::Map(dist), Environment::Map(m)) => dist.pdf(m, m.uv(d), d),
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
                (m.lookup(uv), dist.pdf(m, uv, d))
            }
            _ => (env.radiance(d), UNIFORM_PDF),
        }
    }
}

/// Luminance weights (Rec. 709), as the distribution weighs texels.
#[inline]
fn luminance(c: Vec3) -> f32 {
    c.dot(Vec3::new(0.2126, 0.7152, 0.0722))
}

/// The texel rows above and below patch row `b` (clamped), and the patch's extent in v
/// [texels]: half rows at the poles.
#[inline]
fn patch_row(b: usize, h: usize) -> (i64, i64, f32, f32) {
    let (b, hf) = (b as i64, h as f32);
    let y0 = (b as f32 - 0.5).max(0.0);
    let y1 = (b as f32 + 0.5).min(hf);
    (b - 1, b, y0, y1)
}

/// The texels of patch (a, b) in [`crate::sampling::bilerp`]'s order, and their luminances.
#[inline]
fn corners(m: &EnvMap, a: i64, top: i64, bottom: i64) -> ([Vec3; 4], [f32; 4]) {
    let t = [
        m.texel(a, top),
        m.texel(a + 1, top),
        m.texel(a, bottom),
        m.texel(a + 1, bottom),
    ];
    (t, t.map(luminance))
}

impl MapDistribution {
    fn new(m: &EnvMap) -> MapDistribution {
        let (w, h) = (m.width as usize, m.height as usize);
        let rows_n = h + 1;
        // Patch weights into `pdf` first; turned into the density below.
        let mut cells = vec![Cell::default(); w * rows_n];
        let mut row_weight = vec![0.0f64; rows_n];
        // The luminances of the texel rows above and below the patch row, each row read once.
        let texel_row = |j: i64, out: &mut [f32]| {
            for (i, l) in out.iter_mut().enumerate() {
                *l = luminance(m.texel(i as i64, j));
            }
        };
        let (mut above, mut below) = (vec![0.0f32; w], vec![0.0f32; w]);
        texel_row(0, &mut below);
        for b in 0..rows_n {
            let (_, bottom, y0, y1) = patch_row(b, h);
            if b > 0 {
                std::mem::swap(&mut above, &mut below);
                texel_row(bottom.min(h as i64 - 1), &mut below);
            } else {
                above.copy_from_slice(&below);
            }
            let sin_theta = ((0.5 * (y0 + y1) as f64 / h as f64) * std::f64::consts::PI).sin();
            let row = &mut cells[b * w..(b + 1) * w];
            let mut acc = 0.0f64;
            for (a, c) in row.iter_mut().enumerate() {
                let next = (a + 1) % w;
                // The same four luminances `corners` gives, summed in its order.
                let l = [above[a], above[next], below[a], below[next]];
                let mean = 0.25 * (l[0] as f64 + l[1] as f64 + l[2] as f64 + l[3] as f64);
                let wt = mean * (y1 - y0) as f64 * sin_theta;
                c.pdf = wt as f32;
                acc += wt;
                c.cdf = acc as f32;
            }
            row_weight[b] = acc;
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
        }
        let total: f64 = row_weight.iter().sum();
        let mut rows = vec![Cell::default(); rows_n];
        let mut acc = 0.0f64;
        for b in 0..rows_n {
            let (_, _, y0, y1) = patch_row(b, h);
            // A black map is sampled uniformly in (u, v): weights by area.
            let row_w = if total > 0.0 {
                row_weight[b]
            } else {
                (y1 - y0) as f64
            };
            let all = if total > 0.0 { total } else { h as f64 };
            acc += row_w;
            rows[b].cdf = (acc / all) as f32;
            // The patch's probability over its area (y1 − y0) / (w·h) in (u, v).
            let per_area = (w * h) as f64 / (y1 - y0) as f64;
            for c in &mut cells[b * w..(b + 1) * w] {
                let p = if total > 0.0 {
                    c.pdf as f64 / total
                } else {
                    row_w / all / w as f64
                };
                c.pdf = (p * per_area) as f32;
            }
        }
        rows[rows_n - 1].cdf = 1.0;
        let guided = w <= GUIDE_MAX && rows_n <= GUIDE_MAX;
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
        let (w, h) = (self.width, self.height);
        let (b, tv) = Self::pick(&self.rows, self.guided, u.y);
        let row = &self.cells[b * w..(b + 1) * w];
        let (a, tu) = Self::pick(row, self.guided, u.x);
        let (top, bottom, y0, y1) = patch_row(b, h);
        let (texels, lum) = corners(m, a as i64, top, bottom);
        let (f, density) = crate::sampling::bilinear(Vec2::new(tu, tv), lum);
        let p = row[a].pdf * density;
        if !(p > 0.0) {
            return None;
        }
        let x = (a as f32 + 0.5 + f.x) / w as f32;
        let uv = Vec2::new(x - x.floor(), (y0 + f.y * (y1 - y0)) / h as f32);
        let (d, sin_theta) = m.direction(uv);
        if sin_theta <= 0.0 {
            return None;
        }
        Some((
            d,
            p / (2.0 * std::f32::consts::PI * std::f32::consts::PI * sin_theta),
            crate::sampling::bilerp(texels, f),
        ))
    }

    /// The pdf of direction `d`, whose map coordinates are `uv`.
    fn pdf(&self, m: &EnvMap, uv: Vec2, d: Vec3) -> f32 {
        let (w, h) = (self.width, self.height);
        let sin_theta = (1.0 - d.y * d.y).max(0.0).sqrt();
        let (x, y) = (uv.x * w as f32 - 0.5, uv.y * h as f32);
        if !(sin_theta > 0.0 && x.is_finite() && y.is_finite()) {
            return 0.0;
        }
        let i = x.floor();
        let a = (i as i64).rem_euclid(w as i64);
        let b = ((y + 0.5).max(0.0) as usize).min(h);
        let (top, bottom, y0, y1) = patch_row(b, h);
        let (_, lum) = corners(m, a, top, bottom);
        let f = Vec2::new(x - i, ((y - y0) / (y1 - y0)).clamp(0.0, 1.0));
        self.cells[b * w + a as usize].pdf * crate::sampling::bilinear_density(lum, f)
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
    fn the_pdf_follows_the_lookup_so_light_samples_weigh_the_same_and_every_lit_direction_can_be_sampled(
    ) {
        // Hot texels at a corner (the u wrap and the v clamp) and inside, on a faint sky.
        let (w, h) = (8usize, 4usize);
        let mut texels = vec![Vec3::ZERO; w * h];
        texels[0] = Vec3::splat(3.0);
        texels[2 * w + 5] = Vec3::new(1.0, 4.0, 0.5);
        texels[3 * w + 2] = Vec3::splat(0.01);
        let m = EnvMap {
            name: "two".into(),
            width: w as u32,
            height: h as u32,
            texels,
            strength: 1.0,
            rotation: 0.3,
        };
        let env = Environment::Map(Arc::new(m));
        let s = EnvSampler::new(&env);
        let Environment::Map(m) = &env else {
            unreachable!()
        };
        // Luminance over pdf, up to sin θ over sin θ at its patch row's centre, is one
        // constant wherever the map is lit: 2π² × the total weight / (w·h).
        let mut ratio: Option<f32> = None;
        let (nu, nv) = (160, 96);
        for b in 0..nv {
            for a in 0..nu {
                let uv = Vec2::new((a as f32 + 0.5) / nu as f32, (b as f32 + 0.5) / nv as f32);
                let (d, st) = m.direction(uv);
                let (le, pdf) = s.radiance_and_pdf(&env, d);
                let l = luminance(le);
                if l <= 0.0 {
                    continue;
                }
                assert!(pdf > 0.0, "lit but never sampled at {uv}");
                let y = uv.y * h as f32;
                let row = ((y + 0.5) as usize).min(h);
                let (_, _, y0, y1) = patch_row(row, h);
                let st_c = (0.5 * (y0 + y1) / h as f32 * std::f32::consts::PI).sin();
                let r = l / pdf * st_c / st;
                let want = *ratio.get_or_insert(r);
                assert!((r - want).abs() < 1e-3 * want, "{r} vs {want} at {uv}");
            }
        }
        assert!(ratio.is_some());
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
