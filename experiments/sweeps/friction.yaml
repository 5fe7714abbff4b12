# How the robot experiment's success depends on the friction between object and fingers: the
# paper's per-arm YCB experiment (five objects, both arms) rerun at eight values of the objects'
# lateral friction coefficient. The pads and phalanges have coefficient 1, and Bullet multiplies
# the two bodies' coefficients, so the value is the contact's own. Common seeds: trial k of every
# point places the object alike and sees the same camera noise, so the curve is friction's alone.
# Run: build/orangesim sweep experiments/sweeps/friction.yaml --jobs 2   (results/sweeps/friction/)
name: friction
experiment: ../ycb_per_arm.yaml
trials: 5
seed: 1
seeds: common
axes:
  - key: object_friction
    values: [0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0, 1.5]
