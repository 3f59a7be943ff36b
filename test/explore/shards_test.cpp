// A batch run in slices (tmrrt_explore --shard K/N) and merged (tmrrt_merge) gives the summary
// and the coverage table of the unsplit batch, except the wall-clock figures.
#include "tmrrt/explore/shards.h"

#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace tmrrt::explore {
namespace {

namespace fs = std::filesystem;

TEST(Shards, ParseAcceptsKOfNAndRefusesTheRest) {
  const Shard s = parseShard("2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  EXPECT_TRUE(parseShard("1/1").whole());
  for (const char* bad : {"", "2", "0/3", "4/3", "a/3", "1/0", "-1/3", "1/3/4", "1 /3"})
    EXPECT_THROW(parseShard(bad), std::invalid_argument) << bad;
}

TEST(Shards, SlicesPartitionTheRuns) {
  for (std::size_t runs : {0u, 1u, 7u, 25u})
    for (std::size_t n : {1u, 2u, 3u, 8u, 30u}) {
      std::multiset<std::size_t> all;
      for (std::size_t k = 1; k <= n; ++k) {
        const std::vector<std::size_t> slice = shardRuns(runs, Shard{k, n});
        EXPECT_TRUE(std::is_sorted(slice.begin(), slice.end()));
        all.insert(slice.begin(), slice.end());
      }
      ASSERT_EQ(all.size(), runs);
      std::size_t expected = 0;
      for (std::size_t r : all) EXPECT_EQ(r, expected++);
    }
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// summary.json without the wall-clock figures (each run's wall_s, the batch's speedup and wall_s).
std::string withoutWallClock(const std::string& json) {
  std::string s = std::regex_replace(json, std::regex("\"wall_s\": [-0-9.e+]+, "), "");
  s = std::regex_replace(s, std::regex("\n *\"speedup\": [^\n]*"), "");
  return std::regex_replace(s, std::regex("\n *\"wall_s\": \\{[^\n]*"), "");
}

int run(const std::string& cmd) {
  const int status = std::system((cmd + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

TEST(Shards, MergedSlicesEqualTheUnsplitBatch) {
  const fs::path dir = fs::path(TMRRT_BINARY_DIR) / "test_shards";
  fs::remove_all(dir);
  const std::string bin = std::string(TMRRT_BINARY_DIR) + "/bin/";
  const std::string batch = bin + "tmrrt_explore --map " + TMRRT_SOURCE_DIR +
                            "/maps/map_a.yaml --config " + TMRRT_SOURCE_DIR +
                            "/config/sim.yaml --runs 5 --seed 3 --time-limit 40 --no-png";
  ASSERT_EQ(run(batch + " --out " + (dir / "whole").string()), 0);
  ASSERT_EQ(run(batch + " --shard 1/2 --out " + (dir / "a").string()), 0);
  ASSERT_EQ(run(batch + " --shard 2/2 --jobs 2 --out " + (dir / "b").string()), 0);
  ASSERT_EQ(run(bin + "tmrrt_merge --out " + (dir / "merged").string() + " " +
                (dir / "b").string() + " " + (dir / "a").string()),
            0);
  const std::string whole = slurp(dir / "whole" / "summary.json");
  ASSERT_NE(whole.find("\"seed\": 7"), std::string::npos);
  EXPECT_EQ(withoutWallClock(slurp(dir / "merged" / "summary.json")), withoutWallClock(whole));
  EXPECT_EQ(slurp(dir / "merged" / "coverage.csv"), slurp(dir / "whole" / "coverage.csv"));
  // A slice holds only its runs: seeds 3, 5, 7 and 4, 6.
  const std::string a = slurp(dir / "a" / "summary.json");
  EXPECT_NE(a.find("\"seed\": 5"), std::string::npos);
  EXPECT_EQ(a.find("\"seed\": 4"), std::string::npos);
  // The same slice twice is refused.
  EXPECT_EQ(run(bin + "tmrrt_merge --out " + (dir / "twice").string() + " " + (dir / "a").string() +
                " " + (dir / "a").string()),
            2);
}

}  // namespace
}  // namespace tmrrt::explore
