// sim_head: the simulated stereo head as a process. See sim_head_app.h and
// docs/COMPONENTS.md.
#include <CLI/CLI.hpp>

#include <iostream>

#include "common/error.h"
#include "common/log.h"
#include "common/process_main.h"
#include "common/signals.h"
#include "dds/process_flags.h"
#include "sim_head/sim_head_app.h"

int main(int argc, char** argv) {
  using namespace verge;
  signals::Install();  // before any thread: see common/signals.h
  CLI::App app{"sim_head: the simulated stereo head (CiA 402 drives on CAN, StereoFrame over DDS)"};
  std::string config_path = DataPath("config/sim_head.yaml");
  std::optional<std::string> bus, scene, scenario;
  std::optional<double> change_every, frame_rate;
  verge::dds::ProcessFlags flags;
  std::optional<uint64_t> seed;
  app.add_option("--config", config_path, "YAML configuration (deploy/config/sim_head.yaml)")->capture_default_str();
  app.add_option("--bus", bus, "CAN transport: udp:127.0.0.1:<local>:<remote> or socketcan:<ifname>");
  app.add_option("--scene", scene, "scene file (deploy/scenes/*.yaml); replaces the configured scene/scenario");
  app.add_option("--scenario", scenario, "scenario file (deploy/scenarios/*.yaml): scene changes draw a class");
  app.add_option("--change-scene-every", change_every, "change the scene every S clock seconds (0: on SIGUSR1 only)");
  app.add_option("--frame-rate", frame_rate, "frames per clock second (default 30)");
  bool no_frames = false;
  app.add_flag("--no-frames", no_frames, "drives only: publish no StereoFrames (e.g. verge replay feeds the camera)");
  verge::dds::AddProcessFlags(app, flags, {.clock_skew = false});
  app.add_option("--seed", seed, "seed of the scenes and the sensor noise");
  return RunMain("sim_head", app, argc, argv, [&] {
    sim_head::SimHeadConfig c = sim_head::LoadSimHeadConfig(config_path);
    if (bus) c.bus = *bus;
    if (scene) c.scene = *scene, c.scenario.clear();
    if (scenario) c.scenario = *scenario, c.scene.clear();
    if (change_every) c.change_scene_every_s = *change_every;
    if (frame_rate) {
      if (!(*frame_rate >= 1 && *frame_rate <= 240)) throw InputError("--frame-rate", "must be in [1, 240]");
      c.camera.frame_period_s = 1.0 / *frame_rate;
    }
    if (no_frames) c.publish_frames = false;
    if (flags.time_scale) c.time_scale = *flags.time_scale;
    c.dds = verge::dds::ResolveDds(c.dds, flags.dds);
    if (seed) c.seed = *seed;
    if (flags.log_level) c.log_level = *flags.log_level;
    log::Init("sim_head", c.log_level);
    sim_head::ValidateSimHeadConfig(c, config_path + " (with the command line)");
    sim_head::SimHeadApp head(std::move(c));
    return head.Run();
  });
}
