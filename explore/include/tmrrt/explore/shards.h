// Running a batch of episodes in slices (on several machines) and merging the slices' outputs
// into the batch's one summary: `tmrrt_explore --shard K/N` runs the runs k (0-based) with
// k % N == K - 1, and `tmrrt_merge` reads the slices' summary.json and coverage.csv back and writes
// the summary the unsplit batch writes (the same text except the wall-clock figures).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "tmrrt/explore/summary.h"

namespace tmrrt::explore {

/// \brief Slice `index` (1-based) of `count` slices of a batch's runs.
struct Shard {
  std::size_t index{1};
  std::size_t count{1};
  bool whole() const { return count == 1; }
};

/// Parse "K/N" (1 <= K <= N). Throws std::invalid_argument naming the text.
Shard parseShard(const std::string& text);

/// The run indices (0-based, ascending) of a batch of `runs` that `shard` runs: every N-th from
/// K - 1, so that every slice gets runs of each part of the batch.
std::vector<std::size_t> shardRuns(std::size_t runs, const Shard& shard);

/// \brief A batch read back from the files tmrrt_explore wrote.
struct BatchFiles {
  BatchInfo info;
  std::vector<EpisodeResult> runs;  ///< with their coverage curves
};

/// Read summary.json (and coverage.csv beside it, when present) of a folder. Throws
/// std::runtime_error naming the file and the field at fault.
BatchFiles readBatch(const std::string& dir);

/// Merge the batches of slices of one batch: same map, strategy, robots, configuration, starts,
/// faults, noise and time limit (else std::invalid_argument naming the field and the folders),
/// runs by seed, no seed twice.
BatchFiles mergeBatches(const std::vector<BatchFiles>& slices,
                        const std::vector<std::string>& dirs);

}  // namespace tmrrt::explore
