//! The smooth dielectric interface: its reflected and transmitted delta branches, which the
//! BSDF samples between and the Whitted integrator follows both of.

use glam::Vec3;

use super::frame::{keep_side, Frame};
use super::fresnel::{fresnel_dielectric, reflect, refract};

/// A reflected branch: direction and Fresnel weight.
pub type Branch = (Vec3, f32);
/// A transmitted branch: direction and 1 − F.
pub type Transmission = (Vec3, f32);

/// The two delta branches of a smooth dielectric: (reflected dir, F) and (transmitted dir,
/// 1 − F) — `None` for transmission under total internal reflection. `ior` is the material's
/// index; the ray is inside when `!front`.
///
/// Transmitted radiance is not scaled by (n₁/n₂)², as in Cycles: a glass pane modelled as one
/// sheet (a window, never closed) then passes what a Blender user sees in Cycles, where the
/// scaling of Mitsuba's radiance mode left it 1/η² = 0.44× as bright. For a closed object the
/// two conventions give the same image: the factors of entering and leaving cancel
/// (`docs/design/thin-glass.md`).
#[inline(always)]
pub fn dielectric_branches(f: &Frame, ior: f32) -> (Branch, Option<Transmission>) {
    // When inside, the normal is already flipped towards the ray (Frame) and the indices swap.
    let (n1, n2) = if f.front { (1.0, ior) } else { (ior, 1.0) };
    let eta = n1 / n2;
    let i = -f.wo;
    let r = keep_side(reflect(i, f.ns), f.ng, true);
    if eta == 1.0 {
        // No interface: straight through, nothing reflected. Taken at face value, a smooth
        // mesh's shading normal facing away from the ray gives cos_i = 0 and so total
        // reflection (measured: pixels 0.45 off behind a 16×8 index-1 sphere).
        return ((r, 0.0), Some((i, 1.0)));
    }
    let cos_i = f.wo.dot(f.ns).max(0.0);
    let fr = fresnel_dielectric(cos_i, eta);
    let t = if fr < 1.0 {
        refract(i, f.ns, eta).map(|t| (keep_side(t, f.ng, false), 1.0 - fr))
    } else {
        None
    };
    ((r, fr), t)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(wo: Vec3, front: bool) -> Frame {
        Frame::new(wo, Vec3::Y, Vec3::Y, front)
    }

    #[test]
    fn dielectric_branches_conserve_energy_and_swap_indices_inside() {
        let wo = Vec3::new(0.3, 1.0, 0.0).normalize();
        let ((r, fr), t) = dielectric_branches(&frame(wo, true), 1.5);
        let (t, ft) = t.unwrap();
        assert!((fr + ft - 1.0).abs() < 1e-6);
        assert!(r.y > 0.0 && t.y < 0.0);
        // From inside at a steep angle: total internal reflection.
        let wo = Vec3::new(0.9, 0.2, 0.0).normalize();
        let ((_, fr), t) = dielectric_branches(&frame(wo, false), 1.5);
        assert_eq!(fr, 1.0);
        assert!(t.is_none());
    }

    #[test]
    fn index_one_transmits_straight_through() {
        let wo = Vec3::new(0.4, 0.8, 0.1).normalize();
        let ((_, fr), t) = dielectric_branches(&frame(wo, true), 1.0);
        let (t, _) = t.unwrap();
        assert!(fr < 1e-7);
        assert!((t + wo).length() < 1e-5);
    }
}
