# CI: one object, one trial per arm, with the shipped model (tests/cli/cli_test.cc runs it).
# Run: build/orangesim run experiments/ci/one_object.yaml --out results/ci_one_object
name: ci_one_object
objects: [016_pear]
arms: [left, right]
trials: 1
seed: 1
# Placed and grasped as in experiments/ycb_per_arm.yaml.
placement: {position: [0.75, 0.0], toward_arm: 0.2, noise: 0.03, yaw: random}
grasp: {right: {approach: side, low_pitch: 0.8, low_clearance: 0.04}}
# What CI checks of it (orangesim exits 1 otherwise): the gripper holds the pear.
expect:
  held: [{arm: left, object: 016_pear, min: 1}]
  never: [sim_error]
