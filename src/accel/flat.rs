//! Exhaustive ray queries for small scenes: every triangle tested, four at a time.
//!
//! A CWBVH query has a fixed cost (ray set-up, stack, eight-wide node tests, the callback per
//! primitive) that dominates when the tree is two or three nodes deep: on the 14-primitive
//! emissive room a closest-hit ray cost ≈ 1 150 instructions of which ≈ 220 were primitive
//! tests (callgrind, `docs/performance.md`). Below [`FLAT_MAX_PRIMITIVES`] the scene's
//! triangles are instead stored four to a packet in structure-of-arrays form and tested with
//! the watertight test evaluated in four SIMD lanes.
//!
//! The lanes compute exactly the operations of [`triangle::intersect_watertight`] in the same
//! order (no fused multiply-add: Rust does not contract), so a lane's t and barycentrics are
//! bit-identical to the scalar test's. A lane whose edge function rounds to exactly zero is
//! re-tested by the scalar test, which decides it in f64. The BVH oracle test holds for this
//! path too: it returns what brute force over every primitive returns.
//!
//! On CPUs with AVX-512 the same test runs on sixteen lanes, and on CPUs with AVX2 on eight
//! (`wide`): the 12 triangles of the benchmark room are one or two packets instead of three.
//! The lanes are the same IEEE operations in the same order, so their results are the
//! four-lane (and scalar) results bit for bit.

use glam::{BVec4A, Vec3, Vec4};

use super::{is_sphere, sphere, triangle};
use triangle::RayShear;

/// Scenes with at most this many primitives are queried exhaustively instead of through
/// the BVH: a packet costs ≈ 100 instructions (callgrind), a CWBVH closest-hit query on the
/// 14-primitive room ≈ 1 000 without its primitive tests, so eight packets still win.
pub const FLAT_MAX_PRIMITIVES: usize = 32;

/// Four triangles, vertex-major: `p[vertex][axis]` holds that coordinate of the four.
#[derive(Clone, Copy, Debug)]
struct Packet {
    p: [[Vec4; 3]; 3],
    /// BVH slots of the four lanes; unused lanes repeat lane 0 (they are masked out).
    slot: [u32; 4],
    /// Bit i set: lane i holds a triangle.
    valid: u32,
}

/// The small-scene index: triangles in packets, spheres in a list.
#[derive(Clone, Debug)]
pub(super) struct Flat {
    /// The triangles four to a packet, when no wider test is in use.
    packets: Vec<Packet>,
    /// The same triangles eight to a packet, when the eight-lane test is in use (AVX2 but
    /// not AVX-512 detected at build time; empty otherwise).
    #[cfg(target_arch = "x86_64")]
    eight: Vec<wide::Packet8>,
    /// The same triangles sixteen to a packet, when the sixteen-lane test is in use (AVX-512
    /// detected at build time; empty otherwise).
    #[cfg(target_arch = "x86_64")]
    sixteen: Vec<wide::Packet16>,
    /// (slot, centre, radius).
    spheres: Vec<(u32, Vec3, f32)>,
}

/// The result of a closest-hit query: slot, distance, and the barycentrics for a triangle.
pub(super) struct FlatHit {
    pub slot: u32,
    pub t: f32,
    pub b: Option<[f32; 3]>,
}

impl Flat {
    /// Packs the primitives of `data` (indexed by slot), for the widest test this CPU runs.
    pub fn new(data: &[[Vec3; 3]]) -> Self {
        Self::with_lanes(data, widest_lanes())
    }

    /// Packs the primitives of `data` for the test on `lanes` lanes (4, 8 or 16; capped at
    /// the widest this CPU runs).
    pub fn with_lanes(data: &[[Vec3; 3]], lanes: usize) -> Self {
        Self::with_lanes_where(data, lanes, |_| true)
    }

    /// Packs the primitives of `data` whose slot `keep` accepts, for the widest test this CPU
    /// runs.
    pub fn new_where(data: &[[Vec3; 3]], keep: impl Fn(usize) -> bool) -> Self {
        Self::with_lanes_where(data, widest_lanes(), keep)
    }

