#include "tmrrt/plugins/param_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <ros/console.h>
#include <ros/param.h>

namespace tmrrt::plugins {

namespace {

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "/" + key;
}

/// Shortest of %.15g / %.17g that reads back to the same double.
std::string formatDouble(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  if (std::strtod(buf, nullptr) != v) std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s(buf);
  // Keep it a float for YAML readers that care ("2" would read back as an int).
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

template <typename T>
bool tryAs(const YAML::Node& node, T& out) {
  try {
    out = node.as<T>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

}  // namespace

ParamError::ParamError(const std::string& name, const std::string& message)
    : std::invalid_argument("parameter '" + name + "' " + message), name_(name) {}

YAML::Node toYaml(const XmlRpc::XmlRpcValue& value, const std::string& path) {
  using V = XmlRpc::XmlRpcValue;
  switch (value.getType()) {
    case V::TypeInvalid:
      return YAML::Node(YAML::NodeType::Null);
    case V::TypeBoolean:
      return YAML::Node(static_cast<const bool&>(value) ? "true" : "false");
    case V::TypeInt:
      return YAML::Node(std::to_string(static_cast<const int&>(value)));
    case V::TypeDouble:
      return YAML::Node(formatDouble(static_cast<const double&>(value)));
    case V::TypeString: {
      YAML::Node n(static_cast<const std::string&>(value));
      return n;
    }
    case V::TypeArray: {
      YAML::Node n(YAML::NodeType::Sequence);
      for (int i = 0; i < value.size(); ++i)
        n.push_back(toYaml(value[i], path + "[" + std::to_string(i) + "]"));
      return n;
    }
    case V::TypeStruct: {
      YAML::Node n(YAML::NodeType::Map);
      for (auto it = value.begin(); it != value.end(); ++it)
        n[it->first] = toYaml(it->second, join(path, it->first));
      return n;
    }
    case V::TypeDateTime:
      throw ParamError(path, "is a date/time, which no config reads");
    case V::TypeBase64:
      throw ParamError(path, "is binary (base64) data, which no config reads");
  }
  throw ParamError(path, "has an unknown XmlRpc type");
}

XmlRpc::XmlRpcValue toXmlRpc(const YAML::Node& node, const std::string& path) {
  XmlRpc::XmlRpcValue out;
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return out;
    case YAML::NodeType::Sequence:
      out.setSize(static_cast<int>(node.size()));
      for (std::size_t i = 0; i < node.size(); ++i)
        out[static_cast<int>(i)] = toXmlRpc(node[i], path + "[" + std::to_string(i) + "]");
      return out;
    case YAML::NodeType::Map:
      out.begin();  // make it an (empty) struct
      for (auto it = node.begin(); it != node.end(); ++it) {
        std::string key;
        if (!it->first.IsScalar() || !tryAs(it->first, key))
          throw ParamError(path, "has a map key that is not a string");
        out[key] = toXmlRpc(it->second, join(path, key));
      }
      return out;
    case YAML::NodeType::Scalar: {
      const std::string s = node.Scalar();
      if (node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str") return XmlRpc::XmlRpcValue(s);
      int i;
      double d;
      bool b;
      if (tryAs(node, i)) return XmlRpc::XmlRpcValue(i);
      if (tryAs(node, d)) return XmlRpc::XmlRpcValue(d);
      if (tryAs(node, b)) return XmlRpc::XmlRpcValue(b);
      return XmlRpc::XmlRpcValue(s);
    }
  }
  return out;
}

YAML::Node readNamespace(const ros::NodeHandle& nh) {
  XmlRpc::XmlRpcValue v;
  if (!ros::param::get(nh.getNamespace(), v)) return YAML::Node(YAML::NodeType::Map);
  if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    throw ParamError(nh.getNamespace(), "is a plain value; expected a namespace of parameters");
  return toYaml(v, nh.getNamespace());
}

std::vector<std::string> paramNamesIn(const ros::NodeHandle& nh) {
  std::vector<std::string> all, out;
  if (!nh.getParamNames(all)) return out;
  std::string prefix = nh.getNamespace();
  if (prefix.empty() || prefix.back() != '/') prefix += '/';
  for (const auto& name : all)
    if (name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0)
      out.push_back(name.substr(prefix.size()));
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> unknownParams(const std::vector<std::string>& names,
                                       const std::vector<std::string>& known) {
  std::vector<std::string> out;
  for (const auto& name : names) {
    const std::string head = name.substr(0, name.find('/'));
    if (std::find(known.begin(), known.end(), head) == known.end()) out.push_back(name);
  }
  return out;
}

std::vector<std::string> warnUnknownParams(const ros::NodeHandle& nh,
                                           const std::vector<std::string>& known) {
  const auto unknown = unknownParams(paramNamesIn(nh), known);
  for (const auto& name : unknown)
    ROS_WARN("unknown parameter '%s/%s' is ignored (misspelt? see doc/ros.md for the names)",
             nh.getNamespace().c_str(), name.c_str());
  return unknown;
}

ParamReader::ParamReader(YAML::Node params, std::string ns)
    : params_(std::move(params)), ns_(std::move(ns)) {
  while (!ns_.empty() && ns_.back() == '/') ns_.pop_back();
  if (!params_.IsDefined() || params_.IsNull()) params_ = YAML::Node(YAML::NodeType::Map);
  if (!params_.IsMap()) throw ParamError(ns_, "is not a map of parameters");
}

bool ParamReader::getNameList(const std::string& key, std::vector<std::string>& value) {
  consumed_.push_back(key);
  const YAML::Node node = params_[key];
  if (!node.IsDefined() || node.IsNull()) return false;
  std::vector<std::string> items;
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      if (!node[i].IsScalar())
        throw ParamError(qualified(key), "element " + std::to_string(i) + " is not a name");
      items.push_back(node[i].Scalar());
    }
  } else if (node.IsScalar()) {
    std::string item;
    for (char c : node.Scalar() + ",") {
      if (c == ',' || c == ' ' || c == '\t' || c == '\n') {
        items.push_back(item);
        item.clear();
      } else {
        item += c;
      }
    }
  } else {
    throw ParamError(qualified(key), "must be a list of names or a comma-separated string");
  }
  value.clear();
  for (auto& s : items) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '/')) s.erase(s.begin());
    while (!s.empty() && s.back() == ' ') s.pop_back();
    if (!s.empty()) value.push_back(s);
  }
  return true;
}

YAML::Node ParamReader::remaining() const {
  YAML::Node out(YAML::NodeType::Map);
  for (auto it = params_.begin(); it != params_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(consumed_.begin(), consumed_.end(), key) == consumed_.end())
      out[key] = YAML::Clone(it->second);
  }
  return out;
}

std::string ParamReader::qualified(const std::string& key) const {
  return join(ns_, key);
}

std::string ParamReader::dump(const YAML::Node& node) {
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << node;
  return e.c_str();
}

}  // namespace tmrrt::plugins
