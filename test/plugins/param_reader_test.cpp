// XmlRpc <-> YAML conversion and ParamReader (no ROS master needed).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "tmrrt/plugins/param_reader.h"
#include "tmrrt/plugins/ros_robot_interface.h"

namespace tp = tmrrt::plugins;
using XmlRpc::XmlRpcValue;

namespace {

/// The private namespace as rosparam would hold it after loading a config.
XmlRpcValue sample() {
  XmlRpcValue v;
  v["strategy"] = std::string("tmrrt");
  v["cycle_rate"] = 20.0;
  v["info_radius"] = 0.1;
  v["count"] = 3;
  v["flag"] = true;
  v["tmrrt"]["rp_dist"] = 18;
  v["tmrrt"]["h_gain"] = 1.0 / 3.0;
  v["names"][0] = std::string("robot_1");
  v["names"][1] = std::string("robot_2");
  return v;
}

std::string paramName(const std::function<void()>& f) {
  try {
    f();
  } catch (const tp::ParamError& e) {
    return e.name();
  }
  return "<no error>";
}

}  // namespace

TEST(XmlRpcToYaml, ConvertsEveryType) {
  const YAML::Node n = tp::toYaml(sample(), "/assigner");
  ASSERT_TRUE(n.IsMap());
  EXPECT_EQ(n["strategy"].as<std::string>(), "tmrrt");
  EXPECT_EQ(n["cycle_rate"].as<double>(), 20.0);
  EXPECT_EQ(n["info_radius"].as<double>(), 0.1);  // exact round trip
  EXPECT_EQ(n["count"].as<int>(), 3);
  EXPECT_TRUE(n["flag"].as<bool>());
  EXPECT_EQ(n["tmrrt"]["rp_dist"].as<double>(), 18.);
  EXPECT_EQ(n["tmrrt"]["h_gain"].as<double>(), 1.0 / 3.0);
  ASSERT_TRUE(n["names"].IsSequence());
  EXPECT_EQ(n["names"][1].as<std::string>(), "robot_2");
  // A double stays a double: "20.0", not "20".
  EXPECT_THROW(n["cycle_rate"].as<int>(), YAML::Exception);
}

