#include "scheduler/experiment.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <random>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/event_loop.h"
#include "common/yaml_util.h"

namespace verge::sched {

ExperimentSpec ExperimentSpec::Load(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  RejectUnknownKeys(root, {"name", "frames", "seeds", "policies", "compare_conditional", "scheduler", "tasks"}, path);
  ExperimentSpec s;
  s.path = path;
  s.name = YamlGet<std::string>(root, "name", path, std::filesystem::path(path).stem().string());
  s.frames = YamlGet<int>(root, "frames", path, s.frames);
  RequireInRange(s.frames, 1, 1e7, path + ": frames");
  if (root["seeds"]) {
    const YAML::Node n = root["seeds"];
    s.seeds.clear();
    if (n.IsScalar()) {  // a count: seeds 1..n
      const int count = YamlGet<int>(root, "seeds", path);
      RequireInRange(count, 1, 10000, path + ": seeds");
      for (int i = 1; i <= count; ++i) s.seeds.push_back(uint64_t(i));
    } else {
      try {
        s.seeds = n.as<std::vector<uint64_t>>();
      } catch (const YAML::Exception&) {
        throw InputError(path, "'seeds' must be a count or a list of integers");
      }
      if (s.seeds.empty()) throw InputError(path, "'seeds' is empty");
    }
  }
  if (root["policies"]) {
    try {
      s.policies = root["policies"].as<std::vector<std::string>>();
    } catch (const YAML::Exception&) {
      throw InputError(path, "'policies' must be a list of names");
    }
    if (s.policies.empty()) throw InputError(path, "'policies' is empty");
    for (size_t i = 0; i < s.policies.size(); ++i) MakePolicy(s.policies[i], fmt::format("{}: policies[{}]", path, i));
  }
  s.compare_conditional = YamlGet<bool>(root, "compare_conditional", path, false);
  s.scheduler = SchedulerConfig::FromYaml(root["scheduler"], path + ": scheduler");
  const YAML::Node tasks = root["tasks"];
  if (!tasks || !tasks.IsSequence() || tasks.size() == 0) throw InputError(path, "needs a non-empty list 'tasks'");
  const std::string base = std::filesystem::path(path).parent_path().string();
  for (size_t i = 0; i < tasks.size(); ++i) {
    const YAML::Node t = tasks[i];
    const std::string where = fmt::format("{}: tasks[{}]", path, i);
    RejectUnknownKeys(t, {"name", "weight", "required_success", "deadline_s", "max_k", "profile", "states",
                          "state_persistence", "drop_probability", "join_s", "leave_s", "lost_s"},
                      where);
    const std::string name = YamlGet<std::string>(t, "name", where);
    for (const auto& other : s.tasks)
      if (other.task.name() == name) throw InputError(where, "duplicate task name '" + name + "'");
    ExperimentTask et{SyntheticTask::FromYaml(t, where, name, base), {}, 0.0};
    et.request.task = name;
    et.request.weight = RequireInRange(YamlGet<double>(t, "weight", where, 1.0), 0, 1e6, where + ": weight");
    if (t["required_success"])
      et.request.required_success = RequireInRange(YamlGet<double>(t, "required_success", where), 0, 1, where + ": required_success");
    if (t["deadline_s"])
      et.request.deadline_after_frame_start_s = RequireInRange(YamlGet<double>(t, "deadline_s", where), 0, 1e6, where + ": deadline_s");
    et.request.max_k = YamlGet<int>(t, "max_k", where, -1);
    RequireInRange(et.request.max_k, -1, s.scheduler.max_k, where + ": max_k");
    et.join_s = RequireInRange(YamlGet<double>(t, "join_s", where, 0.0), 0, 1e9, where + ": join_s");
    if (t["leave_s"]) et.leave_s = RequireInRange(YamlGet<double>(t, "leave_s", where), 0, 1e9, where + ": leave_s");
    if (t["lost_s"]) et.lost_s = RequireInRange(YamlGet<double>(t, "lost_s", where), 0, 1e9, where + ": lost_s");
    if (et.task.overall_profile().max_k() > s.scheduler.max_k)
      throw InputError(where, fmt::format("profile has K = {} > scheduler max_k {}", et.task.overall_profile().max_k(), s.scheduler.max_k));
    s.tasks.push_back(std::move(et));
  }
  return s;
}

namespace {

struct RunOutput {
  std::vector<FrameRecord> frames;
  int64_t calibration_flags = 0;
};

// One (policy, profiles, seed) run on a virtual clock.
// long: one run's set-up, its frame loop and its tally, in the order the
// virtual clock runs them.
RunOutput RunOne(const ExperimentSpec& spec, const std::string& policy, bool conditional, uint64_t seed) {
  auto loop = EventLoop::MakeVirtual();
  SchedulerConfig cfg = spec.scheduler;
  cfg.policy = policy;
  cfg.use_conditional_profiles = conditional;
  SchedulerCore core(cfg);
  RunOutput out;
  core.SetFrameSink([&](const FrameRecord& f) { out.frames.push_back(f); });

  const size_t n = spec.tasks.size();
  std::vector<SyntheticTask> tasks;
  std::vector<std::mt19937_64> state_rng, outcome_rng;
  std::vector<bool> alive(n, false);
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < n; ++i) {
    tasks.push_back(spec.tasks[i].task);
    state_rng.emplace_back(seed * 1000003ULL + i * 7919ULL + 1);
    outcome_rng.emplace_back(seed * 2000029ULL + i * 104729ULL + 2);
    index[tasks[i].name()] = i;
  }
  std::map<GrantId, EventLoop::TimerId> pending;
  std::map<GrantId, size_t> grant_task;
  std::function<void()> pump = [&] {
    for (const CycleGrant& g : core.TakeGrants()) {
      if (auto it = pending.find(g.id); it != pending.end()) {
        loop->Cancel(it->second);
        pending.erase(it);
      }
      const size_t i = index.at(g.task);
      if (g.cycles == 0 || !alive[i]) continue;
      grant_task[g.id] = i;
      pending[g.id] = loop->CallAt(g.deadline_s, [&, g, i] {
        pending.erase(g.id);
        const SyntheticOutcome o = tasks[i].Execute(g.cycles, outcome_rng[i]);
        core.OnOutcome({g.task, g.id, o.cycles_executed, o.success, o.final_p_cols}, loop->Now());
        pump();
      });
    }
  };
  // A task that left or died reports no more outcomes.
  auto stop_task = [&](size_t i) {
    alive[i] = false;
    for (auto it = pending.begin(); it != pending.end();) {
      if (grant_task[it->first] == i) {
        loop->Cancel(it->second);
        it = pending.erase(it);
      } else {
        ++it;
      }
    }
  };
  for (size_t i = 0; i < n; ++i) {
    const ExperimentTask& et = spec.tasks[i];
    loop->CallAt(et.join_s, [&, i] {
      alive[i] = true;
      core.OnProfile(tasks[i].overall_profile(), loop->Now());
      core.OnRequest(spec.tasks[i].request, loop->Now());
      pump();
    });
    if (std::isfinite(et.leave_s))
      loop->CallAt(et.leave_s, [&, i] {
        stop_task(i);
        core.OnTaskLeft(tasks[i].name(), loop->Now());
        pump();
      });
    if (std::isfinite(et.lost_s))
      loop->CallAt(et.lost_s, [&, i] {
        stop_task(i);
        core.OnLivelinessLost(tasks[i].name(), loop->Now());
        pump();
      });
  }
  const double len = cfg.frame_length_s();
  for (int f = 0; f < spec.frames; ++f) {
    loop->CallAt(f * len, [&] {
      for (size_t i = 0; i < n; ++i) {
        if (!alive[i] || !tasks[i].state_dependent()) continue;
        tasks[i].DrawState(state_rng[i]);
        if (conditional) core.OnProfile(tasks[i].conditional_profile(), loop->Now());
      }
      core.OnTime(loop->Now());
      pump();
    });
  }
  loop->RunUntil([] { return false; }, spec.frames * len + 1e-9);
  core.Finish();
  out.calibration_flags = static_cast<int64_t>(core.calibration().flagged_tasks().size());
  return out;
}

void MeanCi(const std::vector<double>& v, double& mean, double& lo, double& hi) {
  mean = lo = hi = 0;
  if (v.empty()) return;
  for (double x : v) mean += x;
  mean /= double(v.size());
  double var = 0;
  for (double x : v) var += (x - mean) * (x - mean);
  var = v.size() > 1 ? var / double(v.size() - 1) : 0.0;
  const double half = 1.96 * std::sqrt(var / double(v.size()));
  lo = mean - half;
  hi = mean + half;
}

}  // namespace

