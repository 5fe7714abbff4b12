orangesim_library(trial
  SOURCES arm_grasp.cc arm_motion.cc detail_depth_probes.cc execution.cc feasibility.cc hold.cc judge.cc perception.cc
          pictures.cc placement.cc robot_hold.cc robot_trial.cc grasp_quality.cc disturbance.cc
          variants.cc
  PUBLIC orangesim::scene orangesim::plan orangesim::render orangesim::grasp
  PRIVATE Qhull::qhull_r)
