// libFuzzer target: the shared tokenizer (both modes) and IBM2 grounding of arbitrary bytes.
// Checks the contracts: no crash, token cap honoured, no empty or space-holding tokens,
// rankings cover every candidate with probabilities in [0, 1] that sum to 1.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "strata/text.hpp"
#include "strata_ibm2/ibm2_model.hpp"

namespace {

const strata::ibm2::Ibm2Model& model() {
  static const strata::ibm2::Ibm2Model trained = [] {
    strata::TrainingData data;
    data.inventory.classes = {{strata::Level::kL0, "goNorth"},
                              {strata::Level::kL0, "agentInRoom agent0 roomIsRed"},
                              {strata::Level::kL1, "agentInRegion agent0 door0"},
                              {strata::Level::kL2, "blockInRegion block0 roomIsBlue"},
                              {strata::Level::kL2, "agentInRegion agent0 roomIsGreen"}};
    data.examples = {
        {"go up one", strata::Level::kL0, "goNorth"},
        {"Go down 4 squares.", strata::Level::kL0, "agentInRoom agent0 roomIsRed"},
        {"walk to the right door", strata::Level::kL1, "agentInRegion agent0 door0"},
        {"take the chair to the blue room", strata::Level::kL2, "blockInRegion block0 roomIsBlue"},
        {"go to the green room", strata::Level::kL2, "agentInRegion agent0 roomIsGreen"}};
    strata::ibm2::ModelSettings settings;
    settings.schedule = {3, 3};
    return strata::ibm2::Ibm2Model::train(data, settings, nullptr);
  }();
  return trained;
}

void check(bool condition) {
  if (!condition) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const strata::TokenizerMode mode :
       {strata::TokenizerMode::kWhitespace, strata::TokenizerMode::kNormalized}) {
    const std::vector<std::string> tokens = strata::tokenize(text, mode, 64);
    check(tokens.size() <= 64);
    for (const std::string& token : tokens) {
      check(!token.empty());
      check(token.find(' ') == std::string::npos && token.find('\n') == std::string::npos);
    }
  }
  for (const auto scorer :
       {strata::ibm2::ScorerKind::kAdditive, strata::ibm2::ScorerKind::kLikelihood,
        strata::ibm2::ScorerKind::kSampled}) {
    const std::vector<strata::ibm2::RankedClass> ranked = model().rank(text, scorer, 20);
    if (ranked.empty()) continue;  // no tokens
    check(ranked.size() == model().inventory().classes.size());
    double total = 0.0;
    for (const strata::ibm2::RankedClass& entry : ranked) {
      check(entry.probability >= 0.0 && entry.probability <= 1.0 && !std::isnan(entry.probability));
      total += entry.probability;
    }
    check(std::fabs(total - 1.0) < 1e-6);
  }
  return 0;
}
