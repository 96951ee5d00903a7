// IBM1 bake-in then IBM2, with the paper's online M-step (spec grounders-and-data.md §4.1).
//
// The paper re-estimates every parameter seen so far in the iteration after each sentence pair.
// So a parameter's current value is "seen this iteration ? floored ratio of running counts :
// last iteration's value". Computing that on read gives the same numbers in O(1) per read.
#include "strata_ibm2/ibm2_training.hpp"

#include <algorithm>

namespace strata::ibm2 {

namespace {

class OnlineTranslation {
 public:
  explicit OnlineTranslation(TranslationTable* table)
      : table_(table),
        counts_(table->values.size(), 0.0),
        totals_(table->source_size, 0.0),
        seen_(table->values.size(), 0) {}

  double current(int e, int f) const {
    const std::size_t index = static_cast<std::size_t>(e) * table_->source_size + f;
    if (seen_[index] != 0) return std::max(counts_[index] / totals_[f], kMinProbability);
    return table_->values[index];
  }
  void add(int e, int f, double count) {
    const std::size_t index = static_cast<std::size_t>(e) * table_->source_size + f;
    counts_[index] += count;
    totals_[f] += count;
    seen_[index] = 1;
  }
  void finish_iteration() {
    for (std::size_t index = 0; index < counts_.size(); ++index) {
      if (seen_[index] != 0) {
        const int f = static_cast<int>(index % table_->source_size);
        table_->values[index] = std::max(counts_[index] / totals_[f], kMinProbability);
      }
    }
    std::fill(counts_.begin(), counts_.end(), 0.0);
    std::fill(totals_.begin(), totals_.end(), 0.0);
    std::fill(seen_.begin(), seen_.end(), 0);
  }

 private:
  TranslationTable* table_;
  std::vector<double> counts_;
  std::vector<double> totals_;
  std::vector<char> seen_;
};

// delta(i | j, l, m): counts per entry, totals per row (j, l, m).
class OnlineDistortion {
 public:
  OnlineDistortion(DistortionTable* table, std::vector<long long> row_offsets, std::size_t rows)
      : table_(table),
        row_offsets_(std::move(row_offsets)),
        counts_(table->values.size(), 0.0),
        totals_(rows, 0.0),
        seen_(rows, 0) {}

  /// The running values of one (l, m) block, for English position j (1-based).
  double current(long long block, long long row_base, int i, int j, int l) const {
    const std::size_t row = static_cast<std::size_t>(row_base + j - 1);
    const std::size_t index =
        static_cast<std::size_t>(block + static_cast<long long>(j - 1) * (l + 1) + i);
    if (seen_[row] != 0) return std::max(counts_[index] / totals_[row], kMinProbability);
    return table_->values[index];
  }
  void add(long long block, long long row_base, int i, int j, int l, double count) {
    const std::size_t row = static_cast<std::size_t>(row_base + j - 1);
    counts_[static_cast<std::size_t>(block + static_cast<long long>(j - 1) * (l + 1) + i)] += count;
    totals_[row] += count;
    seen_[row] = 1;
  }
  long long row_base(int l, int m) const {
    return row_offsets_[static_cast<std::size_t>(l) * (table_->max_english_length + 1) + m];
  }
  void finish_iteration() {
    const int max_m = table_->max_english_length;
    for (int l = 0; l <= table_->max_source_length; ++l) {
      for (int m = 1; m <= max_m; ++m) {
        const long long block = table_->block(l, m);
        if (block < 0) continue;
        const long long base = row_base(l, m);
        for (int j = 1; j <= m; ++j) {
          const std::size_t row = static_cast<std::size_t>(base + j - 1);
          if (seen_[row] == 0) continue;
          for (int i = 0; i <= l; ++i) {
            const std::size_t index =
                static_cast<std::size_t>(block + static_cast<long long>(j - 1) * (l + 1) + i);
            table_->values[index] = std::max(counts_[index] / totals_[row], kMinProbability);
          }
        }
      }
    }
    std::fill(counts_.begin(), counts_.end(), 0.0);
    std::fill(totals_.begin(), totals_.end(), 0.0);
    std::fill(seen_.begin(), seen_.end(), 0);
  }

