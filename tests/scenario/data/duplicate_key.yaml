name: duplicate_key
step_cap: 10
goal:
  - on_top: {object: red_cube, reference: blue_cube}
step_cap: 12
