//! tobj models onto [`LocalMesh`]es: positions re-centred, normals and texture coordinates
//! where every corner has them.

use glam::{DVec3, Vec2, Vec3};

use crate::scene::builder::LocalMesh;

/// Turns one tobj model into a local mesh centred on its bounds, and the centre (world space).
/// `None` for a model without triangles.
pub(super) fn convert_mesh(
    mesh: &tobj::Mesh,
    name: &str,
    material: u32,
    warnings: &mut Vec<String>,
) -> Option<(LocalMesh, DVec3)> {
    if mesh.indices.len() < 3 {
        return None;
    }
    let world: Vec<DVec3> = mesh
        .positions
        .chunks_exact(3)
        .map(|p| DVec3::new(f64::from(p[0]), f64::from(p[1]), f64::from(p[2])))
        .collect();
    let (lo, hi) = world.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let centre = (lo + hi) * 0.5;
    let mut positions: Vec<Vec3> = world.iter().map(|p| (*p - centre).as_vec3()).collect();
    let nverts = positions.len();

    let mut uvs = Vec::new();
    if mesh.texcoords.len() == nverts * 2 {
        // The scene follows glTF: v runs down the image; OBJ's runs up.
        uvs = mesh
            .texcoords
            .chunks_exact(2)
            .map(|t| Vec2::new(t[0], 1.0 - t[1]))
            .collect();
    } else if !mesh.texcoords.is_empty() {
        warnings.push(format!(
            "mesh '{name}': some faces have texture coordinates and others do not: they are dropped"
        ));
    }

    let mut indices: Vec<[u32; 3]> = mesh
        .indices
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]])
        .collect();
    let mut normals = Vec::new();
    if mesh.normals.len() == nverts * 3 && has_vn(mesh) {
        let given: Vec<Option<Vec3>> = mesh
            .normals
            .chunks_exact(3)
            .map(|n| (!n[0].is_nan()).then(|| Vec3::new(n[0], n[1], n[2]).normalize_or_zero()))
            .collect();
        let zero = given.iter().filter(|n| **n == Some(Vec3::ZERO)).count();
        if zero > 0 {
            warnings.push(format!(
                "mesh '{name}': {zero} zero-length vn normals: its normals are ignored (flat shading)"
            ));
        } else {
            normals = given.iter().map(|n| n.unwrap_or(Vec3::ZERO)).collect();
            if given.iter().any(Option::is_none) {
                flat_corners(&given, &mut positions, &mut normals, &mut uvs, &mut indices);
            }
        }
    } else if !mesh.normals.is_empty() && has_vn(mesh) {
        // The checking pass gives every corner a normal; a mismatch is a gap in it.
        warnings.push(format!(
            "mesh '{name}': some faces have vn normals and others do not: its normals are \
             ignored (flat shading)"
        ));
    }

    Some((
        LocalMesh {
            name: name.to_owned(),
            positions,
            normals,
            uvs,
            tangents: Vec::new(),
            indices,
            material,
        },
        centre,
    ))
}

/// Whether any corner of the model has a `vn` normal (rather than none or the checking pass's
/// placeholder, [`super::parse::NO_NORMAL`]).
pub(super) fn has_vn(mesh: &tobj::Mesh) -> bool {
    mesh.normals.chunks_exact(3).any(|n| !n[0].is_nan())
}

/// Gives the corners without a `vn` (`given[i]` is `None`) the geometric normal of their
/// triangle: a face without normals is flat, and its neighbours keep the normals the file gave
/// them. Such a vertex takes the normal of the first triangle that uses it; every further
/// triangle gets a copy of the vertex of its own.
fn flat_corners(
    given: &[Option<Vec3>],
    positions: &mut Vec<Vec3>,
    normals: &mut Vec<Vec3>,
    uvs: &mut Vec<Vec2>,
    indices: &mut [[u32; 3]],
) {
    let mut claimed = vec![false; given.len()];
    for tri in indices.iter_mut() {
        if tri.iter().all(|&i| given[i as usize].is_some()) {
            continue;
        }
        let [a, b, c] = tri.map(|i| positions[i as usize]);
        let face = (b - a).cross(c - a).try_normalize().unwrap_or(Vec3::Z);
        for i in tri.iter_mut() {
            let k = *i as usize;
            if given[k].is_some() {
                continue;
            }
            if !std::mem::replace(&mut claimed[k], true) {
                normals[k] = face;
                continue;
            }
            positions.push(positions[k]);
            normals.push(face);
            if !uvs.is_empty() {
                uvs.push(uvs[k]);
            }
            *i = (positions.len() - 1) as u32;
        }
    }
}