 private:
  DistortionTable* table_;
  std::vector<long long> row_offsets_;
  std::vector<double> counts_;
  std::vector<double> totals_;
  std::vector<char> seen_;
};

LengthTable estimate_length_model(const std::vector<IdPair>& pairs, int max_l, int max_m) {
  LengthTable table;
  table.max_source_length = max_l;
  table.max_english_length = max_m;
  table.values.assign(static_cast<std::size_t>(max_l + 1) * (max_m + 1), 0.0);
  std::vector<double> per_source_length(max_l + 1, 0.0);
  for (const IdPair& pair : pairs) {
    const int l = static_cast<int>(pair.source.size()) - 1;
    const int m = static_cast<int>(pair.english.size());
    table.values[static_cast<std::size_t>(l) * (max_m + 1) + m] += 1.0;
    per_source_length[l] += 1.0;
  }
  for (int l = 0; l <= max_l; ++l) {
    for (int m = 0; m <= max_m; ++m) {
      double& value = table.values[static_cast<std::size_t>(l) * (max_m + 1) + m];
      if (per_source_length[l] > 0.0) value /= per_source_length[l];
    }
  }
  return table;
}

}  // namespace

Ibm2Tables train_ibm2(const std::vector<IdPair>& pairs, int english_size, int source_size,
                      const EmSchedule& schedule,
                      const std::function<void(std::int64_t, std::int64_t)>& progress) {
  Ibm2Tables tables;
  tables.translation.reset(std::max(1, english_size), std::max(1, source_size));
  int max_l = 0;
  int max_m = 0;
  for (const IdPair& pair : pairs) {
    max_l = std::max(max_l, static_cast<int>(pair.source.size()) - 1);
    max_m = std::max(max_m, static_cast<int>(pair.english.size()));
  }
  tables.length = estimate_length_model(pairs, max_l, max_m);

  // delta blocks for every (l, m) seen, uniform 1/(l+1).
  DistortionTable& distortion = tables.distortion;
  distortion.max_source_length = max_l;
  distortion.max_english_length = max_m;
  distortion.block_offsets.assign(static_cast<std::size_t>(max_l + 1) * (max_m + 1), -1);
  std::vector<long long> row_offsets(distortion.block_offsets.size(), -1);
  long long next_value = 0;
  long long next_row = 0;
  for (const IdPair& pair : pairs) {
    const int l = static_cast<int>(pair.source.size()) - 1;
    const int m = static_cast<int>(pair.english.size());
    if (m == 0) continue;
    const std::size_t key = static_cast<std::size_t>(l) * (max_m + 1) + m;
    if (distortion.block_offsets[key] >= 0) continue;
    distortion.block_offsets[key] = next_value;
    row_offsets[key] = next_row;
    next_value += static_cast<long long>(m) * (l + 1);
    next_row += m;
  }
  distortion.values.assign(static_cast<std::size_t>(next_value), 0.0);
  for (int l = 0; l <= max_l; ++l) {
    for (int m = 1; m <= max_m; ++m) {
      const long long block = distortion.block(l, m);
      if (block < 0) continue;
      std::fill_n(distortion.values.begin() + block, static_cast<long long>(m) * (l + 1),
                  1.0 / (l + 1));
    }
  }

  OnlineTranslation translation(&tables.translation);
  OnlineDistortion online_distortion(&distortion, std::move(row_offsets),
                                     static_cast<std::size_t>(next_row));
  std::vector<double> normaliser(tables.translation.english_size, 0.0);
  std::vector<double> joint;  // [ (j-1) * (l+1) + i ] for the current pair
  const int total_iterations = schedule.ibm1_iterations + schedule.ibm2_iterations;
  for (int iteration = 0; iteration < total_iterations; ++iteration) {
    const bool with_distortion = iteration >= schedule.ibm1_iterations;
    for (const IdPair& pair : pairs) {
      const int m = static_cast<int>(pair.english.size());
      const int l = static_cast<int>(pair.source.size()) - 1;
      if (m == 0) continue;
      const long long block = with_distortion ? distortion.block(l, m) : -1;
      const long long row_base = with_distortion ? online_distortion.row_base(l, m) : -1;
      joint.resize(static_cast<std::size_t>(m) * (l + 1));
      // E-step on the values before this pair's update; the normaliser is per word type.
      for (int j = 1; j <= m; ++j) {
        const int e = pair.english[j - 1];
        for (int i = 0; i <= l; ++i) {
          double value = translation.current(e, pair.source[i]);
          if (with_distortion) value *= online_distortion.current(block, row_base, i, j, l);
          joint[static_cast<std::size_t>(j - 1) * (l + 1) + i] = value;
          normaliser[e] += value;
        }
      }
      for (int j = 1; j <= m; ++j) {
        const int e = pair.english[j - 1];
        for (int i = 0; i <= l; ++i) {
          const double count = joint[static_cast<std::size_t>(j - 1) * (l + 1) + i] / normaliser[e];
          translation.add(e, pair.source[i], count);
          if (with_distortion) online_distortion.add(block, row_base, i, j, l, count);
        }
      }
      for (const int e : pair.english) normaliser[e] = 0.0;
    }
    translation.finish_iteration();
    if (with_distortion) online_distortion.finish_iteration();
    if (progress) progress(iteration + 1, total_iterations);
  }
  return tables;
}

}  // namespace strata::ibm2
