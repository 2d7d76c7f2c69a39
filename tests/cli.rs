//! The command line as a user meets it: the default render, `compare` as a measurement, and
//! clear one-line errors that leave existing outputs alone.

use std::path::PathBuf;
use std::process::{Command, Output};

#[path = "support/scratch.rs"]
mod scratch;

const ROOM: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/room.gltf");

fn snell(args: &[&str], cwd: Option<&PathBuf>) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_snell"));
    c.args(args);
    if let Some(d) = cwd {
        c.current_dir(d);
    }
    c.output().expect("run snell")
}

fn dir(name: &str) -> PathBuf {
    scratch::fresh(&format!("snell-cli-{name}"))
}

fn json_field(json: &str, key: &str) -> f64 {
    let i = json
        .find(&format!("\"{key}\""))
        .unwrap_or_else(|| panic!("{key} in {json}"));
    let rest = &json[i + key.len() + 2..];
    let rest = rest.trim_start_matches([':', ' ']);
    let end = rest.find([',', '}']).unwrap();
    rest[..end].trim().parse().unwrap()
}

#[test]
fn no_arguments_renders_the_built_in_scene_into_the_current_directory() {
    let d = dir("default");
    let out = snell(&[], Some(&d));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("512×512") && stderr.contains("rays/s"),
        "summary line: {stderr}"
    );
    let (film, _) = snell::output::exr::read_film(&d.join("render.exr")).unwrap();
    assert_eq!((film.width(), film.height()), (512, 512));
    assert_eq!(film.nonfinite_count(), 0);
    assert!(film.mean_rgb()[0] > 0.01);
    assert!(image::open(d.join("render.png")).is_ok());
}

#[test]
fn compare_measures_zero_against_itself_and_the_noise_between_seeds() {
    let d = dir("compare");
    let a = d.join("a.exr");
    let b = d.join("b.exr");
    for (p, seed) in [(&a, "0"), (&b, "1")] {
        let o = snell(
            &[
                "render",
                ROOM,
                "--width",
                "64",
                "--spp",
                "16",
                "--seed",
                seed,
                "--quiet",
                "-o",
                p.to_str().unwrap(),
            ],
            None,
        );
        assert!(o.status.success());
    }
    let same = snell(
        &[
            "compare",
            a.to_str().unwrap(),
            a.to_str().unwrap(),
            "--json",
        ],
        None,
    );
    assert!(same.status.success());
    let js = String::from_utf8_lossy(&same.stdout).to_string();
    assert_eq!(json_field(&js, "rmse"), 0.0);
    assert_eq!(json_field(&js, "block_rel_error"), 0.0);
    let noise = snell(
        &[
            "compare",
            a.to_str().unwrap(),
            b.to_str().unwrap(),
            "--json",
            "--heatmap",
            d.join("h.png").to_str().unwrap(),
        ],
        None,
    );
    assert!(noise.status.success());
    let js = String::from_utf8_lossy(&noise.stdout).to_string();
    let block = json_field(&js, "block_rel_error");
    assert!(block > 0.0 && block < 0.1, "seed noise {block}");
    assert!((json_field(&js, "brightness_ratio") - 1.0).abs() < 0.02);
    assert!(d.join("h.png").exists());
    // --max-relmse turns the measurement into a verdict.
    let strict = snell(
        &[
            "compare",
            a.to_str().unwrap(),
            b.to_str().unwrap(),
            "--max-relmse",
            "0",
        ],
        None,
    );
    assert_eq!(strict.status.code(), Some(3));
}

