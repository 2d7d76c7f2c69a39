//! glTF PBR materials onto snell's [`Material`]: the BSDF a material maps to, what the mapping
//! loses (notes and warnings), and its base-colour and emissive textures.

use glam::Vec3;

use super::images::{json_texture_ref, normal_ref, texture_ref, COAT_TEXTURES};
use super::{Ctx, State};
use crate::scene::{
    Alpha, Channel, ChannelRef, Coat, Material, MaterialTextures, NormalMap, Pbr, TextureRef,
    SMOOTH_ROUGHNESS,
};
use crate::Result;

/// The builder index of a glTF material, converting it on first use.
pub(super) fn material_index(ctx: &Ctx, st: &mut State, index: Option<usize>) -> Result<u32> {
    if let Some(&m) = st.materials.get(&index) {
        return Ok(m);
    }
    let mat = match index {
        None => Material::default_grey(),
        Some(i) => {
            let gm = ctx
                .doc
                .materials()
                .nth(i)
                .ok_or_else(|| ctx.bad(format!("materials[{i}]"), "material does not exist"))?;
            let (mut mat, warnings) = convert_material(ctx, &gm)?;
            for w in warnings {
                st.builder.warn(w);
            }
            bind_textures(ctx, st, &gm, &mut mat)?;
            mat
        }
    };
    let m = st.builder.add_material(mat);
    st.materials.insert(index, m);
    Ok(m)
}

