// Helpers of the deployment tests: scratch folders, running an executable
// with a time limit and captured output, checking that a pid is gone, and
// reading logfmt lines. Processes in the background are tests/support's
// ChildProcess, the wait its WaitUntil (both named here too).
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/child_process.h"
#include "support/wait.h"

extern char** environ;

namespace verge::deploy_testing {

using Clock = std::chrono::steady_clock;
using verge::testing::ChildProcess;
using verge::testing::ExitCode;
using verge::testing::WaitUntil;

// A fresh folder for one test, removed by the destructor.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("verge_deploy_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string path() const { return path_.string(); }
  // Writes `text` to `name` in the folder; `executable` sets mode 0755.
  std::string Write(const std::string& name, const std::string& text, bool executable = false) const {
    const auto file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
    if (executable) {
      std::filesystem::permissions(file, std::filesystem::perms::owner_all | std::filesystem::perms::group_read |
                                             std::filesystem::perms::group_exec |
                                             std::filesystem::perms::others_read |
                                             std::filesystem::perms::others_exec);
    }
    return file.string();
  }

 private:
  std::filesystem::path path_;
};

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline int CountOccurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

struct RunResult {
  int exit_status = -1;    // -1: did not exit by itself (killed at the time limit) or by a signal
  int term_signal = 0;
  std::string out, err;
  double elapsed_s = 0;
  bool timed_out = false;
};

// Runs `argv` with stdout/stderr in files of `dir`. `during(pid)` is called
// once after the start (e.g. to send a signal after a while). The process is
// SIGKILLed after `limit_s`.
inline RunResult RunProcess(const std::vector<std::string>& argv, const std::string& dir, double limit_s,
                            const std::function<void(pid_t)>& during = {},
                            const std::vector<std::string>& extra_env = {}) {
  static int counter = 0;
  const std::string out_path = dir + "/run" + std::to_string(counter) + ".out";
  const std::string err_path = dir + "/run" + std::to_string(counter++) + ".err";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<std::string> env_strings;
  for (char** e = environ; e && *e; ++e) {
    const std::string entry(*e);
    bool overridden = false;
    for (const auto& x : extra_env) overridden |= x.substr(0, x.find('=') + 1) == entry.substr(0, entry.find('=') + 1);
    if (!overridden) env_strings.push_back(entry);
  }
  for (const auto& e : extra_env) env_strings.push_back(e);
  std::vector<char*> envp;
  for (auto& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);

  RunResult result;
  const auto start = Clock::now();
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    result.err = "posix_spawn failed";
    return result;
  }
  if (during) during(pid);
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (std::chrono::duration<double>(Clock::now() - start).count() > limit_s) {
      result.timed_out = true;
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  result.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  if (WIFEXITED(status)) result.exit_status = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.term_signal = WTERMSIG(status);
  result.out = ReadText(out_path);
  result.err = ReadText(err_path);
  return result;
}

// True while `pid` exists and is not a zombie.
inline bool Alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const auto close = line.rfind(')');
  return close != std::string::npos && close + 2 < line.size() && line[close + 2] != 'Z';
}

// Reads a pid written by a test script; 0 when the file is not there (yet).
inline pid_t ReadPid(const std::string& path) {
  std::ifstream in(path);
  long pid = 0;
  in >> pid;
  return static_cast<pid_t>(pid);
}

// Lines of `text` containing `needle`.
inline std::vector<std::string> LinesWith(const std::string& text, const std::string& needle) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.find(needle) != std::string::npos) out.push_back(line);
  }
  return out;
}

// The value of `key=` in a logfmt line ("" when absent): a bare value, or a
// double-quoted one (common/log.h quotes an empty value, spaces, '=' and
// quotes) without its quotes and \ escapes.
inline std::string Field(const std::string& line, const std::string& key) {
  const std::string tag = key + "=";
  size_t at = line.find(" " + tag);
  if (at == std::string::npos) {
    if (line.rfind(tag, 0) != 0) return "";
    at = 0;
  } else {
    at += 1;
  }
  at += tag.size();
  if (at < line.size() && line[at] == '"') {
    std::string value;
    for (size_t i = at + 1; i < line.size() && line[i] != '"'; ++i) {
      if (line[i] == '\\' && i + 1 < line.size()) ++i;
      value += line[i];
    }
    return value;
  }
  const size_t end = line.find(' ', at);
  return line.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

}  // namespace verge::deploy_testing
