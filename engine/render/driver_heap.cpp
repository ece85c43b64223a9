#include "render/driver_heap.h"

#include <mutex>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace isoemp {

void keep_freed_heap_for_gl() {
#if defined(__GLIBC__)
  static std::once_flag once;
  std::call_once(once, [] { mallopt(M_TRIM_THRESHOLD, 256 << 20); });
#endif
}

}  // namespace isoemp
