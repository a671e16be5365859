//! The process's heap settings (Linux with glibc only; elsewhere nothing changes).
//!
//! A command such as `cauer reduce` allocates and frees many dense matrices, each larger than
//! glibc's default mmap threshold, and touches them once. With the defaults every such matrix
//! is a fresh `mmap` whose pages fault in one by one (about 2,500 faults, a quarter of the run
//! at n = 200) and are unmapped on free. The settings below keep freed memory in the process,
//! serve it from one heap for every thread, grow that heap in large steps, and ask the kernel
//! for transparent huge pages on it (one fault per 2 MiB instead of per 4 KiB). They change
//! only where memory comes from, never a result. Their cost when no large matrix is allocated
//! is a few 4 KiB pages touched at start (the heap is grown by a 1 MiB block written once:
//! `cauer --version` takes 207 page faults against 202 without the settings); the rest of the
//! reserved address space is not touched.

/// How far the heap grows at each extension, and the region advised for huge pages first.
#[cfg(all(target_os = "linux", target_env = "gnu"))]
const TOP_PAD: usize = 64 << 20;

/// The size of a transparent huge page on x86-64 and aarch64 (4 KiB base pages).
#[cfg(all(target_os = "linux", target_env = "gnu"))]
const HUGE_PAGE: usize = 2 << 20;

/// Applies the settings; call it once, first thing in `main`, before any thread starts.
/// Returns whether glibc accepted all four allocator settings.
#[cfg(all(target_os = "linux", target_env = "gnu"))]
pub fn tune() -> bool {
    // SAFETY: `mallopt`, `sbrk(0)`, `malloc`/`free` of a block we own and `madvise` on pages
    // of our own heap are all defined for any argument values used here; failures only leave
    // the defaults in place (each return value is advisory).
    unsafe {
        // Allocations up to 32 MiB (glibc's largest threshold) come from the heap; freed memory
        // is returned to the kernel only above 1 GiB of free space at the top.
        let accepted = [
            libc::mallopt(libc::M_ARENA_MAX, 1),
            libc::mallopt(libc::M_MMAP_THRESHOLD, 32 << 20),
            libc::mallopt(libc::M_TRIM_THRESHOLD, 1 << 30),
            libc::mallopt(libc::M_TOP_PAD, TOP_PAD as libc::c_int),
        ]
        .iter()
        .all(|&ok| ok == 1);
        // Grow the heap once now, so that the region the next matrices will use exists, and
        // advise it for huge pages.
        let start = libc::sbrk(0) as usize;
        // The write keeps the compiler from removing the allocation.
        let block = libc::malloc(1 << 20).cast::<u8>();
        if !block.is_null() {
            block.write_volatile(0);
            libc::free(block.cast());
        }
        let end = libc::sbrk(0) as usize;
        let from = start.div_ceil(HUGE_PAGE) * HUGE_PAGE;
        let to = end / HUGE_PAGE * HUGE_PAGE;
        if to > from {
            libc::madvise(from as *mut libc::c_void, to - from, libc::MADV_HUGEPAGE);
        }
        accepted
    }
}

/// Elsewhere the allocator's defaults stay.
#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
pub fn tune() -> bool {
    false
}

#[cfg(test)]
mod tests {
    /// glibc accepts the settings (a rejected value, for example a threshold outside the range
    /// this glibc allows, would silently keep the slow defaults), and allocation works after.
    #[test]
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    fn glibc_accepts_the_settings() {
        assert!(super::tune());
        let v = vec![1.0f64; 1 << 20];
        assert_eq!(v.iter().sum::<f64>(), (1 << 20) as f64);
    }
}
