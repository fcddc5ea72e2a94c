// The project's DDS topics: for each IDL type its topic name, the QoS role
// whose "<role>.writer" / "<role>.reader" profiles deploy/qos/topics.xml
// defines, and its generated type support. Why each QoS: docs/DDS.md.
#pragma once

#include "PerformanceProfile.h"
#include "PerformanceProfilePubSubTypes.h"
#include "Scheduling.h"
#include "SchedulingPubSubTypes.h"
#include "StereoFrame.h"
#include "StereoFramePubSubTypes.h"
#include "VergenceTelemetry.h"
#include "VergenceTelemetryPubSubTypes.h"

namespace verge::dds {

namespace msg = ::verge::msg;

template <class T>
struct TopicTraits;  // defined for the six project types only

// The six specialisations are alike on purpose: six distinct topics, each
// spelled out (names greppable, no macro).
template <>
struct TopicTraits<msg::PerformanceProfile> {
  using PubSubType = msg::PerformanceProfilePubSubType;
  static constexpr const char* kTopic = "verge/performance_profile";
  static constexpr const char* kRole = "performance_profile";
};
template <>
struct TopicTraits<msg::CycleRequest> {
  using PubSubType = msg::CycleRequestPubSubType;
  static constexpr const char* kTopic = "verge/cycle_request";
  static constexpr const char* kRole = "cycle_request";
};
template <>
struct TopicTraits<msg::CycleGrant> {
  using PubSubType = msg::CycleGrantPubSubType;
  static constexpr const char* kTopic = "verge/cycle_grant";
  static constexpr const char* kRole = "cycle_grant";
};
template <>
struct TopicTraits<msg::TaskOutcome> {
  using PubSubType = msg::TaskOutcomePubSubType;
  static constexpr const char* kTopic = "verge/task_outcome";
  static constexpr const char* kRole = "task_outcome";
};
template <>
struct TopicTraits<msg::StereoFrame> {
  using PubSubType = msg::StereoFramePubSubType;
  static constexpr const char* kTopic = "verge/stereo_frame";
  static constexpr const char* kRole = "stereo_frame";
};
template <>
struct TopicTraits<msg::VergenceTelemetry> {
  using PubSubType = msg::VergenceTelemetryPubSubType;
  static constexpr const char* kTopic = "verge/vergence_telemetry";
  static constexpr const char* kRole = "vergence_telemetry";
};

}  // namespace verge::dds
