// Where the tests find the project's executables. VERGE_BINARY_DIR is a
// compile definition of each test target that starts them.
#pragma once

#include <string>

namespace verge::testing {

#ifdef VERGE_BINARY_DIR
// The project's executable `name` in the build tree (build/bin/<name>).
inline std::string Bin(const std::string& name) { return std::string(VERGE_BINARY_DIR) + "/bin/" + name; }
#endif

}  // namespace verge::testing
