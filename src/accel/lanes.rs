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
//! copy of the render loop. Shadow rays that end on the emitters' plane may leave out the
//! triangles in it (`LaneScene::skip_occluders_in_plane`), which cannot change their answer.

// Lane loops index several arrays by the lane number on purpose: that is the form the
// compiler vectorises.
#![allow(clippy::needless_range_loop)]

use glam::Vec3;

use super::{is_sphere, triangle, Accel, PrimRef, Ray};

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
    /// The triangles that shadow rays test: those that do not bound the scene (`hull`; the
    /// lanes' shadow rays all end on an emitter).
    occluders: Vec<([Vec3; 3], Vec3, u32)>,
    /// The plane of `skip_occluders_in_plane` (a point and the unit normal), and the occluders
    /// off it (all of them before a call).
    plane: Option<(Vec3, Vec3)>,
    off_plane: Vec<([Vec3; 3], Vec3, u32)>,
    spheres: Vec<(Vec3, f32)>,
    /// Triangles then spheres: what each is.
    pub prims: Vec<LanePrim>,
    /// Whether the triangle tests run the AVX2 kernel (`avx2`): the CPU has it and the render
    /// loop's AVX2 copy runs, into which the kernel's intrinsics are inlined.
    avx2: bool,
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
        let occluders: Vec<_> = tris
            .iter()
            .filter(|t| !self.bounding.get(t.2 as usize).copied().unwrap_or(false))
            .copied()
            .collect();
        Some(LaneScene {
            tris,
            off_plane: occluders.clone(),
            plane: None,
            occluders,
            spheres,
            prims: tri_prims,
            avx2: avx2_in_use(),
        })
    }
}

