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
    packets: Vec<Packet>,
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
    /// Packs the primitives of `data` (indexed by slot).
    pub fn new(data: &[[Vec3; 3]]) -> Self {
        let mut tris = Vec::new();
        let mut spheres = Vec::new();
        for (slot, v) in data.iter().enumerate() {
            if is_sphere(v) {
                spheres.push((slot as u32, v[0], v[1].x));
            } else {
                tris.push(slot as u32);
            }
        }
        let packets = tris
            .chunks(4)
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
            .collect();
        Flat { packets, spheres }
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
        let mut best: Option<FlatHit> = None;
        let lanes = Lanes::new(o, sh);
        for pk in &self.packets {
            let h = lanes.test(pk, tmax);
            let lanes_used = pk.valid & !skip_mask(pk, skip);
            // A zero-edge lane's f32 result is not final either way: re-test it.
            let mut retest = lanes_used & h.zero;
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
            while retest != 0 {
                let i = retest.trailing_zeros() as usize;
                retest &= retest - 1;
                let s = pk.slot[i];
                if let Some(h) = triangle::intersect_watertight(o, sh, &data[s as usize], 0.0, tmax)
                {
                    tmax = h.t;
                    best = Some(FlatHit {
                        slot: s,
                        t: h.t,
                        b: Some(h.b),
                    });
                }
            }
        }
        for &(s, c, r) in &self.spheres {
            if let Some(t) = sphere::intersect(o, d, c, r, 0.0, tmax) {
                tmax = t;
                best = Some(FlatHit {
                    slot: s,
                    t,
                    b: None,
                });
            }
        }
        best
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
        let lanes = Lanes::new(o, sh);
        for pk in &self.packets {
            let h = lanes.test(pk, tmax);
            let lanes_used = pk.valid & !skip_mask(pk, skip);
            if h.hit & lanes_used & !h.zero != 0 {
                return true;
            }
            let mut retest = lanes_used & h.zero;
            while retest != 0 {
                let i = retest.trailing_zeros() as usize;
                retest &= retest - 1;
                let s = pk.slot[i] as usize;
                if triangle::intersect_watertight(o, sh, &data[s], 0.0, tmax).is_some() {
                    return true;
                }
            }
        }
        self.spheres
            .iter()
            .any(|&(_, c, r)| sphere::intersect(o, d, c, r, 0.0, tmax).is_some())
    }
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
