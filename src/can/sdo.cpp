#include "can/sdo.h"

#include <algorithm>

#include "can/canopen.h"
#include "common/log.h"

namespace verge::can {

using namespace co;

namespace {
// Command specifiers (top three bits of byte 0).
constexpr uint8_t kCcsDownloadSegment = 0, kCcsInitiateDownload = 1, kCcsInitiateUpload = 2,
                  kCcsUploadSegment = 3, kCsAbort = 4;
constexpr uint8_t kScsUploadSegment = 0, kScsDownloadSegment = 1, kScsInitiateUpload = 2,
                  kScsInitiateDownload = 3;

std::string Obj(uint16_t index, uint8_t sub) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%04X:%u", index, sub);
  return b;
}

// Whether `f` has the 8 data bytes of every SDO frame; if not it is counted
// malformed and logged as an ignored `what` ("request", "response").
bool HasEightBytes(const CanFrame& f, uint8_t node_id, const char* what, SdoCounters& counters) {
  if (f.dlc == 8) return true;
  ++counters.malformed;
  log::Get("sdo")->log(co::WarnWorthy(counters.malformed) ? spdlog::level::warn : spdlog::level::debug,
                       "node {}: SDO {} with DLC {} (expected 8) ignored", node_id, what, f.dlc);
  return false;
}

// Sends the 8 data bytes `b` on COB-ID `cob_id`.
void SendSdoFrame(const SendFn& send, uint32_t cob_id, const uint8_t (&b)[8]) {
  CanFrame f;
  f.id = cob_id;
  f.dlc = 8;
  std::copy(b, b + 8, f.data.begin());
  send(f);
}

// (Re)arms `timer` to call `on_timeout` in `timeout_s`, with `timer` reset to
// 0 first, unless the owner of `alive` is gone by then.
void ArmTransferTimer(EventLoop& loop, EventLoop::TimerId& timer, double timeout_s, const std::shared_ptr<bool>& alive,
                      std::function<void()> on_timeout) {
  if (timer) loop.Cancel(timer);
  std::weak_ptr<bool> weak = alive;
  timer = loop.CallAfter(timeout_s, [&timer, weak, on_timeout = std::move(on_timeout)] {
    if (weak.expired()) return;
    timer = 0;
    on_timeout();
  });
}
}  // namespace

uint32_t SdoResult::AsU32() const {
  uint32_t v = 0;
  for (size_t i = 0; i < data.size() && i < 4; ++i) v |= static_cast<uint32_t>(data[i]) << (8 * i);
  return v;
}

// ---------------------------------------------------------------- client

SdoClient::SdoClient(EventLoop& loop, SendFn send, uint8_t node_id, double timeout_s)
    : loop_(loop), send_(std::move(send)), node_id_(node_id), timeout_s_(timeout_s) {}

SdoClient::~SdoClient() {
  *alive_ = false;
  if (timer_) loop_.Cancel(timer_);
}

void SdoClient::Upload(uint16_t index, uint8_t sub, Callback done) {
  queue_.push_back({true, index, sub, {}, std::move(done)});
  if (!active_) StartNext();
}

void SdoClient::Download(uint16_t index, uint8_t sub, std::vector<uint8_t> data, Callback done) {
  queue_.push_back({false, index, sub, std::move(data), std::move(done)});
  if (!active_) StartNext();
}

SdoResult SdoClient::WriteU16(uint16_t i, uint8_t s, uint16_t v) {
  return Write(i, s, {static_cast<uint8_t>(v), static_cast<uint8_t>(v >> 8)});
}

SdoResult SdoClient::WriteU32(uint16_t i, uint8_t s, uint32_t v) {
  std::vector<uint8_t> d(4);
  PutU32(d.data(), v);
  return Write(i, s, std::move(d));
}

