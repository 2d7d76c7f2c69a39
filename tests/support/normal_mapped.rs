//! Stability case 8's scene and measurement, shared by `tests/stability.rs` and
//! `examples/stability_charts.rs`: a plane with a strong normal map, and the fraction of view
//! rays at a grazing elevation whose shading normal is invalid, taken as it is or corrected.

use std::sync::Arc;

use glam::{DMat4, Vec2, Vec3};
use snell::accel::{Accel, Ray};
use snell::scene::builder::{LocalMesh, SphereHint};
use snell::scene::{LoadOptions, Material, Scene, SceneBuilder};

/// A 2 × 2 plane in y = 0 facing +y, u along +x, tangents along +x, with a strong normal map:
/// 32² texels of tangent-space normals tilted 60–80° in random azimuths (a rough bump pattern
/// at full strength).
pub fn normal_mapped_plane() -> Scene {
    let mut b = SceneBuilder::new("normal-mapped plane", &LoadOptions::default());
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut rnd = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 40) as f32 / (1u64 << 24) as f32
    };
    let texels: Vec<Vec3> = (0..32 * 32)
        .map(|_| {
            let tilt = (60.0 + 20.0 * rnd()).to_radians();
            let az = std::f32::consts::TAU * rnd();
            let n = Vec3::new(tilt.sin() * az.cos(), tilt.sin() * az.sin(), tilt.cos());
            (n + Vec3::ONE) * 0.5
        })
        .collect();
    let tex = b.add_texture(snell::scene::Texture {
        name: "bumps".into(),
        width: 32,
        height: 32,
        texels: texels.into(),
        encoding: snell::scene::texture::Encoding::Linear,
        average: Vec3::splat(0.5),
        alphas: None,
    });
    // The default material is a grey (0.8) two-sided Lambertian.
    let mut m = Material {
        name: "bumped".into(),
        ..Material::default_grey()
    };
    m.textures.normal = Some(snell::scene::NormalMap {
        r: snell::scene::TextureRef::new(tex),
        scale: 1.0,
    });
    let mat = b.add_material(m);
    b.add_mesh(
        Arc::new(LocalMesh {
            name: "plane".into(),
            positions: vec![
                Vec3::new(-1.0, 0.0, 1.0),
                Vec3::new(1.0, 0.0, 1.0),
                Vec3::new(1.0, 0.0, -1.0),
                Vec3::new(-1.0, 0.0, -1.0),
            ],
            normals: vec![Vec3::Y; 4],
            uvs: vec![
                Vec2::new(0.0, 1.0),
                Vec2::new(1.0, 1.0),
                Vec2::new(1.0, 0.0),
                Vec2::new(0.0, 0.0),
            ],
            tangents: vec![glam::Vec4::new(1.0, 0.0, 0.0, 1.0); 4],
            indices: vec![[0, 1, 2], [0, 2, 3]],
            material: mat,
        }),
        DMat4::IDENTITY,
        "plane",
        SphereHint::Detect,
    );
    b.finish().unwrap()
}

/// The fraction of view rays at elevation `elev_deg` over the normal-mapped plane whose
/// shading normal is invalid: facing away from the viewer (the BSDF is zero there: a black
/// pixel) or mirroring the view direction into the surface (folded back or leaking), for the
/// bent normal taken as it is (naive) and for snell's view-corrected normal.
pub fn invalid_normal_fractions(scene: &Scene, elev_deg: f32, rays: usize) -> (f64, f64) {
    use snell::integrator::{bent_normal, normal_mapped, Context, IntegratorKind};
    let accel = Accel::build(scene);
    let ctx = Context::new(&accel, IntegratorKind::Path, 4);
    let (mut naive, mut snell_bad, mut n_hits) = (0usize, 0usize, 0usize);
    let e = elev_deg.to_radians();
    for k in 0..rays {
        let a = std::f32::consts::TAU * (k as f32 + 0.5) / rays as f32;
        // Targets spread over the plane, each seen from its own azimuth at elevation e.
        let target = Vec3::new(
            0.9 * ((k * 7919) % 1000) as f32 / 1000.0 - 0.45,
            0.0,
            0.9 * ((k * 104_729) % 1000) as f32 / 1000.0 - 0.45,
        ) + scene_offset(scene);
        let wo = Vec3::new(e.cos() * a.cos(), e.sin(), e.cos() * a.sin());
        let ray = Ray::new(target + wo * 3.0, -wo);
        let Some(hit) = accel.intersect(&ray) else {
            continue;
        };
        n_hits += 1;
        let m = &scene.materials[hit.material as usize];
        let invalid = |n: Vec3| {
            let r = n * (2.0 * n.dot(wo)) - wo;
            n.dot(wo) <= 0.0 || r.dot(hit.ng) <= 0.0
        };
        let map = m
            .textures
            .normal
            .as_ref()
            .expect("the plane is normal-mapped");
        let raw = bent_normal(scene, map, &hit).expect("the plane is normal-mapped");
        naive += invalid(raw) as usize;
        let mut bent = hit;
        normal_mapped(&ctx, ctx.features, m, &mut bent, ray.d);
        let fixed = bent.ns;
        snell_bad += (invalid(fixed) || (fixed.length() - 1.0).abs() > 1e-5) as usize;
    }
    assert!(
        n_hits > rays * 9 / 10,
        "{n_hits} of {rays} rays hit the plane"
    );
    (
        naive as f64 / n_hits as f64,
        snell_bad as f64 / n_hits as f64,
    )
}

/// The builder re-centres the scene: the file's origin in scene coordinates.
fn scene_offset(scene: &Scene) -> Vec3 {
    (-scene.world_offset).as_vec3()
}
