// Files are written atomically: a temporary file beside the target, fsync,
// rename over the target, fsync of the folder. A reader sees the old file or
// the new one, never a torn one, even if the writer is killed with SIGKILL.
#pragma once

#include <string>
#include <cstdint>
#include <string_view>

namespace verge {

// Writes `bytes` to `path` atomically. Throws InputError naming `path` on failure;
// the previous content of `path` is then left untouched.
void WriteFileAtomic(const std::string& path, std::string_view bytes);

// Reads a whole file. Throws InputError naming `path` when it cannot be read.
std::string ReadFile(const std::string& path);

// CRC-32 (IEEE 802.3) of `bytes`, for checksummed file formats.
uint32_t Crc32(std::string_view bytes);

}  // namespace verge
