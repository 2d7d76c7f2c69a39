//! The path tracer run on eight paths at once, for the small scenes that the eight-ray
//! queries serve (`accel::lanes`): flat-shaded triangles and spheres, untextured materials,
//! emissive triangles as the only lights, the error-bound ray offset.
//!
//! Each lane runs [`super::path::sample`]'s operations in the same order on its own sample,
//! with its own sampler, so its radiance and first-hit layers are that function's bit for bit
//! (`tests/lanes.rs` compares whole images): the lanes change how many instructions a bounce
//! takes, not what it computes. A lane whose path ends takes the tile's next sample, so the
//! lanes stay full while paths end at different depths; the film's fixed-point sums do not
//! depend on the order in which samples finish.

// Lane loops index several arrays by the lane number on purpose: that is the form the
// compiler vectorises.
#![allow(clippy::needless_range_loop)]

use glam::{Vec2, Vec3};

use super::bsdf::keep_side;
use super::lights::EmissiveTriangle;
use super::mis;
use super::specular::{fresnel_dielectric, reflect};
use super::Context;
use crate::accel::lanes::{in_plane, Hits, LaneScene, Rays, F, N, V};
use crate::accel::{offset_origin, RayOffset};
use crate::film::PixelSums;
use crate::render::{IntegratorKind, RayGen, Setup};
use crate::sampling::{cosine_local, to_world, uniform_triangle, Sampler, SamplerLanes};
use crate::scene::Bsdf;

const DIFFUSE: u8 = 0;
const MIRROR: u8 = 1;
const DIELECTRIC: u8 = 2;

/// What shading reads of a primitive's material, gathered once per scene.
#[derive(Clone, Copy, Debug)]
struct Shade {
    kind: u8,
    /// Albedo, mirror colour or glass tint (also the albedo layer's value).
    color: Vec3,
    ior: f32,
    emission: Vec3,
    emissive: bool,
    double_sided: bool,
    /// Selection probability and area, for an emissive triangle in the light table.
    sel: f32,
    area: f32,
}

/// The eight-path integrator's view of a scene, when it serves it.
pub struct Lanes {
    scene: LaneScene,
    shade: Vec<Shade>,
    lights: Vec<EmissiveTriangle>,
    cdf: Vec<f32>,
    pmf: Vec<f32>,
    background: Vec3,
    max_depth: u32,
    rr_depth: u32,
}

impl Lanes {
    /// The integrator for `ctx`, if it serves `ctx`'s scene and settings (else the one-path
    /// loop runs).
    pub fn new(ctx: &Context) -> Option<Self> {
        if ctx.kind != IntegratorKind::Path || ctx.offset != RayOffset::ErrorBounds {
            return None;
        }
        let mut scene = ctx.accel.lane_scene()?;
        let (lights, cdf, pmf) = ctx.lights.triangles_only()?;
        // Every shadow ray ends on an emitter: when the emitters share a plane, the triangles
        // in it cannot block one (`LaneScene::skip_occluders_in_plane`). At 512², 64 spp, the
        // emissive room took 0.94× the time (`docs/performance.md`, session 15).
        if let Some(l0) = lights.first() {
            let coplanar = lights.iter().all(|t| {
                [t.a, t.a + t.e1, t.a + t.e2]
                    .iter()
                    .all(|&p| in_plane(p, l0.a, l0.n))
            });
            if coplanar {
                scene.skip_occluders_in_plane(l0.a, l0.n);
            }
        }
        let mut shade = Vec::with_capacity(scene.prims.len());
        for lp in &scene.prims {
            let m = &ctx.scene.materials[lp.material as usize];
            if m.textures.base_color.is_some() || m.textures.emission.is_some() {
                return None;
            }
            let (kind, color, ior) = match m.bsdf {
                Bsdf::Diffuse { albedo } => (DIFFUSE, albedo, 1.0),
                Bsdf::Mirror { color } => (MIRROR, color, 1.0),
                Bsdf::Dielectric { ior, tint } => (DIELECTRIC, tint, ior),
            };
            let sel = ctx.lights.pmf_of(lp.prim);
            let area = ctx.lights.triangle_area(lp.prim);
            if m.is_emissive() && sel > 0.0 && area.is_none() {
                // An emitter that is not a triangle (a sphere): `path::sample` handles it.
                return None;
            }
            shade.push(Shade {
                kind,
                color,
                ior,
                emission: m.emission,
                emissive: m.is_emissive(),
                double_sided: m.double_sided,
                sel,
                area: area.unwrap_or(0.0),
            });
        }
        Some(Lanes {
            scene,
            shade,
            lights,
            cdf: cdf.to_vec(),
            pmf: pmf.to_vec(),
            background: ctx.scene.background,
            max_depth: ctx.max_depth,
            rr_depth: ctx.rr_depth,
        })
    }
}

