# The report tests' results: a few trials of each category and mode, every trial's video and
# checkpoint images kept (9 trials).
suite: report_fixture
description: a small run for the report tests, with every trial's media
seed: 2025
categories:
  single_arm: 2
  long_horizon: 1
modes: [kecra, no-kg, prompt-only]
llm:
  backend: reference
  seed: 1
perception: rendered
memory:
  scope: fresh
demonstrations: demonstrations/table1.json
video: all