/// Whether `p` lies in the plane through `a` with unit normal `n`, to the rounding of the
/// distance's computation.
pub fn in_plane(p: Vec3, a: Vec3, n: Vec3) -> bool {
    let d = n.dot(p - a).abs();
    d <= 8.0 * f32::EPSILON * (p.abs().max_element() + a.abs().max_element())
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

/// The f32 part of the watertight test of triangle `v` on lane `i`: the edge functions, det,
/// scaled t, whether the lane is a candidate, and whether an edge function rounded to zero
/// (to be re-tested). Called inside the lane loops of the queries, so that each loop is one
/// pass of vector instructions.
#[inline(always)]
fn tri_lane(sh: &Shear, v: &[Vec3; 3], i: usize) -> (f32, f32, f32, f32, f32, bool, bool) {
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
    (u, vv, w, det, t_scaled, !(neg & pos) & same_sign, zero)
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
    /// Whether the queries run their AVX2 kernels (the CPU has AVX2).
    pub fn avx2(&self) -> bool {
        self.avx2
    }

    /// Leaves out of [`LaneScene::occluded`]'s tests the triangles that lie in the plane
    /// through `a` with unit normal `n`, for a caller whose shadow rays all end on that plane:
    /// a ray meets the plane once, at its end, beyond its `tmax`. Where the origin's offset
    /// brings that meeting forward (a ray that grazes the plane, or one that starts on it),
    /// the query tests them after all, so that each lane's answer stays the one-ray query's.
    pub fn skip_occluders_in_plane(&mut self, a: Vec3, n: Vec3) {
        self.off_plane = self
            .occluders
            .iter()
            .filter(|(v, _, _)| !v.iter().all(|&p| in_plane(p, a, n)))
            .copied()
            .collect();
        self.plane = Some((a, n));
    }

    /// The triangles' part of [`LaneScene::closest`], portable.
    #[inline(always)]
    fn closest_tris(
        &self,
        r: &Rays,
        sh: &Shear,
        best_t: &mut F,
        best: &mut [u32; N],
        bary: &mut [F; 3],
    ) {
        let active: [u32; N] = r.active.map(u32::from);
        for (g, group) in self.tris.chunks(4).enumerate() {
            // Lanes with a zero edge function in this group: bit j for its triangle j.
            let mut retest = [0u32; N];
            for (j, (v, _, slot)) in group.iter().enumerate() {
                let k = (g * 4 + j) as u32;
                // Selects into fresh arrays: into copies of the old values, the compiler turns
                // them into masked stores, from which the next triangle's loads cannot forward
                // (a stall of the whole loop per triangle).
                let (mut nt, mut nb, mut nbary) = ([0.0; N], [0; N], [[0.0; N]; 3]);
                for i in 0..N {
                    let (u, vv, w, det, t_scaled, candidate, zero) = tri_lane(sh, v, i);
                    let used = (active[i] != 0) & (r.skip[i] != *slot);
                    // `flat::wide::finish`.
                    let inv = 1.0 / det;
                    let t = t_scaled * inv;
                    let take = used & candidate & !zero & (t > 0.0) & (t < best_t[i]);
                    nt[i] = if take { t } else { best_t[i] };
                    nb[i] = if take { k } else { best[i] };
                    nbary[0][i] = if take { u * inv } else { bary[0][i] };
                    nbary[1][i] = if take { vv * inv } else { bary[1][i] };
                    nbary[2][i] = if take { w * inv } else { bary[2][i] };
                    retest[i] |= ((used & zero) as u32) << j;
                }
                (*best_t, *best, *bary) = (nt, nb, nbary);
            }
            if retest.iter().any(|&m| m != 0) {
                self.retest_group(r, sh, group, g * 4, &retest, best_t, best, bary);
            }
        }
    }

    /// The scalar re-test of the lanes in `retest` (bit j: triangle j of `group`, number
    /// `first + j`), in triangle order: the zero-edge lanes of one group of four.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn retest_group(
        &self,
        r: &Rays,
        sh: &Shear,
        group: &[([Vec3; 3], Vec3, u32)],
        first: usize,
        retest: &[u32; N],
        best_t: &mut F,
        best: &mut [u32; N],
        bary: &mut [F; 3],
    ) {
        for i in 0..N {
            let mut m = retest[i];
            while m != 0 {
                let j = m.trailing_zeros() as usize;
                m &= m - 1;
                let ray = r.get(i);
                let lane_sh = sh.lane(i, ray.d);
                let (v, _, _) = &group[j];
                if let Some(h) = triangle::intersect_watertight(ray.o, &lane_sh, v, 0.0, best_t[i])
                {
                    best_t[i] = h.t;
                    best[i] = (first + j) as u32;
                    for (a, b) in bary.iter_mut().zip(h.b) {
                        a[i] = b;
                    }
                }
            }
        }
    }

    /// The closest hits of the active lanes of `r` (as [`Accel::intersect`] per lane).
    #[inline(always)]
    pub fn closest(&self, r: &Rays) -> Hits {
        super::count_rays(r.active.iter().filter(|&&a| a).count() as u64);
        let sh = Shear::new(r);
        let active: [u32; N] = r.active.map(u32::from);
        let mut best_t = r.tmax;
        let mut best = [Hits::NONE; N];
        let mut bary = [[0.0f32; N]; 3];
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            // SAFETY: `avx2` is set only when the CPU has AVX2.
            unsafe { avx2::closest(self, r, &sh, &mut best_t, &mut best, &mut bary) };
        } else {
            self.closest_tris(r, &sh, &mut best_t, &mut best, &mut bary);
        }
        #[cfg(not(target_arch = "x86_64"))]
        self.closest_tris(r, &sh, &mut best_t, &mut best, &mut bary);
        let nt = self.tris.len() as u32;
        for (s, &(c, radius)) in self.spheres.iter().enumerate() {
            let t = test_sphere(r, c, radius, &best_t);
            let (mut nt_, mut nb) = ([0.0; N], [0; N]);
            for i in 0..N {
                let take = (active[i] != 0) & (t[i] < best_t[i]);
                nt_[i] = if take { t[i] } else { best_t[i] };
                nb[i] = if take { nt + s as u32 } else { best[i] };
            }
            (best_t, best) = (nt_, nb);
        }
        self.records(r, best, best_t, &bary)
    }

    /// The hit records (`Accel::hit_record` for flat-shaded triangles and spheres): the hit
    /// primitives' data gathered lane by lane, then both records computed on every lane and
    /// the lane's selected, so that the arithmetic is vectorised.
    #[inline(always)]
    fn records(&self, r: &Rays, best: [u32; N], t: F, bary: &[F; 3]) -> Hits {
        let nt = self.tris.len();
        let mut v = [V::default(); 3];
        let mut ngs = V::default();
        let mut slot = [Ray::NO_SKIP; N];
        let mut centre = V::default();
        let mut radius = [0.0f32; N];
        let mut is_tri = [false; N];
        for i in 0..N {
            let k = best[i] as usize;
            if k < nt {
                let (tv, ng, s) = &self.tris[k];
                for (a, p) in v.iter_mut().zip(tv) {
                    a.set(i, *p);
                }
                ngs.set(i, *ng);
                slot[i] = *s;
                is_tri[i] = true;
            } else if let Some(&(c, rad)) = self.spheres.get(k.wrapping_sub(nt)) {
                centre.set(i, c);
                radius[i] = rad;
            }
        }
        let mut h = Hits {
            prim: best,
            t,
            p: V::default(),
            p_err: V::default(),
            ng: V::default(),
            front: [false; N],
            skip: [Ray::NO_SKIP; N],
        };
        let (g7, g5, g1) = (triangle::gamma(7), triangle::gamma(5), triangle::gamma(1));
        for i in 0..N {
            let (o, d) = (r.o.get(i), r.d.get(i));
            // `triangle::hit_point`.
            let (b0, b1, b2) = (bary[0][i], bary[1][i], bary[2][i]);
            let (w0, w1, w2) = (v[0].get(i) * b0, v[1].get(i) * b1, v[2].get(i) * b2);
            let tp = w0 + w1 + w2;
            let terr = (w0.abs() + w1.abs() + w2.abs()) * g7;
            // `sphere::hit_point`.
            let c = centre.get(i);
            let raw = o + d * t[i] - c;
            let rcp = 1.0 / raw.dot(raw).sqrt();
            let n = if rcp.is_finite() && rcp > 0.0 {
                raw * rcp
            } else {
                Vec3::Z
            };
            let local = n * radius[i];
            let sp = c + local;
            let serr = (local.abs() + c.abs()) * g5 + sp.abs() * g1;
            let tri = is_tri[i];
            let ng = if tri { ngs.get(i) } else { n };
            h.p.set(i, if tri { tp } else { sp });
            h.p_err.set(i, if tri { terr } else { serr });
            h.ng.set(i, ng);
            h.front[i] = d.dot(ng) < 0.0;
            h.skip[i] = slot[i];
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
        // A lane that meets the plane before its `tmax` (within half the 1e-4 by which
        // `tmax` falls short of the emitter; `!(≥)` for a ray in the plane, whose t is NaN
        // or infinite).
        let mut near = false;
        if let Some((a, n)) = self.plane {
            for i in 0..N {
                let (o, d) = (r.o.get(i), r.d.get(i));
                let t = n.dot(a - o) / n.dot(d);
                near |= r.active[i] & !(t >= r.tmax[i] * (1.0 + 5e-5));
            }
        }
        let occluders = if self.plane.is_none() || near {
            &self.occluders
        } else {
            &self.off_plane
        };
        if occluders.is_empty() {
            return std::array::from_fn(|i| (hit[i] & active[i]) != 0);
        }
        let sh = Shear::new(r);
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            let mut h = hit.map(|b| if b != 0 { u32::MAX } else { 0 });
            // SAFETY: `avx2` is set only when the CPU has AVX2.
            unsafe { avx2::occluded(occluders, r, &sh, &mut h) };
            return std::array::from_fn(|i| (h[i] != 0) & (active[i] != 0));
        }
        for (v, _, slot) in occluders {
            if (0..N).fold(1, |a, i| a & (hit[i] | (active[i] ^ 1))) != 0 {
                break;
            }
            let mut retest = [0u32; N];
            for i in 0..N {
                let (_, _, _, det, t_scaled, candidate, zero) = tri_lane(&sh, v, i);
                let used = (active[i] != 0) & (r.skip[i] != *slot);
                let t = t_scaled * (1.0 / det);
                hit[i] |= (used & candidate & !zero & (t > 0.0) & (t < r.tmax[i])) as u32;
                retest[i] = (used & zero) as u32 & (hit[i] ^ 1);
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

/// Whether [`LaneScene`]'s queries run their AVX2 kernel: the CPU has AVX2 and the render
/// loop runs its AVX2 (or wider) copy.
fn avx2_in_use() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        crate::render::simd_level() >= crate::render::SimdLevel::V3
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// The triangle tests of the queries in AVX2 intrinsics: the lanes' running results stay in
/// registers across the triangles (the portable loops keep them in arrays, through memory),
/// and a triangle that is no lane's candidate costs no division. The operations are the
/// portable loops' (`tri_lane`), in the same order, so the results are the same bits.
#[cfg(target_arch = "x86_64")]
mod avx2 {
    use std::arch::x86_64::*;

    use super::{LaneScene, Rays, Shear, F, N};
    use glam::Vec3;

    /// The lanes' constants in registers.
    struct Regs {
        m: [[__m256; 2]; 3],
        o: [__m256; 3],
        s: [__m256; 3],
        active: __m256,
        skip: __m256i,
    }

    #[inline]
    #[target_feature(enable = "avx,avx2")]
    unsafe fn regs(r: &Rays, sh: &Shear) -> Regs {
        let active: [u32; N] = r.active.map(|a| if a { u32::MAX } else { 0 });
        let mut m = [[_mm256_setzero_ps(); 2]; 3];
        let mut o = [_mm256_setzero_ps(); 3];
        let mut s = [_mm256_setzero_ps(); 3];
        for a in 0..3 {
            let k = _mm256_loadu_si256(sh.k[a].as_ptr() as *const __m256i);
            for (v, mv) in m[a].iter_mut().enumerate() {
                *mv = _mm256_castsi256_ps(_mm256_cmpeq_epi32(k, _mm256_set1_epi32(v as i32)));
            }
            o[a] = _mm256_loadu_ps(sh.o[a].as_ptr());
            s[a] = _mm256_loadu_ps(sh.s[a].as_ptr());
        }
        Regs {
            m,
            o,
            s,
            active: _mm256_castsi256_ps(_mm256_loadu_si256(active.as_ptr() as *const __m256i)),
            skip: _mm256_loadu_si256(r.skip.as_ptr() as *const __m256i),
        }
    }

    /// `pick(k, x, y, z)` per lane: x where k = 0, y where k = 1, else z.
    #[inline]
    #[target_feature(enable = "avx,avx2")]
    unsafe fn pick(m: &[__m256; 2], x: __m256, y: __m256, z: __m256) -> __m256 {
        _mm256_blendv_ps(_mm256_blendv_ps(z, y, m[1]), x, m[0])
    }

    /// `tri_lane` on all lanes: u, v, w, det, scaled t, candidate and zero masks.
    #[inline]
    #[target_feature(enable = "avx,avx2")]
    unsafe fn test(g: &Regs, v: &[Vec3; 3]) -> [__m256; 7] {
        let apply = |p: Vec3| {
            let (x, y, zc) = (
                _mm256_set1_ps(p.x),
                _mm256_set1_ps(p.y),
                _mm256_set1_ps(p.z),
            );
            let z = _mm256_sub_ps(pick(&g.m[2], x, y, zc), g.o[2]);
            (
                _mm256_sub_ps(
                    _mm256_sub_ps(pick(&g.m[0], x, y, zc), g.o[0]),
                    _mm256_mul_ps(g.s[0], z),
                ),
                _mm256_sub_ps(
                    _mm256_sub_ps(pick(&g.m[1], x, y, zc), g.o[1]),
                    _mm256_mul_ps(g.s[1], z),
                ),
                _mm256_mul_ps(g.s[2], z),
            )
        };
        let (ax, ay, az) = apply(v[0]);
        let (bx, by, bz) = apply(v[1]);
        let (cx, cy, cz) = apply(v[2]);
        let u = _mm256_sub_ps(_mm256_mul_ps(cx, by), _mm256_mul_ps(cy, bx));
        let vv = _mm256_sub_ps(_mm256_mul_ps(ax, cy), _mm256_mul_ps(ay, cx));
        let w = _mm256_sub_ps(_mm256_mul_ps(bx, ay), _mm256_mul_ps(by, ax));
        let z0 = _mm256_setzero_ps();
        macro_rules! cmp3 {
            ($op:ident) => {
                _mm256_or_ps(
                    _mm256_or_ps(_mm256_cmp_ps::<$op>(u, z0), _mm256_cmp_ps::<$op>(vv, z0)),
                    _mm256_cmp_ps::<$op>(w, z0),
                )
            };
        }
        let zero = cmp3!(_CMP_EQ_OQ);
        let neg = cmp3!(_CMP_LT_OQ);
        let pos = cmp3!(_CMP_GT_OQ);
        let det = _mm256_add_ps(_mm256_add_ps(u, vv), w);
        let t_scaled = _mm256_add_ps(
            _mm256_add_ps(_mm256_mul_ps(u, az), _mm256_mul_ps(vv, bz)),
            _mm256_mul_ps(w, cz),
        );
        let same_sign = _mm256_or_ps(
            _mm256_and_ps(
                _mm256_cmp_ps::<_CMP_GT_OQ>(det, z0),
                _mm256_cmp_ps::<_CMP_GT_OQ>(t_scaled, z0),
            ),
            _mm256_and_ps(
                _mm256_cmp_ps::<_CMP_LT_OQ>(det, z0),
                _mm256_cmp_ps::<_CMP_LT_OQ>(t_scaled, z0),
            ),
        );
        let candidate = _mm256_andnot_ps(_mm256_and_ps(neg, pos), same_sign);
        [u, vv, w, det, t_scaled, candidate, zero]
    }

    /// The lanes that test triangle `slot`: active and not skipping it.
    #[inline]
    #[target_feature(enable = "avx,avx2")]
    unsafe fn used(g: &Regs, slot: u32) -> __m256 {
        let skipped =
            _mm256_castsi256_ps(_mm256_cmpeq_epi32(g.skip, _mm256_set1_epi32(slot as i32)));
        _mm256_andnot_ps(skipped, g.active)
    }

    /// The triangles' part of `LaneScene::closest`.
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[inline]
    #[target_feature(enable = "avx,avx2")]
    pub(super) unsafe fn closest(
        ls: &LaneScene,
        r: &Rays,
        sh: &Shear,
        best_t: &mut F,
        best: &mut [u32; N],
        bary: &mut [F; 3],
    ) {
        let g = regs(r, sh);
        let mut bt = _mm256_loadu_ps(best_t.as_ptr());
        let mut bk = _mm256_castsi256_ps(_mm256_loadu_si256(best.as_ptr() as *const __m256i));
        let mut b = [
            _mm256_loadu_ps(bary[0].as_ptr()),
            _mm256_loadu_ps(bary[1].as_ptr()),
            _mm256_loadu_ps(bary[2].as_ptr()),
        ];
        let one = _mm256_set1_ps(1.0);
        let zero_v = _mm256_setzero_ps();
        for (gi, group) in ls.tris.chunks(4).enumerate() {
            let mut retest = [0u32; 4];
            let mut any_retest = 0;
            for (j, (v, _, slot)) in group.iter().enumerate() {
                let [u, vv, w, det, t_scaled, candidate, zero] = test(&g, v);
                let used = used(&g, *slot);
                let live = _mm256_andnot_ps(zero, _mm256_and_ps(used, candidate));
                let rt = _mm256_movemask_ps(_mm256_and_ps(used, zero)) as u32;
                retest[j] = rt;
                any_retest |= rt;
                if _mm256_movemask_ps(live) == 0 {
                    continue;
                }
                // `flat::wide::finish`.
                let inv = _mm256_div_ps(one, det);
                let t = _mm256_mul_ps(t_scaled, inv);
                let take = _mm256_and_ps(
                    live,
                    _mm256_and_ps(
                        _mm256_cmp_ps::<_CMP_GT_OQ>(t, zero_v),
                        _mm256_cmp_ps::<_CMP_LT_OQ>(t, bt),
                    ),
                );
                bt = _mm256_blendv_ps(bt, t, take);
                let k = _mm256_castsi256_ps(_mm256_set1_epi32((gi * 4 + j) as i32));
                bk = _mm256_blendv_ps(bk, k, take);
                b[0] = _mm256_blendv_ps(b[0], _mm256_mul_ps(u, inv), take);
                b[1] = _mm256_blendv_ps(b[1], _mm256_mul_ps(vv, inv), take);
                b[2] = _mm256_blendv_ps(b[2], _mm256_mul_ps(w, inv), take);
            }
            if any_retest != 0 {
                _mm256_storeu_ps(best_t.as_mut_ptr(), bt);
                _mm256_storeu_si256(best.as_mut_ptr() as *mut __m256i, _mm256_castps_si256(bk));
                for a in 0..3 {
                    _mm256_storeu_ps(bary[a].as_mut_ptr(), b[a]);
                }
                // Lane-major masks for the scalar re-test.
                let mut lanes = [0u32; N];
                for (j, m) in retest.iter().enumerate() {
                    for (i, l) in lanes.iter_mut().enumerate() {
                        *l |= ((m >> i) & 1) << j;
                    }
                }
                ls.retest_group(r, sh, group, gi * 4, &lanes, best_t, best, bary);
                bt = _mm256_loadu_ps(best_t.as_ptr());
                bk = _mm256_castsi256_ps(_mm256_loadu_si256(best.as_ptr() as *const __m256i));
                b = [
                    _mm256_loadu_ps(bary[0].as_ptr()),
                    _mm256_loadu_ps(bary[1].as_ptr()),
                    _mm256_loadu_ps(bary[2].as_ptr()),
                ];
            }
        }
        _mm256_storeu_ps(best_t.as_mut_ptr(), bt);
        _mm256_storeu_si256(best.as_mut_ptr() as *mut __m256i, _mm256_castps_si256(bk));
        for a in 0..3 {
            _mm256_storeu_ps(bary[a].as_mut_ptr(), b[a]);
        }
    }

    /// The triangles' part of `LaneScene::occluded`: sets `hit` (all ones per blocked lane)
    /// for the lanes that a triangle blocks; `hit` comes in with the spheres' answer.
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[inline]
    #[target_feature(enable = "avx,avx2")]
    pub(super) unsafe fn occluded(
        occluders: &[([Vec3; 3], Vec3, u32)],
        r: &Rays,
        sh: &Shear,
        hit: &mut [u32; N],
    ) {
        let g = regs(r, sh);
        let mut h = _mm256_castsi256_ps(_mm256_loadu_si256(hit.as_ptr() as *const __m256i));
        let tmax = _mm256_loadu_ps(r.tmax.as_ptr());
        let one = _mm256_set1_ps(1.0);
        let zero_v = _mm256_setzero_ps();
        for (v, _, slot) in occluders {
            // Done when every active lane is blocked.
            if _mm256_movemask_ps(_mm256_andnot_ps(h, g.active)) == 0 {
                break;
            }
            let [_, _, _, det, t_scaled, candidate, zero] = test(&g, v);
            let used = _mm256_andnot_ps(h, used(&g, *slot));
            let live = _mm256_andnot_ps(zero, _mm256_and_ps(used, candidate));
            if _mm256_movemask_ps(live) != 0 {
                let t = _mm256_mul_ps(t_scaled, _mm256_div_ps(one, det));
                let blocked = _mm256_and_ps(
                    live,
                    _mm256_and_ps(
                        _mm256_cmp_ps::<_CMP_GT_OQ>(t, zero_v),
                        _mm256_cmp_ps::<_CMP_LT_OQ>(t, tmax),
                    ),
                );
                h = _mm256_or_ps(h, blocked);
            }
            let mut rt = _mm256_movemask_ps(_mm256_andnot_ps(h, _mm256_and_ps(used, zero))) as u32;
            if rt != 0 {
                let mut lanes = [0u32; N];
                _mm256_storeu_si256(lanes.as_mut_ptr() as *mut __m256i, _mm256_castps_si256(h));
                while rt != 0 {
                    let i = rt.trailing_zeros() as usize;
                    rt &= rt - 1;
                    let ray = r.get(i);
                    let lane_sh = sh.lane(i, ray.d);
                    if super::triangle::intersect_watertight(ray.o, &lane_sh, v, 0.0, r.tmax[i])
                        .is_some()
                    {
                        lanes[i] = u32::MAX;
                    }
                }
                h = _mm256_castsi256_ps(_mm256_loadu_si256(lanes.as_ptr() as *const __m256i));
            }
        }
        _mm256_storeu_si256(hit.as_mut_ptr() as *mut __m256i, _mm256_castps_si256(h));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Mesh, Scene, Sphere};

    /// A closed box of 12 triangles with a quad and two spheres inside and a shared-edge
    /// diagonal on every face: rays through edges and vertices exercise the zero-edge re-test.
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
        // A tilted quad inside, the triangles that shadow rays test (the walls bound the box).
        m.positions.extend([
            Vec3::new(-0.5, 0.6, 0.0),
            Vec3::new(0.5, 0.6, 0.3),
            Vec3::new(0.5, 1.6, 0.0),
            Vec3::new(-0.5, 1.6, -0.3),
        ]);
        m.indices.push([8, 9, 10]);
        m.indices.push([8, 10, 11]);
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
        assert_eq!((ls.tris.len(), ls.occluders.len()), (14, 2));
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
                // The lanes' shadow rays end on the scene's emitters, so they test what
                // `occluded_within` tests.
                assert_eq!(
                    occ[i],
                    accel.occluded_within(&ray),
                    "occluded, lane {i} {ray:?}"
                );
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
