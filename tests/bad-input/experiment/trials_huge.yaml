# 10^8 trials: memory grows without a line printed.
objects: [016_pear]
trials: 100000000
