//! OBJ + MTL loader on arbitrary bytes: it must return `Ok` or a located `Err`, never panic,
//! hang or allocate without bound.
//!
//! Input layout (see `snell_fuzz::split`): the `.obj` text, then the text every
//! `mtllib` resolves to.
#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let (obj, mtl) = snell_fuzz::split(data);
    let read = |_: &Path| Ok(mtl.to_vec());
    let _ = snell::scene::obj::load_from_memory(
        Path::new("/nonexistent-fuzz-dir/fuzz.obj"),
        obj,
        &read,
        &snell::scene::LoadOptions::default(),
    );
});
