#include "can/object_dictionary.h"

#include <stdexcept>

namespace verge::can {

namespace {
std::vector<uint8_t> Bytes(uint64_t v, size_t size) {
  std::vector<uint8_t> out(size);
  for (size_t i = 0; i < size; ++i) out[i] = static_cast<uint8_t>(v >> (8 * i));
  return out;
}
}  // namespace

OdEntry& ObjectDictionary::Add(uint16_t index, uint8_t sub, std::string name, Access access, size_t size,
                               uint64_t value, bool pdo_mappable) {
  if (size == 0 || size > 8) throw std::invalid_argument("ObjectDictionary::Add: size must be 1..8");
  OdEntry& e = entries_[Key(index, sub)];
  e.name = std::move(name);
  e.access = access;
  e.size = size;
  e.pdo_mappable = pdo_mappable;
  e.value = Bytes(value, size);
  e.default_value = e.value;
  return e;
}

OdEntry& ObjectDictionary::AddString(uint16_t index, uint8_t sub, std::string name, Access access,
                                     const std::string& value) {
  OdEntry& e = entries_[Key(index, sub)];
  e.name = std::move(name);
  e.access = access;
  e.size = 0;
  e.value.assign(value.begin(), value.end());
  e.default_value = e.value;
  return e;
}

OdEntry* ObjectDictionary::Find(uint16_t index, uint8_t sub) {
  auto it = entries_.find(Key(index, sub));
  return it == entries_.end() ? nullptr : &it->second;
}

uint32_t ObjectDictionary::Read(uint16_t index, uint8_t sub, std::vector<uint8_t>* out) {
  OdEntry* e = Find(index, sub);
  if (!e) {
    auto it = entries_.lower_bound(Key(index, 0));
    const bool index_exists = it != entries_.end() && (it->first >> 8) == index;
    return index_exists ? co::kAbortNoSubindex : co::kAbortNoObject;
  }
  if (e->access == Access::kWO) return co::kAbortWriteOnly;
  if (e->on_read) e->on_read();
  *out = e->value;
  return co::kAbortNone;
}

uint32_t ObjectDictionary::Write(uint16_t index, uint8_t sub, std::span<const uint8_t> data) {
  OdEntry* e = Find(index, sub);
  if (!e) {
    auto it = entries_.lower_bound(Key(index, 0));
    const bool index_exists = it != entries_.end() && (it->first >> 8) == index;
    return index_exists ? co::kAbortNoSubindex : co::kAbortNoObject;
  }
  if (e->access == Access::kRO || e->access == Access::kConst) return co::kAbortReadOnly;
  if (e->size != 0 && data.size() != e->size) {
    return data.size() > e->size ? co::kAbortLengthHigh : co::kAbortLengthLow;
  }
  if (e->size == 0 && data.size() > 255) return co::kAbortLengthHigh;
  if (e->on_write) {
    if (const uint32_t abort = e->on_write(data)) return abort;
  }
  e->value.assign(data.begin(), data.end());
  return co::kAbortNone;
}

uint64_t ObjectDictionary::GetUnsigned(uint16_t index, uint8_t sub) const {
  auto it = entries_.find(Key(index, sub));
  if (it == entries_.end()) throw std::out_of_range("ObjectDictionary: no entry");
  uint64_t v = 0;
  for (size_t i = 0; i < it->second.value.size() && i < 8; ++i) v |= static_cast<uint64_t>(it->second.value[i]) << (8 * i);
  return v;
}

int64_t ObjectDictionary::GetSigned(uint16_t index, uint8_t sub) const {
  auto it = entries_.find(Key(index, sub));
  if (it == entries_.end()) throw std::out_of_range("ObjectDictionary: no entry");
  const size_t n = it->second.value.size();
  const uint64_t u = GetUnsigned(index, sub);
  if (n >= 8) return static_cast<int64_t>(u);
  const uint64_t sign = 1ULL << (8 * n - 1);
  return static_cast<int64_t>((u ^ sign) - sign);
}

void ObjectDictionary::SetValue(uint16_t index, uint8_t sub, uint64_t value) {
  OdEntry* e = Find(index, sub);
  if (!e) throw std::out_of_range("ObjectDictionary: no entry");
  e->value = Bytes(value, e->size == 0 ? e->value.size() : e->size);
}

void ObjectDictionary::RestoreDefaults(uint16_t lo, uint16_t hi) {
  for (auto& [key, e] : entries_) {
    const uint16_t index = static_cast<uint16_t>(key >> 8);
    if (index >= lo && index <= hi) e.value = e.default_value;
  }
}

}  // namespace verge::can
