#include "dds/participant.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/data_dir.h"
#include "common/error.h"
#include "common/log.h"

namespace verge::dds {
namespace {

using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

// Fast DDS keeps loaded profiles for the whole process; load each file once.
void LoadXmlOnce(const std::string& path) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard lock(mutex);
  if (loaded.count(path)) return;
  if (!std::filesystem::exists(path)) throw InputError(path, "QoS profile file does not exist");
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(path) != ReturnCode::RETCODE_OK) {
    throw InputError(path, "Fast DDS cannot load this XML profile file");
  }
  loaded.insert(path);
}

// 24 lower-case hex digits, the form of SampleMeta::participant and
// MatchEvent::participant (endpoint.h), so that a peer event and a sample
// name the same participant the same way.
std::string GuidPrefixString(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  static const char* kDigits = "0123456789abcdef";
  std::string out;
  out.reserve(2 * eprosima::fastrtps::rtps::GuidPrefix_t::size);
  for (unsigned i = 0; i < eprosima::fastrtps::rtps::GuidPrefix_t::size; ++i) {
    const auto byte = static_cast<unsigned char>(prefix.value[i]);
    out += kDigits[byte >> 4];
    out += kDigits[byte & 0xf];
  }
  return out;
}

}  // namespace

std::string QosDir() {
  if (const char* env = std::getenv("VERGE_QOS_DIR"); env && *env) return env;
  return RequireDataPath("qos");  // the data folder's qos/ (common/data_dir.h)
}

int DomainIdFromEnvironment(int fallback) {
  const char* env = std::getenv("VERGE_DDS_DOMAIN");
  if (!env || !*env) return fallback;
  char* end = nullptr;
  long value = std::strtol(env, &end, 10);
  if (*end != '\0' || value < 0 || value > 232) {
    throw InputError("VERGE_DDS_DOMAIN", std::string("'") + env + "' is not a domain id in 0..232");
  }
  return static_cast<int>(value);
}

const char* ToString(PeerEvent::Kind kind) {
  switch (kind) {
    case PeerEvent::Kind::kDiscovered: return "discovered";
    case PeerEvent::Kind::kLeft: return "left";
    case PeerEvent::Kind::kLost: return "lost";
  }
  return "?";
}

namespace detail {

ParticipantCore::ParticipantCore(const ParticipantOptions& options) : domain_id_(options.domain_id) {
  if (options.domain_id < 0 || options.domain_id > 232) {
    throw InputError("domain id", std::to_string(options.domain_id) + " is outside 0..232");
  }
  const std::string dir = options.qos_dir.empty() ? QosDir() : options.qos_dir;
  LoadXmlOnce(dir + "/topics.xml");
  LoadXmlOnce(dir + "/" + options.profile + ".xml");

  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.profile, qos) != ReturnCode::RETCODE_OK) {
    throw InputError(dir + "/" + options.profile + ".xml", "no participant profile '" + options.profile + "'");
  }
  qos.name(options.name);
  // StatusMask::none(): a participant listener with all statuses would take
  // on_data_available from the readers' own listeners. Discovery callbacks
  // are delivered regardless of the mask.
  participant_ = factory->create_participant(options.domain_id, qos, this, fdds::StatusMask::none());
  if (!participant_) {
    throw std::runtime_error("DDS participant '" + options.name + "' (profile " + options.profile +
                             ", domain " + std::to_string(options.domain_id) + ") could not be created");
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) {
    if (publisher_) participant_->delete_publisher(publisher_);
    if (subscriber_) participant_->delete_subscriber(subscriber_);
    factory->delete_participant(participant_);
    throw std::runtime_error("DDS participant '" + options.name + "': cannot create publisher/subscriber");
  }
}

ParticipantCore::~ParticipantCore() {
  // Endpoints are gone (each held a reference to this core). Reverse order.
  participant_->set_listener(nullptr);
  for (auto it = topics_.rbegin(); it != topics_.rend(); ++it) participant_->delete_topic(*it);
  participant_->delete_subscriber(subscriber_);
  participant_->delete_publisher(publisher_);
  if (fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_) != ReturnCode::RETCODE_OK) {
    log::Get("dds")->error("could not delete the DDS participant cleanly");
  }
}

fdds::Topic* ParticipantCore::GetTopic(const std::string& name, fdds::TypeSupport type) {
  std::lock_guard lock(topics_mutex_);
  for (auto* topic : topics_) {
    if (topic->get_name() == name) {
      if (topic->get_type_name() != type.get_type_name()) {
        throw std::runtime_error("DDS topic '" + name + "' exists with type " + topic->get_type_name());
      }
      return topic;
    }
  }
  if (!participant_->find_type(type.get_type_name())) {
    if (type.register_type(participant_) != ReturnCode::RETCODE_OK) {
      throw std::runtime_error("cannot register DDS type " + type.get_type_name());
    }
  }
  fdds::Topic* topic = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!topic) throw std::runtime_error("cannot create DDS topic '" + name + "'");
  topics_.push_back(topic);
  return topic;
}

void ParticipantCore::AddPeerCallback(std::function<void(const PeerEvent&)> callback) {
  // The peers discovered before the callback was added (discovery starts
  // with the participant) are replayed to it first, in order with later
  // events: both happen under delivery_mutex_.
  std::lock_guard delivery(delivery_mutex_);
  std::map<std::string, std::string> known;
  {
    std::lock_guard lock(peers_mutex_);
    peer_callbacks_.push_back(callback);
    known = peers_;
  }
  for (const auto& [guid, name] : known) callback(PeerEvent{PeerEvent::Kind::kDiscovered, name, guid});
}

std::vector<std::string> ParticipantCore::peer_names() const {
  std::lock_guard lock(peers_mutex_);
  std::vector<std::string> names;
  for (const auto& [guid, name] : peers_) names.push_back(name);
  return names;
}

void ParticipantCore::on_participant_discovery(fdds::DomainParticipant*, ParticipantDiscoveryInfo&& info) {
  PeerEvent event;
  switch (info.status) {
    case ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT: event.kind = PeerEvent::Kind::kDiscovered; break;
    case ParticipantDiscoveryInfo::REMOVED_PARTICIPANT: event.kind = PeerEvent::Kind::kLeft; break;
    case ParticipantDiscoveryInfo::DROPPED_PARTICIPANT: event.kind = PeerEvent::Kind::kLost; break;
    default: return;  // CHANGED_QOS_PARTICIPANT, IGNORED_PARTICIPANT
  }
  event.name = info.info.m_participantName.to_string();
  event.guid_prefix = GuidPrefixString(info.info.m_guid.guidPrefix);
  std::lock_guard delivery(delivery_mutex_);
  std::vector<std::function<void(const PeerEvent&)>> callbacks;
  {
    std::lock_guard lock(peers_mutex_);
    if (event.kind == PeerEvent::Kind::kDiscovered) {
      peers_[event.guid_prefix] = event.name;
    } else {
      peers_.erase(event.guid_prefix);
    }
    callbacks = peer_callbacks_;
  }
  auto logger = log::Get("dds");
  if (event.kind == PeerEvent::Kind::kLost) {
    logger->warn("peer lost (lease expired) name={} guid={}", event.name, event.guid_prefix);
  } else {
    logger->info("peer {} name={} guid={}", ToString(event.kind), event.name, event.guid_prefix);
  }
  for (auto& callback : callbacks) callback(event);
}

}  // namespace detail

Participant::Participant(const ParticipantOptions& options)
    : core_(std::make_shared<detail::ParticipantCore>(options)) {}

}  // namespace verge::dds