fn assert_one_line_error(o: &Output, code: i32, needle: &str) {
    assert_eq!(
        o.status.code(),
        Some(code),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let err = String::from_utf8_lossy(&o.stderr);
    let lines: Vec<&str> = err.lines().filter(|l| !l.starts_with("warning")).collect();
    assert_eq!(lines.len(), 1, "one line: {err}");
    assert!(
        lines[0].starts_with("error: ") && lines[0].contains(needle),
        "{err}"
    );
    assert!(!err.contains("panicked"));
}

#[test]
fn bad_input_is_one_located_line_and_leaves_the_output_alone() {
    let d = dir("errors");
    let out = d.join("keep.exr");
    std::fs::write(&out, b"previous render").unwrap();
    let o = out.to_str().unwrap();
    let missing = d.join("missing.gltf");
    assert_one_line_error(
        &snell(&["render", missing.to_str().unwrap(), "-o", o], None),
        2,
        "missing.gltf",
    );
    let broken = d.join("broken.gltf");
    std::fs::write(&broken, b"{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [").unwrap();
    assert_one_line_error(
        &snell(&["render", broken.to_str().unwrap(), "-o", o], None),
        2,
        "broken.gltf",
    );
    let dark = d.join("dark.obj");
    std::fs::write(&dark, b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    assert_one_line_error(
        &snell(&["render", dark.to_str().unwrap(), "-o", o], None),
        2,
        "--point-light",
    );
    assert_one_line_error(
        &snell(
            &[
                "render", ROOM, "--width", "100000", "--height", "100000", "-o", o,
            ],
            None,
        ),
        2,
        "GiB",
    );
    assert_one_line_error(
        &snell(&["render", ROOM, "--camera", "nope", "-o", o], None),
        2,
        "Camera",
    );
    assert_eq!(std::fs::read(&out).unwrap(), b"previous render");
    let leftovers: Vec<_> = std::fs::read_dir(&d)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp"))
        .collect();
    assert!(leftovers.is_empty());
}

#[test]
fn width_alone_keeps_the_camera_aspect_and_crop_renders_a_window() {
    let d = dir("size");
    let p = d.join("w.exr");
    let o = snell(
        &[
            "render",
            ROOM,
            "--width",
            "40",
            "--spp",
            "1",
            "--crop",
            "8,4,24,20",
            "--quiet",
            "-o",
            p.to_str().unwrap(),
        ],
        None,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (film, _) = snell::output::exr::read_film(&p).unwrap();
    assert_eq!((film.full_width, film.full_height), (40, 40));
    assert_eq!(film.window, [8, 4, 24, 20]);
}

// ---------------------------------------------------------------------------------------------
// The bad-input battery (issue 7): every malformed file made from the shipped room, through the
// binary: exit code 2, one located line on stderr, no panic, the old output untouched, no
// temporary file left.
// ---------------------------------------------------------------------------------------------

const MODELS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models");

/// One broken input: the files to write, which one to render, and what the message must name.
struct Case {
    name: &'static str,
    files: Vec<(String, Vec<u8>)>,
    render: String,
    /// The element the message must name (besides the file).
    element: &'static str,
    /// The file the message must name (default: `render`).
    names: Option<String>,
}

fn room_json() -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(format!("{MODELS}/room.gltf")).unwrap()).unwrap()
}

fn room_bin() -> Vec<u8> {
    std::fs::read(format!("{MODELS}/room.bin")).unwrap()
}

/// The room with its JSON edited by `edit` (and its .bin by `edit_bin`).
fn gltf_case(
    name: &'static str,
    element: &'static str,
    edit: impl FnOnce(&mut serde_json::Value),
    edit_bin: impl FnOnce(&serde_json::Value, &mut Vec<u8>),
) -> Case {
    let mut j = room_json();
    edit(&mut j);
    let mut bin = room_bin();
    edit_bin(&j, &mut bin);
    Case {
        name,
        files: vec![
            ("room.gltf".into(), serde_json::to_vec(&j).unwrap()),
            ("room.bin".into(), bin),
        ],
        render: "room.gltf".into(),
        element,
        names: None,
    }
}

/// Byte offset in the .bin of element 0 of accessor `a`.
fn accessor_offset(j: &serde_json::Value, a: usize) -> usize {
    let acc = &j["accessors"][a];
    let bv = &j["bufferViews"][acc["bufferView"].as_u64().unwrap() as usize];
    (bv["byteOffset"].as_u64().unwrap_or(0) + acc["byteOffset"].as_u64().unwrap_or(0)) as usize
}

fn attribute(j: &serde_json::Value, semantic: &str) -> usize {
    j["meshes"][0]["primitives"][0]["attributes"][semantic]
        .as_u64()
        .unwrap() as usize
}

/// A .glb of the room (JSON chunk + BIN chunk).
fn room_glb() -> Vec<u8> {
    let mut j = room_json();
    let bin = room_bin();
    j["buffers"] = serde_json::json!([{ "byteLength": bin.len() }]);
    let mut text = serde_json::to_vec(&j).unwrap();
    while !text.len().is_multiple_of(4) {
        text.push(b' ');
    }
    let mut bin_chunk = bin;
    while !bin_chunk.len().is_multiple_of(4) {
        bin_chunk.push(0);
    }
    let total = 12 + 8 + text.len() + 8 + bin_chunk.len();
    let mut g = Vec::new();
    g.extend(b"glTF");
    g.extend(2u32.to_le_bytes());
    g.extend((total as u32).to_le_bytes());
    g.extend((text.len() as u32).to_le_bytes());
    g.extend(b"JSON");
    g.extend(text);
    g.extend((bin_chunk.len() as u32).to_le_bytes());
    g.extend(b"BIN\0");
    g.extend(bin_chunk);
    g
}

fn obj_case(name: &'static str, element: &'static str, obj: &str, mtl: Option<&str>) -> Case {
    let mut files = vec![("scene.obj".to_string(), obj.as_bytes().to_vec())];
    if let Some(m) = mtl {
        files.push(("scene.mtl".into(), m.as_bytes().to_vec()));
    }
    Case {
        name,
        files,
        render: "scene.obj".into(),
        element,
        names: None,
    }
}

const TRI: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

fn battery() -> Vec<Case> {
    let text = std::fs::read(format!("{MODELS}/room.gltf")).unwrap();
    let mut cases = vec![
        Case {
            name: "truncated JSON",
            files: vec![("room.gltf".into(), text[..text.len() / 2].to_vec())],
            render: "room.gltf".into(),
            element: "line ",
            names: None,
        },
        Case {
            name: "invalid JSON",
            files: vec![(
                "room.gltf".into(),
                b"{\"asset\": {\"version\": 2.0,}}".to_vec(),
            )],
            render: "room.gltf".into(),
            element: "line ",
            names: None,
        },
        Case {
            name: "empty file",
            files: vec![("room.gltf".into(), Vec::new())],
            render: "room.gltf".into(),
            element: "",
            names: None,
        },
    ];
    let glb = room_glb();
    let mut bad_magic = glb.clone();
    bad_magic[..4].copy_from_slice(b"glTX");
    let mut bad_version = glb.clone();
    bad_version[4] = 7;
    let mut long_chunk = glb.clone();
    long_chunk[12..16].copy_from_slice(&(1u32 << 30).to_le_bytes());
    let mut long_total = glb.clone();
    long_total[8..12].copy_from_slice(&u32::MAX.to_le_bytes());
    let short_bin_chunk = glb[..glb.len() - 1000].to_vec();
    for (name, bytes) in [
        ("GLB bad magic", bad_magic),
        ("GLB bad version", bad_version),
        ("GLB chunk length beyond the file", long_chunk),
        ("GLB total length beyond the file", long_total),
        ("GLB truncated BIN chunk", short_bin_chunk),
    ] {
        cases.push(Case {
            name,
            files: vec![("room.glb".into(), bytes)],
            render: "room.glb".into(),
            element: "",
            names: None,
        });
    }
    cases.push(Case {
        name: "missing .bin",
        files: vec![("room.gltf".into(), text.clone())],
        render: "room.gltf".into(),
        element: "buffers[0]",
        names: None,
    });
    cases.push(gltf_case(
        "short .bin",
        "buffers[0]",
        |_| {},
        |_, b| b.truncate(1000),
    ));
    cases.push(gltf_case(
        "accessor out of its buffer view",
        "(accessor 0)",
        |j| j["accessors"][0]["byteOffset"] = 40.into(),
        |_, _| {},
    ));
    cases.push(gltf_case(
        "buffer view out of its buffer",
        "bufferViews[0]",
        |j| j["bufferViews"][0]["byteOffset"] = 1_000_000.into(),
        |_, _| {},
    ));
    cases.push(gltf_case(
        "indices out of range",
        "indices",
        |j| {
            for a in ["POSITION", "NORMAL"] {
                let i = attribute(j, a);
                j["accessors"][i]["count"] = 2.into();
            }
        },
        |_, _| {},
    ));
    cases.push(gltf_case(
        "absurd accessor count",
        "(accessor 0)",
        |j| j["accessors"][0]["count"] = 4_000_000_000u64.into(),
        |_, _| {},
    ));
    cases.push(gltf_case(
        "NaN position",
        "POSITION",
        |_| {},
        |j, b| {
            let o = accessor_offset(j, attribute(j, "POSITION"));
            b[o..o + 4].copy_from_slice(&f32::NAN.to_le_bytes());
        },
    ));
    cases.push(gltf_case(
        "infinite normal",
        "NORMAL",
        |_| {},
        |j, b| {
            let o = accessor_offset(j, attribute(j, "NORMAL")) + 4;
            b[o..o + 4].copy_from_slice(&f32::INFINITY.to_le_bytes());
        },
    ));
    cases.push(gltf_case(
        "unsupported required extension",
        "KHR_draco_mesh_compression",
        |j| {
            j["extensionsUsed"]
                .as_array_mut()
                .unwrap()
                .push("KHR_draco_mesh_compression".into());
            j["extensionsRequired"]
                .as_array_mut()
                .unwrap()
                .push("KHR_draco_mesh_compression".into());
        },
        |_, _| {},
    ));
    cases.push(gltf_case(
        "node cycle",
        "node",
        |j| {
            j["nodes"][0]["children"] = serde_json::json!([1]);
            j["nodes"][1]["children"] = serde_json::json!([0]);
        },
        |_, _| {},
    ));
    for (name, yfov) in [
        ("yfov 0", 0.0),
        ("yfov negative", -0.5),
        ("yfov pi", std::f64::consts::PI),
        ("yfov 4", 4.0),
    ] {
        cases.push(gltf_case(
            name,
            "camera",
            |j| j["cameras"][0]["perspective"]["yfov"] = yfov.into(),
            |_, _| {},
        ));
    }
    cases.push(gltf_case(
        "empty scene",
        "scene",
        |j| j["scenes"][0]["nodes"] = serde_json::json!([]),
        |_, _| {},
    ));
    cases.push(gltf_case(
        "node index out of range",
        "scenes[0]",
        |j| j["scenes"][0]["nodes"] = serde_json::json!([0, 99]),
        |_, _| {},
    ));
    cases.push(gltf_case(
        "material index out of range",
        "material",
        |j| j["meshes"][0]["primitives"][0]["material"] = 99.into(),
        |_, _| {},
    ));
    cases.push(gltf_case(
        "missing texture file",
        "images[0]",
        |j| {
            j["images"] = serde_json::json!([{ "uri": "missing.png" }]);
            j["textures"] = serde_json::json!([{ "source": 0 }]);
            j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] =
                serde_json::json!({ "index": 0 });
        },
        |_, _| {},
    ));
    let mut unreadable = gltf_case(
        "unreadable image",
        "images[0]",
        |j| {
            j["images"] = serde_json::json!([{ "uri": "broken.png" }]);
            j["textures"] = serde_json::json!([{ "source": 0 }]);
            j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] =
                serde_json::json!({ "index": 0 });
        },
        |_, _| {},
    );
    unreadable.files.push((
        "broken.png".into(),
        b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR".to_vec(),
    ));
    cases.push(unreadable);

    // ---- OBJ / MTL ----
    cases.push(obj_case(
        "face with a missing vertex",
        "line 4",
        &format!("{TRI}f 1 2 4\n"),
        None,
    ));
    cases.push(obj_case(
        "face with vertex 0",
        "line 4",
        &format!("{TRI}f 0 1 2\n"),
        None,
    ));
    cases.push(obj_case(
        "face with a missing normal",
        "line 4",
        &format!("{TRI}f 1//1 2//1 3//1\n"),
        None,
    ));
    cases.push(obj_case(
        "NaN vertex",
        "line 2",
        "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n",
        None,
    ));
    cases.push(obj_case(
        "infinite normal",
        "line 4",
        &format!("{TRI}vn 0 inf 0\nf 1//1 2//1 3//1\n"),
        None,
    ));
    cases.push(obj_case(
        "malformed number",
        "line 1",
        "v 0 0 zero\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
        None,
    ));
    cases.push(obj_case("no geometry", "scene", "# nothing\n", None));
    let mut c = obj_case(
        "bad MTL line",
        "line 2",
        &format!("mtllib scene.mtl\n{TRI}usemtl m\nf 1 2 3\n"),
        Some("newmtl m\nKd 1 x 1\n"),
    );
    c.names = Some("scene.mtl".into());
    cases.push(c);
    let mut c = obj_case(
        "OBJ missing texture file",
        "line 3",
        &format!("mtllib scene.mtl\n{TRI}usemtl m\nf 1 2 3\n"),
        Some("newmtl m\nKd 1 1 1\nmap_Kd missing.png\n"),
    );
    c.names = Some("scene.mtl".into());
    cases.push(c);
    let mut c = obj_case(
        "OBJ unreadable image",
        "line 3",
        &format!("mtllib scene.mtl\n{TRI}usemtl m\nf 1 2 3\n"),
        Some("newmtl m\nKd 1 1 1\nmap_Kd broken.jpg\n"),
    );
    c.files
        .push(("broken.jpg".into(), b"\xff\xd8\xff\xe0 not really".to_vec()));
    c.names = Some("scene.mtl".into());
    cases.push(c);
    cases
}

