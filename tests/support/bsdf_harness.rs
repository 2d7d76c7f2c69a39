//! A statistical test harness for BSDFs: χ² goodness of fit of the sampler against the pdf it
//! claims, white-furnace energy sums, agreement of `sample` with `eval`, and reciprocity.
//! Included with `#[path]` by the tests that check a BSDF (`tests/bsdf.rs`).
//!
//! # Conventions
//!
//! Everything is in the shading frame of the hit: the normal (shading and geometric alike) is
//! +Z and `wo` is above it (`wo.z > 0`), which is what `snell::bsdf::Frame` states
//! (normals turned to the side the ray came from). Whether the ray arrived from outside or
//! inside is the BSDF's `Frame::front`, so a test runs the inside of a dielectric by flipping
//! `front`, not the geometry. Reflected directions then have `wi.z > 0`, transmitted ones
//! `wi.z < 0`: the χ² grid covers the whole sphere so that transmission is fitted as well.
//!
//! # Plugging a BSDF in
//!
//! The harness never sees the `Bsdf` enum, only closures of one fixed `wo`:
//!
//! - a sampler `Fn(u2: Vec2, u1: f32) -> Option<BsdfSample>` — `u2` is the 2D number the
//!   lobe warps (the diffuse lobe through `sampling::cosine_local`, a GGX lobe into a visible
//!   normal), `u1` the lobe / reflect-or-refract choice;
//! - an evaluator `Fn(wi) -> (f·|cos θi|, pdf)`.
//!
//! The rough GGX conductor, the rough dielectric and the layered BSDF therefore plug in with the
//! same few lines as the diffuse lobe in `tests/bsdf.rs`: build the `Frame`, call `sample` /
//! `eval`, and run [`chi2_test`], [`furnace`], [`eval_integral`], [`sample_matches_eval`]
//! and [`reciprocity`]. Peaked lobes (small roughness) want a finer grid or more sub-cell
//! quadrature ([`Chi2Config::theta_res`], [`Chi2Config::quad`]); the report says where the
//! fit is worst. Layered BSDFs that estimate their pdf stochastically fit only approximately,
//! and need the tolerance reasoned about rather than taken from here.
//!
//! # Lanes
//!
//! The harness runs the scalar BSDF, one sample at a time. If a wide (SIMD-lane) BSDF ever
//! exists, the same harness should be run through it, lane by lane (a closure that packs the
//! scalar arguments into one lane): the χ² fit and the furnace then check the wide code
//! against the same pdf, rather than trusting it to agree with the scalar one.

#![allow(dead_code)]

use std::f64::consts::PI;
use std::fmt;

use glam::{DVec3, Vec2, Vec3};
use snell::bsdf::BsdfSample;
use snell::sampling::{uniform_sphere, Sampler};

/// A deterministic stream of uniforms for a test, from the renderer's own generator.
pub fn rng(seed: u64) -> Sampler {
    Sampler::new(0x5eed, 0, seed)
}

/// Direction at polar angle `theta_deg` from +Z and azimuth `phi` (radians).
pub fn dir(theta_deg: f32, phi: f32) -> Vec3 {
    let t = theta_deg.to_radians();
    Vec3::new(t.sin() * phi.cos(), t.sin() * phi.sin(), t.cos())
}

fn dv(v: Vec3) -> DVec3 {
    DVec3::new(v.x as f64, v.y as f64, v.z as f64)
}

// ---------------------------------------------------------------------------------------------
// The χ² distribution
// ---------------------------------------------------------------------------------------------

