// How the process hands freed memory back to the operating system.
//
// MueLu rebuilds its hierarchy every few solves, and each rebuild frees and allocates the
// hierarchy's matrices, tens of megabytes on a large system. glibc serves blocks above its mmap
// threshold (128 KiB at first, adapting up to 32 MiB) by fresh mmaps and trims the heap top
// above 128 KiB, so each rebuild page-faults its buffers in again. Keeping freed memory in the
// heap trades a slightly higher resident high-water mark for a cheaper set-up (docs/solvers.md,
// "MueLu settings and why", memory between rebuilds; docs/performance.md, "The 262k step").
#pragma once

namespace fipsph {

// Serves every allocation from the heap (no per-block mmap) and returns the heap's top to the
// system only above 1 GiB free. Call once at the start of main, before anything allocates
// much. A user's MALLOC_MMAP_MAX_ / MALLOC_TRIM_THRESHOLD_ environment variables are
// overridden; FIPSPH_MALLOC_DEFAULT=1 in the environment keeps glibc's own policy instead (0 or
// unset: this one). Throws std::invalid_argument, naming the variable, for any other value.
void keepFreedMemoryMapped();

}  // namespace fipsph
