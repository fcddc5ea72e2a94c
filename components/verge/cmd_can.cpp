// `verge can`: bring-up of the CAN bus and its CiA 402 drives.
//
//   verge can nmt start --node 0x11 --bus socketcan:can0      (start|stop|preop|reset|reset-comm; --node 0 = all)
//   verge can sdo-read --node 0x11 --index 0x1008 --type str --bus udp:127.0.0.1:20000
//   verge can sdo-write --node 0x11 --index 0x6081 --value 45000 --type u32 --bus ...
//   verge can dump --bus socketcan:vcan0 --log bus.log --duration 10   (live dump; candump -l format log)
//   verge can dump --bus udp-monitor:127.0.0.1:29002 --log can.log --ifname can0 --quiet   (CAN over UDP: the monitor port)
//   verge can replay --log can.log --check | --bus socketcan:vcan0 [--speed 2]   (summary; canplayer-like replay)
//   verge can emulate --axes deploy/axes --bus udp:127.0.0.1:20001:20000  (drive emulators, one per axis file)
//   verge can move --axis deploy/axes/pan.yaml --to 10 --bus ...         (boot, enable, move, wait)
//
// The transport comes from --bus (src/can/bus_factory.h). Bad flags, specs or
// axis files exit with status 2, SDO aborts, timeouts and failed moves with 1.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include "can/axis_config.h"
#include "can/bus_factory.h"
#include "can/canopen_master.h"
#include "can/cia402_axis.h"
#include "emulator/drive_emulator.h"
#include "can/memory_bus.h"
#include "cli.h"
#include "common/signals.h"
#include "common/clock.h"
#include "common/data_dir.h"
#include "common/error.h"

