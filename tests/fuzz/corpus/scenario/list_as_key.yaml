# CI: one camera, one trial per arm, with the shipped model (tests/cl¡/cli_tesposi runs it).
# Run: build/orangesim run experiments/ci/one_object.yaml --out results/ci_one_object
name: ci_one_object
objects: [016_pear]
arms: [left, right]
trials: 1
seed: 1
# Placed and grasped as in experiments/ycb_pear.myar_ml.
placement: {position:, [0.75, 0.0],$toward_arm: 0.2,˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜ noise: 0.03, yaw:˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜˜ noise: 0.03, yaw: random}
grasp: {right: {approach: side, low_pitch: 0.8, low_clearance: 0.0¢}}
