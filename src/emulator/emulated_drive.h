// What only the drive emulator needs of an axis: the emulated drive's motion
// limits, its settling model and its angle at power-on (the `drive:` section
// of an axis file, docs/CAN.md). The real axis client (src/can) never reads
// them: it moves a drive with the axis file's `profile:`.
#pragma once

#include <string>
#include <vector>

#include "can/axis_config.h"
#include "sim/drive_model.h"

namespace verge::can {

struct EmulatedDrive {
  DriveLimits limits;
  SettlingModel settling;
  double power_on_deg = 0.0;
};

// An axis as the emulator serves it: the axis file (node, conversion, limits,
// heartbeats: what the client configures) and the emulated drive.
struct EmulatedAxis {
  AxisConfig axis;
  EmulatedDrive drive;
};

// The axis file at `path` with its `drive:` section (defaults when absent);
// errors name the file and the key.
EmulatedAxis LoadEmulatedAxis(const std::string& path);
// Every *.yaml of `dir`, sorted by node id (as LoadAxisConfigs).
std::vector<EmulatedAxis> LoadEmulatedAxes(const std::string& dir);

}  // namespace verge::can