/// ln Γ(x) for x > 0 (Lanczos approximation, g = 7, nine terms: about 15 digits, which the
/// p-values of a few hundred degrees of freedom need since they subtract large logarithms).
pub fn ln_gamma(x: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        // Reflection: the series is accurate only for Re x ≥ 1/2.
        return (PI / (PI * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let mut a = C[0];
    for (i, c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    let t = x + G + 0.5;
    0.5 * (2.0 * PI).ln() + (x + 0.5) * t.ln() - t + a.ln()
}

/// The regularised upper incomplete gamma function Q(a, x) = Γ(a, x) / Γ(a).
///
/// The power series of P = 1 − Q converges fast for x < a + 1, the continued fraction of Q
/// for x ≥ a + 1; each is used where it converges, and Q is never formed as 1 − P where P is
/// near 1 (the tail that a small p-value lives in would cancel away).
pub fn gamma_q(a: f64, x: f64) -> f64 {
    assert!(a > 0.0 && x >= 0.0, "gamma_q({a}, {x})");
    if x == 0.0 {
        return 1.0;
    }
    // x^a e^-x / Γ(a), the prefactor of both expansions, in logs to survive large a.
    let ln_pre = a * x.ln() - x - ln_gamma(a);
    if x < a + 1.0 {
        // P(a, x) = pre · Σ xⁿ / (a (a+1) … (a+n)).
        let mut term = 1.0 / a;
        let mut sum = term;
        for n in 1..10_000 {
            term *= x / (a + n as f64);
            sum += term;
            if term.abs() < sum.abs() * 1e-16 {
                break;
            }
        }
        (1.0 - sum * ln_pre.exp()).max(0.0)
    } else {
        // Q(a, x) = pre · 1/(x+1−a− 1·(1−a)/(x+3−a− 2·(2−a)/(x+5−a− …))), evaluated by the
        // modified Lentz method.
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..10_000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < tiny {
                d = tiny;
            }
            c = b + an / c;
            if c.abs() < tiny {
                c = tiny;
            }
            d = 1.0 / d;
            let delta = d * c;
            h *= delta;
            if (delta - 1.0).abs() < 1e-16 {
                break;
            }
        }
        (ln_pre.exp() * h).clamp(0.0, 1.0)
    }
}

/// P(X ≥ `statistic`) for X χ²-distributed with `dof` degrees of freedom.
pub fn chi2_p_value(statistic: f64, dof: usize) -> f64 {
    if dof == 0 {
        return 1.0;
    }
    gamma_q(dof as f64 * 0.5, statistic * 0.5)
}

/// The per-test significance level that keeps the chance of any false rejection among
/// `tests` independent tests at `alpha` (Šidák's correction).
pub fn sidak(alpha: f64, tests: usize) -> f64 {
    1.0 - (1.0 - alpha).powf(1.0 / tests.max(1) as f64)
}

// ---------------------------------------------------------------------------------------------
// χ² goodness of fit
// ---------------------------------------------------------------------------------------------

/// Settings of a χ² test.
#[derive(Clone, Debug)]
pub struct Chi2Config {
    /// Samples drawn.
    pub samples: usize,
    /// Cells in θ over [0, π] (even, so that the horizon is a cell boundary and a lobe
    /// clipped there is not smeared over a straddling cell).
    pub theta_res: usize,
    /// Cells in φ over [0, 2π).
    pub phi_res: usize,
    /// Composite-Simpson intervals per cell and axis for integrating the pdf (even).
    pub quad: usize,
    /// Cells expecting fewer samples are pooled: the χ² approximation of the statistic's
    /// distribution is poor for small expected counts.
    pub min_expected: f64,
    /// Family-wise significance level.
    pub alpha: f64,
    /// How many χ² tests share `alpha` (Šidák-corrected per test).
    pub tests: usize,
    /// The pdf that `sample` reports must agree with the pdf closure to this relative error.
    pub pdf_rel_tol: f64,
    pub seed: u64,
}

impl Default for Chi2Config {
    fn default() -> Self {
        Chi2Config {
            samples: 1_000_000,
            theta_res: 20,
            phi_res: 40,
            quad: 6,
            min_expected: 5.0,
            alpha: 0.01,
            tests: 1,
            pdf_rel_tol: 1e-3,
            seed: 1,
        }
    }
}

/// One cell of the grid, for the report.
#[derive(Clone, Copy, Debug)]
pub struct Cell {
    pub theta: usize,
    pub phi: usize,
    pub observed: f64,
    pub expected: f64,
}

impl Cell {
    /// The cell's term of the statistic (before pooling).
    pub fn term(&self) -> f64 {
        if self.expected > 0.0 {
            (self.observed - self.expected).powi(2) / self.expected
        } else if self.observed > 0.0 {
            f64::INFINITY
        } else {
            0.0
        }
    }
}

/// The outcome of a χ² test, printable as a report.
#[derive(Clone, Debug)]
pub struct Chi2Result {
    pub statistic: f64,
    pub dof: usize,
    pub p_value: f64,
    /// Per-test significance level (after Šidák's correction).
    pub significance: f64,
    /// The p-value is above `significance`, no sample fell where the pdf is zero, and the
    /// sampler's pdfs agree with the pdf closure.
    pub passed: bool,
    pub samples: usize,
    /// Samples from a delta lobe: not histogrammed (no density), but they count in the total,
    /// so the non-delta pdf of a mixed BSDF must integrate to the non-delta probability.
    pub delta: usize,
    /// Samples for which the sampler returned nothing (absorbed, or below the horizon).
    pub failed: usize,
    /// ∫ pdf over the sphere by the same quadrature: with `delta` and `failed`, the budget
    /// of the sampler (≈ 1 − (delta + failed)/samples for a consistent one).
    pub pdf_integral: f64,
    /// Samples whose reported pdf disagrees with the pdf closure at their direction.
    pub pdf_mismatches: usize,
    /// The first such disagreement: direction, reported pdf, closure's pdf.
    pub first_mismatch: Option<(Vec3, f32, f32)>,
    /// Cells with samples although the pdf integrates to zero over them.
    pub impossible: Vec<Cell>,
    /// The unpooled cells contributing most to the statistic, largest first.
    pub worst: Vec<Cell>,
    /// Cells pooled for expecting fewer than `min_expected` samples: how many, and their
    /// observed and expected totals.
    pub pooled: (usize, f64, f64),
    pub theta_res: usize,
    pub phi_res: usize,
}

impl fmt::Display for Chi2Result {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "χ² = {:.1} with {} dof, p = {:.3e} (level {:.3e}): {}",
            self.statistic,
            self.dof,
            self.p_value,
            self.significance,
            if self.passed { "pass" } else { "FAIL" }
        )?;
        writeln!(
            f,
            "  {} samples: {} delta, {} failed; ∫pdf = {:.6}; {} pdf mismatches{}",
            self.samples,
            self.delta,
            self.failed,
            self.pdf_integral,
            self.pdf_mismatches,
            match self.first_mismatch {
                Some((w, a, b)) => format!(" (first at {w:?}: sampled {a}, pdf {b})"),
                None => String::new(),
            }
        )?;
        let (dt, dp) = (180.0 / self.theta_res as f64, 360.0 / self.phi_res as f64);
        let line = |f: &mut fmt::Formatter<'_>, c: &Cell| {
            writeln!(
                f,
                "    θ {:5.1}–{:5.1}°  φ {:5.1}–{:5.1}°  observed {:9.0}  expected {:11.2}  term {:.1}",
                c.theta as f64 * dt,
                (c.theta + 1) as f64 * dt,
                c.phi as f64 * dp,
                (c.phi + 1) as f64 * dp,
                c.observed,
                c.expected,
                c.term()
            )
        };
        if !self.impossible.is_empty() {
            writeln!(f, "  samples where the pdf is zero:")?;
            for c in self.impossible.iter().take(8) {
                line(f, c)?;
            }
        }
        if self.pooled.0 > 0 {
            writeln!(
                f,
                "  {} cells pooled for small expectations: observed {:.0}, expected {:.2}",
                self.pooled.0, self.pooled.1, self.pooled.2
            )?;
        }
        writeln!(f, "  worst cells:")?;
        for c in &self.worst {
            line(f, c)?;
        }
        Ok(())
    }
}

