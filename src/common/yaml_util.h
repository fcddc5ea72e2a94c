// YAML configuration helpers: every error names the file and the key.
//
//   YAML::Node root = LoadYamlFile("deploy/scenarios/default.yaml");
//   double d = YamlGet<double>(root, "distance_min_m", "default.yaml", 0.3);
//   RequireInRange(d, 0.05, 100.0, "default.yaml: distance_min_m");
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "common/error.h"

namespace verge {

// Loads and parses a YAML file. Throws InputError naming `path` (and the line
// of a syntax error) when it is missing, unreadable or not valid YAML.
YAML::Node LoadYamlFile(const std::string& path);
// Parses YAML text; `name` stands for the input in error messages.
YAML::Node ParseYaml(const std::string& text, const std::string& name);

// Rejects keys of map `node` not in `allowed` (catches typos in configuration).
void RejectUnknownKeys(const YAML::Node& node, const std::vector<std::string>& allowed, const std::string& where);

// Reads `key` of map `node` as T. Absent: `fallback` if given, else InputError.
// Present but of the wrong type: InputError naming "<where>: <key>".
template <typename T>
T YamlGet(const YAML::Node& node, const std::string& key, const std::string& where,
          std::optional<T> fallback = std::nullopt) {
  // operator[] of a scalar or sequence throws YAML::BadSubscript: say which input instead.
  if (node.IsDefined() && !node.IsMap() && !node.IsNull()) {
    throw InputError(where, "expected a mapping with key '" + key + "' (line " + std::to_string(node.Mark().line + 1) + ")");
  }
  const YAML::Node v = node[key];
  if (!v || v.IsNull()) {
    if (fallback) return *fallback;
    throw InputError(where, "missing required key '" + key + "'");
  }
  try {
    T out = v.as<T>();
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(out)) throw InputError(where, "'" + key + "' must be a finite number");
    }
    return out;
  } catch (const YAML::Exception&) {
    throw InputError(where, "'" + key + "' has the wrong type (line " + std::to_string(v.Mark().line + 1) + ")");
  }
}

// Throws InputError("<where>", "must be in [lo, hi], got v") unless lo <= v <= hi.
double RequireInRange(double v, double lo, double hi, const std::string& where);

// A path read from a configuration file: relative ones are taken from the
// file's folder `base_dir`; empty and absolute paths stay as they are.
std::string ResolvePath(const std::string& base_dir, const std::string& p);
// Optional key `key` of `node` as a list of paths (ResolvePath against
// `base_dir`); absent: empty. Not a list: InputError "<where>: '<key>' must be
// a list of files".
std::vector<std::string> YamlPathList(const YAML::Node& node, const std::string& key, const std::string& where,
                                      const std::string& base_dir);

}  // namespace verge
