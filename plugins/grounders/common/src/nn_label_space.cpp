// The tagged (level, label) classes and their per-level sub-lists.
#include <stdexcept>

#include "strata/nn/label_space.hpp"

namespace strata::nn {

LabelSpace::LabelSpace(std::vector<std::pair<Level, std::string>> classes)
    : classes_(std::move(classes)) {
  index_in_level_.resize(classes_.size());
  for (std::size_t i = 0; i < classes_.size(); ++i) {
    const auto& [level, label] = classes_[i];
    const int level_index = static_cast<int>(level);
    if (level_index < 0 || level_index >= kNumLevels) {
      throw std::invalid_argument("label class " + std::to_string(i) + " has level " +
                                  std::to_string(level_index) + ", expected 0..2");
    }
    if (!index_.emplace(std::make_pair(level_index, label), static_cast<int>(i)).second) {
      throw std::invalid_argument("label inventory repeats class (" + to_string(level) + ", '" +
                                  label + "') at position " + std::to_string(i));
    }
    index_in_level_[i] = static_cast<int>(level_classes_[level_index].size());
    level_classes_[level_index].push_back(static_cast<int>(i));
  }
}

LabelSpace LabelSpace::from_training_data(const TrainingData& data) {
  if (!data.inventory.classes.empty()) {
    LabelSpace space(data.inventory.classes);
    for (std::size_t i = 0; i < data.examples.size(); ++i) {
      const TrainingExample& example = data.examples[i];
      if (!space.find(example.level, example.label)) {
        throw std::invalid_argument("training example " + std::to_string(i) + " ('" + example.text +
                                    "') has class (" + to_string(example.level) + ", '" +
                                    example.label + "'), which is not in the inventory");
      }
    }
    return space;
  }
  std::vector<std::pair<Level, std::string>> classes;
  std::map<std::pair<int, std::string>, int> seen;
  for (const TrainingExample& example : data.examples) {
    const auto key = std::make_pair(static_cast<int>(example.level), example.label);
    if (seen.emplace(key, 0).second) classes.emplace_back(example.level, example.label);
  }
  return LabelSpace(std::move(classes));
}

const std::pair<Level, std::string>& LabelSpace::at(int class_index) const {
  return classes_.at(static_cast<std::size_t>(class_index));
}

std::optional<int> LabelSpace::find(Level level, const std::string& label) const {
  const auto found = index_.find(std::make_pair(static_cast<int>(level), label));
  if (found == index_.end()) return std::nullopt;
  return found->second;
}

const std::vector<int>& LabelSpace::level_classes(Level level) const {
  return level_classes_.at(static_cast<std::size_t>(level));
}

void LabelSpace::write(BinaryWriter* writer) const {
  writer->u64(classes_.size());
  for (const auto& [level, label] : classes_) {
    writer->u32(static_cast<std::uint32_t>(level));
    writer->str(label);
  }
}

LabelSpace LabelSpace::read(BinaryReader* reader) {
  const std::uint64_t count = reader->u64();
  std::vector<std::pair<Level, std::string>> classes;
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::uint32_t level = reader->u32();
    std::string label = reader->str();
    if (level >= static_cast<std::uint32_t>(kNumLevels)) {
      throw ModelFileError("model label class " + std::to_string(i) + " has level " +
                           std::to_string(level) + ", expected 0..2");
    }
    classes.emplace_back(static_cast<Level>(level), std::move(label));
  }
  try {
    return LabelSpace(std::move(classes));
  } catch (const std::invalid_argument& error) {
    throw ModelFileError(std::string("model label classes: ") + error.what());
  }
}

}  // namespace strata::nn
