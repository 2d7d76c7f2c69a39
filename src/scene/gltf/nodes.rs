//! The node hierarchy: the walk of the chosen scene with f64 world transforms (with the cycle
//! and shared-child checks), and what a node carries besides meshes and lights: cameras.

use std::collections::HashSet;

use glam::{DMat4, DQuat, DVec3, DVec4};
use gltf::json;
use gltf::json::validation::Checked;

use super::lights::add_light;
use super::meshes::build_mesh;
use super::{Ctx, State};
use crate::scene::builder::SphereHint;
use crate::scene::LoadOptions;
use crate::Result;

/// A node's transform numbers as written in the file, in f64.
#[derive(Clone, Copy, Default)]
pub(super) struct PreciseTrs {
    matrix: Option<[f64; 16]>,
    translation: Option<[f64; 3]>,
    rotation: Option<[f64; 4]>,
    scale: Option<[f64; 3]>,
}

/// gltf-json stores node transforms as f32, which 1e5 units from the origin rounds positions
/// by millimetres, enough to open gaps between the walls of a room. When some node sits that
/// far out, the numbers are read again from the text in f64; otherwise f32 loses nothing that
/// matters and the second parse is skipped.
pub(super) fn precise_node_transforms(root: &json::Root, text: &[u8]) -> Vec<PreciseTrs> {
    const FAR: f32 = 1e3;
    let far = root.nodes.iter().any(|n| {
        n.translation
            .is_some_and(|t| t.iter().any(|x| x.abs() >= FAR))
            || n.matrix
                .is_some_and(|m| m[12..15].iter().any(|x| x.abs() >= FAR))
    });
    if !far {
        return Vec::new();
    }
    let Ok(value) = serde_json::from_slice::<serde_json::Value>(text) else {
        return Vec::new();
    };
    fn numbers<const N: usize>(v: Option<&serde_json::Value>) -> Option<[f64; N]> {
        let a = v?.as_array()?;
        if a.len() != N {
            return None;
        }
        let mut out = [0.0; N];
        for (o, x) in out.iter_mut().zip(a) {
            *o = x.as_f64()?;
        }
        Some(out)
    }
    let Some(nodes) = value.get("nodes").and_then(|n| n.as_array()) else {
        return Vec::new();
    };
    nodes
        .iter()
        .map(|n| PreciseTrs {
            matrix: numbers(n.get("matrix")),
            translation: numbers(n.get("translation")),
            rotation: numbers(n.get("rotation")),
            scale: numbers(n.get("scale")),
        })
        .collect()
}

/// Walks the chosen scene depth-first with f64 world transforms.
pub(super) fn walk(ctx: &Ctx, st: &mut State, opts: &LoadOptions) -> Result<()> {
    let root = ctx.doc.as_json();
    let parents = parents(ctx)?;
    let (roots, at): (Vec<usize>, String) = match opts.scene_index {
        Some(s) => match root.scenes.get(s) {
            Some(scene) => (
                scene.nodes.iter().map(|n| n.value()).collect(),
                format!("scenes[{s}]"),
            ),
            None => {
                return Err(ctx.bad(
                    "scenes",
                    format!(
                        "scene {s} requested but the file has {} scene(s)",
                        root.scenes.len()
                    ),
                ))
            }
        },
        None => {
            let s = root
                .scene
                .map(|s| s.value())
                .or((!root.scenes.is_empty()).then_some(0));
            match s.and_then(|s| root.scenes.get(s).map(|sc| (s, sc))) {
                Some((s, scene)) => (
                    scene.nodes.iter().map(|n| n.value()).collect(),
                    format!("scenes[{s}]"),
                ),
                None => {
                    st.builder
                        .warn("the file has no scenes: rendering every root node");
                    (
                        (0..root.nodes.len())
                            .filter(|&i| parents[i].is_none())
                            .collect(),
                        "nodes".to_owned(),
                    )
                }
            }
        }
    };
    let mut seen = HashSet::new();
    for (k, &r) in roots.iter().enumerate() {
        if let Some(p) = parents.get(r).copied().flatten() {
            return Err(ctx.bad(
                format!("{at}.nodes[{k}]"),
                format!("node {r} is a scene root but also a child of node {p}"),
            ));
        }
        if !seen.insert(r) {
            return Err(ctx.bad(
                format!("{at}.nodes[{k}]"),
                format!("node {r} is listed twice as a scene root"),
            ));
        }
    }

    let nodes: Vec<gltf::Node> = ctx.doc.nodes().collect();
    let mut visited = vec![false; nodes.len()];
    let mut stack: Vec<(usize, DMat4)> =
        roots.iter().rev().map(|&r| (r, DMat4::IDENTITY)).collect();
    while let Some((i, parent)) = stack.pop() {
        let node = nodes
            .get(i)
            .ok_or_else(|| ctx.bad(&at, format!("node {i} does not exist")))?;
        if std::mem::replace(&mut visited[i], true) {
            return Err(ctx.bad(
                format!("nodes[{i}]"),
                "node reached twice: the node hierarchy is not a tree",
            ));
        }
        let world = parent * local_transform(ctx, node)?;
        if !world.is_finite() {
            return Err(ctx.bad(
                format!("nodes[{i}]"),
                "the world transform overflows (non-finite)",
            ));
        }
        visit(ctx, st, node, world)?;
        for child in node.children().collect::<Vec<_>>().into_iter().rev() {
            stack.push((child.index(), world));
        }
    }
    Ok(())
}

