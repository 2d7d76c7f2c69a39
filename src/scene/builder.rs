//! Collects what a loader reads (local geometry + f64 transforms) and bakes it into a [`Scene`].

use std::collections::HashMap;
use std::sync::Arc;

use glam::{Affine3A, DMat4, DVec3, Vec3, Vec4};

use super::{
    spheres, Alpha, Camera, Instance as PlacedMesh, Light, LoadOptions, Material, Mesh, Scene,
    Sphere, SpotLight, Texture,
};
use crate::{Error, Result};

/// A [`Mesh`] in its own (object) space, as a loader reads it, shared by every node that
/// instances it; the builder places each instance in world space.
pub type LocalMesh = Mesh;

/// Why a mesh instance is (or may be) a sphere.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SphereHint {
    /// Tagged by the file (`extras.sphere` truthy): fit a sphere unless it is an ellipsoid.
    Tagged,
    /// Not tagged: becomes a sphere only if detection is on and it passes the tests.
    Detect,
}

struct Instance {
    mesh: Arc<LocalMesh>,
    transform: DMat4,
    hint: SphereHint,
    name: String,
}

struct PendingCamera {
    name: String,
    transform: DMat4,
    yfov: f32,
    aspect: Option<f32>,
}

/// Builds a [`Scene`]; see the module docs of [`crate::scene`].
pub struct SceneBuilder {
    source: String,
    opts: LoadOptions,
    materials: Vec<Material>,
    textures: Vec<Texture>,
    instances: Vec<Instance>,
    spheres: Vec<(String, DVec3, f64, u32)>,
    lights: Vec<(Light, DMat4)>,
    cameras: Vec<PendingCamera>,
    warnings: Vec<String>,
    background: Vec3,
}

impl SceneBuilder {
    /// A builder for the file named `source` (used in messages).
    pub fn new(source: impl Into<String>, opts: &LoadOptions) -> Self {
        SceneBuilder {
            source: source.into(),
            opts: opts.clone(),
            materials: Vec::new(),
            textures: Vec::new(),
            instances: Vec::new(),
            spheres: Vec::new(),
            lights: Vec::new(),
            cameras: Vec::new(),
            warnings: Vec::new(),
            background: Vec3::ZERO,
        }
    }

    /// The load options this builder was made with.
    pub fn options(&self) -> &LoadOptions {
        &self.opts
    }

    /// Adds a material and returns its index.
    pub fn add_material(&mut self, m: Material) -> u32 {
        self.materials.push(m);
        (self.materials.len() - 1) as u32
    }

    /// Adds a decoded image and returns its index for [`crate::scene::TextureRef`].
    pub fn add_texture(&mut self, t: Texture) -> u32 {
        self.textures.push(t);
        (self.textures.len() - 1) as u32
    }

    /// Number of materials so far.
    pub fn material_count(&self) -> usize {
        self.materials.len()
    }

    /// Adds one instance of `mesh` placed by `transform` (object → world).
    /// `name` names the instance (node name), `hint` says whether the file tags it as a sphere.
    pub fn add_mesh(
        &mut self,
        mesh: Arc<LocalMesh>,
        transform: DMat4,
        name: impl Into<String>,
        hint: SphereHint,
    ) {
        self.instances.push(Instance {
            mesh,
            transform,
            hint,
            name: name.into(),
        });
    }

    /// Adds an analytic sphere given directly in world space.
    pub fn add_sphere(
        &mut self,
        name: impl Into<String>,
        center: DVec3,
        radius: f64,
        material: u32,
    ) {
        self.spheres.push((name.into(), center, radius, material));
    }

    /// Adds a light given in the local frame of `transform` (positions are points, directions
    /// are vectors; glTF lights sit at the local origin and shine down local −Z).
    pub fn add_light(&mut self, light: Light, transform: DMat4) {
        self.lights.push((light, transform));
    }

    /// Adds a camera at the origin of `transform`, looking down local −Z with local +Y up.
    pub fn add_camera(
        &mut self,
        name: impl Into<String>,
        transform: DMat4,
        yfov: f32,
        aspect: Option<f32>,
    ) {
        self.cameras.push(PendingCamera {
            name: name.into(),
            transform,
            yfov,
            aspect,
        });
    }

