// Ranking network outputs into grounding hypotheses.
#include <algorithm>
#include <numeric>

#include "strata/nn/hypotheses.hpp"

namespace strata::nn {

namespace {

std::vector<GroundingHypothesis> top_k(const LabelSpace& labels,
                                       const std::vector<double>& probabilities, int k,
                                       int forced_first) {
  std::vector<int> order(probabilities.size());
  std::iota(order.begin(), order.end(), 0);
  // Stable on ties: the earlier inventory class first, so results never depend on sort details.
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return probabilities[a] > probabilities[b]; });
  if (forced_first >= 0) {
    order.erase(std::find(order.begin(), order.end(), forced_first));
    order.insert(order.begin(), forced_first);
  }
  std::vector<GroundingHypothesis> result;
  for (const int index : order) {
    if (static_cast<int>(result.size()) >= k) break;
    const auto& [level, label] = labels.at(index);
    result.push_back({level, label, std::clamp(probabilities[index], 0.0, 1.0), {}});
  }
  return result;
}

}  // namespace

std::vector<GroundingHypothesis> rank_joint_classes(const LabelSpace& labels,
                                                    const std::vector<double>& class_probabilities,
                                                    int k) {
  if (k <= 0 || labels.size() == 0) return {};
  return top_k(labels, class_probabilities, k, -1);
}

std::vector<GroundingHypothesis> rank_level_first(
    const LabelSpace& labels, const std::array<double, kNumLevels>& level_probabilities,
    const std::array<std::vector<double>, kNumLevels>& label_probabilities, int k) {
  if (k <= 0 || labels.size() == 0) return {};
  // Levels without classes cannot be predicted; renormalise over the rest.
  std::array<double, kNumLevels> level = level_probabilities;
  double total = 0.0;
  for (int l = 0; l < kNumLevels; ++l) {
    if (labels.level_classes(static_cast<Level>(l)).empty()) level[l] = 0.0;
    total += level[l];
  }
  int best_level = -1;
  for (int l = 0; l < kNumLevels; ++l) {
    level[l] = total > 0.0 ? level[l] / total : 0.0;
    if (labels.level_classes(static_cast<Level>(l)).empty()) continue;
    if (best_level < 0 || level[l] > level[best_level]) best_level = l;
  }
  std::vector<double> joint(static_cast<std::size_t>(labels.size()), 0.0);
  int greedy = -1;
  double greedy_label = -1.0;
  for (int l = 0; l < kNumLevels; ++l) {
    const std::vector<int>& classes = labels.level_classes(static_cast<Level>(l));
    for (std::size_t i = 0; i < classes.size(); ++i) {
      const double p_label = label_probabilities[l][i];
      joint[classes[i]] = level[l] * p_label;
      if (l == best_level && p_label > greedy_label) {
        greedy_label = p_label;
        greedy = classes[i];
      }
    }
  }
  return top_k(labels, joint, k, greedy);
}

}  // namespace strata::nn
