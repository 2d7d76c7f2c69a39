//! The local geometry at a hit, as every BSDF sees it: the shading and geometric normals turned
//! to the side the ray came from, and the rule that keeps a direction built from the shading
//! normal on the intended side of the geometric surface.

use glam::Vec3;

/// The local geometry a BSDF needs at a hit, with both normals on the incident side.
#[derive(Clone, Copy, Debug)]
pub struct Frame {
    /// Direction towards where the ray came from (−ray.d).
    pub wo: Vec3,
    /// Shading normal on the side of `wo`.
    pub ns: Vec3,
    /// Geometric normal on the side of `wo`.
    pub ng: Vec3,
    /// Whether the ray arrived on the front (outside) of the surface.
    pub front: bool,
}

impl Frame {
    /// The shading basis (t, b) completing `ns`, for the rough models' local frame.
    #[inline]
    pub fn basis(&self) -> (Vec3, Vec3) {
        crate::sampling::basis(self.ns)
    }

    /// `w` in the local frame of basis `tb` (z = `ns`).
    #[inline]
    pub fn to_local(&self, (t, b): (Vec3, Vec3), w: Vec3) -> Vec3 {
        Vec3::new(w.dot(t), w.dot(b), w.dot(self.ns))
    }

    /// The local `w` in world space.
    #[inline]
    pub fn to_world(&self, (t, b): (Vec3, Vec3), w: Vec3) -> Vec3 {
        t * w.x + b * w.y + self.ns * w.z
    }

    /// Whether world direction `wi` leaves on the geometric side the local lobe meant
    /// (`above` = reflection, on `wo`'s side): a shading normal that differs from the
    /// geometric one would otherwise let a lobe leak light through the surface.
    #[inline]
    pub fn same_side(&self, wi: Vec3, above: bool) -> bool {
        let c = wi.dot(self.ng);
        c != 0.0 && (c > 0.0) == above
    }

    /// Cosine of `w` with the shading normal, when `w` is on the incident side of both the
    /// shading and the geometric surface (otherwise 0: no light leaks through the surface).
    #[inline]
    pub fn cos_above(&self, w: Vec3) -> f32 {
        if w.dot(self.ng) <= 0.0 {
            return 0.0;
        }
        w.dot(self.ns).max(0.0)
    }
}

/// Keeps a direction derived from the shading normal on the intended side of the geometric
/// surface (`above` = the side of `ng`): reflecting it across the geometric plane otherwise.
/// Coarse smooth-shaded meshes would else send reflections into the surface.
#[inline]
pub fn keep_side(w: Vec3, ng: Vec3, above: bool) -> Vec3 {
    let c = w.dot(ng);
    if (c > 0.0) == above || c == 0.0 {
        w
    } else {
        (w - ng * (2.0 * c)).normalize()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keep_side_folds_directions_back_above_the_surface() {
        let w = Vec3::new(1.0, -0.1, 0.0).normalize();
        assert!(keep_side(w, Vec3::Y, true).y > 0.0);
        assert!(keep_side(w, Vec3::Y, false).y < 0.0);
    }
}
