#include "tmrrt/map2d/map2d.h"

#include <atomic>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <octomap/OcTree.h>

namespace tmrrt::map2d {
struct EmptyChildrenTag {};
}  // namespace tmrrt::map2d

// octomap 1.9's deleteNode() deletes an inner node whose children array is allocated but empty,
// which trips the `children == NULL` assertion of ~OcTreeDataNode (Debian builds it with
// assertions on). OcTreeDataNode befriends every OcTreeBaseImpl<NODE, I>; this specialisation for
// a private tag type uses that friendship for exactly one thing: freeing such an empty array.
namespace octomap {
template <>
class OcTreeBaseImpl<tmrrt::map2d::EmptyChildrenTag, tmrrt::map2d::EmptyChildrenTag> {
 public:
  static void freeEmptyChildren(OcTreeNode* node) {
    delete[] node->children;
    node->children = nullptr;
  }
};
}  // namespace octomap

namespace tmrrt::map2d {
namespace {

using ChildrenFreer = octomap::OcTreeBaseImpl<EmptyChildrenTag, EmptyChildrenTag>;

/// Remove the voxel at `key` (depth 16) so that it reads as unknown; inner nodes left without
/// children are removed too and the occupancy of the remaining ancestors is updated.
void eraseVoxel(octomap::OcTree& tree, const octomap::OcTreeKey& key) {
  octomap::OcTreeNode* node = tree.getRoot();
  if (node == nullptr) return;
  const unsigned depth_max = tree.getTreeDepth();
  std::vector<std::pair<octomap::OcTreeNode*, unsigned>> path;  // (node, child index taken)
  path.reserve(depth_max);
  for (unsigned depth = 0; depth < depth_max; ++depth) {
    const unsigned pos = octomap::computeChildIdx(key, static_cast<int>(depth_max - 1 - depth));
    if (!tree.nodeChildExists(node, pos)) {
      if (tree.nodeHasChildren(node) || node == tree.getRoot()) return;  // already unknown
      tree.expandNode(node);  // a pruned leaf covers the key: split it first
    }
    path.emplace_back(node, pos);
    node = tree.getNodeChild(node, pos);
  }
  // Delete bottom-up while nodes become empty, then refresh the inner occupancy above.
  bool remove_child = true;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    octomap::OcTreeNode* parent = it->first;
    if (remove_child) {
      octomap::OcTreeNode* child = tree.getNodeChild(parent, it->second);
      if (!tree.nodeHasChildren(child)) ChildrenFreer::freeEmptyChildren(child);
      tree.deleteNodeChild(parent, it->second);
      remove_child = !tree.nodeHasChildren(parent) && parent != tree.getRoot();
    }
    if (!remove_child && tree.nodeHasChildren(parent)) parent->updateOccupancyChildren();
  }
  if (!tree.nodeHasChildren(tree.getRoot())) tree.clear();
}

constexpr int kKeyCentre = 32768;  // octomap's key of the voxel at coordinate 0
constexpr int kKeySpace = 65536;   // 16-bit keys

std::uint64_t newWriterId() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

std::string cellText(int x, int y) {
  std::ostringstream s;
  s << "(" << x << ", " << y << ")";
  return s.str();
}

}  // namespace

void GridInfo::validate(const std::string& what) const {
  auto fail = [&](const std::string& field, const std::string& why) {
    throw std::invalid_argument(what + ": " + field + " " + why);
  };
  if (!std::isfinite(resolution) || resolution <= 0.) fail("resolution", "must be finite and > 0");
  if (width < 0 || height < 0) fail("width/height", "must be >= 0");
  if (width > kMaxGridSide || height > kMaxGridSide)
    fail("width/height", "exceed " + std::to_string(kMaxGridSide) + " cells");
  if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) fail("origin", "must be finite");
  // The OcTree key of every cell must fit into 16 bits.
  const double kx = std::floor(origin_x / resolution + 0.5) + kKeyCentre;
  const double ky = std::floor(origin_y / resolution + 0.5) + kKeyCentre;
  if (kx < 0 || ky < 0 || kx + width > kKeySpace || ky + height > kKeySpace)
    fail("origin", "puts the map outside the OcTree key space (|origin| + size must stay within " +
                       std::to_string(kKeyCentre) + " cells of 0)");
}

Map2D::Map2D() : Map2D(GridInfo{0, 0, 0.05, 0., 0.}) {}

