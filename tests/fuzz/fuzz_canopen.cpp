// CANopen frame handling on a virtual-clock in-memory bus: the fuzz bytes
// become a sequence of frames injected by a third port, received by
//  - a CanOpenMaster (NMT heartbeat consumer, EMCY consumer, SDO client with
//    transfers under way, the dispatcher's malformed/unknown counters),
//  - a DriveEmulator (NMT commands, SDO server, RPDOs, SYNC, heartbeats),
//  - a bare SdoServer on a small object dictionary (expedited and segmented).
// Nothing may crash, hang or leak; every handler copes with any DLC.
#include <memory>

#include "can/axis_config.h"
#include "can/canopen.h"
#include "can/canopen_master.h"
#include "emulator/drive_emulator.h"
#include "can/memory_bus.h"
#include "can/sdo.h"
#include "fuzz/fuzz_util.h"

using namespace verge;
using namespace verge::can;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::QuietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  auto loop = EventLoop::MakeVirtual();
  MemoryBusHub hub(*loop, 0);
  auto master_bus = hub.Connect();
  auto drive_bus = hub.Connect();
  auto server_bus = hub.Connect();
  auto raw = hub.Connect();

  MasterConfig mc;
  mc.sync_period_s = 0.01;
  CanOpenMaster master(*loop, *master_bus, mc);
  EmulatedAxis axis;
  axis.axis.node_id = 0x10;
  DriveEmulator drive(*loop, *drive_bus, axis, 1, 0.001);

  ObjectDictionary od;
  od.Add(0x1000, 0, "device type", Access::kRO, 4, 0x00020192);
  od.Add(0x6081, 0, "profile velocity", Access::kRW, 4, 1000);
  od.Add(0x6060, 0, "mode", Access::kRW, 1, 0);
  od.AddString(0x1008, 0, "device name", Access::kConst, "verge fuzz server");
  od.AddString(0x2000, 0, "axis name", Access::kRW, "pan");
  SdoServer server(*loop, [&](const CanFrame& f) { return server_bus->Send(f); }, 5, od, 0.05);
  server_bus->OnFrame([&](const CanFrame& f) { server.HandleFrame(f); });

  for (uint8_t node : {uint8_t{5}, uint8_t{0x10}, uint8_t{0x11}}) {
    master.WatchNode(node, 0.05, [](co::NmtState) {}, [] {});
    master.OnEmcy(node, [](const EmcyMessage&) {});
  }
  master.sdo(0x11).set_timeout(0.05);
  master.sdo(0x11).Upload(0x1008, 0, [](const SdoResult&) {});
  master.sdo(0x11).Download(0x2000, 0, std::vector<uint8_t>(20, 'x'), [](const SdoResult&) {});
  master.sdo(0x10).Upload(0x6041, 0, [](const SdoResult&) {});

  int n = 0;
  while (in.remaining_bytes() > 0 && n++ < 256) {
    const CanFrame f = fuzz::ConsumeFrame(in);
    raw->Send(f);
    loop->RunFor(in.ConsumeIntegralInRange<int>(0, 20) * 1e-3);
  }
  loop->RunFor(0.2);
  return 0;
}
