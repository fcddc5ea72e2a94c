// Where the project's data files are found at run time: the deploy/ layout
// (qos/, config/, axes/, scenarios/, scenes/, profiles/, launch/,
// experiments/, security/; textures/ in an installed tree). In order:
//   1. $VERGE_DATA_DIR, when set;
//   2. <folder of the executable>/../share/verge, when that folder exists: an
//      installed tree (`cmake --install`, the .deb). Relocatable: moving the
//      whole prefix keeps it working;
//   3. the source tree's deploy/, compiled in: a build tree, so that
//      `build/bin/sim_head` finds deploy/config/sim_head.yaml.
//
//   std::string config = DataPath("config/sim_head.yaml");
//   // -> /usr/share/verge/config/sim_head.yaml from /usr/bin/sim_head
#pragma once

#include <string>

namespace verge {

// The data folder (absolute, no trailing slash); looked up on each call.
std::string DataDir();
// DataDir() + "/" + relative. Does not check that the file exists (a default
// a flag may replace); reading a missing one names DataDirHint().
std::string DataPath(const std::string& relative);
// How DataDir() was chosen: "$VERGE_DATA_DIR", "installed tree" or "source tree".
std::string DataDirOrigin();
// For error messages: "data folder <dir> (<origin>); set VERGE_DATA_DIR to the
// folder that holds config/, qos/ and axes/ (...)".
std::string DataDirHint();
// DataPath(relative) when it exists, else InputError naming the path and DataDirHint().
std::string RequireDataPath(const std::string& relative);
// A note for the error about missing file `path`: "; " + DataDirHint() when
// `path` lies in the data folder, else empty.
std::string MissingDataFileNote(const std::string& path);

}  // namespace verge