ExperimentResult RunExperiment(const ExperimentSpec& spec) {
  // "default": conditional profiles used when published (the scheduler's
  // default); with compare_conditional, "conditional" against "overall".
  std::vector<std::string> variants{spec.compare_conditional ? "conditional" : "default"};
  if (spec.compare_conditional) variants.push_back("overall");
  std::vector<FrameSample> frames;
  std::map<std::string, int64_t> flags;
  for (const auto& policy : spec.policies) {
    for (const auto& variant : variants) {
      for (uint64_t seed : spec.seeds) {
        RunOutput run = RunOne(spec, policy, variant != "overall", seed);
        flags[policy + "/" + variant] += run.calibration_flags;
        for (const FrameRecord& f : run.frames) frames.push_back({policy, variant, seed, f});
      }
    }
  }
  return SummariseFrames(std::move(frames), flags);
}

ExperimentResult SummariseFrames(std::vector<FrameSample> frames, const std::map<std::string, int64_t>& flags) {
  ExperimentResult result;
  std::vector<std::pair<std::string, std::string>> keys;  // (policy, profiles), first appearance
  for (const auto& f : frames) {
    const std::pair<std::string, std::string> k{f.policy, f.profiles};
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  }
  std::map<std::pair<std::string, std::string>, std::map<std::pair<uint64_t, uint64_t>, double>> realised_by_key;
  for (const auto& [policy, variant] : keys) {
    PolicyResult s;
    s.policy = policy;
    s.profiles = variant;
    std::vector<double> realised, decision;
    for (const FrameSample& fs : frames) {
      if (fs.policy != policy || fs.profiles != variant) continue;
      const FrameRecord& f = fs.record;
      realised.push_back(f.realised_utility);
      realised_by_key[{policy, variant}][{fs.seed, f.frame}] = f.realised_utility;
      s.predicted_mean += f.predicted_utility;
      s.requirements += f.requirements;
      s.requirements_met += f.requirements_met;
      s.deadline_misses += f.deadline_misses;
      s.shortened += f.shortened;
      s.grants += f.grants;
      decision.insert(decision.end(), f.decision_us.begin(), f.decision_us.end());
    }
    if (auto it = flags.find(policy + "/" + variant); it != flags.end()) s.calibration_flags = it->second;
    s.frames = static_cast<int64_t>(realised.size());
    if (s.frames) s.predicted_mean /= double(s.frames);
    MeanCi(realised, s.realised_mean, s.realised_ci_low, s.realised_ci_high);
    if (!decision.empty()) {
      std::sort(decision.begin(), decision.end());
      for (double d : decision) s.decision_us_mean += d;
      s.decision_us_mean /= double(decision.size());
      s.decision_us_p99 = decision[std::min(decision.size() - 1, size_t(0.99 * double(decision.size())))];
      s.decision_us_max = decision.back();
    }
    result.summaries.push_back(s);
  }
  for (PolicyResult& cs : result.summaries) {
    if (cs.profiles != "conditional") continue;
    const auto o = realised_by_key.find({cs.policy, "overall"});
    if (o == realised_by_key.end()) continue;
    std::vector<double> diff;
    for (const auto& [key, c] : realised_by_key[{cs.policy, "conditional"}])
      if (auto it = o->second.find(key); it != o->second.end()) diff.push_back(c - it->second);
    double m, lo, hi;
    MeanCi(diff, m, lo, hi);
    cs.gain_mean = m;
    cs.gain_ci_low = lo;
    cs.gain_ci_high = hi;
  }
  result.frames = std::move(frames);
  return result;
}