SdoResult SdoClient::RunBlocking(bool upload, uint16_t index, uint8_t sub, std::vector<uint8_t> data) {
  bool done = false;
  SdoResult result;
  auto cb = [&](const SdoResult& r) {
    result = r;
    done = true;
  };
  if (upload) {
    Upload(index, sub, cb);
  } else {
    Download(index, sub, std::move(data), cb);
  }
  // Queued transfers ahead of this one each have their own timeout; bound the wait overall.
  const double deadline = loop_.Now() + timeout_s_ * static_cast<double>(queue_.size() + 2) + 1.0;
  loop_.RunUntil([&] { return done; }, deadline);
  if (!done) {
    result.error = "no answer from node " + std::to_string(node_id_) + " for " + Obj(index, sub);
    result.abort_code = kAbortTimeout;
  }
  return result;
}

SdoResult SdoClient::Read(uint16_t index, uint8_t sub) { return RunBlocking(true, index, sub, {}); }
SdoResult SdoClient::Write(uint16_t index, uint8_t sub, std::vector<uint8_t> data) {
  return RunBlocking(false, index, sub, std::move(data));
}

void SdoClient::SendFrame(const uint8_t (&b)[8]) { SendSdoFrame(send_, kSdoRx + node_id_, b); }

void SdoClient::ArmTimer() {
  ArmTransferTimer(loop_, timer_, timeout_s_, alive_, [this] {
    ++counters_.timeouts;
    Abort(kAbortTimeout, "SDO timeout after " + std::to_string(timeout_s_) + " s");
  });
}

void SdoClient::StartNext() {
  if (queue_.empty()) return;
  cur_ = std::move(queue_.front());
  queue_.pop_front();
  active_ = true;
  ++counters_.transfers;
  phase_ = Phase::kInitiate;
  offset_ = 0;
  toggle_ = 0;
  buffer_.clear();
  size_known_ = false;
  uint8_t b[8] = {};
  PutU16(b + 1, cur_.index);
  b[3] = cur_.sub;
  if (cur_.upload) {
    b[0] = kCcsInitiateUpload << 5;
  } else if (cur_.data.size() <= 4 && !cur_.data.empty()) {
    const uint8_t n = static_cast<uint8_t>(4 - cur_.data.size());
    b[0] = static_cast<uint8_t>(kCcsInitiateDownload << 5 | n << 2 | 0x3);
    std::copy(cur_.data.begin(), cur_.data.end(), b + 4);
  } else {
    b[0] = kCcsInitiateDownload << 5 | 0x1;  // segmented, size indicated
    PutU32(b + 4, static_cast<uint32_t>(cur_.data.size()));
  }
  ArmTimer();
  SendFrame(b);
}

void SdoClient::Finish(SdoResult r) {
  if (timer_) {
    loop_.Cancel(timer_);
    timer_ = 0;
  }
  active_ = false;
  Callback done = std::move(cur_.done);
  std::weak_ptr<bool> alive = alive_;
  if (done) done(r);
  if (alive.expired()) return;
  if (!active_) StartNext();
}

void SdoClient::Abort(uint32_t code, const std::string& why) {
  if (!active_) return;
  uint8_t b[8] = {static_cast<uint8_t>(kCsAbort << 5)};
  PutU16(b + 1, cur_.index);
  b[3] = cur_.sub;
  PutU32(b + 4, code);
  SendFrame(b);
  ++counters_.aborts_sent;
  SdoResult r;
  r.abort_code = code;
  r.error = "node " + std::to_string(node_id_) + " " + Obj(cur_.index, cur_.sub) + ": " + why + ", sent abort " +
            AbortToString(code);
  log::Get("sdo")->warn("{}", r.error);
  Finish(std::move(r));
}

void SdoClient::SendSegment() {
  uint8_t b[8] = {};
  const size_t n = std::min<size_t>(7, cur_.data.size() - offset_);
  const bool last = offset_ + n >= cur_.data.size();
  b[0] = static_cast<uint8_t>(kCcsDownloadSegment << 5 | toggle_ << 4 | (7 - n) << 1 | (last ? 1 : 0));
  std::copy(cur_.data.begin() + offset_, cur_.data.begin() + offset_ + n, b + 1);
  offset_ += n;
  ArmTimer();
  SendFrame(b);
}

