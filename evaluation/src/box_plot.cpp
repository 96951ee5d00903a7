#include "strata/evaluation/box_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "strata/evaluation/statistics.hpp"

#ifdef STRATA_HAVE_OPENCV
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace strata {

bool box_plot_available() {
#ifdef STRATA_HAVE_OPENCV
  return true;
#else
  return false;
#endif
}

#ifdef STRATA_HAVE_OPENCV
namespace {

std::string format_tick(double value) {
  char text[32];
  if (value >= 1000 || value < 0.01) {
    std::snprintf(text, sizeof text, "%.0e", value);
  } else {
    std::snprintf(text, sizeof text, "%g", value);
  }
  return text;
}

}  // namespace
#endif

void write_box_plot_png(const std::filesystem::path& file, const std::vector<BoxPlotSeries>& series,
                        const BoxPlotOptions& options) {
  if (series.empty()) throw std::runtime_error(file.string() + ": no series to plot");
  for (const BoxPlotSeries& one : series) {
    if (one.values.empty()) {
      throw std::runtime_error(file.string() + ": series '" + one.label + "' is empty");
    }
    for (const double value : one.values) {
      if (!std::isfinite(value) || (options.log_scale && value <= 0.0)) {
        throw std::runtime_error(file.string() + ": series '" + one.label + "' has value " +
                                 std::to_string(value) +
                                 (options.log_scale ? " (a log axis needs values > 0)" : ""));
      }
    }
  }
#ifndef STRATA_HAVE_OPENCV
  throw std::runtime_error(file.string() + ": this build has no OpenCV, so it cannot write PNGs");
#else
  const auto axis = [&](double value) { return options.log_scale ? std::log10(value) : value; };
  double low = axis(series.front().values.front());
  double high = low;
  for (const BoxPlotSeries& one : series) {
    for (const double value : one.values) {
      low = std::min(low, axis(value));
      high = std::max(high, axis(value));
    }
  }
  for (const double line : options.reference_lines) {
    if (!options.log_scale || line > 0) {
      low = std::min(low, axis(line));
      high = std::max(high, axis(line));
    }
  }
  if (options.log_scale) {
    low = std::floor(low);
    high = std::ceil(high);
  }
  if (high - low < 1e-9) high = low + 1.0;

  const int left = 90, right = 30, top = 50, bottom = 60;
  const int plot_width = options.width - left - right;
  const int plot_height = options.height - top - bottom;
  cv::Mat image(options.height, options.width, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto to_y = [&](double value) {
    return top + static_cast<int>(std::lround((high - axis(value)) / (high - low) * plot_height));
  };
  const cv::Scalar black(0, 0, 0), grey(200, 200, 200), blue(180, 110, 40), red(40, 40, 200);
  const int font = cv::FONT_HERSHEY_SIMPLEX;

  // Grid and ticks: decades on a log axis, ten steps otherwise.
  const int ticks = options.log_scale ? static_cast<int>(std::lround(high - low)) : 10;
  for (int i = 0; i <= ticks; ++i) {
    const double position = low + (high - low) * i / ticks;
    const double value = options.log_scale ? std::pow(10.0, position) : position;
    const int y = to_y(value);
    cv::line(image, {left, y}, {left + plot_width, y}, grey, 1);
    cv::putText(image, format_tick(value), {8, y + 5}, font, 0.45, black, 1, cv::LINE_AA);
  }
  for (const double line : options.reference_lines) {
    if (options.log_scale && line <= 0) continue;
    const int y = to_y(line);
    for (int x = left; x < left + plot_width; x += 12) {
      cv::line(image, {x, y}, {std::min(x + 6, left + plot_width), y}, red, 1);
    }
  }
  cv::rectangle(image, {left, top}, {left + plot_width, top + plot_height}, black, 1);

  const int slot = plot_width / static_cast<int>(series.size());
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::vector<double>& values = series[i].values;
    const double q1 = percentile(values, 25), q2 = percentile(values, 50),
                 q3 = percentile(values, 75);
    const double reach = options.log_scale ? 0.0 : 1.5 * (q3 - q1);
    // On a log axis the whiskers reach 1.5 IQR in log space, as the eye reads them.
    const double log_iqr = options.log_scale ? std::log10(q3) - std::log10(q1) : 0.0;
    const double whisker_low_limit =
        options.log_scale ? std::pow(10.0, std::log10(q1) - 1.5 * log_iqr) : q1 - reach;
    const double whisker_high_limit =
        options.log_scale ? std::pow(10.0, std::log10(q3) + 1.5 * log_iqr) : q3 + reach;
    double whisker_low = q1, whisker_high = q3;
    for (const double value : values) {
      if (value >= whisker_low_limit) whisker_low = std::min(whisker_low, value);
      if (value <= whisker_high_limit) whisker_high = std::max(whisker_high, value);
    }
    const int centre = left + slot * static_cast<int>(i) + slot / 2;
    const int half = std::max(8, slot / 5);
    cv::line(image, {centre, to_y(whisker_low)}, {centre, to_y(q1)}, black, 1);
    cv::line(image, {centre, to_y(q3)}, {centre, to_y(whisker_high)}, black, 1);
    cv::line(image, {centre - half / 2, to_y(whisker_low)}, {centre + half / 2, to_y(whisker_low)},
             black, 1);
    cv::line(image, {centre - half / 2, to_y(whisker_high)},
             {centre + half / 2, to_y(whisker_high)}, black, 1);
    cv::rectangle(image, {centre - half, to_y(q3)}, {centre + half, to_y(q1)},
                  cv::Scalar(240, 220, 200), cv::FILLED);
    cv::rectangle(image, {centre - half, to_y(q3)}, {centre + half, to_y(q1)}, blue, 2);
    cv::line(image, {centre - half, to_y(q2)}, {centre + half, to_y(q2)}, red, 2);
    for (std::size_t k = 0; k < values.size(); ++k) {
      const bool outlier = values[k] < whisker_low || values[k] > whisker_high;
      // Deterministic jitter: spread the points of a box over a strip beside it.
      const int jitter = static_cast<int>((k * 7919) % 17) - 8;
      cv::circle(image, {centre + half + 14 + jitter / 2, to_y(values[k])}, outlier ? 3 : 2,
                 outlier ? red : blue, cv::FILLED, cv::LINE_AA);
    }
    int baseline = 0;
    const cv::Size size = cv::getTextSize(series[i].label, font, 0.5, 1, &baseline);
    cv::putText(image, series[i].label, {centre - size.width / 2, top + plot_height + 25}, font,
                0.5, black, 1, cv::LINE_AA);
  }
  cv::putText(image, options.title, {left, 30}, font, 0.6, black, 1, cv::LINE_AA);
  cv::putText(image, options.y_label + (options.log_scale ? " (log scale)" : ""),
              {left, options.height - 15}, font, 0.45, black, 1, cv::LINE_AA);
  std::filesystem::path parent = file.parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  if (!cv::imwrite(file.string(), image)) {
    throw std::runtime_error(file.string() + ": could not write the PNG");
  }
#endif
}

}  // namespace strata
