#pragma once
/// @file
/// Reader for the paper's parallel corpus format (per-level .en / .ml / .commands files).

#include <array>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "strata/export.hpp"
#include "strata/grounder.hpp"
#include "strata/level.hpp"

namespace strata {

class STRATA_EXPORT CorpusError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One level's data in file order.
struct CorpusLevel {
  std::vector<TrainingExample> examples;  ///< lifted labels
  std::vector<std::string> commands;      ///< the level's label inventory, lifted, in file order
};

/// A corpus: L0, L1 and L2 (any level may be empty in a user corpus).
struct STRATA_EXPORT Corpus {
  std::filesystem::path directory;
  std::array<CorpusLevel, kNumLevels> levels;

  /// The tagged inventory in the paper's order: L0's commands, then L1's, then L2's.
  LabelInventory inventory() const;
  /// All examples, L0 then L1 then L2, each in file order.
  std::vector<TrainingExample> all_examples() const;
  std::size_t size() const;
};

/// The paper's cross-validation order (cv_order.json): per level, file line indices.
struct CvOrder {
  std::array<std::vector<std::size_t>, kNumLevels> fig5;
  std::array<std::vector<std::size_t>, kNumLevels> fig4_ibm2;
};

/// Reads L0/L1/L2 .en, .ml and .commands from `directory`. Labels in .ml may be lifted
/// (roomIsRed) or grounded (room0); grounded ones are lifted with the paper's map
/// (room0=roomIsRed, room1=roomIsGreen, room2=roomIsBlue). Throws CorpusError naming the file
/// and line on mismatched line counts or malformed labels. A level whose files are absent is
/// left empty; a directory with no level at all is an error.
STRATA_EXPORT Corpus read_corpus(const std::filesystem::path& directory);

/// Reads cv_order.json in `directory`; nullopt when absent. Throws CorpusError if malformed.
STRATA_EXPORT std::optional<CvOrder> read_cv_order(const std::filesystem::path& directory);

/// The corpus directory to use: `explicit_dir` if non-empty, else $STRATA_CORPUS, else
/// ../shared/data/glamdp relative to the current directory or the source tree. Empty if none.
STRATA_EXPORT std::filesystem::path locate_paper_corpus(const std::filesystem::path& explicit_dir = {});

/// The paper's lifted<->grounded room map for the classic world.
STRATA_EXPORT std::string lift_paper_label(const std::string& grounded_label);
STRATA_EXPORT std::string ground_paper_label(const std::string& lifted_label);

}  // namespace strata
