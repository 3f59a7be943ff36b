#include "tmrrt/map2d/map_io.h"

#include <gtest/gtest.h>

namespace tmrrt::map2d {
namespace {

TEST(MapIo, LoadsTheBundledWillowMap) {
  const Map2D map = loadMap(std::string(TMRRT_SOURCE_DIR) + "/maps/willow-full.yaml");
  EXPECT_EQ(map.width(), 540);
  EXPECT_EQ(map.height(), 587);
  EXPECT_DOUBLE_EQ(map.resolution(), 0.1);
  EXPECT_GT(map.count(Cell::Free), 10000u);
  EXPECT_GT(map.count(Cell::Occupied), 1000u);
  EXPECT_GT(map.count(Cell::Unknown), 10000u);
  EXPECT_TRUE(map.treeAndRasterAgree());
}

}  // namespace
}  // namespace tmrrt::map2d
