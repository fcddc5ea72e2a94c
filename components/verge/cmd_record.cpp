// `verge record`: records a run from the DDS graph (record and
// replay): grants, outcomes, telemetry and profiles as CSV files, and with
// --frames the stereo frames (frames.csv index + frames.bin pixels) that
// `verge replay` publishes again.
//
//   verge record --out out/demo/record --duration 60
//   verge record --out run1 --frames --max-frames 300     # also the StereoFrames
//
// It only subscribes (participant name verge-record, domain and QoS profile as
// every component: VERGE_DDS_DOMAIN / --domain, VERGE_QOS_PROFILE / --qos-profile).
// Every sample is recorded as it arrived (no validation: the recorder keeps
// what was on the wire). The CSV files are rewritten atomically every
// --flush-every seconds and at the end, so a killed recorder leaves complete
// files; frames.bin is streamed to a temporary file and renamed at the end.
// CAN traffic is recorded beside it in candump -l format by `verge can dump
// --log DIR/can.log --quiet` (SocketCAN: --bus socketcan:can0; CAN over UDP:
// --bus udp-monitor:127.0.0.1:<port>, the port both ends mirror to), as
// deploy/launch/demo.yaml does.
//
// frames.bin: per frame a 32-byte header (uint64 sequence_number, double
// left_exposure_unix_s, double right_exposure_unix_s, double received_unix_s;
// little-endian host order) followed by the left then the right image
// (kFrameWidth x kFrameHeight 8-bit grey each).
#if __has_include("SchedulingPubSubTypes.h")  // built with VERGE_WITH_DDS

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "cli.h"
#include "common/signals.h"
#include "common/atomic_file.h"
#include "common/clock.h"
#include "common/error.h"
#include "dds/process_flags.h"
#include "dds/endpoint.h"

namespace {

using namespace verge::dds;
namespace fs = std::filesystem;


struct RecordOptions {
  std::string out;
  verge::dds::DdsFlags dds;  // --domain, --qos-profile
  double duration_s = 0;  // 0: until SIGINT/SIGTERM
  double flush_every_s = 1.0;
  bool frames = false;
  int max_frames = 1000;
  int frame_every = 1;
};

// Names and reasons in a CSV field: no separators, no line breaks.
std::string Field(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '\r' || c == '"') c = ';';
  return s;
}

class Recording {
 public:
  explicit Recording(const RecordOptions& o) : o_(o) {
    grants_ = "received_unix_s,epoch,seq,revision,task,cycles,start_unix_s,period_s,deadline_unix_s,issued_at_unix_s\n";
    outcomes_ =
        "received_unix_s,epoch,seq,revision,task,cycles_executed,cycles_dropped,cycles_returned,success,final_p_px,"
        "utility,finished_at_unix_s,failure\n";
    telemetry_ =
        "t_unix_s,task,epoch,seq,cycle_index,frame_sequence,dropped,match_valid,p_col,p2_col,p_px,action_deg,"
        "vergence_deg,pan_deg,tilt_deg,cycle_duration_s,drive_state\n";
    profiles_ = "received_unix_s,task,policy,condition,serving,budgets,r_at_k\n";
    frames_index_ = "index,sequence_number,left_exposure_unix_s,right_exposure_unix_s,received_unix_s\n";
    if (o_.frames) {
      frames_tmp_ = (fs::path(o_.out) / "frames.bin.tmp").string();
      frames_file_ = std::fopen(frames_tmp_.c_str(), "wb");
      if (!frames_file_) throw verge::InputError(frames_tmp_, "cannot be written");
    }
  }
  ~Recording() {
    if (frames_file_) std::fclose(frames_file_);
  }

