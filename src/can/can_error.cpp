#include "can/can_error.h"

#include <linux/can.h>
#include <linux/can/error.h>

#include <cstdio>
#include <initializer_list>

namespace verge::can {

static_assert(kCanErrFlag == CAN_ERR_FLAG);
static_assert(kErrorClassMask == CAN_ERR_MASK);

const char* ToString(BusState s) {
  switch (s) {
    case BusState::kErrorActive: return "error-active";
    case BusState::kErrorWarning: return "error-warning";
    case BusState::kErrorPassive: return "error-passive";
    case BusState::kBusOff: return "bus-off";
  }
  return "unknown";
}

namespace {
void Add(std::string& s, const std::string& part) { s += (s.empty() ? "" : "; ") + part; }

struct BitName {
  uint32_t bit;
  const char* name;
};

// The names of the bits of `v` that are set, in the table's order.
std::string BitNames(uint32_t v, std::initializer_list<BitName> table) {
  std::string s;
  for (const BitName& b : table) {
    if (v & b.bit) Add(s, b.name);
  }
  return s;
}

std::string ProtocolType(uint8_t t) {
  const std::string s = BitNames(t, {{CAN_ERR_PROT_BIT, "bit error"},
                                     {CAN_ERR_PROT_FORM, "form error"},
                                     {CAN_ERR_PROT_STUFF, "stuff error"},
                                     {CAN_ERR_PROT_BIT0, "dominant bit error"},
                                     {CAN_ERR_PROT_BIT1, "recessive bit error"},
                                     {CAN_ERR_PROT_OVERLOAD, "overload"},
                                     {CAN_ERR_PROT_ACTIVE, "active error announcement"},
                                     {CAN_ERR_PROT_TX, "during transmission"}});
  return s.empty() ? "unspecified" : s;
}
}  // namespace

ErrorFrameInfo DecodeErrorFrame(const CanFrame& f) {
  ErrorFrameInfo info;
  if (!f.error) {
    info.description = "not an error frame";
    return info;
  }
  const uint32_t cls = f.id & kErrorClassMask;
  const uint8_t* d = f.data.data();
  std::string s;
  if (cls & CAN_ERR_TX_TIMEOUT) Add(s, "tx timeout");
  if (cls & CAN_ERR_LOSTARB) Add(s, "lost arbitration at bit " + std::to_string(d[0]));
  if (cls & CAN_ERR_CRTL) {
    const uint8_t b = d[1];
    const std::string c = BitNames(b, {{CAN_ERR_CRTL_RX_OVERFLOW, "rx overflow"},
                                       {CAN_ERR_CRTL_TX_OVERFLOW, "tx overflow"},
                                       {CAN_ERR_CRTL_RX_WARNING, "rx error-warning"},
                                       {CAN_ERR_CRTL_TX_WARNING, "tx error-warning"},
                                       {CAN_ERR_CRTL_RX_PASSIVE, "rx error-passive"},
                                       {CAN_ERR_CRTL_TX_PASSIVE, "tx error-passive"},
                                       {CAN_ERR_CRTL_ACTIVE, "back to error-active"}});
    if (b & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) {
      info.state = BusState::kErrorPassive;
    } else if (b & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) {
      info.state = BusState::kErrorWarning;
    } else if (b & CAN_ERR_CRTL_ACTIVE) {
      info.state = BusState::kErrorActive;
    }
    Add(s, "controller: " + (c.empty() ? std::string("unspecified") : c));
  }
  if (cls & CAN_ERR_PROT) {
    char loc[32];
    std::snprintf(loc, sizeof loc, " at location 0x%02X", d[3]);
    Add(s, "protocol violation: " + ProtocolType(d[2]) + loc);
  }
  if (cls & CAN_ERR_TRX) Add(s, "transceiver error");
  if (cls & CAN_ERR_ACK) Add(s, "no acknowledge");
  if (cls & CAN_ERR_BUSERROR) Add(s, "bus error");
  if (cls & CAN_ERR_BUSOFF) {
    Add(s, "bus-off");
    info.state = BusState::kBusOff;
  }
  if (cls & CAN_ERR_RESTARTED) {
    Add(s, "controller restarted");
    info.restarted = true;
    info.state = BusState::kErrorActive;
  }
#ifdef CAN_ERR_CNT
  const bool counters = (cls & CAN_ERR_CNT) || (cls & CAN_ERR_CRTL);
#else
  const bool counters = (cls & CAN_ERR_CRTL) != 0;
#endif
  if (counters) {
    info.tx_error_count = d[6];
    info.rx_error_count = d[7];
    Add(s, "tec=" + std::to_string(d[6]) + " rec=" + std::to_string(d[7]));
  }
  info.description = s.empty() ? "error frame with no error class" : s;
  return info;
}

CanFrame MakeStateErrorFrame(BusState state, uint8_t tec, uint8_t rec) {
  CanFrame f;
  f.error = true;
  f.dlc = 8;
  if (state == BusState::kBusOff) {
    f.id = CAN_ERR_BUSOFF;
    return f;
  }
  f.id = CAN_ERR_CRTL;
#ifdef CAN_ERR_CNT
  f.id |= CAN_ERR_CNT;
#endif
  switch (state) {
    case BusState::kErrorWarning:
      f.data[1] = (tec >= 96 ? CAN_ERR_CRTL_TX_WARNING : 0) | (rec >= 96 ? CAN_ERR_CRTL_RX_WARNING : 0);
      if (!f.data[1]) f.data[1] = CAN_ERR_CRTL_TX_WARNING;
      break;
    case BusState::kErrorPassive:
      f.data[1] = (tec >= 128 ? CAN_ERR_CRTL_TX_PASSIVE : 0) | (rec >= 128 ? CAN_ERR_CRTL_RX_PASSIVE : 0);
      if (!f.data[1]) f.data[1] = CAN_ERR_CRTL_TX_PASSIVE;
      break;
    default:
      f.data[1] = CAN_ERR_CRTL_ACTIVE;
  }
  f.data[6] = tec;
  f.data[7] = rec;
  return f;
}

CanFrame MakeRestartedErrorFrame() {
  CanFrame f;
  f.error = true;
  f.dlc = 8;
  f.id = CAN_ERR_RESTARTED;
  return f;
}

}  // namespace verge::can
