//! Ray queries for eight rays at once on small scenes (those the `flat` index serves): each
//! primitive is tested against the eight rays held in the lanes, instead of each ray against
//! the primitives.
//!
//! Every lane computes the operations of the one-ray query ([`Accel::intersect`],
//! [`Accel::occluded`] with the watertight test) in the same order, so its hit is that query's
//! bit for bit: the same triangles win ties (slot order, a group of four's re-tests after its
//! other hits), an edge function that rounds to zero is decided by the scalar test in f64,
//! and the hit records are built by the same formulas (`tests::lanes_match_the_one_ray_queries`).
//! The lane loops are plain arrays that the compiler turns into vector instructions in each
//! copy of the render loop.

use glam::Vec3;

use super::{is_sphere, sphere, triangle, Accel, PrimRef, Ray};

/// Rays per query.
pub const N: usize = 8;

/// One `f32` per lane.
pub type F = [f32; N];

/// A vector per lane, by component.
#[derive(Clone, Copy, Debug, Default)]
pub struct V {
    pub x: F,
    pub y: F,
    pub z: F,
}

impl V {
    /// Lane `i` as a vector.
    #[inline(always)]
    pub fn get(&self, i: usize) -> Vec3 {
        Vec3::new(self.x[i], self.y[i], self.z[i])
    }

    /// Sets lane `i`.
    #[inline(always)]
    pub fn set(&mut self, i: usize, v: Vec3) {
        self.x[i] = v.x;
        self.y[i] = v.y;
        self.z[i] = v.z;
    }
}

/// Eight rays (unit directions), by component.
#[derive(Clone, Copy, Debug)]
pub struct Rays {
    pub o: V,
    pub d: V,
    pub tmax: F,
    /// See [`Ray::skip`].
    pub skip: [u32; N],
    /// Lanes that hold a ray; the others are not tested and report no hit.
    pub active: [bool; N],
}

impl Default for Rays {
    fn default() -> Self {
        Rays {
            o: V::default(),
            d: V::default(),
            tmax: [f32::INFINITY; N],
            skip: [Ray::NO_SKIP; N],
            active: [false; N],
        }
    }
}

impl Rays {
    /// Lane `i` as a ray.
    pub fn get(&self, i: usize) -> Ray {
        Ray {
            o: self.o.get(i),
            d: self.d.get(i),
            tmax: self.tmax[i],
            skip: self.skip[i],
        }
    }
}

/// The closest hits of eight rays: per lane, the hit primitive's index in
/// [`LaneScene::prims`] (`NONE` for a miss) and the hit record's fields that the path tracer
/// reads, as [`Accel::intersect`]'s `Hit` has them.
#[derive(Clone, Copy, Debug)]
pub struct Hits {
    pub prim: [u32; N],
    pub t: F,
    pub p: V,
    pub p_err: V,
    /// Unit geometric normal, not flipped (triangles: by winding; spheres: outward). The
    /// shading normal is the same: the lanes serve flat-shaded meshes only.
    pub ng: V,
    pub front: [bool; N],
    /// What a ray spawned here skips (`Hit::spawn`).
    pub skip: [u32; N],
}

impl Hits {
    pub const NONE: u32 = u32::MAX;
}

/// A primitive of the lanes' scene.
#[derive(Clone, Copy, Debug)]
pub struct LanePrim {
    pub prim: PrimRef,
    pub material: u32,
}

/// A small scene's primitives as the eight-ray queries read them: triangles in slot order,
/// then spheres in slot order (the order in which `flat` tests them).
pub struct LaneScene {
    tris: Vec<([Vec3; 3], Vec3, u32)>,
    spheres: Vec<(Vec3, f32)>,
    /// Triangles then spheres: what each is.
    pub prims: Vec<LanePrim>,
}

impl Accel<'_> {
    /// The eight-ray queries' scene, when this accelerator runs the small-scene index with the
    /// watertight test and every mesh is flat-shaded (no shading normals to interpolate and no
    /// shading point to lift, which the lanes do not compute).
    pub fn lane_scene(&self) -> Option<LaneScene> {
        self.flat()?;
        if self
            .scene
            .meshes
            .iter()
            .enumerate()
            .any(|(i, m)| !(m.normals.is_empty() || self.flat_shaded[i]))
        {
            return None;
        }
        let mut tris = Vec::new();
        let mut spheres = Vec::new();
        let mut tri_prims = Vec::new();
        let mut sphere_prims = Vec::new();
        for (slot, v) in self.data.iter().enumerate() {
            let (pr, ng) = self.slot_prims[slot];
            if is_sphere(v) {
                let s = &self.scene.spheres[pr.index as usize];
                spheres.push((v[0], v[1].x));
                sphere_prims.push(LanePrim {
                    prim: pr,
                    material: s.material,
                });
                // The hit record takes the scene's sphere; the slot data is a copy of it.
                debug_assert!(s.center == v[0] && s.radius == v[1].x);
            } else {
                tris.push((*v, ng, slot as u32));
                tri_prims.push(LanePrim {
                    prim: pr,
                    material: self.scene.meshes[pr.mesh as usize].material,
                });
            }
        }
        tri_prims.extend(sphere_prims);
        Some(LaneScene {
            tris,
            spheres,
            prims: tri_prims,
        })
    }
}

