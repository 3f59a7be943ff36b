#include "estimate_pairs.h"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "tmrrt/octomap_merge/warp.h"

namespace tmrrt::octomap_merge::bench {
namespace {

constexpr const char* kMagic = "tmrrt-estimate-pairs 1";

void writeGrid(std::ostream& o, const map2d::GridInfo& g) {
  o << ' ' << g.width << ' ' << g.height << ' ' << g.resolution << ' ' << g.origin_x << ' '
    << g.origin_y;
}

map2d::Map2D readMap(std::istream& in, const std::string& png) {
  map2d::GridInfo g;
  if (!(in >> g.width >> g.height >> g.resolution >> g.origin_x >> g.origin_y))
    throw std::runtime_error("pair cache: malformed grid for " + png);
  const cv::Mat state = cv::imread(png, cv::IMREAD_UNCHANGED);
  if (state.empty() || state.type() != CV_8U || state.cols != g.width || state.rows != g.height)
    throw std::runtime_error("pair cache: cannot read " + png + " as a " + std::to_string(g.width) +
                             " x " + std::to_string(g.height) + " state image");
  map2d::Map2D m(g);
  std::vector<std::int8_t> cells;
  stateToOccupancy(state, cells);
  m.assign(cells);
  return m;
}

}  // namespace

void savePairs(const std::string& dir, const std::string& key, const std::vector<Pair>& pairs) {
  std::filesystem::create_directories(dir);
  std::ostringstream o;
  o << std::setprecision(17) << kMagic << '\n' << key << '\n' << pairs.size() << '\n';
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const Pair& p = pairs[i];
    const std::string stem = dir + "/pair" + std::to_string(i);
    if (!cv::imwrite(stem + "_a.png", toStateImage(p.a)) ||
        !cv::imwrite(stem + "_b.png", toStateImage(p.b)))
      throw std::runtime_error("pair cache: cannot write " + stem + "_{a,b}.png");
    o << p.map << ' ' << p.overlap << ' ' << p.a_from_b.x << ' ' << p.a_from_b.y << ' '
      << p.a_from_b.yaw << ' ' << p.b_centre.x() << ' ' << p.b_centre.y();
    writeGrid(o, p.a.info());
    writeGrid(o, p.b.info());
    o << '\n';
  }
  std::ofstream f(dir + "/pairs.txt");
  if (!(f << o.str())) throw std::runtime_error("pair cache: cannot write " + dir + "/pairs.txt");
}

bool loadPairs(const std::string& dir, const std::string& key, std::vector<Pair>& pairs) {
  std::ifstream f(dir + "/pairs.txt");
  if (!f) return false;
  std::string magic, stored_key;
  std::size_t n = 0;
  std::getline(f, magic);
  std::getline(f, stored_key);
  if (magic != kMagic || !(f >> n))
    throw std::runtime_error("pair cache: " + dir + "/pairs.txt is not a pair cache");
  if (stored_key != key)
    throw std::runtime_error("pair cache: " + dir + " holds pairs for '" + stored_key + "', not '" +
                             key + "'; use another directory");
  pairs.clear();
  for (std::size_t i = 0; i < n; ++i) {
    Pair p;
    double bx, by;
    if (!(f >> p.map >> p.overlap >> p.a_from_b.x >> p.a_from_b.y >> p.a_from_b.yaw >> bx >> by))
      throw std::runtime_error("pair cache: malformed line " + std::to_string(i + 4) + " of " +
                               dir + "/pairs.txt");
    p.b_centre = Eigen::Vector2d(bx, by);
    const std::string stem = dir + "/pair" + std::to_string(i);
    p.a = readMap(f, stem + "_a.png");
    p.b = readMap(f, stem + "_b.png");
    pairs.push_back(std::move(p));
  }
  return true;
}

}  // namespace tmrrt::octomap_merge::bench