/// The state of eight paths.
struct Paths {
    ray: Rays,
    /// This bounce's shadow rays (every field is set for every lane before the query).
    shadow: Rays,
    throughput: V,
    l: V,
    eta: F,
    prev_p: V,
    prev_pdf: F,
    prev_delta: [bool; N],
    depth: [u32; N],
    sampler: SamplerLanes<N>,
    /// The first-hit layers.
    alpha: F,
    albedo: V,
    normal: V,
    hit_depth: F,
    /// Which of the tile's pixels the lane's sample belongs to.
    pixel: [u32; N],
}

#[inline(always)]
fn max_element(v: Vec3) -> f32 {
    let max = |a: f32, b: f32| if a > b { a } else { b };
    max(max(v.x, v.y), v.z)
}

/// `Frame::cos_above` for the flat-shaded frame (`ns` = `ng`, both on the incident side).
#[inline(always)]
fn cos_above(w: Vec3, ns: Vec3, ng: Vec3) -> f32 {
    if w.dot(ng) <= 0.0 {
        0.0
    } else {
        w.dot(ns).max(0.0)
    }
}

/// `bsdf::sample` for the three models on one lane, branch-free (every model's direction is
/// computed and the lane's selected, so that the lane loop is vectorised): direction, weight,
/// pdf, delta, eta and whether there is a sample (`None` otherwise).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn sample_bsdf(
    kind: u32,
    color: Vec3,
    ior: f32,
    d: Vec3,
    ns: Vec3,
    ng: Vec3,
    front: bool,
    u1: f32,
    cosine: Vec3,
) -> (Vec3, Vec3, f32, bool, f32, bool) {
    // Diffuse.
    let wd = to_world(ns, cosine);
    let cd = cos_above(wd, ns, ng);
    // Mirror (−wo = d exactly).
    let r = keep_side(reflect(d, ns), ng, true);
    // Dielectric (`bsdf::dielectric_branches`).
    let (n1, n2) = if front { (1.0, ior) } else { (ior, 1.0) };
    let eta = n1 / n2;
    let wo = -d;
    let cos_i = wo.dot(ns).max(0.0);
    let fr = fresnel_dielectric(cos_i, eta);
    // `specular::refract`.
    let c = d.dot(ns);
    let k = 1.0 - eta * eta * (1.0 - c * c);
    let t = keep_side((d * eta - ns * (eta * c + k.sqrt())).normalize(), ng, false);
    let index_one = eta == 1.0;
    let scale = if index_one { 1.0 } else { eta * eta };
    let fr = if index_one { 0.0 } else { fr };
    let transmits = index_one || (fr < 1.0 && !(k < 0.0));
    let t = if index_one { d } else { t };
    let refracted = transmits && u1 >= fr;
    let diffuse = kind == DIFFUSE as u32;
    let mirror = kind == MIRROR as u32;
    let specular_wi = if !mirror && refracted { t } else { r };
    let wi = if diffuse { wd } else { specular_wi };
    let glass_weight = if refracted { color * scale } else { Vec3::ONE };
    let weight = if diffuse || mirror {
        color
    } else {
        glass_weight
    };
    let pdf = if diffuse {
        cd * std::f32::consts::FRAC_1_PI
    } else {
        1.0
    };
    let eta_out = if !diffuse && !mirror && refracted {
        1.0 / scale.sqrt()
    } else {
        1.0
    };
    let valid = !diffuse || !(cd <= 0.0);
    (wi, weight, pdf, !diffuse, eta_out, valid)
}

/// `sampling::cosine_local` on every lane, in a loop the compiler vectorises.
#[inline(always)]
fn cosine_lanes(ux: &F, uy: &F) -> V {
    let mut out = V::default();
    for i in 0..N {
        let w = cosine_local(Vec2::new(ux[i], uy[i]));
        (out.x[i], out.y[i], out.z[i]) = (w.x, w.y, w.z);
    }
    out
}

/// `Hit::spawn`'s origin: `offset_origin` with the error-bound mode.
#[inline(always)]
fn offset(p: Vec3, err: Vec3, ng: Vec3, w: Vec3) -> Vec3 {
    offset_origin(p, err, ng, w, RayOffset::ErrorBounds)
}

