//! The one CPU-feature dispatch point: a [`Kernel`] (a render tile, a batch of traversal rays)
//! runs in the copy compiled for the widest instruction set the CPU has.
//!
//! [`dispatch`] is multiversioned (the `multiversion` crate): it is compiled for x86-64-v4
//! (AVX-512), x86-64-v3 (AVX2, FMA, BMI) and the portable baseline, and everything a kernel's
//! `#[inline(always)]` `run` inlines (the per-ray functions are) is compiled into each copy,
//! where the compiler vectorises the lane loops at that width.
//!
//! The lane type [`Lane`] lets one formula run on one value (`f32`) or on eight ([`F8`]): the
//! ray–triangle test is written once, generic over it, and tests one triangle in the BVH's
//! leaves and eight in a small scene's packets (`accel::flat`). `F8`'s operations are plain
//! loops over eight floats, which the compiler turns into one AVX2 instruction inside the
//! AVX2 and AVX-512 copies of [`dispatch`] and into two SSE instructions in the portable one.
//!
//! The image does not depend on the copy: Rust never contracts `a * b + c` into a fused
//! multiply-add, and the wider instructions compute the same IEEE operations, so every copy
//! rounds identically (`tests/render.rs` renders with each). See `docs/design/cpu-dispatch.md`.

// Lane loops index arrays by the lane number on purpose: that is the form the compiler
// vectorises.
#![allow(clippy::needless_range_loop)]

use std::ops::{Add, BitAnd, BitOr, Mul, Not, Sub};
use std::sync::OnceLock;

use multiversion::multiversion;

/// Work to run in the widest compiled copy. `run` must be `#[inline(always)]`, so that its
/// body is compiled into each copy of [`dispatch`].
pub trait Kernel {
    type Output;
    fn run(self) -> Self::Output;
}

/// A number type the per-ray math is generic over: one `f32`, or eight in [`F8`]. The
/// operations are IEEE single precision lane by lane, so a lane of `F8` computes what `f32`
/// computes, bit for bit.
pub trait Lane: Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> {
    /// One flag per lane.
    type Mask: Copy
        + BitAnd<Output = Self::Mask>
        + BitOr<Output = Self::Mask>
        + Not<Output = Self::Mask>;
    fn splat(x: f32) -> Self;
    fn lt(self, o: Self) -> Self::Mask;
    fn gt(self, o: Self) -> Self::Mask;
    fn eq(self, o: Self) -> Self::Mask;
}

impl Lane for f32 {
    type Mask = bool;
    #[inline(always)]
    fn splat(x: f32) -> Self {
        x
    }
    #[inline(always)]
    fn lt(self, o: Self) -> bool {
        self < o
    }
    #[inline(always)]
    fn gt(self, o: Self) -> bool {
        self > o
    }
    #[inline(always)]
    fn eq(self, o: Self) -> bool {
        self == o
    }
}

/// Eight `f32` lanes, aligned for one 256-bit load.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(32))]
pub struct F8(pub [f32; 8]);

/// Eight flags, one per lane of an [`F8`]: all ones or all zeros, the form a vector
/// comparison gives (as `bool`s the compiler packed and unpacked bytes around every operation).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[repr(C, align(32))]
pub struct M8(pub [u32; 8]);

impl M8 {
    /// Lane i's flag as bit i (one move-mask instruction).
    #[inline(always)]
    pub fn bits(self) -> u32 {
        let mut b = 0;
        for i in 0..8 {
            b |= (self.0[i] >> 31) << i;
        }
        b
    }
}

/// Lane-wise `$op` of two eight-lane values (a loop, which the compiler vectorises).
macro_rules! lanewise {
    ($t:ident, $trait:ident, $f:ident, $op:tt, $zero:expr) => {
        impl $trait for $t {
            type Output = $t;
            #[inline(always)]
            fn $f(self, o: $t) -> $t {
                let mut r = [$zero; 8];
                for i in 0..8 {
                    r[i] = self.0[i] $op o.0[i];
                }
                $t(r)
            }
        }
    };
}
lanewise!(F8, Add, add, +, 0.0);
lanewise!(F8, Sub, sub, -, 0.0);
lanewise!(F8, Mul, mul, *, 0.0);
lanewise!(M8, BitAnd, bitand, &, 0);
lanewise!(M8, BitOr, bitor, |, 0);

impl Not for M8 {
    type Output = M8;
    #[inline(always)]
    fn not(self) -> M8 {
        let mut r = [0; 8];
        for i in 0..8 {
            r[i] = !self.0[i];
        }
        M8(r)
    }
}

/// Lane-wise comparison of two eight-lane values.
macro_rules! compare {
    ($f:ident, $op:tt) => {
        #[inline(always)]
        fn $f(self, o: Self) -> M8 {
            let mut r = [0u32; 8];
            for i in 0..8 {
                r[i] = ((self.0[i] $op o.0[i]) as u32).wrapping_neg();
            }
            M8(r)
        }
    };
}

impl Lane for F8 {
    type Mask = M8;
    #[inline(always)]
    fn splat(x: f32) -> Self {
        F8([x; 8])
    }
    compare!(lt, <);
    compare!(gt, >);
    compare!(eq, ==);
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
    *OFF.get_or_init(|| {
        std::env::var("SNELL_SIMD").is_ok_and(|v| v.eq_ignore_ascii_case("baseline"))
    })
}

/// The copy [`dispatch`] runs in this process (detected once).
#[inline]
pub fn level() -> Level {
    static LEVEL: OnceLock<Level> = OnceLock::new();
    *LEVEL.get_or_init(|| {
        if forced_portable() {
            Level::Portable
        } else {
            detected()
        }
    })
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
