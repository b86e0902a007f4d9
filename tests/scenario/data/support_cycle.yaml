name: support_cycle
goal:
  - on_top: {object: red_cube, reference: blue_cube}
  - on_top: {object: blue_cube, reference: red_cube}
