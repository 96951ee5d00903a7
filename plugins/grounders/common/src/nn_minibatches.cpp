// The paper's minibatch ranges: end index strictly below n.
#include "strata/nn/minibatches.hpp"

namespace strata::nn {

std::vector<std::pair<int, int>> paper_minibatches(int n, int batch_size) {
  std::vector<std::pair<int, int>> batches;
  if (n <= 0 || batch_size <= 0) return batches;
  if (n <= batch_size) return {{0, n}};
  for (int begin = 0; begin + batch_size < n; begin += batch_size) {
    batches.emplace_back(begin, begin + batch_size);
  }
  return batches;
}

}  // namespace strata::nn
