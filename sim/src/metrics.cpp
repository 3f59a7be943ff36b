#include "tmrrt/sim/metrics.h"

#include <cstdio>
#include <sstream>

namespace tmrrt::sim {
namespace {
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}
std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}
}  // namespace

std::string EpisodeMetrics::toJson(bool with_curve) const {
  std::ostringstream o;
  o << "{\"time\": " << num(time) << ", \"coverage\": " << num(coverage)
    << ", \"seen_coverage\": " << num(seen_coverage) << ", \"t90\": " << num(t90)
    << ", \"t99\": " << num(t99) << ", \"done_time\": " << num(done_time)
    << ", \"robot_coverage\": " << list(robot_coverage) << ", \"distance\": " << list(distance)
    << ", \"total_distance\": " << num(total_distance) << ", \"overlap\": " << num(overlap)
    << ", \"goals_sent\": " << goals_sent << ", \"goals_succeeded\": " << goals_succeeded
    << ", \"goals_aborted\": " << goals_aborted
    << ", \"goals_aborted_no_plan\": " << goals_aborted_no_plan
    << ", \"goals_aborted_no_progress\": " << goals_aborted_no_progress
    << ", \"goals_rejected\": " << goals_rejected << ", \"goals_preempted\": " << goals_preempted
    << ", \"goals_timed_out\": " << goals_timed_out << ", \"stuck\": " << (stuck ? "true" : "false")
    << ", \"observable_cells\": " << observable_cells << ", \"seen_cells\": " << seen_cells
    << ", \"lower_bound\": " << num(lower_bound) << ", \"t99_over_bound\": " << num(t99_over_bound);
  if (with_curve) {
    o << ", \"coverage_curve\": [";
    for (std::size_t i = 0; i < coverage_curve.size(); ++i)
      o << (i ? ", " : "") << "[" << num(coverage_curve[i].first) << ", "
        << num(coverage_curve[i].second) << "]";
    o << "]";
  }
  o << "}";
  return o.str();
}

}  // namespace tmrrt::sim
