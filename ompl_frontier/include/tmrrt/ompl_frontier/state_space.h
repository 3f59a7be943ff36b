// The planning space of the frontier detectors: positions on the map, RealVectorStateSpace(2).
#pragma once

#include <memory>
#include <optional>

#include <ompl/base/SpaceInformation.h>
#include <Eigen/Core>

#include "tmrrt/map2d/map2d.h"
#include "tmrrt/ompl_frontier/validity_checker.h"

namespace tmrrt::ompl_frontier {

/// \brief Axis-aligned rectangle [m].
struct Box2 {
  Eigen::Vector2d lo{0., 0.};
  Eigen::Vector2d hi{0., 0.};
  Eigen::Vector2d size() const { return hi - lo; }
};

/// The map's rectangle [m].
Box2 mapBox(const map2d::Map2D& map);
/// Bounding box [m] of the cells that are not unknown (cell outlines); nullopt if none. The last
/// answer per thread is cached by (map.identity(), map.revision()); a map of the same grid is
/// rescanned only in the tiles whose stamp differs from the last map's.
std::optional<Box2> knownBox(const map2d::Map2D& map);
/// The same, always scanning every cell.
std::optional<Box2> scanKnownBox(const map2d::Map2D& map);

/// Position of a RealVectorStateSpace(2) state [m].
Eigen::Vector2d toVector(const ompl::base::State* state);
/// Write a position [m] into a RealVectorStateSpace(2) state.
void fromVector(const Eigen::Vector2d& p, ompl::base::State* state);

/// \brief A set-up SpaceInformation over the map: RealVectorStateSpace(2) bounded by `bounds`, the
/// map validity checker of `backend` with `robot_radius` [m], and a motion checking resolution of
/// half a cell. Throws std::invalid_argument for an empty box or a bad radius.
ompl::base::SpaceInformationPtr makeSpaceInformation(std::shared_ptr<const map2d::Map2D> map,
                                                     const Box2& bounds, double robot_radius = 0.,
                                                     CheckerBackend backend = kDefaultBackend);

}  // namespace tmrrt::ompl_frontier
