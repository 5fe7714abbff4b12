orangesim_library(scenario
  SOURCES detail_fields.cc experiment_file.cc expectations.cc hold_file.cc readers.cc records.cc
  PUBLIC orangesim::trial orangesim::scene nlohmann_json::nlohmann_json)
