// The --start option of frontier_demo and ompl_frontier_benchmark: "x,y" [m] -> a map cell.
#pragma once

#include <string>

#include "tmrrt/cli/args.h"
#include "tmrrt/map2d/map2d.h"

namespace tmrrt::ompl_frontier {

/// "x,y" [m] -> the map cell, which must exist. Throws cli::UsageError naming --start.
inline map2d::CellIndex startCell(const map2d::Map2D& map, const std::string& text) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) throw cli::UsageError("--start: '" + text + "' is not x,y [m]");
  const double x = cli::parseReal("--start x", text.substr(0, comma), -1e9, 1e9);
  const double y = cli::parseReal("--start y", text.substr(comma + 1), -1e9, 1e9);
  const auto c = map.worldToCell(x, y);
  if (!c) throw cli::UsageError("--start: " + text + " lies outside the map");
  return *c;
}

}  // namespace tmrrt::ompl_frontier
