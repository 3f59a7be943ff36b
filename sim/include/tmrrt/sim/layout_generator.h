// Seeded building layouts for the simulator: warehouse halls, corridor trees, ring corridors and
// office floors, drawn as ground-truth maps with start sets, optionally with the look of a
// laser-scan (SLAM) map. Used to evaluate exploration strategies on layouts nobody tuned them on.
//
// A layout is planned in metres as axis-aligned boxes (floors: rooms, corridors, halls; doors
// through the walls between them; blocks: shelves, pillars, furniture), then drawn at the map's
// resolution: cells within the wall thickness of the floor become walls, everything else stays
// unknown. Every random choice comes from one std::mt19937_64 seeded from the spec's seed, mapped
// to ranges by this library, so a spec and seed give the same map on every run on a platform.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/map2d/map2d.h"
#include "tmrrt/sim/config.h"

namespace tmrrt::sim {

/// \brief The kinds of building generateLayout() draws.
enum class LayoutKind {
  Hall,   ///< warehouse hall: rows of shelves with aisles and cross aisles, pillars, office strip
  Tree,   ///< entrance lobby, long spine corridor, side corridors and sub-branches, dead ends
  Loop,   ///< ring corridor(s) around courtyards, cross corridors, rooms on both sides
  Rooms,  ///< office floor: parallel corridors lined with small rooms, doors between rooms
  Mixed,  ///< a main corridor with pieces of the other kinds on both sides
};

/// \brief Which door widths the layout uses.
enum class DoorStyle {
  Narrow,  ///< every door in [narrow_door_min, narrow_door_max]
  Wide,    ///< every door in [wide_door_min, wide_door_max]
  Mixed,   ///< each door narrow or wide with equal chance
};

/// Name of a kind ("hall", "tree", "loop", "rooms", "mixed").
std::string toString(LayoutKind kind);
/// Kind named `name`, nullopt for an unknown name.
std::optional<LayoutKind> layoutKindFromString(const std::string& name);
/// Name of a door style ("narrow", "wide", "mixed").
std::string toString(DoorStyle style);
/// Door style named `name`, nullopt for an unknown name.
std::optional<DoorStyle> doorStyleFromString(const std::string& name);

/// \brief What to generate. Defaults give a 1000 m^2 office floor at 0.05 m without scan noise.
struct LayoutSpec {
  LayoutKind kind{LayoutKind::Rooms};
  std::uint64_t seed{1};
  double area{1000.};       ///< target free floor area [m^2]; met within about 25 % for 200-10000
  double resolution{0.05};  ///< [m/cell], 0.02 to 0.2
  DoorStyle doors{DoorStyle::Mixed};
  double narrow_door_min{0.75};  ///< [m]; at least 0.75 (a 0.30 m lethal radius on a 0.1 m grid)
  double narrow_door_max{0.9};   ///< [m]
  double wide_door_min{1.2};     ///< [m]
  double wide_door_max{2.5};     ///< [m]
  double wall_thickness{0.10};   ///< [m]; at least one cell, two when the drawing is rotated
  bool scan_style{false};        ///< laser-scan look: jagged walls, specks, leaks, wall gaps
  /// Scan style: the drawing is rotated by a random angle of 0.5 deg to this many deg (either
  /// sign), so walls become staircases as in a SLAM map; 0 keeps it axis-aligned.
  double max_rotation_deg{3.};
  std::size_t start_count{24};  ///< poses in each start set; at least 20

  /// Throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

/// \brief A corridor centreline in the world frame of the map.
struct LayoutSegment {
  Eigen::Vector2d a{0., 0.}, b{0., 0.};  ///< end points [m]
  double width{0.};                      ///< corridor width [m]
  double length() const { return (b - a).norm(); }
};

/// \brief How many laser-scan artefacts were drawn (all 0 without scan style).
struct ScanArtefacts {
  int bumps{0};           ///< 1-2 cell bumps of wall into the free space
  int dents{0};           ///< 1-2 cell dents into walls
  int specks{0};          ///< occupied specks (1-4 cells) in free space
  int outside_specks{0};  ///< free specks outside the building
  int window_leaks{0};    ///< free rays outside, starting at an outer wall (glass)
  int wall_gaps{0};       ///< 1-3 cell gaps through outer walls with rays of free cells behind
};

/// \brief A generated building: the ground truth, its start sets and what it is made of.
struct Layout {
  map2d::Map2D map;                      ///< origin (0, 0); -1 outside the building
  std::vector<Pose2D> close;             ///< start_count poses 2.05 m apart around the entrance
  std::vector<Pose2D> far;               ///< start_count poses spread over the building
  Eigen::Vector2d entrance{0., 0.};      ///< where the close set gathers (lobby, staging zone) [m]
  double free_area{0.};                  ///< free cells of the map [m^2]
  double rotation{0.};                   ///< angle the drawing was rotated by [rad]
  int rooms{0};                          ///< rooms (offices, dead-end rooms, lobbies not counted)
  int doors{0};                          ///< door openings
  int shelves{0};                        ///< shelf segments (hall)
  int pillars{0};                        ///< pillars (hall)
  int loops{0};                          ///< independent corridor cycles (loop, mixed)
  std::vector<LayoutSegment> corridors;  ///< every corridor's centreline
  std::vector<LayoutSegment> branches;   ///< corridors that end in a dead end (or a room)
  ScanArtefacts artefacts;
  int draws{1};  ///< plans drawn until one passed the reachability check
  /// No plan passed: the regions the last one could not reach were turned into unknown space.
  bool sealed{false};
};

/// The clearance [m] the generator guarantees for reaching every free region from the starts.
constexpr double kLayoutReachRadius = 0.30;
/// Start poses clear a disc of this radius [m] (0.22 m footprint plus 0.15 m slack).
constexpr double kLayoutStartClearance = 0.37;
/// Spacing of the close start set [m].
constexpr double kLayoutCloseSpacing = 2.05;

/// Generate the building described by `spec`. Throws std::invalid_argument for a bad spec (see
/// LayoutSpec::validate) and std::runtime_error when the entrance is blocked or no start fits
/// (neither seen in practice). Guarantees: every free region of the floor larger than 0.25 m^2 of
/// disc centres is reachable from the entrance by a disc of radius kLayoutReachRadius (plans that
/// fail are drawn again; after four, the unreachable regions are sealed, Layout::sealed); every
/// start clears kLayoutStartClearance and lies in that reachable region; close starts are at
/// least kLayoutCloseSpacing apart.
Layout generateLayout(const LayoutSpec& spec);

}  // namespace tmrrt::sim
