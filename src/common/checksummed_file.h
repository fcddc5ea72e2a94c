// Versioned, checksummed YAML documents (Q-tables, profiles, checkpoints).
//
//   format: verge-qtable        <- `kind`, checked on load
//   version: 1                  <- checked on load
//   ...body...
//   crc32: 8c3f0a1e             <- CRC-32 of every byte before this line
//
// Written atomically (WriteFileAtomic). A truncated, corrupt, foreign or
// wrong-version file is refused with an InputError naming the file.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace verge {

// `body` is YAML text without the format/version/crc lines.
void WriteChecksummedYaml(const std::string& path, const std::string& kind, int version, const std::string& body);
// Returns the parsed document (format and version included). Throws InputError.
YAML::Node ReadChecksummedYaml(const std::string& path, const std::string& kind, int version);
// Same on bytes already in memory; `name` stands for the input in messages.
YAML::Node ParseChecksummedYaml(const std::string& bytes, const std::string& name, const std::string& kind, int version);

}  // namespace verge