std::string FormatExperimentTable(const ExperimentSpec& spec, const ExperimentResult& r) {
  std::string out = fmt::format("experiment {}: {} tasks, {} frames x {} seeds, H = {} slots of {} s, utility {}\n",
                                spec.name, spec.tasks.size(), spec.frames, spec.seeds.size(), spec.scheduler.horizon_slots,
                                spec.scheduler.period_s, spec.scheduler.utility.Describe());
  out += fmt::format("{:<18} {:<11} {:>28} {:>9} {:>14} {:>9} {:>9} {:>20} {:>6}\n", "policy", "profiles",
                     "realised/frame (95% CI)", "predicted", "requirements", "deadline", "shortened",
                     "decision us mean/p99", "calib");
  out += fmt::format("{:<18} {:<11} {:>28} {:>9} {:>14} {:>9} {:>9} {:>20} {:>6}\n", "", "", "", "", "met", "misses",
                     "grants", "", "flags");
  for (const auto& s : r.summaries) {
    out += fmt::format("{:<18} {:<11} {:>28} {:>9.4f} {:>14} {:>9} {:>9} {:>20} {:>6}\n", s.policy, s.profiles,
                       fmt::format("{:.4f} [{:.4f}, {:.4f}]", s.realised_mean, s.realised_ci_low, s.realised_ci_high),
                       s.predicted_mean,
                       s.requirements ? fmt::format("{}/{} ({:.0f}%)", s.requirements_met, s.requirements,
                                                    100.0 * double(s.requirements_met) / double(s.requirements))
                                      : std::string("-"),
                       s.deadline_misses, s.shortened, fmt::format("{:.1f}/{:.1f}", s.decision_us_mean, s.decision_us_p99),
                       s.calibration_flags);
  }
  bool any_gain = false;
  for (const auto& s : r.summaries) {
    if (!s.gain_mean) continue;
    if (!any_gain) out += "conditional profiles over overall profiles (realised utility per frame, paired by seed and frame):\n";
    any_gain = true;
    out += fmt::format("  {:<18} gain {:+.4f} [{:+.4f}, {:+.4f}]\n", s.policy, *s.gain_mean, *s.gain_ci_low, *s.gain_ci_high);
  }
  return out;
}

