// sim_head: the simulated stereo head as a process. It stands in
// for the hardware behind the same interfaces a real head has:
//  - CiA 402 drive emulators for pan, tilt and vergence (can::DriveEmulator on
//    an in-memory bus, bridged to the configured CAN transport: CAN over UDP
//    on 127.0.0.1 by default, SocketCAN where the kernel has CAN);
//  - StereoFrame publication at the camera's frame rate (30 Hz) of the views
//    rendered for the axis positions at each frame's mid-exposure, on the
//    camera timing model (exposure, pipeline latency, delivery jitter).
// Everything runs on one real-time EventLoop scaled by `time_scale`, but the
// rendering of the frames, which runs on a camera thread of its own.
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

#include "can/axis_config.h"
#include "can/bus_factory.h"
#include "emulator/drive_emulator.h"
#include "can/memory_bus.h"
#include "common/event_loop.h"
#include "dds/dds_choice.h"
#include "dds/endpoint.h"
#include "rig/scenario.h"
#include "sim/camera_timing.h"
#include "sim/renderer.h"
#include "sim/scene.h"
#include "common/clock_map.h"
#include "common/signals.h"

namespace verge::sim_head {

struct SimHeadConfig {
  std::string bus = "udp:127.0.0.1:29000:29001";  // can/bus_factory.h spec
  double time_scale = 1.0;
  dds::DdsChoice dds;  // domain and QoS profile (dds/dds_choice.h: flag, environment, file, default)
  std::vector<std::string> axes;      // axis YAML files (pan, tilt, vergence)
  bool vergence_simulator_dynamics = true;  // the vergence drive moves as the simulator's model
  std::string scene;                  // a scene file (deploy/scenes/*.yaml), or
  std::string scenario;               // a scenario file: each scene change draws a class
  double change_scene_every_s = 0.0;  // clock seconds; 0: only on SIGUSR1
  double distance_min_m = 0.0, distance_max_m = 0.0;  // 0: the scene's / scenario's own range
  CameraTimingConfig camera;          // frame_period_s is 1 / frame_rate_hz
  bool publish_frames = true;         // false: drives only (frames come from elsewhere, e.g. verge replay)
  uint64_t seed = 1;
  std::string log_level;
};

// Reads deploy/config/sim_head.yaml-style files; relative paths are taken
// from the file's folder. InputError naming the file and key on bad input.
SimHeadConfig LoadSimHeadConfig(const std::string& path);
void ValidateSimHeadConfig(const SimHeadConfig& c, const std::string& where);

class SimHeadApp {
 public:
  explicit SimHeadApp(SimHeadConfig config);
  ~SimHeadApp();
  // Runs until Stop() or SIGINT/SIGTERM; SIGUSR1 changes the scene.
  int Run();
  void Stop() { stop_ = true; }

  uint64_t frames_published() const { return published_; }

 private:
  // A frame to render: the pose sampled on the loop at mid-exposure.
  struct RenderJob {
    int64_t frame = 0;
    double mid_s = 0;
    HeadPose pose;
    std::shared_ptr<const Scene> scene;
  };
  void NextScene();
  void ScheduleFrame(int64_t frame);
  void ExposeFrame(int64_t frame);
  void CameraThread();
  void StopCamera();
  void PublishFrame(int64_t frame, double mid_s, const cv::Mat& left, const cv::Mat& right);

  SimHeadConfig config_;
  std::unique_ptr<EventLoop> loop_;
  std::optional<ClockMap> clock_;
  CameraTiming timing_;
  std::mt19937_64 rng_;
  // World side of the CAN bus: drives on an in-memory bus, bridged out.
  std::unique_ptr<can::MemoryBusHub> hub_;
  std::vector<std::unique_ptr<can::CanBus>> drive_ports_;
  std::vector<std::unique_ptr<can::DriveEmulator>> drives_;
  can::DriveEmulator* pan_ = nullptr;
  can::DriveEmulator* tilt_ = nullptr;
  can::DriveEmulator* vergence_ = nullptr;
  std::unique_ptr<can::CanBus> bridge_port_, transport_;
  std::unique_ptr<can::BusBridge> bridge_;
  // Scene and renderer.
  std::optional<Scenario> scenario_;
  std::optional<SceneSpec> scene_spec_;
  std::shared_ptr<const Scene> scene_;
  std::unique_ptr<StereoHead> head_;
  // The camera: frames are rendered on their own thread (the camera's own
  // hardware), so a slow render never delays the drives' CAN traffic on the
  // loop thread. One frame in the pipeline at a time: an exposure that comes
  // while the previous frame still renders is dropped (frames_skipped).
  std::unique_ptr<StereoRenderer> renderer_;  // camera thread only, once started
  std::mutex camera_mutex_;
  std::condition_variable camera_wake_;
  std::optional<RenderJob> camera_job_;  // guarded by camera_mutex_
  bool camera_busy_ = false;             // guarded by camera_mutex_: a job taken, not yet handed back
  bool camera_stop_ = false;             // guarded by camera_mutex_
  std::thread camera_thread_;
  // DDS, created last, deleted first.
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<dds::Writer<dds::msg::StereoFrame>> frames_;
  std::atomic<bool> stop_{false};
  uint64_t published_ = 0, skipped_ = 0;
  int scene_changes_ = 0;
};

}  // namespace verge::sim_head
