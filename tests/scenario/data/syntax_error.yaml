name: syntax_error
goal:
  - on_top: {object: red_cube, reference: blue_cube}
  - on_top: {object: red_cube, reference: [blue_cube}
