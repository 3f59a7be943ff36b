#include "tmrrt/plugins/nodelet_status.h"

#include <mutex>

namespace tmrrt::plugins {

namespace {
std::mutex& statusMutex() {
  static std::mutex m;
  return m;
}
std::optional<std::string>& firstError() {
  static std::optional<std::string> e;
  return e;
}
}  // namespace

void reportFatal(const std::string& name, const std::string& why) {
  std::lock_guard<std::mutex> lock(statusMutex());
  if (!firstError()) firstError() = name + ": " + why;
}

std::optional<std::string> fatalError() {
  std::lock_guard<std::mutex> lock(statusMutex());
  return firstError();
}

}  // namespace tmrrt::plugins
