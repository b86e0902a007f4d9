# Cross-arm handover: the red cube is reachable only by the right arm and the purple cube only by
# the left arm, so the right arm picks red, hands it over near (0.5, 0.0) and the left arm places it.
name: handover
description: Put the red cube on top of the purple cube.
scene:
  camera: {width: 640, height: 360}
  randomize:
    jitter: 0.03
    min_separation: 0.08
goal:
  - on_top: {object: red_cube, reference: purple_cube, tolerance: 0.015}
  - upright: {object: red_cube, tolerance_deg: 10}
  - on_table: {object: purple_cube}
step_cap: 24
