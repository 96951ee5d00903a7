// Evaluation charts: bars (level vs reward accuracy per grounder, paper values as markers) or
// cross-level matrices (ours over the paper's in each cell).
#include "strata/evaluation/eval_chart.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "strata/evaluation/paper_figures.hpp"

#ifdef STRATA_HAVE_OPENCV
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace strata {

#ifdef STRATA_HAVE_OPENCV

namespace {

const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGrid(225, 225, 225);
const cv::Scalar kLevelColour(200, 130, 40);   // blue-ish (BGR)
const cv::Scalar kRewardColour(40, 140, 230);  // orange

std::string percent_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", value);
  return buffer;
}

void put_text(cv::Mat* image, const std::string& text, cv::Point at, double scale,
              const cv::Scalar& colour, int thickness = 1, bool centred = false) {
  int baseline = 0;
  const cv::Size size =
      cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &baseline);
  if (centred) at.x -= size.width / 2;
  cv::putText(*image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness, cv::LINE_AA);
}

cv::Mat bar_chart(const std::vector<EvaluationResult>& results) {
  const int group_width = 200;
  const int left = 70;
  const int top = 60;
  const int plot_height = 360;
  const int width = std::max(680, left + 40 + group_width * static_cast<int>(results.size()));
  const int height = top + plot_height + 110;
  cv::Mat image(height, width, CV_8UC3, kWhite);
  put_text(&image, "Grounding accuracy, 10-fold CV (paper protocol)", {left, 30}, 0.65, kBlack, 2);
  const auto y_of = [&](double percent) {
    return top + plot_height - static_cast<int>(percent / 100.0 * plot_height);
  };
  for (int tick = 0; tick <= 100; tick += 20) {
    cv::line(image, {left, y_of(tick)}, {width - 20, y_of(tick)}, kGrid, 1);
    put_text(&image, std::to_string(tick) + "%", {left - 52, y_of(tick) + 5}, 0.45, kBlack);
  }
  cv::line(image, {left, top}, {left, top + plot_height}, kBlack, 1);
  cv::line(image, {left, top + plot_height}, {width - 20, top + plot_height}, kBlack, 1);
  for (std::size_t index = 0; index < results.size(); ++index) {
    const EvaluationResult& result = results[index];
    const int x0 = left + 30 + static_cast<int>(index) * group_width;
    const double measured[2] = {result.level_accuracy * 100.0, result.reward_accuracy * 100.0};
    const cv::Scalar colours[2] = {kLevelColour, kRewardColour};
    const std::optional<PaperAccuracy> paper = paper_fig5(result.grounder);
    for (int bar = 0; bar < 2; ++bar) {
      const int x = x0 + bar * 70;
      cv::rectangle(image, {x, y_of(measured[bar])}, {x + 60, top + plot_height}, colours[bar],
                    cv::FILLED);
      // The value inside the bar's top, so it never hides under the paper's marker.
      put_text(&image, percent_text(measured[bar]),
               {x + 30, std::min(y_of(measured[bar]) + 20, top + plot_height - 4)}, 0.45, kWhite, 1,
               true);
      if (paper) {
        const double value = bar == 0 ? paper->level : paper->reward;
        // The paper's value: a black diamond on a line across the bar.
        cv::line(image, {x - 4, y_of(value)}, {x + 64, y_of(value)}, kBlack, 2);
        const cv::Point diamond[4] = {{x + 30, y_of(value) - 6},
                                      {x + 36, y_of(value)},
                                      {x + 30, y_of(value) + 6},
                                      {x + 24, y_of(value)}};
        cv::fillConvexPoly(image, diamond, 4, kBlack, cv::LINE_AA);
      }
    }
    put_text(&image, result.grounder, {x0 + 65, top + plot_height + 25}, 0.6, kBlack, 1, true);
  }
  const int legend_y = top + plot_height + 65;
  cv::rectangle(image, {left, legend_y - 12}, {left + 20, legend_y + 2}, kLevelColour, cv::FILLED);
  put_text(&image, "level accuracy", {left + 28, legend_y}, 0.5, kBlack);
  cv::rectangle(image, {left + 180, legend_y - 12}, {left + 200, legend_y + 2}, kRewardColour,
                cv::FILLED);
  put_text(&image, "reward accuracy (level + goal)", {left + 208, legend_y}, 0.5, kBlack);
  cv::line(image, {left, legend_y + 25}, {left + 20, legend_y + 25}, kBlack, 2);
  put_text(&image, "paper (RSS 2017, Fig. 5)", {left + 28, legend_y + 30}, 0.5, kBlack);
  return image;
}

