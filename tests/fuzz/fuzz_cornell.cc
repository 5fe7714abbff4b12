// libFuzzer target: the Cornell grasp reader (four "x y" corner lines a rectangle).
#include "fuzz_input.h"
#include "grasp/cornell.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = orangesim::fuzz::asFile(data, size, "pcd0100cpos.txt");
  orangesim::fuzz::refusesOrReads([&] { orangesim::grasp::readCornellGrasps(path); });
  return 0;
}
