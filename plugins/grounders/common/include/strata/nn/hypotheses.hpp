#pragma once
/// @file
/// Turning network outputs into the ranked GroundingHypothesis list of Grounder::ground().

#include <array>
#include <vector>

#include "strata/export.hpp"
#include "strata/grounder.hpp"
#include "strata/nn/label_space.hpp"

namespace strata::nn {

/// One softmax over all classes (Single-RNN): the top `k`, most probable first.
STRATA_EXPORT std::vector<GroundingHypothesis> rank_joint_classes(
    const LabelSpace& labels, const std::vector<double>& class_probabilities, int k);

/// Multi models: top-1 is greedy (argmax level, then argmax in that level's head; probability
/// p(level) * p(label | level)); the rest follow by that joint probability. Levels without
/// classes are ignored. `label_probabilities[l]` follows labels.level_classes(l).
STRATA_EXPORT std::vector<GroundingHypothesis> rank_level_first(
    const LabelSpace& labels, const std::array<double, kNumLevels>& level_probabilities,
    const std::array<std::vector<double>, kNumLevels>& label_probabilities, int k);

}  // namespace strata::nn