/// Per-lane constants of the watertight test (`triangle::RayShear`).
struct Shear {
    k: [[u32; N]; 3],
    s: [F; 3],
    /// The origin's components in the permuted order.
    o: [F; 3],
}

#[inline(always)]
fn pick(k: u32, x: f32, y: f32, z: f32) -> f32 {
    if k == 0 {
        x
    } else if k == 1 {
        y
    } else {
        z
    }
}

impl Shear {
    #[inline(always)]
    fn new(r: &Rays) -> Self {
        let mut sh = Shear {
            k: [[0; N]; 3],
            s: [[0.0; N]; 3],
            o: [[0.0; N]; 3],
        };
        for i in 0..N {
            let (dx, dy, dz) = (r.d.x[i], r.d.y[i], r.d.z[i]);
            let (ax, ay, az) = (dx.abs(), dy.abs(), dz.abs());
            let kz = if ax > ay {
                if ax > az {
                    0
                } else {
                    2
                }
            } else if ay > az {
                1
            } else {
                2
            };
            let dkz = pick(kz, dx, dy, dz);
            let neg = dkz < 0.0;
            // RayShear's table [[1, 2], [2, 1], [2, 0], [0, 2], [0, 1], [1, 0]]: the next two
            // axes after kz, swapped when d[kz] < 0.
            let wrap = |a: u32| if a >= 3 { a - 3 } else { a };
            let (k1, k2) = (wrap(kz + 1), wrap(kz + 2));
            let (kx, ky) = if neg { (k2, k1) } else { (k1, k2) };
            let inv = 1.0 / dkz;
            sh.k[0][i] = kx;
            sh.k[1][i] = ky;
            sh.k[2][i] = kz;
            sh.s[0][i] = pick(kx, dx, dy, dz) * inv;
            sh.s[1][i] = pick(ky, dx, dy, dz) * inv;
            sh.s[2][i] = inv;
            let (ox, oy, oz) = (r.o.x[i], r.o.y[i], r.o.z[i]);
            sh.o[0][i] = pick(kx, ox, oy, oz);
            sh.o[1][i] = pick(ky, ox, oy, oz);
            sh.o[2][i] = pick(kz, ox, oy, oz);
        }
        sh
    }

    /// The one-ray shear of lane `i` (for the scalar re-test).
    fn lane(&self, i: usize, d: Vec3) -> triangle::RayShear {
        let sh = triangle::RayShear::new(d);
        debug_assert_eq!(
            sh.parts().0,
            [0, 1, 2].map(|a| self.k[a][i] as usize),
            "lane shear"
        );
        sh
    }
}

/// The f32 part of the watertight test of one triangle against the lanes: the edge
/// functions, det and scaled t, whether the lane is a candidate, and whether an edge function
/// rounded to zero (to be re-tested).
struct TriLanes {
    u: F,
    v: F,
    w: F,
    det: F,
    t_scaled: F,
    candidate: [u32; N],
    zero: [u32; N],
}

