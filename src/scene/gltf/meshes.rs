//! Mesh primitives onto shared [`LocalMesh`]es: attributes, indices, strips and fans.

use std::sync::Arc;

use glam::{Vec2, Vec3, Vec4};
use gltf::mesh::{Mode, Semantic};

use super::materials::{material_index, uv_set};
use super::{Ctx, State};
use crate::scene::builder::LocalMesh;
use crate::scene::tangents::{self, TangentError};
use crate::Result;

/// One shared [`LocalMesh`] per triangle primitive of a glTF mesh.
pub(super) fn build_mesh(
    ctx: &Ctx,
    st: &mut State,
    mesh: &gltf::Mesh,
) -> Result<Vec<Arc<LocalMesh>>> {
    let m = mesh.index();
    let mesh_name = mesh
        .name()
        .map(str::to_owned)
        .unwrap_or_else(|| format!("mesh {m}"));
    let many = mesh.primitives().len() > 1;
    let mut out = Vec::new();
    let mut morphed = false;
    for prim in mesh.primitives() {
        let p = prim.index();
        let at = format!("meshes[{m}].primitives[{p}]");
        let mode = prim.mode();
        if matches!(
            mode,
            Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip
        ) {
            st.counts.non_triangles += 1;
            continue;
        }
        morphed |= prim.morph_targets().len() > 0;

        let pos_acc = prim
            .get(&Semantic::Positions)
            .ok_or_else(|| ctx.bad(&at, "the primitive has no POSITION attribute"))?;
        let el = format!(
            "{at}.attributes[\"POSITION\"] (accessor {})",
            pos_acc.index()
        );
        let positions: Vec<Vec3> = ctx
            .read_vecs::<3>(&pos_acc, &el)?
            .into_iter()
            .map(Vec3::from)
            .collect();
        if let Some(k) = positions.iter().position(|p| !p.is_finite()) {
            return Err(ctx.bad(el, format!("position {k} is not finite (NaN or Inf)")));
        }
        let n = positions.len();
        if u32::try_from(n).is_err() {
            return Err(ctx.bad(el, format!("{n} vertices: more than snell indexes")));
        }

        let mut normals: Vec<Vec3> = Vec::new();
        match prim.get(&Semantic::Normals) {
            Some(acc) => {
                let el = format!("{at}.attributes[\"NORMAL\"] (accessor {})", acc.index());
                normals = ctx
                    .read_vecs::<3>(&acc, &el)?
                    .into_iter()
                    .map(Vec3::from)
                    .collect();
                if normals.len() != n {
                    return Err(ctx.bad(el, format!("{} normals for {n} positions", normals.len())));
                }
                if let Some(k) = normals.iter().position(|v| !v.is_finite()) {
                    return Err(ctx.bad(el, format!("normal {k} is not finite (NaN or Inf)")));
                }
                // A zero normal would interpolate to NaN shading: fall back to flat normals.
                if normals.iter().any(|v| v.length_squared() < 1e-12) {
                    st.counts.bad_normals += 1;
                    normals.clear();
                }
            }
            None => st.counts.no_normals += 1,
        }

        let mut uvs: Vec<Vec2> = Vec::new();
        let set = uv_set(&prim.material());
        let uv_acc = prim.get(&Semantic::TexCoords(set));
        if uv_acc.is_none() && set > 0 {
            st.counts.missing_uv_sets += 1;
        }
        if let Some(acc) = uv_acc {
            let el = format!(
                "{at}.attributes[\"TEXCOORD_{set}\"] (accessor {})",
                acc.index()
            );
            uvs = ctx
                .read_vecs::<2>(&acc, &el)?
                .into_iter()
                .map(Vec2::from)
                .collect();
            if uvs.len() != n {
                return Err(ctx.bad(el, format!("{} UVs for {n} positions", uvs.len())));
            }
            if uvs.iter().any(|v| !v.is_finite()) {
                st.counts.bad_uvs += 1;
                uvs.clear();
            }
        }

        let mut tangents: Vec<Vec4> = Vec::new();
        if let Some(acc) = prim.get(&Semantic::Tangents) {
            let el = format!("{at}.attributes[\"TANGENT\"] (accessor {})", acc.index());
            tangents = ctx
                .read_vecs::<4>(&acc, &el)?
                .into_iter()
                .map(Vec4::from)
                .collect();
            if tangents.len() != n {
                return Err(ctx.bad(el, format!("{} tangents for {n} positions", tangents.len())));
            }
            if let Some(k) = tangents.iter().position(|v| !v.is_finite()) {
                return Err(ctx.bad(el, format!("tangent {k} is not finite (NaN or Inf)")));
            }
            // glTF: xyz unit, w = ±1. Normalise what rounding left; a zero tangent has no
            // direction, so the file's tangents are replaced by generated ones.
            for t in &mut tangents {
                let xyz = t.truncate().normalize_or_zero();
                *t = xyz.extend(if t.w < 0.0 { -1.0 } else { 1.0 });
            }
            if tangents.iter().any(|t| t.truncate() == Vec3::ZERO) {
                st.builder.warn(format!(
                    "{el}: zero-length tangents: MikkTSpace tangents generated instead"
                ));
                tangents.clear();
            }
        }

        let raw: Vec<u32> = match prim.indices() {
            Some(acc) => {
                let el = format!("{at}.indices (accessor {})", acc.index());
                let idx = ctx.read_indices(&acc, &el)?;
                if let Some((k, v)) = idx.iter().enumerate().find(|(_, &v)| v as usize >= n) {
                    return Err(ctx.bad(
                        el,
                        format!(
                            "mesh '{mesh_name}' primitive {p}: index {v} (entry {k}) is out of \
                             range, POSITION has {n} vertices"
                        ),
                    ));
                }
                idx
            }
            None => (0..n as u32).collect(),
        };
        let (triangles, leftover) = assemble(mode, &raw);
        if leftover {
            st.counts.leftover_indices += 1;
        }

        let material = material_index(ctx, st, prim.material().index())?;
        let mut local = LocalMesh {
            name: if many {
                format!("{mesh_name}/{p}")
            } else {
                mesh_name.clone()
            },
            positions,
            normals,
            uvs,
            tangents,
            indices: triangles,
            material,
        };
        // Blender exports no TANGENT by default: the normal map then needs the MikkTSpace
        // frame it was baked against, generated here in object space (the builder places it).
        if prim.material().normal_texture().is_some() && local.tangents.is_empty() {
            if let Err(why) = tangents::generate(&mut local) {
                let why = match why {
                    TangentError::NoUvs => "it has no texture coordinates",
                    TangentError::NoNormals => "it has no (valid) vertex normals",
                    TangentError::Failed => "MikkTSpace found no tangent frame",
                };
                st.builder.warn(format!(
                    "mesh '{}': normalTexture ignored: {why}",
                    local.name
                ));
            }
        }
        out.push(Arc::new(local));
    }
    if morphed {
        st.counts.morphed += 1;
    }
    Ok(out)
}

