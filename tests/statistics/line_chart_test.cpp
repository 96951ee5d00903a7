#include "strata/evaluation/line_chart.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "strata/evaluation/box_plot.hpp"
#include "strata_testing/scratch_file.hpp"

#ifdef STRATA_HAVE_OPENCV
#include <opencv2/imgcodecs.hpp>
#endif

namespace strata {
namespace {

TEST(LineChart, DrawsOneColouredLineAndMarkersPerSeriesOnLogAxes) {
  if (!box_plot_available()) GTEST_SKIP() << "built without OpenCV";
  const std::filesystem::path file = testing::scratch_file("line_chart", "time_against_rooms.png");
  std::filesystem::remove(file);
  LineChartOptions options;
  options.title = "test";
  options.x_label = "rooms";
  options.y_label = "ms";
  options.width = 800;
  options.height = 500;
  // A fast line (slope 1) and a slow one (slope 2), four sizes each.
  const std::vector<LineChartSeries> series = {
      {"fast", {{4, 0.04}, {16, 0.16}, {36, 0.36}, {100, 1.0}}},
      {"slow", {{100, 1000.0}, {4, 1.6}, {16, 25.6}, {36, 130.0}}}};
  write_line_chart_png(file, series, options);
  ASSERT_TRUE(std::filesystem::exists(file));
  EXPECT_FALSE(std::filesystem::exists(file.parent_path() / ".time_against_rooms.png.partial.png"));
#ifdef STRATA_HAVE_OPENCV
  const cv::Mat image = cv::imread(file.string());
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 800);
  EXPECT_EQ(image.rows, 500);
  // Pixels of each series' colour (BGR): the first blue-ish, the second red. The slow line
  // spans five decades, the fast one two, so the slow one draws more; both are lines, not dots.
  const auto count = [&](int b, int g, int r) {
    int pixels = 0;
    for (int y = 0; y < image.rows; ++y) {
      for (int x = 0; x < image.cols; ++x) {
        const cv::Vec3b pixel = image.at<cv::Vec3b>(y, x);
        if (pixel[0] == b && pixel[1] == g && pixel[2] == r) ++pixels;
      }
    }
    return pixels;
  };
  const int fast = count(180, 110, 40);
  const int slow = count(40, 40, 200);
  EXPECT_GT(fast, 200);
  EXPECT_GT(slow, fast);
  // The plot is log-log: the fast series (straight in log-log) rises from bottom left to the
  // middle; its first marker sits in the lower left quarter of the plot area.
  int lower_left = 0;
  for (int y = image.rows / 2; y < image.rows; ++y) {
    for (int x = 0; x < 200; ++x) {
      const cv::Vec3b pixel = image.at<cv::Vec3b>(y, x);
      if (pixel[0] == 180 && pixel[1] == 110 && pixel[2] == 40) ++lower_left;
    }
  }
  EXPECT_GT(lower_left, 20);
#endif
}

TEST(LineChart, RejectsEmptySeriesAndNonPositiveValuesOnALogAxisNamingTheSeries) {
  try {
    write_line_chart_png(testing::scratch_file("line_chart", "bad.png"),
                         {{"zero time", {{4, 1.0}, {16, 0.0}}}}, LineChartOptions{});
    FAIL() << "accepted a zero on a log axis";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("'zero time'"), std::string::npos) << error.what();
  }
  EXPECT_THROW(write_line_chart_png(testing::scratch_file("line_chart", "bad.png"), {{"empty", {}}},
                                    LineChartOptions{}),
               std::runtime_error);
  EXPECT_THROW(
      write_line_chart_png(testing::scratch_file("line_chart", "bad.png"), {}, LineChartOptions{}),
      std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(testing::scratch_file("line_chart", "bad.png")));
}

}  // namespace
}  // namespace strata
