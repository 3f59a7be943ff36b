// End-to-end checks of tmrrt_sim_node + the Assigner nodelet through ROS, configured by private
// parameters of this test node:
//   ~check = complete           the exploration ends (pipeline done or the sim's time limit) with
//                               coverage >= ~min_coverage and T_99 <= ~time_limit, and the result
//                               file (tmrrt_explore's summary.json format) says the same;
//                               with ~placements (e.g. "reference,estimated,estimated") each
//                               robot ends in the merged map with that pose source
//   ~check = judged             an exploration stack other than the pipeline: the simulator alone
//                               ends the episode and writes ~result_file and ~coverage_file;
//                               coverage >= ~min_coverage, T_99 <= ~time_limit, at least
//                               ~min_goals goals counted at the action servers, a coverage curve
//   ~check = missing_move_base  robot ~missing has no action server: it is reported by name, the
//                               pipeline marks it lost, and the other robots keep exploring
//   ~check = map_rate           /a/map and /b/map arrive at ~rate_a and ~rate_b [Hz, sim time]
//   ~check = bad_map            grids of resolution ~bad_resolution [m] are published on
//                               ~bad_topic all along: each is refused (logged with the topic and
//                               the field), and every robot keeps exploring
// Figures come from the simulator's ~metrics topic (EpisodeMetrics JSON).
#include <chrono>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <std_msgs/String.h>
#include <yaml-cpp/yaml.h>

namespace {

struct Observed {
  std::mutex m;
  YAML::Node metrics, status;
  std::vector<std::string> logs;
};

bool spinUntil(const std::function<bool()>& done, double wall_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(wall_s);
  while (std::chrono::steady_clock::now() < end && ros::ok()) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return done();
}

double num(const YAML::Node& n, const char* key) {
  return n && n[key] && !n[key].IsNull() ? n[key].as<double>() : -1.;
}

class SimExploration : public ::testing::Test {
 protected:
  void SetUp() override {
    metrics_sub_ = nh_.subscribe<std_msgs::String>("/tmrrt_sim/metrics", 10,
                                                   [this](const std_msgs::String::ConstPtr& s) {
                                                     std::lock_guard<std::mutex> lock(o_.m);
                                                     o_.metrics = YAML::Load(s->data);
                                                   });
    status_sub_ = nh_.subscribe<std_msgs::String>("/exploration_status", 10,
                                                  [this](const std_msgs::String::ConstPtr& s) {
                                                    std::lock_guard<std::mutex> lock(o_.m);
                                                    o_.status = YAML::Load(s->data);
                                                  });
    log_sub_ = nh_.subscribe<rosgraph_msgs::Log>("/rosout", 1000,
                                                 [this](const rosgraph_msgs::Log::ConstPtr& l) {
                                                   std::lock_guard<std::mutex> lock(o_.m);
                                                   o_.logs.push_back(l->name + ": " + l->msg);
                                                 });
  }
  YAML::Node metrics() {
    std::lock_guard<std::mutex> lock(o_.m);
    return YAML::Clone(o_.metrics);
  }
  YAML::Node status() {
    std::lock_guard<std::mutex> lock(o_.m);
    return YAML::Clone(o_.status);
  }
  bool logged(const std::vector<std::string>& parts) {
    std::lock_guard<std::mutex> lock(o_.m);
    for (const auto& l : o_.logs) {
      bool all = true;
      for (const auto& p : parts) all = all && l.find(p) != std::string::npos;
      if (all) return true;
    }
    return false;
  }

