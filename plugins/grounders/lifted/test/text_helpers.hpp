#pragma once
// Text helpers the lifted grounder's unit tests share: a command's tokens as the grounder reads
// them, and tokens joined back into text to compare.
#include <string>
#include <vector>

#include "strata/text.hpp"

namespace strata::lifted::testing {

inline std::vector<std::string> words(const std::string& text) {
  return tokenize(text, TokenizerMode::kNormalized, 1000);
}

inline std::string joined(const std::vector<std::string>& tokens) {
  std::string text;
  for (const std::string& token : tokens) text += (text.empty() ? "" : " ") + token;
  return text;
}

}  // namespace strata::lifted::testing