/// Index of the (θ, φ) cell of direction `w`.
fn cell_of(w: Vec3, theta_res: usize, phi_res: usize) -> usize {
    let w = dv(w).normalize();
    let theta = w.z.clamp(-1.0, 1.0).acos();
    let mut phi = w.y.atan2(w.x);
    if phi < 0.0 {
        phi += 2.0 * PI;
    }
    let i = ((theta / PI * theta_res as f64) as usize).min(theta_res - 1);
    let j = ((phi / (2.0 * PI) * phi_res as f64) as usize).min(phi_res - 1);
    i * phi_res + j
}

/// ∫ pdf dω over each cell, by composite Simpson in θ and φ with the sin θ of the solid angle.
///
/// The nodes on a cell's edges are moved inside it by a millionth of a step: pdfs are often
/// discontinuous exactly on a grid line (a lobe cut off at the horizon, θ = 90°), and a node
/// on the line would take the value of the other side (f32's cos(π/2) is positive) and give
/// the cell below the horizon mass that no sample can land in.
fn integrate_cells(
    pdf: &impl Fn(Vec3) -> f32,
    theta_res: usize,
    phi_res: usize,
    quad: usize,
) -> Vec<f64> {
    assert!(quad >= 2 && quad.is_multiple_of(2), "quad must be even");
    let (dt, dp) = (PI / theta_res as f64, 2.0 * PI / phi_res as f64);
    let (ht, hp) = (dt / quad as f64, dp / quad as f64);
    let simpson = |k: usize| match k {
        0 => 1.0,
        k if k == quad => 1.0,
        k if k % 2 == 1 => 4.0,
        _ => 2.0,
    };
    let mut out = vec![0.0; theta_res * phi_res];
    for i in 0..theta_res {
        for j in 0..phi_res {
            let mut sum = 0.0;
            let inside =
                |k: usize, h: f64| (k as f64 * h).clamp(h * 1e-6, h * (quad as f64 - 1e-6));
            for a in 0..=quad {
                let theta = i as f64 * dt + inside(a, ht);
                let (st, ct) = theta.sin_cos();
                for b in 0..=quad {
                    let phi = j as f64 * dp + inside(b, hp);
                    let (sp, cp) = phi.sin_cos();
                    let w = Vec3::new((st * cp) as f32, (st * sp) as f32, ct as f32);
                    sum += simpson(a) * simpson(b) * pdf(w).max(0.0) as f64 * st;
                }
            }
            out[i * phi_res + j] = sum * ht * hp / 9.0;
        }
    }
    out
}

