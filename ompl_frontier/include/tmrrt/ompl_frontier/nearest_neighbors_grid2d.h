// Exact nearest neighbours of points of the plane: the buckets of a uniform grid sized to the
// points' density, under a pyramid of counts that lets a query skip empty space.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/Exception.h>
#include <Eigen/Core>

namespace tmrrt::ompl_frontier {

/// \brief Nearest-neighbour structure for elements with a position in the plane, behind
/// ompl::NearestNeighbors.
///
/// Elements live in the square buckets of a uniform grid over their bounding box (with a margin
/// for growth). The bucket side adapts to the data: the grid is rebuilt with half the side when
/// the non-empty buckets hold more than `maxLoad()` elements on average, and grows its rectangle
/// when an element falls outside it. Above the buckets, levels of counts (each cell 4 x 4 cells of
/// the level below) let a query skip empty space: a query scans the 3 x 3 window of cells around
/// it on level 0, 1, 2, ... until the best distance found is shorter than the distance to the edge
/// of the window, descending only into non-empty cells that can hold something closer. Queries
/// near the data cost a few bucket reads; queries far from it (a sample in unexplored space) cost a
/// few cells per level.
///
/// Exactness: nearest(), nearestK() and nearestR() give exactly what a linear scan with the
/// distance function gives. The distance function (setDistanceFunction()) ranks the candidates;
/// it must be the Euclidean distance between the positions of the position function, since the
/// bounds that prune buckets are Euclidean (with a margin of 1e-9 relative for rounding, so they
/// never prune an element a linear scan would pick). Ties: of elements at the same distance, the
/// one added first wins (the rule of ompl::NearestNeighborsLinear's nearest()); nearestK() and
/// nearestR() report by (distance, order of addition). list() reports in order of addition.
///
/// Costs: add O(1) amortized (rebuilds double the data or the grid), remove O(bucket), nearest
/// O(bucket + levels) for data spread over an area. Not thread-safe for concurrent writes.
template <typename T>
class NearestNeighborsGrid2D : public ompl::NearestNeighbors<T> {
 public:
  /// Position [any unit, the distance function's] of an element.
  using PositionFunction = std::function<Eigen::Vector2d(const T&)>;

  /// Elements below this count share one bucket (a linear scan beats any grid there).
  static constexpr std::size_t kMinGridSize = 16;

  /// `position` must give the same position for an element for as long as it is stored.
  explicit NearestNeighborsGrid2D(PositionFunction position) : position_(std::move(position)) {
    if (!position_) throw std::invalid_argument("NearestNeighborsGrid2D: null position function");
  }

  /// Mean elements per non-empty bucket above which the buckets are split (default 2); > 0.
  void setMaxLoad(double load) {
    if (!(load > 0.) || !std::isfinite(load))
      throw std::invalid_argument("NearestNeighborsGrid2D: max load must be finite and > 0");
    max_load_ = load;
  }
  double maxLoad() const { return max_load_; }
  /// Side of a bucket [position unit] (0 while all elements share one bucket).
  double cellSize() const { return grid_ ? cell_ : 0.; }
  /// Buckets along x and y (1 x 1 while all elements share one bucket).
  std::pair<int, int> gridSize() const { return {width_, height_}; }
  /// Lower-left corner of bucket (0, 0) [position unit] (meaningful while cellSize() > 0).
  Eigen::Vector2d gridOrigin() const { return {ox_, oy_}; }
  /// Buckets holding at least one element.
  std::size_t occupiedBuckets() const { return nonempty_; }
  /// Levels of counts above the buckets.
  std::size_t levelCount() const { return levels_.empty() ? 0 : levels_.size() - 1; }

  bool reportsSortedResults() const override { return true; }

  void clear() override {
    buckets_.assign(1, {});
    levels_.clear();
    occupied_.clear();
    grid_ = false;
    width_ = height_ = 1;
    size_ = 0;
    nonempty_ = 0;
    next_seq_ = 0;
    next_split_ = kMinGridSize;
  }

  void add(const T& data) override {
    const Eigen::Vector2d p = position_(data);
    if (!p.allFinite()) throw ompl::Exception("NearestNeighborsGrid2D: position is not finite");
    insert(Entry{p.x(), p.y(), next_seq_++, data});
    ++size_;
    if (!grid_) {
      if (size_ >= kMinGridSize) build(initialCellSize());
      return;
    }
    if (size_ >= next_split_) maybeSplit();
  }

