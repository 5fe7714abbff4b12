# An axis without values.
name: axis_no_values
experiment: ../../../experiments/ycb_per_arm.yaml
trials: 1
axes:
  - key: object_friction
    values: []
