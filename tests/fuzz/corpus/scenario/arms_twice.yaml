# The same arm twice would run and write every trial twice.
objects: [016_pear]
arms: [left, left]
