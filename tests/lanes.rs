//! The eight-path loop (`integrator::lanes`) against the one-path loop: on every scene it
//! serves, the same image bit for bit in every layer; on the others, and on CPUs without
//! AVX2, the one-path loop runs. (`tests/render.rs` compares every copy of the render loop;
//! the portable one runs one path at a time.)

use std::path::{Path, PathBuf};

use snell::film::Film;
use snell::render::{self, IntegratorKind, RenderOptions, RenderStats, Setup, SimdLevel};
use snell::scene::{LoadOptions, Scene};

fn repo(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

/// McGuire's scenes, beside the clone as CI has them (`SNELL_SHARED_SCENES` overrides).
fn shared(rel: &str) -> PathBuf {
    std::env::var_os("SNELL_SHARED_SCENES")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo("../shared/scenes"))
        .join(rel)
}

fn load(path: &Path) -> Scene {
    assert!(
        path.exists(),
        "{} is missing: the test needs ../shared/scenes beside the clone",
        path.display()
    );
    snell::scene::load(path, &LoadOptions::default())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn setup(scene: Scene, size: u32, spp: u32, kind: IntegratorKind, seed: u64) -> Setup {
    let camera = scene
        .cameras
        .first()
        .cloned()
        .or_else(|| scene.auto_camera())
        .expect("a scene with geometry");
    Setup {
        scene,
        camera,
        width: size,
        height: size,
        spp,
        integrator: kind,
        max_depth: kind.default_max_depth(),
        seed,
        sampler: Default::default(),
    }
}

fn render(s: &Setup, one_path: bool, threads: usize) -> (Film, RenderStats) {
    render::render(
        s,
        &RenderOptions {
            one_path,
            threads: Some(threads),
            ..Default::default()
        },
    )
    .unwrap()
}

/// Every layer's bits.
fn bits(f: &Film) -> Vec<u32> {
    let mut v: Vec<u32> = f.beauty.iter().flatten().map(|x| x.to_bits()).collect();
    v.extend(f.albedo.iter().flatten().map(|x| x.to_bits()));
    v.extend(f.normal.iter().flatten().map(|x| x.to_bits()));
    v.extend(f.depth.iter().map(|x| x.to_bits()));
    v
}

/// Whether the eight-path loop runs on this CPU: only in the AVX2 copies of the render loop.
fn lanes_here() -> bool {
    let here = render::simd_level() >= SimdLevel::V3;
    if !here {
        eprintln!("note: no AVX2 here, so the one-path loop renders every scene; compared anyway");
    }
    here
}

/// Renders `s` both ways; asserts the lanes served it (on an AVX2 CPU) and the images are
/// equal.
fn same_both_ways(s: &Setup, what: &str) {
    let (one, st1) = render(s, true, 2);
    let (eight, st8) = render(s, false, 2);
    assert!(!st1.lanes, "{what}: the one-path loop was asked for");
    assert_eq!(
        st8.lanes,
        lanes_here(),
        "{what}: the eight-path loop should serve this scene"
    );
    assert!(one.mean_rgb()[0] > 0.0, "{what}: black image");
    assert_eq!(one.nonfinite_count(), 0);
    assert!(bits(&one) == bits(&eight), "{what}: the two loops differ");
}

#[test]
fn the_emissive_room_is_the_same_image_from_both_loops() {
    for (size, spp, seed) in [(48, 16, 1), (37, 9, 12345)] {
        let s = setup(
            load(&repo("models/room-emissive.gltf")),
            size,
            spp,
            IntegratorKind::Path,
            seed,
        );
        same_both_ways(&s, &format!("emissive room {size}² {spp} spp seed {seed}"));
    }
}

#[test]
fn mcguire_empty_box_is_the_same_image_from_both_loops() {
    let name = "CornellBox-Empty-RG.obj";
    let s = setup(
        load(&shared(&format!("cornell-box-mcguire/{name}"))),
        40,
        8,
        IntegratorKind::Path,
        3,
    );
    same_both_ways(&s, name);
}

#[test]
fn the_eight_path_loop_is_the_same_for_any_thread_count_and_sample_range() {
    let s = setup(
        load(&repo("models/room-emissive.gltf")),
        40,
        12,
        IntegratorKind::Path,
        1,
    );
    let (a, sa) = render(&s, false, 1);
    let (b, _) = render(&s, false, 2);
    assert_eq!(sa.lanes, lanes_here());
    assert!(bits(&a) == bits(&b), "one thread against two");
    // Samples 0..5 and 5..12 merged are samples 0..12.
    let part = |r: (u32, u32)| {
        render::render(
            &s,
            &RenderOptions {
                sample_range: Some(r),
                keep_sums: true,
                ..Default::default()
            },
        )
        .unwrap()
        .0
    };
    let (p, q) = (part((0, 5)), part((5, 12)));
    let full = part((0, 12));
    assert_eq!(full.sums.len(), 40 * 40);
    for ((x, y), z) in p.sums.iter().zip(&q.sums).zip(&full.sums) {
        assert_eq!(x.checked_add(y).as_ref(), Some(z));
    }
}

#[test]
fn scenes_the_lanes_do_not_serve_run_the_one_path_loop() {
    // A point light (the lanes sample emissive triangles only), and Whitted.
    let s = setup(
        load(&repo("models/room.gltf")),
        16,
        2,
        IntegratorKind::Path,
        1,
    );
    assert!(!render(&s, false, 2).1.lanes, "point light");
    let s = setup(
        load(&repo("models/room-emissive.gltf")),
        16,
        2,
        IntegratorKind::Whitted,
        1,
    );
    assert!(!render(&s, false, 2).1.lanes, "Whitted");
}
