// Synthetic anytime tasks: a profile from YAML (concave, convex,
// step-shaped, a table, or a profiles file) and outcomes drawn consistently
// with it. The `anytime_task` DDS process and the experiments wrap this.
//
// A state-dependent task has several states, each with its own profile (its
// conditional profile); its overall profile is their mixture, computed from
// the same numbers. Each frame the task draws its state (staying in it with
// probability `state_persistence`), and outcomes follow the state's profile.
#pragma once

#include <yaml-cpp/yaml.h>

#include <random>
#include <string>
#include <vector>

#include "profiles/performance_profile.h"

namespace verge::sched {

// Reads a profiles file as written by `verge evaluate` (profiles/profile_file.h).
// Throws InputError naming the file on any bad content.
std::vector<PerformanceProfile> LoadProfilesYaml(const std::string& path);
// The profile of `task` in `profiles`: of `policy` if given, else the serving
// one, else the only overall one. Throws InputError naming `where`.
PerformanceProfile SelectProfile(const std::vector<PerformanceProfile>& profiles, const std::string& task,
                                 const std::string& policy, const std::string& where);

// A profile from a `profile:` map:
//   shape: concave  r(k) = r_max (1 - exp(-rate k))
//   shape: convex   r(k) = r_max (k / max_k)^power          (power >= 1)
//   shape: step     r(k) = r_low for k < step_k, else r_high
//   shape: table    success: [r(1), r(2), ...]
//   shape: file     file: PATH (relative to `base_dir`), task: NAME, policy: P (optional)
// plus max_k (default 10), sigma_c (columns given success: a number s, used as
// s / sqrt(k), or a list per k; default 3) and trials (default 1000) for the
// accuracy histograms. Unknown keys are errors naming `where`.
PerformanceProfile ProfileFromYaml(const YAML::Node& node, const std::string& where, const std::string& task,
                                   const std::string& base_dir);

struct SyntheticOutcome {
  int cycles_executed = 0;
  bool success = false;
  double final_p_cols = 0.0;
};

class SyntheticTask {
 public:
  struct State {
    std::string condition;
    double probability = 1.0;
    PerformanceProfile profile;
  };

  // Precondition: states non-empty, probabilities > 0 (normalised here).
  SyntheticTask(std::string name, std::vector<State> states, double state_persistence = 0.0,
                double drop_probability = 0.0);
  // Keys: profile | states: [{condition, probability, profile}],
  // state_persistence, drop_probability (each cycle is dropped with it).
  // `node` may hold other keys (the experiment's); only these are read.
  static SyntheticTask FromYaml(const YAML::Node& node, const std::string& where, const std::string& name,
                                const std::string& base_dir);

  const std::string& name() const { return name_; }
  bool state_dependent() const { return states_.size() > 1; }
  // The serving overall profile (the mixture over states).
  const PerformanceProfile& overall_profile() const { return overall_; }
  // The profile conditioned on the current state (condition != "").
  const PerformanceProfile& conditional_profile() const { return states_[state_].profile; }
  size_t state() const { return state_; }
  void DrawState(std::mt19937_64& rng);
  // Does the work of a grant of `cycles`: draws dropped cycles, success with
  // r(executed) of the current state, and the final column from its histogram.
  SyntheticOutcome Execute(int cycles, std::mt19937_64& rng) const;

 private:
  std::string name_;
  std::vector<State> states_;
  PerformanceProfile overall_;
  double persistence_;
  double drop_probability_;
  size_t state_ = 0;
};

// The mixture of `states` (by probability): r and the histograms combine
// linearly; the result is the task's overall, serving profile.
PerformanceProfile MixProfiles(const std::string& task, const std::vector<SyntheticTask::State>& states);

}  // namespace verge::sched
