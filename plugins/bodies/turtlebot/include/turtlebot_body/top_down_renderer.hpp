#pragma once
/// @file
/// Top-down pictures of the physics state (rooms in their colours, walls, doors, blocks, the
/// robot with its heading, optionally the trajectory) and an MJPG AVI recorder for them.

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "strata/body.hpp"
#include "strata/world.hpp"

namespace strata::turtlebot {

struct SceneSnapshot {
  double sim_time_s = 0.0;
  BodyPose robot;
  std::vector<BodyPose> blocks;
  const std::vector<BodyPose>* trajectory = nullptr;  ///< drawn when set
};

class TopDownRenderer {
 public:
  TopDownRenderer(const WorldMap& map, double robot_radius_m, double block_size_m,
                  int pixels_per_cell = 48);
  cv::Mat render(const SceneSnapshot& scene) const;
  cv::Size frame_size() const { return background_.size(); }

 private:
  cv::Point2d to_pixel(double x_m, double y_m) const;

  WorldMap map_;
  double robot_radius_m_;
  double block_size_m_;
  double pixels_per_metre_;
  cv::Mat background_;
};

/// BGR colour of a colour name ("red", "blue", ...); unknown names are grey.
cv::Scalar colour_of(const std::string& name);

/// Writes frames to an MJPG AVI file.
class VideoRecorder {
 public:
  /// Returns false with `error` set if the file cannot be opened for writing.
  bool open(const std::filesystem::path& file, cv::Size frame_size, double fps, std::string* error);
  void write(const cv::Mat& frame);
  void close();
  bool is_open() const { return writer_.isOpened(); }
  int frames() const { return frames_; }

 private:
  cv::VideoWriter writer_;
  int frames_ = 0;
};

}  // namespace strata::turtlebot
