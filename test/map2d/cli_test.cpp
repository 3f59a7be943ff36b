// The tools' shared command-line parser and checked file writes (tmrrt/cli/).
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tmrrt/cli/args.h"
#include "tmrrt/cli/output.h"
#include "tmrrt/cli/yaml_keys.h"

namespace {

namespace fs = std::filesystem;
using tmrrt::cli::ArgParser;
using tmrrt::cli::UsageError;

/// Parses `words` (without the program name) with a small tool's options.
struct Tool {
  std::string map = "map_b", starts = "close";
  std::size_t robots = 3;
  double limit = 1800.;
  bool curve = false;
  std::vector<std::string> sets, rest;
  ArgParser args{"tool", "a test tool"};
  Tool() {
    args.text("--map", map, "MAP", "map");
    args.count("--robots", robots, 1, 100, "robots");
    args.real("--time-limit", limit, 1., 1e7, "time limit [s]");
    args.choice("--starts", starts, {"close", "far"}, "start set");
    args.flag("--curve", curve, "curve");
    args.list("--set", sets, "KEY=VALUE", "override");
  }
  bool parse(std::vector<std::string> words) {
    words.insert(words.begin(), "tool");
    std::vector<const char*> argv;
    for (const auto& w : words) argv.push_back(w.c_str());
    return args.parse(static_cast<int>(argv.size()), argv.data());
  }
};

/// Expects the words to be refused with a message containing every one of `parts`.
void expectRefused(const std::vector<std::string>& words, const std::vector<std::string>& parts) {
  Tool t;
  try {
    t.parse(words);
    ADD_FAILURE() << "accepted " << words.front();
  } catch (const UsageError& e) {
    for (const auto& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what() << " / " << p;
  }
}

TEST(ArgParser, ReadsEveryKindOfOption) {
  Tool t;
  ASSERT_TRUE(t.parse({"--map", "map_a", "--robots", "7", "--time-limit", "12.5", "--starts", "far",
                       "--curve", "--set", "a=1", "--set", "b=2"}));
  EXPECT_EQ(t.map, "map_a");
  EXPECT_EQ(t.robots, 7u);
  EXPECT_DOUBLE_EQ(t.limit, 12.5);
  EXPECT_EQ(t.starts, "far");
  EXPECT_TRUE(t.curve);
  EXPECT_EQ(t.sets, (std::vector<std::string>{"a=1", "b=2"}));
  EXPECT_TRUE(t.args.given("--robots"));
  EXPECT_FALSE(Tool().parse({"--help"}));
}

TEST(ArgParser, NonNumericAndOutOfRangeValuesNameTheFlag) {
  expectRefused({"--robots", "abc"}, {"--robots", "'abc'", "not a whole number"});
  expectRefused({"--robots", "-1"}, {"--robots", "'-1'"});  // no wrap-around
  expectRefused({"--robots", "2.5"}, {"--robots"});
  expectRefused({"--robots", "0"}, {"--robots", "outside [1, 100]"});
  expectRefused({"--robots", "99999999999999999999999"}, {"--robots", "outside"});
  expectRefused({"--time-limit", "1e308x"}, {"--time-limit", "not a number"});
  expectRefused({"--time-limit", "inf"}, {"--time-limit", "not a finite number"});
  expectRefused({"--time-limit", "nan"}, {"--time-limit"});
  expectRefused({"--time-limit", "0.5"}, {"--time-limit", "outside [1, 10000000]"});
  expectRefused({"--starts", "middle"}, {"--starts", "'middle'", "close | far"});
}

TEST(ArgParser, UnknownMissingAndRepeatedOptionsAreRefused) {
  expectRefused({"--bogus"}, {"unknown option '--bogus'"});
  expectRefused({"out_dir"}, {"unexpected argument 'out_dir'"});
  expectRefused({"--map"}, {"--map needs a value"});
  expectRefused({"--map", "--robots", "3"}, {"--map needs a value", "--robots"});
  expectRefused({"--map", ""}, {"--map needs a value"});
  expectRefused({"--robots", "2", "--robots", "3"}, {"--robots is given twice"});
  Tool t;
  t.args.require("--map");
  EXPECT_THROW(t.parse({}), UsageError);
}

TEST(ArgParser, PositionalsOnlyWhereDeclared) {
  Tool t;
  std::vector<std::string> names;
  t.args.positionals(names, "SCENARIO", "scenarios");
  ASSERT_TRUE(t.parse({"3_map_b", "--robots", "2", "1_turtlebot3_world"}));
  EXPECT_EQ(names, (std::vector<std::string>{"3_map_b", "1_turtlebot3_world"}));
  EXPECT_NE(t.args.usage().find("SCENARIO"), std::string::npos);
}

TEST(ArgParser, ParseCommandLineReturnsTheExitCode) {
  Tool t;
  const char* bad[] = {"tool", "--robots", "x"};
  testing::internal::CaptureStderr();
  EXPECT_EQ(t.args.parseCommandLine(3, bad), 2);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("tool: --robots"), std::string::npos) << err;
  EXPECT_NE(err.find("usage: tool"), std::string::npos) << err;
  Tool h;
  const char* help[] = {"tool", "-h"};
  testing::internal::CaptureStdout();
  EXPECT_EQ(h.args.parseCommandLine(2, help), 0);
  EXPECT_NE(testing::internal::GetCapturedStdout().find("--time-limit"), std::string::npos);
  Tool ok;
  const char* good[] = {"tool", "--curve"};
  EXPECT_EQ(ok.args.parseCommandLine(2, good), std::nullopt);
}

/// A folder where this process cannot create files: read-only for a user; for root (who ignores
/// permission bits) a sysfs folder, where nobody can.
std::string unwritableFolder(const fs::path& scratch) {
  if (geteuid() == 0) return "/sys/kernel";
  fs::create_directories(scratch);
  fs::permissions(scratch, fs::perms::owner_read | fs::perms::owner_exec);
  return scratch.string();
}

std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(CheckedWrites, WriteIsAllOrNothing) {
  const fs::path dir = fs::path(TMRRT_BINARY_DIR) / "test_cli_output";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string file = (dir / "summary.json").string();
  tmrrt::cli::writeFileAtomically(file, "{\"a\": 1}\n");
  tmrrt::cli::writeFileAtomically(file, "{\"a\": 2}\n");  // replaces it
  std::ifstream in(file);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "{\"a\": 2}");
  EXPECT_EQ(listing(dir.string()), std::vector<std::string>{"summary.json"});  // no temporary
}