  void Grant(const msg::CycleGrant& g) {
    std::lock_guard lock(mutex_);
    ++n_grants_;
    grants_ += fmt::format("{:.6f},{},{},{},{},{},{:.6f},{:.6f},{:.6f},{:.6f}\n", verge::UnixTimeNow(), g.id().epoch(),
                           g.id().seq(), g.revision(), Field(g.task().to_string()), g.cycles(), g.start_unix_s(),
                           g.period_s(), g.deadline_unix_s(), g.issued_at_unix_s());
  }
  void Outcome(const msg::TaskOutcome& r) {
    std::lock_guard lock(mutex_);
    ++n_outcomes_;
    outcomes_ += fmt::format("{:.6f},{},{},{},{},{},{},{},{},{:.4f},{:.6f},{:.6f},{}\n", verge::UnixTimeNow(),
                             r.grant_id().epoch(), r.grant_id().seq(), r.revision(), Field(r.task().to_string()),
                             r.cycles_executed(), r.cycles_dropped(), r.cycles_returned(), r.success() ? 1 : 0,
                             r.final_p_px(), r.utility(), r.finished_at_unix_s(), Field(r.failure().to_string()));
  }
  void Telemetry(const msg::VergenceTelemetry& v) {
    std::lock_guard lock(mutex_);
    ++n_telemetry_;
    telemetry_ += fmt::format("{:.6f},{},{},{},{},{},{},{},{},{},{:.4f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{}\n",
                              v.t_unix_s(), Field(v.task().to_string()), v.grant_id().epoch(), v.grant_id().seq(),
                              v.cycle_index(), v.frame_sequence(), v.dropped() ? 1 : 0, v.match_valid() ? 1 : 0,
                              v.p_col(), v.p2_col(), v.p_px(), v.action_deg(), v.vergence_deg(), v.pan_deg(),
                              v.tilt_deg(), v.cycle_duration_s(), static_cast<int>(v.drive_state()));
  }
  void Profile(const msg::PerformanceProfile& p) {
    std::lock_guard lock(mutex_);
    profiles_ += fmt::format("{:.6f},{},{},{},{},{},{:.4f}\n", verge::UnixTimeNow(), Field(p.task().to_string()),
                             Field(p.policy().to_string()), Field(p.condition().to_string()), p.serving() ? 1 : 0,
                             p.budgets().size(), p.budgets().empty() ? 0.0 : p.budgets().back().success_rate());
  }
  void Frame(const msg::StereoFrame& f) {
    std::lock_guard lock(mutex_);
    if (!frames_file_ || n_frames_ >= static_cast<uint64_t>(o_.max_frames)) return;
    if ((seen_frames_++ % static_cast<uint64_t>(o_.frame_every)) != 0) return;
    const double received = verge::UnixTimeNow();
    const uint64_t seq = f.sequence_number();
    const double l = f.left_exposure_unix_s(), r = f.right_exposure_unix_s();
    bool ok = std::fwrite(&seq, sizeof seq, 1, frames_file_) == 1 && std::fwrite(&l, sizeof l, 1, frames_file_) == 1 &&
              std::fwrite(&r, sizeof r, 1, frames_file_) == 1 &&
              std::fwrite(&received, sizeof received, 1, frames_file_) == 1 &&
              std::fwrite(f.left().data(), 1, f.left().size(), frames_file_) == f.left().size() &&
              std::fwrite(f.right().data(), 1, f.right().size(), frames_file_) == f.right().size();
    if (!ok) {
      write_failed_ = true;
      return;
    }
    frames_index_ += fmt::format("{},{},{:.6f},{:.6f},{:.6f}\n", n_frames_, seq, l, r, received);
    ++n_frames_;
  }

  // Rewrites the CSV files atomically (the frame index only at Finish, with
  // the frames it indexes).
  void Flush() {
    std::lock_guard lock(mutex_);
    const fs::path dir(o_.out);
    verge::WriteFileAtomic((dir / "grants.csv").string(), grants_);
    verge::WriteFileAtomic((dir / "outcomes.csv").string(), outcomes_);
    verge::WriteFileAtomic((dir / "telemetry.csv").string(), telemetry_);
    verge::WriteFileAtomic((dir / "profiles.csv").string(), profiles_);
  }
  void Finish() {
    Flush();
    std::lock_guard lock(mutex_);
    if (!frames_file_) return;
    std::fflush(frames_file_);
    ::fsync(::fileno(frames_file_));
    std::fclose(frames_file_);
    frames_file_ = nullptr;
    if (write_failed_) throw verge::InputError(frames_tmp_, "could not be written in full (disk full?)");
    const fs::path dir(o_.out);
    fs::rename(frames_tmp_, dir / "frames.bin");
    verge::WriteFileAtomic((dir / "frames.csv").string(), frames_index_);
  }
  std::string Summary() const {
    std::lock_guard lock(mutex_);
    return fmt::format("grants={} outcomes={} telemetry={} frames={}", n_grants_, n_outcomes_, n_telemetry_,
                       n_frames_);
  }

