//! Allocator tuning for the recompute's short-lived results.

/// Asks glibc's malloc to keep memory that results free, once per process.
///
/// A full recompute hands out about 1.5 MB of fresh vectors (the default record and FRF), and
/// the result before it, dropped, frees as much. glibc returns free memory at the top of its
/// heap to the system once more than its trim threshold lies there (128 KiB at first; once a
/// freed mmapped block has raised its mmap threshold to that block's size, up to 32 MiB, twice
/// that), so each recompute faulted its result's pages back in one by one: 14 % of its time
/// natively (perf, `fracride-cli bench`). Freeing one untouched 16 MiB block raises the
/// thresholds to 16 and 32 MiB. Elsewhere (other C libraries, wasm's allocator, which never
/// returns memory) there is nothing to do.
pub(super) fn keep_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        static ONCE: std::sync::Once = std::sync::Once::new();
        ONCE.call_once(|| drop(std::hint::black_box(Vec::<u8>::with_capacity(16 << 20))));
    }
}
