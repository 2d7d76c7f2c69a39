//! Scene-building helpers shared by `tests/stability.rs` and `examples/stability_charts.rs`
//! (both include this file with `#[path]`): quads, boxes, UV-sphere meshes, spheres modelled
//! analytically or as triangles, and a builder that leaves sphere detection off.

#![allow(dead_code)]

use std::sync::Arc;

use glam::{DMat4, DVec3};
use snell::scene::builder::{LocalMesh, SphereHint};
use snell::scene::spheres::uv_sphere;
use snell::scene::{LoadOptions, SceneBuilder};

/// The quad `c`, `c+u`, `c+u+v`, `c+v`, front face along u×v, flat-shaded.
pub fn quad(c: [f64; 3], u: [f64; 3], v: [f64; 3], material: u32) -> Arc<LocalMesh> {
    let (c, u, v) = (DVec3::from(c), DVec3::from(u), DVec3::from(v));
    Arc::new(LocalMesh {
        name: "quad".into(),
        positions: [c, c + u, c + u + v, c + v]
            .iter()
            .map(|p| p.as_vec3())
            .collect(),
        normals: vec![],
        uvs: vec![],
        indices: vec![[0, 1, 2], [0, 2, 3]],
        material,
    })
}

/// A closed axis-aligned box with outward faces (`inward` flips them, for enclosures).
pub fn cuboid(lo: DVec3, hi: DVec3, material: u32, inward: bool) -> Arc<LocalMesh> {
    let p = |i: u32| {
        DVec3::new(
            if i & 1 == 0 { lo.x } else { hi.x },
            if i & 2 == 0 { lo.y } else { hi.y },
            if i & 4 == 0 { lo.z } else { hi.z },
        )
        .as_vec3()
    };
    let faces = [
        [0, 4, 6, 2],
        [1, 3, 7, 5],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 2, 3, 1],
        [4, 5, 7, 6],
    ];
    let mut indices = vec![];
    for f in faces {
        if inward {
            indices.push([f[0], f[2], f[1]]);
            indices.push([f[0], f[3], f[2]]);
        } else {
            indices.push([f[0], f[1], f[2]]);
            indices.push([f[0], f[2], f[3]]);
        }
    }
    Arc::new(LocalMesh {
        name: "box".into(),
        positions: (0..8).map(p).collect(),
        normals: vec![],
        uvs: vec![],
        indices,
        material,
    })
}

/// A smooth UV sphere mesh (radial vertex normals) centred at the local origin.
pub fn uv_mesh(radius: f64, segments: u32, rings: u32, material: u32) -> Arc<LocalMesh> {
    let (p, n, indices) = uv_sphere(DVec3::ZERO, radius, segments, rings);
    Arc::new(LocalMesh {
        name: format!("uv{segments}x{rings}"),
        positions: p.iter().map(|q| q.as_vec3()).collect(),
        normals: n.iter().map(|q| q.as_vec3()).collect(),
        uvs: vec![],
        indices,
        material,
    })
}

/// How the room's (and other scenes') spheres are modelled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SphereModel {
    /// Tagged meshes that the builder replaces by analytic spheres (what glTF files with
    /// `extras.sphere` give).
    Analytic,
    /// Smooth-shaded UV meshes, `segments × rings`, kept as triangles.
    Mesh(u32, u32),
}

/// Adds a sphere of `radius` at `centre` (local to `xf`) modelled as `model`.
pub fn add_sphere(
    b: &mut SceneBuilder,
    model: SphereModel,
    xf: DMat4,
    centre: DVec3,
    radius: f64,
    material: u32,
) {
    let place = xf * DMat4::from_translation(centre);
    match model {
        SphereModel::Analytic => b.add_mesh(
            uv_mesh(radius, 32, 16, material),
            place,
            "sphere",
            SphereHint::Tagged,
        ),
        SphereModel::Mesh(s, r) => b.add_mesh(
            uv_mesh(radius, s, r, material),
            place,
            "sphere",
            SphereHint::Detect,
        ),
    }
}

/// A builder that never turns untagged meshes into spheres.
pub fn builder() -> SceneBuilder {
    SceneBuilder::new(
        "stability",
        &LoadOptions {
            auto_spheres: false,
            ..LoadOptions::default()
        },
    )
}
