# A model folder that is not there: nothing may be left behind (no images/, no trials.jsonl).
objects: [016_pear]
model: /nonexistent
