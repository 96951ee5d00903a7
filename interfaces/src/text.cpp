// Tokenisation: whitespace (the paper's protocol) or normalised (raw user text).
#include "strata/text.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace strata {

namespace {

// Length of the valid UTF-8 sequence at `i`, or 0 if it is invalid.
std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const unsigned char lead = static_cast<unsigned char>(text[i]);
  std::size_t length = 0;
  if (lead < 0x80) return 1;
  if ((lead & 0xE0) == 0xC0 && lead >= 0xC2) length = 2;
  else if ((lead & 0xF0) == 0xE0) length = 3;
  else if ((lead & 0xF8) == 0xF0 && lead <= 0xF4) length = 4;
  else return 0;
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return 0;
  }
  return length;
}

// ASCII classes without the locale calls (only single bytes below 0x80 reach these).
bool is_ascii_digit(unsigned char c) { return c >= '0' && c <= '9'; }
bool is_ascii_alnum(unsigned char c) {
  return is_ascii_digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
char ascii_lower(unsigned char c) {
  return static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
}

const char* digit_word(const std::string& token) {
  static const std::array<const char*, 11> kWords = {"zero", "one", "two",   "three", "four", "five",
                                                     "six",  "seven", "eight", "nine",  "ten"};
  if (token.size() <= 2) {
    bool digits = !token.empty();
    for (const char c : token) digits = digits && std::isdigit(static_cast<unsigned char>(c));
    if (digits) {
      const int value = std::stoi(token);
      if (value <= 10) return kWords[value];
    }
  }
  if (token == "90") return "ninety";
  if (token == "180") return "one_eighty";
  return nullptr;
}

void push_token(std::string* current, std::vector<std::string>* tokens, std::size_t max_tokens) {
  if (current->empty()) return;
  // Strip apostrophes at the ends ('red' -> red) but keep them inside (don't).
  std::size_t begin = 0;
  std::size_t end = current->size();
  while (begin < end && (*current)[begin] == '\'') ++begin;
  while (end > begin && (*current)[end - 1] == '\'') --end;
  std::string token = current->substr(begin, end - begin);
  current->clear();
  if (token.empty() || tokens->size() >= max_tokens) return;
  if (const char* word = digit_word(token)) token = word;
  tokens->push_back(std::move(token));
}

}  // namespace

std::vector<std::string> tokenize(std::string_view text, TokenizerMode mode, std::size_t max_tokens) {
  std::vector<std::string> tokens;
  tokens.reserve(std::min<std::size_t>(max_tokens, 16));
  std::string current;
  if (mode == TokenizerMode::kWhitespace) {
    for (const char c : text) {
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        if (!current.empty() && tokens.size() < max_tokens) tokens.push_back(current);
        current.clear();
      } else {
        current += c;
      }
    }
    if (!current.empty() && tokens.size() < max_tokens) tokens.push_back(current);
    return tokens;
  }
  std::size_t i = 0;
  while (i < text.size() && tokens.size() < max_tokens) {
    const std::size_t length = utf8_sequence_length(text, i);
    if (length == 0) {  // invalid byte: a separator
      push_token(&current, &tokens, max_tokens);
      ++i;
      continue;
    }
    if (length > 1) {  // non-ASCII letters are kept as part of a word
      current.append(text.substr(i, length));
      i += length;
      continue;
    }
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (is_ascii_alnum(c)) {
      // Split between letters and digits ("down1" -> down one, "x4" -> x four).
      if (!current.empty()) {
        const bool previous_digit = is_ascii_digit(static_cast<unsigned char>(current.back()));
        if (previous_digit != is_ascii_digit(c) && current.back() != '\'') {
          push_token(&current, &tokens, max_tokens);
        }
      }
      current += ascii_lower(c);
    } else if (c == '\'') {
      current += '\'';
    } else {
      push_token(&current, &tokens, max_tokens);
    }
    ++i;
  }
  push_token(&current, &tokens, max_tokens);
  return tokens;
}

}  // namespace strata
