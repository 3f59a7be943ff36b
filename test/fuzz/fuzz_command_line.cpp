// libFuzzer target: tmrrt_explore's command line (the shared parser with its options, then the
// fault schedule and the --set overrides it carries) must answer every input with options or an
// std::invalid_argument naming the flag or item, never a crash, a hang or another exception type.
//
// Input layout: the arguments, separated by newlines.
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "tmrrt/assigner/pipeline_config.h"
#include "tmrrt/cli/args.h"
#include "tmrrt/explore/command_line.h"
#include "tmrrt/explore/fault_schedule.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words{"tmrrt_explore"};
  std::stringstream in(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string w; std::getline(in, w, '\n') && words.size() < 64;) words.push_back(w);
  std::vector<const char*> argv;
  for (const auto& w : words) argv.push_back(w.c_str());
  tmrrt::explore::ExploreOptions o;
  tmrrt::cli::ArgParser args("tmrrt_explore", "");
  tmrrt::explore::declareExploreOptions(args, o);
  try {
    if (!args.parse(static_cast<int>(argv.size()), argv.data())) return 0;
    if (o.robots < 1 || o.robots > 100 || !(o.time_limit >= 1.)) __builtin_trap();
    tmrrt::explore::parseFaultSchedule(o.faults, o.robots, o.time_limit);
    std::string yaml;
    for (const auto& c : tmrrt::explore::configOverrides(o))
      yaml = tmrrt::assigner::applyOverride(yaml, c.assignment);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
