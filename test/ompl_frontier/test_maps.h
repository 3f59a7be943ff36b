// Small synthetic maps for the ompl_frontier tests.
#pragma once

#include <memory>

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::ompl_frontier::testing {

/// A 40 x 20 room at 0.1 m with walls on the left, top and bottom; columns x >= `unknown_from`
/// unknown (the known frontier is column unknown_from - 1, free with unknown to its right).
inline std::shared_ptr<map2d::Map2D> room(int unknown_from = 30) {
  auto m = std::make_shared<map2d::Map2D>(map2d::GridInfo{40, 20, 0.1, -1.0, 2.0});
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 40; ++x) {
      map2d::Cell c = map2d::Cell::Free;
      if (x >= unknown_from)
        c = map2d::Cell::Unknown;
      else if (x == 0 || y == 0 || y == 19)
        c = map2d::Cell::Occupied;
      m->set(x, y, c);
    }
  return m;
}

}  // namespace tmrrt::ompl_frontier::testing
