#include "emulator/emulated_drive.h"

#include <algorithm>

#include "common/error.h"
#include "common/yaml_util.h"

namespace verge::can {
namespace {

EmulatedDrive DriveOf(const YAML::Node& root, const std::string& where) {
  EmulatedDrive e;
  const YAML::Node d = root.IsMap() ? root["drive"] : YAML::Node();
  if (!d) return e;
  const std::string w = where + ": drive";
  RejectUnknownKeys(d, {"max_velocity_deg_s", "max_acceleration_deg_s2", "max_deceleration_deg_s2", "settle_base_s",
                        "settle_jitter_s", "position_error_sd_deg", "power_on_deg"},
                    w);
  e.limits.max_velocity = RequireInRange(YamlGet<double>(d, "max_velocity_deg_s", w, e.limits.max_velocity), 0.001, 1e5,
                                         w + ".max_velocity_deg_s");
  e.limits.max_accel = RequireInRange(YamlGet<double>(d, "max_acceleration_deg_s2", w, e.limits.max_accel), 0.001, 1e6,
                                      w + ".max_acceleration_deg_s2");
  e.limits.max_decel = RequireInRange(YamlGet<double>(d, "max_deceleration_deg_s2", w, e.limits.max_decel), 0.001, 1e6,
                                      w + ".max_deceleration_deg_s2");
  e.settling.settle_base_s = RequireInRange(YamlGet<double>(d, "settle_base_s", w, 0.0), 0, 10, w + ".settle_base_s");
  e.settling.settle_jitter_s = RequireInRange(YamlGet<double>(d, "settle_jitter_s", w, 0.0), 0, 10, w + ".settle_jitter_s");
  e.settling.position_error_sd =
      RequireInRange(YamlGet<double>(d, "position_error_sd_deg", w, 0.0), 0, 10, w + ".position_error_sd_deg");
  e.power_on_deg = YamlGet<double>(d, "power_on_deg", w, 0.0);
  return e;
}

}  // namespace

EmulatedAxis LoadEmulatedAxis(const std::string& path) {
  EmulatedAxis out;
  out.axis = LoadAxisConfig(path);
  out.drive = DriveOf(LoadYamlFile(path), path);
  return out;
}

std::vector<EmulatedAxis> LoadEmulatedAxes(const std::string& dir) {
  std::vector<EmulatedAxis> out;
  for (const AxisConfig& a : LoadAxisConfigs(dir)) {
    out.push_back({a, DriveOf(LoadYamlFile(a.file), a.file)});
  }
  return out;
}

}  // namespace verge::can
