// State validity over a Map2D, in two backends: the OcTree of record and the raster view.
#pragma once

#include <memory>
#include <vector>

#include <ompl/base/StateValidityChecker.h>

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::ompl_frontier {

/// Which view of the map a checker reads.
enum class CheckerBackend {
  Raster,  ///< O(1) reads of Map2D::raster()
  OcTree,  ///< OcTree::search() on the z = 0 key of each cell
};

/// The default backend: the faster one in ompl_frontier_benchmark's checker comparison (raster).
constexpr CheckerBackend kDefaultBackend = CheckerBackend::Raster;

/// Cell offsets (excluding (0, 0)) whose centres lie within `radius` [m] of a cell centre, for a
/// grid of `resolution` [m/cell]. Throws std::invalid_argument naming `robot_radius` if negative
/// or not finite.
std::vector<map2d::CellIndex> discOffsets(double radius, double resolution);

/// \brief Validity of a position on a Map2D (RealVectorStateSpace(2) states [m]).
///
/// A state is valid when its cell is free and, with a robot radius, no occupied cell has its centre
/// within the radius of the state's cell centre (unknown cells there are allowed). Unknown,
/// occupied and outside-the-map states are invalid. Const and thread-safe: the map is an immutable
/// shared snapshot.
class MapValidityChecker : public ompl::base::StateValidityChecker {
 public:
  MapValidityChecker(const ompl::base::SpaceInformationPtr& si,
                     std::shared_ptr<const map2d::Map2D> map, double robot_radius);
  /// Validity of the cell (x, y) itself (same rule as isValid() at the cell centre).
  virtual bool isCellValid(int x, int y) const = 0;
  virtual CheckerBackend backend() const = 0;
  double robotRadius() const { return robot_radius_; }
  const map2d::Map2D& map() const { return *map_; }
  const std::vector<map2d::CellIndex>& offsets() const { return offsets_; }

 protected:
  std::shared_ptr<const map2d::Map2D> map_;
  double robot_radius_{0.};                ///< [m]
  std::vector<map2d::CellIndex> offsets_;  ///< the robot's disc, without (0, 0)
};

/// \brief Checker reading the raster view (Map2D::cellUnchecked).
class RasterValidityChecker final : public MapValidityChecker {
 public:
  using MapValidityChecker::MapValidityChecker;
  bool isValid(const ompl::base::State* state) const override;
  bool isCellValid(int x, int y) const override;
  CheckerBackend backend() const override { return CheckerBackend::Raster; }
};

/// \brief Checker querying the OcTree of record (tree.search(map.keyOf(x, y)),
/// map2d::classifyNode).
class OcTreeValidityChecker final : public MapValidityChecker {
 public:
  using MapValidityChecker::MapValidityChecker;
  bool isValid(const ompl::base::State* state) const override;
  bool isCellValid(int x, int y) const override;
  CheckerBackend backend() const override { return CheckerBackend::OcTree; }
};

/// The checker of the given backend (default: kDefaultBackend).
std::shared_ptr<MapValidityChecker> makeValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                                        std::shared_ptr<const map2d::Map2D> map,
                                                        double robot_radius = 0.,
                                                        CheckerBackend backend = kDefaultBackend);

}  // namespace tmrrt::ompl_frontier
