// The CAN stack on a real Linux kernel, run as the init payload of a qemu VM
// (tests/kernel/CMakeLists.txt, tools/kernel/run_qemu.sh). Statically linked:
// the initramfs holds nothing but busybox, the CAN modules, the axis files
// and this binary.
//
//   --mode vcan    all nodes on vcan0 (created over rtnetlink)
//   --mode kvaser  the controller on can0, the drives on can1: two emulated
//                  Kvaser PCI (SJA1000) boards on one qemu CAN bus; bitrate
//                  and restart-ms set over rtnetlink
//
// Steps: boot the three axes by SDO from their YAML, enable, move, target
// reached, SDO read/write (expedited and segmented), then the controller's
// heartbeat stops mid-move and the drive must stop. Prints "VERGE-STEP ..."
// lines and one "VERGE-RESULT: PASS|FAIL ..." line; with --exit-qemu it ends
// the VM through isa-debug-exit (port 0xf4) with the exit status as code.
#include <sys/io.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "can/axis_config.h"
#include "can/can_netlink.h"
#include "can/canopen_master.h"
#include "can/cia402_axis.h"
#include "emulator/drive_emulator.h"
#include "can/socketcan_bus.h"
#include "common/event_loop.h"
#include "common/log.h"

namespace {

using namespace verge;
using namespace verge::can;

bool g_exit_qemu = false;

[[noreturn]] void Finish(int status, const std::string& line) {
  std::printf("VERGE-RESULT: %s\n", line.c_str());
  std::fflush(stdout);
  if (g_exit_qemu && ioperm(0xf4, 1, 1) == 0) {
    outb(static_cast<unsigned char>(status), 0xf4);  // qemu exits with (status << 1) | 1
  }
  std::_Exit(status);
}

struct Failure {
  std::string what;
};

void Check(bool ok, const std::string& what) {
  if (!ok) throw Failure{what};
  std::printf("VERGE-STEP ok %s\n", what.c_str());
  std::fflush(stdout);
}

std::string ModeFromCmdline() {
  std::ifstream in("/proc/cmdline");
  std::string cmdline;
  std::getline(in, cmdline);
  const auto p = cmdline.find("verge.mode=");
  if (p == std::string::npos) return "";
  return cmdline.substr(p + 11, cmdline.find(' ', p) - p - 11);
}

void Run(const std::string& mode, const std::string& axes_dir) {
  std::string master_if = "vcan0", drive_if = "vcan0";
  if (mode == "vcan") {
    std::string err = netlink::AddVcan("vcan0");
    Check(err.empty(), "create vcan0 over rtnetlink " + err);
    err = netlink::SetLinkUp("vcan0", true);
    Check(err.empty(), "vcan0 up " + err);
  } else if (mode == "kvaser") {
    master_if = "can0";
    drive_if = "can1";
    for (const char* ifname : {"can0", "can1"}) {
      std::string err = netlink::SetCanBitrate(ifname, 500000, 100);
      Check(err.empty(), std::string("set ") + ifname + " bitrate 500000 restart-ms 100 over rtnetlink " + err);
      err = netlink::SetLinkUp(ifname, true);
      Check(err.empty(), std::string(ifname) + " up " + err);
    }
  } else {
    throw Failure{"unknown mode '" + mode + "' (vcan, kvaser)"};
  }
  auto loop = EventLoop::MakeReal();
  auto axes = LoadEmulatedAxes(axes_dir);
  Check(axes.size() == 3, "loaded " + std::to_string(axes.size()) + " axis files from " + axes_dir);
  // TCG on a loaded host can stall the guest for a few hundred ms: wider
  // heartbeat and SDO windows than deploy/axes keep the test about the stack.
  for (auto& a : axes) {
    a.axis.drive_consumer_ms = 800;
    a.axis.controller_consumer_ms = 1200;
    a.axis.sdo_timeout_s = 1.5;
  }

  auto master_bus = std::make_unique<SocketCanBus>(*loop, master_if);
  MasterConfig mc;
  mc.sync_period_s = 0.02;
  CanOpenMaster master(*loop, *master_bus, mc);
  std::vector<std::unique_ptr<SocketCanBus>> drive_buses;
  std::vector<std::unique_ptr<DriveEmulator>> drives;
  std::vector<std::unique_ptr<Cia402Axis>> clients;
  for (const auto& c : axes) {
    drive_buses.push_back(std::make_unique<SocketCanBus>(*loop, drive_if));
    drives.push_back(std::make_unique<DriveEmulator>(*loop, *drive_buses.back(), c, c.axis.node_id));
    clients.push_back(std::make_unique<Cia402Axis>(master, c.axis));
  }
  for (auto& a : clients) {
    const AxisResult r = a->Boot();
    Check(r == AxisResult::kOk, "boot " + a->name() + " by SDO: " + ToString(r) + (a->fault() ? " " + a->fault()->message : ""));
  }
  for (auto& a : clients) {
    const AxisResult r = a->Enable(3.0);
    Check(r == AxisResult::kOk, "enable " + a->name() + ": " + ToString(r));
  }
  const double targets[] = {15.0, -10.0, 12.0};
  for (size_t i = 0; i < clients.size(); ++i) {
    const AxisResult r = clients[i]->MoveTo(targets[i], false, 1.0);
    Check(r == AxisResult::kOk, "set-point acknowledged by " + clients[i]->name() + ": " + ToString(r));
  }
  for (size_t i = 0; i < clients.size(); ++i) {
    const AxisResult r = clients[i]->WaitTargetReached(5.0);
    char b[96];
    std::snprintf(b, sizeof b, " at %.3f deg (drive %.3f)", clients[i]->actual_position_deg(), drives[i]->position_deg());
    Check(r == AxisResult::kOk && std::abs(clients[i]->actual_position_deg() - targets[i]) < 0.01,
          "target reached by " + clients[i]->name() + b);
  }
  Cia402Axis& pan = *clients[0];
  auto name = pan.sdo().Read(0x1008, 0);
  Check(name.ok() && name.AsString() == "verge CiA 402 drive emulator", "SDO segmented upload 0x1008: '" + name.AsString() + "'");
  const std::string label = "pan axis of the stereo head, on a real kernel";
  Check(pan.sdo().Write(0x2000, 0, std::vector<uint8_t>(label.begin(), label.end())).ok(), "SDO segmented download 0x2000");
  Check(pan.sdo().Read(0x2000, 0).AsString() == label, "SDO read back 0x2000");
  Check(pan.sdo().WriteU32(0x6081, 0, 45000).ok() && pan.sdo().Read(0x6081, 0).AsU32() == 45000,
        "SDO expedited write/read 0x6081");
  auto bad = pan.sdo().Read(0x5FFF, 0);
  Check(bad.abort_code == co::kAbortNoObject, "SDO abort for a missing object: " + bad.error);
  Check(pan.MoveTo(80.0, false, 1.0) == AxisResult::kOk, "long move started");
  loop->RunFor(0.3);
  Check(std::abs(drives[0]->velocity_deg_s()) > 1.0, "pan moving before the controller dies");
  master.StopHeartbeat();
  loop->RunFor(1.6);  // > 0x1016's 800 ms + the quick stop ramp
  char b[128];
  std::snprintf(b, sizeof b, " (v=%.3f deg/s, state %s, position %.2f deg)", drives[0]->velocity_deg_s(),
                cia402::ToString(drives[0]->state()), drives[0]->position_deg());
  Check(drives[0]->velocity_deg_s() == 0.0 && drives[0]->state() == cia402::State::kSwitchOnDisabled &&
            drives[0]->position_deg() < 79.0,
        std::string("heartbeat loss stopped the drive") + b);
  Check(pan.fault() && pan.fault()->error_code == co::kEmcyHeartbeat, "EMCY 0x8130 from the drive reached the controller");
  if (mode == "kvaser") {
    // The restart request reaches the CAN netlink code; with restart-ms set
    // the kernel restarts by itself and refuses a manual one (EINVAL,
    // can_restart_now() in drivers/net/can/dev/dev.c).
    const std::string err = netlink::RestartCan("can0");
    Check(err.find("Invalid argument") != std::string::npos,
          "manual restart refused while restart-ms is set: " + err);
  }
  std::snprintf(b, sizeof b, "tx=%llu rx=%llu malformed=%llu error_frames=%llu",
                static_cast<unsigned long long>(master_bus->stats().tx_frames),
                static_cast<unsigned long long>(master_bus->stats().rx_frames),
                static_cast<unsigned long long>(master.counters().malformed),
                static_cast<unsigned long long>(master_bus->stats().error_frames));
  Check(master.counters().malformed == 0, std::string("no malformed traffic: ") + b);
}

}  // namespace

int main(int argc, char** argv) {
  std::string mode, axes_dir = "/axes";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--mode" && i + 1 < argc) {
      mode = argv[++i];
    } else if (a == "--axes" && i + 1 < argc) {
      axes_dir = argv[++i];
    } else if (a == "--exit-qemu") {
      g_exit_qemu = true;
    } else {
      std::fprintf(stderr, "usage: %s [--mode vcan|kvaser] [--axes DIR] [--exit-qemu]\n", argv[0]);
      return 2;
    }
  }
  if (mode.empty()) mode = ModeFromCmdline();
  verge::log::Init("kernel-test", "warn");
  // Every wait below has its own timeout; the watchdog catches anything else.
  std::thread([] {
    std::this_thread::sleep_for(std::chrono::seconds(120));
    Finish(3, "FAIL watchdog: the test did not finish within 120 s");
  }).detach();
  try {
    Run(mode, axes_dir);
  } catch (const Failure& f) {
    Finish(1, "FAIL " + mode + ": " + f.what);
  } catch (const std::exception& e) {
    Finish(1, "FAIL " + mode + ": " + e.what());
  }
  Finish(0, "PASS " + mode);
}
