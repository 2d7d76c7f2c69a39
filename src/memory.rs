//! The process's allocator policy: large blocks go back to the system when they are freed.
//!
//! glibc's malloc raises its mmap threshold each time a large mmapped block is freed (up to
//! 32 MiB), so after the first few it serves large blocks from the heap, where freed memory
//! stays resident. Loading and building a big scene frees hundreds of megabytes of such
//! temporaries (the BVH build's peak is about 4× what the scene and BVH keep). On the
//! 1 M-triangle mesh (`snell bench`'s memory probe) the resident set after the build was
//! 168–180 bytes per triangle for 72 bytes of live arrays, 91–94 after `malloc_trim`; with
//! the threshold fixed it is 74, and `malloc_trim` finds nothing left to return. Every
//! block of 256 KiB or more is now mapped on its own and unmapped when freed.

/// Fixes glibc's mmap threshold at 256 KiB (a no-op with other C libraries). Call it once,
/// before the first large allocation; the `snell` binary does so at start-up.
pub fn return_large_frees_to_the_system() {
    // Setting M_MMAP_THRESHOLD also turns off its dynamic rise (glibc's mallopt(3)).
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only changes allocator parameters; it takes no pointers.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 256 * 1024);
    }
}

/// The `snell` binary's global allocator: the system allocator, with blocks of 4 MiB or more
/// marked for transparent huge pages (`madvise(MADV_HUGEPAGE)`, Linux).
///
/// The BVH build touches about 300 bytes of temporaries per triangle, and every 4 KiB page
/// of them costs a page fault; rays on a large mesh walk nodes and triangles spread over
/// tens of megabytes, and every 4 KiB page costs a TLB entry. Where the kernel's policy is
/// `madvise` (the Debian default), only marked memory gets 2 MiB pages.
pub struct LargePages;

#[cfg(target_os = "linux")]
fn advise_huge(p: *mut u8, size: usize) {
    const HUGE: usize = 2 << 20;
    let start = (p as usize).next_multiple_of(HUGE);
    let end = (p as usize + size) & !(HUGE - 1);
    if end > start {
        // SAFETY: the range lies inside the block just allocated; MADV_HUGEPAGE changes only
        // how the kernel backs it, never its contents (failure is harmless and ignored).
        unsafe {
            libc::madvise(start as *mut libc::c_void, end - start, libc::MADV_HUGEPAGE);
        }
    }
}

#[cfg(not(target_os = "linux"))]
fn advise_huge(_: *mut u8, _: usize) {}

/// Blocks from this size on are marked.
const LARGE: usize = 4 << 20;

/// `p` (a block of `size` bytes just returned by `System`, or null) with the huge-page advice
/// given when it is large.
fn advised(p: *mut u8, size: usize) -> *mut u8 {
    if !p.is_null() && size >= LARGE {
        advise_huge(p, size);
    }
    p
}

// SAFETY: every method forwards to `System` with the same arguments; the advice only touches
// memory of the block being returned.
unsafe impl std::alloc::GlobalAlloc for LargePages {
    unsafe fn alloc(&self, layout: std::alloc::Layout) -> *mut u8 {
        advised(unsafe { std::alloc::System.alloc(layout) }, layout.size())
    }

    unsafe fn alloc_zeroed(&self, layout: std::alloc::Layout) -> *mut u8 {
        advised(
            unsafe { std::alloc::System.alloc_zeroed(layout) },
            layout.size(),
        )
    }

    unsafe fn realloc(&self, p: *mut u8, layout: std::alloc::Layout, size: usize) -> *mut u8 {
        advised(unsafe { std::alloc::System.realloc(p, layout, size) }, size)
    }

    unsafe fn dealloc(&self, p: *mut u8, layout: std::alloc::Layout) {
        unsafe { std::alloc::System.dealloc(p, layout) }
    }
}
