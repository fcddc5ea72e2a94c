// Files are written atomically: a temporary file beside the target, fsync,
// rename over the target, fsync of the folder. A reader sees the old file or
// the new one, never a torn one, even if the writer is killed with SIGKILL.
#pragma once

#include <string>
#include <cstdint>
#include <string_view>

namespace verge {

// Writes `bytes` to `path` atomically (a temporary file beside it, fsync,
// rename, fsync of the folder). On failure the previous content of `path` is
// left untouched and the error names `path`: InputError when the path itself
// is wrong (no such folder, not writable, a directory), IoError when the
// system failed (a full disk, an I/O error).
void WriteFileAtomic(const std::string& path, std::string_view bytes);

// Reads a whole file. Throws InputError naming `path` when it does not exist
// or cannot be opened, IoError when reading it fails.
std::string ReadFile(const std::string& path);

// CRC-32 (IEEE 802.3) of `bytes`, for checksummed file formats.
uint32_t Crc32(std::string_view bytes);

}  // namespace verge
