// A plugin that claims another SDK ABI: the loader must refuse it before constructing anything.
#include <cstdint>
#include <cstdlib>

namespace {
struct FutureDescriptor {
  std::uint32_t abi_version;
  // Whatever a future ABI puts here must never be read by this runtime.
  const char* poison;
};
}  // namespace

extern "C" __attribute__((visibility("default"))) const void* strata_plugin_entry() {
  static const FutureDescriptor descriptor{999, nullptr};
  return &descriptor;
}
