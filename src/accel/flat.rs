//! Exhaustive ray queries for small scenes: every triangle tested, eight at a time.
//!
//! A CWBVH query has a fixed cost (ray set-up, stack, eight-wide node tests, the callback per
//! primitive) that dominates when the tree is two or three nodes deep. Below
//! [`FLAT_MAX_PRIMITIVES`] the scene's triangles are instead stored eight to a packet in
//! structure-of-arrays form and tested with the watertight test of `triangle`, run on the
//! eight-lane type of the dispatch copy ([`Wide`], `docs/design/small-scenes.md`). It is the
//! same generic code as the one-triangle test, so a lane's distance and barycentrics are that
//! test's bit for bit; a lane whose edge function rounds to exactly zero is re-tested by the
//! one-triangle test, which decides it in f64.

use glam::Vec3;

use super::ray::Ray;
use super::sphere::{self, is_sphere};
use super::triangle::{self, shear, Edges, RayShear};
use crate::simd::{Bits, Wide, F8};

/// Scenes with at most this many primitives are queried exhaustively instead of through
/// the BVH (`docs/design/small-scenes.md`).
pub const FLAT_MAX_PRIMITIVES: usize = 32;

/// Eight triangles, vertex-major: `p[vertex][axis]` holds that coordinate of the eight.
#[derive(Clone, Copy, Debug)]
struct Packet {
    p: [[F8; 3]; 3],
    /// BVH slots of the lanes; unused lanes repeat lane 0 (they are masked out).
    slot: [u32; 8],
    /// Bit i set: lane i holds a triangle.
    valid: u32,
}

impl Packet {
    /// The triangles of slots `slots` (1 to 8 of them).
    fn new(slots: &[u32], data: &[[Vec3; 3]]) -> Self {
        let slot: [u32; 8] = std::array::from_fn(|i| slots.get(i).copied().unwrap_or(slots[0]));
        let p = [0, 1, 2]
            .map(|vert| [0, 1, 2].map(|axis| F8(slot.map(|s| data[s as usize][vert][axis]))));
        Packet {
            p,
            slot,
            valid: (1u32 << slots.len()) - 1,
        }
    }

    /// The test on every lane: the edge values, the lanes the ray crosses at a distance in
    /// (0, `tmax`), and the lanes to re-test, both among those holding a triangle other than
    /// `skip`. The distance is `finish`'s, t_scaled · (1/det), computed in lanes.
    #[inline(always)]
    fn test<W: Wide>(
        &self,
        r: &([usize; 3], [W; 3], [W; 3]),
        skip: u32,
        tmax: f32,
    ) -> (Edges<W>, u32, u32) {
        let (k, o, s) = r;
        // Written out, not `array::map`: see `RayShear::lanes`.
        let load = |v: usize| {
            let p = &self.p[v];
            [W::load(&p[0]), W::load(&p[1]), W::load(&p[2])]
        };
        let a = shear(*k, o, s, &load(0));
        let b = shear(*k, o, s, &load(1));
        let c = shear(*k, o, s, &load(2));
        let e = Edges::new(a, b, c);
        let mut used = self.valid;
        for i in 0..8 {
            used &= !(((self.slot[i] == skip) as u32) << i);
        }
        let zero = e.zero().bits() & used;
        let t = e.t_scaled * (W::splat(1.0) / e.det);
        let in_range = t.gt(W::splat(0.0)) & t.lt(W::splat(tmax));
        let live = (e.crosses() & in_range).bits() & used & !zero;
        (e, live, zero)
    }
}

