// Typed writers and readers of the project's topics (topics.h).
//
//   dds::Writer<msg::CycleGrant> grants(participant);
//   grants.WaitForReaders(1, 2.0);
//   grants.Write(grant);                       // false: not sent (logged, counted)
//
//   dds::Reader<msg::CycleGrant> reader(participant, {
//       .on_sample = [&](const msg::CycleGrant& g, const dds::SampleMeta&) { ... },
//       .on_liveliness = [&](const dds::LivelinessEvent& e) { ... }});
//
// A reader validates every sample (validate.h) before its callback sees it;
// rejected samples are counted (stats()) and logged with the reason. Payloads
// that cannot even be decoded are dropped by the type support and counted in
// UndecodableSamples(). Callbacks run on a Fast DDS thread, one at a time per
// reader; set them in the options, before the reader exists, so that no
// sample arrives before its callback.
#pragma once

#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastrtps/utils/md5.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>
#include <algorithm>

#include "dds/participant.h"
#include "dds/topics.h"
#include "dds/validate.h"

namespace verge::dds {

// Identity and timing of one received sample.
struct SampleMeta {
  std::string writer;                  // GUID of the writer that sent it (hex)
  std::string participant;             // GUID prefix of the writer's participant (hex)
  double source_timestamp_unix_s = 0;  // when the writer wrote it
};

// A matched writer's liveliness changed (writer liveliness lease 1.5 s), or
// the writer went away altogether (alive == false, counts == -1: unmatched,
// e.g. its process was killed and the participant lease expired). The
// scheduler's "task's liveliness lost" is any event with alive == false.
struct LivelinessEvent {
  std::string writer;  // GUID of the writer (hex), as SampleMeta::writer
  bool alive = false;  // false: liveliness lost (the writer's process died or hung)
  int alive_count = 0;
  int not_alive_count = 0;
};

// Matched peers of an endpoint changed.
struct MatchEvent {
  std::string peer;         // GUID of the remote endpoint (hex)
  std::string participant;  // GUID prefix of the remote endpoint's participant (hex)
  bool matched = false;
  int current_count = 0;
};

// An instance of a keyed topic has no live writer any more (its writer was
// lost or unregistered it) or was disposed; `key` holds its key fields.
enum class InstanceGone { kNoWriters, kDisposed };

struct ReaderStats {
  uint64_t accepted = 0;
  uint64_t rejected = 0;
  std::string last_rejection;  // "<topic>: <field>: <problem>"
};

namespace detail {

// An instance or endpoint handle as hex (32 digits). The handle of a remote
// endpoint is its GUID: 12 bytes of its participant's GUID prefix, then 4 of
// entity id; ParticipantOfHandle() is the prefix part (24 digits).
std::string HandleToString(const fdds::InstanceHandle_t& handle);
std::string ParticipantOfHandle(const fdds::InstanceHandle_t& endpoint);
double ToUnixSeconds(const eprosima::fastrtps::rtps::Time_t& time);
// Logs a rejected sample: the first 20 of a reader, then every 1000th.
void LogRejection(const std::string& topic, const std::string& reason, uint64_t count);
void LogWriteFailure(const std::string& topic, const std::string& what, uint64_t count);
void LogUndecodable(const std::string& type_name, uint64_t count);
std::atomic<uint64_t>& UndecodableCounter(const std::string& type_name);

// The generated type support with two repairs:
//  - decoding failures (malformed CDR: a bool that is neither 0 nor 1, a
//    length past the end, ...) are caught, counted and reported to Fast DDS as
//    "cannot deserialise", which drops the sample;
//  - the instance key hash is computed over a zeroed buffer. The generated
//    getKey() serialises the key into a buffer it never clears, and CDR
//    alignment padding between key strings is skipped, not written: the hash
//    of (task, policy, condition) then depended on earlier keys, and one
//    instance got two handles (a late joiner saw two "latest" profiles). The
//    generated version also shares that buffer between threads.
template <class PubSub>
class SafeType : public PubSub {
 public:
  using Data = typename PubSub::type;

  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5 = false) override {
    if (!this->m_isGetKeyDefined) return false;
    const size_t max_size = Data::getKeyMaxCdrSerializedSize();
    std::vector<char> buffer(std::max<size_t>(max_size, 16), 0);
    eprosima::fastcdr::FastBuffer fast_buffer(buffer.data(), max_size);
    eprosima::fastcdr::Cdr ser(fast_buffer, eprosima::fastcdr::Cdr::BIG_ENDIANNESS);
    static_cast<Data*>(data)->serializeKey(ser);
    if (force_md5 || max_size > 16) {
      ::MD5 md5;
      md5.init();
      md5.update(reinterpret_cast<unsigned char*>(buffer.data()),
                 static_cast<unsigned int>(ser.getSerializedDataLength()));
      md5.finalize();
      for (int i = 0; i < 16; ++i) handle->value[i] = md5.digest[i];
    } else {
      for (int i = 0; i < 16; ++i) handle->value[i] = static_cast<uint8_t>(buffer[static_cast<size_t>(i)]);
    }
    return true;
  }

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    bool ok = false;
    try {
      ok = PubSub::deserialize(payload, data);
    } catch (...) {
      ok = false;
    }
    if (!ok) {
      auto& counter = UndecodableCounter(this->getName());
      LogUndecodable(this->getName(), ++counter);
    }
    return ok;
  }
};

