#include "tmrrt/explore/summary.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <locale>
#include <sstream>
#include <stdexcept>

namespace tmrrt::explore {
namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << std::setprecision(10) << v;
  return s.str();
}

/// The value summary.json holds for v: its 10 significant digits read back (a merge of slices
/// reads those, so the statistics are computed from them in every case).
double asWritten(double v) {
  if (!std::isfinite(v)) return v;
  std::istringstream s(num(v));
  s.imbue(std::locale::classic());
  double out = v;
  s >> out;
  return out;
}

/// The runs with every figure summary.json writes as it writes it.
std::vector<EpisodeResult> runsAsWritten(const std::vector<EpisodeResult>& runs) {
  std::vector<EpisodeResult> out = runs;
  for (EpisodeResult& r : out) {
    sim::EpisodeMetrics& m = r.metrics;
    for (double* v :
         {&m.t90, &m.t99, &r.done_s, &m.time, &m.total_distance, &m.coverage, &m.seen_coverage,
          &m.overlap, &m.lower_bound, &m.t99_over_bound, &r.wall_s, &r.all_merged_s})
      *v = asWritten(*v);
    for (double& d : m.distance) d = asWritten(d);
    for (RobotPlacement& p : r.placements)
      for (double* v : {&p.merged_at_s, &p.error_m, &p.error_deg}) *v = asWritten(*v);
  }
  return out;
}

/// -1 marks "did not happen" in the metrics: JSON null.
std::string event(double v) {
  return v < 0. ? "null" : num(v);
}

