// Generated building layouts: determinism, area, reachability, starts, the shape of each kind and
// the laser-scan artefacts, all checked on the map itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "tmrrt/map2d/map_io.h"
#include "tmrrt/sim/layout_generator.h"
#include "tmrrt/sim/world.h"

namespace tmrrt::sim {
namespace {

using map2d::Cell;

const LayoutKind kKinds[] = {LayoutKind::Hall, LayoutKind::Tree, LayoutKind::Loop,
                             LayoutKind::Rooms, LayoutKind::Mixed};

LayoutSpec spec(LayoutKind kind, std::uint64_t seed, double area, bool scan = false) {
  LayoutSpec s;
  s.kind = kind;
  s.seed = seed;
  s.area = area;
  s.scan_style = scan;
  return s;
}

std::string key(const LayoutSpec& s) {
  std::ostringstream k;
  k << toString(s.kind) << s.seed << '/' << s.area << '/' << s.resolution << '/'
    << toString(s.doors) << '/' << s.wall_thickness << '/' << s.scan_style << '/'
    << s.max_rotation_deg << '/' << s.start_count;
  return k.str();
}

/// Layouts are shared between tests (the sanitizer build generates slowly).
const Layout& layoutFor(const LayoutSpec& s) {
  static std::map<std::string, Layout> cache;
  auto it = cache.find(key(s));
  if (it == cache.end()) it = cache.emplace(key(s), generateLayout(s)).first;
  return it->second;
}

std::string describe(const LayoutSpec& s) {
  return toString(s.kind) + " seed " + std::to_string(s.seed) + " area " +
         std::to_string(static_cast<int>(s.area)) + (s.scan_style ? " scan" : "");
}

double freeArea(const map2d::Map2D& m) {
  return static_cast<double>(m.count(Cell::Free)) * m.resolution() * m.resolution();
}

/// \brief Cells a disc of `radius` can be centred on (clearance to every blocked cell centre at
/// least radius + half a cell), split into 8-connected regions.
struct DiscRegions {
  std::vector<int> label;         ///< region of each cell, -1 where the disc does not fit
  std::vector<std::size_t> size;  ///< cells per region
};

DiscRegions discRegions(const World& w, double radius) {
  DiscRegions r;
  const int W = w.width(), H = w.height();
  r.label.assign(static_cast<std::size_t>(W) * H, -1);
  const double need = radius + w.resolution() / 2.;
  std::vector<char> ok(r.label.size());
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) ok[static_cast<std::size_t>(y) * W + x] = w.clearance(x, y) >= need;
  for (std::size_t s = 0; s < ok.size(); ++s) {
    if (!ok[s] || r.label[s] >= 0) continue;
    const int id = static_cast<int>(r.size.size());
    std::vector<int> stack{static_cast<int>(s)};
    r.label[s] = id;
    std::size_t n = 0;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      ++n;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = c % W + dx, y = c / W + dy;
          if (x < 0 || y < 0 || x >= W || y >= H) continue;
          const std::size_t i = static_cast<std::size_t>(y) * W + x;
          if (ok[i] && r.label[i] < 0) {
            r.label[i] = id;
            stack.push_back(static_cast<int>(i));
          }
        }
    }
    r.size.push_back(n);
  }
  return r;
}

int regionAt(const DiscRegions& r, const World& w, const Pose2D& p) {
  const auto c = w.truth().worldToCell(p.x, p.y);
  return c ? r.label[static_cast<std::size_t>(c->y) * w.width() + c->x] : -1;
}

/// \brief A 4-connected component of cells that are not free.
struct Blob {
  std::size_t cells{0};
  int x0{0}, y0{0}, x1{0}, y1{0};  ///< bounding box [cells]
  bool touches_edge{false};
  bool touches_unknown{false};  ///< has an unknown cell, or one next to it
  double minExtent(double res) const { return std::min(x1 - x0 + 1, y1 - y0 + 1) * res; }
  double maxExtent(double res) const { return std::max(x1 - x0 + 1, y1 - y0 + 1) * res; }
};