template <class T>
fdds::TypeSupport MakeTypeSupport() {
  return fdds::TypeSupport(new SafeType<typename TopicTraits<T>::PubSubType>());
}

// The number of matched peers of a writer or reader, which Fast DDS's
// listener thread sets and other threads read or wait for.
class MatchedCount {
 public:
  int get() const { return count_.load(); }
  void Set(int count) {
    {
      std::lock_guard lock(mutex_);
      count_ = count;
    }
    cv_.notify_all();
  }
  // Waits until the count is `count` at least; false on timeout.
  bool WaitFor(int count, double timeout_s) {
    std::unique_lock lock(mutex_);
    return cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return count_.load() >= count; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::atomic<int> count_{0};
};

}  // namespace detail

// How many payloads of `T` this process could not decode (all readers).
template <class T>
uint64_t UndecodableSamples() {
  return detail::UndecodableCounter(typename TopicTraits<T>::PubSubType().getName()).load();
}

template <class T>
bool IsAligned(const void* p) {
  return reinterpret_cast<std::uintptr_t>(p) % alignof(T) == 0;
}

template <class T>
class Writer : private fdds::DataWriterListener {
 public:
  struct Options {
    std::string topic = TopicTraits<T>::kTopic;
    std::string profile = std::string(TopicTraits<T>::kRole) + ".writer";
    std::function<void(const MatchEvent&)> on_matched{};
  };

  // Alike Reader's constructor and destructor on purpose: Fast DDS creates and
  // deletes writers and readers by calls of their own (publisher, subscriber).
  explicit Writer(Participant& participant, Options options = {})
      : core_(participant.core()), options_(std::move(options)) {
    topic_ = core_->GetTopic(options_.topic, detail::MakeTypeSupport<T>());
    writer_ = core_->publisher()->create_datawriter_with_profile(topic_, options_.profile, this,
                                                                 fdds::StatusMask::all());
    if (!writer_) {
      throw std::runtime_error("cannot create DDS writer on " + options_.topic + " with profile " +
                               options_.profile);
    }
  }
  ~Writer() override {
    writer_->set_listener(nullptr);
    core_->publisher()->delete_datawriter(writer_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Publishes `sample`. False (logged, counted) when Fast DDS refused it, e.g.
  // a reliable keep-all history stayed full for max_blocking_time.
  bool Write(const T& sample) {
    if (writer_->write(const_cast<T*>(&sample))) {
      ++written_;
      return true;
    }
    detail::LogWriteFailure(options_.topic, "write() failed", ++failed_);
    return false;
  }

  // Zero-copy publication for plain types (StereoFrame): `fill` writes the
  // sample in place in the writer's pool. False when no sample could be
  // loaned or the write failed.
  template <class Fill>
  bool WriteLoaned(Fill&& fill) {
    void* memory = nullptr;
    if (writer_->loan_sample(memory) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      detail::LogWriteFailure(options_.topic, "loan_sample() failed", ++failed_);
      return false;
    }
    if (IsAligned<T>(memory)) {
      fill(*static_cast<T*>(memory));
    } else {
      // Fast DDS 2.9 places a loaned plain sample after the payload's 4-byte
      // encapsulation header: 4-byte aligned only, where T (doubles) needs 8
      // (UBSan: misaligned reference). Such a loan is filled through an
      // aligned sample and copied in (plain type: its bytes are the sample).
      std::lock_guard lock(scratch_mutex_);
      if (!scratch_) scratch_ = std::make_unique<T>();
      fill(*scratch_);
      std::memcpy(memory, static_cast<const void*>(scratch_.get()), sizeof(T));
    }
    if (writer_->write(memory)) {
      ++written_;
      return true;
    }
    writer_->discard_loan(memory);
    detail::LogWriteFailure(options_.topic, "write() of a loaned sample failed", ++failed_);
    return false;
  }

  // Unregisters the instance with `key`'s key fields: readers see
  // InstanceGone::kNoWriters for it (e.g. a profile no longer offered).
  bool Unregister(const T& key) {
    return writer_->unregister_instance(const_cast<T*>(&key), fdds::HANDLE_NIL) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

  int matched_readers() const { return matched_.get(); }
  // Waits until at least `count` readers matched; false on timeout.
  bool WaitForReaders(int count, double timeout_s) { return matched_.WaitFor(count, timeout_s); }
  // Waits until every matched reliable reader acknowledged all samples.
  bool WaitForAcknowledgments(double timeout_s) {
    auto sec = static_cast<int32_t>(timeout_s);
    auto nsec = static_cast<uint32_t>((timeout_s - sec) * 1e9);
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(sec, nsec)) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }
  uint64_t written() const { return written_.load(); }
  uint64_t failed() const { return failed_.load(); }
  fdds::DataWriter* raw() { return writer_; }

 private:
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& status) override {
    matched_.Set(status.current_count);
    if (options_.on_matched) {
      options_.on_matched({detail::HandleToString(status.last_subscription_handle),
                           detail::ParticipantOfHandle(status.last_subscription_handle),
                           status.current_count_change > 0, status.current_count});
    }
  }

  std::shared_ptr<detail::ParticipantCore> core_;
  Options options_;
  fdds::Topic* topic_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
  detail::MatchedCount matched_;
  std::atomic<uint64_t> written_{0};
  std::atomic<uint64_t> failed_{0};
  std::mutex scratch_mutex_;
  std::unique_ptr<T> scratch_;  // aligned copy for a misaligned loan (WriteLoaned)
};

template <class T>
class Reader : private fdds::DataReaderListener {
 public:
  struct Options {
    std::function<void(const T&, const SampleMeta&)> on_sample{};
    // Returns "" to accept or the reason to reject. Empty: Validate(sample, {}).
    std::function<std::string(const T&)> validate{};
    std::function<void(const T& key, InstanceGone)> on_instance_gone{};
    std::function<void(const LivelinessEvent&)> on_liveliness{};
    std::function<void(const MatchEvent&)> on_matched{};
    std::function<void(const std::string& reason)> on_rejected{};
    std::string topic = TopicTraits<T>::kTopic;
    std::string profile = std::string(TopicTraits<T>::kRole) + ".reader";
  };

