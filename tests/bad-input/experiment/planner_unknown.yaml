# An unknown planner, found only after the first trial before.
objects: [016_pear]
planning: {planner: rrtstar}