/// χ² test of a sampler against the pdf it claims, for one fixed `wo` (pbrt-v4's Chi2Test,
/// Mitsuba's `mi.chi2`).
///
/// `sample(u2, u1)` returns the direction, the pdf it reports and whether it is a delta
/// lobe; `pdf(wi)` the solid-angle density of the non-delta part, which must integrate to the
/// probability of a non-delta sample. The sampled directions are histogrammed on a (θ, φ)
/// grid over the whole sphere, the pdf integrated over every cell, cells expecting fewer than
/// `min_expected` samples pooled (in increasing order of expectation until a pool reaches
/// `min_expected`), and the statistic compared with the χ² distribution of (cells − 1)
/// degrees of freedom (the total count is fixed).
pub fn chi2_test(
    sample: impl Fn(Vec2, f32) -> Option<(Vec3, f32, bool)>,
    pdf: impl Fn(Vec3) -> f32,
    cfg: &Chi2Config,
) -> Chi2Result {
    let (tr, pr) = (cfg.theta_res, cfg.phi_res);
    let mut observed = vec![0.0f64; tr * pr];
    let mut rng = rng(cfg.seed);
    let (mut delta, mut failed, mut mismatches) = (0, 0, 0);
    let mut first_mismatch = None;
    for _ in 0..cfg.samples {
        let u2 = rng.next_2d();
        let u1 = rng.next_f32();
        match sample(u2, u1) {
            None => failed += 1,
            Some((_, _, true)) => delta += 1,
            Some((wi, p, false)) => {
                if !wi.is_finite() || p.is_nan() || p <= 0.0 {
                    // A sample without a positive density cannot be weighted: as a failure.
                    failed += 1;
                    continue;
                }
                let q = pdf(wi);
                if ((p - q).abs() as f64) > cfg.pdf_rel_tol * p.max(q) as f64 {
                    mismatches += 1;
                    first_mismatch.get_or_insert((wi, p, q));
                }
                observed[cell_of(wi, tr, pr)] += 1.0;
            }
        }
    }
    let n = cfg.samples as f64;
    let expected: Vec<f64> = integrate_cells(&pdf, tr, pr, cfg.quad)
        .into_iter()
        .map(|p| p * n)
        .collect();
    let cells: Vec<Cell> = (0..tr * pr)
        .map(|k| Cell {
            theta: k / pr,
            phi: k % pr,
            observed: observed[k],
            expected: expected[k],
        })
        .collect();

    let impossible: Vec<Cell> = cells
        .iter()
        .filter(|c| c.expected <= 0.0 && c.observed > 0.0)
        .copied()
        .collect();

    let mut order: Vec<&Cell> = cells.iter().filter(|c| c.expected > 0.0).collect();
    order.sort_by(|a, b| a.expected.total_cmp(&b.expected));
    let (mut statistic, mut groups) = (0.0, 0usize);
    let (mut pool_o, mut pool_e) = (0.0, 0.0);
    for c in order {
        if c.expected < cfg.min_expected || pool_e > 0.0 && pool_e < cfg.min_expected {
            pool_o += c.observed;
            pool_e += c.expected;
            if pool_e >= cfg.min_expected {
                statistic += (pool_o - pool_e).powi(2) / pool_e;
                groups += 1;
                pool_o = 0.0;
                pool_e = 0.0;
            }
        } else {
            statistic += c.term();
            groups += 1;
        }
    }
    if pool_e > 0.0 {
        // A last pool short of `min_expected` still carries its evidence (a sampler putting
        // many samples where the pdf is nearly zero must not slip through).
        statistic += (pool_o - pool_e).powi(2) / pool_e;
        groups += 1;
    }
    let dof = groups.saturating_sub(1);
    let p_value = if impossible.is_empty() {
        chi2_p_value(statistic, dof)
    } else {
        0.0
    };
    let significance = sidak(cfg.alpha, cfg.tests);

    let small = cells
        .iter()
        .filter(|c| c.expected > 0.0 && c.expected < cfg.min_expected);
    let pooled = small.fold((0, 0.0, 0.0), |(k, o, e), c| {
        (k + 1, o + c.observed, e + c.expected)
    });
    let mut worst: Vec<Cell> = cells
        .iter()
        .filter(|c| c.expected >= cfg.min_expected)
        .copied()
        .collect();
    worst.sort_by(|a, b| b.term().total_cmp(&a.term()));
    worst.truncate(6);

    Chi2Result {
        statistic,
        dof,
        p_value,
        significance,
        passed: p_value >= significance && impossible.is_empty() && mismatches == 0,
        samples: cfg.samples,
        delta,
        failed,
        pdf_integral: expected.iter().sum::<f64>() / n,
        pdf_mismatches: mismatches,
        first_mismatch,
        impossible,
        worst,
        pooled,
        theta_res: tr,
        phi_res: pr,
    }
}

