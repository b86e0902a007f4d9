name: bad_frame
goal:
  - right_of: {object: green_cube, reference: purple_cube, frame: robot}
