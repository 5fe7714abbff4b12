// libFuzzer target: the prediction-file reader ("image_name x;y;theta;opening;jaw" lines).
#include "fuzz_input.h"
#include "grasp/evaluation.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = orangesim::fuzz::asFile(data, size, "predictions.txt");
  orangesim::fuzz::refusesOrReads([&] { orangesim::grasp::readPredictions(path); });
  return 0;
}
