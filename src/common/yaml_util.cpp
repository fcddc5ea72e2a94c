#include "common/yaml_util.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "common/atomic_file.h"

namespace verge {

YAML::Node ParseYaml(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(name, "not valid YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(name, std::string("not valid YAML: ") + e.what());
  }
}

YAML::Node LoadYamlFile(const std::string& path) { return ParseYaml(ReadFile(path), path); }

void RejectUnknownKeys(const YAML::Node& node, const std::vector<std::string>& allowed, const std::string& where) {
  if (!node) return;
  if (!node.IsMap()) throw InputError(where, "expected a mapping");
  for (const auto& kv : node) {
    // A sequence or mapping used as a key ("? [a]: 1") has no string form.
    if (!kv.first.IsScalar()) {
      throw InputError(where, "a key is not a scalar (line " + std::to_string(kv.first.Mark().line + 1) + ")");
    }
    const std::string key = kv.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(where, "unknown key '" + key + "' (known: " + list + ")");
    }
  }
}

double RequireInRange(double v, double lo, double hi, const std::string& where) {
  if (!(v >= lo && v <= hi)) {
    throw InputError(where, "must be in [" + fmt::format("{:g}", lo) + ", " + fmt::format("{:g}", hi) +
                                "], got " + fmt::format("{:g}", v));
  }
  return v;
}

std::string ResolvePath(const std::string& base_dir, const std::string& p) {
  if (p.empty() || std::filesystem::path(p).is_absolute()) return p;
  return (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

std::vector<std::string> YamlPathList(const YAML::Node& node, const std::string& key, const std::string& where,
                                      const std::string& base_dir) {
  std::vector<std::string> out;
  const YAML::Node list = node[key];
  if (!list || list.IsNull()) return out;
  if (!list.IsSequence()) throw InputError(where, "'" + key + "' must be a list of files");
  for (const auto& item : list) {
    if (!item.IsScalar() || item.Scalar().empty()) {
      throw InputError(where, "'" + key + "' must be a list of files (line " + std::to_string(item.Mark().line + 1) + ")");
    }
    out.push_back(ResolvePath(base_dir, item.Scalar()));
  }
  return out;
}

}  // namespace verge
