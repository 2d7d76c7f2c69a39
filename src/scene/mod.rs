//! The scene IR: plain data that every loader produces and every later stage reads.
//!
//! Loaders (`gltf`, `obj`) never build this directly: they feed a [`SceneBuilder`] with
//! local-space geometry and f64 world transforms. The builder composes in f64, re-centres the
//! world on the centre of its bounds and only then converts to f32, so a scene placed 1e5 units
//! from the origin keeps the precision of one placed at it. It also turns meshes that are
//! spheres (tagged, or detected) into analytic [`Sphere`]s.

pub mod builder;
pub mod environment;
pub mod gltf;
pub mod info;
pub mod obj;
pub mod spheres;
pub mod tangents;
pub mod texture;

pub use builder::SceneBuilder;
pub use environment::{EnvMap, Environment};
pub use texture::{Channel, ChannelRef, MaterialTextures, NormalMap, Texture, TextureRef};

use glam::{Affine3A, DVec3, Vec2, Vec3, Vec4};

/// Everything a render needs, in world space relative to [`Scene::world_offset`].
#[derive(Clone, Debug, Default)]
pub struct Scene {
    /// Triangle meshes, vertices already in (re-centred) world space.
    pub meshes: Vec<Mesh>,
    /// Meshes that several nodes share, in their own (object) space: each is stored once and
    /// placed by [`Scene::instances`] (`docs/design/instancing.md`).
    pub prototypes: Vec<Mesh>,
    /// Placed copies of [`Scene::prototypes`].
    pub instances: Vec<Instance>,
    /// Analytic spheres, in (re-centred) world space.
    pub spheres: Vec<Sphere>,
    /// Materials referenced by index from meshes and spheres.
    pub materials: Vec<Material>,
    /// Decoded images referenced by [`MaterialTextures`].
    pub textures: Vec<Texture>,
    /// Punctual lights (area lights are emissive materials on shapes).
    pub lights: Vec<Light>,
    /// Cameras found in the file, in file order.
    pub cameras: Vec<Camera>,
    /// What rays that leave the scene see (black by default).
    pub environment: Environment,
    /// Blender's Film ▸ Transparent (`--film-transparent`): camera rays that see only the
    /// environment bring back nothing (RGB 0, alpha 0); the environment still lights the
    /// scene and still shows in reflections and refractions.
    pub film_transparent: bool,
    /// The f64 world position that (0,0,0) of this scene stands for.
    pub world_offset: DVec3,
    /// Where the scene came from, for messages.
    pub source: String,
    /// Non-fatal findings of the loader (dropped triangles, skipped primitives, …), one line each.
    pub warnings: Vec<String>,
}

/// A triangle mesh with one material: in world space in a [`Scene`], in object space as the
/// [`builder::LocalMesh`] a loader hands the builder.
#[derive(Clone, Debug, Default)]
pub struct Mesh {
    /// Name for `snell info` and messages (node name, or OBJ object name).
    pub name: String,
    pub positions: Vec<Vec3>,
    /// Per-vertex shading normals (unit length once the builder has placed the mesh), or empty:
    /// then the geometric normal shades.
    pub normals: Vec<Vec3>,
    /// Per-vertex texture coordinates, or empty; v runs down the image (glTF's convention; the
    /// OBJ loader flips OBJ's v).
    pub uvs: Vec<Vec2>,
    /// Per-vertex tangents for normal maps, or empty: xyz the unit tangent along +u, w = ±1
    /// the sign of the bitangent (bitangent = w · normal × tangent, glTF's `TANGENT`). Read
    /// from the file or generated (MikkTSpace) when the material has a normal texture.
    pub tangents: Vec<Vec4>,
    /// Counter-clockwise triangles (front face by the right-hand rule).
    pub indices: Vec<[u32; 3]>,
    pub material: u32,
}