std::vector<Blob> blobs(const map2d::Map2D& m, bool occupied_only) {
  const int W = m.width(), H = m.height();
  auto in_blob = [&](int x, int y) {
    const Cell c = m.cellUnchecked(x, y);
    return occupied_only ? c == Cell::Occupied : c != Cell::Free;
  };
  std::vector<char> seen(static_cast<std::size_t>(W) * H, 0);
  std::vector<Blob> out;
  for (int sy = 0; sy < H; ++sy)
    for (int sx = 0; sx < W; ++sx) {
      if (seen[static_cast<std::size_t>(sy) * W + sx] || !in_blob(sx, sy)) continue;
      Blob b{0, sx, sy, sx, sy, false, false};
      std::vector<std::pair<int, int>> stack{{sx, sy}};
      seen[static_cast<std::size_t>(sy) * W + sx] = 1;
      while (!stack.empty()) {
        const auto [x, y] = stack.back();
        stack.pop_back();
        ++b.cells;
        b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
        b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
        b.touches_edge = b.touches_edge || x == 0 || y == 0 || x == W - 1 || y == H - 1;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            b.touches_unknown = b.touches_unknown || m.get(x + dx, y + dy) == Cell::Unknown;
        const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
        for (int k = 0; k < 4; ++k) {
          if (!m.inBounds(nx[k], ny[k])) continue;
          const std::size_t i = static_cast<std::size_t>(ny[k]) * W + nx[k];
          if (!seen[i] && in_blob(nx[k], ny[k])) {
            seen[i] = 1;
            stack.push_back({nx[k], ny[k]});
          }
        }
      }
      out.push_back(b);
    }
  return out;
}

/// Non-free regions enclosed by free space (holes of the floor: courtyards, shelves, furniture).
std::vector<Blob> enclosedObstacles(const map2d::Map2D& m) {
  std::vector<Blob> out;
  for (const Blob& b : blobs(m, false))
    if (!b.touches_edge) out.push_back(b);
  return out;
}

double largestEnclosedMinExtent(const map2d::Map2D& m) {
  double best = 0.;
  for (const Blob& b : enclosedObstacles(m)) best = std::max(best, b.minExtent(m.resolution()));
  return best;
}

/// Occupied cells with three or four free 4-neighbours: one-cell bumps and specks.
int thinOccupiedCells(const map2d::Map2D& m) {
  int n = 0;
  for (int y = 1; y + 1 < m.height(); ++y)
    for (int x = 1; x + 1 < m.width(); ++x) {
      if (m.cellUnchecked(x, y) != Cell::Occupied) continue;
      const int free = (m.get(x + 1, y) == Cell::Free) + (m.get(x - 1, y) == Cell::Free) +
                       (m.get(x, y + 1) == Cell::Free) + (m.get(x, y - 1) == Cell::Free);
      n += free >= 3;
    }
  return n;
}

/// Occupied specks: occupied components of at most 4 cells away from unknown space.
int occupiedSpecks(const map2d::Map2D& m) {
  int n = 0;
  for (const Blob& b : blobs(m, true)) n += b.cells <= 4 && !b.touches_unknown;
  return n;
}

/// Free cells with an unknown 8-neighbour (in a drawn map walls always separate the two).
int freeNextToUnknown(const map2d::Map2D& m) {
  int n = 0;
  for (int y = 0; y < m.height(); ++y)
    for (int x = 0; x < m.width(); ++x) {
      if (m.cellUnchecked(x, y) != Cell::Free) continue;
      bool unknown = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          unknown = unknown || m.get(x + dx, y + dy) == Cell::Unknown;
      n += unknown;
    }
  return n;
}

/// Does the free space (8-connected) around `p` reach a cell next to unknown space?
bool seesOutside(const map2d::Map2D& m, const Pose2D& p) {
  const auto start = m.worldToCell(p.x, p.y);
  if (!start) return false;
  const int W = m.width();
  std::vector<char> seen(m.raster().size(), 0);
  std::vector<map2d::CellIndex> stack{*start};
  seen[static_cast<std::size_t>(start->y) * W + start->x] = 1;
  while (!stack.empty()) {
    const auto c = stack.back();
    stack.pop_back();
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = c.x + dx, y = c.y + dy;
        const Cell s = m.get(x, y);
        if (s == Cell::Unknown) return true;
        if (s != Cell::Free || seen[static_cast<std::size_t>(y) * W + x]) continue;
        seen[static_cast<std::size_t>(y) * W + x] = 1;
        stack.push_back({x, y});
      }
  }
  return false;
}