std::string str(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string statsJson(const std::vector<double>& values) {
  const Stats s = stats(values);
  return "{\"mean\": " + num(s.n ? s.mean : NAN) + ", \"std\": " + num(s.n ? s.std : NAN) +
         ", \"median\": " + num(s.n ? s.median : NAN) + ", \"n\": " + std::to_string(s.n) + "}";
}

/// -1 marks "did not happen" in the metrics; NaN leaves the run out of the statistics.
double happened(double v) {
  return v < 0. ? NAN : v;
}

/// The largest placement error of a run's robots; NaN if none is placed, +inf if some robot
/// never was (the worst error is then unbounded).
double worstPlacement(const EpisodeResult& r, double RobotPlacement::*error) {
  double worst = NAN;
  for (const auto& p : r.placements) {
    if (!std::isfinite(p.*error)) return p.merged_at_s < 0. ? INFINITY : worst;
    worst = std::isfinite(worst) ? std::max(worst, p.*error) : p.*error;
  }
  return worst;
}

/// \brief One per-run figure of the summary: its summary.json key, its table label ("" = not in
/// the table) and unit, and how to read it from a run.
struct Metric {
  const char* key;
  const char* label;
  const char* unit;
  double (*of)(const EpisodeResult&);
};

/// The summary's figures, in summary.json order.
const Metric kMetrics[] = {
    {"t90_s", "T_90", "s", [](const EpisodeResult& r) { return happened(r.metrics.t90); }},
    {"t99_s", "T_99", "s", [](const EpisodeResult& r) { return happened(r.metrics.t99); }},
    {"done_s", "done", "s", [](const EpisodeResult& r) { return happened(r.done_s); }},
    {"total_distance_m", "total distance", "m",
     [](const EpisodeResult& r) { return r.metrics.total_distance; }},
    {"distance_per_robot_m", "distance per robot", "m",
     [](const EpisodeResult& r) {
       return r.metrics.distance.empty()
                  ? NAN
                  : r.metrics.total_distance / static_cast<double>(r.metrics.distance.size());
     }},
    {"coverage", "coverage", "", [](const EpisodeResult& r) { return r.metrics.coverage; }},
    {"seen_coverage", "  of every cell seen", "",
     [](const EpisodeResult& r) { return r.metrics.seen_coverage; }},
    {"overlap", "overlap", "", [](const EpisodeResult& r) { return r.metrics.overlap; }},
    {"goals", "goals sent", "",
     [](const EpisodeResult& r) { return static_cast<double>(r.goals); }},
    {"aborted", "goals aborted", "",
     [](const EpisodeResult& r) { return static_cast<double>(r.aborted); }},
    {"aborted_no_plan", "  of which no plan", "",
     [](const EpisodeResult& r) { return static_cast<double>(r.metrics.goals_aborted_no_plan); }},
    {"aborted_no_progress", "  of which no progress", "",
     [](const EpisodeResult& r) {
       return static_cast<double>(r.metrics.goals_aborted_no_progress);
     }},
    {"timeouts", "goal timeouts", "",
     [](const EpisodeResult& r) { return static_cast<double>(r.timeouts); }},
    {"t99_over_bound", "T_99 / lower bound", "",
     [](const EpisodeResult& r) { return happened(r.metrics.t99_over_bound); }},
    {"all_merged_s", "all robots merged at", "s",
     [](const EpisodeResult& r) { return happened(r.all_merged_s); }},
    {"placement_error_max_m", "worst placement error", "m",
     [](const EpisodeResult& r) { return worstPlacement(r, &RobotPlacement::error_m); }},
    {"placement_error_max_deg", "  in angle", "deg",
     [](const EpisodeResult& r) { return worstPlacement(r, &RobotPlacement::error_deg); }},
    {"wall_s", "", "s", [](const EpisodeResult& r) { return r.wall_s; }},
};

/// Table rows printed only when some robot's pose was estimated.
const char* const kEstimateRows[] = {"all_merged_s", "placement_error_max_m",
                                     "placement_error_max_deg"};

bool anyEstimated(const std::vector<EpisodeResult>& runs) {
  for (const auto& r : runs)
    for (const auto& p : r.placements)
      if (p.source != "known") return true;
  return false;
}

/// The table's rows, by summary.json key.
const char* const kTableOrder[] = {"t90_s",
                                   "t99_s",
                                   "done_s",
                                   "t99_over_bound",
                                   "distance_per_robot_m",
                                   "total_distance_m",
                                   "coverage",
                                   "seen_coverage",
                                   "overlap",
                                   "goals",
                                   "aborted",
                                   "aborted_no_plan",
                                   "aborted_no_progress",
                                   "timeouts"};

/// The metric over the runs that ran (a failed run measured nothing and is left out).
std::vector<double> column(const std::vector<EpisodeResult>& runs, const Metric& m) {
  std::vector<double> v;
  for (const auto& r : runs)
    if (r.error.empty()) v.push_back(m.of(r));
  return v;
}

const Metric& metric(const std::string& key) {
  for (const Metric& m : kMetrics)
    if (key == m.key) return m;
  throw std::logic_error("summary: no metric '" + key + "'");
}

/// A run's unexplored regions: {"cells", "by_reason": {...}, "regions": [{cells, x_m, y_m,
/// reason}]}.
std::string leftoverJson(const Leftover& l) {
  std::ostringstream o;
  o << "{\"cells\": " << l.cells << ", \"by_reason\": {";
  for (int k = 0; k < 4; ++k)
    o << (k ? ", " : "") << str(toString(static_cast<LeftoverReason>(k))) << ": "
      << l.cells_by_reason[k];
  o << "}, \"regions\": [";
  for (std::size_t i = 0; i < l.regions.size(); ++i) {
    const LeftoverRegion& g = l.regions[i];
    o << (i ? ", " : "") << "{\"cells\": " << g.cells << ", \"x_m\": " << num(g.centroid.x())
      << ", \"y_m\": " << num(g.centroid.y()) << ", \"reason\": " << str(toString(g.reason)) << "}";
  }
  o << "]}";
  return o.str();
}

/// \brief Counts over a batch.
struct Totals {
  std::size_t stuck{0}, completed{0}, ended_early{0}, failed{0};
  double simulated{0.}, wall{0.};  ///< [s]
  explicit Totals(const std::vector<EpisodeResult>& runs) {
    for (const auto& r : runs) {
      if (!r.error.empty()) {
        ++failed;
        continue;
      }
      stuck += r.stuck;
      completed += r.completed;
      ended_early += r.endedEarly();
      simulated += r.metrics.time;
      wall += r.wall_s;
    }
  }
};

}  // namespace

Stats stats(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  Stats s;
  s.n = values.size();
  if (values.empty()) return s;
  double sum = 0.;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  double sq = 0.;
  for (double v : values) sq += (v - s.mean) * (v - s.mean);
  s.std = s.n > 1 ? std::sqrt(sq / static_cast<double>(s.n - 1)) : 0.;
  std::sort(values.begin(), values.end());
  s.median = s.n % 2 ? values[s.n / 2] : 0.5 * (values[s.n / 2 - 1] + values[s.n / 2]);
  return s;
}