    /// [`Flat::with_lanes`] over the slots that `keep` accepts.
    pub fn with_lanes_where(
        data: &[[Vec3; 3]],
        lanes: usize,
        keep: impl Fn(usize) -> bool,
    ) -> Self {
        let mut tris = Vec::new();
        let mut spheres = Vec::new();
        for (slot, v) in data.iter().enumerate() {
            if !keep(slot) {
                continue;
            }
            if is_sphere(v) {
                spheres.push((slot as u32, v[0], v[1].x));
            } else {
                tris.push(slot as u32);
            }
        }
        let lanes = lanes.min(widest_lanes());
        #[cfg(target_arch = "x86_64")]
        let (eight, sixteen): (Vec<_>, Vec<_>) = match lanes {
            16 => (
                Vec::new(),
                tris.chunks(16)
                    .map(|c| wide::Packet16::new(c, data))
                    .collect(),
            ),
            8 => (
                tris.chunks(8)
                    .map(|c| wide::Packet8::new(c, data))
                    .collect(),
                Vec::new(),
            ),
            _ => (Vec::new(), Vec::new()),
        };
        #[cfg(target_arch = "x86_64")]
        let wide_in_use = !(eight.is_empty() && sixteen.is_empty());
        #[cfg(not(target_arch = "x86_64"))]
        let wide_in_use = {
            let _ = lanes;
            false
        };
        let packets = if wide_in_use {
            Vec::new()
        } else {
            tris.chunks(4)
                .map(|c| {
                    let (p, slot, valid) = gather(c, data, Vec4::from_array);
                    Packet { p, slot, valid }
                })
                .collect()
        };
        Flat {
            packets,
            #[cfg(target_arch = "x86_64")]
            eight,
            #[cfg(target_arch = "x86_64")]
            sixteen,
            spheres,
        }
    }

    /// How many primitives are packed.
    #[cfg(test)]
    pub fn primitives(&self) -> usize {
        #[cfg(target_arch = "x86_64")]
        let n = self.eight.iter().map(|p| p.count()).sum::<usize>()
            + self.sixteen.iter().map(|p| p.count()).sum::<usize>();
        #[cfg(not(target_arch = "x86_64"))]
        let n = 0;
        n + self
            .packets
            .iter()
            .map(|p| p.valid.count_ones() as usize)
            .sum::<usize>()
            + self.spheres.len()
    }

    /// How many lanes the queries' triangle test runs on.
    #[cfg(test)]
    pub fn lanes(&self) -> usize {
        #[cfg(target_arch = "x86_64")]
        if !self.sixteen.is_empty() {
            return 16;
        } else if !self.eight.is_empty() {
            return 8;
        }
        4
    }

    /// The closest hit in (0, `tmax`), skipping slot `skip`.
    #[inline(always)]
    pub fn closest(
        &self,
        o: Vec3,
        d: Vec3,
        sh: &RayShear,
        skip: u32,
        data: &[[Vec3; 3]],
        mut tmax: f32,
    ) -> Option<FlatHit> {
        #[cfg(target_arch = "x86_64")]
        if !self.sixteen.is_empty() || !self.eight.is_empty() {
            // SAFETY: `sixteen` is only filled when the CPU has AVX-512F, `eight` when it
            // has AVX2.
            let (mut best, t) = unsafe {
                if !self.sixteen.is_empty() {
                    wide::closest(&self.sixteen, o, sh, skip, data, tmax)
                } else {
                    wide::closest(&self.eight, o, sh, skip, data, tmax)
                }
            };
            tmax = t;
            self.closest_sphere(o, d, &mut best, tmax);
            return best;
        }
        let mut best: Option<FlatHit> = None;
        let lanes = Lanes::new(o, sh);
        for pk in &self.packets {
            let h = lanes.test(pk, tmax);
            let lanes_used = pk.valid & !skip_mask(pk, skip);
            // A zero-edge lane's f32 result is not final either way: re-test it.
            let retest = lanes_used & h.zero;
            let mut live = h.hit & lanes_used & !h.zero;
            let t = h.t.to_array();
            while live != 0 {
                let i = live.trailing_zeros() as usize;
                live &= live - 1;
                if t[i] < tmax {
                    tmax = t[i];
                    let inv = h.inv.to_array()[i];
                    best = Some(FlatHit {
                        slot: pk.slot[i],
                        t: t[i],
                        b: Some([
                            h.u.to_array()[i] * inv,
                            h.v.to_array()[i] * inv,
                            h.w.to_array()[i] * inv,
                        ]),
                    });
                }
            }
            retest_closest(retest, &pk.slot, o, sh, data, &mut tmax, &mut best);
        }
        self.closest_sphere(o, d, &mut best, tmax);
        best
    }