// --- determinism -------------------------------------------------------------------------------

TEST(LayoutGenerator, SameSpecAndSeedGiveTheSameMapAndStarts) {
  for (bool scan : {false, true}) {
    const LayoutSpec s = spec(LayoutKind::Mixed, 11, 400., scan);
    const Layout a = generateLayout(s), b = generateLayout(s);
    EXPECT_EQ(a.map.info().width, b.map.info().width);
    EXPECT_EQ(a.map.info().height, b.map.info().height);
    EXPECT_TRUE(a.map.raster() == b.map.raster()) << describe(s);
    ASSERT_EQ(a.close.size(), b.close.size());
    for (std::size_t i = 0; i < a.close.size(); ++i) {
      EXPECT_EQ(a.close[i].x, b.close[i].x);
      EXPECT_EQ(a.close[i].y, b.close[i].y);
      EXPECT_EQ(a.far[i].x, b.far[i].x);
      EXPECT_EQ(a.far[i].yaw, b.far[i].yaw);
    }
  }
}

TEST(LayoutGenerator, DifferentSeedsGiveDifferentMaps) {
  for (LayoutKind kind : kKinds) {
    const Layout& a = layoutFor(spec(kind, 1, 300.));
    const Layout& b = layoutFor(spec(kind, 2, 300.));
    EXPECT_FALSE(a.map.info().width == b.map.info().width &&
                 a.map.info().height == b.map.info().height && a.map.raster() == b.map.raster())
        << toString(kind);
  }
}

// --- area, reachability, starts -----------------------------------------------------------------

TEST(LayoutGenerator, FreeAreaIsWithinAQuarterOfTheTarget) {
  for (LayoutKind kind : kKinds)
    for (std::uint64_t seed : {1, 2, 3})
      for (double area : {200., 500.}) {
        const LayoutSpec s = spec(kind, seed, area);
        const Layout& l = layoutFor(s);
        EXPECT_NEAR(freeArea(l.map), area, 0.25 * area) << describe(s);
        EXPECT_DOUBLE_EQ(l.free_area, freeArea(l.map));
      }
}

/// Every region where a 0.30 m disc fits and that is larger than 0.5 m^2 of centres is the one the
/// starts are in.
void expectReachableFromStarts(const LayoutSpec& s) {
  const Layout& l = layoutFor(s);
  const World w(l.map, "gen");
  const DiscRegions r = discRegions(w, kLayoutReachRadius);
  const int home = regionAt(r, w, l.close.front());
  ASSERT_GE(home, 0) << describe(s);
  for (const auto* set : {&l.close, &l.far})
    for (const Pose2D& p : *set) EXPECT_EQ(regionAt(r, w, p), home) << describe(s);
  const double cell_area = l.map.resolution() * l.map.resolution();
  for (std::size_t i = 0; i < r.size.size(); ++i) {
    if (static_cast<int>(i) == home) continue;
    EXPECT_LT(static_cast<double>(r.size[i]) * cell_area, 0.5)
        << describe(s) << ": a region of " << r.size[i] * cell_area << " m^2 is cut off";
  }
  EXPECT_FALSE(l.sealed) << describe(s);
}

TEST(LayoutGenerator, LargeFreeRegionsAreReachableFromTheStarts) {
  for (LayoutKind kind : kKinds)
    for (std::uint64_t seed : {1, 2, 3}) {
      expectReachableFromStarts(spec(kind, seed, 300.));
      expectReachableFromStarts(spec(kind, seed, 300., true));
    }
}

TEST(LayoutGenerator, NarrowDoorsAtATenthOfAMetreStayPassable) {
  for (LayoutKind kind : {LayoutKind::Rooms, LayoutKind::Tree, LayoutKind::Loop}) {
    LayoutSpec s = spec(kind, 4, 400., true);
    s.resolution = 0.1;
    s.doors = DoorStyle::Narrow;
    expectReachableFromStarts(s);
    EXPECT_GE(layoutFor(s).rooms, 10) << describe(s);
  }
}