/// Maps a glTF PBR material onto [`Bsdf`] plus emission; returns warnings to record.
fn convert_material(ctx: &Ctx, gm: &gltf::Material) -> Result<(Material, Vec<String>)> {
    let i = gm.index().unwrap_or(0);
    let at = format!("materials[{i}]");
    let name = gm
        .name()
        .map(str::to_owned)
        .unwrap_or_else(|| format!("material {i}"));
    let gm_pbr = gm.pbr_metallic_roughness();
    let finite = |path: &str, v: &[f32]| -> Result<()> {
        if v.iter().all(|x| x.is_finite()) {
            Ok(())
        } else {
            Err(ctx.bad(format!("{at}.{path}"), "value is not finite"))
        }
    };
    let bc = gm_pbr.base_color_factor();
    finite("pbrMetallicRoughness.baseColorFactor", &bc)?;
    let metallic = gm_pbr.metallic_factor();
    finite("pbrMetallicRoughness.metallicFactor", &[metallic])?;
    let roughness = gm_pbr.roughness_factor();
    finite("pbrMetallicRoughness.roughnessFactor", &[roughness])?;
    let transmission = gm.transmission().map_or(0.0, |t| t.transmission_factor());
    finite(
        "extensions.KHR_materials_transmission.transmissionFactor",
        &[transmission],
    )?;
    let ior = gm.ior().unwrap_or(1.5);
    finite("extensions.KHR_materials_ior.ior", &[ior])?;
    let emissive = gm.emissive_factor();
    finite("emissiveFactor", &emissive)?;
    let strength = gm.emissive_strength().unwrap_or(1.0);
    finite(
        "extensions.KHR_materials_emissive_strength.emissiveStrength",
        &[strength],
    )?;
    if strength < 0.0 || emissive.iter().any(|&e| e < 0.0) {
        return Err(ctx.bad(
            format!("{at}.emissiveFactor"),
            "emission must not be negative",
        ));
    }

    let mut notes = Vec::new();
    let raw = Vec3::new(bc[0], bc[1], bc[2]);
    let color = raw.clamp(Vec3::ZERO, Vec3::ONE);
    if color != raw {
        notes.push(format!(
            "baseColorFactor {:?} clamped to [0, 1]",
            [bc[0], bc[1], bc[2]]
        ));
    }
    if transmission > 0.0 && transmission < 0.5 {
        notes.push(format!(
            "transmission {transmission:.2} below 0.5: rendered opaque"
        ));
    }
    let specular = gm.specular();
    if let Some(s) = &specular {
        finite(
            "extensions.KHR_materials_specular.specularFactor",
            &[s.specular_factor()],
        )?;
        finite(
            "extensions.KHR_materials_specular.specularColorFactor",
            &s.specular_color_factor(),
        )?;
    }
    // Beer–Lambert absorption inside (`thicknessFactor` is for rasterisers: the geometry is
    // here). An infinite distance, the default, absorbs nothing.
    let absorption = match gm.volume() {
        Some(v) if transmission >= 0.5 => {
            let (c, d) = (Vec3::from(v.attenuation_color()), v.attenuation_distance());
            finite(
                "extensions.KHR_materials_volume.attenuationColor",
                &c.to_array(),
            )?;
            if !(d > 0.0) {
                return Err(ctx.bad(
                    format!("{at}.extensions.KHR_materials_volume.attenuationDistance"),
                    "must be positive",
                ));
            }
            if d.is_finite() {
                c.clamp(Vec3::splat(1e-6), Vec3::ONE).map(|x| -x.ln() / d)
            } else {
                Vec3::ZERO
            }
        }
        Some(_) => {
            notes.push("KHR_materials_volume without transmission: ignored".to_owned());
            Vec3::ZERO
        }
        None => Vec3::ZERO,
    };
    let mut pbr = Pbr {
        base: color,
        metallic,
        roughness,
        ior,
        transmission,
        specular: specular.as_ref().map_or(1.0, |s| s.specular_factor()),
        specular_color: specular
            .as_ref()
            .map_or(Vec3::ONE, |s| Vec3::from(s.specular_color_factor())),
        coat: Coat::NONE,
        ggx: Default::default(),
    };
    let bsdf = if transmission >= 0.5 {
        if transmission < 1.0 {
            notes.push(format!(
                "transmission {transmission:.2} rendered as fully transmissive glass"
            ));
        }
        if metallic > 0.0 {
            notes.push(format!(
                "metallic {metallic:.2} ignored: transmission {transmission:.2} makes it glass"
            ));
        }
        if roughness > 0.0 && roughness < SMOOTH_ROUGHNESS {
            notes.push(format!("roughness {roughness:.3} rendered as smooth glass"));
        }
        if ior < 1.0 {
            notes.push(format!("ior {ior:.3} below 1: rendered with ior 1"));
        }
        if let Some(s) = &specular {
            if s.specular_factor() != 1.0 || s.specular_color_factor() != [1.0; 3] {
                notes.push(format!(
                    "KHR_materials_specular (factor {:.2}) ignored: exact dielectric Fresnel",
                    s.specular_factor()
                ));
            }
        }
        pbr.model()
    } else if metallic >= 0.5 {
        if metallic < 1.0 {
            notes.push(format!("metallic {metallic:.2} rendered as a full metal"));
        }
        if roughness > 0.0 && roughness < SMOOTH_ROUGHNESS {
            notes.push(format!(
                "roughness {roughness:.3} rendered as a smooth mirror"
            ));
        }
        pbr.model()
    } else {
        if metallic > 0.0 {
            notes.push(format!(
                "metallic {metallic:.2} below 0.5: rendered as a non-metal"
            ));
        }
        if pbr.specular <= 0.0 {
            notes.push("specularFactor 0: pure diffuse, as rendered".to_owned());
        }
        pbr.model()
    };
    let mut warnings = Vec::new();
    let coat = clearcoat(ctx, gm, &at)?;
    if gm.extension_value("KHR_materials_sheen").is_some() {
        // Cycles' microfibre sheen is not modelled: the file says the extension is used, the
        // material says it is not rendered.
        notes.push("KHR_materials_sheen not rendered".to_owned());
    }
    let bsdf = bsdf.with_coat(coat);
    pbr.coat = coat;
    let factor = bc[3].clamp(0.0, 1.0);
    let alpha = match gm.alpha_mode() {
        gltf::material::AlphaMode::Opaque => Alpha::Opaque,
        gltf::material::AlphaMode::Mask => {
            let cutoff = gm.alpha_cutoff().unwrap_or(0.5);
            finite("alphaCutoff", &[cutoff])?;
            Alpha::Mask { factor, cutoff }
        }
        gltf::material::AlphaMode::Blend => Alpha::Blend { factor },
    };
    let alpha = if super::nodes::extras_flag(gm.extras(), "snell_light") {
        if gm.emissive_factor() == [0.0; 3] {
            warnings.push(format!(
                "material '{name}': extras.snell_light on a material that does not emit: \
                 it is invisible"
            ));
        }
        Alpha::Light
    } else {
        alpha
    };
    if alpha != Alpha::Opaque && transmission >= 0.5 {
        notes.push(format!(
            "alphaMode {:?} on glass: the glass's coverage is its alpha",
            gm.alpha_mode()
        ));
    }
    let mut textures = Vec::new();
    if gm.occlusion_texture().is_some() {
        textures.push("occlusionTexture ignored (occlusion comes from light transport)");
    }
    if gm.volume().is_some_and(|v| v.thickness_texture().is_some()) {
        textures.push("thicknessTexture not supported: ignored");
    }
    for t in textures {
        warnings.push(format!("material '{name}': {t}"));
        notes.push(t.to_owned());
    }

    Ok((
        Material {
            name,
            bsdf,
            emission: Vec3::from(emissive) * strength,
            double_sided: gm.double_sided(),
            two_sided_emission: gm.double_sided(),
            absorption,
            alpha,
            notes,
            textures: MaterialTextures::default(),
            // Kept only if a texture makes the model vary (`bind_textures`).
            pbr: Some(pbr),
        },
        warnings,
    ))
}

