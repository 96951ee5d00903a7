#pragma once
/// @file
/// The classes a neural grounder predicts: the tagged (level, label) inventory in its fixed
/// order, plus each level's own sub-list (the Multi models' per-level heads).

#include <array>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "strata/export.hpp"
#include "strata/grounder.hpp"
#include "strata/level.hpp"
#include "strata/model_file.hpp"

namespace strata::nn {

class STRATA_EXPORT LabelSpace {
 public:
  LabelSpace() = default;
  /// The inventory's classes; an empty inventory is replaced by the examples' classes in order
  /// of first appearance. Throws std::invalid_argument naming the example (index, level, label)
  /// whose class is not in a non-empty inventory, or on a duplicated class.
  static LabelSpace from_training_data(const TrainingData& data);
  explicit LabelSpace(std::vector<std::pair<Level, std::string>> classes);

  int size() const { return static_cast<int>(classes_.size()); }
  const std::pair<Level, std::string>& at(int class_index) const;
  std::optional<int> find(Level level, const std::string& label) const;

  /// Global class indices of `level`'s classes, in inventory order.
  const std::vector<int>& level_classes(Level level) const;
  /// Position of a global class inside its level's list.
  int index_in_level(int class_index) const { return index_in_level_.at(class_index); }

  void write(BinaryWriter* writer) const;
  static LabelSpace read(BinaryReader* reader);

 private:
  std::vector<std::pair<Level, std::string>> classes_;
  std::map<std::pair<int, std::string>, int> index_;
  std::array<std::vector<int>, kNumLevels> level_classes_;
  std::vector<int> index_in_level_;
};

}  // namespace strata::nn
