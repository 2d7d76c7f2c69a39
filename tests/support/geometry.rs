//! Scene-building helpers shared by `tests/stability.rs`, `tests/environment.rs`,
//! `tests/mitsuba.rs` and `examples/stability_charts.rs` (each includes this file with
//! `#[path]`): quads, boxes, UV-sphere meshes, icospheres, mesh welding and closure checks, ray
//! targets, spheres modelled analytically or as triangles, and a builder that leaves sphere
//! detection off.

#![allow(dead_code)]

use std::collections::HashMap;
use std::sync::Arc;

use glam::{DMat4, DVec3, Vec3};
use snell::scene::builder::{LocalMesh, SphereHint};
use snell::scene::spheres::uv_sphere;
use snell::scene::{LoadOptions, Material, Mesh, Scene, SceneBuilder};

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
        tangents: Vec::new(),
        indices: vec![[0, 1, 2], [0, 2, 3]],
        material,
    })
}

/// A closed axis-aligned box with outward faces (`inward` flips them, for enclosures).
pub fn cuboid(lo: DVec3, hi: DVec3, material: u32, inward: bool) -> Arc<LocalMesh> {
    let mut m = snell::scene::Mesh::cuboid(lo.as_vec3(), hi.as_vec3(), material);
    if inward {
        for t in &mut m.indices {
            t.swap(1, 2);
        }
    }
    Arc::new(m)
}

/// A smooth UV sphere mesh (radial vertex normals) centred at the local origin.
pub fn uv_mesh(radius: f64, segments: u32, rings: u32, material: u32) -> Arc<LocalMesh> {
    let (p, n, indices) = uv_sphere(DVec3::ZERO, radius, segments, rings);
    Arc::new(LocalMesh {
        name: format!("uv{segments}x{rings}"),
        positions: p.iter().map(|q| q.as_vec3()).collect(),
        normals: n.iter().map(|q| q.as_vec3()).collect(),
        uvs: vec![],
        tangents: Vec::new(),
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

/// An icosphere: the icosahedron subdivided `levels` times, vertices pushed onto the sphere.
/// Every edge is shared by exactly two triangles and shared vertices are one index.
pub fn icosphere(levels: u32) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut p: Vec<DVec3> = [
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ]
    .iter()
    .map(|v| DVec3::from(*v).normalize())
    .collect();
    let mut f: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..levels {
        let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
        let mut next = Vec::with_capacity(f.len() * 4);
        for tri in &f {
            let mut m = [0u32; 3];
            for k in 0..3 {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                let key = (a.min(b), a.max(b));
                m[k] = *mid.entry(key).or_insert_with(|| {
                    p.push(((p[a as usize] + p[b as usize]) * 0.5).normalize());
                    (p.len() - 1) as u32
                });
            }
            next.push([tri[0], m[0], m[2]]);
            next.push([tri[1], m[1], m[0]]);
            next.push([tri[2], m[2], m[1]]);
            next.push(m);
        }
        f = next;
    }
    (p, f)
}

/// Merges vertices that coincide within `tol` (the UV sphere's seam and poles are computed
/// twice and differ in the last bits) and drops triangles that collapse.
pub fn weld(p: &[DVec3], f: &[[u32; 3]], tol: f64) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mut map: HashMap<[i64; 3], u32> = HashMap::new();
    let mut out = Vec::new();
    let ids: Vec<u32> = p
        .iter()
        .map(|q| {
            let k = (*q / tol).round();
            *map.entry([k.x as i64, k.y as i64, k.z as i64])
                .or_insert_with(|| {
                    out.push(*q);
                    (out.len() - 1) as u32
                })
        })
        .collect();
    let tris = f
        .iter()
        .map(|t| t.map(|i| ids[i as usize]))
        .filter(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
        .collect();
    (out, tris)
}

/// Whether every undirected edge is used by exactly two triangles, counting vertices by
/// their exact f32 position (so bit-identical duplicates count as one).
pub fn is_closed(p: &[Vec3], f: &[[u32; 3]]) -> bool {
    let mut id: HashMap<[u32; 3], u32> = HashMap::new();
    let ids: Vec<u32> = p
        .iter()
        .map(|q| {
            let n = id.len() as u32;
            *id.entry(q.to_array().map(f32::to_bits)).or_insert(n)
        })
        .collect();
    let mut edges: HashMap<(u32, u32), u32> = HashMap::new();
    for t in f {
        let v = t.map(|i| ids[i as usize]);
        for k in 0..3 {
            let (a, b) = (v[k], v[(k + 1) % 3]);
            *edges.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    !edges.is_empty() && edges.values().all(|&n| n == 2)
}

/// A scene holding one mesh given directly in f32 world coordinates (no re-centring), so that
/// meshes far from the origin keep their coarse f32 coordinates.
pub fn raw_scene(p: Vec<Vec3>, f: Vec<[u32; 3]>) -> Scene {
    Scene {
        meshes: vec![Mesh {
            name: "closed".into(),
            positions: p,
            indices: f,
            material: 0,
            ..Default::default()
        }],
        materials: vec![Material::default_grey()],
        ..Default::default()
    }
}

/// Ray targets: every vertex and `per_edge` points along every edge (computed in f32, so they
/// lie on the edge to rounding: the rays graze it as closely as f32 allows).
pub fn targets(p: &[Vec3], f: &[[u32; 3]], per_edge: u32) -> Vec<Vec3> {
    let mut out: Vec<Vec3> = p.to_vec();
    let mut seen = std::collections::HashSet::new();
    for t in f {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            if !seen.insert((a.min(b), a.max(b))) {
                continue;
            }
            let (pa, pb) = (p[a as usize], p[b as usize]);
            for j in 1..=per_edge {
                out.push(pa + (pb - pa) * (j as f32 / (per_edge + 1) as f32));
            }
        }
    }
    out
}
