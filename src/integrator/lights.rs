//! Every emitter of the scene in one table, for next-event estimation: punctual lights,
//! emissive triangles and emissive spheres, chosen in proportion to their power.

use glam::{Vec2, Vec3};

use crate::accel::{Hit, PrimRef};
use crate::sampling::{uniform_cone, uniform_sphere, uniform_triangle};
use crate::scene::{Light, Scene};

/// One emitter.
#[derive(Clone, Copy, Debug)]
pub enum Emitter {
    /// Index into `scene.lights`.
    Punctual(u32),
    /// An emissive triangle, with what sampling it needs copied out of the scene (measured:
    /// the chain of lookups through mesh, index and position arrays cost more than the
    /// sampling itself).
    Triangle(EmissiveTriangle),
    /// An emissive sphere (index into `scene.spheres`).
    Sphere(u32),
}

/// The geometry and radiance of one emissive triangle.
#[derive(Clone, Copy, Debug)]
pub struct EmissiveTriangle {
    /// First vertex and the two edges from it.
    pub a: Vec3,
    pub e1: Vec3,
    pub e2: Vec3,
    /// Unit normal by winding (the emitting side).
    pub n: Vec3,
    pub area: f32,
    /// Emitted radiance (without the texture, if any).
    pub le: Vec3,
    /// Whether the back side emits too (a double-sided material).
    pub two_sided: bool,
    /// Mesh and triangle index, for the emission texture's lookup; `None` when untextured.
    pub textured: Option<(u32, u32)>,
}

/// A light sample seen from a shading point.
#[derive(Clone, Copy, Debug)]
pub struct LightSample {
    /// Unit direction from the shading point towards the light.
    pub wi: Vec3,
    /// Point on the light (for a shadow ray), or `None` for a directional light.
    pub target: Option<Vec3>,
    /// Incident radiance (area lights) or irradiance-at-normal-incidence (punctual lights),
    /// already divided by the pdf (including the selection probability).
    pub weight: Vec3,
    /// Solid-angle pdf including selection; 0 for delta lights (no MIS).
    pub pdf: f32,
}

/// The emitter table with its selection distribution.
pub struct LightSet {
    emitters: Vec<Emitter>,
    cdf: Vec<f32>,
    pmf: Vec<f32>,
    /// For each mesh, the emitter index of its first triangle (its triangles follow in order).
    mesh_first: Vec<Option<u32>>,
    sphere_index: Vec<Option<u32>>,
    /// Radius of the scene's bounding sphere (directional light power).
    scene_radius: f32,
}

fn luminance(c: Vec3) -> f32 {
    (c.x + c.y + c.z) / 3.0
}

impl LightSet {
    /// Collects the emitters of `scene`. With `include_punctual = false` only area lights.
    pub fn new(scene: &Scene, include_punctual: bool) -> Self {
        let scene_radius = scene
            .bounds()
            .map_or(1.0, |(lo, hi)| (hi - lo).length() * 0.5);
        let mut emitters = Vec::new();
        let mut power = Vec::new();
        if include_punctual {
            for (i, l) in scene.lights.iter().enumerate() {
                let p = match *l {
                    Light::Point { intensity, .. } => {
                        4.0 * std::f32::consts::PI * luminance(intensity)
                    }
                    Light::Spot {
                        intensity,
                        inner,
                        outer,
                        ..
                    } => {
                        2.0 * std::f32::consts::PI
                            * (1.0 - (0.5 * (inner + outer)).cos())
                            * luminance(intensity)
                    }
                    Light::Directional { irradiance, .. } => {
                        std::f32::consts::PI * scene_radius * scene_radius * luminance(irradiance)
                    }
                };
                emitters.push(Emitter::Punctual(i as u32));
                power.push(p);
            }
        }
        let mut mesh_first = vec![None; scene.meshes.len()];
        for (mi, m) in scene.meshes.iter().enumerate() {
            let mat = &scene.materials[m.material as usize];
            if !mat.is_emissive() {
                continue;
            }
            mesh_first[mi] = Some(emitters.len() as u32);
            let sides = if mat.double_sided { 2.0 } else { 1.0 };
            let le = sides * luminance(scene.mean_emission(mat));
            let textured = mat.textures.emission.is_some();
            for (ti, t) in m.indices.iter().enumerate() {
                let [a, b, c] = t.map(|i| m.positions[i as usize]);
                let (e1, e2) = (b - a, c - a);
                let area = 0.5 * e1.cross(e2).length();
                emitters.push(Emitter::Triangle(EmissiveTriangle {
                    a,
                    e1,
                    e2,
                    n: e1.cross(e2).normalize_or_zero(),
                    area,
                    le: mat.emission,
                    two_sided: mat.double_sided,
                    textured: textured.then_some((mi as u32, ti as u32)),
                }));
                power.push(std::f32::consts::PI * area * le);
            }
        }
        let mut sphere_index = vec![None; scene.spheres.len()];
        for (si, s) in scene.spheres.iter().enumerate() {
            let mat = &scene.materials[s.material as usize];
            if !mat.is_emissive() {
                continue;
            }
            sphere_index[si] = Some(emitters.len() as u32);
            emitters.push(Emitter::Sphere(si as u32));
            power.push(
                std::f32::consts::PI
                    * 4.0
                    * std::f32::consts::PI
                    * s.radius
                    * s.radius
                    * luminance(scene.mean_emission(mat)),
            );
        }
        let total: f32 = power.iter().sum();
        let (pmf, cdf) = if total > 0.0 && total.is_finite() {
            let pmf: Vec<f32> = power.iter().map(|p| p / total).collect();
            let mut acc = 0.0;
            let cdf = pmf
                .iter()
                .map(|p| {
                    acc += p;
                    acc
                })
                .collect();
            (pmf, cdf)
        } else {
            let n = power.len().max(1) as f32;
            let pmf = vec![1.0 / n; power.len()];
            let cdf = (1..=power.len()).map(|i| i as f32 / n).collect();
            (pmf, cdf)
        };
        LightSet {
            emitters,
            cdf,
            pmf,
            mesh_first,
            sphere_index,
            scene_radius,
        }
    }