  ros::NodeHandle nh_, pnh_{"~"};
  Observed o_;
  ros::Subscriber metrics_sub_, status_sub_, log_sub_;
};

TEST_F(SimExploration, Run) {
  std::string check;
  ASSERT_TRUE(pnh_.getParam("check", check));
  const double wall_limit = pnh_.param("wall_limit", 240.);

  if (check == "complete") {
    const double min_coverage = pnh_.param("min_coverage", 0.99);
    const double time_limit = pnh_.param("time_limit", 600.);
    const std::string result_file = pnh_.param<std::string>("result_file", "");
    // The sim node writes the result file when the episode is over (done or time limit).
    const bool over = spinUntil(
        [&] {
          const auto s = status();
          const auto m = metrics();
          return (s && s["done"] && s["done"].as<bool>() && num(m, "done_time") >= 0.) ||
                 num(m, "time") >= time_limit;
        },
        wall_limit);
    ASSERT_TRUE(over) << "neither done nor at the time limit after " << wall_limit << " s wall";
    spinUntil([&] { return std::ifstream(result_file).good(); }, 10.);
    const auto m = metrics();
    ASSERT_TRUE(m) << "no metrics from tmrrt_sim";
    std::cout << "metrics at the end: " << m << "\n";
    RecordProperty("coverage", std::to_string(num(m, "coverage")));
    RecordProperty("t99", std::to_string(num(m, "t99")));
    RecordProperty("end_time", std::to_string(num(m, "time")));
    EXPECT_GE(num(m, "coverage"), min_coverage);
    EXPECT_GE(num(m, "t99"), 0.) << "T_99 not reached";
    EXPECT_LE(num(m, "t99"), time_limit);
    std::ifstream in(result_file);
    ASSERT_TRUE(in.good()) << "no result file " << result_file;
    const YAML::Node r = YAML::LoadFile(result_file);
    ASSERT_TRUE(r["runs"] && r["runs"].size() == 1u);
    EXPECT_EQ(r["map"].as<std::string>(), "map_a");
    EXPECT_EQ(r["robots"].as<int>(), 3);
    EXPECT_NEAR(r["runs"][0]["coverage"].as<double>(), num(m, "coverage"), 1e-6);
    EXPECT_TRUE(r["summary"]) << "not the summary.json format";
    // ~placements: the expected source of each robot's map frame, e.g. "reference,estimated,...";
    // each must also be in the merged map at the end.
    const std::string expected = pnh_.param<std::string>("placements", "");
    if (!expected.empty()) {
      const auto s = status();
      ASSERT_TRUE(s && s["placements"]) << "no placements in the status: " << s;
      std::string sources;
      for (const auto& p : s["placements"]) {
        sources += (sources.empty() ? "" : ",") + p["source"].as<std::string>();
        EXPECT_TRUE(p["merged"].as<bool>()) << p;
      }
      EXPECT_EQ(sources, expected) << s;
    }
  } else if (check == "judged") {
    const double min_coverage = pnh_.param("min_coverage", 0.99);
    const double time_limit = pnh_.param("time_limit", 600.);
    const int min_goals = pnh_.param("min_goals", 3);
    const std::string result_file = pnh_.param<std::string>("result_file", "");
    const std::string coverage_file = pnh_.param<std::string>("coverage_file", "");
    // A file left by an earlier run is not this episode's (the episode takes minutes to end).
    std::remove(result_file.c_str());
    std::remove(coverage_file.c_str());
    ASSERT_TRUE(spinUntil([&] { return std::ifstream(result_file).good(); }, wall_limit))
        << "no result file " << result_file << " after " << wall_limit << " s wall; metrics "
        << metrics();
    const YAML::Node doc = YAML::LoadFile(result_file);
    ASSERT_TRUE(doc["runs"] && doc["runs"].size() == 1u && doc["summary"]) << doc;
    const YAML::Node r = doc["runs"][0];
    std::cout << "judged run: " << r << "\n";
    RecordProperty("coverage", std::to_string(r["coverage"].as<double>()));
    RecordProperty("t99", r["t99_s"].IsNull() ? "-1" : r["t99_s"].as<std::string>());
    RecordProperty("goals", r["goals"].as<std::string>());
    EXPECT_EQ(doc["map"].as<std::string>(), "map_a");
    EXPECT_GE(r["coverage"].as<double>(), min_coverage);
    ASSERT_FALSE(r["t99_s"].IsNull()) << "T_99 not reached";
    EXPECT_LE(r["t99_s"].as<double>(), time_limit);
    EXPECT_FALSE(r["t90_s"].IsNull());
    EXPECT_GE(r["goals"].as<int>(), min_goals) << "goals not counted at the action servers";
    EXPECT_GT(r["total_distance_m"].as<double>(), 1.);
    std::ifstream curve(coverage_file);
    ASSERT_TRUE(curve.good()) << "no coverage file " << coverage_file;
    std::string line;
    int rows = -1;  // the header
    while (std::getline(curve, line)) ++rows;
    EXPECT_GE(rows, static_cast<int>(r["t99_s"].as<double>()))
        << "a coverage curve sampled every simulated second";
  } else if (check == "missing_move_base") {
    const std::string missing = pnh_.param<std::string>("missing", "robot_2");
    const double explore_s = pnh_.param("explore_s", 60.);
    EXPECT_TRUE(spinUntil(
        [&] {
          return logged({missing, "move_base", "not connected"});
        },
        wall_limit))
        << "no per-robot report of the missing move_base";
    EXPECT_TRUE(spinUntil(
        [&] {
          const auto s = status();
          if (!s || !s["lost"]) return false;
          for (const auto& r : s["lost"])
            if (r.as<std::string>() == missing) return true;
          return false;
        },
        30.))
        << missing << " not marked lost by the pipeline";
    ASSERT_TRUE(spinUntil([&] { return num(metrics(), "time") >= explore_s; }, wall_limit));
    const auto m = metrics();
    std::cout << "metrics: " << m << "\n";
    RecordProperty("coverage", std::to_string(num(m, "coverage")));
    RecordProperty("goals_sent", std::to_string(num(m, "goals_sent")));
    {
      std::ostringstream d;
      d << m["distance"];
      RecordProperty("distance", d.str());
    }
    // The others explore: goals reached and their own coverage grows; the missing one stays put.
    EXPECT_GE(num(m, "goals_sent"), 4.);
    const auto rc = m["robot_coverage"];
    const auto dist = m["distance"];
    ASSERT_TRUE(rc && dist && rc.size() == 3u && dist.size() == 3u);
    const int k = missing.back() - '1';
    for (int i = 0; i < 3; ++i) {
      if (i == k) {
        EXPECT_LT(dist[i].as<double>(), 0.05) << "the robot without move_base moved";
      } else {
        EXPECT_GT(dist[i].as<double>(), 2.0) << "robot_" << i + 1 << " did not explore";
      }
    }
    EXPECT_GT(num(m, "coverage"), 0.3);
  } else if (check == "bad_map") {
    const std::string topic = pnh_.param<std::string>("bad_topic", "/robot_2/map");
    const double explore_s = pnh_.param("explore_s", 60.);
    const double bad_resolution = pnh_.param("bad_resolution", 1e-9);
    auto bad_pub = nh_.advertise<nav_msgs::OccupancyGrid>(topic, 1);
    nav_msgs::OccupancyGrid bad;
    bad.header.frame_id = topic.substr(1, topic.rfind('/'));  // "robot_2/"
    bad.header.frame_id += "map";
    bad.info.width = 100;
    bad.info.height = 100;
    bad.info.resolution = static_cast<float>(bad_resolution);
    bad.info.origin.orientation.w = 1.;
    bad.data.assign(100 * 100, 0);
    // Between the simulator's maps (1 Hz simulated), a bad one every 0.1 s of wall time.
    ros::WallTimer spam =
        nh_.createWallTimer(ros::WallDuration(0.1), [&](const ros::WallTimerEvent&) {
          bad.header.stamp = ros::Time::now();
          bad_pub.publish(bad);
        });
    EXPECT_TRUE(spinUntil(
        [&] {
          return logged({topic, "info.resolution", "map refused"});
        },
        wall_limit))
        << "no report of the refused map on " << topic;
    ASSERT_TRUE(spinUntil([&] { return num(metrics(), "time") >= explore_s; }, wall_limit));
    spam.stop();
    const auto m = metrics();
    std::cout << "metrics: " << m << "\n";
    EXPECT_FALSE(logged({"cycle failed"})) << "a pipeline cycle failed on the bad map";
    EXPECT_GE(num(m, "goals_sent"), 4.);
    const auto dist = m["distance"];
    ASSERT_TRUE(dist && dist.size() == 3u);
    for (int i = 0; i < 3; ++i)
      EXPECT_GT(dist[i].as<double>(), 2.0) << "robot_" << i + 1 << " did not explore";
    EXPECT_GT(num(m, "coverage"), 0.3);
  } else if (check == "map_rate") {
    // Counts merged maps per simulated second from two pipelines differing in pipeline.merge_rate.
    const double rate_a = pnh_.param("rate_a", 1.), rate_b = pnh_.param("rate_b", 4.);
    const double window = pnh_.param("window_s", 10.);
    std::mutex mm;
    std::vector<double> a, b;
    auto sa = nh_.subscribe<nav_msgs::OccupancyGrid>(
        "/a/map", 100, [&](const nav_msgs::OccupancyGrid::ConstPtr& g) {
          std::lock_guard<std::mutex> lock(mm);
          a.push_back(g->header.stamp.toSec());
        });
    auto sb = nh_.subscribe<nav_msgs::OccupancyGrid>(
        "/b/map", 100, [&](const nav_msgs::OccupancyGrid::ConstPtr& g) {
          std::lock_guard<std::mutex> lock(mm);
          b.push_back(g->header.stamp.toSec());
        });
    auto span = [&](const std::vector<double>& v) {
      return v.size() < 2 ? 0. : v.back() - v.front();
    };
    ASSERT_TRUE(spinUntil(
        [&] {
          std::lock_guard<std::mutex> lock(mm);
          return span(a) >= window && span(b) >= window;
        },
        wall_limit))
        << "maps: /a " << a.size() << ", /b " << b.size();
    std::lock_guard<std::mutex> lock(mm);
    const double ra = (a.size() - 1) / span(a), rb = (b.size() - 1) / span(b);
    std::cout << "merged map rate: /a " << ra << " Hz, /b " << rb << " Hz (sim time)\n";
    RecordProperty("rate_a_hz", std::to_string(ra));
    RecordProperty("rate_b_hz", std::to_string(rb));
    EXPECT_NEAR(ra, rate_a, 0.2 * rate_a);
    EXPECT_NEAR(rb, rate_b, 0.2 * rate_b);
  } else {
    FAIL() << "unknown ~check '" << check << "'";
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_exploration");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
