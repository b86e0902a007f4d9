name: bad_preference
preferences: {beside: above}
goal:
  - on_top: {object: red_cube, reference: blue_cube}
