#pragma once
/// @file
/// Training allocates and frees the same few hundred-kilobyte activation buffers thousands of
/// times a second. glibc's default policy returns such memory to the kernel on every free and
/// faults it back in on the next allocation, which tripled training time in measurements; this
/// raises the mmap and trim thresholds (process-wide, once) so freed buffers are reused.

#include "strata/export.hpp"

namespace strata::nn {

STRATA_EXPORT void tune_allocator_for_training();

}  // namespace strata::nn
