# How the robot experiment's success depends on the effectors' shape: the paper's per-arm YCB
# experiment (five objects, both arms) on five variants of the robot, each made at run time from
# robots/tiago_dual/tiago_dual.urdf and written to OUT/variants/. The two axes are zipped: point k
# has the hand's phalanges k-th longest (every phalanx of every finger scaled, 0.8 to 1.2) and the
# gripper's pads k-th widest (3 to 7 cm along the jaw; the shipped pads are 5 cm). The left arm's
# trials touch only the gripper and the right arm's only the hand, so each arm's curve is its
# own axis's (the idle effector stands folded at home). Common seeds: trial k of every point
# places the object alike and sees the same camera noise.
# Run: build/orangesim sweep experiments/sweeps/morphology.yaml --jobs 2   (results/sweeps/morphology/)
name: morphology
experiment: ../ycb_per_arm.yaml
trials: 5
seed: 1
seeds: common
combine: zip
axes:
  - key: morphology.hand.phalanx_scale
    values: [0.8, 0.9, 1.0, 1.1, 1.2]
  - key: morphology.gripper.pad_width
    values: [0.03, 0.04, 0.05, 0.06, 0.07]