/// `KHR_materials_clearcoat`'s factors (the `gltf` crate has no parser for it: read from the
/// JSON; its textures are bound by `bind_textures`).
fn clearcoat(ctx: &Ctx, gm: &gltf::Material, at: &str) -> Result<Coat> {
    let Some(v) = gm.extension_value("KHR_materials_clearcoat") else {
        return Ok(Coat::NONE);
    };
    let at = format!("{at}.extensions.KHR_materials_clearcoat");
    let number = |key: &str| -> Result<f32> {
        match v.get(key) {
            None => Ok(0.0),
            Some(x) => x
                .as_f64()
                .map(|x| x as f32)
                .filter(|x| x.is_finite() && (0.0..=1.0).contains(x))
                .ok_or_else(|| ctx.bad(format!("{at}.{key}"), "must be a number in [0, 1]")),
        }
    };
    Ok(Coat {
        weight: number("clearcoatFactor")?,
        roughness: number("clearcoatRoughnessFactor")?,
    })
}

/// The texture-coordinate set a material's textures read (`KHR_texture_transform` may override
/// `texCoord`). A mesh carries one set, so the base-colour texture's wins; the emissive
/// texture's is used when there is no base-colour texture, then the normal texture's.
pub(super) fn uv_set(m: &gltf::Material) -> u32 {
    m.pbr_metallic_roughness()
        .base_color_texture()
        .map(|i| info_set(&i))
        .or_else(|| m.emissive_texture().map(|i| info_set(&i)))
        .or_else(|| m.normal_texture().map(|n| n.tex_coord()))
        .unwrap_or(0)
}

/// The set a textureInfo reads: its transform's `texCoord`, else its own.
fn info_set(info: &gltf::texture::Info) -> u32 {
    info.texture_transform()
        .and_then(|t| t.tex_coord())
        .unwrap_or_else(|| info.tex_coord())
}

/// What a texture slot of `bind_textures` binds.
enum Slot {
    Colour(fn(&mut MaterialTextures) -> &mut Option<TextureRef>),
    Data(
        Channel,
        fn(&mut MaterialTextures) -> &mut Option<ChannelRef>,
    ),
    Normal(fn(&mut MaterialTextures) -> &mut Option<NormalMap>),
}

