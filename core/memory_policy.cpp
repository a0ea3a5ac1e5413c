#include "core/memory_policy.hpp"

#include <malloc.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace fipsph {

void keepFreedMemoryMapped() {
  if (const char* keep = std::getenv("FIPSPH_MALLOC_DEFAULT")) {
    const std::string value = keep;
    if (value == "1") return;
    if (value != "0" && !value.empty())
      throw std::invalid_argument("environment variable FIPSPH_MALLOC_DEFAULT='" + value +
                                  "': allowed 0 (keep freed memory in the heap, the default) or 1 "
                                  "(glibc's own policy)");
  }
  mallopt(M_MMAP_MAX, 0);                 // no block gets its own mapping (glibc falls back
                                          // to mmap if the heap cannot grow)
  mallopt(M_TRIM_THRESHOLD, 1 << 30);     // bytes free at the heap top before it is returned
}

}  // namespace fipsph