    /// The emitters as the eight-path integrator samples them (`integrator::lanes`): every
    /// emitter an untextured triangle, with the selection cdf and pmf; `None` otherwise.
    pub fn triangles_only(&self) -> Option<(Vec<EmissiveTriangle>, &[f32], &[f32])> {
        let tris = self
            .emitters
            .iter()
            .map(|e| match e {
                Emitter::Triangle(t) if t.textured.is_none() => Some(*t),
                _ => None,
            })
            .collect::<Option<Vec<_>>>()?;
        Some((tris, &self.cdf, &self.pmf))
    }

    /// The area of the emissive triangle `prim` is, if it is one.
    pub fn triangle_area(&self, prim: PrimRef) -> Option<f32> {
        if prim.mesh == PrimRef::SPHERE {
            return None;
        }
        let i = self.mesh_first.get(prim.mesh as usize).copied().flatten()? + prim.index;
        match self.emitters.get(i as usize) {
            Some(Emitter::Triangle(t)) => Some(t.area),
            _ => None,
        }
    }

    /// Whether there is nothing to sample.
    pub fn is_empty(&self) -> bool {
        self.emitters.is_empty()
    }

    /// Selection probability of the emitter that primitive `prim` is, 0 if it is none.
    #[inline]
    pub fn pmf_of(&self, prim: PrimRef) -> f32 {
        let idx = if prim.mesh == PrimRef::SPHERE {
            self.sphere_index[prim.index as usize]
        } else {
            self.mesh_first[prim.mesh as usize].map(|f| f + prim.index)
        };
        idx.map_or(0.0, |i| self.pmf[i as usize])
    }

    /// Solid-angle pdf (including selection) that light sampling from `from` produces the
    /// point `hit` on an area light, for MIS of BSDF-sampled hits.
    #[inline(always)]
    pub fn pdf_hit(&self, scene: &Scene, from: Vec3, hit: &Hit) -> f32 {
        let sel = self.pmf_of(hit.prim);
        if sel == 0.0 {
            return 0.0;
        }
        if hit.prim.mesh == PrimRef::SPHERE {
            let s = &scene.spheres[hit.prim.index as usize];
            return sel * sphere_pdf(from, s.center, s.radius, hit.p, hit.ng);
        }
        let idx = self.mesh_first[hit.prim.mesh as usize].map(|f| f + hit.prim.index);
        let Some(Emitter::Triangle(EmissiveTriangle { area, .. })) =
            idx.map(|i| self.emitters[i as usize])
        else {
            return 0.0;
        };
        let d = hit.p - from;
        let cos_l = d.normalize().dot(hit.ng).abs();
        if cos_l <= 0.0 || area <= 0.0 {
            return 0.0;
        }
        sel * d.length_squared() / (cos_l * area)
    }

