// A DomainParticipant configured from the project's XML profiles.
//
//   dds::Participant participant({.domain_id = dds::DomainIdFromEnvironment(0),
//                                 .name = "scheduler"});
//   dds::Reader<msg::PerformanceProfile> profiles(participant, {...});
//   dds::Writer<msg::CycleGrant> grants(participant);
//
// The XML is loaded explicitly (deploy/qos/topics.xml and <profile>.xml from
// QosDir()), never from a default file: run with SKIP_DEFAULT_XML_FILE=1 so
// that a stray DEFAULT_FASTRTPS_PROFILES.xml in the working folder cannot
// change the QoS. Writers and readers keep the participant's core alive, so
// entities are deleted in reverse order of creation whatever order the
// owning objects are destroyed in: endpoints, then topics, publisher and
// subscriber, then the participant.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace verge::dds {

namespace fdds = eprosima::fastdds::dds;

// Folder of the QoS XML: $VERGE_QOS_DIR if set, else the data folder's qos/
// (common/data_dir.h: $VERGE_DATA_DIR, an installed tree's share/verge, or
// the source tree's deploy/).
std::string QosDir();

// Domain id from $VERGE_DDS_DOMAIN (0..232), else `fallback`. Throws InputError
// on a malformed value.
int DomainIdFromEnvironment(int fallback = 0);

struct ParticipantOptions {
  int domain_id = 0;
  std::string profile = "loopback";  // participant profile in <QosDir()>/<profile>.xml
  std::string name = "verge";        // participant name peers see
  std::string qos_dir;               // empty: QosDir()
};

// A remote participant appearing or going away (participant lease, 1.5 s in
// the loopback profile).
struct PeerEvent {
  enum class Kind { kDiscovered, kLeft, kLost };  // kLeft: it said goodbye; kLost: lease expired
  Kind kind;
  std::string name;
  std::string guid_prefix;
};
const char* ToString(PeerEvent::Kind kind);

namespace detail {

// Owns the Fast DDS entities that endpoints share. Deleted last.
class ParticipantCore : public fdds::DomainParticipantListener {
 public:
  explicit ParticipantCore(const ParticipantOptions& options);
  ~ParticipantCore() override;

  fdds::DomainParticipant* participant() { return participant_; }
  fdds::Publisher* publisher() { return publisher_; }
  fdds::Subscriber* subscriber() { return subscriber_; }
  // The topic `name` of type `type` (registered on first use); shared by
  // every endpoint of this participant. Throws std::runtime_error.
  fdds::Topic* GetTopic(const std::string& name, fdds::TypeSupport type);

  void AddPeerCallback(std::function<void(const PeerEvent&)> callback);
  std::vector<std::string> peer_names() const;
  int domain_id() const { return domain_id_; }

  void on_participant_discovery(fdds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;

 private:
  int domain_id_;
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  std::mutex topics_mutex_;
  std::vector<fdds::Topic*> topics_;  // creation order
  mutable std::mutex peers_mutex_;
  std::mutex delivery_mutex_;  // orders peer events: replay on AddPeerCallback, then live ones
  std::map<std::string, std::string> peers_;  // guid prefix -> name
  std::vector<std::function<void(const PeerEvent&)>> peer_callbacks_;
};

}  // namespace detail

class Participant {
 public:
  // Throws InputError when the XML cannot be loaded or names no such profile,
  // std::runtime_error when Fast DDS refuses to create the participant.
  explicit Participant(const ParticipantOptions& options = {});

  int domain_id() const { return core_->domain_id(); }
  fdds::DomainParticipant* raw() { return core_->participant(); }
  // Called from a Fast DDS thread for every peer event; keep it short. The
  // peers discovered before this call (discovery starts with the
  // participant) are first replayed to it as kDiscovered, on this thread;
  // events stay in order. The callback must not call OnPeerEvent.
  void OnPeerEvent(std::function<void(const PeerEvent&)> callback) {
    core_->AddPeerCallback(std::move(callback));
  }
  // Names of the remote participants currently alive.
  std::vector<std::string> peer_names() const { return core_->peer_names(); }
  const std::shared_ptr<detail::ParticipantCore>& core() const { return core_; }

 private:
  std::shared_ptr<detail::ParticipantCore> core_;
};

}  // namespace verge::dds