// ---------------------------------------------------------------------------------------------
// White furnace
// ---------------------------------------------------------------------------------------------

/// Running mean and standard error of a vector quantity.
#[derive(Clone, Copy, Debug, Default)]
pub struct Mean {
    sum: DVec3,
    sum2: DVec3,
    n: f64,
}

impl Mean {
    pub fn add(&mut self, v: DVec3) {
        self.sum += v;
        self.sum2 += v * v;
        self.n += 1.0;
    }
    /// Records `n` samples in total, of which those not `add`ed are zero.
    pub fn over(mut self, n: usize) -> Self {
        self.n = n as f64;
        self
    }
    pub fn mean(&self) -> DVec3 {
        self.sum / self.n.max(1.0)
    }
    /// Standard error of the mean.
    pub fn stderr(&self) -> DVec3 {
        let m = self.mean();
        let var = (self.sum2 / self.n.max(1.0) - m * m).max(DVec3::ZERO);
        (var / (self.n - 1.0).max(1.0)).powf(0.5)
    }
    /// Whether the mean is within `sigmas` standard errors plus `abs` of `target`, per channel.
    pub fn agrees(&self, target: DVec3, sigmas: f64, abs: f64) -> bool {
        let d = (self.mean() - target).abs();
        d.cmple(self.stderr() * sigmas + DVec3::splat(abs)).all()
    }
}

