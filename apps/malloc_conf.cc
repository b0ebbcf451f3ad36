// jemalloc's configuration for the tirefit binary, read by jemalloc at its
// first allocation (https://jemalloc.net/jemalloc.3.html, "TUNING"; the
// MALLOC_CONF environment variable still overrides it).
//
// thp:always backs the heap with transparent huge pages (the kernel's
// "madvise" mode, Debian's default, gives them only to memory that asks):
// a 1.26 M-row fit touches ~80 MB of fresh columns, and each 4 kB page
// faulted in costs ~11 us on the AMD VM, 0.2 s of a 0.5 s run; with 2 MB
// pages it takes 2.5 k faults instead of 20 k. The decay times of -1 keep
// freed pages for reuse instead of returning them and faulting them in
// again: a tirefit process is short, or (batch) reuses the same sizes.

extern "C" {
// NOLINTNEXTLINE: the name and type jemalloc looks up.
const char* malloc_conf = "thp:always,metadata_thp:auto,dirty_decay_ms:-1,muzzy_decay_ms:-1";
}
