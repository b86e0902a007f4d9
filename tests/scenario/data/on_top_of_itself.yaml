name: on_top_of_itself
goal:
  - on_top: {object: red_cube, reference: red_cube}
