// Branch-and-bound correlative matcher (Olson, "Real-time correlative scan matching", ICRA 2009;
// the multi-resolution search of Cartographer's FastCorrelativeScanMatcher2D): for every rotation
// (every `bnb_step_deg`), the exact best translation of the moving map over the whole overlap
// range, on a grid of `bnb_cell_factor` cells, pruned by the upper bounds of a max-pooled pyramid.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "map_search.h"
#include "tmrrt/octomap_merge/warp.h"

namespace tmrrt::octomap_merge::detail {
namespace {

constexpr int kMaxDepth = 6;    ///< pyramid levels above the leaves: windows of up to 64 blocks
constexpr int kFreeStride = 2;  ///< [BnB cells] moving free cells are sampled every 2nd row / col
/// Rotations whose best is kept for the output (before the distinctness filter): the pruning
/// threshold is the best score of the `kKeepRotations`-th best rotation found so far.
constexpr int kKeepRotations = 16;
constexpr double kSameDeg = 6.;  ///< [deg] as the FFT sweep: closer results are one candidate

/// Coarse mask: a g x g block is set when any of its cells is (the mask padded with 0).
cv::Mat blockAny(const cv::Mat& mask, int g) {
  cv::Mat padded;
  cv::copyMakeBorder(mask, padded, 0, (g - mask.rows % g) % g, 0, (g - mask.cols % g) % g,
                     cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat out;
  cv::resize(padded, out, cv::Size(padded.cols / g, padded.rows / g), 0., 0., cv::INTER_AREA);
  return out > 0;
}

/// Coarse mask: a g x g block is set when more than half of its cells are.
cv::Mat blockMost(const cv::Mat& mask, int g) {
  cv::Mat padded, fl, out;
  cv::copyMakeBorder(mask, padded, 0, (g - mask.rows % g) % g, 0, (g - mask.cols % g) % g,
                     cv::BORDER_CONSTANT, cv::Scalar(0));
  padded.convertTo(fl, CV_32F, 1. / 255.);
  cv::resize(fl, out, cv::Size(padded.cols / g, padded.rows / g), 0., 0., cv::INTER_AREA);
  return out > 0.5f;
}

int floorDiv(int a, int g) {
  return a >= 0 ? a / g : -((-a + g - 1) / g);
}

double angleDiff(double a, double b) {
  double d = std::fmod(std::abs(a - b), 2. * M_PI);
  return d > M_PI ? 2. * M_PI - d : d;
}

/// One search node: translation (tx, ty) [BnB cells] of rotation `rot`, covering the
/// translations [tx, tx + 2^level) x [ty, ty + 2^level); `bound` >= the score of each of them.
struct Node {
  int rot, tx, ty, level;
  float bound;
};

}  // namespace

BranchAndBoundMatcher::BranchAndBoundMatcher(const cv::Mat& ref_state, const cv::Mat& mov_state,
                                             const cv::Point2d& mov_centroid,
                                             const EstimationParams& p)
    : g_(p.bnb_cell_factor), same_cells_(3. * p.coarse_factor) {
  const int g = g_;
  // Leaf values of the reference on the BnB grid: for a moving wall block, +1 on a wall, +0.5
  // next to one, -kSearchConflict on free space away from walls; for a moving free block,
  // -kSearchConflict on a wall. No reward for free on free: a positive value under the free
  // blocks would enter every bound of a window holding a free cell and loosen them all (the
  // exact score of the refined candidates counts it).
  const cv::Mat wall = blockAny(ref_state == kStateOccupied, g);
  const cv::Mat near = near3(wall);
  const cv::Mat far_free = blockMost(ref_state == kStateFree, g) & ~near;
  cv::Mat a0(wall.size(), CV_32F, cv::Scalar(0.f)), b0(wall.size(), CV_32F, cv::Scalar(0.f));
  a0.setTo(0.5f, near);
  a0.setTo(1.f, wall);
  a0.setTo(static_cast<float>(-kSearchConflict), far_free);
  const float s2 = static_cast<float>(kFreeStride * kFreeStride);
  b0.setTo(static_cast<float>(-s2 * kSearchConflict), wall);

  // Moving cells relative to the walls' centroid [cells]: walls, and free cells away from walls
  // sampled every kFreeStride blocks.
  const cv::Mat mov_wall = mov_state == kStateOccupied;
  std::vector<cv::Point> wpts, fpts;
  cv::findNonZero(mov_wall, wpts);
  if (wpts.empty() || cv::countNonZero(wall) == 0) return;
  const cv::Mat mov_far_free = (mov_state == kStateFree) & ~near5(mov_wall);
  const int fs = kFreeStride * g;
  for (int y = 0; y < mov_far_free.rows; y += fs) {
    const std::uint8_t* row = mov_far_free.ptr<std::uint8_t>(y);
    for (int x = 0; x < mov_far_free.cols; x += fs)
      if (row[x]) fpts.emplace_back(x, y);
  }
  double rmax = 0.;
  for (const cv::Point& q : wpts)
    rmax = std::max(rmax, std::hypot(q.x - mov_centroid.x, q.y - mov_centroid.y));
  for (const cv::Point& q : fpts)
    rmax = std::max(rmax, std::hypot(q.x - mov_centroid.x, q.y - mov_centroid.y));

  // Padded pyramid: level k holds at (x, y) the max of level 0 over [x, x + 2^k) x [y, y + 2^k)
  // (max reductions doubling the window per level, the max-pool of Cartographer's precomputation
  // grids), so that a node's bound is the sum over the moving cells of level k at their cell +
  // the node's translation. A moving cell lies within rb of the centroid and a translation within
  // rb of the reference, hence the padding.
  const int rb = static_cast<int>(std::ceil(rmax / g)) + 2;  // [BnB cells] moving extent
  depth_ = 0;
  while (depth_ < kMaxDepth && (1 << (depth_ + 1)) <= std::max(wall.cols, wall.rows) + 2 * rb)
    ++depth_;
  const int pad_lo = 2 * rb + 1, pad_hi = 2 * rb + (1 << depth_) + 1;
  pa_.resize(depth_ + 1);
  pb_.resize(depth_ + 1);
  cv::copyMakeBorder(a0, pa_[0], pad_lo, pad_hi, pad_lo, pad_hi, cv::BORDER_CONSTANT, 0.);
  cv::copyMakeBorder(b0, pb_[0], pad_lo, pad_hi, pad_lo, pad_hi, cv::BORDER_CONSTANT, 0.);
  auto maxPool = [](const cv::Mat& prev, int h) {
    const int w = prev.cols, ht = prev.rows;
    cv::Mat x = prev.clone();
    cv::Mat xl = x(cv::Rect(0, 0, w - h, ht));
    cv::max(xl, prev(cv::Rect(h, 0, w - h, ht)), xl);
    cv::Mat y = x.clone();
    cv::Mat yl = y(cv::Rect(0, 0, w, ht - h));
    cv::max(yl, x(cv::Rect(0, h, w, ht - h)), yl);
    return y;
  };
  for (int k = 1; k <= depth_; ++k) {
    pa_[k] = maxPool(pa_[k - 1], 1 << (k - 1));
    pb_[k] = maxPool(pb_[k - 1], 1 << (k - 1));
  }
  stride_ = pa_[0].cols;  // floats per row (continuous matrices)
  // Translations: the moving walls' centroid at BnB cell t puts moving cell q (rotated, relative
  // to the centroid) on block floor(round(R q) / g) + t; t ranges so that the moving map's
  // extent (within rb) touches the reference.
  range_ = cv::Rect(-rb, -rb, wall.cols + 2 * rb, wall.rows + 2 * rb);

  step_ = p.bnb_step_deg * M_PI / 180.;
  const int n_rot = static_cast<int>(std::ceil(2. * M_PI / step_ - 1e-9));
  // Per rotation: flat offsets of the distinct blocks of the moving walls / free cells.
  woff_.resize(n_rot);
  foff_.resize(n_rot);
  std::vector<int> tmp;
  auto blocks = [&](const std::vector<cv::Point>& pts, double cs, double sn,
                    std::vector<int>& offs) {
    tmp.clear();
    for (const cv::Point& q : pts) {
      const double dx = q.x - mov_centroid.x, dy = q.y - mov_centroid.y;
      const int bx = floorDiv(cvRound(cs * dx - sn * dy), g) + pad_lo;
      const int by = floorDiv(cvRound(sn * dx + cs * dy), g) + pad_lo;
      tmp.push_back(by * stride_ + bx);
    }
    std::sort(tmp.begin(), tmp.end());
    tmp.erase(std::unique(tmp.begin(), tmp.end()), tmp.end());
    offs = tmp;
  };
  for (int r = 0; r < n_rot; ++r) {
    const double th = r * step_;
    blocks(wpts, std::cos(th), std::sin(th), woff_[r]);
    blocks(fpts, std::cos(th), std::sin(th), foff_[r]);
  }
}

float BranchAndBoundMatcher::bound(int rot, int tx, int ty, int level) const {
  const float* a = pa_[level].ptr<float>(0);
  const float* b = pb_[level].ptr<float>(0);
  const int base = ty * stride_ + tx;
  float s = 0.f;
  for (const int o : woff_[rot]) s += a[o + base];
  // The free blocks' values are <= 0, so 0 bounds them above a leaf: skipping them there keeps
  // the bound valid (and as tight, but for windows entirely on walls).
  if (level == 0)
    for (const int o : foff_[rot]) s += b[o + base];
  return s;
}

float BranchAndBoundMatcher::score(int rot, const cv::Point& t) const {
  return bound(rot, t.x, t.y, 0);
}

Candidate BranchAndBoundMatcher::candidate(int rot, const cv::Point& t, float score) const {
  Candidate c;
  c.theta = rot * step_;
  c.u = cv::Point2d(g_ * t.x, g_ * t.y);
  c.score = score;
  return c;
}

std::vector<Candidate> BranchAndBoundMatcher::search(int max_out, int keep_rotations) const {
  std::vector<Candidate> out;
  const int n_rot = rotations();
  if (n_rot == 0 || max_out <= 0) return out;
  const int t1x = range_.x + range_.width - 1, t1y = range_.y + range_.height - 1;
  // Top-level nodes of every rotation, searched best bound first; depth-first below, children
  // best bound first, a node pruned when its bound cannot beat both its rotation's best so far
  // and the keep_rotations-th best rotation so far.
  constexpr float kNone = -std::numeric_limits<float>::infinity();
  std::vector<float> best(n_rot, kNone);
  std::vector<cv::Point> best_t(n_rot);
  float kth = kNone;
  std::vector<float> sorted;
  const int keep = std::min(std::max(1, keep_rotations), n_rot) - 1;
  auto updateKth = [&]() {
    sorted = best;
    std::nth_element(sorted.begin(), sorted.begin() + keep, sorted.end(), std::greater<float>());
    kth = sorted[keep];
  };
  const int top = 1 << depth_;
  std::vector<Node> roots;
  for (int r = 0; r < n_rot; ++r)
    for (int ty = range_.y; ty <= t1y; ty += top)
      for (int tx = range_.x; tx <= t1x; tx += top)
        roots.push_back({r, tx, ty, depth_, bound(r, tx, ty, depth_)});
  std::sort(roots.begin(), roots.end(),
            [](const Node& x, const Node& y) { return x.bound > y.bound; });
  std::vector<Node> stack;
  for (const Node& root : roots) {
    if (root.bound <= std::max(best[root.rot], kth)) continue;
    stack.assign(1, root);
    while (!stack.empty()) {
      const Node n = stack.back();
      stack.pop_back();
      if (n.bound <= std::max(best[n.rot], kth)) continue;
      if (n.level == 0) {
        best[n.rot] = n.bound;
        best_t[n.rot] = cv::Point(n.tx, n.ty);
        updateKth();
        continue;
      }
      const int h = 1 << (n.level - 1);
      Node kids[4];
      int nk = 0;
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const int tx = n.tx + dx * h, ty = n.ty + dy * h;
          if (tx > t1x || ty > t1y) continue;
          kids[nk++] = {n.rot, tx, ty, n.level - 1, bound(n.rot, tx, ty, n.level - 1)};
        }
      for (int i = 1; i < nk; ++i)  // insertion sort, ascending bound
        for (int j = i; j > 0 && kids[j].bound < kids[j - 1].bound; --j)
          std::swap(kids[j], kids[j - 1]);
      for (int i = 0; i < nk; ++i)  // the best child on top of the stack
        if (kids[i].bound > std::max(best[n.rot], kth)) stack.push_back(kids[i]);
    }
  }