    /// Records a non-fatal finding.
    pub fn warn(&mut self, msg: impl Into<String>) {
        self.warnings.push(msg.into());
    }

    /// Sets the constant environment radiance.
    pub fn set_background(&mut self, radiance: Vec3) {
        self.background = radiance;
    }

    /// Bakes everything into world space relative to the centre of the scene's bounds.
    pub fn finish(self) -> Result<Scene> {
        let SceneBuilder {
            source,
            opts,
            mut materials,
            textures,
            instances,
            spheres: direct_spheres,
            lights,
            cameras,
            mut warnings,
            background,
        } = self;

        if materials.is_empty() {
            materials.push(Material::default_grey());
        }
        for m in &mut materials {
            m.bsdf = m.bsdf.with_ggx(opts.ggx);
            if let Some(p) = &mut m.pbr {
                p.ggx = opts.ggx;
            }
        }

        // Meshes that several nodes share become prototypes placed by instances, unless they
        // emit: every copy of an emitter is a light of its own, which light sampling needs
        // in world space (`docs/design/instancing.md`).
        let mut uses: HashMap<*const LocalMesh, usize> = HashMap::new();
        for inst in &instances {
            *uses.entry(Arc::as_ptr(&inst.mesh)).or_default() += 1;
        }
        let emits = |m: u32| {
            materials
                .get(m as usize)
                .is_some_and(|m| m.is_emissive() || m.alpha == Alpha::Light)
        };
        let shared =
            |inst: &Instance| uses[&Arc::as_ptr(&inst.mesh)] >= 2 && !emits(inst.mesh.material);

        // ---- world bounds in f64, to choose the re-centring offset ----
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        let mut object_bounds: HashMap<*const LocalMesh, Option<(DVec3, DVec3)>> = HashMap::new();
        for inst in &instances {
            if shared(inst) {
                // A shared mesh's box, placed: its corners bound the placed vertices.
                let b = *object_bounds
                    .entry(Arc::as_ptr(&inst.mesh))
                    .or_insert_with(|| {
                        super::mesh_bounds(&inst.mesh).map(|(a, b)| (a.as_dvec3(), b.as_dvec3()))
                    });
                if let Some((a, b)) = b {
                    for k in 0..8 {
                        let c = DVec3::new(
                            if k & 1 == 0 { a.x } else { b.x },
                            if k & 2 == 0 { a.y } else { b.y },
                            if k & 4 == 0 { a.z } else { b.z },
                        );
                        let w = inst.transform.transform_point3(c);
                        lo = lo.min(w);
                        hi = hi.max(w);
                    }
                }
                continue;
            }
            for p in &inst.mesh.positions {
                let w = inst.transform.transform_point3(p.as_dvec3());
                lo = lo.min(w);
                hi = hi.max(w);
            }
        }
        for (_, c, r, _) in &direct_spheres {
            lo = lo.min(*c - DVec3::splat(*r));
            hi = hi.max(*c + DVec3::splat(*r));
        }
        if !(lo.x <= hi.x) {
            return Err(Error::bad(
                &source,
                "scene",
                "the scene has no geometry (no triangles, no spheres)",
            ));
        }
        let offset = (lo + hi) * 0.5;
        let to_local = |p: DVec3| (p - offset).as_vec3();

        let mut scene = Scene {
            source: source.clone(),
            world_offset: offset,
            environment: super::Environment::Constant(background),
            textures,
            ..Default::default()
        };

        // ---- meshes: bake, or replace by spheres ----
        let mut degenerate = 0usize;
        let mut singular = 0usize;
        let mut prototype_of: HashMap<*const LocalMesh, Option<u32>> = HashMap::new();
        let mut object_spheres: HashMap<*const LocalMesh, Option<(DVec3, f64)>> = HashMap::new();
        for inst in instances {
            if shared(&inst) {
                let textured = materials
                    .get(inst.mesh.material as usize)
                    .is_some_and(|m| !m.textures.is_empty());
                let placed = place_shared(
                    &inst,
                    (opts.auto_spheres, textured),
                    offset,
                    &mut SharedState {
                        scene: &mut scene,
                        prototype_of: &mut prototype_of,
                        object_spheres: &mut object_spheres,
                        warnings: &mut warnings,
                        degenerate: &mut degenerate,
                        source: &source,
                    },
                )?;
                singular += usize::from(!placed);
                continue;
            }
            let m = &inst.mesh;
            let xf = inst.transform;
            let world: Vec<DVec3> = m
                .positions
                .iter()
                .map(|p| xf.transform_point3(p.as_dvec3()))
                .collect();
            let normal_xf = xf.inverse().transpose();
            let world_n: Vec<DVec3> = m
                .normals
                .iter()
                .map(|n| {
                    normal_xf
                        .transform_vector3(n.as_dvec3())
                        .normalize_or_zero()
                })
                .collect();

            // An analytic sphere has no texture coordinates: a textured mesh stays a mesh
            // unless the file asks for a sphere.
            let textured = materials
                .get(inst.mesh.material as usize)
                .is_some_and(|m| !m.textures.is_empty());
            let want_sphere = match inst.hint {
                SphereHint::Tagged => true,
                SphereHint::Detect => opts.auto_spheres && !textured,
            };
            if want_sphere {
                let fit = match inst.hint {
                    SphereHint::Tagged => spheres::fit_tagged(&world),
                    SphereHint::Detect => spheres::detect(&world, &world_n, &m.indices),
                };
                match fit {
                    Ok((c, r)) => {
                        if textured {
                            warnings.push(textured_sphere(&inst.name));
                        }
                        scene.spheres.push(Sphere {
                            name: inst.name.clone(),
                            center: to_local(c),
                            radius: r as f32,
                            material: m.material,
                        });
                        continue;
                    }
                    Err(why) if inst.hint == SphereHint::Tagged => {
                        warnings.push(format!(
                            "node '{}' is tagged as a sphere but stays a mesh: {why}",
                            inst.name
                        ));
                    }
                    Err(_) => {}
                }
            }

            let flip = xf.determinant() < 0.0;
            let tangents = world_tangents(&m.tangents, xf, flip);
            let positions: Vec<Vec3> = world.iter().map(|p| to_local(*p)).collect();
            let mut indices = Vec::with_capacity(m.indices.len());
            for t in &m.indices {
                if t.iter().any(|&i| i as usize >= positions.len()) {
                    return Err(Error::bad(
                        &source,
                        format!("mesh '{}'", m.name),
                        "triangle index out of range",
                    ));
                }
                let [a, b, c] = t.map(|i| positions[i as usize]);
                if (b - a).cross(c - a).length_squared() == 0.0
                    || !(a.is_finite() && b.is_finite() && c.is_finite())
                {
                    degenerate += 1;
                    continue;
                }
                indices.push(if flip { [t[0], t[2], t[1]] } else { *t });
            }
            if indices.is_empty() {
                continue;
            }
            scene.meshes.push(Mesh {
                name: inst.name,
                positions,
                normals: world_n.iter().map(|n| n.as_vec3()).collect(),
                uvs: m.uvs.clone(),
                tangents,
                indices,
                material: m.material,
            });
        }
        if degenerate > 0 {
            warnings.push(format!(
                "{degenerate} degenerate (zero-area) triangles dropped"
            ));
        }
        if singular > 0 {
            warnings.push(format!(
                "{singular} instances of shared meshes skipped: their transforms are singular \
                 (a zero scale), so they have no area"
            ));
        }
        for (name, c, r, mat) in direct_spheres {
            scene.spheres.push(Sphere {
                name,
                center: to_local(c),
                radius: r as f32,
                material: mat,
            });
        }

        // ---- lights and cameras ----
        for (light, xf) in lights {
            let pt = |p: Vec3| to_local(xf.transform_point3(p.as_dvec3()));
            let dir = |d: Vec3| xf.transform_vector3(d.as_dvec3()).normalize().as_vec3();
            scene.lights.push(match light {
                Light::Point {
                    position,
                    intensity,
                } => Light::Point {
                    position: pt(position),
                    intensity,
                },
                Light::Spot(s) => Light::Spot(SpotLight {
                    position: pt(s.position),
                    direction: dir(s.direction),
                    ..s
                }),
                Light::Directional {
                    direction,
                    irradiance,
                } => Light::Directional {
                    direction: dir(direction),
                    irradiance,
                },
            });
        }
        for cam in cameras {
            let xf = cam.transform;
            let forward = xf.transform_vector3(DVec3::NEG_Z).normalize();
            let up_hint = xf.transform_vector3(DVec3::Y);
            let right = forward.cross(up_hint).normalize();
            let up = right.cross(forward);
            if !(forward.is_finite() && up.is_finite()) {
                return Err(Error::bad(
                    &source,
                    format!("camera '{}'", cam.name),
                    "degenerate camera transform",
                ));
            }
            scene.cameras.push(Camera {
                name: cam.name,
                position: to_local(xf.transform_point3(DVec3::ZERO)),
                forward: forward.as_vec3(),
                up: up.as_vec3(),
                yfov: cam.yfov,
                aspect: cam.aspect,
            });
        }
        scene.materials = materials;
        for (i, m) in scene.meshes.iter().chain(&scene.prototypes).enumerate() {
            if m.material as usize >= scene.materials.len() {
                return Err(Error::bad(
                    &source,
                    format!("mesh {i} '{}'", m.name),
                    "material index out of range",
                ));
            }
        }
        scene.warnings = warnings;
        Ok(scene)
    }
}

