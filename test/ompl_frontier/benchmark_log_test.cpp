// Runs ompl_frontier_benchmark for a tiny time on a small map and checks that
// ompl_benchmark_statistics turns its log into a database with the expected runs.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

TEST(BenchmarkLog, RoundTripsThroughOmplBenchmarkStatistics) {
  const fs::path dir = fs::path(TMRRT_BINARY_DIR) / "test_benchmark_log";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path log = dir / "b.log", db = dir / "b.db", out = dir / "check.txt";
  const std::string bench = std::string(TMRRT_BINARY_DIR) + "/bin/ompl_frontier_benchmark";
  const std::string cmd = bench + " --map " + TMRRT_SOURCE_DIR + "/maps/turtlebot3_world.yaml" +
                          " --time 0.05 --runs 2 --seed 3 --out " + log.string() + " > " +
                          (dir / "stdout.txt").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  ASSERT_TRUE(fs::exists(log));
  const std::string stats = "/usr/bin/ompl_benchmark_statistics " + log.string() + " -d " +
                            db.string() + " > " + (dir / "stats.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(stats.c_str()), 0) << stats;
  ASSERT_TRUE(fs::exists(db));
  EXPECT_GT(fs::file_size(db), 0u);
  const std::string py =
      "/usr/bin/python3 -c \"import sqlite3; c = sqlite3.connect('" + db.string() +
      "'); "
      "print(c.execute('SELECT COUNT(*) FROM plannerConfigs').fetchone()[0]); "
      "print(c.execute('SELECT COUNT(*) FROM runs').fetchone()[0]); "
      "print(c.execute('SELECT COUNT(*) FROM runs WHERE frontiers > 0').fetchone()[0]); "
      "print(c.execute('SELECT map_resolution FROM experiments').fetchone()[0]); "
      "print(' '.join(sorted(r[0] for r in c.execute('SELECT name FROM plannerConfigs'))))\" > " +
      out.string();
  ASSERT_EQ(std::system(py.c_str()), 0) << py;
  std::ifstream in(out);
  int configs = 0, runs = 0, with_frontiers = 0;
  double resolution = 0.;
  in >> configs >> runs >> with_frontiers >> resolution;
  std::string names;
  std::getline(in >> std::ws, names);
  EXPECT_EQ(configs, 6);
  EXPECT_EQ(runs, 12);           // 6 planners x 2 runs
  EXPECT_GE(with_frontiers, 8);  // at least the four RRTFrontier configurations found frontiers
  EXPECT_DOUBLE_EQ(resolution, 0.05);
  EXPECT_NE(names.find("RRTFrontierGlobal"), std::string::npos) << names;
  EXPECT_NE(names.find("RRTFrontierLocal"), std::string::npos) << names;
  EXPECT_NE(names.find("RRTFrontierGlobalGNAT"), std::string::npos) << names;
  EXPECT_NE(names.find("RRTConnect"), std::string::npos) << names;
  // The printed table mentions the checker ratio.
  std::ifstream so(dir / "stdout.txt");
  std::stringstream ss;
  ss << so.rdbuf();
  EXPECT_NE(ss.str().find("OcTree/raster time ratio"), std::string::npos);
  // Extensions per second and recall over time, for each nearest-neighbour structure.
  EXPECT_NE(ss.str().find("ext/s"), std::string::npos);
  EXPECT_NE(ss.str().find("R@50ms"), std::string::npos);
  EXPECT_NE(ss.str().find("RRTFrontierLocalGNAT"), std::string::npos);
}

}  // namespace
