//! Light transport: the Whitted and path integrators and what they share (scene queries, the
//! BSDF frame at a hit, the MIS weight). The BSDFs they sample are in [`crate::bsdf`], the
//! emitters in [`crate::light`].

pub mod path;
pub mod whitted;

use glam::Vec3;

use crate::accel::{Accel, Hit, Ray, RayOffset};
use crate::bsdf::Frame;
use crate::light::LightSet;
use crate::sampling::hash_ray;
use crate::sampling::Sampler;
use crate::scene::{Alpha, Bsdf, Material, Metal, NonMetal, NormalMap, RoughGlass, Scene};
use crate::simd::Isa;

/// Which light-transport algorithm to run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum IntegratorKind {
    /// Direct light at diffuse hits, delta BSDFs followed recursively (no indirect diffuse).
    Whitted,
    /// Unbiased path tracing with next-event estimation and MIS.
    #[default]
    Path,
}

impl IntegratorKind {
    /// The name on the command line and in the EXR header.
    pub fn name(self) -> &'static str {
        match self {
            IntegratorKind::Whitted => "whitted",
            IntegratorKind::Path => "path",
        }
    }

    /// The default `--max-depth` of this integrator.
    pub fn default_max_depth(self) -> u32 {
        match self {
            IntegratorKind::Whitted => 8,
            IntegratorKind::Path => 16,
        }
    }
}

/// What one camera sample returns: radiance plus the first-hit data compositors want.
#[derive(Clone, Copy, Debug, Default)]
pub struct SampleResult {
    pub radiance: Vec3,
    /// 1 if the camera ray hit geometry.
    pub alpha: f32,
    /// Albedo of the first hit's material (0 on a miss).
    pub albedo: Vec3,
    /// World-space shading normal at the first hit (0 on a miss).
    pub normal: Vec3,
    /// Distance from the camera to the first hit (∞ on a miss).
    pub depth: f32,
    /// The first hit's primitive (`None` on a miss) and material, for Cryptomatte.
    pub prim: Option<crate::accel::PrimRef>,
    pub material: u32,
}

/// One camera sample's light split as Cycles' light-path passes (`docs/output.md`): the
/// sample's radiance is `emit + env + Σ (direct + indirect)` over the lobes, to float rounding.
#[derive(Clone, Copy, Debug, Default)]
pub struct LightPaths {
    /// Emission seen directly (a surface's, a light's surface's).
    pub emit: Vec3,
    /// The environment seen directly.
    pub env: Vec3,
    /// Light after exactly one scattering event, by the lobe of that event
    /// ([`bsdf::DIFFUSE`](crate::bsdf::DIFFUSE), `GLOSSY`, `TRANSMISSION`).
    pub direct: [Vec3; 3],
    /// Light after more than one, by the lobe of the first.
    pub indirect: [Vec3; 3],
    /// The colour of each lobe at the first scattering event ([`crate::bsdf::lobe_colors`]),
    /// times what reached it (coverage, absorption).
    pub color: [Vec3; 3],
}

/// Everything an integrator reads while tracing.
pub struct Context<'a> {
    pub accel: &'a Accel<'a>,
    pub scene: &'a Scene,
    pub kind: IntegratorKind,
    /// Whitted: specular bounces; path: Mitsuba's `max_depth` (path segments; 1 = only
    /// directly visible emitters).
    pub max_depth: u32,
    /// Path depth from which Russian roulette starts (Mitsuba's `rr_depth`).
    pub rr_depth: u32,
    pub offset: RayOffset,
    /// All emitters (path tracer NEE).
    pub lights: LightSet,
    /// Only area emitters (Whitted handles punctual lights deterministically).
    pub area_lights: LightSet,
    /// What beyond opaque, untextured surfaces under a black sky the scene has.
    pub features: Features,
}

