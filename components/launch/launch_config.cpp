#include "launch_config.h"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <regex>
#include <set>

#include "common/data_dir.h"
#include "common/error.h"
#include "common/yaml_util.h"

extern char** environ;

namespace verge::launch {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> OwnEnvironment() {
  std::map<std::string, std::string> env;
  for (char** e = environ; e && *e; ++e) {
    std::string entry(*e);
    const auto eq = entry.find('=');
    if (eq != std::string::npos) env[entry.substr(0, eq)] = entry.substr(eq + 1);
  }
  return env;
}

std::string Absolute(const std::string& path, const std::string& base_dir) {
  fs::path p(path);
  if (p.is_relative()) p = fs::path(base_dir) / p;
  return p.lexically_normal().string();
}

// A scalar string at `key` (expanded), or `fallback` when absent.
std::string GetString(const YAML::Node& node, const std::string& key, const std::string& where,
                      const std::map<std::string, std::string>& vars, std::optional<std::string> fallback) {
  const YAML::Node v = node[key];
  if (v && !v.IsNull() && !v.IsScalar()) throw InputError(where + ": " + key, "must be a string");
  return Expand(YamlGet<std::string>(node, key, where, fallback), vars, where + ": " + key);
}

std::vector<std::string> GetStringList(const YAML::Node& node, const std::string& key, const std::string& where,
                                       const std::map<std::string, std::string>& vars) {
  std::vector<std::string> out;
  const YAML::Node v = node[key];
  if (!v || v.IsNull()) return out;
  if (v.IsScalar()) {  // a single value is a list of one
    out.push_back(Expand(v.as<std::string>(), vars, where + ": " + key));
    return out;
  }
  if (!v.IsSequence()) throw InputError(where + ": " + key, "must be a list of strings");
  for (size_t i = 0; i < v.size(); ++i) {
    const std::string item_where = where + ": " + key + "[" + std::to_string(i) + "]";
    if (!v[i].IsScalar()) throw InputError(item_where, "must be a string");
    out.push_back(Expand(v[i].as<std::string>(), vars, item_where));
  }
  return out;
}

std::map<std::string, std::string> GetEnvironment(const YAML::Node& node, const std::string& where,
                                                  const std::map<std::string, std::string>& vars) {
  static const std::regex kName("[A-Za-z_][A-Za-z0-9_]*");
  std::map<std::string, std::string> out;
  const YAML::Node v = node["environment"];
  if (!v || v.IsNull()) return out;
  if (!v.IsMap()) throw InputError(where + ": environment", "must be a mapping NAME: value");
  for (const auto& kv : v) {
    if (!kv.first.IsScalar()) {
      throw InputError(where + ": environment",
                       "a variable name is not a scalar (line " + std::to_string(kv.first.Mark().line + 1) + ")");
    }
    const std::string name = kv.first.as<std::string>();
    const std::string item_where = where + ": environment: " + name;
    if (!std::regex_match(name, kName)) throw InputError(item_where, "not a valid environment variable name");
    if (!kv.second.IsScalar()) throw InputError(item_where, "must be a string");
    out[name] = Expand(kv.second.as<std::string>(), vars, item_where);
  }
  return out;
}

double GetNumber(const YAML::Node& node, const std::string& key, const std::string& where, double fallback,
                 double lo, double hi) {
  const double v = YamlGet<double>(node, key, where, fallback);
  RequireInRange(v, lo, hi, where + ": " + key);
  return v;
}

// The executable `command` names: a path (relative to the launch file when
// relative), or a name found in PATH.
std::string ResolveCommand(const std::string& command, const std::string& base_dir,
                           const std::map<std::string, std::string>& env, const std::string& where) {
  if (command.empty()) throw InputError(where, "is empty");
  auto executable = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
  };
  if (command.find('/') != std::string::npos) {
    const std::string path = Absolute(command, base_dir);
    if (!fs::exists(path)) throw InputError(where, "'" + path + "' does not exist");
    if (!executable(path)) throw InputError(where, "'" + path + "' is not an executable file");
    return path;
  }
  auto it = env.find("PATH");
  const std::string path_list = it != env.end() ? it->second : "/usr/local/bin:/usr/bin:/bin";
  size_t start = 0;
  while (start <= path_list.size()) {
    size_t end = path_list.find(':', start);
    if (end == std::string::npos) end = path_list.size();
    const std::string dir = path_list.substr(start, end - start);
    if (!dir.empty() && executable(fs::path(dir) / command)) return (fs::path(dir) / command).string();
    start = end + 1;
  }
  throw InputError(where, "'" + command + "' is not found in PATH");
}