TEST(CheckedWrites, AnUnwritableFolderIsAnErrorNamingThePath) {
  const fs::path scratch = fs::path(TMRRT_BINARY_DIR) / "test_cli_readonly";
  if (fs::exists(scratch)) fs::permissions(scratch, fs::perms::owner_all, fs::perm_options::add);
  fs::remove_all(scratch);
  if (geteuid() == 0 && !fs::is_directory("/sys/kernel")) GTEST_SKIP() << "no /sys/kernel as root";
  const std::string dir = unwritableFolder(scratch);
  const auto before = listing(dir);
  try {
    tmrrt::cli::writeFileAtomically(dir + "/summary.json", "{}");
    ADD_FAILURE() << "wrote into " << dir;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/summary.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW(tmrrt::cli::checkWritableFolder(dir, "--out"), std::runtime_error);
  EXPECT_EQ(listing(dir), before);  // nothing half-written left behind
  EXPECT_NE(tmrrt::cli::temporaryPath("out/run_3.png").find("run_3.png"), std::string::npos);
  if (fs::exists(scratch)) fs::permissions(scratch, fs::perms::owner_all, fs::perm_options::add);
}

TEST(DuplicateKeys, FoundWithBothLines) {
  const auto d =
      tmrrt::cli::findDuplicateKey("tmrrt:\n  rp_dist: 18\n  lambda: 3\n  rp_dist: -3\n");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->key, "tmrrt.rp_dist");
  EXPECT_EQ(d->first_line, 2);
  EXPECT_EQ(d->second_line, 4);
  EXPECT_EQ(tmrrt::cli::describe(*d), "given twice, on line 2 and on line 4");
  EXPECT_FALSE(tmrrt::cli::findDuplicateKey("a: 1\nb: {a: 2}\nc: [{a: 1}, {a: 2}]\n"));
  const auto top = tmrrt::cli::findDuplicateKey("a: 1\nb: 2\na: 3\n");
  ASSERT_TRUE(top);
  EXPECT_EQ(top->key, "a");
  EXPECT_THROW(tmrrt::cli::findDuplicateKey("a: [1,\n"), std::invalid_argument);
}

}  // namespace