/// The features of a scene that cost the integrators a check at every hit: each is set when
/// some material (or the environment) has it, and only then does the check's work run. The
/// per-hit functions take them as an argument, which the path loop's copy for scenes that have
/// none passes as the constant [`Features::NONE`], so that its checks fold away.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Features {
    /// Some material is partly transparent (`Alpha::Mask`, `Alpha::Blend`): only then do
    /// queries test what they hit for coverage.
    pub alpha: bool,
    /// Some material is a light's surface (`Alpha::Light`): only then do the integrators
    /// look for them at hits, and shadow rays pass them.
    pub light_surfaces: bool,
    /// Some material absorbs inside (`Material::absorption`): only then do paths track the
    /// medium they travel in.
    pub media: bool,
    /// Some material has a normal map.
    pub normal_maps: bool,
    /// Some material's BSDF varies over its surface (a texture or PBR factors mapped per hit:
    /// [`Scene::bsdf_at`]).
    pub textured: bool,
    /// The environment is not black.
    pub environment: bool,
}

impl Features {
    /// A scene of opaque, untextured, non-absorbing materials under a black sky.
    pub const NONE: Features = Features {
        alpha: false,
        light_surfaces: false,
        media: false,
        normal_maps: false,
        textured: false,
        environment: false,
    };

    /// What `scene` has.
    pub fn of(scene: &Scene) -> Features {
        let any = |f: fn(&Material) -> bool| scene.materials.iter().any(f);
        Features {
            alpha: any(|m| matches!(m.alpha, Alpha::Mask { .. } | Alpha::Blend { .. })),
            light_surfaces: any(|m| m.alpha == Alpha::Light),
            media: any(|m| m.absorption != Vec3::ZERO),
            normal_maps: any(|m| m.textures.normal.is_some() || m.textures.coat_normal.is_some()),
            textured: any(|m| m.pbr.is_some() || m.textures.base_color.is_some()),
            environment: !scene.environment.is_black(),
        }
    }
}

/// The most partly covered surfaces one query passes before it takes the next as opaque
/// (a bound on the work of pathological stacks of cut-outs).
const MAX_ALPHA_LAYERS: u32 = 256;

impl<'a> Context<'a> {
    /// A context for `accel`'s scene.
    pub fn new(accel: &'a Accel<'a>, kind: IntegratorKind, max_depth: u32) -> Self {
        let scene = accel.scene();
        Context {
            accel,
            scene,
            kind,
            max_depth,
            rr_depth: 5,
            offset: RayOffset::ErrorBounds,
            lights: LightSet::new(scene, true),
            area_lights: LightSet::new(scene, false),
            features: Features::of(scene),
        }
    }

    /// Radiance along the camera ray, computing in the lanes of `I` (the dispatch copy's).
    #[inline(always)]
    pub fn sample<I: Isa>(&self, ray: Ray, sampler: &mut Sampler) -> SampleResult {
        match self.kind {
            // Whitted too, for the same reason.
            IntegratorKind::Whitted if self.features == Features::NONE => {
                whitted::sample::<I>(self, Features::NONE, ray, sampler)
            }
            IntegratorKind::Whitted => whitted::sample::<I>(self, self.features, ray, sampler),
            // The path loop is compiled twice: for scenes without any of the features, with
            // their checks folded away (they cost the emissive room 2.6 % of its instructions
            // and the point-lit room 2.7 %: callgrind on `snell render models/room-emissive.gltf
            // --width 96 --height 96 --spp 32 --threads 1 --max-depth 8`), and for the rest.
            IntegratorKind::Path if self.features == Features::NONE => path::sample::<I, false>(
                self,
                Features::NONE,
                ray,
                sampler,
                &mut LightPaths::default(),
            ),
            IntegratorKind::Path => path::sample::<I, false>(
                self,
                self.features,
                ray,
                sampler,
                &mut LightPaths::default(),
            ),
        }
    }