#[inline(always)]
fn test_tri(sh: &Shear, v: &[Vec3; 3]) -> TriLanes {
    let mut out = TriLanes {
        u: [0.0; N],
        v: [0.0; N],
        w: [0.0; N],
        det: [0.0; N],
        t_scaled: [0.0; N],
        candidate: [0; N],
        zero: [0; N],
    };
    for i in 0..N {
        let [kx, ky, kz] = [sh.k[0][i], sh.k[1][i], sh.k[2][i]];
        // `RayShear::apply`, on the permuted components.
        let apply = |p: Vec3| {
            let z = pick(kz, p.x, p.y, p.z) - sh.o[2][i];
            (
                (pick(kx, p.x, p.y, p.z) - sh.o[0][i]) - sh.s[0][i] * z,
                (pick(ky, p.x, p.y, p.z) - sh.o[1][i]) - sh.s[1][i] * z,
                sh.s[2][i] * z,
            )
        };
        let (ax, ay, az) = apply(v[0]);
        let (bx, by, bz) = apply(v[1]);
        let (cx, cy, cz) = apply(v[2]);
        let u = cx * by - cy * bx;
        let vv = ax * cy - ay * cx;
        let w = bx * ay - by * ax;
        let zero = (u == 0.0) | (vv == 0.0) | (w == 0.0);
        let neg = (u < 0.0) | (vv < 0.0) | (w < 0.0);
        let pos = (u > 0.0) | (vv > 0.0) | (w > 0.0);
        let det = u + vv + w;
        let t_scaled = u * az + vv * bz + w * cz;
        let same_sign = ((det > 0.0) & (t_scaled > 0.0)) | ((det < 0.0) & (t_scaled < 0.0));
        out.u[i] = u;
        out.v[i] = vv;
        out.w[i] = w;
        out.det[i] = det;
        out.t_scaled[i] = t_scaled;
        out.candidate[i] = (!(neg & pos) & same_sign) as u32;
        out.zero[i] = zero as u32;
    }
    out
}

/// `sphere::intersect` on the lanes: the nearest root in (0, `tmax`), or +∞.
#[inline(always)]
fn test_sphere(r: &Rays, c: Vec3, radius: f32, tmax: &F) -> F {
    let mut out = [f32::INFINITY; N];
    for i in 0..N {
        let f = r.o.get(i) - c;
        let d = r.d.get(i);
        let b = -f.dot(d);
        let l = f + d * b;
        let r2 = radius * radius;
        let disc = r2 - l.length_squared();
        let c2 = f.length_squared() - r2;
        let q = b + disc.sqrt().copysign(b);
        let (t0, t1) = if q == 0.0 { (0.0, 0.0) } else { (c2 / q, q) };
        let (t0, t1) = if t0 > t1 { (t1, t0) } else { (t0, t1) };
        let t = if t0 > 0.0 && t0 < tmax[i] {
            t0
        } else if t1 > 0.0 && t1 < tmax[i] {
            t1
        } else {
            f32::INFINITY
        };
        out[i] = if disc < 0.0 { f32::INFINITY } else { t };
    }
    out
}

impl LaneScene {
    /// The closest hits of the active lanes of `r` (as [`Accel::intersect`] per lane).
    #[inline(always)]
    pub fn closest(&self, r: &Rays) -> Hits {
        super::count_rays(r.active.iter().filter(|&&a| a).count() as u64);
        let sh = Shear::new(r);
        let active: [u32; N] = r.active.map(u32::from);
        let mut best_t = r.tmax;
        let mut best = [Hits::NONE; N];
        let mut bary = [[0.0f32; N]; 3];
        for (g, group) in self.tris.chunks(4).enumerate() {
            // Lanes with a zero edge function in this group: bit j for its triangle j.
            let mut retest = [0u32; N];
            for (j, (v, _, slot)) in group.iter().enumerate() {
                let h = test_tri(&sh, v);
                let k = (g * 4 + j) as u32;
                // Selects into new arrays rather than conditional stores: the compiler made
                // those masked stores, which the next triangle's loads cannot forward from.
                let (mut nt, mut nb, mut nbary) = (best_t, best, bary);
                for i in 0..N {
                    let used = (active[i] != 0) & (r.skip[i] != *slot);
                    // `flat::wide::finish`.
                    let inv = 1.0 / h.det[i];
                    let t = h.t_scaled[i] * inv;
                    let take = used
                        & (h.candidate[i] != 0)
                        & (h.zero[i] == 0)
                        & (t > 0.0)
                        & (t < best_t[i]);
                    nt[i] = if take { t } else { best_t[i] };
                    nb[i] = if take { k } else { best[i] };
                    nbary[0][i] = if take { h.u[i] * inv } else { bary[0][i] };
                    nbary[1][i] = if take { h.v[i] * inv } else { bary[1][i] };
                    nbary[2][i] = if take { h.w[i] * inv } else { bary[2][i] };
                    retest[i] |= ((used & (h.zero[i] != 0)) as u32) << j;
                }
                (best_t, best, bary) = (nt, nb, nbary);
            }
            if retest.iter().all(|&m| m == 0) {
                continue;
            }
            for i in 0..N {
                let mut m = retest[i];
                while m != 0 {
                    let j = m.trailing_zeros() as usize;
                    m &= m - 1;
                    let ray = r.get(i);
                    let lane_sh = sh.lane(i, ray.d);
                    let (v, _, _) = &group[j];
                    if let Some(h) =
                        triangle::intersect_watertight(ray.o, &lane_sh, v, 0.0, best_t[i])
                    {
                        best_t[i] = h.t;
                        best[i] = (g * 4 + j) as u32;
                        for (a, b) in bary.iter_mut().zip(h.b) {
                            a[i] = b;
                        }
                    }
                }
            }
        }
        let nt = self.tris.len() as u32;
        for (s, &(c, radius)) in self.spheres.iter().enumerate() {
            let t = test_sphere(r, c, radius, &best_t);
            let (mut nt_, mut nb) = (best_t, best);
            for i in 0..N {
                let take = (active[i] != 0) & (t[i] < best_t[i]);
                nt_[i] = if take { t[i] } else { best_t[i] };
                nb[i] = if take { nt + s as u32 } else { best[i] };
            }
            (best_t, best) = (nt_, nb);
        }
        self.records(r, best, best_t, &bary)
    }