    /// The spheres' part of [`Flat::closest`].
    #[inline(always)]
    fn closest_sphere(&self, o: Vec3, d: Vec3, best: &mut Option<FlatHit>, mut tmax: f32) {
        for &(s, c, r) in &self.spheres {
            if let Some(t) = sphere::intersect(o, d, c, r, 0.0, tmax) {
                tmax = t;
                *best = Some(FlatHit {
                    slot: s,
                    t,
                    b: None,
                });
            }
        }
    }

    /// Whether anything lies in (0, `tmax`), skipping slot `skip`.
    #[inline(always)]
    pub fn any(
        &self,
        o: Vec3,
        d: Vec3,
        sh: &RayShear,
        skip: u32,
        data: &[[Vec3; 3]],
        tmax: f32,
    ) -> bool {
        // Spheres first: in a room they are what blocks most shadow rays.
        if self.any_sphere(o, d, tmax) {
            return true;
        }
        #[cfg(target_arch = "x86_64")]
        if !self.sixteen.is_empty() {
            // SAFETY: `sixteen` is only filled when the CPU has AVX-512F.
            return unsafe { wide::any(&self.sixteen, o, sh, skip, data, tmax) };
        }
        #[cfg(target_arch = "x86_64")]
        if !self.eight.is_empty() {
            // SAFETY: `eight` is only filled when the CPU has AVX2.
            return unsafe { wide::any(&self.eight, o, sh, skip, data, tmax) };
        }
        let lanes = Lanes::new(o, sh);
        for pk in &self.packets {
            let h = lanes.test(pk, tmax);
            let lanes_used = pk.valid & !skip_mask(pk, skip);
            if h.hit & lanes_used & !h.zero != 0 {
                return true;
            }
            if retest_any(lanes_used & h.zero, &pk.slot, o, sh, data, tmax) {
                return true;
            }
        }
        false
    }

    /// The spheres' part of [`Flat::any`].
    #[inline(always)]
    fn any_sphere(&self, o: Vec3, d: Vec3, tmax: f32) -> bool {
        self.spheres
            .iter()
            .any(|&(_, c, r)| sphere::intersect(o, d, c, r, 0.0, tmax).is_some())
    }
}

/// The widest triangle test this CPU runs: 16 lanes with AVX-512F, 8 with AVX2, else 4;
/// always 4 when `SNELL_SIMD=baseline` asks for the portable code everywhere (as for the
/// render loop, `render::simd_level`).
pub fn widest_lanes() -> usize {
    #[cfg(target_arch = "x86_64")]
    {
        static LANES: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
        *LANES.get_or_init(|| {
            if super::simd_forced_baseline() {
                4
            } else if std::arch::is_x86_feature_detected!("avx512f") {
                16
            } else if std::arch::is_x86_feature_detected!("avx2") {
                8
            } else {
                4
            }
        })
    }
    #[cfg(not(target_arch = "x86_64"))]
    4
}

/// The triangles of slots `slots` (1 to `N`) for a packet of `N` lanes: coordinates
/// vertex-major (`p[vertex][axis]`, one lane value `lane(..)` each), slots, and the valid-lane
/// bits. Unused lanes repeat lane 0 (they are masked out).
fn gather<const N: usize, L>(
    slots: &[u32],
    data: &[[Vec3; 3]],
    lane: impl Fn([f32; N]) -> L,
) -> ([[L; 3]; 3], [u32; N], u32) {
    let slot: [u32; N] = std::array::from_fn(|i| slots.get(i).copied().unwrap_or(slots[0]));
    let p = [0, 1, 2]
        .map(|vert| [0, 1, 2].map(|axis| lane(slot.map(|s| data[s as usize][vert][axis]))));
    (p, slot, (1u32 << slots.len()) - 1)
}

/// The scalar test on the lanes in `mask` (bit i: slot `slots[i]`), whose edge functions
/// rounded to zero: lowers `tmax` and sets `best` for each closer hit, in lane order.
#[inline(always)]
fn retest_closest(
    mut mask: u32,
    slots: &[u32],
    o: Vec3,
    sh: &RayShear,
    data: &[[Vec3; 3]],
    tmax: &mut f32,
    best: &mut Option<FlatHit>,
) {
    while mask != 0 {
        let i = mask.trailing_zeros() as usize;
        mask &= mask - 1;
        let s = slots[i];
        if let Some(h) = triangle::intersect_watertight(o, sh, &data[s as usize], 0.0, *tmax) {
            *tmax = h.t;
            *best = Some(FlatHit {
                slot: s,
                t: h.t,
                b: Some(h.b),
            });
        }
    }
}

