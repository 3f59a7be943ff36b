// Internal to the layout generator: the random source and the plan of a building in metres
// (axis-aligned boxes), with the builders of each layout kind.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "tmrrt/sim/layout_generator.h"

namespace tmrrt::sim::layout {

/// \brief mt19937_64 with its own mapping to ranges (no std::uniform_*_distribution, whose output
/// differs between standard libraries).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : gen_(seed) {}
  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
  /// Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// Uniform integer in [lo, hi] (hi >= lo).
  int integer(int lo, int hi) {
    const auto n = static_cast<std::uint64_t>(hi - lo) + 1;
    return lo + static_cast<int>(gen_() % n);
  }
  /// True with probability p.
  bool chance(double p) { return uniform() < p; }
  /// +1 or -1 with equal chance.
  int sign() { return chance(0.5) ? 1 : -1; }

 private:
  std::mt19937_64 gen_;
};

/// splitmix64 of `x`: decorrelates the seeds of the sub-streams.
std::uint64_t mixSeed(std::uint64_t x);

/// \brief An axis-aligned box [x0, x1] x [y0, y1] in metres.
struct Box {
  double x0{0.}, y0{0.}, x1{0.}, y1{0.};
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  double area() const { return width() * height(); }
  Eigen::Vector2d centre() const { return {(x0 + x1) / 2., (y0 + y1) / 2.}; }
  /// Are the boxes at least `gap` [m] apart along x or along y (touching counts for gap 0)?
  bool separated(const Box& o, double gap) const;
};

/// The two axes; a corridor runs along one of them.
enum class Axis { X, Y };

/// Box from an interval along `axis` and an interval across it.
Box alongAxis(Axis axis, double a0, double a1, double n0, double n1);

/// \brief A building in metres before it is drawn. Floors never overlap (open connections touch);
/// doors fill the wall gap between two floors; blocks lie inside floors and never overlap.
struct Plan {
  std::vector<Box> floors;
  std::vector<Box> doors;
  std::vector<Box> blocks;
  std::vector<LayoutSegment> corridors;  ///< centrelines, plan frame
  std::vector<LayoutSegment> branches;   ///< dead-end corridors, plan frame
  Eigen::Vector2d entrance{0., 0.};      ///< where the close starts gather
  int entrance_floor{0};                 ///< index of the floor at the entrance
  int rooms{0}, shelves{0}, pillars{0}, loops{0};

  /// Free floor area [m^2]: floors and doors minus blocks.
  double freeArea() const;
  /// Bounding box of floors and doors.
  Box bounds() const;
  /// Move everything by (dx, dy) [m].
  void translate(double dx, double dy);
  /// Turn everything by 180 deg about the origin.
  void turnHalf();
  /// Append `other` (already placed).
  void append(const Plan& other);
};

/// \brief Door widths of a layout: narrow, wide or either.
struct DoorWidths {
  DoorStyle style{DoorStyle::Mixed};
  double narrow_min{0.75}, narrow_max{0.9};  ///< [m]
  double wide_min{1.2}, wide_max{2.5};       ///< [m]
};

/// \brief Adds floors, doors and blocks to a plan, snapping them to the drawing grid, and keeps
/// new floors clear of the existing ones.
class PlanBuilder {
 public:
  PlanBuilder(double resolution, double wall, const DoorWidths& doors, Rng& rng);

  Rng& rng() { return rng_; }
  double resolution() const { return res_; }
  double wall() const { return wall_; }
  const DoorWidths& doorWidths() const { return doors_; }
  Plan& plan() { return plan_; }
  const Plan& plan() const { return plan_; }