impl Mesh {
    /// A closed axis-aligned box from `lo` to `hi`, faces outward (counter-clockwise seen from
    /// outside), two triangles a face: the bench's and the tests' furniture.
    pub fn cuboid(lo: Vec3, hi: Vec3, material: u32) -> Mesh {
        let p = |i: u32| {
            Vec3::new(
                if i & 1 == 0 { lo.x } else { hi.x },
                if i & 2 == 0 { lo.y } else { hi.y },
                if i & 4 == 0 { lo.z } else { hi.z },
            )
        };
        let faces = [
            [0, 4, 6, 2],
            [1, 3, 7, 5],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 2, 3, 1],
            [4, 5, 7, 6],
        ];
        Mesh {
            name: "box".into(),
            positions: (0..8).map(p).collect(),
            indices: (faces.iter())
                .flat_map(|f| [[f[0], f[1], f[2]], [f[0], f[2], f[3]]])
                .collect(),
            material,
            ..Default::default()
        }
    }
}

/// One placement of a shared mesh: [`Scene::prototypes`]`[mesh]` seen through `to_world`.
#[derive(Clone, Debug)]
pub struct Instance {
    /// Name for Cryptomatte and messages (node name).
    pub name: String,
    /// Index into [`Scene::prototypes`].
    pub mesh: u32,
    /// Object space → (re-centred) world space, an invertible affine map.
    pub to_world: Affine3A,
}

/// An analytic sphere in world space.
#[derive(Clone, Debug)]
pub struct Sphere {
    pub name: String,
    pub center: Vec3,
    pub radius: f32,
    pub material: u32,
}

/// The closed set of surface scattering models snell renders.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bsdf {
    /// Lambertian reflection with the given albedo.
    Diffuse { albedo: Vec3 },
    /// Perfect specular reflection times a colour.
    Mirror { color: Vec3 },
    /// Smooth dielectric interface (reflection + refraction by exact Fresnel).
    /// `tint` multiplies transmitted light.
    Dielectric { ior: f32, tint: Vec3 },
    /// A rough metal (`bsdf::conductor`).
    Conductor(Metal),
    /// A rough dielectric interface (Walter et al. 2007, `bsdf::rough_dielectric`).
    RoughDielectric(RoughGlass),
    /// A dielectric GGX specular layer over a Lambertian base, layered as Cycles' Principled
    /// BSDF (`bsdf::layered`): glTF's non-metal.
    Layered(NonMetal),
}

/// The parameters of [`Bsdf::Conductor`]: GGX of `roughness` (α = roughness², glTF's and
/// Blender's convention) with Schlick's Fresnel of reflectance `f0` at normal incidence, under
/// an optional clear coat.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Metal {
    pub f0: Vec3,
    pub roughness: f32,
    pub ggx: GgxMode,
    pub coat: Coat,
}

/// The parameters of [`Bsdf::RoughDielectric`]: index `ior`, `tint` multiplying transmitted
/// light, roughness as [`Metal`]'s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoughGlass {
    pub ior: f32,
    pub tint: Vec3,
    pub roughness: f32,
    pub ggx: GgxMode,
}

/// The parameters of [`Bsdf::Layered`], glTF's non-metal. `specular` is
/// `KHR_materials_specular`'s factor (2 × Blender's Specular IOR Level), `specular_color` its
/// colour; roughness as [`Bsdf::Conductor`]'s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NonMetal {
    pub base: Vec3,
    pub ior: f32,
    pub specular: f32,
    pub specular_color: Vec3,
    pub roughness: f32,
    pub ggx: GgxMode,
    pub coat: Coat,
}

/// A clear coat over a model (`KHR_materials_clearcoat`, Blender's Coat): a GGX dielectric
/// layer of index 1.5, of coverage `weight` and its own roughness, above which the base sees
/// 1 − weight × the coat's albedo (Cycles' Principled layering).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Coat {
    pub weight: f32,
    pub roughness: f32,
}

