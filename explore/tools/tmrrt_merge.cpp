// tmrrt_merge: joins the folders that slices of one batch wrote (tmrrt_explore --shard K/N, each
// on a machine of its own) into the folder the unsplit batch writes.
//
//   tmrrt_merge --out DIR SLICE_DIR...
//
// Writes DIR/summary.json and DIR/coverage.csv (the unsplit batch's text, except the wall-clock
// figures), copies the runs' pictures and tables (run_<seed>*) and prints the summary table.
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "tmrrt/cli/args.h"
#include "tmrrt/cli/output.h"
#include "tmrrt/explore/shards.h"

namespace {

namespace fs = std::filesystem;

/// Copy every run_<seed>* file of the slices into `out` (the slices hold different seeds).
void copyRunFiles(const std::vector<std::string>& dirs, const std::string& out) {
  for (const std::string& dir : dirs) {
    if (fs::equivalent(dir, out)) continue;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (!e.is_regular_file() || name.rfind("run_", 0) != 0) continue;
      fs::copy_file(e.path(), fs::path(out) / name, fs::copy_options::overwrite_existing);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  std::vector<std::string> dirs;
  tmrrt::cli::ArgParser args("tmrrt_merge",
                             "joins the output folders of tmrrt_explore --shard K/N slices of one "
                             "batch into one summary.json and coverage.csv");
  args.text("--out", out, "DIR", "where the merged summary.json, coverage.csv and pictures go");
  args.positionals(dirs, "SLICE_DIR", "the slices' --out folders");
  args.require("--out");
  if (const auto code = args.parseCommandLine(argc, argv)) return *code;
  if (dirs.empty()) {
    std::cerr << "tmrrt_merge: no slice folder given\n" << args.usage();
    return 2;
  }
  tmrrt::explore::BatchFiles merged;
  try {
    tmrrt::cli::checkWritableFolder(out, "--out");
    std::vector<tmrrt::explore::BatchFiles> slices;
    for (const std::string& dir : dirs) slices.push_back(tmrrt::explore::readBatch(dir));
    merged = tmrrt::explore::mergeBatches(slices, dirs);
  } catch (const std::exception& e) {
    std::cerr << "tmrrt_merge: " << e.what() << "\n";
    return 2;
  }
  try {
    copyRunFiles(dirs, out);
    tmrrt::cli::writeFileAtomically(out + "/summary.json",
                                    tmrrt::explore::summaryJson(merged.info, merged.runs));
    tmrrt::cli::writeFileAtomically(out + "/coverage.csv",
                                    tmrrt::explore::coverageCsv(merged.runs));
  } catch (const std::exception& e) {
    std::cerr << "tmrrt_merge: " << e.what() << "\n";
    return 1;
  }
  tmrrt::explore::printTable(std::cout, merged.info, merged.runs);
  std::cout << "wrote " << out << "/summary.json, " << out << "/coverage.csv from " << dirs.size()
            << " slices\n";
  return 0;
}