/// Whether the scalar test finds a hit below `tmax` on any lane in `mask` (as
/// [`retest_closest`]).
#[inline(always)]
fn retest_any(
    mut mask: u32,
    slots: &[u32],
    o: Vec3,
    sh: &RayShear,
    data: &[[Vec3; 3]],
    tmax: f32,
) -> bool {
    while mask != 0 {
        let i = mask.trailing_zeros() as usize;
        mask &= mask - 1;
        if triangle::intersect_watertight(o, sh, &data[slots[i] as usize], 0.0, tmax).is_some() {
            return true;
        }
    }
    false
}

/// Lanes of `pk` holding slot `skip`.
#[inline(always)]
fn skip_mask(pk: &Packet, skip: u32) -> u32 {
    if skip == u32::MAX {
        return 0;
    }
    (pk.slot[0] == skip) as u32
        | ((pk.slot[1] == skip) as u32) << 1
        | ((pk.slot[2] == skip) as u32) << 2
        | ((pk.slot[3] == skip) as u32) << 3
}

/// The ray's constants splatted across four lanes.
struct Lanes {
    k: [usize; 3],
    o: [Vec4; 3],
    s: [Vec4; 3],
}

/// Four lanes' results: hit bits, bits of lanes to re-test in scalar (an edge function
/// rounded to zero), and the test's values.
struct LaneHits {
    hit: u32,
    zero: u32,
    t: Vec4,
    u: Vec4,
    v: Vec4,
    w: Vec4,
    inv: Vec4,
}

impl Lanes {
    #[inline(always)]
    fn new(o: Vec3, sh: &RayShear) -> Self {
        let (k, s) = sh.parts();
        let o = o.to_array();
        Lanes {
            k,
            o: k.map(|a| Vec4::splat(o[a])),
            s: s.map(Vec4::splat),
        }
    }

    /// The watertight test on four lanes.
    #[inline(always)]
    fn test(&self, pk: &Packet, tmax: f32) -> LaneHits {
        let [kx, ky, kz] = self.k;
        // As RayShear::apply, lane-wise.
        let shear = |vert: usize| {
            let p = &pk.p[vert];
            let z = p[kz] - self.o[2];
            (
                (p[kx] - self.o[0]) - self.s[0] * z,
                (p[ky] - self.o[1]) - self.s[1] * z,
                self.s[2] * z,
            )
        };
        let (ax, ay, az) = shear(0);
        let (bx, by, bz) = shear(1);
        let (cx, cy, cz) = shear(2);
        let u = cx * by - cy * bx;
        let v = ax * cy - ay * cx;
        let w = bx * ay - by * ax;
        let zero = Vec4::ZERO;
        let z = u.cmpeq(zero) | v.cmpeq(zero) | w.cmpeq(zero);
        let neg = u.cmplt(zero) | v.cmplt(zero) | w.cmplt(zero);
        let pos = u.cmpgt(zero) | v.cmpgt(zero) | w.cmpgt(zero);
        let det = u + v + w;
        let inv = Vec4::ONE / det;
        let t = (u * az + v * bz + w * cz) * inv;
        let inside: BVec4A = !(neg & pos) & det.cmpne(zero);
        let in_range = t.cmpgt(zero) & t.cmplt(Vec4::splat(tmax));
        LaneHits {
            hit: (inside & in_range).bitmask(),
            zero: z.bitmask(),
            t,
            u,
            v,
            w,
            inv,
        }
    }
}

/// The eight- and sixteen-lane forms of the packet test (AVX2, AVX-512F).
///
/// Their functions are always inlined rather than compiled with `#[target_feature]` (which
/// cannot be combined with `#[inline(always)]`): in the render loop's x86-64-v3 and v4 copies
/// (`render::accumulate_v3`, `accumulate_v4`) they become AVX2 and AVX-512 code inside the
/// loop. As calls, they cost 5 % of the emissive room's time (the loop spilled its vector
/// registers around each). Inlined into code compiled without those features (a narrower
/// loop copy when a test caps the loop, unit tests), each intrinsic is a call instead: slower,
/// same results. Every caller must run on a CPU with the packet's features, which `Flat`
/// ensures by filling `eight` or `sixteen` only then.
///
/// Both widths stop before the division: a lane is a candidate when the ray crosses its
/// triangle with t_scaled and det of one sign, and [`finish`] divides for candidates only. A
/// wide division has up to twice the latency of a scalar one, and the ray usually crosses
/// one triangle of the packet in front of it. One generic loop ([`closest`], [`any`]) serves
/// both widths.
#[cfg(target_arch = "x86_64")]
mod wide {
    use std::arch::x86_64::*;

