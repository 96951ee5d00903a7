// Word <-> id map with <<PAD>> = 0 and <<UNK>> = 1.
#include <string>

#include "strata/nn/vocabulary.hpp"

namespace strata::nn {

Vocabulary::Vocabulary() {
  add("<<PAD>>");
  add("<<UNK>>");
}

void Vocabulary::add(const std::string& word) {
  if (index_.emplace(word, static_cast<int>(words_.size())).second) words_.push_back(word);
}

Vocabulary Vocabulary::build(const std::vector<std::vector<std::string>>& token_lists) {
  Vocabulary vocabulary;
  for (const auto& tokens : token_lists) {
    for (const std::string& token : tokens) vocabulary.add(token);
  }
  return vocabulary;
}

int Vocabulary::id(const std::string& word) const {
  const auto found = index_.find(word);
  return found == index_.end() ? kUnknown : found->second;
}

std::vector<int> Vocabulary::ids(const std::vector<std::string>& tokens) const {
  std::vector<int> result;
  result.reserve(tokens.size());
  for (const std::string& token : tokens) result.push_back(id(token));
  return result;
}

void Vocabulary::write(BinaryWriter* writer) const {
  writer->u64(words_.size());
  for (const std::string& word : words_) writer->str(word);
}

Vocabulary Vocabulary::read(BinaryReader* reader) {
  const std::uint64_t count = reader->u64();
  Vocabulary vocabulary;
  vocabulary.words_.clear();
  vocabulary.index_.clear();
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::string word = reader->str();
    if (!vocabulary.index_.emplace(word, static_cast<int>(i)).second) {
      throw ModelFileError("model vocabulary repeats the word '" + word + "' (entry " +
                           std::to_string(i) + ")");
    }
    vocabulary.words_.push_back(word);
  }
  if (vocabulary.size() < 2 || vocabulary.words_[kPadding] != "<<PAD>>" ||
      vocabulary.words_[kUnknown] != "<<UNK>>") {
    throw ModelFileError("model vocabulary does not start with <<PAD>>, <<UNK>>");
  }
  return vocabulary;
}

}  // namespace strata::nn
