#pragma once
// A command split into its clauses at general discourse connectives of succession ("then",
// "and then", "after that", "afterwards", "finally", sentence ends), and the repetition a clause
// asks for ("twice", "three times"). No knowledge of any world or corpus.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace strata::lifted {

/// The clauses of raw text in order, each tokenised (normalised tokens, as the grounder reads
/// them), without the connectives and without leading markers such as "first" or "and".
/// A text without connectives is one clause.
std::vector<std::vector<std::string>> clauses_of(std::string_view text, std::size_t max_tokens);

/// The clauses of one sentence's tokens (no sentence end inside) as [first, last) positions
/// in `tokens`: what clauses_of() gives for the text of those tokens, without tokenising again.
std::vector<std::pair<std::size_t, std::size_t>> clause_spans(
    const std::vector<std::string>& tokens);

/// Whether clauses_of(`text`) reads `text` as one sentence (no sentence end in it), so that
/// clause_spans() of its tokens are its clauses.
bool is_one_sentence(std::string_view text);

/// Cheap test before clauses_of(): false when `text` (tokenised as `tokens`) surely is one clause.
bool may_have_clauses(std::string_view text, const std::vector<std::string>& tokens);

/// The parts of a clause coordinated by "and" ("put the box in the red room and the basket in
/// the blue room"), each non-empty; one part when there is no "and" between words.
std::vector<std::vector<std::string>> coordinated_parts(const std::vector<std::string>& tokens);

/// How often a clause asks its action to be done: "twice" 2, "three times" 3, "4 steps" 4
/// (digits arrive as words), else 1; at most `max_repeats`.
int repeats_in(const std::vector<std::string>& tokens, int max_repeats);

/// Whether a clause refers to an object by a pronoun ("then take it to ...", "push them ...").
bool refers_by_pronoun(const std::vector<std::string>& tokens);

/// `tokens` without the repetitions repeats_in() reads ("go north twice" -> "go north").
std::vector<std::string> without_repetitions(const std::vector<std::string>& tokens);

}  // namespace strata::lifted
