# The same object twice.
objects: [016_pear, 016_pear]
