// libFuzzer target: the Jacquard grasp reader (x;y;theta;opening;jaw lines).
#include "fuzz_input.h"
#include "grasp/jacquard.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = orangesim::fuzz::asFile(data, size, "0_obj_grasps.txt");
  orangesim::fuzz::refusesOrReads([&] { orangesim::grasp::readJacquardGrasps(path); });
  return 0;
}
