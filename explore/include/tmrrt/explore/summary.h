// The results of a batch of episodes: summary.json, coverage.csv and the printed table.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "tmrrt/explore/episode.h"

namespace tmrrt::explore {

/// \brief What a batch was run with (the header fields of summary.json).
struct BatchInfo {
  std::string map;
  std::string strategy;
  std::size_t robots{0};
  std::string config;  ///< configuration file
  std::string starts;
  std::string faults;
  bool noise{false};
  double time_limit{0.};  ///< [s]
};

/// \brief Mean, standard deviation (n - 1) and median of the finite values.
struct Stats {
  double mean{0.}, std{0.}, median{0.};
  std::size_t n{0};
};
Stats stats(std::vector<double> values);

/// summary.json: {"map", "strategy", "robots", "config", ..., "runs": [...], "summary": {...}}.
/// A failed run's record is {"seed", "error"}; the statistics leave it out ("summary": "failed",
/// "runs_in_statistics", and each figure's "n": the runs it has a value for).
std::string summaryJson(const BatchInfo& info, const std::vector<EpisodeResult>& runs);
/// coverage.csv: seed,t_s,coverage (one row per coverage sample of every run).
std::string coverageCsv(const std::vector<EpisodeResult>& runs);
/// The summary table printed at the end of tmrrt_explore.
void printTable(std::ostream& out, const BatchInfo& info, const std::vector<EpisodeResult>& runs);

}  // namespace tmrrt::explore
