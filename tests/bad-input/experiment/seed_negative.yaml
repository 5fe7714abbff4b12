# A negative seed would wrap to 18446744073709551613.
objects: [016_pear]
seed: -3
