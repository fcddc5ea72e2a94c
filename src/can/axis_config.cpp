#include "can/axis_config.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "can/canopen.h"
#include "common/atomic_file.h"
#include "common/yaml_util.h"

namespace verge::can {

int32_t AxisConfig::ToCounts(double deg) const {
  return static_cast<int32_t>(std::lround(std::clamp(deg * counts_per_degree, -2147483647.0, 2147483647.0)));
}

uint32_t AxisConfig::ToCountRate(double deg_per_s) const {
  return static_cast<uint32_t>(std::lround(std::clamp(deg_per_s * counts_per_degree, 0.0, 4294967295.0)));
}

namespace {

// long: one block per key of the axis file (docs/CAN.md), in its order.
AxisConfig FromNode(const YAML::Node& root, const std::string& where) {
  if (!root.IsMap()) throw InputError(where, "expected a mapping with the axis settings");
  RejectUnknownKeys(root, {"axis", "node_id", "counts_per_degree", "limits_deg", "profile", "heartbeat",
                           "on_controller_loss", "pdo", "start", "home_deg", "boot_timeout_s", "sdo_timeout_s",
                           "drive"},
                    where);
  AxisConfig c;
  c.name = YamlGet<std::string>(root, "axis", where);
  const int node = YamlGet<int>(root, "node_id", where);
  if (!co::ValidNodeId(node)) throw InputError(where, "node_id must be in 1..127, got " + std::to_string(node));
  c.node_id = static_cast<uint8_t>(node);
  c.counts_per_degree = RequireInRange(YamlGet<double>(root, "counts_per_degree", where), 1.0, 1e6,
                                       where + ": counts_per_degree");
  const YAML::Node lim = root["limits_deg"];
  if (!lim || !lim.IsSequence() || lim.size() != 2) throw InputError(where, "limits_deg must be [min, max]");
  try {
    c.min_deg = lim[0].as<double>();
    c.max_deg = lim[1].as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(where, "limits_deg must hold two numbers");
  }
  if (!(c.min_deg < c.max_deg)) throw InputError(where, "limits_deg: min must be below max");
  if (std::abs(c.min_deg * c.counts_per_degree) > 2e9 || std::abs(c.max_deg * c.counts_per_degree) > 2e9) {
    throw InputError(where, "limits_deg * counts_per_degree exceeds the 32-bit position range");
  }
  if (const YAML::Node p = root["profile"]) {
    const std::string w = where + ": profile";
    RejectUnknownKeys(p, {"velocity_deg_s", "acceleration_deg_s2", "deceleration_deg_s2",
                          "quick_stop_deceleration_deg_s2"}, w);
    c.profile_velocity_deg_s = RequireInRange(YamlGet<double>(p, "velocity_deg_s", w, c.profile_velocity_deg_s),
                                              0.001, 1e5, w + ".velocity_deg_s");
    c.profile_acceleration_deg_s2 = RequireInRange(
        YamlGet<double>(p, "acceleration_deg_s2", w, c.profile_acceleration_deg_s2), 0.001, 1e6, w + ".acceleration_deg_s2");
    c.profile_deceleration_deg_s2 = RequireInRange(
        YamlGet<double>(p, "deceleration_deg_s2", w, c.profile_deceleration_deg_s2), 0.001, 1e6, w + ".deceleration_deg_s2");
    c.quick_stop_deceleration_deg_s2 =
        RequireInRange(YamlGet<double>(p, "quick_stop_deceleration_deg_s2", w, c.quick_stop_deceleration_deg_s2), 0.001,
                       1e6, w + ".quick_stop_deceleration_deg_s2");
  }
  if (const YAML::Node h = root["heartbeat"]) {
    const std::string w = where + ": heartbeat";
    RejectUnknownKeys(h, {"drive_producer_ms", "drive_consumer_ms", "controller_consumer_ms"}, w);
    c.drive_heartbeat_ms = static_cast<uint16_t>(
        RequireInRange(YamlGet<int>(h, "drive_producer_ms", w, c.drive_heartbeat_ms), 1, 65535, w + ".drive_producer_ms"));
    c.drive_consumer_ms = static_cast<uint16_t>(
        RequireInRange(YamlGet<int>(h, "drive_consumer_ms", w, c.drive_consumer_ms), 1, 65535, w + ".drive_consumer_ms"));
    c.controller_consumer_ms = static_cast<uint16_t>(RequireInRange(
        YamlGet<int>(h, "controller_consumer_ms", w, c.controller_consumer_ms), 1, 65535, w + ".controller_consumer_ms"));
  }
  if (c.controller_consumer_ms <= c.drive_heartbeat_ms) {
    throw InputError(where, "heartbeat.controller_consumer_ms must exceed drive_producer_ms");
  }
  if (const YAML::Node o = root["on_controller_loss"]) {
    const std::string w = where + ": on_controller_loss";
    RejectUnknownKeys(o, {"comm_error_behaviour", "abort_connection_option", "quick_stop_option"}, w);
    c.comm_error_behaviour = static_cast<uint8_t>(RequireInRange(
        YamlGet<int>(o, "comm_error_behaviour", w, c.comm_error_behaviour), 0, 2, w + ".comm_error_behaviour"));
    c.abort_connection_option = static_cast<int16_t>(RequireInRange(
        YamlGet<int>(o, "abort_connection_option", w, c.abort_connection_option), 0, 3, w + ".abort_connection_option"));
    const int q = YamlGet<int>(o, "quick_stop_option", w, c.quick_stop_option);
    if (q != 0 && q != 1 && q != 2 && q != 5 && q != 6) {
      throw InputError(w, "quick_stop_option must be 0, 1, 2, 5 or 6, got " + std::to_string(q));
    }
    c.quick_stop_option = static_cast<int16_t>(q);
  }
  if (const YAML::Node p = root["pdo"]) {
    const std::string w = where + ": pdo";
    RejectUnknownKeys(p, {"tpdo1_event_timer_ms", "tpdo2_sync_every"}, w);
    c.tpdo_event_timer_ms = static_cast<uint16_t>(RequireInRange(
        YamlGet<int>(p, "tpdo1_event_timer_ms", w, c.tpdo_event_timer_ms), 0, 65535, w + ".tpdo1_event_timer_ms"));
    c.tpdo2_sync_every = static_cast<uint8_t>(
        RequireInRange(YamlGet<int>(p, "tpdo2_sync_every", w, c.tpdo2_sync_every), 1, 240, w + ".tpdo2_sync_every"));
  }
  c.start = YamlGet<std::string>(root, "start", where, c.start);
  if (c.start != "absolute" && c.start != "home-here") {
    throw InputError(where, "start must be 'absolute' or 'home-here', got '" + c.start + "'");
  }
  c.home_deg = YamlGet<double>(root, "home_deg", where, c.home_deg);
  c.boot_timeout_s = RequireInRange(YamlGet<double>(root, "boot_timeout_s", where, c.boot_timeout_s), 0.01, 600,
                                    where + ": boot_timeout_s");
  c.sdo_timeout_s = RequireInRange(YamlGet<double>(root, "sdo_timeout_s", where, c.sdo_timeout_s), 0.001, 60,
                                   where + ": sdo_timeout_s");
  // `drive:` is the drive emulator's (emulator/emulated_drive.h): checked there.
  return c;
}

}  // namespace

AxisConfig ParseAxisConfig(const std::string& yaml_text, const std::string& where) {
  return FromNode(ParseYaml(yaml_text, where), where);
}

AxisConfig LoadAxisConfig(const std::string& path) {
  AxisConfig c = FromNode(LoadYamlFile(path), path);
  c.file = path;
  return c;
}

std::vector<AxisConfig> LoadAxisConfigs(const std::string& dir) {
  std::vector<AxisConfig> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw InputError(dir, "not a directory of axis files");
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) out.push_back(LoadAxisConfig(f));  // each with its `file`
  std::sort(out.begin(), out.end(), [](const AxisConfig& a, const AxisConfig& b) { return a.node_id < b.node_id; });
  for (size_t i = 1; i < out.size(); ++i) {
    if (out[i].node_id == out[i - 1].node_id) {
      throw InputError(dir, "axes '" + out[i - 1].name + "' and '" + out[i].name + "' share node id " +
                                std::to_string(out[i].node_id));
    }
  }
  if (out.empty()) throw InputError(dir, "no *.yaml axis files");
  return out;
}

AxisConfig ScaleHeartbeats(AxisConfig axis, double time_scale) {
  if (time_scale > 1.0) {
    auto scale = [&](uint16_t ms) { return static_cast<uint16_t>(std::min(65000.0, ms * time_scale)); };
    axis.drive_consumer_ms = scale(axis.drive_consumer_ms);
    axis.controller_consumer_ms = scale(axis.controller_consumer_ms);
  }
  return axis;
}

}  // namespace verge::can
