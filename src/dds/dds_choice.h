// The DDS domain and the QoS profile of a process: one rule for every
// process and `verge` subcommand that joins the domain.
//
//   precedence: the command-line flag (--domain, --qos-profile), then the
//   environment (VERGE_DDS_DOMAIN, VERGE_QOS_PROFILE), then the
//   configuration file (`domain:`, `qos_profile:`), then the default (0,
//   loopback).
//
//   dds::DdsFlags flags;
//   dds::AddDdsFlags(app, flags);                       // dds/process_flags.h
//   dds::DdsChoice file;  dds::ReadDdsKeys(root, path, file);
//   const dds::DdsChoice dds = dds::ResolveDds(file, flags);
//   dds::Participant participant(dds::ParticipantOptionsFor(dds, "scheduler"));
//
// The profile names <QoS folder>/<name>.xml (QosDir(): $VERGE_QOS_DIR, else
// the data folder's qos/): loopback (this host only), field (UDP on the
// configured interfaces), secure_<identity> (made by
// deploy/security/make_certs.sh). A profile whose file does not exist is an
// InputError naming where the name came from.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

#include "dds/participant.h"

namespace verge::dds {

struct DdsChoice {
  int domain_id = 0;
  std::string qos_profile = "loopback";
  std::string domain_from = "default";   // where the value came from: a flag, a variable, a file
  std::string profile_from = "default";
};

struct DdsFlags {
  std::optional<int> domain;
  std::optional<std::string> qos_profile;
};

// `domain` and `qos_profile` of a configuration file's root, when present
// (absent keys keep `choice`). Throws InputError naming `path` and the key.
void ReadDdsKeys(const YAML::Node& root, const std::string& path, DdsChoice& choice);

// Applies the environment, then the flags, to `from_file`, and checks the
// result: domain in 0..232, a profile name of letters, digits, '_' and '-'
// whose XML exists in QosDir(). Throws InputError naming the source.
DdsChoice ResolveDds(DdsChoice from_file, const DdsFlags& flags);

// "domain=7 domain_from=--domain qos_profile=field profile_from=VERGE_QOS_PROFILE":
// logfmt fields for start-up logs.
std::string Describe(const DdsChoice& choice);

ParticipantOptions ParticipantOptionsFor(const DdsChoice& choice, std::string name);

}  // namespace verge::dds
