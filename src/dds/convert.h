// Conversions between the plain verge::PerformanceProfile (src/profiles),
// which the rest of the project uses, and its DDS type. ToMsg throws
// InputError naming the field when the profile does not fit the IDL bounds;
// FromMsg expects a sample that passed Validate().
#pragma once

#include "dds/topics.h"
#include "profiles/performance_profile.h"

namespace verge::dds {

msg::PerformanceProfile ToMsg(const PerformanceProfile& profile);
PerformanceProfile FromMsg(const msg::PerformanceProfile& profile);

}  // namespace verge::dds