    /// Picks an emitter with probability ∝ power: returns its index and probability, and
    /// the sample `u` rescaled to [0,1) for reuse.
    #[inline]
    pub fn pick(&self, u: f32) -> Option<(usize, f32)> {
        if self.emitters.is_empty() {
            return None;
        }
        // The cdf is sorted, so the entries ≤ u are a prefix. A few emitters are counted
        // without branches: which one a sample picks is random, and a binary search's
        // branches would be mispredicted on every other shading point.
        let i = if self.cdf.len() <= 16 {
            self.cdf.iter().map(|&c| (c <= u) as usize).sum()
        } else {
            self.cdf.partition_point(|&c| c <= u)
        }
        .min(self.emitters.len() - 1);
        Some((i, self.pmf[i]))
    }

    /// Samples emitter `i` (chosen with probability `sel`) from the point `p`.
    #[inline(always)]
    pub fn sample_one(
        &self,
        scene: &Scene,
        i: usize,
        sel: f32,
        p: Vec3,
        u: Vec2,
    ) -> Option<LightSample> {
        match self.emitters[i] {
            Emitter::Punctual(li) => {
                let (s, _) = sample_punctual(&scene.lights[li as usize], p, self.scene_radius)?;
                Some(LightSample {
                    weight: s.weight / sel,
                    ..s
                })
            }
            Emitter::Triangle(ref t) => {
                let (b1, b2) = uniform_triangle(u);
                let q = t.a + t.e1 * b1 + t.e2 * b2;
                let d = q - p;
                let dist2 = d.length_squared();
                if dist2 <= 0.0 || t.area <= 0.0 {
                    return None;
                }
                let wi = d / dist2.sqrt();
                // The front side only (Mitsuba's area emitter), both for double-sided materials.
                let cos_l = if t.two_sided {
                    wi.dot(t.n).abs()
                } else {
                    -wi.dot(t.n)
                };
                if cos_l <= 0.0 {
                    return None;
                }
                let pdf = sel * dist2 / (cos_l * t.area);
                let le = match t.textured {
                    Some((mesh, tri)) => {
                        let m = &scene.materials[scene.meshes[mesh as usize].material as usize];
                        scene.emission_at(m, scene.mesh_uv(mesh, tri, b1, b2))
                    }
                    None => t.le,
                };
                Some(LightSample {
                    wi,
                    target: Some(q),
                    weight: le / pdf,
                    pdf,
                })
            }
            Emitter::Sphere(si) => {
                let s = &scene.spheres[si as usize];
                // Spheres have no texture coordinates: their hits report uv = 0 too.
                let le = scene.emission_at(&scene.materials[s.material as usize], Vec2::ZERO);
                let (q, n) = sample_sphere(p, s.center, s.radius, u);
                let d = q - p;
                let dist2 = d.length_squared();
                if dist2 <= 0.0 {
                    return None;
                }
                let wi = d / dist2.sqrt();
                if -wi.dot(n) <= 0.0 {
                    return None;
                }
                let pdf = sel * sphere_pdf(p, s.center, s.radius, q, n);
                if !(pdf > 0.0) {
                    return None;
                }
                Some(LightSample {
                    wi,
                    target: Some(q),
                    weight: le / pdf,
                    pdf,
                })
            }
        }
    }

    /// Samples one emitter chosen by power.
    #[inline(always)]
    pub fn sample(&self, scene: &Scene, p: Vec3, u_pick: f32, u: Vec2) -> Option<LightSample> {
        let (i, sel) = self.pick(u_pick)?;
        self.sample_one(scene, i, sel, p, u)
    }
}

/// Samples a punctual light from `p`: the sample and the distance to the light.
/// `weight` is the irradiance at normal incidence (I/d² for point and spot, E for directional).
/// Always inlined: it runs at every shading point of a scene with punctual lights, and as a
/// call it made the render loop spill its vector registers.
#[inline(always)]
pub fn sample_punctual(light: &Light, p: Vec3, _scene_radius: f32) -> Option<(LightSample, f32)> {
    match *light {
        Light::Point {
            position,
            intensity,
        } => {
            let d = position - p;
            let dist2 = d.length_squared();
            if !(dist2 > 0.0) {
                return None;
            }
            let dist = dist2.sqrt();
            Some((
                LightSample {
                    wi: d / dist,
                    target: Some(position),
                    weight: intensity / dist2,
                    pdf: 0.0,
                },
                dist,
            ))
        }
        Light::Spot {
            position,
            direction,
            intensity,
            inner,
            outer,
        } => {
            let d = position - p;
            let dist2 = d.length_squared();
            if !(dist2 > 0.0) {
                return None;
            }
            let dist = dist2.sqrt();
            let wi = d / dist;
            let f = spot_falloff(-wi.dot(direction), inner, outer);
            if f <= 0.0 {
                return None;
            }
            Some((
                LightSample {
                    wi,
                    target: Some(position),
                    weight: intensity * (f / dist2),
                    pdf: 0.0,
                },
                dist,
            ))
        }
        Light::Directional {
            direction,
            irradiance,
        } => Some((
            LightSample {
                wi: -direction,
                target: None,
                weight: irradiance,
                pdf: 0.0,
            },
            f32::INFINITY,
        )),
    }
}

