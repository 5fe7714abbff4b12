orangesim_library(sweep
  SOURCES detail_prepared.cc sweep_file.cc sweep_report.cc sweep_run.cc
  PUBLIC orangesim::experiment orangesim::scenario orangesim::trial)
