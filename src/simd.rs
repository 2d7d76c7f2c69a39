//! The one CPU-feature dispatch point: a [`Kernel`] (a render tile, a batch of traversal rays)
//! runs in the copy compiled for the widest instruction set the CPU has.
//!
//! [`dispatch`] is multiversioned (the `multiversion` crate): it is compiled for x86-64-v4
//! (AVX-512), x86-64-v3 (AVX2, FMA, BMI) and the portable baseline, and everything a kernel's
//! `#[inline(always)]` `run` inlines (the per-ray functions are) is compiled into each copy,
//! with that copy's instruction set.
//!
//! The lane type [`Lane`] lets one formula run on one value (`f32`) or on eight ([`Wide`]):
//! the ray–triangle test is written once, generic over it, and tests one triangle in the BVH's
//! leaves and eight in a small scene's packets (`accel::flat`). Which eight-lane type a copy
//! uses is its [`Isa`], the type parameter of [`Kernel::run`]: the portable copy runs [`F8`],
//! plain loops over eight floats; the AVX2 and AVX-512 copies run 256-bit AVX registers. (Left
//! to the compiler, the loops became 128-bit operations with spills even in the AVX2 copy:
//! `docs/design/cpu-dispatch.md`.)
//!
//! The image does not depend on the copy: Rust never contracts `a * b + c` into a fused
//! multiply-add, and the wider instructions compute the same IEEE operations, so every copy
//! rounds identically (`tests/render.rs` renders with each). See `docs/design/cpu-dispatch.md`.

// Lane loops index arrays by the lane number on purpose: that is the form the compiler
// vectorises.
#![allow(clippy::needless_range_loop)]

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Not, Sub};
use std::sync::OnceLock;

use multiversion::multiversion;

/// Work to run in the widest compiled copy. `run` must be `#[inline(always)]`, so that its
/// body is compiled into each copy of [`dispatch`]; `I` is that copy's instruction set, to be
/// passed on to the per-ray functions that compute in lanes.
pub trait Kernel {
    type Output;
    fn run<I: Isa>(self) -> Self::Output;
}

/// The lane types of one copy of [`dispatch`]. Only this module names the implementations:
/// [`Portable`] for callers outside a kernel, the AVX one only in the copies compiled for it.
/// Sealed: an implementation claiming `AVX2` elsewhere would run AVX2 code on any CPU.
pub trait Isa: sealed::Sealed + Copy + 'static {
    /// Eight `f32` lanes.
    type W: Wide;
    /// Whether the copy runs on AVX2 (code for it, e.g. the BVH node test, may run).
    const AVX2: bool;
}

mod sealed {
    /// Implemented by this module's instruction sets only.
    pub trait Sealed {}
}

/// The portable instruction set: eight lanes as loops ([`F8`]).
#[derive(Clone, Copy, Debug)]
pub enum Portable {}

impl sealed::Sealed for Portable {}

impl Isa for Portable {
    type W = F8;
    const AVX2: bool = false;
}

/// A number type the per-ray math is generic over: one `f32`, or eight in [`F8`]. The
/// operations are IEEE single precision lane by lane, so a lane of `F8` computes what `f32`
/// computes, bit for bit.
pub trait Lane:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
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

/// Eight lanes in a register (or two): the packet type of one instruction set.
pub trait Wide: Lane<Mask = Self::Flags> {
    /// The mask type, whose lanes' flags read as bits.
    type Flags: Copy
        + BitAnd<Output = Self::Flags>
        + BitOr<Output = Self::Flags>
        + Not<Output = Self::Flags>
        + Bits;
    /// The lanes of `a`.
    fn load(a: &F8) -> Self;
    /// The lanes as an array.
    fn to_array(self) -> [f32; 8];
}

