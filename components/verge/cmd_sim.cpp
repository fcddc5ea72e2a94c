// `verge sim render` and `verge sim timing`: the simulated stereo head
// (docs/SIMULATOR.md).
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <sstream>

#include "cli.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/yaml_util.h"
#include "head/stereo_geometry.h"
#include "sim/camera_timing.h"
#include "sim/drive_model.h"
#include "sim/renderer.h"
#include "sim/scene.h"

namespace {

void WritePng(const std::string& path, const cv::Mat& img) {
  std::vector<uint8_t> buf;
  if (!cv::imencode(".png", img, buf)) throw verge::InputError(path, "cannot encode the image as PNG");
  verge::WriteFileAtomic(path, std::string_view(reinterpret_cast<const char*>(buf.data()), buf.size()));
}

struct RenderArgs {
  std::string scene_file;
  std::string noise_class = "natural";
  std::string texture_dir;
  std::string out_dir = "sim-render";
  std::optional<double> distance_m;    // unset: draw from the scene's range
  std::optional<double> vergence_deg;  // unset: fixate the gaze point
  double vergence_error_deg = 0;
  double pan_deg = 0, tilt_deg = 0;
  double time_s = 0;
  uint64_t seed = 1;
  bool no_noise = false;
};

void RunRender(const RenderArgs& a) {
  const std::string tex_dir = a.texture_dir.empty() ? verge::DefaultTextureDir() : a.texture_dir;
  verge::SceneSpec spec;
  if (!a.scene_file.empty()) {
    spec = verge::LoadSceneFile(a.scene_file, tex_dir);
  } else {
    const std::map<std::string, verge::NoiseClass> classes = {{"natural", verge::NoiseClass::kNatural},
                                                              {"low_contrast", verge::NoiseClass::kLowContrast},
                                                              {"periodic", verge::NoiseClass::kPeriodic},
                                                              {"moving", verge::NoiseClass::kMoving}};
    const auto it = classes.find(a.noise_class);
    if (it == classes.end())
      throw verge::InputError("--class", "must be natural, low_contrast, periodic or moving, got '" + a.noise_class + "'");
    spec = verge::DefaultSceneSpec(it->second);
  }
  if (a.distance_m && !(*a.distance_m > 0))
    throw verge::InputError("--distance", fmt::format("must be positive, got {:g} m", *a.distance_m));
  if (a.vergence_deg && !(*a.vergence_deg >= spec.head.vergence_min_deg && *a.vergence_deg <= spec.head.vergence_max_deg))
    throw verge::InputError("--vergence", fmt::format("must be in [{:g}, {:g}] deg, got {:g}", spec.head.vergence_min_deg,
                                                      spec.head.vergence_max_deg, *a.vergence_deg));
  verge::RequireInRange(a.pan_deg, spec.head.pan_min_deg, spec.head.pan_max_deg, "--pan");
  verge::RequireInRange(a.tilt_deg, spec.head.tilt_min_deg, spec.head.tilt_max_deg, "--tilt");
  std::mt19937_64 rng(a.seed);
  const verge::Scene scene =
      verge::Instantiate(spec, rng, a.distance_m);
  const verge::StereoHead head(scene.head);
  verge::HeadPose pose{a.pan_deg, a.tilt_deg, 0};
  if (a.vergence_deg) {
    pose.vergence_deg = *a.vergence_deg;
  } else {
    const auto p = scene.GazePoint(pose, a.time_s);
    pose.vergence_deg = (p ? head.VergenceForDistance(p->norm()) : 0.0) + a.vergence_error_deg;
  }
  verge::StereoRenderer renderer(head, a.seed);
  verge::RenderOptions opt;
  opt.sensor_noise = !a.no_noise;
  cv::Mat left, right;
  renderer.Render(scene, pose, a.time_s, &left, &right, opt);
  std::vector<cv::Mat> ch = {right, right, left};  // BGR: red = left, green + blue = right (red/cyan glasses)
  cv::Mat anaglyph;
  cv::merge(ch, anaglyph);
  std::filesystem::create_directories(a.out_dir);
  WritePng(a.out_dir + "/left.png", left);
  WritePng(a.out_dir + "/right.png", right);
  WritePng(a.out_dir + "/anaglyph.png", anaglyph);
  std::cout << fmt::format("scene {} ({}), target at {:.3f} m; pose pan {:.2f} tilt {:.2f} vergence {:.3f} deg\n",
                           scene.name, verge::ToString(scene.noise_class), scene.target_distance_m, pose.pan_deg,
                           pose.tilt_deg, pose.vergence_deg);
  if (const auto t = scene.Truth(head, pose, a.time_s)) {
    std::cout << fmt::format("truth: gaze point at {:.3f} m, vergence error {:+.3f} deg, per-image offset {:+.2f} px\n",
                             t->distance_m, t->vergence_error_deg, t->offset_px);
  } else {
    std::cout << "truth: the gaze axis hits no plane\n";
  }
  std::cout << "wrote " << a.out_dir << "/left.png, right.png, anaglyph.png\n";
}

struct TimingArgs {
  int cycles = 10000;
  uint64_t seed = 1;
  double schedule_s = 0.7;
  std::string out_dir = "sim-timing";
  bool no_plot = false;
};

void RunTiming(const TimingArgs& a) {
  if (a.cycles < 1) throw verge::InputError("--cycles", "must be at least 1");
  if (!(a.schedule_s > 0)) throw verge::InputError("--schedule", "must be positive");
  verge::CameraTimingConfig cc;
  cc.seed = a.seed;
  const verge::CameraTiming camera(cc);
  verge::DriveModel drive(verge::DefaultVergenceDrive(), a.seed + 1);
  const auto samples = verge::SimulateCycles(a.cycles, camera, drive, verge::kHostComputeS, a.seed + 2);
  const auto stats = verge::SummariseCycles(samples, a.schedule_s);

  std::cout << fmt::format("{} simulated perception-action cycles (seed {}); durations in s\n", a.cycles, a.seed);
  std::cout << "camera side: frames every 33.3 ms, pipeline latency "
            << fmt::format("{:.1f} ms + delivery jitter U(0, {:.0f} ms)", 1e3 * cc.pipeline_latency_s,
                           1e3 * cc.delivery_jitter_s)
            << fmt::format("; host compute {:.0f} ms; drive side: DefaultVergenceDrive()\n\n", 1e3 * verge::kHostComputeS);
  std::cout << fmt::format("{:>8} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9} {:>8}\n", "dtheta", "n", "min", "paper", "max",
                           "paper", "mean", ">sched");
  int over = 0;
  for (const auto& s : samples) over += s.duration_s > a.schedule_s;
  for (size_t i = 0; i < stats.size(); ++i) {
    const auto& s = stats[i];
    std::cout << fmt::format("{:>8.1f} {:>6} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} {:>7.1f}%\n", s.adjustment_deg,
                             s.count, s.min_s, verge::kPaperTable1[i].min_s, s.max_s, verge::kPaperTable1[i].max_s,
                             s.mean_s, 100 * s.frac_over_schedule);
  }
  std::cout << fmt::format("\ncycles longer than the {:.2f} s schedule: {:.2f}% (the drop rate it implies)\n",
                           a.schedule_s, 100.0 * over / samples.size());

  std::filesystem::create_directories(a.out_dir);
  std::ostringstream csv;
  csv << "adjustment_deg,duration_s,motion_s,settle_s,slow_move\n";
  for (const auto& s : samples)
    csv << fmt::format("{:.1f},{:.6f},{:.6f},{:.6f},{}\n", s.adjustment_deg, s.duration_s, s.motion_s, s.settle_s,
                       int(s.slow_move));
  const std::string csv_path = a.out_dir + "/timing_cycles.csv";
  verge::WriteFileAtomic(csv_path, csv.str());
  std::cout << "wrote " << csv_path << "\n";
  if (!a.no_plot) {
    const std::string png = a.out_dir + "/timing_histogram.png";
    verge::cli::RunPlotScript("timing_histogram.py", {csv_path, png, fmt::format("{}", a.schedule_s)});
    std::cout << "wrote " << png << "\n";
  }
}

verge::cli::Registrar reg("sim", [](CLI::App& app) {
  auto* sim = app.add_subcommand("sim", "The simulated stereo head: render scenes, cycle timing");
  sim->require_subcommand(1);

  // The render and timing flag declarations are alike on purpose: CLI11's
  // idiom, each subcommand with flags of its own.
  auto ra = std::make_shared<RenderArgs>();
  auto* render = sim->add_subcommand("render", "Render the left and right images and a red/cyan anaglyph");
  render->add_option("--scene", ra->scene_file, "Scene file (deploy/scenes/*.yaml); default: a built-in scene");
  render->add_option("--class", ra->noise_class, "Built-in scene without --scene: natural, low_contrast, periodic, moving");
  render->add_option("--textures", ra->texture_dir, "Folder of photo textures (default build/data/textures)");
  render->add_option("--distance", ra->distance_m, "Target distance in m (default: drawn from the scene's range)");
  render->add_option("--vergence", ra->vergence_deg, "Total vergence in deg (default: fixate the gaze point)");
  render->add_option("--vergence-error", ra->vergence_error_deg, "Without --vergence: add this to the fixating vergence (deg)");
  render->add_option("--pan", ra->pan_deg, "Pan in deg (> 0: right)");
  render->add_option("--tilt", ra->tilt_deg, "Tilt in deg (> 0: up)");
  render->add_option("--time", ra->time_s, "Scene time in s (moving targets)");
  render->add_option("--seed", ra->seed, "Random seed (scene draw and sensor noise)");
  render->add_flag("--no-noise", ra->no_noise, "No sensor noise and no gain/offset differences");
  render->add_option("-o,--out", ra->out_dir, "Output folder");
  render->callback([ra] { RunRender(*ra); });

  auto ta = std::make_shared<TimingArgs>();
  auto* timing = sim->add_subcommand("timing", "Simulate perception-action cycles; print Table 1 beside the paper's");
  timing->add_option("--cycles", ta->cycles, "Number of cycles");
  timing->add_option("--seed", ta->seed, "Random seed");
  timing->add_option("--schedule", ta->schedule_s, "Scheduled cycle interval in s (paper: 0.7)");
  timing->add_option("-o,--out", ta->out_dir, "Output folder for timing_cycles.csv and timing_histogram.png");
  timing->add_flag("--no-plot", ta->no_plot, "Write the CSV only");
  timing->callback([ta] { RunTiming(*ta); });
});

}  // namespace
