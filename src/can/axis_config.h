// Configuration of one head axis on the CAN bus (deploy/axes/<axis>.yaml,
// format in docs/CAN.md): the node, the angle <-> count conversion, the
// software limits, the motion profile, heartbeat times and the reactions to
// a lost controller. The axis client writes all of it to the drive by SDO at
// boot. The file's `drive:` section (the emulated drive's own dynamics) is the
// drive emulator's alone: emulator/emulated_drive.h reads it, AxisConfig does
// not carry it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>


namespace verge::can {

struct AxisConfig {
  std::string name = "axis";
  uint8_t node_id = 0x10;
  double counts_per_degree = 1000.0;  // drive counts for one degree at the API
  double min_deg = -45.0, max_deg = 45.0;  // software position limits (0x607D)
  double profile_velocity_deg_s = 60.0;    // 0x6081
  double profile_acceleration_deg_s2 = 400.0;  // 0x6083
  double profile_deceleration_deg_s2 = 400.0;  // 0x6084
  double quick_stop_deceleration_deg_s2 = 2000.0;  // 0x6085
  // Heartbeats (ms): the drive's producer time (0x1017), the time within
  // which the drive expects the controller's heartbeat (0x1016), and the time
  // within which the controller expects the drive's.
  uint16_t drive_heartbeat_ms = 100;
  uint16_t drive_consumer_ms = 300;
  uint16_t controller_consumer_ms = 350;
  uint8_t comm_error_behaviour = 0;      // 0x1029:1; 0 pre-operational, 1 no change, 2 stopped
  int16_t abort_connection_option = 3;   // 0x6007; 0 none, 1 fault, 2 disable voltage, 3 quick stop
  int16_t quick_stop_option = 2;         // 0x605A; 0, 1, 2, 5, 6 (CiA 402)
  uint16_t tpdo_event_timer_ms = 100;    // TPDO1 event timer (0x1800:5)
  uint8_t tpdo2_sync_every = 1;          // TPDO2 transmission type: every n-th SYNC
  // Start: "absolute" (absolute encoder: 0x6064 is valid at power-on) or
  // "home-here" (homing method 37: the current position becomes home_deg).
  std::string start = "absolute";
  double home_deg = 0.0;
  double boot_timeout_s = 2.0;
  double sdo_timeout_s = 0.5;
  std::string file;  // the axis file it was loaded from ("" when parsed from text)

  int32_t ToCounts(double deg) const;
  double ToDegrees(int64_t counts) const { return static_cast<double>(counts) / counts_per_degree; }
  uint32_t ToCountRate(double deg_per_s) const;
};

// Parses and checks one axis file; errors name the file and the key.
AxisConfig LoadAxisConfig(const std::string& path);
AxisConfig ParseAxisConfig(const std::string& yaml_text, const std::string& where);
// All deploy/axes/*.yaml of `dir`, sorted by node id. Throws if two share one.
std::vector<AxisConfig> LoadAxisConfigs(const std::string& dir);

// Heartbeat consumer times are tolerances for a host's scheduling jitter,
// which is wall time: in a run `time_scale` times faster, they are scaled up
// by the same factor (capped at 65 s) so that a busy host does not look like
// a dead controller. Both ends of the bus (the axis client and the drive
// emulator) apply it.
AxisConfig ScaleHeartbeats(AxisConfig axis, double time_scale);

}  // namespace verge::can
