// A launch configuration: the processes of one deployment, what each runs,
// with which configuration files, QoS profile and environment, and what to do
// when it ends. The file format is in docs/DEPLOY.md; examples in deploy/launch/.
//
//   name: demo
//   domain: 7                       # -> VERGE_DDS_DOMAIN of every process
//   qos: {profile: loopback, dir: ../qos}
//   stop_timeout_s: 5               # SIGTERM, then SIGKILL after this long
//   environment: {VERGE_LOG: info}
//   processes:
//     - name: scheduler
//       command: ${VERGE_BIN_DIR}/scheduler
//       args: [--config, ${VERGE_CONFIG}]
//       config: ../scheduler/default.yaml
//       restart: {policy: on-failure, max_restarts: 3, delay_s: 0.5}
//
// Every string of `command`, `args`, `environment`, `config`, `qos` and
// `working_dir` may use ${NAME}: the launcher's variables (VERGE_LAUNCH_DIR,
// VERGE_BIN_DIR, VERGE_DATA_DIR, VERGE_SOURCE_DIR, VERGE_PROCESS), the variables it gives the
// process (VERGE_QOS_PROFILE, VERGE_QOS_DIR, VERGE_DDS_DOMAIN, VERGE_CONFIG),
// the launch file's `environment` and the launcher's own environment. `$$` is
// a literal `$`. An unknown name is an error naming the file and the key.
// Relative paths (config, qos.dir, working_dir) are relative to the launch file.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace verge::launch {

enum class RestartPolicy { kNever, kOnFailure, kAlways };
const char* ToString(RestartPolicy policy);

struct RestartConfig {
  RestartPolicy policy = RestartPolicy::kNever;
  int max_restarts = 3;   // restarts in the whole run; then the process has ended for good
  double delay_s = 0.5;   // between the end and the restart
};

struct ProcessConfig {
  std::string name;                  // [A-Za-z0-9_.-]+, unique in the launch
  std::string command;               // resolved executable (absolute, or found in PATH)
  std::vector<std::string> args;     // argv[1..], expanded
  std::vector<std::string> configs;  // configuration files (absolute, checked to exist)
  std::string qos_profile;           // VERGE_QOS_PROFILE; "" when the launch names none
  std::string qos_dir;               // VERGE_QOS_DIR (absolute); "" when none
  std::map<std::string, std::string> environment;  // final additions to the environment
  std::string working_dir;           // absolute; "" = the launcher's
  RestartConfig restart;
  // When a required process has ended for good (exited and is not restarted),
  // the launcher stops the others and ends. An optional one just ends.
  bool required = true;
  double start_delay_s = 0.0;        // after the launch starts
};

struct LaunchConfig {
  std::string path;                  // the launch file
  std::string name;
  double stop_timeout_s = 5.0;
  std::optional<double> duration_s;  // stop everything after this long
  std::vector<ProcessConfig> processes;
};

// Context of the expansion: folder of the verge_launch executable (for
// ${VERGE_BIN_DIR}), the data folder (${VERGE_DATA_DIR}; empty: DataDir() of
// common/data_dir.h, where a profile without qos.dir is looked for in qos/),
// the source tree (${VERGE_SOURCE_DIR}, kept for older launch files; a build
// tree's) and the launcher's environment.
struct LoadContext {
  std::string bin_dir;
  std::string source_dir;
  std::string data_dir;
  std::map<std::string, std::string> environment;  // empty: the process's own environ
  // verge_launch's --domain and --qos-profile. The processes' domain and QoS
  // profile follow the rule of every process (dds/dds_choice.h): these
  // flags, then the launcher's VERGE_DDS_DOMAIN / VERGE_QOS_PROFILE, then
  // the launch file's `domain` / `qos.profile`.
  std::optional<int> domain;
  std::optional<std::string> qos_profile;
};

// Loads and checks `path`. Throws InputError "<path>: <key>: <problem>" for
// every mistake: bad YAML, an unknown or missing key, a wrong type, a
// duplicate name, an unknown ${NAME}, a command that cannot be executed, a
// configuration or QoS file that does not exist.
LaunchConfig LoadLaunchConfig(const std::string& path, const LoadContext& context = {});
// The same from parsed YAML; relative paths are relative to `base_dir`.
LaunchConfig ParseLaunchConfig(const YAML::Node& root, const std::string& path, const std::string& base_dir,
                               const LoadContext& context = {});

// Expands ${NAME} and $$ in `text` from `vars`; throws InputError(where, ...)
// on an unknown name or an unterminated ${.
std::string Expand(const std::string& text, const std::map<std::string, std::string>& vars, const std::string& where);

}  // namespace verge::launch
