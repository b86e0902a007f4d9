# Red onto blue with a disturbance: while the third pose executes (the lift with the cube in the
# gripper) the gripper loosens to 60 % opening for 0.3 s, so the cube slips; the assistant has to
# notice and recover.
name: slip
description: Put the red cube on top of the blue cube.
scene:
  camera: {width: 640, height: 360}
goal:
  - on_top: {object: red_cube, reference: blue_cube, tolerance: 0.015}
  - upright: {object: red_cube, tolerance_deg: 10}
perturbations:
  - slip: {object: red_cube, during_pose: 3, mode: loosen, opening: 0.6, duration: 0.3}
step_cap: 24
