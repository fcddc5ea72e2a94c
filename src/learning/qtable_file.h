// The Q-table file: versioned, self-describing (quantisation, actions, K and
// every learning parameter), holding everything needed to resume learning
// exactly (Q values, visit counts k(s,a) and k_s, the number of trials done,
// i.e. the position in the shaping schedule, and the exploration generator's
// state), checksummed and written atomically. See docs/LEARNING.md.
#pragma once

#include <cstdint>
#include <string>

#include "learning/q_learning.h"
#include "vision/fovea.h"

namespace verge {

struct LearnerState {
  QTable table;
  int64_t trials_done = 0;     // position in the shaping schedule
  uint64_t seed = 0;           // base seed: trial i's scene and length derive from (seed, i)
  std::string explorer_rng;    // Explorer::SaveRng()
  std::string scenario;        // name of the scenario trained on (informational)
  // The matcher the table was learned with (key `matcher`; files without it
  // were written before there was a choice and are read as dense).
  MatcherKind matcher = MatcherKind::kDense;
};

inline constexpr int kQTableFileVersion = 1;

void SaveLearnerState(const std::string& path, const LearnerState& state);
// Throws InputError naming `path` if the file is missing, corrupt, truncated,
// of another version, or internally inconsistent.
LearnerState LoadLearnerState(const std::string& path);
// Throws InputError naming `path` if `file` was made with a configuration that
// differs from `wanted` in anything that shapes the table (K, actions, bins,
// state variables).
// Throws InputError naming `path` and both matchers unless `state` was
// learned with `wanted` (a policy learned on one matcher's p, p' is not a
// policy for the other's).
void RequireMatcher(const LearnerState& state, MatcherKind wanted, const std::string& path);
void RequireCompatible(const LearningConfig& file, const LearningConfig& wanted, const std::string& path);

}  // namespace verge