/// Decodes and binds every texture of `gm` that snell samples onto `mat`: base colour,
/// emission, metallic-roughness, normal, transmission, specular and clear coat. The material
/// keeps its per-hit model ([`Material::pbr`]) only if one of them makes the model vary.
fn bind_textures(ctx: &Ctx, st: &mut State, gm: &gltf::Material, mat: &mut Material) -> Result<()> {
    let i = gm.index().unwrap_or(0);
    let at = |p: &str| format!("materials[{i}].{p}");
    let base_set = uv_set(gm);
    let pbr = gm.pbr_metallic_roughness();
    let specular = gm.specular();
    // (textureInfo, element path, slot), through the gltf crate.
    let infos = [
        (
            pbr.base_color_texture(),
            at("pbrMetallicRoughness.baseColorTexture"),
            vec![Slot::Colour(|t| &mut t.base_color)],
        ),
        (
            gm.emissive_texture(),
            at("emissiveTexture"),
            vec![Slot::Colour(|t| &mut t.emission)],
        ),
        (
            pbr.metallic_roughness_texture(),
            at("pbrMetallicRoughness.metallicRoughnessTexture"),
            vec![
                Slot::Data(Channel::G, |t| &mut t.roughness),
                Slot::Data(Channel::B, |t| &mut t.metallic),
            ],
        ),
        (
            gm.transmission().and_then(|t| t.transmission_texture()),
            at("extensions.KHR_materials_transmission.transmissionTexture"),
            vec![Slot::Data(Channel::R, |t| &mut t.transmission)],
        ),
        (
            specular.as_ref().and_then(|s| s.specular_texture()),
            at("extensions.KHR_materials_specular.specularTexture"),
            vec![Slot::Data(Channel::A, |t| &mut t.specular)],
        ),
        (
            specular.as_ref().and_then(|s| s.specular_color_texture()),
            at("extensions.KHR_materials_specular.specularColorTexture"),
            vec![Slot::Colour(|t| &mut t.specular_color)],
        ),
    ];
    let mut bound = Vec::new();
    for (info, path, slots) in infos {
        let Some(info) = info else { continue };
        let data = !matches!(slots[0], Slot::Colour(_));
        if let Some(r) = texture_ref(ctx, st, &info, &path, data)? {
            bound.push((r, info_set(&info), 1.0, path, slots));
        }
    }
    if let Some(nt) = gm.normal_texture() {
        let path = at("normalTexture");
        if !nt.scale().is_finite() {
            return Err(ctx.bad(format!("{path}.scale"), "value is not finite"));
        }
        if let Some((r, set)) = normal_ref(ctx, st, &nt, &path)? {
            bound.push((
                r,
                set,
                nt.scale(),
                path,
                vec![Slot::Normal(|t| &mut t.normal)],
            ));
        }
    }
    // The clear coat's textures, from the JSON; only where there is a coat to vary.
    if let Some(v) = gm.extension_value("KHR_materials_clearcoat") {
        let coated = mat.pbr.is_some_and(|p| p.coat.weight > 0.0);
        let slots = [
            (Slot::Data(Channel::R, |t| &mut t.coat), true),
            (Slot::Data(Channel::G, |t| &mut t.coat_roughness), true),
            (Slot::Normal(|t| &mut t.coat_normal), true),
        ];
        for (key, (slot, data)) in COAT_TEXTURES.into_iter().zip(slots) {
            let Some(tv) = v.get(key).filter(|_| coated) else {
                continue;
            };
            let path = at(&format!("extensions.KHR_materials_clearcoat.{key}"));
            if let Some((r, set, scale)) = json_texture_ref(ctx, st, tv, &path, data)? {
                bound.push((r, set, scale, path, vec![slot]));
            }
        }
    }
    for (r, set, scale, path, slots) in bound {
        if set != base_set {
            st.builder.warn(format!(
                "material '{}': {path} reads TEXCOORD_{set} but the mesh carries TEXCOORD_{base_set} \
                 (the base colour's): sampled with TEXCOORD_{base_set}",
                mat.name
            ));
        }
        for slot in slots {
            match slot {
                Slot::Colour(f) => *f(&mut mat.textures) = Some(r),
                Slot::Data(channel, f) => *f(&mut mat.textures) = Some(ChannelRef { r, channel }),
                Slot::Normal(f) => *f(&mut mat.textures) = Some(NormalMap { r, scale }),
            }
        }
    }
    if !(mat.textures.varies_model() || mat.textures.base_color.is_some()) {
        mat.pbr = None;
    }
    Ok(())
}
