// Drawing maps and runs with OpenCV.
#include "strata/runtime/map_renderer.hpp"

#include <stdexcept>

#include "strata/domain/cleanup_domain.hpp"

#ifdef STRATA_HAVE_OPENCV
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace strata {

void colour_of(const std::string& name, int* red, int* green, int* blue) {
  struct Named {
    const char* name;
    int r, g, b;
  };
  static const Named kColours[] = {{"red", 230, 90, 90},     {"green", 110, 200, 110}, {"blue", 100, 140, 235},
                                   {"yellow", 235, 215, 90}, {"orange", 240, 160, 70}, {"purple", 170, 110, 210},
                                   {"pink", 240, 150, 190},  {"cyan", 90, 210, 220},   {"white", 245, 245, 245},
                                   {"grey", 170, 170, 170},  {"gray", 170, 170, 170},  {"brown", 160, 110, 70},
                                   {"black", 60, 60, 60}};
  for (const Named& colour : kColours) {
    if (name == colour.name) {
      *red = colour.r;
      *green = colour.g;
      *blue = colour.b;
      return;
    }
  }
  *red = *green = *blue = 190;
}

#ifdef STRATA_HAVE_OPENCV

namespace {

cv::Scalar bgr(const std::string& name, double lighten = 0.0) {
  int r = 0, g = 0, b = 0;
  colour_of(name, &r, &g, &b);
  const auto mix = [&](int c) { return c + (255 - c) * lighten; };
  return cv::Scalar(mix(b), mix(g), mix(r));
}

}  // namespace

void render_run_png(const std::filesystem::path& file, const CleanupHierarchy& hierarchy,
                    const std::vector<WorldState>& states, const std::vector<BodyPose>& trajectory,
                    const RenderOptions& options) {
  const WorldMap& map = hierarchy.map();
  const int cell = options.cell_px;
  const int header = options.title.empty() ? 0 : 36;
  cv::Mat image(map.height * cell + header, map.width * cell, CV_8UC3, cv::Scalar(255, 255, 255));
  // Screen y grows down; world y grows north.
  const auto top_left = [&](int x, int y) { return cv::Point(x * cell, header + (map.height - 1 - y) * cell); };
  const auto centre_of = [&](double x_cells, double y_cells) {
    return cv::Point2d(x_cells * cell, header + (map.height - y_cells) * cell);
  };
  for (int x = 0; x < map.width; ++x) {
    for (int y = 0; y < map.height; ++y) {
      const cv::Point corner = top_left(x, y);
      const cv::Rect square(corner.x, corner.y, cell, cell);
      cv::Scalar fill(235, 235, 235);
      if (hierarchy.is_wall(x, y)) {
        fill = cv::Scalar(60, 60, 60);
      } else if (const std::optional<Region> region = hierarchy.region_of(x, y)) {
        fill = region->kind == Region::Kind::kRoom ? bgr(map.rooms[region->index].colour, 0.55) : cv::Scalar(200, 225, 240);
      }
      cv::rectangle(image, square, fill, cv::FILLED);
      cv::rectangle(image, square, cv::Scalar(215, 215, 215), 1);
    }
  }
  for (const DoorSpec& door : map.doors) {
    const cv::Point a = top_left(door.bounds.left, door.bounds.top);
    const cv::Point b = top_left(door.bounds.right, door.bounds.bottom) + cv::Point(cell, cell);
    cv::rectangle(image, cv::Rect(a, b), cv::Scalar(40, 120, 200), 2);
    cv::putText(image, door.name, a + cv::Point(3, cell - 6), cv::FONT_HERSHEY_SIMPLEX, 0.3, cv::Scalar(40, 80, 140), 1,
                cv::LINE_AA);
  }
  std::vector<cv::Point> path;
  if (!trajectory.empty()) {
    for (const BodyPose& pose : trajectory) {
      const cv::Point2d p = centre_of(pose.x_m / map.cell_size_m, pose.y_m / map.cell_size_m);
      path.emplace_back(static_cast<int>(p.x), static_cast<int>(p.y));
    }
  } else {
    for (const WorldState& state : states) {
      const cv::Point2d p = centre_of(state.agent.x + 0.5, state.agent.y + 0.5);
      path.emplace_back(static_cast<int>(p.x), static_cast<int>(p.y));
    }
  }
  if (path.size() > 1) cv::polylines(image, path, false, cv::Scalar(30, 30, 200), 3, cv::LINE_AA);
  const auto draw_state = [&](const WorldState& state, bool final_state) {
    for (std::size_t i = 0; i < state.blocks.size() && i < map.blocks.size(); ++i) {
      const cv::Point corner = top_left(state.blocks[i].x, state.blocks[i].y);
      const cv::Rect square(corner.x + cell / 6, corner.y + cell / 6, cell * 2 / 3, cell * 2 / 3);
      if (final_state) {
        cv::rectangle(image, square, bgr(map.blocks[i].colour), cv::FILLED);
        cv::rectangle(image, square, cv::Scalar(20, 20, 20), 2);
        cv::putText(image, map.blocks[i].shape, corner + cv::Point(4, cell / 2 + 4), cv::FONT_HERSHEY_SIMPLEX, 0.33,
                    cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
      } else {
        cv::rectangle(image, square, bgr(map.blocks[i].colour), 1, cv::LINE_AA);
      }
    }
    const cv::Point2d centre = centre_of(state.agent.x + 0.5, state.agent.y + 0.5);
    const cv::Point c(static_cast<int>(centre.x), static_cast<int>(centre.y));
    int dx = 0, dy = 0;
    facing_delta(state.agent.facing, &dx, &dy);
    if (final_state) {
      cv::circle(image, c, cell / 3, cv::Scalar(40, 40, 40), cv::FILLED, cv::LINE_AA);
      cv::arrowedLine(image, c, c + cv::Point(dx * cell / 3, -dy * cell / 3), cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
    } else {
      cv::circle(image, c, cell / 3, cv::Scalar(40, 40, 40), 2, cv::LINE_AA);
    }
  };
  if (!states.empty()) {
    draw_state(states.front(), false);
    draw_state(states.back(), true);
  }
  if (!options.title.empty()) {
    cv::putText(image, options.title, cv::Point(8, 24), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(20, 20, 20), 1,
                cv::LINE_AA);
  }
  std::vector<int> params;
  if (!cv::imwrite(file.string(), image, params)) {
    throw std::runtime_error("cannot write PNG " + file.string());
  }
}

#else

void render_run_png(const std::filesystem::path& file, const CleanupHierarchy&, const std::vector<WorldState>&,
                    const std::vector<BodyPose>&, const RenderOptions&) {
  throw std::runtime_error("cannot write " + file.string() + ": this build has no OpenCV (STRATA_WITH_OPENCV=OFF)");
}

#endif

}  // namespace strata
