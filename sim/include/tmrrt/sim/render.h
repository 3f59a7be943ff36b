// Pictures of an episode: PNG of the current state, and an optional video.
#pragma once

#include <memory>
#include <string>

namespace tmrrt::sim {

class Simulation;
struct RenderOptions;

/// Write a PNG: ground truth light grey, the robots' maps merged on top (free white, occupied
/// black), observable cells not covered yet light orange, each robot's path in its colour (red,
/// green, blue, then a palette), start (circle) and end (filled disc with heading) marks, goals
/// sent (crosses). Throws std::runtime_error naming the file.
void renderPng(const Simulation& sim, const std::string& path, const RenderOptions& options);

/// \brief Writes frames of a simulation to a video file (OpenCV VideoWriter, MJPG).
class VideoRecorder {
 public:
  /// Throws std::runtime_error naming the file when it cannot be opened.
  VideoRecorder(const std::string& path, double fps);
  ~VideoRecorder();
  void addFrame(const Simulation& sim);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tmrrt::sim
