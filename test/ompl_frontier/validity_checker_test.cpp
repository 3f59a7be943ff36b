#include "tmrrt/ompl_frontier/validity_checker.h"

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include "test_maps.h"
#include "tmrrt/map2d/map_io.h"
#include "tmrrt/ompl_frontier/state_space.h"

namespace tmrrt::ompl_frontier {
namespace {

using map2d::Cell;
using map2d::Map2D;

bool validAt(const ompl::base::SpaceInformationPtr& si, const MapValidityChecker& c, double x,
             double y) {
  ompl::base::ScopedState<> s(si);
  fromVector({x, y}, s.get());
  return c.isValid(s.get());
}

TEST(ValidityChecker, FreeIsValidUnknownOccupiedOutsideAreNot) {
  auto map = std::make_shared<Map2D>(map2d::GridInfo{10, 10, 0.1, 0., 0.}, Cell::Free);
  for (int y = 0; y < 10; ++y) {
    map->set(5, y, Cell::Occupied);
    map->set(8, y, Cell::Unknown);
    map->set(9, y, Cell::Unknown);
  }
  std::shared_ptr<const Map2D> cmap = map;
  auto si = makeSpaceInformation(cmap, mapBox(*cmap));
  for (CheckerBackend b : {CheckerBackend::Raster, CheckerBackend::OcTree}) {
    const auto c0 = makeValidityChecker(si, cmap, 0., b);
    EXPECT_EQ(c0->backend(), b);
    EXPECT_TRUE(validAt(si, *c0, 0.35, 0.35));
    EXPECT_TRUE(validAt(si, *c0, 0.45, 0.35));    // next to the wall
    EXPECT_FALSE(validAt(si, *c0, 0.55, 0.35));   // occupied
    EXPECT_FALSE(validAt(si, *c0, 0.85, 0.35));   // unknown
    EXPECT_FALSE(validAt(si, *c0, -0.01, 0.35));  // outside
    EXPECT_FALSE(validAt(si, *c0, 0.35, 1.0));    // on the far edge: outside
    // Robot radius 0.2 m = 2 cells: cell x = 3 (2 cells from the wall) is now invalid, x = 2 valid.
    const auto c2 = makeValidityChecker(si, cmap, 0.2, b);
    EXPECT_TRUE(validAt(si, *c2, 0.25, 0.55));
    EXPECT_FALSE(validAt(si, *c2, 0.35, 0.55));
    EXPECT_FALSE(validAt(si, *c2, 0.45, 0.55));
    EXPECT_FALSE(validAt(si, *c2, 0.75, 0.55));  // x = 7: 2 cells right of the wall
  }
}

TEST(ValidityChecker, DiscOffsetsAndBadRadius) {
  EXPECT_TRUE(discOffsets(0., 0.1).empty());
  EXPECT_EQ(discOffsets(0.1, 0.1).size(), 4u);   // 4-neighbours
  EXPECT_EQ(discOffsets(0.15, 0.1).size(), 8u);  // + diagonals (sqrt 2 = 1.41 cells)
  EXPECT_EQ(discOffsets(0.2, 0.1).size(), 12u);
  try {
    discOffsets(-1., 0.1);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("robot_radius"), std::string::npos);
  }
  EXPECT_THROW(discOffsets(std::nan(""), 0.1), std::invalid_argument);
}

/// Both backends agree on every cell of a map, without and with a robot radius.
void expectAgreement(const std::string& yaml, double radius) {
  auto map = std::make_shared<const Map2D>(map2d::loadMap(yaml));
  auto si = makeSpaceInformation(map, mapBox(*map));
  const auto raster = makeValidityChecker(si, map, radius, CheckerBackend::Raster);
  const auto octree = makeValidityChecker(si, map, radius, CheckerBackend::OcTree);
  std::size_t valid = 0, disagree = 0;
  ompl::base::ScopedState<> s(si);
  for (int y = 0; y < map->height(); ++y)
    for (int x = 0; x < map->width(); ++x) {
      const bool a = raster->isCellValid(x, y);
      disagree += a != octree->isCellValid(x, y);
      fromVector(map->cellToWorld(x, y), s.get());
      disagree += a != raster->isValid(s.get());
      disagree += a != octree->isValid(s.get());
      valid += a;
    }
  EXPECT_EQ(disagree, 0u) << yaml << " radius " << radius;
  EXPECT_GT(valid, 100u) << yaml;
  if (radius == 0.) {
    EXPECT_EQ(valid, map->count(Cell::Free)) << yaml;
  }
}

TEST(ValidityChecker, BackendsAgreeOnEveryCellOfTheBundledMaps) {
  const std::filesystem::path maps = std::filesystem::path(TMRRT_SOURCE_DIR) / "maps";
  std::vector<std::string> files{(maps / "willow-full.yaml").string(),
                                 (maps / "turtlebot3_world.yaml").string()};
  for (const auto& entry : std::filesystem::directory_iterator(maps)) {
    const std::string name = entry.path().filename().string();
    const std::string stem = entry.path().stem().string();  // map_a.yaml, not map_a.starts.yaml
    if (name.rfind("map_", 0) == 0 && entry.path().extension() == ".yaml" &&
        stem.find('.') == std::string::npos)
      files.push_back(entry.path().string());
  }
  for (const std::string& f : files) expectAgreement(f, 0.);
  expectAgreement((maps / "turtlebot3_world.yaml").string(), 0.15);
}

}  // namespace
}  // namespace tmrrt::ompl_frontier

