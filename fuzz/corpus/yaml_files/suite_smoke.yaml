# A quick look: two trials per category in each mode (18 trials, 11-14 s with 2 workers on the 2-core development VM).
suite: smoke
description: two trials per category and mode, for a quick look and the tests
seed: 2025
categories:
  single_arm: 2
  cross_arm: 2
  long_horizon: 2
modes: [kecra, no-kg, prompt-only]
llm:
  backend: reference
  seed: 1
perception: rendered
memory:
  scope: fresh
demonstrations: demonstrations/table1.json
video: none
