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
//! On CPUs with AVX-512 the same test runs on sixteen lanes (`wide`): the 12 triangles of the
//! benchmark room are one packet instead of three. The lanes are the same IEEE operations in
//! the same order, so their results are the four-lane (and scalar) results bit for bit.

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
    /// The triangles four to a packet, when the sixteen-lane test is not in use.
    packets: Vec<Packet>,
    /// The same triangles sixteen to a packet, when the sixteen-lane test is in use (AVX-512
    /// detected at build time; empty otherwise).
    #[cfg(target_arch = "x86_64")]
    wide: Vec<wide::Packet16>,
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
        Self::with_lanes(data, wide_available())
    }

    /// Packs the primitives of `data`; `sixteen`: for the AVX-512 test instead of the
    /// four-lane one (ignored where the CPU lacks it).
    pub fn with_lanes(data: &[[Vec3; 3]], sixteen: bool) -> Self {
        let mut tris = Vec::new();
        let mut spheres = Vec::new();
        for (slot, v) in data.iter().enumerate() {
            if is_sphere(v) {
                spheres.push((slot as u32, v[0], v[1].x));
            } else {
                tris.push(slot as u32);
            }
        }
        #[cfg(target_arch = "x86_64")]
        let wide = if sixteen && wide_available() {
            tris.chunks(16)
                .map(|c| wide::Packet16::new(c, data))
                .collect()
        } else {
            Vec::new()
        };
        #[cfg(target_arch = "x86_64")]
        let wide_in_use = !wide.is_empty();
        #[cfg(not(target_arch = "x86_64"))]
        let _ = sixteen;
        #[cfg(not(target_arch = "x86_64"))]
        let wide_in_use = false;
        let packets = if wide_in_use {
            Vec::new()
        } else {
            tris.chunks(4)
                .map(|c| {
                    let slot = [0, 1, 2, 3].map(|i| c.get(i).copied().unwrap_or(c[0]));
                    let coord = |vert: usize, axis: usize| {
                        Vec4::from_array(slot.map(|s| data[s as usize][vert][axis]))
                    };
                    Packet {
                        p: [0, 1, 2].map(|vert| [0, 1, 2].map(|axis| coord(vert, axis))),
                        slot,
                        valid: (1u32 << c.len()) - 1,
                    }
                })
                .collect()
        };
        Flat {
            packets,
            #[cfg(target_arch = "x86_64")]
            wide,
            spheres,
        }
    }

    /// Whether queries run the sixteen-lane test.
    #[cfg(test)]
    pub fn is_wide(&self) -> bool {
        #[cfg(target_arch = "x86_64")]
        return !self.wide.is_empty();
        #[cfg(not(target_arch = "x86_64"))]
        false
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
        if !self.wide.is_empty() {
            // SAFETY: `wide` is only filled when the CPU has AVX-512F.
            let (mut best, t) = unsafe { wide::closest(&self.wide, o, sh, skip, data, tmax) };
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
        if !self.wide.is_empty() {
            // SAFETY: `wide` is only filled when the CPU has AVX-512F.
            return unsafe { wide::any(&self.wide, o, sh, skip, data, tmax) };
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

/// Whether this CPU runs the sixteen-lane test (AVX-512F), unless `SNELL_SIMD=baseline`
/// asks for the portable code everywhere (as for the render loop, `render::simd_level`).
pub fn wide_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        static AVAILABLE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
        *AVAILABLE.get_or_init(|| {
            !super::simd_forced_baseline() && std::arch::is_x86_feature_detected!("avx512f")
        })
    }
    #[cfg(not(target_arch = "x86_64"))]
    false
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

/// The sixteen-lane (AVX-512F) form of the packet test.
///
/// Its functions are always inlined rather than compiled with `#[target_feature]` (which
/// cannot be combined with `#[inline(always)]`): in the render loop's x86-64-v4 copy
/// (`render::accumulate_v4`) they become AVX-512 code inside the loop. As calls, they cost 5 %
/// of the emissive room's time (the loop spilled its vector registers around each). Inlined
/// into code compiled without AVX-512 (the narrower loop copies when a test caps the loop on
/// an AVX-512 CPU, unit tests), each intrinsic is a call instead: slower, same results. Every
/// caller must run on a CPU with AVX-512F, which `Flat` ensures by filling `wide` only then.
#[cfg(target_arch = "x86_64")]
mod wide {
    use std::arch::x86_64::*;

    use glam::Vec3;

    use super::{retest_any, retest_closest, FlatHit, RayShear};

    /// Sixteen values of one coordinate, aligned for a 512-bit load.
    #[derive(Clone, Copy, Debug)]
    #[repr(C, align(64))]
    struct Lane16([f32; 16]);

    /// Sixteen triangles, vertex-major as [`super::Packet`].
    #[derive(Clone, Debug)]
    pub(in crate::accel) struct Packet16 {
        p: [[Lane16; 3]; 3],
        /// BVH slots of the lanes; unused lanes repeat lane 0 (they are masked out).
        slot: [u32; 16],
        /// Bit i set: lane i holds a triangle.
        valid: u16,
    }

    impl Packet16 {
        /// The triangles of slots `slots` (1 to 16 of them).
        pub fn new(slots: &[u32], data: &[[Vec3; 3]]) -> Self {
            let slot: [u32; 16] =
                std::array::from_fn(|i| slots.get(i).copied().unwrap_or(slots[0]));
            Packet16 {
                p: [0, 1, 2].map(|vert| {
                    [0, 1, 2].map(|axis| Lane16(slot.map(|s| data[s as usize][vert][axis])))
                }),
                slot,
                valid: ((1u32 << slots.len()) - 1) as u16,
            }
        }
    }

    /// The ray's constants in sixteen lanes: permuted origin and shear.
    struct Ray16 {
        k: [usize; 3],
        o: [__m512; 3],
        s: [__m512; 3],
    }

    /// What the sixteen lanes leave to the scalar code: lanes that may hit in front of the
    /// origin, lanes to re-test (an edge function rounded to zero), and the values a
    /// candidate's distance and barycentrics are finished from.
    struct Hits16 {
        candidates: u16,
        zero: u16,
        /// Edge functions, their sum and the scaled distance, as `[u, v, w, det, t_scaled]`.
        values: [[f32; 16]; 5],
    }

    #[inline(always)]
    unsafe fn ray16(o: Vec3, sh: &RayShear) -> Ray16 {
        let (k, s) = sh.parts();
        let o = o.to_array();
        Ray16 {
            k,
            o: [
                _mm512_set1_ps(o[k[0]]),
                _mm512_set1_ps(o[k[1]]),
                _mm512_set1_ps(o[k[2]]),
            ],
            s: [
                _mm512_set1_ps(s[0]),
                _mm512_set1_ps(s[1]),
                _mm512_set1_ps(s[2]),
            ],
        }
    }

    /// Vertex `vert` of the sixteen triangles in ray space (`RayShear::apply`, lane-wise).
    #[inline(always)]
    unsafe fn shear(pk: &Packet16, r: &Ray16, vert: usize) -> (__m512, __m512, __m512) {
        let [kx, ky, kz] = r.k;
        let p = &pk.p[vert];
        let z = _mm512_sub_ps(_mm512_load_ps(p[kz].0.as_ptr()), r.o[2]);
        (
            _mm512_sub_ps(
                _mm512_sub_ps(_mm512_load_ps(p[kx].0.as_ptr()), r.o[0]),
                _mm512_mul_ps(r.s[0], z),
            ),
            _mm512_sub_ps(
                _mm512_sub_ps(_mm512_load_ps(p[ky].0.as_ptr()), r.o[1]),
                _mm512_mul_ps(r.s[1], z),
            ),
            _mm512_mul_ps(r.s[2], z),
        )
    }

    /// The watertight test on sixteen lanes, up to the division: `super::Lanes::test`'s
    /// operations in its order (separate multiplies and adds, no fused multiply-add), so each
    /// lane's values are the scalar test's. A lane is a candidate when the ray crosses its
    /// triangle with t_scaled and det of one sign (t > 0); [`finish`] divides for candidates
    /// only. A 512-bit division has about twice the latency of a scalar one, and the ray
    /// usually crosses one triangle of the packet in front of it.
    #[inline(always)]
    unsafe fn test(pk: &Packet16, r: &Ray16) -> Hits16 {
        let (ax, ay, az) = shear(pk, r, 0);
        let (bx, by, bz) = shear(pk, r, 1);
        let (cx, cy, cz) = shear(pk, r, 2);
        let u = _mm512_sub_ps(_mm512_mul_ps(cx, by), _mm512_mul_ps(cy, bx));
        let v = _mm512_sub_ps(_mm512_mul_ps(ax, cy), _mm512_mul_ps(ay, cx));
        let w = _mm512_sub_ps(_mm512_mul_ps(bx, ay), _mm512_mul_ps(by, ax));
        let zero = _mm512_setzero_ps();
        let z = _mm512_cmp_ps_mask::<_CMP_EQ_OQ>(u, zero)
            | _mm512_cmp_ps_mask::<_CMP_EQ_OQ>(v, zero)
            | _mm512_cmp_ps_mask::<_CMP_EQ_OQ>(w, zero);
        let neg = _mm512_cmp_ps_mask::<_CMP_LT_OQ>(u, zero)
            | _mm512_cmp_ps_mask::<_CMP_LT_OQ>(v, zero)
            | _mm512_cmp_ps_mask::<_CMP_LT_OQ>(w, zero);
        let pos = _mm512_cmp_ps_mask::<_CMP_GT_OQ>(u, zero)
            | _mm512_cmp_ps_mask::<_CMP_GT_OQ>(v, zero)
            | _mm512_cmp_ps_mask::<_CMP_GT_OQ>(w, zero);
        let det = _mm512_add_ps(_mm512_add_ps(u, v), w);
        let t_scaled = _mm512_add_ps(
            _mm512_add_ps(_mm512_mul_ps(u, az), _mm512_mul_ps(v, bz)),
            _mm512_mul_ps(w, cz),
        );
        // t = t_scaled · (1/det) > 0 needs both of one sign and non-zero (NaN compares false).
        let same_sign = (_mm512_cmp_ps_mask::<_CMP_GT_OQ>(det, zero)
            & _mm512_cmp_ps_mask::<_CMP_GT_OQ>(t_scaled, zero))
            | (_mm512_cmp_ps_mask::<_CMP_LT_OQ>(det, zero)
                & _mm512_cmp_ps_mask::<_CMP_LT_OQ>(t_scaled, zero));
        let mut values = [[0.0f32; 16]; 5];
        for (dst, src) in values.iter_mut().zip([u, v, w, det, t_scaled]) {
            _mm512_storeu_ps(dst.as_mut_ptr(), src);
        }
        Hits16 {
            candidates: !(neg & pos) & same_sign,
            zero: z,
            values,
        }
    }

    /// Lane `i`'s distance and barycentrics if it hits in (0, `tmax`): the scalar test's
    /// last steps on the lane's values.
    #[inline(always)]
    fn finish(h: &Hits16, i: usize, tmax: f32) -> Option<(f32, [f32; 3])> {
        let [u, v, w, det, t_scaled] = h.values.map(|a| a[i]);
        let inv = 1.0 / det;
        let t = t_scaled * inv;
        (t > 0.0 && t < tmax).then_some((t, [u * inv, v * inv, w * inv]))
    }

    /// Lanes of `pk` that hold a triangle other than slot `skip`.
    #[inline(always)]
    unsafe fn used(pk: &Packet16, skip: u32) -> u16 {
        let slots = _mm512_loadu_si512(pk.slot.as_ptr().cast());
        pk.valid & !_mm512_cmpeq_epi32_mask(slots, _mm512_set1_epi32(skip as i32))
    }

    /// The closest triangle hit in (0, `tmax`), skipping slot `skip`, and the new `tmax`: what
    /// `Flat::closest`'s four-lane loop returns.
    ///
    /// # Safety
    /// The CPU must support AVX-512F.
    #[inline(always)]
    pub(in crate::accel) unsafe fn closest(
        packets: &[Packet16],
        o: Vec3,
        sh: &RayShear,
        skip: u32,
        data: &[[Vec3; 3]],
        mut tmax: f32,
    ) -> (Option<FlatHit>, f32) {
        let r = ray16(o, sh);
        let mut best = None;
        for pk in packets {
            let h = test(pk, &r);
            let used = used(pk, skip);
            let live = h.candidates & used & !h.zero;
            let retest = used & h.zero;
            // In the four-lane loop's order (each group of four: its hits, then its re-tests,
            // with a strict comparison), so that of two triangles at exactly the same distance
            // the same one wins and the two paths give the same image bits.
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
                            slot: pk.slot[i],
                            t,
                            b: Some(b),
                        });
                    }
                }
                // A zero-edge lane's f32 result is not final either way: re-test it.
                let retest = u32::from(retest & (0xf << g));
                retest_closest(retest, &pk.slot, o, sh, data, &mut tmax, &mut best);
            }
        }
        (best, tmax)
    }

    /// Whether a triangle lies in (0, `tmax`), skipping slot `skip`.
    ///
    /// # Safety
    /// The CPU must support AVX-512F.
    #[inline(always)]
    pub(in crate::accel) unsafe fn any(
        packets: &[Packet16],
        o: Vec3,
        sh: &RayShear,
        skip: u32,
        data: &[[Vec3; 3]],
        tmax: f32,
    ) -> bool {
        let r = ray16(o, sh);
        for pk in packets {
            let h = test(pk, &r);
            let used = used(pk, skip);
            let mut live = h.candidates & used & !h.zero;
            while live != 0 {
                let i = live.trailing_zeros() as usize;
                live &= live - 1;
                if finish(&h, i, tmax).is_some() {
                    return true;
                }
            }
            if retest_any(u32::from(used & h.zero), &pk.slot, o, sh, data, tmax) {
                return true;
            }
        }
        false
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

    /// The sixteen-lane test returns the four-lane test's slot, distance and barycentrics bit
    /// for bit, and the same occlusion answers, from inside and outside the box and along its
    /// edges and diagonals (where lanes hand over to the scalar test); both return brute
    /// force's distance.
    #[test]
    fn sixteen_lanes_agree_with_four_bit_for_bit() {
        let data = box_data();
        let four = Flat::with_lanes(&data, false);
        let sixteen = Flat::with_lanes(&data, true);
        if wide_available() {
            assert!(!four.is_wide() && sixteen.is_wide());
        } else {
            // Both are the four-lane path: only the brute-force check below means anything.
            eprintln!("note: no AVX-512F on this CPU; the sixteen-lane test is not exercised");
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
                let b = sixteen.closest(o, d, &sh, skip, &data, tmax);
                let key = |h: &Option<FlatHit>| {
                    h.as_ref()
                        .map(|h| (h.slot, h.t.to_bits(), h.b.map(|b| b.map(f32::to_bits))))
                };
                assert_eq!(key(&a), key(&b), "ray {i} from {o} along {d}");
                // And the distance is brute force's over every slot.
                let mut best = tmax;
                for (slot, v) in data.iter().enumerate() {
                    if slot as u32 != skip {
                        if let Some(h) = triangle::intersect_watertight(o, &sh, v, 0.0, best) {
                            best = h.t;
                        }
                    }
                }
                assert_eq!(b.as_ref().map(|h| h.t), (best < tmax).then_some(best));
                hits += b.is_some() as u32;
                assert_eq!(
                    four.any(o, d, &sh, skip, &data, tmax),
                    sixteen.any(o, d, &sh, skip, &data, tmax)
                );
            }
        }
        assert!(hits > 10_000, "{hits}");
    }
}
