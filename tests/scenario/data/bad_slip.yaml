name: bad_slip
goal:
  - on_top: {object: red_cube, reference: blue_cube}
perturbations:
  - slip: {object: red_cube, mode: displace, offset: [0, 0, -0.02]}
