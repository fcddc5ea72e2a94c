// A CANopen object dictionary for server nodes (the drive emulator): entries
// addressed by (index, sub-index), each with a fixed size (or a variable-size
// visible string), an access type, a PDO-mappable flag, and optional hooks:
// `on_read` refreshes the value before it is read, `on_write` validates and
// applies a write and returns an SDO abort code (0 = accepted).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "can/canopen.h"

namespace verge::can {

enum class Access { kRO, kWO, kRW, kConst };

struct OdEntry {
  std::string name;
  Access access = Access::kRW;
  size_t size = 0;          // bytes; 0 for a visible string (any length)
  bool pdo_mappable = false;
  std::vector<uint8_t> value;
  std::vector<uint8_t> default_value;
  std::function<void()> on_read;
  std::function<uint32_t(std::span<const uint8_t>)> on_write;  // before storing; abort code
};

class ObjectDictionary {
 public:
  static constexpr uint32_t Key(uint16_t index, uint8_t sub) { return static_cast<uint32_t>(index) << 8 | sub; }

  OdEntry& Add(uint16_t index, uint8_t sub, std::string name, Access access, size_t size, uint64_t value,
               bool pdo_mappable = false);
  OdEntry& AddString(uint16_t index, uint8_t sub, std::string name, Access access, const std::string& value);

  bool Has(uint16_t index, uint8_t sub) const { return entries_.count(Key(index, sub)) > 0; }
  OdEntry* Find(uint16_t index, uint8_t sub);

  // SDO access: checks existence, access and length; runs the hooks.
  uint32_t Read(uint16_t index, uint8_t sub, std::vector<uint8_t>* out);
  uint32_t Write(uint16_t index, uint8_t sub, std::span<const uint8_t> data);

  // Local access by the application (no access checks, no hooks).
  uint64_t GetUnsigned(uint16_t index, uint8_t sub) const;
  int64_t GetSigned(uint16_t index, uint8_t sub) const;
  void SetValue(uint16_t index, uint8_t sub, uint64_t value);

  // Restores the defaults of all entries with lo <= index <= hi (NMT resets).
  void RestoreDefaults(uint16_t lo, uint16_t hi);

 private:
  std::map<uint32_t, OdEntry> entries_;
};

}  // namespace verge::can