    /// [`Context::sample`] that also splits the radiance into `paths` (the path integrator
    /// only: [`IntegratorKind::Whitted`] has no indirect light to split). A copy of the path
    /// loop of its own, so that renders without the passes pay nothing for them.
    #[inline(always)]
    pub fn sample_light_paths<I: Isa>(
        &self,
        ray: Ray,
        sampler: &mut Sampler,
        paths: &mut LightPaths,
    ) -> SampleResult {
        path::sample::<I, true>(self, self.features, ray, sampler, paths)
    }

    /// The closest hit along `ray` of a surface that is there: partly covered surfaces are
    /// passed with probability 1 − alpha.
    #[inline(always)]
    pub(crate) fn intersect<I: Isa>(&self, feat: Features, ray: &Ray) -> Option<Hit> {
        let mut hit = self.accel.intersect_in::<I>(ray)?;
        if feat.alpha && !self.pass_uncovered::<I>(ray, &mut hit) {
            return None;
        }
        Some(hit)
    }

    /// Whether `hit`, found along `ray`, is a surface the ray stops at. Camera and
    /// BSDF-sampled rays stop at a light's surface (`Alpha::Light`) to collect its emission
    /// (the integrators then send them on); shadow rays pass it.
    #[inline]
    fn stops(&self, ray: &Ray, hit: &Hit, shadow: bool) -> bool {
        let m = self.material(hit);
        if m.alpha == Alpha::Light {
            return !shadow;
        }
        let a = self.scene.opacity_at(m, hit.uv);
        a >= 1.0 || (a > 0.0 && hash_ray(ray.o, ray.d) < a)
    }

    /// Whether `hit` is on a light's surface (`Alpha::Light`), which the integrators pass
    /// after adding its emission.
    #[inline(always)]
    pub(crate) fn is_light_surface(&self, feat: Features, hit: &Hit) -> bool {
        feat.light_surfaces && self.material(hit).alpha == Alpha::Light
    }

    /// [`Context::intersect`] in a scene with partly covered surfaces: moves `hit`, the first
    /// surface along `ray`, on past those that `ray` passes; false if it then leaves the scene.
    /// Out of line, so that opaque scenes' loop keeps only the branch (inlined, it cost them
    /// 5 % more instructions: callgrind on the emissive room).
    #[inline(never)]
    fn pass_uncovered<I: Isa>(&self, ray: &Ray, hit: &mut Hit) -> bool {
        let mut ray = *ray;
        let mut travelled = 0.0;
        for _ in 0..MAX_ALPHA_LAYERS {
            if self.stops(&ray, hit, false) {
                break;
            }
            travelled += hit.t;
            let tmax = ray.tmax - hit.t;
            ray = Ray {
                tmax,
                ..hit.spawn(ray.d, self.offset)
            };
            match self.accel.intersect_in::<I>(&ray) {
                Some(h) => *hit = h,
                None => return false,
            }
        }
        hit.t += travelled;
        true
    }

    #[inline]
    pub(crate) fn material(&self, hit: &Hit) -> &Material {
        &self.scene.materials[hit.material as usize]
    }

    /// [`Scene::bsdf_at`], which is `m.bsdf` in a scene without textured models.
    #[inline(always)]
    pub(crate) fn bsdf_at(&self, feat: Features, m: &Material, uv: glam::Vec2) -> Bsdf {
        if feat.textured {
            self.scene.bsdf_at(m, uv)
        } else {
            m.bsdf
        }
    }

    /// Whether a shadow ray from `hit` towards the light sample (point `target`, or direction
    /// `wi` alone for a distant light; `wi` is the unit direction from `hit.p`) reaches it.
    /// (Always inlined, so that it is part of each copy of the render loop, see `crate::simd`.)
    #[inline(always)]
    pub(crate) fn visible<I: Isa>(
        &self,
        feat: Features,
        hit: &Hit,
        target: Option<Vec3>,
        wi: Vec3,
    ) -> bool {
        if feat.alpha {
            return self.visible_covered::<I>(hit, target, wi);
        }
        let ray = match target {
            Some(q) => match hit.spawn_towards(q, wi, self.offset) {
                Some(ray) => ray,
                None => return false,
            },
            None => hit.spawn(wi, self.offset),
        };
        if feat.light_surfaces {
            !self.accel.occluded_past_lights_in::<I>(&ray)
        } else {
            !self.accel.occluded_in::<I>(&ray)
        }
    }