/// Tangents placed by `xf`: a tangent is a surface direction (dP/du), so it takes the linear
/// part of the transform, not the normals' inverse transpose. A mirroring transform (`flip`)
/// reverses the handedness of (tangent, bitangent, normal): the bitangent sign `w` flips so
/// that `w · n × t` still points along +v. A tangent that degenerates is zero: that vertex is
/// then shaded without its normal map.
fn world_tangents(tangents: &[Vec4], xf: DMat4, flip: bool) -> Vec<Vec4> {
    let sign = if flip { -1.0 } else { 1.0 };
    tangents
        .iter()
        .map(|t| {
            let v = xf
                .transform_vector3(t.truncate().as_dvec3())
                .normalize_or_zero();
            v.as_vec3().extend(t.w * sign)
        })
        .collect()
}

/// The warning for a textured mesh that its file tags as a sphere.
fn textured_sphere(node: &str) -> String {
    format!(
        "node '{node}' is tagged as a sphere: its texture is not mapped onto the analytic sphere \
         (the texture's mean colour is not used either)"
    )
}

/// What [`place_shared`] adds to and remembers across the instances of shared meshes.
struct SharedState<'a> {
    scene: &'a mut Scene,
    /// Per shared mesh: its prototype, `None` when it has no triangle with area.
    prototype_of: &'a mut HashMap<*const LocalMesh, Option<u32>>,
    /// Per shared mesh that may be a sphere: the sphere it is in object space, if it is one.
    object_spheres: &'a mut HashMap<*const LocalMesh, Option<(DVec3, f64)>>,
    warnings: &'a mut Vec<String>,
    degenerate: &'a mut usize,
    source: &'a str,
}

