name: on_top_and_on_table
goal:
  - on_top: {object: red_cube, reference: blue_cube}
  - upright: {object: red_cube}
  - on_table: {object: red_cube}