    /// [`Context::visible`] in a scene with partly covered surfaces: the shadow ray passes
    /// them as camera rays do. Out of line as [`Context::pass_uncovered`].
    #[inline(never)]
    fn visible_covered<I: Isa>(&self, hit: &Hit, target: Option<Vec3>, wi: Vec3) -> bool {
        let mut ray = match target {
            Some(q) => match hit.spawn_towards(q, wi, self.offset) {
                Some(ray) => ray,
                None => return false,
            },
            None => hit.spawn(wi, self.offset),
        };
        for _ in 0..MAX_ALPHA_LAYERS {
            let Some(h) = self.accel.intersect_in::<I>(&ray) else {
                return true;
            };
            if self.stops(&ray, &h, true) {
                return false;
            }
            ray = match target {
                Some(q) => match h.spawn_towards(q, ray.d, self.offset) {
                    Some(r) => r,
                    None => return true,
                },
                None => h.spawn(ray.d, self.offset),
            };
        }
        false
    }
}

/// `hit` with its shading normal bent by the material's normal map, for a ray travelling
/// along `d`, and the clear coat's own bent normal if it has one: the one call the integrators
/// make per hit, right after looking up the material, so that the BSDF frame, the light
/// samples and the first-hit normal all see the bent normal. Without a normal texture it is
/// one branch and leaves `hit` unchanged.
///
/// Bent normals are made valid for the view ([`crate::bsdf::valid_normal`]: Cycles' rule),
/// so a strong map at grazing angles neither turns pixels black nor leaks light.
///
/// `hit` is bent in place rather than passed through by value: moving the 100-byte `Hit` in
/// and out cost scenes without normal maps 3 % of their instructions (callgrind on `snell
/// render models/room-emissive.gltf --width 96 --height 96 --spp 32 --threads 1 --max-depth 8`).
#[inline(always)]
pub fn normal_mapped(
    ctx: &Context,
    feat: Features,
    m: &Material,
    hit: &mut Hit,
    d: Vec3,
) -> Option<Vec3> {
    if feat.normal_maps && (m.textures.normal.is_some() || m.textures.coat_normal.is_some()) {
        bend(ctx.scene, m, hit, d)
    } else {
        None
    }
}

/// [`normal_mapped`]'s work, out of line: the render loop keeps only the branch on a flag of
/// the scene's.
#[inline(never)]
fn bend(scene: &Scene, m: &Material, hit: &mut Hit, d: Vec3) -> Option<Vec3> {
    // Correct on the incident side, as the BSDF frame will see it, and store it on ng's side
    // again (`Hit::ns`'s convention; `frame` turns both towards the ray).
    let (s, ng) = (if hit.front { 1.0 } else { -1.0 }, hit.ng);
    let valid = |n: Vec3| crate::bsdf::valid_normal(n * s, ng * s, -d) * s;
    // Both maps bend the interpolated normal.
    let coat = m.textures.coat_normal.as_ref();
    let nc = coat.and_then(|map| bent_normal(scene, map, hit)).map(valid);
    if let Some(n) = m
        .textures
        .normal
        .as_ref()
        .and_then(|map| bent_normal(scene, map, hit))
    {
        hit.ns = valid(n);
    }
    nc
}

