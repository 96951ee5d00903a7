#pragma once
// Things a command names that the grounder has never read of: "bring the lamp to the red room",
// "go to the kitchen". Such a word is no object noun, no colour and no word of the corpus, so
// the network reads it as an unknown word and, without this check, reads the rest of the
// command confidently ("go to the red room"): the robot would do something the user did not ask.

#include <functional>
#include <string>
#include <vector>

#include "strata/world.hpp"
#include "strata_lifted/mentions.hpp"

namespace strata::lifted {

/// A noun phrase headed by a word the grounder never read.
struct UnknownNoun {
  std::string phrase;    ///< the phrase after its determiner: "lamp", "red lamp"
  bool carried = false;  ///< the object of a verb of carrying ("bring", "push", "pick up")
};

/// The noun phrases of `tokens` (lower-case words) that name a thing the robot is to carry (a
/// determiner after a verb of carrying: "bring the lamp", "pick up a vase") or to go to or by
/// ("the" after a preposition of place or a verb of finding: "to the kitchen", "near the sofa",
/// "enter the hall"), end where the phrase does (a preposition, conjunction, direction or the
/// end: at most three words; a phrase before a place noun, "the kitchen door", is the place's)
/// and whose last word may name a thing (names_a_thing) but is neither an object noun of
/// `lexicon` or `map`, nor `known` (a word the model read in training), nor one edit from one
/// (`near_known`: a typo of a known word is not a new thing), nor two known words run together.
std::vector<UnknownNoun> unknown_nouns(const std::vector<std::string>& tokens, const WorldMap& map,
                                       const Lexicon& lexicon,
                                       const std::function<bool(const std::string&)>& known,
                                       const std::function<bool(const std::string&)>& near_known);

/// The refusal for a command naming `found` in `map`: "no lamp here; objects: red chair, yellow
/// basket", with the rooms too when a phrase may name a place ("no kitchen here; rooms: red,
/// green; objects: ..."). In a world of one block a carried phrase is that block (people name
/// the one object loosely: the paper's chair is "the doll", "the duck") and is left out; empty
/// when nothing is left.
std::string refuse_unknown_nouns(const std::vector<UnknownNoun>& found, const WorldMap& map);

}  // namespace strata::lifted
