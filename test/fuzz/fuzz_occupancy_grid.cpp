// libFuzzer target: OccupancyGrid -> Map2D conversion must answer every input with a map or
// std::invalid_argument naming the field, never a crash or an out-of-bounds access.
//
// Input layout: int32 width, int32 height, double resolution, double origin_x, double origin_y,
// then the int8 cell data (any length: the size check is part of what is fuzzed).
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "tmrrt/map2d/map_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kHeader = 2 * sizeof(std::int32_t) + 3 * sizeof(double);
  if (size < kHeader) return 0;
  std::int32_t width = 0, height = 0;
  double resolution = 0., ox = 0., oy = 0.;
  std::size_t at = 0;
  auto take = [&](void* dst, std::size_t n) {
    std::memcpy(dst, data + at, n);
    at += n;
  };
  take(&width, sizeof width);
  take(&height, sizeof height);
  take(&resolution, sizeof resolution);
  take(&ox, sizeof ox);
  take(&oy, sizeof oy);
  // Keep the fuzzer from spending its time allocating huge valid maps.
  if (static_cast<std::int64_t>(width) * height > (1 << 20)) return 0;
  const std::vector<std::int8_t> cells(reinterpret_cast<const std::int8_t*>(data + at),
                                       reinterpret_cast<const std::int8_t*>(data + size));
  try {
    const tmrrt::map2d::Map2D map =
        tmrrt::map2d::fromOccupancyGrid({width, height, resolution, ox, oy}, cells);
    if (tmrrt::map2d::toOccupancyGrid(map).size() != cells.size()) __builtin_trap();
    if (!map.treeAndRasterAgree()) __builtin_trap();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
