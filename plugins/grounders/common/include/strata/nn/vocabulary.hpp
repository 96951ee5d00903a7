#pragma once
/// @file
/// Word ids for the neural grounders: 0 = <<PAD>>, 1 = <<UNK>>, then the training words in order
/// of first appearance (deterministic; the paper used arbitrary set order).

#include <string>
#include <unordered_map>
#include <vector>

#include "strata/export.hpp"
#include "strata/model_file.hpp"

namespace strata::nn {

class STRATA_EXPORT Vocabulary {
 public:
  static constexpr int kPadding = 0;
  static constexpr int kUnknown = 1;

  Vocabulary();
  static Vocabulary build(const std::vector<std::vector<std::string>>& token_lists);

  int id(const std::string& word) const;
  std::vector<int> ids(const std::vector<std::string>& tokens) const;
  int size() const { return static_cast<int>(words_.size()); }
  const std::string& word(int id) const { return words_.at(static_cast<std::size_t>(id)); }

  void write(BinaryWriter* writer) const;
  /// Throws ModelFileError on a malformed word list.
  static Vocabulary read(BinaryReader* reader);

 private:
  void add(const std::string& word);
  std::vector<std::string> words_;
  std::unordered_map<std::string, int> index_;
};

}  // namespace strata::nn