/// The normal map's shading normal at `hit`, taken as it is (on `hit.ns`'s side of the
/// surface, before it is made valid for a view): `None` when the material has no normal texture
/// or the mesh no tangents (a sphere, a mesh without texture coordinates).
///
/// glTF's tangent space: texel rgb → (2·rgb − 1), x and y times `normalTexture.scale`, in the
/// frame (tangent, bitangent, normal) with the tangent along +u and bitangent =
/// w · normal × tangent. The tangent is interpolated like the normal and made orthogonal to
/// the interpolated normal (Gram–Schmidt), as MikkTSpace's bakers expect.
pub fn bent_normal(scene: &Scene, map: &NormalMap, hit: &Hit) -> Option<Vec3> {
    if hit.prim.mesh == crate::accel::PrimRef::SPHERE {
        return None;
    }
    let (mesh, place) = if hit.prim.in_instance() {
        let inst = &scene.instances[hit.prim.instance as usize];
        (
            &scene.prototypes[hit.prim.mesh as usize],
            Some(inst.to_world),
        )
    } else {
        (&scene.meshes[hit.prim.mesh as usize], None)
    };
    if mesh.tangents.is_empty() {
        return None;
    }
    let idx = mesh.indices[hit.prim.index as usize];
    let b = [1.0 - hit.bary.x - hit.bary.y, hit.bary.x, hit.bary.y];
    let tg = idx.map(|i| mesh.tangents[i as usize]);
    let t4 = tg[0] * b[0] + tg[1] * b[1] + tg[2] * b[2];
    // An instance's tangent is placed as a surface direction; a mirroring placement turns
    // the bitangent's sign (as the builder does for baked meshes).
    let (tv, sign) = match place {
        Some(xf) if xf.matrix3.determinant() < 0.0 => (xf.transform_vector3(t4.truncate()), -t4.w),
        Some(xf) => (xf.transform_vector3(t4.truncate()), t4.w),
        None => (t4.truncate(), t4.w),
    };
    let n = hit.ns;
    let t = (tv - n * n.dot(tv)).try_normalize()?;
    let w = if sign < 0.0 { -1.0 } else { 1.0 };
    let bt = n.cross(t) * w;
    let c = scene.textures[map.r.texture as usize].sample(&map.r, hit.uv) * 2.0 - Vec3::ONE;
    let k = map.scale;
    (t * (c.x * k) + bt * (c.y * k) + n * c.z).try_normalize()
}

/// The BSDF frame at `hit` for a ray travelling along `d`: both normals turned towards the
/// ray, so that inside an object the normal is flipped.
#[inline]
pub(crate) fn frame(hit: &Hit, d: Vec3, coat_normal: Option<Vec3>) -> Frame {
    let s = if hit.front { 1.0 } else { -1.0 };
    let f = Frame::new(-d, hit.ns * s, hit.ng * s, hit.front);
    match coat_normal {
        None => f,
        Some(n) => Frame { nc: n * s, ..f },
    }
}

/// Whether the surface scatters light from this side: one-sided materials are black from the
/// back (Mitsuba's convention without `twosided`); dielectrics are two-sided by nature.
#[inline]
pub(crate) fn scatters_from(m: &Material, front: bool) -> bool {
    front || m.double_sided || m.bsdf.transmits()
}

/// The albedo a compositor's albedo layer shows for a material.
pub(crate) fn albedo_of(b: &Bsdf) -> Vec3 {
    match *b {
        Bsdf::Diffuse { albedo } => albedo,
        Bsdf::Mirror { color } => color,
        Bsdf::Dielectric { tint, .. } | Bsdf::RoughDielectric(RoughGlass { tint, .. }) => tint,
        Bsdf::Conductor(Metal { f0, .. }) => f0,
        Bsdf::Layered(NonMetal { base, .. }) => base,
    }
}

/// Fills the first-hit fields of a sample.
#[inline]
pub(crate) fn first_hit(res: &mut SampleResult, hit: &Hit, b: &Bsdf) {
    res.alpha = 1.0;
    res.albedo = albedo_of(b);
    res.normal = hit.ns;
    res.depth = hit.t;
    res.prim = Some(hit.prim);
    res.material = hit.material;
}

/// Power heuristic (β = 2), as Mitsuba's path tracer.
#[inline]
pub(crate) fn mis(a: f32, b: f32) -> f32 {
    let (a2, b2) = (a * a, b * b);
    if a2 + b2 > 0.0 {
        a2 / (a2 + b2)
    } else {
        0.0
    }
}