namespace {

using namespace verge;
using namespace verge::can;

// Runs the loop until `done`, the deadline or Ctrl-C (checked every 50 ms).
void RunInterruptible(EventLoop& loop, double duration_s, const std::function<bool()>& done = [] { return false; }) {
  verge::signals::Install({SIGINT, SIGTERM});
  std::function<void()> tick = [&] {
    if (verge::signals::StopRequested()) loop.Stop();
    loop.CallAfter(0.05, tick);
  };
  loop.CallAfter(0.05, tick);
  loop.RunUntil([&] { return done() || verge::signals::StopRequested(); }, duration_s > 0 ? loop.Now() + duration_s : EventLoop::kForever);
}

uint32_t ParseUnsigned(const std::string& text, const std::string& flag, uint64_t max) {
  size_t used = 0;
  unsigned long long v = 0;
  try {
    v = std::stoull(text, &used, 0);
  } catch (const std::exception&) {
    throw InputError(flag, "'" + text + "' is not a number (decimal or 0x hex)");
  }
  if (used != text.size() || v > max) throw InputError(flag, "'" + text + "' must be a number in 0.." + std::to_string(max));
  return static_cast<uint32_t>(v);
}

uint8_t ParseNode(const std::string& text, bool allow_all) {
  const uint32_t n = ParseUnsigned(text, "--node", 127);
  if (n == 0 && !allow_all) throw InputError("--node", "must be a node id in 1..127");
  return static_cast<uint8_t>(n);
}

std::vector<uint8_t> EncodeValue(const std::string& value, const std::string& type) {
  auto le = [](uint64_t v, int n) {
    std::vector<uint8_t> d(n);
    for (int i = 0; i < n; ++i) d[i] = static_cast<uint8_t>(v >> (8 * i));
    return d;
  };
  auto sgn = [&](int bits) {
    long long v = 0;
    size_t used = 0;
    try {
      v = std::stoll(value, &used, 0);
    } catch (const std::exception&) {
      throw InputError("--value", "'" + value + "' is not an integer");
    }
    const long long lo = -(1LL << (bits - 1)), hi = (1LL << (bits - 1)) - 1;
    if (used != value.size() || v < lo || v > hi) throw InputError("--value", "'" + value + "' does not fit " + type);
    return le(static_cast<uint64_t>(v), bits / 8);
  };
  if (type == "u8") return le(ParseUnsigned(value, "--value", 0xFF), 1);
  if (type == "u16") return le(ParseUnsigned(value, "--value", 0xFFFF), 2);
  if (type == "u32") return le(ParseUnsigned(value, "--value", 0xFFFFFFFFULL), 4);
  if (type == "i8") return sgn(8);
  if (type == "i16") return sgn(16);
  if (type == "i32") return sgn(32);
  if (type == "str") return std::vector<uint8_t>(value.begin(), value.end());
  if (type == "hex") {
    std::string problem;
    auto f = ParseCandumpCompact("000#" + value, &problem);
    if (!f) throw InputError("--value", "'" + value + "' is not hex bytes (up to 8)");
    return std::vector<uint8_t>(f->data.begin(), f->data.begin() + f->dlc);
  }
  throw InputError("--type", "'" + type + "' is not one of u8 u16 u32 i8 i16 i32 str hex");
}

std::string DecodeValue(const SdoResult& r, const std::string& type) {
  char b[64];
  if (type == "str") return r.AsString();
  if (type == "hex" || type.empty()) {
    std::string s;
    for (uint8_t c : r.data) {
      std::snprintf(b, sizeof b, "%02X", c);
      s += b;
    }
    if (type.empty() && r.data.size() <= 4) {
      std::snprintf(b, sizeof b, " (%u, 0x%X)", r.AsU32(), r.AsU32());
      s += b;
    }
    return s;
  }
  const uint32_t u = r.AsU32();
  if (type == "u8" || type == "u16" || type == "u32") return std::to_string(u);
  if (type == "i8") return std::to_string(static_cast<int8_t>(u));
  if (type == "i16") return std::to_string(static_cast<int16_t>(u));
  if (type == "i32") return std::to_string(static_cast<int32_t>(u));
  throw InputError("--type", "'" + type + "' is not one of u8 u16 u32 i8 i16 i32 str hex");
}

// A quiet master for tools: no heartbeat, no SYNC unless asked.
MasterConfig ToolMaster(double sdo_timeout_s, bool heartbeat) {
  MasterConfig mc;
  mc.heartbeat_period_s = heartbeat ? 0.05 : 0.0;
  mc.sync_period_s = heartbeat ? 0.01 : 0.0;
  mc.sdo_timeout_s = sdo_timeout_s;
  return mc;
}

struct Common {
  std::string bus;
  double timeout_s = 1.0;
};

void AddCommon(CLI::App* cmd, Common& c) {
  cmd->add_option("--bus", c.bus, "transport: socketcan:<if> or udp:<host>:<local>[:<remote>]")->required();
  cmd->add_option("--timeout", c.timeout_s, "SDO timeout in seconds")->check(CLI::Range(0.001, 60.0));
}

// nmt
struct NmtArgs {
  Common c;
  std::string command, node = "0";
};

void RunNmt(const NmtArgs& a) {
  static const std::map<std::string, co::NmtCommand> kCmds = {
      {"start", co::NmtCommand::kStart}, {"stop", co::NmtCommand::kStop},
      {"preop", co::NmtCommand::kEnterPreOperational}, {"reset", co::NmtCommand::kResetNode},
      {"reset-comm", co::NmtCommand::kResetCommunication}};
  auto it = kCmds.find(a.command);
  if (it == kCmds.end()) throw InputError("nmt " + a.command, "unknown NMT command (start, stop, preop, reset, reset-comm)");
  const uint8_t id = ParseNode(a.node, true);
  auto loop = EventLoop::MakeReal();
  auto bus = MakeBus(*loop, a.c.bus);
  CanOpenMaster master(*loop, *bus, ToolMaster(a.c.timeout_s, false));
  if (!master.SendNmt(it->second, id)) throw std::runtime_error(a.c.bus + ": the NMT frame could not be sent");
  // Report the heartbeats that follow (boot-up after a reset).
  RunInterruptible(*loop, a.c.timeout_s);
  std::cout << "NMT " << a.command << " -> node " << static_cast<int>(id) << "\n";
  for (int n = 1; n <= 127; ++n) {
    if (auto s = master.node_state(static_cast<uint8_t>(n))) std::cout << "  node " << n << ": " << co::ToString(*s) << "\n";
  }
}

void AddNmt(CLI::App* can) {
  auto a = std::make_shared<NmtArgs>();
  auto* cmd = can->add_subcommand("nmt", "Send an NMT command (start, stop, preop, reset, reset-comm)");
  cmd->add_option("command", a->command, "start | stop | preop | reset | reset-comm")->required();
  cmd->add_option("--node", a->node, "node id 1..127, 0 = all nodes (default)");
  AddCommon(cmd, a->c);
  cmd->callback([a] { RunNmt(*a); });
}

// sdo-read / sdo-write
struct SdoArgs {
  Common c;
  std::string node, index, sub = "0", type, value;
};

void RunSdo(const SdoArgs& a, bool write) {
  const uint8_t id = ParseNode(a.node, false);
  const uint16_t idx = static_cast<uint16_t>(ParseUnsigned(a.index, "--index", 0xFFFF));
  const uint8_t s = static_cast<uint8_t>(ParseUnsigned(a.sub, "--sub", 0xFF));
  std::vector<uint8_t> data;
  if (write) data = EncodeValue(a.value, a.type);
  if (!write && !a.type.empty()) DecodeValue(SdoResult{}, a.type);  // checks --type before touching the bus
  auto loop = EventLoop::MakeReal();
  auto bus = MakeBus(*loop, a.c.bus);
  CanOpenMaster master(*loop, *bus, ToolMaster(a.c.timeout_s, false));
  const SdoResult r = write ? master.sdo(id).Write(idx, s, data) : master.sdo(id).Read(idx, s);
  if (!r.ok()) throw std::runtime_error(r.error);
  char b[48];
  std::snprintf(b, sizeof b, "node %u 0x%04X:%u", id, idx, s);
  std::cout << b << (write ? " written" : " = " + DecodeValue(r, a.type)) << "\n";
}

void AddSdo(CLI::App* can) {
  auto rd_args = std::make_shared<SdoArgs>(), wr_args = std::make_shared<SdoArgs>();
  auto* rd = can->add_subcommand("sdo-read", "Read an object by SDO (upload)");
  auto* wr = can->add_subcommand("sdo-write", "Write an object by SDO (download)");
  for (auto [cmd, a] : {std::pair{rd, rd_args.get()}, std::pair{wr, wr_args.get()}}) {
    cmd->add_option("--node", a->node, "node id 1..127")->required();
    cmd->add_option("--index", a->index, "object index, e.g. 0x6041")->required();
    cmd->add_option("--sub", a->sub, "sub-index (default 0)");
    AddCommon(cmd, a->c);
  }
  rd->add_option("--type", rd_args->type, "u8 u16 u32 i8 i16 i32 str hex (default: hex and unsigned)");
  wr->add_option("--type", wr_args->type, "u8 u16 u32 i8 i16 i32 str hex")->required();
  wr->add_option("--value", wr_args->value, "the value to write")->required();
  rd->callback([rd_args] { RunSdo(*rd_args, false); });
  wr->callback([wr_args] { RunSdo(*wr_args, true); });
}

// dump
struct DumpArgs {
  Common c;
  std::string log_path, ifname_override;
  double duration_s = 0;
  bool quiet = false;
};

void RunDump(const DumpArgs& a) {
  auto loop = EventLoop::MakeReal();
  auto bus = MakeBus(*loop, a.c.bus);
  std::ofstream log;
  if (!a.log_path.empty()) {
    const auto parent = std::filesystem::path(a.log_path).parent_path();
    std::error_code ec;
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);  // as verge record --out
    log.open(a.log_path);
    if (!log) throw InputError(a.log_path, "cannot be opened for writing");
  }
  const std::string ifname = a.ifname_override.empty() ? bus->name() : a.ifname_override;
  if (ifname.empty() || ifname.find_first_of(" \t()#") != std::string::npos)
    throw InputError("--ifname", "'" + ifname + "' is not an interface name (no blanks, parentheses or '#')");
  auto show = [&](const CanFrame& f) {
    if (log) log << ToCandumpLog(f, ifname, UnixTimeNow()) << "\n";
    if (!a.quiet) std::cout << ToCandumpHuman(f, ifname) << "\n";
  };
  bus->OnFrame(show);
  bus->OnError([&](const ErrorFrameInfo&, const CanFrame& f) { show(f); });
  // Whole lines reach the file every 0.2 s: a recorder killed with the
  // rest of a run leaves a log that ends at a line boundary.
  std::function<void()> flush = [&] {
    if (log) log.flush();
    loop->CallAfter(0.2, flush);
  };
  loop->CallAfter(0.2, flush);
  RunInterruptible(*loop, a.duration_s);
  if (log) log.flush();
  std::cerr << "verge can dump: " << bus->stats().rx_frames << " frames, " << bus->stats().error_frames
            << " error frames, bus " << ToString(bus->state()) << "\n";
}

