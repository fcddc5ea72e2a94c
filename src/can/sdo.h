// SDO (CiA 301 section 7.2.4): the confirmed read/write of one object
// dictionary entry. Expedited transfers carry up to 4 bytes in the initiate
// frame; longer values go segmented, 7 bytes a segment with an alternating
// toggle bit. Block transfer is not implemented (nothing here needs it).
//
// Client requests go on 0x600 + node id, server responses on 0x580 + node id.
// Both ends run on an EventLoop and take frames from their node's dispatcher
// through HandleFrame(); neither owns the bus. Every transfer has a timeout
// (reset by each frame of the transfer); a timeout sends abort 0x05040000.
// Malformed frames (wrong length, unknown command specifier, a toggle error,
// a response for another object) are counted and logged, never fatal.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "can/can_frame.h"
#include "can/object_dictionary.h"
#include "common/event_loop.h"

namespace verge::can {

using SendFn = std::function<bool(const CanFrame&)>;

struct SdoResult {
  uint32_t abort_code = 0;   // 0 = success; else the abort code sent or received
  bool aborted_by_peer = false;
  std::vector<uint8_t> data; // uploads: the value read
  std::string error;         // readable reason when !ok()
  bool ok() const { return abort_code == 0 && error.empty(); }
  uint32_t AsU32() const;
  int32_t AsI32() const { return static_cast<int32_t>(AsU32()); }
  std::string AsString() const { return std::string(data.begin(), data.end()); }
};

struct SdoCounters {
  uint64_t transfers = 0, aborts_sent = 0, aborts_received = 0, timeouts = 0, malformed = 0, unexpected = 0;
};

class SdoClient {
 public:
  using Callback = std::function<void(const SdoResult&)>;
  SdoClient(EventLoop& loop, SendFn send, uint8_t node_id, double timeout_s = 0.5);
  ~SdoClient();

  // Queued: one transfer at a time per server, in request order.
  void Upload(uint16_t index, uint8_t sub, Callback done);
  void Download(uint16_t index, uint8_t sub, std::vector<uint8_t> data, Callback done);

  // Drive the loop until the transfer ends (never longer than the timeout).
  // Must not be called from inside a loop callback.
  SdoResult Read(uint16_t index, uint8_t sub);
  SdoResult Write(uint16_t index, uint8_t sub, std::vector<uint8_t> data);
  SdoResult WriteU8(uint16_t i, uint8_t s, uint8_t v) { return Write(i, s, {v}); }
  SdoResult WriteU16(uint16_t i, uint8_t s, uint16_t v);
  SdoResult WriteU32(uint16_t i, uint8_t s, uint32_t v);

  // Frames with COB-ID 0x580 + node id; returns true if it was one.
  bool HandleFrame(const CanFrame& f);

  uint8_t node_id() const { return node_id_; }
  bool busy() const { return active_; }
  const SdoCounters& counters() const { return counters_; }
  void set_timeout(double s) { timeout_s_ = s; }

 private:
  struct Request {
    bool upload;
    uint16_t index;
    uint8_t sub;
    std::vector<uint8_t> data;
    Callback done;
  };
  void StartNext();
  void SendFrame(const uint8_t (&b)[8]);
  void ArmTimer();
  void Finish(SdoResult r);
  void Abort(uint32_t code, const std::string& why);
  void SendSegment();
  // The steps of a transfer, after HandleFrame has checked the command
  // specifier, the object (initiate) and the toggle bit (segments).
  void OnUploadInitiated(const uint8_t* d);
  void OnUploadSegment(const uint8_t* d);
  void OnDownloadInitiated();
  void OnDownloadSegmentAcknowledged();
  SdoResult RunBlocking(bool upload, uint16_t index, uint8_t sub, std::vector<uint8_t> data);

  EventLoop& loop_;
  SendFn send_;
  uint8_t node_id_;
  double timeout_s_;
  std::deque<Request> queue_;
  bool active_ = false;
  Request cur_{};
  enum class Phase { kInitiate, kSegment } phase_ = Phase::kInitiate;
  size_t offset_ = 0;
  uint32_t expected_size_ = 0;
  bool size_known_ = false;
  uint8_t toggle_ = 0;
  std::vector<uint8_t> buffer_;
  EventLoop::TimerId timer_ = 0;
  SdoCounters counters_;
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
};

class SdoServer {
 public:
  SdoServer(EventLoop& loop, SendFn send, uint8_t node_id, ObjectDictionary& od, double timeout_s = 1.0);
  ~SdoServer();
  // Frames with COB-ID 0x600 + node id; returns true if it was one.
  bool HandleFrame(const CanFrame& f);
  // Called after every successful download (the application reacts to it).
  void OnWritten(std::function<void(uint16_t index, uint8_t sub)> cb) { on_written_ = std::move(cb); }
  // Drops any transfer under way (NMT reset, stop).
  void Reset();
  const SdoCounters& counters() const { return counters_; }

 private:
  void Send(const uint8_t (&b)[8]);
  void Abort(uint16_t index, uint8_t sub, uint32_t code);
  void ArmTimer();
  // One handler per client command specifier (CiA 301 7.2.4.3); `d` is the
  // frame's 8 data bytes.
  void OnInitiateDownload(const uint8_t* d);
  void OnDownloadSegment(const uint8_t* d);
  void OnInitiateUpload(const uint8_t* d);
  void OnUploadSegment(const uint8_t* d);
  enum class Mode { kIdle, kDownload, kUpload };
  // Whether segment `d` belongs to the transfer under way, a `mode` one, with
  // the toggle bit alternated; if not, counts it malformed and aborts.
  bool SegmentInTurn(const uint8_t* d, Mode mode);

  EventLoop& loop_;
  SendFn send_;
  uint8_t node_id_;
  ObjectDictionary& od_;
  double timeout_s_;
  Mode mode_ = Mode::kIdle;
  uint16_t index_ = 0;
  uint8_t sub_ = 0;
  uint8_t toggle_ = 0;
  size_t offset_ = 0;
  uint32_t expected_size_ = 0;
  bool size_known_ = false;
  std::vector<uint8_t> buffer_;
  EventLoop::TimerId timer_ = 0;
  std::function<void(uint16_t, uint8_t)> on_written_;
  SdoCounters counters_;
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
};

}  // namespace verge::can