bool SdoClient::HandleFrame(const CanFrame& f) {
  if (f.extended || f.rtr || f.id != kSdoTx + node_id_) return false;
  if (!HasEightBytes(f, node_id_, "response", counters_)) return true;
  if (!active_) {
    ++counters_.unexpected;
    log::Get("sdo")->debug("node {}: SDO response with no transfer under way ignored", node_id_);
    return true;
  }
  const uint8_t* d = f.data.data();
  const uint8_t cs = d[0] >> 5;
  if (cs == kCsAbort) {
    ++counters_.aborts_received;
    SdoResult r;
    r.abort_code = GetU32(d + 4);
    r.aborted_by_peer = true;
    r.error = "node " + std::to_string(node_id_) + " " + Obj(cur_.index, cur_.sub) + ": aborted by the server, " +
              AbortToString(r.abort_code);
    Finish(std::move(r));
    return true;
  }
  // The server command specifier this step of the transfer expects.
  const uint8_t expected = cur_.upload ? (phase_ == Phase::kInitiate ? kScsInitiateUpload : kScsUploadSegment)
                                       : (phase_ == Phase::kInitiate ? kScsInitiateDownload : kScsDownloadSegment);
  if (cs != expected) {
    ++counters_.malformed;
    Abort(kAbortCommand, "unexpected command specifier " + std::to_string(cs));
    return true;
  }
  if (phase_ == Phase::kInitiate) {
    if (GetU16(d + 1) != cur_.index || d[3] != cur_.sub) {
      ++counters_.malformed;
      Abort(kAbortGeneral, "response names object " + Obj(GetU16(d + 1), d[3]));
      return true;
    }
  } else if (((d[0] >> 4) & 1) != toggle_) {
    ++counters_.malformed;
    Abort(kAbortToggle, "toggle bit not alternated");
    return true;
  }
  if (cur_.upload) {
    phase_ == Phase::kInitiate ? OnUploadInitiated(d) : OnUploadSegment(d);
  } else {
    phase_ == Phase::kInitiate ? OnDownloadInitiated() : OnDownloadSegmentAcknowledged();
  }
  return true;
}

void SdoClient::OnUploadInitiated(const uint8_t* d) {
  const bool expedited = d[0] & 0x2, size_ind = d[0] & 0x1;
  if (expedited) {
    const size_t n = size_ind ? 4 - ((d[0] >> 2) & 0x3) : 4;
    SdoResult r;
    r.data.assign(d + 4, d + 4 + n);
    Finish(std::move(r));
    return;
  }
  size_known_ = size_ind;
  expected_size_ = size_ind ? GetU32(d + 4) : 0;
  phase_ = Phase::kSegment;
  toggle_ = 0;
  uint8_t b[8] = {static_cast<uint8_t>(kCcsUploadSegment << 5 | toggle_ << 4)};
  ArmTimer();
  SendFrame(b);
}

void SdoClient::OnUploadSegment(const uint8_t* d) {
  const size_t n = 7 - ((d[0] >> 1) & 0x7);
  buffer_.insert(buffer_.end(), d + 1, d + 1 + n);
  if (buffer_.size() > 65536) {
    Abort(kAbortOutOfMemory, "upload exceeds 64 KiB");
    return;
  }
  if (d[0] & 1) {
    if (size_known_ && buffer_.size() != expected_size_) {
      Abort(kAbortLength,
            "received " + std::to_string(buffer_.size()) + " bytes, announced " + std::to_string(expected_size_));
      return;
    }
    SdoResult r;
    r.data = std::move(buffer_);
    Finish(std::move(r));
    return;
  }
  toggle_ ^= 1;
  uint8_t b[8] = {static_cast<uint8_t>(kCcsUploadSegment << 5 | toggle_ << 4)};
  ArmTimer();
  SendFrame(b);
}

void SdoClient::OnDownloadInitiated() {
  if (cur_.data.size() <= 4 && !cur_.data.empty()) {
    Finish({});
    return;
  }
  phase_ = Phase::kSegment;
  toggle_ = 0;
  SendSegment();
}

