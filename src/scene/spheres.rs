//! Recognising meshes that are spheres, and fitting the analytic sphere that replaces them.
//!
//! A tessellated sphere renders with faceted silhouettes and shading-normal artefacts; the
//! analytic sphere is exact and costs one BVH primitive instead of thousands.

use std::collections::HashMap;

use glam::DVec3;

/// Largest relative spread of the bounding-box half-extents for a tagged mesh to count as a
/// sphere rather than an ellipsoid.
const ELLIPSOID_TOLERANCE: f64 = 1e-3;
/// Largest relative deviation of any vertex from the fitted radius for detection.
const RADIUS_TOLERANCE: f64 = 1e-3;
/// Largest angle between a vertex normal and the radial direction for detection.
const NORMAL_TOLERANCE_DEG: f64 = 2.0;

/// Centre (bounding-box centre) and radius (largest vertex distance) of a tagged mesh, or why it
/// is not a sphere (an ellipsoid, or empty).
pub fn fit_tagged(world: &[DVec3]) -> Result<(DVec3, f64), String> {
    if world.len() < 4 {
        return Err("fewer than 4 vertices".into());
    }
    let (lo, hi) = bounds(world);
    let half = (hi - lo) * 0.5;
    let (hmin, hmax) = (half.min_element(), half.max_element());
    if hmax <= 0.0 || (hmax - hmin) > ELLIPSOID_TOLERANCE * hmax {
        return Err(format!(
            "its extents {:.4} × {:.4} × {:.4} are not equal (an ellipsoid or not round)",
            2.0 * half.x,
            2.0 * half.y,
            2.0 * half.z
        ));
    }
    let c = (lo + hi) * 0.5;
    let r = world.iter().map(|p| p.distance(c)).fold(0.0, f64::max);
    Ok((c, r))
}

/// Tests an untagged mesh: closed, smooth-shaded, every vertex on one sphere and every normal
/// radial. Returns the sphere or why not.
pub fn detect(
    world: &[DVec3],
    normals: &[DVec3],
    indices: &[[u32; 3]],
) -> Result<(DVec3, f64), String> {
    if normals.len() != world.len() || world.len() < 6 || indices.len() < 8 {
        return Err("no vertex normals, or too few vertices".into());
    }
    let (lo, hi) = bounds(world);
    let c = (lo + hi) * 0.5;
    let dists: Vec<f64> = world.iter().map(|p| p.distance(c)).collect();
    let r = dists.iter().sum::<f64>() / dists.len() as f64;
    if r <= 0.0 || dists.iter().any(|d| (d - r).abs() > RADIUS_TOLERANCE * r) {
        return Err("vertices are not on one sphere".into());
    }
    let cos_tol = NORMAL_TOLERANCE_DEG.to_radians().cos();
    for (p, n) in world.iter().zip(normals) {
        let radial = (*p - c) / r;
        if radial.dot(*n) < cos_tol {
            return Err("normals are not radial (flat-shaded or not a sphere)".into());
        }
    }
    if !is_closed(world, indices) {
        return Err("the mesh is not closed".into());
    }
    Ok((c, r))
}

/// Whether every edge, after welding vertices at equal positions (UV seams split them), is
/// shared by exactly two triangles.
fn is_closed(world: &[DVec3], indices: &[[u32; 3]]) -> bool {
    // Seam vertices computed as cos(0) and cos(2π) differ in the last bits: weld on a grid of
    // 1e-7 of the mesh size.
    let (lo, hi) = bounds(world);
    let cell = ((hi - lo).max_element() * 1e-7).max(f64::MIN_POSITIVE);
    let mut weld: HashMap<[i64; 3], u32> = HashMap::new();
    let ids: Vec<u32> = world
        .iter()
        .map(|p| {
            let q = ((*p - lo) / cell).round();
            let key = [q.x as i64, q.y as i64, q.z as i64];
            let next = weld.len() as u32;
            *weld.entry(key).or_insert(next)
        })
        .collect();
    let mut edges: HashMap<(u32, u32), u32> = HashMap::new();
    for t in indices {
        let v = t.map(|i| ids[i as usize]);
        if v[0] == v[1] || v[1] == v[2] || v[0] == v[2] {
            continue; // collapsed pole triangle
        }
        for k in 0..3 {
            let (a, b) = (v[k], v[(k + 1) % 3]);
            *edges.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    !edges.is_empty() && edges.values().all(|&n| n == 2)
}

fn bounds(p: &[DVec3]) -> (DVec3, DVec3) {
    p.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), q| (lo.min(*q), hi.max(*q)),
    )
}

/// A UV sphere (`segments` around, `rings` from pole to pole) with radial normals, for
/// generators and tests. Returns positions, normals and CCW triangles.
pub fn uv_sphere(
    center: DVec3,
    radius: f64,
    segments: u32,
    rings: u32,
) -> (Vec<DVec3>, Vec<DVec3>, Vec<[u32; 3]>) {
    let mut pos = Vec::new();
    let mut nrm = Vec::new();
    for j in 0..=rings {
        let theta = std::f64::consts::PI * j as f64 / rings as f64;
        for i in 0..=segments {
            let phi = 2.0 * std::f64::consts::PI * i as f64 / segments as f64;
            let n = DVec3::new(
                theta.sin() * phi.cos(),
                theta.cos(),
                -theta.sin() * phi.sin(),
            );
            pos.push(center + n * radius);
            nrm.push(n);
        }
    }
    let row = segments + 1;
    let mut idx = Vec::new();
    for j in 0..rings {
        for i in 0..segments {
            let a = j * row + i;
            let b = a + row;
            if j != 0 {
                idx.push([a, b, a + 1]);
            }
            if j != rings - 1 {
                idx.push([a + 1, b, b + 1]);
            }
        }
    }
    (pos, nrm, idx)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uv_sphere_is_detected_with_its_centre_and_radius() {
        let c = DVec3::new(1.0, 2.0, -3.0);
        let (p, n, i) = uv_sphere(c, 0.5, 32, 16);
        let (fc, fr) = detect(&p, &n, &i).unwrap();
        assert!(fc.distance(c) < 1e-9 && (fr - 0.5).abs() < 1e-9);
    }

    #[test]
    fn flat_normals_or_open_meshes_are_not_spheres() {
        let (p, n, i) = uv_sphere(DVec3::ZERO, 1.0, 16, 8);
        let flat: Vec<DVec3> = n.iter().map(|_| DVec3::X).collect();
        assert!(detect(&p, &flat, &i).is_err());
        assert!(detect(&p, &n, &i[..i.len() - 4]).is_err());
    }

    #[test]
    fn an_ellipsoid_stays_a_mesh() {
        let (p, _, _) = uv_sphere(DVec3::ZERO, 1.0, 16, 8);
        let squashed: Vec<DVec3> = p.iter().map(|q| *q * DVec3::new(1.0, 0.5, 1.0)).collect();
        assert!(fit_tagged(&squashed).is_err());
        assert!(fit_tagged(&p).is_ok());
    }
}