    use glam::Vec3;

    use super::{gather, retest_any, retest_closest, FlatHit, RayShear};

    /// What the lanes leave to the scalar code: lanes that may hit in front of the origin,
    /// lanes to re-test (an edge function rounded to zero), and the values a candidate's
    /// distance and barycentrics are finished from.
    pub(super) struct Hits<const N: usize> {
        candidates: u32,
        zero: u32,
        /// Edge functions, their sum and the scaled distance, as `[u, v, w, det, t_scaled]`.
        values: [[f32; N]; 5],
    }

    /// A packet of `N` triangles and its test.
    pub(super) trait WidePacket<const N: usize> {
        /// The ray's constants splatted across the lanes.
        type Ray;
        /// # Safety
        /// The CPU must support the packet's features.
        unsafe fn ray(o: Vec3, sh: &RayShear) -> Self::Ray;
        /// The watertight test up to the division: `super::Lanes::test`'s operations in its
        /// order (separate multiplies and adds, no fused multiply-add), so each lane's
        /// values are the scalar test's.
        ///
        /// # Safety
        /// As [`WidePacket::ray`].
        unsafe fn test(&self, r: &Self::Ray) -> Hits<N>;
        /// Lanes that hold a triangle other than slot `skip`.
        ///
        /// # Safety
        /// As [`WidePacket::ray`].
        unsafe fn used(&self, skip: u32) -> u32;
        /// BVH slots of the lanes.
        fn slots(&self) -> &[u32; N];
    }

    /// Lane `i`'s distance and barycentrics if it hits in (0, `tmax`): the scalar test's
    /// last steps on the lane's values.
    #[inline(always)]
    fn finish<const N: usize>(h: &Hits<N>, i: usize, tmax: f32) -> Option<(f32, [f32; 3])> {
        let [u, v, w, det, t_scaled] = h.values.map(|a| a[i]);
        let inv = 1.0 / det;
        let t = t_scaled * inv;
        (t > 0.0 && t < tmax).then_some((t, [u * inv, v * inv, w * inv]))
    }

    /// The closest triangle hit in (0, `tmax`), skipping slot `skip`, and the new `tmax`: what
    /// `Flat::closest`'s four-lane loop returns.
    ///
    /// # Safety
    /// The CPU must support `P`'s features.
    #[inline(always)]
    pub(super) unsafe fn closest<const N: usize, P: WidePacket<N>>(
        packets: &[P],
        o: Vec3,
        sh: &RayShear,
        skip: u32,
        data: &[[Vec3; 3]],
        mut tmax: f32,
    ) -> (Option<FlatHit>, f32) {
        let r = P::ray(o, sh);
        let mut best = None;
        for pk in packets {
            let h = pk.test(&r);
            let used = pk.used(skip);
            let live = h.candidates & used & !h.zero;
            let retest = used & h.zero;
            // In the four-lane loop's order (each group of four: its hits, then its re-tests,
            // with a strict comparison), so that of two triangles at exactly the same distance
            // the same one wins and the paths give the same image bits.
            let mut groups = live | retest;
            while groups != 0 {
                let g = groups.trailing_zeros() & !3;
                groups &= !(0xf << g);
                let mut live = live & (0xf << g);
                while live != 0 {
                    let i = live.trailing_zeros() as usize;
                    live &= live - 1;
                    if let Some((t, b)) = finish(&h, i, tmax) {
                        tmax = t;
                        best = Some(FlatHit {
                            slot: pk.slots()[i],
                            t,
                            b: Some(b),
                        });
                    }
                }
                // A zero-edge lane's f32 result is not final either way: re-test it.
                let retest = retest & (0xf << g);
                retest_closest(retest, pk.slots(), o, sh, data, &mut tmax, &mut best);
            }
        }
        (best, tmax)
    }

    /// Whether a triangle lies in (0, `tmax`), skipping slot `skip`.
    ///
    /// # Safety
    /// The CPU must support `P`'s features.
    #[inline(always)]
    pub(super) unsafe fn any<const N: usize, P: WidePacket<N>>(
        packets: &[P],
        o: Vec3,
        sh: &RayShear,
        skip: u32,
        data: &[[Vec3; 3]],
        tmax: f32,
    ) -> bool {
        let r = P::ray(o, sh);
        for pk in packets {
            let h = pk.test(&r);
            let used = pk.used(skip);
            let mut live = h.candidates & used & !h.zero;
            while live != 0 {
                let i = live.trailing_zeros() as usize;
                live &= live - 1;
                if finish(&h, i, tmax).is_some() {
                    return true;
                }
            }
            if retest_any(used & h.zero, pk.slots(), o, sh, data, tmax) {
                return true;
            }
        }
        false
    }

