#pragma once
/// @file
/// Tokenisation shared by every grounder, for training and for use.

#include <string>
#include <string_view>
#include <vector>

#include "strata/export.hpp"

namespace strata {

enum class TokenizerMode : int {
  kWhitespace = 0,  ///< the paper's protocol: split on spaces, nothing else
  kNormalized = 1,  ///< raw user text: lowercase, punctuation dropped, digits to words
};

/// Splits text into tokens. kNormalized: ASCII-lowercases, replaces invalid UTF-8 and control
/// characters by spaces, splits off and drops punctuation (keeps in-word apostrophes), maps
/// pure-digit tokens 0..10 (and 90, 180) to words. Never throws. At most `max_tokens` tokens.
STRATA_EXPORT std::vector<std::string> tokenize(std::string_view text, TokenizerMode mode,
                                                std::size_t max_tokens = 512);

}  // namespace strata