std::string summaryJson(const BatchInfo& info, const std::vector<EpisodeResult>& all) {
  const std::vector<EpisodeResult> runs = runsAsWritten(all);
  std::ostringstream o;
  o << "{\n  \"map\": " << str(info.map) << ",\n  \"strategy\": " << str(info.strategy)
    << ",\n  \"robots\": " << info.robots << ",\n  \"config\": " << str(info.config)
    << ",\n  \"starts\": " << str(info.starts) << ",\n  \"faults\": " << str(info.faults)
    << ",\n  \"noise\": " << (info.noise ? "true" : "false")
    << ",\n  \"time_limit_s\": " << num(info.time_limit) << ",\n  \"runs\": [";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const EpisodeResult& r = runs[k];
    const auto& m = r.metrics;
    o << (k ? "," : "") << "\n    {\"seed\": " << r.seed;
    if (!r.error.empty()) {
      o << ", \"error\": " << str(r.error) << "}";
      continue;
    }
    o << ", \"error\": null, \"completed\": " << (r.completed ? "true" : "false")
      << ", \"stuck\": " << (r.stuck ? "true" : "false") << ", \"t90_s\": " << event(m.t90)
      << ", \"t99_s\": " << event(m.t99) << ", \"done_s\": " << event(r.done_s)
      << ", \"end_s\": " << num(m.time) << ", \"distance_m\": [";
    for (std::size_t i = 0; i < m.distance.size(); ++i) o << (i ? ", " : "") << num(m.distance[i]);
    o << "], \"total_distance_m\": " << num(m.total_distance)
      << ", \"coverage\": " << num(m.coverage) << ", \"seen_coverage\": " << num(m.seen_coverage)
      << ", \"overlap\": " << num(m.overlap) << ", \"goals\": " << r.goals
      << ", \"aborted\": " << r.aborted << ", \"aborted_no_plan\": " << m.goals_aborted_no_plan
      << ", \"aborted_no_progress\": " << m.goals_aborted_no_progress
      << ", \"timeouts\": " << r.timeouts << ", \"invalid_left\": " << r.invalid_left
      << ", \"livelocks\": " << r.livelocks << ", \"swept_frontiers\": " << r.swept
      << ", \"lower_bound_s\": " << num(m.lower_bound)
      << ", \"t99_over_bound\": " << event(m.t99_over_bound) << ", \"wall_s\": " << num(r.wall_s)
      << ", \"all_merged_s\": " << event(r.all_merged_s) << ", \"placements\": [";
    for (std::size_t i = 0; i < r.placements.size(); ++i) {
      const RobotPlacement& p = r.placements[i];
      o << (i ? ", " : "") << "{\"source\": " << str(p.source)
        << ", \"merged_at_s\": " << event(p.merged_at_s) << ", \"error_m\": " << num(p.error_m)
        << ", \"error_deg\": " << num(p.error_deg) << "}";
    }
    o << "], \"ended_early\": " << (r.endedEarly() ? "true" : "false")
      << ", \"leftover\": " << leftoverJson(r.leftover) << ", \"events\": [";
    for (std::size_t i = 0; i < r.log.size(); ++i) o << (i ? ", " : "") << str(r.log[i]);
    o << "]}";
  }
  const Totals t(runs);
  o << "\n  ],\n  \"summary\": {\n    \"runs\": " << runs.size()
    << ",\n    \"failed\": " << t.failed
    << ",\n    \"runs_in_statistics\": " << runs.size() - t.failed
    << ",\n    \"completed\": " << t.completed << ",\n    \"stuck\": " << t.stuck
    << ",\n    \"ended_early\": " << t.ended_early
    << ",\n    \"speedup\": " << num(t.wall > 0. ? t.simulated / t.wall : NAN);
  for (const Metric& m : kMetrics)
    o << ",\n    \"" << m.key << "\": " << statsJson(column(runs, m));
  o << "\n  }\n}\n";
  return o.str();
}

std::string coverageCsv(const std::vector<EpisodeResult>& runs) {
  std::ostringstream o;
  o.imbue(std::locale::classic());
  o << "seed,t_s,coverage\n";
  for (const auto& r : runs)
    for (const auto& [t, c] : r.metrics.coverage_curve) o << r.seed << "," << t << "," << c << "\n";
  return o.str();
}

void printTable(std::ostream& out, const BatchInfo& info, const std::vector<EpisodeResult>& all) {
  const std::vector<EpisodeResult> runs = runsAsWritten(all);
  auto line = [&](const char* name, const std::vector<double>& v, const char* unit) {
    const Stats s = stats(v);
    out << "  " << std::left << std::setw(22) << name << std::right;
    if (s.n == 0) {
      out << "       n/a\n";
      return;
    }
    out << std::fixed << std::setprecision(2) << std::setw(10) << s.mean << " +- " << std::setw(8)
        << s.std << "  median " << std::setw(9) << s.median << " " << unit << "  (n=" << s.n
        << ")\n";
  };
  const Totals t(runs);
  out << "\n"
      << info.strategy << " on " << info.map << ", " << info.robots << " robots, " << runs.size()
      << " runs: " << t.completed << " reached 99 %, " << t.ended_early << " ended early, "
      << t.stuck << " stuck";
  if (t.failed) out << ", " << t.failed << " FAILED (left out of the figures below)";
  if (t.wall > 0.)
    out << ", " << std::fixed << std::setprecision(0) << t.simulated / t.wall << "x real time";
  out << "\n";
  for (const char* key : kTableOrder) {
    const Metric& m = metric(key);
    line(m.label, column(runs, m), m.unit);
  }
  if (anyEstimated(runs))
    for (const char* key : kEstimateRows) {
      const Metric& m = metric(key);
      line(m.label, column(runs, m), m.unit);
    }
}

}  // namespace tmrrt::explore