void AddDump(CLI::App* can) {
  auto a = std::make_shared<DumpArgs>();
  auto* cmd = can->add_subcommand("dump", "Live dump of the bus; optionally a log in candump's -l format");
  AddCommon(cmd, a->c);
  cmd->add_option("--log", a->log_path, "write every frame to this file as '(time) if ID#DATA' lines");
  cmd->add_option("--ifname", a->ifname_override, "interface name in the log lines (default: the bus's, e.g. vcan0)");
  cmd->add_option("--duration", a->duration_s, "stop after this many seconds (default: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", a->quiet, "no live dump on stdout (log only)");
  cmd->callback([a] { RunDump(*a); });
}

// replay
struct ReplayArgs {
  std::string log_path, bus_spec;
  double speed = 1.0;
  bool check_only = false;
};

// Every line of a candump -l log, checked (errors name the file and line),
// with a summary on stdout: frames, time span, interfaces, CANopen functions.
std::vector<CandumpLogLine> ReadCandumpLogFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot be read");
  std::vector<CandumpLogLine> lines;
  std::map<std::string, uint64_t> kinds;
  std::set<std::string> interfaces;
  std::string text, problem;
  for (size_t n = 1; std::getline(in, text); ++n) {
    if (text.empty()) continue;
    auto l = ParseCandumpLog(text, &problem);
    if (!l) throw InputError(path + ":" + std::to_string(n), problem);
    if (!lines.empty() && l->unix_time_s + 1.0 < lines.back().unix_time_s)
      throw InputError(path + ":" + std::to_string(n), "timestamp goes back by more than 1 s");
    ++kinds[CanOpenFunction(l->frame)];
    interfaces.insert(l->interface);
    lines.push_back(std::move(*l));
  }
  const double span = lines.empty() ? 0.0 : lines.back().unix_time_s - lines.front().unix_time_s;
  std::printf("%s: %zu frames over %.3f s on", path.c_str(), lines.size(), span);
  for (const auto& i : interfaces) std::printf(" %s", i.c_str());
  std::printf("\n");
  for (const auto& [k, n] : kinds) std::printf("  %-9s %llu\n", k.c_str(), static_cast<unsigned long long>(n));
  return lines;
}

