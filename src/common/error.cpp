#include "common/error.h"

namespace verge {

InputError::InputError(const std::string& input, const std::string& problem)
    : std::runtime_error(input + ": " + problem), input_(input), problem_(problem) {}

IoError::IoError(const std::string& target, const std::string& problem)
    : std::runtime_error(target + ": " + problem), target_(target) {}

}  // namespace verge
