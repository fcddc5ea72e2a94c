#include "can/can_frame.h"

#include <cstdio>
#include <cstdlib>

#include "can/can_error.h"

namespace verge::can {

CanFrame CanFrame::Make(uint32_t id, std::initializer_list<uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  f.extended = id > kStandardIdMask;
  f.dlc = static_cast<uint8_t>(bytes.size() > 8 ? 8 : bytes.size());
  size_t i = 0;
  for (uint8_t b : bytes) {
    if (i >= 8) break;
    f.data[i++] = b;
  }
  return f;
}

std::string ValidateFrame(const CanFrame& f) {
  if (f.dlc > 8) return "DLC " + std::to_string(f.dlc) + " exceeds 8";
  if (f.error) return "";
  if (!f.extended && f.id > kStandardIdMask) return "11-bit identifier out of range";
  if (f.extended && f.id > kExtendedIdMask) return "29-bit identifier out of range";
  return "";
}

std::string ToCandumpCompact(const CanFrame& f) {
  char buf[64];
  int n;
  if (f.error) {
    n = std::snprintf(buf, sizeof buf, "%08X#", (f.id & kErrorClassMask) | kCanErrFlag);
  } else if (f.extended) {
    n = std::snprintf(buf, sizeof buf, "%08X#", f.id);
  } else {
    n = std::snprintf(buf, sizeof buf, "%03X#", f.id);
  }
  std::string out(buf, n);
  if (f.rtr) {
    out += "R";
    if (f.dlc) out += std::to_string(f.dlc);
    return out;
  }
  static const char* kHex = "0123456789ABCDEF";
  // Never past the 8 data bytes, even for a frame whose DLC is out of range
  // (AdmitForSend logs such frames before refusing them).
  const int len = (f.error || f.dlc > 8) ? 8 : f.dlc;
  for (int i = 0; i < len; ++i) {
    out += kHex[f.data[i] >> 4];
    out += kHex[f.data[i] & 15];
  }
  return out;
}

std::string ToCandumpLog(const CanFrame& f, const std::string& interface, double unix_time_s) {
  char ts[48];
  std::snprintf(ts, sizeof ts, "(%.6f) ", unix_time_s);
  return ts + interface + " " + ToCandumpCompact(f);
}

std::string ToCandumpHuman(const CanFrame& f, const std::string& interface) {
  char buf[96];
  std::string out = "  " + interface + "  ";
  std::snprintf(buf, sizeof buf, f.extended || f.error ? "%08X" : "%03X", f.error ? (f.id | kCanErrFlag) : f.id);
  out += buf;
  std::snprintf(buf, sizeof buf, "   [%u] ", f.dlc);
  out += buf;
  if (f.rtr) return out + " remote request";
  for (int i = 0; i < (f.error ? 8 : f.dlc); ++i) {
    std::snprintf(buf, sizeof buf, " %02X", f.data[i]);
    out += buf;
  }
  if (f.error) out += "   ERRORFRAME " + DecodeErrorFrame(f).description;
  return out;
}

namespace {
int HexVal(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}
}  // namespace

std::optional<CanFrame> ParseCandumpCompact(const std::string& text, std::string* problem) {
  auto fail = [&](const std::string& why) -> std::optional<CanFrame> {
    if (problem) *problem = "'" + text + "': " + why;
    return std::nullopt;
  };
  const size_t hash = text.find('#');
  if (hash == std::string::npos) return fail("expected <id>#<data>");
  const std::string id_part = text.substr(0, hash);
  if (id_part.empty() || (id_part.size() != 3 && id_part.size() != 8)) {
    return fail("identifier must have 3 (standard) or 8 (extended) hex digits");
  }
  uint32_t id = 0;
  for (char c : id_part) {
    const int v = HexVal(c);
    if (v < 0) return fail("identifier is not hexadecimal");
    id = id << 4 | static_cast<uint32_t>(v);
  }
  CanFrame f;
  if (id_part.size() == 8) {
    if (id & kCanErrFlag) {
      f.error = true;
      id &= kErrorClassMask;
    } else {
      if (id > kExtendedIdMask) return fail("29-bit identifier out of range");
      f.extended = true;
    }
  } else if (id > kStandardIdMask) {
    return fail("11-bit identifier out of range");
  }
  f.id = id;
  std::string rest = text.substr(hash + 1);
  if (!rest.empty() && (rest[0] == 'R' || rest[0] == 'r')) {
    f.rtr = true;
    if (rest.size() > 2) return fail("remote request takes at most one DLC digit");
    if (rest.size() == 2) {
      const int v = HexVal(rest[1]);
      if (v < 0 || v > 8) return fail("remote request DLC must be 0..8");
      f.dlc = static_cast<uint8_t>(v);
    }
    return f;
  }
  std::string hex;
  for (char c : rest) {
    if (c != '.') hex += c;
  }
  if (hex.size() % 2) return fail("odd number of hex digits in data");
  if (hex.size() > 16) return fail("more than 8 data bytes");
  for (size_t i = 0; i < hex.size(); i += 2) {
    const int hi = HexVal(hex[i]), lo = HexVal(hex[i + 1]);
    if (hi < 0 || lo < 0) return fail("data is not hexadecimal");
    f.data[i / 2] = static_cast<uint8_t>(hi << 4 | lo);
  }
  f.dlc = static_cast<uint8_t>(hex.size() / 2);
  if (f.error) f.dlc = 8;
  return f;
}

std::optional<CandumpLogLine> ParseCandumpLog(const std::string& line, std::string* problem) {
  auto fail = [&](const std::string& why) -> std::optional<CandumpLogLine> {
    if (problem) *problem = why;
    return std::nullopt;
  };
  std::string text = line;
  while (!text.empty() && (text.back() == '\r' || text.back() == '\n' || text.back() == ' ')) text.pop_back();
  if (text.size() < 2 || text[0] != '(') return fail("expected '(<seconds>.<micro>) <interface> <id>#<data>'");
  const size_t close = text.find(')');
  if (close == std::string::npos) return fail("no ')' after the timestamp");
  const std::string ts = text.substr(1, close - 1);
  const size_t dot = ts.find('.');
  if (ts.empty() || dot == std::string::npos || dot == 0 || dot + 1 == ts.size()) {
    return fail("timestamp '" + ts + "' is not <seconds>.<fraction>");
  }
  for (size_t i = 0; i < ts.size(); ++i) {
    if (i != dot && (ts[i] < '0' || ts[i] > '9')) return fail("timestamp '" + ts + "' is not <seconds>.<fraction>");
  }
  if (dot > 12 || ts.size() - dot - 1 > 9) return fail("timestamp '" + ts + "' has too many digits");
  CandumpLogLine out;
  out.unix_time_s = std::strtod(ts.c_str(), nullptr);  // digits only: finite, no exception
  if (close + 1 >= text.size() || text[close + 1] != ' ') return fail("expected a space after the timestamp");
  const size_t if_start = close + 2;
  const size_t if_end = text.find(' ', if_start);
  if (if_end == std::string::npos || if_end == if_start) return fail("expected '<interface> <id>#<data>' after the timestamp");
  out.interface = text.substr(if_start, if_end - if_start);
  std::string frame = text.substr(if_end + 1);
  // can-utils >= 2023 may append a direction flag (" T" / " R").
  if (frame.size() > 2 && frame[frame.size() - 2] == ' ' && (frame.back() == 'T' || frame.back() == 'R')) {
    frame.resize(frame.size() - 2);
  }
  std::string why;
  auto f = ParseCandumpCompact(frame, &why);
  if (!f) return fail(why);
  out.frame = *f;
  out.frame.timestamp_s = out.unix_time_s;
  return out;
}

std::string CanOpenFunction(const CanFrame& f) {
  if (f.error) return "error";
  if (f.extended) return "other";
  const uint32_t fn = f.id >> 7, node = f.id & 0x7F;
  switch (fn) {
    case 0x0: return f.id == 0 ? "nmt" : "other";
    case 0x1: return node == 0 ? "sync" : "emcy";
    case 0x2: return node == 0 ? "time" : "other";
    case 0x3: case 0x5: case 0x7: case 0x9: return "tpdo";
    case 0x4: case 0x6: case 0x8: case 0xA: return "rpdo";
    case 0xB: case 0xC: return "sdo";
    case 0xE: return "heartbeat";
    default: return "other";
  }
}

}  // namespace verge::can