/// A mask's flags as bits: lane i's as bit i.
pub trait Bits {
    fn bits(self) -> u32;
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

impl Bits for M8 {
    #[inline(always)]
    fn bits(self) -> u32 {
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
lanewise!(F8, Div, div, /, 0.0);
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

impl Wide for F8 {
    type Flags = M8;
    #[inline(always)]
    fn load(a: &F8) -> Self {
        *a
    }
    #[inline(always)]
    fn to_array(self) -> [f32; 8] {
        self.0
    }
}

/// Eight lanes in one AVX register, for the copies of [`dispatch`] compiled with AVX2.
///
/// Each operation is one intrinsic in an always-inlined function without target features:
/// inlined into a copy compiled with AVX, the intrinsic becomes one instruction. Sound because
/// only [`dispatched`] names [`Avx`], in the copies whose target has AVX2 (and the CPU was
/// checked before one runs); nothing else can make an [`A8`].
#[cfg(target_arch = "x86_64")]
mod avx {
    use std::arch::x86_64::*;
    use std::ops::{Add, BitAnd, BitOr, Div, Mul, Not, Sub};

    use super::{Bits, Isa, Lane, Wide, F8};

    #[derive(Clone, Copy, Debug)]
    pub enum Avx {}

    impl super::sealed::Sealed for Avx {}

    impl Isa for Avx {
        type W = A8;
        const AVX2: bool = true;
    }

    /// Eight `f32` lanes.
    #[derive(Clone, Copy, Debug)]
    pub struct A8(__m256);

    /// Eight flags: all ones or all zeros per lane.
    #[derive(Clone, Copy, Debug)]
    pub struct A8Mask(__m256);

    macro_rules! op {
        ($t:ident, $trait:ident, $f:ident, $intr:ident) => {
            impl $trait for $t {
                type Output = $t;
                #[inline(always)]
                fn $f(self, o: $t) -> $t {
                    // SAFETY: see the module comment.
                    $t(unsafe { $intr(self.0, o.0) })
                }
            }
        };
    }
    op!(A8, Add, add, _mm256_add_ps);
    op!(A8, Sub, sub, _mm256_sub_ps);
    op!(A8, Mul, mul, _mm256_mul_ps);
    op!(A8, Div, div, _mm256_div_ps);
    op!(A8Mask, BitAnd, bitand, _mm256_and_ps);
    op!(A8Mask, BitOr, bitor, _mm256_or_ps);

    impl Not for A8Mask {
        type Output = A8Mask;
        #[inline(always)]
        fn not(self) -> A8Mask {
            // SAFETY: see the module comment.
            unsafe {
                let ones = _mm256_castsi256_ps(_mm256_set1_epi32(-1));
                A8Mask(_mm256_xor_ps(self.0, ones))
            }
        }
    }

    impl Bits for A8Mask {
        #[inline(always)]
        fn bits(self) -> u32 {
            // SAFETY: see the module comment.
            unsafe { _mm256_movemask_ps(self.0) as u32 }
        }
    }

    /// Ordered, quiet comparisons: false where either lane is NaN, as `f32`'s operators.
    macro_rules! compare {
        ($f:ident, $pred:ident) => {
            #[inline(always)]
            fn $f(self, o: Self) -> A8Mask {
                // SAFETY: see the module comment.
                A8Mask(unsafe { _mm256_cmp_ps::<$pred>(self.0, o.0) })
            }
        };
    }

    impl Lane for A8 {
        type Mask = A8Mask;
        #[inline(always)]
        fn splat(x: f32) -> Self {
            // SAFETY: see the module comment.
            A8(unsafe { _mm256_set1_ps(x) })
        }
        compare!(lt, _CMP_LT_OQ);
        compare!(gt, _CMP_GT_OQ);
        compare!(eq, _CMP_EQ_OQ);
    }

    impl Wide for A8 {
        type Flags = A8Mask;
        #[inline(always)]
        fn load(a: &F8) -> Self {
            // SAFETY: see the module comment; `F8` is 32-byte aligned.
            A8(unsafe { _mm256_load_ps(a.0.as_ptr()) })
        }
        #[inline(always)]
        fn to_array(self) -> [f32; 8] {
            let mut r = F8::default();
            // SAFETY: see the module comment; `F8` is 32-byte aligned.
            unsafe { _mm256_store_ps(r.0.as_mut_ptr(), self.0) };
            r.0
        }
    }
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
        return k.run::<Portable>();
    }
    dispatched(k)
}

#[multiversion(targets(
    "x86_64+avx+avx2+bmi1+bmi2+fma+lzcnt+movbe+popcnt+avx512f+avx512bw+avx512cd+avx512dq+avx512vl",
    "x86_64+avx+avx2+bmi1+bmi2+fma+lzcnt+movbe+popcnt",
))]
fn dispatched<K: Kernel>(k: K) -> K::Output {
    multiversion::target::match_target! {
        "x86_64+avx2" => k.run::<avx::Avx>(),
        _ => k.run::<Portable>(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Sum<'a>(&'a [f32]);
    impl Kernel for Sum<'_> {
        type Output = f32;
        #[inline(always)]
        fn run<I: Isa>(self) -> f32 {
            self.0.iter().sum()
        }
    }

    #[test]
    fn every_copy_computes_the_same() {
        let v: Vec<f32> = (0..1000).map(|i| (i as f32).sqrt()).collect();
        assert_eq!(
            dispatch(Sum(&v)).to_bits(),
            Sum(&v).run::<Portable>().to_bits()
        );
        assert!(level() <= Level::Avx512);
    }
}