  /// Snap a coordinate [m] to the drawing grid.
  double snap(double v) const;
  Box snapped(const Box& b) const;
  /// From now on no floor may reach below `y` [m] (a piece of mixed keeps its entrance lowest).
  void setFloorLimit(double y) { floor_limit_ = y; }
  /// Is `b` at least `gap` [m] from every floor except the one with index `ignore`, and above the
  /// floor limit?
  bool fits(const Box& b, double gap, int ignore = -1) const;
  /// Add a floor (snapped); returns its index.
  int addFloor(const Box& b);
  /// Add a corridor floor with its centreline; returns its index.
  int addCorridor(const Box& b, Axis axis);
  /// Add a block (snapped) inside a floor.
  void addBlock(const Box& b);
  /// A door width [m] for the layout's style, at most `room` [m] (never below the narrow
  /// minimum: 0 when even that does not fit), rounded up to whole cells.
  double doorWidth(double room);
  /// A door through the wall between floors a and b (separated by one wall along x or y), placed
  /// at random along their shared stretch, `jamb` [m] from its ends. False if it does not fit.
  bool addDoorBetween(int a, int b, double jamb = 0.2);
  /// As addDoorBetween, with the door centred at `along` [m] on the shared stretch if possible.
  bool addDoorAt(int a, int b, double along, double width);
  /// The longest box that starts at `start` [m] on `axis`, grows in direction `dir` (+-1), spans
  /// [n0, n1] across the axis, is between `min_len` and `max_len` [m] long and fits `gap` [m] from
  /// the other floors (ignoring `ignore`, the floor it grows from); nullopt if none (snapped).
  std::optional<Box> longestFitting(Axis axis, double start, int dir, double n0, double n1,
                                    double min_len, double max_len, double gap, int ignore) const;
  /// Count floor `index` as a room that gets furniture with chance `furniture` (furnishRooms()).
  void markRoom(int index, double furniture);
  /// Furnish the marked rooms (after every door is in): a table or a desk, 0.8 m from the walls
  /// or flush with one, away from the doors.
  void furnishRooms();

 private:
  /// A table standing free in `room`, 0.8 m from its walls; false if the room is too small.
  bool placeTable(const Box& room);
  /// A desk flush with one wall of `room`, 0.8 m from the walls beside it and 1 m from doors.
  bool placeDesk(const Box& room);
  /// Is `b` at least `gap` [m] from every door?
  bool clearOfDoors(const Box& b, double gap) const;

  double res_;
  double wall_;
  DoorWidths doors_;
  Rng& rng_;
  Plan plan_;
  std::vector<std::pair<int, double>> furnish_;  ///< rooms to furnish, chance of furniture
  double floor_limit_{-1e300};                   ///< [m] lowest y a floor may reach
};

/// Options for a row of rooms along one side of a corridor.
struct RoomRow {
  int corridor{0};          ///< index of the corridor floor
  Axis axis{Axis::X};       ///< axis the corridor runs along
  int side{1};              ///< +1: rooms on the high side of the corridor, -1: the low side
  double from{0.}, to{0.};  ///< stretch along the axis [m]
  double depth{4.};         ///< room depth [m] (shallower ones are tried when this one collides)
  double min_width{3.}, max_width{5.};  ///< room width along the corridor [m]
  double neighbour_doors{0.2};          ///< chance of a door to the previous room of the row
  double furniture{0.4};                ///< chance of furniture in a room
};

/// Rooms along one corridor side, each with a door to the corridor; returns their floor indices.
std::vector<int> addRoomRow(PlanBuilder& b, const RoomRow& row);

/// The builders of each kind. `area` [m^2] sets discrete choices (how many corridors, pieces),
/// `stretch` (about 1) scales lengths so the caller can meet the area; `lobby` adds an entrance
/// lobby (standalone) instead of an entrance at the bottom edge of the plan (a piece of mixed).
void buildHall(PlanBuilder& b, double area, double stretch, bool lobby);
void buildTree(PlanBuilder& b, double area, double stretch, bool lobby);
void buildLoop(PlanBuilder& b, double area, double stretch, bool lobby);
void buildRooms(PlanBuilder& b, double area, double stretch, bool lobby);
void buildMixed(PlanBuilder& b, double area, double stretch);

/// The plan of `kind`, built with a fresh builder.
Plan buildPlan(LayoutKind kind, double resolution, double wall, const DoorWidths& doors, Rng& rng,
               double area, double stretch);

}  // namespace tmrrt::sim::layout
