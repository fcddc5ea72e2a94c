// PDO mapping (CiA 301 section 7.4.7): a PDO carries up to 64 bits made of
// object dictionary entries listed in its mapping object (0x1600+n for
// RPDOs, 0x1A00+n for TPDOs; entry = index << 16 | sub << 8 | bit length),
// with its communication parameters in 0x1400+n / 0x1800+n (sub 1 COB-ID,
// bit 31 = PDO not valid; sub 2 transmission type: 1..240 every n-th SYNC,
// 254/255 event-driven; sub 3 inhibit time in 100 us; sub 5 event timer ms).
//
// The default mapping of the project's CiA 402 axes (docs/CAN.md):
//   RPDO1 0x200+id  controlword 0x6040 (16) + target position 0x607A (32), type 255
//   TPDO1 0x180+id  statusword 0x6041 (16) + position actual 0x6064 (32),   type 255,
//                   sent on every statusword change and on the event timer
//   TPDO2 0x280+id  position actual 0x6064 (32) + velocity actual 0x606C (32), type 1 (every SYNC)
#pragma once

#include <cstdint>
#include <vector>

#include "can/can_frame.h"
#include "can/object_dictionary.h"

namespace verge::can {

struct PdoMapEntry {
  uint16_t index = 0;
  uint8_t sub = 0;
  uint8_t bits = 0;
  uint32_t Encode() const { return static_cast<uint32_t>(index) << 16 | static_cast<uint32_t>(sub) << 8 | bits; }
  static PdoMapEntry Decode(uint32_t v) {
    return {static_cast<uint16_t>(v >> 16), static_cast<uint8_t>(v >> 8), static_cast<uint8_t>(v)};
  }
};

struct PdoConfig {
  uint32_t cob_id = 0;
  uint8_t transmission_type = 255;
  uint16_t inhibit_100us = 0;
  uint16_t event_timer_ms = 0;
  std::vector<PdoMapEntry> mapping;
  int TotalBits() const;
};

inline constexpr uint32_t kPdoInvalid = 0x80000000U;

PdoConfig DefaultRpdo1(uint8_t node_id);
PdoConfig DefaultTpdo1(uint8_t node_id, uint16_t event_timer_ms);
PdoConfig DefaultTpdo2(uint8_t node_id, uint8_t sync_every);

// Server side: adds 0x1400+n/0x1600+n (rx) or 0x1800+n/0x1A00+n (tx) with
// `initial` as their defaults. Writes follow CiA 301's procedure: a mapping
// changes only while sub 0 is 0 and sub 0 is set last (checked: mappable
// objects, total <= 64 bits); a valid PDO's COB-ID cannot change.
void AddPdoObjects(ObjectDictionary& od, bool transmit, int number, const PdoConfig& initial);
// Reads a PDO's current configuration from the dictionary.
PdoConfig ReadPdoConfig(ObjectDictionary& od, bool transmit, int number);

// Packs the mapped values (after their on_read hooks) into a frame.
CanFrame PackPdo(ObjectDictionary& od, const PdoConfig& cfg);
// Writes the values of a received PDO into the dictionary (through Write(),
// hooks included). Returns an abort code; kAbortPdoLength when the frame is
// shorter than the mapping.
uint32_t UnpackPdo(ObjectDictionary& od, const PdoConfig& cfg, const CanFrame& f);

// Reads `bits` bits at `bit_offset` of a frame's data, little-endian.
uint64_t ExtractBits(const CanFrame& f, int bit_offset, int bits);

}  // namespace verge::can
