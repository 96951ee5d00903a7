// See allocator_tuning.hpp for why.
#include <malloc.h>

#include <mutex>

#include "strata/nn/allocator_tuning.hpp"

namespace strata::nn {

void tune_allocator_for_training() {
  static std::once_flag once;
  std::call_once(once, []() {
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
  });
}

}  // namespace strata::nn