Map2D::Map2D(const GridInfo& info, Cell fill) : info_(info) {
  info_.validate();
  raster_.assign(static_cast<std::size_t>(info_.width) * info_.height,
                 static_cast<std::int8_t>(fill));
  key_offset_x_ =
      static_cast<int>(std::floor(info_.origin_x / info_.resolution + 0.5)) + kKeyCentre;
  key_offset_y_ =
      static_cast<int>(std::floor(info_.origin_y / info_.resolution + 0.5)) + kKeyCentre;
  tree_ = std::make_shared<octomap::OcTree>(info_.resolution);
  tree_rebuild_ = fill != Cell::Unknown;  // an all-unknown map is the empty tree
  writer_ = newWriterId();
  tiles_x_ = (info_.width + kTileSize - 1) >> kTileShift;
  tiles_y_ = (info_.height + kTileSize - 1) >> kTileShift;
  stampAllTiles();
}

void Map2D::stampAllTiles() {
  tiles_.assign(static_cast<std::size_t>(tiles_x_) * tiles_y_, TileStamp{writer_, revision_});
}

Map2D::Map2D(const Map2D& other)
    : info_(other.info_),
      raster_(other.raster_),
      writer_(newWriterId()),
      tiles_x_(other.tiles_x_),
      tiles_y_(other.tiles_y_),
      tiles_(other.tiles_) {
  const std::lock_guard<std::mutex> lock(other.tree_mutex_);
  tree_ = other.tree_;  // shared until one of the two syncs a change
  tree_pending_ = other.tree_pending_;
  tree_rebuild_ = other.tree_rebuild_;
  key_offset_x_ = other.key_offset_x_;
  key_offset_y_ = other.key_offset_y_;
  revision_ = other.revision_;
}

Map2D& Map2D::operator=(const Map2D& other) {
  if (this != &other) {
    Map2D copy(other);
    *this = std::move(copy);
  }
  return *this;
}

Map2D::Map2D(Map2D&& other) noexcept
    : info_(other.info_),
      raster_(std::move(other.raster_)),
      writer_(other.writer_),
      tiles_x_(other.tiles_x_),
      tiles_y_(other.tiles_y_),
      tiles_(std::move(other.tiles_)),
      tree_(std::move(other.tree_)),
      tree_pending_(std::move(other.tree_pending_)),
      tree_rebuild_(other.tree_rebuild_),
      key_offset_x_(other.key_offset_x_),
      key_offset_y_(other.key_offset_y_),
      revision_(other.revision_) {}

Map2D& Map2D::operator=(Map2D&& other) noexcept {
  if (this != &other) {
    info_ = other.info_;
    raster_ = std::move(other.raster_);
    writer_ = other.writer_;
    tiles_x_ = other.tiles_x_;
    tiles_y_ = other.tiles_y_;
    tiles_ = std::move(other.tiles_);
    tree_ = std::move(other.tree_);
    tree_pending_ = std::move(other.tree_pending_);
    tree_rebuild_ = other.tree_rebuild_;
    key_offset_x_ = other.key_offset_x_;
    key_offset_y_ = other.key_offset_y_;
    revision_ = other.revision_;
  }
  return *this;
}

Map2D::~Map2D() = default;

std::size_t Map2D::count(Cell state) const {
  std::size_t n = 0;
  const auto v = static_cast<std::int8_t>(state);
  for (std::int8_t c : raster_) n += (c == v);
  return n;
}

std::optional<CellIndex> Map2D::worldToCell(double wx, double wy) const {
  if (!std::isfinite(wx) || !std::isfinite(wy)) return std::nullopt;
  const double fx = std::floor((wx - info_.origin_x) / info_.resolution);
  const double fy = std::floor((wy - info_.origin_y) / info_.resolution);
  if (fx < 0 || fy < 0 || fx >= info_.width || fy >= info_.height) return std::nullopt;
  return CellIndex{static_cast<int>(fx), static_cast<int>(fy)};
}

Cell Map2D::at(int x, int y) const {
  if (!inBounds(x, y))
    throw std::out_of_range("Map2D::at: cell " + cellText(x, y) + " outside the " +
                            std::to_string(info_.width) + " x " + std::to_string(info_.height) +
                            " map");
  return cellUnchecked(x, y);
}

bool Map2D::set(int x, int y, Cell state) {
  if (!inBounds(x, y))
    throw std::out_of_range("Map2D::set: cell " + cellText(x, y) + " outside the " +
                            std::to_string(info_.width) + " x " + std::to_string(info_.height) +
                            " map");
  auto& v = raster_[static_cast<std::size_t>(y) * info_.width + x];
  if (v == static_cast<std::int8_t>(state)) return false;
  v = static_cast<std::int8_t>(state);
  noteTreeChange(static_cast<std::size_t>(y) * info_.width + x);
  ++revision_;
  stampTile(x, y, revision_);
  return true;
}