    /// One vertex's coordinates in ray space (`RayShear::apply`), and the edge functions and
    /// comparisons of the test, for any lane type: `$set1`, `$sub`, … are its intrinsics.
    macro_rules! lane_test {
        ($pk:expr, $r:expr, $load:ident, $sub:ident, $mul:ident, $add:ident,
         $zero:expr, $lt:expr, $gt:expr, $eq:expr, $store:ident, $n:literal) => {{
            let [kx, ky, kz] = $r.k;
            // Not a closure: it would be compiled without the loop copy's target features,
            // and its intrinsics would become calls.
            macro_rules! shear {
                ($vert:literal) => {{
                    let p = &$pk.p[$vert];
                    let z = $sub($load(p[kz].0.as_ptr()), $r.o[2]);
                    (
                        $sub($sub($load(p[kx].0.as_ptr()), $r.o[0]), $mul($r.s[0], z)),
                        $sub($sub($load(p[ky].0.as_ptr()), $r.o[1]), $mul($r.s[1], z)),
                        $mul($r.s[2], z),
                    )
                }};
            }
            let (ax, ay, az) = shear!(0);
            let (bx, by, bz) = shear!(1);
            let (cx, cy, cz) = shear!(2);
            let u = $sub($mul(cx, by), $mul(cy, bx));
            let v = $sub($mul(ax, cy), $mul(ay, cx));
            let w = $sub($mul(bx, ay), $mul(by, ax));
            let zero = $zero;
            let z = $eq(u, zero) | $eq(v, zero) | $eq(w, zero);
            let neg = $lt(u, zero) | $lt(v, zero) | $lt(w, zero);
            let pos = $gt(u, zero) | $gt(v, zero) | $gt(w, zero);
            let det = $add($add(u, v), w);
            let t_scaled = $add($add($mul(u, az), $mul(v, bz)), $mul(w, cz));
            // t = t_scaled · (1/det) > 0 needs both of one sign and non-zero (NaN compares
            // false).
            let same_sign =
                ($gt(det, zero) & $gt(t_scaled, zero)) | ($lt(det, zero) & $lt(t_scaled, zero));
            let mut values = [[0.0f32; $n]; 5];
            for (dst, src) in values.iter_mut().zip([u, v, w, det, t_scaled]) {
                $store(dst.as_mut_ptr(), src);
            }
            Hits {
                candidates: u32::from(!(neg & pos) & same_sign),
                zero: u32::from(z),
                values,
            }
        }};
    }

    /// The ray's constants in `N` lanes: permuted origin and shear.
    pub(super) struct RayLanes<V> {
        k: [usize; 3],
        o: [V; 3],
        s: [V; 3],
    }

    /// The ray's permutation, permuted origin and shear, to be splatted.
    #[inline(always)]
    fn ray_parts(o: Vec3, sh: &RayShear) -> ([usize; 3], [f32; 3], [f32; 3]) {
        let (k, s) = sh.parts();
        let o = o.to_array();
        (k, [o[k[0]], o[k[1]], o[k[2]]], s)
    }

    /// Eight values of one coordinate, aligned for a 256-bit load.
    #[derive(Clone, Copy, Debug)]
    #[repr(C, align(32))]
    struct Lane8([f32; 8]);

    /// Eight triangles (AVX2), vertex-major as [`super::Packet`].
    #[derive(Clone, Debug)]
    pub(in crate::accel) struct Packet8 {
        p: [[Lane8; 3]; 3],
        slot: [u32; 8],
        /// Bit i set: lane i holds a triangle.
        valid: u32,
    }

    impl Packet8 {
        /// The triangles of slots `slots` (1 to 8 of them).
        pub fn new(slots: &[u32], data: &[[Vec3; 3]]) -> Self {
            let (p, slot, valid) = gather(slots, data, Lane8);
            Packet8 { p, slot, valid }
        }

        /// How many triangles it holds.
        #[cfg(test)]
        pub fn count(&self) -> usize {
            self.valid.count_ones() as usize
        }
    }