// Sends the frames of `lines` (not the controllers' error reports) at their
// recorded times, `speed` times faster.
void SendAtRecordedTimes(const std::vector<CandumpLogLine>& lines, const std::string& bus_spec, double speed) {
  auto loop = EventLoop::MakeReal();
  auto bus = MakeBus(*loop, bus_spec);
  size_t next = 0;
  uint64_t sent = 0, refused = 0;
  const double t0 = loop->Now();
  double finished = -1;  // loop time the last frame went out
  std::function<void()> pump = [&] {
    const double now_rec = lines.empty() ? 0.0 : lines.front().unix_time_s + (loop->Now() - t0) * speed;
    for (; next < lines.size() && lines[next].unix_time_s <= now_rec; ++next) {
      if (lines[next].frame.error) continue;  // controller reports, not frames to send
      bus->Send(lines[next].frame) ? ++sent : ++refused;
    }
    if (next < lines.size()) {
      loop->CallAfter(0.001, pump);
    } else {
      finished = loop->Now();
    }
  };
  loop->CallAfter(0.0, pump);
  // Done 0.1 s after the last frame (the last datagrams leave).
  RunInterruptible(*loop, 0.0, [&] { return finished >= 0 && loop->Now() >= finished + 0.1; });
  std::printf("sent %llu frames on %s (%llu refused)\n", static_cast<unsigned long long>(sent), bus->name().c_str(),
              static_cast<unsigned long long>(refused));
  if (!lines.empty() && sent == 0) throw std::runtime_error(bus_spec + ": no frame could be sent");
}