  // The rotations whose best is exact (not below the final threshold), best first, distinct by
  // kSameDeg or 3 x coarse_factor cells as the FFT sweep's.
  std::vector<Candidate> all;
  for (int r = 0; r < n_rot; ++r)
    if (best[r] != kNone && best[r] >= kth && best[r] > 0.f)
      all.push_back(candidate(r, best_t[r], best[r]));
  std::sort(all.begin(), all.end(),
            [](const Candidate& x, const Candidate& y) { return x.score > y.score; });
  for (const Candidate& c : all) {
    if (static_cast<int>(out.size()) >= max_out) break;
    bool distinct = true;
    for (const Candidate& o : out)
      if (angleDiff(c.theta, o.theta) <= kSameDeg * M_PI / 180. &&
          cv::norm(c.u - o.u) <= same_cells_) {
        distinct = false;
        break;
      }
    if (distinct) out.push_back(c);
  }
  return out;
}

std::vector<Candidate> branchAndBoundSweep(const cv::Mat& ref_state, const cv::Mat& mov_state,
                                           const cv::Point2d& mov_centroid,
                                           const EstimationParams& p, int max_out) {
  return BranchAndBoundMatcher(ref_state, mov_state, mov_centroid, p)
      .search(max_out, kKeepRotations);
}

}  // namespace tmrrt::octomap_merge::detail
