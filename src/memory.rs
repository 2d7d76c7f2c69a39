//! The process's allocator policy: large blocks go back to the system when they are freed.
//!
//! glibc's malloc raises its mmap threshold each time a large mmapped block is freed (up to
//! 32 MiB), so after the first few it serves large blocks from the heap, where freed memory
//! stays resident. Loading and building a big scene frees hundreds of megabytes of such
//! temporaries (the BVH build's peak is about 3× what the scene and BVH keep), and on the
//! 1 M-triangle mesh the resident set after the build was 117 bytes per triangle for 72
//! bytes of live arrays. With the threshold fixed, every block of 256 KiB or more is mapped
//! on its own and unmapped when freed.

/// Fixes glibc's mmap threshold at 256 KiB (a no-op with other C libraries). Call it once,
/// before the first large allocation; the `snell` binary does so at start-up.
pub fn return_large_frees_to_the_system() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        extern "C" {
            fn mallopt(param: i32, value: i32) -> i32;
        }
        // glibc's malloc.h: M_MMAP_THRESHOLD. Setting it also turns off the dynamic rise.
        const M_MMAP_THRESHOLD: i32 = -3;
        // SAFETY: mallopt only changes allocator parameters; it takes no pointers.
        unsafe {
            mallopt(M_MMAP_THRESHOLD, 256 * 1024);
        }
    }
}
