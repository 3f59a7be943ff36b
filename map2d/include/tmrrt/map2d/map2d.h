// The 2D map shared by every component: free / occupied / unknown cells on a regular grid.
//
// The map of record is an octomap::OcTree holding one layer of voxels at z = 0 (exportable as
// .bt, viewable in octovis). A dense raster of the same cells serves O(1) reads in hot loops. Every
// write goes through this class: it updates the raster at once and queues the cell for the tree,
// which is brought up to date whenever it is read (tree(), writeBinaryTree(),
// treeAndRasterAgree()), so a reader never sees the two disagree. Copies share the tree until one
// of them has to change it, so copying a map (a published snapshot) costs a raster copy, and maps
// whose tree nobody reads (the simulator's robot maps, the pipeline's merged map) never pay for
// OcTree updates. Thread safety: const calls (tree() included) may run concurrently.
//
// Frames and units: the map frame is the world frame of whoever owns the map. Cell (0, 0) is the
// cell whose lower-left corner is at `origin()` [m]; x grows with the column index, y with the row
// index (the nav_msgs/OccupancyGrid layout, row-major, row 0 at the bottom). Yaw of the origin is
// always 0. The OcTree's voxel grid is aligned to multiples of the resolution, so its voxels are
// offset from the map's cells by less than half a cell when the origin is not such a multiple;
// cell <-> key translation is exact integer arithmetic (`keyOf`).
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <octomap/OcTreeKey.h>
#include <Eigen/Core>

namespace octomap {
class OcTree;
}

namespace tmrrt::map2d {

/// Cell states, with the values of nav_msgs/OccupancyGrid.
enum class Cell : std::int8_t { Unknown = -1, Free = 0, Occupied = 100 };

/// Integer cell coordinates (column x, row y).
struct CellIndex {
  int x{0};
  int y{0};
  bool operator==(const CellIndex& o) const { return x == o.x && y == o.y; }
  bool operator!=(const CellIndex& o) const { return !(*this == o); }
};

/// Geometry of a grid: size in cells, resolution [m/cell] and origin [m] (lower-left corner).
struct GridInfo {
  int width{0};           ///< cells along x
  int height{0};          ///< cells along y
  double resolution{0.};  ///< [m/cell]
  double origin_x{0.};    ///< [m] world x of the lower-left corner of cell (0, 0)
  double origin_y{0.};    ///< [m] world y of the lower-left corner of cell (0, 0)

  /// Throws std::invalid_argument naming the bad field (`what` prefixes the message).
  void validate(const std::string& what = "map") const;
};

/// The largest grid side accepted [cells]: the OcTree key space is 2^16 voxels per axis.
constexpr int kMaxGridSide = 32768;

/// \brief Which write last changed a tile (a block of Map2D::kTileSize x kTileSize cells): the
/// writing map's identity and its revision at that write. Two maps that are copies of one another
/// (or the same map at two times) hold equal stamps for a tile only if neither wrote to it since
/// they parted, so equal stamps mean equal cells - what incremental readers (the map merger) use
/// to find what changed without comparing cells. Unequal stamps may still hold equal cells.
struct TileStamp {
  std::uint64_t writer{0};    ///< identity of the map that wrote (unique per map object)
  std::uint64_t revision{0};  ///< that map's revision() after the write
  bool operator==(const TileStamp& o) const { return writer == o.writer && revision == o.revision; }
  bool operator!=(const TileStamp& o) const { return !(*this == o); }
};

class Map2D {
 public:
  /// An empty 0 x 0 map (resolution 0.05 m). Every query on it reports "out of bounds".
  Map2D();
  /// A map of the given geometry with every cell set to `fill`. Throws std::invalid_argument on a
  /// bad geometry (non-positive or non-finite resolution, negative or too large size, NaN origin).
  explicit Map2D(const GridInfo& info, Cell fill = Cell::Unknown);
  Map2D(const Map2D& other);
  Map2D& operator=(const Map2D& other);
  Map2D(Map2D&& other) noexcept;
  Map2D& operator=(Map2D&& other) noexcept;
  ~Map2D();

  const GridInfo& info() const { return info_; }
  int width() const { return info_.width; }
  int height() const { return info_.height; }
  double resolution() const { return info_.resolution; }
  Eigen::Vector2d origin() const { return {info_.origin_x, info_.origin_y}; }
  bool empty() const { return info_.width == 0 || info_.height == 0; }
  /// Number of cells in the given state.
  std::size_t count(Cell state) const;

  // --- transforms -----------------------------------------------------------------------------
  bool inBounds(int x, int y) const {
    return x >= 0 && y >= 0 && x < info_.width && y < info_.height;
  }
  bool inBounds(const CellIndex& c) const { return inBounds(c.x, c.y); }
  /// Cell containing the world point [m]; nullopt outside the map or for non-finite input.
  std::optional<CellIndex> worldToCell(double wx, double wy) const;
  /// Cell containing the point without bounds check (may be outside; floor semantics).
  CellIndex worldToCellUnchecked(double wx, double wy) const {
    return {static_cast<int>(std::floor((wx - info_.origin_x) / info_.resolution)),
            static_cast<int>(std::floor((wy - info_.origin_y) / info_.resolution))};
  }
  /// World coordinates [m] of the centre of a cell (valid for any index, in bounds or not).
  Eigen::Vector2d cellToWorld(int x, int y) const {
    return {info_.origin_x + (x + 0.5) * info_.resolution,
            info_.origin_y + (y + 0.5) * info_.resolution};
  }
  Eigen::Vector2d cellToWorld(const CellIndex& c) const { return cellToWorld(c.x, c.y); }
  /// Is the world point inside the map rectangle?
  bool containsWorld(double wx, double wy) const { return worldToCell(wx, wy).has_value(); }