impl Lanes {
    /// Adds samples `a..b` of every pixel of `tile` (`acc` in row-major order) to `acc`, as
    /// `render::accumulate` does pixel by pixel; returns how many were dropped as
    /// non-finite. Always inlined into each copy of the render loop.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn accumulate_tile(
        &self,
        setup: &Setup,
        raygen: &RayGen,
        tile: [u32; 4],
        a: u32,
        b: u32,
        layers: bool,
        acc: &mut [PixelSums],
    ) -> u64 {
        let tw = tile[2] - tile[0];
        let total = (tile[2] - tile[0]) * (tile[3] - tile[1]) * (b - a);
        let mut next = 0u32;
        let mut dropped = 0;
        let mut ps = Paths {
            ray: Rays::default(),
            shadow: Rays::default(),
            throughput: V::default(),
            l: V::default(),
            eta: [1.0; N],
            prev_p: V::default(),
            prev_pdf: [1.0; N],
            prev_delta: [true; N],
            depth: [0; N],
            sampler: SamplerLanes::new(self.scene.avx2()),
            alpha: [0.0; N],
            albedo: V::default(),
            normal: V::default(),
            hit_depth: [f32::INFINITY; N],
            pixel: [0; N],
        };
        loop {
            // ---- refill: a lane without a path takes the tile's next sample ----
            for i in 0..N {
                if ps.ray.active[i] || next >= total {
                    continue;
                }
                let (k, s) = (next / (b - a), a + next % (b - a));
                next += 1;
                let (x, y) = (tile[0] + k % tw, tile[1] + k / tw);
                let pixel = y as u64 * setup.width as u64 + x as u64;
                let mut sampler = Sampler::with_pattern(pixel, s as u64, setup.seed, setup.sampler);
                let pos = Vec2::new(x as f32, y as f32) + sampler.next_2d();
                let ray = raygen.ray(pos);
                ps.sampler.set(i, &sampler);
                ps.pixel[i] = k;
                ps.ray.o.set(i, ray.o);
                ps.ray.d.set(i, ray.d);
                ps.ray.tmax[i] = ray.tmax;
                ps.ray.skip[i] = ray.skip;
                ps.ray.active[i] = true;
                ps.throughput.set(i, Vec3::ONE);
                ps.l.set(i, Vec3::ZERO);
                ps.eta[i] = 1.0;
                ps.prev_p.set(i, ray.o);
                ps.prev_pdf[i] = 1.0;
                ps.prev_delta[i] = true;
                ps.depth[i] = 0;
                ps.alpha[i] = 0.0;
                ps.albedo.set(i, Vec3::ZERO);
                ps.normal.set(i, Vec3::ZERO);
                ps.hit_depth[i] = f32::INFINITY;
            }
            if !ps.ray.active.iter().any(|&a| a) {
                break;
            }
            let ended = self.bounce(&mut ps);
            // ---- paths that ended: their sample goes to the film ----
            for i in 0..N {
                if !ended[i] {
                    continue;
                }
                ps.ray.active[i] = false;
                let acc = &mut acc[ps.pixel[i] as usize];
                let l = ps.l.get(i);
                if l.is_finite() {
                    acc.add_radiance(l.to_array());
                } else {
                    dropped += 1;
                }
                acc.add_alpha(ps.alpha[i]);
                if layers && ps.alpha[i] > 0.0 {
                    acc.add_hit(
                        ps.albedo.get(i).to_array(),
                        ps.normal.get(i).to_array(),
                        ps.hit_depth[i],
                    );
                }
            }
        }
        dropped
    }

    /// One bounce of every active path (`path::sample`'s loop body); returns the lanes whose
    /// path ended. The stages are loops over the lanes on arrays, with selects rather than
    /// branches, so that the compiler vectorises them; what depends on a lane's primitive or
    /// emitter is gathered first by a scalar loop.
    #[inline(always)]
    fn bounce(&self, ps: &mut Paths) -> [bool; N] {
        let active = ps.ray.active;
        // ---- this bounce's random numbers, in `path::sample`'s order ----
        let mut u_light = [0.0; N];
        let mut u2 = [Vec2::ZERO; N];
        let mut u1 = [0.0; N];
        let [ul, u2x, u2y, uu1, ucx, ucy] = ps.sampler.draw_1_2_1_2(&active);
        for i in 0..N {
            u_light[i] = ul[i];
            u2[i] = Vec2::new(u2x[i], u2y[i]);
            u1[i] = uu1[i];
        }
        let cosine = cosine_lanes(&ucx, &ucy);

        // ---- intersect, and gather the hit primitives' materials ----
        let h = self.scene.closest(&ps.ray);
        let mut kind = [0u32; N];
        let mut color = V::default();
        let mut ior = [1.0f32; N];
        let mut emission = V::default();
        let mut emissive = [false; N];
        let mut two_sided = [false; N];
        let mut sel = [0.0f32; N];
        let mut area = [0.0f32; N];
        for i in 0..N {
            let k = if h.prim[i] == Hits::NONE {
                0
            } else {
                h.prim[i]
            };
            let s = &self.shade[k as usize];
            kind[i] = s.kind as u32;
            color.set(i, s.color);
            ior[i] = s.ior;
            emission.set(i, s.emission);
            emissive[i] = s.emissive;
            two_sided[i] = s.double_sided;
            sel[i] = s.sel;
            area[i] = s.area;
        }

        // ---- escaped rays see the environment; emission found by BSDF sampling, MIS-weighted
        // against light sampling; first-hit layers; the end of the path ----
        let mut ended = [false; N];
        let mut go = [false; N];
        // Fresh arrays (see `LaneScene::closest`).
        let (mut l_out, mut alpha, mut albedo, mut normal, mut hit_depth) =
            (V::default(), [0.0; N], V::default(), V::default(), [0.0; N]);
        for i in 0..N {
            let hit = h.prim[i] != Hits::NONE;
            let tp = ps.throughput.get(i);
            let l = ps.l.get(i);
            let l = if active[i] && !hit {
                l + tp * self.background
            } else {
                l
            };
            let (p, ng, front) = (h.p.get(i), h.ng.get(i), h.front[i]);
            let depth = ps.depth[i];
            let first = hit && depth == 0;
            alpha[i] = if first { 1.0 } else { ps.alpha[i] };
            albedo.set(
                i,
                if first {
                    color.get(i)
                } else {
                    ps.albedo.get(i)
                },
            );
            normal.set(i, if first { ng } else { ps.normal.get(i) });
            hit_depth[i] = if first { h.t[i] } else { ps.hit_depth[i] };
            // `LightSet::pdf_hit` for a triangle.
            let dv = p - ps.prev_p.get(i);
            let cos_l = dv.normalize().dot(ng).abs();
            let pdf = if sel[i] == 0.0 || cos_l <= 0.0 || area[i] <= 0.0 {
                0.0
            } else {
                sel[i] * dv.length_squared() / (cos_l * area[i])
            };
            let w = if depth == 0 || ps.prev_delta[i] {
                1.0
            } else {
                mis(ps.prev_pdf[i], pdf)
            };
            let lit = hit && (front || two_sided[i]) && emissive[i];
            l_out.set(i, if lit { l + tp * emission.get(i) * w } else { l });
            let scatters = front || two_sided[i] || kind[i] == DIELECTRIC as u32;
            let end = (active[i] && !hit) || (hit && (depth + 1 >= self.max_depth || !scatters));
            ended[i] = end;
            go[i] = hit && !end;
        }
        (ps.alpha, ps.albedo, ps.normal, ps.hit_depth) = (alpha, albedo, normal, hit_depth);

        // ---- BSDF sampling ----
        let mut wi = V::default();
        let mut weight = V::default();
        let mut bpdf = [0.0f32; N];
        let mut delta = [false; N];
        let mut beta = [1.0f32; N];
        let mut valid = [false; N];
        for i in 0..N {
            let ng = if h.front[i] {
                h.ng.get(i)
            } else {
                h.ng.get(i) * -1.0
            };
            let b = sample_bsdf(
                kind[i],
                color.get(i),
                ior[i],
                ps.ray.d.get(i),
                ng,
                ng,
                h.front[i],
                u1[i],
                cosine.get(i),
            );
            wi.set(i, b.0);
            weight.set(i, b.1);
            bpdf[i] = b.2;
            delta[i] = b.3;
            beta[i] = b.4;
            valid[i] = b.5;
        }

        // ---- next-event estimation ----
        if !self.lights.is_empty() {
            // The emitter each lane picks, and its data.
            let mut la = V::default();
            let mut le1 = V::default();
            let mut le2 = V::default();
            let mut ln = V::default();
            let mut larea = [0.0f32; N];
            let mut lle = V::default();
            let mut ltwo = [false; N];
            let mut lsel = [0.0f32; N];
            for i in 0..N {
                let u = u_light[i];
                let e = self
                    .cdf
                    .iter()
                    .map(|&c| (c <= u) as usize)
                    .sum::<usize>()
                    .min(self.lights.len() - 1);
                let t = &self.lights[e];
                la.set(i, t.a);
                le1.set(i, t.e1);
                le2.set(i, t.e2);
                ln.set(i, t.n);
                larea[i] = t.area;
                lle.set(i, t.le);
                ltwo[i] = t.two_sided;
                lsel[i] = self.pmf[e];
            }
            let shadow = &mut ps.shadow;
            let mut contrib = V::default();
            for i in 0..N {
                let (b1, b2) = uniform_triangle(u2[i]);
                let q = la.get(i) + le1.get(i) * b1 + le2.get(i) * b2;
                let p = h.p.get(i);
                let dd = q - p;
                let dist2 = dd.length_squared();
                let wl = dd / dist2.sqrt();
                let cos_l = if ltwo[i] {
                    wl.dot(ln.get(i)).abs()
                } else {
                    -wl.dot(ln.get(i))
                };
                let pdf = lsel[i] * dist2 / (cos_l * larea[i]);
                let lweight = lle.get(i) / pdf;
                let ng = h.ng.get(i);
                let ngf = if h.front[i] { ng } else { ng * -1.0 };
                let c = cos_above(wl, ngf, ngf);
                let fc = color.get(i) * (c * std::f32::consts::FRAC_1_PI);
                let pdf_b = c * std::f32::consts::FRAC_1_PI;
                // `Hit::spawn_towards` from an unlifted point.
                let o = offset(p, h.p_err.get(i), ng, q - p);
                let dist = (q - o).dot(wl);
                let sampled = go[i]
                    && kind[i] == DIFFUSE as u32
                    && !(dist2 <= 0.0 || larea[i] <= 0.0)
                    && !(cos_l <= 0.0)
                    && max_element(fc) > 0.0
                    && dist > 0.0
                    && dist.is_finite();
                shadow.o.set(i, o);
                shadow.d.set(i, wl);
                shadow.tmax[i] = dist * (1.0 - 1e-4);
                shadow.skip[i] = h.skip[i];
                shadow.active[i] = sampled;
                let w = if pdf == 0.0 { 1.0 } else { mis(pdf, pdf_b) };
                contrib.set(i, ps.throughput.get(i) * fc * lweight * w);
            }
            if shadow.active.iter().any(|&a| a) {
                let occ = self.scene.occluded(shadow);
                let mut l_new = V::default();
                for i in 0..N {
                    let add = shadow.active[i] && !occ[i];
                    let l = l_out.get(i);
                    l_new.set(i, if add { l + contrib.get(i) } else { l });
                }
                l_out = l_new;
            }
        }
        ps.l = l_out;

        // ---- the next ray, Russian roulette ----
        // A loop of `&`, not `array::from_fn` of `&&`: that was a call with a branch per lane.
        let mut draw = [false; N];
        for i in 0..N {
            draw[i] = go[i] & valid[i] & (ps.depth[i] + 1 >= self.rr_depth);
        }
        let u_rr = ps.sampler.next_f32_where(&draw);
        for i in 0..N {
            let cont = go[i] && valid[i];
            let tp = ps.throughput.get(i) * weight.get(i);
            let eta = ps.eta[i] * beta[i];
            let p = h.p.get(i);
            let o = offset(p, h.p_err.get(i), h.ng.get(i), wi.get(i));
            let depth = ps.depth[i];
            let rr = depth + 1 >= self.rr_depth;
            let q = (max_element(tp) * eta * eta).min(0.95);
            let survives = !rr || u_rr[i] < q;
            let tp_rr = if rr { tp / q } else { tp };
            let tp_out = if survives { tp_rr } else { tp };
            let alive = cont && survives && !(max_element(tp_out) <= 0.0);
            if cont {
                ps.throughput.set(i, tp_out);
                ps.eta[i] = eta;
                ps.prev_p.set(i, p);
                ps.prev_pdf[i] = bpdf[i];
                ps.prev_delta[i] = delta[i];
                ps.ray.o.set(i, o);
                ps.ray.d.set(i, wi.get(i));
                ps.ray.skip[i] = h.skip[i];
            }
            ps.depth[i] = if alive { depth + 1 } else { depth };
            ended[i] |= go[i] && !alive;
        }
        ended
    }
}