  bool remove(const T& data) override {
    if (size_ == 0) return false;
    const Eigen::Vector2d p = position_(data);
    const int bx = grid_ ? bucketX(p.x()) : 0, by = grid_ ? bucketY(p.y()) : 0;
    if (bx < 0 || by < 0 || bx >= width_ || by >= height_) return false;
    std::vector<Entry>& b = buckets_[index(bx, by)];
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (!(b[i].value == data)) continue;
      b[i] = b.back();
      b.pop_back();
      if (b.empty()) {
        --nonempty_;
        if (grid_) setOccupied(bx, by, false);
      }
      for (std::size_t k = 1; k < levels_.size(); ++k) --levels_[k].count[levels_[k].index(bx, by)];
      --size_;
      return true;
    }
    return false;
  }

  T nearest(const T& data) const override {
    const Eigen::Vector2d q = position_(data);
    Best best(data, this->distFun_, pad_);
    search(q, best);
    const Entry* e = best.result();
    if (e == nullptr)
      throw ompl::Exception("No elements found in nearest neighbors data structure");
    return e->value;
  }

  void nearestK(const T& data, std::size_t k, std::vector<T>& nbh) const override {
    nbh.clear();
    if (k == 0 || size_ == 0) return;
    const Eigen::Vector2d q = position_(data);
    KBest best(data, this->distFun_, std::min(k, size_), pad_);
    search(q, best);
    nbh.reserve(best.items.size());
    for (const Candidate& c : best.items) nbh.push_back(c.value);
  }

  void nearestR(const T& data, double radius, std::vector<T>& nbh) const override {
    nbh.clear();
    if (size_ == 0 || !(radius >= 0.)) return;
    const Eigen::Vector2d q = position_(data);
    std::vector<Candidate> found;
    const double bound = radius + slack(radius);
    auto offer = [&](const Entry& e) {
      const double dx = e.x - q.x(), dy = e.y - q.y();
      if (dx * dx + dy * dy > bound * bound) return;
      const double d = this->distFun_(e.value, data);
      if (d <= radius) found.push_back(Candidate{d, e.seq, e.value});
    };
    if (!grid_) {
      for (const Entry& e : buckets_[0]) offer(e);
    } else {
      const int top = static_cast<int>(levels_.size()) - 1;
      for (int cy = 0; cy < levels_.back().height; ++cy)
        for (int cx = 0; cx < levels_.back().width; ++cx)
          collectWithin(top, cx, cy, q, bound, offer);
    }
    std::sort(found.begin(), found.end());
    nbh.reserve(found.size());
    for (const Candidate& c : found) nbh.push_back(c.value);
  }

  std::size_t size() const override { return size_; }

  void list(std::vector<T>& data) const override {
    std::vector<const Entry*> all;
    all.reserve(size_);
    for (const std::vector<Entry>& b : buckets_)
      for (const Entry& e : b) all.push_back(&e);
    std::sort(all.begin(), all.end(),
              [](const Entry* a, const Entry* b) { return a->seq < b->seq; });
    data.clear();
    data.reserve(all.size());
    for (const Entry* e : all) data.push_back(e->value);
  }

 private:
  /// \brief A stored element with its position and order of addition.
  struct Entry {
    double x{0.}, y{0.};
    std::uint64_t seq{0};
    T value{};
  };
  /// \brief A ranked answer: distance, then order of addition.
  struct Candidate {
    double distance{0.};
    std::uint64_t seq{0};
    T value{};
    bool operator<(const Candidate& o) const {
      return distance < o.distance || (distance == o.distance && seq < o.seq);
    }
  };
  /// \brief One level of the pyramid: cell (x, y) of level k holds the buckets
  /// [4^k x, 4^k (x + 1)) x [4^k y, 4^k (y + 1)); counts of elements from level 1 on (level 0, the
  /// buckets, has the bitmap occupied_ instead: one bit per bucket stays in cache).
  struct Level {
    int shift{0};  ///< log2 of the buckets per cell side
    int width{0}, height{0};
    std::vector<std::uint32_t> count;
    std::size_t index(int bx, int by) const {
      return static_cast<std::size_t>(by >> shift) * width + (bx >> shift);
    }
  };
  /// \brief Bucket index rectangle [x0, x1] x [y0, y1] (empty when x0 > x1).
  struct Window {
    int x0{1}, x1{0}, y0{1}, y1{0};
    bool contains(int bx0, int bx1, int by0, int by1) const {
      return bx0 >= x0 && bx1 <= x1 && by0 >= y0 && by1 <= y1;
    }
  };
  using DistanceFunction = typename ompl::NearestNeighbors<T>::DistanceFunction;
  /// Relative margin on Euclidean distances for rounding: candidates within it of the best are
  /// ranked by the distance function.
  static constexpr double kTolerance = 1e-9;

