#include "common/checksummed_file.h"

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/yaml_util.h"

namespace verge {

void WriteChecksummedYaml(const std::string& path, const std::string& kind, int version, const std::string& body) {
  std::string text = fmt::format("format: {}\nversion: {}\n", kind, version) + body;
  if (!text.empty() && text.back() != '\n') text += '\n';
  text += fmt::format("crc32: {:08x}\n", Crc32(text));
  WriteFileAtomic(path, text);
}

YAML::Node ParseChecksummedYaml(const std::string& bytes, const std::string& name, const std::string& kind, int version) {
  if (bytes.empty()) throw InputError(name, "is empty (expected a " + kind + " file)");
  const std::string marker = "\ncrc32: ";
  const size_t pos = bytes.rfind(marker);
  if (pos == std::string::npos) throw InputError(name, "has no checksum line: truncated or not a " + kind + " file");
  const std::string tail = bytes.substr(pos + marker.size());
  if (tail.size() < 9 || tail[8] != '\n' || tail.size() != 9) {
    throw InputError(name, "checksum line is malformed or followed by extra bytes: truncated or corrupt");
  }
  uint32_t stored = 0;
  try {
    size_t used = 0;
    stored = static_cast<uint32_t>(std::stoul(tail.substr(0, 8), &used, 16));
    if (used != 8) throw std::invalid_argument("hex");
  } catch (const std::exception&) {
    throw InputError(name, "checksum is not hexadecimal: corrupt");
  }
  const std::string covered = bytes.substr(0, pos + 1);
  const uint32_t actual = Crc32(covered);
  if (actual != stored) {
    throw InputError(name, fmt::format("checksum mismatch (stored {:08x}, computed {:08x}): the file is corrupt", stored, actual));
  }
  YAML::Node doc = ParseYaml(covered, name);
  if (!doc.IsMap()) throw InputError(name, "is not a " + kind + " document");
  const std::string got_kind = YamlGet<std::string>(doc, "format", name);
  if (got_kind != kind) throw InputError(name, "is a '" + got_kind + "' file, expected '" + kind + "'");
  const int got_version = YamlGet<int>(doc, "version", name);
  if (got_version != version) {
    throw InputError(name, fmt::format("has version {}, this build reads version {}", got_version, version));
  }
  return doc;
}

YAML::Node ReadChecksummedYaml(const std::string& path, const std::string& kind, int version) {
  return ParseChecksummedYaml(ReadFile(path), path, kind, version);
}

}  // namespace verge