impl Coat {
    /// No coat.
    pub const NONE: Coat = Coat {
        weight: 0.0,
        roughness: 0.0,
    };

    /// Whether there is a coat at all.
    #[inline]
    pub fn is_some(&self) -> bool {
        self.weight > 0.0
    }
}

/// Below this roughness a rough model is rendered as its smooth delta counterpart (mirror or
/// glass), exactly: a GGX lobe of α = 10⁻⁴ is a mirror for every purpose, and the delta
/// models keep the smooth scenes' paths (`docs/design/materials.md`).
pub const SMOOTH_ROUGHNESS: f32 = 0.01;

/// How the rough (GGX) models treat the energy that single scattering loses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum GgxMode {
    /// Cycles' "Multiscatter GGX": the lost energy is added back by albedo tables.
    #[default]
    Multiscatter,
    /// Plain single-scatter GGX: Blender's "GGX", Mitsuba's `ggx`, pbrt's TrowbridgeReitz.
    Single,
}

impl GgxMode {
    /// The name on the command line (`--ggx`).
    pub fn name(self) -> &'static str {
        match self {
            GgxMode::Multiscatter => "multiscatter",
            GgxMode::Single => "single",
        }
    }
}

impl Bsdf {
    /// A metal of colour `f0` and `roughness`: the delta mirror when smooth.
    pub fn metal(f0: Vec3, roughness: f32) -> Bsdf {
        if roughness < SMOOTH_ROUGHNESS {
            Bsdf::Mirror { color: f0 }
        } else {
            Bsdf::Conductor(Metal {
                f0,
                roughness,
                ggx: GgxMode::default(),
                coat: Coat::NONE,
            })
        }
    }

    /// Glass of index `ior`, transmission `tint` and `roughness`: the delta dielectric when
    /// smooth.
    pub fn glass(ior: f32, tint: Vec3, roughness: f32) -> Bsdf {
        if roughness < SMOOTH_ROUGHNESS {
            Bsdf::Dielectric { ior, tint }
        } else {
            Bsdf::RoughDielectric(RoughGlass {
                ior,
                tint,
                roughness,
                ggx: GgxMode::default(),
            })
        }
    }

    /// Whether every lobe is a delta (the integrators follow it instead of sampling lights).
    #[inline]
    pub fn is_delta(&self) -> bool {
        matches!(self, Bsdf::Mirror { .. } | Bsdf::Dielectric { .. })
    }

    /// Whether light passes through the surface (both sides scatter whatever the material's
    /// sidedness).
    #[inline]
    pub fn transmits(&self) -> bool {
        matches!(self, Bsdf::Dielectric { .. } | Bsdf::RoughDielectric(..))
    }

    /// The same model with the energy treatment `mode`.
    pub fn with_ggx(mut self, mode: GgxMode) -> Bsdf {
        if let Bsdf::Conductor(Metal { ggx, .. })
        | Bsdf::RoughDielectric(RoughGlass { ggx, .. })
        | Bsdf::Layered(NonMetal { ggx, .. }) = &mut self
        {
            *ggx = mode;
        }
        self
    }

    /// The same model under `coat`: a metal or a non-metal (a smooth mirror becomes the
    /// narrowest GGX metal, a Lambertian base a layer of factor 0); glass keeps no coat.
    pub fn with_coat(self, c: Coat) -> Bsdf {
        if !c.is_some() {
            return self;
        }
        let mut b = match self {
            Bsdf::Mirror { color } => Bsdf::Conductor(Metal {
                f0: color,
                roughness: SMOOTH_ROUGHNESS,
                ggx: GgxMode::default(),
                coat: Coat::NONE,
            }),
            Bsdf::Diffuse { albedo } => Bsdf::Layered(NonMetal {
                base: albedo,
                ior: 1.5,
                specular: 0.0,
                specular_color: Vec3::ONE,
                roughness: 1.0,
                ggx: GgxMode::default(),
                coat: Coat::NONE,
            }),
            b => b,
        };
        if let Bsdf::Conductor(Metal { coat, .. }) | Bsdf::Layered(NonMetal { coat, .. }) = &mut b {
            *coat = c;
        }
        b
    }

