//! The one CPU-feature dispatch point: a [`Kernel`] (a render tile, a batch of traversal rays)
//! runs in the copy compiled for the widest instruction set the CPU has.
//!
//! [`dispatch`] is multiversioned (the `multiversion` crate): it is compiled for x86-64-v4
//! (AVX-512), x86-64-v3 (AVX2, FMA, BMI) and the portable baseline, and everything a kernel's
//! `#[inline(always)]` `run` inlines (the per-ray functions are) is compiled into each copy,
//! where the compiler vectorises the lane loops at that width.
//!
//! The image does not depend on the copy: Rust never contracts `a * b + c` into a fused
//! multiply-add, and the wider instructions compute the same IEEE operations, so every copy
//! rounds identically (`tests/render.rs` renders with each). See `docs/design/cpu-dispatch.md`.

use std::sync::OnceLock;

use multiversion::multiversion;

/// Work to run in the widest compiled copy. `run` must be `#[inline(always)]`, so that its
/// body is compiled into each copy of [`dispatch`].
pub trait Kernel {
    type Output;
    fn run(self) -> Self::Output;
}

/// Which copy of [`dispatch`] runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Level {
    /// The portable baseline (x86-64 SSE2, or another architecture's default).
    Portable,
    /// x86-64-v3: AVX2, BMI1/2, FMA, LZCNT, MOVBE.
    Avx2,
    /// x86-64-v4: v3 and AVX-512 F, BW, CD, DQ, VL.
    Avx512,
}

impl Level {
    /// The name in the benchmark's summary.
    pub fn name(self) -> &'static str {
        match self {
            Level::Portable => "portable",
            Level::Avx2 => "x86-64-v3 (AVX2)",
            Level::Avx512 => "x86-64-v4 (AVX-512)",
        }
    }
}

/// Whether `SNELL_SIMD=baseline` asks for the portable copy (to compare it with the wider
/// ones, which must give the same image). Read once.
pub fn forced_portable() -> bool {
    static OFF: OnceLock<bool> = OnceLock::new();
    *OFF.get_or_init(|| std::env::var("SNELL_SIMD").is_ok_and(|v| v.eq_ignore_ascii_case("baseline")))
}

/// The copy [`dispatch`] runs in this process.
pub fn level() -> Level {
    if forced_portable() {
        return Level::Portable;
    }
    detected()
}

#[multiversion(targets(
    "x86_64+avx+avx2+bmi1+bmi2+fma+lzcnt+movbe+popcnt+avx512f+avx512bw+avx512cd+avx512dq+avx512vl",
    "x86_64+avx+avx2+bmi1+bmi2+fma+lzcnt+movbe+popcnt",
))]
fn detected() -> Level {
    // Asks the copy that multiversion's detection picked which one it is, so that `level`
    // cannot disagree with `dispatch`.
    multiversion::target::match_target! {
        "x86_64+avx512f" => Level::Avx512,
        "x86_64+avx2" => Level::Avx2,
        _ => Level::Portable,
    }
}

/// Runs `k` in the widest copy the CPU supports (the portable one under `SNELL_SIMD=baseline`).
#[inline]
pub fn dispatch<K: Kernel>(k: K) -> K::Output {
    if forced_portable() {
        return k.run();
    }
    dispatched(k)
}

#[multiversion(targets(
    "x86_64+avx+avx2+bmi1+bmi2+fma+lzcnt+movbe+popcnt+avx512f+avx512bw+avx512cd+avx512dq+avx512vl",
    "x86_64+avx+avx2+bmi1+bmi2+fma+lzcnt+movbe+popcnt",
))]
fn dispatched<K: Kernel>(k: K) -> K::Output {
    k.run()
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Sum<'a>(&'a [f32]);
    impl Kernel for Sum<'_> {
        type Output = f32;
        #[inline(always)]
        fn run(self) -> f32 {
            self.0.iter().sum()
        }
    }

    #[test]
    fn every_copy_computes_the_same() {
        let v: Vec<f32> = (0..1000).map(|i| (i as f32).sqrt()).collect();
        assert_eq!(dispatch(Sum(&v)).to_bits(), Sum(&v).run().to_bits());
        assert!(level() <= Level::Avx512);
    }
}