/// Triangles of a triangle-list, strip or fan; also whether a list had trailing indices.
fn assemble(mode: Mode, idx: &[u32]) -> (Vec<[u32; 3]>, bool) {
    match mode {
        Mode::TriangleStrip => {
            let tris = (0..idx.len().saturating_sub(2))
                .map(|i| {
                    // glTF: odd triangles swap the last two to keep the winding.
                    if i % 2 == 0 {
                        [idx[i], idx[i + 1], idx[i + 2]]
                    } else {
                        [idx[i], idx[i + 2], idx[i + 1]]
                    }
                })
                // Repeated indices are the strip's own restart trick, not bad geometry.
                .filter(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
                .collect();
            (tris, false)
        }
        Mode::TriangleFan => {
            let tris = (1..idx.len().saturating_sub(1))
                .map(|i| [idx[i], idx[i + 1], idx[0]])
                .collect();
            (tris, false)
        }
        _ => {
            let chunks = idx.chunks_exact(3);
            let leftover = !chunks.remainder().is_empty();
            (chunks.map(|t| [t[0], t[1], t[2]]).collect(), leftover)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strips_and_fans_keep_winding() {
        let (t, _) = assemble(Mode::TriangleStrip, &[0, 1, 2, 3]);
        assert_eq!(t, vec![[0, 1, 2], [1, 3, 2]]);
        let (t, _) = assemble(Mode::TriangleFan, &[0, 1, 2, 3]);
        assert_eq!(t, vec![[1, 2, 0], [2, 3, 0]]);
        let (t, left) = assemble(Mode::Triangles, &[0, 1, 2, 3]);
        assert_eq!(t, vec![[0, 1, 2]]);
        assert!(left);
    }
}