void SdoClient::OnDownloadSegmentAcknowledged() {
  if (offset_ >= cur_.data.size()) {
    Finish({});
    return;
  }
  toggle_ ^= 1;
  SendSegment();
}

// ---------------------------------------------------------------- server

SdoServer::SdoServer(EventLoop& loop, SendFn send, uint8_t node_id, ObjectDictionary& od, double timeout_s)
    : loop_(loop), send_(std::move(send)), node_id_(node_id), od_(od), timeout_s_(timeout_s) {}

SdoServer::~SdoServer() {
  *alive_ = false;
  if (timer_) loop_.Cancel(timer_);
}

void SdoServer::Reset() {
  mode_ = Mode::kIdle;
  buffer_.clear();
  if (timer_) {
    loop_.Cancel(timer_);
    timer_ = 0;
  }
}

void SdoServer::Send(const uint8_t (&b)[8]) { SendSdoFrame(send_, kSdoTx + node_id_, b); }

void SdoServer::Abort(uint16_t index, uint8_t sub, uint32_t code) {
  uint8_t b[8] = {static_cast<uint8_t>(kCsAbort << 5)};
  PutU16(b + 1, index);
  b[3] = sub;
  PutU32(b + 4, code);
  ++counters_.aborts_sent;
  Reset();
  Send(b);
}

void SdoServer::ArmTimer() {
  ArmTransferTimer(loop_, timer_, timeout_s_, alive_, [this] {
    if (mode_ == Mode::kIdle) return;
    ++counters_.timeouts;
    log::Get("sdo")->warn("node {}: SDO server transfer of {} timed out", node_id_, Obj(index_, sub_));
    Abort(index_, sub_, kAbortTimeout);
  });
}

bool SdoServer::HandleFrame(const CanFrame& f) {
  if (f.extended || f.rtr || f.id != kSdoRx + node_id_) return false;
  if (!HasEightBytes(f, node_id_, "request", counters_)) return true;
  const uint8_t* d = f.data.data();
  switch (const uint8_t cs = d[0] >> 5) {
    case kCsAbort:
      ++counters_.aborts_received;
      Reset();
      break;
    case kCcsInitiateDownload:
      OnInitiateDownload(d);
      break;
    case kCcsDownloadSegment:
      OnDownloadSegment(d);
      break;
    case kCcsInitiateUpload:
      OnInitiateUpload(d);
      break;
    case kCcsUploadSegment:
      OnUploadSegment(d);
      break;
    default:
      ++counters_.malformed;
      log::Get("sdo")->log(co::WarnWorthy(counters_.malformed) ? spdlog::level::warn : spdlog::level::debug,
                           "node {}: SDO request with unknown command specifier {}", node_id_, cs);
      Abort(GetU16(d + 1), d[3], kAbortCommand);
  }
  return true;
}

void SdoServer::OnInitiateDownload(const uint8_t* d) {
  const uint16_t index = GetU16(d + 1);
  const uint8_t sub = d[3];
  Reset();
  const bool expedited = d[0] & 0x2, size_ind = d[0] & 0x1;
  index_ = index;
  sub_ = sub;
  if (expedited) {
    const size_t n = size_ind ? 4 - ((d[0] >> 2) & 0x3) : 4;
    buffer_.assign(d + 4, d + 4 + n);
    const uint32_t abort = od_.Write(index, sub, buffer_);
    if (abort) {
      Abort(index, sub, abort);
      return;
    }
    uint8_t b[8] = {static_cast<uint8_t>(kScsInitiateDownload << 5)};
    PutU16(b + 1, index);
    b[3] = sub;
    Send(b);
    buffer_.clear();
    if (on_written_) on_written_(index, sub);
    return;
  }
  // Segmented: check the object now so that a bad target aborts at once.
  if (!od_.Has(index, sub)) {
    std::vector<uint8_t> dummy;
    Abort(index, sub, od_.Read(index, sub, &dummy));
    return;
  }
  size_known_ = size_ind;
  expected_size_ = size_ind ? GetU32(d + 4) : 0;
  if (size_known_ && expected_size_ > 255) {
    Abort(index, sub, kAbortLengthHigh);
    return;
  }
  mode_ = Mode::kDownload;
  toggle_ = 0;
  uint8_t b[8] = {static_cast<uint8_t>(kScsInitiateDownload << 5)};
  PutU16(b + 1, index);
  b[3] = sub;
  ArmTimer();
  Send(b);
}

