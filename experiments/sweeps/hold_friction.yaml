# The scripted holds (experiments/hold/: the free gripper and the free hand on the five YCB
# objects) at eight friction coefficients, each grasp moved by up to 3 mm per trial: where each
# hold starts to slip, against Coulomb's estimate m g / (2 mu) for the gripper's two pads.
# Run: build/orangesim sweep experiments/sweeps/hold_friction.yaml --jobs 2
name: hold_friction
holds:
  - ../hold/chips_can_gripper.yaml
  - ../hold/cracker_box_gripper.yaml
  - ../hold/pear_gripper.yaml
  - ../hold/mug_gripper.yaml
  - ../hold/foam_brick_gripper.yaml
  - ../hold/chips_can_hand.yaml
  - ../hold/cracker_box_hand.yaml
  - ../hold/pear_hand.yaml
  - ../hold/mug_hand.yaml
  - ../hold/foam_brick_hand.yaml
trials: 3
jitter: 0.003
seed: 1
seeds: common
# After each hold that held: six shakes and a downward pull growing by 5 N/s to 30 N; the records
# then carry the force each grasp resisted (judge.disturbance, trial/disturbance.h).
set: {judge.disturbance: {enabled: true, pull_max: 30}}
axes:
  - key: object_friction
    values: [0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0]