  // Alike Writer's constructor and destructor on purpose (see there).
  explicit Reader(Participant& participant, Options options = {})
      : core_(participant.core()), options_(std::move(options)) {
    if (!options_.validate) {
      options_.validate = [](const T& sample) { return Validate(sample, ValidationContext{}); };
    }
    topic_ = core_->GetTopic(options_.topic, detail::MakeTypeSupport<T>());
    reader_ = core_->subscriber()->create_datareader_with_profile(topic_, options_.profile, this,
                                                                  fdds::StatusMask::all());
    if (!reader_) {
      throw std::runtime_error("cannot create DDS reader on " + options_.topic + " with profile " +
                               options_.profile);
    }
  }
  ~Reader() override {
    reader_->set_listener(nullptr);
    core_->subscriber()->delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  ReaderStats stats() const {
    std::lock_guard lock(stats_mutex_);
    return stats_;
  }
  int matched_writers() const { return matched_.get(); }
  bool WaitForWriters(int count, double timeout_s) { return matched_.WaitFor(count, timeout_s); }
  fdds::DataReader* raw() { return reader_; }

 private:
  static constexpr int kMaxTakesPerCallback = 4096;  // bound the loop even under a flood

  void on_data_available(fdds::DataReader* reader) override {
    fdds::LoanableSequence<T> data;
    fdds::SampleInfoSeq infos;
    for (int round = 0; round < kMaxTakesPerCallback; ++round) {
      if (reader->take(data, infos, 64) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) break;
      for (fdds::LoanableCollection::size_type i = 0; i < infos.length(); ++i) {
        // A loaned plain sample (StereoFrame) sits 4 bytes into its payload
        // (see WriteLoaned): misaligned for T, it is copied to an aligned one.
        const void* element = data.buffer()[i];
        if (IsAligned<T>(element)) {
          Handle(*static_cast<const T*>(element), infos[i]);
        } else {
          std::lock_guard lock(scratch_mutex_);
          if (!scratch_) scratch_ = std::make_unique<T>();
          std::memcpy(static_cast<void*>(scratch_.get()), element, sizeof(T));
          Handle(*scratch_, infos[i]);
        }
      }
      reader->return_loan(data, infos);
    }
  }

  void Handle(const T& sample, const fdds::SampleInfo& info) {
    std::lock_guard callback_lock(callback_mutex_);
    const std::string writer = detail::HandleToString(info.publication_handle);
    if (!info.valid_data) {
      // A writer unregistered or disposed an instance of a keyed topic.
      const std::string instance = detail::HandleToString(info.instance_handle);
      if (info.instance_state == fdds::NOT_ALIVE_DISPOSED_INSTANCE_STATE) {
        DropInstance(instance, InstanceGone::kDisposed);
      } else {
        DropWriterFromInstance(instance, writer);
      }
      return;
    }
    std::string reason;
    try {
      reason = options_.validate(sample);
    } catch (const std::exception& e) {
      reason = std::string("validator threw: ") + e.what();
    }
    if (!reason.empty()) {
      reason = options_.topic + ": " + reason;
      uint64_t count;
      {
        std::lock_guard lock(stats_mutex_);
        count = ++stats_.rejected;
        stats_.last_rejection = reason;
      }
      detail::LogRejection(options_.topic, reason, count);
      if (options_.on_rejected) options_.on_rejected(reason);
      return;
    }
    {
      std::lock_guard lock(stats_mutex_);
      ++stats_.accepted;
    }
    if (info.instance_handle.isDefined() && options_.on_instance_gone) {
      auto [it, inserted] = instances_.try_emplace(detail::HandleToString(info.instance_handle));
      if (inserted) {
        it->second.key = sample;
        KeyOnly(it->second.key);
      }
      it->second.writers.insert(writer);
    }
    if (options_.on_sample) {
      options_.on_sample(sample, SampleMeta{writer, detail::ParticipantOfHandle(info.publication_handle),
                                            detail::ToUnixSeconds(info.source_timestamp)});
    }
  }

  // Bookkeeping for on_instance_gone: which live writers wrote each instance.
  // Fast DDS 2.9 does not deliver a sample when a lost writer leaves an
  // instance without writers, so the reader tracks it itself.
  struct Instance {
    T key;
    std::set<std::string> writers;
  };
  static void KeyOnly(msg::PerformanceProfile& p) { p.budgets().clear(); }
  template <class U>
  static void KeyOnly(U&) {}

  void DropInstance(const std::string& instance, InstanceGone why) {
    auto it = instances_.find(instance);
    if (it == instances_.end()) return;
    T key = std::move(it->second.key);
    instances_.erase(it);
    if (options_.on_instance_gone) options_.on_instance_gone(key, why);
  }
  void DropWriterFromInstance(const std::string& instance, const std::string& writer) {
    auto it = instances_.find(instance);
    if (it == instances_.end()) return;
    it->second.writers.erase(writer);
    if (it->second.writers.empty()) DropInstance(instance, InstanceGone::kNoWriters);
  }
  void DropWriter(const std::string& writer) {
    std::vector<std::string> orphans;
    for (auto& [instance, entry] : instances_) {
      if (entry.writers.erase(writer) && entry.writers.empty()) orphans.push_back(instance);
    }
    for (const auto& instance : orphans) DropInstance(instance, InstanceGone::kNoWriters);
  }

  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& status) override {
    matched_.Set(status.current_count);
    std::lock_guard callback_lock(callback_mutex_);
    const std::string writer = detail::HandleToString(status.last_publication_handle);
    if (options_.on_matched) {
      options_.on_matched({writer, detail::ParticipantOfHandle(status.last_publication_handle),
                           status.current_count_change > 0, status.current_count});
    }
    if (status.current_count_change < 0) {
      // The writer went away (its participant's lease expired, or it was
      // deleted). Fast DDS 2.9 reports no liveliness change for a writer
      // removed with its participant: report it here.
      if (options_.on_liveliness) options_.on_liveliness({writer, false, -1, -1});
      DropWriter(writer);
    }
  }

  void on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& status) override {
    std::lock_guard callback_lock(callback_mutex_);
    if (options_.on_liveliness) {
      options_.on_liveliness({detail::HandleToString(status.last_publication_handle),
                              status.alive_count_change > 0, status.alive_count, status.not_alive_count});
    }
  }

  void on_requested_incompatible_qos(fdds::DataReader*, const fdds::RequestedIncompatibleQosStatus& status) override {
    detail::LogWriteFailure(options_.topic, "incompatible QoS offered by a writer, policy id " +
                                                std::to_string(status.last_policy_id), status.total_count);
  }

  std::shared_ptr<detail::ParticipantCore> core_;
  Options options_;
  fdds::Topic* topic_ = nullptr;
  fdds::DataReader* reader_ = nullptr;
  detail::MatchedCount matched_;
  mutable std::mutex stats_mutex_;
  ReaderStats stats_;
  std::mutex callback_mutex_;  // one user callback at a time; guards instances_
  std::mutex scratch_mutex_;
  std::unique_ptr<T> scratch_;  // aligned copy of a misaligned loaned sample
  std::map<std::string, Instance> instances_;
};

}  // namespace verge::dds