    /// The hit records (`Accel::hit_record` for flat-shaded triangles and spheres).
    #[inline(always)]
    fn records(&self, r: &Rays, best: [u32; N], t: F, bary: &[F; 3]) -> Hits {
        let mut h = Hits {
            prim: best,
            t,
            p: V::default(),
            p_err: V::default(),
            ng: V::default(),
            front: [false; N],
            skip: [Ray::NO_SKIP; N],
        };
        let nt = self.tris.len();
        for i in 0..N {
            let k = best[i] as usize;
            if best[i] == Hits::NONE {
                continue;
            }
            let (o, d) = (r.o.get(i), r.d.get(i));
            let (p, n, err, skip) = if k < nt {
                let (v, ng, slot) = &self.tris[k];
                let (p, err) = triangle::hit_point(v, [bary[0][i], bary[1][i], bary[2][i]]);
                (p, *ng, err, *slot)
            } else {
                let (c, radius) = self.spheres[k - nt];
                let (p, n, err) = sphere::hit_point(o, d, t[i], c, radius);
                (p, n, err, Ray::NO_SKIP)
            };
            h.p.set(i, p);
            h.p_err.set(i, err);
            h.ng.set(i, n);
            h.front[i] = d.dot(n) < 0.0;
            h.skip[i] = skip;
        }
        h
    }

