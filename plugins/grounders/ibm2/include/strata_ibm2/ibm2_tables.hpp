#pragma once
// The parameter tables of IBM Model 2 (spec grounders-and-data.md §4): translation tau(e | f),
// distortion delta(i | j, l, m) and the length model eta(m | l), on integer ids in flat arrays.
//
// Source sentences are machine-language tokens with NULL at position 0 (so i = 0..l); English
// positions are j = 1..m. The tables are plain values so training, scoring and the model file
// share them.

#include <cstddef>
#include <vector>

namespace strata::ibm2 {

/// The floor the paper's M-step applies to every re-estimated parameter.
inline constexpr double kMinProbability = 1e-12;

struct TranslationTable {
  int english_size = 0;        ///< |V_en| of the training text
  int source_size = 0;         ///< NULL, level tags and every ML token of the candidates
  std::vector<double> values;  ///< [e * source_size + f]

  void reset(int english, int source) {
    english_size = english;
    source_size = source;
    values.assign(static_cast<std::size_t>(english) * source, 1.0 / english);
  }
  /// tau(e | f); e < 0 = an English word never seen in training.
  double at(int e, int f) const {
    return e < 0 ? kMinProbability : values[static_cast<std::size_t>(e) * source_size + f];
  }
};

/// delta(i | j, l, m) for the (l, m) pairs seen in training; others are uniform 1/(l+1).
struct DistortionTable {
  int max_source_length = 0;             ///< largest l seen
  int max_english_length = 0;            ///< largest m seen
  std::vector<long long> block_offsets;  ///< [l * (max_m + 1) + m] -> offset, -1 if unseen
  std::vector<double> values;            ///< per block: [(j - 1) * (l + 1) + i]

  long long block(int l, int m) const {
    if (l < 0 || m < 1 || l > max_source_length || m > max_english_length) return -1;
    return block_offsets[static_cast<std::size_t>(l) * (max_english_length + 1) + m];
  }
  double at(int i, int j, int l, int m) const {
    const long long offset = block(l, m);
    if (offset < 0) return 1.0 / (l + 1);
    return values[static_cast<std::size_t>(offset) + static_cast<std::size_t>(j - 1) * (l + 1) + i];
  }
};

/// eta(m | l) = count(l, m) / count(l), unsmoothed: an unseen (l, m) has probability 0.
struct LengthTable {
  int max_source_length = 0;
  int max_english_length = 0;
  std::vector<double> values;  ///< [l * (max_m + 1) + m]

  double at(int l, int m) const {
    if (l < 0 || m < 0 || l > max_source_length || m > max_english_length) return 0.0;
    return values[static_cast<std::size_t>(l) * (max_english_length + 1) + m];
  }
};

struct Ibm2Tables {
  TranslationTable translation;
  DistortionTable distortion;
  LengthTable length;
};

}  // namespace strata::ibm2
