#include "tmrrt/cli/yaml_keys.h"

#include <map>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace tmrrt::cli {
namespace {

/// Line of a node in the text it was parsed from (yaml-cpp counts from 0).
int lineOf(const YAML::Node& n) {
  return n.Mark().line + 1;
}

std::optional<DuplicateKey> findIn(const YAML::Node& node, const std::string& prefix) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      if (auto d = findIn(node[i], prefix + "[" + std::to_string(i) + "]")) return d;
    return std::nullopt;
  }
  if (!node.IsMap()) return std::nullopt;
  std::map<std::string, int> lines;  // key -> line of its first occurrence
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
    const std::string dotted = prefix.empty() ? key : prefix + "." + key;
    const auto [it, fresh] = lines.emplace(key, lineOf(kv.first));
    if (!fresh) return DuplicateKey{dotted, it->second, lineOf(kv.first)};
    if (auto d = findIn(kv.second, dotted)) return d;
  }
  return std::nullopt;
}

}  // namespace

std::optional<DuplicateKey> findDuplicateKey(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(std::string("not valid YAML: ") + e.what());
  }
  return findIn(root, "");
}

std::string describe(const DuplicateKey& d) {
  return "given twice, on line " + std::to_string(d.first_line) + " and on line " +
         std::to_string(d.second_line);
}

}  // namespace tmrrt::cli
