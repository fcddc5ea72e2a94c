// The checksummed file loaders: ParseChecksummedYaml (src/common), the
// Q-table file (LoadLearnerState, src/learning/qtable_file.h) and the profiles
// file (LoadProfiles, src/profiles/profile_file.h). The first byte selects the
// loader and whether the input is taken as it is (exercising the checksum and
// framing checks) or given a correct format/version header and crc32 line (so
// that the fuzzer reaches the body parsers). The only acceptable failure is
// verge::InputError.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "common/checksummed_file.h"
#include "common/error.h"
#include "fuzz/fuzz_util.h"
#include "learning/qtable_file.h"
#include "profiles/profile_file.h"

using namespace verge;

namespace {
std::string g_path;

void WriteBytes(const std::string& bytes) {
  std::ofstream out(g_path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string WithHeaderAndCrc(const std::string& kind, int version, std::string body) {
  std::string text = fmt::format("format: {}\nversion: {}\n", kind, version) + body;
  if (!text.empty() && text.back() != '\n') text += '\n';
  return text + fmt::format("crc32: {:08x}\n", Crc32(text));
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::QuietLogs();
  const char* dir = getenv("TMPDIR");
  g_path = fmt::format("{}/verge_fuzz_file_{}.yaml", dir ? dir : "/tmp", getpid());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const uint8_t mode = data[0];
  std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  const bool wrap = mode & 1;
  try {
    switch ((mode >> 1) % 3) {
      case 0:
        (void)ParseChecksummedYaml(wrap ? WithHeaderAndCrc("verge-test", 1, bytes) : bytes, "fuzz", "verge-test", 1);
        break;
      case 1:
        WriteBytes(wrap ? WithHeaderAndCrc("verge-qtable", kQTableFileVersion, bytes) : bytes);
        (void)LoadLearnerState(g_path);
        break;
      case 2: {
        WriteBytes(wrap ? WithHeaderAndCrc("verge-profiles", kProfilesFileVersion, bytes) : bytes);
        const auto profiles = LoadProfiles(g_path);
        for (const auto& p : profiles) {
          if (!ValidateProfile(p).empty()) abort();  // a loaded profile is valid
        }
        break;
      }
    }
  } catch (const InputError&) {
  }
  return 0;
}
