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
use super::triangle::{self, shear, Edges, RayShear, TriHit};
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

    /// The test on every lane: the hits' distances and barycentrics, the lanes hit at a
    /// distance in (0, `tmax`), and the lanes to re-test, both among those holding a triangle
    /// other than the lanes of `skip` (bits, [`Flat::skip_lane`]).
    #[inline(always)]
    fn test<W: Wide>(
        &self,
        r: &([usize; 3], [W; 3], [W; 3]),
        skip: u32,
        tmax: f32,
    ) -> (W, [W; 3], u32, u32) {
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
        let used = self.valid & !skip;
        let zero = e.zero().bits() & used;
        let (t, bary, in_range) = triangle::finish_lanes(&e, W::splat(0.0), W::splat(tmax));
        let hit = (e.crosses() & in_range).bits() & used & !zero;
        (t, bary, hit, zero)
    }
}

/// The small-scene index: triangles in packets, spheres in a list.
#[derive(Clone, Debug)]
pub(super) struct Flat {
    packets: Vec<Packet>,
    /// Per slot, the packet and lane bit of its triangle ((`usize::MAX`, 0) for a sphere):
    /// a ray's skipped slot is found once per query, not compared with every lane (that cost
    /// the point-lit room's Whitted render 6 % of its instructions: `docs/design/small-scenes.md`).
    lane: Vec<(usize, u32)>,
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
        let mut lane = vec![(usize::MAX, 0); data.len()];
        for (i, &slot) in tris.iter().enumerate() {
            lane[slot as usize] = (i / 8, 1 << (i % 8));
        }
        Flat {
            packets: tris.chunks(8).map(|c| Packet::new(c, data)).collect(),
            lane,
            spheres,
        }
    }

    /// The packet and lane bit of slot `skip`'s triangle, or (`usize::MAX`, 0) if it is none
    /// (a sphere, or `u32::MAX`: no slot).
    #[inline(always)]
    fn skip_lane(&self, skip: u32) -> (usize, u32) {
        self.lane
            .get(skip as usize)
            .copied()
            .unwrap_or((usize::MAX, 0))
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
        let (skip_pk, skip_bit) = self.skip_lane(skip);
        for (pi, pk) in self.packets.iter().enumerate() {
            let skip = if pi == skip_pk { skip_bit } else { 0 };
            let (t, bary, hit, zero) = pk.test(&r, skip, tmax);
            let mut todo = hit | zero;
            if todo == 0 {
                continue;
            }
            // Written out, not `array::map`: see `RayShear::lanes`.
            let [b0, b1, b2] = bary;
            let (t, bary) = (t.to_array(), [b0.to_array(), b1.to_array(), b2.to_array()]);
            // Lane by lane in slot order, with a strict comparison: of two triangles at
            // exactly the same distance the first wins, as in a scan of the slots. (Every
            // lane of `hit` lies below the packet's starting `tmax`; `tmax` only falls.)
            while todo != 0 {
                let i = todo.trailing_zeros() as usize;
                todo &= todo - 1;
                let h = if hit & (1 << i) != 0 {
                    (t[i] < tmax).then(|| TriHit {
                        t: t[i],
                        b: [bary[0][i], bary[1][i], bary[2][i]],
                    })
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
        self.any_where::<W>(ray, sh, data, |_| true)
    }

    /// [`Flat::any`] counting only the slots for which `blocks` holds (the others, lights'
    /// surfaces, let the ray through). Inlined, so that `any`'s constant filter folds away.
    #[inline(always)]
    pub fn any_where<W: Wide>(
        &self,
        ray: &Ray,
        sh: &RayShear,
        data: &[[Vec3; 3]],
        blocks: impl Fn(u32) -> bool,
    ) -> bool {
        let (o, d, skip, tmax) = (ray.o, ray.d, ray.skip, ray.tmax);
        // Spheres first: in a room they are what blocks most shadow rays.
        if self
            .spheres
            .iter()
            .any(|&(slot, c, r)| blocks(slot) && sphere::intersect(o, d, c, r, 0.0, tmax).is_some())
        {
            return true;
        }
        let r = sh.lanes::<W>(o);
        let (skip_pk, skip_bit) = self.skip_lane(skip);
        for (pi, pk) in self.packets.iter().enumerate() {
            let skip = if pi == skip_pk { skip_bit } else { 0 };
            let (_, _, mut hit, mut zero) = pk.test(&r, skip, tmax);
            while hit != 0 {
                let i = hit.trailing_zeros() as usize;
                hit &= hit - 1;
                if blocks(pk.slot[i]) {
                    return true;
                }
            }
            while zero != 0 {
                let i = zero.trailing_zeros() as usize;
                zero &= zero - 1;
                let v = &data[pk.slot[i] as usize];
                if blocks(pk.slot[i])
                    && triangle::intersect_watertight(o, sh, v, 0.0, tmax).is_some()
                {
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
    use crate::simd::{self, Isa, Kernel, Portable};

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
        let mut data: Vec<[Vec3; 3]> = quads
            .iter()
            .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
            .collect();
        // Three spheres (slot markers as `Accel` writes them), one of them cut by the middle
        // plane and one touching the wall x = 1.
        for (centre, r) in [
            (c(0.3, 0.3, 0.3), 0.2),
            (c(0.6, 0.5, 0.6), 0.25),
            (c(0.85, 0.8, 0.2), 0.15),
        ] {
            data.push([centre, c(r, f32::NAN, f32::NAN), Vec3::NAN]);
        }
        data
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
        let mut rays = Vec::new();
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
                let ray = Ray {
                    o,
                    d,
                    tmax,
                    skip,
                    skip_inner: Ray::NO_SKIP,
                };
                let got = flat.closest::<F8>(&ray, &sh, &data);
                let mut want: Option<FlatHit> = None;
                let mut best = tmax;
                for (slot, v) in data.iter().enumerate() {
                    if is_sphere(v) {
                        if let Some(t) = sphere::intersect(o, d, v[0], v[1].x, 0.0, best) {
                            best = t;
                            want = Some(FlatHit {
                                slot: slot as u32,
                                t,
                                b: None,
                            });
                        }
                    } else if slot as u32 != skip {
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
                rays.push((ray, sh));
            }
        }
        assert!(hits > 10_000, "{hits}");
        // The dispatched copy's lanes (AVX on this CPU, if it has it) answer as the portable
        // ones, bit for bit.
        let q = Queries {
            flat: &flat,
            data: &data,
            rays: &rays,
        };
        assert!(simd::dispatch(q) == q.run::<Portable>());
    }

    /// Every query of `rays`, as (slot, distance bits, barycentric bits) and occlusion.
    #[derive(Clone, Copy)]
    struct Queries<'a> {
        flat: &'a Flat,
        data: &'a [[Vec3; 3]],
        rays: &'a [(Ray, RayShear)],
    }

    type Answer = (Option<(u32, u32, Option<[u32; 3]>)>, bool);

    impl simd::Kernel for Queries<'_> {
        type Output = Vec<Answer>;
        #[inline(always)]
        fn run<I: Isa>(self) -> Vec<Answer> {
            let mut out = Vec::with_capacity(self.rays.len());
            for (ray, sh) in self.rays {
                let h = self.flat.closest::<I::W>(ray, sh, self.data);
                let h = h.map(|h| (h.slot, h.t.to_bits(), h.b.map(|b| b.map(f32::to_bits))));
                out.push((h, self.flat.any::<I::W>(ray, sh, self.data)));
            }
            out
        }
    }
}
