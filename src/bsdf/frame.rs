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
    /// The clear coat's shading normal on the side of `wo`: `ns` unless the coat has its own
    /// normal map (`clearcoatNormalTexture`).
    pub nc: Vec3,
}

impl Frame {
    /// The frame with normals `ns` and `ng` (both on `wo`'s side), the coat sharing `ns`.
    #[inline]
    pub fn new(wo: Vec3, ns: Vec3, ng: Vec3, front: bool) -> Frame {
        Frame {
            wo,
            ns,
            ng,
            front,
            nc: ns,
        }
    }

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

/// A bent shading normal (a normal map's) made valid for the view direction: `n` is the
/// bent unit normal, `ng` the unit geometric normal and `wo` the unit direction towards the
/// viewer, both normals on `wo`'s side (as [`Frame`] holds them). Returns a unit normal whose
/// mirror reflection of `wo` leaves above the geometric surface.
///
/// A normal map can tilt `ns` away from the viewer: at grazing view angles `ns · wo` ≤ 0,
/// and the BSDF (zero below the shading horizon) makes the pixel black, or the reflection of
/// `wo` points into the surface, where [`keep_side`] folds it to a direction the map did not
/// mean, or a lobe built on `ns` leaks light through the surface.
///
/// This follows Cycles (`ensure_valid_specular_reflection`, applied to every bump- or
/// normal-mapped normal), not Mitsuba's `normalmap` (`flip_invalid_normals`, which reflects
/// a normal that falls below the geometric surface back above it): the flip keeps
/// `ns · ng` > 0 but not `ns · wo` > 0, and the black pixels are at grazing view angles,
/// where a normal above the surface still faces away from the viewer. Cycles' criterion: the
/// reflection of `wo` must rise at least min(0.9 · cos θo, 0.01) above the geometric plane
/// (θo the view angle to `ng`); a normal that meets it is kept as is, so a map that bends
/// normals gently is untouched. Otherwise the reflection is lifted to exactly that height
/// (keeping its azimuth about `ng`) and the normal is the half vector of `wo` and the lifted
/// reflection, so the correction is continuous where it starts. (Cycles solves for the same
/// normal in the plane of `ng` and `n`; the half vector here gives it in closed form.)
#[inline]
pub fn valid_normal(n: Vec3, ng: Vec3, wo: Vec3) -> Vec3 {
    let cos_o = wo.dot(ng);
    if !(cos_o > 0.0) {
        // Exactly grazing (or the caller's normals are not on wo's side): nothing to keep.
        return ng;
    }
    let lift = (0.9 * cos_o).min(0.01);
    let c = n.dot(wo);
    let r = n * (2.0 * c) - wo;
    if c > 0.0 && r.dot(ng) >= lift {
        return n;
    }
    // In f64: near grazing, wo and the lifted reflection are almost opposite, and their f32
    // sum would lose the lift in cancellation (reflections 4× below it were measured). For
    // the same reason wo is renormalised: the half vector reflects wo onto the lifted
    // direction only if both have the same length, and the near-cancellation amplifies an
    // f32 direction's last-bit length error a hundredfold.
    let (n, ng, wo) = (n.as_dvec3(), ng.as_dvec3(), wo.as_dvec3().normalize());
    let (cos_o, lift) = (cos_o as f64, lift as f64);
    let r = n * (2.0 * n.dot(wo)) - wo;
    // The reflection's direction along the surface: the mirror's, else (a normal
    // perpendicular to the view) the direction away from the viewer, as a flat mirror's.
    let along = (r - ng * r.dot(ng))
        .try_normalize()
        .or_else(|| (ng * cos_o - wo).try_normalize());
    let Some(along) = along else {
        return ng.as_vec3();
    };
    let lifted = along * (1.0 - lift * lift).sqrt() + ng * lift;
    (wo + lifted)
        .try_normalize()
        .map_or(ng.as_vec3(), |v| v.as_vec3())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// For random bent normals (anywhere on the sphere) and view directions down to grazing,
    /// the valid normal is a unit vector facing the viewer whose reflection of the view
    /// direction leaves above the geometric surface; normals that already pass are kept.
    #[test]
    fn valid_normal_reflects_above_the_geometric_surface() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut rnd = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 40) as f32 / (1u64 << 24) as f32
        };
        let ng = Vec3::Z;
        let (mut kept, mut fixed) = (0, 0);
        for k in 0..200_000 {
            let z = 2.0 * rnd() - 1.0;
            let phi = std::f32::consts::TAU * rnd();
            let s = (1.0 - z * z).max(0.0).sqrt();
            let n = Vec3::new(s * phi.cos(), s * phi.sin(), z);
            // View elevations from 1e-4 to 90°, half of them below 5°.
            let elev = if k % 2 == 0 {
                1e-4 + 0.087 * rnd()
            } else {
                std::f32::consts::FRAC_PI_2 * rnd()
            };
            let az = std::f32::consts::TAU * rnd();
            let wo = Vec3::new(elev.cos() * az.cos(), elev.cos() * az.sin(), elev.sin());
            let v = valid_normal(n, ng, wo);
            assert!((v.length() - 1.0).abs() < 1e-5, "{n} {wo}: |{v}|");
            assert!(v.dot(wo) > 0.0, "{n} {wo}: {v} faces away");
            let r = v * (2.0 * v.dot(wo)) - wo;
            let lift = (0.9 * wo.z).min(0.01);
            assert!(r.z > 0.0 && r.z >= lift * 0.99, "{n} {wo}: reflection {r}");
            if v == n {
                kept += 1;
            } else {
                fixed += 1;
            }
        }
        assert!(
            kept > 10_000 && fixed > 10_000,
            "kept {kept}, fixed {fixed}"
        );
        // A gentle bend seen from above is untouched.
        let n = Vec3::new(0.1, 0.0, 1.0).normalize();
        assert_eq!(valid_normal(n, ng, Vec3::Z), n);
    }

    #[test]
    fn keep_side_folds_directions_back_above_the_surface() {
        let w = Vec3::new(1.0, -0.1, 0.0).normalize();
        assert!(keep_side(w, Vec3::Y, true).y > 0.0);
        assert!(keep_side(w, Vec3::Y, false).y < 0.0);
    }
}