    /// Whether anything blocks each active lane of `r` before its `tmax` (as
    /// [`Accel::occluded`] per lane); inactive lanes report `false`.
    #[inline(always)]
    pub fn occluded(&self, r: &Rays) -> [bool; N] {
        super::count_rays(r.active.iter().filter(|&&a| a).count() as u64);
        let active: [u32; N] = r.active.map(u32::from);
        let mut hit = [0u32; N];
        for &(c, radius) in &self.spheres {
            let t = test_sphere(r, c, radius, &r.tmax);
            for i in 0..N {
                hit[i] |= (t[i] < f32::INFINITY) as u32;
            }
        }
        let sh = Shear::new(r);
        for (v, _, slot) in &self.tris {
            if (0..N).all(|i| (hit[i] | (active[i] ^ 1)) != 0) {
                break;
            }
            let h = test_tri(&sh, v);
            let mut retest = [0u32; N];
            for i in 0..N {
                let used = (active[i] != 0) & (r.skip[i] != *slot);
                let t = h.t_scaled[i] * (1.0 / h.det[i]);
                hit[i] |=
                    (used & (h.candidate[i] != 0) & (h.zero[i] == 0) & (t > 0.0) & (t < r.tmax[i]))
                        as u32;
                retest[i] = (used & (h.zero[i] != 0)) as u32 & (hit[i] ^ 1);
            }
            if retest.iter().all(|&m| m == 0) {
                continue;
            }
            for i in 0..N {
                if retest[i] != 0 {
                    let ray = r.get(i);
                    let lane_sh = sh.lane(i, ray.d);
                    hit[i] = triangle::intersect_watertight(ray.o, &lane_sh, v, 0.0, r.tmax[i])
                        .is_some() as u32;
                }
            }
        }
        std::array::from_fn(|i| (hit[i] & active[i]) != 0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Mesh, Scene, Sphere};

    /// A closed box of 12 triangles with two spheres inside and a shared-edge diagonal on
    /// every face: rays through edges and vertices exercise the zero-edge re-test.
    fn box_scene() -> Scene {
        let mut m = Mesh::default();
        let c = [
            Vec3::new(-1.0, 0.0, -1.0),
            Vec3::new(1.0, 0.0, -1.0),
            Vec3::new(1.0, 2.0, -1.0),
            Vec3::new(-1.0, 2.0, -1.0),
            Vec3::new(-1.0, 0.0, 1.0),
            Vec3::new(1.0, 0.0, 1.0),
            Vec3::new(1.0, 2.0, 1.0),
            Vec3::new(-1.0, 2.0, 1.0),
        ];
        m.positions = c.to_vec();
        for f in [
            [0, 1, 2, 3],
            [5, 4, 7, 6],
            [4, 0, 3, 7],
            [1, 5, 6, 2],
            [3, 2, 6, 7],
            [4, 5, 1, 0],
        ] {
            m.indices.push([f[0], f[1], f[2]]);
            m.indices.push([f[0], f[2], f[3]]);
        }
        Scene {
            meshes: vec![m],
            spheres: vec![
                Sphere {
                    name: "a".into(),
                    center: Vec3::new(-0.45, 0.35, -0.3),
                    radius: 0.35,
                    material: 0,
                },
                Sphere {
                    name: "b".into(),
                    center: Vec3::new(0.45, 0.35, 0.25),
                    radius: 0.35,
                    material: 0,
                },
            ],
            materials: vec![crate::scene::Material::default_grey()],
            ..Default::default()
        }
    }

    #[test]
    fn lanes_match_the_one_ray_queries() {
        let scene = box_scene();
        let accel = Accel::build(&scene);
        let ls = accel.lane_scene().expect("a small flat scene");
        let mut rng = crate::sampling::Sampler::new(7, 0, 1);
        let mut checked = 0;
        for round in 0..4000 {
            let mut r = Rays::default();
            for i in 0..N {
                // Origins inside the box, some on the grid of edges and vertices; directions
                // random, some towards a vertex or along an axis.
                let mut u = || rng.next_f32();
                let o = if round % 3 == 0 {
                    Vec3::new(0.0, 1.0, 0.0)
                } else {
                    Vec3::new(u() * 1.8 - 0.9, u() * 1.8 + 0.1, u() * 1.8 - 0.9)
                };
                let target = match round % 4 {
                    0 => c_vertex(i),
                    1 => Vec3::new(u().round() * 2.0 - 1.0, 1.0, u() * 2.0 - 1.0),
                    _ => Vec3::new(u() * 4.0 - 2.0, u() * 4.0 - 1.0, u() * 4.0 - 2.0),
                };
                let Some(d) = (target - o).try_normalize() else {
                    continue;
                };
                r.o.set(i, o);
                r.d.set(i, d);
                r.active[i] = i != 5 || round % 2 == 0;
                r.tmax[i] = if round % 5 == 0 { 1.3 } else { f32::INFINITY };
                r.skip[i] = if round % 7 == 0 {
                    (i % 12) as u32
                } else {
                    Ray::NO_SKIP
                };
            }
            let h = ls.closest(&r);
            let occ = ls.occluded(&r);
            for i in 0..N {
                if !r.active[i] {
                    assert_eq!(h.prim[i], Hits::NONE);
                    assert!(!occ[i]);
                    continue;
                }
                let ray = r.get(i);
                assert_eq!(occ[i], accel.occluded(&ray), "occluded, lane {i} {ray:?}");
                match accel.intersect(&ray) {
                    None => assert_eq!(h.prim[i], Hits::NONE, "{ray:?}"),
                    Some(one) => {
                        assert_ne!(h.prim[i], Hits::NONE, "{ray:?}");
                        let lp = ls.prims[h.prim[i] as usize];
                        assert_eq!(lp.prim, one.prim);
                        assert_eq!(lp.material, one.material);
                        assert_eq!(h.t[i].to_bits(), one.t.to_bits());
                        assert_eq!(
                            h.p.get(i).to_array().map(f32::to_bits),
                            one.p.to_array().map(f32::to_bits)
                        );
                        assert_eq!(h.p_err.get(i), one.p_err);
                        assert_eq!(h.ng.get(i), one.ng);
                        assert_eq!(h.ng.get(i), one.ns);
                        assert_eq!(h.front[i], one.front);
                        assert_eq!(h.skip[i], one.slot);
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 20_000, "{checked}");
    }

    fn c_vertex(i: usize) -> Vec3 {
        Vec3::new(
            if i & 1 == 0 { -1.0 } else { 1.0 },
            if i & 2 == 0 { 0.0 } else { 2.0 },
            if i & 4 == 0 { -1.0 } else { 1.0 },
        )
    }
}
