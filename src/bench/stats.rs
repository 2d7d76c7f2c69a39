//! The few statistics the bench reports: medians of repeated timings and the log–log error–time
//! lines on which renderers are compared at equal time or equal error.

/// The median of the finite values of `v` (NaN when there are none).
pub fn median(v: &[f64]) -> f64 {
    let mut s: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    if s.is_empty() {
        return f64::NAN;
    }
    s.sort_by(|a, b| a.total_cmp(b));
    let n = s.len();
    if n % 2 == 1 {
        s[n / 2]
    } else {
        0.5 * (s[n / 2 - 1] + s[n / 2])
    }
}

/// The smallest and the largest of `v`.
pub fn min_max(v: &[f64]) -> (f64, f64) {
    v.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(*x), b.max(*x))
        })
}

/// Log–log interpolation of `line` (points sorted by x) at `x`, extrapolating with the end
/// segments.
pub fn interp_loglog(line: &[(f64, f64)], x: f64) -> f64 {
    let l: Vec<(f64, f64)> = line
        .iter()
        .filter(|p| p.0 > 0.0 && p.1 > 0.0)
        .map(|p| (p.0.ln(), p.1.ln()))
        .collect();
    if l.is_empty() {
        return f64::NAN;
    }
    if l.len() == 1 {
        // One point: assume the Monte Carlo rate, error ∝ 1/time.
        return (l[0].1 - (x.ln() - l[0].0)).exp();
    }
    let x = x.ln();
    let k = if x <= l[0].0 {
        0
    } else if x >= l[l.len() - 1].0 {
        l.len() - 2
    } else {
        (0..l.len() - 1).find(|&i| x <= l[i + 1].0).unwrap_or(0)
    };
    let (a, b) = (l[k], l[k + 1]);
    let s = if b.0 > a.0 {
        (b.1 - a.1) / (b.0 - a.0)
    } else {
        -1.0
    };
    (a.1 + s * (x - a.0)).exp()
}

/// The time at which the error–time `line` (seconds, relMSE) reaches `error`: the same log–log
/// line as [`interp_loglog`], read the other way.
pub fn time_at_error(line: &[(f64, f64)], error: f64) -> f64 {
    let mut inv: Vec<(f64, f64)> = line.iter().map(|&(t, e)| (e, t)).collect();
    inv.sort_by(|a, b| a.0.total_cmp(&b.0));
    interp_loglog(&inv, error)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_and_interpolation() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), 2.5);
        let line = [(1.0, 1.0), (10.0, 0.1)];
        assert!((interp_loglog(&line, 100.0) - 0.01).abs() < 1e-9);
        assert!((interp_loglog(&line, 3.0) - 1.0 / 3.0).abs() < 1e-9);
    }

    #[test]
    fn time_at_error_inverts_the_line() {
        let line = [(1.0, 1.0), (10.0, 0.1), (100.0, 0.02)];
        for t in [0.5, 2.0, 10.0, 40.0, 300.0] {
            let e = interp_loglog(&line, t);
            assert!((time_at_error(&line, e) / t - 1.0).abs() < 1e-9, "{t}");
        }
        // One point: error ∝ 1/time both ways.
        assert!((time_at_error(&[(2.0, 0.5)], 0.25) - 4.0).abs() < 1e-9);
    }
}
