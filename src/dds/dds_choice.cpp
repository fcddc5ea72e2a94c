#include "dds/dds_choice.h"

#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

#include "common/error.h"
#include "common/log.h"
#include "common/yaml_util.h"

namespace verge::dds {
namespace {

bool UsableProfileName(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' ||
                    ch == '-';
    if (!ok) return false;
  }
  return true;
}

void CheckProfile(const DdsChoice& c) {
  if (!UsableProfileName(c.qos_profile)) {
    throw InputError(c.profile_from, "QoS profile '" + c.qos_profile +
                                         "' is not a profile name (letters, digits, '_' and '-', at most 64)");
  }
  const std::string xml = QosDir() + "/" + c.qos_profile + ".xml";
  if (!std::filesystem::is_regular_file(xml)) {
    throw InputError(c.profile_from, "QoS profile '" + c.qos_profile + "': " + xml +
                                         " does not exist (the QoS folder is $VERGE_QOS_DIR, else the data folder's "
                                         "qos/; profiles there: loopback, field, secure_<identity>)");
  }
}

}  // namespace

void ReadDdsKeys(const YAML::Node& root, const std::string& path, DdsChoice& choice) {
  if (root["domain"]) {
    choice.domain_id = YamlGet<int>(root, "domain", path, choice.domain_id);
    choice.domain_from = path + ": domain";
  }
  if (root["qos_profile"]) {
    choice.qos_profile = YamlGet<std::string>(root, "qos_profile", path, choice.qos_profile);
    choice.profile_from = path + ": qos_profile";
  }
}

DdsChoice ResolveDds(DdsChoice c, const DdsFlags& flags) {
  if (const char* env = std::getenv("VERGE_DDS_DOMAIN"); env && *env) {
    c.domain_id = DomainIdFromEnvironment(c.domain_id);
    c.domain_from = "VERGE_DDS_DOMAIN";
  }
  if (const char* env = std::getenv("VERGE_QOS_PROFILE"); env && *env) {
    c.qos_profile = env;
    c.profile_from = "VERGE_QOS_PROFILE";
  }
  if (flags.domain) {
    c.domain_id = *flags.domain;
    c.domain_from = "--domain";
  }
  if (flags.qos_profile) {
    c.qos_profile = *flags.qos_profile;
    c.profile_from = "--qos-profile";
  }
  if (c.domain_id < 0 || c.domain_id > 232) {
    throw InputError(c.domain_from, fmt::format("domain id {} is outside 0..232", c.domain_id));
  }
  CheckProfile(c);
  return c;
}

std::string Describe(const DdsChoice& c) {
  return fmt::format("domain={} domain_from={} qos_profile={} profile_from={}", c.domain_id, log::LogfmtValue(c.domain_from),
                     log::LogfmtValue(c.qos_profile), log::LogfmtValue(c.profile_from));
}

ParticipantOptions ParticipantOptionsFor(const DdsChoice& c, std::string name) {
  ParticipantOptions o;
  o.domain_id = c.domain_id;
  o.profile = c.qos_profile;
  o.name = std::move(name);
  return o;
}

}  // namespace verge::dds
