# The paper's Table 1 (section 4.1): three categories x 100 trials x three modes. Trial i of a
# category runs family i mod F on instruction variant (i / F) mod 5 with its own seeded layout
# (scenario::SelectTrial), so 100 trials cover every family on each of its five variants.
suite: table1
description: KECRA Table 1 - success rate and mean steps, full system vs. without the knowledge graph vs. prompt-only
seed: 2025
categories:
  single_arm: 100
  cross_arm: 100
  long_horizon: 100
modes: [kecra, no-kg, prompt-only]
llm:
  backend: reference        # the offline reference planner; openai for a real model (see docs/suites.md)
  seed: 1
perception: rendered        # rendered RGB-D through the perception pipeline (oracle: ground truth)
memory:
  scope: fresh              # one new knowledge graph per stream, accumulating in trial order
  k: 5
  floor: 0.35
  maturity: 3
demonstrations: demonstrations/table1.json   # extracted from the full system's own successes
demonstrations_per_prompt: 3
video: none
