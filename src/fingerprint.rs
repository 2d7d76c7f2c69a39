//! Fingerprints of what a render shows, written to the EXR header (`snell.camera`,
//! `snell.scene`) so that `snell merge` can refuse parts of different renders.
//!
//! They hash the resolved scene and camera rather than the file named on the command line:
//! farm machines mount the scene under different paths, and the image also depends on the
//! `.bin`, `.mtl` and images beside it and on the flags that change the scene (`--scene`,
//! `--point-light`, `--background`, `--light-units`, `--no-auto-spheres`). The hash is our own
//! (not `std`'s `DefaultHasher`, whose output may change between Rust releases), over the f32
//! bits in a fixed order, so every build of the same snell on every platform agrees.

use glam::Vec3;

use crate::scene::{Alpha, Bsdf, Camera, Coat, Light, Scene, TextureRef};

/// A 64-bit streaming hash over integer words (the FxHash step, with a final avalanche).
/// Not cryptographic: it guards against mistakes, not against forged files.
struct Hasher(u64);

impl Hasher {
    const K: u64 = 0x517c_c1b7_2722_0a95;

    fn new(domain: &str) -> Self {
        let mut h = Hasher(0);
        h.str(domain);
        h
    }

    #[inline]
    fn u64(&mut self, x: u64) {
        self.0 = (self.0.rotate_left(5) ^ x).wrapping_mul(Self::K);
    }

    fn coat(&mut self, c: Coat) {
        self.f32(c.weight);
        self.f32(c.roughness);
    }

    #[inline]
    fn u32(&mut self, x: u32) {
        self.u64(x as u64);
    }

    #[inline]
    fn f32(&mut self, x: f32) {
        self.u32(x.to_bits());
    }

    #[inline]
    fn vec3(&mut self, v: Vec3) {
        self.f32(v.x);
        self.f32(v.y);
        self.f32(v.z);
    }

    /// A variant's tag, then its vectors.
    fn tagged(&mut self, tag: u32, vs: &[Vec3]) {
        self.u32(tag);
        for v in vs {
            self.vec3(*v);
        }
    }

    /// A length prefix, so that consecutive lists cannot trade elements unnoticed.
    fn len(&mut self, n: usize) {
        self.u64(n as u64);
    }

    fn str(&mut self, s: &str) {
        self.len(s.len());
        for b in s.bytes() {
            self.u32(b as u32);
        }
    }

    fn texture_ref(&mut self, t: &Option<TextureRef>) {
        match t {
            None => self.u32(0),
            Some(t) => {
                self.u32(1);
                self.u32(t.texture);
                for w in t.wrap {
                    self.u32(w as u32);
                }
                self.u32(t.filter as u32);
                self.vec3(t.transform[0]);
                self.vec3(t.transform[1]);
            }
        }
    }

