// Small hand-made worlds for the simulator tests.
#pragma once

#include <memory>
#include <string>

#include "tmrrt/map2d/map2d.h"
#include "tmrrt/sim/world.h"

namespace tmrrt::sim::test {

/// Grid of `w` x `h` cells at `res`, all unknown; rooms are carved with room().
struct Builder {
  map2d::Map2D map;
  Builder(int w, int h, double res = 0.05)
      : map(map2d::GridInfo{w, h, res, 0., 0.}, map2d::Cell::Unknown) {}
  /// Free cells [x0, x1) x [y0, y1) with a one-cell occupied wall around them.
  Builder& room(int x0, int y0, int x1, int y1) {
    for (int y = y0 - 1; y <= y1; ++y)
      for (int x = x0 - 1; x <= x1; ++x) {
        if (!map.inBounds(x, y)) continue;
        const bool inside = x >= x0 && x < x1 && y >= y0 && y < y1;
        if (inside)
          map.set(x, y, map2d::Cell::Free);
        else if (map.at(x, y) == map2d::Cell::Unknown)
          map.set(x, y, map2d::Cell::Occupied);
      }
    return *this;
  }
  Builder& fill(int x0, int y0, int x1, int y1, map2d::Cell c) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) map.set(x, y, c);
    return *this;
  }
  std::shared_ptr<const World> world(const std::string& name = "test") const {
    return std::make_shared<const World>(map, name);
  }
};

}  // namespace tmrrt::sim::test