    /// A non-metal of base colour `base` with a dielectric layer of index `ior`, factor
    /// `specular` and colour `specular_color`: pure Lambertian when the factor is 0 (a
    /// diffuse-only scene pays nothing for GGX).
    pub fn non_metal(
        base: Vec3,
        ior: f32,
        specular: f32,
        specular_color: Vec3,
        roughness: f32,
    ) -> Bsdf {
        if specular <= 0.0 || specular_color.max_element() <= 0.0 || ior == 1.0 {
            Bsdf::Diffuse { albedo: base }
        } else {
            Bsdf::Layered(NonMetal {
                base,
                ior,
                specular,
                specular_color,
                roughness: roughness.max(SMOOTH_ROUGHNESS),
                ggx: GgxMode::default(),
                coat: Coat::NONE,
            })
        }
    }
}

/// A material: one BSDF plus optional emission.
#[derive(Clone, Debug)]
pub struct Material {
    pub name: String,
    pub bsdf: Bsdf,
    /// Emitted radiance [W/(m²·sr)], black if none. Emits from the front side (the side the
    /// winding's normal points to), as Mitsuba's `area` emitter, and from the back too when
    /// `two_sided_emission`. Spheres emit outwards only.
    pub emission: Vec3,
    /// Whether the back face shades like the front (glTF `doubleSided`; OBJ: always).
    pub double_sided: bool,
    /// Whether an emitter emits from its back face too: glTF `doubleSided` (Cycles emits from
    /// both sides); for OBJ, which says nothing about sides, only with
    /// [`LoadOptions::two_sided_emitters`] (pbrt and Mitsuba emit from the front only).
    pub two_sided_emission: bool,
    /// Absorption coefficient σ [1/scene unit] inside a closed transmissive mesh
    /// (`KHR_materials_volume`: σ = −ln(attenuationColor) / attenuationDistance): light that
    /// travels a distance t inside keeps exp(−σ t) (Beer–Lambert). Zero for none.
    pub absorption: Vec3,
    /// How the surface's alpha (the factor times the alpha texture, else the base-colour
    /// texture's alpha) lets light through.
    pub alpha: Alpha,
    /// How the source material was mapped onto [`Bsdf`], when the mapping lost something
    /// (e.g. "roughness 0.4 rendered as smooth"). Shown by `snell info`.
    pub notes: Vec<String>,
    /// Textures multiplying the BSDF colour and the emission.
    pub textures: MaterialTextures,
    /// The metallic-roughness factors (glTF, MTL `Pr`/`Pm`), when a texture makes the model
    /// vary over the surface: [`Scene::bsdf_at`] then maps them per hit, as the loader mapped
    /// `bsdf`.
    pub pbr: Option<Pbr>,
}

/// Coverage: how much of a surface is there (glTF `alphaMode`, MTL `d`). Light passes a
/// surface of alpha a with probability 1 − a, for camera and shadow rays alike.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Alpha {
    #[default]
    Opaque,
    /// There where alpha ≥ `cutoff`, absent elsewhere (cut-outs such as leaves).
    Mask { factor: f32, cutoff: f32 },
    /// Partly there, in proportion to alpha.
    Blend { factor: f32 },
    /// Only its emission is there: the surface of a Blender area light, which in Cycles
    /// neither scatters nor blocks light. Camera and BSDF-sampled rays collect its emission
    /// and go on through it; shadow rays pass it (glTF material `extras.snell_light`, which
    /// the Blender add-on writes; docs/design/light-surfaces.md).
    Light,
}