 private:
  RecordOptions o_;
  mutable std::mutex mutex_;
  std::string grants_, outcomes_, telemetry_, profiles_, frames_index_, frames_tmp_;
  std::FILE* frames_file_ = nullptr;
  bool write_failed_ = false;
  uint64_t n_grants_ = 0, n_outcomes_ = 0, n_telemetry_ = 0, n_frames_ = 0, seen_frames_ = 0;
};

template <typename T>
typename Reader<T>::Options Accepting(std::function<void(const T&)> fn) {
  typename Reader<T>::Options o;
  o.on_sample = [fn](const T& s, const SampleMeta&) { fn(s); };
  o.validate = [](const T&) { return std::string(); };
  return o;
}

void RunRecord(const RecordOptions& o) {
  if (o.out.empty()) throw verge::InputError("--out", "a folder is required");
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw verge::InputError(o.out, "cannot be created: " + ec.message());

  const ParticipantOptions options = ParticipantOptionsFor(ResolveDds({}, o.dds), "verge-record");

  verge::signals::Install({SIGINT, SIGTERM});

  Recording rec(o);
  {
    Participant participant(options);
    Reader<msg::CycleGrant> grants(participant, Accepting<msg::CycleGrant>([&](const auto& s) { rec.Grant(s); }));
    Reader<msg::TaskOutcome> outcomes(participant,
                                      Accepting<msg::TaskOutcome>([&](const auto& s) { rec.Outcome(s); }));
    Reader<msg::VergenceTelemetry> telemetry(
        participant, Accepting<msg::VergenceTelemetry>([&](const auto& s) { rec.Telemetry(s); }));
    Reader<msg::PerformanceProfile> profiles(
        participant, Accepting<msg::PerformanceProfile>([&](const auto& s) { rec.Profile(s); }));
    std::unique_ptr<Reader<msg::StereoFrame>> frames;
    if (o.frames)
      frames = std::make_unique<Reader<msg::StereoFrame>>(
          participant, Accepting<msg::StereoFrame>([&](const auto& s) { rec.Frame(s); }));

    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    double next_flush = o.flush_every_s;
    while (!verge::signals::StopRequested() && (o.duration_s <= 0 || elapsed() < o.duration_s)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (elapsed() >= next_flush) {
        rec.Flush();
        next_flush += o.flush_every_s;
      }
    }
  }  // readers and participant gone: no callback runs any more
  rec.Finish();
  std::fprintf(stderr, "verge record: %s -> %s\n", rec.Summary().c_str(), o.out.c_str());
}

// Alike the other subcommands' flag declarations (cmd_replay.cpp) on purpose:
// CLI11's idiom, each subcommand with flags of its own.
verge::cli::Registrar reg("record", [](CLI::App& app) {
  auto* cmd = app.add_subcommand("record", "Record a run from DDS: grants, outcomes, telemetry, profiles (CSV), frames");
  auto o = std::make_shared<RecordOptions>();
  cmd->add_option("--out", o->out, "output folder (created)")->required();
  AddDdsFlags(*cmd, o->dds);
  cmd->add_option("--duration", o->duration_s, "stop after S seconds (default: until SIGINT/SIGTERM)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--flush-every", o->flush_every_s, "seconds between atomic rewrites of the CSV files (default 1)")
      ->check(CLI::Range(0.05, 3600.0));
  cmd->add_flag("--frames", o->frames, "also record the StereoFrames (frames.csv + frames.bin, 0.5 MB each)");
  cmd->add_option("--max-frames", o->max_frames, "at most this many frames (default 1000)")->check(CLI::Range(1, 100000));
  cmd->add_option("--frame-every", o->frame_every, "keep every Nth frame received (default 1)")
      ->check(CLI::Range(1, 1000));
  cmd->callback([o] { RunRecord(*o); });
});

}  // namespace

#endif  // __has_include("SchedulingPubSubTypes.h")