/// Places one instance of a shared mesh: as an analytic sphere where the mesh is one and the
/// transform keeps it round (a similarity), else as an [`PlacedMesh`] of its prototype, made
/// at its first use. Returns false for a singular transform, which places nothing.
fn place_shared(
    inst: &Instance,
    (auto_spheres, textured): (bool, bool),
    offset: DVec3,
    st: &mut SharedState,
) -> Result<bool> {
    let key = Arc::as_ptr(&inst.mesh);
    let m = &inst.mesh;
    // As for meshes placed once: a textured mesh stays a mesh unless the file asks for a sphere.
    let want_sphere = match inst.hint {
        SphereHint::Tagged => true,
        SphereHint::Detect => auto_spheres && !textured,
    };
    if want_sphere {
        let fit = *st.object_spheres.entry(key).or_insert_with(|| {
            let p: Vec<DVec3> = m.positions.iter().map(|p| p.as_dvec3()).collect();
            let n: Vec<DVec3> = m
                .normals
                .iter()
                .map(|n| n.as_dvec3().normalize_or_zero())
                .collect();
            match inst.hint {
                SphereHint::Tagged => spheres::fit_tagged(&p),
                SphereHint::Detect => spheres::detect(&p, &n, &m.indices),
            }
            .ok()
        });
        match (fit, similarity_scale(inst.transform)) {
            (Some((c, r)), Some(s)) => {
                if textured {
                    st.warnings.push(textured_sphere(&inst.name));
                }
                st.scene.spheres.push(Sphere {
                    name: inst.name.clone(),
                    center: (inst.transform.transform_point3(c) - offset).as_vec3(),
                    radius: (r * s) as f32,
                    material: m.material,
                });
                return Ok(true);
            }
            _ if inst.hint == SphereHint::Tagged => st.warnings.push(format!(
                "node '{}' is tagged as a sphere but stays a mesh: its mesh is not a sphere, \
                 or its transform does not keep it round",
                inst.name
            )),
            _ => {}
        }
    }
    let to_world = DMat4::from_translation(-offset) * inst.transform;
    let to_world = Affine3A::from_mat4(to_world.as_mat4());
    let det = to_world.matrix3.determinant();
    if !(det.is_finite() && det != 0.0 && to_world.is_finite()) {
        return Ok(false);
    }
    let proto = match st.prototype_of.get(&key) {
        Some(p) => *p,
        None => {
            let p = prototype(m, st.source, st.degenerate)?.map(|mesh| {
                st.scene.prototypes.push(mesh);
                (st.scene.prototypes.len() - 1) as u32
            });
            st.prototype_of.insert(key, p);
            p
        }
    };
    if let Some(mesh) = proto {
        st.scene.instances.push(PlacedMesh {
            name: inst.name.clone(),
            mesh,
            to_world,
        });
    }
    Ok(true)
}

