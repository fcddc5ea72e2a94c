// `verge replay`: publishes the StereoFrames of a recording (`verge record
// --frames`) again, with their recorded timing, so that a field run's images
// can be fed to a vergence component offline (record and replay).
//
//   verge replay --in out/demo/record                # as recorded
//   verge replay --in run1 --speed 2 --wait-for-subscriber 5
//
// Frames go out at the recorded intervals between their arrivals (divided by
// --speed). Their exposure times are moved to the present, keeping each
// frame's recorded latency (arrival - exposure), so that the receiver's
// freshness checks see what they saw in the field; --keep-timestamps sends the
// recorded times unchanged. Sequence numbers are the recorded ones.
#if __has_include("SchedulingPubSubTypes.h")  // built with VERGE_WITH_DDS

#include <signal.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "cli.h"
#include "common/signals.h"
#include "common/clock.h"
#include "common/error.h"
#include "dds/process_flags.h"
#include "dds/endpoint.h"

namespace {

using namespace verge::dds;
namespace fs = std::filesystem;


struct ReplayOptions {
  std::string in;
  verge::dds::DdsFlags dds;  // --domain, --qos-profile
  double speed = 1.0;
  double wait_s = 5.0;
  bool keep_timestamps = false;
  int repeat = 1;
};

constexpr size_t kImageBytes = msg::kFramePixels;
constexpr size_t kHeaderBytes = 32;
constexpr size_t kRecordBytes = kHeaderBytes + 2 * kImageBytes;

void RunReplay(const ReplayOptions& o) {
  const fs::path bin = fs::path(o.in) / "frames.bin";
  std::ifstream in(bin, std::ios::binary);
  if (!in) throw verge::InputError(bin.string(), "cannot be read (record with `verge record --frames`)");
  const auto size = fs::file_size(bin);
  if (size == 0 || size % kRecordBytes != 0)
    throw verge::InputError(bin.string(), fmt::format("size {} is not a multiple of a frame record ({} bytes)", size,
                                                      kRecordBytes));
  const size_t count = size / kRecordBytes;

  const ParticipantOptions options = ParticipantOptionsFor(ResolveDds({}, o.dds), "verge-replay");

  verge::signals::Install({SIGINT, SIGTERM});

  std::atomic<int> matched{0};
  Participant participant(options);
  Writer<msg::StereoFrame>::Options wo;
  wo.on_matched = [&](const MatchEvent& e) { matched = e.current_count; };
  Writer<msg::StereoFrame> writer(participant, wo);

  // Wait (bounded) for a subscriber, so that the first frames are not lost.
  const auto wait_start = std::chrono::steady_clock::now();
  while (!verge::signals::StopRequested() && matched == 0 &&
         std::chrono::duration<double>(std::chrono::steady_clock::now() - wait_start).count() < o.wait_s)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (matched == 0) std::fprintf(stderr, "verge replay: no subscriber after %.1f s; publishing anyway\n", o.wait_s);

  std::vector<uint8_t> record(kRecordBytes);
  uint64_t published = 0, failed = 0;
  for (int pass = 0; pass < o.repeat && !verge::signals::StopRequested(); ++pass) {
    in.clear();
    in.seekg(0);
    double first_received = 0;
    const auto pass_start = std::chrono::steady_clock::now();
    for (size_t i = 0; i < count && !verge::signals::StopRequested(); ++i) {
      if (!in.read(reinterpret_cast<char*>(record.data()), static_cast<std::streamsize>(kRecordBytes)))
        throw verge::InputError(bin.string(), fmt::format("frame {} cannot be read", i));
      uint64_t seq;
      double left_exposure, right_exposure, received;
      std::memcpy(&seq, record.data(), 8);
      std::memcpy(&left_exposure, record.data() + 8, 8);
      std::memcpy(&right_exposure, record.data() + 16, 8);
      std::memcpy(&received, record.data() + 24, 8);
      if (i == 0) first_received = received;
      // The recorded timing: frame i goes out (received_i - received_0) / speed after the first.
      const auto due = pass_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>((received - first_received) / o.speed));
      while (!verge::signals::StopRequested() && std::chrono::steady_clock::now() < due)
        std::this_thread::sleep_until(std::min(due, std::chrono::steady_clock::now() + std::chrono::milliseconds(20)));
      if (verge::signals::StopRequested()) break;
      double shift = 0;
      if (!o.keep_timestamps) shift = verge::UnixTimeNow() - received;  // keeps the recorded latency
      const bool ok = writer.WriteLoaned([&](msg::StereoFrame& f) {
        f.sequence_number(seq);
        f.left_exposure_unix_s(left_exposure + shift);
        f.right_exposure_unix_s(right_exposure + shift);
        f.width(msg::kFrameWidth);
        f.height(msg::kFrameHeight);
        std::memcpy(f.left().data(), record.data() + kHeaderBytes, kImageBytes);
        std::memcpy(f.right().data(), record.data() + kHeaderBytes + kImageBytes, kImageBytes);
      });
      ok ? ++published : ++failed;
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // let the last samples leave
  std::fprintf(stderr, "verge replay: published=%llu failed=%llu frames_in_recording=%zu\n",
               static_cast<unsigned long long>(published), static_cast<unsigned long long>(failed), count);
  if (published == 0) throw std::runtime_error("verge replay: nothing was published");
}

// Alike the other subcommands' flag declarations (cmd_record.cpp) on purpose:
// CLI11's idiom, each subcommand with flags of its own.
verge::cli::Registrar reg("replay", [](CLI::App& app) {
  auto* cmd = app.add_subcommand("replay", "Publish a recording's StereoFrames again, with their recorded timing");
  auto o = std::make_shared<ReplayOptions>();
  cmd->add_option("--in", o->in, "recording folder (verge record --frames)")->required();
  AddDdsFlags(*cmd, o->dds);
  cmd->add_option("--speed", o->speed, "replay this many times faster than recorded (default 1)")
      ->check(CLI::Range(0.01, 1000.0));
  cmd->add_option("--wait-for-subscriber", o->wait_s, "seconds to wait for a frame subscriber first (default 5)")
      ->check(CLI::Range(0.0, 600.0));
  cmd->add_flag("--keep-timestamps", o->keep_timestamps, "send the recorded exposure times unchanged");
  cmd->add_option("--repeat", o->repeat, "play the recording this many times (default 1)")->check(CLI::Range(1, 1000));
  cmd->callback([o] { RunReplay(*o); });
});

}  // namespace

#endif  // __has_include("SchedulingPubSubTypes.h")