/// Parent of every node; errors on a node with two parents and on cycles.
fn parents(ctx: &Ctx) -> Result<Vec<Option<usize>>> {
    let nodes = &ctx.doc.as_json().nodes;
    let mut parent: Vec<Option<usize>> = vec![None; nodes.len()];
    for (i, node) in nodes.iter().enumerate() {
        for (k, c) in node.children.iter().flatten().enumerate() {
            let c = c.value();
            let slot = parent.get_mut(c).ok_or_else(|| {
                ctx.bad(
                    format!("nodes[{i}].children[{k}]"),
                    format!("node {c} does not exist"),
                )
            })?;
            match *slot {
                Some(p) if p == i => {
                    return Err(ctx.bad(
                        format!("nodes[{i}].children[{k}]"),
                        format!("node {c} is listed twice as a child"),
                    ))
                }
                Some(p) => {
                    return Err(ctx.bad(
                        format!("nodes[{i}].children[{k}]"),
                        format!("node {c} has two parents (nodes {p} and {i})"),
                    ))
                }
                None => *slot = Some(i),
            }
        }
    }
    // With one parent each, a cycle is a chain of parents that comes back to itself.
    let mut mark = vec![usize::MAX; nodes.len()];
    for start in 0..nodes.len() {
        let mut cur = start;
        loop {
            if mark[cur] == start {
                let label = node_label(nodes, cur);
                return Err(ctx.bad(
                    format!("nodes[{cur}]"),
                    format!("{label} is its own ancestor: the node hierarchy has a cycle"),
                ));
            }
            if mark[cur] != usize::MAX {
                break;
            }
            mark[cur] = start;
            match parent[cur] {
                Some(p) => cur = p,
                None => break,
            }
        }
    }
    Ok(parent)
}

fn node_label(nodes: &[json::Node], i: usize) -> String {
    match nodes.get(i).and_then(|n| n.name.as_deref()) {
        Some(name) => format!("node {i} '{name}'"),
        None => format!("node {i}"),
    }
}

/// The node's local transform (matrix or TRS) in f64.
fn local_transform(ctx: &Ctx, node: &gltf::Node) -> Result<DMat4> {
    let i = node.index();
    let json = &ctx.doc.as_json().nodes[i];
    let precise = ctx.precise.get(i).copied().unwrap_or_default();
    let m = if let Some(m) = json.matrix {
        let m = DMat4::from_cols_array(&precise.matrix.unwrap_or(m.map(f64::from)));
        if (m.row(3) - DVec4::W).abs().max_element() > 1e-6 {
            return Err(ctx.bad(
                format!("nodes[{i}].matrix"),
                "not an affine transform (the last row must be 0 0 0 1)",
            ));
        }
        m
    } else {
        let f32s = |v: Option<[f32; 3]>, d: f64| v.map_or([d; 3], |v| v.map(f64::from));
        let t = precise
            .translation
            .unwrap_or_else(|| f32s(json.translation, 0.0));
        let s = precise.scale.unwrap_or_else(|| f32s(json.scale, 1.0));
        let [x, y, z, w] = precise.rotation.unwrap_or_else(|| {
            json.rotation
                .map_or([0.0, 0.0, 0.0, 1.0], |q| q.0.map(f64::from))
        });
        let (t, s) = (DVec3::from(t), DVec3::from(s));
        let q = DQuat::from_xyzw(x, y, z, w);
        let len = q.length();
        if !(len.is_finite() && len > 1e-9) {
            return Err(ctx.bad(
                format!("nodes[{i}].rotation"),
                "the rotation quaternion is zero or not finite",
            ));
        }
        DMat4::from_scale_rotation_translation(s, q / len, t)
    };
    if !m.is_finite() {
        return Err(ctx.bad(format!("nodes[{i}]"), "the transform has non-finite values"));
    }
    Ok(m)
}

