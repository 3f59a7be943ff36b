// Checked result writes for the tools: a file is written under a temporary name in its folder,
// flushed to disk, checked and renamed into place, so a failed write (read-only folder, full
// disk) is an error naming the path and never leaves a half-written file behind.
#pragma once

#include <string>

namespace tmrrt::cli {

/// Write `contents` to `path` as above. Throws std::runtime_error "cannot write PATH: reason".
void writeFileAtomically(const std::string& path, const std::string& contents);

/// A fresh temporary name in the folder of `path` that keeps its file name and extension
/// ("DIR/.tmp-PID-N-run_1.png" for "DIR/run_1.png"), for writers that need a path of their own.
std::string temporaryPath(const std::string& path);

/// Rename the finished temporary file `from` to `to`; on failure removes `from` and throws
/// std::runtime_error naming `to`.
void commitFile(const std::string& from, const std::string& to);

/// Remove a temporary file if it exists (no error when it does not).
void discardFile(const std::string& path);

/// Create the folder `dir` if needed and check that a file can be written in it (a probe file is
/// written and removed). Throws std::runtime_error "`what` DIR: reason".
void checkWritableFolder(const std::string& dir, const std::string& what);

}  // namespace tmrrt::cli
