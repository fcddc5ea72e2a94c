// Helpers of the DDS tests: task names of this test process, sample makers,
// and a raw Fast DDS participant for garbage writers. The domain and the wait
// are tests/support's, named here too.
#pragma once

#include <unistd.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/clock.h"
#include "dds/participant.h"
#include "dds/topics.h"
#include "support/test_domain.h"
#include "support/wait.h"

namespace verge::dds::testing {

using verge::testing::TestDomain;
using verge::testing::WaitUntil;

// A task name no other test process uses, so that a rare domain collision
// cannot mix samples into the counts.
inline std::string TestTask(const std::string& base = "task") {
  return base + "-" + std::to_string(::getpid());
}

// A participant with raw Fast DDS writers (none of verge_dds's writers), for
// writing garbage on the project's topics. It uses the "loopback" profile of
// the project's XML, which must be loaded already: create a dds::Participant
// first (it loads the XML; tests run with SKIP_DEFAULT_XML_FILE=1).
class RawParticipant {
 public:
  explicit RawParticipant(int domain = TestDomain()) {
    participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant_with_profile(domain, "loopback");
    if (!participant_) throw std::runtime_error("raw participant");
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  }
  ~RawParticipant() {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  RawParticipant(const RawParticipant&) = delete;
  RawParticipant& operator=(const RawParticipant&) = delete;

  // A writer of `type` on `topic` with the data_writer `profile` of the XML;
  // nullptr when Fast DDS refuses it.
  fdds::DataWriter* Writer(fdds::TypeSupport type, const std::string& topic, const std::string& profile) {
    type.register_type(participant_);
    auto* t = participant_->create_topic(topic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (!t) return nullptr;
    return publisher_->create_datawriter_with_profile(t, profile);
  }
  static int Matched(fdds::DataWriter* writer) {
    fdds::PublicationMatchedStatus status;
    writer->get_publication_matched_status(status);
    return status.current_count;
  }
  // Volatile topics: samples written before the writer matched are not sent.
  static bool WaitMatched(fdds::DataWriter* writer, double timeout_s) {
    return WaitUntil([&] { return Matched(writer) >= 1; }, timeout_s);
  }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
};

// Random bytes under another type's name (and key kind), for the decoders:
// write a Sample with a RawParticipant writer of this type.
class RandomBytesType : public fdds::TopicDataType {
 public:
  struct Sample {
    std::vector<uint8_t> bytes;
  };
  RandomBytesType(const std::string& name, uint32_t size, bool keyed) {
    setName(name.c_str());
    m_typeSize = size;
    m_isGetKeyDefined = keyed;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    auto* sample = static_cast<Sample*>(data);
    if (sample->bytes.size() > payload->max_size) return false;
    std::memcpy(payload->data, sample->bytes.data(), sample->bytes.size());
    payload->length = static_cast<uint32_t>(sample->bytes.size());
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<uint32_t()> getSerializedSizeProvider(void*) override {
    return [this] { return m_typeSize; };
  }
  void* createData() override { return new Sample(); }
  void deleteData(void* data) override { delete static_cast<Sample*>(data); }
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool) override {
    if (!m_isGetKeyDefined) return false;
    const auto& b = static_cast<Sample*>(data)->bytes;
    for (size_t i = 0; i < 16; ++i) handle->value[i] = i < b.size() ? b[i] : 0;
    handle->value[15] ^= static_cast<uint8_t>(b.size());
    return true;
  }
};

// Budget k of MakeProfile's profiles: success 1 - 1/(k+1) (+-0.05), sigma_c 2/k.
inline msg::BudgetStats MakeBudget(int k) {
  msg::BudgetStats b;
  b.k(static_cast<uint16_t>(k));
  b.success_rate(1.0 - 1.0 / (k + 1));
  b.success_ci_low(b.success_rate() - 0.05);
  b.success_ci_high(std::min(1.0, b.success_rate() + 0.05));
  b.sigma_c(2.0 / k);
  b.sigma_c_ci_low(1.5 / k);
  b.sigma_c_ci_high(2.5 / k);
  b.accuracy_hist_min_bin(-2);
  b.accuracy_bin_cols(1.0);
  b.accuracy_hist({1, 5, 20, 5, 1});
  b.cycle_mean_s(0.9);
  b.cycle_p50_s(0.85);
  b.cycle_p90_s(1.3);
  b.cycle_max_s(1.74);
  b.dropped_fraction(0.1);
  b.trials(100);
  return b;
}

inline msg::PerformanceProfile MakeProfile(const std::string& task, const std::string& policy,
                                           const std::string& condition, int k_max) {
  msg::PerformanceProfile p;
  p.task(task);
  p.policy(policy);
  p.condition(condition);
  p.serving(policy == "specialised");
  p.computed_at_unix_s(UnixTimeNow());
  p.column_px(8.0);
  for (int k = 1; k <= k_max; ++k) p.budgets().push_back(MakeBudget(k));
  return p;
}

inline msg::CycleGrant MakeGrant(const std::string& task, uint64_t seq, uint32_t revision = 0, int cycles = 3) {
  msg::CycleGrant g;
  g.id().epoch(1000);
  g.id().seq(seq);
  g.revision(revision);
  g.task(task);
  g.cycles(static_cast<uint16_t>(cycles));
  const double now = UnixTimeNow();
  g.start_unix_s(now + 0.1);
  g.period_s(0.7);
  g.deadline_unix_s(now + 0.1 + 0.7 * cycles);
  g.issued_at_unix_s(now);
  return g;
}

// Alike MakeGrant and MakeOutcome on purpose: one setter a field of each message.
inline msg::CycleRequest MakeRequest(const std::string& task) {
  msg::CycleRequest r;
  r.task(task);
  r.wanted_cycles(3);
  r.min_cycles(1);
  r.max_cycles(5);
  r.required_success_rate(0.8);
  r.weight(1.0);
  r.deadline_unix_s(0.0);
  r.sent_at_unix_s(UnixTimeNow());
  return r;
}

inline msg::TaskOutcome MakeOutcome(const std::string& task, uint64_t seq) {
  msg::TaskOutcome o;
  o.grant_id().epoch(1000);
  o.grant_id().seq(seq);
  o.task(task);
  o.cycles_executed(3);
  o.success(true);
  o.final_p_px(0.5);
  o.utility(0.9);
  o.finished_at_unix_s(UnixTimeNow());
  return o;
}

inline msg::VergenceTelemetry MakeTelemetry(const std::string& task) {
  msg::VergenceTelemetry t;
  t.task(task);
  t.p_col(3);
  t.p2_col(4);
  t.p_px(25.0);
  t.action_deg(1.0);
  t.vergence_deg(10.0);
  t.cycle_duration_s(0.8);
  t.drive_state(msg::DRIVE_IDLE);
  t.t_unix_s(UnixTimeNow());
  return t;
}

}  // namespace verge::dds::testing
