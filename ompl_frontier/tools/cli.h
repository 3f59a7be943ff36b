// Small command-line helpers shared by frontier_demo and ompl_frontier_benchmark.
#pragma once

#include <cstdlib>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::ompl_frontier::cli {

/// Parses `--key value` pairs; every key must be in `known`. Throws std::invalid_argument.
inline std::map<std::string, std::string> parse(int argc, char** argv,
                                                const std::map<std::string, bool>& known) {
  std::map<std::string, std::string> out;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (key == "-h" || key == "--help") {
      out["help"] = "1";
      continue;
    }
    if (key.rfind("--", 0) != 0 || known.count(key.substr(2)) == 0)
      throw std::invalid_argument("unknown option '" + key + "'");
    if (i + 1 >= argc) throw std::invalid_argument("option '" + key + "' needs a value");
    out[key.substr(2)] = argv[++i];
  }
  for (const auto& [k, required] : known)
    if (required && out.count(k) == 0 && out.count("help") == 0)
      throw std::invalid_argument("option '--" + k + "' is required");
  return out;
}

inline double number(const std::map<std::string, std::string>& a, const std::string& key,
                     double fallback) {
  auto it = a.find(key);
  if (it == a.end()) return fallback;
  std::size_t used = 0;
  double v = 0.;
  try {
    v = std::stod(it->second, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != it->second.size() || !std::isfinite(v))
    throw std::invalid_argument("option '--" + key + "' must be a number, got '" + it->second +
                                "'");
  return v;
}

inline long integer(const std::map<std::string, std::string>& a, const std::string& key,
                    long fallback, long min_value) {
  const double v = number(a, key, static_cast<double>(fallback));
  if (v != static_cast<double>(static_cast<long>(v)) || v < static_cast<double>(min_value))
    throw std::invalid_argument("option '--" + key +
                                "' must be an integer >= " + std::to_string(min_value));
  return static_cast<long>(v);
}

/// "x,y" [m] -> the map cell, which must exist.
inline map2d::CellIndex cellOf(const map2d::Map2D& map, const std::string& text) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) throw std::invalid_argument("option '--start' must be x,y [m]");
  std::map<std::string, std::string> parts{{"start x", text.substr(0, comma)},
                                           {"start y", text.substr(comma + 1)}};
  const double x = number(parts, "start x", 0.), y = number(parts, "start y", 0.);
  const auto c = map.worldToCell(x, y);
  if (!c) throw std::invalid_argument("option '--start' " + text + " lies outside the map");
  return *c;
}

}  // namespace tmrrt::ompl_frontier::cli
