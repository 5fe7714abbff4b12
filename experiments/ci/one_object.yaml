# CI: one object, one trial per arm, with the shipped model (tests/cli/cli_test.cc runs it).
# Run: build/orangesim run experiments/ci/one_object.yaml --out results/ci_one_object
name: ci_one_object
objects: [016_pear]
arms: [left, right]
trials: 1
seed: 3
placement: {position: [0.75, 0.0], noise: 0.03, yaw: random}