  // --- reads ----------------------------------------------------------------------------------
  /// Bounds-checked read; throws std::out_of_range naming the cell and the map size.
  Cell at(int x, int y) const;
  /// Read that answers Unknown outside the map (what detectors and ray casters want).
  Cell get(int x, int y) const { return inBounds(x, y) ? cellUnchecked(x, y) : Cell::Unknown; }
  Cell get(const CellIndex& c) const { return get(c.x, c.y); }
  /// O(1) raster read; the caller guarantees inBounds(x, y).
  Cell cellUnchecked(int x, int y) const {
    return static_cast<Cell>(raster_[static_cast<std::size_t>(y) * info_.width + x]);
  }
  /// The dense raster, row-major, nav_msgs/OccupancyGrid values (-1 / 0 / 100).
  const std::vector<std::int8_t>& raster() const { return raster_; }
  /// Incremented on every write that changed at least one cell; lets readers detect updates.
  std::uint64_t revision() const { return revision_; }
  /// Unique identity of this map object (a copy gets its own; never reused in the process), so
  /// (identity(), revision()) names the map's contents for caches.
  std::uint64_t identity() const { return writer_; }

  // --- change tracking per tile -----------------------------------------------------------------
  static constexpr int kTileShift = 6;
  static constexpr int kTileSize = 1 << kTileShift;  ///< [cells] side of a tile
  int tilesX() const { return tiles_x_; }
  int tilesY() const { return tiles_y_; }
  /// Stamp of every tile, row-major (tile (tx, ty) covers cells [tx, tx + 1) * kTileSize by
  /// [ty, ty + 1) * kTileSize, clipped to the map).
  const std::vector<TileStamp>& tileStamps() const { return tiles_; }

  // --- writes (update raster and tree together) -------------------------------------------------
  /// Bounds-checked write; throws std::out_of_range. Returns true if the cell changed.
  bool set(int x, int y, Cell state);
  bool set(const CellIndex& c, Cell state) { return set(c.x, c.y, state); }
  /// Replace every cell from an OccupancyGrid-layout array (width*height values; any value > 0 is
  /// occupied if >= occupied_threshold, free if 0..free_threshold, unknown if < 0 or between).
  /// Only changed cells touch the tree. Returns the number of changed cells. Throws
  /// std::invalid_argument if the size does not match.
  std::size_t assign(const std::vector<std::int8_t>& grid, int occupied_threshold = 65,
                     int free_threshold = 19);
  /// Fill every cell with one state.
  void fill(Cell state);

  // --- the OcTree of record ---------------------------------------------------------------------
  /// The OcTree, brought up to date with every write so far. The reference stays valid until the
  /// next write to this map is followed by another tree() call (or the map is destroyed).
  const octomap::OcTree& tree() const;
  /// The OcTree key of a cell's voxel at z = 0 (exact integer mapping).
  octomap::OcTreeKey keyOf(int x, int y) const;
  /// Write the OcTree as a .bt file (octovis). Throws std::runtime_error naming the file.
  void writeBinaryTree(const std::string& path) const;
  /// Rebuild the raster from the tree and compare: true when they agree on every cell.
  bool treeAndRasterAgree() const;

 private:
  /// Queue raster cell `index` for the tree (the cell's state is read from the raster at sync).
  void noteTreeChange(std::size_t index);
  /// Apply the queued cells to the tree (unsharing it first if a copy shares it). Caller holds
  /// tree_mutex_.
  void syncTree() const;
  void buildTree(octomap::OcTree& tree) const;
  void applyToTree(octomap::OcTree& tree, int x, int y, Cell state) const;

  void stampTile(int x, int y, std::uint64_t revision) {
    tiles_[static_cast<std::size_t>(y >> kTileShift) * tiles_x_ + (x >> kTileShift)] = {writer_,
                                                                                        revision};
  }
  void stampAllTiles();

  GridInfo info_;
  std::vector<std::int8_t> raster_;
  std::uint64_t writer_{0};  ///< unique identity of this object (copies get their own)
  int tiles_x_{0}, tiles_y_{0};
  std::vector<TileStamp> tiles_;
  // The tree and the cells it lags behind; mutable: tree() syncs lazily (under tree_mutex_).
  mutable std::shared_ptr<octomap::OcTree> tree_;
  mutable std::vector<std::uint32_t> tree_pending_;  ///< raster indices (duplicates allowed)
  mutable bool tree_rebuild_{true};                  ///< too many pending: rebuild from raster
  mutable std::mutex tree_mutex_;                    ///< not copied or moved: each map has its own
  int key_offset_x_{0};                              ///< OcTree key of column 0
  int key_offset_y_{0};                              ///< OcTree key of row 0
  std::uint64_t revision_{0};
};

/// Read the cell state of a tree voxel: occupied = node && isNodeOccupied, unknown = no node.
Cell classifyNode(const octomap::OcTree& tree, const octomap::OcTreeKey& key);

}  // namespace tmrrt::map2d
