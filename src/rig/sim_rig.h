// The in-process rig: the simulated world (scene, rendered cameras, a CiA 402
// drive emulator for the vergence axis) and the vergence component's client
// side (CANopen master and CiA 402 axis client on an in-memory CAN bus, the
// foveal matcher, the budget executor), all on one virtual-clock event loop.
//
// This is the path a real run uses, with the simulator standing in for the
// hardware: frames -> foveal match -> policy -> CiA 402 set-point on the bus
// -> drive emulator -> target reached. Training, evaluation, calibration and
// the scheduler experiments run on it, thousands of trials in seconds.
//
// A trial is a pure function of its seed (and of the policy and budget run
// in it): BeginTrial(seed) builds a fresh simulated world on a fresh virtual
// clock starting at t = 0 — bus, drive emulator (its settling and stall
// draws, its transmission gain, the side of its backlash), CANopen master,
// camera (the phase of its frame clock and its delivery jitter) and renderer
// (its sensor-noise stream) — every generator seeded from the trial seed.
// Nothing a trial leaves behind reaches the next one, so the same trial gives
// the same record on any rig, on any thread, after any other trials. Only the
// scene pool (textures made once from the scenario's seed) is kept, and it
// may be shared by the rigs of parallel workers.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "can/axis_config.h"
#include "emulator/emulated_drive.h"
#include "can/canopen_master.h"
#include "can/cia402_axis.h"
#include "emulator/drive_emulator.h"
#include "can/memory_bus.h"
#include "common/event_loop.h"
#include "rig/scenario.h"
#include "sim/camera_timing.h"
#include "sim/sim_camera.h"
#include "vergence/executor.h"
#include "vision/stereo_match.h"

namespace verge {

struct RigConfig {
  FoveaConfig fovea;  // .matcher is set from the scenario (Scenario::matcher) by SimRig
  ExecutorConfig executor;
  CameraTimingConfig camera;
  can::EmulatedAxis vergence_axis;  // DefaultRigAxis(): deploy/axes/vergence.yaml with the simulator's dynamics
  uint64_t seed = 1;
};

// deploy/axes/vergence.yaml (DataPath) with the drive dynamics of
// DefaultVergenceDrive() (the simulator's Table 1 model). InputError when the
// file is absent or bad.
can::EmulatedAxis DefaultRigAxis();
// `axis` with the emulated drive's dynamics of DefaultVergenceDrive() (its
// power-on angle kept) and a motion profile at the drive's limits (what DefaultRigAxis() applies to the file);
// sim_head uses it for its emulated vergence drive (vergence_dynamics: simulator).
can::EmulatedAxis WithSimulatorVergenceDynamics(can::EmulatedAxis axis);

struct TrialSetup {
  int class_index = 0;
  std::string scene_class;
  int texture_index = 0;   // in the class' pool (with the class and the scenario's seed it names the texture)
  std::string photo;       // the photograph of a photo class, "" otherwise
  double distance_m = 0.0;
  double start_vergence_deg = 0.0;
  double start_error_deg = 0.0;  // ground truth at the start
};

// The scenes of a scenario's pool ([class][texture]), each made on first use
// from the scenario's seed, the class and the texture index alone (never from
// a trial). Thread-safe: the rigs of parallel workers share one pool, so that
// each texture is made once per process.
class ScenePool {
 public:
  explicit ScenePool(const Scenario& scenario);
  const Scene& Get(int class_index, int texture_index);

 private:
  struct Slot {
    std::once_flag made;
    std::optional<Scene> scene;
  };
  Scenario scenario_;
  std::vector<std::unique_ptr<Slot>> slots_;  // class-major
};

class SimRig {
 public:
  // Boots and enables the vergence drive; throws std::runtime_error if the
  // CAN stack does not come up. `pool` may be shared with other rigs of the
  // same scenario (nullptr: the rig makes its own).
  SimRig(const Scenario& scenario, RigConfig config, std::shared_ptr<ScenePool> pool = nullptr);
  ~SimRig();

  // Sets up a trial from `trial_seed` alone (reproducible, see the top of
  // this file): draws the scene class, a texture from the class' pool, the
  // distance and the starting error, the drive's gain error, the side the
  // head approaches its start from, the camera's frame phase and the seeds
  // of the drive, timing and noise generators; builds a fresh world on a
  // fresh clock from them and moves the vergence axis to the start (untimed).
  // The references returned by loop(), camera(), axis(), drive() and
  // executor() are those of the current trial's world: valid until the next
  // BeginTrial().
  TrialSetup BeginTrial(uint64_t trial_seed);
  // Runs a budget with the executor; see BudgetExecutor::Run.
  BudgetOutcome RunBudget(int budget, VergencePolicy& policy, const CycleObserver& observer = nullptr);
  // Ground truth of the last delivered frame (evaluation only).
  std::optional<VergenceTruth> last_truth() const { return world_->camera->last_truth(); }

  EventLoop& loop() { return *world_->loop; }
  BudgetExecutor& executor() { return *world_->executor; }
  SimStereoCamera& camera() { return *world_->camera; }
  can::Cia402Axis& axis() { return *world_->axis; }
  can::DriveEmulator& drive() { return *world_->drive; }
  const FovealMatcher& matcher() const { return matcher_; }
  const StereoHead& head() const { return head_; }
  const Scenario& scenario() const { return scenario_; }
  const Scene& scene() const { return scene_; }
  // Moves the vergence axis to an absolute angle and waits (untimed set-up).
  bool MoveVergenceTo(double vergence_deg);

  // How far the head travels towards its start before the last set-up move
  // (deg of total vergence): more than any scenario's backlash (at most
  // 2 deg), so that the side of the play is the one the trial drew.
  static constexpr double kApproachDeg = 2.5;

 private:
  // One trial's simulated world, on its own virtual clock (members in
  // construction order; destroyed in reverse).
  struct World {
    std::unique_ptr<EventLoop> loop;
    std::unique_ptr<can::MemoryBusHub> hub;
    std::unique_ptr<can::CanBus> drive_port, master_port;
    std::unique_ptr<can::DriveEmulator> drive;
    std::unique_ptr<can::CanOpenMaster> master;
    std::unique_ptr<can::Cia402Axis> axis;
    std::unique_ptr<SimStereoCamera> camera;
    std::unique_ptr<BudgetExecutor> executor;
  };
  // Boots a world whose drive draws from `drive_seed`, whose camera runs on
  // `timing` and whose renderer's noise stream starts from `noise_seed`.
  std::unique_ptr<World> MakeWorld(uint64_t drive_seed, const CameraTimingConfig& timing, uint64_t noise_seed);

  Scenario scenario_;
  RigConfig config_;
  StereoHead head_;
  FovealMatcher matcher_;
  std::shared_ptr<ScenePool> pool_;
  Scene scene_;  // the current trial's scene (the camera renders it)
  std::unique_ptr<World> world_;
};

}  // namespace verge