/// Lane `i` of eight-lane edge values, for the one-triangle finish.
#[inline(always)]
fn lane<W: Wide>(e: &Edges<W>, i: usize) -> Edges<f32> {
    Edges {
        u: e.u.to_array()[i],
        v: e.v.to_array()[i],
        w: e.w.to_array()[i],
        det: e.det.to_array()[i],
        t_scaled: e.t_scaled.to_array()[i],
    }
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
        Flat {
            packets: tris.chunks(8).map(|c| Packet::new(c, data)).collect(),
            spheres,
        }
    }

    /// How many primitives are packed.
    #[cfg(test)]
    pub fn primitives(&self) -> usize {
        self.packets
            .iter()
            .map(|p| p.valid.count_ones() as usize)
            .sum::<usize>()
            + self.spheres.len()
    }

    /// The closest hit in (0, `tmax`), skipping slot `skip`, in lanes of `W`.
    #[inline(always)]
    pub fn closest<W: Wide>(
        &self,
        ray: &Ray,
        sh: &RayShear,
        data: &[[Vec3; 3]],
    ) -> Option<FlatHit> {
        let (o, d, skip, mut tmax) = (ray.o, ray.d, ray.skip, ray.tmax);
        let r = sh.lanes::<W>(o);
        let mut best = None;
        for pk in &self.packets {
            let (e, live, zero) = pk.test(&r, skip, tmax);
            // Lane by lane in slot order, with a strict comparison: of two triangles at
            // exactly the same distance the first wins, as in a scan of the slots.
            let mut todo = live | zero;
            while todo != 0 {
                let i = todo.trailing_zeros() as usize;
                todo &= todo - 1;
                let h = if live & (1 << i) != 0 {
                    triangle::finish(lane(&e, i), 0.0, tmax)
                } else {
                    triangle::intersect_watertight(o, sh, &data[pk.slot[i] as usize], 0.0, tmax)
                };
                if let Some(h) = h {
                    tmax = h.t;
                    best = Some(FlatHit {
                        slot: pk.slot[i],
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

    /// Whether anything lies in (0, `tmax`), skipping slot `skip`, in lanes of `W`.
    #[inline(always)]
    pub fn any<W: Wide>(&self, ray: &Ray, sh: &RayShear, data: &[[Vec3; 3]]) -> bool {
        let (o, d, skip, tmax) = (ray.o, ray.d, ray.skip, ray.tmax);
        // Spheres first: in a room they are what blocks most shadow rays.
        if self
            .spheres
            .iter()
            .any(|&(_, c, r)| sphere::intersect(o, d, c, r, 0.0, tmax).is_some())
        {
            return true;
        }
        let r = sh.lanes::<W>(o);
        for pk in &self.packets {
            let (_, live, mut zero) = pk.test(&r, skip, tmax);
            if live != 0 {
                return true;
            }
            while zero != 0 {
                let i = zero.trailing_zeros() as usize;
                zero &= zero - 1;
                let v = &data[pk.slot[i] as usize];
                if triangle::intersect_watertight(o, sh, v, 0.0, tmax).is_some() {
                    return true;
                }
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

    /// The packets return the scalar test's slot, distance and barycentrics bit for bit (the
    /// closest over every slot, as brute force finds it), and the same occlusion answers, from
    /// inside and outside the box and along its edges and diagonals (where lanes hand over to
    /// the f64 decision).
    #[test]
    fn packets_agree_with_the_scalar_test_bit_for_bit() {
        let data = box_data();
        let flat = Flat::new(&data);
        assert_eq!(flat.primitives(), data.len());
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
                let ray = Ray { o, d, tmax, skip };
                let got = flat.closest::<F8>(&ray, &sh, &data);
                let mut want: Option<FlatHit> = None;
                let mut best = tmax;
                for (slot, v) in data.iter().enumerate() {
                    if slot as u32 != skip {
                        if let Some(h) = triangle::intersect_watertight(o, &sh, v, 0.0, best) {
                            best = h.t;
                            want = Some(FlatHit {
                                slot: slot as u32,
                                t: h.t,
                                b: Some(h.b),
                            });
                        }
                    }
                }
                let key = |h: &Option<FlatHit>| {
                    h.as_ref()
                        .map(|h| (h.t.to_bits(), h.b.map(|b| b.map(f32::to_bits))))
                };
                assert_eq!(key(&got), key(&want), "ray {i} from {o} along {d}");
                assert_eq!(flat.any::<F8>(&ray, &sh, &data), want.is_some());
                hits += got.is_some() as u32;
            }
        }
        assert!(hits > 10_000, "{hits}");
    }
}