#[test]
fn every_malformed_input_is_one_located_line_with_exit_code_2() {
    let mut failures = Vec::new();
    for (k, case) in battery().into_iter().enumerate() {
        let d = dir(&format!("battery-{k}"));
        for (name, bytes) in &case.files {
            std::fs::write(d.join(name), bytes).unwrap();
        }
        let out = d.join("keep.exr");
        std::fs::write(&out, b"previous render").unwrap();
        let scene = d.join(&case.render);
        let o = snell(
            &[
                "render",
                scene.to_str().unwrap(),
                "--width",
                "16",
                "--spp",
                "1",
                "--point-light",
                "0,1,0,1",
                "-o",
                out.to_str().unwrap(),
            ],
            None,
        );
        let err = String::from_utf8_lossy(&o.stderr).into_owned();
        let lines: Vec<&str> = err.lines().filter(|l| !l.starts_with("warning")).collect();
        let file = case.names.clone().unwrap_or(case.render.clone());
        let ok = o.status.code() == Some(2)
            && lines.len() == 1
            && lines[0].starts_with("error: ")
            && lines[0].contains(&file)
            && lines[0].contains(case.element)
            && !err.contains("panicked")
            && std::fs::read(&out).unwrap() == b"previous render"
            && std::fs::read_dir(&d).unwrap().count() == case.files.len() + 1;
        if !ok {
            failures.push(format!(
                "{}: exit {:?}, stderr: {}",
                case.name,
                o.status.code(),
                err.trim()
            ));
        }
        eprintln!("{:>36}: {}", case.name, lines.first().unwrap_or(&""));
    }
    assert!(failures.is_empty(), "\n{}", failures.join("\n"));
}