impl fmt::Display for Mean {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (m, e) = (self.mean(), self.stderr());
        write!(
            f,
            "({:.5}, {:.5}, {:.5}) ± ({:.1e}, {:.1e}, {:.1e})",
            m.x, m.y, m.z, e.x, e.y, e.z
        )
    }
}

/// Energy sums of a sampler at one `wo`: estimates of ∫ f·|cos| dωi.
///
/// `weight` is what the BSDF contract returns, f·|cos|/pdf. snell does not scale transmitted
/// radiance by the indices (Cycles' convention, `docs/design/thin-glass.md`), so the weight is
/// also the energy (flux) throughput, which a lossless BSDF conserves: `energy` is the same
/// mean, split below into its reflected and transmitted parts.
#[derive(Clone, Copy, Debug, Default)]
pub struct Furnace {
    pub samples: usize,
    /// E[weight].
    pub weight: Mean,
    /// E[weight] again, the energy albedo (≤ 1 for any physical BSDF, 1 for a lossless one).
    pub energy: Mean,
    /// Energy carried by reflected (wi.z > 0) and transmitted (wi.z < 0) samples.
    pub energy_reflected: Mean,
    pub energy_transmitted: Mean,
    /// E[weight] of the non-delta samples alone (comparable with [`eval_integral`]).
    pub weight_non_delta: Mean,
    /// Fractions of the samples that were reflected, transmitted, delta, failed (None).
    pub reflected: f64,
    pub transmitted: f64,
    pub delta: f64,
    pub failed: f64,
    /// Samples with a non-finite or negative weight, or a direction not of unit length.
    pub malformed: usize,
}

impl fmt::Display for Furnace {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{} samples", self.samples)?;
        writeln!(f, "  E[weight]        = {}", self.weight)?;
        writeln!(f, "  E[energy]        = {}", self.energy)?;
        writeln!(f, "    reflected      = {}", self.energy_reflected)?;
        writeln!(f, "    transmitted    = {}", self.energy_transmitted)?;
        writeln!(f, "  non-delta weight = {}", self.weight_non_delta)?;
        write!(
            f,
            "  reflected {:.5}, transmitted {:.5}, delta {:.5}, failed {:.5}, malformed {}",
            self.reflected, self.transmitted, self.delta, self.failed, self.malformed
        )
    }
}

