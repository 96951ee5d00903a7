#include "turtlebot_body/top_down_renderer.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgproc.hpp>

#include "turtlebot_body/physics_world.hpp"

namespace strata::turtlebot {

cv::Scalar colour_of(const std::string& name) {
  static const std::map<std::string, cv::Scalar> kColours = {
      {"red", {60, 60, 220}},      {"green", {80, 180, 80}},   {"blue", {220, 120, 50}},
      {"yellow", {40, 210, 230}},  {"orange", {40, 140, 250}}, {"purple", {170, 70, 150}},
      {"magenta", {200, 60, 200}}, {"cyan", {210, 200, 60}},   {"black", {40, 40, 40}},
      {"white", {235, 235, 235}},  {"grey", {150, 150, 150}},  {"gray", {150, 150, 150}},
      {"brown", {40, 80, 140}},    {"pink", {190, 150, 250}}};
  const auto it = kColours.find(name);
  return it == kColours.end() ? cv::Scalar(150, 150, 150) : it->second;
}

namespace {

cv::Scalar tint(const cv::Scalar& colour, double amount) {
  return cv::Scalar(255 - (255 - colour[0]) * amount, 255 - (255 - colour[1]) * amount,
                    255 - (255 - colour[2]) * amount);
}

}  // namespace

TopDownRenderer::TopDownRenderer(const WorldMap& map, double robot_radius_m, double block_size_m,
                                 int pixels_per_cell)
    : map_(map),
      robot_radius_m_(robot_radius_m),
      block_size_m_(block_size_m),
      pixels_per_metre_(pixels_per_cell / map.cell_size_m) {
  background_ = cv::Mat(map.height * pixels_per_cell, map.width * pixels_per_cell, CV_8UC3,
                        cv::Scalar(255, 255, 255));
  const auto fill_cell = [&](int x, int y, const cv::Scalar& colour) {
    const cv::Point top_left(x * pixels_per_cell, (map.height - 1 - y) * pixels_per_cell);
    cv::rectangle(background_, cv::Rect(top_left, cv::Size(pixels_per_cell, pixels_per_cell)),
                  colour, cv::FILLED);
  };
  for (const RoomSpec& room : map.rooms) {
    for (int x = room.bounds.left + 1; x < room.bounds.right; ++x) {
      for (int y = room.bounds.bottom + 1; y < room.bounds.top; ++y)
        fill_cell(x, y, tint(colour_of(room.colour), 0.3));
    }
  }
  for (const DoorSpec& door : map.doors) {
    for (int x = door.bounds.left; x <= door.bounds.right; ++x) {
      for (int y = door.bounds.bottom; y <= door.bounds.top; ++y)
        fill_cell(x, y, cv::Scalar(200, 230, 245));
    }
  }
  for (const Cell& wall : PhysicsWorld::wall_cells(map))
    fill_cell(wall.first, wall.second, cv::Scalar(70, 70, 70));
  for (int x = 0; x <= map.width; ++x) {
    cv::line(background_, cv::Point(x * pixels_per_cell, 0),
             cv::Point(x * pixels_per_cell, background_.rows), cv::Scalar(215, 215, 215), 1);
  }
  for (int y = 0; y <= map.height; ++y) {
    cv::line(background_, cv::Point(0, y * pixels_per_cell),
             cv::Point(background_.cols, y * pixels_per_cell), cv::Scalar(215, 215, 215), 1);
  }
}

cv::Point2d TopDownRenderer::to_pixel(double x_m, double y_m) const {
  return cv::Point2d(x_m * pixels_per_metre_, background_.rows - y_m * pixels_per_metre_);
}

cv::Mat TopDownRenderer::render(const SceneSnapshot& scene) const {
  cv::Mat frame = background_.clone();
  constexpr int kShift = 4;  // sub-pixel drawing
  const auto fixed = [](const cv::Point2d& point) {
    return cv::Point(static_cast<int>(std::lround(point.x * (1 << kShift))),
                     static_cast<int>(std::lround(point.y * (1 << kShift))));
  };
  if (scene.trajectory != nullptr && scene.trajectory->size() > 1) {
    std::vector<cv::Point> points;
    for (const BodyPose& pose : *scene.trajectory)
      points.push_back(fixed(to_pixel(pose.x_m, pose.y_m)));
    cv::polylines(frame, points, false, cv::Scalar(30, 140, 255), 2, cv::LINE_AA, kShift);
  }
  for (std::size_t index = 0; index < scene.blocks.size(); ++index) {
    const BodyPose& block = scene.blocks[index];
    const cv::RotatedRect footprint(
        to_pixel(block.x_m, block.y_m),
        cv::Size2f(block_size_m_ * pixels_per_metre_, block_size_m_ * pixels_per_metre_),
        static_cast<float>(-block.yaw_rad * 180.0 / M_PI));
    cv::Point2f corners[4];
    footprint.points(corners);
    std::vector<cv::Point> polygon;
    for (const cv::Point2f& corner : corners) polygon.push_back(fixed(corner));
    const std::string colour = index < map_.blocks.size() ? map_.blocks[index].colour : "grey";
    cv::fillConvexPoly(frame, polygon, colour_of(colour), cv::LINE_AA, kShift);
    cv::polylines(frame, polygon, true, cv::Scalar(20, 20, 20), 1, cv::LINE_AA, kShift);
  }
  const cv::Point2d centre = to_pixel(scene.robot.x_m, scene.robot.y_m);
  const double radius_px = robot_radius_m_ * pixels_per_metre_;
  cv::circle(frame, fixed(centre), static_cast<int>(radius_px * (1 << kShift)),
             cv::Scalar(40, 40, 40), cv::FILLED, cv::LINE_AA, kShift);
  const cv::Point2d nose(centre.x + radius_px * std::cos(scene.robot.yaw_rad),
                         centre.y - radius_px * std::sin(scene.robot.yaw_rad));
  cv::line(frame, fixed(centre), fixed(nose), cv::Scalar(255, 255, 255), 2, cv::LINE_AA, kShift);
  char label[64];
  std::snprintf(label, sizeof(label), "t = %.1f s", scene.sim_time_s);
  cv::putText(frame, label, cv::Point(6, 16), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return frame;
}

bool VideoRecorder::open(const std::filesystem::path& file, cv::Size frame_size, double fps,
                         std::string* error) {
  close();
  writer_.open(file.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, frame_size, true);
  if (!writer_.isOpened()) {
    if (error != nullptr)
      *error = "cannot open video file '" + file.string() + "' for writing (MJPG AVI)";
    return false;
  }
  frames_ = 0;
  return true;
}

void VideoRecorder::write(const cv::Mat& frame) {
  if (!writer_.isOpened()) return;
  writer_.write(frame);
  ++frames_;
}

void VideoRecorder::close() {
  if (writer_.isOpened()) writer_.release();
}

}  // namespace strata::turtlebot
