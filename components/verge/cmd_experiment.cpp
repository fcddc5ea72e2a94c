// `verge experiment FILE.yaml`: a scheduler-policy experiment on the
// virtual clock, with the same allocation code as the scheduler process.
// Prints a table per policy, writes summary.csv / frames.csv and plots.
//
// With --live the same experiment runs against the multi-process deployment:
// for every policy (and profile variant, and seed) a scheduler process and one
// anytime_task process per task on a private DDS domain, the arrival pattern
// played in (scaled) real time (join_s: start, leave_s: SIGTERM, the task
// leaves; lost_s: SIGKILL, the task dies), and the table built from the
// scheduler's frame log. With --attach the tasks are already running on
// --domain (e.g. launched by verge_launch) and only the scheduler is started.
#include <signal.h>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <thread>

#include "cli.h"
#include "common/child_process.h"
#include "common/error.h"
#include "common/yaml_util.h"
#include "dds/process_flags.h"
#include "scheduler/experiment.h"
#include "scheduler/frame_log.h"

namespace {

namespace fs = std::filesystem;
using verge::ChildProcess;
using verge::InputError;
using namespace verge::sched;

struct LiveOptions {
  bool attach = false;
  int domain = -1;
  double time_scale = 10.0;
  std::string bin_dir;
  double first_frame_s = 1.0;  // scheduler clock; set to one wall second for discovery
};

std::string SelfBinDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

// Profiles read from files name them relative to the experiment file: make
// them absolute, since the task's configuration lives elsewhere.
void AbsoluteProfileFiles(YAML::Node node, const fs::path& base) {
  if (!node.IsMap()) return;
  if (node["profile"] && node["profile"].IsMap() && node["profile"]["shape"] &&
      node["profile"]["shape"].as<std::string>() == "file" && node["profile"]["file"]) {
    const fs::path f = node["profile"]["file"].as<std::string>();
    if (f.is_relative()) node["profile"]["file"] = (base / f).lexically_normal().string();
  }
  if (node["states"] && node["states"].IsSequence())
    for (size_t i = 0; i < node["states"].size(); ++i) AbsoluteProfileFiles(node["states"][i], base);
}

void WriteYaml(const fs::path& path, const YAML::Node& node) {
  std::ofstream out(path);
  out << node << "\n";
  if (!out) throw InputError(path.string(), "cannot be written");
}

// One live run: returns its frames (read back from the scheduler's frame log)
// and the tasks flagged by calibration (from the scheduler's last log line).
// long: one live run start to end (configs, processes, the wait, reading the
// frame log back), in the order the processes must start and stop.
std::vector<FrameRecord> RunLiveOnce(const ExperimentSpec& spec, const YAML::Node& root, const std::string& policy,
                                     bool conditional, uint64_t seed, const LiveOptions& opt, const fs::path& dir,
                                     int64_t& flags) {
  fs::create_directories(dir);
  const double len = spec.scheduler.frame_length_s();
  YAML::Node sched_root;
  sched_root["scheduler"] = root["scheduler"] ? YAML::Clone(root["scheduler"]) : YAML::Node(YAML::NodeType::Map);
  sched_root["scheduler"]["policy"] = policy;
  sched_root["scheduler"]["use_conditional_profiles"] = conditional;
  sched_root["first_frame_s"] = opt.first_frame_s;
  WriteYaml(dir / "scheduler.yaml", sched_root);

  const double wall_s = (opt.first_frame_s + spec.frames * len) / opt.time_scale;
  const std::string domain = std::to_string(opt.domain), scale = fmt::format("{}", opt.time_scale);
  const std::string safety = fmt::format("{:.0f}", 2 * wall_s + 30);
  const std::vector<std::string> env{"SKIP_DEFAULT_XML_FILE=1"};
  ChildProcess scheduler({opt.bin_dir + "/scheduler", "--config", (dir / "scheduler.yaml").string(), "--domain", domain,
                   "--time-scale", scale, "--frames", std::to_string(spec.frames), "--csv", (dir / "frames.csv").string(),
                   "--duration", safety, "--log-level", "info"},
                  (dir / "scheduler.log").string(), env);

  // The arrival pattern, in wall seconds after the scheduler's start.
  struct Event {
    double at_s;
    size_t task;
    int what;  // 0 start, 1 leave (SIGTERM), 2 die (SIGKILL)
  };
  std::vector<Event> events;
  std::vector<fs::path> configs;
  const fs::path base = fs::absolute(spec.path).parent_path();
  if (!opt.attach) {
    for (size_t i = 0; i < spec.tasks.size(); ++i) {
      const ExperimentTask& et = spec.tasks[i];
      const YAML::Node t = root["tasks"][i];
      YAML::Node c(YAML::NodeType::Map);
      for (const char* key : {"weight", "required_success", "max_k", "profile", "states", "state_persistence",
                              "drop_probability"})
        if (t[key]) c[key] = YAML::Clone(t[key]);
      AbsoluteProfileFiles(c, base);
      c["task"] = et.task.name();
      c["seed"] = seed * 1000 + i + 1;
      c["state_period_s"] = len;  // a new state every frame, as in-process
      configs.push_back(dir / fmt::format("task_{}.yaml", i));
      WriteYaml(configs.back(), c);
      // Tasks present from the start start with the scheduler (discovery
      // takes a few hundred ms); later ones at their time, so they join that
      // much late.
      events.push_back({et.join_s > 0 ? (opt.first_frame_s + et.join_s) / opt.time_scale : 0.0, i, 0});
      if (std::isfinite(et.leave_s)) events.push_back({(opt.first_frame_s + et.leave_s) / opt.time_scale, i, 1});
      if (std::isfinite(et.lost_s)) events.push_back({(opt.first_frame_s + et.lost_s) / opt.time_scale, i, 2});
    }
  }
  std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.at_s < b.at_s; });
  std::vector<std::unique_ptr<ChildProcess>> tasks(spec.tasks.size());
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  size_t next = 0;
  while (scheduler.running() && elapsed() < 2 * wall_s + 35) {
    while (next < events.size() && events[next].at_s <= elapsed()) {
      const Event& e = events[next++];
      if (e.what == 0) {
        tasks[e.task] = std::make_unique<ChildProcess>(
            std::vector<std::string>{opt.bin_dir + "/anytime_task", "--config", configs[e.task].string(), "--domain",
                                     domain, "--time-scale", scale, "--duration", safety},
            (dir / fmt::format("task_{}.log", e.task)).string(), env);
      } else if (tasks[e.task]) {
        tasks[e.task]->Signal(e.what == 1 ? SIGTERM : SIGKILL);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (scheduler.running()) {
    scheduler.Signal(SIGTERM);
    scheduler.Wait(5.0);
  }
  for (auto& t : tasks)
    if (t) t->Signal(SIGTERM);
  for (auto& t : tasks)
    if (t) t->Wait(3.0);
  tasks.clear();  // SIGKILL what is left

  std::ifstream log(dir / "scheduler.log");
  std::stringstream ss;
  ss << log.rdbuf();
  const std::string text = ss.str();
  std::smatch m;
  static const std::regex flagged_re("calibration_flagged=([^\" ]*)");
  flags = 0;
  if (std::regex_search(text, m, flagged_re) && m[1] != "-") flags = 1 + std::count(m[1].first, m[1].second, ',');
  if (!fs::exists(dir / "frames.csv"))
    throw std::runtime_error("the scheduler wrote no frame log; see " + (dir / "scheduler.log").string());
  return ReadFrameLog((dir / "frames.csv").string());
}

ExperimentResult RunLive(const ExperimentSpec& spec, const LiveOptions& opt, const std::string& out_dir) {
  const YAML::Node root = verge::LoadYamlFile(spec.path);
  for (const auto& t : spec.tasks)
    if (t.request.deadline_after_frame_start_s)
      std::cerr << "note: task " << t.task.name() << ": deadline_s is not offered by anytime_task; ignored live\n";
  std::vector<std::string> variants{spec.compare_conditional ? "conditional" : "default"};
  if (spec.compare_conditional) variants.push_back("overall");
  std::vector<FrameSample> frames;
  std::map<std::string, int64_t> flags;
  const double run_s = (opt.first_frame_s + spec.frames * spec.scheduler.frame_length_s()) / opt.time_scale;
  std::cerr << fmt::format("live: {} runs of about {:.0f} s each on DDS domain {} (time scale {})\n",
                           spec.policies.size() * variants.size() * spec.seeds.size(), run_s, opt.domain, opt.time_scale);
  for (const auto& policy : spec.policies) {
    for (const auto& variant : variants) {
      for (uint64_t seed : spec.seeds) {
        const fs::path dir = fs::path(out_dir) / "live" / fmt::format("{}_{}_{}", policy, variant, seed);
        int64_t f = 0;
        const auto records = RunLiveOnce(spec, root, policy, variant != "overall", seed, opt, dir, f);
        flags[policy + "/" + variant] += f;
        for (const auto& r : records) frames.push_back({policy, variant, seed, r});
        std::cerr << fmt::format("live: {} {} seed {}: {} frames (logs in {})\n", policy, variant, seed, records.size(),
                                 dir.string());
      }
    }
  }
  return SummariseFrames(std::move(frames), flags);
}

verge::cli::Registrar reg("experiment", [](CLI::App& app) {
  auto* cmd = app.add_subcommand("experiment", "Compare scheduler policies on an experiment file (deploy/experiments/)");
  auto file = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>();
  auto frames = std::make_shared<int>(0);
  auto seeds = std::make_shared<int>(0);
  auto no_plots = std::make_shared<bool>(false);
  auto live = std::make_shared<bool>(false);
  auto live_opt = std::make_shared<LiveOptions>();
  cmd->add_option("file", *file, "experiment YAML file")->required();
  cmd->add_option("--out", *out_dir, "folder for summary.csv, frames.csv and plots (default out/experiments/<name>)");
  cmd->add_option("--frames", *frames, "override the number of frames");
  cmd->add_option("--seeds", *seeds, "override the seeds with 1..N");
  cmd->add_flag("--no-plots", *no_plots, "write the CSV files but no plots");
  cmd->add_flag("--live", *live,
                "run against the multi-process deployment: a scheduler and anytime_task processes over DDS "
                "(instead of in-process on the virtual clock)");
  cmd->add_flag("--attach", live_opt->attach,
                "with --live: the tasks already run on --domain; start only the scheduler");
  cmd->add_option("--domain", live_opt->domain, "with --live: DDS domain (default: a private one from the pid)")
      ->check(CLI::Range(0, 232));
  cmd->add_option("--time-scale", live_opt->time_scale, "with --live: clock seconds per wall second (default 10)");
  cmd->add_option("--bin-dir", live_opt->bin_dir, "with --live: folder of scheduler and anytime_task (default: verge's)");
  cmd->callback([=] {
    verge::sched::ExperimentSpec spec = verge::sched::ExperimentSpec::Load(*file);
    if (*frames < 0) throw verge::InputError("--frames", "must be positive");
    if (*frames > 0) spec.frames = *frames;
    if (*seeds < 0) throw verge::InputError("--seeds", "must be positive");
    if (*seeds > 0) {
      spec.seeds.clear();
      for (int i = 1; i <= *seeds; ++i) spec.seeds.push_back(uint64_t(i));
    }
    const std::string dir = out_dir->empty() ? "out/experiments/" + spec.name : *out_dir;
    verge::sched::ExperimentResult result;
    if (*live) {
      LiveOptions opt = *live_opt;
      verge::dds::CheckTimeScale(opt.time_scale, "--time-scale");
      if (opt.attach && opt.domain < 0) throw verge::InputError("--attach", "needs --domain of the running deployment");
      if (opt.domain < 0) opt.domain = 1 + static_cast<int>(::getpid() % 230);
      opt.first_frame_s = opt.time_scale;  // one wall second for discovery
      if (opt.bin_dir.empty()) opt.bin_dir = SelfBinDir();
      for (const char* exe : {"scheduler", "anytime_task"})
        if (::access((opt.bin_dir + "/" + exe).c_str(), X_OK) != 0)
          throw verge::InputError("--bin-dir", fmt::format("no executable {} in '{}'", exe, opt.bin_dir));
      result = RunLive(spec, opt, dir);
      std::cout << "live deployment (scheduler + anytime_task processes over DDS, time scale " << opt.time_scale
                << ", domain " << opt.domain << ")\n";
    } else {
      result = verge::sched::RunExperiment(spec);
    }
    std::cout << verge::sched::FormatExperimentTable(spec, result);
    verge::sched::WriteExperimentCsv(result, dir);
    std::cout << "wrote " << dir << "/summary.csv, " << dir << "/frames.csv\n";
    if (!*no_plots) {
      verge::cli::RunPlotScript("experiment_plots.py", {dir, spec.name});
      std::cout << "wrote " << dir << "/utility.png, " << dir << "/running.png\n";
    }
  });
});
}  // namespace
