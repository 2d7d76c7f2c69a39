//! Punctual lights (point, spot, directional): sampled deterministically, one direction each.

use glam::Vec3;

use super::sample::LightSample;
use crate::scene::Light;

/// Samples a punctual light from `p`: the sample and the distance to the light.
/// `weight` is the irradiance at normal incidence (I/d² for point and spot, E for directional).
/// Always inlined: it runs at every shading point of a scene with punctual lights, and as a
/// call it made the render loop spill its vector registers.
#[inline(always)]
pub fn sample_punctual(light: &Light, p: Vec3, _scene_radius: f32) -> Option<(LightSample, f32)> {
    match *light {
        Light::Point {
            position,
            intensity,
        } => towards(position, p, |_, dist2| Some(intensity / dist2)),
        Light::Spot(s) => towards(s.position, p, |wi, dist2| {
            let f = spot_falloff(-wi.dot(s.direction), s.inner, s.outer);
            if f <= 0.0 {
                return None;
            }
            Some(s.intensity * (f / dist2))
        }),
        Light::Directional {
            direction,
            irradiance,
        } => Some((
            LightSample {
                wi: -direction,
                target: None,
                weight: irradiance,
                pdf: 0.0,
            },
            f32::INFINITY,
        )),
    }
}

/// The sample of a light at `position` seen from `p`, with `weight(wi, dist²)` the irradiance
/// at normal incidence it sends along the unit direction `wi` (`None`: none). `None` too when
/// `p` is at the light.
#[inline(always)]
fn towards(
    position: Vec3,
    p: Vec3,
    weight: impl FnOnce(Vec3, f32) -> Option<Vec3>,
) -> Option<(LightSample, f32)> {
    let d = position - p;
    let dist2 = d.length_squared();
    if !(dist2 > 0.0) {
        return None;
    }
    let dist = dist2.sqrt();
    let wi = d / dist;
    Some((
        LightSample {
            wi,
            target: Some(position),
            weight: weight(wi, dist2)?,
            pdf: 0.0,
        },
        dist,
    ))
}

/// Mitsuba's spot profile: 1 inside `inner`, linear in angle to 0 at `outer`.
#[inline]
pub fn spot_falloff(cos_theta: f32, inner: f32, outer: f32) -> f32 {
    let cos_outer = outer.cos();
    if cos_theta <= cos_outer {
        return 0.0;
    }
    if cos_theta >= inner.cos() || outer <= inner {
        return 1.0;
    }
    ((outer - cos_theta.clamp(-1.0, 1.0).acos()) / (outer - inner)).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spot_profile_is_linear_in_angle() {
        let inner = 10f32.to_radians();
        let outer = 30f32.to_radians();
        assert_eq!(spot_falloff(1.0, inner, outer), 1.0);
        assert_eq!(spot_falloff(40f32.to_radians().cos(), inner, outer), 0.0);
        assert!((spot_falloff(20f32.to_radians().cos(), inner, outer) - 0.5).abs() < 1e-4);
    }
}
