//! How many rays the queries traced: a counter per thread, summed by whoever reports it (the
//! render's statistics, `snell bench`).

use std::cell::Cell;

thread_local! {
    static RAYS: Cell<u64> = const { Cell::new(0) };
}

/// Rays this thread traced since the last call (counted per thread, without contention).
pub fn take_ray_count() -> u64 {
    RAYS.with(|c| c.replace(0))
}

#[inline]
pub(super) fn count_ray() {
    count_rays(1);
}

#[inline]
fn count_rays(n: u64) {
    RAYS.with(|c| c.set(c.get() + n));
}
