// Parameters of the ROS wrappers, read from a node's private namespace with the same names as the
// YAML keys of the ROS-free configs.
//
// The whole namespace is fetched once as an XmlRpcValue and converted to a YAML::Node (toYaml), so
// a YAML loader of the cores (e.g. the assigner's ExplorationParams loader, which refuses unknown
// keys and out-of-range values) reads rosparam exactly as it reads a config file: names, defaults
// and validation are identical by construction. ParamReader reads the ROS-only keys
// (robot_namelist, frame names, ...) into plain structs and hands the rest on (remaining()).
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <ros/node_handle.h>
#include <xmlrpcpp/XmlRpcValue.h>
#include <yaml-cpp/yaml.h>

namespace tmrrt::plugins {

/// \brief A refused parameter; `name()` is the fully qualified parameter name.
class ParamError : public std::invalid_argument {
 public:
  ParamError(const std::string& name, const std::string& message);
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

/// XmlRpcValue -> YAML::Node: struct -> map, array -> sequence, bool/int/double/string -> scalar
/// (doubles with 17 significant digits; inf/nan as .inf/-.inf/.nan), an unset value -> null.
/// Throws ParamError naming `path` (and the element below it) for datetime and base64 values.
YAML::Node toYaml(const XmlRpc::XmlRpcValue& value, const std::string& path = "");

/// YAML::Node -> XmlRpcValue (the inverse, e.g. to put a config file on the parameter server).
/// Scalars become bool, int, double or string, in that order of preference. Throws ParamError
/// naming `path` for YAML values XmlRpc cannot hold (non-string map keys).
XmlRpc::XmlRpcValue toXmlRpc(const YAML::Node& node, const std::string& path = "");

/// The namespace of `nh` as a YAML map (an empty map when nothing is set under it). Throws
/// ParamError if the namespace itself holds a plain value instead of parameters.
YAML::Node readNamespace(const ros::NodeHandle& nh);

/// The leaf parameter names under `nh`'s namespace, relative to it ("rate", "group/key"), as
/// listed by ros::NodeHandle::getParamNames.
std::vector<std::string> paramNamesIn(const ros::NodeHandle& nh);

/// The names whose first component ("group" of "group/key") is not in `known`.
std::vector<std::string> unknownParams(const std::vector<std::string>& names,
                                       const std::vector<std::string>& known);

/// Logs one ROS_WARN per parameter of `nh`'s namespace that is not in `known` (a misspelt name
/// would otherwise be silently ignored) and returns their relative names.
std::vector<std::string> warnUnknownParams(const ros::NodeHandle& nh,
                                           const std::vector<std::string>& known);

/// \brief Reads typed values out of a YAML map of parameters into plain struct fields; every error
/// names the fully qualified parameter. Absent keys keep the field's default.
class ParamReader {
 public:
  /// `params` must be a map or null; `ns` is the namespace used in error messages, e.g.
  /// "/assigner".
  ParamReader(YAML::Node params, std::string ns);

  /// Reads `key` into `value` if present. Returns whether it was present. Throws ParamError on a
  /// value of the wrong type.
  template <typename T>
  bool get(const std::string& key, T& value) {
    return get(key, value, [](const T&) { return std::string(); });
  }
  /// As above, then `check(value)` returns "" when the value is valid or else the reason, thrown
  /// as a ParamError. The check also runs on the default when the key is absent.
  template <typename T, typename Check>
  bool get(const std::string& key, T& value, Check check) {
    consumed_.push_back(key);
    const YAML::Node node = params_[key];
    const bool present = node.IsDefined() && !node.IsNull();
    if (present) {
      try {
        value = node.as<T>();
      } catch (const YAML::Exception&) {
        throw ParamError(qualified(key), "has the wrong type (value " + dump(node) + ")");
      }
    }
    const std::string why = check(value);
    if (!why.empty()) throw ParamError(qualified(key), why);
    return present;
  }

  /// A list of names: a sequence of strings, or one string separated by commas and/or spaces (the
  /// reference's `robot_namelist: "robot_1,robot_2"`). Empty items are dropped.
  bool getNameList(const std::string& key, std::vector<std::string>& value);

  /// Keys asked for so far (present or not).
  const std::vector<std::string>& consumed() const { return consumed_; }
  /// A copy of the parameters whose top-level key was never asked for.
  YAML::Node remaining() const;
  std::string qualified(const std::string& key) const;

 private:
  static std::string dump(const YAML::Node& node);

  YAML::Node params_;
  std::string ns_;
  std::vector<std::string> consumed_;
};

}  // namespace tmrrt::plugins
