# CI: the foam brick with almost no friction (0.01): nothing can hold it for 10 s, whatever the
# grasp, so no trial may end as held.
name: ci_low_friction
objects: [061_foam_brick]
arms: [left, right]
trials: 1
seed: 2
placement: {position: [0.75, 0.0], noise: 0.03, yaw: random}
object_friction: 0.01
# What CI checks of it (orangesim exits 1 otherwise):
expect: {never: [held, sim_error]}
