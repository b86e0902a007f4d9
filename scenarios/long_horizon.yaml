# Long horizon: first put the green cube on the blue cube (left arm picks green, hands it over to
# the right arm, which places it on blue), then move the green cube to the left of the purple cube
# (world frame, +y). The goal checks the final state only: green ends 4-15 cm left of purple,
# resting upright on the table; blue was not knocked off the table on the way.
name: long_horizon
description: Put the green cube on top of the blue cube, then put the green cube to the left of the purple cube.
scene:
  camera: {width: 640, height: 360}
  randomize:
    jitter: 0.03
    min_separation: 0.08
goal:
  - left_of: {object: green_cube, reference: purple_cube, frame: world, min: 0.04, max: 0.15, lateral_tolerance: 0.05}
  - on_table: {object: green_cube}
  - upright: {object: green_cube, tolerance_deg: 10}
  - on_table: {object: blue_cube}
step_cap: 30