/// A glTF metallic-roughness material's factors, and the one mapping of them onto [`Bsdf`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pbr {
    pub base: Vec3,
    pub metallic: f32,
    pub roughness: f32,
    pub ior: f32,
    pub transmission: f32,
    /// `KHR_materials_specular` `specularFactor` and `specularColorFactor` (1 and white
    /// without the extension).
    pub specular: f32,
    pub specular_color: Vec3,
    pub coat: Coat,
    pub ggx: GgxMode,
}

impl Pbr {
    /// The model these parameters give (the factors, or at a hit the factors times their
    /// textures): glass from transmission 0.5 on, a metal from metalness 0.5 on, else the
    /// dielectric layer over a Lambertian base.
    pub fn model(&self) -> Bsdf {
        let (base, roughness) = (self.base, self.roughness);
        let b = if self.transmission >= 0.5 {
            Bsdf::glass(self.ior.max(1.0), base, roughness)
        } else if self.metallic >= 0.5 {
            Bsdf::metal(base, roughness)
        } else {
            Bsdf::non_metal(
                base,
                self.ior,
                self.specular,
                self.specular_color,
                roughness,
            )
        };
        b.with_coat(self.coat).with_ggx(self.ggx)
    }
}

impl Material {
    /// A grey diffuse default (albedo 0.8), used when a file gives no material.
    pub fn default_grey() -> Self {
        Material {
            name: "default".into(),
            bsdf: Bsdf::Diffuse {
                albedo: Vec3::splat(0.8),
            },
            emission: Vec3::ZERO,
            double_sided: true,
            two_sided_emission: true,
            absorption: Vec3::ZERO,
            alpha: Default::default(),
            notes: Vec::new(),
            textures: MaterialTextures::default(),
            pbr: None,
        }
    }

    /// Whether the material emits light.
    pub fn is_emissive(&self) -> bool {
        self.emission.max_element() > 0.0
    }
}

/// Punctual lights, in radiometric units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Light {
    /// Isotropic point light; `intensity` is radiant intensity [W/sr].
    Point {
        position: Vec3,
        intensity: Vec3,
    },
    Spot(SpotLight),
    /// Directional light; `direction` is where the light travels (unit), `irradiance` [W/m²]
    /// on a surface facing it.
    Directional {
        direction: Vec3,
        irradiance: Vec3,
    },
}

/// A spot light along `direction` (unit): radiant intensity `intensity` [W/sr] inside `inner`
/// (radians from the axis), falling off to zero at `outer` with Cycles' smoothstep blend
/// (`light::spot_falloff`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpotLight {
    pub position: Vec3,
    pub direction: Vec3,
    pub intensity: Vec3,
    pub inner: f32,
    pub outer: f32,
}

/// A perspective pinhole camera.
#[derive(Clone, Debug)]
pub struct Camera {
    pub name: String,
    pub position: Vec3,
    /// Unit view direction.
    pub forward: Vec3,
    /// Unit up vector, orthogonal to `forward`.
    pub up: Vec3,
    /// Vertical field of view [radians].
    pub yfov: f32,
    /// Width / height, when the file states it.
    pub aspect: Option<f32>,
}

impl Camera {
    /// A camera at `from` looking at `at` with a given up hint and vertical fov in radians.
    /// Returns `None` when `from == at` or `up` is parallel to the view direction.
    pub fn look_at(name: &str, from: Vec3, at: Vec3, up: Vec3, yfov: f32) -> Option<Camera> {
        let forward = (at - from).try_normalize()?;
        let right = forward.cross(up).try_normalize()?;
        Some(Camera {
            name: name.into(),
            position: from,
            forward,
            up: right.cross(forward),
            yfov,
            aspect: None,
        })
    }

    /// Unit right vector.
    pub fn right(&self) -> Vec3 {
        self.forward.cross(self.up).normalize()
    }
}

