#pragma once
/// @file
/// Line charts as PNG files (OpenCV), e.g. plan time against building size on log-log axes.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "strata/export.hpp"

namespace strata {

/// One line: its legend label and its (x, y) points, drawn in x order with a marker on each.
struct LineChartSeries {
  std::string label;
  std::vector<std::pair<double, double>> points;
};

struct LineChartOptions {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool log_x = true;  ///< log10 axes (values must be > 0)
  bool log_y = true;
  int width = 1000;  ///< the legend takes the right 300 pixels
  int height = 600;
};

/// Draws the series (distinct colours and marker shapes, a legend, decade grid lines on log
/// axes, a tick at every distinct x of the data) and writes the PNG to `file` through a
/// temporary file, so a failed write leaves no partial chart. Throws std::runtime_error naming
/// the file and the series if OpenCV is missing, a series is empty, a value is not finite or
/// not positive on a log axis, or the file cannot be written.
STRATA_EXPORT void write_line_chart_png(const std::filesystem::path& file,
                                        const std::vector<LineChartSeries>& series,
                                        const LineChartOptions& options);

}  // namespace strata