namespace tmrrt::ompl_frontier {
namespace {

TEST(KnownBox, FollowsWritesAndMatchesAScan) {
  map2d::Map2D m(map2d::GridInfo{50, 40, 0.1, -1.0, 2.0});
  EXPECT_FALSE(knownBox(m).has_value());
  m.set(10, 5, map2d::Cell::Free);
  ASSERT_TRUE(knownBox(m).has_value());
  EXPECT_NEAR(knownBox(m)->lo.x(), 0.0, 1e-9);  // -1.0 + 10 cells of 0.1 m
  m.set(30, 25, map2d::Cell::Occupied);         // same object, new revision: not the cached box
  EXPECT_NEAR(knownBox(m)->hi.x(), 2.1, 1e-9);
  EXPECT_NEAR(knownBox(m)->hi.y(), 4.6, 1e-9);
  map2d::Map2D copy = m;  // another identity, same contents
  copy.set(0, 0, map2d::Cell::Free);
  EXPECT_NEAR(knownBox(copy)->lo.x(), -1.0, 1e-9);
  EXPECT_NEAR(knownBox(m)->lo.x(), 0.0, 1e-9);
  EXPECT_EQ(knownBox(m)->hi, scanKnownBox(m)->hi);
}

TEST(KnownBox, IncrementalBoxEqualsAFullScanThroughWritesCopiesAndClears) {
  // A map over several tiles, written at random (known cells going back to unknown too), copied
  // and cleared; another grid in between: the tile-wise box always equals the full scan.
  std::mt19937 rng(9);
  map2d::Map2D m(map2d::GridInfo{200, 150, 0.05, -3.0, 1.0});
  map2d::Map2D other(map2d::GridInfo{70, 90, 0.05, -3.0, 1.0});
  std::uniform_int_distribution<int> x(0, 199), y(0, 149), state(0, 2), burst(1, 40);
  const map2d::Cell states[] = {map2d::Cell::Unknown, map2d::Cell::Free, map2d::Cell::Occupied};
  auto expectScan = [](const map2d::Map2D& map) {
    const auto a = knownBox(map), b = scanKnownBox(map);
    ASSERT_EQ(a.has_value(), b.has_value());
    if (a) {
      EXPECT_EQ(a->lo, b->lo);
      EXPECT_EQ(a->hi, b->hi);
    }
  };
  for (int step = 0; step < 300; ++step) {
    for (int k = burst(rng); k > 0; --k) m.set(x(rng), y(rng), states[state(rng)]);
    expectScan(m);
    if (step % 37 == 0) {
      map2d::Map2D copy = m;
      copy.set(x(rng), y(rng), map2d::Cell::Unknown);
      expectScan(copy);
      expectScan(m);
    }
    if (step % 53 == 0) {
      other.set(3, 4, map2d::Cell::Free);
      expectScan(other);
    }
    if (step % 101 == 100) m.fill(map2d::Cell::Unknown);
  }
}

}  // namespace
}  // namespace tmrrt::ompl_frontier
