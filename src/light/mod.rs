//! Every emitter of the scene in one table, for next-event estimation: punctual lights,
//! emissive triangles and emissive spheres, chosen in proportion to their power.
//!
//! This file holds the table: what it lists, how it picks, and the emissive triangle's
//! sampling. Below it stand the punctual lights (`punctual`, which the Whitted integrator also
//! samples one by one), the emissive sphere's cone sampling (`sphere`) and what every sampler
//! returns (`sample`).

mod env;
mod punctual;
mod sample;
mod sphere;

pub use env::EnvSampler;
pub use punctual::{sample_punctual, spot_falloff};
pub use sample::LightSample;

use glam::{Vec2, Vec3};

use crate::accel::{Hit, PrimRef};
use crate::sampling::uniform_triangle;
use crate::scene::{Light, Scene};
use sphere::{sample_sphere, sphere_pdf};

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
    /// The environment (`scene.environment`).
    Environment,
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
    /// The environment's distribution and selection probability, when it is in the table.
    env: Option<(EnvSampler, f32)>,
}

fn luminance(c: Vec3) -> f32 {
    (c.x + c.y + c.z) / 3.0
}

impl LightSet {
    /// Collects the emitters of `scene`. With `include_punctual = false` only area lights
    /// (and not the environment).
    pub fn new(scene: &Scene, include_punctual: bool) -> Self {
        Self::with(scene, include_punctual, include_punctual)
    }

    /// The emitters of `scene`, with or without the punctual lights and the environment.
    pub fn with(scene: &Scene, include_punctual: bool, include_env: bool) -> Self {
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
                    Light::Spot(s) => {
                        2.0 * std::f32::consts::PI
                            * (1.0 - (0.5 * (s.inner + s.outer)).cos())
                            * luminance(s.intensity)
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
            let sides = if mat.two_sided_emission { 2.0 } else { 1.0 };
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
                    two_sided: mat.two_sided_emission,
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
        // The environment lights the scene's bounding disc with irradiance up to π × its mean
        // radiance, as a directional light does.
        let env_index = (include_env && !scene.environment.is_black()).then(|| {
            let mean = match &scene.environment {
                crate::scene::Environment::Constant(c) => luminance(*c),
                crate::scene::Environment::Map(m) => {
                    let sum: f64 = m.texels.iter().map(|t| luminance(*t) as f64).sum();
                    (sum / m.texels.len() as f64) as f32
                }
            };
            emitters.push(Emitter::Environment);
            power.push(std::f32::consts::PI.powi(2) * scene_radius * scene_radius * mean);
            emitters.len() - 1
        });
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
        let env = env_index.map(|i| (EnvSampler::new(&scene.environment), pmf[i]));
        LightSet {
            emitters,
            cdf,
            pmf,
            mesh_first,
            sphere_index,
            scene_radius,
            env,
        }
    }

    /// Whether there is nothing to sample.
    pub fn is_empty(&self) -> bool {
        self.emitters.is_empty()
    }

    /// Selection probability of the emitter that primitive `prim` is, 0 if it is none.
    #[inline]
    pub fn pmf_of(&self, prim: PrimRef) -> f32 {
        // Instances never emit: the builder keeps emitting meshes in world space.
        let idx = if prim.in_instance() {
            None
        } else if prim.mesh == PrimRef::SPHERE {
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

    /// What a ray escaping along `d` sees of the environment, and the solid-angle pdf
    /// (including selection) that light sampling produces `d`, for MIS of BSDF-sampled rays
    /// that escape (0 when the environment is not sampled).
    #[inline]
    pub fn env_seen(&self, scene: &Scene, d: Vec3) -> (Vec3, f32) {
        match &self.env {
            Some((s, sel)) => {
                let (le, pdf) = s.radiance_and_pdf(&scene.environment, d);
                (le, sel * pdf)
            }
            None => (scene.environment.radiance(d), 0.0),
        }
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
                let wi = d * (1.0 / dist2.sqrt());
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
                    weight: le * (1.0 / pdf),
                    pdf,
                })
            }
            Emitter::Environment => {
                let (s, _) = self.env.as_ref()?;
                let (wi, pdf, le) = s.sample(&scene.environment, u)?;
                let pdf = sel * pdf;
                if !(pdf > 0.0) {
                    return None;
                }
                Some(LightSample {
                    wi,
                    target: None,
                    weight: le * (1.0 / pdf),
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
                let wi = d * (1.0 / dist2.sqrt());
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
                    weight: le * (1.0 / pdf),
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
