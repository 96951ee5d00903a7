#pragma once
// The paper's published numbers (Arumugam et al., RSS 2017), for comparison in reports/charts.

#include <array>
#include <optional>
#include <string>

namespace strata {

struct PaperAccuracy {
  double level = 0.0;   ///< percent
  double reward = 0.0;  ///< percent
};

/// Fig. 5 (10-fold CV, mean of 3 trials).
inline std::optional<PaperAccuracy> paper_fig5(const std::string& grounder) {
  if (grounder == "ibm2") return PaperAccuracy{79.87, 27.26};
  if (grounder == "multi_nn") return PaperAccuracy{93.51, 36.05};
  if (grounder == "multi_rnn") return PaperAccuracy{95.71, 80.11};
  if (grounder == "single_rnn") return PaperAccuracy{95.91, 80.46};
  return std::nullopt;
}

using LevelMatrix = std::array<std::array<double, 3>, 3>;  ///< [trained on][evaluated on], percent

/// Fig. 4 (train on level X, evaluate on Y; mean of 5 runs).
inline std::optional<LevelMatrix> paper_fig4(const std::string& grounder) {
  if (grounder == "ibm2") {
    return LevelMatrix{{{21.61, 17.20, 21.87}, {9.83, 10.23, 13.90}, {14.94, 12.84, 31.49}}};
  }
  if (grounder == "single_rnn") {
    return LevelMatrix{{{77.67, 28.05, 23.26}, {32.79, 82.99, 74.65}, {14.19, 58.62, 87.91}}};
  }
  return std::nullopt;
}

}  // namespace strata
