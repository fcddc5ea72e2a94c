// The YAML configuration loaders: scenario (ParseScenario), scene
// (ParseScene), CANopen axis (ParseAxisConfig), launch file
// (ParseLaunchConfig) and the scheduler's configuration
// (SchedulerConfig::FromYaml). The first byte selects the loader; the rest is
// the YAML text. The only acceptable failure is verge::InputError naming the input.
#include <cstdlib>
#include <string>

#include "can/axis_config.h"
#include "common/error.h"
#include "common/yaml_util.h"
#include "components/launch/launch_config.h"
#include "fuzz/fuzz_util.h"
#include "rig/scenario.h"
#include "scheduler/scheduler_core.h"
#include "sim/scene.h"

using namespace verge;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::QuietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  const std::string deploy = std::string(VERGE_SOURCE_DIR) + "/deploy";
  const std::string textures = "/nonexistent-textures";
  try {
    switch (data[0] % 5) {
      case 0:
        (void)ParseScenario(text, "fuzz.yaml", textures, deploy + "/scenarios");
        break;
      case 1:
        (void)ParseScene(text, "fuzz.yaml", textures);
        break;
      case 2:
        (void)can::ParseAxisConfig(text, "fuzz.yaml");
        break;
      case 3: {
        const YAML::Node root = ParseYaml(text, "fuzz.yaml");
        launch::LoadContext context;
        context.bin_dir = "/nonexistent-bin";
        context.source_dir = VERGE_SOURCE_DIR;
        context.environment = {{"HOME", "/root"}};
        (void)launch::ParseLaunchConfig(root, "fuzz.yaml", deploy + "/launch", context);
        break;
      }
      case 4: {
        const YAML::Node root = ParseYaml(text, "fuzz.yaml");
        const YAML::Node node = root.IsMap() && root["scheduler"] ? root["scheduler"] : root;
        (void)sched::SchedulerConfig::FromYaml(node, "fuzz.yaml");
        break;
      }
    }
  } catch (const InputError& e) {
    if (std::string(e.what()).empty()) abort();
  }
  return 0;
}