/// White furnace: averages the sample weights of `samples` draws of `sample(u2, u1)`.
pub fn furnace(
    sample: impl Fn(Vec2, f32) -> Option<BsdfSample>,
    samples: usize,
    seed: u64,
) -> Furnace {
    let mut rng = rng(seed);
    let mut out = Furnace {
        samples,
        ..Default::default()
    };
    let (mut weight, mut energy, mut er, mut et, mut nd) = Default::default();
    let (mut refl, mut trans, mut delta, mut failed) = (0usize, 0usize, 0usize, 0usize);
    for _ in 0..samples {
        let u2 = rng.next_2d();
        let u1 = rng.next_f32();
        let Some(s) = sample(u2, u1) else {
            failed += 1;
            continue;
        };
        let w = dv(s.weight);
        if !w.is_finite()
            || w.min_element() < 0.0
            || !s.eta.is_finite()
            || (s.wi.length() - 1.0).abs() > 1e-4
        {
            out.malformed += 1;
            continue;
        }
        // snell's transmitted radiance is not scaled by the indices (Cycles' convention,
        // docs/design/thin-glass.md): the weight is the energy.
        let e = w;
        Mean::add(&mut weight, w);
        Mean::add(&mut energy, e);
        if s.wi.z > 0.0 {
            refl += 1;
            Mean::add(&mut er, e);
        } else {
            trans += 1;
            Mean::add(&mut et, e);
        }
        if s.delta {
            delta += 1;
        } else {
            Mean::add(&mut nd, w);
        }
    }
    let n = samples as f64;
    out.weight = weight.over(samples);
    out.energy = energy.over(samples);
    out.energy_reflected = er.over(samples);
    out.energy_transmitted = et.over(samples);
    out.weight_non_delta = nd.over(samples);
    out.reflected = refl as f64 / n;
    out.transmitted = trans as f64 / n;
    out.delta = delta as f64 / n;
    out.failed = failed as f64 / n;
    out
}

/// ∫ eval(wi) dωi over the sphere by stratified uniform-sphere Monte Carlo (`strata`² cells,
/// one jittered sample each), where `eval` returns f·|cos θi|. Independent of the sampler,
/// so it checks the sampler's weights in expectation: for non-delta lobes it must agree with
/// [`Furnace::weight_non_delta`].
pub fn eval_integral(eval: impl Fn(Vec3) -> Vec3, strata: usize, seed: u64) -> Mean {
    let mut rng = rng(seed);
    let mut m = Mean::default();
    let s = strata as f32;
    for i in 0..strata {
        for j in 0..strata {
            let u = (Vec2::new(i as f32, j as f32) + rng.next_2d()) / s;
            let w = uniform_sphere(u.min(Vec2::splat(1.0 - f32::EPSILON)));
            m.add(dv(eval(w)) * (4.0 * PI));
        }
    }
    m
}

// ---------------------------------------------------------------------------------------------
// Pointwise agreement of sample with eval
// ---------------------------------------------------------------------------------------------

/// The worst disagreement between `sample` and `eval` at sampled directions.
#[derive(Clone, Copy, Debug, Default)]
pub struct Agreement {
    /// Non-delta samples compared.
    pub checked: usize,
    /// max |weight − f·cos/pdf| / max(|weight|, |f·cos/pdf|), over channels and samples.
    pub weight_rel: f64,
    /// max |pdf_sample − pdf_eval| / max of the two.
    pub pdf_rel: f64,
    /// Where the largest of the two occurred.
    pub worst_wi: Vec3,
}

/// For `samples` draws, compares each non-delta sample's weight and pdf with `eval(wi)` =
/// (f·|cos|, pdf): the pointwise form of "weight = f·cos/pdf".
pub fn sample_matches_eval(
    sample: impl Fn(Vec2, f32) -> Option<BsdfSample>,
    eval: impl Fn(Vec3) -> (Vec3, f32),
    samples: usize,
    seed: u64,
) -> Agreement {
    let rel = |a: f64, b: f64| {
        let m = a.abs().max(b.abs());
        if m == 0.0 {
            0.0
        } else {
            (a - b).abs() / m
        }
    };
    let mut rng = rng(seed);
    let mut out = Agreement::default();
    for _ in 0..samples {
        let u2 = rng.next_2d();
        let u1 = rng.next_f32();
        let Some(s) = sample(u2, u1) else { continue };
        if s.delta {
            continue;
        }
        out.checked += 1;
        let (fc, pdf) = eval(s.wi);
        let wr = if pdf > 0.0 {
            let expect = dv(fc) / pdf as f64;
            (0..3)
                .map(|k| rel(dv(s.weight)[k], expect[k]))
                .fold(0.0, f64::max)
        } else {
            1.0
        };
        let pr = rel(s.pdf as f64, pdf as f64);
        if wr.max(pr) > out.weight_rel.max(out.pdf_rel) {
            out.worst_wi = s.wi;
        }
        out.weight_rel = out.weight_rel.max(wr);
        out.pdf_rel = out.pdf_rel.max(pr);
    }
    out
}