std::size_t Map2D::assign(const std::vector<std::int8_t>& grid, int occupied_threshold,
                          int free_threshold) {
  if (grid.size() != raster_.size())
    throw std::invalid_argument("Map2D::assign: data has " + std::to_string(grid.size()) +
                                " values, the map has " + std::to_string(raster_.size()) +
                                " cells");
  std::size_t changed = 0;
  const std::uint64_t revision = revision_ + 1;  // of this write, if it changes anything
  for (int y = 0; y < info_.height; ++y) {
    for (int x = 0; x < info_.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * info_.width + x;
      const int value = grid[i];
      Cell state = Cell::Unknown;
      if (value >= occupied_threshold)
        state = Cell::Occupied;
      else if (value >= 0 && value <= free_threshold)
        state = Cell::Free;
      if (raster_[i] != static_cast<std::int8_t>(state)) {
        raster_[i] = static_cast<std::int8_t>(state);
        noteTreeChange(i);
        stampTile(x, y, revision);
        ++changed;
      }
    }
  }
  if (changed > 0) revision_ = revision;
  return changed;
}

void Map2D::fill(Cell state) {
  raster_.assign(raster_.size(), static_cast<std::int8_t>(state));
  tree_pending_.clear();
  tree_rebuild_ = true;
  ++revision_;
  stampAllTiles();
}

octomap::OcTreeKey Map2D::keyOf(int x, int y) const {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(key_offset_x_ + x),
                            static_cast<octomap::key_type>(key_offset_y_ + y),
                            static_cast<octomap::key_type>(kKeyCentre));
}

void Map2D::noteTreeChange(std::size_t index) {
  if (tree_rebuild_) return;
  // Past a quarter of the cells a rebuild from the raster is cheaper than replaying the queue.
  if (tree_pending_.size() >= raster_.size() / 4 + 64) {
    tree_pending_.clear();
    tree_rebuild_ = true;
    return;
  }
  tree_pending_.push_back(static_cast<std::uint32_t>(index));
}

const octomap::OcTree& Map2D::tree() const {
  const std::lock_guard<std::mutex> lock(tree_mutex_);
  syncTree();
  return *tree_;
}

void Map2D::syncTree() const {
  if (!tree_rebuild_ && tree_pending_.empty()) return;
  if (tree_.use_count() > 1) {
    // A copy shares the tree: leave theirs alone.
    tree_ = tree_rebuild_ ? std::make_shared<octomap::OcTree>(info_.resolution)
                          : std::make_shared<octomap::OcTree>(*tree_);
  }
  if (tree_rebuild_) {
    buildTree(*tree_);
  } else {
    const std::size_t w = static_cast<std::size_t>(info_.width);
    for (std::uint32_t i : tree_pending_) {
      const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
      applyToTree(*tree_, x, y, cellUnchecked(x, y));
    }
  }
  tree_pending_.clear();
  tree_rebuild_ = false;
}

void Map2D::applyToTree(octomap::OcTree& tree, int x, int y, Cell state) const {
  const octomap::OcTreeKey key = keyOf(x, y);
  switch (state) {
    case Cell::Occupied:
      tree.setNodeValue(key, tree.getClampingThresMaxLog());
      break;
    case Cell::Free:
      tree.setNodeValue(key, tree.getClampingThresMinLog());
      break;
    case Cell::Unknown:
      eraseVoxel(tree, key);
      break;
  }
}

void Map2D::buildTree(octomap::OcTree& tree) const {
  tree.clear();
  const float occupied = tree.getClampingThresMaxLog();
  const float free = tree.getClampingThresMinLog();
  for (int y = 0; y < info_.height; ++y) {
    for (int x = 0; x < info_.width; ++x) {
      const Cell c = cellUnchecked(x, y);
      if (c == Cell::Unknown) continue;
      tree.setNodeValue(keyOf(x, y), c == Cell::Occupied ? occupied : free, /*lazy_eval=*/true);
    }
  }
  tree.updateInnerOccupancy();
  tree.prune();
}

void Map2D::writeBinaryTree(const std::string& path) const {
  if (!tree().writeBinaryConst(path))
    throw std::runtime_error("cannot write OcTree file '" + path + "'");
}

Cell classifyNode(const octomap::OcTree& tree, const octomap::OcTreeKey& key) {
  const octomap::OcTreeNode* n = tree.search(key);
  if (n == nullptr) return Cell::Unknown;
  return tree.isNodeOccupied(n) ? Cell::Occupied : Cell::Free;
}

bool Map2D::treeAndRasterAgree() const {
  const octomap::OcTree& t = tree();
  for (int y = 0; y < info_.height; ++y)
    for (int x = 0; x < info_.width; ++x)
      if (classifyNode(t, keyOf(x, y)) != cellUnchecked(x, y)) return false;
  return true;
}

}  // namespace tmrrt::map2d
