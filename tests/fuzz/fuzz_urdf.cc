// libFuzzer target: the URDF import (XML, urdfdom, the contact tags, masses and meshes).
#include "fuzz_input.h"
#include "sim/urdf_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  orangesim::fuzz::refusesOrReads([&] {
    orangesim::sim::parseUrdf(xml,
                              std::string(ORANGESIM_SOURCE_DIR) + "/objects/016_pear/fuzz.urdf");
  });
  return 0;
}