#[test]
fn absurd_sizes_and_sample_counts_are_refused_before_allocating() {
    let d = dir("absurd");
    let out = d.join("keep.exr");
    std::fs::write(&out, b"previous render").unwrap();
    let o = out.to_str().unwrap();
    let run = |extra: &[&str]| {
        let mut a = vec!["render", ROOM, "-o", o];
        a.extend_from_slice(extra);
        snell(&a, None)
    };
    // The film would need terabytes: refused with the figure, at once.
    let t = std::time::Instant::now();
    assert_one_line_error(
        &run(&["--width", "1000000", "--height", "1000000"]),
        2,
        "GiB",
    );
    assert_one_line_error(&run(&["--width", "60000", "--height", "60000"]), 2, "GiB");
    assert_one_line_error(&run(&["--width", "0"]), 2, "at least 1");
    assert_one_line_error(&run(&["--spp", "0"]), 2, "--spp");
    assert_one_line_error(&run(&["--spp", "1000000000"]), 2, "--spp");
    // Beyond u32: clap's error, reduced to one line.
    assert_one_line_error(&run(&["--width", "99999999999"]), 2, "--width");
    assert_one_line_error(
        &run(&["--sample-range", "0..1000", "--spp", "8"]),
        2,
        "--sample-range",
    );
    assert!(t.elapsed() < std::time::Duration::from_secs(20));
    assert_eq!(std::fs::read(&out).unwrap(), b"previous render");
    assert_eq!(std::fs::read_dir(&d).unwrap().count(), 1);
}

