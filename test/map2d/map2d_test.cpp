#include "tmrrt/map2d/map2d.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

namespace tmrrt::map2d {
namespace {

GridInfo smallInfo() {
  return GridInfo{10, 8, 0.05, -0.25, 1.0};
}

TEST(Map2D, NewMapIsUnknownAndTreeAgrees) {
  Map2D map(smallInfo());
  EXPECT_EQ(map.count(Cell::Unknown), 80u);
  EXPECT_TRUE(map.treeAndRasterAgree());
  EXPECT_EQ(map.tree().size(), 0u);
}

TEST(Map2D, WorldCellRoundTripAtEdges) {
  Map2D map(smallInfo());
  // Lower-left corner belongs to cell (0, 0); the far edge belongs to no cell.
  EXPECT_EQ(*map.worldToCell(-0.25, 1.0), (CellIndex{0, 0}));
  EXPECT_FALSE(map.worldToCell(-0.25 - 1e-9, 1.0).has_value());
  EXPECT_FALSE(map.worldToCell(-0.25 + 10 * 0.05, 1.0).has_value());
  EXPECT_FALSE(map.worldToCell(0.0, 1.0 + 8 * 0.05 + 1e-9).has_value());
  EXPECT_EQ(*map.worldToCell(-0.25 + 10 * 0.05 - 1e-9, 1.0 + 8 * 0.05 - 1e-9), (CellIndex{9, 7}));
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) {
      const Eigen::Vector2d w = map.cellToWorld(x, y);
      EXPECT_EQ(*map.worldToCell(w.x(), w.y()), (CellIndex{x, y}));
    }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(map.worldToCell(nan, 1.1).has_value());
  EXPECT_FALSE(map.worldToCell(0.0, std::numeric_limits<double>::infinity()).has_value());
}

TEST(Map2D, BoundsCheckedAccessThrows) {
  Map2D map(smallInfo());
  EXPECT_THROW(map.at(-1, 0), std::out_of_range);
  EXPECT_THROW(map.at(10, 0), std::out_of_range);
  EXPECT_THROW(map.at(0, 8), std::out_of_range);
  EXPECT_THROW(map.set(0, -1, Cell::Free), std::out_of_range);
  EXPECT_EQ(map.get(-1, 3), Cell::Unknown);
  EXPECT_NO_THROW(map.at(9, 7));
}

TEST(Map2D, WritesKeepTreeAndRasterConsistent) {
  Map2D map(smallInfo());
  const auto rev0 = map.revision();
  EXPECT_TRUE(map.set(2, 3, Cell::Occupied));
  EXPECT_TRUE(map.set(4, 4, Cell::Free));
  EXPECT_FALSE(map.set(4, 4, Cell::Free));  // no change
  EXPECT_GT(map.revision(), rev0);
  EXPECT_EQ(classifyNode(map.tree(), map.keyOf(2, 3)), Cell::Occupied);
  EXPECT_EQ(classifyNode(map.tree(), map.keyOf(4, 4)), Cell::Free);
  EXPECT_EQ(classifyNode(map.tree(), map.keyOf(5, 4)), Cell::Unknown);
  EXPECT_TRUE(map.set(2, 3, Cell::Unknown));
  EXPECT_EQ(classifyNode(map.tree(), map.keyOf(2, 3)), Cell::Unknown);
  map.fill(Cell::Free);  // whole map free: the tree prunes, reads must still agree
  EXPECT_TRUE(map.treeAndRasterAgree());
  map.set(0, 0, Cell::Occupied);
  EXPECT_TRUE(map.treeAndRasterAgree());
  EXPECT_EQ(map.count(Cell::Free), 79u);
}

TEST(Map2D, TreeVoxelsSitAtTheCellCentres) {
  // Origin a multiple of the resolution: voxel centres coincide with cell centres.
  Map2D map(GridInfo{4, 4, 0.1, -0.2, 0.3});
  map.set(1, 2, Cell::Occupied);
  const octomap::point3d p = map.tree().keyToCoord(map.keyOf(1, 2));
  const Eigen::Vector2d c = map.cellToWorld(1, 2);
  EXPECT_NEAR(p.x(), c.x(), 1e-6);
  EXPECT_NEAR(p.y(), c.y(), 1e-6);
  EXPECT_NEAR(p.z(), 0.05, 1e-6);  // the z = 0 layer voxel spans [0, res)
}

TEST(Map2D, CopiesAreDeep) {
  Map2D a(smallInfo());
  a.set(1, 1, Cell::Occupied);
  Map2D b = a;
  b.set(1, 1, Cell::Free);
  EXPECT_EQ(a.at(1, 1), Cell::Occupied);
  EXPECT_EQ(classifyNode(a.tree(), a.keyOf(1, 1)), Cell::Occupied);
  EXPECT_EQ(classifyNode(b.tree(), b.keyOf(1, 1)), Cell::Free);
}

TEST(Map2D, CopiesShareTheTreeUntilOneOfThemChanges) {
  Map2D a(smallInfo());
  a.set(1, 1, Cell::Occupied);
  const octomap::OcTree& ta = a.tree();  // synced
  Map2D b = a;
  EXPECT_EQ(&b.tree(), &ta);  // nothing changed: one tree
  a.set(2, 2, Cell::Free);    // the original changes after the copy
  b.set(1, 1, Cell::Unknown);
  EXPECT_NE(&a.tree(), &b.tree());
  EXPECT_EQ(classifyNode(a.tree(), a.keyOf(1, 1)), Cell::Occupied);
  EXPECT_EQ(classifyNode(a.tree(), a.keyOf(2, 2)), Cell::Free);
  EXPECT_EQ(classifyNode(b.tree(), b.keyOf(1, 1)), Cell::Unknown);
  EXPECT_EQ(classifyNode(b.tree(), b.keyOf(2, 2)), Cell::Unknown);
  EXPECT_TRUE(a.treeAndRasterAgree());
  EXPECT_TRUE(b.treeAndRasterAgree());
}

TEST(Map2D, TreeFollowsManyWritesAndAssign) {
  const GridInfo info{40, 30, 0.05, -1.0, 0.5};
  Map2D m(info, Cell::Free);  // a non-unknown fill is built into the tree on first read
  EXPECT_EQ(classifyNode(m.tree(), m.keyOf(39, 29)), Cell::Free);
  std::vector<std::int8_t> grid(40 * 30, -1);
  for (int i = 0; i < 40 * 30; i += 3) grid[static_cast<std::size_t>(i)] = 100;
  m.assign(grid);  // more changes than the queue keeps: a rebuild
  EXPECT_TRUE(m.treeAndRasterAgree());
  for (int x = 0; x < 40; ++x) m.set(x, 7, Cell::Free);  // a few: replayed from the queue
  const Map2D copy = m;
  EXPECT_TRUE(m.treeAndRasterAgree());
  EXPECT_TRUE(copy.treeAndRasterAgree());
  EXPECT_EQ(classifyNode(copy.tree(), copy.keyOf(5, 7)), Cell::Free);
  EXPECT_EQ(classifyNode(copy.tree(), copy.keyOf(0, 0)), Cell::Occupied);
}

TEST(Map2D, TileStampsTellWhichTilesChangedSinceACopy) {
  const GridInfo info{150, 70, 0.05, 0., 0.};  // 3 x 2 tiles of 64 cells, the last ones clipped
  Map2D a(info);
  ASSERT_EQ(a.tilesX(), 3);
  ASSERT_EQ(a.tilesY(), 2);
  EXPECT_NE(Map2D(info).tileStamps()[0], a.tileStamps()[0]);  // two fresh maps never match
  const Map2D seen = a;                                       // what a reader kept
  EXPECT_EQ(seen.tileStamps(), a.tileStamps());
  a.set(130, 65, Cell::Occupied);  // tile (2, 1)
  a.set(130, 65, Cell::Occupied);  // no change, no stamp
  std::vector<std::int8_t> grid(a.raster());
  grid[5 * 150 + 10] = 0;  // tile (0, 0), through assign
  a.assign(grid);
  std::vector<int> changed;
  for (std::size_t t = 0; t < a.tileStamps().size(); ++t)
    if (a.tileStamps()[t] != seen.tileStamps()[t]) changed.push_back(static_cast<int>(t));
  EXPECT_EQ(changed, (std::vector<int>{0, 5}));
  Map2D b = seen;  // a second copy that writes the same cell: its stamp is its own
  b.set(130, 65, Cell::Occupied);
  EXPECT_NE(b.tileStamps()[5], a.tileStamps()[5]);
  EXPECT_EQ(b.tileStamps()[0], seen.tileStamps()[0]);
  a.fill(Cell::Free);
  for (std::size_t t = 0; t < a.tileStamps().size(); ++t)
    EXPECT_NE(a.tileStamps()[t], seen.tileStamps()[t]);
}

TEST(Map2D, BadGeometryIsRefusedWithTheFieldName) {
  auto message = [](const GridInfo& info) {
    try {
      Map2D m(info);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({4, 4, 0.0, 0, 0}).find("resolution"), std::string::npos);
  EXPECT_NE(message({4, 4, -0.1, 0, 0}).find("resolution"), std::string::npos);
  EXPECT_NE(message({4, 4, std::nan(""), 0, 0}).find("resolution"), std::string::npos);
  EXPECT_NE(message({-1, 4, 0.1, 0, 0}).find("width"), std::string::npos);
  EXPECT_NE(message({40000, 4, 0.1, 0, 0}).find("width"), std::string::npos);
  EXPECT_NE(message({4, 4, 0.1, std::nan(""), 0}).find("origin"), std::string::npos);
  EXPECT_NE(message({4, 4, 0.05, 1e6, 0}).find("origin"), std::string::npos);
}

TEST(Map2D, EmptyMapAnswersOutOfBounds) {
  Map2D map;
  EXPECT_TRUE(map.empty());
  EXPECT_FALSE(map.worldToCell(0, 0).has_value());
  EXPECT_THROW(map.at(0, 0), std::out_of_range);
}

}  // namespace
}  // namespace tmrrt::map2d
