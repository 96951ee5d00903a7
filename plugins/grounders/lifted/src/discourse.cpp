// Clauses and repetitions of a command (see discourse.hpp).
#include "strata_lifted/discourse.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "strata/text.hpp"
#include "strata_lifted/word_table.hpp"

namespace strata::lifted {
namespace {

// The discourse words, each with its classes: one table lookup per token (these run for every
// token of every command, twice).
constexpr std::uint32_t kConnective = 1;  // a connective of succession by itself
constexpr std::uint32_t kFraming = 2;     // only frames a clause ("first go ...", "... and")
constexpr std::uint32_t kPronoun = 4;     // refers to an object ("then take it to ...")

const WordTable& discourse_words() {
  static const WordTable table = [] {
    WordTable words;
    for (const char* word :
         {"then", "afterwards", "afterward", "finally", "lastly", "subsequently"})
      words.add_bits(word, kConnective);
    for (const char* word :
         {"first", "firstly", "and", "please", "now", "next", "also", "so", "second", "secondly"})
      words.add_bits(word, kFraming);
    for (const char* word : {"it", "them", "its", "itself"}) words.add_bits(word, kPronoun);
    return words;
  }();
  return table;
}

bool is_discourse_word(const std::string& word, std::uint32_t classes) {
  return (discourse_words().get(word, 0) & classes) != 0;
}

// Width of the connective of succession starting at tokens[i], 0 when there is none.
std::size_t connective_at(const std::vector<std::string>& tokens, std::size_t i) {
  const auto word = [&](std::size_t at) -> const std::string& {
    static const std::string none;
    return at < tokens.size() ? tokens[at] : none;
  };
  if (is_discourse_word(word(i), kConnective)) return 1;
  if (word(i) == "after" && (word(i + 1) == "that" || word(i + 1) == "this" ||
                             word(i + 1) == "which" || word(i + 1) == "it"))
    return 2;
  if (word(i) == "followed" && word(i + 1) == "by") return 2;
  if (word(i) == "and" && connective_at(tokens, i + 1) != 0)
    return 1 + connective_at(tokens, i + 1);
  return 0;
}

// Words that only frame a clause ("first go ...", "... and", "please ...").
bool is_framing_word(const std::string& word) {
  return is_discourse_word(word, kFraming);
}

// Sentence ends separate clauses too; the tokenizer drops punctuation, so split first.
constexpr std::string_view kSentenceEnds = ".;!?";

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> clause_spans(
    const std::vector<std::string>& tokens) {
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  // The clause so far is [first, last): connectives end it, framing words are trimmed off.
  const auto close = [&](std::size_t first, std::size_t last) {
    while (first < last && is_framing_word(tokens[first])) ++first;
    while (last > first && is_framing_word(tokens[last - 1])) --last;
    if (first < last) spans.emplace_back(first, last);
  };
  std::size_t first = 0;
  for (std::size_t i = 0; i < tokens.size();) {
    const std::size_t width = connective_at(tokens, i);
    if (width == 0) {
      ++i;
      continue;
    }
    close(first, i);
    i += width;
    first = i;
  }
  close(first, tokens.size());
  return spans;
}

bool is_one_sentence(std::string_view text) {
  return text.find_first_of(kSentenceEnds) == std::string_view::npos;
}

bool refers_by_pronoun(const std::vector<std::string>& tokens) {
  return std::any_of(tokens.begin(), tokens.end(),
                     [](const std::string& token) { return is_discourse_word(token, kPronoun); });
}

bool may_have_clauses(std::string_view text, const std::vector<std::string>& tokens) {
  if (!is_one_sentence(text)) return true;
  for (std::size_t i = 0; i < tokens.size(); ++i)
    if (connective_at(tokens, i) != 0) return true;
  return false;
}

std::vector<std::vector<std::string>> clauses_of(std::string_view text, std::size_t max_tokens) {
  std::vector<std::vector<std::string>> clauses;
  std::size_t used = 0;
  std::size_t begin = 0;
  while (begin <= text.size() && used < max_tokens) {
    std::size_t end = text.find_first_of(kSentenceEnds, begin);
    if (end == std::string_view::npos) end = text.size();
    const std::vector<std::string> tokens =
        tokenize(text.substr(begin, end - begin), TokenizerMode::kNormalized, max_tokens - used);
    used += tokens.size();
    for (const auto& [first, last] : clause_spans(tokens))
      clauses.emplace_back(tokens.begin() + static_cast<std::ptrdiff_t>(first),
                           tokens.begin() + static_cast<std::ptrdiff_t>(last));
    begin = end + 1;
  }
  return clauses;
}

std::vector<std::vector<std::string>> coordinated_parts(const std::vector<std::string>& tokens) {
  std::vector<std::vector<std::string>> parts(1);
  for (const std::string& token : tokens) {
    if (token == "and") {
      if (!parts.back().empty()) parts.emplace_back();
      continue;
    }
    parts.back().push_back(token);
  }
  if (parts.back().empty()) parts.pop_back();
  return parts;
}

namespace {

// The repetition said at tokens[i] ("twice", "three times", "4 steps"): its count and width in
// tokens; width 0 when there is none.
std::pair<int, std::size_t> repetition_at(const std::vector<std::string>& tokens, std::size_t i) {
  static const std::map<std::string, int> numbers = {
      {"one", 1}, {"two", 2},   {"three", 3}, {"four", 4}, {"five", 5},
      {"six", 6}, {"seven", 7}, {"eight", 8}, {"nine", 9}, {"ten", 10}};
  static const std::set<std::string> units = {"times",  "time",   "steps", "step",  "squares",
                                              "square", "spaces", "space", "cells", "cell"};
  if (tokens[i] == "twice") return {2, 1};
  if (tokens[i] == "thrice") return {3, 1};
  const auto number = numbers.find(tokens[i]);
  if (number != numbers.end() && i + 1 < tokens.size() && units.count(tokens[i + 1]) != 0)
    return {number->second, 2};
  return {1, 0};
}

}  // namespace

int repeats_in(const std::vector<std::string>& tokens, int max_repeats) {
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const auto [count, width] = repetition_at(tokens, i);
    if (width != 0) return std::min(count, max_repeats);
  }
  return 1;
}

std::vector<std::string> without_repetitions(const std::vector<std::string>& tokens) {
  std::vector<std::string> kept;
  for (std::size_t i = 0; i < tokens.size();) {
    const std::size_t width = repetition_at(tokens, i).second;
    if (width == 0) kept.push_back(tokens[i]);
    i += std::max<std::size_t>(width, 1);
  }
  return kept;
}

}  // namespace strata::lifted
