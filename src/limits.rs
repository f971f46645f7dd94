//! The limits every command of `mdof` runs within: an address space of at most
//! [`ADDRESS_SPACE_BYTES`] (RLIMIT_AS), so that no input can make the process take the
//! machine's memory, and the memory budgets of the work inside it stay under that limit (a
//! budget is refused as a clear error long before an allocation would fail and abort).

/// The address space a command may use: 3 GiB.
pub const ADDRESS_SPACE_BYTES: u64 = 3 << 30;

/// Lower the soft limit of the process's address space to [`ADDRESS_SPACE_BYTES`] (never
/// raising a lower limit already set). Where the system has no such limit nothing is done.
pub fn limit_address_space() {
    #[cfg(target_os = "linux")]
    // SAFETY: getrlimit and setrlimit read and write one plain struct owned here.
    unsafe {
        let mut current = libc::rlimit {
            rlim_cur: 0,
            rlim_max: 0,
        };
        if libc::getrlimit(libc::RLIMIT_AS, &mut current) != 0 {
            return;
        }
        let wanted = ADDRESS_SPACE_BYTES.min(current.rlim_max);
        if current.rlim_cur > wanted {
            let limit = libc::rlimit {
                rlim_cur: wanted,
                rlim_max: current.rlim_max,
            };
            libc::setrlimit(libc::RLIMIT_AS, &limit);
        }
    }
}

/// Let a command that asked for `bytes` of memory for its analysis have them: the analysis's
/// budget, and the soft limit of the address space that much and 1 GiB more (up to the hard
/// limit), for the program, the input and the report.
pub fn allow_memory(bytes: u64) {
    mdof_analysis::budgets::set_memory_bytes(bytes);
    #[cfg(target_os = "linux")]
    // SAFETY: getrlimit and setrlimit read and write one plain struct owned here.
    unsafe {
        let mut current = libc::rlimit {
            rlim_cur: 0,
            rlim_max: 0,
        };
        if libc::getrlimit(libc::RLIMIT_AS, &mut current) != 0 {
            return;
        }
        let wanted = bytes.saturating_add(1 << 30).min(current.rlim_max);
        if current.rlim_cur < wanted {
            let limit = libc::rlimit {
                rlim_cur: wanted,
                rlim_max: current.rlim_max,
            };
            libc::setrlimit(libc::RLIMIT_AS, &limit);
        }
    }
}

/// The soft limit of the process's address space in bytes; None when unlimited.
pub fn address_space() -> Option<u64> {
    #[cfg(target_os = "linux")]
    // SAFETY: getrlimit writes one plain struct owned here.
    unsafe {
        let mut current = libc::rlimit {
            rlim_cur: 0,
            rlim_max: 0,
        };
        if libc::getrlimit(libc::RLIMIT_AS, &mut current) == 0
            && current.rlim_cur != libc::RLIM_INFINITY
        {
            return Some(current.rlim_cur);
        }
    }
    None
}