/// Adds what one node carries: mesh instances, a camera, a light.
fn visit(ctx: &Ctx, st: &mut State, node: &gltf::Node, world: DMat4) -> Result<()> {
    let i = node.index();
    let node_name = node
        .name()
        .map(str::to_owned)
        .unwrap_or_else(|| format!("node {i}"));
    if let Some(mesh) = node.mesh() {
        if node.skin().is_some() {
            st.counts.skinned += 1;
        }
        let prims = match st.meshes.get(&mesh.index()) {
            Some(p) => p.clone(),
            None => {
                let p = build_mesh(ctx, st, &mesh)?;
                st.meshes.insert(mesh.index(), p.clone());
                p
            }
        };
        let hint = if extras_flag(node.extras(), "sphere") {
            SphereHint::Tagged
        } else {
            SphereHint::Detect
        };
        // Every primitive (one per material) is named after the node, as Blender names the
        // object they came from: Cryptomatte's object matte then selects the whole object,
        // as Cycles' does.
        match gpu_instances(ctx, node)? {
            None => {
                for lm in prims {
                    st.builder.add_mesh(lm, world, node_name.clone(), hint);
                }
            }
            // Each placement is an instance of its own, named after the node and its number.
            Some(locals) => {
                for (k, local) in locals.into_iter().enumerate() {
                    for lm in &prims {
                        let name = format!("{node_name}/{k}");
                        st.builder.add_mesh(lm.clone(), world * local, name, hint);
                    }
                }
            }
        }
    }
    if let Some(cam) = node.camera() {
        add_camera(ctx, st, cam.index(), node, world)?;
    }
    let light = ctx.doc.as_json().nodes[i]
        .extensions
        .as_ref()
        .and_then(|e| e.khr_lights_punctual.as_ref())
        .map(|l| l.light.value());
    if let Some(l) = light {
        add_light(ctx, st, l, world)?;
    }
    Ok(())
}

/// `extras.KEY` truthy: `true`, a non-zero number, or a string such as "1" / "true" (what
/// Blender's exporter writes for a custom property).
pub(super) fn extras_flag(extras: &json::Extras, key: &str) -> bool {
    let Some(raw) = extras else { return false };
    let Ok(serde_json::Value::Object(map)) = serde_json::from_str(raw.get()) else {
        return false;
    };
    match map.get(key) {
        Some(serde_json::Value::Bool(b)) => *b,
        Some(serde_json::Value::Number(n)) => n.as_f64().is_some_and(|x| x != 0.0),
        Some(serde_json::Value::String(s)) => {
            matches!(s.trim().to_ascii_lowercase().as_str(), "1" | "true" | "yes")
        }
        _ => false,
    }
}

