#include <atomic>
#include <mutex>

#include "strata/nn/ensemble.hpp"
#include "strata/parallel_for.hpp"

namespace strata::nn {

void train_ensemble(
    const EnsembleTraining& training,
    const std::function<void(int member, Random* random, const std::function<void()>& end_epoch)>&
        train_member) {
  const std::int64_t total =
      static_cast<std::int64_t>(training.members) * training.epochs * training.steps_per_epoch;
  std::atomic<std::int64_t> done{0};
  std::mutex progress_mutex;
  parallel_for(training.members, training.threads, [&](int member) {
    Random random(training.seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(member));
    const auto end_epoch = [&]() {
      const std::int64_t now = done += training.steps_per_epoch;
      if (training.progress) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        training.progress(now, total);
      }
    };
    train_member(member, &random, end_epoch);
  });
}

}  // namespace strata::nn
