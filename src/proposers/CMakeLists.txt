orangesim_library(proposers
  SOURCES orange_proposer.cc recorded.cc
  PUBLIC orangesim::trial orangesim::orange orangesim::grasp)
