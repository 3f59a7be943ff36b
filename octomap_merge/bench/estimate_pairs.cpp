#include "estimate_pairs.h"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "tmrrt/cli/output.h"
#include "tmrrt/map2d/map_io.h"

namespace tmrrt::octomap_merge::bench {
namespace {

constexpr const char* kMagic = "tmrrt-estimate-pairs 2";

}  // namespace

void savePairs(const std::string& dir, const std::string& key, const std::vector<Pair>& pairs) {
  std::filesystem::create_directories(dir);
  std::ostringstream o;
  o << std::setprecision(17) << kMagic << '\n' << key << '\n' << pairs.size() << '\n';
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const Pair& p = pairs[i];
    const std::string stem = dir + "/pair" + std::to_string(i);
    map2d::saveMap(p.a, stem + "_a");
    map2d::saveMap(p.b, stem + "_b");
    o << p.map << ' ' << p.overlap << ' ' << p.a_from_b.x << ' ' << p.a_from_b.y << ' '
      << p.a_from_b.yaw << ' ' << p.b_centre.x() << ' ' << p.b_centre.y() << '\n';
  }
  // The index last and atomically: a cache whose writing failed is never loaded as whole.
  try {
    cli::writeFileAtomically(dir + "/pairs.txt", o.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("pair cache: ") + e.what());
  }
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
    p.a = map2d::loadMap(stem + "_a.yaml");
    p.b = map2d::loadMap(stem + "_b.yaml");
    pairs.push_back(std::move(p));
  }
  return true;
}

}  // namespace tmrrt::octomap_merge::bench
