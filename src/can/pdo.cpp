#include "can/pdo.h"

#include "can/canopen.h"

namespace verge::can {

int PdoConfig::TotalBits() const {
  int n = 0;
  for (const auto& e : mapping) n += e.bits;
  return n;
}

PdoConfig DefaultRpdo1(uint8_t node_id) {
  return {co::kRpdo1 + node_id, 255, 0, 0, {{0x6040, 0, 16}, {0x607A, 0, 32}}};
}
PdoConfig DefaultTpdo1(uint8_t node_id, uint16_t event_timer_ms) {
  return {co::kTpdo1 + node_id, 255, 0, event_timer_ms, {{0x6041, 0, 16}, {0x6064, 0, 32}}};
}
PdoConfig DefaultTpdo2(uint8_t node_id, uint8_t sync_every) {
  return {co::kTpdo2 + node_id, sync_every, 0, 0, {{0x6064, 0, 32}, {0x606C, 0, 32}}};
}

void AddPdoObjects(ObjectDictionary& od, bool transmit, int number, const PdoConfig& initial) {
  const uint16_t comm = static_cast<uint16_t>((transmit ? 0x1800 : 0x1400) + number);
  const uint16_t map = static_cast<uint16_t>((transmit ? 0x1A00 : 0x1600) + number);
  od.Add(comm, 0, "highest sub-index", Access::kConst, 1, transmit ? 5 : 2);
  od.Add(comm, 1, "COB-ID", Access::kRW, 4, initial.cob_id).on_write = [&od, comm](std::span<const uint8_t> d) {
    const uint32_t old = static_cast<uint32_t>(od.GetUnsigned(comm, 1));
    const uint32_t v = co::GetU32(d.data());
    const bool old_valid = !(old & kPdoInvalid), new_valid = !(v & kPdoInvalid);
    if (old_valid && new_valid && (old & 0x7FF) != (v & 0x7FF)) return static_cast<uint32_t>(co::kAbortValueRange);
    if (v & 0x20000000U) return static_cast<uint32_t>(co::kAbortValueRange);  // 29-bit ids not supported
    return 0u;
  };
  od.Add(comm, 2, "transmission type", Access::kRW, 1, initial.transmission_type).on_write =
      [](std::span<const uint8_t> d) {
        const uint8_t t = d[0];
        return (t == 0 || (t >= 241 && t <= 253)) ? static_cast<uint32_t>(co::kAbortValueRange) : 0u;
      };
  if (transmit) {
    od.Add(comm, 3, "inhibit time", Access::kRW, 2, initial.inhibit_100us);
    od.Add(comm, 5, "event timer", Access::kRW, 2, initial.event_timer_ms);
  }
  od.Add(map, 0, "number of mapped objects", Access::kRW, 1, initial.mapping.size()).on_write =
      [&od, map](std::span<const uint8_t> d) {
        const uint8_t n = d[0];
        if (n > 8) return static_cast<uint32_t>(co::kAbortValueHigh);
        int bits = 0;
        for (uint8_t i = 1; i <= n; ++i) {
          const auto e = PdoMapEntry::Decode(static_cast<uint32_t>(od.GetUnsigned(map, i)));
          const OdEntry* target = od.Find(e.index, e.sub);
          if (!target || !target->pdo_mappable || e.bits != 8 * target->size) {
            return static_cast<uint32_t>(co::kAbortNotMappable);
          }
          bits += e.bits;
        }
        if (bits > 64) return static_cast<uint32_t>(co::kAbortPdoLength);
        return 0u;
      };
  for (uint8_t i = 1; i <= 8; ++i) {
    const uint32_t v = i <= initial.mapping.size() ? initial.mapping[i - 1].Encode() : 0;
    od.Add(map, i, "mapped object", Access::kRW, 4, v).on_write = [&od, map](std::span<const uint8_t>) {
      return od.GetUnsigned(map, 0) == 0 ? 0u : static_cast<uint32_t>(co::kAbortUnsupportedAccess);
    };
  }
}

PdoConfig ReadPdoConfig(ObjectDictionary& od, bool transmit, int number) {
  const uint16_t comm = static_cast<uint16_t>((transmit ? 0x1800 : 0x1400) + number);
  const uint16_t map = static_cast<uint16_t>((transmit ? 0x1A00 : 0x1600) + number);
  PdoConfig cfg;
  cfg.cob_id = static_cast<uint32_t>(od.GetUnsigned(comm, 1));
  cfg.transmission_type = static_cast<uint8_t>(od.GetUnsigned(comm, 2));
  if (transmit) {
    cfg.inhibit_100us = static_cast<uint16_t>(od.GetUnsigned(comm, 3));
    cfg.event_timer_ms = static_cast<uint16_t>(od.GetUnsigned(comm, 5));
  }
  const auto n = od.GetUnsigned(map, 0);
  for (uint8_t i = 1; i <= n && i <= 8; ++i) {
    cfg.mapping.push_back(PdoMapEntry::Decode(static_cast<uint32_t>(od.GetUnsigned(map, i))));
  }
  return cfg;
}

CanFrame PackPdo(ObjectDictionary& od, const PdoConfig& cfg) {
  CanFrame f;
  f.id = cfg.cob_id & 0x7FF;
  int byte = 0;
  for (const auto& e : cfg.mapping) {
    std::vector<uint8_t> v;
    od.Read(e.index, e.sub, &v);
    for (int i = 0; i < e.bits / 8 && byte < 8; ++i) f.data[byte++] = i < static_cast<int>(v.size()) ? v[i] : 0;
  }
  f.dlc = static_cast<uint8_t>(byte);
  return f;
}

uint32_t UnpackPdo(ObjectDictionary& od, const PdoConfig& cfg, const CanFrame& f) {
  if (f.dlc * 8 < cfg.TotalBits()) return co::kAbortPdoLength;
  int byte = 0;
  for (const auto& e : cfg.mapping) {
    const int n = e.bits / 8;
    if (const uint32_t abort = od.Write(e.index, e.sub, std::span<const uint8_t>(f.data.data() + byte, n))) return abort;
    byte += n;
  }
  return 0;
}

uint64_t ExtractBits(const CanFrame& f, int bit_offset, int bits) {
  uint64_t raw = 0;
  for (int i = 0; i < 8; ++i) raw |= static_cast<uint64_t>(f.data[i]) << (8 * i);
  raw >>= bit_offset;
  return bits >= 64 ? raw : raw & ((1ULL << bits) - 1);
}

}  // namespace verge::can