void AddReplay(CLI::App* can) {
  auto a = std::make_shared<ReplayArgs>();
  auto* cmd = can->add_subcommand(
      "replay", "Check a candump -l log and summarise it, or send its frames onto a bus at their recorded times");
  cmd->add_option("--log", a->log_path, "candump -l format log (verge can dump --log, candump -l)")->required();
  cmd->add_option("--bus", a->bus_spec, "send the frames on this transport (socketcan:<if>, udp:...)");
  cmd->add_flag("--check", a->check_only, "parse and summarise only, send nothing");
  cmd->add_option("--speed", a->speed, "replay this many times faster than recorded (default 1)")
      ->check(CLI::Range(0.01, 1000.0));
  cmd->callback([a] {
    if (a->bus_spec.empty() && !a->check_only) throw InputError("verge can replay", "give --bus <spec> or --check");
    const std::vector<CandumpLogLine> lines = ReadCandumpLogFile(a->log_path);
    if (!a->check_only) SendAtRecordedTimes(lines, a->bus_spec, a->speed);
  });
}

// emulate
struct EmulateArgs {
  Common c;
  std::string axes_dir = DataPath("axes");
  double duration_s = 0;
};

void RunEmulate(const EmulateArgs& a) {
  const auto axes = LoadEmulatedAxes(a.axes_dir);
  auto loop = EventLoop::MakeReal();
  auto bus = MakeBus(*loop, a.c.bus);
  // The drives share an in-memory bus bridged to the external one.
  MemoryBusHub hub(*loop, 0, "emu");
  auto bridge_port = hub.Connect();
  BusBridge bridge(*bridge_port, *bus);
  std::vector<std::unique_ptr<CanBus>> ports;
  std::vector<std::unique_ptr<DriveEmulator>> drives;
  for (const auto& axis : axes) {
    ports.push_back(hub.Connect());
    drives.push_back(std::make_unique<DriveEmulator>(*loop, *ports.back(), axis, axis.axis.node_id));
    std::cerr << "emulating " << axis.axis.name << " as node " << static_cast<int>(axis.axis.node_id) << " on "
              << a.c.bus << "\n";
  }
  RunInterruptible(*loop, a.duration_s);
}

void AddEmulate(CLI::App* can) {
  auto a = std::make_shared<EmulateArgs>();
  auto* cmd = can->add_subcommand("emulate", "Run one CiA 402 drive emulator per axis file on the bus");
  AddCommon(cmd, a->c);
  cmd->add_option("--axes", a->axes_dir, "folder of axis files (default deploy/axes)");
  cmd->add_option("--duration", a->duration_s, "stop after this many seconds (default: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([a] { RunEmulate(*a); });
}

// move
struct MoveArgs {
  Common c;
  std::string axis_path;
  double to_deg = 0;
  bool relative = false;
};

void RunMove(const MoveArgs& a) {
  const AxisConfig cfg = LoadAxisConfig(a.axis_path);
  auto loop = EventLoop::MakeReal();
  auto bus = MakeBus(*loop, a.c.bus);
  CanOpenMaster master(*loop, *bus, ToolMaster(a.c.timeout_s, true));
  Cia402Axis axis(master, cfg);
  auto check = [&](AxisResult r, const std::string& what) {
    if (r == AxisResult::kOk) return;
    throw std::runtime_error(cfg.name + ": " + what + ": " + ToString(r) +
                             (axis.fault() ? " (" + axis.fault()->message + ")" : ""));
  };
  check(axis.Enable(cfg.boot_timeout_s + 5.0), "enable");
  check(axis.MoveTo(a.to_deg, a.relative, 1.0), "move");
  check(axis.WaitTargetReached(60.0), "target reached");
  std::printf("%s at %.4f deg\n", cfg.name.c_str(), axis.actual_position_deg());
  axis.Disable(1.0);
}

void AddMove(CLI::App* can) {
  auto a = std::make_shared<MoveArgs>();
  auto* cmd = can->add_subcommand("move", "Boot and enable one axis from its file, move it, wait for target reached");
  AddCommon(cmd, a->c);
  cmd->add_option("--axis", a->axis_path, "axis file, e.g. deploy/axes/pan.yaml")->required();
  cmd->add_option("--to", a->to_deg, "target angle in degrees")->required();
  cmd->add_flag("--relative", a->relative, "--to is relative to the present target");
  cmd->callback([a] { RunMove(*a); });
}

verge::cli::Registrar reg("can", [](CLI::App& app) {
  auto* can = app.add_subcommand("can", "CAN bus bring-up: NMT, SDO read/write, bus dump, drive emulators");
  can->require_subcommand(1);
  AddNmt(can);
  AddSdo(can);
  AddDump(can);
  AddReplay(can);
  AddEmulate(can);
  AddMove(can);
});

}  // namespace
