// Answers of the disc queries of map_queries.cpp remembered from call to call: the pipeline asks
// about the same points (frontier centres, goals, invalid spots) cycle after cycle while most of
// the map stays as it was.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::assigner {

/// \brief Per-thread memo of disc query answers, each kept with the stamps of the map tiles the
/// disc's cells lie in.
///
/// A later query with the same point, radius and kind on a map of the same grid whose stamps of
/// those tiles are equal reads the same cells (equal stamps mean equal cells, map2d::TileStamp;
/// cells outside the map are always unknown), so it has the same answer. Discs over more than
/// kMaxTiles tiles are not remembered.
class DiscMemo {
 public:
  static constexpr int kMaxTiles = 9;  ///< 3 x 3: discs up to 2 tiles across
  /// Entries before the memo starts afresh (about 250 bytes each).
  static constexpr std::size_t kMaxEntries = std::size_t{1} << 15;

  /// The cells [x0, x1] x [y0, y1] (may reach outside the map) that a query reads.
  struct Cells {
    int x0, y0, x1, y1;
  };

  /// The remembered answer of query `kind` at (p, radius), if still valid for `map`.
  std::optional<int> find(const map2d::Map2D& map, const Eigen::Vector2d& p, double radius,
                          int kind, const Cells& cells) const {
    const auto it = entries_.find(Key::of(p, radius, kind));
    if (it == entries_.end()) return std::nullopt;
    const Entry& e = it->second;
    if (!sameGrid(e.info, map.info())) return std::nullopt;
    Stamps now;
    if (!stampsOf(map, cells, now) || now.n != e.stamps.n) return std::nullopt;
    for (int i = 0; i < now.n; ++i)
      if (now.s[static_cast<std::size_t>(i)] != e.stamps.s[static_cast<std::size_t>(i)])
        return std::nullopt;
    return e.answer;
  }

  /// Remember `answer` of query `kind` at (p, radius) on `map`.
  void store(const map2d::Map2D& map, const Eigen::Vector2d& p, double radius, int kind,
             const Cells& cells, int answer) {
    Entry e;
    e.info = map.info();
    if (!stampsOf(map, cells, e.stamps)) return;
    e.answer = answer;
    if (entries_.size() >= kMaxEntries) entries_.clear();
    entries_[Key::of(p, radius, kind)] = e;
  }

 private:
  /// \brief The exact query: the bits of the point and radius, and what is asked.
  struct Key {
    std::uint64_t x, y, r;
    int kind;
    static Key of(const Eigen::Vector2d& p, double radius, int kind) {
      Key k{};
      std::memcpy(&k.x, &p.x(), sizeof(double));
      std::memcpy(&k.y, &p.y(), sizeof(double));
      std::memcpy(&k.r, &radius, sizeof(double));
      k.kind = kind;
      return k;
    }
    bool operator==(const Key& o) const {
      return x == o.x && y == o.y && r == o.r && kind == o.kind;
    }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
      h ^= k.y + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
      h ^= k.r + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
      h ^= static_cast<std::uint64_t>(k.kind) + (h << 6) + (h >> 2);
      return static_cast<std::size_t>(h);
    }
  };
  struct Stamps {
    std::array<map2d::TileStamp, kMaxTiles> s;
    int n{0};
  };
  struct Entry {
    map2d::GridInfo info;
    Stamps stamps;
    int answer{0};
  };

  static bool sameGrid(const map2d::GridInfo& a, const map2d::GridInfo& b) {
    return a.width == b.width && a.height == b.height && a.resolution == b.resolution &&
           a.origin_x == b.origin_x && a.origin_y == b.origin_y;
  }
  /// Stamps of the tiles holding the cells of `c` that lie in the map; false if too many.
  static bool stampsOf(const map2d::Map2D& map, const Cells& c, Stamps& out) {
    out.n = 0;
    const int x0 = std::max(c.x0, 0), x1 = std::min(c.x1, map.width() - 1);
    const int y0 = std::max(c.y0, 0), y1 = std::min(c.y1, map.height() - 1);
    if (x0 > x1 || y0 > y1) return true;  // all outside: always unknown
    const int s = map2d::Map2D::kTileShift;
    const int tx0 = x0 >> s, tx1 = x1 >> s, ty0 = y0 >> s, ty1 = y1 >> s;
    if ((tx1 - tx0 + 1) * (ty1 - ty0 + 1) > kMaxTiles) return false;
    const std::vector<map2d::TileStamp>& stamps = map.tileStamps();
    for (int ty = ty0; ty <= ty1; ++ty)
      for (int tx = tx0; tx <= tx1; ++tx)
        out.s[static_cast<std::size_t>(out.n++)] =
            stamps[static_cast<std::size_t>(ty) * map.tilesX() + tx];
    return true;
  }

  std::unordered_map<Key, Entry, Hash> entries_;
};

}  // namespace tmrrt::assigner
