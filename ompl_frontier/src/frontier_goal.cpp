#include "tmrrt/ompl_frontier/frontier_goal.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "tmrrt/ompl_frontier/frontier_extraction.h"
#include "tmrrt/ompl_frontier/state_space.h"

namespace tmrrt::ompl_frontier {

using map2d::Cell;

FrontierGoal::FrontierGoal(const ompl::base::SpaceInformationPtr& si,
                           std::shared_ptr<const map2d::Map2D> map, double radius)
    : ompl::base::GoalSampleableRegion(si), map_(std::move(map)) {
  if (!map_ || map_->empty()) throw std::invalid_argument("FrontierGoal: the map is empty");
  const double min_radius = std::sqrt(2.) * map_->resolution();
  if (!std::isfinite(radius) || radius < min_radius - 1e-12)
    throw std::invalid_argument("FrontierGoal: parameter 'radius' must be >= sqrt(2) cells (" +
                                std::to_string(min_radius) + " m), got " + std::to_string(radius));
  setThreshold(radius);
  // Known cells non-zero, unknown (and the ring outside the map) zero.
  const int w = map_->width(), h = map_->height();
  cv::Mat known = cv::Mat::zeros(h + 2, w + 2, CV_8UC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (map_->cellUnchecked(x, y) != Cell::Unknown) known.at<std::uint8_t>(y + 1, x + 1) = 255;
  cv::distanceTransform(known, distance_, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  const cv::Mat mask = frontierMask(*map_);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (mask.at<std::uint8_t>(y, x) != 0) cells_.push_back({x, y});
}

double FrontierGoal::distanceGoal(const ompl::base::State* st) const {
  const Eigen::Vector2d p = toVector(st);
  const auto c = map_->worldToCell(p.x(), p.y());
  if (!c) return 0.;
  // Centre-to-centre distances are sqrt(integer) cells: undo the float rounding of the transform.
  const double d = distance_.at<float>(c->y + 1, c->x + 1);
  return std::sqrt(std::round(d * d)) * map_->resolution();
}

bool FrontierGoal::isSatisfied(const ompl::base::State* st, double* distance) const {
  const double d = distanceGoal(st);
  if (distance != nullptr) *distance = d;
  return d <= threshold_ + 1e-12;
}

void FrontierGoal::sampleGoal(ompl::base::State* st) const {
  if (cells_.empty())
    throw std::logic_error("FrontierGoal::sampleGoal: the map has no frontier cell");
  const auto i = static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(cells_.size()) - 1));
  fromVector(map_->cellToWorld(cells_[i]), st);
}

unsigned int FrontierGoal::maxSampleCount() const {
  return static_cast<unsigned int>(cells_.size());
}

}  // namespace tmrrt::ompl_frontier
