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

#include "cli.h"
#include "tmrrt/map2d/map_io.h"
#include "tmrrt/ompl_frontier/frontier_extraction.h"
#include "tmrrt/ompl_frontier/partial_map.h"
#include "tmrrt/ompl_frontier/rrt_frontier.h"

namespace of = tmrrt::ompl_frontier;
namespace m2 = tmrrt::map2d;

namespace {

constexpr const char* kUsage =
    "usage: frontier_demo --map FILE.yaml --out DIR [--seed N] [--iterations N] [--start x,y]\n"
    "                     [--known-radius M] [--range M]\n";

int run(int argc, char** argv) {
  const auto args = of::cli::parse(argc, argv,
                                   {{"map", true},
                                    {"out", true},
                                    {"seed", false},
                                    {"iterations", false},
                                    {"start", false},
                                    {"known-radius", false},
                                    {"range", false}});
  if (args.count("help")) {
    std::cout << kUsage;
    return 0;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const auto seed = static_cast<std::uint_fast32_t>(of::cli::integer(args, "seed", 1, 0));
  const auto iterations = static_cast<std::size_t>(of::cli::integer(args, "iterations", 20000, 1));
  const m2::Map2D truth = m2::loadMap(args.at("map"));
  const m2::CellIndex start =
      args.count("start") ? of::cli::cellOf(truth, args.at("start")) : of::defaultStart(truth);
  const double radius = of::cli::number(args, "known-radius", of::defaultKnownRadius(truth));
  auto explored = std::make_shared<const m2::Map2D>(of::partiallyExplored(truth, start, radius));

  of::RRTFrontier detector(explored);
  detector.setRange(of::cli::number(args, "range", detector.getRange()));
  detector.setLocal(false);
  detector.setMaxFrontiers(0);
  detector.setSeed(seed);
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

  const std::filesystem::path out(args.at("out"));
  std::filesystem::create_directories(out);
  const std::string png = (out / "frontiers.png").string();
  if (!cv::imwrite(png, img)) throw std::runtime_error("cannot write '" + png + "'");
  m2::saveMap(*explored, (out / "explored").string());

  std::cout << "map            " << args.at("map") << " (" << w << " x " << h << " cells, "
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
    std::cerr << "frontier_demo: " << e.what() << "\n" << kUsage;
    return 1;
  }
}
