// Errors at the project's boundaries (files, flags, YAML, DDS samples, CAN
// frames). Every message names the input and says what is wrong with it.
#pragma once

#include <stdexcept>
#include <string>

namespace verge {

// Bad input from outside: a file, a flag, a configuration value, a sample.
// `what()` reads "<input>: <problem>", e.g. "left.png: cannot be read as an image".
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& input, const std::string& problem);
  const std::string& input() const { return input_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string input_;
  std::string problem_;
};

// An operation on a file or device failed through no fault of the input: a
// full disk, an I/O error, a lost device. `what()` reads "<target>: <problem>".
// Executables exit 1 (kExitFailure) on it, not 2: the command was right.
class IoError : public std::runtime_error {
 public:
  IoError(const std::string& target, const std::string& problem);
  const std::string& target() const { return target_; }

 private:
  std::string target_;
};

// Exit statuses of the project's executables.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // the job ran and failed (a target missed, a fault)
inline constexpr int kExitBadInput = 2;  // bad command line, file or configuration

}  // namespace verge