// ---------------------------------------------------------------------------------------------
// Reciprocity
// ---------------------------------------------------------------------------------------------

/// The worst violation of reciprocity found.
#[derive(Clone, Copy, Debug, Default)]
pub struct Reciprocity {
    /// Pairs compared (both cosines away from grazing).
    pub checked: usize,
    /// Pairs where either direction gave a non-zero value.
    pub nonzero: usize,
    /// max |f(wo,wi) − r·f(wi,wo)| / max of the two, r the expected ratio.
    pub worst_rel: f64,
    pub worst_pair: (Vec3, Vec3),
    /// f(wo, wi) and r·f(wi, wo) at the worst pair (first channel).
    pub worst_values: (f32, f32),
}

/// Reciprocity of a non-delta BSDF over `pairs` random pairs, wo on the upper hemisphere and
/// wi anywhere on the sphere.
///
/// `f_cos(wo, wi)` evaluates f(wo, wi)·|cos θi| with the BSDF's frame built for `wo`; when
/// its `wo` is below the surface (as it is for the reversed call of a transmitted pair), the
/// closure must build the frame on that side (the `Frame` contract: normals turned towards
/// `wo`), e.g. by mirroring both directions in z and swapping `front`. The harness divides out
/// the cosines.
///
/// `expected_ratio(wo, wi)` is the ratio f(wo, wi) / f(wi, wo) the BSDF should have: 1 for
/// reflection. A radiance BSDF's transmission is not symmetric: f(wo, wi)/η_o² =
/// f(wi, wo)/η_i² (Veach 1997), η_i and η_o being the indices on the sides of wi and wo, so
/// the ratio is (η_o/η_i)². The closure says so, since only the test knows which side is which
/// medium.
pub fn reciprocity(
    f_cos: impl Fn(Vec3, Vec3) -> Vec3,
    expected_ratio: impl Fn(Vec3, Vec3) -> f32,
    pairs: usize,
    seed: u64,
) -> Reciprocity {
    let mut rng = rng(seed);
    let mut out = Reciprocity::default();
    for _ in 0..pairs {
        let mut wo = uniform_sphere(rng.next_2d());
        wo.z = wo.z.abs();
        let wi = uniform_sphere(rng.next_2d());
        // Near grazing, dividing out the cosine amplifies rounding, and a BSDF may cut off
        // differently either way within an ulp of the horizon.
        if wo.z.abs() < 1e-3 || wi.z.abs() < 1e-3 {
            continue;
        }
        out.checked += 1;
        let a = f_cos(wo, wi) / wi.z.abs();
        let b = f_cos(wi, wo) / wo.z.abs() * expected_ratio(wo, wi);
        if a.max_element() > 0.0 || b.max_element() > 0.0 {
            out.nonzero += 1;
        }
        for k in 0..3 {
            let m = a[k].abs().max(b[k].abs());
            let r = if m > 0.0 {
                ((a[k] - b[k]).abs() / m) as f64
            } else {
                0.0
            };
            if r > out.worst_rel {
                out.worst_rel = r;
                out.worst_pair = (wo, wi);
                out.worst_values = (a[k], b[k]);
            }
        }
    }
    out
}
