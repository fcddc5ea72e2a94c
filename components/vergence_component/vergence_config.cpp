// deploy/config/vergence_component.yaml: loading and checks.
#include <filesystem>

#include "common/error.h"
#include "common/yaml_util.h"
#include "learning/q_learning.h"
#include "dds/validate.h"
#include "vergence_component/vergence_app.h"

namespace verge::component {
namespace fs = std::filesystem;

namespace {

// A source that names a device or a pipeline stays as it is; a file is resolved.
std::string ResolveSource(const std::string& base_dir, const std::string& s) {
  const bool device = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (device || s.find('!') != std::string::npos || s.rfind("/dev/", 0) == 0) return s;
  return ResolvePath(base_dir, s);
}

}  // namespace

void ValidateVergenceConfig(const VergenceConfig& c, const std::string& where) {
  if (std::string why = dds::CheckName("task", c.task, false); !why.empty()) throw InputError(where, why);
  RequireInRange(c.time_scale, 0.01, 1000.0, where + ": time_scale");
  RequireInRange(c.dds.domain_id, 0, 232, where + ": domain");
  RequireInRange(c.boot_wait_s, 0.1, 600.0, where + ": boot_wait_s");
  RequireInRange(c.sync_period_s, 0.0, 1.0, where + ": sync_period_s");
  if (c.axes.empty()) throw InputError(where, "'axes' lists no axis file");
  if (!c.train.enabled && (c.qtable.empty() || c.profiles.empty())) {
    throw InputError(where, "give 'qtable' and 'profiles', or enable training (train.enabled / --train)");
  }
  if (c.train.enabled) {
    RequireInRange(static_cast<double>(c.train.trials), 1, 1e7, where + ": train.trials");
    RequireInRange(static_cast<double>(c.train.eval_trials), 1, 1e7, where + ": train.eval_trials");
    if (c.train.out.empty()) throw InputError(where, "train.out: no output folder");
  }
  if (c.camera_source != "dds" && c.camera_source != "video") {
    throw InputError(where, "camera.source must be 'dds' or 'video', got '" + c.camera_source + "'");
  }
  RequireInRange(c.sync_tolerance_s, 0.0, 1.0, where + ": camera.sync_tolerance_s");
  dds::CheckClockSkewTolerance(c.clock_skew_tolerance_s, where + ": clock_skew_tolerance_s");
  RequireInRange(c.executor.tick_period_s, 0.01, 60.0, where + ": executor.tick_period_s");
  RequireInRange(c.executor.move_timeout_s, 0.01, 60.0, where + ": executor.move_timeout_s");
  RequireInRange(c.executor.frame_timeout_s, 0.01, 10.0, where + ": camera.frame_timeout_s");
  ActionSetByName(c.train.actions, 1.0, where + ": train.actions");  // an unknown name is refused here
  RequireInRange(c.online.min_alpha, 0.0, 1.0, where + ": online_learning.min_alpha");
  RequireInRange(c.online.checkpoint_every, 1, 1e6, where + ": online_learning.checkpoint_every");
  RequireInRange(c.online.window, 1, 1e6, where + ": online_learning.window");
  RequireInRange(c.online.min_trials, 1, 1e6, where + ": online_learning.min_trials");
  RequireInRange(c.online.republish_min_interval_s, 0.0, 86400.0, where + ": online_learning.republish_min_interval_s");
  if (c.grants.scheduler_participant.empty() || c.grants.scheduler_participant.size() > 255) {
    throw InputError(where, "grants.scheduler_participant: must name the scheduler's DDS participant (1..255 characters)");
  }
  RequireInRange(c.grants.period_tolerance, 0.0, 1.0, where + ": grants.period_tolerance");
  RequireInRange(c.grants.max_duration_s, 0.01, 86400.0, where + ": grants.max_duration_s");
  RequireInRange(c.grants.max_start_ahead_s, 0.0, 86400.0, where + ": grants.max_start_ahead_s");
  RequireInRange(c.grants.max_pending, 1, 4096, where + ": grants.max_pending");
  ValidateRealtimeConfig(c.realtime, where);
  RequireInRange(c.opencv_threads, 0, 64, where + ": opencv_threads");
}

// long: one block per key of the configuration (docs/COMPONENTS.md), in its order.
VergenceConfig LoadVergenceConfig(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  const std::string dir = fs::path(path).parent_path().string();
  if (root["vergence_dynamics"]) {
    throw InputError(path, "vergence_dynamics is a key of sim_head (the drive emulator's dynamics); the component "
                           "moves each drive with its axis file's profile");
  }
  RejectUnknownKeys(root, {"task", "bus", "time_scale", "domain", "qos_profile", "axes", "boot_wait_s", "clock_skew_tolerance_s",
                           "sync_period_s", "qtable", "profiles", "train", "camera", "executor", "online_learning", "grants",
                           "realtime", "opencv_threads", "log_level", "matcher"},
                    path);
  VergenceConfig c;
  c.task = YamlGet<std::string>(root, "task", path, c.task);
  c.bus = YamlGet<std::string>(root, "bus", path, c.bus);
  c.time_scale = YamlGet<double>(root, "time_scale", path, 1.0);
  dds::ReadDdsKeys(root, path, c.dds);
  c.axes = YamlPathList(root, "axes", path, dir);
  c.boot_wait_s = YamlGet<double>(root, "boot_wait_s", path, c.boot_wait_s);
  c.sync_period_s = YamlGet<double>(root, "sync_period_s", path, c.sync_period_s);
  c.clock_skew_tolerance_s = YamlGet<double>(root, "clock_skew_tolerance_s", path, c.clock_skew_tolerance_s);
  c.qtable = ResolvePath(dir, YamlGet<std::string>(root, "qtable", path, std::string()));
  c.profiles = ResolvePath(dir, YamlGet<std::string>(root, "profiles", path, std::string()));
  c.matcher = ParseMatcherKind(YamlGet<std::string>(root, "matcher", path, "dense"), path + ": matcher");
  if (const auto t = root["train"]) {
    const std::string w = path + ": train";
    RejectUnknownKeys(t, {"enabled", "scenario", "trials", "eval_trials", "seed", "actions", "out"}, w);
    c.train.enabled = YamlGet<bool>(t, "enabled", w, false);
    c.train.scenario = ResolvePath(dir, YamlGet<std::string>(t, "scenario", w, std::string()));
    c.train.trials = YamlGet<int64_t>(t, "trials", w, c.train.trials);
    c.train.eval_trials = YamlGet<int64_t>(t, "eval_trials", w, c.train.eval_trials);
    c.train.seed = YamlGet<uint64_t>(t, "seed", w, c.train.seed);
    c.train.actions = YamlGet<std::string>(t, "actions", w, c.train.actions);
    c.train.out = ResolvePath(dir, YamlGet<std::string>(t, "out", w, std::string()));
  }
  if (const auto cam = root["camera"]) {
    const std::string w = path + ": camera";
    RejectUnknownKeys(cam, {"source", "frame_timeout_s", "sync_tolerance_s", "video"}, w);
    c.camera_source = YamlGet<std::string>(cam, "source", w, c.camera_source);
    c.executor.frame_timeout_s = YamlGet<double>(cam, "frame_timeout_s", w, c.executor.frame_timeout_s);
    c.sync_tolerance_s = YamlGet<double>(cam, "sync_tolerance_s", w, c.sync_tolerance_s);
    if (const auto v = cam["video"]) {
      const std::string wv = w + ".video";
      RejectUnknownKeys(v, {"left", "right", "calibration_left", "calibration_right", "sync_tolerance_s", "rate_hz",
                            "loop"},
                        wv);
      c.video.left = ResolveSource(dir, YamlGet<std::string>(v, "left", wv));
      c.video.right = ResolveSource(dir, YamlGet<std::string>(v, "right", wv));
      c.video.calibration_left = ResolvePath(dir, YamlGet<std::string>(v, "calibration_left", wv, std::string()));
      c.video.calibration_right = ResolvePath(dir, YamlGet<std::string>(v, "calibration_right", wv, std::string()));
      c.video.sync_tolerance_s = YamlGet<double>(v, "sync_tolerance_s", wv, c.video.sync_tolerance_s);
      c.video.rate_hz = YamlGet<double>(v, "rate_hz", wv, c.video.rate_hz);
      c.video.loop_files = YamlGet<bool>(v, "loop", wv, false);
    }
  }
  if (const auto e = root["executor"]) {
    const std::string w = path + ": executor";
    RejectUnknownKeys(e, {"tick_period_s", "move_timeout_s", "setpoint_timeout_s"}, w);
    c.executor.tick_period_s = YamlGet<double>(e, "tick_period_s", w, c.executor.tick_period_s);
    c.executor.move_timeout_s = YamlGet<double>(e, "move_timeout_s", w, c.executor.move_timeout_s);
    c.executor.setpoint_timeout_s = YamlGet<double>(e, "setpoint_timeout_s", w, c.executor.setpoint_timeout_s);
  }
  if (const auto o = root["online_learning"]) {
    const std::string w = path + ": online_learning";
    RejectUnknownKeys(o, {"enabled", "min_alpha", "checkpoint", "checkpoint_every", "window", "min_trials",
                          "republish_min_interval_s"},
                      w);
    c.online.enabled = YamlGet<bool>(o, "enabled", w, false);
    c.online.min_alpha = YamlGet<double>(o, "min_alpha", w, c.online.min_alpha);
    c.online.checkpoint = ResolvePath(dir, YamlGet<std::string>(o, "checkpoint", w, std::string()));
    c.online.checkpoint_every = YamlGet<int>(o, "checkpoint_every", w, c.online.checkpoint_every);
    c.online.window = YamlGet<int>(o, "window", w, c.online.window);
    c.online.min_trials = YamlGet<int>(o, "min_trials", w, c.online.min_trials);
    c.online.republish_min_interval_s =
        YamlGet<double>(o, "republish_min_interval_s", w, c.online.republish_min_interval_s);
  }
  if (const auto g = root["grants"]) {
    const std::string w = path + ": grants";
    RejectUnknownKeys(g, {"scheduler_participant", "period_tolerance", "max_duration_s", "max_start_ahead_s",
                          "max_pending"},
                      w);
    c.grants.scheduler_participant = YamlGet<std::string>(g, "scheduler_participant", w, c.grants.scheduler_participant);
    c.grants.period_tolerance = YamlGet<double>(g, "period_tolerance", w, c.grants.period_tolerance);
    c.grants.max_duration_s = YamlGet<double>(g, "max_duration_s", w, c.grants.max_duration_s);
    c.grants.max_start_ahead_s = YamlGet<double>(g, "max_start_ahead_s", w, c.grants.max_start_ahead_s);
    c.grants.max_pending = YamlGet<int>(g, "max_pending", w, c.grants.max_pending);
  }
  if (const auto r = root["realtime"]) {
    const std::string w = path + ": realtime";
    RejectUnknownKeys(r, {"priority", "lock_memory"}, w);
    c.realtime.priority = YamlGet<int>(r, "priority", w, c.realtime.priority);
    c.realtime.lock_memory = YamlGet<bool>(r, "lock_memory", w, c.realtime.lock_memory);
  }
  c.opencv_threads = YamlGet<int>(root, "opencv_threads", path, c.opencv_threads);
  c.log_level = YamlGet<std::string>(root, "log_level", path, std::string());
  return c;
}

}  // namespace verge::component