/// Renders an OBJ (which has no camera or light) tiny and fast, from above, lit by a point
/// light, with `extra` flags.
fn render_lit_obj(scene: &std::path::Path, out: &std::path::Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "render",
        scene.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--look-from",
        "0,2,2",
        "--look-at",
        "0,0,0",
        "--point-light",
        "0,1,0,1",
        "--spp",
        "1",
        "--width",
        "16",
    ];
    args.extend_from_slice(extra);
    snell(&args, None)
}

/// Recoverable oddities render, each with one warning that counts what was done.
#[test]
fn recoverable_oddities_render_with_counted_warnings() {
    let d = dir("oddities");
    // Two degenerate triangles, a line, a point, no normals, and a missing .mtl.
    let obj = "mtllib gone.mtl\nv -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nv 2 0 0\n\
               f 1 2 3\nf 1 3 4\nf 1 1 2\nf 2 2 2\nl 1 2\np 3\n";
    let scene = d.join("odd.obj");
    std::fs::write(&scene, obj).unwrap();
    let out = d.join("odd.exr");
    let o = render_lit_obj(&scene, &out, &[]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(out.exists());
    let warns: Vec<&str> = err.lines().filter(|l| l.starts_with("warning")).collect();
    let has = |needles: &[&str]| warns.iter().any(|w| needles.iter().all(|n| w.contains(n)));
    assert!(has(&["gone.mtl", "not found"]), "{err}");
    assert!(has(&["2", "degenerate"]), "{err}");
    assert!(has(&["line"]), "{err}");
    assert!(has(&["point"]), "{err}");
    // An OBJ without `vn` asks for flat shading by the format's definition: no warning.

    // glTF: lines and points primitives skipped, missing normals computed.
    let mut j = room_json();
    let prim = j["meshes"][0]["primitives"][0].clone();
    let mut lines = prim.clone();
    lines["mode"] = 1.into();
    let mut points = prim.clone();
    points["mode"] = 0.into();
    j["meshes"][0]["primitives"] = serde_json::json!([prim, lines, points]);
    j["meshes"][1]["primitives"][0]["attributes"]
        .as_object_mut()
        .unwrap()
        .remove("NORMAL");
    std::fs::write(d.join("odd.gltf"), serde_json::to_vec(&j).unwrap()).unwrap();
    std::fs::write(d.join("room.bin"), room_bin()).unwrap();
    let out = d.join("odd-gltf.exr");
    let o = snell(
        &[
            "render",
            d.join("odd.gltf").to_str().unwrap(),
            "--width",
            "16",
            "--spp",
            "1",
            "-o",
            out.to_str().unwrap(),
        ],
        None,
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let warns: Vec<&str> = err.lines().filter(|l| l.starts_with("warning")).collect();
    let has = |needles: &[&str]| warns.iter().any(|w| needles.iter().all(|n| w.contains(n)));
    assert!(has(&["2 point/line primitive(s) skipped"]), "{err}");
    assert!(has(&["1 primitive(s) without NORMAL"]), "{err}");
}

/// `--quiet` hides the progress bar and the summary line, not the loader's warnings;
/// `--log-level error` hides those too, and `info` adds a line on what was loaded.
#[test]
fn warnings_survive_quiet_and_log_level_error_silences_them() {
    let d = dir("log-level");
    let scene = d.join("w.obj");
    std::fs::write(
        &scene,
        "mtllib gone.mtl\nv -1 0 -1\nv 1 0 -1\nv 1 0 1\nf 1 2 3\n",
    )
    .unwrap();
    let out = d.join("w.exr");
    let render = |extra: &[&str]| {
        let o = render_lit_obj(&scene, &out, &[&["--quiet"], extra].concat());
        let err = String::from_utf8_lossy(&o.stderr).into_owned();
        assert!(o.status.success(), "{err}");
        err
    };
    let missing_mtl = |err: &str| {
        err.lines()
            .any(|l| l.starts_with("warning: ") && l.contains("gone.mtl"))
    };
    let quiet = render(&[]);
    assert!(missing_mtl(&quiet), "{quiet}");
    assert!(!quiet.contains("rays/s"), "no summary line: {quiet}");
    let silent = render(&["--log-level", "error"]);
    assert!(silent.trim().is_empty(), "{silent}");
    let info = render(&["--log-level", "info"]);
    assert!(missing_mtl(&info), "{info}");
    assert!(info.lines().any(|l| l.starts_with("info: ")), "{info}");

    // `info` lists the warnings in its report, unless told errors only.
    let report = |extra: &[&str]| {
        let mut args = vec!["info", scene.to_str().unwrap()];
        args.extend_from_slice(extra);
        let o = snell(&args, None);
        assert!(o.status.success());
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    assert!(report(&[]).contains("gone.mtl"));
    assert!(!report(&["--log-level", "error"]).contains("gone.mtl"));
}