  /// \brief The single nearest element (ties: first added).
  ///
  /// Ranks by the Euclidean distance of the stored positions and calls the distance function only
  /// to decide between candidates within kTolerance of each other (so a query rarely touches the
  /// elements themselves).
  struct Best {
    Best(const T& q, const DistanceFunction& f, double pad) : query(q), dist(f), pad(pad) {}
    const T& query;
    const DistanceFunction& dist;
    double pad;                  ///< absolute rounding margin
    const Entry* best{nullptr};  ///< nearest by Euclidean distance so far
    double best2{std::numeric_limits<double>::infinity()};   ///< its squared distance
    double limit2{std::numeric_limits<double>::infinity()};  ///< squared reach of candidates
    std::vector<std::pair<double, const Entry*>> ties;       ///< others within the margin
    /// Squared Euclidean distance beyond which nothing can be the answer.
    double reach2() const { return limit2; }
    void offer(const Entry& e, double d2) {
      if (d2 > limit2) return;
      if (d2 >= best2) {
        ties.emplace_back(d2, &e);
        return;
      }
      const double reach = std::sqrt(d2) * (1. + kTolerance) + pad;
      limit2 = reach * reach;
      if (best != nullptr && best2 <= limit2) ties.emplace_back(best2, best);
      if (!ties.empty())
        ties.erase(std::remove_if(
                       ties.begin(), ties.end(),
                       [&](const std::pair<double, const Entry*>& t) { return t.first > limit2; }),
                   ties.end());
      best = &e;
      best2 = d2;
    }
    /// The answer: the only candidate, or the one the distance function ranks first.
    const Entry* result() const {
      if (ties.empty()) return best;
      const Entry* win = best;
      double wd = dist(best->value, query);
      for (const auto& t : ties) {
        const double d = dist(t.second->value, query);
        if (d < wd || (d == wd && t.second->seq < win->seq)) {
          win = t.second;
          wd = d;
        }
      }
      return win;
    }
  };
  /// \brief The k nearest elements, sorted by (distance function, order of addition).
  struct KBest {
    KBest(const T& q, const DistanceFunction& f, std::size_t n, double pad)
        : query(q), dist(f), k(n), pad(pad) {
      items.reserve(k + 1);
    }
    const T& query;
    const DistanceFunction& dist;
    std::size_t k;
    double pad;
    std::vector<Candidate> items;
    double reach2() const {
      if (items.size() < k) return std::numeric_limits<double>::infinity();
      const double reach = items.back().distance * (1. + kTolerance) + pad;
      return reach * reach;
    }
    void offer(const Entry& e, double d2) {
      const bool full = items.size() >= k;
      if (full && d2 > reach2()) return;
      const Candidate c{dist(e.value, query), e.seq, e.value};
      if (full && !(c < items.back())) return;
      items.insert(std::upper_bound(items.begin(), items.end(), c), c);
      if (items.size() > k) items.pop_back();
    }
  };

