//! CWBVH traversal loops, always inlined into their callers.
//!
//! obvhs's `CwBvh::ray_traverse` and `ray_traverse_miss` are ordinary functions: compiled once,
//! for the portable baseline, and called from every copy of the render loop, so that neither
//! their node tests nor snell's triangle test in their callback ever ran with the wider
//! instruction sets of the wider copies of the render loop (`crate::simd::dispatch`). These are the same loops
//! (obvhs's `traverse!` macro and node test, the same order of visits and tests), inlined, so
//! that they become part of each loop copy. They return what obvhs's functions return.
//!
//! Where the CPU has AVX2, the node test is [`wide::node_hits`]: obvhs's own test loads each
//! child plane byte by byte into SSE registers (its comment calls this the most expensive part
//! of the test) and tests four children at a time; this one widens all eight children's bytes
//! of a plane with one instruction and tests them together, computing the same IEEE operations
//! in the same order, so that it returns obvhs's hit mask bit for bit (unit test below). Like
//! the small-scene test (`accel::flat`), it becomes AVX2 code only inside the loop copies
//! compiled with AVX2.
//!
//! The primitive test is a [`PrimitiveTest`] rather than a closure: a closure is compiled with
//! the target features of the function that defines it, not of the loop copy it runs in, and
//! LLVM would not inline the large test back into the loop.
//!
//! After each node test the traversal may prefetch the hit children's nodes and leaf
//! primitives ([`prefetch_hits`]), so that on trees larger than the last-level cache their
//! misses overlap.

use glam::UVec2;
use obvhs::cwbvh::CwBvh;
use obvhs::ray::Ray;

use crate::simd::Isa;

/// The node test: the AVX2 one in the dispatch copies compiled with AVX2 (`I::AVX2`), else
/// obvhs's.
#[inline(always)]
fn node_hits<I: Isa>(node: &obvhs::cwbvh::node::CwBvhNode, ray: &Ray, oct_inv4: u32) -> u32 {
    #[cfg(target_arch = "x86_64")]
    if I::AVX2 {
        // SAFETY: `I::AVX2` holds only in the copies of `simd::dispatch` that run on AVX2.
        return unsafe { wide::node_hits(node, ray, oct_inv4) };
    }
    node.intersect_ray(ray, oct_inv4)
}

/// The node test and, if `prefetch`, the prefetch of what it hit: the hit mask.
#[inline(always)]
fn visit<I: Isa>(
    bvh: &CwBvh,
    node: &obvhs::cwbvh::node::CwBvhNode,
    ray: &Ray,
    oct_inv4: u32,
    (prefetch, test): (bool, &impl PrimitiveTest),
) -> u32 {
    let h = node_hits::<I>(node, ray, oct_inv4);
    if prefetch {
        prefetch_hits(bvh, node, h, test);
    }
    h
}

/// A primitive test for the traversal: obvhs's callback, as a type whose method is always
/// inlined.
pub(super) trait PrimitiveTest {
    /// The distance (obvhs units) at which `ray` hits the primitive in `slot`, or anything not
    /// below `ray.tmax`.
    fn test(&mut self, ray: &Ray, slot: usize) -> f32;
    /// Whether the traversal prefetches ([`prefetch_hits`]), asked once per traversal.
    /// Default: no.
    #[inline(always)]
    fn prefetching(&self) -> bool {
        false
    }
    /// Starts loading the data of slots `first..=last` (a node's hit leaves, about to be
    /// tested). A hint: the default does nothing.
    #[inline(always)]
    fn prefetch(&self, _first: usize, _last: usize) {}
}

