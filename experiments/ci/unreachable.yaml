# CI: the object at the table's far end, out of both arms' reach: every trial must end as
# no_feasible_grasp, with the reason per bin and arm in trials.jsonl, and nothing executed.
name: ci_unreachable
objects: [016_pear]
arms: [left, right]
trials: 1
seed: 1
placement: {position: [1.3, 0.0], noise: 0.01, yaw: random}
# What CI checks of it (orangesim exits 1 otherwise):
expect: {always: [no_feasible_grasp]}