bool SdoServer::SegmentInTurn(const uint8_t* d, Mode mode) {
  if (mode_ != mode) {
    ++counters_.malformed;
    Abort(index_, sub_, kAbortCommand);
    return false;
  }
  if (((d[0] >> 4) & 1) != toggle_) {
    ++counters_.malformed;
    log::Get("sdo")->log(co::WarnWorthy(counters_.malformed) ? spdlog::level::warn : spdlog::level::debug,
                         "node {}: SDO {} of {}: toggle bit not alternated", node_id_,
                         mode == Mode::kUpload ? "upload" : "download", Obj(index_, sub_));
    Abort(index_, sub_, kAbortToggle);
    return false;
  }
  return true;
}

void SdoServer::OnDownloadSegment(const uint8_t* d) {
  if (!SegmentInTurn(d, Mode::kDownload)) return;
  const size_t n = 7 - ((d[0] >> 1) & 0x7);
  buffer_.insert(buffer_.end(), d + 1, d + 1 + n);
  if (buffer_.size() > 255) {
    Abort(index_, sub_, kAbortLengthHigh);
    return;
  }
  uint8_t b[8] = {static_cast<uint8_t>(kScsDownloadSegment << 5 | toggle_ << 4)};
  toggle_ ^= 1;
  if (d[0] & 1) {
    if (size_known_ && buffer_.size() != expected_size_) {
      Abort(index_, sub_, kAbortLength);
      return;
    }
    const uint16_t i = index_;
    const uint8_t s = sub_;
    const uint32_t abort = od_.Write(i, s, buffer_);
    if (abort) {
      Abort(i, s, abort);
      return;
    }
    Reset();
    Send(b);
    if (on_written_) on_written_(i, s);
    return;
  }
  ArmTimer();
  Send(b);
}

void SdoServer::OnInitiateUpload(const uint8_t* d) {
  const uint16_t index = GetU16(d + 1);
  const uint8_t sub = d[3];
  Reset();
  std::vector<uint8_t> value;
  const uint32_t abort = od_.Read(index, sub, &value);
  if (abort) {
    Abort(index, sub, abort);
    return;
  }
  uint8_t b[8] = {};
  PutU16(b + 1, index);
  b[3] = sub;
  if (!value.empty() && value.size() <= 4) {
    b[0] = static_cast<uint8_t>(kScsInitiateUpload << 5 | (4 - value.size()) << 2 | 0x3);
    std::copy(value.begin(), value.end(), b + 4);
    Send(b);
    return;
  }
  b[0] = kScsInitiateUpload << 5 | 0x1;
  PutU32(b + 4, static_cast<uint32_t>(value.size()));
  mode_ = Mode::kUpload;
  index_ = index;
  sub_ = sub;
  buffer_ = std::move(value);
  offset_ = 0;
  toggle_ = 0;
  ArmTimer();
  Send(b);
}

void SdoServer::OnUploadSegment(const uint8_t* d) {
  if (!SegmentInTurn(d, Mode::kUpload)) return;
  const size_t n = std::min<size_t>(7, buffer_.size() - offset_);
  const bool last = offset_ + n >= buffer_.size();
  uint8_t b[8] = {static_cast<uint8_t>(kScsUploadSegment << 5 | toggle_ << 4 | (7 - n) << 1 | (last ? 1 : 0))};
  std::copy(buffer_.begin() + offset_, buffer_.begin() + offset_ + n, b + 1);
  offset_ += n;
  toggle_ ^= 1;
  if (last) {
    Reset();
  } else {
    ArmTimer();
  }
  Send(b);
}

}  // namespace verge::can
