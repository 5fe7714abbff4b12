# No arm: an empty table.
objects: [016_pear]
arms: []
