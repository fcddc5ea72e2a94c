// The profiles file: the performance profiles `verge evaluate` computes and the
// vergence component publishes over DDS. Versioned, checksummed, atomic
// (common/checksummed_file.h); the scheduler's experiments read it too.
#pragma once

#include <string>
#include <vector>

#include "profiles/performance_profile.h"

namespace verge {

inline constexpr int kProfilesFileVersion = 1;

void SaveProfiles(const std::string& path, const std::vector<PerformanceProfile>& profiles);
// Throws InputError naming `path` (and the profile) on any bad content:
// NaN or out-of-range rates, budgets not numbered 1..K, oversized histograms.
std::vector<PerformanceProfile> LoadProfiles(const std::string& path);

// Checks one profile's numbers; returns "" if valid, else the reason.
std::string ValidateProfile(const PerformanceProfile& p, int max_budgets = 64, int max_hist_bins = 256);

}  // namespace verge
