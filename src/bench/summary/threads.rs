//! The thread-scaling part of the summary: samples per second on one thread and on all, per
//! scene, and the target (n threads give at least 0.95·n times one thread's samples per
//! second: 1.9× on two).

use std::fmt::Write as _;

use super::Summary;
use crate::bench::stats::min_max;
use crate::bench::threads::CEILING;
use crate::bench::Results;

/// The share of a perfect n× speed-up the target asks for.
const EFFICIENCY: f64 = 0.95;

pub(super) fn section(s: &mut Summary, res: &Results) {
    let Some(first) = res.threads.first() else {
        return;
    };
    let n = first.threads;
    let _ = writeln!(
        s.md,
        "\n## Thread scaling ({} spp, render time only)\n\n\
         1 and {n} threads alternate {} times; samples/s are medians, the speed-up is the median of \
         each pair's ratio (its range in brackets). The {CEILING} (millions of iterations per \
         second, no memory touched) is what the host gave {n} threads of pure arithmetic in \
         the same minutes.\n\n\
         | scene | size | 1 thread M samples/s | {n} threads M samples/s | speed-up |\n\
         |---|---:|---:|---:|---:|",
        first.spp,
        first.ratios.len()
    );
    for r in &res.threads {
        let (lo, hi) = min_max(&r.ratios);
        let size = if r.scene == CEILING {
            "–".to_string()
        } else {
            format!("{}²", r.size)
        };
        let _ = writeln!(
            s.md,
            "| {} ({}) | {size} | {:.3} | {:.3} | {:.2}× ({:.2}–{:.2}) |",
            r.scene,
            r.integrator,
            r.one / 1e6,
            r.many / 1e6,
            r.speedup(),
            lo,
            hi
        );
    }
    s.md.push('\n');
    let want = EFFICIENCY * n as f64;
    let ceiling = res.threads.iter().find(|r| r.scene == CEILING);
    let scenes = || res.threads.iter().filter(|r| r.scene != CEILING);
    let Some(worst) = scenes().min_by(|a, b| a.speedup().total_cmp(&b.speedup())) else {
        return;
    };
    let host = ceiling.map_or(String::new(), |c| {
        format!("; the {CEILING} got {:.2}× from the host", c.speedup())
    });
    s.target(
        format!("{n} threads give ≥ {want:.2}× the samples/s of 1 thread on every scene"),
        Some(worst.speedup() >= want),
        format!(
            "worst {:.2}× ({}); {}{host}",
            worst.speedup(),
            worst.scene,
            scenes()
                .map(|r| format!("{} {:.2}×", r.scene, r.speedup()))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bench::threads::ThreadsResult;

    /// A row of `one` and `many` M samples/s.
    fn result(scene: &'static str, one: f64, many: f64) -> ThreadsResult {
        ThreadsResult {
            scene,
            integrator: "path",
            size: 64,
            spp: 16,
            threads: 2,
            one: one * 1e6,
            many: many * 1e6,
            ratios: vec![many / one],
        }
    }

    /// The target holds only when every scene reaches 0.95·n, and names the worst.
    #[test]
    fn target_needs_every_scene_and_names_the_worst() {
        let verdict = |rows: Vec<ThreadsResult>| {
            let mut s = Summary {
                md: String::new(),
                targets: Vec::new(),
            };
            let res = Results {
                threads: rows,
                ..Default::default()
            };
            section(&mut s, &res);
            let t = s.targets.pop().expect("a target");
            (t.pass, t.detail, s.md)
        };
        let (pass, detail, md) = verdict(vec![
            result(CEILING, 1.0, 1.8),
            result("a", 1.0, 1.95),
            result("b", 2.0, 3.7),
        ]);
        assert_eq!(pass, Some(false));
        assert!(detail.starts_with("worst 1.85× (b)"), "{detail}");
        assert!(
            detail.ends_with("a 1.95×, b 1.85×; the register-only loop got 1.80× from the host"),
            "the loop is reported beside the scenes, not judged: {detail}"
        );
        assert!(md.contains("| register-only loop (path) | – |"), "{md}");
        assert!(
            md.contains("| b (path) | 64² | 2.000 | 3.700 | 1.85× (1.85–1.85) |"),
            "{md}"
        );
        let (pass, _, _) = verdict(vec![result("a", 1.0, 1.95), result("b", 2.0, 3.8)]);
        assert_eq!(pass, Some(true));
        let mut s = Summary {
            md: String::new(),
            targets: Vec::new(),
        };
        section(&mut s, &Results::default());
        assert!(
            s.targets.is_empty() && s.md.is_empty(),
            "no rows, no section"
        );
    }
}