impl Scene {
    /// The BSDF of `m` at texture coordinates `uv`: the base-colour texture multiplies the
    /// colour of whichever model the material maps to.
    ///
    /// The untextured case is inlined into the render loop (a call there spills the loop's
    /// vector registers on every bounce); the texture lookup stays out of line.
    #[inline(always)]
    pub fn bsdf_at(&self, m: &Material, uv: Vec2) -> Bsdf {
        if let Some(p) = &m.pbr {
            return self.pbr_bsdf(m, p, uv);
        }
        match &m.textures.base_color {
            None => m.bsdf,
            Some(r) => self.textured_bsdf(m, r, uv),
        }
    }

    /// A glTF material's model at `uv`, its factors times their textures.
    #[inline(never)]
    fn pbr_bsdf(&self, m: &Material, p: &Pbr, uv: Vec2) -> Bsdf {
        let t = &m.textures;
        let colour = |r: &Option<TextureRef>, v: Vec3| match r {
            Some(r) => v * self.textures[r.texture as usize].sample(r, uv),
            None => v,
        };
        let data = |c: &Option<ChannelRef>, v: f32| match c {
            Some(c) => v * self.textures[c.r.texture as usize].channel(c, uv),
            None => v,
        };
        Pbr {
            base: colour(&t.base_color, p.base),
            metallic: data(&t.metallic, p.metallic),
            roughness: data(&t.roughness, p.roughness),
            transmission: data(&t.transmission, p.transmission),
            specular: data(&t.specular, p.specular),
            specular_color: colour(&t.specular_color, p.specular_color),
            coat: Coat {
                weight: data(&t.coat, p.coat.weight),
                roughness: data(&t.coat_roughness, p.coat.roughness),
            },
            ..*p
        }
        .model()
    }

    fn textured_bsdf(&self, m: &Material, r: &TextureRef, uv: Vec2) -> Bsdf {
        let t = self.textures[r.texture as usize].sample(r, uv);
        // The texture tints the model's colour: its base, reflectance or transmittance.
        let mut b = m.bsdf;
        match &mut b {
            Bsdf::Diffuse { albedo: c }
            | Bsdf::Mirror { color: c }
            | Bsdf::Dielectric { tint: c, .. }
            | Bsdf::Conductor(Metal { f0: c, .. })
            | Bsdf::RoughDielectric(RoughGlass { tint: c, .. })
            | Bsdf::Layered(NonMetal { base: c, .. }) => *c *= t,
        }
        b
    }

    /// The fraction of `m`'s surface present at `uv` (1 for opaque materials): the alpha
    /// factor times the alpha texture (MTL `map_d`), else times the base colour's alpha.
    #[inline]
    pub fn opacity_at(&self, m: &Material, uv: Vec2) -> f32 {
        let alpha = |factor: f32| match (&m.textures.alpha, &m.textures.base_color) {
            (Some(c), _) => factor * self.textures[c.r.texture as usize].channel(c, uv),
            (None, Some(r)) => factor * self.textures[r.texture as usize].alpha(r, uv),
            (None, None) => factor,
        };
        match m.alpha {
            Alpha::Opaque => 1.0,
            Alpha::Mask { factor, cutoff } => (alpha(factor) >= cutoff) as u32 as f32,
            Alpha::Blend { factor } => alpha(factor).clamp(0.0, 1.0),
            Alpha::Light => 0.0,
        }
    }

    /// The radiance `m` emits at texture coordinates `uv` (inlined as [`Scene::bsdf_at`]).
    #[inline(always)]
    pub fn emission_at(&self, m: &Material, uv: Vec2) -> Vec3 {
        match &m.textures.emission {
            Some(r) => m.emission * self.textures[r.texture as usize].sample(r, uv),
            None => m.emission,
        }
    }

    /// The mean emitted radiance of `m` over its texture (light selection weighs by it).
    pub fn mean_emission(&self, m: &Material) -> Vec3 {
        match &m.textures.emission {
            Some(r) => m.emission * self.textures[r.texture as usize].average,
            None => m.emission,
        }
    }