TEST(LayoutGenerator, StartsAreCollisionFreeAndTheCloseOnes2_05mApart) {
  for (LayoutKind kind : kKinds) {
    const LayoutSpec s = spec(kind, 1, 300., true);
    const Layout& l = layoutFor(s);
    const World w(l.map, "gen");
    ASSERT_EQ(l.close.size(), 24u) << describe(s);
    ASSERT_EQ(l.far.size(), 24u) << describe(s);
    for (const auto* set : {&l.close, &l.far})
      for (const Pose2D& p : *set)
        EXPECT_FALSE(w.discCollides(p.x, p.y, kLayoutStartClearance)) << describe(s);
    std::vector<double> nearest;
    for (std::size_t i = 0; i < l.close.size(); ++i) {
      double d = 1e9;
      for (std::size_t j = 0; j < l.close.size(); ++j)
        if (i != j)
          d = std::min(d, std::hypot(l.close[i].x - l.close[j].x, l.close[i].y - l.close[j].y));
      EXPECT_GE(d, kLayoutCloseSpacing - 1e-9) << describe(s);
      nearest.push_back(d);
    }
    std::sort(nearest.begin(), nearest.end());
    EXPECT_LE(nearest[nearest.size() / 2], kLayoutCloseSpacing + 0.15) << describe(s);
    // Far starts are spread: their mean distance from the entrance exceeds the close ones'.
    auto mean_from_entrance = [&](const std::vector<Pose2D>& set) {
      double sum = 0.;
      for (const Pose2D& p : set) sum += std::hypot(p.x - l.entrance.x(), p.y - l.entrance.y());
      return sum / static_cast<double>(set.size());
    };
    EXPECT_GT(mean_from_entrance(l.far), 1.3 * mean_from_entrance(l.close)) << describe(s);
  }
}

// --- kinds
// ----------------------------------------------------------------------------------------

TEST(LayoutGenerator, TreeHasLongDeadEndBranchesAndNoCycles) {
  for (std::uint64_t seed : {1, 2}) {
    const LayoutSpec s = spec(LayoutKind::Tree, seed, 1000.);
    const Layout& l = layoutFor(s);
    int long_branches = 0;
    for (const LayoutSegment& b : l.branches) {
      if (b.length() < 8.) continue;
      ++long_branches;
      for (double t = 0.3; t <= b.length() - 0.3; t += 0.5) {  // the centreline is floor
        const Eigen::Vector2d p = b.a + (b.b - b.a) * (t / b.length());
        const auto c = l.map.worldToCell(p.x(), p.y());
        ASSERT_TRUE(c.has_value());
        EXPECT_EQ(l.map.get(*c), Cell::Free) << describe(s) << " at " << p.transpose();
      }
    }
    EXPECT_GE(long_branches, 3) << describe(s);
    // Every hole of the floor is a piece of furniture (at most 1.6 x 1.2 m): no cycle of
    // corridors or rooms encloses more.
    double largest = 0.;
    for (const Blob& b : enclosedObstacles(l.map))
      largest =
          std::max(largest, static_cast<double>(b.cells) * l.map.resolution() * l.map.resolution());
    EXPECT_LT(largest, 2.) << describe(s);
  }
}

TEST(LayoutGenerator, LoopCorridorsEncloseACourtyard) {
  for (std::uint64_t seed : {1, 2}) {
    const LayoutSpec s = spec(LayoutKind::Loop, seed, 800.);
    const Layout& l = layoutFor(s);
    EXPECT_GE(l.loops, 1);
    EXPECT_GE(largestEnclosedMinExtent(l.map), 5.) << describe(s);
  }
}

TEST(LayoutGenerator, HallIsOneLargeOpenSpaceWithShelfRows) {
  for (std::uint64_t seed : {1, 2}) {
    LayoutSpec s = spec(LayoutKind::Hall, seed, 800.);
    s.doors = DoorStyle::Narrow;
    const Layout& l = layoutFor(s);
    int shelves = 0;
    for (const Blob& b : enclosedObstacles(l.map))
      shelves += b.maxExtent(l.map.resolution()) >= 3. && b.minExtent(l.map.resolution()) <= 1.5;
    EXPECT_GE(shelves, 6) << describe(s);
    // Regions of a 0.5 m disc: narrow doors cut the offices off, the hall stays one region.
    const World w(l.map, "gen");
    const DiscRegions r = discRegions(w, 0.5);
    const std::size_t largest = *std::max_element(r.size.begin(), r.size.end());
    const double cell_area = l.map.resolution() * l.map.resolution();
    EXPECT_GT(static_cast<double>(largest) * cell_area, 0.4 * freeArea(l.map)) << describe(s);
  }
}