    /// splitmix64's finaliser: every input bit reaches every output bit.
    fn finish(&self) -> u64 {
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
}

/// The fingerprint of everything in `scene` that the image depends on: geometry, materials,
/// textures, lights, environment, film transparency and the world offset. Names, notes and warnings are left
/// out; so are the file's cameras (the camera rendered has [`camera`]).
pub fn scene(scene: &Scene) -> u64 {
    let mut h = Hasher::new("snell.scene 1");
    let o = scene.world_offset;
    for c in [o.x, o.y, o.z] {
        h.u64(c.to_bits());
    }
    match &scene.environment {
        crate::scene::Environment::Constant(c) => h.vec3(*c),
        crate::scene::Environment::Map(m) => {
            h.u32(m.width);
            h.u32(m.height);
            h.f32(m.strength);
            h.f32(m.rotation);
            for t in &m.texels {
                h.vec3(*t);
            }
        }
    }
    // Only when set, so that every other scene keeps the fingerprint it had before the flag.
    if scene.film_transparent {
        h.str("film transparent");
    }
    h.len(scene.meshes.len());
    for m in &scene.meshes {
        mesh(&mut h, m);
    }
    // Only when there are any, so that every other scene keeps its fingerprint.
    if !scene.instances.is_empty() {
        h.str("instances");
        h.len(scene.prototypes.len());
        for m in &scene.prototypes {
            mesh(&mut h, m);
        }
        h.len(scene.instances.len());
        for i in &scene.instances {
            h.u32(i.mesh);
            for c in i.to_world.to_cols_array() {
                h.f32(c);
            }
        }
    }
    h.len(scene.spheres.len());
    for s in &scene.spheres {
        h.vec3(s.center);
        h.f32(s.radius);
        h.u32(s.material);
    }
    h.len(scene.materials.len());
    for m in &scene.materials {
        match m.bsdf {
            Bsdf::Diffuse { albedo } => {
                h.u32(0);
                h.vec3(albedo);
            }
            Bsdf::Mirror { color } => {
                h.u32(1);
                h.vec3(color);
            }
            Bsdf::Dielectric { ior, tint } => {
                h.u32(2);
                h.f32(ior);
                h.vec3(tint);
            }
            Bsdf::Conductor(c) => {
                h.u32(3);
                h.vec3(c.f0);
                h.f32(c.roughness);
                h.u32(c.ggx as u32);
                h.coat(c.coat);
            }
            Bsdf::RoughDielectric(g) => {
                h.u32(4);
                h.f32(g.ior);
                h.vec3(g.tint);
                h.f32(g.roughness);
                h.u32(g.ggx as u32);
            }
            Bsdf::Layered(p) => {
                h.u32(5);
                h.vec3(p.base);
                h.f32(p.ior);
                h.f32(p.specular);
                h.vec3(p.specular_color);
                h.f32(p.roughness);
                h.u32(p.ggx as u32);
                h.coat(p.coat);
            }
        }
        h.vec3(m.emission);
        h.u32(m.double_sided as u32);
        h.u32(m.two_sided_emission as u32);
        // Coverage and absorption only when present, so that the fingerprints of scenes
        // without them stay what they were.
        match m.alpha {
            Alpha::Opaque => {}
            Alpha::Mask { factor, cutoff } => {
                h.u32(0xa1);
                h.f32(factor);
                h.f32(cutoff);
            }
            Alpha::Blend { factor } => {
                h.u32(0xa2);
                h.f32(factor);
            }
            Alpha::Light => h.u32(0xa3),
        }
        if m.absorption != Vec3::ZERO {
            h.u32(0xab);
            h.vec3(m.absorption);
        }
        for (slot, r, channel) in m.textures.slots() {
            for b in slot.bytes() {
                h.u32(b as u32);
            }
            h.texture_ref(&Some(r));
            h.u32(channel.map_or(4, |c| c as u32));
        }
        for n in [m.textures.normal, m.textures.coat_normal] {
            h.f32(n.map_or(0.0, |n| n.scale));
        }
        match m.pbr {
            None => h.u32(0),
            Some(p) => {
                h.u32(1);
                h.vec3(p.base);
                for v in [p.metallic, p.roughness, p.ior, p.transmission, p.specular] {
                    h.f32(v);
                }
                h.vec3(p.specular_color);
                h.f32(p.coat.weight);
                h.f32(p.coat.roughness);
                h.u32(p.ggx as u32);
            }
        }
    }
    h.len(scene.textures.len());
    for t in &scene.textures {
        h.u32(t.width);
        h.u32(t.height);
        h.u32(t.encoding as u32);
        h.len(t.texels.len());
        for v in t.texels.iter() {
            h.vec3(v);
        }
    }
    h.len(scene.lights.len());
    for l in &scene.lights {
        match *l {
            Light::Point {
                position,
                intensity,
            } => h.tagged(0, &[position, intensity]),
            Light::Spot(s) => {
                h.tagged(1, &[s.position, s.direction, s.intensity]);
                h.f32(s.inner);
                h.f32(s.outer);
            }
            Light::Directional {
                direction,
                irradiance,
            } => h.tagged(2, &[direction, irradiance]),
        }
    }
    h.finish()
}

/// Hashes one mesh's geometry and material.
fn mesh(h: &mut Hasher, m: &crate::scene::Mesh) {
    h.u32(m.material);
    for list in [&m.positions, &m.normals] {
        h.len(list.len());
        for v in list {
            h.vec3(*v);
        }
    }
    h.len(m.uvs.len());
    for uv in &m.uvs {
        h.f32(uv.x);
        h.f32(uv.y);
    }
    h.len(m.indices.len());
    for t in &m.indices {
        h.u64(t[0] as u64 | (t[1] as u64) << 32);
        h.u32(t[2]);
    }
}

/// The fingerprint of the camera's view: position, orientation and field of view (its name
/// and the file's aspect ratio do not change the image of a given size).
pub fn camera(camera: &Camera) -> u64 {
    let mut h = Hasher::new("snell.camera 1");
    h.vec3(camera.position);
    h.vec3(camera.forward);
    h.vec3(camera.up);
    h.f32(camera.yfov);
    h.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hash_is_fixed() {
        // A change here changes every header: parts from before and after would not merge.
        let cam = Camera::look_at("c", Vec3::ZERO, Vec3::Z, Vec3::Y, 1.0).unwrap();
        assert_eq!(camera(&cam), camera(&cam.clone()));
        assert_eq!(format!("{:016x}", camera(&cam)), "2b611c7bfa0676bf");
        let mut moved = cam.clone();
        moved.position.x = 1e-7;
        assert_ne!(camera(&moved), camera(&cam));
    }

    /// Every light and every scattering model, pinned: a change in how they are hashed
    /// changes every header.
    #[test]
    fn the_scene_hash_is_fixed() {
        use crate::scene::{Coat, GgxMode, Material, Metal, NonMetal, RoughGlass, SpotLight};
        let bsdfs = [
            Bsdf::Diffuse {
                albedo: Vec3::new(0.1, 0.2, 0.3),
            },
            Bsdf::Mirror { color: Vec3::ONE },
            Bsdf::Dielectric {
                ior: 1.5,
                tint: Vec3::ONE,
            },
            Bsdf::Conductor(Metal {
                f0: Vec3::splat(0.9),
                roughness: 0.3,
                ggx: GgxMode::Single,
                coat: Coat {
                    weight: 0.5,
                    roughness: 0.1,
                },
            }),
            Bsdf::RoughDielectric(RoughGlass {
                ior: 1.33,
                tint: Vec3::ONE,
                roughness: 0.2,
                ggx: GgxMode::Multiscatter,
            }),
            Bsdf::Layered(NonMetal {
                base: Vec3::splat(0.5),
                ior: 1.5,
                specular: 1.0,
                specular_color: Vec3::ONE,
                roughness: 0.5,
                ggx: GgxMode::Multiscatter,
                coat: Coat::NONE,
            }),
        ];
        let s = Scene {
            materials: bsdfs
                .iter()
                .map(|&bsdf| Material {
                    bsdf,
                    ..Material::default_grey()
                })
                .collect(),
            lights: vec![
                Light::Point {
                    position: Vec3::Y,
                    intensity: Vec3::ONE,
                },
                Light::Spot(SpotLight {
                    position: Vec3::X,
                    direction: -Vec3::Y,
                    intensity: Vec3::splat(2.0),
                    inner: 0.2,
                    outer: 0.4,
                }),
                Light::Directional {
                    direction: -Vec3::Z,
                    irradiance: Vec3::splat(3.0),
                },
            ],
            ..Default::default()
        };
        assert_eq!(format!("{:016x}", scene(&s)), "0f5555041cc1e2ec");
    }

    #[test]
    fn a_scene_change_changes_the_fingerprint() {
        let a = Scene {
            environment: crate::scene::Environment::Constant(Vec3::ONE),
            ..Default::default()
        };
        let mut b = a.clone();
        assert_eq!(scene(&a), scene(&b));
        b.environment = crate::scene::Environment::Constant(Vec3::new(1.0, 0.5, 1.0));
        assert_ne!(scene(&a), scene(&b));
        let mut c = a.clone();
        c.source = "elsewhere/room.gltf".into();
        assert_eq!(scene(&a), scene(&c), "the path is not part of the scene");
        c.lights.push(Light::Point {
            position: Vec3::ZERO,
            intensity: Vec3::ONE,
        });
        assert_ne!(scene(&a), scene(&c));
    }
}
