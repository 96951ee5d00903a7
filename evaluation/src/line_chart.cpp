#include "strata/evaluation/line_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#ifdef STRATA_HAVE_OPENCV
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace strata {
namespace {

void check_series(const std::filesystem::path& file, const std::vector<LineChartSeries>& series,
                  const LineChartOptions& options) {
  if (series.empty()) throw std::runtime_error(file.string() + ": no series to plot");
  for (const LineChartSeries& one : series) {
    if (one.points.empty()) {
      throw std::runtime_error(file.string() + ": series '" + one.label + "' has no points");
    }
    for (const auto& [x, y] : one.points) {
      const bool bad_x = !std::isfinite(x) || (options.log_x && x <= 0.0);
      const bool bad_y = !std::isfinite(y) || (options.log_y && y <= 0.0);
      if (bad_x || bad_y) {
        throw std::runtime_error(file.string() + ": series '" + one.label + "' has the point (" +
                                 std::to_string(x) + ", " + std::to_string(y) +
                                 "); a log axis needs values > 0");
      }
    }
  }
}

#ifdef STRATA_HAVE_OPENCV

std::string format_log_tick(double value) {
  char text[32];
  if (value >= 1e4 || value < 1e-3) {
    std::snprintf(text, sizeof text, "%.0e", value);
  } else {
    std::snprintf(text, sizeof text, "%g", value);
  }
  return text;
}

// One axis: data range, padded to decades on a log axis, and the mapping to pixels.
struct Axis {
  bool log = true;
  double low = 0.0;
  double high = 1.0;

  double at(double value) const { return log ? std::log10(value) : value; }
  void fit(const std::vector<double>& values, bool whole_decades) {
    low = at(values.front());
    high = low;
    for (const double value : values) {
      low = std::min(low, at(value));
      high = std::max(high, at(value));
    }
    if (log && whole_decades) {
      low = std::floor(low);
      high = std::ceil(high);
    }
    const double margin = log && !whole_decades ? 0.1 : 0.0;
    low -= margin;
    high += margin;
    if (high - low < 1e-9) high = low + 1.0;
  }
  double fraction(double value) const { return (at(value) - low) / (high - low); }
};

void draw_marker(cv::Mat& image, cv::Point centre, int shape, const cv::Scalar& colour) {
  const int r = 5;
  switch (shape % 4) {
    case 0: cv::circle(image, centre, r, colour, cv::FILLED, cv::LINE_AA); break;
    case 1:
      cv::rectangle(image, centre - cv::Point(r - 1, r - 1), centre + cv::Point(r - 1, r - 1),
                    colour, cv::FILLED);
      break;
    case 2: {
      const std::vector<cv::Point> triangle = {centre + cv::Point(0, -r - 1),
                                               centre + cv::Point(r, r), centre + cv::Point(-r, r)};
      cv::fillConvexPoly(image, triangle, colour, cv::LINE_AA);
      break;
    }
    default: {
      const std::vector<cv::Point> diamond = {
          centre + cv::Point(0, -r - 1), centre + cv::Point(r + 1, 0), centre + cv::Point(0, r + 1),
          centre + cv::Point(-r - 1, 0)};
      cv::fillConvexPoly(image, diamond, colour, cv::LINE_AA);
      break;
    }
  }
}

cv::Mat draw_chart(const std::vector<LineChartSeries>& series, const LineChartOptions& options) {
  std::vector<double> xs;
  std::vector<double> ys;
  for (const LineChartSeries& one : series) {
    for (const auto& [x, y] : one.points) {
      xs.push_back(x);
      ys.push_back(y);
    }
  }
  Axis x_axis{options.log_x};
  Axis y_axis{options.log_y};
  x_axis.fit(xs, false);
  y_axis.fit(ys, true);

  const int left = 80, right = 300, top = 50, bottom = 70;
  const int plot_width = options.width - left - right;
  const int plot_height = options.height - top - bottom;
  cv::Mat image(options.height, options.width, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto to_point = [&](double x, double y) {
    return cv::Point(left + static_cast<int>(std::lround(x_axis.fraction(x) * plot_width)),
                     top + static_cast<int>(std::lround((1.0 - y_axis.fraction(y)) * plot_height)));
  };
  const cv::Scalar black(0, 0, 0), grey(210, 210, 210);
  const int font = cv::FONT_HERSHEY_SIMPLEX;

  // Decades (or tenths) on the y axis, every measured x on the x axis.
  const int y_ticks = options.log_y ? static_cast<int>(std::lround(y_axis.high - y_axis.low)) : 10;
  for (int i = 0; i <= y_ticks; ++i) {
    const double position = y_axis.low + (y_axis.high - y_axis.low) * i / y_ticks;
    const double value = options.log_y ? std::pow(10.0, position) : position;
    const int y = to_point(xs.front(), value).y;
    cv::line(image, {left, y}, {left + plot_width, y}, grey, 1);
    cv::putText(image, format_log_tick(value), {8, y + 5}, font, 0.45, black, 1, cv::LINE_AA);
  }
  for (const double x_value : std::set<double>(xs.begin(), xs.end())) {
    const int x = to_point(x_value, ys.front()).x;
    cv::line(image, {x, top}, {x, top + plot_height}, grey, 1);
    const std::string label = format_log_tick(x_value);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(label, font, 0.45, 1, &baseline);
    cv::putText(image, label, {x - size.width / 2, top + plot_height + 20}, font, 0.45, black, 1,
                cv::LINE_AA);
  }
  cv::rectangle(image, {left, top}, {left + plot_width, top + plot_height}, black, 1);

  static const cv::Scalar palette[] = {{180, 110, 40}, {40, 40, 200},  {60, 160, 60},
                                       {0, 140, 230},  {150, 60, 150}, {120, 120, 0},
                                       {90, 90, 90},   {200, 80, 180}};
  const int colours = static_cast<int>(std::size(palette));
  for (std::size_t i = 0; i < series.size(); ++i) {
    const cv::Scalar& colour = palette[i % colours];
    std::vector<std::pair<double, double>> points = series[i].points;
    std::sort(points.begin(), points.end());
    for (std::size_t k = 1; k < points.size(); ++k) {
      cv::line(image, to_point(points[k - 1].first, points[k - 1].second),
               to_point(points[k].first, points[k].second), colour, 2, cv::LINE_AA);
    }
    const int shape = static_cast<int>(i) / colours + static_cast<int>(i);
    for (const auto& [x, y] : points) draw_marker(image, to_point(x, y), shape, colour);
    // Legend entry beside the plot.
    const cv::Point entry(left + plot_width + 20, top + 10 + 22 * static_cast<int>(i));
    cv::line(image, entry, entry + cv::Point(30, 0), colour, 2, cv::LINE_AA);
    draw_marker(image, entry + cv::Point(15, 0), shape, colour);
    cv::putText(image, series[i].label, entry + cv::Point(40, 5), font, 0.45, black, 1,
                cv::LINE_AA);
  }
  cv::putText(image, options.title, {left + 140, 22}, font, 0.6, black, 1, cv::LINE_AA);
  cv::putText(image, options.x_label + (options.log_x ? " (log scale)" : ""),
              {left + plot_width / 2 - 60, options.height - 20}, font, 0.5, black, 1, cv::LINE_AA);
  cv::putText(image, options.y_label + (options.log_y ? " (log scale)" : ""), {8, top - 10}, font,
              0.45, black, 1, cv::LINE_AA);
  return image;
}

#endif

}  // namespace

void write_line_chart_png(const std::filesystem::path& file,
                          const std::vector<LineChartSeries>& series,
                          const LineChartOptions& options) {
  check_series(file, series, options);
#ifndef STRATA_HAVE_OPENCV
  throw std::runtime_error(file.string() + ": this build has no OpenCV, so it cannot write PNGs");
#else
  const cv::Mat image = draw_chart(series, options);
  const std::filesystem::path parent = file.parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  // The temporary keeps the .png extension: imwrite picks the encoder from it.
  std::filesystem::path partial = file;
  partial.replace_filename("." + file.filename().string() + ".partial.png");
  bool written = false;
  try {
    written = cv::imwrite(partial.string(), image);
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw std::runtime_error(file.string() + ": could not write the PNG");
  }
  std::filesystem::rename(partial, file);
#endif
}

}  // namespace strata
