#include "common/data_dir.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "common/error.h"

#ifndef VERGE_SOURCE_DATA_DIR
#define VERGE_SOURCE_DATA_DIR "deploy"
#endif

namespace verge {
namespace fs = std::filesystem;
namespace {

struct Choice {
  std::string dir;
  const char* origin;
};

std::string Clean(const fs::path& p) {
  std::error_code ec;
  fs::path out = fs::weakly_canonical(fs::absolute(p, ec), ec);
  if (ec) out = p.lexically_normal();
  std::string s = out.string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

// <dir of /proc/self/exe>/../share/verge, or "" when it is not a folder.
std::string InstalledDir() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec || self.empty()) return "";
  const fs::path candidate = self.parent_path() / ".." / "share" / "verge";
  return fs::is_directory(candidate, ec) ? Clean(candidate) : "";
}

Choice Choose() {
  if (const char* env = std::getenv("VERGE_DATA_DIR"); env && *env) return {Clean(env), "$VERGE_DATA_DIR"};
  if (std::string installed = InstalledDir(); !installed.empty()) return {installed, "installed tree"};
  return {Clean(VERGE_SOURCE_DATA_DIR), "source tree"};
}

}  // namespace

std::string DataDir() { return Choose().dir; }

std::string DataPath(const std::string& relative) { return DataDir() + "/" + relative; }

std::string DataDirOrigin() { return Choose().origin; }

std::string DataDirHint() {
  const Choice c = Choose();
  return "data folder " + c.dir + " (" + c.origin +
         "); set VERGE_DATA_DIR to the folder that holds config/, qos/ and axes/ (an installed tree's "
         "share/verge, or the source tree's deploy/)";
}

std::string RequireDataPath(const std::string& relative) {
  const std::string path = DataPath(relative);
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "does not exist; " + DataDirHint());
  return path;
}

std::string MissingDataFileNote(const std::string& path) {
  const std::string dir = DataDir();
  const std::string full = Clean(path);
  const bool inside = full.size() > dir.size() && full.compare(0, dir.size(), dir) == 0 && full[dir.size()] == '/';
  return inside ? "; " + DataDirHint() : "";
}

}  // namespace verge
