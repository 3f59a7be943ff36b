// Duplicate keys in YAML configuration files. yaml-cpp keeps both entries of a key given twice and
// lookups read the first, so a second value would be silently ignored (or defeat an override):
// the configuration readers refuse them with this check.
#pragma once

#include <optional>
#include <string>

namespace tmrrt::cli {

/// \brief A key given twice in one mapping.
struct DuplicateKey {
  std::string key;                    ///< dotted path ("tmrrt.rp_dist", "starts[0].x")
  int first_line{0}, second_line{0};  ///< 1-based lines in the text
};

/// The first key given twice in a mapping of the YAML `text`, if any. Throws std::invalid_argument
/// when `text` is not valid YAML.
std::optional<DuplicateKey> findDuplicateKey(const std::string& text);

/// "given twice, on line 3 and on line 7".
std::string describe(const DuplicateKey& d);

}  // namespace tmrrt::cli
