// Coverage of the explorable area: the ground-truth cells the robots' LiDAR beams swept.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "tmrrt/sim/lidar.h"
#include "tmrrt/sim/observability.h"

namespace tmrrt::sim {

/// \brief Which explorable (and seen) world cells the robots have observed, kept up to date scan by
/// scan from each robot's true pose.
///
/// A scan observes the cells its beams sweep in the ground truth: each beam marks the cells it
/// crosses before the cell it ends in (its noise-free range), and a beam whose return is closer
/// than range_min marks nothing, as the robots' mappers do. Where neighbouring beams are more than
/// a cell apart (beyond beams / 2 pi cells: 2.9 m for 360 beams at 0.05 m) a beam also marks the
/// free cells beside it across its minor axis, the rest of its sector: the explorable-area pass
/// casts three rays per beam, so that a room the robots see in full from their starts counts as
/// explored at once.
/// Coverage is therefore a measure of what the fleet has seen, independent of where a drifting
/// localisation or a map grid offset by a fraction of a cell puts the cells in the robots' maps.
class CoverageTracker {
 public:
  CoverageTracker(const World& world, const Observability& obs, std::size_t robots,
                  const LidarParams& lidar);

  /// Robot `r` took `scan` at world pose `pose` (its true pose).
  void observe(std::size_t r, const Pose2D& pose, const Scan& scan);

  /// Fraction of the explorable cells some robot observed.
  double coverage() const { return fraction(covered_, cells_.size()); }
  /// Fraction of the explorable cells robot r observed.
  double robotCoverage(std::size_t r) const {
    return fraction(robot_covered_.at(r), cells_.size());
  }
  /// Explorable cells observed by more than one robot, counted once per extra robot, over the
  /// explorable cells observed by any: sum_r |own_r| / |union| - 1, in [0, robots - 1]; 0 before
  /// anything is observed.
  double overlap() const;
  std::size_t observableCells() const { return cells_.size(); }
  /// Fraction of the seen cells (every cell a sampled pose marks free) some robot observed.
  double seenCoverage() const { return fraction(seen_covered_, seen_total_); }
  std::size_t seenCells() const { return seen_total_; }
  /// World cell indices of the explorable cells.
  const std::vector<int>& cells() const { return cells_; }
  /// Has some robot observed explorable cell k (index into cells())?
  bool covered(std::size_t k) const { return any_[static_cast<std::size_t>(cells_[k])] != 0; }

 private:
  static constexpr int kBlockBits = 3;  ///< blocks of 8 x 8 cells
  enum Kind : std::uint8_t { kNone = 0, kSeen = 1, kObservable = 2 };

  static double fraction(std::size_t part, std::size_t whole) {
    return whole ? static_cast<double>(part) / static_cast<double>(whole) : 0.;
  }
  /// One beam in cell units from (ox, oy) along unit (dx, dy), up to max_t cells.
  void sweep(std::size_t r, double ox, double oy, double dx, double dy, double max_t);
  /// The part of that beam inside block b = (bx, by), ray parameters t_in to t_end [cells].
  void walkBlock(std::size_t r, std::size_t b, int bx, int by, double ox, double oy, double dx,
                 double dy, double t_in, double t_end, bool x_major);
  /// Mark world cell `c` (in block `b`) observed by robot r.
  void mark(std::size_t r, std::size_t c, std::size_t b);
  std::size_t block(int x, int y) const {
    return static_cast<std::size_t>(y >> kBlockBits) * static_cast<std::size_t>(bw_) +
           static_cast<std::size_t>(x >> kBlockBits);
  }

  int w_{0}, h_{0}, bw_{0}, bh_{0};
  const std::uint8_t* blocked_{nullptr};          ///< World::blockedGrid()
  double res_{1.}, origin_x_{0.}, origin_y_{0.};  ///< the world grid [m/cell], [m]
  double range_min_{0.};                          ///< [m]
  double gap_t_{0.};  ///< [cells] distance beyond which neighbouring beams are > 1 cell apart
  std::vector<std::uint8_t> kind_;  ///< per world cell
  std::vector<int> cells_;          ///< the explorable cells
  std::size_t seen_total_{0};
  std::vector<std::uint16_t> seen_in_block_;     ///< per block: seen cells
  std::vector<std::vector<std::uint8_t>> mine_;  ///< per robot, per cell: observed
  /// Per robot, per block: seen cells the robot has not observed. A beam crosses a block with
  /// none left without walking its cells.
  std::vector<std::vector<std::uint16_t>> left_;
  std::vector<std::uint8_t> any_;  ///< per cell: observed by some robot
  std::size_t covered_{0}, seen_covered_{0};
  std::vector<std::size_t> robot_covered_;
  /// \brief The last scan a robot observed from.
  struct LastScan {
    Pose2D pose{std::nan(""), 0., 0.};  ///< world frame
    std::vector<float> ranges;          ///< true ranges [m]
  };
  std::vector<LastScan> last_;
  double increment_{0.};           ///< [rad] beam spacing of cos_ / sin_
  std::vector<double> cos_, sin_;  ///< beam directions at yaw 0
};

}  // namespace tmrrt::sim
