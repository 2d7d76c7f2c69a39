//! Which triangles of a small scene bound it: those whose plane has the whole scene on one
//! side, as a room's walls, floor and ceiling do.
//!
//! A segment between two points on that side meets such a plane at most at an end (or lies
//! in it, where the watertight test reports no hit), so it cannot be blocked by the
//! triangle. Shadow rays from a surface point to a light sample on the scene's geometry, or to
//! a point light on the same side of every such plane, therefore need not test them: on the
//! emissive room they are ten of its twelve triangles. The answer is the one the full test
//! gives, except where rounding would have let a bounding triangle block a ray that leaves
//! from just outside its plane (a false shadow; `docs/performance.md`, session 13).

use glam::{DVec3, Vec3};

use super::is_sphere;

/// The planes of the bounding triangles, oriented towards the scene.
#[derive(Clone, Debug, Default)]
pub(super) struct Hull {
    /// (unit normal into the scene, offset c): a point x is on the scene's side when
    /// n·x − c ≥ −`tol`.
    planes: Vec<(DVec3, f64)>,
    tol: f64,
}

impl Hull {
    /// Classifies the triangles of `data` (slot data, spheres included) for which `eligible`
    /// holds; returns the per-slot flags (true: the triangle bounds the scene) and the hull.
    pub fn new(data: &[[Vec3; 3]], eligible: impl Fn(usize) -> bool) -> (Vec<bool>, Hull) {
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for v in data {
            let (a, b) = if is_sphere(v) {
                let r = DVec3::splat(v[1].x as f64);
                (v[0].as_dvec3() - r, v[0].as_dvec3() + r)
            } else {
                let p = v.map(|p| p.as_dvec3());
                (p[0].min(p[1]).min(p[2]), p[0].max(p[1]).max(p[2]))
            };
            lo = lo.min(a);
            hi = hi.max(b);
        }
        // Far above the f32 rounding of the vertices (about 1e-7 of their magnitude), far
        // below any gap a ray could pass through.
        let tol = 1e-6 * ((hi - lo).length() + lo.abs().max(hi.abs()).max_element());
        let mut hull = Hull {
            planes: Vec::new(),
            tol,
        };
        let mut bounds = vec![false; data.len()];
        if !tol.is_finite() {
            return (bounds, hull);
        }
        for (slot, v) in data.iter().enumerate() {
            if is_sphere(v) || !eligible(slot) {
                continue;
            }
            let p = v.map(|p| p.as_dvec3());
            let Some(n) = (p[1] - p[0]).cross(p[2] - p[0]).try_normalize() else {
                continue;
            };
            let c = n.dot(p[0]);
            // The signed distances' range over every primitive.
            let (mut min, mut max) = (f64::INFINITY, f64::NEG_INFINITY);
            for w in data {
                if is_sphere(w) {
                    let s = n.dot(w[0].as_dvec3()) - c;
                    let r = w[1].x as f64;
                    (min, max) = (min.min(s - r), max.max(s + r));
                } else {
                    for q in w {
                        let s = n.dot(q.as_dvec3()) - c;
                        (min, max) = (min.min(s), max.max(s));
                    }
                }
            }
            let (n, c) = if min >= -tol {
                (n, c)
            } else if max <= tol {
                (-n, -c)
            } else {
                continue;
            };
            bounds[slot] = true;
            // Both triangles of a quad give one plane.
            if !hull
                .planes
                .iter()
                .any(|&(m, d)| m.dot(n) > 1.0 - 1e-12 && (d - c).abs() <= tol)
            {
                hull.planes.push((n, c));
            }
        }
        (bounds, hull)
    }

    /// Whether `q` is on the scene's side of every bounding plane.
    pub fn contains(&self, q: Vec3) -> bool {
        let q = q.as_dvec3();
        q.is_finite() && self.planes.iter().all(|&(n, c)| n.dot(q) - c >= -self.tol)
    }

    /// The distinct planes.
    #[cfg(test)]
    pub fn planes(&self) -> &[(DVec3, f64)] {
        &self.planes
    }

    /// Whether no triangle bounds the scene.
    pub fn is_empty(&self) -> bool {
        self.planes.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad(a: Vec3, b: Vec3, c: Vec3, d: Vec3) -> [[Vec3; 3]; 2] {
        [[a, b, c], [a, c, d]]
    }

    /// An open box (floor and two walls) with a triangle inside and a sphere.
    fn scene() -> Vec<[Vec3; 3]> {
        let mut d = Vec::new();
        d.extend(quad(
            Vec3::new(-1.0, 0.0, -1.0),
            Vec3::new(1.0, 0.0, -1.0),
            Vec3::new(1.0, 0.0, 1.0),
            Vec3::new(-1.0, 0.0, 1.0),
        ));
        d.extend(quad(
            Vec3::new(-1.0, 0.0, -1.0),
            Vec3::new(-1.0, 2.0, -1.0),
            Vec3::new(1.0, 2.0, -1.0),
            Vec3::new(1.0, 0.0, -1.0),
        ));
        d.extend(quad(
            Vec3::new(-1.0, 0.0, -1.0),
            Vec3::new(-1.0, 0.0, 1.0),
            Vec3::new(-1.0, 2.0, 1.0),
            Vec3::new(-1.0, 2.0, -1.0),
        ));
        // A tilted triangle in the middle: geometry on both sides of its plane.
        d.push([
            Vec3::new(-0.5, 0.5, 0.0),
            Vec3::new(0.5, 1.5, 0.0),
            Vec3::new(0.0, 1.0, 0.5),
        ]);
        d.push([
            Vec3::new(0.3, 0.3, 0.3),
            Vec3::new(0.2, f32::NAN, f32::NAN),
            Vec3::NAN,
        ]);
        d
    }

    #[test]
    fn walls_bound_and_inner_triangles_do_not() {
        let d = scene();
        let (b, hull) = Hull::new(&d, |_| true);
        assert_eq!(b, [true, true, true, true, true, true, false, false]);
        // Floor, back wall, left wall: three planes from six triangles.
        assert_eq!(hull.planes.len(), 3);
        assert!(hull.contains(Vec3::new(0.0, 1.0, 0.0)));
        assert!(
            hull.contains(Vec3::new(5.0, 9.0, 5.0)),
            "open sides bound nothing"
        );
        assert!(
            !hull.contains(Vec3::new(0.0, -0.01, 0.0)),
            "below the floor"
        );
        assert!(
            !hull.contains(Vec3::new(-1.01, 1.0, 0.0)),
            "behind the left wall"
        );
        assert!(
            hull.contains(Vec3::new(0.0, 0.0, 0.0)),
            "on the floor's plane"
        );
        assert!(!hull.contains(Vec3::NAN));
    }

    #[test]
    fn a_sphere_through_a_plane_keeps_it_from_bounding() {
        let mut d = scene();
        // Sink the sphere into the floor.
        d[7][0].y = 0.1;
        let (b, _) = Hull::new(&d, |_| true);
        assert!(!b[0] && !b[1], "the floor no longer bounds the scene");
        assert!(b[2] && b[4]);
    }

    #[test]
    fn ineligible_triangles_are_left_alone() {
        let d = scene();
        let (b, hull) = Hull::new(&d, |s| s >= 2);
        assert_eq!(&b[..2], &[false, false]);
        assert_eq!(hull.planes.len(), 2);
        assert!(
            hull.contains(Vec3::new(0.0, -5.0, 0.0)),
            "the floor is not in the hull"
        );
    }
}
