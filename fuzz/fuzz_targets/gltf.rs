//! glTF / GLB loader on arbitrary bytes: it must return `Ok` or a located `Err`, never panic,
//! hang or allocate without bound.
//!
//! Input layout (see `snell_fuzz::split`): the asset (`.gltf` JSON or `.glb`), then the
//! bytes every external URI (`.bin`, images) resolves to.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let (asset, resource) = snell_fuzz::split(data);
    let resources = |_: &str| Some(resource.to_vec());
    let _ = snell::scene::gltf::load_from_memory(
        "fuzz.gltf",
        asset,
        &resources,
        &snell::scene::LoadOptions::default(),
    );
});