/// A shared mesh as a prototype: in object space, unit normals, degenerate triangles dropped
/// (counted in `degenerate`); `None` when no triangle is left.
fn prototype(m: &LocalMesh, source: &str, degenerate: &mut usize) -> Result<Option<Mesh>> {
    let mut indices = Vec::with_capacity(m.indices.len());
    for t in &m.indices {
        if t.iter().any(|&i| i as usize >= m.positions.len()) {
            return Err(Error::bad(
                source,
                format!("mesh '{}'", m.name),
                "triangle index out of range",
            ));
        }
        let [a, b, c] = t.map(|i| m.positions[i as usize]);
        if (b - a).cross(c - a).length_squared() == 0.0
            || !(a.is_finite() && b.is_finite() && c.is_finite())
        {
            *degenerate += 1;
            continue;
        }
        indices.push(*t);
    }
    if indices.is_empty() {
        return Ok(None);
    }
    Ok(Some(Mesh {
        name: m.name.clone(),
        positions: m.positions.clone(),
        normals: m.normals.iter().map(|n| n.normalize_or_zero()).collect(),
        uvs: m.uvs.clone(),
        tangents: m.tangents.clone(),
        indices,
        material: m.material,
    }))
}

/// The scale `s` of a transform whose linear part is `s` times a rotation (or a reflection),
/// within 1e-6: the transforms that keep a sphere a sphere.
fn similarity_scale(xf: DMat4) -> Option<f64> {
    let [x, y, z] = [xf.x_axis, xf.y_axis, xf.z_axis].map(|c| c.truncate());
    let s = x.length();
    let tol = 1e-6 * s * s;
    let equal =
        (y.length_squared() - s * s).abs() <= tol && (z.length_squared() - s * s).abs() <= tol;
    let orthogonal = x.dot(y).abs() <= tol && y.dot(z).abs() <= tol && x.dot(z).abs() <= tol;
    (s > 0.0 && s.is_finite() && equal && orthogonal).then_some(s)
}
