//! `KHR_lights_punctual` lights onto [`Light`], in the units [`LightUnits`] asks for.

use glam::{DMat4, Vec3};
use gltf::json;
use gltf::json::validation::Checked;

use super::{Ctx, State};
use crate::scene::{Light, LightUnits, SpotLight};
use crate::Result;

/// Luminous efficacy used to turn candela / lux into W/sr / W/m² (the inverse of Blender's
/// default export, and what Cycles renders).
const LUMENS_PER_WATT: f32 = 683.0;

pub(super) fn add_light(ctx: &Ctx, st: &mut State, li: usize, world: DMat4) -> Result<()> {
    use json::extensions::scene::khr_lights_punctual::Type;
    let at = format!("extensions.KHR_lights_punctual.lights[{li}]");
    let light = ctx
        .doc
        .as_json()
        .extensions
        .as_ref()
        .and_then(|e| e.khr_lights_punctual.as_ref())
        .and_then(|l| l.lights.get(li))
        .ok_or_else(|| ctx.bad(&at, "light does not exist"))?;
    if !(light.intensity.is_finite() && light.intensity >= 0.0) {
        return Err(ctx.bad(
            format!("{at}.intensity"),
            format!(
                "intensity {} must be finite and non-negative",
                light.intensity
            ),
        ));
    }
    let color = Vec3::from(light.color);
    if !(color.is_finite() && color.min_element() >= 0.0) {
        return Err(ctx.bad(
            format!("{at}.color"),
            "colour components must be finite and non-negative",
        ));
    }
    if light.range.is_some() {
        st.counts.ranged_lights += 1;
    }
    let scale = match st.builder.options().light_units {
        LightUnits::Photometric => 1.0 / LUMENS_PER_WATT,
        LightUnits::Radiometric => 1.0,
    };
    let power = color * light.intensity * scale;
    let light_name = light.name.clone().unwrap_or_else(|| format!("light {li}"));
    let out = match light.type_ {
        Checked::Valid(Type::Point) => Light::Point {
            position: Vec3::ZERO,
            intensity: power,
        },
        Checked::Valid(Type::Directional) => Light::Directional {
            direction: Vec3::NEG_Z,
            irradiance: power,
        },
        Checked::Valid(Type::Spot) => {
            let spot = light.spot.clone().unwrap_or_default();
            let (mut inner, mut outer) = (spot.inner_cone_angle, spot.outer_cone_angle);
            if !(inner.is_finite() && outer.is_finite()) {
                return Err(ctx.bad(format!("{at}.spot"), "cone angles must be finite"));
            }
            let half_pi = std::f32::consts::FRAC_PI_2;
            if !(outer > 0.0 && outer <= half_pi && inner >= 0.0 && inner < outer) {
                let (i0, o0) = (inner, outer);
                outer = outer.clamp(1e-4, half_pi);
                inner = inner.clamp(0.0, outer);
                st.builder.warn(format!(
                    "light '{light_name}': cone angles inner {i0} / outer {o0} outside \
                     0 ≤ inner < outer ≤ π/2: clamped to {inner} / {outer}"
                ));
            }
            Light::Spot(SpotLight {
                position: Vec3::ZERO,
                direction: Vec3::NEG_Z,
                intensity: power,
                inner,
                outer,
            })
        }
        Checked::Invalid => return Err(ctx.bad(format!("{at}.type"), "invalid light type")),
    };
    st.builder.add_light(out, world);
    Ok(())
}
