// How a nodelet that refuses its configuration tells the standalone node that loaded it: the
// nodelet logs NODELET_FATAL, records the error here and stays idle (a shared manager keeps
// running the other nodelets); tmrrt's standalone mains check fatalError() after loading and exit
// non-zero. The registry lives in libtmrrt_ros, which the mains and the nodelets share.
#pragma once

#include <optional>
#include <string>

namespace tmrrt::plugins {

/// Record that nodelet `name` refused to start because of `why` (thread-safe).
void reportFatal(const std::string& name, const std::string& why);
/// The first recorded fatal error ("<name>: <why>"), if any.
std::optional<std::string> fatalError();

}  // namespace tmrrt::plugins