  // --- geometry --------------------------------------------------------------------------------
  std::size_t index(int bx, int by) const { return static_cast<std::size_t>(by) * width_ + bx; }
  int bucketX(double x) const { return static_cast<int>(std::floor((x - ox_) / cell_)); }
  int bucketY(double y) const { return static_cast<int>(std::floor((y - oy_) / cell_)); }
  /// Margin added to a Euclidean bound so that rounding never prunes a candidate.
  double slack(double bound) const { return kTolerance * bound + pad_; }
  /// Squared distance from q to the rectangle of buckets [bx0, bx1] x [by0, by1].
  double rectDistance2(const Eigen::Vector2d& q, int bx0, int bx1, int by0, int by1) const {
    const double lx = ox_ + bx0 * cell_, hx = ox_ + (bx1 + 1) * cell_;
    const double ly = oy_ + by0 * cell_, hy = oy_ + (by1 + 1) * cell_;
    const double dx = std::max({lx - q.x(), 0., q.x() - hx});
    const double dy = std::max({ly - q.y(), 0., q.y() - hy});
    return dx * dx + dy * dy;
  }
  /// Whether cell (cx, cy) of `level` holds an element.
  bool occupied(int level, int cx, int cy) const {
    if (level == 0) {
      const std::size_t i = index(cx, cy);
      return (occupied_[i >> 6] >> (i & 63)) & 1u;
    }
    const Level& l = levels_[static_cast<std::size_t>(level)];
    return l.count[static_cast<std::size_t>(cy) * l.width + cx] != 0;
  }
  void setOccupied(int bx, int by, bool on) {
    const std::size_t i = index(bx, by);
    const std::uint64_t bit = std::uint64_t{1} << (i & 63);
    occupied_[i >> 6] = on ? (occupied_[i >> 6] | bit) : (occupied_[i >> 6] & ~bit);
  }
  int levelWidth(int level) const { return levels_[static_cast<std::size_t>(level)].width; }
  int levelHeight(int level) const { return levels_[static_cast<std::size_t>(level)].height; }

  // --- building --------------------------------------------------------------------------------
  void insert(const Entry& e) {
    if (grid_ && !inside(e.x, e.y)) rebuild(cell_, Eigen::Vector2d(e.x, e.y));
    const int bx = grid_ ? bucketX(e.x) : 0, by = grid_ ? bucketY(e.y) : 0;
    std::vector<Entry>& b = buckets_[index(bx, by)];
    if (b.empty()) {
      ++nonempty_;
      if (grid_) setOccupied(bx, by, true);
    }
    b.push_back(e);
    for (std::size_t k = 1; k < levels_.size(); ++k) ++levels_[k].count[levels_[k].index(bx, by)];
  }
  bool inside(double x, double y) const {
    const int bx = bucketX(x), by = bucketY(y);
    return bx >= 0 && by >= 0 && bx < width_ && by < height_;
  }
  /// Bounding box of the stored elements, and of `extra` when given.
  std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds(const Eigen::Vector2d* extra) const {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (const std::vector<Entry>& b : buckets_)
      for (const Entry& e : b) {
        lo = lo.cwiseMin(Eigen::Vector2d(e.x, e.y));
        hi = hi.cwiseMax(Eigen::Vector2d(e.x, e.y));
      }
    if (extra != nullptr) {
      lo = lo.cwiseMin(*extra);
      hi = hi.cwiseMax(*extra);
    }
    return {lo, hi};
  }
  /// Bucket side that puts about maxLoad() elements in a bucket if they fill their bounding box.
  double initialCellSize() const {
    const auto [lo, hi] = bounds(nullptr);
    const Eigen::Vector2d ext = hi - lo;
    const double n = static_cast<double>(size_);
    if (ext.x() > 0. && ext.y() > 0.) return std::sqrt(ext.x() * ext.y() * max_load_ / n);
    if (ext.maxCoeff() > 0.) return ext.maxCoeff() * max_load_ / n;
    return 1.;  // every element at one point: any side works
  }
  void build(double cell) { rebuild(cell, nullptr); }
  void rebuild(double cell, const Eigen::Vector2d& extra) { rebuild(cell, &extra); }
  /// Lay the grid over the elements (and `extra`) with buckets of side `cell` (doubled until the
  /// buckets are at most 8 per element), a quarter of the extent spare on each side.
  void rebuild(double cell, const Eigen::Vector2d* extra) {
    auto [lo, hi] = bounds(extra);
    const Eigen::Vector2d ext = hi - lo;
    const double cap = 16. * static_cast<double>(size_ + 1) + 4096.;
    double margin_x = 0., margin_y = 0.;
    double w = 0., h = 0.;
    for (;;) {
      margin_x = 0.125 * ext.x() + cell;
      margin_y = 0.125 * ext.y() + cell;
      w = std::floor((ext.x() + 2. * margin_x) / cell) + 1.;
      h = std::floor((ext.y() + 2. * margin_y) / cell) + 1.;
      if (w * h <= cap) break;
      cell *= 2.;
    }
    std::vector<std::vector<Entry>> old;
    old.swap(buckets_);
    cell_ = cell;
    ox_ = lo.x() - margin_x;
    oy_ = lo.y() - margin_y;
    width_ = static_cast<int>(w);
    height_ = static_cast<int>(h);
    pad_ = 1e-9 * cell_ + 1e-15 * (std::abs(ox_) + std::abs(oy_) + (w + h) * cell_);
    grid_ = true;
    buckets_.assign(static_cast<std::size_t>(width_) * height_, {});
    levels_.clear();
    for (int shift = 0; levels_.empty() || levels_.back().width > 1 || levels_.back().height > 1;
         shift += 2) {
      Level l;
      l.shift = shift;
      l.width = ((width_ - 1) >> shift) + 1;
      l.height = ((height_ - 1) >> shift) + 1;
      if (shift > 0) l.count.assign(static_cast<std::size_t>(l.width) * l.height, 0u);
      levels_.push_back(std::move(l));
    }
    occupied_.assign((buckets_.size() + 63) / 64, 0u);
    nonempty_ = 0;
    for (std::vector<Entry>& b : old)
      for (const Entry& e : b) insert(e);
  }
  /// Halve the buckets while they are too full and halving spreads the elements; when it does
  /// not (clustered data), try again once the elements have grown by a quarter.
  void maybeSplit() {
    while (static_cast<double>(size_) > max_load_ * static_cast<double>(nonempty_)) {
      const std::size_t before = nonempty_;
      const double cell = cell_;
      build(0.5 * cell_);
      if (cell_ >= cell || static_cast<double>(nonempty_) < 1.3 * static_cast<double>(before)) {
        next_split_ = size_ + size_ / 4 + 1;
        return;
      }
    }
    next_split_ = size_ + 1;
  }

