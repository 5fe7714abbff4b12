# An axis value outside the key's range is found before any trial.
name: axis_value_out_of_range
experiment: ../../../experiments/ycb_per_arm.yaml
trials: 1
axes:
  - key: object_friction
    values: [0.5, -7]
