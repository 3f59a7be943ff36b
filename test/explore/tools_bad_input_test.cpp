// The tools against bad input, as a user would meet it: each is refused up front with a message
// naming the flag, file or field, and an exit code that says so; nothing is written.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

const fs::path kScratch = fs::path(TMRRT_BINARY_DIR) / "test_tools_bad_input";

struct ToolRun {
  int code{-1};
  std::string out, err;
};

/// Runs build/bin/`tool` with `args` (a shell word list), capturing its output and exit code.
ToolRun runTool(const std::string& tool, const std::string& args) {
  fs::create_directories(kScratch);
  const fs::path out = kScratch / (tool + ".out"), err = kScratch / (tool + ".err");
  const std::string cmd = std::string(TMRRT_BINARY_DIR) + "/bin/" + tool + " " + args + " > " +
                          out.string() + " 2> " + err.string() + " < /dev/null";
  const int status = std::system(cmd.c_str());
  ToolRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

void expectUsageError(const std::string& tool, const std::string& args, const std::string& named) {
  const ToolRun r = runTool(tool, args);
  EXPECT_EQ(r.code, 2) << tool << " " << args << "\n" << r.err;
  EXPECT_NE(r.err.find(named), std::string::npos) << tool << " " << args << "\n" << r.err;
}

const std::string kQuick = "--map map_a --robots 1 --runs 1 --time-limit 5 --no-png ";

TEST(ToolsBadInput, AnUnwritableOutputFolderFailsAndLeavesNoFile) {
  // Was "wrote .../summary.json, coverage.csv" and exit 0 with nothing on disk. Root ignores
  // permission bits, so root tries a sysfs folder, where nobody can create a file.
  std::string dir = "/sys/kernel";
  if (geteuid() == 0 && !fs::is_directory(dir)) GTEST_SKIP() << "no " << dir << " to test as root";
  const fs::path mine = kScratch / "read_only";
  if (geteuid() != 0) {
    fs::create_directories(mine);
    fs::permissions(mine, fs::perms::owner_read | fs::perms::owner_exec);
    dir = mine.string();
  }
  std::vector<fs::path> before;
  for (const auto& e : fs::directory_iterator(dir)) before.push_back(e.path());
  const ToolRun r = runTool("tmrrt_explore", kQuick + "--out " + dir);
  EXPECT_NE(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("--out " + dir), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("wrote"), std::string::npos) << r.out;
  std::vector<fs::path> after;
  for (const auto& e : fs::directory_iterator(dir)) after.push_back(e.path());
  EXPECT_EQ(after, before);
  if (fs::exists(mine)) fs::permissions(mine, fs::perms::owner_all, fs::perm_options::add);
}

TEST(ToolsBadInput, ConfigAndMapThatAreNotRegularFilesAreRefused) {
  const std::string out = "--out " + (kScratch / "explore_out").string();
  // Was a run on the built-in defaults, exit 0, with the folder recorded as the config.
  expectUsageError("tmrrt_explore", kQuick + out + " --config " + kScratch.string(),
                   kScratch.string() + ": not a regular file");
  expectUsageError("tmrrt_explore", kQuick + out + " --config /dev/null",
                   "/dev/null: not a regular file");
  // Was basic_filebuf::underflow ... Is a directory, per run.
  expectUsageError("tmrrt_explore", "--map " + kScratch.string() + " " + out,
                   kScratch.string() + ": is not a regular file");
  EXPECT_FALSE(fs::exists(kScratch / "explore_out" / "summary.json"));
}

TEST(ToolsBadInput, AMapTooCoarseForTheRobotsMapsNamesTheFileAndField) {
  // Was "robot map: width/height exceed 32768 cells", naming neither.
  fs::create_directories(kScratch);
  const fs::path pgm = kScratch / "coarse.pgm", yaml = kScratch / "coarse.yaml";
  std::ofstream(pgm, std::ios::binary) << "P5\n4 4\n255\n" << std::string(16, '\xfe');
  std::ofstream(yaml) << "image: coarse.pgm\nresolution: 1000000\norigin: [0, 0, 0]\n";
  expectUsageError("tmrrt_explore",
                   "--map " + yaml.string() + " --out " + (kScratch / "explore_out").string(),
                   yaml.string() + ": field 'resolution'");
}

TEST(ToolsBadInput, ARunWritesItsFilesUnderTheirNamesAndNothingElse) {
  const fs::path out = kScratch / "good_run";
  fs::remove_all(out);
  const ToolRun r = runTool("tmrrt_explore",
                            "--map map_a --robots 1 --runs 1 --seed 4 "
                            "--time-limit 3 --out " +
                                out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  // Was a literal "run_<seed>.png".
  EXPECT_NE(r.out.find("run_4.png"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("<seed>"), std::string::npos) << r.out;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(out)) names.push_back(e.path().filename().string());
  for (const char* name : {"coverage.csv", "run_4.png", "run_4_aborts.csv", "summary.json"})
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  for (const std::string& name : names)  // no temporary left behind
    EXPECT_TRUE(name == "coverage.csv" || name == "summary.json" || name.rfind("run_4", 0) == 0)
        << name;
  std::ifstream in(out / "summary.json");
  std::stringstream json;
  json << in.rdbuf();
  EXPECT_NE(json.str().find("\"error\": null"), std::string::npos) << json.str();
  EXPECT_NE(json.str().find("\"runs_in_statistics\": 1"), std::string::npos) << json.str();
}

TEST(ToolsBadInput, FlagErrorsNameTheFlag) {
  const std::string out = "--out " + (kScratch / "explore_out").string();
  expectUsageError("tmrrt_explore", kQuick + out + " --set tmrrt.rp_dist=-3",
                   "--set tmrrt.rp_dist=-3: parameter 'tmrrt.rp_dist'");
  expectUsageError("tmrrt_explore", kQuick + out + " --strategy bogus", "--strategy bogus: ");
  expectUsageError("tmrrt_explore", kQuick + out + " --faults drop:1@1e308",
                   "'drop:1@1e308': starts at");
  expectUsageError("tmrrt_explore", kQuick + out + " --faults mute:1@1-3,mute:1@2-4",
                   "overlaps 'mute:1@1-3'");
}

TEST(ToolsBadInput, NonNumericArgumentsAreUsageErrors) {
  // Were an uncaught std::invalid_argument (exit 134) and, for -1, a wrap-around.
  expectUsageError("sim_run", "--robots abc", "--robots: 'abc' is not a whole number");
  expectUsageError("sim_run", "--robots -1", "--robots: '-1'");
  expectUsageError("map_merge_benchmark", "--seed abc", "--seed: 'abc' is not");
  expectUsageError("tmrrt_explore", "--map map_a --out x --robots abc", "--robots: 'abc'");
  // Was ignored ("{}").
  expectUsageError("sim_benchmark", "--bogus", "unknown option '--bogus'");
  expectUsageError("sim_benchmark", "3_map_z", "unknown scenario '3_map_z'");
  expectUsageError("pipeline_scale_benchmark", "x_office_10", "scenario 'x_office_10'");
  expectUsageError("frontier_demo", "--map m.yaml --out d --iterations many", "--iterations");
}

}  // namespace
