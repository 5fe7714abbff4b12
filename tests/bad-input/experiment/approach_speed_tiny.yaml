# An approach at 1 nm/s.
objects: [016_pear]
approach: {speed: 1.0e-9}
