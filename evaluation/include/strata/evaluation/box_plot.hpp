#pragma once
/// @file
/// Box plots as PNG files (OpenCV), e.g. the planning benchmark's per-goal time ratios.

#include <filesystem>
#include <string>
#include <vector>

#include "strata/export.hpp"

namespace strata {

/// One box: a label under it and its sample.
struct BoxPlotSeries {
  std::string label;
  std::vector<double> values;
};

struct BoxPlotOptions {
  std::string title;
  std::string y_label;
  bool log_scale = true;                ///< log10 axis (values must be > 0)
  std::vector<double> reference_lines;  ///< dashed horizontal lines, e.g. ratio 1
  int width = 900;
  int height = 600;
};

/// Whether this build can write PNGs (built with OpenCV).
STRATA_EXPORT bool box_plot_available();

/// Draws Tukey box plots (quartiles, median, whiskers at 1.5 IQR, outliers as dots, every
/// sample point jittered beside its box) and writes them to `file`. Throws std::runtime_error
/// naming the file if it cannot be written, if OpenCV is missing, or if a series is empty or
/// has a non-positive value on a log axis.
STRATA_EXPORT void write_box_plot_png(const std::filesystem::path& file,
                                      const std::vector<BoxPlotSeries>& series,
                                      const BoxPlotOptions& options);

}  // namespace strata