TEST(LayoutGenerator, RoomsLayoutHasManySmallRooms) {
  for (std::uint64_t seed : {1, 2}) {
    LayoutSpec s = spec(LayoutKind::Rooms, seed, 600.);
    s.doors = DoorStyle::Narrow;
    const Layout& l = layoutFor(s);
    // A 0.5 m disc does not pass a narrow door: each room is a region of its own.
    const World w(l.map, "gen");
    const DiscRegions r = discRegions(w, 0.5);
    const double cell_area = l.map.resolution() * l.map.resolution();
    int rooms = 0;
    for (std::size_t n : r.size) rooms += static_cast<double>(n) * cell_area >= 0.5;
    EXPECT_GE(rooms, 25) << describe(s);
    EXPECT_GE(l.rooms, 25) << describe(s);
  }
}

// --- scan style
// -----------------------------------------------------------------------------------

TEST(LayoutGenerator, ScanStyleDrawsJaggedWallsSpecksAndGapsAndTheCleanStyleNone) {
  for (LayoutKind kind : kKinds) {
    const LayoutSpec clean = spec(kind, 5, 400.);
    const Layout& c = layoutFor(clean);
    EXPECT_EQ(thinOccupiedCells(c.map), 0) << describe(clean);
    EXPECT_EQ(occupiedSpecks(c.map), 0) << describe(clean);
    EXPECT_EQ(freeNextToUnknown(c.map), 0) << describe(clean);
    EXPECT_EQ(c.rotation, 0.);
    EXPECT_EQ(c.artefacts.bumps + c.artefacts.dents + c.artefacts.specks + c.artefacts.wall_gaps,
              0);

    const LayoutSpec scan = spec(kind, 5, 400., true);
    const Layout& n = layoutFor(scan);
    const int thin = thinOccupiedCells(n.map), specks = occupiedSpecks(n.map);
    const int leaks = freeNextToUnknown(n.map);
    std::cout << describe(scan) << ": " << thin << " thin occupied cells, " << specks << " specks, "
              << leaks << " free cells next to unknown, " << n.artefacts.bumps << " bumps, "
              << n.artefacts.dents << " dents, " << n.artefacts.wall_gaps << " gaps, rotation "
              << n.rotation * 180. / 3.14159265358979 << " deg\n";
    EXPECT_GE(thin, 20) << describe(scan);
    EXPECT_GE(specks, 10) << describe(scan);
    EXPECT_GE(leaks, 20) << describe(scan);
    EXPECT_GE(n.artefacts.wall_gaps, 2) << describe(scan);
    EXPECT_GE(n.artefacts.dents, 5) << describe(scan);
    EXPECT_GE(std::abs(n.rotation), 0.5 * 3.14159265358979 / 180. - 1e-12) << describe(scan);
    EXPECT_LE(std::abs(n.rotation), 3.0 * 3.14159265358979 / 180. + 1e-12) << describe(scan);
    // A wall gap lets the LiDAR see outside from the floor the robots start on.
    EXPECT_TRUE(seesOutside(n.map, n.close.front())) << describe(scan);
    EXPECT_FALSE(seesOutside(c.map, c.close.front())) << describe(clean);
  }
}

TEST(LayoutGenerator, ScanStyleKeepsTheBuildingOfTheSeed) {
  for (LayoutKind kind : {LayoutKind::Tree, LayoutKind::Hall}) {
    const Layout& c = layoutFor(spec(kind, 6, 400.));
    LayoutSpec s = spec(kind, 6, 400., true);
    s.max_rotation_deg = 0.;  // same axes: the two drawings can be compared cell by cell
    const Layout& n = layoutFor(s);
    // The scan drawing has a wider margin (for the leaks) on every side.
    const int dx = static_cast<int>(std::lround((n.map.width() - c.map.width()) / 2.));
    const int dy = static_cast<int>(std::lround((n.map.height() - c.map.height()) / 2.));
    std::size_t same = 0, total = 0;
    for (int y = 0; y < c.map.height(); ++y)
      for (int x = 0; x < c.map.width(); ++x) {
        if (c.map.cellUnchecked(x, y) != Cell::Free) continue;
        ++total;
        same += n.map.get(x + dx, y + dy) == Cell::Free;
      }
    EXPECT_GT(static_cast<double>(same), 0.97 * static_cast<double>(total)) << toString(kind);
  }
}

