# An axis over a key the experiment file does not have.
name: axis_unknown_key
experiment: ../../../experiments/ycb_per_arm.yaml
trials: 1
axes:
  - key: object_fiction
    values: [0.1, 0.2]
