#include "core/memory_policy.hpp"

#include <malloc.h>

#include <cstdlib>
#include <cstring>

namespace fipsph {

void keepFreedMemoryMapped() {
  if (const char* keep = std::getenv("FIPSPH_MALLOC_DEFAULT"); keep && std::strcmp(keep, "1") == 0) return;
  mallopt(M_MMAP_MAX, 0);                 // no block gets its own mapping (glibc falls back
                                          // to mmap if the heap cannot grow)
  mallopt(M_TRIM_THRESHOLD, 1 << 30);     // bytes free at the heap top before it is returned
}

}  // namespace fipsph
