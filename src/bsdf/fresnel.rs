//! The optics of a smooth interface: mirror reflection, Snell–Descartes refraction and the
//! exact dielectric Fresnel reflectance.

use glam::Vec3;

/// Mirror reflection of incident direction `i` about unit normal `n`: `r = i − 2⟨i,n⟩n`.
#[inline]
pub fn reflect(i: Vec3, n: Vec3) -> Vec3 {
    i - n * (2.0 * i.dot(n))
}

/// Snell–Descartes refraction of unit incident direction `i` through unit normal `n` facing the
/// incident side (⟨i,n⟩ < 0), with `eta = n₁/n₂`:
/// `t = η i − (η⟨i,n⟩ + sqrt(1 − η²(1 − ⟨i,n⟩²))) n`. `None` on total internal reflection
/// (negative radicand).
#[inline]
pub fn refract(i: Vec3, n: Vec3, eta: f32) -> Option<Vec3> {
    let c = i.dot(n);
    let k = 1.0 - eta * eta * (1.0 - c * c);
    if k < 0.0 {
        return None;
    }
    Some((i * eta - n * (eta * c + k.sqrt())).normalize())
}

/// Unpolarised Fresnel reflectance of a smooth dielectric interface for light arriving at
/// `cos_i` (≥ 0, measured on the incident side) with `eta = n₁/n₂`. 1 under total internal
/// reflection; at exactly grazing incidence (`cos_i = 0`) also 1.
#[inline]
pub fn fresnel_dielectric(cos_i: f32, eta: f32) -> f32 {
    let cos_i = cos_i.clamp(0.0, 1.0);
    let sin2_t = eta * eta * (1.0 - cos_i * cos_i);
    if sin2_t >= 1.0 {
        return 1.0;
    }
    let cos_t = (1.0 - sin2_t).sqrt();
    // With η = n₁/n₂: rs = (n₁cosi − n₂cost)/(n₁cosi + n₂cost), rp = (n₂cosi − n₁cost)/(n₂cosi + n₁cost).
    let rs = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    let rp = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    (0.5 * (rs * rs + rp * rp)).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reflect_mirrors_about_the_normal() {
        let i = Vec3::new(1.0, -1.0, 0.0).normalize();
        let r = reflect(i, Vec3::Y);
        assert!((r - Vec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-6);
    }

    #[test]
    fn refract_obeys_snells_law() {
        let theta_i = 40f32.to_radians();
        let i = Vec3::new(theta_i.sin(), -theta_i.cos(), 0.0);
        let t = refract(i, Vec3::Y, 1.0 / 1.5).unwrap();
        let sin_t = t.x;
        assert!((1.0 * theta_i.sin() - 1.5 * sin_t).abs() < 1e-6);
        assert!(t.y < 0.0);
        // Normal incidence goes straight through.
        let t = refract(-Vec3::Y, Vec3::Y, 1.0 / 1.5).unwrap();
        assert!((t + Vec3::Y).length() < 1e-6);
    }

    #[test]
    fn total_internal_reflection_beyond_the_critical_angle() {
        let crit = (1.0f32 / 1.5).asin();
        let just_below = crit - 1e-3;
        let just_above = crit + 1e-3;
        let dir = |a: f32| Vec3::new(a.sin(), -a.cos(), 0.0);
        assert!(refract(dir(just_below), Vec3::Y, 1.5).is_some());
        assert!(refract(dir(just_above), Vec3::Y, 1.5).is_none());
        assert_eq!(fresnel_dielectric(just_above.cos(), 1.5), 1.0);
        assert!(fresnel_dielectric(just_below.cos(), 1.5) < 1.0);
    }

    #[test]
    fn fresnel_known_values() {
        // Normal incidence: ((n1 − n2)/(n1 + n2))² = 0.04 for glass.
        assert!((fresnel_dielectric(1.0, 1.0 / 1.5) - 0.04).abs() < 1e-6);
        assert!((fresnel_dielectric(1.0, 1.5) - 0.04).abs() < 1e-6);
        // Exactly grazing: total reflection, no NaN.
        assert_eq!(fresnel_dielectric(0.0, 1.0 / 1.5), 1.0);
        // Index 1: nothing reflects.
        assert!(fresnel_dielectric(0.3, 1.0) < 1e-7);
        // Brewster's angle: p-polarisation vanishes, so F = rs²/2.
        let tb = 1.5f32.atan();
        let f = fresnel_dielectric(tb.cos(), 1.0 / 1.5);
        let tt = (tb.sin() / 1.5).asin();
        let rs = (tb - tt).sin() / (tb + tt).sin();
        assert!((f - 0.5 * rs * rs).abs() < 1e-5);
    }

    #[test]
    fn energy_is_split_between_reflection_and_transmission() {
        for k in 0..=90 {
            let a = (k as f32).to_radians();
            let f = fresnel_dielectric(a.cos(), 1.0 / 1.5);
            assert!((0.0..=1.0).contains(&f));
        }
    }
}
