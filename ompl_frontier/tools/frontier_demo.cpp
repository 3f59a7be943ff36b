// frontier_demo: runs the global RRT frontier detector on a partially explored version of a map
// and draws the result.
//   frontier_demo --map FILE.yaml --out DIR [--seed N] [--iterations N] [--start x,y]
//                 [--known-radius M] [--range M]
// Writes DIR/frontiers.png (map, tree, frontier points, exhaustive frontier clusters) and
// DIR/explored.{yaml,pgm} (the partially explored map), and prints a summary.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <ompl/util/Console.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "start_cell.h"
#include "tmrrt/cli/args.h"
#include "tmrrt/cli/output.h"
#include "tmrrt/map2d/map_io.h"
#include "tmrrt/ompl_frontier/frontier_extraction.h"
#include "tmrrt/ompl_frontier/partial_map.h"
#include "tmrrt/ompl_frontier/rrt_frontier.h"

namespace of = tmrrt::ompl_frontier;
namespace m2 = tmrrt::map2d;

namespace {

int run(int argc, char** argv) {
  std::string map_file, out_dir, start_text;
  std::uint64_t seed = 1;
  std::size_t iterations = 20000;
  double known_radius = 0., range = 0.;
  tmrrt::cli::ArgParser args("frontier_demo",
                             "the global RRT frontier detector on a partially explored map");
  args.text("--map", map_file, "FILE.yaml", "map_server map");
  args.text("--out", out_dir, "DIR", "where frontiers.png and explored.{yaml,pgm} go");
  args.whole("--seed", seed, 0, 4294967295u, "seed (default 1)");
  args.count("--iterations", iterations, 1, 100000000, "RRT iterations (default 20000)");
  args.text("--start", start_text, "X,Y", "start [m] (default: the map's)");
  args.real("--known-radius", known_radius, 0., 1e6, "explored radius around the start [m]");
  args.real("--range", range, 1e-6, 1e6, "RRT steering step [m]");
  args.require("--map");
  args.require("--out");
  if (const auto code = args.parseCommandLine(argc, argv)) return *code;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const m2::Map2D truth = m2::loadMap(map_file);
  const m2::CellIndex start =
      args.given("--start") ? of::startCell(truth, start_text) : of::defaultStart(truth);
  const double radius = args.given("--known-radius") ? known_radius : of::defaultKnownRadius(truth);
  auto explored = std::make_shared<const m2::Map2D>(of::partiallyExplored(truth, start, radius));

  of::RRTFrontier detector(explored);
  if (args.given("--range")) detector.setRange(range);
  detector.setLocal(false);
  detector.setMaxFrontiers(0);
  detector.setSeed(static_cast<std::uint_fast32_t>(seed));
  const Eigen::Vector2d start_w = explored->cellToWorld(start);
  detector.setRobotPose(start_w);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Eigen::Vector2d> frontiers = detector.detect(iterations);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const auto clusters = of::extractFrontiers(*explored, 1);
  const of::ClusterRecall scorer(*explored, clusters, 2. * explored->resolution());

  // --- drawing: image row 0 is the top of the map --------------------------------------------
  const int w = explored->width(), h = explored->height();
  const int scale = std::max(1, static_cast<int>(std::lround(1000. / std::max(w, h))));
  cv::Mat img(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const m2::Cell c = explored->cellUnchecked(x, y);
      img.at<cv::Vec3b>(h - 1 - y, x) = c == m2::Cell::Free       ? cv::Vec3b(255, 255, 255)
                                        : c == m2::Cell::Occupied ? cv::Vec3b(0, 0, 0)
                                                                  : cv::Vec3b(160, 160, 160);
    }
  for (const auto& cl : clusters)
    for (const auto& c : cl.cells) img.at<cv::Vec3b>(h - 1 - c.y, c.x) = cv::Vec3b(60, 200, 60);
  cv::resize(img, img, cv::Size(w * scale, h * scale), 0, 0, cv::INTER_NEAREST);
  auto px = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d g = (p - explored->origin()) / explored->resolution();
    return cv::Point(static_cast<int>(std::lround(g.x() * scale)),
                     static_cast<int>(std::lround((h - g.y()) * scale)));
  };
  for (const auto& [a, b] : detector.treeEdges())
    cv::line(img, px(a), px(b), cv::Scalar(200, 90, 20), 1, cv::LINE_AA);
  for (const auto& f : frontiers)
    cv::circle(img, px(f), std::max(2, scale), cv::Scalar(0, 0, 230), -1);
  cv::drawMarker(img, px(start_w), cv::Scalar(200, 0, 200), cv::MARKER_STAR, 8 + 4 * scale, 2);

  const std::filesystem::path out(out_dir);
  std::filesystem::create_directories(out);
  const std::string png = (out / "frontiers.png").string();
  const std::string tmp = tmrrt::cli::temporaryPath(png);  // renamed into place when complete
  if (!cv::imwrite(tmp, img)) {
    tmrrt::cli::discardFile(tmp);
    throw std::runtime_error("cannot write '" + png + "'");
  }
  tmrrt::cli::commitFile(tmp, png);
  m2::saveMap(*explored, (out / "explored").string());

  std::cout << "map            " << map_file << " (" << w << " x " << h << " cells, "
            << explored->resolution() << " m)\n"
            << "explored       start (" << start_w.x() << ", " << start_w.y() << ") m, radius "
            << radius << " m: " << explored->count(m2::Cell::Free) << " free, "
            << explored->count(m2::Cell::Occupied) << " occupied cells known\n"
            << "detector       global RRTFrontier, range " << detector.getRange() << " m, seed "
            << seed << ", " << detector.iterationCount() << " iterations in " << seconds << " s\n"
            << "tree           " << detector.treeSize() << " nodes\n"
            << "frontiers      " << frontiers.size() << " points\n"
            << "clusters       " << clusters.size() << " exhaustive frontier clusters, "
            << scorer.recalled(frontiers) << " recalled (a detected point within 2 cells)\n"
            << "wrote          " << png << ", " << (out / "explored.yaml").string() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "frontier_demo: " << e.what() << "\n";
    return 1;
  }
}
