// vergence_component: learned, time-constrained vergence served to the
// scheduler over DDS. See vergence_app.h and docs/COMPONENTS.md.
#include <CLI/CLI.hpp>

#include <iostream>

#include "common/error.h"
#include "common/log.h"
#include "common/process_main.h"
#include "common/signals.h"
#include "dds/process_flags.h"
#include "vergence_component/vergence_app.h"

int main(int argc, char** argv) {
  using namespace verge;
  signals::Install();  // before any thread: see common/signals.h
  CLI::App app{"vergence_component: executes granted budgets of vergence cycles and publishes its profiles"};
  std::string config_path = DataPath("config/vergence_component.yaml");
  std::optional<std::string> task, bus, qtable, profiles, camera, train_out, train_scenario, train_actions;
  std::vector<std::string> axes;
  std::optional<int> realtime_priority;
  verge::dds::ProcessFlags flags;
  std::optional<int64_t> train_trials, eval_trials;
  bool train = false, train_only = false, online = false;
  app.add_option("--config", config_path, "YAML configuration (deploy/config/vergence_component.yaml)")->capture_default_str();
  app.add_option("--task", task, "task name in profiles, grants, outcomes and telemetry");
  app.add_option("--bus", bus, "CAN transport: udp:127.0.0.1:<local>:<remote> or socketcan:<ifname>");
  app.add_option("--axis", axes, "axis file (repeat; replaces the configured axes)");
  app.add_option("--qtable", qtable, "Q-table file (verge train)");
  app.add_option("--profiles", profiles, "profiles file (verge evaluate)");
  app.add_flag("--train", train, "train on the in-process rig and evaluate first, then serve");
  app.add_flag("--train-only", train_only, "train and evaluate (as --train), write the files and exit");
  app.add_option("--train-trials", train_trials, "training trials with --train");
  app.add_option("--eval-trials", eval_trials, "evaluation trials per policy with --train");
  app.add_option("--train-out", train_out, "folder for the trained qtable.yaml and profiles.yaml");
  app.add_option("--train-scenario", train_scenario, "scenario for --train (default: the procedural one)");
  app.add_option("--train-actions", train_actions, "action set learned with --train: paper (default) or gain");
  app.add_flag("--online-learning", online, "keep learning from the executed grants (off by default)");
  app.add_option("--camera", camera, "dds (StereoFrame topic) or video (camera.video in the configuration)");
  verge::dds::AddProcessFlags(
      app, flags,
      {.clock_skew_help =
           "warn when a peer's timestamps (grants, frames) are off by more than S seconds (default 0.02; 0: off)"});
  app.add_option("--realtime-priority", realtime_priority,
                 "SCHED_FIFO priority 1..99 for every thread (0: default scheduler; field runs)");
  return RunMain("vergence_component", app, argc, argv, [&] {
    component::VergenceConfig c = component::LoadVergenceConfig(config_path);
    if (task) c.task = *task;
    if (bus) c.bus = *bus;
    if (!axes.empty()) c.axes = axes;
    if (qtable) c.qtable = *qtable;
    if (profiles) c.profiles = *profiles;
    if (train) c.train.enabled = true;
    if (train_trials) c.train.trials = *train_trials;
    if (eval_trials) c.train.eval_trials = *eval_trials;
    if (train_out) c.train.out = *train_out;
    if (train_scenario) c.train.scenario = *train_scenario;
    if (train_actions) c.train.actions = *train_actions;
    if (online) c.online.enabled = true;
    if (camera) c.camera_source = *camera;
    if (flags.time_scale) c.time_scale = *flags.time_scale;
    if (flags.clock_skew_tolerance) c.clock_skew_tolerance_s = *flags.clock_skew_tolerance;
    c.dds = verge::dds::ResolveDds(c.dds, flags.dds);
    if (flags.log_level) c.log_level = *flags.log_level;
    if (realtime_priority) c.realtime.priority = *realtime_priority;
    if (train_only) c.train.enabled = true;
    log::Init("vergence_component", c.log_level);
    component::ValidateVergenceConfig(c, config_path + " (with the command line)");
    if (train_only) {
      component::TrainAndEvaluate(c.train, c.task, c.matcher);
      return kExitOk;
    }
    component::VergenceApp vergence(std::move(c));
    return vergence.Run();
  });
}