struct QosSetting {
  std::optional<std::string> profile;
  std::optional<std::string> dir;
};

QosSetting GetQos(const YAML::Node& node, const std::string& where, const std::map<std::string, std::string>& vars) {
  QosSetting qos;
  const YAML::Node q = node["qos"];
  if (!q || q.IsNull()) return qos;
  const std::string qwhere = where + ": qos";
  RejectUnknownKeys(q, {"profile", "dir"}, qwhere);
  if (q["profile"]) qos.profile = GetString(q, "profile", qwhere, vars, std::nullopt);
  if (q["dir"]) qos.dir = GetString(q, "dir", qwhere, vars, std::nullopt);
  return qos;
}

RestartConfig GetRestart(const YAML::Node& node, const std::string& where) {
  RestartConfig restart;
  const YAML::Node r = node["restart"];
  if (!r || r.IsNull()) return restart;
  const std::string rwhere = where + ": restart";
  RejectUnknownKeys(r, {"policy", "max_restarts", "delay_s"}, rwhere);
  const std::string policy = YamlGet<std::string>(r, "policy", rwhere, std::string("never"));
  if (policy == "never") {
    restart.policy = RestartPolicy::kNever;
  } else if (policy == "on-failure") {
    restart.policy = RestartPolicy::kOnFailure;
  } else if (policy == "always") {
    restart.policy = RestartPolicy::kAlways;
  } else {
    throw InputError(rwhere + ": policy", "'" + policy + "' is not one of never, on-failure, always");
  }
  restart.max_restarts = static_cast<int>(GetNumber(r, "max_restarts", rwhere, 3, 0, 1000));
  if (r["max_restarts"] && std::floor(r["max_restarts"].as<double>()) != r["max_restarts"].as<double>()) {
    throw InputError(rwhere + ": max_restarts", "must be a whole number");
  }
  restart.delay_s = GetNumber(r, "delay_s", rwhere, 0.5, 0.0, 3600.0);
  return restart;
}

}  // namespace

const char* ToString(RestartPolicy policy) {
  switch (policy) {
    case RestartPolicy::kNever: return "never";
    case RestartPolicy::kOnFailure: return "on-failure";
    case RestartPolicy::kAlways: return "always";
  }
  return "?";
}

std::string Expand(const std::string& text, const std::map<std::string, std::string>& vars, const std::string& where) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '$') {
      out += text[i];
      continue;
    }
    if (i + 1 < text.size() && text[i + 1] == '$') {
      out += '$';
      ++i;
      continue;
    }
    if (i + 1 < text.size() && text[i + 1] == '{') {
      const size_t close = text.find('}', i + 2);
      if (close == std::string::npos) throw InputError(where, "unterminated '${' in '" + text + "'");
      std::string name = text.substr(i + 2, close - i - 2);
      // ${NAME:-default}: the default (taken literally) when NAME is unknown or empty.
      std::optional<std::string> fallback;
      if (const size_t dash = name.find(":-"); dash != std::string::npos) {
        fallback = name.substr(dash + 2);
        name = name.substr(0, dash);
      }
      auto it = vars.find(name);
      if (fallback && (it == vars.end() || it->second.empty())) {
        out += *fallback;
      } else {
        if (it == vars.end()) throw InputError(where, "unknown variable ${" + name + "} in '" + text + "'");
        out += it->second;
      }
      i = close;
      continue;
    }
    out += '$';  // a lone $ (e.g. "$1" for a shell) stays as it is
  }
  return out;
}

