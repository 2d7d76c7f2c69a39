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
    let positions: Vec<Vec3> = world.iter().map(|p| (*p - centre).as_vec3()).collect();
    let nverts = positions.len();

    let mut normals = Vec::new();
    if mesh.normals.len() == nverts * 3 {
        normals = mesh
            .normals
            .chunks_exact(3)
            .map(|n| Vec3::new(n[0], n[1], n[2]).normalize_or_zero())
            .collect();
        let zero = normals.iter().filter(|n| **n == Vec3::ZERO).count();
        if zero > 0 {
            warnings.push(format!(
                "mesh '{name}': {zero} zero-length vn normals: its normals are ignored (flat shading)"
            ));
            normals.clear();
        }
    } else if !mesh.normals.is_empty() {
        // tobj gives no normal to corners without `vn`, so the list no longer lines up.
        warnings.push(format!(
            "mesh '{name}': some faces have vn normals and others do not: its normals are \
             ignored (flat shading)"
        ));
    }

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

    let indices = mesh
        .indices
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]])
        .collect();
    Some((
        LocalMesh {
            name: name.to_owned(),
            positions,
            normals,
            uvs,
            indices,
            material,
        },
        centre,
    ))
}