TEST(XmlRpcToYaml, NonFiniteDoublesSurvive) {
  XmlRpcValue v;
  v["a"] = std::numeric_limits<double>::infinity();
  v["b"] = -std::numeric_limits<double>::infinity();
  v["c"] = std::numeric_limits<double>::quiet_NaN();
  const YAML::Node n = tp::toYaml(v);
  EXPECT_EQ(n["a"].as<double>(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(n["b"].as<double>(), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(n["c"].as<double>()));
}

TEST(XmlRpcToYaml, EmittedTextParsesBackToTheSameValues) {
  // What a YAML-string loader (the assigner's paramsFromYamlString) would receive.
  const YAML::Node n = YAML::Load(YAML::Dump(tp::toYaml(sample())));
  EXPECT_EQ(n["info_radius"].as<double>(), 0.1);
  EXPECT_EQ(n["tmrrt"]["h_gain"].as<double>(), 1.0 / 3.0);
  EXPECT_EQ(n["strategy"].as<std::string>(), "tmrrt");
}

TEST(XmlRpcToYaml, UnsetIsNullAndBinaryIsRefusedWithItsPath) {
  EXPECT_TRUE(tp::toYaml(XmlRpcValue()).IsNull());
  XmlRpcValue v;
  v["group"]["blob"] = XmlRpcValue(static_cast<void*>(const_cast<char*>("ab")), 2);
  EXPECT_EQ(paramName([&] { tp::toYaml(v, "/ns"); }), "/ns/group/blob");
  struct tm t {};
  XmlRpcValue d;
  d["list"][0] = XmlRpcValue(&t);
  EXPECT_EQ(paramName([&] { tp::toYaml(d, "/ns"); }), "/ns/list[0]");
}

TEST(YamlToXmlRpc, RoundTrip) {
  const XmlRpcValue v = sample();
  const XmlRpcValue back = tp::toXmlRpc(tp::toYaml(v));
  EXPECT_EQ(back, v);
  const XmlRpcValue q = tp::toXmlRpc(YAML::Load("{s: '3', i: 3, d: 3.5, b: true, n: ~}"));
  EXPECT_EQ(q["s"].getType(), XmlRpcValue::TypeString);
  EXPECT_EQ(q["i"].getType(), XmlRpcValue::TypeInt);
  EXPECT_EQ(q["d"].getType(), XmlRpcValue::TypeDouble);
  EXPECT_EQ(q["b"].getType(), XmlRpcValue::TypeBoolean);
  EXPECT_EQ(q["n"].getType(), XmlRpcValue::TypeInvalid);
}

TEST(ParamReader, ReadsTypedValuesKeepsDefaultsAndNamesErrors) {
  tp::ParamReader r(tp::toYaml(sample()), "/assigner/");
  double rate = 1.;
  int count = 0;
  double absent = 7.;
  bool flag = false;
  EXPECT_TRUE(r.get("cycle_rate", rate));
  EXPECT_TRUE(r.get("count", count));
  EXPECT_TRUE(r.get("flag", flag));
  EXPECT_FALSE(r.get("absent", absent));
  EXPECT_EQ(rate, 20.);
  EXPECT_EQ(count, 3);
  EXPECT_TRUE(flag);
  EXPECT_EQ(absent, 7.);
  int wrong = 0;
  EXPECT_EQ(paramName([&] { r.get("strategy", wrong); }), "/assigner/strategy");
  EXPECT_EQ(paramName([&] {
              r.get("cycle_rate", rate,
                    [](const double& v) { return v > 10. ? "must be <= 10 [Hz]" : ""; });
            }),
            "/assigner/cycle_rate");
  // The check also runs on a default.
  EXPECT_EQ(paramName([&] { r.get("absent", absent, [](const double&) { return "always bad"; }); }),
            "/assigner/absent");
}

TEST(ParamReader, RemainingHoldsWhatWasNotRead) {
  tp::ParamReader r(tp::toYaml(sample()), "/a");
  std::vector<std::string> names;
  double d;
  r.getNameList("names", names);
  r.get("cycle_rate", d);
  const YAML::Node rest = r.remaining();
  EXPECT_FALSE(rest["names"].IsDefined());
  EXPECT_FALSE(rest["cycle_rate"].IsDefined());
  EXPECT_EQ(rest["tmrrt"]["rp_dist"].as<double>(), 18.);
  EXPECT_EQ(rest.size(), 5u);  // 7 keys, 2 read
}

TEST(ParamReader, NameListFromSequenceOrString) {
  auto read = [](const std::string& yaml) {
    tp::ParamReader r(YAML::Load(yaml), "/a");
    std::vector<std::string> v;
    r.getNameList("robot_namelist", v);
    return v;
  };
  const std::vector<std::string> two{"robot_1", "robot_2"};
  EXPECT_EQ(read("{robot_namelist: [robot_1, /robot_2]}"), two);
  EXPECT_EQ(read("{robot_namelist: 'robot_1,robot_2'}"), two);
  EXPECT_EQ(read("{robot_namelist: ' /robot_1 , robot_2,'}"), two);
  EXPECT_EQ(read("{robot_namelist: robot_1 robot_2}"), two);
  EXPECT_EQ(paramName([&] { read("{robot_namelist: {a: 1}}"); }), "/a/robot_namelist");
}

TEST(UnknownParams, FirstComponentDecides) {
  const auto u = tp::unknownParams({"rate", "tmrrt/rp_dist", "rat", "tmrr/x"}, {"rate", "tmrrt"});
  EXPECT_EQ(u, (std::vector<std::string>{"rat", "tmrr/x"}));
}

TEST(RosRobotInterfaceParams, ValidatesWithNames) {
  auto read = [](const std::string& yaml) {
    tp::ParamReader r(YAML::Load(yaml), "/explore");
    return tp::RosRobotInterfaceParams::read(r);
  };
  const auto p = read("{robot_namelist: 'robot_1,robot_2', map_occupied_threshold: 80}");
  EXPECT_EQ(p.robot_namelist.size(), 2u);
  EXPECT_EQ(p.map_occupied_threshold, 80);
  EXPECT_EQ(tp::RosRobotInterfaceParams::expand(p.robot_map_topic, "robot_2"), "/robot_2/map");
  EXPECT_EQ(tp::RosRobotInterfaceParams::expand("{robot}/{robot}", "r"), "r/r");
  EXPECT_EQ(paramName([&] { read("{}"); }), "/explore/robot_namelist");
  EXPECT_EQ(paramName([&] { read("{robot_namelist: 'a,a'}"); }), "/explore/robot_namelist");
  EXPECT_EQ(paramName([&] { read("{robot_namelist: '1robot'}"); }), "/explore/robot_namelist");
  EXPECT_EQ(paramName([&] { read("{robot_namelist: 'a,b', robot_map_topic: /map}"); }),
            "/explore/robot_map_topic");
  EXPECT_NO_THROW(read("{robot_namelist: 'a', robot_map_topic: /map}"));  // one robot: fine
  EXPECT_EQ(paramName([&] { read("{robot_namelist: a, map_free_threshold: 70}"); }),
            "/explore/map_free_threshold");
  EXPECT_EQ(paramName([&] { read("{robot_namelist: a, navigator_warn_period: -1}"); }),
            "/explore/navigator_warn_period");
  EXPECT_EQ(paramName([&] { read("{robot_namelist: a, check_goal_in_map: maybe}"); }),
            "/explore/check_goal_in_map");
}