    /// An AVX comparison's lanes as bits.
    #[inline(always)]
    unsafe fn mask8<const C: i32>(a: __m256, b: __m256) -> u8 {
        _mm256_movemask_ps(_mm256_cmp_ps::<C>(a, b)) as u8
    }

    impl WidePacket<8> for Packet8 {
        type Ray = RayLanes<__m256>;

        #[inline(always)]
        unsafe fn ray(o: Vec3, sh: &RayShear) -> Self::Ray {
            let (k, o, s) = ray_parts(o, sh);
            RayLanes {
                k,
                o: [
                    _mm256_set1_ps(o[0]),
                    _mm256_set1_ps(o[1]),
                    _mm256_set1_ps(o[2]),
                ],
                s: [
                    _mm256_set1_ps(s[0]),
                    _mm256_set1_ps(s[1]),
                    _mm256_set1_ps(s[2]),
                ],
            }
        }

        #[inline(always)]
        unsafe fn test(&self, r: &Self::Ray) -> Hits<8> {
            lane_test!(
                self,
                r,
                _mm256_load_ps,
                _mm256_sub_ps,
                _mm256_mul_ps,
                _mm256_add_ps,
                _mm256_setzero_ps(),
                mask8::<_CMP_LT_OQ>,
                mask8::<_CMP_GT_OQ>,
                mask8::<_CMP_EQ_OQ>,
                _mm256_storeu_ps,
                8
            )
        }

        #[inline(always)]
        unsafe fn used(&self, skip: u32) -> u32 {
            let slots = _mm256_loadu_si256(self.slot.as_ptr().cast());
            let eq = _mm256_cmpeq_epi32(slots, _mm256_set1_epi32(skip as i32));
            self.valid & !(_mm256_movemask_ps(_mm256_castsi256_ps(eq)) as u32)
        }

        #[inline(always)]
        fn slots(&self) -> &[u32; 8] {
            &self.slot
        }
    }

    /// Sixteen values of one coordinate, aligned for a 512-bit load.
    #[derive(Clone, Copy, Debug)]
    #[repr(C, align(64))]
    struct Lane16([f32; 16]);

    /// Sixteen triangles (AVX-512F), vertex-major as [`super::Packet`].
    #[derive(Clone, Debug)]
    pub(in crate::accel) struct Packet16 {
        p: [[Lane16; 3]; 3],
        slot: [u32; 16],
        /// Bit i set: lane i holds a triangle.
        valid: u32,
    }

    impl Packet16 {
        /// The triangles of slots `slots` (1 to 16 of them).
        pub fn new(slots: &[u32], data: &[[Vec3; 3]]) -> Self {
            let (p, slot, valid) = gather(slots, data, Lane16);
            Packet16 { p, slot, valid }
        }

        /// How many triangles it holds.
        #[cfg(test)]
        pub fn count(&self) -> usize {
            self.valid.count_ones() as usize
        }
    }

    impl WidePacket<16> for Packet16 {
        type Ray = RayLanes<__m512>;

        #[inline(always)]
        unsafe fn ray(o: Vec3, sh: &RayShear) -> Self::Ray {
            let (k, o, s) = ray_parts(o, sh);
            RayLanes {
                k,
                o: [
                    _mm512_set1_ps(o[0]),
                    _mm512_set1_ps(o[1]),
                    _mm512_set1_ps(o[2]),
                ],
                s: [
                    _mm512_set1_ps(s[0]),
                    _mm512_set1_ps(s[1]),
                    _mm512_set1_ps(s[2]),
                ],
            }
        }

        #[inline(always)]
        unsafe fn test(&self, r: &Self::Ray) -> Hits<16> {
            lane_test!(
                self,
                r,
                _mm512_load_ps,
                _mm512_sub_ps,
                _mm512_mul_ps,
                _mm512_add_ps,
                _mm512_setzero_ps(),
                _mm512_cmp_ps_mask::<_CMP_LT_OQ>,
                _mm512_cmp_ps_mask::<_CMP_GT_OQ>,
                _mm512_cmp_ps_mask::<_CMP_EQ_OQ>,
                _mm512_storeu_ps,
                16
            )
        }

        #[inline(always)]
        unsafe fn used(&self, skip: u32) -> u32 {
            let slots = _mm512_loadu_si512(self.slot.as_ptr().cast());
            self.valid
                & !u32::from(_mm512_cmpeq_epi32_mask(
                    slots,
                    _mm512_set1_epi32(skip as i32),
                ))
        }