    /// Texture coordinates of mesh `mesh`'s triangle `tri` at barycentrics (b1, b2) of its
    /// second and third vertex; zero without UVs.
    pub fn mesh_uv(&self, mesh: u32, tri: u32, b1: f32, b2: f32) -> Vec2 {
        let m = &self.meshes[mesh as usize];
        if m.uvs.is_empty() {
            return Vec2::ZERO;
        }
        let [a, b, c] = m.indices[tri as usize].map(|i| m.uvs[i as usize]);
        a * (1.0 - b1 - b2) + b * b1 + c * b2
    }

    /// World-space bounds of all geometry `(min, max)`; `None` for an empty scene.
    pub fn bounds(&self) -> Option<(Vec3, Vec3)> {
        let mut lo = Vec3::splat(f32::INFINITY);
        let mut hi = Vec3::splat(f32::NEG_INFINITY);
        for m in &self.meshes {
            for p in &m.positions {
                lo = lo.min(*p);
                hi = hi.max(*p);
            }
        }
        for s in &self.spheres {
            lo = lo.min(s.center - Vec3::splat(s.radius));
            hi = hi.max(s.center + Vec3::splat(s.radius));
        }
        let proto: Vec<Option<(Vec3, Vec3)>> = self.prototypes.iter().map(mesh_bounds).collect();
        for inst in &self.instances {
            if let Some(Some((a, b))) = proto.get(inst.mesh as usize) {
                let (a, b) = transform_box(&inst.to_world, *a, *b);
                lo = lo.min(a);
                hi = hi.max(b);
            }
        }
        (lo.x <= hi.x).then_some((lo, hi))
    }

    /// Triangles stored: those of the world-space meshes and of the prototypes, each once.
    pub fn triangle_count(&self) -> usize {
        self.meshes
            .iter()
            .chain(&self.prototypes)
            .map(|m| m.indices.len())
            .sum()
    }

    /// Triangles of the world-space meshes alone.
    pub fn world_triangle_count(&self) -> usize {
        self.meshes.iter().map(|m| m.indices.len()).sum()
    }

    /// Triangles as the camera sees them: every instance counts its prototype's.
    pub fn seen_triangle_count(&self) -> usize {
        self.world_triangle_count()
            + self
                .instances
                .iter()
                .map(|i| self.prototypes[i.mesh as usize].indices.len())
                .sum::<usize>()
    }

    /// The same scene with every instance copied into world space as a mesh of its own (the
    /// oracle of the instancing tests).
    pub fn baked(&self) -> Scene {
        Scene {
            prototypes: Vec::new(),
            ..self.baked_where(|_| true)
        }
    }

    /// The same scene with the instances of the prototypes `bake` picks copied into world
    /// space, each as a mesh of its own; the other instances stay, and so do the prototypes.
    pub fn baked_where(&self, bake: impl Fn(&Mesh) -> bool) -> Scene {
        let (copied, kept): (Vec<&Instance>, Vec<&Instance>) = self
            .instances
            .iter()
            .partition(|i| self.prototypes.get(i.mesh as usize).is_some_and(&bake));
        let mut s = Scene {
            instances: kept.into_iter().cloned().collect(),
            ..self.clone()
        };
        for inst in copied {
            let m = &self.prototypes[inst.mesh as usize];
            let xf = inst.to_world;
            let normal_xf = glam::Mat3::from(xf.matrix3).inverse().transpose();
            let flip = xf.matrix3.determinant() < 0.0;
            s.meshes.push(Mesh {
                name: inst.name.clone(),
                positions: m
                    .positions
                    .iter()
                    .map(|p| xf.transform_point3(*p))
                    .collect(),
                normals: (m.normals.iter())
                    .map(|n| (normal_xf * *n).normalize_or_zero())
                    .collect(),
                uvs: m.uvs.clone(),
                tangents: (m.tangents.iter())
                    .map(|t| {
                        let v = xf.transform_vector3(t.truncate()).normalize_or_zero();
                        v.extend(if flip { -t.w } else { t.w })
                    })
                    .collect(),
                indices: (m.indices.iter())
                    .map(|t| if flip { [t[0], t[2], t[1]] } else { *t })
                    .collect(),
                material: m.material,
            });
        }
        s
    }