// long: one block per key of the launch file, in the order docs/DEPLOY.md lists them;
// split up, the format would be scattered over functions.
LaunchConfig ParseLaunchConfig(const YAML::Node& root, const std::string& path, const std::string& base_dir,
                               const LoadContext& context) {
  static const std::regex kProcessName("[A-Za-z0-9_.-]{1,64}");
  if (!root || !root.IsMap()) throw InputError(path, "a launch file must be a mapping with a 'processes' list");
  RejectUnknownKeys(root, {"name", "domain", "qos", "stop_timeout_s", "duration_s", "environment", "processes"}, path);

  LaunchConfig config;
  config.path = path;
  // Variables, in increasing precedence: the launcher's environment, the
  // launcher's own, the launch file's environment, then per process.
  std::map<std::string, std::string> vars = context.environment.empty() ? OwnEnvironment() : context.environment;
  vars["VERGE_LAUNCH_DIR"] = base_dir;
  vars["VERGE_BIN_DIR"] = context.bin_dir;
  vars["VERGE_SOURCE_DIR"] = context.source_dir;
  const std::string data_dir = context.data_dir.empty() ? DataDir() : context.data_dir;
  vars["VERGE_DATA_DIR"] = data_dir;
  // The launcher's flags win over its environment (and so over the file).
  if (context.domain) vars["VERGE_DDS_DOMAIN"] = std::to_string(*context.domain);
  if (context.qos_profile) vars["VERGE_QOS_PROFILE"] = *context.qos_profile;
  const bool domain_from_env = vars.count("VERGE_DDS_DOMAIN") && !vars.at("VERGE_DDS_DOMAIN").empty();
  const std::optional<std::string> profile_from_env =
      vars.count("VERGE_QOS_PROFILE") && !vars.at("VERGE_QOS_PROFILE").empty()
          ? std::optional<std::string>(vars.at("VERGE_QOS_PROFILE"))
          : std::nullopt;

  config.name = GetString(root, "name", path, vars, fs::path(path).stem().string());
  config.stop_timeout_s = GetNumber(root, "stop_timeout_s", path, 5.0, 0.0, 600.0);
  if (root["duration_s"] && !root["duration_s"].IsNull()) {
    config.duration_s = GetNumber(root, "duration_s", path, 0.0, 0.0, 1e7);
  }
  std::optional<int> domain;
  if (root["domain"] && !root["domain"].IsNull()) {
    const double d = GetNumber(root, "domain", path, 0, 0, 232);
    if (std::floor(d) != d) throw InputError(path + ": domain", "must be a whole number in 0..232");
    domain = static_cast<int>(d);
  }
  if (domain_from_env) {
    const std::string& text = vars.at("VERGE_DDS_DOMAIN");
    char* end = nullptr;
    const long d = std::strtol(text.c_str(), &end, 10);
    if (*end != '\0' || d < 0 || d > 232) {
      throw InputError(context.domain ? "--domain" : "VERGE_DDS_DOMAIN", "'" + text + "' is not a domain id in 0..232");
    }
    domain = static_cast<int>(d);
  }
  const std::map<std::string, std::string> launch_env = GetEnvironment(root, path, vars);
  for (const auto& [k, v] : launch_env) vars[k] = v;
  const QosSetting launch_qos = GetQos(root, path, vars);

  const YAML::Node procs = root["processes"];
  if (!procs || procs.IsNull()) throw InputError(path, "missing required key 'processes'");
  if (!procs.IsSequence() || procs.size() == 0) throw InputError(path + ": processes", "must be a non-empty list");
  std::set<std::string> names;
  for (size_t i = 0; i < procs.size(); ++i) {
    const YAML::Node p = procs[i];
    std::string where = path + ": processes[" + std::to_string(i) + "]";
    if (!p.IsMap()) throw InputError(where, "must be a mapping with 'name' and 'command'");
    RejectUnknownKeys(p, {"name", "command", "args", "config", "qos", "environment", "working_dir", "restart",
                          "required", "start_delay_s"}, where);
    ProcessConfig proc;
    proc.name = YamlGet<std::string>(p, "name", where);
    if (!std::regex_match(proc.name, kProcessName)) {
      throw InputError(where + ": name", "'" + proc.name + "' must be 1-64 characters of A-Z a-z 0-9 _ . -");
    }
    if (!names.insert(proc.name).second) throw InputError(where + ": name", "'" + proc.name + "' is used twice");
    where = path + ": processes[" + std::to_string(i) + "] (" + proc.name + ")";

    std::map<std::string, std::string> pvars = vars;
    pvars["VERGE_PROCESS"] = proc.name;
    std::map<std::string, std::string> added;  // what the launcher sets for this process
    added["VERGE_PROCESS"] = proc.name;
    added["SKIP_DEFAULT_XML_FILE"] = "1";  // QoS only from the project's XML (src/dds/participant.h)
    if (domain) added["VERGE_DDS_DOMAIN"] = std::to_string(*domain);

    // QoS: the process's setting overrides the launch's, key by key.
    const QosSetting own_qos = GetQos(p, where, pvars);
    const auto profile = profile_from_env ? profile_from_env : own_qos.profile ? own_qos.profile : launch_qos.profile;
    const auto dir = own_qos.dir ? own_qos.dir : launch_qos.dir;
    if (dir) {
      proc.qos_dir = Absolute(*dir, base_dir);
      if (!fs::is_directory(proc.qos_dir)) {
        throw InputError(where + ": qos: dir", "'" + proc.qos_dir + "' is not a folder");
      }
      added["VERGE_QOS_DIR"] = proc.qos_dir;
    }
    if (profile) {
      proc.qos_profile = *profile;
      // Without qos.dir the process takes QosDir()'s default: the data folder's qos/.
      const std::string qos_dir = dir ? proc.qos_dir : data_dir + "/qos";
      if (!qos_dir.empty()) {
        const std::string xml = qos_dir + "/" + proc.qos_profile + ".xml";
        if (!fs::exists(xml)) throw InputError(where + ": qos: profile", "'" + xml + "' does not exist");
      }
      added["VERGE_QOS_PROFILE"] = proc.qos_profile;
    }
    proc.configs = GetStringList(p, "config", where, pvars);
    for (size_t c = 0; c < proc.configs.size(); ++c) {
      proc.configs[c] = Absolute(proc.configs[c], base_dir);
      if (!fs::is_regular_file(proc.configs[c])) {
        throw InputError(where + ": config", "'" + proc.configs[c] + "' does not exist");
      }
    }
    if (!proc.configs.empty()) {
      std::string joined;
      for (const auto& c : proc.configs) joined += (joined.empty() ? "" : ":") + c;
      added["VERGE_CONFIG"] = proc.configs.front();
      added["VERGE_CONFIGS"] = joined;
    }
    for (const auto& [k, v] : added) pvars[k] = v;
    const auto own_env = GetEnvironment(p, where, pvars);
    for (const auto& [k, v] : own_env) pvars[k] = v;

    proc.environment = launch_env;
    for (const auto& [k, v] : added) proc.environment[k] = v;
    for (const auto& [k, v] : own_env) proc.environment[k] = v;

    const std::string command = GetString(p, "command", where, pvars, std::nullopt);
    proc.command = ResolveCommand(command, base_dir, pvars, where + ": command");
    proc.args = GetStringList(p, "args", where, pvars);
    if (p["working_dir"]) {
      proc.working_dir = Absolute(GetString(p, "working_dir", where, pvars, std::nullopt), base_dir);
      if (!fs::is_directory(proc.working_dir)) {
        throw InputError(where + ": working_dir", "'" + proc.working_dir + "' is not a folder");
      }
    }
    proc.restart = GetRestart(p, where);
    proc.required = YamlGet<bool>(p, "required", where, true);
    proc.start_delay_s = GetNumber(p, "start_delay_s", where, 0.0, 0.0, 3600.0);
    config.processes.push_back(std::move(proc));
  }
  return config;
}

LaunchConfig LoadLaunchConfig(const std::string& path, const LoadContext& context) {
  const YAML::Node root = LoadYamlFile(path);
  const std::string base_dir = fs::absolute(fs::path(path)).parent_path().lexically_normal().string();
  return ParseLaunchConfig(root, path, base_dir, context);
}

}  // namespace verge::launch
