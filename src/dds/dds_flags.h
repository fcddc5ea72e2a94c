// The --domain and --qos-profile flags of every process (dds/dds_choice.h
// has the rule they follow). Header-only: CLI11 stays out of verge_dds.
#pragma once

#include <CLI/CLI.hpp>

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

}  // namespace verge::dds
