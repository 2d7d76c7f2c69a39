//! The process's allocator policy: large blocks go back to the system when they are freed.
//!
//! glibc's malloc raises its mmap threshold each time a large mmapped block is freed (up to
//! 32 MiB), so after the first few it serves large blocks from the heap, where freed memory
//! stays resident. Loading and building a big scene frees hundreds of megabytes of such
//! temporaries (the BVH build's peak is about 4× what the scene and BVH keep). On the
//! 1 M-triangle mesh the resident set after the build was 168–180 bytes per triangle for 72
//! bytes of live arrays; with the threshold fixed it is 74. Every block of 256 KiB or more is
//! mapped on its own and unmapped when freed (`docs/design/memory.md`).
//!
//! Nothing asks for transparent huge pages: on the bench host a huge page touched for the
//! first time costs about five times the 4 KiB pages it replaces, which made the 1 M-triangle
//! product's load and build 0.91–1.02 s instead of 0.71–0.75 s, and no render was faster
//! with them (`docs/design/memory.md`).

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