// --- spec, scale, command line ------------------------------------------------------------------

TEST(LayoutGenerator, BadSpecNamesTheField) {
  auto message = [](LayoutSpec s) {
    try {
      generateLayout(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  LayoutSpec s;
  s.area = 50.;
  EXPECT_NE(message(s).find("area"), std::string::npos);
  s = LayoutSpec{};
  s.resolution = 0.5;
  EXPECT_NE(message(s).find("resolution"), std::string::npos);
  s = LayoutSpec{};
  s.narrow_door_min = 0.6;
  EXPECT_NE(message(s).find("narrow_door_min"), std::string::npos);
  s = LayoutSpec{};
  s.wall_thickness = 0.;
  EXPECT_NE(message(s).find("wall_thickness"), std::string::npos);
  EXPECT_EQ(layoutKindFromString("hall"), LayoutKind::Hall);
  EXPECT_FALSE(layoutKindFromString("castle").has_value());
  EXPECT_EQ(doorStyleFromString("wide"), DoorStyle::Wide);
}

TEST(LayoutGenerator, TenThousandSquareMetresGenerate) {
  const LayoutSpec s = spec(LayoutKind::Mixed, 1, 10000., true);
  const auto t0 = std::chrono::steady_clock::now();
  const Layout& l = layoutFor(s);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << describe(s) << ": " << l.map.width() << " x " << l.map.height() << " cells, free "
            << freeArea(l.map) << " m^2, generated in " << seconds << " s\n";
  EXPECT_NEAR(freeArea(l.map), 10000., 2500.);
  EXPECT_EQ(l.close.size(), 24u);
}

int runMakeMaps(const std::string& args) {
  const std::string cmd =
      std::string(TMRRT_BINARY_DIR) + "/bin/make_maps " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(LayoutGenerator, MakeMapsWritesALayoutAndRefusesBadArguments) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("tmrrt_layout_test_" + std::to_string(::getpid()));  // builds may run at once
  std::filesystem::remove_all(dir);
  ASSERT_EQ(runMakeMaps("--layout rooms --seed 3 --area 200 --out " + dir.string()), 0);
  for (const char* f : {"gen_rooms_3.yaml", "gen_rooms_3.pgm", "gen_rooms_3.starts.yaml"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  const World w(map2d::loadMap((dir / "gen_rooms_3.yaml").string()), "gen_rooms_3");
  const auto starts = defaultStarts(w, (dir / "gen_rooms_3.yaml").string(), 20, "close", 0.22);
  EXPECT_EQ(starts.size(), 20u);
  EXPECT_EQ(runMakeMaps("--layout rooms --seed 3 --area 200 --bogus --out " + dir.string()), 2);
  EXPECT_EQ(runMakeMaps("--layout rooms --seed x --out " + dir.string()), 2);
  EXPECT_EQ(runMakeMaps("--layout rooms --seed 3 --area 50 --out " + dir.string()), 2);
  EXPECT_EQ(runMakeMaps("--layout rooms --seed 3 --area 2e5 --out " + dir.string()), 2);
  EXPECT_EQ(runMakeMaps("--layout castle --seed 3 --out " + dir.string()), 2);
  EXPECT_EQ(runMakeMaps("--layout rooms --seed 3 --resolution abc --out " + dir.string()), 2);
  EXPECT_EQ(runMakeMaps("--layout rooms --seed 3"), 2);
  // The bundled-maps mode takes one folder and no generator option; an unknown flag is no folder.
  EXPECT_EQ(runMakeMaps("--seed 3 " + dir.string()), 2);
  EXPECT_EQ(runMakeMaps("--bogus"), 2);
  EXPECT_FALSE(std::filesystem::exists("--bogus"));
  EXPECT_EQ(runMakeMaps("--layout rooms --seed 3 --name a/b --out " + dir.string()), 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tmrrt::sim
