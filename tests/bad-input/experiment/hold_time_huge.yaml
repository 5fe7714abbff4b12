# A hold of 10^6 s.
objects: [016_pear]
judge: {hold_time: 1000000}