/// Mitsuba's spot profile: 1 inside `inner`, linear in angle to 0 at `outer`.
#[inline]
pub fn spot_falloff(cos_theta: f32, inner: f32, outer: f32) -> f32 {
    let cos_outer = outer.cos();
    if cos_theta <= cos_outer {
        return 0.0;
    }
    if cos_theta >= inner.cos() || outer <= inner {
        return 1.0;
    }
    ((outer - cos_theta.clamp(-1.0, 1.0).acos()) / (outer - inner)).clamp(0.0, 1.0)
}

/// A point on the sphere visible from `p` (uniform in the cone it subtends; uniform on the
/// surface when `p` is inside) and its outward normal.
fn sample_sphere(p: Vec3, c: Vec3, r: f32, u: Vec2) -> (Vec3, Vec3) {
    let dc2 = (c - p).length_squared();
    if dc2 <= r * r * 1.0001 {
        let n = uniform_sphere(u);
        return (c + n * r, n);
    }
    let dc = dc2.sqrt();
    let axis = (c - p) / dc;
    let sin_max = r / dc;
    let cos_max = (1.0 - sin_max * sin_max).max(0.0).sqrt();
    let w = uniform_cone(axis, cos_max, u);
    // Nearest intersection of the sampled direction with the sphere.
    let t = crate::accel::sphere::intersect(p, w, c, r, 0.0, f32::INFINITY).unwrap_or(dc - r);
    let q = p + w * t;
    let n = (q - c).normalize_or(-axis);
    (c + n * r, n)
}

/// The solid-angle pdf of [`sample_sphere`] for the point `q` (normal `n`) seen from `p`.
fn sphere_pdf(p: Vec3, c: Vec3, r: f32, q: Vec3, n: Vec3) -> f32 {
    let dc2 = (c - p).length_squared();
    if dc2 <= r * r * 1.0001 {
        let d = q - p;
        let cos_l = d.normalize_or_zero().dot(n).abs();
        if cos_l <= 0.0 {
            return 0.0;
        }
        return d.length_squared() / (cos_l * 4.0 * std::f32::consts::PI * r * r);
    }
    let sin2 = r * r / dc2;
    let cos_max = (1.0 - sin2).max(0.0).sqrt();
    // 1 − cos_max loses digits for far spheres: use sin²/(1 + cos) instead.
    let one_minus = sin2 / (1.0 + cos_max);
    1.0 / (2.0 * std::f32::consts::PI * one_minus)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spot_profile_is_linear_in_angle() {
        let inner = 10f32.to_radians();
        let outer = 30f32.to_radians();
        assert_eq!(spot_falloff(1.0, inner, outer), 1.0);
        assert_eq!(spot_falloff(40f32.to_radians().cos(), inner, outer), 0.0);
        assert!((spot_falloff(20f32.to_radians().cos(), inner, outer) - 0.5).abs() < 1e-4);
    }

    #[test]
    fn sphere_sampling_pdf_integrates_to_one_over_the_cone() {
        // Monte Carlo estimate of the subtended solid angle = E[1/pdf].
        let (p, c, r) = (Vec3::ZERO, Vec3::new(0.0, 0.0, -4.0), 1.0);
        let mut s = crate::sampling::Sampler::new(0, 0, 9);
        let mut acc = 0.0;
        let n = 20_000;
        for _ in 0..n {
            let (q, nn) = sample_sphere(p, c, r, s.next_2d());
            assert!(((q - c).length() - r).abs() < 1e-5);
            acc += 1.0 / sphere_pdf(p, c, r, q, nn) as f64;
        }
        let expect = 2.0 * std::f64::consts::PI * (1.0 - (1.0f64 - 1.0 / 16.0).sqrt());
        assert!((acc / n as f64 - expect).abs() < 1e-3 * expect);
    }
}