    /// Whether anything in the scene emits or lights.
    pub fn has_light(&self) -> bool {
        !self.lights.is_empty()
            || !self.environment.is_black()
            || self.materials.iter().any(|m| m.is_emissive())
    }

    /// A camera that frames the scene bounds from the +Z side, looking down −Z, 40° fov.
    pub fn auto_camera(&self) -> Option<Camera> {
        let (lo, hi) = self.bounds()?;
        let center = (lo + hi) * 0.5;
        let radius = ((hi - lo).length() * 0.5).max(1e-6);
        let yfov = 40f32.to_radians();
        let dist = radius / (yfov * 0.5).sin();
        Camera::look_at(
            "auto",
            center + Vec3::new(0.0, 0.0, dist),
            center,
            Vec3::Y,
            yfov,
        )
    }
}

/// The bounds `(min, max)` of a mesh's vertices, `None` without any.
pub fn mesh_bounds(m: &Mesh) -> Option<(Vec3, Vec3)> {
    let lo = m.positions.iter().fold(Vec3::INFINITY, |a, p| a.min(*p));
    let hi = m
        .positions
        .iter()
        .fold(Vec3::NEG_INFINITY, |a, p| a.max(*p));
    (lo.x <= hi.x).then_some((lo, hi))
}

/// The box that holds box `(lo, hi)` after `xf` (Arvo's method: exact for the box's corners
/// up to rounding, which the caller pads for where it matters).
pub fn transform_box(xf: &Affine3A, lo: Vec3, hi: Vec3) -> (Vec3, Vec3) {
    let c = xf.transform_point3((lo + hi) * 0.5);
    let h = (hi - lo) * 0.5;
    let m = glam::Mat3::from(xf.matrix3);
    let r = m.x_axis.abs() * h.x + m.y_axis.abs() * h.y + m.z_axis.abs() * h.z;
    (c - r, c + r)
}

/// How to read light intensities in the file.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LightUnits {
    /// glTF as specified: candela and lux; divided by 683 lm/W.
    #[default]
    Photometric,
    /// The numbers are already W/sr and W/m².
    Radiometric,
}

/// Options every loader honours.
#[derive(Clone, Debug)]
pub struct LoadOptions {
    /// glTF: which scene of the file; `None` = the default scene (or scene 0).
    pub scene_index: Option<usize>,
    pub light_units: LightUnits,
    /// Detect meshes that are spheres and replace them by analytic spheres.
    pub auto_spheres: bool,
    /// The energy treatment of every rough (GGX) material.
    pub ggx: GgxMode,
    /// OBJ: emitters emit from both faces (default: the front face, by winding).
    pub two_sided_emitters: bool,
}

impl Default for LoadOptions {
    fn default() -> Self {
        LoadOptions {
            scene_index: None,
            light_units: LightUnits::Photometric,
            auto_spheres: true,
            ggx: GgxMode::default(),
            two_sided_emitters: false,
        }
    }
}

/// Loads a scene file, choosing the loader by extension (`.gltf`, `.glb`, `.obj`).
pub fn load(path: &std::path::Path, opts: &LoadOptions) -> crate::Result<Scene> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .unwrap_or_default();
    match ext.as_str() {
        "gltf" | "glb" => gltf::load(path, opts),
        "obj" => obj::load(path, opts),
        _ => Err(crate::Error::bad(
            path,
            "file name",
            "unknown scene format (expected .gltf, .glb or .obj)",
        )),
    }
}