/// Starts loading what the node test's `hits` leads to: the primitives from the first hit
/// leaf child's to the last's (through `test`) and, if an inner child was hit, the node's inner
/// children (contiguous, so all of them: at most eleven lines, cheaper than finding the hit
/// ones).
///
/// On a scene larger than the last-level cache each node and triangle is a miss, and the
/// traversal reaches them one after another; issued here, the misses of a node's children
/// overlap with each other and with the tests in between. Measured on `snell bench`'s
/// 1 M-triangle mesh, whose 48 MB of BVH and triangle data exceed the test machine's 32 MB L3:
/// closest-hit rays 1.3–1.4× faster against obvhs's own traversal in the same runs, the
/// 16 spp render 1.09× (`docs/design/bvh.md`). Prefetching only the hit inner
/// children, which needs a loop over the hit mask, gained nothing. On a tree that fits in the
/// cache the prefetches only cost (3.6 % on the Stanford bunny), so `Accel` turns them on
/// only for trees larger than the last-level cache.
#[inline(always)]
fn prefetch_hits(
    bvh: &CwBvh,
    node: &obvhs::cwbvh::node::CwBvhNode,
    hits: u32,
    test: &impl PrimitiveTest,
) {
    let prims = hits & 0x00ff_ffff;
    if prims != 0 {
        let base = node.primitive_base_idx as usize;
        test.prefetch(
            base + prims.trailing_zeros() as usize,
            base + 31 - prims.leading_zeros() as usize,
        );
    }
    if hits & 0xff00_0000 != 0 {
        let first = node.child_base_idx as usize;
        let n = node.imask.count_ones() as usize;
        if let Some(nodes) = bvh.nodes.get(first..first + n) {
            prefetch_lines(nodes);
        }
    }
}

