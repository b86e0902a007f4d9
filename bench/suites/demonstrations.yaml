# The full system's own episodes the prompt-only baseline's demonstrations are extracted from
# (assets/demonstrations/table1.json: `kecra run demonstrations`, then `kecra demos extract
# results/demonstrations.db -o assets/demonstrations/table1.json`). Another seed than Table 1's,
# so that the demonstrations come from other layouts than the trials they are shown in; a trial
# is never shown a demonstration of its own family.
suite: demonstrations
description: full-system episodes for the prompt-only demonstrations
seed: 7
categories:
  single_arm: 100
  cross_arm: 100
  long_horizon: 100
modes: [kecra]
llm:
  backend: reference
  seed: 1
perception: rendered
memory:
  scope: fresh
demonstrations: none
video: none