fn add_camera(ctx: &Ctx, st: &mut State, ci: usize, node: &gltf::Node, world: DMat4) -> Result<()> {
    let cam = &ctx.doc.as_json().cameras[ci];
    let name = cam
        .name
        .clone()
        .or_else(|| node.name().map(str::to_owned))
        .unwrap_or_else(|| format!("camera {ci}"));
    let at = format!("cameras[{ci}]");
    match cam.type_ {
        Checked::Valid(json::camera::Type::Perspective) => {}
        Checked::Valid(json::camera::Type::Orthographic) => {
            st.builder.warn(format!(
                "camera '{name}' ({at}) is orthographic: not supported, skipped"
            ));
            return Ok(());
        }
        Checked::Invalid => return Err(ctx.bad(format!("{at}.type"), "invalid camera type")),
    }
    let p = cam
        .perspective
        .as_ref()
        .ok_or_else(|| ctx.bad(format!("{at}.perspective"), "required property missing"))?;
    if !(p.yfov > 0.0 && p.yfov < std::f32::consts::PI) {
        return Err(ctx.bad(
            format!("{at}.perspective.yfov"),
            format!("yfov {} must lie strictly between 0 and π radians", p.yfov),
        ));
    }
    let aspect = match p.aspect_ratio {
        Some(a) if a.is_finite() && a > 0.0 => Some(a),
        Some(a) => {
            st.builder.warn(format!(
                "camera '{name}': aspectRatio {a} is not positive: ignored"
            ));
            None
        }
        None => None,
    };
    // The same camera object on two nodes would give two cameras of one name.
    let name = if st.camera_names.contains(&name) {
        format!("{name} (node {})", node.index())
    } else {
        name
    };
    st.camera_names.insert(name.clone());
    st.builder.add_camera(name, world, p.yfov, aspect);
    Ok(())
}

/// The placements `EXT_mesh_gpu_instancing` gives the node's mesh (in the node's space, before
/// its own transform), or `None` without the extension. Missing attributes default to the
/// identity; their counts must agree.
fn gpu_instances(ctx: &Ctx, node: &gltf::Node) -> Result<Option<Vec<DMat4>>> {
    const EXT: &str = "EXT_mesh_gpu_instancing";
    let i = node.index();
    let Some(ext) =
        (ctx.doc.as_json().nodes[i].extensions.as_ref()).and_then(|e| e.others.get(EXT))
    else {
        return Ok(None);
    };
    let at = format!("nodes[{i}].extensions.{EXT}");
    let attrs = ext
        .get("attributes")
        .and_then(|a| a.as_object())
        .ok_or_else(|| ctx.bad(&at, "no attributes object"))?;
    let accessor = |name: &str| -> Result<Option<gltf::Accessor>> {
        let Some(v) = attrs.get(name) else {
            return Ok(None);
        };
        let el = format!("{at}.attributes.{name}");
        let idx = v
            .as_u64()
            .ok_or_else(|| ctx.bad(&el, "not an accessor index"))?;
        ctx.doc
            .accessors()
            .nth(idx as usize)
            .map(Some)
            .ok_or_else(|| ctx.bad(&el, format!("accessor {idx} does not exist")))
    };
    let read3 = |name: &str| -> Result<Option<Vec<[f32; 3]>>> {
        accessor(name)?
            .map(|a| ctx.read_vecs::<3>(&a, &format!("{at}.attributes.{name}")))
            .transpose()
    };
    let t = read3("TRANSLATION")?;
    let s = read3("SCALE")?;
    let r = accessor("ROTATION")?
        .map(|a| ctx.read_vecs::<4>(&a, &format!("{at}.attributes.ROTATION")))
        .transpose()?;
    let lens = [
        t.as_ref().map(Vec::len),
        s.as_ref().map(Vec::len),
        r.as_ref().map(Vec::len),
    ];
    let n = lens.iter().flatten().copied().max().unwrap_or(0);
    if lens.iter().flatten().any(|&l| l != n) {
        return Err(ctx.bad(&at, "TRANSLATION, ROTATION and SCALE have different counts"));
    }
    (0..n)
        .map(|k| {
            let v = |a: &Option<Vec<[f32; 3]>>, d: f64| {
                a.as_ref()
                    .map_or(DVec3::splat(d), |a| DVec3::from(a[k].map(f64::from)))
            };
            let q = r.as_ref().map_or(DQuat::IDENTITY, |r| {
                let [x, y, z, w] = r[k].map(f64::from);
                DQuat::from_xyzw(x, y, z, w)
            });
            let len = q.length();
            if !(len.is_finite() && len > 1e-9) {
                return Err(ctx.bad(
                    format!("{at}.attributes.ROTATION[{k}]"),
                    "the rotation quaternion is zero or not finite",
                ));
            }
            let m = DMat4::from_scale_rotation_translation(v(&s, 1.0), q / len, v(&t, 0.0));
            if !m.is_finite() {
                return Err(ctx.bad(format!("{at}[{k}]"), "the transform has non-finite values"));
            }
            Ok(m)
        })
        .collect::<Result<Vec<_>>>()
        .map(Some)
}
