#include "tmrrt/sim/render.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "tmrrt/sim/simulation.h"

namespace tmrrt::sim {
namespace {

cv::Scalar robotColour(std::size_t i) {
  static const cv::Scalar kPalette[] = {// BGR
                                        {0, 0, 230},   {0, 170, 0},    {230, 60, 0},  {0, 160, 230},
                                        {200, 0, 200}, {160, 160, 0},  {0, 100, 160}, {120, 0, 60},
                                        {60, 120, 60}, {230, 130, 130}};
  return kPalette[i % (sizeof kPalette / sizeof kPalette[0])];
}

cv::Mat renderFrame(const Simulation& sim, const RenderOptions& opt) {
  const World& world = sim.world();
  const int w = world.width(), h = world.height();
  const int scale =
      std::max(1, static_cast<int>(std::ceil(static_cast<double>(opt.min_size) / std::max(w, h))));
  cv::Mat base(h, w, CV_8UC3);
  const auto& truth = world.truth();
  std::vector<Pose2D> inv;
  for (std::size_t r = 0; r < sim.robotCount(); ++r) inv.push_back(inverse(sim.robot(r).start));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto t = truth.cellUnchecked(x, y);
      cv::Vec3b c =
          t == map2d::Cell::Free
              ? cv::Vec3b(215, 215, 215)
              : (t == map2d::Cell::Occupied ? cv::Vec3b(160, 160, 160) : cv::Vec3b(235, 235, 235));
      // Merged explored map: occupied in any robot map wins over free.
      bool free = false, occ = false;
      const auto wc = truth.cellToWorld(x, y);
      for (std::size_t r = 0; r < sim.robotCount() && !occ; ++r) {
        const auto& m = sim.robot(r).mapper;
        const Pose2D p = compose(inv[r], {wc.x(), wc.y(), 0.});
        const auto& g = m.info();
        const int mx = static_cast<int>(std::floor((p.x - g.origin_x) / g.resolution));
        const int my = static_cast<int>(std::floor((p.y - g.origin_y) / g.resolution));
        if (mx < 0 || my < 0 || mx >= g.width || my >= g.height) continue;
        const auto s = m.state(my * g.width + mx);
        occ = occ || s == map2d::Cell::Occupied;
        free = free || s == map2d::Cell::Free;
      }
      if (occ)
        c = cv::Vec3b(30, 30, 30);
      else if (free)
        c = cv::Vec3b(255, 255, 255);
      base.at<cv::Vec3b>(h - 1 - y, x) = c;
    }
  // Observable cells no robot has mapped free yet (what the coverage still misses): light orange.
  const CoverageTracker& cov = sim.coverage();
  for (std::size_t k = 0; k < cov.observableCells(); ++k) {
    if (cov.covered(k)) continue;
    const int idx = cov.cells()[k];
    cv::Vec3b& c = base.at<cv::Vec3b>(h - 1 - idx / w, idx % w);
    if (c != cv::Vec3b(30, 30, 30)) c = cv::Vec3b(120, 190, 255);
  }
  cv::Mat img;
  cv::resize(base, img, cv::Size(w * scale, h * scale), 0, 0, cv::INTER_NEAREST);
  const auto& info = world.info();
  auto px = [&](double wx, double wy) {
    return cv::Point(static_cast<int>((wx - info.origin_x) / info.resolution * scale),
                     static_cast<int>((h - (wy - info.origin_y) / info.resolution) * scale));
  };
  const int rad =
      std::max(2, static_cast<int>(sim.config().robot.radius / info.resolution * scale));
  for (std::size_t r = 0; r < sim.robotCount(); ++r) {
    const auto& rb = sim.robot(r);
    const cv::Scalar col = robotColour(r);
    if (opt.draw_paths && rb.trace.size() > 1) {
      std::vector<cv::Point> pts;
      for (const auto& p : rb.trace) pts.push_back(px(p.x(), p.y()));
      cv::polylines(img, pts, false, col, std::max(1, scale / 2), cv::LINE_AA);
    }
    if (opt.draw_goals)
      for (const auto& g : rb.goals) {
        const Pose2D gw = compose(rb.start, g);
        cv::drawMarker(img, px(gw.x, gw.y), col, cv::MARKER_TILTED_CROSS, 3 * rad / 2,
                       std::max(1, scale / 2));
      }
    if (opt.draw_goals)  // aborted goals: a square (no plan) or a diamond (no progress, fault)
      for (const auto& a : rb.aborts) {
        const Pose2D gw = compose(rb.start, a.goal);
        cv::drawMarker(img, px(gw.x, gw.y), col,
                       a.cause == AbortCause::NoPlan ? cv::MARKER_SQUARE : cv::MARKER_DIAMOND,
                       2 * rad, std::max(1, scale / 2));
      }
    cv::circle(img, px(rb.start.x, rb.start.y), rad, col, std::max(1, scale / 2), cv::LINE_AA);
    const cv::Point e = px(rb.truth.x, rb.truth.y);
    cv::circle(img, e, rad, col, cv::FILLED, cv::LINE_AA);
    cv::line(img, e,
             px(rb.truth.x + 1.5 * sim.config().robot.radius * std::cos(rb.truth.yaw),
                rb.truth.y + 1.5 * sim.config().robot.radius * std::sin(rb.truth.yaw)),
             cv::Scalar(0, 0, 0), std::max(1, scale / 2), cv::LINE_AA);
  }
  char text[96];
  std::snprintf(text, sizeof text, "t = %.1f s  coverage %.1f %%", sim.time(),
                100. * sim.coverage().coverage());
  cv::putText(img, text, cv::Point(8, 24), cv::FONT_HERSHEY_SIMPLEX, 0.7, cv::Scalar(0, 0, 0), 2,
              cv::LINE_AA);
  return img;
}

}  // namespace

void renderPng(const Simulation& sim, const std::string& path, const RenderOptions& options) {
  const cv::Mat img = renderFrame(sim, options);
  bool ok = false;
  try {
    ok = cv::imwrite(path, img);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error("render: cannot write " + path);
}

struct VideoRecorder::Impl {
  cv::VideoWriter writer;
  std::string path;
  double fps{10.};
  cv::Size size;
};

VideoRecorder::VideoRecorder(const std::string& path, double fps)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->fps = fps;
}

VideoRecorder::~VideoRecorder() = default;

void VideoRecorder::addFrame(const Simulation& sim) {
  RenderOptions opt;
  opt.min_size = 640;
  cv::Mat img = renderFrame(sim, opt);
  if (!impl_->writer.isOpened()) {
    impl_->size = cv::Size(img.cols & ~1, img.rows & ~1);
    impl_->writer.open(impl_->path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), impl_->fps,
                       impl_->size);
    if (!impl_->writer.isOpened()) throw std::runtime_error("video: cannot open " + impl_->path);
  }
  impl_->writer.write(img(cv::Rect(0, 0, impl_->size.width, impl_->size.height)));
}

}  // namespace tmrrt::sim