  // --- searching -------------------------------------------------------------------------------
  /// Offer every element of bucket (bx, by) to `best`.
  template <class Acc>
  void scanBucket(int bx, int by, const Eigen::Vector2d& q, Acc& best) const {
    for (const Entry& e : buckets_[index(bx, by)]) {
      const double dx = e.x - q.x(), dy = e.y - q.y();
      best.offer(e, dx * dx + dy * dy);
    }
  }
  /// Buckets covered by cell (cx, cy) of `level`, clipped to the grid.
  void cellBuckets(int level, int cx, int cy, int& bx0, int& bx1, int& by0, int& by1) const {
    const int s = 2 * level;
    bx0 = cx << s;
    by0 = cy << s;
    bx1 = std::min(((cx + 1) << s) - 1, width_ - 1);
    by1 = std::min(((cy + 1) << s) - 1, height_ - 1);
  }
  /// \brief A cell to visit, nearest first.
  struct Pending {
    double d2;  // left uninitialized: arrays of them live on the stack of every query
    int x, y;
    bool operator<(const Pending& o) const { return d2 < o.d2; }
  };
  /// Visit the cells [x0, x1] x [y0, y1] of `level` that are non-empty, not inside `done` and
  /// possibly closer than the bound, nearest first.
  template <class Acc>
  void visitCells(int level, int x0, int x1, int y0, int y1, const Window& done,
                  const Eigen::Vector2d& q, Acc& best) const {
    Pending pending[16];  // NOLINT: filled before use
    int n = 0;
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) {
        if (!occupied(level, cx, cy)) continue;
        int bx0, bx1, by0, by1;
        cellBuckets(level, cx, cy, bx0, bx1, by0, by1);
        if (done.contains(bx0, bx1, by0, by1)) continue;
        const double d2 = rectDistance2(q, bx0, bx1, by0, by1);
        if (d2 > best.reach2()) continue;
        Pending p{d2, cx, cy};
        int i = n++;
        for (; i > 0 && p < pending[i - 1]; --i) pending[i] = pending[i - 1];
        pending[i] = p;
      }
    for (int i = 0; i < n; ++i) {
      if (pending[i].d2 > best.reach2()) break;
      if (level == 0) {
        scanBucket(pending[i].x, pending[i].y, q, best);
      } else {
        const int x = pending[i].x << 2, y = pending[i].y << 2;
        visitCells(level - 1, x, std::min(x + 3, levelWidth(level - 1) - 1), y,
                   std::min(y + 3, levelHeight(level - 1) - 1), done, q, best);
      }
    }
  }
  /// The exact search: 3 x 3 windows of cells around q, level after level, until the bound is
  /// shorter than the distance from q to the edge of the window.
  template <class Acc>
  void search(const Eigen::Vector2d& q, Acc& best) const {
    if (size_ == 0) return;
    if (!grid_) {
      scanBucket(0, 0, q, best);
      return;
    }
    Window done;
    const int top = static_cast<int>(levels_.size()) - 1;
    for (int level = 0; level <= top; ++level) {
      const int s = 2 * level;
      const int lw = levelWidth(level), lh = levelHeight(level);
      const double side = cell_ * static_cast<double>(1 << s);
      const int cx = clampCell((q.x() - ox_) / side, lw), cy = clampCell((q.y() - oy_) / side, lh);
      const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, lw - 1);
      const int y0 = std::max(cy - 1, 0), y1 = std::min(cy + 1, lh - 1);
      visitCells(level, x0, x1, y0, y1, done, q, best);
      Window w;
      cellBuckets(level, x0, y0, w.x0, w.x1, w.y0, w.y1);
      int unused0, unused1;
      cellBuckets(level, x1, y1, unused0, w.x1, unused1, w.y1);
      const double c = coverage(q, w);
      if (c > 0. && best.reach2() < c * c) return;
      done = w;
    }
  }
  static int clampCell(double v, int size) {
    if (!(v >= 0.)) return 0;
    if (v >= static_cast<double>(size)) return size - 1;
    return static_cast<int>(v);
  }
  /// Distance from q to the nearest edge of window `w` that is not an edge of the grid (infinite
  /// when `w` covers the grid): every element outside `w` lies at least that far from q.
  double coverage(const Eigen::Vector2d& q, const Window& w) const {
    double c = std::numeric_limits<double>::infinity();
    if (w.x0 > 0) c = std::min(c, q.x() - (ox_ + w.x0 * cell_));
    if (w.x1 < width_ - 1) c = std::min(c, ox_ + (w.x1 + 1) * cell_ - q.x());
    if (w.y0 > 0) c = std::min(c, q.y() - (oy_ + w.y0 * cell_));
    if (w.y1 < height_ - 1) c = std::min(c, oy_ + (w.y1 + 1) * cell_ - q.y());
    return c - pad_;
  }
  /// Offer every element within `bound` of q under cell (cx, cy) of `level`.
  template <class Offer>
  void collectWithin(int level, int cx, int cy, const Eigen::Vector2d& q, double bound,
                     Offer& offer) const {
    if (!occupied(level, cx, cy)) return;
    int bx0, bx1, by0, by1;
    cellBuckets(level, cx, cy, bx0, bx1, by0, by1);
    if (rectDistance2(q, bx0, bx1, by0, by1) > bound * bound) return;
    if (level == 0) {
      for (const Entry& e : buckets_[index(cx, cy)]) offer(e);
      return;
    }
    const int x = cx << 2, y = cy << 2;
    for (int yy = y; yy <= std::min(y + 3, levelHeight(level - 1) - 1); ++yy)
      for (int xx = x; xx <= std::min(x + 3, levelWidth(level - 1) - 1); ++xx)
        collectWithin(level - 1, xx, yy, q, bound, offer);
  }

  PositionFunction position_;
  double max_load_{2.};       ///< \brief mean elements per non-empty bucket before a split
  bool grid_{false};          ///< \brief false: every element in bucket 0 (fewer than kMinGridSize)
  double cell_{1.};           ///< \brief bucket side [position unit]
  double ox_{0.}, oy_{0.};    ///< \brief lower-left corner of bucket (0, 0)
  double pad_{0.};            ///< \brief absolute rounding margin of the bounds
  int width_{1}, height_{1};  ///< \brief buckets along x, y
  std::vector<std::vector<Entry>> buckets_ =
      std::vector<std::vector<Entry>>(1);  ///< \brief row-major
  std::vector<Level> levels_;              ///< \brief levels 0, 1, ... (empty without a grid)
  std::vector<std::uint64_t> occupied_;    ///< \brief bit per bucket: holds an element
  std::size_t size_{0};
  std::size_t nonempty_{0};               ///< \brief buckets holding at least one element
  std::uint64_t next_seq_{0};             ///< \brief order of addition of the next element
  std::size_t next_split_{kMinGridSize};  ///< \brief size at which maybeSplit() runs again
};

}  // namespace tmrrt::ompl_frontier
