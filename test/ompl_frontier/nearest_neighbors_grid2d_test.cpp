// NearestNeighborsGrid2D against ompl::NearestNeighborsLinear (the definition: a scan of every
// element) on random point sets: uniform, clustered, on a lattice of bucket borders (ties), and
// while elements are removed.
#include <gtest/gtest.h>

#include <deque>
#include <memory>
#include <random>
#include <vector>

#include <ompl/datastructures/NearestNeighborsLinear.h>

#include "tmrrt/ompl_frontier/nearest_neighbors_grid2d.h"

namespace tmrrt::ompl_frontier {
namespace {

using V = Eigen::Vector2d;
using P = const V*;

double distance(const P& a, const P& b) {
  return (*a - *b).norm();
}

/// Both structures over the same points, in the same order.
struct Pair {
  NearestNeighborsGrid2D<P> grid{[](const P& p) { return *p; }};
  ompl::NearestNeighborsLinear<P> linear;
  Pair() {
    grid.setDistanceFunction(distance);
    linear.setDistanceFunction(distance);
  }
  void add(const P& p) {
    grid.add(p);
    linear.add(p);
  }
};

/// Queries at random points and at the stored points themselves; nearest, nearestK, nearestR.
void expectSameAnswers(const Pair& s, const std::vector<V>& queries) {
  std::vector<P> a, b;
  for (const V& q : queries) {
    ASSERT_EQ(s.grid.nearest(&q), s.linear.nearest(&q)) << q.transpose();
    s.grid.nearestK(&q, 5, a);
    s.linear.nearestK(&q, 5, b);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)  // same distances (ties may come in any order)
      ASSERT_EQ(distance(a[i], &q), distance(b[i], &q)) << q.transpose() << " k " << i;
    s.grid.nearestR(&q, 0.75, a);
    s.linear.nearestR(&q, 0.75, b);
    ASSERT_EQ(a.size(), b.size()) << q.transpose();
  }
}

std::vector<V> uniform(std::mt19937& rng, std::size_t n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<V> out;
  for (std::size_t i = 0; i < n; ++i) out.emplace_back(u(rng), u(rng));
  return out;
}

TEST(NearestNeighborsGrid2D, UniformPointsHaveTheNearestOfALinearScan) {
  std::mt19937 rng(11);
  for (std::size_t n : {1u, 5u, 15u, 16u, 17u, 200u, 5000u}) {
    const std::vector<V> points = uniform(rng, n, -20., 30.);  // [m]
    Pair s;
    for (const V& p : points) s.add(&p);
    std::vector<V> queries = uniform(rng, 400, -60., 70.);  // also far outside the points
    queries.insert(queries.end(), points.begin(), points.begin() + std::min<std::size_t>(n, 100));
    expectSameAnswers(s, queries);
  }
}

TEST(NearestNeighborsGrid2D, GrowingTreeKeepsTheNearestOfALinearScan) {
  // Like an RRT: each new point near an existing one, queries between additions.
  std::mt19937 rng(3);
  std::normal_distribution<double> step(0., 0.4);
  std::vector<std::unique_ptr<V>> points;
  Pair s;
  points.push_back(std::make_unique<V>(0., 0.));
  s.add(points.back().get());
  for (int i = 0; i < 3000; ++i) {
    const std::vector<V> q = uniform(rng, 1, -30., 30.);
    const P near = s.grid.nearest(&q[0]);
    ASSERT_EQ(near, s.linear.nearest(&q[0]));
    points.push_back(std::make_unique<V>(*near + V(step(rng), step(rng))));
    s.add(points.back().get());
  }
}

TEST(NearestNeighborsGrid2D, TiesOnALatticeGoToTheFirstAdded) {
  // Points on a 0.5 m lattice (bucket borders once the grid forms), several copies of each;
  // queries on the lattice, on midpoints between lattice points and at cell corners.
  std::vector<V> points;
  for (int copy = 0; copy < 3; ++copy)
    for (int y = -10; y <= 10; ++y)
      for (int x = -10; x <= 10; ++x) points.emplace_back(0.5 * x, 0.5 * y);
  Pair s;
  for (const V& p : points) s.add(&p);
  std::vector<V> queries;
  for (int y = -25; y <= 25; ++y)
    for (int x = -25; x <= 25; ++x) queries.emplace_back(0.25 * x, 0.25 * y);
  expectSameAnswers(s, queries);
}

TEST(NearestNeighborsGrid2D, PointsAndQueriesOnBucketBordersHaveTheNearestOfALinearScan) {
  // Grow the grid, then add points exactly on its bucket borders and corners (equidistant from
  // several buckets' elements) and query on borders, corners and bucket centres.
  std::mt19937 rng(13);
  const std::vector<V> seed_points = uniform(rng, 400, 0., 8.);
  Pair s;
  for (const V& p : seed_points) s.add(&p);
  const double h = s.grid.cellSize();
  ASSERT_GT(h, 0.);
  const V o = s.grid.gridOrigin();
  const auto [w, ht] = s.grid.gridSize();
  std::uniform_int_distribution<int> bx(0, w), by(0, ht), kind(0, 2);
  std::deque<V> border;  // stable addresses
  std::vector<V> queries;
  for (int i = 0; i < 600; ++i) {
    const double x = o.x() + bx(rng) * h, y = o.y() + by(rng) * h;  // a bucket corner
    const int k = kind(rng);
    const V p = k == 0 ? V(x, y) : (k == 1 ? V(x, y + 0.5 * h) : V(x + 0.5 * h, y));
    if (i % 2 == 0 && s.grid.cellSize() == h) {
      border.push_back(p);
      s.add(&border.back());
    }
    queries.push_back(p);
    queries.emplace_back(x + 0.5 * h, y + 0.5 * h);  // a bucket centre
  }
  expectSameAnswers(s, queries);
}

TEST(NearestNeighborsGrid2D, RemovalKeepsTheNearestOfALinearScan) {
  std::mt19937 rng(7);
  const std::vector<V> points = uniform(rng, 2000, 0., 10.);
  Pair s;
  for (const V& p : points) s.add(&p);
  for (std::size_t i = 0; i < points.size(); i += 2) {
    ASSERT_TRUE(s.grid.remove(&points[i]));
    ASSERT_TRUE(s.linear.remove(&points[i]));
  }
  EXPECT_EQ(s.grid.size(), s.linear.size());
  expectSameAnswers(s, uniform(rng, 500, -5., 15.));
  std::vector<P> listed;
  s.grid.list(listed);
  ASSERT_EQ(listed.size(), points.size() / 2);
  for (std::size_t i = 0; i < listed.size(); ++i) EXPECT_EQ(listed[i], &points[2 * i + 1]);
}

TEST(NearestNeighborsGrid2D, ClusteredPointsHaveTheNearestOfALinearScan) {
  // Most points in a tiny cluster, a few far away: the grid cannot spread them by splitting.
  std::mt19937 rng(5);
  std::vector<V> points = uniform(rng, 3000, 0., 1e-3);
  const std::vector<V> far = uniform(rng, 20, -100., 100.);
  points.insert(points.end(), far.begin(), far.end());
  Pair s;
  for (const V& p : points) s.add(&p);
  std::vector<V> queries = uniform(rng, 200, -150., 150.);
  const std::vector<V> close = uniform(rng, 200, -1e-3, 2e-3);
  queries.insert(queries.end(), close.begin(), close.end());
  expectSameAnswers(s, queries);
}

}  // namespace
}  // namespace tmrrt::ompl_frontier
