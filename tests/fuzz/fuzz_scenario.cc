// libFuzzer target: the scenario readers. The same bytes are read as a hold scenario and as a
// robot experiment file (objects and meshes come from the project, as in a real run).
#include "core/config.h"
#include "fuzz_input.h"
#include "scenario/experiment_file.h"
#include "scenario/hold_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string root = ORANGESIM_SOURCE_DIR;
  const std::string path = orangesim::fuzz::asFile(data, size, "scenario.yaml");
  orangesim::fuzz::refusesOrReads(
      [&] { orangesim::scenario::parseHoldScenario(orangesim::Config::load(path), root); });
  orangesim::fuzz::refusesOrReads([&] { orangesim::scenario::loadRobotExperiment(path, root); });
  return 0;
}
