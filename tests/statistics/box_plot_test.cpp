#include "strata/evaluation/box_plot.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "strata_testing/scratch_file.hpp"

#ifdef STRATA_HAVE_OPENCV
#include <opencv2/imgcodecs.hpp>
#endif

namespace strata {
namespace {

TEST(BoxPlot, WritesAPngOfTheRequestedSizeWithTheBoxesDrawn) {
  if (!box_plot_available()) GTEST_SKIP() << "built without OpenCV";
  const std::filesystem::path file = testing::scratch_file("box_plot", "ratios.png");
  std::filesystem::remove(file);
  BoxPlotOptions options;
  options.title = "test";
  options.y_label = "ratio";
  options.reference_lines = {1.0};
  options.width = 640;
  options.height = 400;
  write_box_plot_png(file, {{"A/B", {0.01, 0.02, 0.05, 0.1, 0.5}}, {"B/C", {2, 3, 4, 80}}},
                     options);
  ASSERT_TRUE(std::filesystem::exists(file));
#ifdef STRATA_HAVE_OPENCV
  const cv::Mat image = cv::imread(file.string());
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 640);
  EXPECT_EQ(image.rows, 400);
  // Each half of the plot holds one box: count its outline's colour (BGR 180, 110, 40).
  const auto box_pixels = [&](int x0, int x1) {
    int count = 0;
    for (int y = 0; y < image.rows; ++y) {
      for (int x = x0; x < x1; ++x) {
        const cv::Vec3b pixel = image.at<cv::Vec3b>(y, x);
        if (pixel[0] == 180 && pixel[1] == 110 && pixel[2] == 40) ++count;
      }
    }
    return count;
  };
  EXPECT_GT(box_pixels(90, 350), 200);
  EXPECT_GT(box_pixels(350, 610), 200);
#endif
}

TEST(BoxPlot, RejectsEmptySeriesAndNonPositiveValuesOnALogAxisNamingTheSeries) {
  try {
    write_box_plot_png(testing::scratch_file("box_plot", "bad.png"), {{"zero", {1.0, 0.0}}},
                       BoxPlotOptions{});
    FAIL() << "accepted a zero on a log axis";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("'zero'"), std::string::npos) << error.what();
  }
  EXPECT_THROW(write_box_plot_png(testing::scratch_file("box_plot", "bad.png"), {{"empty", {}}},
                                  BoxPlotOptions{}),
               std::runtime_error);
}

}  // namespace
}  // namespace strata