cv::Mat matrix_chart(const std::vector<EvaluationResult>& results) {
  const int cell = 110;
  const int panel = cell * 3 + 120;
  const int width = std::max(760, panel * static_cast<int>(results.size()) + 40);
  const int height = cell * 3 + 170;
  cv::Mat image(height, width, CV_8UC3, kWhite);
  put_text(&image,
           "Reward accuracy: trained on row level, evaluated on column level (ours / paper)",
           {20, 28}, 0.55, kBlack, 1);
  for (std::size_t index = 0; index < results.size(); ++index) {
    const EvaluationResult& result = results[index];
    const std::optional<LevelMatrix> paper = paper_fig4(result.grounder);
    const int x0 = 90 + static_cast<int>(index) * panel;
    const int y0 = 90;
    put_text(&image, result.grounder, {x0 + cell * 3 / 2, 62}, 0.65, kBlack, 2, true);
    for (int row = 0; row < 3; ++row) {
      put_text(&image, "L" + std::to_string(row), {x0 - 40, y0 + row * cell + cell / 2 + 5}, 0.55,
               kBlack);
      put_text(&image, "L" + std::to_string(row), {x0 + row * cell + cell / 2, y0 + 3 * cell + 25},
               0.55, kBlack, 1, true);
      for (int column = 0; column < 3; ++column) {
        const double value =
            result.cross_level.empty() ? 0.0 : result.cross_level[row][column] * 100.0;
        const int shade = 255 - static_cast<int>(value * 2.0);
        const cv::Rect box(x0 + column * cell, y0 + row * cell, cell, cell);
        cv::rectangle(image, box, cv::Scalar(255, shade, shade), cv::FILLED);
        cv::rectangle(image, box, kBlack, 1);
        const cv::Point centre(box.x + cell / 2, box.y + cell / 2);
        put_text(&image, percent_text(value), {centre.x, centre.y - 2}, 0.6, kBlack, 2, true);
        if (paper)
          put_text(&image, "(" + percent_text((*paper)[row][column]) + ")",
                   {centre.x, centre.y + 24}, 0.45, kBlack, 1, true);
      }
    }
  }
  put_text(&image, "rows: trained on   columns: evaluated on   (paper, RSS 2017 Fig. 4)",
           {20, height - 15}, 0.45, kBlack);
  return image;
}

}  // namespace

void write_evaluation_chart(const std::vector<EvaluationResult>& results,
                            const std::filesystem::path& file) {
  if (results.empty()) throw std::runtime_error("no results to chart");
  const cv::Mat image =
      results.front().protocol == "cross-level" ? matrix_chart(results) : bar_chart(results);
  bool written = false;
  try {
    written = cv::imwrite(file.string(), image);
  } catch (const cv::Exception& error) {
    throw std::runtime_error("cannot write chart " + file.string() + ": " + error.what());
  }
  if (!written)
    throw std::runtime_error("cannot write chart " + file.string() +
                             " (is the folder writable, the name *.png?)");
}

#else

void write_evaluation_chart(const std::vector<EvaluationResult>&,
                            const std::filesystem::path& file) {
  throw std::runtime_error("cannot write " + file.string() +
                           ": this strata was built without OpenCV");
}

#endif

}  // namespace strata
