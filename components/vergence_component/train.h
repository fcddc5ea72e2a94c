// The component's --train mode: learning on the in-process simulated rig.
// This is the one part of the component that uses the simulator (src/rig,
// src/sim): its runtime (vergence_app.*, dds_camera.*) serves the real head
// through HeadAxis and StereoCamera only (tools/check_layering.py, ctest layering_includes).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "learning/qtable_file.h"
#include "profiles/performance_profile.h"
#include "vision/stereo_match.h"

namespace verge::component {

struct TrainConfig {
  bool enabled = false;
  std::string scenario;  // "" = the procedural scenario (no files)
  int64_t trials = 9667;
  int64_t eval_trials = 2000;
  uint64_t seed = 1;
  std::string actions = "paper";  // the action set learned: paper | gain (LearningConfigForActions)
  std::string out;       // qtable.yaml and profiles.yaml go here
};

// Trains on the in-process rig (virtual clock), evaluates the Q-table
// policies (specialised, iterated-1, shortcut-5) and writes
// <out>/qtable.yaml and <out>/profiles.yaml (atomically).
struct Learned {
  std::unique_ptr<LearnerState> learner;
  std::vector<PerformanceProfile> profiles;
};
Learned TrainAndEvaluate(const TrainConfig& train, const std::string& task, MatcherKind matcher);

}  // namespace verge::component