/// Prefetches the cache lines `items` occupy (a hint: no effect on results).
#[inline(always)]
pub(super) fn prefetch_lines<T>(items: &[T]) {
    #[cfg(target_arch = "x86_64")]
    {
        let range = items.as_ptr_range();
        let mut p = range.start as usize & !63;
        while p < range.end as usize {
            // SAFETY: `_mm_prefetch` never faults, whatever the address (SSE, in the
            // x86-64 baseline).
            unsafe {
                std::arch::x86_64::_mm_prefetch::<{ std::arch::x86_64::_MM_HINT_T0 }>(
                    p as *const i8,
                )
            };
            p += 64;
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = items;
}

/// The closest hit: as `CwBvh::ray_traverse`, the slot and distance of the primitive whose
/// `test` returned the smallest t below `ray.tmax` (the first found among equals), or `None`.
#[inline(always)]
pub(super) fn closest<I: Isa>(
    bvh: &CwBvh,
    ray: Ray,
    test: &mut impl PrimitiveTest,
) -> Option<(u32, f32)> {
    let mut r = ray;
    let prefetch = test.prefetching();
    let mut state = bvh.new_traversal(ray.direction);
    let mut node;
    let mut best = None;
    obvhs::traverse!(
        bvh,
        node,
        state,
        visit::<I>(bvh, node, &r, state.oct_inv4, (prefetch, test)),
        {
            let t = test.test(&r, state.primitive_id as usize);
            if t < r.tmax {
                best = Some((state.primitive_id, t));
                r.tmax = t;
            }
        }
    );
    best
}

/// Whether some primitive's `test` returns a t below `ray.tmax` (as `!ray_traverse_miss`).
#[inline(always)]
pub(super) fn any<I: Isa>(bvh: &CwBvh, ray: Ray, test: &mut impl PrimitiveTest) -> bool {
    let prefetch = test.prefetching();
    let mut state = bvh.new_traversal(ray.direction);
    let mut node;
    let mut hit = false;
    'outer: {
        obvhs::traverse!(
            bvh,
            node,
            state,
            visit::<I>(bvh, node, &ray, state.oct_inv4, (prefetch, test)),
            {
                if test.test(&ray, state.primitive_id as usize) < ray.tmax {
                    hit = true;
                    break 'outer;
                }
            }
        );
    }
    hit
}

/// The eight-wide (AVX2) node test.
#[cfg(target_arch = "x86_64")]
mod wide {
    use std::arch::x86_64::*;

    use glam::Vec3A;
    use obvhs::cwbvh::node::CwBvhNode;
    use obvhs::ray::Ray;

    /// obvhs's `cwbvh::node::EPSILON` (crate-private there): the slab test's lower bound on t.
    pub(super) const EPSILON: f32 = 0.0001;

    /// The eight quantised planes of one axis and side, as floats (exact: they are bytes).
    #[inline(always)]
    unsafe fn plane(q: u64) -> __m256 {
        _mm256_cvtepi32_ps(_mm256_cvtepu8_epi32(_mm_cvtsi64_si128(q as i64)))
    }

    /// The eight children's near and far slab distances along one axis (planes `lo`, `hi`;
    /// `neg`: the direction is negative along it, so `hi` is near). A function rather than a
    /// closure: a closure would be compiled without the loop copy's target features.
    #[inline(always)]
    unsafe fn axis(lo: &[u8; 8], hi: &[u8; 8], neg: bool, inv: f32, org: f32) -> (__m256, __m256) {
        let (lo, hi) = (u64::from_le_bytes(*lo), u64::from_le_bytes(*hi));
        let (near, far) = if neg { (hi, lo) } else { (lo, hi) };
        let (inv, org) = (_mm256_set1_ps(inv), _mm256_set1_ps(org));
        (
            _mm256_add_ps(_mm256_mul_ps(plane(near), inv), org),
            _mm256_add_ps(_mm256_mul_ps(plane(far), inv), org),
        )
    }

    /// `CwBvhNode::intersect_ray_simd` on all eight children at once: the same products,
    /// sums, maxima and minima in the same operand order (SSE and AVX `max`/`min` return the
    /// second operand when either is NaN, so the order matters), hence the same hit mask.
    #[inline(always)]
    pub(super) unsafe fn node_hits(node: &CwBvhNode, ray: &Ray, oct_inv4: u32) -> u32 {
        let inv = node.compute_extent() * ray.inv_direction;
        let org = (Vec3A::from(node.p) - ray.origin) * ray.inv_direction;
        let d = ray.direction;
        let (tmin_x, tmax_x) = axis(
            &node.child_min_x,
            &node.child_max_x,
            d.x < 0.0,
            inv.x,
            org.x,
        );
        let (tmin_y, tmax_y) = axis(
            &node.child_min_y,
            &node.child_max_y,
            d.y < 0.0,
            inv.y,
            org.y,
        );
        let (tmin_z, tmax_z) = axis(
            &node.child_min_z,
            &node.child_max_z,
            d.z < 0.0,
            inv.z,
            org.z,
        );
        let tmin = _mm256_max_ps(tmin_x, _mm256_max_ps(tmin_y, tmin_z));
        let tmax = _mm256_min_ps(tmax_x, _mm256_min_ps(tmax_y, tmax_z));
        let tmin = _mm256_max_ps(tmin, _mm256_set1_ps(EPSILON));
        let tmax = _mm256_min_ps(tmax, _mm256_set1_ps(ray.tmax));
        let hit = _mm256_castps_si256(_mm256_cmp_ps::<_CMP_LE_OS>(tmin, tmax));
        // Each hit child contributes its bits (leaf: unary primitive count; inner: one bit)
        // shifted to its index, OR-ed together.
        let (child_bits8, bit_index8) = node.get_child_and_index_bits(oct_inv4);
        let bits = _mm256_cvtepu8_epi32(_mm_cvtsi64_si128(child_bits8 as i64));
        let index = _mm256_cvtepu8_epi32(_mm_cvtsi64_si128(bit_index8 as i64));
        let v = _mm256_and_si256(_mm256_sllv_epi32(bits, index), hit);
        let v = _mm_or_si128(_mm256_castsi256_si128(v), _mm256_extracti128_si256::<1>(v));
        let v = _mm_or_si128(v, _mm_shuffle_epi32::<0b01_00_11_10>(v));
        let v = _mm_or_si128(v, _mm_shuffle_epi32::<0b10_11_00_01>(v));
        _mm_cvtsi128_si32(v) as u32
    }
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;
    use obvhs::cwbvh::node::CwBvhNode;

    /// A small deterministic generator (the tests need no statistical quality).
    fn next(s: &mut u64) -> u32 {
        *s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*s >> 33) as u32
    }

    /// The AVX2 node test returns obvhs's hit mask on random nodes and rays, including
    /// zero, negative and tiny direction components, rays starting inside nodes, and
    /// empty children.
    #[test]
    fn wide_node_test_matches_obvhs() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            eprintln!("wide_node_test_matches_obvhs: no AVX2 on this CPU, nothing to compare");
            return;
        }
        let mut s = 7u64;
        let f =
            |s: &mut u64, lo: f32, hi: f32| lo + (hi - lo) * (next(s) as f32 / (1u64 << 31) as f32);
        let mut checked = 0;
        for _ in 0..200_000 {
            let mut n = CwBvhNode {
                p: glam::Vec3::new(
                    f(&mut s, -4.0, 4.0),
                    f(&mut s, -4.0, 4.0),
                    f(&mut s, -4.0, 4.0),
                ),
                e: [0, 1, 2].map(|_| (120 + next(&mut s) % 10) as u8),
                imask: next(&mut s) as u8,
                child_base_idx: 0,
                primitive_base_idx: 0,
                ..Default::default()
            };
            for c in 0..8 {
                let meta = match next(&mut s) % 4 {
                    0 => 0,
                    1 => 24 + c as u8,
                    _ => ((1 + next(&mut s) % 3) as u8 * 0b0010_0000) | (next(&mut s) % 24) as u8,
                };
                n.child_meta[c] = meta;
                for (lo, hi) in [
                    (&mut n.child_min_x, &mut n.child_max_x),
                    (&mut n.child_min_y, &mut n.child_max_y),
                    (&mut n.child_min_z, &mut n.child_max_z),
                ] {
                    let a = next(&mut s) as u8;
                    let b = next(&mut s) as u8;
                    (lo[c], hi[c]) = (a.min(b), a.max(b));
                }
            }
            let comp = |s: &mut u64| match next(s) % 8 {
                0 => 0.0,
                1 => 1e-30 * if next(s).is_multiple_of(2) { 1.0 } else { -1.0 },
                _ => (next(s) as f32 / (1u64 << 31) as f32) * 2.0 - 1.0,
            };
            let d = glam::Vec3A::new(comp(&mut s), comp(&mut s), comp(&mut s));
            if d == glam::Vec3A::ZERO {
                continue;
            }
            let o = glam::Vec3A::new(
                f(&mut s, -8.0, 8.0),
                f(&mut s, -8.0, 8.0),
                f(&mut s, -8.0, 8.0),
            );
            let inv = d.recip();
            let inv = glam::Vec3A::select(
                inv.is_finite_mask(),
                inv,
                glam::Vec3A::splat(f32::MAX).copysign(d),
            );
            let ray = Ray {
                origin: o,
                direction: d,
                inv_direction: inv,
                tmin: 0.0,
                tmax: if next(&mut s).is_multiple_of(2) {
                    f32::INFINITY
                } else {
                    f(&mut s, 0.0, 20.0)
                },
            };
            let oct = next(&mut s) & 0x07070707;
            let oct_inv4 = oct;
            let expected = n.intersect_ray(&ray, oct_inv4);
            // SAFETY: AVX2 was detected above.
            let got = unsafe { wide::node_hits(&n, &ray, oct_inv4) };
            assert_eq!(got, expected, "node {n:?} ray {ray:?}");
            checked += (expected != 0) as u32;
        }
        assert!(checked > 10_000, "too few hits to mean anything: {checked}");
    }
}