void WriteExperimentCsv(const ExperimentResult& r, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, "cannot create folder: " + ec.message());
  std::string s =
      "policy,profiles,frames,realised_mean,realised_ci_low,realised_ci_high,predicted_mean,requirements,"
      "requirements_met,deadline_misses,shortened,grants,decision_us_mean,decision_us_p99,decision_us_max,"
      "calibration_flags,gain_mean,gain_ci_low,gain_ci_high\n";
  for (const auto& x : r.summaries) {
    s += fmt::format("{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{},{},{},{},{},{:.3f},{:.3f},{:.3f},{},{},{},{}\n", x.policy,
                     x.profiles, x.frames, x.realised_mean, x.realised_ci_low, x.realised_ci_high, x.predicted_mean,
                     x.requirements, x.requirements_met, x.deadline_misses, x.shortened, x.grants, x.decision_us_mean,
                     x.decision_us_p99, x.decision_us_max, x.calibration_flags,
                     x.gain_mean ? fmt::format("{:.6f}", *x.gain_mean) : "", x.gain_ci_low ? fmt::format("{:.6f}", *x.gain_ci_low) : "",
                     x.gain_ci_high ? fmt::format("{:.6f}", *x.gain_ci_high) : "");
  }
  WriteFileAtomic(dir + "/summary.csv", s);
  std::string f = "policy,profiles,seed,frame,predicted,realised,requirements,requirements_met,deadline_misses,shortened,grants,plans\n";
  for (const auto& x : r.frames) {
    const FrameRecord& fr = x.record;
    f += fmt::format("{},{},{},{},{:.6f},{:.6f},{},{},{},{},{},{}\n", x.policy, x.profiles, x.seed, fr.frame,
                     fr.predicted_utility, fr.realised_utility, fr.requirements, fr.requirements_met, fr.deadline_misses,
                     fr.shortened, fr.grants, fr.plans);
  }
  WriteFileAtomic(dir + "/frames.csv", f);
}

}  // namespace verge::sched
