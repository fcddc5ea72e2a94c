// The flags every process shares, declared once: --domain and --qos-profile
// (dds/dds_choice.h has the rule they follow), --time-scale,
// --clock-skew-tolerance and --log-level. Header-only: CLI11 stays out of
// verge_dds.
//
//   verge::dds::ProcessFlags flags;
//   verge::dds::AddProcessFlags(app, flags, {.time_scale_help = "..."});
//   ...
//   if (flags.time_scale) c.time_scale = verge::dds::CheckTimeScale(*flags.time_scale, "--time-scale");
//   verge::dds::ApplySkewAndDdsFlags(c, flags);   // or c.dds = verge::dds::ResolveDds(c.dds, flags.dds);
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "common/error.h"
#include "common/process_main.h"
#include "dds/clock_skew.h"
#include "dds/dds_choice.h"

namespace verge::dds {

inline void AddDdsFlags(CLI::App& app, DdsFlags& flags) {
  app.add_option("--domain", flags.domain,
                 "DDS domain id 0..232 (default: $VERGE_DDS_DOMAIN, else the configuration's domain, else 0)")
      ->check(CLI::Range(0, 232));
  app.add_option("--qos-profile", flags.qos_profile,
                 "QoS profile: <QoS folder>/<NAME>.xml, e.g. loopback, field, secure_<identity> (default: "
                 "$VERGE_QOS_PROFILE, else the configuration's qos_profile, else loopback)");
}

struct ProcessFlags {
  DdsFlags dds;
  std::optional<double> time_scale;            // clock seconds per wall second
  std::optional<double> clock_skew_tolerance;  // seconds; 0 switches the warning off
  std::optional<std::string> log_level;
};

// Which of the shared flags a process takes, and how it words them.
struct ProcessFlagSet {
  bool time_scale = true;
  std::string time_scale_help = "run this many times faster than real time (default 1)";
  bool clock_skew = true;
  std::string clock_skew_help = "warn when a peer's timestamps are off by more than S seconds (default 0.02; 0: off)";
};

inline void AddProcessFlags(CLI::App& app, ProcessFlags& flags, const ProcessFlagSet& set = {}) {
  AddDdsFlags(app, flags.dds);
  if (set.time_scale) app.add_option("--time-scale", flags.time_scale, set.time_scale_help);
  if (set.clock_skew) app.add_option("--clock-skew-tolerance", flags.clock_skew_tolerance, set.clock_skew_help);
  AddLogLevelFlag(app, flags.log_level);
}

// A time scale in (0, 1000]; else an InputError naming `where`.
inline double CheckTimeScale(double time_scale, const std::string& where) {
  if (!(time_scale > 0 && time_scale <= 1000)) throw InputError(where, "must be in (0, 1000]");
  return time_scale;
}

// Over the configuration's values in `options`: --clock-skew-tolerance when
// given (checked) into options.clock_skew_tolerance_s, and --domain /
// --qos-profile by ResolveDds into options.dds. (--time-scale's default and
// range differ by process: each applies its own.)
template <class Options>
void ApplySkewAndDdsFlags(Options& options, const ProcessFlags& flags) {
  if (flags.clock_skew_tolerance) {
    options.clock_skew_tolerance_s = CheckClockSkewTolerance(*flags.clock_skew_tolerance, "--clock-skew-tolerance");
  }
  options.dds = ResolveDds(options.dds, flags.dds);
}

}  // namespace verge::dds
