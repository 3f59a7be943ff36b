#include "tmrrt/explore/fault_schedule.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "tmrrt/sim/simulation.h"

namespace tmrrt::explore {
namespace {

[[noreturn]] void fail(const std::string& item, const std::string& why) {
  throw std::invalid_argument(
      "--faults: '" + item + "': " + why +
      " (forms: drop:R@T, mute:R@T1-T2, abort:R@T1-T2, slow:RxF, kidnap:R@T)");
}

double number(const std::string& item, const std::string& text, const char* what) {
  std::size_t used = 0;
  double v = 0.;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    fail(item, std::string(what) + " '" + text + "' is not a number");
  }
  if (used != text.size() || !std::isfinite(v))
    fail(item, std::string(what) + " '" + text + "' is not a number");
  return v;
}

std::size_t robotIndex(const std::string& item, const std::string& text, std::size_t robots) {
  const double r = number(item, text, "robot");
  if (r < 1 || r != std::floor(r) || r > static_cast<double>(robots))
    fail(item, "robot must be 1.." + std::to_string(robots));
  return static_cast<std::size_t>(r) - 1;
}

std::string at(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "t=%.1f s", t);
  return buf;
}

}  // namespace

const char* toString(FaultKind k) {
  switch (k) {
    case FaultKind::Drop:
      return "drop";
    case FaultKind::Mute:
      return "mute";
    case FaultKind::Abort:
      return "abort";
    case FaultKind::Slow:
      return "slow";
    case FaultKind::Kidnap:
      return "kidnap";
  }
  return "?";
}

namespace {

bool hasWindow(FaultKind k) {
  return k == FaultKind::Mute || k == FaultKind::Abort;
}

/// Refuse a fault that can never take effect or contradicts an earlier one of the schedule.
void checkAgainst(const Fault& f, const std::vector<Fault>& earlier, double time_limit) {
  if (f.kind != FaultKind::Slow && !(f.start < time_limit)) {
    std::ostringstream why;
    why << "starts at " << f.start << " s, not before the time limit " << time_limit << " s";
    fail(f.text, why.str());
  }
  for (const Fault& e : earlier) {
    if (e.robot != f.robot) continue;
    const bool same = e.kind == f.kind;
    if (same && (f.kind == FaultKind::Drop || f.kind == FaultKind::Slow))
      fail(f.text,
           std::string("robot ") + std::to_string(f.robot + 1) + " already has '" + e.text + "'");
    if (same && hasWindow(f.kind) && f.start < e.end && e.start < f.end)
      fail(f.text,
           "overlaps '" + e.text + "' (windows of one kind for one robot must not overlap)");
  }
}

}  // namespace

FaultSchedule parseFaultSchedule(const std::string& spec, std::size_t robots, double time_limit) {
  FaultSchedule schedule;
  std::stringstream items(spec);
  for (std::string item; std::getline(items, item, ',');) {
    if (item.empty()) continue;
    const auto colon = item.find(':');
    if (colon == std::string::npos) fail(item, "missing ':'");
    const std::string kind = item.substr(0, colon);
    const std::string rest = item.substr(colon + 1);
    Fault f;
    f.text = item;
    if (kind == "slow") {
      const auto x = rest.find('x');
      if (x == std::string::npos) fail(item, "slow needs RxF");
      f.kind = FaultKind::Slow;
      f.robot = robotIndex(item, rest.substr(0, x), robots);
      f.factor = number(item, rest.substr(x + 1), "factor");
      if (!(f.factor > 0. && f.factor <= 1.)) fail(item, "factor must be in (0, 1]");
      f.start = 0.;
    } else {
      const auto a = rest.find('@');
      if (a == std::string::npos) fail(item, "missing '@' before the time");
      f.robot = robotIndex(item, rest.substr(0, a), robots);
      const std::string when = rest.substr(a + 1);
      const bool window = kind == "mute" || kind == "abort";
      if (kind == "drop")
        f.kind = FaultKind::Drop;
      else if (kind == "mute")
        f.kind = FaultKind::Mute;
      else if (kind == "abort")
        f.kind = FaultKind::Abort;
      else if (kind == "kidnap")
        f.kind = FaultKind::Kidnap;
      else
        fail(item, "unknown fault kind '" + kind + "'");
      if (window) {
        const auto dash = when.find('-');
        if (dash == std::string::npos) fail(item, kind + " needs a window T1-T2");
        f.start = number(item, when.substr(0, dash), "start time");
        f.end = number(item, when.substr(dash + 1), "end time");
        if (!(f.end > f.start)) fail(item, "the window must end after it starts");
      } else {
        f.start = number(item, when, "time");
      }
      if (f.start < 0.) fail(item, "times must be >= 0");
    }
    checkAgainst(f, schedule.faults, time_limit);
    schedule.faults.push_back(f);
  }
  return schedule;
}

void FaultSchedule::install(sim::Simulation& sim, std::vector<std::string>& log) const {
  for (const Fault& f : faults) {
    if (f.kind == FaultKind::Slow) {
      sim.faults(f.robot).speed_factor = f.factor;
      continue;
    }
    // One hook per fault; `state` 0 = before, 1 = active, 2 = over.
    auto state = std::make_shared<int>(0);
    std::vector<std::string>* out = &log;
    sim.addStepHook([f, state, out](sim::Simulation& s) {
      const double t = s.time();
      sim::RobotFaults& rf = s.faults(f.robot);
      const std::string who = s.interface().robotName(f.robot);
      if (*state == 0 && t >= f.start) {
        *state = 1;
        switch (f.kind) {
          case FaultKind::Drop:
            rf.stopped = rf.map_muted = rf.status_muted = rf.pose_muted = rf.navigator_down = true;
            break;
          case FaultKind::Mute:
            rf.map_muted = rf.status_muted = rf.pose_muted = true;
            break;
          case FaultKind::Abort:
            rf.abort_goals = true;
            break;
          case FaultKind::Kidnap:
            if (!s.kidnap(f.robot))
              out->push_back(at(t) + ": kidnap " + who + " found no place to go");
            *state = 2;
            break;
          case FaultKind::Slow:
            break;
        }
        out->push_back(at(t) + ": " + toString(f.kind) + " " + who);
      }
      if (*state == 1 && t >= f.end) {
        *state = 2;
        if (f.kind == FaultKind::Mute) rf.map_muted = rf.status_muted = rf.pose_muted = false;
        if (f.kind == FaultKind::Abort) rf.abort_goals = false;
        out->push_back(at(t) + ": end of " + toString(f.kind) + " " + who);
      }
    });
  }
}

}  // namespace tmrrt::explore
