// CAN stack latencies (docs/BENCHMARKS.md):
//   SDO round trip (expedited upload of 0x1000, and a segmented one of 0x1008)
//   set-point to acknowledge (RPDO1 with bit 4 -> TPDO1 with bit 12)
// on the in-memory bus (virtual clock, 1 Mbit/s frame timing: the wall time
// is the stack's CPU cost, the counters give the simulated bus latency) and
// on CAN over UDP on 127.0.0.1 (real clock: the time is the real latency,
// client and drive emulator in one process, one event loop).
#include <benchmark/benchmark.h>

#include <memory>

#include "can/axis_config.h"
#include "can/bus_factory.h"
#include "can/canopen_master.h"
#include "can/cia402_axis.h"
#include "emulator/drive_emulator.h"
#include "can/memory_bus.h"
#include "support/ports.h"

namespace {

using namespace verge;
using namespace verge::can;

struct CanRig {
  std::unique_ptr<EventLoop> loop;
  std::unique_ptr<MemoryBusHub> hub;
  std::unique_ptr<CanBus> master_bus, drive_bus;
  EmulatedAxis emulated;
  AxisConfig cfg;
  std::unique_ptr<CanOpenMaster> master;
  std::unique_ptr<DriveEmulator> drive;
  std::unique_ptr<Cia402Axis> axis;

  explicit CanRig(bool udp) {
    emulated = LoadEmulatedAxis(std::string(VERGE_SOURCE_DIR) + "/deploy/axes/pan.yaml");
    cfg = emulated.axis;
    if (udp) {
      loop = EventLoop::MakeReal();
      // udp:127.0.0.1:<port> talks to <port + 1>: two consecutive free ports.
      const uint16_t port = verge::testing::FreeConsecutiveUdpPorts(2);
      master_bus = MakeBus(*loop, "udp:127.0.0.1:" + std::to_string(port));
      drive_bus = MakeBus(*loop, "udp:127.0.0.1:" + std::to_string(port + 1) + ":" + std::to_string(port));
    } else {
      loop = EventLoop::MakeVirtual();
      hub = std::make_unique<MemoryBusHub>(*loop, 1000000);
      master_bus = hub->Connect();
      drive_bus = hub->Connect();
    }
    master = std::make_unique<CanOpenMaster>(*loop, *master_bus);
    drive = std::make_unique<DriveEmulator>(*loop, *drive_bus, emulated);
    axis = std::make_unique<Cia402Axis>(*master, cfg);
    if (axis->Enable(5.0) != AxisResult::kOk) throw std::runtime_error("bench: the axis did not enable");
  }
};

void SdoRoundTrip(benchmark::State& state, bool udp, uint16_t index) {
  CanRig rig(udp);
  SdoClient& sdo = rig.axis->sdo();
  double bus_s = 0;
  int64_t n = 0;
  for (auto _ : state) {
    const double t0 = rig.loop->Now();
    SdoResult r = sdo.Read(index, 0);
    if (!r.ok()) {
      state.SkipWithError(r.error.c_str());
      break;
    }
    bus_s += rig.loop->Now() - t0;
    ++n;
  }
  state.counters["clock_latency_us"] = n ? 1e6 * bus_s / static_cast<double>(n) : 0.0;
}

void SetpointAck(benchmark::State& state, bool udp) {
  CanRig rig(udp);
  double ack_s = 0;
  int64_t n = 0;
  bool up = true;
  for (auto _ : state) {
    up = !up;
    if (rig.axis->MoveTo(up ? 1.0 : -1.0, false, 1.0) != AxisResult::kOk) {
      state.SkipWithError("set-point not acknowledged");
      break;
    }
    ack_s += rig.axis->last_setpoint_ack_s() - rig.axis->last_setpoint_sent_s();
    ++n;
  }
  // Change-set-immediately set-points: the drive takes each new one while
  // moving, so the loop measures the handshake alone, not the motion.
  state.counters["clock_latency_us"] = n ? 1e6 * ack_s / static_cast<double>(n) : 0.0;
}

void BM_CanSdoExpedited_Memory(benchmark::State& s) { SdoRoundTrip(s, false, 0x1000); }
void BM_CanSdoSegmented_Memory(benchmark::State& s) { SdoRoundTrip(s, false, 0x1008); }
void BM_CanSdoExpedited_Udp(benchmark::State& s) { SdoRoundTrip(s, true, 0x1000); }
void BM_CanSdoSegmented_Udp(benchmark::State& s) { SdoRoundTrip(s, true, 0x1008); }
void BM_CanSetpointAck_Memory(benchmark::State& s) { SetpointAck(s, false); }
void BM_CanSetpointAck_Udp(benchmark::State& s) { SetpointAck(s, true); }

BENCHMARK(BM_CanSdoExpedited_Memory);
BENCHMARK(BM_CanSdoSegmented_Memory);
BENCHMARK(BM_CanSetpointAck_Memory);
BENCHMARK(BM_CanSdoExpedited_Udp)->UseRealTime();
BENCHMARK(BM_CanSdoSegmented_Udp)->UseRealTime();
BENCHMARK(BM_CanSetpointAck_Udp)->UseRealTime();

}  // namespace
