#include "cli.h"

#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "common/data_dir.h"
#include "common/error.h"

namespace verge::cli {
namespace {
std::multimap<std::string, RegisterFn>& Registry() {
  static std::multimap<std::string, RegisterFn> registry;
  return registry;
}

// tools/plots/<script>: $VERGE_SOURCE_DIR's when set, else the installed
// copy in the data folder (share/verge/plots), else the source tree's.
std::string PlotScriptPath(const std::string& script) {
  const std::string installed = DataPath("plots/" + script);
  const char* env = std::getenv("VERGE_SOURCE_DIR");
  if (!(env && *env) && std::filesystem::exists(installed)) return installed;
  return SourceDir() + "/tools/plots/" + script;
}

std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

Registrar::Registrar(const std::string& order_key, RegisterFn fn) { Registry().emplace(order_key, std::move(fn)); }

void RegisterAll(CLI::App& app) {
  for (auto& [key, fn] : Registry()) fn(app);
}

void AddMatcherOption(CLI::App* cmd, std::string* value) {
  cmd->add_option("--matcher", *value,
                  "stereo matcher: fixed (the paper's fixed foveal cells) or dense (blocks re-centred per offset); "
                  "default: the scenario's `matcher:` (dense when it has none)")
      ->check(CLI::Validator(
          [](std::string& text) {
            try {
              ParseMatcherKind(text, "--matcher");
              return std::string();
            } catch (const InputError& e) {
              return std::string(e.what());
            }
          },
          "fixed|dense", "matcher"));
}

MatcherKind MatcherFlag(const std::string& value, MatcherKind fallback) {
  return value.empty() ? fallback : ParseMatcherKind(value, "--matcher");
}

std::string SourceDir() {
  if (const char* env = std::getenv("VERGE_SOURCE_DIR"); env && *env) return env;
  return VERGE_SOURCE_DIR;
}

void RunPlotScript(const std::string& script, const std::vector<std::string>& args) {
  std::string python = "/usr/bin/python3";
  if (const char* env = std::getenv("VERGE_PYTHON"); env && *env) python = env;
  std::string cmd = ShellQuote(python) + " " + ShellQuote(PlotScriptPath(script));
  for (const auto& a : args) cmd += " " + ShellQuote(a);
  const int rc = std::system(cmd.c_str());
  if (rc != 0) throw std::runtime_error("plot script " + script + " failed (status " + std::to_string(rc) + ")");
}

}  // namespace verge::cli
