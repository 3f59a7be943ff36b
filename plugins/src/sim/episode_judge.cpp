#include "tmrrt/plugins/sim/episode_judge.h"

#include <yaml-cpp/yaml.h>

#include "tmrrt/cli/output.h"

namespace tmrrt::plugins::sim {

EpisodeJudge::EpisodeJudge(ros::NodeHandle& nh, const JudgeParams& params,
                           tmrrt::explore::BatchInfo info, std::uint64_t seed)
    : params_(params), info_(std::move(info)), seed_(seed) {
  status_sub_ = nh.subscribe("exploration_status", 10, &EpisodeJudge::onStatus, this);
  if (!params_.done_topic.empty())
    done_sub_ = nh.subscribe(params_.done_topic, 10, &EpisodeJudge::onDone, this);
}

void EpisodeJudge::onStatus(const std_msgs::String::ConstPtr& msg) {
  try {
    const YAML::Node s = YAML::Load(msg->data);
    if (!s.IsMap()) return;
    if (s["timeouts"]) timeouts_ = s["timeouts"].as<std::size_t>();
    if (s["done"] && s["done"].as<bool>() && !pipeline_done_) {
      pipeline_done_ = true;
      if (s["done_time"]) done_time_ = s["done_time"].as<double>();
    }
  } catch (const YAML::Exception& e) {
    ROS_WARN_THROTTLE(10., "exploration_status: not a YAML mapping (%s)", e.what());
  }
}

void EpisodeJudge::onDone(const std_msgs::Bool::ConstPtr& msg) {
  if (msg->data) topic_done_ = true;
}

std::string EpisodeJudge::over(tmrrt::sim::Simulation& sim) {
  std::string why;
  if (pipeline_done_)
    why = "pipeline done";
  else if (topic_done_)
    why = "done topic";
  if (!why.empty()) {
    if (done_time_ < 0.) done_time_ = sim.time();
    if (!sim.done()) {
      sim.markDone();
      ROS_INFO("the exploration stack reports done (%s) at t = %.1f s", why.c_str(), done_time_);
    }
    return why;
  }
  if (params_.stop_at_99 && sim.t99() >= 0. && sim.time() >= sim.t99() + params_.settle - 1e-9)
    return "99 % coverage";
  if (sim.capReached()) return "time limit";
  return "";
}

tmrrt::explore::EpisodeResult EpisodeJudge::finish(const tmrrt::sim::Simulation& sim,
                                                   const std::string& why, double wall_s) const {
  tmrrt::explore::EpisodeResult r;
  r.seed = seed_;
  r.metrics = sim.metrics();
  r.completed = r.metrics.t99 >= 0.;
  r.stuck = !r.completed && sim.capReached();
  r.done_s = sim.done() ? done_time_ : -1.;
  r.goals = goals_;
  r.aborted = r.metrics.goals_aborted + r.metrics.goals_rejected;
  r.timeouts = timeouts_;
  r.wall_s = wall_s;
  r.log.push_back("ended: " + why);
  ROS_INFO("episode over at t = %.1f s (%s): coverage %.4f, T_99 %.1f s, %zu goals, %.1f s wall",
           sim.time(), why.c_str(), r.metrics.coverage, r.metrics.t99, r.goals, r.wall_s);
  const auto write = [](const std::string& path, const std::string& text, const char* param) {
    if (path.empty()) return;
    try {
      tmrrt::cli::writeFileAtomically(path, text);
      ROS_INFO("wrote %s", path.c_str());
    } catch (const std::exception& e) {
      ROS_ERROR("could not write ~%s '%s': %s", param, path.c_str(), e.what());
    }
  };
  write(params_.result_file, tmrrt::explore::summaryJson(info_, {r}), "result_file");
  write(params_.coverage_file, tmrrt::explore::coverageCsv({r}), "coverage_file");
  return r;
}

}  // namespace tmrrt::plugins::sim