        #[inline(always)]
        fn slots(&self) -> &[u32; 16] {
            &self.slot
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::Sampler;

    /// Twelve triangles of a closed box (two per face, sharing diagonals and corners) and two
    /// crossing planes, as slot data.
    fn box_data() -> Vec<[Vec3; 3]> {
        let c = |x: f32, y: f32, z: f32| Vec3::new(x, y, z);
        let quads = [
            [c(0., 0., 0.), c(1., 0., 0.), c(1., 1., 0.), c(0., 1., 0.)],
            [c(0., 0., 1.), c(1., 0., 1.), c(1., 1., 1.), c(0., 1., 1.)],
            [c(0., 0., 0.), c(0., 1., 0.), c(0., 1., 1.), c(0., 0., 1.)],
            [c(1., 0., 0.), c(1., 1., 0.), c(1., 1., 1.), c(1., 0., 1.)],
            [c(0., 0., 0.), c(1., 0., 0.), c(1., 0., 1.), c(0., 0., 1.)],
            [c(0., 1., 0.), c(1., 1., 0.), c(1., 1., 1.), c(0., 1., 1.)],
            [
                c(0., 0.5, 0.),
                c(1., 0.5, 0.),
                c(1., 0.5, 1.),
                c(0., 0.5, 1.),
            ],
        ];
        quads
            .iter()
            .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
            .collect()
    }

    /// The eight- and sixteen-lane tests return the four-lane test's slot, distance and
    /// barycentrics bit for bit, and the same occlusion answers, from inside and outside the
    /// box and along its edges and diagonals (where lanes hand over to the scalar test); all
    /// return brute force's distance.
    #[test]
    fn wide_lanes_agree_with_four_bit_for_bit() {
        let data = box_data();
        let four = Flat::with_lanes(&data, 4);
        assert_eq!(four.lanes(), 4);
        let wide: Vec<Flat> = [8, 16]
            .into_iter()
            .filter(|&n| n <= widest_lanes())
            .map(|n| Flat::with_lanes(&data, n))
            .collect();
        for (f, n) in wide.iter().zip([8, 16]) {
            assert_eq!(f.lanes(), n);
        }
        if wide.len() < 2 {
            // Only the widths this CPU has are compared; the brute-force check holds for all.
            eprintln!(
                "note: this CPU runs {} lanes at most; wider tests are not exercised",
                widest_lanes()
            );
        }
        let mut s = Sampler::new(0, 0, 7);
        let mut hits = 0;
        for i in 0..20_000 {
            let pick = |s: &mut Sampler| {
                // Every third point on an edge or diagonal of the box's grid.
                let v = Vec3::new(s.next_f32(), s.next_f32(), s.next_f32());
                match i % 3 {
                    0 => v,
                    1 => Vec3::new(v.x, v.x, (v.z * 2.0).round() * 0.5),
                    _ => v * 3.0 - Vec3::ONE,
                }
            };
            let (o, target) = (pick(&mut s), pick(&mut s));
            let Some(d) = (target - o).try_normalize() else {
                continue;
            };
            let sh = RayShear::new(d);
            let skip = if i % 5 == 0 {
                (i / 5 % 14) as u32
            } else {
                u32::MAX
            };
            for tmax in [f32::INFINITY, (target - o).length()] {
                let a = four.closest(o, d, &sh, skip, &data, tmax);
                let key = |h: &Option<FlatHit>| {
                    h.as_ref()
                        .map(|h| (h.slot, h.t.to_bits(), h.b.map(|b| b.map(f32::to_bits))))
                };
                for w in &wide {
                    let b = w.closest(o, d, &sh, skip, &data, tmax);
                    assert_eq!(
                        key(&a),
                        key(&b),
                        "{} lanes, ray {i} from {o} along {d}",
                        w.lanes()
                    );
                    assert_eq!(
                        four.any(o, d, &sh, skip, &data, tmax),
                        w.any(o, d, &sh, skip, &data, tmax)
                    );
                }
                // And the distance is brute force's over every slot.
                let mut best = tmax;
                for (slot, v) in data.iter().enumerate() {
                    if slot as u32 != skip {
                        if let Some(h) = triangle::intersect_watertight(o, &sh, v, 0.0, best) {
                            best = h.t;
                        }
                    }
                }
                assert_eq!(a.as_ref().map(|h| h.t), (best < tmax).then_some(best));
                hits += a.is_some() as u32;
            }
        }
        assert!(hits > 10_000, "{hits}");
    }
}
