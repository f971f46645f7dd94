//! The memory of `mdof serve`: each request's share (`--memory-mb`), checked against the
//! address space the process may use, and the memory a finished request freed given back to
//! the system. The allocator is the system's (glibc's malloc, counted by
//! `mdof_algebra::budget::Counting` in the binary): allocators that reserve large regions of
//! address space up front do not fit under the command's address-space limit.

/// The default share of one request, in MiB.
pub const DEFAULT_MEMORY_MB: u64 = 512;

/// Room kept beside the workers' shares and stacks: the program, the server thread, the
/// kept analyses of the folder's problems, the allocator's arenas.
const RESERVED_BYTES: u64 = 640 << 20;

/// Whether `workers` requests of `share` bytes each, with their stacks, fit in an address
/// space of `limit` bytes; the message for the user when they do not.
pub(crate) fn fits(workers: usize, share: u64, limit: u64) -> Result<(), String> {
    let stack = super::pool::STACK_BYTES as u64;
    let needed = (workers as u64)
        .saturating_mul(share.saturating_add(stack))
        .saturating_add(RESERVED_BYTES);
    if needed <= limit {
        return Ok(());
    }
    Err(format!(
        "{workers} worker{} with {} MiB each (and {} MiB of stack) need {} MiB, more than the {} MiB of address space mdof may use: give fewer --workers or a smaller --memory-mb",
        if workers == 1 { "" } else { "s" },
        share >> 20,
        stack >> 20,
        needed >> 20,
        limit >> 20
    ))
}

/// Give the memory freed by the last request back to the system (glibc keeps freed memory
/// in its arenas otherwise, and an idle server would stay at its peak).
pub(crate) fn give_back() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: malloc_trim only releases free memory of the allocator's arenas.
    unsafe {
        libc::malloc_trim(0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shares_are_checked_against_the_address_space() {
        let gib = 1u64 << 30;
        assert!(fits(2, DEFAULT_MEMORY_MB << 20, 3 * gib).is_ok());
        let e = fits(8, DEFAULT_MEMORY_MB << 20, 3 * gib).unwrap_err();
        assert!(e.contains("8 workers with 512 MiB each"), "{e}");
    }
}
