//! MikkTSpace tangents for meshes whose file carries none: the tangent space Blender (and
//! most bakers) bake normal maps against, so a baked map shades as it did in the baker. Blender's
//! glTF exporter writes no `TANGENT` by default.

use std::collections::HashMap;

use glam::{Vec2, Vec3, Vec4};

use super::Mesh;

/// Why tangents could not be generated for a mesh.
#[derive(Debug, PartialEq, Eq)]
pub enum TangentError {
    /// Tangents follow the texture coordinates: without them there is no tangent space.
    NoUvs,
    /// MikkTSpace needs vertex normals.
    NoNormals,
    /// The generator refused the geometry (no faces, or only degenerate ones).
    Failed,
}

/// Fills `mesh.tangents` (object space, before the builder places the mesh) with MikkTSpace
/// tangents. MikkTSpace computes one tangent per triangle corner; where the corners of a shared
/// vertex disagree (a UV mirror seam, a sharp change of the tangent frame), that vertex is
/// split so that each corner keeps its own frame, as the baker saw it: positions, normals and
/// UVs are duplicated and the triangles re-indexed.
pub fn generate(mesh: &mut Mesh) -> Result<(), TangentError> {
    let n = mesh.positions.len();
    if mesh.uvs.len() != n {
        return Err(TangentError::NoUvs);
    }
    if mesh.normals.len() != n {
        return Err(TangentError::NoNormals);
    }
    let mut geo = Corners {
        mesh: &*mesh,
        out: vec![Vec4::ZERO; mesh.indices.len() * 3],
    };
    if !mikktspace::generate_tangents(&mut geo) {
        return Err(TangentError::Failed);
    }
    let corners = geo.out;
    let mut tangents = vec![None; n];
    // Extra copies of a vertex, by (vertex, exact tangent bits).
    let mut copies: HashMap<(u32, [u32; 4]), u32> = HashMap::new();
    for (f, tri) in mesh.indices.iter_mut().enumerate() {
        for (k, i) in tri.iter_mut().enumerate() {
            let t = corners[f * 3 + k];
            // A corner the generator left unset (degenerate triangle) takes any valid frame.
            let t = if t.truncate().is_normalized() {
                t
            } else {
                fallback(mesh.normals[*i as usize])
            };
            match tangents[*i as usize] {
                None => tangents[*i as usize] = Some(t),
                Some(have) if close(have, t) => {}
                Some(_) => {
                    let key = (*i, t.to_array().map(f32::to_bits));
                    let j = *copies.entry(key).or_insert_with(|| {
                        let j = mesh.positions.len() as u32;
                        mesh.positions.push(mesh.positions[*i as usize]);
                        mesh.normals.push(mesh.normals[*i as usize]);
                        mesh.uvs.push(mesh.uvs[*i as usize]);
                        tangents.push(Some(t));
                        j
                    });
                    *i = j;
                }
            }
        }
    }
    mesh.tangents = tangents
        .into_iter()
        .zip(&mesh.normals)
        .map(|(t, &nrm)| t.unwrap_or_else(|| fallback(nrm)))
        .collect();
    Ok(())
}

/// Corners agree when their frames are the same up to rounding: splitting a vertex for a
/// last-bit difference would only add vertices.
fn close(a: Vec4, b: Vec4) -> bool {
    a.w == b.w && a.truncate().dot(b.truncate()) > 0.9999
}

/// Some unit tangent perpendicular to `n` (a vertex no triangle gives a frame).
fn fallback(n: Vec3) -> Vec4 {
    n.normalize_or(Vec3::Z).any_orthonormal_vector().extend(1.0)
}

/// The mesh as MikkTSpace's per-face, per-corner view of it, collecting corner tangents.
struct Corners<'m> {
    mesh: &'m Mesh,
    out: Vec<Vec4>,
}

impl Corners<'_> {
    fn vertex(&self, face: usize, vert: usize) -> usize {
        self.mesh.indices[face][vert] as usize
    }
}

impl mikktspace::Geometry for Corners<'_> {
    fn num_faces(&self) -> usize {
        self.mesh.indices.len()
    }

    fn num_vertices_of_face(&self, _face: usize) -> usize {
        3
    }

    fn position(&self, face: usize, vert: usize) -> [f32; 3] {
        self.mesh.positions[self.vertex(face, vert)].to_array()
    }

    fn normal(&self, face: usize, vert: usize) -> [f32; 3] {
        self.mesh.normals[self.vertex(face, vert)].to_array()
    }

    /// v flipped back to Blender's (and OpenGL's) v-up convention, which MikkTSpace's
    /// bitangent follows: the bitangent then points up the image, the +Y of glTF's normal
    /// maps (glTF's v runs down; Blender's exporter flips it the same way).
    fn tex_coord(&self, face: usize, vert: usize) -> [f32; 2] {
        let uv: Vec2 = self.mesh.uvs[self.vertex(face, vert)];
        [uv.x, 1.0 - uv.y]
    }

    fn set_tangent_encoded(&mut self, tangent: [f32; 4], face: usize, vert: usize) {
        self.out[face * 3 + vert] = Vec4::from(tangent);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit quad in z = 0 facing +z, u along +x, v (glTF: down the image) along −y.
    fn quad() -> Mesh {
        Mesh {
            positions: vec![
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(1.0, 1.0, 0.0),
                Vec3::new(0.0, 1.0, 0.0),
            ],
            normals: vec![Vec3::Z; 4],
            uvs: vec![
                Vec2::new(0.0, 1.0),
                Vec2::new(1.0, 1.0),
                Vec2::new(1.0, 0.0),
                Vec2::new(0.0, 0.0),
            ],
            indices: vec![[0, 1, 2], [0, 2, 3]],
            ..Default::default()
        }
    }

    #[test]
    fn a_flat_quad_gets_tangents_along_u() {
        let mut m = quad();
        generate(&mut m).unwrap();
        assert_eq!(m.tangents.len(), 4, "no split on a plain quad");
        for t in &m.tangents {
            assert!((t.truncate() - Vec3::X).length() < 1e-5, "{t}");
            // The bitangent w · n × t = +y points up the image (−v): glTF's +Y-up maps.
            assert_eq!(t.w, 1.0);
        }
    }

    #[test]
    fn a_mirrored_uv_seam_splits_the_shared_vertices() {
        let mut m = quad();
        // The second triangle's u runs the other way: its frame is mirrored.
        m.positions
            .extend([Vec3::new(2.0, 0.0, 0.0), Vec3::new(2.0, 1.0, 0.0)]);
        m.normals.extend([Vec3::Z; 2]);
        m.uvs.extend([Vec2::new(0.0, 1.0), Vec2::new(0.0, 0.0)]);
        m.indices.extend([[1, 4, 5], [1, 5, 2]]);
        generate(&mut m).unwrap();
        assert!(m.positions.len() > 6, "the seam vertices are split");
        assert_eq!(m.tangents.len(), m.positions.len());
        for (f, tri) in m.indices.iter().enumerate() {
            let want = if f < 2 { Vec3::X } else { -Vec3::X };
            for &i in tri {
                let t = m.tangents[i as usize];
                assert!((t.truncate() - want).length() < 1e-4, "face {f}: {t}");
            }
        }
    }

    #[test]
    fn missing_uvs_are_refused() {
        let mut m = quad();
        m.uvs.clear();
        assert_eq!(generate(&mut m), Err(TangentError::NoUvs));
    }
}
